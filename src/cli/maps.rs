//! `slimepath import-ros` and `slimepath generate`: write map files.
//!
//! Both build a map's text with [`map::to_ron_string`] and write it only once it is known to
//! load: within the file-size cap [`map::MAX_FILE_BYTES`], and for `import-ros` validated (as a
//! [`MapDraft`], with the checks every format's loader runs) and its start and goal in free
//! space, so no command writes a map another command would refuse.
//!
//! A map_server map is a grid: every occupied cell (and every unknown one, unless
//! `--unknown-free`) becomes part of a rectangle, and rows of cells merge into as few
//! rectangles as the grid allows, turned with the origin's yaw. Cell-exact, so a path certified
//! on the imported map is clear of every blocking cell. A generated map is the benchmark
//! family: N small convex polygons at constant density, the same for the same seed.
//!
//! Messages name the input (the YAML), never the output, which is not written on error. Both
//! subcommands print what they wrote on stderr, keeping stdout empty.

use super::args::parse_pose;
use super::{code_of, Failure};
use clap::Args;
use slimepath::io::map;
use slimepath::io::ros_map::{self, Grid};
use slimepath::output;
use slimepath::planner;
use slimepath::robot::Robot;
use slimepath::task::{Map, MapDraft};
use slimepath::world::ObstacleShape;
use slimepath::Error;
use std::path::{Path, PathBuf};

/// The arguments of `slimepath import-ros`.
#[derive(Args)]
pub(super) struct ImportRosArgs {
    /// The map_server YAML file.
    #[arg(long)]
    yaml: PathBuf,
    /// Start "x,y" or "x,y,yaw" (m, m, rad) in the map frame.
    #[arg(long, allow_hyphen_values = true)]
    start: String,
    /// Goal "x,y" or "x,y,yaw" (m, m, rad) in the map frame.
    #[arg(long, allow_hyphen_values = true)]
    goal: String,
    /// Treat unknown cells as free (default: occupied, as Nav2's Smac planner does).
    #[arg(long)]
    unknown_free: bool,
    /// Output map file (RON).
    #[arg(long)]
    out: PathBuf,
}

/// The arguments of `slimepath generate`.
#[derive(Args)]
pub(super) struct GenerateArgs {
    /// Map kind: polygons (default), parking, racks, clutter, blocks, corridor, track, dead-end,
    /// parallel-parking, perpendicular-parking, u-turn, facing-wall (see
    /// `slimepath::world::generate::MapKind`).
    #[arg(long, default_value = "polygons")]
    kind: String,
    /// Number of obstacles: polygons 1 to 100,000 (the largest map a map file may hold; default
    /// 100), clutter 1 to 10,000 (default 40).
    #[arg(long)]
    obstacles: Option<usize>,
    /// Lane width, m (aisle, street or corridor; every dimension of the map scales with it);
    /// not for polygons.
    #[arg(long, allow_hyphen_values = true)]
    lane: Option<f64>,
    /// Leave the goal heading free; not for polygons.
    #[arg(long)]
    free_goal_heading: bool,
    /// Seed of the map (the benchmarks use 1).
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    seed: u64,
    /// Output map file (RON).
    #[arg(long)]
    out: PathBuf,
}

/// `slimepath import-ros`: the map_server map as a slimepath map with the given start and goal.
///
/// In order: the flags, the output path, the grid (its warnings on stderr), the rectangles, the
/// map text and its size, then the validation; only then is the file written.
pub(super) fn import_ros(ImportRosArgs { yaml, start, goal, unknown_free, out }: ImportRosArgs) -> Result<u8, Failure> {
    let (start, goal) = (parse_pose("--start", &start)?, parse_pose("--goal", &goal)?);
    output::check_distinct(&[("--yaml", &yaml)], &[("--out", &out)])?;
    output::check_writable(&out)?;
    let grid = ros_map::load_ros_map(&yaml)?;
    for w in &grid.warnings {
        eprintln!("warning: {w}");
    }
    output::check_distinct(&[("the image of --yaml", &grid.meta.image)], &[("--out", &out)])?;
    let obstacles = rectangles(&grid, unknown_free)?;
    let name = yaml.file_stem().map_or_else(|| "ros map".to_string(), |s| s.to_string_lossy().into_owned());
    let text = map::to_ron_string(&name, &grid.bounds(), start.0, goal.0, (start.1, goal.1), &obstacles);
    let draft = MapDraft {
        name,
        bounds: grid.bounds(),
        start: start.0,
        goal: goal.0,
        start_heading: start.1,
        goal_heading: goal.1,
        obstacles,
    };
    if text.len() as u64 > map::MAX_FILE_BYTES {
        let message = format!(
            "{} rectangles make a {} MiB map, more than the {} MiB a map may have; \
             clean up isolated cells or downsample the image",
            draft.obstacles.len(),
            text.len() >> 20,
            map::MAX_FILE_BYTES >> 20
        );
        return Err(Error::invalid(&yaml, "map", message).into());
    }
    let n = draft.obstacles.len();
    validate(draft, &yaml)?;
    output::write_atomic(&out, text.as_bytes())?;
    let (w, h, res) = (grid.width, grid.height, grid.meta.resolution);
    eprintln!("wrote {}: {w} × {h} cells at {res} m, {n} rectangles", out.display());
    Ok(0)
}

/// The grid's blocking cells as rectangles, unless there are more than a map file may hold
/// ([`ros_map::MAX_RECTANGLES`]): counting stops there, so a huge noisy image fails fast.
fn rectangles(grid: &Grid, unknown_free: bool) -> Result<Vec<ObstacleShape>, Error> {
    let max = ros_map::MAX_RECTANGLES;
    grid.obstacles_at_most(unknown_free, max).ok_or_else(|| {
        let message = format!(
            "the blocking cells make more than {max} rectangles, more than a {} MiB map \
             holds; clean up isolated cells or downsample the image",
            map::MAX_FILE_BYTES >> 20
        );
        Error::invalid(&grid.meta.image, "map", message)
    })
}

/// Validates the map as `plan`'s loader does (with [`Map::from_draft`], the checks of every
/// format), and checks start and goal are in free space (for a point; the robot's footprint is
/// checked when it plans). Errors name the YAML file, the input, not `--out`, which is never
/// written; there is no text to point into, so they carry no line and column.
fn validate(draft: MapDraft, yaml: &Path) -> Result<(), Failure> {
    let map = Map::from_draft(draft, yaml)?;
    planner::check_endpoints(&map.world, &Robot::paper_point(), &map.endpoints()).map_err(|e| Failure {
        code: code_of(&e),
        error: anyhow::Error::from(e).context(format!("{} with --start/--goal", yaml.display())),
    })
}

/// `slimepath generate`: a seeded random benchmark map of convex polygons, or with `--kind` a
/// heading-constrained map ([`slimepath::world::generate::MapKind`]).
pub(super) fn generate(
    GenerateArgs { kind, obstacles, lane, free_goal_heading, seed, out }: GenerateArgs,
) -> Result<u8, Failure> {
    use slimepath::world::generate::{MapKind, MapSpec, MAX_OBSTACLES};
    let kind = MapKind::from_name(&kind)?;
    if kind != MapKind::Polygons || lane.is_some() || free_goal_heading {
        output::check_writable(&out)?;
        let text = slimepath::suite::map_text(&MapSpec { kind, seed, obstacles, lane, free_goal_heading })?;
        output::write_atomic(&out, text.as_bytes())?;
        eprintln!("wrote {} ({kind} map)", out.display());
        return Ok(0);
    }
    let obstacles = obstacles.unwrap_or(slimepath::world::generate::DEFAULT_POLYGONS);
    if obstacles == 0 || obstacles > MAX_OBSTACLES {
        let message = format!(
            "must be 1 to {MAX_OBSTACLES}, got {obstacles} (a larger map would exceed the {} MiB \
             a map file may have, and no command could read it)",
            map::MAX_FILE_BYTES >> 20
        );
        return Err(Error::config("--obstacles", message).into());
    }
    output::check_writable(&out)?;
    let (bounds, start, goal, shapes) = slimepath::world::generate::generate_polygon_map(obstacles, seed);
    let name = format!("generated, {obstacles} polygons, seed {seed}");
    let text = map::to_ron_string(&name, &bounds, start, goal, (None, None), &shapes);
    // The limit above keeps this far below the loader's cap (10.7 MB at 100,000); never
    // write a map that `load_map` would refuse.
    if text.len() as u64 > map::MAX_FILE_BYTES {
        let message = format!("{obstacles} polygons make a {} byte map, more than a map file may have", text.len());
        return Err(Error::config("--obstacles", message).into());
    }
    output::write_atomic(&out, text.as_bytes())?;
    eprintln!("wrote {} ({obstacles} polygons, {:.0} m square)", out.display(), bounds.max.x - bounds.min.x);
    Ok(0)
}
