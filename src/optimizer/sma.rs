//! SMA: the slime-mould algorithm of Li, Chen, Wang, Heidari and Mirjalili, "Slime mould
//! algorithm: A new method for stochastic optimization", FGCS 111 (2020) 300–323, as its
//! reference MATLAB code `SMA.m` computes it (paper-spec §5; paper-spec is
//! `docs/paper-spec.md`).
//!
//! The picture behind it: a slime mould spreads over food sources, thickening the veins that
//! lead to good food and letting the others wither. In the algorithm the population are points
//! of the plasmodium, the fitness is the food's quality, and each point moves either towards
//! the best food found so far (the *leader* X_b) along a vein whose thickness is the weight W,
//! or contracts towards where it is, with a step that shrinks as the run goes on.
//!
//! Per iteration t of T:
//!
//! 1. Rank the population by fitness (the *smell index*).
//! 2. Weights `W = 1 ± r · log10((best − S_i)/(best − worst) + 1)` per component, `+` for the
//!    better half and `−` for the worse, with a fresh `r ~ U(0, 1)` each.
//! 3. Schedules `a = atanh(1 − t/T)` and `b = 1 − t/T`, both shrinking to 0 at t = T: early
//!    moves explore, late ones refine.
//! 4. Each individual restarts uniformly in the box with probability z. Otherwise each of its
//!    components, with probability `p = tanh|S_i − DF|` (DF: the leader's fitness), moves
//!    around the leader, `X_b + vb (W X_A − X_B)` with `vb ~ U(−a, a)` and two random partners
//!    X_A, X_B; else it contracts, `vc X` with `vc ~ U(−b, b)`. An individual far worse than
//!    the leader (p ≈ 1) is pulled to it; one nearly as good (p ≈ 0) searches where it is.
//! 5. Clamp, evaluate the whole population as one batch, and update each slot's personal
//!    best, the leader and the archive.
//!
//! ```
//! use slimepath::optimizer::{rng_from_seed, Driver, Eval, Problem, Sma, SmaConfig};
//!
//! /// Rastrigin in 2-D, shifted to (0.5, 0.5): 0 there, and a local minimum at every other
//! /// point of the integer grid around it.
//! struct Rastrigin;
//! impl Problem for Rastrigin {
//!     fn initial_dim(&self) -> usize {
//!         2
//!     }
//!     fn bounds(&self, _i: usize) -> (f64, f64) {
//!         (-5.12, 5.12)
//!     }
//!     fn evaluate(&self, x: &[f64]) -> Eval {
//!         let tau = std::f64::consts::TAU;
//!         let cost = x.iter().map(|v| (v - 0.5).powi(2) - 10.0 * (tau * (v - 0.5)).cos() + 10.0).sum();
//!         Eval { cost, feasible: true, wants_growth: false }
//!     }
//! }
//!
//! let mut rng = rng_from_seed(3);
//! let out = Driver::new(300).run(&mut Sma::new(SmaConfig::original()), &Rastrigin, 30, &mut rng, &mut [])?;
//! // Out of the ~100 local minima in the box, it found the global one.
//! assert!(out.state.best.eval.cost < 1e-4, "{}", out.state.best.eval.cost);
//! assert!(out.state.best.x.iter().all(|v| (v - 0.5).abs() < 1e-3));
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::{uniform_in, CountingProblem, Individual, Optimizer, Rng, State};
use crate::geometry::Real;
use crate::Result;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// SMA settings. SMA has a single parameter of its own; the population size and T are the
/// driver's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SmaConfig {
    /// Restart probability z: 0.03 in the original SMA, 0.3 in the paper (paper-spec A11).
    /// A larger z keeps more of the population exploring the whole box, at the price of
    /// slower convergence around the leader.
    pub z: Real,
}

impl Default for SmaConfig {
    fn default() -> Self {
        SmaConfig { z: 0.3 }
    }
}

impl SmaConfig {
    /// The original algorithm's z = 0.03.
    pub fn original() -> Self {
        SmaConfig { z: 0.03 }
    }

    /// Sets z, which must lie in [0, 1].
    ///
    /// # Errors
    /// [`crate::Error::InvalidConfig`] when it does not.
    pub fn with_z(mut self, z: Real) -> crate::Result<Self> {
        if !(0.0..=1.0).contains(&z) {
            return Err(crate::Error::config("z", format!("must lie in [0, 1], got {z}")));
        }
        self.z = z;
        Ok(self)
    }
}

/// The original SMA, as a solver for the [`Driver`](super::Driver).
///
/// It keeps no state of its own between iterations: everything it needs (the population, the
/// leader, t/T) is in the [`State`].
#[derive(Debug, Clone, Default)]
pub struct Sma {
    /// Settings.
    pub config: SmaConfig,
}

impl Sma {
    /// SMA with the given settings.
    pub fn new(config: SmaConfig) -> Self {
        Sma { config }
    }
}

impl Optimizer for Sma {
    fn name(&self) -> &'static str {
        "sma"
    }

    fn init(&mut self, problem: &CountingProblem<'_>, initial: Vec<Vec<Real>>) -> Result<State> {
        State::new(problem, initial)
    }

    fn next_iter(&mut self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> Result<()> {
        sma_move(problem, state, self.config.z, rng)
    }
}

/// One SMA move of the whole population, its evaluation, and the leader/pbest/archive updates
/// (paper-spec §8, Steps 4–5 and 2–3). Shared by SMA, LRSMA and adaptive LRSMA.
///
/// The draws happen in a fixed order (every weight, then individual by individual), all
/// before the population is evaluated as one batch: that order is what makes a seed's result
/// independent of how the batch is evaluated.
///
/// # Errors
/// [`crate::Error::PastBudget`] past T, before any draw.
pub(crate) fn sma_move(problem: &CountingProblem<'_>, state: &mut State, z: Real, rng: &mut Rng) -> Result<()> {
    // t/T of this iteration; past the budget this is the error, and nothing has been drawn.
    let fraction = state.fraction()?;
    let weights = smell_weights(state, rng);
    // Step 3: the schedules; atanh(1 − t/T) is 0 at t = T. For T beyond about 2^52, 1 − 1/T
    // rounds to 1 and atanh to infinity, an unusable range, so the argument is kept below 1
    // (which changes nothing for any smaller T).
    let a = (1.0 - fraction).min(1.0 - Real::EPSILON).atanh();
    let b = 1.0 - fraction;
    let next = moved(problem, state, &weights, (a, b, z), rng);
    // Evaluate (possibly in parallel), then update in slot order.
    let evals = problem.evaluate_all(&next);
    for (i, (x, eval)) in next.into_iter().zip(evals).enumerate() {
        let ind = Individual { x, eval };
        accept_into_slot(state, i, ind);
    }
    Ok(())
}

/// Steps 1–2: the weights W, row-major by individual (`n × dim`), from the population's ranks.
/// A fresh r per (individual, component); log10 as in the reference code (paper-spec A12).
fn smell_weights(state: &State, rng: &mut Rng) -> Vec<Real> {
    let n = state.population.len();
    let dim = state.dim();
    // Step 1: SmellIndex (ascending fitness).
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| state.population[a].eval.cost.total_cmp(&state.population[b].eval.cost));
    let best_f = state.population[order[0]].eval.cost;
    let worst_f = state.population[order[n - 1]].eval.cost;
    // Step 2: the better half's veins thicken (W > 1), the worse half's thin (W < 1).
    let mut weights = vec![0.0; n * dim];
    for (rank, &i) in order.iter().enumerate() {
        let ratio = (best_f - state.population[i].eval.cost) / (best_f - worst_f + Real::MIN_POSITIVE);
        let l = (ratio + 1.0).log10();
        let sign = if rank < n / 2 { 1.0 } else { -1.0 };
        for j in 0..dim {
            weights[i * dim + j] = 1.0 + sign * rng.random::<Real>() * l;
        }
    }
    weights
}

/// Step 4: every individual's new position, clamped: a uniform restart with probability `z`,
/// else per component the approach to the leader or the contraction (see the module docs),
/// with the schedules `a` and `b`. Partners X_A, X_B come from the pre-update population (as
/// mealpy does), so the order of the slots does not matter.
fn moved(
    problem: &CountingProblem<'_>,
    state: &State,
    weights: &[Real],
    (a, b, z): (Real, Real, Real),
    rng: &mut Rng,
) -> Vec<Vec<Real>> {
    let n = state.population.len();
    let dim = state.dim();
    let old: Vec<&[Real]> = state.population.iter().map(|i| i.x.as_slice()).collect();
    let leader = &state.leader.x;
    let df = state.leader.eval.cost;
    let mut next: Vec<Vec<Real>> = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = old[i].to_vec();
        if rng.random::<Real>() < z {
            for (j, v) in x.iter_mut().enumerate() {
                *v = uniform_in(problem.bounds(j), rng);
            }
        } else {
            let p = (state.population[i].eval.cost - df).abs().tanh();
            for j in 0..dim {
                let vb = rng.random_range(-a..=a);
                let vc = rng.random_range(-b..=b);
                let r: Real = rng.random();
                let ia = rng.random_range(0..n);
                let ib = rng.random_range(0..n);
                x[j] =
                    if r < p { leader[j] + vb * (weights[i * dim + j] * old[ia][j] - old[ib][j]) } else { vc * x[j] };
            }
        }
        problem.clamp(&mut x);
        next.push(x);
    }
    next
}

/// Puts `ind` in slot `i` and updates that slot's personal best, the leader and the archive.
/// The leader only ever improves here; LRSMA's Metropolis step is what may make it worse.
pub(crate) fn accept_into_slot(state: &mut State, i: usize, ind: Individual) {
    if ind.eval.cost < state.personal_best[i].eval.cost {
        state.personal_best[i] = ind.clone();
    }
    if ind.eval.cost < state.leader.eval.cost {
        state.leader = ind.clone();
    }
    state.archive(&ind);
    state.population[i] = ind;
}

#[cfg(test)]
mod tests {
    use super::super::testfns::TestFn;
    use super::super::{rng_from_seed, Driver};
    use super::*;

    #[test]
    fn sma_converges_on_the_shifted_sphere() {
        let f = TestFn { dim: 6, rastrigin: false, shift: 1.3 };
        for seed in 0..5 {
            let mut rng = rng_from_seed(seed);
            let out = Driver::new(300).run(&mut Sma::new(SmaConfig::original()), &f, 30, &mut rng, &mut []).unwrap();
            assert!(out.state.best.eval.cost < 1e-3, "seed {seed}: {}", out.state.best.eval.cost);
        }
    }

    #[test]
    fn sma_escapes_rastrigin_local_minima() {
        // Rastrigin in 4-D has ~10^4 local minima in the box; reaching within 1e-3 of the global
        // optimum requires more than local search.
        let f = TestFn { dim: 4, rastrigin: true, shift: 0.5 };
        let mut solved = 0;
        for seed in 0..5 {
            let mut rng = rng_from_seed(seed);
            let out = Driver::new(500).run(&mut Sma::new(SmaConfig::original()), &f, 40, &mut rng, &mut []).unwrap();
            if out.state.best.eval.cost < 1e-3 {
                solved += 1;
            }
        }
        assert!(solved >= 4, "solved {solved}/5");
    }

    #[test]
    fn z_outside_unit_interval_is_rejected() {
        assert!(SmaConfig::default().with_z(1.5).is_err());
        assert!(SmaConfig::default().with_z(0.03).is_ok());
    }
}
