//! The search's motion primitives: the arcs-and-lines lattice's, and the continuous-curvature
//! lattice's curvature levels and clothoid ramps (see [`super::SearchConfig::max_sharpness`]).

use super::arc::{Arc, Gear, Motion};
use super::{cc, SearchConfig};
use crate::geometry::Real;
use std::f64::consts::TAU;

/// The curvature levels of a continuous-curvature lattice: κ_max split into `levels` steps of
/// `dk` (1/m); a ramp primitive goes from one level to the next along a clothoid.
#[derive(Debug, Clone, Copy)]
pub(super) struct CurvatureLevels {
    pub(super) limits: cc::CcLimits,
    pub(super) levels: i32,
    pub(super) dk: Real,
    /// |dκ/ds| of the ramp primitives, 1/m² (≤ σ_max).
    pub(super) ramp_sharpness: Real,
}

impl CurvatureLevels {
    pub(super) fn new(limits: cc::CcLimits, step: Real) -> Self {
        // Three levels (−κ_max, 0, κ_max), joined by full ramps: measured on the suite against
        // levels one primitive's ramp apart (9 for the car), whose lattice is three times as
        // large: the tracks and two rack problems ran out of 180,000 expansions there and are
        // found in 17,000-61,000 here, at lengths within 1-3 % of the arcs' route.
        let levels = 1;
        // A ramp at least one primitive long, so that it leaves its cell: at σ_max, or gentler
        // when σ_max would ramp to κ_max within less than `step`.
        let ramp_sharpness = limits.sharpness.min(limits.kappa_max / step);
        CurvatureLevels { limits, levels, dk: limits.kappa_max / levels as Real, ramp_sharpness }
    }
}

/// The primitives from a state at curvature level `level` of a continuous-curvature lattice:
/// in each gear, hold the curvature for `step` m (an arc, or a line at level 0) or ramp it to
/// the next level along a clothoid; turns on the spot (from `arc_primitives`) only at level 0.
pub(super) fn cc_primitives_at(
    config: &SearchConfig,
    cc: &CurvatureLevels,
    step: Real,
    level: i32,
    arc_primitives: &[Motion],
) -> Vec<Motion> {
    let mut gears = vec![Gear::Forward];
    if config.reverse {
        gears.push(Gear::Reverse);
    }
    let kappa = level as Real * cc.dk;
    let mut out = Vec::with_capacity(7);
    for gear in gears {
        for change in [0, 1, -1] {
            if (level + change).abs() > cc.levels {
                continue;
            }
            let arc = if change == 0 {
                Arc::new(kappa, step)
            } else {
                Arc::clothoid(kappa, change as Real * cc.ramp_sharpness, cc.dk / cc.ramp_sharpness)
            };
            out.push(Motion::Drive { arc, gear });
        }
    }
    if level == 0 {
        out.extend(arc_primitives.iter().filter(|m| matches!(m, Motion::Spin { .. })));
    }
    out
}

/// The motion primitives: forward arcs at 0, ±κ_max and ±κ_max/2, all `step` m long; the same
/// in reverse when the robot may reverse; and turns of one heading bin each way on the spot
/// when it may turn in place.
pub(super) fn primitives(config: &SearchConfig, kappa_max: Real, step: Real, bins: usize) -> Vec<Motion> {
    let curvatures = [0.0, kappa_max, -kappa_max, 0.5 * kappa_max, -0.5 * kappa_max];
    let mut gears = vec![Gear::Forward];
    if config.reverse {
        gears.push(Gear::Reverse);
    }
    let mut out: Vec<Motion> = gears
        .iter()
        .flat_map(|&gear| curvatures.iter().map(move |&kappa| Motion::Drive { arc: Arc::new(kappa, step), gear }))
        .collect();
    if config.rotate_in_place {
        let bin = TAU / bins as Real;
        out.push(Motion::Spin { angle: bin });
        out.push(Motion::Spin { angle: -bin });
    }
    out
}
