//! `check`: certify a path from anywhere against a map, for a robot, as `slimepath check` does,
//! returning the JSON object it prints (the same keys and values, so the Python `Certificate`
//! and the CLI agree; python/tests/test_check.py compares them).
//!
//! The path is a plan (its exact curve, or for a plan with cusps its segments), a file (any
//! format `check` reads: plan JSON, CSV, nav_msgs/Path YAML, GeoJSON), or an array of
//! waypoints: N × 2 `(x, y)`, or N × 3 `(x, y, theta)` whose headings say where the robot drives
//! in reverse or turns on the spot (read as the core reads a nav_msgs/Path's orientations).
//!
//! The CLI's `check` report builder is private to the binary, so the JSON object is rebuilt
//! here from the core's verdicts, key for key.

use crate::errors::{config_err, output_err, to_py};
use crate::options;
use crate::{PyMap, PyPlan, PyRobot, Report};
use numpy::{PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use slimepath::certify::{check_path, CertifyConfig, CheckedPath, PathShape, PathToCheck, TaskEnds};
use slimepath::geometry::curve::{EndHeadings, Knots};
use slimepath::geometry::Point;
use slimepath::maneuver::certify_directed;
use slimepath::output::maneuver::{self as mout, DirectedFile};
use slimepath::output::{self, PathFile, PathInput, StoredEndpoints};
use slimepath::robot::Robot;
use slimepath::task::Endpoints;
use slimepath::world::World;
use slimepath::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What is certified, once read.
enum Source {
    /// A path that records directions: certified segment by segment.
    Directed(DirectedFile),
    /// A forward path: nodes or waypoints.
    Forward(PathFile),
}

/// The poses of an N × 3 array as the nav_msgs/Path text the core's reader infers directions
/// from (orientation as a yaw quaternion; numbers exact to the bit).
fn nav_path_text(rows: &[[f64; 3]]) -> String {
    let mut out = String::from("poses:\n");
    for [x, y, theta] in rows {
        let (z, w) = ((theta / 2.0).sin(), (theta / 2.0).cos());
        let _ = writeln!(
            out,
            "  - pose:\n      position: {{x: {x:?}, y: {y:?}, z: 0.0}}\n      orientation: {{x: 0.0, y: 0.0, z: {z:?}, w: {w:?}}}"
        );
    }
    out
}

/// The source from a plan, a file or an array (see the module docs).
fn read_source(path: &Bound<'_, PyAny>) -> PyResult<(Source, PathBuf)> {
    if let Ok(plan) = path.cast::<PyPlan>() {
        let plan = plan.get();
        let label = PathBuf::from("Plan");
        return Ok(match plan.report() {
            Report::Maneuvers(r) => (Source::Directed(DirectedFile::Report(r.clone())), label),
            Report::Forward(r) => {
                // What `read_path` reads from the same report written as JSON: the exact nodes,
                // knots and slope rule, the endpoints and the padding it records.
                let endpoints = match (r.start, r.goal) {
                    (Some(s), Some(g)) => Some(StoredEndpoints {
                        start: Point::new(s[0], s[1]),
                        goal: Point::new(g[0], g[1]),
                        start_heading: r.start_heading,
                        goal_heading: r.goal_heading,
                    }),
                    _ => None,
                };
                let nodes = r.nodes.iter().map(|p| Point::new(p[0], p[1])).collect();
                let input = PathInput::Nodes(nodes, Some(r.knots), Some(r.interpolation));
                (Source::Forward(PathFile { input, endpoints, padding: Some(r.padding) }), label)
            }
        });
    }
    if let Ok(file) = path.extract::<PathBuf>() {
        let text =
            slimepath::io::read_capped_text(&file, output::MAX_PATH_BYTES, "path file").map_err(|e| to_py(&e))?;
        if let Some(d) = mout::read_directed(&file, &text).map_err(|e| to_py(&e))? {
            return Ok((Source::Directed(d), file));
        }
        let read = output::read_path(&file).map_err(|e| to_py(&e))?;
        return Ok((Source::Forward(read), file));
    }
    let array: PyReadonlyArray2<'_, f64> = path.extract().map_err(|_| {
        config_err("path", "expected a Plan, a file path, or an N × 2 / N × 3 array of float64 (x, y[, theta])")
    })?;
    let label = PathBuf::from("array");
    let shape = array.shape().to_vec();
    let view = array.as_array();
    if shape[0] < 2 || !(shape[1] == 2 || shape[1] == 3) {
        let why = format!("expected an N × 2 or N × 3 array with N ≥ 2, got {} × {}", shape[0], shape[1]);
        return Err(config_err("path", &why));
    }
    if let Some(i) = (0..shape[0]).find(|&i| (0..shape[1]).any(|j| !view[[i, j]].is_finite())) {
        return Err(config_err("path", &format!("row {i} is not finite")));
    }
    if shape[1] == 3 {
        let rows: Vec<[f64; 3]> = (0..shape[0]).map(|i| [view[[i, 0]], view[[i, 1]], view[[i, 2]]]).collect();
        if let Some(d) = mout::read_directed(&label, &nav_path_text(&rows)).map_err(|e| to_py(&e))? {
            return Ok((Source::Directed(d), label));
        }
    }
    let points = (0..shape[0]).map(|i| Point::new(view[[i, 0]], view[[i, 1]])).collect();
    Ok((Source::Forward(PathFile { input: PathInput::Samples(points), endpoints: None, padding: None }), label))
}

/// The task's endpoints, named after where each came from (`the map's start` or `start=`).
fn task_ends(endpoints: Endpoints, start_given: bool, goal_given: bool) -> TaskEnds {
    let mut task = TaskEnds::new(endpoints);
    let from = |given: bool, what: &str| if given { format!("{what}=") } else { format!("the map's {what}") };
    task.start_from = from(start_given, "start");
    task.goal_from = from(goal_given, "goal");
    task.hint = "check the path against the endpoints it was planned for with start=/goal=".into();
    task
}

/// The file's first and last positions must be the task's start and goal (within 1e-6 m), as
/// `check` requires of a directed path.
fn agree(path: &Path, [start, goal]: [[f64; 2]; 2], task: &Endpoints) -> Result<(), Error> {
    for (what, got, want) in [("start", start, task.start), ("goal", goal, task.goal)] {
        let off = (got[0] - want.x).hypot(got[1] - want.y);
        if !(off <= 1e-6) {
            let message = format!(
                "the path's {what} ({}, {}) is {off:.3e} m from the task's ({}, {}); check it against the \
                 endpoints it was planned for with start=/goal=",
                got[0], got[1], want.x, want.y
            );
            return Err(Error::invalid(path, what, message));
        }
    }
    Ok(())
}

/// A directed path's verdicts, as `check` prints them for a maneuver report or directed poses.
fn check_directed(
    file: DirectedFile,
    source: &Path,
    world: &World,
    r: &mut Robot,
    padding: Option<f64>,
    task: &Endpoints,
) -> PyResult<serde_json::Value> {
    let config = CertifyConfig::default();
    let ser = |e: serde_json::Error| output_err(&format!("serialising the verdicts: {e}"));
    let (kind, verdicts, padding) = match file {
        DirectedFile::Report(report) => {
            agree(source, [report.start, report.goal], task).map_err(|e| to_py(&e))?;
            let padding = options::pad(r, padding.or(Some(report.padding)))?;
            let v = mout::check_report(&report, world, r, &config);
            ("segments", serde_json::to_value(&v).map_err(ser)?, padding)
        }
        DirectedFile::Poses(poses) => {
            let (first, last) = match (poses.first(), poses.last()) {
                (Some(a), Some(b)) => ([a.x, a.y], [b.x, b.y]),
                _ => return Err(to_py(&Error::invalid(source, "poses", "the file lists no poses"))),
            };
            agree(source, [first, last], task).map_err(|e| to_py(&e))?;
            let padding = options::pad(r, padding)?;
            let v = certify_directed(&poses, world, r, &config);
            ("directed-poses", serde_json::to_value(&v).map_err(ser)?, padding)
        }
    };
    let feasible = verdicts.as_array().is_some_and(|a| {
        !a.is_empty() && a.iter().all(|v| v.get("feasible").and_then(serde_json::Value::as_bool) == Some(true))
    });
    Ok(serde_json::json!({
        "certified": kind,
        "feasible": feasible,
        "padding": padding,
        "curvature_limit": r.max_curvature,
        "sharpness_limit": r.max_sharpness,
        "segments": verdicts,
    }))
}

/// The JSON `check` prints for a forward path (src/cli/check.rs `report`, key for key).
fn report(
    checked: &CheckedPath,
    (curvature_limit, sharpness_limit): (Option<f64>, Option<f64>),
    padding: f64,
) -> serde_json::Value {
    let (cert, ends) = (&checked.certificate, &checked.endpoints);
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

/// Certifies `path` on `map` for `robot` with the GIL released; returns `check`'s JSON object
/// as text and, when not feasible, the CLI's sentence saying why.
#[pyfunction]
#[pyo3(signature = (map, robot, path, *, start=None, goal=None, padding=None, knots=None))]
pub fn check(
    py: Python<'_>,
    map: &PyMap,
    robot: &PyRobot,
    path: &Bound<'_, PyAny>,
    start: Option<Vec<f64>>,
    goal: Option<Vec<f64>>,
    padding: Option<f64>,
    knots: Option<String>,
) -> PyResult<(String, Option<String>)> {
    let knots = match knots.as_deref() {
        None => None,
        Some("uniform") => Some(Knots::Uniform),
        Some("chord") => Some(Knots::ChordLength),
        Some(other) => return Err(config_err("knots", &format!("{other:?} is not one of: uniform, chord"))),
    };
    let data = std::sync::Arc::clone(&map.inner);
    let endpoints = options::endpoints(&data, start.as_deref(), goal.as_deref())?;
    let task = task_ends(endpoints, start.is_some(), goal.is_some());
    let (source, label) = read_source(path)?;
    let mut r = (*robot.robot).clone();
    let world = &data.map.world;
    let file = match source {
        Source::Directed(d) => {
            let doc = py.detach(|| check_directed(d, &label, world, &mut r, padding, &task.endpoints))?;
            let why = (!doc["feasible"].as_bool().unwrap_or(false)).then(|| {
                let failures: Vec<&str> =
                    doc["segments"].as_array().into_iter().flatten().filter_map(|v| v["failure"].as_str()).collect();
                format!("a segment is not certified (see \"segments\"): {}", failures.join("; "))
            });
            return Ok((doc.to_string(), why));
        }
        Source::Forward(file) => file,
    };
    let padding = options::pad(&mut r, padding.or(file.padding))?;
    let shape = match file.input {
        PathInput::Nodes(nodes, file_knots, interpolation) => {
            PathShape::Nodes { nodes, knots: knots.or(file_knots), interpolation }
        }
        PathInput::Samples(samples) => PathShape::Samples(samples),
    };
    let recorded = file.endpoints.map(|e| Endpoints {
        start: e.start,
        goal: e.goal,
        headings: EndHeadings { start: e.start_heading, goal: e.goal_heading },
    });
    let to_check = PathToCheck { source: label, shape, recorded };
    let checked = py
        .detach(|| check_path(&to_check, &task, world, &r, &CertifyConfig::default().reporting()))
        .map_err(|e| to_py(&e))?;
    let cert = &checked.certificate;
    let why = (!cert.feasible()).then(|| output::failure_message(cert, r.max_curvature, world));
    Ok((report(&checked, (r.max_curvature, r.max_sharpness), padding).to_string(), why))
}
