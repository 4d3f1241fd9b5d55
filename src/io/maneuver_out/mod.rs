//! Output of plans that reverse and turn on the spot ([`crate::maneuver::ManeuverPlan`]): the
//! JSON report with its segments, CSV with `direction` and `segment` columns, `nav_msgs/Path`
//! with the body orientation on every pose, and GeoJSON with the direction of every vertex.
//!
//! The JSON report records each segment exactly (a smooth curve's nodes, knots, slope rule and
//! end poses; the search's arcs; a turn's pose and angle), so `check` rebuilds and certifies the
//! very curves that were planned ([`check_report`]). The sample formats are certified as the
//! directed poses they list ([`crate::maneuver::certify_directed`]).

mod check;
mod read;
mod svg;

pub use check::{check_report, SegmentVerdict};
pub use read::{read_directed, DirectedFile};
pub use svg::maneuver_svg;

use crate::geometry::curve::{Interpolation, Knots};
use crate::geometry::Real;
use crate::maneuver::{Capabilities, ManeuverPlan, ManeuverSample, PlannedSegment, SegmentCurve};
use crate::search::{Arc, SearchSummary};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// One segment of a [`ManeuverReport`], enough to rebuild it exactly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum SegmentReport {
    /// A smooth curve through `start`, `nodes` and `goal` in the run's travel frame (poses face
    /// the direction of travel; for `direction` −1 the body faces the other way).
    Curve {
        /// +1 forward, −1 reverse.
        direction: i8,
        /// Certified.
        feasible: bool,
        /// Length, m.
        length: Real,
        /// Largest |κ|, 1/m.
        max_curvature: Real,
        /// Start position, m.
        start: [Real; 2],
        /// Goal position, m.
        goal: [Real; 2],
        /// Travel heading at the start, rad.
        start_heading: Real,
        /// Travel heading at the goal, rad.
        goal_heading: Real,
        /// Inner nodes, m.
        nodes: Vec<[Real; 2]>,
        /// Knot spacing.
        knots: Knots,
        /// Slope rule.
        interpolation: Interpolation,
    },
    /// The search's own arcs and lines, from `start` (travel frame).
    Arcs {
        /// +1 forward, −1 reverse.
        direction: i8,
        /// Certified.
        feasible: bool,
        /// Length, m.
        length: Real,
        /// Start pose in the travel frame: x, y (m), heading (rad).
        start: [Real; 3],
        /// Pieces: curvature (1/m) and length (m).
        pieces: Vec<Arc>,
    },
    /// A turn on the spot.
    Rotation {
        /// Certified.
        feasible: bool,
        /// Body pose before the turn: x, y (m), heading (rad).
        at: [Real; 3],
        /// Signed angle, rad.
        angle: Real,
    },
}

/// The `--out FILE.json` document of a plan with cusps or turns on the spot.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ManeuverReport {
    /// Every segment certified.
    pub feasible: bool,
    /// Length driven, m.
    pub length: Real,
    /// Length driven in reverse, m.
    pub reverse_length: Real,
    /// Changes of gear (Bench-MR's `cusps`).
    pub cusps: usize,
    /// Angle turned on the spot, rad.
    pub rotation: Real,
    /// 1/m.
    pub curvature_limit: Option<Real>,
    /// What the robot was allowed.
    pub capabilities: Capabilities,
    /// Method name.
    pub method: String,
    /// Seed.
    pub seed: u64,
    /// Wall time, s.
    pub planning_time_s: Real,
    /// The map file.
    pub map: String,
    /// The robot file.
    pub robot: String,
    /// slimepath version.
    pub version: String,
    /// Footprint padding, m.
    pub padding: Real,
    /// Start position, m.
    pub start: [Real; 2],
    /// Goal position, m.
    pub goal: [Real; 2],
    /// Fixed start body heading, rad.
    pub start_heading: Option<Real>,
    /// Fixed goal body heading, rad.
    pub goal_heading: Option<Real>,
    /// What the search did.
    pub route_search: SearchSummary,
    /// The segments, in driving order.
    pub segments: Vec<SegmentReport>,
    /// Body poses, at most 5 cm apart while driving, with `direction` and `segment`.
    pub samples: Vec<ManeuverSample>,
}

/// Output sample spacing, m (as for forward plans).
const SPACING: Real = 0.05 * 0.999;

impl ManeuverReport {
    /// The report of `plan`; `start`/`goal` are the task's positions and fixed body headings.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        plan: &ManeuverPlan,
        capabilities: Capabilities,
        curvature_limit: Option<Real>,
        seed: u64,
        map: &Path,
        robot: &Path,
        padding: Real,
        endpoints: &crate::task::Endpoints,
    ) -> Self {
        ManeuverReport {
            feasible: plan.feasible(),
            length: plan.length(),
            reverse_length: plan.reverse_length(),
            cusps: plan.cusps(),
            rotation: plan.spin_angle(),
            curvature_limit,
            capabilities,
            method: "slimepath-maneuvers".into(),
            seed,
            planning_time_s: plan.planning_time.as_secs_f64(),
            map: map.display().to_string(),
            robot: robot.display().to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            padding,
            start: [endpoints.start.x, endpoints.start.y],
            goal: [endpoints.goal.x, endpoints.goal.y],
            start_heading: endpoints.headings.start,
            goal_heading: endpoints.headings.goal,
            route_search: plan.route_search.clone(),
            segments: plan.segments.iter().map(segment_report).collect(),
            samples: plan.samples(SPACING),
        }
    }
}

fn segment_report(seg: &PlannedSegment) -> SegmentReport {
    let direction = seg.direction();
    match seg {
        PlannedSegment::Drive { curve: SegmentCurve::Smooth(plan), .. } => SegmentReport::Curve {
            direction,
            feasible: plan.feasible(),
            length: plan.certificate.length,
            max_curvature: plan.certificate.max_curvature,
            start: [plan.endpoints.start.x, plan.endpoints.start.y],
            goal: [plan.endpoints.goal.x, plan.endpoints.goal.y],
            start_heading: plan.endpoints.headings.start.unwrap_or(0.0),
            goal_heading: plan.endpoints.headings.goal.unwrap_or(0.0),
            nodes: plan.nodes.iter().map(|p| [p.x, p.y]).collect(),
            knots: plan.knots,
            interpolation: plan.interpolation,
        },
        PlannedSegment::Drive { curve: SegmentCurve::Arcs { path, clear }, .. } => SegmentReport::Arcs {
            direction,
            feasible: *clear,
            length: path.length(),
            start: [path.start.x, path.start.y, path.start.theta],
            pieces: path.pieces.clone(),
        },
        PlannedSegment::Spin { at, angle, clear } => {
            SegmentReport::Rotation { feasible: *clear, at: [at.x, at.y, at.theta], angle: *angle }
        }
    }
}

/// Samples as CSV: `s,x,y,theta,kappa,direction,segment` (m, rad, 1/m; `theta` the body
/// heading, `direction` +1 forward, −1 reverse, 0 turning on the spot).
pub fn maneuver_csv(samples: &[ManeuverSample]) -> String {
    let mut out = String::from("s,x,y,theta,kappa,direction,segment\n");
    for s in samples {
        let _ = writeln!(out, "{},{},{},{},{},{},{}", s.s, s.x, s.y, s.theta, s.kappa, s.direction, s.segment);
    }
    out
}

/// The plan as a `nav_msgs/Path` (see [`crate::io::output::nav_path_yaml`]), every pose
/// carrying the *body* orientation: reversing poses face against the direction of travel, as
/// Nav2's controllers expect from a Smac plan that reverses.
pub fn maneuver_nav_path_yaml(report: &ManeuverReport, frame_id: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# slimepath {}: feasible {}, length {:.3} m ({:.3} m reversing), {} cusps, {:.3} rad turned on the spot",
        report.version, report.feasible, report.length, report.reverse_length, report.cusps, report.rotation
    );
    crate::io::output::formats::write_nav_poses(&mut out, frame_id, report.samples.iter().map(|s| (s.x, s.y, s.theta)));
    out
}

/// The plan as a GeoJSON `Feature` (map-frame metres, see [`crate::io::output::geojson`]) whose
/// properties carry the verdict and, per vertex, the body heading, the direction and the
/// segment.
pub fn maneuver_geojson(report: &ManeuverReport) -> serde_json::Value {
    let coordinates: Vec<[Real; 2]> = report.samples.iter().map(|s| [s.x, s.y]).collect();
    serde_json::json!({
        "type": "Feature",
        "geometry": {"type": "LineString", "coordinates": coordinates},
        "properties": {
            "feasible": report.feasible,
            "length_m": report.length,
            "reverse_length_m": report.reverse_length,
            "cusps": report.cusps,
            "rotation_rad": report.rotation,
            "curvature_limit_per_m": report.curvature_limit,
            "padding_m": report.padding,
            "start": report.start,
            "goal": report.goal,
            "start_heading_rad": report.start_heading,
            "goal_heading_rad": report.goal_heading,
            "map": report.map,
            "robot": report.robot,
            "heading_rad": report.samples.iter().map(|s| s.theta).collect::<Vec<_>>(),
            "curvature_per_m": report.samples.iter().map(|s| s.kappa).collect::<Vec<_>>(),
            "direction": report.samples.iter().map(|s| s.direction).collect::<Vec<_>>(),
            "segment": report.samples.iter().map(|s| s.segment).collect::<Vec<_>>(),
        }
    })
}
