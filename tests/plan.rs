//! The planner on the shipped maps and robots: certified results, determinism across seeds and
//! thread counts, and the paper's procedures by name.

use slimepath::io::{map, urdf};
use slimepath::planner::{self, Method, PlannerConfig};
use std::path::Path;

fn load(map_name: &str, robot: &str) -> (map::Map, slimepath::robot::Robot) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    (
        map::load_map(&root.join("maps").join(map_name)).unwrap(),
        urdf::load_robot(&root.join("robots").join(robot)).unwrap(),
    )
}

#[test]
fn same_seed_same_plan_different_seed_different_plan_any_thread_count() {
    let (m, r) = load("paper-scenario-1.ron", "point.urdf");
    for method in ["paper", "slimepath"] {
        let method = Method::from_name(method).unwrap();
        let cfg = |seed, parallel| PlannerConfig { method, seed, parallel, ..Default::default() };
        let a = planner::plan(&m, &r, &cfg(7, false)).unwrap();
        let b = planner::plan(&m, &r, &cfg(7, false)).unwrap();
        let c = planner::plan(&m, &r, &cfg(7, true)).unwrap();
        let d = planner::plan(&m, &r, &cfg(8, false)).unwrap();
        let bits = |p: &planner::Plan| p.nodes.iter().flat_map(|n| [n.x.to_bits(), n.y.to_bits()]).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b), "{method:?}: same seed, same nodes bit for bit");
        assert_eq!(bits(&a), bits(&c), "{method:?}: parallel evaluation changes nothing");
        assert_eq!(a.evaluations, c.evaluations);
        // Another seed explores differently (slimepath may still converge to the same answer,
        // from its deterministic geometric seed, so compare the search itself).
        let trace = |p: &planner::Plan| {
            p.history.iter().flat_map(|(_, h)| h.records.iter().map(|r| r.mean.to_bits())).collect::<Vec<_>>()
        };
        assert_ne!(trace(&a), trace(&d), "{method:?}: another seed explores differently");
        assert_eq!(trace(&a), trace(&c));
    }
}

#[test]
fn every_paper_procedure_runs_by_name_and_reports_honestly() {
    let (m, r) = load("paper-scenario-2.ron", "point.urdf");
    for name in Method::NAMES {
        let method = Method::from_name(name).unwrap();
        assert_eq!(method.name(), *name);
        let p = planner::plan(&m, &r, &PlannerConfig { method, seed: 1, ..Default::default() }).unwrap();
        // A plan is feasible exactly when its continuous certificate says so.
        let c = &p.certificate;
        assert_eq!(p.feasible(), c.collision_free() && c.in_bounds() && c.max_curvature_bound <= 1.0 + 1e-9, "{name}");
        assert!(!p.runs.is_empty() && p.evaluations > 0 && p.iterations > 0, "{name}");
        assert_eq!(p.evaluations, p.runs.iter().map(|r| r.evaluations).sum::<usize>());
    }
    assert!(Method::from_name("lrsma-m0").is_err());
    assert!(Method::from_name("dijkstra").is_err());
}

#[test]
fn the_paper_full_method_is_certified_on_both_scenarios_over_20_seeds() {
    for scenario in ["paper-scenario-1.ron", "paper-scenario-2.ron"] {
        let (m, r) = load(scenario, "point.urdf");
        let mut lengths = Vec::new();
        for seed in 0..20 {
            let cfg = PlannerConfig { method: Method::Paper, seed, ..Default::default() };
            let p = planner::plan(&m, &r, &cfg).unwrap();
            assert!(p.feasible(), "{scenario} seed {seed}: {:?}", p.certificate);
            assert!(p.certificate.max_curvature <= 1.0);
            lengths.push(p.certificate.length);
        }
        lengths.sort_by(f64::total_cmp);
        // Shortest collision-free paths are 30.97 m and 29.70 m (visibility graph), so every
        // certified length must be above them; the paper's average was 35–36 m.
        assert!(lengths[0] > 29.69, "{scenario}: {lengths:?}");
        assert!(lengths[10] < 38.0, "{scenario}: median {}", lengths[10]);
    }
}

#[test]
fn the_time_limit_is_honoured() {
    let (m, r) = load("paper-scenario-1.ron", "point.urdf");
    let cfg = PlannerConfig {
        method: Method::Paper,
        iterations: Some(100_000),
        time_limit: Some(std::time::Duration::from_millis(200)),
        ..Default::default()
    };
    let p = planner::plan(&m, &r, &cfg).unwrap();
    // The budget is checked between iterations; certification and selection come after it.
    assert!(p.planning_time.as_secs_f64() < 0.2 * 1.5 + 0.05, "{:?}", p.planning_time);
    assert!(p.runs.iter().any(|r| r.termination == slimepath::optimizer::Termination::TimeLimit));
}
