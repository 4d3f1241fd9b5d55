//! `slimepath batch`: plan many seeds and print the statistics.
//!
//! The runs and the statistics are [`slimepath::batch::plan_seeds`]'s; this module checks the
//! flags, shows a counter on a terminal, and prints the [`slimepath::batch::BatchStats`] with
//! the map, robot and method they are for.
//!
//! The JSON object's fields: `map`, `robot`, `method`, `seeds`, `certified`, `success_rate`,
//! `best_length`, `q1_length`, `median_length`, `q3_length`, `worst_length` (m, certified runs
//! only, `null` when there are none), `median_time_s` and `max_time_s` (every run). Seeds are
//! `0..N`, so a batch is repeatable, and each run uses the method's default budget.
//!
//! With `--per-seed`, a `runs` array follows, one object per seed: `seed`, `feasible`,
//! `length` (m; when no stage certified, the length of the attempt `slimepath plan --seed`
//! writes), `time_s` and `stage` (`route-first`, `forward-planner` or `route-fallback`, the
//! stage that made the plan). Each run is planned exactly as `slimepath plan` plans it.

use super::args::{in_range, limits, load_robot, method_flag};
use super::Failure;
use anyhow::Context as _;
use clap::Args;
use slimepath::io::{map, urdf};
use slimepath::planner::PlannerConfig;
use std::io::IsTerminal;
use std::path::PathBuf;

/// The arguments of `slimepath batch`.
#[derive(Args)]
pub(super) struct BatchArgs {
    /// Map file (RON).
    #[arg(long, required_unless_present = "suite", conflicts_with = "suite")]
    map: Option<PathBuf>,
    /// Robot file (URDF).
    #[arg(long, required_unless_present = "suite", conflicts_with = "suite")]
    robot: Option<PathBuf>,
    /// Planning procedure.
    #[arg(long, default_value = "slimepath")]
    method: String,
    /// Seeds 0..N (default 20; 3 with --suite).
    #[arg(long, allow_hyphen_values = true)]
    seeds: Option<u64>,
    /// A suite manifest (e.g. maps/suite/suite.ron): plan each of its problems with the default
    /// method and print a markdown table.
    #[arg(long)]
    suite: Option<PathBuf>,
    /// Also list each seed's run (seed, feasible, length, time, the stage that made it) under
    /// "runs".
    #[arg(long, conflicts_with = "suite")]
    per_seed: bool,
    /// With --suite: every curvature-limited robot without a sharpness limit of its own gets
    /// σ_max = κ_max / L (m), a full-lock steering transition in L metres (issue 21's targets
    /// use 1).
    #[arg(long, value_name = "L", requires = "suite")]
    full_lock_length: Option<f64>,
}

/// `slimepath batch`: one JSON object (the statistics, plus `map`, `robot` and `method`). A
/// counter of finished seeds is shown on a terminal.
pub(super) fn run(
    BatchArgs { map, robot, method, seeds, suite, per_seed, full_lock_length }: BatchArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let method = method_flag(&method)?;
    let seeds = in_range("--seeds", seeds.unwrap_or(if suite.is_some() { 3 } else { 20 }), 1, limits::MAX_RUNS, "")?;
    if let Some(path) = suite {
        let full_lock_length =
            full_lock_length.map(|l| in_range("--full-lock-length", l, 1e-6, 1e6, " m")).transpose()?;
        return run_suite(&path, method, seeds, robot_options, full_lock_length);
    }
    let (Some(map), Some(robot)) = (map, robot) else {
        return Err(slimepath::Error::config("--map", "give --map and --robot, or --suite").into());
    };
    let m = map::load_map(&map)?;
    let r = load_robot(&robot, robot_options)?;
    let bar = std::io::stderr().is_terminal();
    let config = PlannerConfig::default().with_method(method);
    let batch = slimepath::batch::plan_batch(&m, &r, &config, seeds, |done| {
        if bar {
            eprint!("\r{done}/{seeds}");
        }
    })?;
    if bar {
        eprintln!();
    }
    let mut doc = serde_json::to_value(&batch.stats).context("serialising the statistics")?;
    if let Some(d) = doc.as_object_mut() {
        d.insert("map".into(), map.display().to_string().into());
        d.insert("robot".into(), robot.display().to_string().into());
        d.insert("method".into(), method.name().into());
        if per_seed {
            d.insert("runs".into(), serde_json::to_value(&batch.runs).context("serialising the runs")?);
        }
    }
    println!("{doc}");
    Ok(0)
}

/// `slimepath batch --suite`: a markdown table, a row per problem of the manifest.
fn run_suite(
    path: &std::path::Path,
    method: slimepath::planner::Method,
    seeds: u64,
    robot_options: &urdf::UrdfOptions,
    full_lock_length: Option<f64>,
) -> Result<u8, Failure> {
    if method != slimepath::planner::Method::Slimepath {
        return Err(slimepath::Error::config("--method", "a suite is planned with the default method only").into());
    }
    let mut progress = |p: &slimepath::suite::ProblemReport| {
        if std::io::stderr().is_terminal() {
            eprintln!("{}: {}/{} certified", p.name, p.certified(), p.runs.len());
        }
    };
    print!("{}", slimepath::suite::run_suite_table(path, seeds, robot_options, full_lock_length, &mut progress)?);
    Ok(0)
}
