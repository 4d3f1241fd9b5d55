//! The tables: a [`Row`] of R runs and its statistics, and the columns of each table
//! ([`layout`]); [`super::markdown`] writes them.
//!
//! Each table is a list of columns, each a header and a function of the row, so a column is
//! defined once and shared by the tables that show it. Every table has two column sets:
//!
//! - the **compact** one, at most ten columns in the paper's row order: the lengths, κ, the
//!   certified-feasible runs and the times, each measured value followed by the paper's
//!   (headed `paper`), with marks for what the discussion relies on (`†` a paper average below
//!   the paper's own minimum, `✗` a best path over κ ≤ 1);
//! - the **full** one: every statistic, the paper's values under unique headers
//!   (`paper min L`, …), and the columns that only a continuous certificate can fill
//!   (collision-free, feasible, sample-only, κ > 1 unseen), which show what the paper's
//!   100-sample checks miss.
//!
//! A row's statistics are over all runs or over a named subset (f2 = 0 at the samples,
//! collision-free, feasible), never over a mixture.
//!
//! ```text
//! | method | min L (f2 = 0) | paper | avg L (f2 = 0) | paper | κ_max (best) | paper | feasible | t (ms) | paper (s) |
//! |---|---|---|---|---|---|---|---|---|---|
//! | lrsma-m3 | 31.65 | 31.56 | 33.35 | 32.96 | ∞ ✗ | 1.120 ✗ | 11/100 | 2.1 / 2.3 | 3.76 / 3.75 † |
//! ```

use super::paper::{PaperRow, TableId};
use super::runs::RunOutcome;
use crate::geometry::Real;

/// One row of a table: R runs of one method (or one final selection) on one scenario.
///
/// The runs are kept whole, not summarised, so every column is a function of the same runs and
/// a reader can check one column against another (e.g. that `min L (feasible)` ≥ `min L
/// (all)`). Which runs a statistic is over is part of its name: all runs, the runs clear at the
/// samples (f2 = 0, the paper's view), the collision-free or the feasible ones.
#[derive(Debug, Clone)]
pub struct Row {
    /// Its table.
    pub table: TableId,
    /// Scenario 1 or 2.
    pub scenario: u8,
    /// Method name (e.g. `lrsma-m3`) or Table 5 label.
    pub label: String,
    /// The method's m (`3`, `4`, `[3,4]`).
    pub m: String,
    /// Table 5: the sub-runs selected among, in order; otherwise just the method.
    pub components: Vec<&'static str>,
    /// Every run, in run order.
    pub runs: Vec<RunOutcome>,
    /// The paper's values.
    pub paper: Option<PaperRow>,
    /// Table 5: the sum of the components' minimum times, ms (how the paper totals).
    pub summed_min_time_ms: Option<Real>,
}

/// The mean of `v`, `None` when it is empty (a statistic over no runs is shown as `—`).
fn mean(v: impl Iterator<Item = Real>) -> Option<Real> {
    let (n, s) = v.fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    (n > 0).then(|| s / n as Real)
}

impl Row {
    /// The paper's "best" path: the shortest run (by certified length, the earliest on ties)
    /// among those clear at the samples (f2 = 0, all the paper can check), else the shortest run.
    pub fn best(&self) -> &RunOutcome {
        shortest(self.runs.iter().filter(|r| r.sample_collision_free)).unwrap_or_else(|| self.shortest())
    }

    /// The shortest run over all runs, colliding or not.
    pub fn shortest(&self) -> &RunOutcome {
        shortest(self.runs.iter()).expect("a row has at least one run")
    }

    /// The shortest certified-feasible run: the path a user of the method would get, which
    /// the paper's "best" need not be.
    pub fn best_feasible(&self) -> Option<&RunOutcome> {
        shortest(self.runs.iter().filter(|r| r.feasible()))
    }

    /// Minimum certified length over all runs, m.
    pub fn min_length(&self) -> Real {
        self.shortest().length
    }

    /// Minimum certified length over the runs clear at the samples (f2 = 0), m.
    pub fn min_clear_length(&self) -> Option<Real> {
        shortest(self.runs.iter().filter(|r| r.sample_collision_free)).map(|r| r.length)
    }

    /// Average certified length over the runs clear at the samples (f2 = 0), m.
    pub fn avg_clear_length(&self) -> Option<Real> {
        mean(self.runs.iter().filter(|r| r.sample_collision_free).map(|r| r.length))
    }

    /// Average certified length over all runs, m.
    pub fn avg_length(&self) -> Real {
        mean(self.runs.iter().map(|r| r.length)).unwrap_or(Real::NAN)
    }

    /// Average certified length over the certified-feasible runs, m.
    pub fn avg_feasible_length(&self) -> Option<Real> {
        mean(self.runs.iter().filter(|r| r.feasible()).map(|r| r.length))
    }

    /// Minimum wall time, ms.
    pub fn min_time_ms(&self) -> Real {
        self.runs.iter().map(|r| r.time_ms).fold(Real::INFINITY, Real::min)
    }

    /// Average wall time, ms.
    pub fn avg_time_ms(&self) -> Real {
        mean(self.runs.iter().map(|r| r.time_ms)).unwrap_or(Real::NAN)
    }

    /// How many runs satisfy `f` (the count columns, written `n/R`).
    pub fn count(&self, f: impl Fn(&RunOutcome) -> bool) -> usize {
        self.runs.iter().filter(|r| f(r)).count()
    }
}

/// The shortest of `runs` by certified length, the earliest on ties (so the choice, and the
/// figure drawn from it, does not depend on the order in which threads finished).
pub(super) fn shortest<'a>(runs: impl Iterator<Item = &'a RunOutcome>) -> Option<&'a RunOutcome> {
    runs.fold(None, |best: Option<&RunOutcome>, r| match best {
        Some(b) if b.length <= r.length => Some(b),
        _ => Some(r),
    })
}

/// κ with three decimals, `∞` for a corner (PCHIP's zero-speed knots, where the curve stops
/// and turns: the paper's sampled κ misses them, the certificate does not).
pub(super) fn fmt_kappa(k: Real) -> String {
    if k.is_finite() {
        format!("{k:.3}")
    } else {
        "∞".into()
    }
}

/// A length with two decimals, `—` when there is none (NaN). Two decimals (1 cm) is the
/// paper's precision.
fn fmt_len(x: Real) -> String {
    if x.is_finite() {
        format!("{x:.2}")
    } else {
        "—".into()
    }
}

/// `yes` or `no`, as the paper's tables write whether a path meets the limit.
fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// `f(v)`, or `—` for `None` (a statistic over an empty subset, or a value the paper does
/// not give).
fn opt(v: Option<Real>, f: fn(Real) -> String) -> String {
    v.map_or_else(|| "—".to_string(), f)
}

/// A column: header and cell.
pub(super) type Column = (&'static str, fn(&Row) -> String);

/// `n/R`: how many of the row's R runs satisfy `f`. Writing R beside n keeps rows of different
/// run counts comparable.
fn count_of(row: &Row, f: fn(&RunOutcome) -> bool) -> String {
    format!("{}/{}", row.count(f), row.runs.len())
}

/// A paper's average with two decimals, marked † when it is below the paper's own minimum
/// (impossible: a data error in the paper, paper-spec §10b), `—` when the paper gives none.
fn paper_avg(avg: Option<Real>, min: Option<Real>) -> String {
    match (avg, min) {
        (Some(a), Some(m)) if a < m => format!("{a:.2} †"),
        (a, _) => opt(a, |v| format!("{v:.2}")),
    }
}

/// `"{min} / {avg}"`: a compact cell holding a minimum and an average, so that a table of at
/// most ten columns still shows both (the paper's time columns come in such pairs).
fn min_avg(min: String, avg: String) -> String {
    format!("{min} / {avg}")
}

/// κ marked ` ✗` when the path breaks κ ≤ 1: the difference the discussion relies on most
/// (a "best" path a robot cannot drive), visible without a second column.
fn kappa_marked(k: String, over: bool) -> String {
    if over {
        format!("{k} ✗")
    } else {
        k
    }
}

// The full columns: everything measured of a row, beside the paper's value where it has one.
// Their headers are unique, so that a table's columns can be written as the rows of a
// transposed table or as a CSV header; the legend explains every one.

/// The scenario, 1 or 2.
pub(super) const C_SCENARIO: Column = ("S", |r| r.scenario.to_string());
/// The method's name, or Table 5's label.
pub(super) const C_METHOD: Column = ("method", |r| r.label.clone());
/// The method's number of free nodes m.
const C_M: Column = ("m", |r| r.m.clone());
/// The shortest certified length over all runs, colliding or not.
const C_MIN_L: Column = ("min L (all)", |r| fmt_len(r.min_length()));
/// The paper's minimum length.
const C_P_MIN_L: Column = ("paper min L", |r| r.paper.map_or("—".into(), |p| fmt_len(p.min_length)));
/// The shortest length over the runs clear at the 100 samples: what the paper can compare.
const C_MIN_CLEAR: Column = ("min L (f2 = 0)", |r| opt(r.min_clear_length(), fmt_len));
/// The average length over the runs clear at the samples.
const C_AVG_CLEAR: Column = ("avg L (f2 = 0)", |r| opt(r.avg_clear_length(), fmt_len));
/// How many runs are clear at the samples.
const C_CLEAR: Column = ("f2 = 0", |r| count_of(r, |o| o.sample_collision_free));
/// The average length over all runs.
const C_AVG_L: Column = ("avg L (all)", |r| fmt_len(r.avg_length()));
/// The paper's average length (marked † when below its own minimum).
const C_P_AVG_L: Column =
    ("paper avg L", |r| r.paper.map_or("—".into(), |p| paper_avg(p.avg_length, Some(p.min_length))));
/// The certified maximum curvature of the best path.
const C_KAPPA: Column = ("κ_max (best)", |r| fmt_kappa(r.best().max_curvature));
/// The paper's κ_max.
const C_P_KAPPA: Column = ("paper κ_max", |r| r.paper.map_or("—".into(), |p| fmt_kappa(p.max_curvature)));
/// The best path's largest curvature at the 100 samples: what the paper measures.
const C_KAPPA_SAMPLED: Column = ("κ at samples (best)", |r| fmt_kappa(r.best().sampled_curvature));
/// Whether the best path's proven curvature bound meets κ ≤ 1.
const C_MEETS: Column = ("κ ≤ 1 (best)", |r| yes_no(r.best().curvature_ok).into());
/// Whether the paper says its best path meets the limit.
const C_P_MEETS: Column = ("paper κ ≤ 1", |r| r.paper.map_or("—".into(), |p| yes_no(p.meets).into()));
/// The fastest run, ms.
const C_MIN_T: Column = ("min t (ms)", |r| format!("{:.1}", r.min_time_ms()));
/// The paper's minimum time, s.
const C_P_MIN_T: Column =
    ("paper min t (s)", |r| r.paper.map_or("—".into(), |p| opt(p.min_time_s, |v| format!("{v:.2}"))));
/// The average run time, ms.
const C_AVG_T: Column = ("avg t (ms)", |r| format!("{:.1}", r.avg_time_ms()));
/// The paper's average time, s (marked † when below its own minimum).
const C_P_AVG_T: Column =
    ("paper avg t (s)", |r| r.paper.map_or("—".into(), |p| paper_avg(p.avg_time_s, p.min_time_s)));
/// The best path's number of nodes.
const C_NODES: Column = ("nodes (best)", |r| r.best().nodes.to_string());
/// The best path's length as the paper measures it: the 100-sample polyline f1.
const C_F1: Column = ("f1 (best)", |r| fmt_len(r.best().f1));
/// The shortest certified-feasible run.
const C_MIN_FEAS: Column = ("min L (feasible)", |r| opt(r.best_feasible().map(|b| b.length), fmt_len));
/// The shortest run collision-free on the continuous curve (κ not considered).
const C_MIN_FREE: Column = ("min L (collision-free)", |r| {
    opt(shortest(r.runs.iter().filter(|o| o.collision_free)).map(|b| b.length), fmt_len)
});
/// The average length of the certified-feasible runs.
const C_AVG_FEAS: Column = ("avg L (feasible)", |r| opt(r.avg_feasible_length(), fmt_len));
/// How many runs are collision-free on the continuous curve.
const C_FREE: Column = ("collision-free", |r| count_of(r, |o| o.collision_free));
/// How many runs are certified feasible.
const C_FEASIBLE: Column = ("feasible", |r| count_of(r, RunOutcome::feasible));
/// How many runs are clear at the samples but collide between them (tunnelling).
const C_SAMPLE_ONLY: Column = ("sample-only", |r| count_of(r, RunOutcome::sample_only));
/// How many runs leave the search area.
const C_OUT: Column = ("out of bounds", |r| count_of(r, |o| !o.in_bounds));
/// How many runs break κ ≤ 1 somewhere on the curve.
const C_KAPPA_BAD: Column = ("κ > 1", |r| count_of(r, |o| !o.curvature_ok));
/// How many break it only between the samples, where the paper's check cannot see.
const C_KAPPA_UNSEEN: Column = ("κ > 1 unseen", |r| count_of(r, |o| !o.curvature_ok && o.sampled_curvature <= 1.0));
/// Table 5: the sub-methods selected among.
const C_FROM: Column = ("selects among", |r| r.components.join(" + "));
/// Table 5: the sum of the sub-methods' minimum times, ms (how the paper totals).
const C_SUM_T: Column = ("Σ min t (ms)", |r| opt(r.summed_min_time_ms, |v| format!("{v:.1}")));
/// Table 5: the paper's total time, s.
const C_P_TOTAL: Column =
    ("paper total (s)", |r| r.paper.map_or("—".into(), |p| opt(p.total_time_s, |v| format!("{v:.2}"))));
/// Table 5: how often each sub-method's run was picked.
const C_PICKED: Column = ("picked", |r| {
    r.components.iter().map(|c| format!("{c} {}", r.count(|o| o.picked == Some(*c)))).collect::<Vec<_>>().join(", ")
});

/// The certificate's view of a row, shown in every table: lengths and counts over the runs
/// that really are collision-free or feasible, and how many passed the paper's sample check
/// while colliding.
const FEASIBILITY: &[Column] = &[C_MIN_FREE, C_MIN_FEAS, C_AVG_FEAS, C_CLEAR, C_FREE, C_FEASIBLE, C_SAMPLE_ONLY];

/// How runs fail: outside the search area, or above the curvature limit (seen or not).
const FAILURES: &[Column] = &[C_OUT, C_KAPPA_BAD, C_KAPPA_UNSEEN];

/// Tables 2–4, every column after the scenario and the method: the measured ones beside the
/// paper's.
const HERMITE_FULL: &[&[Column]] = &[
    &[C_M],
    &[C_MIN_L, C_MIN_CLEAR, C_P_MIN_L, C_AVG_L, C_AVG_CLEAR, C_P_AVG_L],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_P_KAPPA, C_MEETS, C_P_MEETS],
    &[C_MIN_T, C_P_MIN_T, C_AVG_T, C_P_AVG_T, C_NODES, C_F1],
    FEASIBILITY,
    FAILURES,
];

/// Table 5, every column after the scenario and the label: the selection, its totals as the
/// paper adds them, and what was picked.
const FINAL_FULL: &[&[Column]] = &[
    &[C_FROM],
    &[C_MIN_L, C_MIN_CLEAR, C_P_MIN_L, C_AVG_L, C_AVG_CLEAR],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_P_KAPPA, C_MEETS, C_P_MEETS],
    &[C_SUM_T, C_P_TOTAL, C_MIN_T, C_AVG_T, C_NODES],
    FEASIBILITY,
    &[C_PICKED],
];

/// The spline baseline, every column after the scenario and the method: no paper columns (the
/// paper gives no numbers for it).
const SPLINE_FULL: &[&[Column]] = &[
    &[C_M],
    &[C_MIN_L, C_MIN_CLEAR, C_AVG_L, C_AVG_CLEAR],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_MEETS, C_MIN_T, C_AVG_T, C_NODES],
    FEASIBILITY,
    FAILURES,
];

// The compact columns: the comparison the report exists for, in at most ten columns per table.
// Each measured column is followed by the paper's (headed `paper`), and the marks (†, ✗) carry
// what the dropped columns would have said.

/// The best path's certified κ_max, marked ✗ when its proven bound breaks κ ≤ 1.
const K_KAPPA: Column = ("κ_max (best)", |r| kappa_marked(fmt_kappa(r.best().max_curvature), !r.best().curvature_ok));
/// The paper's κ_max, marked ✗ when the paper says its best path breaks κ ≤ 1.
const K_P_KAPPA: Column =
    ("paper", |r| r.paper.map_or("—".into(), |p| kappa_marked(fmt_kappa(p.max_curvature), !p.meets)));
/// The paper's minimum length.
const K_P_MIN_L: Column = ("paper", C_P_MIN_L.1);
/// The paper's average length.
const K_P_AVG_L: Column = ("paper", C_P_AVG_L.1);
/// The minimum and average time per run, ms.
const K_T: Column = ("t (ms)", |r| min_avg((C_MIN_T.1)(r), (C_AVG_T.1)(r)));
/// The paper's minimum and average time per run, s (the average marked † when below the minimum).
const K_P_T: Column = ("paper (s)", |r| min_avg((C_P_MIN_T.1)(r), (C_P_AVG_T.1)(r)));
/// Table 5: the paper's total time, s (the sum of its sub-methods' minimum times).
const K_P_TOTAL: Column = ("paper (s)", C_P_TOTAL.1);

/// The columns of one table: the compact comparison and the full set.
pub(super) struct Layout {
    /// At most ten columns, the scenario and method included: the paper's comparison.
    pub(super) compact: &'static [Column],
    /// Every column after the scenario and the method, in groups.
    pub(super) full: &'static [&'static [Column]],
}

/// Tables 2–3 (one scenario each, so no S column): lengths, κ, feasible runs and times
/// beside the paper's.
const HERMITE_COMPACT: &[Column] =
    &[C_METHOD, C_MIN_CLEAR, K_P_MIN_L, C_AVG_CLEAR, K_P_AVG_L, K_KAPPA, K_P_KAPPA, C_FEASIBLE, K_T, K_P_T];

/// Table 4 (both scenarios): the paper gives no average length, so its column makes room for S.
const FORM2_COMPACT: &[Column] =
    &[C_SCENARIO, C_METHOD, C_MIN_CLEAR, K_P_MIN_L, C_AVG_CLEAR, K_KAPPA, K_P_KAPPA, C_FEASIBLE, K_T, K_P_T];

/// Table 5: as Table 4, with the times as the paper adds them (Σ of the sub-methods' minima
/// against its total).
const FINAL_COMPACT: &[Column] =
    &[C_SCENARIO, C_METHOD, C_MIN_CLEAR, K_P_MIN_L, C_AVG_CLEAR, K_KAPPA, K_P_KAPPA, C_FEASIBLE, C_SUM_T, K_P_TOTAL];

/// The spline baseline: no paper numbers, so the failures the paper describes in words instead.
const SPLINE_COMPACT: &[Column] =
    &[C_SCENARIO, C_METHOD, C_MIN_CLEAR, C_AVG_CLEAR, K_KAPPA, C_FEASIBLE, C_OUT, C_KAPPA_BAD, K_T];

/// The columns of `table`.
pub(super) fn layout(table: TableId) -> Layout {
    match table {
        TableId::T2 | TableId::T3 => Layout { compact: HERMITE_COMPACT, full: HERMITE_FULL },
        TableId::T4 => Layout { compact: FORM2_COMPACT, full: HERMITE_FULL },
        TableId::T5 => Layout { compact: FINAL_COMPACT, full: FINAL_FULL },
        TableId::Spline => Layout { compact: SPLINE_COMPACT, full: SPLINE_FULL },
    }
}
