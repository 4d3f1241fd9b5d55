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
//! for minutes ([`seed_path`] then searches a corridor).
//!
//! Only convex corners of the *union* of the obstacles get circles: a polygon vertex inside
//! another obstacle, or where two obstacles meet so that no outward directions of positive angle
//! have it as their nearest point (side by side, corner to corner), carries no shortest path.
//! On an imported occupancy grid, whose rectangles abut everywhere, this keeps about a quarter
//! to a third of the rectangle corners (8,338 → 2,231 on Nav2's warehouse map).

mod geom;
mod graph;
mod scene;
mod search;

use crate::geometry::polygon::signed_area;
use crate::geometry::{Point, Real};
use crate::world::World;
use geom::{MIN_SEGMENT, TOL};
use scene::Scene;
use search::{Region, TooLarge};

/// Most tangent circles (grown circle obstacles plus the polygon vertices that are convex corners
/// of the obstacles' union) that one exact search may consider; beyond it [`shortest_path`]
/// returns `None` and [`seed_path`] searches a corridor, rather than run for minutes. The graph
/// grows with the square of this number: Nav2's warehouse map (2,231 corners, nearly all in reach
/// of its 67 m path) takes about 2 s on one core, 500 random polygons (2,000 corners) about half
/// a second.
pub const MAX_CIRCLES: usize = 4000;

/// Most tangent circles one [`seed_path`] corridor round may take; its pairs are limited to
/// [`CORRIDOR_MAX_EDGE`], so the work grows linearly with this number.
pub const MAX_CORRIDOR_CIRCLES: usize = 12_000;

/// Most circle pairs one [`seed_path`] corridor round may test for tangents; beyond it the
/// round gives up (as past [`MAX_CORRIDOR_CIRCLES`]) and the planner goes without this seed.
/// [`CORRIDOR_MAX_EDGE`] keeps the pairs linear in the circles only where corners are sparse:
/// a concave polygon with thousands of corners within 4 m of each other (a comb with 3 mm
/// teeth) would otherwise ask for tens of millions of collision sweeps.
pub const MAX_CORRIDOR_PAIRS: usize = 2_000_000;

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
///
/// ```
/// use slimepath::bound::{shortest_path, PathPiece};
/// use slimepath::geometry::Point;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// // One unit circle between start and goal, 10 m apart.
/// let bounds = Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) };
/// let world = World::new(bounds, vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]).unwrap();
/// let (start, goal) = (Point::new(-5.0, 0.0), Point::new(5.0, 0.0));
/// let point = shortest_path(&world, start, goal, 0.0).expect("a path");
/// // Tangent, arc, tangent: 2·√(5² − 1²) + (π − 2·acos(1/5)) m.
/// let exact = 2.0 * 24f64.sqrt() + (std::f64::consts::PI - 2.0 * (0.2f64).acos());
/// assert!((point.length - exact).abs() < 1e-9);
/// assert!(matches!(point.pieces[1], PathPiece::Arc { .. }));
/// // A disc of radius 0.5 m goes round the circle grown to 1.5 m: a longer bound.
/// let disc = shortest_path(&world, start, goal, 0.5).unwrap();
/// assert!(disc.length > point.length);
/// ```
pub fn shortest_path(world: &World, start: Point, goal: Point, robot_radius: Real) -> Option<ShortestPath> {
    exact(world, start, goal, robot_radius, MAX_CIRCLES).ok().flatten()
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
    match exact(world, start, goal, robot_radius, MAX_CIRCLES) {
        Ok(Some(p)) => Search::Found(p, PathKind::Exact),
        Ok(None) => Search::NoneExists,
        Err(TooLarge) => {
            let Some(scene) = Scene::new(world, start, goal, robot_radius) else { return Search::NoneExists };
            let mut half_width = CORRIDOR_HALF_WIDTH;
            for _ in 0..CORRIDOR_ROUNDS {
                let region = Region::Corridor { half_width, max_edge: CORRIDOR_MAX_EDGE };
                match scene.solve_in(region, MAX_CORRIDOR_CIRCLES) {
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

/// [`shortest_path`] with at most `cap` circles per round, telling "too large to search" apart
/// from the other reasons for `None`.
///
/// The rounds of the module docs: a straight line when it is free, else ellipses of growing
/// length limit (1.05 × the direct distance, then widened fourfold while they hold no path,
/// or raised to a found path's length to make the next round exact), until a round returns a
/// path no longer than its limit or the whole map has been searched.
fn exact(
    world: &World,
    start: Point,
    goal: Point,
    robot_radius: Real,
    cap: usize,
) -> Result<Option<ShortestPath>, TooLarge> {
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
        match scene.solve(round, cap) {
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
#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Bounds, ObstacleShape};
    use std::f64::consts::PI;

    /// A world in the 20 × 20 m box [−10, 10]² with these obstacles.
    fn world(shapes: Vec<ObstacleShape>) -> World {
        let b = Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) };
        World::new(b, shapes).unwrap()
    }

    /// A circle obstacle at (x, y), m.
    fn circle(x: Real, y: Real, radius: Real) -> ObstacleShape {
        ObstacleShape::Circle { center: [x, y], radius }
    }

    /// A point, m.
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

    /// With nothing in the way the path is the segment, and start = goal is a path of length 0.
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

    /// Round one circle: two tangents and an arc, against the closed form, for a point and a disc;
    /// the waypoints circumscribe the arc within the spacing and deviation promised.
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

    /// Blocked or out-of-bounds endpoints give no path; touching an obstacle is allowed.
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

    /// Out of a U-shaped trap, over its corners, against the closed form for a point and a disc.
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

    /// A wall of touching circles has no gap, not even through the touching points; a real gap
    /// lets a point through but not a disc wider than it.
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

    /// Rectangles side by side are one wall: the path goes over its outer corners.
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

    /// Cells of an occupancy grid: only the corners of their union get tangent circles, and the
    /// path is the one round the merged block.
    #[test]
    fn only_corners_of_the_union_get_circles() {
        let cell =
            |x: Real, y: Real| ObstacleShape::Rectangle { center: [x + 0.5, y + 0.5], size: [1.0, 1.0], angle: 0.0 };
        // A 4 × 2 block of unit cells: 32 cell corners, 4 corners of the union.
        let cells: Vec<ObstacleShape> = (0..8).map(|i| cell((i % 4) as Real - 2.0, (i / 4) as Real - 1.0)).collect();
        let (s, g) = (p(-6.0, 0.2), p(6.0, -0.3));
        let w = world(cells);
        let scene = Scene::new(&w, s, g, 0.3).unwrap();
        let mut corners: Vec<(Real, Real)> = scene.circles[2..].iter().map(|c| (c.c.x, c.c.y)).collect();
        corners.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(corners, vec![(-2.0, -1.0), (-2.0, 1.0), (2.0, -1.0), (2.0, 1.0)]);
        let block = world(vec![ObstacleShape::Rectangle { center: [0.0, 0.0], size: [4.0, 2.0], angle: 0.0 }]);
        for r in [0.0, 0.3] {
            let (cells, one) = (shortest_path(&w, s, g, r).unwrap(), shortest_path(&block, s, g, r).unwrap());
            assert!((cells.length - one.length).abs() < 1e-9, "r = {r}: {} vs {}", cells.length, one.length);
        }
        // Two cells corner to corner: their shared corner is no corner of the union (its
        // outward directions all point into a free quadrant nearer the cells' sides).
        let w = world(vec![cell(0.0, 0.0), cell(1.0, 1.0)]);
        let scene = Scene::new(&w, s, g, 0.3).unwrap();
        assert_eq!(scene.circles.len() - 2, 6);
        assert!(scene.circles.iter().all(|c| c.c != p(1.0, 1.0)));
        // Two thin triangles meeting at the origin within a quarter turn: the origin is a convex
        // corner of the union and keeps both its circles.
        let tri = |v: [[Real; 2]; 3]| ObstacleShape::Polygon { vertices: v.to_vec() };
        let w = world(vec![tri([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0]]), tri([[0.0, 0.0], [1.0, 2.0], [0.0, 2.0]])]);
        let scene = Scene::new(&w, s, g, 0.3).unwrap();
        assert_eq!(scene.circles.iter().filter(|c| c.c == p(0.0, 0.0)).count(), 2);
        // A cell inside a larger obstacle, and one whose corner lies on a circle obstacle's
        // boundary: those corners are dropped.
        let w = world(vec![
            ObstacleShape::Rectangle { center: [0.0, 0.0], size: [3.0, 3.0], angle: 0.0 },
            cell(-0.5, -0.5),
            ObstacleShape::Circle { center: [5.0, 5.0], radius: 1.0 },
            cell(6.0, 4.0),
        ]);
        let scene = Scene::new(&w, s, g, 0.0).unwrap();
        let near = |q: Point| scene.circles.iter().any(|c| (c.c - q).length() < 1e-12);
        assert!(!near(p(0.5, 0.5)) && near(p(1.5, 1.5)));
        assert!(!near(p(6.0, 5.0)) && near(p(7.0, 5.0)) && near(p(6.0, 4.0)));
    }

    /// An L-shaped polygon gets a tangent circle at each of its five convex vertices, none at
    /// the reflex one.
    #[test]
    fn rectangle_corners_and_concave_vertices() {
        let c = crate::geometry::polygon::rectangle_corners([1.0, 2.0], [4.0, 2.0], 0.0);
        assert_eq!(c, [p(-1.0, 1.0), p(3.0, 1.0), p(3.0, 3.0), p(-1.0, 3.0)]);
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

    /// Two overlapping circles are gone round as one blob, never along an arc inside the other.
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
