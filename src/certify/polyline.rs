//! Certifying waypoints: the polyline they describe, and the smooth spline through them.
//!
//! Other planners hand over a list of waypoints, not a curve. Read literally, waypoints describe
//! a *polyline*: the root link moves straight from one to the next with the heading along the
//! piece, and turns in place at every vertex (the shorter way round). [`certify_polyline`]
//! certifies exactly that motion: conservative advancement along the straight pieces and
//! through the turns (a footprint point moves at most R per radian of turn), and branch and
//! bound against the map bounds.
//!
//! A corner has infinite curvature, so a robot with a curvature limit cannot follow a polyline
//! with corners. [`certify_samples`] then also certifies the chord-length C2 cubic spline
//! through the waypoints, and bounds how far it strays from the polyline
//! ([`chord_deviation`]). The samples are called feasible only when *both* are clear: the path
//! the samples describe, and a drivable curve near it.
//!
//! # The deviation bound
//!
//! On each segment the spline and the chord between its ends are compared at the same
//! parameter: the distance between the two positions, and the angle between the spline's
//! tangent and the chord, both bounded with Bernstein bounds. A footprint point at distance
//! ≤ R from `base_link` is then at most `distance + R · angle` from its place on the polyline,
//! which is the `deviation_bound` reported. For 5 cm samples of a planned path it is well under
//! a centimetre; for sparse waypoints it says how far the drivable curve strays.

use super::bounds::{bounds_check, bounds_turn};
use super::curvature::SegmentPolys;
use super::sweep::{advance, Piece};
use super::verdict::{At, Verdict};
use super::{certify, certify_sharpness, Certificate, CertifyConfig};
use crate::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve, Segment};
use crate::geometry::poly::{self, Poly4};
use crate::geometry::{Point, Real};
use crate::robot::Robot;
use crate::world::World;
use serde::Serialize;
use std::f64::consts::{PI, TAU};

/// The outcome of [`certify_polyline`]: the [`Certificate`] of the polyline, plus its corners.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolylineCertificate {
    /// Collision, bounds and curvature verdicts. `max_curvature` and `max_curvature_bound` are 0
    /// for a straight line and infinite when there is a corner (a turn in place).
    pub certificate: Certificate,
    /// Vertices (and ends, against a fixed end heading) where the heading jumps.
    pub corners: usize,
    /// The largest heading jump, rad.
    pub max_turn: Real,
}

/// The angle `a` wrapped into (−π, π], rad: the shorter way round, with a half turn taken
/// counter-clockwise.
fn wrap(a: Real) -> Real {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w == -PI {
        PI
    } else {
        w
    }
}

/// The straight pieces of the polyline through `points`, one unit of curve parameter each:
/// cubic segments whose quadratic and cubic coefficients are 0, so the curve machinery
/// (speed and curvature bounds, the bounds proof) applies to them unchanged.
fn straight_segments(points: &[Point]) -> Vec<Segment> {
    points
        .windows(2)
        .enumerate()
        .map(|(i, w)| Segment {
            cx: [w[0].x, w[1].x - w[0].x, 0.0, 0.0],
            cy: [w[0].y, w[1].y - w[0].y, 0.0, 0.0],
            t0: i as Real,
            h: 1.0,
        })
        .collect()
}

/// The motion along a polyline: its pieces (straight runs and turns in place, in order) and the
/// signed turns, rad.
struct Motion<'a> {
    /// Straight runs and turns in place, in the order the robot does them.
    pieces: Vec<Piece<'a>>,
    /// Every turn, rad, including the zero ones at collinear vertices.
    turns: Vec<Real>,
}

/// Lays out the pieces: an optional turn from the fixed start heading, then each straight
/// segment preceded by the turn at its first vertex, then an optional turn to the fixed goal
/// heading. `lengths[i]` is the length of segment i, m.
fn motion<'a>(
    points: &[Point],
    segments: &'a [Segment],
    polys: &'a [SegmentPolys],
    lengths: &[Real],
    headings: EndHeadings,
) -> Motion<'a> {
    let heading = |s: &Segment| s.cy[1].atan2(s.cx[1]);
    let mut m = Motion { pieces: Vec::with_capacity(2 * segments.len() + 1), turns: Vec::new() };
    let turn = |m: &mut Motion<'a>, at: Point, from: Real, to: Real, t: Real, s: Real| {
        let turn = wrap(to - from);
        m.turns.push(turn);
        m.pieces.push(Piece::Turn { at, from, turn, t, s });
    };
    if let (Some(h), Some(first)) = (headings.start, segments.first()) {
        turn(&mut m, points[0], h, heading(first), 0.0, 0.0);
    }
    let mut s0 = 0.0;
    for (i, (seg, p)) in segments.iter().zip(polys).enumerate() {
        if i > 0 {
            turn(&mut m, points[i], heading(&segments[i - 1]), heading(seg), i as Real, s0);
        }
        m.pieces.push(Piece::Curve { seg, polys: p, s0 });
        s0 += lengths[i];
    }
    if let (Some(h), Some(last)) = (headings.goal, segments.last()) {
        turn(&mut m, points[points.len() - 1], heading(last), h, segments.len() as Real, s0);
    }
    m
}

/// Certifies the polyline through `points` (consecutive points distinct) for `robot`: the
/// root link moves along each straight piece with the heading along it and turns in place at
/// every vertex, the shorter way round (and at the ends, from or to a fixed end heading). See
/// the module docs.
///
/// A corner has infinite curvature, so with a curvature limit a polyline with corners is never
/// curvature-compliant: its curvature verdict is violated at the first corner, by an infinite
/// amount. An unconstrained robot may turn in place.
///
/// ```
/// use slimepath::certify::{certify_polyline, CertifyConfig};
/// use slimepath::geometry::{curve::EndHeadings, Point, Vector};
/// use slimepath::robot::Robot;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
/// let world = World::new(bounds, vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]).unwrap();
/// // Around the circle by two corners.
/// let points = [(-5.0, 0.0), (-1.0, 2.0), (1.0, 2.0), (5.0, 0.0)].map(|(x, y)| Point::new(x, y));
/// let mut robot = Robot::paper_point();
/// robot.max_curvature = None; // it may turn in place
/// let p = certify_polyline(&points, EndHeadings::default(), &world, &robot, &CertifyConfig::default());
/// assert!(p.certificate.feasible());
/// assert_eq!(p.corners, 2);
/// ```
pub fn certify_polyline(
    points: &[Point],
    headings: EndHeadings,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> PolylineCertificate {
    let segments = straight_segments(points);
    let lengths: Vec<Real> = segments.iter().map(|s| s.cx[1].hypot(s.cy[1])).collect();
    let polys: Vec<SegmentPolys> = segments.iter().map(SegmentPolys::new).collect();
    let Motion { pieces, turns } = motion(points, &segments, &polys, &lengths, headings);
    let corners = turns.iter().filter(|t| **t != 0.0).count();
    let max_turn = turns.iter().fold(0.0, |m: Real, t| m.max(t.abs()));
    let mut cert = Certificate::unchecked(lengths.iter().sum(), config);
    if corners > 0 {
        cert.max_curvature = Real::INFINITY;
        cert.max_curvature_bound = Real::INFINITY;
        if robot.max_curvature.is_some() {
            let first_corner = pieces.iter().find(|p| matches!(p, Piece::Turn { turn, .. } if *turn != 0.0));
            let s = first_corner.map_or(0.0, |p| p.s(0.0));
            cert.curvature = Verdict::Violated { at: At::Arc { s }, by: Real::INFINITY };
        }
        if robot.max_sharpness.is_some() {
            // A corner is a curvature jump, over no length: |dκ/ds| is unbounded there.
            cert.max_sharpness = Some(Real::INFINITY);
            cert.max_sharpness_bound = Some(Real::INFINITY);
            let first_corner = pieces.iter().find(|p| matches!(p, Piece::Turn { turn, .. } if *turn != 0.0));
            let s = first_corner.map_or(0.0, |p| p.s(0.0));
            cert.sharpness = Verdict::Violated { at: At::Arc { s }, by: Real::INFINITY };
        }
    } else if let Some(limit) = robot.max_sharpness {
        certify_sharpness(&pieces, limit, config, &mut cert);
    }
    for piece in &pieces {
        let outcome = match piece {
            Piece::Curve { seg, polys, s0 } => bounds_check((seg, polys, *s0), world, &robot.footprint, config),
            Piece::Turn { at, from, turn, t, s } => {
                bounds_turn((*at, *from, *turn), (*t, *s), world, &robot.footprint, config)
            }
        };
        if cert.record_bounds(outcome) {
            break;
        }
    }
    advance(&pieces, world, &robot.footprint, config, &mut cert);
    PolylineCertificate { certificate: cert, corners, max_turn }
}

/// What [`certify_samples`] (and [`super::check_path`]) certified.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Certified {
    /// A Hermite curve rebuilt from its nodes (`"hermite-nodes"`).
    #[serde(rename = "hermite-nodes")]
    HermiteNodes,
    /// The polyline through the samples itself (`"polyline"`): it has no corners, or the robot
    /// may turn in place.
    #[serde(rename = "polyline")]
    Polyline,
    /// The chord-length C2 cubic spline through the samples, certified together with the
    /// polyline (`"c2-spline-through-samples"`).
    #[serde(rename = "c2-spline-through-samples")]
    SplineThroughSamples,
}

impl Certified {
    /// The name the JSON report gives it.
    pub fn name(self) -> &'static str {
        match self {
            Certified::HermiteNodes => "hermite-nodes",
            Certified::Polyline => "polyline",
            Certified::SplineThroughSamples => "c2-spline-through-samples",
        }
    }
}

/// What [`certify_samples`] certified, and the verdicts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SamplesCertificate {
    /// [`Certified::Polyline`] or [`Certified::SplineThroughSamples`].
    pub certified: Certified,
    /// The verdict on the certified object. For the spline, collision-freedom and the bounds
    /// are proven for both the spline and the polyline, the curvature for the spline.
    pub certificate: Certificate,
    /// The verdict on the polyline itself.
    pub polyline: PolylineCertificate,
    /// For the spline: proven bound on the distance between any footprint point on the spline
    /// and the same point on the polyline at the same parameter, m (position deviation plus R
    /// times the heading deviation; R = 0 for a disc about `base_link`, which turning does not
    /// move). `None` when the polyline was certified, or no finite bound exists.
    pub deviation_bound: Option<Real>,
}

/// Certifies a list of waypoints as the polyline they describe ([`certify_polyline`]). When the
/// polyline has corners and the robot a curvature limit, the polyline cannot comply; then the
/// chord-length C2 cubic spline through the waypoints is certified as well, and reported with a
/// proven bound on its distance to the polyline ([`chord_deviation`]).
///
/// The spline's collision and bounds verdicts are then the conjunction of both curves'
/// ([`Verdict::and`]): the path the samples describe is clear, and so is a drivable curve at
/// most `deviation_bound` from it. Sparse waypoints whose chord crosses an obstacle are therefore
/// never called clear, however well the spline avoids it.
///
/// `points` must have consecutive points distinct.
pub fn certify_samples(
    points: &[Point],
    headings: EndHeadings,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> SamplesCertificate {
    let polyline = certify_polyline(points, headings, world, robot, config);
    let fallback = |polyline: PolylineCertificate| SamplesCertificate {
        certified: Certified::Polyline,
        certificate: polyline.certificate.clone(),
        polyline,
        deviation_bound: None,
    };
    if polyline.certificate.curvature_ok() && polyline.certificate.sharpness_ok() {
        return fallback(polyline);
    }
    // For a robot with a sharpness limit, the spline is clamped to fixed end headings, so its
    // curvature stays continuous at every interior knot (the not-a-knot spline's end slopes are
    // overwritten by the headings, which breaks C2 at the second and second-to-last knots).
    let interpolation =
        if robot.max_sharpness.is_some() { Interpolation::ClampedSpline } else { Interpolation::CubicSpline };
    let Ok(curve) = PathCurve::new(points, Knots::ChordLength, interpolation, headings) else {
        return fallback(polyline);
    };
    let radius = if robot.footprint.centered_disc_radius().is_some() { 0.0 } else { robot.footprint.circumradius() };
    let d = curve.segments().iter().map(chord_deviation).map(|(d, a)| d + radius * a).fold(0.0, Real::max);
    let mut cert = certify(&curve, world, robot, config);
    let p = &polyline.certificate;
    // Both curves must be clear and inside: the polyline's verdict first, so its contact is the
    // one reported when both have one.
    cert.collision = p.collision.and(cert.collision);
    cert.bounds = p.bounds.and(cert.bounds);
    cert.first_collision = p.first_collision.or(cert.first_collision);
    cert.first_out_of_bounds = p.first_out_of_bounds.or(cert.first_out_of_bounds);
    SamplesCertificate {
        certified: Certified::SplineThroughSamples,
        certificate: cert,
        polyline,
        deviation_bound: d.is_finite().then_some(d),
    }
}

/// A proven bound on how far the cubic `seg` strays from the chord between its end points, and
/// on the angle between its tangent and the chord, over u in [0, 1] (the chord point taken at
/// the same u): `(distance m, angle rad)`. Infinite when the tangent may turn 90° or more from
/// the chord. A footprint at the chord's pose then lies inside the footprint at the curve's
/// pose grown by `distance + R · angle`.
pub fn chord_deviation(seg: &Segment) -> (Real, Real) {
    let (ex, ey) = (seg.cx[1] + seg.cx[2] + seg.cx[3], seg.cy[1] + seg.cy[2] + seg.cy[3]);
    let len = ex.hypot(ey);
    if !(len > 0.0) {
        return (Real::INFINITY, Real::INFINITY);
    }
    let (ux, uy) = (ex / len, ey / len);
    // p(u) − chord(u): the linear terms cancel the chord's.
    let dx: Poly4 = [0.0, seg.cx[1] - ex, seg.cx[2], seg.cx[3], 0.0];
    let dy: Poly4 = [0.0, seg.cy[1] - ey, seg.cy[2], seg.cy[3], 0.0];
    // p'(u) along and across the chord.
    let xd: Poly4 = [seg.cx[1], 2.0 * seg.cx[2], 3.0 * seg.cx[3], 0.0, 0.0];
    let yd: Poly4 = [seg.cy[1], 2.0 * seg.cy[2], 3.0 * seg.cy[3], 0.0, 0.0];
    let along: Poly4 = std::array::from_fn(|i| xd[i] * ux + yd[i] * uy);
    let across: Poly4 = std::array::from_fn(|i| yd[i] * ux - xd[i] * uy);
    let (mut dist, mut angle): (Real, Real) = (0.0, 0.0);
    // Bernstein bounds on eight sub-intervals are tight to a few per cent.
    for k in 0..8 {
        let (a, b) = (k as Real / 8.0, (k + 1) as Real / 8.0);
        let (xlo, xhi) = poly::range_bounds(&dx, a, b);
        let (ylo, yhi) = poly::range_bounds(&dy, a, b);
        let mx = xlo.abs().max(xhi.abs());
        let my = ylo.abs().max(yhi.abs());
        dist = dist.max(mx.hypot(my));
        let (alo, _) = poly::range_bounds(&along, a, b);
        let (clo, chi) = poly::range_bounds(&across, a, b);
        if !(alo > 0.0) {
            return (dist.max(mx.hypot(my)), Real::INFINITY);
        }
        angle = angle.max(clo.abs().max(chi.abs()).atan2(alo));
    }
    // Round-off in the coefficients: a relative 1e-12 of the segment's extent.
    let slack = 1e-12 * (seg.cx.iter().chain(&seg.cy).fold(0.0, |m: Real, c| m.max(c.abs())) + len);
    (dist + slack, angle + 1e-12)
}

#[cfg(test)]
mod tests {
    use super::super::tests::{rectangle_robot, world};
    use super::*;
    use crate::geometry::Pose;
    use crate::world::ObstacleShape;
    use std::f64::consts::FRAC_PI_2;

    /// Around a circle by two corners: clear for a point, with infinite curvature at the
    /// corners, so compliant only for an unconstrained robot; straight through it: a contact.
    #[test]
    fn a_polyline_is_certified_as_straight_pieces_and_turns_in_place() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        let pts = [(-5.0, 0.0), (-1.0, 2.0), (1.0, 2.0), (5.0, 0.0)].map(|(x, y)| Point::new(x, y));
        let mut point = Robot::paper_point();
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &point, &CertifyConfig::default());
        assert!(p.certificate.collision_free() && p.certificate.in_bounds(), "{p:?}");
        // Violated at the first corner, √20 m from the start, by an infinite amount.
        let first_corner = 20.0_f64.sqrt();
        assert_eq!(p.certificate.curvature, Verdict::Violated { at: At::Arc { s: first_corner }, by: Real::INFINITY });
        assert_eq!(p.corners, 2);
        assert!((p.max_turn - 0.5_f64.atan()).abs() < 1e-12);
        assert!((p.certificate.length - 2.0 * 20.0_f64.sqrt() - 2.0).abs() < 1e-12);
        point.max_curvature = None;
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &point, &CertifyConfig::default().reporting());
        assert!(p.certificate.feasible());
        // Proven clearance: the middle piece runs along y = 2, 1 m from the circle.
        assert!(p.certificate.min_clearance <= 1.0);
        assert!(p.certificate.min_clearance >= 1.0 - 1e-2, "{}", p.certificate.min_clearance);
        let through = [Point::new(-5.0, 0.0), Point::new(5.0, 0.0)];
        let p = certify_polyline(&through, EndHeadings::default(), &w, &point, &CertifyConfig::default());
        assert!(p.certificate.collision.is_violated());
        assert_eq!(p.certificate.first_collision.unwrap().obstacle, Some(0));
    }

    /// A 2 m bar along x, then down −y, turning clockwise in place at (0, 1.7): the circle
    /// above-right of the corner is clear of the pieces and of that turn. A fixed goal heading
    /// of +π/2 adds a half turn in place at the end, whose verdict must match a dense check.
    #[test]
    fn turns_in_place_at_corners_and_to_a_fixed_heading_are_certified() {
        let w = world(vec![ObstacleShape::Circle { center: [0.9, 2.6], radius: 0.3 }]);
        let bar = rectangle_robot([0.0, 0.0], [2.0, 0.1]);
        let corner = [Point::new(-6.0, 1.7), Point::new(0.0, 1.7), Point::new(0.0, -6.0)];
        let turn_hits = (0..=10_000).any(|i| {
            let a = -FRAC_PI_2 * i as Real / 10_000.0;
            w.intersects(&bar.footprint, &Pose::new(corner[1], a))
        });
        assert!(!turn_hits, "test geometry: the clockwise turn misses the circle");
        let p = certify_polyline(&corner, EndHeadings::default(), &w, &bar, &CertifyConfig::default());
        assert!(p.certificate.collision_free(), "{p:?}");
        let h = EndHeadings { start: None, goal: Some(FRAC_PI_2) };
        let p = certify_polyline(&corner, h, &w, &bar, &CertifyConfig::default());
        let end = Point::new(0.0, -6.0);
        let end_hits = (0..=10_000).any(|i| {
            let a = -FRAC_PI_2 + PI * i as Real / 10_000.0;
            w.intersects(&bar.footprint, &Pose::new(end, a))
        });
        assert_eq!(p.certificate.collision_free(), !end_hits);
        assert_eq!(p.corners, 2);
        assert!((p.max_turn - PI).abs() < 1e-12);
    }

    /// A 2 m bar at (0, 0) turning from +x to +y sweeps the quadrant; a small circle at 45°
    /// inside it is missed by both straight pieces, and hit by the turn at the corner.
    #[test]
    fn a_polyline_corner_turn_that_sweeps_into_an_obstacle_is_caught() {
        let w = world(vec![ObstacleShape::Circle { center: [0.6, 0.6], radius: 0.1 }]);
        let bar = rectangle_robot([0.0, 0.0], [2.0, 0.1]);
        let pts = [Point::new(-5.0, 0.0), Point::new(0.0, 0.0), Point::new(0.0, 5.0)];
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &bar, &CertifyConfig::default());
        assert!(!p.certificate.collision_free(), "{p:?}");
        let v = p.certificate.first_collision.unwrap();
        // In the turn at the corner: parameter 1, 5 m along the path.
        assert_eq!((v.t, v.s), (1.0, 5.0));
    }

    /// The spline through sparse waypoints may clear an obstacle their chord crosses: the
    /// samples are violated all the same, with the polyline's contact.
    #[test]
    fn samples_are_violated_when_the_polyline_is_even_if_the_spline_is_clear() {
        let w = world(vec![ObstacleShape::Circle { center: [-4.0, 1.0], radius: 0.15 }]);
        let pts = [Point::new(-8.0, 0.0), Point::new(0.0, 2.0), Point::new(8.0, 0.0)];
        let s = certify_samples(&pts, EndHeadings::default(), &w, &Robot::paper_point(), &CertifyConfig::default());
        assert_eq!(s.certified, Certified::SplineThroughSamples);
        assert!(s.polyline.certificate.collision.is_violated());
        assert_eq!(s.certificate.collision, s.polyline.certificate.collision);
        assert_eq!(s.certificate.first_collision, s.polyline.certificate.first_collision);
        assert!(s.certificate.curvature_ok(), "the spline is within 1 /m: {:?}", s.certificate.curvature);
        assert!(s.deviation_bound.unwrap() > 0.3);
    }

    /// Samples every 5 cm of a quarter circle of radius 2 m, with both end headings fixed, for a
    /// robot with κ_max = 1 1/m and σ_max = 1 1/m²: the spline through them is clamped to the
    /// headings, so its curvature stays continuous and its sharpness is proven (the not-a-knot
    /// spline, whose end slopes the headings overwrite, jumps at its second knot).
    #[test]
    fn samples_for_a_robot_with_a_sharpness_limit_get_the_spline_clamped_to_the_headings() {
        let pts: Vec<Point> = (0..=63)
            .map(|i| {
                let a = FRAC_PI_2 * i as Real / 63.0;
                Point::new(2.0 * a.sin(), 2.0 - 2.0 * a.cos())
            })
            .collect();
        let headings = EndHeadings { start: Some(0.0), goal: Some(FRAC_PI_2) };
        let robot = Robot { max_curvature: Some(1.0), max_sharpness: Some(1.0), ..Robot::paper_point() };
        let s = certify_samples(&pts, headings, &world(vec![]), &robot, &CertifyConfig::default());
        assert_eq!(s.certified, Certified::SplineThroughSamples);
        assert!(s.certificate.feasible(), "{:?}", s.certificate);
        assert!(s.certificate.max_sharpness_bound.unwrap() < 0.05, "{:?}", s.certificate.max_sharpness_bound);
        assert!((s.certificate.max_curvature - 0.5).abs() < 1e-3);
        let not_a_knot = PathCurve::new(&pts, Knots::ChordLength, Interpolation::CubicSpline, headings).unwrap();
        let cert = certify(&not_a_knot, &world(vec![]), &robot, &CertifyConfig::default());
        assert!(matches!(cert.sharpness, Verdict::Violated { by, .. } if by.is_infinite()), "{:?}", cert.sharpness);
    }

    /// The proven deviation of a cubic from its chord bounds a dense measurement, within 20 %.
    #[test]
    fn chord_deviation_bounds_the_distance_and_angle_to_the_chord() {
        let c = super::super::tests::curve(&[(-5.0, 0.0), (-1.0, 2.0), (1.0, 2.5), (5.0, 0.0)]);
        for seg in c.segments() {
            let (d, a) = chord_deviation(seg);
            let (p0, p1) = (seg.position(0.0), seg.position(1.0));
            let e = p1 - p0;
            let (mut dmax, mut amax): (Real, Real) = (0.0, 0.0);
            for i in 0..=10_000 {
                let u = i as Real / 10_000.0;
                dmax = dmax.max((seg.position(u) - (p0 + e * u)).length());
                let t = seg.du(u);
                amax = amax.max((e.perp_dot(t)).atan2(e.dot(t)).abs());
            }
            assert!(dmax <= d && d <= dmax * 1.2 + 1e-9, "{dmax} {d}");
            assert!(amax <= a && a <= amax * 1.2 + 1e-9, "{amax} {a}");
        }
    }
}
