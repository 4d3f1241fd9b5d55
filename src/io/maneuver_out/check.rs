//! `check` of a maneuver report: every segment rebuilt from what the report records and
//! certified again, and the segments' ends checked to meet.
//!
//! A report records each segment exactly (see [`SegmentReport`]), so nothing is re-planned or
//! interpolated here: a smooth curve is rebuilt from its nodes, knots and slope rule with
//! [`PathCurve::new`] and certified with [`certify`]; the search's arcs are proven clear one
//! motion at a time with [`prove_motion_clear`]; a turn on the spot is proven clear over its
//! whole swept angle. A reverse run is certified with the footprint turned half round, because
//! a curve is written in the direction of travel and the body then faces the other way.

use super::{ManeuverReport, SegmentReport};
use crate::certify::{certify, CertifyConfig};
use crate::geometry::curve::{EndHeadings, PathCurve};
use crate::geometry::{Point, Real};
use crate::maneuver::turned_half;
use crate::robot::Robot;
use crate::search::{prove_motion_clear, ArcPath, Gear, Motion, Pose2};
use crate::world::World;
use serde::Serialize;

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
    let checker = Checker { world, robot, turned: &turned, config };
    let mut out = Vec::new();
    let mut at: Option<Pose2> = None;
    let start_pose = Pose2::new(report.start[0], report.start[1], report.start_heading.unwrap_or(Real::NAN));
    for seg in &report.segments {
        let (verdict, begin, end) = checker.segment(seg);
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

/// Whether two body poses are one: within 1e-6 m, and, when `heading` is asked for, facing the
/// same way within 1e-6 rad (compared through sine and cosine, so 0 and 2π are the same).
fn same_place(a: Pose2, b: Pose2, heading: bool) -> bool {
    let turn = a.theta - b.theta;
    (a.x - b.x).hypot(a.y - b.y) <= 1e-6 && (!heading || (turn.sin().abs() <= 1e-6 && turn.cos() > 0.0))
}

/// The body's heading less the heading of travel, rad: π on a reverse run (the body faces
/// against the motion), 0 otherwise.
fn half_turn(direction: i8) -> Real {
    if direction < 0 {
        std::f64::consts::PI
    } else {
        0.0
    }
}

/// A driven segment must say forward (+1) or reverse (−1); anything else is not feasible.
fn drives(direction: i8) -> bool {
    direction == 1 || direction == -1
}

/// What every segment is checked against: the world, the robot as it drives forward and turned
/// half round for reverse runs, and the certifier's settings.
struct Checker<'a> {
    world: &'a World,
    robot: &'a Robot,
    turned: &'a Robot,
    config: &'a CertifyConfig,
}

impl Checker<'_> {
    /// The robot whose footprint drives a run in `direction`: turned half round in reverse.
    fn body(&self, direction: i8) -> &Robot {
        if direction < 0 {
            self.turned
        } else {
            self.robot
        }
    }

    /// The verdict on one segment and its body poses at both ends.
    fn segment(&self, seg: &SegmentReport) -> (SegmentVerdict, Pose2, Pose2) {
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
                let curve = PathCurve::new(&pts, *knots, *interpolation, headings);
                let begin = Pose2::new(start[0], start[1], start_heading + half_turn(*direction));
                let end = Pose2::new(goal[0], goal[1], goal_heading + half_turn(*direction));
                (self.curve(*direction, curve.ok()), begin, end)
            }
            SegmentReport::Arcs { direction, start, pieces, .. } => {
                let path = ArcPath { start: Pose2::new(start[0], start[1], start[2]), pieces: pieces.clone() };
                let (begin, end, flip) = (path.start, path.end(), half_turn(*direction));
                let verdict = self.arcs(*direction, &path);
                (verdict, Pose2 { theta: begin.theta + flip, ..begin }, Pose2 { theta: end.theta + flip, ..end })
            }
            SegmentReport::Rotation { at, angle, .. } => {
                let pose = Pose2::new(at[0], at[1], at[2]);
                (self.rotation(pose, *angle), pose, Pose2 { theta: pose.theta + angle, ..pose })
            }
        }
    }

    /// A smooth curve's verdict: certified on the continuous curve, or not feasible (length 0,
    /// κ infinite) when the recorded nodes do not make a curve.
    fn curve(&self, direction: i8, curve: Option<PathCurve>) -> SegmentVerdict {
        let Some(curve) = curve else {
            return SegmentVerdict {
                direction,
                certified: "hermite-nodes",
                feasible: false,
                length: 0.0,
                max_curvature: Real::INFINITY,
            };
        };
        let c = certify(&curve, self.world, self.body(direction), self.config);
        SegmentVerdict {
            direction,
            certified: "hermite-nodes",
            feasible: c.feasible() && drives(direction),
            length: c.length,
            max_curvature: c.max_curvature,
        }
    }

    /// The search's arcs and lines: each piece must have a length that is not negative, a
    /// curvature within the robot's limit, and a footprint proven clear along it (the first
    /// piece that fails ends the check).
    fn arcs(&self, direction: i8, path: &ArcPath) -> SegmentVerdict {
        let who = self.body(direction);
        let limit = self.robot.max_curvature.unwrap_or(Real::INFINITY);
        let (contact, bounds) = (self.config.contact_tolerance, self.config.bounds_tolerance);
        let mut at = path.start;
        let clear = path.pieces.iter().all(|arc| {
            // In the travel frame every piece drives forward; the turned footprint makes it reverse.
            let m = Motion::Drive { arc: *arc, gear: Gear::Forward };
            let ok = arc.length >= 0.0
                && arc.max_abs_kappa() <= limit
                && prove_motion_clear(self.world, &who.footprint, at, &m, contact, bounds).is_some();
            at = m.end(at);
            ok
        });
        SegmentVerdict {
            direction,
            certified: "arcs",
            feasible: clear && drives(direction),
            length: path.length(),
            max_curvature: path.max_curvature(),
        }
    }

    /// A turn on the spot at `pose` by `angle` (rad): proven clear over the whole swept angle.
    fn rotation(&self, pose: Pose2, angle: Real) -> SegmentVerdict {
        let (contact, bounds) = (self.config.contact_tolerance, self.config.bounds_tolerance);
        let spin = Motion::Spin { angle };
        let clear = angle.is_finite()
            && prove_motion_clear(self.world, &self.robot.footprint, pose, &spin, contact, bounds).is_some();
        SegmentVerdict { direction: 0, certified: "rotation", feasible: clear, length: 0.0, max_curvature: 0.0 }
    }
}
