//! Reeds–Shepp words (Reeds & Shepp 1990: shortest paths of a car that drives forward and
//! backward) as [`Motion`]s, from the `reeds_shepp` crate.
//!
//! The crate works at unit turning radius with headings in degrees; this module scales poses
//! by κ, converts each word's elements into pieces, and keeps a word only when driving its
//! pieces from the start really ends at the goal (within 1e-6 turning radii and 1e-6 rad).
//! That check makes any slip in the crate's 48 closed forms cost a candidate, never a wrong
//! path.

use super::arc::{Arc, Gear, Motion, Pose2};
use crate::geometry::Real;
use reeds_shepp_lib::{Gear as RsGear, PathElement, Pose, Steering};

/// Every Reeds–Shepp word from `from` to `to` for turning radius 1/`kappa` (m), as motions,
/// shortest first. Empty for non-finite input.
pub fn words(from: Pose2, to: Pose2, kappa: Real) -> Vec<Vec<Motion>> {
    let finite = [from.x, from.y, from.theta, to.x, to.y, to.theta, kappa].iter().all(|v| v.is_finite());
    if !finite || kappa <= 0.0 {
        return Vec::new();
    }
    let scaled = |p: Pose2| Pose { x: p.x * kappa, y: p.y * kappa, theta_degree: p.theta.to_degrees() };
    let mut out: Vec<(Real, Vec<Motion>)> = reeds_shepp_lib::get_all_paths(scaled(from), scaled(to))
        .iter()
        .map(|word| word.iter().map(|e| motion(e, kappa)).collect::<Vec<Motion>>())
        .filter(|motions| ends_at(from, motions, to, kappa))
        .map(|motions| (motions.iter().map(Motion::driven).sum(), motions))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out.dedup_by(|a, b| a.1 == b.1);
    out.into_iter().map(|(_, m)| m).collect()
}

/// The length of the shortest Reeds–Shepp word, m (∞ when none validates).
pub fn shortest_length(from: Pose2, to: Pose2, kappa: Real) -> Real {
    words(from, to, kappa).first().map_or(Real::INFINITY, |w| w.iter().map(Motion::driven).sum())
}

fn motion(e: &PathElement, kappa: Real) -> Motion {
    let k = match e.steering {
        Steering::Left => kappa,
        Steering::Right => -kappa,
        Steering::Straight => 0.0,
    };
    let gear = match e.gear {
        RsGear::Forward => Gear::Forward,
        RsGear::Backwards => Gear::Reverse,
    };
    // `param` is the turned angle (rad) on arcs and the distance in turning radii on straights:
    // either way, radii.
    Motion::Drive { arc: Arc::new(k, e.param.abs() / kappa), gear }
}

fn ends_at(from: Pose2, motions: &[Motion], to: Pose2, kappa: Real) -> bool {
    let end = motions.iter().fold(from, |p, m| m.end(p));
    let tol = 1e-6 / kappa;
    let turn = end.theta - to.theta;
    (end.x - to.x).hypot(end.y - to.y) <= tol && turn.sin().abs() <= 1e-6 && turn.cos() > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reversing_straight_back_is_one_reverse_piece() {
        let w = words(Pose2::new(0.0, 0.0, 0.0), Pose2::new(-3.0, 0.0, 0.0), 0.5);
        let best = &w[0];
        assert_eq!(best.len(), 1, "{best:?}");
        assert_eq!(best[0].gear(), Some(Gear::Reverse));
        assert!((best[0].driven() - 3.0).abs() < 1e-9);
    }

    #[test]
    fn every_kept_word_reaches_the_goal_and_the_shortest_beats_dubins() {
        // A parallel-parking offset: 0.8 m to the side, no room ahead. Reeds–Shepp words are
        // never longer than the forward-only Dubins path between the same poses.
        let mut rng = 12345u64;
        let mut next = || {
            rng = rng.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let from = Pose2::new(10.0 * next() - 5.0, 10.0 * next() - 5.0, 7.0 * next() - 3.5);
            let to = Pose2::new(10.0 * next() - 5.0, 10.0 * next() - 5.0, 7.0 * next() - 3.5);
            let kappa = 0.2 + next();
            let all = words(from, to, kappa);
            assert!(!all.is_empty(), "{from:?} {to:?} {kappa}");
            for w in &all {
                assert!(ends_at(from, w, to, kappa));
            }
            let rs: Real = all[0].iter().map(Motion::driven).sum();
            let dubins = super::super::dubins(from, to, 1.0 / kappa).unwrap().length();
            assert!(rs <= dubins + 1e-9, "RS {rs} > Dubins {dubins}");
        }
    }
}
