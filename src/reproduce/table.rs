//! The tables: a [`Row`] of R runs and its statistics, the columns of each table, and the
//! Markdown report ([`Report::to_markdown`]).
//!
//! Each table is a list of columns, each a header and a function of the row, so a column is
//! defined once and shared by the tables that show it. The measured columns come in pairs with
//! the paper's (`paper`), and the columns that only a continuous certificate can fill
//! (collision-free, feasible, sample-only, κ > 1 unseen) show what the paper's 100-sample checks
//! miss. A row's statistics are over all runs or over a named subset (f2 = 0 at the samples,
//! collision-free, feasible), never over a mixture.
//!
//! ```text
//! | S | method | m | min L (all) | min L (f2 = 0) | paper | avg L (all) | … |
//! |---|---|---|---|---|---|---|…
//! | 1 | lrsma-m3 | 3 | 31.70 | 31.70 | 31.56 | 34.01 | … |
//! ```

use super::paper::{PaperRow, TableId};
use super::runs::RunOutcome;
use super::{Report, METHODS};
use crate::cost::CollisionTerm;
use crate::geometry::Real;
use std::fmt::Write as _;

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
type Column = (&'static str, fn(&Row) -> String);

/// `n/R`: how many of the row's R runs satisfy `f`. Writing R beside n keeps rows of different
/// run counts comparable.
fn count_of(row: &Row, f: fn(&RunOutcome) -> bool) -> String {
    format!("{}/{}", row.count(f), row.runs.len())
}

/// The paper's average time, s, marked † when it is below the paper's own minimum.
fn paper_avg_time(r: &Row) -> String {
    r.paper.map_or("—".into(), |p| match (p.avg_time_s, p.min_time_s) {
        (Some(a), Some(m)) if a < m => format!("{a:.2} †"),
        (a, _) => opt(a, |v| format!("{v:.2}")),
    })
}

/// The scenario, 1 or 2.
const C_SCENARIO: Column = ("S", |r| r.scenario.to_string());
/// The method's name, or Table 5's label.
const C_METHOD: Column = ("method", |r| r.label.clone());
/// The method's number of free nodes m.
const C_M: Column = ("m", |r| r.m.clone());
/// The shortest certified length over all runs, colliding or not.
const C_MIN_L: Column = ("min L (all)", |r| fmt_len(r.min_length()));
/// The paper's minimum length.
const C_P_MIN_L: Column = ("paper", |r| r.paper.map_or("—".into(), |p| fmt_len(p.min_length)));
/// The shortest length over the runs clear at the 100 samples: what the paper can compare.
const C_MIN_CLEAR: Column = ("min L (f2 = 0)", |r| opt(r.min_clear_length(), fmt_len));
/// The average length over the runs clear at the samples.
const C_AVG_CLEAR: Column = ("avg L (f2 = 0)", |r| opt(r.avg_clear_length(), fmt_len));
/// How many runs are clear at the samples.
const C_CLEAR: Column = ("f2 = 0", |r| count_of(r, |o| o.sample_collision_free));
/// The average length over all runs.
const C_AVG_L: Column = ("avg L (all)", |r| fmt_len(r.avg_length()));
/// The paper's average length.
const C_P_AVG_L: Column = ("paper", |r| r.paper.map_or("—".into(), |p| opt(p.avg_length, fmt_len)));
/// The certified maximum curvature of the best path.
const C_KAPPA: Column = ("κ_max (best)", |r| fmt_kappa(r.best().max_curvature));
/// The paper's κ_max.
const C_P_KAPPA: Column = ("paper", |r| r.paper.map_or("—".into(), |p| fmt_kappa(p.max_curvature)));
/// The best path's largest curvature at the 100 samples: what the paper measures.
const C_KAPPA_SAMPLED: Column = ("κ at samples (best)", |r| fmt_kappa(r.best().sampled_curvature));
/// Whether the best path's proven curvature bound meets κ ≤ 1.
const C_MEETS: Column = ("κ ≤ 1 (best)", |r| yes_no(r.best().curvature_ok).into());
/// Whether the paper says its best path meets the limit.
const C_P_MEETS: Column = ("paper", |r| r.paper.map_or("—".into(), |p| yes_no(p.meets).into()));
/// The fastest run, ms.
const C_MIN_T: Column = ("min t (ms)", |r| format!("{:.1}", r.min_time_ms()));
/// The paper's minimum time, s.
const C_P_MIN_T: Column = ("paper (s)", |r| r.paper.map_or("—".into(), |p| opt(p.min_time_s, |v| format!("{v:.2}"))));
/// The average run time, ms.
const C_AVG_T: Column = ("avg t (ms)", |r| format!("{:.1}", r.avg_time_ms()));
/// The paper's average time, s (marked † when below its own minimum).
const C_P_AVG_T: Column = ("paper (s)", paper_avg_time);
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

/// Tables 2–4: every measured column beside the paper's.
const HERMITE_COLUMNS: &[&[Column]] = &[
    &[C_SCENARIO, C_METHOD, C_M],
    &[C_MIN_L, C_MIN_CLEAR, C_P_MIN_L, C_AVG_L, C_AVG_CLEAR, C_P_AVG_L],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_P_KAPPA, C_MEETS, C_P_MEETS],
    &[C_MIN_T, C_P_MIN_T, C_AVG_T, C_P_AVG_T, C_NODES, C_F1],
    FEASIBILITY,
    FAILURES,
];

/// Table 5: the selection, its totals as the paper adds them, and what was picked.
const FINAL_COLUMNS: &[&[Column]] = &[
    &[C_SCENARIO, C_METHOD, C_FROM],
    &[C_MIN_L, C_MIN_CLEAR, C_P_MIN_L, C_AVG_L, C_AVG_CLEAR],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_P_KAPPA, C_MEETS, C_P_MEETS],
    &[C_SUM_T, C_P_TOTAL, C_MIN_T, C_AVG_T, C_NODES],
    FEASIBILITY,
    &[C_PICKED],
];

/// The spline baseline: no paper columns (the paper gives no numbers for it).
const SPLINE_COLUMNS: &[&[Column]] = &[
    &[C_SCENARIO, C_METHOD, C_M],
    &[C_MIN_L, C_MIN_CLEAR, C_AVG_L, C_AVG_CLEAR],
    &[C_KAPPA, C_KAPPA_SAMPLED, C_MEETS, C_MIN_T, C_AVG_T, C_NODES],
    FEASIBILITY,
    FAILURES,
];

/// Appends a Markdown table of `rows` with the columns of `groups`, in order.
fn table(out: &mut String, groups: &[&[Column]], rows: &[&Row]) {
    let columns: Vec<Column> = groups.concat();
    let _ = writeln!(out, "| {} |", columns.iter().map(|c| c.0).collect::<Vec<_>>().join(" | "));
    let _ = writeln!(out, "|{}", "---|".repeat(columns.len()));
    for r in rows {
        let _ = writeln!(out, "| {} |", columns.iter().map(|c| (c.1)(r)).collect::<Vec<_>>().join(" | "));
    }
    out.push('\n');
}

impl Report {
    /// The rows of `table`, in scenario order (tests check tables through this rather than
    /// through the Markdown).
    pub fn rows_of(&self, table: TableId) -> Vec<&Row> {
        self.rows.iter().filter(|r| r.table == table).collect()
    }

    /// The row of `label` on `scenario` in `table`, e.g. `(TableId::T2, 1, "adaptive")`;
    /// `None` when that scenario was not run.
    pub fn row(&self, table: TableId, scenario: u8, label: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.table == table && r.scenario == scenario && r.label == label)
    }

    /// The report as Markdown: `command` (how it was produced), settings, legend, the tables
    /// with the paper's numbers beside the measured ones, and the list of figures.
    ///
    /// The sections, in order: the title and command; the settings every number depends on
    /// (R, the scenarios, the base seed and how run seeds derive from it, the optimizer's
    /// collision term, the threads and wall time); the legend; Tables 2, 3, 4, 5 and the spline
    /// baseline, each with its notes, skipping tables without rows; the figure list. Everything
    /// but the timing columns and the wall time is the same for the same settings, whatever the
    /// thread count.
    pub fn to_markdown(&self, command: &str) -> String {
        let mut s = String::new();
        self.settings(&mut s, command);
        legend(&mut s);
        self.tables(&mut s);
        self.figure_list(&mut s);
        s
    }

    /// The title, the command, and the settings the numbers depend on: what someone rerunning
    /// the report must give to get the same numbers.
    fn settings(&self, s: &mut String, command: &str) {
        let r = self.runs;
        let term = match self.collision {
            CollisionTerm::PaperSamples => "the paper's sample-only f2 (`--collision paper`, the paper as written)",
            CollisionTerm::Swept => "the swept, tunnelling-proof f2 (`--collision swept`; not the paper's)",
            CollisionTerm::Chord => "the chord (sagitta) f2 (`--collision chord`; not the paper's)",
        };
        let _ = writeln!(s, "# Reproduction of Chen et al. 2024, Tables 2–5 and Figures 3–5\n");
        let _ = writeln!(s, "Produced by `{command}`.\n");
        let _ = writeln!(
            s,
            "- R = {r} independent runs per row; scenarios {}; base seed {}; run k of method i on scenario s is \
             planned with seed `run_seed({}, s, i, k)` (splitmix64 chain, `slimepath::reproduce::run_seed`), \
             method indices {}.",
            self.scenarios.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", "),
            self.base_seed,
            self.base_seed,
            METHODS.iter().enumerate().map(|(i, m)| format!("{m} = {i}")).collect::<Vec<_>>().join(", ")
        );
        let _ = writeln!(s, "- Optimizer's collision term: {term}. Every path is certified on the continuous curve.");
        let _ = writeln!(
            s,
            "- Point robot, κ ≤ 1 /m; N = 20, T = 30 (fixed m), 40 (adaptive), 100 (form 2); start (−10, 10), goal \
             (10, −10) (paper-spec A1); uniform knots, PCHIP (B-spline rows: C2 cubic spline), 100 samples."
        );
        let _ = writeln!(
            s,
            "- {} threads, wall time {:.1} s for {} runs. Times are per run, single-threaded, on this machine; the \
             paper's are MATLAB seconds.\n",
            self.threads,
            self.wall_time.as_secs_f64(),
            self.rows.iter().filter(|r| r.table != TableId::T5).map(|r| r.runs.len()).sum::<usize>()
        );
    }

    /// Tables 2–5 and the spline baseline, each with its notes; tables without rows are left out.
    /// The notes: how often the adaptive method inserted a node, Table 5's κ oddity in the paper,
    /// and what the spline baseline's failure counts mean.
    fn tables(&self, s: &mut String) {
        for (t, title, columns) in [
            (
                TableId::T2,
                "Table 2: scenario 1, LRSMA + Hermite (fixed m, T = 30) and adaptive LRSMA (T = 40)",
                HERMITE_COLUMNS,
            ),
            (
                TableId::T3,
                "Table 3: scenario 2, LRSMA + Hermite (fixed m, T = 30) and adaptive LRSMA (T = 40)",
                HERMITE_COLUMNS,
            ),
            (TableId::T4, "Table 4: curvature-constrained LRSMA (form 2, m = 3, T = 100)", HERMITE_COLUMNS),
            (TableId::T5, "Table 5: final selection", FINAL_COLUMNS),
            (
                TableId::Spline,
                "Cubic-spline (\"B-spline\") baseline, §4.2 and Figs 3–4 (T = 30; the paper gives no numbers)",
                SPLINE_COLUMNS,
            ),
        ] {
            let rows = self.rows_of(t);
            if rows.is_empty() {
                continue;
            }
            let _ = writeln!(s, "## {title}\n");
            table(s, columns, &rows);
            for row in rows.iter().filter(|r| r.label == "adaptive") {
                let _ = writeln!(
                    s,
                    "Adaptive, scenario {}: a node was inserted in {}/{} runs; the returned path has m = 4 in {} \
                     of them.\n",
                    row.scenario,
                    row.count(|o| o.inserted),
                    row.runs.len(),
                    row.count(|o| o.nodes == 4)
                );
            }
            match t {
                TableId::T5 => {
                    let _ = writeln!(
                        s,
                        "The paper's Table 5 gives κ = 0.84 for scenario 1's LRSMA (final) path, which is Table 2's \
                         m = 4 path (31.73 m) with κ = 0.96 there (paper-spec §10b).\n"
                    );
                }
                TableId::Spline => {
                    let _ = writeln!(
                        s,
                        "The paper reports (qualitatively) that B-spline paths leave the search area and break the \
                         curvature limit; **out of bounds** and **κ > 1** count how often that happens here. \
                         Compare the Hermite rows of Tables 2–3.\n"
                    );
                }
                _ => {}
            }
        }
    }

    /// The list of figures, with their captions.
    fn figure_list(&self, s: &mut String) {
        let _ = writeln!(s, "## Figures\n");
        let _ = writeln!(
            s,
            "In `figures/`: Figs 3–4 are the best path of every row (`-feasible`: the shortest certified-feasible one, \
             when the best is not; green when certified feasible, red with the first contact circled when not), Fig 5 \
             the adaptive method's convergence with the node insertions (purple) and stagnation events (orange).\n"
        );
        let _ = writeln!(s, "| file | shows |\n|---|---|");
        for f in &self.figures {
            let _ = writeln!(s, "| `figures/{}` | {} |", f.file, f.caption.replace('|', "/"));
        }
    }
}

/// The legend: what every column means. It is part of the report, not of the docs, so that a
/// report read on its own (`docs/reproduction.md`) explains itself.
fn legend(s: &mut String) {
    let _ = writeln!(s, "## Legend\n");
    for line in [
        "**L** is the certified arc length of the continuous curve, m. **min L (all)**, **avg L (all)**: over all \
         R runs, colliding or not. **min L (f2 = 0)**, **avg L (f2 = 0)**: over the runs whose path is clear at \
         the 100 samples (the paper's f2 = 0), which is all the paper can check, so these are the columns to hold \
         against the paper's. **min L (collision-free)**: over the runs collision-free on the continuous curve (κ \
         not considered). **min L (feasible)**, **avg L (feasible)**: over the certified-feasible runs only.",
        "**best** is the paper's best path: the shortest run with f2 = 0 (the shortest run if none has); \
         **κ_max (best)** its certified maximum curvature and **κ ≤ 1 (best)** whether its proven bound meets the \
         limit; **κ at samples (best)** its largest curvature at the 100 samples, which is what the paper can \
         measure (blind between samples, notably to PCHIP's zero-speed corners at knots, where κ is infinite); \
         **nodes (best)** its m; **f1 (best)** its length as the paper measures it (the 100-sample polyline).",
        "**f2 = 0**: runs clear at the samples. **collision-free**: runs whose path is collision-free on the \
         continuous curve. **feasible**: also inside the search area and within κ ≤ 1 everywhere.",
        "**sample-only**: runs whose path is clear at the 100 samples (the paper's f2 = 0) but crosses an obstacle \
         between them (tunnelling, paper-spec A28). **out of bounds**: the curve leaves the search area [−10, \
         10]². **κ > 1**: the curvature limit is broken somewhere on the curve; **κ > 1 unseen**: broken, but not \
         at any of the 100 samples (κ ≤ 1 there), so the paper's check would pass it.",
        "**paper** columns: the paper's values (paper-spec §10b); † marks an average below the paper's own minimum \
         (impossible, a data error in the paper). **t** is wall time per run, ms; the paper's is in s.",
        "Table 5 is composed run by run from the runs of Tables 2–4: run k of \"LRSMA (final)\" is the selection \
         of `paper-baseline` between run k of lrsma-m4 and form2 (paper-spec §9.4; lrsma-m3 counts for the time \
         only), run k of \"adaptive (final)\" that of `paper` between run k of adaptive and form2 \
         (certified-feasible first, then the fewest violated properties, then the shorter L). Its time is the \
         sum of the sub-runs'; **Σ min t** sums the sub-methods' minimum times, which is how the paper's totals \
         add up (e.g. 3.76 + 4.17 + 9.98 = 17.91 s). **picked**: how often each sub-run was selected.",
    ] {
        let _ = writeln!(s, "- {line}");
    }
    s.push('\n');
}
