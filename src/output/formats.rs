//! Plan formats other than the JSON report: CSV samples, a ROS `nav_msgs/Path` in YAML and a
//! GeoJSON feature. Each is written from a [`PlanReport`], so every format carries the same
//! samples (at most [`super::SAMPLE_SPACING`] apart) and says whether they are feasible.
//!
//! | format | `--format` | what a sample carries | read back by `check` |
//! |---|---|---|---|
//! | [`samples_csv`] | `csv` | s, x, y, θ, κ, dκ/ds | yes (x, y) |
//! | [`nav_path_yaml`] | `nav-path` | x, y, quaternion of θ | yes (x, y) |
//! | [`geojson`] | `geojson` | x, y (θ, κ and dκ/ds in `properties`) | yes (x, y, endpoints) |
//!
//! ```
//! use slimepath::output::{samples_csv, PlanSample};
//!
//! let samples = [PlanSample { s: 0.0, x: 1.0, y: 2.0, theta: 0.5, kappa: 0.0, dkappa: 0.25 }];
//! assert_eq!(samples_csv(&samples), "s,x,y,theta,kappa,dkappa\n0,1,2,0.5,0,0.25\n");
//! ```

use super::report::{PlanReport, PlanSample};
use crate::geometry::Real;
use std::fmt::Write as _;

/// Samples as CSV with the header `s,x,y,theta,kappa,dkappa` (m, rad, 1/m, 1/m²). `dkappa`
/// came last, so the columns that were there before it kept their places.
pub fn samples_csv(samples: &[PlanSample]) -> String {
    let mut out = String::from("s,x,y,theta,kappa,dkappa\n");
    for s in samples {
        let _ = writeln!(out, "{},{},{},{},{},{}", s.s, s.x, s.y, s.theta, s.kappa, s.dkappa);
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
    write_nav_poses(&mut out, frame_id, report.samples.iter().map(|s| (s.x, s.y, s.theta)));
    out
}

/// Appends a `nav_msgs/Path` body to `out`: its `header` and one stamped pose per `(x, y, θ)`
/// (m, m, rad; θ as a quaternion about z), all in `frame_id`. A `frame_id` that is not a plain
/// ROS name is written as a double-quoted scalar with JSON escapes, which YAML reads back as the
/// same string. The forward and the segmented plans' files share it.
pub(crate) fn write_nav_poses(out: &mut String, frame_id: &str, poses: impl Iterator<Item = (Real, Real, Real)>) {
    let plain = frame_id.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '/')
        && frame_id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/');
    let frame_id =
        if plain { frame_id.to_string() } else { serde_json::to_string(frame_id).unwrap_or_else(|_| "\"map\"".into()) };
    let _ = writeln!(out, "header:\n  frame_id: {frame_id}\nposes:");
    for (x, y, theta) in poses {
        let (sin, cos) = (theta / 2.0).sin_cos();
        let _ = writeln!(
            out,
            // `{:?}` always writes a decimal point: rclpy rejects an integer for a float64 field.
            "  - header: {{frame_id: {frame_id}}}\n    pose:\n      position: {{x: {x:?}, y: {y:?}, z: 0.0}}\n      orientation: {{x: 0.0, y: 0.0, z: {sin:?}, w: {cos:?}}}"
        );
    }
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
            "max_sharpness_per_m2": report.max_sharpness,
            "sharpness_proof": report.sharpness_proof,
            "sharpness_limit_per_m2": report.sharpness_limit,
            "curvature_continuous": report.curvature_continuous,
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
            "curvature_rate_per_m2": report.samples.iter().map(|s| s.dkappa).collect::<Vec<_>>(),
        }
    })
}
