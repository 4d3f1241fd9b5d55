//! The sharpness limit σ_max (1/m², the most |dκ/ds| may be): given in `<planner>`, derived from
//! the steering joints' rate limit and a declared speed, or none.
//!
//! [`sharpness_limit`] tries, in this order:
//!
//! 1. **Explicit**: `<planner><max_sharpness value="σ"/></planner>` (1/m²), read by
//!    [`sharpness_value`]: finite, positive and within [[`MIN_SHARPNESS`], [`MAX_SHARPNESS`]].
//! 2. **Steering rate**: when the curvature limit comes from Ackermann steering (so the wheelbase
//!    L is known) and `<planner><speed value="v"/></planner>` (m/s) says how fast the robot
//!    drives, σ_max = δ̇_max / (L · v), with δ̇_max the smallest `<limit velocity>` (rad/s) of the
//!    steering joints. Why that is safe: with κ = tan(δ) / L,
//!
//!    ```text
//!    dδ/dt = dδ/dκ · dκ/ds · ds/dt = L cos²δ · dκ/ds · v ≤ L · σ_max · v = δ̇_max
//!    ```
//!
//!    at every speed up to v (cos²δ ≤ 1). A joint without a velocity limit (URDF 1.2 reads a
//!    missing one as ∞) does not bound the rate; a zero or negative one is an error, since a
//!    speed was declared to derive σ from it.
//! 3. Otherwise **unconstrained**. A declared `<speed>` that derives nothing (an explicit
//!    curvature limit, so no wheelbase; no steering joints; no finite steering velocity) is
//!    reported in the warnings. The converse is not: URDF before 1.2 requires every joint limit
//!    to carry a velocity, so a steering velocity without a speed is the common case, not a
//!    forgotten declaration.
//!
//! For `robots/ackermann-car.urdf` (L = 0.9 m, steering joints at 1.0 rad/s), a speed of
//! 1.5 m/s would give
//!
//! ```text
//! σ_max = 1.0 / (0.9 · 1.5) = 0.741 1/m²
//! ```

use super::curvature::{positive_value, CurvatureLimit, Planner};
use super::model::Model;
use super::xml::{element_children, Ctx};
use super::{MAX_SHARPNESS, MIN_SHARPNESS};
use crate::error::Result;
use crate::geometry::Real;
use crate::robot::{CurvatureSource, SharpnessSource};
use roxmltree::Node;

/// σ (1/m²) from a `<max_sharpness>` element `c`, checked to be positive, finite and within
/// [[`MIN_SHARPNESS`], [`MAX_SHARPNESS`]].
///
/// # Errors
/// [`crate::Error::Invalid`] at `c`, naming `item`.
pub(super) fn sharpness_value(ctx: &Ctx, c: Node, item: &str) -> Result<Real> {
    let (sigma, text) = positive_value(ctx, c, item, "1/m²")?;
    if !(MIN_SHARPNESS..=MAX_SHARPNESS).contains(&sigma) {
        return Err(ctx.invalid(
            c,
            item,
            format!(
                "value {text} is out of the supported range [{MIN_SHARPNESS:e}, {MAX_SHARPNESS:e}] 1/m²; \
                 leave the limit out for a robot whose curvature may change abruptly"
            ),
        ));
    }
    Ok(sigma)
}

/// v (m/s) from a `<speed>` element `c`: positive and finite.
///
/// # Errors
/// [`crate::Error::Invalid`] at `c`, naming `item`.
pub(super) fn speed_value(ctx: &Ctx, c: Node, item: &str) -> Result<Real> {
    positive_value(ctx, c, item, "m/s").map(|(v, _)| v)
}

/// The robot's sharpness limit and where it came from: the explicit one, else the steering
/// rate's, else none (see the module docs). `curvature` is the robot's curvature limit, whose
/// wheelbase and steering joints the derivation uses.
///
/// # Errors
/// [`crate::Error::Invalid`] for a steering joint whose velocity limit is zero or negative, or a
/// derived σ out of the supported range (at the `<speed>` element).
pub(super) fn sharpness_limit(
    ctx: &Ctx,
    planner: &Planner,
    model: &Model,
    curvature: &CurvatureLimit,
    warnings: &mut Vec<String>,
) -> Result<(Option<Real>, SharpnessSource)> {
    if let Some(sigma) = planner.sharpness {
        return Ok((Some(sigma), SharpnessSource::Explicit));
    }
    let Some((speed_node, speed)) = planner.speed else {
        return Ok((None, SharpnessSource::Unconstrained));
    };
    let unconstrained = |why: &str, warnings: &mut Vec<String>| -> Result<(Option<Real>, SharpnessSource)> {
        warnings.push(format!(
            "{}: <planner><speed> is declared, but {why}, so no sharpness limit is derived from a steering \
             rate and curvature may change abruptly; give it with <planner><max_sharpness value=\"..\"/></planner> \
             (or --max-sharpness)",
            ctx.path.display()
        ));
        Ok((None, SharpnessSource::Unconstrained))
    };
    let wheelbase = match curvature.source {
        CurvatureSource::Ackermann { wheelbase, .. } => wheelbase,
        CurvatureSource::Explicit => {
            return unconstrained("the curvature limit is explicit, so the wheelbase is not read", warnings)
        }
        _ => return unconstrained("the robot has no steering joints", warnings),
    };
    let mut max_steering_rate = Real::INFINITY;
    for &s in &curvature.steering {
        let joint = &model.joints[s];
        if let Some(rate) = steering_rate(ctx, joint.node, joint.name)? {
            max_steering_rate = max_steering_rate.min(rate);
        }
    }
    if !max_steering_rate.is_finite() {
        let names: Vec<String> = curvature.steering.iter().map(|&s| format!("'{}'", model.joints[s].name)).collect();
        return unconstrained(
            &format!(
                "steering joint{} {} set no velocity limit",
                if names.len() == 1 { "" } else { "s" },
                names.join(", ")
            ),
            warnings,
        );
    }
    let sigma = max_steering_rate / (wheelbase * speed);
    if !(MIN_SHARPNESS..=MAX_SHARPNESS).contains(&sigma) {
        return Err(ctx.invalid(
            speed_node,
            "planner/speed",
            format!(
                "the sharpness limit δ̇_max / (L · v) = {max_steering_rate} rad/s / ({wheelbase} m · {speed} m/s) \
                 = {sigma:e} 1/m² is out of the supported range [{MIN_SHARPNESS:e}, {MAX_SHARPNESS:e}] 1/m²; \
                 give it with <planner><max_sharpness value=\"..\"/></planner>"
            ),
        ));
    }
    Ok((Some(sigma), SharpnessSource::SteeringRate { max_steering_rate, wheelbase, speed }))
}

/// A steering joint's `<limit velocity>`, rad/s, or `None` when it sets none (absent, which URDF
/// 1.2 reads as ∞, or ∞ itself).
///
/// # Errors
/// [`crate::Error::Invalid`] at the `<limit>` for a velocity of zero or less.
fn steering_rate(ctx: &Ctx, joint: Node, name: &str) -> Result<Option<Real>> {
    let Some(limit) = element_children(joint).find(|c| c.has_tag_name("limit")) else { return Ok(None) };
    let Some(text) = limit.attribute("velocity") else { return Ok(None) };
    // Validated to be a number (or ±inf) already; the fallback is unreachable.
    let rate = text.trim().parse::<Real>().unwrap_or(Real::NAN);
    if rate == Real::INFINITY {
        return Ok(None);
    }
    if !(rate > 0.0) {
        return Err(ctx.invalid(
            limit,
            format!("joint '{name}' <limit> velocity"),
            format!(
                "steering velocity limit {text} rad/s: <planner><speed> derives the sharpness limit from it, so \
                 it must be positive; give the joint's real steering rate, or the limit with \
                 <planner><max_sharpness value=\"..\"/></planner>"
            ),
        ));
    }
    Ok(Some(rate))
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::super::{parse_robot_report, UrdfOptions, MAX_SHARPNESS};
    use crate::error::Error;
    use crate::robot::{CurvatureSource, SharpnessSource};
    use std::path::Path;

    /// A steering limit with the given velocity (rad/s), ±0.6 rad as [`LIMIT`].
    fn limit_with_velocity(velocity: &str) -> String {
        format!("<limit lower=\"-0.6\" upper=\"0.6\" effort=\"25\" velocity=\"{velocity}\"/>")
    }

    /// `max_sharpness` σ is used as is, whatever the steering joints and speed say.
    #[test]
    fn explicit_max_sharpness() {
        let r = parse(&robot("<link name=\"base_link\"/><planner><point/><max_sharpness value=\"0.4\"/></planner>"))
            .unwrap();
        assert_eq!((r.max_sharpness, r.sharpness_source), (Some(0.4), SharpnessSource::Explicit));
        // An explicit σ wins over a derivable one.
        let both = gz_demo(LIMIT, "<planner><max_sharpness value=\"2.5\"/><speed value=\"1.5\"/></planner>");
        let r = parse(&both).unwrap();
        assert_eq!((r.max_sharpness, r.sharpness_source), (Some(2.5), SharpnessSource::Explicit));
        // The curvature limit is untouched: still the demo's Ackermann one.
        assert!(matches!(r.curvature_source, CurvatureSource::Ackermann { .. }));
        assert!(close(r.max_curvature.unwrap(), 0.6f64.tan() / 1.7, 1e-12));
    }

    /// σ = δ̇_max / (L · v): the demo's L = 1.7 m, the slowest steering joint's 0.6 rad/s, and
    /// v = 1.5 m/s.
    #[test]
    fn sharpness_derived_from_steering_rate_and_speed() {
        // The left joint steers at 0.8 rad/s, the right one at 0.6: the slower one counts.
        let text = gz_demo(&limit_with_velocity("0.6"), "<planner><speed value=\"1.5\"/></planner>").replacen(
            &limit_with_velocity("0.6"),
            &limit_with_velocity("0.8"),
            1,
        );
        let report = parse_robot_report(&text, Path::new(FILE), &UrdfOptions::default()).unwrap();
        let r = &report.robot;
        let SharpnessSource::SteeringRate { max_steering_rate, wheelbase, speed } = r.sharpness_source else {
            panic!("{:?}", r.sharpness_source)
        };
        assert_eq!((max_steering_rate, speed), (0.6, 1.5));
        assert!(close(wheelbase, 1.7, 1e-12), "{wheelbase}");
        let sigma = r.max_sharpness.unwrap();
        assert!(close(sigma, 0.6 / (1.7 * 1.5), 1e-12), "{sigma}");
        assert!(close(sigma, 0.235_294_117_647, 1e-12), "{sigma}");
        assert!(report.warnings.is_empty(), "{:?}", report.warnings);
        // A joint with no velocity limit (∞) does not bound the rate: the other one counts.
        let text = text.replacen(&limit_with_velocity("0.8"), &limit_with_velocity("inf"), 1);
        let r = parse(&text).unwrap();
        assert!(close(r.max_sharpness.unwrap(), 0.6 / (1.7 * 1.5), 1e-12));
    }

    /// A speed with no steering rate to go with it, or a steering rate with no speed, derives
    /// nothing; only a declared speed that derives nothing is a warning.
    #[test]
    fn missing_pieces_leave_the_sharpness_unconstrained() {
        let load = |text: &str| parse_robot_report(text, Path::new(FILE), &UrdfOptions::default()).unwrap();
        let speed = "<planner><speed value=\"1.5\"/></planner>";
        // A steering velocity (1 rad/s in LIMIT) and no speed: silent, URDF < 1.2 requires it.
        let report = load(&gz_demo(LIMIT, ""));
        assert_eq!(
            (report.robot.max_sharpness, &report.robot.sharpness_source),
            (None, &SharpnessSource::Unconstrained)
        );
        assert!(report.warnings.is_empty(), "{:?}", report.warnings);
        // A speed and steering joints without a finite velocity.
        for velocity in ["inf", "INF"] {
            let report = load(&gz_demo(&limit_with_velocity(velocity), speed));
            assert_eq!(report.robot.sharpness_source, SharpnessSource::Unconstrained);
            assert_eq!(report.robot.max_sharpness, None);
            assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
            let w = &report.warnings[0];
            assert!(w.contains("'left_steering_joint', 'right_steering_joint' set no velocity limit"), "{w}");
            assert!(w.starts_with(FILE) && w.contains("<max_sharpness"), "{w}");
        }
        // A speed and an explicit curvature limit: no wheelbase is read.
        let report = load(&gz_demo(LIMIT, "<planner><max_curvature value=\"0.3\"/><speed value=\"1.5\"/></planner>"));
        assert_eq!(report.robot.sharpness_source, SharpnessSource::Unconstrained);
        assert!(report.warnings[0].contains("the curvature limit is explicit"), "{:?}", report.warnings);
        // A speed on a robot without steering joints.
        let report = load(&robot("<link name=\"base_link\"/><planner><point/><speed value=\"1\"/></planner>"));
        assert_eq!(report.robot.sharpness_source, SharpnessSource::Unconstrained);
        assert!(report.warnings[0].contains("no steering joints"), "{:?}", report.warnings);
    }

    /// Bad `<max_sharpness>` and `<speed>` values are errors at the element (line 5, column 3
    /// here), naming it and saying why.
    #[test]
    fn bad_sharpness_and_speed_values_are_errors_at_the_element() {
        let cases = [
            ("max_sharpness", "-1", "positive finite number (1/m²)"),
            ("max_sharpness", "0", "positive finite number (1/m²)"),
            ("max_sharpness", "NaN", "positive finite number (1/m²)"),
            ("max_sharpness", "inf", "positive finite number (1/m²)"),
            ("max_sharpness", "fast", "\"fast\" is not a number"),
            ("max_sharpness", "1e-12", "out of the supported range [1e-9, 1e9] 1/m²"),
            ("max_sharpness", "2e9", "out of the supported range [1e-9, 1e9] 1/m²"),
            ("speed", "-1.5", "positive finite number (m/s)"),
            ("speed", "0", "positive finite number (m/s)"),
            ("speed", "NaN", "positive finite number (m/s)"),
            ("speed", "", "\"\" is not a number"),
        ];
        for (element, value, why) in cases {
            let text = robot(&format!(
                "<link name=\"base_link\"/>\n<planner>\n  <{element} value=\"{value}\"/>\n  <point/>\n</planner>"
            ));
            let err = assert_invalid(parse(&text), &format!("planner/{element}"));
            let Error::Invalid { location: Some(l), message, .. } = &err else { panic!("{err:?}") };
            assert_eq!((l.line, l.column), (5, 3), "{err}");
            assert!(message.contains(why), "{element}={value}: {err}");
        }
        let missing = robot("<link name=\"base_link\"/><planner><point/><speed/></planner>");
        assert!(assert_invalid(parse(&missing), "planner/speed").to_string().contains("missing value"));
        let twice = robot(
            "<link name=\"base_link\"/><planner><point/><max_sharpness value=\"1\"/>\
             <max_sharpness value=\"2\"/></planner>",
        );
        assert!(assert_invalid(parse(&twice), "planner/max_sharpness").to_string().contains("already given"));
        // The upper bound itself is accepted.
        let edge = robot(&format!(
            "<link name=\"base_link\"/><planner><point/><max_sharpness value=\"{MAX_SHARPNESS:e}\"/></planner>"
        ));
        assert_eq!(parse(&edge).unwrap().max_sharpness, Some(MAX_SHARPNESS));
    }

    /// With a speed declared, a zero or negative steering velocity is an error at the joint's
    /// `<limit>`; a derived σ out of range is one at `<speed>`.
    #[test]
    fn unusable_steering_rates_are_errors() {
        let speed = "<planner><speed value=\"1.5\"/></planner>";
        for velocity in ["0", "-1"] {
            let err = assert_invalid(
                parse(&gz_demo(&limit_with_velocity(velocity), speed)),
                "joint 'left_steering_joint' <limit> velocity",
            );
            assert!(err.to_string().contains(&format!("steering velocity limit {velocity} rad/s")), "{err}");
        }
        // Without a speed the same joints load: the velocity is not used.
        assert_eq!(parse(&gz_demo(&limit_with_velocity("0"), "")).unwrap().max_sharpness, None);
        // 1e-12 rad/s at 1e6 m/s: σ ≈ 5.9e-19 1/m², below the range.
        let text = gz_demo(&limit_with_velocity("1e-12"), "<planner><speed value=\"1e6\"/></planner>");
        let err = assert_invalid(parse(&text), "planner/speed");
        assert!(err.to_string().contains("out of the supported range"), "{err}");
    }
}
