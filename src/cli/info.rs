//! `slimepath export-nav2` and `slimepath info`: what slimepath makes of a robot and a map.
//!
//! Both load and describe, and plan nothing. `info` is for checking an import: how many convex
//! parts the obstacles became, which URDF links made the footprint and where the curvature limit
//! came from (a `<planner>` tag, a steering joint's limits, or none), and the same for the
//! sharpness limit (a `<planner>` tag, the steering joints' rate and a declared speed, or none).
//! `export-nav2` prints the same robot in Nav2's terms, so a slimepath plan and a Nav2
//! controller agree on the footprint and the turning radius; the sharpness limit, which no Nav2
//! parameter takes, is a comment there.
//!
//! Both honour `--ignore-link` and `--package-path`, like every robot-loading subcommand.

use super::args::load_robot_report;
use super::Failure;
use clap::Args;
use slimepath::io::{map, urdf};
use slimepath::Error;
use std::path::PathBuf;

/// The arguments of `slimepath export-nav2`.
#[derive(Args)]
pub(super) struct ExportNav2Args {
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
}

/// The arguments of `slimepath info`.
#[derive(Args)]
pub(super) struct InfoArgs {
    /// Map file (RON).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Robot file (URDF).
    #[arg(long)]
    robot: Option<PathBuf>,
}

/// `slimepath export-nav2`: the robot's Nav2 parameters as YAML on stdout: `footprint` (the
/// convex outline) or `robot_radius` for a round robot, and Smac's `minimum_turning_radius`
/// from the curvature limit.
pub(super) fn export_nav2(
    ExportNav2Args { robot }: ExportNav2Args,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let report = load_robot_report(&robot, robot_options)?;
    print!("{}", urdf::nav2_parameters(&report));
    Ok(0)
}

/// `slimepath info`: one line for the map (bounds, obstacles and their convex parts, start and
/// goal), a description of the robot and where its footprint and curvature limit came from.
/// At least one of `--map` and `--robot` is needed.
pub(super) fn run(InfoArgs { map, robot }: InfoArgs, robot_options: &urdf::UrdfOptions) -> Result<u8, Failure> {
    if map.is_none() && robot.is_none() {
        return Err(Error::config("info", "give --map, --robot or both").into());
    }
    if let Some(p) = map {
        let m = map::load_map(&p)?;
        let b = m.world.bounds();
        println!(
            "map {}: bounds [{}, {}] x [{}, {}], {} obstacles ({} convex parts), start ({}, {}), goal ({}, {})",
            m.name,
            b.min.x,
            b.max.x,
            b.min.y,
            b.max.y,
            m.world.obstacles().len(),
            m.world.parts().len(),
            m.start.x,
            m.start.y,
            m.goal.x,
            m.goal.y
        );
    }
    if let Some(p) = robot {
        let report = load_robot_report(&p, robot_options)?;
        print!("{}", urdf::describe_report(&report));
    }
    Ok(0)
}
