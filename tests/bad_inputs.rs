//! The bad-input catalogue: every file in `tests/bad_inputs/` is a case with the exit code and
//! error text it must give. No case may panic (exit 101) or print a backtrace, and none may
//! write an output file.

use std::path::{Path, PathBuf};
use std::process::Command;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs")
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
    ("robot-mesh-only.urdf", 3, &["FILE", "link 'base_link'", "unsupported geometry", "package 'demo_car'"]),
    ("robot-steering-no-limit.urdf", 3, &["FILE:12:3", "joint 'steering_joint'", "no <limit>"]),
    ("robot-steering-zero-limit.urdf", 3, &["FILE:17:5", "joint 'steering_joint'", "zero steering limit"]),
    ("robot-steering-limit-too-large.urdf", 3, &["FILE:17:5", "joint 'steering_joint'", "π/2"]),
    ("robot-negative-curvature.urdf", 3, &["FILE:8:5", "planner/max_curvature", "-0.5"]),
    ("robot-nan-curvature.urdf", 3, &["FILE:8:5", "planner/max_curvature", "not a number"]),
    ("robot-car.urdf.xacro", 3, &["FILE", "xacro", "expanded first"]),
    // Paths: `check --map tests/bad_inputs/ok-map.ron --robot robots/point.urdf --path CASE`.
    ("path-empty.csv", 3, &["FILE", "at least 2 points, got 0"]),
    ("path-one-point.csv", 3, &["FILE", "at least 2 points, got 1"]),
    ("path-nan.json", 3, &["FILE:1:26"]),
    ("path-wrong-start.csv", 3, &["FILE", "start", "1.118 m from the map's start"]),
    // The exact world model (issue 13): a concave polygon over the decomposition's cap, and a
    // convex part whose edge is too short for f64 to give its normal (never silently skipped).
    (
        "map-concave-polygon-too-many-vertices.ron",
        3,
        &["FILE:7:", "obstacle 0 (Polygon)", "at most 2000 vertices", "this one has 2002"],
    ),
    ("map-polygon-edge-too-short.ron", 3, &["FILE:8:", "obstacle 1 (Polygon)", "edge too short"]),
];

fn run_case(file: &str, out: &Path) -> std::process::Output {
    let case = dir().join(file);
    let ok_map = dir().join("ok-map.ron");
    let point = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/point.urdf");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_slimepath"));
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
    let out_dir = std::env::temp_dir().join(format!("slimepath-bad-{}", std::process::id()));
    std::fs::create_dir_all(&out_dir).unwrap();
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
    // `generate` refuses what the map loader would refuse (issue 13): more polygons than a
    // 16 MiB map file holds, and none at all.
    (&["generate", "--obstacles", "100001", "--out", "OUT"], 2, &["--obstacles", "must be 1 to 100000", "16 MiB"]),
    (&["generate", "--obstacles", "1000000", "--out", "OUT"], 2, &["--obstacles", "got 1000000"]),
    (&["generate", "--obstacles", "0", "--out", "OUT"], 2, &["--obstacles", "must be 1 to 100000, got 0"]),
];

fn expand(arg: &str, out: &Path) -> String {
    let root = env!("CARGO_MANIFEST_DIR");
    arg.replace("BAD", &format!("{root}/tests/bad_inputs")).replace("ROOT", root).replace("OUT", &out.to_string_lossy())
}

#[test]
fn every_bad_command_line_gives_its_exit_code_and_message() {
    let out_dir = std::env::temp_dir().join(format!("slimepath-bad-args-{}", std::process::id()));
    std::fs::create_dir_all(&out_dir).unwrap();
    let mut failures = Vec::new();
    for (i, (args, code, texts)) in ARG_CASES.iter().enumerate() {
        let out = out_dir.join(format!("case-{i}.json"));
        let argv: Vec<String> = args.iter().map(|a| expand(a, &out)).collect();
        let o = Command::new(env!("CARGO_BIN_EXE_slimepath")).args(&argv).output().expect("the binary runs");
        let err = String::from_utf8_lossy(&o.stderr);
        let name = argv.join(" ");
        if o.status.code() != Some(*code) {
            failures.push(format!("`{name}`: exit {:?}, expected {code}: {err}", o.status.code()));
        }
        if err.contains("panicked") || err.contains("RUST_BACKTRACE") {
            failures.push(format!("`{name}`: panicked: {err}"));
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
    let _ = std::fs::remove_dir_all(&out_dir);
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
    let p = std::env::temp_dir().join(format!("slimepath-huge-{}.ron", std::process::id()));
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
    let point = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/point.urdf");
    let o = Command::new(env!("CARGO_BIN_EXE_slimepath"))
        .args(["info", "--map"])
        .arg(&p)
        .arg("--robot")
        .arg(point)
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&p);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("too large"), "{err}");
}
