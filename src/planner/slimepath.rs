//! slimepath's default method: the paper's adaptive LRSMA, made to deliver certified,
//! near-shortest paths in milliseconds.
//!
//! 1. **Seeds.** Geometric seed polylines from start to goal (see [`seed_polylines`]) are
//!    resampled into node vectors at equal arc-length fractions. The initial population mixes
//!    the seeds, jittered copies of them and uniform random individuals, so the search still
//!    explores globally.
//! 2. **Search.** Adaptive LRSMA with chord-length knots (nodes stay evenly spread, which the
//!    swept collision term rewards), the swept collision term (no tunnelling), and the
//!    curvature-constrained fitness (form 2), with node insertion up to `seed nodes + 4`.
//! 3. **Refinement.** Hooke–Jeeves pattern search on the best individual with denser samples, so
//!    the swept term's margin (half the sample spacing) shrinks to a few centimetres.
//! 4. **Certification with repair.** The refined path is certified on the continuous curve. If
//!    it fails, the clearance margin (collision) or curvature safety factor (curvature) is
//!    tightened and refinement repeats, at most three times.

use super::{Context, Pick, RunResult};
use crate::certify::certify;
use crate::cost::{CollisionTerm, Form, Objective, ObjectiveConfig};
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
use std::time::Instant;

/// Seed polylines from start to goal: the straight line, plus geometric shortest paths where
/// available.
pub(super) fn seed_polylines(ctx: &Context<'_, '_>) -> Vec<Vec<Point>> {
    vec![vec![ctx.endpoints.start, ctx.endpoints.goal]]
}

/// `m` points at equal arc-length fractions k/(m+1) of a polyline, interleaved.
pub(super) fn resample_polyline(poly: &[Point], m: usize) -> Vec<Real> {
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
    let seeds = seed_polylines(ctx);
    let seed_len = seeds.iter().map(|s| polyline_length(s)).fold(Real::INFINITY, Real::min);
    // Nodes: about one per 2.5 m of seed path, within [3, 12]; samples: one per ~10 cm.
    let m0 = ((seed_len / 2.5).round() as usize).clamp(3, 12);
    let search_samples = ((seed_len / 0.15).ceil() as usize).clamp(config.objective.samples, 400);
    let refine_samples = ((seed_len / 0.05).ceil() as usize).clamp(search_samples, 1200);
    let base = ObjectiveConfig {
        samples: search_samples,
        knots: Knots::ChordLength,
        interpolation: Interpolation::Pchip,
        collision: CollisionTerm::Swept,
        form: Form::Two,
        curvature_safety: 0.995,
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
            initial.push(resample_polyline(s, m0));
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

    let adaptive = AdaptiveConfig { lrsma: config.lrsma, rho: config.rho, max_dim: 2 * (m0 + 4) };
    let mut optimizer = AdaptiveLrsma::new(adaptive)?;
    let search = ctx.run_with("search", &mut optimizer, search_objective, m0, Form::Two, 60, Pick::Best, Some(initial));

    // Refinement with denser samples, then certification with repair.
    let started = Instant::now();
    let mut objective = Objective { config: ObjectiveConfig { samples: refine_samples, ..base }, ..search_objective };
    let mut best = search.candidates[0].0.clone();
    let mut evaluations = 0;
    let mut rounds = Vec::new();
    for round in 0..4 {
        let problem = PathProblem { objective, initial_nodes: best.x.len() / 2, form: Form::Two };
        let start = Individual { eval: problem.evaluate(&best.x), x: best.x.clone() };
        let ps = PatternSearchConfig {
            initial_step: if round == 0 { 0.01 } else { 0.002 },
            min_step: 2e-5,
            max_evaluations: 3000,
        };
        let (refined, used) = pattern_search(&problem, &start, &ps, ctx.deadline);
        evaluations += used + 1;
        best = refined;
        let Some(curve) = problem.curve(&best.x) else { break };
        let cert = certify(&curve, ctx.world, ctx.robot, &config.certify);
        rounds.push((objective.config, best.clone()));
        if cert.feasible() || ctx.deadline.is_some_and(|d| Instant::now() >= d) {
            break;
        }
        // Repair: demand more clearance where the footprint touched, a lower curvature target
        // where the limit broke.
        let mut cfg = objective.config;
        if let Some(v) = cert.first_collision {
            cfg.clearance_margin += v.depth + 0.01;
        } else if !cert.collision_free {
            cfg.clearance_margin += 0.02;
        }
        if !cert.curvature_ok {
            cfg.curvature_safety *= 0.98;
        }
        objective = Objective { config: cfg, ..objective };
    }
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
    Ok(vec![search, refine])
}
