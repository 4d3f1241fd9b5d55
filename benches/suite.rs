//! The benchmark suites: one whole plan (route search, refinement, certification) per problem,
//! with the default method and seed 0, as `slimepath plan --seed 0` runs it.
//!
//! - `suite/NAME`: the heading-constrained suite of issue 11 (`maps/suite/suite.ron`, see
//!   [`slimepath::suite`]), planned forward.
//! - `reverse/NAME`: issue 12's suite of problems that need reversing or turning on the spot
//!   (`maps/reverse/suite.ron`), planned as `slimepath batch --suite` plans them
//!   ([`slimepath::suite::plan_problem`]: [`slimepath::maneuver::plan_maneuvers`] with the
//!   manifest's capabilities, the forward planner when it leaves the problem to it).
//!
//! Each problem is its own benchmark, timed over criterion's smallest sample (10 plans, after
//! one warm-up plan), so the whole file costs about 11 plans per problem. Certified counts,
//! lengths, cusps and the route search's verdict come from
//! `slimepath batch --suite MANIFEST --seeds 3`, not from here.
//!
//! `cargo bench --bench suite` (all), `cargo bench --bench suite -- suite/parking` (one kind),
//! `cargo bench --bench suite -- reverse/` (the reversing suite).

use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, SamplingMode};
use slimepath::io::{map::load_map, urdf::load_robot};
use slimepath::planner::{plan, PlannerConfig};
use slimepath::suite::{load_problem_robot, load_suite, plan_problem};
use std::path::Path;
use std::time::Duration;

/// Plans take 0.1 s to minutes: one iteration per sample, the fewest samples criterion allows,
/// and the shortest warm-up (criterion still runs one plan for it).
fn few_samples(g: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
}

fn manifest(name: &str) -> slimepath::suite::Suite {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(name);
    load_suite(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn bench_suite(c: &mut Criterion) {
    let suite = manifest("maps/suite/suite.ron");
    let mut g = c.benchmark_group("suite");
    few_samples(&mut g);
    let config = PlannerConfig::default();
    for p in &suite.problems {
        let map = load_map(&p.map).unwrap_or_else(|e| panic!("{e}"));
        let robot = load_robot(&p.robot).unwrap_or_else(|e| panic!("{e}"));
        g.bench_function(&p.name, |b| b.iter(|| plan(&map, &robot, &config).expect("the suite's problems are valid")));
    }
    g.finish();
}

fn bench_reverse(c: &mut Criterion) {
    let suite = manifest("maps/reverse/suite.ron");
    let mut g = c.benchmark_group("reverse");
    few_samples(&mut g);
    let config = PlannerConfig::default();
    for p in &suite.problems {
        let map = load_map(&p.map).unwrap_or_else(|e| panic!("{e}"));
        let robot = load_problem_robot(p, &Default::default()).unwrap_or_else(|e| panic!("{e}"));
        g.bench_function(&p.name, |b| {
            b.iter(|| plan_problem(&map, &robot, &config).expect("the suite's problems are valid"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_suite, bench_reverse);
criterion_main!(benches);
