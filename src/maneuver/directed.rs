//! Certifying a path file that records directions (CSV `direction` column, nav_msgs/Path
//! poses facing against the motion): cut into runs in one gear and turns on the spot, each
//! certified as what its samples describe. `slimepath check` uses it.
//!
//! A run whose samples lie on arcs, lines and clothoid pieces (a route-first plan's samples,
//! with their curvature) is read back as exactly those pieces ([`arcs_through`]), so its
//! curvature, its curvature rate dκ/ds and its curvature jumps are the path's own, and a robot
//! with a sharpness limit σ_max gets them certified exactly ([`first_sharpness_violation`]).

use super::sharpness::{arc_run_sharpness, first_sharpness_violation, jump_tolerance, SharpnessViolation};
use super::{arcs_clear, turned_half, SharpnessProof};
use crate::geometry::{Point, Real};
use crate::robot::Robot;
use crate::search::{prove_motion_clear, ArcPath, Motion, Pose2};
use crate::world::World;
use serde::Serialize;

/// A pose read from a path file: position (m), body heading (rad), direction of travel
/// (+1 forward, −1 reverse, 0 turning on the spot) and, when the file gives it, the signed
/// curvature of the path in the direction of travel (1/m; a CSV `kappa` column, a GeoJSON
/// `curvature_per_m` property).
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
    /// Curvature in the direction of travel, 1/m, when the file records it: consecutive poses
    /// with curvature are read back as clothoid pieces between them (see [`certify_directed`]).
    pub kappa: Option<Real>,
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
    /// What was certified: `arcs-through-samples` (the arcs, lines and clothoid pieces the
    /// samples lie on), `polyline` or `c2-spline-through-samples` for a run (see
    /// [`crate::certify::certify_samples`]), `rotation` for a turn on the spot, `pose` for a
    /// run that does not move.
    pub certified: &'static str,
    /// Collision-free, inside the map and (for runs) within the curvature limit and, for a
    /// robot with a sharpness limit, within it with no curvature jump.
    pub feasible: bool,
    /// Proven clear of every obstacle.
    pub collision_free: bool,
    /// Proven inside the map.
    pub in_bounds: bool,
    /// Length driven, m.
    pub length: Real,
    /// Largest curvature of the certified object, 1/m (0 for a rotation).
    pub max_curvature: Real,
    /// Arc length driven before the run starts, m (from the first pose of the file).
    pub s: Real,
    /// Proven largest |dκ/ds| of the certified object, 1/m²: exact on arcs, lines and clothoid
    /// pieces with no curvature jump; `null` otherwise (see `sharpness_proof`).
    pub max_sharpness: Option<Real>,
    /// How `max_sharpness` is known: `exact`, `curvature-jump` (κ jumps, so dκ/ds is
    /// infinite there) or `unproven` (a spline through the samples: nothing is proven).
    pub sharpness_proof: SharpnessProof,
    /// κ is continuous along the run (exact on arcs; a spline's is, by construction).
    pub curvature_continuous: bool,
    /// For a robot with a sharpness limit: where the run first breaks it, with the arc length
    /// from the file's first pose, m, and by how much.
    pub sharpness_violation: Option<SharpnessViolation>,
    /// Why the run is not feasible, in a sentence (`null` when it is).
    pub failure: Option<String>,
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
    let mut s = 0.0;
    while i < poses.len() {
        let direction = poses[i].direction;
        let mut j = i;
        while j + 1 < poses.len() && poses[j + 1].direction == direction {
            j += 1;
        }
        let mut check = check_run(&poses[i..=j], i, world, robot, config);
        check.s = s;
        check.sharpness_violation = check.sharpness_violation.map(|v| v.shifted(s));
        check.failure = failure(&check, robot);
        s += check.length;
        out.push(check);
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
        s: 0.0,
        // A turn on the spot, and a run that does not move, change no curvature along a path.
        max_sharpness: Some(0.0),
        sharpness_proof: SharpnessProof::Exact,
        curvature_continuous: true,
        sharpness_violation: None,
        failure: None,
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
        let tolerance = jump_tolerance(robot.max_curvature);
        let sharpness = arc_run_sharpness(&arcs, tolerance);
        (check.max_sharpness, check.sharpness_proof) = (sharpness.max_sharpness, sharpness.proof);
        check.curvature_continuous = sharpness.jumps.is_empty();
        check.sharpness_violation =
            robot.max_sharpness.and_then(|sigma| first_sharpness_violation(&arcs, sigma, tolerance));
        check.feasible =
            clear && check.max_curvature <= limit + config.curvature_tolerance && check.sharpness_violation.is_none();
        return check;
    }
    let headings = crate::geometry::curve::EndHeadings {
        start: Some(run[0].theta + turn),
        goal: Some(run[run.len() - 1].theta + turn),
    };
    let verdict = crate::certify::certify_samples(&points, headings, world, &travel_robot, config);
    check.certified = verdict.certified.name();
    // A spline through the samples is C2 (a polyline's corners are already infeasible), but
    // nothing bounds its dκ/ds between them: for a robot with a sharpness limit the run is not
    // certified.
    (check.max_sharpness, check.sharpness_proof) = (None, SharpnessProof::Unproven);
    check.curvature_continuous = check.certified != "polyline";
    check.feasible = verdict.certificate.feasible() && robot.max_sharpness.is_none();
    check.collision_free = verdict.certificate.collision_free();
    check.in_bounds = verdict.certificate.in_bounds();
    check.length = verdict.certificate.length;
    check.max_curvature = verdict.certificate.max_curvature;
    check
}

/// Why a checked run or turn is not feasible, in a sentence naming its first pose and, for a
/// sharpness violation, the place and the amount; `None` when it is feasible.
fn failure(check: &DirectedSegmentCheck, robot: &Robot) -> Option<String> {
    if check.feasible {
        return None;
    }
    let at = format!("the {} starting at pose {} (s = {:.3} m)", run_name(check.direction), check.first_pose, check.s);
    let mut parts = Vec::new();
    if !(check.collision_free && check.in_bounds) {
        parts.push(match check.certified {
            "rotation" => "its swept footprint is not proven clear and inside the map (or it moves)".to_string(),
            _ => "its swept footprint is not proven clear of obstacles and inside the map".to_string(),
        });
    }
    if let Some(limit) = robot.max_curvature.filter(|k| check.max_curvature > *k) {
        parts.push(format!("its curvature reaches {:.4} 1/m, above the limit {limit:.4} 1/m", check.max_curvature));
    }
    if let (Some(v), Some(sigma)) = (check.sharpness_violation, robot.max_sharpness) {
        parts.push(v.describe(sigma));
    }
    if let (SharpnessProof::Unproven, Some(sigma)) = (check.sharpness_proof, robot.max_sharpness) {
        parts.push(format!(
            "the samples do not lie on arcs, lines and clothoid pieces (with their `kappa`), and the sharpness of the \
             spline through them is not proven within the limit {sigma:.4} 1/m²"
        ));
    }
    if parts.is_empty() {
        parts.push("it is not certified".into());
    }
    Some(format!("{at}: {}", parts.join("; ")))
}

/// "forward run", "reverse run" or "turn on the spot".
fn run_name(direction: i8) -> &'static str {
    match direction {
        1 => "forward run",
        -1 => "reverse run",
        _ => "turn on the spot",
    }
}

/// Largest heading mismatch (rad) at which consecutive samples count as lying on one circular
/// arc or clothoid piece: far below any heading change a real curve makes between 5 cm samples
/// (a curve whose curvature changes by 0.01 /m per m misses by about 1e-6 rad), far above
/// rounding.
const ARC_HEADING_TOLERANCE: Real = 1e-9;

/// Largest distance (m) between a sample and the end of the clothoid piece read back from the
/// sample before it: far below any sample spacing or clearance that matters, far above the
/// rounding of the piece's end (quadrature and a few Newton steps, about 1e-14 m on a 5 cm
/// piece). A circular arc passes through both samples by construction.
const CLOTHOID_POSITION_TOLERANCE: Real = 1e-9;

/// The samples of a run as the arcs, lines and clothoid pieces they lie on, when they do, in
/// the travel frame (body heading + `turn`). Each pair of consecutive poses must be joined by
///
/// - when both record their curvature κ_a and κ_b: the clothoid piece that leaves the first pose
///   along its heading with curvature κ_a and reaches κ_b at its end, its length found so that
///   the end lands on the second position ([`clothoid_between`]; a circular arc when κ_a = κ_b);
/// - otherwise, or when that piece misses: the circular arc that leaves the first pose along its
///   heading and passes through the second (whatever curvature the samples record: at a jump,
///   a sample carries the curvature of the piece that ends there, not of the next one),
///
/// and arrive at the second pose within [`ARC_HEADING_TOLERANCE`] (and the clothoid within
/// [`CLOTHOID_POSITION_TOLERANCE`] of its position). A plan's own pieces, sampled, pass
/// exactly; a smooth curve's samples do not, and go to the spline through the samples instead.
/// The pieces are the exact path, so their curvature and curvature rate are the path's and no
/// spline overshoots where an arc meets a line.
pub(crate) fn arcs_through(run: &[DirectedPose], turn: Real) -> Option<ArcPath> {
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
        if let (Some(ka), Some(kb)) = (w[0].kappa, w[1].kappa) {
            if let Some(piece) = clothoid_between(a, b, ka, kb) {
                pieces.push(piece);
                continue;
            }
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

/// The clothoid piece from pose `a` with curvature `ka` (1/m) at its start and `kb` at its end
/// whose end is pose `b` (within [`CLOTHOID_POSITION_TOLERANCE`] and [`ARC_HEADING_TOLERANCE`]),
/// or `None`. Its length L is the one unknown: the sharpness is (κ_b − κ_a)/L, so the end lands
/// where L puts it, and L is found by secant steps on the end's distance along the chord
/// (monotone in L for the short pieces between samples), from the chord and the circular arc's
/// length. The acceptance test on the end pose, not the solve, is what makes the reading
/// sound: a piece that does not end on `b` is refused.
fn clothoid_between(a: Pose2, b: Pose2, ka: Real, kb: Real) -> Option<crate::search::Arc> {
    use crate::search::{angle_between, Arc};
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let d = dx.hypot(dy);
    if !(d > 0.0 && ka.is_finite() && kb.is_finite()) {
        return None;
    }
    let (ux, uy) = (dx / d, dy / d);
    let piece = |length: Real| Arc::clothoid(ka, (kb - ka) / length, length);
    let along = |length: Real| {
        let end = piece(length).advance(a, length);
        (end.x - a.x) * ux + (end.y - a.y) * uy - d
    };
    // The circular arc through both positions turns by 2φ over the chord: a length close to
    // the clothoid's for the short pieces between samples.
    let phi = angle_between(a.theta, dy.atan2(dx));
    let guess = if phi.abs() < 1e-12 { d } else { d * phi / phi.sin() };
    let (mut l0, mut l1) = (d, if (guess - d).abs() > 1e-12 * d { guess } else { d * (1.0 + 1e-6) });
    let (mut g0, mut g1) = (along(l0), along(l1));
    for _ in 0..30 {
        if g1 == 0.0 || g1 == g0 || !g1.is_finite() {
            break;
        }
        let next = l1 - g1 * (l1 - l0) / (g1 - g0);
        if !(next > 0.0 && next.is_finite()) {
            return None;
        }
        (l0, g0) = (l1, g1);
        l1 = next;
        g1 = along(l1);
        if (l1 - l0).abs() <= 1e-15 * l1 {
            break;
        }
    }
    let arc = piece(l1);
    let end = arc.advance(a, l1);
    let fits = (end.x - b.x).hypot(end.y - b.y) <= CLOTHOID_POSITION_TOLERANCE
        && angle_between(end.theta, b.theta).abs() <= ARC_HEADING_TOLERANCE;
    // A circular arc (κ_a = κ_b) gets sharpness exactly 0, as the plan's own arcs have.
    fits.then(|| if ka == kb { Arc::new(ka, l1) } else { arc })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::maneuver::arc_samples;
    use crate::search::Arc;

    /// The samples of `path` every 5 cm as a forward run, with their curvature when `kappa`.
    fn sampled(path: &ArcPath, kappa: bool) -> Vec<DirectedPose> {
        arc_samples(path, 0.05)
            .iter()
            .map(|p| DirectedPose { x: p.x, y: p.y, theta: p.theta, direction: 1, kappa: kappa.then_some(p.kappa) })
            .collect()
    }

    #[test]
    fn samples_on_arcs_are_read_back_as_those_arcs() {
        // A left arc of radius 2 m then a line, sampled every 5 cm: the arcs come back with
        // curvature 0.5 /m exactly (to rounding), the line with 0.
        let path = ArcPath { start: Pose2::new(1.0, 2.0, 0.3), pieces: vec![Arc::new(0.5, 1.5), Arc::new(0.0, 1.0)] };
        let run = sampled(&path, false);
        let back = arcs_through(&run, 0.0).expect("samples on arcs");
        assert!((back.length() - 2.5).abs() < 1e-9, "{}", back.length());
        assert!((back.max_curvature() - 0.5).abs() < 1e-9);
        // With their curvature, too: the jump where the arc meets the line is read back (the
        // sample there carries the arc's curvature, so the line is found as the arc through it).
        let back = arcs_through(&sampled(&path, true), 0.0).expect("samples on arcs, with κ");
        let (jump, at) = back.largest_curvature_jump().unwrap();
        assert!((jump - 0.5).abs() < 1e-9 && (at - 1.5).abs() < 1e-9, "{jump} at {at}");
        // Bend one heading by 1e-6 rad: no longer on arcs.
        let mut bent = run.clone();
        bent[10].theta += 1e-6;
        assert!(arcs_through(&bent, 0.0).is_none());
    }

    /// A continuous-curvature run (line, clothoid, arc, clothoid back to a line), sampled with
    /// its curvature, is read back as those pieces: the same length, curvature, sharpness and
    /// end pose, and no curvature jump. Without the curvature the clothoids fit no circular arc.
    #[test]
    fn samples_on_clothoids_with_their_curvature_are_read_back_as_those_clothoids() {
        let path = ArcPath {
            start: Pose2::new(1.0, 2.0, 0.3),
            pieces: vec![
                Arc::new(0.0, 1.2),
                Arc::clothoid(0.0, 0.6, 1.0),
                Arc::new(0.6, 2.0),
                Arc::clothoid(0.6, -0.6, 1.0),
                Arc::new(0.0, 0.7),
            ],
        };
        let back = arcs_through(&sampled(&path, true), 0.0).expect("samples on clothoids");
        assert!((back.length() - path.length()).abs() < 1e-9, "{} vs {}", back.length(), path.length());
        assert!((back.max_curvature() - 0.6).abs() < 1e-9, "{}", back.max_curvature());
        assert!((back.max_sharpness() - 0.6).abs() < 1e-9, "{}", back.max_sharpness());
        assert!(back.curvature_continuous(1e-9), "{:?}", back.largest_curvature_jump());
        let (end, want) = (back.end(), path.end());
        assert!((end.x - want.x).hypot(end.y - want.y) < 1e-8 && (end.theta - want.theta).abs() < 1e-8);
        assert!(arcs_through(&sampled(&path, false), 0.0).is_none());
        // A curvature off by 1e-3 /m at one sample: the clothoid through it misses the next pose.
        let mut off = sampled(&path, true);
        off[30].kappa = off[30].kappa.map(|k| k + 1e-3);
        assert!(arcs_through(&off, 0.0).is_none());
    }

    /// A curve that turns its curvature faster than the robot's sharpness limit is refused,
    /// with the place (the arc length where the offending clothoid starts) and the amount; a
    /// curvature jump is refused at the jump. Within the limit the same run certifies.
    #[test]
    fn a_curve_that_breaks_the_sharpness_limit_is_refused_with_the_place_and_the_amount() {
        use crate::world::{Bounds, World};
        let world = World::new(Bounds { min: Point::new(-20.0, -20.0), max: Point::new(20.0, 20.0) }, vec![]).unwrap();
        let robot = Robot { max_curvature: Some(1.0), max_sharpness: Some(0.5), ..Robot::paper_point() };
        let config = crate::certify::CertifyConfig::default();
        let run = |sigma: Real| ArcPath {
            start: Pose2::new(0.0, 0.0, 0.0),
            pieces: vec![Arc::new(0.0, 2.0), Arc::clothoid(0.0, sigma, 0.8 / sigma), Arc::new(0.8, 1.0)],
        };
        // Within the limit: certified, with the exact bound.
        let ok = certify_directed(&sampled(&run(0.5), true), &world, &robot, &config);
        assert_eq!(ok.len(), 1);
        assert_eq!(ok[0].certified, "arcs-through-samples");
        assert!(ok[0].feasible, "{:?}", ok[0]);
        assert!((ok[0].max_sharpness.unwrap() - 0.5).abs() < 1e-9);
        assert!(ok[0].curvature_continuous && ok[0].failure.is_none());
        // Twice as sharp: refused at s = 2 m (where the clothoid starts), by 0.5 1/m².
        let sharp = certify_directed(&sampled(&run(1.0), true), &world, &robot, &config);
        assert!(!sharp[0].feasible && sharp[0].collision_free);
        let Some(SharpnessViolation::Sharpness { piece, s, sharpness, by }) = sharp[0].sharpness_violation else {
            panic!("a sharpness violation: {:?}", sharp[0])
        };
        // The clothoid is read back as its 5 cm pieces between samples: the first starts at 2 m.
        assert_eq!(piece, 40);
        assert!((s - 2.0).abs() < 1e-9 && (sharpness - 1.0).abs() < 1e-9 && (by - 0.5).abs() < 1e-9, "{s} {by}");
        let why = sharp[0].failure.clone().unwrap();
        assert!(why.contains("s = 2.000 m") && why.contains("by 0.5000 1/m²"), "{why}");
        // A jump from a line straight onto the arc: refused where it jumps, by 0.8 1/m.
        let jumpy = ArcPath { start: Pose2::new(0.0, 0.0, 0.0), pieces: vec![Arc::new(0.0, 2.0), Arc::new(0.8, 1.0)] };
        let jump = certify_directed(&sampled(&jumpy, true), &world, &robot, &config);
        assert!(!jump[0].feasible && !jump[0].curvature_continuous);
        assert_eq!(jump[0].sharpness_proof, SharpnessProof::CurvatureJump);
        let Some(SharpnessViolation::CurvatureJump { s, jump: by, .. }) = jump[0].sharpness_violation else {
            panic!("a curvature jump: {:?}", jump[0])
        };
        assert!((s - 2.0).abs() < 1e-9 && (by - 0.8).abs() < 1e-9, "{s} {by}");
        // The same jump for a robot without a sharpness limit is fine.
        let free = Robot { max_sharpness: None, ..robot.clone() };
        assert!(certify_directed(&sampled(&jumpy, true), &world, &free, &config)[0].feasible);
    }
}
