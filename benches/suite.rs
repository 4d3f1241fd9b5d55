//! The heading-constrained suite of issue 11 (`maps/suite/suite.ron`, see
//! [`slimepath::suite`]): one whole plan (route search, refinement, certification) per problem,
//! with the default method and seed 0, as `slimepath plan --seed 0` runs it.
//!
//! Each problem is its own benchmark, `suite/NAME`, timed over criterion's smallest sample
//! (10 plans, after one warm-up plan), so the whole file costs about 11 plans per problem.
//! Certified counts, lengths and the route search's verdict come from
//! `slimepath batch --suite maps/suite/suite.ron --seeds 3`, not from here.
//!
//! `cargo bench --bench suite` (all), `cargo bench --bench suite -- parking` (one kind).

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use slimepath::io::{map::load_map, urdf::load_robot};
use slimepath::planner::{plan, PlannerConfig};
use slimepath::suite::load_suite;
use std::path::Path;
use std::time::Duration;

fn bench_suite(c: &mut Criterion) {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/suite/suite.ron");
    let suite = load_suite(&manifest).unwrap_or_else(|e| panic!("{e}"));
    let mut g = c.benchmark_group("suite");
    // Plans take 0.1–10 s: one iteration per sample, the fewest samples criterion allows, and
    // the shortest warm-up (criterion still runs one plan for it).
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
    let config = PlannerConfig::default();
    for p in &suite.problems {
        let map = load_map(&p.map).unwrap_or_else(|e| panic!("{e}"));
        let robot = load_robot(&p.robot).unwrap_or_else(|e| panic!("{e}"));
        g.bench_function(&p.name, |b| b.iter(|| plan(&map, &robot, &config).expect("the suite's problems are valid")));
    }
    g.finish();
}

criterion_group!(benches, bench_suite);
criterion_main!(benches);
