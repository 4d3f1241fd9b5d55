//! Property tests (proptest): on random maps, start/goal pairs and robots, `plan` never panics;
//! it returns a plan or a clear endpoint error, and any plan it calls collision-free passes an
//! independent dense check written here from scratch (no parry, no certification code): the
//! footprint is posed every millimetre of arc length and tested exactly against every obstacle
//! (and, for a point robot, every millimetre chord against every obstacle edge, so that a path
//! across a wall thinner than the sampling is caught too).
//!
//! The obstacle generator includes the shapes that once broke the world model: finely digitised
//! arcs (convex caps and concave crescents whose vertices turn by less than parry's 1.7e-4 rad
//! collinearity threshold), near-collinear polygons (edges subdivided with dents of 1e-12 to
//! 1e-5 m), and thin rotated rectangles (2–16 m by 1e-12 to 1e-3 m). A second property checks
//! the world itself: its parts cover exactly the obstacles (`World::verify_parts`) and agree with
//! an exact point-in-obstacle test at random points.
//!
//! The default run is short (40 cases per property). The documented long run, 10,000 cases per
//! property:
//!
//! ```sh
//! SLIMEPATH_PROPTEST_CASES=10000 cargo test --release --test properties
//! ```
//!
//! (`PROPTEST_CASES` is read too, for compatibility.)

use proptest::prelude::*;
use slimepath::cost::Endpoints;
use slimepath::geometry::curve::EndHeadings;
use slimepath::geometry::{Point, Vector};
use slimepath::planner::{self, Method, PlannerConfig};
use slimepath::robot::{Footprint, FootprintShape, Robot};
use slimepath::world::{Bounds, ObstacleShape, World};

type P = (f64, f64);

/// Rotates `pts` (given about the origin) by `angle` and moves them to `c`.
fn placed(pts: Vec<P>, c: P, angle: f64) -> ObstacleShape {
    let (s, co) = angle.sin_cos();
    ObstacleShape::Polygon {
        vertices: pts.iter().map(|&(x, y)| [c.0 + co * x - s * y, c.1 + s * x + co * y]).collect(),
    }
}

/// A finely digitised arc of radius 50–400 m whose vertices turn by 3e-5 to 1.6e-4 rad (below
/// parry's collinearity threshold): a convex cap closed by a chord below it, or a concave
/// crescent (the arc and a copy shifted down by its thickness).
fn dense_arc() -> impl Strategy<Value = ObstacleShape> {
    (
        (-7.0..7.0f64, -7.0..7.0f64),
        50.0..400.0f64,
        3e-5..1.6e-4f64,
        20usize..300,
        -3.2..3.2f64,
        0.02..1.0f64,
        any::<bool>(),
    )
        .prop_map(|(c, r, turn, n, angle, thick, crescent)| {
            // At most 12 m of arc.
            let n = n.min((12.0 / (r * turn)) as usize).max(3);
            let arc: Vec<P> = (0..=n)
                .map(|k| {
                    let a = (k as f64 - n as f64 / 2.0) * turn;
                    (r * a.sin(), r * a.cos() - r)
                })
                .collect();
            let mut pts = arc.clone();
            if crescent {
                pts.extend(arc.iter().rev().map(|&(x, y)| (x, y - thick)));
            } else {
                let bottom = arc[0].1 - thick;
                pts.push((arc[n].0, bottom));
                pts.push((arc[0].0, bottom));
            }
            placed(pts, c, angle)
        })
}

/// A rectangle whose edges are subdivided into 2–40 pieces with dents of ±1e-12 to ±1e-5 m:
/// nearly collinear vertices, some reflex by a hair.
fn near_collinear() -> impl Strategy<Value = ObstacleShape> {
    (
        (-8.0..8.0f64, -8.0..8.0f64),
        (0.5..5.0f64, 0.5..5.0f64),
        -3.2..3.2f64,
        2usize..40,
        5.0..12.0f64,
        prop::collection::vec(-1.0..1.0f64, 160),
    )
        .prop_map(|(c, (w, h), angle, k, exponent, dents)| {
            let delta = 10f64.powf(-exponent);
            let corners = [(-w / 2.0, -h / 2.0), (w / 2.0, -h / 2.0), (w / 2.0, h / 2.0), (-w / 2.0, h / 2.0)];
            let mut pts = Vec::new();
            for e in 0..4 {
                let (a, b) = (corners[e], corners[(e + 1) % 4]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let len = (dx * dx + dy * dy).sqrt();
                let (nx, ny) = (dy / len, -dx / len);
                pts.push(a);
                for i in 1..k {
                    let t = i as f64 / k as f64;
                    let d = delta * dents[(e * 40 + i) % dents.len()];
                    pts.push((a.0 + t * dx + d * nx, a.1 + t * dy + d * ny));
                }
            }
            placed(pts, c, angle)
        })
}

/// A rectangle 2–16 m long and 1e-12 to 1e-3 m thick at any angle.
fn thin_rectangle() -> impl Strategy<Value = ObstacleShape> {
    ((-8.0..8.0f64, -8.0..8.0f64), 2.0..16.0f64, 3.0..12.0f64, -3.2..3.2f64).prop_map(|(c, l, exponent, a)| {
        ObstacleShape::Rectangle { center: [c.0, c.1], size: [l, 10f64.powf(-exponent)], angle: a }
    })
}

fn obstacle() -> impl Strategy<Value = ObstacleShape> {
    prop_oneof![
        2 => dense_arc(),
        2 => near_collinear(),
        2 => thin_rectangle(),
        3 => ((-9.0..9.0f64, -9.0..9.0f64), 0.2..2.5f64)
            .prop_map(|(c, r)| ObstacleShape::Circle { center: [c.0, c.1], radius: r }),
        3 => ((-9.0..9.0f64, -9.0..9.0f64), (0.2..4.0f64, 0.2..4.0f64), -3.2..3.2f64)
            .prop_map(|(c, s, a)| ObstacleShape::Rectangle { center: [c.0, c.1], size: [s.0, s.1], angle: a }),
        // Star-shaped polygons with sorted angles are simple, and often concave.
        3 => ((-8.0..8.0f64, -8.0..8.0f64), prop::collection::vec((0.0..1.0f64, 0.4..2.5f64), 3..9)).prop_map(
            |(c, mut pts)| {
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                let n = pts.len() as f64;
                let vertices = pts
                    .iter()
                    .enumerate()
                    .map(|(i, &(jitter, r))| {
                        let a = (i as f64 + 0.8 * jitter) / n * std::f64::consts::TAU;
                        [c.0 + r * a.cos(), c.1 + r * a.sin()]
                    })
                    .collect();
                ObstacleShape::Polygon { vertices }
            }
        ),
    ]
}

fn robot() -> impl Strategy<Value = Robot> {
    prop_oneof![
        Just(Robot::paper_point()),
        (0.1..0.5f64).prop_map(|r| Robot::new("disc", Footprint::disc(r).unwrap()).with_max_curvature(1.0)),
        ((0.3..1.2f64, 0.2..0.6f64), -0.3..0.3f64).prop_map(|(s, off)| {
            let body = FootprintShape::Rectangle { center: [off, 0.0], size: [s.0, s.1], yaw: 0.0 };
            Robot::new("rect", Footprint::from_pieces(vec![body]).unwrap())
        }),
    ]
}

// ---- an independent collision check -------------------------------------------------------

fn seg_seg(a: P, b: P, c: P, d: P) -> bool {
    let cross = |o: P, p: P, q: P| (p.0 - o.0) * (q.1 - o.1) - (p.1 - o.1) * (q.0 - o.0);
    let (d1, d2, d3, d4) = (cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d));
    ((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0))
}

fn point_in_polygon(p: P, poly: &[P]) -> bool {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
            inside = !inside;
        }
    }
    inside
}

fn dist_point_segment(p: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

fn obstacle_polygon(o: &ObstacleShape) -> Option<Vec<P>> {
    match o {
        ObstacleShape::Circle { .. } => None,
        ObstacleShape::Polygon { vertices } => Some(vertices.iter().map(|v| (v[0], v[1])).collect()),
        ObstacleShape::Rectangle { center, size, angle } => {
            let (s, c) = angle.sin_cos();
            let (hx, hy) = (size[0] / 2.0, size[1] / 2.0);
            Some(
                [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
                    .iter()
                    .map(|&(x, y)| (center[0] + c * x - s * y, center[1] + s * x + c * y))
                    .collect(),
            )
        }
    }
}

/// Does a footprint region (a polygon, or a disc given as centre + radius, or a point) overlap
/// an obstacle? Exact for polygons and discs; touching counts as overlap.
fn overlaps(fp: &Region, o: &ObstacleShape) -> bool {
    match (fp, o) {
        (Region::Disc(c, r), ObstacleShape::Circle { center, radius }) => {
            ((c.0 - center[0]).powi(2) + (c.1 - center[1]).powi(2)).sqrt() <= r + radius
        }
        (Region::Disc(c, r), _) => {
            let poly = obstacle_polygon(o).unwrap();
            point_in_polygon(*c, &poly)
                || (0..poly.len()).any(|i| dist_point_segment(*c, poly[i], poly[(i + 1) % poly.len()]) <= *r)
        }
        (Region::Polygon(fp), ObstacleShape::Circle { center, radius }) => {
            let c = (center[0], center[1]);
            point_in_polygon(c, fp)
                || (0..fp.len()).any(|i| dist_point_segment(c, fp[i], fp[(i + 1) % fp.len()]) <= *radius)
        }
        (Region::Polygon(fp), _) => {
            let poly = obstacle_polygon(o).unwrap();
            let edges = |p: &Vec<P>| (0..p.len()).map(|i| (p[i], p[(i + 1) % p.len()])).collect::<Vec<_>>();
            point_in_polygon(fp[0], &poly)
                || point_in_polygon(poly[0], fp)
                || edges(fp).iter().any(|&(a, b)| edges(&poly).iter().any(|&(c, d)| seg_seg(a, b, c, d)))
        }
    }
}

enum Region {
    Disc(P, f64),
    Polygon(Vec<P>),
}

fn footprint_regions(robot: &Robot, x: f64, y: f64, th: f64) -> Vec<Region> {
    let (s, c) = th.sin_cos();
    let tf = |v: [f64; 2]| (x + c * v[0] - s * v[1], y + s * v[0] + c * v[1]);
    if robot.footprint.is_point() {
        return vec![Region::Disc((x, y), 0.0)];
    }
    robot
        .footprint
        .pieces()
        .iter()
        .map(|p| match p {
            FootprintShape::Disc { center, radius } => Region::Disc(tf(*center), *radius),
            other => Region::Polygon(other.outline().into_iter().map(tf).collect()),
        })
        .collect()
}

/// Whether the segment `a`–`b` crosses an edge of a polygonal obstacle (a point robot's chord
/// between samples: catches walls thinner than the sampling).
fn chord_crosses(a: P, b: P, o: &ObstacleShape) -> bool {
    obstacle_polygon(o).is_some_and(|poly| (0..poly.len()).any(|i| seg_seg(a, b, poly[i], poly[(i + 1) % poly.len()])))
}

fn dense_check_collides(plan: &planner::Plan, robot: &Robot, obstacles: &[ObstacleShape]) -> Option<(f64, usize)> {
    let samples = plan.curve.sample_by_arc_length(0.001);
    for (k, s) in samples.iter().enumerate() {
        for region in footprint_regions(robot, s.x, s.y, s.theta) {
            if let Some(i) = obstacles.iter().position(|o| overlaps(&region, o)) {
                return Some((s.s, i));
            }
        }
        if robot.footprint.is_point() && k > 0 {
            let p = &samples[k - 1];
            if let Some(i) = obstacles.iter().position(|o| chord_crosses((p.x, p.y), (s.x, s.y), o)) {
                return Some((s.s, i));
            }
        }
    }
    None
}

/// Distance from `p` to the boundary of an obstacle, m (exact, no parry).
fn boundary_distance(p: P, o: &ObstacleShape) -> f64 {
    match o {
        ObstacleShape::Circle { center, radius } => {
            (((p.0 - center[0]).powi(2) + (p.1 - center[1]).powi(2)).sqrt() - radius).abs()
        }
        _ => {
            let poly = obstacle_polygon(o).unwrap();
            (0..poly.len())
                .map(|i| dist_point_segment(p, poly[i], poly[(i + 1) % poly.len()]))
                .fold(f64::INFINITY, f64::min)
        }
    }
}

fn inside_obstacle(p: P, o: &ObstacleShape) -> bool {
    match o {
        ObstacleShape::Circle { center, radius } => {
            ((p.0 - center[0]).powi(2) + (p.1 - center[1]).powi(2)).sqrt() <= *radius
        }
        _ => point_in_polygon(p, &obstacle_polygon(o).unwrap()),
    }
}

fn cases() -> u32 {
    ["SLIMEPATH_PROPTEST_CASES", "PROPTEST_CASES"]
        .iter()
        .find_map(|k| std::env::var(k).ok().and_then(|v| v.parse().ok()))
        .unwrap_or(40)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn plan_never_panics_and_never_calls_a_colliding_path_collision_free(
        obstacles in prop::collection::vec(obstacle(), 0..7),
        start in (-9.5..9.5f64, -9.5..9.5f64),
        goal in (-9.5..9.5f64, -9.5..9.5f64),
        robot in robot(),
        seed in 0u64..1000,
        slimepath_method in any::<bool>(),
        near in prop::option::weighted(0.15, (-0.5..0.5f64, -0.5..0.5f64)),
    ) {
        // Sometimes put the goal right next to the start (or on it): degenerate but legal input.
        let goal = match near {
            Some((dx, dy)) => ((start.0 + dx).clamp(-9.9, 9.9), (start.1 + dy).clamp(-9.9, 9.9)),
            None => goal,
        };
        let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
        let world = World::new(bounds, obstacles.clone()).unwrap_or_else(|e| panic!("{e:?}: {obstacles:?}"));
        let endpoints = Endpoints { start: Point::new(start.0, start.1), goal: Point::new(goal.0, goal.1), headings: EndHeadings::default() };
        let method = if slimepath_method { Method::Slimepath } else { Method::Paper };
        let config = PlannerConfig::default().with_method(method).with_seed(seed).with_iterations(Some(6)).with_form2_iterations(6);
        match planner::plan_in(&world, &robot, endpoints, &config) {
            Err(slimepath::Error::Endpoint { .. }) => {}
            Err(e) => prop_assert!(false, "unexpected error: {e}"),
            Ok(plan) => {
                if plan.certificate.collision_free() {
                    prop_assert_eq!(dense_check_collides(&plan, &robot, &obstacles), None);
                }
                if plan.feasible() {
                    prop_assert!(plan.certificate.max_curvature <= robot.max_curvature.unwrap_or(f64::INFINITY));
                    prop_assert!(plan.certificate.in_bounds());
                }
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn the_world_is_exactly_its_obstacles(
        obstacles in prop::collection::vec(obstacle(), 1..5),
        points in prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), 300),
    ) {
        let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
        let world = World::new(bounds, obstacles.clone()).unwrap_or_else(|e| panic!("{e:?}: {obstacles:?}"));
        prop_assert_eq!(world.verify_parts(), Ok(()));
        // Random points, plus points just inside every polygon vertex's neighbourhood: on the
        // obstacle exactly when the world says so, except within 1e-7 m of a boundary.
        let point = Footprint::point();
        let mut probes = points.clone();
        for o in &obstacles {
            if let ObstacleShape::Polygon { vertices } = o {
                let n = vertices.len();
                for i in (0..n).step_by((n / 20).max(1)) {
                    // The midpoint between a vertex and the centroid of its neighbours, nudged.
                    let (a, b, c) = (vertices[(i + n - 1) % n], vertices[i], vertices[(i + 1) % n]);
                    probes.push(((a[0] + 2.0 * b[0] + c[0]) / 4.0, (a[1] + 2.0 * b[1] + c[1]) / 4.0));
                }
            }
        }
        for p in probes {
            // The band: parry's GJK point projection, which the world's point queries use, is
            // accurate to about 1e-8 m on a part with nearly straight vertices (probes 1.7e-9 m
            // and 1.1e-8 m inside such parts were called outside); the parts themselves are
            // exact (`verify_parts`, exact arithmetic on their vertices).
            if obstacles.iter().any(|o| boundary_distance(p, o) < 1e-7) {
                continue;
            }
            let truth = obstacles.iter().any(|o| inside_obstacle(p, o));
            let world_says = world.intersects(&point, &slimepath::geometry::Pose::new(Vector::new(p.0, p.1), 0.0));
            prop_assert_eq!(world_says, truth, "at {:?}", p);
        }
    }
}

#[test]
fn the_independent_check_itself_catches_a_collision() {
    // A straight plan through a rectangle: the dense check must flag it (the check can fail).
    let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
    let obstacles = vec![ObstacleShape::Rectangle { center: [0.0, 0.0], size: [0.5, 0.5], angle: 0.4 }];
    let world = World::new(bounds, obstacles.clone()).unwrap();
    let robot = Robot::paper_point();
    let endpoints =
        Endpoints { start: Point::new(-5.0, 0.1), goal: Point::new(5.0, 0.1), headings: EndHeadings::default() };
    let config = PlannerConfig::default().with_method(Method::from_name("lrsma-m3").unwrap()).with_iterations(Some(1));
    let mut plan = planner::plan_in(&world, &robot, endpoints, &config).unwrap();
    plan.curve = slimepath::geometry::curve::PathCurve::new(
        &[Point::new(-5.0, 0.1), Point::new(0.0, 0.1), Point::new(5.0, 0.1)],
        Default::default(),
        Default::default(),
        EndHeadings::default(),
    )
    .unwrap();
    assert!(dense_check_collides(&plan, &robot, &obstacles).is_some());
}

#[test]
fn the_chord_check_catches_a_crossing_of_a_wall_thinner_than_the_sampling() {
    // A 1e-9 m wall: no millimetre sample lands inside it, but the chord between two does cross.
    let wall = ObstacleShape::Rectangle { center: [0.0, 0.0], size: [1e-9, 4.0], angle: 0.3 };
    assert!(!inside_obstacle((0.0005, 0.0), &wall) && !inside_obstacle((-0.0005, 0.0), &wall));
    assert!(chord_crosses((-0.0005, 0.0), (0.0005, 0.0), &wall));
    assert!(!chord_crosses((0.001, 0.0), (0.002, 0.0), &wall));
}

#[test]
fn a_path_across_a_wall_1e_8_m_thick_is_not_certified() {
    // Found by the 10,000-case run: parry's GJK gave a point on the centre line of this wall a
    // clearance of 5e-9 m, so conservative advancement stepped across it and the plan was called
    // collision-free. Thin parts now also carry their edges as segments.
    let obstacles = vec![
        ObstacleShape::Polygon {
            vertices: vec![
                [-1.6836270046006665, -2.963539308783227],
                [-2.8653424564206573, -1.5930571260524626],
                [-2.42049541811601, -3.179223503789851],
                [-0.013843014405868548, -3.838044431676352],
            ],
        },
        ObstacleShape::Rectangle {
            center: [-6.333437692872848, -3.0395521663658016],
            size: [12.063125324383012, 9.583746329339488e-9],
            angle: 0.7451068063931874,
        },
    ];
    let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
    let world = World::new(bounds, obstacles.clone()).unwrap();
    let robot = Robot::paper_point();
    let endpoints = Endpoints {
        start: Point::new(-7.422276157941727, 7.36683238379109),
        goal: Point::new(-8.812079084449262, -7.7573625806579125),
        headings: EndHeadings::default(),
    };
    let config = PlannerConfig::default()
        .with_method(Method::Slimepath)
        .with_seed(0)
        .with_iterations(Some(6))
        .with_form2_iterations(6);
    let plan = planner::plan_in(&world, &robot, endpoints, &config).unwrap();
    if plan.certificate.collision_free() {
        assert_eq!(dense_check_collides(&plan, &robot, &obstacles), None);
    }
    // And the wall itself: a straight line across it is refused.
    let line = slimepath::geometry::curve::PathCurve::new(
        &[Point::new(-7.0, 2.0), Point::new(-5.0, -2.0), Point::new(-3.0, -6.0)],
        Default::default(),
        Default::default(),
        EndHeadings::default(),
    )
    .unwrap();
    let cert = slimepath::certify::certify(&line, &world, &robot, &Default::default());
    assert!(!cert.collision_free(), "{cert:?}");
}
