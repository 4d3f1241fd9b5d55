//! Plan output: the JSON contract, CSV samples, SVG pictures, and path input for `check`.
//!
//! Everything is written atomically ([`write_atomic`]): to a temporary file in the target's
//! directory, then renamed over it, so a failed or interrupted run never leaves a half-written
//! file.

use crate::certify::Certificate;
use crate::geometry::curve::{ArcSample, Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::optimizer::{ConvergenceHistory, Event};
use crate::planner::{Plan, RunSummary};
use crate::robot::Robot;
use crate::world::{ObstacleShape, World};
use crate::{Error, Result};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Largest spacing of output samples, m (the output contract), on paths up to
/// [`MAX_SAMPLES`] × 5 cm = 10 km long.
pub const SAMPLE_SPACING: Real = 0.05;

/// Most output samples of one path: longer paths are sampled every length / `MAX_SAMPLES`
/// instead of every 5 cm, so a 2,000 km path still writes a JSON of about 30 MB, not 8 GB.
pub const MAX_SAMPLES: usize = 200_000;

/// Largest path file `check` reads, bytes (about 400,000 CSV points).
pub const MAX_PATH_BYTES: u64 = 16 << 20;

/// Why a path is not feasible, in one word for machines.
pub fn failure_kind(cert: &Certificate) -> Option<&'static str> {
    match (cert.collision_free(), cert.curvature_ok(), cert.in_bounds()) {
        (true, true, true) => None,
        _ if cert.inconclusive() => Some("inconclusive"),
        (false, false, _) => Some("collision_and_curvature"),
        (false, true, _) => Some("collision"),
        (true, false, _) => Some("curvature"),
        (true, true, false) => Some("out_of_bounds"),
    }
}

/// A human sentence on what failed, for exit code 5: never empty for a certificate that is not
/// feasible (every way [`Certificate::feasible`] can be false has its own clause).
pub fn failure_message(cert: &Certificate, limit: Option<Real>, world: &World) -> String {
    let mut parts = Vec::new();
    if let Some(v) = cert.first_collision {
        let o = v.obstacle.map_or("an obstacle".to_string(), |o| {
            format!("obstacle {o} ({})", world.obstacles().get(o).map_or("?", |x| x.shape.kind()))
        });
        parts.push(format!("the footprint hits {o} at ({:.3}, {:.3}), {:.3} m deep", v.x, v.y, v.depth));
    } else if !cert.collision_free() {
        parts.push(
            "collision-freedom could not be proven (the certifier's step budget ran out, or the curve has a cusp \
             where the heading jumps)"
                .to_string(),
        );
    }
    if !cert.curvature_ok() && cert.max_curvature.is_infinite() {
        parts.push(format!(
            "the path has corners (the heading jumps: infinite curvature), above the limit {:.4} 1/m",
            limit.unwrap_or(Real::INFINITY)
        ));
    } else if !cert.curvature_ok() {
        let limit = limit.unwrap_or(Real::INFINITY);
        if cert.max_curvature > limit {
            parts.push(format!(
                "curvature reaches {:.4} 1/m (proven bound {:.4}), above the limit {limit:.4} 1/m",
                cert.max_curvature, cert.max_curvature_bound
            ));
        } else {
            // The attained maximum is within the limit, but its proven upper bound is not.
            parts.push(format!(
                "the curvature's proven upper bound {:.4} 1/m is above the limit {limit:.4} 1/m (largest value \
                 found {:.4} 1/m)",
                cert.max_curvature_bound, cert.max_curvature
            ));
        }
    }
    if let Some(v) = cert.first_out_of_bounds {
        parts.push(format!("the footprint leaves the map bounds at ({:.3}, {:.3}) by {:.3} m", v.x, v.y, v.depth));
    } else if !cert.in_bounds() {
        parts.push(
            "staying inside the map bounds could not be proven (the bounds check ran out of subdivisions)".into(),
        );
    }
    if parts.is_empty() && !cert.feasible() {
        parts.push("the certificate is not conclusive".into());
    }
    parts.join("; ")
}

/// The `--out FILE.json` document.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanReport {
    /// Certified collision-free AND inside the bounds AND max_curvature ≤ curvature_limit.
    pub feasible: bool,
    /// Certified on the continuous swept footprint.
    pub collision_free: bool,
    /// The swept footprint stays inside the map bounds.
    pub in_bounds: bool,
    /// Arc length, m.
    pub length: Real,
    /// Largest |κ| on the continuous curve, 1/m.
    pub max_curvature: Real,
    /// 1/m; null when unconstrained.
    pub curvature_limit: Option<Real>,
    /// Proven lower bound on the footprint-to-obstacle distance over the whole continuous path,
    /// m (capped at 2 m; within about 1 % of the true minimum).
    pub min_clearance: Real,
    /// Smallest footprint-to-obstacle distance at the certifier's queries, m: an upper bound on
    /// the true minimum.
    #[serde(default)]
    pub min_clearance_sampled: Real,
    /// Why it is not feasible (`collision`, `curvature`, `collision_and_curvature`,
    /// `out_of_bounds`, `inconclusive`), null when feasible.
    pub failure: Option<String>,
    /// Method name.
    pub method: String,
    /// Seed.
    pub seed: u64,
    /// Iterations over all runs.
    pub iterations: usize,
    /// Objective evaluations over all runs.
    pub evaluations: usize,
    /// Wall time, s.
    pub planning_time_s: Real,
    /// The map file.
    pub map: String,
    /// The robot file.
    pub robot: String,
    /// slimepath version.
    pub version: String,
    /// Padding added around the footprint before planning and certification, m (`--padding`):
    /// `collision_free` and `min_clearance` are for the padded footprint, so the real one
    /// clears every obstacle by at least `min_clearance + padding`.
    #[serde(default)]
    pub padding: Real,
    /// Start position the curve was built from (the map's, or `plan --start`), m. `check` rebuilds
    /// the curve from it and refuses a file that disagrees with the map.
    #[serde(default)]
    pub start: Option<[Real; 2]>,
    /// Goal position the curve was built from, m.
    #[serde(default)]
    pub goal: Option<[Real; 2]>,
    /// Fixed start heading of the curve, rad (null: free).
    #[serde(default)]
    pub start_heading: Option<Real>,
    /// Fixed goal heading of the curve, rad (null: free).
    #[serde(default)]
    pub goal_heading: Option<Real>,
    /// Planner-benchmark metrics under their Bench-MR names.
    pub metrics: Metrics,
    /// The runs behind the plan.
    #[serde(default)]
    pub runs: Vec<RunSummary>,
    /// What the Hybrid-A* route search did, when the default method ran it: `stop` (`found`,
    /// `exhausted`, `expansion-limit`, `time-limit`, `start-blocked`, `goal-unreachable`),
    /// `expansions`, the route's `length` (m) and `time_s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub route_search: Option<crate::search::SearchSummary>,
    /// The optimised Hermite nodes (start and goal excluded), m.
    pub nodes: Vec<[Real; 2]>,
    /// Knot spacing of the curve through start, nodes and goal (`uniform` or `chord_length`).
    pub knots: Knots,
    /// Slope rule of the curve (`pchip` or `cubic_spline`).
    pub interpolation: Interpolation,
    /// Poses from start to goal, at most 0.05 m apart in arc length.
    pub samples: Vec<ArcSample>,
}

/// Bench-MR / OMPL metric names (see `../shared/docs/ecosystem.md` §4.2).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Metrics {
    /// A path was returned (always true: the best attempt is returned when none is feasible).
    pub path_found: bool,
    /// The certified path collides.
    pub path_collides: bool,
    /// Wall time, s.
    pub planning_time: Real,
    /// Arc length, m.
    pub path_length: Real,
    /// Analytic maximum curvature, 1/m.
    pub max_curvature: Real,
    /// Σ |κ| Δs over the samples.
    pub normalized_curvature: Real,
    /// Σ |Δθ| / length, rad/m.
    pub aol: Real,
    /// OMPL smoothness Σ (2 (π − angle)/(a + b))² over consecutive sample segments.
    pub smoothness: Real,
    /// Smallest footprint clearance, m.
    pub min_clearing_distance: Real,
    /// Cusps (always 0: paths are forward-only curves).
    pub cusps: usize,
}

fn metrics(samples: &[ArcSample], cert: &Certificate, time: Real) -> Metrics {
    let mut nc = 0.0;
    let mut turn = 0.0;
    let mut smooth = 0.0;
    for w in samples.windows(2) {
        nc += w[0].kappa.abs() * (w[1].s - w[0].s);
        let mut d = w[1].theta - w[0].theta;
        d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        turn += d.abs();
    }
    for w in samples.windows(3) {
        let a = Point::new(w[1].x - w[0].x, w[1].y - w[0].y);
        let b = Point::new(w[2].x - w[1].x, w[2].y - w[1].y);
        let (la, lb) = (a.length(), b.length());
        if la > 0.0 && lb > 0.0 {
            let angle = std::f64::consts::PI - (a.dot(b) / (la * lb)).clamp(-1.0, 1.0).acos();
            let k = 2.0 * (std::f64::consts::PI - angle) / (la + lb);
            smooth += k * k;
        }
    }
    Metrics {
        path_found: true,
        path_collides: !cert.collision_free(),
        planning_time: time,
        path_length: cert.length,
        max_curvature: cert.max_curvature,
        normalized_curvature: nc,
        aol: if cert.length > 0.0 { turn / cert.length } else { 0.0 },
        smoothness: smooth,
        min_clearing_distance: cert.min_clearance,
        cusps: 0,
    }
}

impl PlanReport {
    /// The report of a plan.
    pub fn new(plan: &Plan, map: &Path, robot: &Path) -> Self {
        let samples = output_samples(&plan.curve, SAMPLE_SPACING * 0.999);
        let c = &plan.certificate;
        let time = plan.planning_time.as_secs_f64();
        PlanReport {
            feasible: c.feasible(),
            collision_free: c.collision_free(),
            in_bounds: c.in_bounds(),
            length: c.length,
            max_curvature: c.max_curvature,
            curvature_limit: plan.curvature_limit,
            min_clearance: c.min_clearance,
            min_clearance_sampled: c.min_clearance_sampled,
            failure: failure_kind(c).map(str::to_string),
            method: plan.method.clone(),
            seed: plan.seed,
            iterations: plan.iterations,
            evaluations: plan.evaluations,
            planning_time_s: time,
            map: map.display().to_string(),
            robot: robot.display().to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            padding: 0.0,
            start: Some([plan.endpoints.start.x, plan.endpoints.start.y]),
            goal: Some([plan.endpoints.goal.x, plan.endpoints.goal.y]),
            start_heading: plan.endpoints.headings.start,
            goal_heading: plan.endpoints.headings.goal,
            metrics: metrics(&samples, c, time),
            runs: plan.runs.clone(),
            route_search: plan.route_search.clone(),
            nodes: plan.nodes.iter().map(|p| [p.x, p.y]).collect(),
            knots: plan.knots,
            interpolation: plan.interpolation,
            samples,
        }
    }
}

/// Samples of `curve` at most `spacing` m apart, or, on a path longer than `spacing` ×
/// [`MAX_SAMPLES`], exactly [`MAX_SAMPLES`] or fewer equally spaced ones: output stays bounded
/// whatever the length, and paths up to 10 km keep the 5 cm contract.
pub fn output_samples(curve: &PathCurve, spacing: Real) -> Vec<ArcSample> {
    // n intervals of length / n give n + 1 samples; ceil() may add one interval for round-off.
    let capped = curve.length() / (MAX_SAMPLES - 2) as Real;
    curve.sample_by_arc_length(if capped.is_finite() { spacing.max(capped) } else { spacing })
}

/// Samples as CSV with the header `s,x,y,theta,kappa` (SI units, radians).
pub fn samples_csv(samples: &[ArcSample]) -> String {
    let mut out = String::from("s,x,y,theta,kappa\n");
    for s in samples {
        let _ = writeln!(out, "{},{},{},{},{}", s.s, s.x, s.y, s.theta, s.kappa);
    }
    out
}

/// Samples as a `nav_msgs/Path` in YAML, the form `ros2 topic pub /plan nav_msgs/msg/Path
/// "$(cat plan.yaml)"` and rosbridge accept: `header.frame_id` set on the path and every pose,
/// positions in m with z = 0, and the heading as the quaternion (0, 0, sin θ/2, cos θ/2) on
/// every pose (a planner that leaves orientations at zero is a known nuisance in Nav2). Stamps
/// are left to the publisher. Leading comments record the verdict, so a file that is not
/// feasible says so where it is used.
///
/// A `frame_id` that is not a plain ROS name (`[A-Za-z_/][A-Za-z0-9_/]*`) is written as a
/// double-quoted scalar with JSON escapes, which YAML reads back as the same string; the map and
/// robot paths in the comments have control characters replaced, so no input can end a comment
/// line early. (The CLI refuses such frame ids outright.)
pub fn nav_path_yaml(report: &PlanReport, frame_id: &str) -> String {
    let plain = frame_id.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '/')
        && frame_id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/');
    let frame_id =
        if plain { frame_id.to_string() } else { serde_json::to_string(frame_id).unwrap_or_else(|_| "\"map\"".into()) };
    let comment = |s: &str| s.chars().map(|c| if c.is_control() { '?' } else { c }).collect::<String>();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# slimepath {}: feasible {}, length {:.3} m, max curvature {:.4} 1/m, min clearance {:.4} m",
        report.version, report.feasible, report.length, report.max_curvature, report.min_clearance
    );
    let _ = writeln!(
        out,
        "# map {}, robot {}, method {}, seed {}",
        comment(&report.map),
        comment(&report.robot),
        comment(&report.method),
        report.seed
    );
    let _ = writeln!(out, "header:\n  frame_id: {frame_id}\nposes:");
    for s in &report.samples {
        let (sin, cos) = (s.theta / 2.0).sin_cos();
        let _ = writeln!(
            out,
            // `{:?}` always writes a decimal point: rclpy rejects an integer for a float64 field.
            "  - header: {{frame_id: {frame_id}}}\n    pose:\n      position: {{x: {:?}, y: {:?}, z: 0.0}}\n      orientation: {{x: 0.0, y: 0.0, z: {sin:?}, w: {cos:?}}}",
            s.x, s.y
        );
    }
    out
}

/// The path as a GeoJSON `Feature` with a `LineString` of the samples and the verdict in its
/// properties. Coordinates are the map frame's x and y in m, not longitude and latitude (RFC
/// 7946 assumes WGS 84): load it in a GIS with the site's local metric CRS.
pub fn geojson(report: &PlanReport) -> serde_json::Value {
    let coordinates: Vec<[Real; 2]> = report.samples.iter().map(|s| [s.x, s.y]).collect();
    serde_json::json!({
        "type": "Feature",
        "geometry": {"type": "LineString", "coordinates": coordinates},
        "properties": {
            "feasible": report.feasible,
            "collision_free": report.collision_free,
            "in_bounds": report.in_bounds,
            "length_m": report.length,
            "max_curvature_per_m": report.max_curvature,
            "curvature_limit_per_m": report.curvature_limit,
            "min_clearance_m": report.min_clearance,
            "failure": report.failure,
            "method": report.method,
            "seed": report.seed,
            "padding_m": report.padding,
            "start": report.start,
            "goal": report.goal,
            "start_heading_rad": report.start_heading,
            "goal_heading_rad": report.goal_heading,
            "map": report.map,
            "robot": report.robot,
            "heading_rad": report.samples.iter().map(|s| s.theta).collect::<Vec<_>>(),
            "curvature_per_m": report.samples.iter().map(|s| s.kappa).collect::<Vec<_>>(),
        }
    })
}

/// Writes `contents` to `path` atomically: a temporary file beside it, flushed, then renamed.
///
/// # Errors
/// [`Error::Write`] naming the file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    let err = |message: String| Error::Write { path: path.to_path_buf(), message };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| err("not a file name".into()))?;
    refuse_special(path)?;
    let tmp = dir.join(format!(".{}.{}.tmp", name.to_string_lossy(), std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(e.to_string()));
    }
    Ok(())
}

/// Checks, before any planning work, that `path` can be written: its directory exists and is
/// writable, and the file itself is not read-only.
///
/// # Errors
/// [`Error::Write`] saying what is wrong.
pub fn check_writable(path: &Path) -> Result<()> {
    let err = |message: String| Error::Write { path: path.to_path_buf(), message };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(err(format!("the directory {} does not exist", dir.display())));
    }
    refuse_special(path)?;
    // Probe by creating (and removing) a temporary file, the same operation the real write does.
    let probe = dir.join(format!(".slimepath-probe.{}.tmp", std::process::id()));
    std::fs::File::create(&probe).map_err(|e| err(format!("the directory is not writable: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.permissions().readonly() {
            return Err(err("the file is read-only".into()));
        }
    }
    Ok(())
}

/// Refuses to replace anything but a regular file: the rename of [`write_atomic`] would put a
/// file in place of a device, FIFO, socket or directory (`--out /dev/null` used to replace the
/// device node). A symbolic link is judged by what it points to.
///
/// # Errors
/// [`Error::Write`] saying what is there.
fn refuse_special(path: &Path) -> Result<()> {
    let Ok(meta) = std::fs::metadata(path) else { return Ok(()) };
    let what = if meta.is_file() {
        return Ok(());
    } else if meta.is_dir() {
        "a directory"
    } else {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt as _;
            let t = meta.file_type();
            if t.is_char_device() || t.is_block_device() {
                "a device"
            } else if t.is_fifo() {
                "a FIFO"
            } else if t.is_socket() {
                "a socket"
            } else {
                "not a regular file"
            }
        }
        #[cfg(not(unix))]
        {
            "not a regular file"
        }
    };
    Err(Error::Write { path: path.to_path_buf(), message: format!("is {what}; slimepath only replaces regular files") })
}

/// What `path` names, for comparing paths: the canonical path when it exists (symbolic links
/// and `..` resolved), else its canonical directory joined with its name.
fn identity(path: &Path) -> PathBuf {
    if let Ok(c) = path.canonicalize() {
        return c;
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    match (dir.canonicalize(), path.file_name()) {
        (Ok(d), Some(name)) => d.join(name),
        _ => path.to_path_buf(),
    }
}

/// Whether `a` and `b` are the same file: the same canonical path, or (both existing) the same
/// device and inode, which catches hard links.
pub fn same_file(a: &Path, b: &Path) -> bool {
    if identity(a) == identity(b) {
        return true;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt as _;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    false
}

/// Refuses an output that is also an input, or two outputs that are the same file (flag names
/// with their paths, e.g. `("--out", out)`), before any work: the second write would silently
/// replace the first, or the input.
///
/// # Errors
/// [`Error::InvalidConfig`] naming both flags and the file.
pub fn check_distinct(inputs: &[(&str, &Path)], outputs: &[(&str, &Path)]) -> Result<()> {
    for (i, (flag, out)) in outputs.iter().enumerate() {
        for (other, p) in inputs.iter().chain(&outputs[..i]) {
            if same_file(out, p) {
                let why = if inputs.iter().any(|(f, _)| f == other) {
                    "an input would be overwritten"
                } else {
                    "two outputs cannot share a file"
                };
                return Err(Error::config(
                    *flag,
                    format!("{} is also {other}: {why}; give a different file", out.display()),
                ));
            }
        }
    }
    Ok(())
}

/// A path read from a file for `check`: points through which the path passes.
#[derive(Debug, Clone)]
pub enum PathInput {
    /// Hermite nodes (start and goal excluded), from a slimepath plan JSON, with the curve's
    /// knot spacing and slope rule when the file gives them.
    Nodes(Vec<Point>, Option<Knots>, Option<Interpolation>),
    /// Waypoints from start to goal (a CSV, a nav_msgs/Path YAML, a GeoJSON LineString, or a
    /// JSON without nodes): the polyline through them.
    Samples(Vec<Point>),
}

/// Start, goal and end headings as a plan file stores them (slimepath 0.x plan JSON and
/// GeoJSON): the curve was built from exactly these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StoredEndpoints {
    /// Start, m.
    pub start: Point,
    /// Goal, m.
    pub goal: Point,
    /// Start heading, rad (`None`: free).
    pub start_heading: Option<Real>,
    /// Goal heading, rad (`None`: free).
    pub goal_heading: Option<Real>,
}

/// A path file for `check`.
#[derive(Debug, Clone)]
pub struct PathFile {
    /// The path.
    pub input: PathInput,
    /// The endpoints the file says the path was built for, when it says.
    pub endpoints: Option<StoredEndpoints>,
    /// The footprint padding the file says the path was certified with, m.
    pub padding: Option<Real>,
}

/// The bytes every text format may start with but none of our parsers expects.
const BOM: char = '\u{feff}';

/// Reads a path file: slimepath's plan JSON (its `nodes`, or else its `samples`), a GeoJSON
/// `Feature` with a `LineString`, a `nav_msgs/Path` YAML (`poses[].pose.position.x/y`, flow or
/// block style), or a CSV with `x` and `y` columns. A UTF-8 byte-order mark is skipped.
///
/// # Errors
/// [`Error::Syntax`] / [`Error::Invalid`] naming the file, line and field.
pub fn read_path(path: &Path) -> Result<PathFile> {
    let raw = crate::io::read_capped_text(path, MAX_PATH_BYTES, "path file")?;
    // Spreadsheet programs on Windows write CSV with a byte-order mark; it is not data.
    let text = raw.strip_prefix(BOM).unwrap_or(&raw);
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    let is_json = matches!(ext.as_str(), "json" | "geojson") || text.trim_start().starts_with('{');
    let is_yaml = matches!(ext.as_str(), "yaml" | "yml")
        || (!is_json && text.lines().any(|l| l.trim_start().starts_with("poses:")));
    let mut stored = None;
    let mut padding = None;
    let input = if is_json {
        #[derive(Deserialize)]
        struct Xy {
            x: Real,
            y: Real,
        }
        #[derive(Deserialize)]
        struct Geometry {
            // GeoJSON positions may carry an altitude (and more): x and y are the first two.
            coordinates: Vec<Vec<Real>>,
        }
        #[derive(Deserialize, Default)]
        struct Properties {
            #[serde(default)]
            start: Option<[Real; 2]>,
            #[serde(default)]
            goal: Option<[Real; 2]>,
            #[serde(default)]
            start_heading_rad: Option<Real>,
            #[serde(default)]
            goal_heading_rad: Option<Real>,
            #[serde(default)]
            padding_m: Option<Real>,
        }
        #[derive(Deserialize)]
        struct PathJson {
            #[serde(default)]
            nodes: Option<Vec<[Real; 2]>>,
            #[serde(default)]
            samples: Option<Vec<Xy>>,
            #[serde(default)]
            knots: Option<Knots>,
            #[serde(default)]
            interpolation: Option<Interpolation>,
            #[serde(default)]
            start: Option<[Real; 2]>,
            #[serde(default)]
            goal: Option<[Real; 2]>,
            #[serde(default)]
            start_heading: Option<Real>,
            #[serde(default)]
            goal_heading: Option<Real>,
            #[serde(default)]
            padding: Option<Real>,
            // GeoJSON.
            #[serde(default)]
            geometry: Option<Geometry>,
            #[serde(default)]
            properties: Option<Properties>,
        }
        let doc: PathJson = serde_json::from_str(text).map_err(|e| Error::Syntax {
            path: path.to_path_buf(),
            location: Some(crate::error::Location { line: e.line(), column: e.column() }),
            message: e.to_string(),
        })?;
        let props = doc.properties.unwrap_or_default();
        let (start, goal) = (doc.start.or(props.start), doc.goal.or(props.goal));
        let (sh, gh) = (doc.start_heading.or(props.start_heading_rad), doc.goal_heading.or(props.goal_heading_rad));
        padding = doc.padding.or(props.padding_m);
        for (name, v) in [("start", start), ("goal", goal)] {
            if let Some(p) = v {
                if !(p[0].is_finite() && p[1].is_finite()) {
                    return Err(Error::invalid(path, name, "coordinate is NaN or infinite"));
                }
            }
        }
        for (name, v) in [("start_heading", sh), ("goal_heading", gh)] {
            if v.is_some_and(|h| !h.is_finite()) {
                return Err(Error::invalid(path, name, "is NaN or infinite"));
            }
        }
        if let Some(p) = padding {
            if !(p.is_finite() && p >= 0.0) {
                return Err(Error::invalid(path, "padding", format!("must be a finite distance ≥ 0 m, got {p}")));
            }
        }
        match (start, goal) {
            (Some(s), Some(g)) => {
                stored = Some(StoredEndpoints {
                    start: Point::new(s[0], s[1]),
                    goal: Point::new(g[0], g[1]),
                    start_heading: sh,
                    goal_heading: gh,
                })
            }
            (None, None) => {}
            (Some(_), None) => return Err(Error::invalid(path, "goal", "the file gives a start but no goal")),
            (None, Some(_)) => return Err(Error::invalid(path, "start", "the file gives a goal but no start")),
        }
        match (doc.nodes, doc.samples, doc.geometry) {
            (Some(n), ..) => {
                PathInput::Nodes(n.iter().map(|p| Point::new(p[0], p[1])).collect(), doc.knots, doc.interpolation)
            }
            (None, Some(s), _) => PathInput::Samples(s.iter().map(|p| Point::new(p.x, p.y)).collect()),
            (None, None, Some(g)) => {
                if let Some(i) = g.coordinates.iter().position(|p| p.len() < 2) {
                    return Err(Error::invalid(
                        path,
                        format!("geometry.coordinates[{i}]"),
                        format!("a position needs x and y, got {} number(s)", g.coordinates[i].len()),
                    ));
                }
                PathInput::Samples(g.coordinates.iter().map(|p| Point::new(p[0], p[1])).collect())
            }
            (None, None, None) => {
                return Err(Error::invalid(
                    path,
                    "path",
                    "the JSON has neither `nodes` nor `samples` (nor a GeoJSON `geometry.coordinates`)",
                ))
            }
        }
    } else if is_yaml {
        PathInput::Samples(read_nav_path_yaml(path, text)?)
    } else {
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
        let Some((_, header)) = lines.next() else {
            return Err(Error::invalid(path, "path", "the file is empty"));
        };
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        let col = |name: &str| cols.iter().position(|c| *c == name);
        let (Some(ix), Some(iy)) = (col("x"), col("y")) else {
            return Err(Error::Invalid {
                path: path.to_path_buf(),
                location: Some(crate::error::Location { line: 1, column: 1 }),
                item: "header".into(),
                // `{:?}` shows invisible characters (a second BOM, a zero-width space) escaped.
                message: format!("needs `x` and `y` columns, found {header:?}"),
            });
        };
        let mut pts = Vec::new();
        for (i, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let get = |k: usize, name: &str| -> Result<Real> {
                fields.get(k).and_then(|f| f.parse::<Real>().ok()).ok_or_else(|| Error::Invalid {
                    path: path.to_path_buf(),
                    location: Some(crate::error::Location { line: i + 1, column: 1 }),
                    item: format!("column {name}"),
                    message: format!("not a number in {line:?}"),
                })
            };
            pts.push(Point::new(get(ix, "x")?, get(iy, "y")?));
        }
        PathInput::Samples(pts)
    };
    let pts = match &input {
        PathInput::Nodes(p, ..) | PathInput::Samples(p) => p,
    };
    if let Some(i) = pts.iter().position(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(Error::invalid(path, format!("point {i}"), "coordinate is NaN or infinite"));
    }
    if let PathInput::Samples(p) = &input {
        if p.len() < 2 {
            return Err(Error::invalid(path, "path", format!("a path needs at least 2 points, got {}", p.len())));
        }
    }
    Ok(PathFile { input, endpoints: stored, padding })
}

/// The endpoints to rebuild a plan file's curve from: the file's own (`stored`), after checking
/// that they agree with `reference` (the map's, or `--start`/`--goal`; `sources` name them for
/// the message). Positions must agree to 1 nm and fixed headings to 1 nrad; a heading the file
/// fixes where the reference leaves it free is kept (it is still a path between the endpoints).
///
/// # Errors
/// [`Error::Invalid`] naming the field and by how much it differs.
pub fn agree(
    path: &Path,
    stored: &StoredEndpoints,
    reference: &crate::cost::Endpoints,
    sources: (&str, &str),
) -> Result<crate::cost::Endpoints> {
    const TOL: Real = 1e-9;
    let hint = "check the path against the endpoints it was planned for with --start/--goal";
    for (what, source, p, want) in
        [("start", sources.0, stored.start, reference.start), ("goal", sources.1, stored.goal, reference.goal)]
    {
        let d = (p - want).length();
        if !(d <= TOL) {
            return Err(Error::invalid(
                path,
                what,
                format!(
                    "the file's {what} ({}, {}) is {d:.6} m from {source} ({}, {}); {hint}",
                    p.x, p.y, want.x, want.y
                ),
            ));
        }
    }
    for (what, source, h, want) in [
        ("start_heading", sources.0, stored.start_heading, reference.headings.start),
        ("goal_heading", sources.1, stored.goal_heading, reference.headings.goal),
    ] {
        match (h, want) {
            (None, Some(w)) => {
                return Err(Error::invalid(
                    path,
                    what,
                    format!("the file's path has a free heading there, {source} fixes it at {w} rad; {hint}"),
                ))
            }
            (Some(h), Some(w)) => {
                let d = (h - w + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
                if !(d.abs() <= TOL) {
                    return Err(Error::invalid(
                        path,
                        what,
                        format!("the file's {h} rad differs from {source}'s {w} rad by {:.6} rad; {hint}", d.abs()),
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(crate::cost::Endpoints {
        start: stored.start,
        goal: stored.goal,
        headings: crate::geometry::curve::EndHeadings { start: stored.start_heading, goal: stored.goal_heading },
    })
}

/// The polyline a list of samples describes, from exactly `endpoints.start` to exactly
/// `endpoints.goal`: its first and last samples must be within 1 mm of them (a path written
/// with rounded coordinates), and are replaced by them; exactly repeated points are dropped.
///
/// # Errors
/// [`Error::Invalid`] naming the end that is too far, or when all points coincide.
pub fn waypoints(path: &Path, samples: &[Point], endpoints: &crate::cost::Endpoints) -> Result<Vec<Point>> {
    let tol = 1e-3;
    let (first, last) = (samples[0], samples[samples.len() - 1]);
    for (what, p, want) in [("start", first, endpoints.start), ("goal", last, endpoints.goal)] {
        let d = (p - want).length();
        if !(d <= tol) {
            return Err(Error::invalid(
                path,
                what,
                format!(
                    "the path's {what} ({:.3}, {:.3}) is {d:.3} m from the map's {what} ({:.3}, {:.3})",
                    p.x, p.y, want.x, want.y
                ),
            ));
        }
    }
    let mut pts = samples.to_vec();
    pts[0] = endpoints.start;
    let n = pts.len();
    pts[n - 1] = endpoints.goal;
    pts.dedup();
    if pts.len() < 2 {
        return Err(Error::invalid(path, "path", "all points coincide"));
    }
    Ok(pts)
}

/// The positions of a `nav_msgs/Path` in YAML: every `position` under `poses`, in flow style
/// (`position: {x: 1.0, y: 2.0, z: 0.0}`, as `plan --format nav-path` writes) or block style
/// (`position:` then indented `x:` and `y:` lines, as `ros2 topic echo` prints).
fn read_nav_path_yaml(path: &Path, text: &str) -> Result<Vec<Point>> {
    let at = |line: usize, item: &str, message: String| Error::Invalid {
        path: path.to_path_buf(),
        location: Some(crate::error::Location { line, column: 1 }),
        item: item.to_string(),
        message,
    };
    let number = |line: usize, key: &str, v: &str| -> Result<Real> {
        v.trim()
            .parse::<Real>()
            .map_err(|_| at(line, &format!("position.{key}"), format!("not a number: {:?}", v.trim())))
    };
    let mut pts = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i].split(" #").next().unwrap_or("");
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix("position:") {
            let rest = rest.trim();
            if let Some(inner) = rest.strip_prefix('{') {
                let inner = inner
                    .trim_end()
                    .strip_suffix('}')
                    .ok_or_else(|| at(i + 1, "position", "a flow mapping must end on its line with `}`".into()))?;
                let (mut x, mut y) = (None, None);
                for kv in inner.split(',') {
                    let (k, v) = kv.split_once(':').unwrap_or((kv, ""));
                    match k.trim() {
                        "x" => x = Some(number(i + 1, "x", v)?),
                        "y" => y = Some(number(i + 1, "y", v)?),
                        _ => {}
                    }
                }
                match (x, y) {
                    (Some(x), Some(y)) => pts.push(Point::new(x, y)),
                    _ => return Err(at(i + 1, "position", "needs both x and y".into())),
                }
            } else if rest.is_empty() {
                let indent = line.len() - trimmed.len();
                let (mut x, mut y) = (None, None);
                let mut j = i + 1;
                while j < lines.len() {
                    let l = lines[j].split(" #").next().unwrap_or("");
                    let t = l.trim_start();
                    if t.is_empty() {
                        j += 1;
                        continue;
                    }
                    if l.len() - t.len() <= indent {
                        break;
                    }
                    if let Some((k, v)) = t.split_once(':') {
                        match k.trim() {
                            "x" => x = Some(number(j + 1, "x", v)?),
                            "y" => y = Some(number(j + 1, "y", v)?),
                            _ => {}
                        }
                    }
                    j += 1;
                }
                match (x, y) {
                    (Some(x), Some(y)) => pts.push(Point::new(x, y)),
                    _ => return Err(at(i + 1, "position", "needs both x and y".into())),
                }
                i = j;
                continue;
            } else {
                return Err(at(i + 1, "position", format!("expected a mapping with x and y, got {rest:?}")));
            }
        }
        i += 1;
    }
    Ok(pts)
}

// ---------------------------------------------------------------------------------------------
// SVG

/// Escapes text for XML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

struct Frame {
    min: Point,
    max: Point,
    /// Pixels per metre.
    scale: Real,
    /// Pixels per half metre: extents are taken as differences of halves, which cannot
    /// overflow (bounds of ±1e308 gave `width="NaN"`) and are exact otherwise, so pictures of
    /// ordinary maps are unchanged bit for bit.
    half_scale: Real,
    margin: Real,
}

impl Frame {
    fn new(world: &World, width_px: Real) -> Self {
        let b = world.bounds();
        let half = |hi: Real, lo: Real| 0.5 * hi - 0.5 * lo;
        let mut half_scale = width_px / half(b.max.x, b.min.x);
        // A map more than 125 times taller than wide is drawn 100,000 px tall at most.
        if half(b.max.y, b.min.y) * half_scale > 1e5 {
            half_scale = 1e5 / half(b.max.y, b.min.y);
        }
        Frame { min: b.min, max: b.max, scale: 0.5 * half_scale, half_scale, margin: 20.0 }
    }
    /// World to pixel (y up in the world, down on screen).
    fn px(&self, p: Point) -> (Real, Real) {
        (
            self.margin + (0.5 * p.x - 0.5 * self.min.x) * self.half_scale,
            self.margin + (0.5 * self.max.y - 0.5 * p.y) * self.half_scale,
        )
    }
    fn size(&self) -> (Real, Real) {
        let (w, h) = (
            (0.5 * self.max.x - 0.5 * self.min.x) * self.half_scale,
            (0.5 * self.max.y - 0.5 * self.min.y) * self.half_scale,
        );
        (w + 2.0 * self.margin, h + 2.0 * self.margin + 90.0)
    }
    fn points(&self, pts: impl IntoIterator<Item = Point>) -> String {
        pts.into_iter()
            .map(|p| {
                let (x, y) = self.px(p);
                format!("{x:.2},{y:.2}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// An SVG picture of the map, the path, the footprint along it, start, goal, nodes and a legend.
pub fn plan_svg(world: &World, robot: &Robot, plan: &Plan, title: &str) -> String {
    let f = Frame::new(world, 800.0);
    let (w, h) = f.size();
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect x="0" y="0" width="{w:.0}" height="{h:.0}" fill="white"/>"#);
    let (x0, y0) = f.px(Point::new(f.min.x, f.max.y));
    let (x1, y1) = f.px(Point::new(f.max.x, f.min.y));
    let _ = writeln!(
        s,
        r##"<rect id="bounds" x="{x0:.2}" y="{y0:.2}" width="{:.2}" height="{:.2}" fill="#fafafa" stroke="#333" stroke-width="1.5"/>"##,
        x1 - x0,
        y1 - y0
    );
    for (i, o) in world.obstacles().iter().enumerate() {
        let style = r##"fill="#9aa5b1" stroke="#52606d" stroke-width="1""##;
        match &o.shape {
            ObstacleShape::Circle { center, radius } => {
                let (cx, cy) = f.px(Point::new(center[0], center[1]));
                let _ = writeln!(
                    s,
                    r#"<circle class="obstacle" id="obstacle-{i}" cx="{cx:.2}" cy="{cy:.2}" r="{:.2}" {style}/>"#,
                    radius * f.scale
                );
            }
            ObstacleShape::Polygon { vertices } => {
                let pts = f.points(vertices.iter().map(|v| Point::new(v[0], v[1])));
                let _ = writeln!(s, r#"<polygon class="obstacle" id="obstacle-{i}" points="{pts}" {style}/>"#);
            }
            ObstacleShape::Rectangle { center, size, angle } => {
                let (sn, cs) = angle.sin_cos();
                let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
                let pts = f.points(
                    [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                        .iter()
                        .map(|&(x, y)| Point::new(center[0] + cs * x - sn * y, center[1] + sn * x + cs * y)),
                );
                let _ = writeln!(s, r#"<polygon class="obstacle" id="obstacle-{i}" points="{pts}" {style}/>"#);
            }
        }
    }
    let samples = output_samples(&plan.curve, SAMPLE_SPACING);
    // Footprint outlines about every metre (at most 60), so the swept area can be judged by eye.
    if !robot.footprint.is_point() {
        let step = (samples.len() / 60).max((1.0 / SAMPLE_SPACING) as usize).max(1);
        for smp in samples.iter().step_by(step).chain(samples.last()) {
            let (sn, cs) = smp.theta.sin_cos();
            for piece in robot.footprint.pieces() {
                let pts = f.points(
                    piece
                        .outline()
                        .iter()
                        .map(|v| Point::new(smp.x + cs * v[0] - sn * v[1], smp.y + sn * v[0] + cs * v[1])),
                );
                let _ = writeln!(
                    s,
                    r##"<polygon class="footprint" points="{pts}" fill="#4c9aff" fill-opacity="0.12" stroke="#1f6feb" stroke-width="0.8"/>"##
                );
            }
        }
    }
    let color = if plan.feasible() { "#0a7d32" } else { "#c62828" };
    let pts = f.points(samples.iter().map(|p| Point::new(p.x, p.y)));
    let _ = writeln!(s, r#"<polyline id="path" points="{pts}" fill="none" stroke="{color}" stroke-width="2.5"/>"#);
    if let Some(v) = plan.certificate.first_collision {
        let (cx, cy) = f.px(Point::new(v.x, v.y));
        let _ = writeln!(
            s,
            r##"<circle id="collision" cx="{cx:.2}" cy="{cy:.2}" r="7" fill="none" stroke="#c62828" stroke-width="2.5"/>"##
        );
    }
    for (i, n) in plan.nodes.iter().enumerate() {
        let (cx, cy) = f.px(*n);
        let _ = writeln!(
            s,
            r##"<circle class="node" id="node-{i}" cx="{cx:.2}" cy="{cy:.2}" r="4" fill="white" stroke="#6b3fa0" stroke-width="2"/>"##
        );
    }
    for (id, p, fill) in [("start", plan.endpoints.start, "#0a7d32"), ("goal", plan.endpoints.goal, "#c62828")] {
        let (cx, cy) = f.px(p);
        let _ = writeln!(s, r#"<circle id="{id}" cx="{cx:.2}" cy="{cy:.2}" r="6" fill="{fill}"/>"#);
    }
    // Legend under the map.
    let c = &plan.certificate;
    let ly = y1 + 24.0;
    let status = if plan.feasible() {
        "certified feasible".to_string()
    } else {
        format!("NOT feasible: {}", failure_kind(c).unwrap_or("?"))
    };
    let limit = plan.curvature_limit.map_or("none".to_string(), |k| format!("{k:.3}"));
    let lines = [
        format!("{} — {} (seed {})", esc(title), esc(&plan.method), plan.seed),
        format!(
            "length {:.3} m · max curvature {:.3} 1/m (limit {limit}) · min clearance {:.3} m · {status}",
            c.length, c.max_curvature, c.min_clearance
        ),
        format!(
            "{} nodes · {} evaluations · {:.1} ms · green: start, red: goal, purple: nodes",
            plan.nodes.len(),
            plan.evaluations,
            plan.planning_time.as_secs_f64() * 1e3
        ),
    ];
    for (i, l) in lines.iter().enumerate() {
        let _ = writeln!(s, r#"<text x="{:.1}" y="{:.1}" font-size="14">{l}</text>"#, f.margin, ly + 20.0 * i as Real);
    }
    s.push_str("</svg>\n");
    s
}

/// Clearance of the footprint at each sample's pose, m, up to `cap` (further is reported as
/// `cap`). Obstacles only: the map edge is not counted.
pub fn sample_clearances(world: &World, robot: &Robot, samples: &[ArcSample], cap: Real) -> Vec<Real> {
    samples
        .iter()
        .map(|s| {
            world.clearance(&robot.footprint, &crate::geometry::Pose::new(Point::new(s.x, s.y), s.theta), cap).distance
        })
        .collect()
}

/// The path's profile along its arc length, as an SVG: signed curvature κ(s) with the limit
/// ±κ_max as dashed lines (the parts above it drawn red), and the footprint's clearance to the
/// nearest obstacle at each sample (capped at 2 m) with the smallest marked. The picture a
/// controls engineer checks before driving a path.
pub fn profile_svg(world: &World, robot: &Robot, report: &PlanReport, title: &str) -> String {
    const CAP: Real = 2.0;
    let samples = &report.samples;
    let clear = sample_clearances(world, robot, samples, CAP);
    let (w, ml, mr, mt, panel, gap) = (820.0, 70.0, 20.0, 40.0, 200.0, 50.0);
    let h = mt + 2.0 * panel + gap + 50.0;
    let length = samples.last().map_or(1.0, |s| s.s).max(1e-9);
    let xs = |s: Real| ml + (w - ml - mr) * s / length;
    let kmax_seen = samples.iter().map(|s| s.kappa.abs()).fold(0.0, Real::max);
    let limit = report.curvature_limit;
    let kscale = (limit.unwrap_or(0.0) * 1.25).max(kmax_seen * 1.05).max(1e-6);
    let y_k = |k: Real| mt + panel / 2.0 - (panel / 2.0) * (k / kscale);
    let top2 = mt + panel + gap;
    let cmax = clear.iter().copied().fold(0.0, Real::max).max(0.05);
    let y_c = |c: Real| top2 + panel - panel * (c / cmax);
    // A vertical axis title, centred on `y`, left of the panel.
    let y_label = |out: &mut String, label: &str, y: Real| {
        let x = ml - 40.0;
        let _ = writeln!(
            out,
            r#"<text x="{x:.1}" y="{y:.1}" font-size="12" transform="rotate(-90 {x:.1} {y:.1})" text-anchor="middle">{label}</text>"#
        );
    };
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif">"#
    );
    let _ = writeln!(out, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(out, r#"<text x="{ml}" y="24" font-size="15">{}</text>"#, esc(title));
    for top in [mt, top2] {
        let _ = writeln!(
            out,
            r##"<rect x="{ml}" y="{top}" width="{}" height="{panel}" fill="none" stroke="#333"/>"##,
            w - ml - mr
        );
    }
    // Curvature panel.
    let _ =
        writeln!(out, r##"<line x1="{ml}" x2="{}" y1="{:.2}" y2="{:.2}" stroke="#bbb"/>"##, w - mr, y_k(0.0), y_k(0.0));
    if let Some(l) = limit {
        for k in [l, -l] {
            let _ = writeln!(
                out,
                r##"<line class="limit" x1="{ml}" x2="{}" y1="{:.2}" y2="{:.2}" stroke="#c62828" stroke-dasharray="6 4"/>"##,
                w - mr,
                y_k(k),
                y_k(k)
            );
        }
        let _ = writeln!(
            out,
            r##"<text x="{:.1}" y="{:.1}" font-size="11" fill="#c62828" text-anchor="end">±{l:.3} 1/m limit</text>"##,
            w - mr - 4.0,
            y_k(l) - 4.0
        );
    }
    let pts: Vec<String> = samples.iter().map(|s| format!("{:.2},{:.2}", xs(s.s), y_k(s.kappa))).collect();
    let _ = writeln!(
        out,
        r##"<polyline class="kappa" points="{}" fill="none" stroke="#1f6feb" stroke-width="1.5"/>"##,
        pts.join(" ")
    );
    if let Some(l) = limit {
        for s in samples.iter().filter(|s| s.kappa.abs() > l) {
            let _ = writeln!(
                out,
                r##"<circle class="over" cx="{:.2}" cy="{:.2}" r="2" fill="#c62828"/>"##,
                xs(s.s),
                y_k(s.kappa)
            );
        }
    }
    y_label(&mut out, "κ (1/m)", mt + panel / 2.0);
    for k in [kscale, 0.0, -kscale] {
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{k:.2}</text>"#,
            ml - 6.0,
            y_k(k) + 4.0
        );
    }
    // Clearance panel.
    let pts: Vec<String> = samples.iter().zip(&clear).map(|(s, c)| format!("{:.2},{:.2}", xs(s.s), y_c(*c))).collect();
    let _ = writeln!(
        out,
        r##"<polyline class="clearance" points="{}" fill="none" stroke="#0a7d32" stroke-width="1.5"/>"##,
        pts.join(" ")
    );
    if let Some((j, c)) = clear.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)) {
        let s = samples[j].s;
        // The label goes left of the mark in the right third, so it stays inside the picture.
        let (dx, anchor) = if xs(s) > ml + (w - ml - mr) * 2.0 / 3.0 { (-6.0, "end") } else { (6.0, "start") };
        let _ = writeln!(
            out,
            r##"<circle class="min-clearance" cx="{:.2}" cy="{:.2}" r="4" fill="none" stroke="#c62828" stroke-width="2"/><text x="{:.2}" y="{:.2}" font-size="11" fill="#c62828" text-anchor="{anchor}">min {c:.3} m at s = {s:.2} m</text>"##,
            xs(s),
            y_c(*c),
            xs(s) + dx,
            (y_c(*c) - 6.0).max(top2 + 12.0)
        );
    }
    y_label(&mut out, "clearance (m)", top2 + panel / 2.0);
    for c in [cmax, 0.0] {
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{c:.2}</text>"#,
            ml - 6.0,
            y_c(c) + 4.0
        );
    }
    // The s axis, under both panels.
    for k in 0..=5 {
        let s = length * k as Real / 5.0;
        let _ = writeln!(
            out,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="middle">{s:.1}</text>"#,
            xs(s),
            top2 + panel + 16.0
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">arc length s (m) · {} · clearance of the footprint to obstacles, samples every ≤ 5 cm, capped at {CAP} m</text>"#,
        (ml + w - mr) / 2.0,
        top2 + panel + 36.0,
        if report.feasible { "certified feasible" } else { "NOT feasible" }
    );
    out.push_str("</svg>\n");
    out
}

/// An SVG convergence chart: best fitness per iteration for each run (log scale), with node
/// insertions (purple lines) and stagnation events (orange ticks) marked.
pub fn history_svg(history: &[(String, ConvergenceHistory)], title: &str) -> String {
    let (w, h, ml, mr, mt, mb) = (820.0, 420.0, 70.0, 20.0, 40.0, 60.0);
    let total: usize = history.iter().map(|(_, hst)| hst.records.len()).sum::<usize>().max(2);
    let vals: Vec<Real> = history
        .iter()
        .flat_map(|(_, hst)| hst.records.iter().map(|r| r.best))
        .filter(|v| *v > 0.0 && v.is_finite())
        .collect();
    let (lo, hi) = vals.iter().fold((Real::INFINITY, Real::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let (lo, hi) = if lo.is_finite() { (lo.log10(), (hi.log10()).max(lo.log10() + 1e-3)) } else { (0.0, 1.0) };
    let xs = |i: usize| ml + (w - ml - mr) * i as Real / (total - 1) as Real;
    let ys = |v: Real| mt + (h - mt - mb) * (1.0 - (v.max(1e-300).log10() - lo) / (hi - lo));
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
    let _ = writeln!(s, r#"<text x="{ml}" y="24" font-size="15">{}</text>"#, esc(title));
    let _ = writeln!(
        s,
        r##"<rect x="{ml}" y="{mt}" width="{}" height="{}" fill="none" stroke="#333"/>"##,
        w - ml - mr,
        h - mt - mb
    );
    for k in 0..=4 {
        let v = 10f64.powf(lo + (hi - lo) * k as Real / 4.0);
        let y = ys(v);
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{v:.3}</text>"#,
            ml - 6.0,
            y + 4.0
        );
    }
    let colors = ["#1f6feb", "#0a7d32", "#c62828", "#6b3fa0", "#b35900"];
    let mut offset = 0;
    let mut insertions = 0;
    for (k, (name, hst)) in history.iter().filter(|(_, h)| !h.records.is_empty()).enumerate() {
        let c = colors[k % colors.len()];
        let pts: Vec<String> =
            hst.records.iter().enumerate().map(|(i, r)| format!("{:.2},{:.2}", xs(offset + i), ys(r.best))).collect();
        let _ = writeln!(
            s,
            r#"<polyline class="best" data-run="{}" points="{}" fill="none" stroke="{c}" stroke-width="2"/>"#,
            esc(name),
            pts.join(" ")
        );
        for (i, r) in hst.records.iter().enumerate() {
            for e in &r.events {
                let x = xs(offset + i);
                match e {
                    Event::Insertion { dim } => {
                        // Stagger the labels: insertions often come a few iterations apart.
                        let label_y = mt + 14.0 + 13.0 * (insertions % 4) as Real;
                        insertions += 1;
                        let _ = writeln!(
                            s,
                            r##"<line class="insertion" x1="{x:.2}" x2="{x:.2}" y1="{mt}" y2="{}" stroke="#6b3fa0" stroke-dasharray="4 3"/><text x="{:.2}" y="{}" font-size="11" fill="#6b3fa0">m={}</text>"##,
                            h - mb,
                            x + 3.0,
                            label_y,
                            dim / 2
                        );
                    }
                    Event::Stagnation => {
                        let _ = writeln!(
                            s,
                            r##"<line class="stagnation" x1="{x:.2}" x2="{x:.2}" y1="{}" y2="{}" stroke="#e08a00" stroke-width="2"/>"##,
                            h - mb,
                            h - mb - 8.0
                        );
                    }
                    _ => {}
                }
            }
        }
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="12" fill="{c}">{}</text>"#,
            xs(offset) + 4.0,
            h - mb + 36.0 + 0.0 * k as Real,
            esc(name)
        );
        offset += hst.records.len();
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">iteration (runs one after another) · best fitness, log scale · purple: node insertion · orange: stagnation</text>"#,
        w / 2.0,
        h - 8.0
    );
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::PathCurve;
    use crate::world::Bounds;

    fn straight() -> (World, Robot, Certificate) {
        let bounds = Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) };
        let world = World::new(bounds, vec![]).unwrap();
        let robot = Robot::paper_point();
        let curve = PathCurve::new(
            &[Point::new(-5.0, 0.0), Point::new(5.0, 0.0)],
            Knots::Uniform,
            Interpolation::Pchip,
            Default::default(),
        )
        .unwrap();
        let cert = crate::certify::certify(&curve, &world, &robot, &Default::default());
        assert!(cert.feasible());
        (world, robot, cert)
    }

    /// "not feasible: " used to be printed with nothing after it when the bounds check was
    /// inconclusive (in_bounds false, no violation).
    #[test]
    fn every_infeasible_certificate_has_a_reason() {
        let (world, robot, cert) = straight();
        let limit = robot.max_curvature;
        assert_eq!(failure_message(&cert, limit, &world), "");
        use crate::certify::{Verdict, Why};
        let bounds =
            Certificate { bounds: Verdict::Unproven { why: Why::SubdivisionBudget { s: 0.0 } }, ..cert.clone() };
        assert!(failure_message(&bounds, limit, &world).contains("map bounds could not be proven"));
        let collision =
            Certificate { collision: Verdict::Unproven { why: Why::StepBudget { s: 0.0 } }, ..cert.clone() };
        assert!(failure_message(&collision, limit, &world).contains("collision-freedom could not be proven"));
        let curvature = Verdict::Unproven { why: Why::LooseBound { bound: 1.2 } };
        let bound_only = Certificate { curvature, max_curvature: 0.5, max_curvature_bound: 1.2, ..cert.clone() };
        let m = failure_message(&bound_only, Some(1.0), &world);
        assert!(m.contains("proven upper bound 1.2000 1/m is above the limit 1.0000"), "{m}");
    }

    /// Output samples keep the 5 cm spacing on short paths and are capped on long ones.
    #[test]
    fn output_samples_are_capped_on_long_paths() {
        let line = |l: Real| {
            PathCurve::new(
                &[Point::new(0.0, 0.0), Point::new(l, 0.0)],
                Knots::Uniform,
                Interpolation::Pchip,
                Default::default(),
            )
            .unwrap()
        };
        let short = output_samples(&line(30.0), SAMPLE_SPACING * 0.999);
        assert_eq!(short.len(), 602);
        assert!(short.windows(2).all(|w| w[1].s - w[0].s <= SAMPLE_SPACING));
        for l in [10_000.0, 2e6, 2e7] {
            let long = output_samples(&line(l), SAMPLE_SPACING * 0.999);
            assert!(long.len() <= MAX_SAMPLES && long.len() >= MAX_SAMPLES - 2, "{l}: {}", long.len());
            assert!((long.last().unwrap().s - l).abs() < 1e-6 * l);
        }
    }
}
