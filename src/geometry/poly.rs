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

/// Degree-≤5 polynomial in power basis: p(u) = Σ c_i u^i. The numerator of dκ/ds of a cubic
/// segment, cross′·|P′|² − 1.5·cross·(|P′|²)′, has degree 5 (a degree-1 times a degree-4 term,
/// and a degree-2 times a degree-3 one), one more than [`Poly4`] holds.
pub type Poly5 = [Real; 6];

/// Degree-≤12 polynomial in power basis: (|P′|²)³, the denominator of dκ/ds of a cubic segment.
pub type Poly12 = [Real; 13];

/// The derivative p′ of a [`Poly4`] (degree one lower).
pub fn derivative(c: &Poly4) -> Poly4 {
    [c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4], 0.0]
}

/// Product of two power-basis polynomials of any lengths into one of length `N`: the terms
/// of degree `N` and above are dropped, so `N` must exceed the sum of the degrees.
pub fn product<const A: usize, const B: usize, const N: usize>(a: &[Real; A], b: &[Real; B]) -> [Real; N] {
    let mut out = [0.0; N];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            if i + j < N {
                out[i + j] += x * y;
            }
        }
    }
    out
}

/// The same polynomial with room for a higher degree (zero coefficients above `c`'s).
pub fn widen<const A: usize, const N: usize>(c: &[Real; A]) -> [Real; N] {
    std::array::from_fn(|i| if i < A { c[i] } else { 0.0 })
}

/// Evaluates a power-basis polynomial of any length by Horner's rule.
#[inline]
pub fn eval_n<const N: usize>(c: &[Real; N], u: Real) -> Real {
    c.iter().rev().fold(0.0, |acc, x| acc * u + x)
}

/// [`restrict`] for a polynomial of any length: q(w) = p(a + (b − a) w).
pub fn restrict_n<const N: usize>(c: &[Real; N], a: Real, b: Real) -> [Real; N] {
    let mut d = *c;
    for i in 0..N {
        for j in (i..N - 1).rev() {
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

/// The Bernstein coefficients of degree `N − 1` of `c` restricted to [a, b]: the polynomial
/// there is Σ β_i B_i(w), B_i ≥ 0 the Bernstein basis of [0, 1], so it lies in the hull of the
/// β_i, which equal its values at the ends and differ from its values at the points
/// a + i (b − a)/(N − 1) by O((b − a)²).
pub fn bernstein<const N: usize>(c: &[Real; N], a: Real, b: Real) -> [Real; N] {
    let ratios = const { binomial_ratios::<N>() };
    let q = restrict_n(c, a, b);
    let mut out = [0.0; N];
    for (i, row) in ratios.iter().enumerate() {
        // β_i = Σ_{k≤i} C(i,k)/C(n,k) q_k
        let mut sum = 0.0;
        for k in 0..=i {
            sum += row[k] * q[k];
        }
        out[i] = sum;
    }
    out
}

/// C(i, k) / C(N − 1, k) for k ≤ i < N (0 above the diagonal): the power-to-Bernstein
/// conversion of degree N − 1, computed once per degree at compile time.
const fn binomial_ratios<const N: usize>() -> [[Real; N]; N] {
    // Pascal's triangle in exact small integers (C(12, 6) = 924), then the ratios.
    let mut binom = [[0.0; N]; N];
    let mut i = 0;
    while i < N {
        binom[i][0] = 1.0;
        let mut k = 1;
        while k <= i {
            binom[i][k] = binom[i - 1][k - 1] + if k < i { binom[i - 1][k] } else { 0.0 };
            k += 1;
        }
        i += 1;
    }
    let mut out = [[0.0; N]; N];
    let mut i = 0;
    while i < N {
        let mut k = 0;
        while k <= i {
            out[i][k] = binom[i][k] / binom[N - 1][k];
            k += 1;
        }
        i += 1;
    }
    out
}

/// Lower and upper bounds of a polynomial of any length over [a, b]: the hull of its
/// [`bernstein`] coefficients (`(NaN, NaN)` when one is NaN), as [`range_bounds`] for degree 4.
pub fn range_bounds_n<const N: usize>(c: &[Real; N], a: Real, b: Real) -> (Real, Real) {
    let (mut lo, mut hi) = (Real::INFINITY, Real::NEG_INFINITY);
    for x in bernstein(c, a, b) {
        if x.is_nan() {
            return (Real::NAN, Real::NAN);
        }
        lo = lo.min(x);
        hi = hi.max(x);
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

    /// The bounds of any degree contain 1,001 samples of a quintic on three intervals and are
    /// exact at the ends; for degree 4 they are the quartic's; a product and a derivative agree
    /// with their values.
    #[test]
    fn bounds_of_any_degree_contain_the_range_and_products_are_exact() {
        let a: Poly4 = [0.5, -1.0, 2.0, 0.0, 0.0];
        let b: Poly4 = [1.0, 3.0, -2.0, 0.25, 0.0];
        let p: Poly5 = product(&a, &b);
        let d = derivative(&b);
        for i in 0..=100 {
            let u = -1.0 + 0.03 * i as Real;
            assert!((eval_n(&p, u) - eval(&a, u) * eval(&b, u)).abs() < 1e-12);
            let fd = (eval(&b, u + 1e-6) - eval(&b, u - 1e-6)) / 2e-6;
            assert!((eval(&d, u) - fd).abs() < 1e-6);
            assert_eq!(eval_n::<6>(&widen(&b), u), eval(&b, u));
        }
        let q: Poly5 = [1.0, -3.0, 0.5, 2.0, -1.0, 0.7];
        let wide: Poly12 = widen(&q);
        for &(lo_u, hi_u) in &[(0.0, 1.0), (0.25, 0.5), (-1.0, 2.0)] {
            let (lo, hi) = range_bounds_n(&q, lo_u, hi_u);
            // Degree elevation only tightens the hull.
            let (wlo, whi) = range_bounds_n(&wide, lo_u, hi_u);
            assert!(wlo >= lo - 1e-9 && whi <= hi + 1e-9, "[{wlo}, {whi}] vs [{lo}, {hi}]");
            for i in 0..=1000 {
                let u = lo_u + (hi_u - lo_u) * i as Real / 1000.0;
                let v = eval_n(&q, u);
                assert!(v >= wlo - 1e-9 && v <= whi + 1e-9, "{v} not in [{wlo}, {whi}]");
            }
            let beta = bernstein(&q, lo_u, hi_u);
            assert!((beta[0] - eval_n(&q, lo_u)).abs() < 1e-12 && (beta[5] - eval_n(&q, hi_u)).abs() < 1e-9);
            let quartic: Poly4 = [1.0, -3.0, 0.5, 2.0, -1.0];
            let (l4, h4) = range_bounds(&quartic, lo_u, hi_u);
            let (ln, hn) = range_bounds_n(&quartic, lo_u, hi_u);
            assert!((l4 - ln).abs() < 1e-12 && (h4 - hn).abs() < 1e-12);
        }
        // Tight on a short interval.
        let (lo, hi) = range_bounds_n(&q, 0.5, 0.5 + 1e-4);
        assert!(hi - lo < 1e-3 && lo <= eval_n(&q, 0.5) && hi >= eval_n(&q, 0.5));
    }

    /// On an interval of 1e-3 the bound of u² is within 1e-3 of its values.
    #[test]
    fn bounds_tighten_on_small_intervals() {
        let p: Poly4 = [0.0, 0.0, 1.0, 0.0, 0.0]; // u^2
        let (lo, hi) = range_bounds(&p, 0.5, 0.5 + 1e-3);
        assert!(lo >= 0.25 - 1e-12 && hi <= 0.25 + 1.01e-3);
    }
}
