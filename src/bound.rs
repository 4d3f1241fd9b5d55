//! Exact shortest collision-free paths for a point or disc robot, ignoring curvature.
//!
//! No curvature-limited path can be shorter than the shortest path of a disc of the same radius
//! (a point for the point robot), so [`shortest_path`] gives a lower bound on the length any
//! planner can reach, and its pieces make a good seed for the planner.
//!
//! # Model
//!
//! The configuration space of a disc robot of radius `r` is the map with every obstacle grown by
//! `r` (a Minkowski sum with the disc) and the map bounds shrunk by `r`. A grown circle of radius
//! `R` is a circle of radius `R + r`; a grown polygon is bounded by its edges pushed out by `r`
//! and by circles of radius `r` about its vertices. The free space is *closed*: the robot may
//! touch obstacles and the bounds (a tangent path does), but it may not squeeze between two
//! obstacles, or an obstacle and the bounds, that touch each other — a zero-width gap is no
//! passage (the paper maps have columns of touching unit circles). Collision tests run on the
//! convex parts of the world, so the same rule stops a segment that runs exactly along the
//! seam between two parts of a concave polygon, through its inside.
//!
//! # Algorithm: the tangent visibility graph
//!
//! A shortest path is made of straight segments tangent to "circles" and arcs along them
//! between tangent points. The circles are the grown circle obstacles and, for polygons and
//! rectangles, circles of radius `r` about their *convex* vertices (points when `r = 0`);
//! reflex and collinear vertices never carry a shortest path and get no circle, so concave
//! polygons are handled on their map outline, not on their convex parts. The start and goal are
//! circles of radius 0.
//!
//! 1. Straight edges: the (up to four) common tangents of every pair of circles, kept when the
//!    segment is collision-free. Tangents that would leave a polygon vertex into or across its
//!    corner are dropped before any collision test: a shortest path leaves a vertex along a line
//!    that supports the polygon there (the reduced visibility graph).
//! 2. Arcs: between angularly consecutive tangent points on each circle, both ways round, kept
//!    when the arc is collision-free (an arc of a grown circle may run into an overlapping
//!    neighbour).
//! 3. Dijkstra from the start to the goal.
//!
//! Collision tests are exact: a segment against a grown circle by its distance to the centre,
//! against a grown convex part by an exact segment–polygon distance (separating axes for the
//! sign, closest features for the value), with 1e-9 m tolerance, after a BVH broad phase
//! over the parts' grown bounding boxes that prunes by the segment itself, not its bounding box.
//! Arcs are tested exactly against circles and, against polygons and the bounds, by bisection
//! with the Lipschitz bound of the clearance (it changes by at most `radius · Δθ` along the
//! arc), which proves the arc clear down to 1e-7 m rather than sampling it. An arc must clear
//! every other obstacle by more than the tolerance: one that touches another obstacle runs
//! through the point where the two touch.
//!
//! # Cost
//!
//! With `m` circles, building the graph takes O(m²) tangent tests, each a BVH query plus exact
//! tests against the parts near the segment, and the graph has O(m²) nodes and edges for
//! Dijkstra (O(m² log m)). To keep `m` small on large maps, circles are only taken from the
//! ellipse that a path of length `L` can reach (foci start and goal), and a pair of circles only
//! when some path of length `L` could visit both; `L` starts at 1.05 × the straight-line
//! distance and grows until the path found is no longer than `L`, which makes the result exact
//! (a shorter path could only touch circles in the ellipse). When more than [`MAX_CIRCLES`]
//! circles lie in the ellipse, [`shortest_path`] gives up and returns `None` rather than run
//! for minutes.

use crate::geometry::{Point, Real};
use crate::world::{signed_area, ObstacleShape, World};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::{PI, TAU};

/// Most tangent circles (grown circle obstacles plus convex polygon vertices) that one search
/// may consider; beyond it [`shortest_path`] returns `None`. The graph grows with the square of
/// this number; a search over 2,000 circles (about 500 random polygons) takes about half a
/// second on one core.
pub const MAX_CIRCLES: usize = 2000;

/// Most tangent circles one [`seed_path`] corridor round may take; its pairs are limited to
/// [`CORRIDOR_MAX_EDGE`], so the work grows linearly with this number.
pub const MAX_CORRIDOR_CIRCLES: usize = 12_000;

/// Corridor rounds of [`seed_path`]: the half-width starts at [`CORRIDOR_HALF_WIDTH`] and
/// doubles after each round without a path, so the last round is 2^(rounds−1) times as wide.
pub const CORRIDOR_ROUNDS: usize = 3;

/// Longest tangent edge of a [`seed_path`] corridor search, m.
pub const CORRIDOR_MAX_EDGE: Real = 4.0;

/// First half-width of a [`seed_path`] corridor around the start–goal segment, m; it doubles
/// while the corridor holds no path.
pub const CORRIDOR_HALF_WIDTH: Real = 2.5;

/// Largest spacing of [`ShortestPath::waypoints`] along an arc, m.
pub const WAYPOINT_SPACING: Real = 0.05;

/// Largest distance between an arc and the polyline that stands for it in
/// [`ShortestPath::waypoints`], m.
pub const WAYPOINT_DEVIATION: Real = 1e-4;

/// Distance tolerance of the collision tests, m: touching within it is touching.
const TOL: Real = 1e-9;
/// Angular tolerance of the vertex tangency tests, rad.
const ANG_TOL: Real = 1e-9;
/// Two contacts closer than this along a segment (m) are at the same point: a pinch.
const PINCH_TOL: Real = 1e-6;
/// Arc bisection stops when the Lipschitz bound leaves less than this unresolved, m.
const ARC_RESOLUTION: Real = 1e-7;
/// Segments shorter than this (m) are not graph edges.
const MIN_SEGMENT: Real = 1e-12;
/// The obstacle id of the map bounds in contact lists.
const WALLS: usize = usize::MAX;

/// A shortest path: straight segments and arcs around grown obstacle boundaries.
#[derive(Debug, Clone, PartialEq)]
pub struct ShortestPath {
    /// Length, m.
    pub length: Real,
    /// A polyline that densely approximates the path, from start to goal: the tangent points,
    /// and along each arc the vertices of a polyline *circumscribing* it, at most
    /// [`WAYPOINT_SPACING`] apart and at most [`WAYPOINT_DEVIATION`] outside the arc. Unlike
    /// chords, the circumscribed polyline never cuts into the obstacle the arc goes round.
    pub waypoints: Vec<Point>,
    /// The exact path, from start to goal. Empty when start and goal coincide.
    pub pieces: Vec<PathPiece>,
}

/// One piece of a [`ShortestPath`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathPiece {
    /// A straight segment.
    Line {
        /// Start point, m.
        from: Point,
        /// End point, m.
        to: Point,
    },
    /// A circular arc.
    Arc {
        /// Centre, m.
        center: Point,
        /// Radius, m.
        radius: Real,
        /// Angle of the start point about the centre, rad.
        from_angle: Real,
        /// Signed sweep, rad: positive counter-clockwise.
        sweep: Real,
    },
}

impl PathPiece {
    /// Length, m.
    pub fn length(&self) -> Real {
        match *self {
            PathPiece::Line { from, to } => (to - from).length(),
            PathPiece::Arc { radius, sweep, .. } => radius * sweep.abs(),
        }
    }

    /// Start point, m.
    pub fn start(&self) -> Point {
        match *self {
            PathPiece::Line { from, .. } => from,
            PathPiece::Arc { center, radius, from_angle, .. } => center + radius * Point::from_angle(from_angle),
        }
    }

    /// End point, m.
    pub fn end(&self) -> Point {
        match *self {
            PathPiece::Line { to, .. } => to,
            PathPiece::Arc { center, radius, from_angle, sweep } => {
                center + radius * Point::from_angle(from_angle + sweep)
            }
        }
    }
}

/// The shortest collision-free path from `start` to `goal` for a disc robot of radius
/// `robot_radius` (0 for a point robot) in `world`, ignoring curvature. See the
/// [module documentation](self) for the model and the algorithm.
///
/// The path stays inside the map bounds shrunk by the radius; a point robot may run along them
/// (a start in a corner is fine).
///
/// Returns `None` when the radius or a point is not finite or the radius is negative, when the
/// start or goal is inside a grown obstacle or outside the shrunk bounds, when no path exists,
/// and when the search would need more than [`MAX_CIRCLES`] tangent circles.
pub fn shortest_path(world: &World, start: Point, goal: Point, robot_radius: Real) -> Option<ShortestPath> {
    exact(world, start, goal, robot_radius).ok().flatten()
}

/// How [`seed_path`] found its path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathKind {
    /// The exact shortest path: a lower bound on any path's length.
    Exact,
    /// The shortest path in a corridor: collision-free, but not a lower bound.
    Corridor,
}

/// A collision-free path for a disc of radius `robot_radius` from `start` to `goal`, ignoring
/// curvature, also on maps too large for [`shortest_path`]: the exact shortest path when its
/// search fits in [`MAX_CIRCLES`], and otherwise the shortest path in a *corridor* — the
/// tangent graph over the circles within [`CORRIDOR_HALF_WIDTH`] of the start–goal segment
/// (doubling while no path is found, at most [`CORRIDOR_ROUNDS`] rounds of at most
/// [`MAX_CORRIDOR_CIRCLES`] circles) with tangent edges at most [`CORRIDOR_MAX_EDGE`] long. A corridor path is exactly collision-free for the disc,
/// but it is **not** a lower bound: a shorter path may leave the corridor or need a longer
/// edge. `None` as for [`shortest_path`], or when even the widest corridor that fits holds no
/// path.
pub fn seed_path(world: &World, start: Point, goal: Point, robot_radius: Real) -> Option<(ShortestPath, PathKind)> {
    match search(world, start, goal, robot_radius) {
        Search::Found(p, kind) => Some((p, kind)),
        Search::NoneExists | Search::NoneFound => None,
    }
}

/// The outcome of [`search`].
#[derive(Debug, Clone, PartialEq)]
pub enum Search {
    /// A path, exact or from the corridor search.
    Found(ShortestPath, PathKind),
    /// The exact search is exhaustive and found nothing: no collision-free path exists for the
    /// disc (or the radius, start or goal is invalid, or an endpoint is blocked).
    NoneExists,
    /// Only the (non-exhaustive) corridor search ran, and it found nothing: a path may still
    /// exist outside the corridors tried.
    NoneFound,
}

/// [`seed_path`], telling "no path exists" (exhaustive search) apart from "none found" (the
/// corridor search gave up), so that a caller never claims the first when only the second holds.
pub fn search(world: &World, start: Point, goal: Point, robot_radius: Real) -> Search {
    match exact(world, start, goal, robot_radius) {
        Ok(Some(p)) => Search::Found(p, PathKind::Exact),
        Ok(None) => Search::NoneExists,
        Err(TooLarge) => {
            let Some(scene) = Scene::new(world, start, goal, robot_radius) else { return Search::NoneExists };
            let mut half_width = CORRIDOR_HALF_WIDTH;
            for _ in 0..CORRIDOR_ROUNDS {
                let region = Region::Corridor { half_width, max_edge: CORRIDOR_MAX_EDGE };
                match scene.solve_in(region) {
                    Ok(Some((length, pieces))) => {
                        return Search::Found(finish(start, length, pieces), PathKind::Corridor)
                    }
                    Ok(None) => half_width *= 2.0,
                    Err(TooLarge) => return Search::NoneFound,
                }
            }
            Search::NoneFound
        }
    }
}

/// Radius of the largest disc centred at `base_link` (the origin) that lies inside one piece of
/// `footprint`, m (0 for a point robot, or when the origin is outside every piece).
///
/// Any place the footprint can be, this disc can be too (it is a subset of the footprint at
/// every heading), so the disc's shortest path is a lower bound on the footprint's. The
/// inscribed half-width is not: for a car whose `base_link` is the rear axle, a disc of the
/// half-width about the axle sticks out behind the chassis. A disc that fits only in the union
/// of several pieces is not found; the radius is then smaller than it could be, which keeps the
/// bound valid.
pub fn base_link_disc_radius(footprint: &crate::robot::Footprint) -> Real {
    use crate::robot::FootprintShape;
    let piece = |p: &FootprintShape| -> Real {
        match p {
            FootprintShape::Disc { center, radius } => radius - center[0].hypot(center[1]),
            FootprintShape::Rectangle { center, size, yaw } => {
                // The origin in the rectangle's frame.
                let (s, c) = yaw.sin_cos();
                let (dx, dy) = (-center[0], -center[1]);
                let (lx, ly) = (c * dx + s * dy, -s * dx + c * dy);
                (size[0] / 2.0 - lx.abs()).min(size[1] / 2.0 - ly.abs())
            }
            FootprintShape::ConvexPolygon { vertices } => {
                // Signed distance of the origin to each edge's line, positive inside, for either
                // winding.
                let sign = if signed_area(vertices) >= 0.0 { 1.0 } else { -1.0 };
                let n = vertices.len();
                (0..n)
                    .map(|i| {
                        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
                        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
                        let len = ex.hypot(ey);
                        if len == 0.0 {
                            return Real::INFINITY;
                        }
                        sign * (ex * (-a[1]) - ey * (-a[0])) / len
                    })
                    .fold(Real::INFINITY, Real::min)
            }
        }
    };
    footprint.pieces().iter().map(piece).filter(|r| r.is_finite()).fold(0.0, Real::max)
}

/// [`shortest_path`], telling "too large to search" apart from the other reasons for `None`.
fn exact(world: &World, start: Point, goal: Point, robot_radius: Real) -> Result<Option<ShortestPath>, TooLarge> {
    if !(robot_radius.is_finite() && robot_radius >= 0.0 && start.is_finite() && goal.is_finite()) {
        return Ok(None);
    }
    let Some(scene) = Scene::new(world, start, goal, robot_radius) else { return Ok(None) };
    if !scene.point_free(start) || !scene.point_free(goal) {
        return Ok(None);
    }
    let direct = (goal - start).length();
    if direct < MIN_SEGMENT {
        return Ok(Some(ShortestPath { length: 0.0, waypoints: vec![start], pieces: Vec::new() }));
    }
    if scene.segment_free(start, goal) {
        return Ok(Some(finish(start, direct, vec![PathPiece::Line { from: start, to: goal }])));
    }
    // Every point of the (shrunk) bounds is within this sum of distances to start and goal, so
    // a search limit of `whole` takes every circle: the last round searches without limits.
    let whole = [scene.lo, Point::new(scene.hi.x, scene.lo.y), scene.hi, Point::new(scene.lo.x, scene.hi.y)]
        .iter()
        .map(|&c| (c - start).length() + (c - goal).length())
        .fold(0.0, Real::max);
    // Start thin (most maps are crossed within a few per cent of the straight line) and widen
    // fourfold while the ellipse holds no path.
    let mut limit = 1.05 * direct;
    loop {
        let round = if limit >= whole { None } else { Some(limit) };
        match scene.solve(round) {
            Err(TooLarge) => return Err(TooLarge),
            Ok(Some((length, pieces))) if round.is_none() || length <= limit + TOL => {
                return Ok(Some(finish(start, length, pieces)));
            }
            // A path exists but longer than the limit: a shorter one might touch circles left
            // out. With the limit raised to its length the next round is exact.
            Ok(Some((length, _))) => limit = length,
            Ok(None) if round.is_none() => return Ok(None),
            Ok(None) => limit = direct + 4.0 * (limit - direct),
        }
    }
}

/// Builds the result from the pieces: drops zero-length pieces, lays out the waypoints.
fn finish(start: Point, length: Real, pieces: Vec<PathPiece>) -> ShortestPath {
    let pieces: Vec<PathPiece> = pieces.into_iter().filter(|p| p.length() > MIN_SEGMENT).collect();
    let mut waypoints = vec![start];
    for piece in &pieces {
        match *piece {
            PathPiece::Line { to, .. } => waypoints.push(to),
            PathPiece::Arc { center, radius, from_angle, sweep } => {
                // The polyline through the points at angles from_angle + (k + 1/2) step, at
                // radius / cos(step / 2), is tangent to the arc at every from_angle + k step: it
                // stays outside the circle and deviates from it by radius (1/cos(step/2) - 1).
                let by_spacing = (radius * sweep.abs() / WAYPOINT_SPACING).ceil();
                let max_step = 2.0 * (radius / (radius + WAYPOINT_DEVIATION)).acos();
                let by_deviation = (sweep.abs() / max_step).ceil();
                let n = by_spacing.max(by_deviation).max(1.0) as usize;
                let step = sweep / n as Real;
                let outer = radius / (step / 2.0).cos();
                for k in 0..n {
                    waypoints.push(center + outer * Point::from_angle(from_angle + (k as Real + 0.5) * step));
                }
                waypoints.push(piece.end());
            }
        }
    }
    ShortestPath { length, waypoints, pieces }
}

// ---------------------------------------------------------------------------------------------
// The scene: blockers (grown convex parts) for collision tests, circles for the graph.

/// A convex part of an obstacle, grown: the exact geometry of the collision tests.
enum Geom {
    /// A grown circle: centre and grown radius.
    Ball { c: Point, rho: Real },
    /// A convex polygon, counter-clockwise, with outward unit edge normals; grown by the robot
    /// radius.
    Poly { verts: Vec<Point>, normals: Vec<Point> },
}

struct Blocker {
    obstacle: usize,
    geom: Geom,
}

/// A convex polygon vertex: unit directions to its neighbours and the outward unit normals of
/// the incoming and outgoing edges (the normal cone of the vertex lies between them).
#[derive(Clone, Copy)]
struct Vertex {
    to_prev: Point,
    to_next: Point,
    n_in: Point,
    n_out: Point,
}

/// A tangent circle: start and goal (radius 0, no obstacle), a grown circle obstacle, or a
/// circle about a convex polygon vertex.
struct Circle {
    c: Point,
    rho: Real,
    obstacle: Option<usize>,
    vertex: Option<Vertex>,
}

struct Scene {
    r: Real,
    /// The bounds shrunk by the robot radius.
    lo: Point,
    hi: Point,
    blockers: Vec<Blocker>,
    bvh: Bvh,
    /// Index 0 is the start, 1 the goal.
    circles: Vec<Circle>,
}

/// The search would need more than [`MAX_CIRCLES`] circles.
struct TooLarge;

/// Which circles and circle pairs one search round takes.
#[derive(Clone, Copy)]
enum Region {
    /// All of them.
    All,
    /// Those a path of at most this length (m) could visit.
    Ellipse(Real),
    /// Circles within `half_width` (m) of the start–goal segment, and pairs at most `max_edge`
    /// (m) apart.
    Corridor { half_width: Real, max_edge: Real },
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Side {
    Left,
    Right,
    /// The obstacle straddles the segment's line (it touches head-on at an end).
    Both,
}

/// Where a segment touches an obstacle: parameter interval along it (m) and the side.
#[derive(Debug)]
struct Contact {
    obstacle: usize,
    t0: Real,
    t1: Real,
    side: Side,
}

enum Hit {
    Clear,
    Blocked,
    Touch(Contact),
}

fn cross(a: Point, b: Point) -> Real {
    a.perp_dot(b)
}

/// Outward unit normal of a counter-clockwise polygon edge with direction `e`.
fn outward(e: Point) -> Point {
    Point::new(e.y, -e.x).normalize()
}

fn point_segment_distance(p: Point, a: Point, b: Point) -> Real {
    let ab = b - a;
    let l2 = ab.length_squared();
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (a + ab * t - p).length()
}

/// Signed distance from `p` to a convex counter-clockwise polygon (negative inside).
fn polygon_signed_distance(verts: &[Point], normals: &[Point], p: Point) -> Real {
    let deepest = verts.iter().zip(normals).map(|(v, n)| n.dot(p - *v)).fold(Real::NEG_INFINITY, Real::max);
    if deepest <= 0.0 {
        return deepest;
    }
    (0..verts.len())
        .map(|k| point_segment_distance(p, verts[k], verts[(k + 1) % verts.len()]))
        .fold(Real::INFINITY, Real::min)
}

/// Whether segment `a`–`b` meets `aabb` (slab test).
fn segment_meets_aabb(a: Point, b: Point, aabb: &Aabb) -> bool {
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

/// A polygon from the map, counter-clockwise.
fn ccw(vertices: &[[Real; 2]]) -> Vec<Point> {
    let mut v: Vec<Point> = vertices.iter().map(|p| Point::new(p[0], p[1])).collect();
    if signed_area(vertices) < 0.0 {
        v.reverse();
    }
    v
}

fn rectangle_corners(center: [Real; 2], size: [Real; 2], angle: Real) -> Vec<Point> {
    let (c, rot) = (Point::new(center[0], center[1]), Point::from_angle(angle));
    let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
    [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)].iter().map(|&(x, y)| c + rot.rotate(Point::new(x, y))).collect()
}

/// Wraps an angle into [0, 2π).
fn wrap_positive(a: Real) -> Real {
    let w = a.rem_euclid(TAU);
    if w >= TAU {
        0.0
    } else {
        w
    }
}

/// Wraps an angle into [-π, π).
fn wrap_signed(a: Real) -> Real {
    wrap_positive(a + PI) - PI
}

/// The common tangents of two circles (radius 0 for a point), as (tangent point on the first,
/// its outward normal, tangent point on the second, its outward normal). Outer tangents leave
/// both circles on the same side, inner ones (only for two proper, separate circles) on
/// opposite sides. Degenerate tangents (circles touching or one inside the other) are left out:
/// they pass through a touching point, which is no passage.
fn tangents(c1: Point, r1: Real, c2: Point, r2: Real) -> Vec<(Point, Point, Point, Point)> {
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

impl Scene {
    fn new(world: &World, start: Point, goal: Point, r: Real) -> Option<Scene> {
        let b = world.bounds();
        let (lo, hi) = (b.min + Point::splat(r), b.max - Point::splat(r));
        if lo.x > hi.x + TOL || lo.y > hi.y + TOL {
            return None;
        }
        let mut blockers = Vec::with_capacity(world.parts().len());
        let mut aabbs = Vec::with_capacity(world.parts().len());
        for part in world.parts() {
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
            aabbs.push(aabb.loosened(TOL));
            blockers.push(Blocker { obstacle: part.obstacle, geom });
        }
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &aabbs);

        let mut circles = vec![
            Circle { c: start, rho: 0.0, obstacle: None, vertex: None },
            Circle { c: goal, rho: 0.0, obstacle: None, vertex: None },
        ];
        for (index, obstacle) in world.obstacles().iter().enumerate() {
            let outline = match &obstacle.shape {
                ObstacleShape::Circle { center, radius } => {
                    let c = Point::new(center[0], center[1]);
                    circles.push(Circle { c, rho: radius + r, obstacle: Some(index), vertex: None });
                    continue;
                }
                ObstacleShape::Rectangle { center, size, angle } => rectangle_corners(*center, *size, *angle),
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
        Some(Scene { r, lo, hi, blockers, bvh, circles })
    }

    /// Whether a point is in the closed free space (touching allowed).
    fn point_free(&self, p: Point) -> bool {
        if p.x < self.lo.x - TOL || p.y < self.lo.y - TOL || p.x > self.hi.x + TOL || p.y > self.hi.y + TOL {
            return false;
        }
        let aabb = Aabb::new(p, p);
        let free = self.bvh.intersect_aabb(&aabb).all(|leaf| self.clearance(&self.blockers[leaf as usize], p) >= -TOL);
        free
    }

    /// Signed distance from `p` to a grown blocker.
    fn clearance(&self, b: &Blocker, p: Point) -> Real {
        match &b.geom {
            Geom::Ball { c, rho } => (p - *c).length() - rho,
            Geom::Poly { verts, normals } => polygon_signed_distance(verts, normals, p) - self.r,
        }
    }

    /// Whether the segment `a`–`b` is in the closed free space and squeezes through no pinch.
    fn segment_free(&self, a: Point, b: Point) -> bool {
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
        let u = ab / len;
        let mut contacts = Vec::new();
        for leaf in self.bvh.leaves(|node| segment_meets_aabb(a, b, &node.aabb())) {
            match self.segment_hit(&self.blockers[leaf as usize], a, b, u, len) {
                Hit::Clear => {}
                Hit::Blocked => return false,
                Hit::Touch(c) => contacts.push(c),
            }
        }
        self.wall_contacts(a, b, u, len, &mut contacts);
        !pinched(&contacts)
    }

    /// The segment against one grown blocker.
    fn segment_hit(&self, blocker: &Blocker, a: Point, b: Point, u: Point, len: Real) -> Hit {
        let left = u.perp();
        match &blocker.geom {
            Geom::Ball { c, rho } => {
                let t = (*c - a).dot(u).clamp(0.0, len);
                let d = (a + u * t - *c).length() - rho;
                if d < -TOL {
                    return Hit::Blocked;
                }
                if d > TOL {
                    return Hit::Clear;
                }
                let offset = left.dot(*c - a);
                let side = if offset >= rho - 2.0 * TOL {
                    Side::Left
                } else if offset <= -(rho - 2.0 * TOL) {
                    Side::Right
                } else {
                    Side::Both
                };
                Hit::Touch(Contact { obstacle: blocker.obstacle, t0: t, t1: t, side })
            }
            Geom::Poly { verts, normals } => {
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
                // Touching: the contact runs between the touching vertices' feet on the segment
                // and the touching segment ends.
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
                    (t0, t1) = (0.0, len);
                }
                let side = if lo >= -TOL {
                    Side::Left
                } else if hi <= TOL {
                    Side::Right
                } else {
                    Side::Both
                };
                Hit::Touch(Contact { obstacle: blocker.obstacle, t0, t1, side })
            }
        }
    }

    /// Contacts of a segment (already inside the shrunk bounds) with the bounds.
    fn wall_contacts(&self, a: Point, b: Point, u: Point, len: Real, out: &mut Vec<Contact>) {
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
    fn arc_candidates(&self, ci: usize) -> Vec<usize> {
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
    fn arc_free(&self, ci: usize, candidates: &[usize], from: Real, sweep: Real) -> bool {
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
                    // The points of the circle within rho + TOL of c form one angular interval.
                    let reach = rho + TOL;
                    let d = (*c - circle.c).length();
                    if d < TOL {
                        if reach >= circle.rho {
                            return false;
                        }
                        continue;
                    }
                    let k = (circle.rho * circle.rho + d * d - reach * reach) / (2.0 * circle.rho * d);
                    if k >= 1.0 {
                        continue;
                    }
                    if k <= -1.0 {
                        return false;
                    }
                    let half = k.acos();
                    let mid = wrap_positive((c.y - circle.c.y).atan2(c.x - circle.c.x) - from);
                    if mid - half <= sweep || mid + half >= TAU {
                        return false;
                    }
                }
                Geom::Poly { .. } => polygons.push(b),
            }
        }
        // Clearance from polygons and bounds: 1-Lipschitz in the point, so at most rho·|Δθ|
        // lower anywhere within Δθ of where it is measured.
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
    fn tangent_fits(&self, ci: usize, n: Point, dir: Point) -> bool {
        let circle = &self.circles[ci];
        let Some(v) = &circle.vertex else { return true };
        if circle.rho > 0.0 {
            cross(v.n_in, n) >= -ANG_TOL && cross(n, v.n_out) >= -ANG_TOL
        } else {
            let (s1, s2) = (cross(dir, v.to_prev), cross(dir, v.to_next));
            !((s1 > ANG_TOL && s2 < -ANG_TOL) || (s1 < -ANG_TOL && s2 > ANG_TOL))
        }
    }

    /// One search round. With `limit`, only circles and circle pairs that a path of that length
    /// could visit; without, all. Returns the length and pieces of the shortest path in the
    /// graph, if the goal is reachable.
    fn solve(&self, limit: Option<Real>) -> Result<Option<(Real, Vec<PathPiece>)>, TooLarge> {
        self.solve_in(match limit {
            Some(l) => Region::Ellipse(l),
            None => Region::All,
        })
    }

    /// One search round over the circles and circle pairs of `region`.
    fn solve_in(&self, region: Region) -> Result<Option<(Real, Vec<PathPiece>)>, TooLarge> {
        let (s, g) = (self.circles[0].c, self.circles[1].c);
        let n = self.circles.len();
        let to_start: Vec<Real> = self.circles.iter().map(|c| ((c.c - s).length() - c.rho).max(0.0)).collect();
        let to_goal: Vec<Real> = self.circles.iter().map(|c| ((c.c - g).length() - c.rho).max(0.0)).collect();
        let limit = match region {
            Region::Ellipse(l) => Some(l),
            _ => None,
        };
        let within = |l: Real| l <= limit.unwrap_or(Real::INFINITY) + TOL;
        let selected: Vec<usize> = match region {
            Region::Corridor { half_width, .. } => (0..n)
                .filter(|&i| {
                    let c = &self.circles[i];
                    i < 2 || point_segment_distance(c.c, s, g) - c.rho <= half_width
                })
                .collect(),
            _ => (0..n).filter(|&i| i < 2 || within(to_start[i] + to_goal[i])).collect(),
        };
        let cap = match region {
            Region::Corridor { .. } => MAX_CORRIDOR_CIRCLES,
            _ => MAX_CIRCLES,
        };
        if selected.len() - 2 > cap {
            return Err(TooLarge);
        }
        // In a corridor, pairs further apart than `max_edge` get no tangents: sorted by x, each
        // circle only meets the circles within that reach, so the work is linear in the
        // circle count rather than quadratic.
        let max_edge = match region {
            Region::Corridor { max_edge, .. } => Some(max_edge),
            _ => None,
        };
        let mut selected = selected;
        if max_edge.is_some() {
            selected[2..].sort_by(|&a, &b| self.circles[a].c.x.total_cmp(&self.circles[b].c.x));
        }
        let rho_max = selected.iter().map(|&i| self.circles[i].rho).fold(0.0, Real::max);

        let mut graph = Graph::default();
        let mut point_node: Vec<Option<usize>> = vec![None; n];
        let mut on_circle: Vec<Vec<usize>> = vec![Vec::new(); n];
        let (source, target) = (graph.add_node(0, s, 0.0), graph.add_node(1, g, 0.0));
        (point_node[0], point_node[1]) = (Some(source), Some(target));
        // A start or goal on a circle has no tangent to it: it joins the circle's arcs instead.
        for &i in &selected[2..] {
            let c = &self.circles[i];
            for (p, id) in [(s, source), (g, target)] {
                if c.rho > 0.0 && ((p - c.c).length() - c.rho).abs() <= TOL {
                    let on = graph.add_node(i, p, (p.y - c.c.y).atan2(p.x - c.c.x));
                    on_circle[i].push(on);
                    graph.add_edge(id, on, 0.0, None);
                }
            }
        }
        let mut node = |graph: &mut Graph, ci: usize, p: Point, normal: Point| -> usize {
            if self.circles[ci].rho == 0.0 {
                *point_node[ci].get_or_insert_with(|| graph.add_node(ci, p, 0.0))
            } else {
                let id = graph.add_node(ci, p, normal.y.atan2(normal.x));
                on_circle[ci].push(id);
                id
            }
        };
        for (k, &i) in selected.iter().enumerate() {
            let ci = &self.circles[i];
            for &j in &selected[k + 1..] {
                if i == 0 && j == 1 {
                    continue; // the caller tested the straight line
                }
                let cj = &self.circles[j];
                if let Some(reach) = max_edge {
                    // Start and goal (the first two) meet every circle; the rest are sorted by x.
                    if k >= 2 && cj.c.x - ci.c.x > reach + 2.0 * rho_max {
                        break;
                    }
                    if (cj.c - ci.c).length() - ci.rho - cj.rho > reach {
                        continue;
                    }
                }
                if limit.is_some() {
                    let gap = ((cj.c - ci.c).length() - ci.rho - cj.rho).max(0.0);
                    if !within((to_start[i] + gap + to_goal[j]).min(to_start[j] + gap + to_goal[i])) {
                        continue;
                    }
                }
                for (p1, n1, p2, n2) in tangents(ci.c, ci.rho, cj.c, cj.rho) {
                    let d = p2 - p1;
                    let len = d.length();
                    if len < MIN_SEGMENT {
                        continue;
                    }
                    let dir = d / len;
                    if !self.tangent_fits(i, n1, dir) || !self.tangent_fits(j, n2, -dir) || !self.segment_free(p1, p2) {
                        continue;
                    }
                    let a = node(&mut graph, i, p1, n1);
                    let b = node(&mut graph, j, p2, n2);
                    graph.add_edge(a, b, len, None);
                }
            }
        }

        for (ci, ids) in on_circle.iter_mut().enumerate() {
            if ids.len() < 2 {
                continue;
            }
            ids.sort_by(|&a, &b| graph.angle[a].total_cmp(&graph.angle[b]));
            let candidates = self.arc_candidates(ci);
            let rho = self.circles[ci].rho;
            for k in 0..ids.len() {
                let (a, b) = (ids[k], ids[(k + 1) % ids.len()]);
                let sweep = wrap_positive(graph.angle[b] - graph.angle[a]);
                if self.arc_free(ci, &candidates, graph.angle[a], sweep) {
                    graph.add_edge(a, b, rho * sweep, Some(sweep));
                }
            }
        }

        Ok(graph.dijkstra(source, target).map(|(length, route)| {
            let pieces = route
                .into_iter()
                .map(|(from, to, sweep)| match sweep {
                    None => PathPiece::Line { from: graph.point[from], to: graph.point[to] },
                    Some(sweep) => {
                        let c = &self.circles[graph.circle[from]];
                        PathPiece::Arc { center: c.c, radius: c.rho, from_angle: graph.angle[from], sweep }
                    }
                })
                .collect();
            (length, pieces)
        }))
    }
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

// ---------------------------------------------------------------------------------------------
// The graph and Dijkstra.

#[derive(Default)]
struct Graph {
    point: Vec<Point>,
    circle: Vec<usize>,
    angle: Vec<Real>,
    /// (to, weight, sweep from this node's angle for an arc).
    adj: Vec<Vec<(usize, Real, Option<Real>)>>,
}

impl Graph {
    fn add_node(&mut self, circle: usize, p: Point, angle: Real) -> usize {
        self.point.push(p);
        self.circle.push(circle);
        self.angle.push(angle);
        self.adj.push(Vec::new());
        self.point.len() - 1
    }

    /// An undirected edge; an arc's `sweep` is counter-clockwise from `a` to `b`.
    fn add_edge(&mut self, a: usize, b: usize, w: Real, sweep: Option<Real>) {
        self.adj[a].push((b, w, sweep));
        self.adj[b].push((a, w, sweep.map(|s| -s)));
    }

    /// The shortest route as (from, to, arc sweep) steps.
    #[allow(clippy::type_complexity)]
    fn dijkstra(&self, source: usize, target: usize) -> Option<(Real, Vec<(usize, usize, Option<Real>)>)> {
        #[derive(PartialEq)]
        struct State(Real, usize);
        impl Eq for State {}
        impl Ord for State {
            fn cmp(&self, other: &Self) -> Ordering {
                other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
            }
        }
        impl PartialOrd for State {
            fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
                Some(self.cmp(other))
            }
        }
        let n = self.point.len();
        let mut dist = vec![Real::INFINITY; n];
        let mut prev: Vec<Option<(usize, Option<Real>)>> = vec![None; n];
        let mut heap = BinaryHeap::new();
        dist[source] = 0.0;
        heap.push(State(0.0, source));
        while let Some(State(d, u)) = heap.pop() {
            if d > dist[u] {
                continue;
            }
            if u == target {
                break;
            }
            for &(v, w, sweep) in &self.adj[u] {
                let nd = d + w;
                if nd < dist[v] {
                    dist[v] = nd;
                    prev[v] = Some((u, sweep));
                    heap.push(State(nd, v));
                }
            }
        }
        if !dist[target].is_finite() {
            return None;
        }
        let mut route = Vec::new();
        let mut at = target;
        while let Some((from, sweep)) = prev[at] {
            route.push((from, at, sweep));
            at = from;
        }
        route.reverse();
        Some((dist[target], route))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::Bounds;

    fn world(shapes: Vec<ObstacleShape>) -> World {
        let b = Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) };
        World::new(b, shapes).unwrap()
    }

    fn circle(x: Real, y: Real, radius: Real) -> ObstacleShape {
        ObstacleShape::Circle { center: [x, y], radius }
    }

    fn p(x: Real, y: Real) -> Point {
        Point::new(x, y)
    }

    /// Length of the pieces, and that they join up from start to goal.
    fn check_pieces(path: &ShortestPath, start: Point, goal: Point) {
        let mut at = start;
        for piece in &path.pieces {
            assert!((piece.start() - at).length() < 1e-9, "{piece:?} does not start at {at:?}");
            at = piece.end();
        }
        assert!((at - goal).length() < 1e-9);
        let total: Real = path.pieces.iter().map(PathPiece::length).sum();
        assert!((total - path.length).abs() < 1e-9, "{total} vs {}", path.length);
        assert_eq!(path.waypoints.first(), Some(&start));
        assert!((*path.waypoints.last().unwrap() - goal).length() < 1e-9);
    }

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

    #[test]
    fn empty_world_is_a_straight_line() {
        let w = world(vec![]);
        let (s, g) = (p(-10.0, 10.0), p(10.0, -10.0));
        let path = shortest_path(&w, s, g, 0.0).unwrap();
        assert!((path.length - (g - s).length()).abs() < 1e-12);
        assert_eq!(path.pieces, vec![PathPiece::Line { from: s, to: g }]);
        assert_eq!(path.waypoints, vec![s, g]);
        // The same start and goal: a path of length 0.
        assert_eq!(shortest_path(&w, s, s, 0.0).unwrap().length, 0.0);
    }

    #[test]
    fn one_circle_closed_form() {
        for r in [0.0, 0.5] {
            let w = world(vec![circle(0.0, 0.0, 1.0)]);
            let (s, g) = (p(-5.0, 0.0), p(5.0, 0.0));
            let path = shortest_path(&w, s, g, r).unwrap();
            let (rho, d) = (1.0 + r, 5.0);
            let expected = 2.0 * (d * d - rho * rho).sqrt() + rho * (PI - 2.0 * (rho / d).acos());
            assert!((path.length - expected).abs() < 1e-9, "r = {r}: {} vs {expected}", path.length);
            check_pieces(&path, s, g);
            assert_eq!(path.pieces.len(), 3);
            assert!(matches!(path.pieces[1], PathPiece::Arc { .. }));
            // Waypoints between start and goal: on the polyline round the arc, never inside the
            // grown circle, at most the deviation outside it, and at most the spacing apart.
            let inner = &path.waypoints[1..path.waypoints.len() - 1];
            for q in inner {
                let dc = q.length();
                assert!(dc >= rho - 1e-12 && dc <= rho + WAYPOINT_DEVIATION + 1e-12, "{q:?}");
            }
            for pair in inner.windows(2) {
                assert!((pair[1] - pair[0]).length() <= WAYPOINT_SPACING * 1.001);
            }
        }
    }

    #[test]
    fn start_or_goal_inside_an_obstacle() {
        let w = world(vec![circle(0.0, 0.0, 1.0)]);
        assert!(shortest_path(&w, p(0.5, 0.0), p(5.0, 0.0), 0.0).is_none());
        assert!(shortest_path(&w, p(-5.0, 0.0), p(1.2, 0.0), 0.3).is_none());
        // Touching is allowed.
        assert!(shortest_path(&w, p(-5.0, 0.0), p(1.0, 0.0), 0.0).is_some());
        // Outside the bounds shrunk by the radius.
        assert!(shortest_path(&w, p(-10.0, 10.0), p(5.0, 5.0), 0.3).is_none());
        assert!(shortest_path(&w, p(-10.0, 10.0), p(5.0, 5.0), 0.0).is_some());
    }

    #[test]
    fn u_trap_closed_form() {
        let u = ObstacleShape::Polygon {
            vertices: vec![
                [-3.0, -4.0],
                [3.0, -4.0],
                [3.0, 4.0],
                [-3.0, 4.0],
                [-3.0, 3.0],
                [2.0, 3.0],
                [2.0, -3.0],
                [-3.0, -3.0],
            ],
        };
        let w = world(vec![u]);
        let (s, g) = (p(-8.0, 0.0), p(8.0, 0.0));
        // Point robot: over the corners (-3, 4) and (3, 4) (or below, symmetrically).
        let path = shortest_path(&w, s, g, 0.0).unwrap();
        let expected = 2.0 * 41f64.sqrt() + 6.0;
        assert!((path.length - expected).abs() < 1e-9, "{} vs {expected}", path.length);
        check_pieces(&path, s, g);
        // Disc robot: tangents to circles of radius r about the corners, the offset edge, and
        // two arcs turning by the tangent's direction.
        let r = 0.3;
        let path = shortest_path(&w, s, g, r).unwrap();
        let d2: Real = 41.0;
        let turn = 4f64.atan2(5.0) + (r / d2.sqrt()).asin();
        let expected = 2.0 * (d2 - r * r).sqrt() + 6.0 + 2.0 * r * turn;
        assert!((path.length - expected).abs() < 1e-9, "{} vs {expected}", path.length);
        check_pieces(&path, s, g);
    }

    #[test]
    fn touching_circles_leave_no_gap() {
        // A column of unit circles touching each other and both bounds: a closed wall.
        let wall: Vec<ObstacleShape> = (0..10).map(|i| circle(0.0, -9.0 + 2.0 * i as Real, 1.0)).collect();
        let (s, g) = (p(-5.0, 0.5), p(5.0, -0.5));
        assert!(shortest_path(&world(wall.clone()), s, g, 0.0).is_none());
        // Not even along the common tangent through a touching point, (0, 0) here.
        assert!(shortest_path(&world(wall.clone()), p(-5.0, 0.0), p(5.0, 0.0), 0.0).is_none());
        // Nor along a circle through its touching point: from the notch left of (0, 2) into
        // the one right of it, round the circle at (0, 1).
        assert!(shortest_path(&world(wall.clone()), p(-1.0, 2.0), p(1.0, 2.0), 0.0).is_none());
        // Without the top circle a 2 m gap opens at the top, and the path goes over the circle
        // at (0, 7): two tangents of about 8.1 m and 9.0 m and an arc of 2.1 m.
        let open: Vec<ObstacleShape> = wall[..9].to_vec();
        let path = shortest_path(&world(open), s, g, 0.0).unwrap();
        check_pieces(&path, s, g);
        assert!(path.length > 17.0 && path.length < 19.5, "{}", path.length);
        // A gap of 0.05 m between two big circles at y = 0: a point passes straight through, a
        // disc of radius 0.03 must go round.
        let w = world(vec![circle(0.0, -4.525, 4.5), circle(0.0, 4.525, 4.5)]);
        let thin = shortest_path(&w, s, g, 0.0).unwrap();
        let fat = shortest_path(&w, s, g, 0.03).unwrap();
        assert!((thin.length - (g - s).length()).abs() < 1e-12, "{}", thin.length);
        assert!(fat.length > thin.length + 1.0, "{} vs {}", fat.length, thin.length);
        check_pieces(&fat, s, g);
    }

    #[test]
    fn abutting_rectangles_are_one_wall() {
        // Three rectangles side by side make one 6 m wall; the path runs along its top corners
        // (-3, 1) and (3, 1), touching all three.
        let rects: Vec<ObstacleShape> = (0..3)
            .map(|i| ObstacleShape::Rectangle { center: [-2.0 + 2.0 * i as Real, 0.0], size: [2.0, 2.0], angle: 0.0 })
            .collect();
        let w = world(rects);
        let (s, g) = (p(-6.0, 0.0), p(6.0, 0.0));
        let path = shortest_path(&w, s, g, 0.0).unwrap();
        let expected = 2.0 * 10f64.sqrt() + 6.0;
        assert!((path.length - expected).abs() < 1e-9, "{} vs {expected}", path.length);
        check_pieces(&path, s, g);
    }

    #[test]
    fn rectangle_corners_and_concave_vertices() {
        let c = rectangle_corners([1.0, 2.0], [4.0, 2.0], 0.0);
        assert_eq!(c, vec![p(-1.0, 1.0), p(3.0, 1.0), p(3.0, 3.0), p(-1.0, 3.0)]);
        // An L: five convex vertices, the reflex one (1, 1) gets no circle.
        let l = ObstacleShape::Polygon {
            vertices: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]],
        };
        let w = world(vec![l]);
        let scene = Scene::new(&w, p(-5.0, 0.0), p(5.0, 0.0), 0.0).unwrap();
        let vertices: Vec<Point> = scene.circles[2..].iter().map(|c| c.c).collect();
        assert_eq!(vertices.len(), 5);
        assert!(!vertices.contains(&p(1.0, 1.0)));
    }

    #[test]
    fn arcs_blocked_by_an_overlapping_circle() {
        // Two overlapping circles: the path from left to right goes round both as one blob,
        // never along the part of one circle inside the other.
        let w = world(vec![circle(-0.8, 0.0, 1.0), circle(0.8, 0.0, 1.0)]);
        let (s, g) = (p(-6.0, 0.0), p(6.0, 0.0));
        let path = shortest_path(&w, s, g, 0.0).unwrap();
        check_pieces(&path, s, g);
        for q in &path.waypoints {
            assert!((*q - p(-0.8, 0.0)).length() >= 1.0 - 1e-9 && (*q - p(0.8, 0.0)).length() >= 1.0 - 1e-9);
        }
        // Symmetric: tangent to each circle, a bridging outer tangent y = ±1, so the length is
        // two tangents, two arcs and 1.6 m.
        let (d, rho): (Real, Real) = (5.2, 1.0);
        let expected = 2.0 * (d * d - rho * rho).sqrt() + 2.0 * rho * (PI / 2.0 - (rho / d).acos()) + 1.6;
        assert!((path.length - expected).abs() < 1e-9, "{} vs {expected}", path.length);
    }
}
