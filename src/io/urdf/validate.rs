//! Checks of the XML tree before anything is read from it.
//!
//! URDF parsers are lenient: urdf-rs reads `xyz="1 x 2 3"` as `1 2 3`, and a `<box size="0 1 1"/>`
//! as a box of zero length. Here every number, name and required element the loader will use is
//! checked first, in the tree, so a content error names the link, joint and attribute and points
//! at its line and column, and the later stages ([`super::model`]) read only checked values.
//!
//! What is checked:
//!
//! - `<robot>` has at least one `<link>`, and `<planner>` appears only directly in `<robot>`
//!   (anywhere else it would be silently ignored);
//! - every link and joint has a non-empty `name`; a joint has a known `type` and `<parent link>`
//!   and `<child link>`;
//! - every `<origin>` has 3 finite `xyz`, 3 finite `rpy` or 4 finite `quat_xyzw` numbers when
//!   given; joint `<limit>` bounds are numbers but may be `inf` (`velocity` is required before
//!   URDF 1.2); `<inertial>` has both `<mass>` and `<inertia>`;
//! - every `<collision>` has one known shape (box, sphere, cylinder, capsule, mesh) with positive,
//!   finite sizes. A `<visual>` is checked the same way, but only when it is used (a robot
//!   without collision geometry, see [`super::footprint`]): a broken visual in a robot that has
//!   collision geometry is not the planner's business.

use super::xml::{element_children, Ctx};
use crate::error::Result;
use roxmltree::Node;

/// The joint types URDF defines; any other `type` is an error naming them.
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

/// Checks the whole `<robot>` element: each direct `<link>` and `<joint>` child (nested ones are
/// not part of the robot), and where `<planner>` may be. The URDF `version` attribute (default
/// 1.0) decides whether a joint limit's `velocity` is required.
///
/// # Errors
/// [`crate::Error::Invalid`] at the first offending node, in document order.
pub(super) fn validate(ctx: &Ctx, root: Node) -> Result<()> {
    // A <planner> anywhere but directly in <robot> would be silently ignored.
    if let Some(p) = root.descendants().filter(|n| n.has_tag_name("planner")).find(|n| n.parent() != Some(root)) {
        let parent = p.parent_element().map(|e| {
            let tag = e.tag_name().name();
            match e.attribute("name") {
                Some(n) => format!("{tag} '{n}'"),
                None => format!("<{tag}>"),
            }
        });
        return Err(ctx.invalid(
            p,
            "planner",
            format!(
                "<planner> must be a child of <robot>, not of {}: it would be ignored there",
                parent.unwrap_or_default()
            ),
        ));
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

/// The `name` attribute of a `<link>` or `<joint>` (`tag`), which must be present and not blank.
fn required_name<'a>(ctx: &Ctx, node: Node<'a, '_>, tag: &str) -> Result<&'a str> {
    match node.attribute("name") {
        Some(name) if !name.trim().is_empty() => Ok(name),
        _ => Err(ctx.invalid(node, format!("<{tag}>"), format!("a <{tag}> needs a name attribute"))),
    }
}

/// Checks that attribute `attr` of `node` holds `count` numbers of kind `kind`; `required` says
/// whether it may be absent. `owner` (`"link 'a'"`) starts the error's item, so the message reads
/// `link 'a' <box> size: "1 x 2" is not 3 numbers`.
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

/// Checks an `<origin>`: each of `xyz`, `rpy` and `quat_xyzw` optional but, when given, finite.
fn check_origin(ctx: &Ctx, node: Node, owner: &str) -> Result<()> {
    check_numbers(ctx, node, owner, "xyz", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "rpy", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "quat_xyzw", 4, Num::Finite, false)
}

/// Checks a `<link>`: its name, its `<collision>` elements and its `<inertial>` (which the
/// planner does not use, but a broken one means a broken file).
fn validate_link(ctx: &Ctx, link: Node) -> Result<()> {
    let owner = format!("link '{}'", required_name(ctx, link, "link")?);
    for part in element_children(link) {
        let tag = part.tag_name().name();
        match tag {
            // Visuals are checked only if they are used (a robot without collision geometry).
            "collision" => validate_geometry(ctx, part, &owner)?,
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

/// Checks a `<joint>`: its name and type, its two ends, and the numbers of each child element.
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
        check_joint_element(ctx, c, &owner, version)?;
    }
    Ok(())
}

/// Checks one child element `c` of a joint: the numbers URDF defines for `<origin>`, `<axis>`,
/// `<limit>`, `<dynamics>`, `<calibration>`, `<mimic>` and `<safety_controller>`. Other elements
/// (simulator extensions) are not URDF's and are left alone.
fn check_joint_element(ctx: &Ctx, c: Node, owner: &str, version: (u32, u32)) -> Result<()> {
    let optional = |attrs: &[&str], kind: Num| -> Result<()> {
        for a in attrs {
            check_numbers(ctx, c, owner, a, 1, kind, false)?;
        }
        Ok(())
    };
    match c.tag_name().name() {
        "origin" => check_origin(ctx, c, owner),
        "axis" => check_numbers(ctx, c, owner, "xyz", 3, Num::Finite, true),
        "limit" => {
            optional(&["lower", "upper", "effort", "acceleration", "deceleration", "jerk"], Num::NotNan)?;
            // URDF requires `velocity` before version 1.2 and defaults it to ∞ after.
            check_numbers(ctx, c, owner, "velocity", 1, Num::NotNan, version < (1, 2))
        }
        "dynamics" => optional(&["damping", "friction"], Num::Finite),
        "calibration" => optional(&["rising", "falling"], Num::Finite),
        "mimic" => {
            if c.attribute("joint").is_none() {
                return Err(ctx.invalid(c, format!("{owner} <mimic> joint"), "missing required attribute joint"));
            }
            optional(&["multiplier", "offset"], Num::Finite)
        }
        "safety_controller" => {
            optional(&["soft_lower_limit", "soft_upper_limit", "k_position"], Num::NotNan)?;
            check_numbers(ctx, c, owner, "k_velocity", 1, Num::NotNan, true)
        }
        _ => Ok(()),
    }
}

/// Checks a `<collision>` (or a `<visual>` that will be used): its origin, exactly one shape with
/// positive finite sizes. Other elements (a `<material>` in a visual's `<geometry>`) are ignored;
/// an unknown shape element is an error in a collision only, since visuals may carry a
/// simulator's own shapes.
pub(super) fn validate_geometry(ctx: &Ctx, part: Node, owner: &str) -> Result<()> {
    let tag = part.tag_name().name();
    let mut geometry = None;
    for c in element_children(part) {
        match c.tag_name().name() {
            "origin" => check_origin(ctx, c, owner)?,
            "geometry" => geometry = Some(c),
            _ => {}
        }
    }
    let Some(geometry) = geometry else {
        return Err(ctx.invalid(part, format!("{owner} <{tag}>"), "missing <geometry>"));
    };
    let known = |n: &Node| matches!(n.tag_name().name(), "box" | "sphere" | "cylinder" | "capsule" | "mesh");
    let shapes: Vec<Node> = element_children(geometry).filter(known).collect();
    if tag == "collision" {
        if let Some(other) = element_children(geometry).find(|n| !known(n)) {
            return Err(ctx.invalid(
                other,
                format!("{owner} <{tag}> <geometry>"),
                format!(
                    "unknown shape <{}> (expected box, cylinder, sphere, capsule or mesh)",
                    other.tag_name().name()
                ),
            ));
        }
    }
    let [shape] = shapes[..] else {
        return Err(ctx.invalid(
            geometry,
            format!("{owner} <{tag}> <geometry>"),
            format!("expected exactly one shape element, found {}", shapes.len()),
        ));
    };
    let kind = Num::Positive;
    match shape.tag_name().name() {
        "box" => check_numbers(ctx, shape, owner, "size", 3, kind, true),
        "sphere" => check_numbers(ctx, shape, owner, "radius", 1, kind, true),
        "cylinder" | "capsule" => {
            check_numbers(ctx, shape, owner, "radius", 1, kind, true)?;
            check_numbers(ctx, shape, owner, "length", 1, kind, true)
        }
        _ => {
            if shape.attribute("filename").is_none() {
                return Err(ctx.invalid(
                    shape,
                    format!("{owner} <mesh> filename"),
                    "missing required attribute filename",
                ));
            }
            check_numbers(ctx, shape, owner, "scale", 3, Num::Finite, false)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;

    /// A bad number names the link or joint, the element and the attribute, and quotes the text:
    /// `1 x 2 3` is refused where urdf-rs would read `1 2 3`.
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
}
