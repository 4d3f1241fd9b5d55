//! `slimepath generate --kind` and `slimepath batch --suite` from the command line: exit codes,
//! the flag named in each refusal, determinism, and the suite table.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_slimepath")).args(args).output().expect("the binary runs")
}

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("slimepath-suite-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn generate_refuses_bad_kinds_and_values_naming_the_flag() {
    let d = tmpdir("refuse");
    let out = d.join("m.ron");
    let out = out.to_str().unwrap();
    let cases: [(&[&str], &str); 7] = [
        (&["--kind", "maze"], "--kind: unknown kind 'maze': expected one of polygons, parking"),
        (&["--kind", "racks", "--lane", "0"], "--lane: 0 m is out of range"),
        (&["--kind", "racks", "--lane", "-3"], "--lane: -3 m is out of range"),
        (
            &["--kind", "parking", "--obstacles", "5"],
            "--obstacles: applies to --kind polygons and clutter, not to parking",
        ),
        (&["--kind", "clutter", "--obstacles", "0"], "--obstacles: must be 1 to 10000 for --kind clutter, got 0"),
        (&["--lane", "3"], "--lane: applies to the heading-constrained kinds"),
        (&["--free-goal-heading"], "--free-goal-heading: --kind polygons has free headings already"),
    ];
    for (args, needle) in cases {
        let mut argv = vec!["generate"];
        argv.extend_from_slice(args);
        argv.extend_from_slice(&["--out", out]);
        let o = run(&argv);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
        assert!(!Path::new(out).exists(), "{args:?} wrote a file");
    }
}

#[test]
fn generate_kinds_are_deterministic_and_load_with_their_headings() {
    let d = tmpdir("kinds");
    for kind in [
        "parking",
        "racks",
        "clutter",
        "blocks",
        "corridor",
        "track",
        "dead-end",
        "parallel-parking",
        "perpendicular-parking",
        "u-turn",
        "facing-wall",
    ] {
        let (a, b, c) =
            (d.join(format!("{kind}-a.ron")), d.join(format!("{kind}-b.ron")), d.join(format!("{kind}-c.ron")));
        for (path, seed) in [(&a, "4"), (&b, "4"), (&c, "5")] {
            let o = run(&["generate", "--kind", kind, "--seed", seed, "--out", path.to_str().unwrap()]);
            assert!(o.status.success(), "{kind}: {}", stderr(&o));
        }
        let (ta, tb, tc) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap(), std::fs::read(&c).unwrap());
        assert_eq!(ta, tb, "{kind}: same seed, different file");
        assert_ne!(ta, tc, "{kind}: seeds 4 and 5 gave the same file");
        let m = slimepath::io::map::load_map(&a).unwrap();
        assert!(m.start_heading.is_some() && m.goal_heading.is_some(), "{kind}");
        let text = String::from_utf8(ta).unwrap();
        assert!(text.starts_with(&format!("// Written by `slimepath generate --kind {kind} --seed 4`.\n")), "{text}");
    }
    let free = d.join("free.ron");
    let o =
        run(&["generate", "--kind", "track", "--lane", "1.7", "--free-goal-heading", "--out", free.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(slimepath::io::map::load_map(&free).unwrap().goal_heading, None);
}

#[test]
fn batch_plans_a_suite_and_prints_its_table() {
    let d = tmpdir("batch");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = d.join("p.ron");
    let o = run(&["generate", "--kind", "parking", "--seed", "1", "--lane", "2.6", "--out", map.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let robot = root.join("robots/rect-diffdrive.urdf");
    let manifest = d.join("suite.ron");
    std::fs::write(
        &manifest,
        format!(
            "(name: \"one\", reference: Some(\"ref.csv\"), problems: [(name: \"parking-1-rect\", map: \"p.ron\", robot: {:?}, \
             generate: (kind: \"parking\", seed: 1, lane: Some(2.6)))])",
            robot.to_str().unwrap()
        ),
    )
    .unwrap();
    std::fs::write(d.join("ref.csv"), "problem,solved,runs,median_length_m\nparking-1-rect,3,3,8.28\n").unwrap();
    let o = run(&["batch", "--suite", manifest.to_str().unwrap(), "--seeds", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let table = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[0].starts_with("| problem | robot | certified | median length (m) | reference median (m), solved |"));
    let row: Vec<&str> = lines[2].split(" | ").collect();
    assert_eq!(&row[..2], ["| parking-1-rect", "rect-diffdrive"], "{table}");
    assert!(row[2] == "0/1" || row[2] == "1/1", "{table}");
    assert_eq!(row[4], "8.28, 3/3", "{table}");
    assert!(row[8].contains("expansions"), "the route search ran: {table}");
    assert!(lines[4].contains("of 1 problems certified in at least one of 1 seeds"), "{table}");

    // --suite replaces --map/--robot; the default method only.
    let m = map.to_str().unwrap();
    let r = robot.to_str().unwrap();
    let s = manifest.to_str().unwrap();
    for (args, needle) in [
        (vec!["batch", "--suite", s, "--map", m], "--map"),
        (vec!["batch", "--robot", r], "--map"),
        (vec!["batch", "--suite", s, "--method", "paper"], "--method"),
        (vec!["batch", "--suite", s, "--seeds", "0"], "--seeds"),
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
    }
    let o = run(&["batch", "--suite", d.join("missing.ron").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
}

#[test]
fn batch_plans_a_reversing_problem_with_the_maneuver_planner() {
    // u-turn-1-rect: a closed corridor 1.95 m wide, narrower than twice the diff drive's 1 m
    // turning radius; the goal is 3.87 m behind the start, facing the other way. Turning on
    // the spot is the way round, and the manifest allows it.
    let d = tmpdir("batch-rsuite");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let map = root.join("maps/reverse/u-turn-1-rect.ron");
    let robot = root.join("robots/rect-diffdrive.urdf");
    let manifest = d.join("suite.ron");
    let entry = |caps: &str| {
        format!(
            "(name: \"one\", problems: [(name: \"u-turn-1-rect\", map: {:?}, robot: {:?}, \
             generate: (kind: \"u-turn\", seed: 1, lane: Some(1.95)){caps})])",
            map.to_str().unwrap(),
            robot.to_str().unwrap()
        )
    };
    std::fs::write(&manifest, entry(", rotate_in_place: true")).unwrap();
    let o = run(&["batch", "--suite", manifest.to_str().unwrap(), "--seeds", "1"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let table = String::from_utf8(o.stdout).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[0].contains("| forward-only reference solved | cusps, spins | planned by |"), "{table}");
    let row: Vec<&str> = lines[2].split(" | ").collect();
    // certified, forward-only reference (none given), median cusps and spins, planner.
    assert_eq!((row[2], row[6], row[8]), ("1/1", "–", "maneuvers"), "{table}");
    let (cusps, spins) = row[7].split_once(", ").unwrap();
    assert_eq!(cusps, "0", "it never reverses: {table}");
    assert!(spins.parse::<usize>().unwrap() >= 1, "{table}");
    assert!(lines[4].starts_with("1 of 1 problems certified"), "{table}");
}
