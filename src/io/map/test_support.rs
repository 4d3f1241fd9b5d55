//! Helpers for the map loader's unit tests: a small valid map to edit, and the parts of an
//! [`Error::Invalid`] to compare.
//!
//! Tests write maps as text, one obstacle per line, so a test can say "the error is at line 7"
//! and mean "at the second obstacle": [`with_obstacles`] puts obstacle k on line 6 + k.

use super::{parse_map, Map};
use crate::error::{Error, Result};
use std::path::Path;

/// The first four lines of a valid map (bounds ±10 m, start and goal inside), to which a test
/// adds `obstacles` and the closing parenthesis.
pub(crate) const HEADER: &str =
    "(\n    bounds: (min: (-10.0, -10.0), max: (10.0, 10.0)),\n    start: (-9.0, 9.0),\n    goal: (9.0, -9.0),\n";

/// A map with the given obstacle lines; obstacle `k` is on line `6 + k`.
pub(crate) fn with_obstacles(obstacles: &[&str]) -> String {
    let mut s = format!("{HEADER}    obstacles: [\n");
    for o in obstacles {
        s.push_str(&format!("        {o},\n"));
    }
    s.push_str("    ],\n)\n");
    s
}

/// Parses `text` as `maps/test-map.ron`.
pub(crate) fn parse(text: &str) -> Result<Map> {
    parse_map(text, Path::new("maps/test-map.ron"))
}

/// The `(item, line, message)` of an `Error::Invalid`, or a panic naming what came instead.
pub(crate) fn invalid(text: &str) -> (String, Option<usize>, String) {
    match parse(text) {
        Err(Error::Invalid { item, location, message, path }) => {
            assert_eq!(path, Path::new("maps/test-map.ron"));
            (item, location.map(|l| l.line), message)
        }
        other => panic!("expected Error::Invalid, got {other:?}"),
    }
}
