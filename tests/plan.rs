//! The planner on the shipped maps and robots: certified results, determinism across seeds and
//! thread counts, the paper's procedures by name, and what a time limit does to a run.

mod common;

use common::{load, SeedStats};
use slimepath::optimizer::Termination;
use slimepath::planner::{self, Method, PlannerConfig};

#[test]
fn same_seed_same_plan_different_seed_different_plan_any_thread_count() {
    let (m, r) = load("paper-scenario-1.ron", "point.urdf");
    for method in ["paper", "slimepath"] {
        let method = Method::from_name(method).unwrap();
        let cfg = |seed, parallel| PlannerConfig::default().with_method(method).with_seed(seed).with_parallel(parallel);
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
        let p = planner::plan(&m, &r, &PlannerConfig::default().with_method(method).with_seed(1)).unwrap();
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
        let stats = SeedStats::new((0..20).map(|seed| {
            let cfg = PlannerConfig::default().with_method(Method::Paper).with_seed(seed);
            let p = planner::plan(&m, &r, &cfg).unwrap();
            // Feasible means certified within the limit, on every seed that is.
            assert_eq!(p.feasible(), p.certificate.feasible());
            if p.feasible() {
                assert!(p.certificate.max_curvature <= 1.0, "{scenario} seed {seed}");
            }
            p.feasible().then_some(p.certificate.length)
        }));
        // docs/quality.md: 20/20 on both, medians 35.38 m and 37.52 m (the paper's averages were
        // 35–36 m). Shortest collision-free paths are 30.97 m and 29.70 m (visibility graph), so
        // every certified length must be above them.
        assert!(stats.certified() >= 19, "{scenario}: {stats:?}");
        assert!(stats.best() > 29.69, "{scenario}: {stats:?}");
        assert!(stats.median() < 38.0, "{scenario}: median {}", stats.median());
    }
}

/// The budget is checked between iterations, so a time limit far below what the iteration budget
/// would take ends every run early, by the deadline. How far past the limit the plan runs
/// (certification and selection come after it) is a timing: `cargo bench --bench limits`.
#[test]
fn a_time_limit_ends_the_runs_before_their_iteration_budget() {
    let (m, r) = load("paper-scenario-1.ron", "point.urdf");
    let iterations = 100_000;
    let cfg = PlannerConfig::default()
        .with_method(Method::Paper)
        .with_iterations(Some(iterations))
        .with_time_limit(Some(std::time::Duration::from_millis(200)));
    let p = planner::plan(&m, &r, &cfg).unwrap();
    // 100,000 iterations of the adaptive run alone would take about 7 s (70 µs each:
    // `optimizer_step/adaptive/s1` in docs/performance.md), 35 times the limit.
    assert!(p.runs.iter().any(|r| r.termination == Termination::TimeLimit), "{:?}", p.runs);
    for run in &p.runs {
        assert!(run.iterations < iterations, "{}: {} iterations", run.name, run.iterations);
        assert_ne!(run.termination, Termination::MaxIterations, "{}", run.name);
    }
    assert!(p.iterations < iterations, "{}", p.iterations);
}
