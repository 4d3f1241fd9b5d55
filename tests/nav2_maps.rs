//! Nav2's own maps (issue 11's last target): imported with `import-ros`, the exact disc bound
//! is found on them (their rectangles abut everywhere, so only the corners of the cells' union
//! are tangent circles), and the planner certifies within 3 % of it.
//!
//! Sized for CI: one plan (the depot with the 0.6 × 0.4 m diff-drive, about 3 s in release) and
//! three exact bounds (under half a second each). The warehouse rows and the timings are in
//! `docs/search.md` and `benches/reference/nav2.md`.

mod common;

use common::{bin, robot_path, root, TempDir};
use slimepath::bound::{self, PathKind, Search};
use slimepath::planner::{plan, PlannerConfig};
use slimepath::robot::Robot;
use slimepath::task::Map;
use std::path::Path;

/// `tests/data/ros/YAML` imported with `import-ros` between `start` and `goal`, loaded back.
fn import(dir: &TempDir, yaml: &str, start: &str, goal: &str) -> Map {
    let out = dir.path().join(yaml.replace(".yaml", ".ron"));
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(root("tests/data/ros").join(yaml))
        .args(["--start", start, "--goal", goal, "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    slimepath::io::map::load_map(&out).unwrap()
}

/// `robots/NAME`.
fn robot(name: &str) -> Robot {
    slimepath::io::urdf::load_robot(Path::new(&robot_path(name))).unwrap()
}

/// The exact bound of `robot` on `map` (the largest disc about `base_link` in its footprint), m;
/// fails unless the search was exact.
fn exact_bound(map: &Map, robot: &Robot) -> f64 {
    let r = bound::base_link_disc_radius(&robot.footprint);
    match bound::search(&map.world, map.start, map.goal, r) {
        Search::Found(p, PathKind::Exact) => p.length,
        other => panic!("no exact bound for r = {r}: {other:?}"),
    }
}

/// The depot's 1,327 rectangles have 5,310 convex corners, more than the exact search takes;
/// 2,223 of them are corners of the cells' union, so the bound is exact (it was a corridor
/// path of 32.79 m before). The values are pinned to catch any change of the search.
#[test]
fn nav2_depot_and_turtlebot3_world_bounds_are_exact() {
    let dir = TempDir::new("bounds");
    let depot = import(&dir, "nav2_depot.yaml", "1.5,1.5", "28,13.5");
    let world = import(&dir, "nav2_turtlebot3_world.yaml", "-1.9,-0.5", "1.9,0.5");
    let cases = [
        (&depot, "disc-agv.urdf", 29.150_972_883_8),
        (&depot, "rect-diffdrive.urdf", 29.119_121_266_9),
        (&world, "disc-agv.urdf", 4.272_336_492_1),
        (&world, "rect-diffdrive.urdf", 4.095_159_845_0),
    ];
    for (map, name, expected) in cases {
        let length = exact_bound(map, &robot(name));
        assert!((length - expected).abs() < 1e-6, "{}, {name}: {length} m, expected {expected} m", map.name);
    }
    // The straight line (29.090 m) is blocked for both discs.
    let straight = (depot.goal - depot.start).length();
    assert!((straight - 29.090_376).abs() < 1e-5 && 29.119 > straight, "{straight}");
}

/// The diff-drive (R_min 1 m) across the depot: certified, no shorter than the exact bound
/// (which would be a bug in one of them) and within 3 % of it.
#[test]
fn nav2_depot_rect_diffdrive_certifies_within_3_percent_of_the_exact_bound() {
    let dir = TempDir::new("plan");
    let depot = import(&dir, "nav2_depot.yaml", "1.5,1.5", "28,13.5");
    let rect = robot("rect-diffdrive.urdf");
    let bound = exact_bound(&depot, &rect);
    let config = PlannerConfig::default().with_seed(1);
    let plan = plan(&depot, &rect, &config).unwrap();
    let cert = &plan.certificate;
    assert!(cert.feasible(), "not certified: {cert:?}");
    assert!(cert.length >= bound - 1e-9, "{} m is shorter than the bound {bound} m", cert.length);
    assert!(cert.length <= 1.03 * bound, "{} m is more than 3 % over the bound {bound} m", cert.length);
}

/// The diff-drive (R_min 1 m) between the turtlebot3 world's pillars, free headings: no smooth
/// curve certifies (the disc seeds squeeze through with turns tighter than R_min), so the
/// pipeline falls back on the route search's arcs (`maneuver::rescue_with_route`): certified,
/// one forward run, no shorter than the exact bound and within 3 % of it; the smooth plan alone
/// fails, and the provenance says so.
#[test]
fn nav2_turtlebot3_world_rect_diffdrive_is_rescued_by_the_route_within_3_percent() {
    use slimepath::maneuver::{plan_pipeline, AnyPlan, PlannedSegment, SegmentCurve, Stage, StageResult};
    let dir = TempDir::new("rescue");
    let world = import(&dir, "nav2_turtlebot3_world.yaml", "-1.9,-0.5", "1.9,0.5");
    let rect = robot("rect-diffdrive.urdf");
    let bound = exact_bound(&world, &rect);
    let config = PlannerConfig::default().with_seed(1);
    let alone = plan(&world, &rect, &config).unwrap();
    assert!(!alone.feasible(), "the smooth planner alone now certifies");
    let outcome = plan_pipeline(&world.world, &rect, world.endpoints(), &config, None).unwrap();
    let p = &outcome.provenance;
    assert_eq!(p.stage, Stage::RouteFallback);
    let ran: Vec<(Stage, &StageResult)> = p.attempts.iter().map(|a| (a.stage, &a.result)).collect();
    let AnyPlan::Maneuvers(rescued) = outcome.plan else { panic!("no route fallback") };
    assert_eq!(
        ran,
        [
            (Stage::ForwardPlanner, &StageResult::NotCertified { length: alone.certificate.length }),
            (Stage::RouteFallback, &StageResult::Certified { length: rescued.length() }),
        ]
    );
    assert!(rescued.feasible());
    assert!(matches!(
        rescued.segments.as_slice(),
        [PlannedSegment::Drive { curve: SegmentCurve::Arcs { clear: true, .. }, .. }]
    ));
    let length = rescued.length();
    assert!(length >= bound - 1e-9 && length <= 1.03 * bound, "{length} m against the bound {bound} m");
}

/// The same diff-drive allowed to reverse: route first's search finds that the best route drives
/// forward only, so (both ends free) it leaves the plan to the forward planner, which certifies
/// nothing; the suite then falls back on the route's arcs as `plan` does (it used to stop at
/// the failed forward plan).
#[test]
fn nav2_turtlebot3_world_reversing_rect_diffdrive_is_rescued_in_the_suite_too() {
    use slimepath::suite::{plan_problem, PlannedBy};
    let dir = TempDir::new("suite-rescue");
    let world = import(&dir, "nav2_turtlebot3_world.yaml", "-1.9,-0.5", "1.9,0.5");
    let mut rect = robot("rect-diffdrive.urdf");
    rect.capabilities.reverse = true;
    let bound = exact_bound(&world, &rect);
    let run = plan_problem(&world, &rect, &PlannerConfig::default().with_seed(1)).unwrap();
    assert!(run.feasible, "{run:?}");
    assert_eq!(run.planned_by, PlannedBy::Route);
    assert!(run.length >= bound - 1e-9, "{} m against the bound {bound} m", run.length);
    let search = run.route_search.expect("the fallback's route search");
    assert_eq!(search.stop, slimepath::search::SearchStop::Found);
    let route = search.length.expect("a route");
    assert!((route - run.length).abs() < 1e-9, "the plan is the route's arcs: {} m, route {route} m", run.length);
}
