//! The loop (argmin's `Executor`) and what it hands to solvers: [`Driver`], its
//! [`Termination`] reasons and [`Outcome`], and the counting wrapper [`CountingProblem`].
//!
//! The split of duties: a solver ([`Optimizer`]) knows how to do one iteration; the driver
//! decides whether there is to be another (the budget), keeps count (iterations, and through
//! the wrapper every evaluation), and lets the [`Observer`]s see each finished iteration.
//! Nothing a solver does can skip the count, and nothing an observer does can change the state.

use super::{uniform_population, Eval, Observer, Optimizer, Problem, Rng, State};
use crate::geometry::Real;
use crate::Result;
use rayon::prelude::*;
use serde::Serialize;
use std::ops::ControlFlow;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The fitness a non-finite one is replaced by: huge, but finite, so ranks stay defined.
const NON_FINITE_COST: Real = 1e18;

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
    /// (see the [module docs](super#bounds-and-non-finite-components)).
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
    /// return, e.g. [`crate::Error::InvalidConfig`] for an empty population.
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
    /// [`crate::Error::PastBudget`] once `state.iteration` has reached `state.max_iterations` (the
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

/// Clamps every component into the problem's bounds; a non-finite component goes to the
/// midpoint of its range (see the [module docs](super#bounds-and-non-finite-components)).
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
mod tests {
    use super::super::testfns::TestFn;
    use super::super::*;
    use super::*;

    fn optimizers() -> Vec<Box<dyn Optimizer>> {
        let adaptive = AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 0.9, max_dim: 8 };
        vec![
            Box::new(Sma::new(SmaConfig::default())),
            Box::new(Lrsma::new(LrsmaConfig::default()).unwrap()),
            Box::new(AdaptiveLrsma::new(adaptive).unwrap()),
        ]
    }

    /// Past T the schedules are undefined (b = 1 − t/T < 0 is an empty random range), so
    /// `next_iter` there, called directly or through the driver, is an error that leaves the
    /// state, the count and the generator untouched.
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

    /// A budget T so large that 1 − 1/T rounds to 1 would make atanh(1 − t/T) infinite, a
    /// range nothing can be drawn from: the solvers still iterate, with finite results.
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
