//! Analytic paths to a goal pose: the shortest Dubins path, the Reeds–Shepp words, and
//! spin–straight–spin, with the repairs the crates' closed forms need (no spurious full loops,
//! ends polished onto the goal). The search tries them as *analytic expansions* from its nodes,
//! and the route shortcut tries them between poses of a found route.

use super::arc::{Arc, Gear, Motion, Pose2};
use super::reeds_shepp;
use super::sweep::Sweeper;
use super::{angle_between, motions_cost, SearchConfig};
use crate::geometry::Real;
use dubins_paths::f64::{DubinsPath, Intermediate, PosRot};
use dubins_paths::SegmentType;
use std::f64::consts::TAU;

/// Length of the shortest forward path of curvature at most `kappa_max` (1/m) from `from` to
/// `to` with no obstacles (the Dubins distance), m; `None` where the Dubins solver fails.
///
/// No path between these poses within the curvature limit is shorter, so a route already
/// within a fraction of it has nothing left for a smoothing step to gain.
///
/// ```
/// use slimepath::search::{dubins_length, Pose2};
/// // A quarter circle of radius 2 m is the shortest way to turn left by 90° onto (2, 2).
/// let d = dubins_length(Pose2::new(0.0, 0.0, 0.0), Pose2::new(2.0, 2.0, std::f64::consts::FRAC_PI_2), 0.5).unwrap();
/// assert!((d - std::f64::consts::PI).abs() < 1e-6, "{d}");
/// ```
pub fn dubins_length(from: Pose2, to: Pose2, kappa_max: Real) -> Option<Real> {
    dubins(from, to, 1.0 / kappa_max).map(|p| p.length())
}

/// Turns (rad) this close to a full circle are rounding, not loops (see [`dubins`]): the crate's
/// turning angles are accurate to about 1e-8 rad; leaving one out moves the end by at most
/// this times the turning radius.
const LOOP_TOLERANCE: Real = 1e-6;

/// The shortest Dubins path from `from` to `to` at turning radius `rho` (m).
///
/// `dubins_paths` 3.3 wraps each segment's turning angle into [0, 2π) with `%`, so a turn that
/// should be 0 but comes out slightly negative becomes a full loop: for a quarter circle of
/// radius 2 m its LSL word fails and its shortest answer is RSL with a first turn of
/// 2π − 1.3e-8 rad, 15.7 m instead of π m. A full turn returns to the same pose, so a turn within
/// [`LOOP_TOLERANCE`] of 2π is taken as the 0 it is, and the shortest word is chosen again.
pub(super) fn dubins(from: Pose2, to: Pose2, rho: Real) -> Option<DubinsPath> {
    use dubins_paths::PathType;
    let (q0, q1) = (PosRot::from_floats(from.x, from.y, from.theta), PosRot::from_floats(to.x, to.y, to.theta));
    let unloop = |mut path: DubinsPath| {
        let types = path.path_type.to_segment_types();
        for (p, kind) in path.param.iter_mut().zip(types) {
            // Only turns wrap; a straight's parameter is its length over ρ, any size.
            if kind != SegmentType::S && (*p - TAU).abs() < LOOP_TOLERANCE {
                *p = 0.0;
            }
        }
        path
    };
    // The quantities every word shares are computed once (`DubinsPath::new` would redo them
    // for each of the six words): the same numbers, a sixth of the trigonometry. The heuristic
    // calls this for every successor the search generates.
    let shared = Intermediate::new(q0, q1, rho);
    PathType::ALL
        .iter()
        .filter_map(|&word| {
            shared.word(word).ok().map(|param| unloop(DubinsPath { qi: q0, rho, param, path_type: word }))
        })
        .min_by(|a, b| a.length().total_cmp(&b.length()))
}

/// The pieces of a Dubins path, zero-length pieces dropped.
pub(super) fn dubins_arcs(path: &DubinsPath, kappa_max: Real) -> Vec<Arc> {
    let types = path.path_type.to_segment_types();
    (0..3)
        .filter_map(|i| {
            let length = path.segment_length(i);
            let kappa = match types[i] {
                SegmentType::L => kappa_max,
                SegmentType::R => -kappa_max,
                SegmentType::S => 0.0,
            };
            (length > 1e-12).then_some(Arc::new(kappa, length))
        })
        .collect()
}

/// Most analytic candidates checked for collision per attempt: the cheapest ones by
/// [`motions_cost`]. Each check sweeps the footprint along a whole path to the goal.
const ANALYTIC_CANDIDATES: usize = 6;

/// The cheapest collision-free analytic path from `from` to the goal, if one of the cheapest
/// candidates is clear: Dubins paths, and with [`SearchConfig::reverse`] every Reeds–Shepp
/// word, and with [`SearchConfig::rotate_in_place`] spin, straight, spin. With a free goal
/// heading, the headings tried are the chord's and ±30° from it.
#[allow(clippy::too_many_arguments)]
pub(super) fn analytic_expansion(
    sweeper: &Sweeper,
    config: &SearchConfig,
    from: Pose2,
    goal: Pose2,
    goal_heading: Option<Real>,
    kappa_max: Real,
    last_gear: Option<Gear>,
    last_kappa: Real,
    at_rest: bool,
) -> Option<Vec<Motion>> {
    let chord = (goal.y - from.y).atan2(goal.x - from.x);
    let headings: Vec<Real> = match goal_heading {
        Some(th) => vec![th],
        None => vec![chord, chord + std::f64::consts::FRAC_PI_6, chord - std::f64::consts::FRAC_PI_6],
    };
    let mut candidates: Vec<Vec<Motion>> = Vec::new();
    for &th in &headings {
        let to = Pose2 { theta: th, ..goal };
        candidates.extend(analytic_candidates(config, from, to, kappa_max, goal_heading.is_some(), at_rest));
    }
    // A forward-only robot takes the shortest Dubins path that is clear (as Smac does); with
    // more ways to move, the penalised cost decides, so that reversing must pay for itself.
    let forward_only = !config.reverse && !config.rotate_in_place;
    let mut costed: Vec<(Real, Vec<Motion>)> = candidates
        .into_iter()
        .map(|m| {
            let cost = if forward_only {
                m.iter().map(Motion::driven).sum()
            } else {
                motions_cost(config, &m, last_gear, last_kappa)
            };
            (cost, m)
        })
        .collect();
    // A stable sort keeps the order above (Dubins first) among equal costs: deterministic.
    costed.sort_by(|a, b| a.0.total_cmp(&b.0));
    // The coarse-to-fine overlap test first: a candidate through a wall is refused after a few
    // exact tests instead of a sweep that creeps up to the wall (it never changes an answer).
    // An exhausted search for a car whose goal needs reversing (`perpendicular-parking-1-car`)
    // spent half its time sweeping such candidates.
    costed
        .into_iter()
        .take(ANALYTIC_CANDIDATES)
        .map(|(_, m)| m)
        .find(|motions| !sweeper.surely_blocked(from, motions, 0.1) && sweeper.motions_are_free(from, motions))
}

/// The analytic paths from `from` to `to` the robot can drive, unordered: the shortest Dubins
/// path, and every Reeds–Shepp word with [`SearchConfig::reverse`], and spin–straight–spin
/// (ending at `to`'s heading when `fix_heading`) with [`SearchConfig::rotate_in_place`].
/// Each is polished onto `to` ([`polish`]); one that still misses is left out.
///
/// With [`SearchConfig::max_sharpness`] they are the CC words instead ([`super::cc`]), which
/// end where the robot stops (the goal) and start at rest when `at_rest` (the start).
pub(super) fn analytic_candidates(
    config: &SearchConfig,
    from: Pose2,
    to: Pose2,
    kappa_max: Real,
    fix_heading: bool,
    at_rest: bool,
) -> Vec<Vec<Motion>> {
    if let Some(sharpness) = config.max_sharpness {
        // Solved onto `to` already; a length polish would break their continuity.
        let limits = super::cc::CcLimits { kappa_max, sharpness };
        return super::cc::candidates(config, from, to, &limits, fix_heading, (at_rest, true));
    }
    raw_candidates(config, from, to, kappa_max, fix_heading)
        .into_iter()
        .filter_map(|c| polished(from, to, c, kappa_max, fix_heading))
        .collect()
}

/// [`analytic_candidates`] before polishing: the closed forms' own lengths, which miss `to`
/// by rounding (about 1e-8 m at worst).
pub(super) fn raw_candidates(
    config: &SearchConfig,
    from: Pose2,
    to: Pose2,
    kappa_max: Real,
    fix_heading: bool,
) -> Vec<Vec<Motion>> {
    let mut candidates: Vec<Vec<Motion>> = Vec::new();
    if let Some(d) = dubins(from, to, 1.0 / kappa_max) {
        let arcs = dubins_arcs(&d, kappa_max);
        candidates.push(arcs.into_iter().map(|arc| Motion::Drive { arc, gear: Gear::Forward }).collect());
    }
    if config.reverse {
        candidates.extend(reeds_shepp::words(from, to, kappa_max));
    }
    if config.rotate_in_place {
        candidates.push(spin_straight_spin(from, to, fix_heading));
    }
    candidates
}

/// A raw candidate ([`raw_candidates`]) polished onto `to` ([`polish`]), or `None` when it
/// still misses (a closed form gone wrong), so a route never claims to reach a goal it does
/// not: by more than 1e-9 of the turning radius, or 1e-9 rad.
pub(super) fn polished(
    from: Pose2,
    to: Pose2,
    candidate: Vec<Motion>,
    kappa_max: Real,
    fix_heading: bool,
) -> Option<Vec<Motion>> {
    let (reach, turn) = (1e-9 / kappa_max, 1e-9);
    let (c, r) = polish(from, to, candidate, fix_heading);
    (r[0].hypot(r[1]) <= reach && r[2].abs() <= turn).then_some(c)
}

/// The end pose's miss of `to`: position (m) and, when `fix_heading`, heading (rad).
pub(super) fn miss(from: Pose2, to: Pose2, motions: &[Motion], fix_heading: bool) -> [Real; 3] {
    let end = motions.iter().fold(from, |p, m| m.end(p));
    let turn = if fix_heading { angle_between(to.theta, end.theta) } else { 0.0 };
    [end.x - to.x, end.y - to.y, turn]
}

/// `motions` with their driven lengths corrected by a few Gauss–Newton steps so that they end
/// on `to` to rounding. The closed forms behind Dubins and Reeds–Shepp words lose about 1e-8 in
/// degenerate cases (a turn of zero length, a straight of 2.5e-8 m), which leaves a route's end
/// 2e-8 m off the goal it claims to reach. The Jacobian is exact: lengthening piece k by δ moves
/// the end by δ along piece k's end tangent and turns everything after it about that point.
/// Each step solves the damped normal equations over the driven lengths and clamps them at 0;
/// a step that does not reduce the miss is not taken. Returns the motions and their final miss
/// ([`miss`]: x, y in m, heading in rad).
pub(super) fn polish(from: Pose2, to: Pose2, motions: Vec<Motion>, fix_heading: bool) -> (Vec<Motion>, [Real; 3]) {
    let norm = |r: [Real; 3]| r[0].hypot(r[1]).max(r[2].abs());
    let mut best = motions;
    let mut r = miss(from, to, &best, fix_heading);
    for _ in 0..6 {
        if norm(r) < 1e-14 {
            break;
        }
        let end = best.iter().fold(from, |p, m| m.end(p));
        // Jacobian columns, one per driven piece.
        let mut columns: Vec<(usize, [Real; 3])> = Vec::new();
        let mut at = from;
        for (k, m) in best.iter().enumerate() {
            at = m.end(at);
            if let Motion::Drive { arc, gear } = m {
                let (g, omega) = (gear.sign(), gear.sign() * arc.kappa);
                let h = if fix_heading { omega } else { 0.0 };
                columns.push((
                    k,
                    [g * at.theta.cos() - omega * (end.y - at.y), g * at.theta.sin() + omega * (end.x - at.x), h],
                ));
            }
        }
        // (JᵀJ + λI) δ = −Jᵀ r, λ tiny: the least-squares step, defined even where a piece
        // cannot move the end.
        let n = columns.len();
        let mut a = vec![vec![0.0; n + 1]; n];
        for (i, (_, ci)) in columns.iter().enumerate() {
            for (j, (_, cj)) in columns.iter().enumerate() {
                a[i][j] = ci[0] * cj[0] + ci[1] * cj[1] + ci[2] * cj[2] + if i == j { 1e-12 } else { 0.0 };
            }
            a[i][n] = -(ci[0] * r[0] + ci[1] * r[1] + ci[2] * r[2]);
        }
        let Some(step) = solve(a) else { break };
        let mut next = best.clone();
        for ((k, _), d) in columns.iter().zip(step) {
            if let Motion::Drive { arc, .. } = &mut next[*k] {
                arc.length = (arc.length + d).max(0.0);
            }
        }
        let next_r = miss(from, to, &next, fix_heading);
        if norm(next_r) >= norm(r) {
            break;
        }
        (best, r) = (next, next_r);
    }
    (best, r)
}

/// Solves the augmented system `a` (n rows of n coefficients and the right-hand side) by
/// Gaussian elimination with partial pivoting; `None` when a pivot vanishes.
pub(super) fn solve(mut a: Vec<Vec<Real>>) -> Option<Vec<Real>> {
    let n = a.len();
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        for row in col + 1..n {
            let f = a[row][col] / a[col][col];
            for k in col..=n {
                a[row][k] -= f * a[col][k];
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: Real = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (a[row][n] - tail) / a[row][row];
    }
    Some(x)
}

/// Turn on the spot to face the goal, drive straight to it, and (when its heading is fixed)
/// turn to the goal heading: what a differential drive does with no curvature to respect.
pub(super) fn spin_straight_spin(from: Pose2, to: Pose2, fix_heading: bool) -> Vec<Motion> {
    let (dx, dy) = (to.x - from.x, to.y - from.y);
    let dist = dx.hypot(dy);
    let mut out = Vec::new();
    let mut heading = from.theta;
    if dist > 1e-12 {
        let face = dy.atan2(dx);
        let turn = angle_between(heading, face);
        if turn != 0.0 {
            out.push(Motion::Spin { angle: turn });
        }
        heading = face;
        out.push(Motion::Drive { arc: Arc::new(0.0, dist), gear: Gear::Forward });
    }
    if fix_heading {
        let turn = angle_between(heading, to.theta);
        if turn != 0.0 {
            out.push(Motion::Spin { angle: turn });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::search::SearchConfig;

    #[test]
    fn a_degenerate_dubins_word_is_no_loop_and_polishing_lands_on_the_goal() {
        // A quarter circle of radius 2 m: the crate's own answer loops once (15.7 m) and misses
        // the goal by about 2e-8 m; unlooped and polished it is the quarter circle, ending on
        // the goal to rounding.
        let (from, to) = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(2.0, 2.0, std::f64::consts::FRAC_PI_2));
        let config = SearchConfig::default();
        let best = analytic_candidates(&config, from, to, 0.5, true, false).remove(0);
        let length: Real = best.iter().map(Motion::driven).sum();
        assert!((length - std::f64::consts::PI).abs() < 1e-9, "{best:?}");
        let r = miss(from, to, &best, true);
        assert!(r.iter().all(|v| v.abs() < 1e-12), "{r:?}");
        // Every Reeds–Shepp word lands too.
        let reversing = SearchConfig { reverse: true, ..SearchConfig::default() };
        for word in analytic_candidates(&reversing, from, Pose2::new(-1.0, 0.8, 0.3), 0.5, true, false) {
            let r = miss(from, Pose2::new(-1.0, 0.8, 0.3), &word, true);
            assert!(r.iter().all(|v| v.abs() < 1e-9), "{word:?}: {r:?}");
        }
    }
}
