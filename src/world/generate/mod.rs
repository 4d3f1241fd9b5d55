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
//! map, and every coordinate rounded to the millimetre before it is used. The suites' tests
//! hold the generator to that: the maps in `maps/suite/` and `maps/reverse/` must be exactly
//! what their `generate.sh` writes.
//!
//! | module | kinds |
//! |---|---|
//! | `polygons` | [`MapKind::Polygons`] ([`generate_polygon_map`]) |
//! | `forward` | parking, racks, clutter, corridor, track: forward driving with fixed headings |
//! | `streets` | blocks: a street grid, some streets barred, never cut in two |
//! | `concave` | [`comb`] and [`random_star`]: single concave polygons of any size, for the decomposition's tests |
//! | `maneuvers` | dead end, parallel and perpendicular parking, U-turn, facing wall: reversing or turning on the spot needed |
//!
//! ```
//! use slimepath::world::generate::{generate, MapKind, MapSpec};
//!
//! let spec = MapSpec { lane: Some(3.0), ..MapSpec::new(MapKind::DeadEnd, 1) };
//! let map = generate(&spec).unwrap();
//! assert_eq!(map.name, "dead-end, seed 1, lane 3 m");
//! assert!(map.start_heading.is_some() && map.goal_heading.is_some());
//! assert_eq!(generate(&spec).unwrap(), map); // the same spec, the same map
//! // Settings a kind does not take are refused, naming the flag.
//! let bad = MapSpec { obstacles: Some(5), ..spec };
//! assert!(generate(&bad).unwrap_err().to_string().contains("--obstacles"));
//! ```

mod concave;
mod forward;
mod maneuvers;
mod polygons;
mod streets;
#[cfg(test)]
mod tests;

pub use concave::{comb, random_star};
pub use polygons::{
    generate_polygon_map, CLEAR_RADIUS, CORNER_OFFSET, GAP, MAX_OBSTACLES, MIN_SIDE, RADIUS, SIDE_PER_100,
};

use super::{Bounds, ObstacleShape};
use crate::error::{Error, Result};
use crate::geometry::{Point, Real};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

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
    let Some(default_lane) = spec.kind.default_lane() else {
        return polygons_map(spec);
    };
    let l = spec.lane.unwrap_or(default_lane);
    check_lane_settings(spec, l)?;
    // One stream per map; the kind's draws are the only ones, so a layout never depends on
    // another kind's code.
    let mut rng = Pcg64::seed_from_u64(spec.seed);
    let mut layout = layout_of(spec, &mut rng, l)?;
    if spec.free_goal_heading {
        layout.goal.2 = None;
    }
    let mut name = format!("{}, seed {}, lane {l} m", spec.kind, spec.seed);
    if spec.kind == MapKind::Clutter {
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

/// `--obstacles` for `spec`'s kind: `default` when not given, else a count from 1 to `max`.
fn obstacle_count(spec: &MapSpec, default: usize, max: usize) -> Result<usize> {
    let n = spec.obstacles.unwrap_or(default);
    if (1..=max).contains(&n) {
        Ok(n)
    } else {
        Err(Error::config("--obstacles", format!("must be 1 to {max} for --kind {}, got {n}", spec.kind)))
    }
}

/// The `Polygons` kind: [`generate_polygon_map`], which takes neither a lane nor a goal heading.
fn polygons_map(spec: &MapSpec) -> Result<GeneratedMap> {
    if spec.lane.is_some() {
        return Err(Error::config("--lane", "applies to the heading-constrained kinds, not to --kind polygons"));
    }
    if spec.free_goal_heading {
        return Err(Error::config("--free-goal-heading", "--kind polygons has free headings already"));
    }
    let n = obstacle_count(spec, DEFAULT_POLYGONS, MAX_OBSTACLES)?;
    let (bounds, start, goal, obstacles) = generate_polygon_map(n, spec.seed);
    Ok(GeneratedMap {
        name: format!("generated, {n} polygons, seed {}", spec.seed),
        bounds,
        start,
        goal,
        start_heading: None,
        goal_heading: None,
        obstacles,
    })
}

/// A lane kind's settings: the lane `l` (m) within [`LANE_RANGE`], and `--obstacles` only for
/// `Clutter` (whose count is checked when it is drawn).
fn check_lane_settings(spec: &MapSpec, l: Real) -> Result<()> {
    if !(l.is_finite() && LANE_RANGE.contains(&l)) {
        return Err(Error::config(
            "--lane",
            format!("{l} m is out of range: allowed {} to {} m", LANE_RANGE.start(), LANE_RANGE.end()),
        ));
    }
    if spec.kind != MapKind::Clutter && spec.obstacles.is_some() {
        return Err(Error::config(
            "--obstacles",
            format!("applies to --kind polygons and clutter, not to {}", spec.kind),
        ));
    }
    Ok(())
}

/// The layout of a lane kind, lane `l` (m), drawn from `rng`.
fn layout_of(spec: &MapSpec, rng: &mut Pcg64, l: Real) -> Result<Layout> {
    Ok(match spec.kind {
        MapKind::Polygons => unreachable!("generate handles polygons: they have no lane"),
        MapKind::Parking => forward::parking(rng, l),
        MapKind::Racks => forward::racks(rng, l),
        MapKind::Clutter => forward::clutter(rng, l, obstacle_count(spec, DEFAULT_CLUTTER, MAX_CLUTTER)?)?,
        MapKind::Blocks => streets::blocks(rng, l),
        MapKind::Corridor => forward::corridor(rng, l),
        MapKind::Track => forward::track(rng, l),
        MapKind::DeadEnd => maneuvers::dead_end(rng, l),
        MapKind::ParallelParking => maneuvers::parallel_parking(rng, l),
        MapKind::PerpendicularParking => maneuvers::perpendicular_parking(rng, l),
        MapKind::UTurn => maneuvers::u_turn(rng, l),
        MapKind::FacingWall => maneuvers::facing_wall(rng, l),
    })
}

/// What each kind's generator returns: the map's width and height (m), start pose (x, y, θ),
/// goal pose (θ optional) and obstacles.
struct Layout {
    /// Width and height, m.
    size: (Real, Real),
    /// Start pose: x, y (m), heading (rad).
    start: (Real, Real, Real),
    /// Goal pose: x, y (m), heading (rad; `None` when any will do).
    goal: (Real, Real, Option<Real>),
    /// The obstacles, in the order the map file lists them.
    obstacles: Vec<ObstacleShape>,
}

/// `v` rounded to the millimetre: map files stay short and readable, and the layout is exactly
/// what the file says.
pub(super) fn mm(v: Real) -> Real {
    (v * 1000.0).round() / 1000.0
}

/// The axis-aligned rectangle [x0, x1] × [y0, y1], centre and size rounded to the millimetre.
pub(super) fn rect(x0: Real, y0: Real, x1: Real, y1: Real) -> ObstacleShape {
    ObstacleShape::Rectangle {
        center: [mm((x0 + x1) / 2.0), mm((y0 + y1) / 2.0)],
        size: [mm(x1 - x0), mm(y1 - y0)],
        angle: 0.0,
    }
}

/// A uniform draw from `lo..hi` lanes, rounded to the millimetre.
pub(super) fn lanes(rng: &mut Pcg64, l: Real, lo: Real, hi: Real) -> Real {
    mm(l * rng.random_range(lo..hi))
}
