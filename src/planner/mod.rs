//! The planner: decision vectors ↔ Hermite paths, the paper's procedures (paper-spec §9), and
//! the certified [`Plan`] they return.
//!
//! A decision vector holds the interleaved coordinates of the m free nodes between start and
//! goal; each is clamped to the map bounds. The optimizers see only a [`Problem`]; this module
//! builds it from an [`Objective`], runs the [`Driver`], and certifies the result on the
//! continuous curve ([`crate::certify`]). A plan is `feasible` only when that certificate says
//! so.

use crate::certify::{certify, Certificate, CertifyConfig};
use crate::cost::{Breakdown, CollisionTerm, Endpoints, Form, Objective, ObjectiveConfig, Scratch};
use crate::geometry::curve::{Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Pose, Real};
use crate::optimizer::{
    rng_from_seed, AdaptiveConfig, AdaptiveLrsma, ConvergenceHistory, Driver, Eval, Individual, Lrsma, LrsmaConfig,
    Observer, Optimizer, Problem, Rng, Sma, SmaConfig, State, Termination,
};
use crate::robot::Robot;
use crate::task::Map;
use crate::world::World;
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::time::{Duration, Instant};

mod slimepath;
mod window;

thread_local! {
    // One scratch per thread keeps evaluation allocation-free under rayon as well.
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A path-planning problem as the optimizers see it.
pub struct PathProblem<'a> {
    /// The objective.
    pub objective: Objective<'a>,
    /// Initial number of free nodes m0.
    pub initial_nodes: usize,
    /// Form used as fitness.
    pub form: Form,
}

impl PathProblem<'_> {
    /// Full breakdown of `x`.
    pub fn breakdown(&self, x: &[Real]) -> Breakdown {
        SCRATCH.with(|s| self.objective.evaluate(x, &mut s.borrow_mut()))
    }

    /// The curve of `x`.
    pub fn curve(&self, x: &[Real]) -> Option<PathCurve> {
        let mut s = Scratch::default();
        self.objective.curve(x, &mut s).cloned()
    }
}

impl Problem for PathProblem<'_> {
    fn initial_dim(&self) -> usize {
        2 * self.initial_nodes
    }

    fn bounds(&self, i: usize) -> (Real, Real) {
        let b = self.objective.world.bounds();
        if i.is_multiple_of(2) {
            (b.min.x, b.max.x)
        } else {
            (b.min.y, b.max.y)
        }
    }

    /// The configured form as fitness; feasible when the samples see neither a collision nor
    /// a curvature excess; growth wanted when the curvature limit breaks (one more node gives
    /// the curve room to turn more gently, paper-spec §7.2).
    fn evaluate(&self, x: &[Real]) -> Eval {
        let b = self.breakdown(x);
        Eval {
            cost: b.fitness(self.form),
            feasible: b.f2 == 0.0 && b.f3 == 0.0,
            wants_growth: self.objective.robot.max_curvature.is_some_and(|k| b.max_curvature > k),
        }
    }

    /// Resamples the current curve at one more node (paper-spec §7.2): uniform parameters
    /// `k/(m+1)` for uniform knots, equal arc-length fractions for chord-length knots.
    fn grow(&self, x: &[Real]) -> Option<Vec<Real>> {
        let curve = self.curve(x)?;
        let m = x.len() / 2 + 1;
        let mut out = Vec::with_capacity(2 * m);
        match self.objective.config.knots {
            Knots::Uniform => {
                for k in 1..=m {
                    let p = curve.position(k as Real / (m + 1) as Real);
                    out.extend([p.x, p.y]);
                }
            }
            Knots::ChordLength => {
                let samples = curve.sample_by_arc_length(curve.length() / (20 * (m + 1)) as Real);
                let total = samples.last()?.s;
                for k in 1..=m {
                    let s = total * k as Real / (m + 1) as Real;
                    let i = samples.partition_point(|a| a.s < s).min(samples.len() - 1);
                    out.extend([samples[i].x, samples[i].y]);
                }
            }
        }
        for (i, v) in out.iter_mut().enumerate() {
            let (lo, hi) = self.bounds(i);
            *v = v.clamp(lo, hi);
        }
        Some(out)
    }
}

/// The planning procedures, selectable by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// LRSMA, Hermite curve, fixed m, form 1, T = 30 (paper Tables 2–3).
    LrsmaHermite {
        /// Free nodes.
        m: usize,
    },
    /// SMA, Hermite curve, fixed m, form 1, T = 30.
    SmaHermite {
        /// Free nodes.
        m: usize,
    },
    /// LRSMA, cubic spline ("B-spline"), fixed m, T = 30 (paper §4.2).
    LrsmaSpline {
        /// Free nodes.
        m: usize,
    },
    /// SMA, cubic spline ("B-spline"), fixed m, T = 30 (paper §4.1).
    SmaSpline {
        /// Free nodes.
        m: usize,
    },
    /// Adaptive LRSMA, Hermite, m from 3, T = 40 (paper Tables 2–3).
    Adaptive,
    /// Curvature-constrained LRSMA: form 2, m = 3, T = 100 (paper Table 4).
    Form2,
    /// The paper's full method: adaptive run and form-2 run, the shorter feasible wins (Table 5).
    Paper,
    /// The paper's baseline final selection: LRSMA m = 3 and m = 4 runs plus the form-2 run.
    PaperBaseline,
    /// slimepath's default: adaptive LRSMA seeded from a geometric shortest path, chord-length
    /// knots, curvature-constrained fitness, then pattern-search refinement and certification
    /// with repair (see [`crate::planner`] docs).
    Slimepath,
}

impl Method {
    /// Every method name `from_name` accepts.
    pub const NAMES: &'static [&'static str] = &[
        "slimepath",
        "paper",
        "paper-baseline",
        "adaptive",
        "form2",
        "lrsma-m3",
        "lrsma-m4",
        "sma-m3",
        "sma-m4",
        "lrsma-spline-m3",
        "lrsma-spline-m4",
        "sma-spline-m3",
        "sma-spline-m4",
    ];

    /// Parses a method name (`lrsma-m3`, `sma-spline-m4`, `adaptive`, `form2`, `paper`, …).
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Method> {
        let fixed = |prefix: &str| -> Option<usize> {
            let m: usize = name.strip_prefix(prefix)?.parse().ok()?;
            (1..=32).contains(&m).then_some(m)
        };
        Ok(match name {
            "slimepath" => Method::Slimepath,
            "paper" => Method::Paper,
            "paper-baseline" => Method::PaperBaseline,
            "adaptive" => Method::Adaptive,
            "form2" => Method::Form2,
            _ => {
                if let Some(m) = fixed("lrsma-spline-m") {
                    Method::LrsmaSpline { m }
                } else if let Some(m) = fixed("sma-spline-m") {
                    Method::SmaSpline { m }
                } else if let Some(m) = fixed("lrsma-m") {
                    Method::LrsmaHermite { m }
                } else if let Some(m) = fixed("sma-m") {
                    Method::SmaHermite { m }
                } else {
                    return Err(Error::config(
                        "method",
                        format!("unknown method '{name}'; expected one of: {}", Method::NAMES.join(", ")),
                    ));
                }
            }
        })
    }

    /// The canonical name.
    pub fn name(&self) -> String {
        match self {
            Method::LrsmaHermite { m } => format!("lrsma-m{m}"),
            Method::SmaHermite { m } => format!("sma-m{m}"),
            Method::LrsmaSpline { m } => format!("lrsma-spline-m{m}"),
            Method::SmaSpline { m } => format!("sma-spline-m{m}"),
            Method::Adaptive => "adaptive".into(),
            Method::Form2 => "form2".into(),
            Method::Paper => "paper".into(),
            Method::Slimepath => "slimepath".into(),
            Method::PaperBaseline => "paper-baseline".into(),
        }
    }
}

/// Planner settings. Defaults are the paper's (paper-spec §10) except the collision term, which
/// is [`CollisionTerm::Swept`]: the paper's sample-only term lets optimizers tunnel between
/// samples, so its "best" paths are rarely collision-free on the continuous curve.
#[derive(Debug, Clone)]
pub struct PlannerConfig {
    /// The procedure.
    pub method: Method,
    /// Seed of the one generator behind every draw.
    pub seed: u64,
    /// Population size N.
    pub population: usize,
    /// Overrides every sub-run's iteration count T.
    pub iterations: Option<usize>,
    /// Iterations of the form-2 run when not overridden (the paper does not state it; A25).
    pub form2_iterations: usize,
    /// Largest node count for adaptive insertion.
    pub max_nodes: usize,
    /// Objective settings (samples, knots, collision term, weights).
    pub objective: ObjectiveConfig,
    /// LRSMA operator settings.
    pub lrsma: LrsmaConfig,
    /// Maturity threshold ρ.
    pub rho: Real,
    /// Wall-clock budget for the whole plan.
    pub time_limit: Option<Duration>,
    /// Evaluate populations with rayon (bit-identical results).
    pub parallel: bool,
    /// Certification settings.
    pub certify: CertifyConfig,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            method: Method::Slimepath,
            seed: 0,
            population: 20,
            iterations: None,
            form2_iterations: 100,
            max_nodes: 4,
            objective: ObjectiveConfig::default(),
            lrsma: LrsmaConfig::default(),
            rho: 0.9,
            time_limit: None,
            parallel: false,
            certify: CertifyConfig::default(),
        }
    }
}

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
    /// expansions and route length.
    pub route_search: Option<crate::search::SearchSummary>,
}

impl Plan {
    /// Certified collision-free, inside the bounds and within the curvature limit.
    pub fn feasible(&self) -> bool {
        self.certificate.feasible()
    }
}

/// Checks that the robot fits at the start and goal (exit code 4 in the CLI).
///
/// With a free heading, any heading that fits will do (72 are tried); a fixed heading is used as
/// given.
///
/// # Errors
/// [`Error::Endpoint`] saying which end, by how much, and against which obstacle.
pub fn check_endpoints(world: &World, robot: &Robot, endpoints: &Endpoints) -> Result<()> {
    use crate::error::Endpoint;
    let gap = (endpoints.goal - endpoints.start).length();
    if gap < 1e-6 {
        // A curve from a point to itself is a loop or a cusp, not a plan.
        return Err(Error::Endpoint {
            which: Endpoint::Goal,
            x: endpoints.goal.x,
            y: endpoints.goal.y,
            message: format!("the goal coincides with the start ({gap:.1e} m apart): nothing to plan"),
        });
    }
    let ends = [
        (Endpoint::Start, endpoints.start, endpoints.headings.start),
        (Endpoint::Goal, endpoints.goal, endpoints.headings.goal),
    ];
    for (which, p, fixed) in ends {
        let headings: Vec<Real> = match fixed {
            Some(h) => vec![h],
            None => (0..72).map(|i| i as Real * std::f64::consts::TAU / 72.0).collect(),
        };
        let bounds = world.bounds();
        let mut best: Option<(Real, String)> = None;
        for h in headings {
            let pose = Pose::new(p, h);
            let margin = bounds.inner_margin(&World::footprint_aabb(&robot.footprint, &pose));
            let (depth, obstacle) = world.penetration(&robot.footprint, &pose);
            let overlaps = world.intersects(&robot.footprint, &pose);
            if margin >= -1e-9 && !overlaps {
                best = None;
                break;
            }
            let (badness, why) = if margin < -1e-9 {
                (-margin, format!("the footprint is outside the map bounds by {:.3} m", -margin))
            } else {
                let o = obstacle.unwrap_or(0);
                let kind = world.obstacles().get(o).map(|x| x.shape.kind()).unwrap_or("?");
                (depth, format!("in collision with obstacle {o} ({kind}): penetration {depth:.3} m"))
            };
            if best.as_ref().is_none_or(|b| badness < b.0) {
                best = Some((badness, why));
            }
        }
        if let Some((_, message)) = best {
            let message = if fixed.is_none() && !robot.footprint.is_point() {
                format!("{message} (at the best of 72 headings)")
            } else {
                message
            };
            return Err(Error::Endpoint { which, x: p.x, y: p.y, message });
        }
    }
    Ok(())
}

/// The endpoints of a map ([`Map::endpoints`]).
pub fn endpoints_of(map: &Map) -> Endpoints {
    map.endpoints()
}

struct RunResult {
    summary: RunSummary,
    history: ConvergenceHistory,
    /// Answers to consider, each with the objective settings it was optimised under.
    candidates: Vec<(Individual, ObjectiveConfig)>,
}

/// A callback that sees each run's state after every iteration (progress bars, logs).
pub type ProgressFn<'p> = &'p mut dyn FnMut(&str, &State);

struct Context<'a, 'p> {
    world: &'a World,
    robot: &'a Robot,
    endpoints: Endpoints,
    config: &'a PlannerConfig,
    rng: Rng,
    deadline: Option<Instant>,
    progress: Option<ProgressFn<'p>>,
    /// What the default method's route search did, if it ran.
    route_search: Option<crate::search::SearchSummary>,
}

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
    fn objective(&self, interpolation: Interpolation) -> Objective<'a> {
        Objective {
            world: self.world,
            robot: self.robot,
            endpoints: self.endpoints,
            config: ObjectiveConfig { interpolation, ..self.config.objective },
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn run(
        &mut self,
        name: &str,
        optimizer: &mut dyn Optimizer,
        m: usize,
        form: Form,
        interpolation: Interpolation,
        iterations: usize,
        pick: Pick,
    ) -> Result<RunResult> {
        let objective = self.objective(interpolation);
        self.run_with(name, optimizer, objective, m, form, iterations, pick, None)
    }

    /// The paper's adaptive run: adaptive LRSMA, m from 3, T = 40, form 1 (paper-spec §9.2).
    fn adaptive_run(&mut self, name: &str) -> Result<RunResult> {
        let c = self.config;
        let adaptive = AdaptiveConfig { lrsma: c.lrsma, rho: c.rho, max_dim: 2 * c.max_nodes.max(3) };
        let mut optimizer = AdaptiveLrsma::new(adaptive)?;
        self.run(name, &mut optimizer, 3, Form::One, Interpolation::Pchip, 40, Pick::BestFeasibleElseFinalDim)
    }

    /// The paper's curvature-constrained run: LRSMA, m = 3, form 2 (paper-spec §9.3).
    fn form2_run(&mut self, name: &str) -> Result<RunResult> {
        let c = self.config;
        let mut optimizer = Lrsma::new(c.lrsma)?;
        self.run(name, &mut optimizer, 3, Form::Two, Interpolation::Pchip, c.form2_iterations, Pick::Best)
    }

    /// Runs `optimizer` on `objective`, from `initial` or a uniform random population.
    #[allow(clippy::too_many_arguments)]
    fn run_with(
        &mut self,
        name: &str,
        optimizer: &mut dyn Optimizer,
        objective: Objective<'a>,
        m: usize,
        form: Form,
        iterations: usize,
        pick: Pick,
        initial: Option<Vec<Vec<Real>>>,
    ) -> Result<RunResult> {
        let started = Instant::now();
        let config = objective.config;
        let problem = PathProblem { objective, initial_nodes: m, form };
        let driver = Driver {
            max_iterations: self.config.iterations.unwrap_or(iterations),
            max_evaluations: None,
            time_limit: self.deadline.map(|d| d.saturating_duration_since(Instant::now())),
            target_cost: None,
            parallel: self.config.parallel,
        };
        let mut history = ConvergenceHistory::default();
        let out = match self.progress.as_mut() {
            Some(f) => {
                let mut p = ProgressObserver { name, f };
                let mut observers: [&mut dyn Observer; 2] = [&mut history, &mut p];
                match initial {
                    Some(init) => driver.run_from(optimizer, &problem, init, &mut self.rng, &mut observers),
                    None => driver.run(optimizer, &problem, self.config.population, &mut self.rng, &mut observers),
                }
            }
            None => {
                let mut observers: [&mut dyn Observer; 1] = [&mut history];
                match initial {
                    Some(init) => driver.run_from(optimizer, &problem, init, &mut self.rng, &mut observers),
                    None => driver.run(optimizer, &problem, self.config.population, &mut self.rng, &mut observers),
                }
            }
        }?;
        let candidates = pick.candidates(&out.state);
        let chosen = candidates.first().cloned().unwrap_or_else(|| out.state.best.clone());
        let summary = self.summary(
            name,
            &objective,
            &chosen.x,
            (out.state.iteration, out.state.evaluations),
            started,
            out.termination,
        );
        Ok(RunResult { summary, history, candidates: candidates.into_iter().map(|c| (c, config)).collect() })
    }

    /// Summarises a run's answer `x`, certifying it.
    fn summary(
        &self,
        name: &str,
        objective: &Objective<'a>,
        x: &[Real],
        (iterations, evaluations): (usize, usize),
        started: Instant,
        termination: Termination,
    ) -> RunSummary {
        let config = objective.config;
        let mut scratch = Scratch::default();
        let b = objective.evaluate(x, &mut scratch);
        let curve = objective.curve(x, &mut scratch).cloned();
        let cert = curve.as_ref().map(|c| certify(c, self.world, self.robot, &self.config.certify));
        let paper =
            Objective { config: ObjectiveConfig { collision: CollisionTerm::PaperSamples, ..config }, ..*objective };
        let sample_clear = paper.evaluate(x, &mut scratch).f2 == 0.0;
        RunSummary {
            name: name.to_string(),
            iterations,
            evaluations,
            time_s: started.elapsed().as_secs_f64(),
            termination,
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

/// Which archived solution a procedure returns.
#[derive(Clone, Copy)]
enum Pick {
    /// The best by fitness (fixed-m runs, form 2).
    Best,
    /// The best sampled-feasible, else the best at the final dimension (adaptive, A23).
    BestFeasibleElseFinalDim,
}

impl Pick {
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

/// Plans a path on `map` for `robot`.
///
/// # Errors
/// [`Error::Endpoint`] when the robot does not fit at the start or goal, and
/// [`Error::InvalidConfig`] for bad settings. Running out of budget is not an error: the plan
/// comes back with `feasible() == false`.
pub fn plan(map: &Map, robot: &Robot, config: &PlannerConfig) -> Result<Plan> {
    plan_in(&map.world, robot, endpoints_of(map), config)
}

/// [`plan`] on a world and endpoints directly.
///
/// # Errors
/// As [`plan`].
pub fn plan_in(world: &World, robot: &Robot, endpoints: Endpoints, config: &PlannerConfig) -> Result<Plan> {
    plan_observed(world, robot, endpoints, config, None)
}

/// [`plan_in`] with a progress callback, called after every iteration of every run.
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
    if config.population < 2 {
        return Err(Error::config("population", "must be at least 2"));
    }
    if config.objective.samples < 2 {
        return Err(Error::config("samples", "must be at least 2"));
    }
    check_endpoints(world, robot, &endpoints)?;
    let started = Instant::now();
    // A footprint of many pieces (a car with swept front wheels has six) costs several times
    // more per evaluation than one convex polygon. Where its convex cover is barely larger, the
    // default method searches and refines with the cover, which is conservative; the final
    // selection (`finish`) still certifies every candidate with the footprint itself.
    let cover = if config.method == Method::Slimepath { planning_cover(robot) } else { None };
    // The cover may not fit where the footprint starts or ends; then plan with the footprint.
    let cover = cover.filter(|c| check_endpoints(world, c, &endpoints).is_ok());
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
    };
    let lrsma = || Lrsma::new(config.lrsma);
    let sma = Sma::new(SmaConfig { z: config.lrsma.z });
    use Interpolation::{CubicSpline, Pchip};
    let runs: Vec<RunResult> = match config.method {
        Method::LrsmaHermite { m } => vec![ctx.run("lrsma", &mut lrsma()?, m, Form::One, Pchip, 30, Pick::Best)?],
        Method::SmaHermite { m } => vec![ctx.run("sma", &mut sma.clone(), m, Form::One, Pchip, 30, Pick::Best)?],
        Method::LrsmaSpline { m } => {
            vec![ctx.run("lrsma-spline", &mut lrsma()?, m, Form::One, CubicSpline, 30, Pick::Best)?]
        }
        Method::SmaSpline { m } => {
            vec![ctx.run("sma-spline", &mut sma.clone(), m, Form::One, CubicSpline, 30, Pick::Best)?]
        }
        Method::Adaptive => vec![ctx.adaptive_run("adaptive")?],
        Method::Form2 => vec![ctx.form2_run("form2")?],
        Method::Paper => vec![ctx.adaptive_run("adaptive")?, ctx.form2_run("form2")?],
        Method::PaperBaseline => vec![
            ctx.run("lrsma-m3", &mut lrsma()?, 3, Form::One, Pchip, 30, Pick::Best)?,
            ctx.run("lrsma-m4", &mut lrsma()?, 4, Form::One, Pchip, 30, Pick::Best)?,
            ctx.form2_run("form2")?,
        ],
        Method::Slimepath => slimepath::run(&mut ctx)?,
    };
    Ok(finish(&ctx, robot, config.method.name(), runs, started))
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

/// Final selection (paper-spec §9.4): among the runs' certified-feasible answers keep the
/// shortest; with none feasible, the best attempt (fewest violations, then shortest).
fn finish(ctx: &Context<'_, '_>, robot: &Robot, method: String, runs: Vec<RunResult>, started: Instant) -> Plan {
    let mut best: Option<(bool, Real, Individual, ObjectiveConfig, Certificate, PathCurve)> = None;
    for run in &runs {
        for (cand, config) in &run.candidates {
            let objective = Objective { config: *config, ..ctx.objective(config.interpolation) };
            let mut scratch = Scratch::default();
            let Some(curve) = objective.curve(&cand.x, &mut scratch).cloned() else { continue };
            let cert = certify(&curve, ctx.world, robot, &ctx.config.certify);
            let feasible = cert.feasible();
            let better = match &best {
                None => true,
                Some((bf, bl, ..)) => (feasible && !bf) || (feasible == *bf && cert.length < *bl),
            };
            if better {
                best = Some((feasible, cert.length, cand.clone(), *config, cert, curve));
            }
        }
    }
    let (_, _, chosen, config, _, curve) = best.expect("every run yields at least one candidate");
    // Once more with the clearance bound refined, for the report (the verdict is the same: the
    // refinement only adds clearance queries between proven-clear steps).
    let certificate = certify(&curve, ctx.world, robot, &ctx.config.certify.reporting());
    let objective = Objective { config, ..ctx.objective(config.interpolation) };
    let breakdown = objective.evaluate(&chosen.x, &mut Scratch::default());
    Plan {
        method,
        seed: ctx.config.seed,
        nodes: chosen.x.chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect(),
        endpoints: ctx.endpoints,
        curve,
        certificate,
        breakdown,
        iterations: runs.iter().map(|r| r.summary.iterations).sum(),
        evaluations: runs.iter().map(|r| r.summary.evaluations).sum(),
        history: runs.iter().map(|r| (r.summary.name.clone(), r.history.clone())).collect(),
        runs: runs.into_iter().map(|r| r.summary).collect(),
        planning_time: started.elapsed(),
        curvature_limit: ctx.robot.max_curvature,
        knots: config.knots,
        interpolation: config.interpolation,
        route_search: ctx.route_search.clone(),
    }
}
