//! Seeded maps for tests and benchmarks.
//!
//! - [`generate_polygon_map`]: small convex polygons scattered at a constant density, so that
//!   100, 1,000 and 10,000 obstacles differ in size, not in difficulty (`slimepath generate`'s
//!   default kind, with free headings).
//! - [`generate`]: that map or one of the heading-constrained kinds of [`MapKind`] (parking
//!   lots, rack aisles, clutter, city blocks, a serpentine corridor, a race-track loop), each
//!   with a start pose and, unless asked otherwise, a goal pose. Their dimensions are multiples
//!   of one length, the *lane* (the aisle, street or corridor width, m), so one layout serves
//!   robots of any size; the suite in `maps/suite/` (see [`crate::suite`]) sizes it to each robot.
//!
//! The same [`MapSpec`] gives the same map, bit for bit, on every platform: one PCG64 stream per
//! map, and every coordinate rounded to the millimetre before it is used.

use super::{Bounds, ObstacleShape};
use crate::error::{Error, Result};
use crate::geometry::{Point, Real};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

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
fn convex_polygon_of(rng: &mut impl RngExt, c: Point, r: Real, k: usize) -> Vec<[Real; 2]> {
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

// ---------------------------------------------------------------------------------------------
// Heading-constrained kinds (`slimepath generate --kind`).

/// Lane widths [`generate`] accepts, m: a tenth of a millimetre-grid robot up to maps of tens
/// of kilometres, all far inside the map loader's coordinate range.
pub const LANE_RANGE: std::ops::RangeInclusive<Real> = 0.1..=1000.0;
/// Most obstacles of a [`MapKind::Clutter`] map (its side grows with the square root).
pub const MAX_CLUTTER: usize = 10_000;
/// Obstacles of a [`MapKind::Clutter`] map when none are asked for.
pub const DEFAULT_CLUTTER: usize = 40;
/// Obstacles of a [`MapKind::Polygons`] map when none are asked for.
pub const DEFAULT_POLYGONS: usize = 100;

/// The kinds of map [`generate`] writes (`slimepath generate --kind NAME`).
///
/// Every kind but `Polygons` fixes the start heading and, unless
/// [`MapSpec::free_goal_heading`], the goal heading, and sizes everything in lanes `l`
/// ([`MapSpec::lane`]). The defaults ([`MapKind::default_lane`]) suit `robots/ackermann-car.urdf`
/// (1.2 × 0.66 m with its swept front wheels, R_min 1.65 m); scale the lane with the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapKind {
    /// [`generate_polygon_map`]: random convex polygons at constant density, free headings.
    Polygons,
    /// A parking lot: one or two double rows of 6–9 stalls (0.55 l × 0.8 l, a curb between the
    /// halves), a quarter of them empty, the rest holding a parked car (0.7 × 0.8 of the stall,
    /// slightly askew); aisles of width l all round. Start in the bottom-left corner heading
    /// east; goal: `base_link` at the centre of an empty stall, heading into it (nose first).
    Parking,
    /// Rack aisles: 4–6 racks (0.5 l deep, 7–10 l long) with aisles of width l between them,
    /// cross aisles 1.5 l wide at both ends and, in half the maps, one through the middle.
    /// Start in the bottom aisle heading east; goal in one of the upper aisles, heading east or
    /// west (west usually means entering from the far end).
    Racks,
    /// Clutter: random boxes and triangles (circumradius 0.3–0.8 l), their circumcircles at
    /// least l apart, none within 1.5 l of the start (lower left) or goal (upper right); both
    /// headings drawn from [0, π/2].
    Clutter,
    /// City blocks: 3–5 × 3–4 blocks (1.5–3 l a side) with streets of width l between and around
    /// them; up to three street segments barred, never disconnecting the streets. Start and goal
    /// at the middle of two far-apart segments, each heading along its street either way.
    Blocks,
    /// A serpentine corridor: 3–4 lanes of width l and 5–8 l long joined by U-bends around
    /// walls 0.2 l thick (1.3 l of room past each wall's end), a chicane box (0.6 × 0.3 l) in
    /// most lanes. Start at the open end of the first lane, goal at the closed end of the last,
    /// both heading along the lane.
    Corridor,
    /// A race-track loop: an 8–11 l × 4–5.5 l ring of width l round a chamfered island, corners
    /// chamfered, a chicane box on some straights. Too narrow for any of the suite's robots to
    /// turn round in, so the way is fixed. Start on the bottom straight heading east; goal
    /// either 1.5 l behind it, heading east (the whole loop), or on the top straight heading
    /// west (half of it).
    Track,
    /// A dead end: a corridor of width l, 3–5 l long, closed at its far end, opening from the
    /// side of a 4–5 l square yard with up to two parked boxes in it. Start 0.55 l from the
    /// closed end, facing it; goal in the yard, heading along an axis. The corridor is narrower
    /// than twice the turning radius of every suite robot, so the way out is backwards (or,
    /// for a robot that turns on the spot, after a turn).
    DeadEnd,
    /// Parallel parking: a street with a driving lane of width l along a parking lane 0.3 l
    /// deep against the curb, 5–7 parked boxes (0.4–0.48 l long) along it and one slot
    /// 0.72–0.82 l long between two of them. Start at the street's west end heading east; goal
    /// in the slot heading east, placed so every suite robot fits with the same margin front
    /// and back.
    ParallelParking,
    /// Perpendicular parking: a row of 6–9 stalls (0.42 l wide, 0.65 l deep) against a wall,
    /// most holding a parked box, with an aisle of width l in front. Goal in an empty stall,
    /// heading out of it: it has to be entered backwards (or turned in on the spot). Start at
    /// the aisle's west end heading east.
    PerpendicularParking,
    /// A U-turn: a straight corridor of width l, 6–9 l long and closed at both ends (so
    /// narrower than twice the turning radius plus the body), with a box against a wall on
    /// either side of the turn in half the maps. Start heading east; goal 1.2–2 l behind it,
    /// heading west: a three-point turn.
    UTurn,
    /// Facing a wall: a 5–7 × 3.5–4.5 l room with 2–4 boxes in it and the start 0.45 l from its
    /// top wall, facing it (closer than any suite robot's turning radius). Goal elsewhere in the
    /// room, heading along an axis.
    FacingWall,
}

impl MapKind {
    /// Every kind, in the order `--help` lists them.
    pub const ALL: [MapKind; 12] = [
        MapKind::Polygons,
        MapKind::Parking,
        MapKind::Racks,
        MapKind::Clutter,
        MapKind::Blocks,
        MapKind::Corridor,
        MapKind::Track,
        MapKind::DeadEnd,
        MapKind::ParallelParking,
        MapKind::PerpendicularParking,
        MapKind::UTurn,
        MapKind::FacingWall,
    ];

    /// The kinds whose problems need reversing or turning on the spot (issue 12's suite,
    /// `maps/reverse/`): no forward-only path reaches their goal pose.
    pub const MANEUVER: [MapKind; 5] = [
        MapKind::DeadEnd,
        MapKind::ParallelParking,
        MapKind::PerpendicularParking,
        MapKind::UTurn,
        MapKind::FacingWall,
    ];

    /// Whether this kind's problems need reversing or turning on the spot ([`MapKind::MANEUVER`]).
    pub fn needs_maneuvers(self) -> bool {
        MapKind::MANEUVER.contains(&self)
    }

    /// The name `--kind` takes.
    pub fn name(self) -> &'static str {
        match self {
            MapKind::Polygons => "polygons",
            MapKind::Parking => "parking",
            MapKind::Racks => "racks",
            MapKind::Clutter => "clutter",
            MapKind::Blocks => "blocks",
            MapKind::Corridor => "corridor",
            MapKind::Track => "track",
            MapKind::DeadEnd => "dead-end",
            MapKind::ParallelParking => "parallel-parking",
            MapKind::PerpendicularParking => "perpendicular-parking",
            MapKind::UTurn => "u-turn",
            MapKind::FacingWall => "facing-wall",
        }
    }

    /// The kind named `name`.
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] on `--kind`, listing the names, for any other string.
    pub fn from_name(name: &str) -> Result<MapKind> {
        MapKind::ALL.into_iter().find(|k| k.name() == name).ok_or_else(|| {
            let names: Vec<&str> = MapKind::ALL.iter().map(|k| k.name()).collect();
            Error::config("--kind", format!("unknown kind '{name}': expected one of {}", names.join(", ")))
        })
    }

    /// The lane width used when none is given, m (`None` for `Polygons`, which has no lanes):
    /// sized for `robots/ackermann-car.urdf`.
    pub fn default_lane(self) -> Option<Real> {
        match self {
            MapKind::Polygons => None,
            MapKind::Parking => Some(4.0),
            MapKind::Racks => Some(3.0),
            MapKind::Clutter => Some(1.5),
            MapKind::Blocks => Some(3.5),
            MapKind::Corridor => Some(3.0),
            MapKind::Track => Some(2.6),
            // The corridor, street or aisle width: 3 m is less than twice the car's turning
            // radius (3.3 m), and the suite's lanes scale it with the robot.
            MapKind::DeadEnd
            | MapKind::ParallelParking
            | MapKind::PerpendicularParking
            | MapKind::UTurn
            | MapKind::FacingWall => Some(3.0),
        }
    }
}

impl std::fmt::Display for MapKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What [`generate`] makes: `slimepath generate`'s flags, one field each.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// `--kind`.
    pub kind: MapKind,
    /// `--seed`: the same spec and seed give the same map.
    pub seed: u64,
    /// `--obstacles`: for `Polygons` (default [`DEFAULT_POLYGONS`], at most [`MAX_OBSTACLES`])
    /// and `Clutter` (default [`DEFAULT_CLUTTER`], at most [`MAX_CLUTTER`]) only.
    pub obstacles: Option<usize>,
    /// `--lane`, m: the width every other dimension is a multiple of (default
    /// [`MapKind::default_lane`]; within [`LANE_RANGE`]); not for `Polygons`.
    pub lane: Option<Real>,
    /// `--free-goal-heading`: write no goal heading (any will do); not for `Polygons`, whose
    /// headings are free anyway.
    pub free_goal_heading: bool,
}

impl MapSpec {
    /// `kind` with `seed` and every other setting at its default.
    pub fn new(kind: MapKind, seed: u64) -> MapSpec {
        MapSpec { kind, seed, obstacles: None, lane: None, free_goal_heading: false }
    }
}

/// A generated map: what a map file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedMap {
    /// The map's name: the kind and the settings that regenerate it.
    pub name: String,
    /// The map's box, lower-left corner at the origin.
    pub bounds: Bounds,
    /// Start position (`base_link`), m.
    pub start: Point,
    /// Goal position (`base_link`), m.
    pub goal: Point,
    /// Start heading, rad (`None` only for `Polygons`).
    pub start_heading: Option<Real>,
    /// Goal heading, rad (`None` for `Polygons` and with [`MapSpec::free_goal_heading`]).
    pub goal_heading: Option<Real>,
    /// The obstacles.
    pub obstacles: Vec<ObstacleShape>,
}

/// The map `spec` describes. `Polygons` is exactly [`generate_polygon_map`] (named
/// `generated, N polygons, seed S`, as `slimepath generate` has always written it).
///
/// # Errors
/// [`Error::InvalidConfig`], naming the flag, for a lane outside [`LANE_RANGE`], an obstacle
/// count out of range, and a setting the kind does not take (`--obstacles` for a kind without
/// a count, `--lane` or `--free-goal-heading` for `Polygons`); also when a `Clutter` map cannot
/// place its obstacles (not expected: its circumcircles, grown by half the gap, fill about 45 % of the area).
pub fn generate(spec: &MapSpec) -> Result<GeneratedMap> {
    let kind = spec.kind;
    let count = |default: usize, max: usize| -> Result<usize> {
        let n = spec.obstacles.unwrap_or(default);
        if (1..=max).contains(&n) {
            Ok(n)
        } else {
            Err(Error::config("--obstacles", format!("must be 1 to {max} for --kind {kind}, got {n}")))
        }
    };
    let Some(default_lane) = kind.default_lane() else {
        if spec.lane.is_some() {
            return Err(Error::config("--lane", "applies to the heading-constrained kinds, not to --kind polygons"));
        }
        if spec.free_goal_heading {
            return Err(Error::config("--free-goal-heading", "--kind polygons has free headings already"));
        }
        let n = count(DEFAULT_POLYGONS, MAX_OBSTACLES)?;
        let (bounds, start, goal, obstacles) = generate_polygon_map(n, spec.seed);
        return Ok(GeneratedMap {
            name: format!("generated, {n} polygons, seed {}", spec.seed),
            bounds,
            start,
            goal,
            start_heading: None,
            goal_heading: None,
            obstacles,
        });
    };
    let l = spec.lane.unwrap_or(default_lane);
    if !(l.is_finite() && LANE_RANGE.contains(&l)) {
        return Err(Error::config(
            "--lane",
            format!("{l} m is out of range: allowed {} to {} m", LANE_RANGE.start(), LANE_RANGE.end()),
        ));
    }
    if kind != MapKind::Clutter && spec.obstacles.is_some() {
        return Err(Error::config("--obstacles", format!("applies to --kind polygons and clutter, not to {kind}")));
    }
    // One stream per map; the kind's draws are the only ones, so a layout never depends on
    // another kind's code.
    let mut rng = Pcg64::seed_from_u64(spec.seed);
    let mut layout = match kind {
        MapKind::Polygons => unreachable!("handled above: polygons have no lane"),
        MapKind::Parking => parking(&mut rng, l),
        MapKind::Racks => racks(&mut rng, l),
        MapKind::Clutter => clutter(&mut rng, l, count(DEFAULT_CLUTTER, MAX_CLUTTER)?)?,
        MapKind::Blocks => blocks(&mut rng, l),
        MapKind::Corridor => corridor(&mut rng, l),
        MapKind::Track => track(&mut rng, l),
        MapKind::DeadEnd => dead_end(&mut rng, l),
        MapKind::ParallelParking => parallel_parking(&mut rng, l),
        MapKind::PerpendicularParking => perpendicular_parking(&mut rng, l),
        MapKind::UTurn => u_turn(&mut rng, l),
        MapKind::FacingWall => facing_wall(&mut rng, l),
    };
    if spec.free_goal_heading {
        layout.goal.2 = None;
    }
    let mut name = format!("{kind}, seed {}, lane {l} m", spec.seed);
    if kind == MapKind::Clutter {
        name.push_str(&format!(", {} obstacles", layout.obstacles.len()));
    }
    if spec.free_goal_heading {
        name.push_str(", free goal heading");
    }
    Ok(GeneratedMap {
        name,
        bounds: Bounds { min: Point::new(0.0, 0.0), max: Point::new(layout.size.0, layout.size.1) },
        start: Point::new(layout.start.0, layout.start.1),
        goal: Point::new(layout.goal.0, layout.goal.1),
        start_heading: Some(layout.start.2),
        goal_heading: layout.goal.2,
        obstacles: layout.obstacles,
    })
}

/// What each kind's generator returns: the map's width and height (m), start pose (x, y, θ),
/// goal pose (θ optional) and obstacles.
struct Layout {
    size: (Real, Real),
    start: (Real, Real, Real),
    goal: (Real, Real, Option<Real>),
    obstacles: Vec<ObstacleShape>,
}

/// `v` rounded to the millimetre: map files stay short and readable, and the layout is exactly
/// what the file says.
fn mm(v: Real) -> Real {
    (v * 1000.0).round() / 1000.0
}

/// The axis-aligned rectangle [x0, x1] × [y0, y1], centre and size rounded to the millimetre.
fn rect(x0: Real, y0: Real, x1: Real, y1: Real) -> ObstacleShape {
    ObstacleShape::Rectangle {
        center: [mm((x0 + x1) / 2.0), mm((y0 + y1) / 2.0)],
        size: [mm(x1 - x0), mm(y1 - y0)],
        angle: 0.0,
    }
}

/// A uniform draw from `lo..hi` lanes, rounded to the millimetre.
fn lanes(rng: &mut Pcg64, l: Real, lo: Real, hi: Real) -> Real {
    mm(l * rng.random_range(lo..hi))
}

fn parking(rng: &mut Pcg64, l: Real) -> Layout {
    let (sw, sd) = (mm(0.55 * l), mm(0.8 * l));
    let n = rng.random_range(6..=9usize);
    let double_rows = rng.random_range(1..=2usize);
    let (w, h) = (mm(2.0 * l + n as Real * sw), mm(l + double_rows as Real * (2.0 * sd + l)));
    let rows = 2 * double_rows;
    let goal_stall = rng.random_range(0..rows * n);
    let mut obstacles = Vec::new();
    let mut goal = (0.0, 0.0, None);
    for row in 0..rows {
        // Row 2k is the lower half of double row k, opening down onto the aisle below it;
        // row 2k + 1 the upper half, opening up.
        let upper = row % 2 == 1;
        let y0 = l + (row / 2) as Real * (2.0 * sd + l) + if upper { sd } else { 0.0 };
        for j in 0..n {
            let (cx, cy) = (l + (j as Real + 0.5) * sw, y0 + sd / 2.0);
            // Every stall draws the same numbers, empty or not, so the goal stall does not
            // shift the other cars.
            let empty = rng.random_bool(0.25);
            let (dx, dy, a) =
                (rng.random_range(-0.03..0.03) * sw, rng.random_range(-0.02..0.02) * sd, rng.random_range(-0.03..0.03));
            if row * n + j == goal_stall {
                goal = (mm(cx), mm(cy), Some(if upper { -FRAC_PI_2 } else { FRAC_PI_2 }));
            } else if !empty {
                obstacles.push(ObstacleShape::Rectangle {
                    center: [mm(cx + dx), mm(cy + dy)],
                    size: [mm(0.7 * sw), mm(0.8 * sd)],
                    angle: mm(a),
                });
            }
        }
    }
    // A curb along the middle of each double row, so an empty pair of stalls is no shortcut.
    for k in 0..double_rows {
        let y = l + k as Real * (2.0 * sd + l) + sd;
        obstacles.push(rect(l, y - 0.05 * l, l + n as Real * sw, y + 0.05 * l));
    }
    Layout { size: (w, h), start: (mm(0.5 * l), mm(0.5 * l), 0.0), goal, obstacles }
}

fn racks(rng: &mut Pcg64, l: Real) -> Layout {
    let (depth, cross) = (mm(0.5 * l), mm(1.5 * l));
    let rows = rng.random_range(4..=6usize);
    let len = lanes(rng, l, 7.0, 10.0);
    let (w, h) = (mm(2.0 * cross + len), mm((rows + 1) as Real * l + rows as Real * depth));
    // The middle cross aisle, when there is one: its centre, m.
    let middle = rng.random_bool(0.5).then(|| mm(cross + len * rng.random_range(0.35..0.65)));
    let mut obstacles = Vec::new();
    for r in 0..rows {
        let y0 = l + r as Real * (l + depth);
        match middle {
            Some(xm) => {
                obstacles.push(rect(cross, y0, xm - cross / 2.0, y0 + depth));
                obstacles.push(rect(xm + cross / 2.0, y0, cross + len, y0 + depth));
            }
            None => obstacles.push(rect(cross, y0, cross + len, y0 + depth)),
        }
    }
    let aisle = rng.random_range(1..=rows);
    let y = aisle as Real * (l + depth) + l / 2.0;
    // A goal along the racks, at least a lane from their ends and from the middle cross aisle.
    let x = loop {
        let x = mm(rng.random_range(cross + l..cross + len - l));
        if middle.is_none_or(|xm| (x - xm).abs() > cross / 2.0 + l) {
            break x;
        }
    };
    let heading = if rng.random_bool(0.5) { 0.0 } else { PI };
    Layout { size: (w, h), start: (mm(0.5 * cross), mm(0.5 * l), 0.0), goal: (x, mm(y), Some(heading)), obstacles }
}

fn clutter(rng: &mut Pcg64, l: Real, n: usize) -> Result<Layout> {
    let (r_lo, r_hi, gap, clear) = (0.3 * l, 0.8 * l, l, 1.5 * l);
    // Circumcircles inflated by half the gap cover about 45 % of the square, below the ~55 %
    // at which random sequential placement jams.
    let inflated = (r_lo + r_hi) / 2.0 + gap / 2.0;
    let side = mm((n as Real * PI * inflated * inflated / 0.45).sqrt().max(8.0 * l));
    let (start, goal) = (Point::new(mm(1.5 * l), mm(1.5 * l)), Point::new(mm(side - 1.5 * l), mm(side - 1.5 * l)));
    let heading = |rng: &mut Pcg64| (rng.random_range(0.0..FRAC_PI_2) * 1000.0).round() / 1000.0;
    let (start_heading, goal_heading) = (heading(rng), heading(rng));
    let cell = 2.0 * r_hi + gap;
    let cells = ((side / cell).ceil() as usize).max(1);
    let mut grid: Vec<Vec<(Point, Real)>> = vec![Vec::new(); cells * cells];
    let cell_of = |v: Real| ((v / cell) as usize).min(cells - 1);
    let mut obstacles = Vec::with_capacity(n);
    let budget = 1000 * (n + 1);
    for _ in 0..budget {
        if obstacles.len() == n {
            break;
        }
        let r = rng.random_range(r_lo..r_hi);
        let c = Point::new(rng.random_range(r..side - r), rng.random_range(r..side - r));
        // The slack covers the millimetre rounding.
        if (c - start).length() < clear + r + 0.01 || (c - goal).length() < clear + r + 0.01 {
            continue;
        }
        let (cx, cy) = (cell_of(c.x), cell_of(c.y));
        let crowded = (cx.saturating_sub(1)..=(cx + 1).min(cells - 1)).any(|i| {
            (cy.saturating_sub(1)..=(cy + 1).min(cells - 1))
                .any(|j| grid[j * cells + i].iter().any(|&(q, rq)| (c - q).length() < r + rq + gap + 0.01))
        });
        if crowded {
            continue;
        }
        grid[cy * cells + cx].push((c, r));
        obstacles.push(if rng.random_bool(0.5) {
            // A box inscribed in the circle: half-diagonal r, aspect tan(φ) in [0.36, 1].
            let phi = rng.random_range(0.35..std::f64::consts::FRAC_PI_4);
            ObstacleShape::Rectangle {
                center: [mm(c.x), mm(c.y)],
                size: [mm(2.0 * r * phi.cos()), mm(2.0 * r * phi.sin())],
                angle: mm(rng.random_range(0.0..PI)),
            }
        } else {
            ObstacleShape::Polygon { vertices: convex_polygon_of(rng, c, r, 3) }
        });
    }
    if obstacles.len() < n {
        return Err(Error::config("--obstacles", format!("could not place {n} obstacles at least {l} m apart")));
    }
    Ok(Layout {
        size: (side, side),
        start: (start.x, start.y, start_heading),
        goal: (goal.x, goal.y, Some(goal_heading)),
        obstacles,
    })
}

fn blocks(rng: &mut Pcg64, l: Real) -> Layout {
    let (nx, ny) = (rng.random_range(3..=5usize), rng.random_range(3..=4usize));
    // Street i runs along [xs[i], xs[i] + l]; block column i spans [xs[i] + l, xs[i + 1]].
    let mut edges = |n: usize| {
        let mut v = vec![0.0];
        for _ in 0..n {
            let last = *v.last().expect("starts non-empty");
            v.push(mm(last + l + lanes(rng, l, 1.5, 3.0)));
        }
        v
    };
    let (xs, ys) = (edges(nx), edges(ny));
    let (w, h) = (mm(xs[nx] + l), mm(ys[ny] + l));
    let mut obstacles = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            obstacles.push(rect(xs[i] + l, ys[j] + l, xs[i + 1], ys[j + 1]));
        }
    }
    // Street segments between intersections (i, j): horizontal (i, j)–(i + 1, j), then
    // vertical (i, j)–(i, j + 1).
    let horizontal = nx * (ny + 1);
    let segments = horizontal + (nx + 1) * ny;
    let ends = |s: usize| -> ((usize, usize), (usize, usize)) {
        if s < horizontal {
            let (i, j) = (s % nx, s / nx);
            ((i, j), (i + 1, j))
        } else {
            let (i, j) = ((s - horizontal) % (nx + 1), (s - horizontal) / (nx + 1));
            ((i, j), (i, j + 1))
        }
    };
    // The middle of a segment on its centre line, and its direction (0 along x, π/2 along y).
    let middle = |s: usize| -> (Real, Real, Real) {
        let ((i, j), (i2, j2)) = ends(s);
        if j == j2 {
            (mm((xs[i] + l + xs[i2]) / 2.0), mm(ys[j] + l / 2.0), 0.0)
        } else {
            (mm(xs[i] + l / 2.0), mm((ys[j] + l + ys[j2]) / 2.0), FRAC_PI_2)
        }
    };
    let start = rng.random_range(0..segments);
    let s = middle(start);
    // The goal segment: the first draw at least half the smaller side away, else the farthest
    // of 100 draws.
    let mut goal = start;
    let mut best = -1.0;
    for _ in 0..100 {
        let g = rng.random_range(0..segments);
        let m = middle(g);
        let d = (m.0 - s.0).hypot(m.1 - s.1);
        if d > best {
            (goal, best) = (g, d);
        }
        if d >= 0.5 * w.min(h) {
            break;
        }
    }
    let along = |rng: &mut Pcg64, t: Real| if rng.random_bool(0.5) { t } else { t + PI };
    let start_heading = along(rng, s.2);
    let g = middle(goal);
    let goal_heading = along(rng, g.2);
    // Bar up to three segments, each only if every intersection stays reachable.
    let mut barred = vec![false; segments];
    for _ in 0..rng.random_range(1..=3usize) {
        let b = rng.random_range(0..segments);
        if b == start || b == goal || barred[b] {
            continue;
        }
        barred[b] = true;
        if !streets_connected(nx, ny, segments, &ends, &barred) {
            barred[b] = false;
            continue;
        }
        let ((i, j), (_, j2)) = ends(b);
        let (mx, my, _) = middle(b);
        obstacles.push(if j == j2 {
            rect(mx - 0.15 * l, ys[j], mx + 0.15 * l, ys[j] + l)
        } else {
            rect(xs[i], my - 0.15 * l, xs[i] + l, my + 0.15 * l)
        });
    }
    Layout { size: (w, h), start: (s.0, s.1, start_heading), goal: (g.0, g.1, Some(goal_heading)), obstacles }
}

/// Whether every intersection of an (nx + 1) × (ny + 1) street grid is reachable from every
/// other along the segments not `barred`.
fn streets_connected(
    nx: usize,
    ny: usize,
    segments: usize,
    ends: &dyn Fn(usize) -> ((usize, usize), (usize, usize)),
    barred: &[bool],
) -> bool {
    let id = |(i, j): (usize, usize)| j * (nx + 1) + i;
    let nodes = (nx + 1) * (ny + 1);
    let mut adjacent = vec![Vec::new(); nodes];
    for s in (0..segments).filter(|&s| !barred[s]) {
        let (a, b) = ends(s);
        adjacent[id(a)].push(id(b));
        adjacent[id(b)].push(id(a));
    }
    let mut seen = vec![false; nodes];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for &u in &adjacent[v] {
            if !seen[u] {
                seen[u] = true;
                stack.push(u);
            }
        }
    }
    seen.iter().all(|&s| s)
}

fn corridor(rng: &mut Pcg64, l: Real) -> Layout {
    let lanes_n = rng.random_range(3..=4usize);
    let (t, g) = (mm(0.2 * l), mm(1.3 * l));
    let len = lanes(rng, l, 5.0, 8.0);
    let (w, h) = (mm(len + g), mm(lanes_n as Real * l + (lanes_n - 1) as Real * t));
    let mut obstacles = Vec::new();
    // Wall k separates lane k from lane k + 1; even walls leave the bend on the right, odd
    // ones on the left, so the lanes are driven east, west, east, ...
    for k in 0..lanes_n - 1 {
        let y0 = k as Real * (l + t) + l;
        obstacles.push(if k % 2 == 0 { rect(0.0, y0, len, y0 + t) } else { rect(g, y0, w, y0 + t) });
    }
    for k in 0..lanes_n {
        if rng.random_bool(0.75) {
            let x = rng.random_range(g + 1.5 * l..len - 1.5 * l);
            let y0 = k as Real * (l + t);
            obstacles.push(if rng.random_bool(0.5) {
                rect(x - 0.3 * l, y0, x + 0.3 * l, y0 + 0.3 * l)
            } else {
                rect(x - 0.3 * l, y0 + 0.7 * l, x + 0.3 * l, y0 + l)
            });
        }
    }
    let last = lanes_n - 1;
    let y = mm(last as Real * (l + t) + l / 2.0);
    let goal = if last % 2 == 0 { (mm(w - 0.8 * l), y, Some(0.0)) } else { (mm(0.8 * l), y, Some(PI)) };
    Layout { size: (w, h), start: (mm(0.6 * l), mm(0.5 * l), 0.0), goal, obstacles }
}

fn track(rng: &mut Pcg64, l: Real) -> Layout {
    let (w, h) = (lanes(rng, l, 8.0, 11.0), lanes(rng, l, 4.0, 5.5));
    let c = mm(0.8 * l);
    let (x0, y0, x1, y1) = (l, l, w - l, h - l);
    let mut obstacles = vec![ObstacleShape::Polygon {
        vertices: [
            (x0 + c, y0),
            (x1 - c, y0),
            (x1, y0 + c),
            (x1, y1 - c),
            (x1 - c, y1),
            (x0 + c, y1),
            (x0, y1 - c),
            (x0, y0 + c),
        ]
        .map(|(x, y)| [mm(x), mm(y)])
        .to_vec(),
    }];
    // The outer corners, cut at 45° like the island's, so the track keeps its width round
    // the bends.
    for (cx, cy, sx, sy) in [(0.0, 0.0, 1.0, 1.0), (w, 0.0, -1.0, 1.0), (w, h, -1.0, -1.0), (0.0, h, 1.0, -1.0)] {
        let mut v = [[cx, cy], [mm(cx + sx * c), cy], [cx, mm(cy + sy * c)]];
        if sx * sy < 0.0 {
            v.swap(1, 2); // counter-clockwise
        }
        obstacles.push(ObstacleShape::Polygon { vertices: v.to_vec() });
    }
    let start = (mm(0.5 * w), mm(0.5 * l), 0.0);
    let full_loop = rng.random_bool(0.5);
    let goal =
        if full_loop { (mm(0.5 * w - 1.5 * l), start.1, Some(0.0)) } else { (start.0, mm(h - 0.5 * l), Some(PI)) };
    // A chicane box on the bottom straight ahead of the start, and on the top straight away
    // from the half-loop goal, each against the outer wall or the island.
    let chicane = |rng: &mut Pcg64, x: Real, bottom: bool| {
        let inner = rng.random_bool(0.5);
        let (ya, yb) = match (bottom, inner) {
            (true, false) => (0.0, 0.3 * l),
            (true, true) => (0.7 * l, l),
            (false, false) => (h - 0.3 * l, h),
            (false, true) => (h - l, h - 0.7 * l),
        };
        rect(x - 0.4 * l, ya, x + 0.4 * l, yb)
    };
    if rng.random_bool(0.7) {
        let x = rng.random_range(0.5 * w + 1.5 * l..w - 2.0 * l);
        obstacles.push(chicane(rng, x, true));
    }
    if rng.random_bool(0.7) {
        let x = rng.random_range(2.0 * l..0.5 * w - 1.5 * l);
        obstacles.push(chicane(rng, x, false));
    }
    Layout { size: (w, h), start, goal, obstacles }
}

// ---------------------------------------------------------------------------------------------
// Kinds that need reversing or turning on the spot (issue 12). In lanes of their suite maps
// (`maps/reverse/`: 3 m for ackermann-car, scaled by 1.55, 1.25 and 0.65 for large-car,
// forklift and rect-diffdrive), the suite's robots reach at most 0.37 l ahead of `base_link`,
// 0.27 l behind it (the forklift's counterweight) and 0.112 l to either side, and their turning
// radii are 0.51–0.55 l: the goal poses below leave room for all four, and every corridor,
// street and aisle (l wide) is narrower than twice their turning radius.

/// Wall thickness of the maneuver kinds, lanes.
const WALL: Real = 0.15;

/// One of the four axis headings, rad.
fn axis_heading(rng: &mut Pcg64) -> Real {
    [0.0, FRAC_PI_2, PI, -FRAC_PI_2][rng.random_range(0..4usize)]
}

/// Up to `n` parked boxes (0.45 × 0.25 l, long side along x or y) with their centres in the
/// area `(x0, y0, x1, y1)`, each centre at least `r` from the point of each `(p, r)` in `keep`
/// and a lane from the other boxes' centres: at most 200 draws, so a crowded area gets fewer.
fn parked_boxes(
    rng: &mut Pcg64,
    l: Real,
    n: usize,
    area: (Real, Real, Real, Real),
    keep: &[(Point, Real)],
) -> Vec<ObstacleShape> {
    let (x0, y0, x1, y1) = area;
    let mut centres: Vec<Point> = Vec::new();
    let mut out = Vec::new();
    for _ in 0..200 {
        if out.len() == n {
            break;
        }
        let c = Point::new(mm(rng.random_range(x0..x1)), mm(rng.random_range(y0..y1)));
        let along_x = rng.random_bool(0.5);
        if keep.iter().any(|&(p, r)| (c - p).length() < r) || centres.iter().any(|&q| (c - q).length() < l) {
            continue;
        }
        let (a, b) = if along_x { (0.225 * l, 0.125 * l) } else { (0.125 * l, 0.225 * l) };
        centres.push(c);
        out.push(rect(c.x - a, c.y - b, c.x + a, c.y + b));
    }
    out
}

fn dead_end(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (yard_w, yard_h) = (lanes(rng, l, 4.0, 5.0), lanes(rng, l, 4.0, 5.0));
    let len = lanes(rng, l, 3.0, 5.0);
    // The corridor's centre line, at least a lane from the yard's top and bottom.
    let yc = mm(rng.random_range(l..yard_h - l));
    let (w, h) = (mm(yard_w + len + t), yard_h);
    let (lo, hi) = (yc - l / 2.0, yc + l / 2.0);
    let mut obstacles = vec![rect(yard_w, 0.0, w, lo), rect(yard_w, hi, w, h), rect(yard_w + len, lo, w, hi)];
    let start = (mm(yard_w + len - 0.55 * l), yc, 0.0);
    let goal = Point::new(mm(rng.random_range(0.8 * l..yard_w - 1.5 * l)), mm(rng.random_range(0.8 * l..h - 0.8 * l)));
    let heading = axis_heading(rng);
    let count = rng.random_range(0..=2usize);
    let keep = [(goal, 1.2 * l), (Point::new(yard_w, yc), 1.8 * l)];
    obstacles.extend(parked_boxes(rng, l, count, (0.5 * l, 0.5 * l, yard_w - 0.5 * l, h - 0.5 * l), &keep));
    Layout { size: (w, h), start, goal: (goal.x, goal.y, Some(heading)), obstacles }
}

fn parallel_parking(rng: &mut Pcg64, l: Real) -> Layout {
    // Curb and sidewalk walls, the parking lane against the curb, the driving lane above it.
    let (c, p) = (mm(WALL * l), mm(0.3 * l));
    let n = rng.random_range(5..=7usize);
    // The slot is the gap before box `k`: at least two boxes before it and one after.
    let k = rng.random_range(2..n);
    let mut x = mm(1.5 * l);
    let mut obstacles = Vec::new();
    let mut goal_x = 0.0;
    for i in 0..n {
        if i == k {
            let slot = lanes(rng, l, 0.72, 0.82);
            // The same margin, (slot − 0.62 l) / 2, behind the forklift's counterweight
            // (0.27 l behind base_link) and ahead of the large car's bumper (0.37 l ahead).
            goal_x = mm(x + 0.3 * l + (slot - 0.7 * l) / 2.0);
            x = mm(x + slot);
        } else if i > 0 {
            x = mm(x + lanes(rng, l, 0.08, 0.2));
        }
        let (len, depth) = (lanes(rng, l, 0.4, 0.48), lanes(rng, l, 0.22, 0.26));
        obstacles.push(rect(x, c + (p - depth) / 2.0, x + len, c + (p + depth) / 2.0));
        x = mm(x + len);
    }
    let (w, h) = (mm(x + 1.5 * l), mm(2.0 * c + p + l));
    obstacles.push(rect(0.0, 0.0, w, c));
    obstacles.push(rect(0.0, h - c, w, h));
    Layout {
        size: (w, h),
        start: (mm(0.6 * l), mm(c + p + 0.5 * l), 0.0),
        goal: (goal_x, mm(c + p / 2.0), Some(0.0)),
        obstacles,
    }
}

fn perpendicular_parking(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (sw, sd) = (mm(0.42 * l), mm(0.65 * l));
    let n = rng.random_range(6..=9usize);
    let goal_stall = rng.random_range(1..n - 1);
    let x0 = mm(1.5 * l);
    let (w, h) = (mm(2.0 * x0 + n as Real * sw), mm(2.0 * t + sd + l));
    let mut obstacles = vec![rect(0.0, 0.0, w, t), rect(0.0, h - t, w, h)];
    let mut goal = (0.0, 0.0, None);
    for j in 0..n {
        let cx = x0 + (j as Real + 0.5) * sw;
        // Every stall draws the same numbers, so the goal stall does not shift the others.
        let occupied = rng.random_bool(0.7);
        let dx = rng.random_range(-0.03..0.03) * sw;
        if j == goal_stall {
            // base_link 0.31 l from the back wall, facing the aisle: 0.04 l to spare behind the
            // forklift; the cars' bumpers reach at most 0.03 l past the stall's mouth.
            goal = (mm(cx), mm(t + 0.31 * l), Some(FRAC_PI_2));
        } else if occupied || j.abs_diff(goal_stall) == 1 {
            // The goal's neighbours are always taken: a tight stall.
            obstacles.push(rect(cx + dx - 0.36 * sw, t + 0.05 * sd, cx + dx + 0.36 * sw, t + 0.85 * sd));
        }
    }
    Layout { size: (w, h), start: (mm(0.6 * l), mm(t + sd + 0.5 * l), 0.0), goal, obstacles }
}

fn u_turn(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let len = lanes(rng, l, 6.0, 9.0);
    let (w, h) = (mm(len + 2.0 * t), mm(l + 2.0 * t));
    let mut obstacles =
        vec![rect(0.0, 0.0, w, t), rect(0.0, h - t, w, h), rect(0.0, t, t, h - t), rect(w - t, t, w, h - t)];
    let y = mm(t + 0.5 * l);
    let sx = mm(rng.random_range(t + 2.5 * l..t + len - 3.0 * l));
    let gx = mm(sx - lanes(rng, l, 1.2, 2.0));
    // A box against one wall or the other, 0.6 × 0.25 l, beyond the turn on either side.
    let mut side_box = |rng: &mut Pcg64, lo: Real, hi: Real| {
        let present = rng.random_bool(0.5) && lo < hi;
        let x = if lo < hi { rng.random_range(lo..hi) } else { lo };
        let top = rng.random_bool(0.5);
        if present {
            let (ya, yb) = if top { (h - t - 0.25 * l, h - t) } else { (t, t + 0.25 * l) };
            obstacles.push(rect(x - 0.3 * l, ya, x + 0.3 * l, yb));
        }
    };
    side_box(rng, sx + 2.0 * l, w - t - 0.6 * l);
    side_box(rng, t + 0.6 * l, gx - 1.5 * l);
    Layout { size: (w, h), start: (sx, y, 0.0), goal: (gx, y, Some(PI)), obstacles }
}

fn facing_wall(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (w, h) = (lanes(rng, l, 5.0, 7.0), lanes(rng, l, 3.5, 4.5));
    let mut obstacles = vec![rect(0.0, h - t, w, h)];
    let start = Point::new(mm(rng.random_range(1.5 * l..w - 1.5 * l)), mm(h - t - 0.45 * l));
    // The goal at least 1.5 l to the side of the start: the first such draw of 100, else the
    // farthest.
    let mut goal = Point::new(0.0, 0.0);
    let mut best = -1.0;
    for _ in 0..100 {
        let g = Point::new(mm(rng.random_range(0.8 * l..w - 0.8 * l)), mm(rng.random_range(0.8 * l..h - t - 1.5 * l)));
        let d = (g.x - start.x).abs();
        if d > best {
            (goal, best) = (g, d);
        }
        if d >= 1.5 * l {
            break;
        }
    }
    let heading = axis_heading(rng);
    let count = rng.random_range(2..=4usize);
    let keep = [(start, 1.3 * l), (goal, 1.2 * l)];
    obstacles.extend(parked_boxes(rng, l, count, (0.5 * l, 0.5 * l, w - 0.5 * l, h - t - 0.8 * l), &keep));
    Layout { size: (w, h), start: (start.x, start.y, FRAC_PI_2), goal: (goal.x, goal.y, Some(heading)), obstacles }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Footprint;
    use crate::world::World;

    fn vertices(o: &ObstacleShape) -> &[[Real; 2]] {
        match o {
            ObstacleShape::Polygon { vertices } => vertices,
            other => panic!("not a polygon: {other:?}"),
        }
    }

    #[test]
    fn same_seed_same_map_different_seed_different_map() {
        let a = generate_polygon_map(200, 42);
        let b = generate_polygon_map(200, 42);
        let c = generate_polygon_map(200, 43);
        assert_eq!(a.3, b.3);
        assert_eq!((a.0, a.1, a.2), (b.0, b.1, b.2));
        assert_eq!(a.3.len(), 200);
        assert_eq!(c.3.len(), 200);
        assert_ne!(a.3, c.3);
        // Same size box for the same count, whatever the seed.
        assert_eq!(a.0, c.0);
    }

    #[test]
    fn polygons_are_small_convex_disjoint_and_inside() {
        let (bounds, start, goal, obstacles) = generate_polygon_map(500, 3);
        let side = SIDE_PER_100 * 5f64.sqrt();
        assert!((bounds.max.x - side).abs() < 1e-9 && bounds.max.y == bounds.max.x);
        let mut kinds = [0usize; 6];
        for o in &obstacles {
            let v = vertices(o);
            kinds[v.len()] += 1;
            assert!(crate::io::map::polygon_problem(v).is_ok(), "{v:?}");
            let n = v.len();
            for i in 0..n {
                let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
                let turn = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
                assert!(turn > 0.0, "not strictly convex and counter-clockwise: {v:?}");
            }
            assert!(v.iter().all(|p| bounds.contains(Point::new(p[0], p[1]), 0.0)));
        }
        assert!(kinds[3] > 100 && kinds[4] > 100 && kinds[5] > 100, "{kinds:?}");
        // Non-overlapping, and the clear zones hold, checked on the real shapes.
        let world = World::new(bounds, obstacles.clone()).unwrap();
        let point = Footprint::point();
        for p in [start, goal] {
            let c = world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), 10.0);
            assert!(c.distance >= CLEAR_RADIUS, "{c:?} at {p:?}");
        }
        // Each polygon, used as a footprint inflated by half the gap, reaches no other obstacle.
        for (i, o) in obstacles.iter().enumerate() {
            let shape = crate::robot::FootprintShape::ConvexPolygon { vertices: vertices(o).to_vec() };
            let fp = Footprint::from_pieces(vec![shape]).unwrap();
            world.for_each_penetration(&fp, &crate::geometry::Pose::IDENTITY, GAP / 2.0, |part, depth| {
                let gap = GAP / 2.0 - depth; // negative when they overlap
                assert_eq!(part.obstacle, i, "obstacle {i} is {gap} m from obstacle {}", part.obstacle);
            });
        }
    }

    fn spec(kind: MapKind, seed: u64) -> MapSpec {
        MapSpec::new(kind, seed)
    }

    #[test]
    fn the_polygons_kind_is_generate_polygon_map() {
        let g = generate(&MapSpec { obstacles: Some(150), ..spec(MapKind::Polygons, 7) }).unwrap();
        let (bounds, start, goal, obstacles) = generate_polygon_map(150, 7);
        assert_eq!((g.bounds, g.start, g.goal, g.obstacles), (bounds, start, goal, obstacles));
        assert_eq!((g.start_heading, g.goal_heading), (None, None));
        assert_eq!(g.name, "generated, 150 polygons, seed 7");
        assert_eq!(generate(&spec(MapKind::Polygons, 7)).unwrap().obstacles.len(), DEFAULT_POLYGONS);
    }

    /// The bounding boxes of the suite's robots (robots/{ackermann-car, large-car, forklift,
    /// rect-diffdrive}.urdf) at the lanes `maps/reverse/` gives them (3, 4.65, 3.75 and 1.95 m
    /// for a kind whose default is 3 m), scaled to lane `l`.
    fn suite_bodies(l: Real) -> Vec<Footprint> {
        let boxes =
            [(3.0, -0.15, 1.056, 0.333), (4.65, -0.3, 1.7, 0.5), (3.75, -1.0, 0.4, 0.4), (1.95, -0.3, 0.3, 0.2)];
        boxes
            .iter()
            .map(|&(lane, back, front, half)| {
                let k = l / lane;
                let piece = crate::robot::FootprintShape::Rectangle {
                    center: [k * (back + front) / 2.0, 0.0],
                    size: [k * (front - back), 2.0 * k * half],
                    yaw: 0.0,
                };
                Footprint::from_pieces(vec![piece]).unwrap()
            })
            .collect()
    }

    #[test]
    fn every_kind_is_deterministic_valid_and_leaves_room_at_both_ends() {
        let point = Footprint::point();
        for kind in MapKind::ALL.into_iter().filter(|&k| k != MapKind::Polygons) {
            for seed in 0..6 {
                let a = generate(&spec(kind, seed)).unwrap();
                assert_eq!(a, generate(&spec(kind, seed)).unwrap(), "{kind} {seed}");
                assert_ne!(a.obstacles, generate(&spec(kind, seed + 100)).unwrap().obstacles, "{kind} {seed}");
                let l = kind.default_lane().unwrap();
                assert_eq!(a.bounds.min, Point::new(0.0, 0.0));
                let world =
                    World::new(a.bounds, a.obstacles.clone()).unwrap_or_else(|e| panic!("{kind} {seed}: {e:?}"));
                for (p, heading) in [(a.start, a.start_heading), (a.goal, a.goal_heading)] {
                    assert!(heading.is_some_and(Real::is_finite), "{kind} {seed}");
                    if kind.needs_maneuvers() {
                        // Tight places by design: every suite robot fits at both ends, with
                        // at least 0.03 lanes to spare.
                        let pose = crate::geometry::Pose::new(p, heading.unwrap());
                        for body in suite_bodies(l) {
                            let c = world.clearance(&body, &pose, l);
                            let inside = a.bounds.inner_margin(&World::footprint_aabb(&body, &pose));
                            assert!(
                                c.distance >= 0.03 * l && inside >= 0.03 * l,
                                "{kind} {seed}: {p:?} {c:?} {inside}"
                            );
                        }
                        continue;
                    }
                    // Both ends are well inside the map and at least 0.3 lanes from any obstacle.
                    let walls = (p.x - a.bounds.min.x).min(a.bounds.max.x - p.x).min(p.y).min(a.bounds.max.y - p.y);
                    let c = world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), l);
                    assert!(walls >= 0.5 * l - 1e-9 && c.distance >= 0.3 * l, "{kind} {seed}: {p:?} {walls} {c:?}");
                }
                assert!((a.start - a.goal).length() > l, "{kind} {seed}");
                let with = |lane: Real| generate(&MapSpec { lane: Some(lane), ..spec(kind, seed) }).unwrap();
                // The lane scales the layout (up to the millimetre rounding); the default is
                // the kind's.
                let (doubled, same) = (with(2.0 * l), with(l));
                assert_eq!(same.obstacles, a.obstacles);
                assert!((doubled.bounds.max.x - 2.0 * a.bounds.max.x).abs() < 0.01, "{kind}");
                assert!((doubled.goal - a.goal * 2.0).length() < 0.01, "{kind}");
                let free = generate(&MapSpec { free_goal_heading: true, ..spec(kind, seed) }).unwrap();
                assert_eq!(free.goal_heading, None);
                assert_eq!((free.obstacles, free.start_heading), (a.obstacles, a.start_heading));
                assert!(free.name.ends_with("free goal heading"), "{}", free.name);
            }
        }
    }

    #[test]
    fn kinds_have_their_layout() {
        let g = |kind| generate(&spec(kind, 3)).unwrap();
        let parking = g(MapKind::Parking);
        // The goal is a stall entered nose first: up into a lower row, down into an upper one.
        assert!(parking.goal_heading.is_some_and(|h| (h.abs() - FRAC_PI_2).abs() < 1e-12));
        let racks = g(MapKind::Racks);
        assert!(racks.goal_heading.is_some_and(|h| h == 0.0 || h == PI));
        assert!(racks.goal.y > 3.0, "in an upper aisle: {:?}", racks.goal);
        let clutter = g(MapKind::Clutter);
        assert_eq!(clutter.obstacles.len(), DEFAULT_CLUTTER);
        for h in [clutter.start_heading, clutter.goal_heading] {
            assert!(h.is_some_and(|h| (0.0..=FRAC_PI_2).contains(&h)));
        }
        let n = generate(&MapSpec { obstacles: Some(7), ..spec(MapKind::Clutter, 3) }).unwrap();
        assert_eq!(n.obstacles.len(), 7);
        // Clutter keeps the gap: no two obstacles closer than a lane (checked on the shapes).
        let world = World::new(clutter.bounds, clutter.obstacles.clone()).unwrap();
        for (i, o) in clutter.obstacles.iter().enumerate() {
            let piece = match o {
                ObstacleShape::Polygon { vertices } => {
                    crate::robot::FootprintShape::ConvexPolygon { vertices: vertices.clone() }
                }
                ObstacleShape::Rectangle { center, size, angle } => {
                    crate::robot::FootprintShape::Rectangle { center: *center, size: *size, yaw: *angle }
                }
                other => panic!("{other:?}"),
            };
            let fp = Footprint::from_pieces(vec![piece]).unwrap();
            world.for_each_penetration(&fp, &crate::geometry::Pose::IDENTITY, 1.5 - 0.01, |part, _| {
                assert_eq!(part.obstacle, i, "obstacles {i} and {} are closer than the lane", part.obstacle);
            });
        }
        let track = g(MapKind::Track);
        assert_eq!(track.start_heading, Some(0.0));
        assert!(track.goal_heading == Some(0.0) && track.goal.x < track.start.x || track.goal_heading == Some(PI));
        let corridor = g(MapKind::Corridor);
        assert!(corridor.goal.y > corridor.start.y + 2.0 * 3.0);
    }

    #[test]
    fn maneuver_kinds_leave_no_room_to_turn_forward() {
        let point = Footprint::point();
        for seed in 0..6 {
            let g = |kind| generate(&spec(kind, seed)).unwrap();
            let room = |m: &GeneratedMap, p: Point| {
                let world = World::new(m.bounds, m.obstacles.clone()).unwrap();
                world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), 10.0).distance
            };
            let l = 3.0;
            // Up to the millimetre rounding of the rectangles.
            let close = |a: Real, b: Real| (a - b).abs() <= 1e-3;
            // Dead end: the corridor is a lane wide and closed 0.55 l ahead of the start.
            let d = g(MapKind::DeadEnd);
            assert_eq!(d.start_heading, Some(0.0));
            assert!(close(room(&d, d.start), 0.5 * l), "{seed}: {}", room(&d, d.start));
            assert!(close(room(&d, d.start + Point::new(0.3 * l, 0.0)), 0.25 * l), "{seed}");
            assert!(d.goal.x < d.start.x - 3.0 * l);
            // U-turn: a closed corridor a lane wide; the goal is behind the start, turned round.
            let u = g(MapKind::UTurn);
            assert!(close(u.bounds.max.y, 1.3 * l) && close(room(&u, u.start), 0.5 * l), "{seed}");
            assert_eq!((u.start_heading, u.goal_heading), (Some(0.0), Some(PI)));
            assert!(u.goal.x < u.start.x - 1.2 * l + 1e-9 && u.goal.y == u.start.y);
            // Facing a wall 0.45 l ahead: closer than any suite robot's turning radius.
            let f = g(MapKind::FacingWall);
            assert_eq!(f.start_heading, Some(FRAC_PI_2));
            assert!(close(room(&f, f.start), 0.45 * l), "{seed}: {}", room(&f, f.start));
            assert!((f.goal.x - f.start.x).abs() >= 1.5 * l);
            // Parallel parking: the goal is in the parking lane, heading the way the start does.
            let p = g(MapKind::ParallelParking);
            assert_eq!((p.start_heading, p.goal_heading), (Some(0.0), Some(0.0)));
            assert!(close(p.start.y - p.goal.y, 0.65 * l));
            assert!(room(&p, p.goal) < 0.2 * l, "{seed}: {}", room(&p, p.goal));
            // Perpendicular parking: the goal faces out of its stall, both neighbours taken.
            let s = g(MapKind::PerpendicularParking);
            assert_eq!(s.goal_heading, Some(FRAC_PI_2));
            for side in [-1.0, 1.0] {
                let beside = s.goal + Point::new(side * 0.42 * l, 0.0);
                assert_eq!(room(&s, beside), 0.0, "{seed}: the stall beside the goal is empty");
            }
        }
    }

    #[test]
    fn blocked_streets_never_disconnect_the_grid() {
        // A 1 × 1 block: four segments round it; barring one leaves a path, barring two
        // opposite ones splits the corners.
        let (nx, ny) = (1, 1);
        let ends = |s: usize| -> ((usize, usize), (usize, usize)) {
            [((0, 0), (1, 0)), ((0, 1), (1, 1)), ((0, 0), (0, 1)), ((1, 0), (1, 1))][s]
        };
        assert!(streets_connected(nx, ny, 4, &ends, &[false; 4]));
        assert!(streets_connected(nx, ny, 4, &ends, &[true, false, false, false]));
        assert!(!streets_connected(nx, ny, 4, &ends, &[true, true, false, false]));
    }

    #[test]
    fn bad_settings_name_their_flag() {
        let err = |s: MapSpec| match generate(&s) {
            Err(Error::InvalidConfig { field, reason }) => format!("{field}: {reason}"),
            other => panic!("{other:?}"),
        };
        let racks = spec(MapKind::Racks, 1);
        assert_eq!(
            err(MapSpec { lane: Some(0.0), ..racks.clone() }),
            "--lane: 0 m is out of range: allowed 0.1 to 1000 m"
        );
        assert!(err(MapSpec { lane: Some(Real::NAN), ..racks.clone() }).starts_with("--lane: NaN m"));
        assert!(err(MapSpec { lane: Some(1e4), ..racks.clone() }).starts_with("--lane: 10000 m"));
        assert_eq!(
            err(MapSpec { obstacles: Some(5), ..racks }),
            "--obstacles: applies to --kind polygons and clutter, not to racks"
        );
        let clutter = spec(MapKind::Clutter, 1);
        assert_eq!(
            err(MapSpec { obstacles: Some(0), ..clutter.clone() }),
            "--obstacles: must be 1 to 10000 for --kind clutter, got 0"
        );
        assert!(err(MapSpec { obstacles: Some(MAX_CLUTTER + 1), ..clutter }).contains("got 10001"));
        let polygons = spec(MapKind::Polygons, 1);
        assert!(err(MapSpec { lane: Some(2.0), ..polygons.clone() })
            .starts_with("--lane: applies to the heading-constrained kinds"));
        assert!(err(MapSpec { free_goal_heading: true, ..polygons.clone() }).starts_with("--free-goal-heading"));
        assert!(err(MapSpec { obstacles: Some(MAX_OBSTACLES + 1), ..polygons }).contains("must be 1 to 100000"));
        assert_eq!(
            MapKind::from_name("maze").unwrap_err().to_string(),
            "invalid configuration: --kind: unknown kind 'maze': expected one of polygons, parking, racks, clutter, blocks, corridor, track, dead-end, parallel-parking, perpendicular-parking, u-turn, facing-wall"
        );
        for k in MapKind::ALL {
            assert_eq!(MapKind::from_name(k.name()).unwrap(), k);
        }
    }

    #[test]
    fn density_is_constant_and_small_maps_have_room() {
        let area = |n: usize| {
            let (b, _, _, o) = generate_polygon_map(n, 1);
            let fill = o.iter().map(ObstacleShape::area).sum::<Real>();
            fill / ((b.max.x - b.min.x) * (b.max.y - b.min.y))
        };
        let (f100, f1000) = (area(100), area(1000));
        assert!(f100 > 0.05 && f100 < 0.25 && (f100 - f1000).abs() < 0.03, "{f100} {f1000}");
        let (b, s, g, o) = generate_polygon_map(0, 1);
        assert!(o.is_empty() && b.max.x == MIN_SIDE && b.contains(s, 0.0) && b.contains(g, 0.0));
    }
}
