//! Hooke–Jeeves pattern search: a deterministic, derivative-free local refinement for a
//! box-bounded problem. slimepath's default method uses it to polish the best individual of the
//! population search: population methods find the right basin quickly but converge slowly
//! inside it, where a local search that follows the slope does better.
//!
//! Exploratory moves try ±step on each coordinate (keeping improvements at once), each
//! coordinate with its own step that doubles after a success and halves after a failure; a
//! successful sweep is followed by a pattern move along the last displacement. It stops when
//! every step is below `min_step` (relative to each coordinate's range), the evaluation budget
//! is spent, or the deadline passes.
//!
//! It needs no gradient, so it works on the objective's kinks (a penetration depth that starts
//! at zero, a maximum curvature), and it draws nothing: the same start gives the same result.
//!
//! ```
//! use slimepath::optimizer::local::{pattern_search, PatternSearchConfig};
//! use slimepath::optimizer::{Eval, Individual, Problem};
//!
//! /// |x − 1| + |y + 2|: a kink at the minimum, where a gradient method would stall.
//! struct Kinked;
//! impl Problem for Kinked {
//!     fn initial_dim(&self) -> usize {
//!         2
//!     }
//!     fn bounds(&self, _i: usize) -> (f64, f64) {
//!         (-10.0, 10.0)
//!     }
//!     fn evaluate(&self, x: &[f64]) -> Eval {
//!         Eval { cost: (x[0] - 1.0).abs() + (x[1] + 2.0).abs(), feasible: true, wants_growth: false }
//!     }
//! }
//!
//! let x0 = vec![6.0, 6.0];
//! let start = Individual { eval: Kinked.evaluate(&x0), x: x0 };
//! let config = PatternSearchConfig { initial_step: 0.05, min_step: 1e-9, max_evaluations: 10_000 };
//! let (best, evaluations) = pattern_search(&Kinked, &start, &config, None);
//! assert!(best.eval.cost < 1e-6, "{}", best.eval.cost);
//! assert!(evaluations <= 10_000);
//! // Deterministic: the same start, the same answer, bit for bit.
//! assert_eq!(pattern_search(&Kinked, &start, &config, None).0, best);
//! ```

use super::{CountingProblem, Individual, Problem};
use crate::geometry::Real;
use std::time::Instant;

/// Settings of [`pattern_search`]. Steps are fractions of each coordinate's range, so one
/// setting fits coordinates of any scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatternSearchConfig {
    /// Initial step as a fraction of each coordinate's range; steps may grow to 4× this.
    pub initial_step: Real,
    /// Stop once every step is below this fraction of the range.
    pub min_step: Real,
    /// Evaluation budget (checked before every probe, so never exceeded).
    pub max_evaluations: usize,
}

impl Default for PatternSearchConfig {
    fn default() -> Self {
        PatternSearchConfig { initial_step: 0.02, min_step: 1e-5, max_evaluations: 4000 }
    }
}

/// Refines `start` and returns the best point found and the evaluations used. Never worse than
/// `start` (whose own evaluation is taken as given, not repeated). Every probe is clamped into
/// the bounds; a probe that clamping leaves where the current best is costs nothing.
pub fn pattern_search(
    problem: &dyn Problem,
    start: &Individual,
    config: &PatternSearchConfig,
    deadline: Option<Instant>,
) -> (Individual, usize) {
    // Counting through the wrapper, like the driver does, rather than by hand at each probe.
    let problem = CountingProblem::new(problem, false);
    let dim = start.x.len();
    let ranges: Vec<Real> = (0..dim).map(|i| problem.bounds(i).1 - problem.bounds(i).0).collect();
    // One step per coordinate: it doubles after a success and halves after a failure, so
    // coordinates that still have room move fast while settled ones stop costing evaluations.
    let mut step = vec![config.initial_step; dim];
    let max_step = 4.0 * config.initial_step;
    let mut best = start.clone();
    let out_of_time =
        || problem.evaluations() >= config.max_evaluations || deadline.is_some_and(|d| Instant::now() >= d);
    let mut probe = best.x.clone();
    while step.iter().any(|&s| s >= config.min_step) && !out_of_time() {
        let base = best.x.clone();
        // Exploratory sweep around the current best.
        for i in 0..dim {
            if step[i] < config.min_step {
                continue;
            }
            let mut improved = false;
            for dir in [1.0, -1.0] {
                if out_of_time() {
                    break;
                }
                probe.copy_from_slice(&best.x);
                probe[i] += dir * step[i] * ranges[i];
                problem.clamp(&mut probe);
                if probe[i] == best.x[i] {
                    continue;
                }
                let e = problem.evaluate(&probe);
                if e.cost < best.eval.cost {
                    best = Individual { x: probe.clone(), eval: e };
                    improved = true;
                    break;
                }
            }
            step[i] = if improved { (step[i] * 2.0).min(max_step) } else { step[i] * 0.5 };
        }
        if best.x == base || out_of_time() {
            continue;
        }
        // Pattern move: one step further along the displacement that just worked.
        for i in 0..dim {
            probe[i] = 2.0 * best.x[i] - base[i];
        }
        problem.clamp(&mut probe);
        let e = problem.evaluate(&probe);
        if e.cost < best.eval.cost {
            best = Individual { x: probe.clone(), eval: e };
        }
    }
    (best, problem.evaluations())
}

#[cfg(test)]
mod tests {
    use super::super::testfns::TestFn;
    use super::*;

    #[test]
    fn pattern_search_finds_the_shifted_sphere_minimum_precisely() {
        let f = TestFn { dim: 8, rastrigin: false, shift: 1.3 };
        let x0 = vec![-4.0; 8];
        let start = Individual { eval: f.evaluate(&x0), x: x0 };
        let (best, evals) = pattern_search(
            &f,
            &start,
            &PatternSearchConfig { initial_step: 0.1, min_step: 1e-9, max_evaluations: 100_000 },
            None,
        );
        assert!(best.eval.cost < 1e-12, "{}", best.eval.cost);
        assert!(best.x.iter().all(|v| (v - 1.3).abs() < 1e-6));
        assert!(evals < 100_000);
    }

    #[test]
    fn pattern_search_never_worsens_and_respects_the_budget() {
        let f = TestFn { dim: 4, rastrigin: true, shift: 0.5 };
        let x0 = vec![3.3, -2.2, 1.1, 0.0];
        let start = Individual { eval: f.evaluate(&x0), x: x0 };
        let cfg = PatternSearchConfig { max_evaluations: 50, ..Default::default() };
        let (best, evals) = pattern_search(&f, &start, &cfg, None);
        assert!(best.eval.cost <= start.eval.cost);
        assert!(evals <= 50);
    }
}
