//! The world: map bounds and obstacles as parry2d shapes, indexed by parry's BVH.
//!
//! A map describes obstacles as circles, rectangles and polygons ([`ObstacleShape`]). The world
//! turns each into one or more convex parry *parts* ([`Part`]), because every fast, exact
//! query parry has (distance, contact, intersection) works on convex shapes:
//!
//! - a circle is a `Ball`, a small rectangle a `Cuboid` at a pose;
//! - a convex polygon is a `ConvexPolygon`, and a concave polygon the convex pieces of an exact
//!   decomposition (a constrained Delaunay triangulation, then Hertel–Mehlhorn merging, in
//!   O(n log n), certified exactly by [`crate::geometry::decompose::certify_cover`]), keeping
//!   every input vertex;
//! - pieces larger than [`BROAD_PHASE_CELL`] are split along a grid, so no part's bounding box
//!   spans the map (see the `parts` module).
//!
//! The BVH is built over the parts' AABBs, so a query costs what its neighbourhood holds, not
//! what the map holds. The queries ([`World::clearance`], [`World::intersects`],
//! [`World::penetration`], and the callbacks the objective uses) take any rigid
//! [`Body`](crate::geometry::body::Body) at a [`Pose`]: the world knows shapes, not robots. A
//! body without parts is a point, answered by exact point queries.
//!
//! Debug builds check after every [`World::new`] that the parts are exactly the obstacles
//! ([`World::verify_parts`]).
//!
//! ```
//! use parry2d_f64::shape::{Cuboid, SharedShape};
//! use slimepath::geometry::{Pose, Vector};
//! use slimepath::world::{Bounds, ObstacleShape, World};
//!
//! let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(10.0, 10.0) };
//! let world = World::new(
//!     bounds,
//!     vec![
//!         ObstacleShape::Circle { center: [3.0, 5.0], radius: 1.0 },
//!         // An L-shaped wall: concave, so it becomes several convex parts.
//!         ObstacleShape::Polygon { vertices: vec![[6.0, 2.0], [9.0, 2.0], [9.0, 3.0], [7.0, 3.0], [7.0, 8.0], [6.0, 8.0]] },
//!     ],
//! )
//! .unwrap();
//! assert_eq!(world.obstacles().len(), 2);
//! assert!(world.parts().len() > 2);
//!
//! // A point 1.5 m from the circle's centre is 0.5 m from it.
//! let point: &[(Pose, SharedShape)] = &[];
//! let c = world.clearance(point, &Pose::new(Vector::new(4.5, 5.0), 0.0), 2.0);
//! assert!((c.distance - 0.5).abs() < 1e-12);
//! assert_eq!(c.obstacle, Some(0));
//!
//! // A 2 m x 1 m box there overlaps it: its near edge is 0.5 m inside.
//! let boxed = [(Pose::IDENTITY, SharedShape::new(Cuboid::new(Vector::new(1.0, 0.5))))];
//! let pose = Pose::new(Vector::new(4.5, 5.0), 0.0);
//! assert!(world.intersects(&boxed[..], &pose));
//! let (depth, obstacle) = world.penetration(&boxed[..], &pose);
//! assert!((depth - 0.5).abs() < 1e-9 && obstacle == Some(0));
//! ```

pub mod generate;
mod parts;
mod query;
mod verify;

use crate::geometry::polygon::rectangle_corners;
use crate::geometry::{Point, Pose, Real, Vector};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::shape::{Ball, Cuboid, SharedShape};
use parts::{convex_decomposition, convex_diameter, convex_width, split_into_cells, PieceShape};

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

/// Map bounds plus obstacles, with a BVH over the obstacles' convex parts. See the module docs
/// for what it answers and an example.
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
    /// Builds a world: each obstacle's convex parts (see the module docs), its AABB and its
    /// penalty scale, then the BVH over all parts. Obstacles must already be validated for
    /// finite numbers and positive sizes; coordinates beyond [`MAX_COORDINATE`] are refused
    /// here, and polygons are checked for simplicity as they are decomposed.
    ///
    /// # Errors
    /// An [`ObstacleError`] naming the first obstacle that cannot be built.
    pub fn new(bounds: Bounds, shapes: Vec<ObstacleShape>) -> Result<World, ObstacleError> {
        let mut obstacles = Vec::with_capacity(shapes.len());
        let mut parts = Vec::new();
        for (index, shape) in shapes.into_iter().enumerate() {
            let own = obstacle_parts(index, &shape)?;
            let Some(aabb) = own.iter().map(|p| p.shape.compute_aabb(&p.pose)).reduce(|a, b| a.merged(&b)) else {
                let message = "the shape is degenerate at this scale: its size vanishes next to its coordinates";
                return Err(ObstacleError { index, message: message.into() });
            };
            parts.extend(own);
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
}

/// Largest obstacle coordinate or size accepted, m.
pub const MAX_COORDINATE: Real = 1e7;

/// Largest extent, m, of a convex part before it is split along a grid for the broad phase.
///
/// An exact convex decomposition of a concave wall can contain slivers that span the whole map;
/// their AABBs overlap every query, so each sample would pay a narrow-phase test against most
/// of the wall. Splitting along a 2 m grid keeps the union exact and every AABB tight.
pub const BROAD_PHASE_CELL: Real = 2.0;

/// Width below which a convex part also gets its edges as segment parts, m (see
/// [`World::new`]); parry's distances are exact to about 1e-15 m on parts 1e-6 m thick and
/// off by their whole thickness at 1e-8 m.
pub const THIN_PART: Real = 1e-6;

/// Largest vertex count of a concave polygon. Its decomposition is O(n log n) (a 100,000-vertex
/// comb in about 0.5 s, 200,000 in about 2 s on one core; until issue 23 ear clipping made it
/// cubic and the cap was 2,000), but the map's edge-crossing check and the planner's tangent
/// search grow faster on spiky outlines, so the cap stays finite. Convex polygons skip the
/// decomposition and are limited only by the map's file size.
pub const MAX_CONCAVE_VERTICES: usize = 200_000;

/// The convex parts of obstacle `index`: its pieces (a ball, a cuboid, or the grid-split pieces
/// of a large rectangle or of a polygon's convex decomposition), then the edges of any piece
/// thinner than [`THIN_PART`] as segments.
fn obstacle_parts(index: usize, shape: &ObstacleShape) -> Result<Vec<Part>, ObstacleError> {
    let err = |message: String| ObstacleError { index, message };
    // Beyond this, f64 cannot resolve a millimetre (and a grid split of such a shape would be
    // astronomically large).
    let coords: Vec<Real> = match shape {
        ObstacleShape::Circle { center, radius } => vec![center[0], center[1], *radius],
        ObstacleShape::Rectangle { center, size, .. } => vec![center[0], center[1], size[0], size[1]],
        ObstacleShape::Polygon { vertices } => vertices.iter().flatten().copied().collect(),
    };
    if let Some(v) = coords.iter().find(|v| !(v.abs() <= MAX_COORDINATE)) {
        return Err(err(format!("coordinate {v} is not within ±{MAX_COORDINATE:e} m")));
    }
    let mut parts = Vec::new();
    match shape {
        ObstacleShape::Circle { center, radius } => parts.push(Part {
            obstacle: index,
            pose: Pose::new(Vector::new(center[0], center[1]), 0.0),
            shape: SharedShape::new(Ball::new(*radius)),
            ball_radius: Some(*radius),
        }),
        ObstacleShape::Rectangle { center, size, angle } if size[0].max(size[1]) <= BROAD_PHASE_CELL => {
            parts.push(Part {
                obstacle: index,
                pose: Pose::new(Vector::new(center[0], center[1]), *angle),
                shape: SharedShape::new(Cuboid::new(Vector::new(size[0] / 2.0, size[1] / 2.0))),
                ball_radius: None,
            })
        }
        ObstacleShape::Rectangle { center, size, angle } => {
            let corners = rectangle_corners(*center, *size, *angle);
            parts.extend(split_into_cells(&corners).map_err(err)?.into_iter().map(|c| c.into_part(index)));
        }
        ObstacleShape::Polygon { vertices } => {
            for piece in convex_decomposition(vertices).map_err(err)? {
                parts.extend(split_into_cells(&piece).map_err(err)?.into_iter().map(|c| c.into_part(index)));
            }
        }
    }
    let thin = thin_part_edges(&parts);
    parts.extend(thin);
    Ok(parts)
}

/// Segment parts along the edges of every part thinner than [`THIN_PART`].
///
/// parry's GJK misjudges points inside a part thinner than about 1e-8 m (a probe on the centre
/// line of a 1e-8 m wall was given a clearance of 5e-9 m, so conservative advancement crossed
/// the wall). Such a part also gets its edges as segments, whose distances parry computes
/// exactly: a path into the part must cross one of them.
fn thin_part_edges(parts: &[Part]) -> Vec<Part> {
    parts
        .iter()
        .filter_map(|p| p.shape.as_convex_polygon().map(|c| (p.obstacle, c.points().to_vec())))
        // A crumb (all of it within 1e-9 m, as grid clipping can leave) is not long enough for
        // GJK's error to matter.
        .filter(|(_, ring)| convex_width(ring) < THIN_PART && convex_diameter(ring) > 1e-9)
        .flat_map(|(obstacle, ring)| {
            (0..ring.len())
                .map(|k| PieceShape::Segment(ring[k], ring[(k + 1) % ring.len()]).into_part(obstacle))
                .collect::<Vec<_>>()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 20 m square world around the origin with these obstacles.
    pub(super) fn world(shapes: Vec<ObstacleShape>) -> World {
        let b = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
        World::new(b, shapes).unwrap()
    }

    /// Coordinates beyond ±1e7 m are refused with the obstacle's index, and a shape too small to
    /// survive next to its coordinates is degenerate, not silently dropped.
    #[test]
    fn out_of_range_and_vanishing_obstacles_are_refused_by_index() {
        let b = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
        let ok = ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 };
        let far = ObstacleShape::Circle { center: [2e7, 0.0], radius: 1.0 };
        let e = World::new(b, vec![ok.clone(), far]).unwrap_err();
        assert_eq!(e.index, 1);
        assert!(e.message.contains("not within ±1e7 m"), "{}", e.message);
        let w = World::new(b, vec![ok]).unwrap();
        assert_eq!((w.obstacles().len(), w.parts().len()), (1, 1));
        assert_eq!(w.obstacles()[0].scale, 1.0);
    }
}
