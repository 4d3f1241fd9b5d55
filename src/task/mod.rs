//! The planning task: a validated map (world, start, goal, headings) and the endpoints the
//! planner keeps fixed. This is the layer between input and planning: [`crate::io`] parses
//! files *into* these types, and [`crate::planner`] plans *from* them without knowing where
//! they came from (a RON map, an imported ROS map, a test, a generated benchmark).
//!
//! Every reader builds a [`MapDraft`] (the map's values, not yet checked) and
//! [`Map::from_draft`] validates it, whatever the format: the checks and their messages are
//! one set (see `validate`), and only the locations come from the reader.
//!
//! ```
//! use slimepath::task::{Map, MapDraft};
//! use slimepath::world::{Bounds, ObstacleShape};
//! use slimepath::geometry::Point;
//! use std::path::Path;
//!
//! let draft = MapDraft {
//!     name: "in memory".into(),
//!     bounds: Bounds { min: Point::new(0.0, 0.0), max: Point::new(10.0, 5.0) },
//!     start: Point::new(1.0, 1.0),
//!     goal: Point::new(9.0, 4.0),
//!     start_heading: None,
//!     goal_heading: None,
//!     obstacles: vec![ObstacleShape::Circle { center: [5.0, 2.5], radius: -1.0 }],
//! };
//! // The same refusal as a RON file's, without a line (there is no text).
//! let err = Map::from_draft(draft, Path::new("memory")).unwrap_err();
//! assert_eq!(err.to_string(), "memory: obstacle 0 (Circle): radius is -1; it must be > 0");
//! ```
//!
//! ```
//! use slimepath::task::{Endpoints, Map};
//! use slimepath::geometry::{curve::EndHeadings, Point, Vector};
//! use slimepath::world::{Bounds, World};
//!
//! let world = World::new(Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(10.0, 5.0) }, vec![]).unwrap();
//! let map = Map {
//!     name: "empty".into(),
//!     path: "memory".into(),
//!     world,
//!     start: Point::new(1.0, 1.0),
//!     goal: Point::new(9.0, 4.0),
//!     start_heading: Some(0.0),
//!     goal_heading: None,
//! };
//! let e: Endpoints = map.endpoints();
//! assert_eq!(e.headings, EndHeadings { start: Some(0.0), goal: None });
//! ```

mod validate;

// The map loader's tests, and the generator's, check polygons with the loader's own rule.
#[cfg(test)]
pub(crate) use validate::polygon_problem;
pub(crate) use validate::{Locate, Step, F, I};

use crate::error::Result;
use crate::geometry::curve::EndHeadings;
use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape, World};
use std::path::{Path, PathBuf};
use validate::Checker;

/// A map as a reader found it, before validation: the values of a [`Map`], with the obstacles
/// as shapes rather than a [`World`]. The field and obstacle order is the file's, so that an
/// error names the item as the file does (`obstacle 3 (Polygon)`).
#[derive(Debug, Clone, PartialEq)]
pub struct MapDraft {
    /// Display name; empty for the file stem.
    pub name: String,
    /// The map's box, m.
    pub bounds: Bounds,
    /// Start position, m.
    pub start: Point,
    /// Goal position, m.
    pub goal: Point,
    /// Fixed start heading, rad.
    pub start_heading: Option<Real>,
    /// Fixed goal heading, rad.
    pub goal_heading: Option<Real>,
    /// The obstacles, in file order.
    pub obstacles: Vec<ObstacleShape>,
}

/// A loaded, validated map: a world plus the planning task on it.
#[derive(Debug)]
pub struct Map {
    /// Display name (the file stem when the file has none).
    pub name: String,
    /// The file it came from.
    pub path: PathBuf,
    /// Bounds and obstacles.
    pub world: World,
    /// Start position, m.
    pub start: Point,
    /// Goal position, m.
    pub goal: Point,
    /// Fixed start heading, rad.
    pub start_heading: Option<Real>,
    /// Fixed goal heading, rad.
    pub goal_heading: Option<Real>,
}

impl Map {
    /// Validates `draft` and builds its world (the obstacles' convex parts and BVH). `path` is
    /// the file it came from, for messages and for the name when the draft has none. Errors
    /// carry no line and column: a reader with text to point into uses its own locator (the RON
    /// loader does).
    ///
    /// # Errors
    /// [`crate::Error::Invalid`] for values that are out of range (non-finite numbers,
    /// non-positive sizes, empty or inverted bounds, degenerate or self-intersecting polygons,
    /// and the world's own refusals, such as a concave polygon with too many vertices);
    /// [`crate::Error::Endpoint`] for a start or goal outside the bounds, saying by how much.
    pub fn from_draft(draft: MapDraft, path: &Path) -> Result<Map> {
        Map::validated(draft, path, &|_| None)
    }

    /// [`Map::from_draft`] with errors located by `locate`.
    pub(crate) fn validated(draft: MapDraft, path: &Path, locate: &Locate) -> Result<Map> {
        let checker = Checker { path, locate };
        checker.check(&draft)?;
        let kinds: Vec<&'static str> = draft.obstacles.iter().map(ObstacleShape::kind).collect();
        let world = World::new(draft.bounds, draft.obstacles).map_err(|e| {
            let kind = kinds.get(e.index).copied().unwrap_or("?");
            checker.invalid(format!("obstacle {} ({kind})", e.index), e.message, &[F("obstacles"), I(e.index)])
        })?;
        let name = if draft.name.trim().is_empty() {
            path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
        } else {
            draft.name
        };
        Ok(Map {
            name,
            path: path.to_path_buf(),
            world,
            start: draft.start,
            goal: draft.goal,
            start_heading: draft.start_heading,
            goal_heading: draft.goal_heading,
        })
    }

    /// The map's start, goal and fixed headings.
    pub fn endpoints(&self) -> Endpoints {
        Endpoints {
            start: self.start,
            goal: self.goal,
            headings: EndHeadings { start: self.start_heading, goal: self.goal_heading },
        }
    }
}

/// Start, goal and fixed headings: what is not optimised.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Endpoints {
    /// Start position, m.
    pub start: Point,
    /// Goal position, m.
    pub goal: Point,
    /// Fixed end headings.
    pub headings: EndHeadings,
}
