//! `plan` and `check` for robots that may reverse or turn on the spot: the outputs of a
//! [`ManeuverPlan`] and the certification of a path file that records directions.
//!
//! The planning and the certification are the library's ([`slimepath::maneuver`],
//! [`slimepath::output::maneuver`]); this module writes the files, prints the summary and
//! returns the exit code, as `plan` and `check` do for forward paths.

use super::Failure;
use anyhow::Context as _;
use slimepath::certify::CertifyConfig;
use slimepath::maneuver::{certify_directed, ManeuverPlan};
use slimepath::output;
use slimepath::output::maneuver::{self as out, DirectedFile, ManeuverReport};
use slimepath::robot::Robot;
use slimepath::task::{Endpoints, Map};
use slimepath::Error;
use std::path::Path;

/// Where and how `plan` writes a plan with cusps or turns.
pub(super) struct Outputs<'a> {
    /// `--out` and its format.
    pub out: Option<(&'a Path, super::plan::OutFormat)>,
    /// `--svg`.
    pub svg: Option<&'a Path>,
    /// `--profile`.
    pub profile: Option<&'a Path>,
    /// `--history` was asked for: drawn for forward plans only (a route-first plan runs no
    /// optimizer).
    pub history: bool,
    /// `--frame-id`.
    pub frame_id: &'a str,
    /// `--map` and `--robot`, for the report.
    pub files: (&'a Path, &'a Path),
}

/// The report of a certified `plan` written to the outputs and summarised: exit 0.
pub(super) fn finish(
    plan: &ManeuverPlan,
    m: &Map,
    r: &Robot,
    seed: u64,
    padding: f64,
    outputs: &Outputs<'_>,
) -> Result<u8, Failure> {
    let (map, robot) = outputs.files;
    let report = ManeuverReport::new(plan, r.capabilities, r.max_curvature, seed, map, robot, padding, &m.endpoints())
        .with_sharpness_limit(r.max_sharpness);
    write(&report, m, r, outputs)?;
    summarise(plan, seed);
    Ok(0)
}

/// Writes `--out` in its format, `--svg` and `--profile`, each atomically (a failed write leaves
/// no half-written file), and notes that `--history` was not drawn: it is the convergence of
/// the optimizer's runs, which a route-first plan does not have.
fn write(report: &ManeuverReport, m: &Map, r: &Robot, outputs: &Outputs<'_>) -> Result<(), Failure> {
    use super::plan::OutFormat;
    if let Some((path, format)) = outputs.out {
        let bytes = match format {
            OutFormat::Json => serde_json::to_vec_pretty(report).context("serialising the report")?,
            OutFormat::Csv => out::maneuver_csv(&report.samples).into_bytes(),
            OutFormat::NavPath => out::maneuver_nav_path_yaml(report, outputs.frame_id).into_bytes(),
            OutFormat::Geojson => serde_json::to_vec(&out::maneuver_geojson(report)).context("serialising the path")?,
        };
        output::write_atomic(path, &bytes)?;
    }
    if let Some(path) = outputs.svg {
        output::write_atomic(path, out::maneuver_svg(&m.world, r, report, &m.name).as_bytes())?;
    }
    if let Some(path) = outputs.profile {
        let title = format!("{} — {} (seed {}): κ, dκ/ds and clearance", m.name, report.method, report.seed);
        output::write_atomic(path, out::maneuver_profile_svg(&m.world, r, report, &title).as_bytes())?;
    }
    if outputs.history {
        eprintln!(
            "note: --history is drawn for forward plans only (a route-first plan runs no optimizer); not written"
        );
    }
    Ok(())
}

/// The one-line summary on stdout, as a forward plan's, plus what only a maneuver plan has:
/// the length driven in reverse (m), the cusps, the angle turned on the spot (rad) and the
/// segment count.
fn summarise(plan: &ManeuverPlan, seed: u64) {
    use slimepath::maneuver::{PlannedSegment, SegmentCurve};
    if let [PlannedSegment::Drive { gear: slimepath::search::Gear::Forward, curve }] = plan.segments.as_slice() {
        // A forward-only route: say which curve was kept, since the two differ in kind (the
        // search's arcs jump in curvature where an arc meets a line; the smooth curve is C1/C2).
        let (kind, kappa) = match curve {
            SegmentCurve::Smooth(p) => ("smooth curve", p.certificate.max_curvature),
            SegmentCurve::Arcs { path, .. } if path.max_sharpness() > 0.0 => {
                ("the route's clothoid turns and lines (continuous curvature)", path.max_curvature())
            }
            SegmentCurve::Arcs { path, .. } => ("the route's arcs and lines", path.max_curvature()),
        };
        let sharpness = match curve {
            SegmentCurve::Arcs { path, .. } if path.max_sharpness() > 0.0 => {
                format!(", max sharpness {:.4} 1/m²", path.max_sharpness())
            }
            _ => String::new(),
        };
        println!(
            "feasible: length {:.3} m, {kind}, max curvature {kappa:.4} 1/m{sharpness}, {:.1} ms, seed {seed}",
            plan.length(),
            plan.planning_time.as_secs_f64() * 1e3
        );
        return;
    }
    println!(
        "feasible: length {:.3} m ({:.3} m reversing), {} cusps, {:.3} rad turned on the spot, {} segments, {:.1} ms, seed {seed}",
        plan.length(),
        plan.reverse_length(),
        plan.cusps(),
        plan.spin_angle(),
        plan.segments.len(),
        plan.planning_time.as_secs_f64() * 1e3
    );
}

/// `check` on a path file that records directions: `Ok(None)` when it records none (an
/// ordinary forward path file), else the exit code after printing the verdicts.
pub(super) fn check(
    path: &Path,
    m: &Map,
    r: &mut Robot,
    padding: Option<f64>,
    task: &Endpoints,
) -> Result<Option<u8>, Failure> {
    let text = slimepath::io::read_capped_text(path, output::MAX_PATH_BYTES, "path file")?;
    let Some(file) = out::read_directed(path, &text)? else { return Ok(None) };
    let config = CertifyConfig::default();
    let (kind, verdicts, padding) = match file {
        DirectedFile::Report(report) => {
            agree(path, [report.start, report.goal], task)?;
            let padding = super::args::apply_padding(r, padding.or(Some(report.padding)))?;
            let v = out::check_report(&report, &m.world, r, &config);
            ("segments", serde_json::to_value(&v).context("serialising the verdicts")?, padding)
        }
        DirectedFile::Poses(poses) => {
            let (first, last) = match (poses.first(), poses.last()) {
                (Some(a), Some(b)) => ([a.x, a.y], [b.x, b.y]),
                _ => return Err(Error::invalid(path, "poses", "the file lists no poses").into()),
            };
            agree(path, [first, last], task)?;
            let padding = super::args::apply_padding(r, padding)?;
            let v = certify_directed(&poses, &m.world, r, &config);
            ("directed-poses", serde_json::to_value(&v).context("serialising the verdicts")?, padding)
        }
    };
    let feasible = verdicts.as_array().is_some_and(|a| {
        !a.is_empty() && a.iter().all(|v| v.get("feasible").and_then(serde_json::Value::as_bool) == Some(true))
    });
    let doc = serde_json::json!({
        "certified": kind,
        "feasible": feasible,
        "padding": padding,
        "curvature_limit": r.max_curvature,
        "sharpness_limit": r.max_sharpness,
        "segments": verdicts,
    });
    println!("{doc}");
    if feasible {
        Ok(Some(0))
    } else {
        eprintln!("not feasible: a segment is not certified (see \"segments\")");
        // Each failing segment's own sentence: which one, what failed, where and by how much.
        let failures = doc["segments"].as_array().into_iter().flatten().filter_map(|v| v["failure"].as_str());
        for why in failures {
            eprintln!("  {why}");
        }
        Ok(Some(5))
    }
}

/// The file's first and last positions must be the task's start and goal (within 1e-6 m).
fn agree(path: &Path, [start, goal]: [[f64; 2]; 2], task: &Endpoints) -> Result<(), Error> {
    for (what, got, want) in [("start", start, task.start), ("goal", goal, task.goal)] {
        let off = (got[0] - want.x).hypot(got[1] - want.y);
        if !(off <= 1e-6) {
            let message = format!(
                "the path's {what} ({}, {}) is {off:.3e} m from the task's ({}, {}); check it against the \
                 endpoints it was planned for with --start/--goal",
                got[0], got[1], want.x, want.y
            );
            return Err(Error::invalid(path, what, message));
        }
    }
    Ok(())
}
