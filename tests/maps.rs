//! The shipped maps load, hold what they claim, and can be driven through; bad map files fail
//! with the right error.
//!
//! `SLIMEPATH_BLESS_MAPS=1 cargo test --test maps` rewrites `maps/clutter-100.ron` from the
//! generator.

mod common;

use common::load_map as load;
use slimepath::error::{Endpoint, Location};
use slimepath::geometry::{Point, Pose, Real};
use slimepath::io::map::{load_map, parse_map, to_ron_string, Map};
use slimepath::robot::Footprint;
use slimepath::world::generate::{generate_polygon_map, CLEAR_RADIUS};
use slimepath::world::ObstacleShape;
use slimepath::Error;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};

fn maps_dir() -> PathBuf {
    common::root("maps")
}

fn shapes(m: &Map) -> Vec<ObstacleShape> {
    m.world.obstacles().iter().map(|o| o.shape.clone()).collect()
}

/// Every shipped map with its obstacle count and a clearance (m) that some path from start to
/// goal keeps everywhere, measured just below the map's real bottleneck (on the 0.1 m grid of
/// [`connected`]); `None` for the map where no path exists.
const MAPS: &[(&str, usize, Option<Real>)] = &[
    ("paper-scenario-1.ron", 25, Some(0.65)), // bottleneck 0.70
    ("paper-scenario-2.ron", 9, Some(0.55)),  // 0.60
    // 1.0 (the bottom aisle); a 0.3 m disc and a 0.6 × 0.4 m rectangle (circumradius 0.36 m)
    // pass with room to spare.
    ("warehouse.ron", 15, Some(0.95)),
    // 1.70; for a car of 1.2 × 0.6 m (circumradius 0.67 m).
    ("mine-drift.ron", 2, Some(1.6)),
    ("u-trap.ron", 1, Some(2.5)), // 3 and more
    ("walled-off.ron", 6, None),
    ("clutter-100.ron", 100, Some(0.5)), // 0.55
    ("dead-end.ron", 3, Some(1.4)),      // 1.5, the corridor's half width
];

#[test]
fn every_map_file_loads_and_is_listed() {
    let mut found: Vec<String> = std::fs::read_dir(maps_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".ron"))
        .collect();
    found.sort();
    let mut listed: Vec<String> = MAPS.iter().map(|m| m.0.to_string()).collect();
    listed.sort();
    assert_eq!(found, listed, "maps/ and the MAPS table disagree");
    for &(name, count, _) in MAPS {
        let m = load(name);
        assert_eq!(m.world.obstacles().len(), count, "{name}");
        assert!(!m.name.is_empty());
    }
}

#[test]
fn paper_maps_hold_the_published_obstacles() {
    let circle = |m: &Map, i: usize| match m.world.obstacles()[i].shape {
        ObstacleShape::Circle { center, radius } => (center[0], center[1], radius),
        ref other => panic!("obstacle {i} is {other:?}"),
    };
    for name in ["paper-scenario-1.ron", "paper-scenario-2.ron"] {
        let m = load(name);
        assert_eq!((m.start, m.goal), (Point::new(-10.0, 10.0), Point::new(10.0, -10.0)), "{name}");
        assert_eq!(m.world.bounds().min, Point::new(-10.0, -10.0));
        assert_eq!(m.world.bounds().max, Point::new(10.0, 10.0));
        assert_eq!((m.start_heading, m.goal_heading), (None, None));
    }
    let m = load("paper-scenario-1.ron");
    assert_eq!(m.name, "paper scenario 1");
    assert_eq!(circle(&m, 0), (-5.9, -2.4, 1.0));
    assert_eq!(circle(&m, 4), (-5.9, -8.3, 1.0));
    assert_eq!(circle(&m, 7), (-2.7, 2.6, 1.0));
    assert_eq!(circle(&m, 13), (0.7, -6.3, 1.0));
    assert_eq!(circle(&m, 19), (4.5, 0.3, 1.0));
    assert_eq!(circle(&m, 24), (7.7, -8.0, 1.0));
    assert!((0..25).all(|i| circle(&m, i).2 == 1.0));
    let m = load("paper-scenario-2.ron");
    assert_eq!(circle(&m, 0), (-5.8, 5.6, 3.0));
    assert_eq!(circle(&m, 4), (6.2, 6.4, 3.0));
    assert_eq!(circle(&m, 5), (6.8, -0.3, 2.0));
    assert_eq!(circle(&m, 8), (0.4, -6.6, 2.0));
    let total_area: Real = m.world.obstacles().iter().map(|o| o.shape.area()).sum();
    assert!((total_area - std::f64::consts::PI * (5.0 * 9.0 + 4.0 * 4.0)).abs() < 1e-9);
}

#[test]
fn polygon_maps_have_concave_polygons() {
    // A polygon the world had to split into more than one convex part.
    let concave = |m: &Map| {
        (0..m.world.obstacles().len()).any(|i| {
            matches!(m.world.obstacles()[i].shape, ObstacleShape::Polygon { .. })
                && m.world.parts().iter().filter(|p| p.obstacle == i).count() > 1
        })
    };
    for name in ["warehouse.ron", "mine-drift.ron", "u-trap.ron"] {
        assert!(concave(&load(name)), "{name}");
    }
}

/// Whether a 4-connected walk on a 0.1 m grid leads from start to goal through cells whose
/// clearance from every obstacle is at least `clearance` m. Steps are much shorter than the
/// thinnest obstacle, so the walk cannot slip through a wall between two cells.
fn connected(m: &Map, from: Point, to: Point, clearance: Real) -> bool {
    let h = 0.1;
    let b = m.world.bounds();
    let (nx, ny) = (((b.max.x - b.min.x) / h) as usize + 1, ((b.max.y - b.min.y) / h) as usize + 1);
    let cell = |p: Point| (((p.x - b.min.x) / h).round() as usize, ((p.y - b.min.y) / h).round() as usize);
    let point = Footprint::point();
    let free = |i: usize, j: usize| {
        let p = Point::new(b.min.x + i as Real * h, b.min.y + j as Real * h);
        let pose = Pose::new(p, 0.0);
        !m.world.intersects(&point, &pose) && m.world.clearance(&point, &pose, clearance + 0.01).distance >= clearance
    };
    let (start, goal) = (cell(from), cell(to));
    let mut seen = vec![false; nx * ny];
    let mut queue = VecDeque::from([start]);
    seen[start.1 * nx + start.0] = true;
    while let Some((i, j)) = queue.pop_front() {
        if (i, j) == goal {
            return true;
        }
        let steps = [(i.wrapping_sub(1), j), (i + 1, j), (i, j.wrapping_sub(1)), (i, j + 1)];
        for (a, c) in steps {
            if a < nx && c < ny && !seen[c * nx + a] {
                seen[c * nx + a] = true;
                if free(a, c) {
                    queue.push_back((a, c));
                }
            }
        }
    }
    false
}

#[test]
fn endpoints_are_clear_and_a_path_exists_except_in_walled_off() {
    let point = Footprint::point();
    for &(name, _, clearance) in MAPS {
        let m = load(name);
        for (which, p) in [("start", m.start), ("goal", m.goal)] {
            let c = m.world.clearance(&point, &Pose::new(p, 0.0), 10.0);
            assert!(c.distance >= 0.5, "{name}: {which} is {} m from obstacle {:?}", c.distance, c.obstacle);
        }
        match clearance {
            Some(c) => assert!(connected(&m, m.start, m.goal, c), "{name}: no path with clearance {c} m"),
            None => {
                assert!(!connected(&m, m.start, m.goal, 0.0), "{name}: the goal is reachable");
                // The walk itself works: it reaches a point outside the ring.
                assert!(connected(&m, m.start, Point::new(0.0, 8.0), 0.3), "{name}");
            }
        }
    }
    // And the walk does block: the U's pocket is closed on three sides, its mouth open.
    let m = load("u-trap.ron");
    assert!(connected(&m, m.start, Point::new(0.0, 0.0), 0.5));
    assert!(!connected(&m, m.start, Point::new(2.5, 0.0), 0.0));
}

#[test]
fn shipped_maps_round_trip_through_the_writer() {
    for &(name, _, _) in MAPS {
        let m = load(name);
        let text = m.to_ron_string();
        let back = parse_map(&text, &m.path).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        assert_eq!(back.name, m.name);
        assert_eq!(back.world.bounds(), m.world.bounds());
        assert_eq!((back.start, back.goal), (m.start, m.goal));
        assert_eq!((back.start_heading, back.goal_heading), (m.start_heading, m.goal_heading));
        assert_eq!(shapes(&back), shapes(&m), "{name}");
    }
}

#[test]
fn clutter_100_is_the_generator_output_for_seed_1() {
    let (bounds, start, goal, obstacles) = generate_polygon_map(100, 1);
    let path = maps_dir().join("clutter-100.ron");
    if std::env::var_os("SLIMEPATH_BLESS_MAPS").is_some() {
        let text = to_ron_string("clutter 100 (seed 1)", &bounds, start, goal, (None, None), &obstacles);
        let header = "// 100 random convex polygons: slimepath::world::generate::generate_polygon_map(100, 1).\n\
                      // Regenerate with SLIMEPATH_BLESS_MAPS=1 cargo test --test maps.\n";
        std::fs::write(&path, format!("{header}{text}")).unwrap();
    }
    let m = load_map(&path).unwrap();
    assert_eq!((m.world.bounds(), m.start, m.goal), (bounds, start, goal));
    // Vertices are rounded to the millimetre; a last-bit difference in sin/cos on another
    // platform could move one by a millimetre, no more.
    let file = shapes(&m);
    assert_eq!(file.len(), obstacles.len());
    for (i, (a, b)) in file.iter().zip(&obstacles).enumerate() {
        let (ObstacleShape::Polygon { vertices: a }, ObstacleShape::Polygon { vertices: b }) = (a, b) else {
            panic!("obstacle {i} is not a polygon");
        };
        assert_eq!(a.len(), b.len(), "obstacle {i}");
        for (p, q) in a.iter().zip(b) {
            assert!((p[0] - q[0]).abs() <= 1.001e-3 && (p[1] - q[1]).abs() <= 1.001e-3, "obstacle {i}: {p:?} {q:?}");
        }
    }
    let point = Footprint::point();
    for p in [m.start, m.goal] {
        assert!(m.world.clearance(&point, &Pose::new(p, 0.0), 5.0).distance >= CLEAR_RADIUS);
    }
}

// ---------------------------------------------------------------------------------------------
// Bad files, through load_map.

struct TempMap(PathBuf);

impl TempMap {
    fn new(name: &str, bytes: &[u8]) -> TempMap {
        let dir = std::env::temp_dir().join(format!("slimepath-tests-maps-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        TempMap(path)
    }
}

impl Drop for TempMap {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

const GOOD: &str = "(
    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),
    start: (-8.0, 8.0),
    goal: (8.0, -8.0),
    obstacles: [
        Circle(center: (0.0, 0.0), radius: 1.0),
        Rectangle(center: (4.0, 4.0), size: (2.0, 1.0), angle: 0.5),
    ],
)
";

/// `GOOD` with one substitution, loaded from a file.
fn load_edited(name: &str, from: &str, to: &str) -> slimepath::Result<Map> {
    assert!(GOOD.contains(from), "{from}");
    let file = TempMap::new(name, GOOD.replacen(from, to, 1).as_bytes());
    load_map(&file.0)
}

fn expect_invalid(r: slimepath::Result<Map>, item: &str, line: usize, needle: &str) {
    match r {
        Err(Error::Invalid { item: got, location, message, .. }) => {
            assert_eq!(got, item, "{message}");
            assert_eq!(location.map(|l| l.line), Some(line), "{message}");
            assert!(message.contains(needle), "`{needle}` not in: {message}");
        }
        other => panic!("expected Invalid {item}, got {other:?}"),
    }
}

#[test]
fn the_good_file_loads() {
    let file = TempMap::new("good.ron", GOOD.as_bytes());
    let m = load_map(&file.0).unwrap();
    assert_eq!(m.name, "good");
    assert_eq!(m.world.obstacles().len(), 2);
}

#[test]
fn a_typo_on_line_3_is_reported_on_line_3() {
    match load_edited("typo.ron", "start: (-8.0, 8.0)", "start: (-8.0; 8.0)") {
        Err(Error::Syntax { path, location: Some(Location { line: 3, .. }), message }) => {
            assert!(path.ends_with("typo.ron"));
            assert!(!message.is_empty());
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn unknown_and_missing_fields_are_named() {
    expect_invalid(load_edited("unknown.ron", "goal:", "gaol:"), "map", 4, "unknown field `gaol`");
    expect_invalid(load_edited("missing.ron", "    goal: (8.0, -8.0),\n", ""), "map", 8, "missing field `goal`");
    expect_invalid(load_edited("field.ron", "radius:", "r:"), "obstacle 0 (Circle)", 6, "unknown field `r`");
}

#[test]
fn bad_polygons_name_the_obstacle() {
    let polygon = |v: &str| format!("Polygon(vertices: [{v}])");
    let cases = [
        ("(5.0, 5.0), (7.0, 7.0), (7.0, 5.0), (5.0, 7.0)", "not simple"), // a bowtie
        ("(5.0, 5.0), (7.0, 5.0), (7.0, 5.0), (7.0, 7.0)", "duplicate consecutive vertex"),
        ("(5.0, 5.0), (7.0, 5.0)", "at least 3 vertices"),
        ("(5.0, 5.0), (6.0, 6.0), (7.0, 7.0)", "collinear"),
    ];
    for (vertices, needle) in cases {
        let r = load_edited(
            "polygon.ron",
            "Rectangle(center: (4.0, 4.0), size: (2.0, 1.0), angle: 0.5)",
            &polygon(vertices),
        );
        expect_invalid(r, "obstacle 1 (Polygon)", 7, needle);
    }
}

#[test]
fn bad_numbers_and_bounds_are_invalid() {
    expect_invalid(load_edited("nan.ron", "radius: 1.0", "radius: NaN"), "obstacle 0 (Circle)", 6, "radius is NaN");
    expect_invalid(load_edited("zero.ron", "size: (2.0, 1.0)", "size: (0.0, 1.0)"), "obstacle 1 (Rectangle)", 7, "> 0");
    expect_invalid(
        load_edited("inverted.ron", "min: (-10.0, -10.0), max: (10.0, 10.0)", "min: (10.0, -10.0), max: (-10.0, 10.0)"),
        "bounds",
        2,
        "empty or inverted",
    );
}

#[test]
fn a_goal_outside_the_bounds_is_an_endpoint_error_with_the_distance() {
    match load_edited("outside.ron", "goal: (8.0, -8.0)", "goal: (13.0, -14.0)") {
        Err(Error::Endpoint { which: Endpoint::Goal, x, y, message }) => {
            assert_eq!((x, y), (13.0, -14.0));
            assert!(message.contains("by 5.000 m"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn empty_binary_and_huge_files_fail_cleanly() {
    let empty = TempMap::new("empty.ron", b"");
    match load_map(&empty.0) {
        Err(Error::Syntax { message, .. }) => assert!(message.contains("empty"), "{message}"),
        other => panic!("{other:?}"),
    }
    let binary = TempMap::new("binary.ron", &[0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 0x0d, 0xff]);
    match load_map(&binary.0) {
        Err(Error::Syntax { location: Some(Location { line: 1, column: 1 }), message, .. }) => {
            assert!(message.contains("not UTF-8"), "{message}")
        }
        other => panic!("{other:?}"),
    }
    // Valid UTF-8 that is not RON at all.
    let noise = TempMap::new("noise.ron", b"\x00\x01\x02 hello \x7f");
    assert!(matches!(load_map(&noise.0), Err(Error::Syntax { location: Some(_), .. })));
    let huge = TempMap::new("huge.ron", b"");
    std::fs::File::options().write(true).open(&huge.0).unwrap().set_len(17 << 20).unwrap();
    match load_map(&huge.0) {
        Err(Error::Invalid { item, message, .. }) => {
            assert_eq!(item, "file");
            assert!(message.contains("file too large"), "{message}");
        }
        other => panic!("{other:?}"),
    }
}

// ---- the world model is exact: no vertex, part or area is lost --------------------------------

use slimepath::certify::{certify, CertifyConfig};
use slimepath::geometry::curve::{EndHeadings, PathCurve};
use slimepath::geometry::Vector;
use slimepath::robot::Robot;
use slimepath::world::{Bounds, World};

/// Certifies the straight segment from `a` to `b` (three collinear nodes) and returns whether
/// it was called collision-free, with the world's parts checked first.
fn line_is_certified_clear(world: &World, robot: &Robot, a: (Real, Real), b: (Real, Real)) -> bool {
    world.verify_parts().unwrap();
    let pts = [Point::new(a.0, a.1), Point::new((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0), Point::new(b.0, b.1)];
    let curve = PathCurve::new(&pts, Default::default(), Default::default(), EndHeadings::default()).unwrap();
    certify(&curve, world, robot, &CertifyConfig::default()).collision_free()
}

fn wide_world(shapes: Vec<ObstacleShape>) -> World {
    let bounds = Bounds { min: Vector::new(-600.0, -600.0), max: Vector::new(600.0, 600.0) };
    World::new(bounds, shapes).unwrap()
}

#[test]
fn a_kilometre_wall_keeps_the_4_cm_rise_of_its_top() {
    // The top rises 4 cm over 500 m (a turn of 1.6e-4 rad at the peak): parry's
    // `from_convex_polyline` dropped the peak and a line 2 cm inside the wall was certified.
    let wall = ObstacleShape::Polygon {
        vertices: vec![[-500.0, 0.0], [500.0, 0.0], [500.0, 1.0], [0.0, 1.04], [-500.0, 1.0]],
    };
    let world = wide_world(vec![wall]);
    assert!(!line_is_certified_clear(&world, &Robot::paper_point(), (-10.0, 1.02), (10.0, 1.02)));
    // Above the peak it is clear: the test can pass.
    assert!(line_is_certified_clear(&world, &Robot::paper_point(), (-10.0, 1.05), (10.0, 1.05)));
}

/// A convex cap under an arc of radius 1 km with vertices 10 cm apart, apex at (0, 0):
/// the turn at each vertex is 1e-4 rad, below parry's 1.7e-4 rad collinearity threshold.
fn kilometre_arc() -> ObstacleShape {
    let r = 1000.0;
    let n = 400; // 2·400 steps of 0.1 m: from x ≈ −40 m to 40 m, sagitta 0.8 m.
    let step = 0.1 / r;
    let mut vertices: Vec<[Real; 2]> =
        (-n..=n).rev().map(|k| k as Real * step).map(|a| [-r * a.sin(), r * a.cos() - r]).collect();
    vertices.reverse();
    let (x0, x1) = (vertices[0][0], vertices[vertices.len() - 1][0]);
    // Counter-clockwise: the arc runs from right to left after the bottom edge.
    let mut ring = vec![[x0, -5.0], [x1, -5.0]];
    ring.extend(vertices.iter().rev());
    ObstacleShape::Polygon { vertices: ring }
}

#[test]
fn an_arc_of_radius_one_kilometre_is_not_replaced_by_its_chord() {
    // At |x| ≤ 20 m the arc is above y = −0.2; its chord is at y = −0.8. A point 0.3 m below
    // the apex and a 0.3 m disc at the apex's height were certified 0.5 m clear of the chord.
    let world = wide_world(vec![kilometre_arc()]);
    let point = Robot::paper_point();
    assert!(!line_is_certified_clear(&world, &point, (-20.0, -0.3), (20.0, -0.3)));
    assert!(line_is_certified_clear(&world, &point, (-20.0, 0.05), (20.0, 0.05)));
}

#[test]
fn an_arc_of_radius_one_kilometre_is_not_replaced_by_its_chord_for_disc_agv() {
    let world = wide_world(vec![kilometre_arc()]);
    let disc = common::load_robot("disc-agv.urdf");
    assert!(!line_is_certified_clear(&world, &disc, (-20.0, 0.0), (20.0, 0.0)));
    assert!(line_is_certified_clear(&world, &disc, (-20.0, 0.35), (20.0, 0.35)));
}

#[test]
fn a_thin_rotated_rectangle_keeps_every_grid_part() {
    // 30 m × 1e-12 m at 1.2 rad: its grid cells have areas under 1e-12 m², 4 of its 18 parts
    // were dropped, and a line across it, where no path exists, was certified.
    let sliver = ObstacleShape::Rectangle { center: [0.0, 0.0], size: [30.0, 1e-12], angle: 1.2 };
    let world = wide_world(vec![sliver]);
    // Along the sliver's direction, crossings every 2 m: each must be refused.
    let (s, c) = 1.2f64.sin_cos();
    for k in -7..=7 {
        let t = k as Real * 2.0 + 0.37;
        let (x, y) = (c * t, s * t);
        assert!(
            !line_is_certified_clear(&world, &Robot::paper_point(), (x - 1.0, y), (x + 1.0, y)),
            "a line across the sliver at t = {t} m was certified"
        );
    }
    // Beyond its end, clear.
    assert!(line_is_certified_clear(
        &world,
        &Robot::paper_point(),
        (c * 15.5 - 1.0, s * 15.5),
        (c * 15.5 + 1.0, s * 15.5)
    ));
}

#[test]
fn every_shipped_and_generated_map_is_decomposed_exactly() {
    for (name, _, _) in MAPS {
        let m = load(name);
        m.world.verify_parts().unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    for (n, seed) in [(1, 1), (100, 1), (1000, 7), (5000, 3)] {
        let (bounds, _, _, shapes) = generate_polygon_map(n, seed);
        let world = World::new(bounds, shapes).unwrap();
        world.verify_parts().unwrap_or_else(|e| panic!("generated {n}/{seed}: {e}"));
    }
}

#[test]
fn the_peak_parry_drops_is_a_vertex_of_a_part() {
    // parry's own constructor drops the wall's peak (checked, so that this test notices if parry
    // changes); the world keeps it as a vertex of one of its parts.
    let peak = vec![[-500.0, 0.0], [500.0, 0.0], [500.0, 1.0], [0.0, 1.04], [-500.0, 1.0]];
    let parry =
        parry2d_f64::shape::ConvexPolygon::from_convex_polyline(peak.iter().map(|v| Vector::new(v[0], v[1])).collect())
            .unwrap();
    assert_eq!(parry.points().len(), 4);
    let world = wide_world(vec![ObstacleShape::Polygon { vertices: peak }]);
    assert!(world
        .parts()
        .iter()
        .any(|p| p.shape.as_convex_polygon().is_some_and(|c| c.points().contains(&Vector::new(0.0, 1.04)))));
}

#[test]
fn the_largest_map_generate_writes_is_one_the_loader_reads() {
    // `generate --obstacles 1000000` used to write a map no command could read (over 16 MiB).
    use slimepath::world::generate::MAX_OBSTACLES;
    let (bounds, start, goal, shapes) = generate_polygon_map(MAX_OBSTACLES, 1);
    let text = to_ron_string("largest", &bounds, start, goal, (None, None), &shapes);
    assert!(text.len() as u64 <= slimepath::io::map::MAX_FILE_BYTES, "{} bytes", text.len());
    let m = parse_map(&text, Path::new("largest.ron")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.world.obstacles().len(), MAX_OBSTACLES);
}

#[test]
fn check_refuses_a_straight_path_through_the_kilometre_arc() {
    // The command-line form: `check` called a line 0.5 m inside the arc feasible.
    let dir = common::tmpdir("arc");
    let bounds = Bounds { min: Vector::new(-45.0, -10.0), max: Vector::new(45.0, 10.0) };
    let (start, goal) = (Point::new(-20.0, -0.3), Point::new(20.0, -0.3));
    let map = dir.write("arc.ron", to_ron_string("arc", &bounds, start, goal, (None, None), &[kilometre_arc()]));
    let path = dir.write("line.csv", "x,y\n-20.0,-0.3\n0.0,-0.3\n20.0,-0.3\n");
    let o = common::check_cli(&map, &common::robot_path("point.urdf"), &path);
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert_eq!(o.status.code(), Some(5), "{out}\n{err}");
    assert!(out.contains("obstacle 0") || err.contains("obstacle 0"), "{out}\n{err}");
}
