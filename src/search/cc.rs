//! Continuous-curvature (CC) paths: turns whose curvature ramps from 0 to at most κ_max and
//! back at a sharpness of at most σ_max (1/m²), in the manner of Fraichard and Scheuer's
//! CC-Steer and hbanzhaf's `steering_functions` (CC-Dubins, CC-Reeds–Shepp).
//!
//! A *CC turn* of deflection δ (rad) steering one way is a clothoid from κ = 0 up to the peak,
//! a circular arc at the peak, and a clothoid back to 0, all at |dκ/ds| = σ_max. When δ is at
//! least κ_max²/σ_max the peak is κ_max and the arc takes the rest of the deflection; below it
//! the turn is *elementary*: two clothoids meeting at the peak √(δ·σ_max) < κ_max. Either way
//! the turn starts and ends at κ = 0, so turns and straights join with continuous curvature
//! within each run of one gear, and the curvature bound and the sharpness bound hold on every
//! piece by construction (the certifier still proves them, piece by piece). Where the robot
//! stands (the start, the goal, a cusp) it may turn its wheels at rest, so a turn there starts
//! (or ends) at its peak instead of ramping, as in HC-Reeds–Shepp paths.
//!
//! A *CC word* is a sequence of turns and straights (each in a gear) from a Dubins or
//! Reeds–Shepp word: its unknowns are the turns' deflections and the straights' lengths. They
//! start at the arc word's values and are corrected by damped Gauss–Newton steps until the
//! word ends on the goal pose (to 1e-9 of the turning radius and 1e-9 rad), as
//! `steering_functions` does in closed form for its CC-Dubins families. Where the corrections
//! do not converge, or need a negative length, the word is dropped: a CC word is only ever
//! returned when it reaches its goal.

use super::analytic::{miss, solve};
use super::arc::{Arc, Gear, Motion, Pose2};
use super::SearchConfig;
use crate::geometry::Real;

/// Continuous-curvature settings: the curvature limit (1/m) and the sharpness limit (1/m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CcLimits {
    /// κ_max, 1/m.
    pub kappa_max: Real,
    /// σ_max, 1/m².
    pub sharpness: Real,
}

impl CcLimits {
    /// The deflection (rad) of the smallest turn that reaches κ_max: two clothoids of
    /// κ_max/σ_max m each, κ_max²/σ_max rad between them.
    pub fn full_turn_deflection(&self) -> Real {
        self.kappa_max * self.kappa_max / self.sharpness
    }
}

/// One element of a CC word.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Element {
    /// A CC turn steering left (`steer` +1) or right (−1) in `gear`; its value is its
    /// deflection, rad ≥ 0. A turn that starts where the robot stands (`ramp_in` false: the
    /// start, or after a cusp) begins at its peak curvature, since the wheels may be turned at
    /// rest; one that ends where it stops (`ramp_out` false) ends at its peak.
    Turn { steer: Real, gear: Gear, ramp_in: bool, ramp_out: bool },
    /// A straight in `gear`; its value is its length, m ≥ 0.
    Straight { gear: Gear },
}

/// The pieces of a CC turn of deflection `delta` (rad ≥ 0) steering `steer` (±1), in the
/// steering-curvature convention of [`Motion::Drive`]: ramp up, arc (when δ reaches the full
/// turn), ramp down. Empty for δ = 0.
pub fn cc_turn(steer: Real, delta: Real, limits: &CcLimits) -> Vec<Arc> {
    turn_pieces(steer, delta, true, true, limits)
}

/// The pieces of a turn of deflection `delta` (rad ≥ 0) steering `steer` (±1), with or
/// without its ramp in and its ramp out: each ramp turns the heading by peak²/(2σ), and the
/// arc at the peak (κ_max, once the ramps alone no longer reach `delta`) does the rest.
fn turn_pieces(steer: Real, delta: Real, ramp_in: bool, ramp_out: bool, limits: &CcLimits) -> Vec<Arc> {
    let sigma = limits.sharpness;
    if !(delta > 0.0) {
        return Vec::new();
    }
    let ramps = ramp_in as u8 + ramp_out as u8;
    let (peak, arc) = if ramps == 0 {
        (limits.kappa_max, delta / limits.kappa_max)
    } else {
        let per_ramp = limits.full_turn_deflection() / 2.0;
        let full = per_ramp * ramps as Real;
        if delta >= full {
            (limits.kappa_max, (delta - full) / limits.kappa_max)
        } else {
            ((2.0 * delta * sigma / ramps as Real).sqrt(), 0.0)
        }
    };
    let ramp = peak / sigma;
    let mut out = Vec::with_capacity(3);
    if ramp_in {
        out.push(Arc::clothoid(0.0, steer * sigma, ramp));
    }
    if arc > 0.0 {
        out.push(Arc::new(steer * peak, arc));
    }
    if ramp_out {
        out.push(Arc::clothoid(steer * peak, -steer * sigma, ramp));
    }
    out
}

/// The length of a CC turn of deflection `delta` (rad ≥ 0), m.
pub fn cc_turn_length(delta: Real, limits: &CcLimits) -> Real {
    cc_turn(1.0, delta, limits).iter().map(|a| a.length).sum()
}

/// The motions of a CC word with its values.
pub(super) fn expand(elements: &[Element], values: &[Real], limits: &CcLimits) -> Vec<Motion> {
    let mut out = Vec::with_capacity(elements.len() * 3);
    for (e, &v) in elements.iter().zip(values) {
        match *e {
            Element::Turn { steer, gear, ramp_in, ramp_out } => out.extend(
                turn_pieces(steer, v, ramp_in, ramp_out, limits).into_iter().map(|arc| Motion::Drive { arc, gear }),
            ),
            Element::Straight { gear } if v > 0.0 => out.push(Motion::Drive { arc: Arc::new(0.0, v), gear }),
            Element::Straight { .. } => {}
        }
    }
    out
}

/// An arc word (constant-curvature pieces: a Dubins or Reeds–Shepp word) as a CC word and its
/// starting values: each arc a turn of the same deflection and steering, each line a straight.
/// A turn ramps in and out except where the robot stands: at a cusp, and at the word's start
/// or end when `rest_at_start` or `rest_at_end` says it stands there. `None` when the word
/// holds a spin, or a clothoid already.
pub(super) fn word_of(motions: &[Motion], rest_at_start: bool, rest_at_end: bool) -> Option<(Vec<Element>, Vec<Real>)> {
    let mut elements = Vec::with_capacity(motions.len());
    let mut values = Vec::with_capacity(motions.len());
    let gear_at = |k: usize| match motions.get(k) {
        Some(Motion::Drive { gear, .. }) => Some(*gear),
        _ => None,
    };
    for (k, m) in motions.iter().enumerate() {
        let Motion::Drive { arc, gear } = *m else { return None };
        if arc.sharpness != 0.0 {
            return None;
        }
        if arc.kappa == 0.0 {
            elements.push(Element::Straight { gear });
            values.push(arc.length);
        } else {
            let ramp_in = if k == 0 { !rest_at_start } else { gear_at(k - 1) == Some(gear) };
            let ramp_out = if k + 1 == motions.len() { !rest_at_end } else { gear_at(k + 1) == Some(gear) };
            elements.push(Element::Turn { steer: arc.kappa.signum(), gear, ramp_in, ramp_out });
            values.push(arc.kappa.abs() * arc.length);
        }
    }
    Some((elements, values))
}

/// Most Gauss–Newton iterations per word; a word still off its goal after them is dropped
/// (near a solution the steps shrink the miss by orders of magnitude each, so the cap only
/// ends hopeless starts).
const ITERATIONS: usize = 40;

/// The CC word `elements` from `from` to `to` (its heading too when `fix_heading`), starting
/// from `values`: the motions when the corrected word ends on `to` (within 1e-9 of the
/// turning radius, and 1e-9 rad), else `None`.
///
/// Each step solves for the smallest change of the values that cancels the miss to first
/// order (the minimum-norm step when there are more values than constraints, least squares
/// otherwise), with a finite-difference Jacobian; values are clamped at 0 and a step is halved
/// until the miss shrinks.
pub(super) fn solve_word(
    from: Pose2,
    to: Pose2,
    elements: &[Element],
    mut values: Vec<Real>,
    fix_heading: bool,
    limits: &CcLimits,
) -> Option<Vec<Motion>> {
    let rho = 1.0 / limits.kappa_max;
    let (reach, turn) = (1e-9 * rho, 1e-9);
    let residual = |v: &[Real]| -> [Real; 3] {
        let r = miss(from, to, &expand(elements, v, limits), fix_heading);
        // Position scaled by the turning radius, so the three rows weigh alike.
        [r[0] / rho, r[1] / rho, r[2]]
    };
    let norm = |r: &[Real; 3]| r[0].hypot(r[1]).max(r[2].abs());
    let rows = if fix_heading { 3 } else { 2 };
    let n = values.len();
    let mut r = residual(&values);
    for _ in 0..ITERATIONS {
        if r[0].hypot(r[1]) * rho <= reach && r[2].abs() <= turn {
            return Some(expand(elements, &values, limits));
        }
        // Jacobian by forward differences, scaled like the residual.
        let mut jac = vec![[0.0; 3]; n];
        for k in 0..n {
            let h = 1e-7
                * values[k].abs().max(match elements[k] {
                    Element::Turn { .. } => 1.0,
                    Element::Straight { .. } => rho,
                });
            let mut probe = values.clone();
            probe[k] += h;
            let rk = residual(&probe);
            for row in 0..3 {
                jac[k][row] = (rk[row] - r[row]) / h;
            }
        }
        let step: Vec<Real> = if n >= rows {
            // Minimum norm: Δ = Jᵀ (J Jᵀ + λI)⁻¹ (−r).
            let mut a = vec![vec![0.0; rows + 1]; rows];
            for i in 0..rows {
                for j in 0..rows {
                    a[i][j] = (0..n).map(|k| jac[k][i] * jac[k][j]).sum::<Real>() + if i == j { 1e-12 } else { 0.0 };
                }
                a[i][rows] = -r[i];
            }
            let y = solve(a)?;
            (0..n).map(|k| (0..rows).map(|i| jac[k][i] * y[i]).sum()).collect()
        } else {
            let mut a = vec![vec![0.0; n + 1]; n];
            for i in 0..n {
                for j in 0..n {
                    a[i][j] =
                        (0..rows).map(|row| jac[i][row] * jac[j][row]).sum::<Real>() + if i == j { 1e-12 } else { 0.0 };
                }
                a[i][n] = -(0..rows).map(|row| jac[i][row] * r[row]).sum::<Real>();
            }
            solve(a)?
        };
        let mut scale = 1.0;
        let mut taken = false;
        for _ in 0..12 {
            let next: Vec<Real> = values.iter().zip(&step).map(|(v, d)| (v + scale * d).max(0.0)).collect();
            let next_r = residual(&next);
            if norm(&next_r) < norm(&r) {
                (values, r) = (next, next_r);
                taken = true;
                break;
            }
            scale *= 0.5;
        }
        if !taken {
            return None;
        }
    }
    None
}

/// Total driven length of `motions`, m.
pub(super) fn driven(motions: &[Motion]) -> Real {
    motions.iter().map(Motion::driven).sum()
}

/// The clothoid that brings the curvature from `kappa` (1/m) back to 0 at the full sharpness,
/// driven in `gear`; `None` when `kappa` is already 0.
pub(super) fn ramp_to_zero(kappa: Real, gear: Gear, limits: &CcLimits) -> Option<Motion> {
    (kappa != 0.0).then(|| Motion::Drive {
        arc: Arc::clothoid(kappa, -kappa.signum() * limits.sharpness, kappa.abs() / limits.sharpness),
        gear,
    })
}

/// The CC paths from `from` to `to` (its heading too when `fix_heading`) the robot can
/// drive, unordered: the CC version of each Dubins word, and with [`SearchConfig::reverse`]
/// of the cheapest Reeds–Shepp words (curvature 0 at their cusps), and with
/// [`SearchConfig::rotate_in_place`] spin–straight–spin (a line between turns on the spot, so
/// continuous too). Each reaches `to` ([`solve_word`]).
///
/// Words are solved in order of their arc length, and a word is skipped once the arc length
/// alone exceeds the best CC path by more than two full ramps: a CC word is longer than its arc
/// word by at most about that, so those rarely win, and each solve costs tens of microseconds.
pub(super) fn candidates(
    config: &SearchConfig,
    from: Pose2,
    to: Pose2,
    limits: &CcLimits,
    fix_heading: bool,
    rest: (bool, bool),
) -> Vec<Vec<Motion>> {
    let mut words: Vec<(Real, Vec<Motion>)> =
        dubins_words(from, to, limits.kappa_max).into_iter().map(|w| (driven(&w), w)).collect();
    if config.reverse {
        words.extend(super::reeds_shepp::words(from, to, limits.kappa_max).into_iter().map(|w| (driven(&w), w)));
    }
    // A stable sort: ties keep the order above (Dubins first), so the result is deterministic.
    words.sort_by(|a, b| a.0.total_cmp(&b.0));
    let slack = 2.0 * limits.kappa_max / limits.sharpness;
    let mut best = Real::INFINITY;
    let mut out = Vec::new();
    for (arc_length, word) in words.into_iter().take(MAX_WORDS) {
        if arc_length > best + slack {
            break;
        }
        let Some((elements, values)) = word_of(&word, rest.0, rest.1) else { continue };
        if let Some(cc) = solve_word(from, to, &elements, values, fix_heading, limits) {
            best = best.min(driven(&cc));
            out.push(cc);
        }
    }
    if config.rotate_in_place {
        out.push(super::analytic::spin_straight_spin(from, to, fix_heading));
    }
    out
}

/// Most arc words solved as CC words per call of [`candidates`].
const MAX_WORDS: usize = 4;

/// Every Dubins word from `from` to `to` at curvature `kappa_max` that the closed forms give,
/// with all three pieces (a zero-length piece stays: it is an unknown of the CC word).
fn dubins_words(from: Pose2, to: Pose2, kappa_max: Real) -> Vec<Vec<Motion>> {
    use dubins_paths::f64::{Intermediate, PosRot};
    use dubins_paths::{PathType, SegmentType};
    let rho = 1.0 / kappa_max;
    let (q0, q1) = (PosRot::from_floats(from.x, from.y, from.theta), PosRot::from_floats(to.x, to.y, to.theta));
    let shared = Intermediate::new(q0, q1, rho);
    PathType::ALL
        .iter()
        .filter_map(|&word| {
            let param = shared.word(word).ok()?;
            let types = word.to_segment_types();
            Some(
                (0..3)
                    .map(|i| {
                        // Turns within 1e-6 rad of a full circle are the closed form's rounding of 0.
                        let p = if types[i] != SegmentType::S && (param[i] - std::f64::consts::TAU).abs() < 1e-6 {
                            0.0
                        } else {
                            param[i]
                        };
                        let kappa = match types[i] {
                            SegmentType::L => kappa_max,
                            SegmentType::R => -kappa_max,
                            SegmentType::S => 0.0,
                        };
                        Motion::Drive { arc: Arc::new(kappa, p * rho), gear: Gear::Forward }
                    })
                    .collect(),
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The end pose of a curvature profile by the composite midpoint rule on 200,000 steps
    /// (the heading is integrated exactly): an independent check of the clothoid quadrature.
    fn integrate(from: Pose2, pieces: &[Arc]) -> Pose2 {
        let mut p = from;
        for a in pieces {
            let n = 200_000;
            let h = a.length / n as Real;
            for i in 0..n {
                let s = (i as Real + 0.5) * h;
                let theta = p.theta + a.kappa * s + 0.5 * a.sharpness * s * s;
                p.x += h * theta.cos();
                p.y += h * theta.sin();
            }
            p.theta += a.kappa * a.length + 0.5 * a.sharpness * a.length * a.length;
        }
        p
    }

    fn advance_all(from: Pose2, pieces: &[Arc]) -> Pose2 {
        pieces.iter().fold(from, |p, a| a.advance(p, a.length))
    }

    #[test]
    fn cc_turn_end_poses_match_numerical_integration() {
        let limits = CcLimits { kappa_max: 0.4, sharpness: 0.4 };
        let from = Pose2::new(1.0, -2.0, 0.3);
        // Elementary (δ below κ²/σ = 0.4 rad), exactly full, and with an arc; both ways.
        for (steer, delta) in [(1.0, 0.1), (-1.0, 0.4), (1.0, 2.5), (-1.0, std::f64::consts::PI)] {
            let turn = cc_turn(steer, delta, &limits);
            let got = advance_all(from, &turn);
            let want = integrate(from, &turn);
            assert!((got.x - want.x).abs() < 1e-9 && (got.y - want.y).abs() < 1e-9, "{delta}: {got:?} {want:?}");
            assert!((got.theta - from.theta - steer * delta).abs() < 1e-12, "{delta}: {got:?}");
            // Curvature is continuous, starts and ends at 0, and stays within the limits.
            let path = crate::search::ArcPath { start: from, pieces: turn.clone() };
            assert!(path.curvature_continuous(1e-12), "{turn:?}");
            assert!(path.max_curvature() <= 0.4 + 1e-12 && path.max_sharpness() <= 0.4 + 1e-12);
            assert_eq!(turn[0].kappa, 0.0);
            assert!(turn.last().unwrap().kappa_end().abs() < 1e-12);
        }
    }

    #[test]
    fn a_reference_clothoid_ends_at_the_fresnel_integrals() {
        // The unit clothoid κ(s) = s from (0, 0, 0): its end at s = √π·t is
        // √π·(C(t), S(t)) with C(1) = 0.779893400376823, S(1) = 0.438259147390355
        // (Abramowitz and Stegun, table 7.7, in the normalisation C(t) = ∫₀ᵗ cos(πu²/2) du).
        let t: Real = 1.0;
        let s = std::f64::consts::PI.sqrt() * t;
        let p = Arc::clothoid(0.0, 1.0, s).advance(Pose2::new(0.0, 0.0, 0.0), s);
        let scale = std::f64::consts::PI.sqrt();
        assert!((p.x - scale * 0.779_893_400_376_823).abs() < 1e-14, "{p:?}");
        assert!((p.y - scale * 0.438_259_147_390_355).abs() < 1e-14, "{p:?}");
        // Driven backwards the body retraces it with the heading turned the other way.
        let back = Arc::clothoid(0.0, 1.0, s).advance(Pose2::new(0.0, 0.0, 0.0), -s);
        assert!((back.x + p.x).abs() < 1e-14 && (back.y - p.y).abs() < 1e-14 && (back.theta + p.theta).abs() < 1e-14);
    }

    #[test]
    fn a_cc_dubins_word_reaches_its_goal_and_is_longer_than_the_arcs() {
        let limits = CcLimits { kappa_max: 0.4, sharpness: 0.4 };
        let from = Pose2::new(0.0, 0.0, 0.0);
        let to = Pose2::new(10.0, 6.0, std::f64::consts::FRAC_PI_2);
        // L S L from the arc word's values.
        let arcs = [
            Motion::Drive { arc: Arc::new(0.4, 1.0), gear: Gear::Forward },
            Motion::Drive { arc: Arc::new(0.0, 6.0), gear: Gear::Forward },
            Motion::Drive { arc: Arc::new(0.4, 1.0), gear: Gear::Forward },
        ];
        let (elements, values) = word_of(&arcs, false, false).unwrap();
        let cc = solve_word(from, to, &elements, values, true, &limits).expect("converges");
        let r = miss(from, to, &cc, true);
        assert!(r[0].hypot(r[1]) < 1e-8 && r[2].abs() < 1e-9, "{r:?}");
        let dubins = crate::search::dubins_length(from, to, 0.4).unwrap();
        assert!(driven(&cc) > dubins, "{} vs {dubins}", driven(&cc));
    }
}
