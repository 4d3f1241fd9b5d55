//! The one planning pipeline (issue 21, item 4): route first, then the forward planner, then
//! the route fallback, in one library function ([`plan_pipeline`]) that says which stage made
//! the plan; `slimepath plan` and `slimepath batch` call it and give the same plan for the same
//! inputs and seed, also when every stage fails. The fallback's provenance is tested on Nav2's
//! turtlebot3 world in `nav2_maps.rs`.

mod common;

use common::{code, json, load, map_path, plan_cli, robot_path, run, s, stderr, TempDir};
use slimepath::maneuver::{plan_pipeline, AnyPlan, PipelineEvent, PlanOutcome, Stage, StageResult};
use slimepath::planner::PlannerConfig;
use slimepath::search::SearchStop;

/// Each stage that ran, with what it gave in a word.
fn stages(outcome: &PlanOutcome) -> Vec<(Stage, &'static str)> {
    let word = |r: &StageResult| match r {
        StageResult::Certified { .. } => "certified",
        StageResult::NotCertified { .. } => "not certified",
        StageResult::LeftToForward => "left to forward",
        StageResult::NoRoute => "no route",
        StageResult::NothingCertified => "nothing certified",
    };
    outcome.provenance.attempts.iter().map(|a| (a.stage, word(&a.result))).collect()
}

/// The length a stage's attempt records, m.
fn attempt_length(outcome: &PlanOutcome, stage: Stage) -> Option<f64> {
    match outcome.provenance.attempt(stage)?.result {
        StageResult::Certified { length } | StageResult::NotCertified { length } => Some(length),
        _ => None,
    }
}

/// `maps/MAP` for `robots/ROBOT` with `seed`, observed: the outcome and the events seen, each
/// as a word (`start STAGE`, `iteration`, `end STAGE`), repeated iterations merged.
fn observed(map: &str, robot: &str, config: PlannerConfig) -> (PlanOutcome, Vec<String>) {
    let (m, r) = load(map, robot);
    let mut events: Vec<String> = Vec::new();
    let mut observe = |e: PipelineEvent<'_>| {
        let word = match e {
            PipelineEvent::Started(stage) => format!("start {}", stage.name()),
            PipelineEvent::Iteration { state, .. } => {
                assert!(state.iteration <= state.max_iterations);
                "iteration".to_string()
            }
            PipelineEvent::Ended(a) => format!("end {}", a.stage.name()),
        };
        if events.last() != Some(&word) {
            events.push(word);
        }
    };
    let outcome = plan_pipeline(&m.world, &r, m.endpoints(), &config, Some(&mut observe)).unwrap();
    (outcome, events)
}

/// A car with both headings fixed: the route-first plan certifies and is the answer; nothing
/// else runs, and the route search behind it is the plan's own.
#[test]
fn a_route_first_plan_says_route_first() {
    let config = PlannerConfig::default().with_seed(3);
    let (outcome, events) = observed("suite/parking-1-car.ron", "ackermann-car.urdf", config);
    assert_eq!(outcome.provenance.stage, Stage::RouteFirst);
    assert_eq!(stages(&outcome), [(Stage::RouteFirst, "certified")]);
    assert_eq!(events, ["start route-first", "end route-first"]);
    let AnyPlan::Maneuvers(plan) = &outcome.plan else { panic!("a route-first plan") };
    assert!(plan.feasible());
    assert_eq!(attempt_length(&outcome, Stage::RouteFirst), Some(plan.length()));
    let search = outcome.route_search().expect("route first searched");
    assert_eq!(search.stop, SearchStop::Found);
    assert_eq!(search, &plan.route_search);
}

/// The point with free headings does not plan route first: the forward planner's certified
/// plan, its iterations seen by the observer, and the same plan bit for bit without one.
#[test]
fn a_forward_plan_says_forward_planner_and_observing_changes_nothing() {
    let config = PlannerConfig::default().with_seed(0);
    let (outcome, events) = observed("u-trap.ron", "point.urdf", config.clone());
    assert_eq!(outcome.provenance.stage, Stage::ForwardPlanner);
    assert_eq!(stages(&outcome), [(Stage::ForwardPlanner, "certified")]);
    assert_eq!(events, ["start forward-planner", "iteration", "end forward-planner"]);
    let AnyPlan::Forward(plan) = &outcome.plan else { panic!("a forward plan") };
    assert!(plan.feasible());
    let (m, r) = load("u-trap.ron", "point.urdf");
    let unobserved = plan_pipeline(&m.world, &r, m.endpoints(), &config, None).unwrap();
    let AnyPlan::Forward(again) = &unobserved.plan else { panic!("a forward plan") };
    assert_eq!(again.nodes, plan.nodes);
    assert_eq!(again.certificate.length.to_bits(), plan.certificate.length.to_bits());
}

/// A walled-off goal: every stage fails. The answer is the forward planner's attempt (the
/// pipeline's rule), after the fallback tried and found nothing; its route search is the
/// forward planner's own, which says the goal is unreachable.
#[test]
fn when_every_stage_fails_the_forward_attempt_is_the_answer() {
    let config = PlannerConfig::default().with_seed(1);
    let (outcome, events) = observed("walled-off.ron", "point.urdf", config);
    assert_eq!(outcome.provenance.stage, Stage::ForwardPlanner);
    assert_eq!(
        stages(&outcome),
        [(Stage::ForwardPlanner, "not certified"), (Stage::RouteFallback, "nothing certified")]
    );
    assert_eq!(
        events,
        ["start forward-planner", "iteration", "end forward-planner", "start route-fallback", "end route-fallback"]
    );
    let AnyPlan::Forward(plan) = &outcome.plan else { panic!("the forward attempt") };
    assert!(!plan.feasible());
    assert_eq!(attempt_length(&outcome, Stage::ForwardPlanner), Some(plan.certificate.length));
    assert_eq!(outcome.route_search().map(|s| s.stop), Some(SearchStop::GoalUnreachable));
}

/// A route-first plan that does not certify, and a forward plan that does not either: the car
/// in a parking lot with a contact tolerance of 0.3 m, more than the route's clearance. The
/// answer is the forward planner's attempt, not the failed route-first plan, and the suite and
/// `batch` say the same: the case where `plan_for` and `plan` used to disagree.
#[test]
fn a_failed_route_first_plan_gives_way_to_the_forward_attempt_everywhere() {
    let (m, car) = load("suite/parking-1-car.ron", "ackermann-car.urdf");
    let mut config = PlannerConfig::default().with_seed(0);
    config.certify.contact_tolerance = 0.3;
    let outcome = plan_pipeline(&m.world, &car, m.endpoints(), &config, None).unwrap();
    // Both headings are fixed, so the fallback does not apply.
    assert_eq!(stages(&outcome), [(Stage::RouteFirst, "not certified"), (Stage::ForwardPlanner, "not certified")]);
    assert_eq!(outcome.provenance.stage, Stage::ForwardPlanner);
    let AnyPlan::Forward(forward) = &outcome.plan else { panic!("the forward attempt, not the route's") };
    let length = forward.certificate.length;
    assert_ne!(attempt_length(&outcome, Stage::RouteFirst), Some(length), "the two attempts differ");
    let route_first = outcome.provenance.attempt(Stage::RouteFirst).and_then(|a| a.route_search.as_ref());
    assert_eq!(outcome.route_search(), route_first);
    // The suite: the forward planner's path, after the route's plan failed.
    let run = slimepath::suite::plan_problem(&m, &car, &config).unwrap();
    assert_eq!(run.planned_by, slimepath::suite::PlannedBy::ForwardRescue);
    assert!(!run.feasible);
    assert_eq!(run.length.to_bits(), length.to_bits());
    // The same search (its time aside).
    let what = |s: Option<&slimepath::search::SearchSummary>| s.map(|s| (s.stop, s.expansions, s.length));
    assert_eq!(what(run.route_search.as_ref()), what(route_first));
    // `batch`'s runs.
    let batch = slimepath::batch::plan_batch(&m, &car, &config, 1, |_| {}).unwrap();
    assert_eq!(batch.runs[0].stage, Stage::ForwardPlanner);
    assert!(!batch.runs[0].feasible);
    assert_eq!(batch.runs[0].length.to_bits(), length.to_bits());
    assert_eq!(batch.stats.certified, 0);
}

/// A forward-only car facing a wall, both headings fixed: route first finds no route, the
/// forward planner certifies nothing (2 s for the whole call is plenty to fail), and the
/// fallback does not apply to fixed headings. The route search reported is route first's.
#[test]
fn no_route_then_a_failed_forward_plan_has_no_fallback_with_fixed_headings() {
    let (m, mut car) = load("reverse/facing-wall-2-car.ron", "ackermann-car.urdf");
    car.capabilities = Default::default();
    let config = PlannerConfig::default().with_seed(0).with_time_limit(Some(std::time::Duration::from_secs(2)));
    let outcome = plan_pipeline(&m.world, &car, m.endpoints(), &config, None).unwrap();
    assert_eq!(stages(&outcome), [(Stage::RouteFirst, "no route"), (Stage::ForwardPlanner, "not certified")]);
    assert_eq!(outcome.provenance.stage, Stage::ForwardPlanner);
    assert!(!outcome.plan.feasible() && matches!(outcome.plan, AnyPlan::Forward(_)));
    let first = outcome.provenance.attempt(Stage::RouteFirst).and_then(|a| a.route_search.as_ref());
    assert!(first.is_some_and(|s| s.length.is_none() && s.stop != SearchStop::Found), "{first:?}");
    assert_eq!(outcome.route_search(), first);
}

/// `plan --seed S` and `batch --per-seed` give the same plan for each seed: the same
/// feasibility, the same stage and the same length to the bit, for a route-first answer, a
/// forward one and a walled-off goal where every stage fails (`plan` then writes, and `batch`
/// reports, the forward planner's attempt, and `plan` exits 5).
#[test]
fn plan_and_batch_give_the_same_plan_for_the_same_seed() {
    let dir = TempDir::new("plan-batch");
    let cases = [
        ("suite/parking-1-car.ron", "ackermann-car.urdf", "route-first", true),
        ("u-trap.ron", "point.urdf", "forward-planner", true),
        ("walled-off.ron", "point.urdf", "forward-planner", false),
    ];
    for (map, robot, stage, feasible) in cases {
        let (map, robot) = (map_path(map), robot_path(robot));
        let o = run(&["batch", "--map", s(&map), "--robot", s(&robot), "--seeds", "2", "--per-seed"]);
        assert_eq!(code(&o), 0, "{}", stderr(&o));
        let batch = json(&o);
        let runs = batch["runs"].as_array().unwrap_or_else(|| panic!("no runs: {batch}"));
        assert_eq!(runs.len(), 2);
        for (seed, r) in runs.iter().enumerate() {
            assert_eq!(r["seed"], seed, "{r}");
            assert_eq!((r["stage"].as_str(), r["feasible"].as_bool()), (Some(stage), Some(feasible)), "{r}");
            let out = dir.path().join(format!("{}-{seed}.json", map.file_stem().unwrap().to_string_lossy()));
            let o = plan_cli(&map, &robot, &["--seed", &seed.to_string(), "--quiet", "--out", s(&out)]);
            assert_eq!(code(&o), if feasible { 0 } else { 5 }, "{}", stderr(&o));
            let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
            assert_eq!(report["feasible"].as_bool(), Some(feasible));
            // The JSON numbers round-trip exactly, so equal lengths are the same plan's.
            let (planned, batched) = (report["length"].as_f64().unwrap(), r["length"].as_f64().unwrap());
            assert_eq!(planned.to_bits(), batched.to_bits(), "{}: plan {planned} m, batch {batched} m", map.display());
            // A route-first plan is written as segments, a forward one as one curve.
            assert_eq!(report.get("segments").is_some(), stage == "route-first", "{}", map.display());
        }
        let certified = runs.iter().filter(|r| r["feasible"] == true).count() as u64;
        assert_eq!(batch["certified"].as_u64(), Some(certified));
    }
}
