//! RON map files (`maps/*.ron`): the schema, a validating loader and a writer.
//!
//! ```ron
//! (
//!     name: "paper scenario 1",                        // optional; defaults to the file stem
//!     bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),
//!     start: (-10.0, 10.0),
//!     goal: (10.0, -10.0),
//!     start_heading: None,                             // optional; radians, e.g. Some(0.0)
//!     goal_heading: None,                              // optional
//!     obstacles: [                                     // required, may be []
//!         Circle(center: (-5.9, -2.4), radius: 1.0),
//!         Polygon(vertices: [(1.0, 1.0), (3.0, 1.0), (3.0, 2.0)]),  // simple, either winding
//!         Rectangle(center: (0.0, 5.0), size: (4.0, 0.5), angle: 0.3), // full size; angle in rad
//!     ],
//! )
//! ```
//!
//! Unknown fields are errors. Everything the planner relies on is checked here, once, so that
//! the rest of the crate can assume it: every number is finite, sizes are positive, the bounds
//! are a non-empty box, polygons are simple with non-zero area, and the start and goal lie in
//! the bounds. Errors name the file, the line and column, and the obstacle (`obstacle 3
//! (Polygon)`) or field concerned.
//!
//! # How the loader is organised
//!
//! [`load_map`] reads the file (capped at [`MAX_FILE_BYTES`], UTF-8 checked) and
//! [`parse_map`] runs, in order:
//!
//! 1. `schema`: ron deserialises the text into the file types; ron's errors about the schema
//!    (unknown, missing or duplicate fields, unknown obstacle kinds) become [`Error::Invalid`]
//!    naming the field, the rest [`Error::Syntax`];
//! 2. [`Map::from_draft`]'s validation (the same for every format, in `task`): the values,
//!    with their place in the file found by `locate`;
//! 3. [`crate::world::World::new`]: the obstacles' convex parts and the BVH (its rare
//!    refusals, such as a concave polygon with too many vertices, are located like the rest).
//!
//! `write` goes the other way, from a map to text that loads back exactly ([`to_ron_string`]).
//!
//! ron 0.12 reports positions only for errors it raises itself, not for values that deserialise
//! fine but are semantically wrong (a negative radius). For those, a bracket scan of the text,
//! which has already parsed, finds where each field and obstacle starts.

mod locate;
mod schema;
#[cfg(test)]
pub(crate) mod test_support;
mod write;

pub use write::to_ron_string;

use crate::error::{Error, Result};
use crate::geometry::Point;
use crate::task::MapDraft;
use crate::world::{Bounds, ObstacleShape};
use locate::{location_at, Skeleton};
use schema::{ron_error, MapFile};
use std::path::Path;

/// Largest map file accepted, bytes. Far above any hand-written or generated map (10,000
/// obstacles take about 1 MiB); it stops a wrong path (a log, a disk image) from being read
/// into memory whole.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// The validated map that parsing produces (defined in [`crate::task`]).
pub use crate::task::Map;

impl Map {
    /// The map as RON text in the schema [`parse_map`] reads (see [`to_ron_string`]).
    pub fn to_ron_string(&self) -> String {
        let shapes: Vec<ObstacleShape> = self.world.obstacles().iter().map(|o| o.shape.clone()).collect();
        to_ron_string(
            &self.name,
            &self.world.bounds(),
            self.start,
            self.goal,
            (self.start_heading, self.goal_heading),
            &shapes,
        )
    }
}

/// Reads and validates a map file.
///
/// ```
/// use slimepath::io::map::load_map;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("maps/paper-scenario-1.ron");
/// let map = load_map(&file)?;
/// assert_eq!(map.name, "paper scenario 1");
/// // Start and goal in opposite corners of the 20 × 20 m box, 25 unit circles between.
/// assert_eq!((map.start.x, map.start.y, map.goal.x, map.goal.y), (-10.0, 10.0, 10.0, -10.0));
/// assert_eq!(map.world.obstacles().len(), 25);
/// assert_eq!((map.start_heading, map.goal_heading), (None, None)); // free headings
/// # Ok::<(), slimepath::Error>(())
/// ```
///
/// # Errors
/// [`Error::Read`] when the file cannot be read; [`Error::Invalid`] when it is larger than
/// [`MAX_FILE_BYTES`] (checked before reading and while reading); [`Error::Syntax`] when it is
/// not UTF-8 text (see [`crate::io::read_capped_text`]); otherwise whatever [`parse_map`]
/// returns.
pub fn load_map(path: &Path) -> Result<Map> {
    parse_map(&crate::io::read_capped_text(path, MAX_FILE_BYTES, "map")?, path)
}

/// Parses and validates map text; `path` is used for messages and for the default name.
///
/// ```
/// use slimepath::io::map::parse_map;
/// use slimepath::Error;
/// use std::path::Path;
///
/// let text = "(
///     bounds: (min: (0.0, 0.0), max: (10.0, 5.0)),
///     start: (1.0, 1.0),
///     goal: (9.0, 4.0),
///     obstacles: [Circle(center: (5.0, 2.5), radius: -1.0)],
/// )";
/// // The radius deserialises fine but is meaningless: refused, at its line and column.
/// let err = parse_map(text, Path::new("demo.ron")).unwrap_err();
/// assert!(matches!(err, Error::Invalid { ref item, .. } if item == "obstacle 0 (Circle)"));
/// assert!(err.to_string().starts_with("demo.ron:5:"), "{err}");
/// assert!(err.to_string().contains("radius is -1; it must be > 0"), "{err}");
/// ```
///
/// # Errors
/// [`Error::Syntax`] for text that is not RON or not a map (with the line and column ron
/// reports); [`Error::Invalid`] for an unknown, missing or duplicate field and for values that
/// are out of range (non-finite numbers, non-positive sizes, empty or inverted bounds,
/// degenerate or self-intersecting polygons); [`Error::Endpoint`] for a start or goal outside
/// the bounds, saying by how much.
pub fn parse_map(text: &str, path: &Path) -> Result<Map> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.trim().is_empty() {
        return Err(Error::Syntax {
            path: path.to_path_buf(),
            location: None,
            message: "the file is empty; expected a map `(bounds: ..., start: ..., goal: ..., obstacles: [...])`"
                .into(),
        });
    }
    let file: MapFile = ron::from_str(text).map_err(|e| ron_error(e, text, path))?;
    let draft = MapDraft {
        name: file.name,
        bounds: Bounds {
            min: Point::new(file.bounds.min[0], file.bounds.min[1]),
            max: Point::new(file.bounds.max[0], file.bounds.max[1]),
        },
        start: Point::new(file.start[0], file.start[1]),
        goal: Point::new(file.goal[0], file.goal[1]),
        start_heading: file.start_heading,
        goal_heading: file.goal_heading,
        obstacles: file.obstacles.into_iter().map(ObstacleShape::from).collect(),
    };
    // The bracket scan of the text runs on the first error only: valid maps never pay for it.
    let skeleton = std::cell::OnceCell::new();
    let locate = |at: &[crate::task::Step]| {
        let skeleton = skeleton.get_or_init(|| Skeleton::parse(text));
        skeleton.as_ref().and_then(|s| s.find(at)).map(|offset| location_at(text, offset))
    };
    Map::validated(draft, path, &locate)
}

#[cfg(test)]
mod tests {
    use super::test_support::*;
    use super::*;
    use crate::error::Location;

    /// The example of the module docs loads, with its defaults (an integer size, no angle).
    #[test]
    fn the_schema_example_parses_with_defaults() {
        let text = "(\n    name: \"paper scenario 1\",\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-10.0, 10.0),\n    goal: (10.0, -10.0),\n    start_heading: None,\n    goal_heading: Some(0.5),\n    obstacles: [\n        Circle(center: (-5.9, -2.4), radius: 1.0),\n        Polygon(vertices: [(1.0, 1.0), (3.0, 1.0), (3.0, 2.0)]),\n        Rectangle(center: (0.0, 5.0), size: (4.0, 0.5), angle: 0.3),\n        Rectangle(center: (0.0, -5.0), size: (1, 2)),\n    ],\n)\n";
        let m = parse(text).unwrap();
        assert_eq!(m.name, "paper scenario 1");
        assert_eq!((m.start.x, m.start.y, m.goal.x, m.goal.y), (-10.0, 10.0, 10.0, -10.0));
        assert_eq!((m.start_heading, m.goal_heading), (None, Some(0.5)));
        let shapes: Vec<&ObstacleShape> = m.world.obstacles().iter().map(|o| &o.shape).collect();
        assert_eq!(shapes[0], &ObstacleShape::Circle { center: [-5.9, -2.4], radius: 1.0 });
        assert_eq!(shapes[1], &ObstacleShape::Polygon { vertices: vec![[1.0, 1.0], [3.0, 1.0], [3.0, 2.0]] });
        assert_eq!(shapes[2], &ObstacleShape::Rectangle { center: [0.0, 5.0], size: [4.0, 0.5], angle: 0.3 });
        // Integers are accepted as numbers, and a missing angle is 0.
        assert_eq!(shapes[3], &ObstacleShape::Rectangle { center: [0.0, -5.0], size: [1.0, 2.0], angle: 0.0 });
    }

    #[test]

    /// Without a name the file stem is the name; an empty obstacle list is a map.
    fn name_defaults_to_the_file_stem_and_obstacles_may_be_empty() {
        let m = parse(&format!("{HEADER}    obstacles: [],\n)")).unwrap();
        assert_eq!(m.name, "test-map");
        assert!(m.world.obstacles().is_empty());
    }

    /// A missing comma is a syntax error at ron's line and column.
    #[test]
    fn a_typo_is_a_syntax_error_at_its_line() {
        // Line 3 lacks the comma between the coordinates.
        let text = "(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-9.0 9.0),\n    goal: (9.0, -9.0),\n    obstacles: [],\n)";
        match parse(text) {
            Err(Error::Syntax { location: Some(Location { line: 3, column }), message, .. }) => {
                assert_eq!(column, 18, "{message}"); // the `9` where a comma should be
                assert!(message.contains("comma"), "{message}");
            }
            other => panic!("{other:?}"),
        }
    }

    /// Empty, trailing and pathologically nested text are syntax errors, not panics.
    #[test]
    fn empty_and_garbage_text_are_syntax_errors() {
        for empty in ["", "  \n\t\n"] {
            match parse(empty) {
                Err(Error::Syntax { location: None, message, .. }) => assert!(message.contains("empty"), "{message}"),
                other => panic!("{other:?}"),
            }
        }
        let trailing = format!("{HEADER}    obstacles: [],\n) extra");
        assert!(matches!(parse(&trailing), Err(Error::Syntax { location: Some(Location { line: 6, .. }), .. })));
        // Unbalanced, deeply nested garbage must not overflow the stack of the locator.
        let deep = "(".repeat(100_000);
        assert!(matches!(parse(&deep), Err(Error::Syntax { .. })));
    }

    /// Bytes that are not UTF-8 are located; an oversized (sparse) file is refused unread; a
    /// missing file is a read error.
    #[test]
    fn load_map_rejects_non_utf8_and_huge_files() {
        let dir = std::env::temp_dir().join(format!("slimepath-map-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let binary = dir.join("binary.ron");
        std::fs::write(&binary, b"(\n  name: \"a\xff\xfe\",\n)").unwrap();
        match load_map(&binary) {
            Err(Error::Syntax { path, location: Some(Location { line: 2, column: 11 }), message }) => {
                assert_eq!(path, binary);
                assert!(message.contains("not UTF-8") && message.contains("0xff"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        // A sparse file: large according to its metadata, and never read.
        let huge = dir.join("huge.ron");
        std::fs::File::create(&huge).unwrap().set_len(MAX_FILE_BYTES + 1).unwrap();
        match load_map(&huge) {
            Err(Error::Invalid { item, message, .. }) => {
                assert_eq!(item, "file");
                assert!(message.contains("file too large"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(load_map(&dir.join("missing.ron")), Err(Error::Read { .. })));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
