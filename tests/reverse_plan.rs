//! Plans that reverse and turn on the spot (issue 12), end to end through the library: the
//! segments are certified, the real (body) footprint at dense body poses is clear by an
//! independent oracle, cusps join segments at one pose, and forward-capable routes are left to
//! the forward planner.

use slimepath::geometry::{curve::EndHeadings, Point, Pose, Vector};
use slimepath::maneuver::{plan_maneuvers, Capabilities, ManeuverPlan, Maneuvers, PlannedSegment};
use slimepath::planner::PlannerConfig;
use slimepath::robot::{Footprint, FootprintShape, Robot};
use slimepath::search::Gear;
use slimepath::task::Endpoints;
use slimepath::world::{Bounds, ObstacleShape, World};
use std::f64::consts::PI;

fn dead_end() -> World {
    let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(30.0, 12.0) };
    World::new(bounds, dead_end_walls()).unwrap()
}

fn dead_end_walls() -> Vec<ObstacleShape> {
    vec![
        ObstacleShape::Rectangle { center: [15.5, 3.0], size: [11.0, 1.0], angle: 0.0 },
        ObstacleShape::Rectangle { center: [15.5, 7.0], size: [11.0, 1.0], angle: 0.0 },
        ObstacleShape::Rectangle { center: [20.5, 5.0], size: [1.0, 5.0], angle: 0.0 },
    ]
}

fn robot(center_x: f64, size: [f64; 2], kappa: f64) -> Robot {
    robot_that(center_x, size, kappa, Capabilities::default())
}

fn robot_that(center_x: f64, size: [f64; 2], kappa: f64, capabilities: Capabilities) -> Robot {
    let body = FootprintShape::Rectangle { center: [center_x, 0.0], size, yaw: 0.0 };
    Robot::new("test", Footprint::from_pieces(vec![body]).unwrap())
        .with_max_curvature(kappa)
        .with_capabilities(capabilities)
}

fn endpoints(start: (f64, f64, f64), goal: (f64, f64, f64)) -> Endpoints {
    Endpoints {
        start: Point::new(start.0, start.1),
        goal: Point::new(goal.0, goal.1),
        headings: EndHeadings { start: Some(start.2), goal: Some(goal.2) },
    }
}

/// Independent oracle on the body poses the plan reports, 2 mm apart while driving: the real
/// footprint (not the turned one the reverse runs were certified with) is clear.
fn body_poses_clear(world: &World, robot: &Robot, plan: &ManeuverPlan) -> bool {
    plan.samples(0.002).iter().all(|p| {
        let pose = Pose::new(Vector::new(p.x, p.y), p.theta);
        !world.intersects(&robot.footprint, &pose)
            && world.bounds().inner_margin(&World::footprint_aabb(&robot.footprint, &pose)) >= -1e-9
    })
}

trait Able {
    fn able(&self, can: Capabilities) -> Robot;
}

impl Able for Robot {
    fn able(&self, capabilities: Capabilities) -> Robot {
        self.clone().with_capabilities(capabilities)
    }
}

fn planned(m: Maneuvers) -> ManeuverPlan {
    match m {
        Maneuvers::Planned(p) => p,
        other => panic!("expected a plan with cusps or turns, got {other:?}"),
    }
}

#[test]
fn a_start_facing_a_wall_certifies_with_a_cusp() {
    let world = dead_end();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let can = Capabilities { reverse: true, rotate_in_place: false };
    let config = PlannerConfig::default().with_seed(7);
    let plan =
        planned(plan_maneuvers(&world, &car.able(can), endpoints((17.0, 5.0, 0.0), (4.0, 5.0, PI)), &config).unwrap());
    assert!(plan.feasible(), "{:?}", plan.segments.iter().map(PlannedSegment::feasible).collect::<Vec<_>>());
    assert!(plan.cusps() >= 1);
    assert!(plan.reverse_length() > 3.0, "{}", plan.reverse_length());
    assert!(body_poses_clear(&world, &car, &plan));
    // Samples: the body starts facing the wall (east) and ends facing west; directions are
    // ±1 only, and each change of direction happens at one pose.
    let samples = plan.samples(0.05);
    let (first, last) = (samples[0], *samples.last().unwrap());
    assert!((first.x - 17.0).abs() < 1e-9 && first.theta.abs() < 1e-9, "{first:?}");
    assert!((last.x - 4.0).abs() < 1e-9 && (last.theta.abs() - PI).abs() < 1e-9, "{last:?}");
    assert!(samples.iter().all(|s| s.direction == 1 || s.direction == -1));
    for w in samples.windows(2) {
        if w[0].segment != w[1].segment {
            assert!((w[0].x - w[1].x).abs() < 1e-6 && (w[0].y - w[1].y).abs() < 1e-6, "{w:?}");
            assert_ne!(w[0].direction, w[1].direction);
        }
    }
}

#[test]
fn a_rotate_in_place_robot_turns_on_the_spot_at_a_dead_end() {
    let world = dead_end();
    let diff = robot(0.0, [0.6, 0.4], 1.0);
    let can = Capabilities { reverse: false, rotate_in_place: true };
    let config = PlannerConfig::default().with_seed(3);
    let plan =
        planned(plan_maneuvers(&world, &diff.able(can), endpoints((19.5, 5.0, 0.0), (4.0, 5.0, PI)), &config).unwrap());
    assert!(plan.feasible());
    assert!(plan.spin_angle() > 0.5);
    assert_eq!(plan.reverse_length(), 0.0);
    assert!(plan.segments.iter().any(|s| matches!(s, PlannedSegment::Spin { clear: true, .. })));
    assert!(body_poses_clear(&world, &diff, &plan));
}

/// A route that never reverses: with both end poses fixed it is one forward run (the search's
/// arcs, or a shorter certified smooth curve); with free ends it goes to the forward planner.
#[test]
fn a_route_that_needs_no_reversing_is_one_forward_run_or_the_forward_planners() {
    let world = dead_end();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let can = Capabilities { reverse: true, rotate_in_place: false };
    let fixed = endpoints((3.0, 9.0, 0.0), (26.0, 9.0, 0.0));
    let plan = planned(plan_maneuvers(&world, &car.able(can), fixed, &PlannerConfig::default()).unwrap());
    assert!(plan.feasible());
    assert_eq!((plan.cusps(), plan.reverse_length(), plan.segments.len()), (0, 0.0, 1));
    assert!(matches!(plan.segments[0], PlannedSegment::Drive { gear: Gear::Forward, .. }));
    assert!(body_poses_clear(&world, &car, &plan));
    let free = Endpoints { headings: EndHeadings::default(), ..fixed };
    let out = plan_maneuvers(&world, &car.able(can), free, &PlannerConfig::default());
    assert!(matches!(out.unwrap(), Maneuvers::Forward));
}

#[test]
fn a_walled_off_goal_is_no_route_with_the_search_reason() {
    let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(20.0, 10.0) };
    let wall = ObstacleShape::Rectangle { center: [10.0, 5.0], size: [1.0, 10.0], angle: 0.0 };
    let world = World::new(bounds, vec![wall]).unwrap();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let can = Capabilities { reverse: true, rotate_in_place: true };
    let out =
        plan_maneuvers(&world, &car.able(can), endpoints((3.0, 5.0, 0.0), (17.0, 5.0, 0.0)), &PlannerConfig::default());
    let Maneuvers::NoRoute(summary) = out.unwrap() else { panic!("no route exists") };
    assert_eq!(summary.stop, slimepath::search::SearchStop::GoalUnreachable);
}

fn reversing_west(post_x: f64) -> (World, Vec<slimepath::maneuver::DirectedPose>) {
    let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(14.0, 10.0) };
    let post = ObstacleShape::Rectangle { center: [post_x, 5.0], size: [0.04, 0.04], angle: 0.0 };
    let world = World::new(bounds, vec![post]).unwrap();
    // Body facing east, driving west from x = 10 to x = 4 with samples 3 m apart.
    let poses = [10.0, 7.0, 4.0]
        .iter()
        .map(|&x| slimepath::maneuver::DirectedPose { x, y: 5.0, theta: 0.0, direction: -1, kappa: None })
        .collect();
    (world, poses)
}

#[test]
fn a_reverse_segment_whose_footprint_clips_an_obstacle_between_samples_is_rejected() {
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let config = slimepath::certify::CertifyConfig::default();
    // The post at x = 9 is under no sampled footprint (they cover x ∈ [9.7, 11.3], [6.7, 8.3]
    // and [3.7, 5.3]) but the body sweeps over it between the first two samples.
    let (world, poses) = reversing_west(9.0);
    let checks = slimepath::maneuver::certify_directed(&poses, &world, &car, &config);
    assert_eq!(checks.len(), 1);
    assert!(!checks[0].feasible, "{checks:?}");
    // At x = 3.2 the post is behind the reversing car's end pose, clear of the body (which
    // faces east, so its front overhang points away from the post): feasible. With the body
    // wrongly taken to face the way it drives, its 1.3 m front would reach the post.
    let (world, poses) = reversing_west(3.2);
    let checks = slimepath::maneuver::certify_directed(&poses, &world, &car, &config);
    assert!(checks[0].feasible, "{checks:?}");
    // Samples on a line are read back as that line (the arcs through the samples).
    assert_eq!(checks[0].certified, "arcs-through-samples");
    assert!((checks[0].length - 6.0).abs() < 1e-12);
}

#[test]
fn a_planned_maneuver_checks_from_its_own_samples() {
    let world = dead_end();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let can = Capabilities { reverse: true, rotate_in_place: false };
    let config = PlannerConfig::default().with_seed(7);
    let plan =
        planned(plan_maneuvers(&world, &car.able(can), endpoints((17.0, 5.0, 0.0), (4.0, 5.0, PI)), &config).unwrap());
    let poses: Vec<_> = plan
        .samples(0.05)
        .iter()
        .map(|s| slimepath::maneuver::DirectedPose {
            x: s.x,
            y: s.y,
            theta: s.theta,
            direction: s.direction,
            kappa: Some(s.kappa),
        })
        .collect();
    let checks =
        slimepath::maneuver::certify_directed(&poses, &world, &car, &slimepath::certify::CertifyConfig::default());
    assert_eq!(checks.len(), plan.segments.len());
    // The spline through 5 cm samples of a curve that runs at the limit may overshoot it a
    // little (that is the spline's curvature, honestly reported); clearance is the real test.
    assert!(checks.iter().all(|c| c.collision_free && c.in_bounds), "{checks:?}");
    assert!(checks.iter().all(|c| c.max_curvature <= 1.02 / 1.5), "{checks:?}");
    assert_eq!(
        checks.iter().map(|c| c.direction).collect::<Vec<_>>(),
        plan.segments.iter().map(|s| s.direction()).collect::<Vec<_>>()
    );
}

#[test]
fn the_json_report_rebuilds_every_segment_exactly_and_a_tampered_one_fails() {
    use slimepath::output::maneuver::{check_report, ManeuverReport};
    let world = dead_end();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5);
    let can = Capabilities { reverse: true, rotate_in_place: false };
    let config = PlannerConfig::default().with_seed(7);
    let task = endpoints((17.0, 5.0, 0.0), (4.0, 5.0, PI));
    let plan = planned(plan_maneuvers(&world, &car.able(can), task, &config).unwrap());
    let report = ManeuverReport::new(&plan, can, car.max_curvature, 7, "m.ron".as_ref(), "r.urdf".as_ref(), 0.0, &task);
    let text = serde_json::to_string(&report).unwrap();
    let back: ManeuverReport = serde_json::from_str(&text).unwrap();
    let cfg = slimepath::certify::CertifyConfig::default();
    let verdicts = check_report(&back, &world, &car, &cfg);
    assert_eq!(verdicts.len(), plan.segments.len());
    assert!(verdicts.iter().all(|v| v.feasible), "{verdicts:?}");
    // The rebuilt lengths are the planned ones, bit for bit.
    for (v, s) in verdicts.iter().zip(&plan.segments) {
        assert_eq!(v.length, s.length());
    }
    assert!(back.cusps >= 1 && back.samples.iter().any(|s| s.direction == -1));
    // A post 1 m behind the body where the first (reverse) run ends: the real body's rear is
    // 0.3 m behind base_link, so the run stays clear of it; with the footprint the wrong way
    // round (its 1.3 m front taken to point the way it drives) the run hits it.
    assert_eq!(plan.segments[0].direction(), -1);
    let end = plan.route.segments()[0].end_body_pose();
    let behind = [end.x - end.theta.cos(), end.y - end.theta.sin()];
    let post = ObstacleShape::Rectangle { center: behind, size: [0.04, 0.04], angle: 0.0 };
    let mut obstacles = dead_end_walls();
    obstacles.push(post);
    let with_post = World::new(world.bounds(), obstacles).unwrap();
    assert!(check_report(&back, &with_post, &car, &cfg)[0].feasible);
    let wrong = car.clone().with_footprint(slimepath::maneuver::turned_half(&car.footprint));
    assert!(!check_report(&back, &with_post, &wrong, &cfg)[0].feasible);
    // A report whose first segment no longer starts at the start is refused.
    let mut moved = back.clone();
    moved.start = [16.5, 5.0];
    assert!(!check_report(&moved, &world, &car, &cfg)[0].feasible);
}

#[test]
fn urdf_planner_flags_set_the_capabilities_and_bad_values_are_refused() {
    use slimepath::io::urdf::load_robot;
    let dir = std::env::temp_dir().join(format!("slimepath-caps-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, planner: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "<robot name=\"r\"><link name=\"base_link\"><collision><geometry><box size=\"0.6 0.4 0.2\"/></geometry></collision></link>\
                 <planner><max_curvature value=\"1\"/>{planner}</planner></robot>"
            ),
        )
        .unwrap();
        path
    };
    let r = load_robot(&write("both.urdf", "<reverse value=\"true\"/><rotate_in_place value=\"True\"/>")).unwrap();
    assert_eq!(r.capabilities, Capabilities { reverse: true, rotate_in_place: true });
    let r = load_robot(&write("off.urdf", "<reverse value=\"false\"/>")).unwrap();
    assert_eq!(r.capabilities, Capabilities::default());
    let r = load_robot(&write("none.urdf", "")).unwrap();
    assert_eq!(r.capabilities, Capabilities::default());
    let err = load_robot(&write("bad.urdf", "<reverse value=\"yes please\"/>")).unwrap_err().to_string();
    assert!(err.contains("planner/reverse") && err.contains("not true or false") && err.contains("bad.urdf"), "{err}");
    let err = load_robot(&write("missing.urdf", "<rotate_in_place/>")).unwrap_err().to_string();
    assert!(err.contains("planner/rotate_in_place") && err.contains("missing value"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_output_format_round_trips_through_check_with_its_directions() {
    use slimepath::maneuver::certify_directed;
    use slimepath::output::maneuver::*;
    let world = dead_end();
    let car = robot(0.5, [1.6, 0.8], 1.0 / 1.5).able(Capabilities { reverse: true, rotate_in_place: false });
    let config = PlannerConfig::default().with_seed(7);
    let task = endpoints((17.0, 5.0, 0.0), (4.0, 5.0, PI));
    let plan = planned(plan_maneuvers(&world, &car, task, &config).unwrap());
    let report = ManeuverReport::new(
        &plan,
        car.capabilities,
        car.max_curvature,
        7,
        "m.ron".as_ref(),
        "r.urdf".as_ref(),
        0.0,
        &task,
    );
    let cfg = slimepath::certify::CertifyConfig::default();
    let json = serde_json::to_string(&report).unwrap();
    let files = [
        ("plan.json", json),
        ("plan.csv", maneuver_csv(&report.samples)),
        ("plan.yaml", maneuver_nav_path_yaml(&report, "map")),
        ("plan.geojson", maneuver_geojson(&report).to_string()),
    ];
    for (name, text) in &files {
        let read = read_directed(name.as_ref(), text).unwrap().unwrap_or_else(|| panic!("{name}: no directions read"));
        match read {
            DirectedFile::Report(r) => {
                let v = check_report(&r, &world, &car, &cfg);
                assert!(v.iter().all(|v| v.feasible), "{name}: {v:?}");
            }
            DirectedFile::Poses(poses) => {
                let checks = certify_directed(&poses, &world, &car, &cfg);
                let dirs: Vec<i8> = checks.iter().map(|c| c.direction).collect();
                assert_eq!(dirs, plan.segments.iter().map(|s| s.direction()).collect::<Vec<_>>(), "{name}");
                assert!(checks.iter().all(|c| c.collision_free && c.in_bounds), "{name}: {checks:?}");
            }
        }
    }
    // The picture marks the cusp and draws the reverse run dashed.
    let svg = maneuver_svg(&world, &car, &report, "dead end");
    assert_eq!(svg.matches(r#"class="cusp""#).count(), report.cusps);
    assert!(svg.contains(r#"class="reverse""#) && svg.contains("stroke-dasharray"));
    // A forward-only CSV is no directed file; a bad direction is an error naming the row.
    assert!(read_directed("f.csv".as_ref(), "s,x,y,theta,kappa\n0,1,1,0,0\n").unwrap().is_none());
    let err = read_directed("d.csv".as_ref(), "s,x,y,theta,kappa,direction,segment\n0,1,1,0,0,2,0\n").unwrap_err();
    assert!(err.to_string().contains("row 2 direction"), "{err}");
}
