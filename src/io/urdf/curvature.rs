//! The curvature limit κ_max (1/m): given in `<planner>`, derived from Ackermann steering, or
//! none.
//!
//! [`curvature_limit`] tries, in this order:
//!
//! 1. **Explicit**: `<planner><max_curvature value="κ"/></planner>` (1/m) or
//!    `<min_turning_radius value="R"/>` (m, κ = 1/R), read by [`planner_element`]. κ must lie in
//!    [[`MIN_CURVATURE`], [`MAX_CURVATURE`]]: a smaller limit is "unconstrained" (leave it out),
//!    a larger one overflows the certifier's bounds.
//! 2. **Ackermann** ([`ackermann`]): κ_max = tan(δ_max) / L, the bicycle model with the reference
//!    point on the fixed axle, as Nav2 and ros2_controllers use it.
//!    - a *wheel joint* turns a full turn about an axis that is horizontal in the root frame
//!      (|z| ≤ [`WHEEL_AXIS_MAX_Z`], tolerating camber);
//!    - a *steering joint* is `revolute` about a vertical axis (|z| > [`STEERING_AXIS_MIN_Z`])
//!      **and carries a wheel**: a wheel joint below it, or a wheel-shaped link below it (a
//!      horizontal cylinder that reaches the robot's lowest point). A lidar pan joint carries
//!      none, and is reported in the warnings instead of giving a bogus limit;
//!    - the *fixed wheels* are the wheel joints with no vertical joint above them;
//!    - L = |mean x of the steering joints − mean x of the fixed wheels| in the root frame, and
//!      δ_max = the smallest min(|lower|, |upper|) over the steering joints, below
//!      [`MAX_STEERING`] = π/2 − 0.01 rad (the placeholder `±1.57` would give a turning radius
//!      of millimetres).
//! 3. Otherwise **unconstrained**.
//!
//! For the gz_ros2_control Ackermann demo (steering 1.7 m ahead of the rear axle, ±0.6 rad):
//!
//! ```text
//! κ_max = tan(0.6) / 1.7 = 0.4025 1/m      R_min = 2.484 m
//! ```
//!
//! The same `<planner>` element also lists links to leave out of the footprint
//! (`<ignore_link name=".."/>`), declares point robots (`<point/>`), the sharpness limit
//! (`<max_sharpness value=".."/>`, 1/m²) and the driving speed that derives one (`<speed
//! value=".."/>`, m/s, see [`super::sharpness`]), so it is read here once.

use super::model::{Geom, JointKind, Model, Shape};
use super::sharpness::{sharpness_value, speed_value};
use super::tree::Tree;
use super::xml::{element_children, Ctx};
use super::{MAX_CURVATURE, MIN_CURVATURE};
use crate::error::Result;
use crate::geometry::Real;
use crate::robot::CurvatureSource;
use nalgebra::{Isometry3, Vector3};
use roxmltree::Node;
use std::f64::consts::{FRAC_PI_2, TAU};

/// A steering axis is vertical when the z component of its unit axis exceeds this.
const STEERING_AXIS_MIN_Z: Real = 0.99;

/// A wheel axis is horizontal when the z component of its unit axis is at most this (≈ 5.7°).
const WHEEL_AXIS_MAX_Z: Real = 0.1;

/// Steering limits at or above this are rejected (see the module docs), rad.
const MAX_STEERING: Real = FRAC_PI_2 - 0.01;

/// What the robot-level `<planner>` element says.
#[derive(Default)]
pub(super) struct Planner<'a, 'i> {
    /// κ, 1/m, from `max_curvature` or `min_turning_radius`.
    pub(super) limit: Option<Real>,
    /// σ, 1/m², from `max_sharpness`.
    pub(super) sharpness: Option<Real>,
    /// The `<speed>` element and its value, m/s: the fastest the robot drives, which turns a
    /// steering rate limit into a sharpness limit.
    pub(super) speed: Option<(Node<'a, 'i>, Real)>,
    /// `<ignore_link name=".."/>` elements.
    pub(super) ignore_links: Vec<(Node<'a, 'i>, String)>,
    /// `<point/>`: a point robot.
    pub(super) point: bool,
    /// `<reverse value=".."/>` and `<rotate_in_place value=".."/>`.
    pub(super) capabilities: crate::robot::Capabilities,
}

/// A robot's curvature limit, where it came from, and the steering joints it was derived from.
pub(super) struct CurvatureLimit {
    /// κ_max, 1/m; `None` when unconstrained.
    pub(super) max_curvature: Option<Real>,
    /// Where it came from.
    pub(super) source: CurvatureSource,
    /// The steering joints (indices into the model's joints) of an Ackermann limit; empty for
    /// any other source. Their `<limit velocity>` can derive the sharpness limit.
    pub(super) steering: Vec<usize>,
}

/// The robot's limit and where it came from: the explicit one, else Ackermann's, else none.
/// Ackermann's joints are only looked at without an explicit limit, so a robot that states its
/// limit loads even when its steering joints lack `<limit>`s.
///
/// # Errors
/// As [`ackermann`].
pub(super) fn curvature_limit(
    ctx: &Ctx,
    planner: &Planner,
    model: &Model,
    tree: &Tree,
    warnings: &mut Vec<String>,
) -> Result<CurvatureLimit> {
    if let Some(k) = planner.limit {
        return Ok(CurvatureLimit { max_curvature: Some(k), source: CurvatureSource::Explicit, steering: Vec::new() });
    }
    Ok(ackermann(ctx, model, tree, warnings)?.unwrap_or(CurvatureLimit {
        max_curvature: None,
        source: CurvatureSource::Unconstrained,
        steering: Vec::new(),
    }))
}

/// Reads `<planner>`: `<max_curvature value=".."/>` (1/m) or `<min_turning_radius value=".."/>`
/// (m), `<max_sharpness value=".."/>` (1/m²), `<speed value=".."/>` (m/s), `<ignore_link
/// name=".."/>` (repeatable), `<point/>`, `<reverse value=".."/>` and `<rotate_in_place
/// value=".."/>`.
///
/// # Errors
/// [`crate::Error::Invalid`] for a second `<planner>`, an unknown or empty element, two curvature
/// limits, a second `<max_sharpness>` or `<speed>`, or a value that is not a positive number in
/// the supported range.
pub(super) fn planner_element<'a, 'i>(ctx: &Ctx, root: Node<'a, 'i>) -> Result<Planner<'a, 'i>> {
    let planners: Vec<Node> = element_children(root).filter(|n| n.has_tag_name("planner")).collect();
    let mut out = Planner::default();
    let Some(&planner) = planners.first() else {
        return Ok(out);
    };
    if let Some(&second) = planners.get(1) {
        return Err(ctx.invalid(second, "planner", "more than one <planner> element"));
    }
    let mut found: Option<&str> = None;
    for c in element_children(planner) {
        let name = c.tag_name().name();
        let item = format!("planner/{name}");
        match name {
            "max_curvature" | "min_turning_radius" => {}
            "ignore_link" => {
                match c.attribute("name") {
                    Some(n) if !n.trim().is_empty() => out.ignore_links.push((c, n.to_string())),
                    _ => return Err(ctx.invalid(c, item, "missing name attribute (the link to leave out)")),
                }
                continue;
            }
            "point" => {
                out.point = true;
                continue;
            }
            "max_sharpness" | "speed" => {
                let given = if name == "speed" { out.speed.is_some() } else { out.sharpness.is_some() };
                if given {
                    return Err(ctx.invalid(c, item, format!("<{name}> is already given; give it once")));
                }
                if name == "speed" {
                    out.speed = Some((c, speed_value(ctx, c, &item)?));
                } else {
                    out.sharpness = Some(sharpness_value(ctx, c, &item)?);
                }
                continue;
            }
            "reverse" | "rotate_in_place" => {
                let flag = boolean_value(ctx, c, &item)?;
                if name == "reverse" {
                    out.capabilities.reverse = flag;
                } else {
                    out.capabilities.rotate_in_place = flag;
                }
                continue;
            }
            _ => {
                return Err(ctx.invalid(
                    c,
                    "planner",
                    format!(
                        "unknown element <{name}> (expected max_curvature, min_turning_radius, \
                         max_sharpness, speed, ignore_link, point, reverse or rotate_in_place)"
                    ),
                ))
            }
        }
        if let Some(first) = found {
            return Err(ctx.invalid(c, item, format!("planner/{first} is already given; give one curvature limit")));
        }
        found = Some(name);
        out.limit = Some(limit_value(ctx, c, name, &item)?);
    }
    if element_children(planner).next().is_none() {
        return Err(ctx.invalid(
            planner,
            "planner",
            "<planner> is empty: expected <max_curvature value=\"..\"/>, <min_turning_radius value=\"..\"/>, \
             <max_sharpness value=\"..\"/>, <speed value=\"..\"/>, <ignore_link name=\"..\"/>, <point/>, \
             <reverse value=\"..\"/> or <rotate_in_place value=\"..\"/>",
        ));
    }
    Ok(out)
}

/// κ (1/m) from a `<max_curvature>` or `<min_turning_radius>` element `c` (`name` is its tag),
/// checked to be positive, finite and within [[`MIN_CURVATURE`], [`MAX_CURVATURE`]].
fn limit_value(ctx: &Ctx, c: Node, name: &str, item: &str) -> Result<Real> {
    let unit = if name == "max_curvature" { "1/m" } else { "m" };
    let (value, text) = positive_value(ctx, c, item, unit)?;
    let kappa = if name == "max_curvature" { value } else { 1.0 / value };
    if !(MIN_CURVATURE..=MAX_CURVATURE).contains(&kappa) {
        let range = if name == "max_curvature" {
            format!("[{MIN_CURVATURE:e}, {MAX_CURVATURE:e}] 1/m")
        } else {
            format!("[{:e}, {:e}] m", 1.0 / MAX_CURVATURE, 1.0 / MIN_CURVATURE)
        };
        return Err(ctx.invalid(
            c,
            item,
            format!(
                "value {text} is out of the supported range {range}; leave the limit out for a robot \
                 that is not curvature-limited"
            ),
        ));
    }
    Ok(kappa)
}

/// The `value` attribute of a `<planner>` element `c` as a positive finite number, with its text
/// (for messages); `unit` is what the message says it is in.
///
/// # Errors
/// [`crate::Error::Invalid`] at `c`, naming `item`: no `value`, not a number, or not positive and
/// finite.
pub(super) fn positive_value<'a>(ctx: &Ctx, c: Node<'a, '_>, item: &str, unit: &str) -> Result<(Real, &'a str)> {
    let Some(text) = c.attribute("value") else {
        return Err(ctx.invalid(c, item, "missing value attribute"));
    };
    let value =
        text.trim().parse::<Real>().map_err(|_| ctx.invalid(c, item, format!("value \"{text}\" is not a number")))?;
    if !(value.is_finite() && value > 0.0) {
        return Err(ctx.invalid(c, item, format!("value {text} must be a positive finite number ({unit})")));
    }
    Ok((value, text))
}

/// Half the vertical extent of a shape placed at `frame`, m (exact for boxes, cylinders,
/// capsules and spheres).
fn z_half_extent(frame: &Isometry3<Real>, shape: &Shape) -> Real {
    let col = |k: usize| (frame.rotation * Vector3::ith(k, 1.0)).z.abs();
    match *shape {
        Shape::Box(s) => (0..3).map(|k| col(k) * s[k] / 2.0).sum(),
        Shape::Sphere(r) => r,
        Shape::Cylinder { radius, length } => col(2) * length / 2.0 + radius * (1.0 - col(2) * col(2)).max(0.0).sqrt(),
        Shape::Capsule { radius, length } => col(2) * length / 2.0 + radius,
        // Unread meshes are only asked for by the steering search, which looks for cylinders.
        Shape::Mesh { .. } => 0.0,
        Shape::Hull(ref points) => points.iter().map(|p| (frame.rotation * p.coords).z.abs()).fold(0.0, Real::max),
    }
}

/// Each joint's unit axis in the root frame (zero for joints that do not turn).
///
/// # Errors
/// A turning joint with a zero (or NaN) axis.
fn root_axes(ctx: &Ctx, model: &Model, tree: &Tree) -> Result<Vec<Vector3<Real>>> {
    let mut axes = Vec::with_capacity(model.joints.len());
    for (j, joint) in model.joints.iter().enumerate() {
        let a = joint.axis;
        let moving = matches!(joint.kind, JointKind::Revolute | JointKind::Continuous);
        let norm = a.norm();
        if moving && (norm.is_nan() || norm <= 1e-12) {
            return Err(ctx.invalid(joint.node, format!("joint '{}' <axis>", joint.name), "zero axis"));
        }
        // The axis is given in the joint frame, which is the child link's frame at zero position.
        axes.push(if moving { tree.joint_frame[j].rotation * (a / norm) } else { Vector3::zeros() });
    }
    Ok(axes)
}

/// The joints' roles in the bicycle model (see the module docs).
struct Roles {
    /// Vertical revolute joints, whether or not they carry a wheel.
    candidates: Vec<usize>,
    /// The candidates that carry a wheel.
    steering: Vec<usize>,
    /// Wheel joints with no vertical joint above them.
    rear: Vec<usize>,
}

/// Classifies the joints of `model` into steering candidates, steering joints and fixed wheels.
fn roles(model: &Model, tree: &Tree, axes: &[Vector3<Real>]) -> Roles {
    use JointKind::{Continuous, Revolute};
    let joints = &model.joints;
    let rotates = |j: usize| matches!(joints[j].kind, Revolute | Continuous);
    let vertical = |j: usize| rotates(j) && axes[j].z.abs() > STEERING_AXIS_MIN_Z;
    let full_turn = |j: usize| {
        joints[j].kind == Continuous
            || matches!((joints[j].lower, joints[j].upper), (Some(lo), Some(hi)) if hi - lo >= TAU)
    };
    let wheel = |j: usize| rotates(j) && full_turn(j) && axes[j].z.abs() <= WHEEL_AXIS_MAX_Z;
    // A link with a cylinder lying on its side that reaches down to the robot's lowest point
    // (collision or visual): a wheel's shape, and not, say, a camera on a pan joint.
    let geoms = |l: usize| model.links[l].collisions.iter().chain(&model.links[l].visuals);
    let bottom = |l: usize, g: &Geom| {
        let frame = tree.link_frame[l] * g.origin;
        frame.translation.z - z_half_extent(&frame, &g.shape)
    };
    let lowest =
        (0..model.links.len()).flat_map(|l| geoms(l).map(move |g| bottom(l, g))).fold(Real::INFINITY, Real::min);
    let wheel_shape = |l: usize| {
        geoms(l).any(|g| {
            let Shape::Cylinder { radius, .. } = g.shape else { return false };
            let axis = (tree.link_frame[l] * g.origin).rotation * Vector3::z();
            axis.z.abs() <= WHEEL_AXIS_MAX_Z && bottom(l, g) <= lowest + 0.1 * radius
        })
    };
    let candidates: Vec<usize> = (0..joints.len()).filter(|&s| joints[s].kind == Revolute && vertical(s)).collect();
    let carries_wheel = |s: usize| {
        (0..joints.len()).any(|w| wheel(w) && tree.ancestors(w).any(|a| a == s))
            || tree.subtree(tree.joint_child[s]).into_iter().any(wheel_shape)
    };
    let steering: Vec<usize> = candidates.iter().copied().filter(|&s| carries_wheel(s)).collect();
    let rear: Vec<usize> = (0..joints.len()).filter(|&w| wheel(w) && !tree.ancestors(w).any(vertical)).collect();
    Roles { candidates, steering, rear }
}

/// The `value` of a `<planner>` flag: `true` or `false` (as xacro writes them, also `1`/`0`
/// and any letter case).
fn boolean_value(ctx: &Ctx, c: Node, item: &str) -> Result<bool> {
    let Some(text) = c.attribute("value") else {
        return Err(ctx.invalid(c, item, "missing value attribute (true or false)"));
    };
    match text.trim().to_ascii_lowercase().as_str() {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        _ => Err(ctx.invalid(c, item, format!("value \"{text}\" is not true or false"))),
    }
}

/// The Ackermann limit κ_max = tan(δ_max) / L with its steering joints, or `None` without
/// steering joints (see the module docs).
/// Vertical revolute joints that carry no wheel are reported in `warnings` when no limit results.
///
/// # Errors
/// [`crate::Error::Invalid`] for a zero axis, a steering joint without a usable `<limit>` (see
/// [`steering_limit`]), no fixed wheels, a zero wheelbase, or a κ out of range.
fn ackermann(ctx: &Ctx, model: &Model, tree: &Tree, warnings: &mut Vec<String>) -> Result<Option<CurvatureLimit>> {
    let joints = &model.joints;
    let axes = root_axes(ctx, model, tree)?;
    let Roles { candidates, steering, rear } = roles(model, tree, &axes);
    if steering.is_empty() {
        if !candidates.is_empty() {
            let names: Vec<String> = candidates.iter().map(|&s| format!("'{}'", joints[s].name)).collect();
            warnings.push(format!(
                "{}: joint{} {} turn{} about a vertical axis without carrying a wheel, so {} not taken for \
                 steering and the curvature is unconstrained; if the robot steers, give the limit with \
                 <planner><max_curvature value=\"..\"/></planner> (or --max-curvature)",
                ctx.path.display(),
                if names.len() == 1 { "" } else { "s" },
                names.join(", "),
                if names.len() == 1 { "s" } else { "" },
                if names.len() == 1 { "it is" } else { "they are" },
            ));
        }
        return Ok(None);
    }
    let mut delta_max = Real::INFINITY;
    for &s in &steering {
        delta_max = delta_max.min(steering_limit(ctx, joints[s].node, joints[s].name)?);
    }
    let (kappa, wheelbase, max_steering_angle) = bicycle_limit(ctx, model, tree, &steering, &rear, delta_max)?;
    Ok(Some(CurvatureLimit {
        max_curvature: Some(kappa),
        source: CurvatureSource::Ackermann { wheelbase, max_steering_angle },
        steering,
    }))
}

/// κ = tan(δ_max) / L for the given steering joints and fixed wheels: (κ, L, δ_max).
fn bicycle_limit(
    ctx: &Ctx,
    model: &Model,
    tree: &Tree,
    steering: &[usize],
    rear: &[usize],
    delta_max: Real,
) -> Result<(Real, Real, Real)> {
    let joints = &model.joints;
    let names: Vec<String> = steering.iter().map(|&s| format!("'{}'", joints[s].name)).collect();
    let item = format!("steering joint{} {}", if names.len() == 1 { "" } else { "s" }, names.join(", "));
    let first = joints[steering[0]].node;
    if rear.is_empty() {
        return Err(ctx.invalid(
            first,
            item,
            "no fixed wheel joints (continuous joints with a horizontal axis that are not below a \
             steering or caster joint), so the wheelbase is unknown; set the limit with \
             <planner><max_curvature value=\"..\"/></planner>",
        ));
    }
    let mean_x = |js: &[usize]| js.iter().map(|&j| tree.joint_frame[j].translation.x).sum::<Real>() / js.len() as Real;
    let wheelbase = (mean_x(steering) - mean_x(rear)).abs();
    if wheelbase.is_nan() || wheelbase <= 1e-6 {
        return Err(ctx.invalid(
            first,
            item,
            format!(
                "wheelbase {wheelbase:.6} m: the steering joints must be in front of or behind the fixed \
                 wheels (along x in the root frame); set the limit with <planner><max_curvature value=\"..\"/></planner>"
            ),
        ));
    }
    let kappa = delta_max.tan() / wheelbase;
    if !(MIN_CURVATURE..=MAX_CURVATURE).contains(&kappa) {
        return Err(ctx.invalid(
            first,
            item,
            format!(
                "tan({delta_max}) / {wheelbase} m = {kappa:e} 1/m is out of the supported range \
                 [{MIN_CURVATURE:e}, {MAX_CURVATURE:e}] 1/m"
            ),
        ));
    }
    Ok((kappa, wheelbase, delta_max))
}

/// δ_max = min(|lower|, |upper|) of a steering joint, rad, read from the XML because URDF
/// parsers cannot tell a missing `<limit>` from `lower="0" upper="0"`.
///
/// # Errors
/// [`crate::Error::Invalid`] for a missing `<limit>` or bound, a zero bound, bounds that do not
/// straddle zero, or δ_max ≥ [`MAX_STEERING`].
fn steering_limit(ctx: &Ctx, joint: Node, name: &str) -> Result<Real> {
    let item = format!("joint '{name}'");
    let set_explicitly = "or set the curvature limit with <planner><max_curvature value=\"..\"/></planner>";
    let Some(limit) = element_children(joint).find(|c| c.has_tag_name("limit")) else {
        return Err(ctx.invalid(
            joint,
            item,
            format!(
                "steering joint has no <limit>, so its steering angle is unknown (URDF parsers \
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
    use super::super::summary::describe;
    use super::super::test_support::*;
    use super::super::{parse_robot_report, UrdfOptions};
    use crate::error::Error;
    use crate::robot::{CurvatureSource, FootprintShape};
    use std::path::Path;

    /// `min_turning_radius` R gives κ = 1/R.
    #[test]
    fn explicit_min_turning_radius() {
        let r =
            parse(&robot("<link name=\"base_link\"/><planner><point/><min_turning_radius value=\"2.5\"/></planner>"))
                .unwrap();
        assert_eq!(r.max_curvature, Some(0.4));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    /// The demo's limit comes out of frames composed through the chassis joint and the steering
    /// joints' `rpy="1.57 0 0"`: L = 1.7 m, δ = 0.6 rad.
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

    /// δ_max is the smaller bound of the tightest steering joint.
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

    /// An explicit limit is used as is, and the steering joints are not even checked.
    #[test]
    fn explicit_planner_limit_wins_over_steering() {
        // Even a steering joint without a limit is fine when the limit is explicit.
        let r = parse(&gz_demo("", "<planner><max_curvature value=\"0.25\"/></planner>")).unwrap();
        assert_eq!(r.max_curvature, Some(0.25));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    /// A pan joint carries no wheel: no Ackermann limit, and a warning that says why.
    #[test]
    fn vertical_joint_without_wheels_is_not_steering() {
        // A diff drive with a lidar pan joint: unconstrained, not a bogus Ackermann limit.
        let report = parse_robot_report(
            &robot(
                "<link name=\"base_link\"/><link name=\"lw\"/><link name=\"rw\"/><link name=\"pan\"/>\
             <joint name=\"lw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"lw\"/><origin xyz=\"0 0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"rw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"rw\"/><origin xyz=\"0 -0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"pan_joint\" type=\"revolute\"><parent link=\"base_link\"/>\
             <child link=\"pan\"/><origin xyz=\"0.3 0 0.4\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\
             <planner><point/></planner>",
            ),
            Path::new(FILE),
            &UrdfOptions::default(),
        )
        .unwrap();
        let r = &report.robot;
        assert_eq!(r.curvature_source, CurvatureSource::Unconstrained);
        assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
        assert!(
            report.warnings[0].contains("joint 'pan_joint' turns about a vertical axis without carrying a wheel"),
            "{:?}",
            report.warnings
        );
        assert_eq!(
            describe(r),
            "r: point footprint; curvature unconstrained: no <planner> limit and no steering joints"
        );
    }

    /// A horizontal cylinder counts as a wheel only where it reaches the ground.
    #[test]
    fn a_horizontal_cylinder_high_on_a_pan_joint_is_not_a_steered_wheel() {
        // A camera barrel (a horizontal cylinder) on a vertical pan joint 0.5 m up: no steering.
        let text = robot(
            "<link name=\"base_link\"><collision><geometry><box size=\"0.6 0.4 0.2\"/></geometry></collision>\
             </link><link name=\"rear\"/><joint name=\"rear_joint\" type=\"continuous\">\
             <parent link=\"base_link\"/><child link=\"rear\"/><axis xyz=\"0 1 0\"/></joint>\
             <link name=\"camera\"><collision><origin rpy=\"0 1.5707963267948966 0\"/><geometry>\
             <cylinder radius=\"0.03\" length=\"0.1\"/></geometry></collision></link>\
             <joint name=\"pan_joint\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"camera\"/>\
             <origin xyz=\"0.2 0 0.5\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
        );
        let report = parse_robot_report(&text, Path::new(FILE), &UrdfOptions::default()).unwrap();
        assert_eq!(report.robot.curvature_source, CurvatureSource::Unconstrained);
        assert!(report.warnings.iter().any(|w| w.contains("'pan_joint'")), "{:?}", report.warnings);
        // The same cylinder at wheel height is a steered wheel.
        let low = text.replace("xyz=\"0.2 0 0.5\"", "xyz=\"0.2 0 -0.07\"");
        let r = parse(&low).unwrap();
        let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = r.curvature_source else { panic!() };
        assert!(close(wheelbase, 0.2, 1e-12) && max_steering_angle == 1.0, "{wheelbase}");
    }

    /// Each way a steering `<limit>` can be unusable is its own error.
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

    /// The wheelbase needs fixed wheels in front of or behind the steering joints.
    #[test]
    fn steering_without_fixed_wheels_or_beside_them_is_invalid() {
        // Rear wheels removed: only the steered wheels are left.
        let text = gz_demo(LIMIT, "")
            .replace("type=\"continuous\"><parent link=\"chassis\"/>", "type=\"fixed\"><parent link=\"chassis\"/>");
        let err = assert_invalid(parse(&text), "steering joints 'left_steering_joint', 'right_steering_joint'");
        assert!(err.to_string().contains("no fixed wheel joints"), "{err}");
        // Steering behind the fixed wheels: x = 0.8 - 1.9 against 0.8 - 0.8, L = 1.1 m.
        let text = gz_demo(LIMIT, "").replace("xyz=\"0.9 ", "xyz=\"-1.9 ");
        let CurvatureSource::Ackermann { wheelbase, .. } = parse(&text).unwrap().curvature_source else { panic!() };
        assert!(close(wheelbase, 1.1, 1e-12), "{wheelbase}");
        // Steering beside the fixed wheels: no wheelbase.
        let text = gz_demo(LIMIT, "").replace("xyz=\"0.9 ", "xyz=\"-0.8 ");
        let err = assert_invalid(parse(&text), "steering joints");
        assert!(err.to_string().contains("in front of or behind"), "{err}");
    }

    /// Bad `<planner>` values are errors at the element (line 5, column 3 here).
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
        assert!(err.to_string().contains("max_sharpness, speed, ignore_link"), "{err}");
        let empty = robot("<link name=\"base_link\"/><planner/>");
        assert_invalid(parse(&empty), "planner");
    }
}
