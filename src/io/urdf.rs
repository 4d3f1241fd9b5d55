//! URDF robots: a footprint from collision geometry and a curvature limit.
//!
//! # Footprint
//!
//! The footprint is built from the `<collision>` geometry of the **root link** (the one link that
//! is no joint's child, `base_link` by convention) and of every link attached to it through
//! `fixed` joints, transitively. Links behind any other joint (wheels on `continuous` joints,
//! steering knuckles, arms) are left out: they move, and a wheel normally sits inside the chassis
//! outline anyway. Visual geometry is ignored.
//!
//! Each collision shape is placed by composing the joint origins and the collision `<origin>`
//! (xyz, then rpy as fixed-axis roll about X, pitch about Y, yaw about Z) and is projected along
//! the root link's z axis onto its x-y plane. The footprint is the **union** of the projected
//! pieces (not their convex hull), in the root link's frame:
//!
//! | geometry | projection |
//! |---|---|
//! | box with one axis vertical | `Rectangle` |
//! | tilted box | `ConvexPolygon`: hull of the 8 projected corners (exact) |
//! | sphere | `Disc` (exact) |
//! | vertical cylinder | `Disc` |
//! | horizontal cylinder (a wheel) | `Rectangle`, 2r across the axis × length along it |
//! | tilted cylinder | `ConvexPolygon`: hull of the two end circles, each as a 32-gon *circumscribing* the circle (covering) |
//! | capsule | vertical: `Disc`; otherwise `Rectangle` + two end `Disc`s (an exact stadium) |
//! | mesh | [`Error::UnsupportedGeometry`] |
//!
//! "Vertical" and "horizontal" allow an axis tilt of up to 0.01 rad (about 0.57°), because real
//! files write `rpy="1.5708 0 0"` or even `1.57`. Snapped shapes are still *covering*: a snapped
//! rectangle is the exact bounding rectangle of the tilted shape's projection in that frame, and
//! a snapped disc grows by the tilt's horizontal offset. A planner can under-estimate clearance
//! by a hair that way, but never over-estimate it. With exact axes (`rpy="1.5707963267948966 0 0"`)
//! every row of the table above except the tilted cylinder is exact.
//!
//! A robot with no collision geometry in those links is a point robot ([`Footprint::point`]).
//!
//! # Curvature limit
//!
//! In this order:
//!
//! 1. **Explicit**: a robot-level extension element, which urdf-rs drops and which is therefore
//!    read in a second pass over the XML:
//!    ```xml
//!    <planner><max_curvature value="1.0"/></planner>          <!-- 1/m -->
//!    <planner><min_turning_radius value="1.0"/></planner>     <!-- m, κ = 1/R -->
//!    ```
//! 2. **Ackermann**: κ_max = tan(δ_max) / L (bicycle model, reference point on the rear axle).
//!    - A *wheel joint* is a `continuous` joint whose axis, composed with every origin from the
//!      root at zero joint positions, is horizontal (|z| ≤ 0.1, tolerating camber), or a
//!      `revolute` joint with such an axis and a range of at least a full turn (a wheel written
//!      as a revolute joint with huge limits).
//!    - A *steering joint* is a `revolute` joint whose composed axis is vertical (|z| > 0.99)
//!      **and that carries at least one wheel joint below it**. The second condition keeps a
//!      lidar pan joint or a turret from being taken for steering. The `axis` attribute alone is
//!      not enough: the gz_ros2_control demo writes `rpy="1.57 0 0"` with `axis="0 1 0"`.
//!    - The *rear wheels* are the wheel joints with no vertical-axis `revolute` or `continuous`
//!      joint above them, i.e. neither steered wheels nor casters.
//!    - L = mean x of the steering joint origins − mean x of the rear wheel joint origins, in the
//!      root frame; it must be positive (rear-wheel steering is not supported).
//!    - δ_max = min(|lower|, |upper|) of each steering joint's `<limit>`, then the minimum over the
//!      steering joints. The `<limit>` must be present with both bounds (urdf-rs silently reads a
//!      missing one as 0/0), with lower < 0 < upper, and δ_max below π/2 − 0.01 rad: the common
//!      placeholder `±1.57` would otherwise give tan δ ≈ 1256, a turning radius of millimetres.
//!
//!    When the URDF limit is the inner wheel's of a true Ackermann linkage, the centre-line limit
//!    is slightly lower, 1/(L/tan δ + W/2); slimepath follows the bicycle model, as Nav2 and
//!    ros2_controllers do. The bicycle model also assumes the root link sits on the rear axle
//!    (Nav2's convention for car-like robots); put it there.
//! 3. Otherwise **unconstrained** (`max_curvature: None`), which [`describe`] says.
//!
//! # Errors
//!
//! Loading never panics. The XML is parsed with roxmltree first, so syntax errors carry a line
//! and column; numbers, names and required elements are then checked in that tree, so content
//! errors name the link, joint or attribute and where it is; only then is the text handed to
//! urdf-rs, whose own errors ("invalid float literal") carry no context. xacro input is refused
//! with the command that expands it; urdf-rs's `read_urdf_or_xacro` and `expand_package_path`
//! are never called, because they shell out to ROS tools or panic without ROS.

use crate::error::{Error, Location, Result};
use crate::geometry::Real;
use crate::robot::{CurvatureSource, Footprint, FootprintShape, Robot};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use roxmltree::Node;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::path::{Path, PathBuf};

/// Largest horizontal (resp. vertical) component of a unit axis that still counts as vertical
/// (resp. horizontal) when projecting collision shapes: about 0.57°. See the module docs.
const SNAP: Real = 0.01;

/// A steering axis is vertical when the z component of its unit axis exceeds this.
const STEERING_AXIS_MIN_Z: Real = 0.99;

/// A wheel axis is horizontal when the z component of its unit axis is at most this (≈ 5.7°).
const WHEEL_AXIS_MAX_Z: Real = 0.1;

/// Steering limits at or above this are rejected (see the module docs).
const MAX_STEERING: Real = FRAC_PI_2 - 0.01;

/// Points per end circle when projecting a tilted cylinder.
const CIRCLE_SAMPLES: usize = 32;

/// Options for URDF loading.
#[derive(Debug, Clone, Default)]
pub struct UrdfOptions {
    /// `package://NAME/...` resolution: (NAME, directory). Meshes are not supported, so this only
    /// makes the mesh error message point at the right file.
    pub package_paths: Vec<(String, PathBuf)>,
}

/// Loads a robot from a URDF file with default options.
pub fn load_robot(path: &Path) -> Result<Robot> {
    load_robot_with(path, &UrdfOptions::default())
}

/// Loads a robot from a URDF file.
///
/// A file that is not UTF-8 (e.g. binary garbage) is a syntax error at the first bad byte.
pub fn load_robot_with(path: &Path, options: &UrdfOptions) -> Result<Robot> {
    let bytes = std::fs::read(path).map_err(|source| Error::Read { path: path.to_path_buf(), source })?;
    let text = match String::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) => {
            let valid = e.utf8_error().valid_up_to();
            // The prefix is valid UTF-8 by definition; the fallback only avoids an unwrap.
            let prefix = std::str::from_utf8(&e.as_bytes()[..valid]).unwrap_or_default();
            return Err(Error::Syntax {
                path: path.to_path_buf(),
                location: Some(location_at(prefix, prefix.len())),
                message: format!("not a text file: invalid UTF-8 at byte {valid} (a URDF is UTF-8 XML)"),
            });
        }
    };
    parse_robot(&text, path, options)
}

/// Parses a robot from URDF text; `path` is used only in messages.
pub fn parse_robot(text: &str, path: &Path, options: &UrdfOptions) -> Result<Robot> {
    // Editors on Windows write a byte-order mark; it is not part of the XML.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    reject_xacro(text, path)?;
    if text.trim().is_empty() {
        return Err(Error::Syntax {
            path: path.to_path_buf(),
            location: Some(Location { line: 1, column: 1 }),
            message: "empty file: expected a URDF <robot> element".into(),
        });
    }
    let doc = roxmltree::Document::parse(text).map_err(|e| syntax_error(text, path, &e))?;
    let ctx = Ctx { path, doc: &doc };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ctx.invalid(
            root,
            "<robot>",
            format!("the root element is <{}>, expected <robot>", root.tag_name().name()),
        ));
    }
    validate(&ctx, root)?;
    // The tree is known to be well-formed and its numbers valid, so what urdf-rs still rejects is
    // structural and rare; its message has no context, so add ours.
    let urdf = urdf_rs::read_from_string(text)
        .map_err(|e| ctx.invalid(root, "robot", format!("urdf-rs could not read the robot description: {e}")))?;
    let tree = Tree::new(&ctx, &urdf)?;
    let footprint = footprint(&ctx, &urdf, &tree, options)?;
    let (max_curvature, curvature_source) = match planner_limit(&ctx, root)? {
        Some(k) => (Some(k), CurvatureSource::Explicit),
        None => match ackermann(&ctx, &urdf, &tree)? {
            Some((k, wheelbase, max_steering_angle)) => {
                (Some(k), CurvatureSource::Ackermann { wheelbase, max_steering_angle })
            }
            None => (None, CurvatureSource::Unconstrained),
        },
    };
    let name = if urdf.name.is_empty() {
        path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default()
    } else {
        urdf.name.clone()
    };
    Ok(Robot { name, footprint, max_curvature, curvature_source })
}

/// A one-line human summary of a robot: its footprint and its curvature limit with the source.
///
/// For `robots/ackermann-car.urdf`: `ackermann_car: footprint 2 pieces (1 rectangle, 1 disc),
/// circumradius 1.092 m; κ_max 0.607 /m (R_min 1.647 m) from Ackermann steering (wheelbase
/// 0.900 m, δ_max 0.500 rad)`. Without a limit the second half reads `curvature unconstrained:
/// no <planner> limit and no steering joints`.
pub fn describe(robot: &Robot) -> String {
    let pieces = robot.footprint.pieces();
    let footprint = if pieces.is_empty() {
        "point footprint".to_string()
    } else {
        let count = |f: fn(&FootprintShape) -> bool| pieces.iter().filter(|p| f(p)).count();
        let kinds: Vec<String> = [
            (count(|p| matches!(p, FootprintShape::Rectangle { .. })), "rectangle"),
            (count(|p| matches!(p, FootprintShape::Disc { .. })), "disc"),
            (count(|p| matches!(p, FootprintShape::ConvexPolygon { .. })), "polygon"),
        ]
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, kind)| format!("{n} {kind}{}", if *n == 1 { "" } else { "s" }))
        .collect();
        format!(
            "footprint {} piece{} ({}), circumradius {:.3} m",
            pieces.len(),
            if pieces.len() == 1 { "" } else { "s" },
            kinds.join(", "),
            robot.footprint.circumradius()
        )
    };
    let curvature = match (robot.max_curvature, &robot.curvature_source) {
        (None, _) => "curvature unconstrained: no <planner> limit and no steering joints".to_string(),
        (Some(k), source) => {
            let from = match source {
                CurvatureSource::Explicit => "from <planner> in the URDF".to_string(),
                CurvatureSource::Ackermann { wheelbase, max_steering_angle } => format!(
                    "from Ackermann steering (wheelbase {wheelbase:.3} m, \
                     δ_max {max_steering_angle:.3} rad)"
                ),
                CurvatureSource::Override => "set by override".to_string(),
                CurvatureSource::Unconstrained => "(source unknown)".to_string(),
            };
            format!("κ_max {k:.3} /m (R_min {:.3} m) {from}", 1.0 / k)
        }
    };
    format!("{}: {footprint}; {curvature}", robot.name)
}

// ------------------------------------------------------------------------------------------------
// Input checks before any parsing.

/// Refuses xacro input. Expanded URDFs often keep a stray `xmlns:xacro` declaration, so only the
/// extension, xacro elements (`<xacro:`) and, later, `${…}` substitutions count; a bare namespace
/// declaration does not.
fn reject_xacro(text: &str, path: &Path) -> Result<()> {
    let by_name = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("xacro"));
    let element = text.find("<xacro:");
    if by_name || element.is_some() {
        return Err(Error::Invalid {
            path: path.to_path_buf(),
            location: element.map(|at| location_at(text, at)),
            item: "xacro".into(),
            message: xacro_message(path),
        });
    }
    Ok(())
}

fn xacro_message(path: &Path) -> String {
    format!("xacro files must be expanded first: run `xacro {} > robot.urdf` and load robot.urdf", path.display())
}

/// 1-based line and column (in characters) of byte offset `at` in `text`.
fn location_at(text: &str, at: usize) -> Location {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Location { line, column: before[line_start..].chars().count() + 1 }
}

fn syntax_error(text: &str, path: &Path, e: &roxmltree::Error) -> Error {
    let pos = e.pos();
    // roxmltree puts a truncated file's error at 1:1; the end of the text is where it stopped.
    let location = match e {
        roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode => {
            location_at(text, text.trim_end().len())
        }
        _ => Location { line: pos.row as usize, column: pos.col as usize },
    };
    let message = e.to_string();
    // roxmltree appends " at ROW:COL", which the error's location already says.
    let suffix = format!(" at {}:{}", pos.row, pos.col);
    let message = message.strip_suffix(&suffix).map(str::to_string).unwrap_or(message);
    Error::Syntax { path: path.to_path_buf(), location: Some(location), message }
}

/// The file and its XML tree, for errors with locations.
struct Ctx<'a, 'input> {
    path: &'a Path,
    doc: &'a roxmltree::Document<'input>,
}

impl<'a, 'i> Ctx<'a, 'i> {
    fn location(&self, node: Node) -> Location {
        let pos = self.doc.text_pos_at(node.range().start);
        Location { line: pos.row as usize, column: pos.col as usize }
    }

    fn invalid(&self, node: Node, item: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Invalid {
            path: self.path.to_path_buf(),
            location: Some(self.location(node)),
            item: item.into(),
            message: message.into(),
        }
    }

    /// The `<link>` or `<joint>` element child of `<robot>` with this name.
    fn named(&self, tag: &str, name: &str) -> Option<Node<'a, 'i>> {
        self.doc
            .root_element()
            .children()
            .find(|n| n.is_element() && n.tag_name().name() == tag && n.attribute("name") == Some(name))
    }
}

// ------------------------------------------------------------------------------------------------
// Validation of the XML tree, so urdf-rs never sees what it would reject without context (or,
// worse, accept: its vectors skip unparsable tokens, so `xyz="1 x 2 3"` reads as 1 2 3).

const JOINT_TYPES: [&str; 7] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "spherical"];

/// How an attribute's numbers are checked.
#[derive(Clone, Copy, PartialEq)]
enum Num {
    /// Any finite number.
    Finite,
    /// A finite number > 0 (collision sizes).
    Positive,
    /// Any number but NaN (joint limits may be `inf`).
    NotNan,
}

fn validate(ctx: &Ctx, root: Node) -> Result<()> {
    for node in root.descendants().filter(Node::is_element) {
        for attr in node.attributes() {
            if attr.value().contains("${") {
                return Err(ctx.invalid(
                    node,
                    "xacro",
                    format!(
                        "attribute {}=\"{}\" is a xacro substitution; {}",
                        attr.name(),
                        attr.value(),
                        xacro_message(ctx.path)
                    ),
                ));
            }
        }
    }
    let version = root
        .attribute("version")
        .and_then(|v| v.trim().split_once('.'))
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .unwrap_or((1, 0));
    let mut has_link = false;
    for child in root.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "link" => {
                has_link = true;
                validate_link(ctx, child)?;
            }
            "joint" => validate_joint(ctx, child, version)?,
            _ => {}
        }
    }
    if !has_link {
        return Err(ctx.invalid(root, "robot", "no <link> elements: a robot needs at least one link"));
    }
    Ok(())
}

fn required_name<'a>(ctx: &Ctx, node: Node<'a, '_>, tag: &str) -> Result<&'a str> {
    match node.attribute("name") {
        Some(name) if !name.trim().is_empty() => Ok(name),
        _ => Err(ctx.invalid(node, format!("<{tag}>"), format!("a <{tag}> needs a name attribute"))),
    }
}

/// Checks that attribute `attr` of `node` holds `count` numbers of kind `kind`; `required` says
/// whether it may be absent.
fn check_numbers(
    ctx: &Ctx,
    node: Node,
    owner: &str,
    attr: &str,
    count: usize,
    kind: Num,
    required: bool,
) -> Result<()> {
    let item = || format!("{owner} <{}> {attr}", node.tag_name().name());
    let Some(value) = node.attribute(attr) else {
        return if required {
            Err(ctx.invalid(node, item(), format!("missing required attribute {attr}")))
        } else {
            Ok(())
        };
    };
    let numbers: Vec<Option<f64>> = value.split_whitespace().map(|t| t.parse::<f64>().ok()).collect();
    let what = if count == 1 { "a number".to_string() } else { format!("{count} numbers") };
    if numbers.len() != count || numbers.iter().any(Option::is_none) {
        return Err(ctx.invalid(node, item(), format!("\"{value}\" is not {what}")));
    }
    let ok = |x: f64| match kind {
        Num::Finite => x.is_finite(),
        Num::Positive => x.is_finite() && x > 0.0,
        Num::NotNan => !x.is_nan(),
    };
    if !numbers.iter().flatten().all(|&x| ok(x)) {
        let must = match kind {
            Num::Finite => "finite",
            Num::Positive => "positive and finite",
            Num::NotNan => "a number, not NaN",
        };
        return Err(ctx.invalid(node, item(), format!("\"{value}\": must be {must}")));
    }
    Ok(())
}

fn check_origin(ctx: &Ctx, node: Node, owner: &str) -> Result<()> {
    check_numbers(ctx, node, owner, "xyz", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "rpy", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "quat_xyzw", 4, Num::Finite, false)
}

fn element_children<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(Node::is_element)
}

fn validate_link(ctx: &Ctx, link: Node) -> Result<()> {
    let owner = format!("link '{}'", required_name(ctx, link, "link")?);
    for part in element_children(link) {
        let tag = part.tag_name().name();
        match tag {
            "visual" | "collision" => {
                // Collision sizes must be positive: they become the footprint. Visual sizes are
                // only checked to be numbers, because urdf-rs parses them too.
                let kind = if tag == "collision" { Num::Positive } else { Num::Finite };
                let mut geometry = None;
                for c in element_children(part) {
                    match c.tag_name().name() {
                        "origin" => check_origin(ctx, c, &owner)?,
                        "geometry" => geometry = Some(c),
                        _ => {}
                    }
                }
                let Some(geometry) = geometry else {
                    return Err(ctx.invalid(part, format!("{owner} <{tag}>"), "missing <geometry>"));
                };
                let shapes: Vec<Node> = element_children(geometry).collect();
                let [shape] = shapes[..] else {
                    return Err(ctx.invalid(
                        geometry,
                        format!("{owner} <{tag}> <geometry>"),
                        format!("expected exactly one shape element, found {}", shapes.len()),
                    ));
                };
                match shape.tag_name().name() {
                    "box" => check_numbers(ctx, shape, &owner, "size", 3, kind, true)?,
                    "sphere" => check_numbers(ctx, shape, &owner, "radius", 1, kind, true)?,
                    "cylinder" | "capsule" => {
                        check_numbers(ctx, shape, &owner, "radius", 1, kind, true)?;
                        check_numbers(ctx, shape, &owner, "length", 1, kind, true)?;
                    }
                    "mesh" => {
                        if shape.attribute("filename").is_none() {
                            return Err(ctx.invalid(
                                shape,
                                format!("{owner} <mesh> filename"),
                                "missing required attribute filename",
                            ));
                        }
                        check_numbers(ctx, shape, &owner, "scale", 3, Num::Finite, false)?;
                    }
                    other => {
                        return Err(ctx.invalid(
                            shape,
                            format!("{owner} <{tag}> <geometry>"),
                            format!(
                                "unknown shape <{other}> (expected box, cylinder, sphere, \
                                 capsule or mesh)"
                            ),
                        ))
                    }
                }
                if tag == "visual" {
                    for color in part.descendants().filter(|n| n.has_tag_name("color")) {
                        check_numbers(ctx, color, &owner, "rgba", 4, Num::Finite, true)?;
                    }
                }
            }
            "inertial" => {
                let mut found = (false, false);
                for c in element_children(part) {
                    match c.tag_name().name() {
                        "origin" => check_origin(ctx, c, &owner)?,
                        "mass" => {
                            found.0 = true;
                            check_numbers(ctx, c, &owner, "value", 1, Num::Finite, true)?;
                        }
                        "inertia" => {
                            found.1 = true;
                            for a in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"] {
                                check_numbers(ctx, c, &owner, a, 1, Num::Finite, true)?;
                            }
                        }
                        _ => {}
                    }
                }
                if found != (true, true) {
                    return Err(ctx.invalid(
                        part,
                        format!("{owner} <inertial>"),
                        "an <inertial> needs both <mass> and <inertia>",
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn validate_joint(ctx: &Ctx, joint: Node, version: (u32, u32)) -> Result<()> {
    let owner = format!("joint '{}'", required_name(ctx, joint, "joint")?);
    match joint.attribute("type") {
        Some(t) if JOINT_TYPES.contains(&t) => {}
        Some(t) => {
            return Err(ctx.invalid(
                joint,
                format!("{owner} type"),
                format!("unknown joint type \"{t}\" (expected one of {})", JOINT_TYPES.join(", ")),
            ))
        }
        None => return Err(ctx.invalid(joint, format!("{owner} type"), "missing required attribute type")),
    }
    for end in ["parent", "child"] {
        let node = element_children(joint).find(|c| c.tag_name().name() == end);
        match node.and_then(|n| n.attribute("link")) {
            Some(l) if !l.trim().is_empty() => {}
            _ => {
                return Err(ctx.invalid(
                    node.unwrap_or(joint),
                    format!("{owner} <{end}>"),
                    format!("missing <{end} link=\"...\"/>"),
                ))
            }
        }
    }
    for c in element_children(joint) {
        match c.tag_name().name() {
            "origin" => check_origin(ctx, c, &owner)?,
            "axis" => check_numbers(ctx, c, &owner, "xyz", 3, Num::Finite, true)?,
            "limit" => {
                for a in ["lower", "upper", "effort", "acceleration", "deceleration", "jerk"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::NotNan, false)?;
                }
                // urdf-rs requires `velocity` before URDF 1.2 and defaults it to ∞ after.
                check_numbers(ctx, c, &owner, "velocity", 1, Num::NotNan, version < (1, 2))?;
            }
            "dynamics" => {
                for a in ["damping", "friction"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "calibration" => {
                for a in ["rising", "falling"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "mimic" => {
                if c.attribute("joint").is_none() {
                    return Err(ctx.invalid(c, format!("{owner} <mimic> joint"), "missing required attribute joint"));
                }
                for a in ["multiplier", "offset"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "safety_controller" => {
                for a in ["soft_lower_limit", "soft_upper_limit", "k_position"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::NotNan, false)?;
                }
                check_numbers(ctx, c, &owner, "k_velocity", 1, Num::NotNan, true)?;
            }
            _ => {}
        }
    }
    Ok(())
}

// ------------------------------------------------------------------------------------------------
// The kinematic tree at zero joint positions.

fn isometry(pose: &urdf_rs::Pose) -> Isometry3<Real> {
    let [x, y, z] = *pose.xyz;
    let [roll, pitch, yaw] = *pose.rpy;
    // nalgebra applies roll about X, then pitch about Y, then yaw about Z, all about fixed axes:
    // R = Rz(yaw)·Ry(pitch)·Rx(roll), exactly URDF's rpy.
    Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(roll, pitch, yaw))
}

struct Tree {
    /// Index of the root link in `urdf.links`.
    root: usize,
    /// Each link's frame in the root frame.
    link_frame: Vec<Isometry3<Real>>,
    /// Each joint's frame (its origin composed from the root) in the root frame.
    joint_frame: Vec<Isometry3<Real>>,
    /// Each link's parent joint.
    parent_joint: Vec<Option<usize>>,
    /// Each link's child joints.
    child_joints: Vec<Vec<usize>>,
    /// Each joint's parent link.
    joint_parent: Vec<usize>,
    /// Each joint's child link.
    joint_child: Vec<usize>,
}

impl Tree {
    fn new(ctx: &Ctx, urdf: &urdf_rs::Robot) -> Result<Tree> {
        let link_node = |name: &str| ctx.named("link", name).unwrap_or(ctx.doc.root_element());
        let joint_node = |name: &str| ctx.named("joint", name).unwrap_or(ctx.doc.root_element());
        let mut index = HashMap::new();
        for (i, link) in urdf.links.iter().enumerate() {
            if index.insert(link.name.as_str(), i).is_some() {
                let node = ctx
                    .doc
                    .root_element()
                    .children()
                    .filter(|n| n.has_tag_name("link") && n.attribute("name") == Some(&link.name))
                    .nth(1)
                    .unwrap_or(ctx.doc.root_element());
                return Err(ctx.invalid(node, format!("link '{}'", link.name), "duplicate link name"));
            }
        }
        let n = urdf.links.len();
        let mut parent_joint = vec![None; n];
        let mut child_joints = vec![Vec::new(); n];
        let mut joint_parent = Vec::with_capacity(urdf.joints.len());
        let mut joint_child = Vec::with_capacity(urdf.joints.len());
        let mut joint_names = HashMap::new();
        for (j, joint) in urdf.joints.iter().enumerate() {
            let item = format!("joint '{}'", joint.name);
            if joint_names.insert(joint.name.as_str(), j).is_some() {
                return Err(ctx.invalid(joint_node(&joint.name), item, "duplicate joint name"));
            }
            let lookup = |end: &str, name: &str| {
                index.get(name).copied().ok_or_else(|| {
                    ctx.invalid(joint_node(&joint.name), format!("{item} <{end}>"), format!("no link named '{name}'"))
                })
            };
            let parent = lookup("parent", &joint.parent.link)?;
            let child = lookup("child", &joint.child.link)?;
            if let Some(other) = parent_joint[child] {
                let other: &urdf_rs::Joint = &urdf.joints[other];
                return Err(ctx.invalid(
                    joint_node(&joint.name),
                    item,
                    format!(
                        "link '{}' is already the child of joint '{}'; a link has one parent",
                        joint.child.link, other.name
                    ),
                ));
            }
            parent_joint[child] = Some(j);
            child_joints[parent].push(j);
            joint_parent.push(parent);
            joint_child.push(child);
        }
        let roots: Vec<usize> = (0..n).filter(|&i| parent_joint[i].is_none()).collect();
        let root = match roots[..] {
            [root] => root,
            [] => {
                return Err(ctx.invalid(
                    ctx.doc.root_element(),
                    "robot",
                    "no root link: every link is a joint's child, so the joints form a cycle",
                ))
            }
            _ => {
                let names: Vec<String> = roots.iter().map(|&i| format!("'{}'", urdf.links[i].name)).collect();
                return Err(ctx.invalid(
                    link_node(&urdf.links[roots[1]].name),
                    "robot",
                    format!("several root links ({}): every link but one must be a joint's child", names.join(", ")),
                ));
            }
        };
        let mut link_frame = vec![Isometry3::identity(); n];
        let mut joint_frame = vec![Isometry3::identity(); urdf.joints.len()];
        let mut reached = vec![false; n];
        reached[root] = true;
        let mut stack = vec![root];
        while let Some(link) = stack.pop() {
            for &j in &child_joints[link] {
                let child = joint_child[j];
                // A link has at most one parent, so a link is reached at most once.
                joint_frame[j] = link_frame[link] * isometry(&urdf.joints[j].origin);
                link_frame[child] = joint_frame[j];
                reached[child] = true;
                stack.push(child);
            }
        }
        if let Some(lost) = (0..n).find(|&i| !reached[i]) {
            let name = &urdf.links[lost].name;
            return Err(ctx.invalid(
                link_node(name),
                format!("link '{name}'"),
                format!("not connected to the root link '{}': its joints form a cycle", urdf.links[root].name),
            ));
        }
        Ok(Tree { root, link_frame, joint_frame, parent_joint, child_joints, joint_parent, joint_child })
    }

    /// The joints above joint `j`, nearest first.
    fn ancestors(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(self.parent_joint[self.joint_parent[j]], |&a| self.parent_joint[self.joint_parent[a]])
    }
}

// ------------------------------------------------------------------------------------------------
// Footprint.

fn footprint(ctx: &Ctx, urdf: &urdf_rs::Robot, tree: &Tree, options: &UrdfOptions) -> Result<Footprint> {
    // The root and everything welded to it through fixed joints.
    let mut rigid = vec![tree.root];
    let mut i = 0;
    while i < rigid.len() {
        for &j in &tree.child_joints[rigid[i]] {
            if urdf.joints[j].joint_type == urdf_rs::JointType::Fixed {
                rigid.push(tree.joint_child[j]);
            }
        }
        i += 1;
    }
    let mut pieces = Vec::new();
    for &l in &rigid {
        let link = &urdf.links[l];
        for collision in &link.collision {
            let frame = tree.link_frame[l] * isometry(&collision.origin);
            project(ctx.path, &link.name, &frame, &collision.geometry, options, &mut pieces)?;
        }
    }
    if pieces.is_empty() {
        return Ok(Footprint::point());
    }
    let root = &urdf.links[tree.root].name;
    Footprint::from_pieces(pieces).ok_or_else(|| {
        ctx.invalid(
            ctx.named("link", root).unwrap_or(ctx.doc.root_element()),
            format!("link '{root}' footprint"),
            "a projected collision shape is degenerate",
        )
    })
}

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
fn project(
    path: &Path,
    link: &str,
    frame: &Isometry3<Real>,
    geometry: &urdf_rs::Geometry,
    options: &UrdfOptions,
    out: &mut Vec<FootprintShape>,
) -> Result<()> {
    let invalid = |what: &str| {
        Error::invalid(path, format!("link '{link}' collision"), format!("{what}: sizes must be positive and finite"))
    };
    let positive = |v: Real| v.is_finite() && v > 0.0;
    let center = [frame.translation.x, frame.translation.y];
    // The shape's local z axis in the root frame: the axis of cylinders and capsules.
    let axis = frame.rotation * Vector3::z();
    let axis_xy = axis.x.hypot(axis.y);
    match geometry {
        urdf_rs::Geometry::Box { size } => {
            if !size.iter().all(|&s| positive(s)) {
                return Err(invalid("box"));
            }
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
                    out.push(bounding_rectangle(&corners, [side.x / n, side.y / n]));
                }
                None => out.push(FootprintShape::ConvexPolygon { vertices: convex_hull(&corners) }),
            }
        }
        urdf_rs::Geometry::Sphere { radius } => {
            if !positive(*radius) {
                return Err(invalid("sphere"));
            }
            out.push(FootprintShape::Disc { center, radius: *radius });
        }
        urdf_rs::Geometry::Cylinder { radius, length } => {
            let (r, len) = (*radius, *length);
            if !positive(r) || !positive(len) {
                return Err(invalid("cylinder"));
            }
            if axis_xy <= SNAP {
                // The end circles' centres project at most len/2·|axis_xy| from the centre.
                out.push(FootprintShape::Disc { center, radius: r + len / 2.0 * axis_xy });
            } else if axis.z.abs() <= SNAP {
                // Exact extents: 2r across the axis; along it the ends' centres span
                // len·|axis_xy| and each end circle projects to an ellipse of semi-axis r·|z|.
                let d = [axis.x / axis_xy, axis.y / axis_xy];
                let across = [-d[1], d[0]];
                let along = len * axis_xy + 2.0 * r * axis.z.abs();
                out.push(FootprintShape::Rectangle {
                    center,
                    size: [2.0 * r, along],
                    yaw: fold_yaw(across[1].atan2(across[0])),
                });
            } else {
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
                out.push(FootprintShape::ConvexPolygon { vertices: convex_hull(&points) });
            }
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            let (r, len) = (*radius, *length);
            if !positive(r) || !positive(len) {
                return Err(invalid("capsule"));
            }
            // The projection of a capsule is the projected axis segment swept by a disc of
            // radius r: a stadium, exactly a rectangle plus two end discs.
            let half = len / 2.0 * axis_xy;
            if axis_xy <= SNAP {
                out.push(FootprintShape::Disc { center, radius: r + half });
            } else {
                let d = [axis.x / axis_xy, axis.y / axis_xy];
                out.push(FootprintShape::Rectangle {
                    center,
                    size: [2.0 * half, 2.0 * r],
                    yaw: fold_yaw(d[1].atan2(d[0])),
                });
                for s in [-1.0, 1.0] {
                    out.push(FootprintShape::Disc {
                        center: [center[0] + s * half * d[0], center[1] + s * half * d[1]],
                        radius: r,
                    });
                }
            }
        }
        urdf_rs::Geometry::Mesh { filename, .. } => {
            return Err(Error::UnsupportedGeometry {
                path: path.to_path_buf(),
                link: link.to_string(),
                kind: mesh_message(filename, options),
            });
        }
    }
    Ok(())
}

fn mesh_message(filename: &str, options: &UrdfOptions) -> String {
    let advice = "mesh collision geometry is not supported; give this link box, cylinder, \
                  sphere or capsule collision primitives";
    let Some(rest) = filename.strip_prefix("package://") else {
        return format!("mesh '{filename}': {advice}");
    };
    let (package, file) = rest.split_once('/').unwrap_or((rest, ""));
    match options.package_paths.iter().find(|(name, _)| name == package) {
        Some((_, dir)) => {
            format!("mesh '{filename}' (= {}): {advice}", dir.join(file).display())
        }
        None => format!(
            "mesh '{filename}': {advice} (and package '{package}' has no configured path: \
             set UrdfOptions::package_paths, e.g. --package-path {package}=DIR)"
        ),
    }
}

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
fn convex_hull(points: &[[Real; 2]]) -> Vec<[Real; 2]> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross =
        |o: [Real; 2], a: [Real; 2], b: [Real; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut hull: Vec<[Real; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[Real; 2]>> =
            if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
        for &q in iter {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        // The last point of each chain is the first of the next.
        hull.pop();
    }
    hull
}

// ------------------------------------------------------------------------------------------------
// Curvature limit.

/// `<planner><max_curvature value=".."/></planner>` (or `min_turning_radius`), κ in 1/m.
fn planner_limit(ctx: &Ctx, root: Node) -> Result<Option<Real>> {
    let planners: Vec<Node> = element_children(root).filter(|n| n.has_tag_name("planner")).collect();
    let Some(&planner) = planners.first() else {
        return Ok(None);
    };
    if let Some(&second) = planners.get(1) {
        return Err(ctx.invalid(second, "planner", "more than one <planner> element"));
    }
    let mut found: Option<(Real, &str)> = None;
    for c in element_children(planner) {
        let name = c.tag_name().name();
        let item = format!("planner/{name}");
        if !matches!(name, "max_curvature" | "min_turning_radius") {
            return Err(ctx.invalid(
                c,
                "planner",
                format!("unknown element <{name}> (expected max_curvature or min_turning_radius)"),
            ));
        }
        if let Some((_, first)) = found {
            return Err(ctx.invalid(c, item, format!("planner/{first} is already given; give one curvature limit")));
        }
        let Some(text) = c.attribute("value") else {
            return Err(ctx.invalid(c, item, "missing value attribute"));
        };
        let value = text
            .trim()
            .parse::<Real>()
            .map_err(|_| ctx.invalid(c, &item, format!("value \"{text}\" is not a number")))?;
        let unit = if name == "max_curvature" { "1/m" } else { "m" };
        if !(value.is_finite() && value > 0.0) {
            return Err(ctx.invalid(c, item, format!("value {text} must be a positive finite number ({unit})")));
        }
        let kappa = if name == "max_curvature" { value } else { 1.0 / value };
        if !kappa.is_finite() {
            return Err(ctx.invalid(c, item, format!("value {text} gives an infinite curvature")));
        }
        found = Some((kappa, name));
    }
    match found {
        Some((kappa, _)) => Ok(Some(kappa)),
        None => Err(ctx.invalid(
            planner,
            "planner",
            "<planner> has neither <max_curvature value=\"..\"/> nor <min_turning_radius value=\"..\"/>",
        )),
    }
}

/// Ackermann limit (κ, L, δ_max), or `None` without steering joints (see the module docs).
fn ackermann(ctx: &Ctx, urdf: &urdf_rs::Robot, tree: &Tree) -> Result<Option<(Real, Real, Real)>> {
    use urdf_rs::JointType::{Continuous, Revolute};
    let joints = &urdf.joints;
    let mut axes = Vec::with_capacity(joints.len());
    for (j, joint) in joints.iter().enumerate() {
        let a = Vector3::from(*joint.axis.xyz);
        let moving = matches!(joint.joint_type, Revolute | Continuous);
        let norm = a.norm();
        if moving && (norm.is_nan() || norm <= 1e-12) {
            let node = ctx.named("joint", &joint.name).unwrap_or(ctx.doc.root_element());
            return Err(ctx.invalid(node, format!("joint '{}' <axis>", joint.name), "zero axis"));
        }
        // The axis is given in the joint frame, which is the child link's frame at zero position.
        axes.push(if moving { tree.joint_frame[j].rotation * (a / norm) } else { Vector3::zeros() });
    }
    let rotates = |j: usize| matches!(joints[j].joint_type, Revolute | Continuous);
    let vertical = |j: usize| rotates(j) && axes[j].z.abs() > STEERING_AXIS_MIN_Z;
    let wheel = |j: usize| {
        let limit = &joints[j].limit;
        let turns = joints[j].joint_type == Continuous
            || (joints[j].joint_type == Revolute && limit.upper - limit.lower >= TAU);
        rotates(j) && turns && axes[j].z.abs() <= WHEEL_AXIS_MAX_Z
    };
    let steering: Vec<usize> = (0..joints.len())
        .filter(|&s| {
            joints[s].joint_type == Revolute
                && vertical(s)
                && (0..joints.len()).any(|w| wheel(w) && tree.ancestors(w).any(|a| a == s))
        })
        .collect();
    if steering.is_empty() {
        return Ok(None);
    }
    let mut delta_max = Real::INFINITY;
    for &s in &steering {
        delta_max = delta_max.min(steering_limit(ctx, &joints[s].name)?);
    }
    let rear: Vec<usize> = (0..joints.len()).filter(|&w| wheel(w) && !tree.ancestors(w).any(vertical)).collect();
    let names: Vec<String> = steering.iter().map(|&s| format!("'{}'", joints[s].name)).collect();
    let item = format!("steering joint{} {}", if names.len() == 1 { "" } else { "s" }, names.join(", "));
    let first = ctx.named("joint", &joints[steering[0]].name).unwrap_or(ctx.doc.root_element());
    if rear.is_empty() {
        return Err(ctx.invalid(
            first,
            item,
            "no rear wheel joints (continuous joints with a horizontal axis that are not below a \
             steering or caster joint), so the wheelbase is unknown; set the limit with \
             <planner><max_curvature value=\"..\"/></planner>",
        ));
    }
    let mean_x = |js: &[usize]| js.iter().map(|&j| tree.joint_frame[j].translation.x).sum::<Real>() / js.len() as Real;
    let wheelbase = mean_x(&steering) - mean_x(&rear);
    if wheelbase.is_nan() || wheelbase <= 1e-9 {
        return Err(ctx.invalid(
            first,
            item,
            format!(
                "wheelbase {wheelbase:.6} m is not positive: the steering joints must be ahead \
                 (+x) of the rear wheels in the root frame (rear-wheel steering is not supported)"
            ),
        ));
    }
    Ok(Some((delta_max.tan() / wheelbase, wheelbase, delta_max)))
}

/// δ_max = min(|lower|, |upper|) of a steering joint, read from the XML because urdf-rs cannot
/// tell a missing `<limit>` from `lower="0" upper="0"`.
fn steering_limit(ctx: &Ctx, name: &str) -> Result<Real> {
    let item = format!("joint '{name}'");
    let joint = ctx.named("joint", name).unwrap_or(ctx.doc.root_element());
    let set_explicitly = "or set the curvature limit with <planner><max_curvature value=\"..\"/></planner>";
    let Some(limit) = element_children(joint).find(|c| c.has_tag_name("limit")) else {
        return Err(ctx.invalid(
            joint,
            item,
            format!(
                "steering joint has no <limit>, so its steering angle is unknown (urdf-rs would \
                 read 0/0); add <limit lower=\"..\" upper=\"..\" effort=\"..\" velocity=\"..\"/>, \
                 {set_explicitly}"
            ),
        ));
    };
    let bound = |attr: &str| -> Result<Real> {
        let text = limit.attribute(attr).ok_or_else(|| {
            ctx.invalid(
                limit,
                format!("{item} <limit> {attr}"),
                format!("steering joint limit has no {attr} bound; {set_explicitly}"),
            )
        })?;
        // Validated to be a number already; the fallback is unreachable.
        Ok(text.trim().parse::<Real>().unwrap_or(Real::NAN))
    };
    let (lower, upper) = (bound("lower")?, bound("upper")?);
    if lower == 0.0 || upper == 0.0 {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!(
                "zero steering limit (lower={lower}, upper={upper}): the robot could not turn \
                 both ways; {set_explicitly}"
            ),
        ));
    }
    if !(lower < 0.0 && upper > 0.0) {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!("steering limits must satisfy lower < 0 < upper, got lower={lower}, upper={upper}"),
        ));
    }
    let delta = (-lower).min(upper);
    if delta.is_nan() || delta >= MAX_STEERING {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!(
                "steering limit {delta} rad is not below π/2 − 0.01 rad: tan δ → ∞ is not a \
                 physical steering angle (±1.57 is a common placeholder); give the real limit, \
                 {set_explicitly}"
            ),
        ));
    }
    Ok(delta)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "test.urdf";

    fn parse(text: &str) -> Result<Robot> {
        parse_robot(text, Path::new(FILE), &UrdfOptions::default())
    }

    fn robot(body: &str) -> String {
        format!("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n{body}\n</robot>\n")
    }

    /// A root link `base_link` with one collision element.
    fn one_collision(origin: &str, geometry: &str) -> String {
        robot(&format!(
            "<link name=\"base_link\"><collision><origin {origin}/>\
             <geometry>{geometry}</geometry></collision></link>"
        ))
    }

    fn pieces(text: &str) -> Vec<FootprintShape> {
        parse(text).unwrap().footprint.pieces().to_vec()
    }

    fn close(a: Real, b: Real, tol: Real) -> bool {
        (a - b).abs() <= tol
    }

    /// The outline's vertices sorted, to compare rectangles independently of (size, yaw) form.
    fn sorted_outline(shape: &FootprintShape) -> Vec<[Real; 2]> {
        let mut v = shape.outline();
        // Round away -0.0 vs 0.0 and 1e-17 noise before sorting.
        v.sort_by(|a, b| {
            let r = |x: Real| (x * 1e9).round();
            r(a[0]).total_cmp(&r(b[0])).then(r(a[1]).total_cmp(&r(b[1])))
        });
        v
    }

    fn assert_same_points(got: &[[Real; 2]], want: &[[Real; 2]], tol: Real) {
        assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!(close(g[0], w[0], tol) && close(g[1], w[1], tol), "{got:?} vs {want:?}");
        }
    }

    fn polygon_area(v: &[[Real; 2]]) -> Real {
        let n = v.len();
        (0..n).map(|i| v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1]).sum::<Real>() / 2.0
    }

    /// True when `p` is inside (or on) the CCW convex polygon, with slack `tol`.
    fn inside(poly: &[[Real; 2]], p: [Real; 2], tol: Real) -> bool {
        let n = poly.len();
        (0..n).all(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            cross / ((b[0] - a[0]).hypot(b[1] - a[1])) >= -tol
        })
    }

    fn invalid_item(err: &Error) -> &str {
        match err {
            Error::Invalid { item, .. } => item,
            other => panic!("expected Error::Invalid, got {other:?}"),
        }
    }

    /// Asserts an `Invalid` error with a location whose item contains `item`, and whose message
    /// names the file and the item.
    fn assert_invalid(result: Result<Robot>, item: &str) -> Error {
        let err = result.unwrap_err();
        assert!(invalid_item(&err).contains(item), "{err:?}");
        assert!(matches!(err, Error::Invalid { location: Some(_), .. }), "{err:?}");
        let text = err.to_string();
        assert!(text.contains(FILE) && text.contains(item), "{text}");
        err
    }

    // --- frames --------------------------------------------------------------------------------

    #[test]
    fn rpy_is_fixed_axis_roll_pitch_yaw() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let pose = urdf_rs::Pose { xyz: urdf_rs::Vec3([1.0, 2.0, 3.0]), rpy: urdf_rs::Vec3([r, p, y]) };
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), p);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), y);
        let want = rz * ry * rx;
        let got = isometry(&pose).rotation.to_rotation_matrix();
        assert!((got.matrix() - want.matrix()).abs().max() < 1e-15);
        assert_eq!(isometry(&pose).translation.vector, Vector3::new(1.0, 2.0, 3.0));
    }

    // --- footprint -------------------------------------------------------------------------------

    #[test]
    fn point_robot_without_collision_geometry() {
        let r = parse(&robot(
            "<link name=\"base_link\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual>\
             </link><planner><max_curvature value=\"1.0\"/></planner>",
        ))
        .unwrap();
        assert!(r.footprint.is_point());
        assert!(r.footprint.pieces().is_empty());
        assert_eq!(r.max_curvature, Some(1.0));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
        assert_eq!(r.name, "r");
    }

    #[test]
    fn yawed_box_is_a_rectangle_at_its_yaw() {
        let p = pieces(&one_collision("xyz=\"0.1 0.2 0.3\" rpy=\"0 0 0.3\"", "<box size=\"0.6 0.4 0.2\"/>"));
        assert_eq!(p.len(), 1);
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.1, 1e-12) && close(center[1], 0.2, 1e-12), "{center:?}");
        assert!(close(size[0], 0.6, 1e-12) && close(size[1], 0.4, 1e-12), "{size:?}");
        assert!(close(yaw, 0.3, 1e-12), "{yaw}");
    }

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
        assert!(close(polygon_area(vertices), want, 1e-12), "{} vs {want}", polygon_area(vertices));
        assert!(polygon_area(vertices) > 0.0, "counter-clockwise");
        let mean_x = vertices.iter().map(|v| v[0]).sum::<Real>() / vertices.len() as Real;
        assert!(close(mean_x, 0.5, 0.3));
    }

    #[test]
    fn vertical_cylinder_and_sphere_are_discs() {
        let p = pieces(&one_collision("xyz=\"0.1 -0.2 0.5\"", "<cylinder radius=\"0.3\" length=\"0.25\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.1, -0.2], radius: 0.3 }]);
        let p = pieces(&one_collision("xyz=\"0 0.4 0.5\" rpy=\"0.3 0.2 0.1\"", "<sphere radius=\"0.2\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.0, 0.4], radius: 0.2 }]);
    }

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

    #[test]
    fn footprint_is_the_union_of_root_and_fixed_links_only() {
        let r = parse(&robot(
            "<link name=\"base_link\"><collision><geometry><box size=\"1 0.5 0.2\"/></geometry>\
             </collision><collision><origin xyz=\"0.6 0 0\"/><geometry>\
             <sphere radius=\"0.1\"/></geometry></collision></link>\
             <link name=\"wheel\"><collision><geometry><cylinder radius=\"5\" length=\"1\"/>\
             </geometry></collision></link>\
             <joint name=\"wheel_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"wheel\"/><axis xyz=\"0 1 0\"/></joint>",
        ))
        .unwrap();
        let p = r.footprint.pieces();
        assert_eq!(p.len(), 2, "the wheel on a continuous joint is not part of it: {p:?}");
        assert!(matches!(p[0], FootprintShape::Rectangle { .. }));
        assert_eq!(p[1], FootprintShape::Disc { center: [0.6, 0.0], radius: 0.1 });
        assert!(close(r.footprint.circumradius(), 0.7, 1e-12));
        assert_eq!(r.footprint.parts().len(), 2);
        assert_eq!(r.curvature_source, CurvatureSource::Unconstrained);
        assert_eq!(r.max_curvature, None);
    }

    #[test]
    fn hull_is_ccw_without_collinear_points() {
        let h = convex_hull(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 1.0], [0.0, 2.0]]);
        assert_eq!(h, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
    }

    // --- curvature -------------------------------------------------------------------------------

    #[test]
    fn explicit_min_turning_radius() {
        let r =
            parse(&robot("<link name=\"base_link\"/><planner><min_turning_radius value=\"2.5\"/></planner>")).unwrap();
        assert_eq!(r.max_curvature, Some(0.4));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    /// The gz_ros2_control Ackermann demo's frames: base_link → chassis (+0.8 m), rear wheels at
    /// chassis −0.8 m, steering joints at chassis +0.9 m with rpy="1.57 0 0" and axis="0 1 0".
    fn gz_demo(limit: &str, planner: &str) -> String {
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

    const LIMIT: &str = "<limit lower=\"-0.6\" upper=\"0.6\" effort=\"25\" velocity=\"1\"/>";

    #[test]
    fn ackermann_limit_from_composed_steering_frames() {
        let r = parse(&gz_demo(LIMIT, "")).unwrap();
        let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = r.curvature_source else {
            panic!("{:?}", r.curvature_source)
        };
        assert!(close(wheelbase, 1.7, 1e-12), "{wheelbase}");
        assert_eq!(max_steering_angle, 0.6);
        assert!(close(r.max_curvature.unwrap(), 0.6f64.tan() / 1.7, 1e-12));
        // The chassis box, 0.8 m ahead of base_link.
        let FootprintShape::Rectangle { center, size, .. } = r.footprint.pieces()[0] else { panic!() };
        assert!(close(center[0], 0.8, 1e-12) && close(size[0], 2.5, 1e-12));
    }

    #[test]
    fn ackermann_uses_the_smaller_bound_of_the_tightest_joint() {
        let text = gz_demo(LIMIT, "").replacen(
            LIMIT,
            "<limit lower=\"-0.7\" upper=\"0.45\" effort=\"25\" velocity=\"1\"/>",
            1,
        );
        let r = parse(&text).unwrap();
        let CurvatureSource::Ackermann { max_steering_angle, .. } = r.curvature_source else {
            panic!("{:?}", r.curvature_source)
        };
        assert_eq!(max_steering_angle, 0.45);
        assert!(close(r.max_curvature.unwrap(), 0.45f64.tan() / 1.7, 1e-12));
    }

    #[test]
    fn explicit_planner_limit_wins_over_steering() {
        // Even a steering joint without a limit is fine when the limit is explicit.
        let r = parse(&gz_demo("", "<planner><max_curvature value=\"0.25\"/></planner>")).unwrap();
        assert_eq!(r.max_curvature, Some(0.25));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    #[test]
    fn vertical_joint_without_wheels_is_not_steering() {
        // A diff drive with a lidar pan joint: unconstrained, not a bogus Ackermann limit.
        let r = parse(&robot(
            "<link name=\"base_link\"/><link name=\"lw\"/><link name=\"rw\"/><link name=\"pan\"/>\
             <joint name=\"lw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"lw\"/><origin xyz=\"0 0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"rw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"rw\"/><origin xyz=\"0 -0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"pan_joint\" type=\"revolute\"><parent link=\"base_link\"/>\
             <child link=\"pan\"/><origin xyz=\"0.3 0 0.4\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>",
        ))
        .unwrap();
        assert_eq!(r.curvature_source, CurvatureSource::Unconstrained);
        assert_eq!(
            describe(&r),
            "r: point footprint; curvature unconstrained: no <planner> limit and no steering joints"
        );
    }

    #[test]
    fn steering_joint_limit_errors() {
        // Missing <limit>: urdf-rs would read 0/0.
        let err = assert_invalid(parse(&gz_demo("", "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("no <limit>"), "{err}");
        // Zero limit.
        let zero = "<limit lower=\"0\" upper=\"0\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(zero, "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("zero steering limit"), "{err}");
        // A missing bound.
        let half = "<limit upper=\"0.5\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(half, "")), "<limit> lower");
        assert!(err.to_string().contains("left_steering_joint"), "{err}");
        // A limit at π/2, and the ±1.57 placeholder within 0.01 rad of it.
        for bound in ["1.5707963267948966", "2", "1.57", "inf"] {
            let big = format!("<limit lower=\"-{bound}\" upper=\"{bound}\" effort=\"25\" velocity=\"1\"/>");
            let err = assert_invalid(parse(&gz_demo(&big, "")), "joint 'left_steering_joint'");
            assert!(err.to_string().contains("π/2"), "{err}");
        }
        // Not containing zero.
        let one_sided = "<limit lower=\"0.1\" upper=\"0.5\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(one_sided, "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("lower < 0 < upper"), "{err}");
    }

    #[test]
    fn steering_without_rear_wheels_or_with_rear_steering_is_invalid() {
        // Rear wheels removed: only the steered wheels are left.
        let text = gz_demo(LIMIT, "")
            .replace("type=\"continuous\"><parent link=\"chassis\"/>", "type=\"fixed\"><parent link=\"chassis\"/>");
        let err = assert_invalid(parse(&text), "steering joints 'left_steering_joint', 'right_steering_joint'");
        assert!(err.to_string().contains("no rear wheel joints"), "{err}");
        // Steering behind the rear wheels.
        let text = gz_demo(LIMIT, "").replace("xyz=\"0.9 ", "xyz=\"-1.9 ");
        let err = assert_invalid(parse(&text), "steering joints");
        assert!(err.to_string().contains("not positive"), "{err}");
    }

    #[test]
    fn planner_value_errors_have_locations() {
        for (value, why) in [
            ("-1", "positive"),
            ("0", "positive"),
            ("NaN", "positive"),
            ("inf", "positive"),
            ("abc", "not a number"),
            ("", "not a number"),
        ] {
            let text = robot(&format!(
                "<link name=\"base_link\"/>\n<planner>\n  <max_curvature value=\"{value}\"/>\n</planner>"
            ));
            let err = assert_invalid(parse(&text), "planner/max_curvature");
            let Error::Invalid { location: Some(l), message, .. } = &err else { panic!() };
            assert_eq!((l.line, l.column), (5, 3), "{err}");
            assert!(message.contains(why), "{value}: {err}");
        }
        let missing = robot("<link name=\"base_link\"/><planner><max_curvature/></planner>");
        assert_invalid(parse(&missing), "planner/max_curvature");
        let both = robot(
            "<link name=\"base_link\"/><planner><max_curvature value=\"1\"/>\
             <min_turning_radius value=\"1\"/></planner>",
        );
        assert_invalid(parse(&both), "planner/min_turning_radius");
        let typo = robot("<link name=\"base_link\"/><planner><max_curvture value=\"1\"/></planner>");
        let err = assert_invalid(parse(&typo), "planner");
        assert!(err.to_string().contains("max_curvture"));
        let empty = robot("<link name=\"base_link\"/><planner/>");
        assert_invalid(parse(&empty), "planner");
    }

    // --- errors ----------------------------------------------------------------------------------

    #[test]
    fn malformed_xml_is_a_syntax_error_with_a_location() {
        let err = parse("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n").unwrap_err();
        let Error::Syntax { location: Some(l), message, .. } = &err else { panic!("{err:?}") };
        assert_eq!(l.line, 3, "{err}");
        assert!(message.contains("link"), "{err}");
        assert!(err.to_string().starts_with("test.urdf:3:"), "{err}");
        // Truncated: located at the end, not at 1:1.
        let err = parse("<robot name=\"r\">\n  <link name=\"a\"/>\n").unwrap_err();
        let Error::Syntax { location: Some(l), .. } = &err else { panic!("{err:?}") };
        assert_eq!(l.line, 2, "{err}");
    }

    #[test]
    fn byte_order_mark_and_crlf_are_accepted() {
        let text = "\u{feff}<?xml version=\"1.0\"?>\r\n<robot name=\"r\">\r\n<link name=\"a\">\
                    <collision><geometry><sphere radius=\"0.5\"/></geometry></collision>\
                    </link>\r\n</robot>\r\n";
        let r = parse(text).unwrap();
        assert_eq!(r.footprint.pieces(), [FootprintShape::Disc { center: [0.0, 0.0], radius: 0.5 }]);
    }

    #[test]
    fn empty_and_binary_input_are_syntax_errors() {
        for text in ["", "  \n\t\n"] {
            let err = parse(text).unwrap_err();
            assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
            assert!(err.to_string().contains("empty"), "{err}");
        }
        let err = parse("\u{7f}ELF\u{2}\u{1}\u{1}\u{0}\u{0}\u{13}7").unwrap_err();
        assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
    }

    #[test]
    fn non_utf8_file_is_a_syntax_error_and_a_missing_file_a_read_error() {
        let dir = std::env::temp_dir().join(format!("slimepath-urdf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("garbage.urdf");
        std::fs::write(&file, b"<robot>\n\xff\xfe\x00garbage").unwrap();
        let err = load_robot(&file).unwrap_err();
        let Error::Syntax { location: Some(l), ref path, .. } = err else { panic!("{err:?}") };
        assert_eq!((l.line, l.column), (2, 1));
        assert_eq!(path, &file);
        std::fs::remove_dir_all(&dir).unwrap();
        let err = load_robot(&dir.join("nope.urdf")).unwrap_err();
        assert!(matches!(err, Error::Read { .. }), "{err:?}");
    }

    #[test]
    fn no_links_wrong_root_and_broken_trees_are_invalid() {
        assert_invalid(parse("<robot name=\"r\"/>"), "robot");
        assert_invalid(parse(&robot("<planner><max_curvature value=\"1\"/></planner>")), "robot");
        let err = parse("<model name=\"r\"><link name=\"a\"/></model>").unwrap_err();
        assert!(err.to_string().contains("expected <robot>"), "{err}");
        assert_invalid(parse(&robot("<link name=\"a\"/><link name=\"b\"/>")), "robot");
        assert_invalid(parse(&robot("<link name=\"a\"/><link name=\"a\"/>")), "link 'a'");
        assert_invalid(parse(&robot("<link/>")), "<link>");
        let j = |name: &str, p: &str, c: &str| {
            format!("<joint name=\"{name}\" type=\"fixed\"><parent link=\"{p}\"/><child link=\"{c}\"/></joint>")
        };
        let missing = robot(&format!("<link name=\"a\"/>{}", j("j", "a", "ghost")));
        let err = assert_invalid(parse(&missing), "joint 'j' <child>");
        assert!(err.to_string().contains("ghost"));
        let cycle = robot(&format!(
            "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}{}",
            j("ab", "a", "b"),
            j("bc", "b", "c"),
            j("cb", "c", "b")
        ));
        assert_invalid(parse(&cycle), "joint 'cb'");
        let bad_type = robot(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"hinge\">\
             <parent link=\"a\"/><child link=\"b\"/></joint>",
        );
        assert_invalid(parse(&bad_type), "joint 'j' type");
    }

    #[test]
    fn bad_numbers_name_the_link_or_joint() {
        let err = assert_invalid(
            parse(&one_collision("xyz=\"0 abc 0\"", "<box size=\"1 1 1\"/>")),
            "link 'base_link' <origin> xyz",
        );
        assert!(err.to_string().contains("abc"), "{err}");
        // urdf-rs alone would silently read "1 x 2 3" as 1 2 3.
        assert_invalid(
            parse(&one_collision("xyz=\"1 x 2 3\"", "<box size=\"1 1 1\"/>")),
            "link 'base_link' <origin> xyz",
        );
        for size in ["0 1 1", "1 -1 1", "1 inf 1", "1 NaN 1", "1 1"] {
            assert_invalid(
                parse(&one_collision("", &format!("<box size=\"{size}\"/>"))),
                "link 'base_link' <box> size",
            );
        }
        assert_invalid(
            parse(&one_collision("", "<cylinder radius=\"0\" length=\"1\"/>")),
            "link 'base_link' <cylinder> radius",
        );
        assert_invalid(parse(&one_collision("", "<sphere radius=\"-0.5\"/>")), "link 'base_link' <sphere> radius");
        assert_invalid(parse(&one_collision("", "<capsule radius=\"0.5\"/>")), "link 'base_link' <capsule> length");
        let joint = robot(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\">\
             <parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-0.5\" upper=\"half\" effort=\"1\" velocity=\"1\"/></joint>",
        );
        assert_invalid(parse(&joint), "joint 'j' <limit> upper");
        let no_velocity = joint.replace("upper=\"half\" effort=\"1\" velocity=\"1\"", "upper=\"0.5\"");
        assert_invalid(parse(&no_velocity), "joint 'j' <limit> velocity");
    }

    #[test]
    fn meshes_are_unsupported_and_name_the_link_and_file() {
        let text = one_collision("", "<mesh filename=\"package://car/meshes/body.stl\"/>");
        let err = parse(&text).unwrap_err();
        let Error::UnsupportedGeometry { link, kind, .. } = &err else { panic!("{err:?}") };
        assert_eq!(link, "base_link");
        assert!(kind.contains("package://car/meshes/body.stl"), "{kind}");
        assert!(kind.contains("package 'car' has no configured path"), "{kind}");
        assert!(err.to_string().contains(FILE), "{err}");
        let options = UrdfOptions { package_paths: vec![("car".into(), PathBuf::from("/opt/car"))] };
        let err = parse_robot(&text, Path::new(FILE), &options).unwrap_err();
        let Error::UnsupportedGeometry { kind, .. } = &err else { panic!("{err:?}") };
        assert!(kind.contains("/opt/car/meshes/body.stl") && !kind.contains("no configured"), "{kind}");
        let plain = one_collision("", "<mesh filename=\"meshes/body.dae\"/>");
        let err = parse(&plain).unwrap_err();
        assert!(matches!(err, Error::UnsupportedGeometry { .. }), "{err:?}");
        // A mesh on a moving link (a wheel) or in a visual is not part of the footprint: fine.
        let ok = robot(
            "<link name=\"base_link\"><visual><geometry><mesh filename=\"package://car/a.stl\"/>\
             </geometry></visual></link><link name=\"w\"><collision><geometry>\
             <mesh filename=\"package://car/w.stl\"/></geometry></collision></link>\
             <joint name=\"wj\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"w\"/><axis xyz=\"0 1 0\"/></joint>",
        );
        assert!(parse(&ok).unwrap().footprint.is_point());
    }

    #[test]
    fn xacro_is_refused_with_the_command_to_expand_it() {
        let text = robot("<link name=\"base_link\"/>");
        let err = parse_robot(&text, Path::new("car.urdf.xacro"), &UrdfOptions::default()).unwrap_err();
        assert_eq!(invalid_item(&err), "xacro");
        assert!(err.to_string().contains("run `xacro car.urdf.xacro > robot.urdf`"), "{err}");
        let with_macro = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n\
                          <xacro:property name=\"l\" value=\"1\"/>\n<link name=\"a\"/></robot>";
        let err = parse(with_macro).unwrap_err();
        assert_eq!(invalid_item(&err), "xacro");
        assert!(matches!(err, Error::Invalid { location: Some(Location { line: 2, column: 1 }), .. }), "{err:?}");
        let substitution = one_collision("", "<box size=\"${l} 1 1\"/>");
        let err = assert_invalid(parse(&substitution), "xacro");
        assert!(err.to_string().contains("xacro files must be expanded first"), "{err}");
        // An expanded file that kept the namespace declaration is fine.
        let expanded = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\
                        <link name=\"a\"/></robot>";
        assert!(parse(expanded).unwrap().footprint.is_point());
    }

    #[test]
    fn describe_summarises_footprint_and_limit() {
        let r = parse(&gz_demo(LIMIT, "")).unwrap();
        let d = describe(&r);
        assert!(d.starts_with("r: footprint 1 piece (1 rectangle), circumradius "), "{d}");
        assert!(d.contains("from Ackermann steering (wheelbase 1.700 m, δ_max 0.600 rad)"), "{d}");
        let p = describe(&Robot::paper_point());
        assert_eq!(p, "point: point footprint; κ_max 1.000 /m (R_min 1.000 m) from <planner> in the URDF");
    }
}
