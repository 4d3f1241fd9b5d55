//! Time limits: how long a plan given a wall-clock budget really takes. The budget is checked
//! between iterations (and between refinement rounds), and certifying and selecting the final
//! candidates come after it, so a plan runs somewhat past its limit; these benches measure by how
//! much. (The tests only check what the budget does to the plan, `tests/limits.rs` and
//! `tests/plan.rs`: timing assertions on a shared machine are either loose or flaky.)
//!
//! - `limits/paper-s1/200ms`: `Method::Paper` on paper scenario 1 (point robot) with 100,000
//!   iterations (about 7 s of work) and a 200 ms limit;
//! - `limits/rect-generated-10000/400ms`: the default method, `robots/rect-diffdrive.urdf` on
//!   the generated 10,000-polygon map (seed 1), whose unlimited plan takes about 2.2 s, with a
//!   400 ms limit.
//!
//! Before timing each case the bench prints one plan's time and its overrun past the limit.
//! A median near the limit is the goal; the overrun is the median minus the limit.
//!
//! `cargo bench --bench limits -- --warm-up-time 1 --measurement-time 5`

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use slimepath::cost::Endpoints;
use slimepath::planner::{plan_in, Method, PlannerConfig};
use slimepath::robot::Robot;
use slimepath::world::World;
use std::time::Duration;

/// Plans once and prints the plan's time against its limit and why each run stopped.
fn report(id: &str, world: &World, robot: &Robot, ends: Endpoints, config: &PlannerConfig) {
    let p = plan_in(world, robot, ends, config).expect("plans");
    let limit = config.time_limit.expect("a limit").as_secs_f64();
    let took = p.planning_time.as_secs_f64();
    let stops: Vec<String> = p.runs.iter().map(|r| format!("{} {:?}", r.name, r.termination)).collect();
    eprintln!(
        "{id}: {:.1} ms against a {:.0} ms limit (overrun {:+.1} ms, {:+.0} %), {} iterations, runs: {}",
        took * 1e3,
        limit * 1e3,
        (took - limit) * 1e3,
        (took / limit - 1.0) * 100.0,
        p.iterations,
        stops.join(", ")
    );
}

fn bench_time_limits(c: &mut Criterion) {
    let mut g = c.benchmark_group("limits");
    g.sample_size(10);

    let map = common::map("paper-scenario-1.ron");
    let point = common::robot("point.urdf");
    let ends = Endpoints { start: map.start, goal: map.goal, headings: Default::default() };
    let config = PlannerConfig::default()
        .with_method(Method::Paper)
        .with_iterations(Some(100_000))
        .with_time_limit(Some(Duration::from_millis(200)));
    report("limits/paper-s1/200ms", &map.world, &point, ends, &config);
    g.bench_function("paper-s1/200ms", |b| b.iter(|| plan_in(&map.world, &point, ends, &config).expect("plans")));

    let (world, ends) = common::generated(10_000);
    let rect = common::robot("rect-diffdrive.urdf");
    let config =
        PlannerConfig::default().with_time_limit(Some(Duration::from_millis(400))).with_iterations(Some(1_000_000));
    report("limits/rect-generated-10000/400ms", &world, &rect, ends, &config);
    g.bench_function("rect-generated-10000/400ms", |b| {
        b.iter(|| plan_in(&world, &rect, ends, &config).expect("plans"))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(5));
    targets = bench_time_limits
}
criterion_main!(benches);
