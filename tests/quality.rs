//! Path quality of the default method, CI-sized: certified feasibility and length bounds on both
//! paper scenarios and on polygon maps with footprints. The lower bounds are exact shortest
//! paths (`slimepath::bound`), so "within x % of the bound" is a statement about optimality.

use slimepath::io::{map, urdf};
use slimepath::planner::{self, PlannerConfig};
use std::path::Path;

fn load(m: &str, r: &str) -> (map::Map, slimepath::robot::Robot) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    (map::load_map(&root.join("maps").join(m)).unwrap(), urdf::load_robot(&root.join("robots").join(r)).unwrap())
}

/// Plans `seeds` seeds with the default method; every plan must be certified feasible, and
/// every length between the exact lower bound and `max_ratio` times it.
fn check(m: &str, r: &str, seeds: u64, bound_radius: f64, max_ratio: f64) {
    let (map, robot) = load(m, r);
    let bound = slimepath::bound::shortest_path(&map.world, map.start, map.goal, bound_radius).unwrap().length;
    for seed in 0..seeds {
        let plan = planner::plan(&map, &robot, &PlannerConfig { seed, ..Default::default() }).unwrap();
        let c = &plan.certificate;
        assert!(plan.feasible(), "{m} {r} seed {seed}: {c:?}");
        assert!(c.length >= bound - 1e-6, "{m} {r} seed {seed}: {} below the lower bound {bound}", c.length);
        assert!(c.length <= bound * max_ratio, "{m} {r} seed {seed}: {} > {max_ratio} × {bound}", c.length);
    }
}

#[test]
fn paper_scenario_1_within_2_percent_of_the_shortest_path() {
    // Bound 30.971 m; issue target for the median 31.50 m (1.7 %).
    check("paper-scenario-1.ron", "point.urdf", 3, 0.0, 1.02);
}

#[test]
fn paper_scenario_2_within_1_percent_of_the_shortest_path() {
    // Bound 29.695 m; issue target for the median 30.20 m (1.7 %).
    check("paper-scenario-2.ron", "point.urdf", 3, 0.0, 1.01);
}

#[test]
fn footprints_on_polygon_maps_are_certified_and_near_the_bound() {
    // Lower bound: the disc of the footprint's inscribed half-width (0.2 m for the 0.6 × 0.4 m
    // robot, 0.3 m for the disc AGV); the curvature limit and the real footprint cost more.
    check("u-trap.ron", "rect-diffdrive.urdf", 2, 0.2, 1.05);
    check("warehouse.ron", "disc-agv.urdf", 2, 0.3, 1.08);
    check("warehouse.ron", "rect-diffdrive.urdf", 2, 0.2, 1.15);
}

#[test]
fn a_car_in_two_metre_aisles_and_a_rectangle_in_clutter_are_certified() {
    // The Ackermann car (1.65 m turning radius, 1.2 × 0.6 m body) in the warehouse's 2 m aisles
    // and the rectangle among 100 polygons: both needed the C2-spline refinement (PCHIP's
    // curvature jumps at the nodes broke the car's limit). Car: 26.05 m against the 25.07 m of
    // the 0.15 m disc about its rear axle (the largest inside the chassis; `bound --robot`);
    // rectangle: 23.79 m against the 0.2 m disc's 23.01 m. Since the footprint includes the
    // front wheels swept through their steering range (0.33 m out from the centre line, wider
    // than the 0.6 m chassis), the car's paths are about 0.5 % longer (26.19 m on seed 1).
    check("warehouse.ron", "ackermann-car.urdf", 2, 0.15, 1.05);
    check("clutter-100.ron", "rect-diffdrive.urdf", 2, 0.2, 1.05);
}

#[test]
fn a_disc_in_clutter_is_not_trapped_by_a_gap_exactly_its_width() {
    // The exact shortest path of the 0.3 m disc (23.27 m) squeezes through a gap with no room
    // to spare; the roomier seed (a 0.45 m disc) leads to certified 23.93 m paths.
    check("clutter-100.ron", "disc-agv.urdf", 3, 0.3, 1.035);
}

// The rectangle's certified crossing of the generated 10,000-polygon map is asserted in
// `tests/limits.rs`, beside the same crossing under a time limit.
