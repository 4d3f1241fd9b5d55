//! Paths of constant-curvature pieces: what the search's motion primitives and Dubins words
//! are made of, and what it returns.

use crate::geometry::Real;
use serde::Serialize;

/// A pose in the plane: position (m) and heading (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose2 {
    /// m.
    pub x: Real,
    /// m.
    pub y: Real,
    /// Heading, rad, counter-clockwise from +x.
    pub theta: Real,
}

impl Pose2 {
    /// A pose from its parts.
    pub fn new(x: Real, y: Real, theta: Real) -> Self {
        Pose2 { x, y, theta }
    }
}

/// A piece of constant curvature driven forward: a straight segment when `kappa` is 0, else a
/// circular arc of radius 1/|kappa| turning left for positive `kappa`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Arc {
    /// Signed curvature, 1/m (positive turns left).
    pub kappa: Real,
    /// Arc length, m (≥ 0).
    pub length: Real,
}

impl Arc {
    /// The pose reached after driving `s` m along this arc from `from`.
    ///
    /// Uses the chord form (sin(Δθ/2) based), which stays accurate for tiny curvatures where
    /// the textbook (sin(θ+Δθ) − sin θ)/κ loses all its digits.
    pub fn advance(&self, from: Pose2, s: Real) -> Pose2 {
        let dtheta = self.kappa * s;
        // Chord length 2 sin(Δθ/2)/κ, written as s·sinc(Δθ/2) so that κ → 0 is exact.
        let half = 0.5 * dtheta;
        let sinc = if half.abs() < 1e-6 { 1.0 - half * half / 6.0 } else { half.sin() / half };
        let chord = s * sinc;
        let dir = from.theta + half;
        Pose2 { x: from.x + chord * dir.cos(), y: from.y + chord * dir.sin(), theta: from.theta + dtheta }
    }
}

/// A path: a start pose and the constant-curvature pieces driven from it, in order. Its heading
/// is continuous (G1) and its curvature piecewise constant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArcPath {
    /// Where the path starts.
    pub start: Pose2,
    /// The pieces, in driving order.
    pub pieces: Vec<Arc>,
}

impl ArcPath {
    /// Total length, m.
    pub fn length(&self) -> Real {
        self.pieces.iter().map(|a| a.length).sum()
    }

    /// The pose at the end of the last piece.
    pub fn end(&self) -> Pose2 {
        self.pieces.iter().fold(self.start, |p, a| a.advance(p, a.length))
    }

    /// Largest |κ| of any piece, 1/m.
    pub fn max_curvature(&self) -> Real {
        self.pieces.iter().map(|a| a.kappa.abs()).fold(0.0, Real::max)
    }

    /// Poses at most `step` m apart along the path, both ends included.
    pub fn sample(&self, step: Real) -> Vec<Pose2> {
        let mut out = vec![self.start];
        let mut at = self.start;
        for a in &self.pieces {
            let n = (a.length / step).ceil().max(1.0) as usize;
            for i in 1..=n {
                out.push(a.advance(at, a.length * i as Real / n as Real));
            }
            at = a.advance(at, a.length);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_half_circle_ends_opposite_at_twice_the_radius() {
        let a = Arc { kappa: 0.5, length: PI * 2.0 };
        let p = a.advance(Pose2::new(1.0, 1.0, 0.0), a.length);
        assert!((p.x - 1.0).abs() < 1e-12 && (p.y - 5.0).abs() < 1e-12, "{p:?}");
        assert!((p.theta - PI).abs() < 1e-12);
    }

    #[test]
    fn a_straight_piece_and_a_nearly_straight_arc_agree() {
        let s = Arc { kappa: 0.0, length: 3.0 }.advance(Pose2::new(0.0, 0.0, 0.3), 3.0);
        let k = Arc { kappa: 1e-12, length: 3.0 }.advance(Pose2::new(0.0, 0.0, 0.3), 3.0);
        assert!((s.x - k.x).abs() < 1e-11 && (s.y - k.y).abs() < 1e-11);
        assert!((s.x - 3.0 * 0.3f64.cos()).abs() < 1e-15);
    }
}
