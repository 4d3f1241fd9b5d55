//! Large concave polygons (issue 23, item 4): a comb and a random star of 10,000 and 100,000
//! vertices decompose into convex parts that are exactly the polygon, and a map holding one
//! plans and certifies. How long they take is measured by `benches/concave.rs`, not here.

mod common;

use common::{bin, code, robot_path, stderr, tmpdir};
use parry2d_f64::shape::SharedShape;
use rand::{RngExt, SeedableRng};
use serde_json::Value;
use slimepath::geometry::decompose::MAX_PIECE_VERTICES;
use slimepath::geometry::{Point, Pose, Real};
use slimepath::io::map::to_ron_string;
use slimepath::world::generate::{comb, random_star};
use slimepath::world::{Bounds, ObstacleShape, World};

/// Even-odd ray casting on the polygon as given, independent of the decomposition.
fn even_odd(v: &[[Real; 2]], p: [Real; 2]) -> bool {
    let mut inside = false;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            inside = !inside;
        }
    }
    inside
}

/// The world's parts pass `verify_parts`, are small, and a point robot at 20,000 random points
/// of the polygon's box is blocked exactly where even-odd ray casting says the polygon is.
fn assert_exact(name: &str, vertices: Vec<[Real; 2]>, seed: u64) {
    let bounds = Bounds { min: Point::new(-20.0, -20.0), max: Point::new(20.0, 20.0) };
    let world = World::new(bounds, vec![ObstacleShape::Polygon { vertices: vertices.clone() }])
        .unwrap_or_else(|e| panic!("{name}: {}", e.message));
    world.verify_parts().unwrap_or_else(|e| panic!("{name}: {e}"));
    // Each merged piece has at most MAX_PIECE_VERTICES; the grid clips can add one per side.
    for p in world.parts() {
        if let Some(c) = p.shape.as_convex_polygon() {
            assert!(c.points().len() <= MAX_PIECE_VERTICES + 4, "{name}: a part of {}", c.points().len());
        }
    }
    let n = vertices.len();
    assert!(world.parts().len() * MAX_PIECE_VERTICES >= n, "{name}: {} parts", world.parts().len());
    let aabb = world.obstacles()[0].aabb;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let point: &[(Pose, SharedShape)] = &[];
    let (mut inside, mut outside) = (0, 0);
    for _ in 0..20_000 {
        let p = [rng.random_range(aabb.mins.x..aabb.maxs.x), rng.random_range(aabb.mins.y..aabb.maxs.y)];
        let truth = even_odd(&vertices, p);
        let blocked = world.intersects(point, &Pose::new(Point::new(p[0], p[1]), 0.0));
        assert_eq!(blocked, truth, "{name} at {p:?}");
        if truth {
            inside += 1;
        } else {
            outside += 1;
        }
    }
    // The probes saw both sides, many times.
    assert!(inside > 1000 && outside > 1000, "{name}: {inside} inside, {outside} outside");
}

#[test]
fn ten_thousand_vertex_comb_and_star_are_decomposed_exactly() {
    let c = comb(2_500, -16.0, 16.0, 4.0);
    assert_eq!(c.len(), 10_002);
    assert_exact("comb-10002", c, 1);
    assert_exact("star-10000", random_star([0.0, 0.0], 10_000, 10.0..15.0, 1), 2);
}

#[test]
fn hundred_thousand_vertex_comb_and_star_are_decomposed_exactly() {
    let c = comb(25_000, -16.0, 16.0, 4.0);
    assert_eq!(c.len(), 100_002);
    assert_exact("comb-100002", c, 3);
    assert_exact("star-100000", random_star([0.0, 0.0], 100_000, 10.0..15.0, 2), 4);
}

/// A 100,002-vertex comb across a 40 m map, between the start below and the goal above it:
/// `plan` finds a certified path around it and `check` certifies that path again.
#[test]
fn a_map_with_a_100000_vertex_comb_plans_and_certifies() {
    let d = tmpdir("concave");
    let map = d.join("comb.ron");
    let bounds = Bounds { min: Point::new(-20.0, -20.0), max: Point::new(20.0, 20.0) };
    let shapes = [ObstacleShape::Polygon { vertices: comb(25_000, -16.0, 16.0, 4.0) }];
    let text = to_ron_string("comb", &bounds, Point::new(0.0, -10.0), Point::new(0.0, 15.0), (None, None), &shapes);
    std::fs::write(&map, text).unwrap();
    let (out, point) = (d.join("plan.json"), robot_path("point.urdf"));
    let o =
        bin().arg("plan").arg("--map").arg(&map).arg("--robot").arg(&point).arg("--out").arg(&out).output().unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["feasible"], Value::Bool(true));
    assert_eq!(v["collision_free"], Value::Bool(true));
    // Around an end of the comb: the path reaches past x = ±16 m.
    let xs: Vec<Real> = v["samples"].as_array().unwrap().iter().map(|s| s["x"].as_f64().unwrap()).collect();
    assert!(xs.iter().any(|x| x.abs() > 16.0), "{:?}", (xs.iter().cloned().fold(0.0, Real::max)));
    let o =
        bin().arg("check").arg("--map").arg(&map).arg("--robot").arg(&point).arg("--path").arg(&out).output().unwrap();
    assert_eq!(code(&o), 0, "{}", stderr(&o));
}
