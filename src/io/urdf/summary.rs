//! Text about a loaded robot: the one-line summary, the extents, the convex outline and the
//! Nav2 parameters that `slimepath info` and `slimepath export-nav2` print.
//!
//! These read only the [`Robot`] (and the [`RobotReport`] of how its footprint was made), so
//! they serve robots from any source, not only URDF. For `robots/ackermann-car.urdf`:
//!
//! ```text
//! robot ackermann_car: footprint 6 pieces (3 rectangles, 1 disc, 2 polygons), circumradius 1.092 m; κ_max 0.607 /m (R_min 1.647 m) from Ackermann steering (wheelbase 0.900 m, δ_max 0.500 rad)
//!   max sharpness: 0.607 1/m² (from <planner> in the URDF)
//!   extents: x [-0.1500, 1.0558] m, y [-0.3270, 0.3325] m
//!   nav2 footprint: "[[-0.15, -0.3], [0.788, -0.328], [1.013, -0.328], [1.05, -0.3], …, [-0.15, 0.3]]"
//!   link chassis: fixed
//!   link rear_left_wheel: spins on joint 'rear_left_wheel_joint' (same outline at every angle)
//!   link front_left_wheel: swept through joint 'front_left_steering_joint' [-0.55, 0.5] rad
//!   …
//! ```
//!
//! Nav2 takes a footprint as *one* polygon, so [`convex_outline`] gives the hull of all pieces,
//! which contains the footprint; its coordinates are rounded *outwards* to the millimetre, so
//! the rounded polygon still contains it.

use super::RobotReport;
use crate::geometry::polygon::convex_hull_xy;
use crate::geometry::Real;
use crate::robot::{CurvatureSource, Footprint, FootprintShape, Robot, SharpnessSource};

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

/// The sharpness limit and where it came from, as `info` prints it: `max sharpness: 0.741 1/m²
/// (from steering rate 1.000 rad/s, wheelbase 0.900 m, speed 1.500 m/s)`, or `max sharpness:
/// none (...)` without one.
///
/// ```
/// use slimepath::io::urdf::describe_sharpness;
/// use slimepath::robot::{Robot, SharpnessSource};
///
/// let mut r = Robot::paper_point();
/// assert!(describe_sharpness(&r).starts_with("max sharpness: none"));
/// r.max_sharpness = Some(0.4);
/// r.sharpness_source = SharpnessSource::SteeringRate { max_steering_rate: 0.6, wheelbase: 1.0, speed: 1.5 };
/// assert_eq!(
///     describe_sharpness(&r),
///     "max sharpness: 0.400 1/m² (from steering rate 0.600 rad/s, wheelbase 1.000 m, speed 1.500 m/s)"
/// );
/// ```
pub fn describe_sharpness(robot: &Robot) -> String {
    let Some(sigma) = robot.max_sharpness else {
        return "max sharpness: none (curvature may change abruptly: no <planner><max_sharpness>, nor a \
                steering velocity limit with a <planner><speed>)"
            .to_string();
    };
    format!("max sharpness: {sigma:.3} 1/m² ({})", sharpness_origin(&robot.sharpness_source))
}

/// Where a sharpness limit came from, in words.
fn sharpness_origin(source: &SharpnessSource) -> String {
    match source {
        SharpnessSource::Explicit => "from <planner> in the URDF".to_string(),
        SharpnessSource::SteeringRate { max_steering_rate, wheelbase, speed } => {
            format!("from steering rate {max_steering_rate:.3} rad/s, wheelbase {wheelbase:.3} m, speed {speed:.3} m/s")
        }
        SharpnessSource::Override => "set by override".to_string(),
        SharpnessSource::Unconstrained => "source unknown".to_string(),
    }
}

/// The footprint's extents in `base_link`, `[[x_min, x_max], [y_min, y_max]]` in m (exact for
/// discs and rectangles); `None` for a point.
pub fn extents(footprint: &Footprint) -> Option<[[Real; 2]; 2]> {
    let mut e = [[Real::INFINITY, Real::NEG_INFINITY]; 2];
    for piece in footprint.pieces() {
        let points = match piece {
            FootprintShape::Disc { center, radius } => {
                vec![[center[0] - radius, center[1] - radius], [center[0] + radius, center[1] + radius]]
            }
            other => other.outline(),
        };
        for p in points {
            for k in 0..2 {
                e[k][0] = e[k][0].min(p[k]);
                e[k][1] = e[k][1].max(p[k]);
            }
        }
    }
    (!footprint.is_point()).then_some(e)
}

/// The footprint's convex outline, counter-clockwise in `base_link` (m): the hull of every piece,
/// discs as the 16-gons circumscribing them, so it contains the footprint (Nav2's `footprint`
/// parameter is one polygon). Empty for a point. The same as [`Footprint::convex_outline`].
pub fn convex_outline(footprint: &Footprint) -> Vec<[Real; 2]> {
    footprint.convex_outline()
}

/// Coordinates rounded away from zero to the millimetre, as `[[x, y], ...]` (Nav2's string form).
fn nav2_polygon(footprint: &Footprint) -> String {
    // Away from zero, except for values within rounding noise of a millimetre (so 1e-17 stays 0).
    let outward = |v: Real| {
        let q = v * 1000.0;
        let q = if (q - q.round()).abs() < 1e-6 {
            q.round()
        } else if q > 0.0 {
            q.ceil()
        } else {
            q.floor()
        };
        q / 1000.0 + 0.0
    };
    let rounded: Vec<[Real; 2]> = convex_outline(footprint).iter().map(|p| [outward(p[0]), outward(p[1])]).collect();
    // Rounding can make points coincide or collinear; the hull drops them again.
    let points = convex_hull_xy(&rounded);
    let poly: Vec<String> = points.iter().map(|p| format!("[{}, {}]", p[0], p[1])).collect();
    format!("[{}]", poly.join(", "))
}

/// The Nav2 parameters a user would otherwise type by hand, as YAML: `robot_radius` for a disc
/// centred on `base_link` (or a point), else `footprint` (the convex outline, see
/// [`convex_outline`]); Smac's `minimum_turning_radius` (m) when the robot has a curvature
/// limit; and the sharpness limit as a comment, since no Nav2 planner or smoother takes a
/// curvature-rate limit (the YAML stays valid for Nav2).
pub fn nav2_parameters(report: &RobotReport) -> String {
    let robot = &report.robot;
    let mut out = format!("# Nav2 parameters for robot '{}' (slimepath export-nav2)\n", robot.name);
    out.push_str("# costmaps (local_costmap and global_costmap ros__parameters):\n");
    match (robot.footprint.is_point(), robot.footprint.centered_disc_radius()) {
        (true, _) => out.push_str("robot_radius: 0.0\n"),
        (false, Some(r)) => out.push_str(&format!("robot_radius: {r}\n")),
        (false, None) => out.push_str(&format!("footprint: \"{}\"\n", nav2_polygon(&robot.footprint))),
    }
    out.push_str("# planner_server, Smac Hybrid-A* or State Lattice (m):\n");
    match robot.min_turning_radius() {
        Some(r) => out.push_str(&format!("minimum_turning_radius: {r}\n")),
        None => out.push_str("# minimum_turning_radius: not set, the robot has no curvature limit\n"),
    }
    // A comment, not a key: Nav2 has no sharpness parameter, and an unknown key would only be
    // ignored (or refused by a strict parameter file check).
    match robot.max_sharpness {
        Some(s) => out.push_str(&format!(
            "# max_sharpness: {s} 1/m² (slimepath only, no Nav2 parameter: the most |dκ/ds| may be; {})\n",
            sharpness_origin(&robot.sharpness_source)
        )),
        None => out.push_str("# max_sharpness: not set, the robot has no sharpness limit\n"),
    }
    out
}

/// The `info` text for a robot report: the one-line summary, the sharpness limit, the extents, the convex outline as
/// a Nav2 `footprint` parameter (rounded outwards to the millimetre), the links that make it up
/// and those excluded.
pub fn describe_report(report: &RobotReport) -> String {
    let robot = &report.robot;
    let mut out = format!("robot {}\n  {}\n", describe(robot), describe_sharpness(robot));
    match extents(&robot.footprint) {
        None => out.push_str("  footprint: a point\n"),
        Some([x, y]) => {
            out.push_str(&format!(
                "  extents: x [{:.4}, {:.4}] m, y [{:.4}, {:.4}] m{}\n",
                x[0],
                x[1],
                y[0],
                y[1],
                if report.from_visual { " (from <visual> geometry)" } else { "" }
            ));
            out.push_str(&format!("  nav2 footprint: \"{}\"\n", nav2_polygon(&robot.footprint)));
        }
    }
    for (name, how) in &report.links {
        out.push_str(&format!("  link {name}: {how}\n"));
    }
    for (name, why) in &report.excluded {
        out.push_str(&format!("  excluded {name}: {why}\n"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::*;

    /// The summary names the pieces, the circumradius and where the limit came from.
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
