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

pub mod arc;
pub mod grid;
mod sweep;

pub use arc::{Arc, ArcPath, Pose2};
pub use grid::{ClearanceField, DistanceGrid};

use crate::geometry::{Point, Real};
use crate::robot::Footprint;
use crate::world::World;
use dubins_paths::f64::{DubinsPath, PosRot};
use dubins_paths::SegmentType;
use grid::Ordered;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::TAU;
use std::time::{Duration, Instant};
use sweep::Sweeper;

/// Settings of [`hybrid_astar`]. The defaults follow Nav2's Smac Hybrid-A* where they apply.
#[derive(Debug, Clone)]
pub struct SearchConfig {
    /// Heading bins over 2π (Smac: 72, i.e. 5°).
    pub heading_bins: usize,
    /// Cell size, m; `None` picks one from the turning radius, the footprint and the map size.
    pub cell_size: Option<Real>,
    /// Multiplier on the length of turning primitives (Smac's `non_straight_penalty`), ≥ 1.
    pub non_straight_penalty: Real,
    /// Added per change of turning direction, times the primitive length (Smac's
    /// `change_penalty`).
    pub change_penalty: Real,
    /// Analytic expansions are tried every `max(1, h / (ratio · primitive length))`
    /// expansions, where h is the node's heuristic (Smac's `analytic_expansion_ratio`).
    pub analytic_expansion_ratio: Real,
    /// Stop after this many expansions.
    pub max_expansions: usize,
    /// Stop after this much wall-clock time (checked every 256 expansions; the result is then
    /// still deterministic only when the expansion cap is reached first).
    pub time_limit: Option<Duration>,
    /// Clearance (m) a primitive must keep from every obstacle.
    pub margin: Real,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            heading_bins: 72,
            cell_size: None,
            non_straight_penalty: 1.05,
            change_penalty: 0.0,
            analytic_expansion_ratio: 3.5,
            max_expansions: 500_000,
            time_limit: None,
            margin: 1e-6,
        }
    }
}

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
    /// The route, when one was found.
    pub path: Option<ArcPath>,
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
    /// Wall time, s.
    pub time_s: Real,
}

impl SearchOutcome {
    /// The summary of this outcome, given the search's wall time (s).
    pub fn summary(&self, time_s: Real) -> SearchSummary {
        SearchSummary {
            stop: self.stop,
            expansions: self.expansions,
            length: self.path.as_ref().map(ArcPath::length),
            time_s,
        }
    }
}

struct Node {
    pose: Pose2,
    g: Real,
    parent: u32,
    arc: Arc,
}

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

fn dubins(from: Pose2, to: Pose2, rho: Real) -> Option<DubinsPath> {
    DubinsPath::shortest_from(
        PosRot::from_floats(from.x, from.y, from.theta),
        PosRot::from_floats(to.x, to.y, to.theta),
        rho,
    )
    .ok()
}

/// The pieces of a Dubins path, zero-length pieces dropped.
fn dubins_arcs(path: &DubinsPath, kappa_max: Real) -> Vec<Arc> {
    let types = path.path_type.to_segment_types();
    (0..3)
        .filter_map(|i| {
            let length = path.segment_length(i);
            let kappa = match types[i] {
                SegmentType::L => kappa_max,
                SegmentType::R => -kappa_max,
                SegmentType::S => 0.0,
            };
            (length > 1e-12).then_some(Arc { kappa, length })
        })
        .collect()
}

fn wrap(theta: Real) -> Real {
    theta.rem_euclid(TAU)
}

/// Searches for a forward route from `start` to `goal` for `footprint` with curvature at most
/// `kappa_max` (1/m). `goal_heading` fixes the goal's heading (rad); `None` accepts any.
/// The start heading is always fixed (a car's); search both ways for a free one.
///
/// Deterministic: the same inputs give the same path, bit for bit, unless the time limit
/// stops the search.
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
        stop: SearchStop::Exhausted,
        expansions: 0,
        analytic_attempts: 0,
        cell_size: cell,
        primitive_length: step,
    };
    // One query proves a whole primitive clear when the clearance covers its sweep; a larger
    // radius only makes each query slower (more BVH candidates).
    let search_radius = step * (1.0 + footprint.circumradius() * kappa_max) * 1.01 + config.margin;
    let r_in = inscribed_radius(footprint);
    let deadline = config.time_limit.map(|t| began + t);
    let b = world.bounds();
    let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
    // The sweeps' field is finer than the search cells (its half diagonal is slack in every
    // bound), and the footprint's cover discs are small where the robot is small.
    let fine = cell.min(0.075).max((area / 4e6).sqrt());
    let cover = sweep::cover_discs(footprint, (0.5 * footprint.half_width()).clamp(0.05, 0.15));
    let cover_radius = cover.iter().map(|c| c.1).fold(0.0, Real::max);
    let Some(sweep_field) = grid::ClearanceField::new(world, fine, cover_radius + search_radius + fine, deadline)
    else {
        out.stop = SearchStop::TimeLimit;
        return out;
    };
    let Some(field) = grid::ClearanceField::new(world, cell, r_in + 1.5 * cell, deadline) else {
        out.stop = SearchStop::TimeLimit;
        return out;
    };
    let sweeper = Sweeper::new(world, footprint, config.margin, search_radius).with_field(&sweep_field, cover);
    if !sweeper.pose_is_free(start) {
        out.stop = SearchStop::StartBlocked;
        return out;
    }
    let grid = DistanceGrid::new(world, &field, r_in, Point::new(goal.x, goal.y));
    let rho = 1.0 / kappa_max;
    let heuristic = |p: Pose2| -> Real {
        let h2 = grid.distance(Point::new(p.x, p.y));
        let analytic = match goal_heading {
            Some(th) => dubins(p, Pose2 { theta: th, ..goal }, rho).map_or(0.0, |d| d.length()),
            None => (p.x - goal.x).hypot(p.y - goal.y),
        };
        h2.max(analytic)
    };
    let h0 = heuristic(start);
    if !h0.is_finite() {
        out.stop = SearchStop::GoalUnreachable;
        return out;
    }
    let curvatures = [0.0, kappa_max, -kappa_max, 0.5 * kappa_max, -0.5 * kappa_max];
    let bin_of = |p: Pose2| -> u64 {
        let b = world.bounds();
        let cx = ((p.x - b.min.x) / cell).floor().max(0.0) as u64;
        let cy = ((p.y - b.min.y) / cell).floor().max(0.0) as u64;
        let th = ((wrap(p.theta) / TAU * bins as Real).round() as u64) % bins as u64;
        (cy * (1 << 24) + cx) * bins as u64 + th
    };
    // Two passes: primitives proven clear by the clearance field alone (fast, but blind within
    // its slack of about 0.15 m from walls), then, if that finds nothing, with exact parry
    // queries where the field cannot decide (complete at the lattice's resolution).
    for exact in [false, true] {
        sweeper.exact.set(exact);
        out.stop = SearchStop::Exhausted;
        let spent = out.expansions;
        let mut nodes = vec![Node { pose: start, g: 0.0, parent: u32::MAX, arc: Arc { kappa: 0.0, length: 0.0 } }];
        // Best node per bin; a bin is expanded at most once.
        let mut best: HashMap<u64, u32> = HashMap::new();
        let mut closed: std::collections::HashSet<u64> = std::collections::HashSet::new();
        best.insert(bin_of(start), 0);
        let mut open = BinaryHeap::new();
        // Ties broken by insertion order, which keeps the search deterministic.
        open.push(Reverse((Ordered(h0), 0u32)));
        let mut since_analytic = usize::MAX / 2;
        while let Some(Reverse((_, idx))) = open.pop() {
            let (pose, g) = (nodes[idx as usize].pose, nodes[idx as usize].g);
            if !closed.insert(bin_of(pose)) {
                continue;
            }
            out.expansions += 1;
            if out.expansions - spent > config.max_expansions {
                out.stop = SearchStop::ExpansionLimit;
                break;
            }
            if out.expansions.is_multiple_of(256) && config.time_limit.is_some_and(|t| began.elapsed() > t) {
                out.stop = SearchStop::TimeLimit;
                return out;
            }
            let h = heuristic(pose);
            let interval = ((h / (config.analytic_expansion_ratio * step)) as usize).max(1);
            since_analytic += 1;
            if since_analytic >= interval {
                since_analytic = 0;
                out.analytic_attempts += 1;
                if let Some(tail) = analytic_expansion(&sweeper, pose, goal, goal_heading, kappa_max) {
                    let mut pieces = tail;
                    let mut at = idx;
                    while at != 0 {
                        let n = &nodes[at as usize];
                        pieces.insert(0, n.arc);
                        at = n.parent;
                    }
                    let _ = g;
                    out.path = Some(ArcPath { start, pieces: merge_pieces(pieces) });
                    out.stop = SearchStop::Found;
                    return out;
                }
            }
            let parent_kappa = nodes[idx as usize].arc.kappa;
            for &kappa in &curvatures {
                let arc = Arc { kappa, length: step };
                let next = arc.advance(pose, step);
                let key = bin_of(next);
                if closed.contains(&key) {
                    continue;
                }
                let mut cost = step * if kappa != 0.0 { config.non_straight_penalty } else { 1.0 };
                if kappa * parent_kappa < 0.0 {
                    cost += config.change_penalty * step;
                }
                let ng = g + cost;
                if best.get(&key).is_some_and(|&b| nodes[b as usize].g <= ng) {
                    continue;
                }
                let h = heuristic(next);
                if !h.is_finite() || sweeper.arc_is_free(pose, &arc).is_none() {
                    continue;
                }
                let id = nodes.len() as u32;
                nodes.push(Node { pose: next, g: ng, parent: idx, arc });
                best.insert(key, id);
                open.push(Reverse((Ordered(ng + h), id)));
            }
        }
        if out.stop == SearchStop::TimeLimit {
            break;
        }
    }
    out
}

/// A collision-free Dubins path from `from` to the goal, if one is clear. With a free goal
/// heading, the headings tried are the chord's and ±30° from it.
fn analytic_expansion(
    sweeper: &Sweeper,
    from: Pose2,
    goal: Pose2,
    goal_heading: Option<Real>,
    kappa_max: Real,
) -> Option<Vec<Arc>> {
    let chord = (goal.y - from.y).atan2(goal.x - from.x);
    let headings: Vec<Real> = match goal_heading {
        Some(th) => vec![th],
        None => vec![chord, chord + std::f64::consts::FRAC_PI_6, chord - std::f64::consts::FRAC_PI_6],
    };
    let mut candidates: Vec<(Real, Vec<Arc>)> = headings
        .into_iter()
        .filter_map(|th| dubins(from, Pose2 { theta: th, ..goal }, 1.0 / kappa_max))
        .map(|d| (d.length(), dubins_arcs(&d, kappa_max)))
        .collect();
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    candidates.into_iter().map(|(_, arcs)| arcs).find(|arcs| {
        let mut at = from;
        arcs.iter().all(|a| {
            let ok = sweeper.arc_is_free(at, a).is_some();
            at = a.advance(at, a.length);
            ok
        })
    })
}

/// Joins consecutive pieces of the same curvature.
fn merge_pieces(pieces: Vec<Arc>) -> Vec<Arc> {
    let mut out: Vec<Arc> = Vec::with_capacity(pieces.len());
    for p in pieces {
        match out.last_mut() {
            Some(last) if last.kappa == p.kappa => last.length += p.length,
            _ => out.push(p),
        }
    }
    out
}
