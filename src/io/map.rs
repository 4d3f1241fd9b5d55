//! RON map files (`maps/*.ron`). Being written; see issue 2.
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
