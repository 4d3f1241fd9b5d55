//! The invariant that the convex parts are exactly the obstacles, checked.
//!
//! Decomposition and grid clipping are exact in exact arithmetic, and in floating point they
//! must stay so to rounding: a lost vertex would be a chord cut across a wall, which a path could
//! slip through. [`World::verify_parts`] checks two necessary conditions independently of the
//! code that built the parts:
//!
//! - **area**: the parts' areas add up to the obstacle's, to rounding;
//! - **vertices**: every vertex of the obstacle lies on one of its parts: it is a corner of one,
//!   bit for bit (a hash look-up), or within rounding of one by an exact distance
//!   ([`exact_distance`]), not by GJK.
//!
//! Together they catch a dropped vertex, a dropped part and a duplicated one. Debug builds run
//! it after every `World::new`.
//!
//! These are necessary conditions on the final parts, after the grid split moved points by
//! rounding. The step before it, a concave polygon's convex pieces, has a proof instead:
//! [`certify_cover`](crate::geometry::decompose::certify_cover) checks exactly, on every build,
//! that the pieces tile the polygon (no gap, no overlap) before they are split.
//!
//! # Cost
//!
//! O(n log n) in the parts and vertices: the areas are one pass, and a vertex is first looked
//! up among the parts' corners (a hash set; the decomposition keeps vertices bit for bit), so
//! only the few that are no part's corner pay a BVH query and exact distances. A
//! 100,000-vertex polygon takes about 50 ms.
//!
//! # Tolerances
//!
//! Exactness can only be asked "to rounding", and rounding scales with the coordinates, not
//! with the obstacle: a 1 mm sliver at x = 10 km carries the error of 10 km numbers. So both
//! checks measure in ulps of the obstacle's *reach* (its largest coordinate), 64 of them:
//!
//! - a vertex must lie within `64 ε reach` of a part;
//! - the areas must agree to `1e-12` of the area plus `64 ε reach` times the perimeter, the
//!   area of a band one tolerance wide along every edge, which is what moving each vertex by
//!   that much can change.
//!
//! Areas are shoelace sums about a point of the ring itself, never about the origin: about a
//! far origin the products cancel catastrophically and round to more than a sliver's area.

use super::{ObstacleShape, Part, World};
use crate::geometry::polygon::{rectangle_corners, ring_area_about};
use crate::geometry::{Point, Real, Vector};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use std::collections::HashSet;

impl World {
    /// Checks that the convex parts are exactly the obstacles, as [`World::new`] does in debug
    /// builds: for every obstacle, the parts' total area equals the obstacle's area, and every
    /// vertex of the obstacle (a rectangle's corners, a polygon's vertices) lies on a part, both
    /// to floating-point rounding (a few ulps of the obstacle's coordinates, times its perimeter
    /// for the area). Together they catch a dropped vertex (a chord cut across a curved wall)
    /// and a dropped or duplicated part.
    ///
    /// # Errors
    /// A description of the first obstacle that breaks an invariant, and by how much.
    pub fn verify_parts(&self) -> Result<(), String> {
        let mut area = vec![0.0; self.obstacles.len()];
        for part in &self.parts {
            area[part.obstacle] += self.part_area(part)?;
        }
        let corners = self.part_corners();
        for (i, covered) in area.into_iter().enumerate() {
            self.verify_obstacle(i, covered, &corners)?;
        }
        Ok(())
    }

    /// Every corner of every polygon and segment part, with its obstacle: a vertex of the
    /// obstacle found here lies on a part exactly, with no distance to compute. The
    /// decomposition keeps the input vertices bit for bit, so this answers almost every vertex
    /// in O(1); the rest (points [`clean_ring`](crate::geometry::polygon::clean_ring) dropped as
    /// collinear, rectangle corners) take the measured path. Without it, a vertex of a
    /// 100,000-vertex polygon met every part whose box holds it, at O(part size) each.
    fn part_corners(&self) -> HashSet<(usize, [u64; 2])> {
        let mut corners = HashSet::new();
        for part in &self.parts {
            let mut add = |p: Vector| corners.insert((part.obstacle, bits(p)));
            if let Some(c) = part.shape.as_convex_polygon() {
                c.points().iter().for_each(|q| _ = add(part.pose.transform_point(*q)));
            } else if let Some(s) = part.shape.as_segment() {
                add(part.pose.transform_point(s.a));
                add(part.pose.transform_point(s.b));
            }
        }
        corners
    }

    /// The area of one part, m² (0 for a segment).
    ///
    /// # Errors
    /// A clockwise polygon (parry would treat it as inside out), or a shape no part should be.
    fn part_area(&self, part: &Part) -> Result<Real, String> {
        if let Some(r) = part.ball_radius {
            return Ok(std::f64::consts::PI * r * r);
        }
        if let Some(c) = part.shape.as_cuboid() {
            return Ok(4.0 * c.half_extents.x * c.half_extents.y);
        }
        if part.shape.as_segment().is_some() {
            return Ok(0.0);
        }
        let Some(p) = part.shape.as_convex_polygon() else {
            return Err(format!("obstacle {}: a part of an unexpected shape", part.obstacle));
        };
        let ring: Vec<Vector> = p.points().iter().map(|q| part.pose.transform_point(*q)).collect();
        // About the part's own first vertex: shoelace products about a far point would round to
        // more than a sliver's whole area.
        let a = ring_area_about(&ring, ring[0]);
        // A sliver's area may round to a few ulps below zero; more than that is clockwise.
        let aabb = &self.obstacles[part.obstacle].aabb;
        let reach = aabb.mins.abs().max(aabb.maxs.abs()).max_element();
        if a < -64.0 * Real::EPSILON * reach * perimeter(&ring) {
            return Err(format!("obstacle {}: a part is clockwise (area {a} m²)", part.obstacle));
        }
        Ok(a)
    }

    /// Checks obstacle `i` against the area `covered` (m²) by its parts, and its vertices
    /// against the parts themselves.
    fn verify_obstacle(&self, i: usize, covered: Real, corners: &HashSet<(usize, [u64; 2])>) -> Result<(), String> {
        let obstacle = &self.obstacles[i];
        let (outline, expected): (Vec<Vector>, Real) = match &obstacle.shape {
            ObstacleShape::Circle { radius, .. } => (Vec::new(), std::f64::consts::PI * radius * radius),
            ObstacleShape::Rectangle { center, size, angle } => {
                (rectangle_corners(*center, *size, *angle).to_vec(), size[0] * size[1])
            }
            ObstacleShape::Polygon { vertices } => {
                let ring: Vec<Vector> = vertices.iter().map(|v| Vector::new(v[0], v[1])).collect();
                let a = ring_area_about(&ring, obstacle.aabb.center()).abs();
                (ring, a)
            }
        };
        let reach = obstacle.aabb.mins.abs().max(obstacle.aabb.maxs.abs()).max_element();
        let ulps = 64.0 * Real::EPSILON * reach;
        let tol = 1e-12 * expected + ulps * perimeter(&outline);
        let kind = obstacle.shape.kind();
        if (covered - expected).abs() > tol {
            return Err(format!(
                "obstacle {i} ({kind}): its parts cover {covered} m², the obstacle has {expected} m² (tolerance {tol:e})"
            ));
        }
        for v in &outline {
            if corners.contains(&(i, bits(*v))) {
                continue;
            }
            let mut best = Real::INFINITY;
            self.for_each_candidate(&Aabb::new(*v, *v).loosened(ulps), |part| {
                if part.obstacle == i {
                    best = best.min(exact_distance(part, *v));
                }
            });
            if !(best <= ulps) {
                // Only parts within the tolerance are searched, so "how far" is not known.
                return Err(format!(
                    "obstacle {i} ({kind}): vertex ({}, {}) lies on none of its parts (tolerance {ulps:e} m)",
                    v.x, v.y
                ));
            }
        }
        Ok(())
    }
}

/// A point's coordinates as bits, with −0 read as +0 so equal points get equal keys.
fn bits(p: Vector) -> [u64; 2] {
    [(p.x + 0.0).to_bits(), (p.y + 0.0).to_bits()]
}

/// The perimeter of a closed ring, m (0 for no points).
fn perimeter(ring: &[Vector]) -> Real {
    (0..ring.len()).map(|k| (ring[(k + 1) % ring.len()] - ring[k]).length()).sum()
}

/// Distance from `p` to a part, m (0 inside), computed from its vertices and edges rather than
/// with parry's GJK, whose answer on a sliver 1e-12 m thick is off by about its thickness.
///
/// Inside a convex ring means left of or on every edge (counter-clockwise winding); outside,
/// the distance is the least distance to an edge segment. A cuboid is its four corners as a
/// ring, a ball its centre distance less the radius.
fn exact_distance(part: &Part, p: Point) -> Real {
    let seg = |a: Vector, b: Vector| {
        let ab = b - a;
        let l2 = ab.length_squared();
        let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
        (a + ab * t - p).length()
    };
    let ring = |pts: Vec<Vector>| {
        let n = pts.len();
        let inside = (0..n).all(|k| turn_at(pts[k], pts[(k + 1) % n], p) >= 0.0);
        if inside {
            0.0
        } else {
            (0..n).map(|k| seg(pts[k], pts[(k + 1) % n])).fold(Real::INFINITY, Real::min)
        }
    };
    if let Some(r) = part.ball_radius {
        ((p - part.pose.translation).length() - r).max(0.0)
    } else if let Some(c) = part.shape.as_convex_polygon() {
        ring(c.points().iter().map(|q| part.pose.transform_point(*q)).collect())
    } else if let Some(c) = part.shape.as_cuboid() {
        let h = c.half_extents;
        let local = [Vector::new(-h.x, -h.y), Vector::new(h.x, -h.y), h, Vector::new(-h.x, h.y)];
        ring(local.iter().map(|q| part.pose.transform_point(*q)).collect())
    } else if let Some(s) = part.shape.as_segment() {
        seg(part.pose.transform_point(s.a), part.pose.transform_point(s.b))
    } else {
        Real::INFINITY
    }
}

/// z component of `(b − a) × (p − a)`: non-negative when `p` is left of or on `a → b`, m².
///
/// For a counter-clockwise convex ring, a point is inside exactly when this is non-negative
/// for every edge; exact for points on an edge up to the rounding of one product.
fn turn_at(a: Vector, b: Vector, p: Vector) -> Real {
    (b - a).perp_dot(p - a)
}

#[cfg(test)]
mod tests {
    //! Each invariant fails on a world built to break it: the parts parry's own polygon
    //! constructor makes (it drops a shallow peak), a missing part, a part moved by 1 mm.

    use super::super::parts::split_into_cells;
    use super::super::*;
    use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
    use parry2d_f64::shape::ConvexPolygon;

    /// A 1 km wall with a 4 cm peak: the exact parts pass; the chord parry cuts under the peak
    /// loses 20 m², a missing grid part loses area too, and a part moved by 1 mm keeps the
    /// area but leaves a corner uncovered.
    #[test]
    fn the_invariant_check_catches_a_lost_vertex_and_a_lost_part() {
        let peak = vec![[-500.0, 0.0], [500.0, 0.0], [500.0, 1.0], [0.0, 1.04], [-500.0, 1.0]];
        let b = Bounds { min: Vector::new(-600.0, -600.0), max: Vector::new(600.0, 600.0) };
        let good = World::new(b, vec![ObstacleShape::Polygon { vertices: peak.clone() }]).unwrap();
        assert_eq!(good.verify_parts(), Ok(()));
        // The same obstacle with the parts parry's `from_convex_polyline` makes (peak dropped).
        let pts: Vec<Vector> = peak.iter().map(|v| Vector::new(v[0], v[1])).collect();
        let chord: Vec<Part> = split_into_cells(ConvexPolygon::from_convex_polyline(pts).unwrap().points())
            .unwrap()
            .into_iter()
            .map(|c| c.into_part(0))
            .collect();
        let rebuilt = |parts: Vec<Part>| {
            let aabbs: Vec<Aabb> = parts.iter().map(|p| p.shape.compute_aabb(&p.pose)).collect();
            let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
            World { bounds: b, obstacles: good.obstacles.clone(), parts, bvh }
        };
        let e = rebuilt(chord).verify_parts().unwrap_err();
        assert!(e.contains("obstacle 0 (Polygon): its parts cover 1000 m², the obstacle has 1020"), "{e}");
        // All vertices kept but one grid part missing.
        let mut parts = good.parts.clone();
        parts.remove(parts.len() / 2);
        let e = rebuilt(parts).verify_parts().unwrap_err();
        assert!(e.contains("obstacle 0 (Polygon): its parts cover"), "{e}");
        // A vertex off the parts while the area matches: a rectangle's part moved by 1 mm.
        let r = ObstacleShape::Rectangle { center: [0.0, 0.0], size: [1.0, 1.0], angle: 0.0 };
        let w = World::new(b, vec![r]).unwrap();
        let mut parts = w.parts.clone();
        parts[0].pose = Pose::new(Vector::new(1e-3, 0.0), 0.0);
        let moved = World { obstacles: w.obstacles.clone(), ..rebuilt(parts) };
        let e = moved.verify_parts().unwrap_err();
        assert!(e.contains("vertex (-0.5, -0.5) lies on none of its parts"), "{e}");
    }
}
