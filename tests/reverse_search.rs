//! The search with reversing and turning on the spot (issue 12): a car facing the end of a dead
//! end backs out with a cusp, a differential drive turns on the spot, every pose of the route
//! is clear by a dense independent oracle, and with both capabilities off the search is the
//! forward-only one.

use slimepath::geometry::{Pose, Vector};
use slimepath::robot::{Footprint, FootprintShape};
use slimepath::search::{hybrid_astar, Gear, Motion, Pose2, Route, RouteSegment, SearchConfig, SearchStop};
use slimepath::world::{Bounds, ObstacleShape, World};
use std::f64::consts::PI;

/// 1.6 × 0.8 m, `base_link` 0.3 m ahead of the rear bumper.
fn car() -> Footprint {
    Footprint::from_pieces(vec![FootprintShape::Rectangle { center: [0.5, 0.0], size: [1.6, 0.8], yaw: 0.0 }]).unwrap()
}

/// A dead end: a 3 m wide corridor from x = 10 to its closed end at x = 20, in a 30 × 12 m map.
/// A car with a 1.5 m turning radius cannot turn round in it (that takes about 2R + its width).
fn dead_end() -> World {
    let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(30.0, 12.0) };
    let walls = vec![
        ObstacleShape::Rectangle { center: [15.5, 3.0], size: [11.0, 1.0], angle: 0.0 },
        ObstacleShape::Rectangle { center: [15.5, 7.0], size: [11.0, 1.0], angle: 0.0 },
        ObstacleShape::Rectangle { center: [20.5, 5.0], size: [1.0, 5.0], angle: 0.0 },
    ];
    World::new(bounds, walls).unwrap()
}

/// Independent oracle: the footprint at body poses 1 mm (or 1 mrad) apart, by parry's
/// intersection test, and inside the bounds.
fn dense_clear(world: &World, fp: &Footprint, route: &Route) -> bool {
    route.sample(1e-3, 1e-3).iter().all(|p| {
        let pose = Pose::new(Vector::new(p.x, p.y), p.theta);
        let aabb = World::footprint_aabb(fp, &pose);
        !world.intersects(fp, &pose) && world.bounds().inner_margin(&aabb) >= -1e-9
    })
}

fn same_pose(a: Pose2, b: Pose2) -> bool {
    let turn = a.theta - b.theta;
    (a.x - b.x).abs() < 1e-9 && (a.y - b.y).abs() < 1e-9 && turn.sin().abs() < 1e-9 && turn.cos() > 0.0
}

#[test]
fn a_car_facing_the_end_of_a_dead_end_backs_out_with_a_cusp() {
    let world = dead_end();
    let kappa = 1.0 / 1.5;
    let (start, goal) = (Pose2::new(17.0, 5.0, 0.0), Pose2::new(4.0, 5.0, PI));
    let forward = hybrid_astar(&world, &car(), kappa, start, Some(goal.theta), goal, &SearchConfig::default());
    assert!(forward.path.is_none(), "forward only, there is no way out: {:?}", forward.stop);
    let config = SearchConfig::default().with_reverse(true);
    let out = hybrid_astar(&world, &car(), kappa, start, Some(goal.theta), goal, &config);
    assert_eq!(out.stop, SearchStop::Found);
    let route = out.route.expect("a route that reverses");
    assert!(out.path.is_none(), "the route reverses, so it is no forward path");
    assert!(route.cusps() >= 1, "{route:?}");
    assert!(route.reverse_length() > 3.0, "it has to back out of the corridor: {route:?}");
    assert!(same_pose(route.start, start) && same_pose(route.end(), goal), "{:?}", route.end());
    for m in &route.motions {
        if let Motion::Drive { arc, .. } = m {
            assert!(arc.kappa.abs() <= kappa * (1.0 + 1e-12));
        }
    }
    assert!(dense_clear(&world, &car(), &route));
    // Segments alternate gear and join at the cusps.
    let segments = route.segments();
    for w in segments.windows(2) {
        assert!(same_pose(w[0].end_body_pose(), w[1].start_body_pose()));
        if let (RouteSegment::Drive { gear: a, .. }, RouteSegment::Drive { gear: b, .. }) = (&w[0], &w[1]) {
            assert_ne!(a, b);
        }
    }
    assert!(matches!(segments[0], RouteSegment::Drive { gear: Gear::Reverse, .. }), "{segments:?}");
}

#[test]
fn a_differential_drive_turns_on_the_spot_at_a_dead_end() {
    let world = dead_end();
    let robot =
        Footprint::from_pieces(vec![FootprintShape::Rectangle { center: [0.0, 0.0], size: [0.6, 0.4], yaw: 0.0 }])
            .unwrap();
    // With a 1 m turning radius a U-turn would fit across the corridor, but not in the 0.2 m
    // left between the robot's front and the end wall: it must turn on the spot (or reverse,
    // which it may not).
    let kappa = 1.0;
    let (start, goal) = (Pose2::new(19.5, 5.0, 0.0), Pose2::new(4.0, 5.0, PI));
    let config = SearchConfig::default().with_rotate_in_place(true);
    let out = hybrid_astar(&world, &robot, kappa, start, Some(goal.theta), goal, &config);
    assert_eq!(out.stop, SearchStop::Found, "{:?}", out.stop);
    let route = out.route.unwrap();
    assert!(route.spin_angle() > 0.5, "{route:?}");
    assert_eq!(route.reverse_length(), 0.0);
    assert!(same_pose(route.end(), goal));
    assert!(dense_clear(&world, &robot, &route));
}

#[test]
fn with_both_capabilities_off_the_route_is_the_forward_path() {
    let world = dead_end();
    let (start, goal) = (Pose2::new(3.0, 2.0, 0.0), Pose2::new(26.0, 10.0, PI / 2.0));
    let out = hybrid_astar(&world, &car(), 0.5, start, Some(goal.theta), goal, &SearchConfig::default());
    let (path, route) = (out.path.unwrap(), out.route.unwrap());
    assert_eq!(route.as_forward().unwrap(), path);
    assert_eq!(route.cusps(), 0);
}

#[test]
fn reversing_is_used_only_when_it_pays() {
    // In the open the forward route is short; the reverse penalty keeps the search on it.
    let world = World::new(Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(40.0, 40.0) }, vec![]).unwrap();
    let (start, goal) = (Pose2::new(5.0, 20.0, 0.0), Pose2::new(30.0, 22.0, 0.0));
    let config = SearchConfig::default().with_reverse(true);
    let out = hybrid_astar(&world, &car(), 0.5, start, Some(goal.theta), goal, &config);
    let route = out.route.unwrap();
    assert_eq!(route.cusps(), 0, "{route:?}");
    assert_eq!(route.reverse_length(), 0.0);
}

#[test]
fn shortcutting_a_route_keeps_its_ends_shortens_it_and_stays_clear() {
    // The car in the dead end: with `shortcut` the route still runs
    // from the start pose to the goal pose, is clear by the dense oracle, stays within κ_max,
    // and is no longer than the lattice route (the penalties here charge nothing beyond
    // length, so cost and length agree).
    let world = dead_end();
    let kappa = 1.0 / 1.5;
    let (start, goal) = (Pose2::new(17.0, 5.0, 0.0), Pose2::new(4.0, 5.0, PI));
    let plain = SearchConfig::default().with_reverse(true).with_reverse_penalty(1.0).with_cusp_penalty(0.0);
    let lattice = hybrid_astar(&world, &car(), kappa, start, Some(goal.theta), goal, &plain).route.unwrap();
    let config = plain.with_shortcut(true);
    let short = hybrid_astar(&world, &car(), kappa, start, Some(goal.theta), goal, &config).route.unwrap();
    assert!(same_pose(short.start, start) && same_pose(short.end(), goal), "{:?}", short.end());
    assert!(dense_clear(&world, &car(), &short), "{short:?}");
    assert!(short.length() <= lattice.length() + 1e-9, "{} vs {}", short.length(), lattice.length());
    for m in &short.motions {
        if let Motion::Drive { arc, .. } = m {
            assert!(arc.kappa.abs() <= kappa + 1e-12, "{m:?}");
        }
    }
}
