//! Loads every robot shipped in `robots/` and every deliberately bad URDF in `tests/data/urdf/`
//! through the public API, and checks the exact footprint and curvature limit of each.

mod common;

use common::{load_robot as load, root};
use slimepath::error::Location;
use slimepath::io::urdf::{
    describe, describe_report, extents, load_robot, load_robot_report, load_robot_with, parse_robot,
    parse_robot_report, RobotReport, UrdfOptions,
};
use slimepath::robot::{CurvatureSource, FootprintShape, Robot};
use slimepath::Error;
use std::path::{Path, PathBuf};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn assert_rectangle(shape: &FootprintShape, c: [f64; 2], s: [f64; 2]) {
    let FootprintShape::Rectangle { center, size, yaw } = shape else { panic!("expected a rectangle, got {shape:?}") };
    assert!(close(center[0], c[0], 1e-12) && close(center[1], c[1], 1e-12), "{shape:?}");
    assert!(close(size[0], s[0], 1e-12) && close(size[1], s[1], 1e-12), "{shape:?}");
    assert!(close(*yaw, 0.0, 1e-12), "{shape:?}");
}

fn assert_disc(shape: &FootprintShape, c: [f64; 2], r: f64) {
    let FootprintShape::Disc { center, radius } = shape else { panic!("expected a disc, got {shape:?}") };
    assert!(close(center[0], c[0], 1e-12) && close(center[1], c[1], 1e-12), "{shape:?}");
    assert!(close(*radius, r, 1e-12), "{shape:?}");
}

#[test]
fn every_shipped_robot_is_tested() {
    let mut names: Vec<String> = std::fs::read_dir(root("robots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["ackermann-car.urdf", "disc-agv.urdf", "forklift.urdf", "large-car.urdf", "point.urdf", "rect-diffdrive.urdf"],
        "a new robot file needs its own test below"
    );
    for name in &names {
        let robot = load(name);
        assert!(robot.max_curvature.is_some_and(|k| k > 0.0), "{name}: {}", describe(&robot));
    }
}

#[test]
fn point_robot() {
    let r = load("point.urdf");
    assert_eq!(r.name, "point");
    assert!(r.footprint.is_point());
    assert!(r.footprint.pieces().is_empty());
    assert_eq!(r.footprint.circumradius(), 0.0);
    assert_eq!(r.max_curvature, Some(1.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn disc_agv() {
    let r = load("disc-agv.urdf");
    assert_eq!(r.name, "disc_agv");
    assert_eq!(r.footprint.pieces().len(), 1);
    assert_disc(&r.footprint.pieces()[0], [0.0, 0.0], 0.3);
    assert!(close(r.footprint.circumradius(), 0.3, 1e-12));
    assert_eq!(r.max_curvature, Some(2.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn rect_diffdrive() {
    let r = load("rect-diffdrive.urdf");
    let p = r.footprint.pieces();
    assert_eq!(p.len(), 4, "chassis, two wheels on continuous joints and the caster: {p:?}");
    assert_rectangle(&p[0], [0.0, 0.0], [0.6, 0.4]);
    assert_disc(&p[3], [-0.24, 0.0], 0.04);
    // The wheels and the caster lie inside the chassis: only the chassis is checked for collisions.
    assert_eq!(r.footprint.parts().len(), 1);
    assert!(close(r.footprint.circumradius(), 0.3f64.hypot(0.2), 1e-12));
    assert_eq!(r.max_curvature, Some(1.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn large_car_and_forklift_of_the_suite() {
    // maps/suite/: one rectangle each, the turning radius given in <planner>.
    let car = load("large-car.urdf");
    assert_eq!((car.name.as_str(), car.footprint.pieces().len()), ("large_car", 1));
    assert_rectangle(&car.footprint.pieces()[0], [0.7, 0.0], [2.0, 1.0]);
    assert!(close(car.max_curvature.unwrap(), 0.4, 1e-12));
    assert!(close(car.footprint.circumradius(), 1.7f64.hypot(0.5), 1e-12));
    let fork = load("forklift.urdf");
    assert_eq!((fork.name.as_str(), fork.footprint.pieces().len()), ("forklift", 1));
    // base_link on the front axle: the body reaches 0.4 m ahead and 1.0 m behind.
    assert_rectangle(&fork.footprint.pieces()[0], [-0.3, 0.0], [1.4, 0.8]);
    assert_eq!(fork.max_curvature, Some(0.5));
    assert!(close(fork.footprint.circumradius(), 1.0f64.hypot(0.4), 1e-12));
    for r in [&car, &fork] {
        assert_eq!(r.curvature_source, CurvatureSource::Explicit, "{}", r.name);
    }
}

#[test]
fn ackermann_car_limit_is_derived_from_steering() {
    let r = load("ackermann-car.urdf");
    assert_eq!(r.name, "ackermann_car");
    let p = r.footprint.pieces();
    assert_eq!(p.len(), 6, "two swept front wheels, chassis, lidar, two rear wheels: {p:?}");
    assert_rectangle(&p[2], [0.45, 0.0], [1.2, 0.6]);
    assert_disc(&p[3], [0.8, 0.0], 0.05);
    // The front wheels (0.3 x 0.08 m about the knuckles at (0.9, ±0.22)) swept through their
    // steering ranges stick out of the 0.6 m chassis: left to -0.55 rad, right to ±0.5 rad.
    let [ex, ey] = slimepath::io::urdf::extents(&r.footprint).unwrap();
    let reach = |d: f64| 0.22 + 0.15 * d.sin() + 0.04 * d.cos();
    assert!(close(ey[1], reach(0.55), 1e-9) && close(ey[0], -reach(0.5), 1e-9), "{ey:?}");
    // Ahead, a wheel corner swings out to 0.9 + |(0.15, 0.04)| on its arc; the covering polygon
    // circumscribes that arc, so it may reach a little (under 1 mm) further, never less far.
    let front = 0.9 + 0.15f64.hypot(0.04);
    assert!(close(ex[0], -0.15, 1e-9) && ex[1] >= front && ex[1] <= front + 1e-3, "{ex:?}");
    let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = r.curvature_source else {
        panic!("{:?}", r.curvature_source)
    };
    assert!(close(wheelbase, 0.9, 1e-12), "{wheelbase}");
    assert_eq!(max_steering_angle, 0.5);
    let kappa = r.max_curvature.unwrap();
    assert!(close(kappa, 0.5f64.tan() / 0.9, 1e-12), "{kappa}");
    assert!(close(kappa, 0.607, 1e-3));
    let d = describe(&r);
    assert!(d.contains("κ_max 0.607 /m (R_min 1.647 m) from Ackermann steering"), "{d}");
}

fn bad(name: &str) -> (PathBuf, Error) {
    let path = root(&format!("tests/data/urdf/{name}"));
    let err = load_robot(&path).expect_err(name);
    assert!(err.to_string().contains(name), "the message names the file: {err}");
    (path, err)
}

#[test]
fn malformed_xml() {
    let (path, err) = bad("malformed.urdf");
    let Error::Syntax { path: p, location: Some(Location { line, .. }), .. } = &err else { panic!("{err:?}") };
    assert_eq!((p, *line), (&path, 6), "{err}");
}

#[test]
fn empty_file_and_binary_garbage() {
    for name in ["empty.urdf", "garbage.urdf"] {
        let (_, err) = bad(name);
        assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
    }
}

#[test]
fn mesh_only_collision() {
    let (_, err) = bad("mesh-only.urdf");
    let Error::Invalid { item, message, .. } = &err else { panic!("{err:?}") };
    assert_eq!(item, "link 'base_link' collision mesh 'package://demo_car/meshes/body.stl'");
    assert!(message.contains("package 'demo_car' is not on --package-path"), "{message}");
    assert!(message.contains("--package-path demo_car=DIR"), "{message}");
}

#[test]
fn steering_joint_without_limit_or_with_a_limit_at_pi_over_2() {
    for (name, why) in [("steering-no-limit.urdf", "no <limit>"), ("steering-limit-too-large.urdf", "π/2")] {
        let (_, err) = bad(name);
        let Error::Invalid { item, location: Some(_), message, .. } = &err else { panic!("{err:?}") };
        assert!(item.contains("joint 'steering_joint'"), "{err}");
        assert!(message.contains(why), "{err}");
    }
}

#[test]
fn xacro_source() {
    let (_, err) = bad("car.urdf.xacro");
    let Error::Invalid { item, message, .. } = &err else { panic!("{err:?}") };
    assert_eq!(item, "xacro");
    assert!(message.contains("xacro files must be expanded first: run `xacro"), "{err}");
}

#[test]
fn missing_file() {
    let err = load_robot(&root("robots/no-such-robot.urdf")).unwrap_err();
    assert!(matches!(err, Error::Read { .. }), "{err:?}");
    assert!(err.to_string().contains("no-such-robot.urdf"), "{err}");
}

// ------------------------------------------------------------------------------------------------
// Robot descriptions as their repositories publish them (tests/data/real, see tests/data/SOURCES.md).

fn real(name: &str, ignore: &[&str]) -> RobotReport {
    let path = root(&format!("tests/data/real/{name}"));
    let options = UrdfOptions { ignore_links: ignore.iter().map(|s| s.to_string()).collect(), ..Default::default() };
    load_robot_report(&path, &options).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Asserts the footprint's extents within 1 mm of the independently computed ones.
fn assert_extents(name: &str, robot: &Robot, x: [f64; 2], y: [f64; 2]) {
    let [ex, ey] = extents(&robot.footprint).unwrap_or_else(|| panic!("{name}: a point"));
    for (got, want) in [(ex, x), (ey, y)] {
        assert!(close(got[0], want[0], 1e-3) && close(got[1], want[1], 1e-3), "{name}: {ex:?} x {ey:?}");
    }
}

fn link_names(report: &RobotReport) -> Vec<&str> {
    report.links.iter().map(|(n, _)| n.as_str()).collect()
}

#[test]
fn turtlebot3_expanded_by_xacro_loads_with_its_wheels() {
    // xacro keeps comments such as `<!-- <xacro:include ...> -->`: they used to be taken for
    // unexpanded xacro, so no TurtleBot3 loaded.
    let burger = real("turtlebot3_burger_expanded.urdf", &[]);
    assert_eq!(burger.robot.name, "turtlebot3_burger");
    assert_extents("burger", &burger.robot, [-0.102, 0.038], [-0.089, 0.089]);
    assert!(link_names(&burger).contains(&"wheel_left_link"), "{:?}", burger.links);
    assert_eq!(burger.robot.curvature_source, CurvatureSource::Unconstrained);
    assert!(burger.warnings.is_empty(), "{:?}", burger.warnings);
    let waffle = real("turtlebot3_waffle_expanded.urdf", &[]);
    assert_extents("waffle", &waffle.robot, [-0.197, 0.073], [-0.153, 0.153]);
    // Without the wheels y would be ±0.133.
    let no_wheels = real("turtlebot3_waffle_expanded.urdf", &["wheel_left_link", "wheel_right_link"]);
    assert_extents("waffle without wheels", &no_wheels.robot, [-0.197, 0.073], [-0.133, 0.133]);
    assert_eq!(no_wheels.excluded.len(), 2);
}

#[test]
fn unexpanded_turtlebot3_is_refused_as_xacro_with_its_location() {
    let path = root("tests/data/real/turtlebot3_burger.urdf");
    let err = load_robot(&path).unwrap_err();
    let Error::Invalid { item, location: Some(Location { line, .. }), message, .. } = &err else { panic!("{err:?}") };
    assert_eq!(item, "xacro");
    assert_eq!(*line, 6, "the first <xacro:arg>, not a comment: {err}");
    assert!(message.contains("<xacro:arg>") && message.contains("run `xacro"), "{err}");
}

#[test]
fn jackal_wheels_are_part_of_the_footprint() {
    let jackal = real("jackal.urdf", &[]);
    assert_extents("jackal", &jackal.robot, [-0.229, 0.229], [-0.208, 0.208]);
    let wheels = jackal.links.iter().filter(|(_, how)| how.starts_with("spins on joint")).count();
    assert_eq!(wheels, 4, "{:?}", jackal.links);
    // The wheels stick out of the chassis (x ±0.210, y ±0.155 without them).
    let wheels = ["front_left_wheel_link", "front_right_wheel_link", "rear_left_wheel_link", "rear_right_wheel_link"];
    assert_extents("jackal without wheels", &real("jackal.urdf", &wheels).robot, [-0.210, 0.210], [-0.155, 0.155]);
}

#[test]
fn husky_top_plate_mesh_must_be_found_or_ignored() {
    let path = root("tests/data/real/husky.urdf");
    let err = load_robot(&path).unwrap_err();
    let Error::Invalid { item, message, .. } = &err else { panic!("{err:?}") };
    assert_eq!(item, "link 'top_plate_link' collision mesh 'package://husky_description/meshes/top_plate.stl'");
    assert!(message.contains("--package-path husky_description=DIR"), "{message}");
    assert!(message.contains("--ignore-link top_plate_link"), "{message}");
    let husky = real("husky.urdf", &["top_plate_link"]);
    assert_extents("husky", &husky.robot, [-0.494, 0.494], [-0.343, 0.343]);
    assert_eq!(husky.excluded, [("top_plate_link".to_string(), "--ignore-link".to_string())]);
    // The same through the file's own <planner> element.
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("</robot>", "<planner><ignore_link name=\"top_plate_link\"/></planner></robot>");
    let r = parse_robot(&text, &path, &UrdfOptions::default()).unwrap();
    assert_eq!(extents(&r.footprint), extents(&husky.robot.footprint));
    // A name that is no link is a usage error.
    let options = UrdfOptions { ignore_links: vec!["top_plate".into()], ..Default::default() };
    let err = load_robot_with(&path, &options).unwrap_err();
    assert!(matches!(err, Error::InvalidConfig { .. }) && err.to_string().contains("'top_plate'"), "{err}");
}

#[test]
fn carlikebot_steering_without_wheel_joints_gives_its_limit_and_swept_wheels() {
    let car = real("ros2_control_carlikebot.urdf", &[]);
    let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = car.robot.curvature_source else {
        panic!("{:?}", car.robot.curvature_source)
    };
    assert!(close(wheelbase, 0.325, 1e-12), "{wheelbase}");
    assert_eq!(max_steering_angle, 0.4);
    assert!(close(car.robot.max_curvature.unwrap(), 0.4f64.tan() / 0.325, 1e-12));
    // The steered wheels (0.1 x 0.045 m about their centres at y = ±0.13) are swept through
    // ±0.4 rad: y reaches 0.13 + 0.05 sin 0.4 + 0.0225 cos 0.4.
    let y = 0.13 + 0.05 * 0.4f64.sin() + 0.0225 * 0.4f64.cos();
    let [ex, ey] = extents(&car.robot.footprint).unwrap();
    assert!(close(ey[1], y, 1e-9) && close(ey[0], -y, 1e-9), "{ey:?} vs {y}");
    assert!(close(ex[0], -0.2625, 1e-9) && close(ex[1], 0.2625, 1e-9), "{ex:?}");
    let swept = car.links.iter().filter(|(_, how)| how.contains("swept through joint")).count();
    assert_eq!(swept, 2, "{:?}", car.links);
    // At zero steering the footprint is the independently computed one.
    let path = root("tests/data/real/ros2_control_carlikebot.urdf");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("lower=\"-0.4\" upper=\"0.4\"", "lower=\"0\" upper=\"0\"")
        .replace("</robot>", "<planner><max_curvature value=\"1\"/></planner></robot>");
    let rest = parse_robot(&text, &path, &UrdfOptions::default()).unwrap();
    assert_extents("carlikebot at zero steering", &rest, [-0.263, 0.263], [-0.153, 0.153]);
}

#[test]
fn info_prints_extents_nav2_footprint_links_and_exclusions() {
    let husky = real("husky.urdf", &["top_plate_link"]);
    let text = describe_report(&husky);
    assert!(text.contains("extents: x [-0.4937, 0.4937] m, y [-0.3426, 0.3426] m"), "{text}");
    assert!(text.contains("nav2 footprint: \"[[-0.494, -0.286], [-0.422, -0.343], [0.422, -0.343]"), "{text}");
    assert!(text.contains("link front_left_wheel: spins on joint 'front_left_wheel_joint'"), "{text}");
    assert!(text.contains("excluded top_plate_link: --ignore-link"), "{text}");
}

#[test]
fn declaration_after_a_comment_and_materials_in_visual_geometry_are_accepted() {
    let text = "<!-- licence header -->\n<?xml version=\"1.0\"?>\n<robot name=\"r\">\n\
                <link name=\"base_link\"><visual><geometry><box size=\"1 1 1\"/><material name=\"m\"/>\
                </geometry></visual><collision><geometry><sphere radius=\"0.5\"/></geometry></collision>\
                </link></robot>\n";
    let r = parse_robot(text, Path::new("late.urdf"), &UrdfOptions::default()).unwrap();
    assert_eq!(r.footprint.pieces(), [FootprintShape::Disc { center: [0.0, 0.0], radius: 0.5 }]);
    // Not a declaration first, and not after a comment: still an error, with a location.
    let err =
        parse_robot("<robot name=\"r\"><?xml version=\"1.0\"?></robot>", Path::new("x.urdf"), &UrdfOptions::default())
            .unwrap_err();
    assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
}

#[test]
fn robot_with_only_visual_geometry_uses_it_with_a_warning() {
    let text = "<robot name=\"r2\"><link name=\"base_link\"><visual><geometry><cylinder radius=\"0.2\" \
                length=\"0.6\"/></geometry></visual></link></robot>";
    let report = parse_robot_report(text, Path::new("r2.urdf"), &UrdfOptions::default()).unwrap();
    assert_eq!(report.robot.footprint.pieces(), [FootprintShape::Disc { center: [0.0, 0.0], radius: 0.2 }]);
    assert!(report.from_visual && report.warnings[0].contains("<visual> geometry"), "{:?}", report.warnings);
}

fn slimepath(args: &[&str]) -> (i32, String, String) {
    common::outcome(&common::run(args))
}

#[test]
fn cli_info_and_export_nav2_on_published_robots() {
    let car = root("tests/data/real/ros2_control_carlikebot.urdf");
    let (code, out, err) = slimepath(&["info", "--robot", car.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("from Ackermann steering (wheelbase 0.325 m, δ_max 0.400 rad)"), "{out}");
    assert!(
        out.contains("link front_left_wheel: swept through joint 'front_left_wheel_joint' [-0.4, 0.4] rad"),
        "{out}"
    );
    let (code, out, _) = slimepath(&["export-nav2", "--robot", car.to_str().unwrap()]);
    assert_eq!(code, 0);
    let r = 0.325 / 0.4f64.tan();
    assert!(out.contains(&format!("minimum_turning_radius: {r}\n")), "{out}");
    assert!(out.contains("footprint: \"[[-0.263, -0.13], "), "{out}");
    let husky = root("tests/data/real/husky.urdf");
    let (code, out, _) =
        slimepath(&["export-nav2", "--robot", husky.to_str().unwrap(), "--ignore-link", "top_plate_link"]);
    assert_eq!(code, 0);
    assert!(out.contains("# minimum_turning_radius: not set"), "{out}");
    let disc = root("robots/disc-agv.urdf");
    let (_, out, _) = slimepath(&["export-nav2", "--robot", disc.to_str().unwrap()]);
    assert!(out.contains("robot_radius: 0.3\n") && out.contains("minimum_turning_radius: 0.5\n"), "{out}");
}

#[test]
fn cli_warns_on_stderr_when_steering_like_joints_give_no_limit() {
    let dir = std::env::temp_dir().join(format!("slimepath-robots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("pan.urdf");
    std::fs::write(
        &file,
        "<robot name=\"pan\"><link name=\"base_link\"><collision><geometry><box size=\"0.6 0.4 0.2\"/>\
         </geometry></collision></link><link name=\"turret\"/><joint name=\"turret_joint\" type=\"revolute\">\
         <parent link=\"base_link\"/><child link=\"turret\"/><axis xyz=\"0 0 1\"/>\
         <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>",
    )
    .unwrap();
    let (code, out, err) = slimepath(&["info", "--robot", file.to_str().unwrap()]);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("curvature unconstrained"), "{out}");
    assert!(err.contains("warning:") && err.contains("joint 'turret_joint' turns about a vertical axis"), "{err}");
}

#[test]
fn files_over_16_mib_are_refused() {
    let dir = std::env::temp_dir().join(format!("slimepath-big-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("big.urdf");
    // Valid XML that is just too big: a comment of 16 MiB.
    let mut text = String::from("<robot name=\"big\"><link name=\"base_link\"/><!--");
    text.push_str(&" ".repeat(16 << 20));
    text.push_str("--></robot>");
    std::fs::write(&file, &text).unwrap();
    let err = load_robot(&file).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        matches!(err, Error::Invalid { .. }) && err.to_string().contains("more than the 16 MiB a URDF may have"),
        "{err}"
    );
}

/// A fixed chain of 100,000 links under `base_link` (a valid URDF of about 6 MB) loads: the
/// footprint walk is depth first on a heap stack, where the recursion it replaced overflowed
/// the main thread's stack at about 45,000 links (issue 23). The chain's last link carries a box
/// 1 m ahead, so the walk must reach the bottom to find it.
#[test]
fn a_chain_of_100000_links_loads_without_overflowing_the_stack() {
    let n = 100_000;
    let mut text = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"deep\">\n<link name=\"base_link\"><collision><geometry>\
         <box size=\"0.4 0.2 0.1\"/></geometry></collision></link>\n",
    );
    for i in 1..n {
        let parent = if i == 1 { "base_link".to_string() } else { format!("l{}", i - 1) };
        let body = if i == n - 1 {
            "<collision><origin xyz=\"1 0 0\"/><geometry><box size=\"0.2 0.2 0.1\"/></geometry></collision>"
        } else {
            ""
        };
        text.push_str(&format!(
            "<link name=\"l{i}\">{body}</link>\n<joint name=\"j{i}\" type=\"fixed\"><parent link=\"{parent}\"/>\
             <child link=\"l{i}\"/></joint>\n"
        ));
    }
    text.push_str("</robot>\n");
    let robot = slimepath::io::urdf::parse_robot(&text, Path::new("deep.urdf"), &Default::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(robot.footprint.parts().len(), 2, "the root's box and the last link's");
    assert!(close(robot.footprint.circumradius(), (1.1f64).hypot(0.1), 1e-9), "{}", robot.footprint.circumradius());
}
