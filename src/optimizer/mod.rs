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
mod driver;
pub mod local;
pub mod lrsma;
pub mod observer;
pub mod sma;

pub use adaptive::{AdaptiveConfig, AdaptiveLrsma};
pub use driver::{CountingProblem, Driver, Outcome, Termination};
pub use lrsma::{Lrsma, LrsmaConfig};
pub use observer::{ConvergenceHistory, IterRecord, Observer};
pub use sma::{Sma, SmaConfig};

use crate::geometry::Real;
use crate::{Error, Result};
use rand::{RngExt, SeedableRng};
use serde::Serialize;

/// The generator every optimizer draws from.
pub type Rng = rand_pcg::Pcg64;

/// A generator from a user seed.
pub fn rng_from_seed(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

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
