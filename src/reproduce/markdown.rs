//! The report as Markdown ([`Report::to_markdown`]) and its tables as CSV
//! ([`Report::csv_tables`]).
//!
//! The page is laid out for a reader holding the paper: first one **compact table per paper
//! table** (at most ten columns, the paper's value after each measured one, in the paper's row
//! order), then one picture per scenario with the best path of every method, then **all the
//! columns** as transposed tables (one line per column, one column per row of the paper's
//! table), then the list of figures. Every table line stays within [`MAX_TABLE_WIDTH`]
//! characters of Markdown source, so no table wraps on a screen. The same full columns are
//! written as CSV, one file per table, under the headers the legend explains.

use super::paper::TableId;
use super::table::{layout, Column, Row, C_METHOD, C_SCENARIO};
use super::{Report, METHODS};
use crate::cost::CollisionTerm;
use std::fmt::Write as _;

/// The widest a table line of the report may be, in characters of Markdown source: about what
/// a screen shows without wrapping (and what renders within a 1,200-pixel page).
pub const MAX_TABLE_WIDTH: usize = 120;

/// One of the report's tables: its section title, its short name (the full columns' heading)
/// and its CSV file.
struct TableText {
    id: TableId,
    title: &'static str,
    short: &'static str,
    csv: &'static str,
}

/// The report's tables, in the paper's order.
const TABLES: [TableText; 5] = [
    TableText {
        id: TableId::T2,
        title: "Table 2: scenario 1, LRSMA + Hermite (fixed m, T = 30) and adaptive LRSMA (T = 40)",
        short: "Table 2",
        csv: "table-2.csv",
    },
    TableText {
        id: TableId::T3,
        title: "Table 3: scenario 2, LRSMA + Hermite (fixed m, T = 30) and adaptive LRSMA (T = 40)",
        short: "Table 3",
        csv: "table-3.csv",
    },
    TableText {
        id: TableId::T4,
        title: "Table 4: curvature-constrained LRSMA (form 2, m = 3, T = 100)",
        short: "Table 4",
        csv: "table-4.csv",
    },
    TableText { id: TableId::T5, title: "Table 5: final selection", short: "Table 5", csv: "table-5.csv" },
    TableText {
        id: TableId::Spline,
        title: "Cubic-spline (\"B-spline\") baseline, §4.2 and Figs 3–4 (T = 30; the paper gives no numbers)",
        short: "Cubic-spline baseline",
        csv: "spline.csv",
    },
];

/// A table cell: Markdown's column separator cannot appear inside one.
fn cell(s: String) -> String {
    s.replace('|', "/")
}

/// The lines of a Markdown table with `columns` and one line per row.
fn table_lines(columns: &[Column], rows: &[&Row]) -> Vec<String> {
    let mut lines = vec![
        format!("| {} |", columns.iter().map(|c| c.0).collect::<Vec<_>>().join(" | ")),
        format!("|{}", "---|".repeat(columns.len())),
    ];
    lines.extend(
        rows.iter().map(|r| format!("| {} |", columns.iter().map(|c| cell((c.1)(r))).collect::<Vec<_>>().join(" | "))),
    );
    lines
}

/// The lines of a transposed table: one line per column of `groups` (named in the first cell),
/// one column per row (headed `S{scenario} {label}`). Thirty columns side by side would wrap
/// over several screens; thirty lines of a few cells do not.
fn transposed_lines(groups: &[&[Column]], rows: &[&Row]) -> Vec<String> {
    let heads: Vec<String> = rows.iter().map(|r| cell(format!("S{} {}", r.scenario, r.label))).collect();
    let mut lines = vec![format!("| column | {} |", heads.join(" | ")), format!("|{}", "---|".repeat(rows.len() + 1))];
    for c in groups.concat() {
        lines.push(format!("| {} | {} |", c.0, rows.iter().map(|r| cell((c.1)(r))).collect::<Vec<_>>().join(" | ")));
    }
    lines
}

/// The widest of `lines`, in characters.
fn width(lines: &[String]) -> usize {
    lines.iter().map(|l| l.chars().count()).max().unwrap_or(0)
}

/// Appends `lines` and a blank line.
fn push_lines(out: &mut String, lines: &[String]) {
    for l in lines {
        let _ = writeln!(out, "{l}");
    }
    out.push('\n');
}

/// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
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

    /// The report as Markdown: `command` (how it was produced), settings, legend, the compact
    /// tables with the paper's numbers beside the measured ones, the best-path pictures, every
    /// column, and the list of figures.
    ///
    /// The sections, in order: the title and command; the settings every number depends on
    /// (R, the scenarios, the base seed and how run seeds derive from it, the optimizer's
    /// collision term, the threads and wall time); the legend; Tables 2, 3, 4, 5 and the spline
    /// baseline as compact tables, each with its notes, skipping tables without rows; the best
    /// paths of every method, one picture per scenario; all the columns of each table; the
    /// figure list. Everything but the timing cells and the wall time is the same for the same
    /// settings, whatever the thread count.
    pub fn to_markdown(&self, command: &str) -> String {
        let mut s = String::new();
        self.settings(&mut s, command);
        legend(&mut s);
        self.compact_tables(&mut s);
        self.best_paths(&mut s);
        self.full_tables(&mut s);
        self.figure_list(&mut s);
        s
    }

    /// Every table with rows, with all its columns (the scenario and the method first), as CSV:
    /// `(file name, text)` pairs such as `("table-2.csv", …)`. The cells are the report's, so the
    /// legend explains them (`69/100` counts, `—` for none, `∞` for a corner, `†` for a paper
    /// average below its own minimum).
    pub fn csv_tables(&self) -> Vec<(String, String)> {
        TABLES
            .iter()
            .filter_map(|tab| {
                let (t, file) = (tab.id, tab.csv);
                let rows = self.rows_of(t);
                if rows.is_empty() {
                    return None;
                }
                let columns: Vec<Column> = [&[C_SCENARIO, C_METHOD][..]]
                    .into_iter()
                    .chain(layout(t).full.iter().copied())
                    .flatten()
                    .copied()
                    .collect();
                let mut text = columns.iter().map(|c| csv_field(c.0)).collect::<Vec<_>>().join(",");
                text.push('\n');
                for r in rows {
                    text.push_str(&columns.iter().map(|c| csv_field(&(c.1)(r))).collect::<Vec<_>>().join(","));
                    text.push('\n');
                }
                Some((file.to_string(), text))
            })
            .collect()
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
        let _ = writeln!(
            s,
            "Produced by `{command}`; its paths are relative to the directory it ran in (with the default `--maps` \
             and `--robot`, the repository root, after `cargo build --release`).\n"
        );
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

    /// Tables 2–5 and the spline baseline as compact tables, each with its notes; tables without
    /// rows are left out. The notes: how often the adaptive method inserted a node, what the
    /// paper leaves out of Tables 4–5, Table 5's κ oddity in the paper, and what the spline
    /// baseline's failure counts mean.
    fn compact_tables(&self, s: &mut String) {
        for TableText { id: t, title, .. } in TABLES {
            let rows = self.rows_of(t);
            if rows.is_empty() {
                continue;
            }
            let _ = writeln!(s, "## {title}\n");
            push_lines(s, &table_lines(layout(t).compact, &rows));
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
            let note = match t {
                TableId::T4 => "The paper gives no average length or time for form 2.",
                TableId::T5 => {
                    "The paper gives no average length for Table 5, and as its time the sum of the sub-methods' \
                     minimum times, against which **Σ min t** is set (the per-run totals are in the full columns). \
                     The paper's Table 5 gives κ = 0.84 for scenario 1's LRSMA (final) path, which is Table 2's \
                     m = 4 path (31.73 m) with κ = 0.96 there (paper-spec §10b)."
                }
                TableId::Spline => {
                    "The paper reports (qualitatively) that B-spline paths leave the search area and break the \
                     curvature limit; **out of bounds** and **κ > 1** count how often that happens here. Compare \
                     the Hermite rows of Tables 2–3."
                }
                TableId::T2 | TableId::T3 => continue,
            };
            let _ = writeln!(s, "{note}\n");
        }
    }

    /// The pictures of the best path of every method, one per scenario, as images.
    fn best_paths(&self, s: &mut String) {
        let shown: Vec<_> = self.figures.iter().filter(|f| f.embedded).collect();
        if shown.is_empty() {
            return;
        }
        let _ = writeln!(s, "## Best paths\n");
        let _ = writeln!(
            s,
            "The best path of every method (the one whose κ_max the tables give), drawn over its map; the legend \
             gives its length beside the paper's best length. Solid: Hermite (PCHIP) methods, dashed: the cubic \
             spline baseline.\n"
        );
        for f in shown {
            let _ = writeln!(s, "![{}](figures/{})\n", f.caption.replace(['[', ']'], ""), f.file);
        }
    }

    /// Every column of every table, transposed (one line per column). A table that would still
    /// be wider than [`MAX_TABLE_WIDTH`] is split into one table per scenario.
    fn full_tables(&self, s: &mut String) {
        let _ = writeln!(s, "## Full columns\n");
        let files: Vec<&str> = TABLES.iter().filter(|t| !self.rows_of(t.id).is_empty()).map(|t| t.csv).collect();
        let _ = writeln!(
            s,
            "Every column of every table, one line per column and one column per row of the table (S1, S2: the \
             scenario). The same columns, one line per row, are in {} beside this report.\n",
            files.iter().map(|f| format!("`{f}`")).collect::<Vec<_>>().join(", ")
        );
        for TableText { id: t, short, .. } in TABLES {
            let rows = self.rows_of(t);
            if rows.is_empty() {
                continue;
            }
            let _ = writeln!(s, "### {short}\n");
            let groups = layout(t).full;
            let whole = transposed_lines(groups, &rows);
            if width(&whole) <= MAX_TABLE_WIDTH {
                push_lines(s, &whole);
                continue;
            }
            for sc in &self.scenarios {
                let part: Vec<&Row> = rows.iter().copied().filter(|r| r.scenario == *sc).collect();
                if !part.is_empty() {
                    push_lines(s, &transposed_lines(groups, &part));
                }
            }
        }
    }

    /// The list of figures, with their captions.
    fn figure_list(&self, s: &mut String) {
        let _ = writeln!(s, "## Figures\n");
        let _ = writeln!(
            s,
            "In `figures/`: the best paths of all methods of a scenario together (above); Figs 3–4 as the best \
             path of every row (`-feasible`: the shortest certified-feasible one, when the best is not; green when \
             certified feasible, red with the first contact circled when not); Fig 5, the adaptive method's \
             convergence with the node insertions (purple) and stagnation events (orange).\n"
        );
        for f in &self.figures {
            let _ = writeln!(s, "- `figures/{}`: {}", f.file, f.caption);
        }
    }
}

/// The legend: what every column and mark means. It is part of the report, not of the docs, so
/// that a report read on its own (`docs/reproduction.md`) explains itself.
fn legend(s: &mut String) {
    let _ = writeln!(s, "## Legend\n");
    for line in [
        "**Compact tables** (one per paper table, in the paper's row order) set each measured value beside the \
         paper's (**paper**, paper-spec §10b). Every other column follows them in [Full columns](#full-columns), \
         and in CSV files beside this report, under the names below.",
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
        "**paper** columns (in the full columns **paper min L**, **paper avg L**, **paper κ_max**, **paper κ ≤ 1**, \
         **paper min t (s)**, **paper avg t (s)**, **paper total (s)**): the paper's values (paper-spec §10b). \
         **t** is wall time per run, ms, written min / avg in the compact tables; the paper's is in s.",
        "Marks: **†** an average below the paper's own minimum (impossible, a data error in the paper); **✗** a \
         κ_max over the limit κ ≤ 1: for ours, the best path's proven bound breaks it (**κ ≤ 1 (best)** is no), \
         for the paper's, the paper says its best path does not meet it.",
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
