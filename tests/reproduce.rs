//! `slimepath reproduce` at CI size: every table row and figure is there, and the report does not
//! depend on the thread count (timings aside).

use slimepath::cost::CollisionTerm;
use slimepath::reproduce::{reproduce, ReproduceConfig, TableId, FINAL_ADAPTIVE, FINAL_BASELINE, METHODS};
mod common;

use common::{bin, root, s, tmpdir, TempDir};
use std::path::PathBuf;

/// Runs `slimepath reproduce --runs 2` into a fresh (not yet existing) directory, `nested/` in
/// a temporary one; returns the report, the directory written and the temporary directory
/// (removed when dropped).
fn run_cli(name: &str, extra: &[&str]) -> (String, PathBuf, TempDir) {
    let tmp = tmpdir(name);
    let out = tmp.join("nested");
    let o = bin()
        .args(["reproduce", "--runs", "2", "--out", s(&out)])
        .args(["--maps", root("maps").to_str().unwrap(), "--robot", root("robots/point.urdf").to_str().unwrap()])
        .args(extra)
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md is written");
    assert_eq!(String::from_utf8_lossy(&o.stdout), report, "the report is printed to stdout too");
    assert!(stderr.contains("/32"), "progress on stderr: {stderr}");
    (report, out, tmp)
}

/// The table rows of a report (markdown lines of the tables), with every timing column blanked.
fn rows_without_timing(report: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut timing: Vec<bool> = Vec::new();
    for line in report.lines() {
        if !line.starts_with('|') {
            timing.clear();
            continue;
        }
        let cells: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        if timing.is_empty() {
            timing = cells.iter().map(|c| c.contains("(ms)")).collect();
        }
        let kept: Vec<&str> = cells.iter().zip(&timing).map(|(c, t)| if *t { "·" } else { *c }).collect();
        out.push(kept.join(" | "));
    }
    out
}

fn has_row(report: &str, scenario: u8, label: &str) -> bool {
    report.lines().any(|l| l.starts_with(&format!("| {scenario} | {label} |")))
}

#[test]
fn reproduce_writes_every_row_and_figure_and_ignores_the_thread_count() {
    let (one, dir, _tmp) = run_cli("t1", &["--threads", "1"]);
    for table in ["Table 2", "Table 3", "Table 4", "Table 5", "B-spline"] {
        assert!(one.contains(table), "{table} missing");
    }
    assert!(one.contains("slimepath reproduce --runs 2"), "the command is recorded");
    assert!(one.contains("base seed 2024"), "the seed is recorded");
    for s in [1u8, 2] {
        for label in METHODS.iter().copied().chain([FINAL_BASELINE, FINAL_ADAPTIVE]) {
            assert!(has_row(&one, s, label), "scenario {s}: row {label} missing");
        }
        // Figures 3–4 (best path per row) and 5 (adaptive convergence).
        for file in METHODS
            .iter()
            .map(|m| format!("s{s}-{m}.svg"))
            .chain(["final-lrsma", "final-adaptive", "adaptive-convergence"].iter().map(|f| format!("s{s}-{f}.svg")))
        {
            let svg =
                std::fs::read_to_string(dir.join("figures").join(&file)).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert!(svg.starts_with("<svg"), "{file}");
            assert!(one.contains(&format!("`figures/{file}`")), "{file} is listed in the report");
        }
        let conv = std::fs::read_to_string(dir.join(format!("figures/s{s}-adaptive-convergence.svg"))).unwrap();
        assert!(conv.contains(r#"class="best""#));
    }
    // The paper's numbers are beside the measured ones.
    for paper in ["31.56", "32.96", "1.120", "33.22", "17.91", "11.65"] {
        assert!(one.contains(paper), "paper value {paper} missing");
    }

    let (two, _, _tmp2) = run_cli("t2", &["--threads", "2"]);
    let (a, b) = (rows_without_timing(&one), rows_without_timing(&two));
    assert!(a.len() > 30);
    assert_eq!(a, b, "the tables differ between 1 and 2 threads beyond timing");
}

#[test]
fn usage_errors_exit_2() {
    let d = tmpdir("usage");
    for extra in [["--runs", "0"], ["--threads", "0"], ["--scenario", "3"], ["--collision", "exact"]] {
        let o = bin()
            .args(["reproduce", "--out", s(&d.join("out"))])
            .args(["--maps", root("maps").to_str().unwrap(), "--robot", root("robots/point.urdf").to_str().unwrap()])
            .args(extra)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
}

#[test]
fn the_library_report_is_identical_for_any_thread_count() {
    let config = |threads| ReproduceConfig {
        runs: 2,
        scenarios: vec![2],
        threads: Some(threads),
        collision: CollisionTerm::Swept,
        maps_dir: root("maps"),
        robot: root("robots/point.urdf"),
        ..ReproduceConfig::default()
    };
    let calls = std::sync::Mutex::new(Vec::new());
    let a = reproduce(&config(1), &|k, n| calls.lock().unwrap().push((k, n))).unwrap();
    let b = reproduce(&config(2), &|_, _| {}).unwrap();
    let calls = calls.into_inner().unwrap();
    assert_eq!(calls, (1..=16).map(|k| (k, 16)).collect::<Vec<_>>(), "progress counts up, one call per run");
    assert_eq!(a.rows.len(), b.rows.len());
    assert!(a.rows_of(TableId::T2).is_empty(), "scenario 1 was not asked for");
    assert_eq!(a.rows_of(TableId::T3).len(), 3);
    assert_eq!(a.rows_of(TableId::T5).len(), 2);
    for (x, y) in a.rows.iter().zip(&b.rows) {
        assert_eq!((x.table, x.scenario, &x.label), (y.table, y.scenario, &y.label));
        assert_eq!(x.runs.len(), 2);
        for (p, q) in x.runs.iter().zip(&y.runs) {
            assert!(p.same_result(q), "{} run {}: {p:?} vs {q:?}", x.label, p.run);
        }
    }
    // Table 5 is the selection among the same runs, with summed times.
    let fin = a.row(TableId::T5, 2, FINAL_ADAPTIVE).unwrap();
    let adaptive = a.row(TableId::T3, 2, "adaptive").unwrap();
    let form2 = a.row(TableId::T4, 2, "form2").unwrap();
    for k in 0..2 {
        let (f, ad, f2) = (&fin.runs[k], &adaptive.runs[k], &form2.runs[k]);
        let picked = if f.picked == Some("adaptive") { ad } else { f2 };
        assert_eq!(f.length, picked.length);
        assert!((f.time_ms - ad.time_ms - f2.time_ms).abs() < 1e-9);
        if ad.feasible() || f2.feasible() {
            assert!(f.feasible());
        }
    }
}
