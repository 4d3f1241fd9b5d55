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
use std::f64::consts::{PI, TAU};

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

/// The convex hull of `points`, counter-clockwise from the lowest-x point, without repeated or
/// collinear points (Andrew's monotone chain).
///
/// A point is left out only when its `f64` orientation test ([`turn`] ≤ 0) says it is inside or
/// exactly on the hull, so the hull never cuts off a point that lies outside by more than
/// rounding: unlike parry's `convex_hull` + `from_convex_polyline`, no nearly-straight vertex
/// is dropped. Points exactly on an edge are dropped, which is what both of its uses want: an
/// exact parry polygon needs no zero-length or straight corners, and a footprint outline is
/// cleaner without them (the URDF loader's own hull, now this one, did the same).
///
/// ```
/// use slimepath::geometry::polygon::convex_hull;
/// use slimepath::geometry::Vector;
///
/// let v = |x, y| Vector::new(x, y);
/// // (1, 0) lies on an edge and (1, 1) inside: both go.
/// let hull = convex_hull(&[v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(1.0, 1.0), v(0.0, 2.0)]);
/// assert_eq!(hull, [v(0.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0)]);
/// ```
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

/// [`convex_hull`] of coordinate pairs, as coordinate pairs (the form footprints and maps
/// store polygons in).
pub fn convex_hull_xy(points: &[[Real; 2]]) -> Vec<[Real; 2]> {
    let v: Vec<Vector> = points.iter().map(|p| Vector::new(p[0], p[1])).collect();
    convex_hull(&v).iter().map(|p| [p.x, p.y]).collect()
}

/// A parry convex polygon with exactly the given vertices (a clean, convex, counter-clockwise
/// ring of at least 3 points). `None` when an edge is so short that its normal cannot be
/// computed (under about 1e-154 m) or the ring has fewer than 3 points.
pub fn exact_convex_polygon(ring: Vec<Vector>) -> Option<ConvexPolygon> {
    ConvexPolygon::from_convex_polyline_unmodified(ring)
}

/// Signed area of a polygon given as coordinate pairs, m²: positive when its vertices run
/// counter-clockwise, negative clockwise, about zero for a degenerate one. The last vertex is
/// joined to the first.
///
/// ```
/// use slimepath::geometry::polygon::signed_area;
///
/// let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// assert_eq!(signed_area(&square), 4.0);
/// let clockwise: Vec<[f64; 2]> = square.iter().rev().copied().collect();
/// assert_eq!(signed_area(&clockwise), -4.0);
/// ```
pub fn signed_area(v: &[[Real; 2]]) -> Real {
    shoelace(v.len(), |i| v[i], [0.0, 0.0])
}

/// Area of a ring, m², positive for counter-clockwise, computed about `origin` (pass a point
/// near the ring: shoelace products of large coordinates would lose the small area).
pub fn ring_area_about(ring: &[Vector], origin: Vector) -> Real {
    shoelace(ring.len(), |i| [ring[i].x, ring[i].y], [origin.x, origin.y])
}

/// The shoelace formula about `o`: half the sum of the cross products of consecutive vertices
/// taken relative to `o` (which is exact to subtract when `o` is zero, so [`signed_area`] is
/// the plain formula bit for bit).
fn shoelace(n: usize, at: impl Fn(usize) -> [Real; 2], o: [Real; 2]) -> Real {
    (0..n)
        .map(|i| {
            let (a, b) = (at(i), at((i + 1) % n));
            let (ax, ay, bx, by) = (a[0] - o[0], a[1] - o[1], b[0] - o[0], b[1] - o[1]);
            ax * by - ay * bx
        })
        .sum::<Real>()
        / 2.0
}

/// The corners of a rectangle of full `size` (m) centred at `center` and turned by `angle`
/// (rad), counter-clockwise from the corner at (−x, −y) in its own frame. Maps, footprints,
/// the lower bound and the pictures all take a rectangle's corners from here, so they agree
/// to the bit on where its edges are.
///
/// ```
/// use slimepath::geometry::polygon::rectangle_corners;
///
/// let c = rectangle_corners([1.0, 2.0], [4.0, 2.0], 0.0);
/// assert_eq!([c[0].x, c[0].y, c[2].x, c[2].y], [-1.0, 1.0, 3.0, 3.0]);
/// ```
pub fn rectangle_corners(center: [Real; 2], size: [Real; 2], angle: Real) -> [Vector; 4] {
    let (s, c) = angle.sin_cos();
    let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
    [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        .map(|(x, y)| Vector::new(center[0] + c * x - s * y, center[1] + s * x + c * y))
}

/// The `n` vertices of the regular polygon inscribed in the circle of radius `r` (m) about
/// `center`, counter-clockwise from angle 0: the polygon lies *inside* the circle, its
/// vertices on it. For drawing.
pub fn regular_polygon(center: [Real; 2], r: Real, n: usize) -> impl Iterator<Item = [Real; 2]> {
    (0..n).map(move |i| {
        let t = i as Real * TAU / n as Real;
        [center[0] + r * t.cos(), center[1] + r * t.sin()]
    })
}

/// The `n` vertices of the regular polygon circumscribing the circle of radius `r` (m) about
/// `center`: its edges touch the circle, so it *contains* the disc, at vertex radius
/// r / cos(π/n). Where a disc must be covered by a polygon (a swept outline, a convex cover, a
/// Nav2 footprint), this is the polygon.
///
/// ```
/// use slimepath::geometry::polygon::circumscribed_polygon;
///
/// let square: Vec<[f64; 2]> = circumscribed_polygon([0.0, 0.0], 1.0, 4).collect();
/// // The vertices of the square around the unit circle are √2 from the centre.
/// assert!(square.iter().all(|v| (v[0].hypot(v[1]) - 2f64.sqrt()).abs() < 1e-12));
/// ```
pub fn circumscribed_polygon(center: [Real; 2], r: Real, n: usize) -> impl Iterator<Item = [Real; 2]> {
    regular_polygon(center, r / (PI / n as Real).cos(), n)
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
