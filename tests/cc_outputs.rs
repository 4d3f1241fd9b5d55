//! The outputs of continuous-curvature (CC) plans (issue 21, item 5): samples carry `dkappa`,
//! reports say what is proven about dκ/ds and where the robot stops, `check` certifies the
//! sharpness limit σ_max on a report and on samples read back as their clothoid pieces, and
//! `--profile` draws κ and dκ/ds for route-first plans too.
//!
//! The robot is `robots/ackermann-car.urdf` (κ_max 0.607 1/m, σ_max 0.607 1/m²) on suite maps.

mod common;

use common::{check_cli, code, load_map, load_robot, map_path, plan_cli, robot_path, s, stderr, tmpdir};
use slimepath::maneuver::{plan_for, AnyPlan, SharpnessProof};
use slimepath::output::maneuver::ManeuverReport;
use slimepath::planner::PlannerConfig;

const CAR: &str = "ackermann-car.urdf";

/// σ_max of the shipped car, 1/m².
fn sigma() -> f64 {
    load_robot(CAR).max_sharpness.expect("the shipped car declares a sharpness limit")
}

/// The route-first plan of `map` for the car (reversing allowed when `reverse`), as its report.
fn cc_report(map: &str, reverse: bool) -> ManeuverReport {
    let (m, mut car) = (load_map(map), load_robot(CAR));
    car.capabilities.reverse |= reverse;
    let config = PlannerConfig::default().with_seed(1);
    let AnyPlan::Maneuvers(plan) = plan_for(&m.world, &car, m.endpoints(), &config).unwrap() else {
        panic!("{map}: a car with fixed headings plans route first")
    };
    assert!(plan.feasible(), "{map}");
    ManeuverReport::new(&plan, car.capabilities, car.max_curvature, 1, map.as_ref(), CAR.as_ref(), 0.0, &m.endpoints())
        .with_sharpness_limit(car.max_sharpness)
}

/// `plan` writes a CC plan as JSON, CSV and GeoJSON, and `check` certifies each again (exit 0):
/// the report's pieces exactly, the samples as the arcs and clothoid pieces they lie on (not as
/// a spline, whose curvature overshoots κ_max), with the exact sharpness bound within σ_max.
#[test]
fn a_cc_plan_round_trips_through_check_as_json_csv_and_geojson() {
    let d = tmpdir("cc-round-trip");
    let (map, robot) = (map_path("suite/parking-1-car.ron"), robot_path(CAR));
    let mut reported = None;
    for name in ["plan.json", "plan.csv", "plan.geojson"] {
        let out = d.join(name);
        let o = plan_cli(&map, &robot, &["--seed", "1", "--out", s(&out), "-q"]);
        assert_eq!(code(&o), 0, "{name}: {}", stderr(&o));
        if name == "plan.json" {
            let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
            assert_eq!(report["sharpness_proof"], "exact");
            assert_eq!(report["sharpness_limit"], sigma());
            assert_eq!(report["curvature_continuous"], true);
            let bound = report["max_sharpness"].as_f64().unwrap();
            assert!(bound > 0.0 && bound <= sigma() * (1.0 + 1e-9), "{bound}");
            assert_eq!(report["metrics"]["max_curvature_rate"], report["max_sharpness"]);
            reported = Some(bound);
        }
        if name == "plan.csv" {
            let text = std::fs::read_to_string(&out).unwrap();
            assert!(text.starts_with("s,x,y,theta,kappa,direction,segment,dkappa\n"), "{}", &text[..80]);
        }
        let o = check_cli(&map, &robot, &out);
        assert_eq!(code(&o), 0, "{name}: {}\n{}", stderr(&o), common::stdout(&o));
        let verdict = common::json(&o);
        assert_eq!(verdict["sharpness_limit"], sigma());
        let seg = &verdict["segments"][0];
        let want = if name == "plan.json" { "arcs" } else { "arcs-through-samples" };
        assert_eq!(seg["certified"], want, "{name}: {verdict}");
        assert_eq!(seg["sharpness_proof"], "exact", "{name}");
        // Read back from the samples, the bound is the plan's own to rounding.
        let bound = seg["max_sharpness"].as_f64().unwrap();
        assert!((bound - reported.unwrap()).abs() < 1e-9, "{name}: {bound} vs {reported:?}");
        assert!(seg["sharpness_violation"].is_null() && seg["failure"].is_null());
    }
}

/// With `--smooth-route` the car's route on `track-1-car` is refined into a smooth curve whose
/// |dκ/ds| the certifier bounds within σ_max; `check` re-certifies that report with the same
/// proof and agrees (exit 0, the segment's bound the report's), where it used to refuse every
/// smooth segment of a robot with a sharpness limit.
#[test]
fn check_agrees_with_plan_on_a_smooth_refined_route() {
    let d = tmpdir("cc-smooth-check");
    let (map, robot) = (map_path("suite/track-1-car.ron"), robot_path(CAR));
    let out = d.join("plan.json");
    let o = plan_cli(&map, &robot, &["--seed", "1", "--smooth-route", "--out", s(&out), "-q"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(report["segments"][0]["kind"], "curve", "the refined curve is kept here");
    assert_eq!(report["sharpness_proof"], "bound");
    let bound = report["max_sharpness"].as_f64().unwrap();
    assert!(bound <= sigma(), "{bound}");
    let o = check_cli(&map, &robot, &out);
    assert_eq!(code(&o), 0, "{}\n{}", stderr(&o), common::stdout(&o));
    let seg = &common::json(&o)["segments"][0];
    assert_eq!(seg["certified"], "hermite-nodes");
    assert_eq!(seg["sharpness_proof"], "bound");
    assert!((seg["max_sharpness"].as_f64().unwrap() - bound).abs() < 1e-9, "{seg}");
}

/// Every sample of a CC plan, forward only or with a cusp, has |dκ/ds| ≤ σ_max, and within each
/// run κ changes between consecutive samples by at most σ_max times the distance between them
/// (no jump), the rate the samples carry being the finite difference of their curvature. The
/// report says so, and lists the cusp as a stop at the sample where the direction changes.
#[test]
fn a_cc_plans_samples_keep_dkappa_within_the_limit_and_kappa_continuous_within_runs() {
    let sigma = sigma();
    for (map, reverse) in [("suite/parking-1-car.ron", false), ("reverse/facing-wall-1-car.ron", true)] {
        let report = cc_report(map, reverse);
        assert_eq!(report.sharpness_proof, SharpnessProof::Exact, "{map}");
        assert!(
            report.curvature_continuous && report.curvature_jumps.is_empty(),
            "{map}: {:?}",
            report.curvature_jumps
        );
        assert!(report.max_sharpness.is_some_and(|b| b <= sigma * (1.0 + 1e-9)), "{map}: {:?}", report.max_sharpness);
        assert!(report.samples.iter().any(|p| p.dkappa != 0.0), "{map}: a CC turn changes κ");
        for p in &report.samples {
            assert!(p.dkappa.abs() <= sigma * (1.0 + 1e-9), "{map}: dkappa {} at s = {}", p.dkappa, p.s);
        }
        for w in report.samples.windows(2).filter(|w| w[0].segment == w[1].segment && w[0].direction != 0) {
            let (ds, dk) = (w[1].s - w[0].s, w[1].kappa - w[0].kappa);
            assert!(
                dk.abs() <= sigma * ds * (1.0 + 1e-9) + 1e-12,
                "{map}: κ jumps by {dk} over {ds} m at s = {}",
                w[0].s
            );
            // A sample carries the rate of the piece that ends there: κ's slope into it.
            if ds > 1e-6 {
                assert!(
                    (dk / ds - w[1].dkappa).abs() < 1e-6,
                    "{map}: at s = {}: {} vs {}",
                    w[1].s,
                    dk / ds,
                    w[1].dkappa
                );
            }
        }
        // The stops are the cusps, at the arc length where the direction changes.
        assert_eq!(report.stops.len(), report.cusps, "{map}");
        for stop in &report.stops {
            let first = report.samples.iter().find(|p| p.segment == stop.segment).unwrap();
            assert!((first.s - stop.s).abs() < 1e-9, "{map}: stop at {} vs {}", stop.s, first.s);
        }
        if reverse {
            assert!(report.cusps >= 1, "{map}: the car backs away from the wall");
        }
    }
}

/// A plan JSON whose clothoid piece was made twice as sharp as σ_max (and half as long, so its
/// curvature still joins its neighbours) is refused: exit 5, naming the segment, the piece, the
/// place and the amount.
#[test]
fn check_refuses_a_plan_whose_piece_is_sharper_than_the_limit() {
    let d = tmpdir("cc-tampered");
    let (map, robot) = (map_path("suite/parking-1-car.ron"), robot_path(CAR));
    let out = d.join("plan.json");
    let o = plan_cli(&map, &robot, &["--seed", "1", "--out", s(&out), "-q"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let mut report: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    let pieces = report["segments"][0]["pieces"].as_array_mut().unwrap();
    let k = pieces.iter().position(|p| p["sharpness"].as_f64().is_some_and(|s| s != 0.0)).expect("a clothoid piece");
    let before: f64 = pieces[..k].iter().map(|p| p["length"].as_f64().unwrap()).sum();
    let sharpness = pieces[k]["sharpness"].as_f64().unwrap();
    pieces[k]["sharpness"] = (2.0 * sharpness).into();
    pieces[k]["length"] = (pieces[k]["length"].as_f64().unwrap() / 2.0).into();
    let tampered = d.write("tampered.json", serde_json::to_vec_pretty(&report).unwrap());
    let o = check_cli(&map, &robot, &tampered);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    let verdict = common::json(&o);
    let seg = &verdict["segments"][0];
    assert_eq!(seg["feasible"], false);
    assert_eq!(seg["sharpness_violation"]["kind"], "sharpness");
    assert_eq!(seg["sharpness_violation"]["piece"], k);
    assert!((seg["sharpness_violation"]["s"].as_f64().unwrap() - before).abs() < 1e-9);
    let by = seg["sharpness_violation"]["by"].as_f64().unwrap();
    assert!((by - (2.0 * sharpness.abs() - sigma())).abs() < 1e-9, "{by}");
    let e = stderr(&o);
    for part in [
        "segment 0".to_string(),
        format!("piece {k} at s = {before:.3} m"),
        format!("above the sharpness limit {:.4} 1/m² by {by:.4} 1/m²", sigma()),
    ] {
        assert!(e.contains(&part), "{part:?} not in: {e}");
    }
}

/// `--profile` on a route-first plan (before, it was refused) draws κ(s) against ±κ_max and
/// dκ/ds against ±σ_max: the rate as one step per piece within the limit lines, no curvature
/// jump, and the cusp of a reversing plan as a stop.
#[test]
fn the_profile_of_a_route_first_plan_draws_the_rate_against_the_sharpness_limit() {
    let d = tmpdir("cc-profile");
    let robot = robot_path(CAR);
    for (map, extra) in [("suite/parking-1-car.ron", None), ("reverse/facing-wall-1-car.ron", Some("--reverse"))] {
        let (json, svg) = (d.join("plan.json"), d.join("profile.svg"));
        let mut args = vec!["--seed", "1", "--out", s(&json), "--profile", s(&svg), "-q"];
        args.extend(extra);
        let o = plan_cli(&map_path(map), &robot, &args);
        assert_eq!(code(&o), 0, "{map}: {}", stderr(&o));
        assert!(!stderr(&o).contains("not written"), "{map}: {}", stderr(&o));
        let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
        assert_eq!(text.matches("class=\"limit\"").count(), 2, "{map}: ±κ_max");
        assert_eq!(text.matches("class=\"sharpness-limit\"").count(), 2, "{map}: ±σ_max");
        // One κ and one rate polyline per driven run; the rate a step (two vertices) per piece.
        let segments = report["segments"].as_array().unwrap();
        let polylines = |class: &str| -> Vec<Vec<(f64, f64)>> {
            text.lines()
                .filter(|l| l.contains(&format!("<polyline class=\"{class}\"")))
                .map(|l| {
                    let pts = l.split("points=\"").nth(1).unwrap().split('"').next().unwrap();
                    pts.split(' ')
                        .map(|p| {
                            let (x, y) = p.split_once(',').unwrap();
                            (x.parse().unwrap(), y.parse().unwrap())
                        })
                        .collect()
                })
                .collect()
        };
        let rates = polylines("dkappa");
        assert_eq!(rates.len(), segments.len(), "{map}");
        for (run, seg) in rates.iter().zip(segments) {
            assert_eq!(run.len(), 2 * seg["pieces"].as_array().unwrap().len(), "{map}");
        }
        // Every rate vertex lies between the ±σ_max lines (y grows downwards).
        let limit_ys: Vec<f64> = text
            .lines()
            .filter(|l| l.contains("class=\"sharpness-limit\""))
            .map(|l| l.split("y1=\"").nth(1).unwrap().split('"').next().unwrap().parse().unwrap())
            .collect();
        let (top, bottom) = (limit_ys[0].min(limit_ys[1]), limit_ys[0].max(limit_ys[1]));
        assert!(rates.iter().flatten().all(|&(_, y)| y >= top - 0.01 && y <= bottom + 0.01), "{map}");
        assert!(!text.contains("class=\"over-sharpness\"") && !text.contains("class=\"jump\""), "{map}");
        let cusps = report["cusps"].as_u64().unwrap() as usize;
        assert_eq!(text.matches("<line class=\"stop\"").count(), cusps, "{map}");
    }
    // A robot without a sharpness limit keeps the arcs-and-lines route: each of its curvature
    // jumps is drawn red across the κ panel and the rate panel, and there are no σ lines.
    let (json, svg) = (d.join("rect.json"), d.join("rect.svg"));
    let (map, rect) = (map_path("suite/parking-1-rect.ron"), robot_path("rect-diffdrive.urdf"));
    let o = plan_cli(&map, &rect, &["--seed", "1", "--out", s(&json), "--profile", s(&svg), "-q"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let jumps = report["curvature_jumps"].as_array().unwrap().len();
    assert!(jumps >= 1 && report["sharpness_proof"] == "curvature-jump" && report["max_sharpness"].is_null());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(text.matches("<line class=\"jump\"").count(), 2 * jumps);
    assert!(!text.contains("class=\"sharpness-limit\""));
}
