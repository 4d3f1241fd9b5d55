//! What a certificate says in words: one word for machines ([`failure_kind`], the JSON
//! reports' `failure` and the SVG legend) and a sentence for people ([`failure_message`], exit
//! code 5's message and `check`'s). Here, beside the verdicts, so that every layer that reports
//! a certificate (the writers in [`crate::output`], the re-certification of maneuver reports)
//! says the same thing.

use super::{At, Certificate, Verdict};
use crate::geometry::Real;
use crate::world::World;

/// Why a path is not feasible, in one word for machines: the JSON report's `failure` and the
/// SVG legend; `None` when it is feasible. An inconclusive certificate says so rather than
/// claim a collision it did not find.
pub fn failure_kind(cert: &Certificate) -> Option<&'static str> {
    // A sharpness violation is a curvature failure: both are limits of the steering.
    match (cert.collision_free(), cert.curvature_ok() && cert.sharpness_ok(), cert.in_bounds()) {
        (true, true, true) => None,
        _ if cert.inconclusive() => Some("inconclusive"),
        (false, false, _) => Some("collision_and_curvature"),
        (false, true, _) => Some("collision"),
        (true, false, _) => Some("curvature"),
        (true, true, false) => Some("out_of_bounds"),
    }
}

/// A human sentence on what failed, for exit code 5: never empty for a certificate that is not
/// feasible (every way [`Certificate::feasible`] can be false has its own clause).
pub fn failure_message(cert: &Certificate, limit: Option<Real>, world: &World) -> String {
    let mut parts = Vec::new();
    if let Some(v) = cert.first_collision {
        let o = v.obstacle.map_or("an obstacle".to_string(), |o| {
            format!("obstacle {o} ({})", world.obstacles().get(o).map_or("?", |x| x.shape.kind()))
        });
        parts.push(format!("the footprint hits {o} at ({:.3}, {:.3}), {:.3} m deep", v.x, v.y, v.depth));
    } else if !cert.collision_free() {
        parts.push(
            "collision-freedom could not be proven (the certifier's step budget ran out, or the curve has a cusp \
             where the heading jumps)"
                .to_string(),
        );
    }
    if !cert.curvature_ok() && cert.max_curvature.is_infinite() {
        parts.push(format!(
            "the path has corners (the heading jumps: infinite curvature), above the limit {:.4} 1/m",
            limit.unwrap_or(Real::INFINITY)
        ));
    } else if !cert.curvature_ok() {
        let limit = limit.unwrap_or(Real::INFINITY);
        if cert.max_curvature > limit {
            parts.push(format!(
                "curvature reaches {:.4} 1/m (proven bound {:.4}), above the limit {limit:.4} 1/m",
                cert.max_curvature, cert.max_curvature_bound
            ));
        } else {
            // The attained maximum is within the limit, but its proven upper bound is not.
            parts.push(format!(
                "the curvature's proven upper bound {:.4} 1/m is above the limit {limit:.4} 1/m (largest value \
                 found {:.4} 1/m)",
                cert.max_curvature_bound, cert.max_curvature
            ));
        }
    }
    let (max, bound) = (cert.max_sharpness.unwrap_or(Real::NAN), cert.max_sharpness_bound.unwrap_or(Real::NAN));
    match cert.sharpness {
        Verdict::Proven => {}
        Verdict::Violated { at, by } => {
            let at = match at {
                At::Arc { s } => format!("{s:.3} m from the start"),
                At::Sample { index } => format!("at sample {index}"),
            };
            parts.push(if by.is_infinite() {
                format!("the curvature jumps {at} (unbounded sharpness |dκ/ds|)")
            } else {
                format!("sharpness |dκ/ds| reaches {max:.4} 1/m² {at} (proven bound {bound:.4}), {by:.4} 1/m² above the limit")
            });
        }
        Verdict::Unproven { .. } => parts.push(format!(
            "the sharpness |dκ/ds| could not be proven within the limit (proven bound {bound:.4} 1/m², largest value \
             found {max:.4} 1/m²)"
        )),
    }
    if let Some(v) = cert.first_out_of_bounds {
        parts.push(format!("the footprint leaves the map bounds at ({:.3}, {:.3}) by {:.3} m", v.x, v.y, v.depth));
    } else if !cert.in_bounds() {
        parts.push(
            "staying inside the map bounds could not be proven (the bounds check ran out of subdivisions)".into(),
        );
    }
    if parts.is_empty() && !cert.feasible() {
        parts.push("the certificate is not conclusive".into());
    }
    parts.join("; ")
}
