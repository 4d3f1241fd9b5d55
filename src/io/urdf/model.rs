//! The robot model: links, joints and their geometry, read from the validated XML tree.
//!
//! [`Model::new`] turns the `<link>` and `<joint>` elements into plain structs with nalgebra
//! poses, so the later stages (the [`super::tree`], the [`super::footprint`] and the
//! [`super::curvature`] limit) never parse text. It runs after [`super::validate`], so it reads
//! numbers without checking them again; a value it cannot read becomes NaN, which every later
//! check refuses, rather than a panic.
//!
//! Conventions are URDF's:
//!
//! - an `<origin xyz="x y z" rpy="r p y"/>` is a translation (m) and a rotation (rad) about the
//!   *fixed* axes X, then Y, then Z, i.e. R = Rz(yaw)·Ry(pitch)·Rx(roll); `quat_xyzw` (a
//!   common extension) replaces `rpy` when given and non-zero;
//! - boxes are centred on their frame, cylinders and capsules lie along their frame's z axis;
//! - a joint's `<axis>` is in the joint frame, `1 0 0` when absent; a missing `<limit>` bound is
//!   kept as `None` here (URDF parsers read it as 0, which hides a missing steering limit).

use super::xml::element_children;
use crate::error::Result;
use crate::geometry::Real;
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use roxmltree::Node;

/// A shape in its own frame (URDF conventions: boxes centred, cylinders and capsules along z),
/// sizes in m.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Shape {
    /// A box of full size x, y, z.
    Box([Real; 3]),
    /// A sphere of this radius.
    Sphere(Real),
    /// A cylinder along z, centred: `length` is the full height.
    Cylinder {
        /// Radius, m.
        radius: Real,
        /// Full length along z, m.
        length: Real,
    },
    /// A capsule along z: a cylinder of `length` with a hemisphere of `radius` on each end.
    Capsule {
        /// Radius, m.
        radius: Real,
        /// Length of the cylindrical part along z, m.
        length: Real,
    },
    /// A `<mesh>` as written, not yet read: its `filename`, its `scale`, and the byte offset of
    /// the element in the URDF (for error locations).
    Mesh {
        /// The `filename` attribute as written (`package://…`, `file://…` or a relative path).
        filename: String,
        /// The `scale` attribute, 1 1 1 when absent.
        scale: [Real; 3],
        /// Byte offset of the `<mesh>` element in the URDF text.
        at: usize,
    },
    /// A mesh once read: its vertices, scaled, in the geometry's frame. Its convex hull stands for
    /// it, which is exact for the planar outline (the hull of the projected vertices).
    Hull(std::sync::Arc<Vec<Point3<Real>>>),
}

/// One `<collision>` or `<visual>`: its origin in the link frame and its shape.
pub(super) struct Geom {
    /// Pose of the shape's frame in the link frame (the element's `<origin>`).
    pub(super) origin: Isometry3<Real>,
    /// The shape.
    pub(super) shape: Shape,
}

/// A `<link>`: its name, its element (for error locations) and its geometry.
pub(super) struct LinkM<'a, 'i> {
    /// The `name` attribute.
    pub(super) name: &'a str,
    /// The `<link>` element.
    pub(super) node: Node<'a, 'i>,
    /// Its `<collision>` geometry, in document order.
    pub(super) collisions: Vec<Geom>,
    /// Visual geometry that parses (only used, and then validated, without any collision).
    pub(super) visuals: Vec<Geom>,
}

/// A joint's `type`. Only `fixed`, `revolute` and `continuous` joints can carry geometry into
/// the footprint; the others move it (see [`super::footprint`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum JointKind {
    /// Turns about its axis within `<limit lower upper>`.
    Revolute,
    /// Turns about its axis without limits.
    Continuous,
    /// Slides along its axis.
    Prismatic,
    /// Does not move.
    Fixed,
    /// Moves freely in 3-D.
    Floating,
    /// Moves in the plane normal to its axis.
    Planar,
    /// Turns freely about its origin (a ball joint).
    Spherical,
}

/// A `<joint>`, with its frame and limits as written.
pub(super) struct JointM<'a, 'i> {
    /// The `name` attribute.
    pub(super) name: &'a str,
    /// The `<joint>` element.
    pub(super) node: Node<'a, 'i>,
    /// Its type.
    pub(super) kind: JointKind,
    /// The parent link's name.
    pub(super) parent: &'a str,
    /// The child link's name.
    pub(super) child: &'a str,
    /// The joint frame in the parent link's frame (its `<origin>`).
    pub(super) origin: Isometry3<Real>,
    /// The axis in the joint frame, not normalised (`1 0 0` when absent, as URDF says).
    pub(super) axis: Vector3<Real>,
    /// `<limit lower>` as written, rad (URDF reads a missing bound as 0).
    pub(super) lower: Option<Real>,
    /// `<limit upper>` as written, rad.
    pub(super) upper: Option<Real>,
}

/// The whitespace-separated numbers of attribute `attr`, NaN for any that does not parse (which
/// [`super::validate`] has refused already where it matters); `None` when the attribute is absent.
fn numbers(node: Node, attr: &str) -> Option<Vec<Real>> {
    node.attribute(attr).map(|v| v.split_whitespace().map(|t| t.parse::<Real>().unwrap_or(Real::NAN)).collect())
}

/// Three numbers of attribute `attr`, or `default` when it is absent or not three numbers.
fn vec3(node: Node, attr: &str, default: [Real; 3]) -> [Real; 3] {
    match numbers(node, attr).as_deref() {
        Some(&[a, b, c]) => [a, b, c],
        _ => default,
    }
}

/// An `<origin>` (xyz, then rpy as fixed-axis roll, pitch, yaw; or `quat_xyzw`).
pub(super) fn origin_of(parent: Node) -> Isometry3<Real> {
    let Some(o) = element_children(parent).find(|c| c.has_tag_name("origin")) else {
        return Isometry3::identity();
    };
    let [x, y, z] = vec3(o, "xyz", [0.0; 3]);
    let rotation = match numbers(o, "quat_xyzw").as_deref() {
        Some(&[qx, qy, qz, qw]) if (qx * qx + qy * qy + qz * qz + qw * qw) > 0.0 => {
            UnitQuaternion::from_quaternion(Quaternion::new(qw, qx, qy, qz))
        }
        _ => {
            let [roll, pitch, yaw] = vec3(o, "rpy", [0.0; 3]);
            // nalgebra applies roll about X, then pitch about Y, then yaw about Z, all about
            // fixed axes: R = Rz(yaw)·Ry(pitch)·Rx(roll), exactly URDF's rpy.
            UnitQuaternion::from_euler_angles(roll, pitch, yaw)
        }
    };
    Isometry3::from_parts(Translation3::new(x, y, z), rotation)
}

/// The shape of a `<collision>` or `<visual>`, if it has exactly one known shape element.
fn geom_of(part: Node) -> Option<Geom> {
    let geometry = element_children(part).find(|c| c.has_tag_name("geometry"))?;
    let shapes: Vec<Node> = element_children(geometry)
        .filter(|n| matches!(n.tag_name().name(), "box" | "sphere" | "cylinder" | "capsule" | "mesh"))
        .collect();
    let [s] = shapes[..] else { return None };
    let one = |attr: &str| numbers(s, attr).and_then(|v| (v.len() == 1).then(|| v[0]));
    let shape = match s.tag_name().name() {
        "box" => Shape::Box(vec3(s, "size", [Real::NAN; 3])),
        "sphere" => Shape::Sphere(one("radius")?),
        "cylinder" => Shape::Cylinder { radius: one("radius")?, length: one("length")? },
        "capsule" => Shape::Capsule { radius: one("radius")?, length: one("length")? },
        _ => Shape::Mesh {
            filename: s.attribute("filename")?.to_string(),
            scale: vec3(s, "scale", [1.0; 3]),
            at: s.range().start,
        },
    };
    Some(Geom { origin: origin_of(part), shape })
}

/// All links and joints of a robot, in document order (indices into these vectors name links
/// and joints everywhere else in the loader).
pub(super) struct Model<'a, 'i> {
    /// The `<link>` elements.
    pub(super) links: Vec<LinkM<'a, 'i>>,
    /// The `<joint>` elements.
    pub(super) joints: Vec<JointM<'a, 'i>>,
}

impl<'a, 'i> Model<'a, 'i> {
    /// Reads links and joints from a tree that [`super::validate::validate`] accepted.
    pub(super) fn new(root: Node<'a, 'i>) -> Result<Self> {
        let mut links = Vec::new();
        let mut joints = Vec::new();
        for node in element_children(root) {
            match node.tag_name().name() {
                "link" => links.push(link_of(node)),
                "joint" => joints.push(joint_of(node)),
                _ => {}
            }
        }
        Ok(Model { links, joints })
    }
}

/// A `<link>` element with the geometry of its `<collision>` and `<visual>` children.
fn link_of<'a, 'i>(node: Node<'a, 'i>) -> LinkM<'a, 'i> {
    let parts =
        |tag: &str| element_children(node).filter(|c| c.has_tag_name(tag)).filter_map(geom_of).collect::<Vec<_>>();
    LinkM {
        name: node.attribute("name").unwrap_or_default(),
        node,
        collisions: parts("collision"),
        visuals: parts("visual"),
    }
}

/// A `<joint>` element: type, ends, origin, axis and limit bounds.
fn joint_of<'a, 'i>(node: Node<'a, 'i>) -> JointM<'a, 'i> {
    let kind = match node.attribute("type").unwrap_or_default() {
        "revolute" => JointKind::Revolute,
        "continuous" => JointKind::Continuous,
        "prismatic" => JointKind::Prismatic,
        "fixed" => JointKind::Fixed,
        "floating" => JointKind::Floating,
        "planar" => JointKind::Planar,
        _ => JointKind::Spherical,
    };
    let end = |tag: &str| {
        element_children(node).find(|c| c.has_tag_name(tag)).and_then(|c| c.attribute("link")).unwrap_or_default()
    };
    let axis = element_children(node)
        .find(|c| c.has_tag_name("axis"))
        .map_or([1.0, 0.0, 0.0], |a| vec3(a, "xyz", [1.0, 0.0, 0.0]));
    let limit = element_children(node).find(|c| c.has_tag_name("limit"));
    let bound = |attr: &str| limit.and_then(|l| numbers(l, attr)).and_then(|v| v.first().copied());
    JointM {
        name: node.attribute("name").unwrap_or_default(),
        node,
        kind,
        parent: end("parent"),
        child: end("child"),
        origin: origin_of(node),
        axis: Vector3::from(axis),
        lower: bound("lower"),
        upper: bound("upper"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// URDF's rpy is roll about X, then pitch about Y, then yaw about Z, all about the fixed
    /// axes: R = Rz·Ry·Rx, checked against rotations built one axis at a time.
    #[test]
    fn rpy_is_fixed_axis_roll_pitch_yaw() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let xml = format!("<joint><origin xyz=\"1 2 3\" rpy=\"{r} {p} {y}\"/></joint>");
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let pose = origin_of(doc.root_element());
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), p);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), y);
        let want = rz * ry * rx;
        let got = pose.rotation.to_rotation_matrix();
        assert!((got.matrix() - want.matrix()).abs().max() < 1e-15);
        assert_eq!(pose.translation.vector, Vector3::new(1.0, 2.0, 3.0));
    }
}
