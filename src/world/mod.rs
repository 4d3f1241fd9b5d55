//! The world: map bounds and obstacles as parry2d shapes, indexed by parry's BVH.
//!
//! Every obstacle becomes one or more convex parry parts: a circle is a `Ball`, a rectangle a
//! `Cuboid` at a pose, a convex polygon a `ConvexPolygon`, and a concave polygon the convex pieces
//! of an exact decomposition (ear clipping, then Hertel–Mehlhorn merging). The BVH is built over
//! the parts' AABBs, so a query costs what its neighbourhood holds, not what the map holds.

pub mod generate;

use crate::geometry::polygon::{
    clean_ring, exact_convex_polygon, is_strictly_convex_ccw, rectangle_corners, ring_area_about,
};
use crate::geometry::{Point, Pose, Real, Vector};
use crate::robot::Footprint;
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhNode, TraversalAction};
use parry2d_f64::query;
use parry2d_f64::shape::{Ball, ConvexPolygon, Cuboid, Segment, SharedShape, TriMesh};

/// An obstacle as the map describes it (m, rad).
#[derive(Debug, Clone, PartialEq)]
pub enum ObstacleShape {
    /// A disc.
    Circle {
        /// Centre, m.
        center: [Real; 2],
        /// Radius, m.
        radius: Real,
    },
    /// A simple polygon, convex or concave, either winding.
    Polygon {
        /// Vertices, m.
        vertices: Vec<[Real; 2]>,
    },
    /// A rectangle: centre, full width and height, and rotation.
    Rectangle {
        /// Centre, m.
        center: [Real; 2],
        /// Full width and height, m.
        size: [Real; 2],
        /// Rotation, rad.
        angle: Real,
    },
}

impl ObstacleShape {
    /// The schema name: `Circle`, `Polygon` or `Rectangle`.
    pub fn kind(&self) -> &'static str {
        match self {
            ObstacleShape::Circle { .. } => "Circle",
            ObstacleShape::Polygon { .. } => "Polygon",
            ObstacleShape::Rectangle { .. } => "Rectangle",
        }
    }

    /// Area, m².
    pub fn area(&self) -> Real {
        match self {
            ObstacleShape::Circle { radius, .. } => std::f64::consts::PI * radius * radius,
            ObstacleShape::Rectangle { size, .. } => size[0] * size[1],
            ObstacleShape::Polygon { vertices } => signed_area(vertices).abs(),
        }
    }
}

/// Signed area (positive for counter-clockwise), m²: [`crate::geometry::polygon::signed_area`].
pub use crate::geometry::polygon::signed_area;

/// One obstacle: its map description, convex parry parts, and the normalising scale of the
/// collision penalty.
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// The obstacle as given.
    pub shape: ObstacleShape,
    /// Normalising length of the penetration penalty, m: the radius for a circle (which makes the
    /// footprint-general penalty reduce to the paper's `max(0, 1 - d/r)` for a point robot), and
    /// the equivalent-area radius `sqrt(A/π)` for other shapes.
    pub scale: Real,
    /// World-space AABB.
    pub aabb: Aabb,
}

/// A convex part of an obstacle, the unit the BVH indexes.
#[derive(Clone)]
pub struct Part {
    /// Index of the obstacle this part belongs to.
    pub obstacle: usize,
    /// Pose of the shape in the world.
    pub pose: Pose,
    /// The convex shape.
    pub shape: SharedShape,
    /// `Some(radius)` when the part is a ball: the point-robot fast path uses it.
    pub ball_radius: Option<Real>,
}

/// Why an obstacle could not be built; the map loader adds the file and index.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleError {
    /// Index in the map's obstacle list.
    pub index: usize,
    /// What is wrong.
    pub message: String,
}

/// Axis-aligned map bounds, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
}

impl Bounds {
    /// Whether a point lies inside the closed box, with `tol` m of slack.
    pub fn contains(&self, p: Point, tol: Real) -> bool {
        p.x >= self.min.x - tol && p.x <= self.max.x + tol && p.y >= self.min.y - tol && p.y <= self.max.y + tol
    }

    /// Signed distance of an AABB to the outside of the bounds, m (negative when it sticks out).
    pub fn inner_margin(&self, aabb: &Aabb) -> Real {
        (aabb.mins.x - self.min.x)
            .min(aabb.mins.y - self.min.y)
            .min(self.max.x - aabb.maxs.x)
            .min(self.max.y - aabb.maxs.y)
    }
}

/// Map bounds plus obstacles, with a BVH over the obstacles' convex parts.
pub struct World {
    bounds: Bounds,
    obstacles: Vec<Obstacle>,
    parts: Vec<Part>,
    bvh: Bvh,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("bounds", &self.bounds)
            .field("obstacles", &self.obstacles.len())
            .field("parts", &self.parts.len())
            .finish()
    }
}

/// The nearest obstacle to a footprint, from [`World::clearance`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearance {
    /// Separation, m: 0 when touching or overlapping, at most the search radius.
    pub distance: Real,
    /// The obstacle, when one is within the search radius.
    pub obstacle: Option<usize>,
}

impl World {
    /// Builds a world. Obstacles must already be validated for finite numbers and positive sizes;
    /// polygons are checked here for simplicity and decomposed.
    ///
    /// # Errors
    /// An [`ObstacleError`] naming the first obstacle that cannot be built.
    pub fn new(bounds: Bounds, shapes: Vec<ObstacleShape>) -> Result<World, ObstacleError> {
        let mut obstacles = Vec::with_capacity(shapes.len());
        let mut parts = Vec::new();
        for (index, shape) in shapes.into_iter().enumerate() {
            let err = |message: String| ObstacleError { index, message };
            // Beyond this, f64 cannot resolve a millimetre (and a grid split of such a shape
            // would be astronomically large).
            let coords: Vec<Real> = match &shape {
                ObstacleShape::Circle { center, radius } => vec![center[0], center[1], *radius],
                ObstacleShape::Rectangle { center, size, .. } => vec![center[0], center[1], size[0], size[1]],
                ObstacleShape::Polygon { vertices } => vertices.iter().flatten().copied().collect(),
            };
            if let Some(v) = coords.iter().find(|v| !(v.abs() <= MAX_COORDINATE)) {
                return Err(err(format!("coordinate {v} is not within ±{MAX_COORDINATE:e} m")));
            }
            let first_part = parts.len();
            match &shape {
                ObstacleShape::Circle { center, radius } => parts.push(Part {
                    obstacle: index,
                    pose: Pose::new(Vector::new(center[0], center[1]), 0.0),
                    shape: SharedShape::new(Ball::new(*radius)),
                    ball_radius: Some(*radius),
                }),
                ObstacleShape::Rectangle { center, size, angle } if size[0].max(size[1]) <= BROAD_PHASE_CELL => parts
                    .push(Part {
                        obstacle: index,
                        pose: Pose::new(Vector::new(center[0], center[1]), *angle),
                        shape: SharedShape::new(Cuboid::new(Vector::new(size[0] / 2.0, size[1] / 2.0))),
                        ball_radius: None,
                    }),
                ObstacleShape::Rectangle { center, size, angle } => {
                    let corners = rectangle_corners(*center, *size, *angle);
                    for cell in split_into_cells(&corners).map_err(err)? {
                        parts.push(cell.into_part(index));
                    }
                }
                ObstacleShape::Polygon { vertices } => {
                    for piece in convex_decomposition(vertices).map_err(err)? {
                        for cell in split_into_cells(&piece).map_err(err)? {
                            parts.push(cell.into_part(index));
                        }
                    }
                }
            }
            // parry's GJK misjudges points inside a part thinner than about 1e-8 m (a probe on
            // the centre line of a 1e-8 m wall was given a clearance of 5e-9 m, so conservative
            // advancement crossed the wall). Such a part also gets its edges as segments, whose
            // distances parry computes exactly: a path into the part must cross one of them.
            let thin: Vec<Part> = parts[first_part..]
                .iter()
                .filter_map(|p| p.shape.as_convex_polygon().map(|c| (p.obstacle, c.points().to_vec())))
                // A crumb (all of it within 1e-9 m, as grid clipping can leave) is not long
                // enough for GJK's error to matter.
                .filter(|(_, ring)| convex_width(ring) < THIN_PART && convex_diameter(ring) > 1e-9)
                .flat_map(|(obstacle, ring)| {
                    (0..ring.len())
                        .map(|k| PieceShape::Segment(ring[k], ring[(k + 1) % ring.len()]).into_part(obstacle))
                        .collect::<Vec<_>>()
                })
                .collect();
            parts.extend(thin);
            let Some(aabb) =
                parts[first_part..].iter().map(|p| p.shape.compute_aabb(&p.pose)).reduce(|a, b| a.merged(&b))
            else {
                return Err(err(
                    "the shape is degenerate at this scale: its size vanishes next to its coordinates".into()
                ));
            };
            let scale = match &shape {
                ObstacleShape::Circle { radius, .. } => *radius,
                s => (s.area() / std::f64::consts::PI).sqrt(),
            };
            obstacles.push(Obstacle { shape, scale, aabb });
        }
        let aabbs: Vec<Aabb> = parts.iter().map(|p| p.shape.compute_aabb(&p.pose)).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
        let world = World { bounds, obstacles, parts, bvh };
        #[cfg(debug_assertions)]
        if let Err(e) = world.verify_parts() {
            panic!("World::new broke an invariant: {e}");
        }
        Ok(world)
    }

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
        let n = self.obstacles.len();
        let mut area = vec![0.0; n];
        let origin = |i: usize| self.obstacles[i].aabb.center();
        for part in &self.parts {
            area[part.obstacle] += if let Some(r) = part.ball_radius {
                std::f64::consts::PI * r * r
            } else if let Some(p) = part.shape.as_convex_polygon() {
                let ring: Vec<Vector> = p.points().iter().map(|q| part.pose.transform_point(*q)).collect();
                // About the part's own first vertex: shoelace products about a far point would
                // round to more than a sliver's whole area.
                let a = ring_area_about(&ring, ring[0]);
                // A clockwise part would be inside out for parry; a sliver's area may round to
                // a few ulps below zero.
                let aabb = &self.obstacles[part.obstacle].aabb;
                let reach = aabb.mins.abs().max(aabb.maxs.abs()).max_element();
                let perimeter: Real = (0..ring.len()).map(|k| (ring[(k + 1) % ring.len()] - ring[k]).length()).sum();
                if a < -64.0 * Real::EPSILON * reach * perimeter {
                    return Err(format!("obstacle {}: a part is clockwise (area {a} m²)", part.obstacle));
                }
                a
            } else if let Some(c) = part.shape.as_cuboid() {
                4.0 * c.half_extents.x * c.half_extents.y
            } else if part.shape.as_segment().is_some() {
                0.0
            } else {
                return Err(format!("obstacle {}: a part of an unexpected shape", part.obstacle));
            };
        }
        for (i, obstacle) in self.obstacles.iter().enumerate() {
            let o = origin(i);
            let (outline, expected): (Vec<Vector>, Real) = match &obstacle.shape {
                ObstacleShape::Circle { radius, .. } => (Vec::new(), std::f64::consts::PI * radius * radius),
                ObstacleShape::Rectangle { center, size, angle } => {
                    (rectangle_corners(*center, *size, *angle).to_vec(), size[0] * size[1])
                }
                ObstacleShape::Polygon { vertices } => {
                    let ring: Vec<Vector> = vertices.iter().map(|v| Vector::new(v[0], v[1])).collect();
                    let a = ring_area_about(&ring, o).abs();
                    (ring, a)
                }
            };
            let reach = obstacle.aabb.mins.abs().max(obstacle.aabb.maxs.abs()).max_element();
            let ulps = 64.0 * Real::EPSILON * reach;
            let perimeter: Real =
                (0..outline.len()).map(|k| (outline[(k + 1) % outline.len()] - outline[k]).length()).sum();
            let tol = 1e-12 * expected + ulps * perimeter;
            if (area[i] - expected).abs() > tol {
                return Err(format!(
                    "obstacle {i} ({}): its parts cover {} m², the obstacle has {expected} m² (tolerance {tol:e})",
                    obstacle.shape.kind(),
                    area[i]
                ));
            }
            for v in &outline {
                let mut best = Real::INFINITY;
                self.for_each_candidate(&Aabb::new(*v, *v).loosened(ulps), |part| {
                    if part.obstacle == i {
                        best = best.min(exact_distance(part, *v));
                    }
                });
                if !(best <= ulps) {
                    // Only parts within the tolerance are searched, so "how far" is not known.
                    return Err(format!(
                        "obstacle {i} ({}): vertex ({}, {}) lies on none of its parts (tolerance {ulps:e} m)",
                        obstacle.shape.kind(),
                        v.x,
                        v.y
                    ));
                }
            }
        }
        Ok(())
    }

    /// Map bounds.
    pub fn bounds(&self) -> Bounds {
        self.bounds
    }

    /// The obstacles, in map order.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The convex parts the BVH indexes.
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// Calls `f` with every part whose AABB meets `aabb` (BVH broad phase).
    #[inline]
    pub fn for_each_candidate(&self, aabb: &Aabb, mut f: impl FnMut(&Part)) {
        // A closure traversal rather than `intersect_aabb`: its iterator carries a 32-entry
        // stack that is copied on every query, which showed up in profiles of the hot loop.
        let query = BvhNode::leaf(*aabb, 0);
        self.bvh.traverse(|node| {
            if !node.intersects(&query) {
                return TraversalAction::Prune;
            }
            if let Some(leaf) = node.leaf_data() {
                f(&self.parts[leaf as usize]);
            }
            TraversalAction::Continue
        });
    }

    /// Whether the footprint at `pose` overlaps any obstacle.
    pub fn intersects(&self, footprint: &Footprint, pose: &Pose) -> bool {
        if footprint.is_point() {
            let p = pose.translation;
            let mut hit = false;
            self.for_each_candidate(&Aabb::new(p, p), |part| {
                hit |= part.shape.contains_point(&part.pose, p);
            });
            return hit;
        }
        footprint.parts().iter().any(|(local, shape)| {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose);
            let mut hit = false;
            self.for_each_candidate(&aabb, |part| {
                if !hit {
                    hit = query::intersection_test(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref())
                        .map(|r| r.intersecting)
                        .unwrap_or(true);
                }
            });
            hit
        })
    }

    /// Separation between the footprint at `pose` and the nearest obstacle, searched up to
    /// `search_radius` m (a result equal to `search_radius` means "at least that far").
    pub fn clearance(&self, footprint: &Footprint, pose: &Pose, search_radius: Real) -> Clearance {
        let mut best = Clearance { distance: search_radius, obstacle: None };
        if footprint.is_point() {
            let p = pose.translation;
            let aabb = Aabb::new(p, p).loosened(search_radius);
            self.for_each_candidate(&aabb, |part| {
                let d = match part.ball_radius {
                    Some(r) => ((p - part.pose.translation).length() - r).max(0.0),
                    None => part.shape.distance_to_point(&part.pose, p, true),
                };
                if d < best.distance {
                    best = Clearance { distance: d, obstacle: Some(part.obstacle) };
                }
            });
            return best;
        }
        for (local, shape) in footprint.parts() {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose).loosened(search_radius);
            self.for_each_candidate(&aabb, |part| {
                let d = query::distance(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref())
                    .map(|r| r.distance)
                    .unwrap_or(0.0);
                if d < best.distance {
                    best = Clearance { distance: d, obstacle: Some(part.obstacle) };
                }
            });
        }
        best
    }

    /// The deepest penetration of the footprint at `pose` into any obstacle, m (0 when clear),
    /// and that obstacle.
    pub fn penetration(&self, footprint: &Footprint, pose: &Pose) -> (Real, Option<usize>) {
        let mut best = (0.0, None);
        self.for_each_penetration(footprint, pose, 0.0, |part, depth| {
            if depth > best.0 {
                best = (depth, Some(part.obstacle));
            }
        });
        best
    }

    /// Calls `f(part, depth)` for every part that the footprint at `pose`, inflated by `margin`
    /// m, overlaps: `depth` is how far (m) the inflated footprint reaches into the part, i.e.
    /// `margin - signed_distance`. With `margin = 0` this is the penetration depth.
    #[inline]
    pub fn for_each_penetration(
        &self,
        footprint: &Footprint,
        pose: &Pose,
        margin: Real,
        mut f: impl FnMut(&Part, Real),
    ) {
        if footprint.is_point() {
            let p = pose.translation;
            let aabb = Aabb::new(p, p).loosened(margin);
            self.for_each_candidate(&aabb, |part| {
                let signed = match part.ball_radius {
                    Some(r) => (p - part.pose.translation).length() - r,
                    None => {
                        let proj = part.shape.project_point(&part.pose, p, false);
                        let d = (proj.point - p).length();
                        if proj.is_inside {
                            -d
                        } else {
                            d
                        }
                    }
                };
                if signed < margin {
                    f(part, margin - signed);
                }
            });
            return;
        }
        for (local, shape) in footprint.parts() {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose).loosened(margin);
            self.for_each_candidate(&aabb, |part| {
                if let Ok(Some(c)) =
                    query::contact(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref(), margin)
                {
                    if c.dist < margin {
                        f(part, margin - c.dist);
                    }
                }
            });
        }
    }

    /// Calls `f(part, depth)` for every part that the segment `a`–`b`, inflated by `margin` m,
    /// overlaps: `depth = margin − signed distance` (a point robot's swept term).
    #[inline]
    pub fn for_each_segment_penetration(&self, a: Point, b: Point, margin: Real, mut f: impl FnMut(&Part, Real)) {
        let aabb = Aabb::new(a.min(b), a.max(b)).loosened(margin);
        let segment = Segment::new(a, b);
        self.for_each_candidate(&aabb, |part| {
            let signed = match part.ball_radius {
                Some(r) => {
                    let c = part.pose.translation;
                    let ab = b - a;
                    let len2 = ab.length_squared();
                    let t = if len2 > 0.0 { ((c - a).dot(ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
                    (a + ab * t - c).length() - r
                }
                None => match query::contact(&Pose::IDENTITY, &segment, &part.pose, part.shape.as_ref(), margin) {
                    Ok(Some(c)) => c.dist,
                    _ => return,
                },
            };
            if signed < margin {
                f(part, margin - signed);
            }
        });
    }

    /// World AABB of the footprint at `pose` (a degenerate box for the point robot).
    pub fn footprint_aabb(footprint: &Footprint, pose: &Pose) -> Aabb {
        if footprint.is_point() {
            return Aabb::new(pose.translation, pose.translation);
        }
        footprint
            .parts()
            .iter()
            .map(|(local, shape)| shape.compute_aabb(&(*pose * *local)))
            .reduce(|a, b| a.merged(&b))
            .expect("non-point footprints have parts")
    }
}

/// Largest obstacle coordinate or size accepted, m.
pub const MAX_COORDINATE: Real = 1e7;

/// Largest extent, m, of a convex part before it is split along a grid for the broad phase.
///
/// An exact convex decomposition of a concave wall can contain slivers that span the whole map;
/// their AABBs overlap every query, so each sample would pay a narrow-phase test against most
/// of the wall. Splitting along a 2 m grid keeps the union exact and every AABB tight.
pub const BROAD_PHASE_CELL: Real = 2.0;

/// Distance from `p` to a part, m (0 inside), computed from its vertices and edges rather than
/// with parry's GJK, whose answer on a sliver 1e-12 m thick is off by about its thickness.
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

/// z component of `(b − a) × (p − a)`: non-negative when `p` is left of or on `a → b`.
fn turn_at(a: Vector, b: Vector, p: Vector) -> Real {
    (b - a).perp_dot(p - a)
}

/// Width below which a convex part also gets its edges as segment parts, m (see
/// [`World::new`]); parry's distances are exact to about 1e-15 m on parts 1e-6 m thick and
/// off by their whole thickness at 1e-8 m.
pub const THIN_PART: Real = 1e-6;

/// Width of a convex ring, m: the least, over its edges, of the farthest vertex from that
/// edge's line.
fn convex_width(ring: &[Vector]) -> Real {
    let n = ring.len();
    (0..n)
        .map(|k| {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            let e = b - a;
            let l = e.length();
            ring.iter().map(|p| e.perp_dot(*p - a).abs() / l).fold(0.0, Real::max)
        })
        .fold(Real::INFINITY, Real::min)
}

/// Largest extent of a ring along either axis, m.
fn convex_diameter(ring: &[Vector]) -> Real {
    let (lo, hi) = ring.iter().fold((ring[0], ring[0]), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    (hi - lo).max_element()
}

/// Largest vertex count of a concave polygon. Ear clipping and Hertel–Mehlhorn merging are
/// quadratic or worse in it (a 10,000-vertex comb took 17 s); convex polygons skip both and are
/// limited only by the map's file size.
pub const MAX_CONCAVE_VERTICES: usize = 2_000;

/// A convex piece of an obstacle before it becomes a [`Part`].
enum PieceShape {
    /// At least three vertices, kept exactly.
    Polygon(ConvexPolygon),
    /// A piece thinner than `f64` resolves: its vertices collapsed onto a segment, which is kept
    /// as an exact zero-width shape rather than dropped.
    Segment(Vector, Vector),
    /// A piece that collapsed onto one point (kept as a ball of radius 0).
    Point(Vector),
}

impl PieceShape {
    fn into_part(self, obstacle: usize) -> Part {
        let (pose, shape, ball_radius) = match self {
            PieceShape::Polygon(p) => (Pose::IDENTITY, SharedShape::new(p), None),
            PieceShape::Segment(a, b) => (Pose::IDENTITY, SharedShape::new(Segment::new(a, b)), None),
            PieceShape::Point(p) => (Pose::new(p, 0.0), SharedShape::new(Ball::new(0.0)), Some(0.0)),
        };
        Part { obstacle, pose, shape, ball_radius }
    }
}

/// A convex counter-clockwise ring as a piece that keeps every vertex (after [`clean_ring`]).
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
/// [`BROAD_PHASE_CELL`] grid; the union is the polygon itself. Every piece keeps its vertices
/// exactly (the clipped points are the exact crossings up to rounding); a piece that collapses
/// to a segment or a point is kept as one unless it lies on the cell's own edge, where the
/// neighbouring cell, clipped against the same line, holds it.
fn split_into_cells(points: &[Vector]) -> Result<Vec<PieceShape>, String> {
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
/// (`keep_above`) or ≤ `at`.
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
/// approximate (ear clipping, then Hertel–Mehlhorn merging, both on the input vertices).
fn convex_decomposition(vertices: &[[Real; 2]]) -> Result<Vec<Vec<Vector>>, String> {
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
            "a concave polygon may have at most {MAX_CONCAVE_VERTICES} vertices (its convex decomposition is \
             super-linear), this one has {}; split it into several polygons",
            pts.len()
        ));
    }
    let mesh = TriMesh::from_polygon(pts)
        .ok_or_else(|| "the polygon could not be triangulated (is it simple?)".to_string())?;
    let pieces = parry2d_f64::transformation::hertel_mehlhorn(mesh.vertices(), mesh.indices());
    if pieces.is_empty() {
        return Err("the polygon has no area".into());
    }
    Ok(pieces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::query::PointQuery;

    fn world(shapes: Vec<ObstacleShape>) -> World {
        let b = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
        World::new(b, shapes).unwrap()
    }

    #[test]
    fn concave_polygon_decomposes_exactly() {
        // An L shape: area 3, the notch (1.5, 1.5) is outside.
        let l = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
        let w = world(vec![ObstacleShape::Polygon { vertices: l.clone() }]);
        assert!(w.parts().len() >= 2);
        let fp = Footprint::point();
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
        let fp = Footprint::point();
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

    #[test]
    fn clearance_and_penetration_of_a_rectangle_footprint() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        let fp = Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [1.0, 0.5],
            yaw: 0.0,
        }])
        .unwrap();
        // Rectangle centred at x = 2: its near edge is at 1.5, 0.5 m from the circle.
        let c = w.clearance(&fp, &Pose::new(Vector::new(2.0, 0.0), 0.0), 5.0);
        assert!((c.distance - 0.5).abs() < 1e-9, "{c:?}");
        assert_eq!(c.obstacle, Some(0));
        // Turned by 90°, the near edge is at 2 - 0.25 = 1.75.
        let c = w.clearance(&fp, &Pose::new(Vector::new(2.0, 0.0), std::f64::consts::FRAC_PI_2), 5.0);
        assert!((c.distance - 0.75).abs() < 1e-9, "{c:?}");
        // Centred at x = 1.2: the edge at 0.7 is 0.3 deep.
        let (depth, which) = w.penetration(&fp, &Pose::new(Vector::new(1.2, 0.0), 0.0));
        assert!((depth - 0.3).abs() < 1e-9, "{depth}");
        assert_eq!(which, Some(0));
    }
}
