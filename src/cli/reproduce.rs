//! `slimepath reproduce`: the paper's tables and figures, regenerated.
//!
//! [`slimepath::reproduce::reproduce`] runs the experiments; this module checks the flags and
//! the inputs, creates the output directory (unlike `plan --out`, it is a directory of
//! results), shows progress, and writes `report.md` (headed by the exact command line, quoted
//! for a POSIX shell) and the figures.
//!
//! Every run's seed derives from `--seed`, and runs are independent, so the report does not
//! depend on `--threads` (the timings aside). The output:
//!
//! - `DIR/report.md`: Tables 2–5 of the paper as compact tables next to the measured values,
//!   the best paths of each scenario, every column, and the notes on where and why they differ;
//! - `DIR/table-2.csv` … `DIR/table-5.csv`, `DIR/spline.csv`: every column of each table, one
//!   line per row, under the report's column names;
//! - `DIR/figures/*.svg`: Figures 3–5 (best paths per method and per scenario, convergence curves).
//!
//! Inputs are checked before anything is created, so a typo in `--maps` leaves no empty
//! directory behind.

use super::args::{in_range, limits, thread_count, CollisionArg};
use super::Failure;
use clap::{Args, ValueEnum};
use slimepath::output;
use slimepath::Error;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// `--scenario`: which of the paper's two scenarios to run.
#[derive(Clone, Copy, ValueEnum)]
pub(super) enum ScenarioArg {
    /// Scenario 1 (25 unit circles).
    #[value(name = "1")]
    One,
    /// Scenario 2 (9 large circles).
    #[value(name = "2")]
    Two,
    /// Both.
    All,
}

/// The arguments of `slimepath reproduce`.
#[derive(Args)]
pub(super) struct ReproduceArgs {
    /// Independent runs R per method and scenario.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    runs: usize,
    /// Scenario: 1, 2 or all.
    #[arg(long, value_enum, default_value = "all")]
    scenario: ScenarioArg,
    /// Output directory.
    #[arg(long, default_value = "reproduction")]
    out: PathBuf,
    /// Worker threads (default: one per core); the report does not depend on it, timings aside.
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<usize>,
    /// Base seed of every run's seed.
    #[arg(long, default_value_t = 2024, allow_hyphen_values = true)]
    seed: u64,
    /// Collision term the optimizer sees: the paper's (as written) or the swept one.
    #[arg(long, value_enum, default_value = "paper")]
    collision: CollisionArg,
    /// Directory with paper-scenario-1.ron and paper-scenario-2.ron.
    #[arg(long, default_value = "maps")]
    maps: PathBuf,
    /// The robot (the paper's point robot with κ ≤ 1 /m).
    #[arg(long, default_value = "robots/point.urdf")]
    robot: PathBuf,
    /// No progress output.
    #[arg(long, short)]
    quiet: bool,
}

/// `slimepath reproduce`: writes DIR/report.md, DIR/*.csv and DIR/figures/*.svg and prints the
/// report.
pub(super) fn run(
    ReproduceArgs { runs, scenario, out, threads, seed, collision, maps, robot, quiet }: ReproduceArgs,
) -> Result<u8, Failure> {
    let scenarios = match scenario {
        ScenarioArg::One => vec![1],
        ScenarioArg::Two => vec![2],
        ScenarioArg::All => vec![1, 2],
    };
    in_range("--runs", runs as u64, 1, limits::MAX_RUNS, "")?;
    let threads = threads.map(thread_count).transpose()?;
    let config = slimepath::reproduce::ReproduceConfig {
        runs,
        scenarios,
        base_seed: seed,
        threads,
        collision: collision.into(),
        maps_dir: maps,
        robot,
    };
    // Inputs are read before anything is created: a typo in --maps leaves no empty folder.
    config.check_inputs()?;
    let figures = create_output_dir(&out)?;
    let report = slimepath::reproduce::reproduce(&config, &progress_printer(quiet))?;
    let argv: Vec<String> = std::iter::once("slimepath".to_string()).chain(std::env::args().skip(1)).collect();
    let markdown = report.to_markdown(&shell_join(&argv));
    output::write_atomic(&out.join("report.md"), markdown.as_bytes())?;
    for (file, text) in report.csv_tables() {
        output::write_atomic(&out.join(file), text.as_bytes())?;
    }
    for f in &report.figures {
        output::write_atomic(&figures.join(&f.file), f.svg.as_bytes())?;
    }
    print!("{markdown}");
    if !quiet {
        let (n, secs) = (report.figures.len(), report.wall_time.as_secs_f64());
        eprintln!("wrote {} and {n} figures in {} ({secs:.1} s)", out.join("report.md").display(), figures.display());
    }
    Ok(0)
}

/// Creates `out` and `out/figures` (returned) and checks `out/report.md` can be written, before
/// the experiments run: a read-only directory is found in a second, not after an hour.
fn create_output_dir(out: &Path) -> Result<PathBuf, Error> {
    if out.exists() && !out.is_dir() {
        return Err(Error::Write { path: out.to_path_buf(), message: "exists and is not a directory".into() });
    }
    let figures = out.join("figures");
    std::fs::create_dir_all(&figures).map_err(|e| Error::Write { path: figures.clone(), message: e.to_string() })?;
    output::check_writable(&out.join("report.md"))?;
    Ok(figures)
}

/// Progress on stderr: a bar on a terminal, a line every 10 % otherwise, nothing when `quiet`.
/// It is called from the worker threads, hence `Sync`.
fn progress_printer(quiet: bool) -> impl Fn(usize, usize) + Sync {
    let bar = std::io::stderr().is_terminal();
    move |done: usize, total: usize| {
        if quiet {
            return;
        }
        if bar {
            let width = 40;
            let filled = done * width / total.max(1);
            eprint!("\r[{}{}] {done}/{total}", "#".repeat(filled), "-".repeat(width - filled));
            if done == total {
                eprintln!();
            }
        } else if done * 10 / total.max(1) > (done - 1) * 10 / total.max(1) {
            eprintln!("reproduce: {done}/{total} runs");
        }
    }
}

/// Joins arguments into a command line a POSIX shell reads back the same way: plain words as
/// they are, anything else in single quotes (a quote inside as `'\''`). The report starts
/// with it, so it says exactly how it was made.
fn shell_join(args: &[String]) -> String {
    let safe = |a: &str| !a.is_empty() && a.chars().all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
    args.iter()
        .map(|a| if safe(a) { a.clone() } else { format!("'{}'", a.replace('\'', "'\\''")) })
        .collect::<Vec<_>>()
        .join(" ")
}
