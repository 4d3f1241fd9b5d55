//! Helpers shared by the URDF loader's unit tests: building URDF text, parsing it, and
//! comparing footprints with a tolerance.
//!
//! The tests in each module of [`super`] build small robots as text, so each one reads as the
//! file a user would write. For example, `one_collision("rpy=\"0 0 0.3\"", "<box size=\"1 1 1\"/>")`
//! is a robot whose only link has one yawed box, and [`pieces`] of it is its footprint.

use super::{parse_robot, UrdfOptions};
use crate::error::{Error, Result};
use crate::geometry::Real;
use crate::robot::{FootprintShape, Robot};
use std::path::Path;

/// The file name the helpers parse under; every error message must name it.
pub(super) const FILE: &str = "test.urdf";

/// Parses `text` as [`FILE`] with default options.
pub(super) fn parse(text: &str) -> Result<Robot> {
    parse_robot(text, Path::new(FILE), &UrdfOptions::default())
}

/// A `<robot name="r">` document around `body`.
pub(super) fn robot(body: &str) -> String {
    format!("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n{body}\n</robot>\n")
}

/// A root link `base_link` with one collision element.
pub(super) fn one_collision(origin: &str, geometry: &str) -> String {
    robot(&format!(
        "<link name=\"base_link\"><collision><origin {origin}/>\
         <geometry>{geometry}</geometry></collision></link>"
    ))
}

/// The footprint pieces of a robot that must load.
pub(super) fn pieces(text: &str) -> Vec<FootprintShape> {
    parse(text).unwrap().footprint.pieces().to_vec()
}

/// |a − b| ≤ tol.
pub(super) fn close(a: Real, b: Real, tol: Real) -> bool {
    (a - b).abs() <= tol
}

/// The outline's vertices sorted, to compare rectangles independently of (size, yaw) form.
pub(super) fn sorted_outline(shape: &FootprintShape) -> Vec<[Real; 2]> {
    let mut v = shape.outline();
    // Round away -0.0 vs 0.0 and 1e-17 noise before sorting.
    v.sort_by(|a, b| {
        let r = |x: Real| (x * 1e9).round();
        r(a[0]).total_cmp(&r(b[0])).then(r(a[1]).total_cmp(&r(b[1])))
    });
    v
}

/// Asserts that two point lists agree pointwise within `tol`, in order.
pub(super) fn assert_same_points(got: &[[Real; 2]], want: &[[Real; 2]], tol: Real) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!(close(g[0], w[0], tol) && close(g[1], w[1], tol), "{got:?} vs {want:?}");
    }
}

/// True when `p` is inside (or on) the CCW convex polygon, with slack `tol`.
pub(super) fn inside(poly: &[[Real; 2]], p: [Real; 2], tol: Real) -> bool {
    let n = poly.len();
    (0..n).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
        cross / ((b[0] - a[0]).hypot(b[1] - a[1])) >= -tol
    })
}

/// The `item` of an [`Error::Invalid`]; panics on any other error.
pub(super) fn invalid_item(err: &Error) -> &str {
    match err {
        Error::Invalid { item, .. } => item,
        other => panic!("expected Error::Invalid, got {other:?}"),
    }
}

/// Asserts an `Invalid` error with a location whose item contains `item`, and whose message
/// names the file and the item.
pub(super) fn assert_invalid(result: Result<Robot>, item: &str) -> Error {
    let err = result.unwrap_err();
    assert!(invalid_item(&err).contains(item), "{err:?}");
    assert!(matches!(err, Error::Invalid { location: Some(_), .. }), "{err:?}");
    let text = err.to_string();
    assert!(text.contains(FILE) && text.contains(item), "{text}");
    err
}

/// The gz_ros2_control Ackermann demo's frames: base_link → chassis (+0.8 m), rear wheels at
/// chassis −0.8 m, steering joints at chassis +0.9 m with rpy="1.57 0 0" and axis="0 1 0".
pub(super) fn gz_demo(limit: &str, planner: &str) -> String {
    let wheel = |name: &str, parent: &str, origin: &str| {
        format!(
            "<link name=\"{name}\"/><joint name=\"{name}_joint\" type=\"continuous\">\
             <parent link=\"{parent}\"/><child link=\"{name}\"/>{origin}\
             <axis xyz=\"0 0 1\"/></joint>"
        )
    };
    let steer = |name: &str, y: &str| {
        format!(
            "<link name=\"{name}\"/><joint name=\"{name}_joint\" type=\"revolute\">\
             <parent link=\"chassis\"/><child link=\"{name}\"/>\
             <origin xyz=\"0.9 {y} -0.2\" rpy=\"1.57 0 0\"/><axis xyz=\"0 1 0\"/>{limit}\
             </joint>"
        )
    };
    robot(&format!(
        "<link name=\"base_link\"/><link name=\"chassis\"><collision><geometry>\
         <box size=\"2.5 1 0.5\"/></geometry></collision></link>\
         <joint name=\"chassis_joint\" type=\"fixed\"><parent link=\"base_link\"/>\
         <child link=\"chassis\"/><origin xyz=\"0.8 0 0.5\"/></joint>\
         {}{}{}{}{}{}{planner}",
        wheel("rear_left_wheel", "chassis", "<origin xyz=\"-0.8 0.5 -0.2\" rpy=\"-1.57 0 0\"/>"),
        wheel("rear_right_wheel", "chassis", "<origin xyz=\"-0.8 -0.5 -0.2\" rpy=\"-1.57 0 0\"/>"),
        steer("left_steering", "0.5"),
        steer("right_steering", "-0.5"),
        wheel("front_left_wheel", "left_steering", ""),
        wheel("front_right_wheel", "right_steering", ""),
    ))
}

pub(super) const LIMIT: &str = "<limit lower=\"-0.6\" upper=\"0.6\" effort=\"25\" velocity=\"1\"/>";
