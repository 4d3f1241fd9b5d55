//! The exact shortest path (`slimepath::bound`) on the shipped maps, through the public API:
//! the paper scenarios' lengths, paths on the polygon maps checked independently with parry's
//! own queries, no path where there is none, and monotonicity in the robot radius.
//!
//! `cargo test --release --test bound -- --nocapture` prints the lengths; the timings are
//! benchmarks, `cargo bench --bench search -- bound/`.

mod common;

use common::load_map as load;
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::query;
use parry2d_f64::shape::Segment;
use slimepath::bound::{shortest_path, PathPiece, ShortestPath};
use slimepath::geometry::{Pose, Real, Vector};
use slimepath::io::map::Map;
use slimepath::robot::Footprint;
use slimepath::world::{ObstacleShape, World};

const MAPS: &[&str] = &[
    "paper-scenario-1.ron",
    "paper-scenario-2.ron",
    "u-trap.ron",
    "warehouse.ron",
    "mine-drift.ron",
    "clutter-100.ron",
    "walled-off.ron",
];

fn solve(map: &Map, r: Real) -> Option<ShortestPath> {
    let path = shortest_path(&map.world, map.start, map.goal, r);
    match &path {
        Some(p) => println!("{:<22} r = {r:.1}: length {:.4} m, {} pieces", map.name, p.length, p.pieces.len()),
        None => println!("{:<22} r = {r:.1}: no path", map.name),
    }
    path
}

/// An independent check of the waypoint polyline with parry's queries through the world's BVH:
/// inside the bounds shrunk by `r`, and at every waypoint and along every segment clear of the
/// obstacles for a disc of radius `r - 1e-6` (a point robot may touch, but penetrate by no more
/// than 1e-6 m).
fn assert_clear(map: &Map, path: &ShortestPath, r: Real) {
    let slack = 1e-6;
    let w = &map.world;
    let b = w.bounds();
    for q in &path.waypoints {
        assert!(
            q.x >= b.min.x + r - slack
                && q.y >= b.min.y + r - slack
                && q.x <= b.max.x - r + slack
                && q.y <= b.max.y - r + slack,
            "{}: waypoint {q:?} outside the bounds",
            map.name
        );
        let pose = Pose::new(*q, 0.0);
        if r > 0.0 {
            let disc = Footprint::disc(r - slack).unwrap();
            let c = w.clearance(&disc, &pose, 1.0);
            assert!(c.distance > 0.0, "{}: disc at {q:?} hits obstacle {:?}", map.name, c.obstacle);
        } else {
            let (depth, which) = w.penetration(&Footprint::point(), &pose);
            assert!(depth <= slack, "{}: {q:?} is {depth} m inside obstacle {which:?}", map.name);
        }
    }
    for pair in path.waypoints.windows(2) {
        let (a, c) = (pair[0], pair[1]);
        let seg = Segment::new(a, c);
        let aabb = Aabb::new(a.min(c), a.max(c)).loosened(r + 0.1);
        w.for_each_candidate(&aabb, |part| {
            if r > 0.0 {
                let d = query::distance(&Pose::IDENTITY, &seg, &part.pose, part.shape.as_ref()).unwrap().distance;
                assert!(d >= r - slack, "{}: segment {a:?}-{c:?} is {d} m from obstacle {}", map.name, part.obstacle);
            } else if let Some(contact) =
                query::contact(&Pose::IDENTITY, &seg, &part.pose, part.shape.as_ref(), 0.0).unwrap()
            {
                assert!(
                    contact.dist >= -slack,
                    "{}: segment {a:?}-{c:?} enters obstacle {} by {} m",
                    map.name,
                    part.obstacle,
                    -contact.dist
                );
            }
        });
    }
}

/// The pieces join up from start to goal and add up to the length.
fn assert_consistent(map: &Map, path: &ShortestPath) {
    let mut at = map.start;
    for piece in &path.pieces {
        assert!((piece.start() - at).length() < 1e-9, "{}: gap before {piece:?}", map.name);
        at = piece.end();
    }
    assert!((at - map.goal).length() < 1e-9);
    let total: Real = path.pieces.iter().map(PathPiece::length).sum();
    assert!((total - path.length).abs() < 1e-9);
    assert!(path.length >= (map.goal - map.start).length() - 1e-9);
}

#[test]
fn paper_scenario_1() {
    let map = load("paper-scenario-1.ron");
    let path = solve(&map, 0.0).expect("scenario 1 has a path");
    assert!((path.length - 30.97).abs() <= 0.01, "{}", path.length);
    assert_consistent(&map, &path);
    assert_clear(&map, &path, 0.0);
}

#[test]
fn paper_scenario_2() {
    let map = load("paper-scenario-2.ron");
    let path = solve(&map, 0.0).expect("scenario 2 has a path");
    assert!((path.length - 29.70).abs() <= 0.01, "{}", path.length);
    assert_consistent(&map, &path);
    assert_clear(&map, &path, 0.0);
}

#[test]
fn polygon_maps_point_and_disc() {
    for name in ["u-trap.ron", "warehouse.ron", "mine-drift.ron", "clutter-100.ron"] {
        let map = load(name);
        for r in [0.0, 0.3] {
            let path = solve(&map, r).unwrap_or_else(|| panic!("{name}: no path for r = {r}"));
            assert_consistent(&map, &path);
            assert_clear(&map, &path, r);
        }
    }
}

#[test]
fn walled_off_has_no_path() {
    let map = load("walled-off.ron");
    for r in [0.0, 0.3] {
        assert!(solve(&map, r).is_none());
    }
}

#[test]
fn longer_for_a_bigger_disc() {
    for name in MAPS {
        let map = load(name);
        let lengths: Vec<Option<Real>> = [0.0, 0.1, 0.3].iter().map(|&r| solve(&map, r).map(|p| p.length)).collect();
        for pair in lengths.windows(2) {
            if let [Some(a), Some(b)] = pair {
                assert!(*b >= a - 1e-9, "{name}: {b} < {a}");
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Cross-checks against brute force.

/// Dijkstra on a dense graph given by its edge lengths (`INFINITY` for no edge), 0 → 1.
fn dense_dijkstra(w: &[Vec<Real>]) -> Option<Real> {
    let n = w.len();
    let mut dist = vec![Real::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    loop {
        let u = (0..n).filter(|&i| !done[i] && dist[i].is_finite()).min_by(|&a, &b| dist[a].total_cmp(&dist[b]))?;
        if u == 1 {
            return Some(dist[1]);
        }
        done[u] = true;
        for v in 0..n {
            if !done[v] && dist[u] + w[u][v] < dist[v] {
                dist[v] = dist[u] + w[u][v];
            }
        }
    }
}

/// The shortest path among circles through a visibility graph on `samples` points per circle,
/// the vertices of the polygon circumscribing it (so every segment between them is feasible):
/// an upper bound that tends to the exact length.
fn sampled_circles(map: &Map, r: Real, samples: usize) -> Option<Real> {
    let b = map.world.bounds();
    let (lo, hi) = (b.min + Vector::splat(r), b.max - Vector::splat(r));
    let circles: Vec<(Vector, Real)> = map
        .world
        .obstacles()
        .iter()
        .map(|o| match o.shape {
            ObstacleShape::Circle { center, radius } => (Vector::new(center[0], center[1]), radius + r),
            _ => panic!("circles only"),
        })
        .collect();
    let step = std::f64::consts::TAU / samples as Real;
    let mut nodes = vec![map.start, map.goal];
    for &(c, rho) in &circles {
        for k in 0..samples {
            let q = c + rho / (step / 2.0).cos() * Vector::from_angle(k as Real * step);
            let inside = q.x >= lo.x && q.y >= lo.y && q.x <= hi.x && q.y <= hi.y;
            if inside && circles.iter().all(|&(c2, rho2)| (q - c2).length() >= rho2) {
                nodes.push(q);
            }
        }
    }
    let free = |a: Vector, e: Vector| {
        circles.iter().all(|&(c, rho)| {
            let ab = e - a;
            let t = ((c - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
            (a + ab * t - c).length() >= rho - 1e-12
        })
    };
    let n = nodes.len();
    let mut w = vec![vec![Real::INFINITY; n]; n];
    for i in 0..n {
        for j in i + 1..n {
            if free(nodes[i], nodes[j]) {
                let d = (nodes[j] - nodes[i]).length();
                (w[i][j], w[j][i]) = (d, d);
            }
        }
    }
    dense_dijkstra(&w)
}

#[test]
fn circle_maps_match_a_sampled_visibility_graph() {
    let s1 = load("paper-scenario-1.ron");
    let s2 = load("paper-scenario-2.ron");
    // The paper maps as they are, and with start and goal moved in from the corners so that a
    // disc fits.
    let moved = |m: &Map| Map {
        name: format!("{} (moved in)", m.name),
        path: m.path.clone(),
        world: World::new(m.world.bounds(), m.world.obstacles().iter().map(|o| o.shape.clone()).collect()).unwrap(),
        start: Vector::new(-9.5, 9.5),
        goal: Vector::new(9.5, -9.5),
        start_heading: None,
        goal_heading: None,
    };
    let cases = [(&s1, 0.0), (&s2, 0.0), (&moved(&s1), 0.0), (&moved(&s1), 0.2), (&moved(&s2), 0.4)];
    for (map, r) in cases {
        let exact = solve(map, r).expect("a path").length;
        let sampled = sampled_circles(map, r, 120).expect("a sampled path");
        println!("{:<32} r = {r}: exact {exact:.5}, sampled {sampled:.5}", map.name);
        assert!(exact <= sampled + 1e-9, "{}: exact {exact} > sampled {sampled}", map.name);
        assert!(sampled - exact < 0.01, "{}: exact {exact}, sampled {sampled}", map.name);
    }
}

#[test]
fn point_robot_matches_a_full_visibility_graph() {
    // Among polygons, the point robot's shortest path bends only at vertices: a visibility
    // graph over every vertex, tested with parry's contact query, finds the same length.
    for name in ["clutter-100.ron", "u-trap.ron", "warehouse.ron", "mine-drift.ron"] {
        let map = load(name);
        let b = map.world.bounds();
        let mut nodes = vec![map.start, map.goal];
        for o in map.world.obstacles() {
            match &o.shape {
                ObstacleShape::Polygon { vertices } => nodes.extend(vertices.iter().map(|v| Vector::new(v[0], v[1]))),
                ObstacleShape::Rectangle { center, size, angle } => {
                    let rot = Vector::from_angle(*angle);
                    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                        let local = Vector::new(x * size[0] / 2.0, y * size[1] / 2.0);
                        nodes.push(Vector::new(center[0], center[1]) + rot.rotate(local));
                    }
                }
                ObstacleShape::Circle { .. } => panic!("polygons only"),
            }
        }
        nodes.retain(|q| b.contains(*q, 1e-12));
        let free = |a: Vector, e: Vector| {
            let seg = Segment::new(a, e);
            let mut ok = true;
            map.world.for_each_candidate(&Aabb::new(a.min(e), a.max(e)), |part| {
                if ok {
                    if let Some(c) =
                        query::contact(&Pose::IDENTITY, &seg, &part.pose, part.shape.as_ref(), 0.0).unwrap()
                    {
                        ok = c.dist >= -1e-9;
                    }
                }
            });
            // Contact tests on convex parts accept a segment along the seam between two parts
            // of a concave polygon: reject one with obstacle on both sides somewhere.
            let normal = (e - a).perp().normalize() * 1e-7;
            let point = Footprint::point();
            let inside = |q: Vector| map.world.intersects(&point, &Pose::new(q, 0.0));
            ok && (1..16).all(|k| {
                let q = a + (e - a) * (k as Real / 16.0);
                !(inside(q + normal) && inside(q - normal))
            })
        };
        let n = nodes.len();
        let mut w = vec![vec![Real::INFINITY; n]; n];
        for i in 0..n {
            for j in i + 1..n {
                if (nodes[j] - nodes[i]).length() > 1e-12 && free(nodes[i], nodes[j]) {
                    let d = (nodes[j] - nodes[i]).length();
                    (w[i][j], w[j][i]) = (d, d);
                }
            }
        }
        let brute = dense_dijkstra(&w).expect("a path");
        let exact = solve(&map, 0.0).expect("a path").length;
        println!("{:<22} visibility graph {brute:.6}, bound {exact:.6}", map.name);
        assert!((brute - exact).abs() < 1e-7, "{name}: visibility graph {brute}, bound {exact}");
    }
}

#[test]
fn disc_robot_among_polygons_matches_a_sampled_visibility_graph() {
    // For a disc, sample the circle of radius r about every polygon vertex (circumscribed, every
    // 3°), keep the samples clear of the grown obstacles, and join them by segments that parry
    // finds at least r from every part: an upper bound that tends to the exact length.
    let r = 0.3;
    let step = 3f64.to_radians();
    for name in ["u-trap.ron", "warehouse.ron", "mine-drift.ron"] {
        let map = load(name);
        let b = map.world.bounds();
        let (lo, hi) = (b.min + Vector::splat(r), b.max - Vector::splat(r));
        let inside =
            |q: Vector| q.x >= lo.x - 1e-12 && q.y >= lo.y - 1e-12 && q.x <= hi.x + 1e-12 && q.y <= hi.y + 1e-12;
        let disc = Footprint::disc(r * (1.0 - 1e-9)).unwrap();
        let mut nodes = vec![map.start, map.goal];
        for part in map.world.parts() {
            let corners: Vec<Vector> = if let Some(p) = part.shape.as_convex_polygon() {
                p.points().iter().map(|q| part.pose.transform_point(*q)).collect()
            } else {
                let h = part.shape.as_cuboid().expect("polygon maps").half_extents;
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .iter()
                    .map(|&(x, y)| part.pose.transform_point(Vector::new(x * h.x, y * h.y)))
                    .collect()
            };
            for v in corners {
                for k in 0..(std::f64::consts::TAU / step).round() as usize {
                    let q = v + r / (step / 2.0).cos() * Vector::from_angle(k as Real * step);
                    if inside(q) && !map.world.intersects(&disc, &Pose::new(q, 0.0)) {
                        nodes.push(q);
                    }
                }
            }
        }
        let free = |a: Vector, e: Vector| {
            if !inside(a) || !inside(e) {
                return false;
            }
            let seg = Segment::new(a, e);
            let mut ok = true;
            map.world.for_each_candidate(&Aabb::new(a.min(e), a.max(e)).loosened(r), |part| {
                if ok {
                    let d = query::distance(&Pose::IDENTITY, &seg, &part.pose, part.shape.as_ref()).unwrap().distance;
                    ok = d >= r - 1e-7;
                }
            });
            ok
        };
        let n = nodes.len();
        let mut w = vec![vec![Real::INFINITY; n]; n];
        for i in 0..n {
            for j in i + 1..n {
                if free(nodes[i], nodes[j]) {
                    let d = (nodes[j] - nodes[i]).length();
                    (w[i][j], w[j][i]) = (d, d);
                }
            }
        }
        let sampled = dense_dijkstra(&w).expect("a sampled path");
        let exact = solve(&map, r).expect("a path").length;
        println!("{:<22} r = {r}: exact {exact:.5}, sampled {sampled:.5} ({n} nodes)", map.name);
        assert!(exact <= sampled + 1e-6, "{name}: exact {exact} > sampled {sampled}");
        assert!(sampled - exact < 0.01, "{name}: exact {exact}, sampled {sampled}");
    }
}

#[test]
fn a_corridor_seed_path_crosses_the_10000_polygon_map() {
    // Too many tangent circles for the exact search (it gives up), but `seed_path` searches a
    // corridor along the start–goal line and must return a path that is really clear.
    let (bounds, start, goal, shapes) = slimepath::world::generate::generate_polygon_map(10_000, 1);
    let world = World::new(bounds, shapes).unwrap();
    let map = Map {
        name: "generated-10000".into(),
        path: Default::default(),
        world,
        start,
        goal,
        start_heading: None,
        goal_heading: None,
    };
    let r = 0.2;
    assert!(shortest_path(&map.world, start, goal, r).is_none(), "the exact search should give up here");
    let (path, kind) = slimepath::bound::seed_path(&map.world, start, goal, r).expect("a corridor path");
    assert_eq!(kind, slimepath::bound::PathKind::Corridor);
    println!("corridor path: {:.3} m, {} pieces", path.length, path.pieces.len());
    assert!(path.length >= (goal - start).length());
    assert_consistent(&map, &path);
    assert_clear(&map, &path, r);
}

#[test]
fn seed_path_is_the_exact_path_where_the_exact_search_fits() {
    for name in MAPS {
        let map = load(name);
        let exact = shortest_path(&map.world, map.start, map.goal, 0.0);
        let seed = slimepath::bound::seed_path(&map.world, map.start, map.goal, 0.0);
        assert_eq!(exact.map(|p| (p, slimepath::bound::PathKind::Exact)), seed, "{name}");
    }
}
