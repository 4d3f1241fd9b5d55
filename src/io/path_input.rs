//! Path *input*: reading a path file for `check`, whichever planner wrote it.
//!
//! `slimepath check` certifies paths from any source, so [`read_path`] accepts every format
//! slimepath writes and the common ones other planners write:
//!
//! | file | recognised by | what is read |
//! |---|---|---|
//! | slimepath plan JSON | `.json` or a leading `{` | `nodes` (the exact curve), else `samples`; `start`, `goal`, headings, `padding` |
//! | GeoJSON `Feature` | `.geojson` or a leading `{` | `geometry.coordinates` (x, y; altitude ignored); endpoints and padding from `properties` |
//! | `nav_msgs/Path` YAML | `.yaml`/`.yml`, or a `poses:` line | every `position` under `poses`, flow or block style |
//! | CSV | anything else | the `x` and `y` columns, by header name |
//!
//! A path given as Hermite nodes is rebuilt as the same curve; any other path is a list of
//! waypoints ([`PathInput::Samples`]) from start to goal. Files are read capped at
//! [`MAX_PATH_BYTES`], a UTF-8 byte-order mark is skipped, and every error names the file and,
//! where it can, the line and the field.
//!
//! ```
//! use slimepath::io::path_input::{read_path, PathInput};
//!
//! let file = std::env::temp_dir().join(format!("slimepath-doc-path-{}.csv", std::process::id()));
//! std::fs::write(&file, "x,y\n0,0\n1.5,0.25\n3,0\n").unwrap();
//! let read = read_path(&file)?;
//! let PathInput::Samples(points) = read.input else { panic!("a CSV is waypoints") };
//! assert_eq!(points.len(), 3);
//! assert_eq!((points[1].x, points[1].y), (1.5, 0.25));
//! assert!(read.endpoints.is_none()); // a CSV does not say what it was planned for
//! std::fs::remove_file(&file).unwrap();
//! # Ok::<(), slimepath::Error>(())
//! ```

use crate::error::Location;
use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
use crate::geometry::{Point, Real};
use crate::task::Endpoints;
use crate::{Error, Result};
use serde::Deserialize;
use std::path::Path;

/// Largest path file `check` reads, bytes (about 400,000 CSV points).
pub const MAX_PATH_BYTES: u64 = 16 << 20;

/// A path read from a file for `check`: points through which the path passes.
#[derive(Debug, Clone)]
pub enum PathInput {
    /// Hermite nodes (start and goal excluded), from a slimepath plan JSON, with the curve's
    /// knot spacing and slope rule when the file gives them.
    Nodes(Vec<Point>, Option<Knots>, Option<Interpolation>),
    /// Waypoints from start to goal (a CSV, a nav_msgs/Path YAML, a GeoJSON LineString, or a
    /// JSON without nodes): the polyline through them.
    Samples(Vec<Point>),
}

/// Start, goal and end headings as a plan file stores them (slimepath 0.x plan JSON and
/// GeoJSON): the curve was built from exactly these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StoredEndpoints {
    /// Start, m.
    pub start: Point,
    /// Goal, m.
    pub goal: Point,
    /// Start heading, rad (`None`: free).
    pub start_heading: Option<Real>,
    /// Goal heading, rad (`None`: free).
    pub goal_heading: Option<Real>,
}

/// A path file for `check`.
#[derive(Debug, Clone)]
pub struct PathFile {
    /// The path.
    pub input: PathInput,
    /// The endpoints the file says the path was built for, when it says.
    pub endpoints: Option<StoredEndpoints>,
    /// The footprint padding the file says the path was certified with, m.
    pub padding: Option<Real>,
}

/// The bytes every text format may start with but none of our parsers expects.
const BOM: char = '\u{feff}';

/// Reads a path file: slimepath's plan JSON (its `nodes`, or else its `samples`), a GeoJSON
/// `Feature` with a `LineString`, a `nav_msgs/Path` YAML (`poses[].pose.position.x/y`, flow or
/// block style), or a CSV with `x` and `y` columns. A UTF-8 byte-order mark is skipped.
///
/// # Errors
/// [`Error::Syntax`] / [`Error::Invalid`] naming the file, line and field.
pub fn read_path(path: &Path) -> Result<PathFile> {
    let raw = crate::io::read_capped_text(path, MAX_PATH_BYTES, "path file")?;
    // Spreadsheet programs on Windows write CSV with a byte-order mark; it is not data.
    let text = raw.strip_prefix(BOM).unwrap_or(&raw);
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    let is_json = matches!(ext.as_str(), "json" | "geojson") || text.trim_start().starts_with('{');
    let is_yaml = matches!(ext.as_str(), "yaml" | "yml")
        || (!is_json && text.lines().any(|l| l.trim_start().starts_with("poses:")));
    let file = if is_json {
        read_json(path, text)?
    } else {
        let input = PathInput::Samples(if is_yaml { read_nav_path_yaml(path, text)? } else { read_csv(path, text)? });
        PathFile { input, endpoints: None, padding: None }
    };
    let pts = match &file.input {
        PathInput::Nodes(p, ..) | PathInput::Samples(p) => p,
    };
    if let Some(i) = pts.iter().position(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(Error::invalid(path, format!("point {i}"), "coordinate is NaN or infinite"));
    }
    if let PathInput::Samples(p) = &file.input {
        if p.len() < 2 {
            return Err(Error::invalid(path, "path", format!("a path needs at least 2 points, got {}", p.len())));
        }
    }
    Ok(file)
}

/// A sample of a plan JSON: only its position is read.
#[derive(Deserialize)]
struct Xy {
    x: Real,
    y: Real,
}

/// A GeoJSON geometry.
#[derive(Deserialize)]
struct Geometry {
    // GeoJSON positions may carry an altitude (and more): x and y are the first two.
    coordinates: Vec<Vec<Real>>,
}

/// A GeoJSON feature's `properties`, as [`super::output::geojson`] writes them.
#[derive(Deserialize, Default)]
struct Properties {
    #[serde(default)]
    start: Option<[Real; 2]>,
    #[serde(default)]
    goal: Option<[Real; 2]>,
    #[serde(default)]
    start_heading_rad: Option<Real>,
    #[serde(default)]
    goal_heading_rad: Option<Real>,
    #[serde(default)]
    padding_m: Option<Real>,
}

/// A plan JSON or a GeoJSON feature: every field either may have, all optional.
#[derive(Deserialize)]
struct PathJson {
    #[serde(default)]
    nodes: Option<Vec<[Real; 2]>>,
    #[serde(default)]
    samples: Option<Vec<Xy>>,
    #[serde(default)]
    knots: Option<Knots>,
    #[serde(default)]
    interpolation: Option<Interpolation>,
    #[serde(default)]
    start: Option<[Real; 2]>,
    #[serde(default)]
    goal: Option<[Real; 2]>,
    #[serde(default)]
    start_heading: Option<Real>,
    #[serde(default)]
    goal_heading: Option<Real>,
    #[serde(default)]
    padding: Option<Real>,
    // GeoJSON.
    #[serde(default)]
    geometry: Option<Geometry>,
    #[serde(default)]
    properties: Option<Properties>,
}

/// A plan JSON or GeoJSON path file: the path (`nodes`, else `samples`, else the GeoJSON
/// coordinates), and the endpoints and padding it records (top-level fields win over GeoJSON
/// properties).
fn read_json(path: &Path, text: &str) -> Result<PathFile> {
    let doc: PathJson = serde_json::from_str(text).map_err(|e| Error::Syntax {
        path: path.to_path_buf(),
        location: Some(Location { line: e.line(), column: e.column() }),
        message: e.to_string(),
    })?;
    let props = doc.properties.unwrap_or_default();
    let (start, goal) = (doc.start.or(props.start), doc.goal.or(props.goal));
    let (sh, gh) = (doc.start_heading.or(props.start_heading_rad), doc.goal_heading.or(props.goal_heading_rad));
    let padding = doc.padding.or(props.padding_m);
    let endpoints = stored_endpoints(path, (start, goal), (sh, gh), padding)?;
    let input = match (doc.nodes, doc.samples, doc.geometry) {
        (Some(n), ..) => {
            PathInput::Nodes(n.iter().map(|p| Point::new(p[0], p[1])).collect(), doc.knots, doc.interpolation)
        }
        (None, Some(s), _) => PathInput::Samples(s.iter().map(|p| Point::new(p.x, p.y)).collect()),
        (None, None, Some(g)) => {
            if let Some(i) = g.coordinates.iter().position(|p| p.len() < 2) {
                return Err(Error::invalid(
                    path,
                    format!("geometry.coordinates[{i}]"),
                    format!("a position needs x and y, got {} number(s)", g.coordinates[i].len()),
                ));
            }
            PathInput::Samples(g.coordinates.iter().map(|p| Point::new(p[0], p[1])).collect())
        }
        (None, None, None) => {
            return Err(Error::invalid(
                path,
                "path",
                "the JSON has neither `nodes` nor `samples` (nor a GeoJSON `geometry.coordinates`)",
            ))
        }
    };
    Ok(PathFile { input, endpoints, padding })
}

/// The endpoints a JSON file records, checked: finite positions and headings, a padding ≥ 0 m,
/// and a start and a goal together or neither.
fn stored_endpoints(
    path: &Path,
    (start, goal): (Option<[Real; 2]>, Option<[Real; 2]>),
    (sh, gh): (Option<Real>, Option<Real>),
    padding: Option<Real>,
) -> Result<Option<StoredEndpoints>> {
    for (name, v) in [("start", start), ("goal", goal)] {
        if let Some(p) = v {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(Error::invalid(path, name, "coordinate is NaN or infinite"));
            }
        }
    }
    for (name, v) in [("start_heading", sh), ("goal_heading", gh)] {
        if v.is_some_and(|h| !h.is_finite()) {
            return Err(Error::invalid(path, name, "is NaN or infinite"));
        }
    }
    if let Some(p) = padding {
        if !(p.is_finite() && p >= 0.0) {
            return Err(Error::invalid(path, "padding", format!("must be a finite distance ≥ 0 m, got {p}")));
        }
    }
    match (start, goal) {
        (Some(s), Some(g)) => Ok(Some(StoredEndpoints {
            start: Point::new(s[0], s[1]),
            goal: Point::new(g[0], g[1]),
            start_heading: sh,
            goal_heading: gh,
        })),
        (None, None) => Ok(None),
        (Some(_), None) => Err(Error::invalid(path, "goal", "the file gives a start but no goal")),
        (None, Some(_)) => Err(Error::invalid(path, "start", "the file gives a goal but no start")),
    }
}

/// The `x` and `y` columns of a CSV with a header line, by name (any other columns, in any
/// order, are ignored); blank lines are skipped, and line numbers count them.
fn read_csv(path: &Path, text: &str) -> Result<Vec<Point>> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err(Error::invalid(path, "path", "the file is empty"));
    };
    let cols: Vec<&str> = header.split(',').map(str::trim).collect();
    let col = |name: &str| cols.iter().position(|c| *c == name);
    let (Some(ix), Some(iy)) = (col("x"), col("y")) else {
        return Err(Error::Invalid {
            path: path.to_path_buf(),
            location: Some(Location { line: 1, column: 1 }),
            item: "header".into(),
            // `{:?}` shows invisible characters (a second BOM, a zero-width space) escaped.
            message: format!("needs `x` and `y` columns, found {header:?}"),
        });
    };
    let mut pts = Vec::new();
    for (i, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let get = |k: usize, name: &str| -> Result<Real> {
            fields.get(k).and_then(|f| f.parse::<Real>().ok()).ok_or_else(|| Error::Invalid {
                path: path.to_path_buf(),
                location: Some(Location { line: i + 1, column: 1 }),
                item: format!("column {name}"),
                message: format!("not a number in {line:?}"),
            })
        };
        pts.push(Point::new(get(ix, "x")?, get(iy, "y")?));
    }
    Ok(pts)
}

/// The endpoints to rebuild a plan file's curve from: the file's own (`stored`), after checking
/// that they agree with `reference` (the map's, or `--start`/`--goal`; `sources` name them for
/// the message). Positions must agree to 1 nm and fixed headings to 1 nrad; a heading the file
/// fixes where the reference leaves it free is kept (it is still a path between the endpoints).
///
/// # Errors
/// [`Error::Invalid`] naming the field and by how much it differs.
pub fn agree(path: &Path, stored: &StoredEndpoints, reference: &Endpoints, sources: (&str, &str)) -> Result<Endpoints> {
    const TOL: Real = 1e-9;
    let hint = "check the path against the endpoints it was planned for with --start/--goal";
    for (what, source, p, want) in
        [("start", sources.0, stored.start, reference.start), ("goal", sources.1, stored.goal, reference.goal)]
    {
        let d = (p - want).length();
        if !(d <= TOL) {
            return Err(Error::invalid(
                path,
                what,
                format!(
                    "the file's {what} ({}, {}) is {d:.6} m from {source} ({}, {}); {hint}",
                    p.x, p.y, want.x, want.y
                ),
            ));
        }
    }
    for (what, source, h, want) in [
        ("start_heading", sources.0, stored.start_heading, reference.headings.start),
        ("goal_heading", sources.1, stored.goal_heading, reference.headings.goal),
    ] {
        match (h, want) {
            (None, Some(w)) => {
                return Err(Error::invalid(
                    path,
                    what,
                    format!("the file's path has a free heading there, {source} fixes it at {w} rad; {hint}"),
                ))
            }
            (Some(h), Some(w)) => {
                let d = (h - w + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
                if !(d.abs() <= TOL) {
                    return Err(Error::invalid(
                        path,
                        what,
                        format!("the file's {h} rad differs from {source}'s {w} rad by {:.6} rad; {hint}", d.abs()),
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(Endpoints {
        start: stored.start,
        goal: stored.goal,
        headings: EndHeadings { start: stored.start_heading, goal: stored.goal_heading },
    })
}

/// The polyline a list of samples describes, from exactly `endpoints.start` to exactly
/// `endpoints.goal`: its first and last samples must be within 1 mm of them (a path written
/// with rounded coordinates), and are replaced by them; exactly repeated points are dropped.
///
/// # Errors
/// [`Error::Invalid`] naming the end that is too far, or when all points coincide.
pub fn waypoints(path: &Path, samples: &[Point], endpoints: &Endpoints) -> Result<Vec<Point>> {
    let tol = 1e-3;
    let (first, last) = (samples[0], samples[samples.len() - 1]);
    for (what, p, want) in [("start", first, endpoints.start), ("goal", last, endpoints.goal)] {
        let d = (p - want).length();
        if !(d <= tol) {
            return Err(Error::invalid(
                path,
                what,
                format!(
                    "the path's {what} ({:.3}, {:.3}) is {d:.3} m from the map's {what} ({:.3}, {:.3})",
                    p.x, p.y, want.x, want.y
                ),
            ));
        }
    }
    let mut pts = samples.to_vec();
    pts[0] = endpoints.start;
    let n = pts.len();
    pts[n - 1] = endpoints.goal;
    pts.dedup();
    if pts.len() < 2 {
        return Err(Error::invalid(path, "path", "all points coincide"));
    }
    Ok(pts)
}

/// The positions of a `nav_msgs/Path` in YAML: every `position` under `poses`, in flow style
/// (`position: {x: 1.0, y: 2.0, z: 0.0}`, as `plan --format nav-path` writes) or block style
/// (`position:` then indented `x:` and `y:` lines, as `ros2 topic echo` prints). Comments after
/// ` #` are ignored; this reads only positions, so it needs no YAML parser.
fn read_nav_path_yaml(path: &Path, text: &str) -> Result<Vec<Point>> {
    let yaml = Yaml { path, lines: text.lines().collect() };
    let mut pts = Vec::new();
    let mut i = 0;
    while i < yaml.lines.len() {
        let line = yaml.line(i);
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix("position:") {
            let rest = rest.trim();
            if let Some(inner) = rest.strip_prefix('{') {
                pts.push(yaml.flow_position(i, inner)?);
            } else if rest.is_empty() {
                let (p, next) = yaml.block_position(i, line.len() - trimmed.len())?;
                pts.push(p);
                i = next;
                continue;
            } else {
                return Err(yaml.at(i + 1, "position", format!("expected a mapping with x and y, got {rest:?}")));
            }
        }
        i += 1;
    }
    Ok(pts)
}

/// The lines of a nav_msgs/Path YAML file, for [`read_nav_path_yaml`].
struct Yaml<'a> {
    path: &'a Path,
    lines: Vec<&'a str>,
}

impl Yaml<'_> {
    /// Line `i` (0-based) without a trailing ` #` comment.
    fn line(&self, i: usize) -> &str {
        self.lines[i].split(" #").next().unwrap_or("")
    }

    /// An [`Error::Invalid`] at 1-based `line`.
    fn at(&self, line: usize, item: &str, message: String) -> Error {
        Error::Invalid {
            path: self.path.to_path_buf(),
            location: Some(Location { line, column: 1 }),
            item: item.to_string(),
            message,
        }
    }

    /// The number `v` of coordinate `key` on 1-based `line`.
    fn number(&self, line: usize, key: &str, v: &str) -> Result<Real> {
        v.trim()
            .parse::<Real>()
            .map_err(|_| self.at(line, &format!("position.{key}"), format!("not a number: {:?}", v.trim())))
    }

    /// A flow-style position on line `i`, `inner` being the text after its `{`.
    fn flow_position(&self, i: usize, inner: &str) -> Result<Point> {
        let inner = inner
            .trim_end()
            .strip_suffix('}')
            .ok_or_else(|| self.at(i + 1, "position", "a flow mapping must end on its line with `}`".into()))?;
        let (mut x, mut y) = (None, None);
        for kv in inner.split(',') {
            let (k, v) = kv.split_once(':').unwrap_or((kv, ""));
            match k.trim() {
                "x" => x = Some(self.number(i + 1, "x", v)?),
                "y" => y = Some(self.number(i + 1, "y", v)?),
                _ => {}
            }
        }
        match (x, y) {
            (Some(x), Some(y)) => Ok(Point::new(x, y)),
            _ => Err(self.at(i + 1, "position", "needs both x and y".into())),
        }
    }

    /// A block-style position whose `position:` line `i` is indented by `indent`: its `x:` and
    /// `y:` lines are the more deeply indented lines that follow. Returns the position and the
    /// index of the first line after the block.
    fn block_position(&self, i: usize, indent: usize) -> Result<(Point, usize)> {
        let (mut x, mut y) = (None, None);
        let mut j = i + 1;
        while j < self.lines.len() {
            let l = self.line(j);
            let t = l.trim_start();
            if t.is_empty() {
                j += 1;
                continue;
            }
            if l.len() - t.len() <= indent {
                break;
            }
            if let Some((k, v)) = t.split_once(':') {
                match k.trim() {
                    "x" => x = Some(self.number(j + 1, "x", v)?),
                    "y" => y = Some(self.number(j + 1, "y", v)?),
                    _ => {}
                }
            }
            j += 1;
        }
        match (x, y) {
            (Some(x), Some(y)) => Ok((Point::new(x, y), j)),
            _ => Err(self.at(i + 1, "position", "needs both x and y".into())),
        }
    }
}
