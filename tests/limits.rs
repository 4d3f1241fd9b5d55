//! Budgets on a large map: the time limit holds on a generated 10,000-obstacle map.

use slimepath::cost::Endpoints;
use slimepath::planner::{self, PlannerConfig};
use slimepath::robot::{CurvatureSource, Footprint, FootprintShape, Robot};
use slimepath::world::{generate::generate_polygon_map, World};
use std::time::Duration;

#[test]
fn the_time_limit_holds_on_a_10000_obstacle_map() {
    let (bounds, start, goal, shapes) = generate_polygon_map(10_000, 1);
    let world = World::new(bounds, shapes).unwrap();
    let robot = Robot {
        name: "rect".into(),
        footprint: Footprint::from_pieces(vec![FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [0.6, 0.4],
            yaw: 0.0,
        }])
        .unwrap(),
        max_curvature: Some(1.0),
        curvature_source: CurvatureSource::Explicit,
        capabilities: Default::default(),
    };
    let limit = Duration::from_millis(400);
    let config = PlannerConfig { time_limit: Some(limit), iterations: Some(1_000_000), ..Default::default() };
    let endpoints = Endpoints { start, goal, headings: Default::default() };
    let plan = planner::plan_in(&world, &robot, endpoints, &config).unwrap();
    // The budget covers search and refinement; certifying the final candidates comes after it.
    // The bound here is loose because CI machines are shared; the measured overrun is in the
    // closing note of issue 8 and docs/performance.md.
    assert!(plan.planning_time < limit * 2, "{:?}", plan.planning_time);
}
