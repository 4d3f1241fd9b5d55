//! Output of plans that reverse and turn on the spot ([`crate::maneuver::ManeuverPlan`]): the
//! JSON report with its segments, CSV with `direction` and `segment` columns, `nav_msgs/Path`
//! with the body orientation on every pose, and GeoJSON with the direction of every vertex.
//!
//! The JSON report records each segment exactly (a smooth curve's nodes, knots, slope rule and
//! end poses; the search's arcs; a turn's pose and angle), so `check` rebuilds and certifies the
//! very curves that were planned ([`check_report`]). The sample formats are certified as the
//! directed poses they list ([`crate::maneuver::certify_directed`]).

use crate::certify::{certify, CertifyConfig};
use crate::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::maneuver::{turned_half, Capabilities, ManeuverPlan, ManeuverSample, PlannedSegment, SegmentCurve};
use crate::robot::Robot;
use crate::search::{prove_motion_clear, Arc, ArcPath, Gear, Motion, Pose2, SearchSummary};
use crate::world::World;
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
    let _ = writeln!(out, "header:\n  frame_id: {frame_id}\nposes:");
    for s in &report.samples {
        let (sin, cos) = (s.theta / 2.0).sin_cos();
        let _ = writeln!(
            out,
            "  - header: {{frame_id: {frame_id}}}\n    pose:\n      position: {{x: {:?}, y: {:?}, z: 0.0}}\n      orientation: {{x: 0.0, y: 0.0, z: {sin:?}, w: {cos:?}}}",
            s.x, s.y
        );
    }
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

/// The verdict of [`check_report`] on one segment.
#[derive(Debug, Clone, Serialize)]
pub struct SegmentVerdict {
    /// +1, −1 or 0.
    pub direction: i8,
    /// What was rebuilt and certified: `hermite-nodes`, `arcs` or `rotation`.
    pub certified: &'static str,
    /// Certified feasible.
    pub feasible: bool,
    /// Length, m.
    pub length: Real,
    /// Largest |κ|, 1/m.
    pub max_curvature: Real,
}

/// Rebuilds every segment of a report exactly and certifies it for `robot` (reverse runs with
/// the footprint turned half round, see [`crate::maneuver`]); also checks that consecutive
/// segments meet at one pose (a cusp or a turn), the first starts at the report's start and the
/// last ends at its goal (within 1e-6 m and 1e-6 rad). A segment that cannot be rebuilt, or a
/// gap, is reported as not feasible.
pub fn check_report(
    report: &ManeuverReport,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> Vec<SegmentVerdict> {
    let turned = Robot { footprint: turned_half(&robot.footprint), ..robot.clone() };
    let mut out = Vec::new();
    let mut at: Option<Pose2> = None;
    let start_pose = Pose2::new(report.start[0], report.start[1], report.start_heading.unwrap_or(Real::NAN));
    for seg in &report.segments {
        let (verdict, begin, end) = check_segment(seg, world, robot, &turned, config);
        let joins = match at {
            None => same_place(begin, start_pose, report.start_heading.is_some()),
            Some(prev) => same_place(begin, prev, true),
        };
        out.push(SegmentVerdict { feasible: verdict.feasible && joins, ..verdict });
        at = Some(end);
    }
    let goal_pose = Pose2::new(report.goal[0], report.goal[1], report.goal_heading.unwrap_or(Real::NAN));
    if let (Some(end), Some(last)) = (at, out.last_mut()) {
        last.feasible &= same_place(end, goal_pose, report.goal_heading.is_some());
    }
    out
}

fn same_place(a: Pose2, b: Pose2, heading: bool) -> bool {
    let turn = a.theta - b.theta;
    (a.x - b.x).hypot(a.y - b.y) <= 1e-6 && (!heading || (turn.sin().abs() <= 1e-6 && turn.cos() > 0.0))
}

/// The verdict on one segment and its body poses at both ends.
fn check_segment(
    seg: &SegmentReport,
    world: &World,
    robot: &Robot,
    turned: &Robot,
    config: &CertifyConfig,
) -> (SegmentVerdict, Pose2, Pose2) {
    let half = |d: i8| if d < 0 { std::f64::consts::PI } else { 0.0 };
    match seg {
        SegmentReport::Curve {
            direction,
            start,
            goal,
            start_heading,
            goal_heading,
            nodes,
            knots,
            interpolation,
            ..
        } => {
            let mut pts = vec![Point::new(start[0], start[1])];
            pts.extend(nodes.iter().map(|n| Point::new(n[0], n[1])));
            pts.push(Point::new(goal[0], goal[1]));
            let headings = EndHeadings { start: Some(*start_heading), goal: Some(*goal_heading) };
            let begin = Pose2::new(start[0], start[1], start_heading + half(*direction));
            let end = Pose2::new(goal[0], goal[1], goal_heading + half(*direction));
            let who = if *direction < 0 { turned } else { robot };
            let verdict = match PathCurve::new(&pts, *knots, *interpolation, headings) {
                Ok(curve) => {
                    let c = certify(&curve, world, who, config);
                    SegmentVerdict {
                        direction: *direction,
                        certified: "hermite-nodes",
                        feasible: c.feasible() && (*direction == 1 || *direction == -1),
                        length: c.length,
                        max_curvature: c.max_curvature,
                    }
                }
                Err(_) => SegmentVerdict {
                    direction: *direction,
                    certified: "hermite-nodes",
                    feasible: false,
                    length: 0.0,
                    max_curvature: Real::INFINITY,
                },
            };
            (verdict, begin, end)
        }
        SegmentReport::Arcs { direction, start, pieces, .. } => {
            let who = if *direction < 0 { turned } else { robot };
            let path = ArcPath { start: Pose2::new(start[0], start[1], start[2]), pieces: pieces.clone() };
            let limit = robot.max_curvature.unwrap_or(Real::INFINITY);
            let mut at = path.start;
            let clear = path.pieces.iter().all(|arc| {
                let m = Motion::Drive { arc: *arc, gear: Gear::Forward };
                let ok = arc.length >= 0.0
                    && arc.kappa.abs() <= limit
                    && prove_motion_clear(
                        world,
                        &who.footprint,
                        at,
                        &m,
                        config.contact_tolerance,
                        config.bounds_tolerance,
                    )
                    .is_some();
                at = m.end(at);
                ok
            });
            let end = path.end();
            let verdict = SegmentVerdict {
                direction: *direction,
                certified: "arcs",
                feasible: clear && (*direction == 1 || *direction == -1),
                length: path.length(),
                max_curvature: path.max_curvature(),
            };
            let begin = Pose2 { theta: path.start.theta + half(*direction), ..path.start };
            (verdict, begin, Pose2 { theta: end.theta + half(*direction), ..end })
        }
        SegmentReport::Rotation { at, angle, .. } => {
            let pose = Pose2::new(at[0], at[1], at[2]);
            let clear = angle.is_finite()
                && prove_motion_clear(
                    world,
                    &robot.footprint,
                    pose,
                    &Motion::Spin { angle: *angle },
                    config.contact_tolerance,
                    config.bounds_tolerance,
                )
                .is_some();
            let verdict = SegmentVerdict {
                direction: 0,
                certified: "rotation",
                feasible: clear,
                length: 0.0,
                max_curvature: 0.0,
            };
            (verdict, pose, Pose2 { theta: pose.theta + angle, ..pose })
        }
    }
}
