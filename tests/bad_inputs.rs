//! The bad-input catalogue: every file in `tests/bad_inputs/` is a case with the exit code and
//! error text it must give. No case may panic (exit 101) or print a backtrace, and none may
//! write an output file.

mod common;

use common::{bin, robot_path, root, tmpdir};
use std::path::{Path, PathBuf};

/// `tests/bad_inputs/`, the catalogue.
fn dir() -> PathBuf {
    root("tests/bad_inputs")
}

/// (file, exit code, texts the message must contain). `FILE` stands for the case's file name.
const CASES: &[(&str, i32, &[&str])] = &[
    // Maps: `plan --map CASE --robot robots/point.urdf`.
    ("map-malformed.ron", 3, &["FILE:5:5", "comma"]),
    ("map-unknown-field.ron", 3, &["FILE:6:5", "unknown field `robot_radius`"]),
    ("map-missing-start.ron", 3, &["FILE", "missing field `start`"]),
    ("map-missing-goal.ron", 3, &["FILE", "missing field `goal`"]),
    ("map-missing-bounds.ron", 3, &["FILE", "missing field `bounds`"]),
    ("map-inverted-bounds.ron", 3, &["FILE:2:5", "bounds", "empty or inverted"]),
    ("map-empty-bounds.ron", 3, &["FILE:2:5", "bounds", "empty or inverted"]),
    ("map-nan.ron", 3, &["FILE:6:", "obstacle 0 (Circle)", "center.y is NaN"]),
    ("map-infinite.ron", 3, &["FILE:6:", "obstacle 0 (Rectangle)", "inf"]),
    ("map-negative-radius.ron", 3, &["FILE:7:", "obstacle 1 (Circle)", "radius is -1"]),
    ("map-zero-size.ron", 3, &["FILE:6:", "obstacle 0 (Rectangle)", "must be > 0"]),
    ("map-polygon-two-vertices.ron", 3, &["FILE:6:", "obstacle 0 (Polygon)", "at least 3 vertices"]),
    ("map-polygon-self-intersecting.ron", 3, &["FILE:7:", "obstacle 1 (Polygon)", "not simple"]),
    ("map-polygon-duplicate-vertex.ron", 3, &["FILE:6:", "obstacle 0 (Polygon)", "duplicate"]),
    ("map-start-in-obstacle.ron", 4, &["FILE", "start", "obstacle 0 (Circle)", "penetration 0.500 m"]),
    ("map-goal-in-obstacle.ron", 4, &["FILE", "goal", "obstacle 0 (Rectangle)", "penetration 0.500 m"]),
    ("map-start-outside-bounds.ron", 4, &["FILE", "start", "outside the bounds", "2.000 m"]),
    ("map-goal-equals-start.ron", 4, &["FILE", "goal", "coincides with the start"]),
    ("map-empty.ron", 3, &["FILE", "empty"]),
    ("map-binary-garbage.ron", 3, &["FILE:1:", "UTF-8"]),
    // Found by the fuzzer: a far-away obstacle that f64 cannot resolve once used to panic.
    ("map-coordinate-too-large.ron", 3, &["FILE", "obstacle 0 (Rectangle)", "not within"]),
    // Robots: `plan --map tests/bad_inputs/ok-map.ron --robot CASE`.
    ("robot-malformed.urdf", 3, &["FILE:6:3", "collision"]),
    ("robot-empty.urdf", 3, &["FILE", "empty"]),
    ("robot-garbage.urdf", 3, &["FILE:1:", "UTF-8"]),
    ("robot-no-links.urdf", 3, &["FILE:2:1", "no <link>"]),
    (
        "robot-mesh-only.urdf",
        3,
        &[
            "FILE:7:9",
            "link 'base_link' collision mesh 'package://demo_car/meshes/body.stl'",
            "package 'demo_car' is not on --package-path, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH",
            "--package-path demo_car=DIR",
        ],
    ),
    ("robot-steering-no-limit.urdf", 3, &["FILE:12:3", "joint 'steering_joint'", "no <limit>"]),
    ("robot-steering-zero-limit.urdf", 3, &["FILE:17:5", "joint 'steering_joint'", "zero steering limit"]),
    ("robot-steering-limit-too-large.urdf", 3, &["FILE:17:5", "joint 'steering_joint'", "π/2"]),
    ("robot-negative-curvature.urdf", 3, &["FILE:8:5", "planner/max_curvature", "-0.5"]),
    ("robot-nan-curvature.urdf", 3, &["FILE:8:5", "planner/max_curvature", "not a number"]),
    ("robot-car.urdf.xacro", 3, &["FILE", "xacro", "expanded first"]),
    // Robots: issue 21 (the sharpness limit, explicit or from the steering rate and a speed).
    ("robot-negative-sharpness.urdf", 3, &["FILE:8:5", "planner/max_sharpness", "-0.5", "1/m²"]),
    (
        "robot-steering-zero-velocity.urdf",
        3,
        &["FILE:16:5", "joint 'steering_joint' <limit> velocity", "0 rad/s", "<planner><speed>"],
    ),
    // Robots: issue 13 and 14 (footprint of the whole robot, planner element, ranges).
    ("robot-turning-radius-huge.urdf", 3, &["FILE:6:5", "planner/min_turning_radius", "1e200", "[1e-6, 1e6] m"]),
    ("robot-max-curvature-huge.urdf", 3, &["FILE:6:5", "planner/max_curvature", "1e9", "[1e-6, 1e6] 1/m"]),
    ("robot-joint-offset-huge.urdf", 3, &["FILE:6:3", "joint 'far_joint' <origin>", "link 'sensor' 1e308 m"]),
    ("robot-planner-in-link.urdf", 3, &["FILE:6:5", "must be a child of <robot>", "link 'base_link'"]),
    ("robot-no-geometry.urdf", 3, &["FILE:3:1", "no <collision> or <visual> geometry", "<planner><point/>"]),
    ("robot-prismatic.urdf", 3, &["FILE:6:3", "joint 'lift_joint'", "prismatic", "--ignore-link fork"]),
    ("robot-wheel-off-axle.urdf", 3, &["FILE:6:3", "joint 'paddle_joint'", "would change as it turns"]),
    ("robot-tilted-joint.urdf", 3, &["FILE:6:3", "joint 'arm_joint'", "--ignore-link arm"]),
    ("robot-pan-no-limit.urdf", 3, &["FILE:6:3", "joint 'pan_joint' <limit>", "swept outline"]),
    ("robot-ignore-unknown-link.urdf", 3, &["FILE:7:5", "planner/ignore_link", "no link named 'top_plate'"]),
    ("robot-ignore-root.urdf", 3, &["FILE:4:3", "link 'base_link'", "root link cannot be left out"]),
    ("robot-ignore-no-name.urdf", 3, &["FILE:6:5", "planner/ignore_link", "missing name"]),
    (
        "robot-visual-mesh-only.urdf",
        3,
        &[
            "FILE:5:23",
            "link 'base_link' visual mesh 'package://racecar/meshes/body.stl'",
            "--package-path racecar=DIR",
        ],
    ),
    // Meshes (issue 14, item 4): files that cannot be found or read, and meshes that cannot be
    // footprints. The meshes these refer to are in tests/data/meshes/.
    (
        "robot-mesh-missing-file.urdf",
        3,
        &[
            "FILE:6:26",
            "link 'wheel' collision mesh 'meshes/no-such-wheel.stl'",
            "no such file; tried ",
            "tests/bad_inputs/meshes/no-such-wheel.stl",
            "--ignore-link wheel",
        ],
    ),
    (
        "robot-mesh-garbage.urdf",
        3,
        &["FILE:5:26", "link 'base_link' collision mesh", "garbage.stl cannot be read as an STL, OBJ or COLLADA mesh"],
    ),
    ("robot-mesh-nan.urdf", 3, &["FILE:5:26", "nan.stl has a vertex that is not finite: [NaN, 1.0, 0.0]"]),
    ("robot-mesh-unknown-format.urdf", 3, &["FILE:5:26", "SOURCES.md is not an STL, OBJ or COLLADA file"]),
    ("robot-mesh-http.urdf", 3, &["FILE:5:26", "the http:// scheme is not supported"]),
    (
        "robot-mesh-package-without-path.urdf",
        3,
        &["FILE:5:26", "'package://demo_car'", "needs a package name and a path"],
    ),
    ("robot-mesh-empty-filename.urdf", 3, &["FILE:5:26", "collision mesh ''", "the filename is empty"]),
    ("robot-mesh-file-url-empty.urdf", 3, &["FILE:5:26", "'file://'", "a file:// filename needs a path"]),
    ("robot-mesh-zero-scale.urdf", 3, &["FILE:4:3", "link 'base_link' footprint", "degenerate"]),
    ("robot-mesh-scale-bad.urdf", 3, &["FILE:5:26", "<mesh> scale", "is not 3 numbers"]),
    (
        "robot-mesh-wheel-not-round.urdf",
        3,
        &[
            "FILE:12:3",
            "joint 'wheel_joint'",
            "link 'wheel' would change as it turns",
            "round mesh",
            "--ignore-link wheel",
        ],
    ),
    (
        "robot-steering-beside-wheels.urdf",
        3,
        &["FILE:12:3", "steering joint 'steering_joint'", "in front of or behind"],
    ),
    (
        "robot-steering-curvature-tiny.urdf",
        3,
        &["FILE:12:3", "steering joint 'steering_joint'", "out of the supported range"],
    ),
    ("robot-late-declaration-bad.urdf", 3, &["FILE:2:3", "unexpected XML declaration"]),
    ("robot-collision-offset-huge.urdf", 3, &["FILE:4:3", "link 'base_link' collision <origin>", "1e300 m"]),
    // Paths: `check --map tests/bad_inputs/ok-map.ron --robot robots/point.urdf --path CASE`.
    ("path-empty.csv", 3, &["FILE", "at least 2 points, got 0"]),
    ("path-one-point.csv", 3, &["FILE", "at least 2 points, got 1"]),
    ("path-nan.json", 3, &["FILE:1:26"]),
    ("path-wrong-start.csv", 3, &["FILE", "start", "1.118 m from the map's start"]),
    ("path-start-disagrees.json", 3, &["FILE", "start", "0.500000 m from the map's start", "--start/--goal"]),
    ("path-goal-disagrees.json", 3, &["FILE", "goal", "2.000000 m from the map's goal", "--start/--goal"]),
    ("path-geojson-start-disagrees.geojson", 3, &["FILE", "start", "1.000000 m from the map's start"]),
    ("path-start-without-goal.json", 3, &["FILE", "goal", "gives a start but no goal"]),
    ("path-goal-without-start.json", 3, &["FILE", "start", "gives a goal but no start"]),
    ("path-start-not-a-point.json", 3, &["FILE:1:18", "invalid type", "array of length 2"]),
    ("path-negative-padding.json", 3, &["FILE", "padding", "got -0.1"]),
    ("path-wrong-goal.csv", 3, &["FILE", "goal", "1.000 m from the map's goal"]),
    ("path-yaml-missing-y.yaml", 3, &["FILE:5:", "position", "needs both x and y"]),
    ("path-yaml-bad-number.yaml", 3, &["FILE:7:", "position.x", "not a number: \"one\""]),
    ("path-yaml-block-bad-number.yaml", 3, &["FILE:11:", "position.y", "not a number: \"nope\""]),
    ("path-yaml-unclosed.yaml", 3, &["FILE:5:", "position", "must end on its line"]),
    ("path-yaml-scalar-position.yaml", 3, &["FILE:5:", "position", "expected a mapping with x and y"]),
    ("path-yaml-no-poses.yaml", 3, &["FILE", "at least 2 points, got 0"]),
    ("path-geojson-no-geometry.geojson", 3, &["FILE", "neither `nodes` nor `samples`", "geometry.coordinates"]),
    ("path-geojson-one-point.geojson", 3, &["FILE", "at least 2 points, got 1"]),
    ("path-geojson-out-of-range.geojson", 3, &["FILE:1:90", "number out of range"]),
    ("path-bom-bad-number.csv", 3, &["FILE:3:", "column x", "\"abc,0\""]),
    ("path-double-bom.csv", 3, &["FILE:1:1", "header", "\\u{feff}x,y"]),
    ("path-zero-width-header.csv", 3, &["FILE:1:1", "header", "\\u{200b}x,y"]),
    ("path-samples-missing-y.json", 3, &["FILE:1:46", "missing field `y`"]),
    ("path-nodes-three-numbers.json", 3, &["FILE:1:23"]),
    ("path-knots-unknown.json", 3, &["FILE:1:17", "unknown variant `cubic`", "chord_length"]),
    ("path-heading-not-a-number.json", 3, &["FILE:1:67", "invalid type: string \"north\""]),
    ("path-geojson-short-position.geojson", 3, &["FILE", "geometry.coordinates[0]", "needs x and y, got 1"]),
    ("path-missing-value.csv", 3, &["FILE:3:", "column y", "\"5\""]),
    ("path-no-x-column.csv", 3, &["FILE:1:1", "header", "needs `x` and `y` columns, found \"y\""]),
    ("path-json-unquoted-key.json", 3, &["FILE:1:2", "key must be a string"]),
    // The exact world model (issue 13): a convex part whose edge is too short for f64 to give
    // its normal (never silently skipped). A concave polygon over the decomposition's cap is
    // written by `a_concave_polygon_over_the_cap_is_refused_by_name` (a 2.6 MB file).
    ("map-polygon-edge-too-short.ron", 3, &["FILE:8:", "obstacle 1 (Polygon)", "edge too short"]),
];

fn run_case(file: &str, out: &Path) -> std::process::Output {
    let case = dir().join(file);
    let ok_map = dir().join("ok-map.ron");
    let point = robot_path("point.urdf");
    let mut cmd = bin();
    if file.starts_with("map-") {
        cmd.args(["plan", "--map"]).arg(&case).arg("--robot").arg(&point).arg("--out").arg(out);
    } else if file.starts_with("robot-") {
        cmd.args(["plan", "--map"]).arg(&ok_map).arg("--robot").arg(&case).arg("--out").arg(out);
    } else {
        cmd.args(["check", "--map"]).arg(&ok_map).arg("--robot").arg(&point).arg("--path").arg(&case);
    }
    cmd.args(if file.starts_with("path-") { vec![] } else { vec!["--iterations", "2"] });
    cmd.output().expect("the binary runs")
}

#[test]
fn every_bad_input_gives_its_exit_code_and_message() {
    let out_dir = tmpdir("cases");
    let mut failures = Vec::new();
    for (file, code, texts) in CASES {
        let out = out_dir.join(format!("{file}.json"));
        let o = run_case(file, &out);
        let err = String::from_utf8_lossy(&o.stderr);
        let got = o.status.code();
        if got != Some(*code) {
            failures.push(format!("{file}: exit {got:?}, expected {code}: {err}"));
        }
        if err.contains("panicked") || err.contains("RUST_BACKTRACE") {
            failures.push(format!("{file}: panicked: {err}"));
        }
        if let Some(cause) = repeated_cause(&err) {
            failures.push(format!("{file}: the cause `{cause}` is printed twice: {err}"));
        }
        for t in texts.iter() {
            let t = t.replace("FILE", file);
            if !err.contains(&t) {
                failures.push(format!("{file}: message lacks `{t}`: {err}"));
            }
        }
        if out.exists() {
            failures.push(format!("{file}: an output file was written for invalid input"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Whole command lines that must be refused: (arguments, exit code, texts the message must
/// contain). `BAD` stands for `tests/bad_inputs`, `ROOT` for the repository root and `OUT` for a
/// fresh output path in a temporary folder (which must not exist afterwards: nothing is written
/// for a refused command).
const ARG_CASES: &[(&[&str], i32, &[&str])] = &[
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "x",
            "--out",
            "OUT",
        ],
        2,
        &["--seed"],
    ),
    // --- robust: begin (helper "robust" appends below this line) ---
    // Numeric flags of `plan`: each out of its range, refused with exit 2 before any work.
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--samples",
            "401",
        ],
        2,
        &["--samples", "401", "2 to 400 with --method slimepath"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--samples",
            "1",
        ],
        2,
        &["--samples", "1 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--method",
            "paper",
            "--samples",
            "10001",
        ],
        2,
        &["--samples", "10001", "2 to 10000 with --method paper"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--method",
            "lrsma-m3",
            "--samples",
            "0",
        ],
        2,
        &["--samples", "0 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--time-limit",
            "1e20",
        ],
        2,
        &["--time-limit", "1e20", "up to 1e6"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--time-limit",
            "0",
        ],
        2,
        &["--time-limit", "0 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--time-limit",
            "-1",
        ],
        2,
        &["--time-limit", "-1 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--time-limit",
            "NaN",
        ],
        2,
        &["--time-limit", "NaN is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--time-limit",
            "inf",
        ],
        2,
        &["--time-limit", "inf is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--iterations",
            "100000000000000000",
        ],
        2,
        &["--iterations", "100000000000000000", "1 to 1000000"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--iterations",
            "0",
        ],
        2,
        &["--iterations", "0 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--iterations",
            "1000001",
        ],
        2,
        &["--iterations", "1000001 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--iterations",
            "1e17",
        ],
        2,
        &["--iterations", "1e17"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--population",
            "1000000000",
        ],
        2,
        &["--population", "1000000000", "2 to 10000"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--population",
            "1",
        ],
        2,
        &["--population", "1 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--population",
            "0",
        ],
        2,
        &["--population", "0 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-curvature",
            "1e-160",
        ],
        2,
        &["--max-curvature", "1e-160", "1e-9 to 1e9 1/m"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-curvature",
            "1e300",
        ],
        2,
        &["--max-curvature", "1e300 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-curvature",
            "-1",
        ],
        2,
        &["--max-curvature", "-1 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-curvature",
            "0",
        ],
        2,
        &["--max-curvature", "0 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-curvature",
            "NaN",
        ],
        2,
        &["--max-curvature", "NaN is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-nodes",
            "0",
        ],
        2,
        &["--max-nodes", "0", "3 to 100"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-nodes",
            "2",
        ],
        2,
        &["--max-nodes", "2 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-nodes",
            "101",
        ],
        2,
        &["--max-nodes", "101 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--padding",
            "1e300",
        ],
        2,
        &["--padding", "1e300", "0 to 1000 m"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--padding",
            "-0.1",
        ],
        2,
        &["--padding", "-0.1 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/dead-end.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--reverse",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--reverse-penalty",
            "0.5",
        ],
        2,
        &["--reverse-penalty", "0.5 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/dead-end.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--reverse",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--cusp-penalty",
            "1e7",
        ],
        2,
        &["--cusp-penalty", "is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/dead-end.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--reverse",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--spin-penalty",
            "NaN",
        ],
        2,
        &["--spin-penalty", "is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--padding",
            "NaN",
        ],
        2,
        &["--padding", "NaN is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--padding",
            "1001",
        ],
        2,
        &["--padding", "1001 is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--threads",
            "0",
        ],
        2,
        &["--threads", "0 is out of range"],
    ),
    // `--frame-id` must be a ROS frame id, so the nav_msgs YAML never needs quoting.
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--frame-id",
            "odom # robot1",
        ],
        2,
        &["--frame-id", "\"odom # robot1\"", "not a ROS frame id"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--frame-id",
            "a: b",
        ],
        2,
        &["--frame-id", "not a ROS frame id"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--frame-id",
            "map\nodom",
        ],
        2,
        &["--frame-id", "\"map\\nodom\"", "not a ROS frame id"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--frame-id",
            "",
        ],
        2,
        &["--frame-id", "\"\"", "not a ROS frame id"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--frame-id",
            "1map",
        ],
        2,
        &["--frame-id", "not a ROS frame id"],
    ),
    // Poses: coordinates within ±1e7 m (the map limit), a yaw within ±2π.
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--start",
            "1e300,0",
        ],
        2,
        &["--start", "coordinate 1e300", "±1e7 m"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--start",
            "0,2e7",
        ],
        2,
        &["--start", "coordinate 2e7"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--start",
            "0,0,100",
        ],
        2,
        &["--start", "yaw 100", "±2π"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--goal",
            "0,NaN",
        ],
        2,
        &["--goal", "expected \"x,y\" or \"x,y,yaw\""],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--goal",
            "1,2,3,4",
        ],
        2,
        &["--goal", "got \"1,2,3,4\""],
    ),
    // `eval`: nodes far outside any map used to report curvature 0.0.
    (
        &["eval", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--nodes", "1e300,0"],
        2,
        &["--nodes", "node 0 `1e300,0` is out of range", "±1e7 m"],
    ),
    (
        &[
            "eval",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--nodes",
            "0,0;1,1e8",
        ],
        2,
        &["--nodes", "node 1", "out of range"],
    ),
    (
        &[
            "eval",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--nodes",
            "0,0",
            "--samples",
            "1",
        ],
        2,
        &["--samples", "1 is out of range", "2 to 10000"],
    ),
    (
        &[
            "eval",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--nodes",
            "0,0",
            "--samples",
            "10001",
        ],
        2,
        &["--samples", "10001 is out of range"],
    ),
    // `batch` and `reproduce` counts.
    (
        &["batch", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--seeds", "0"],
        2,
        &["--seeds", "0 is out of range", "1 to 100000"],
    ),
    (
        &["batch", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--seeds", "100001"],
        2,
        &["--seeds", "100001 is out of range"],
    ),
    (
        &[
            "reproduce",
            "--maps",
            "ROOT/maps",
            "--robot",
            "ROOT/robots/point.urdf",
            "--out",
            "OUT",
            "--quiet",
            "--runs",
            "0",
        ],
        2,
        &["--runs", "0 is out of range"],
    ),
    (
        &[
            "reproduce",
            "--maps",
            "ROOT/maps",
            "--robot",
            "ROOT/robots/point.urdf",
            "--out",
            "OUT",
            "--quiet",
            "--runs",
            "100001",
        ],
        2,
        &["--runs", "100001 is out of range"],
    ),
    (
        &[
            "reproduce",
            "--maps",
            "ROOT/maps",
            "--robot",
            "ROOT/robots/point.urdf",
            "--out",
            "OUT",
            "--quiet",
            "--threads",
            "0",
        ],
        2,
        &["--threads", "0 is out of range"],
    ),
    // `reproduce` reads its inputs before it creates DIR (OUT must not exist afterwards).
    (
        &["reproduce", "--maps", "ROOT/tests", "--robot", "ROOT/robots/point.urdf", "--out", "OUT", "--quiet"],
        3,
        &["ROOT/tests/paper-scenario-1.ron", "cannot read"],
    ),
    (
        &["reproduce", "--maps", "ROOT/maps", "--robot", "BAD/robot-empty.urdf", "--out", "OUT", "--quiet"],
        3,
        &["robot-empty.urdf", "empty"],
    ),
    // `check --padding`, the same range as `plan --padding`.
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "BAD/path-wrong-start.csv",
            "--padding",
            "-1",
        ],
        2,
        &["--padding", "-1 is out of range"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "BAD/path-wrong-start.csv",
            "--padding",
            "1e300",
        ],
        2,
        &["--padding", "1e300 is out of range"],
    ),
    // `import-ros` poses.
    (
        &["import-ros", "--yaml", "ROOT/maps/ros/office.yaml", "--out", "OUT", "--start", "1e300,0", "--goal", "1,1"],
        2,
        &["--start", "coordinate 1e300"],
    ),
    (
        &["import-ros", "--yaml", "ROOT/maps/ros/office.yaml", "--out", "OUT", "--start", "1,1", "--goal", "1,1,7"],
        2,
        &["--goal", "yaw 7"],
    ),
    // Every file read is capped: an endless stream of NULs is not text and is refused at its
    // first byte (an endless text stream is cut at the cap: `io`'s unit tests), a directory at
    // once.
    (
        &["check", "--map", "BAD/ok-map.ron", "--robot", "ROOT/robots/point.urdf", "--path", "/dev/zero"],
        3,
        &["/dev/zero:1:1", "a NUL byte at byte 0; a path file must be UTF-8 text"],
    ),
    (
        &["check", "--map", "BAD/ok-map.ron", "--robot", "ROOT/robots/point.urdf", "--path", "ROOT/tests"],
        3,
        &["is a directory, not a path file"],
    ),
    (
        &["import-ros", "--yaml", "/dev/zero", "--start", "1,1", "--goal", "2,2", "--out", "OUT"],
        3,
        &["/dev/zero:1:1", "a NUL byte at byte 0; a map_server YAML file must be UTF-8 text"],
    ),
    (
        &["import-ros", "--yaml", "ROOT/tests", "--start", "1,1", "--goal", "2,2", "--out", "OUT"],
        3,
        &["is a directory, not a map_server YAML file"],
    ),
    // Safe writes: an output that is an input or another output, or not a regular file.
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--svg",
            "OUT",
        ],
        2,
        &["--svg: OUT is also --out", "two outputs cannot share a file"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--profile",
            "OUT",
        ],
        2,
        &["--profile: OUT is also --out"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT.svg",
            "--svg",
            "OUT.svg",
            "--history",
            "OUT",
        ],
        2,
        &["--svg: OUT.svg is also --out"],
    ),
    (
        &["plan", "--map", "OUT", "--robot", "ROOT/robots/point.urdf", "--out", "OUT"],
        2,
        &["--out: OUT is also --map", "an input would be overwritten"],
    ),
    (
        &["plan", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "OUT", "--out", "OUT"],
        2,
        &["--out: OUT is also --robot"],
    ),
    (
        &["import-ros", "--yaml", "OUT", "--start", "1,1", "--goal", "2,2", "--out", "OUT"],
        2,
        &["--out: OUT is also --yaml"],
    ),
    (&["bound", "--map", "OUT", "--out", "OUT"], 2, &["--out: OUT is also --map"]),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--svg",
            "ROOT/tests",
        ],
        1,
        &["ROOT/tests: cannot write: is a directory", "only replaces regular files"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--history",
            "ROOT/tests",
        ],
        1,
        &["ROOT/tests: cannot write: is a directory"],
    ),
    // Other usage errors.
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--method",
            "bogus",
        ],
        2,
        &["--method: unknown method 'bogus'", "paper-baseline"],
    ),
    (
        &[
            "batch",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--method",
            "sma-m9x",
        ],
        2,
        &["--method: unknown method 'sma-m9x'"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-sharpness",
            "-1",
        ],
        2,
        &["--max-sharpness", "-1 is out of range", "1e-9 to 1e9 1/m²"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-sharpness",
            "NaN",
        ],
        2,
        &["--max-sharpness", "NaN is out of range"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/ackermann-car.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--max-sharpness",
            "1e300",
        ],
        2,
        &["--max-sharpness", "1e300 is out of range"],
    ),
    (&["info"], 2, &["give --map, --robot or both"]),
    (
        &[
            "bound",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--radius",
            "1",
            "--out",
            "OUT",
        ],
        2,
        &["--radius: give --robot or --radius, not both"],
    ),
    (
        &["eval", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--nodes", ";"],
        2,
        &["--nodes: give at least one node"],
    ),
    (
        &["eval", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--nodes", "1,2,3"],
        2,
        &["--nodes: node 0 `1,2,3` is not a finite `x,y` pair"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT.txt",
        ],
        2,
        &["--out: cannot tell the format from", "OUT.txt"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "ROOT/no-such-dir/plan.json",
        ],
        1,
        &["ROOT/no-such-dir/plan.json: cannot write: the directory ROOT/no-such-dir does not exist"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--threads",
            "-1",
        ],
        2,
        &["invalid value '-1' for '--threads <THREADS>'"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--seed",
            "1",
            "--out",
            "OUT",
            "--iterations",
            "-5",
        ],
        2,
        &["invalid value '-5' for '--iterations <ITERATIONS>'"],
    ),
    (
        &["batch", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "ROOT/robots/point.urdf", "--seeds", "-3"],
        2,
        &["invalid value '-3' for '--seeds <SEEDS>'"],
    ),
    (
        &[
            "reproduce",
            "--maps",
            "ROOT/maps",
            "--robot",
            "ROOT/robots/point.urdf",
            "--out",
            "OUT",
            "--quiet",
            "--scenario",
            "3",
        ],
        2,
        &["invalid value '3' for '--scenario <SCENARIO>'"],
    ),
    // --- robust: end ---
    // --- check: begin ---
    // `check --start/--goal`: the endpoints a plan file is checked against.
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--start",
            "a,b",
        ],
        2,
        &["--start", "expected \"x,y\" or \"x,y,yaw\""],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--goal",
            "1,2,3,4",
        ],
        2,
        &["--goal", "got \"1,2,3,4\""],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--start",
            "nan,0",
        ],
        2,
        &["--start", "got \"nan,0\""],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--start",
            "-8,0,0.2",
        ],
        3,
        &["plan-heading.json", "start_heading", "0.5 rad differs from --start's 0.2 rad by 0.300000 rad"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--goal",
            "8,0,1",
        ],
        3,
        &["plan-heading.json", "goal_heading", "free heading", "--goal fixes it at 1 rad"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--start",
            "-8,1,0.5",
        ],
        3,
        &["plan-heading.json", "start", "1.000000 m from --start (-8, 1)"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--padding",
            "-1",
        ],
        2,
        &["--padding", "-1 is out of range"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--padding",
            "inf",
        ],
        2,
        &["--padding", "inf is out of range"],
    ),
    (
        &[
            "check",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--path",
            "ROOT/tests/data/check/plan-heading.json",
            "--knots",
            "bogus",
        ],
        2,
        &["--knots", "bogus"],
    ),
    // `bound`: radius flags, and a disc that fits nowhere (exhaustive: "exists", nothing written).
    (
        &["bound", "--map", "BAD/ok-map.ron", "--robot", "ROOT/robots/point.urdf", "--radius", "1", "--out", "OUT"],
        2,
        &["--radius", "not both"],
    ),
    (&["bound", "--map", "BAD/ok-map.ron", "--radius=-1", "--out", "OUT"], 2, &["--radius", "got -1"]),
    (&["bound", "--map", "BAD/ok-map.ron", "--radius", "nan", "--out", "OUT"], 2, &["--radius", "got NaN"]),
    (
        &["bound", "--map", "BAD/ok-map.ron", "--radius", "20", "--out", "OUT"],
        5,
        &["no collision-free path exists for a disc of radius 20 m", "exhaustive"],
    ),
    (
        &["bound", "--map", "BAD/ok-map.ron", "--robot", "BAD/robot-empty.urdf", "--out", "OUT"],
        3,
        &["robot-empty.urdf:1:1", "empty"],
    ),
    // --- check: end ---
    // --- urdf: begin ---
    (
        // Issue 13: /dev/zero reports size 0 and used to be read until the OOM killer came.
        &["info", "--robot", "/dev/zero"],
        3,
        &["/dev/zero:1:1", "NUL byte at byte 0"],
    ),
    (
        &["plan", "--map", "ROOT/maps/paper-scenario-1.ron", "--robot", "/dev/zero", "--out", "OUT"],
        3,
        &["/dev/zero", "NUL byte"],
    ),
    (
        &["info", "--robot", "ROOT/tests/data/real/husky.urdf", "--ignore-link", "top_plate"],
        2,
        &["--ignore-link", "no link named 'top_plate'"],
    ),
    (
        &[
            "plan",
            "--map",
            "ROOT/maps/paper-scenario-1.ron",
            "--robot",
            "ROOT/tests/data/real/husky.urdf",
            "--out",
            "OUT",
        ],
        3,
        &["link 'top_plate_link'", "top_plate.stl", "--ignore-link top_plate_link"],
    ),
    (
        &["info", "--robot", "ROOT/tests/data/real/turtlebot3_burger.urdf"],
        3,
        &["turtlebot3_burger.urdf:6:3", "<xacro:arg>", "expanded first"],
    ),
    (
        &["info", "--robot", "ROOT/tests/data/real/jackal.urdf", "--ignore-link", "base_link"],
        3,
        &["link 'base_link'", "root link cannot be left out (--ignore-link)"],
    ),
    // --- urdf: end ---
    // `generate` refuses what the map loader would refuse (issue 13): more polygons than a
    // 16 MiB map file holds, and none at all.
    (&["generate", "--obstacles", "100001", "--out", "OUT"], 2, &["--obstacles", "must be 1 to 100000", "16 MiB"]),
    (&["generate", "--obstacles", "1000000", "--out", "OUT"], 2, &["--obstacles", "got 1000000"]),
    (&["generate", "--obstacles", "0", "--out", "OUT"], 2, &["--obstacles", "must be 1 to 100000, got 0"]),
    // --- ros maps (issue 14 item 5): import-ros refusals, one per distinct check ---
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/duplicate-key.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/duplicate-key.yaml:8:1", "key `resolution` is given twice"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/missing-image.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &[
            "ROOT/tests/data/ros/bad/missing-image.yaml:1:8",
            "field `image`",
            "cannot read the image ROOT/tests/data/ros/bad/missing/depot.png",
            "No such file",
        ],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/empty.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/empty.yaml:1:1", "the file is empty"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/not-a-mapping.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/not-a-mapping.yaml:1:1", "expected mapping"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/missing-free-thresh.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/missing-free-thresh.yaml", "missing field `free_thresh` (map_server requires it)"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/negate-two.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/negate-two.yaml:5:9", "field `negate`", "got `2`"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/origin-two-numbers.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/origin-two-numbers.yaml:4:9", "field `origin`", "expected [x, y, yaw]"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/origin-far.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/origin-far.yaml:4:9", "field `origin`", "within ±1e7 m"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/mode-unknown.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/mode-unknown.yaml:2:7", "field `mode`", "got `binary`"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/image-empty.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/image-empty.yaml:1:8", "field `image`", "is empty"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/resolution-negative.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/resolution-negative.yaml:3:13", "field `resolution`", "must be positive, got -0.05"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/resolution-text.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/resolution-text.yaml:3:13", "field `resolution`", "invalid floating point"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/thresholds-inverted.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/thresholds-inverted.yaml:7:14", "field `free_thresh`", "got 0.7 and 0.65"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/thresh-nan.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/thresh-nan.yaml:7:14", "field `free_thresh`", "not a finite number"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/garbage-line.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/garbage-line.yaml:8:1"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/image-truncated-png.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/truncated.png: PNG image", "unexpected end of file"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/image-huge-png.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/huge.png: PNG image", "100000 × 100000 pixels is more than"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/image-not-an-image.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/duplicate-key.yaml: PGM image", "neither a PGM", "nor a PNG"],
    ),
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/bad/image-directory.yaml",
            "--start",
            "5,5",
            "--goal",
            "6,6",
            "--out",
            "OUT",
        ],
        3,
        &["ROOT/tests/data/ros/bad/image-directory.yaml:1:8", "field `image`", "cannot read the image", "directory"],
    ),
    // Inside the bounds of the turned test map but outside its image: blocked.
    (
        &[
            "import-ros",
            "--yaml",
            "ROOT/tests/data/ros/nav2_testmap.yaml",
            "--start",
            "1.2,3.05",
            "--goal",
            "2.0,3.5",
            "--out",
            "OUT",
        ],
        4,
        &["start pose (1.200, 3.050)", "in collision with obstacle"],
    ),
    // --- ros maps: end ---
    // --package-path NAME=DIR (issue 14, item 4), refused before any file is read.
    (
        &["info", "--robot", "ROOT/robots/point.urdf", "--package-path", "car"],
        2,
        &["--package-path", "is not NAME=DIR"],
    ),
    (
        &["info", "--robot", "ROOT/robots/point.urdf", "--package-path", "=ROOT/tests"],
        2,
        &["--package-path", "'' is not a package name"],
    ),
    (
        &["info", "--robot", "ROOT/robots/point.urdf", "--package-path", "a/b=ROOT/tests"],
        2,
        &["--package-path", "'a/b' is not a package name"],
    ),
    (
        &["info", "--robot", "ROOT/robots/point.urdf", "--package-path", "car="],
        2,
        &["no directory given for package 'car'"],
    ),
    (
        &["info", "--robot", "ROOT/robots/point.urdf", "--package-path", "car=ROOT/no-such-dir"],
        2,
        &["no-such-dir' (package 'car') is not a directory"],
    ),
    (
        &[
            "plan",
            "--map",
            "BAD/ok-map.ron",
            "--robot",
            "ROOT/robots/point.urdf",
            "--package-path",
            "car=ROOT/README.md",
        ],
        2,
        &["README.md' (package 'car') is not a directory"],
    ),
    // A package directory that does not hold the file: every place tried is named.
    (
        &[
            "info",
            "--robot",
            "ROOT/tests/data/real/husky.urdf",
            "--package-path",
            "husky_description=ROOT/tests/data/meshes",
        ],
        3,
        &[
            "link 'top_plate_link' collision mesh 'package://husky_description/meshes/top_plate.stl'",
            "no such file; tried ROOT/tests/data/meshes/meshes/top_plate.stl",
            "--ignore-link top_plate_link",
        ],
    ),
];

fn expand(arg: &str, out: &Path) -> String {
    let root = env!("CARGO_MANIFEST_DIR");
    arg.replace("BAD", &format!("{root}/tests/bad_inputs")).replace("ROOT", root).replace("OUT", &out.to_string_lossy())
}

#[test]
fn every_bad_command_line_gives_its_exit_code_and_message() {
    // Issue 13: the catalogue only grows (80 command lines when the flag ranges were added).
    assert!(ARG_CASES.len() >= 80, "{} ARG_CASES", ARG_CASES.len());
    let out_dir = tmpdir("args");
    let mut failures = Vec::new();
    for (i, (args, code, texts)) in ARG_CASES.iter().enumerate() {
        let out = out_dir.join(format!("case-{i}.json"));
        let argv: Vec<String> = args.iter().map(|a| expand(a, &out)).collect();
        let o = bin().args(&argv).output().expect("the binary runs");
        let err = String::from_utf8_lossy(&o.stderr);
        let name = argv.join(" ");
        if o.status.code() != Some(*code) {
            failures.push(format!("`{name}`: exit {:?}, expected {code}: {err}", o.status.code()));
        }
        if err.contains("panicked") || err.contains("RUST_BACKTRACE") {
            failures.push(format!("`{name}`: panicked: {err}"));
        }
        if let Some(cause) = repeated_cause(&err) {
            failures.push(format!("`{name}`: the cause `{cause}` is printed twice: {err}"));
        }
        for t in texts.iter() {
            let t = expand(t, &out);
            if !err.contains(&t) {
                failures.push(format!("`{name}`: message lacks `{t}`: {err}"));
            }
        }
        if out.exists() {
            failures.push(format!("`{name}`: an output file was written for a refused command"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_file_in_the_catalogue_is_a_case() {
    for entry in std::fs::read_dir(dir()).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name == "ok-map.ron" {
            continue;
        }
        assert!(CASES.iter().any(|c| c.0 == name), "{name} is in tests/bad_inputs but not in CASES");
    }
    assert!(CASES.len() >= 25);
}

#[test]
fn a_50_megabyte_map_is_refused_before_it_is_read() {
    let d = tmpdir("huge");
    let p = d.join("huge.ron");
    {
        use std::io::Write;
        let mut f = std::io::BufWriter::new(std::fs::File::create(&p).unwrap());
        let line = "        Circle(center: (0.0, 0.0), radius: 1.0),\n";
        f.write_all(
            b"(bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-9.0, 0.0), goal: (9.0, 0.0), obstacles: [\n",
        )
        .unwrap();
        for _ in 0..(50 * 1024 * 1024 / line.len()) {
            f.write_all(line.as_bytes()).unwrap();
        }
        f.write_all(b"])\n").unwrap();
    }
    let point = robot_path("point.urdf");
    let o = bin().args(["info", "--map"]).arg(&p).arg("--robot").arg(point).output().unwrap();
    drop(d);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("too large"), "{err}");
}

/// A part of an `error:` line that the line says twice (issue 23 item 7: a missing map said
/// `cannot read: No such file or directory (os error 2): No such file or directory (os error
/// 2)`), or `None`. The line's parts are what lies between `": "` separators; short ones (a
/// line number, a word such as `map`) may repeat by chance and are not counted.
fn repeated_cause(stderr: &str) -> Option<String> {
    for line in stderr.lines().filter(|l| l.starts_with("error:")) {
        let parts: Vec<&str> = line.split(": ").map(str::trim).filter(|p| p.len() >= 16).collect();
        for (i, p) in parts.iter().enumerate() {
            if parts[i + 1..].contains(p) {
                return Some(p.to_string());
            }
        }
    }
    None
}

/// The check above can fail: the message of issue 23 is caught, its fix is not.
#[test]
fn a_cause_printed_twice_is_caught() {
    let twice =
        "error: nope.ron: cannot read: No such file or directory (os error 2): No such file or directory (os error 2)";
    assert_eq!(repeated_cause(twice).as_deref(), Some("No such file or directory (os error 2)"));
    assert_eq!(repeated_cause("error: nope.ron: cannot read: No such file or directory (os error 2)"), None);
}

/// 100,000-deep nesting in every text format a command reads (issue 23 item 1): a URDF of
/// nested elements, a RON map with a nested value, a map_server YAML with a nested list and a
/// JSON path file with nested arrays. Each is refused with a clear error naming the file (exit
/// 3) or loads; none aborts, overflows the stack or says its cause twice.
#[test]
fn a_100000_deep_nesting_is_refused_or_loads_in_every_format() {
    let d = tmpdir("deep");
    let n = 100_000;
    let ok_map = dir().join("ok-map.ron");
    let point = robot_path("point.urdf");
    let urdf = common::write(
        &d,
        "deep.urdf",
        format!(
            "<robot name=\"deep\"><link name=\"base_link\">{}{}</link></robot>",
            "<collision>".repeat(n),
            "</collision>".repeat(n)
        ),
    );
    let ron = common::write(
        &d,
        "deep.ron",
        format!(
            "(bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-9.0, 0.0), goal: (9.0, 0.0), \
             name: {}\"x\"{}, obstacles: [])",
            "[".repeat(n),
            "]".repeat(n)
        ),
    );
    let yaml = common::write(
        &d,
        "deep.yaml",
        format!("image: office.pgm\nresolution: 0.05\norigin: {}0{}\n", "[".repeat(n), "]".repeat(n)),
    );
    let json = common::write(&d, "deep.json", format!("{{\"samples\": {}{}}}", "[".repeat(n), "]".repeat(n)));
    let out = d.join("out.json");
    let out_map = d.join("out.ron");
    let runs: [(&Path, Vec<&std::ffi::OsStr>); 4] = [
        (&urdf, vec!["info".as_ref(), "--robot".as_ref(), urdf.as_os_str()]),
        (&ron, vec!["info".as_ref(), "--map".as_ref(), ron.as_os_str()]),
        (
            &yaml,
            vec![
                "import-ros".as_ref(),
                "--yaml".as_ref(),
                yaml.as_os_str(),
                "--start".as_ref(),
                "1,1".as_ref(),
                "--goal".as_ref(),
                "2,2".as_ref(),
                "--out".as_ref(),
                out_map.as_os_str(),
            ],
        ),
        (
            &json,
            vec![
                "check".as_ref(),
                "--map".as_ref(),
                ok_map.as_os_str(),
                "--robot".as_ref(),
                point.as_os_str(),
                "--path".as_ref(),
                json.as_os_str(),
            ],
        ),
    ];
    let mut failures = Vec::new();
    for (file, args) in runs {
        let o = bin().args(&args).output().expect("the binary runs");
        let err = String::from_utf8_lossy(&o.stderr);
        let name = file.file_name().unwrap().to_string_lossy();
        match o.status.code() {
            Some(0) => {}
            Some(3) if err.contains(&*name) => {}
            code => {
                failures.push(format!("{name}: exit {code:?} (a signal if None), not 0 or 3 naming the file: {err}"))
            }
        }
        if err.contains("overflow") || err.contains("panicked") {
            failures.push(format!("{name}: {err}"));
        }
        if let Some(cause) = repeated_cause(&err) {
            failures.push(format!("{name}: the cause `{cause}` is printed twice: {err}"));
        }
    }
    assert!(!out.exists() && !out_map.exists(), "an output was written for a refused input");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A 200,002-vertex comb, two over `MAX_CONCAVE_VERTICES`, is refused with the obstacle's line
/// and both counts (exit 3), after the map's own checks found it valid. (Until issue 23 the cap
/// was 2,000, and the catalogue's file had 2,002 vertices; such polygons now load.)
#[test]
fn a_concave_polygon_over_the_cap_is_refused_by_name() {
    use slimepath::geometry::Point;
    use slimepath::world::generate::comb;
    use slimepath::world::{Bounds, ObstacleShape, MAX_CONCAVE_VERTICES};
    assert_eq!(MAX_CONCAVE_VERTICES, 200_000, "update this case's counts with the cap");
    let d = tmpdir("over-cap");
    let p = d.join("comb.ron");
    let bounds = Bounds { min: Point::new(-20.0, -20.0), max: Point::new(20.0, 20.0) };
    // Teeth on a 1/2048 m pitch: every coordinate is exact in the file.
    let vertices = comb(50_000, -12.20703125, 12.20703125, 4.0);
    assert_eq!(vertices.len(), MAX_CONCAVE_VERTICES + 2);
    let shapes = [ObstacleShape::Polygon { vertices }];
    let text = slimepath::io::map::to_ron_string(
        "over the cap",
        &bounds,
        Point::new(-19.0, -19.0),
        Point::new(19.0, -19.0),
        (None, None),
        &shapes,
    );
    std::fs::write(&p, text).unwrap();
    let point = robot_path("point.urdf");
    let o =
        bin().args(["plan", "--map"]).arg(&p).arg("--robot").arg(point).args(["--iterations", "2"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).replace(&*p.to_string_lossy(), "FILE");
    assert_eq!(o.status.code(), Some(3), "{err}");
    for needle in ["FILE:", "obstacle 0 (Polygon)", "at most 200000 vertices", "this one has 200002"] {
        assert!(err.contains(needle), "{needle:?} not in {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}
