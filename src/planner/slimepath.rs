//! slimepath's default method: the paper's adaptive LRSMA, made to deliver certified,
//! near-shortest paths in milliseconds.
//!
//! 1. **Seeds** ([`super::seeds`]). The exact shortest path of a disc (the footprint's
//!    half-width, and a roomier disc; [`crate::bound`]) gives nodes where it turns. The initial
//!    population mixes the seeds, jittered copies of them and uniform random individuals, so
//!    the search still explores globally.
//! 2. **Search.** Adaptive LRSMA with chord-length knots (nodes stay evenly spread, which the
//!    collision term rewards), a collision term that cannot be tunnelled (the chord term for a
//!    point or centred disc, the swept term for other footprints), and the curvature-
//!    constrained fitness (form 2), with node insertion up to `seed nodes + 4`. Beside it, on
//!    its own thread, a Hybrid-A* route over position and heading for the robots that need one.
//! 3. **Refinement** ([`super::refine`]). Hooke–Jeeves pattern search from the search's best,
//!    from each seed and from the route, each both as PCHIP and as the C2 cubic spline through
//!    the same nodes, with denser samples, so the collision term's margin shrinks to a few
//!    centimetres.
//! 4. **Certification with repair.** Each refined path is certified on the continuous curve. If
//!    it fails, the clearance margin (collision) or the curvature target (curvature) is
//!    tightened and refinement repeats, in at most three rounds.
//! 5. **Long paths.** When a seed has more than [`LONG_PATH_NODES`] turn points (a map too large
//!    for the exact seed search, crossed through a corridor; [`crate::bound::seed_path`]), the
//!    global search is skipped: the long seeds are refined as splines window by window
//!    ([`super::window`]), with nodes inserted where the curvature limit breaks — the paper's
//!    adaptive insertion, applied locally.
//! 6. **Fallback.** When nothing certifies (and time remains), the paper's full method runs
//!    from random populations, so slimepath never does worse than it.

use super::refine::{
    long_path_samples, quick_round_evaluations, refine_and_repair, Refinement, Target, LONG_PATH_NODES,
    ROUND_EVALUATIONS,
};
use super::runs::{Context, Pick, RunResult, RunSpec, RunStats};
use super::seeds::{
    coordinates, points, polyline_length, resample_polyline, route_node_sets, search_seed, seed_node_sets, DiscSeeds,
};
use super::PathProblem;
use crate::cost::{CollisionTerm, CurvaturePenalty, Form, Objective, ObjectiveConfig};
use crate::geometry::curve::{Interpolation, Knots};
use crate::geometry::{Point, Real};
use crate::optimizer::{
    uniform_population, AdaptiveConfig, AdaptiveLrsma, ConvergenceHistory, Individual, Termination,
};
use crate::search::SearchSummary;
use crate::Result;
use rand::RngExt;
use rand_distr::{Distribution, Normal};
use rayon::prelude::*;
use std::time::Instant;

/// Most free nodes the population search starts with (the seed's turn points, capped).
const MAX_SEARCH_NODES: usize = 14;

/// Nodes adaptive insertion may add during the population search.
const SEARCH_INSERTIONS: usize = 4;

/// Iterations T of the population search.
const SEARCH_ITERATIONS: usize = 60;

/// Standard deviation of the jitter of seeded individuals, m.
const SEED_JITTER: Real = 0.3;

/// The default method's runs: the population search (unless the seeds are long), the
/// refinement of every start, and the fallback when nothing certified.
///
/// In order: the seeds (no draws), the initial population (draws), the population search
/// beside the route search (draws; the route draws nothing), the refinements (no draws), and
/// the fallback runs (draws). The refinement's candidates come after the search's, so on a
/// tie in the final selection the search's answer wins.
pub(super) fn run(ctx: &mut Context<'_, '_>) -> Result<Vec<RunResult>> {
    if let Some(route) = ctx.given_route {
        return Ok(vec![smooth_route(ctx, route)]);
    }
    let (seeds, inexact, shortest) = seed_node_sets(ctx);
    let setup = Setup::new(ctx, &seeds);
    let search_objective = Objective { config: setup.search, ..ctx.objective(Interpolation::Pchip) };
    let initial = initial_population(ctx, &seeds, &setup, search_objective);
    // A seed with more than LONG_PATH_NODES turn points is a long path through clutter (the
    // 280 m crossing of the 10,000-polygon map has 131): a global search over at most 14 + 4
    // nodes cannot follow it, and refinements of short node lists only cost time there, so
    // such a problem goes straight to the windowed refinement of its long seeds.
    let disc = DiscSeeds {
        none: seeds.iter().all(|s| s.is_empty()),
        inexact,
        long: seeds.iter().any(|s| s.len() > LONG_PATH_NODES),
        shortest,
    };
    let (route, search) = search_beside_route(ctx, disc, &setup, search_objective, initial)?;
    let started = Instant::now();
    let refine_objective =
        Objective { config: ObjectiveConfig { samples: setup.refine_samples, ..setup.search }, ..search_objective };
    let mut starts = refinement_starts(ctx, search.as_ref(), &seeds, disc.long, route);
    if disc.long && starts.len() > 1 {
        starts = keep_clean_corridors(starts, refine_objective);
    }
    let (refine, any_feasible) = refine_all(ctx, starts, refine_objective, started);
    let mut results: Vec<RunResult> = search.into_iter().chain(std::iter::once(refine)).collect();
    if !any_feasible && ctx.deadline.is_none_or(|d| Instant::now() < d) {
        // Nothing certified: fall back on the paper's full method (adaptive LRSMA and the
        // form-2 run) from random populations, so slimepath never does worse than it.
        results.push(ctx.adaptive_run("fallback-adaptive")?);
        results.push(ctx.form2_run("fallback-form2")?);
    }
    Ok(results)
}

/// The refinement of a given route alone ([`super::plan_along`]): its node sets
/// ([`route_node_sets`]) as the only starts, with repair; no draws from the generator.
fn smooth_route(ctx: &Context<'_, '_>, route: &crate::search::ArcPath) -> RunResult {
    // Nodes are spaced in turning radii; a robot without a limit (a caller's own route) gets
    // the route's length as its radius, so the fewest nodes (3).
    let kappa = ctx.robot.max_curvature.unwrap_or(1.0 / route.length().max(1e-9));
    let mut node_sets = route_node_sets(std::slice::from_ref(route), kappa);
    if quick_route_refinement(ctx) {
        // More nodes would send the start to the windowed refinement of long paths, whose
        // budget is its own (seconds on a 55 m corridor route): a quick refinement keeps to
        // one whole curve of at most LONG_PATH_NODES nodes.
        let poly: Vec<Point> = route.sample(0.05).iter().map(|p| Point::new(p.x, p.y)).collect();
        for nodes in &mut node_sets {
            if nodes.len() > LONG_PATH_NODES {
                *nodes = points(&resample_polyline(&poly, LONG_PATH_NODES));
            }
        }
    }
    let setup = Setup::new(ctx, &node_sets);
    let objective = ctx.objective(Interpolation::Pchip);
    let refine_objective =
        Objective { config: ObjectiveConfig { samples: setup.refine_samples, ..setup.search }, ..objective };
    let starts = node_sets.iter().map(|nodes| coordinates(nodes)).collect();
    refine_all(ctx, starts, refine_objective, Instant::now()).0
}

/// Whether this is the refinement of a continuous-curvature route: a route given to
/// [`super::plan_along`] for a robot with a sharpness limit. It runs on a small budget of
/// evaluations ([`quick_round_evaluations`]).
///
/// Such a route is already a certified answer with continuous curvature, which the refinement
/// may only shorten. Measured on the heading-constrained suite (`maps/suite`, one seed), the
/// small budget shortened 5 of the 24 routes of robots with a sharpness limit, by 0.2–1.8 %
/// (median 0.65 %), in 0.05–0.21 s (median 0.13 s) per plan; the full budget
/// ([`ROUND_EVALUATIONS`] per round, and the windows of a long path) shortened 8, by 0.1–2.0 %
/// (median 0.54 %), in 0.12–1.74 s (median 0.52 s).
fn quick_route_refinement(ctx: &Context<'_, '_>) -> bool {
    ctx.given_route.is_some() && ctx.robot.max_sharpness.is_some()
}

/// The search's size and objective, from the first seed.
struct Setup {
    /// Free nodes of the population search, m0.
    nodes: usize,
    /// Samples of the refinement's objective.
    refine_samples: usize,
    /// The population search's objective settings (the refinement's, but for the samples).
    search: ObjectiveConfig,
}

impl Setup {
    /// Nodes: the first seed's turn points, at least 3 and at most [`MAX_SEARCH_NODES`];
    /// samples: one per ~15 cm while searching (at most 400) and one per ~5 cm while refining
    /// (at most 1,000), never fewer than the configured samples.
    fn new(ctx: &Context<'_, '_>, seeds: &[Vec<Point>]) -> Self {
        let config = ctx.config;
        let seed_len = polyline_length(&with_ends(ctx, &seeds[0]));
        let search_samples = ((seed_len / 0.15).ceil() as usize).clamp(config.objective.samples, 400);
        let refine_samples = ((seed_len / 0.05).ceil() as usize).clamp(search_samples, 1000);
        let search = ObjectiveConfig {
            samples: search_samples,
            knots: Knots::ChordLength,
            interpolation: Interpolation::Pchip,
            collision: CollisionTerm::Chord,
            form: Form::Two,
            curvature_safety: 0.995,
            curvature_penalty: CurvaturePenalty::Integral,
            ..config.objective
        };
        Setup { nodes: seeds[0].len().clamp(3, MAX_SEARCH_NODES), refine_samples, search }
    }
}

/// The start, `nodes` and the goal, as one polyline (seeds hold the free nodes only).
fn with_ends(ctx: &Context<'_, '_>, nodes: &[Point]) -> Vec<Point> {
    let mut v = vec![ctx.endpoints.start];
    v.extend(nodes.iter().copied());
    v.push(ctx.endpoints.goal);
    v
}

/// The population search's initial population of N: every seed (at m0 nodes), jittered copies
/// of them up to N/2, uniform random individuals for the rest, shuffled so the seeds are not
/// always the first slots. Draws from the plan's generator in exactly this order.
fn initial_population(
    ctx: &mut Context<'_, '_>,
    seeds: &[Vec<Point>],
    setup: &Setup,
    objective: Objective<'_>,
) -> Vec<Vec<Real>> {
    let (n, m0) = (ctx.config.population, setup.nodes);
    let mut initial: Vec<Vec<Real>> = Vec::with_capacity(n);
    for s in seeds {
        if initial.len() < n {
            // A seed with exactly m0 turn nodes is used as is; others are resampled.
            let x = if s.len() == m0 { coordinates(s) } else { resample_polyline(&with_ends(ctx, s), m0) };
            initial.push(x);
        }
    }
    let seeded = initial.clone();
    let jitter = Normal::new(0.0, SEED_JITTER).expect("finite σ");
    let mut k = 0;
    while initial.len() < n / 2 {
        let mut x = seeded[k % seeded.len()].clone();
        for v in &mut x {
            *v += jitter.sample(&mut ctx.rng);
        }
        initial.push(x);
        k += 1;
    }
    let problem = PathProblem { objective, initial_nodes: m0, form: Form::Two };
    let rest = n - initial.len();
    initial.extend(uniform_population(&problem, 2 * m0, rest, &mut ctx.rng));
    for i in (1..initial.len()).rev() {
        let j = ctx.rng.random_range(0..=i);
        initial.swap(i, j);
    }
    initial
}

/// The population search (unless the seeds are long) and, on its own thread beside it, the
/// Hybrid-A* route search ([`search_seed`]); both are deterministic and independent, so the
/// result does not depend on the thread count. Returns the route's node sets and the search's
/// run, and records the route search's summary in the context.
fn search_beside_route<'a>(
    ctx: &mut Context<'a, '_>,
    disc: DiscSeeds,
    setup: &Setup,
    objective: Objective<'a>,
    initial: Vec<Vec<Real>>,
) -> Result<(Vec<Vec<Point>>, Option<RunResult>)> {
    let config = ctx.config;
    let (world, robot, endpoints, deadline) = (ctx.world, ctx.robot, ctx.endpoints, ctx.deadline);
    let ((route, summary), search) = std::thread::scope(|scope| -> Result<_> {
        let seeded = config.search_seeds;
        let route = scope.spawn(move || {
            if seeded {
                search_seed(world, robot, &endpoints, deadline, disc)
            } else {
                (Vec::new(), None)
            }
        });
        let search = if disc.long {
            None
        } else {
            let max_dim = 2 * (setup.nodes + SEARCH_INSERTIONS);
            let mut optimizer = AdaptiveLrsma::new(AdaptiveConfig { lrsma: config.lrsma, rho: config.rho, max_dim })?;
            let spec = RunSpec {
                name: "search",
                nodes: setup.nodes,
                form: Form::Two,
                iterations: SEARCH_ITERATIONS,
                pick: Pick::Best,
            };
            Some(ctx.run_with(spec, &mut optimizer, objective, Some(initial))?)
        };
        let route: (Vec<Vec<Point>>, Option<SearchSummary>) =
            route.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        Ok((route, search))
    })?;
    ctx.route_search = summary;
    Ok((route, search))
}

/// The starts of the refinement, in order: the search's best; each seed at its own node count
/// (at least 3; with long seeds, only the long ones); then the route's node sets.
///
/// The route is a start for refinement only: the population, and so every other candidate,
/// stays what it is without it (the final selection can only gain). With a route, the disc
/// seeds' own refinements are dropped (the search's best is kept): for the robots that get a
/// route, the route's refinement certifies at least as short, and the disc seeds' would double
/// the refinement's time.
fn refinement_starts(
    ctx: &Context<'_, '_>,
    search: Option<&RunResult>,
    seeds: &[Vec<Point>],
    long_seeds: bool,
    route: Vec<Vec<Point>>,
) -> Vec<Vec<Real>> {
    let mut starts: Vec<Vec<Real>> = search.iter().map(|r| r.candidates[0].0.x.clone()).collect();
    let own = seeds.iter().filter(|s| !s.is_empty() && (!long_seeds || s.len() > LONG_PATH_NODES));
    // A seed of one or two turn points gives too few nodes to shape a curve: three along it.
    starts.extend(own.map(|s| if s.len() >= 3 { coordinates(s) } else { resample_polyline(&with_ends(ctx, s), 3) }));
    if !route.is_empty() {
        starts.truncate(usize::from(search.is_some()));
    }
    starts.extend(route.iter().map(|nodes| coordinates(nodes)));
    starts
}

/// Long seeds from different disc radii follow different corridors. One whose footprint starts
/// out in deep collision all along (a rectangle on the path of a disc as wide as its
/// half-width, through gaps the rectangle cannot turn in) costs seconds of windows and is
/// dropped after them anyway; keep the corridors within ten times the cleanest one's collision
/// sum (plus 1, so several clean ones all stay).
fn keep_clean_corridors(starts: Vec<Vec<Real>>, refine_objective: Objective<'_>) -> Vec<Vec<Real>> {
    let f2: Vec<Real> = starts
        .iter()
        .map(|x| {
            let mut objective = refine_objective;
            objective.config.samples = long_path_samples(&objective, x);
            PathProblem { objective, initial_nodes: x.len() / 2, form: Form::Two }.breakdown(x).f2
        })
        .collect();
    let cleanest = f2.iter().copied().fold(Real::INFINITY, Real::min);
    starts.into_iter().zip(f2).filter(|(_, f2)| *f2 <= 10.0 * cleanest + 1.0).map(|(x, _)| x).collect()
}

/// Refines every start twice, as PCHIP and as the C2 cubic spline (a long path as the spline
/// only), with repair; the refinement's run (every repair round a candidate) and whether any
/// round certified.
///
/// PCHIP is only C1, so its curvature jumps at every node; near a tight turning radius (the car
/// in 2 m aisles) that jump is what breaks the limit, while the spline's curvature is
/// continuous (and so is a car's steering angle along it). Around obstacle-hugging corners
/// PCHIP's shape preservation is often shorter, so both go to the final selection. With a
/// hundred nodes PCHIP's jumps add up to violations that node insertion makes worse, hence the
/// spline only for long paths.
///
/// The refinements are independent, deterministic and coarse (tens of milliseconds each), so
/// they always run on rayon's pool: the candidates and their order are the same on any number
/// of threads, and `--threads 1` runs them one after another.
fn refine_all(
    ctx: &Context<'_, '_>,
    starts: Vec<Vec<Real>>,
    refine_objective: Objective<'_>,
    started: Instant,
) -> (RunResult, bool) {
    // A robot with a sharpness limit needs continuous curvature: PCHIP's jumps at every knot
    // can never certify, and the not-a-knot spline's jump where a fixed heading overwrites its
    // end slope neither, so its refinements use the spline clamped to the headings alone.
    let sharp = ctx.robot.max_sharpness.is_some();
    let jobs: Vec<(Vec<Real>, Interpolation)> = starts
        .into_iter()
        .flat_map(|x0| {
            let long = x0.len() / 2 > LONG_PATH_NODES;
            let pchip = (!long && !sharp).then(|| (x0.clone(), Interpolation::Pchip));
            let spline = if sharp { Interpolation::ClampedSpline } else { Interpolation::CubicSpline };
            pchip.into_iter().chain(std::iter::once((x0, spline)))
        })
        .collect();
    let round_evaluations = if quick_route_refinement(ctx) {
        quick_round_evaluations(refine_objective.config.samples)
    } else {
        ROUND_EVALUATIONS
    };
    let target = Target {
        world: ctx.world,
        robot: ctx.robot,
        certify: &ctx.config.certify,
        deadline: ctx.deadline,
        round_evaluations,
    };
    let refine_one = |(i, (x0, interpolation)): (usize, &(Vec<Real>, Interpolation))| {
        // Past the deadline only the first job runs (one round), so there is always a result.
        if i > 0 && target.deadline.is_some_and(|d| Instant::now() >= d) {
            return Refinement::default();
        }
        let config = ObjectiveConfig { interpolation: *interpolation, ..refine_objective.config };
        refine_and_repair(Objective { config, ..refine_objective }, x0.clone(), &target)
    };
    let refined: Vec<Refinement> = jobs.par_iter().enumerate().map(refine_one).collect();
    let evaluations: usize = refined.iter().map(|r| r.evaluations).sum();
    let any_feasible = refined.iter().any(|r| r.feasible);
    let rounds: Vec<(ObjectiveConfig, Individual)> = refined.into_iter().flat_map(|r| r.rounds).collect();
    let (last_config, last) = rounds.last().cloned().expect("at least one refinement round");
    let stats = RunStats { iterations: rounds.len(), evaluations, started, termination: Termination::MaxIterations };
    let summary = ctx.summary("refine", &Objective { config: last_config, ..refine_objective }, &last.x, stats);
    // Every repair round is a candidate; the final selection decides among them.
    let candidates = rounds.into_iter().map(|(c, i)| (i, c)).collect();
    (RunResult { summary, history: ConvergenceHistory::default(), candidates }, any_feasible)
}
