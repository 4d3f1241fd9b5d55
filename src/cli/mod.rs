//! The `slimepath` command line: flags in, library calls, output out.
//!
//! Every subcommand has its own module with its clap `Args` struct and one `run` function that
//! turns flags into library objects, calls the library, and prints. Rules about paths, robots
//! and certificates live in the library ([`slimepath::certify::check_path`],
//! [`slimepath::batch::plan_seeds`], [`slimepath::planner::plan_observed`]); what stays here is
//! what only a command line has: flag ranges and messages ([`args`]), file names, progress
//! bars, and exit codes.
//!
//! | subcommand | module | library entry point |
//! |------------|--------|---------------------|
//! | `plan` | [`plan`] | `planner::plan_observed` |
//! | `check` | [`check`] | `certify::check_path` |
//! | `eval` | [`eval`] | `cost::Objective::evaluate`, `certify::certify` |
//! | `batch` | [`batch`] | `batch::plan_seeds` |
//! | `bound` | [`bound`] | `bound::search` |
//! | `import-ros`, `generate` | [`maps`] | `io::ros_map`, `world::generate` |
//! | `reproduce` | [`reproduce`] | `reproduce::reproduce` |
//! | `export-nav2`, `info` | [`info`] | `io::urdf` |
//!
//! Exit codes (also in `--help` and the README): 0 feasible path / success, 1 internal or output
//! error, 2 usage error, 3 invalid map, robot or path file, 4 start or goal in collision or out
//! of bounds, 5 no feasible path. [`Failure`] carries an error with its code.

mod args;
mod batch;
mod bound;
mod check;
mod eval;
mod info;
mod maneuver;
mod maps;
mod plan;
mod reproduce;

use clap::{Parser, Subcommand};
use slimepath::io::urdf;
use slimepath::Error;
use std::path::PathBuf;
use std::process::ExitCode;

/// The exit codes, as `--help` shows them after the options.
const EXIT_CODES: &str = "Exit codes:
  0  success (plan/check: the path is certified feasible)
  1  internal error, or an output file could not be written
  2  usage error (bad flag or value)
  3  invalid map, robot or path file (the message names file, line:column, field or obstacle)
  4  start or goal in collision or outside the map bounds (says which, by how much, against what)
  5  no feasible path (plan: within the budget; the best attempt is still written) / check: not feasible";

/// The command line: a subcommand, and the URDF options every robot-loading subcommand shares.
#[derive(Parser)]
#[command(name = "slimepath", version, about = "Certified, curvature-limited paths for robots with real footprints.", after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Leave this URDF link (and everything below it) out of the robot's footprint; repeatable.
    /// For links whose outline would move (a prismatic joint, an arm) or whose mesh is not at hand.
    #[arg(long = "ignore-link", value_name = "LINK", global = true)]
    ignore_link: Vec<String>,
    /// Where `package://NAME/...` mesh filenames of a URDF point: NAME=DIR, so
    /// `package://NAME/rest` is DIR/rest; repeatable, tried before ROS_PACKAGE_PATH and
    /// AMENT_PREFIX_PATH.
    #[arg(long = "package-path", value_name = "NAME=DIR", global = true, value_parser = args::parse_package_path)]
    package_path: Vec<(String, PathBuf)>,
}

/// The subcommands; each variant's doc comment is its `--help` text.
#[derive(Subcommand)]
enum Command {
    /// Plan a certified path on a map for a robot.
    #[command(after_help = EXIT_CODES)]
    Plan(plan::PlanArgs),
    /// Score given Hermite nodes with the paper's objective; prints one JSON object.
    Eval(eval::EvalArgs),
    /// Certify a path from any planner (plan JSON with `nodes` or `samples`, CSV with x,y columns,
    /// nav_msgs/Path YAML, GeoJSON LineString).
    ///
    /// A node list is rebuilt exactly, from the start, goal and headings the plan file records
    /// (a file that disagrees with the map, or with --start/--goal, is refused). A list of
    /// samples is certified as the polyline through them (turning in place at its corners); when
    /// it has corners and the robot a curvature limit, as the C2 spline through them with the
    /// footprint grown by the proven distance between the two (`deviation_bound`). The output
    /// says which (`certified`).
    #[command(after_help = EXIT_CODES)]
    Check(check::CheckArgs),
    /// Regenerate the paper's Tables 2–5 and Figures 3–5, side by side with the paper's numbers.
    ///
    /// Writes DIR/report.md and DIR/figures/*.svg (DIR and DIR/figures are created if missing)
    /// and prints the report to stdout; progress goes to stderr.
    #[command(after_help = EXIT_CODES)]
    Reproduce(reproduce::ReproduceArgs),
    /// Exact shortest collision-free path for a point or disc robot (ignoring curvature): a
    /// lower bound on the length any planner can reach. Prints JSON; on a map too large for the
    /// exact search, a corridor path instead, with "exact": false (collision-free, not a bound).
    Bound(bound::BoundArgs),
    /// Convert a ROS map_server map (YAML + PGM or PNG) to a slimepath map: occupied cells (and
    /// unknown ones, unless --unknown-free) become exact rectangles, turned with the origin's yaw.
    ImportRos(maps::ImportRosArgs),
    /// Write a seeded random map of small convex polygons at constant density (the benchmark
    /// maps: side 20·sqrt(N/100) m, start and goal 2 m in from opposite corners), or with
    /// --kind a heading-constrained map (parking, racks, clutter, blocks, corridor, track) or one
    /// that needs reversing or turning on the spot (dead-end, parallel-parking,
    /// perpendicular-parking, u-turn, facing-wall).
    Generate(maps::GenerateArgs),
    /// Plan many seeds and print statistics (median, worst, best length, certified count, time):
    /// how `docs/quality.md` was measured. Prints one JSON object; with --suite, a markdown
    /// table with a row per problem of a suite manifest.
    Batch(batch::BatchArgs),
    /// Print the Nav2 parameters for a robot as YAML: `footprint` (its convex outline) or
    /// `robot_radius` for a round robot, and Smac's `minimum_turning_radius`; the sharpness
    /// limit as a comment (Nav2 has no such parameter).
    #[command(name = "export-nav2")]
    ExportNav2(info::ExportNav2Args),
    /// Describe a map and a robot: obstacles, footprint, curvature and sharpness limits and where
    /// they came from.
    Info(info::InfoArgs),
}

/// An error with the exit code it maps to.
struct Failure {
    /// The process exit code.
    code: u8,
    /// What to print after `error: `, with its context chain.
    error: anyhow::Error,
}

/// The exit code of a library error: 3 for a bad input file, 4 for a bad start or goal, 2 for
/// a bad flag, 1 for anything else (an output that could not be written).
fn code_of(e: &Error) -> u8 {
    match e {
        Error::Read { .. } | Error::Syntax { .. } | Error::Invalid { .. } | Error::UnsupportedGeometry { .. } => 3,
        Error::Endpoint { .. } => 4,
        Error::InvalidConfig { .. } => 2,
        Error::OverBudget { .. } => 5,
        _ => 1,
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure { code: code_of(&e), error: e.into() }
    }
}

impl From<anyhow::Error> for Failure {
    fn from(error: anyhow::Error) -> Self {
        let code = error.downcast_ref::<Error>().map_or(1, code_of);
        Failure { code, error }
    }
}

/// Parses the command line, runs the subcommand, and turns its outcome into the exit code.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // clap prints help/version to stdout (exit 0) and usage errors to stderr (exit 2).
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match run(cli) {
        Ok(code) => ExitCode::from(code),
        Err(f) => {
            eprintln!("error: {}", each_cause_once(&f.error));
            ExitCode::from(f.code)
        }
    }
}

/// The error and its causes joined by ": ", each once. The library's messages quote their
/// source (`cannot read: No such file or directory`), so printing the whole chain as anyhow's
/// `{:#}` does said the operating system's reason twice; a cause whose text the message
/// already carries is left out.
fn each_cause_once(error: &anyhow::Error) -> String {
    let mut out = String::new();
    for cause in error.chain() {
        let text = cause.to_string();
        if out.contains(&text) {
            continue;
        }
        if !out.is_empty() {
            out.push_str(": ");
        }
        out.push_str(&text);
    }
    out
}

/// Dispatches to the subcommand's `run`, with the URDF options built once.
fn run(cli: Cli) -> Result<u8, Failure> {
    let robot_options =
        urdf::UrdfOptions { ignore_links: cli.ignore_link, package_paths: cli.package_path, ..Default::default() }
            .with_ros_environment();
    match cli.command {
        Command::Plan(a) => plan::run(a, &robot_options),
        Command::Eval(a) => eval::run(a, &robot_options),
        Command::Check(a) => check::run(a, &robot_options),
        Command::Reproduce(a) => reproduce::run(a),
        Command::ImportRos(a) => maps::import_ros(a),
        Command::Generate(a) => maps::generate(a),
        Command::Bound(a) => bound::run(a, &robot_options),
        Command::Batch(a) => batch::run(a, &robot_options),
        Command::ExportNav2(a) => info::export_nav2(a, &robot_options),
        Command::Info(a) => info::run(a, &robot_options),
    }
}
