//! Issue 13, robustness: flags capped rather than refused, size caps on every file read,
//! output sampling bounded on long paths, safe writes and clear messages. (Refusals with an
//! exit code and a message are in the bad-input catalogue, `tests/bad_inputs.rs`.)

mod common;

use common::{bin, plan_cli, robot_path, root, stderr, tmpdir};
use std::path::Path;
use std::process::{Command, Output};

/// `--threads 3000` used to start 3,000 threads (a minute); it is capped at the cores, saying so,
/// and the path is the same as with one thread.
#[test]
fn threads_beyond_the_cores_are_capped_with_a_note() {
    let d = tmpdir("threads");
    let run = |threads: &str, out: &Path| {
        bin()
            .args(["plan", "--map"])
            .arg(root("maps/paper-scenario-1.ron"))
            .arg("--robot")
            .arg(root("robots/point.urdf"))
            .args(["--seed", "1", "--iterations", "2", "--quiet", "--threads", threads, "--out"])
            .arg(out)
            .output()
            .unwrap()
    };
    let many = run("3000", &d.join("many.json"));
    assert_eq!(many.status.code(), Some(0), "{}", stderr(&many));
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert!(stderr(&many).contains(&format!("--threads 3000 capped at {cores}")), "{}", stderr(&many));
    let one = run("1", &d.join("one.json"));
    assert_eq!(one.status.code(), Some(0), "{}", stderr(&one));
    assert!(!stderr(&one).contains("capped"));
    let nodes = |p: &Path| {
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap();
        v["nodes"].clone()
    };
    assert_eq!(nodes(&d.join("many.json")), nodes(&d.join("one.json")));
}

/// A 12 km path used to be written as 240,000 samples 5 cm apart (a 2,000 km one as an 8 GB
/// JSON); output is capped at 200,000 samples, equally spaced.
#[test]
fn output_samples_are_capped_on_a_long_path() {
    let d = tmpdir("long");
    let map = d.join("long.ron");
    std::fs::write(
        &map,
        "(name: \"long\", bounds: (min: (-6100.0, -100.0), max: (6100.0, 100.0)), start: (-6000.0, 0.0), \
         goal: (6000.0, 0.0), obstacles: [Circle(center: (0.0, 50.0), radius: 10.0)])",
    )
    .unwrap();
    let out = d.join("long.csv");
    let o = bin()
        .args(["plan", "--map"])
        .arg(&map)
        .arg("--robot")
        .arg(root("robots/point.urdf"))
        .args(["--seed", "1", "--quiet", "--time-limit", "2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(matches!(o.status.code(), Some(0 | 5)), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    let s: Vec<f64> = text.lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect();
    assert!(s.len() <= 200_000 && s.len() >= 199_998, "{} samples", s.len());
    let length = *s.last().unwrap();
    assert!(length > 11_999.0, "{length}");
    let spacing = length / (s.len() - 1) as f64;
    assert!(s.windows(2).all(|w| (w[1] - w[0] - spacing).abs() < 1e-6 * spacing));
}

/// An error in the map converted by `import-ros` used to name its `--out` file, which is never
/// written, as the place of the error.
#[test]
fn import_ros_errors_name_the_yaml_not_the_output() {
    let d = tmpdir("import");
    std::fs::copy(root("maps/ros/office.pgm"), d.join("office.pgm")).unwrap();
    let yaml = std::fs::read_to_string(root("maps/ros/office.yaml")).unwrap();
    let yaml = yaml.replace("origin: [-0.5, -0.5, 0.0]", "origin: [9999990.0, 0.0, 0.0]");
    std::fs::write(d.join("edge.yaml"), yaml).unwrap();
    let out = d.join("never-written.ron");
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(d.join("edge.yaml"))
        .args(["--start", "9999991,1", "--goal", "9999992,1", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("edge.yaml: obstacle") && err.contains("not within ±1e7 m"), "{err}");
    assert!(!err.contains("never-written"), "{err}");
    assert!(!out.exists());
}

/// A PGM whose header claims 6,000 × 6,000 pixels is refused from its first bytes, for its pixel
/// count: it used to be read whole and classified (2.4 GB for a 36 MB file) before the map was
/// found too large.
#[test]
fn a_huge_pgm_is_refused_from_its_header() {
    let d = tmpdir("pgm");
    let yaml = std::fs::read_to_string(root("maps/ros/office.yaml")).unwrap();
    std::fs::write(d.join("big.yaml"), yaml.replace("office.pgm", "big.pgm")).unwrap();
    {
        use std::io::Write;
        let mut f = std::fs::File::create(d.join("big.pgm")).unwrap();
        f.write_all(b"P5\n6000 6000\n255\n").unwrap();
        // Sparse and larger than the 64 MiB a PGM may have: only the header may be read.
        f.set_len(100_000_000).unwrap();
    }
    let out = d.join("big.ron");
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(d.join("big.yaml"))
        .args(["--start", "1,1", "--goal", "2,2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(err.contains("big.pgm: PGM image: 6000 × 6000 pixels is more than the 25000000"), "{err}");
    assert!(!out.exists());
}

/// `slimepath plan` of `map` for the point robot, seed 1, three iterations, quiet.
fn plan_to(map: &Path, extra: &[&str]) -> Output {
    let args: Vec<&str> = ["--seed", "1", "--quiet", "--iterations", "3"].iter().chain(extra).copied().collect();
    plan_cli(map, &robot_path("point.urdf"), &args)
}

/// A map path with a newline and `: ` used to break the nav_msgs YAML's comment line, giving a
/// file ROS cannot read with exit 0. Every line is now a comment or one of the document's keys.
#[test]
fn the_nav_path_yaml_survives_odd_file_names() {
    let d = tmpdir("yaml");
    let map = d.join("we\nird: map # x.ron");
    std::fs::copy(root("maps/paper-scenario-1.ron"), &map).unwrap();
    let out = d.join("plan.yaml");
    let o = plan_to(&map, &["--frame-id", "odom_1/base", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    let keys = ["header:", "  frame_id: odom_1/base", "poses:", "  - header: {frame_id: odom_1/base}", "    pose:"];
    for line in text.lines() {
        let ok = line.starts_with("# ")
            || keys.contains(&line)
            || line.starts_with("      position: {x: ")
            || line.starts_with("      orientation: {x: 0.0, y: 0.0, z: ");
        assert!(ok, "not a line of the document: {line:?}");
    }
    assert!(text.contains("we?ird: map # x.ron"), "{text:.300}");
}

/// Bounds of ±1e308 used to give an SVG with `width="NaN"`: it is drawn at 800 px, or the map
/// is refused.
#[test]
fn an_svg_of_huge_bounds_has_no_nan() {
    let d = tmpdir("svg");
    let map = d.join("huge.ron");
    std::fs::write(
        &map,
        "(name: \"huge\", bounds: (min: (-1e308, -1e308), max: (1e308, 1e308)), start: (-5.0, 0.0), \
         goal: (5.0, 0.0), obstacles: [Circle(center: (0.0, 3.0), radius: 1.0)])",
    )
    .unwrap();
    let svg = d.join("huge.svg");
    let o = plan_to(&map, &["--svg", svg.to_str().unwrap()]);
    if o.status.code() == Some(3) {
        assert!(!svg.exists());
    } else {
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text:.400}");
        assert!(text.starts_with(r#"<svg xmlns="http://www.w3.org/2000/svg" width="840" height="930""#), "{text:.200}");
    }
}

/// `--out` naming a FIFO used to be replaced by a regular file (the rename of the atomic write);
/// a device or FIFO is refused, and left as it was.
#[test]
fn a_fifo_given_as_out_is_refused_and_left_alone() {
    let d = tmpdir("fifo");
    let fifo = d.join("plan.json");
    if !Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success()) {
        eprintln!("no mkfifo here: skipped");
        return;
    }
    let o = plan_to(&root("maps/paper-scenario-1.ron"), &["--out", fifo.to_str().unwrap()]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("is a FIFO; slimepath only replaces regular files"), "{err}");
    use std::os::unix::fs::FileTypeExt as _;
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
}
