//! Collision meshes (STL, OBJ, COLLADA) in URDFs: the footprint piece of each format, `scale`
//! and origins, wheels and steered links with meshes, `package://` resolution (flag,
//! `ROS_PACKAGE_PATH`, `AMENT_PREFIX_PATH`), and the refusals. The meshes are in
//! `tests/data/meshes/` (see `tests/data/SOURCES.md`).

mod common;

use common::root;
use slimepath::io::urdf::{extents, load_robot_report, parse_robot_report, RobotReport, UrdfOptions};
use slimepath::robot::FootprintShape;
use slimepath::Error;
use std::path::{Path, PathBuf};

/// A URDF that is taken to live in `tests/data/meshes/`, so relative mesh paths start there.
fn urdf_path() -> PathBuf {
    root("tests/data/meshes/robot.urdf")
}

fn parse(body: &str, options: &UrdfOptions) -> Result<RobotReport, Error> {
    let text = format!("<robot name=\"m\">{body}<planner><max_curvature value=\"1\"/></planner></robot>");
    parse_robot_report(&text, &urdf_path(), options)
}

/// A root link whose one collision is `mesh`, at `origin`.
fn one_mesh(origin: &str, mesh: &str) -> String {
    format!("<link name=\"base_link\"><collision><origin {origin}/><geometry>{mesh}</geometry></collision></link>")
}

fn ok(body: &str) -> RobotReport {
    parse(body, &UrdfOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn only_polygon(report: &RobotReport) -> Vec<[f64; 2]> {
    let pieces = report.robot.footprint.pieces();
    assert_eq!(pieces.len(), 1, "{pieces:?}");
    let FootprintShape::ConvexPolygon { vertices } = &pieces[0] else { panic!("{pieces:?}") };
    vertices.clone()
}

fn assert_extents(report: &RobotReport, x: [f64; 2], y: [f64; 2], tol: f64) {
    let [ex, ey] = extents(&report.robot.footprint).expect("not a point");
    for (got, want) in [(ex, x), (ey, y)] {
        assert!((got[0] - want[0]).abs() <= tol && (got[1] - want[1]).abs() <= tol, "{ex:?} x {ey:?}");
    }
}

fn sorted(mut v: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    v.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    v
}

#[test]
fn ascii_stl_box_is_its_rectangle() {
    let r = ok(&one_mesh("", "<mesh filename=\"box-ascii.stl\"/>"));
    assert_extents(&r, [-0.25, 0.25], [-0.125, 0.125], 1e-9);
    assert_eq!(only_polygon(&r).len(), 4);
}

#[test]
fn binary_stl_box_with_scale_and_origin() {
    // 1 x 0.5 x 0.25 with a corner at the mesh origin, scaled by 2 in x, then turned a quarter
    // turn and moved to (1, 2): x' = 1 - y in [0.5, 1], y' = 2 + 2x in [2, 4].
    let r = ok(&one_mesh(
        "xyz=\"1 2 0.5\" rpy=\"0 0 1.5707963267948966\"",
        "<mesh filename=\"box-binary.stl\" scale=\"2 1 3\"/>",
    ));
    assert_extents(&r, [0.5, 1.0], [2.0, 4.0], 1e-9);
    // Without scale and origin the box is as written.
    let r = ok(&one_mesh("", "<mesh filename=\"box-binary.stl\"/>"));
    assert_extents(&r, [0.0, 1.0], [0.0, 0.5], 1e-9);
    // The link frame counts too: the mesh on a link 3 m ahead on a fixed joint.
    let r = ok("<link name=\"base_link\"/><link name=\"plate\"><collision><geometry>\
         <mesh filename=\"box-binary.stl\"/></geometry></collision></link><joint name=\"j\" type=\"fixed\">\
         <parent link=\"base_link\"/><child link=\"plate\"/><origin xyz=\"3 0 0\"/></joint>");
    assert_extents(&r, [3.0, 4.0], [0.0, 0.5], 1e-9);
    // One file used twice with different scales (it is read once): each keeps its own scale.
    let r = ok("<link name=\"base_link\"><collision><geometry><mesh filename=\"box-binary.stl\"/></geometry>\
         </collision><collision><origin xyz=\"0 -3 0\"/><geometry><mesh filename=\"box-binary.stl\" \
         scale=\"4 2 1\"/></geometry></collision></link>");
    assert_eq!(r.robot.footprint.pieces().len(), 2);
    assert_extents(&r, [0.0, 4.0], [-3.0, 0.5], 1e-9);
    // A box tipped on its side (roll a quarter turn) shows its 0.25 m height across.
    let r = ok(&one_mesh("rpy=\"1.5707963267948966 0 0\"", "<mesh filename=\"box-binary.stl\"/>"));
    assert_extents(&r, [0.0, 1.0], [-0.25, 0.0], 1e-9);
}

#[test]
fn obj_prism_is_its_pentagon_and_its_material_library_is_not_read() {
    // prism.obj names a missing.mtl, which does not exist and is not needed.
    let r = ok(&one_mesh("", "<mesh filename=\"prism.obj\"/>"));
    let want = [[0.0, 0.0], [0.5, 0.0], [0.75, 0.25], [0.5, 0.5], [0.0, 0.5]];
    let got = sorted(only_polygon(&r));
    assert_eq!(got.len(), 5, "{got:?}");
    for (g, w) in got.iter().zip(sorted(want.to_vec())) {
        assert!((g[0] - w[0]).abs() <= 1e-7 && (g[1] - w[1]).abs() <= 1e-7, "{got:?}");
    }
}

#[test]
fn collada_triangle_set_applies_its_unit() {
    // tetra.dae: vertices (0,0,0), (2,0,0), (0,1,0), (0,0,1) in units of 0.5 m.
    let r = ok(&one_mesh("", "<mesh filename=\"tetra.dae\"/>"));
    assert_eq!(sorted(only_polygon(&r)), [[0.0, 0.0], [0.0, 0.5], [1.0, 0.0]]);
}

#[test]
fn file_urls_and_absolute_paths() {
    let abs = root("tests/data/meshes/box-ascii.stl");
    for filename in [format!("file://{}", abs.display()), abs.display().to_string()] {
        let r = ok(&one_mesh("", &format!("<mesh filename=\"{filename}\"/>")));
        assert_extents(&r, [-0.25, 0.25], [-0.125, 0.125], 1e-9);
    }
}

#[test]
fn package_urls_resolve_by_option_then_ros_package_path_then_ament_prefix_path() {
    let body = one_mesh("", "<mesh filename=\"package://shapes/box-ascii.stl\"/>");
    let meshes = root("tests/data/meshes");
    let by_flag = UrdfOptions { package_paths: vec![("shapes".into(), meshes.clone())], ..Default::default() };
    assert_extents(&parse(&body, &by_flag).unwrap(), [-0.25, 0.25], [-0.125, 0.125], 1e-9);
    // ROS_PACKAGE_PATH: folders of package folders, so tests/data/packages holds husky_description.
    let husky = "<link name=\"base_link\"><collision><geometry>\
         <mesh filename=\"package://husky_description/meshes/top_plate.stl\"/></geometry></collision></link>";
    let ros = UrdfOptions { ros_package_path: vec![root("tests/data/packages")], ..Default::default() };
    assert_extents(&parse(husky, &ros).unwrap(), [-0.4, 0.4], [-0.3, 0.3], 1e-7);
    // AMENT_PREFIX_PATH: prefixes holding share/NAME.
    let prefix = ament_prefix("lib");
    let ament = UrdfOptions {
        ament_prefix_path: vec![PathBuf::from("/nonexistent"), prefix.to_path_buf()],
        ..Default::default()
    };
    let found = parse(husky, &ament);
    drop(prefix);
    assert_extents(&found.unwrap(), [-0.4, 0.4], [-0.3, 0.3], 1e-7);
    // The flag is tried first.
    let both = UrdfOptions {
        package_paths: vec![("husky_description".into(), root("tests/data/packages/husky_description"))],
        ament_prefix_path: vec![PathBuf::from("/nonexistent")],
        ..Default::default()
    };
    assert_extents(&parse(husky, &both).unwrap(), [-0.4, 0.4], [-0.3, 0.3], 1e-7);
}

/// `slimepath ARGS…` with `env` set and no ROS package variables inherited from the caller.
fn slimepath(args: &[&str], env: &[(&str, &Path)]) -> (i32, String, String) {
    let mut cmd = common::bin();
    cmd.args(args).env_remove("ROS_PACKAGE_PATH").env_remove("AMENT_PREFIX_PATH");
    for (k, v) in env {
        cmd.env(k, v);
    }
    common::outcome(&cmd.output().unwrap())
}

/// A temporary AMENT prefix holding share/husky_description/meshes/top_plate.stl (removed when
/// dropped).
fn ament_prefix(tag: &str) -> common::TempDir {
    let prefix = common::tmpdir(&format!("ament-{tag}"));
    let meshes = prefix.join("share/husky_description/meshes");
    std::fs::create_dir_all(&meshes).unwrap();
    std::fs::copy(root("tests/data/packages/husky_description/meshes/top_plate.stl"), meshes.join("top_plate.stl"))
        .unwrap();
    prefix
}

#[test]
fn husky_with_its_top_plate_mesh_through_the_cli_by_flag_ros_package_path_and_ament_prefix_path() {
    let husky = root("tests/data/real/husky.urdf");
    let husky = husky.to_str().unwrap();
    let package = root("tests/data/packages/husky_description");
    let flag = format!("husky_description={}", package.display());
    let prefix = ament_prefix("cli");
    let packages = root("tests/data/packages");
    let runs = [
        slimepath(&["info", "--robot", husky, "--package-path", &flag], &[]),
        slimepath(&["info", "--robot", husky], &[("ROS_PACKAGE_PATH", &packages)]),
        slimepath(&["info", "--robot", husky], &[("AMENT_PREFIX_PATH", prefix.path())]),
    ];
    drop(prefix);
    for (code, out, err) in runs {
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("link top_plate_link: fixed"), "{out}");
        // The plate (0.8 x 0.6 at x = 0.0812) lies inside the chassis, wheels and bumpers.
        assert!(out.contains("extents: x [-0.4937, 0.4937] m, y [-0.3426, 0.3426] m"), "{out}");
        // Its front corners (0.4812, ±0.3) stick out of the convex outline of the rest.
        assert!(out.contains("[0.482, -0.301]"), "{out}");
    }
    // Without any of them: exit 3, naming the link, the file and both fixes.
    let (code, _, err) = slimepath(&["info", "--robot", husky], &[]);
    assert_eq!(code, 3, "{err}");
    for t in ["top_plate_link", "package://husky_description/meshes/top_plate.stl", "--package-path", "--ignore-link"] {
        assert!(err.contains(t), "{t}: {err}");
    }
}

#[test]
fn husky_top_plate_piece_is_the_box_at_its_joint() {
    let path = root("tests/data/real/husky.urdf");
    let options = UrdfOptions {
        package_paths: vec![("husky_description".into(), root("tests/data/packages/husky_description"))],
        ..Default::default()
    };
    let with = load_robot_report(&path, &options).unwrap();
    let without =
        load_robot_report(&path, &UrdfOptions { ignore_links: vec!["top_plate_link".into()], ..Default::default() })
            .unwrap();
    assert_eq!(extents(&with.robot.footprint), extents(&without.robot.footprint));
    let [x, y] = extents(&without.robot.footprint).unwrap();
    assert!((x[0] + 0.494).abs() < 1e-3 && (x[1] - 0.494).abs() < 1e-3 && (y[1] - 0.343).abs() < 1e-3);
    let plate: Vec<&FootprintShape> =
        with.robot.footprint.pieces().iter().filter(|p| !without.robot.footprint.pieces().contains(p)).collect();
    assert_eq!(plate.len(), 1, "{plate:?}");
    let FootprintShape::ConvexPolygon { vertices } = plate[0] else { panic!("{plate:?}") };
    let want = [[0.0812 - 0.4, -0.3], [0.0812 - 0.4, 0.3], [0.0812 + 0.4, -0.3], [0.0812 + 0.4, 0.3]];
    for (g, w) in sorted(vertices.clone()).iter().zip(want) {
        // 0.4 and 0.3 as f32 (binary STL stores f32) differ from the decimals by < 1e-8.
        assert!((g[0] - w[0]).abs() < 1e-7 && (g[1] - w[1]).abs() < 1e-7, "{vertices:?}");
    }
    assert!(with.links.iter().any(|(l, how)| l == "top_plate_link" && how == "fixed"), "{:?}", with.links);
}

fn wheel(mesh: &str) -> String {
    // The mesh's axis is its local z (like a URDF cylinder); rpy rolls it onto y, the joint axis.
    format!(
        "<link name=\"base_link\"><collision><geometry><box size=\"0.4 0.2 0.1\"/></geometry></collision></link>\
         <link name=\"wheel\"><collision><origin rpy=\"1.5707963267948966 0 0\"/><geometry>\
         <mesh filename=\"{mesh}\"/></geometry></collision></link>\
         <joint name=\"wheel_joint\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"wheel\"/>\
         <origin xyz=\"0 0.2 0\"/><axis xyz=\"0 1 0\"/></joint>"
    )
}

#[test]
fn a_round_wheel_mesh_spins_and_a_coarse_one_is_refused_naming_the_link() {
    // 32 sides, radius 0.1: its flats are 0.48 mm inside the circle, within the 1 mm rule.
    let r = ok(&wheel("wheel-32.stl"));
    assert!(r.links.iter().any(|(l, how)| l == "wheel" && how.contains("spins on joint 'wheel_joint'")));
    // The spin envelope: 2r = 0.2 along x, the 0.05 width about y = 0.2.
    assert_extents(&r, [-0.2, 0.2], [-0.1, 0.225], 1e-7);
    // 16 sides, radius 0.165: 3.2 mm, not round enough.
    let err = parse(&wheel("wheel-16.stl"), &UrdfOptions::default()).unwrap_err().to_string();
    assert!(err.contains("joint 'wheel_joint'") && err.contains("link 'wheel' would change as it turns"), "{err}");
    assert!(err.contains("round mesh") && err.contains("--ignore-link wheel"), "{err}");
}

#[test]
fn a_steered_mesh_sweeps_its_hull() {
    let body = "<link name=\"base_link\"/><link name=\"knuckle\"><collision><geometry>\
         <mesh filename=\"box-ascii.stl\"/></geometry></collision></link>\
         <joint name=\"steer\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"knuckle\"/>\
         <axis xyz=\"0 0 1\"/><limit lower=\"-0.5\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint>";
    let r = ok(body);
    assert!(r.links.iter().any(|(l, how)| l == "knuckle" && how.contains("swept through joint 'steer'")));
    let hull = only_polygon(&r);
    // Covers the box at both ends of the range and in the middle.
    for angle in [-0.5f64, 0.0, 0.25, 0.5] {
        let (s, c) = angle.sin_cos();
        for corner in [[0.25, 0.125], [0.25, -0.125], [-0.25, 0.125], [-0.25, -0.125]] {
            let p = [c * corner[0] - s * corner[1], s * corner[0] + c * corner[1]];
            let inside = (0..hull.len()).all(|i| {
                let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
                (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= -1e-9
            });
            assert!(inside, "{p:?} at {angle}");
        }
    }
}

#[test]
fn visual_meshes_are_used_without_collision_geometry() {
    let r =
        ok("<link name=\"base_link\"><visual><geometry><mesh filename=\"box-ascii.stl\"/></geometry></visual></link>");
    assert!(r.from_visual && r.warnings.iter().any(|w| w.contains("<visual>")), "{:?}", r.warnings);
    assert_extents(&r, [-0.25, 0.25], [-0.125, 0.125], 1e-9);
    // A missing visual mesh is named as such.
    let err = parse(
        "<link name=\"base_link\"><visual><geometry><mesh filename=\"nope.stl\"/></geometry></visual></link>",
        &UrdfOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("link 'base_link' visual mesh 'nope.stl'") && err.contains("no such file"), "{err}");
}

#[test]
fn oversized_meshes_and_too_many_vertices_are_refused() {
    let dir = common::tmpdir("oversized");
    // A sparse file just over 64 MiB: refused from its size, before it is read.
    let big = dir.join("big.stl");
    std::fs::File::create(&big).unwrap().set_len((64 << 20) + 1).unwrap();
    // A binary STL with 666,667 triangles: 2,000,001 vertices, one over the cap (33 MB).
    let many = dir.join("many.stl");
    let n: u32 = 666_667;
    let mut bytes = vec![0u8; 80];
    bytes.extend_from_slice(&n.to_le_bytes());
    let mut tri = [0u8; 50];
    for (k, v) in [1.0f32, 0.0, 0.0, 0.0, 1.0, 0.0].iter().enumerate() {
        tri[24 + 4 * k..28 + 4 * k].copy_from_slice(&v.to_le_bytes());
    }
    for _ in 0..n {
        bytes.extend_from_slice(&tri);
    }
    std::fs::write(&many, &bytes).unwrap();
    let try_mesh =
        |p: &Path| parse(&one_mesh("", &format!("<mesh filename=\"{}\"/>", p.display())), &Default::default());
    let big_err = try_mesh(&big).unwrap_err().to_string();
    let many_err = try_mesh(&many).unwrap_err().to_string();
    assert!(big_err.contains("more than the 64 MiB a mesh may have"), "{big_err}");
    assert!(many_err.contains("has 2000001 vertices, more than the 2000000"), "{many_err}");
}
