//! Command-line front end. Flags become library objects here; everything else is the library.
//!
//! Exit codes (also in `--help` and the README):
//! 0 feasible path / success, 1 internal or output error, 2 usage error, 3 invalid map, robot
//! or path file, 4 start or goal in collision or out of bounds, 5 no feasible path.

use anyhow::Context as _;
use clap::{Args, Parser, Subcommand, ValueEnum};
use slimepath::certify::certify;
use slimepath::cost::{CollisionTerm, Objective, ObjectiveConfig, Scratch};
use slimepath::geometry::curve::{Knots, PathCurve};
use slimepath::geometry::Point;
use slimepath::io::output::{self, PathInput, PlanReport};
use slimepath::io::{map, urdf};
use slimepath::planner::{self, Method, PlannerConfig};
use slimepath::Error;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

const EXIT_CODES: &str = "Exit codes:
  0  success (plan/check: the path is certified feasible)
  1  internal error, or an output file could not be written
  2  usage error (bad flag or value)
  3  invalid map, robot or path file (the message names file, line:column, field or obstacle)
  4  start or goal in collision or outside the map bounds (says which, by how much, against what)
  5  no feasible path (plan: within the budget; the best attempt is still written) / check: not feasible";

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
    #[arg(long = "package-path", value_name = "NAME=DIR", global = true, value_parser = parse_package_path)]
    package_path: Vec<(String, PathBuf)>,
}

/// `--package-path NAME=DIR`: a package name (no `/`, as in `package://NAME/...`) and an
/// existing directory.
fn parse_package_path(value: &str) -> Result<(String, PathBuf), String> {
    let Some((name, dir)) = value.split_once('=') else {
        return Err(format!("'{value}' is not NAME=DIR (e.g. husky_description=/opt/ros/share/husky_description)"));
    };
    if name.is_empty() || name.contains('/') || name.trim() != name {
        return Err(format!("'{name}' is not a package name: it must be non-empty, without '/' or surrounding spaces"));
    }
    if dir.is_empty() {
        return Err(format!("no directory given for package '{name}'"));
    }
    if !std::path::Path::new(dir).is_dir() {
        return Err(format!("'{dir}' (package '{name}') is not a directory"));
    }
    Ok((name.to_string(), PathBuf::from(dir)))
}

/// Loads the robot with `--ignore-link` and `--package-path`, printing the loader's warnings on
/// stderr.
fn load_robot_report(path: &std::path::Path, options: &urdf::UrdfOptions) -> Result<urdf::RobotReport, Error> {
    let report = urdf::load_robot_report(path, options)?;
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    Ok(report)
}

/// Ranges of the numeric flags: what the code handles in bounded time and memory. Values
/// outside are refused with exit 2, never clamped (a clamped curvature limit or padding would
/// certify something other than what was asked).
mod limits {
    /// `--iterations`: the paper uses 30 to 100; a million keeps the history and the time
    /// bounded (the SMA schedules need 1 - 1/T < 1 in f64 anyway).
    pub const MAX_ITERATIONS: usize = 1_000_000;
    /// `--population`: N = 20 in the paper; 10,000 vectors of a few dozen nodes stay small.
    pub const MAX_POPULATION: usize = 10_000;
    /// `--time-limit`, s (about 11.6 days; `Duration` itself overflows near 1.8e19 s).
    pub const MAX_TIME_LIMIT: f64 = 1e6;
    /// `--samples` of the `slimepath` method, which raises it to one per 15 cm up to 400.
    pub const MAX_SAMPLES_SLIMEPATH: usize = 400;
    /// `--samples` of every other method and of `eval`.
    pub const MAX_SAMPLES: usize = 10_000;
    /// `--max-nodes`: the adaptive run starts from 3 nodes.
    pub const MIN_NODES: usize = 3;
    /// `--max-nodes`.
    pub const MAX_NODES: usize = 100;
    /// `--max-curvature`, 1/m: a turning radius of 1e9 m is 100 × the largest map coordinate
    /// (1e7 m); below it the seeding geometry overflows (1/κ squared).
    pub const MIN_CURVATURE: f64 = 1e-9;
    /// `--max-curvature`, 1/m: a turning radius of 1 nm.
    pub const MAX_CURVATURE: f64 = 1e9;
    /// `--padding`, m.
    pub const MAX_PADDING: f64 = 1000.0;
    /// `batch --seeds` and `reproduce --runs`.
    pub const MAX_RUNS: u64 = 100_000;
    /// |yaw| of `--start`/`--goal`, rad.
    pub const MAX_YAW: f64 = std::f64::consts::TAU;
}

/// `--method NAME`, with the error naming the flag.
fn method_flag(name: &str) -> Result<Method, Error> {
    Method::from_name(name).map_err(|e| match e {
        Error::InvalidConfig { reason, .. } => Error::config("--method", reason),
        e => e,
    })
}

/// `value` if it lies in `lo..=hi`, else a usage error naming the flag, the value and the range.
fn in_range<T: PartialOrd + std::fmt::Display>(flag: &str, value: T, lo: T, hi: T, what: &str) -> Result<T, Error> {
    if value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::config(flag, format!("{value} is out of range: allowed {lo} to {hi}{what}")))
    }
}

/// A float for a message: exponent form when it is very large or small, so `1e300` does not
/// print as 301 digits.
fn num(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A finite `value` (a float flag) in `lo..=hi`, else a usage error.
fn float_in_range(flag: &str, value: f64, lo: f64, hi: f64, what: &str) -> Result<f64, Error> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::config(flag, format!("{} is out of range: allowed {} to {}{what}", num(value), num(lo), num(hi))))
    }
}

/// Parses `x,y` or `x,y,yaw` (m, m, rad) from a command-line flag: coordinates within the
/// ±1e7 m every map coordinate must be in, a yaw within ±2π.
fn parse_pose(flag: &str, text: &str) -> Result<(Point, Option<f64>), Error> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let v: Vec<f64> = parts.iter().filter_map(|t| t.parse().ok()).filter(|x: &f64| x.is_finite()).collect();
    let (p, yaw) = match (parts.len(), &v[..]) {
        (2, [x, y]) => (Point::new(*x, *y), None),
        (3, [x, y, yaw]) => (Point::new(*x, *y), Some(*yaw)),
        _ => return Err(Error::config(flag, format!("expected \"x,y\" or \"x,y,yaw\" (m, m, rad), got \"{text}\""))),
    };
    let max = slimepath::world::MAX_COORDINATE;
    if let Some(c) = [p.x, p.y].into_iter().find(|c| c.abs() > max) {
        return Err(Error::config(flag, format!("coordinate {} is out of range: allowed ±{max:e} m", num(c))));
    }
    if let Some(y) = yaw.filter(|y| y.abs() > limits::MAX_YAW) {
        return Err(Error::config(flag, format!("yaw {} is out of range: allowed ±2π rad", num(y))));
    }
    Ok((p, yaw))
}

/// Grows the robot's footprint by `--padding` (m), returning the padding applied.
fn apply_padding(robot: &mut slimepath::robot::Robot, padding: Option<f64>) -> Result<f64, Error> {
    let Some(p) = padding else { return Ok(0.0) };
    float_in_range("--padding", p, 0.0, limits::MAX_PADDING, " m")?;
    robot.footprint = robot
        .footprint
        .padded(p)
        .ok_or_else(|| Error::config("--padding", format!("must be a finite distance ≥ 0 m, got {p}")))?;
    Ok(p)
}

/// `--threads N` capped at the machine's cores (more only adds start-up time: 3,000 threads
/// took a minute to start), saying so on stderr when it caps.
fn thread_count(flag_value: usize) -> Result<usize, Error> {
    if flag_value == 0 {
        return Err(Error::config("--threads", "0 is out of range: allowed 1 or more (capped at the machine's cores)"));
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if flag_value > cores {
        eprintln!("note: --threads {flag_value} capped at {cores}, the machine's cores");
    }
    Ok(flag_value.min(cores))
}

/// Whether `id` is a ROS frame id slimepath writes: `[A-Za-z_/][A-Za-z0-9_/]*` (the ROS 1 graph
/// resource name rule, which TF2 and Nav2 frame names follow). Anything else is refused rather
/// than quoted, so the nav_msgs YAML never needs escaping.
fn is_ros_frame_id(id: &str) -> bool {
    let mut chars = id.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '/')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/')
}

/// Formats of `plan --out`.
#[derive(Clone, Copy, Debug, PartialEq, ValueEnum)]
enum OutFormat {
    /// The full report (the JSON contract).
    Json,
    /// Samples: s,x,y,theta,kappa.
    Csv,
    /// nav_msgs/Path as YAML.
    NavPath,
    /// A GeoJSON LineString feature.
    Geojson,
}

impl OutFormat {
    fn from_extension(path: &std::path::Path) -> Option<OutFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "json" => Some(OutFormat::Json),
            "csv" => Some(OutFormat::Csv),
            "yaml" | "yml" => Some(OutFormat::NavPath),
            "geojson" => Some(OutFormat::Geojson),
            _ => None,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum KnotsArg {
    Uniform,
    Chord,
}

impl From<KnotsArg> for Knots {
    fn from(k: KnotsArg) -> Knots {
        match k {
            KnotsArg::Uniform => Knots::Uniform,
            KnotsArg::Chord => Knots::ChordLength,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum CollisionArg {
    /// The paper's sample-only violation (can be tunnelled).
    Paper,
    /// Samples inflated by half the motion to their neighbours (cannot be tunnelled).
    Swept,
    /// Point robots: chords inflated by their sagitta (tight; needs dense samples).
    Chord,
}

impl From<CollisionArg> for CollisionTerm {
    fn from(c: CollisionArg) -> CollisionTerm {
        match c {
            CollisionArg::Paper => CollisionTerm::PaperSamples,
            CollisionArg::Swept => CollisionTerm::Swept,
            CollisionArg::Chord => CollisionTerm::Chord,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum ScenarioArg {
    /// Scenario 1 (25 unit circles).
    #[value(name = "1")]
    One,
    /// Scenario 2 (9 large circles).
    #[value(name = "2")]
    Two,
    /// Both.
    All,
}

#[derive(Subcommand)]
enum Command {
    /// Plan a certified path on a map for a robot.
    #[command(after_help = EXIT_CODES)]
    Plan(PlanArgs),
    /// Score given Hermite nodes with the paper's objective; prints one JSON object.
    Eval(EvalArgs),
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
    Check(CheckArgs),
    /// Regenerate the paper's Tables 2–5 and Figures 3–5, side by side with the paper's numbers.
    ///
    /// Writes DIR/report.md and DIR/figures/*.svg (DIR and DIR/figures are created if missing)
    /// and prints the report to stdout; progress goes to stderr.
    #[command(after_help = EXIT_CODES)]
    Reproduce(ReproduceArgs),
    /// Exact shortest collision-free path for a point or disc robot (ignoring curvature): a
    /// lower bound on the length any planner can reach. Prints JSON; on a map too large for the
    /// exact search, a corridor path instead, with "exact": false (collision-free, not a bound).
    Bound(BoundArgs),
    /// Convert a ROS map_server map (YAML + PGM or PNG) to a slimepath map: occupied cells (and
    /// unknown ones, unless --unknown-free) become exact rectangles, turned with the origin's yaw.
    ImportRos(ImportRosArgs),
    /// Write a seeded random map of small convex polygons at constant density (the benchmark
    /// maps: side 20·sqrt(N/100) m, start and goal 2 m in from opposite corners), or with
    /// --kind a heading-constrained map (parking, racks, clutter, blocks, corridor, track) or one
    /// that needs reversing or turning on the spot (dead-end, parallel-parking,
    /// perpendicular-parking, u-turn, facing-wall).
    Generate(GenerateArgs),
    /// Plan many seeds and print statistics (median, worst, best length, certified count, time):
    /// how `docs/quality.md` was measured. Prints one JSON object; with --suite, a markdown
    /// table with a row per problem of a suite manifest.
    Batch(BatchArgs),
    /// Print the Nav2 parameters for a robot as YAML: `footprint` (its convex outline) or
    /// `robot_radius` for a round robot, and Smac's `minimum_turning_radius`.
    #[command(name = "export-nav2")]
    ExportNav2(ExportNav2Args),
    /// Describe a map and a robot: obstacles, footprint, curvature limit and where it came from.
    Info(InfoArgs),
}

/// The arguments of `slimepath plan`.
#[derive(Args)]
struct PlanArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Planning procedure (see `--help` for names).
    #[arg(long, default_value = "slimepath", long_help = format!("Planning procedure: {}", Method::NAMES.join(", ")))]
    method: String,
    /// Seed; without it one is picked and reported, so any run can be repeated.
    #[arg(long, allow_hyphen_values = true)]
    seed: Option<u64>,
    /// Iterations T of every optimizer run (default: the paper's per procedure).
    #[arg(long, allow_hyphen_values = true)]
    iterations: Option<usize>,
    /// Population size N.
    #[arg(long, default_value_t = 20, allow_hyphen_values = true)]
    population: usize,
    /// Wall-clock budget, s; the best result so far is returned.
    #[arg(long, allow_hyphen_values = true)]
    time_limit: Option<f64>,
    /// Objective samples n_s.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    samples: usize,
    /// Knot spacing.
    #[arg(long, value_enum, default_value = "uniform")]
    knots: KnotsArg,
    /// Collision term the optimizer sees (certification is always continuous).
    #[arg(long, value_enum, default_value = "swept")]
    collision: CollisionArg,
    /// Largest node count for adaptive insertion.
    #[arg(long, default_value_t = 4, allow_hyphen_values = true)]
    max_nodes: usize,
    /// Evaluate populations on all cores (same result as serial).
    #[arg(long)]
    parallel: bool,
    /// Threads for parallel evaluation (implies --parallel when above 1; the result does not
    /// depend on it).
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<usize>,
    /// Override the robot's curvature limit, 1/m.
    #[arg(long, allow_hyphen_values = true)]
    max_curvature: Option<f64>,
    /// Start "x,y" or "x,y,yaw" (m, m, rad), instead of the map's (its heading is then free
    /// unless given).
    #[arg(long, allow_hyphen_values = true)]
    start: Option<String>,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad), instead of the map's.
    #[arg(long, allow_hyphen_values = true)]
    goal: Option<String>,
    /// Keep the footprint at least this far from every obstacle and the map edge, m: the
    /// footprint is grown by it before planning and certification (Nav2's
    /// footprint_padding). The certificate is then for the padded footprint.
    #[arg(long, allow_hyphen_values = true)]
    padding: Option<f64>,
    /// Write the plan to FILE; the format follows --format, else the extension: .json (the
    /// full report), .csv (samples s,x,y,theta,kappa), .yaml/.yml (nav_msgs/Path),
    /// .geojson (a LineString feature).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Format of --out (default: from its extension).
    #[arg(long, value_enum)]
    format: Option<OutFormat>,
    /// frame_id of a nav-path output.
    #[arg(long, default_value = "map")]
    frame_id: String,
    /// Draw the map, path and footprint to FILE.svg.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Draw the convergence history to FILE.svg.
    #[arg(long)]
    history: Option<PathBuf>,
    /// Draw curvature and clearance along the path to FILE.svg.
    #[arg(long)]
    profile: Option<PathBuf>,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// The arguments of `slimepath eval`.
#[derive(Args)]
struct EvalArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Nodes between start and goal: "x1,y1;x2,y2;…".
    #[arg(long, allow_hyphen_values = true)]
    nodes: String,
    /// Knot spacing.
    #[arg(long, value_enum, default_value = "uniform")]
    knots: KnotsArg,
    /// Samples n_s.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    samples: usize,
    /// Collision term for f2 (default: the paper's, which the test vectors use).
    #[arg(long, value_enum, default_value = "paper")]
    collision: CollisionArg,
}

/// The arguments of `slimepath check`.
#[derive(Args)]
struct CheckArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Path file.
    #[arg(long)]
    path: PathBuf,
    /// Knot spacing of a node list (default: what the file says, else uniform).
    #[arg(long, value_enum)]
    knots: Option<KnotsArg>,
    /// Certify the footprint grown by this much, m (as `plan --padding`; default: the padding
    /// the plan file records, else 0).
    #[arg(long, allow_hyphen_values = true)]
    padding: Option<f64>,
    /// Start "x,y" or "x,y,yaw" (m, m, rad) the path was planned from, instead of the map's
    /// (as `plan --start`).
    #[arg(long, allow_hyphen_values = true)]
    start: Option<String>,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad), instead of the map's (as `plan --goal`).
    #[arg(long, allow_hyphen_values = true)]
    goal: Option<String>,
}

/// The arguments of `slimepath reproduce`.
#[derive(Args)]
struct ReproduceArgs {
    /// Independent runs R per method and scenario.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    runs: usize,
    /// Scenario: 1, 2 or all.
    #[arg(long, value_enum, default_value = "all")]
    scenario: ScenarioArg,
    /// Output directory.
    #[arg(long, default_value = "reproduction")]
    out: PathBuf,
    /// Worker threads (default: one per core); the report does not depend on it, timings aside.
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<usize>,
    /// Base seed of every run's seed.
    #[arg(long, default_value_t = 2024, allow_hyphen_values = true)]
    seed: u64,
    /// Collision term the optimizer sees: the paper's (as written) or the swept one.
    #[arg(long, value_enum, default_value = "paper")]
    collision: CollisionArg,
    /// Directory with paper-scenario-1.ron and paper-scenario-2.ron.
    #[arg(long, default_value = "maps")]
    maps: PathBuf,
    /// The robot (the paper's point robot with κ ≤ 1 /m).
    #[arg(long, default_value = "robots/point.urdf")]
    robot: PathBuf,
    /// No progress output.
    #[arg(long, short)]
    quiet: bool,
}

/// The arguments of `slimepath bound`.
#[derive(Args)]
struct BoundArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF): the largest disc centred at `base_link` inside the footprint (a
    /// point robot is a disc of radius 0), which goes wherever the footprint can.
    #[arg(long)]
    robot: Option<PathBuf>,
    /// Disc radius, m (instead of --robot).
    #[arg(long)]
    radius: Option<f64>,
    /// Write the bound path's waypoints as CSV `x,y`.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// The arguments of `slimepath import-ros`.
#[derive(Args)]
struct ImportRosArgs {
    /// The map_server YAML file.
    #[arg(long)]
    yaml: PathBuf,
    /// Start "x,y" or "x,y,yaw" (m, m, rad) in the map frame.
    #[arg(long, allow_hyphen_values = true)]
    start: String,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad) in the map frame.
    #[arg(long, allow_hyphen_values = true)]
    goal: String,
    /// Treat unknown cells as free (default: occupied, as Nav2's Smac planner does).
    #[arg(long)]
    unknown_free: bool,
    /// Output map file (RON).
    #[arg(long)]
    out: PathBuf,
}

/// The arguments of `slimepath generate`.
#[derive(Args)]
struct GenerateArgs {
    /// Map kind: polygons (default), parking, racks, clutter, blocks, corridor, track, dead-end,
    /// parallel-parking, perpendicular-parking, u-turn, facing-wall (see
    /// `slimepath::world::generate::MapKind`).
    #[arg(long, default_value = "polygons")]
    kind: String,
    /// Number of obstacles: polygons 1 to 100,000 (the largest map a map file may hold; default
    /// 100), clutter 1 to 10,000 (default 40).
    #[arg(long)]
    obstacles: Option<usize>,
    /// Lane width, m (aisle, street or corridor; every dimension of the map scales with it);
    /// not for polygons.
    #[arg(long, allow_hyphen_values = true)]
    lane: Option<f64>,
    /// Leave the goal heading free; not for polygons.
    #[arg(long)]
    free_goal_heading: bool,
    /// Seed of the map (the benchmarks use 1).
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    seed: u64,
    /// Output map file (RON).
    #[arg(long)]
    out: PathBuf,
}

/// The arguments of `slimepath batch`.
#[derive(Args)]
struct BatchArgs {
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
}

/// The arguments of `slimepath export-nav2`.
#[derive(Args)]
struct ExportNav2Args {
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
}

/// The arguments of `slimepath info`.
#[derive(Args)]
struct InfoArgs {
    /// Map file (RON).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Robot file (URDF).
    #[arg(long)]
    robot: Option<PathBuf>,
}

/// An error with the exit code it maps to.
struct Failure {
    code: u8,
    error: anyhow::Error,
}

fn code_of(e: &Error) -> u8 {
    match e {
        Error::Read { .. } | Error::Syntax { .. } | Error::Invalid { .. } | Error::UnsupportedGeometry { .. } => 3,
        Error::Endpoint { .. } => 4,
        Error::InvalidConfig { .. } => 2,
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
            eprintln!("error: {:#}", f.error);
            ExitCode::from(f.code)
        }
    }
}

fn run(cli: Cli) -> Result<u8, Failure> {
    let robot_options =
        urdf::UrdfOptions { ignore_links: cli.ignore_link, package_paths: cli.package_path, ..Default::default() }
            .with_ros_environment();
    match cli.command {
        Command::Plan(args) => plan_cmd(args, &robot_options),
        Command::Eval(args) => eval_cmd(args, &robot_options),
        Command::Check(args) => check_cmd(args, &robot_options),
        Command::Reproduce(args) => reproduce_cmd(args),
        Command::ImportRos(args) => import_ros_cmd(args),
        Command::Generate(args) => generate_cmd(args),
        Command::Bound(args) => bound_cmd(args, &robot_options),
        Command::Batch(args) => batch_cmd(args, &robot_options),
        Command::ExportNav2(args) => export_nav2_cmd(args, &robot_options),
        Command::Info(args) => info_cmd(args, &robot_options),
    }
}

/// `slimepath plan`.
fn plan_cmd(
    PlanArgs {
        map,
        robot,
        method,
        seed,
        iterations,
        population,
        time_limit,
        samples,
        knots,
        collision,
        max_nodes,
        parallel,
        threads,
        max_curvature,
        start,
        goal,
        padding,
        out,
        format,
        frame_id,
        svg,
        history,
        profile,
        quiet,
    }: PlanArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let load_robot = |path: &std::path::Path| load_robot_report(path, robot_options).map(|r| r.robot);
    let method = method_flag(&method)?;
    if let Some(t) = iterations {
        in_range("--iterations", t, 1, limits::MAX_ITERATIONS, "")?;
    }
    in_range("--population", population, 2, limits::MAX_POPULATION, "")?;
    let max_samples =
        if matches!(method, Method::Slimepath) { limits::MAX_SAMPLES_SLIMEPATH } else { limits::MAX_SAMPLES };
    in_range("--samples", samples, 2, max_samples, &format!(" with --method {}", method.name()))?;
    in_range("--max-nodes", max_nodes, limits::MIN_NODES, limits::MAX_NODES, "")?;
    if let Some(k) = max_curvature {
        float_in_range("--max-curvature", k, limits::MIN_CURVATURE, limits::MAX_CURVATURE, " 1/m")?;
    }
    if let Some(p) = padding {
        float_in_range("--padding", p, 0.0, limits::MAX_PADDING, " m")?;
    }
    if !is_ros_frame_id(&frame_id) {
        return Err(Error::config(
            "--frame-id",
            format!("{frame_id:?} is not a ROS frame id: use letters, digits, '_' and '/', not starting with a digit"),
        )
        .into());
    }
    let time_limit = match time_limit {
        Some(t) if !(t.is_finite() && t > 0.0 && t <= limits::MAX_TIME_LIMIT) => {
            return Err(Error::config(
                "--time-limit",
                format!(
                    "{} is out of range: allowed a positive number of seconds up to {}",
                    num(t),
                    num(limits::MAX_TIME_LIMIT)
                ),
            )
            .into())
        }
        t => t.map(Duration::from_secs_f64),
    };
    let start_pose = start.as_deref().map(|t| parse_pose("--start", t)).transpose()?;
    let goal_pose = goal.as_deref().map(|t| parse_pose("--goal", t)).transpose()?;
    let parallel = match threads {
        Some(n) => {
            let n = thread_count(n)?;
            rayon::ThreadPoolBuilder::new().num_threads(n).build_global().context("starting the thread pool")?;
            n > 1
        }
        None => parallel,
    };
    // Output paths are checked before any work, so a typo costs nothing.
    let outputs: Vec<(&str, &std::path::Path)> =
        [("--out", &out), ("--svg", &svg), ("--history", &history), ("--profile", &profile)]
            .into_iter()
            .filter_map(|(f, p)| p.as_deref().map(|p| (f, p)))
            .collect();
    output::check_distinct(&[("--map", &map), ("--robot", &robot)], &outputs)?;
    for (_, p) in &outputs {
        output::check_writable(p)?;
    }
    let out_format = match (&out, format) {
        (_, Some(f)) => f,
        (Some(o), None) => OutFormat::from_extension(o).ok_or_else(|| {
            Error::config(
                "--out",
                format!(
                    "cannot tell the format from {}: end it in .json, .csv, .yaml or .geojson, or give --format",
                    o.display()
                ),
            )
        })?,
        (None, None) => OutFormat::Json,
    };
    let mut m = map::load_map(&map)?;
    if let Some(pose) = start_pose {
        (m.start, m.start_heading) = pose;
    }
    if let Some(pose) = goal_pose {
        (m.goal, m.goal_heading) = pose;
    }
    let mut r = load_robot(&robot)?;
    if let Some(k) = max_curvature {
        r.max_curvature = Some(k);
        r.curvature_source = slimepath::robot::CurvatureSource::Override;
    }
    let padding = apply_padding(&mut r, padding)?;
    let seed = seed.unwrap_or_else(|| {
        let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
        (nanos as u64) ^ u64::from(std::process::id())
    });
    let config = PlannerConfig {
        method,
        seed,
        population,
        iterations,
        max_nodes,
        time_limit,
        parallel,
        objective: ObjectiveConfig { samples, knots: knots.into(), collision: collision.into(), ..Default::default() },
        ..Default::default()
    };
    if !quiet {
        eprintln!("map {}: {} obstacles; robot {}", m.name, m.world.obstacles().len(), urdf::describe(&r));
        eprintln!("method {}, seed {seed}", method.name());
    }
    let bar = !quiet && std::io::stderr().is_terminal();
    let mut progress = |run: &str, s: &slimepath::optimizer::State| {
        let width = 30;
        let done = (s.iteration * width / s.max_iterations.max(1)).min(width);
        eprint!(
            "\r{run:>10} [{}{}] {:>4}/{:<4} best {:>10.3}  nodes {}   ",
            "#".repeat(done),
            "-".repeat(width - done),
            s.iteration,
            s.max_iterations,
            s.best.eval.cost,
            s.dim() / 2
        );
    };
    let progress_fn: Option<planner::ProgressFn<'_>> = if bar { Some(&mut progress) } else { None };
    let endpoints = planner::endpoints_of(&m);
    let plan = planner::plan_observed(&m.world, &r, endpoints, &config, progress_fn).map_err(|e| {
        let code = code_of(&e);
        // Start/goal problems are about the map file; configuration errors are not.
        let error = if matches!(e, Error::Endpoint { .. }) {
            let padded = if padding > 0.0 { format!(" (footprint padded by {padding} m)") } else { String::new() };
            let given = match (&start, &goal) {
                (None, None) => "",
                _ => " with --start/--goal",
            };
            anyhow::Error::from(e).context(format!("{}{given}{padded}", map.display()))
        } else {
            e.into()
        };
        Failure { code, error }
    })?;
    if bar {
        eprintln!();
    }
    let mut report = PlanReport::new(&plan, &map, &robot);
    report.padding = padding;
    if let Some(o) = &out {
        let bytes = match out_format {
            OutFormat::Json => serde_json::to_vec_pretty(&report).context("serialising the report")?,
            OutFormat::Csv => output::samples_csv(&report.samples).into_bytes(),
            OutFormat::NavPath => output::nav_path_yaml(&report, &frame_id).into_bytes(),
            OutFormat::Geojson => serde_json::to_vec(&output::geojson(&report)).context("serialising the path")?,
        };
        output::write_atomic(o, &bytes)?;
    }
    if let Some(p) = &svg {
        output::write_atomic(p, output::plan_svg(&m.world, &r, &plan, &m.name).as_bytes())?;
    }
    if let Some(p) = &profile {
        let title = format!("{} — {} (seed {}): curvature and clearance along the path", m.name, plan.method, seed);
        output::write_atomic(p, output::profile_svg(&m.world, &r, &report, &title).as_bytes())?;
    }
    if let Some(p) = &history {
        let title = format!("{} — {} convergence", m.name, plan.method);
        output::write_atomic(p, output::history_svg(&plan.history, &title).as_bytes())?;
    }
    let c = &plan.certificate;
    println!(
            "{}: length {:.3} m, max curvature {:.4} 1/m (limit {}), min clearance {:.4} m, {} evaluations, {:.1} ms, seed {seed}",
            if plan.feasible() { "feasible" } else { "NOT feasible" },
            c.length,
            c.max_curvature,
            r.max_curvature.map_or("none".into(), |k| format!("{k:.4}")),
            c.min_clearance,
            plan.evaluations,
            plan.planning_time.as_secs_f64() * 1e3
        );
    if plan.feasible() {
        Ok(0)
    } else {
        eprintln!(
                "error: no feasible path found within the budget: {}. The best attempt was written with \"feasible\": false.",
                output::failure_message(c, r.max_curvature, &m.world)
            );
        if let Some(rs) = plan.route_search.as_ref().filter(|rs| rs.stop != slimepath::search::SearchStop::Found) {
            let why = match rs.stop {
                slimepath::search::SearchStop::GoalUnreachable => "the goal is unreachable at the grid's resolution",
                slimepath::search::SearchStop::Exhausted => "every reachable pose was expanded",
                slimepath::search::SearchStop::ExpansionLimit => "it reached its expansion limit",
                slimepath::search::SearchStop::TimeLimit => "it ran out of time",
                slimepath::search::SearchStop::StartBlocked => "the start pose is blocked",
                slimepath::search::SearchStop::Found => unreachable!("filtered out above"),
            };
            eprintln!("note: the route search found no route ({why}, {} expansions)", rs.expansions);
        }
        Ok(5)
    }
}

/// `slimepath eval`.
fn eval_cmd(
    EvalArgs { map, robot, nodes, knots, samples, collision }: EvalArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let load_robot = |path: &std::path::Path| load_robot_report(path, robot_options).map(|r| r.robot);
    // Flags first: a bad flag costs nothing, whatever the files.
    parse_nodes(&nodes)?;
    in_range("--samples", samples, 2, limits::MAX_SAMPLES, "")?;
    let m = map::load_map(&map)?;
    let r = load_robot(&robot)?;
    let x = parse_nodes(&nodes)?;
    in_range("--samples", samples, 2, limits::MAX_SAMPLES, "")?;
    let objective = Objective {
        world: &m.world,
        robot: &r,
        endpoints: planner::endpoints_of(&m),
        config: ObjectiveConfig {
            samples,
            knots: knots.into(),
            collision: collision.into(),
            curvature_at_knots: false,
            ..ObjectiveConfig::paper()
        },
    };
    let mut scratch = Scratch::default();
    let b = objective.evaluate(&x, &mut scratch);
    let curve = objective.curve(&x, &mut scratch).cloned().context("building the curve")?;
    let cert = certify(&curve, &m.world, &r, &Default::default());
    let doc = serde_json::json!({
        "f1": b.f1, "f2": b.f2, "f3": b.f3, "max_curvature": b.max_curvature,
        "form1": b.form1, "form2": b.form2,
        "collision_free": cert.collision_free(),
        "certified_max_curvature": cert.max_curvature,
        "in_bounds": cert.in_bounds(),
        "length": cert.length,
    });
    println!("{doc}");
    Ok(0)
}

/// `slimepath check`.
fn check_cmd(
    CheckArgs { map, robot, path, knots, padding, start, goal }: CheckArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let load_robot = |path: &std::path::Path| load_robot_report(path, robot_options).map(|r| r.robot);
    let given_start = start.as_deref().map(|t| parse_pose("--start", t)).transpose()?;
    let given_goal = goal.as_deref().map(|t| parse_pose("--goal", t)).transpose()?;
    let m = map::load_map(&map)?;
    let mut r = load_robot(&robot)?;
    let file = output::read_path(&path)?;
    // The padding the file was certified with, unless the command line asks for another.
    let padding = apply_padding(&mut r, padding.or(file.padding))?;
    let mut reference = planner::endpoints_of(&m);
    if let Some((p, h)) = given_start {
        (reference.start, reference.headings.start) = (p, h);
    }
    if let Some((p, h)) = given_goal {
        (reference.goal, reference.headings.goal) = (p, h);
    }
    let source = |given: bool, what: &str| {
        if given {
            format!("--{what}")
        } else {
            format!("the map's {what}")
        }
    };
    let sources = (source(given_start.is_some(), "start"), source(given_goal.is_some(), "goal"));
    let endpoints = match file.endpoints {
        Some(stored) => output::agree(&path, &stored, &reference, (&sources.0, &sources.1))?,
        None => reference,
    };
    let cfg = slimepath::certify::CertifyConfig::default().reporting();
    let (certified, cert, extra) = match &file.input {
        PathInput::Nodes(nodes, file_knots, file_interpolation) => {
            let mut pts = vec![endpoints.start];
            pts.extend(nodes.iter().copied());
            pts.push(endpoints.goal);
            let k = knots.map(Knots::from).or(*file_knots).unwrap_or_default();
            let interpolation = file_interpolation.unwrap_or_default();
            let curve = PathCurve::new(&pts, k, interpolation, endpoints.headings)
                .map_err(|e| Error::invalid(&path, "nodes", e.to_string()))?;
            ("hermite-nodes", certify(&curve, &m.world, &r, &cfg), serde_json::Value::Null)
        }
        PathInput::Samples(samples) => {
            let pts = output::waypoints(&path, samples, &endpoints)?;
            let s = slimepath::certify::certify_samples(&pts, endpoints.headings, &m.world, &r, &cfg);
            let p = &s.polyline;
            let extra = serde_json::json!({
                "deviation_bound": s.deviation_bound,
                "polyline": {
                    "collision_free": p.certificate.collision_free(),
                    "in_bounds": p.certificate.in_bounds(),
                    "length": p.certificate.length,
                    "min_clearance": p.certificate.min_clearance,
                    "corners": p.corners,
                    "max_turn": p.max_turn,
                },
            });
            (s.certified.name(), s.certificate, extra)
        }
    };
    let mut doc = serde_json::json!({
        "certified": certified,
        "feasible": cert.feasible(),
        "collision_free": cert.collision_free(),
        "in_bounds": cert.in_bounds(),
        "length": cert.length,
        "max_curvature": cert.max_curvature,
        "max_curvature_bound": cert.max_curvature_bound,
        "curvature_limit": r.max_curvature,
        "min_clearance": cert.min_clearance,
        "min_clearance_sampled": cert.min_clearance_sampled,
        "padding": padding,
        "start": [endpoints.start.x, endpoints.start.y],
        "goal": [endpoints.goal.x, endpoints.goal.y],
        "start_heading": endpoints.headings.start,
        "goal_heading": endpoints.headings.goal,
        "failure": output::failure_kind(&cert),
    });
    if let (Some(d), serde_json::Value::Object(e)) = (doc.as_object_mut(), extra) {
        d.extend(e);
    }
    println!("{doc}");
    if cert.feasible() {
        Ok(0)
    } else {
        eprintln!("not feasible: {}", output::failure_message(&cert, r.max_curvature, &m.world));
        Ok(5)
    }
}

/// `slimepath reproduce`.
fn reproduce_cmd(
    ReproduceArgs { runs, scenario, out, threads, seed, collision, maps, robot, quiet }: ReproduceArgs,
) -> Result<u8, Failure> {
    let scenarios = match scenario {
        ScenarioArg::One => vec![1],
        ScenarioArg::Two => vec![2],
        ScenarioArg::All => vec![1, 2],
    };
    in_range("--runs", runs as u64, 1, limits::MAX_RUNS, "")?;
    let threads = threads.map(thread_count).transpose()?;
    let config = slimepath::reproduce::ReproduceConfig {
        runs,
        scenarios,
        base_seed: seed,
        threads,
        collision: collision.into(),
        maps_dir: maps,
        robot,
    };
    // Inputs are read before anything is created: a typo in --maps leaves no empty folder.
    config.check_inputs()?;
    if out.exists() && !out.is_dir() {
        return Err(Error::Write { path: out.clone(), message: "exists and is not a directory".into() }.into());
    }
    // Unlike `plan --out`, the output directory is created: it is a directory of results.
    let figures = out.join("figures");
    std::fs::create_dir_all(&figures).map_err(|e| Error::Write { path: figures.clone(), message: e.to_string() })?;
    output::check_writable(&out.join("report.md"))?;
    let bar = std::io::stderr().is_terminal();
    let progress = |done: usize, total: usize| {
        if quiet {
            return;
        }
        if bar {
            let width = 40;
            let filled = done * width / total.max(1);
            eprint!("\r[{}{}] {done}/{total}", "#".repeat(filled), "-".repeat(width - filled));
            if done == total {
                eprintln!();
            }
        } else if done * 10 / total.max(1) > (done - 1) * 10 / total.max(1) {
            eprintln!("reproduce: {done}/{total} runs");
        }
    };
    let report = slimepath::reproduce::reproduce(&config, &progress)?;
    let argv: Vec<String> = std::iter::once("slimepath".to_string()).chain(std::env::args().skip(1)).collect();
    let markdown = report.to_markdown(&shell_join(&argv));
    output::write_atomic(&out.join("report.md"), markdown.as_bytes())?;
    for f in &report.figures {
        output::write_atomic(&figures.join(&f.file), f.svg.as_bytes())?;
    }
    print!("{markdown}");
    if !quiet {
        eprintln!(
            "wrote {} and {} figures in {} ({:.1} s)",
            out.join("report.md").display(),
            report.figures.len(),
            figures.display(),
            report.wall_time.as_secs_f64()
        );
    }
    Ok(0)
}

/// `slimepath import-ros`.
fn import_ros_cmd(ImportRosArgs { yaml, start, goal, unknown_free, out }: ImportRosArgs) -> Result<u8, Failure> {
    let ((start, start_heading), (goal, goal_heading)) = (parse_pose("--start", &start)?, parse_pose("--goal", &goal)?);
    output::check_distinct(&[("--yaml", &yaml)], &[("--out", &out)])?;
    output::check_writable(&out)?;
    let grid = slimepath::io::ros_map::load_ros_map(&yaml)?;
    for w in &grid.warnings {
        eprintln!("warning: {w}");
    }
    output::check_distinct(&[("the image of --yaml", &grid.meta.image)], &[("--out", &out)])?;
    let max_rectangles = slimepath::io::ros_map::MAX_RECTANGLES;
    let Some(obstacles) = grid.obstacles_at_most(unknown_free, max_rectangles) else {
        return Err(Error::invalid(
            &grid.meta.image,
            "map",
            format!(
                "the blocking cells make more than {max_rectangles} rectangles, more than a {} MiB map \
                     holds; clean up isolated cells or downsample the image",
                map::MAX_FILE_BYTES >> 20
            ),
        )
        .into());
    };
    let name = yaml.file_stem().map_or_else(|| "ros map".to_string(), |s| s.to_string_lossy().into_owned());
    let text = map::to_ron_string(&name, &grid.bounds(), start, goal, (start_heading, goal_heading), &obstacles);
    if text.len() as u64 > map::MAX_FILE_BYTES {
        return Err(Error::invalid(
            &yaml,
            "map",
            format!(
                "{} rectangles make a {} MiB map, more than the {} MiB a map may have; \
                     clean up isolated cells or downsample the image",
                obstacles.len(),
                text.len() >> 20,
                map::MAX_FILE_BYTES >> 20
            ),
        )
        .into());
    }
    // Validate before writing: the map as `plan` reads it, and start and goal in free
    // space (for a point; the robot's footprint is checked when it plans).
    // Errors name the YAML file, the input, not --out, which is never written; a line and
    // column in the generated text would mean nothing there, so they are dropped.
    let parsed = map::parse_map(&text, &yaml).map_err(|e| match e {
        Error::Invalid { item, message, .. } => Error::invalid(&yaml, item, message),
        Error::Syntax { message, .. } => Error::invalid(&yaml, "map", message),
        e => e,
    })?;
    let robot = slimepath::robot::Robot::paper_point();
    planner::check_endpoints(&parsed.world, &robot, &planner::endpoints_of(&parsed)).map_err(|e| Failure {
        code: code_of(&e),
        error: anyhow::Error::from(e).context(format!("{} with --start/--goal", yaml.display())),
    })?;
    output::write_atomic(&out, text.as_bytes())?;
    eprintln!(
        "wrote {}: {} × {} cells at {} m, {} rectangles",
        out.display(),
        grid.width,
        grid.height,
        grid.meta.resolution,
        obstacles.len()
    );
    Ok(0)
}

/// `slimepath generate`.
fn generate_cmd(
    GenerateArgs { kind, obstacles, lane, free_goal_heading, seed, out }: GenerateArgs,
) -> Result<u8, Failure> {
    use slimepath::world::generate::{MapKind, MapSpec, MAX_OBSTACLES};
    let kind = MapKind::from_name(&kind)?;
    if kind != MapKind::Polygons || lane.is_some() || free_goal_heading {
        output::check_writable(&out)?;
        let text = slimepath::suite::map_text(&MapSpec { kind, seed, obstacles, lane, free_goal_heading })?;
        output::write_atomic(&out, text.as_bytes())?;
        eprintln!("wrote {} ({kind} map)", out.display());
        return Ok(0);
    }
    let obstacles = obstacles.unwrap_or(slimepath::world::generate::DEFAULT_POLYGONS);
    if obstacles == 0 || obstacles > MAX_OBSTACLES {
        return Err(Error::config(
            "--obstacles",
            format!(
                "must be 1 to {MAX_OBSTACLES}, got {obstacles} (a larger map would exceed the {} MiB \
                     a map file may have, and no command could read it)",
                map::MAX_FILE_BYTES >> 20
            ),
        )
        .into());
    }
    output::check_writable(&out)?;
    let (bounds, start, goal, shapes) = slimepath::world::generate::generate_polygon_map(obstacles, seed);
    let name = format!("generated, {obstacles} polygons, seed {seed}");
    let text = map::to_ron_string(&name, &bounds, start, goal, (None, None), &shapes);
    // The limit above keeps this far below the loader's cap (10.7 MB at 100,000); never
    // write a map that `load_map` would refuse.
    if text.len() as u64 > map::MAX_FILE_BYTES {
        return Err(Error::config(
            "--obstacles",
            format!("{obstacles} polygons make a {} byte map, more than a map file may have", text.len()),
        )
        .into());
    }
    output::write_atomic(&out, text.as_bytes())?;
    eprintln!("wrote {} ({obstacles} polygons, {:.0} m square)", out.display(), bounds.max.x - bounds.min.x);
    Ok(0)
}

/// `slimepath bound`.
fn bound_cmd(
    BoundArgs { map, robot, radius, out }: BoundArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let load_robot = |path: &std::path::Path| load_robot_report(path, robot_options).map(|r| r.robot);
    if let Some(o) = &out {
        output::check_distinct(&[("--map", &map)], &[("--out", o)])?;
        output::check_writable(o)?;
    }
    let m = map::load_map(&map)?;
    let r = match (robot, radius) {
        (Some(_), Some(_)) => return Err(Error::config("--radius", "give --robot or --radius, not both").into()),
        (None, None) => 0.0,
        (None, Some(r)) if r.is_finite() && r >= 0.0 => r,
        (None, Some(r)) => return Err(Error::config("--radius", format!("must be ≥ 0, got {r}")).into()),
        (Some(p), None) => slimepath::bound::base_link_disc_radius(&load_robot(&p)?.footprint),
    };
    let started = std::time::Instant::now();
    let path = slimepath::bound::search(&m.world, m.start, m.goal, r);
    let time = started.elapsed().as_secs_f64();
    match path {
        slimepath::bound::Search::Found(p, kind) => {
            if let Some(o) = &out {
                let mut csv = String::from("x,y\n");
                for w in &p.waypoints {
                    csv.push_str(&format!("{},{}\n", w.x, w.y));
                }
                output::write_atomic(o, csv.as_bytes())?;
            }
            let exact = kind == slimepath::bound::PathKind::Exact;
            if !exact {
                eprintln!(
                    "more than {} tangent circles in reach: this is the shortest path in a corridor along \
                         the start-goal line, collision-free for the disc but NOT a lower bound",
                    slimepath::bound::MAX_CIRCLES
                );
            }
            println!(
                "{}",
                serde_json::json!({"length": p.length, "exact": exact, "radius": r, "pieces": p.pieces.len(), "time_s": time})
            );
            Ok(0)
        }
        slimepath::bound::Search::NoneExists => {
            println!(
                "{}",
                serde_json::json!({"length": null, "exact": true, "result": "none_exists", "radius": r, "time_s": time})
            );
            eprintln!("no collision-free path exists for a disc of radius {r} m (the search was exhaustive)");
            Ok(5)
        }
        slimepath::bound::Search::NoneFound => {
            println!(
                "{}",
                serde_json::json!({"length": null, "exact": false, "result": "none_found", "radius": r, "time_s": time})
            );
            eprintln!(
                "none found: no collision-free path for a disc of radius {r} m in the widest corridor of at \
                     most {} tangent circles; the map is too large for the exhaustive search, so a path may \
                     still exist",
                slimepath::bound::MAX_CORRIDOR_CIRCLES
            );
            Ok(5)
        }
    }
}

/// `slimepath batch`.
fn batch_cmd(
    BatchArgs { map, robot, method, seeds, suite }: BatchArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let load_robot = |path: &std::path::Path| load_robot_report(path, robot_options).map(|r| r.robot);
    let method = method_flag(&method)?;
    let seeds = in_range("--seeds", seeds.unwrap_or(if suite.is_some() { 3 } else { 20 }), 1, limits::MAX_RUNS, "")?;
    if let Some(path) = suite {
        if method != Method::Slimepath {
            return Err(Error::config("--method", "a suite is planned with the default method only").into());
        }
        let mut progress = |p: &slimepath::suite::ProblemReport| {
            if std::io::stderr().is_terminal() {
                eprintln!("{}: {}/{} certified", p.name, p.certified(), p.runs.len());
            }
        };
        print!("{}", slimepath::suite::run_suite_table(&path, seeds, robot_options, &mut progress)?);
        return Ok(0);
    }
    let (Some(map), Some(robot)) = (map, robot) else {
        return Err(Error::config("--map", "give --map and --robot, or --suite").into());
    };
    let m = map::load_map(&map)?;
    let r = load_robot(&robot)?;
    let mut lengths = Vec::new();
    let mut times = Vec::new();
    let mut certified = 0;
    for seed in 0..seeds {
        let config = PlannerConfig { method, seed, ..Default::default() };
        let plan = planner::plan(&m, &r, &config)?;
        times.push(plan.planning_time.as_secs_f64());
        if plan.feasible() {
            certified += 1;
            lengths.push(plan.certificate.length);
        }
        if std::io::stderr().is_terminal() {
            eprint!("\r{}/{seeds}", seed + 1);
        }
    }
    // Nearest-rank quantiles of the sorted values (the median is the upper one for an
    // even count), `None` when there are none.
    lengths.sort_by(f64::total_cmp);
    times.sort_by(f64::total_cmp);
    let quantile = |v: &[f64], q: f64| (!v.is_empty()).then(|| v[((v.len() as f64 * q) as usize).min(v.len() - 1)]);
    let doc = serde_json::json!({
        "map": map.display().to_string(), "robot": robot.display().to_string(), "method": method.name(),
        "seeds": seeds, "certified": certified,
        "success_rate": if seeds > 0 { certified as f64 / seeds as f64 } else { 0.0 },
        "median_length": quantile(&lengths, 0.5), "best_length": lengths.first(), "worst_length": lengths.last(),
        "q1_length": quantile(&lengths, 0.25), "q3_length": quantile(&lengths, 0.75),
        "median_time_s": quantile(&times, 0.5), "max_time_s": times.last(),
    });
    if std::io::stderr().is_terminal() {
        eprintln!();
    }
    println!("{doc}");
    Ok(0)
}

/// `slimepath export-nav2`.
fn export_nav2_cmd(ExportNav2Args { robot }: ExportNav2Args, robot_options: &urdf::UrdfOptions) -> Result<u8, Failure> {
    let report = load_robot_report(&robot, robot_options)?;
    print!("{}", urdf::nav2_parameters(&report));
    Ok(0)
}

/// `slimepath info`.
fn info_cmd(InfoArgs { map, robot }: InfoArgs, robot_options: &urdf::UrdfOptions) -> Result<u8, Failure> {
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

/// Joins arguments into a command line a POSIX shell reads back the same way.
fn shell_join(args: &[String]) -> String {
    let safe = |a: &str| !a.is_empty() && a.chars().all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
    args.iter()
        .map(|a| if safe(a) { a.clone() } else { format!("'{}'", a.replace('\'', "'\\''")) })
        .collect::<Vec<_>>()
        .join(" ")
}

fn parse_nodes(text: &str) -> Result<Vec<f64>, Failure> {
    let mut x = Vec::new();
    for (i, pair) in text.split(';').filter(|s| !s.trim().is_empty()).enumerate() {
        let v: Vec<&str> = pair.split(',').map(str::trim).collect();
        let parse = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
        let max = slimepath::world::MAX_COORDINATE;
        match (v.len(), v.first().and_then(|s| parse(s)), v.get(1).and_then(|s| parse(s))) {
            // Far nodes overflow the curve's squared speed to infinity, whose curvature reads
            // as 0: refused, as map coordinates beyond the same range are.
            (2, Some(a), Some(b)) if a.abs() > max || b.abs() > max => {
                return Err(Error::config(
                    "--nodes",
                    format!("node {i} `{pair}` is out of range: coordinates must be within ±{max:e} m"),
                )
                .into());
            }
            (2, Some(a), Some(b)) => x.extend([a, b]),
            _ => {
                return Err(Error::config("--nodes", format!("node {i} `{pair}` is not a finite `x,y` pair")).into());
            }
        }
    }
    if x.is_empty() {
        return Err(Error::config("--nodes", "give at least one node as \"x,y\"").into());
    }
    Ok(x)
}
