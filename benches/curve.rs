//! Curve construction and sampling: `PathCurve::rebuild` (in place, as the objective does it)
//! followed by 100 samples, for m = 3..6 free nodes (PCHIP, uniform knots) and the cubic spline
//! with m = 3.
//!
//! `curve/pchip/*` and `curve/spline/*` sample with `for_each_frame` (position, unit tangent,
//! curvature; no `atan2`), which is what `Objective::evaluate` does. `curve/pchip-heading/m3`
//! samples the same curve with `for_each_sample`, which also computes the heading angle with
//! `atan2` (the objective's sampling before the hot-loop change).
//!
//! `cargo bench --bench curve -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use slimepath::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve};
use slimepath::geometry::{Point, Real};
use std::hint::black_box;
use std::time::Duration;

/// Start (-10, 10), m nodes zig-zagging ±2 m about the diagonal, goal (10, -10): paper S1-like.
fn points(m: usize) -> Vec<Point> {
    let (start, goal) = (Point::new(-10.0, 10.0), Point::new(10.0, -10.0));
    let normal = Point::new(1.0, 1.0) / std::f64::consts::SQRT_2;
    let mut p = vec![start];
    for k in 1..=m {
        let t = k as Real / (m + 1) as Real;
        let side = if k % 2 == 0 { 2.0 } else { -2.0 };
        p.push(start + (goal - start) * t + normal * side);
    }
    p.push(goal);
    p
}

fn build_and_sample(curve: &mut PathCurve, pts: &[Point], interpolation: Interpolation) -> Real {
    curve.rebuild(pts, Knots::Uniform, interpolation, EndHeadings::default()).expect("finite points");
    let mut acc = 0.0;
    curve.for_each_frame(100, |p, tangent, kappa| acc += p.x + tangent.y + kappa);
    acc
}

fn build_and_sample_headings(curve: &mut PathCurve, pts: &[Point]) -> Real {
    curve.rebuild(pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).expect("finite points");
    let mut acc = 0.0;
    curve.for_each_sample(100, |_, s| acc += s.position.x + s.heading + s.curvature);
    acc
}

fn bench_curve(c: &mut Criterion) {
    let mut g = c.benchmark_group("curve");
    for m in 3..=6 {
        let pts = points(m);
        let mut curve = PathCurve::default();
        g.bench_with_input(BenchmarkId::new("pchip", format!("m{m}")), &pts, |b, pts| {
            b.iter(|| build_and_sample(&mut curve, black_box(pts), Interpolation::Pchip))
        });
    }
    let pts = points(3);
    let mut curve = PathCurve::default();
    g.bench_with_input(BenchmarkId::new("spline", "m3"), &pts, |b, pts| {
        b.iter(|| build_and_sample(&mut curve, black_box(pts), Interpolation::CubicSpline))
    });
    g.bench_with_input(BenchmarkId::new("pchip-heading", "m3"), &pts, |b, pts| {
        b.iter(|| build_and_sample_headings(&mut curve, black_box(pts)))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench_curve
}
criterion_main!(benches);
