//! The global search alone ([`slimepath::search::hybrid_astar`]) and whole plans that need it:
//! - `search/warehouse-car/{east,west}`: Hybrid-A* for `robots/ackermann-car.urdf` on
//!   `maps/warehouse.ron` from (2, 1, 0) to (20, 13.8) heading east (0) and west (π), on arcs
//!   and lines; `search/warehouse-car-cc/{east,west}` the same with the car's sharpness limit
//!   (continuous-curvature routes);
//! - `plan/warehouse-car/{east,west}`: `slimepath plan` on the same problems (search seed,
//!   refinement, certification);
//! - `plan/clutter-100-car`: the car on `maps/clutter-100.ron`, free headings;
//! - `bound/shortest-path/{paper-scenario-1,paper-scenario-2,clutter-100}/r0` and
//!   `bound/shortest-path/clutter-100/r0.3`: the exact shortest path (`bound::shortest_path`,
//!   the seeds' search and `slimepath bound`) of a point and of a 0.3 m disc;
//!   `bound/seed-path/generated-10000/r0.2`: the corridor search (`bound::seed_path`) across the
//!   generated 10,000-polygon map (seed 1), where the exact search gives up.
//!
//! `cargo bench --bench search -- --warm-up-time 1 --measurement-time 5`

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use slimepath::bound::{seed_path, shortest_path};
use slimepath::cost::Endpoints;
use slimepath::geometry::curve::EndHeadings;
use slimepath::geometry::Point;
use slimepath::planner::{plan_in, PlannerConfig};
use slimepath::search::{hybrid_astar, Pose2, SearchConfig};
use std::f64::consts::PI;

fn bench_search(c: &mut Criterion) {
    let map = common::map("warehouse.ron");
    let car = common::robot("ackermann-car.urdf");
    let kappa = car.max_curvature.expect("the car has a limit");
    // The arcs-and-lines lattice, and the continuous-curvature one at the car's own sharpness
    // limit (`cc`: curvature levels, clothoid ramps, CC analytic expansions; issue 21).
    for (group, sharpness) in [("search/warehouse-car", None), ("search/warehouse-car-cc", car.max_sharpness)] {
        let mut g = c.benchmark_group(group);
        g.sample_size(10);
        let config = SearchConfig::default().with_max_sharpness(sharpness);
        for (name, heading) in [("east", 0.0), ("west", PI)] {
            let (start, goal) = (Pose2::new(2.0, 1.0, 0.0), Pose2::new(20.0, 13.8, heading));
            let run = || hybrid_astar(&map.world, &car.footprint, kappa, start, Some(heading), goal, &config);
            let out = run();
            eprintln!(
                "{group}/{name}: {:?}, {:.2} m, {} expansions",
                out.stop,
                out.path.as_ref().map_or(f64::NAN, |p| p.length()),
                out.expansions
            );
            g.bench_function(name, |b| b.iter(run));
        }
        g.finish();
    }
}

fn bench_plans(c: &mut Criterion) {
    let car = common::robot("ackermann-car.urdf");
    let mut g = c.benchmark_group("plan");
    g.sample_size(10);
    let warehouse = common::map("warehouse.ron");
    for (name, heading) in [("east", 0.0), ("west", PI)] {
        let endpoints = Endpoints {
            start: Point::new(2.0, 1.0),
            goal: Point::new(20.0, 13.8),
            headings: EndHeadings { start: Some(0.0), goal: Some(heading) },
        };
        let config = PlannerConfig::default();
        let p = plan_in(&warehouse.world, &car, endpoints, &config).expect("plans");
        eprintln!("plan/warehouse-car/{name}: feasible {}, {:.2} m", p.feasible(), p.certificate.length);
        g.bench_function(format!("warehouse-car/{name}"), |b| {
            b.iter(|| plan_in(&warehouse.world, &car, endpoints, &config).expect("plans"))
        });
    }
    let clutter = common::map("clutter-100.ron");
    let endpoints = Endpoints { start: clutter.start, goal: clutter.goal, headings: EndHeadings::default() };
    let config = PlannerConfig::default();
    let p = plan_in(&clutter.world, &car, endpoints, &config).expect("plans");
    eprintln!("plan/clutter-100-car: feasible {}, {:.2} m", p.feasible(), p.certificate.length);
    g.bench_function("clutter-100-car", |b| {
        b.iter(|| plan_in(&clutter.world, &car, endpoints, &config).expect("plans"))
    });
    g.finish();
}

fn bench_bound(c: &mut Criterion) {
    let mut g = c.benchmark_group("bound");
    g.sample_size(20);
    for (name, r) in [("paper-scenario-1", 0.0), ("paper-scenario-2", 0.0), ("clutter-100", 0.0), ("clutter-100", 0.3)]
    {
        let map = common::map(&format!("{name}.ron"));
        let run = || shortest_path(&map.world, map.start, map.goal, r).expect("a path");
        eprintln!("bound/shortest-path/{name}/r{r}: {:.4} m", run().length);
        g.bench_function(format!("shortest-path/{name}/r{r}"), |b| b.iter(run));
    }
    let (world, ends) = common::generated(10_000);
    let run = || seed_path(&world, ends.start, ends.goal, 0.2).expect("a corridor path");
    let (path, kind) = run();
    eprintln!("bound/seed-path/generated-10000/r0.2: {:.3} m, {kind:?}", path.length);
    g.bench_function("seed-path/generated-10000/r0.2", |b| b.iter(run));
    g.finish();
}

criterion_group!(benches, bench_search, bench_plans, bench_bound);
criterion_main!(benches);
