//! `slimepath bound`: the exact shortest collision-free path for a disc, a lower bound on the
//! length any planner can reach (curvature ignored).
//!
//! [`slimepath::bound::search`] does the work; the disc is `--radius`, or the largest disc about
//! `base_link` inside a robot's footprint, or a point. The answer is one JSON object, and the
//! path's waypoints can be written as CSV.
//!
//! The JSON object's fields:
//!
//! - `length`: the path's length, m (`null` when there is none);
//! - `exact`: true when the search was exhaustive, so `length` is a lower bound on any
//!   collision-free path for the disc, curvature or not; false for a corridor path on a map
//!   too large for it (collision-free, but not a bound);
//! - `result`: `none_exists` (proven) or `none_found` (the corridor search gave up) when there
//!   is no path;
//! - `radius` (m), `pieces` (straight runs and arcs), `time_s`.
//!
//! Exit 0 with a path, 5 without.

use super::args::load_robot;
use super::Failure;
use clap::Args;
use slimepath::bound::{self, PathKind, Search, ShortestPath};
use slimepath::io::{map, urdf};
use slimepath::output;
use slimepath::Error;
use std::path::{Path, PathBuf};

/// The arguments of `slimepath bound`.
#[derive(Args)]
pub(super) struct BoundArgs {
    /// Map file (RON).
    #[arg(long)]
    map: PathBuf,
    /// Robot file (URDF): the largest disc centred at `base_link` inside the footprint (a
    /// point robot is a disc of radius 0), which goes wherever the footprint can.
    #[arg(long)]
    robot: Option<PathBuf>,
    /// Disc radius, m (instead of --robot).
    #[arg(long)]
    radius: Option<f64>,
    /// Write the bound path's waypoints as CSV `x,y`.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// `slimepath bound`: exit 0 with the path found, 5 when none exists or none was found. The
/// disc is `--radius`, the largest disc about `base_link` in `--robot`'s footprint, or a point.
pub(super) fn run(
    BoundArgs { map, robot, radius, out }: BoundArgs,
    robot_options: &urdf::UrdfOptions,
) -> Result<u8, Failure> {
    if let Some(o) = &out {
        output::check_distinct(&[("--map", &map)], &[("--out", o)])?;
        output::check_writable(o)?;
    }
    let m = map::load_map(&map)?;
    let r = match (robot, radius) {
        (Some(_), Some(_)) => return Err(Error::config("--radius", "give --robot or --radius, not both").into()),
        (None, None) => 0.0,
        (None, Some(r)) if r.is_finite() && r >= 0.0 => r,
        (None, Some(r)) => return Err(Error::config("--radius", format!("must be ≥ 0, got {r}")).into()),
        (Some(p), None) => bound::base_link_disc_radius(&load_robot(&p, robot_options)?.footprint),
    };
    let started = std::time::Instant::now();
    let path = bound::search(&m.world, m.start, m.goal, r);
    let time = started.elapsed().as_secs_f64();
    match path {
        Search::Found(p, kind) => found(&p, kind, r, time, out.as_deref()),
        Search::NoneExists => {
            let doc = serde_json::json!({"length": null, "exact": true, "result": "none_exists", "radius": r, "time_s": time});
            println!("{doc}");
            eprintln!("no collision-free path exists for a disc of radius {r} m (the search was exhaustive)");
            Ok(5)
        }
        Search::NoneFound => {
            let doc = serde_json::json!({"length": null, "exact": false, "result": "none_found", "radius": r, "time_s": time});
            println!("{doc}");
            eprintln!(
                "none found: no collision-free path for a disc of radius {r} m in the widest corridor of at \
                 most {} tangent circles; the map is too large for the exhaustive search, so a path may \
                 still exist",
                bound::MAX_CORRIDOR_CIRCLES
            );
            Ok(5)
        }
    }
}

/// Reports a path found for a disc of radius `r` (m) in `time` s, writing its waypoints to
/// `out` as CSV; says on stderr when it is a corridor path, not a bound.
fn found(p: &ShortestPath, kind: PathKind, r: f64, time: f64, out: Option<&Path>) -> Result<u8, Failure> {
    if let Some(o) = out {
        let mut csv = String::from("x,y\n");
        for w in &p.waypoints {
            csv.push_str(&format!("{},{}\n", w.x, w.y));
        }
        output::write_atomic(o, csv.as_bytes())?;
    }
    let exact = kind == PathKind::Exact;
    if !exact {
        eprintln!(
            "more than {} tangent circles in reach: this is the shortest path in a corridor along \
             the start-goal line, collision-free for the disc but NOT a lower bound",
            bound::MAX_CIRCLES
        );
    }
    let doc =
        serde_json::json!({"length": p.length, "exact": exact, "radius": r, "pieces": p.pieces.len(), "time_s": time});
    println!("{doc}");
    Ok(0)
}
