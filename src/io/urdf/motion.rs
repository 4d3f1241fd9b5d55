//! What turning joints do to shapes: the cylinder a spinning wheel fills, how round a mesh is
//! about its axle, and the outline a steering joint sweeps.
//!
//! Two cases, decided by the joint axis in the root frame ([`super::footprint`]):
//!
//! - **Spin** about a non-vertical axis (a wheel on its axle). Each shape is replaced by the
//!   cylinder coaxial with the axis that contains it at every angle ([`spin_envelope`]). For a
//!   wheel whose cylinder turns about its own axis that cylinder *is* the wheel, so nothing is
//!   lost; for anything else (a box on an arm joint, a wheel off its axle) the replacement would
//!   be larger than the shape, and the loader refuses it unless the excess is below
//!   [`super::SPIN_TOLERANCE`]. Meshes are judged by [`hull_inradius`].
//! - **Sweep** about a vertical axis (steering knuckles, casters, a lidar pan). The projected
//!   outline is rotated in the plane through the joint's range and covered by one convex
//!   polygon ([`sweep`]).
//!
//! Everything returned *covers* the motion: it contains every position of the shape, so a
//! footprint built from it never under-states the robot.

use super::footprint::Solid;
use super::model::Shape;
use crate::geometry::polygon::{circumscribed_polygon, convex_hull_xy};
use crate::geometry::Real;
use crate::robot::FootprintShape;
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;

/// Radius of a sphere about the shape's origin that contains it, m.
pub(super) fn bounding_radius(shape: &Shape) -> Real {
    match *shape {
        Shape::Box(s) => (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt() / 2.0,
        Shape::Sphere(r) => r,
        Shape::Cylinder { radius, length } => radius.hypot(length / 2.0),
        Shape::Capsule { radius, length } => radius + length / 2.0,
        Shape::Mesh { .. } => Real::INFINITY,
        Shape::Hull(ref points) => points.iter().map(|p| p.coords.norm()).fold(0.0, Real::max),
    }
}

/// The cylinder coaxial with the line through `o` along unit `a` that contains the solid at every
/// angle about that line: (radius, lowest and highest axial coordinate from `o`). Exact for a box
/// (its corners), and for a cylinder, capsule or sphere centred on the line and aligned with it;
/// a bound by the triangle inequality otherwise.
pub(super) fn spin_envelope(s: &Solid, o: Vector3<Real>, a: Vector3<Real>) -> (Real, Real, Real) {
    let c = s.frame.translation.vector - o;
    let perp = |v: Vector3<Real>| v - a * v.dot(&a);
    let d = perp(c).norm();
    let t = c.dot(&a);
    let u = s.frame.rotation * Vector3::z();
    let (ua, pu) = (u.dot(&a).abs(), perp(u).norm());
    match s.shape {
        Shape::Box(size) => {
            let (mut r, mut lo, mut hi): (Real, Real, Real) = (0.0, Real::INFINITY, Real::NEG_INFINITY);
            for sx in [-0.5, 0.5] {
                for sy in [-0.5, 0.5] {
                    for sz in [-0.5, 0.5] {
                        let p = s.frame * Point3::new(sx * size[0], sy * size[1], sz * size[2]) - Point3::from(o);
                        r = r.max(perp(p).norm());
                        lo = lo.min(p.dot(&a));
                        hi = hi.max(p.dot(&a));
                    }
                }
            }
            (r, lo, hi)
        }
        Shape::Sphere(r) => (d + r, t - r, t + r),
        Shape::Cylinder { radius, length } => {
            let half = length / 2.0 * ua + radius * pu;
            (d + length / 2.0 * pu + radius, t - half, t + half)
        }
        Shape::Capsule { radius, length } => {
            let half = length / 2.0 * ua + radius;
            (d + length / 2.0 * pu + radius, t - half, t + half)
        }
        Shape::Mesh { .. } => (Real::INFINITY, Real::NEG_INFINITY, Real::INFINITY),
        Shape::Hull(ref points) => {
            let (mut r, mut lo, mut hi): (Real, Real, Real) = (0.0, Real::INFINITY, Real::NEG_INFINITY);
            for p in points.iter() {
                let p = s.frame * p - Point3::from(o);
                r = r.max(perp(p).norm());
                lo = lo.min(p.dot(&a));
                hi = hi.max(p.dot(&a));
            }
            (r, lo, hi)
        }
    }
}

/// How round a mesh is about the line through `o` along unit `a`: the radius of the largest disc
/// about the line inside the hull of the mesh projected along the line, m (0 or negative when the
/// line misses the hull). A wheel mesh is accepted when the spin envelope exceeds this by at most
/// [`SPIN_TOLERANCE`]: a 32-sided wheel of radius 0.1 m passes (0.48 mm), a 16-sided one of
/// radius 0.165 m does not (3.2 mm).
pub(super) fn hull_inradius(s: &Solid, points: &[Point3<Real>], o: Vector3<Real>, a: Vector3<Real>) -> Real {
    let e1 = a.cross(&if a.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() }).normalize();
    let e2 = a.cross(&e1);
    let q: Vec<[Real; 2]> = points
        .iter()
        .map(|p| {
            let w = s.frame * p - Point3::from(o);
            [w.dot(&e1), w.dot(&e2)]
        })
        .collect();
    let hull = convex_hull_xy(&q);
    if hull.len() < 3 {
        return Real::NEG_INFINITY;
    }
    // The hull is counter-clockwise, so the origin's distance inside edge (u, v) is
    // cross(v − u, −u) / |v − u|.
    (0..hull.len())
        .map(|i| {
            let (u, v) = (hull[i], hull[(i + 1) % hull.len()]);
            let d = [v[0] - u[0], v[1] - u[1]];
            (d[0] * -u[1] - d[1] * -u[0]) / d[0].hypot(d[1])
        })
        .fold(Real::INFINITY, Real::min)
}

/// A convex polygon containing every position of `piece` rotated about `pivot` by angles in
/// [lo, hi] (rad), grown by `grow` m. Each vertex's arc is covered by its end points and the
/// corners of the tangent lines at steps of at most π/16 (at radius ρ / cos(step/2)); discs are
/// first replaced by the 32-gon circumscribing them.
pub(super) fn sweep(piece: &FootprintShape, pivot: [Real; 2], lo: Real, hi: Real, grow: Real) -> FootprintShape {
    let vertices = match piece {
        FootprintShape::Disc { center, radius } => circumscribed_polygon(*center, *radius, 32).collect(),
        other => other.outline(),
    };
    let steps = ((hi - lo) / (PI / 16.0)).ceil().max(1.0) as usize;
    let h = (hi - lo) / steps as Real;
    let scale = 1.0 / (h / 2.0).cos();
    let rot = |v: [Real; 2], angle: Real, k: Real| {
        let (s, c) = angle.sin_cos();
        let (x, y) = (v[0] - pivot[0], v[1] - pivot[1]);
        [pivot[0] + k * (c * x - s * y), pivot[1] + k * (s * x + c * y)]
    };
    let mut points = Vec::new();
    for &v in &vertices {
        points.push(rot(v, lo, 1.0));
        points.push(rot(v, hi, 1.0));
        for i in 0..steps {
            points.push(rot(v, lo + (i as Real + 0.5) * h, scale));
        }
    }
    if grow > 0.0 {
        // Each point becomes the octagon circumscribing a disc of radius `grow` about it.
        points = points.iter().flat_map(|p| circumscribed_polygon(*p, grow, 8)).collect();
    }
    FootprintShape::ConvexPolygon { vertices: convex_hull_xy(&points) }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::inside;
    use super::*;
    use std::f64::consts::TAU;

    /// The swept polygon contains the piece at 2,001 angles across the range (and, when grown,
    /// a disc of the growth about every boundary point), and no hull vertex reaches more than
    /// 1 % beyond the piece's farthest point from the pivot.
    #[test]
    fn swept_outline_covers_every_angle_of_the_range_and_is_tight_at_its_ends() {
        let rect = FootprintShape::Rectangle { center: [0.9, 0.22], size: [0.3, 0.08], yaw: 0.1 };
        let disc = FootprintShape::Disc { center: [0.5, -0.3], radius: 0.07 };
        let tri = FootprintShape::ConvexPolygon { vertices: vec![[0.0, 0.0], [0.2, 0.05], [0.05, 0.3]] };
        for piece in [rect, disc, tri] {
            for (pivot, lo, hi, grow) in
                [([0.9, 0.22], -0.55, 0.5, 0.0), ([0.0, 0.0], -0.1, 1.3, 0.0), ([0.3, -0.1], -2.9, 3.0, 0.01)]
            {
                let FootprintShape::ConvexPolygon { vertices } = sweep(&piece, pivot, lo, hi, grow) else { panic!() };
                // The piece's boundary (discs as 256 points) at 2,001 angles across the range.
                let boundary: Vec<[Real; 2]> = match &piece {
                    FootprintShape::Disc { center, radius } => (0..256)
                        .map(|i| {
                            let t = i as Real * TAU / 256.0;
                            [center[0] + radius * t.cos(), center[1] + radius * t.sin()]
                        })
                        .collect(),
                    other => other.outline(),
                };
                for k in 0..=2000 {
                    let angle = lo + (hi - lo) * k as Real / 2000.0;
                    let (s, c) = angle.sin_cos();
                    for v in &boundary {
                        let (x, y) = (v[0] - pivot[0], v[1] - pivot[1]);
                        let q = [pivot[0] + c * x - s * y, pivot[1] + s * x + c * y];
                        assert!(inside(&vertices, q, 1e-12), "{piece:?} at {angle}: {q:?} not covered");
                        if grow > 0.0 {
                            // Grown: a disc of radius `grow` about every point is covered too.
                            for d in [[grow, 0.0], [0.0, grow], [-grow, 0.0], [0.0, -grow]] {
                                assert!(inside(&vertices, [q[0] + d[0], q[1] + d[1]], 1e-12));
                            }
                        }
                    }
                }
                // Not much more: every hull vertex is within 1 % of the largest reach from the
                // pivot (tangent corners at steps of π/16 overshoot by 1/cos(π/32) - 1 < 0.5 %).
                let reach = boundary.iter().map(|v| (v[0] - pivot[0]).hypot(v[1] - pivot[1])).fold(0.0, Real::max);
                for v in &vertices {
                    assert!((v[0] - pivot[0]).hypot(v[1] - pivot[1]) <= reach * 1.01 + 1.1 * grow + 1e-12);
                }
            }
        }
    }
}
