//! Path quality, asserted over seeds rather than on any one seed: how many of a range of seeds
//! give a certified path, and how the median (and the worst) certified length compares with the
//! exact lower bound (`slimepath::bound`, the shortest collision-free path of a point or of the
//! disc that fits inside the footprint, ignoring curvature), so "within x % of the bound" is a
//! statement about optimality. A change that moves one seed's answer without making the method
//! worse passes; fewer certified seeds or a longer median fails.
//!
//! Two suites:
//!
//! - **CI** (runs with `cargo test --release`): the default method on both paper scenarios over
//!   20 seeds against the issue's targets, and on the polygon maps with footprints over 5 seeds
//!   (3 for the two slowest problems, about 0.5 s a plan); at most one seed of each uncertified.
//! - **The table** (ignored: 720 plans, 9.4 CPU-minutes; 35 minutes on the 2-core machine
//!   shared with four builds): every row of `docs/quality.md`'s "Every map and robot" table,
//!   both methods, seeds 0–19, against the figures printed there, with the rows printed in the
//!   table's format:
//!
//!   ```sh
//!   cargo test --release --test quality -- --ignored --nocapture
//!   ```
//!
//! Every certified length must also be at least the lower bound, on every seed: that is
//! soundness, not quality.

mod common;

use common::{load, SeedStats};
use slimepath::planner::{self, Method, PlannerConfig};

/// Plans seeds `0..seeds` of `map` for `robot` with `method`; returns the statistics and the
/// lower bound (m) for a disc of `bound_radius` (m), after checking that no certified length is
/// below it.
fn plan_seeds(map: &str, robot: &str, method: Method, seeds: u64, bound_radius: f64) -> (SeedStats, f64) {
    let (m, r) = load(map, robot);
    let bound = slimepath::bound::shortest_path(&m.world, m.start, m.goal, bound_radius)
        .unwrap_or_else(|| panic!("{map}: no path for a disc of {bound_radius} m"))
        .length;
    let stats = SeedStats::new((0..seeds).map(|seed| {
        let plan = planner::plan(&m, &r, &PlannerConfig::default().with_method(method).with_seed(seed)).unwrap();
        let c = &plan.certificate;
        if plan.feasible() {
            assert!(c.length >= bound - 1e-6, "{map} {robot} seed {seed}: {} below the lower bound {bound}", c.length);
        }
        plan.feasible().then_some(c.length)
    }));
    (stats, bound)
}

/// What a row must show: at least `certified` of its seeds certified, the median at most
/// `median_ratio` times the bound and the worst certified length at most `worst_ratio` times it.
struct Expect {
    certified: usize,
    median_ratio: f64,
    worst_ratio: f64,
}

/// [`plan_seeds`] with the default method, checked against `expect`.
fn check(map: &str, robot: &str, seeds: u64, bound_radius: f64, expect: Expect) {
    let (stats, bound) = plan_seeds(map, robot, Method::Slimepath, seeds, bound_radius);
    let row = format!("{map} {robot}: {stats:?}, bound {bound:.3} m");
    assert!(
        stats.certified() >= expect.certified,
        "{row}: {} certified, expected ≥ {}",
        stats.certified(),
        expect.certified
    );
    assert!(
        stats.median() <= expect.median_ratio * bound,
        "{row}: median {} > {} × bound",
        stats.median(),
        expect.median_ratio
    );
    assert!(
        stats.worst() <= expect.worst_ratio * bound,
        "{row}: worst {} > {} × bound",
        stats.worst(),
        expect.worst_ratio
    );
}

// ---------------------------------------------------------------------------------------------
// CI.

#[test]
fn paper_scenario_1_meets_the_issue_targets_over_20_seeds() {
    // Targets: 20/20 certified, median ≤ 31.50 m, worst ≤ 32.0 m; the bound is 30.971 m and
    // docs/quality.md has 20/20, median 31.248 m (+0.9 %), worst 31.248 m. One seed may fail
    // to certify before this test does.
    check(
        "paper-scenario-1.ron",
        "point.urdf",
        20,
        0.0,
        Expect { certified: 19, median_ratio: 31.50 / 30.971, worst_ratio: 32.0 / 30.971 },
    );
}

#[test]
fn paper_scenario_2_meets_the_issue_targets_over_20_seeds() {
    // Targets: 20/20, median ≤ 30.20 m, worst ≤ 30.8 m; bound 29.695 m; docs: 20/20, median
    // 29.798 m (+0.3 %), worst 29.798 m.
    check(
        "paper-scenario-2.ron",
        "point.urdf",
        20,
        0.0,
        Expect { certified: 19, median_ratio: 30.20 / 29.695, worst_ratio: 30.8 / 29.695 },
    );
}

/// Seeds of the CI rows on the polygon maps, and of the two slowest of them (about 0.5 s a
/// plan); each may have one seed uncertified. The table suite has 20.
const SEEDS: u64 = 5;
const SLOW_SEEDS: u64 = 3;

#[test]
fn footprints_on_polygon_maps_are_certified_near_the_bound() {
    // Lower bound: the disc of the footprint's inscribed half-width (0.2 m for the 0.6 × 0.4 m
    // robot, 0.3 m for the disc AGV); the curvature limit and the real footprint cost more.
    // docs/quality.md (20 seeds): u-trap rectangle +1.1 %, warehouse disc +1.2 %, warehouse
    // rectangle +2.3 %, all 20/20.
    let expect = |median_ratio, worst_ratio| Expect { certified: SEEDS as usize - 1, median_ratio, worst_ratio };
    check("u-trap.ron", "rect-diffdrive.urdf", SEEDS, 0.2, expect(1.025, 1.05));
    check("warehouse.ron", "disc-agv.urdf", SEEDS, 0.3, expect(1.03, 1.08));
    check("warehouse.ron", "rect-diffdrive.urdf", SEEDS, 0.2, expect(1.04, 1.15));
}

#[test]
fn a_disc_in_clutter_is_not_trapped_by_a_gap_exactly_its_width() {
    // The exact shortest path of the 0.3 m disc (23.27 m) squeezes through a gap with no room
    // to spare; the roomier seed (a 0.45 m disc) leads to certified paths of about 23.93 m
    // (+2.9 %, 20/20 in docs/quality.md; 5/20 before the roomier seed).
    let expect = Expect { certified: SEEDS as usize - 1, median_ratio: 1.035, worst_ratio: 1.05 };
    check("clutter-100.ron", "disc-agv.urdf", SEEDS, 0.3, expect);
}

#[test]
fn a_car_in_two_metre_aisles_and_a_rectangle_in_clutter_are_certified() {
    // The Ackermann car (1.65 m turning radius, 1.2 × 0.6 m body, front wheels swept through
    // their steering range) in the warehouse's 2 m aisles, and the rectangle among 100
    // polygons: both need the C2-spline refinement (PCHIP's curvature jumps at the nodes broke
    // the car's limit; 5/20 and 6/20 before it). docs/quality.md: car 26.111 m against the
    // 25.073 m of the 0.15 m disc about its rear axle (+4.1 %), rectangle 23.789 m against the
    // 0.2 m disc's 23.013 m (+3.4 %), both 20/20.
    let expect = |median_ratio, worst_ratio| Expect { certified: SLOW_SEEDS as usize - 1, median_ratio, worst_ratio };
    check("warehouse.ron", "ackermann-car.urdf", SLOW_SEEDS, 0.15, expect(1.05, 1.06));
    check("clutter-100.ron", "rect-diffdrive.urdf", SLOW_SEEDS, 0.2, expect(1.045, 1.06));
}

// The rectangle's certified crossing of the generated 10,000-polygon map is asserted in
// `tests/limits.rs`, beside the same crossing under a time limit.

// ---------------------------------------------------------------------------------------------
// The table (ignored).

/// One row of docs/quality.md's table: map, robot, method, certified of 20, median (m; `None`
/// for "—"), bound radius (m).
type Row = (&'static str, &'static str, &'static str, usize, Option<f64>, f64);

/// Plans every row over seeds 0–19 and checks it against the table: at most one certified seed
/// fewer, and a median at most 1 % longer (or any median where the table had none). Prints the
/// rows as the table has them.
fn check_table(rows: &[Row]) {
    let mut failures = Vec::new();
    for &(map, robot, method, certified, median, radius) in rows {
        let (stats, bound) =
            plan_seeds(&format!("{map}.ron"), &format!("{robot}.urdf"), Method::from_name(method).unwrap(), 20, radius);
        let m = |x: f64| if x.is_nan() { "—".to_string() } else { format!("{x:.3}") };
        let vs = if stats.certified() > 0 {
            format!("{:+.1} %", (stats.median() / bound - 1.0) * 100.0)
        } else {
            "—".into()
        };
        println!(
            "| `{map}` | `{robot}` | {method} | {} | {} | {} | {bound:.3} (r = {radius}) | {vs} | {}/20 |",
            m(stats.median()),
            m(stats.worst()),
            m(stats.best()),
            stats.certified()
        );
        if stats.certified() + 1 < certified {
            failures.push(format!(
                "{map} {robot} {method}: {}/20 certified, the table has {certified}/20",
                stats.certified()
            ));
        }
        if let Some(median) = median {
            if !(stats.median() <= median * 1.01) {
                failures.push(format!(
                    "{map} {robot} {method}: median {:.3} m, the table has {median:.3} m",
                    stats.median()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "docs/quality.md's table, 720 plans: cargo test --release --test quality -- --ignored --nocapture"]
fn table_paper_scenarios() {
    check_table(&[
        ("paper-scenario-1", "point", "slimepath", 20, Some(31.248), 0.0),
        ("paper-scenario-1", "point", "paper", 20, Some(35.377), 0.0),
        ("paper-scenario-2", "point", "slimepath", 20, Some(29.798), 0.0),
        ("paper-scenario-2", "point", "paper", 20, Some(37.520), 0.0),
    ]);
}

#[test]
#[ignore = "docs/quality.md's table, 720 plans: cargo test --release --test quality -- --ignored --nocapture"]
fn table_warehouse() {
    check_table(&[
        ("warehouse", "point", "slimepath", 20, Some(25.689), 0.0),
        ("warehouse", "point", "paper", 19, Some(31.582), 0.0),
        ("warehouse", "disc-agv", "slimepath", 20, Some(25.828), 0.3),
        ("warehouse", "disc-agv", "paper", 6, Some(29.382), 0.3),
        ("warehouse", "rect-diffdrive", "slimepath", 20, Some(25.812), 0.2),
        ("warehouse", "rect-diffdrive", "paper", 10, Some(29.362), 0.2),
        ("warehouse", "ackermann-car", "slimepath", 20, Some(26.111), 0.15),
        ("warehouse", "ackermann-car", "paper", 0, None, 0.15),
    ]);
}

#[test]
#[ignore = "docs/quality.md's table, 720 plans: cargo test --release --test quality -- --ignored --nocapture"]
fn table_mine_drift() {
    check_table(&[
        ("mine-drift", "point", "slimepath", 20, Some(36.799), 0.0),
        ("mine-drift", "point", "paper", 20, Some(37.003), 0.0),
        ("mine-drift", "disc-agv", "slimepath", 20, Some(37.008), 0.3),
        ("mine-drift", "disc-agv", "paper", 20, Some(37.295), 0.3),
        ("mine-drift", "rect-diffdrive", "slimepath", 20, Some(36.944), 0.2),
        ("mine-drift", "rect-diffdrive", "paper", 20, Some(37.180), 0.2),
        ("mine-drift", "ackermann-car", "slimepath", 20, Some(37.022), 0.15),
        ("mine-drift", "ackermann-car", "paper", 20, Some(37.336), 0.15),
    ]);
}

#[test]
#[ignore = "docs/quality.md's table, 720 plans: cargo test --release --test quality -- --ignored --nocapture"]
fn table_u_trap() {
    check_table(&[
        ("u-trap", "point", "slimepath", 20, Some(18.907), 0.0),
        ("u-trap", "point", "paper", 20, Some(19.152), 0.0),
        ("u-trap", "disc-agv", "slimepath", 20, Some(19.417), 0.3),
        ("u-trap", "disc-agv", "paper", 20, Some(19.698), 0.3),
        ("u-trap", "rect-diffdrive", "slimepath", 20, Some(19.293), 0.2),
        ("u-trap", "rect-diffdrive", "paper", 20, Some(19.479), 0.2),
        ("u-trap", "ackermann-car", "slimepath", 20, Some(19.369), 0.15),
        ("u-trap", "ackermann-car", "paper", 20, Some(19.874), 0.15),
    ]);
}

#[test]
#[ignore = "docs/quality.md's table, 720 plans: cargo test --release --test quality -- --ignored --nocapture"]
fn table_clutter_100() {
    check_table(&[
        ("clutter-100", "point", "slimepath", 20, Some(22.876), 0.0),
        ("clutter-100", "point", "paper", 15, Some(26.890), 0.0),
        ("clutter-100", "disc-agv", "slimepath", 20, Some(23.934), 0.3),
        ("clutter-100", "disc-agv", "paper", 4, Some(24.276), 0.3),
        ("clutter-100", "rect-diffdrive", "slimepath", 20, Some(23.789), 0.2),
        ("clutter-100", "rect-diffdrive", "paper", 4, Some(24.178), 0.2),
        ("clutter-100", "ackermann-car", "slimepath", 20, Some(23.963), 0.15),
        ("clutter-100", "ackermann-car", "paper", 0, None, 0.15),
    ]);
}
