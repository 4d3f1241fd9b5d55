//! Reproduction of the paper's Tables 2–5 and Figures 3–5 (`slimepath reproduce`), side by side
//! with the numbers the paper reports (paper-spec §9, §10b).
//!
//! For every scenario the point robot (κ ≤ 1 /m) is planned R times with each of
//! [`METHODS`]: `lrsma-m3`, `lrsma-m4` and `adaptive` (Tables 2–3), `form2` (Table 4) and the
//! cubic-spline ("B-spline") baseline `sma-spline-m3`, `sma-spline-m4`, `lrsma-spline-m3`,
//! `lrsma-spline-m4` (§4.2, Figs 3–4).
//!
//! **Table 5** is composed from the same runs rather than by running `paper` and
//! `paper-baseline` again: for run index k, "LRSMA (final)" selects between run k of `lrsma-m4`
//! and `form2` (paper-spec §9.4; `lrsma-m3` is a component only for the time), and "adaptive
//! (final)" between run k of `adaptive` and `form2`, with the rule of those methods
//! ([`crate::planner::select`]): certified-feasible first, then the fewest violated properties,
//! then the shorter certified length, the earlier sub-run on ties. Its time is the sum of all
//! the components' times, `lrsma-m3` included, as the paper sums them. This is the same selection as `paper` / `paper-baseline`, but
//! not the same random stream: those methods draw their sub-runs from one generator in sequence,
//! here every sub-run has its own seed.
//!
//! **Seeds.** Run k of method i on scenario s is planned with [`run_seed`]`(base, s, i, k)`, a
//! splitmix64 chain, so the whole report repeats from one base seed. Runs go through a rayon pool
//! (each run single-threaded) and are collected in run order, so everything but the timing
//! columns is identical for any thread count.
//!
//! **Collision term.** By default the optimizer sees the paper's sample-only term
//! ([`CollisionTerm::PaperSamples`]) to reproduce the paper as written; every path is still
//! certified on the continuous curve, and the report counts the paths that look clear at the
//! samples but cross an obstacle between them (paper-spec A28).
//!
//! # Layering
//!
//! This is an *application* of the library, not part of it: it plans through the public
//! [`crate::planner`] API like any user would, reads its inputs with [`crate::io`] and draws
//! with [`crate::output`], and nothing in the library depends on it. It stays in the library
//! crate (rather than the binary) so that the integration tests can check the tables through
//! [`reproduce`] and [`Report`] without parsing Markdown. The modules follow the report:
//!
//! | module | what |
//! |---|---|
//! | `runs` | the seed of each run ([`run_seed`]), running the grid in parallel, and the [`RunOutcome`] measured of each run |
//! | `paper` | the paper's tables ([`TableId`]) and its reported numbers ([`paper_row`]) |
//! | `table` | a [`Row`] of runs and its statistics, and the columns of each table (compact and full) |
//! | `markdown` | [`Report::to_markdown`] (compact tables, best-path pictures, full columns) and [`Report::csv_tables`] |
//! | `figures` | Figures 3–5 and the best paths of each scenario as SVG ([`Figure`]) |
//!
//! # Example
//!
//! ```
//! use slimepath::reproduce::{reproduce, ReproduceConfig, TableId};
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let config = ReproduceConfig {
//!     runs: 1,
//!     scenarios: vec![2],
//!     threads: Some(1),
//!     maps_dir: root.join("maps"),
//!     robot: root.join("robots/point.urdf"),
//!     ..Default::default()
//! };
//! let report = reproduce(&config, &|_done, _total| {})?;
//! let row = report.row(TableId::T3, 2, "adaptive").unwrap();
//! assert_eq!(row.runs.len(), 1);
//! assert!(row.paper.is_some()); // the paper's Table 3 numbers, for comparison
//! assert!(report.to_markdown("doc test").contains("## Table 3: scenario 2"));
//! # Ok::<(), slimepath::Error>(())
//! ```

mod figures;
mod markdown;
mod paper;
mod runs;
mod table;

pub use figures::Figure;
pub use markdown::MAX_TABLE_WIDTH;
pub use paper::{paper_row, PaperRow, TableId, FINAL_ADAPTIVE, FINAL_BASELINE};
pub use runs::{run_seed, splitmix64, RunOutcome};
pub use table::Row;

use crate::cost::CollisionTerm;
use crate::io::map::{load_map, Map};
use crate::io::urdf::load_robot;
use crate::robot::Robot;
use crate::{Error, Result};
use figures::{best_paths_figure, convergence_figures, path_figure};
use runs::{run_all, select, Done};
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// The methods run per scenario, in a fixed order. A method's index here enters its run seeds
/// ([`run_seed`]), so the order is part of the report's reproducibility: append, never reorder.
pub const METHODS: [&str; 8] = [
    "lrsma-m3",
    "lrsma-m4",
    "adaptive",
    "form2",
    "sma-spline-m3",
    "sma-spline-m4",
    "lrsma-spline-m3",
    "lrsma-spline-m4",
];

/// Settings of [`reproduce`].
#[derive(Debug, Clone)]
pub struct ReproduceConfig {
    /// Independent runs R per (scenario, method); the paper's statistics are over 100 (A25).
    pub runs: usize,
    /// Scenarios to run (1 and/or 2).
    pub scenarios: Vec<u8>,
    /// Base seed of every run seed.
    pub base_seed: u64,
    /// Worker threads; `None` for one per core.
    pub threads: Option<usize>,
    /// Collision term the optimizer sees (certification is always continuous).
    pub collision: CollisionTerm,
    /// Directory holding `paper-scenario-1.ron` and `paper-scenario-2.ron`.
    pub maps_dir: PathBuf,
    /// The robot (the paper's: `robots/point.urdf`, a point with κ ≤ 1 /m).
    pub robot: PathBuf,
}

impl Default for ReproduceConfig {
    fn default() -> Self {
        ReproduceConfig {
            runs: 100,
            scenarios: vec![1, 2],
            base_seed: 2024,
            threads: None,
            collision: CollisionTerm::PaperSamples,
            maps_dir: PathBuf::from("maps"),
            robot: PathBuf::from("robots/point.urdf"),
        }
    }
}

impl ReproduceConfig {
    /// Checks the settings without running anything.
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] for zero runs, zero threads, no scenario or one other than 1 and 2.
    pub fn validate(&self) -> Result<()> {
        if self.runs == 0 {
            return Err(Error::config("runs", "must be at least 1"));
        }
        if self.threads == Some(0) {
            return Err(Error::config("threads", "must be at least 1"));
        }
        if self.scenarios.is_empty() {
            return Err(Error::config("scenarios", "give at least one scenario"));
        }
        if let Some(s) = self.scenarios.iter().find(|s| !(1..=2).contains(*s)) {
            return Err(Error::config("scenarios", format!("the paper has scenarios 1 and 2, not {s}")));
        }
        Ok(())
    }
}

impl ReproduceConfig {
    /// [`ReproduceConfig::validate`], then reads the scenario maps and the robot, so that a
    /// caller can refuse bad input before it creates any output folder.
    ///
    /// # Errors
    /// As [`ReproduceConfig::validate`]; file errors for the maps or the robot.
    pub fn check_inputs(&self) -> Result<()> {
        self.validate()?;
        for s in &self.scenarios {
            load_map(&self.maps_dir.join(format!("paper-scenario-{s}.ron")))?;
        }
        load_robot(&self.robot)?;
        Ok(())
    }
}

/// The result of [`reproduce`]: rows per paper table and the figures.
#[derive(Debug, Clone)]
pub struct Report {
    /// Runs R per row.
    pub runs: usize,
    /// Scenarios run.
    pub scenarios: Vec<u8>,
    /// Base seed.
    pub base_seed: u64,
    /// Collision term the optimizer saw.
    pub collision: CollisionTerm,
    /// Worker threads used.
    pub threads: usize,
    /// Every row, table by table.
    pub rows: Vec<Row>,
    /// Figures 3–5 (best paths, convergence).
    pub figures: Vec<Figure>,
    /// Wall time of the whole reproduction.
    pub wall_time: Duration,
}

/// Runs the reproduction. `progress(done, total)` is called after every run, one call at a time,
/// with `done` counting up to `total`.
///
/// # Errors
/// [`Error::InvalidConfig`] for zero runs, zero threads or an unknown scenario; file errors for
/// the maps or the robot; any planning error.
pub fn reproduce(config: &ReproduceConfig, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<Report> {
    let started = Instant::now();
    config.validate()?;
    let mut scenarios = config.scenarios.clone();
    scenarios.sort_unstable();
    scenarios.dedup();
    let maps: Vec<Map> = scenarios
        .iter()
        .map(|s| load_map(&config.maps_dir.join(format!("paper-scenario-{s}.ron"))))
        .collect::<Result<_>>()?;
    let robot = load_robot(&config.robot)?;
    let (results, threads) = run_all(config, &scenarios, &maps, &robot, progress)?;
    let grid = Grid { results: &results, runs: config.runs };
    let mut rows = Vec::new();
    let mut figures = Vec::new();
    for (si, &s) in scenarios.iter().enumerate() {
        let scene = Scenario { grid: &grid, si, s, map: &maps[si], robot: &robot };
        let first_figure = figures.len();
        let mut scenario_rows = scene.method_rows(&mut figures);
        // One picture of every method's best path, ahead of the scenario's per-row ones.
        let methods: Vec<&Row> = scenario_rows.iter().collect();
        figures.insert(first_figure, best_paths_figure(&maps[si], s, &methods, |r| grid.block(si, &r.label)));
        // The components before `first` count for the time only (the baseline's m = 3 run,
        // paper-spec §9.4).
        for (label, file, components, first) in [
            (FINAL_BASELINE, "final-lrsma", vec!["lrsma-m3", "lrsma-m4", "form2"], 1),
            (FINAL_ADAPTIVE, "final-adaptive", vec!["adaptive", "form2"], 0),
        ] {
            let row = scene.final_row(&scenario_rows, label, file, (components, first), &mut figures);
            scenario_rows.push(row);
        }
        // Figure 5: convergence of the adaptive method with its insertion points.
        figures.extend(convergence_figures(s, grid.block(si, "adaptive")));
        rows.extend(scenario_rows);
    }
    let order =
        |t: TableId| [TableId::T2, TableId::T3, TableId::T4, TableId::T5, TableId::Spline].iter().position(|x| *x == t);
    rows.sort_by_key(|r| (order(r.table), r.scenario));
    Ok(Report {
        runs: config.runs,
        scenarios,
        base_seed: config.base_seed,
        collision: config.collision,
        threads,
        rows,
        figures,
        wall_time: started.elapsed(),
    })
}

/// The finished runs in grid order (scenario, method, run), for looking up one method's runs.
struct Grid<'a> {
    results: &'a [Done],
    /// Runs per (scenario, method).
    runs: usize,
}

impl Grid<'_> {
    /// The runs of method `name` on scenario index `si`, in run order.
    fn block(&self, si: usize, name: &str) -> &[Done] {
        let mi = METHODS.iter().position(|m| *m == name).expect("a known method");
        let start = (si * METHODS.len() + mi) * self.runs;
        &self.results[start..start + self.runs]
    }
}

/// One scenario's share of the report: its runs, map and robot.
struct Scenario<'a> {
    grid: &'a Grid<'a>,
    /// Index into the sorted scenarios.
    si: usize,
    /// The scenario number, 1 or 2.
    s: u8,
    map: &'a Map,
    robot: &'a Robot,
}

impl Scenario<'_> {
    /// The row of one method.
    fn single(&self, table: TableId, name: &'static str, m: &str) -> Row {
        Row {
            table,
            scenario: self.s,
            label: name.to_string(),
            m: m.to_string(),
            components: vec![name],
            runs: self.grid.block(self.si, name).iter().map(|d| d.outcome.clone()).collect(),
            paper: paper_row(table, self.s, name),
            summed_min_time_ms: None,
        }
    }

    /// The rows of Tables 2–4 and of the spline baseline, adding Figures 3–4 for each: the
    /// shortest path of every method, and the shortest feasible one when the shortest is not
    /// feasible.
    fn method_rows(&self, figures: &mut Vec<Figure>) -> Vec<Row> {
        let (map, robot, s) = (self.map, self.robot, self.s);
        let hermite = if s == 1 { TableId::T2 } else { TableId::T3 };
        let mut scenario_rows = vec![
            self.single(hermite, "lrsma-m3", "3"),
            self.single(hermite, "lrsma-m4", "4"),
            self.single(hermite, "adaptive", "[3,4]"),
            self.single(TableId::T4, "form2", "3"),
        ];
        for name in ["sma-spline-m3", "sma-spline-m4", "lrsma-spline-m3", "lrsma-spline-m4"] {
            scenario_rows.push(self.single(TableId::Spline, name, &name[name.len() - 1..]));
        }
        for row in &scenario_rows {
            let plans = self.grid.block(self.si, &row.label);
            let best = row.best();
            figures.push(path_figure(map, robot, s, &row.label, &row.label, &plans[best.run].plan, best, "best"));
            if let Some(f) = row.best_feasible().filter(|f| !best.feasible() && f.run != best.run) {
                let file = format!("{}-feasible", row.label);
                figures.push(path_figure(map, robot, s, &file, &row.label, &plans[f.run].plan, f, "shortest feasible"));
            }
        }
        scenario_rows
    }

    /// A Table 5 row, composed run by run from the same runs: run k selects among run k of each
    /// of `components` from index `first` on (see [`runs::select`]), with the sum of all their
    /// times (the ones before `first` count for the time only). Adds its figures.
    fn final_row(
        &self,
        scenario_rows: &[Row],
        label: &'static str,
        file: &str,
        (components, first): (Vec<&'static str>, usize),
        figures: &mut Vec<Figure>,
    ) -> Row {
        let (map, robot, s, runs) = (self.map, self.robot, self.s, self.grid.runs);
        let mut picked_plans = Vec::with_capacity(runs);
        let composed: Vec<RunOutcome> = (0..runs)
            .map(|k| {
                let cands: Vec<&RunOutcome> =
                    components.iter().map(|c| &self.grid.block(self.si, c)[k].outcome).collect();
                let i = first + select(&cands[first..]);
                picked_plans.push(&self.grid.block(self.si, components[i])[k].plan);
                RunOutcome {
                    time_ms: cands.iter().map(|c| c.time_ms).sum(),
                    picked: Some(components[i]),
                    ..cands[i].clone()
                }
            })
            .collect();
        let summed = components
            .iter()
            .map(|c| scenario_rows.iter().find(|r| r.label == *c).expect("a sub-method row").min_time_ms())
            .sum();
        let row = Row {
            table: TableId::T5,
            scenario: s,
            label: label.to_string(),
            m: "[3,4]".into(),
            components,
            runs: composed,
            paper: paper_row(TableId::T5, s, label),
            summed_min_time_ms: Some(summed),
        };
        let best = row.best();
        figures.push(path_figure(map, robot, s, file, label, picked_plans[best.run], best, "best"));
        if let Some(f) = row.best_feasible().filter(|f| !best.feasible() && f.run != best.run) {
            let file = format!("{file}-feasible");
            figures.push(path_figure(map, robot, s, &file, label, picked_plans[f.run], f, "shortest feasible"));
        }
        row
    }
}
