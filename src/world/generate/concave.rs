//! Large concave polygons for the tests and benches of the convex decomposition: a comb (long
//! thin teeth, every tooth a reflex pair) and a star with random radii (reflex vertices
//! everywhere, at every angle). Both are simple by construction, for any size.

use crate::geometry::Real;
use rand::{RngExt, SeedableRng};
use std::f64::consts::TAU;

/// A comb of `teeth` teeth along x from `x0` to `x1` (m): a base 1 m high from y = 0, and
/// teeth `height` m tall above it, each half a pitch wide. Counter-clockwise, `4·teeth + 2`
/// vertices, exactly representable when the pitch is (a power of two divides the width).
///
/// ```
/// use slimepath::world::generate::comb;
/// use slimepath::world::signed_area;
///
/// let c = comb(2500, -8.0, 8.0, 4.0);
/// assert_eq!(c.len(), 10_002);
/// // The base (16 m × 1 m) plus 2,500 teeth of 3.2 mm × 4 m.
/// assert!((signed_area(&c) - (16.0 + 2500.0 * 0.0032 * 4.0)).abs() < 1e-9);
/// ```
pub fn comb(teeth: usize, x0: Real, x1: Real, height: Real) -> Vec<[Real; 2]> {
    let pitch = (x1 - x0) / teeth as Real;
    let (base, top) = (1.0, 1.0 + height);
    // Tooth k spans [a(k), b(k)]: the right half of its pitch, so the last one ends at x1.
    let a = |k: usize| x0 + pitch * k as Real + pitch / 2.0;
    let b = |k: usize| if k + 1 == teeth { x1 } else { x0 + pitch * (k + 1) as Real };
    let mut v = vec![[x0, 0.0], [x1, 0.0]];
    for k in (0..teeth).rev() {
        if k + 1 != teeth {
            v.push([b(k), base]);
        }
        v.extend([[b(k), top], [a(k), top], [a(k), base]]);
    }
    v.push([x0, base]);
    v
}

/// A star of `n` vertices about `center` (m): vertex k at angle 2πk/n and a radius drawn
/// uniformly from `radii` (m), seeded. Simple for any radii (every ray from the centre meets
/// the boundary once) and concave wherever a radius is shorter than both neighbours'.
///
/// ```
/// use slimepath::world::generate::random_star;
///
/// let s = random_star([0.0, 0.0], 10_000, 20.0..40.0, 1);
/// assert_eq!(s.len(), 10_000);
/// assert!(s.iter().all(|p| (20.0..40.0).contains(&p[0].hypot(p[1]))));
/// assert_eq!(s, random_star([0.0, 0.0], 10_000, 20.0..40.0, 1)); // the same seed, the same star
/// ```
pub fn random_star(center: [Real; 2], n: usize, radii: std::ops::Range<Real>, seed: u64) -> Vec<[Real; 2]> {
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    (0..n)
        .map(|k| {
            let (s, c) = (k as Real * TAU / n as Real).sin_cos();
            let r = rng.random_range(radii.clone());
            [center[0] + r * c, center[1] + r * s]
        })
        .collect()
}
