//! Where the default method starts: node sets from geometric routes, so the optimizers refine
//! a good guess instead of searching the whole map from random nodes.
//!
//! Two kinds of seed:
//!
//! - **Disc seeds** ([`seed_node_sets`]): the exact shortest path of a disc around the
//!   obstacles ([`crate::bound::seed_path`]), for the footprint's inscribed half-width and for
//!   a roomier disc, as the points where it turns ([`turn_nodes`]) and resampled evenly. On a
//!   map too large for the exact search it comes from a corridor or the obstacle-aware grid
//!   ([`crate::search`]), and is then *inexact*: a disc's path may go where a long footprint
//!   cannot follow.
//! - **Route seeds** ([`search_seed`]): Hybrid-A* routes over position and heading, for the
//!   robots whose paths depend on the heading (the rule is [`wants_search_seed`]): one at
//!   0.85 κ_max, and one at the robot's own κ_max when the first is much longer than the
//!   problem needs ([`full_curvature_budget`]).
//!
//! A seed is a list of free nodes, start and goal excluded.

use super::runs::Context;
use crate::bound::{PathKind, PathPiece, ShortestPath};
use crate::cost::Endpoints;
use crate::geometry::{Point, Pose, Real};
use crate::robot::{Footprint, Robot};
use crate::search::{
    hybrid_astar, ArcPath, ClearanceField, DistanceGrid, Pose2, SearchConfig, SearchOutcome, SearchSummary,
};
use crate::world::World;
use std::time::Instant;

/// Clearance added to the seed radius, m, so a seed does not start out touching obstacles.
pub(super) const SEED_CLEARANCE: Real = 0.05;

/// Node spacing of a grid-route seed, m.
const GRID_ROUTE_NODE_SPACING: Real = 1.0;

use crate::decisions::SEARCH_SEED_EXPANSIONS;

use crate::decisions::SEARCH_SEED_CURVATURE;

use crate::decisions::FULL_CURVATURE_RATIO;

use crate::decisions::FULL_CURVATURE_EXPANSIONS;

use crate::decisions::MIN_FULL_CURVATURE_EXPANSIONS;

use crate::decisions::FULL_CURVATURE_SHORTER;

use crate::decisions::SWEEPING_FOOTPRINT;

/// Node spacings of the search seeds, in turning radii: one start for refinement each. Dense
/// nodes follow the route's arcs; sparse ones leave the C2 spline room to keep its curvature
/// within the limit, and some problems certify only from the sparse start.
const SEARCH_SEED_NODE_SPACING: [Real; 2] = [0.8, 1.6];

use crate::decisions::VAST_MAP_AREA;

/// Seed node sets from start to goal: for each disc radius ([`seed_radii`]) its turn points and
/// its path resampled evenly, and finally the straight line (no nodes) as a fallback. Also
/// whether a seed came from a corridor or the grid rather than the exact tangent graph, and the
/// length of the shortest exact disc path, m (0 without one): a lower bound on the footprint's
/// path when the disc fits inside it.
pub(super) fn seed_node_sets(ctx: &Context<'_, '_>) -> (Vec<Vec<Point>>, bool, Real) {
    let mut inexact = false;
    let mut shortest = Real::INFINITY;
    let mut seeds = Vec::new();
    let mut used: Vec<Real> = Vec::new();
    for r in seed_radii(&ctx.robot.footprint) {
        let radius = fitting_radius(ctx, r);
        // Two requested radii can shrink to the same one; its seeds would only repeat work.
        if used.iter().any(|u| (u - radius).abs() < 1e-6) {
            continue;
        }
        used.push(radius);
        seeds.extend(disc_seeds(ctx, radius, &mut inexact, &mut shortest));
    }
    seeds.push(Vec::new());
    (seeds, inexact, if shortest.is_finite() { shortest } else { 0.0 })
}

/// The disc radii to seed with, m: the footprint's inscribed half-width, and a roomier one.
///
/// The exact shortest path of a disc may squeeze through a gap exactly as wide as the disc,
/// where no path with clearance exists, hence the second radius: an elongated footprint gets
/// its circumradius, a round one a disc 0.15 m larger (enough to keep a round robot out of
/// the gaps it only just fits). A point gets 0 and 0.25 m, the exact path hugging the
/// obstacles and one kept off them.
fn seed_radii(fp: &Footprint) -> Vec<Real> {
    if fp.is_point() {
        return vec![0.0, 0.25];
    }
    let half_width = fp.half_width();
    if fp.circumradius() > half_width * 1.2 {
        vec![half_width, fp.circumradius()]
    } else {
        vec![half_width, half_width + 0.15]
    }
}

/// `r`, or less where the start or goal lies closer than `r` to an obstacle or the bounds (a
/// point robot may start on the map corner): the largest radius that fits at both ends.
/// Other reasons for finding no path (too many obstacles in reach) do not improve with a
/// smaller radius, so only the ends are measured.
fn fitting_radius(ctx: &Context<'_, '_>, r: Real) -> Real {
    let b = ctx.world.bounds();
    let room = |p: Point| {
        let walls = (p.x - b.min.x).min(b.max.x - p.x).min(p.y - b.min.y).min(b.max.y - p.y);
        let c = ctx.world.clearance(&Footprint::point(), &Pose::new(p, 0.0), r.max(1e-9)).distance;
        walls.min(c)
    };
    let (start, goal) = (ctx.endpoints.start, ctx.endpoints.goal);
    r.min(room(start).min(room(goal)) - 1e-9).max(0.0)
}

/// The seeds of the disc of `radius` m: its path's turn points and the path resampled evenly
/// (from the tangent graph or a corridor), or else a grid route resampled every metre.
/// Sets `inexact` when the path is not the exact one, and lowers `shortest` (m) to an exact
/// path's length.
fn disc_seeds(ctx: &Context<'_, '_>, radius: Real, inexact: &mut bool, shortest: &mut Real) -> Vec<Vec<Point>> {
    let (start, goal) = (ctx.endpoints.start, ctx.endpoints.goal);
    let found = crate::bound::seed_path(ctx.world, start, goal, radius);
    let Some((path, kind)) = found else {
        // No tangent-graph path (a map too large for it, and the corridor along the start–goal
        // line holds none: a long detour). The grid route finds every route that exists at its
        // resolution; its nodes are spaced about a metre apart.
        *inexact = true;
        let Some(route) = grid_route(ctx, radius + SEED_CLEARANCE).or_else(|| grid_route(ctx, radius)) else {
            return Vec::new();
        };
        let m = ((polyline_length(&route) / GRID_ROUTE_NODE_SPACING).ceil() as usize).max(3);
        return vec![points(&resample_polyline(&route, m))];
    };
    *inexact |= kind == PathKind::Corridor;
    if kind == PathKind::Exact {
        *shortest = shortest.min(path.length);
    }
    // A little above the turning radius, so the seed does not start at the limit.
    let min_radius = ctx.robot.max_curvature.map_or(0.0, |k| 1.05 / k);
    let turns = turn_nodes(&path, min_radius);
    // Also the path itself, resampled evenly with as many nodes as it has turn points: a
    // different start for the same homotopy class. At least one node per 5 m: a few sharp
    // corners (polygon maps) give few turn points, and three nodes cannot follow a 25 m path
    // through aisles.
    let m = turns.len().max((path.length / 5.0).ceil() as usize).clamp(3, 14);
    let even = points(&resample_polyline(&path.waypoints, m));
    vec![turns, even]
}

/// Interleaved coordinates as points.
pub(super) fn points(x: &[Real]) -> Vec<Point> {
    x.chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect()
}

/// Points as interleaved coordinates.
pub(super) fn coordinates(nodes: &[Point]) -> Vec<Real> {
    nodes.iter().flat_map(|p| [p.x, p.y]).collect()
}

/// A polyline route for a disc of `radius` m on the obstacle-aware grid of [`crate::search`],
/// on cells of a tenth of a metre or finer (at most 4 million cells over the map).
fn grid_route(ctx: &Context<'_, '_>, radius: Real) -> Option<Vec<Point>> {
    let b = ctx.world.bounds();
    let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
    let cell = (radius / 2.0).clamp(0.02, 0.1).max((area / 4e6).sqrt());
    let field = ClearanceField::new(ctx.world, cell, radius + 1.5 * cell, ctx.deadline)?;
    let grid = DistanceGrid::new(ctx.world, &field, radius, ctx.endpoints.goal);
    grid.route(ctx.world, ctx.endpoints.start)
}

/// What the disc seeds turned out to be, which decides whether a route seed is wanted.
#[derive(Debug, Clone, Copy)]
pub(super) struct DiscSeeds {
    /// No disc seed was found (only the straight line remains).
    pub none: bool,
    /// A disc seed came from a corridor or the grid, not the exact tangent graph.
    pub inexact: bool,
    /// A disc seed has more than `LONG_PATH_NODES` turn points (a long path through clutter).
    pub long: bool,
    /// Length of the shortest exact disc path, m (0 without one).
    pub shortest: Real,
}

/// Whether a curvature-limited `robot` gets a Hybrid-A* route seed. This is the one place
/// the rule lives; each condition and its reason:
///
/// 1. **An end heading is fixed** → yes. The route then depends on the turning radius (how
///    wide to swing out to arrive at the heading), which the disc seeds ignore.
/// 2. **No disc seed was found** → yes: the route is the only start there is.
///
/// Otherwise all of 3–5 must hold:
///
/// 3. **The footprint is not round** (neither a point nor a disc centred on `base_link`). A
///    round footprint sweeps the same whatever its heading, so a disc seed is already exact
///    for it.
/// 4. **Not long disc seeds on a vast map** (more than `LONG_PATH_NODES` turn points, and a map
///    over 100 m × 100 m, like the 10,000-polygon crossing). The search's grids there cost
///    seconds, and the windowed refinement handles long seeds.
/// 5. **The footprint swings out in turns, or the disc seeds are inexact.** A footprint with
///    circumradius × κ_max ≥ 0.5 (the car: 0.66) sweeps more in a turn than the disc seeds
///    assume; and a disc path from a corridor or the grid may go where a long footprint cannot
///    follow. Below the threshold (the 0.6 × 0.4 m diff-drive: 0.36) exact disc seeds
///    certify, and a route would shorten the paths by under 1 % at twice the time.
fn wants_search_seed(world: &World, robot: &Robot, kappa: Real, endpoints: &Endpoints, disc: DiscSeeds) -> bool {
    let headings_fixed = endpoints.headings.start.is_some() || endpoints.headings.goal.is_some();
    let fp = &robot.footprint;
    let round = fp.is_point() || fp.centered_disc_radius().is_some();
    let b = world.bounds();
    let vast = (b.max.x - b.min.x) * (b.max.y - b.min.y) > VAST_MAP_AREA;
    let long_and_vast = disc.long && vast;
    let swings = fp.circumradius() * kappa >= SWEEPING_FOOTPRINT;
    headings_fixed || disc.none || (!round && !long_and_vast && (swings || disc.inexact))
}

/// Route seeds from the Hybrid-A* search over position and heading ([`crate::search`]), when
/// [`wants_search_seed`] says so: each route resampled at each of [`SEARCH_SEED_NODE_SPACING`]
/// (0.8 and 1.6 turning radii between nodes), so the curve through them can follow its arcs.
///
/// The first route is searched at [`SEARCH_SEED_CURVATURE`] (0.85) κ_max, which leaves the
/// smooth refinement room to round the route's curvature jumps. Where its turns only fit at the
/// robot's own radius that route is a long detour, so when it is much longer than the problem
/// needs, a second search runs at κ_max itself ([`full_curvature_budget`]) and its
/// route, when shorter, gives further starts (after the first route's): its smooth refinement
/// turns at the limit wherever it can, and the final selection keeps whichever certifies
/// shorter. Empty when the robot is unconstrained, the rule says no, or no search finds a
/// route; the searches' summary whenever one ran ([`merge_summaries`]).
pub(super) fn search_seed(
    world: &World,
    robot: &Robot,
    endpoints: &Endpoints,
    deadline: Option<Instant>,
    disc: DiscSeeds,
) -> (Vec<Vec<Point>>, Option<SearchSummary>) {
    let Some(kappa) = robot.max_curvature else { return (Vec::new(), None) };
    if !wants_search_seed(world, robot, kappa, endpoints, disc) {
        return (Vec::new(), None);
    }
    let (start, goal, headings) = (endpoints.start, endpoints.goal, endpoints.headings);
    // A free start heading points along the chord; a free goal heading is left to the search.
    let chord = (goal.y - start.y).atan2(goal.x - start.x);
    let start_pose = Pose2::new(start.x, start.y, headings.start.unwrap_or(chord));
    let goal_pose = Pose2::new(goal.x, goal.y, headings.goal.unwrap_or(0.0));
    let search = |fraction: Real, max_expansions: usize| -> (SearchOutcome, SearchSummary) {
        let began = Instant::now();
        let config = SearchConfig {
            max_expansions,
            time_limit: deadline.map(|d| d.saturating_duration_since(Instant::now())),
            // A start for the smooth refinement: the field-only pass's route, with its room
            // from the walls (see `SearchConfig::exact_probe_expansions`).
            exact_probe_expansions: 0,
            ..SearchConfig::default()
        };
        let out =
            hybrid_astar(world, &robot.footprint, kappa * fraction, start_pose, headings.goal, goal_pose, &config);
        let summary = out.summary(began.elapsed().as_secs_f64());
        (out, summary)
    };
    let (first, mut summary) = search(SEARCH_SEED_CURVATURE, SEARCH_SEED_EXPANSIONS);
    let mut routes: Vec<ArcPath> = first.path.iter().cloned().collect();
    let bound = route_lower_bound(endpoints, start_pose, goal_pose, kappa, disc.shortest);
    let out_of_time = deadline.is_some_and(|d| Instant::now() >= d);
    if let Some(budget) = full_curvature_budget(&first, bound).filter(|_| !out_of_time) {
        let (full, full_summary) = search(1.0, budget);
        let shorter =
            full.path.filter(|p| first.path.as_ref().is_none_or(|f| p.length() < FULL_CURVATURE_SHORTER * f.length()));
        summary = merge_summaries(summary, full_summary, shorter.is_some());
        routes.extend(shorter);
    }
    (route_node_sets(&routes, kappa), Some(summary))
}

/// Each route resampled at each of [`SEARCH_SEED_NODE_SPACING`] turning radii (at `kappa`,
/// 1/m) between nodes, at least 3 nodes: the refinement's starts along the routes, in order.
pub(super) fn route_node_sets(routes: &[ArcPath], kappa: Real) -> Vec<Vec<Point>> {
    routes
        .iter()
        .flat_map(|route| {
            let poly: Vec<Point> = route.sample(0.05).iter().map(|p| Point::new(p.x, p.y)).collect();
            SEARCH_SEED_NODE_SPACING
                .iter()
                .map(|spacing| {
                    let m = ((route.length() * kappa / spacing).ceil() as usize).max(3);
                    points(&resample_polyline(&poly, m))
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// A lower bound on the length of any forward path between the ends, m, for deciding whether a
/// route is a detour: the obstacle-free Dubins distance at `kappa` (1/m) between the end poses
/// when both headings are fixed (else the straight-line distance), or the shortest exact disc
/// path's length `disc_shortest` (m), whichever is longer.
fn route_lower_bound(endpoints: &Endpoints, start: Pose2, goal: Pose2, kappa: Real, disc_shortest: Real) -> Real {
    let straight = (endpoints.goal - endpoints.start).length();
    let fixed = endpoints.headings.start.is_some() && endpoints.headings.goal.is_some();
    let free_space =
        if fixed { crate::search::dubins_length(start, goal, kappa).unwrap_or(straight) } else { straight };
    free_space.max(disc_shortest)
}

/// The expansion budget (per pass) of the search at the robot's own κ_max, or `None` when it is
/// not worth running: the first search found no route, or its route is within
/// [`FULL_CURVATURE_RATIO`] of `bound` (m). The budget is [`FULL_CURVATURE_EXPANSIONS`] of the
/// first search's effort.
///
/// Without a first route the plan stays as it was: a full-curvature route would then be the
/// only route start and would displace the disc seeds' refinements, which certified where the
/// route's smooth refinement did not (the reversing suite's segments, whose fixed end poses
/// often leave no forward route at 0.85 κ_max), and a second search after a failed one doubles
/// the cost of failing.
fn full_curvature_budget(first: &SearchOutcome, bound: Real) -> Option<usize> {
    let route = first.path.as_ref()?;
    (route.length() > FULL_CURVATURE_RATIO * bound).then(|| {
        let spent = (first.expansions as Real * FULL_CURVATURE_EXPANSIONS) as usize;
        spent.clamp(MIN_FULL_CURVATURE_EXPANSIONS, SEARCH_SEED_EXPANSIONS)
    })
}

/// The summary of both route searches, for the plan report: the stop reason and route length
/// of the full-curvature search when its route was `taken` (it is the shorter one), else of the
/// first; the expansions and wall time of both together.
fn merge_summaries(first: SearchSummary, full: SearchSummary, taken: bool) -> SearchSummary {
    let (expansions, time_s) = (first.expansions + full.expansions, first.time_s + full.time_s);
    let chosen = if taken { full } else { first };
    SearchSummary { expansions, time_s, ..chosen }
}

/// Points where a shortest path turns: along each arc, nodes at most 0.6 rad apart (both ends
/// included), pushed [`SEED_CLEARANCE`] outwards, and merged when closer than 0.5 m.
///
/// An arc tighter than the robot's turning radius (a polygon corner, radius = the footprint's
/// half-width) is replaced by the fillet of radius `min_radius` that turns through the same
/// angle between the same two tangent lines: it lies further from the corner than the arc does,
/// so it is a curvature-feasible seed for the same turn.
fn turn_nodes(path: &ShortestPath, min_radius: Real) -> Vec<Point> {
    let mut pts: Vec<Point> = Vec::new();
    for piece in &path.pieces {
        if let PathPiece::Arc { center, radius, from_angle, sweep } = *piece {
            let ring = radius + SEED_CLEARANCE;
            let r = ring.max(min_radius);
            let mid = from_angle + sweep / 2.0;
            let normal = Point::new(mid.cos(), mid.sin());
            let half = (sweep.abs() / 2.0).cos();
            // Centre of the fillet: on the bisector, where a circle of radius r touches both
            // tangent lines; near a U-turn the lines barely meet, so keep the far point instead.
            let c = if half > 0.2 { center + normal * ((ring - r) / half) } else { center + normal * (ring - r) };
            let k = ((sweep.abs() / 0.6).ceil() as usize).max(1);
            for i in 0..=k {
                let a = from_angle + sweep * i as Real / k as Real;
                pts.push(c + Point::new(a.cos(), a.sin()) * r);
            }
        }
    }
    let mut merged: Vec<Point> = Vec::new();
    for p in pts {
        match merged.last_mut() {
            Some(q) if (p - *q).length() < 0.5 => *q = (*q + p) * 0.5,
            _ => merged.push(p),
        }
    }
    merged
}

/// `m` points at equal arc-length fractions k/(m+1) of a polyline, interleaved.
///
/// A polyline of fewer than two points has no length to divide; its points are repeated.
pub(super) fn resample_polyline(poly: &[Point], m: usize) -> Vec<Real> {
    if poly.len() < 2 {
        return poly.iter().cycle().take(m).flat_map(|p| [p.x, p.y]).collect();
    }
    let lengths: Vec<Real> = poly.windows(2).map(|w| (w[1] - w[0]).length()).collect();
    let total: Real = lengths.iter().sum();
    let mut out = Vec::with_capacity(2 * m);
    for k in 1..=m {
        let mut target = total * k as Real / (m + 1) as Real;
        let mut i = 0;
        while i + 1 < lengths.len() && target > lengths[i] {
            target -= lengths[i];
            i += 1;
        }
        let w = if lengths[i] > 0.0 { (target / lengths[i]).clamp(0.0, 1.0) } else { 0.0 };
        let p = poly[i] + (poly[i + 1] - poly[i]) * w;
        out.extend([p.x, p.y]);
    }
    out
}

/// The length of a polyline, m.
pub(super) fn polyline_length(poly: &[Point]) -> Real {
    poly.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::EndHeadings;
    use crate::search::{Arc, SearchStop};
    use std::f64::consts::{FRAC_PI_2, PI};

    fn outcome(route_length: Option<Real>, expansions: usize) -> SearchOutcome {
        let path = route_length
            .map(|length| ArcPath { start: Pose2::new(0.0, 0.0, 0.0), pieces: vec![Arc::new(0.0, length)] });
        let stop = if path.is_some() { SearchStop::Found } else { SearchStop::Exhausted };
        SearchOutcome {
            path,
            route: None,
            stop,
            expansions,
            analytic_attempts: 0,
            cell_size: 0.1,
            primitive_length: 0.2,
        }
    }

    /// The bound is the Dubins distance with both headings fixed, the straight line with one
    /// free, and the disc path's length when that is longer.
    #[test]
    fn the_route_lower_bound_is_dubins_or_the_chord_or_the_disc_path() {
        let (from, to) = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(6.0, 4.0, FRAC_PI_2));
        let ends = |goal: Option<Real>| Endpoints {
            start: Point::new(0.0, 0.0),
            goal: Point::new(6.0, 4.0),
            headings: EndHeadings { start: Some(0.0), goal },
        };
        // Radius 2 m: left on the circle about (0, 2), straight along the line between the
        // centres (0, 2) and (4, 4), left on the circle about (4, 4); the two arcs turn π/2 in
        // all, so the length is 2 · π/2 + √20.
        let fixed = route_lower_bound(&ends(Some(FRAC_PI_2)), from, to, 0.5, 0.0);
        assert!((fixed - (PI + 20.0f64.sqrt())).abs() < 1e-9, "{fixed}");
        let free = route_lower_bound(&ends(None), from, to, 0.5, 0.0);
        assert!((free - 52.0f64.sqrt()).abs() < 1e-12, "{free}");
        assert_eq!(route_lower_bound(&ends(Some(FRAC_PI_2)), from, to, 0.5, 9.0), 9.0);
    }

    /// The full-curvature search runs only after a route more than 1.15 times the bound, with a
    /// quarter of the first search's expansions, at least 2,000 and at most the first's cap.
    #[test]
    fn the_full_curvature_search_runs_only_after_a_detour_with_a_bounded_budget() {
        assert_eq!(full_curvature_budget(&outcome(None, 40_000), 10.0), None);
        assert_eq!(full_curvature_budget(&outcome(Some(11.4), 40_000), 10.0), None);
        assert_eq!(full_curvature_budget(&outcome(Some(11.6), 40_000), 10.0), Some(10_000));
        assert_eq!(full_curvature_budget(&outcome(Some(30.0), 1), 10.0), Some(MIN_FULL_CURVATURE_EXPANSIONS));
        assert_eq!(full_curvature_budget(&outcome(Some(30.0), 10_000_000), 10.0), Some(SEARCH_SEED_EXPANSIONS));
    }

    /// Both searches' effort is reported; the stop reason and length are the kept route's.
    #[test]
    fn merged_summaries_add_the_effort_and_keep_the_chosen_route() {
        let s = |expansions, length: Real, time_s| SearchSummary {
            stop: SearchStop::Found,
            expansions,
            length: Some(length),
            cusps: 0,
            time_s,
        };
        let taken = merge_summaries(s(100, 40.0, 1.0), s(7, 20.0, 0.5), true);
        assert_eq!((taken.expansions, taken.length, taken.time_s), (107, Some(20.0), 1.5));
        let kept = merge_summaries(s(100, 40.0, 1.0), s(7, 39.9, 0.5), false);
        assert_eq!((kept.expansions, kept.length), (107, Some(40.0)));
    }
}
