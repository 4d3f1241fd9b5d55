//! [`MapKind::Polygons`](super::MapKind::Polygons): small random convex polygons at a constant
//! density, with free headings: the scaling benchmark's maps (100 to 100,000 obstacles that
//! differ in size, not in difficulty).
//!
//! Placement is random sequential: draw a circumcircle, keep it unless it comes within [`GAP`]
//! of one already placed or within [`CLEAR_RADIUS`] of the start or goal, and draw a polygon
//! inside it. A uniform grid of placed circles makes each test cost what its neighbourhood
//! holds, so 100,000 obstacles take about as long per obstacle as 100.

use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape};
use rand::{RngExt, SeedableRng};
use std::f64::consts::TAU;

/// Side of the square map for 100 obstacles, m; it grows with `sqrt(n)` to keep the density.
pub const SIDE_PER_100: Real = 20.0;
/// Smallest side, m, so that a map with few obstacles still has room for both clear zones.
pub const MIN_SIDE: Real = 10.0;
/// Radius of the obstacle-free discs around the start and the goal, m.
pub const CLEAR_RADIUS: Real = 1.5;
/// Distance of the start and goal from their corners, along each axis, m.
pub const CORNER_OFFSET: Real = 2.0;
/// Circumradius range of the obstacles, m.
pub const RADIUS: std::ops::Range<Real> = 0.3..0.8;
/// Least distance between the circumcircles of two obstacles, m: obstacles never overlap.
pub const GAP: Real = 0.2;
/// Most obstacles `slimepath generate` writes: its map file (about 107 bytes an obstacle,
/// 10.7 MB at this count) must stay under the loader's
/// [`MAX_FILE_BYTES`](crate::io::map::MAX_FILE_BYTES) of 16 MiB, or no command could read it.
pub const MAX_OBSTACLES: usize = 100_000;

/// A square map of side `max(20·sqrt(n/100), 10)` m with its lower-left corner at the origin,
/// holding `n_obstacles` random convex polygons (triangles, quadrilaterals and pentagons, randomly
/// stretched and rotated, circumradius 0.3–0.8 m, vertices rounded to the millimetre), none
/// within [`CLEAR_RADIUS`] of the start (near the lower-left corner) or the goal (near the
/// upper-right one), and no two closer than [`GAP`] (measured between circumcircles).
///
/// Returns `(bounds, start, goal, obstacles)`; the same seed gives the same map. About 35% of
/// the area is taken by the circumcircles inflated by half the gap, well below the ~55% at
/// which random sequential placement jams, so placement always succeeds.
pub fn generate_polygon_map(n_obstacles: usize, seed: u64) -> (Bounds, Point, Point, Vec<ObstacleShape>) {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let side = (SIDE_PER_100 * (n_obstacles as Real / 100.0).sqrt()).max(MIN_SIDE);
    let bounds = Bounds { min: Point::new(0.0, 0.0), max: Point::new(side, side) };
    let start = Point::new(CORNER_OFFSET, CORNER_OFFSET);
    let goal = Point::new(side - CORNER_OFFSET, side - CORNER_OFFSET);

    // A uniform grid of placed circumcircles: cells as wide as the largest exclusion distance,
    // so a candidate only needs the 3×3 cells around it.
    let cell = 2.0 * RADIUS.end + GAP;
    let cells = ((side / cell).ceil() as usize).max(1);
    let mut grid: Vec<Vec<(Point, Real)>> = vec![Vec::new(); cells * cells];
    let cell_of = |p: Point| {
        let c = |v: Real| ((v / cell) as usize).min(cells - 1);
        (c(p.x), c(p.y))
    };

    let mut obstacles = Vec::with_capacity(n_obstacles);
    let budget = 1000 * (n_obstacles + 1);
    let mut attempts = 0;
    while obstacles.len() < n_obstacles {
        attempts += 1;
        assert!(attempts <= budget, "generate_polygon_map: could not place {n_obstacles} obstacles");
        let r = rng.random_range(RADIUS);
        let c = Point::new(rng.random_range(r..side - r), rng.random_range(r..side - r));
        // The slack covers the millimetre rounding of the vertices.
        if (c - start).length() < CLEAR_RADIUS + r + 0.01 || (c - goal).length() < CLEAR_RADIUS + r + 0.01 {
            continue;
        }
        let (cx, cy) = cell_of(c);
        let crowded = (cx.saturating_sub(1)..=(cx + 1).min(cells - 1)).any(|i| {
            (cy.saturating_sub(1)..=(cy + 1).min(cells - 1))
                .any(|j| grid[j * cells + i].iter().any(|&(q, rq)| (c - q).length() < r + rq + GAP))
        });
        if crowded {
            continue;
        }
        grid[cy * cells + cx].push((c, r));
        obstacles.push(ObstacleShape::Polygon { vertices: convex_polygon(&mut rng, c, r) });
    }
    (bounds, start, goal, obstacles)
}

/// A random convex polygon inside the circle of radius `r` about `c`, counter-clockwise.
fn convex_polygon(rng: &mut impl RngExt, c: Point, r: Real) -> Vec<[Real; 2]> {
    let k = rng.random_range(3..=5usize);
    convex_polygon_of(rng, c, r, k)
}

/// A random convex `k`-gon inside the circle of radius `r` about `c`, counter-clockwise.
pub(super) fn convex_polygon_of(rng: &mut impl RngExt, c: Point, r: Real, k: usize) -> Vec<[Real; 2]> {
    let step = TAU / k as Real;
    // Points in increasing angular order on a circle are in convex position; jitter of at most
    // a quarter step keeps the order and keeps neighbours far enough apart that millimetre
    // rounding cannot make a vertex reflex. Stretching (aspect ≤ 1) and rotating preserve both
    // convexity and the circumcircle bound.
    let phase = rng.random_range(0.0..TAU);
    let aspect = rng.random_range(0.6..=1.0);
    let (sin, cos) = rng.random_range(0.0..TAU).sin_cos();
    let mm = |v: Real| (v * 1000.0).round() / 1000.0;
    (0..k)
        .map(|i| {
            let a = phase + i as Real * step + rng.random_range(-0.25..0.25) * step;
            let (x, y) = (r * a.cos(), aspect * r * a.sin());
            [mm(c.x + cos * x - sin * y), mm(c.y + sin * x + cos * y)]
        })
        .collect()
}
