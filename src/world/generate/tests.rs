//! The generator's tests: determinism, validity, each kind's layout, and the settings it refuses.

use super::*;
use crate::robot::Footprint;
use crate::world::World;
use std::f64::consts::{FRAC_PI_2, PI};

fn vertices(o: &ObstacleShape) -> &[[Real; 2]] {
    match o {
        ObstacleShape::Polygon { vertices } => vertices,
        other => panic!("not a polygon: {other:?}"),
    }
}

#[test]
fn same_seed_same_map_different_seed_different_map() {
    let a = generate_polygon_map(200, 42);
    let b = generate_polygon_map(200, 42);
    let c = generate_polygon_map(200, 43);
    assert_eq!(a.3, b.3);
    assert_eq!((a.0, a.1, a.2), (b.0, b.1, b.2));
    assert_eq!(a.3.len(), 200);
    assert_eq!(c.3.len(), 200);
    assert_ne!(a.3, c.3);
    // Same size box for the same count, whatever the seed.
    assert_eq!(a.0, c.0);
}

#[test]
fn polygons_are_small_convex_disjoint_and_inside() {
    let (bounds, start, goal, obstacles) = generate_polygon_map(500, 3);
    let side = SIDE_PER_100 * 5f64.sqrt();
    assert!((bounds.max.x - side).abs() < 1e-9 && bounds.max.y == bounds.max.x);
    let mut kinds = [0usize; 6];
    for o in &obstacles {
        let v = vertices(o);
        kinds[v.len()] += 1;
        assert!(crate::task::polygon_problem(v).is_ok(), "{v:?}");
        let n = v.len();
        for i in 0..n {
            let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
            let turn = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            assert!(turn > 0.0, "not strictly convex and counter-clockwise: {v:?}");
        }
        assert!(v.iter().all(|p| bounds.contains(Point::new(p[0], p[1]), 0.0)));
    }
    assert!(kinds[3] > 100 && kinds[4] > 100 && kinds[5] > 100, "{kinds:?}");
    // Non-overlapping, and the clear zones hold, checked on the real shapes.
    let world = World::new(bounds, obstacles.clone()).unwrap();
    let point = Footprint::point();
    for p in [start, goal] {
        let c = world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), 10.0);
        assert!(c.distance >= CLEAR_RADIUS, "{c:?} at {p:?}");
    }
    // Each polygon, used as a footprint inflated by half the gap, reaches no other obstacle.
    for (i, o) in obstacles.iter().enumerate() {
        let shape = crate::robot::FootprintShape::ConvexPolygon { vertices: vertices(o).to_vec() };
        let fp = Footprint::from_pieces(vec![shape]).unwrap();
        world.for_each_penetration(&fp, &crate::geometry::Pose::IDENTITY, GAP / 2.0, |part, depth| {
            let gap = GAP / 2.0 - depth; // negative when they overlap
            assert_eq!(part.obstacle, i, "obstacle {i} is {gap} m from obstacle {}", part.obstacle);
        });
    }
}

fn spec(kind: MapKind, seed: u64) -> MapSpec {
    MapSpec::new(kind, seed)
}

#[test]
fn the_polygons_kind_is_generate_polygon_map() {
    let g = generate(&MapSpec { obstacles: Some(150), ..spec(MapKind::Polygons, 7) }).unwrap();
    let (bounds, start, goal, obstacles) = generate_polygon_map(150, 7);
    assert_eq!((g.bounds, g.start, g.goal, g.obstacles), (bounds, start, goal, obstacles));
    assert_eq!((g.start_heading, g.goal_heading), (None, None));
    assert_eq!(g.name, "generated, 150 polygons, seed 7");
    assert_eq!(generate(&spec(MapKind::Polygons, 7)).unwrap().obstacles.len(), DEFAULT_POLYGONS);
}

/// The bounding boxes of the suite's robots (robots/{ackermann-car, large-car, forklift,
/// rect-diffdrive}.urdf) at the lanes `maps/reverse/` gives them (3, 4.65, 3.75 and 1.95 m
/// for a kind whose default is 3 m), scaled to lane `l`.
fn suite_bodies(l: Real) -> Vec<Footprint> {
    let boxes = [(3.0, -0.15, 1.056, 0.333), (4.65, -0.3, 1.7, 0.5), (3.75, -1.0, 0.4, 0.4), (1.95, -0.3, 0.3, 0.2)];
    boxes
        .iter()
        .map(|&(lane, back, front, half)| {
            let k = l / lane;
            let piece = crate::robot::FootprintShape::Rectangle {
                center: [k * (back + front) / 2.0, 0.0],
                size: [k * (front - back), 2.0 * k * half],
                yaw: 0.0,
            };
            Footprint::from_pieces(vec![piece]).unwrap()
        })
        .collect()
}

#[test]
fn every_kind_is_deterministic_valid_and_leaves_room_at_both_ends() {
    let point = Footprint::point();
    for kind in MapKind::ALL.into_iter().filter(|&k| k != MapKind::Polygons) {
        for seed in 0..6 {
            let a = generate(&spec(kind, seed)).unwrap();
            assert_eq!(a, generate(&spec(kind, seed)).unwrap(), "{kind} {seed}");
            assert_ne!(a.obstacles, generate(&spec(kind, seed + 100)).unwrap().obstacles, "{kind} {seed}");
            let l = kind.default_lane().unwrap();
            assert_eq!(a.bounds.min, Point::new(0.0, 0.0));
            let world = World::new(a.bounds, a.obstacles.clone()).unwrap_or_else(|e| panic!("{kind} {seed}: {e:?}"));
            for (p, heading) in [(a.start, a.start_heading), (a.goal, a.goal_heading)] {
                assert!(heading.is_some_and(Real::is_finite), "{kind} {seed}");
                if kind.needs_maneuvers() {
                    // Tight places by design: every suite robot fits at both ends, with
                    // at least 0.03 lanes to spare.
                    let pose = crate::geometry::Pose::new(p, heading.unwrap());
                    for body in suite_bodies(l) {
                        let c = world.clearance(&body, &pose, l);
                        let inside = a.bounds.inner_margin(&World::footprint_aabb(&body, &pose));
                        assert!(c.distance >= 0.03 * l && inside >= 0.03 * l, "{kind} {seed}: {p:?} {c:?} {inside}");
                    }
                    continue;
                }
                // Both ends are well inside the map and at least 0.3 lanes from any obstacle.
                let walls = (p.x - a.bounds.min.x).min(a.bounds.max.x - p.x).min(p.y).min(a.bounds.max.y - p.y);
                let c = world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), l);
                assert!(walls >= 0.5 * l - 1e-9 && c.distance >= 0.3 * l, "{kind} {seed}: {p:?} {walls} {c:?}");
            }
            assert!((a.start - a.goal).length() > l, "{kind} {seed}");
            let with = |lane: Real| generate(&MapSpec { lane: Some(lane), ..spec(kind, seed) }).unwrap();
            // The lane scales the layout (up to the millimetre rounding); the default is
            // the kind's.
            let (doubled, same) = (with(2.0 * l), with(l));
            assert_eq!(same.obstacles, a.obstacles);
            assert!((doubled.bounds.max.x - 2.0 * a.bounds.max.x).abs() < 0.01, "{kind}");
            assert!((doubled.goal - a.goal * 2.0).length() < 0.01, "{kind}");
            let free = generate(&MapSpec { free_goal_heading: true, ..spec(kind, seed) }).unwrap();
            assert_eq!(free.goal_heading, None);
            assert_eq!((free.obstacles, free.start_heading), (a.obstacles, a.start_heading));
            assert!(free.name.ends_with("free goal heading"), "{}", free.name);
        }
    }
}

#[test]
fn kinds_have_their_layout() {
    let g = |kind| generate(&spec(kind, 3)).unwrap();
    let parking = g(MapKind::Parking);
    // The goal is a stall entered nose first: up into a lower row, down into an upper one.
    assert!(parking.goal_heading.is_some_and(|h| (h.abs() - FRAC_PI_2).abs() < 1e-12));
    let racks = g(MapKind::Racks);
    assert!(racks.goal_heading.is_some_and(|h| h == 0.0 || h == PI));
    assert!(racks.goal.y > 3.0, "in an upper aisle: {:?}", racks.goal);
    let clutter = g(MapKind::Clutter);
    assert_eq!(clutter.obstacles.len(), DEFAULT_CLUTTER);
    for h in [clutter.start_heading, clutter.goal_heading] {
        assert!(h.is_some_and(|h| (0.0..=FRAC_PI_2).contains(&h)));
    }
    let n = generate(&MapSpec { obstacles: Some(7), ..spec(MapKind::Clutter, 3) }).unwrap();
    assert_eq!(n.obstacles.len(), 7);
    // Clutter keeps the gap: no two obstacles closer than a lane (checked on the shapes).
    let world = World::new(clutter.bounds, clutter.obstacles.clone()).unwrap();
    for (i, o) in clutter.obstacles.iter().enumerate() {
        let piece = match o {
            ObstacleShape::Polygon { vertices } => {
                crate::robot::FootprintShape::ConvexPolygon { vertices: vertices.clone() }
            }
            ObstacleShape::Rectangle { center, size, angle } => {
                crate::robot::FootprintShape::Rectangle { center: *center, size: *size, yaw: *angle }
            }
            other => panic!("{other:?}"),
        };
        let fp = Footprint::from_pieces(vec![piece]).unwrap();
        world.for_each_penetration(&fp, &crate::geometry::Pose::IDENTITY, 1.5 - 0.01, |part, _| {
            assert_eq!(part.obstacle, i, "obstacles {i} and {} are closer than the lane", part.obstacle);
        });
    }
    let track = g(MapKind::Track);
    assert_eq!(track.start_heading, Some(0.0));
    assert!(track.goal_heading == Some(0.0) && track.goal.x < track.start.x || track.goal_heading == Some(PI));
    let corridor = g(MapKind::Corridor);
    assert!(corridor.goal.y > corridor.start.y + 2.0 * 3.0);
}

#[test]
fn maneuver_kinds_leave_no_room_to_turn_forward() {
    let point = Footprint::point();
    for seed in 0..6 {
        let g = |kind| generate(&spec(kind, seed)).unwrap();
        let room = |m: &GeneratedMap, p: Point| {
            let world = World::new(m.bounds, m.obstacles.clone()).unwrap();
            world.clearance(&point, &crate::geometry::Pose::new(p, 0.0), 10.0).distance
        };
        let l = 3.0;
        // Up to the millimetre rounding of the rectangles.
        let close = |a: Real, b: Real| (a - b).abs() <= 1e-3;
        // Dead end: the corridor is a lane wide and closed 0.55 l ahead of the start.
        let d = g(MapKind::DeadEnd);
        assert_eq!(d.start_heading, Some(0.0));
        assert!(close(room(&d, d.start), 0.5 * l), "{seed}: {}", room(&d, d.start));
        assert!(close(room(&d, d.start + Point::new(0.3 * l, 0.0)), 0.25 * l), "{seed}");
        assert!(d.goal.x < d.start.x - 3.0 * l);
        // U-turn: a closed corridor a lane wide; the goal is behind the start, turned round.
        let u = g(MapKind::UTurn);
        assert!(close(u.bounds.max.y, 1.3 * l) && close(room(&u, u.start), 0.5 * l), "{seed}");
        assert_eq!((u.start_heading, u.goal_heading), (Some(0.0), Some(PI)));
        assert!(u.goal.x < u.start.x - 1.2 * l + 1e-9 && u.goal.y == u.start.y);
        // Facing a wall 0.45 l ahead: closer than any suite robot's turning radius.
        let f = g(MapKind::FacingWall);
        assert_eq!(f.start_heading, Some(FRAC_PI_2));
        assert!(close(room(&f, f.start), 0.45 * l), "{seed}: {}", room(&f, f.start));
        assert!((f.goal.x - f.start.x).abs() >= 1.5 * l);
        // Parallel parking: the goal is in the parking lane, heading the way the start does.
        let p = g(MapKind::ParallelParking);
        assert_eq!((p.start_heading, p.goal_heading), (Some(0.0), Some(0.0)));
        assert!(close(p.start.y - p.goal.y, 0.65 * l));
        assert!(room(&p, p.goal) < 0.2 * l, "{seed}: {}", room(&p, p.goal));
        // Perpendicular parking: the goal faces out of its stall, both neighbours taken.
        let s = g(MapKind::PerpendicularParking);
        assert_eq!(s.goal_heading, Some(FRAC_PI_2));
        for side in [-1.0, 1.0] {
            let beside = s.goal + Point::new(side * 0.42 * l, 0.0);
            assert_eq!(room(&s, beside), 0.0, "{seed}: the stall beside the goal is empty");
        }
    }
}

#[test]
fn bad_settings_name_their_flag() {
    let err = |s: MapSpec| match generate(&s) {
        Err(Error::InvalidConfig { field, reason }) => format!("{field}: {reason}"),
        other => panic!("{other:?}"),
    };
    let racks = spec(MapKind::Racks, 1);
    assert_eq!(err(MapSpec { lane: Some(0.0), ..racks.clone() }), "--lane: 0 m is out of range: allowed 0.1 to 1000 m");
    assert!(err(MapSpec { lane: Some(Real::NAN), ..racks.clone() }).starts_with("--lane: NaN m"));
    assert!(err(MapSpec { lane: Some(1e4), ..racks.clone() }).starts_with("--lane: 10000 m"));
    assert_eq!(
        err(MapSpec { obstacles: Some(5), ..racks }),
        "--obstacles: applies to --kind polygons and clutter, not to racks"
    );
    let clutter = spec(MapKind::Clutter, 1);
    assert_eq!(
        err(MapSpec { obstacles: Some(0), ..clutter.clone() }),
        "--obstacles: must be 1 to 10000 for --kind clutter, got 0"
    );
    assert!(err(MapSpec { obstacles: Some(MAX_CLUTTER + 1), ..clutter }).contains("got 10001"));
    let polygons = spec(MapKind::Polygons, 1);
    assert!(err(MapSpec { lane: Some(2.0), ..polygons.clone() })
        .starts_with("--lane: applies to the heading-constrained kinds"));
    assert!(err(MapSpec { free_goal_heading: true, ..polygons.clone() }).starts_with("--free-goal-heading"));
    assert!(err(MapSpec { obstacles: Some(MAX_OBSTACLES + 1), ..polygons }).contains("must be 1 to 100000"));
    assert_eq!(
        MapKind::from_name("maze").unwrap_err().to_string(),
        "invalid configuration: --kind: unknown kind 'maze': expected one of polygons, parking, racks, clutter, blocks, corridor, track, dead-end, parallel-parking, perpendicular-parking, u-turn, facing-wall"
    );
    for k in MapKind::ALL {
        assert_eq!(MapKind::from_name(k.name()).unwrap(), k);
    }
}

#[test]
fn density_is_constant_and_small_maps_have_room() {
    let area = |n: usize| {
        let (b, _, _, o) = generate_polygon_map(n, 1);
        let fill = o.iter().map(ObstacleShape::area).sum::<Real>();
        fill / ((b.max.x - b.min.x) * (b.max.y - b.min.y))
    };
    let (f100, f1000) = (area(100), area(1000));
    assert!(f100 > 0.05 && f100 < 0.25 && (f100 - f1000).abs() < 0.03, "{f100} {f1000}");
    let (b, s, g, o) = generate_polygon_map(0, 1);
    assert!(o.is_empty() && b.max.x == MIN_SIDE && b.contains(s, 0.0) && b.contains(g, 0.0));
}
