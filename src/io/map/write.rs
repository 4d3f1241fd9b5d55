//! Writing maps: RON text in the schema [`super::parse_map`] reads, exact to the bit.
//!
//! Generators (`slimepath generate`, `slimepath import-ros`) and [`crate::task::Map::to_ron_string`]
//! write through [`to_ron_string`], so every map file the tool writes loads back as the same
//! map: numbers are printed with Rust's shortest round-tripping form, the name with ron's own
//! escaping, one obstacle per line so that an error's line number points at one obstacle.
//!
//! ```
//! use slimepath::geometry::Point;
//! use slimepath::io::map::{parse_map, to_ron_string};
//! use slimepath::world::{Bounds, ObstacleShape};
//! use std::path::Path;
//!
//! let bounds = Bounds { min: Point::new(0.0, 0.0), max: Point::new(10.0, 5.0) };
//! let obstacles = [ObstacleShape::Circle { center: [5.0, 2.5], radius: 0.1 + 0.2 }];
//! let text = to_ron_string("demo", &bounds, Point::new(1.0, 1.0), Point::new(9.0, 4.0), (Some(0.0), None), &obstacles);
//! assert!(text.contains("Circle(center: (5.0, 2.5), radius: 0.30000000000000004),"));
//! // Parsing the text gives back the same values, bit for bit.
//! let map = parse_map(&text, Path::new("demo.ron"))?;
//! assert_eq!(map.world.obstacles()[0].shape, obstacles[0]);
//! assert_eq!(map.start_heading, Some(0.0));
//! # Ok::<(), slimepath::Error>(())
//! ```

use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape};
use std::fmt::Write as _;

/// Formats a number so that ron reads back exactly the same `f64`: Rust's `{:?}` is the
/// shortest representation that round-trips, always with a decimal point or exponent, and
/// spells the non-finite values `NaN`, `inf` and `-inf` as ron does.
fn num(x: Real) -> String {
    format!("{x:?}")
}

/// A point as `(x, y)`, each number exact (see [`num`]).
fn pair(p: [Real; 2]) -> String {
    format!("({}, {})", num(p[0]), num(p[1]))
}

/// Writes a map in the schema [`parse_map`] reads, one obstacle per line. Numbers are written
/// exactly, so parsing the text gives back the same values bit for bit; the text is not
/// validated (a generator's bug shows up when the file is loaded, with a location).
pub fn to_ron_string(
    name: &str,
    bounds: &Bounds,
    start: Point,
    goal: Point,
    headings: (Option<Real>, Option<Real>),
    obstacles: &[ObstacleShape],
) -> String {
    let heading = |h: Option<Real>| h.map_or_else(|| "None".to_string(), |h| format!("Some({})", num(h)));
    // ron's own string writer does RON's escaping (quotes, backslashes, control characters).
    let name = ron::to_string(name).unwrap_or_else(|_| format!("{name:?}"));
    let mut out = String::new();
    let _ = writeln!(out, "(");
    let _ = writeln!(out, "    name: {name},");
    let _ = writeln!(
        out,
        "    bounds: (min: {}, max: {}),",
        pair([bounds.min.x, bounds.min.y]),
        pair([bounds.max.x, bounds.max.y])
    );
    let _ = writeln!(out, "    start: {},", pair([start.x, start.y]));
    let _ = writeln!(out, "    goal: {},", pair([goal.x, goal.y]));
    let _ = writeln!(out, "    start_heading: {},", heading(headings.0));
    let _ = writeln!(out, "    goal_heading: {},", heading(headings.1));
    if obstacles.is_empty() {
        let _ = writeln!(out, "    obstacles: [],");
    } else {
        let _ = writeln!(out, "    obstacles: [");
        for o in obstacles {
            let _ = match o {
                ObstacleShape::Circle { center, radius } => {
                    writeln!(out, "        Circle(center: {}, radius: {}),", pair(*center), num(*radius))
                }
                ObstacleShape::Rectangle { center, size, angle } => writeln!(
                    out,
                    "        Rectangle(center: {}, size: {}, angle: {}),",
                    pair(*center),
                    pair(*size),
                    num(*angle)
                ),
                ObstacleShape::Polygon { vertices } => {
                    let v: Vec<String> = vertices.iter().map(|p| pair(*p)).collect();
                    writeln!(out, "        Polygon(vertices: [{}]),", v.join(", "))
                }
            };
        }
        let _ = writeln!(out, "    ],");
    }
    out.push_str(")\n");
    out
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;

    /// Awkward numbers (−0.0, 1e21, 0.1 + 0.2, −π) and an awkward name survive a round trip
    /// exactly, and [`crate::task::Map::to_ron_string`] writes the same text.
    #[test]
    fn the_writer_round_trips_exactly() {
        let bounds = Bounds { min: Point::new(-1e-7, -0.0), max: Point::new(1e21, 0.1 + 0.2) };
        let obstacles = vec![
            ObstacleShape::Circle { center: [1.0 / 3.0, 2.5], radius: 0.1 },
            ObstacleShape::Polygon {
                vertices: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]],
            },
            ObstacleShape::Rectangle { center: [5.0, 0.25], size: [1e-3, 4.0], angle: -std::f64::consts::PI },
        ];
        let name = "quote \" back\\slash\nnewline ünïcode";
        let text =
            to_ron_string(name, &bounds, Point::new(0.0, 0.1), Point::new(7.0, 0.2), (Some(1.25), None), &obstacles);
        let m = parse(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(m.name, name);
        assert_eq!(m.world.bounds(), bounds);
        assert_eq!((m.start, m.goal), (Point::new(0.0, 0.1), Point::new(7.0, 0.2)));
        assert_eq!((m.start_heading, m.goal_heading), (Some(1.25), None));
        let back: Vec<ObstacleShape> = m.world.obstacles().iter().map(|o| o.shape.clone()).collect();
        assert_eq!(back, obstacles);
        assert_eq!(m.to_ron_string(), text);
        // And with no obstacles.
        let text = to_ron_string("e", &bounds, Point::new(0.0, 0.1), Point::new(7.0, 0.2), (None, None), &[]);
        assert!(parse(&text).unwrap().world.obstacles().is_empty());
    }
}
