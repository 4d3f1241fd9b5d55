//! `slimepath reproduce` at CI size: every table row and figure is there, the report does not
//! depend on the thread count (timings aside), and the compact tables (the committed
//! `docs/reproduction.md` too) carry the paper's numbers in at most ten columns.

use slimepath::cost::CollisionTerm;
use slimepath::output::FONT_FAMILY;
use slimepath::reproduce::{
    reproduce, Report, ReproduceConfig, TableId, FINAL_ADAPTIVE, FINAL_BASELINE, MAX_TABLE_WIDTH, METHODS,
};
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

/// The cells of a Markdown table line.
fn cells(line: &str) -> Vec<&str> {
    line.trim().trim_matches('|').split('|').map(str::trim).collect()
}

/// The table lines of a report, with every timing cell blanked: the columns headed `… (ms)` of
/// the compact tables and the lines named `… (ms)` of the transposed full columns.
fn rows_without_timing(report: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut timing: Vec<bool> = Vec::new();
    for line in report.lines() {
        if !line.starts_with('|') {
            timing.clear();
            continue;
        }
        let cells = cells(line);
        if timing.is_empty() {
            timing = cells.iter().map(|c| c.contains("(ms)")).collect();
        }
        let kept: Vec<&str> = if cells[0].contains("(ms)") {
            vec!["·"]
        } else {
            cells.iter().zip(&timing).map(|(c, t)| if *t { "·" } else { *c }).collect()
        };
        out.push(kept.join(" | "));
    }
    out
}

/// The full columns have a column `S{scenario} {label}` for every row of every table.
fn has_row(report: &str, scenario: u8, label: &str) -> bool {
    report.lines().any(|l| l.starts_with("| column |") && cells(l).contains(&format!("S{scenario} {label}").as_str()))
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
    // The paper's numbers are beside the measured ones, in compact tables of at most ten columns.
    check_compact_tables(&one);
    // One picture per scenario with every method's best path, shown in the report, its legend
    // giving the paper's best lengths, in a plain font list.
    for s in [1u8, 2] {
        let file = format!("paper-scenario-{s}-best-paths.svg");
        assert!(one.contains(&format!("](figures/{file})")), "{file} is shown in the report");
        let svg = std::fs::read_to_string(dir.join("figures").join(&file)).unwrap();
        check_best_paths_figure(&svg, s);
    }
    // Every column of every table, also as CSV under the same names.
    let csv = std::fs::read_to_string(dir.join("table-2.csv")).expect("table-2.csv is written");
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(header[..3], ["S", "method", "m"]);
    for name in ["min L (all)", "min L (f2 = 0)", "paper min L", "κ at samples (best)", "sample-only", "κ > 1 unseen"]
    {
        assert!(header.contains(&name), "table-2.csv lacks {name}: {header:?}");
        assert!(one.contains(&format!("| {name} |")), "the full columns lack {name}");
    }
    let m3 = csv.lines().find(|l| l.starts_with("1,lrsma-m3,3,")).expect("the lrsma-m3 line");
    let paper_min = header.iter().position(|h| *h == "paper min L").unwrap();
    assert_eq!(m3.split(',').nth(paper_min), Some("31.56"));
    for (file, rows) in
        [("table-2.csv", 3), ("table-3.csv", 3), ("table-4.csv", 2), ("table-5.csv", 4), ("spline.csv", 8)]
    {
        let text = std::fs::read_to_string(dir.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(text.lines().count(), 1 + rows, "{file}: a header and a line per row");
        assert!(one.contains(&format!("`{file}`")), "{file} is named in the report");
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

/// What the paper reports for one row, transcribed by hand from `docs/paper-spec.md` §10b
/// (not taken from `src/reproduce`, so that a mistyped constant there fails here).
struct PaperRow {
    /// The section of the report: `Table 2` … `Table 5`.
    table: &'static str,
    scenario: u8,
    label: &'static str,
    min_length: &'static str,
    avg_length: Option<&'static str>,
    max_curvature: &'static str,
    meets: bool,
    min_time: Option<&'static str>,
    avg_time: Option<&'static str>,
    total_time: Option<&'static str>,
}

/// §10b, in the paper's row order.
const PAPER: [PaperRow; 12] = {
    const fn row(
        table: &'static str,
        scenario: u8,
        label: &'static str,
        (min_length, avg_length): (&'static str, Option<&'static str>),
        (max_curvature, meets): (&'static str, bool),
        (min_time, avg_time, total_time): (Option<&'static str>, Option<&'static str>, Option<&'static str>),
    ) -> PaperRow {
        PaperRow {
            table,
            scenario,
            label,
            min_length,
            avg_length,
            max_curvature,
            meets,
            min_time,
            avg_time,
            total_time,
        }
    }
    [
        row("Table 2", 1, "lrsma-m3", ("31.56", Some("32.96")), ("1.12", false), (Some("3.76"), Some("3.75"), None)),
        row("Table 2", 1, "lrsma-m4", ("31.73", Some("33.96")), ("0.96", true), (Some("4.17"), Some("4.00"), None)),
        row("Table 2", 1, "adaptive", ("31.72", Some("35.96")), ("0.85", true), (Some("5.44"), Some("5.58"), None)),
        row("Table 3", 2, "lrsma-m3", ("31.89", Some("34.70")), ("1.31", false), (Some("2.48"), Some("2.33"), None)),
        row("Table 3", 2, "lrsma-m4", ("32.05", Some("35.00")), ("0.97", true), (Some("2.54"), Some("2.53"), None)),
        row("Table 3", 2, "adaptive", ("32.08", Some("35.00")), ("0.78", true), (Some("3.09"), Some("3.68"), None)),
        row("Table 4", 1, "form2", ("32.52", None), ("0.95", true), (Some("9.98"), None, None)),
        row("Table 4", 2, "form2", ("33.22", None), ("0.91", true), (Some("8.56"), None, None)),
        row("Table 5", 1, "LRSMA (final)", ("31.73", None), ("0.84", true), (None, None, Some("17.91"))),
        row("Table 5", 1, "adaptive (final)", ("31.72", None), ("0.85", true), (None, None, Some("15.42"))),
        row("Table 5", 2, "LRSMA (final)", ("32.05", None), ("0.97", true), (None, None, Some("13.58"))),
        row("Table 5", 2, "adaptive (final)", ("32.08", None), ("0.78", true), (None, None, Some("11.65"))),
    ]
};

/// A compact table of a report: its header and rows, each row's scenario (Tables 2–3 have no
/// S column: their scenario is the table's).
struct Compact<'a> {
    header: Vec<&'a str>,
    rows: Vec<(u8, Vec<&'a str>)>,
}

/// The compact table of `table` (`Table 2` …): the first table under its `## {table}` heading.
fn compact_table<'a>(report: &'a str, table: &str) -> Compact<'a> {
    let mut lines = report.lines().skip_while(|l| !l.starts_with(&format!("## {table}"))).skip(1);
    let mut table_lines = lines.by_ref().skip_while(|l| !l.starts_with('|')).take_while(|l| l.starts_with('|'));
    let header = cells(table_lines.next().unwrap_or_else(|| panic!("{table}: no compact table")));
    let rule = table_lines.next().expect("the header rule");
    assert!(rule.starts_with("|---"), "{table}: {rule}");
    let rows = table_lines
        .map(|l| {
            let c = cells(l);
            let s = if header[0] == "S" {
                c[0].parse().expect("a scenario")
            } else if table == "Table 2" {
                1
            } else {
                2
            };
            (s, c)
        })
        .collect();
    Compact { header, rows }
}

/// The cell under the `paper` column that follows `measured`, or under `paper (s)`.
fn paper_cell<'a>(c: &Compact<'_>, row: &[&'a str], measured: &str) -> Option<&'a str> {
    let i = c.header.iter().position(|h| *h == measured)?;
    (c.header.get(i + 1).map(|h| h.starts_with("paper")) == Some(true)).then(|| row[i + 1])
}

/// The paper's average as the report prints it: `†` after an average below its own minimum.
fn marked_avg(avg: &str, min: &str) -> String {
    let (a, m): (f64, f64) = (avg.parse().unwrap(), min.parse().unwrap());
    if a < m {
        format!("{avg} †")
    } else {
        avg.to_string()
    }
}

/// The compact tables of `report` (one per paper table): at most ten columns, the paper's rows
/// in the paper's order, each with the paper's numbers of §10b beside ours; and every table line
/// of the report within [`MAX_TABLE_WIDTH`] characters.
fn check_compact_tables(report: &str) {
    assert_eq!(MAX_TABLE_WIDTH, 120, "the issue's target");
    for line in report.lines().filter(|l| l.starts_with('|')) {
        assert!(line.chars().count() <= 120, "a table line of {} characters: {line}", line.chars().count());
    }
    for table in ["Table 2", "Table 3", "Table 4", "Table 5"] {
        let c = compact_table(report, table);
        assert!(c.header.len() <= 10, "{table}: {} columns: {:?}", c.header.len(), c.header);
        for r in &c.rows {
            assert_eq!(r.1.len(), c.header.len(), "{table}: {:?}", r.1);
        }
        for h in ["method", "min L (f2 = 0)", "avg L (f2 = 0)", "κ_max (best)", "feasible"] {
            assert!(c.header.contains(&h), "{table} lacks {h}: {:?}", c.header);
        }
        let expected: Vec<&PaperRow> = PAPER.iter().filter(|p| p.table == table).collect();
        let method = c.header.iter().position(|h| *h == "method").unwrap();
        let order: Vec<(u8, &str)> = c.rows.iter().map(|(s, r)| (*s, r[method])).collect();
        assert_eq!(order, expected.iter().map(|p| (p.scenario, p.label)).collect::<Vec<_>>(), "{table}: row order");
        for (p, (_, row)) in expected.iter().zip(&c.rows) {
            let what = format!("{table}, S{} {}", p.scenario, p.label);
            assert_eq!(paper_cell(&c, row, "min L (f2 = 0)"), Some(p.min_length), "{what}: min L");
            let avg = p.avg_length.map(|a| marked_avg(a, p.min_length));
            assert_eq!(paper_cell(&c, row, "avg L (f2 = 0)").map(String::from), avg, "{what}: avg L");
            let kappa: f64 = p.max_curvature.parse().unwrap();
            let kappa = format!("{kappa:.3}{}", if p.meets { "" } else { " ✗" });
            assert_eq!(paper_cell(&c, row, "κ_max (best)"), Some(kappa.as_str()), "{what}: κ_max");
            let time = match (p.min_time, p.avg_time, p.total_time) {
                (_, _, Some(total)) => total.to_string(),
                (Some(min), Some(avg), None) => format!("{min} / {}", marked_avg(avg, min)),
                (Some(min), None, None) => format!("{min} / —"),
                _ => unreachable!("every row has a time"),
            };
            assert_eq!(row.last(), Some(&time.as_str()), "{what}: the paper's time is the last column");
            assert!(c.header.last().unwrap().starts_with("paper"), "{table}: {:?}", c.header);
        }
    }
    // The spline baseline has no paper numbers, but a compact table too.
    let c = compact_table(report, "Cubic-spline");
    assert!(c.header.len() <= 10, "{:?}", c.header);
    let methods: Vec<(u8, &str)> = c.rows.iter().map(|(s, r)| (*s, r[1])).collect();
    let splines = ["sma-spline-m3", "sma-spline-m4", "lrsma-spline-m3", "lrsma-spline-m4"];
    assert_eq!(methods, [1, 2].iter().flat_map(|s| splines.map(|m| (*s, m))).collect::<Vec<_>>());
}

/// A best-paths picture of `scenario`: one path per method, the paper's best length of each
/// method it reports in the legend, and text in a plain font list with no embedded font.
fn check_best_paths_figure(svg: &str, scenario: u8) {
    assert!(svg.starts_with("<svg"));
    assert_eq!(svg.matches(r#"class="path""#).count(), METHODS.len(), "a path per method");
    assert!(svg.contains(&format!(r#"font-family="{FONT_FAMILY}""#)));
    assert_eq!(FONT_FAMILY, "DejaVu Sans, Arial, Helvetica, sans-serif");
    assert!(!svg.contains("@font-face") && !svg.contains("<style"), "no embedded fonts");
    for p in PAPER.iter().filter(|p| p.scenario == scenario && ["Table 2", "Table 3", "Table 4"].contains(&p.table)) {
        assert!(svg.contains(&format!("{} (run ", p.label)), "{}: no legend line", p.label);
        assert!(svg.contains(&format!("paper {} m", p.min_length)), "{}: the paper's {} m", p.label, p.min_length);
    }
}

/// The library's report at CI size: the compact tables carry the paper's numbers, and our ✗
/// marks are exactly the best paths whose proven bound breaks κ ≤ 1.
#[test]
fn the_compact_tables_carry_the_papers_numbers() {
    let config = ReproduceConfig {
        runs: 2,
        threads: Some(2),
        maps_dir: root("maps"),
        robot: root("robots/point.urdf"),
        ..ReproduceConfig::default()
    };
    let report: Report = reproduce(&config, &|_, _| {}).unwrap();
    let md = report.to_markdown("slimepath reproduce --runs 2");
    check_compact_tables(&md);
    for (table, id) in
        [("Table 2", TableId::T2), ("Table 3", TableId::T3), ("Table 4", TableId::T4), ("Table 5", TableId::T5)]
    {
        let c = compact_table(&md, table);
        let (method, kappa) = (0..c.header.len()).fold((0, 0), |(m, k), i| match c.header[i] {
            "method" => (i, k),
            "κ_max (best)" => (m, i),
            _ => (m, k),
        });
        for (s, row) in &c.rows {
            let best = report.row(id, *s, row[method]).unwrap().best();
            assert_eq!(row[kappa].ends_with(" ✗"), !best.curvature_ok, "{table} S{s} {}: {}", row[method], row[kappa]);
        }
    }
    // Both marks of the paper's side are there too (its m = 3 rows break the limit, and its
    // fixed-m average times are below its minima).
    assert!(md.contains("1.120 ✗") && md.contains("3.76 / 3.75 †"), "{md}");
    // The CSV tables have the same rows as the report.
    let csv = report.csv_tables();
    let names: Vec<&str> = csv.iter().map(|(f, _)| f.as_str()).collect();
    assert_eq!(names, ["table-2.csv", "table-3.csv", "table-4.csv", "table-5.csv", "spline.csv"]);
    let t5 = &csv[3].1;
    assert!(t5.lines().nth(1).unwrap().starts_with("1,LRSMA (final),lrsma-m3 + lrsma-m4 + form2,"), "{t5}");
    assert!(t5.contains("\"lrsma-m3 0, lrsma-m4 "), "a cell with commas is quoted: {t5}");
}

/// The committed page: compact tables with the paper's numbers, every table within 120
/// characters, a header command without machine paths, and the best-path pictures it shows.
#[test]
fn the_committed_reproduction_page_is_readable() {
    let page = std::fs::read_to_string(root("docs/reproduction.md")).unwrap();
    let (report, discussion) = page.split_once("\n## Discussion\n").expect("the hand-written discussion at the end");
    assert!(discussion.contains("Written by hand"), "the discussion is kept");
    check_compact_tables(&page);
    let command = page.lines().find_map(|l| l.strip_prefix("Produced by `")).and_then(|l| l.split('`').next()).unwrap();
    assert!(command.starts_with("slimepath reproduce --runs 100 "), "{command}");
    for word in command.split(' ') {
        assert!(!word.starts_with('/') && !word.contains(":\\") && !word.starts_with('~'), "a machine path: {command}");
    }
    assert!(report.contains("R = 100 independent runs per row") && report.contains("base seed 2024"));
    for s in [1u8, 2] {
        let file = format!("figures/paper-scenario-{s}-best-paths.svg");
        assert!(report.contains(&format!("]({file})")), "{file} is shown");
        let svg = std::fs::read_to_string(root("docs").join(&file)).unwrap_or_else(|e| panic!("docs/{file}: {e}"));
        check_best_paths_figure(&svg, s);
    }
}
