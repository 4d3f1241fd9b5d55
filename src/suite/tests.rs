//! The suite's tests: the shipped manifests load and their maps are what `generate` writes,
//! bad manifests are refused naming the field, and the tables count, rank and compare as
//! documented.

use super::*;
use crate::planner;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn shipped() -> Suite {
    load_suite(&root().join("maps/suite/suite.ron")).expect("the shipped manifest loads")
}

fn shipped_reverse() -> Suite {
    load_suite(&root().join("maps/reverse/suite.ron")).expect("the shipped manifest loads")
}

#[test]
fn the_shipped_suite_is_what_generate_writes() {
    let suite = shipped();
    assert!(suite.problems.len() >= 30, "{} problems", suite.problems.len());
    assert!(suite.problems.iter().all(|p| !p.capabilities.any()), "the forward suite plans forward");
    matches_generate(&suite, "maps/suite");
}

#[test]
fn the_shipped_reverse_suite_is_what_generate_writes() {
    let suite = shipped_reverse();
    assert!(suite.problems.len() >= 15, "{} problems", suite.problems.len());
    matches_generate(&suite, "maps/reverse");
}

/// Every map of `suite` is what `generate` writes for its entry, and `DIR/generate.sh` runs
/// exactly the manifest's entries, in its order.
fn matches_generate(suite: &Suite, dir: &str) {
    for p in &suite.problems {
        let file = std::fs::read_to_string(&p.map).unwrap_or_else(|e| panic!("{}: {e}", p.map.display()));
        assert!(
            file == map_text(&p.spec).unwrap(),
            "{} is not what `generate {}` writes",
            p.name,
            generate_flags(&p.spec)
        );
    }
    let script = std::fs::read_to_string(root().join(dir).join("generate.sh")).unwrap();
    let lines: Vec<&str> = script.lines().filter(|l| l.starts_with("\"$BIN\" generate")).collect();
    let expected: Vec<String> = suite
        .problems
        .iter()
        .map(|p| {
            let file = p.map.file_name().unwrap().to_string_lossy();
            format!("\"$BIN\" generate {} --out {dir}/{file}", generate_flags(&p.spec))
        })
        .collect();
    assert_eq!(lines, expected);
}

#[test]
fn the_shipped_suite_covers_every_kind_and_robot_with_fixed_headings() {
    let suite = shipped();
    let mut kinds = std::collections::HashSet::new();
    let mut robots = std::collections::HashSet::new();
    let mut free_goals = 0;
    for p in &suite.problems {
        let m = map::load_map(&p.map).unwrap();
        let robot = urdf::load_robot(&p.robot).unwrap();
        // The robot fits at both ends, or `plan` would refuse the problem (exit 4).
        planner::check_endpoints(&m.world, &robot, &m.endpoints()).unwrap_or_else(|e| panic!("{}: {e}", p.name));
        assert!(m.start_heading.is_some(), "{}", p.name);
        assert_eq!(m.goal_heading.is_none(), p.spec.free_goal_heading, "{}", p.name);
        free_goals += usize::from(p.spec.free_goal_heading);
        kinds.insert(p.spec.kind);
        robots.insert(p.robot.file_name().unwrap().to_string_lossy().into_owned());
        assert!(p.name.starts_with(&format!("{}-{}-", p.spec.kind, p.spec.seed)), "{}", p.name);
    }
    // Every kind but polygons and the maneuver kinds (maps/reverse/).
    let forward = MapKind::ALL.iter().filter(|&&k| k != MapKind::Polygons && !k.needs_maneuvers()).count();
    assert_eq!(kinds.len(), forward, "{kinds:?}");
    assert!(!kinds.contains(&MapKind::Polygons) && !kinds.iter().any(|k| k.needs_maneuvers()));
    let want = ["ackermann-car.urdf", "large-car.urdf", "forklift.urdf", "rect-diffdrive.urdf"];
    assert_eq!(robots, want.iter().map(|s| s.to_string()).collect(), "{robots:?}");
    assert!(free_goals >= 1 && free_goals * 4 < suite.problems.len(), "{free_goals}");
}

#[test]
fn the_shipped_reverse_suite_covers_every_maneuver_kind_and_robot() {
    let suite = shipped_reverse();
    let mut kinds = std::collections::HashSet::new();
    let mut robots = std::collections::HashSet::new();
    for p in &suite.problems {
        let m = map::load_map(&p.map).unwrap();
        let robot = urdf::load_robot(&p.robot).unwrap();
        planner::check_endpoints(&m.world, &robot, &m.endpoints()).unwrap_or_else(|e| panic!("{}: {e}", p.name));
        assert!(m.start_heading.is_some() && m.goal_heading.is_some(), "{}", p.name);
        assert!(p.spec.kind.needs_maneuvers(), "{}", p.name);
        kinds.insert(p.spec.kind);
        let file = p.robot.file_name().unwrap().to_string_lossy().into_owned();
        // The cars and the forklift reverse; the differential drive turns on the spot.
        let rect = file == "rect-diffdrive.urdf";
        let want = Capabilities { reverse: !rect, rotate_in_place: rect };
        assert_eq!(p.capabilities, want, "{}", p.name);
        // The URDFs allow neither: the manifest does.
        assert!(!robot.capabilities.any(), "{file}");
        assert!(load_problem_robot(p, &urdf::UrdfOptions::default()).unwrap().capabilities == want);
        robots.insert(file);
        assert!(p.name.starts_with(&format!("{}-{}-", p.spec.kind, p.spec.seed)), "{}", p.name);
    }
    assert_eq!(kinds, MapKind::MANEUVER.into_iter().collect(), "{kinds:?}");
    let want = ["ackermann-car.urdf", "large-car.urdf", "forklift.urdf", "rect-diffdrive.urdf"];
    assert_eq!(robots, want.iter().map(|s| s.to_string()).collect(), "{robots:?}");
}

fn tmp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("slimepath-suite-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn bad_manifests_are_refused_with_the_problem_named() {
    let entry = |name: &str, generate: &str| {
        format!("(name: \"{name}\", map: \"m.ron\", robot: \"r.urdf\", generate: ({generate}))")
    };
    let manifest = |problems: &[String]| format!("(name: \"t\", problems: [{}])", problems.join(", "));
    let ok = entry("a", "kind: \"track\", seed: 1");
    let s = load_suite(&tmp("ok.ron", &manifest(std::slice::from_ref(&ok)))).unwrap();
    assert_eq!(s.problems[0].spec, MapSpec::new(MapKind::Track, 1));
    assert_eq!(s.problems[0].map, s.path.parent().unwrap().join("m.ron"));
    assert!(s.reference.is_none());
    let cases: [(&str, String, &str); 5] = [
        ("dup.ron", manifest(&[ok.clone(), ok.clone()]), "problem 1 (\"a\"): names must be unique"),
        ("kind.ron", manifest(&[entry("b", "kind: \"maze\", seed: 1")]), "unknown kind 'maze'"),
        (
            "lane.ron",
            manifest(&[entry("c", "kind: \"racks\", seed: 1, lane: Some(0.0)")]),
            "--lane: 0 m is out of range",
        ),
        (
            "count.ron",
            manifest(&[entry("d", "kind: \"clutter\", seed: 1, obstacles: Some(0)")]),
            "--obstacles: must be 1",
        ),
        ("field.ron", "(name: \"t\", problems: [], extra: 1)".into(), "extra"),
    ];
    for (file, text, needle) in cases {
        let e = load_suite(&tmp(file, &text)).unwrap_err();
        assert!(e.to_string().contains(needle), "{file}: {e}");
    }
    assert!(matches!(load_suite(Path::new("/nonexistent/suite.ron")), Err(Error::Read { .. })));
}

#[test]
fn manifest_capabilities_default_to_forward_only() {
    let entry = |name: &str, extra: &str| {
        format!("(name: \"{name}\", map: \"m.ron\", robot: \"r.urdf\", generate: (kind: \"u-turn\", seed: 1){extra})")
    };
    let text = format!(
        "(name: \"t\", problems: [{}, {}, {}])",
        entry("a", ""),
        entry("b", ", reverse: true"),
        entry("c", ", rotate_in_place: true, reverse: false")
    );
    let s = load_suite(&tmp("caps.ron", &text)).unwrap();
    let caps: Vec<Capabilities> = s.problems.iter().map(|p| p.capabilities).collect();
    assert_eq!(
        caps,
        [
            Capabilities::default(),
            Capabilities { reverse: true, rotate_in_place: false },
            Capabilities { reverse: false, rotate_in_place: true },
        ]
    );
    assert_eq!(s.problems[0].spec, MapSpec::new(MapKind::UTurn, 1));
    let bad = format!("(name: \"t\", problems: [{}])", entry("d", ", reverse: 1"));
    let e = load_suite(&tmp("caps-bad.ron", &bad)).unwrap_err();
    assert!(matches!(e, Error::Syntax { .. }), "{e}");
    let bad = format!("(name: \"t\", problems: [{}])", entry("d", ", reversing: true"));
    assert!(load_suite(&tmp("caps-typo.ron", &bad)).unwrap_err().to_string().contains("reversing"));
}

#[test]
fn a_maneuver_table_adds_the_forward_only_reference_cusps_and_planner() {
    let maneuver = |seed, feasible, cusps, spins, planned_by| Run {
        cusps,
        spins,
        planned_by,
        reverse_length: if cusps > 0 { 2.0 } else { 0.0 },
        ..run(seed, feasible, 20.0 + seed as Real, 0.3, SearchStop::Found)
    };
    let a = ProblemReport {
        name: "u-turn-1-car".into(),
        kind: MapKind::UTurn,
        robot: "ackermann-car".into(),
        capabilities: Capabilities { reverse: true, rotate_in_place: false },
        runs: vec![
            maneuver(0, true, 2, 0, PlannedBy::Maneuvers),
            maneuver(1, true, 4, 0, PlannedBy::Maneuvers),
            maneuver(2, false, 3, 0, PlannedBy::Maneuvers),
        ],
    };
    let b = ProblemReport {
        name: "dead-end-1-rect".into(),
        kind: MapKind::DeadEnd,
        robot: "rect-diffdrive".into(),
        capabilities: Capabilities { reverse: false, rotate_in_place: true },
        runs: vec![maneuver(0, false, 0, 0, PlannedBy::NoRoute), maneuver(1, true, 0, 1, PlannedBy::Maneuvers)],
    };
    assert_eq!((a.median_maneuvers(), b.median_maneuvers()), (Some((4, 0)), Some((0, 1))));
    assert_eq!((a.planned_by(), b.planned_by()), ("maneuvers".to_string(), "no route 1, maneuvers 1".to_string()));
    let reference = load_reference(&tmp(
        "ref-rs.csv",
        "problem,solved,runs,median_length_m,dubins_solved,dubins_runs\nu-turn-1-car,3,3,22.0,0,3\n",
    ))
    .unwrap();
    assert_eq!(reference["u-turn-1-car"].forward_only, Some((0, 3)));
    let report = SuiteReport { name: "t".into(), seeds: 3, problems: vec![a, b] };
    let table = report.to_markdown(Some(&reference));
    let rows: Vec<&str> = table.lines().collect();
    assert!(rows[0]
        .contains("| vs reference | forward-only reference solved | cusps, spins | planned by | median time (s) |"));
    assert_eq!(rows[1], "|---|---|---|---|---|---|---|---|---|---|---|---|");
    assert_eq!(
        rows[2],
        "| u-turn-1-car | ackermann-car | 2/3 | 21.00 | 22.00, 3/3 | -4.5 % | 0/3 | 4, 0 | maneuvers | 0.30 | 0.30 | found, 120 expansions, route 30.00 m, 0.15 s |"
    );
    assert_eq!(
        rows[3],
        "| dead-end-1-rect | rect-diffdrive | 1/2 | 21.00 | – | – | – | 0, 1 | no route 1, maneuvers 1 | 0.30 | 0.30 | found, 120 expansions, route 30.00 m, 0.15 s |"
    );
    // One of the two optional columns alone is refused.
    let e = load_reference(&tmp("ref-half.csv", "problem,solved,runs,median_length_m,dubins_solved\n")).unwrap_err();
    assert!(e.to_string().contains("no column 'dubins_runs'"), "{e}");
}

fn run(seed: u64, feasible: bool, length: Real, time_s: Real, stop: SearchStop) -> Run {
    let route_search =
        Some(SearchSummary { stop, expansions: 120, length: Some(30.0), cusps: 0, time_s: time_s / 2.0 });
    Run {
        seed,
        feasible,
        length,
        time_s,
        route_search,
        planned_by: PlannedBy::Forward,
        cusps: 0,
        spins: 0,
        reverse_length: 0.0,
    }
}

#[test]
fn the_table_gives_counts_medians_and_the_reference() {
    let a = ProblemReport {
        name: "track-1-car".into(),
        kind: MapKind::Track,
        robot: "ackermann-car".into(),
        capabilities: Capabilities::default(),
        runs: vec![
            run(0, true, 31.0, 0.4, SearchStop::Found),
            run(1, false, 29.0, 0.9, SearchStop::Found),
            run(2, true, 30.0, 0.2, SearchStop::Found),
        ],
    };
    let b = ProblemReport {
        name: "racks-1-rect".into(),
        kind: MapKind::Racks,
        robot: "rect-diffdrive".into(),
        capabilities: Capabilities::default(),
        runs: vec![run(0, false, 40.0, 2.5, SearchStop::TimeLimit), run(1, false, 41.0, 3.0, SearchStop::Exhausted)],
    };
    // The median of an even count is the upper middle value; lengths only of certified runs.
    assert_eq!(
        (a.certified(), a.median_length(), a.median_time(), a.max_time()),
        (2, Some(31.0), Some(0.4), Some(0.9))
    );
    assert_eq!((b.certified(), b.median_length()), (0, None));
    assert_eq!(a.route_summary(), "found, 120 expansions, route 30.00 m, 0.20 s");
    assert_eq!(b.route_summary(), "time-limit / exhausted, 120 expansions, route 30.00 m, 1.50 s");
    let report = SuiteReport { name: "t".into(), seeds: 3, problems: vec![a, b] };
    let reference = load_reference(&tmp(
        "ref.csv",
        "problem,solved,runs,median_length_m,best_length_m\ntrack-1-car,3,3,32.0,31.5\nracks-1-rect,0,3,,\n",
    ))
    .unwrap();
    let table = report.to_markdown(Some(&reference));
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(
        rows[2],
        "| track-1-car | ackermann-car | 2/3 | 31.00 | 32.00, 3/3 | -3.1 % | 0.40 | 0.90 | found, 120 expansions, route 30.00 m, 0.20 s |"
    );
    assert_eq!(
        rows[3],
        "| racks-1-rect | rect-diffdrive | 0/2 | – | none, 0/3 | – | 3.00 | 3.00 | time-limit / exhausted, 120 expansions, route 30.00 m, 1.50 s |"
    );
    assert_eq!(
        rows[5],
        "1 of 2 problems certified in at least one of 3 seeds; median plan time 3.00 s; median length at most the reference's on 1 of 1 compared"
    );
    assert!(!report.to_markdown(None).contains("reference's on"));
}

#[test]
fn a_car_facing_a_wall_backs_off_and_cannot_go_forward() {
    // facing-wall-2-car: the car's nose is 0.45 lanes (1.35 m) from a wall, closer than its
    // 1.65 m turning radius.
    let suite = shipped_reverse();
    let p = suite.problems.iter().find(|p| p.name == "facing-wall-2-car").expect("in the suite");
    let m = map::load_map(&p.map).unwrap();
    let robot = load_problem_robot(p, &urdf::UrdfOptions::default()).unwrap();
    let config = PlannerConfig { seed: 0, ..Default::default() };
    let run = plan_problem(&m, &robot, &config).unwrap();
    assert_eq!(run.planned_by, PlannedBy::Maneuvers);
    assert!(run.feasible && run.cusps >= 1 && run.reverse_length > 0.1, "{run:?}");
    assert_eq!(run.spins, 0, "a car does not turn on the spot");
    assert!(run.length >= run.reverse_length && run.route_search.as_ref().is_some_and(|s| s.cusps >= 1));
    // The same car, forward only: it plans route first (its headings are fixed), the forward
    // search finds no route, and the forward planner it falls back on certifies nothing either
    // (a 2 s budget for both is plenty to fail).
    let forward = crate::robot::Robot { capabilities: Capabilities::default(), ..robot };
    let limited = PlannerConfig { time_limit: Some(std::time::Duration::from_secs(2)), ..config };
    let run = plan_problem(&m, &forward, &limited).unwrap();
    assert_eq!(run.planned_by, PlannedBy::NoRoute);
    assert!(run.route_search.as_ref().is_some_and(|s| s.length.is_none()), "{run:?}");
    assert!(!run.feasible && run.cusps == 0, "{run:?}");
}

#[test]
fn a_bad_reference_is_refused_with_the_line() {
    let e = load_reference(&tmp("bad.csv", "problem,solved,runs,median_length_m\nx,3,3,long\n")).unwrap_err();
    assert!(e.to_string().contains(":2:1") && e.to_string().contains("'long' is not a length"), "{e}");
    let e = load_reference(&tmp("cols.csv", "problem,solved\n")).unwrap_err();
    assert!(e.to_string().contains("no column 'runs'"), "{e}");
}
