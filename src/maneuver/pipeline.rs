//! One planning pipeline for every robot: route first, then the forward planner, then the
//! route fallback ([`plan_pipeline`]). `slimepath plan`, `slimepath batch` and the benchmark
//! suite all call it, so they give the same answer for the same inputs and seed.
//!
//! The stages, each run only when every stage before it failed to certify:
//!
//! 1. [`Stage::RouteFirst`], for a robot that plans route first ([`plans_route_first`]: it may
//!    reverse or turn on the spot, or it has a curvature limit and a fixed end heading):
//!    [`plan_maneuvers`]. Its plan is the answer when every segment certifies. It leaves the
//!    plan to the next stage when its search's best route drives forward only with both ends
//!    free, when the search finds no route, or when a segment does not certify.
//! 2. [`Stage::ForwardPlanner`]: [`crate::planner::plan_in`], with its own seeds and searches.
//! 3. [`Stage::RouteFallback`], when the forward plan did not certify and the fallback applies
//!    (the default method, a curvature limit, both headings free): [`rescue_with_route`], the
//!    route search's arcs from a few start headings.
//!
//! # When every stage fails
//!
//! The answer is then the forward planner's attempt, marked not feasible, and never a failed
//! route-first plan. The forward planner runs in every case where all stages fail (the route
//! first stage yields a plan only when its search found a route, the fallback none when it
//! fails), so the rule has no case split, and its attempt is always of one kind: a single
//! curve whose certificate says where it fails and by how much (the clearance and the
//! curvature against the limit), which `slimepath plan` prints and writes for `check` to read
//! back. A failed route-first plan says only which segments were not proven. "The attempt
//! that came closest" would need one measure for both kinds, and there is none that compares
//! a curve crossing a wall by 2 cm with a route whose reverse run could not be proven. This is
//! what `slimepath plan` has always written; [`Provenance::attempts`] keeps what the earlier
//! stages gave (their lengths and route searches) for a caller who wants them.
//!
//! # Time and progress
//!
//! A time limit ([`PlannerConfig::time_limit`]) covers the whole call: each stage gets what
//! the stages before it left ([`PlannerConfig::with_time_spent`]). The library prints nothing;
//! an observer sees each stage start and end and every iteration of the forward planner's
//! optimizer runs ([`PipelineEvent`]), which is how the command line draws its progress bar.

use super::{plan_maneuvers, plans_route_first, rescue_with_route, route_fallback_applies, ManeuverPlan, Maneuvers};
use crate::geometry::Real;
use crate::optimizer::State;
use crate::planner::{plan_observed, Plan, PlannerConfig};
use crate::robot::Robot;
use crate::search::{SearchStop, SearchSummary};
use crate::task::Endpoints;
use crate::world::World;
use crate::Result;
use serde::Serialize;
use std::time::{Duration, Instant};

/// A plan of either kind: what [`plan_for`] returns.
#[derive(Debug, Clone)]
pub enum AnyPlan {
    /// One forward curve (every robot that need not reverse or turn on the spot).
    Forward(Box<Plan>),
    /// Segments with cusps or turns on the spot.
    Maneuvers(ManeuverPlan),
}

impl AnyPlan {
    /// Certified feasible.
    pub fn feasible(&self) -> bool {
        match self {
            AnyPlan::Forward(p) => p.feasible(),
            AnyPlan::Maneuvers(m) => m.feasible(),
        }
    }

    /// Length driven, m, forward and reverse (certified only when [`AnyPlan::feasible`]).
    pub fn length(&self) -> Real {
        match self {
            AnyPlan::Forward(p) => p.certificate.length,
            AnyPlan::Maneuvers(m) => m.length(),
        }
    }
}

/// A stage of [`plan_pipeline`], in the order they run (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stage {
    /// [`plan_maneuvers`]: the Hybrid-A* route, cut into runs each planned and certified.
    RouteFirst,
    /// The forward planner ([`crate::planner::plan_in`]).
    ForwardPlanner,
    /// [`rescue_with_route`]: the route search's arcs from a few start headings.
    RouteFallback,
}

impl Stage {
    /// The name used in JSON and tables: `route-first`, `forward-planner`, `route-fallback`.
    pub fn name(self) -> &'static str {
        match self {
            Stage::RouteFirst => "route-first",
            Stage::ForwardPlanner => "forward-planner",
            Stage::RouteFallback => "route-fallback",
        }
    }
}

/// What one stage gave.
#[derive(Debug, Clone, PartialEq)]
pub enum StageResult {
    /// A certified plan of `length` m: the answer.
    Certified {
        /// m.
        length: Real,
    },
    /// A plan of `length` m that did not certify.
    NotCertified {
        /// m.
        length: Real,
    },
    /// Route first only: the search's best route drives forward only and both ends are free,
    /// so the plan is left to the forward planner ([`Maneuvers::Forward`]).
    LeftToForward,
    /// Route first only: the search found no route, for the reason the attempt's
    /// `route_search` gives ([`Maneuvers::NoRoute`]).
    NoRoute,
    /// The route fallback: no start heading gave a route whose plan certified.
    NothingCertified,
}

/// One stage that ran.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// Which stage.
    pub stage: Stage,
    /// What it gave.
    pub result: StageResult,
    /// Its route search, when it ran one and reports it: route first's (also when it found
    /// none), the forward planner's own seed search, the fallback's for a certified plan.
    pub route_search: Option<SearchSummary>,
}

/// How a [`PlanOutcome`]'s plan was made.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// The stage whose plan is returned: the one that certified, or
    /// [`Stage::ForwardPlanner`] when none did (see the module docs).
    pub stage: Stage,
    /// Every stage that ran, in order; the last certified unless all failed.
    pub attempts: Vec<Attempt>,
    /// Wall time of the whole call.
    pub time: Duration,
}

impl Provenance {
    /// The attempt of `stage`, if it ran.
    pub fn attempt(&self, stage: Stage) -> Option<&Attempt> {
        self.attempts.iter().find(|a| a.stage == stage)
    }
}

/// What [`plan_pipeline`] returns: the plan and how it was made.
#[derive(Debug, Clone)]
pub struct PlanOutcome {
    /// The certified plan, or the forward planner's attempt when no stage certified.
    pub plan: AnyPlan,
    /// Which stage made it, and what ran before.
    pub provenance: Provenance,
}

impl PlanOutcome {
    /// The route search behind the answer: for a route-first or fallback plan, its own; for
    /// the forward planner's, route first's search when it ran and reported one (why the
    /// forward planner had to plan), else the forward planner's own seed search.
    pub fn route_search(&self) -> Option<&SearchSummary> {
        let of = |stage| self.provenance.attempt(stage).and_then(|a| a.route_search.as_ref());
        match self.provenance.stage {
            Stage::ForwardPlanner => of(Stage::RouteFirst).or_else(|| of(Stage::ForwardPlanner)),
            stage => of(stage),
        }
    }
}

/// What [`plan_pipeline`] tells its observer while it plans.
#[derive(Debug)]
pub enum PipelineEvent<'a> {
    /// A stage starts.
    Started(Stage),
    /// The forward planner finished an iteration of one of its optimizer runs (`run` is the
    /// run's name).
    Iteration {
        /// The run's name.
        run: &'a str,
        /// Its state after the iteration.
        state: &'a State,
    },
    /// A stage ended with this attempt.
    Ended(&'a Attempt),
}

/// The observer of [`plan_pipeline`].
pub type PipelineObserver<'o> = &'o mut dyn FnMut(PipelineEvent<'_>);

/// Plans for any robot through the stages of the module docs and says which stage made the
/// answer. A robot that does not plan route first and has no fallback plans exactly as with
/// [`crate::planner::plan_in`]. A time limit covers the whole call; `observer`, when given,
/// sees every stage start and end and every iteration of the forward planner.
///
/// Deterministic for a given seed unless a time limit stops a stage.
///
/// # Errors
/// As [`crate::planner::plan_in`] and [`plan_maneuvers`]: an invalid configuration, a start or
/// goal the robot does not fit at.
pub fn plan_pipeline(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
    mut observer: Option<PipelineObserver<'_>>,
) -> Result<PlanOutcome> {
    let started = Instant::now();
    let mut attempts = Vec::new();
    let mut ended = |attempt: Attempt, observer: &mut Option<PipelineObserver<'_>>| {
        if let Some(o) = observer.as_mut() {
            o(PipelineEvent::Ended(&attempt));
        }
        attempts.push(attempt);
    };
    let done = |plan: AnyPlan, stage: Stage, attempts: Vec<Attempt>| PlanOutcome {
        plan,
        provenance: Provenance { stage, attempts, time: started.elapsed() },
    };
    let graded = |feasible: bool, length: Real| {
        if feasible {
            StageResult::Certified { length }
        } else {
            StageResult::NotCertified { length }
        }
    };

    // The route-first search's summary when it expanded every reachable pose and found no route.
    let mut exhausted: Option<SearchSummary> = None;
    if plans_route_first(robot, &endpoints, &config.method) {
        notify(&mut observer, PipelineEvent::Started(Stage::RouteFirst));
        let (result, route_search, plan) = match plan_maneuvers(world, robot, endpoints, config)? {
            Maneuvers::Forward => (StageResult::LeftToForward, None, None),
            Maneuvers::NoRoute(summary) => {
                exhausted = (summary.stop == SearchStop::Exhausted).then(|| summary.clone());
                (StageResult::NoRoute, Some(summary), None)
            }
            Maneuvers::Planned(m) => (graded(m.feasible(), m.length()), Some(m.route_search.clone()), Some(m)),
        };
        ended(Attempt { stage: Stage::RouteFirst, result, route_search }, &mut observer);
        if let Some(m) = plan.filter(ManeuverPlan::feasible) {
            return Ok(done(AnyPlan::Maneuvers(m), Stage::RouteFirst, attempts));
        }
    }

    notify(&mut observer, PipelineEvent::Started(Stage::ForwardPlanner));
    let mut left = config.with_time_spent(started.elapsed());
    // A route-first search that expanded every reachable pose has shown there is no forward
    // route at its resolution; the forward planner need not search again
    // ([`PlannerConfig::search_seeds`]).
    let skip_search = exhausted.is_some() && !robot.capabilities.any();
    if skip_search {
        left.search_seeds = false;
    }
    let forward = match observer.as_mut() {
        Some(o) => {
            let mut iteration = |run: &str, state: &State| o(PipelineEvent::Iteration { run, state });
            plan_observed(world, robot, endpoints, &left, Some(&mut iteration))?
        }
        None => plan_observed(world, robot, endpoints, &left, None)?,
    };
    let mut forward = forward;
    if skip_search {
        // The report's route search is then the one that ran: the route-first search's.
        forward.route_search = exhausted;
    }
    let result = graded(forward.feasible(), forward.certificate.length);
    ended(Attempt { stage: Stage::ForwardPlanner, result, route_search: forward.route_search.clone() }, &mut observer);
    if forward.feasible() {
        return Ok(done(AnyPlan::Forward(Box::new(forward)), Stage::ForwardPlanner, attempts));
    }

    if route_fallback_applies(robot, &endpoints, &config.method) {
        notify(&mut observer, PipelineEvent::Started(Stage::RouteFallback));
        let left = config.with_time_spent(started.elapsed());
        let rescued = rescue_with_route(world, robot, endpoints, &left)?;
        let (result, route_search) = match &rescued {
            Some(m) => (StageResult::Certified { length: m.length() }, Some(m.route_search.clone())),
            None => (StageResult::NothingCertified, None),
        };
        ended(Attempt { stage: Stage::RouteFallback, result, route_search }, &mut observer);
        if let Some(m) = rescued {
            return Ok(done(AnyPlan::Maneuvers(m), Stage::RouteFallback, attempts));
        }
    }
    // Every stage failed: the forward planner's attempt (the module docs say why).
    Ok(done(AnyPlan::Forward(Box::new(forward)), Stage::ForwardPlanner, attempts))
}

/// Tells `observer` of `event`, if there is one.
fn notify(observer: &mut Option<PipelineObserver<'_>>, event: PipelineEvent<'_>) {
    if let Some(o) = observer.as_mut() {
        o(event);
    }
}

/// [`plan_pipeline`] without an observer, for the plan alone.
///
/// # Errors
/// As [`plan_pipeline`].
pub fn plan_for(world: &World, robot: &Robot, endpoints: Endpoints, config: &PlannerConfig) -> Result<AnyPlan> {
    plan_pipeline(world, robot, endpoints, config, None).map(|outcome| outcome.plan)
}
