//! The scene of one search: the obstacles grown by the robot radius (for exact collision tests)
//! and the tangent circles (the nodes of the graph), built once from the [`World`].
//!
//! Two views of the same obstacles:
//!
//! - **Blockers** are the world's convex parts, grown by the robot radius `r`: a circle of
//!   radius `R` becomes one of radius `R + r`; a convex polygon is kept as it is and tested at
//!   distance `r`. A BVH over their grown boxes is the broad phase of every query.
//! - **Circles** are where a shortest path can bend: grown circle obstacles, and circles of
//!   radius `r` about the *convex* vertices of polygons and rectangles (reflex and collinear
//!   vertices never carry a shortest path). Index 0 is the start, 1 the goal, both of radius 0.
//!
//! Queries: whether a point, a segment or an arc is in the *closed* free space (touching is
//! allowed, squeezing through a zero-width gap is not), and whether a tangent can leave a
//! polygon vertex in a given direction. All are exact up to [`TOL`]; arcs are proven clear by
//! Lipschitz bisection down to [`ARC_RESOLUTION`].
//!
//! # Touching and pinches
//!
//! A shortest path hugs obstacles, so "touching" must be allowed: a segment whose distance to a
//! grown obstacle is within ±[`TOL`] is a [`Contact`], not a collision. But two contacts at the
//! same place from opposite sides mean the segment squeezes through a gap of zero width,
//! which no robot can, so the segment is refused ([`pinched`]):
//!
//! ```text
//!    ●●●●●                     ●●●●●
//!    ●●●●●  ← left contact     ●●●●●  ← left contact
//! ───────────── segment    ───────────── segment: fine, one side only
//!    ○○○○○  ← right contact
//!    ○○○○○    (same place: a pinch, refused)
//! ```
//!
//! The same rule catches a segment that runs along the seam between two convex parts of one
//! concave polygon: each part touches it, from opposite sides, and the segment is inside the
//! polygon. Contacts with the map bounds count like an obstacle's, except against each other
//! (a path may run into a corner of the bounds).

use super::geom::{
    ccw, cross, outward, point_segment_distance, polygon_signed_distance, segment_meets_aabb, wrap_positive,
    wrap_signed, ANG_TOL, ARC_RESOLUTION, MIN_SEGMENT, PINCH_TOL, TOL,
};
use crate::geometry::polygon::{rectangle_corners, signed_area};
use crate::geometry::{Point, Real};
use crate::world::{ObstacleShape, World};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use std::f64::consts::{PI, TAU};

/// The obstacle id of the map bounds in contact lists.
const WALLS: usize = usize::MAX;

/// A convex part of an obstacle, grown: the exact geometry of the collision tests.
pub(super) enum Geom {
    /// A grown circle: centre and grown radius.
    Ball {
        /// Centre, m.
        c: Point,
        /// Grown radius, m.
        rho: Real,
    },
    /// A convex polygon, counter-clockwise, with outward unit edge normals; grown by the robot
    /// radius.
    Poly {
        /// Vertices, m.
        verts: Vec<Point>,
        /// Outward unit normal of the edge from each vertex to the next.
        normals: Vec<Point>,
    },
}

/// A grown convex part and the obstacle it belongs to (contacts with parts of one obstacle are
/// told apart from contacts with two obstacles).
pub(super) struct Blocker {
    /// Index of the obstacle in the world.
    pub(super) obstacle: usize,
    /// Its grown geometry.
    pub(super) geom: Geom,
}

/// A convex polygon vertex: unit directions to its neighbours and the outward unit normals of
/// the incoming and outgoing edges (the normal cone of the vertex lies between them).
#[derive(Clone, Copy)]
pub(super) struct Vertex {
    /// Unit direction from the vertex to the previous one.
    to_prev: Point,
    /// Unit direction from the vertex to the next one.
    to_next: Point,
    /// Outward unit normal of the edge arriving at the vertex.
    n_in: Point,
    /// Outward unit normal of the edge leaving it.
    n_out: Point,
}

/// A tangent circle: start and goal (radius 0, no obstacle), a grown circle obstacle, or a
/// circle about a convex polygon vertex.
pub(super) struct Circle {
    /// Centre, m.
    pub(super) c: Point,
    /// Radius, m (0 for the start, the goal, and vertices for a point robot).
    pub(super) rho: Real,
    /// The obstacle it belongs to, if any.
    pub(super) obstacle: Option<usize>,
    /// The polygon vertex it is about, if any.
    pub(super) vertex: Option<Vertex>,
}

/// Everything one search needs about the world, for a robot of radius `r`.
pub(super) struct Scene {
    /// The robot radius, m.
    pub(super) r: Real,
    /// The lower corner of the bounds shrunk by the robot radius.
    pub(super) lo: Point,
    /// The upper corner of the bounds shrunk by the robot radius.
    pub(super) hi: Point,
    /// The world's convex parts, grown, in the world's order.
    blockers: Vec<Blocker>,
    /// A BVH over the blockers' grown boxes: the broad phase of every query.
    bvh: Bvh,
    /// Index 0 is the start, 1 the goal.
    pub(super) circles: Vec<Circle>,
}

/// Which side of a segment an obstacle touches it from.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Side {
    /// On the left of the segment's direction.
    Left,
    /// On its right.
    Right,
    /// The obstacle straddles the segment's line (it touches head-on at an end).
    Both,
}

/// Where a segment touches an obstacle: parameter interval along it (m) and the side.
#[derive(Debug)]
struct Contact {
    /// The obstacle touched ([`WALLS`] for the bounds).
    obstacle: usize,
    /// Where along the segment the contact starts, m from its start.
    t0: Real,
    /// Where it ends, m.
    t1: Real,
    /// Which side the obstacle is on.
    side: Side,
}

/// A segment against one blocker.
enum Hit {
    /// More than [`TOL`] away.
    Clear,
    /// Overlapping by more than [`TOL`].
    Blocked,
    /// Touching within [`TOL`]: allowed, unless another contact pinches the segment there.
    Touch(Contact),
}

/// A segment with its length and unit direction, as the collision tests take it.
#[derive(Clone, Copy)]
struct Seg {
    /// Start, m.
    a: Point,
    /// End, m.
    b: Point,
    /// Unit direction from `a` to `b`.
    u: Point,
    /// Length, m.
    len: Real,
}

impl Scene {
    /// The scene of `world` for a robot of radius `r` from `start` to `goal`; `None` when the
    /// bounds shrunk by `r` are empty.
    pub(super) fn new(world: &World, start: Point, goal: Point, r: Real) -> Option<Scene> {
        let b = world.bounds();
        let (lo, hi) = (b.min + Point::splat(r), b.max - Point::splat(r));
        if lo.x > hi.x + TOL || lo.y > hi.y + TOL {
            return None;
        }
        let (blockers, aabbs): (Vec<Blocker>, Vec<Aabb>) = world.parts().iter().map(|part| blocker(part, r)).unzip();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);
        let mut circles = vec![
            Circle { c: start, rho: 0.0, obstacle: None, vertex: None },
            Circle { c: goal, rho: 0.0, obstacle: None, vertex: None },
        ];
        for (index, obstacle) in world.obstacles().iter().enumerate() {
            obstacle_circles(index, &obstacle.shape, r, &mut circles);
        }
        let mut scene = Scene { r, lo, hi, blockers, bvh, circles };
        // A vertex that another obstacle covers or abuts so that it is no corner of the union
        // carries no shortest path either (see `union_corner`). On imported occupancy grids
        // nearly every cell corner is such a vertex, so this is what brings them within reach
        // of the exact search.
        let keep: Vec<bool> = scene.circles.iter().map(|c| scene.union_corner(c)).collect();
        let mut keep = keep.into_iter();
        scene.circles.retain(|_| keep.next().unwrap_or(true));
        Some(scene)
    }

    /// Whether a tangent circle can carry a bend of a shortest path: always for the start, the
    /// goal and circle obstacles; for a polygon vertex `v`, only when `v` is a corner of the
    /// *union* of the obstacles with a normal cone of positive angle.
    ///
    /// Free space is the complement of the union, so a shortest path bends only round points
    /// of the union's boundary where some open set of outward directions has that point as its
    /// nearest obstacle point: convex corners of the union. Near `v` the union is the union of
    /// the tangent cones at `v` of every obstacle part that contains it (the vertex's own
    /// polygon corner, the half-plane of an edge `v` lies on, the corner of a part `v` is a
    /// vertex of). Its normal cone has positive angle exactly when those cones leave an
    /// angular gap wider than π. A vertex inside another obstacle, on another's edge, or where
    /// two cells of an occupancy grid meet side by side or corner to corner, leaves none.
    ///
    /// Dropping such vertices removes only graph nodes no shortest path uses, so the search
    /// stays exact; the collision tests still use every part.
    fn union_corner(&self, circle: &Circle) -> bool {
        let (Some(vertex), Some(own)) = (&circle.vertex, circle.obstacle) else { return true };
        let v = circle.c;
        let angle = |d: Point| d.y.atan2(d.x);
        // Each cone as (start angle, counter-clockwise span), rad. The vertex's own corner
        // runs from the edge to the next vertex round to the edge to the previous one.
        let start = angle(vertex.to_next);
        let mut cones = vec![(start, wrap_positive(angle(vertex.to_prev) - start))];
        let probe = Aabb::new(v, v).loosened(TOL);
        for leaf in self.bvh.intersect_aabb(&probe) {
            let b = &self.blockers[leaf as usize];
            if b.obstacle == own {
                continue;
            }
            match &b.geom {
                Geom::Ball { c, rho } => {
                    let d = (v - *c).length() - (rho - self.r);
                    if d < -TOL {
                        return false;
                    }
                    if d <= TOL {
                        cones.push((angle((v - *c).perp()), PI));
                    }
                }
                Geom::Poly { verts, normals } => {
                    let d = polygon_signed_distance(verts, normals, v);
                    if d < -TOL {
                        return false;
                    }
                    if d > TOL {
                        continue;
                    }
                    let n = verts.len();
                    if let Some(k) = (0..n).find(|&k| (verts[k] - v).length() <= TOL) {
                        let s = angle(verts[(k + 1) % n] - verts[k]);
                        cones.push((s, wrap_positive(angle(verts[(k + n - 1) % n] - verts[k]) - s)));
                    } else if let Some(k) =
                        (0..n).find(|&k| point_segment_distance(v, verts[k], verts[(k + 1) % n]) <= TOL)
                    {
                        cones.push((angle(verts[(k + 1) % n] - verts[k]), PI));
                    }
                }
            }
        }
        largest_gap(&cones) > PI + ANG_TOL
    }

    /// Whether a point is in the closed free space (touching allowed).
    pub(super) fn point_free(&self, p: Point) -> bool {
        if p.x < self.lo.x - TOL || p.y < self.lo.y - TOL || p.x > self.hi.x + TOL || p.y > self.hi.y + TOL {
            return false;
        }
        let aabb = Aabb::new(p, p);
        let free = self.bvh.intersect_aabb(&aabb).all(|leaf| self.clearance(&self.blockers[leaf as usize], p) >= -TOL);
        free
    }

    /// Signed distance from `p` to a grown blocker, m.
    fn clearance(&self, b: &Blocker, p: Point) -> Real {
        match &b.geom {
            Geom::Ball { c, rho } => (p - *c).length() - rho,
            Geom::Poly { verts, normals } => polygon_signed_distance(verts, normals, p) - self.r,
        }
    }

    /// Whether the segment `a`–`b` is in the closed free space and squeezes through no pinch.
    pub(super) fn segment_free(&self, a: Point, b: Point) -> bool {
        let ab = b - a;
        let len = ab.length();
        if len < MIN_SEGMENT {
            return false;
        }
        let inside = |p: Point| {
            p.x >= self.lo.x - TOL && p.y >= self.lo.y - TOL && p.x <= self.hi.x + TOL && p.y <= self.hi.y + TOL
        };
        // The shrunk bounds are convex: both ends inside means the segment is.
        if !inside(a) || !inside(b) {
            return false;
        }
        let seg = Seg { a, b, u: ab / len, len };
        let mut contacts = Vec::new();
        for leaf in self.bvh.leaves(|node| segment_meets_aabb(a, b, &node.aabb())) {
            let blocker = &self.blockers[leaf as usize];
            let hit = match &blocker.geom {
                Geom::Ball { c, rho } => ball_hit(blocker.obstacle, *c, *rho, seg),
                Geom::Poly { verts, normals } => self.polygon_hit(blocker.obstacle, verts, normals, seg),
            };
            match hit {
                Hit::Clear => {}
                Hit::Blocked => return false,
                Hit::Touch(c) => contacts.push(c),
            }
        }
        self.wall_contacts(seg, &mut contacts);
        !pinched(&contacts)
    }

    /// The segment against one grown convex polygon of `obstacle`, exactly: separating axes for
    /// the sign, closest features for the distance, and the touching interval when it touches.
    ///
    /// Two convex shapes are disjoint exactly when some axis separates them, and for a polygon
    /// and a segment the candidate axes are the polygon's edge normals and the segment's
    /// normal. The largest separation over those axes is a lower bound on the distance, so it
    /// decides "clear" cheaply for the many far blockers; only near ones get the exact
    /// vertex–edge distances.
    fn polygon_hit(&self, obstacle: usize, verts: &[Point], normals: &[Point], seg: Seg) -> Hit {
        let Seg { a, b, u, .. } = seg;
        let left = u.perp();
        let infl = self.r;
        // Separating axes: the polygon's edge normals and the segment's normal. The
        // largest separation is negative exactly when the two overlap, and is never more
        // than the distance.
        let mut sep = Real::NEG_INFINITY;
        for (v, n) in verts.iter().zip(normals) {
            sep = sep.max(n.dot(a - *v).min(n.dot(b - *v)));
        }
        let (mut lo, mut hi) = (Real::INFINITY, Real::NEG_INFINITY);
        for v in verts {
            let o = left.dot(*v - a);
            lo = lo.min(o);
            hi = hi.max(o);
        }
        sep = sep.max(lo).max(-hi);
        if sep > infl + TOL {
            return Hit::Clear;
        }
        let dist = if sep < 0.0 {
            sep
        } else {
            // Disjoint (or touching) convex shapes: the distance is between a vertex of
            // one and the boundary of the other.
            let n = verts.len();
            (0..n)
                .map(|k| {
                    let (p, q) = (verts[k], verts[(k + 1) % n]);
                    point_segment_distance(a, p, q)
                        .min(point_segment_distance(b, p, q))
                        .min(point_segment_distance(p, a, b))
                })
                .fold(Real::INFINITY, Real::min)
        };
        if dist < infl - TOL {
            return Hit::Blocked;
        }
        if dist > infl + TOL {
            return Hit::Clear;
        }
        let (t0, t1) = touch_interval(verts, normals, seg, infl);
        let side = if lo >= -TOL {
            Side::Left
        } else if hi <= TOL {
            Side::Right
        } else {
            Side::Both
        };
        Hit::Touch(Contact { obstacle, t0, t1, side })
    }

    /// Contacts of a segment (already inside the shrunk bounds) with the bounds: a segment that
    /// runs along a wall touches it over its whole length, one that ends on a wall touches it
    /// at that end only (from "both" sides, since the wall is head-on).
    fn wall_contacts(&self, seg: Seg, out: &mut Vec<Contact>) {
        let Seg { a, b, u, len } = seg;
        // (margin of a, margin of b, outward normal) per wall.
        let walls = [
            (a.x - self.lo.x, b.x - self.lo.x, Point::new(-1.0, 0.0)),
            (self.hi.x - a.x, self.hi.x - b.x, Point::new(1.0, 0.0)),
            (a.y - self.lo.y, b.y - self.lo.y, Point::new(0.0, -1.0)),
            (self.hi.y - a.y, self.hi.y - b.y, Point::new(0.0, 1.0)),
        ];
        for (ma, mb, n) in walls {
            let (ta, tb) = (ma <= TOL, mb <= TOL);
            let contact = match (ta, tb) {
                (true, true) => {
                    let side = if cross(u, n) > 0.0 { Side::Left } else { Side::Right };
                    Contact { obstacle: WALLS, t0: 0.0, t1: len, side }
                }
                (true, false) => Contact { obstacle: WALLS, t0: 0.0, t1: 0.0, side: Side::Both },
                (false, true) => Contact { obstacle: WALLS, t0: len, t1: len, side: Side::Both },
                (false, false) => continue,
            };
            out.push(contact);
        }
    }

    /// Blockers that can stop an arc on circle `ci`: near it, not its own obstacle where the
    /// arc rides on that obstacle's boundary, and not wholly inside the circle.
    ///
    /// The filter is computed once per circle and shared by all of its arcs, which is what
    /// makes the arc tests cheap next to the tangent tests.
    pub(super) fn arc_candidates(&self, ci: usize) -> Vec<usize> {
        let circle = &self.circles[ci];
        let aabb = Aabb::new(circle.c - Point::splat(circle.rho), circle.c + Point::splat(circle.rho)).loosened(TOL);
        self.bvh
            .intersect_aabb(&aabb)
            .map(|leaf| leaf as usize)
            .filter(|&k| {
                let b = &self.blockers[k];
                if Some(b.obstacle) == circle.obstacle {
                    match &b.geom {
                        // The circle obstacle itself.
                        Geom::Ball { .. } => return false,
                        // A part holding the vertex: within the normal cone (checked
                        // separately) the arc is exactly `r` from it.
                        Geom::Poly { verts, normals } => {
                            if polygon_signed_distance(verts, normals, circle.c) <= TOL {
                                return false;
                            }
                        }
                    }
                }
                match &b.geom {
                    Geom::Ball { c, rho } => (*c - circle.c).length() + rho > circle.rho + TOL,
                    Geom::Poly { verts, .. } => {
                        verts.iter().any(|v| (*v - circle.c).length() + self.r > circle.rho + TOL)
                    }
                }
            })
            .collect()
    }

    /// Whether the arc on circle `ci` from `from` sweeping `sweep` ≥ 0 (counter-clockwise) is
    /// clear of every candidate blocker and the bounds by more than the tolerance: an arc that
    /// touches another obstacle runs through a pinch.
    pub(super) fn arc_free(&self, ci: usize, candidates: &[usize], from: Real, sweep: Real) -> bool {
        let circle = &self.circles[ci];
        if let Some(v) = &circle.vertex {
            // The arc must stay in the vertex's normal cone, where the polygon is `r` away.
            let cone_from = v.n_in.y.atan2(v.n_in.x);
            let cone = cross(v.n_in, v.n_out).atan2(v.n_in.dot(v.n_out));
            let offset = wrap_signed(from - cone_from);
            if offset < -ANG_TOL || offset + sweep > cone + ANG_TOL {
                return false;
            }
        }
        let mut polygons = Vec::new();
        for &k in candidates {
            let b = &self.blockers[k];
            match &b.geom {
                Geom::Ball { c, rho } => {
                    if arc_meets_ball(circle, *c, *rho, from, sweep) {
                        return false;
                    }
                }
                Geom::Poly { .. } => polygons.push(b),
            }
        }
        self.arc_clear_of(circle, &polygons, from, sweep)
    }

    /// Whether the arc keeps more than [`TOL`] from `polygons` and the bounds, proven by
    /// bisection: the clearance is 1-Lipschitz in the point, so at most rho·|Δθ| lower anywhere
    /// within Δθ of where it is measured, and an interval is done once its midpoint's clearance
    /// exceeds that slack (or the slack is below [`ARC_RESOLUTION`]).
    fn arc_clear_of(&self, circle: &Circle, polygons: &[&Blocker], from: Real, sweep: Real) -> bool {
        let clearance = |theta: Real| {
            let p = circle.c + circle.rho * Point::from_angle(theta);
            let walls = (p.x - self.lo.x).min(p.y - self.lo.y).min(self.hi.x - p.x).min(self.hi.y - p.y);
            polygons.iter().map(|b| self.clearance(b, p)).fold(walls, Real::min)
        };
        let mut stack = vec![(from, from + sweep)];
        while let Some((t0, t1)) = stack.pop() {
            let (mid, half) = ((t0 + t1) / 2.0, (t1 - t0) / 2.0);
            let c = clearance(mid);
            if c <= TOL {
                return false;
            }
            let slack = circle.rho * half;
            if c - slack > TOL || slack <= ARC_RESOLUTION {
                continue;
            }
            stack.push((t0, mid));
            stack.push((mid, t1));
        }
        true
    }

    /// Whether a tangent leaving circle `ci` at a point with outward normal `n`, in direction
    /// `dir`, can be part of a shortest path there: always for circles, and for a polygon
    /// vertex when the tangent point is in the vertex's normal cone (a disc robot) or the line
    /// supports the polygon at the vertex (a point robot).
    ///
    /// This is the reduced visibility graph: a tangent that would leave a vertex into or across
    /// its corner cannot be on a shortest path, so it is dropped before its (expensive)
    /// collision test. For a point robot, a line supports the vertex when both neighbours lie
    /// on the same side of it (or on it).
    pub(super) fn tangent_fits(&self, ci: usize, n: Point, dir: Point) -> bool {
        let circle = &self.circles[ci];
        let Some(v) = &circle.vertex else { return true };
        if circle.rho > 0.0 {
            cross(v.n_in, n) >= -ANG_TOL && cross(n, v.n_out) >= -ANG_TOL
        } else {
            let (s1, s2) = (cross(dir, v.to_prev), cross(dir, v.to_next));
            !((s1 > ANG_TOL && s2 < -ANG_TOL) || (s1 < -ANG_TOL && s2 > ANG_TOL))
        }
    }
}

/// The grown blocker of one world part and its broad-phase box (loosened by [`TOL`]).
///
/// A polygon part keeps its own vertices (counter-clockwise) and is tested at distance `r`;
/// its box is grown by `r`. A ball part becomes a ball of radius + `r`.
fn blocker(part: &crate::world::Part, r: Real) -> (Blocker, Aabb) {
    let geom = if let Some(radius) = part.ball_radius {
        Geom::Ball { c: part.pose.translation, rho: radius + r }
    } else {
        let local: Vec<Point> = if let Some(p) = part.shape.as_convex_polygon() {
            p.points().to_vec()
        } else if let Some(c) = part.shape.as_cuboid() {
            let h = c.half_extents;
            vec![Point::new(-h.x, -h.y), Point::new(h.x, -h.y), h, Point::new(-h.x, h.y)]
        } else {
            // The world builds only balls, cuboids and convex polygons; anything else is
            // stood in for by its bounding box, which can only block more.
            let a = part.shape.compute_local_aabb();
            vec![a.mins, Point::new(a.maxs.x, a.mins.y), a.maxs, Point::new(a.mins.x, a.maxs.y)]
        };
        let mut verts: Vec<Point> = local.iter().map(|p| part.pose.transform_point(*p)).collect();
        let raw: Vec<[Real; 2]> = verts.iter().map(|p| [p.x, p.y]).collect();
        if signed_area(&raw) < 0.0 {
            verts.reverse();
        }
        let normals = (0..verts.len()).map(|k| outward(verts[(k + 1) % verts.len()] - verts[k])).collect();
        Geom::Poly { verts, normals }
    };
    let aabb = match &geom {
        Geom::Ball { c, rho } => Aabb::new(*c - Point::splat(*rho), *c + Point::splat(*rho)),
        Geom::Poly { verts, .. } => Aabb::from_points(verts.iter().copied()).loosened(r),
    };
    (Blocker { obstacle: part.obstacle, geom }, aabb.loosened(TOL))
}

/// Appends the tangent circles of obstacle `index` for a robot of radius `r`: the grown circle,
/// or a circle of radius `r` about each convex vertex of its outline.
///
/// The outline is the obstacle as the map gives it, not its convex parts: the seams between
/// parts are inside the polygon and carry no path, and a reflex or collinear vertex (turn
/// ≤ 1e-12 of its edge lengths) is skipped, since a shortest path never bends there.
fn obstacle_circles(index: usize, shape: &ObstacleShape, r: Real, circles: &mut Vec<Circle>) {
    let outline = match shape {
        ObstacleShape::Circle { center, radius } => {
            let c = Point::new(center[0], center[1]);
            circles.push(Circle { c, rho: radius + r, obstacle: Some(index), vertex: None });
            return;
        }
        ObstacleShape::Rectangle { center, size, angle } => rectangle_corners(*center, *size, *angle).to_vec(),
        ObstacleShape::Polygon { vertices } => ccw(vertices),
    };
    let n = outline.len();
    for i in 0..n {
        let (prev, v, next) = (outline[(i + n - 1) % n], outline[i], outline[(i + 1) % n]);
        let (e_in, e_out) = (v - prev, next - v);
        // Reflex and collinear vertices carry no shortest path.
        if cross(e_in, e_out) <= 1e-12 * e_in.length() * e_out.length() {
            continue;
        }
        let vertex = Vertex {
            to_prev: (prev - v).normalize(),
            to_next: (next - v).normalize(),
            n_in: outward(e_in),
            n_out: outward(e_out),
        };
        circles.push(Circle { c: v, rho: r, obstacle: Some(index), vertex: Some(vertex) });
    }
}

/// The widest angular gap (rad) that `cones`, each a (start angle, counter-clockwise span ≤ π)
/// pair, leave uncovered round a point; 2π without cones.
///
/// The widest gap starts where some cone ends, and runs to the nearest start of another cone
/// counter-clockwise (none at all when that end lies inside another cone).
fn largest_gap(cones: &[(Real, Real)]) -> Real {
    let mut widest: Real = if cones.is_empty() { TAU } else { 0.0 };
    for (k, &(s, span)) in cones.iter().enumerate() {
        let end = s + span;
        let gap = cones.iter().enumerate().fold(TAU - span, |gap, (j, &(sj, spanj))| {
            if j == k {
                gap
            } else if wrap_positive(end - sj) < spanj {
                0.0
            } else {
                gap.min(wrap_positive(sj - end))
            }
        });
        widest = widest.max(gap);
    }
    widest
}

/// The segment against a grown circle of `obstacle` (centre `c`, grown radius `rho`), by the
/// distance from the centre to the segment. A touch is at one point, the foot of the centre on
/// the segment; its side is where the centre is, or both when the circle straddles the line
/// (it touches the segment head-on at an end).
fn ball_hit(obstacle: usize, c: Point, rho: Real, seg: Seg) -> Hit {
    let Seg { a, u, len, .. } = seg;
    let left = u.perp();
    let t = (c - a).dot(u).clamp(0.0, len);
    let d = (a + u * t - c).length() - rho;
    if d < -TOL {
        return Hit::Blocked;
    }
    if d > TOL {
        return Hit::Clear;
    }
    let offset = left.dot(c - a);
    let side = if offset >= rho - 2.0 * TOL {
        Side::Left
    } else if offset <= -(rho - 2.0 * TOL) {
        Side::Right
    } else {
        Side::Both
    };
    Hit::Touch(Contact { obstacle, t0: t, t1: t, side })
}

/// Where a segment touching a convex polygon grown by `infl` (m) touches it, as an interval
/// of arc length along the segment (m): between the feet of the touching vertices and the
/// touching segment ends (the whole segment when nothing in particular touches, which keeps a
/// pinch test conservative).
fn touch_interval(verts: &[Point], normals: &[Point], seg: Seg, infl: Real) -> (Real, Real) {
    let Seg { a, b, u, len } = seg;
    let (mut t0, mut t1) = (Real::INFINITY, Real::NEG_INFINITY);
    let mut note = |t: Real| {
        t0 = t0.min(t);
        t1 = t1.max(t);
    };
    for v in verts {
        if point_segment_distance(*v, a, b) <= infl + TOL {
            note((*v - a).dot(u).clamp(0.0, len));
        }
    }
    if polygon_signed_distance(verts, normals, a) <= infl + TOL {
        note(0.0);
    }
    if polygon_signed_distance(verts, normals, b) <= infl + TOL {
        note(len);
    }
    if t0 > t1 {
        (0.0, len)
    } else {
        (t0, t1)
    }
}

/// Whether the arc of `circle` from `from` sweeping `sweep` ≥ 0 comes within [`TOL`] of the
/// grown circle (`c`, `rho`). The points of `circle` within `rho + TOL` of `c` form one angular
/// interval about the direction of `c` (law of cosines), so the test is exact:
///
/// ```text
/// cos(half) = (R² + d² − reach²) / (2 R d),   R = circle radius, d = |c − centre|, reach = ρ + TOL
/// ```
///
/// and the arc meets the ball exactly when the interval [mid − half, mid + half] overlaps
/// [from, from + sweep] (mod 2π). `cos(half)` ≥ 1 means the circles do not come that close.
fn arc_meets_ball(circle: &Circle, c: Point, rho: Real, from: Real, sweep: Real) -> bool {
    let reach = rho + TOL;
    let d = (c - circle.c).length();
    if d < TOL {
        return reach >= circle.rho;
    }
    let k = (circle.rho * circle.rho + d * d - reach * reach) / (2.0 * circle.rho * d);
    if k >= 1.0 {
        return false;
    }
    if k <= -1.0 {
        return true;
    }
    let half = k.acos();
    let mid = wrap_positive((c.y - circle.c.y).atan2(c.x - circle.c.x) - from);
    mid - half <= sweep || mid + half >= TAU
}

/// Whether the segment is touched at the same point from opposite sides: by two obstacles, or
/// an obstacle and the bounds, it passes through a zero-width gap; by two convex parts of one
/// polygon, it runs along the seam between them, inside the polygon. Touching from one side (a
/// path along two abutting walls) is fine, and so are the bounds among themselves (a corner).
fn pinched(contacts: &[Contact]) -> bool {
    contacts.iter().enumerate().any(|(i, a)| {
        contacts[i + 1..].iter().any(|b| {
            !(a.obstacle == WALLS && b.obstacle == WALLS)
                && a.t0 <= b.t1 + PINCH_TOL
                && b.t0 <= a.t1 + PINCH_TOL
                && (a.side != b.side || a.side == Side::Both)
        })
    })
}
