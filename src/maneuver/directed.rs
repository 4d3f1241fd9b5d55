//! Certifying a path file that records directions (CSV `direction` column, nav_msgs/Path
//! poses facing against the motion): cut into runs in one gear and turns on the spot, each
//! certified as what its samples describe. `slimepath check` uses it.

use super::{arcs_clear, turned_half};
use crate::geometry::{Point, Real};
use crate::robot::Robot;
use crate::search::{prove_motion_clear, ArcPath, Motion, Pose2};
use crate::world::World;
use serde::Serialize;

/// A pose read from a path file: position (m), body heading (rad) and direction of travel
/// (+1 forward, −1 reverse, 0 turning on the spot).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectedPose {
    /// Position, m.
    pub x: Real,
    /// Position, m.
    pub y: Real,
    /// Body heading, rad.
    pub theta: Real,
    /// +1, −1 or 0.
    pub direction: i8,
}

/// The verdict on one segment of a directed path file.
#[derive(Debug, Clone, Serialize)]
pub struct DirectedSegmentCheck {
    /// +1 forward, −1 reverse, 0 turning on the spot.
    pub direction: i8,
    /// Index of the first pose of the segment in the file's pose list.
    pub first_pose: usize,
    /// Poses in the segment.
    pub poses: usize,
    /// What was certified: `polyline` or `c2-spline-through-samples` for a run (see
    /// [`crate::certify::certify_samples`]), `rotation` for a turn on the spot.
    pub certified: &'static str,
    /// Collision-free, inside the map and (for runs) within the curvature limit.
    pub feasible: bool,
    /// Proven clear of every obstacle.
    pub collision_free: bool,
    /// Proven inside the map.
    pub in_bounds: bool,
    /// Length driven, m.
    pub length: Real,
    /// Largest curvature of the certified object, 1/m (0 for a rotation).
    pub max_curvature: Real,
}

/// Certifies a path given as directed poses (a plan's samples with `direction`, or poses
/// whose direction was read from the orientation): cut where the direction changes, each run
/// certified as the samples it lists ([`crate::certify::certify_samples`]) in its travel
/// frame, with the footprint turned half round for a reverse run, and each turn on the spot
/// by the footprint swept through the angle between its first and last heading (the shorter
/// way round at every step).
pub fn certify_directed(
    poses: &[DirectedPose],
    world: &World,
    robot: &Robot,
    config: &crate::certify::CertifyConfig,
) -> Vec<DirectedSegmentCheck> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < poses.len() {
        let direction = poses[i].direction;
        let mut j = i;
        while j + 1 < poses.len() && poses[j + 1].direction == direction {
            j += 1;
        }
        out.push(check_run(&poses[i..=j], i, world, robot, config));
        // A cusp's pose ends one run and starts the next; a run of one pose between two
        // changes is a cusp written once.
        i = j + 1;
    }
    out
}

fn check_run(
    run: &[DirectedPose],
    first_pose: usize,
    world: &World,
    robot: &Robot,
    config: &crate::certify::CertifyConfig,
) -> DirectedSegmentCheck {
    let direction = run[0].direction;
    let mut check = DirectedSegmentCheck {
        direction,
        first_pose,
        poses: run.len(),
        certified: "rotation",
        feasible: false,
        collision_free: false,
        in_bounds: false,
        length: 0.0,
        max_curvature: 0.0,
    };
    if direction == 0 {
        let at = Pose2::new(run[0].x, run[0].y, run[0].theta);
        let angle: Real = run.windows(2).map(|w| crate::search::angle_between(w[0].theta, w[1].theta)).sum();
        let same_place = run.iter().all(|p| (p.x - at.x).hypot(p.y - at.y) <= 1e-9);
        check.feasible = same_place
            && prove_motion_clear(
                world,
                &robot.footprint,
                at,
                &Motion::Spin { angle },
                config.contact_tolerance,
                config.bounds_tolerance,
            )
            .is_some();
        // The sweep proves obstacles and bounds together.
        (check.collision_free, check.in_bounds) = (check.feasible, check.feasible);
        return check;
    }
    let turn = if direction < 0 { std::f64::consts::PI } else { 0.0 };
    let mut points: Vec<Point> = Vec::with_capacity(run.len());
    for p in run {
        let q = Point::new(p.x, p.y);
        if points.last() != Some(&q) {
            points.push(q);
        }
    }
    if points.len() < 2 {
        // A run that does not move: the pose itself must be clear.
        let pose = crate::geometry::Pose::new(crate::geometry::Vector::new(run[0].x, run[0].y), run[0].theta);
        check.certified = "pose";
        check.collision_free = !world.intersects(&robot.footprint, &pose);
        check.in_bounds =
            world.bounds().inner_margin(&World::footprint_aabb(&robot.footprint, &pose)) >= -config.bounds_tolerance;
        check.feasible = check.collision_free && check.in_bounds;
        return check;
    }
    let travel_robot =
        if direction < 0 { Robot { footprint: turned_half(&robot.footprint), ..robot.clone() } } else { robot.clone() };
    if let Some(arcs) = arcs_through(run, turn) {
        check.certified = "arcs-through-samples";
        let clear =
            arcs_clear(world, &travel_robot.footprint, &arcs, config.contact_tolerance, config.bounds_tolerance);
        // The sweep proves obstacles and bounds together.
        (check.collision_free, check.in_bounds) = (clear, clear);
        check.length = arcs.length();
        check.max_curvature = arcs.max_curvature();
        let limit = robot.max_curvature.unwrap_or(Real::INFINITY);
        check.feasible = clear && check.max_curvature <= limit + config.curvature_tolerance;
        return check;
    }
    let headings = crate::geometry::curve::EndHeadings {
        start: Some(run[0].theta + turn),
        goal: Some(run[run.len() - 1].theta + turn),
    };
    let verdict = crate::certify::certify_samples(&points, headings, world, &travel_robot, config);
    check.certified = verdict.certified.name();
    check.feasible = verdict.certificate.feasible();
    check.collision_free = verdict.certificate.collision_free();
    check.in_bounds = verdict.certificate.in_bounds();
    check.length = verdict.certificate.length;
    check.max_curvature = verdict.certificate.max_curvature;
    check
}

/// Largest heading mismatch (rad) at which consecutive samples count as lying on one circular
/// arc: far below any heading change a real curve makes between 5 cm samples (a curve whose
/// curvature changes by 0.01 /m per m misses by about 1e-6 rad), far above rounding.
const ARC_HEADING_TOLERANCE: Real = 1e-9;

/// The samples of a run as the arcs and lines they lie on, when they do: each pair of
/// consecutive poses (travel frame: body heading + `turn`) must be joined by the circular arc
/// that leaves the first pose along its heading and passes through the second, and arrive at
/// the second pose's heading within [`ARC_HEADING_TOLERANCE`]. A plan's own arcs, sampled, pass
/// exactly; a smooth curve's samples do not, and go to the spline through the samples instead.
/// The arcs are the exact path, so their curvature is the path's and no spline overshoots it
/// where an arc meets a line.
fn arcs_through(run: &[DirectedPose], turn: Real) -> Option<ArcPath> {
    use crate::search::{angle_between, Arc};
    let pose = |p: &DirectedPose| Pose2::new(p.x, p.y, p.theta + turn);
    let mut pieces = Vec::with_capacity(run.len());
    for w in run.windows(2) {
        let (a, b) = (pose(&w[0]), pose(&w[1]));
        let d = (b.x - a.x).hypot(b.y - a.y);
        if d == 0.0 {
            // A repeated sample: it must not turn (a turn on the spot has direction 0).
            if angle_between(a.theta, b.theta).abs() > ARC_HEADING_TOLERANCE {
                return None;
            }
            continue;
        }
        // φ: the angle from the heading to the chord; the arc turns by 2φ over the chord.
        let phi = angle_between(a.theta, (b.y - a.y).atan2(b.x - a.x));
        if phi.abs() >= std::f64::consts::FRAC_PI_2 {
            return None;
        }
        if angle_between(a.theta + 2.0 * phi, b.theta).abs() > ARC_HEADING_TOLERANCE {
            return None;
        }
        let (kappa, length) = if phi == 0.0 { (0.0, d) } else { (2.0 * phi.sin() / d, d * phi / phi.sin()) };
        pieces.push(Arc::new(kappa, length));
    }
    (!pieces.is_empty()).then(|| ArcPath { start: pose(&run[0]), pieces })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maneuver::arc_samples;

    #[test]
    fn samples_on_arcs_are_read_back_as_those_arcs() {
        use crate::search::Arc;
        // A left arc of radius 2 m then a line, sampled every 5 cm: the arcs come back with
        // curvature 0.5 /m exactly (to rounding), the line with 0.
        let path = ArcPath { start: Pose2::new(1.0, 2.0, 0.3), pieces: vec![Arc::new(0.5, 1.5), Arc::new(0.0, 1.0)] };
        let run: Vec<DirectedPose> = arc_samples(&path, 0.05)
            .iter()
            .map(|&(_, x, y, theta, _)| DirectedPose { x, y, theta, direction: 1 })
            .collect();
        let back = arcs_through(&run, 0.0).expect("samples on arcs");
        assert!((back.length() - 2.5).abs() < 1e-9, "{}", back.length());
        assert!((back.max_curvature() - 0.5).abs() < 1e-9);
        // Bend one heading by 1e-6 rad: no longer on arcs.
        let mut bent = run.clone();
        bent[10].theta += 1e-6;
        assert!(arcs_through(&bent, 0.0).is_none());
    }
}
