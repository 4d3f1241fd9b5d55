//! The runs: their seeds, running them in parallel, and what is measured of each.
//!
//! A reproduction is a grid of independent planner runs: scenario × method × run index. Each
//! run has its own seed ([`run_seed`]), is planned single-threaded, and is reduced to a
//! [`RunOutcome`]: the certified verdict plus what the paper itself measures (the 100-sample
//! polyline length f1, the curvature at the samples, f2 = 0 at the samples). The grid runs on a
//! rayon pool, and results are collected in grid order, so the outcome does not depend on how
//! many threads ran it.
//!
//! ```
//! use slimepath::reproduce::{run_seed, splitmix64};
//!
//! // A pure function of (base seed, scenario, method index, run index): the whole report
//! // repeats from its base seed.
//! assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
//! assert_eq!(run_seed(2024, 1, 0, 0), 13_260_610_447_026_949_124);
//! assert_ne!(run_seed(2024, 1, 0, 0), run_seed(2024, 1, 0, 1));
//! ```

use super::{ReproduceConfig, METHODS};
use crate::cost::{Objective, ObjectiveConfig, Scratch};
use crate::geometry::curve::Interpolation;
use crate::geometry::Real;
use crate::io::map::Map;
use crate::optimizer::Event;
use crate::planner::{endpoints_of, plan_in, Method, Plan, PlannerConfig, Standing};
use crate::robot::Robot;
use crate::{Error, Result};
use rayon::prelude::*;
use std::sync::Mutex;

/// One step of splitmix64 (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
///
/// Bijective: distinct inputs give distinct outputs, so in [`run_seed`]'s chain two runs of the
/// same scenario and method, whose last inputs differ only in the run index, never share a
/// seed. The mixing spreads nearby inputs (run 0, 1, 2) over the whole range, so consecutive
/// runs do not get related random streams.
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `run` of method `METHODS[method]` on `scenario`: splitmix64 of the base seed,
/// then of that xor the scenario, the method index and the run index in turn.
///
/// The report prints the base seed and the method indices, so the seed of any of its runs can
/// be recomputed from the report alone.
pub fn run_seed(base_seed: u64, scenario: u8, method: usize, run: usize) -> u64 {
    [u64::from(scenario), method as u64, run as u64].into_iter().fold(splitmix64(base_seed), |h, v| splitmix64(h ^ v))
}

/// The measured outcome of one run (one certified path).
///
/// Two views side by side: the certificate's (`length`, `max_curvature`, `curvature_ok`,
/// `collision_free`, `in_bounds`: proven on the continuous curve) and the paper's (`f1`,
/// `sampled_curvature`, `sample_collision_free`: measured at the 100 samples, which is all the
/// paper measures). Where they disagree, the paper's check is fooled.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// Run index k (0-based).
    pub run: usize,
    /// Planner seed (for Table 5, the seed of the picked sub-run).
    pub seed: u64,
    /// Certified arc length of the continuous curve, m.
    pub length: Real,
    /// The paper's length: the sampled polyline f1, m.
    pub f1: Real,
    /// Certified maximum curvature, 1/m.
    pub max_curvature: Real,
    /// Largest curvature at the 100 samples, 1/m: what the paper measures (blind between
    /// samples, e.g. to PCHIP's zero-speed corners at knots).
    pub sampled_curvature: Real,
    /// The proven curvature bound is within the robot's limit.
    pub curvature_ok: bool,
    /// Collision-free on the continuous curve.
    pub collision_free: bool,
    /// Inside the search area (the map bounds) on the continuous curve.
    pub in_bounds: bool,
    /// No sample inside an obstacle (the paper's f2 = 0 at its 100 samples).
    pub sample_collision_free: bool,
    /// Free nodes m of the path.
    pub nodes: usize,
    /// The adaptive optimizer inserted a node during the run.
    pub inserted: bool,
    /// Wall time, ms (Table 5: summed over the sub-runs).
    pub time_ms: Real,
    /// Table 5: the sub-run whose path was selected.
    pub picked: Option<&'static str>,
}

impl RunOutcome {
    /// Certified feasible: collision-free, in bounds and within the curvature limit.
    pub fn feasible(&self) -> bool {
        self.collision_free && self.in_bounds && self.curvature_ok
    }

    /// Clear at the samples but crossing an obstacle between them (tunnelling, A28).
    pub fn sample_only(&self) -> bool {
        self.sample_collision_free && !self.collision_free
    }

    /// Equal in everything but the wall time.
    pub fn same_result(&self, other: &RunOutcome) -> bool {
        RunOutcome { time_ms: 0.0, ..self.clone() } == RunOutcome { time_ms: 0.0, ..other.clone() }
    }
}

/// A finished run: its plan (kept for the figures) and its outcome.
pub(super) struct Done {
    /// The plan, with its history.
    pub(super) plan: Plan,
    /// What is measured of it.
    pub(super) outcome: RunOutcome,
}

/// The slope rule a method's curves use: the cubic spline for the B-spline baseline, PCHIP
/// otherwise. The paper's f2 is evaluated on the same curve the run optimised.
fn interpolation_of(method: &Method) -> Interpolation {
    match method {
        Method::LrsmaSpline { .. } | Method::SmaSpline { .. } => Interpolation::CubicSpline,
        _ => Interpolation::Pchip,
    }
}

/// The outcome of run `run` of `method`: the certificate's verdict, and the paper's own
/// measures at its 100 samples.
pub(super) fn outcome_of(plan: &Plan, map: &Map, robot: &Robot, method: &Method, run: usize) -> RunOutcome {
    // The paper's literal f2 at the paper's 100 samples, whatever term the optimizer saw.
    let paper = Objective {
        world: &map.world,
        robot,
        endpoints: plan.endpoints,
        config: ObjectiveConfig { interpolation: interpolation_of(method), ..ObjectiveConfig::paper() },
    };
    let x: Vec<Real> = plan.nodes.iter().flat_map(|p| [p.x, p.y]).collect();
    let c = &plan.certificate;
    let sampled = paper.evaluate(&x, &mut Scratch::default());
    RunOutcome {
        run,
        seed: plan.seed,
        length: c.length,
        f1: plan.breakdown.f1,
        max_curvature: c.max_curvature,
        sampled_curvature: sampled.max_curvature,
        curvature_ok: c.curvature_ok(),
        collision_free: c.collision_free(),
        in_bounds: c.in_bounds(),
        sample_collision_free: sampled.f2 == 0.0,
        nodes: plan.nodes.len(),
        inserted: plan
            .history
            .iter()
            .any(|(_, h)| h.records.iter().any(|r| r.events.iter().any(|e| matches!(e, Event::Insertion { .. })))),
        time_ms: plan.planning_time.as_secs_f64() * 1e3,
        picked: None,
    }
}

/// Index of the selected candidate, by the rule of `paper` and `paper-baseline`
/// ([`crate::planner::select`]); `candidates` must not be empty.
pub(super) fn select(candidates: &[&RunOutcome]) -> usize {
    let standing = |c: &&RunOutcome| Standing::new(c.collision_free, c.in_bounds, c.curvature_ok, c.length);
    crate::planner::select(candidates.iter().map(standing)).expect("a final selection has candidates")
}

/// Every run of the grid (scenario index × method index × run index, in that order), on a pool
/// of `config.threads` threads; `progress(done, total)` after each. Returns the runs in grid
/// order and the number of threads used.
///
/// # Errors
/// [`Error::InvalidConfig`] when the pool cannot be built; any planning error.
pub(super) fn run_all(
    config: &ReproduceConfig,
    scenarios: &[u8],
    maps: &[Map],
    robot: &Robot,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(Vec<Done>, usize)> {
    let methods: Vec<Method> = METHODS.iter().map(|n| Method::from_name(n)).collect::<Result<_>>()?;
    let jobs: Vec<(usize, usize, usize)> = (0..scenarios.len())
        .flat_map(|si| (0..METHODS.len()).flat_map(move |mi| (0..config.runs).map(move |k| (si, mi, k))))
        .collect();
    let total = jobs.len();
    let done = Mutex::new(0usize);
    let objective = ObjectiveConfig { collision: config.collision, ..ObjectiveConfig::paper() };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(config.threads.unwrap_or(0))
        .build()
        .map_err(|e| Error::config("threads", e.to_string()))?;
    let threads = pool.current_num_threads();
    let results: Vec<Done> = pool.install(|| {
        jobs.par_iter()
            .map(|&(si, mi, k)| {
                let map = &maps[si];
                let planner = PlannerConfig {
                    method: methods[mi],
                    seed: run_seed(config.base_seed, scenarios[si], mi, k),
                    objective,
                    parallel: false,
                    ..PlannerConfig::default()
                };
                let plan = plan_in(&map.world, robot, endpoints_of(map), &planner)?;
                let outcome = outcome_of(&plan, map, robot, &methods[mi], k);
                let mut n = done.lock().unwrap_or_else(|e| e.into_inner());
                *n += 1;
                progress(*n, total);
                Ok(Done { plan, outcome })
            })
            .collect::<Result<Vec<Done>>>()
    })?;
    Ok((results, threads))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    /// 16,000 run seeds of one report are distinct, another base seed gives others, and the
    /// derivation is pinned to an independent implementation.
    #[test]
    fn run_seeds_are_distinct_and_stable() {
        let mut seen = HashSet::new();
        for s in 1..=2u8 {
            for m in 0..METHODS.len() {
                for k in 0..1000 {
                    assert!(seen.insert(run_seed(2024, s, m, k)), "collision at s{s} m{m} k{k}");
                }
            }
        }
        // Another base seed gives other seeds.
        assert!(!seen.contains(&run_seed(2025, 1, 0, 0)));
        // Stable: a pure function, pinned (checked against an independent Python splitmix64) so a
        // change to the derivation, which would change every report, is noticed.
        assert_eq!(run_seed(2024, 1, 0, 0), run_seed(2024, 1, 0, 0));
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(run_seed(2024, 1, 0, 0), PINNED);
    }

    const PINNED: u64 = 13_260_610_447_026_949_124;

    /// Table 5's rule: certified-feasible first, then shorter, then earlier.
    #[test]
    fn selection_prefers_feasible_then_shorter_then_earlier() {
        let base = RunOutcome {
            run: 0,
            seed: 0,
            length: 32.0,
            f1: 32.0,
            max_curvature: 0.5,
            sampled_curvature: 0.5,
            curvature_ok: true,
            collision_free: true,
            in_bounds: true,
            sample_collision_free: true,
            nodes: 3,
            inserted: false,
            time_ms: 1.0,
            picked: None,
        };
        let short_bad = RunOutcome { length: 30.0, collision_free: false, ..base.clone() };
        let longer = RunOutcome { length: 33.0, ..base.clone() };
        assert_eq!(select(&[&short_bad, &longer]), 1);
        assert_eq!(select(&[&longer, &base]), 1);
        assert_eq!(select(&[&base, &base.clone()]), 0);
        let worse_bad = RunOutcome { length: 31.0, ..short_bad.clone() };
        assert_eq!(select(&[&worse_bad, &short_bad]), 1);
        assert!(short_bad.sample_only() && !short_bad.feasible());
    }
}
