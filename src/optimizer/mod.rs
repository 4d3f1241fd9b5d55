//! Population optimizers over box-bounded vectors: SMA, LRSMA and adaptive LRSMA.
//!
//! They know nothing about paths. The split is argmin's:
//!
//! - a [`Problem`] gives bounds and a fitness (and, optionally, a way to grow the dimension);
//! - an [`Optimizer`] (a *solver*) knows how to build a [`State`] and how to do one iteration
//!   on it, and nothing else;
//! - the [`Driver`] (argmin's `Executor`) owns the loop: the iteration count, the budget
//!   (iterations, evaluations, wall-clock time, a target cost), the counting of evaluations
//!   through [`CountingProblem`], and the [`Observer`]s, which only ever see finished
//!   iterations.
//!
//! A run therefore reads: `Driver::run` → [`Optimizer::init`] → (budget checks,
//! [`Optimizer::terminate`], [`Optimizer::next_iter`], observers) × T → [`Outcome`].
//!
//! ```
//! use slimepath::optimizer::{rng_from_seed, Driver, Eval, Problem, Sma, SmaConfig, Termination};
//!
//! /// The sphere Σ (x_i − 1)² on [-5, 5]²: its minimum is 0 at (1, 1).
//! struct Sphere;
//! impl Problem for Sphere {
//!     fn initial_dim(&self) -> usize {
//!         2
//!     }
//!     fn bounds(&self, _i: usize) -> (f64, f64) {
//!         (-5.0, 5.0)
//!     }
//!     fn evaluate(&self, x: &[f64]) -> Eval {
//!         let cost = x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
//!         Eval { cost, feasible: true, wants_growth: false }
//!     }
//! }
//!
//! let mut rng = rng_from_seed(1);
//! let out = Driver::new(200).run(&mut Sma::new(SmaConfig::original()), &Sphere, 20, &mut rng, &mut [])?;
//! assert_eq!(out.termination, Termination::MaxIterations);
//! assert_eq!(out.state.iteration, 200);
//! assert!(out.state.best.eval.cost < 1e-6);
//! // 20 for the initial population, then 20 per SMA iteration: the driver counted them.
//! assert_eq!(out.state.evaluations, 20 + 200 * 20);
//! # Ok::<(), slimepath::Error>(())
//! ```
//!
//! # Determinism
//!
//! Every random draw comes from the one generator the caller seeds ([`Rng`], PCG-64: portable,
//! so results do not shift when `rand` changes `StdRng`). Draws happen serially in a fixed
//! order, and population evaluations (optionally parallel with rayon) are pure, so a seed gives
//! bit-identical results whatever the thread count. The only non-deterministic rule is the
//! wall-clock budget, which is checked between iterations and documented as such.
//!
//! # Bounds and non-finite components
//!
//! Every vector a solver proposes is clamped into the problem's box before it is evaluated.
//! A component that is not finite (NaN or ±∞, which a Lévy step or a rotation of a huge vector
//! can produce) has no nearest point in the box, so it is put at the box's midpoint
//! `(lo + hi) / 2`: a definite, finite value that keeps the run going and the draws in step.
//! Likewise a non-finite fitness is replaced by 10¹⁸ (and the vector marked infeasible), so the
//! rank-based weights of SMA stay defined.

pub mod adaptive;
pub mod local;
pub mod lrsma;
pub mod observer;
pub mod sma;

pub use adaptive::{AdaptiveConfig, AdaptiveLrsma};
pub use lrsma::{Lrsma, LrsmaConfig};
pub use observer::{ConvergenceHistory, IterRecord, Observer};
pub use sma::{Sma, SmaConfig};

use crate::geometry::Real;
use crate::{Error, Result};
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use serde::Serialize;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The generator every optimizer draws from.
pub type Rng = rand_pcg::Pcg64;

/// A generator from a user seed.
pub fn rng_from_seed(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// The fitness a non-finite one is replaced by: huge, but finite, so ranks stay defined.
const NON_FINITE_COST: Real = 1e18;

/// Fitness of one vector, and what the problem says about it besides.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Eval {
    /// Fitness (lower is better). Finite once it has passed through [`CountingProblem`].
    pub cost: Real,
    /// The problem's own feasibility verdict (for the archive's best feasible).
    pub feasible: bool,
    /// Whether the vector should gain dimensions: it breaks a constraint the problem can fix
    /// by growing (for paths: the curvature limit, fixed by one more node). Adaptive LRSMA
    /// reads it on the leader; a problem that cannot [`grow`](Problem::grow) says `false`.
    ///
    /// It is part of the evaluation, not a separate query, because answering it needs the
    /// evaluation anyway: asking separately would cost a second, uncounted evaluation.
    pub wants_growth: bool,
}

/// What an optimizer optimizes.
///
/// Implementations must be pure: the same `x` gives the same [`Eval`], whichever thread asks.
pub trait Problem: Sync {
    /// Dimension of the initial vectors.
    fn initial_dim(&self) -> usize;
    /// Lower and upper bound of component `i` (for any dimension the problem may grow to).
    fn bounds(&self, i: usize) -> (Real, Real);
    /// Fitness of `x` (its length is the current dimension).
    fn evaluate(&self, x: &[Real]) -> Eval;
    /// `x` re-expressed with more dimensions, keeping its meaning; `None` when not supported.
    fn grow(&self, _x: &[Real]) -> Option<Vec<Real>> {
        None
    }
}

/// A [`Problem`] whose evaluations are counted: what the [`Driver`] hands to a solver, in the
/// role of argmin's `Problem` wrapper.
///
/// Solvers evaluate only through it, so [`State::evaluations`] is right by construction rather
/// than by every solver remembering to add to it. It also owns the choice of how a batch is
/// evaluated (serially or on rayon's pool): that is the driver's setting, not the solver's.
///
/// ```
/// use slimepath::optimizer::{CountingProblem, Eval, Problem};
///
/// struct Line;
/// impl Problem for Line {
///     fn initial_dim(&self) -> usize {
///         1
///     }
///     fn bounds(&self, _i: usize) -> (f64, f64) {
///         (0.0, 1.0)
///     }
///     fn evaluate(&self, x: &[f64]) -> Eval {
///         Eval { cost: x[0], feasible: true, wants_growth: false }
///     }
/// }
///
/// let counted = CountingProblem::new(&Line, true);
/// let evals = counted.evaluate_all(&[vec![0.25], vec![0.5], vec![0.75]]);
/// assert_eq!(evals[1].cost, 0.5); // results in the order of the inputs, parallel or not
/// let mut x = [f64::NAN];
/// counted.clamp(&mut x); // a non-finite component goes to the box's midpoint
/// assert_eq!(x, [0.5]);
/// assert_eq!(counted.evaluations(), 3);
/// ```
pub struct CountingProblem<'p> {
    problem: &'p dyn Problem,
    parallel: bool,
    /// Atomic because rayon may evaluate a batch from several threads; only batch sizes are
    /// added, so the total does not depend on the interleaving.
    evaluations: AtomicUsize,
}

impl<'p> CountingProblem<'p> {
    /// Wraps `problem`; batches are evaluated on rayon's pool when `parallel` (bit-identical to
    /// serial, since evaluations are pure and the results keep their order).
    pub fn new(problem: &'p dyn Problem, parallel: bool) -> Self {
        CountingProblem { problem, parallel, evaluations: AtomicUsize::new(0) }
    }

    /// Evaluations so far.
    pub fn evaluations(&self) -> usize {
        self.evaluations.load(Ordering::Relaxed)
    }

    /// The wrapped problem's initial dimension.
    pub fn initial_dim(&self) -> usize {
        self.problem.initial_dim()
    }

    /// The wrapped problem's bounds of component `i`.
    pub fn bounds(&self, i: usize) -> (Real, Real) {
        self.problem.bounds(i)
    }

    /// The wrapped problem's growth of `x` (no evaluation, so nothing is counted).
    pub fn grow(&self, x: &[Real]) -> Option<Vec<Real>> {
        self.problem.grow(x)
    }

    /// Clamps every component into the bounds; a non-finite one goes to the box's midpoint
    /// (see the [module docs](self#bounds-and-non-finite-components)).
    pub fn clamp(&self, x: &mut [Real]) {
        clamp(self.problem, x);
    }

    /// Evaluates one vector (counted), with a non-finite fitness made finite.
    pub fn evaluate(&self, x: &[Real]) -> Eval {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        evaluate(self.problem, x)
    }

    /// Evaluates many vectors (counted), in parallel when the driver says so; the order of the
    /// results is the order of `xs` either way.
    pub fn evaluate_all(&self, xs: &[Vec<Real>]) -> Vec<Eval> {
        self.evaluations.fetch_add(xs.len(), Ordering::Relaxed);
        if self.parallel {
            xs.par_iter().map(|x| evaluate(self.problem, x)).collect()
        } else {
            xs.iter().map(|x| evaluate(self.problem, x)).collect()
        }
    }
}

/// A vector with its evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Individual {
    /// Position.
    pub x: Vec<Real>,
    /// Its evaluation.
    pub eval: Eval,
}

/// Something notable in an iteration (for histories, figures and tests).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event {
    /// The elite Lévy step improved the leader (at neighbourhood `index`).
    LevyImproved {
        /// Neighbourhood index 0, 1 or 2.
        index: usize,
    },
    /// Tolerance-based stagnation fired.
    Stagnation,
    /// Rotation perturbation ran; `improved` individuals were replaced.
    Rotation {
        /// How many rotated individuals were better.
        improved: usize,
    },
    /// Metropolis accepted a worse leader.
    MetropolisWorse,
    /// A node was inserted: the dimension grew to `dim`.
    Insertion {
        /// New dimension.
        dim: usize,
    },
}

/// The optimizer state.
///
/// The population, the leader, the archive and the events belong to the solver, which
/// mutates them. `iteration`, `max_iterations` and `evaluations` belong to the [`Driver`]:
/// solvers only read them (SMA's schedules need t/T, see [`State::fraction`]).
#[derive(Debug, Clone)]
pub struct State {
    /// Current population.
    pub population: Vec<Individual>,
    /// Personal best of each population slot.
    pub personal_best: Vec<Individual>,
    /// The leader X_b with fitness DF (the Metropolis step may make it worse).
    pub leader: Individual,
    /// Elitist archive: the best ever by fitness.
    pub best: Individual,
    /// Elitist archive: the best feasible ever.
    pub best_feasible: Option<Individual>,
    /// Elitist archive: the best per dimension (ordered by dimension).
    pub best_per_dim: Vec<Individual>,
    /// Events of the last iteration.
    pub events: Vec<Event>,
    /// Driver-owned: 1-based number of the last completed iteration (0 after init).
    pub iteration: usize,
    /// Driver-owned: the iteration budget T, which drives the schedules.
    pub max_iterations: usize,
    /// Driver-owned: objective evaluations so far, as [`CountingProblem`] counted them.
    pub evaluations: usize,
}

impl State {
    /// The state of a fresh population, shared by the SMA family: `initial` is clamped into
    /// the bounds and evaluated as one batch, the leader is its best, and every individual is
    /// filed in the archive. The driver-owned fields start at 0.
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] for an empty population or vectors of different lengths.
    pub fn new(problem: &CountingProblem<'_>, mut initial: Vec<Vec<Real>>) -> Result<State> {
        let Some(dim) = initial.first().map(Vec::len) else {
            return Err(Error::config("population", "the initial population must not be empty"));
        };
        if let Some((i, x)) = initial.iter().enumerate().find(|(_, x)| x.len() != dim) {
            let reason = format!("vector {i} has {} components, vector 0 has {dim}", x.len());
            return Err(Error::config("population", reason));
        }
        for x in &mut initial {
            problem.clamp(x);
        }
        let evals = problem.evaluate_all(&initial);
        let population: Vec<Individual> =
            initial.into_iter().zip(evals).map(|(x, eval)| Individual { x, eval }).collect();
        let leader = best_of(&population).clone();
        let mut state = State {
            personal_best: population.clone(),
            best: leader.clone(),
            best_feasible: None,
            best_per_dim: Vec::new(),
            leader,
            population,
            events: Vec::new(),
            iteration: 0,
            max_iterations: 0,
            evaluations: 0,
        };
        for i in 0..state.population.len() {
            let ind = state.population[i].clone();
            state.archive(&ind);
        }
        Ok(state)
    }

    /// Current dimension.
    pub fn dim(&self) -> usize {
        self.leader.x.len()
    }

    /// Mean fitness of the population.
    pub fn mean_fitness(&self) -> Real {
        self.population.iter().map(|i| i.eval.cost).sum::<Real>() / self.population.len() as Real
    }

    /// t/T for the iteration about to run (t = `iteration + 1`): the argument of SMA's
    /// schedules `a = atanh(1 − t/T)` and `b = 1 − t/T`.
    ///
    /// # Errors
    /// [`Error::PastBudget`] when the budget is used (t > T): the schedules are undefined
    /// there (b < 0 is an empty random range), so a solver must not draw at all.
    pub fn fraction(&self) -> Result<Real> {
        if self.iteration >= self.max_iterations {
            return Err(Error::PastBudget { iteration: self.iteration + 1, max_iterations: self.max_iterations });
        }
        Ok((self.iteration + 1) as Real / self.max_iterations as Real)
    }

    /// Files `ind` in the archive.
    pub fn archive(&mut self, ind: &Individual) {
        if ind.eval.cost < self.best.eval.cost {
            self.best = ind.clone();
        }
        if ind.eval.feasible && self.best_feasible.as_ref().is_none_or(|b| ind.eval.cost < b.eval.cost) {
            self.best_feasible = Some(ind.clone());
        }
        match self.best_per_dim.iter_mut().find(|b| b.x.len() == ind.x.len()) {
            Some(b) if ind.eval.cost < b.eval.cost => *b = ind.clone(),
            Some(_) => {}
            None => {
                self.best_per_dim.push(ind.clone());
                self.best_per_dim.sort_by_key(|b| b.x.len());
            }
        }
    }
}

/// The individual of lowest fitness (the first of equals); `population` must not be empty,
/// which [`State::new`] guarantees for every state.
pub(crate) fn best_of(population: &[Individual]) -> &Individual {
    population.iter().min_by(|a, b| a.eval.cost.total_cmp(&b.eval.cost)).expect("a state's population is non-empty")
}

/// A solver: one iteration at a time. The loop, the budget and the counting live in [`Driver`].
pub trait Optimizer {
    /// Short name.
    fn name(&self) -> &'static str;

    /// Builds the initial state from `initial` (and resets the solver's own memory, such as
    /// LRSMA's stagnation counter, so a solver can be reused for another run).
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] for a population the solver cannot start from.
    fn init(&mut self, problem: &CountingProblem<'_>, initial: Vec<Vec<Real>>) -> Result<State>;

    /// Runs iteration `state.iteration + 1` of `state.max_iterations`, drawing only from `rng`
    /// and evaluating only through `problem`. It does not advance `state.iteration`: the
    /// driver does, after it returns.
    ///
    /// # Errors
    /// [`Error::PastBudget`] when `state.iteration >= state.max_iterations`; the state and the
    /// generator are then left exactly as they were.
    fn next_iter(&mut self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> Result<()>;

    /// The solver's own stopping rule (argmin's `terminate_internal` hook), asked before every
    /// iteration: `true` stops the run with [`Termination::SolverConverged`]. The SMA family
    /// has none (their schedules are defined over the whole budget), hence the default.
    fn terminate(&self, _state: &State) -> bool {
        false
    }
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// The iteration budget was used.
    MaxIterations,
    /// The evaluation budget was used.
    MaxEvaluations,
    /// The time budget was used.
    TimeLimit,
    /// The target fitness was reached.
    TargetCost,
    /// The solver's [`terminate`](Optimizer::terminate) hook said so.
    SolverConverged,
    /// An observer asked to stop.
    Observer,
}

/// The loop (argmin's `Executor`): the budget, the counting and the observers.
///
/// Before each iteration it checks, in this order: the iteration budget, the target cost, the
/// solver's [`terminate`](Optimizer::terminate) hook, the evaluation budget and the time
/// budget. The deterministic rules come first, so a time limit that never fires cannot change
/// which rule stops a run.
///
/// ```
/// use slimepath::optimizer::{rng_from_seed, Driver, Eval, Lrsma, LrsmaConfig, Problem, Termination};
/// # struct Sphere;
/// # impl Problem for Sphere {
/// #     fn initial_dim(&self) -> usize { 3 }
/// #     fn bounds(&self, _i: usize) -> (f64, f64) { (-5.0, 5.0) }
/// #     fn evaluate(&self, x: &[f64]) -> Eval {
/// #         Eval { cost: x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum(), feasible: true, wants_growth: false }
/// #     }
/// # }
///
/// // At most 1,000 evaluations, whatever T says; checked between iterations, so the last
/// // iteration may go a little past it.
/// let driver = Driver { max_evaluations: Some(1_000), ..Driver::new(10_000) };
/// let mut rng = rng_from_seed(2);
/// let out = driver.run(&mut Lrsma::new(LrsmaConfig::default())?, &Sphere, 20, &mut rng, &mut [])?;
/// assert_eq!(out.termination, Termination::MaxEvaluations);
/// assert!(out.state.evaluations >= 1_000 && out.state.evaluations < 1_000 + 40);
/// # Ok::<(), slimepath::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Driver {
    /// Iteration budget T.
    pub max_iterations: usize,
    /// Evaluation budget (checked between iterations, so the last one may overshoot by at most
    /// one iteration's evaluations).
    pub max_evaluations: Option<usize>,
    /// Wall-clock budget (checked between iterations; a documented non-deterministic cap).
    pub time_limit: Option<Duration>,
    /// Stop once the best fitness is at or below this.
    pub target_cost: Option<Real>,
    /// Evaluate populations in parallel (bit-identical to serial).
    pub parallel: bool,
}

/// The result of [`Driver::run`].
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The final state (archive included).
    pub state: State,
    /// Why it stopped.
    pub termination: Termination,
    /// Wall time.
    pub elapsed: Duration,
}

impl Driver {
    /// A driver with an iteration budget only, evaluating serially.
    pub fn new(max_iterations: usize) -> Self {
        Driver { max_iterations, max_evaluations: None, time_limit: None, target_cost: None, parallel: false }
    }

    /// Runs `optimizer` on `problem` from a uniform random population of `population` vectors
    /// (drawn from `rng` before anything else).
    ///
    /// # Errors
    /// What the solver's [`init`](Optimizer::init) or [`next_iter`](Optimizer::next_iter)
    /// return, e.g. [`Error::InvalidConfig`] for an empty population.
    pub fn run(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &dyn Problem,
        population: usize,
        rng: &mut Rng,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Outcome> {
        let initial = uniform_population(problem, problem.initial_dim(), population, rng);
        self.run_from(optimizer, problem, initial, rng, observers)
    }

    /// Runs from a given initial population.
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn run_from(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &dyn Problem,
        initial: Vec<Vec<Real>>,
        rng: &mut Rng,
        observers: &mut [&mut dyn Observer],
    ) -> Result<Outcome> {
        let started = Instant::now();
        let problem = CountingProblem::new(problem, self.parallel);
        let mut state = self.start(optimizer, &problem, initial)?;
        for o in observers.iter_mut() {
            o.on_init(&state);
        }
        let termination = loop {
            if let Some(reason) = self.stop_reason(optimizer, &state, started) {
                break reason;
            }
            self.step(optimizer, &problem, &mut state, rng)?;
            let mut stop = false;
            for o in observers.iter_mut() {
                stop |= o.on_iter(&state) == ControlFlow::Break(());
            }
            if stop {
                break Termination::Observer;
            }
        };
        for o in observers.iter_mut() {
            o.on_finish(&state, termination);
        }
        Ok(Outcome { state, termination, elapsed: started.elapsed() })
    }

    /// Initialises `optimizer` and fills in the driver's fields: the budget T, iteration 0 and
    /// the evaluations `init` spent. With [`step`](Self::step) it lets a caller run a solver
    /// one iteration at a time (as `benches/optimizer_step.rs` does) under the same rules as
    /// [`run`](Self::run), observers and stopping rules aside.
    ///
    /// # Errors
    /// What [`Optimizer::init`] returns.
    pub fn start(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &CountingProblem<'_>,
        initial: Vec<Vec<Real>>,
    ) -> Result<State> {
        let before = problem.evaluations();
        let mut state = optimizer.init(problem, initial)?;
        state.iteration = 0;
        state.max_iterations = self.max_iterations;
        state.evaluations = problem.evaluations() - before;
        Ok(state)
    }

    /// Runs one iteration: clears the events, calls [`Optimizer::next_iter`], then advances
    /// `state.iteration` and adds the evaluations it spent to `state.evaluations`.
    ///
    /// # Errors
    /// [`Error::PastBudget`] once `state.iteration` has reached `state.max_iterations` (the
    /// state and the generator untouched), and whatever the solver returns.
    pub fn step(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &CountingProblem<'_>,
        state: &mut State,
        rng: &mut Rng,
    ) -> Result<()> {
        // Checked here as well as in the solvers, so a solver that forgets cannot run past T.
        state.fraction()?;
        let before = problem.evaluations();
        state.events.clear();
        optimizer.next_iter(problem, state, rng)?;
        state.iteration += 1;
        state.evaluations += problem.evaluations() - before;
        Ok(())
    }

    /// Why the run should stop before the next iteration, if it should.
    fn stop_reason(&self, optimizer: &dyn Optimizer, state: &State, started: Instant) -> Option<Termination> {
        if state.iteration >= self.max_iterations {
            Some(Termination::MaxIterations)
        } else if self.target_cost.is_some_and(|t| state.best.eval.cost <= t) {
            Some(Termination::TargetCost)
        } else if optimizer.terminate(state) {
            Some(Termination::SolverConverged)
        } else if self.max_evaluations.is_some_and(|m| state.evaluations >= m) {
            Some(Termination::MaxEvaluations)
        } else if self.time_limit.is_some_and(|l| started.elapsed() >= l) {
            Some(Termination::TimeLimit)
        } else {
            None
        }
    }
}

/// `n` vectors drawn uniformly inside the problem's bounds (component by component, vector by
/// vector: the order of the draws is part of every seed's result).
pub fn uniform_population(problem: &dyn Problem, dim: usize, n: usize, rng: &mut Rng) -> Vec<Vec<Real>> {
    (0..n).map(|_| (0..dim).map(|i| uniform_in(problem.bounds(i), rng)).collect()).collect()
}

/// One uniform draw in `[lo, hi)`.
#[inline]
pub(crate) fn uniform_in((lo, hi): (Real, Real), rng: &mut Rng) -> Real {
    lo + rng.random::<Real>() * (hi - lo)
}

/// Clamps every component into the problem's bounds; a non-finite component goes to the
/// midpoint of its range (see the [module docs](self#bounds-and-non-finite-components)).
pub(crate) fn clamp(problem: &dyn Problem, x: &mut [Real]) {
    for (i, v) in x.iter_mut().enumerate() {
        let (lo, hi) = problem.bounds(i);
        *v = if v.is_finite() { v.clamp(lo, hi) } else { 0.5 * (lo + hi) };
    }
}

/// Evaluates one vector, uncounted, mapping a non-finite fitness to a huge finite one (so
/// rank-based weights stay defined). Solvers go through [`CountingProblem::evaluate`].
fn evaluate(problem: &dyn Problem, x: &[Real]) -> Eval {
    let mut e = problem.evaluate(x);
    if !e.cost.is_finite() {
        e.cost = NON_FINITE_COST;
        e.feasible = false;
    }
    e
}

#[cfg(test)]
pub(crate) mod testfns {
    use super::*;

    /// Sphere or Rastrigin in `dim` dimensions on [-5.12, 5.12], shifted so the optimum is not
    /// at the origin (SMA's `vc · X` move contracts towards 0, which would flatter it).
    pub struct TestFn {
        pub dim: usize,
        pub rastrigin: bool,
        pub shift: Real,
    }

    impl Problem for TestFn {
        fn initial_dim(&self) -> usize {
            self.dim
        }
        fn bounds(&self, _i: usize) -> (Real, Real) {
            (-5.12, 5.12)
        }
        fn evaluate(&self, x: &[Real]) -> Eval {
            let cost = x
                .iter()
                .map(|&v| {
                    let z = v - self.shift;
                    if self.rastrigin {
                        z * z - 10.0 * (std::f64::consts::TAU * z).cos() + 10.0
                    } else {
                        z * z
                    }
                })
                .sum();
            Eval { cost, feasible: true, wants_growth: false }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::testfns::TestFn;
    use super::*;

    fn optimizers() -> Vec<Box<dyn Optimizer>> {
        let adaptive = AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 0.9, max_dim: 8 };
        vec![
            Box::new(Sma::new(SmaConfig::default())),
            Box::new(Lrsma::new(LrsmaConfig::default()).unwrap()),
            Box::new(AdaptiveLrsma::new(adaptive).unwrap()),
        ]
    }

    /// `next_iter` past T used to panic on an empty random range (b = 1 - t/T < 0), then was a
    /// silent no-op; now it is an error that leaves everything untouched.
    #[test]
    fn next_iter_past_the_budget_is_an_error_that_changes_nothing() {
        let f = TestFn { dim: 4, rastrigin: false, shift: 0.5 };
        let driver = Driver::new(2);
        for mut opt in optimizers() {
            let name = opt.name();
            let mut rng = rng_from_seed(7);
            let problem = CountingProblem::new(&f, false);
            let initial = uniform_population(&f, 4, 6, &mut rng);
            let mut state = driver.start(opt.as_mut(), &problem, initial).unwrap();
            for _ in 0..2 {
                driver.step(opt.as_mut(), &problem, &mut state, &mut rng).unwrap();
            }
            assert_eq!(state.iteration, 2, "{name}");
            let (before, evaluations, rng_before) = (state.population.clone(), problem.evaluations(), rng.clone());
            for _ in 0..3 {
                let direct = opt.next_iter(&problem, &mut state, &mut rng);
                assert!(matches!(direct, Err(Error::PastBudget { iteration: 3, max_iterations: 2 })), "{name}");
                let stepped = driver.step(opt.as_mut(), &problem, &mut state, &mut rng);
                assert!(matches!(stepped, Err(Error::PastBudget { iteration: 3, max_iterations: 2 })), "{name}");
            }
            assert_eq!(state.iteration, 2, "{name}");
            assert_eq!(state.population, before, "{name}");
            assert_eq!(problem.evaluations(), evaluations, "{name}");
            assert_eq!(state.evaluations, evaluations, "{name}");
            assert_eq!(rng, rng_before, "{name}: the generator was drawn from");
        }
    }

    /// A budget T so large that 1 - 1/T rounds to 1 used to give atanh(1) = ∞ and an `unwrap`
    /// panic on a non-finite range in the SMA move.
    #[test]
    fn a_huge_iteration_budget_still_iterates() {
        let f = TestFn { dim: 4, rastrigin: false, shift: 0.5 };
        let driver = Driver::new(100_000_000_000_000_000);
        for mut opt in optimizers() {
            let mut rng = rng_from_seed(3);
            let problem = CountingProblem::new(&f, false);
            let initial = uniform_population(&f, 4, 6, &mut rng);
            let mut state = driver.start(opt.as_mut(), &problem, initial).unwrap();
            for _ in 0..3 {
                driver.step(opt.as_mut(), &problem, &mut state, &mut rng).unwrap();
            }
            assert_eq!(state.iteration, 3, "{}", opt.name());
            assert!(state.best.eval.cost.is_finite(), "{}", opt.name());
            assert!(state.population.iter().flat_map(|i| &i.x).all(|v| v.is_finite()), "{}", opt.name());
        }
    }

    /// The driver's count is every evaluation the solver made: for SMA exactly N per iteration
    /// plus N at init; for LRSMA the Lévy step adds 1 to 3 and a rotation N·pr = N/2.
    #[test]
    fn the_driver_counts_every_evaluation() {
        let f = TestFn { dim: 3, rastrigin: true, shift: 0.5 };
        let mut rng = rng_from_seed(11);
        let out = Driver::new(25).run(&mut Sma::new(SmaConfig::default()), &f, 8, &mut rng, &mut []).unwrap();
        assert_eq!(out.state.evaluations, 8 + 25 * 8);
        let mut history = ConvergenceHistory::default();
        let mut lrsma = Lrsma::new(LrsmaConfig::default()).unwrap();
        let out = Driver::new(25).run(&mut lrsma, &f, 8, &mut rng, &mut [&mut history]).unwrap();
        for w in history.records.windows(2) {
            let rotated = w[1].events.iter().any(|e| matches!(e, Event::Rotation { .. }));
            let levy = w[1].evaluations - w[0].evaluations - 8 - if rotated { 4 } else { 0 };
            assert!((1..=3).contains(&levy), "iteration {}: {levy} Lévy evaluations", w[1].iteration);
        }
        assert_eq!(out.state.evaluations, history.records.last().unwrap().evaluations);
    }

    /// Each budget stops the run with its own reason, and the deterministic ones in the
    /// documented order.
    #[test]
    fn each_budget_stops_the_run_with_its_reason() {
        struct Converges(usize);
        impl Optimizer for Converges {
            fn name(&self) -> &'static str {
                "converges"
            }
            fn init(&mut self, problem: &CountingProblem<'_>, initial: Vec<Vec<Real>>) -> Result<State> {
                State::new(problem, initial)
            }
            fn next_iter(&mut self, problem: &CountingProblem<'_>, state: &mut State, _: &mut Rng) -> Result<()> {
                state.fraction()?;
                problem.evaluate(&state.leader.x);
                Ok(())
            }
            fn terminate(&self, state: &State) -> bool {
                state.iteration >= self.0
            }
        }
        let f = TestFn { dim: 2, rastrigin: false, shift: 0.0 };
        let run = |driver: Driver, converge_at: usize| {
            let mut rng = rng_from_seed(1);
            let out = driver.run(&mut Converges(converge_at), &f, 4, &mut rng, &mut []).unwrap();
            (out.termination, out.state.iteration, out.state.evaluations)
        };
        assert_eq!(run(Driver::new(5), 9), (Termination::MaxIterations, 5, 4 + 5));
        assert_eq!(run(Driver::new(5), 3), (Termination::SolverConverged, 3, 4 + 3));
        let evaluations = Driver { max_evaluations: Some(6), ..Driver::new(5) };
        assert_eq!(run(evaluations, 9), (Termination::MaxEvaluations, 2, 6));
        let target = Driver { target_cost: Some(f64::INFINITY), ..Driver::new(5) };
        assert_eq!(run(target, 0), (Termination::TargetCost, 0, 4));
        let time = Driver { time_limit: Some(Duration::ZERO), ..Driver::new(5) };
        assert_eq!(run(time, 9), (Termination::TimeLimit, 0, 4));
        // An iteration budget of 0 runs no iteration, even with every other rule armed.
        let zero = Driver { target_cost: Some(f64::INFINITY), time_limit: Some(Duration::ZERO), ..Driver::new(0) };
        assert_eq!(run(zero, 0), (Termination::MaxIterations, 0, 4));
    }

    #[test]
    fn a_bad_initial_population_is_an_error() {
        let f = TestFn { dim: 2, rastrigin: false, shift: 0.0 };
        for mut opt in optimizers() {
            let mut rng = rng_from_seed(1);
            let empty = Driver::new(3).run_from(opt.as_mut(), &f, Vec::new(), &mut rng, &mut []);
            assert!(matches!(empty, Err(Error::InvalidConfig { .. })), "{}", opt.name());
            let ragged = vec![vec![0.0, 0.0], vec![1.0]];
            let ragged = Driver::new(3).run_from(opt.as_mut(), &f, ragged, &mut rng, &mut []);
            assert!(matches!(ragged, Err(Error::InvalidConfig { .. })), "{}", opt.name());
        }
    }

    /// Parallel evaluation gives the same run, bit for bit, as serial.
    #[test]
    fn parallel_evaluation_is_bit_identical() {
        let f = TestFn { dim: 4, rastrigin: true, shift: 0.5 };
        let runs = |parallel: bool| {
            let mut outs = Vec::new();
            for mut opt in optimizers() {
                let mut rng = rng_from_seed(5);
                let driver = Driver { parallel, ..Driver::new(30) };
                let out = driver.run(opt.as_mut(), &f, 12, &mut rng, &mut []).unwrap();
                outs.push((out.state.best, out.state.population, out.state.evaluations, rng));
            }
            outs
        };
        assert_eq!(runs(true), runs(false));
    }

    /// Growth: an iteration that inserts spends exactly N, plus 1 to 3 for the Lévy step, N/2
    /// if it rotated and 2N + 1 re-evaluations, all counted; the growth test itself costs
    /// nothing, since the leader's evaluation carries it.
    #[test]
    fn growth_is_triggered_by_the_leaders_evaluation_and_counted() {
        /// The shifted sphere, which wants to grow up to 6 dimensions (appending the midpoint).
        struct Growing;
        impl Problem for Growing {
            fn initial_dim(&self) -> usize {
                2
            }
            fn bounds(&self, _i: usize) -> (Real, Real) {
                (-5.0, 5.0)
            }
            fn evaluate(&self, x: &[Real]) -> Eval {
                let cost = x.iter().map(|v| (v - 1.0) * (v - 1.0)).sum();
                Eval { cost, feasible: true, wants_growth: x.len() < 6 }
            }
            fn grow(&self, x: &[Real]) -> Option<Vec<Real>> {
                Some(x.iter().copied().chain([0.0]).collect())
            }
        }
        let n = 8;
        // ρ this small makes every population mature, so growth follows the leader's verdict.
        let config = AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 1e-3, max_dim: 10 };
        let mut history = ConvergenceHistory::default();
        let mut rng = rng_from_seed(4);
        let mut opt = AdaptiveLrsma::new(config).unwrap();
        let out = Driver::new(10).run(&mut opt, &Growing, n, &mut rng, &mut [&mut history]).unwrap();
        assert_eq!(out.state.dim(), 6, "grown up to where the problem stops asking");
        let mut insertions = 0;
        for w in history.records.windows(2) {
            let rotated = w[1].events.iter().any(|e| matches!(e, Event::Rotation { .. }));
            let grew = w[1].events.iter().any(|e| matches!(e, Event::Insertion { .. }));
            insertions += usize::from(grew);
            let spent = w[1].evaluations - w[0].evaluations;
            let levy = spent - n - if rotated { n / 2 } else { 0 } - if grew { 2 * n + 1 } else { 0 };
            assert!((1..=3).contains(&levy), "iteration {}: {spent} evaluations", w[1].iteration);
        }
        assert_eq!(insertions, 4);
    }
}
