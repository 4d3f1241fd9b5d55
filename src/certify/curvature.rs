//! The curvature proof: the largest |κ| on each cubic segment, attained and bounded.
//!
//! On a segment with local parameter u ∈ [0, 1], the signed curvature is
//!
//! ```text
//! κ(u) = (x'y'' − y'x'') / (x'² + y'²)^{3/2}
//! ```
//!
//! Its numerator is a polynomial of degree ≤ 2 and its squared speed one of degree ≤ 4, so on
//! any sub-interval [a, b] both have Bernstein range bounds (the hull of the Bernstein
//! coefficients contains the range). `max|num| / min(speed²)^{3/2}` is then a proven upper
//! bound of |κ| on [a, b]. Branch and bound splits the interval wherever that bound is above
//! the best value attained so far, so the result is a pair: the largest |κ| actually found
//! (to [`super::CertifyConfig::curvature_rel_tol`]) and a proven bound on every |κ|. The path is
//! curvature-compliant only when the *bound* is within the limit.
//!
//! The same polynomials give the speed bound the collision sweep needs
//! ([`SegmentPolys::speed_bound`]): how fast the root link can move per unit u.
//!
//! For a robot with a sharpness limit, the same branch and bound proves |dκ/ds| on each segment
//! ([`SharpnessPolys`], [`segment_max_sharpness`]): its numerator has degree ≤ 5 and its
//! denominator (speed²)³ degree 12, and the ratios of their Bernstein coefficients bound it.

use super::verdict::{max_or_nan, At, Verdict, Why};
use crate::geometry::curve::Segment;
use crate::geometry::poly::{self, Poly12, Poly4, Poly5};
use crate::geometry::Real;

/// Derivative polynomials of one segment, in its local parameter u.
pub(super) struct SegmentPolys {
    /// x'y'' − y'x'' (degree ≤ 2).
    cross: Poly4,
    /// x'² + y'² (degree ≤ 4).
    speed2: Poly4,
}

impl SegmentPolys {
    /// The polynomials of `s`, from its power-basis coefficients.
    pub(super) fn new(s: &Segment) -> Self {
        let d = |c: &[Real; 4]| -> Poly4 { [c[1], 2.0 * c[2], 3.0 * c[3], 0.0, 0.0] };
        let dd = |c: &[Real; 4]| -> Poly4 { [2.0 * c[2], 6.0 * c[3], 0.0, 0.0, 0.0] };
        let (xd, yd, xdd, ydd) = (d(&s.cx), d(&s.cy), dd(&s.cx), dd(&s.cy));
        let a = poly::mul(&xd, &ydd);
        let b = poly::mul(&yd, &xdd);
        let cross = std::array::from_fn(|i| a[i] - b[i]);
        let sx = poly::mul(&xd, &xd);
        let sy = poly::mul(&yd, &yd);
        let speed2 = std::array::from_fn(|i| sx[i] + sy[i]);
        SegmentPolys { cross, speed2 }
    }

    /// Proven upper bound of |κ| on [a, b]: infinite when the speed may vanish there, NaN when
    /// the coefficients overflow.
    pub(super) fn curvature_bound(&self, a: Real, b: Real) -> Real {
        let (clo, chi) = poly::range_bounds(&self.cross, a, b);
        let (slo, _) = poly::range_bounds(&self.speed2, a, b);
        if slo <= 0.0 {
            return Real::INFINITY;
        }
        max_or_nan(clo.abs(), chi.abs()) / (slo * slo.sqrt())
    }

    /// Proven upper bound of |p'(u)| on [a, b], m per unit u (NaN when it overflows: a
    /// speed bound that dropped the NaN would let the sweep step past obstacles).
    pub(super) fn speed_bound(&self, a: Real, b: Real) -> Real {
        let hi = poly::range_bounds(&self.speed2, a, b).1;
        if hi.is_nan() {
            return Real::NAN;
        }
        hi.max(0.0).sqrt()
    }

    /// |κ(u)|, 1/m: infinite where the speed vanishes (a cusp or a corner, where the curvature is
    /// undefined and rightly infeasible).
    fn curvature(&self, u: Real) -> Real {
        let s2 = poly::eval(&self.speed2, u);
        if s2 <= 1e-24 {
            return Real::INFINITY;
        }
        poly::eval(&self.cross, u).abs() / (s2 * s2.sqrt())
    }
}

/// The largest |κ| (or |dκ/ds|) on one segment.
#[derive(Debug, Clone, Copy)]
pub(super) struct SegmentMax {
    /// Largest value found, 1/m (1/m² for the sharpness; NaN when a value was NaN).
    pub attained: Real,
    /// Local parameter where it was found.
    pub u: Real,
    /// Proven upper bound over the segment, 1/m (1/m²; NaN when a bound was NaN).
    pub bound: Real,
}

/// Branch and bound for the largest |κ| on a segment, to `rel_tol` (see the module docs).
/// Stops splitting an interval once its bound is within `rel_tol` of the best value, once it is
/// shorter than 1e-9, or after 20,000 bounds; the bound is then looser, never wrong.
///
/// The best value starts from the ends and the middle, and every split evaluates the
/// curvature at its midpoint, so the attained value only grows; an interval is settled when
/// its bound cannot beat it by more than the tolerance (plus 1e-12 1/m, so a straight segment,
/// whose bound and value are both 0, is settled at once).
pub(super) fn segment_max_curvature(p: &SegmentPolys, rel_tol: Real) -> SegmentMax {
    branch_and_bound(|u| p.curvature(u), |a, b| p.curvature_bound(a, b), rel_tol)
}

/// Branch and bound for the largest `value(u)` on u ∈ [0, 1], where `bound(a, b)` is a proven
/// upper bound of it on [a, b]: the largest value found, where, and a proven bound on all of
/// them (see [`segment_max_curvature`] for the stopping rules, which are the same).
fn branch_and_bound(value: impl Fn(Real) -> Real, bound: impl Fn(Real, Real) -> Real, rel_tol: Real) -> SegmentMax {
    let (mut best, mut best_u) = (value(0.0), 0.0);
    let mut nan = best.is_nan();
    let mut consider = |u: Real, best: &mut Real, best_u: &mut Real| {
        let k = value(u);
        nan |= k.is_nan();
        if k > *best {
            (*best, *best_u) = (k, u);
        }
    };
    consider(1.0, &mut best, &mut best_u);
    consider(0.5, &mut best, &mut best_u);
    let mut upper: Real = 0.0;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget: u32 = 20_000;
    while let Some((a, b)) = stack.pop() {
        let ub = bound(a, b);
        budget = budget.saturating_sub(1);
        if ub.is_nan() {
            // Splitting cannot help arithmetic that overflows; the verdict will say so.
            upper = Real::NAN;
            continue;
        }
        if ub <= best * (1.0 + rel_tol) + 1e-12 || b - a < 1e-9 || budget == 0 {
            upper = max_or_nan(upper, ub);
            continue;
        }
        let m = 0.5 * (a + b);
        consider(m, &mut best, &mut best_u);
        stack.push((a, m));
        stack.push((m, b));
    }
    let attained = if nan { Real::NAN } else { best };
    SegmentMax { attained, u: best_u, bound: max_or_nan(upper, attained) }
}

/// The polynomials of the sharpness |dκ/ds| on one segment, in its local parameter u.
///
/// With cross = x'y'' − y'x'' and speed² = x'² + y'² (derivatives in u),
///
/// ```text
/// κ      = cross / speed²^{3/2}
/// dκ/du  = cross' / speed²^{3/2} − (3/2) cross · (speed²)' / speed²^{5/2}
/// dκ/ds  = (dκ/du) / speed = (cross' · speed² − 1.5 · cross · (speed²)') / speed²³
/// ```
///
/// The numerator N has degree ≤ 5 (cross' is linear, speed² quartic, cross quadratic and
/// (speed²)' cubic) and the denominator D = speed²³ degree ≤ 12. On a sub-interval, with both
/// written in the Bernstein basis of degree 12 (N_i, D_i) and every D_i > 0, N/D is a weighted
/// mean of the ratios N_i / D_i (weights D_i B_i ≥ 0), so `max |N_i| / D_i` bounds |dκ/ds|
/// there. The ratios are within O(w²) of values of N/D on an interval of width w, so the bound
/// closes in on the maximum quadratically; `max |N| / min D` would mix the numerator's value at
/// one end with the denominator's at the other and close only linearly. Only robots with a
/// sharpness limit pay for this.
pub(super) struct SharpnessPolys {
    /// cross' · speed² − 1.5 · cross · (speed²)' (degree ≤ 5), m⁴ per u⁶, widened to degree 12.
    num: Poly12,
    /// speed²³ (degree ≤ 12), m⁶ per u⁶.
    den: Poly12,
}

impl SharpnessPolys {
    /// The sharpness polynomials of a segment whose curvature polynomials are `p`.
    pub(super) fn new(p: &SegmentPolys) -> Self {
        let a: Poly5 = poly::product(&poly::derivative(&p.cross), &p.speed2);
        let b: Poly5 = poly::product(&p.cross, &poly::derivative(&p.speed2));
        let num: Poly5 = std::array::from_fn(|i| a[i] - 1.5 * b[i]);
        let speed4: [Real; 9] = poly::product(&p.speed2, &p.speed2);
        SharpnessPolys { num: poly::widen(&num), den: poly::product(&speed4, &p.speed2) }
    }

    /// |dκ/ds| at u, 1/m²: infinite where the speed vanishes.
    pub(super) fn sharpness(&self, u: Real) -> Real {
        let d = poly::eval_n(&self.den, u);
        if d <= 1e-72 {
            return Real::INFINITY;
        }
        poly::eval_n(&self.num, u).abs() / d
    }

    /// Proven upper bound of |dκ/ds| on [a, b], 1/m² (see the type's docs): infinite when a
    /// Bernstein coefficient of the denominator is not positive (the speed may vanish there, or
    /// the interval is too wide to show it does not), NaN when the coefficients overflow.
    fn sharpness_bound(&self, a: Real, b: Real) -> Real {
        let n = poly::bernstein(&self.num, a, b);
        let d = poly::bernstein(&self.den, a, b);
        let mut bound: Real = 0.0;
        for (n, d) in n.iter().zip(&d) {
            if n.is_nan() || d.is_nan() {
                return Real::NAN;
            }
            if *d <= 0.0 {
                return Real::INFINITY;
            }
            bound = bound.max(n.abs() / d);
        }
        bound
    }
}

/// Branch and bound for the largest |dκ/ds| on a segment, to `rel_tol`, as
/// [`segment_max_curvature`] does for |κ| (the same stopping rules; values in 1/m²).
pub(super) fn segment_max_sharpness(p: &SharpnessPolys, rel_tol: Real) -> SegmentMax {
    branch_and_bound(|u| p.sharpness(u), |a, b| p.sharpness_bound(a, b), rel_tol)
}

/// The curvature verdict for a path whose largest |κ| found is `attained` (at `at`) and whose
/// proven bound is `bound`, against an optional `limit` (1/m) with relative slack `rel_slack`.
///
/// - No limit: proven (any curvature is allowed).
/// - NaN in either value: unproven, [`Why::NotANumber`].
/// - `bound ≤ limit (1 + slack)`: proven.
/// - `attained > limit (1 + slack)`: violated at `at`, by `attained − limit`.
/// - Otherwise the bound could not be brought under the limit: unproven, [`Why::LooseBound`].
pub(super) fn curvature_verdict(attained: Real, at: At, bound: Real, limit: Option<Real>, rel_slack: Real) -> Verdict {
    let Some(limit) = limit else { return Verdict::Proven };
    let allowed = limit * (1.0 + rel_slack);
    if attained.is_nan() || bound.is_nan() {
        Verdict::Unproven { why: Why::NotANumber }
    } else if bound <= allowed {
        Verdict::Proven
    } else if attained > allowed {
        Verdict::Violated { at, by: attained - limit }
    } else {
        Verdict::Unproven { why: Why::LooseBound { bound } }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment(cx: [Real; 4], cy: [Real; 4]) -> Segment {
        Segment { cx, cy, t0: 0.0, h: 1.0 }
    }

    /// On an S-shaped cubic, 1e5 samples never exceed the bound, the attained value is within
    /// the tolerance of the densest sample, and it is the curvature at the reported parameter.
    #[test]
    fn the_bound_holds_on_a_dense_sample_and_the_attained_value_is_tight() {
        let s = segment([0.0, 3.0, -4.0, 2.0], [0.0, 0.5, 6.0, -5.0]);
        let p = SegmentPolys::new(&s);
        let m = segment_max_curvature(&p, 1e-6);
        let dense = (0..=100_000).map(|i| s.curvature(i as Real / 1e5).abs()).fold(0.0, Real::max);
        assert!(dense <= m.bound * (1.0 + 1e-12), "{dense} > {}", m.bound);
        assert!(m.attained >= dense * (1.0 - 1e-6), "{} vs {dense}", m.attained);
        assert!((s.curvature(m.u).abs() - m.attained).abs() <= 1e-12 * m.attained);
    }

    /// Overflow is reported as NaN and becomes an unproven verdict, never a bound of 0.
    #[test]
    fn overflowing_coefficients_give_nan_not_a_small_bound() {
        // Coordinates of 1e160 square to infinity: the quotient is NaN, which `f64::max` used
        // to drop, leaving a bound of 0.
        let s = segment([0.0, 1e160, 0.0, -3e159], [0.0, 0.0, 2e160, -1e160]);
        let m = segment_max_curvature(&SegmentPolys::new(&s), 1e-6);
        assert!(m.bound.is_nan(), "{m:?}");
        let v = curvature_verdict(m.attained, At::Arc { s: 0.0 }, m.bound, Some(1.0), 1e-9);
        assert_eq!(v, Verdict::Unproven { why: Why::NotANumber });
        // The speed bound too: a bound of 0 would be a standstill the sweep steps straight past.
        assert!(SegmentPolys::new(&s).speed_bound(0.0, 1.0).is_nan());
    }

    /// Each branch of the verdict: no limit, within, within the slack, violated, loose bound.
    #[test]
    fn the_verdict_tells_a_violation_from_a_loose_bound() {
        let at = At::Arc { s: 2.0 };
        assert_eq!(curvature_verdict(5.0, at, 9.0, None, 1e-9), Verdict::Proven);
        assert_eq!(curvature_verdict(0.9, at, 0.95, Some(1.0), 1e-9), Verdict::Proven);
        // Within the relative slack: compliant.
        assert_eq!(curvature_verdict(1.0, at, 1.0 + 1e-10, Some(1.0), 1e-9), Verdict::Proven);
        assert_eq!(curvature_verdict(1.5, at, 1.5, Some(1.0), 1e-9), Verdict::Violated { at, by: 0.5 });
        assert_eq!(
            curvature_verdict(0.99, at, 1.2, Some(1.0), 1e-9),
            Verdict::Unproven { why: Why::LooseBound { bound: 1.2 } }
        );
    }

    /// dκ/ds with its sign, 1/m², from the closed form (the test's view of the numerator).
    fn signed_sharpness(p: &SharpnessPolys, u: Real) -> Real {
        poly::eval_n(&p.num, u) / poly::eval_n(&p.den, u)
    }

    /// dκ/ds by a central difference of κ over the arc length between u − h and u + h.
    fn finite_difference(s: &Segment, u: Real, h: Real) -> Real {
        let ds = crate::geometry::curve::segment_arc_length(s, u - h, u + h, 4);
        (s.curvature(u + h) - s.curvature(u - h)) / ds
    }

    /// The closed form of dκ/ds (the algebra of [`SharpnessPolys`]) is the derivative of the
    /// curvature along the arc: a central difference agrees to 1e-6 relative on an S-shaped
    /// cubic, both where κ rises and where it falls.
    #[test]
    fn the_sharpness_is_the_derivative_of_the_curvature_along_the_arc() {
        let s = segment([0.0, 3.0, -4.0, 2.0], [0.0, 0.5, 6.0, -5.0]);
        let p = SharpnessPolys::new(&SegmentPolys::new(&s));
        let (mut rising, mut falling) = (false, false);
        for i in 1..100 {
            let u = i as Real / 100.0;
            let exact = signed_sharpness(&p, u);
            let fd = finite_difference(&s, u, 1e-5);
            assert!((exact - fd).abs() <= 1e-6 * exact.abs().max(1.0), "u = {u}: {exact} vs {fd}");
            assert_eq!(p.sharpness(u), exact.abs());
            rising |= exact > 0.1;
            falling |= exact < -0.1;
        }
        assert!(rising && falling);
    }

    /// Tight on a curve whose largest |dκ/ds| is known: on the parabola y = x², x ∈ [0, 1],
    /// dκ/ds = −24x / (1 + 4x²)³, largest at x = 1/(2√5), where it is 12 / (√5 · 1.2³). The
    /// attained value is within 1e-6 of it, the proven bound within 1e-5, and at the reported
    /// parameter.
    #[test]
    fn the_sharpness_bound_is_tight_on_a_parabola() {
        let s = segment([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]);
        let m = segment_max_sharpness(&SharpnessPolys::new(&SegmentPolys::new(&s)), 1e-6);
        let exact = 12.0 / (5.0_f64.sqrt() * 1.2_f64.powi(3));
        assert!(m.attained <= exact * (1.0 + 1e-12) && m.attained >= exact * (1.0 - 1e-6), "{m:?} vs {exact}");
        assert!(m.bound >= exact && m.bound <= exact * (1.0 + 1e-5), "{m:?} vs {exact}");
        assert!((m.u - 1.0 / (2.0 * 5.0_f64.sqrt())).abs() < 1e-3, "{m:?}");
        // A straight segment has no sharpness, proven at once.
        let line = segment([1.0, 2.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]);
        let m = segment_max_sharpness(&SharpnessPolys::new(&SegmentPolys::new(&line)), 1e-6);
        assert_eq!((m.attained, m.bound), (0.0, 0.0));
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 200, failure_persistence: None, ..Default::default() })]

        /// On random cubic segments (away from a vanishing speed, where |dκ/ds| is unbounded)
        /// the proven bound is at or above |dκ/ds| at 2,001 parameters, by the closed form and by
        /// finite differences of κ along the arc, and the attained value is within the
        /// tolerance of the densest sample.
        #[test]
        fn the_sharpness_bound_is_above_every_sampled_value(
            cx in proptest::array::uniform3(-5.0..5.0f64),
            cy in proptest::array::uniform3(-5.0..5.0f64),
        ) {
            let s = segment([0.0, cx[0], cx[1], cx[2]], [0.0, cy[0], cy[1], cy[2]]);
            let min_speed = (0..=200).map(|i| s.du(i as Real / 200.0).length()).fold(Real::INFINITY, Real::min);
            proptest::prop_assume!(min_speed > 0.2);
            let p = SharpnessPolys::new(&SegmentPolys::new(&s));
            let m = segment_max_sharpness(&p, 1e-6);
            let mut dense: Real = 0.0;
            for i in 0..=2000 {
                let u = i as Real / 2000.0;
                let v = p.sharpness(u);
                dense = dense.max(v);
                proptest::prop_assert!(v <= m.bound * (1.0 + 1e-12), "u = {}: {} > {}", u, v, m.bound);
                if (1e-3..=1.0 - 1e-3).contains(&u) {
                    let fd = finite_difference(&s, u, 1e-5).abs();
                    proptest::prop_assert!(fd <= m.bound * (1.0 + 1e-6) + 1e-6, "u = {}: {} > {}", u, fd, m.bound);
                }
            }
            proptest::prop_assert!(m.attained >= dense * (1.0 - 1e-6), "{} vs {}", m.attained, dense);
            proptest::prop_assert!(m.bound <= m.attained * (1.0 + 2e-6) + 1e-9, "{:?}", m);
        }
    }
}
