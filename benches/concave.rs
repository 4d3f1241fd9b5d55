//! Large concave polygons: how long a map with one takes to load, and how long its exact check
//! takes (issue 23, item 4: 10,000 vertices in under 1 s, 100,000 in under 10 s).
//!
//! - `concave/load/comb-10002` and `comb-100002`: [`comb`] with 2,500 and 25,000 teeth, 4 m
//!   tall, across a 32 m map, as RON text through `parse_map` (parse, validate, decompose,
//!   build the BVH): what `slimepath plan --map` pays before planning;
//! - `concave/load/star-10000` and `star-100000`: [`random_star`], radii 10–15 m;
//! - `concave/load/notched-pillar-100000`: a 100,000-gon of radius 0.9 m with one vertex at
//!   its centre (pieces are capped at 64 vertices, so GJK near it stays fast);
//! - `concave/world/…`: `World::new` alone on those polygons (decompose, grid-split, BVH),
//!   without parsing and the map's own checks (whose edge-crossing test is most of a star's
//!   load);
//! - `concave/verify/…`: [`World::verify_parts`] on those worlds, which debug builds run after
//!   every `World::new` and `tests/maps.rs` on every map.
//!
//! Before timing each case the bench prints its vertex and part counts and one load's time.
//! (The tests check what the decomposition gives, never how long it takes.)
//!
//! `cargo bench --bench concave -- --warm-up-time 1 --measurement-time 5`

use criterion::{criterion_group, criterion_main, Criterion};
use slimepath::geometry::{Point, Real};
use slimepath::io::map::{parse_map, to_ron_string};
use slimepath::world::generate::{comb, random_star};
use slimepath::world::{Bounds, ObstacleShape, World};
use std::path::Path;
use std::time::{Duration, Instant};

/// A 40 m square map around the origin holding one polygon, as the RON a user would write.
fn map_text(vertices: Vec<[Real; 2]>) -> String {
    let bounds = Bounds { min: Point::new(-20.0, -20.0), max: Point::new(20.0, 20.0) };
    let shapes = [ObstacleShape::Polygon { vertices }];
    to_ron_string("concave", &bounds, Point::new(-19.0, -19.0), Point::new(19.0, 19.0), (None, None), &shapes)
}

/// A digitised round pillar, 0.9 m in radius (one grid cell), with one vertex pulled to its
/// centre: convex but for one notch, so merging alone would leave two pieces of 50,000
/// vertices.
fn notched_pillar(n: usize) -> Vec<[Real; 2]> {
    let mut v: Vec<[Real; 2]> = (0..n)
        .map(|k| {
            let (s, c) = (k as Real * std::f64::consts::TAU / n as Real).sin_cos();
            [0.9 * c, 0.9 * s]
        })
        .collect();
    v[0] = [0.0, 0.0];
    v
}

fn bench_concave(c: &mut Criterion) {
    let mut g = c.benchmark_group("concave");
    g.sample_size(10);
    let cases = [
        ("comb-10002", comb(2_500, -16.0, 16.0, 4.0)),
        ("comb-100002", comb(25_000, -16.0, 16.0, 4.0)),
        ("star-10000", random_star([0.0, 0.0], 10_000, 10.0..15.0, 1)),
        ("star-100000", random_star([0.0, 0.0], 100_000, 10.0..15.0, 1)),
        ("notched-pillar-100000", notched_pillar(100_000)),
    ];
    for (name, vertices) in cases {
        let n = vertices.len();
        let text = map_text(vertices);
        let path = Path::new("concave.ron");
        let t = Instant::now();
        let map = parse_map(&text, path).expect("the polygon loads");
        eprintln!(
            "concave/load/{name}: {n} vertices, {} parts, one load {:.0} ms",
            map.world.parts().len(),
            t.elapsed().as_secs_f64() * 1e3
        );
        g.bench_function(format!("load/{name}"), |b| b.iter(|| parse_map(&text, path).expect("loads")));
        let (bounds, shapes) = (map.world.bounds(), vec![map.world.obstacles()[0].shape.clone()]);
        g.bench_function(format!("world/{name}"), |b| b.iter(|| World::new(bounds, shapes.clone()).expect("builds")));
        g.bench_function(format!("verify/{name}"), |b| b.iter(|| map.world.verify_parts().expect("exact")));
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(5));
    targets = bench_concave
}
criterion_main!(benches);
