//! Population optimizers over box-bounded vectors: SMA, LRSMA and adaptive LRSMA.
//!
//! They know nothing about paths (argmin's split): a [`Problem`] gives bounds and a fitness, an
//! [`Optimizer`] does one iteration at a time on a [`State`], and the [`Driver`] owns the loop,
//! the termination rules (iterations, time budget, target cost), the seeded generator and the
//! [`Observer`]s. A problem may also offer a *growth* step (adding dimensions while keeping the
//! solution's meaning), which adaptive LRSMA uses for node insertion.
//!
//! Every random draw comes from the one generator the caller seeds ([`Rng`], PCG-64: portable,
//! so results do not shift when `rand` changes `StdRng`). Draws happen serially in a fixed
//! order, and population evaluations (optionally parallel with rayon) are pure, so a seed gives
//! bit-identical results whatever the thread count.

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
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use serde::Serialize;
use std::ops::ControlFlow;
use std::time::{Duration, Instant};

/// The generator every optimizer draws from.
pub type Rng = rand_pcg::Pcg64;

/// A generator from a user seed.
pub fn rng_from_seed(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// Fitness of one vector, and whether the problem considers it feasible.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Eval {
    /// Fitness (lower is better), always finite.
    pub cost: Real,
    /// The problem's own feasibility verdict (for the archive's best feasible).
    pub feasible: bool,
}

/// What an optimizer optimizes.
pub trait Problem: Sync {
    /// Dimension of the initial vectors.
    fn initial_dim(&self) -> usize;
    /// Lower and upper bound of component `i` (for any dimension the problem may grow to).
    fn bounds(&self, i: usize) -> (Real, Real);
    /// Fitness of `x` (its length is the current dimension).
    fn evaluate(&self, x: &[Real]) -> Eval;
    /// Whether `x` should gain dimensions (e.g. its path breaks the curvature limit).
    fn wants_growth(&self, _x: &[Real]) -> bool {
        false
    }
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

/// The optimizer state. Solvers mutate it; the driver and observers read it.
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
    /// 1-based iteration number of the last completed iteration (0 after init).
    pub iteration: usize,
    /// The iteration budget T, which drives the schedules.
    pub max_iterations: usize,
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// Events of the last iteration.
    pub events: Vec<Event>,
    /// Evaluate populations with rayon.
    pub parallel: bool,
}

impl State {
    /// Current dimension.
    pub fn dim(&self) -> usize {
        self.leader.x.len()
    }

    /// Mean fitness of the population.
    pub fn mean_fitness(&self) -> Real {
        self.population.iter().map(|i| i.eval.cost).sum::<Real>() / self.population.len() as Real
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

/// One optimizer iteration at a time; the loop lives in [`Driver`].
pub trait Optimizer {
    /// Short name.
    fn name(&self) -> &'static str;
    /// Builds the initial state from `initial` (already inside the bounds).
    fn init(&mut self, problem: &dyn Problem, initial: Vec<Vec<Real>>, max_iterations: usize, parallel: bool) -> State;
    /// Runs iteration `state.iteration + 1`.
    ///
    /// Past the budget (`state.iteration >= state.max_iterations`) it is a no-op: the schedules
    /// are only defined for t ≤ T, so the state, the generator and `state.iteration` are left
    /// exactly as they were. [`Driver`] never calls it there.
    fn next_iter(&mut self, problem: &dyn Problem, state: &mut State, rng: &mut Rng);
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// The iteration budget was used.
    MaxIterations,
    /// The time budget was used.
    TimeLimit,
    /// The target fitness was reached.
    TargetCost,
    /// An observer asked to stop.
    Observer,
}

/// The loop: termination rules, the generator and observers.
#[derive(Debug, Clone)]
pub struct Driver {
    /// Iteration budget T.
    pub max_iterations: usize,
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
    /// A driver with an iteration budget only.
    pub fn new(max_iterations: usize) -> Self {
        Driver { max_iterations, time_limit: None, target_cost: None, parallel: false }
    }

    /// Runs `optimizer` on `problem` from a uniform random population of `population` vectors.
    pub fn run(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &dyn Problem,
        population: usize,
        rng: &mut Rng,
        observers: &mut [&mut dyn Observer],
    ) -> Outcome {
        let initial = uniform_population(problem, problem.initial_dim(), population, rng);
        self.run_from(optimizer, problem, initial, rng, observers)
    }

    /// Runs from a given initial population.
    pub fn run_from(
        &self,
        optimizer: &mut dyn Optimizer,
        problem: &dyn Problem,
        initial: Vec<Vec<Real>>,
        rng: &mut Rng,
        observers: &mut [&mut dyn Observer],
    ) -> Outcome {
        let started = Instant::now();
        let mut state = optimizer.init(problem, initial, self.max_iterations, self.parallel);
        for o in observers.iter_mut() {
            o.on_init(&state);
        }
        let mut termination = Termination::MaxIterations;
        while state.iteration < self.max_iterations {
            if self.target_cost.is_some_and(|t| state.best.eval.cost <= t) {
                termination = Termination::TargetCost;
                break;
            }
            if self.time_limit.is_some_and(|l| started.elapsed() >= l) {
                termination = Termination::TimeLimit;
                break;
            }
            state.events.clear();
            optimizer.next_iter(problem, &mut state, rng);
            let mut stop = false;
            for o in observers.iter_mut() {
                stop |= o.on_iter(&state) == ControlFlow::Break(());
            }
            if stop {
                termination = Termination::Observer;
                break;
            }
        }
        for o in observers.iter_mut() {
            o.on_finish(&state, termination);
        }
        Outcome { state, termination, elapsed: started.elapsed() }
    }
}

/// `n` vectors drawn uniformly inside the problem's bounds.
pub fn uniform_population(problem: &dyn Problem, dim: usize, n: usize, rng: &mut Rng) -> Vec<Vec<Real>> {
    (0..n).map(|_| (0..dim).map(|i| uniform_in(problem.bounds(i), rng)).collect()).collect()
}

#[inline]
pub(crate) fn uniform_in((lo, hi): (Real, Real), rng: &mut Rng) -> Real {
    lo + rng.random::<Real>() * (hi - lo)
}

/// Clamps every component into the problem's bounds.
pub(crate) fn clamp(problem: &dyn Problem, x: &mut [Real]) {
    for (i, v) in x.iter_mut().enumerate() {
        let (lo, hi) = problem.bounds(i);
        *v = if v.is_finite() { v.clamp(lo, hi) } else { 0.5 * (lo + hi) };
    }
}

/// Evaluates one vector, mapping a non-finite fitness to a huge finite one (so rank-based
/// weights stay defined).
pub(crate) fn evaluate(problem: &dyn Problem, x: &[Real]) -> Eval {
    let mut e = problem.evaluate(x);
    if !e.cost.is_finite() {
        e.cost = 1e18;
        e.feasible = false;
    }
    e
}

/// Evaluates many vectors, in parallel if asked; the order of results is the order of `xs`.
pub(crate) fn evaluate_all(problem: &dyn Problem, xs: &[Vec<Real>], parallel: bool) -> Vec<Eval> {
    if parallel {
        xs.par_iter().map(|x| evaluate(problem, x)).collect()
    } else {
        xs.iter().map(|x| evaluate(problem, x)).collect()
    }
}

/// Shared initial state of the SMA family.
pub(crate) fn initial_state(
    problem: &dyn Problem,
    mut initial: Vec<Vec<Real>>,
    max_iterations: usize,
    parallel: bool,
) -> State {
    assert!(!initial.is_empty(), "the population must not be empty");
    for x in &mut initial {
        clamp(problem, x);
    }
    let evals = evaluate_all(problem, &initial, parallel);
    let population: Vec<Individual> = initial.into_iter().zip(evals).map(|(x, eval)| Individual { x, eval }).collect();
    let leader =
        population.iter().min_by(|a, b| a.eval.cost.total_cmp(&b.eval.cost)).cloned().expect("non-empty population");
    let mut state = State {
        personal_best: population.clone(),
        evaluations: population.len(),
        best: leader.clone(),
        best_feasible: None,
        best_per_dim: Vec::new(),
        leader,
        population,
        iteration: 0,
        max_iterations,
        events: Vec::new(),
        parallel,
    };
    for i in 0..state.population.len() {
        let ind = state.population[i].clone();
        state.archive(&ind);
    }
    state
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
            Eval { cost, feasible: true }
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

    /// `next_iter` past T used to panic on an empty random range (b = 1 - t/T < 0).
    #[test]
    fn next_iter_past_the_budget_is_a_no_op() {
        let f = TestFn { dim: 4, rastrigin: false, shift: 0.5 };
        for mut opt in optimizers() {
            let mut rng = rng_from_seed(7);
            let initial = uniform_population(&f, 4, 6, &mut rng);
            let mut state = opt.init(&f, initial, 2, false);
            for _ in 0..2 {
                opt.next_iter(&f, &mut state, &mut rng);
            }
            assert_eq!(state.iteration, 2, "{}", opt.name());
            let (before, evaluations, rng_before) = (state.population.clone(), state.evaluations, rng.clone());
            for _ in 0..3 {
                opt.next_iter(&f, &mut state, &mut rng);
            }
            assert_eq!(state.iteration, 2, "{}", opt.name());
            assert_eq!(state.population, before, "{}", opt.name());
            assert_eq!(state.evaluations, evaluations, "{}", opt.name());
            assert_eq!(rng, rng_before, "{}: the generator was drawn from", opt.name());
        }
    }

    /// A budget T so large that 1 - 1/T rounds to 1 used to give atanh(1) = ∞ and an `unwrap`
    /// panic on a non-finite range in the SMA move.
    #[test]
    fn a_huge_iteration_budget_still_iterates() {
        let f = TestFn { dim: 4, rastrigin: false, shift: 0.5 };
        for mut opt in optimizers() {
            let mut rng = rng_from_seed(3);
            let initial = uniform_population(&f, 4, 6, &mut rng);
            let mut state = opt.init(&f, initial, 100_000_000_000_000_000, false);
            for _ in 0..3 {
                opt.next_iter(&f, &mut state, &mut rng);
            }
            assert_eq!(state.iteration, 3, "{}", opt.name());
            assert!(state.best.eval.cost.is_finite(), "{}", opt.name());
            assert!(state.population.iter().flat_map(|i| &i.x).all(|v| v.is_finite()), "{}", opt.name());
        }
    }
}
