//! The planner: from a map and a robot to a certified [`Plan`].
//!
//! # How a plan is made
//!
//! [`plan`] (or [`plan_in`], [`plan_observed`]) goes through the same steps for every
//! [`Method`]:
//!
//! 1. **Check the ends** ([`check_endpoints`]): the robot must fit at the start and the goal,
//!    or there is nothing to optimise, and the error says which end and why.
//! 2. **Runs.** The method runs one or more optimizers (`runs.rs`). Each run wraps an
//!    [`Objective`](crate::cost::Objective) in a [`PathProblem`], so the path-agnostic
//!    optimizers see a box-bounded vector (the interleaved coordinates of the free nodes), and
//!    lets the [`Driver`](crate::optimizer::Driver) run the optimizer on it. All runs draw from
//!    one generator seeded with [`PlannerConfig::seed`], in a fixed order, so a seed gives the
//!    same plan on any number of threads.
//! 3. **Candidates.** Each run hands in its answer (for adaptive LRSMA, the best feasible
//!    answer and the best at the final node count; for slimepath, every refinement round).
//! 4. **Final selection** ([`select`]): every candidate is certified on the continuous curve
//!    ([`crate::certify`]) with the robot's real footprint, and the best is kept:
//!    certified-feasible first, then the fewest violated properties, then the shortest.
//! 5. **The plan**: the chosen curve, its certificate (recomputed with the clearance bound
//!    refined, for the report), the objective terms, and every run's summary and convergence.
//!
//! A plan is [`feasible`](Plan::feasible) only when its certificate says so. Running out of
//! budget is not an error: the plan then comes back infeasible, with the best attempt.
//!
//! # The default method
//!
//! [`Method::Slimepath`] keeps the paper's optimizer but feeds it well (`slimepath.rs`): seeds
//! from the exact shortest path of a disc ([`crate::bound`]) and, for robots whose heading
//! matters, from a Hybrid-A* route ([`crate::search`]); a population search with a collision
//! term that cannot be tunnelled; pattern-search refinement with dense samples (`refine.rs`,
//! window by window for long paths, `window.rs`); and certification with repair. When nothing
//! certifies it falls back on the paper's full method, so it never does worse than that.
//!
//! The paper's procedures and their names are listed in [`Method`] (paper-spec §9; paper-spec
//! is `docs/paper-spec.md`).

use crate::certify::Certificate;
use crate::cost::{Breakdown, Endpoints, Form};
use crate::geometry::curve::{Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::optimizer::{rng_from_seed, ConvergenceHistory, Lrsma, Sma, SmaConfig, Termination};
use crate::robot::Robot;
use crate::task::Map;
use crate::world::World;
use crate::Result;
use runs::{Context, Pick, RunResult, RunSpec};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

mod config;
mod endpoints;
mod problem;
mod refine;
mod runs;
mod seeds;
mod select;
mod slimepath;
mod window;

pub use config::{Method, PlannerConfig};
pub use endpoints::{check_budget, check_endpoints};
pub use problem::PathProblem;
pub use runs::ProgressFn;
pub use select::{select, Standing};

/// Summary of one optimizer run inside a plan.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RunSummary {
    /// Which run (e.g. `adaptive`, `form2`).
    pub name: String,
    /// Iterations done.
    pub iterations: usize,
    /// Objective evaluations.
    pub evaluations: usize,
    /// Wall time, s.
    pub time_s: Real,
    /// Why it stopped.
    pub termination: Termination,
    /// Free nodes of its answer.
    pub nodes: usize,
    /// Sampled length f1 of its answer, m.
    pub f1: Real,
    /// Whether its answer was certified feasible.
    pub feasible: bool,
    /// Whether its answer looked collision-free at the samples (f2 = 0 under the paper's term).
    pub sample_collision_free: bool,
    /// Whether its answer was certified collision-free on the continuous curve.
    pub collision_free: bool,
    /// Certified maximum curvature, 1/m.
    pub max_curvature: Real,
    /// Arc length, m.
    pub length: Real,
}

/// A planned path, certified.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The method's name.
    pub method: String,
    /// The seed used.
    pub seed: u64,
    /// The free nodes (start and goal excluded), m.
    pub nodes: Vec<Point>,
    /// Start and goal.
    pub endpoints: Endpoints,
    /// The curve through start, nodes and goal.
    pub curve: PathCurve,
    /// The continuous certificate.
    pub certificate: Certificate,
    /// The objective terms of the answer.
    pub breakdown: Breakdown,
    /// Convergence of every run, in order.
    pub history: Vec<(String, ConvergenceHistory)>,
    /// The runs.
    pub runs: Vec<RunSummary>,
    /// Total iterations.
    pub iterations: usize,
    /// Total objective evaluations.
    pub evaluations: usize,
    /// Wall time of the whole plan.
    pub planning_time: Duration,
    /// Curvature limit used, 1/m.
    pub curvature_limit: Option<Real>,
    /// Knot spacing of `curve` (needed to rebuild it from `nodes`).
    pub knots: Knots,
    /// Slope rule of `curve`.
    pub interpolation: Interpolation,
    /// What the Hybrid-A* route search did (default method, when it ran): its stop reason,
    /// expansions and route length. When a second search ran at the robot's own κ_max, the
    /// stop reason and length are those of the route kept (the full-curvature one when it was
    /// shorter), and the expansions and time those of both searches together.
    pub route_search: Option<crate::search::SearchSummary>,
}

impl Plan {
    /// Certified collision-free, inside the bounds and within the curvature limit.
    pub fn feasible(&self) -> bool {
        self.certificate.feasible()
    }
}

/// The endpoints of a map ([`Map::endpoints`]).
pub fn endpoints_of(map: &Map) -> Endpoints {
    map.endpoints()
}

/// Plans a path on `map` for `robot`.
///
/// ```
/// use slimepath::io::{map::load_map, urdf::load_robot};
/// use slimepath::planner::{plan, Method, PlannerConfig};
/// use std::path::Path;
///
/// let root = Path::new(env!("CARGO_MANIFEST_DIR"));
/// let map = load_map(&root.join("maps/paper-scenario-1.ron"))?;
/// let robot = load_robot(&root.join("robots/point.urdf"))?;
/// // The paper's full method: an adaptive LRSMA run and a form-2 run, the better one wins.
/// let config = PlannerConfig::default().with_method(Method::Paper).with_seed(2);
/// let plan = plan(&map, &robot, &config)?;
/// let names: Vec<&str> = plan.runs.iter().map(|r| r.name.as_str()).collect();
/// assert_eq!(names, ["adaptive", "form2"]);
/// // The plan's totals are its runs' totals.
/// assert_eq!(plan.iterations, 40 + 100);
/// assert_eq!(plan.evaluations, plan.runs.iter().map(|r| r.evaluations).sum::<usize>());
/// // Whatever was chosen, the plan is what its certificate says it is.
/// assert_eq!(plan.feasible(), plan.certificate.feasible());
/// # Ok::<(), slimepath::Error>(())
/// ```
///
/// # Errors
/// [`Error::Endpoint`](crate::Error::Endpoint) when the robot does not fit at the start or
/// goal, and [`Error::InvalidConfig`](crate::Error::InvalidConfig) for bad settings. Running
/// out of budget is not an error: the plan comes back with `feasible() == false`.
pub fn plan(map: &Map, robot: &Robot, config: &PlannerConfig) -> Result<Plan> {
    plan_in(&map.world, robot, endpoints_of(map), config)
}

/// [`plan`] on a world and endpoints directly, e.g. ones built in code rather than loaded.
///
/// ```
/// use slimepath::geometry::{Point, Vector};
/// use slimepath::planner::{plan_in, PlannerConfig};
/// use slimepath::robot::Robot;
/// use slimepath::task::Endpoints;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// // A 10 m × 6 m room with a 1 m pillar in the middle of the straight line.
/// let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(10.0, 6.0) };
/// let pillar = ObstacleShape::Circle { center: [5.0, 3.0], radius: 1.0 };
/// let world = World::new(bounds, vec![pillar]).expect("a valid world");
/// let endpoints = Endpoints { start: Point::new(1.0, 3.0), goal: Point::new(9.0, 3.0), headings: Default::default() };
/// let robot = Robot::paper_point(); // a point, κ ≤ 1 /m
/// let plan = plan_in(&world, &robot, endpoints, &PlannerConfig::default().with_seed(7))?;
/// assert!(plan.feasible());
/// // Around the pillar: longer than the 8 m straight line, shorter than half its circle.
/// let length = plan.certificate.length;
/// assert!(length > 8.0 && length < 8.0 + std::f64::consts::PI, "{length}");
/// # Ok::<(), slimepath::Error>(())
/// ```
///
/// # Errors
/// As [`plan`].
pub fn plan_in(world: &World, robot: &Robot, endpoints: Endpoints, config: &PlannerConfig) -> Result<Plan> {
    plan_observed(world, robot, endpoints, config, None)
}

/// [`plan_in`] with a progress callback, called after every iteration of every run with the
/// run's name and state.
///
/// # Errors
/// As [`plan`].
pub fn plan_observed(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
    progress: Option<ProgressFn<'_>>,
) -> Result<Plan> {
    plan_context(world, robot, endpoints, config, progress, None)
}

/// The smooth curve closest to a route the caller has already searched: [`plan_in`] for the
/// default method, but with `route` (whose ends are `endpoints`, both headings fixed) as the only
/// start of the refinement, and without the default method's own seeds, population search,
/// route searches and fallback. The other methods ignore the route.
///
/// This is the smoothing step of a route-first plan ([`crate::maneuver`]): the route's arcs are
/// already a certified answer there, so the smooth curve is wanted only when it certifies
/// shorter, and a search of its own (or the paper's method from random nodes) would spend
/// seconds to find the same way round again.
///
/// # Errors
/// As [`plan`].
pub fn plan_along(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
    route: &crate::search::ArcPath,
) -> Result<Plan> {
    plan_context(world, robot, endpoints, config, None, Some(route))
}

/// [`plan_observed`], and [`plan_along`] when `given_route` is set.
fn plan_context(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
    progress: Option<ProgressFn<'_>>,
    given_route: Option<&crate::search::ArcPath>,
) -> Result<Plan> {
    config.validate()?;
    check_endpoints(world, robot, &endpoints)?;
    check_budget(&endpoints, &config.certify)?;
    let started = Instant::now();
    let cover = planning_robot(world, robot, &endpoints, config);
    let mut ctx = Context {
        world,
        robot: cover.as_ref().unwrap_or(robot),
        endpoints,
        config,
        rng: rng_from_seed(config.seed),
        // 5 % of the budget is kept for certifying and selecting the candidates after the
        // optimizers stop, so the whole call stays within the limit.
        deadline: config.time_limit.map(|l| started + l.mul_f64(0.95)),
        progress,
        route_search: None,
        given_route,
    };
    let runs = run_method(&mut ctx)?;
    Ok(select::finish(&ctx, robot, config.method.name(), runs, started))
}

/// The runs of the configured method, in order (each draws from the context's generator
/// after the previous one, so the order is part of the result).
fn run_method(ctx: &mut Context<'_, '_>) -> Result<Vec<RunResult>> {
    use Interpolation::{CubicSpline, Pchip};
    let config = ctx.config;
    let lrsma = || Lrsma::new(config.lrsma);
    let sma = || Sma::new(SmaConfig { z: config.lrsma.z });
    // The fixed-m runs of the paper's Tables 2–3 and §4: form 1, T = 30, the archive's best.
    let fixed = |name, nodes| RunSpec { name, nodes, form: Form::One, iterations: 30, pick: Pick::Best };
    Ok(match config.method {
        Method::LrsmaHermite { m } => vec![ctx.run(fixed("lrsma", m), &mut lrsma()?, Pchip)?],
        Method::SmaHermite { m } => vec![ctx.run(fixed("sma", m), &mut sma(), Pchip)?],
        Method::LrsmaSpline { m } => vec![ctx.run(fixed("lrsma-spline", m), &mut lrsma()?, CubicSpline)?],
        Method::SmaSpline { m } => vec![ctx.run(fixed("sma-spline", m), &mut sma(), CubicSpline)?],
        Method::Adaptive => vec![ctx.adaptive_run("adaptive")?],
        Method::Form2 => vec![ctx.form2_run("form2")?],
        Method::Paper => vec![ctx.adaptive_run("adaptive")?, ctx.form2_run("form2")?],
        Method::PaperBaseline => {
            // paper-spec §9.4: the baseline selects between the m = 4 and the form-2 answers.
            // The m = 3 run still runs (the paper's total time includes it, and it draws from
            // the generator before the others), and is reported, but it is no candidate.
            let mut m3 = ctx.run(fixed("lrsma-m3", 3), &mut lrsma()?, Pchip)?;
            m3.candidates.clear();
            vec![m3, ctx.run(fixed("lrsma-m4", 4), &mut lrsma()?, Pchip)?, ctx.form2_run("form2")?]
        }
        Method::Slimepath => slimepath::run(ctx)?,
    })
}

/// The robot the runs plan with: for the default method, the footprint's convex cover when it
/// is barely larger ([`planning_cover`]) and fits at both ends; `None` for the robot itself.
///
/// A footprint of many pieces (a car with swept front wheels has six) costs several times more
/// per evaluation than one convex polygon. The cover is conservative (it contains the
/// footprint), and the final selection still certifies every candidate with the footprint
/// itself, so planning with it loses no soundness.
fn planning_robot(world: &World, robot: &Robot, endpoints: &Endpoints, config: &PlannerConfig) -> Option<Robot> {
    if config.method != Method::Slimepath {
        return None;
    }
    // The cover may not fit where the footprint starts or ends; then plan with the footprint.
    planning_cover(robot).filter(|c| check_endpoints(world, c, endpoints).is_ok())
}

/// The robot with its footprint's convex cover ([`Footprint::convex_cover`]), when the footprint
/// has more than two pieces and the cover adds at most 20 % to the pieces' summed area.
///
/// [`Footprint::convex_cover`]: crate::robot::Footprint::convex_cover
fn planning_cover(robot: &Robot) -> Option<Robot> {
    let fp = &robot.footprint;
    if fp.parts().len() <= 2 {
        return None;
    }
    let cover = fp.convex_cover()?;
    let area = |p: &crate::robot::FootprintShape| match p {
        crate::robot::FootprintShape::Disc { radius, .. } => std::f64::consts::PI * radius * radius,
        other => crate::world::signed_area(&other.outline()).abs(),
    };
    let pieces: Real = fp.pieces().iter().map(area).sum();
    let hull: Real = cover.pieces().iter().map(area).sum();
    (hull <= 1.2 * pieces).then(|| Robot { footprint: cover, ..robot.clone() })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{map::load_map, urdf::load_robot};
    use std::path::Path;

    /// paper-spec §9.4: the baseline selects between the m = 4 and the form-2 answers; the
    /// m = 3 run runs and is reported, but its answer is never the plan, even when it is the
    /// only certified one.
    #[test]
    fn the_baseline_never_returns_the_m3_answer() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let map = load_map(&root.join("maps/paper-scenario-2.ron")).unwrap();
        let robot = load_robot(&root.join("robots/point.urdf")).unwrap();
        let mut only_m3_feasible = 0;
        for seed in 1..=20 {
            let config = PlannerConfig::default().with_method(Method::PaperBaseline).with_seed(seed);
            let p = plan(&map, &robot, &config).unwrap();
            let names: Vec<&str> = p.runs.iter().map(|r| r.name.as_str()).collect();
            assert_eq!(names, ["lrsma-m3", "lrsma-m4", "form2"]);
            // The plan is one of the two candidates, bit for bit (same nodes, same objective).
            let (m4, form2) = (&p.runs[1], &p.runs[2]);
            assert!(p.breakdown.f1 == m4.f1 || p.breakdown.f1 == form2.f1, "seed {seed}");
            // ... chosen by the rule: a feasible one when either is.
            assert_eq!(p.feasible(), m4.feasible || form2.feasible, "seed {seed}");
            only_m3_feasible += usize::from(p.runs[0].feasible && !p.feasible());
        }
        // Runs where m = 3 alone certified exist, so the exclusion is exercised.
        assert!(only_m3_feasible > 0);
    }
}
