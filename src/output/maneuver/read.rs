//! Reading a path file that records directions of travel, for `check`: a maneuver report
//! ([`super::ManeuverReport`], rebuilt exactly), or a CSV, GeoJSON or `nav_msgs/Path` whose
//! poses carry or imply a direction.
//!
//! A file that records no reversing or turning on the spot is left to the ordinary forward
//! reader ([`crate::output::read_path`]), which also reports malformed JSON and YAML with
//! their line and column: this reader only claims the files it understands.

use super::ManeuverReport;
use crate::geometry::Real;
use serde::Deserialize;
use std::path::Path;

/// A path file that records directions of travel: what `check` certifies segment by segment.
#[derive(Debug, Clone)]
pub enum DirectedFile {
    /// A [`ManeuverReport`] JSON: its segments are rebuilt exactly ([`check_report`]).
    Report(Box<ManeuverReport>),
    /// Poses with directions (CSV `direction` column, GeoJSON `direction` property, or a
    /// `nav_msgs/Path` whose orientations face against the motion somewhere), certified by
    /// [`crate::maneuver::certify_directed`].
    Poses(Vec<crate::maneuver::DirectedPose>),
}

/// Reads `text` (the contents of `path`) as a directed path file, or `None` when it records no
/// reversing or turning on the spot (then it is an ordinary forward path file, read by
/// [`crate::output::read_path`]).
///
/// # Errors
/// [`crate::Error::Invalid`] naming the file and the row, pose or field when a direction is
/// not −1, 0 or 1, a number does not parse, or the report's JSON is malformed.
pub fn read_directed(path: &Path, text: &str) -> crate::Result<Option<DirectedFile>> {
    let invalid = |item: &str, message: String| crate::Error::Invalid {
        path: path.to_path_buf(),
        location: None,
        item: item.to_string(),
        message,
    };
    let trimmed = text.trim_start();
    if trimmed.starts_with('{') {
        let value: serde_json::Value = match serde_json::from_str(text) {
            Ok(v) => v,
            Err(_) => return Ok(None), // the ordinary reader reports JSON errors with line:column
        };
        if value.get("segments").is_some() {
            let report: ManeuverReport = serde_json::from_value(value)
                .map_err(|e| invalid("segments", format!("not a slimepath maneuver report: {e}")))?;
            return Ok(Some(DirectedFile::Report(Box::new(report))));
        }
        if let Some(props) = value.get("properties").filter(|p| p.get("direction").is_some()) {
            return geojson_poses(&value, props, &invalid).map(|p| Some(DirectedFile::Poses(p)));
        }
        return Ok(None);
    }
    let first = text.lines().find(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#')).unwrap_or("");
    if first.contains(',') {
        let header: Vec<&str> = first.split(',').map(str::trim).collect();
        if !header.contains(&"direction") {
            return Ok(None);
        }
        return csv_poses(text, &header, &invalid).map(|p| Some(DirectedFile::Poses(p)));
    }
    nav_path_poses(text, &invalid)
}

/// A direction written as a number: exactly −1, 0 or 1 (a CSV cell or a JSON number), else
/// `None`. Anything in between is refused rather than rounded: a file that says 0.5 is wrong.
fn direction_of(v: Real) -> Option<i8> {
    [(-1.0, -1), (0.0, 0), (1.0, 1)].iter().find(|(f, _)| *f == v).map(|(_, d)| *d)
}

/// The poses of a CSV with a `direction` column, found by name in `header` (the column order
/// is free; `x`, `y` and `theta` must be there too; `kappa`, when there, is read too, so runs on
/// arcs and clothoid pieces are read back as those pieces). Blank lines and `#` comments are skipped;
/// every cell must be a finite number, and a bad one is named by its row (1-based, the header
/// being row 1) and column.
fn csv_poses(
    text: &str,
    header: &[&str],
    invalid: &dyn Fn(&str, String) -> crate::Error,
) -> crate::Result<Vec<crate::maneuver::DirectedPose>> {
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(x), Some(y), Some(theta), Some(dir)) = (col("x"), col("y"), col("theta"), col("direction")) else {
        return Err(invalid("header", "a CSV with `direction` needs x, y and theta columns too".into()));
    };
    let kappa = col("kappa");
    let mut out = Vec::new();
    for (row, line) in text.lines().enumerate().skip(1) {
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let num = |i: usize, name: &str| -> crate::Result<Real> {
            let cell = cells.get(i).copied().unwrap_or("");
            cell.parse::<Real>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| invalid(&format!("row {} {name}", row + 1), format!("not a finite number: {cell:?}")))
        };
        let d = num(dir, "direction")?;
        let direction = direction_of(d)
            .ok_or_else(|| invalid(&format!("row {} direction", row + 1), format!("{d} is not -1, 0 or 1")))?;
        out.push(crate::maneuver::DirectedPose {
            x: num(x, "x")?,
            y: num(y, "y")?,
            theta: num(theta, "theta")?,
            direction,
            kappa: kappa.map(|k| num(k, "kappa")).transpose()?,
        });
    }
    Ok(out)
}

/// The poses of a GeoJSON `Feature` whose properties carry `heading_rad` and `direction` per
/// vertex of its `LineString`, as [`super::maneuver_geojson`] writes them, and, when there,
/// `curvature_per_m`; the arrays must be the same length.
fn geojson_poses(
    value: &serde_json::Value,
    props: &serde_json::Value,
    invalid: &dyn Fn(&str, String) -> crate::Error,
) -> crate::Result<Vec<crate::maneuver::DirectedPose>> {
    let array = |v: Option<&serde_json::Value>, name: &str| -> crate::Result<Vec<serde_json::Value>> {
        v.and_then(|v| v.as_array()).cloned().ok_or_else(|| invalid(name, "missing or not an array".into()))
    };
    let coords = array(value.pointer("/geometry/coordinates"), "geometry.coordinates")?;
    let headings = array(props.get("heading_rad"), "properties.heading_rad")?;
    let dirs = array(props.get("direction"), "properties.direction")?;
    if headings.len() != coords.len() || dirs.len() != coords.len() {
        return Err(invalid(
            "properties.direction",
            format!("{} coordinates, {} headings and {} directions differ", coords.len(), headings.len(), dirs.len()),
        ));
    }
    let curvatures = match props.get("curvature_per_m") {
        None => None,
        Some(v) => {
            let k = array(Some(v), "properties.curvature_per_m")?;
            if k.len() != coords.len() {
                let why = format!("{} coordinates and {} curvatures differ", coords.len(), k.len());
                return Err(invalid("properties.curvature_per_m", why));
            }
            Some(k)
        }
    };
    let mut out = Vec::with_capacity(coords.len());
    for (i, ((c, h), d)) in coords.iter().zip(&headings).zip(&dirs).enumerate() {
        let xy = c.as_array().filter(|a| a.len() >= 2).and_then(|a| Some((a[0].as_f64()?, a[1].as_f64()?)));
        let (Some((x, y)), Some(theta)) = (xy, h.as_f64()) else {
            return Err(invalid(&format!("vertex {i}"), "coordinates and heading must be numbers".into()));
        };
        let direction = d
            .as_f64()
            .and_then(direction_of)
            .ok_or_else(|| invalid(&format!("properties.direction[{i}]"), format!("{d} is not -1, 0 or 1")))?;
        let kappa = match &curvatures {
            None => None,
            Some(k) => Some(k[i].as_f64().filter(|v| v.is_finite()).ok_or_else(|| {
                invalid(&format!("properties.curvature_per_m[{i}]"), format!("{} is not a finite number", k[i]))
            })?),
        };
        out.push(crate::maneuver::DirectedPose { x, y, theta, direction, kappa });
    }
    Ok(out)
}

/// The parts of a `nav_msgs/Path` YAML that carry a pose: each stamped pose's position and
/// the yaw part (z, w) of its orientation quaternion; everything else is ignored.
#[derive(Deserialize)]
struct NavPath {
    poses: Vec<NavPoseStamped>,
}

#[derive(Deserialize)]
struct NavPoseStamped {
    pose: NavPose,
}

#[derive(Deserialize)]
struct NavPose {
    position: NavPoint,
    orientation: NavQuaternion,
}

#[derive(Deserialize)]
struct NavPoint {
    x: Real,
    y: Real,
}

#[derive(Deserialize)]
struct NavQuaternion {
    z: Real,
    w: Real,
}

/// A `nav_msgs/Path` read for its orientations: a step whose motion points against the body
/// heading (negative dot product) is reversing, a step that turns without moving is a turn on
/// the spot. `None` when every step drives forward (or the YAML is not a Path: the ordinary
/// reader then reports what is wrong).
fn nav_path_poses(text: &str, invalid: &dyn Fn(&str, String) -> crate::Error) -> crate::Result<Option<DirectedFile>> {
    let Ok(path) = serde_saphyr::from_str::<NavPath>(text) else { return Ok(None) };
    let mut poses: Vec<crate::maneuver::DirectedPose> = Vec::with_capacity(path.poses.len());
    for (i, p) in path.poses.iter().enumerate() {
        let (x, y) = (p.pose.position.x, p.pose.position.y);
        let theta = 2.0 * p.pose.orientation.z.atan2(p.pose.orientation.w);
        if ![x, y, theta].iter().all(|v| v.is_finite()) {
            return Err(invalid(&format!("poses[{i}]"), "position and orientation must be finite".into()));
        }
        // A pose repeated (as plan samples repeat each cusp, to rounding) adds nothing.
        let repeat = poses.last().is_some_and(|q: &crate::maneuver::DirectedPose| {
            (q.x - x).hypot(q.y - y) <= 1e-9 && (q.theta - theta).sin().abs() <= 1e-9 && (q.theta - theta).cos() > 0.0
        });
        if !repeat {
            // A nav_msgs/Path carries no curvature.
            poses.push(crate::maneuver::DirectedPose { x, y, theta, direction: 1, kappa: None });
        }
    }
    // Each pose takes the direction of the step that leaves it (the last, of the step into it).
    let n = poses.len();
    for i in 0..n.saturating_sub(1) {
        let (a, b) = (poses[i], poses[i + 1]);
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        poses[i].direction = if dx.hypot(dy) <= 1e-9 {
            0
        } else if dx * a.theta.cos() + dy * a.theta.sin() < 0.0 {
            -1
        } else {
            1
        };
    }
    if n >= 2 {
        poses[n - 1].direction = poses[n - 2].direction;
    }
    // A pose where the direction changes belongs to both runs: repeat it, as plan samples do.
    let mut out: Vec<crate::maneuver::DirectedPose> = Vec::with_capacity(n + 8);
    for (i, p) in poses.iter().enumerate() {
        if i > 0 && poses[i - 1].direction != p.direction {
            out.push(crate::maneuver::DirectedPose { direction: poses[i - 1].direction, ..*p });
        }
        out.push(*p);
    }
    Ok(out.iter().any(|p| p.direction != 1).then_some(DirectedFile::Poses(out)))
}
