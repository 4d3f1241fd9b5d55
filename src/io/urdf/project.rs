//! Ground projection of one collision shape: a 3-D box, sphere, cylinder, capsule or mesh hull,
//! placed in the root frame, becomes one or more planar [`FootprintShape`] pieces.
//!
//! The rule for each shape (the table in [`super`]'s docs) is *exact* where the projection has a
//! simple form and *covering* otherwise:
//!
//! | shape | projection |
//! |---|---|
//! | box, one axis vertical | the rectangle of the other two axes (exact) |
//! | box, tilted | the hull of its 8 projected corners (exact) |
//! | sphere | a disc (exact) |
//! | cylinder, vertical | a disc, grown by the tilt's offset |
//! | cylinder, horizontal (a wheel) | a rectangle: 2r across the axis, the length (+ tilt) along it |
//! | cylinder, tilted | the hull of its end circles, each as the 32-gon circumscribing it |
//! | capsule | vertical: a disc; otherwise a rectangle + two end discs (a stadium, exact) |
//! | mesh hull | the hull of its projected vertices (exact) |
//!
//! "Vertical" and "horizontal" allow an axis tilt of up to [`SNAP`] (about 0.57°), because real
//! files write `rpy="1.5708 0 0"` or even `1.57`; a snapped piece is still covering, e.g. the
//! rectangle of a nearly-horizontal wheel is the exact bounding rectangle of its projection.
//!
//! ```text
//!         z                      wheel (axis along y, horizontal)
//!         |   ___                seen from above:   +------+   2r along x
//!         |  /   \  r                               |      |
//!         | |  +  |  --- y                          +------+
//!         |  \___/                                   length along y
//! ```

use crate::error::{Error, Result};
use crate::geometry::polygon::convex_hull_xy;
use crate::geometry::Real;
use crate::robot::FootprintShape;
use nalgebra::{Isometry3, Point3, Vector3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::path::Path;

use super::model::Shape;

/// Largest horizontal (resp. vertical) component of a unit axis that still counts as vertical
/// (resp. horizontal) when projecting collision shapes: about 0.57°. See the module docs.
pub(super) const SNAP: Real = 0.01;

/// Points per end circle when projecting a tilted cylinder.
const CIRCLE_SAMPLES: usize = 32;

/// The x-y part of a point, m.
fn xy(p: &Point3<Real>) -> [Real; 2] {
    [p.x, p.y]
}

/// Yaw folded into (-π/2, π/2]: a rectangle is symmetric under a half turn.
fn fold_yaw(yaw: Real) -> Real {
    let mut y = yaw.rem_euclid(PI);
    if y > FRAC_PI_2 {
        y -= PI;
    }
    y
}

/// The exact bounding rectangle of `points`, with its length along the unit direction `u`.
fn bounding_rectangle(points: &[[Real; 2]], u: [Real; 2]) -> FootprintShape {
    let yaw = fold_yaw(u[1].atan2(u[0]));
    let (s, c) = yaw.sin_cos();
    let (mut lo, mut hi) = ([Real::INFINITY; 2], [Real::NEG_INFINITY; 2]);
    for p in points {
        let local = [c * p[0] + s * p[1], -s * p[0] + c * p[1]];
        for k in 0..2 {
            lo[k] = lo[k].min(local[k]);
            hi[k] = hi[k].max(local[k]);
        }
    }
    let (mu, mv) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
    FootprintShape::Rectangle { center: [c * mu - s * mv, s * mu + c * mv], size: [hi[0] - lo[0], hi[1] - lo[1]], yaw }
}

/// Appends the ground projection of one collision shape placed at `frame` (see the module docs).
/// `path` and `link` name the shape in errors.
///
/// # Errors
/// [`Error::Invalid`] for a size that is not positive and finite (which validation refuses
/// first, so this guards the library's own callers), or for a mesh that was not read.
pub(super) fn project_shape(
    path: &Path,
    link: &str,
    frame: &Isometry3<Real>,
    geometry: &Shape,
    out: &mut Vec<FootprintShape>,
) -> Result<()> {
    let invalid = |what: &str| {
        Error::invalid(path, format!("link '{link}' collision"), format!("{what}: sizes must be positive and finite"))
    };
    let positive = |v: Real| v.is_finite() && v > 0.0;
    match geometry {
        Shape::Box(size) => {
            if !size.iter().all(|&s| positive(s)) {
                return Err(invalid("box"));
            }
            out.push(project_box(frame, size));
        }
        Shape::Sphere(radius) => {
            if !positive(*radius) {
                return Err(invalid("sphere"));
            }
            out.push(FootprintShape::Disc { center: [frame.translation.x, frame.translation.y], radius: *radius });
        }
        Shape::Cylinder { radius, length } => {
            if !positive(*radius) || !positive(*length) {
                return Err(invalid("cylinder"));
            }
            out.push(project_cylinder(frame, *radius, *length));
        }
        Shape::Capsule { radius, length } => {
            if !positive(*radius) || !positive(*length) {
                return Err(invalid("capsule"));
            }
            project_capsule(frame, *radius, *length, out);
        }
        Shape::Mesh { filename, .. } => {
            // Meshes are read before they are projected; this is a bug if reached.
            return Err(Error::invalid(path, format!("link '{link}' mesh '{filename}'"), "internal: mesh not read"));
        }
        Shape::Hull(points) => {
            let projected: Vec<[Real; 2]> = points.iter().map(|p| xy(&(frame * p))).collect();
            out.push(FootprintShape::ConvexPolygon { vertices: convex_hull_xy(&projected) });
        }
    }
    Ok(())
}

/// A box of full `size` (m) at `frame`: a rectangle when one of its axes is vertical within
/// [`SNAP`], else the hull of its eight projected corners. Both are exact.
fn project_box(frame: &Isometry3<Real>, size: &[Real; 3]) -> FootprintShape {
    let h = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
    let mut corners = Vec::with_capacity(8);
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                corners.push(xy(&(frame * Point3::new(sx * h[0], sy * h[1], sz * h[2]))));
            }
        }
    }
    let axes = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| frame.rotation * a);
    // With one box axis vertical the projection is a rectangle whose sides are the other
    // two axes, taken in cyclic order so an only-yawed box keeps its (x, y) size order.
    match (0..3).find(|&k| axes[k].x.hypot(axes[k].y) <= SNAP) {
        Some(k) => {
            let side = axes[(k + 1) % 3];
            let n = side.x.hypot(side.y);
            bounding_rectangle(&corners, [side.x / n, side.y / n])
        }
        None => FootprintShape::ConvexPolygon { vertices: convex_hull_xy(&corners) },
    }
}

/// A cylinder of radius `r` and length `len` (m) along the z axis of `frame`: a disc when the
/// axis is vertical, an exact rectangle when horizontal (a wheel), and otherwise the hull of its
/// two end circles, each replaced by the 32-gon circumscribing it (covering).
fn project_cylinder(frame: &Isometry3<Real>, r: Real, len: Real) -> FootprintShape {
    let center = [frame.translation.x, frame.translation.y];
    // The shape's local z axis in the root frame: the axis of the cylinder.
    let axis = frame.rotation * Vector3::z();
    let axis_xy = axis.x.hypot(axis.y);
    if axis_xy <= SNAP {
        // The end circles' centres project at most len/2·|axis_xy| from the centre.
        return FootprintShape::Disc { center, radius: r + len / 2.0 * axis_xy };
    }
    if axis.z.abs() <= SNAP {
        // Exact extents: 2r across the axis; along it the ends' centres span
        // len·|axis_xy| and each end circle projects to an ellipse of semi-axis r·|z|.
        let d = [axis.x / axis_xy, axis.y / axis_xy];
        let across = [-d[1], d[0]];
        let along = len * axis_xy + 2.0 * r * axis.z.abs();
        return FootprintShape::Rectangle { center, size: [2.0 * r, along], yaw: fold_yaw(across[1].atan2(across[0])) };
    }
    // Covering: each end circle is replaced by the 32-gon circumscribing it, whose
    // projection contains the circle's.
    let rho = r / (PI / CIRCLE_SAMPLES as Real).cos();
    let u = frame.rotation * Vector3::x();
    let v = frame.rotation * Vector3::y();
    let o = frame.translation.vector;
    let mut points = Vec::with_capacity(2 * CIRCLE_SAMPLES);
    for end in [-0.5, 0.5] {
        for i in 0..CIRCLE_SAMPLES {
            let a = i as Real * TAU / CIRCLE_SAMPLES as Real;
            let p = o + axis * (end * len) + (u * a.cos() + v * a.sin()) * rho;
            points.push([p.x, p.y]);
        }
    }
    FootprintShape::ConvexPolygon { vertices: convex_hull_xy(&points) }
}

/// A capsule of radius `r` and cylinder length `len` (m) along the z axis of `frame`. Its
/// projection is the projected axis segment swept by a disc of radius r: a stadium, exactly a
/// rectangle plus two end discs (or one disc when the axis is vertical).
fn project_capsule(frame: &Isometry3<Real>, r: Real, len: Real, out: &mut Vec<FootprintShape>) {
    let center = [frame.translation.x, frame.translation.y];
    let axis = frame.rotation * Vector3::z();
    let axis_xy = axis.x.hypot(axis.y);
    let half = len / 2.0 * axis_xy;
    if axis_xy <= SNAP {
        out.push(FootprintShape::Disc { center, radius: r + half });
        return;
    }
    let d = [axis.x / axis_xy, axis.y / axis_xy];
    out.push(FootprintShape::Rectangle { center, size: [2.0 * half, 2.0 * r], yaw: fold_yaw(d[1].atan2(d[0])) });
    for s in [-1.0, 1.0] {
        out.push(FootprintShape::Disc {
            center: [center[0] + s * half * d[0], center[1] + s * half * d[1]],
            radius: r,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;
    use crate::geometry::polygon::signed_area;
    use nalgebra::UnitQuaternion;
    /// A box yawed about its vertical axis keeps its (x, y) size order and takes the yaw.
    #[test]
    fn yawed_box_is_a_rectangle_at_its_yaw() {
        let p = pieces(&one_collision("xyz=\"0.1 0.2 0.3\" rpy=\"0 0 0.3\"", "<box size=\"0.6 0.4 0.2\"/>"));
        assert_eq!(p.len(), 1);
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.1, 1e-12) && close(center[1], 0.2, 1e-12), "{center:?}");
        assert!(close(size[0], 0.6, 1e-12) && close(size[1], 0.4, 1e-12), "{size:?}");
        assert!(close(yaw, 0.3, 1e-12), "{yaw}");
    }

    /// Fixed joints compose: two joint origins and the collision origin place the box.
    #[test]
    fn box_through_fixed_joints_composes_origins() {
        // base_link -> a (fixed, +1 m x, yaw 0.5) -> b (fixed, +0.5 m along a's x, yaw 0.25);
        // the collision origin adds 0.2 m along b's x.
        let p = pieces(&robot(
            "<link name=\"base_link\"/>\
             <link name=\"a\"/>\
             <link name=\"b\"><collision><origin xyz=\"0.2 0 0.1\"/>\
               <geometry><box size=\"0.4 0.2 0.1\"/></geometry></collision></link>\
             <joint name=\"ja\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"a\"/>\
               <origin xyz=\"1 0 0\" rpy=\"0 0 0.5\"/></joint>\
             <joint name=\"jb\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\
               <origin xyz=\"0.5 0 0\" rpy=\"0 0 0.25\"/></joint>",
        ));
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        let cx = 1.0 + 0.5 * 0.5f64.cos() + 0.2 * 0.75f64.cos();
        let cy = 0.5 * 0.5f64.sin() + 0.2 * 0.75f64.sin();
        assert!(close(center[0], cx, 1e-12) && close(center[1], cy, 1e-12), "{center:?}");
        assert!(close(size[0], 0.4, 1e-12) && close(size[1], 0.2, 1e-12), "{size:?}");
        assert!(close(yaw, 0.75, 1e-12), "{yaw}");
    }

    /// A box with another axis vertical is still a rectangle, of its two horizontal sides.
    #[test]
    fn box_rolled_a_quarter_turn_is_a_rectangle_with_swapped_sides() {
        // Roll π/2: the box's y axis (2 m) becomes vertical, its z axis (3 m) lies along -y.
        let p = pieces(&one_collision("xyz=\"1 0 0\" rpy=\"1.5707963267948966 0 0\"", "<box size=\"1 2 3\"/>"));
        assert!(matches!(p[0], FootprintShape::Rectangle { .. }), "{p:?}");
        let want = [[0.5, -1.5], [0.5, 1.5], [1.5, -1.5], [1.5, 1.5]];
        assert_same_points(&sorted_outline(&p[0]), &want, 1e-12);
        // And pitched a quarter turn plus yawed: x vertical, y and z in the plane.
        let p = pieces(&one_collision("rpy=\"0 1.5707963267948966 0.4\"", "<box size=\"1 2 3\"/>"));
        let FootprintShape::Rectangle { size, .. } = p[0] else { panic!("{p:?}") };
        let mut s = size;
        s.sort_by(Real::total_cmp);
        assert!(close(s[0], 2.0, 1e-12) && close(s[1], 3.0, 1e-12), "{size:?}");
    }

    /// A tilted box projects to a hexagon whose area matches the closed form Σ |n_k|·face_k.
    #[test]
    fn tilted_box_is_the_exact_hull_of_its_projected_corners() {
        let (sx, sy, sz): (Real, Real, Real) = (0.6, 0.4, 0.2);
        let (roll, pitch, yaw): (Real, Real, Real) = (0.3, 0.2, 0.1);
        let p = pieces(&one_collision(
            &format!("xyz=\"0.5 -0.25 1\" rpy=\"{roll} {pitch} {yaw}\""),
            &format!("<box size=\"{sx} {sy} {sz}\"/>"),
        ));
        let FootprintShape::ConvexPolygon { vertices } = &p[0] else { panic!("{p:?}") };
        // The projected area of a box is Σ |n_k| · (area of the face normal to axis k), with n
        // the ground normal in the box frame: an independent check of the hull.
        let rot = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
        let n = rot.inverse() * Vector3::z();
        let want = n.x.abs() * sy * sz + n.y.abs() * sx * sz + n.z.abs() * sx * sy;
        assert!(close(signed_area(vertices), want, 1e-12), "{} vs {want}", signed_area(vertices));
        assert!(signed_area(vertices) > 0.0, "counter-clockwise");
        let mean_x = vertices.iter().map(|v| v[0]).sum::<Real>() / vertices.len() as Real;
        assert!(close(mean_x, 0.5, 0.3));
    }

    /// Round shapes seen from above are discs of their radius.
    #[test]
    fn vertical_cylinder_and_sphere_are_discs() {
        let p = pieces(&one_collision("xyz=\"0.1 -0.2 0.5\"", "<cylinder radius=\"0.3\" length=\"0.25\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.1, -0.2], radius: 0.3 }]);
        let p = pieces(&one_collision("xyz=\"0 0.4 0.5\" rpy=\"0.3 0.2 0.1\"", "<sphere radius=\"0.2\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.0, 0.4], radius: 0.2 }]);
    }

    /// A wheel is a 2r × length rectangle, also when written with the rounded `rpy="1.5708 0 0"`.
    #[test]
    fn horizontal_wheel_cylinder_is_a_2r_by_length_rectangle() {
        // A wheel welded to the root, axis along y: 2r along x, length along y.
        let wheel = |rpy: &str| {
            robot(&format!(
                "<link name=\"base_link\"/>\
                 <link name=\"wheel\"><collision><geometry>\
                   <cylinder radius=\"0.1\" length=\"0.05\"/></geometry></collision></link>\
                 <joint name=\"w\" type=\"fixed\"><parent link=\"base_link\"/>\
                   <child link=\"wheel\"/><origin xyz=\"0.3 0.2 0.1\" rpy=\"{rpy}\"/></joint>"
            ))
        };
        let p = pieces(&wheel("1.5707963267948966 0 0"));
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.3, 1e-12) && close(center[1], 0.2, 1e-12), "{center:?}");
        assert!(close(size[0], 0.2, 1e-12) && close(size[1], 0.05, 1e-12), "{size:?}");
        assert!(close(yaw, 0.0, 1e-12), "{yaw}");
        // rpy="1.5708 0 0" is not exact: still a rectangle, 2r exactly across and a covering
        // width along the axis, larger by 2r·|cos 1.5708| ≈ 7e-7 m.
        let p = pieces(&wheel("1.5708 0 0"));
        let FootprintShape::Rectangle { size, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(size[0], 0.2, 1e-12), "{size:?}");
        assert!(size[1] >= 0.05 && size[1] < 0.05 + 1e-6, "{size:?}");
        // The same wheel yawed by 0.4: the rectangle turns with it.
        let p = pieces(&wheel("1.5707963267948966 0 0.4"));
        let FootprintShape::Rectangle { yaw, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(yaw, 0.4, 1e-12), "{yaw}");
    }

    /// A tilted cylinder's polygon contains 2,000 points of its true end circles, and is only
    /// as much larger as the circumscribing 32-gons make it.
    #[test]
    fn tilted_cylinder_hull_covers_the_exact_projection() {
        let (r, len, roll): (Real, Real, Real) = (0.2, 0.6, 0.7);
        let p = pieces(&one_collision(
            &format!("xyz=\"1 2 0\" rpy=\"{roll} 0 0\""),
            &format!("<cylinder radius=\"{r}\" length=\"{len}\"/>"),
        ));
        let FootprintShape::ConvexPolygon { vertices } = &p[0] else { panic!("{p:?}") };
        // Axis in the y-z plane: a = (0, -sin roll, cos roll). Sample the true end circles.
        let a = Vector3::new(0.0, -roll.sin(), roll.cos());
        let (u, v) = (Vector3::x(), a.cross(&Vector3::x()));
        let o = Vector3::new(1.0, 2.0, 0.0);
        let mut max_y: Real = 0.0;
        for end in [-0.5, 0.5] {
            for i in 0..1000 {
                let t = i as Real * TAU / 1000.0;
                let q = o + a * (end * len) + (u * t.cos() + v * t.sin()) * r;
                assert!(inside(vertices, [q.x, q.y], 1e-12), "{q:?} not covered");
                max_y = max_y.max(q.y);
            }
        }
        // Not much bigger than needed: the 32-gon circumscribes each circle.
        let top = vertices.iter().map(|p| p[1]).fold(Real::NEG_INFINITY, Real::max);
        let slack = r * (1.0 / (PI / 32.0).cos() - 1.0);
        assert!(top >= max_y && top <= max_y + slack + 1e-12, "{top} vs {max_y}");
    }

    /// A vertical capsule is a disc; a lying one is a rectangle and two end discs.
    #[test]
    fn capsules_are_discs_or_exact_stadiums() {
        let p = pieces(&one_collision("", "<capsule radius=\"0.2\" length=\"1.0\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.0, 0.0], radius: 0.2 }]);
        // Pitch π/2 lays the capsule's z axis along x.
        let p = pieces(&one_collision(
            "xyz=\"0.5 0 0.2\" rpy=\"0 1.5707963267948966 0\"",
            "<capsule radius=\"0.2\" length=\"1.0\"/>",
        ));
        assert_eq!(p.len(), 3, "{p:?}");
        let FootprintShape::Rectangle { center, size, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.5, 1e-12) && close(center[1], 0.0, 1e-12));
        assert!(close(size[0], 1.0, 1e-12) && close(size[1], 0.4, 1e-12), "{size:?}");
        let discs: Vec<[Real; 2]> = p[1..]
            .iter()
            .map(|d| match d {
                FootprintShape::Disc { center, radius } => {
                    assert_eq!(*radius, 0.2);
                    *center
                }
                other => panic!("{other:?}"),
            })
            .collect();
        let mut xs: Vec<Real> = discs.iter().map(|c| c[0]).collect();
        xs.sort_by(Real::total_cmp);
        assert!(close(xs[0], 0.0, 1e-12) && close(xs[1], 1.0, 1e-12), "{discs:?}");
    }
}
