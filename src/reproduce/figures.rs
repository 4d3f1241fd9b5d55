//! The figures: Figures 3–4 (the best path of every row, drawn on its map) and Figure 5 (the
//! adaptive method's convergence with its node insertions).
//!
//! Figures are SVG documents ([`crate::output::plan_svg`], [`crate::output::paths_svg`],
//! [`crate::output::history_svg`]) kept in memory with a file name and a caption; the caller
//! writes them under `figures/` and the report lists them. Which run a figure shows follows the
//! tables' rules: the row's [`Row::best`](super::Row::best) path, and, when that one is not
//! certified feasible, the shortest feasible one as well (`-feasible`). One picture per scenario
//! ([`best_paths_figure`]) draws the best path of every method together, with the paper's best
//! length beside each in the legend; the report shows it as an image.

use super::paper::TableId;
use super::runs::{Done, RunOutcome};
use super::table::{fmt_kappa, shortest, Row};
use crate::io::map::Map;
use crate::optimizer::ConvergenceHistory;
use crate::output::{history_svg, paths_svg, plan_svg, LabelledPath};
use crate::planner::Plan;
use crate::robot::Robot;

/// A figure: an SVG file (relative to the output directory's `figures/`) and what it shows.
///
/// The report's figure list is made of the captions, so a reader who only has the Markdown
/// knows what each picture shows and whether its path is certified.
#[derive(Debug, Clone)]
pub struct Figure {
    /// File name, e.g. `s1-adaptive.svg`.
    pub file: String,
    /// One-line description.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// Shown in the report itself as an image, not only listed (the best paths of a scenario).
    pub embedded: bool,
}

/// The figure of `plan`, run `run` of row `label` on `scenario`, saved as `s{scenario}-{file}.svg`;
/// `which` says why this run is shown (`best`, `shortest feasible`). The caption gives the
/// length, κ_max and the verdict in words.
///
/// The verdict names the *first* failure in this order: certified feasible; tunnelling (clear
/// at the samples, colliding between them, the failure the paper cannot see); a collision; out
/// of the search area; above the curvature limit. The picture ([`plan_svg`]) draws the path red
/// when it is not feasible, and circles its first collision when it has one.
#[allow(clippy::too_many_arguments)]
pub(super) fn path_figure(
    map: &Map,
    robot: &Robot,
    scenario: u8,
    file: &str,
    label: &str,
    plan: &Plan,
    run: &RunOutcome,
    which: &str,
) -> Figure {
    let status = if run.feasible() {
        "certified feasible"
    } else if run.sample_only() {
        "NOT feasible: clear at the samples, crosses an obstacle between them"
    } else if !run.collision_free {
        "NOT feasible: collides"
    } else if !run.in_bounds {
        "NOT feasible: leaves the search area"
    } else {
        "NOT feasible: breaks κ ≤ 1"
    };
    let title = format!("Scenario {scenario}, {label}: {which} of the runs (run {})", run.run);
    Figure {
        file: format!("s{scenario}-{file}.svg"),
        caption: format!("{title}; {:.2} m, κ_max {}, {status}", run.length, fmt_kappa(run.max_curvature)),
        svg: plan_svg(&map.world, robot, plan, &title),
        embedded: false,
    }
}

/// The picture of `scenario` with the best path ([`Row::best`](super::Row::best)) of each of
/// `rows` (one per method, in [`super::METHODS`] order; `plans(row)` gives the row's plans in
/// run order), saved as `paper-scenario-{scenario}-best-paths.svg`. Each legend line gives the
/// path's length, κ_max and verdict, and the paper's best length for the method, so the
/// picture answers "does the paper hold" on its own. Spline rows are dashed.
pub(super) fn best_paths_figure<'a>(
    map: &Map,
    scenario: u8,
    rows: &[&Row],
    plans: impl Fn(&Row) -> &'a [Done],
) -> Figure {
    let paths: Vec<LabelledPath<'_>> = rows
        .iter()
        .map(|row| {
            let best = row.best();
            let verdict = if best.feasible() { "certified feasible" } else { "NOT feasible" };
            let paper = row.paper.map_or("paper: no number".to_string(), |p| format!("paper {:.2} m", p.min_length));
            LabelledPath {
                plan: &plans(row)[best.run].plan,
                legend: format!(
                    "{} (run {}): {:.2} m, κ_max {}, {verdict} · {paper}",
                    row.label,
                    best.run,
                    best.length,
                    fmt_kappa(best.max_curvature)
                ),
                dashed: row.table == TableId::Spline,
            }
        })
        .collect();
    let title = format!("Scenario {scenario}: the best path of every method, against the paper's best lengths");
    Figure {
        file: format!("paper-scenario-{scenario}-best-paths.svg"),
        caption: title.clone(),
        svg: paths_svg(&map.world, &paths, &title),
        embedded: true,
    }
}

/// Figure 5 for `scenario`: the convergence of one adaptive run (the shortest feasible run that
/// inserted a node, else the shortest that inserted, else the shortest), and, when some runs
/// inserted, the first five of them together.
///
/// The paper's Figure 5 shows one run whose curve drops where a node is inserted; choosing a
/// run that did insert (and a feasible one, when there is one) shows that moment rather than a
/// run in which nothing happens.
pub(super) fn convergence_figures(scenario: u8, adaptive: &[Done]) -> Vec<Figure> {
    let inserted: Vec<&Done> = adaptive.iter().filter(|d| d.outcome.inserted).collect();
    // The shortest feasible run that inserted a node, else the shortest that inserted, else the
    // shortest run.
    let pick = |pool: &[&Done]| -> Option<usize> {
        let feasible: Vec<&Done> = pool.iter().copied().filter(|d| d.outcome.feasible()).collect();
        let from = if feasible.is_empty() { pool.to_vec() } else { feasible };
        shortest(from.iter().map(|d| &d.outcome)).map(|o| o.run)
    };
    let all: Vec<&Done> = adaptive.iter().collect();
    let k = pick(&inserted).or_else(|| pick(&all)).expect("at least one run");
    let d = &adaptive[k];
    let title = format!("Scenario {scenario}, adaptive LRSMA: convergence of run {k}");
    let mut out = vec![Figure {
        file: format!("s{scenario}-adaptive-convergence.svg"),
        caption: format!(
            "{title} ({:.2} m, m = {}, {}; {})",
            d.outcome.length,
            d.outcome.nodes,
            if d.outcome.feasible() { "feasible" } else { "not feasible" },
            if d.outcome.inserted { "a node was inserted" } else { "no run inserted a node" }
        ),
        svg: history_svg(&d.plan.history, &title),
        embedded: false,
    }];
    let several: Vec<(String, ConvergenceHistory)> = inserted
        .iter()
        .take(5)
        .flat_map(|d| d.plan.history.iter().map(|(_, h)| (format!("run {}", d.outcome.run), h.clone())))
        .collect();
    if !several.is_empty() {
        let title =
            format!("Scenario {scenario}, adaptive LRSMA: the first {} runs that inserted a node", several.len());
        out.push(Figure {
            file: format!("s{scenario}-adaptive-convergence-runs.svg"),
            caption: title.clone(),
            svg: history_svg(&several, &title),
            embedded: false,
        });
    }
    out
}
