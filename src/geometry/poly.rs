//! A small polynomial toolkit for rigorous range bounds on sub-intervals.
//!
//! A polynomial restricted to [a, b] and rewritten in the Bernstein basis lies between its
//! smallest and largest Bernstein coefficient (convex-hull property). Bisecting tightens the
//! bound quadratically. Certification uses this for speed and curvature bounds, so "the limit
//! holds everywhere" is a proof, not a sample.
//!
//! ```
//! use slimepath::geometry::poly::{eval, range_bounds, Poly4};
//!
//! // p(u) = u² − u on [0, 1] has its minimum −1/4 at u = 1/2 and is 0 at both ends.
//! let p: Poly4 = [0.0, -1.0, 1.0, 0.0, 0.0];
//! let (lo, hi) = range_bounds(&p, 0.0, 1.0);
//! assert!(lo <= -0.25 && hi >= 0.0); // a bound, not the exact range: lo is −1/3 here
//! // On a quarter of the interval the bound is much tighter.
//! let (lo, hi) = range_bounds(&p, 0.5, 0.75);
//! assert!(lo <= eval(&p, 0.5) && hi >= eval(&p, 0.75) && hi - lo < 0.1);
//! ```

use super::Real;

/// Degree-≤4 polynomial in power basis: p(u) = Σ c_i u^i. Degree 4 is enough for what
/// certification bounds: |P′|² of a cubic segment is a quartic, and κ's numerator a cubic.
pub type Poly4 = [Real; 5];

/// Evaluates a [`Poly4`].
#[inline]
pub fn eval(c: &Poly4, u: Real) -> Real {
    (((c[4] * u + c[3]) * u + c[2]) * u + c[1]) * u + c[0]
}

/// Product of two polynomials whose degrees add up to at most 4.
pub fn mul(a: &Poly4, b: &Poly4) -> Poly4 {
    let mut out = [0.0; 5];
    for i in 0..5 {
        for j in 0..5 - i {
            out[i + j] += a[i] * b[j];
        }
    }
    out
}

/// Coefficients of q(w) = p(a + (b - a) w): `p` restricted to [a, b] and stretched onto
/// [0, 1], where the Bernstein bound applies.
pub fn restrict(c: &Poly4, a: Real, b: Real) -> Poly4 {
    // Taylor shift to a, then scale by (b - a).
    let mut d = *c;
    for i in 0..5 {
        for j in (i..4).rev() {
            d[j] += a * d[j + 1];
        }
    }
    let w = b - a;
    let mut s = 1.0;
    for x in &mut d {
        *x *= s;
        s *= w;
    }
    d
}

/// Lower and upper bounds of p over [a, b] (Bernstein coefficients, treated as degree 4).
///
/// The bounds are always valid (up to rounding of the coefficients) and exact at the ends of
/// the interval; their gap shrinks with the square of the interval's length, so bisecting an
/// interval that fails the test either proves the limit or finds where it is broken.
///
/// `(NaN, NaN)` when a coefficient is NaN (overflowing inputs): `f64::min`/`max` would drop it
/// and return a range that was never shown.
pub fn range_bounds(c: &Poly4, a: Real, b: Real) -> (Real, Real) {
    const BINOM: [[Real; 5]; 5] = [
        [1.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 0.0, 0.0, 0.0],
        [1.0, 2.0, 1.0, 0.0, 0.0],
        [1.0, 3.0, 3.0, 1.0, 0.0],
        [1.0, 4.0, 6.0, 4.0, 1.0],
    ];
    let q = restrict(c, a, b);
    let (mut lo, mut hi) = (Real::INFINITY, Real::NEG_INFINITY);
    for i in 0..5 {
        // b_i = Σ_{k≤i} C(i,k)/C(4,k) q_k
        let bi: Real = (0..=i).map(|k| BINOM[i][k] / BINOM[4][k] * q[k]).sum();
        if bi.is_nan() {
            return (Real::NAN, Real::NAN);
        }
        lo = lo.min(bi);
        hi = hi.max(bi);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bounds contain 1,001 samples of a quartic on three intervals, and the restricted
    /// polynomial takes p's values at the ends.
    #[test]
    fn bounds_contain_the_range_and_are_exact_at_the_ends() {
        let p: Poly4 = [1.0, -3.0, 0.5, 2.0, -1.0];
        for &(a, b) in &[(0.0, 1.0), (0.25, 0.5), (-1.0, 2.0)] {
            let (lo, hi) = range_bounds(&p, a, b);
            for i in 0..=1000 {
                let u = a + (b - a) * i as Real / 1000.0;
                let v = eval(&p, u);
                assert!(v >= lo - 1e-12 && v <= hi + 1e-12, "{v} not in [{lo}, {hi}]");
            }
            let q = restrict(&p, a, b);
            assert!((eval(&q, 0.0) - eval(&p, a)).abs() < 1e-12);
            assert!((eval(&q, 1.0) - eval(&p, b)).abs() < 1e-12);
        }
    }

    /// On an interval of 1e-3 the bound of u² is within 1e-3 of its values.
    #[test]
    fn bounds_tighten_on_small_intervals() {
        let p: Poly4 = [0.0, 0.0, 1.0, 0.0, 0.0]; // u^2
        let (lo, hi) = range_bounds(&p, 0.5, 0.5 + 1e-3);
        assert!(lo >= 0.25 - 1e-12 && hi <= 0.25 + 1.01e-3);
    }
}
