//! Property tests (proptest): on random maps, start/goal pairs and robots, `plan` never panics;
//! it returns a plan or a clear endpoint error, and any plan it calls collision-free passes an
//! independent dense check written here from scratch (no parry, no certification code): the
//! footprint is posed every millimetre of arc length and tested exactly against every obstacle.

use proptest::prelude::*;
use slimepath::cost::Endpoints;
use slimepath::geometry::curve::EndHeadings;
use slimepath::geometry::{Point, Vector};
use slimepath::planner::{self, Method, PlannerConfig};
use slimepath::robot::{CurvatureSource, Footprint, FootprintShape, Robot};
use slimepath::world::{Bounds, ObstacleShape, World};

type P = (f64, f64);

fn obstacle() -> impl Strategy<Value = ObstacleShape> {
    prop_oneof![
        ((-9.0..9.0f64, -9.0..9.0f64), 0.2..2.5f64)
            .prop_map(|(c, r)| ObstacleShape::Circle { center: [c.0, c.1], radius: r }),
        ((-9.0..9.0f64, -9.0..9.0f64), (0.2..4.0f64, 0.2..4.0f64), -3.2..3.2f64)
            .prop_map(|(c, s, a)| ObstacleShape::Rectangle { center: [c.0, c.1], size: [s.0, s.1], angle: a }),
        // Star-shaped polygons with sorted angles are simple, and often concave.
        ((-8.0..8.0f64, -8.0..8.0f64), prop::collection::vec((0.0..1.0f64, 0.4..2.5f64), 3..9)).prop_map(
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
        (0.1..0.5f64).prop_map(|r| Robot {
            name: "disc".into(),
            footprint: Footprint::disc(r).unwrap(),
            max_curvature: Some(1.0),
            curvature_source: CurvatureSource::Explicit
        }),
        ((0.3..1.2f64, 0.2..0.6f64), -0.3..0.3f64).prop_map(|(s, off)| Robot {
            name: "rect".into(),
            footprint: Footprint::from_pieces(vec![FootprintShape::Rectangle {
                center: [off, 0.0],
                size: [s.0, s.1],
                yaw: 0.0
            }])
            .unwrap(),
            max_curvature: None,
            curvature_source: CurvatureSource::Unconstrained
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

fn dense_check_collides(plan: &planner::Plan, robot: &Robot, obstacles: &[ObstacleShape]) -> Option<(f64, usize)> {
    for s in plan.curve.sample_by_arc_length(0.001) {
        for region in footprint_regions(robot, s.x, s.y, s.theta) {
            if let Some(i) = obstacles.iter().position(|o| overlaps(&region, o)) {
                return Some((s.s, i));
            }
        }
    }
    None
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(40),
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
        let world = World::new(bounds, obstacles.clone()).unwrap();
        let endpoints = Endpoints { start: Point::new(start.0, start.1), goal: Point::new(goal.0, goal.1), headings: EndHeadings::default() };
        let method = if slimepath_method { Method::Slimepath } else { Method::Paper };
        let config = PlannerConfig { method, seed, iterations: Some(6), form2_iterations: 6, ..Default::default() };
        match planner::plan_in(&world, &robot, endpoints, &config) {
            Err(slimepath::Error::Endpoint { .. }) => {}
            Err(e) => prop_assert!(false, "unexpected error: {e}"),
            Ok(plan) => {
                if plan.certificate.collision_free {
                    prop_assert_eq!(dense_check_collides(&plan, &robot, &obstacles), None);
                }
                if plan.feasible() {
                    prop_assert!(plan.certificate.max_curvature <= robot.max_curvature.unwrap_or(f64::INFINITY));
                    prop_assert!(plan.certificate.in_bounds);
                }
            }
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
    let config =
        PlannerConfig { method: Method::from_name("lrsma-m3").unwrap(), iterations: Some(1), ..Default::default() };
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
