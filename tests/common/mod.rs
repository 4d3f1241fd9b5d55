//! Helpers shared by the integration tests: paths in the repository, the shipped maps and
//! robots, the `slimepath` binary and what it printed, temporary directories, and the
//! statistics the quality tests assert on.
//!
//! Use it with `mod common;` at the top of a test file (each file in `tests/` is its own crate,
//! so each compiles its own copy; the `dead_code` allowance below is for the helpers a given
//! file does not call). Every helper panics with the path or the command line in its message:
//! in a test, a missing fixture is a failure to read, not an error to handle.
//!
//! The names and signatures are those of the helpers the test files used to define for
//! themselves (`bin`, `root`, `tmpdir`, `run`, `code`, `stderr`, `no_panic`, `s`, `json`,
//! `write`; `plan`/`check` are [`plan_cli`]/[`check_cli`]), so a file switches by deleting its
//! copies and adding `mod common; use common::*;`. [`tmpdir`] now returns a [`TempDir`], which
//! derefs to `&Path` and removes itself when dropped.
#![allow(dead_code)]

use slimepath::cost::Endpoints;
use slimepath::io::map::Map;
use slimepath::robot::Robot;
use slimepath::world::World;
use std::ffi::OsStr;
use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

// ---------------------------------------------------------------------------------------------
// The repository.

/// `rel` under the crate root (`CARGO_MANIFEST_DIR`), e.g. `root("maps/warehouse.ron")`.
pub fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// `maps/NAME`.
pub fn map_path(name: &str) -> PathBuf {
    root("maps").join(name)
}

/// `robots/NAME`.
pub fn robot_path(name: &str) -> PathBuf {
    root("robots").join(name)
}

/// Loads `maps/NAME`.
pub fn load_map(name: &str) -> Map {
    let path = map_path(name);
    slimepath::io::map::load_map(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Loads `robots/NAME`.
pub fn load_robot(name: &str) -> Robot {
    let path = robot_path(name);
    slimepath::io::urdf::load_robot(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Loads `maps/MAP` and `robots/ROBOT`.
pub fn load(map: &str, robot: &str) -> (Map, Robot) {
    (load_map(map), load_robot(robot))
}

/// The seeded random polygon map of `n` obstacles that the benchmarks and `slimepath generate
/// --obstacles N` use (seed 1), as a world and its start–goal endpoints (free headings).
pub fn generated(n: usize) -> (World, Endpoints) {
    let (bounds, start, goal, shapes) = slimepath::world::generate::generate_polygon_map(n, 1);
    let world = World::new(bounds, shapes).expect("generated maps are valid");
    (world, Endpoints { start, goal, headings: Default::default() })
}

/// A path as `&str`, for argument lists (the repository and the temporary directory have UTF-8
/// paths; a test that needs another name builds its `Command` with `.arg(path)`).
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap_or_else(|| panic!("not UTF-8: {}", p.display()))
}

// ---------------------------------------------------------------------------------------------
// The binary.

/// The `slimepath` binary cargo built for this test run.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_slimepath"))
}

/// `slimepath ARGS…`, run to completion.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap_or_else(|e| panic!("slimepath {}: {e}", args.join(" ")))
}

/// `slimepath plan --map MAP --robot ROBOT EXTRA…`.
pub fn plan_cli(map: &Path, robot: &Path, extra: &[&str]) -> Output {
    bin().arg("plan").arg("--map").arg(map).arg("--robot").arg(robot).args(extra).output().expect("the binary runs")
}

/// `slimepath check --map MAP --robot ROBOT --path PATH`.
pub fn check_cli(map: &Path, robot: &Path, path: &Path) -> Output {
    bin()
        .arg("check")
        .arg("--map")
        .arg(map)
        .arg("--robot")
        .arg(robot)
        .arg("--path")
        .arg(path)
        .output()
        .expect("the binary runs")
}

/// The exit code (-1 for a run ended by a signal), stdout and stderr, for tests that look at
/// all three.
pub fn outcome(o: &Output) -> (i32, String, String) {
    (o.status.code().unwrap_or(-1), stdout(o), stderr(o))
}

/// The exit code; a run ended by a signal fails the test.
pub fn code(o: &Output) -> i32 {
    o.status.code().expect("exited normally, not by a signal")
}

/// What the run printed on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// What the run printed on stdout.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Stdout parsed as JSON.
pub fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

/// The run did not panic: no panic message or backtrace hint on stderr, and not Rust's panic
/// exit code 101. Bad input must give a clear error, never a panic.
pub fn no_panic(o: &Output) {
    let e = stderr(o);
    assert!(!e.contains("panicked") && !e.contains("RUST_BACKTRACE"), "panic: {e}");
    assert_ne!(o.status.code(), Some(101), "exit 101 (a panic): {e}");
}

// ---------------------------------------------------------------------------------------------
// Temporary directories.

/// A fresh directory under the system's temporary directory, removed when dropped, unless the
/// test is panicking: then it is kept, and its path printed, so the files of a failure can be
/// looked at.
///
/// It dereferences to its [`Path`], so `dir.join("plan.json")` and `&dir` as a `&Path` work as
/// with the `PathBuf` the older per-file helpers returned.
#[derive(Debug)]
pub struct TempDir(PathBuf);

impl TempDir {
    /// `slimepath-<test crate>-<name>-<pid>`: the crate name keeps the files of different test
    /// binaries apart, the process id different runs, and `name` the tests of one binary (which
    /// run in parallel threads). A stale directory of the same name is emptied first.
    pub fn new(name: &str) -> TempDir {
        let dir =
            std::env::temp_dir().join(format!("slimepath-{}-{name}-{}", env!("CARGO_CRATE_NAME"), std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        TempDir(dir)
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.0
    }

    /// Writes `text` to `NAME` in the directory and returns its path.
    pub fn write(&self, name: &str, text: impl AsRef<[u8]>) -> PathBuf {
        write(&self.0, name, text)
    }
}

impl Deref for TempDir {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for TempDir {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<OsStr> for TempDir {
    fn as_ref(&self) -> &OsStr {
        self.0.as_os_str()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("kept the failing test's files in {}", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// [`TempDir::new`].
pub fn tmpdir(name: &str) -> TempDir {
    TempDir::new(name)
}

/// Writes `text` to `dir/NAME` and returns its path.
pub fn write(dir: &Path, name: &str, text: impl AsRef<[u8]>) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    p
}

// ---------------------------------------------------------------------------------------------
// Statistics over seeds.

/// What a method did over a range of seeds: how many plans were certified, and the certified
/// lengths in increasing order (m).
///
/// Quality tests assert on these rather than on single seeds, so that a change which moves one
/// seed's answer without making the method worse does not fail them, while a real regression
/// (fewer certified, a longer median) does.
#[derive(Debug, Clone)]
pub struct SeedStats {
    /// Seeds planned.
    pub seeds: usize,
    /// Certified lengths, ascending, m.
    pub lengths: Vec<f64>,
}

impl SeedStats {
    /// Collects the certified lengths of `plans` (one per seed; `None` for a seed whose plan
    /// was not certified).
    pub fn new(certified_lengths: impl IntoIterator<Item = Option<f64>>) -> SeedStats {
        let all: Vec<Option<f64>> = certified_lengths.into_iter().collect();
        let mut lengths: Vec<f64> = all.iter().flatten().copied().collect();
        lengths.sort_by(f64::total_cmp);
        SeedStats { seeds: all.len(), lengths }
    }

    /// Number of certified plans.
    pub fn certified(&self) -> usize {
        self.lengths.len()
    }

    /// The median certified length (the upper median for an even count), m; NaN when none was
    /// certified, which fails every comparison.
    pub fn median(&self) -> f64 {
        self.lengths.get(self.lengths.len() / 2).copied().unwrap_or(f64::NAN)
    }

    /// The shortest certified length, m (NaN when none).
    pub fn best(&self) -> f64 {
        self.lengths.first().copied().unwrap_or(f64::NAN)
    }

    /// The longest certified length, m (NaN when none).
    pub fn worst(&self) -> f64 {
        self.lengths.last().copied().unwrap_or(f64::NAN)
    }
}
