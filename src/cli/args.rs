//! What the subcommands share: flag ranges, flag parsers, value enums, and robot loading.
//!
//! Every numeric flag has a range ([`limits`]), and a value outside it is a usage error (exit
//! 2) that names the flag, the value and the range. Nothing is clamped: a clamped curvature
//! limit or padding would certify something other than what was asked.
//!
//! # Messages
//!
//! A usage error reads `invalid configuration: --FLAG: VALUE is out of range: allowed LO to
//! HI UNIT`, with very large or small floats in exponent form ([`num`]), so `--padding 1e300`
//! is not printed as 301 digits. A pose flag says what it expected (`"x,y"` or `"x,y,yaw"`,
//! m, m, rad) and quotes what it got.
//!
//! # Robots
//!
//! Every subcommand that reads a URDF does it through [`load_robot_report`], with the global
//! `--ignore-link` and `--package-path` options, and prints the loader's warnings (a link
//! without collision geometry, a mesh approximated by its hull) on stderr.

use clap::ValueEnum;
use slimepath::cost::CollisionTerm;
use slimepath::geometry::curve::Knots;
use slimepath::geometry::Point;
use slimepath::io::urdf;
use slimepath::planner::Method;
use slimepath::robot::Robot;
use slimepath::Error;
use std::path::{Path, PathBuf};

/// Ranges of the numeric flags: what the code handles in bounded time and memory.
pub(super) mod limits {
    /// `--iterations`: the paper uses 30 to 100; a million keeps the history and the time
    /// bounded (the SMA schedules need 1 - 1/T < 1 in f64 anyway).
    pub const MAX_ITERATIONS: usize = 1_000_000;
    /// `--population`: N = 20 in the paper; 10,000 vectors of a few dozen nodes stay small.
    pub const MAX_POPULATION: usize = 10_000;
    /// `--time-limit`, s (about 11.6 days; `Duration` itself overflows near 1.8e19 s).
    pub const MAX_TIME_LIMIT: f64 = 1e6;
    /// `plan`'s time limit without `--time-limit`, s, so that it always stops by itself (as
    /// Nav2's Smac does with `max_planning_time`). A wall-clock cap rather than a work budget:
    /// the planner's stages count different work (expansions, evaluations, sweep steps), and
    /// one cap over them all is what a user waits for. It is far above every success, so no
    /// result changes: the slowest success of `maps/suite` takes 0.55 s and of `maps/reverse`
    /// (parallel-parking-1-car) about 5 s on the 2-core machine (`batch --suite ... --seeds 1`),
    /// and the deadline is only ever compared with the clock, never used to size work.
    pub const DEFAULT_TIME_LIMIT: f64 = 60.0;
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
    /// `--max-sharpness`, 1/m²: as the URDF's `<planner><max_sharpness>` range.
    pub const MIN_SHARPNESS: f64 = slimepath::io::urdf::MIN_SHARPNESS;
    /// `--max-sharpness`, 1/m².
    pub const MAX_SHARPNESS: f64 = slimepath::io::urdf::MAX_SHARPNESS;
    /// `--padding`, m.
    pub const MAX_PADDING: f64 = 1000.0;
    /// `--reverse-penalty`, `--cusp-penalty` (m) and `--spin-penalty` (m/rad): beyond this a
    /// weight only says "never", which leaving the capability off says better.
    pub const MAX_MANEUVER_PENALTY: f64 = 1e6;
    /// `batch --seeds` and `reproduce --runs`.
    pub const MAX_RUNS: u64 = 100_000;
    /// |yaw| of `--start`/`--goal`, rad.
    pub const MAX_YAW: f64 = std::f64::consts::TAU;
}

/// `--package-path NAME=DIR`: a package name (no `/`, as in `package://NAME/...`) and an
/// existing directory.
pub(super) fn parse_package_path(value: &str) -> Result<(String, PathBuf), String> {
    let Some((name, dir)) = value.split_once('=') else {
        return Err(format!("'{value}' is not NAME=DIR (e.g. husky_description=/opt/ros/share/husky_description)"));
    };
    if name.is_empty() || name.contains('/') || name.trim() != name {
        return Err(format!("'{name}' is not a package name: it must be non-empty, without '/' or surrounding spaces"));
    }
    if dir.is_empty() {
        return Err(format!("no directory given for package '{name}'"));
    }
    if !Path::new(dir).is_dir() {
        return Err(format!("'{dir}' (package '{name}') is not a directory"));
    }
    Ok((name.to_string(), PathBuf::from(dir)))
}

/// Loads the robot with `--ignore-link` and `--package-path`, printing the loader's warnings on
/// stderr.
pub(super) fn load_robot_report(path: &Path, options: &urdf::UrdfOptions) -> Result<urdf::RobotReport, Error> {
    let report = urdf::load_robot_report(path, options)?;
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    Ok(report)
}

/// [`load_robot_report`]'s robot, for the subcommands that need no more than the footprint and
/// the curvature limit.
pub(super) fn load_robot(path: &Path, options: &urdf::UrdfOptions) -> Result<Robot, Error> {
    load_robot_report(path, options).map(|r| r.robot)
}

/// `--method NAME`, with the error naming the flag.
pub(super) fn method_flag(name: &str) -> Result<Method, Error> {
    Method::from_name(name).map_err(|e| match e {
        Error::InvalidConfig { reason, .. } => Error::config("--method", reason),
        e => e,
    })
}

/// `value` if it lies in `lo..=hi`, else a usage error naming the flag, the value and the range.
pub(super) fn in_range<T: PartialOrd + std::fmt::Display>(
    flag: &str,
    value: T,
    lo: T,
    hi: T,
    what: &str,
) -> Result<T, Error> {
    if value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::config(flag, format!("{value} is out of range: allowed {lo} to {hi}{what}")))
    }
}

/// A float for a message: exponent form when it is very large or small, so `1e300` does not
/// print as 301 digits.
pub(super) fn num(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A finite `value` (a float flag) in `lo..=hi`, else a usage error.
pub(super) fn float_in_range(flag: &str, value: f64, lo: f64, hi: f64, what: &str) -> Result<f64, Error> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::config(flag, format!("{} is out of range: allowed {} to {}{what}", num(value), num(lo), num(hi))))
    }
}

/// A position and an optional heading from `--start` or `--goal`, m and rad. Without a heading
/// the planner leaves that end's heading free.
pub(super) type PoseFlag = (Point, Option<f64>);

/// Parses `x,y` or `x,y,yaw` (m, m, rad) from a command-line flag: coordinates within the
/// ±1e7 m every map coordinate must be in, a yaw within ±2π.
pub(super) fn parse_pose(flag: &str, text: &str) -> Result<PoseFlag, Error> {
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

/// [`parse_pose`] of an optional flag.
pub(super) fn optional_pose(flag: &str, text: &Option<String>) -> Result<Option<PoseFlag>, Error> {
    text.as_deref().map(|t| parse_pose(flag, t)).transpose()
}

/// Grows the robot's footprint by `--padding` (m), returning the padding applied.
pub(super) fn apply_padding(robot: &mut Robot, padding: Option<f64>) -> Result<f64, Error> {
    let Some(p) = padding else { return Ok(0.0) };
    float_in_range("--padding", p, 0.0, limits::MAX_PADDING, " m")?;
    robot.footprint = robot
        .footprint
        .padded(p)
        .ok_or_else(|| Error::config("--padding", format!("must be a finite distance ≥ 0 m, got {p}")))?;
    Ok(p)
}

/// `--threads N` capped at the machine's cores (more only adds start-up time, about a minute
/// for thousands of threads), saying so on stderr when it caps.
pub(super) fn thread_count(flag_value: usize) -> Result<usize, Error> {
    if flag_value == 0 {
        return Err(Error::config("--threads", "0 is out of range: allowed 1 or more (capped at the machine's cores)"));
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if flag_value > cores {
        eprintln!("note: --threads {flag_value} capped at {cores}, the machine's cores");
    }
    Ok(flag_value.min(cores))
}

/// `--knots`: the knot spacing of a Hermite curve.
#[derive(Clone, Copy, ValueEnum)]
pub(super) enum KnotsArg {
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

/// `--collision`: the collision term the optimizer sees (certification is always continuous).
#[derive(Clone, Copy, ValueEnum)]
pub(super) enum CollisionArg {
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
