//! From obstacles to convex parts: exact decomposition and the broad-phase grid.
//!
//! parry's exact queries need convex shapes, and its BVH needs tight boxes. Two steps give both
//! without changing the union of what is blocked by a single point:
//!
//! 1. **Convex decomposition** ([`convex_decomposition`]). A convex polygon is kept as it is.
//!    A concave one is triangulated (constrained Delaunay) and the triangles merged back into
//!    convex pieces (Hertel–Mehlhorn), on the input vertices only, and the pieces are certified
//!    to tile the polygon exactly ([`crate::geometry::decompose`]).
//! 2. **Grid split** ([`split_into_cells`]). A piece larger than [`BROAD_PHASE_CELL`] is
//!    clipped against a grid (Sutherland–Hodgman, [`clip`]), so a long thin wall does not put
//!    one huge box in the BVH that every query overlaps. Clipped points are the exact crossings
//!    up to rounding; pieces that collapse to a segment or a point are kept as such (a sliver
//!    is still an obstacle), except on a cell's own edge, where the neighbour holds them.
//!
//! Pieces thinner than [`super::THIN_PART`] also get their edges as segments (see
//! `World::new`), because GJK is unreliable inside them.
//!
//! # Why exact
//!
//! The certifier proves a path clear of the *parts*, so the parts must cover the obstacle: a
//! piece that lost a vertex to rounding or simplification would leave a sliver of wall
//! uncovered, and a certified path could cross it. So nothing here approximates: vertices are
//! kept as given (only exact repeats and exactly collinear points are dropped), clipped points
//! are exact crossings, and degenerate pieces are kept as segments and points rather than
//! discarded. `World::verify_parts` checks the result.
//!
//! # Cost
//!
//! The decomposition is O(n log n) (about 0.5 s for 100,000 vertices), hence the generous
//! [`MAX_CONCAVE_VERTICES`]; convex polygons skip it. The grid has at most 64 cells a side,
//! so a 10 km wall gets 156 m cells rather than millions of 2 m ones.

use super::{signed_area, Part, BROAD_PHASE_CELL, MAX_CONCAVE_VERTICES};
use crate::geometry::decompose::convex_pieces;
use crate::geometry::polygon::{clean_ring, exact_convex_polygon, is_strictly_convex_ccw};
use crate::geometry::{Pose, Real, Vector};
use parry2d_f64::shape::{Ball, ConvexPolygon, Segment, SharedShape};

/// Width of a convex ring, m: the least, over its edges, of the farthest vertex from that
/// edge's line (the narrowest slot the ring would pass through). A part narrower than
/// [`super::THIN_PART`] also gets its edges as segment parts.
///
/// All pairs up to 64 vertices; above, rotating calipers: the farthest vertex from edge k
/// only moves forward as k does, so one sweep of O(n) finds every edge's. (All pairs on a
/// convex polygon of 100,000 vertices took seconds.) Rounding can stop the sweep on a vertex a
/// few ulps short of the farthest, which only errs towards calling a part thin.
pub(super) fn convex_width(ring: &[Vector]) -> Real {
    let n = ring.len();
    let dist = |k: usize, j: usize| {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        let e = b - a;
        e.perp_dot(ring[j % n] - a).abs() / e.length()
    };
    if n <= 64 {
        return (0..n).map(|k| (0..n).map(|j| dist(k, j)).fold(0.0, Real::max)).fold(Real::INFINITY, Real::min);
    }
    let mut j = 1;
    let mut width = Real::INFINITY;
    for k in 0..n {
        // At most one turn around per edge, so a plateau cannot loop.
        let stop = j + n;
        while j + 1 < stop && dist(k, j + 1) >= dist(k, j) {
            j += 1;
        }
        width = width.min(dist(k, j));
    }
    width
}

/// Largest extent of a ring along either axis, m: a crumb smaller than 1e-9 m needs no extra
/// edges, however thin.
pub(super) fn convex_diameter(ring: &[Vector]) -> Real {
    let (lo, hi) = ring.iter().fold((ring[0], ring[0]), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    (hi - lo).max_element()
}

/// A convex piece of an obstacle before it becomes a [`Part`]: what clipping and decomposition
/// produce, degenerate cases included, since a sliver too thin for a polygon is still wall.
pub(super) enum PieceShape {
    /// At least three vertices, kept exactly.
    Polygon(ConvexPolygon),
    /// A piece thinner than `f64` resolves: its vertices collapsed onto a segment, which is kept
    /// as an exact zero-width shape rather than dropped.
    Segment(Vector, Vector),
    /// A piece that collapsed onto one point (kept as a ball of radius 0).
    Point(Vector),
}

impl PieceShape {
    /// The part of obstacle `obstacle` this piece becomes. Polygons and segments keep world
    /// coordinates (identity pose); a point becomes a ball of radius 0 at it, which the point
    /// fast paths answer in closed form.
    pub(super) fn into_part(self, obstacle: usize) -> Part {
        let (pose, shape, ball_radius) = match self {
            PieceShape::Polygon(p) => (Pose::IDENTITY, SharedShape::new(p), None),
            PieceShape::Segment(a, b) => (Pose::IDENTITY, SharedShape::new(Segment::new(a, b)), None),
            PieceShape::Point(p) => (Pose::new(p, 0.0), SharedShape::new(Ball::new(0.0)), Some(0.0)),
        };
        Part { obstacle, pose, shape, ball_radius }
    }
}

/// A convex counter-clockwise ring as a piece that keeps every vertex (after [`clean_ring`]
/// drops repeats and collinear points): a polygon, or the segment or point it collapsed to.
///
/// parry's own `ConvexPolygon::from_convex_polyline` drops vertices it finds nearly collinear,
/// which on a long wall cuts a chord across a shallow peak; [`exact_convex_polygon`] keeps them.
///
/// # Errors
/// An empty ring, or an edge too short for its normal to be computed.
fn exact_piece(ring: &[Vector]) -> Result<PieceShape, String> {
    let ring = clean_ring(ring);
    match ring.len() {
        0 => Err("a convex piece of the obstacle is empty".into()),
        1 => Ok(PieceShape::Point(ring[0])),
        2 => Ok(PieceShape::Segment(ring[0], ring[1])),
        _ => {
            let first = ring[0];
            exact_convex_polygon(ring).map(PieceShape::Polygon).ok_or_else(|| {
                format!(
                    "a convex piece near ({}, {}) has an edge too short for f64 to give its normal \
                     (under about 1e-150 m); scale the obstacle or remove the vertex",
                    first.x, first.y
                )
            })
        }
    }
}

/// Splits a convex polygon (counter-clockwise) into the convex pieces it has in each cell of a
/// [`BROAD_PHASE_CELL`] grid over its bounding box; the union is the polygon itself. A polygon
/// that fits one cell is returned whole. Every piece keeps its vertices
/// exactly (the clipped points are the exact crossings up to rounding); a piece that collapses
/// to a segment or a point is kept as one unless it lies on the cell's own edge, where the
/// neighbouring cell, clipped against the same line, holds it.
pub(super) fn split_into_cells(points: &[Vector]) -> Result<Vec<PieceShape>, String> {
    let (mut lo, mut hi) = (points[0], points[0]);
    for p in points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    if (hi - lo).max_element() <= BROAD_PHASE_CELL {
        return Ok(vec![exact_piece(points)?]);
    }
    // At most 64 cells a side: a 10 km wall gets 156 m cells rather than millions of 2 m ones.
    let cells = |a: Real, b: Real| ((b - a) / BROAD_PHASE_CELL).ceil().clamp(1.0, 64.0) as usize;
    let (nx, ny) = (cells(lo.x, hi.x), cells(lo.y, hi.y));
    let (wx, wy) = ((hi.x - lo.x) / nx as Real, (hi.y - lo.y) / ny as Real);
    let mut out = Vec::new();
    for i in 0..nx {
        // Cell edges of the outermost cells are the polygon's own extremes, exactly.
        let x0 = if i == 0 { Real::NEG_INFINITY } else { lo.x + wx * i as Real };
        let x1 = if i + 1 == nx { Real::INFINITY } else { lo.x + wx * (i + 1) as Real };
        let column = clip(clip(points.to_vec(), 0, x0, true), 0, x1, false);
        if column.is_empty() {
            continue;
        }
        for j in 0..ny {
            let y0 = if j == 0 { Real::NEG_INFINITY } else { lo.y + wy * j as Real };
            let y1 = if j + 1 == ny { Real::INFINITY } else { lo.y + wy * (j + 1) as Real };
            let cell = clean_ring(&clip(clip(column.clone(), 1, y0, true), 1, y1, false));
            if cell.is_empty() {
                continue;
            }
            if cell.len() <= 2 {
                // A segment or point on one of this cell's clipping lines is also in the
                // neighbour across that line (both keep the closed half-plane).
                let on = |axis: usize, at: Real| cell.iter().all(|p| p[axis] == at);
                if on(0, x0) || on(0, x1) || on(1, y0) || on(1, y1) {
                    continue;
                }
            }
            out.push(exact_piece(&cell)?);
        }
    }
    if out.is_empty() {
        return Ok(vec![exact_piece(points)?]);
    }
    Ok(out)
}

/// Sutherland–Hodgman: keeps the part of a convex polygon with coordinate `axis` ≥ `at`
/// (`keep_above`) or ≤ `at`. An infinite `at` keeps everything.
///
/// Each edge a → b contributes a when a is kept, and the crossing with the line when a and b
/// are on different sides. The crossing's clipped coordinate is set to `at` exactly, so the
/// two cells on either side of a grid line share their vertices bit for bit and no gap opens
/// between them.
fn clip(poly: Vec<Vector>, axis: usize, at: Real, keep_above: bool) -> Vec<Vector> {
    if !at.is_finite() || poly.is_empty() {
        return poly;
    }
    let inside = |p: &Vector| if keep_above { p[axis] >= at } else { p[axis] <= at };
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (ia, ib) = (inside(&a), inside(&b));
        if ia {
            out.push(a);
        }
        if ia != ib {
            let t = (at - a[axis]) / (b[axis] - a[axis]);
            let mut q = a + (b - a) * t;
            q[axis] = at;
            out.push(q);
        }
    }
    // Only exact repeats (clipping through a vertex) are dropped: a tolerance here would merge
    // the two sides of a thin sliver and lose it.
    out.dedup();
    if out.len() > 1 && out[0] == out[out.len() - 1] {
        out.pop();
    }
    out
}

/// Splits a simple polygon (either winding) into convex counter-clockwise rings: exact, not
/// approximate (a constrained Delaunay triangulation merged by Hertel–Mehlhorn, both on the
/// input vertices, and the exact cover certificate of [`crate::geometry::decompose`]). A
/// polygon that is already strictly convex is returned as it is.
///
/// # Errors
/// No area (collinear or repeated vertices), more than [`MAX_CONCAVE_VERTICES`] vertices when
/// concave, or a ring that cannot be triangulated (it crosses itself).
pub(super) fn convex_decomposition(vertices: &[[Real; 2]]) -> Result<Vec<Vec<Vector>>, String> {
    let mut pts: Vec<Vector> = vertices.iter().map(|v| Vector::new(v[0], v[1])).collect();
    if signed_area(vertices) < 0.0 {
        pts.reverse();
    }
    let pts = clean_ring(&pts);
    if pts.len() < 3 {
        return Err("the polygon has no area: its vertices are collinear or repeated".into());
    }
    if is_strictly_convex_ccw(&pts) {
        return Ok(vec![pts]);
    }
    if pts.len() > MAX_CONCAVE_VERTICES {
        return Err(format!(
            "a concave polygon may have at most {MAX_CONCAVE_VERTICES} vertices, this one has {}; split it into \
             several polygons",
            pts.len()
        ));
    }
    let pieces = convex_pieces(&pts)?;
    Ok(pieces.into_iter().map(|piece| piece.into_iter().map(|i| pts[i as usize]).collect()).collect())
}

#[cfg(test)]
mod tests {
    use super::super::tests::world;
    use super::super::*;
    use super::*;
    use parry2d_f64::query::PointQuery;
    use parry2d_f64::shape::Cuboid;

    /// The query body of a point robot: no parts.
    const POINT: &[(Pose, SharedShape)] = &[];

    /// Rotating calipers give the all-pairs width on random convex rings of 65 to 2,000
    /// vertices (ellipses at random angles, which have no parallel edges to tie on).
    #[test]
    fn calipers_width_matches_all_pairs() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
        for _ in 0..40 {
            let n = rng.random_range(65..2000);
            let (a, b, t) = (rng.random_range(0.1..5.0), rng.random_range(1e-7..5.0), rng.random_range(0.0..3.0));
            let mut angles: Vec<Real> = (0..n).map(|_| rng.random_range(0.0..std::f64::consts::TAU)).collect();
            angles.sort_by(Real::total_cmp);
            let ring: Vec<Vector> =
                angles.iter().map(|&u| Vector::new(a * u.cos(), b * u.sin()).rotate(Vector::from_angle(t))).collect();
            let ring = clean_ring(&ring);
            let brute = (0..ring.len())
                .map(|k| {
                    let (p, q) = (ring[k], ring[(k + 1) % ring.len()]);
                    ring.iter().map(|r| (q - p).perp_dot(*r - p).abs() / (q - p).length()).fold(0.0, Real::max)
                })
                .fold(Real::INFINITY, Real::min);
            let fast = convex_width(&ring);
            assert!((fast - brute).abs() <= 1e-12 * brute.max(1.0), "{fast} vs {brute} ({n} vertices)");
        }
    }

    /// An L shape becomes at least two convex parts whose union is the L: the notch is free,
    /// both arms are blocked, whichever way the vertices wind.
    #[test]
    fn concave_polygon_decomposes_exactly() {
        // An L shape: area 3, the notch (1.5, 1.5) is outside.
        let l = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
        let w = world(vec![ObstacleShape::Polygon { vertices: l.clone() }]);
        assert!(w.parts().len() >= 2);
        let fp = POINT;
        let at = |x, y| Pose::new(Vector::new(x, y), 0.0);
        assert!(w.intersects(&fp, &at(0.5, 1.5)));
        assert!(w.intersects(&fp, &at(1.5, 0.5)));
        assert!(!w.intersects(&fp, &at(1.5, 1.5)));
        // Clockwise input gives the same world.
        let mut cw = l;
        cw.reverse();
        let w2 = world(vec![ObstacleShape::Polygon { vertices: cw }]);
        assert!(!w2.intersects(&fp, &at(1.5, 1.5)));
        assert!(w2.intersects(&fp, &at(0.5, 0.5)));
    }

    /// A 9 m rotated wall and a 12 m concave U are split into cells no larger than the grid,
    /// and a dense grid of probe points finds exactly the points of the unsplit shapes blocked.
    #[test]
    fn large_parts_are_split_for_the_broad_phase_without_changing_the_union() {
        // A 9 m × 1 m rotated wall and a concave 12 m U: every part fits a grid cell, and point
        // membership agrees with the unsplit shapes on a dense grid.
        let wall = ObstacleShape::Rectangle { center: [0.0, 0.0], size: [9.0, 1.0], angle: 0.4 };
        let u = vec![
            [-6.0, -6.0],
            [6.0, -6.0],
            [6.0, 6.0],
            [4.0, 6.0],
            [4.0, -4.0],
            [-4.0, -4.0],
            [-4.0, 6.0],
            [-6.0, 6.0],
        ];
        let w = world(vec![wall, ObstacleShape::Polygon { vertices: u.clone() }]);
        assert!(w.parts().len() > 10);
        for p in w.parts() {
            let a = p.shape.compute_aabb(&p.pose);
            assert!((a.maxs - a.mins).max_element() <= BROAD_PHASE_CELL + 1e-9);
        }
        let fp = POINT;
        let rect = Cuboid::new(Vector::new(4.5, 0.5));
        let rect_pose = Pose::new(Vector::ZERO, 0.4);
        let u_pts: Vec<Vector> = u.iter().map(|v| Vector::new(v[0], v[1])).collect();
        let in_u = |p: Vector| {
            // Ray casting on the outline.
            let mut inside = false;
            for i in 0..u_pts.len() {
                let (a, b) = (u_pts[i], u_pts[(i + 1) % u_pts.len()]);
                if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
                    inside = !inside;
                }
            }
            inside
        };
        for i in 0..=150 {
            for j in 0..=150 {
                let p = Vector::new(-7.0 + 14.0 * i as Real / 150.0 + 1e-4, -7.0 + 14.0 * j as Real / 150.0 + 1e-4);
                let truth = rect.contains_point(&rect_pose, p) || in_u(p);
                assert_eq!(w.intersects(&fp, &Pose::new(p, 0.0)), truth, "at {p:?}");
            }
        }
    }
}
