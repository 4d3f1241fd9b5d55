//! Refinement with repair: from a start (a seed, a route, the population search's best) to a
//! certified path, or the closest attempt.
//!
//! A round refines the nodes under the dense-sample objective (Hooke–Jeeves pattern search,
//! [`pattern_search`]; window by window for a long path, [`super::window`]) and certifies the
//! result on the continuous curve. If the certificate fails where the objective saw nothing
//! wrong, the objective was too lenient there, so the next round tightens it where it failed:
//!
//! - a collision → a larger clearance margin (the contact's depth plus 1 cm);
//! - a curvature violation → a lower curvature target (2 % below the last), or for a long path
//!   a node inserted in every segment that breaks the limit (the paper's remedy, applied
//!   locally).
//!
//! If the objective itself still sees a collision, a tighter margin cannot help, and the
//! start is given up. Every round's answer is a candidate for the final selection.

use super::seeds::polyline_length;
use super::window::refine_windows;
use super::PathProblem;
use crate::certify::{certify, Certificate, CertifyConfig};
use crate::cost::{Form, Objective, ObjectiveConfig};
use crate::geometry::curve::PathCurve;
use crate::geometry::{Point, Real};
use crate::optimizer::local::{pattern_search, PatternSearchConfig};
use crate::optimizer::{Individual, Problem};
use crate::robot::Robot;
use crate::world::World;
use std::time::Instant;

pub(super) use crate::decisions::LONG_PATH_NODES;

/// Most samples of a whole evaluation of a long path.
const MAX_LONG_PATH_SAMPLES: usize = 50_000;

/// What a refinement is certified against: the world, the real robot, the certificate's
/// settings, and when to stop.
#[derive(Clone, Copy)]
pub(super) struct Target<'w> {
    /// The obstacles and bounds.
    pub world: &'w World,
    /// The robot the refined path is certified for.
    pub robot: &'w Robot,
    /// The certificate's settings (step budget, tolerances).
    pub certify: &'w CertifyConfig,
    /// When to stop refining: checked between rounds, and by the pattern search itself.
    pub deadline: Option<Instant>,
    /// Most evaluations of each round's pattern search ([`ROUND_EVALUATIONS`], or the smaller
    /// budget of a quick route refinement, [`quick_round_evaluations`]). A count, not a time,
    /// so the result is the same on any machine.
    pub round_evaluations: usize,
}

/// Most evaluations of a round's pattern search, by default.
pub(super) const ROUND_EVALUATIONS: usize = 3000;

/// Samples evaluated (evaluations × samples per evaluation) per round of a quick refinement
/// (the refinement of a continuous-curvature route): about 40 ms of one core for the suite's
/// car-like footprints, so three rounds from two starts on two cores cost about 0.1 s.
const QUICK_ROUND_SAMPLES: usize = 300_000;

/// The pattern search's budget per round of a quick refinement with `samples` samples per
/// evaluation: [`QUICK_ROUND_SAMPLES`] samples' worth, at least 100 and at most
/// [`ROUND_EVALUATIONS`] evaluations (300 at the 1,000 samples of a 50 m path).
pub(super) fn quick_round_evaluations(samples: usize) -> usize {
    (QUICK_ROUND_SAMPLES / samples.max(1)).clamp(100, ROUND_EVALUATIONS)
}

impl Target<'_> {
    /// Whether the deadline has passed (never, without one).
    fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }
}

/// The outcome of refining one start: every round's candidate (its objective settings and the
/// refined individual), the evaluations spent, and whether a round certified.
#[derive(Default)]
pub(super) struct Refinement {
    /// Each round's objective settings (the margin and curvature target it was refined under,
    /// which rebuild its curve) and its refined individual, in order.
    pub rounds: Vec<(ObjectiveConfig, Individual)>,
    /// Objective evaluations spent, whole or windowed.
    pub evaluations: usize,
    /// Whether the last round certified.
    pub feasible: bool,
}

/// Samples of a whole evaluation of the long path `x` (through start and goal): one per 5 cm
/// of its polyline, however long (whole evaluations of a long path are rare, once per round,
/// and fewer samples would widen the swept margin), at most [`MAX_LONG_PATH_SAMPLES`], and
/// never fewer than the objective already has.
pub(super) fn long_path_samples(objective: &Objective<'_>, x: &[Real]) -> usize {
    let mut poly = vec![objective.endpoints.start];
    poly.extend(x.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
    poly.push(objective.endpoints.goal);
    let samples = (polyline_length(&poly) / 0.05).ceil() as usize;
    objective.config.samples.max(samples.min(MAX_LONG_PATH_SAMPLES))
}

/// Refinement of `x0` under `objective`, then certification on the continuous curve; when
/// certification fails, at most two repair rounds (see the module docs).
///
/// A long path (more than [`LONG_PATH_NODES`] nodes) is refined window by window instead, with
/// one sample per 5 cm, for at most four rounds, and it stops when deep collisions remain or
/// the curvature excess stops falling: it is then in the wrong corridor.
pub(super) fn refine_and_repair(mut objective: Objective<'_>, x0: Vec<Real>, target: &Target<'_>) -> Refinement {
    let mut out = Refinement::default();
    let mut best_x = x0;
    let long = best_x.len() / 2 > LONG_PATH_NODES;
    if long {
        objective.config.samples = long_path_samples(&objective, &best_x);
    }
    let rounds = if long { 4 } else { 3 };
    let mut last_f3 = Real::INFINITY;
    for round in 0..rounds {
        let problem = PathProblem { objective, initial_nodes: best_x.len() / 2, form: Form::Two };
        let (refined, used) = refine_round(&problem, &best_x, long, round, target);
        // `used` plus the one whole evaluation of the round's start or result.
        out.evaluations += used + 1;
        best_x = refined.x.clone();
        let Some(curve) = problem.curve(&best_x) else { break };
        let cert = certify(&curve, target.world, target.robot, target.certify);
        out.rounds.push((objective.config, refined));
        if cert.feasible() {
            out.feasible = true;
            break;
        }
        let b = problem.breakdown(&best_x);
        // A long path whose objective still sees deep collisions after its windows, or whose
        // curvature excess stopped falling, is in the wrong corridor: give up on it. A short
        // one whose objective sees a collision will not be helped by a tighter margin.
        let hopeless = if long { b.f2 > 1.0 || b.f3 >= last_f3 } else { b.f2 > 1e-3 };
        last_f3 = b.f3;
        if target.out_of_time() || hopeless {
            break;
        }
        objective.config = tightened(objective.config, &cert, long);
        if long && !cert.curvature_ok() {
            let limit = target.robot.max_curvature.unwrap_or(Real::INFINITY);
            best_x = insert_nodes_where_curvature_breaks(&curve, &best_x, limit);
        }
    }
    out
}

/// One refinement round from `x`: the refined individual and the evaluations it spent (not
/// counting the one whole evaluation of its start or result).
fn refine_round(
    problem: &PathProblem<'_>,
    x: &[Real],
    long: bool,
    round: usize,
    target: &Target<'_>,
) -> (Individual, usize) {
    let deadline = target.deadline;
    if long {
        // Windows of 6 and 10 nodes in turn, so the window borders move between rounds.
        let window_nodes = if round.is_multiple_of(2) { 6 } else { 10 };
        let w = refine_windows(problem.objective, x.to_vec(), 0.05, window_nodes, 3, 600, true, deadline);
        (Individual { eval: problem.evaluate(&w.x), x: w.x }, w.evaluations)
    } else {
        let start = Individual { eval: problem.evaluate(x), x: x.to_vec() };
        // The first round moves nodes by up to 1 % of the map, repairs by a fifth of that.
        let ps = PatternSearchConfig {
            initial_step: if round == 0 { 0.01 } else { 0.002 },
            min_step: 2e-5,
            max_evaluations: target.round_evaluations,
        };
        pattern_search(problem, &start, &ps, deadline)
    }
}

/// `config` tightened where `cert` failed: the clearance margin grows by the contact's depth
/// plus 1 cm (2 cm when the certificate found no contact but could not prove clearance), and
/// for a short path the curvature (and sharpness) target drops by 2 % (a long path gets nodes
/// instead).
fn tightened(mut config: ObjectiveConfig, cert: &Certificate, long: bool) -> ObjectiveConfig {
    if let Some(v) = cert.first_collision {
        config.clearance_margin += v.depth + 0.01;
    } else if !cert.collision_free() {
        config.clearance_margin += 0.02;
    }
    // A sharpness violation lowers the same target: it scales the sampled σ limit too.
    if (!cert.curvature_ok() || !cert.sharpness_ok()) && !long {
        config.curvature_safety *= 0.98;
    }
    config
}

/// `x` with one more node at the parameter midpoint of every segment of `curve` whose |κ|
/// exceeds `limit` somewhere (checked at 33 points per segment), on the current curve, so the
/// shape is kept and the next windows get more freedom exactly there.
fn insert_nodes_where_curvature_breaks(curve: &PathCurve, x: &[Real], limit: Real) -> Vec<Real> {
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
