//! Adaptive LRSMA (paper-spec §7, `docs/paper-spec.md`): LRSMA plus personal bests,
//! Hamming-closeness population maturity, and dimension growth (node insertion) when the
//! leader breaks a constraint the problem can fix by growing, and the population has matured.
//!
//! Why grow? With few nodes a path is short to describe and quick to optimise, but it may be
//! unable to turn gently enough round an obstacle; more nodes give it the freedom. Adaptive
//! LRSMA starts small and adds a node only when both conditions hold:
//!
//! - **the leader asks for it**: its evaluation says [`wants_growth`](super::Eval::wants_growth)
//!   (for paths: the curvature limit breaks), and
//! - **the population has matured**: it has converged on one solution at this size, so
//!   searching longer at this size would only repeat itself.
//!
//! Maturity: rows `[X_i, pbest_i]` are normalised globally to [0, 1]; the closeness of two rows
//! is `1 − mean |Q_f − Q_g|`; A is the mean over all pairs, and the population is mature when
//! `A / ρ > 1`. On growth every individual, personal best and the leader are re-expressed by the
//! problem (for paths: the current curve resampled with one more node, so no shape is lost),
//! re-evaluated (2N + 1 evaluations), and the stagnation state reset.
//!
//! ```
//! use slimepath::optimizer::{rng_from_seed, AdaptiveConfig, AdaptiveLrsma, Driver, Eval, LrsmaConfig, Problem};
//!
//! /// A toy problem that can grow: Σ (x_i − 1)², which asks for more dimensions while it has
//! /// fewer than 4; growing appends a 0 (the value its meaning does not change for).
//! struct Growing;
//! impl Problem for Growing {
//!     fn initial_dim(&self) -> usize {
//!         2
//!     }
//!     fn bounds(&self, _i: usize) -> (f64, f64) {
//!         (-5.0, 5.0)
//!     }
//!     fn evaluate(&self, x: &[f64]) -> Eval {
//!         let cost = x.iter().map(|v| (v - 1.0).powi(2)).sum();
//!         Eval { cost, feasible: true, wants_growth: x.len() < 4 }
//!     }
//!     fn grow(&self, x: &[f64]) -> Option<Vec<f64>> {
//!         Some(x.iter().copied().chain([0.0]).collect())
//!     }
//! }
//!
//! // max_dim caps the growth; ρ is the maturity threshold.
//! let config = AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 0.8, max_dim: 6 };
//! let mut rng = rng_from_seed(5);
//! let out = Driver::new(60).run(&mut AdaptiveLrsma::new(config)?, &Growing, 20, &mut rng, &mut [])?;
//! assert_eq!(out.state.dim(), 4, "grown twice, then the problem stopped asking");
//! // The archive keeps the best of every dimension it visited.
//! let dims: Vec<usize> = out.state.best_per_dim.iter().map(|b| b.x.len()).collect();
//! assert_eq!(dims, [2, 3, 4]);
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::lrsma::{LrsmaConfig, Operators, StagnationDetector};
use super::sma::sma_move;
use super::{CountingProblem, Event, Individual, Optimizer, Rng, State};
use crate::geometry::Real;
use crate::Result;
use serde::{Deserialize, Serialize};

/// Adaptive LRSMA settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AdaptiveConfig {
    /// The LRSMA operators.
    pub lrsma: LrsmaConfig,
    /// Maturity threshold ρ in (0, 1] (the paper uses 0.8 to 1): the population must be at
    /// least this close (mean pairwise Hamming closeness) before it may grow. Lower grows
    /// sooner.
    pub rho: Real,
    /// Largest dimension growth may reach (2 · m_max for paths). Growth adds one node, two
    /// dimensions, at a time, so it stops at the last size that fits.
    pub max_dim: usize,
}

impl Default for AdaptiveConfig {
    fn default() -> Self {
        AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 0.9, max_dim: 8 }
    }
}

/// Mean pairwise Hamming closeness A of rows `[x_i, pbest_i]` (paper-spec §7.1), in [0, 1]:
/// 1 when every row is the same, lower the more they spread over the range the rows span.
/// A population of one, or one where every value is equal, counts as fully mature (1).
///
/// ```
/// use slimepath::optimizer::adaptive::hamming_closeness;
/// use slimepath::optimizer::{Eval, Individual};
///
/// let ind = |x: Vec<f64>| Individual { x, eval: Eval { cost: 0.0, feasible: true, wants_growth: false } };
/// let same = vec![ind(vec![1.0, 2.0]), ind(vec![1.0, 2.0])];
/// assert_eq!(hamming_closeness(&same, &same), 1.0);
/// // Two rows at opposite ends of the range [0, 1] in every component are as far apart as
/// // rows can be.
/// let apart = vec![ind(vec![0.0, 0.0]), ind(vec![1.0, 1.0])];
/// assert_eq!(hamming_closeness(&apart, &apart), 0.0);
/// ```
pub fn hamming_closeness(population: &[Individual], personal_best: &[Individual]) -> Real {
    let n = population.len();
    if n < 2 {
        return 1.0;
    }
    let rows: Vec<Vec<Real>> =
        population.iter().zip(personal_best).map(|(p, b)| p.x.iter().chain(&b.x).copied().collect()).collect();
    let (lo, hi) = rows.iter().flatten().fold((Real::INFINITY, Real::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    if hi - lo <= 0.0 {
        return 1.0;
    }
    let u = rows[0].len() as Real;
    let mut total = 0.0;
    let mut pairs = 0usize;
    for f in 0..n {
        for g in f + 1..n {
            let diff: Real = rows[f].iter().zip(&rows[g]).map(|(a, b)| (a - b).abs()).sum::<Real>() / (hi - lo);
            total += 1.0 - diff / u;
            pairs += 1;
        }
    }
    total / pairs as Real
}

/// Adaptive LRSMA, as a solver for the [`Driver`](super::Driver): an LRSMA iteration, then
/// the growth test on the leader (see the module docs).
#[derive(Debug, Clone)]
pub struct AdaptiveLrsma {
    /// The settings (validated).
    config: AdaptiveConfig,
    /// The LRSMA operators and their stagnation memory.
    ops: Operators,
}

impl AdaptiveLrsma {
    /// Adaptive LRSMA with the given settings.
    ///
    /// # Errors
    /// [`crate::Error::InvalidConfig`] for an out-of-range setting.
    pub fn new(config: AdaptiveConfig) -> crate::Result<Self> {
        config.lrsma.validate()?;
        if !(config.rho > 0.0 && config.rho <= 1.0) {
            return Err(crate::Error::config("rho", "must lie in (0, 1]"));
        }
        Ok(AdaptiveLrsma { ops: Operators::new(config.lrsma), config })
    }

    /// Grows every individual, personal best and the leader, and re-evaluates them as one
    /// batch; false (and nothing changed) when the problem cannot grow one of them.
    ///
    /// The re-expressed leader is filed in the archive like the rest, but then the best of the
    /// new population takes its place if better: resampling may have cost the old leader some
    /// fitness, and the leader should be the best at the current size.
    fn grow(&mut self, problem: &CountingProblem<'_>, state: &mut State) -> bool {
        let grow_all =
            |inds: &[Individual]| -> Option<Vec<Vec<Real>>> { inds.iter().map(|i| problem.grow(&i.x)).collect() };
        let (Some(pop), Some(pb), Some(leader)) =
            (grow_all(&state.population), grow_all(&state.personal_best), problem.grow(&state.leader.x))
        else {
            return false;
        };
        let n = pop.len();
        let mut all = pop;
        all.extend(pb);
        all.push(leader);
        let evals = problem.evaluate_all(&all);
        let mut inds: Vec<Individual> = all.into_iter().zip(evals).map(|(x, eval)| Individual { x, eval }).collect();
        let leader = inds.pop().expect("leader");
        let pbest = inds.split_off(n);
        state.population = inds;
        state.personal_best = pbest;
        state.leader = leader;
        for i in 0..n {
            let (p, b) = (state.population[i].clone(), state.personal_best[i].clone());
            state.archive(&p);
            state.archive(&b);
        }
        let l = state.leader.clone();
        state.archive(&l);
        // The resampled leader may not be the best of the new dimension.
        for i in 0..n {
            if state.population[i].eval.cost < state.leader.eval.cost {
                state.leader = state.population[i].clone();
            }
        }
        self.ops.stagnation.reset(state.leader.eval.cost);
        true
    }
}

impl Optimizer for AdaptiveLrsma {
    fn name(&self) -> &'static str {
        "adaptive-lrsma"
    }

    fn init(&mut self, problem: &CountingProblem<'_>, initial: Vec<Vec<Real>>) -> Result<State> {
        self.ops.stagnation = StagnationDetector::default();
        State::new(problem, initial)
    }

    fn next_iter(&mut self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> Result<()> {
        sma_move(problem, state, self.ops.config.z, rng)?;
        self.ops.after_move(problem, state, rng);
        // The leader's evaluation already says whether it wants growth: no second evaluation.
        if state.dim() + 2 <= self.config.max_dim
            && state.leader.eval.wants_growth
            && hamming_closeness(&state.population, &state.personal_best) / self.config.rho > 1.0
            && self.grow(problem, state)
        {
            state.events.push(Event::Insertion { dim: state.dim() });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::Eval;
    use super::*;

    fn ind(x: Vec<Real>) -> Individual {
        Individual { x, eval: Eval { cost: 0.0, feasible: true, wants_growth: false } }
    }

    #[test]
    fn maturity_is_one_for_identical_individuals_and_low_for_a_spread_population() {
        let same: Vec<Individual> = (0..10).map(|_| ind(vec![1.0, 2.0, 3.0, 4.0])).collect();
        assert_eq!(hamming_closeness(&same, &same), 1.0);
        let spread: Vec<Individual> =
            (0..10).map(|i| ind(vec![i as Real, -(i as Real), (i * 7 % 10) as Real, (i * 3 % 10) as Real])).collect();
        let a = hamming_closeness(&spread, &spread);
        assert!(a < 0.9, "{a}");
        // Nearly identical rows are mature.
        let close: Vec<Individual> = (0..10).map(|i| ind(vec![0.0, 10.0, 5.0 + 0.01 * i as Real, 5.0])).collect();
        assert!(hamming_closeness(&close, &close) > 0.9);
    }
}
