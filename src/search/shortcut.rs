//! Shortcutting a found route: replace stretches of lattice primitives by analytic paths.
//!
//! A Hybrid-A* route is built from primitives of one length and five curvatures, so between
//! its turns it zig-zags at the lattice's resolution and its cusps sit where a primitive
//! happened to end. Sampling planners shorten their answers the same way (OMPL's path
//! simplifier): pick two poses on the route and, if an analytic path (Dubins, and with the
//! robot's capabilities Reeds–Shepp or spin–straight–spin) joins them for less cost and its
//! swept footprint is clear, drive that instead.
//!
//! Everything here is a *proposal*: the analytic pieces are checked by the same conservative
//! sweep as the search's primitives, and the planner proves every piece again
//! ([`super::prove_motion_clear`]) before it reports anything as clear.

use super::analytic::{polished, raw_candidates};
use super::arc::{Motion, Route};
use super::sweep::Sweeper;
use super::{merge_motions, motion_cost, motions_cost, Gear, SearchConfig};
use crate::geometry::Real;

/// Full passes over the route; each pass only ever lowers the cost, and on the reversing
/// suite a third pass found nothing the second had not.
const PASSES: usize = 2;

/// How many of the cheapest analytic candidates between two poses get a collision check.
const CANDIDATES_PER_PAIR: usize = 4;

/// How much cheaper than the stretch (m) an unpolished candidate may look and still be passed
/// over: polishing changes a length by the closed form's rounding, about 1e-8 m.
const RAW_COST_SLACK: Real = 1e-6;

/// [`motions_cost`] of `motions` followed by `next`, without building the joined list (the
/// same sum in the same order).
fn cost_then(
    config: &SearchConfig,
    motions: &[Motion],
    next: Option<Motion>,
    mut last_gear: Option<Gear>,
    mut last_kappa: Real,
) -> Real {
    let mut total = 0.0;
    for m in motions.iter().chain(next.as_ref()) {
        total += motion_cost(config, m, last_gear, last_kappa);
        if let Motion::Drive { arc, gear } = m {
            last_gear = Some(*gear);
            last_kappa = arc.kappa_end();
        }
    }
    total
}

/// The motions of `route` cut into pieces at most `step` m long (spins at most `step_angle`
/// rad), so that poses between primitives' ends can anchor a shortcut too.
fn subdivide(motions: &[Motion], step: Real, step_angle: Real) -> Vec<Motion> {
    let mut out = Vec::new();
    for m in motions {
        match *m {
            Motion::Drive { arc, gear } => {
                let n = (arc.length / step).ceil().max(1.0) as usize;
                out.extend(arc.split(n).map(|piece| Motion::Drive { arc: piece, gear }));
            }
            Motion::Spin { angle } => {
                let n = (angle.abs() / step_angle).ceil().max(1.0) as usize;
                out.extend(std::iter::repeat_n(Motion::Spin { angle: angle / n as Real }, n));
            }
        }
    }
    out
}

/// `route` with stretches replaced by cheaper analytic paths whose sweep `sweeper` finds
/// clear; the search's cost ([`motions_cost`]) decides what is cheaper, so penalties for
/// reversing, cusps and spins count here as they do in the search. Deterministic: pairs are
/// tried in a fixed order (each start pose against the farthest end pose first).
///
/// Past `deadline` the rest of the route is kept as it is (it is still a valid route), so the
/// result is deterministic unless the time limit stops it.
pub(super) fn shortcut(
    sweeper: &Sweeper,
    config: &SearchConfig,
    route: Route,
    kappa_max: Real,
    step: Real,
    deadline: Option<std::time::Instant>,
) -> Route {
    shortcut_within(sweeper, config, route, kappa_max, step, deadline, usize::MAX)
}

/// [`shortcut`] with at most `solves` calls of the CC word solver ([`super::cc::candidates`]);
/// past them the rest of the route is kept as it is, as past the deadline.
pub(super) fn shortcut_within(
    sweeper: &Sweeper,
    config: &SearchConfig,
    route: Route,
    kappa_max: Real,
    step: Real,
    deadline: Option<std::time::Instant>,
    solves: usize,
) -> Route {
    let mut solves_left = solves;
    let mut motions = merge_motions(route.motions.clone());
    let cost_of = |m: &[Motion]| motions_cost(config, m, None, 0.0);
    for _ in 0..PASSES {
        let before = cost_of(&motions);
        let pieces = subdivide(&motions, step, step * kappa_max);
        let poses = poses_along(route.start, &pieces);
        // On a continuous-curvature route a shortcut (a CC word, from κ = 0 to κ = 0) may only
        // replace a stretch that starts and ends at κ = 0, or the curvature would jump there.
        let limits = config.max_sharpness.map(|sharpness| super::cc::CcLimits { kappa_max, sharpness });
        // The route's ends and its cusps and spins are where the robot stands, so any
        // curvature will do there.
        let stands = |k: usize| stands_at(&pieces, k);
        let anchor = |k: usize| {
            limits.is_none()
                || stands(k)
                || pieces.get(k).map_or_else(|| pieces.last().map_or(0.0, end_kappa), start_kappa).abs() < 1e-12
        };
        // kept: the new route's motions up to pose i.
        let mut kept: Vec<Motion> = Vec::new();
        let mut i = 0;
        while i < pieces.len() {
            if solves_left == 0 || deadline.is_some_and(|d| std::time::Instant::now() >= d) {
                kept.extend_from_slice(&pieces[i..]);
                break;
            }
            if !anchor(i) {
                kept.push(pieces[i]);
                i += 1;
                continue;
            }
            // The cost of a stretch depends on the gear and curvature driven before it (cusp
            // and direction-change penalties) and on the piece after it (a cusp there).
            let (last_gear, last_kappa) = last_state(&kept);
            // The cost of pieces[i..k] for every k, and the state after each.
            let acc = costs_from(config, &pieces[i..], (last_gear, last_kappa));
            let mut jumped = false;
            for j in (i + 2..=pieces.len()).rev() {
                if !anchor(j) {
                    continue;
                }
                let next = pieces.get(j).copied();
                let (stretch, (g, k)) = acc[j - i];
                let old = next.map_or(stretch, |n| stretch + motion_cost(config, &n, g, k));
                let cost = |c: &[Motion]| cost_then(config, c, next, last_gear, last_kappa);
                // Cost first, on the closed forms' own lengths (polishing moves them by about
                // 1e-8 m, far less than the slack), then polish the few that may pay.
                let cheaper: Vec<(Real, Vec<Motion>)> = match limits {
                    // CC words cost tens of microseconds each: solved only where the
                    // obstacle-free lower bound leaves room to gain (no path is shorter, and
                    // a cost is never below the length driven).
                    Some(limits) => {
                        if solves_left == 0 || lower_bound(config, poses[i], poses[j], kappa_max) >= old - 1e-9 {
                            Vec::new()
                        } else {
                            solves_left -= 1;
                            super::cc::candidates(config, poses[i], poses[j], &limits, true, (stands(i), stands(j)))
                                .into_iter()
                                .map(|c| (cost(&c), c))
                                .filter(|(c, _)| *c < old - 1e-9)
                                .collect()
                        }
                    }
                    None => raw_candidates(config, poses[i], poses[j], kappa_max, true)
                        .into_iter()
                        .filter(|c| cost(c) < old - 1e-9 + RAW_COST_SLACK)
                        .filter_map(|c| polished(poses[i], poses[j], c, kappa_max, true))
                        .map(|c| (cost(&c), c))
                        .filter(|(c, _)| *c < old - 1e-9)
                        .collect(),
                };
                if let Some(replacement) = cheapest_clear(sweeper, poses[i], cheaper) {
                    kept.extend(replacement);
                    i = j;
                    jumped = true;
                    break;
                }
            }
            if !jumped {
                kept.push(pieces[i]);
                i += 1;
            }
        }
        let merged = merge_motions(kept);
        if cost_of(&merged) < before - 1e-9 {
            motions = merged;
        } else {
            break;
        }
    }
    Route { start: route.start, motions }
}

use crate::decisions::CC_DETOUR;

/// `route` (arcs and lines, as the arcs lattice finds them) re-driven by CC words between its
/// poses, so that the curvature is continuous within every run: from each pose, the farthest
/// pose of the route that a CC word reaches with a clear sweep, at most [`CC_DETOUR`] costlier
/// than the arcs between them. `None` when some pose reaches no later one (a turn too tight
/// for clothoids next to a wall); the caller then searches the CC lattice. Deterministic:
/// poses and words are tried in a fixed order.
pub(super) fn to_continuous_curvature(
    sweeper: &Sweeper,
    config: &SearchConfig,
    route: &Route,
    limits: &super::cc::CcLimits,
    step: Real,
    deadline: Option<std::time::Instant>,
) -> Option<Route> {
    let pieces = subdivide(&merge_motions(route.motions.clone()), step, step * limits.kappa_max);
    let poses = poses_along(route.start, &pieces);
    let n = pieces.len();
    let stands = |k: usize| stands_at(&pieces, k);
    let ramps = 2.0 * limits.kappa_max / limits.sharpness;
    let mut out: Vec<Motion> = Vec::new();
    let mut i = 0;
    while i < n {
        if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
            return None;
        }
        let (last_gear, last_kappa) = last_state(&out);
        // The cost of pieces[i..j] for every j, folded from i.
        let acc = costs_from(config, &pieces[i..], (last_gear, last_kappa));
        let mut next = None;
        for j in (i + 1..=n).rev() {
            let allowed = acc[j - i].0 * (1.0 + CC_DETOUR) + ramps;
            // The obstacle-free lower bound first: a word cannot beat it, and it costs a
            // closed form where a CC word costs a Gauss–Newton solve.
            if lower_bound(config, poses[i], poses[j], limits.kappa_max) > allowed {
                continue;
            }
            let words: Vec<(Real, Vec<Motion>)> =
                super::cc::candidates(config, poses[i], poses[j], limits, true, (stands(i), stands(j)))
                    .into_iter()
                    .map(|c| (cost_then(config, &c, None, last_gear, last_kappa), c))
                    .filter(|(c, _)| *c <= allowed)
                    .collect();
            if let Some(word) = cheapest_clear(sweeper, poses[i], words) {
                next = Some((j, word));
                break;
            }
        }
        let (j, word) = next?;
        out.extend(word);
        i = j;
    }
    Some(Route { start: route.start, motions: merge_motions(out) })
}

/// The poses where `pieces`, driven one after another from `start`, begin and end.
fn poses_along(start: super::Pose2, pieces: &[Motion]) -> Vec<super::Pose2> {
    let mut poses = Vec::with_capacity(pieces.len() + 1);
    let mut at = start;
    poses.push(at);
    for m in pieces {
        at = m.end(at);
        poses.push(at);
    }
    poses
}

/// Whether the robot stands at pose `k` of `pieces` (the route's ends, a change of gear, a
/// spin), where any curvature will do.
fn stands_at(pieces: &[Motion], k: usize) -> bool {
    k == 0 || k == pieces.len() || pieces[k - 1].gear() != pieces[k].gear()
}

/// The cost of `pieces[..k]` for every k, driven after `state` (gear and curvature), folded
/// in driving order (the same sums, in the same order, as costing each stretch on its own),
/// with the state after each: one pass per start instead of one per stretch.
fn costs_from(
    config: &SearchConfig,
    pieces: &[Motion],
    mut state: (Option<Gear>, Real),
) -> Vec<(Real, (Option<Gear>, Real))> {
    let mut acc = Vec::with_capacity(pieces.len() + 1);
    let mut total = 0.0;
    acc.push((total, state));
    for m in pieces {
        total += motion_cost(config, m, state.0, state.1);
        if let Motion::Drive { arc, gear } = m {
            state = (Some(*gear), arc.kappa_end());
        }
        acc.push((total, state));
    }
    acc
}

/// The cheapest of `candidates` (cost, motions from `from`) whose sweep is clear, among the
/// [`CANDIDATES_PER_PAIR`] cheapest; the coarse overlap test refuses one through a wall first.
/// A stable sort on cost: ties keep the candidates' fixed order, so the choice is deterministic.
fn cheapest_clear(
    sweeper: &Sweeper,
    from: super::Pose2,
    mut candidates: Vec<(Real, Vec<Motion>)>,
) -> Option<Vec<Motion>> {
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    candidates
        .into_iter()
        .take(CANDIDATES_PER_PAIR)
        .map(|(_, c)| c)
        .find(|c| !sweeper.surely_blocked(from, c, 0.1) && sweeper.motions_are_free(from, c))
}

/// The gear and steering curvature of the last driven piece of `motions` (what the cost of the
/// next piece depends on).
fn last_state(motions: &[Motion]) -> (Option<Gear>, Real) {
    motions
        .iter()
        .rev()
        .find_map(|m| match m {
            Motion::Drive { arc, gear } => Some((Some(*gear), arc.kappa_end())),
            Motion::Spin { .. } => None,
        })
        .unwrap_or((None, 0.0))
}

/// Curvature where a motion starts, 1/m (0 for a spin).
fn start_kappa(m: &Motion) -> Real {
    match m {
        Motion::Drive { arc, .. } => arc.kappa,
        Motion::Spin { .. } => 0.0,
    }
}

/// Curvature where a motion ends, 1/m (0 for a spin).
fn end_kappa(m: &Motion) -> Real {
    match m {
        Motion::Drive { arc, .. } => arc.kappa_end(),
        Motion::Spin { .. } => 0.0,
    }
}

/// A length no path from `from` to `to` within the robot's motions undercuts, m: the
/// straight line for a robot that turns on the spot, the Reeds–Shepp distance for one that
/// reverses, the Dubins distance otherwise.
fn lower_bound(config: &SearchConfig, from: super::Pose2, to: super::Pose2, kappa_max: Real) -> Real {
    if config.rotate_in_place {
        (to.x - from.x).hypot(to.y - from.y)
    } else if config.reverse {
        super::reeds_shepp::shortest_length(from, to, kappa_max)
    } else {
        super::dubins_length(from, to, kappa_max).unwrap_or(0.0)
    }
}
