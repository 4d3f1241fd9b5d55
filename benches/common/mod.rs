//! Shared loaders for the benches: committed maps and robots, located from the crate root, and
//! the generated polygon worlds.
#![allow(dead_code)]

use slimepath::cost::Endpoints;
use slimepath::geometry::{Point, Real};
use slimepath::io::map::{load_map, Map};
use slimepath::io::urdf::load_robot;
use slimepath::robot::Robot;
use slimepath::world::generate::generate_polygon_map;
use slimepath::world::World;
use std::path::{Path, PathBuf};

/// Seed of the generated maps.
pub const MAP_SEED: u64 = 1;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// `maps/NAME`.
pub fn map(name: &str) -> Map {
    let path = root().join("maps").join(name);
    load_map(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `robots/NAME`.
pub fn robot(name: &str) -> Robot {
    let path = root().join("robots").join(name);
    load_robot(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The generated map of `n` polygons (seed [`MAP_SEED`]) and its start–goal endpoints.
pub fn generated(n: usize) -> (World, Endpoints) {
    let (bounds, start, goal, shapes) = generate_polygon_map(n, MAP_SEED);
    let world = World::new(bounds, shapes).expect("generated maps are valid");
    (world, Endpoints { start, goal, headings: Default::default() })
}

/// `m` nodes evenly spaced on the straight segment start → goal, interleaved (x1, y1, …).
pub fn nodes_on_line(start: Point, goal: Point, m: usize) -> Vec<Real> {
    (1..=m)
        .flat_map(|k| {
            let p = start + (goal - start) * (k as Real / (m + 1) as Real);
            [p.x, p.y]
        })
        .collect()
}
