//! The binary, driven as a user would: every exit code, the JSON contract parsed back, the SVG
//! checked for the path and every obstacle, and a path that is clear at the samples but crosses
//! an obstacle between them.
//!
//! Each test runs the built binary (`CARGO_BIN_EXE_slimepath`) in its own temporary directory
//! and asserts on exit codes, stdout's JSON and stderr's messages: what a script calling
//! slimepath would see. Library behaviour is tested in the library; these tests pin the
//! contract between the command line and its users.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The slimepath binary Cargo built for these tests.
fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_slimepath"))
}

/// `p` relative to the repository (maps, robots, test data).
fn root(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// A fresh temporary directory for one test, named after it and this process.
fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("slimepath-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary with `args` and collects its exit status, stdout and stderr.
fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// `slimepath plan --map MAP --robot ROBOT EXTRA…`.
fn plan(map: &Path, robot: &Path, extra: &[&str]) -> Output {
    bin().arg("plan").arg("--map").arg(map).arg("--robot").arg(robot).args(extra).output().expect("the binary runs")
}

/// `slimepath check --map MAP --robot ROBOT --path PATH`, the default tolerances and padding.
fn check(map: &Path, robot: &Path, path: &Path) -> Output {
    bin()
        .arg("check")
        .arg("--map")
        .arg(map)
        .arg("--robot")
        .arg(robot)
        .arg("--path")
        .arg(path)
        .output()
        .expect("the binary runs")
}

/// The exit code (a test fails if the process died from a signal).
fn code(o: &Output) -> i32 {
    o.status.code().expect("exited normally, not by a signal")
}

/// stderr as text.
fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts the process did not panic: no panic message, no exit code 101.
fn no_panic(o: &Output) {
    let e = stderr(o);
    assert!(!e.contains("panicked") && !e.contains("RUST_BACKTRACE"), "panic: {e}");
    assert_ne!(code(o), 101);
}

/// `eval` reproduces the paper spec's test vectors (f1, f2, κ max and both objective forms) to
/// 5e-7 for both maps and both knot spacings, and certifies both test paths as colliding.
#[test]
fn eval_reproduces_the_paper_spec_test_vectors() {
    let rows = [
        ("paper-scenario-1", "-6,3;0,-2;5,-5", "uniform", [28.855174, 0.074865, 0.086767, 103.720051, 103.720051]),
        ("paper-scenario-1", "-6,3;0,-2;5,-5", "chord", [28.862707, 0.068978, 0.097085, 97.840216, 97.840216]),
        ("paper-scenario-2", "-6,3;0,-2;5,-5", "uniform", [28.855174, 0.213946, 0.086767, 242.801566, 242.801566]),
        ("paper-scenario-1", "-2,8;2,-8;6,6", "uniform", [56.629401, 0.098804, 4.821568, 155.433203, 3977.001401]),
        ("paper-scenario-2", "-2,8;2,-8;6,6", "chord", [56.713027, 0.176915, 5.812927, 233.628118, 5046.554823]),
    ];
    for (map, nodes, knots, expect) in rows {
        let map = root(&format!("maps/{map}.ron"));
        let robot = root("robots/point.urdf");
        let o = run(&[
            "eval",
            "--map",
            map.to_str().unwrap(),
            "--robot",
            robot.to_str().unwrap(),
            "--nodes",
            nodes,
            "--knots",
            knots,
        ]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        for (key, e) in ["f1", "f2", "max_curvature", "form1", "form2"].iter().zip(expect) {
            let got = v[key].as_f64().unwrap();
            assert!((got - e).abs() < 5e-7, "{map:?} {nodes} {knots} {key}: {got} vs {e}");
        }
        // Both test paths cross obstacles (f2 > 0), so neither is collision-free.
        assert_eq!(v["collision_free"], Value::Bool(false));
    }
}

/// `plan` writes a feasible JSON report (samples at most 5 cm apart from start to goal), an SVG
/// with the path and all 25 obstacles, and the convergence history; the same seed writes the
/// same samples as CSV, and `check` certifies both files.
#[test]
fn plan_writes_a_certified_json_csv_and_svg() {
    let d = tmpdir("plan");
    let (json, csv, svg, hist) = (d.join("p.json"), d.join("p.csv"), d.join("p.svg"), d.join("h.svg"));
    let map = root("maps/paper-scenario-1.ron");
    let robot = root("robots/point.urdf");
    let args = |out: &Path| {
        vec![
            "plan".to_string(),
            "--map".into(),
            map.to_str().unwrap().into(),
            "--robot".into(),
            robot.to_str().unwrap().into(),
            "--seed".into(),
            "3".into(),
            "--out".into(),
            out.to_str().unwrap().into(),
            "--svg".into(),
            svg.to_str().unwrap().into(),
            "--history".into(),
            hist.to_str().unwrap().into(),
        ]
    };
    let o = bin().args(args(&json)).output().unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["feasible"], Value::Bool(true));
    assert_eq!(v["collision_free"], Value::Bool(true));
    assert_eq!(v["seed"], Value::from(3));
    assert!(v["max_curvature"].as_f64().unwrap() <= v["curvature_limit"].as_f64().unwrap());
    assert!(v["min_clearance"].as_f64().unwrap() > 0.0);
    let samples = v["samples"].as_array().unwrap();
    let (first, last) = (&samples[0], samples.last().unwrap());
    assert!((first["x"].as_f64().unwrap() + 10.0).abs() < 1e-9 && (first["y"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    assert!((last["x"].as_f64().unwrap() - 10.0).abs() < 1e-9 && (last["y"].as_f64().unwrap() + 10.0).abs() < 1e-9);
    for w in samples.windows(2) {
        let ds = w[1]["s"].as_f64().unwrap() - w[0]["s"].as_f64().unwrap();
        assert!(ds > 0.0 && ds <= 0.05 + 1e-9, "sample spacing {ds}");
    }
    assert!((last["s"].as_f64().unwrap() - v["length"].as_f64().unwrap()).abs() < 1e-6);
    assert_eq!(v["metrics"]["path_found"], Value::Bool(true));
    assert_eq!(v["metrics"]["path_collides"], Value::Bool(false));

    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(pic.contains(r#"id="path""#));
    assert_eq!(pic.matches(r#"class="obstacle""#).count(), 25, "every obstacle is drawn");
    for i in 0..25 {
        assert!(pic.contains(&format!(r#"id="obstacle-{i}""#)));
    }
    assert!(std::fs::read_to_string(&hist).unwrap().contains(r#"class="best""#));

    // The same seed gives the same path, bit for bit; CSV has the contract header.
    let o = bin().args(args(&csv)).output().unwrap();
    assert_eq!(code(&o), 0);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("s,x,y,theta,kappa,dkappa\n"));
    assert_eq!(text.lines().count() - 1, samples.len());
    let second: Vec<f64> = text.lines().nth(10).unwrap().split(',').map(|f| f.parse().unwrap()).collect();
    assert_eq!(second[1], samples[9]["x"].as_f64().unwrap());

    // `check` certifies the plan it wrote, and re-certifies the CSV samples as well.
    for p in [&json, &csv] {
        let o = check(&map, &robot, p);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
    }
}

/// A map with one small circle exactly between two of the 100 samples of the straight path.
fn gap_map(dir: &Path) -> PathBuf {
    let p = dir.join("gap.ron");
    std::fs::write(
        &p,
        "(name: \"gap\", bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-9.9, 0.0), goal: (9.9, 0.0),
          obstacles: [Circle(center: (0.0, 0.0), radius: 0.05)])",
    )
    .unwrap();
    p
}

/// A straight path whose 100 objective samples all miss a 5 cm circle: the paper's collision
/// term sees nothing (f2 = 0), the continuous certification finds the contact, and `check`
/// reports the violation where it is: at the circle's edge, 9.85 m along the path.
#[test]
fn a_path_clear_at_the_samples_but_not_between_them_is_not_certified() {
    let d = tmpdir("gap");
    let map = gap_map(&d);
    let robot = root("robots/point.urdf");
    let (m, r) = (map.to_str().unwrap(), robot.to_str().unwrap());
    let o = run(&["eval", "--map", m, "--robot", r, "--nodes", "-3.3,0;3.3,0"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["f2"].as_f64().unwrap(), 0.0, "the paper's term sees nothing");
    assert_eq!(v["collision_free"], Value::Bool(false), "the continuous check does");
    let path = d.join("nodes.json");
    std::fs::write(&path, r#"{"nodes": [[-3.3, 0.0], [3.3, 0.0]]}"#).unwrap();
    let o = check(&map, &robot, &path);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["feasible"], Value::Bool(false));
    assert_eq!(v["failure"], Value::from("collision"));
    assert!(stderr(&o).contains("obstacle 0 (Circle)"), "{}", stderr(&o));
    // The typed verdicts: violated where the line meets the circle, x = -0.05, 9.85 m from the
    // start at x = -9.9; the bounds and the curvature are proven.
    let collision = &v["verdicts"]["collision"];
    assert_eq!(collision["verdict"], "violated", "{v}");
    assert!((collision["at"]["s"].as_f64().unwrap() - 9.85).abs() < 1e-6, "{collision}");
    assert!(collision["by"].as_f64().unwrap() >= 0.0);
    assert_eq!(v["verdicts"]["bounds"]["verdict"], "proven");
    assert_eq!(v["verdicts"]["curvature"]["verdict"], "proven");
}

/// A missing subcommand, an unknown one, a malformed seed, an unknown method and a negative
/// time limit are usage errors: exit 2, naming the flag.
#[test]
fn usage_errors_exit_2() {
    for args in
        [vec!["plan"], vec!["frobnicate"], vec!["plan", "--map", "m.ron", "--robot", "r.urdf", "--seed", "minus-one"]]
    {
        let o = run(&args);
        no_panic(&o);
        assert_eq!(code(&o), 2, "{args:?}: {}", stderr(&o));
    }
    let map = root("maps/paper-scenario-1.ron");
    let robot = root("robots/point.urdf");
    let (m, r) = (map.to_str().unwrap(), robot.to_str().unwrap());
    for extra in [["--method", "astar"], ["--time-limit", "-1"]] {
        let mut args = vec!["plan", "--map", m, "--robot", r];
        args.extend(extra);
        let o = run(&args);
        no_panic(&o);
        assert_eq!(code(&o), 2, "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(&extra[0][2..]), "the message names the flag: {}", stderr(&o));
    }
}

/// A map with a syntax error exits 3 naming the file and line, a malformed URDF exits 3
/// naming the file, and neither leaves an output behind.
#[test]
fn invalid_files_exit_3_and_write_nothing() {
    let d = tmpdir("invalid");
    let bad_map = d.join("bad.ron");
    std::fs::write(&bad_map, "(\n  name: \"x\",\n  bounds: (min: (0.0, 0.0) max: (1.0, 1.0)),\n)").unwrap();
    let out = d.join("out.json");
    let robot = root("robots/point.urdf");
    let o = plan(&bad_map, &robot, &["--out", out.to_str().unwrap()]);
    no_panic(&o);
    assert_eq!(code(&o), 3, "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.ron:3:"), "names file and line: {}", stderr(&o));
    assert!(!out.exists(), "invalid input writes no output");
    let map = root("maps/paper-scenario-1.ron");
    let bad_robot = root("tests/data/urdf/malformed.urdf");
    let o = plan(&map, &bad_robot, &["--out", out.to_str().unwrap()]);
    no_panic(&o);
    assert_eq!(code(&o), 3, "{}", stderr(&o));
    assert!(stderr(&o).contains("malformed.urdf"));
    assert!(!out.exists());
}

/// A start 0.8 m inside a circle exits 4 and says which end, against which obstacle and by how
/// much.
#[test]
fn start_in_collision_exits_4_and_says_against_what() {
    let d = tmpdir("endpoint");
    let map = d.join("blocked.ron");
    std::fs::write(
        &map,
        "(bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)), start: (-5.0, 0.0), goal: (5.0, 0.0),
          obstacles: [Rectangle(center: (8.0, 8.0), size: (1.0, 1.0), angle: 0.0), Circle(center: (-5.2, 0.0), radius: 1.0)])",
    )
    .unwrap();
    let robot = root("robots/point.urdf");
    let o = plan(&map, &robot, &[]);
    no_panic(&o);
    assert_eq!(code(&o), 4, "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("start") && e.contains("obstacle 1 (Circle)") && e.contains("0.800 m"), "{e}");
}

/// An unreachable goal exits 5 with "no feasible path", and the best attempt is still written,
/// marked infeasible.
#[test]
fn a_walled_off_goal_exits_5_with_the_best_attempt_written() {
    let d = tmpdir("walled");
    let out = d.join("best.json");
    let map = root("maps/walled-off.ron");
    let robot = root("robots/point.urdf");
    let o = plan(&map, &robot, &["--seed", "1", "--out", out.to_str().unwrap()]);
    no_panic(&o);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    assert!(stderr(&o).contains("no feasible path"), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["feasible"], Value::Bool(false));
    assert_eq!(v["collision_free"], Value::Bool(false));
}

/// The empty ±1e7 m map the limits allow, with start and goal 25,456 km apart (issue 23 item
/// 2): no path between them can be certified within the certifier's step budget, so `plan`
/// refuses it before any planning (it used to run for more than 300 s and grow without bound),
/// exits 5 with the reason, and writes no attempt.
#[test]
fn an_empty_map_too_vast_to_certify_is_refused_with_exit_5_and_the_reason() {
    let d = tmpdir("vast");
    let map = d.join("vast.ron");
    std::fs::write(
        &map,
        "(name: \"empty 1e7\", bounds: (min: (-1e7, -1e7), max: (1e7, 1e7)), \
         start: (-0.9e7, -0.9e7), goal: (0.9e7, 0.9e7), obstacles: [])",
    )
    .unwrap();
    let out = d.join("plan.json");
    let o = plan(&map, &root("robots/point.urdf"), &["--seed", "1", "--out", out.to_str().unwrap()]);
    no_panic(&o);
    let e = stderr(&o);
    assert_eq!(code(&o), 5, "{e}");
    assert!(e.contains("no feasible path within the budget"), "{e}");
    assert!(e.contains("25455844 m apart") && e.contains("budget of 2000000"), "{e}");
    assert!(!out.exists(), "nothing was planned, so no attempt is written");
}

/// An output in a missing directory is refused before any planning starts.
#[test]
fn an_unwritable_output_is_an_error_before_planning() {
    let map = root("maps/paper-scenario-1.ron");
    let robot = root("robots/point.urdf");
    let missing = std::env::temp_dir().join("slimepath-no-such-dir-xyz/plan.json");
    let o = plan(&map, &robot, &["--out", missing.to_str().unwrap()]);
    no_panic(&o);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    assert!(!stderr(&o).contains("method"), "no planning was started: {}", stderr(&o));
}

/// A map that does not exist exits 3, naming the file and the operating system's reason once
/// (the message quotes its cause; printing the chain as well said it twice).
#[test]
fn a_missing_map_names_the_file_and_its_cause_once() {
    let robot = root("robots/point.urdf");
    let o = plan(Path::new("no-such-map.ron"), &robot, &[]);
    no_panic(&o);
    assert_eq!(code(&o), 3, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("no-such-map.ron: cannot read"), "{err}");
    assert_eq!(err.matches("os error 2").count(), 1, "{err}");
}

/// Path files that are not a path for this map (empty, one point, NaN, ending away from the
/// map's start) exit 3, naming the file and what is wrong.
#[test]
fn bad_paths_given_to_check_exit_3() {
    let d = tmpdir("check");
    let map = root("maps/paper-scenario-1.ron");
    let robot = root("robots/point.urdf");
    let cases = [
        ("empty.csv", "s,x,y,theta,kappa\n", Some("at least 2 points")),
        ("one.csv", "x,y\n-10,10\n", Some("at least 2 points")),
        ("nan.json", r#"{"nodes": [[0.0, 1.0], [NaN, 2.0]]}"#, None),
        ("away.csv", "x,y\n-9,10\n10,-10\n", Some("from the map's start")),
    ];
    for (name, text, needle) in cases {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        let o = check(&map, &robot, &p);
        no_panic(&o);
        assert_eq!(code(&o), 3, "{name}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(e.contains(name), "{name}: names the file: {e}");
        if let Some(needle) = needle {
            assert!(e.contains(needle), "{name}: {e}");
        }
    }
}

/// A plan interrupted by SIGINT or SIGKILL leaves the previous output file as it was.
#[test]
fn interrupting_plan_never_leaves_a_truncated_output() {
    let d = tmpdir("interrupt");
    let map = root("maps/paper-scenario-1.ron");
    let robot = root("robots/point.urdf");
    for signal in ["-INT", "-KILL"] {
        let out = d.join("plan.json");
        std::fs::write(&out, "{\"previous\": true}\n").unwrap();
        let mut child = bin()
            .args(["plan", "--map", map.to_str().unwrap(), "--robot", robot.to_str().unwrap(), "--method", "paper"])
            .args(["--iterations", "100000000", "--out", out.to_str().unwrap(), "-q"])
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(300));
        let status = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
        assert!(status.success());
        let exit = child.wait().unwrap();
        assert!(!exit.success(), "{signal}: the run was interrupted");
        // The old file is intact: output is only ever replaced whole, by rename.
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "{\"previous\": true}\n", "{signal}");
    }
}

/// The same seed gives bit-identical nodes, samples, evaluation counts and route search on one
/// thread and on two, for a rectangle robot and for the car with both headings fixed.
#[test]
fn the_same_seed_gives_the_same_path_whatever_the_thread_count() {
    let d = tmpdir("threads");
    let map = root("maps/warehouse.ron");
    // The rectangle (population search and refinements on rayon), and the car with both
    // headings fixed (the Hybrid-A* route on its own thread beside them).
    let cases: [(&str, &[&str]); 2] = [
        ("robots/rect-diffdrive.urdf", &[]),
        ("robots/ackermann-car.urdf", &["--start", "2,1,0", "--goal", "20,13.8,0"]),
    ];
    for (robot, extra) in cases {
        let robot = root(robot);
        let mut outputs = Vec::new();
        for threads in ["1", "2"] {
            let out = d.join(format!("t{threads}.json"));
            let mut args = vec!["--seed", "4", "--threads", threads, "--out", out.to_str().unwrap(), "-q"];
            args.extend_from_slice(extra);
            let o = plan(&map, &robot, &args);
            no_panic(&o);
            let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
            outputs.push((
                v["nodes"].clone(),
                v["samples"].clone(),
                v["evaluations"].clone(),
                // The route search's summary, all but its wall time.
                (v["route_search"]["stop"].clone(), v["route_search"]["expansions"].clone()),
            ));
        }
        assert_eq!(outputs[0], outputs[1], "{robot:?}: bit-identical nodes, samples and evaluation counts");
    }
}

/// `generate` writes the library generator's map for the seed; `bound` is exact on 100 polygons
/// and says `"exact": false` (and "NOT a lower bound") on 10,000; 0 polygons is a usage error
/// that writes nothing.
#[test]
fn generate_writes_a_map_that_loads_and_bound_says_when_it_is_not_exact() {
    let d = tmpdir("generate");
    let small = d.join("g100.ron");
    let out = run(&["generate", "--obstacles", "100", "--seed", "3", "--out", small.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let map = slimepath::io::map::load_map(&small).unwrap();
    assert_eq!(map.world.obstacles().len(), 100);
    // The same seed gives the same map as the library generator, number for number.
    let (_, start, goal, shapes) = slimepath::world::generate::generate_polygon_map(100, 3);
    assert_eq!((map.start, map.goal), (start, goal));
    assert!(map.world.obstacles().iter().zip(&shapes).all(|(o, s)| &o.shape == s));
    let out = run(&["bound", "--map", small.to_str().unwrap(), "--radius", "0.2"]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["exact"], true);

    let large = d.join("g10k.ron");
    assert!(run(&["generate", "--obstacles", "10000", "--out", large.to_str().unwrap()]).status.success());
    let out = run(&["bound", "--map", large.to_str().unwrap(), "--radius", "0.2"]);
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["exact"], false);
    assert!(json["length"].as_f64().unwrap() > 277.0);
    assert!(String::from_utf8_lossy(&out.stderr).contains("NOT a lower bound"));

    let out = run(&["generate", "--obstacles", "0", "--out", d.join("none.ron").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--obstacles"));
    assert!(!d.join("none.ron").exists());
}

/// The nav_msgs/Path YAML (in `--frame-id`, headings as unit quaternions) and the GeoJSON carry
/// the JSON's samples; `check` rebuilds the JSON's curve to the same length; an extension that
/// names no format is a usage error, and `--format` overrides the extension.
#[test]
fn plan_writes_nav_path_yaml_and_geojson_with_the_same_samples_as_the_json() {
    let d = tmpdir("formats");
    let (map, robot) = (root("maps/u-trap.ron"), root("robots/disc-agv.urdf"));
    let json = d.join("plan.json");
    assert!(plan(&map, &robot, &["--seed", "2", "--out", json.to_str().unwrap()]).status.success());
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let samples = report["samples"].as_array().unwrap();
    // `check` reads the nodes back bit for bit (serde_json's float_roundtrip), so it rebuilds
    // exactly the planned curve and certifies the same length.
    let checked = check(&map, &robot, &json);
    assert!(checked.status.success());
    let checked: serde_json::Value = serde_json::from_slice(&checked.stdout).unwrap();
    assert_eq!(checked["length"], report["length"]);

    // nav_msgs/Path: one pose per sample, floats with a decimal point, unit quaternions whose
    // yaw is the sample's heading.
    let yaml = d.join("plan.yaml");
    let out = plan(&map, &robot, &["--seed", "2", "--out", yaml.to_str().unwrap(), "--frame-id", "odom"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&yaml).unwrap();
    assert!(text.starts_with("# slimepath") && text.contains("feasible true"));
    assert!(text.contains("header:\n  frame_id: odom\nposes:\n"));
    let field = |line: &str, key: &str| -> f64 {
        let rest = &line[line.find(&format!("{key}: ")).unwrap() + key.len() + 2..];
        let v = &rest[..rest.find([',', '}']).unwrap()];
        assert!(v.contains('.') || v.contains('e'), "{key} = {v} has no decimal point");
        v.parse().unwrap()
    };
    let positions: Vec<&str> = text.lines().filter(|l| l.trim_start().starts_with("position:")).collect();
    let orientations: Vec<&str> = text.lines().filter(|l| l.trim_start().starts_with("orientation:")).collect();
    assert_eq!(positions.len(), samples.len());
    assert_eq!(orientations.len(), samples.len());
    for ((p, o), s) in positions.iter().zip(&orientations).zip(samples) {
        assert_eq!(field(p, "x"), s["x"].as_f64().unwrap());
        assert_eq!(field(p, "y"), s["y"].as_f64().unwrap());
        let (z, w) = (field(o, "z"), field(o, "w"));
        assert!((z * z + w * w - 1.0).abs() < 1e-12);
        let yaw = 2.0 * z.atan2(w);
        let theta = s["theta"].as_f64().unwrap();
        assert!((yaw - theta).sin().abs() < 1e-9 && (yaw - theta).cos() > 0.0, "yaw {yaw} vs theta {theta}");
    }

    let geo = d.join("plan.geojson");
    assert!(plan(&map, &robot, &["--seed", "2", "--out", geo.to_str().unwrap()]).status.success());
    let g: serde_json::Value = serde_json::from_slice(&std::fs::read(&geo).unwrap()).unwrap();
    assert_eq!(g["type"], "Feature");
    assert_eq!(g["geometry"]["type"], "LineString");
    let coords = g["geometry"]["coordinates"].as_array().unwrap();
    assert_eq!(coords.len(), samples.len());
    assert_eq!(coords[0][0], samples[0]["x"]);
    assert_eq!(g["properties"]["feasible"], report["feasible"]);
    assert_eq!(g["properties"]["length_m"], report["length"]);

    // An extension that names no format is a usage error before any planning.
    let txt = d.join("plan.txt");
    let out = plan(&map, &robot, &["--out", txt.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--format"));
    assert!(!txt.exists());
    // --format overrides the extension.
    assert!(plan(&map, &robot, &["--seed", "2", "--out", txt.to_str().unwrap(), "--format", "csv"]).status.success());
    assert!(std::fs::read_to_string(&txt).unwrap().starts_with("s,x,y,theta,kappa,dkappa\n"));
}

/// `import-ros` turns the office map_server map into a map with the image's bounds that plans;
/// unknown cells block unless `--unknown-free`; a start in a wall exits 4 and a missing image
/// exits 3 naming it, both writing nothing.
#[test]
fn import_ros_turns_a_map_server_map_into_a_plannable_map() {
    let d = tmpdir("import-ros");
    let yaml = root("maps/ros/office.yaml");
    let ron = d.join("office.ron");
    let args = |out: &Path, start: &str| {
        run(&[
            "import-ros",
            "--yaml",
            yaml.to_str().unwrap(),
            "--start",
            start,
            "--goal",
            "16.5,12.5",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    let out = args(&ron, "1.5,4.5");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let map = slimepath::io::map::load_map(&ron).unwrap();
    // 200 × 140 cells at 0.1 m from origin (-0.5, -0.5).
    let b = map.world.bounds();
    assert_eq!((b.min.x, b.min.y, b.max.x, b.max.y), (-0.5, -0.5, 19.5, 13.5));
    // Unknown cells block by default: the closed storeroom's inside (around (16.5, 4.6)) is an
    // obstacle; with --unknown-free it is not. (Off its exact centre: the world splits parts
    // larger than 2 m along a grid, and a point on a seam touches both halves at depth 0.)
    let blocked = |m: &slimepath::io::map::Map| {
        let (depth, _) = m.world.penetration(
            &slimepath::robot::Footprint::point(),
            &slimepath::geometry::Pose::new(slimepath::geometry::Point::new(16.5, 4.6), 0.0),
        );
        depth > 0.0
    };
    assert!(blocked(&map));
    let free = d.join("office-unknown-free.ron");
    assert!(run(&[
        "import-ros",
        "--yaml",
        yaml.to_str().unwrap(),
        "--start",
        "1.5,4.5",
        "--goal",
        "16.5,12.5",
        "--unknown-free",
        "--out",
        free.to_str().unwrap()
    ])
    .status
    .success());
    assert!(!blocked(&slimepath::io::map::load_map(&free).unwrap()));
    // It plans and certifies like any map.
    let plan_json = d.join("plan.json");
    let out = plan(&ron, &root("robots/disc-agv.urdf"), &["--seed", "1", "--out", plan_json.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));

    // A start inside a wall is refused before anything is written (exit 4).
    let bad = d.join("bad.ron");
    let out = args(&bad, "6.5,3.0"); // the room divider at x in [6.4, 6.6] (image x 6.9–7.1)
    assert_eq!(out.status.code(), Some(4), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(!bad.exists());
    // A YAML naming a missing image: exit 3, naming the image file.
    let broken = d.join("broken.yaml");
    std::fs::write(&broken, "image: nowhere.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").unwrap();
    let out = run(&[
        "import-ros",
        "--yaml",
        broken.to_str().unwrap(),
        "--start",
        "1,1",
        "--goal",
        "2,2",
        "--out",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("nowhere.pgm"));
    assert!(!bad.exists());
}

/// `--padding 0.2` certifies the grown footprint; certified again for the real one, the path's
/// clearance is 0.2 m more; a padding that does not fit at the start exits 4, a negative one 2.
#[test]
fn padding_keeps_the_real_footprint_that_far_from_obstacles() {
    let d = tmpdir("padding");
    let (map, robot) = (root("maps/warehouse.ron"), root("robots/rect-diffdrive.urdf"));
    let out = d.join("padded.json");
    let o = plan(&map, &robot, &["--seed", "1", "--padding", "0.2", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(report["padding"], 0.2);
    assert_eq!(report["feasible"], true);
    // Certified again for the real footprint (`--padding 0`: by default `check` uses the padding
    // the file records), the clearance is at least the padding more. Both are proven lower
    // bounds within 1 % of the true clearance.
    let c = bin()
        .args(["check", "--map", map.to_str().unwrap(), "--robot", robot.to_str().unwrap(), "--padding", "0"])
        .arg("--path")
        .arg(&out)
        .output()
        .unwrap();
    assert!(c.status.success());
    let real: serde_json::Value = serde_json::from_slice(&c.stdout).unwrap();
    let padded_clearance = report["min_clearance"].as_f64().unwrap();
    let real_clearance = real["min_clearance"].as_f64().unwrap();
    assert!(real_clearance >= (padded_clearance + 0.2) * 0.99, "{real_clearance} vs {padded_clearance} + 0.2");
    // `check --padding` certifies the padded footprint, as `plan` did.
    let c = bin()
        .args(["check", "--map", map.to_str().unwrap(), "--robot", robot.to_str().unwrap(), "--padding", "0.2"])
        .arg("--path")
        .arg(&out)
        .output()
        .unwrap();
    let again: serde_json::Value = serde_json::from_slice(&c.stdout).unwrap();
    assert_eq!(again["min_clearance"], report["min_clearance"]);
    // A padding that cannot fit at the start is an endpoint error that says so; a negative one
    // is a usage error.
    let o = plan(&map, &robot, &["--padding", "0.8"]);
    assert_eq!(o.status.code(), Some(4));
    assert!(String::from_utf8_lossy(&o.stderr).contains("padded by 0.8 m"));
    let o = plan(&map, &robot, &["--padding", "-0.1"]);
    assert_eq!(o.status.code(), Some(2));
}

/// `--profile` draws curvature against ±κ_max and clearance along the path, one point per
/// output sample, none over the limit, and no sampled clearance below the proven minimum.
#[test]
fn profile_svg_plots_curvature_against_the_limit_and_clearance_along_the_path() {
    let d = tmpdir("profile");
    let (map, robot) = (root("maps/u-trap.ron"), root("robots/ackermann-car.urdf"));
    let (json, svg) = (d.join("plan.json"), d.join("profile.svg"));
    let o = plan(&map, &robot, &["--seed", "1", "--out", json.to_str().unwrap(), "--profile", svg.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    let n = report["samples"].as_array().unwrap().len();
    let points = |class: &str| -> usize {
        let line = text.lines().find(|l| l.contains(&format!("class=\"{class}\""))).unwrap();
        line.split("points=\"").nth(1).unwrap().split('"').next().unwrap().split(' ').count()
    };
    assert_eq!(points("kappa"), n);
    assert_eq!(points("clearance"), n);
    assert_eq!(text.matches("class=\"limit\"").count(), 2, "±κ_max");
    // A certified path has no sample over the limit, and its smallest sampled clearance is at
    // least the certified minimum over the continuous curve.
    assert_eq!(report["feasible"], true);
    assert!(!text.contains("class=\"over\""));
    let label = text.split("min ").nth(1).unwrap();
    let sampled_min: f64 = label.split(' ').next().unwrap().parse().unwrap();
    assert!(sampled_min + 5e-4 >= report["min_clearance"].as_f64().unwrap());
}

/// `--start` and `--goal` replace the map's endpoints and headings; a start in a rack exits 4
/// saying it came from the command line; a malformed one is a usage error naming the flag.
#[test]
#[allow(clippy::approx_constant)] // 1.5708 is the heading given on the command line, not π/2
fn start_and_goal_on_the_command_line_replace_the_maps() {
    let d = tmpdir("endpoints");
    let (map, robot) = (root("maps/warehouse.ron"), root("robots/ackermann-car.urdf"));
    let json = d.join("plan.json");
    let o = plan(
        &map,
        &robot,
        &["--seed", "1", "--start", "2,1,1.5708", "--goal", "20,13.8,0", "--out", json.to_str().unwrap()],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let samples = report["samples"].as_array().unwrap();
    let (first, last) = (&samples[0], samples.last().unwrap());
    assert_eq!((first["x"].as_f64().unwrap(), first["y"].as_f64().unwrap()), (2.0, 1.0));
    assert!((first["theta"].as_f64().unwrap() - 1.5708).abs() < 1e-9, "the given start heading");
    assert!(last["theta"].as_f64().unwrap().abs() < 1e-9, "the given goal heading");
    // In a rack: exit 4, saying the endpoint came from the command line.
    let o = plan(&map, &robot, &["--start", "9,2.6"]);
    assert_eq!(o.status.code(), Some(4));
    assert!(String::from_utf8_lossy(&o.stderr).contains("with --start/--goal"));
    // Not a pose: a usage error.
    let o = plan(&map, &robot, &["--goal", "9,a"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--goal"));
}

/// `batch` over 5 seeds reports a success rate that matches its certified count and ordered
/// quantiles, none shorter than the exact shortest path.
#[test]
fn batch_reports_success_rate_and_ordered_quantiles() {
    let out = run(&[
        "batch",
        "--map",
        root("maps/paper-scenario-2.ron").to_str().unwrap(),
        "--robot",
        root("robots/point.urdf").to_str().unwrap(),
        "--seeds",
        "5",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let d: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["seeds"], 5);
    let certified = d["certified"].as_u64().unwrap();
    assert_eq!(d["success_rate"].as_f64().unwrap(), certified as f64 / 5.0);
    let q: Vec<f64> = ["best_length", "q1_length", "median_length", "q3_length", "worst_length"]
        .iter()
        .map(|k| d[*k].as_f64().unwrap_or_else(|| panic!("{k}: {d}")))
        .collect();
    assert!(q.windows(2).all(|w| w[0] <= w[1]), "{q:?}");
    // Paper scenario 2's exact shortest path is 29.695 m: nothing certified can be shorter.
    assert!(q[0] >= 29.695);
    assert!(d["median_time_s"].as_f64().unwrap() <= d["max_time_s"].as_f64().unwrap());
}

/// `--max-sharpness` outside 1e-9..1e9 1/m² is a usage error naming the flag; inside it replaces
/// the robot's limit (said on stderr), and `info` / `export-nav2` print the shipped car's limit
/// and where it came from.
#[test]
fn max_sharpness_is_range_checked_overrides_the_robot_and_info_prints_it() {
    let map = root("tests/bad_inputs/ok-map.ron");
    let car = root("robots/ackermann-car.urdf");
    for bad in ["-1", "0", "inf"] {
        let o = plan(&map, &car, &["--seed", "1", "--max-sharpness", bad]);
        no_panic(&o);
        assert_eq!(code(&o), 2, "{bad}: {}", stderr(&o));
        assert!(stderr(&o).contains("--max-sharpness") && stderr(&o).contains("1e-9 to 1e9 1/m²"), "{}", stderr(&o));
    }
    let dir = tmpdir("max-sharpness");
    let point = root("robots/point.urdf");
    let out = dir.join("plan.json");
    let o = plan(&map, &point, &["--seed", "1", "--max-sharpness", "0.25", "--out", out.to_str().unwrap()]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("max sharpness: 0.250 1/m² (set by override)"), "{}", stderr(&o));
    // Without a limit the summary line is what it always was.
    let o = plan(&map, &point, &["--seed", "1", "--out", out.to_str().unwrap()]);
    assert!(!stderr(&o).contains("sharpness"), "{}", stderr(&o));

    let info = run(&["info", "--robot", car.to_str().unwrap()]);
    assert_eq!(code(&info), 0, "{}", stderr(&info));
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(text.contains("\n  max sharpness: 0.607 1/m² (from <planner> in the URDF)\n"), "{text}");
    // κ_max is still the Ackermann one: the <planner> element only adds the sharpness.
    assert!(text.contains("κ_max 0.607 /m (R_min 1.647 m) from Ackermann steering"), "{text}");
    let nav2 = run(&["export-nav2", "--robot", car.to_str().unwrap()]);
    let yaml = String::from_utf8_lossy(&nav2.stdout);
    assert!(yaml.contains("\n# max_sharpness: 0.607 1/m² (slimepath only"), "{yaml}");
    // Every line is a comment or a key Nav2 reads: no extra key.
    for line in yaml.lines().filter(|l| !l.starts_with('#')) {
        assert!(
            ["footprint:", "robot_radius:", "minimum_turning_radius:"].iter().any(|k| line.starts_with(k)),
            "{line}"
        );
    }
}
