//! Semantic validation of a map, whatever its format: everything the planner relies on,
//! checked once, on the model types of a [`MapDraft`], with the place in the file when the
//! reader can find it.
//!
//! A reader checks the syntax and the schema of its format; this checks the values, in the
//! draft's order, and stops at the first problem:
//!
//! 1. the bounds: finite, `min < max` on both axes (a non-empty box);
//! 2. the start and goal: finite; the headings, when given: finite (rad);
//! 3. each obstacle: finite coordinates, positive radius and size, a finite angle, and for a
//!    polygon [`polygon_problem`]: at least 3 vertices, no repeats, not all collinear, no
//!    spike, no two edges that meet, and an area that is not a sliver;
//! 4. last, that the start and goal lie in the bounds ([`Error::Endpoint`], saying by how
//!    much): a file that is itself broken is reported as such first.
//!
//! Errors are [`Error::Invalid`] naming the item (`obstacle 3 (Polygon)`, `bounds`, `goal`)
//! and the line and column of the offending value, which the reader's [`Locate`] finds from a
//! path of [`Step`]s (the RON loader scans its text, see `io::map::locate`; a draft built in
//! memory, as `import-ros` builds one, has no text and no locations). The locator runs only
//! when there is an error, so valid maps never pay for it.

use super::MapDraft;
use crate::error::{Endpoint, Error, Location, Result};
use crate::geometry::polygon::signed_area;
use crate::geometry::{Point, Real};
use crate::world::ObstacleShape;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use std::path::Path;

/// One step of a path into the map's structure, for locating an error: the same names and
/// indices in every format (the fields of [`MapDraft`], the obstacles' fields).
#[derive(Clone, Copy)]
pub(crate) enum Step<'a> {
    /// A named field.
    F(&'a str),
    /// An element of a list or tuple.
    I(usize),
}
pub(crate) use Step::{F, I};

/// Where the value a path of [`Step`]s leads to is in the file, if the reader knows.
pub(crate) type Locate<'a> = dyn Fn(&[Step]) -> Option<Location> + 'a;

/// The checks of one map: its path for messages, and the reader's locator.
pub(crate) struct Checker<'a> {
    /// The file, for messages.
    pub(crate) path: &'a Path,
    /// Finds the line and column of a value; called on errors only.
    pub(crate) locate: &'a Locate<'a>,
}

impl Checker<'_> {
    /// An [`Error::Invalid`] about `item`, located at the value the path `at` leads to (or as
    /// near to it as the locator gets).
    pub(crate) fn invalid(&self, item: impl Into<String>, message: impl Into<String>, at: &[Step]) -> Error {
        Error::Invalid {
            path: self.path.to_path_buf(),
            location: (self.locate)(at),
            item: item.into(),
            message: message.into(),
        }
    }

    /// Checks a whole draft (see the module docs for the order).
    pub(crate) fn check(&self, f: &MapDraft) -> Result<()> {
        let b = &f.bounds;
        for (field, p) in [("min", b.min), ("max", b.max)] {
            self.finite_pair("bounds", field, [p.x, p.y], &[F("bounds"), F(field)])?;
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
        self.finite_pair("start", "start", [f.start.x, f.start.y], &[F("start")])?;
        self.finite_pair("goal", "goal", [f.goal.x, f.goal.y], &[F("goal")])?;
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
        self.check_endpoints(f)
    }

    /// That the start and goal lie in the (already checked) bounds.
    fn check_endpoints(&self, f: &MapDraft) -> Result<()> {
        let b = &f.bounds;
        for (which, p) in [(Endpoint::Start, f.start), (Endpoint::Goal, f.goal)] {
            let dx = (b.min.x - p.x).max(p.x - b.max.x).max(0.0);
            let dy = (b.min.y - p.y).max(p.y - b.max.y).max(0.0);
            if !b.contains(p, 0.0) {
                return Err(Error::Endpoint {
                    which,
                    x: p.x,
                    y: p.y,
                    message: format!(
                        "outside the bounds [{}, {}] × [{}, {}] of {} by {:.3} m",
                        b.min.x,
                        b.max.x,
                        b.min.y,
                        b.max.y,
                        self.path.display(),
                        dx.hypot(dy)
                    ),
                });
            }
        }
        Ok(())
    }

    /// That both numbers of the pair `field` of `item` are finite; `at` locates the pair.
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

    /// Checks obstacle `index`: finite numbers, positive sizes, and a simple polygon.
    fn check_obstacle(&self, index: usize, o: &ObstacleShape) -> Result<()> {
        let item = format!("obstacle {index} ({})", o.kind());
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
            ObstacleShape::Circle { center, radius } => {
                self.finite_pair(&item, "center", *center, &here(&[F("center")]))?;
                positive("radius", *radius, &here(&[F("radius")]))?;
            }
            ObstacleShape::Rectangle { center, size, angle } => {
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
            ObstacleShape::Polygon { vertices } => {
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

/// Why a polygon is refused, and the vertex to point at (if one is to blame).
type Problem = (String, Option<usize>);

/// Why `v` is not a simple polygon with non-zero area, and the vertex to point at; `Ok` when it
/// is one. Checks, in order: at least 3 vertices; no repeated vertex (exactly equal); not all
/// collinear; no edge that doubles back on its predecessor; no two non-adjacent edges that
/// cross or touch; no sliver of (almost) zero area. Coordinates must be finite.
///
/// The map generator's tests use it too, so every polygon the generator writes is one the
/// loader accepts.
pub(crate) fn polygon_problem(v: &[[Real; 2]]) -> std::result::Result<(), Problem> {
    let n = v.len();
    if n < 3 {
        return Err((format!("a polygon needs at least 3 vertices, this one has {n}"), None));
    }
    repeated_vertex(v)?;
    // All vertices on one line (v[0] ≠ v[1] now): say so, rather than report the spike below.
    if v[2..].iter().all(|&p| orient(v[0], v[1], p) == 0.0) {
        return Err(("the polygon has zero area (all its vertices are collinear)".into(), None));
    }
    spike(v)?;
    crossing_edges(v)?;
    // A simple polygon whose vertices are not all collinear has positive area in exact
    // arithmetic, but rounding can leave slivers too thin to decompose: compare against the
    // square of the extent.
    let extent = v.iter().fold(0.0_f64, |m, p| m.max(p[0].abs()).max(p[1].abs())).max(1e-300);
    if signed_area(v).abs() <= 1e-12 * extent * extent {
        return Err(("the polygon has (almost) zero area: it is a sliver".into(), None));
    }
    Ok(())
}

/// A vertex exactly equal to another, found in O(n log n) by sorting indices by position; the
/// later of the two is blamed.
fn repeated_vertex(v: &[[Real; 2]]) -> std::result::Result<(), Problem> {
    let n = v.len();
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
    Ok(())
}

/// An edge that turns back by 180° overlaps its neighbour along a segment: a zero-width spike.
fn spike(v: &[[Real; 2]]) -> std::result::Result<(), Problem> {
    let n = v.len();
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
    Ok(())
}

/// Two non-adjacent edges that meet at all, even touching: touching edges pinch the polygon
/// into pieces that share a point, which no decomposition into convex parts handles. The first
/// pair in (i, j) order is reported, by all pairs up to [`BRUTE_FORCE_EDGES`] edges and by a
/// BVH over the edges' boxes above (a polygon of 10⁵ vertices in milliseconds instead of the
/// minutes all pairs would take); both find the same pair.
fn crossing_edges(v: &[[Real; 2]]) -> std::result::Result<(), Problem> {
    let n = v.len();
    let edge = |i: usize| (v[i], v[(i + 1) % n]);
    let adjacent = |i: usize, j: usize| j == i + 1 || (i == 0 && j == n - 1);
    let meet = |i: usize, j: usize| !adjacent(i, j) && segments_meet(edge(i), edge(j));
    let first = if n <= BRUTE_FORCE_EDGES {
        (0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))).find(|&(i, j)| meet(i, j))
    } else {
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
                if j > i && meet(i, j) && first.is_none_or(|f| (i, j) < f) {
                    first = Some((i, j));
                }
            }
        }
        first
    };
    match first {
        Some((i, j)) => Err((
            format!(
                "the polygon is not simple: edge {i} ({:?} to {:?}) meets edge {j} ({:?} to {:?})",
                edge(i).0,
                edge(i).1,
                edge(j).0,
                edge(j).1
            ),
            Some(j),
        )),
        None => Ok(()),
    }
}

/// Twice the signed area of the triangle a, b, c: positive when c is left of a → b.
fn orient(a: [Real; 2], b: [Real; 2], c: [Real; 2]) -> Real {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether `c`, known to be collinear with `a`–`b`, lies on that closed segment.
fn on_segment(a: [Real; 2], b: [Real; 2], c: [Real; 2]) -> bool {
    c[0] >= a[0].min(b[0]) && c[0] <= a[0].max(b[0]) && c[1] >= a[1].min(b[1]) && c[1] <= a[1].max(b[1])
}

/// Whether two closed segments share at least one point (a proper crossing, a touch, or a
/// collinear overlap), by exact orientation signs.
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

#[cfg(test)]
mod tests {
    use super::*;
    // These tests write maps as RON text, so that an error's line can be checked too.
    use crate::error::Error;
    use crate::io::map::test_support::*;

    /// Each polygon defect has its own message, at the obstacle's line; either winding,
    /// concave shapes and a collinear vertex mid-edge are fine.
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

    /// Non-finite numbers and non-positive sizes name the field and the obstacle.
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

    /// Empty or inverted bounds are refused, naming the axis.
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

    /// An endpoint outside the bounds is an `Endpoint` error with the distance.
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

    /// A draft built in memory (as `import-ros` builds one) is refused with the RON file's
    /// item and message, only without a line; a valid one builds the same map as its text.
    #[test]
    fn a_draft_is_checked_as_a_file_is_but_without_locations() {
        use crate::task::{Map, MapDraft};
        let draft = |obstacle: ObstacleShape, start: Point| MapDraft {
            name: String::new(),
            bounds: crate::world::Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) },
            start,
            goal: Point::new(9.0, -9.0),
            start_heading: None,
            goal_heading: None,
            obstacles: vec![ObstacleShape::Circle { center: [5.0, 5.0], radius: 1.0 }, obstacle],
        };
        let path = std::path::Path::new("maps/test-map.ron");
        let spike = ObstacleShape::Polygon { vertices: vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.0], [1.0, 2.0]] };
        let text = with_obstacles(&[
            "Circle(center: (5.0, 5.0), radius: 1.0)",
            "Polygon(vertices: [(0.0, 0.0), (2.0, 0.0), (1.0, 0.0), (1.0, 2.0)])",
        ]);
        let (file_item, file_line, file_message) = invalid(&text);
        assert_eq!(file_line, Some(7)); // the file has a line: obstacle 1 is on line 7
        match Map::from_draft(draft(spike, Point::new(-9.0, 9.0)), path) {
            Err(Error::Invalid { item, location: None, message, .. }) => {
                assert_eq!((item, message), (file_item, file_message));
            }
            other => panic!("{other:?}"),
        }
        let ok = ObstacleShape::Rectangle { center: [0.0, 0.0], size: [1.0, 2.0], angle: 0.5 };
        match Map::from_draft(draft(ok.clone(), Point::new(-10.5, 9.0)), path) {
            Err(Error::Endpoint { which: Endpoint::Start, message, .. }) => {
                assert!(message.contains("of maps/test-map.ron by 0.500 m"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        let map = Map::from_draft(draft(ok, Point::new(-9.0, 9.0)), path).unwrap();
        let text = with_obstacles(&[
            "Circle(center: (5.0, 5.0), radius: 1.0)",
            "Rectangle(center: (0.0, 0.0), size: (1.0, 2.0), angle: 0.5)",
        ]);
        assert_eq!(map.name, "test-map"); // no name: the file stem, as for a file
        assert_eq!(map.to_ron_string(), parse(&text).unwrap().to_ron_string());
    }
}
