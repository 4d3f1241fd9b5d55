//! One optimizer run inside a plan: the [`Context`] every run of a plan shares (the world, the
//! robot, the one generator, the deadline), the [`RunSpec`] a procedure gives for each run,
//! and the [`RunResult`] it hands to the final selection.
//!
//! A run builds a [`PathProblem`] from an [`Objective`], lets the [`Driver`] run the optimizer
//! on it, picks its answer(s) from the archive ([`Pick`]), and summarises the answer,
//! certified, for the report ([`RunSummary`]).
//!
//! Runs of one plan are made one after another on the same [`Context`], and each draws its
//! initial population and its moves from the context's one generator. Their order is
//! therefore part of every result: a procedure that ran its runs in another order would get
//! other plans from the same seed. The driver is told the plan's remaining time, so a run
//! that would overrun the plan's limit stops early instead.
//!
//! A run's summary is certified with the robot the run planned with (the convex cover, for
//! the default method on a many-piece footprint); the final selection certifies again with
//! the real footprint, which is the verdict that counts.

use super::{PathProblem, PlannerConfig, RunSummary};
use crate::certify::certify;
use crate::cost::{CollisionTerm, Endpoints, Form, Objective, ObjectiveConfig, Scratch};
use crate::geometry::curve::Interpolation;
use crate::geometry::Real;
use crate::optimizer::{
    AdaptiveConfig, AdaptiveLrsma, ConvergenceHistory, Driver, Individual, Lrsma, Observer, Optimizer, Outcome, Rng,
    State, Termination,
};
use crate::robot::Robot;
use crate::world::World;
use crate::Result;
use std::time::Instant;

/// A callback that sees each run's state after every iteration (progress bars, logs).
pub type ProgressFn<'p> = &'p mut dyn FnMut(&str, &State);

/// What one run hands to the final selection.
pub(super) struct RunResult {
    /// Its summary for the report.
    pub summary: RunSummary,
    /// Its convergence, iteration by iteration (empty for the refinement, which has none).
    pub history: ConvergenceHistory,
    /// Answers to consider, each with the objective settings it was optimised under (so the
    /// final selection rebuilds exactly its curve).
    pub candidates: Vec<(Individual, ObjectiveConfig)>,
}

/// Which archived solution a run returns.
#[derive(Clone, Copy)]
pub(super) enum Pick {
    /// The best by fitness (fixed-m runs, form 2).
    Best,
    /// The best sampled-feasible, else the best at the final dimension (adaptive, A23).
    BestFeasibleElseFinalDim,
}

impl Pick {
    /// The candidates of the final state `s`, best first.
    fn candidates(self, s: &State) -> Vec<Individual> {
        match self {
            Pick::Best => vec![s.best.clone()],
            Pick::BestFeasibleElseFinalDim => {
                let final_dim = s.best_per_dim.iter().find(|b| b.x.len() == s.dim()).cloned();
                s.best_feasible.iter().cloned().chain(final_dim).collect()
            }
        }
    }
}

/// One optimizer run as a procedure specifies it.
#[derive(Clone, Copy)]
pub(super) struct RunSpec<'n> {
    /// The run's name in the report (`lrsma`, `adaptive`, `search`, …).
    pub name: &'n str,
    /// Free nodes m the run starts with.
    pub nodes: usize,
    /// The fitness: form 1 or form 2.
    pub form: Form,
    /// Its iteration budget T, unless [`PlannerConfig::iterations`] overrides it.
    pub iterations: usize,
    /// Which archived solutions it returns.
    pub pick: Pick,
}

/// What every run of one plan shares.
pub(super) struct Context<'a, 'p> {
    /// The obstacles and the map bounds.
    pub world: &'a World,
    /// The robot the runs plan for: the real one, or its convex cover (see `planning_cover`).
    pub robot: &'a Robot,
    /// Start, goal and fixed headings.
    pub endpoints: Endpoints,
    /// The plan's settings.
    pub config: &'a PlannerConfig,
    /// The one generator behind every draw of every run, in run order.
    pub rng: Rng,
    /// When the optimizers must stop (a little before the plan's own time limit).
    pub deadline: Option<Instant>,
    /// The caller's progress callback, told about every iteration of every run.
    pub progress: Option<ProgressFn<'p>>,
    /// What the default method's route search did, if it ran.
    pub route_search: Option<crate::search::SearchSummary>,
    /// A route the caller already searched and proved ([`super::plan_along`]): the default
    /// method then only smooths it, with no searches of its own.
    pub given_route: Option<&'a crate::search::ArcPath>,
}

/// Forwards each iteration's state to the plan's progress callback, with the run's name.
struct ProgressObserver<'n, 'q, 'p> {
    name: &'n str,
    f: &'q mut ProgressFn<'p>,
}

impl Observer for ProgressObserver<'_, '_, '_> {
    fn on_iter(&mut self, state: &State) -> std::ops::ControlFlow<()> {
        (self.f)(self.name, state);
        std::ops::ControlFlow::Continue(())
    }
}

impl<'a> Context<'a, '_> {
    /// The plan's objective with the slope rule `interpolation`.
    pub fn objective(&self, interpolation: Interpolation) -> Objective<'a> {
        Objective {
            world: self.world,
            robot: self.robot,
            endpoints: self.endpoints,
            config: ObjectiveConfig { interpolation, ..self.config.objective },
        }
    }

    /// Runs `spec` with `optimizer` from a uniform random population, on the plan's objective
    /// with the slope rule `interpolation`.
    pub fn run(
        &mut self,
        spec: RunSpec<'_>,
        optimizer: &mut dyn Optimizer,
        interpolation: Interpolation,
    ) -> Result<RunResult> {
        let objective = self.objective(interpolation);
        self.run_with(spec, optimizer, objective, None)
    }

    /// The paper's adaptive run: adaptive LRSMA, m from 3, T = 40, form 1 (paper-spec §9.2).
    /// Its answers are the best sampled-feasible and the best at the final node count (A23);
    /// nodes may be inserted up to [`PlannerConfig::max_nodes`] (at least 3).
    pub fn adaptive_run(&mut self, name: &str) -> Result<RunResult> {
        let c = self.config;
        let adaptive = AdaptiveConfig { lrsma: c.lrsma, rho: c.rho, max_dim: 2 * c.max_nodes.max(3) };
        let mut optimizer = AdaptiveLrsma::new(adaptive)?;
        let spec = RunSpec { name, nodes: 3, form: Form::One, iterations: 40, pick: Pick::BestFeasibleElseFinalDim };
        self.run(spec, &mut optimizer, Interpolation::Pchip)
    }

    /// The paper's curvature-constrained run: LRSMA, m = 3, form 2 (paper-spec §9.3), for
    /// [`PlannerConfig::form2_iterations`] iterations (the paper does not give T; A25).
    pub fn form2_run(&mut self, name: &str) -> Result<RunResult> {
        let c = self.config;
        let mut optimizer = Lrsma::new(c.lrsma)?;
        let spec = RunSpec { name, nodes: 3, form: Form::Two, iterations: c.form2_iterations, pick: Pick::Best };
        self.run(spec, &mut optimizer, Interpolation::Pchip)
    }

    /// Runs `optimizer` on `objective`, from `initial` or else a uniform random population.
    pub fn run_with(
        &mut self,
        spec: RunSpec<'_>,
        optimizer: &mut dyn Optimizer,
        objective: Objective<'a>,
        initial: Option<Vec<Vec<Real>>>,
    ) -> Result<RunResult> {
        let started = Instant::now();
        let problem = PathProblem { objective, initial_nodes: spec.nodes, form: spec.form };
        let mut history = ConvergenceHistory::default();
        let out = self.drive(spec, optimizer, &problem, initial, &mut history)?;
        let candidates = spec.pick.candidates(&out.state);
        let chosen = candidates.first().cloned().unwrap_or_else(|| out.state.best.clone());
        let stats = RunStats {
            iterations: out.state.iteration,
            evaluations: out.state.evaluations,
            started,
            termination: out.termination,
        };
        let summary = self.summary(spec.name, &objective, &chosen.x, stats);
        let config = objective.config;
        Ok(RunResult { summary, history, candidates: candidates.into_iter().map(|c| (c, config)).collect() })
    }

    /// The driver's run of `optimizer` on `problem`, observed by `history` and the progress
    /// callback. The driver stops at the plan's deadline as well as at T; the evaluation
    /// budget and the target cost are not used by any procedure.
    fn drive(
        &mut self,
        spec: RunSpec<'_>,
        optimizer: &mut dyn Optimizer,
        problem: &PathProblem<'_>,
        initial: Option<Vec<Vec<Real>>>,
        history: &mut ConvergenceHistory,
    ) -> Result<Outcome> {
        let driver = Driver {
            max_iterations: self.config.iterations.unwrap_or(spec.iterations),
            max_evaluations: None,
            time_limit: self.deadline.map(|d| d.saturating_duration_since(Instant::now())),
            target_cost: None,
            parallel: self.config.parallel,
        };
        let mut progress = self.progress.as_mut().map(|f| ProgressObserver { name: spec.name, f });
        let mut observers: Vec<&mut dyn Observer> = vec![history];
        if let Some(p) = progress.as_mut() {
            observers.push(p);
        }
        match initial {
            Some(init) => driver.run_from(optimizer, problem, init, &mut self.rng, &mut observers),
            None => driver.run(optimizer, problem, self.config.population, &mut self.rng, &mut observers),
        }
    }

    /// Summarises a run's answer `x`, certifying it (with the robot the run planned for).
    ///
    /// The summary records both what the paper could check (clear at the samples under its
    /// own term) and what the certificate proves on the continuous curve, so a report can show
    /// where the two disagree. Nodes that make no curve summarise as infeasible, of infinite
    /// length and curvature.
    pub fn summary(&self, name: &str, objective: &Objective<'a>, x: &[Real], stats: RunStats) -> RunSummary {
        let config = objective.config;
        let mut scratch = Scratch::default();
        let b = objective.evaluate(x, &mut scratch);
        let curve = objective.curve(x, &mut scratch).cloned();
        let cert = curve.as_ref().map(|c| certify(c, self.world, self.robot, &self.config.certify));
        // "Clear at the samples" is the paper's own test (f2 = 0 under its term), reported so
        // that tunnelling (clear there, colliding between samples) can be counted.
        let paper =
            Objective { config: ObjectiveConfig { collision: CollisionTerm::PaperSamples, ..config }, ..*objective };
        let sample_clear = paper.evaluate(x, &mut scratch).f2 == 0.0;
        RunSummary {
            name: name.to_string(),
            iterations: stats.iterations,
            evaluations: stats.evaluations,
            time_s: stats.started.elapsed().as_secs_f64(),
            termination: stats.termination,
            nodes: x.len() / 2,
            f1: b.f1,
            feasible: cert.as_ref().is_some_and(|c| c.feasible()),
            sample_collision_free: sample_clear,
            collision_free: cert.as_ref().is_some_and(|c| c.collision_free()),
            max_curvature: cert.as_ref().map_or(Real::INFINITY, |c| c.max_curvature),
            length: cert.as_ref().map_or(Real::INFINITY, |c| c.length),
        }
    }
}

/// The counts of a finished run, for its [`RunSummary`].
pub(super) struct RunStats {
    /// Iterations done (or, for the refinement, rounds).
    pub iterations: usize,
    /// Objective evaluations spent.
    pub evaluations: usize,
    /// When the run began (its time is measured up to the summary).
    pub started: Instant,
    /// Why it stopped.
    pub termination: Termination,
}
