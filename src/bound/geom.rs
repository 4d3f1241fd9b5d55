//! Exact planar predicates and constructions for the tangent graph: distances, angle wrapping,
//! and the common tangents of two circles.
//!
//! Everything here works on [`Point`] (m) and angles (rad) and knows nothing about obstacles.
//! The tolerances at the top are the whole of the bound's numerical policy: a distance within
//! [`TOL`] is a touch, not a gap and not an overlap.

use crate::geometry::polygon::signed_area;
use crate::geometry::{Point, Real};
use parry2d_f64::bounding_volume::Aabb;
use std::f64::consts::{PI, TAU};

/// Distance tolerance of the collision tests, m: touching within it is touching. A nanometre is
/// far below any map's precision and far above the rounding of coordinates up to 1e6 m, so
/// "touching" means what it should on real maps.
pub(super) const TOL: Real = 1e-9;
/// Angular tolerance of the vertex tangency tests, rad.
pub(super) const ANG_TOL: Real = 1e-9;
/// Two contacts closer than this along a segment (m) are at the same point: a pinch.
pub(super) const PINCH_TOL: Real = 1e-6;
/// Arc bisection stops when the Lipschitz bound leaves less than this unresolved, m.
pub(super) const ARC_RESOLUTION: Real = 1e-7;
/// Segments shorter than this (m) are not graph edges (and a start equal to the goal is a path
/// of length 0).
pub(super) const MIN_SEGMENT: Real = 1e-12;

/// The z component of `a × b`: positive when `b` turns left from `a`, zero when they are
/// parallel.
pub(super) fn cross(a: Point, b: Point) -> Real {
    a.perp_dot(b)
}

/// Outward unit normal of a counter-clockwise polygon edge with direction `e`: `e` turned a
/// quarter turn clockwise, since the inside is on the edge's left.
pub(super) fn outward(e: Point) -> Point {
    Point::new(e.y, -e.x).normalize()
}

/// Distance from `p` to the segment `a`–`b`, m (to `a` when the segment is a point): to the
/// foot of `p` on the line, clamped to the segment.
pub(super) fn point_segment_distance(p: Point, a: Point, b: Point) -> Real {
    let ab = b - a;
    let l2 = ab.length_squared();
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (a + ab * t - p).length()
}

/// Signed distance from `p` to a convex counter-clockwise polygon (negative inside), m.
///
/// Inside, the largest edge-line distance is exact (the nearest boundary point is on the
/// nearest edge line); outside, it is only a lower bound, so the distance to the nearest edge
/// segment is taken instead.
pub(super) fn polygon_signed_distance(verts: &[Point], normals: &[Point], p: Point) -> Real {
    let deepest = verts.iter().zip(normals).map(|(v, n)| n.dot(p - *v)).fold(Real::NEG_INFINITY, Real::max);
    if deepest <= 0.0 {
        return deepest;
    }
    (0..verts.len())
        .map(|k| point_segment_distance(p, verts[k], verts[(k + 1) % verts.len()]))
        .fold(Real::INFINITY, Real::min)
}

/// Whether segment `a`–`b` meets `aabb` (slab test). The BVH broad phase uses it so that a long
/// diagonal segment visits only the boxes it crosses, not every box in its bounding box.
pub(super) fn segment_meets_aabb(a: Point, b: Point, aabb: &Aabb) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0, 1.0);
    for axis in 0..2 {
        let (p, dp, lo, hi) = (a[axis], d[axis], aabb.mins[axis], aabb.maxs[axis]);
        if dp.abs() < 1e-300 {
            if p < lo || p > hi {
                return false;
            }
        } else {
            let (mut u0, mut u1) = ((lo - p) / dp, (hi - p) / dp);
            if u0 > u1 {
                std::mem::swap(&mut u0, &mut u1);
            }
            t0 = u0.max(t0);
            t1 = u1.min(t1);
            // Written so that a NaN (an unbounded node) keeps the segment in.
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// A polygon from the map, counter-clockwise (maps may give either winding; the tangent and
/// normal-cone rules assume this one).
pub(super) fn ccw(vertices: &[[Real; 2]]) -> Vec<Point> {
    let mut v: Vec<Point> = vertices.iter().map(|p| Point::new(p[0], p[1])).collect();
    if signed_area(vertices) < 0.0 {
        v.reverse();
    }
    v
}

/// Wraps an angle into [0, 2π): arcs are measured counter-clockwise from their start.
pub(super) fn wrap_positive(a: Real) -> Real {
    let w = a.rem_euclid(TAU);
    // rem_euclid can round up to exactly 2π for tiny negative inputs.
    if w >= TAU {
        0.0
    } else {
        w
    }
}

/// Wraps an angle into [-π, π): where an arc starts relative to a vertex's normal cone.
pub(super) fn wrap_signed(a: Real) -> Real {
    wrap_positive(a + PI) - PI
}

/// A common tangent of two circles: (tangent point on the first, its outward normal, tangent
/// point on the second, its outward normal), m.
pub(super) type Tangent = (Point, Point, Point, Point);

/// The common tangents of two circles (radius 0 for a point), see [`Tangent`]. Outer tangents
/// leave both circles on the same side, inner ones (only for two proper, separate circles) on
/// opposite sides. Degenerate tangents (circles touching or one inside the other) are left out:
/// they pass through a touching point, which is no passage.
///
/// ```text
///        outer  ______________
///              /  \        /  \         a tangent with unit normal n satisfies
///             | c1 |  ><  | c2 |        d·n = r1 − r2 (outer) or r1 + r2 (inner),
///              \__/________\__/         d = c2 − c1
///        outer
/// ```
pub(super) fn tangents(c1: Point, r1: Real, c2: Point, r2: Real) -> Vec<Tangent> {
    let d = c2 - c1;
    let dist = d.length();
    if dist < TOL {
        return Vec::new();
    }
    let dir = d / dist;
    if r1 == 0.0 && r2 == 0.0 {
        let n = dir.perp();
        return vec![(c1, n, c2, n)];
    }
    let mut out = Vec::with_capacity(4);
    // A tangent with normal n (unit): outer has d·n = r1 - r2, inner d·n = r1 + r2.
    let mut push = |k: Real, inner: bool| {
        if k.abs() > dist - TOL {
            return;
        }
        let cos = k / dist;
        let sin = (1.0 - cos * cos).max(0.0).sqrt();
        for s in [sin, -sin] {
            let n = dir.rotate(Point::new(cos, s));
            let n2 = if inner { -n } else { n };
            out.push((c1 + r1 * n, n, c2 + r2 * n2, n2));
        }
    };
    push(r1 - r2, false);
    // With a point, inner and outer tangents coincide.
    if r1 > 0.0 && r2 > 0.0 {
        push(r1 + r2, true);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point from its coordinates, m.
    fn p(x: Real, y: Real) -> Point {
        Point::new(x, y)
    }

    /// Two unit circles 4 m apart have four tangents, each touching both circles at right
    /// angles to the radii; a point and a circle have two, two points one, touching circles
    /// only their outer pair, and nested circles none.
    #[test]
    fn tangents_of_two_circles() {
        // Equal circles: outer tangents y = ±1, inner ones through the origin.
        let t = tangents(p(-2.0, 0.0), 1.0, p(2.0, 0.0), 1.0);
        assert_eq!(t.len(), 4);
        for (p1, n1, p2, n2) in t {
            assert!(((p1 - p(-2.0, 0.0)).length() - 1.0).abs() < 1e-12);
            assert!(((p2 - p(2.0, 0.0)).length() - 1.0).abs() < 1e-12);
            // Perpendicular to both radii.
            assert!((p2 - p1).dot(n1).abs() < 1e-12 && (p2 - p1).dot(n2).abs() < 1e-12);
        }
        // Point to circle: two; point to point: one; touching circles: no inner tangents.
        assert_eq!(tangents(p(0.0, 0.0), 0.0, p(5.0, 0.0), 1.0).len(), 2);
        assert_eq!(tangents(p(0.0, 0.0), 0.0, p(5.0, 0.0), 0.0).len(), 1);
        assert_eq!(tangents(p(0.0, 0.0), 1.0, p(2.0, 0.0), 1.0).len(), 2);
        assert_eq!(tangents(p(0.0, 0.0), 3.0, p(1.0, 0.0), 1.0).len(), 0);
    }
}
