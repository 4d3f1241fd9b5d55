//! The curvature rate dκ/ds (1/m², the *sharpness*) of a planned or read-back run, for the
//! outputs and for `check`: what the samples carry (`dkappa`), what is proven about its largest
//! value, and where a run breaks a sharpness limit σ_max.
//!
//! - **Arcs, lines and clothoid pieces** ([`ArcPath`]) have a constant dκ/ds on each piece, so
//!   the largest |dκ/ds| of a run is exact: the largest |`sharpness`| of its pieces
//!   ([`arc_run_sharpness`]). A curvature *jump* between two pieces is an infinite dκ/ds (the
//!   wheels would have to turn at once), so such a run has no finite bound.
//! - **Smooth cubic curves** ([`PathCurve`]) have an analytic dκ/ds inside each segment
//!   ([`segment_curvature_rate`], from the first three derivatives of the cubic), which the
//!   samples carry. Where two segments meet, κ may jump: a PCHIP curve is only C1, so its κ
//!   generally jumps at every inner knot; a C2 spline's does not ([`smooth_run_sharpness`]
//!   finds the jumps exactly, from both segments' values at the knot). Without a jump, the bound
//!   is the certifier's (`Certificate::max_sharpness_bound`, Bernstein bounds of dκ/ds, computed
//!   for a robot with a sharpness limit: [`SharpnessProof::Bound`]); without that, nothing
//!   between the samples is proven ([`SharpnessProof::Unproven`]: the largest sampled value is
//!   not a bound).

use crate::geometry::curve::{segment_arc_length, ArcSample, PathCurve, Segment};
use crate::geometry::{Point, Real};
use crate::search::ArcPath;
use serde::{Deserialize, Serialize};

/// What is known about the largest |dκ/ds| of a run, or of a whole plan (the weakest of its
/// runs' proofs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum SharpnessProof {
    /// Exact: every piece has a constant dκ/ds and κ is continuous between pieces, so the
    /// largest |dκ/ds| is the largest |sharpness| of the pieces.
    Exact,
    /// A proven upper bound on a smooth curve: the certifier's Bernstein branch and bound of
    /// dκ/ds on every segment, for a robot with a sharpness limit (`Certificate::sharpness`).
    Bound,
    /// κ jumps somewhere within a run: dκ/ds is infinite there, so no finite bound holds.
    CurvatureJump,
    /// A smooth cubic curve with continuous κ: no bound on |dκ/ds| is proven between its samples.
    #[default]
    Unproven,
}

impl SharpnessProof {
    /// The weaker of two proofs, for a plan made of runs: a jump anywhere makes the plan's
    /// dκ/ds unbounded; otherwise one unproven run leaves the plan unproven.
    pub fn and(self, other: SharpnessProof) -> SharpnessProof {
        use SharpnessProof::*;
        match (self, other) {
            (CurvatureJump, _) | (_, CurvatureJump) => CurvatureJump,
            (Unproven, _) | (_, Unproven) => Unproven,
            (Bound, _) | (_, Bound) => Bound,
            _ => Exact,
        }
    }
}

/// A curvature jump within a run: where (arc length `s`, m, from the start of the run or, in a
/// report, of the plan) and by how much (`jump`, 1/m: |κ after − κ before|).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurvatureJump {
    /// Arc length, m.
    pub s: Real,
    /// |κ after − κ before|, 1/m.
    pub jump: Real,
    /// The segment of a segmented plan it is in (absent in a forward plan's report).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segment: Option<usize>,
}

/// What a run's dκ/ds is, as far as it is known.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSharpness {
    /// How the bound was obtained.
    pub proof: SharpnessProof,
    /// The proven bound on |dκ/ds|, 1/m²: `Some` only for [`SharpnessProof::Exact`].
    pub max_sharpness: Option<Real>,
    /// The largest |dκ/ds| found on the pieces or at the samples, 1/m² (finite even when κ
    /// jumps: a jump is listed in `jumps`, not counted here). A bound only when `proof` is
    /// [`SharpnessProof::Exact`].
    pub largest_found: Real,
    /// The curvature jumps above the tolerance, in order along the run (s from its start).
    pub jumps: Vec<CurvatureJump>,
}

/// Relative slack on a sharpness limit, and (times κ_max, or 1/m without one) the largest
/// curvature difference between consecutive pieces that still counts as continuous: rounding
/// in κ = κ₀ + σ·s, as in the planner's own check of its runs.
pub const SHARPNESS_SLACK: Real = 1e-9;

/// The continuity tolerance for a robot whose curvature limit is `kappa_max` (1/m): the largest
/// κ difference (1/m) at a piece boundary or a knot that counts as no jump.
pub fn jump_tolerance(kappa_max: Option<Real>) -> Real {
    SHARPNESS_SLACK * kappa_max.filter(|k| k.is_finite() && *k > 0.0).unwrap_or(1.0)
}

/// The exact dκ/ds of a run of arcs, lines and clothoid pieces (pieces of zero length are
/// skipped, as [`ArcPath::max_sharpness`] does). κ differences above `tolerance` (1/m) between
/// consecutive pieces are jumps, placed at the arc length where the second piece starts.
pub fn arc_run_sharpness(path: &ArcPath, tolerance: Real) -> RunSharpness {
    let largest = path.max_sharpness();
    let mut jumps = Vec::new();
    let mut s = 0.0;
    for w in path.pieces.windows(2) {
        s += w[0].length;
        let jump = (w[1].kappa - w[0].kappa_end()).abs();
        // NaN counts as a jump: nothing about it is continuous.
        if !(jump <= tolerance) {
            jumps.push(CurvatureJump { s, jump, segment: None });
        }
    }
    let proof =
        if jumps.is_empty() && largest.is_finite() { SharpnessProof::Exact } else { SharpnessProof::CurvatureJump };
    RunSharpness {
        proof,
        max_sharpness: (proof == SharpnessProof::Exact).then_some(largest),
        largest_found: largest,
        jumps,
    }
}

/// Where a run of arcs, lines and clothoid pieces breaks the sharpness limit σ_max: the first
/// such place along it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum SharpnessViolation {
    /// Piece `piece` (from 0) turns its curvature faster than σ_max: |`sharpness`| (1/m²) is
    /// above the limit by `by` (1/m²). `s` is where the piece starts, m.
    Sharpness {
        /// Index of the piece in its run.
        piece: usize,
        /// Arc length where the piece starts, m.
        s: Real,
        /// The piece's dκ/ds, 1/m².
        sharpness: Real,
        /// How far |dκ/ds| is above σ_max, 1/m².
        by: Real,
    },
    /// κ jumps by `jump` (1/m) where piece `piece` starts, at arc length `s` (m): an infinite
    /// dκ/ds.
    CurvatureJump {
        /// Index of the piece that starts at the jump.
        piece: usize,
        /// Arc length of the jump, m.
        s: Real,
        /// |κ after − κ before|, 1/m.
        jump: Real,
    },
}

impl SharpnessViolation {
    /// The arc length of the violation, m.
    pub fn s(&self) -> Real {
        match self {
            SharpnessViolation::Sharpness { s, .. } | SharpnessViolation::CurvatureJump { s, .. } => *s,
        }
    }

    /// The same violation `offset` m further along (a run's place in its plan or file).
    pub fn shifted(self, offset: Real) -> Self {
        match self {
            SharpnessViolation::Sharpness { piece, s, sharpness, by } => {
                SharpnessViolation::Sharpness { piece, s: s + offset, sharpness, by }
            }
            SharpnessViolation::CurvatureJump { piece, s, jump } => {
                SharpnessViolation::CurvatureJump { piece, s: s + offset, jump }
            }
        }
    }

    /// A sentence saying where and by how much, against the limit `sigma` (1/m²).
    pub fn describe(&self, sigma: Real) -> String {
        match *self {
            SharpnessViolation::Sharpness { piece, s, sharpness, by } => format!(
                "piece {piece} at s = {s:.3} m turns its curvature at |dκ/ds| = {:.4} 1/m², above the sharpness \
                 limit {sigma:.4} 1/m² by {by:.4} 1/m²",
                sharpness.abs()
            ),
            SharpnessViolation::CurvatureJump { piece, s, jump } => format!(
                "the curvature jumps by {jump:.4} 1/m where piece {piece} starts, at s = {s:.3} m (an infinite dκ/ds; \
                 the sharpness limit {sigma:.4} 1/m² allows no jump within a run)"
            ),
        }
    }
}

/// The first place along `path` (s from its start) where it breaks the sharpness limit `sigma`
/// (1/m², with a relative slack of [`SHARPNESS_SLACK`]): a piece whose |dκ/ds| is above it, or
/// a curvature jump above `tolerance` (1/m) between pieces. `None` when it keeps within it.
pub fn first_sharpness_violation(path: &ArcPath, sigma: Real, tolerance: Real) -> Option<SharpnessViolation> {
    let mut s = 0.0;
    let mut previous: Option<Real> = None;
    for (piece, arc) in path.pieces.iter().enumerate() {
        if let Some(kappa_end) = previous {
            let jump = (arc.kappa - kappa_end).abs();
            if !(jump <= tolerance) {
                return Some(SharpnessViolation::CurvatureJump { piece, s, jump });
            }
        }
        let excess = arc.sharpness.abs() - sigma;
        if arc.length > 0.0 && !(arc.sharpness.abs() <= sigma * (1.0 + SHARPNESS_SLACK)) {
            return Some(SharpnessViolation::Sharpness { piece, s, sharpness: arc.sharpness, by: excess });
        }
        previous = Some(arc.kappa_end());
        s += arc.length;
    }
    None
}

/// dκ/ds at local parameter `u` of a cubic segment, 1/m², from its first three derivatives in u
/// (any parametrisation): with C = x′y″ − y′x″ and S = |P′|², κ = C / S^{3/2}, and
/// dκ/ds = (dκ/du) / |P′| = (C′ S − 3 C (P′·P″)) / S³, where C′ = x′y‴ − y′x‴. The floor on
/// S³ is the one [`crate::geometry::curve::signed_curvature`] puts on |P′|³ (squared): a
/// point where the curve stops has a huge rate, as it has a huge curvature.
pub fn segment_curvature_rate(seg: &Segment, u: Real) -> Real {
    let (d1, d2) = (seg.du(u), seg.du2(u));
    let d3 = Point::new(6.0 * seg.cx[3], 6.0 * seg.cy[3]);
    let speed2 = d1.length_squared();
    let cross = d1.x * d2.y - d1.y * d2.x;
    let cross_rate = d1.x * d3.y - d1.y * d3.x;
    (cross_rate * speed2 - 3.0 * cross * d1.dot(d2)) / (speed2 * speed2 * speed2).max(1e-24)
}

/// The analytic dκ/ds (1/m²) of `curve` at each of `samples`, which must be its own samples by
/// arc length in order ([`PathCurve::sample_by_arc_length`]): each sample's segment and local
/// parameter are found again from its `s` (Newton steps on the arc length from the previous
/// sample, as the sampler itself finds them), and [`segment_curvature_rate`] is evaluated
/// there. A sample on a knot takes the segment on its left, as the sampler does.
pub fn curvature_rates(curve: &PathCurve, samples: &[ArcSample]) -> Vec<Real> {
    let segments = curve.segments();
    if segments.is_empty() {
        return vec![0.0; samples.len()];
    }
    let ends = segment_ends(segments);
    let (mut i, mut u_ref, mut s_ref) = (0, 0.0, 0.0);
    samples
        .iter()
        .map(|smp| {
            while i + 1 < segments.len() && smp.s > ends[i] {
                i += 1;
                (u_ref, s_ref) = (0.0, ends[i - 1]);
            }
            let seg = &segments[i];
            let start = if i == 0 { 0.0 } else { ends[i - 1] };
            let span = ends[i] - start;
            // A linear guess in the segment, then Newton on the arc length from the last
            // sample found (short intervals: one Gauss–Legendre panel is exact to rounding).
            let mut u = if span > 0.0 { ((smp.s - start) / span).clamp(u_ref, 1.0) } else { u_ref };
            for _ in 0..4 {
                let err = s_ref + segment_arc_length(seg, u_ref, u, 1) - smp.s;
                let speed = seg.du(u).length();
                if !(speed > 1e-12) {
                    break;
                }
                u = (u - err / speed).clamp(u_ref.min(1.0), 1.0);
            }
            s_ref += segment_arc_length(seg, u_ref, u, 1);
            u_ref = u;
            segment_curvature_rate(seg, u)
        })
        .collect()
}

/// The arc length at the end of each segment, m (64 Gauss–Legendre panels each, as the
/// sampler's table).
fn segment_ends(segments: &[Segment]) -> Vec<Real> {
    let mut acc = 0.0;
    segments
        .iter()
        .map(|seg| {
            acc += segment_arc_length(seg, 0.0, 1.0, 64);
            acc
        })
        .collect()
}

/// What is known about the dκ/ds of a smooth curve: its curvature jumps at the knots (the
/// difference between the two segments' κ where they meet, above `tolerance` in 1/m), and the
/// largest |dκ/ds| among `rates` (its samples' values). With a jump, dκ/ds is infinite there;
/// without one, `proven` is the certifier's bound on |dκ/ds| (`Certificate::max_sharpness_bound`,
/// computed for a robot with a sharpness limit), and without that nothing between the samples
/// is proven.
pub fn smooth_run_sharpness(curve: &PathCurve, rates: &[Real], tolerance: Real, proven: Option<Real>) -> RunSharpness {
    let segments = curve.segments();
    let ends = segment_ends(segments);
    let jumps: Vec<CurvatureJump> = segments
        .windows(2)
        .zip(&ends)
        .filter_map(|(w, &s)| {
            let jump = (w[1].curvature(0.0) - w[0].curvature(1.0)).abs();
            (!(jump <= tolerance)).then_some(CurvatureJump { s, jump, segment: None })
        })
        .collect();
    let largest_found = rates.iter().map(|r| r.abs()).fold(0.0, Real::max);
    let bound = proven.filter(|b| b.is_finite() && jumps.is_empty());
    let proof = match (jumps.is_empty(), bound) {
        (false, _) => SharpnessProof::CurvatureJump,
        (true, Some(_)) => SharpnessProof::Bound,
        (true, None) => SharpnessProof::Unproven,
    };
    RunSharpness { proof, max_sharpness: bound, largest_found, jumps }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
    use crate::search::{Arc, Pose2};

    /// The analytic rate against central differences of the analytic κ along arc length, on a
    /// curve that bends both ways.
    #[test]
    fn the_analytic_rate_matches_differences_of_curvature() {
        let points = [Point::new(0.0, 0.0), Point::new(3.0, 2.0), Point::new(6.0, -1.0), Point::new(10.0, 1.0)];
        let curve =
            PathCurve::new(&points, Knots::ChordLength, Interpolation::CubicSpline, EndHeadings::default()).unwrap();
        let samples = curve.sample_by_arc_length(0.01);
        let rates = curvature_rates(&curve, &samples);
        assert_eq!(rates.len(), samples.len());
        let mut compared = 0;
        for k in 1..samples.len() - 1 {
            let (a, b) = (&samples[k - 1], &samples[k + 1]);
            let fd = (b.kappa - a.kappa) / (b.s - a.s);
            // Away from knots (where dκ/ds of a C2 spline may change abruptly).
            if (rates[k - 1] - rates[k + 1]).abs() < 0.05 * rates[k].abs().max(0.01) {
                assert!(
                    (fd - rates[k]).abs() < 1e-3 * rates[k].abs().max(1.0),
                    "at s = {}: {fd} vs {}",
                    samples[k].s,
                    rates[k]
                );
                compared += 1;
            }
        }
        assert!(compared > samples.len() / 2, "{compared} of {}", samples.len());
        // A C2 spline has no curvature jump at its knots; a PCHIP curve through a zigzag does.
        let c2 = smooth_run_sharpness(&curve, &rates, 1e-9, None);
        assert_eq!(c2.proof, SharpnessProof::Unproven);
        assert!(c2.jumps.is_empty() && c2.max_sharpness.is_none());
        let pchip = PathCurve::new(&points, Knots::ChordLength, Interpolation::Pchip, EndHeadings::default()).unwrap();
        let c1 = smooth_run_sharpness(&pchip, &[], 1e-9, None);
        assert_eq!(c1.proof, SharpnessProof::CurvatureJump);
        assert_eq!(c1.jumps.len(), 2, "{:?}", c1.jumps);
        let left = pchip.segments()[0].curvature(1.0);
        let right = pchip.segments()[1].curvature(0.0);
        assert!((c1.jumps[0].jump - (right - left).abs()).abs() < 1e-12);
    }

    /// A run of a line, a clothoid and an arc: exact bound, no jump; a clothoid sharper than
    /// the limit and a jump are placed where their pieces start, with their amounts.
    #[test]
    fn arc_runs_get_an_exact_bound_and_their_violations_a_place_and_an_amount() {
        let run = ArcPath {
            start: Pose2::new(0.0, 0.0, 0.0),
            pieces: vec![Arc::new(0.0, 2.0), Arc::clothoid(0.0, 0.5, 1.0), Arc::new(0.5, 1.5)],
        };
        let tol = jump_tolerance(Some(0.5));
        let sharp = arc_run_sharpness(&run, tol);
        assert_eq!((sharp.proof, sharp.max_sharpness), (SharpnessProof::Exact, Some(0.5)));
        assert_eq!(first_sharpness_violation(&run, 0.5, tol), None);
        let Some(SharpnessViolation::Sharpness { piece, s, sharpness, by }) = first_sharpness_violation(&run, 0.4, tol)
        else {
            panic!("a clothoid of sharpness 0.5 breaks a limit of 0.4")
        };
        assert_eq!((piece, s, sharpness), (1, 2.0, 0.5));
        assert!((by - 0.1).abs() < 1e-12, "{by}");
        let jumpy = ArcPath { start: run.start, pieces: vec![Arc::new(0.0, 2.0), Arc::new(0.5, 1.5)] };
        let sharp = arc_run_sharpness(&jumpy, tol);
        assert_eq!(sharp.proof, SharpnessProof::CurvatureJump);
        assert_eq!(sharp.jumps, vec![CurvatureJump { s: 2.0, jump: 0.5, segment: None }]);
        assert_eq!(
            first_sharpness_violation(&jumpy, 0.5, tol),
            Some(SharpnessViolation::CurvatureJump { piece: 1, s: 2.0, jump: 0.5 })
        );
        assert_eq!(SharpnessProof::Exact.and(SharpnessProof::Unproven), SharpnessProof::Unproven);
        assert_eq!(SharpnessProof::Unproven.and(SharpnessProof::CurvatureJump), SharpnessProof::CurvatureJump);
    }
}
