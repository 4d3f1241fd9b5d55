//! `slimepath batch`: plan many seeds and print the statistics.
//!
//! The runs and the statistics are [`slimepath::batch::plan_seeds`]'s; this module checks the
//! flags, shows a counter on a terminal, and prints the [`slimepath::batch::BatchStats`] with
//! the map, robot and method they are for.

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
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Planning procedure.
    #[arg(long, default_value = "slimepath")]
    method: String,
    /// Seeds 0..N.
    #[arg(long, default_value_t = 20, allow_hyphen_values = true)]
    seeds: u64,
}

/// `slimepath batch`: one JSON object (the statistics, plus `map`, `robot` and `method`).
pub(super) fn run(
    BatchArgs { map, robot, method, seeds }: BatchArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let method = method_flag(&method)?;
    in_range("--seeds", seeds, 1, limits::MAX_RUNS, "")?;
    let m = map::load_map(&map)?;
    let r = load_robot(&robot, robot_options)?;
    let bar = std::io::stderr().is_terminal();
    let config = PlannerConfig { method, ..Default::default() };
    let stats = slimepath::batch::plan_seeds(&m, &r, &config, seeds, |done| {
        if bar {
            eprint!("\r{done}/{seeds}");
        }
    })?;
    if bar {
        eprintln!();
    }
    let mut doc = serde_json::to_value(&stats).context("serialising the statistics")?;
    if let Some(d) = doc.as_object_mut() {
        d.insert("map".into(), map.display().to_string().into());
        d.insert("robot".into(), robot.display().to_string().into());
        d.insert("method".into(), method.name().into());
    }
    println!("{doc}");
    Ok(0)
}
