//! Whole plans, certification included (`planner::plan` / `plan_in`), seed 0:
//! - `plan/default/s{1,2}`: the point robot on the paper scenarios with
//!   `PlannerConfig::default()`, i.e. `Method::Slimepath` (seeded adaptive LRSMA, pattern-search
//!   refinement, certification with repair);
//! - `plan/paper/s{1,2}`: the same with `Method::Paper` (the paper's full method: adaptive run
//!   and form-2 run), and `plan/adaptive/s1` (the paper's adaptive run alone);
//! - `plan/default/warehouse-rect`: `robots/rect-diffdrive.urdf` on `maps/warehouse.ron`;
//! - `plan/default/mine-drift-ackermann`: `robots/ackermann-car.urdf` on `maps/mine-drift.ron`;
//! - `plan/rect/generated/10000`: the 0.6 × 0.4 m rectangle on the generated 10,000-polygon map
//!   (default method); `plan/rect-paper/generated/10000` the same with `Method::Paper`;
//! - `plan/rect/generated/1000/{serial,parallel}`: the rectangle on the 1,000-polygon map with
//!   the default method, population evaluation serial and with rayon (`config.parallel`);
//!   `plan/rect-paper/generated/1000/{serial,parallel}` the same with `Method::Paper`, whose
//!   time is all population evaluation.
//!
//! `cargo bench --bench plan -- --warm-up-time 1 --measurement-time 3`

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use slimepath::planner::{plan, plan_in, Method, Plan, PlannerConfig};
use std::time::Duration;

/// Prints what one run of a benchmarked plan produced, so the timing can be read with it.
fn report(id: &str, p: &Plan) {
    eprintln!(
        "{id}: feasible {}, length {:.2} m, {} nodes, {} evaluations, {} iterations",
        p.feasible(),
        p.certificate.length,
        p.nodes.len(),
        p.evaluations,
        p.iterations
    );
}

fn bench_paper_scenarios(c: &mut Criterion) {
    let robot = common::robot("point.urdf");
    let paper = PlannerConfig::default().with_method(Method::Paper);
    assert_eq!(PlannerConfig::default().method, Method::Slimepath, "plan/default/* is meant to time slimepath");
    let mut g = c.benchmark_group("plan");
    g.sample_size(10);
    for s in [1, 2] {
        let map = common::map(&format!("paper-scenario-{s}.ron"));
        for (name, config) in [("default", PlannerConfig::default()), ("paper", paper.clone())] {
            let id = format!("{name}/s{s}");
            report(&format!("plan/{id}"), &plan(&map, &robot, &config).expect("plans"));
            g.bench_function(id, |b| b.iter(|| plan(&map, &robot, &config).expect("plans")));
        }
    }
    // The paper's adaptive run alone (its Table 2-3 time is for this procedure).
    let adaptive = PlannerConfig::default().with_method(Method::Adaptive);
    let map = common::map("paper-scenario-1.ron");
    report("plan/adaptive/s1", &plan(&map, &robot, &adaptive).expect("plans"));
    g.bench_function("adaptive/s1", |b| b.iter(|| plan(&map, &robot, &adaptive).expect("plans")));
    g.finish();
}

fn bench_footprints(c: &mut Criterion) {
    let mut g = c.benchmark_group("plan/default");
    g.sample_size(10);
    let config = PlannerConfig::default();
    for (id, map, robot) in [
        ("warehouse-rect", "warehouse.ron", "rect-diffdrive.urdf"),
        ("mine-drift-ackermann", "mine-drift.ron", "ackermann-car.urdf"),
    ] {
        let (map, robot) = (common::map(map), common::robot(robot));
        report(&format!("plan/default/{id}"), &plan(&map, &robot, &config).expect("plans"));
        g.bench_function(id, |b| b.iter(|| plan(&map, &robot, &config).expect("plans")));
    }
    g.finish();
}

fn bench_rect_generated(c: &mut Criterion) {
    let robot = common::robot("rect-diffdrive.urdf");
    let large = common::generated(10_000);
    let small = common::generated(1_000);
    for (group, method) in [("plan/rect/generated", Method::Slimepath), ("plan/rect-paper/generated", Method::Paper)] {
        let mut g = c.benchmark_group(group);
        g.sample_size(10);
        let (world, ends) = &large;
        let config = PlannerConfig::default().with_method(method);
        report(&format!("{group}/10000"), &plan_in(world, &robot, *ends, &config).expect("plans"));
        g.bench_function("10000", |b| b.iter(|| plan_in(world, &robot, *ends, &config).expect("plans")));
        let (world, ends) = &small;
        for parallel in [false, true] {
            let config = PlannerConfig::default().with_parallel(parallel).with_method(method);
            let name = if parallel { "1000/parallel" } else { "1000/serial" };
            report(&format!("{group}/{name}"), &plan_in(world, &robot, *ends, &config).expect("plans"));
            g.bench_function(name, |b| b.iter(|| plan_in(world, &robot, *ends, &config).expect("plans")));
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench_paper_scenarios, bench_footprints, bench_rect_generated
}
criterion_main!(benches);
