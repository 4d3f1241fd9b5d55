//! Global search over position and heading: Hybrid-A* in the style of Nav2's Smac planner.
//!
//! The optimizers refine a route locally; this module finds the route. States are continuous
//! poses (x, y, θ), binned into square cells and [`SearchConfig::heading_bins`] heading bins
//! so that each bin is expanded once. From each state the search drives forward motion
//! primitives: a straight piece and arcs at ±κ_max and ±κ_max/2, all of one length that turns
//! the full-curvature arc by a whole number of heading bins and moves at least one cell
//! diagonal. Each primitive's swept footprint is checked conservatively against the parry
//! world ([`sweep`]: no gaps between checked poses).
//!
//! The heuristic is the larger of the obstacle-free Dubins distance to the goal pose (or the
//! straight-line distance when the goal heading is free) and an obstacle-aware 2-D grid
//! distance from the goal ([`grid::DistanceGrid`]). At regular intervals, more often near the
//! goal, the search tries an *analytic expansion*: the shortest Dubins path from the node to
//! the goal (computed by the `dubins_paths` crate), accepted when its swept footprint is clear.
//!
//! The result is an [`ArcPath`]: G1, piecewise-constant curvature within κ_max. It is a route
//! to seed the planner's refinement, not a certified plan: only [`crate::certify`] certifies.
//!
//! ```
//! use slimepath::search::{hybrid_astar, Pose2, SearchConfig};
//! use slimepath::robot::Footprint;
//! use slimepath::world::{Bounds, ObstacleShape, World};
//! use slimepath::geometry::Vector;
//!
//! // A wall across the middle of a 20 m square with a 3 m gap at its top.
//! let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(20.0, 20.0) };
//! let wall = ObstacleShape::Rectangle { center: [10.0, 8.5], size: [0.5, 17.0], angle: 0.0 };
//! let world = World::new(bounds, vec![wall]).unwrap();
//! let car = Footprint::from_pieces(vec![slimepath::robot::FootprintShape::Rectangle {
//!     center: [0.5, 0.0], size: [1.6, 0.8], yaw: 0.0,
//! }]).unwrap();
//! let start = Pose2::new(3.0, 3.0, 0.0);
//! let goal = Pose2::new(17.0, 3.0, -std::f64::consts::FRAC_PI_2);
//! let out = hybrid_astar(&world, &car, 1.0 / 1.5, start, Some(goal.theta), goal, &SearchConfig::default());
//! let path = out.path.expect("a route through the gap");
//! assert!(path.max_curvature() <= 1.0 / 1.5 + 1e-12);
//! // It has to climb to the gap at y = 17 and come back down: at least 2·√(7² + 14²) m.
//! assert!(path.length() > 2.0 * (7.0f64).hypot(14.0));
//! ```

mod analytic;
pub mod arc;
pub mod cc;
mod config;
pub mod grid;
mod primitives;
pub mod reeds_shepp;
mod shortcut;
pub(crate) mod sweep;

pub use analytic::dubins_length;
pub use arc::{Arc, ArcPath, Gear, Motion, Pose2, Route, RouteSegment};
pub use config::{ManeuverPenalties, SearchConfig};
pub use grid::{ClearanceField, DistanceGrid};

use crate::geometry::{Point, Real};
use crate::robot::Footprint;
use crate::world::World;
use analytic::{analytic_expansion, dubins};
use grid::Ordered;
use primitives::{cc_primitives_at, primitives, CurvatureLevels};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap, HashSet};
use std::f64::consts::TAU;
use std::time::Instant;
use sweep::Sweeper;

/// Why [`hybrid_astar`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SearchStop {
    /// A path to the goal was found.
    Found,
    /// Every reachable bin was expanded: no path exists at this resolution.
    Exhausted,
    /// The expansion cap was reached.
    ExpansionLimit,
    /// The time limit was reached.
    TimeLimit,
    /// The start pose is in collision or outside the map.
    StartBlocked,
    /// The goal cannot be reached even by the 2-D grid (walled off).
    GoalUnreachable,
}

/// What [`hybrid_astar`] returns.
#[derive(Debug, Clone)]
pub struct SearchOutcome {
    /// The route, when one was found and it only drives forward (always so unless
    /// [`SearchConfig::reverse`] or [`SearchConfig::rotate_in_place`] is set).
    pub path: Option<ArcPath>,
    /// The route, when one was found, with any reversing and turning on the spot.
    pub route: Option<Route>,
    /// Why the search stopped.
    pub stop: SearchStop,
    /// Nodes expanded.
    pub expansions: usize,
    /// Analytic expansions tried.
    pub analytic_attempts: usize,
    /// Cell size used, m.
    pub cell_size: Real,
    /// Primitive length used, m.
    pub primitive_length: Real,
}

/// What a search did, for plan reports: why it stopped, its effort and its route's length.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SearchSummary {
    /// Why the search stopped.
    pub stop: SearchStop,
    /// Nodes expanded.
    pub expansions: usize,
    /// Length of the route found, m.
    pub length: Option<Real>,
    /// Changes of gear on the route found.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub cusps: usize,
    /// Wall time, s.
    pub time_s: Real,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

impl SearchOutcome {
    /// The summary of this outcome, given the search's wall time (s).
    pub fn summary(&self, time_s: Real) -> SearchSummary {
        SearchSummary {
            stop: self.stop,
            expansions: self.expansions,
            length: self.route.as_ref().map(Route::length),
            cusps: self.route.as_ref().map_or(0, Route::cusps),
            time_s,
        }
    }
}

struct Node {
    pose: Pose2,
    g: Real,
    /// The heuristic at `pose`, m (kept: the analytic expansions' interval needs it again).
    h: Real,
    parent: u32,
    motion: Motion,
    /// The gear of the last driven piece on the way here (`None` before the first).
    gear: Option<Gear>,
    /// The curvature level at `pose` on a continuous-curvature lattice (κ = level · Δκ), 0
    /// otherwise.
    level: i32,
}

/// What a motion costs the search, m: its length, times Smac's penalties for turning and
/// reversing, plus the cusp penalty when it drives in another gear than `last_gear`, or the
/// spin penalty per radian turned on the spot.
fn motion_cost(config: &SearchConfig, motion: &Motion, last_gear: Option<Gear>, last_kappa: Real) -> Real {
    match *motion {
        Motion::Drive { arc, gear } => {
            let mut cost = arc.length;
            if arc.kappa != 0.0 || arc.sharpness != 0.0 {
                cost *= config.non_straight_penalty;
            }
            if gear == Gear::Reverse {
                cost *= config.reverse_penalty;
            }
            if arc.kappa * last_kappa < 0.0 {
                cost += config.change_penalty * arc.length;
            }
            if last_gear.is_some_and(|g| g != gear) {
                cost += config.cusp_penalty;
            }
            cost
        }
        Motion::Spin { angle } => config.spin_penalty * angle.abs(),
    }
}

/// [`motion_cost`] summed along `motions`.
fn motions_cost(config: &SearchConfig, motions: &[Motion], mut last_gear: Option<Gear>, mut last_kappa: Real) -> Real {
    let mut total = 0.0;
    for m in motions {
        total += motion_cost(config, m, last_gear, last_kappa);
        if let Motion::Drive { arc, gear } = m {
            last_gear = Some(*gear);
            last_kappa = arc.kappa_end();
        }
    }
    total
}

/// Hashes a bin key with one multiplication (Fibonacci hashing). The search looks bins up two
/// or three times per successor, and std's SipHash, built against adversarial keys, was a
/// noticeable part of an expansion; the keys here are the search's own. Only lookups use it
/// (the maps are never iterated), so it cannot change a result.
#[derive(Default, Clone, Copy)]
pub(super) struct BinHasher(u64);

impl std::hash::Hasher for BinHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(8) ^ b as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    fn write_u64(&mut self, key: u64) {
        // The high bits of the product mix every bit of the key; hashbrown reads the top bits
        // for its control bytes and the low ones for the bucket, so fold them together.
        let m = (self.0 ^ key).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        self.0 = m ^ (m >> 32);
    }
}

type BinMap<V> = HashMap<u64, V, std::hash::BuildHasherDefault<BinHasher>>;
type BinSet = HashSet<u64, std::hash::BuildHasherDefault<BinHasher>>;

/// The primitive length: the full-curvature arc turns a whole number of heading bins and the
/// piece is at least one cell diagonal long (Smac's rule), so neighbours leave their cell.
fn primitive_length(cell: Real, kappa_max: Real, bins: usize) -> Real {
    let bin_arc = TAU / bins as Real / kappa_max;
    let k = (cell * std::f64::consts::SQRT_2 / bin_arc).ceil().max(1.0);
    k * bin_arc
}

/// Cell size: a tenth of the turning radius, at most a third of the footprint's inscribed
/// width, within [2 cm, 0.5 m], and coarse enough that the 2-D grid has at most 4 million
/// cells.
fn auto_cell(world: &World, footprint: &Footprint, kappa_max: Real) -> Real {
    let b = world.bounds();
    let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
    let mut cell = (0.1 / kappa_max).min(0.5);
    let hw = footprint.half_width();
    if hw > 0.0 {
        cell = cell.min(2.0 * hw / 3.0);
    }
    cell.max(0.02).max((area / 4e6).sqrt())
}

/// The largest disc centred on `base_link` inside the footprint, m (0 when `base_link` lies
/// outside it, or for a point): what the 2-D grid may assume always fits.
fn inscribed_radius(footprint: &Footprint) -> Real {
    let origin = Point::new(0.0, 0.0);
    footprint
        .parts()
        .iter()
        .filter_map(|(pose, shape)| {
            let proj = shape.project_point(pose, origin, false);
            proj.is_inside.then(|| (proj.point - origin).length())
        })
        .fold(0.0, Real::max)
}

fn wrap(theta: Real) -> Real {
    theta.rem_euclid(TAU)
}

/// Proves the footprint swept through `motion` from `from` clear of every obstacle (clearance
/// above `contact_tolerance`, m) and inside the map (within `bounds_tolerance`, m), by
/// conservative advancement with exact parry distances: between two checked poses nothing can
/// touch, because no footprint point moves further than the clearance left. Returns the
/// smallest clearance at a checked pose (m) when proven; `None` when the footprint touches or
/// leaves the map, or when 200,000 queries do not settle it (never a false "clear").
pub fn prove_motion_clear(
    world: &World,
    footprint: &Footprint,
    from: Pose2,
    motion: &Motion,
    contact_tolerance: Real,
    bounds_tolerance: Real,
) -> Option<Real> {
    let mut sweeper = Sweeper::new(world, footprint, contact_tolerance, 2.0);
    sweeper.bounds_tolerance = bounds_tolerance;
    sweeper.max_steps = 200_000;
    sweeper.motion_is_free(from, motion)
}

/// Searches for a forward route from `start` to `goal` for `footprint` with curvature at most
/// `kappa_max` (1/m). `goal_heading` fixes the goal's heading (rad); `None` accepts any.
/// The start heading is always fixed (a car's); search both ways for a free one.
///
/// Deterministic: the same inputs give the same path, bit for bit, unless the time limit
/// stops the search. When it finds nothing, [`SearchOutcome::stop`] says why, which is what a
/// plan report gives as the reason for "no feasible path".
///
/// ```
/// use slimepath::search::{hybrid_astar, Pose2, SearchConfig, SearchStop};
/// use slimepath::robot::Footprint;
/// use slimepath::world::{Bounds, ObstacleShape, World};
/// use slimepath::geometry::Vector;
///
/// // A wall right across the map: the goal is walled off, and the 2-D grid already knows.
/// let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(20.0, 10.0) };
/// let wall = ObstacleShape::Rectangle { center: [10.0, 5.0], size: [1.0, 10.0], angle: 0.0 };
/// let world = World::new(bounds, vec![wall]).unwrap();
/// let disc = Footprint::disc(0.3).unwrap();
/// let (start, goal) = (Pose2::new(3.0, 5.0, 0.0), Pose2::new(17.0, 5.0, 0.0));
/// let out = hybrid_astar(&world, &disc, 1.0, start, None, goal, &SearchConfig::default());
/// assert!(out.route.is_none());
/// assert_eq!(out.stop, SearchStop::GoalUnreachable);
/// ```
pub fn hybrid_astar(
    world: &World,
    footprint: &Footprint,
    kappa_max: Real,
    start: Pose2,
    goal_heading: Option<Real>,
    goal: Pose2,
    config: &SearchConfig,
) -> SearchOutcome {
    let began = Instant::now();
    let cell = config.cell_size.unwrap_or_else(|| auto_cell(world, footprint, kappa_max));
    let bins = config.heading_bins.max(4);
    let step = primitive_length(cell, kappa_max, bins);
    let mut out = SearchOutcome {
        path: None,
        route: None,
        stop: SearchStop::Exhausted,
        expansions: 0,
        analytic_attempts: 0,
        cell_size: cell,
        primitive_length: step,
    };
    let deadline = config.time_limit.map(|t| began + t);
    let r_in = inscribed_radius(footprint);
    let Some(Fields { sweep_field, field, cover, search_radius }) =
        Fields::new(world, footprint, kappa_max, cell, step, config.margin, deadline)
    else {
        out.stop = SearchStop::TimeLimit;
        return out;
    };
    let sweeper = Sweeper::new(world, footprint, config.margin, search_radius).with_field(&sweep_field, &cover);
    if !sweeper.pose_is_free(start) {
        out.stop = SearchStop::StartBlocked;
        return out;
    }
    let grid = DistanceGrid::new(world, &field, r_in, Point::new(goal.x, goal.y));
    let rho = 1.0 / kappa_max;
    let bin_of = |p: Pose2| -> u64 {
        let b = world.bounds();
        let cx = ((p.x - b.min.x) / cell).floor().max(0.0) as u64;
        let cy = ((p.y - b.min.y) / cell).floor().max(0.0) as u64;
        let th = ((wrap(p.theta) / TAU * bins as Real).round() as u64) % bins as u64;
        (cy * (1 << 24) + cx) * bins as u64 + th
    };
    // The obstacle-free part of the heuristic: the Dubins length for a car that drives
    // forward; the Reeds–Shepp length (never longer) for one that may reverse, cached per bin
    // because its 48 closed forms cost microseconds; and the straight line for a robot that
    // turns on the spot, or when the goal heading is free.
    let rs_cache: std::cell::RefCell<BinMap<Real>> = std::cell::RefCell::new(BinMap::default());
    let heuristic = |p: Pose2| -> Real {
        let h2 = grid.distance(Point::new(p.x, p.y));
        let euclid = (p.x - goal.x).hypot(p.y - goal.y);
        let analytic = match goal_heading {
            Some(_) if config.rotate_in_place => euclid,
            Some(th) if config.reverse => *rs_cache
                .borrow_mut()
                .entry(bin_of(p))
                .or_insert_with(|| reeds_shepp::shortest_length(p, Pose2 { theta: th, ..goal }, kappa_max).min(1e300)),
            Some(th) => dubins(p, Pose2 { theta: th, ..goal }, rho).map_or(0.0, |d| d.length()),
            None => euclid,
        };
        h2.max(analytic)
    };
    let h0 = heuristic(start);
    if !h0.is_finite() {
        out.stop = SearchStop::GoalUnreachable;
        return out;
    }
    let primitives = primitives(config, kappa_max, step, bins);
    let cc_levels =
        config.max_sharpness.map(|sharpness| CurvatureLevels::new(cc::CcLimits { kappa_max, sharpness }, step));
    let cc_primitives: Vec<Vec<Motion>> = cc_levels.map_or(Vec::new(), |cc| {
        (-cc.levels..=cc.levels).map(|level| cc_primitives_at(config, &cc, step, level, &primitives)).collect()
    });
    // Two passes: primitives proven clear by the clearance field alone (fast, but blind within
    // its slack of about 0.15 m from walls), then, if that finds nothing, with exact parry
    // queries where the field cannot decide (complete at the lattice's resolution).
    let pass = Pass {
        sweeper: &sweeper,
        config,
        kappa_max,
        step,
        start,
        goal,
        goal_heading,
        primitives: &primitives,
        heuristic: &heuristic,
        bin_of: &bin_of,
        began,
        cc: cc_levels,
        cc_primitives: &cc_primitives,
    };
    // A continuous-curvature search first finds the route on the arcs-and-lines lattice, which
    // has a third of the states, and re-drives it with CC turns between its poses
    // ([`shortcut::to_continuous_curvature`]); only where that fails does the CC lattice run.
    // Measured on the heading-constrained suite's tracks: the CC lattice took 123,000-146,000
    // expansions and 10-16 s where the arcs lattice took 36,000-44,000 and 0.7-1.1 s.
    if let Some(sharpness) = config.max_sharpness {
        let arcs_config = SearchConfig { max_sharpness: None, shortcut: false, ..config.clone() };
        let arcs_pass = Pass { config: &arcs_config, cc: None, cc_primitives: &[], ..pass };
        let Some(route) = run_passes(&arcs_pass, &sweeper, &mut out, h0) else {
            // No route of arcs and lines at this resolution: the CC lattice, whose turns are
            // wider, is not expected to find one either, and a failure should come fast.
            return out;
        };
        let limits = cc::CcLimits { kappa_max, sharpness };
        let deadline = config.time_limit.map(|t| began + t);
        sweeper.exact.set(true);
        if let Some(cc_route) = shortcut::to_continuous_curvature(&sweeper, config, &route, &limits, step, deadline) {
            let route = if config.shortcut {
                shortcut::shortcut_within(&sweeper, config, cc_route, kappa_max, step, deadline, CC_SHORTCUT_SOLVES)
            } else {
                cc_route
            };
            return found(out, route);
        }
    }
    match run_passes(&pass, &sweeper, &mut out, h0) {
        Some(route) => found(out, route),
        None => out,
    }
}

use crate::decisions::CC_SHORTCUT_SOLVES;

/// `out` with `route` as its answer.
fn found(mut out: SearchOutcome, route: Route) -> SearchOutcome {
    out.path = route.as_forward();
    out.route = Some(route);
    out.stop = SearchStop::Found;
    out
}

/// Runs `pass` field-only, then, if that finds nothing, with exact queries (see
/// [`FIELD_PASS_EXPANSIONS`]).
fn run_passes(pass: &Pass, sweeper: &Sweeper, out: &mut SearchOutcome, h0: Real) -> Option<Route> {
    let most = pass.config.max_expansions;
    // The field-only pass gets a share of the budget: where the route must pass closer to
    // walls than the field's slack, it is blind to it and would spend the whole cap
    // (racks-1-large-car: 150,000 expansions, then 565 with exact queries) or end on a long
    // detour (racks-1-car: 46.9 m where the exact pass finds 24.3 m). A short exact probe runs
    // before it, for those routes (see [`EXACT_PROBE_EXPANSIONS`]).
    let passes =
        [(true, most.min(pass.config.exact_probe_expansions)), (false, most.min(FIELD_PASS_EXPANSIONS)), (true, most)];
    for (exact, cap) in passes.into_iter().filter(|&(_, cap)| cap > 0) {
        sweeper.exact.set(exact);
        if let Some(route) = pass.run(out, h0, cap) {
            return Some(route);
        }
        // An exact pass that ran out of nodes has expanded every pose it could reach: no
        // route at this resolution, whatever a later pass would do.
        if out.stop == SearchStop::TimeLimit || (exact && out.stop == SearchStop::Exhausted) {
            break;
        }
    }
    None
}

use crate::decisions::EXACT_PROBE_EXPANSIONS;

use crate::decisions::FIELD_PASS_EXPANSIONS;

/// The grids [`hybrid_astar`] builds once per search.
struct Fields<'a> {
    /// Fine clearance field for the primitives' sweeps.
    sweep_field: grid::LazyClearanceField<'a>,
    /// Clearance at the search's cell size, for the 2-D distance heuristic.
    field: grid::ClearanceField,
    /// The footprint's cover discs, coarse to fine.
    cover: sweep::CoverTree,
    /// Radius of the exact queries, m.
    search_radius: Real,
}

impl<'a> Fields<'a> {
    /// `None` when the deadline passes while the fields are built.
    fn new(
        world: &'a World,
        footprint: &Footprint,
        kappa_max: Real,
        cell: Real,
        step: Real,
        margin: Real,
        deadline: Option<Instant>,
    ) -> Option<Fields<'a>> {
        // One query proves a whole primitive clear when the clearance covers its sweep; a larger
        // radius only makes each query slower (more BVH candidates).
        let search_radius = step * (1.0 + footprint.circumradius() * kappa_max) * 1.01 + margin;
        let r_in = inscribed_radius(footprint);
        let b = world.bounds();
        let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
        // The sweeps' field is finer than the search cells (its half diagonal is slack in every
        // bound), and the footprint's cover discs are small where the robot is small.
        let fine = cell.min(0.075).max((area / 4e6).sqrt());
        let cover = sweep::CoverTree::new(footprint, (0.5 * footprint.half_width()).clamp(0.05, 0.15));
        // Capped where the cover's root disc alone proves a whole primitive clear.
        let sweep_field = grid::LazyClearanceField::new(world, fine, cover.root_radius() + search_radius + fine);
        let field = grid::ClearanceField::new(world, cell, r_in + 1.5 * cell, deadline)?;
        Some(Fields { sweep_field, field, cover, search_radius })
    }
}

/// What one pass of the search works with: everything [`hybrid_astar`] sets up once.
struct Pass<'a> {
    sweeper: &'a Sweeper<'a>,
    config: &'a SearchConfig,
    kappa_max: Real,
    step: Real,
    start: Pose2,
    goal: Pose2,
    goal_heading: Option<Real>,
    primitives: &'a [Motion],
    heuristic: &'a dyn Fn(Pose2) -> Real,
    bin_of: &'a dyn Fn(Pose2) -> u64,
    began: Instant,
    /// The curvature levels, for a continuous-curvature search.
    cc: Option<CurvatureLevels>,
    /// The primitives from each curvature level (−levels..=levels), for a continuous-curvature
    /// search; empty otherwise.
    cc_primitives: &'a [Vec<Motion>],
}

impl Pass<'_> {
    /// One A* over the bins from the start (heuristic `h0` there), with the sweeper's current
    /// mode: the route when an analytic expansion reaches the goal, else `None` with
    /// `out.stop` saying why (the expansion cap, the time limit, or every bin expanded).
    fn run(&self, out: &mut SearchOutcome, h0: Real, cap: usize) -> Option<Route> {
        let config = self.config;
        out.stop = SearchStop::Exhausted;
        let spent = out.expansions;
        let origin = Motion::Drive { arc: Arc::new(0.0, 0.0), gear: Gear::Forward };
        // The robot stands at the start, so on a continuous-curvature lattice it may set off at
        // any curvature level: one start state per level (level 0 first).
        let levels = self.cc.map_or(0, |cc| cc.levels);
        let start_levels = std::iter::once(0).chain((1..=levels).flat_map(|l| [l, -l]));
        let mut nodes: Vec<Node> = start_levels
            .map(|level| Node { pose: self.start, g: 0.0, h: h0, parent: u32::MAX, motion: origin, gear: None, level })
            .collect();
        // Best node per bin; a bin is expanded at most once.
        let mut best: BinMap<u32> = BinMap::default();
        let mut closed: BinSet = BinSet::default();
        let mut open = BinaryHeap::new();
        for (id, node) in nodes.iter().enumerate() {
            best.insert(self.key(self.start, node.level), id as u32);
            // Ties broken by insertion order, which keeps the search deterministic.
            open.push(Reverse((Ordered(h0), id as u32)));
        }
        let mut since_analytic = usize::MAX / 2;
        while let Some(Reverse((_, idx))) = open.pop() {
            let (pose, h, level) = (nodes[idx as usize].pose, nodes[idx as usize].h, nodes[idx as usize].level);
            if !closed.insert(self.key(pose, level)) {
                continue;
            }
            out.expansions += 1;
            if out.expansions - spent > cap {
                out.stop = SearchStop::ExpansionLimit;
                return None;
            }
            if out.expansions.is_multiple_of(256) && config.time_limit.is_some_and(|t| self.began.elapsed() > t) {
                out.stop = SearchStop::TimeLimit;
                return None;
            }
            let interval = ((h / (config.analytic_expansion_ratio * self.step)) as usize).max(1);
            since_analytic += 1;
            if since_analytic >= interval {
                since_analytic = 0;
                out.analytic_attempts += 1;
                if let Some(route) = self.try_analytic(&nodes, idx) {
                    return Some(route);
                }
            }
            self.expand(&mut nodes, &mut best, &closed, &mut open, idx);
        }
        None
    }

    /// The route through node `idx` and an analytic expansion from it to the goal, shortened
    /// when [`SearchConfig::shortcut`] asks, if the expansion is clear.
    fn try_analytic(&self, nodes: &[Node], idx: u32) -> Option<Route> {
        let node = &nodes[idx as usize];
        let (last_gear, last_kappa) = (node.gear, kappa_of(&node.motion));
        let (sweeper, config) = (self.sweeper, self.config);
        // On a continuous-curvature lattice a node may be mid-turn: the curvature first ramps
        // back to 0, and the analytic path (which starts at 0) goes from there.
        let lead_in = match self.cc {
            Some(cc) if node.level != 0 && node.parent != u32::MAX => {
                let ramp =
                    cc::ramp_to_zero(node.level as Real * cc.dk, node.gear.unwrap_or(Gear::Forward), &cc.limits)?;
                sweeper.motion_is_free(node.pose, &ramp)?;
                Some(ramp)
            }
            _ => None,
        };
        let from = lead_in.map_or(node.pose, |m| m.end(node.pose));
        let mut motions = analytic_expansion(
            sweeper,
            config,
            from,
            self.goal,
            self.goal_heading,
            self.kappa_max,
            last_gear,
            last_kappa,
            node.parent == u32::MAX,
        )?;
        if let Some(ramp) = lead_in {
            motions.insert(0, ramp);
        }
        let mut at = idx;
        while nodes[at as usize].parent != u32::MAX {
            let n = &nodes[at as usize];
            motions.insert(0, n.motion);
            at = n.parent;
        }
        let mut route = Route { start: self.start, motions: merge_motions(motions) };
        if config.shortcut {
            sweeper.exact.set(true);
            // The search's time limit covers its shortcutting too.
            let deadline = config.time_limit.map(|t| self.began + t);
            route = shortcut::shortcut(sweeper, config, route, self.kappa_max, self.step, deadline);
        }
        Some(route)
    }

    /// Pushes every clear primitive from node `idx` into a bin not yet expanded, where it is
    /// cheaper than the bin's best so far.
    fn expand(
        &self,
        nodes: &mut Vec<Node>,
        best: &mut BinMap<u32>,
        closed: &BinSet,
        open: &mut BinaryHeap<Reverse<(Ordered, u32)>>,
        idx: u32,
    ) {
        let (pose, g) = (nodes[idx as usize].pose, nodes[idx as usize].g);
        let (parent_gear, parent_kappa) = (nodes[idx as usize].gear, kappa_of(&nodes[idx as usize].motion));
        let level = nodes[idx as usize].level;
        let mut successor = |motion: &Motion| {
            let next_level = self.level_after(motion, level);
            let next = motion.end(pose);
            let key = self.key(next, next_level);
            if closed.contains(&key) {
                return;
            }
            let ng = g + motion_cost(self.config, motion, parent_gear, parent_kappa);
            if best.get(&key).is_some_and(|&b| nodes[b as usize].g <= ng) {
                return;
            }
            let h = (self.heuristic)(next);
            if !h.is_finite() {
                return;
            }
            // In the exact pass, a primitive whose end overlaps an obstacle is refused by one
            // exact test instead of a sweep that creeps up to the wall in ever shorter steps
            // (the sweep would refuse it too). An exhausted search for a car whose goal needs
            // reversing spent most of its time there.
            let exact = self.sweeper.exact.get();
            if exact && self.sweeper.end_surely_blocked(pose, motion) {
                return;
            }
            if self.sweeper.motion_is_free(pose, motion).is_none() {
                return;
            }
            let id = nodes.len() as u32;
            let gear = motion.gear().or(parent_gear);
            nodes.push(Node { pose: next, g: ng, h, parent: idx, motion: *motion, gear, level: next_level });
            best.insert(key, id);
            open.push(Reverse((Ordered(ng + h), id)));
        };
        let Some(cc) = self.cc else {
            self.primitives.iter().for_each(successor);
            return;
        };
        self.cc_primitives[(level + cc.levels) as usize].iter().for_each(&mut successor);
        // A change of gear is a cusp: the robot stands there, so it may set off in the other
        // gear at any curvature level (as HC-Reeds–Shepp paths do), not only at this one.
        if let Some(last) = parent_gear {
            for other in (-cc.levels..=cc.levels).filter(|&l| l != level) {
                self.cc_primitives[(other + cc.levels) as usize]
                    .iter()
                    .filter(|m| m.gear().is_some_and(|g| g != last))
                    .for_each(&mut successor);
            }
        }
    }
}

impl Pass<'_> {
    /// The bin of a state: its pose's bin, and on a continuous-curvature lattice its
    /// curvature level too (a pose reached mid-turn is another state than one reached
    /// straight: what may follow it differs).
    fn key(&self, pose: Pose2, level: i32) -> u64 {
        let bin = (self.bin_of)(pose);
        match self.cc {
            Some(cc) => bin * (2 * cc.levels as u64 + 1) + (level + cc.levels) as u64,
            None => bin,
        }
    }

    /// The curvature level after `motion` from a state at `level`.
    fn level_after(&self, motion: &Motion, level: i32) -> i32 {
        match (self.cc, motion) {
            (Some(cc), Motion::Drive { arc, .. }) => (arc.kappa_end() / cc.dk).round() as i32,
            _ => level,
        }
    }
}

/// The steering curvature of a driven motion, 0 for a spin.
fn kappa_of(m: &Motion) -> Real {
    match m {
        Motion::Drive { arc, .. } => arc.kappa_end(),
        Motion::Spin { .. } => 0.0,
    }
}

/// The signed turn in (−π, π] from heading `a` to heading `b`, rad.
pub fn angle_between(a: Real, b: Real) -> Real {
    let d = (b - a).rem_euclid(TAU);
    if d > std::f64::consts::PI {
        d - TAU
    } else {
        d
    }
}

/// Joins consecutive motions of the same kind: pieces of one curvature in one gear, spins.
fn merge_motions(motions: Vec<Motion>) -> Vec<Motion> {
    let mut out: Vec<Motion> = Vec::with_capacity(motions.len());
    for m in motions {
        match (out.last_mut(), m) {
            (Some(Motion::Drive { arc: last, gear: lg }), Motion::Drive { arc, gear })
                if *lg == gear && last.kappa == arc.kappa && last.sharpness == 0.0 && arc.sharpness == 0.0 =>
            {
                last.length += arc.length
            }
            (Some(Motion::Spin { angle: last }), Motion::Spin { angle }) => *last += angle,
            (_, Motion::Drive { arc, .. }) if arc.length == 0.0 => {}
            _ => out.push(m),
        }
    }
    out
}
