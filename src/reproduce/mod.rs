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

use crate::cost::{CollisionTerm, Objective, ObjectiveConfig, Scratch};
use crate::geometry::curve::Interpolation;
use crate::geometry::Real;
use crate::io::map::{load_map, Map};
use crate::io::output::{history_svg, plan_svg};
use crate::io::urdf::load_robot;
use crate::optimizer::{ConvergenceHistory, Event};
use crate::planner::{endpoints_of, plan_in, Method, Plan, PlannerConfig, Standing};
use crate::robot::Robot;
use crate::{Error, Result};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::Mutex;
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

/// One step of splitmix64 (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `run` of method `METHODS[method]` on `scenario`: splitmix64 of the base seed,
/// then of that xor the scenario, the method index and the run index in turn.
pub fn run_seed(base_seed: u64, scenario: u8, method: usize, run: usize) -> u64 {
    [u64::from(scenario), method as u64, run as u64].into_iter().fold(splitmix64(base_seed), |h, v| splitmix64(h ^ v))
}

/// The measured outcome of one run (one certified path).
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

/// The table a row belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableId {
    /// Table 2: scenario 1, fixed-m LRSMA and adaptive LRSMA.
    T2,
    /// Table 3: scenario 2, the same methods.
    T3,
    /// Table 4: curvature-constrained LRSMA (form 2).
    T4,
    /// Table 5: the final selection.
    T5,
    /// The cubic-spline ("B-spline") baseline of §4.2 (no table in the paper).
    Spline,
}

/// What the paper reports for a row (paper-spec §10b); times in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperRow {
    /// The paper's m column.
    pub m: &'static str,
    /// Minimum length, m.
    pub min_length: Real,
    /// Average length, m.
    pub avg_length: Option<Real>,
    /// κ_max of the best path, 1/m.
    pub max_curvature: Real,
    /// Whether the paper says the best path meets κ ≤ 1.
    pub meets: bool,
    /// Minimum time, s.
    pub min_time_s: Option<Real>,
    /// Average time, s.
    pub avg_time_s: Option<Real>,
    /// Table 5's total planning time, s.
    pub total_time_s: Option<Real>,
}

/// The paper's reported values for `label` on `scenario` in `table`, if it reports any.
pub fn paper_row(table: TableId, scenario: u8, label: &str) -> Option<PaperRow> {
    let row = |m, min_length, avg_length, max_curvature, meets, min_t, avg_t, total| PaperRow {
        m,
        min_length,
        avg_length,
        max_curvature,
        meets,
        min_time_s: min_t,
        avg_time_s: avg_t,
        total_time_s: total,
    };
    Some(match (table, scenario, label) {
        (TableId::T2, 1, "lrsma-m3") => row("3", 31.56, Some(32.96), 1.12, false, Some(3.76), Some(3.75), None),
        (TableId::T2, 1, "lrsma-m4") => row("4", 31.73, Some(33.96), 0.96, true, Some(4.17), Some(4.00), None),
        (TableId::T2, 1, "adaptive") => row("[3,4]", 31.72, Some(35.96), 0.85, true, Some(5.44), Some(5.58), None),
        (TableId::T3, 2, "lrsma-m3") => row("3", 31.89, Some(34.70), 1.31, false, Some(2.48), Some(2.33), None),
        (TableId::T3, 2, "lrsma-m4") => row("4", 32.05, Some(35.00), 0.97, true, Some(2.54), Some(2.53), None),
        (TableId::T3, 2, "adaptive") => row("[3,4]", 32.08, Some(35.00), 0.78, true, Some(3.09), Some(3.68), None),
        (TableId::T4, 1, "form2") => row("3", 32.52, None, 0.95, true, Some(9.98), None, None),
        (TableId::T4, 2, "form2") => row("3", 33.22, None, 0.91, true, Some(8.56), None, None),
        (TableId::T5, 1, FINAL_BASELINE) => row("4", 31.73, None, 0.84, true, None, None, Some(17.91)),
        (TableId::T5, 1, FINAL_ADAPTIVE) => row("4", 31.72, None, 0.85, true, None, None, Some(15.42)),
        (TableId::T5, 2, FINAL_BASELINE) => row("4", 32.05, None, 0.97, true, None, None, Some(13.58)),
        (TableId::T5, 2, FINAL_ADAPTIVE) => row("4", 32.08, None, 0.78, true, None, None, Some(11.65)),
        _ => return None,
    })
}

/// Table 5's label of the baseline's final selection (`paper-baseline`).
pub const FINAL_BASELINE: &str = "LRSMA (final)";
/// Table 5's label of the adaptive method's final selection (`paper`).
pub const FINAL_ADAPTIVE: &str = "adaptive (final)";

/// One row of a table: R runs of one method (or one final selection) on one scenario.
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

    /// The shortest certified-feasible run.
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

    /// How many runs satisfy `f`.
    pub fn count(&self, f: impl Fn(&RunOutcome) -> bool) -> usize {
        self.runs.iter().filter(|r| f(r)).count()
    }
}

fn shortest<'a>(runs: impl Iterator<Item = &'a RunOutcome>) -> Option<&'a RunOutcome> {
    runs.fold(None, |best: Option<&RunOutcome>, r| match best {
        Some(b) if b.length <= r.length => Some(b),
        _ => Some(r),
    })
}

/// A figure: an SVG file (relative to the output directory's `figures/`) and what it shows.
#[derive(Debug, Clone)]
pub struct Figure {
    /// File name, e.g. `s1-adaptive.svg`.
    pub file: String,
    /// One-line description.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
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

/// A finished run: its plan and outcome.
struct Done {
    plan: Plan,
    outcome: RunOutcome,
}

fn interpolation_of(method: &Method) -> Interpolation {
    match method {
        Method::LrsmaSpline { .. } | Method::SmaSpline { .. } => Interpolation::CubicSpline,
        _ => Interpolation::Pchip,
    }
}

fn outcome_of(plan: &Plan, map: &Map, robot: &Robot, method: &Method, run: usize) -> RunOutcome {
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
fn select(candidates: &[&RunOutcome]) -> usize {
    let standing = |c: &&RunOutcome| Standing::new(c.collision_free, c.in_bounds, c.curvature_ok, c.length);
    crate::planner::select(candidates.iter().map(standing)).expect("a final selection has candidates")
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
                let plan = plan_in(&map.world, &robot, endpoints_of(map), &planner)?;
                let outcome = outcome_of(&plan, map, &robot, &methods[mi], k);
                let mut n = done.lock().unwrap_or_else(|e| e.into_inner());
                *n += 1;
                progress(*n, total);
                Ok(Done { plan, outcome })
            })
            .collect::<Result<Vec<Done>>>()
    })?;

    let runs = config.runs;
    let block = |si: usize, name: &str| -> &[Done] {
        let mi = METHODS.iter().position(|m| *m == name).expect("a known method");
        let start = (si * METHODS.len() + mi) * runs;
        &results[start..start + runs]
    };
    let mut rows = Vec::new();
    let mut figures = Vec::new();
    for (si, &s) in scenarios.iter().enumerate() {
        let map = &maps[si];
        let single = |table: TableId, name: &'static str, m: &str| Row {
            table,
            scenario: s,
            label: name.to_string(),
            m: m.to_string(),
            components: vec![name],
            runs: block(si, name).iter().map(|d| d.outcome.clone()).collect(),
            paper: paper_row(table, s, name),
            summed_min_time_ms: None,
        };
        let hermite = if s == 1 { TableId::T2 } else { TableId::T3 };
        let mut scenario_rows = vec![
            single(hermite, "lrsma-m3", "3"),
            single(hermite, "lrsma-m4", "4"),
            single(hermite, "adaptive", "[3,4]"),
            single(TableId::T4, "form2", "3"),
        ];
        for name in ["sma-spline-m3", "sma-spline-m4", "lrsma-spline-m3", "lrsma-spline-m4"] {
            scenario_rows.push(single(TableId::Spline, name, &name[name.len() - 1..]));
        }
        // Figures 3–4: the shortest path of every method, and the shortest feasible one when the
        // shortest is not feasible.
        for row in &scenario_rows {
            let plans = block(si, &row.label);
            let best = row.best();
            figures.push(path_figure(map, &robot, s, &row.label, &row.label, &plans[best.run].plan, best, "best"));
            if let Some(f) = row.best_feasible().filter(|f| !best.feasible() && f.run != best.run) {
                let file = format!("{}-feasible", row.label);
                figures.push(path_figure(
                    map,
                    &robot,
                    s,
                    &file,
                    &row.label,
                    &plans[f.run].plan,
                    f,
                    "shortest feasible",
                ));
            }
        }
        // Table 5, composed run by run from the same runs; the components before `first` count
        // for the time only (the baseline's m = 3 run, paper-spec §9.4).
        for (label, file, components, first) in [
            (FINAL_BASELINE, "final-lrsma", vec!["lrsma-m3", "lrsma-m4", "form2"], 1),
            (FINAL_ADAPTIVE, "final-adaptive", vec!["adaptive", "form2"], 0),
        ] {
            let mut picked_plans = Vec::with_capacity(runs);
            let composed: Vec<RunOutcome> = (0..runs)
                .map(|k| {
                    let cands: Vec<&RunOutcome> = components.iter().map(|c| &block(si, c)[k].outcome).collect();
                    let i = first + select(&cands[first..]);
                    picked_plans.push(&block(si, components[i])[k].plan);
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
            figures.push(path_figure(map, &robot, s, file, label, picked_plans[best.run], best, "best"));
            if let Some(f) = row.best_feasible().filter(|f| !best.feasible() && f.run != best.run) {
                let file = format!("{file}-feasible");
                figures.push(path_figure(map, &robot, s, &file, label, picked_plans[f.run], f, "shortest feasible"));
            }
            scenario_rows.push(row);
        }
        // Figure 5: convergence of the adaptive method with its insertion points.
        figures.extend(convergence_figures(s, block(si, "adaptive")));
        rows.extend(scenario_rows);
    }
    let order =
        |t: TableId| [TableId::T2, TableId::T3, TableId::T4, TableId::T5, TableId::Spline].iter().position(|x| *x == t);
    rows.sort_by_key(|r| (order(r.table), r.scenario));
    Ok(Report {
        runs,
        scenarios,
        base_seed: config.base_seed,
        collision: config.collision,
        threads,
        rows,
        figures,
        wall_time: started.elapsed(),
    })
}

#[allow(clippy::too_many_arguments)]
fn path_figure(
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
    }
}

fn convergence_figures(scenario: u8, adaptive: &[Done]) -> Vec<Figure> {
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
        });
    }
    out
}

fn fmt_kappa(k: Real) -> String {
    if k.is_finite() {
        format!("{k:.3}")
    } else {
        "∞".into()
    }
}

fn fmt_len(x: Real) -> String {
    if x.is_finite() {
        format!("{x:.2}")
    } else {
        "—".into()
    }
}

fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn opt(v: Option<Real>, f: fn(Real) -> String) -> String {
    v.map_or_else(|| "—".to_string(), f)
}

/// A column: header and cell.
type Column = (&'static str, fn(&Row) -> String);

fn count_of(row: &Row, f: fn(&RunOutcome) -> bool) -> String {
    format!("{}/{}", row.count(f), row.runs.len())
}

fn paper_avg_time(r: &Row) -> String {
    r.paper.map_or("—".into(), |p| match (p.avg_time_s, p.min_time_s) {
        (Some(a), Some(m)) if a < m => format!("{a:.2} †"),
        (a, _) => opt(a, |v| format!("{v:.2}")),
    })
}

const C_SCENARIO: Column = ("S", |r| r.scenario.to_string());
const C_METHOD: Column = ("method", |r| r.label.clone());
const C_M: Column = ("m", |r| r.m.clone());
const C_MIN_L: Column = ("min L (all)", |r| fmt_len(r.min_length()));
const C_P_MIN_L: Column = ("paper", |r| r.paper.map_or("—".into(), |p| fmt_len(p.min_length)));
const C_MIN_CLEAR: Column = ("min L (f2 = 0)", |r| opt(r.min_clear_length(), fmt_len));
const C_AVG_CLEAR: Column = ("avg L (f2 = 0)", |r| opt(r.avg_clear_length(), fmt_len));
const C_CLEAR: Column = ("f2 = 0", |r| count_of(r, |o| o.sample_collision_free));
const C_AVG_L: Column = ("avg L (all)", |r| fmt_len(r.avg_length()));
const C_P_AVG_L: Column = ("paper", |r| r.paper.map_or("—".into(), |p| opt(p.avg_length, fmt_len)));
const C_KAPPA: Column = ("κ_max (best)", |r| fmt_kappa(r.best().max_curvature));
const C_P_KAPPA: Column = ("paper", |r| r.paper.map_or("—".into(), |p| fmt_kappa(p.max_curvature)));
const C_KAPPA_SAMPLED: Column = ("κ at samples (best)", |r| fmt_kappa(r.best().sampled_curvature));
const C_MEETS: Column = ("κ ≤ 1 (best)", |r| yes_no(r.best().curvature_ok).into());
const C_P_MEETS: Column = ("paper", |r| r.paper.map_or("—".into(), |p| yes_no(p.meets).into()));
const C_MIN_T: Column = ("min t (ms)", |r| format!("{:.1}", r.min_time_ms()));
const C_P_MIN_T: Column = ("paper (s)", |r| r.paper.map_or("—".into(), |p| opt(p.min_time_s, |v| format!("{v:.2}"))));
const C_AVG_T: Column = ("avg t (ms)", |r| format!("{:.1}", r.avg_time_ms()));
const C_P_AVG_T: Column = ("paper (s)", paper_avg_time);
const C_NODES: Column = ("nodes (best)", |r| r.best().nodes.to_string());
const C_F1: Column = ("f1 (best)", |r| fmt_len(r.best().f1));
const C_MIN_FEAS: Column = ("min L (feasible)", |r| opt(r.best_feasible().map(|b| b.length), fmt_len));
const C_MIN_FREE: Column = ("min L (collision-free)", |r| {
    opt(shortest(r.runs.iter().filter(|o| o.collision_free)).map(|b| b.length), fmt_len)
});
const C_AVG_FEAS: Column = ("avg L (feasible)", |r| opt(r.avg_feasible_length(), fmt_len));
const C_FREE: Column = ("collision-free", |r| count_of(r, |o| o.collision_free));
const C_FEASIBLE: Column = ("feasible", |r| count_of(r, RunOutcome::feasible));
const C_SAMPLE_ONLY: Column = ("sample-only", |r| count_of(r, RunOutcome::sample_only));
const C_OUT: Column = ("out of bounds", |r| count_of(r, |o| !o.in_bounds));
const C_KAPPA_BAD: Column = ("κ > 1", |r| count_of(r, |o| !o.curvature_ok));
const C_KAPPA_UNSEEN: Column = ("κ > 1 unseen", |r| count_of(r, |o| !o.curvature_ok && o.sampled_curvature <= 1.0));
const C_FROM: Column = ("selects among", |r| r.components.join(" + "));
const C_SUM_T: Column = ("Σ min t (ms)", |r| opt(r.summed_min_time_ms, |v| format!("{v:.1}")));
const C_P_TOTAL: Column =
    ("paper total (s)", |r| r.paper.map_or("—".into(), |p| opt(p.total_time_s, |v| format!("{v:.2}"))));
const C_PICKED: Column = ("picked", |r| {
    r.components.iter().map(|c| format!("{c} {}", r.count(|o| o.picked == Some(*c)))).collect::<Vec<_>>().join(", ")
});

const HERMITE_COLUMNS: &[Column] = &[
    C_SCENARIO,
    C_METHOD,
    C_M,
    C_MIN_L,
    C_MIN_CLEAR,
    C_P_MIN_L,
    C_AVG_L,
    C_AVG_CLEAR,
    C_P_AVG_L,
    C_KAPPA,
    C_KAPPA_SAMPLED,
    C_P_KAPPA,
    C_MEETS,
    C_P_MEETS,
    C_MIN_T,
    C_P_MIN_T,
    C_AVG_T,
    C_P_AVG_T,
    C_NODES,
    C_F1,
    C_MIN_FREE,
    C_MIN_FEAS,
    C_AVG_FEAS,
    C_CLEAR,
    C_FREE,
    C_FEASIBLE,
    C_SAMPLE_ONLY,
    C_OUT,
    C_KAPPA_BAD,
    C_KAPPA_UNSEEN,
];

const FINAL_COLUMNS: &[Column] = &[
    C_SCENARIO,
    C_METHOD,
    C_FROM,
    C_MIN_L,
    C_MIN_CLEAR,
    C_P_MIN_L,
    C_AVG_L,
    C_AVG_CLEAR,
    C_KAPPA,
    C_KAPPA_SAMPLED,
    C_P_KAPPA,
    C_MEETS,
    C_P_MEETS,
    C_SUM_T,
    C_P_TOTAL,
    C_MIN_T,
    C_AVG_T,
    C_NODES,
    C_MIN_FREE,
    C_MIN_FEAS,
    C_AVG_FEAS,
    C_CLEAR,
    C_FREE,
    C_FEASIBLE,
    C_SAMPLE_ONLY,
    C_PICKED,
];

const SPLINE_COLUMNS: &[Column] = &[
    C_SCENARIO,
    C_METHOD,
    C_M,
    C_MIN_L,
    C_MIN_CLEAR,
    C_AVG_L,
    C_AVG_CLEAR,
    C_KAPPA,
    C_KAPPA_SAMPLED,
    C_MEETS,
    C_MIN_T,
    C_AVG_T,
    C_NODES,
    C_MIN_FREE,
    C_MIN_FEAS,
    C_AVG_FEAS,
    C_CLEAR,
    C_FREE,
    C_FEASIBLE,
    C_SAMPLE_ONLY,
    C_OUT,
    C_KAPPA_BAD,
    C_KAPPA_UNSEEN,
];

fn table(out: &mut String, columns: &[Column], rows: &[&Row]) {
    let _ = writeln!(out, "| {} |", columns.iter().map(|c| c.0).collect::<Vec<_>>().join(" | "));
    let _ = writeln!(out, "|{}", "---|".repeat(columns.len()));
    for r in rows {
        let _ = writeln!(out, "| {} |", columns.iter().map(|c| (c.1)(r)).collect::<Vec<_>>().join(" | "));
    }
    out.push('\n');
}

impl Report {
    /// The rows of `table`, in scenario order.
    pub fn rows_of(&self, table: TableId) -> Vec<&Row> {
        self.rows.iter().filter(|r| r.table == table).collect()
    }

    /// The row of `label` on `scenario` in `table`.
    pub fn row(&self, table: TableId, scenario: u8, label: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.table == table && r.scenario == scenario && r.label == label)
    }

    /// The report as Markdown: `command` (how it was produced), settings, legend, the tables
    /// with the paper's numbers beside the measured ones, and the list of figures.
    pub fn to_markdown(&self, command: &str) -> String {
        let mut s = String::new();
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
            table(&mut s, columns, &rows);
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
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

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

    #[test]
    fn the_paper_rows_are_all_there() {
        for (t, s) in [(TableId::T2, 1), (TableId::T3, 2)] {
            for m in ["lrsma-m3", "lrsma-m4", "adaptive"] {
                assert!(paper_row(t, s, m).is_some());
            }
        }
        for s in 1..=2 {
            assert!(paper_row(TableId::T4, s, "form2").is_some());
            assert!(paper_row(TableId::T5, s, FINAL_BASELINE).is_some());
            assert!(paper_row(TableId::T5, s, FINAL_ADAPTIVE).is_some());
        }
        // Table 5's totals are the sums of the minimum times (paper-spec §9.4).
        let t = |tab, s, m| paper_row(tab, s, m).unwrap().min_time_s.unwrap();
        let total = paper_row(TableId::T5, 1, FINAL_BASELINE).unwrap().total_time_s.unwrap();
        let sum = t(TableId::T2, 1, "lrsma-m3") + t(TableId::T2, 1, "lrsma-m4") + t(TableId::T4, 1, "form2");
        assert!((total - sum).abs() < 1e-9);
    }
}
