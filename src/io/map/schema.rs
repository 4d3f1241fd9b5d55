//! The file schema: the serde types a map file deserialises into, and how ron's errors about
//! them become ours.
//!
//! These types mirror the text one to one (`MapFile` is the outer tuple, `ObstacleFile` one
//! obstacle); nothing is checked here beyond what serde checks (names, types, unknown and
//! missing fields). They become a [`crate::task::MapDraft`] of the domain types, which
//! [`crate::task::Map::from_draft`]'s checks validate as they do any format's. Serde's names
//! (`Map`, `Bounds`, `Obstacle`) are what appear in ron's messages, hence the renames.
//!
//! | field | type | default |
//! |---|---|---|
//! | `name` | string | the file stem |
//! | `bounds` | `(min: (x, y), max: (x, y))`, m | required |
//! | `start`, `goal` | `(x, y)`, m | required |
//! | `start_heading`, `goal_heading` | `None` or `Some(rad)` | `None` (free) |
//! | `obstacles` | list of `Circle(center, radius)`, `Polygon(vertices)`, `Rectangle(center, size, angle)` | required (may be `[]`) |

use super::locate::{offset_of, Skeleton};
use crate::error::{Error, Location};
use crate::geometry::Real;
use crate::world::ObstacleShape;
use serde::Deserialize;
use std::path::Path;

/// The whole file, as written.
#[derive(Debug, Deserialize)]
#[serde(rename = "Map", deny_unknown_fields)]
pub(super) struct MapFile {
    // A plain string, not an `Option`: ron would demand `Some("...")`. Empty means "unnamed".
    /// Display name; empty for the file stem.
    #[serde(default)]
    pub(super) name: String,
    /// The map's box.
    pub(super) bounds: BoundsFile,
    /// Start position, m.
    pub(super) start: [Real; 2],
    /// Goal position, m.
    pub(super) goal: [Real; 2],
    /// Fixed start heading, rad.
    #[serde(default)]
    pub(super) start_heading: Option<Real>,
    /// Fixed goal heading, rad.
    #[serde(default)]
    pub(super) goal_heading: Option<Real>,
    /// The obstacles, in file order (errors name them by this index).
    pub(super) obstacles: Vec<ObstacleFile>,
}

/// `bounds: (min: (x, y), max: (x, y))`, m.
#[derive(Debug, Deserialize)]
#[serde(rename = "Bounds", deny_unknown_fields)]
pub(super) struct BoundsFile {
    /// Lower-left corner, m.
    pub(super) min: [Real; 2],
    /// Upper-right corner, m.
    pub(super) max: [Real; 2],
}

/// One obstacle, as written.
#[derive(Debug, Deserialize)]
#[serde(rename = "Obstacle", deny_unknown_fields)]
pub(super) enum ObstacleFile {
    /// `Circle(center: (x, y), radius: r)`, m.
    Circle {
        /// Centre, m.
        center: [Real; 2],
        /// Radius, m.
        radius: Real,
    },
    /// `Polygon(vertices: [(x, y), ...])`, m, either winding.
    Polygon {
        /// Vertices, m.
        vertices: Vec<[Real; 2]>,
    },
    /// `Rectangle(center: (x, y), size: (w, h), angle: a)`: full size in m, angle in rad.
    Rectangle {
        /// Centre, m.
        center: [Real; 2],
        /// Full width and height, m.
        size: [Real; 2],
        // An axis-aligned rectangle need not spell out `angle: 0.0`.
        /// Turn about the centre, rad (0 when absent).
        #[serde(default)]
        angle: Real,
    },
}

/// The file's obstacle as the world's: the same fields, without serde's names. (The two enums
/// are kept apart so that only `io` knows the file schema, and the world's type is free to
/// change without changing the file format.)
impl From<ObstacleFile> for ObstacleShape {
    fn from(o: ObstacleFile) -> Self {
        match o {
            ObstacleFile::Circle { center, radius } => ObstacleShape::Circle { center, radius },
            ObstacleFile::Polygon { vertices } => ObstacleShape::Polygon { vertices },
            ObstacleFile::Rectangle { center, size, angle } => ObstacleShape::Rectangle { center, size, angle },
        }
    }
}

/// Turns a ron error into ours: schema mistakes (unknown, missing or duplicate field, unknown
/// obstacle kind) become [`Error::Invalid`] naming the field and, when the scan finds it, the
/// obstacle; everything else is [`Error::Syntax`].
/// The location is ron's; the item comes from the [`Skeleton`] scan, which names the obstacle
/// the error is in even though ron does not.
pub(super) fn ron_error(e: ron::error::SpannedError, text: &str, path: &Path) -> Error {
    use ron::error::Error as R;
    let location = Some(Location { line: e.span.start.line, column: e.span.start.col });
    let list = |names: &[&str]| names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
    let schema_message = match &e.code {
        R::NoSuchStructField { expected, found, .. } => {
            Some(format!("unknown field `{found}`; expected one of {}", list(expected)))
        }
        R::MissingStructField { field, .. } => Some(format!("missing field `{field}`")),
        R::DuplicateStructField { field, .. } => Some(format!("field `{field}` appears twice")),
        R::NoSuchEnumVariant { expected, found, .. } => {
            Some(format!("unknown obstacle kind `{found}`; expected one of {}", list(expected)))
        }
        _ => None,
    };
    let offset = offset_of(text, e.span.start.line, e.span.start.col);
    let item = Skeleton::parse(text).and_then(|s| s.item_at(offset));
    match schema_message {
        Some(message) => {
            Error::Invalid { path: path.to_path_buf(), location, item: item.unwrap_or_else(|| "map".into()), message }
        }
        None => Error::Syntax {
            path: path.to_path_buf(),
            location,
            message: match item {
                Some(item) => format!("{} (in {item})", e.code),
                None => e.code.to_string(),
            },
        },
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;

    /// Unknown, missing and misspelt fields and unknown obstacle kinds name the obstacle (or
    /// `map`) and the line ron stopped at.
    #[test]
    fn unknown_and_missing_fields_are_named_with_their_location() {
        let (item, line, message) = invalid(&format!("{HEADER}    obstacle: [],\n)"));
        assert_eq!((item.as_str(), line), ("map", Some(5)));
        assert!(message.contains("unknown field `obstacle`"), "{message}");

        let (item, line, message) = invalid(&with_obstacles(&[
            "Circle(center: (0.0, 0.0), radius: 1.0)",
            "Circle(centre: (3.0, 0.0), radius: 1.0)",
        ]));
        assert_eq!((item.as_str(), line), ("obstacle 1 (Circle)", Some(7)));
        assert!(message.contains("unknown field `centre`") && message.contains("`center`"), "{message}");

        let (item, _, message) = invalid("(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0), mx: (2.0, 2.0)),\n    start: (0.5, 0.5),\n    goal: (0.5, 0.5),\n    obstacles: [],\n)");
        assert_eq!(item, "bounds");
        assert!(message.contains("`mx`"), "{message}");

        let (item, line, message) = invalid(
            "(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0)),\n    start: (0.5, 0.5),\n    obstacles: [],\n)",
        );
        assert_eq!((item.as_str(), line), ("map", Some(5)));
        assert_eq!(message, "missing field `goal`");

        let (_, _, message) = invalid(
            "(\n    bounds: (min: (0.0, 0.0), max: (1.0, 1.0)),\n    start: (0.5, 0.5),\n    goal: (0.5, 0.5),\n)",
        );
        assert_eq!(message, "missing field `obstacles`");

        let (item, line, message) = invalid(&with_obstacles(&["Sphere(center: (0.0, 0.0), radius: 1.0)"]));
        assert_eq!((item.as_str(), line), ("obstacle 0 (Sphere)", Some(6)));
        assert!(message.contains("unknown obstacle kind `Sphere`"), "{message}");
    }
}
