//! Batch statistics: how a planner does over many seeds.
//!
//! A stochastic planner is judged by its distribution, not by one run: how often it returns a
//! certified path (the success rate), and how long those paths are (median, quartiles, best,
//! worst), in how much time. [`plan_seeds`] plans seeds `0..n` and summarises them in a
//! [`BatchStats`]; `slimepath batch` prints that as JSON, and `docs/quality.md` was measured
//! with it. [`plan_batch`] also returns each seed's run ([`SeedRun`]: `batch --per-seed`).
//!
//! Quantiles are *nearest-rank* ([`quantile`]): always a value that occurred, never an
//! interpolation between two runs, and the median of an even count is the upper middle one.
//! Lengths count only certified runs (an uncertified path has no length worth comparing);
//! times count every run.
//!
//! ```
//! use slimepath::batch::{BatchRun, BatchStats};
//!
//! let runs = [
//!     BatchRun { feasible: true, length: 31.0, time_s: 0.20 },
//!     BatchRun { feasible: false, length: 25.0, time_s: 0.90 }, // not certified: no length
//!     BatchRun { feasible: true, length: 30.0, time_s: 0.30 },
//!     BatchRun { feasible: true, length: 33.0, time_s: 0.25 },
//! ];
//! let stats = BatchStats::new(&runs);
//! assert_eq!((stats.seeds, stats.certified), (4, 3));
//! assert_eq!(stats.success_rate, 0.75);
//! assert_eq!((stats.best_length, stats.median_length, stats.worst_length), (Some(30.0), Some(31.0), Some(33.0)));
//! assert_eq!(stats.median_time_s, Some(0.30)); // the upper middle of four
//! assert_eq!(stats.max_time_s, Some(0.90));
//! ```

use crate::geometry::Real;
use crate::maneuver::{plan_pipeline, Stage};
use crate::planner::PlannerConfig;
use crate::robot::Robot;
use crate::task::Map;
use crate::Result;
use serde::Serialize;

/// One planning run, as the statistics see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BatchRun {
    /// The plan was certified feasible.
    pub feasible: bool,
    /// Its arc length, m (counted only when feasible).
    pub length: Real,
    /// Its planning time, s.
    pub time_s: Real,
}

/// Summary of a batch of runs. Serialised with these field names by `slimepath batch`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BatchStats {
    /// Runs made (one per seed).
    pub seeds: u64,
    /// Runs that returned a certified feasible path.
    pub certified: u64,
    /// `certified / seeds` (0 for no runs).
    pub success_rate: Real,
    /// Nearest-rank median length of the certified paths, m.
    pub median_length: Option<Real>,
    /// Shortest certified path, m.
    pub best_length: Option<Real>,
    /// Longest certified path, m.
    pub worst_length: Option<Real>,
    /// Nearest-rank first quartile of the certified lengths, m.
    pub q1_length: Option<Real>,
    /// Nearest-rank third quartile of the certified lengths, m.
    pub q3_length: Option<Real>,
    /// Nearest-rank median planning time over all runs, s.
    pub median_time_s: Option<Real>,
    /// Longest planning time, s.
    pub max_time_s: Option<Real>,
}

impl BatchStats {
    /// The statistics of `runs` (see the module docs for the conventions).
    pub fn new(runs: &[BatchRun]) -> BatchStats {
        let mut lengths: Vec<Real> = runs.iter().filter(|r| r.feasible).map(|r| r.length).collect();
        let mut times: Vec<Real> = runs.iter().map(|r| r.time_s).collect();
        lengths.sort_by(Real::total_cmp);
        times.sort_by(Real::total_cmp);
        let (seeds, certified) = (runs.len() as u64, lengths.len() as u64);
        BatchStats {
            seeds,
            certified,
            success_rate: if seeds > 0 { certified as Real / seeds as Real } else { 0.0 },
            median_length: quantile(&lengths, 0.5),
            best_length: lengths.first().copied(),
            worst_length: lengths.last().copied(),
            q1_length: quantile(&lengths, 0.25),
            q3_length: quantile(&lengths, 0.75),
            median_time_s: quantile(&times, 0.5),
            max_time_s: times.last().copied(),
        }
    }
}

/// The nearest-rank `q`-quantile (0 ≤ q ≤ 1) of `sorted` (ascending): the value at index
/// ⌊n q⌋, clamped to the last; `None` when there are no values.
///
/// ```
/// use slimepath::batch::quantile;
/// let v = [1.0, 2.0, 3.0, 4.0];
/// assert_eq!(quantile(&v, 0.5), Some(3.0));
/// assert_eq!(quantile(&v, 0.25), Some(2.0));
/// assert_eq!(quantile(&v, 1.0), Some(4.0));
/// assert_eq!(quantile(&[], 0.5), None);
/// ```
pub fn quantile(sorted: &[Real], q: Real) -> Option<Real> {
    let last = sorted.len().checked_sub(1)?;
    Some(sorted[((sorted.len() as Real * q) as usize).min(last)])
}

/// One seed's run of [`plan_batch`], as `slimepath batch --per-seed` lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeedRun {
    /// The planner's seed.
    pub seed: u64,
    /// The plan was certified feasible.
    pub feasible: bool,
    /// Its length, m: the certified path's, or when no stage certified, the attempt's that
    /// `slimepath plan` writes for this seed (the forward planner's, see
    /// [`crate::maneuver::plan_pipeline`]).
    pub length: Real,
    /// Its planning time, s.
    pub time_s: Real,
    /// The stage that made the plan.
    pub stage: Stage,
}

/// What [`plan_batch`] returns: the statistics and the runs they are of.
#[derive(Debug, Clone, PartialEq)]
pub struct Batch {
    /// The statistics of `runs`.
    pub stats: BatchStats,
    /// One run per seed, in seed order.
    pub runs: Vec<SeedRun>,
}

/// Plans seeds `0..seeds` of `map` for `robot` with `config` (its `seed` replaced by each one in
/// turn) and summarises them. `done(k)` is called after the k-th run, for progress output.
///
/// Each run is planned as `slimepath plan` plans it ([`plan_pipeline`]): route first for a
/// robot that may reverse or has a fixed end heading, then the forward planner, then the route
/// fallback.
///
/// The runs are independent and deterministic, so the statistics are too, timings aside.
///
/// # Errors
/// The first planning error (an invalid configuration, a start or goal in collision): every
/// seed would fail the same way.
pub fn plan_batch(
    map: &Map,
    robot: &Robot,
    config: &PlannerConfig,
    seeds: u64,
    mut done: impl FnMut(u64),
) -> Result<Batch> {
    let mut runs = Vec::new();
    for seed in 0..seeds {
        let started = std::time::Instant::now();
        let outcome =
            plan_pipeline(&map.world, robot, map.endpoints(), &PlannerConfig { seed, ..config.clone() }, None)?;
        let time_s = started.elapsed().as_secs_f64();
        let (feasible, length) = (outcome.plan.feasible(), outcome.plan.length());
        runs.push(SeedRun { seed, feasible, length, time_s, stage: outcome.provenance.stage });
        done(seed + 1);
    }
    let stats = BatchStats::new(
        &runs.iter().map(|r| BatchRun { feasible: r.feasible, length: r.length, time_s: r.time_s }).collect::<Vec<_>>(),
    );
    Ok(Batch { stats, runs })
}

/// [`plan_batch`]'s statistics alone.
///
/// # Errors
/// As [`plan_batch`].
pub fn plan_seeds(
    map: &Map,
    robot: &Robot,
    config: &PlannerConfig,
    seeds: u64,
    done: impl FnMut(u64),
) -> Result<BatchStats> {
    plan_batch(map, robot, config, seeds, done).map(|b| b.stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(feasible: bool, length: Real, time_s: Real) -> BatchRun {
        BatchRun { feasible, length, time_s }
    }

    /// No runs, or no certified runs: zero rate and no lengths, but the times still count.
    #[test]
    fn empty_batches_have_no_quantiles() {
        let none = BatchStats::new(&[]);
        assert_eq!((none.seeds, none.certified, none.success_rate), (0, 0, 0.0));
        assert_eq!((none.median_length, none.median_time_s, none.max_time_s), (None, None, None));
        let failed = BatchStats::new(&[run(false, 10.0, 1.0), run(false, 12.0, 2.0)]);
        assert_eq!((failed.success_rate, failed.best_length, failed.q3_length), (0.0, None, None));
        assert_eq!((failed.median_time_s, failed.max_time_s), (Some(2.0), Some(2.0)));
    }

    /// Quartiles are ordered and taken by nearest rank from the sorted certified lengths,
    /// whatever order the runs came in.
    #[test]
    fn quantiles_are_nearest_rank_of_the_sorted_values() {
        let lengths = [9.0, 3.0, 7.0, 1.0, 5.0, 8.0, 2.0, 6.0, 4.0, 10.0];
        let runs: Vec<BatchRun> = lengths.iter().map(|&l| run(true, l, l / 10.0)).collect();
        let s = BatchStats::new(&runs);
        assert_eq!((s.q1_length, s.median_length, s.q3_length), (Some(3.0), Some(6.0), Some(8.0)));
        assert_eq!((s.best_length, s.worst_length), (Some(1.0), Some(10.0)));
        assert_eq!(s.success_rate, 1.0);
        assert_eq!(quantile(&[4.0], 0.99), Some(4.0));
    }

    /// The JSON field names are those `slimepath batch` has always printed.
    #[test]
    fn the_statistics_serialise_under_the_batch_field_names() {
        let v = serde_json::to_value(BatchStats::new(&[run(true, 30.0, 0.5)])).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        assert_eq!(
            keys,
            [
                "best_length",
                "certified",
                "max_time_s",
                "median_length",
                "median_time_s",
                "q1_length",
                "q3_length",
                "seeds",
                "success_rate",
                "worst_length"
            ]
        );
        assert_eq!(v["success_rate"], 1.0);
    }
}
