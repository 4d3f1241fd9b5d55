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

/// An obstacle's outline for drawing (a circle as a 48-gon), m.
fn obstacle_outline(shape: &crate::world::ObstacleShape) -> Vec<Point> {
    use crate::world::ObstacleShape;
    match shape {
        ObstacleShape::Circle { center, radius } => (0..48)
            .map(|i| {
                let a = i as Real * std::f64::consts::TAU / 48.0;
                Point::new(center[0] + radius * a.cos(), center[1] + radius * a.sin())
            })
            .collect(),
        ObstacleShape::Rectangle { center, size, angle } => {
            let (sn, cs) = angle.sin_cos();
            let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
            [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                .iter()
                .map(|&(x, y)| Point::new(center[0] + cs * x - sn * y, center[1] + sn * x + cs * y))
                .collect()
        }
        ObstacleShape::Polygon { vertices } => vertices.iter().map(|v| Point::new(v[0], v[1])).collect(),
    }
}

/// Pixels per metre and offsets of a picture of `world`, `width_px` wide (y up in the world).
struct Canvas {
    min: Point,
    max: Point,
    scale: Real,
    margin: Real,
}

impl Canvas {
    fn new(world: &World, width_px: Real) -> Self {
        let b = world.bounds();
        let mut scale = width_px / (b.max.x - b.min.x);
        if (b.max.y - b.min.y) * scale > 1e5 {
            scale = 1e5 / (b.max.y - b.min.y);
        }
        Canvas { min: b.min, max: b.max, scale, margin: 20.0 }
    }

    fn px(&self, p: Point) -> (Real, Real) {
        (self.margin + (p.x - self.min.x) * self.scale, self.margin + (self.max.y - p.y) * self.scale)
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

/// The plan as SVG: obstacles, the body's footprint about every metre, forward runs as solid
/// green lines, reverse runs dashed orange, turns on the spot as purple rings, and every cusp
/// as a red ring (`class="cusp"`), with the verdict, length, reverse length and cusps below.
pub fn maneuver_svg(world: &World, robot: &Robot, report: &ManeuverReport, title: &str) -> String {
    let f = Canvas::new(world, 800.0);
    let (w, h) =
        ((f.max.x - f.min.x) * f.scale + 2.0 * f.margin, (f.max.y - f.min.y) * f.scale + 2.0 * f.margin + 70.0);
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
        let pts = f.points(obstacle_outline(&o.shape));
        let _ = writeln!(
            s,
            r##"<polygon class="obstacle" id="obstacle-{i}" points="{pts}" fill="#9aa5b1" stroke="#52606d" stroke-width="1"/>"##
        );
    }
    let samples = &report.samples;
    if !robot.footprint.is_point() {
        let step = (samples.len() / 80).max(20).max(1);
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
                    r##"<polygon class="footprint" points="{pts}" fill="#4c9aff" fill-opacity="0.10" stroke="#1f6feb" stroke-width="0.6"/>"##
                );
            }
        }
    }
    let ok = report.feasible;
    let mut start = 0;
    while start < samples.len() {
        let seg = samples[start].segment;
        let end = samples[start..].iter().position(|p| p.segment != seg).map_or(samples.len(), |k| start + k);
        let run = &samples[start..end];
        let direction = run[0].direction;
        if direction == 0 {
            let (cx, cy) = f.px(Point::new(run[0].x, run[0].y));
            let _ = writeln!(
                s,
                r##"<circle class="rotation" cx="{cx:.2}" cy="{cy:.2}" r="9" fill="none" stroke="#6b3fa0" stroke-width="2.5"/>"##
            );
        } else {
            let (color, dash) = match (ok, direction) {
                (false, _) => ("#c62828", if direction < 0 { r#" stroke-dasharray="8 5""# } else { "" }),
                (true, 1) => ("#0a7d32", ""),
                _ => ("#e07b00", r#" stroke-dasharray="8 5""#),
            };
            let class = if direction < 0 { "reverse" } else { "forward" };
            let pts = f.points(run.iter().map(|p| Point::new(p.x, p.y)));
            let _ = writeln!(
                s,
                r#"<polyline class="{class}" id="segment-{seg}" points="{pts}" fill="none" stroke="{color}" stroke-width="2.5"{dash}/>"#
            );
        }
        start = end;
    }
    // Cusps: where the direction of travel flips between consecutive driven segments.
    let mut last: Option<(i8, Point)> = None;
    for w in samples.windows(2) {
        if w[0].segment != w[1].segment && w[0].direction != 0 {
            last = Some((w[0].direction, Point::new(w[0].x, w[0].y)));
        }
        if let Some((d, p)) = last {
            if w[1].direction != 0 && w[1].direction != d && w[0].segment != w[1].segment {
                let (cx, cy) = f.px(p);
                let _ = writeln!(
                    s,
                    r##"<circle class="cusp" cx="{cx:.2}" cy="{cy:.2}" r="6" fill="white" stroke="#c62828" stroke-width="2.5"/>"##
                );
                last = None;
            }
        }
    }
    for (id, p, fill) in [("start", report.start, "#0a7d32"), ("goal", report.goal, "#c62828")] {
        let (cx, cy) = f.px(Point::new(p[0], p[1]));
        let _ = writeln!(s, r#"<circle id="{id}" cx="{cx:.2}" cy="{cy:.2}" r="5" fill="{fill}"/>"#);
    }
    let status = if ok { "certified feasible" } else { "NOT feasible" };
    let title: String = title.chars().map(|c| if matches!(c, '<' | '>' | '&' | '"') { '_' } else { c }).collect();
    let lines = [
        format!("{title} (seed {})", report.seed),
        format!(
            "length {:.3} m, {:.3} m reversing · {} cusps · {:.2} rad turned on the spot · {status}",
            report.length, report.reverse_length, report.cusps, report.rotation
        ),
        "green: forward · dashed orange: reverse · red rings: cusps · purple rings: turns on the spot".to_string(),
    ];
    for (i, l) in lines.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="{:.1}" y="{:.1}" font-size="14">{l}</text>"#,
            f.margin,
            y1 + 22.0 + 19.0 * i as Real
        );
    }
    s.push_str("</svg>\n");
    s
}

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
/// [`crate::io::output::read_path`]).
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

fn direction_of(v: Real) -> Option<i8> {
    [(-1.0, -1), (0.0, 0), (1.0, 1)].iter().find(|(f, _)| *f == v).map(|(_, d)| *d)
}

fn csv_poses(
    text: &str,
    header: &[&str],
    invalid: &dyn Fn(&str, String) -> crate::Error,
) -> crate::Result<Vec<crate::maneuver::DirectedPose>> {
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(x), Some(y), Some(theta), Some(dir)) = (col("x"), col("y"), col("theta"), col("direction")) else {
        return Err(invalid("header", "a CSV with `direction` needs x, y and theta columns too".into()));
    };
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
        });
    }
    Ok(out)
}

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
        out.push(crate::maneuver::DirectedPose { x, y, theta, direction });
    }
    Ok(out)
}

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
            poses.push(crate::maneuver::DirectedPose { x, y, theta, direction: 1 });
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
