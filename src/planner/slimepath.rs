//! slimepath's default method: the paper's adaptive LRSMA, made to deliver certified,
//! near-shortest paths in milliseconds.
//!
//! 1. **Seeds.** The exact shortest path of a disc (the footprint's half-width, and its
//!    circumradius; [`crate::bound`]) gives nodes where it turns ([`seed_node_sets`]). The
//!    initial population mixes the seeds, jittered copies of them and uniform random
//!    individuals, so the search still explores globally.
//! 2. **Search.** Adaptive LRSMA with chord-length knots (nodes stay evenly spread, which the
//!    swept collision term rewards), the swept collision term (no tunnelling), and the
//!    curvature-constrained fitness (form 2), with node insertion up to `seed nodes + 4`.
//! 3. **Refinement.** Hooke–Jeeves pattern search on the best individual and on each seed, each
//!    both as PCHIP and as the C2 cubic spline through the same nodes, with denser samples, so
//!    the swept term's margin (half the sample spacing) shrinks to a few centimetres.
//! 4. **Certification with repair.** The refined path is certified on the continuous curve. If
//!    it fails, the clearance margin (collision) or curvature safety factor (curvature) is
//!    tightened and refinement repeats, at most three times.
//! 5. **Long paths.** When a seed has more than [`LONG_PATH_NODES`] turn points (a map too large
//!    for the exact seed search, crossed through a corridor; [`crate::bound::seed_path`]), the
//!    global search is skipped: the long seeds are refined as splines window by window
//!    ([`super::window`]), with nodes inserted where the curvature limit breaks — the paper's
//!    adaptive insertion, applied locally.

use super::{Context, Pick, RunResult};
use crate::certify::certify;
use crate::cost::{CollisionTerm, CurvaturePenalty, Form, Objective, ObjectiveConfig};
use crate::geometry::curve::{Interpolation, Knots};
use crate::geometry::{Point, Real};
use crate::optimizer::local::{pattern_search, PatternSearchConfig};
use crate::optimizer::{
    uniform_population, AdaptiveConfig, AdaptiveLrsma, ConvergenceHistory, Individual, Problem, Termination,
};
use crate::planner::PathProblem;
use crate::Result;
use rand::RngExt;
use rand_distr::{Distribution, Normal};
use rayon::prelude::*;
use std::time::Instant;

/// Above this many free nodes, refinement goes window by window ([`super::window`]).
const LONG_PATH_NODES: usize = 40;

/// Most samples of a whole evaluation of a long path.
const MAX_LONG_PATH_SAMPLES: usize = 50_000;

/// Clearance added to the seed radius, m, so a seed does not start out touching obstacles.
const SEED_CLEARANCE: Real = 0.05;

/// Seed node sets from start to goal: the exact shortest path of a disc (see [`crate::bound`])
/// with nodes where it turns, for the footprint's inscribed half-width and for a roomier disc
/// (see below), and the straight line as a fallback. Each seed is a list of points (start and
/// goal excluded).
pub(super) fn seed_node_sets(ctx: &Context<'_, '_>) -> (Vec<Vec<Point>>, bool) {
    // Whether a seed came from a corridor or the grid rather than the exact tangent graph (a
    // large map): such a disc path may go where a long footprint cannot follow.
    let mut inexact = false;
    let fp = &ctx.robot.footprint;
    let mut radii = vec![];
    if fp.is_point() {
        // The exact path hugs obstacles; one kept 0.25 m off them is a second, roomier start.
        radii.extend([0.0, 0.25]);
    } else {
        let half_width = fp.half_width();
        radii.push(half_width);
        // A second, roomier seed: the exact shortest path of a disc may squeeze through a gap
        // exactly as wide as the disc, where no path with clearance exists. An elongated
        // footprint gets its circumradius; a round one a disc 0.15 m larger (this took the disc
        // AGV in `clutter-100` from 5/20 to 20/20 certified, and a shorter median).
        if fp.circumradius() > half_width * 1.2 {
            radii.push(fp.circumradius());
        } else {
            radii.push(half_width + 0.15);
        }
    }
    let (start, goal) = (ctx.endpoints.start, ctx.endpoints.goal);
    let mut seeds = Vec::new();
    let mut used = Vec::new();
    for r in radii {
        // The start and goal may lie closer than r to an obstacle or the bounds (a point robot
        // starts on the map corner): use the largest radius that fits there. (Other reasons for
        // no path, such as too many obstacles in reach, do not improve with a smaller radius.)
        let b = ctx.world.bounds();
        let room = |p: Point| {
            let walls = (p.x - b.min.x).min(b.max.x - p.x).min(p.y - b.min.y).min(b.max.y - p.y);
            let point = crate::robot::Footprint::point();
            let c = ctx.world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), r.max(1e-9)).distance;
            walls.min(c)
        };
        let radius = r.min(room(start).min(room(goal)) - 1e-9).max(0.0);
        // Two requested radii can shrink to the same one; its seeds would only repeat work.
        if used.iter().any(|u: &Real| (u - radius).abs() < 1e-6) {
            continue;
        }
        used.push(radius);
        let found = crate::bound::seed_path(ctx.world, start, goal, radius);
        if found.as_ref().is_some_and(|(_, kind)| *kind == crate::bound::PathKind::Corridor) {
            inexact = true;
        }
        let path = found.map(|(p, _)| p);
        if path.is_none() {
            // No tangent-graph path (a map too large for it, and the corridor along the
            // start–goal line holds none: a long detour). The grid route finds every route
            // that exists at its resolution; its nodes are spaced about a metre apart.
            inexact = true;
            if let Some(route) = grid_route(ctx, radius + SEED_CLEARANCE).or_else(|| grid_route(ctx, radius)) {
                let length = polyline_length(&route);
                let m = ((length / GRID_ROUTE_NODE_SPACING).ceil() as usize).max(3);
                seeds.push(resample_polyline(&route, m).chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect());
            }
        }
        if let Some(p) = path {
            // A little above the turning radius, so the seed does not start at the limit.
            let min_radius = ctx.robot.max_curvature.map_or(0.0, |k| 1.05 / k);
            let turns = turn_nodes(&p, min_radius);
            // Also the path itself, resampled evenly with as many nodes as it has turn points:
            // a different start for the same homotopy class.
            // At least one node per 5 m: a few sharp corners (polygon maps) give few turn
            // points, and three nodes cannot follow a 25 m path through aisles.
            let m = turns.len().max((p.length / 5.0).ceil() as usize).clamp(3, 14);
            let even: Vec<Point> =
                resample_polyline(&p.waypoints, m).chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect();
            seeds.push(turns);
            seeds.push(even);
        }
    }
    seeds.push(Vec::new());
    (seeds, inexact)
}

/// Node spacing of a grid-route seed, m.
const GRID_ROUTE_NODE_SPACING: Real = 1.0;

/// A polyline route for a disc of `radius` m on the obstacle-aware grid of [`crate::search`],
/// on cells of a tenth of a metre or finer (at most 4 million cells over the map).
fn grid_route(ctx: &Context<'_, '_>, radius: Real) -> Option<Vec<Point>> {
    use crate::search::{ClearanceField, DistanceGrid};
    let b = ctx.world.bounds();
    let area = (b.max.x - b.min.x) * (b.max.y - b.min.y);
    let cell = (radius / 2.0).clamp(0.02, 0.1).max((area / 4e6).sqrt());
    let field = ClearanceField::new(ctx.world, cell, radius + 1.5 * cell, ctx.deadline)?;
    let grid = DistanceGrid::new(ctx.world, &field, radius, ctx.endpoints.goal);
    grid.route(ctx.world, ctx.endpoints.start)
}

/// Most expansions of the seed search: enough for the warehouse's 40 m detour around the row
/// ends (about 47,000), bounded so a hopeless problem costs at most a few seconds.
const SEARCH_SEED_EXPANSIONS: usize = 150_000;

/// The seed search turns at most this fraction of κ_max: a smooth curve through points of an
/// arc at exactly κ_max overshoots it between the points, and the refinement needs the slack.
const SEARCH_SEED_CURVATURE: Real = 0.85;

/// Circumradius × κ_max from which a footprint counts as swinging out in turns, so that it gets
/// a search seed even with free headings.
const SWEEPING_FOOTPRINT: Real = 0.5;

/// Node spacings of the search seeds, in turning radii: one start for refinement each. Dense
/// nodes follow the route's arcs; sparse ones leave the C2 spline room to keep its curvature
/// within the limit (on the car's warehouse entry the 0.8 R start certified nowhere).
const SEARCH_SEED_NODE_SPACING: [Real; 2] = [0.8, 1.6];

/// A seed from the Hybrid-A* search over position and heading ([`crate::search`]), for a
/// curvature-limited robot when an end heading is fixed (where the route depends on the
/// turning radius, which the disc seeds ignore), when its footprint turns with the heading
/// (unless the disc seeds are long paths, which the windowed refinement handles), or when no
/// disc seed was found. Its nodes are
/// spaced 0.8 turning radii apart along the route, so the curve through them can follow its
/// arcs; `None` when the robot is unconstrained or the search finds nothing.
fn search_seed(
    world: &crate::world::World,
    robot: &crate::robot::Robot,
    endpoints: &crate::cost::Endpoints,
    deadline: Option<Instant>,
    no_disc_seed: bool,
    inexact_seeds: bool,
    long_seeds: bool,
) -> (Vec<Vec<Point>>, Option<crate::search::SearchSummary>) {
    use crate::search::{hybrid_astar, Pose2, SearchConfig};
    let Some(kappa) = robot.max_curvature else { return (Vec::new(), None) };
    let headings = endpoints.headings;
    // A footprint whose front swings far out in a turn (circumradius × κ_max ≥ 0.5: the car's
    // is 0.66) sweeps more than the disc seeds assume, and so may a long footprint on a disc
    // path from a corridor or the grid (a large map). Those get a search seed even with free
    // headings.
    // The 0.6 × 0.4 m diff-drive (0.36) on exact disc seeds does not: they certify 20/20, and
    // the route would shorten its paths by 0.1-0.9 % at twice the time.
    let round = robot.footprint.is_point() || robot.footprint.centered_disc_radius().is_some();
    let swings = robot.footprint.circumradius() * kappa >= SWEEPING_FOOTPRINT;
    let headings_fixed = headings.start.is_some() || headings.goal.is_some();
    // Long disc seeds on a map larger than 100 m × 100 m (the 10,000-polygon crossing) are left
    // to the windowed refinement: the search's grids there cost seconds.
    let b = world.bounds();
    let vast = (b.max.x - b.min.x) * (b.max.y - b.min.y) > 1e4;
    let long_and_vast = long_seeds && vast;
    if !(headings_fixed || no_disc_seed || (!round && !long_and_vast && (swings || inexact_seeds))) {
        return (Vec::new(), None);
    }
    let began = Instant::now();
    let (start, goal) = (endpoints.start, endpoints.goal);
    let chord = (goal.y - start.y).atan2(goal.x - start.x);
    let config = SearchConfig {
        max_expansions: SEARCH_SEED_EXPANSIONS,
        time_limit: deadline.map(|d| d.saturating_duration_since(Instant::now())),
        ..SearchConfig::default()
    };
    let out = hybrid_astar(
        world,
        &robot.footprint,
        kappa * SEARCH_SEED_CURVATURE,
        Pose2::new(start.x, start.y, headings.start.unwrap_or(chord)),
        headings.goal,
        Pose2::new(goal.x, goal.y, headings.goal.unwrap_or(0.0)),
        &config,
    );
    let summary = out.summary(began.elapsed().as_secs_f64());
    let Some(route) = out.path else { return (Vec::new(), Some(summary)) };
    let poly: Vec<Point> = route.sample(0.05).iter().map(|p| Point::new(p.x, p.y)).collect();
    let starts = SEARCH_SEED_NODE_SPACING
        .iter()
        .map(|spacing| {
            let m = ((route.length() * kappa / spacing).ceil() as usize).max(3);
            resample_polyline(&poly, m).chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect()
        })
        .collect();
    (starts, Some(summary))
}

/// Points where a shortest path turns: along each arc, nodes at most 0.6 rad apart (both ends
/// included), pushed [`SEED_CLEARANCE`] outwards, and merged when closer than 0.5 m.
///
/// An arc tighter than the robot's turning radius (a polygon corner, radius = the footprint's
/// half-width) is replaced by the fillet of radius `min_radius` that turns through the same
/// angle between the same two tangent lines: it lies further from the corner than the arc does,
/// so it is a curvature-feasible seed for the same turn.
fn turn_nodes(path: &crate::bound::ShortestPath, min_radius: Real) -> Vec<Point> {
    use crate::bound::PathPiece;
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

fn polyline_length(poly: &[Point]) -> Real {
    poly.windows(2).map(|w| (w[1] - w[0]).length()).sum()
}

pub(super) fn run(ctx: &mut Context<'_, '_>) -> Result<Vec<RunResult>> {
    let config = ctx.config;
    let (start, goal) = (ctx.endpoints.start, ctx.endpoints.goal);
    let (seeds, inexact_seeds) = seed_node_sets(ctx);
    let poly = |nodes: &Vec<Point>| {
        let mut v = vec![start];
        v.extend(nodes.iter().copied());
        v.push(goal);
        v
    };
    let seed_len = polyline_length(&poly(&seeds[0]));
    // Nodes: the first seed's turn points, at least 3 and at most 14; samples: one per ~15 cm
    // while searching and one per ~5 cm while refining.
    let m0 = seeds[0].len().clamp(3, 14);
    let search_samples = ((seed_len / 0.15).ceil() as usize).clamp(config.objective.samples, 400);
    let refine_samples = ((seed_len / 0.05).ceil() as usize).clamp(search_samples, 1000);
    let base = ObjectiveConfig {
        samples: search_samples,
        knots: Knots::ChordLength,
        interpolation: Interpolation::Pchip,
        collision: CollisionTerm::Chord,
        form: Form::Two,
        curvature_safety: 0.995,
        curvature_penalty: CurvaturePenalty::Integral,
        ..config.objective
    };
    let search_objective = Objective { config: base, ..ctx.objective(Interpolation::Pchip) };
    let problem = PathProblem { objective: search_objective, initial_nodes: m0, form: Form::Two };

    // Initial population: seeds, jittered seeds, uniform random.
    let n = config.population;
    let mut initial: Vec<Vec<Real>> = Vec::with_capacity(n);
    let jitter = Normal::new(0.0, 0.3).expect("finite σ");
    for s in &seeds {
        if initial.len() < n {
            // A seed with exactly m0 turn nodes is used as is; others are resampled.
            let x = if s.len() == m0 {
                s.iter().flat_map(|p| [p.x, p.y]).collect()
            } else {
                resample_polyline(&poly(s), m0)
            };
            initial.push(x);
        }
    }
    let seeded = initial.clone();
    let mut k = 0;
    while initial.len() < n / 2 {
        let mut x = seeded[k % seeded.len()].clone();
        for v in &mut x {
            *v += jitter.sample(&mut ctx.rng);
        }
        initial.push(x);
        k += 1;
    }
    let rest = n - initial.len();
    initial.extend(uniform_population(&problem, 2 * m0, rest, &mut ctx.rng));
    // Shuffle deterministically so the seeds are not always the first slots.
    for i in (1..initial.len()).rev() {
        let j = ctx.rng.random_range(0..=i);
        initial.swap(i, j);
    }

    // A seed with more than LONG_PATH_NODES turn points is a long path through clutter (the
    // 280 m crossing of the 10,000-polygon map has 131): a global search over at most 14 + 4
    // nodes cannot follow it, and refinements of short node lists only cost time there, so
    // such a problem goes straight to the windowed refinement of its long seeds.
    let long_seeds = seeds.iter().any(|s| s.len() > LONG_PATH_NODES);
    // The Hybrid-A* route runs beside the population search (on its own thread; both are
    // deterministic and independent, so the result does not depend on the thread count).
    let no_disc_seed = seeds.iter().all(|s| s.is_empty());
    let (world, robot, endpoints, deadline) = (ctx.world, ctx.robot, ctx.endpoints, ctx.deadline);
    let (route, search) = std::thread::scope(|scope| -> Result<_> {
        let route = scope
            .spawn(move || search_seed(world, robot, &endpoints, deadline, no_disc_seed, inexact_seeds, long_seeds));
        let search = if long_seeds {
            None
        } else {
            let adaptive = AdaptiveConfig { lrsma: config.lrsma, rho: config.rho, max_dim: 2 * (m0 + 4) };
            let mut optimizer = AdaptiveLrsma::new(adaptive)?;
            Some(ctx.run_with(
                "search",
                &mut optimizer,
                search_objective,
                m0,
                Form::Two,
                60,
                Pick::Best,
                Some(initial),
            )?)
        };
        let route = route.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        Ok((route, search))
    })?;
    let (route, route_search) = route;
    ctx.route_search = route_search;

    // Refinement with denser samples, then certification with repair. It starts from the
    // search's best; if that cannot be made feasible (it may sit in a wrong homotopy, e.g.
    // through the zero-width gap between touching obstacles), from each seed in turn.
    let started = Instant::now();
    let refine_objective =
        Objective { config: ObjectiveConfig { samples: refine_samples, ..base }, ..search_objective };
    let mut starts: Vec<Vec<Real>> = search.iter().map(|r| r.candidates[0].0.x.clone()).collect();
    // Each seed also starts a refinement at its own node count (the population needed m0).
    starts.extend(seeds.iter().filter(|s| !s.is_empty() && (!long_seeds || s.len() > LONG_PATH_NODES)).map(|s| {
        if s.len() >= 3 {
            s.iter().flat_map(|p| [p.x, p.y]).collect()
        } else {
            resample_polyline(&poly(s), 3)
        }
    }));
    // The search's route is one more start, for refinement only: the population, and so
    // every other candidate, stays what it is without it (the final selection can only gain).
    // With a route, the disc seeds' own refinements are dropped (the population search's best
    // is kept): on the car's problems they never certified shorter than the route (same
    // lengths on warehouse, mine-drift, u-trap and clutter-100, 5 seeds each) and cost half the
    // time.
    if !route.is_empty() {
        starts.truncate(usize::from(search.is_some()));
    }
    for nodes in route {
        starts.push(nodes.iter().flat_map(|p| [p.x, p.y]).collect());
    }
    // Each start is refined twice: with the search's PCHIP curve and with the C2 cubic spline
    // through the same nodes. PCHIP is only C1, so its curvature jumps at every node; near a
    // tight turning radius (the car in 2 m aisles) that jump is what breaks the limit, while the
    // spline's curvature is continuous (and so is a car's steering angle along it). Around
    // obstacle-hugging corners PCHIP's shape preservation is often shorter. Both candidates go
    // to the final selection. The refinements are independent, deterministic and coarse (tens
    // of milliseconds each), so they always run on rayon's pool: the candidates and their order
    // are the same on any number of threads, and `--threads 1` runs them one after another.
    // A long path is refined as the spline only: with a hundred nodes PCHIP's curvature jumps
    // at the nodes add up to violations that node insertion makes worse, not better.
    if long_seeds && starts.len() > 1 {
        // Long seeds from different disc radii follow different corridors. One whose footprint
        // starts out in deep collision all along (the rectangle on its half-width disc's path:
        // collision sum 92 against 0.18 for the circumradius disc's, on the 10,000-polygon map)
        // costs seconds of windows and is dropped after them anyway; keep the corridors within
        // ten times the cleanest one's collision sum.
        let f2: Vec<Real> = starts
            .iter()
            .map(|x| {
                let mut objective = refine_objective;
                objective.config.samples = long_path_samples(&objective, x);
                PathProblem { objective, initial_nodes: x.len() / 2, form: Form::Two }.breakdown(x).f2
            })
            .collect();
        let cleanest = f2.iter().copied().fold(Real::INFINITY, Real::min);
        let keep: Vec<bool> = f2.iter().map(|&v| v <= 10.0 * cleanest + 1.0).collect();
        starts = starts.into_iter().zip(keep).filter(|(_, k)| *k).map(|(x, _)| x).collect();
    }
    let jobs: Vec<(Vec<Real>, Interpolation)> = starts
        .into_iter()
        .flat_map(|x0| {
            let long = x0.len() / 2 > LONG_PATH_NODES;
            let pchip = (!long).then(|| (x0.clone(), Interpolation::Pchip));
            pchip.into_iter().chain(std::iter::once((x0, Interpolation::CubicSpline)))
        })
        .collect();
    let refine_one = |(i, (x0, interpolation)): (usize, &(Vec<Real>, Interpolation))| {
        // Past the deadline only the first job runs (one round), so there is always a result.
        if i > 0 && ctx.deadline.is_some_and(|d| Instant::now() >= d) {
            return Refinement { rounds: Vec::new(), evaluations: 0, feasible: false };
        }
        let objective = Objective {
            config: ObjectiveConfig { interpolation: *interpolation, ..refine_objective.config },
            ..refine_objective
        };
        refine_and_repair(objective, x0.clone(), ctx.world, ctx.robot, &config.certify, ctx.deadline)
    };
    let refined: Vec<Refinement> = jobs.par_iter().enumerate().map(refine_one).collect();
    let evaluations: usize = refined.iter().map(|r| r.evaluations).sum();
    let any_feasible = refined.iter().any(|r| r.feasible);
    let rounds: Vec<(ObjectiveConfig, Individual)> = refined.into_iter().flat_map(|r| r.rounds).collect();
    let objective = refine_objective;
    let (last_cfg, last) = rounds.last().cloned().expect("at least one refinement round");
    let summary = ctx.summary(
        "refine",
        &Objective { config: last_cfg, ..objective },
        &last.x,
        (rounds.len(), evaluations),
        started,
        Termination::MaxIterations,
    );
    // Every repair round is a candidate; the final selection keeps the shortest certified one.
    let refine = RunResult {
        summary,
        history: ConvergenceHistory::default(),
        candidates: rounds.into_iter().map(|(c, i)| (i, c)).collect(),
    };
    let mut results: Vec<RunResult> = search.into_iter().chain(std::iter::once(refine)).collect();
    if !any_feasible && ctx.deadline.is_none_or(|d| Instant::now() < d) {
        // Nothing certified: fall back on the paper's full method (adaptive LRSMA and the
        // form-2 run) from random populations, so slimepath never does worse than it.
        results.push(ctx.adaptive_run("fallback-adaptive")?);
        results.push(ctx.form2_run("fallback-form2")?);
    }
    Ok(results)
}

/// Samples of a whole evaluation of the long path `x`: one per 5 cm of its polyline, however
/// long (whole evaluations of a long path are rare, once per round, and fewer samples would
/// widen the swept margin), at most [`MAX_LONG_PATH_SAMPLES`].
fn long_path_samples(objective: &Objective<'_>, x: &[Real]) -> usize {
    let mut poly = vec![objective.endpoints.start];
    poly.extend(x.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
    poly.push(objective.endpoints.goal);
    let samples = (polyline_length(&poly) / 0.05).ceil() as usize;
    objective.config.samples.max(samples.min(MAX_LONG_PATH_SAMPLES))
}

/// The outcome of refining one start: every round's candidate (its objective settings and the
/// refined individual), the evaluations spent, and whether a round certified.
struct Refinement {
    rounds: Vec<(ObjectiveConfig, Individual)>,
    evaluations: usize,
    feasible: bool,
}

/// Hooke–Jeeves refinement of `x0` under `objective`, then certification on the continuous
/// curve; when certification fails, at most two repair rounds with a larger clearance margin
/// (where the footprint touched) or a lower curvature target (where the limit broke).
///
/// A long path (more than [`LONG_PATH_NODES`] nodes) is refined window by window instead, with
/// one sample per 5 cm, for at most four rounds; between rounds a node is inserted in every
/// segment that breaks the curvature limit, and it stops when deep collisions remain or the
/// curvature excess stops falling.
fn refine_and_repair(
    mut objective: Objective<'_>,
    x0: Vec<Real>,
    world: &crate::world::World,
    robot: &crate::robot::Robot,
    certify_config: &crate::certify::CertifyConfig,
    deadline: Option<Instant>,
) -> Refinement {
    let mut out = Refinement { rounds: Vec::new(), evaluations: 0, feasible: false };
    let mut best_x = x0;
    if best_x.len() / 2 > LONG_PATH_NODES {
        objective.config.samples = long_path_samples(&objective, &best_x);
    }
    let long = best_x.len() / 2 > LONG_PATH_NODES;
    let rounds = if long { 4 } else { 3 };
    let mut last_f3 = Real::INFINITY;
    for round in 0..rounds {
        let problem = PathProblem { objective, initial_nodes: best_x.len() / 2, form: Form::Two };
        let refined = if long {
            // A long path: window by window (see `window`), then one whole evaluation.
            let w = super::window::refine_windows(
                objective,
                best_x.clone(),
                0.05,
                if round % 2 == 0 { 6 } else { 10 },
                3,
                600,
                true,
                deadline,
            );
            out.evaluations += w.evaluations;
            Individual { eval: problem.evaluate(&w.x), x: w.x }
        } else {
            let start = Individual { eval: problem.evaluate(&best_x), x: best_x.clone() };
            let ps = PatternSearchConfig {
                initial_step: if round == 0 { 0.01 } else { 0.002 },
                min_step: 2e-5,
                max_evaluations: 3000,
            };
            let (refined, used) = pattern_search(&problem, &start, &ps, deadline);
            out.evaluations += used;
            refined
        };
        out.evaluations += 1;
        best_x = refined.x.clone();
        let Some(curve) = problem.curve(&best_x) else { break };
        let cert = certify(&curve, world, robot, certify_config);
        out.rounds.push((objective.config, refined));
        if cert.feasible() {
            out.feasible = true;
            break;
        }
        let b = problem.breakdown(&best_x);
        // A long path whose objective still sees deep collisions after its windows, or whose
        // curvature excess stopped falling, is in the wrong corridor: give up on it.
        let hopeless = if long { b.f2 > 1.0 || b.f3 >= last_f3 } else { b.f2 > 1e-3 };
        last_f3 = b.f3;
        if deadline.is_some_and(|d| Instant::now() >= d) || hopeless {
            // Out of time, or the objective itself is violated: a tighter margin will not help.
            break;
        }
        let mut cfg = objective.config;
        if let Some(v) = cert.first_collision {
            cfg.clearance_margin += v.depth + 0.01;
        } else if !cert.collision_free() {
            cfg.clearance_margin += 0.02;
        }
        if !cert.curvature_ok() {
            if long {
                // The paper's remedy for a curvature violation, applied locally: a node at the
                // middle of each segment where |κ| breaks the limit, on the current curve (so the
                // shape is kept), gives the next windows more freedom exactly there.
                best_x =
                    insert_nodes_where_curvature_breaks(&curve, &best_x, robot.max_curvature.unwrap_or(Real::INFINITY));
            } else {
                cfg.curvature_safety *= 0.98;
            }
        }
        objective = Objective { config: cfg, ..objective };
    }
    out
}

/// `x` with one more node at the parameter midpoint of every segment of `curve` whose |κ|
/// exceeds `limit` somewhere (checked at 32 points per segment).
fn insert_nodes_where_curvature_breaks(
    curve: &crate::geometry::curve::PathCurve,
    x: &[Real],
    limit: Real,
) -> Vec<Real> {
    let segs = curve.segments();
    let mut out = Vec::with_capacity(x.len() + 16);
    for (k, seg) in segs.iter().enumerate() {
        // Segment k ends at node k (free node index k, 0-based), except the last, at the goal.
        let breaks = (0..=32).any(|j| seg.curvature(j as Real / 32.0).abs() > limit);
        if breaks {
            let p = seg.position(0.5);
            out.extend([p.x, p.y]);
        }
        if k < x.len() / 2 {
            out.extend([x[2 * k], x[2 * k + 1]]);
        }
    }
    out
}
