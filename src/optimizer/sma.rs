//! SMA: the slime-mould algorithm of Li, Chen, Wang, Heidari and Mirjalili, "Slime mould
//! algorithm: A new method for stochastic optimization", FGCS 111 (2020) 300–323, as its
//! reference MATLAB code `SMA.m` computes it (paper-spec §5).
//!
//! Per iteration t of T: rank the population; weights W from log10 of the normalised fitness
//! (bigger for the better half); a = atanh(1 − t/T), b = 1 − t/T; each individual restarts
//! uniformly with probability z, otherwise each component either moves around the leader,
//! `X_b + vb (W X_A − X_B)` (with probability p = tanh|S_i − DF|), or contracts, `vc X`.

use super::{uniform_in, CountingProblem, Individual, Optimizer, Rng, State};
use crate::geometry::Real;
use crate::Result;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// SMA settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SmaConfig {
    /// Restart probability z: 0.03 in the original SMA, 0.3 in the paper (paper-spec A11).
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

/// The original SMA.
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
/// # Errors
/// [`crate::Error::PastBudget`] past T, before any draw.
pub(crate) fn sma_move(problem: &CountingProblem<'_>, state: &mut State, z: Real, rng: &mut Rng) -> Result<()> {
    // t/T of this iteration; past the budget this is the error, and nothing has been drawn.
    let fraction = state.fraction()?;
    let n = state.population.len();
    let dim = state.dim();

    // Step 1: SmellIndex (ascending fitness).
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| state.population[a].eval.cost.total_cmp(&state.population[b].eval.cost));
    let best_f = state.population[order[0]].eval.cost;
    let worst_f = state.population[order[n - 1]].eval.cost;

    // Step 2: weights, a fresh r per (i, j); log10 as in the reference code (paper-spec A12).
    let mut weights = vec![0.0; n * dim];
    for (rank, &i) in order.iter().enumerate() {
        let ratio = (best_f - state.population[i].eval.cost) / (best_f - worst_f + Real::MIN_POSITIVE);
        let l = (ratio + 1.0).log10();
        let sign = if rank < n / 2 { 1.0 } else { -1.0 };
        for j in 0..dim {
            weights[i * dim + j] = 1.0 + sign * rng.random::<Real>() * l;
        }
    }

    // Step 3: schedules; atanh(1 - t/T) is 0 at t = T. For T beyond about 2^52, 1 - 1/T rounds
    // to 1 and atanh to infinity, an unusable range: keep the argument below 1 (a no-op for
    // every T the CLI accepts, so results do not change).
    let a = (1.0 - fraction).min(1.0 - Real::EPSILON).atanh();
    let b = 1.0 - fraction;

    // Step 4: move. Partners X_A, X_B come from the pre-update population (as mealpy does).
    let old: Vec<Vec<Real>> = state.population.iter().map(|i| i.x.clone()).collect();
    let leader = state.leader.x.clone();
    let df = state.leader.eval.cost;
    let mut next: Vec<Vec<Real>> = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = old[i].clone();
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

    // Evaluate (possibly in parallel), then update in slot order.
    let evals = problem.evaluate_all(&next);
    for (i, (x, eval)) in next.into_iter().zip(evals).enumerate() {
        let ind = Individual { x, eval };
        accept_into_slot(state, i, ind);
    }
    Ok(())
}

/// Puts `ind` in slot `i` and updates that slot's personal best, the leader and the archive.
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
