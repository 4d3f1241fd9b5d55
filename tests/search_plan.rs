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
    let plan = plan_in(&map.world, &robot, endpoints, &PlannerConfig::default().with_seed(1)).unwrap();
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
        let plan = plan_in(&map.world, &robot, endpoints, &PlannerConfig::default().with_seed(seed)).unwrap();
        assert!(plan.feasible(), "seed {seed}: {:?}", plan.certificate);
    }
}

/// A walled-off goal: no feasible path, and the report says the route search found the goal
/// unreachable (it stops before expanding anything).
#[test]
fn a_walled_off_goal_is_not_feasible_and_the_report_says_why() {
    let map = load_map("walled-off.ron");
    let robot = load_robot("point.urdf");
    let config = PlannerConfig::default().with_seed(1).with_iterations(Some(5));
    let plan = plan_in(&map.world, &robot, map.endpoints(), &config).unwrap();
    assert!(!plan.feasible());
    let search = plan.route_search.clone().expect("the route search runs when no disc seed exists");
    assert_eq!(search.stop, slimepath::search::SearchStop::GoalUnreachable);
    assert_eq!(search.expansions, 0);
    assert!(search.length.is_none());
    let report = slimepath::output::PlanReport::new(&plan, Path::new("walled-off.ron"), Path::new("point.urdf"));
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["route_search"]["stop"], "goal-unreachable");
}

/// `maps/suite/parking-1-car.ron`: the car drives out of one stall and into another, both poses
/// fixed. The smooth refinement certified 35.67 m here (a detour: a curve with continuous
/// curvature cannot follow the turns at exactly κ_max that the short way needs); the
/// route-first plan of a car without a sharpness limit is the search's Dubins path itself,
/// proven clear, at the Dubins distance.
#[test]
fn a_parking_car_gets_the_searchs_own_arcs_at_the_dubins_distance() {
    use slimepath::maneuver::{plan_for, plans_route_first, AnyPlan, PlannedSegment, SegmentCurve};
    use slimepath::search::{dubins_length, Gear, Pose2};
    let map = load_map("suite/parking-1-car.ron");
    let mut robot = load_robot("ackermann-car.urdf");
    robot.max_sharpness = None;
    let endpoints = map.endpoints();
    assert!(plans_route_first(&robot, &endpoints, &slimepath::planner::Method::Slimepath));
    let config = PlannerConfig::default().with_seed(3);
    let AnyPlan::Maneuvers(plan) = plan_for(&map.world, &robot, endpoints, &config).unwrap() else {
        panic!("a car with fixed headings plans route first")
    };
    assert!(plan.feasible());
    let [PlannedSegment::Drive { gear: Gear::Forward, curve: SegmentCurve::Arcs { path, clear: true } }] =
        plan.segments.as_slice()
    else {
        panic!("one forward run of proven arcs: {:?}", plan.segments)
    };
    let kappa = robot.max_curvature.unwrap();
    assert!(path.pieces.iter().all(|a| a.kappa.abs() <= kappa * (1.0 + 1e-12) && a.sharpness == 0.0));
    let (s, g) = (map.start, map.goal);
    let from = Pose2::new(s.x, s.y, map.start_heading.unwrap());
    let to = Pose2::new(g.x, g.y, map.goal_heading.unwrap());
    let end = path.end();
    assert!((end.x - to.x).hypot(end.y - to.y) < 1e-9 && (end.theta - to.theta).sin().abs() < 1e-9, "{end:?}");
    let dubins = dubins_length(from, to, kappa).unwrap();
    assert!((plan.length() - dubins).abs() < 1e-6, "{} against the Dubins distance {dubins}", plan.length());
    // Independently of the planner's proof: the samples, read back as the arcs they lie on,
    // certify (the same check `slimepath check` runs on a CSV of them).
    let poses: Vec<_> = plan
        .samples(0.05)
        .iter()
        .map(|p| slimepath::maneuver::DirectedPose {
            x: p.x,
            y: p.y,
            theta: p.theta,
            direction: p.direction,
            kappa: Some(p.kappa),
        })
        .collect();
    let checks = slimepath::maneuver::certify_directed(&poses, &map.world, &robot, &CertifyConfig::default());
    assert_eq!(checks.len(), 1);
    assert!(checks[0].feasible, "{:?}", checks[0]);
    assert_eq!(checks[0].certified, "arcs-through-samples");
}

/// The same stalls for the shipped car, which declares a sharpness limit (σ_max = κ_max per
/// metre): its route is continuous-curvature, so its Dubins path's jumps from 0 to full lock
/// become clothoid ramps. It is then longer than the arcs, though by little (the car sets off
/// and arrives at full lock, where it stands), keeps |κ| ≤ κ_max and |dκ/ds| ≤ σ_max on every
/// piece, has no curvature jump, and ends on the goal pose.
#[test]
fn the_shipped_car_parks_along_a_continuous_curvature_route() {
    use slimepath::maneuver::{plan_for, AnyPlan, PlannedSegment, SegmentCurve};
    use slimepath::search::{dubins_length, Gear, Pose2};
    let map = load_map("suite/parking-1-car.ron");
    let robot = load_robot("ackermann-car.urdf");
    let (kappa, sigma) = (robot.max_curvature.unwrap(), robot.max_sharpness.expect("the shipped car declares one"));
    let config = PlannerConfig::default().with_seed(3);
    let AnyPlan::Maneuvers(plan) = plan_for(&map.world, &robot, map.endpoints(), &config).unwrap() else {
        panic!("a car with fixed headings plans route first")
    };
    assert!(plan.feasible());
    let [PlannedSegment::Drive { gear: Gear::Forward, curve: SegmentCurve::Arcs { path, clear: true } }] =
        plan.segments.as_slice()
    else {
        panic!("one forward run of proven pieces: {:?}", plan.segments)
    };
    assert!(path.max_curvature() <= kappa * (1.0 + 1e-12), "{}", path.max_curvature());
    assert!(path.max_sharpness() <= sigma * (1.0 + 1e-12) && path.max_sharpness() > 0.0, "{}", path.max_sharpness());
    let (jump, at) = path.largest_curvature_jump().unwrap();
    assert!(jump < 1e-9, "κ jumps by {jump} 1/m at s = {at} m");
    assert!(path.pieces.iter().any(|a| a.sharpness != 0.0), "clothoid ramps: {:?}", path.pieces);
    let (s, g) = (map.start, map.goal);
    let from = Pose2::new(s.x, s.y, map.start_heading.unwrap());
    let to = Pose2::new(g.x, g.y, map.goal_heading.unwrap());
    let end = path.end();
    assert!((end.x - to.x).hypot(end.y - to.y) < 1e-8 && (end.theta - to.theta).sin().abs() < 1e-9, "{end:?}");
    let dubins = dubins_length(from, to, kappa).unwrap();
    assert!(plan.length() > dubins + 1e-4, "{} is not longer than the arcs' {dubins}", plan.length());
    assert!(plan.length() < 1.01 * dubins, "{} against the Dubins distance {dubins}", plan.length());
}

/// With `smooth_forward_routes`, the route is also refined into a smooth curve; the plan keeps
/// whichever certifies shorter, so it is never longer than the arcs alone, and a kept smooth
/// curve is certified on the continuous curve with the end poses of the route.
#[test]
fn smoothing_a_forward_route_never_lengthens_it() {
    use slimepath::maneuver::{plan_for, AnyPlan, PlannedSegment, SegmentCurve};
    let map = load_map("suite/racks-1-rect.ron");
    let robot = load_robot("rect-diffdrive.urdf");
    let plan_with = |smooth| {
        let config = PlannerConfig::default().with_seed(1).with_smooth_forward_routes(smooth);
        match plan_for(&map.world, &robot, map.endpoints(), &config).unwrap() {
            AnyPlan::Maneuvers(m) => m,
            AnyPlan::Forward(_) => panic!("route first"),
        }
    };
    let (arcs, smoothed) = (plan_with(false), plan_with(true));
    assert!(arcs.feasible() && smoothed.feasible());
    assert!(matches!(arcs.segments[0], PlannedSegment::Drive { curve: SegmentCurve::Arcs { .. }, .. }));
    assert!(smoothed.length() <= arcs.length(), "{} > {}", smoothed.length(), arcs.length());
    if let PlannedSegment::Drive { curve: SegmentCurve::Smooth(p), .. } = &smoothed.segments[0] {
        let cert = certify(&p.curve, &map.world, &robot, &CertifyConfig::default());
        assert!(cert.feasible());
        assert!((p.curve.heading(0.0) - map.start_heading.unwrap()).sin().abs() < 1e-9);
    }
}

/// `slimepath plan` writes the route-first plan as a segmented report, which `slimepath check`
/// certifies again from the file (exit 0 both times).
#[test]
fn the_cli_writes_a_route_first_plan_that_check_certifies() {
    let d = common::tmpdir("route-first");
    let out = d.join("plan.json");
    let (map, robot) = (common::map_path("suite/parking-1-rect.ron"), common::robot_path("rect-diffdrive.urdf"));
    let o = common::plan_cli(&map, &robot, &["--seed", "1", "--out", common::s(&out), "-q"]);
    assert_eq!(common::code(&o), 0, "{}", common::stderr(&o));
    assert!(common::stdout(&o).contains("the route's arcs and lines"), "{}", common::stdout(&o));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(report["segments"][0]["kind"], "arcs");
    assert_eq!(report["cusps"], 0);
    let o = common::check_cli(&map, &robot, &out);
    assert_eq!(common::code(&o), 0, "{}", common::stderr(&o));
}

/// `maps/suite/track-1-car.ron`, the car with its sharpness limit (σ_max = 0.607 1/m²): by
/// default the answer is the search's continuous-curvature route itself; with
/// `smooth_forward_routes` the route is refined into a C2 spline clamped to its end poses,
/// which is kept because it certifies shorter. Certified again here, independently: collision,
/// κ_max and σ_max proven on the continuous curve, a proven |dκ/ds| bound above every sampled
/// value, no curvature jump, and the route's end poses.
#[test]
fn track_1_car_keeps_the_refined_cc_route_which_certifies_its_sharpness() {
    use slimepath::geometry::curve::Interpolation;
    use slimepath::maneuver::{plan_for, AnyPlan, ManeuverPlan, PlannedSegment, SegmentCurve};
    let map = load_map("suite/track-1-car.ron");
    let robot = load_robot("ackermann-car.urdf");
    let sigma = robot.max_sharpness.expect("the car declares a sharpness limit");
    let plan_with = |smooth| -> ManeuverPlan {
        let config = PlannerConfig::default().with_seed(1).with_smooth_forward_routes(smooth);
        match plan_for(&map.world, &robot, map.endpoints(), &config).unwrap() {
            AnyPlan::Maneuvers(m) => m,
            AnyPlan::Forward(_) => panic!("a car with a fixed start heading plans route first"),
        }
    };
    let route = plan_with(false);
    assert!(route.feasible());
    assert!(matches!(
        route.segments.as_slice(),
        [PlannedSegment::Drive { curve: SegmentCurve::Arcs { clear: true, .. }, .. }]
    ));
    let plan = plan_with(true);
    assert!(plan.feasible());
    let [PlannedSegment::Drive { curve: SegmentCurve::Smooth(smooth), .. }] = plan.segments.as_slice() else {
        panic!("one refined run: {:?}", plan.segments)
    };
    assert_eq!(smooth.interpolation, Interpolation::ClampedSpline);
    assert!(
        smooth.certificate.length < route.length(),
        "{} against the route's {}",
        smooth.certificate.length,
        route.length()
    );
    let cert = certify(&smooth.curve, &map.world, &robot, &CertifyConfig::default());
    assert!(cert.feasible() && cert.sharpness_ok(), "{cert:?}");
    let bound = cert.max_sharpness_bound.unwrap();
    assert!(bound <= sigma * (1.0 + 1e-9), "{bound}");
    let samples = smooth.curve.sample_by_arc_length(0.01);
    for w in samples.windows(2) {
        let sharpness = (w[1].kappa - w[0].kappa).abs() / (w[1].s - w[0].s);
        assert!(sharpness <= bound * (1.0 + 1e-6), "|dκ/ds| {sharpness} at s = {} above {bound}", w[0].s);
    }
    let (start, goal) = (map.start_heading.unwrap(), map.goal_heading.unwrap());
    assert!((smooth.curve.heading(0.0) - start).sin().abs() < 1e-9);
    assert!((smooth.curve.heading(1.0) - goal).sin().abs() < 1e-9);
}
