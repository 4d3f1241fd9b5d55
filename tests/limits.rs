//! Budgets on a large map: on the generated 10,000-obstacle map (`slimepath generate --obstacles
//! 10000`), the 0.6 × 0.4 m rectangle's crossing is certified without a budget, and a time limit
//! far below what that takes stops the work early and still reports the result honestly.
//!
//! How long a plan runs past its budget is a timing, so it is measured by a benchmark, not
//! asserted here (a shared CI machine makes any such bound either loose or flaky):
//! `cargo bench --bench limits` prints the overrun before timing each case.

mod common;

use slimepath::certify::{certify, CertifyConfig};
use slimepath::planner::{plan_in, PlannerConfig};
use std::time::Duration;

#[test]
fn the_time_limit_cuts_the_10000_obstacle_crossing_short_and_the_verdict_stays_honest() {
    let (world, endpoints) = common::generated(10_000);
    let robot = common::load_robot("rect-diffdrive.urdf");

    // Without a budget. 200 m square, 10,000 random polygons: too many tangent circles for the
    // exact seed, so the seed is a corridor path, refined window by window with node insertion
    // where the curvature limit breaks (287.13 m in docs/quality.md; it takes about 2.2 s on the
    // 2-core CI machine, five times the budget below).
    let full = plan_in(&world, &robot, endpoints, &PlannerConfig::default().with_seed(0)).unwrap();
    assert!(full.feasible(), "{:?}", full.certificate);
    let direct = (endpoints.goal - endpoints.start).length();
    let length = full.certificate.length;
    assert!(length >= direct && length <= 1.05 * direct, "{length} m against the {direct} m diagonal");

    // With 400 ms and an iteration budget that cannot bind: the deadline is what stops it, so
    // fewer objective evaluations are done than without it (a slower machine only does fewer).
    let config = PlannerConfig::default()
        .with_seed(0)
        .with_time_limit(Some(Duration::from_millis(400)))
        .with_iterations(Some(1_000_000));
    let cut = plan_in(&world, &robot, endpoints, &config).unwrap();
    assert!(
        cut.evaluations < full.evaluations,
        "{} evaluations with the limit, {} without",
        cut.evaluations,
        full.evaluations
    );
    assert!(cut.iterations < 1_000_000);
    // A plan cut short is still a plan, and its verdict is what the certifier says about its
    // curve, re-certified here from scratch.
    let again = certify(&cut.curve, &world, &robot, &CertifyConfig::default());
    assert_eq!(cut.feasible(), again.feasible(), "{:?} vs {again:?}", cut.certificate);
}

/// The certifier's step budget bounds the distance between start and goal (issue 23 item 2):
/// every sweep step moves at most `search_radius` (2 m), so 2,000,000 steps cover at most
/// 4,000 km. Just inside that the task is planned; just past it the planner refuses it up front
/// with `OverBudget`, naming the distance and the cap, rather than certifying path after path
/// that each stop unproven.
#[test]
fn the_step_budget_caps_the_distance_between_start_and_goal() {
    use slimepath::cost::Endpoints;
    use slimepath::geometry::{curve::EndHeadings, Point};
    use slimepath::planner::check_budget;
    let config = CertifyConfig::default();
    let cap = config.max_steps as f64 * config.search_radius;
    assert_eq!(cap, 4.0e6);
    let ends = |d: f64| Endpoints {
        start: Point::new(-0.5 * d, 0.0),
        goal: Point::new(0.5 * d, 0.0),
        headings: EndHeadings::default(),
    };
    assert!(check_budget(&ends(0.999 * cap), &config).is_ok());
    let err = check_budget(&ends(1.001 * cap), &config).unwrap_err();
    assert!(matches!(err, slimepath::Error::OverBudget { .. }), "{err}");
    assert!(err.to_string().contains("4004000 m apart"), "{err}");
    // A smaller budget or search radius moves the cap with it.
    let small = CertifyConfig { max_steps: 1_000, ..config };
    assert!(check_budget(&ends(1_999.0), &small).is_ok());
    assert!(check_budget(&ends(2_001.0), &small).is_err());
}
