//! The planning task: a validated map (world, start, goal, headings) and the endpoints the
//! planner keeps fixed. This is the layer between input and planning: [`crate::io`] parses
//! files *into* these types, and [`crate::planner`] plans *from* them without knowing where
//! they came from (a RON map, an imported ROS map, a test, a generated benchmark).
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

use crate::geometry::curve::EndHeadings;
use crate::geometry::{Point, Real};
use crate::world::World;
use std::path::PathBuf;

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
