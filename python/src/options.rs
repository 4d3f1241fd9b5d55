//! Keyword arguments to core settings, with the CLI's ranges and message wording.
//!
//! The ranges are those of `slimepath plan`'s flags (src/cli/args.rs `limits`, private to the
//! binary); they are repeated here, and the messages name the keyword (`population`) where the
//! CLI names the flag (`--population`). Nothing is clamped.

use crate::errors::config_err;
use crate::MapData;
use pyo3::PyResult;
use slimepath::cost::CollisionTerm;
use slimepath::geometry::curve::Knots;
use slimepath::geometry::Point;
use slimepath::planner::{Method, PlannerConfig};
use slimepath::robot::{CurvatureSource, Robot, SharpnessSource};
use slimepath::search::ManeuverPenalties;
use slimepath::task::Endpoints;
use slimepath::Error;
use std::time::Duration;

/// The CLI's ranges (src/cli/args.rs `limits`).
mod limits {
    pub const MAX_ITERATIONS: usize = 1_000_000;
    pub const MAX_POPULATION: usize = 10_000;
    pub const MAX_TIME_LIMIT: f64 = 1e6;
    pub const MAX_SAMPLES_SLIMEPATH: usize = 400;
    pub const MAX_SAMPLES: usize = 10_000;
    pub const MIN_NODES: usize = 3;
    pub const MAX_NODES: usize = 100;
    pub const MIN_CURVATURE: f64 = 1e-9;
    pub const MAX_CURVATURE: f64 = 1e9;
    pub const MIN_SHARPNESS: f64 = slimepath::io::urdf::MIN_SHARPNESS;
    pub const MAX_SHARPNESS: f64 = slimepath::io::urdf::MAX_SHARPNESS;
    pub const MAX_PADDING: f64 = 1000.0;
    pub const MAX_MANEUVER_PENALTY: f64 = 1e6;
    pub const MAX_YAW: f64 = std::f64::consts::TAU;
}

/// A float for a message, as the CLI prints it: exponent form when very large or small.
fn num(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn in_range(field: &str, value: usize, lo: usize, hi: usize, what: &str) -> PyResult<usize> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(config_err(field, &format!("{value} is out of range: allowed {lo} to {hi}{what}")))
    }
}

fn float_in_range(field: &str, value: f64, lo: f64, hi: f64, what: &str) -> PyResult<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(config_err(field, &format!("{} is out of range: allowed {} to {}{what}", num(value), num(lo), num(hi))))
    }
}

/// The planner settings `plan` takes as keywords.
pub struct Settings {
    pub method: String,
    pub seed: u64,
    pub time_limit: Option<f64>,
    pub iterations: Option<usize>,
    pub population: usize,
    pub samples: usize,
    pub max_nodes: usize,
    pub smooth_route: bool,
    pub knots: String,
    pub collision: String,
    /// Reverse (factor ≥ 1), cusp (m) and spin (m/rad) penalties; None keeps the default.
    pub penalties: (Option<f64>, Option<f64>, Option<f64>),
    pub parallel: bool,
}

/// The planner configuration, from [`PlannerConfig::default`] with the given fields assigned
/// (never a struct literal: the core may add fields), checked as `plan`'s flags are.
pub fn planner_config(s: &Settings) -> PyResult<PlannerConfig> {
    let method = Method::from_name(&s.method).map_err(|e| match e {
        Error::InvalidConfig { reason, .. } => config_err("method", &reason),
        e => crate::errors::to_py(&e),
    })?;
    if let Some(t) = s.iterations {
        in_range("iterations", t, 1, limits::MAX_ITERATIONS, "")?;
    }
    in_range("population", s.population, 2, limits::MAX_POPULATION, "")?;
    let max_samples =
        if matches!(method, Method::Slimepath) { limits::MAX_SAMPLES_SLIMEPATH } else { limits::MAX_SAMPLES };
    in_range("samples", s.samples, 2, max_samples, &format!(" with method {}", method.name()))?;
    in_range("max_nodes", s.max_nodes, limits::MIN_NODES, limits::MAX_NODES, "")?;
    let time_limit = match s.time_limit {
        Some(t) if !(t.is_finite() && t > 0.0 && t <= limits::MAX_TIME_LIMIT) => {
            let why = format!(
                "{} is out of range: allowed a positive number of seconds up to {}",
                num(t),
                num(limits::MAX_TIME_LIMIT)
            );
            return Err(config_err("time_limit", &why));
        }
        t => t.map(Duration::from_secs_f64),
    };
    let knots = match s.knots.as_str() {
        "uniform" => Knots::Uniform,
        "chord" => Knots::ChordLength,
        other => return Err(config_err("knots", &format!("{other:?} is not one of: uniform, chord"))),
    };
    let collision = match s.collision.as_str() {
        "paper" => CollisionTerm::PaperSamples,
        "swept" => CollisionTerm::Swept,
        "chord" => CollisionTerm::Chord,
        other => return Err(config_err("collision", &format!("{other:?} is not one of: paper, swept, chord"))),
    };
    let mut penalties = ManeuverPenalties::default();
    let max = limits::MAX_MANEUVER_PENALTY;
    if let Some(v) = s.penalties.0 {
        penalties.reverse = float_in_range("reverse_penalty", v, 1.0, max, "")?;
    }
    if let Some(v) = s.penalties.1 {
        penalties.cusp = float_in_range("cusp_penalty", v, 0.0, max, " m")?;
    }
    if let Some(v) = s.penalties.2 {
        penalties.spin = float_in_range("spin_penalty", v, 0.0, max, " m/rad")?;
    }
    let mut c = PlannerConfig::default();
    c.method = method;
    c.seed = s.seed;
    c.population = s.population;
    c.iterations = s.iterations;
    c.max_nodes = s.max_nodes;
    c.time_limit = time_limit;
    c.parallel = s.parallel;
    c.objective.samples = s.samples;
    c.objective.knots = knots;
    c.objective.collision = collision;
    c.maneuver_penalties = penalties;
    c.smooth_forward_routes = s.smooth_route;
    Ok(c)
}

/// A pose keyword: `(x, y)` or `(x, y, yaw)` (m, m, rad), coordinates within the ±1e7 m every
/// map coordinate must be in, a yaw within ±2π; without a yaw that end's heading is free.
fn pose(field: &str, v: &[f64]) -> PyResult<(Point, Option<f64>)> {
    let (p, yaw) = match v {
        [x, y] => (Point::new(*x, *y), None),
        [x, y, yaw] => (Point::new(*x, *y), Some(*yaw)),
        _ => return Err(config_err(field, &format!("expected (x, y) or (x, y, yaw) (m, m, rad), got {v:?}"))),
    };
    if let Some(c) = [p.x, p.y].into_iter().chain(yaw).find(|c| !c.is_finite()) {
        return Err(config_err(field, &format!("{c} is not a finite number")));
    }
    let max = slimepath::world::MAX_COORDINATE;
    if let Some(c) = [p.x, p.y].into_iter().find(|c| c.abs() > max) {
        return Err(config_err(field, &format!("coordinate {} is out of range: allowed ±{max:e} m", num(c))));
    }
    if let Some(y) = yaw.filter(|y| y.abs() > limits::MAX_YAW) {
        return Err(config_err(field, &format!("yaw {} is out of range: allowed ±2π rad", num(y))));
    }
    Ok((p, yaw))
}

/// The map's endpoints with `start`/`goal` in their place (and their headings: free unless
/// given, as `plan --start`).
pub fn endpoints(data: &MapData, start: Option<&[f64]>, goal: Option<&[f64]>) -> PyResult<Endpoints> {
    let mut e = data.map.endpoints();
    if !data.has_endpoints && (start.is_none() || goal.is_none()) {
        return Err(config_err("start/goal", "the map has no start and goal (Map.from_ros without them): give both"));
    }
    if let Some(s) = start {
        (e.start, e.headings.start) = pose("start", s)?;
    }
    if let Some(g) = goal {
        (e.goal, e.headings.goal) = pose("goal", g)?;
    }
    Ok(e)
}

/// Limits and capabilities on a robot: a limit given is recorded as set by the caller; a limit
/// of +inf removes it; None keeps what the robot has.
pub fn apply_robot_options(
    r: &mut Robot,
    max_curvature: Option<f64>,
    max_sharpness: Option<f64>,
    reverse: Option<bool>,
    rotate_in_place: Option<bool>,
) -> PyResult<()> {
    match max_curvature {
        Some(k) if k == f64::INFINITY => {
            r.max_curvature = None;
            r.curvature_source = CurvatureSource::Unconstrained;
        }
        Some(k) => {
            r.max_curvature =
                Some(float_in_range("max_curvature", k, limits::MIN_CURVATURE, limits::MAX_CURVATURE, " 1/m")?);
            r.curvature_source = CurvatureSource::Override;
        }
        None => {}
    }
    match max_sharpness {
        Some(s) if s == f64::INFINITY => {
            r.max_sharpness = None;
            r.sharpness_source = SharpnessSource::Unconstrained;
        }
        Some(s) => {
            r.max_sharpness =
                Some(float_in_range("max_sharpness", s, limits::MIN_SHARPNESS, limits::MAX_SHARPNESS, " 1/m²")?);
            r.sharpness_source = SharpnessSource::Override;
        }
        None => {}
    }
    if let Some(v) = reverse {
        r.capabilities.reverse = v;
    }
    if let Some(v) = rotate_in_place {
        r.capabilities.rotate_in_place = v;
    }
    Ok(())
}

/// Grows the footprint by `padding` (m) as `--padding` does; returns the padding applied.
pub fn pad(r: &mut Robot, padding: Option<f64>) -> PyResult<f64> {
    let Some(p) = padding else { return Ok(0.0) };
    float_in_range("padding", p, 0.0, limits::MAX_PADDING, " m")?;
    r.footprint = r
        .footprint
        .padded(p)
        .ok_or_else(|| config_err("padding", &format!("must be a finite distance ≥ 0 m, got {p}")))?;
    Ok(p)
}

/// A seed from the clock and the process id, for a plan without `seed` (it is recorded in the
/// plan, so the run can be repeated), as the CLI picks one.
pub fn clock_seed() -> u64 {
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    (nanos as u64) ^ u64::from(std::process::id())
}

/// A ROS frame id slimepath writes: `[A-Za-z_/][A-Za-z0-9_/]*` (as `plan --frame-id`).
pub fn is_ros_frame_id(id: &str) -> bool {
    let mut chars = id.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '/')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/')
}
