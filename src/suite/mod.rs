//! The heading-constrained benchmark suite (issue 11): a manifest of problems, each a map
//! written by `slimepath generate` and a robot, planned over seeds and tabulated.
//!
//! The manifest (`maps/suite/suite.ron`) is RON; paths are relative to its folder:
//!
//! ```ron
//! (
//!     name: "heading-constrained suite",
//!     // optional: the reference planner's results, `benches/reference/ompl_reference.py --suite`
//!     reference: Some("../../benches/reference/suite.csv"),
//!     problems: [
//!         (
//!             name: "parking-1-car",
//!             map: "parking-1-car.ron",
//!             robot: "../../robots/ackermann-car.urdf",
//!             // the `slimepath generate` flags that wrote the map (kind, seed, lane, ...)
//!             generate: (kind: "parking", seed: 1, lane: Some(4.0)),
//!             // optional, default false: what the robot may do besides driving forward, on
//!             // top of what its URDF's <planner> element allows
//!             reverse: true,
//!             rotate_in_place: false,
//!         ),
//!     ],
//! )
//! ```
//!
//! [`run_suite`] plans every problem with the default method for seeds `0..N`, as
//! `slimepath batch` does for one map, and [`SuiteReport::to_markdown`] gives the table that
//! `slimepath batch --suite` prints and `docs/quality.md` and `docs/performance.md` quote.
//! A problem whose robot plans route first ([`crate::maneuver::plans_route_first`]: it may
//! reverse or turn on the spot ([`Problem::capabilities`]), or it has a curvature limit and a
//! fixed end heading, as every problem of both suites does) is planned route first, then by
//! the forward planner when that leaves it to it, as `slimepath plan` plans it ([`plan_problem`]
//! calls the same [`crate::maneuver::plan_pipeline`]); issue 12's suite, `maps/reverse/suite.ron`, is made of robots that
//! may reverse.
//! A problem's map and its `generate` entry must agree: [`map_text`] of the entry is the map
//! file, byte for byte (the suite's tests check every one), so the manifest alone regenerates
//! the suite (`maps/suite/generate.sh`).

use crate::error::{Error, Result};
use crate::geometry::Real;
use crate::io::{map, urdf};
use crate::maneuver::{plan_pipeline, AnyPlan, Capabilities, PlannedSegment, Stage, StageResult};
use crate::planner::PlannerConfig;
use crate::search::{SearchStop, SearchSummary};
use crate::world::generate::{self, MapKind, MapSpec};
use serde::Deserialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Largest manifest accepted, bytes (a wrong path should not be read whole).
pub const MAX_MANIFEST_BYTES: u64 = 1024 * 1024;

/// The text `slimepath generate` writes for `spec`: a comment with the command that
/// regenerates it, then the map in the schema of [`crate::io::map`].
///
/// # Errors
/// As [`generate::generate`].
pub fn map_text(spec: &MapSpec) -> Result<String> {
    let g = generate::generate(spec)?;
    let body = map::to_ron_string(&g.name, &g.bounds, g.start, g.goal, (g.start_heading, g.goal_heading), &g.obstacles);
    Ok(format!("// Written by `slimepath generate {}`.\n{body}", generate_flags(spec)))
}

/// `spec` as `slimepath generate` flags (without `--out`), defaults left out.
pub fn generate_flags(spec: &MapSpec) -> String {
    let mut s = format!("--kind {} --seed {}", spec.kind, spec.seed);
    if let Some(l) = spec.lane {
        let _ = write!(s, " --lane {l}");
    }
    if let Some(n) = spec.obstacles {
        let _ = write!(s, " --obstacles {n}");
    }
    if spec.free_goal_heading {
        s.push_str(" --free-goal-heading");
    }
    s
}

// ---------------------------------------------------------------------------------------------
// The manifest.

/// The manifest as written (the schema in the module docs); [`load_suite`] checks it and
/// resolves its paths into a [`Suite`]. Unknown fields are refused, so a misspelt optional
/// field is an error rather than a silent default.
#[derive(Deserialize)]
#[serde(rename = "Suite", deny_unknown_fields)]
struct ManifestFile {
    /// The suite's name.
    name: String,
    /// The reference planner's CSV, relative to the manifest's folder.
    #[serde(default)]
    reference: Option<String>,
    /// The problems, in table order.
    problems: Vec<ProblemFile>,
}

/// One problem as written: names and paths relative to the manifest, and what the robot may
/// do besides driving forward.
#[derive(Deserialize)]
#[serde(rename = "Problem", deny_unknown_fields)]
struct ProblemFile {
    /// The problem's name (its row in the table).
    name: String,
    /// The map file.
    map: String,
    /// The robot's URDF.
    robot: String,
    /// The `slimepath generate` settings that wrote the map.
    generate: GenerateFile,
    #[serde(default)]
    reverse: bool,
    #[serde(default)]
    rotate_in_place: bool,
}

/// A problem's `generate` entry: the fields of [`MapSpec`], the kind by its
/// `slimepath generate --kind` name.
#[derive(Deserialize)]
#[serde(rename = "Generate", deny_unknown_fields)]
struct GenerateFile {
    /// The kind's name, e.g. `parking`.
    kind: String,
    seed: u64,
    #[serde(default)]
    lane: Option<Real>,
    #[serde(default)]
    obstacles: Option<usize>,
    #[serde(default)]
    free_goal_heading: bool,
}

/// A loaded manifest.
#[derive(Debug, Clone)]
pub struct Suite {
    /// The suite's name.
    pub name: String,
    /// The manifest file.
    pub path: PathBuf,
    /// The reference planner's results (a CSV, see [`load_reference`]), when the manifest
    /// names one.
    pub reference: Option<PathBuf>,
    /// The problems, in the manifest's order.
    pub problems: Vec<Problem>,
}

/// One problem of a suite: a generated map and a robot.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Unique name (`KIND-SEED-ROBOT`).
    pub name: String,
    /// The map file.
    pub map: PathBuf,
    /// The robot file.
    pub robot: PathBuf,
    /// The `slimepath generate` settings that wrote the map.
    pub spec: MapSpec,
    /// What the robot may do besides driving forward, from the manifest (`reverse`,
    /// `rotate_in_place`, both false unless given); the robot's own URDF flags are added to
    /// these when it is planned.
    pub capabilities: Capabilities,
}

/// Reads a suite manifest; the maps and robots it names are read only when planned.
///
/// # Errors
/// [`Error::Read`] when the file cannot be read, [`Error::Syntax`] for RON it cannot parse,
/// and [`Error::Invalid`] for a file over [`MAX_MANIFEST_BYTES`], a repeated or empty problem
/// name, an unknown kind or a generate entry that [`generate::generate`] refuses.
pub fn load_suite(path: &Path) -> Result<Suite> {
    let read_error = |source| Error::Read { path: path.to_path_buf(), source };
    let size = std::fs::metadata(path).map_err(read_error)?.len();
    let invalid =
        |item: String, message: String| Error::Invalid { path: path.to_path_buf(), location: None, item, message };
    if size > MAX_MANIFEST_BYTES {
        return Err(invalid(
            "file".into(),
            format!("{size} bytes, more than the {MAX_MANIFEST_BYTES} a manifest may have"),
        ));
    }
    let text = std::fs::read_to_string(path).map_err(read_error)?;
    let file: ManifestFile = ron::from_str(&text).map_err(|e| Error::Syntax {
        path: path.to_path_buf(),
        location: Some(crate::error::Location { line: e.span.start.line, column: e.span.start.col }),
        message: e.code.to_string(),
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut seen = std::collections::HashSet::new();
    let mut problems = Vec::with_capacity(file.problems.len());
    for (i, p) in file.problems.into_iter().enumerate() {
        let item = format!("problem {i} ({:?})", p.name);
        if p.name.is_empty() || !seen.insert(p.name.clone()) {
            return Err(invalid(item, "names must be unique and non-empty".into()));
        }
        let g = p.generate;
        let kind = MapKind::from_name(&g.kind).map_err(|e| invalid(item.clone(), e.to_string()))?;
        let spec = MapSpec {
            kind,
            seed: g.seed,
            obstacles: g.obstacles,
            lane: g.lane,
            free_goal_heading: g.free_goal_heading,
        };
        // Refuse an entry `generate` would refuse now, not when the suite is regenerated
        // (generating is cheap: milliseconds for the suite's maps).
        generate::generate(&spec).map_err(|e| invalid(item.clone(), format!("generate: {e}")))?;
        let capabilities = Capabilities { reverse: p.reverse, rotate_in_place: p.rotate_in_place };
        problems.push(Problem { name: p.name, map: dir.join(p.map), robot: dir.join(p.robot), spec, capabilities });
    }
    Ok(Suite { name: file.name, path: path.to_path_buf(), reference: file.reference.map(|r| dir.join(r)), problems })
}

// ---------------------------------------------------------------------------------------------
// Planning.

/// Which planner gave a [`Run`] its path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlannedBy {
    /// The forward planner, for a robot that can only drive forward.
    Forward,
    /// Route first ([`crate::maneuver::plan_maneuvers`]) or the route fallback
    /// ([`crate::maneuver::rescue_with_route`]): segments with cusps or turns on the spot.
    Maneuvers,
    /// The forward planner, because the best route route first's search found needs no
    /// reversing or turning ([`crate::maneuver::Maneuvers::Forward`]).
    ForwardRoute,
    /// The forward planner, because route first's search found no route at all
    /// ([`crate::maneuver::Maneuvers::NoRoute`]); the run's `route_search` is that search's.
    NoRoute,
    /// Route first or the route fallback, for a route that drives forward only: one run, the
    /// search's arcs or the smooth curve that certifies shorter
    /// ([`crate::maneuver::plans_route_first`]).
    Route,
    /// The forward planner, because not every segment of route first's plan certified; the
    /// run's `route_search` is route first's search. When the forward path does not certify
    /// either (nor the route fallback), it is still the run's path
    /// ([`crate::maneuver::plan_pipeline`] says why).
    ForwardRescue,
}

impl PlannedBy {
    /// A short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            PlannedBy::Forward => "forward",
            PlannedBy::Maneuvers => "maneuvers",
            PlannedBy::ForwardRoute => "forward route",
            PlannedBy::NoRoute => "no route",
            PlannedBy::ForwardRescue => "forward rescue",
            PlannedBy::Route => "route",
        }
    }
}

/// One plan of a problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The planner's seed.
    pub seed: u64,
    /// Certified feasible: every curve on the continuous curve, every turn on the spot over its
    /// whole angle.
    pub feasible: bool,
    /// Length driven along the returned path, m, forward and reverse (certified only when
    /// `feasible`).
    pub length: Real,
    /// Wall time of the plan, s (with [`PlannedBy::ForwardRoute`] and [`PlannedBy::NoRoute`],
    /// the maneuver planner's time and the forward planner's).
    pub time_s: Real,
    /// What the Hybrid-A* route search did, when it ran.
    pub route_search: Option<SearchSummary>,
    /// Which planner gave the path.
    pub planned_by: PlannedBy,
    /// Changes of gear (0 unless [`PlannedBy::Maneuvers`]).
    pub cusps: usize,
    /// Turns on the spot.
    pub spins: usize,
    /// Length driven in reverse, m.
    pub reverse_length: Real,
}

/// Plans one problem for one seed as `slimepath plan` does: [`plan_pipeline`] (route first,
/// then the forward planner, then the route fallback), recording which stage gave the path
/// ([`PlannedBy`]) and the route search behind it
/// ([`crate::maneuver::PlanOutcome::route_search`]). When no stage
/// certifies, the run is the forward planner's attempt, as for `plan`.
///
/// # Errors
/// As [`plan_pipeline`] (an invalid configuration, an endpoint the robot does not fit at).
pub fn plan_problem(map: &map::Map, robot: &crate::robot::Robot, config: &PlannerConfig) -> Result<Run> {
    let outcome = plan_pipeline(&map.world, robot, map.endpoints(), config, None)?;
    let time_s = outcome.provenance.time.as_secs_f64();
    let route_search = outcome.route_search().cloned();
    let plan = match outcome.plan {
        AnyPlan::Maneuvers(plan) => return Ok(maneuver_run(&plan, config.seed, time_s)),
        AnyPlan::Forward(plan) => plan,
    };
    // Why the forward planner planned: what route first gave, if it ran.
    let route_first = outcome.provenance.attempt(Stage::RouteFirst).map(|a| &a.result);
    let planned_by = match route_first {
        None => PlannedBy::Forward,
        Some(StageResult::LeftToForward) => PlannedBy::ForwardRoute,
        Some(StageResult::NoRoute) => PlannedBy::NoRoute,
        Some(_) => PlannedBy::ForwardRescue,
    };
    Ok(Run {
        seed: config.seed,
        feasible: plan.feasible(),
        length: plan.certificate.length,
        // A forward-only robot's time is the plan's own, as before maneuvers existed.
        time_s: if planned_by == PlannedBy::Forward { plan.planning_time.as_secs_f64() } else { time_s },
        route_search,
        planned_by,
        cusps: 0,
        spins: 0,
        reverse_length: 0.0,
    })
}

/// The [`Run`] of a maneuver plan that took `time_s` s.
fn maneuver_run(plan: &crate::maneuver::ManeuverPlan, seed: u64, time_s: Real) -> Run {
    Run {
        seed,
        feasible: plan.feasible(),
        length: plan.length(),
        time_s,
        route_search: Some(plan.route_search.clone()),
        planned_by: if plan.segments.len() == 1 { PlannedBy::Route } else { PlannedBy::Maneuvers },
        cusps: plan.cusps(),
        spins: plan.segments.iter().filter(|s| matches!(s, PlannedSegment::Spin { .. })).count(),
        reverse_length: plan.reverse_length(),
    }
}

/// Every run of one problem.
#[derive(Debug, Clone)]
pub struct ProblemReport {
    /// The problem's name.
    pub name: String,
    /// Its map's kind.
    pub kind: MapKind,
    /// The robot file's stem (`ackermann-car`).
    pub robot: String,
    /// What the robot was allowed besides driving forward (manifest and URDF together).
    pub capabilities: Capabilities,
    /// One run per seed, in seed order.
    pub runs: Vec<Run>,
}

/// The `q` quantile of sorted `v` by nearest rank, as `slimepath batch` reports it (the median
/// of an even count is the upper middle value); `None` when `v` is empty.
fn quantile(v: &[Real], q: Real) -> Option<Real> {
    (!v.is_empty()).then(|| v[((v.len() as Real * q) as usize).min(v.len() - 1)])
}

/// `v` in increasing order (NaN last, by [`Real::total_cmp`]), for [`quantile`].
fn sorted(mut v: Vec<Real>) -> Vec<Real> {
    v.sort_by(Real::total_cmp);
    v
}

impl ProblemReport {
    /// Runs certified feasible.
    pub fn certified(&self) -> usize {
        self.runs.iter().filter(|r| r.feasible).count()
    }

    /// Median length of the certified runs, m.
    pub fn median_length(&self) -> Option<Real> {
        quantile(&sorted(self.runs.iter().filter(|r| r.feasible).map(|r| r.length).collect()), 0.5)
    }

    /// Median plan time over all runs, s.
    pub fn median_time(&self) -> Option<Real> {
        quantile(&sorted(self.runs.iter().map(|r| r.time_s).collect()), 0.5)
    }

    /// Longest plan time, s.
    pub fn max_time(&self) -> Option<Real> {
        sorted(self.runs.iter().map(|r| r.time_s).collect()).last().copied()
    }

    /// Median cusps and median turns on the spot of the certified runs.
    pub fn median_maneuvers(&self) -> Option<(usize, usize)> {
        let certified: Vec<&Run> = self.runs.iter().filter(|r| r.feasible).collect();
        let median = |mut v: Vec<usize>| {
            v.sort_unstable();
            v[(v.len() / 2).min(v.len() - 1)]
        };
        (!certified.is_empty()).then(|| {
            (median(certified.iter().map(|r| r.cusps).collect()), median(certified.iter().map(|r| r.spins).collect()))
        })
    }

    /// Which planners gave the paths, with their counts when they differ: `maneuvers`,
    /// `forward route`, `no route 2, maneuvers 1`.
    pub fn planned_by(&self) -> String {
        let mut seen: Vec<(PlannedBy, usize)> = Vec::new();
        for r in &self.runs {
            match seen.iter_mut().find(|(p, _)| *p == r.planned_by) {
                Some((_, n)) => *n += 1,
                None => seen.push((r.planned_by, 1)),
            }
        }
        match seen.as_slice() {
            [(p, _)] => p.name().to_string(),
            _ => seen.iter().map(|(p, n)| format!("{} {n}", p.name())).collect::<Vec<_>>().join(", "),
        }
    }

    /// The route search in a few words: its stop reason, expansions and route length (of the
    /// first run; the search does not depend on the seed), or every stop reason seen when the
    /// runs disagree (a time limit can make them).
    pub fn route_summary(&self) -> String {
        let searches: Vec<&SearchSummary> = self.runs.iter().filter_map(|r| r.route_search.as_ref()).collect();
        let Some(first) = searches.first() else {
            return "did not run".into();
        };
        let name = |s: SearchStop| serde_json::to_value(s).ok().and_then(|v| v.as_str().map(String::from));
        let mut stops: Vec<String> = Vec::new();
        for s in &searches {
            let n = name(s.stop).unwrap_or_else(|| format!("{:?}", s.stop));
            if !stops.contains(&n) {
                stops.push(n);
            }
        }
        let times = sorted(searches.iter().map(|s| s.time_s).collect());
        let mut out = format!("{}, {} expansions", stops.join(" / "), first.expansions);
        if let Some(l) = first.length {
            let _ = write!(out, ", route {l:.2} m");
        }
        if first.cusps > 0 {
            let _ = write!(out, ", {} cusp{}", first.cusps, if first.cusps == 1 { "" } else { "s" });
        }
        if let Some(t) = quantile(&times, 0.5) {
            let _ = write!(out, ", {t:.2} s");
        }
        out
    }
}

/// The robot of `problem`, loaded, with the manifest's capabilities added to its URDF's.
///
/// # Errors
/// As [`urdf::load_robot_with`].
pub fn load_problem_robot(problem: &Problem, options: &urdf::UrdfOptions) -> Result<crate::robot::Robot> {
    let mut robot = urdf::load_robot_with(&problem.robot, options)?;
    robot.capabilities.reverse |= problem.capabilities.reverse;
    robot.capabilities.rotate_in_place |= problem.capabilities.rotate_in_place;
    Ok(robot)
}

/// Plans `problem` for seeds `0..seeds` with the default method (what `slimepath plan` does,
/// see [`plan_problem`]).
///
/// # Errors
/// Errors loading the map or robot, and [`Error::Endpoint`] when the robot does not fit at the
/// start or goal, each with the problem's name in the message.
///
/// With `full_lock_length` (m), a curvature-limited robot without a sharpness limit of its own
/// gets σ_max = κ_max / `full_lock_length` (a full-lock transition in that many metres), as
/// issue 21's targets set it for every robot of the suite.
pub fn run_problem(
    problem: &Problem,
    seeds: u64,
    options: &urdf::UrdfOptions,
    full_lock_length: Option<Real>,
) -> Result<ProblemReport> {
    let m = map::load_map(&problem.map)?;
    let mut robot = load_problem_robot(problem, options)?;
    if let (None, Some(kappa), Some(length)) = (robot.max_sharpness, robot.max_curvature, full_lock_length) {
        robot.max_sharpness = Some(kappa / length);
        robot.sharpness_source = crate::robot::SharpnessSource::Override;
    }
    let mut runs = Vec::with_capacity(seeds as usize);
    for seed in 0..seeds {
        let config = PlannerConfig { seed, ..Default::default() };
        let run = plan_problem(&m, &robot, &config).map_err(|e| match e {
            Error::Endpoint { which, x, y, message } => {
                Error::Endpoint { which, x, y, message: format!("{message} (suite problem {})", problem.name) }
            }
            e => e,
        })?;
        runs.push(run);
    }
    let name = problem.robot.file_stem().map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    Ok(ProblemReport {
        name: problem.name.clone(),
        kind: problem.spec.kind,
        robot: name,
        capabilities: robot.capabilities,
        runs,
    })
}

/// Every problem of a suite, planned with [`run_problem`].
#[derive(Debug, Clone)]
pub struct SuiteReport {
    /// The suite's name.
    pub name: String,
    /// Seeds per problem.
    pub seeds: u64,
    /// One report per problem, in the manifest's order.
    pub problems: Vec<ProblemReport>,
}

/// Plans every problem of `suite` (see [`run_problem`]), calling `progress` after each.
///
/// # Errors
/// As [`run_problem`].
pub fn run_suite(
    suite: &Suite,
    seeds: u64,
    options: &urdf::UrdfOptions,
    full_lock_length: Option<Real>,
    progress: &mut dyn FnMut(&ProblemReport),
) -> Result<SuiteReport> {
    let mut problems = Vec::with_capacity(suite.problems.len());
    for p in &suite.problems {
        let report = run_problem(p, seeds, options, full_lock_length)?;
        progress(&report);
        problems.push(report);
    }
    Ok(SuiteReport { name: suite.name.clone(), seeds, problems })
}

/// `slimepath batch --suite`: loads the manifest at `path`, plans every problem for seeds
/// `0..seeds` ([`run_suite`]) and returns [`SuiteReport::to_markdown`], against the manifest's
/// reference when its file exists (it is written separately, by the reference script).
///
/// # Errors
/// As [`load_suite`], [`run_suite`] and [`load_reference`].
pub fn run_suite_table(
    path: &Path,
    seeds: u64,
    options: &urdf::UrdfOptions,
    full_lock_length: Option<Real>,
    progress: &mut dyn FnMut(&ProblemReport),
) -> Result<String> {
    let suite = load_suite(path)?;
    let report = run_suite(&suite, seeds, options, full_lock_length, progress)?;
    // Read after planning, so a reference run that finishes meanwhile is included.
    let reference = match &suite.reference {
        Some(r) if r.exists() => Some(load_reference(r)?),
        _ => None,
    };
    Ok(report.to_markdown(reference.as_ref()))
}

// ---------------------------------------------------------------------------------------------
// The reference and the table.

/// The reference planner's result on one problem (a row of `ompl_reference.py --suite`'s CSV).
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceRow {
    /// Runs that found an exact solution.
    pub solved: usize,
    /// Runs made.
    pub runs: usize,
    /// Median length of the solved runs, m.
    pub median_length: Option<Real>,
    /// Runs solved and made by the forward-only variant of the reference (BIT* on Dubins
    /// curves), from the optional columns `dubins_solved` and `dubins_runs` (the reversing
    /// suite's reference has them).
    pub forward_only: Option<(usize, usize)>,
}

/// Reads the reference CSV: a header naming at least `problem`, `solved`, `runs` and
/// `median_length_m` (empty when nothing was solved), optionally `dubins_solved` and
/// `dubins_runs` (both or neither), then one row per problem.
///
/// # Errors
/// [`Error::Read`] when the file cannot be read, [`Error::Invalid`] for a missing column or a
/// field that is not a number.
pub fn load_reference(path: &Path) -> Result<HashMap<String, ReferenceRow>> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Read { path: path.to_path_buf(), source })?;
    let invalid = |line: usize, message: String| Error::Invalid {
        path: path.to_path_buf(),
        location: Some(crate::error::Location { line, column: 1 }),
        item: "reference CSV".into(),
        message,
    };
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').map(str::trim).collect();
    let column =
        |name: &str| header.iter().position(|h| *h == name).ok_or_else(|| invalid(1, format!("no column '{name}'")));
    let (c_name, c_solved, c_runs, c_length) =
        (column("problem")?, column("solved")?, column("runs")?, column("median_length_m")?);
    let c_forward = match (column("dubins_solved"), column("dubins_runs")) {
        (Ok(solved), Ok(runs)) => Some((solved, runs)),
        (Err(_), Err(_)) => None,
        (Err(e), Ok(_)) | (Ok(_), Err(e)) => return Err(e),
    };
    let mut rows = HashMap::new();
    for (i, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let field = |c: usize| f.get(c).copied().unwrap_or("");
        let count =
            |c: usize| field(c).parse::<usize>().map_err(|_| invalid(i + 2, format!("'{}' is not a count", field(c))));
        let median_length = match field(c_length) {
            "" => None,
            s => Some(s.parse::<Real>().map_err(|_| invalid(i + 2, format!("'{s}' is not a length")))?),
        };
        let forward_only = match c_forward {
            Some((solved, runs)) => Some((count(solved)?, count(runs)?)),
            None => None,
        };
        rows.insert(
            field(c_name).to_string(),
            ReferenceRow { solved: count(c_solved)?, runs: count(c_runs)?, median_length, forward_only },
        );
    }
    Ok(rows)
}

impl SuiteReport {
    /// Problems with at least one certified run.
    pub fn certified_problems(&self) -> usize {
        self.problems.iter().filter(|p| p.certified() > 0).count()
    }

    /// Median over the problems of their median plan times, s.
    pub fn median_time(&self) -> Option<Real> {
        quantile(&sorted(self.problems.iter().filter_map(ProblemReport::median_time).collect()), 0.5)
    }

    /// The markdown table `slimepath batch --suite` prints: per problem the certified count,
    /// the median certified length against the reference's median, the median and longest plan
    /// time and the route search; then a summary line. When a problem's robot may reverse or
    /// turn on the spot, three more columns follow the comparison: how often the forward-only
    /// reference solved it, the median cusps and turns on the spot of the certified runs, and
    /// which planner gave the paths ([`ProblemReport::planned_by`]).
    pub fn to_markdown(&self, reference: Option<&HashMap<String, ReferenceRow>>) -> String {
        let mut out = String::new();
        let maneuvers = self.problems.iter().any(|p| p.capabilities.any());
        let (extra_head, extra_rule) = if maneuvers {
            (" forward-only reference solved | cusps, spins | planned by |", "---|---|---|")
        } else {
            ("", "")
        };
        let _ = writeln!(
            out,
            "| problem | robot | certified | median length (m) | reference median (m), solved | vs reference |{extra_head} median time (s) | max time (s) | route search |"
        );
        let _ = writeln!(out, "|---|---|---|---|---|---|{extra_rule}---|---|---|");
        let mut within = (0, 0);
        for p in &self.problems {
            let length = p.median_length();
            let r = reference.and_then(|r| r.get(&p.name));
            let reference_cell = match r {
                None => "–".to_string(),
                Some(r) => match r.median_length {
                    Some(l) => format!("{l:.2}, {}/{}", r.solved, r.runs),
                    None => format!("none, {}/{}", r.solved, r.runs),
                },
            };
            let versus = match (length, r.and_then(|r| r.median_length)) {
                (Some(l), Some(rl)) => {
                    within.1 += 1;
                    if l <= rl {
                        within.0 += 1;
                    }
                    format!("{:+.1} %", 100.0 * (l / rl - 1.0))
                }
                _ => "–".to_string(),
            };
            let opt = |v: Option<Real>, digits: usize| v.map_or_else(|| "–".to_string(), |v| format!("{v:.digits$}"));
            let extra = if maneuvers {
                let forward = match r.and_then(|r| r.forward_only) {
                    Some((solved, runs)) => format!("{solved}/{runs}"),
                    None => "–".into(),
                };
                let counts = p.median_maneuvers().map_or_else(|| "–".into(), |(c, s)| format!("{c}, {s}"));
                format!(" {forward} | {counts} | {} |", p.planned_by())
            } else {
                String::new()
            };
            let _ = writeln!(
                out,
                "| {} | {} | {}/{} | {} | {} | {} |{extra} {} | {} | {} |",
                p.name,
                p.robot,
                p.certified(),
                p.runs.len(),
                opt(length, 2),
                reference_cell,
                versus,
                opt(p.median_time(), 2),
                opt(p.max_time(), 2),
                p.route_summary()
            );
        }
        let _ = writeln!(out);
        let _ = write!(
            out,
            "{} of {} problems certified in at least one of {} seeds; median plan time {} s",
            self.certified_problems(),
            self.problems.len(),
            self.seeds,
            self.median_time().map_or_else(|| "–".into(), |t| format!("{t:.2}"))
        );
        if reference.is_some() {
            let _ = write!(out, "; median length at most the reference's on {} of {} compared", within.0, within.1);
        }
        out.push('\n');
        out
    }
}

#[cfg(test)]
mod tests;
