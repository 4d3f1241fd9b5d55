//! `slimepath check`: certify a path from a file against a map, for a robot.
//!
//! The file is read by [`output::read_path`] (plan JSON, CSV, nav_msgs/Path YAML, GeoJSON);
//! what it means and what gets certified is [`check_path`]'s business. This module names the
//! endpoints after where they came from (the map, or `--start`/`--goal`), applies the padding,
//! and prints the verdicts as one JSON object.
//!
//! # The JSON object
//!
//! - `certified`: what was certified (`hermite-nodes`, `polyline`, `c2-spline-through-samples`);
//! - `feasible`, `collision_free`, `in_bounds`: proven or not, as booleans;
//! - `verdicts`: the typed verdicts behind them, `{"collision": …, "bounds": …, "curvature":
//!   …}`, each `{"verdict": "proven"}`, a violation with where (`at.s`, m) and by how much
//!   (`by`), or `unproven` with `why`;
//! - `length`, `min_clearance` (proven lower bound), `min_clearance_sampled` (m);
//!   `max_curvature`, `max_curvature_bound`, `curvature_limit` (1/m);
//! - `sharpness_limit` (the robot's σ_max, 1/m²), `sharpness_proof` and `max_sharpness`: for a
//!   robot with σ_max the certificate proves |dκ/ds| on the forward curve (`bound`, with the
//!   bound in 1/m²; `curvature-jump` where κ jumps at a knot) and `verdicts` gains `sharpness`,
//!   part of `feasible` as it is in `plan`'s; `unproven` (and no bound) for a robot without
//!   one. A segmented plan's report, and samples with directions, are certified against it
//!   too (see [`slimepath::output::maneuver::check_report`]);
//! - `padding` (m), `start`, `goal`, `start_heading`, `goal_heading`: what was certified for;
//! - `failure`: one word for why it is not feasible, `null` when it is;
//! - for samples: `deviation_bound` (m) and `polyline`, the polyline's own verdict.
//!
//! Exit 0 when feasible, 5 when not, 3 for a file that is not a path for this map.

use super::args::{apply_padding, load_robot, optional_pose, KnotsArg, PoseFlag};
use super::Failure;
use clap::Args;
use slimepath::certify::{check_path, CertifyConfig, CheckedPath, PathShape, PathToCheck, TaskEnds};
use slimepath::geometry::curve::{EndHeadings, Knots};
use slimepath::io::{map, urdf};
use slimepath::output::{self, PathInput};
use slimepath::task::{Endpoints, Map};
use std::path::PathBuf;

/// The arguments of `slimepath check`.
#[derive(Args)]
pub(super) struct CheckArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Path file.
    #[arg(long)]
    path: PathBuf,
    /// Knot spacing of a node list (default: what the file says, else uniform).
    #[arg(long, value_enum)]
    knots: Option<KnotsArg>,
    /// Certify the footprint grown by this much, m (as `plan --padding`; default: the padding
    /// the plan file records, else 0).
    #[arg(long, allow_hyphen_values = true)]
    padding: Option<f64>,
    /// Start "x,y" or "x,y,yaw" (m, m, rad) the path was planned from, instead of the map's
    /// (as `plan --start`).
    #[arg(long, allow_hyphen_values = true)]
    start: Option<String>,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad), instead of the map's (as `plan --goal`).
    #[arg(long, allow_hyphen_values = true)]
    goal: Option<String>,
}

/// `slimepath check`: exit 0 when the path is certified feasible, 5 when it is not.
pub(super) fn run(
    CheckArgs { map, robot, path, knots, padding, start, goal }: CheckArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    let (given_start, given_goal) = (optional_pose("--start", &start)?, optional_pose("--goal", &goal)?);
    let m = map::load_map(&map)?;
    let mut r = load_robot(&robot, robot_options)?;
    let task = task_ends(&m, given_start, given_goal);
    if let Some(code) = super::maneuver::check(&path, &m, &mut r, padding, &task.endpoints)? {
        return Ok(code);
    }
    let file = output::read_path(&path)?;
    // The padding the file was certified with, unless the command line asks for another.
    let padding = apply_padding(&mut r, padding.or(file.padding))?;
    let path = path_to_check(path, file, knots);
    let checked = check_path(&path, &task, &m.world, &r, &CertifyConfig::default().reporting())?;
    println!("{}", report(&checked, (r.max_curvature, r.max_sharpness), padding));
    let cert = &checked.certificate;
    if cert.feasible() {
        Ok(0)
    } else {
        eprintln!("not feasible: {}", output::failure_message(cert, r.max_curvature, &m.world));
        Ok(5)
    }
}

/// The map's endpoints with `--start`/`--goal` in their place, named after where each came from
/// (`the map's start` or `--start`), with the hint to use those flags when a plan file
/// disagrees.
fn task_ends(m: &Map, start: Option<PoseFlag>, goal: Option<PoseFlag>) -> TaskEnds {
    let mut task = TaskEnds::new(m.endpoints());
    let e = &mut task.endpoints;
    if let Some((p, h)) = start {
        (e.start, e.headings.start) = (p, h);
    }
    if let Some((p, h)) = goal {
        (e.goal, e.headings.goal) = (p, h);
    }
    let from = |given: bool, what: &str| if given { format!("--{what}") } else { format!("the map's {what}") };
    task.start_from = from(start.is_some(), "start");
    task.goal_from = from(goal.is_some(), "goal");
    task.hint = "check the path against the endpoints it was planned for with --start/--goal".into();
    task
}

/// The path file as the library's input, with `--knots` in place of the file's knot spacing
/// (a plan JSON records its own; older ones do not).
fn path_to_check(source: PathBuf, file: output::PathFile, knots: Option<KnotsArg>) -> PathToCheck {
    let shape = match file.input {
        PathInput::Nodes(nodes, file_knots, interpolation) => {
            PathShape::Nodes { nodes, knots: knots.map(Knots::from).or(file_knots), interpolation }
        }
        PathInput::Samples(samples) => PathShape::Samples(samples),
    };
    let recorded = file.endpoints.map(|e| Endpoints {
        start: e.start,
        goal: e.goal,
        headings: EndHeadings { start: e.start_heading, goal: e.goal_heading },
    });
    PathToCheck { source, shape, recorded }
}

/// The JSON `check` prints: the verdicts of what was certified, between which endpoints, and
/// for samples the polyline's own verdict (see the module docs for the fields). Keys print in
/// alphabetical order, as `serde_json` keeps them.
fn report(
    checked: &CheckedPath,
    (curvature_limit, sharpness_limit): (Option<f64>, Option<f64>),
    padding: f64,
) -> serde_json::Value {
    let (cert, ends) = (&checked.certificate, &checked.endpoints);
    // For a robot with a sharpness limit the certificate proves dκ/ds (or finds a κ jump, an
    // infinite bound); for one without, nothing is proven about it.
    let sharpness_proof = match cert.max_sharpness_bound {
        Some(b) if b.is_finite() => slimepath::maneuver::SharpnessProof::Bound,
        Some(_) => slimepath::maneuver::SharpnessProof::CurvatureJump,
        None => slimepath::maneuver::SharpnessProof::Unproven,
    };
    let mut verdicts =
        serde_json::json!({"collision": cert.collision, "bounds": cert.bounds, "curvature": cert.curvature});
    if sharpness_limit.is_some() {
        verdicts["sharpness"] = serde_json::json!(cert.sharpness);
    }
    let mut doc = serde_json::json!({
        "certified": checked.certified.name(),
        "feasible": cert.feasible(),
        "collision_free": cert.collision_free(),
        "in_bounds": cert.in_bounds(),
        "length": cert.length,
        "max_curvature": cert.max_curvature,
        "max_curvature_bound": cert.max_curvature_bound,
        "curvature_limit": curvature_limit,
        "sharpness_limit": sharpness_limit,
        "sharpness_proof": sharpness_proof,
        "max_sharpness": cert.max_sharpness_bound.filter(|b| b.is_finite()),
        "min_clearance": cert.min_clearance,
        "min_clearance_sampled": cert.min_clearance_sampled,
        "padding": padding,
        "start": [ends.start.x, ends.start.y],
        "goal": [ends.goal.x, ends.goal.y],
        "start_heading": ends.headings.start,
        "goal_heading": ends.headings.goal,
        "failure": output::failure_kind(cert),
        "verdicts": verdicts,
    });
    if let (Some(d), Some(p)) = (doc.as_object_mut(), &checked.polyline) {
        let c = &p.certificate;
        d.insert("deviation_bound".into(), serde_json::json!(checked.deviation_bound));
        let polyline = serde_json::json!({
            "collision_free": c.collision_free(),
            "in_bounds": c.in_bounds(),
            "length": c.length,
            "min_clearance": c.min_clearance,
            "corners": p.corners,
            "max_turn": p.max_turn,
        });
        d.insert("polyline".into(), polyline);
    }
    doc
}
