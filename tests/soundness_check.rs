//! `check` certifies exactly what it was given, and the bounds it and `bound` report are bounds
//! (issue 13, items 2–4 and the CSV byte-order mark of 8).
//!
//! "Exactly what it was given" means: the curve a plan file describes is rebuilt from the
//! endpoints, headings and padding the file records (refused when they disagree with the task),
//! and a list of waypoints is the polyline through them, so a spline that happens to avoid an
//! obstacle its chord crosses does not make the waypoints clear. "Bounds are bounds" means:
//! the proven clearance is never above what a dense oracle finds, and `bound` never claims no
//! path exists when it only gave up.

use serde_json::Value;
use slimepath::geometry::curve::{EndHeadings, PathCurve};
use slimepath::geometry::{Point, Pose, Real};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// `p` relative to the repository.
fn root(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// A fresh temporary directory for one test.
fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("slimepath-sound-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary with `args`.
fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_slimepath")).args(args).output().expect("the binary runs")
}

/// A path as an argument.
fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// stderr as text.
fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// stdout as JSON (the test fails with the text when it is not).
fn json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&o.stdout)))
}

/// Writes `text` to `d/name` and returns the path.
fn write(d: &Path, name: &str, text: &str) -> PathBuf {
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A plan made with `--start`/`--goal` is refused against the map's endpoints (naming the field
/// and the distance), certified bit for bit against the same flags, and refused against others.
#[test]
fn a_plan_made_with_start_and_goal_flags_is_checked_against_them_not_the_map() {
    let d = tmpdir("flags");
    let (map, robot) = (root("maps/paper-scenario-1.ron"), root("robots/point.urdf"));
    let out = d.join("plan.json");
    let o = run(&[
        "plan",
        "--map",
        s(&map),
        "--robot",
        s(&robot),
        "--seed",
        "1",
        "--start",
        "-9,9",
        "--goal",
        "9,-9",
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(report["start"], serde_json::json!([-9.0, 9.0]));
    assert_eq!(report["goal"], serde_json::json!([9.0, -9.0]));
    // Against the map's endpoints: refused, naming the field and the distance, rather than
    // rebuilding the curve from the map's start (a different curve, which collides).
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out)]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("start") && stderr(&o).contains("1.414214 m from the map's start"), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
    // With the same flags: the planned curve, bit for bit.
    let o =
        run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out), "--start", "-9,9", "--goal", "9,-9"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["certified"], "hermite-nodes");
    assert_eq!(v["length"], report["length"]);
    assert_eq!(v["min_clearance"], report["min_clearance"]);
    // Other flags: refused, saying which.
    let o =
        run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out), "--start", "-9,9", "--goal", "9,-8"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("goal") && stderr(&o).contains("1.000000 m from --goal"), "{}", stderr(&o));
}

/// A plan with a fixed start heading is rebuilt with that heading (the same length and curvature
/// to the bit); a different heading on the command line is a disagreement, by how much.
#[test]
fn a_plan_made_with_a_start_heading_is_rebuilt_with_that_heading() {
    let d = tmpdir("heading");
    let (map, robot) = (root("maps/paper-scenario-1.ron"), root("robots/point.urdf"));
    let out = d.join("plan.json");
    // The map's start, with a heading the map does not fix. The paper's method: the default
    // one plans a curvature-limited robot with a fixed heading route first, whose report is
    // the segmented one (`tests/search_plan.rs` checks that).
    let o = run(&[
        "plan",
        "--map",
        s(&map),
        "--robot",
        s(&robot),
        "--method",
        "paper",
        "--seed",
        "1",
        "--start",
        "-10,10,-0.3",
        "--out",
        s(&out),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(report["start_heading"], -0.3);
    // Rebuilt with the recorded heading, not a free one (which would be a different curve):
    // the planned one, the same length to the bit.
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["start_heading"], -0.3);
    assert_eq!(v["length"], report["length"]);
    assert_eq!(v["max_curvature"], report["max_curvature"]);
    // A heading the command line fixes otherwise is a disagreement, by how much.
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out), "--start", "-10,10,0.2"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("start_heading") && stderr(&o).contains("by 0.500000 rad"), "{}", stderr(&o));
}

/// `check` certifies the padded footprint a plan file records, unless `--padding` says
/// otherwise.
#[test]
fn check_uses_the_padding_the_plan_file_records() {
    let d = tmpdir("padding");
    let (map, robot) = (root("maps/warehouse.ron"), root("robots/rect-diffdrive.urdf"));
    let out = d.join("padded.json");
    let o = run(&["plan", "--map", s(&map), "--robot", s(&robot), "--seed", "1", "--padding", "0.2", "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let report: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["padding"], 0.2);
    assert_eq!(v["min_clearance"], report["min_clearance"]);
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out), "--padding", "0"]);
    let real = json(&o);
    assert_eq!(real["padding"], 0.0);
    // Both are proven lower bounds within 1 % of the truth, and the truth differs by at least 0.2.
    let (r, p) = (real["min_clearance"].as_f64().unwrap(), report["min_clearance"].as_f64().unwrap());
    assert!(r >= (p + 0.2) * 0.99, "{r} vs {p} + 0.2");
}

/// A map where the chords of three sparse waypoints pass through a small circle that the smooth
/// curve through them clears by about 0.3 m.
fn chord_map(d: &Path) -> PathBuf {
    write(
        d,
        "chord.ron",
        "(name: \"chord\", bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-8.0, 0.0), goal: (8.0, 0.0),
          obstacles: [Circle(center: (-4.0, 1.0), radius: 0.15), Circle(center: (0.0, 0.0), radius: 1.0)])",
    )
}

/// Three sparse waypoints whose chord crosses a small circle: the spline through them clears it,
/// but the polyline does not, so the samples are not feasible in any file format; waypoints
/// around both circles are.
#[test]
fn sparse_waypoints_whose_chord_crosses_an_obstacle_are_not_feasible() {
    let d = tmpdir("chord");
    let map = chord_map(&d);
    let robot = root("robots/point.urdf");
    let csv = write(&d, "sparse.csv", "x,y\n-8,0\n0,2\n8,0\n");
    // The test's geometry: the spline through the points clears the small circle.
    let world = slimepath::io::map::load_map(&map).unwrap().world;
    let pts = [Point::new(-8.0, 0.0), Point::new(0.0, 2.0), Point::new(8.0, 0.0)];
    let spline = PathCurve::new(
        &pts,
        slimepath::geometry::curve::Knots::ChordLength,
        slimepath::geometry::curve::Interpolation::CubicSpline,
        EndHeadings::default(),
    )
    .unwrap();
    let fp = slimepath::robot::Footprint::point();
    assert!((0..=10_000).all(|i| {
        let c = spline.sample(i as Real / 10_000.0);
        world.clearance(&fp, &Pose::new(c.position, c.heading), 2.0).distance > 0.2
    }));
    // The polyline collides, so the samples are not feasible, however well the spline avoids
    // the circle.
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&csv)]);
    assert_eq!(o.status.code(), Some(5), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["feasible"], false);
    assert_eq!(v["collision_free"], false);
    assert_eq!(v["polyline"]["collision_free"], false);
    assert_eq!(v["polyline"]["corners"], 1);
    assert_eq!(v["certified"], "c2-spline-through-samples");
    assert!(v["deviation_bound"].as_f64().unwrap() > 0.3, "{v}");
    assert!(stderr(&o).contains("obstacle 0 (Circle)"), "{}", stderr(&o));
    // The same waypoints as JSON samples, GeoJSON and nav_msgs YAML: the same verdict.
    let samples = write(&d, "sparse.json", r#"{"samples": [{"x": -8, "y": 0}, {"x": 0, "y": 2}, {"x": 8, "y": 0}]}"#);
    let geo = write(
        &d,
        "sparse.geojson",
        r#"{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[-8, 0], [0, 2], [8, 0]]}, "properties": {}}"#,
    );
    let yaml = write(
        &d,
        "sparse.yaml",
        "header:\n  frame_id: map\nposes:\n  - pose:\n      position: {x: -8.0, y: 0.0, z: 0.0}\n  - pose:\n      position:\n        x: 0.0\n        y: 2.0\n        z: 0.0\n  - pose:\n      position: {x: 8.0, y: 0.0, z: 0.0}\n",
    );
    // GeoJSON positions may carry an altitude.
    let geo3 = write(
        &d,
        "sparse3.geojson",
        r#"{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[-8, 0, 5], [0, 2, 5], [8, 0, 5]]}}"#,
    );
    for p in [&samples, &geo, &geo3, &yaml] {
        let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(p)]);
        assert_eq!(o.status.code(), Some(5), "{}: {}", p.display(), stderr(&o));
        assert_eq!(json(&o)["polyline"]["corners"], 1, "{}", p.display());
    }
    // Around both circles the polyline is clear, but its corners are not curvature-compliant:
    // the spline through it is certified too, and it is feasible.
    let around = write(&d, "around.csv", "x,y\n-8,0\n-4,-1.5\n0,-2\n4,-1.5\n8,0\n");
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&around)]);
    let v = json(&o);
    assert_eq!(v["polyline"]["collision_free"], true, "{v}");
    assert_eq!(v["certified"], "c2-spline-through-samples");
    assert!(v["max_curvature"].as_f64().unwrap() < 1.0, "{v}");
    assert_eq!(o.status.code(), Some(0), "{v}");
}

/// A plan's 5 cm samples, read back from CSV, YAML and GeoJSON, are certified as the spline
/// through them within a centimetre of the polyline.
#[test]
fn the_samples_of_a_plan_are_certified_through_every_output_format() {
    let d = tmpdir("formats");
    let (map, robot) = (root("maps/u-trap.ron"), root("robots/disc-agv.urdf"));
    for ext in ["csv", "yaml", "geojson"] {
        let out = d.join(format!("plan.{ext}"));
        let o = run(&["plan", "--map", s(&map), "--robot", s(&robot), "--seed", "2", "--out", s(&out)]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&out)]);
        let v = json(&o);
        assert_eq!(v["certified"], "c2-spline-through-samples", "{ext}: {v}");
        assert_eq!(o.status.code(), Some(0), "{ext}: {}: {v}", stderr(&o));
        // 5 cm samples of a κ ≤ 2 path: the spline is within a centimetre of the polyline.
        assert!(v["deviation_bound"].as_f64().unwrap() < 0.01, "{ext}: {v}");
    }
}

/// A CSV starting with a byte-order mark reads like one without; another invisible character is
/// shown escaped in the error.
#[test]
fn a_csv_with_a_byte_order_mark_is_read() {
    let d = tmpdir("bom");
    let map = root("tests/bad_inputs/ok-map.ron");
    let robot = root("robots/point.urdf");
    let plain = write(&d, "plain.csv", "x,y\n-8,0\n-4,3\n4,3\n8,0\n");
    let bom = write(&d, "bom.csv", "\u{feff}x,y\n-8,0\n-4,3\n4,3\n8,0\n");
    let a = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&plain)]);
    let b = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&bom)]);
    assert!(a.status.code() == Some(0) || a.status.code() == Some(5), "{}", stderr(&a));
    assert_eq!(b.status.code(), a.status.code(), "{}", stderr(&b));
    assert_eq!(a.stdout, b.stdout);
    // An invisible character that is not a BOM is shown escaped.
    let zw = write(&d, "zw.csv", "\u{200b}x,y\n-8,0\n8,0\n");
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&zw)]);
    assert_eq!(o.status.code(), Some(3));
    assert!(stderr(&o).contains(r"\u{200b}x,y"), "{}", stderr(&o));
}

/// The README's guarantee against a dense oracle on the planned curve: the proven clearance is
/// below the dense minimum and within 2 % of it, and the real footprint clears obstacles by at
/// least that plus the padding.
#[test]
fn the_real_footprint_clears_obstacles_by_min_clearance_plus_padding_on_the_continuous_curve() {
    // The README's guarantee, against a dense oracle on the planned curve: a sampled minimum
    // would overstate the true one (by 20 µm here), the proven bound may not.
    let map = slimepath::io::map::load_map(&root("maps/warehouse.ron")).unwrap();
    let robot = slimepath::io::urdf::load_robot(&root("robots/rect-diffdrive.urdf")).unwrap();
    let padding = 0.2;
    let mut padded = robot.clone();
    padded.footprint = robot.footprint.padded(padding).unwrap();
    let config = slimepath::planner::PlannerConfig::default().with_seed(1);
    let plan = slimepath::planner::plan(&map, &padded, &config).unwrap();
    assert!(plan.feasible());
    let c = &plan.certificate;
    assert!(c.min_clearance <= c.min_clearance_sampled);
    let n = 200_000;
    let (mut real, mut grown) = (Real::INFINITY, Real::INFINITY);
    for i in 0..=n {
        let smp = plan.curve.sample(i as Real / n as Real);
        let pose = Pose::new(smp.position, smp.heading);
        real = real.min(map.world.clearance(&robot.footprint, &pose, 2.0).distance);
        grown = grown.min(map.world.clearance(&padded.footprint, &pose, 2.0).distance);
    }
    assert!(c.min_clearance <= grown, "bound {} above the dense minimum {grown}", c.min_clearance);
    assert!(c.min_clearance >= grown * 0.98, "bound {} far below the dense minimum {grown}", c.min_clearance);
    assert!(real >= c.min_clearance + padding, "{real} < {} + {padding}", c.min_clearance);
}

/// `bound --robot` uses the largest disc about `base_link` inside the footprint, which goes
/// wherever the footprint can: a car whose rear axle is near the map edge still gets a path.
#[test]
fn bound_robot_uses_a_disc_inside_the_footprint_about_base_link() {
    // The car's base_link is its rear axle, 0.15 m from the back of the chassis: the 0.3 m
    // half-width disc about it sticks out behind. With the map edge 0.2 m behind the start, a
    // bound with that disc would say no path exists, yet `plan` certifies one.
    let d = tmpdir("bound-car");
    let map = write(
        &d,
        "behind.ron",
        "(name: \"behind\", bounds: (min: (-0.2, -3.0), max: (12.0, 3.0)), start: (0.0, 0.0), goal: (10.0, 0.0),
          start_heading: Some(0.0), goal_heading: Some(0.0), obstacles: [])",
    );
    let car = root("robots/ackermann-car.urdf");
    let o = run(&["bound", "--map", s(&map), "--robot", s(&car)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert!((v["radius"].as_f64().unwrap() - 0.15).abs() < 1e-12, "{v}");
    assert_eq!(v["length"], 10.0);
    let o = run(&["plan", "--map", s(&map), "--robot", s(&car), "--seed", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // The disc is inside the footprint.
    let robot = slimepath::io::urdf::load_robot(&car).unwrap();
    let r = slimepath::bound::base_link_disc_radius(&robot.footprint);
    for i in 0..360 {
        let a = (i as Real).to_radians();
        let p = Point::new(r * a.cos(), r * a.sin());
        assert!(robot.footprint.parts().iter().any(|(pose, shape)| shape.contains_point(pose, p)), "{p:?}");
    }
    // Shipped robots: a point, a centred disc, and the rectangle about its centre.
    for (name, want) in [("point", 0.0), ("disc-agv", 0.3), ("rect-diffdrive", 0.2)] {
        let rb = slimepath::io::urdf::load_robot(&root(&format!("robots/{name}.urdf"))).unwrap();
        assert!((slimepath::bound::base_link_disc_radius(&rb.footprint) - want).abs() < 1e-12, "{name}");
    }
}

/// On a map too large for the exhaustive search, a blocked corridor is `none_found` (a path may
/// exist), never `none_exists`.
#[test]
fn bound_says_none_found_when_only_the_corridor_search_gave_up() {
    use slimepath::bound::{search, Search};
    use slimepath::world::{ObstacleShape, World};
    let (bounds, start, goal, mut shapes) = slimepath::world::generate::generate_polygon_map(10_000, 1);
    // A wall across the whole map, halfway: no path exists, but the exact search is too large
    // to prove it, so all that may be said is that none was found.
    let mid = (start + goal) * 0.5;
    let height = bounds.max.y - bounds.min.y;
    shapes.push(ObstacleShape::Rectangle { center: [mid.x, mid.y], size: [0.5, 4.0 * height], angle: 0.0 });
    let big = World::new(bounds, shapes).unwrap();
    assert!(matches!(search(&big, start, goal, 0.2), Search::NoneFound));
    let small = World::new(
        slimepath::world::Bounds { min: Point::new(-5.0, -5.0), max: Point::new(5.0, 5.0) },
        vec![ObstacleShape::Rectangle { center: [0.0, 0.0], size: [0.5, 20.0], angle: 0.0 }],
    )
    .unwrap();
    assert!(matches!(search(&small, Point::new(-4.0, 0.0), Point::new(4.0, 0.0), 0.2), Search::NoneExists));
    // The command line says which.
    let d = tmpdir("bound-none");
    let map = write(
        &d,
        "wall.ron",
        "(name: \"wall\", bounds: (min: (-5.0, -5.0), max: (5.0, 5.0)), start: (-4.0, 0.0), goal: (4.0, 0.0),
          obstacles: [Rectangle(center: (0.0, 0.0), size: (0.5, 20.0), angle: 0.0)])",
    );
    let o = run(&["bound", "--map", s(&map), "--radius", "0.2"]);
    assert_eq!(o.status.code(), Some(5));
    assert_eq!(json(&o)["result"], "none_exists");
    assert!(stderr(&o).contains("no collision-free path exists"), "{}", stderr(&o));
}

/// Not a test: prints what the refined clearance bound costs and how tight it is, for the
/// record (`cargo test --release --test soundness_check -- --ignored --nocapture`).
#[test]
#[ignore]
fn clearance_bound_cost_and_tightness() {
    use slimepath::certify::{certify, CertifyConfig};
    for (m, r, pad) in [
        ("warehouse", "rect-diffdrive", 0.2),
        ("paper-scenario-1", "point", 0.0),
        ("u-trap", "disc-agv", 0.0),
        ("warehouse", "ackermann-car", 0.1),
    ] {
        let map = slimepath::io::map::load_map(&root(&format!("maps/{m}.ron"))).unwrap();
        let robot = slimepath::io::urdf::load_robot(&root(&format!("robots/{r}.urdf"))).unwrap();
        let mut padded = robot.clone();
        padded.footprint = robot.footprint.padded(pad).unwrap();
        let config = slimepath::planner::PlannerConfig::default().with_seed(1);
        let plan = slimepath::planner::plan(&map, &padded, &config).unwrap();
        let t = std::time::Instant::now();
        let plain = certify(&plan.curve, &map.world, &padded, &CertifyConfig::default());
        let t_plain = t.elapsed();
        let t = std::time::Instant::now();
        let tight = certify(&plan.curve, &map.world, &padded, &CertifyConfig::default().reporting());
        let t_tight = t.elapsed();
        let n = 400_000;
        let (mut real, mut grown) = (Real::INFINITY, Real::INFINITY);
        for i in 0..=n {
            let smp = plan.curve.sample(i as Real / n as Real);
            let pose = Pose::new(smp.position, smp.heading);
            real = real.min(map.world.clearance(&robot.footprint, &pose, 2.0).distance);
            grown = grown.min(map.world.clearance(&padded.footprint, &pose, 2.0).distance);
        }
        println!(
            "{m} / {r} / padding {pad}: dense minimum {grown:.9} m; sampled (the old min_clearance) {:.9} \
             (real − it − padding = {:.2e} m); unrefined bound {:.9}; refined bound {:.9} ({:.2} % below); \
             certify {:.2} ms unrefined, {:.2} ms refined",
            plain.min_clearance_sampled,
            real - plain.min_clearance_sampled - pad,
            plain.min_clearance,
            tight.min_clearance,
            100.0 * (1.0 - tight.min_clearance / grown),
            t_plain.as_secs_f64() * 1e3,
            t_tight.as_secs_f64() * 1e3,
        );
    }
}

/// A robot without a curvature limit is certified on the polyline itself, turns in place
/// included: a bar turning at a corner near a circle is clear or not as a dense check says.
#[test]
fn an_unconstrained_robot_is_certified_on_the_polyline_turns_in_place_included() {
    let d = tmpdir("polyline");
    // A 2 m × 0.1 m bar with no curvature limit (no <planner>, no steering joints).
    let robot = write(
        &d,
        "bar.urdf",
        r#"<robot name="bar"><link name="base_link"><collision><geometry><box size="2.0 0.1 0.1"/></geometry></collision></link></robot>"#,
    );
    let map = write(
        &d,
        "corner.ron",
        "(name: \"corner\", bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-8.0, 0.0), goal: (0.0, 8.0),
          obstacles: [Circle(center: (0.6, 0.6), radius: 0.1)])",
    );
    // Along x, then up: the bar turning in place at (0, 0) sweeps through the circle at 45°,
    // which neither straight piece touches.
    let corner = write(&d, "corner.csv", "x,y\n-8,0\n0,0\n0,8\n");
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&corner)]);
    assert_eq!(o.status.code(), Some(5), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["certified"], "polyline");
    assert_eq!(v["collision_free"], false);
    assert_eq!(v["polyline"]["corners"], 1);
    assert!(stderr(&o).contains("obstacle 0 (Circle) at (0.000, 0.000)"), "{}", stderr(&o));
    // Turning 1 m earlier, at (-1, 0), the bar clears the circle.
    let early = write(&d, "early.csv", "x,y\n-8,0\n-1,0\n-1,8\n0,8\n");
    let o = run(&["check", "--map", s(&map), "--robot", s(&robot), "--path", s(&early)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["certified"], "polyline");
    assert_eq!(v["feasible"], true);
    assert_eq!(v["length"], 16.0);
    assert_eq!(v["max_curvature"], Value::Null, "a corner's curvature is infinite");
    assert!(v["min_clearance"].as_f64().unwrap() > 0.0);
}
