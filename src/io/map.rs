//! RON map files (`maps/*.ron`): the schema, a validating loader and a writer.
//!
//! ```ron
//! (
//!     name: "paper scenario 1",                        // optional; defaults to the file stem
//!     bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),
//!     start: (-10.0, 10.0),
//!     goal: (10.0, -10.0),
//!     start_heading: None,                             // optional; radians, e.g. Some(0.0)
//!     goal_heading: None,                              // optional
//!     obstacles: [                                     // required, may be []
//!         Circle(center: (-5.9, -2.4), radius: 1.0),
//!         Polygon(vertices: [(1.0, 1.0), (3.0, 1.0), (3.0, 2.0)]),  // simple, either winding
//!         Rectangle(center: (0.0, 5.0), size: (4.0, 0.5), angle: 0.3), // full size; angle in rad
//!     ],
//! )
//! ```
//!
//! Unknown fields are errors. Everything the planner relies on is checked here, once, so that
//! the rest of the crate can assume it: every number is finite, sizes are positive, the bounds
//! are a non-empty box, polygons are simple with non-zero area, and the start and goal lie in
//! the bounds. Errors name the file, the line and column, and the obstacle (`obstacle 3
//! (Polygon)`) or field concerned.
//!
//! ron 0.12 reports positions only for errors it raises itself, not for values that deserialise
//! fine but are semantically wrong (a negative radius). For those, a bracket scan of the text,
//! which has already parsed, finds where each field and obstacle starts.

use crate::error::{Endpoint, Error, Location, Result};
use crate::geometry::{Point, Real};
use crate::world::{signed_area, Bounds, ObstacleShape, World};
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use serde::Deserialize;
use std::fmt::Write as _;
use std::io::Read as _;
use std::path::Path;

/// Largest map file accepted, bytes. Far above any hand-written or generated map (10,000
/// obstacles take about 1 MiB); it stops a wrong path (a log, a disk image) from being read
/// into memory whole.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// The validated map that parsing produces (defined in [`crate::task`]).
pub use crate::task::Map;

impl Map {
    /// The map as RON text in the schema [`parse_map`] reads (see [`to_ron_string`]).
    pub fn to_ron_string(&self) -> String {
        let shapes: Vec<ObstacleShape> = self.world.obstacles().iter().map(|o| o.shape.clone()).collect();
        to_ron_string(
            &self.name,
            &self.world.bounds(),
            self.start,
            self.goal,
            (self.start_heading, self.goal_heading),
            &shapes,
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Schema. Serde names are what appear in ron's messages, hence the renames.

#[derive(Debug, Deserialize)]
#[serde(rename = "Map", deny_unknown_fields)]
struct MapFile {
    // A plain string, not an `Option`: ron would demand `Some("...")`. Empty means "unnamed".
    #[serde(default)]
    name: String,
    bounds: BoundsFile,
    start: [Real; 2],
    goal: [Real; 2],
    #[serde(default)]
    start_heading: Option<Real>,
    #[serde(default)]
    goal_heading: Option<Real>,
    obstacles: Vec<ObstacleFile>,
}

#[derive(Debug, Deserialize)]
#[serde(rename = "Bounds", deny_unknown_fields)]
struct BoundsFile {
    min: [Real; 2],
    max: [Real; 2],
}

#[derive(Debug, Deserialize)]
#[serde(rename = "Obstacle", deny_unknown_fields)]
enum ObstacleFile {
    Circle {
        center: [Real; 2],
        radius: Real,
    },
    Polygon {
        vertices: Vec<[Real; 2]>,
    },
    Rectangle {
        center: [Real; 2],
        size: [Real; 2],
        // An axis-aligned rectangle need not spell out `angle: 0.0`.
        #[serde(default)]
        angle: Real,
    },
}

impl From<ObstacleFile> for ObstacleShape {
    fn from(o: ObstacleFile) -> Self {
        match o {
            ObstacleFile::Circle { center, radius } => ObstacleShape::Circle { center, radius },
            ObstacleFile::Polygon { vertices } => ObstacleShape::Polygon { vertices },
            ObstacleFile::Rectangle { center, size, angle } => ObstacleShape::Rectangle { center, size, angle },
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Loading.

/// Reads and validates a map file.
///
/// # Errors
/// [`Error::Read`] when the file cannot be read; [`Error::Invalid`] when it is larger than
/// [`MAX_FILE_BYTES`] (checked before reading); otherwise whatever [`parse_map`] returns.
pub fn load_map(path: &Path) -> Result<Map> {
    let read_err = |source| Error::Read { path: path.to_path_buf(), source };
    let too_large = |bytes: u64| Error::Invalid {
        path: path.to_path_buf(),
        location: None,
        item: "file".into(),
        message: format!("file too large: {bytes} bytes, more than the {} MiB a map may have", MAX_FILE_BYTES >> 20),
    };
    let meta = std::fs::metadata(path).map_err(read_err)?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large(meta.len()));
    }
    // The metadata can understate the size (a file still being written, a FIFO, /dev/zero), so
    // the read itself is capped as well.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path).map_err(read_err)?.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(read_err)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    let text = match String::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) => {
            let good = e.utf8_error().valid_up_to();
            let bad = e.as_bytes()[good];
            // The valid prefix is text, so its line and column are meaningful.
            let prefix = std::str::from_utf8(&e.as_bytes()[..good]).unwrap_or_default();
            return Err(Error::Syntax {
                path: path.to_path_buf(),
                location: Some(location_at(prefix, good)),
                message: format!("not UTF-8 text (byte 0x{bad:02x} at offset {good}); a map must be a RON text file"),
            });
        }
    };
    parse_map(&text, path)
}

/// Parses and validates map text; `path` is used for messages and for the default name.
///
/// # Errors
/// [`Error::Syntax`] for text that is not RON or not a map (with the line and column ron
/// reports); [`Error::Invalid`] for an unknown, missing or duplicate field and for values that
/// are out of range (non-finite numbers, non-positive sizes, empty or inverted bounds,
/// degenerate or self-intersecting polygons); [`Error::Endpoint`] for a start or goal outside
/// the bounds, saying by how much.
pub fn parse_map(text: &str, path: &Path) -> Result<Map> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::Syntax {
            path: path.to_path_buf(),
            location: None,
            message: "the file is empty; expected a map `(bounds: ..., start: ..., goal: ..., obstacles: [...])`"
                .into(),
        });
    }
    let file: MapFile = ron::from_str(text).map_err(|e| ron_error(e, text, path))?;
    let checker = Checker { path, text, skeleton: std::cell::OnceCell::new() };
    checker.check(&file)?;

    let bounds = Bounds {
        min: Point::new(file.bounds.min[0], file.bounds.min[1]),
        max: Point::new(file.bounds.max[0], file.bounds.max[1]),
    };
    let start = Point::new(file.start[0], file.start[1]);
    let goal = Point::new(file.goal[0], file.goal[1]);
    let shapes: Vec<ObstacleShape> = file.obstacles.into_iter().map(ObstacleShape::from).collect();
    let kinds: Vec<&'static str> = shapes.iter().map(ObstacleShape::kind).collect();
    let world = World::new(bounds, shapes).map_err(|e| {
        let kind = kinds.get(e.index).copied().unwrap_or("?");
        checker.invalid(format!("obstacle {} ({kind})", e.index), e.message, &[F("obstacles"), I(e.index)])
    })?;
    let name = if file.name.trim().is_empty() {
        path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
    } else {
        file.name
    };
    Ok(Map {
        name,
        path: path.to_path_buf(),
        world,
        start,
        goal,
        start_heading: file.start_heading,
        goal_heading: file.goal_heading,
    })
}

/// Turns a ron error into ours: schema mistakes (unknown, missing or duplicate field, unknown
/// obstacle kind) become [`Error::Invalid`] naming the field and, when the scan finds it, the
/// obstacle; everything else is [`Error::Syntax`].
fn ron_error(e: ron::error::SpannedError, text: &str, path: &Path) -> Error {
    use ron::error::Error as R;
    let location = Some(Location { line: e.span.start.line, column: e.span.start.col });
    let list = |names: &[&str]| names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
    let schema_message = match &e.code {
        R::NoSuchStructField { expected, found, .. } => {
            Some(format!("unknown field `{found}`; expected one of {}", list(expected)))
        }
        R::MissingStructField { field, .. } => Some(format!("missing field `{field}`")),
        R::DuplicateStructField { field, .. } => Some(format!("field `{field}` appears twice")),
        R::NoSuchEnumVariant { expected, found, .. } => {
            Some(format!("unknown obstacle kind `{found}`; expected one of {}", list(expected)))
        }
        _ => None,
    };
    let offset = offset_of(text, e.span.start.line, e.span.start.col);
    let item = Skeleton::parse(text).and_then(|s| s.item_at(offset));
    match schema_message {
        Some(message) => {
            Error::Invalid { path: path.to_path_buf(), location, item: item.unwrap_or_else(|| "map".into()), message }
        }
        None => Error::Syntax {
            path: path.to_path_buf(),
            location,
            message: match item {
                Some(item) => format!("{} (in {item})", e.code),
                None => e.code.to_string(),
            },
        },
    }
}

// ---------------------------------------------------------------------------------------------
// Writing.

/// Formats a number so that ron reads back exactly the same `f64`: Rust's `{:?}` is the
/// shortest representation that round-trips, always with a decimal point or exponent, and
/// spells the non-finite values `NaN`, `inf` and `-inf` as ron does.
fn num(x: Real) -> String {
    format!("{x:?}")
}

fn pair(p: [Real; 2]) -> String {
    format!("({}, {})", num(p[0]), num(p[1]))
}

/// Writes a map in the schema [`parse_map`] reads, one obstacle per line. Numbers are written
/// exactly, so parsing the text gives back the same values bit for bit; the text is not
/// validated (a generator's bug shows up when the file is loaded, with a location).
pub fn to_ron_string(
    name: &str,
    bounds: &Bounds,
    start: Point,
    goal: Point,
    headings: (Option<Real>, Option<Real>),
    obstacles: &[ObstacleShape],
) -> String {
    let heading = |h: Option<Real>| h.map_or_else(|| "None".to_string(), |h| format!("Some({})", num(h)));
    // ron's own string writer does RON's escaping (quotes, backslashes, control characters).
    let name = ron::to_string(name).unwrap_or_else(|_| format!("{name:?}"));
    let mut out = String::new();
    let _ = writeln!(out, "(");
    let _ = writeln!(out, "    name: {name},");
    let _ = writeln!(
        out,
        "    bounds: (min: {}, max: {}),",
        pair([bounds.min.x, bounds.min.y]),
        pair([bounds.max.x, bounds.max.y])
    );
    let _ = writeln!(out, "    start: {},", pair([start.x, start.y]));
    let _ = writeln!(out, "    goal: {},", pair([goal.x, goal.y]));
    let _ = writeln!(out, "    start_heading: {},", heading(headings.0));
    let _ = writeln!(out, "    goal_heading: {},", heading(headings.1));
    if obstacles.is_empty() {
        let _ = writeln!(out, "    obstacles: [],");
    } else {
        let _ = writeln!(out, "    obstacles: [");
        for o in obstacles {
            let _ = match o {
                ObstacleShape::Circle { center, radius } => {
                    writeln!(out, "        Circle(center: {}, radius: {}),", pair(*center), num(*radius))
                }
                ObstacleShape::Rectangle { center, size, angle } => writeln!(
                    out,
                    "        Rectangle(center: {}, size: {}, angle: {}),",
                    pair(*center),
                    pair(*size),
                    num(*angle)
                ),
                ObstacleShape::Polygon { vertices } => {
                    let v: Vec<String> = vertices.iter().map(|p| pair(*p)).collect();
                    writeln!(out, "        Polygon(vertices: [{}]),", v.join(", "))
                }
            };
        }
        let _ = writeln!(out, "    ],");
    }
    out.push_str(")\n");
    out
}

// ---------------------------------------------------------------------------------------------
// Semantic validation.

/// One step of a path into the file's structure, for locating an error.
#[derive(Clone, Copy)]
enum Step<'a> {
    /// A named field.
    F(&'a str),
    /// An element of a list or tuple.
    I(usize),
}
use Step::{F, I};

struct Checker<'a> {
    path: &'a Path,
    text: &'a str,
    /// Built on the first error only: valid maps, the common case, never pay for the scan.
    skeleton: std::cell::OnceCell<Option<Skeleton>>,
}

impl Checker<'_> {
    fn invalid(&self, item: impl Into<String>, message: impl Into<String>, at: &[Step]) -> Error {
        let skeleton = self.skeleton.get_or_init(|| Skeleton::parse(self.text));
        let location = skeleton.as_ref().and_then(|s| s.find(at)).map(|offset| location_at(self.text, offset));
        Error::Invalid { path: self.path.to_path_buf(), location, item: item.into(), message: message.into() }
    }

    fn check(&self, f: &MapFile) -> Result<()> {
        let b = &f.bounds;
        for (field, p) in [("min", b.min), ("max", b.max)] {
            self.finite_pair("bounds", field, p, &[F("bounds"), F(field)])?;
        }
        for (axis, i) in [("x", 0), ("y", 1)] {
            if b.min[i] >= b.max[i] {
                return Err(self.invalid(
                    "bounds",
                    format!(
                        "min.{axis} = {} is not below max.{axis} = {}: the bounds are empty or inverted",
                        b.min[i], b.max[i]
                    ),
                    &[F("bounds")],
                ));
            }
        }
        self.finite_pair("start", "start", f.start, &[F("start")])?;
        self.finite_pair("goal", "goal", f.goal, &[F("goal")])?;
        for (field, h) in [("start_heading", f.start_heading), ("goal_heading", f.goal_heading)] {
            if let Some(h) = h.filter(|h| !h.is_finite()) {
                return Err(self.invalid(
                    field,
                    format!("{field} is {h}; it must be a finite angle in radians"),
                    &[F(field)],
                ));
            }
        }
        for (index, o) in f.obstacles.iter().enumerate() {
            self.check_obstacle(index, o)?;
        }
        // Endpoints last: a file that is itself broken should be reported as such first.
        let bounds = Bounds { min: Point::new(b.min[0], b.min[1]), max: Point::new(b.max[0], b.max[1]) };
        for (which, p) in [(Endpoint::Start, f.start), (Endpoint::Goal, f.goal)] {
            let dx = (b.min[0] - p[0]).max(p[0] - b.max[0]).max(0.0);
            let dy = (b.min[1] - p[1]).max(p[1] - b.max[1]).max(0.0);
            if !bounds.contains(Point::new(p[0], p[1]), 0.0) {
                return Err(Error::Endpoint {
                    which,
                    x: p[0],
                    y: p[1],
                    message: format!(
                        "outside the bounds [{}, {}] × [{}, {}] of {} by {:.3} m",
                        b.min[0],
                        b.max[0],
                        b.min[1],
                        b.max[1],
                        self.path.display(),
                        dx.hypot(dy)
                    ),
                });
            }
        }
        Ok(())
    }

    fn finite_pair(&self, item: &str, field: &str, p: [Real; 2], at: &[Step]) -> Result<()> {
        for (axis, i) in [("x", 0), ("y", 1)] {
            if !p[i].is_finite() {
                let mut at = at.to_vec();
                at.push(I(i));
                return Err(self.invalid(
                    item,
                    format!("{field}.{axis} is {}; every number must be finite", p[i]),
                    &at,
                ));
            }
        }
        Ok(())
    }

    fn check_obstacle(&self, index: usize, o: &ObstacleFile) -> Result<()> {
        let kind = match o {
            ObstacleFile::Circle { .. } => "Circle",
            ObstacleFile::Polygon { .. } => "Polygon",
            ObstacleFile::Rectangle { .. } => "Rectangle",
        };
        let item = format!("obstacle {index} ({kind})");
        let here = |rest: &[Step<'static>]| {
            let mut v = vec![F("obstacles"), I(index)];
            v.extend_from_slice(rest);
            v
        };
        let positive = |field: &'static str, value: Real, at: &[Step]| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else if value.is_finite() {
                Err(self.invalid(&item, format!("{field} is {value}; it must be > 0"), at))
            } else {
                Err(self.invalid(&item, format!("{field} is {value}; every number must be finite"), at))
            }
        };
        match o {
            ObstacleFile::Circle { center, radius } => {
                self.finite_pair(&item, "center", *center, &here(&[F("center")]))?;
                positive("radius", *radius, &here(&[F("radius")]))?;
            }
            ObstacleFile::Rectangle { center, size, angle } => {
                self.finite_pair(&item, "center", *center, &here(&[F("center")]))?;
                positive("size.x (width)", size[0], &here(&[F("size"), I(0)]))?;
                positive("size.y (height)", size[1], &here(&[F("size"), I(1)]))?;
                if !angle.is_finite() {
                    return Err(self.invalid(
                        &item,
                        format!("angle is {angle}; every number must be finite"),
                        &here(&[F("angle")]),
                    ));
                }
            }
            ObstacleFile::Polygon { vertices } => {
                for (j, v) in vertices.iter().enumerate() {
                    self.finite_pair(&item, &format!("vertex {j}"), *v, &here(&[F("vertices"), I(j)]))?;
                }
                if let Err((message, vertex)) = polygon_problem(vertices) {
                    let at = match vertex {
                        Some(j) => here(&[F("vertices"), I(j)]),
                        None => here(&[]),
                    };
                    return Err(self.invalid(&item, message, &at));
                }
            }
        }
        Ok(())
    }
}

/// Above this many edges, candidate edge pairs come from a BVH instead of all pairs.
const BRUTE_FORCE_EDGES: usize = 64;

/// Why `v` is not a simple polygon with non-zero area, and the vertex to point at; `Ok` when it
/// is one. Checks, in order: at least 3 vertices; no repeated vertex (exactly equal); not all
/// collinear; no edge that doubles back on its predecessor; no two non-adjacent edges that
/// cross or touch; no sliver of (almost) zero area. Coordinates must be finite.
pub(crate) fn polygon_problem(v: &[[Real; 2]]) -> std::result::Result<(), (String, Option<usize>)> {
    let n = v.len();
    if n < 3 {
        return Err((format!("a polygon needs at least 3 vertices, this one has {n}"), None));
    }
    // Repeated vertices, in O(n log n): sort indices by position.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| v[a][0].total_cmp(&v[b][0]).then(v[a][1].total_cmp(&v[b][1])));
    for w in order.windows(2) {
        let (a, b) = (w[0].min(w[1]), w[0].max(w[1]));
        if v[a] == v[b] {
            let what =
                if b == a + 1 || (a == 0 && b == n - 1) { "duplicate consecutive vertex" } else { "repeated vertex" };
            return Err((format!("{what}: vertex {b} {:?} repeats vertex {a}", v[b]), Some(b)));
        }
    }
    // All vertices on one line (v[0] ≠ v[1] now): say so, rather than report the spike below.
    if v[2..].iter().all(|&p| orient(v[0], v[1], p) == 0.0) {
        return Err(("the polygon has zero area (all its vertices are collinear)".into(), None));
    }
    // An edge that turns back by 180° overlaps its neighbour along a segment: a zero-width spike.
    for i in 0..n {
        let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
        let (ab, bc) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
        if ab[0] * bc[1] - ab[1] * bc[0] == 0.0 && ab[0] * bc[0] + ab[1] * bc[1] < 0.0 {
            let j = (i + 1) % n;
            return Err((
                format!("the polygon doubles back on itself at vertex {j} {:?} (a zero-width spike)", v[j]),
                Some(j),
            ));
        }
    }
    // Non-adjacent edges must not meet at all, not even touch: touching edges pinch the polygon
    // into pieces that share a point, which no decomposition into convex parts handles.
    let edge = |i: usize| (v[i], v[(i + 1) % n]);
    let adjacent = |i: usize, j: usize| j == i + 1 || (i == 0 && j == n - 1);
    let report = |i: usize, j: usize| {
        Err((
            format!(
                "the polygon is not simple: edge {i} ({:?} to {:?}) meets edge {j} ({:?} to {:?})",
                edge(i).0,
                edge(i).1,
                edge(j).0,
                edge(j).1
            ),
            Some(j),
        ))
    };
    if n <= BRUTE_FORCE_EDGES {
        for i in 0..n {
            for j in i + 1..n {
                if !adjacent(i, j) && segments_meet(edge(i), edge(j)) {
                    return report(i, j);
                }
            }
        }
    } else {
        // parry's BVH over the edges' boxes: a polygon of 10⁵ vertices is checked in
        // milliseconds instead of the minutes all pairs would take.
        let aabb = |i: usize| {
            let (a, b) = edge(i);
            Aabb::new(Point::new(a[0].min(b[0]), a[1].min(b[1])), Point::new(a[0].max(b[0]), a[1].max(b[1])))
        };
        let boxes: Vec<Aabb> = (0..n).map(aabb).collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        let mut first: Option<(usize, usize)> = None;
        for (i, b) in boxes.iter().enumerate() {
            for j in bvh.intersect_aabb(b) {
                let j = j as usize;
                if j > i && !adjacent(i, j) && segments_meet(edge(i), edge(j)) && first.is_none_or(|f| (i, j) < f) {
                    first = Some((i, j));
                }
            }
        }
        if let Some((i, j)) = first {
            return report(i, j);
        }
    }
    // A simple polygon whose vertices are not all collinear has positive area in exact
    // arithmetic, but rounding can leave slivers too thin to decompose: compare against the
    // square of the extent.
    let extent = v.iter().fold(0.0_f64, |m, p| m.max(p[0].abs()).max(p[1].abs())).max(1e-300);
    if signed_area(v).abs() <= 1e-12 * extent * extent {
        return Err(("the polygon has (almost) zero area: it is a sliver".into(), None));
    }
    Ok(())
}

fn orient(a: [Real; 2], b: [Real; 2], c: [Real; 2]) -> Real {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether `c`, known to be collinear with `a`–`b`, lies on that closed segment.
fn on_segment(a: [Real; 2], b: [Real; 2], c: [Real; 2]) -> bool {
    c[0] >= a[0].min(b[0]) && c[0] <= a[0].max(b[0]) && c[1] >= a[1].min(b[1]) && c[1] <= a[1].max(b[1])
}

/// Whether two closed segments share at least one point (a proper crossing, a touch, or a
/// collinear overlap).
fn segments_meet((p1, p2): ([Real; 2], [Real; 2]), (q1, q2): ([Real; 2], [Real; 2])) -> bool {
    let d1 = orient(q1, q2, p1);
    let d2 = orient(q1, q2, p2);
    let d3 = orient(p1, p2, q1);
    let d4 = orient(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)) {
        return true;
    }
    (d1 == 0.0 && on_segment(q1, q2, p1))
        || (d2 == 0.0 && on_segment(q1, q2, p2))
        || (d3 == 0.0 && on_segment(p1, p2, q1))
        || (d4 == 0.0 && on_segment(p1, p2, q2))
}

// ---------------------------------------------------------------------------------------------
// Locating values in the text.

/// 1-based line and column (in characters, as ron counts them) of a byte offset.
fn location_at(text: &str, offset: usize) -> Location {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let column = 1 + String::from_utf8_lossy(&before[line_start..]).chars().count();
    Location { line, column }
}

/// Byte offset of a 1-based line and column (in characters); the end of the text when past it.
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    text[start..].char_indices().nth(column.saturating_sub(1)).map_or(text.len(), |(i, _)| start + i)
}

/// The bracket structure of RON text: where each value, field and list element starts. It
/// knows nothing of types; it only needs to be right on text ron has accepted, and gives up
/// (`None`) on anything it does not understand rather than guess.
#[derive(Debug, Default)]
struct Skeleton {
    /// Byte range of the value.
    start: usize,
    end: usize,
    /// The identifier before a parenthesis (`Circle`, `Some`), if any.
    name: Option<String>,
    /// `name: value` entries: the field name, its byte offset, and the value.
    fields: Vec<(String, usize, Skeleton)>,
    /// Unnamed entries of a list or tuple.
    items: Vec<Skeleton>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok {
    Open,
    Close,
    Comma,
    Colon,
    Atom,
}

type Token = (Tok, usize, usize);

/// Deeper nesting than a map ever has; past it the scan gives up instead of recursing on.
const MAX_DEPTH: usize = 64;

impl Skeleton {
    /// The top-level value of `text` (the last one, after any `#![enable(...)]` attributes).
    fn parse(text: &str) -> Option<Skeleton> {
        let toks = tokens(text)?;
        let mut k = 0;
        let mut last = None;
        while k < toks.len() {
            last = Some(Self::value(text, &toks, &mut k, 0)?);
        }
        last
    }

    fn value(text: &str, toks: &[Token], k: &mut usize, depth: usize) -> Option<Skeleton> {
        if depth > MAX_DEPTH {
            return None;
        }
        let &(tok, start, end) = toks.get(*k)?;
        let mut node = Skeleton { start, end, ..Default::default() };
        match tok {
            Tok::Atom => {
                *k += 1;
                if toks.get(*k).map(|t| t.0) == Some(Tok::Open) {
                    node.name = Some(text[start..end].to_string());
                    Self::group(text, toks, k, &mut node, depth)?;
                }
            }
            Tok::Open => Self::group(text, toks, k, &mut node, depth)?,
            _ => return None,
        }
        Some(node)
    }

    fn group(text: &str, toks: &[Token], k: &mut usize, node: &mut Skeleton, depth: usize) -> Option<()> {
        *k += 1; // the opening bracket
        loop {
            let &(tok, start, end) = toks.get(*k)?;
            if tok == Tok::Close {
                *k += 1;
                node.end = end;
                return Some(());
            }
            if tok == Tok::Atom && toks.get(*k + 1).map(|t| t.0) == Some(Tok::Colon) {
                *k += 2;
                let value = Self::value(text, toks, k, depth + 1)?;
                node.fields.push((text[start..end].to_string(), start, value));
            } else {
                node.items.push(Self::value(text, toks, k, depth + 1)?);
            }
            match toks.get(*k)?.0 {
                Tok::Comma => *k += 1,
                Tok::Close => {}
                _ => return None,
            }
        }
    }

    /// Byte offset of what a path leads to: a field's name for a final field step, an element's
    /// start for a final index step. When the path cannot be followed to the end (a defaulted
    /// field), the deepest point reached.
    fn find(&self, path: &[Step]) -> Option<usize> {
        let mut node = self;
        let mut at = None;
        for step in path {
            match *step {
                Step::F(name) => {
                    let Some((_, offset, value)) = node.fields.iter().find(|f| f.0 == name) else { break };
                    at = Some(*offset);
                    node = value;
                }
                Step::I(i) => {
                    let Some(item) = node.items.get(i) else { break };
                    at = Some(item.start);
                    node = item;
                }
            }
        }
        at
    }

    /// `obstacle 3 (Polygon)`, `bounds`, … for the top-level entry whose value contains a byte
    /// offset (`None` on a field's name itself: an unknown field belongs to the map, not to
    /// itself).
    fn item_at(&self, offset: usize) -> Option<String> {
        let (name, _, value) = self.fields.iter().find(|(_, _, v)| offset >= v.start && offset <= v.end)?;
        if name == "obstacles" {
            if let Some((i, o)) = value.items.iter().enumerate().find(|(_, o)| offset >= o.start && offset <= o.end) {
                return Some(format!("obstacle {i} ({})", o.name.as_deref().unwrap_or("?")));
            }
        }
        Some(name.clone())
    }
}

/// Splits RON text into brackets, commas, colons and atoms (identifiers, numbers, strings,
/// chars), skipping whitespace and (nested) comments. Returns `(token, start, end)` byte
/// ranges, or `None` on an unterminated string or comment.
fn tokens(text: &str) -> Option<Vec<Token>> {
    let s = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let c = s[i];
        match c {
            b' ' | b'\t' | b'\n' | b'\r' => i += 1,
            b'/' if s.get(i + 1) == Some(&b'/') => {
                i = s[i..].iter().position(|&b| b == b'\n').map_or(s.len(), |p| i + p);
            }
            b'/' if s.get(i + 1) == Some(&b'*') => {
                let mut depth = 0;
                loop {
                    if s.get(i..i + 2)? == b"/*" {
                        depth += 1;
                        i += 2;
                    } else if s.get(i..i + 2)? == b"*/" {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            b'(' | b'[' | b'{' => {
                out.push((Tok::Open, i, i + 1));
                i += 1;
            }
            b')' | b']' | b'}' => {
                out.push((Tok::Close, i, i + 1));
                i += 1;
            }
            b',' => {
                out.push((Tok::Comma, i, i + 1));
                i += 1;
            }
            b':' => {
                out.push((Tok::Colon, i, i + 1));
                i += 1;
            }
            _ => {
                let start = i;
                i = skip_atom(s, i)?;
                out.push((Tok::Atom, start, i));
            }
        }
    }
    Some(out)
}

/// End of the atom starting at `i`: a (byte or raw) string, a char literal, or a run of
/// anything up to the next delimiter.
fn skip_atom(s: &[u8], mut i: usize) -> Option<usize> {
    // Raw strings: r"..", r#".."#, br#".."#.
    let mut j = i + usize::from(s[i] == b'b');
    if s.get(j) == Some(&b'r') {
        let hashes = s[j + 1..].iter().take_while(|&&b| b == b'#').count();
        if s.get(j + 1 + hashes) == Some(&b'"') {
            let close: Vec<u8> = std::iter::once(b'"').chain(std::iter::repeat_n(b'#', hashes)).collect();
            j += 2 + hashes;
            let p = s[j..].windows(close.len()).position(|w| w == close.as_slice())?;
            return Some(j + p + close.len());
        }
    }
    if s[i] == b'b' && s.get(i + 1) == Some(&b'"') {
        i += 1;
    }
    if s[i] == b'"' || s[i] == b'\'' {
        let quote = s[i];
        i += 1;
        while *s.get(i)? != quote {
            i += if s[i] == b'\\' { 2 } else { 1 };
        }
        return Some(i + 1);
    }
    while i < s.len() {
        match s[i] {
            b' ' | b'\t' | b'\n' | b'\r' | b'(' | b')' | b'[' | b']' | b'{' | b'}' | b',' | b':' | b'"' => break,
            b'/' if matches!(s.get(i + 1), Some(b'/') | Some(b'*')) => break,
            _ => i += 1,
        }
    }
    Some(i)
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str =
        "(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-9.0, 9.0),\n    goal: (9.0, -9.0),\n";

    /// A map with the given obstacle lines; obstacle `k` is on line `6 + k`.
    fn with_obstacles(obstacles: &[&str]) -> String {
        let mut s = format!("{HEADER}    obstacles: [\n");
        for o in obstacles {
            s.push_str(&format!("        {o},\n"));
        }
        s.push_str("    ],\n)\n");
        s
    }

    fn parse(text: &str) -> Result<Map> {
        parse_map(text, Path::new("maps/test-map.ron"))
    }

    /// The `(item, line, message)` of an `Error::Invalid`, or a panic naming what came instead.
    fn invalid(text: &str) -> (String, Option<usize>, String) {
        match parse(text) {
            Err(Error::Invalid { item, location, message, path }) => {
                assert_eq!(path, Path::new("maps/test-map.ron"));
                (item, location.map(|l| l.line), message)
            }
            other => panic!("expected Error::Invalid, got {other:?}"),
        }
    }

    #[test]
    fn the_schema_example_parses_with_defaults() {
        let text = "(\n    name: \"paper scenario 1\",\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-10.0, 10.0),\n    goal: (10.0, -10.0),\n    start_heading: None,\n    goal_heading: Some(0.5),\n    obstacles: [\n        Circle(center: (-5.9, -2.4), radius: 1.0),\n        Polygon(vertices: [(1.0, 1.0), (3.0, 1.0), (3.0, 2.0)]),\n        Rectangle(center: (0.0, 5.0), size: (4.0, 0.5), angle: 0.3),\n        Rectangle(center: (0.0, -5.0), size: (1, 2)),\n    ],\n)\n";
        let m = parse(text).unwrap();
        assert_eq!(m.name, "paper scenario 1");
        assert_eq!((m.start.x, m.start.y, m.goal.x, m.goal.y), (-10.0, 10.0, 10.0, -10.0));
        assert_eq!((m.start_heading, m.goal_heading), (None, Some(0.5)));
        let shapes: Vec<&ObstacleShape> = m.world.obstacles().iter().map(|o| &o.shape).collect();
        assert_eq!(shapes[0], &ObstacleShape::Circle { center: [-5.9, -2.4], radius: 1.0 });
        assert_eq!(shapes[1], &ObstacleShape::Polygon { vertices: vec![[1.0, 1.0], [3.0, 1.0], [3.0, 2.0]] });
        assert_eq!(shapes[2], &ObstacleShape::Rectangle { center: [0.0, 5.0], size: [4.0, 0.5], angle: 0.3 });
        // Integers are accepted as numbers, and a missing angle is 0.
        assert_eq!(shapes[3], &ObstacleShape::Rectangle { center: [0.0, -5.0], size: [1.0, 2.0], angle: 0.0 });
    }

    #[test]
    fn name_defaults_to_the_file_stem_and_obstacles_may_be_empty() {
        let m = parse(&format!("{HEADER}    obstacles: [],\n)")).unwrap();
        assert_eq!(m.name, "test-map");
        assert!(m.world.obstacles().is_empty());
    }

    #[test]
    fn a_typo_is_a_syntax_error_at_its_line() {
        // Line 3 lacks the comma between the coordinates.
        let text = "(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-9.0 9.0),\n    goal: (9.0, -9.0),\n    obstacles: [],\n)";
        match parse(text) {
            Err(Error::Syntax { location: Some(Location { line: 3, column }), message, .. }) => {
                assert_eq!(column, 18, "{message}"); // the `9` where a comma should be
                assert!(message.contains("comma"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn unknown_and_missing_fields_are_named_with_their_location() {
        let (item, line, message) = invalid(&format!("{HEADER}    obstacle: [],\n)"));
        assert_eq!((item.as_str(), line), ("map", Some(5)));
        assert!(message.contains("unknown field `obstacle`"), "{message}");

        let (item, line, message) = invalid(&with_obstacles(&[
            "Circle(center: (0.0, 0.0), radius: 1.0)",
            "Circle(centre: (3.0, 0.0), radius: 1.0)",
        ]));
        assert_eq!((item.as_str(), line), ("obstacle 1 (Circle)", Some(7)));
        assert!(message.contains("unknown field `centre`") && message.contains("`center`"), "{message}");

        let (item, _, message) = invalid("(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0), mx: (2.0, 2.0)),\n    start: (0.5, 0.5),\n    goal: (0.5, 0.5),\n    obstacles: [],\n)");
        assert_eq!(item, "bounds");
        assert!(message.contains("`mx`"), "{message}");

        let (item, line, message) = invalid(
            "(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0)),\n    start: (0.5, 0.5),\n    obstacles: [],\n)",
        );
        assert_eq!((item.as_str(), line), ("map", Some(5)));
        assert_eq!(message, "missing field `goal`");

        let (_, _, message) = invalid(
            "(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0)),\n    start: (0.5, 0.5),\n    goal: (0.5, 0.5),\n)",
        );
        assert_eq!(message, "missing field `obstacles`");

        let (item, line, message) = invalid(&with_obstacles(&["Sphere(center: (0.0, 0.0), radius: 1.0)"]));
        assert_eq!((item.as_str(), line), ("obstacle 0 (Sphere)", Some(6)));
        assert!(message.contains("unknown obstacle kind `Sphere`"), "{message}");
    }

    #[test]
    fn polygons_must_be_simple_with_area() {
        let ok = "Circle(center: (5.0, 5.0), radius: 1.0)";
        let cases = [
            ("Polygon(vertices: [(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)])", "not simple"),
            ("Polygon(vertices: [(0.0, 0.0), (2.0, 0.0)])", "at least 3 vertices, this one has 2"),
            ("Polygon(vertices: [(0.0, 0.0), (2.0, 0.0), (2.0, 0.0), (0.0, 2.0)])", "duplicate consecutive vertex"),
            (
                "Polygon(vertices: [(0.0, 0.0), (2.0, 0.0), (1.0, 1.0), (2.0, 2.0), (0.0, 2.0), (1.0, 1.0)])",
                "repeated vertex",
            ),
            ("Polygon(vertices: [(0.0, 0.0), (1.0, 1.0), (3.0, 3.0)])", "collinear"),
            ("Polygon(vertices: [(0.0, 0.0), (4.0, 0.0), (4.0, 2.0), (4.0, 1.0), (0.0, 2.0)])", "doubles back"),
            // A vertex touching a non-adjacent edge pinches the polygon.
            ("Polygon(vertices: [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (2.0, 0.0), (0.0, 4.0)])", "not simple"),
            ("Polygon(vertices: [(0.0, 0.0), (1.0, 0.0), (1.0, 1e-300)])", "sliver"),
        ];
        for (polygon, expected) in cases {
            let (item, line, message) = invalid(&with_obstacles(&[ok, polygon]));
            assert_eq!(item, "obstacle 1 (Polygon)", "{polygon}");
            assert_eq!(line, Some(7), "{polygon}");
            assert!(message.contains(expected), "{polygon}: {message}");
        }
        // Either winding, concave, and a collinear vertex in the middle of an edge are fine.
        let good = [
            "Polygon(vertices: [(0.0, 0.0), (0.0, 2.0), (2.0, 2.0), (2.0, 0.0)])",
            "Polygon(vertices: [(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)])",
            "Polygon(vertices: [(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)])",
        ];
        for polygon in good {
            let m = parse(&with_obstacles(&[polygon])).unwrap_or_else(|e| panic!("{polygon}: {e}"));
            assert_eq!(m.world.obstacles().len(), 1);
        }
    }

    #[test]
    fn numbers_must_be_finite_and_sizes_positive() {
        let cases = [
            ("Circle(center: (0.0, 0.0), radius: NaN)", "obstacle 0 (Circle)", "radius is NaN"),
            ("Circle(center: (0.0, inf), radius: 1.0)", "obstacle 0 (Circle)", "center.y is inf"),
            ("Circle(center: (0.0, 0.0), radius: -1.0)", "obstacle 0 (Circle)", "radius is -1; it must be > 0"),
            ("Rectangle(center: (0.0, 0.0), size: (0.0, 1.0), angle: 0.0)", "obstacle 0 (Rectangle)", "width"),
            ("Rectangle(center: (0.0, 0.0), size: (1.0, -2.0), angle: 0.0)", "obstacle 0 (Rectangle)", "height"),
            ("Rectangle(center: (0.0, 0.0), size: (1.0, 1.0), angle: NaN)", "obstacle 0 (Rectangle)", "angle is NaN"),
            ("Polygon(vertices: [(0.0, 0.0), (1.0, 0.0), (-inf, 1.0)])", "obstacle 0 (Polygon)", "vertex 2.x is -inf"),
        ];
        for (obstacle, expected_item, expected) in cases {
            let (item, line, message) = invalid(&with_obstacles(&[obstacle]));
            assert_eq!((item.as_str(), line), (expected_item, Some(6)), "{obstacle}");
            assert!(message.contains(expected), "{obstacle}: {message}");
        }
        let (item, line, message) = invalid(&format!("{HEADER}    start_heading: Some(NaN),\n    obstacles: [],\n)"));
        assert_eq!((item.as_str(), line), ("start_heading", Some(5)));
        assert!(message.contains("NaN"), "{message}");
        let (item, line, message) = invalid("(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-9.0, 9.0),\n    goal: (NaN, -9.0),\n    obstacles: [],\n)");
        assert_eq!((item.as_str(), line), ("goal", Some(4)));
        assert!(message.contains("goal.x is NaN"), "{message}");
    }

    #[test]
    fn bounds_must_be_a_non_empty_box() {
        let map = |bounds: &str| {
            format!("(\n    bounds: {bounds},\n    start: (0.0, 0.0),\n    goal: (0.0, 0.0),\n    obstacles: [],\n)")
        };
        let (item, line, message) = invalid(&map("(min: (10.0, -10.0), max: (-10.0, 10.0))"));
        assert_eq!((item.as_str(), line), ("bounds", Some(2)));
        assert!(message.contains("min.x = 10 is not below max.x = -10"), "{message}");
        let (_, _, message) = invalid(&map("(min: (-1.0, 0.0), max: (1.0, 0.0))"));
        assert!(message.contains("min.y = 0 is not below max.y = 0"), "{message}");
        let (_, _, message) = invalid(&map("(min: (-1.0, 0.0), max: (inf, 1.0))"));
        assert!(message.contains("max.x is inf"), "{message}");
    }

    #[test]
    fn endpoints_outside_the_bounds_say_by_how_much() {
        let text = "(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-10.0, 10.0),\n    goal: (10.3, -10.4),\n    obstacles: [],\n)";
        match parse(text) {
            Err(Error::Endpoint { which: Endpoint::Goal, x, y, message }) => {
                assert_eq!((x, y), (10.3, -10.4));
                assert!(message.contains("by 0.500 m"), "{message}");
                assert!(message.contains("maps/test-map.ron"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        let text = text.replace("(-10.0, 10.0)", "(-12.0, 0.0)");
        assert!(matches!(parse(&text), Err(Error::Endpoint { which: Endpoint::Start, .. })));
    }

    #[test]
    fn empty_and_garbage_text_are_syntax_errors() {
        for empty in ["", "  \n\t\n"] {
            match parse(empty) {
                Err(Error::Syntax { location: None, message, .. }) => assert!(message.contains("empty"), "{message}"),
                other => panic!("{other:?}"),
            }
        }
        let trailing = format!("{HEADER}    obstacles: [],\n) extra");
        assert!(matches!(parse(&trailing), Err(Error::Syntax { location: Some(Location { line: 6, .. }), .. })));
        // Unbalanced, deeply nested garbage must not overflow the stack of the locator.
        let deep = "(".repeat(100_000);
        assert!(matches!(parse(&deep), Err(Error::Syntax { .. })));
    }

    #[test]
    fn load_map_rejects_non_utf8_and_huge_files() {
        let dir = std::env::temp_dir().join(format!("slimepath-map-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let binary = dir.join("binary.ron");
        std::fs::write(&binary, b"(\n  name: \"a\xff\xfe\",\n)").unwrap();
        match load_map(&binary) {
            Err(Error::Syntax { path, location: Some(Location { line: 2, column: 11 }), message }) => {
                assert_eq!(path, binary);
                assert!(message.contains("not UTF-8") && message.contains("0xff"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        // A sparse file: large according to its metadata, and never read.
        let huge = dir.join("huge.ron");
        std::fs::File::create(&huge).unwrap().set_len(MAX_FILE_BYTES + 1).unwrap();
        match load_map(&huge) {
            Err(Error::Invalid { item, message, .. }) => {
                assert_eq!(item, "file");
                assert!(message.contains("file too large"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(load_map(&dir.join("missing.ron")), Err(Error::Read { .. })));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_writer_round_trips_exactly() {
        let bounds = Bounds { min: Point::new(-1e-7, -0.0), max: Point::new(1e21, 0.1 + 0.2) };
        let obstacles = vec![
            ObstacleShape::Circle { center: [1.0 / 3.0, 2.5], radius: 0.1 },
            ObstacleShape::Polygon {
                vertices: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]],
            },
            ObstacleShape::Rectangle { center: [5.0, 0.25], size: [1e-3, 4.0], angle: -std::f64::consts::PI },
        ];
        let name = "quote \" back\\slash\nnewline ünïcode";
        let text =
            to_ron_string(name, &bounds, Point::new(0.0, 0.1), Point::new(7.0, 0.2), (Some(1.25), None), &obstacles);
        let m = parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(m.name, name);
        assert_eq!(m.world.bounds(), bounds);
        assert_eq!((m.start, m.goal), (Point::new(0.0, 0.1), Point::new(7.0, 0.2)));
        assert_eq!((m.start_heading, m.goal_heading), (Some(1.25), None));
        let back: Vec<ObstacleShape> = m.world.obstacles().iter().map(|o| o.shape.clone()).collect();
        assert_eq!(back, obstacles);
        assert_eq!(m.to_ron_string(), text);
        // And with no obstacles.
        let text = to_ron_string("e", &bounds, Point::new(0.0, 0.1), Point::new(7.0, 0.2), (None, None), &[]);
        assert!(parse(&text).unwrap().world.obstacles().is_empty());
    }

    /// All pairs, the reference for the BVH path.
    fn simple_by_brute_force(v: &[[Real; 2]]) -> bool {
        let n = v.len();
        let e = |i: usize| (v[i], v[(i + 1) % n]);
        (0..n).all(|i| (i + 1..n).all(|j| j == i + 1 || (i == 0 && j == n - 1) || !segments_meet(e(i), e(j))))
    }

    #[test]
    fn large_polygons_use_the_bvh_and_agree_with_all_pairs() {
        use rand::{RngExt, SeedableRng};
        // A 5,000-gon star: simple, concave, checked quickly.
        let n = 5000;
        let star: Vec<[Real; 2]> = (0..n)
            .map(|i| {
                let a = i as Real * std::f64::consts::TAU / n as Real;
                let r = if i % 2 == 0 { 10.0 } else { 9.0 };
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        assert!(polygon_problem(&star).is_ok());
        let mut crossed = star.clone();
        crossed.swap(1000, 3000);
        let (message, _) = polygon_problem(&crossed).unwrap_err();
        assert!(message.contains("not simple"), "{message}");
        // Random 80-gons (above the brute-force limit): the BVH finds a crossing exactly when
        // all pairs do.
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let (mut simple, mut not) = (0, 0);
        for _ in 0..300 {
            let mut v: Vec<[Real; 2]> = (0..80)
                .map(|i| {
                    let a = i as Real * std::f64::consts::TAU / 80.0;
                    let r = rng.random_range(5.0..10.0);
                    [r * a.cos(), r * a.sin()]
                })
                .collect();
            if rng.random_range(0..2) == 0 {
                let (a, b) = (rng.random_range(0..80), rng.random_range(0..80));
                v.swap(a, b);
            }
            let reference = simple_by_brute_force(&v);
            assert_eq!(polygon_problem(&v).is_ok(), reference);
            if reference {
                simple += 1;
            } else {
                not += 1;
            }
        }
        assert!(simple > 50 && not > 50, "{simple} {not}");
    }

    #[test]
    fn the_locator_finds_fields_past_comments_and_strings() {
        let text = "#![enable(implicit_some)]\n(\n    name: \"a ( [ // \\\" tricky\", /* ( */\n    // obstacles: [ nope\n    obstacles: [\n        Circle(center: (0.0, 0.0), radius: 1.0), /* nested /* ) */ ] */\n        Rectangle(\n            center: (1.0, 2.0),\n            size: (1.0, 2.0),\n        ),\n    ],\n)";
        let s = Skeleton::parse(text).unwrap();
        let line = |path: &[Step]| s.find(path).map(|o| location_at(text, o).line);
        assert_eq!(line(&[F("obstacles")]), Some(5));
        assert_eq!(line(&[F("obstacles"), I(0), F("radius")]), Some(6));
        assert_eq!(line(&[F("obstacles"), I(1)]), Some(7));
        assert_eq!(line(&[F("obstacles"), I(1), F("size"), I(1)]), Some(9));
        // A defaulted field: the obstacle itself.
        assert_eq!(line(&[F("obstacles"), I(1), F("angle")]), Some(7));
        assert_eq!(s.item_at(text.find("2.0),").unwrap()).as_deref(), Some("obstacle 1 (Rectangle)"));
    }
}
