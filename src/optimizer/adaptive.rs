//! Adaptive LRSMA (paper-spec §7): LRSMA plus personal bests, Hamming-closeness population
//! maturity, and dimension growth (node insertion) when the leader breaks a constraint the
//! problem can fix by growing, and the population has matured.
//!
//! Maturity: rows `[X_i, pbest_i]` are normalised globally to [0, 1]; the closeness of two rows
//! is `1 − mean |Q_f − Q_g|`; A is the mean over all pairs, and the population is mature when
//! `A / ρ > 1`. On growth every individual, personal best and the leader are re-expressed by the
//! problem (for paths: the current curve resampled with one more node, so no shape is lost),
//! re-evaluated, and the stagnation state reset.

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
    /// Maturity threshold ρ (0.8 to 1).
    pub rho: Real,
    /// Largest dimension growth may reach (2 · m_max for paths).
    pub max_dim: usize,
}

impl Default for AdaptiveConfig {
    fn default() -> Self {
        AdaptiveConfig { lrsma: LrsmaConfig::default(), rho: 0.9, max_dim: 8 }
    }
}

/// Mean pairwise Hamming closeness A of rows `[x_i, pbest_i]` (paper-spec §7.1).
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

/// Adaptive LRSMA.
#[derive(Debug, Clone)]
pub struct AdaptiveLrsma {
    config: AdaptiveConfig,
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

    /// Grows every individual, personal best and the leader, and re-evaluates them.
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
