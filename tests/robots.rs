//! Loads every robot shipped in `robots/` and every deliberately bad URDF in `tests/data/urdf/`
//! through the public API, and checks the exact footprint and curvature limit of each.

use slimepath::error::Location;
use slimepath::io::urdf::{describe, load_robot, load_robot_with, UrdfOptions};
use slimepath::robot::{CurvatureSource, FootprintShape, Robot};
use slimepath::Error;
use std::path::{Path, PathBuf};

fn manifest(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

fn load(rel: &str) -> Robot {
    let path = manifest(rel);
    load_robot(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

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
    let mut names: Vec<String> = std::fs::read_dir(manifest("robots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["ackermann-car.urdf", "disc-agv.urdf", "point.urdf", "rect-diffdrive.urdf"],
        "a new robot file needs its own test below"
    );
    for name in &names {
        let robot = load(&format!("robots/{name}"));
        assert!(robot.max_curvature.is_some_and(|k| k > 0.0), "{name}: {}", describe(&robot));
    }
}

#[test]
fn point_robot() {
    let r = load("robots/point.urdf");
    assert_eq!(r.name, "point");
    assert!(r.footprint.is_point());
    assert!(r.footprint.pieces().is_empty());
    assert_eq!(r.footprint.circumradius(), 0.0);
    assert_eq!(r.max_curvature, Some(1.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn disc_agv() {
    let r = load("robots/disc-agv.urdf");
    assert_eq!(r.name, "disc_agv");
    assert_eq!(r.footprint.pieces().len(), 1);
    assert_disc(&r.footprint.pieces()[0], [0.0, 0.0], 0.3);
    assert!(close(r.footprint.circumradius(), 0.3, 1e-12));
    assert_eq!(r.max_curvature, Some(2.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn rect_diffdrive() {
    let r = load("robots/rect-diffdrive.urdf");
    let p = r.footprint.pieces();
    assert_eq!(p.len(), 2, "chassis and caster; the wheels are on continuous joints: {p:?}");
    assert_rectangle(&p[0], [0.0, 0.0], [0.6, 0.4]);
    assert_disc(&p[1], [-0.24, 0.0], 0.04);
    assert!(close(r.footprint.circumradius(), 0.3f64.hypot(0.2), 1e-12));
    assert_eq!(r.max_curvature, Some(1.0));
    assert_eq!(r.curvature_source, CurvatureSource::Explicit);
}

#[test]
fn ackermann_car_limit_is_derived_from_steering() {
    let r = load("robots/ackermann-car.urdf");
    assert_eq!(r.name, "ackermann_car");
    let p = r.footprint.pieces();
    assert_eq!(p.len(), 2, "{p:?}");
    assert_rectangle(&p[0], [0.45, 0.0], [1.2, 0.6]);
    assert_disc(&p[1], [0.8, 0.0], 0.05);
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
    let path = manifest(&format!("tests/data/urdf/{name}"));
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
    let Error::UnsupportedGeometry { link, kind, .. } = &err else { panic!("{err:?}") };
    assert_eq!(link, "base_link");
    assert!(kind.contains("package://demo_car/meshes/body.stl"), "{kind}");
    assert!(kind.contains("package 'demo_car' has no configured path"), "{kind}");
    // With the package configured the message points at the file instead.
    let options = UrdfOptions { package_paths: vec![("demo_car".into(), PathBuf::from("/srv/demo_car"))] };
    let err = load_robot_with(&manifest("tests/data/urdf/mesh-only.urdf"), &options).unwrap_err();
    let Error::UnsupportedGeometry { kind, .. } = &err else { panic!("{err:?}") };
    assert!(kind.contains("/srv/demo_car/meshes/body.stl"), "{kind}");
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
    let err = load_robot(&manifest("robots/no-such-robot.urdf")).unwrap_err();
    assert!(matches!(err, Error::Read { .. }), "{err:?}");
    assert!(err.to_string().contains("no-such-robot.urdf"), "{err}");
}
