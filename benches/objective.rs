//! Objective evaluation, `Objective::evaluate` with a warm `Scratch` (allocation-free):
//! - `objective/point/{paper,swept}-s1`: the point robot on paper scenario 1 (25 unit circles,
//!   100 samples), nodes (-6,3), (0,-2), (5,-5) (the paper-spec §4 test vector), with the
//!   paper's sample-only term (`ObjectiveConfig::paper()`), the default swept term, and the
//!   chord term (`CollisionTerm::Chord`, what slimepath's search and refinement use for a point
//!   robot; here with the default 100 samples and uniform knots);
//! - `objective/point/mine-drift`: the point robot on `maps/mine-drift.ron` (two large concave
//!   polygons, split into convex parts and, for the broad phase, along a 2 m grid), default swept
//!   term, 100 samples, nodes on the drift's centreline (12.5,7), (20.5,15.5), (30.5,18.2);
//!   `objective/ackermann/mine-drift` the same with `robots/ackermann-car.urdf` (1.2 × 0.6 m
//!   chassis and a lidar disc);
//! - `objective/rect/warehouse-{line,aisles}`: the 0.6 × 0.4 m rectangle on `maps/warehouse.ron`,
//!   3 nodes on the straight start–goal line (through the racks), and 3 nodes along the aisles
//!   (a clear path);
//! - `objective/rect/generated/N`: the rectangle on generated maps of N = 100, 1,000, 10,000
//!   polygons (seed 1), 3 nodes on the start–goal diagonal; `objective/rect-paper-term/…` the
//!   same with the paper's sample-only term (no swept margin), as a diagnostic;
//! - `objective/rect/generated-local/N`: the same maps, but always the same 22.6 m path, from
//!   (2, 2) to (18, 18) with 3 nodes on that diagonal (the 100-polygon map's start and goal).
//!   The generator keeps the obstacle density constant, so this path meets as many obstacles on
//!   every map and the growth isolates the obstacle count (the BVH's depth), which is what the
//!   ≤ 3× target is about; on `generated/N` the path is also 10× longer with the same 100
//!   samples, so each sample's swept margin (half the spacing) covers 10× more area.
//!
//! `cargo bench --bench objective -- --warm-up-time 1 --measurement-time 3`

mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use slimepath::cost::{CollisionTerm, Endpoints, Objective, ObjectiveConfig, Scratch};
use slimepath::geometry::{Point, Real};
use slimepath::planner::endpoints_of;
use slimepath::robot::Robot;
use slimepath::world::World;
use std::hint::black_box;
use std::time::Duration;

/// Measures `objective.evaluate(nodes)` with a scratch warmed by one evaluation first.
fn run(c: &mut Criterion, id: &str, objective: &Objective<'_>, nodes: &[Real]) {
    let mut scratch = Scratch::default();
    objective.evaluate(nodes, &mut scratch);
    c.bench_function(&format!("objective/{id}"), |b| b.iter(|| objective.evaluate(black_box(nodes), &mut scratch)));
}

/// The objective of `robot` on `world` between `endpoints`, with `config`.
fn objective<'a>(world: &'a World, robot: &'a Robot, endpoints: Endpoints, config: ObjectiveConfig) -> Objective<'a> {
    Objective { world, robot, endpoints, config }
}

/// The point robot (and the car) on scenario 1 and the mine drift.
fn bench_point(c: &mut Criterion) {
    let map = common::map("paper-scenario-1.ron");
    let robot = common::robot("point.urdf");
    let nodes = [-6.0, 3.0, 0.0, -2.0, 5.0, -5.0];
    let chord = ObjectiveConfig { collision: CollisionTerm::Chord, ..Default::default() };
    for (name, config) in
        [("paper-s1", ObjectiveConfig::paper()), ("swept-s1", ObjectiveConfig::default()), ("chord-s1", chord)]
    {
        let obj = objective(&map.world, &robot, endpoints_of(&map), config);
        run(c, &format!("point/{name}"), &obj, &nodes);
    }
    let map = common::map("mine-drift.ron");
    let obj = objective(&map.world, &robot, endpoints_of(&map), ObjectiveConfig::default());
    let centreline = [12.5, 7.0, 20.5, 15.5, 30.5, 18.2];
    run(c, "point/mine-drift", &obj, &centreline);
    let car = common::robot("ackermann-car.urdf");
    let obj = objective(&map.world, &car, endpoints_of(&map), ObjectiveConfig::default());
    run(c, "ackermann/mine-drift", &obj, &centreline);
}

/// The rectangle on the warehouse, through the racks and along the aisles.
fn bench_rect_warehouse(c: &mut Criterion) {
    let map = common::map("warehouse.ron");
    let robot = common::robot("rect-diffdrive.urdf");
    let ends = endpoints_of(&map);
    let line = common::nodes_on_line(ends.start, ends.goal, 3);
    // Bottom aisle → cross aisle x in [14, 16.5] → aisle between rows 4 and 5.
    let aisles = [9.0, 1.0, 15.25, 7.0, 15.25, 13.8];
    let obj = objective(&map.world, &robot, ends, ObjectiveConfig::default());
    run(c, "rect/warehouse-line", &obj, &line);
    run(c, "rect/warehouse-aisles", &obj, &aisles);
}

/// The rectangle on generated maps of growing obstacle count.
fn bench_rect_generated(c: &mut Criterion) {
    let robot = common::robot("rect-diffdrive.urdf");
    for n in [100, 1_000, 10_000] {
        let (world, ends) = common::generated(n);
        let nodes = common::nodes_on_line(ends.start, ends.goal, 3);
        let obj = objective(&world, &robot, ends, ObjectiveConfig::default());
        run(c, &format!("rect/generated/{n}"), &obj, &nodes);
        // Diagnostic: the paper's sample-only term has no swept margin, whose size grows with
        // the sample spacing (the path is 10x longer on the 10,000-polygon map), so this isolates
        // how the broad and narrow phase scale with the obstacle count.
        let obj = objective(&world, &robot, ends, ObjectiveConfig::paper());
        run(c, &format!("rect-paper-term/generated/{n}"), &obj, &nodes);
        let (start, goal) = (Point::new(2.0, 2.0), Point::new(18.0, 18.0));
        let local = Endpoints { start, goal, headings: Default::default() };
        let nodes = common::nodes_on_line(start, goal, 3);
        let obj = objective(&world, &robot, local, ObjectiveConfig::default());
        run(c, &format!("rect/generated-local/{n}"), &obj, &nodes);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench_point, bench_rect_warehouse, bench_rect_generated
}
criterion_main!(benches);
