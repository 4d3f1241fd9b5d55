//! `slimepath plan`: flags to a [`PlannerConfig`], a plan, its outputs and a one-line summary.
//!
//! The order matters for the user: every flag is checked before any file is read, and every
//! output path before any planning, so a typo costs nothing. Planning itself is
//! [`slimepath::maneuver::plan_pipeline`] (route first, the forward planner, the route
//! fallback), as for `batch` and the suite; this module only watches it (a progress bar on a
//! terminal) and writes what it returns: the JSON report or another format to `--out`, and pictures to
//! `--svg`, `--profile` and `--history`.
//!
//! # What is written
//!
//! - `--out FILE`: the format from `--format`, else from the extension. `.json` is the full
//!   report ([`PlanReport`]: verdict, length, curvature, clearance, the runs, the nodes and 5 cm
//!   samples), which `check` reads back bit for bit; `.csv` the samples
//!   `s,x,y,theta,kappa,dkappa`; `.yaml` a nav_msgs/Path in `--frame-id`; `.geojson` a
//!   LineString feature.
//! - `--svg`: the map, the path and the footprint along it; `--profile`: curvature against
//!   ±κ_max, its rate dκ/ds against ±σ_max and clearance along the path (for every plan,
//!   segmented and route-first ones included); `--history`: each run's convergence (forward
//!   plans only: a route-first plan has no optimizer runs).
//!
//! Every file is written atomically (a temporary file renamed over the target), so an
//! interrupted run never leaves half a file. The best attempt is written even when it is not
//! feasible, with `"feasible": false`: it shows where the planner got stuck. When no stage
//! certifies, that is the forward planner's attempt, for every robot (the pipeline's rule, so
//! `batch --per-seed` reports the same length).
//!
//! # Seeds and threads
//!
//! Without `--seed`, one is taken from the clock and printed, so any run can be repeated.
//! `--threads N` (or `--parallel`) evaluates populations on several cores; the plan is the
//! same bit for bit whatever the thread count.
//!
//! # Exit codes
//!
//! 0 feasible, 5 not feasible within the budget (with the reason, and the route search's
//! when it found no route), 2 for a bad flag, 3 for a bad file, 4 for a start or goal in
//! collision (naming the map, the flags that moved the endpoints and the padding).

use super::args::{
    apply_padding, float_in_range, in_range, limits, load_robot, method_flag, num, optional_pose, thread_count,
    CollisionArg, KnotsArg, PoseFlag,
};
use super::{code_of, Failure};
use anyhow::Context as _;
use clap::{Args, ValueEnum};
use slimepath::cost::ObjectiveConfig;
use slimepath::io::{map, urdf};
use slimepath::maneuver::{AnyPlan, Attempt, PipelineEvent, PlanOutcome, Stage, StageResult};
use slimepath::output::{self, PlanReport};
use slimepath::planner::{Method, Plan, PlannerConfig};
use slimepath::robot::{CurvatureSource, Robot, SharpnessSource};
use slimepath::search::{ManeuverPenalties, SearchStop};
use slimepath::task::Map;
use slimepath::Error;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The arguments of `slimepath plan`.
#[derive(Args)]
pub(super) struct PlanArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Planning procedure (see `--help` for names).
    #[arg(long, default_value = "slimepath", long_help = format!("Planning procedure: {}", Method::NAMES.join(", ")))]
    method: String,
    /// Seed; without it one is picked and reported, so any run can be repeated.
    #[arg(long, allow_hyphen_values = true)]
    seed: Option<u64>,
    /// Iterations T of every optimizer run (default: the paper's per procedure).
    #[arg(long, allow_hyphen_values = true)]
    iterations: Option<usize>,
    /// Population size N.
    #[arg(long, default_value_t = 20, allow_hyphen_values = true)]
    population: usize,
    /// Wall-clock budget, s; the best result so far is returned [default: 60, far above every
    /// suite success (the slowest takes about 5 s)]
    #[arg(long, allow_hyphen_values = true)]
    time_limit: Option<f64>,
    /// Objective samples n_s.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    samples: usize,
    /// Knot spacing.
    #[arg(long, value_enum, default_value = "uniform")]
    knots: KnotsArg,
    /// Collision term the optimizer sees (certification is always continuous).
    #[arg(long, value_enum, default_value = "swept")]
    collision: CollisionArg,
    /// Largest node count for adaptive insertion.
    #[arg(long, default_value_t = 4, allow_hyphen_values = true)]
    max_nodes: usize,
    /// Evaluate populations on all cores (same result as serial).
    #[arg(long)]
    parallel: bool,
    /// Threads for parallel evaluation (implies --parallel when above 1; the result does not
    /// depend on it).
    #[arg(long, allow_hyphen_values = true)]
    threads: Option<usize>,
    /// Override the robot's curvature limit, 1/m.
    #[arg(long, allow_hyphen_values = true)]
    max_curvature: Option<f64>,
    /// Override the robot's sharpness limit σ_max, 1/m²: the most the curvature may change per
    /// metre driven, |dκ/ds| ≤ σ_max (as URDF <planner><max_sharpness value=".."/>).
    #[arg(long, allow_hyphen_values = true)]
    max_sharpness: Option<f64>,
    /// Start "x,y" or "x,y,yaw" (m, m, rad), instead of the map's (its heading is then free
    /// unless given).
    #[arg(long, allow_hyphen_values = true)]
    start: Option<String>,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad), instead of the map's.
    #[arg(long, allow_hyphen_values = true)]
    goal: Option<String>,
    /// Keep the footprint at least this far from every obstacle and the map edge, m: the
    /// footprint is grown by it before planning and certification (Nav2's
    /// footprint_padding). The certificate is then for the padded footprint.
    #[arg(long, allow_hyphen_values = true)]
    padding: Option<f64>,
    /// Write the plan to FILE; the format follows --format, else the extension: .json (the
    /// full report), .csv (samples s,x,y,theta,kappa), .yaml/.yml (nav_msgs/Path),
    /// .geojson (a LineString feature).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Format of --out (default: from its extension).
    #[arg(long, value_enum)]
    format: Option<OutFormat>,
    /// frame_id of a nav-path output.
    #[arg(long, default_value = "map")]
    frame_id: String,
    /// Draw the map, path and footprint to FILE.svg.
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Draw the convergence history to FILE.svg.
    #[arg(long)]
    history: Option<PathBuf>,
    /// Draw curvature, its rate dκ/ds and clearance along the path to FILE.svg.
    #[arg(long)]
    profile: Option<PathBuf>,
    /// The robot may drive backwards (as URDF <planner><reverse value="true"/>): the plan may
    /// have cusps.
    #[arg(long)]
    reverse: bool,
    /// The robot may turn on the spot (as URDF <planner><rotate_in_place value="true"/>).
    #[arg(long)]
    rotate_in_place: bool,
    /// Multiplier on reverse length in the route search (Smac's reverse_penalty), at least 1.
    #[arg(long, value_name = "FACTOR", default_value_t = ManeuverPenalties::default().reverse)]
    reverse_penalty: f64,
    /// Cost of each change between forward and reverse in the route search, m.
    #[arg(long, value_name = "M", default_value_t = ManeuverPenalties::default().cusp)]
    cusp_penalty: f64,
    /// Cost per radian turned on the spot in the route search, m/rad.
    #[arg(long, value_name = "M_PER_RAD", default_value_t = ManeuverPenalties::default().spin)]
    spin_penalty: f64,
    /// For a curvature-limited robot with a fixed start or goal heading, whose answer is the
    /// route search's own pieces: also refine the route into a smooth curve (the C2 spline) and
    /// keep it when it certifies shorter (with a sharpness limit: its |dκ/ds| too). About
    /// 0.1-0.2 s more for a robot with a sharpness limit (a budget of evaluations), seconds for
    /// one without.
    #[arg(long)]
    smooth_route: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// Formats of `plan --out`.
#[derive(Clone, Copy, Debug, PartialEq, ValueEnum)]
pub(super) enum OutFormat {
    /// The full report (the JSON contract).
    Json,
    /// Samples: s,x,y,theta,kappa.
    Csv,
    /// nav_msgs/Path as YAML.
    NavPath,
    /// A GeoJSON LineString feature.
    Geojson,
}

impl OutFormat {
    /// The format a file name's extension asks for, if it is one of ours.
    fn from_extension(path: &Path) -> Option<OutFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "json" => Some(OutFormat::Json),
            "csv" => Some(OutFormat::Csv),
            "yaml" | "yml" => Some(OutFormat::NavPath),
            "geojson" => Some(OutFormat::Geojson),
            _ => None,
        }
    }
}

/// Whether `id` is a ROS frame id slimepath writes: `[A-Za-z_/][A-Za-z0-9_/]*` (the ROS 1 graph
/// resource name rule, which TF2 and Nav2 frame names follow). Anything else is refused rather
/// than quoted, so the nav_msgs YAML never needs escaping.
fn is_ros_frame_id(id: &str) -> bool {
    let mut chars = id.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '/')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '/')
}

/// The flags of `plan` once checked: what the rest of the command needs in typed form.
struct Flags {
    /// `--method`.
    method: Method,
    /// `--time-limit`, checked.
    time_limit: Option<Duration>,
    /// `--start`, parsed: replaces the map's start (and its heading).
    start: Option<PoseFlag>,
    /// `--goal`, parsed.
    goal: Option<PoseFlag>,
    /// Evaluate populations in parallel (`--parallel`, or `--threads` above 1).
    parallel: bool,
    /// The format of `--out`.
    out_format: OutFormat,
}

/// `slimepath plan`: checks the flags and outputs, loads the task, plans, writes and
/// summarises. Exit 0 when the plan is certified feasible, 5 when it is not.
pub(super) fn run(args: PlanArgs, robot_options: &urdf::UrdfOptions) -> Result<u8, Failure> {
    let flags = check_flags(&args)?;
    let (m, r, padding) = load_task(&args, &flags, robot_options)?;
    let seed = args.seed.unwrap_or_else(clock_seed);
    let config = planner_config(&args, &flags, seed);
    if !args.quiet {
        // The sharpness only when there is one, so a robot without it prints what it always did.
        let sharpness =
            if r.max_sharpness.is_some() { format!("; {}", urdf::describe_sharpness(&r)) } else { String::new() };
        eprintln!("map {}: {} obstacles; robot {}{sharpness}", m.name, m.world.obstacles().len(), urdf::describe(&r));
        eprintln!("method {}, seed {seed}", flags.method.name());
    }
    let outcome = plan_with_progress(&m, &r, &config, args.quiet).map_err(|e| endpoint_context(e, &args, padding))?;
    let spent = outcome.provenance.time;
    let code = match outcome.plan {
        AnyPlan::Maneuvers(plan) => {
            let outputs = super::maneuver::Outputs {
                out: args.out.as_deref().map(|o| (o, flags.out_format)),
                svg: args.svg.as_deref(),
                profile: args.profile.as_deref(),
                history: args.history.is_some(),
                frame_id: &args.frame_id,
                files: (&args.map, &args.robot),
            };
            super::maneuver::finish(&plan, &m, &r, seed, padding, &outputs)?
        }
        AnyPlan::Forward(plan) => {
            write_outputs(&args, flags.out_format, &plan, (&m, &r), padding)?;
            summarise(&plan, &r, &m, seed)
        }
    };
    // The planner stops at 95 % of its limit to certify what it has, so a failure past that
    // mark is the default budget's doing, and the user should know it can be raised.
    if code == 5 && args.time_limit.is_none() && spent.as_secs_f64() >= 0.95 * limits::DEFAULT_TIME_LIMIT {
        eprintln!(
            "note: planning stopped at the default budget of {} s; --time-limit sets another",
            limits::DEFAULT_TIME_LIMIT
        );
    }
    Ok(code)
}

/// Every flag, in the order the user reads them, then the outputs: nothing is read or
/// planned yet. Starts the thread pool when `--threads` asks for one (once per process,
/// before any parallel work, as rayon requires).
fn check_flags(a: &PlanArgs) -> Result<Flags, Failure> {
    let method = method_flag(&a.method)?;
    check_ranges(a, method)?;
    let time_limit = time_limit(a.time_limit)?;
    let (start, goal) = (optional_pose("--start", &a.start)?, optional_pose("--goal", &a.goal)?);
    let parallel = match a.threads {
        Some(n) => {
            let n = thread_count(n)?;
            rayon::ThreadPoolBuilder::new().num_threads(n).build_global().context("starting the thread pool")?;
            n > 1
        }
        None => a.parallel,
    };
    let out_format = check_outputs(a)?;
    Ok(Flags { method, time_limit, start, goal, parallel, out_format })
}

/// The numeric flags' ranges (see [`limits`]) and the frame id.
fn check_ranges(a: &PlanArgs, method: Method) -> Result<(), Error> {
    if let Some(t) = a.iterations {
        in_range("--iterations", t, 1, limits::MAX_ITERATIONS, "")?;
    }
    in_range("--population", a.population, 2, limits::MAX_POPULATION, "")?;
    let max_samples =
        if matches!(method, Method::Slimepath) { limits::MAX_SAMPLES_SLIMEPATH } else { limits::MAX_SAMPLES };
    in_range("--samples", a.samples, 2, max_samples, &format!(" with --method {}", method.name()))?;
    in_range("--max-nodes", a.max_nodes, limits::MIN_NODES, limits::MAX_NODES, "")?;
    if let Some(k) = a.max_curvature {
        float_in_range("--max-curvature", k, limits::MIN_CURVATURE, limits::MAX_CURVATURE, " 1/m")?;
    }
    if let Some(s) = a.max_sharpness {
        float_in_range("--max-sharpness", s, limits::MIN_SHARPNESS, limits::MAX_SHARPNESS, " 1/m²")?;
    }
    if let Some(p) = a.padding {
        float_in_range("--padding", p, 0.0, limits::MAX_PADDING, " m")?;
    }
    float_in_range("--reverse-penalty", a.reverse_penalty, 1.0, limits::MAX_MANEUVER_PENALTY, "")?;
    float_in_range("--cusp-penalty", a.cusp_penalty, 0.0, limits::MAX_MANEUVER_PENALTY, " m")?;
    float_in_range("--spin-penalty", a.spin_penalty, 0.0, limits::MAX_MANEUVER_PENALTY, " m/rad")?;
    if !is_ros_frame_id(&a.frame_id) {
        let why = "is not a ROS frame id: use letters, digits, '_' and '/', not starting with a digit";
        return Err(Error::config("--frame-id", format!("{:?} {why}", a.frame_id)));
    }
    Ok(())
}

/// `--time-limit`: a positive, finite number of seconds up to [`limits::MAX_TIME_LIMIT`]. When
/// it runs out the planner returns its best result so far, certified as any other; the check
/// is done here because `Duration` itself panics on NaN or negative seconds. Without the flag
/// the limit is [`limits::DEFAULT_TIME_LIMIT`], so `plan` always stops by itself.
fn time_limit(t: Option<f64>) -> Result<Option<Duration>, Error> {
    match t {
        Some(t) if !(t.is_finite() && t > 0.0 && t <= limits::MAX_TIME_LIMIT) => Err(Error::config(
            "--time-limit",
            format!(
                "{} is out of range: allowed a positive number of seconds up to {}",
                num(t),
                num(limits::MAX_TIME_LIMIT)
            ),
        )),
        Some(t) => Ok(Some(Duration::from_secs_f64(t))),
        None => Ok(Some(Duration::from_secs_f64(limits::DEFAULT_TIME_LIMIT))),
    }
}

/// The output paths: distinct from the inputs and each other, writable, and `--out`'s format
/// known. Checked before any work, so a typo costs nothing, and a plan never overwrites the map
/// it was planned on.
fn check_outputs(a: &PlanArgs) -> Result<OutFormat, Error> {
    let outputs: Vec<(&str, &Path)> =
        [("--out", &a.out), ("--svg", &a.svg), ("--history", &a.history), ("--profile", &a.profile)]
            .into_iter()
            .filter_map(|(f, p)| p.as_deref().map(|p| (f, p)))
            .collect();
    output::check_distinct(&[("--map", &a.map), ("--robot", &a.robot)], &outputs)?;
    for (_, p) in &outputs {
        output::check_writable(p)?;
    }
    match (&a.out, a.format) {
        (_, Some(f)) => Ok(f),
        (Some(o), None) => OutFormat::from_extension(o).ok_or_else(|| {
            let why = "end it in .json, .csv, .yaml or .geojson, or give --format";
            Error::config("--out", format!("cannot tell the format from {}: {why}", o.display()))
        }),
        (None, None) => Ok(OutFormat::Json),
    }
}

/// The map with `--start`/`--goal` in place of its endpoints, and the robot with
/// `--max-curvature`, `--max-sharpness` and `--padding` applied (the padding is returned, m).
/// A limit from the command line is recorded as such, so the report says where it came from.
fn load_task(a: &PlanArgs, flags: &Flags, robot_options: &urdf::UrdfOptions) -> Result<(Map, Robot, f64), Error> {
    let mut m = map::load_map(&a.map)?;
    if let Some(pose) = flags.start {
        (m.start, m.start_heading) = pose;
    }
    if let Some(pose) = flags.goal {
        (m.goal, m.goal_heading) = pose;
    }
    let mut r = load_robot(&a.robot, robot_options)?;
    if let Some(k) = a.max_curvature {
        r.max_curvature = Some(k);
        r.curvature_source = CurvatureSource::Override;
    }
    if let Some(s) = a.max_sharpness {
        r.max_sharpness = Some(s);
        r.sharpness_source = SharpnessSource::Override;
    }
    let padding = apply_padding(&mut r, a.padding)?;
    r.capabilities.reverse |= a.reverse;
    r.capabilities.rotate_in_place |= a.rotate_in_place;
    Ok((m, r, padding))
}

/// A seed from the clock and the process id, for a run without `--seed` (it is reported, so
/// the run can be repeated). Two runs started in the same nanosecond by different processes
/// still differ.
fn clock_seed() -> u64 {
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    (nanos as u64) ^ u64::from(std::process::id())
}

/// The planner's configuration from the flags; everything not given keeps the method's
/// defaults (the paper's iterations per procedure, 20 agents, 100 objective samples).
fn planner_config(a: &PlanArgs, flags: &Flags, seed: u64) -> PlannerConfig {
    PlannerConfig::default()
        .with_method(flags.method)
        .with_seed(seed)
        .with_population(a.population)
        .with_iterations(a.iterations)
        .with_max_nodes(a.max_nodes)
        .with_time_limit(flags.time_limit)
        .with_parallel(flags.parallel)
        .with_objective(ObjectiveConfig {
            samples: a.samples,
            knots: a.knots.into(),
            collision: a.collision.into(),
            ..Default::default()
        })
        .with_maneuver_penalties(ManeuverPenalties {
            reverse: a.reverse_penalty,
            cusp: a.cusp_penalty,
            spin: a.spin_penalty,
        })
        .with_smooth_forward_routes(a.smooth_route)
}

/// Plans ([`slimepath::maneuver::plan_pipeline`]), telling the user what it does on stderr
/// unless `quiet`: that a route is searched for, when the forward planner takes over or the
/// route fallback certifies, and on a terminal a progress bar of the forward planner's runs
/// (the run's name, its iterations, the best objective so far and the node count, redrawn
/// after every iteration). No bar is drawn when stderr is not a terminal, so logs stay clean.
fn plan_with_progress(m: &Map, r: &Robot, config: &PlannerConfig, quiet: bool) -> Result<PlanOutcome, Error> {
    let bar = !quiet && std::io::stderr().is_terminal();
    let mut observe = |event: PipelineEvent<'_>| match event {
        PipelineEvent::Started(Stage::RouteFirst) if !quiet => {
            let can = r.capabilities;
            let what = match (can.reverse, can.rotate_in_place) {
                (true, true) => " that may reverse and turn on the spot",
                (true, false) => " that may reverse",
                (false, true) => " that may turn on the spot",
                (false, false) => " over position and heading",
            };
            eprintln!("searching for a route{what}");
        }
        PipelineEvent::Ended(Attempt {
            stage: Stage::RouteFirst, result: StageResult::NotCertified { .. }, ..
        }) => {
            eprintln!("note: the route with cusps did not certify segment by segment; planning forward instead");
        }
        PipelineEvent::Iteration { run, state: s } if bar => {
            let width = 30;
            let done = (s.iteration * width / s.max_iterations.max(1)).min(width);
            eprint!(
                "\r{run:>10} [{}{}] {:>4}/{:<4} best {:>10.3}  nodes {}   ",
                "#".repeat(done),
                "-".repeat(width - done),
                s.iteration,
                s.max_iterations,
                s.best.eval.cost,
                s.dim() / 2
            );
        }
        PipelineEvent::Ended(Attempt { stage: Stage::ForwardPlanner, .. }) if bar => eprintln!(),
        PipelineEvent::Ended(Attempt {
            stage: Stage::RouteFallback, result: StageResult::Certified { .. }, ..
        }) if !quiet => {
            eprintln!("note: no smooth curve certified; the route search's arcs and lines did");
        }
        _ => {}
    };
    slimepath::maneuver::plan_pipeline(&m.world, r, m.endpoints(), config, Some(&mut observe))
}

/// A planning error as the user should read it: a bad start or goal is about the map file (and
/// the flags that moved its endpoints, and the padding that grew the footprint); other errors
/// are not.
fn endpoint_context(e: Error, a: &PlanArgs, padding: f64) -> Failure {
    let code = code_of(&e);
    if !matches!(e, Error::Endpoint { .. }) {
        return Failure { code, error: e.into() };
    }
    let padded = if padding > 0.0 { format!(" (footprint padded by {padding} m)") } else { String::new() };
    let given = if a.start.is_none() && a.goal.is_none() { "" } else { " with --start/--goal" };
    Failure { code, error: anyhow::Error::from(e).context(format!("{}{given}{padded}", a.map.display())) }
}

/// Writes `--out` in its format, and the pictures asked for. The report records the padding,
/// so `check` certifies the same grown footprint by default.
fn write_outputs(
    a: &PlanArgs,
    format: OutFormat,
    plan: &Plan,
    (m, r): (&Map, &Robot),
    padding: f64,
) -> Result<(), Failure> {
    let mut report = PlanReport::new(plan, &a.map, &a.robot).with_sharpness_limit(r.max_sharpness);
    report.padding = padding;
    if let Some(o) = &a.out {
        let bytes = match format {
            OutFormat::Json => serde_json::to_vec_pretty(&report).context("serialising the report")?,
            OutFormat::Csv => output::samples_csv(&report.samples).into_bytes(),
            OutFormat::NavPath => output::nav_path_yaml(&report, &a.frame_id).into_bytes(),
            OutFormat::Geojson => serde_json::to_vec(&output::geojson(&report)).context("serialising the path")?,
        };
        output::write_atomic(o, &bytes)?;
    }
    if let Some(p) = &a.svg {
        output::write_atomic(p, output::plan_svg(&m.world, r, plan, &m.name).as_bytes())?;
    }
    if let Some(p) = &a.profile {
        let title = format!("{} — {} (seed {}): κ, dκ/ds and clearance", m.name, plan.method, plan.seed);
        output::write_atomic(p, output::profile_svg(&m.world, r, &report, &title).as_bytes())?;
    }
    if let Some(p) = &a.history {
        let title = format!("{} — {} convergence", m.name, plan.method);
        output::write_atomic(p, output::history_svg(&plan.history, &title).as_bytes())?;
    }
    Ok(())
}

/// Prints the one-line summary on stdout (feasible or not, length, curvature against the
/// limit, proven clearance, evaluations, time, seed), and on failure why on stderr; returns
/// the exit code.
fn summarise(plan: &Plan, r: &Robot, m: &Map, seed: u64) -> u8 {
    let c = &plan.certificate;
    println!(
        "{}: length {:.3} m, max curvature {:.4} 1/m (limit {}), min clearance {:.4} m, {} evaluations, {:.1} ms, seed {seed}",
        if plan.feasible() { "feasible" } else { "NOT feasible" },
        c.length,
        c.max_curvature,
        r.max_curvature.map_or("none".into(), |k| format!("{k:.4}")),
        c.min_clearance,
        plan.evaluations,
        plan.planning_time.as_secs_f64() * 1e3
    );
    if plan.feasible() {
        return 0;
    }
    eprintln!(
        "error: no feasible path found within the budget: {}. The best attempt was written with \"feasible\": false.",
        output::failure_message(c, r.max_curvature, &m.world)
    );
    if let Some(rs) = plan.route_search.as_ref().filter(|rs| rs.stop != SearchStop::Found) {
        eprintln!("note: the route search found no route ({}, {} expansions)", stop_reason(rs.stop), rs.expansions);
    }
    5
}

/// Why the route search stopped short, as the end of a sentence: printed after a failure,
/// because a missing route usually explains it (a gap narrower than the footprint, a turn
/// tighter than the limit).
fn stop_reason(stop: SearchStop) -> &'static str {
    match stop {
        SearchStop::GoalUnreachable => "the goal is unreachable at the grid's resolution",
        SearchStop::Exhausted => "every reachable pose was expanded",
        SearchStop::ExpansionLimit => "it reached its expansion limit",
        SearchStop::TimeLimit => "it ran out of time",
        SearchStop::StartBlocked => "the start pose is blocked",
        SearchStop::Found => "it found one",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Without `--time-limit`, `plan` gets the default wall-clock budget, so it always stops by
    /// itself; a given limit is kept as given, and a bad one is still refused.
    #[test]
    fn without_the_flag_the_time_limit_is_the_default_budget() {
        assert_eq!(time_limit(None).unwrap(), Some(Duration::from_secs(60)));
        assert_eq!(time_limit(Some(2.5)).unwrap(), Some(Duration::from_millis(2500)));
        assert!(time_limit(Some(0.0)).is_err());
    }
}
