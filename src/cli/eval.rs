//! `slimepath eval`: score given Hermite nodes with the paper's objective.
//!
//! This is how the paper's test vectors are checked: the objective's terms (f1 length, f2
//! collision, f3 curvature) for a node list, side by side with the certifier's verdict on the
//! same curve.
//!
//! The JSON object's fields:
//!
//! - `f1`, `f2`, `f3`: the objective's length, collision and curvature terms, with the paper's
//!   weights and form (`form1`, `form2` say which variants ran);
//! - `max_curvature`: the largest |κ| at the objective's samples, 1/m;
//! - `collision_free`, `in_bounds`, `certified_max_curvature`, `length`: the certifier's view of
//!   the same curve (continuous, so a curve can score `f2 = 0` and still collide).
//!
//! Curvature is measured at the samples only (`curvature_at_knots: false`), as the paper's test
//! vectors were computed.

use super::args::{in_range, limits, load_robot, CollisionArg, KnotsArg};
use super::Failure;
use anyhow::Context as _;
use clap::Args;
use slimepath::certify::certify;
use slimepath::cost::{Objective, ObjectiveConfig, Scratch};
use slimepath::io::{map, urdf};
use slimepath::Error;
use std::path::PathBuf;

/// The arguments of `slimepath eval`.
#[derive(Args)]
pub(super) struct EvalArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF).
    #[arg(long)]
    robot: PathBuf,
    /// Nodes between start and goal: "x1,y1;x2,y2;…".
    #[arg(long, allow_hyphen_values = true)]
    nodes: String,
    /// Knot spacing.
    #[arg(long, value_enum, default_value = "uniform")]
    knots: KnotsArg,
    /// Samples n_s.
    #[arg(long, default_value_t = 100, allow_hyphen_values = true)]
    samples: usize,
    /// Collision term for f2 (default: the paper's, which the test vectors use).
    #[arg(long, value_enum, default_value = "paper")]
    collision: CollisionArg,
}

/// `slimepath eval`: prints one JSON object with the objective's terms and the certificate's
/// collision, bounds and curvature figures. Always exit 0 once the inputs are valid: scoring
/// an infeasible curve is not a failure.
pub(super) fn run(
    EvalArgs { map, robot, nodes, knots, samples, collision }: EvalArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    // Flags first: a bad flag costs nothing, whatever the files.
    let x = parse_nodes(&nodes)?;
    in_range("--samples", samples, 2, limits::MAX_SAMPLES, "")?;
    let m = map::load_map(&map)?;
    let r = load_robot(&robot, robot_options)?;
    let objective = Objective {
        world: &m.world,
        robot: &r,
        endpoints: m.endpoints(),
        config: ObjectiveConfig {
            samples,
            knots: knots.into(),
            collision: collision.into(),
            curvature_at_knots: false,
            ..ObjectiveConfig::paper()
        },
    };
    let mut scratch = Scratch::default();
    let b = objective.evaluate(&x, &mut scratch);
    let curve = objective.curve(&x, &mut scratch).cloned().context("building the curve")?;
    let cert = certify(&curve, &m.world, &r, &Default::default());
    let doc = serde_json::json!({
        "f1": b.f1, "f2": b.f2, "f3": b.f3, "max_curvature": b.max_curvature,
        "form1": b.form1, "form2": b.form2,
        "collision_free": cert.collision_free(),
        "certified_max_curvature": cert.max_curvature,
        "in_bounds": cert.in_bounds(),
        "length": cert.length,
    });
    println!("{doc}");
    Ok(0)
}

/// `--nodes "x1,y1;x2,y2;…"` as the flat vector the objective takes, m: finite pairs within
/// the ±1e7 m every map coordinate must be in.
///
/// Empty entries (a trailing `;`) are skipped; at least one node is needed. A bad node is
/// named by its index and its text, so a long list can be fixed.
fn parse_nodes(text: &str) -> Result<Vec<f64>, Failure> {
    let mut x = Vec::new();
    for (i, pair) in text.split(';').filter(|s| !s.trim().is_empty()).enumerate() {
        let v: Vec<&str> = pair.split(',').map(str::trim).collect();
        let parse = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
        let max = slimepath::world::MAX_COORDINATE;
        match (v.len(), v.first().and_then(|s| parse(s)), v.get(1).and_then(|s| parse(s))) {
            // Far nodes overflow the curve's squared speed to infinity, whose curvature reads
            // as 0: refused, as map coordinates beyond the same range are.
            (2, Some(a), Some(b)) if a.abs() > max || b.abs() > max => {
                return Err(Error::config(
                    "--nodes",
                    format!("node {i} `{pair}` is out of range: coordinates must be within ±{max:e} m"),
                )
                .into());
            }
            (2, Some(a), Some(b)) => x.extend([a, b]),
            _ => {
                return Err(Error::config("--nodes", format!("node {i} `{pair}` is not a finite `x,y` pair")).into());
            }
        }
    }
    if x.is_empty() {
        return Err(Error::config("--nodes", "give at least one node as \"x,y\"").into());
    }
    Ok(x)
}
