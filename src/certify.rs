//! Continuous certification of a path: the robot's footprint swept along the *continuous*
//! curve stays clear of every obstacle and inside the map bounds, and the curvature limit holds
//! everywhere. Nothing here looks only at samples.
//!
//! - **Curvature**: on every segment, |κ(u)| = |x'y'' − y'x''| / (x'² + y'²)^{3/2} is bounded by
//!   branch and bound with Bernstein range bounds of the numerator (degree 2) and the squared
//!   speed (degree 4). The result is the largest value attained (to 1e-6 relative) and a proven
//!   upper bound; the path is compliant only when the *upper bound* is within the limit.
//! - **Collision and bounds**: conservative advancement. At parameter u the footprint has
//!   clearance c (parry distance query, BVH broad phase). No footprint point moves faster than
//!   |p'(u)| (1 + R |κ(u)|) per unit u, where R is the footprint's circumradius about
//!   `base_link` (translation plus rotation with the heading). Both factors are bounded on small
//!   sub-intervals with Bernstein bounds, so advancing by c / bound can never skip a contact.
//!   Clearance 0 means contact: the path is not collision-free.

use crate::geometry::curve::{PathCurve, Segment};
use crate::geometry::poly::{self, Poly4};
use crate::geometry::{Pose, Real};
use crate::robot::Robot;
use crate::world::World;
use serde::Serialize;

/// Settings of [`certify`].
#[derive(Debug, Clone, Copy)]
pub struct CertifyConfig {
    /// Clearance at or below this (m) counts as contact.
    pub contact_tolerance: Real,
    /// Slack on the map bounds, m: a point robot may start exactly on the boundary.
    pub bounds_tolerance: Real,
    /// Radius of the nearest-obstacle search, m; larger steps need a larger radius.
    pub search_radius: Real,
    /// Budget of clearance queries; past it the result is inconclusive (never "clear").
    pub max_steps: usize,
    /// Relative tolerance of the curvature maximum.
    pub curvature_rel_tol: Real,
}

impl Default for CertifyConfig {
    fn default() -> Self {
        CertifyConfig {
            contact_tolerance: 1e-9,
            bounds_tolerance: 1e-9,
            search_radius: 2.0,
            max_steps: 2_000_000,
            curvature_rel_tol: 1e-6,
        }
    }
}

/// Where the first contact or bounds violation was found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Violation {
    /// Curve parameter.
    pub t: Real,
    /// Root-link position, m.
    pub x: Real,
    /// Root-link position, m.
    pub y: Real,
    /// Index of the obstacle hit (`None` for a bounds violation).
    pub obstacle: Option<usize>,
    /// Penetration depth (obstacle) or overshoot (bounds), m.
    pub depth: Real,
}

/// The outcome of [`certify`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Certificate {
    /// The swept footprint never touches an obstacle (proven, not sampled).
    pub collision_free: bool,
    /// The swept footprint stays inside the map bounds.
    pub in_bounds: bool,
    /// The curvature's proven upper bound is within the robot's limit (true when unconstrained).
    pub curvature_ok: bool,
    /// The step budget ran out: neither clear nor in collision was proven.
    pub inconclusive: bool,
    /// Largest |κ| attained, 1/m.
    pub max_curvature: Real,
    /// Proven upper bound on |κ|, 1/m.
    pub max_curvature_bound: Real,
    /// Smallest footprint-to-obstacle distance seen, m (capped at the search radius).
    pub min_clearance: Real,
    /// The obstacle at the smallest clearance.
    pub min_clearance_obstacle: Option<usize>,
    /// First contact, if any.
    pub first_collision: Option<Violation>,
    /// First bounds violation, if any.
    pub first_out_of_bounds: Option<Violation>,
    /// Arc length, m.
    pub length: Real,
    /// Clearance queries made.
    pub steps: usize,
}

impl Certificate {
    /// Collision-free, inside the bounds and within the curvature limit.
    pub fn feasible(&self) -> bool {
        self.collision_free && self.in_bounds && self.curvature_ok
    }
}

/// Derivative polynomials of one segment, in its local parameter u.
struct SegmentPolys {
    /// x'y'' − y'x'' (degree ≤ 2).
    cross: Poly4,
    /// x'² + y'² (degree ≤ 4).
    speed2: Poly4,
}

impl SegmentPolys {
    fn new(s: &Segment) -> Self {
        let d = |c: &[Real; 4]| -> Poly4 { [c[1], 2.0 * c[2], 3.0 * c[3], 0.0, 0.0] };
        let dd = |c: &[Real; 4]| -> Poly4 { [2.0 * c[2], 6.0 * c[3], 0.0, 0.0, 0.0] };
        let (xd, yd, xdd, ydd) = (d(&s.cx), d(&s.cy), dd(&s.cx), dd(&s.cy));
        let a = poly::mul(&xd, &ydd);
        let b = poly::mul(&yd, &xdd);
        let cross = std::array::from_fn(|i| a[i] - b[i]);
        let sx = poly::mul(&xd, &xd);
        let sy = poly::mul(&yd, &yd);
        let speed2 = std::array::from_fn(|i| sx[i] + sy[i]);
        SegmentPolys { cross, speed2 }
    }

    /// Proven upper bound of |κ| on [a, b] (infinite when the speed may vanish).
    fn curvature_bound(&self, a: Real, b: Real) -> Real {
        let (clo, chi) = poly::range_bounds(&self.cross, a, b);
        let (slo, _) = poly::range_bounds(&self.speed2, a, b);
        if slo <= 0.0 {
            return Real::INFINITY;
        }
        clo.abs().max(chi.abs()) / (slo * slo.sqrt())
    }

    /// Proven upper bound of |p'(u)| on [a, b].
    fn speed_bound(&self, a: Real, b: Real) -> Real {
        poly::range_bounds(&self.speed2, a, b).1.max(0.0).sqrt()
    }

    fn curvature(&self, u: Real) -> Real {
        let s2 = poly::eval(&self.speed2, u);
        // Zero speed: a cusp or a corner, where curvature is undefined; rightly infeasible.
        if s2 <= 1e-24 {
            return Real::INFINITY;
        }
        poly::eval(&self.cross, u).abs() / (s2 * s2.sqrt())
    }
}

/// Largest |κ| on a segment: (attained, proven upper bound).
fn segment_max_curvature(p: &SegmentPolys, rel_tol: Real) -> (Real, Real) {
    let mut best = p.curvature(0.0).max(p.curvature(1.0)).max(p.curvature(0.5));
    let mut upper: Real = 0.0;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget: u32 = 20_000;
    while let Some((a, b)) = stack.pop() {
        let ub = p.curvature_bound(a, b);
        budget = budget.saturating_sub(1);
        if ub <= best * (1.0 + rel_tol) + 1e-12 || b - a < 1e-9 || budget == 0 {
            upper = upper.max(ub);
            continue;
        }
        let m = 0.5 * (a + b);
        best = best.max(p.curvature(m));
        stack.push((a, m));
        stack.push((m, b));
    }
    (best, upper.max(best))
}

/// Certifies `curve` for `robot` in `world`. See the module docs for the method.
pub fn certify(curve: &PathCurve, world: &World, robot: &Robot, config: &CertifyConfig) -> Certificate {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let mut cert = Certificate {
        collision_free: true,
        in_bounds: true,
        curvature_ok: true,
        inconclusive: false,
        max_curvature: 0.0,
        max_curvature_bound: 0.0,
        min_clearance: config.search_radius,
        min_clearance_obstacle: None,
        first_collision: None,
        first_out_of_bounds: None,
        length: curve.length(),
        steps: 0,
    };
    let polys: Vec<SegmentPolys> = curve.segments().iter().map(SegmentPolys::new).collect();
    for p in &polys {
        let (best, upper) = segment_max_curvature(p, config.curvature_rel_tol);
        cert.max_curvature = cert.max_curvature.max(best);
        cert.max_curvature_bound = cert.max_curvature_bound.max(upper);
    }
    if let Some(limit) = robot.max_curvature {
        cert.curvature_ok = cert.max_curvature_bound <= limit * (1.0 + 1e-9);
    }

    for (seg, p) in curve.segments().iter().zip(&polys) {
        match bounds_check(seg, p, world, robot, config) {
            BoundsOutcome::Inside => {}
            BoundsOutcome::Outside(v) => {
                cert.in_bounds = false;
                cert.first_out_of_bounds = Some(v);
                break;
            }
            BoundsOutcome::Inconclusive => {
                cert.in_bounds = false;
                cert.inconclusive = true;
                break;
            }
        }
    }

    // Conservative advancement, segment by segment, over sub-intervals small enough for tight
    // bounds. A footprint point's speed per unit u is at most v (1 + R κ).
    'segments: for (seg, p) in curve.segments().iter().zip(&polys) {
        let mut intervals: Vec<(Real, Real)> = (0..8).map(|i| (i as Real / 8.0, (i + 1) as Real / 8.0)).collect();
        intervals.reverse();
        while let Some((a, b)) = intervals.pop() {
            let v = p.speed_bound(a, b);
            let k = if radius > 0.0 { p.curvature_bound(a, b) } else { 0.0 };
            if !k.is_finite() && b - a < 1e-9 {
                // A cusp (zero speed): the heading, and so the footprint, jumps. It cannot be
                // certified, which is the honest answer for a robot that would have to spin.
                cert.inconclusive = true;
                cert.collision_free = false;
                break 'segments;
            }
            if !k.is_finite() || (radius * k > 50.0 && b - a > 1e-6) {
                // Tighten the bound near sharp turns before stepping.
                let m = 0.5 * (a + b);
                intervals.push((m, b));
                intervals.push((a, m));
                continue;
            }
            let rate = (v * (1.0 + radius * k)).max(1e-12);
            let mut u = a;
            loop {
                cert.steps += 1;
                if cert.steps > config.max_steps {
                    cert.inconclusive = true;
                    cert.collision_free = false;
                    break 'segments;
                }
                let pos = seg.position(u);
                let d = seg.du(u);
                let pose = Pose::new(pos, d.y.atan2(d.x));
                let c = world.clearance(fp, &pose, config.search_radius);
                if c.distance < cert.min_clearance {
                    cert.min_clearance = c.distance;
                    cert.min_clearance_obstacle = c.obstacle;
                }
                let t = seg.t0 + u * seg.h;
                if c.distance <= config.contact_tolerance {
                    let (depth, obstacle) = world.penetration(fp, &pose);
                    cert.collision_free = false;
                    cert.first_collision =
                        Some(Violation { t, x: pos.x, y: pos.y, obstacle: obstacle.or(c.obstacle), depth });
                    break 'segments;
                }
                let du = c.distance / rate;
                if u >= b {
                    break;
                }
                u = (u + du).min(b);
            }
        }
    }
    cert
}

enum BoundsOutcome {
    Inside,
    Outside(Violation),
    Inconclusive,
}

/// Proves the swept footprint stays inside the map bounds on one segment, by branch and bound.
///
/// On [a, b] the footprint's extent towards a wall is at least the Bernstein bound of the
/// root-link coordinate plus the footprint's extent at the mid heading, minus R·Δθ for the
/// rotation (|Δθ| ≤ κ·speed·(b − a)/2 from the mid point). Conservative advancement cannot be
/// used here: a point robot starts and ends exactly on the boundary, where the margin is 0.
fn bounds_check(
    seg: &Segment,
    p: &SegmentPolys,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> BoundsOutcome {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let b = world.bounds();
    let x: Poly4 = [seg.cx[0], seg.cx[1], seg.cx[2], seg.cx[3], 0.0];
    let y: Poly4 = [seg.cy[0], seg.cy[1], seg.cy[2], seg.cy[3], 0.0];
    let tol = config.bounds_tolerance;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget = 200_000;
    while let Some((ua, ub)) = stack.pop() {
        budget -= 1;
        if budget == 0 {
            return BoundsOutcome::Inconclusive;
        }
        let m = 0.5 * (ua + ub);
        let pos = seg.position(m);
        let d = seg.du(m);
        let pose = Pose::new(pos, d.y.atan2(d.x));
        let aabb = World::footprint_aabb(fp, &pose);
        let exact = b.inner_margin(&aabb);
        if exact < -tol {
            let t = seg.t0 + m * seg.h;
            return BoundsOutcome::Outside(Violation { t, x: pos.x, y: pos.y, obstacle: None, depth: -exact });
        }
        let rot = if radius > 0.0 {
            radius * p.curvature_bound(ua, ub) * p.speed_bound(ua, ub) * (ub - ua) / 2.0
        } else {
            0.0
        };
        let (xlo, xhi) = poly::range_bounds(&x, ua, ub);
        let (ylo, yhi) = poly::range_bounds(&y, ua, ub);
        // Footprint extents relative to the root link at the mid heading.
        let (ex0, ex1) = (aabb.mins.x - pos.x, aabb.maxs.x - pos.x);
        let (ey0, ey1) = (aabb.mins.y - pos.y, aabb.maxs.y - pos.y);
        let lower =
            (xlo + ex0 - b.min.x).min(b.max.x - (xhi + ex1)).min(ylo + ey0 - b.min.y).min(b.max.y - (yhi + ey1)) - rot;
        if lower >= -tol || ub - ua < 1e-10 {
            continue;
        }
        stack.push((m, ub));
        stack.push((ua, m));
    }
    BoundsOutcome::Inside
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
    use crate::geometry::{Point, Vector};
    use crate::world::{Bounds, ObstacleShape};

    fn world(obstacles: Vec<ObstacleShape>) -> World {
        World::new(Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) }, obstacles).unwrap()
    }

    fn curve(p: &[(Real, Real)]) -> PathCurve {
        let pts: Vec<Point> = p.iter().map(|&(x, y)| Point::new(x, y)).collect();
        PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap()
    }

    #[test]
    fn a_straight_line_past_a_circle_is_clear_with_the_exact_clearance() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(cert.feasible(), "{cert:?}");
        assert!((cert.min_clearance - 0.5).abs() < 1e-3, "{}", cert.min_clearance);
        assert!(cert.max_curvature_bound < 1e-9);
    }

    #[test]
    fn a_line_through_a_thin_gap_between_samples_is_caught() {
        // A tiny circle on the segment: any sampling coarser than 2 cm would miss it.
        let w = world(vec![ObstacleShape::Circle { center: [0.123, 0.0], radius: 0.01 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(!cert.collision_free);
        let v = cert.first_collision.unwrap();
        assert_eq!(v.obstacle, Some(0));
        assert!((v.x - 0.113).abs() < 1e-6, "{v:?}");
    }

    #[test]
    fn the_rotating_footprint_is_certified_not_just_its_centre() {
        // The centre line passes 0.2 m below a wall, but a 2 m-long rectangle tilting with the
        // heading sweeps its front corner into it.
        let w = world(vec![ObstacleShape::Rectangle { center: [0.0, 0.45], size: [2.0, 0.4], angle: 0.0 }]);
        let point = Robot::paper_point();
        let mut car = Robot::paper_point();
        car.footprint = crate::robot::Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [2.0, 0.2],
            yaw: 0.0,
        }])
        .unwrap();
        car.max_curvature = None;
        let c = curve(&[(-3.0, -1.5), (0.0, 0.05), (3.0, -1.5)]);
        let dense_hit = (0..=20_000).any(|i| {
            let s = c.sample(i as Real / 20_000.0);
            w.intersects(&car.footprint, &Pose::new(s.position, s.heading))
        });
        assert!(dense_hit, "test geometry: the car must really hit the wall");
        assert!(certify(&c, &w, &point, &CertifyConfig::default()).collision_free);
        let cert = certify(&c, &w, &car, &CertifyConfig::default());
        assert!(!cert.collision_free);
        assert_eq!(cert.first_collision.unwrap().obstacle, Some(0));
    }

    #[test]
    fn curvature_bound_is_proven_and_tight() {
        // A curve with a known sharp bend: attained and bound agree to the tolerance, and
        // dense sampling never exceeds the bound.
        let c = curve(&[(-2.0, 8.0), (2.0, -8.0), (6.0, 6.0), (10.0, -10.0)]);
        let w = world(vec![]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        let dense = (0..=200_000).map(|i| c.curvature(i as Real / 200_000.0).abs()).fold(0.0, Real::max);
        assert!(dense <= cert.max_curvature_bound * (1.0 + 1e-12));
        assert!(cert.max_curvature >= dense * (1.0 - 1e-6));
        assert!(cert.max_curvature_bound <= cert.max_curvature * (1.0 + 2e-6));
        assert!(!cert.curvature_ok);
    }

    #[test]
    fn overshooting_the_bounds_is_reported() {
        let w = world(vec![]);
        let c = curve(&[(-10.0, 10.0), (-6.0, 9.5), (9.0, -9.5), (10.0, -10.0)]);
        // Not-a-knot splines overshoot; PCHIP would not.
        let pts = [(-10.0, 10.0), (-6.0, 9.5), (9.0, -9.5), (10.0, -10.0)].map(|(x, y)| Point::new(x, y));
        let c2 = PathCurve::new(&pts, Knots::Uniform, Interpolation::CubicSpline, EndHeadings::default()).unwrap();
        assert!(certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default()).in_bounds);
        let c = c2;
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(!cert.in_bounds, "{cert:?}");
        assert!(cert.collision_free);
    }
}
