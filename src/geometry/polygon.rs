//! Exact polygon helpers: vertex clean-up and convex hulls that never move the boundary.
//!
//! parry's `ConvexPolygon::from_convex_polyline` and `from_convex_hull` drop every vertex whose
//! turn is below about 1.7e-4 rad. On a finely digitised curved wall that replaces the curve by
//! its chords and moves the boundary inwards (0.5 m on an arc of radius 1 km with vertices 10 cm
//! apart), so a certificate computed on those shapes is a certificate for a smaller obstacle.
//! These helpers remove only points whose removal leaves the set unchanged up to floating-point
//! rounding: exact repeats, and middle points of exactly collinear triples (a zero cross product
//! in `f64`). Everything else is kept, and the shapes are then built with
//! `ConvexPolygon::from_convex_polyline_unmodified`.

use super::{Real, Vector};
use parry2d_f64::shape::ConvexPolygon;

/// z component of `(b − a) × (c − b)`: positive for a left (counter-clockwise) turn at `b`.
#[inline]
pub fn turn(a: Vector, b: Vector, c: Vector) -> Real {
    (b - a).perp_dot(c - b)
}

/// Whether `b` may be dropped from `a, b, c` without changing the ring: `b` repeats a
/// neighbour, or lies on the segment `a`–`c` with an exactly zero cross product.
#[inline]
fn redundant(a: Vector, b: Vector, c: Vector) -> bool {
    b == a || b == c || (turn(a, b, c) == 0.0 && (b - a).dot(c - b) > 0.0)
}

/// A closed ring (last vertex joined to the first) without exactly repeated consecutive
/// vertices and without middle points of exactly collinear, same-direction triples. Removing
/// those points changes the enclosed set by at most floating-point rounding; no other vertex is
/// removed, however small its turn.
pub fn clean_ring(points: &[Vector]) -> Vec<Vector> {
    let mut out: Vec<Vector> = Vec::with_capacity(points.len());
    for &p in points {
        if out.last() == Some(&p) {
            continue;
        }
        while out.len() >= 2 && redundant(out[out.len() - 2], out[out.len() - 1], p) {
            out.pop();
        }
        out.push(p);
    }
    // The wrap-around: the joins last → first and first → second.
    loop {
        let n = out.len();
        if n >= 2 && out[0] == out[n - 1] {
            out.pop();
        } else if n >= 3 && redundant(out[n - 2], out[n - 1], out[0]) {
            out.pop();
        } else if n >= 3 && redundant(out[n - 1], out[0], out[1]) {
            out.remove(0);
        } else {
            return out;
        }
    }
}

/// Whether a clean ring turns left at every vertex (strictly convex, counter-clockwise).
pub fn is_strictly_convex_ccw(ring: &[Vector]) -> bool {
    let n = ring.len();
    n >= 3 && (0..n).all(|i| turn(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) > 0.0)
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain). A point is left
/// out only when its `f64` orientation test says it is inside or exactly on the hull, so the
/// hull never cuts off a point that lies outside by more than rounding: unlike parry's
/// `convex_hull` + `from_convex_polyline`, no nearly-straight vertex is dropped.
pub fn convex_hull(points: &[Vector]) -> Vec<Vector> {
    let mut pts: Vec<Vector> = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<Vector> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Vector>> =
            if pass == 0 { Box::new(pts.iter()) } else { Box::new(pts.iter().rev()) };
        for &p in iter {
            while hull.len() >= start + 2 && turn(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0 {
                hull.pop();
            }
            hull.push(p);
        }
        // The last point of each chain is the first of the next.
        hull.pop();
    }
    hull
}

/// A parry convex polygon with exactly the given vertices (a clean, convex, counter-clockwise
/// ring of at least 3 points). `None` when an edge is so short that its normal cannot be
/// computed (under about 1e-154 m) or the ring has fewer than 3 points.
pub fn exact_convex_polygon(ring: Vec<Vector>) -> Option<ConvexPolygon> {
    ConvexPolygon::from_convex_polyline_unmodified(ring)
}

/// Area of a ring, m², positive for counter-clockwise, computed about `origin` (pass a point
/// near the ring: shoelace products of large coordinates would lose the small area).
pub fn ring_area_about(ring: &[Vector], origin: Vector) -> Real {
    let n = ring.len();
    (0..n).map(|i| (ring[i] - origin).perp_dot(ring[(i + 1) % n] - origin)).sum::<Real>() / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: Real, y: Real) -> Vector {
        Vector::new(x, y)
    }

    #[test]
    fn clean_ring_drops_only_repeats_and_exactly_collinear_points() {
        let ring = [v(0.0, 0.0), v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(2.0, 1.0), v(1.0, 1.0 + 1e-9), v(0.0, 1.0)];
        // (1, 0) is exactly collinear; (1, 1 + 1e-9) turns by 2e-9 rad and must stay.
        assert_eq!(clean_ring(&ring), vec![v(0.0, 0.0), v(2.0, 0.0), v(2.0, 1.0), v(1.0, 1.0 + 1e-9), v(0.0, 1.0)]);
        // Wrap-around repeats and a collinear first vertex.
        let ring = [v(1.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0), v(0.0, 0.0), v(1.0, 0.0)];
        assert_eq!(clean_ring(&ring), vec![v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0), v(0.0, 0.0)]);
    }

    #[test]
    fn hull_keeps_nearly_straight_vertices() {
        // A 1 km chord with a 4 cm bump: parry's hull + polyline drops the bump.
        let pts = [v(-500.0, 0.0), v(500.0, 0.0), v(500.0, 1.0), v(0.0, 1.04), v(-500.0, 1.0), v(0.0, 0.5)];
        let hull = convex_hull(&pts);
        assert_eq!(hull, vec![v(-500.0, 0.0), v(500.0, 0.0), v(500.0, 1.0), v(0.0, 1.04), v(-500.0, 1.0)]);
        let parry = ConvexPolygon::from_convex_hull(&pts).unwrap();
        assert_eq!(parry.points().len(), 4, "parry drops the bump (if this fails, parry changed)");
        assert!((ring_area_about(&hull, v(0.0, 0.0)) - 1020.0).abs() < 1e-9);
    }
}
