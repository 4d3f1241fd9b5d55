//! `check` of a maneuver report's segments: every segment rebuilt from what the report records
//! and certified again, and the segments' ends checked to meet. Beside [`super::certify_directed`],
//! which certifies the directed poses of the sample formats; the report itself is written and
//! read by [`crate::output::maneuver`], which calls [`check_segments`] from `check_report`.
//!
//! A report records each segment exactly (see [`SegmentReport`]), so nothing is re-planned or
//! interpolated here: a smooth curve is rebuilt from its nodes, knots and slope rule with
//! [`PathCurve::new`] and certified with [`certify`]; the search's arcs are proven clear one
//! motion at a time with [`prove_motion_clear`]; a turn on the spot is proven clear over its
//! whole swept angle. A reverse run is certified with the footprint turned half round, because
//! a curve is written in the direction of travel and the body then faces the other way.
//!
//! For a robot with a sharpness limit σ_max, every run must also keep |dκ/ds| ≤ σ_max with no
//! curvature jump: exact on the search's arcs, lines and clothoid pieces
//! ([`first_sharpness_violation`], which names the piece, the place and the amount), and not
//! proven on a smooth curve (so such a run is not certified for that robot, as the planner does
//! not offer one). At a stop, a cusp or a turn on the spot, κ may change.

use crate::certify::{certify, failure_message, CertifyConfig};
use crate::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::maneuver::{
    arc_run_sharpness, first_sharpness_violation, jump_tolerance, smooth_run_sharpness, turned_half, SharpnessProof,
    SharpnessViolation,
};
use crate::robot::Robot;
use crate::search::{prove_motion_clear, Arc, ArcPath, Gear, Motion, Pose2};
use crate::task::Endpoints;
use crate::world::World;
use serde::{Deserialize, Serialize};

/// One segment as a maneuver report records it (`segments` of
/// [`crate::output::maneuver::ManeuverReport`]), enough to rebuild it exactly: what
/// [`check_segments`] certifies.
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

/// The verdict of [`check_segments`] on one segment.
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
    /// Arc length driven before the segment, m.
    pub s: Real,
    /// Proven largest |dκ/ds|, 1/m²: exact on arcs, lines and clothoid pieces with no
    /// curvature jump, 0 for a rotation, `null` otherwise (see `sharpness_proof`).
    pub max_sharpness: Option<Real>,
    /// `exact`, `bound` (a smooth curve's proven bound, for a robot with a sharpness limit),
    /// `curvature-jump` or `unproven` (a smooth curve of a robot without one).
    pub sharpness_proof: SharpnessProof,
    /// For a robot with a sharpness limit, where the segment first breaks it: the piece, the
    /// arc length from the start of the plan (m) and the amount.
    pub sharpness_violation: Option<SharpnessViolation>,
    /// Why the segment is not feasible, in a sentence naming the segment (and the piece, the
    /// place and the amount where there is one); `null` when it is feasible.
    pub failure: Option<String>,
}

impl SegmentVerdict {
    /// A verdict with nothing proven yet about the sharpness (filled in by the checks).
    fn new(direction: i8, certified: &'static str, feasible: bool, length: Real, max_curvature: Real) -> Self {
        SegmentVerdict {
            direction,
            certified,
            feasible,
            length,
            max_curvature,
            s: 0.0,
            max_sharpness: None,
            sharpness_proof: SharpnessProof::Unproven,
            sharpness_violation: None,
            failure: None,
        }
    }
}

/// Rebuilds every segment exactly and certifies it for `robot` (reverse runs with the footprint
/// turned half round, see [`crate::maneuver`]); also checks that consecutive segments meet at
/// one pose (a cusp or a turn), the first starts at `ends.start` and the last ends at
/// `ends.goal`, with their fixed body headings if any (within 1e-6 m and 1e-6 rad). A segment
/// that cannot be rebuilt, or a gap, is reported as not feasible.
pub fn check_segments(
    segments: &[SegmentReport],
    ends: &Endpoints,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> Vec<SegmentVerdict> {
    let turned = Robot { footprint: turned_half(&robot.footprint), ..robot.clone() };
    let checker = Checker { world, robot, turned: &turned, config };
    let mut out = Vec::new();
    let mut at: Option<Pose2> = None;
    let mut s = 0.0;
    let (start_heading, goal_heading) = (ends.headings.start, ends.headings.goal);
    let start_pose = Pose2::new(ends.start.x, ends.start.y, start_heading.unwrap_or(Real::NAN));
    for (i, seg) in segments.iter().enumerate() {
        let (mut verdict, mut reasons, begin, end) = checker.segment(seg);
        let joins = match at {
            None => same_place(begin, start_pose, start_heading.is_some()),
            Some(prev) => same_place(begin, prev, true),
        };
        if !joins {
            reasons.push(match at {
                None => "it does not start at the plan's start pose".to_string(),
                Some(_) => "it does not start where the segment before it ends".to_string(),
            });
        }
        verdict.feasible &= joins;
        verdict.s = s;
        verdict.sharpness_violation = verdict.sharpness_violation.map(|v| v.shifted(s));
        if let (Some(v), Some(sigma)) = (verdict.sharpness_violation, robot.max_sharpness) {
            reasons.insert(0, v.describe(sigma));
        }
        s += verdict.length;
        out.push((i, verdict, reasons));
        at = Some(end);
    }
    let goal_pose = Pose2::new(ends.goal.x, ends.goal.y, goal_heading.unwrap_or(Real::NAN));
    if let (Some(end), Some((_, last, reasons))) = (at, out.last_mut()) {
        if !same_place(end, goal_pose, goal_heading.is_some()) {
            last.feasible = false;
            reasons.push("it does not end at the plan's goal pose".into());
        }
    }
    out.into_iter()
        .map(|(i, mut verdict, reasons)| {
            if !verdict.feasible {
                let why = if reasons.is_empty() { "it is not certified".to_string() } else { reasons.join("; ") };
                verdict.failure = Some(format!("segment {i} ({}): {why}", verdict.certified));
            }
            verdict
        })
        .collect()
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

    /// The verdict on one segment, why it fails (sentences, without the sharpness violation,
    /// which the caller places), and its body poses at both ends.
    fn segment(&self, seg: &SegmentReport) -> (SegmentVerdict, Vec<String>, Pose2, Pose2) {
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
                let (verdict, reasons) = self.curve(*direction, curve.ok());
                (verdict, reasons, begin, end)
            }
            SegmentReport::Arcs { direction, start, pieces, .. } => {
                let path = ArcPath { start: Pose2::new(start[0], start[1], start[2]), pieces: pieces.clone() };
                let (begin, end, flip) = (path.start, path.end(), half_turn(*direction));
                let (verdict, reasons) = self.arcs(*direction, &path);
                (
                    verdict,
                    reasons,
                    Pose2 { theta: begin.theta + flip, ..begin },
                    Pose2 { theta: end.theta + flip, ..end },
                )
            }
            SegmentReport::Rotation { at, angle, .. } => {
                let pose = Pose2::new(at[0], at[1], at[2]);
                let (verdict, reasons) = self.rotation(pose, *angle);
                (verdict, reasons, pose, Pose2 { theta: pose.theta + angle, ..pose })
            }
        }
    }

    /// A smooth curve's verdict: certified on the continuous curve, or not feasible (length 0,
    /// κ infinite) when the recorded nodes do not make a curve. For a robot with a sharpness
    /// limit the certificate also proves |dκ/ds| ≤ σ_max (Bernstein bounds, no κ jump at a
    /// knot), the same proof `plan` kept the curve by.
    fn curve(&self, direction: i8, curve: Option<PathCurve>) -> (SegmentVerdict, Vec<String>) {
        let Some(curve) = curve else {
            let verdict = SegmentVerdict::new(direction, "hermite-nodes", false, 0.0, Real::INFINITY);
            return (verdict, vec!["its nodes do not make a curve".into()]);
        };
        let c = certify(&curve, self.world, self.body(direction), self.config);
        let mut reasons = Vec::new();
        if !c.feasible() {
            let limit = self.robot.max_curvature;
            reasons.push(failure_message(&c, limit, self.world));
        }
        let feasible = c.feasible() && drives(direction);
        // What the report writer says of the same curve: the certificate's bound, or the jump.
        let tolerance = jump_tolerance(self.robot.max_curvature);
        let sharpness = smooth_run_sharpness(&curve, &[], tolerance, c.max_sharpness_bound);
        let verdict = SegmentVerdict {
            max_sharpness: sharpness.max_sharpness,
            sharpness_proof: sharpness.proof,
            ..SegmentVerdict::new(direction, "hermite-nodes", feasible, c.length, c.max_curvature)
        };
        (verdict, reasons)
    }

    /// The search's arcs, lines and clothoid pieces: each piece must have a length that is not
    /// negative, a curvature within the robot's limit, and a footprint proven clear along it
    /// (the first piece that fails ends the check); for a robot with a sharpness limit, every
    /// piece's |dκ/ds| must be within it and κ continuous between pieces.
    fn arcs(&self, direction: i8, path: &ArcPath) -> (SegmentVerdict, Vec<String>) {
        let who = self.body(direction);
        let limit = self.robot.max_curvature.unwrap_or(Real::INFINITY);
        let (contact, bounds) = (self.config.contact_tolerance, self.config.bounds_tolerance);
        let mut at = path.start;
        let mut reasons = Vec::new();
        let mut s = 0.0;
        for (k, arc) in path.pieces.iter().enumerate() {
            // In the travel frame every piece drives forward; the turned footprint makes it reverse.
            let m = Motion::Drive { arc: *arc, gear: Gear::Forward };
            if !(arc.length >= 0.0) {
                reasons.push(format!("piece {k} at s = {s:.3} m has a negative length {}", arc.length));
            } else if !(arc.max_abs_kappa() <= limit) {
                reasons.push(format!(
                    "piece {k} at s = {s:.3} m reaches |κ| = {:.4} 1/m, above the limit {limit:.4} 1/m by {:.4} 1/m",
                    arc.max_abs_kappa(),
                    arc.max_abs_kappa() - limit
                ));
            } else if prove_motion_clear(self.world, &who.footprint, at, &m, contact, bounds).is_none() {
                reasons.push(format!(
                    "piece {k} at s = {s:.3} m: its swept footprint is not proven clear of obstacles and inside the map"
                ));
            }
            if !reasons.is_empty() {
                break;
            }
            at = m.end(at);
            s += arc.length;
        }
        let tolerance = jump_tolerance(self.robot.max_curvature);
        let sharpness = arc_run_sharpness(path, tolerance);
        let violation = self.robot.max_sharpness.and_then(|sigma| first_sharpness_violation(path, sigma, tolerance));
        let feasible = reasons.is_empty() && violation.is_none() && drives(direction);
        if !drives(direction) {
            reasons.push(format!("a driven segment has direction {direction}, not 1 or -1"));
        }
        let verdict = SegmentVerdict {
            max_sharpness: sharpness.max_sharpness,
            sharpness_proof: sharpness.proof,
            sharpness_violation: violation,
            ..SegmentVerdict::new(direction, "arcs", feasible, path.length(), path.max_curvature())
        };
        (verdict, reasons)
    }

    /// A turn on the spot at `pose` by `angle` (rad): proven clear over the whole swept angle.
    fn rotation(&self, pose: Pose2, angle: Real) -> (SegmentVerdict, Vec<String>) {
        let (contact, bounds) = (self.config.contact_tolerance, self.config.bounds_tolerance);
        let spin = Motion::Spin { angle };
        let clear = angle.is_finite()
            && prove_motion_clear(self.world, &self.robot.footprint, pose, &spin, contact, bounds).is_some();
        let reasons =
            if clear { Vec::new() } else { vec!["its swept footprint is not proven clear and inside the map".into()] };
        // A turn on the spot drives no path: no curvature, nothing to change it along.
        let verdict = SegmentVerdict {
            max_sharpness: Some(0.0),
            sharpness_proof: SharpnessProof::Exact,
            ..SegmentVerdict::new(0, "rotation", clear, 0.0, 0.0)
        };
        (verdict, reasons)
    }
}
