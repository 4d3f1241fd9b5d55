//! The planner with the global search: problems the disc seeds alone could not solve are now
//! certified on the continuous curve (never "feasible" on a sample check).

mod common;

use common::{load_map, load_robot};
use slimepath::certify::{certify, CertifyConfig};
use slimepath::cost::Endpoints;
use slimepath::geometry::curve::EndHeadings;
use slimepath::geometry::Point;
use slimepath::planner::{plan_in, PlannerConfig};
use std::path::Path;

/// The Ackermann car from (2, 1) heading east into the aisle between rows 4 and 5, heading
/// east: exit 5 before the search (the disc seeds ignore the turning radius and the headings).
#[test]
fn the_car_enters_the_warehouse_aisle_with_both_headings_fixed() {
    let map = load_map("warehouse.ron");
    let robot = load_robot("ackermann-car.urdf");
    let endpoints = Endpoints {
        start: Point::new(2.0, 1.0),
        goal: Point::new(20.0, 13.8),
        headings: EndHeadings { start: Some(0.0), goal: Some(0.0) },
    };
    let plan = plan_in(&map.world, &robot, endpoints, &PlannerConfig { seed: 1, ..Default::default() }).unwrap();
    assert!(plan.feasible(), "{:?}", plan.certificate);
    // Re-certify independently of the planner's own bookkeeping, and check the end headings.
    let cert = certify(&plan.curve, &map.world, &robot, &CertifyConfig::default());
    assert!(cert.feasible());
    assert!(plan.curve.heading(0.0).abs() < 1e-9);
    assert!(plan.curve.heading(1.0).abs() < 1e-9);
    // OMPL's BIT* on Dubins curves (10 s) found 28.1 m; the straight-line distance is 18.8 m.
    assert!(plan.certificate.length < 28.1 * 1.05, "{}", plan.certificate.length);
}

/// The car in `clutter-100` with free headings: 2 of 20 seeds certified before the search.
#[test]
fn the_car_crosses_clutter_100_on_several_seeds() {
    let map = load_map("clutter-100.ron");
    let robot = load_robot("ackermann-car.urdf");
    let endpoints = Endpoints { start: map.start, goal: map.goal, headings: EndHeadings::default() };
    for seed in [0, 1, 2] {
        let plan = plan_in(&map.world, &robot, endpoints, &PlannerConfig { seed, ..Default::default() }).unwrap();
        assert!(plan.feasible(), "seed {seed}: {:?}", plan.certificate);
    }
}

/// A walled-off goal: no feasible path, and the report says the route search found the goal
/// unreachable (it stops before expanding anything).
#[test]
fn a_walled_off_goal_is_not_feasible_and_the_report_says_why() {
    let map = load_map("walled-off.ron");
    let robot = load_robot("point.urdf");
    let config = PlannerConfig { seed: 1, iterations: Some(5), ..Default::default() };
    let plan = plan_in(&map.world, &robot, map.endpoints(), &config).unwrap();
    assert!(!plan.feasible());
    let search = plan.route_search.clone().expect("the route search runs when no disc seed exists");
    assert_eq!(search.stop, slimepath::search::SearchStop::GoalUnreachable);
    assert_eq!(search.expansions, 0);
    assert!(search.length.is_none());
    let report = slimepath::io::output::PlanReport::new(&plan, Path::new("walled-off.ron"), Path::new("point.urdf"));
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["route_search"]["stop"], "goal-unreachable");
}
