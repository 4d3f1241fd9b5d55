//! `slimepath._slimepath`: the PyO3 extension behind the `slimepath` Python package.
//!
//! A thin layer over the core crate: every plan goes through
//! [`slimepath::maneuver::plan_pipeline`] (as `slimepath plan`, `batch` and the suite do), every
//! file through the core's loaders and writers, every error through [`slimepath::Error`]. What
//! lives here is only what a Python caller has instead of a command line: argument checks with
//! the CLI's ranges (named after the keyword, not the flag), Python objects for maps, robots
//! and plans, NumPy arrays for samples, and an exception class per exit code.
//!
//! The user-facing API (docstrings, shapely polygons, plotting) is the pure-Python package
//! `python/slimepath/__init__.py`, which wraps these classes; this module's names start with an
//! underscore where they are not meant to be called directly.
//!
//! # The GIL
//!
//! [`plan`] and [`check`] release the GIL while the core works ([`Python::detach`]), so Python
//! threads plan in parallel: maps and robots are immutable and shared behind [`Arc`]s.

mod check;
mod errors;
mod options;

use errors::{config_err, to_py};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use slimepath::geometry::Point;
use slimepath::io::{map as map_io, ros_map, urdf};
use slimepath::maneuver::{AnyPlan, PlanOutcome};
use slimepath::output::maneuver::{self as mout, ManeuverReport};
use slimepath::output::{self, PlanReport};
use slimepath::robot::{CurvatureSource, Footprint, FootprintShape, Robot, SharpnessSource};
use slimepath::task::Map;
use slimepath::world::{Bounds, ObstacleShape};
use slimepath::Error;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

/// A validated map shared by every plan made on it.
pub(crate) struct MapData {
    /// The core's map (world, start, goal, headings).
    pub map: Map,
    /// Whether the start and goal are real (a ROS map loaded without them has placeholders,
    /// and `plan` then needs `start=` and `goal=`).
    pub has_endpoints: bool,
}

/// A map: bounds, obstacles, start, goal and fixed headings (m, rad).
#[pyclass(name = "_Map", module = "slimepath._slimepath", frozen)]
pub struct PyMap {
    pub(crate) inner: Arc<MapData>,
}

#[pymethods]
impl PyMap {
    /// Display name.
    #[getter]
    fn name(&self) -> String {
        self.inner.map.name.clone()
    }

    /// The file it came from (or `Map(...)` for one built in Python).
    #[getter]
    fn path(&self) -> String {
        self.inner.map.path.display().to_string()
    }

    /// `((xmin, ymin), (xmax, ymax))`, m.
    #[getter]
    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        let b = self.inner.map.world.bounds();
        ((b.min.x, b.min.y), (b.max.x, b.max.y))
    }

    /// `(x, y, heading or None)`, or None when the map has no start.
    #[getter]
    fn start(&self) -> Option<(f64, f64, Option<f64>)> {
        let m = &self.inner.map;
        self.inner.has_endpoints.then_some((m.start.x, m.start.y, m.start_heading))
    }

    /// `(x, y, heading or None)`, or None when the map has no goal.
    #[getter]
    fn goal(&self) -> Option<(f64, f64, Option<f64>)> {
        let m = &self.inner.map;
        self.inner.has_endpoints.then_some((m.goal.x, m.goal.y, m.goal_heading))
    }

    /// The obstacles as given: `("circle", (cx, cy), r)`, `("rectangle", (cx, cy), (w, h),
    /// angle)` or `("polygon", [(x, y), ...])`.
    fn _obstacles<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.inner
            .map
            .world
            .obstacles()
            .iter()
            .map(|o| match &o.shape {
                ObstacleShape::Circle { center, radius } => {
                    ("circle", (center[0], center[1]), *radius).into_pyobject(py).map(|t| t.into_any())
                }
                ObstacleShape::Rectangle { center, size, angle } => {
                    ("rectangle", (center[0], center[1]), (size[0], size[1]), *angle)
                        .into_pyobject(py)
                        .map(|t| t.into_any())
                }
                ObstacleShape::Polygon { vertices } => {
                    let v: Vec<(f64, f64)> = vertices.iter().map(|p| (p[0], p[1])).collect();
                    ("polygon", v).into_pyobject(py).map(|t| t.into_any())
                }
            })
            .collect()
    }

    /// The map as RON text, in the schema `Map.load` reads (numbers exact to the bit).
    fn to_ron(&self) -> String {
        self.inner.map.to_ron_string()
    }

    /// Writes the map as a RON file (atomically).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        output::write_atomic(&path, self.inner.map.to_ron_string().as_bytes()).map_err(|e| to_py(&e))
    }
}

/// Reads and validates a RON map file.
#[pyfunction]
fn load_map(path: PathBuf) -> PyResult<PyMap> {
    let map = map_io::load_map(&path).map_err(|e| to_py(&e))?;
    Ok(PyMap { inner: Arc::new(MapData { map, has_endpoints: true }) })
}

/// An obstacle from the tuples `__init__.py` normalises to (see [`PyMap::_obstacles`]).
fn obstacle_of(item: &Bound<'_, PyAny>, index: usize) -> PyResult<ObstacleShape> {
    let kind: String = item.get_item(0)?.extract()?;
    let bad = |why: &str| config_err(&format!("obstacles[{index}]"), why);
    match kind.as_str() {
        "circle" => {
            let (_, c, r): (String, (f64, f64), f64) = item.extract()?;
            Ok(ObstacleShape::Circle { center: [c.0, c.1], radius: r })
        }
        "rectangle" => {
            let (_, c, s, a): (String, (f64, f64), (f64, f64), f64) = item.extract()?;
            Ok(ObstacleShape::Rectangle { center: [c.0, c.1], size: [s.0, s.1], angle: a })
        }
        "polygon" => {
            let (_, v): (String, Vec<(f64, f64)>) = item.extract()?;
            Ok(ObstacleShape::Polygon { vertices: v.into_iter().map(|(x, y)| [x, y]).collect() })
        }
        other => Err(bad(&format!("unknown obstacle kind {other:?}"))),
    }
}

/// Validates a map built from Python values exactly as a map file is validated: the values are
/// written as RON ([`map_io::to_ron_string`], exact to the bit) and parsed by the loader's own
/// parser. Errors name `Map(...)` and the obstacle or field; the line and column of the
/// generated text would mean nothing to the caller, so they are dropped (as `import-ros` does).
#[pyfunction]
#[pyo3(signature = (name, bounds, obstacles, start, goal))]
fn map_from_shapes(
    name: String,
    bounds: ((f64, f64), (f64, f64)),
    obstacles: Vec<Bound<'_, PyAny>>,
    start: (f64, f64, Option<f64>),
    goal: (f64, f64, Option<f64>),
) -> PyResult<PyMap> {
    let shapes = obstacles.iter().enumerate().map(|(i, o)| obstacle_of(o, i)).collect::<PyResult<Vec<_>>>()?;
    let b = Bounds { min: Point::new(bounds.0 .0, bounds.0 .1), max: Point::new(bounds.1 .0, bounds.1 .1) };
    let text = map_io::to_ron_string(
        &name,
        &b,
        Point::new(start.0, start.1),
        Point::new(goal.0, goal.1),
        (start.2, goal.2),
        &shapes,
    );
    let label = Path::new("Map(...)");
    let map = map_io::parse_map(&text, label).map_err(|e| to_py(&without_location(e, label)))?;
    Ok(PyMap { inner: Arc::new(MapData { map, has_endpoints: true }) })
}

/// An error about generated text, naming `file` without a line and column.
fn without_location(e: Error, file: &Path) -> Error {
    match e {
        Error::Invalid { item, message, .. } => Error::invalid(file, item, message),
        Error::Syntax { message, .. } => Error::invalid(file, "map", message),
        e => e,
    }
}

/// A ROS map_server map (YAML + PGM/PNG) as `slimepath import-ros` converts it: every occupied
/// cell (and unknown one unless `unknown_free`) in exact rectangles. Without `start`/`goal` the
/// map has none, and `plan` must be given them.
#[pyfunction]
#[pyo3(signature = (yaml, start=None, goal=None, unknown_free=false))]
fn map_from_ros(
    yaml: PathBuf,
    start: Option<(f64, f64, Option<f64>)>,
    goal: Option<(f64, f64, Option<f64>)>,
    unknown_free: bool,
) -> PyResult<(PyMap, Vec<String>)> {
    let grid = ros_map::load_ros_map(&yaml).map_err(|e| to_py(&e))?;
    let max = ros_map::MAX_RECTANGLES;
    let obstacles = grid.obstacles_at_most(unknown_free, max).ok_or_else(|| {
        let message = format!(
            "the blocking cells make more than {max} rectangles, more than a {} MiB map holds; clean up \
             isolated cells or downsample the image",
            map_io::MAX_FILE_BYTES >> 20
        );
        to_py(&Error::invalid(&grid.meta.image, "map", message))
    })?;
    let bounds = grid.bounds();
    let has_endpoints = start.is_some() && goal.is_some();
    if start.is_some() != goal.is_some() {
        return Err(config_err("start/goal", "give both or neither"));
    }
    // Placeholders (the middle of the map) when the caller gives none: the loader needs a
    // start and a goal in the bounds, and `plan` refuses a map without real ones.
    let mid = ((bounds.min.x + bounds.max.x) / 2.0, (bounds.min.y + bounds.max.y) / 2.0, None);
    let (s, g) = (start.unwrap_or(mid), goal.unwrap_or((mid.0 + 1e-3, mid.1, None)));
    let name = yaml.file_stem().map_or_else(|| "ros map".to_string(), |s| s.to_string_lossy().into_owned());
    let text =
        map_io::to_ron_string(&name, &bounds, Point::new(s.0, s.1), Point::new(g.0, g.1), (s.2, g.2), &obstacles);
    let mut map = map_io::parse_map(&text, &yaml).map_err(|e| to_py(&without_location(e, &yaml)))?;
    map.path = yaml.clone();
    if has_endpoints {
        // As import-ros: start and goal in free space for a point (the robot's footprint is
        // checked when it plans).
        slimepath::planner::check_endpoints(&map.world, &Robot::paper_point(), &map.endpoints())
            .map_err(|e| errors::with_context(&e, &format!("{} with start/goal", yaml.display())))?;
    }
    Ok((PyMap { inner: Arc::new(MapData { map, has_endpoints }) }, grid.warnings.clone()))
}

/// A robot: footprint, limits and capabilities; immutable, shared by the plans made with it.
#[pyclass(name = "_Robot", module = "slimepath._slimepath", frozen)]
pub struct PyRobot {
    pub(crate) robot: Arc<Robot>,
    /// What the report's `robot` field says: the URDF path, or how it was built.
    pub(crate) label: String,
}

#[pymethods]
impl PyRobot {
    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.robot.name.clone()
    }
    /// Curvature limit κ_max, 1/m (None: unconstrained).
    #[getter]
    fn max_curvature(&self) -> Option<f64> {
        self.robot.max_curvature
    }
    /// Sharpness limit σ_max = max |dκ/ds|, 1/m² (None: unconstrained).
    #[getter]
    fn max_sharpness(&self) -> Option<f64> {
        self.robot.max_sharpness
    }
    /// May drive backwards.
    #[getter]
    fn reverse(&self) -> bool {
        self.robot.capabilities.reverse
    }
    /// May turn on the spot.
    #[getter]
    fn rotate_in_place(&self) -> bool {
        self.robot.capabilities.rotate_in_place
    }
    /// The URDF path, or how the robot was built.
    #[getter]
    fn source(&self) -> String {
        self.label.clone()
    }
    /// Outlines of the footprint's pieces in `base_link` (discs as 32-gons), m.
    fn _outlines(&self) -> Vec<Vec<(f64, f64)>> {
        self.robot.footprint.pieces().iter().map(|p| p.outline().into_iter().map(|v| (v[0], v[1])).collect()).collect()
    }
    /// A one-line description (as `slimepath info` prints it).
    fn describe(&self) -> String {
        urdf::describe(&self.robot)
    }
    /// A copy with other limits or capabilities (None keeps the current value; a limit of
    /// `float('inf')` removes it).
    #[pyo3(signature = (*, max_curvature=None, max_sharpness=None, reverse=None, rotate_in_place=None, padding=None))]
    fn _replace(
        &self,
        max_curvature: Option<f64>,
        max_sharpness: Option<f64>,
        reverse: Option<bool>,
        rotate_in_place: Option<bool>,
        padding: Option<f64>,
    ) -> PyResult<PyRobot> {
        let mut r = (*self.robot).clone();
        options::apply_robot_options(&mut r, max_curvature, max_sharpness, reverse, rotate_in_place)?;
        options::pad(&mut r, padding)?;
        Ok(PyRobot { robot: Arc::new(r), label: self.label.clone() })
    }
}

/// Loads a URDF robot; returns it with the loader's warnings.
#[pyfunction]
#[pyo3(signature = (path, package_paths=None, ignore_links=None))]
fn load_robot(
    path: PathBuf,
    package_paths: Option<Vec<(String, PathBuf)>>,
    ignore_links: Option<Vec<String>>,
) -> PyResult<(PyRobot, Vec<String>)> {
    let mut options = urdf::UrdfOptions::default();
    options.package_paths = package_paths.unwrap_or_default();
    options.ignore_links = ignore_links.unwrap_or_default();
    let options = options.with_ros_environment();
    let report = urdf::load_robot_report(&path, &options).map_err(|e| to_py(&e))?;
    Ok((PyRobot { robot: Arc::new(report.robot), label: path.display().to_string() }, report.warnings))
}

/// A robot from footprint pieces (`("disc", (cx, cy), r)`, `("rectangle", (cx, cy), (l, w),
/// yaw)`; none: a point), with limits and capabilities. Built from [`Robot::paper_point`] and
/// then assigned, never as a struct literal, so the core may add fields.
#[pyfunction]
#[pyo3(signature = (name, label, pieces, max_curvature=None, max_sharpness=None, reverse=false, rotate_in_place=false))]
fn robot_from_pieces(
    name: String,
    label: String,
    pieces: Vec<Bound<'_, PyAny>>,
    max_curvature: Option<f64>,
    max_sharpness: Option<f64>,
    reverse: bool,
    rotate_in_place: bool,
) -> PyResult<PyRobot> {
    let mut shapes = Vec::new();
    for (i, p) in pieces.iter().enumerate() {
        let kind: String = p.get_item(0)?.extract()?;
        let field = format!("footprint piece {i}");
        let positive = |v: f64, what: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(config_err(&field, &format!("{what} must be a finite length > 0 m, got {v}")))
            }
        };
        let finite = |c: (f64, f64)| {
            if c.0.is_finite() && c.1.is_finite() {
                Ok([c.0, c.1])
            } else {
                Err(config_err(&field, &format!("center ({}, {}) must be finite", c.0, c.1)))
            }
        };
        shapes.push(match kind.as_str() {
            "disc" => {
                let (_, c, r): (String, (f64, f64), f64) = p.extract()?;
                FootprintShape::Disc { center: finite(c)?, radius: positive(r, "radius")? }
            }
            "rectangle" => {
                let (_, c, s, yaw): (String, (f64, f64), (f64, f64), f64) = p.extract()?;
                if !yaw.is_finite() {
                    return Err(config_err(&field, &format!("yaw must be finite, got {yaw}")));
                }
                FootprintShape::Rectangle {
                    center: finite(c)?,
                    size: [positive(s.0, "length")?, positive(s.1, "width")?],
                    yaw,
                }
            }
            other => return Err(config_err(&field, &format!("unknown piece kind {other:?}"))),
        });
    }
    let mut r = Robot::paper_point();
    r.name = name;
    r.footprint = if shapes.is_empty() {
        Footprint::point()
    } else {
        Footprint::from_pieces(shapes).ok_or_else(|| config_err("footprint", "the pieces do not make a footprint"))?
    };
    // No limit unless given: the paper's point has κ ≤ 1/m, which a caller of Robot.point()
    // who gives none did not ask for.
    r.max_curvature = None;
    r.curvature_source = CurvatureSource::Unconstrained;
    r.max_sharpness = None;
    r.sharpness_source = SharpnessSource::Unconstrained;
    options::apply_robot_options(&mut r, max_curvature, max_sharpness, Some(reverse), Some(rotate_in_place))?;
    Ok(PyRobot { robot: Arc::new(r), label })
}

/// A plan's JSON report, either kind: what `plan --out FILE.json` writes.
#[derive(Clone)]
pub(crate) enum Report {
    /// One forward curve.
    Forward(Box<PlanReport>),
    /// Segments with cusps or turns on the spot.
    Maneuvers(Box<ManeuverReport>),
}

/// What a plan made in this process keeps for its pictures and its failure sentence.
struct Context {
    map: Arc<MapData>,
    /// The robot planned for (with the padding applied).
    robot: Robot,
    plan: AnyPlan,
}

/// A plan: made by [`plan`] or read back by [`load_plan`].
#[pyclass(name = "_Plan", module = "slimepath._slimepath", frozen)]
pub struct PyPlan {
    /// Present for a plan made here; a plan read from a file has only its report.
    context: Option<Context>,
    /// Built on first use (the report samples the path every 5 cm and computes its metrics,
    /// which a caller who only wants the length should not pay for).
    report: OnceLock<Report>,
    /// Which stage of the pipeline made it (`route-first`, `forward-planner`, `route-fallback`;
    /// None when read from a file).
    stage: Option<&'static str>,
    padding: f64,
    seed: u64,
    labels: (String, String),
    endpoints: slimepath::task::Endpoints,
}

impl PyPlan {
    pub(crate) fn report(&self) -> &Report {
        self.report.get_or_init(|| {
            let c = self.context.as_ref().expect("a plan without a report has a context");
            let (map, robot) = (Path::new(&self.labels.0), Path::new(&self.labels.1));
            match &c.plan {
                AnyPlan::Forward(p) => {
                    let mut report = PlanReport::new(p, map, robot).with_sharpness_limit(c.robot.max_sharpness);
                    report.padding = self.padding;
                    Report::Forward(Box::new(report))
                }
                AnyPlan::Maneuvers(p) => {
                    let r = &c.robot;
                    let report = ManeuverReport::new(
                        p,
                        r.capabilities,
                        r.max_curvature,
                        self.seed,
                        map,
                        robot,
                        self.padding,
                        &self.endpoints,
                    )
                    .with_sharpness_limit(r.max_sharpness);
                    Report::Maneuvers(Box::new(report))
                }
            }
        })
    }

    fn report_value(&self) -> PyResult<serde_json::Value> {
        let v = match self.report() {
            Report::Forward(r) => serde_json::to_value(r),
            Report::Maneuvers(r) => serde_json::to_value(r),
        };
        v.map_err(|e| errors::output_err(&format!("serialising the report: {e}")))
    }

    /// The bytes `plan --out` writes in `format` (`json`, `csv`, `nav-path`, `geojson`), or a
    /// picture (`svg`, `profile`), which needs the map and robot of a plan made here.
    fn encode(&self, format: &str, frame_id: &str) -> PyResult<Vec<u8>> {
        let ser = |e: serde_json::Error| errors::output_err(&format!("serialising the report: {e}"));
        Ok(match (self.report(), format) {
            (Report::Forward(r), "json") => serde_json::to_vec_pretty(r).map_err(ser)?,
            (Report::Maneuvers(r), "json") => serde_json::to_vec_pretty(r).map_err(ser)?,
            (Report::Forward(r), "csv") => output::samples_csv(&r.samples).into_bytes(),
            (Report::Maneuvers(r), "csv") => mout::maneuver_csv(&r.samples).into_bytes(),
            (Report::Forward(r), "nav-path") => output::nav_path_yaml(r, frame_id).into_bytes(),
            (Report::Maneuvers(r), "nav-path") => mout::maneuver_nav_path_yaml(r, frame_id).into_bytes(),
            (Report::Forward(r), "geojson") => serde_json::to_vec(&output::geojson(r)).map_err(ser)?,
            (Report::Maneuvers(r), "geojson") => serde_json::to_vec(&mout::maneuver_geojson(r)).map_err(ser)?,
            (report, "svg" | "profile") => {
                let Some(c) = &self.context else {
                    return Err(config_err(
                        "format",
                        &format!("{format:?} draws the map and robot: only for a plan made in this process"),
                    ));
                };
                let (m, r) = (&c.map.map, &c.robot);
                let title =
                    |method: &str, seed: u64| format!("{} — {method} (seed {seed}): κ, dκ/ds and clearance", m.name);
                let text = match (report, &c.plan, format) {
                    (Report::Forward(_), AnyPlan::Forward(p), "svg") => output::plan_svg(&m.world, r, p, &m.name),
                    (Report::Forward(rep), _, _) => {
                        output::profile_svg(&m.world, r, rep, &title(&rep.method, rep.seed))
                    }
                    (Report::Maneuvers(rep), _, "svg") => mout::maneuver_svg(&m.world, r, rep, &m.name),
                    (Report::Maneuvers(rep), _, _) => {
                        mout::maneuver_profile_svg(&m.world, r, rep, &title(&rep.method, rep.seed))
                    }
                };
                text.into_bytes()
            }
            (_, other) => {
                return Err(config_err(
                    "format",
                    &format!("unknown format {other:?}: json, csv, nav-path, geojson, svg or profile"),
                ))
            }
        })
    }
}

#[pymethods]
impl PyPlan {
    /// Certified feasible.
    #[getter]
    fn feasible(&self) -> bool {
        match (&self.context, self.report.get()) {
            (Some(c), _) => c.plan.feasible(),
            (None, Some(Report::Forward(r))) => r.feasible,
            (None, Some(Report::Maneuvers(r))) => r.feasible,
            (None, None) => false,
        }
    }
    /// Length driven, m.
    #[getter]
    fn length(&self) -> f64 {
        match (&self.context, self.report.get()) {
            (Some(c), _) => c.plan.length(),
            (None, Some(Report::Forward(r))) => r.length,
            (None, Some(Report::Maneuvers(r))) => r.length,
            (None, None) => f64::NAN,
        }
    }
    /// `forward` (one curve) or `maneuvers` (segments with cusps or turns on the spot).
    #[getter]
    fn kind(&self) -> &'static str {
        match self.report.get().map(|r| matches!(r, Report::Forward(_))) {
            Some(true) => "forward",
            Some(false) => "maneuvers",
            None => match &self.context {
                Some(Context { plan: AnyPlan::Forward(_), .. }) => "forward",
                _ => "maneuvers",
            },
        }
    }
    /// The seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.seed
    }
    /// The pipeline stage that made it, or None for a plan read from a file.
    #[getter]
    fn stage(&self) -> Option<&'static str> {
        self.stage
    }
    /// Why it is not feasible, as the CLI says it (None when feasible or read from a file).
    #[getter]
    fn failure_message(&self) -> Option<String> {
        match &self.context {
            Some(Context { plan: AnyPlan::Forward(p), map, robot }) if !p.feasible() => {
                Some(output::failure_message(&p.certificate, robot.max_curvature, &map.map.world))
            }
            _ => None,
        }
    }
    /// The JSON report (`plan --out FILE.json`), pretty-printed unless `pretty` is false;
    /// `samples=False` leaves the samples out (faster to parse for a summary).
    #[pyo3(signature = (pretty=true, samples=true))]
    fn to_json(&self, pretty: bool, samples: bool) -> PyResult<String> {
        if pretty && samples {
            return String::from_utf8(self.encode("json", "map")?).map_err(|e| errors::output_err(&e.to_string()));
        }
        let mut v = self.report_value()?;
        if !samples {
            if let Some(o) = v.as_object_mut() {
                o.remove("samples");
            }
        }
        let text = if pretty { serde_json::to_string_pretty(&v) } else { serde_json::to_string(&v) };
        text.map_err(|e| errors::output_err(&e.to_string()))
    }
    /// The samples every 5 cm as NumPy arrays: `s, x, y, theta, kappa, dkappa` (float64, m,
    /// rad, 1/m, 1/m²), `direction` (int8: +1 forward, −1 reverse, 0 turning on the spot) and
    /// `segment` (int64, from 0).
    fn _samples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        type Cols = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<i8>, Vec<i64>);
        let mut c: Cols = Default::default();
        let mut push = |s, x, y, t, k, dk, d, seg| {
            c.0.push(s);
            c.1.push(x);
            c.2.push(y);
            c.3.push(t);
            c.4.push(k);
            c.5.push(dk);
            c.6.push(d);
            c.7.push(seg);
        };
        match self.report() {
            Report::Forward(r) => r.samples.iter().for_each(|p| push(p.s, p.x, p.y, p.theta, p.kappa, p.dkappa, 1, 0)),
            Report::Maneuvers(r) => r
                .samples
                .iter()
                .for_each(|p| push(p.s, p.x, p.y, p.theta, p.kappa, p.dkappa, p.direction, p.segment as i64)),
        }
        let d = PyDict::new(py);
        d.set_item("s", PyArray1::from_vec(py, c.0))?;
        d.set_item("x", PyArray1::from_vec(py, c.1))?;
        d.set_item("y", PyArray1::from_vec(py, c.2))?;
        d.set_item("theta", PyArray1::from_vec(py, c.3))?;
        d.set_item("kappa", PyArray1::from_vec(py, c.4))?;
        d.set_item("dkappa", PyArray1::from_vec(py, c.5))?;
        d.set_item("direction", PyArray1::from_vec(py, c.6))?;
        d.set_item("segment", PyArray1::from_vec(py, c.7))?;
        Ok(d)
    }
    /// The file `plan --out` writes, in `format` (`json`, `csv`, `nav-path`, `geojson`; or a
    /// picture: `svg`, `profile`), as bytes.
    #[pyo3(signature = (format, frame_id="map"))]
    fn _encode(&self, format: &str, frame_id: &str) -> PyResult<Vec<u8>> {
        if !options::is_ros_frame_id(frame_id) {
            let why = "is not a ROS frame id: use letters, digits, '_' and '/', not starting with a digit";
            return Err(config_err("frame_id", &format!("{frame_id:?} {why}")));
        }
        self.encode(format, frame_id)
    }
    /// Writes [`Self::_encode`]'s bytes to `path` atomically (a temporary file renamed over it).
    #[pyo3(signature = (path, format, frame_id="map"))]
    fn _save(&self, path: PathBuf, format: &str, frame_id: &str) -> PyResult<()> {
        let bytes = self._encode(format, frame_id)?;
        output::write_atomic(&path, &bytes).map_err(|e| to_py(&e))
    }
    /// Whether the plan was made in this process (and so can be drawn and re-checked on its map).
    #[getter]
    fn _has_context(&self) -> bool {
        self.context.is_some()
    }
}

/// Reads a plan report that `plan --out FILE.json` (or `Plan.save`) wrote.
#[pyfunction]
fn load_plan(path: PathBuf) -> PyResult<PyPlan> {
    let text = slimepath::io::read_capped_text(&path, output::MAX_PATH_BYTES, "plan file").map_err(|e| to_py(&e))?;
    let syntax = |e: serde_json::Error| {
        let location = (e.line() > 0).then_some(slimepath::error::Location { line: e.line(), column: e.column() });
        to_py(&Error::Syntax { path: path.clone(), location, message: e.to_string() })
    };
    let value: serde_json::Value = serde_json::from_str(&text).map_err(syntax)?;
    let invalid =
        |e: serde_json::Error| to_py(&Error::invalid(&path, "report", format!("not a slimepath plan report: {e}")));
    let (report, seed, padding, labels, endpoints) = if value.get("segments").is_some() {
        let r: ManeuverReport = serde_json::from_value(value).map_err(invalid)?;
        let e = slimepath::task::Endpoints {
            start: Point::new(r.start[0], r.start[1]),
            goal: Point::new(r.goal[0], r.goal[1]),
            headings: slimepath::geometry::curve::EndHeadings { start: r.start_heading, goal: r.goal_heading },
        };
        let (seed, padding, labels) = (r.seed, r.padding, (r.map.clone(), r.robot.clone()));
        (Report::Maneuvers(Box::new(r)), seed, padding, labels, e)
    } else {
        let r: PlanReport = serde_json::from_value(value).map_err(invalid)?;
        let (start, goal) = (r.start.unwrap_or([f64::NAN; 2]), r.goal.unwrap_or([f64::NAN; 2]));
        let e = slimepath::task::Endpoints {
            start: Point::new(start[0], start[1]),
            goal: Point::new(goal[0], goal[1]),
            headings: slimepath::geometry::curve::EndHeadings { start: r.start_heading, goal: r.goal_heading },
        };
        let (seed, padding, labels) = (r.seed, r.padding, (r.map.clone(), r.robot.clone()));
        (Report::Forward(Box::new(r)), seed, padding, labels, e)
    };
    let cell = OnceLock::new();
    let _ = cell.set(report);
    Ok(PyPlan { context: None, report: cell, stage: None, padding, seed, labels, endpoints })
}

/// Plans on `map` for `robot` through the core's pipeline, with the GIL released. See
/// `slimepath.plan` for the arguments; their ranges are the CLI's.
#[pyfunction]
#[pyo3(signature = (map, robot, start=None, goal=None, *, method="slimepath".to_string(), seed=None, time_limit=None,
    reverse=None, rotate_in_place=None, iterations=None, population=20, samples=100, max_nodes=4, max_curvature=None,
    max_sharpness=None, padding=None, smooth_route=false, knots="uniform".to_string(), collision="swept".to_string(),
    reverse_penalty=None, cusp_penalty=None, spin_penalty=None, parallel=false))]
fn plan(
    py: Python<'_>,
    map: &PyMap,
    robot: &PyRobot,
    start: Option<Vec<f64>>,
    goal: Option<Vec<f64>>,
    method: String,
    seed: Option<u64>,
    time_limit: Option<f64>,
    reverse: Option<bool>,
    rotate_in_place: Option<bool>,
    iterations: Option<usize>,
    population: usize,
    samples: usize,
    max_nodes: usize,
    max_curvature: Option<f64>,
    max_sharpness: Option<f64>,
    padding: Option<f64>,
    smooth_route: bool,
    knots: String,
    collision: String,
    reverse_penalty: Option<f64>,
    cusp_penalty: Option<f64>,
    spin_penalty: Option<f64>,
    parallel: bool,
) -> PyResult<PyPlan> {
    let seed = seed.unwrap_or_else(options::clock_seed);
    let settings = options::Settings {
        method,
        seed,
        time_limit,
        iterations,
        population,
        samples,
        max_nodes,
        smooth_route,
        knots,
        collision,
        penalties: (reverse_penalty, cusp_penalty, spin_penalty),
        parallel,
    };
    let config = options::planner_config(&settings)?;
    let data = Arc::clone(&map.inner);
    let endpoints = options::endpoints(&data, start.as_deref(), goal.as_deref())?;
    let mut r = (*robot.robot).clone();
    options::apply_robot_options(&mut r, max_curvature, max_sharpness, reverse, rotate_in_place)?;
    let padding = options::pad(&mut r, padding)?;
    // The core plans without the GIL: the map and the robot are owned or shared read-only,
    // so other Python threads run (and plan) meanwhile.
    let outcome: Result<PlanOutcome, Error> =
        py.detach(|| slimepath::maneuver::plan_pipeline(&data.map.world, &r, endpoints, &config, None));
    let outcome =
        outcome.map_err(|e| errors::planning_err(&e, &data.map, start.is_some() || goal.is_some(), padding))?;
    let labels = (data.map.path.display().to_string(), robot.label.clone());
    Ok(PyPlan {
        stage: Some(outcome.provenance.stage.name()),
        context: Some(Context { map: data, robot: r, plan: outcome.plan }),
        report: OnceLock::new(),
        padding,
        seed,
        labels,
        endpoints,
    })
}

/// The extension module.
#[pymodule]
fn _slimepath(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<PyMap>()?;
    m.add_class::<PyRobot>()?;
    m.add_class::<PyPlan>()?;
    m.add_function(wrap_pyfunction!(load_map, m)?)?;
    m.add_function(wrap_pyfunction!(map_from_shapes, m)?)?;
    m.add_function(wrap_pyfunction!(map_from_ros, m)?)?;
    m.add_function(wrap_pyfunction!(load_robot, m)?)?;
    m.add_function(wrap_pyfunction!(robot_from_pieces, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(load_plan, m)?)?;
    m.add_function(wrap_pyfunction!(check::check, m)?)?;
    m.add("METHODS", slimepath::planner::Method::NAMES.to_vec())?;
    m.add("CORE_VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
