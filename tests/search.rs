//! The Hybrid-A* search: routes that respect the curvature limit and the fixed end poses, whose
//! swept footprint a dense independent oracle finds clear, and honest answers when no route
//! exists.

mod common;

use common::{load_map, load_robot};
use slimepath::geometry::{Pose, Vector};
use slimepath::robot::{Footprint, FootprintShape};
use slimepath::search::{hybrid_astar, ArcPath, Pose2, SearchConfig, SearchStop};
use slimepath::world::{Bounds, ObstacleShape, World};
use std::f64::consts::{FRAC_PI_2, PI};

fn car() -> Footprint {
    Footprint::from_pieces(vec![FootprintShape::Rectangle { center: [0.5, 0.0], size: [1.6, 0.8], yaw: 0.0 }]).unwrap()
}

fn gap_world() -> World {
    let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(20.0, 20.0) };
    World::new(bounds, vec![ObstacleShape::Rectangle { center: [10.0, 8.5], size: [0.5, 17.0], angle: 0.0 }]).unwrap()
}

/// Independent oracle: the footprint at poses 1 mm apart, by parry's intersection test, and
/// inside the bounds.
fn dense_clear(world: &World, fp: &Footprint, path: &ArcPath) -> bool {
    path.sample(1e-3).iter().all(|p| {
        let pose = Pose::new(Vector::new(p.x, p.y), p.theta);
        let aabb = World::footprint_aabb(fp, &pose);
        !world.intersects(fp, &pose) && world.bounds().inner_margin(&aabb) >= -1e-9
    })
}

fn close(a: Pose2, b: Pose2) -> bool {
    let dth = (a.theta - b.theta).rem_euclid(2.0 * PI);
    (a.x - b.x).abs() < 1e-9 && (a.y - b.y).abs() < 1e-9 && (dth < 1e-9 || 2.0 * PI - dth < 1e-9)
}

#[test]
fn an_open_map_gives_the_exact_dubins_path() {
    let bounds = Bounds { min: Vector::new(-20.0, -20.0), max: Vector::new(20.0, 20.0) };
    let world = World::new(bounds, vec![]).unwrap();
    let (start, goal) = (Pose2::new(0.0, 0.0, 0.0), Pose2::new(0.0, 0.0, PI));
    // From the origin heading east back to the origin heading west: a loop of radius 2 m,
    // the Dubins LRL/RLR or LSL optimum; for a U-turn onto the same point it is 2πR·(7/6)+...;
    // compare with the crate's own length rather than a formula.
    let goal = Pose2 { x: 0.0, y: 4.0, ..goal };
    let out = hybrid_astar(&world, &car(), 0.5, start, Some(goal.theta), goal, &SearchConfig::default());
    let path = out.path.expect("open map");
    // A half circle of radius 2 m is the shortest way to turn back onto y = 4.
    assert!((path.length() - 2.0 * PI).abs() < 1e-9, "{}", path.length());
    assert!(close(path.end(), goal), "{:?}", path.end());
    assert_eq!(out.expansions, 1, "the first analytic expansion succeeds");
}

#[test]
fn a_route_through_a_gap_is_clear_bounded_in_curvature_and_ends_on_the_goal_pose() {
    let world = gap_world();
    let (start, goal) = (Pose2::new(3.0, 3.0, 0.0), Pose2::new(17.0, 3.0, -FRAC_PI_2));
    let kappa = 1.0 / 1.5;
    let out = hybrid_astar(&world, &car(), kappa, start, Some(goal.theta), goal, &SearchConfig::default());
    assert_eq!(out.stop, SearchStop::Found);
    let path = out.path.unwrap();
    assert!(path.max_curvature() <= kappa * (1.0 + 1e-12));
    assert!(close(path.start, start));
    assert!(close(path.end(), goal), "{:?}", path.end());
    assert!(dense_clear(&world, &car(), &path));
    // It must climb above the wall (top at y = 17) and come back down: at least 2·14 m.
    assert!(path.length() > 2.0 * 14.0, "{}", path.length());
    assert!(path.length() < 60.0, "{}", path.length());
}

#[test]
fn the_search_is_deterministic() {
    let world = gap_world();
    let (start, goal) = (Pose2::new(3.0, 3.0, 0.0), Pose2::new(17.0, 3.0, -FRAC_PI_2));
    let a = hybrid_astar(&world, &car(), 0.5, start, Some(goal.theta), goal, &SearchConfig::default());
    let b = hybrid_astar(&world, &car(), 0.5, start, Some(goal.theta), goal, &SearchConfig::default());
    assert_eq!(a.path, b.path);
    assert_eq!(a.expansions, b.expansions);
}

#[test]
fn a_walled_off_goal_is_reported_unreachable_without_a_search() {
    let map = load_map("walled-off.ron");
    let start = Pose2::new(map.start.x, map.start.y, 0.0);
    let goal = Pose2::new(map.goal.x, map.goal.y, 0.0);
    let out = hybrid_astar(&map.world, &Footprint::point(), 1.0, start, None, goal, &SearchConfig::default());
    assert!(out.path.is_none());
    assert_eq!(out.stop, SearchStop::GoalUnreachable);
    assert_eq!(out.expansions, 0);
}

#[test]
fn a_start_in_collision_is_refused() {
    let world = gap_world();
    let out = hybrid_astar(
        &world,
        &car(),
        0.5,
        Pose2::new(10.0, 3.0, 0.0),
        None,
        Pose2::new(17.0, 3.0, 0.0),
        &SearchConfig::default(),
    );
    assert_eq!(out.stop, SearchStop::StartBlocked);
}

/// The warehouse problems of the global-search issue, for the Ackermann car: entering the goal
/// aisle heading east, and heading west (around the row ends). OMPL's BIT* on Dubins curves
/// found 28.1 m and 40.7 m. (The search's time is `cargo bench --bench search`,
/// `search/warehouse-car/{east,west}`.)
#[test]
fn the_car_finds_both_warehouse_routes() {
    let map = load_map("warehouse.ron");
    let robot = load_robot("ackermann-car.urdf");
    let kappa = robot.max_curvature.unwrap();
    let start = Pose2::new(2.0, 1.0, 0.0);
    for (heading, at_most) in [(0.0, 28.1 * 1.15), (PI, 40.7 * 1.15)] {
        let goal = Pose2::new(20.0, 13.8, heading);
        let out =
            hybrid_astar(&map.world, &robot.footprint, kappa, start, Some(heading), goal, &SearchConfig::default());
        let path = out.path.unwrap_or_else(|| panic!("heading {heading}: {:?}", out.stop));
        assert!(close(path.end(), goal));
        assert!(dense_clear(&map.world, &robot.footprint, &path), "heading {heading}");
        assert!(path.length() <= at_most, "heading {heading}: {} m", path.length());
        eprintln!("warehouse heading {heading}: {:.2} m, {} expansions", path.length(), out.expansions);
    }
}
