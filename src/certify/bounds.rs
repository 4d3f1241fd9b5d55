//! The bounds proof: the swept footprint stays inside the map's axis-aligned bounds.
//!
//! Conservative advancement (the collision sweep) cannot be used here: a point robot starts and
//! ends exactly on the boundary of many maps, where the margin is 0 and advancement would never
//! move. Instead each piece of the path is split by branch and bound. On a parameter interval
//! [a, b] the footprint's extent towards a wall is at least
//!
//! ```text
//! Bernstein lower bound of the root-link coordinate on [a, b]
//!   + the footprint's extent at the mid heading
//!   − R · Δθ                (R the circumradius, |Δθ| ≤ κ · speed · (b − a) / 2)
//! ```
//!
//! so when that margin is ≥ −tolerance for all four walls, the interval is proven inside. When
//! the footprint at the interval's midpoint itself sticks out, that is a violation, reported
//! with its depth. Otherwise the interval is split.
//!
//! A turn in place is the same with the root link fixed: only the rotation term remains, R
//! times the turn over the interval. Each piece has a budget of [`SUBDIVISIONS`] intervals;
//! a footprint that grazes a wall for longer than the budget can resolve is *unproven*, not
//! inside. The slack [`super::CertifyConfig::bounds_tolerance`] lets a point robot start and
//! end exactly on the boundary, as many maps place it.

use super::curvature::SegmentPolys;
use super::verdict::Why;
use super::{CertifyConfig, Violation};
use crate::geometry::curve::{segment_arc_length, Segment};
use crate::geometry::poly::{self, Poly4};
use crate::geometry::{Point, Pose, Real};
use crate::robot::Footprint;
use crate::world::World;

/// Intervals the branch and bound may split per piece before it gives up as unproven: enough to
/// resolve a graze of 1e-10 of a segment, a bounded cost on any input.
const SUBDIVISIONS: usize = 200_000;

/// What the bounds proof found on one piece of the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum BoundsOutcome {
    /// Inside on the whole piece.
    Inside,
    /// Outside at the given place.
    Outside(Violation),
    /// Neither could be shown.
    Unproven(Why),
}

/// Proves the swept footprint stays inside the map bounds on one cubic segment that starts at
/// arc length `s0` (m) along the path (see the module docs).
///
/// Depth first over parameter intervals, starting with [0, 1]: each interval's midpoint pose
/// is checked exactly (a violation there ends the proof), then the interval's proven margin;
/// an interval whose margin is not proven is halved. A violation is reported at the first
/// midpoint found outside, which is the first along the segment only up to the search order.
pub(super) fn bounds_check(
    (seg, p, s0): (&Segment, &SegmentPolys, Real),
    world: &World,
    fp: &Footprint,
    config: &CertifyConfig,
) -> BoundsOutcome {
    let s_at = |u: Real| s0 + segment_arc_length(seg, 0.0, u, 8);
    let radius = fp.circumradius();
    let b = world.bounds();
    let x: Poly4 = [seg.cx[0], seg.cx[1], seg.cx[2], seg.cx[3], 0.0];
    let y: Poly4 = [seg.cy[0], seg.cy[1], seg.cy[2], seg.cy[3], 0.0];
    let tol = config.bounds_tolerance;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget = SUBDIVISIONS;
    while let Some((ua, ub)) = stack.pop() {
        budget -= 1;
        let m = 0.5 * (ua + ub);
        if budget == 0 {
            return BoundsOutcome::Unproven(Why::SubdivisionBudget { s: s_at(m) });
        }
        let pos = seg.position(m);
        let d = seg.du(m);
        let pose = Pose::new(pos, d.y.atan2(d.x));
        let aabb = World::footprint_aabb(fp, &pose);
        let exact = b.inner_margin(&aabb);
        if exact.is_nan() {
            return BoundsOutcome::Unproven(Why::NotANumber);
        }
        if exact < -tol {
            let t = seg.t0 + m * seg.h;
            let v = Violation { s: s_at(m), t, x: pos.x, y: pos.y, obstacle: None, depth: -exact };
            return BoundsOutcome::Outside(v);
        }
        let rot = if radius > 0.0 {
            radius * p.curvature_bound(ua, ub) * p.speed_bound(ua, ub) * (ub - ua) / 2.0
        } else {
            0.0
        };
        let (xlo, xhi) = poly::range_bounds(&x, ua, ub);
        let (ylo, yhi) = poly::range_bounds(&y, ua, ub);
        // Footprint extents relative to the root link at the mid heading.
        let (ex0, ex1) = (aabb.mins.x - pos.x, aabb.maxs.x - pos.x);
        let (ey0, ey1) = (aabb.mins.y - pos.y, aabb.maxs.y - pos.y);
        let lower =
            (xlo + ex0 - b.min.x).min(b.max.x - (xhi + ex1)).min(ylo + ey0 - b.min.y).min(b.max.y - (yhi + ey1)) - rot;
        // An interval shorter than 1e-10 whose midpoint is inside is accepted: the Bernstein and
        // rotation terms vanish with its length, so its margin is the midpoint's to rounding.
        if lower >= -tol || ub - ua < 1e-10 {
            continue;
        }
        stack.push((m, ub));
        stack.push((ua, m));
    }
    BoundsOutcome::Inside
}

/// [`bounds_check`] for a turn in place at `at` (heading `from` + u · `turn`, u ∈ [0, 1]),
/// reported at parameter `t` and arc length `s`: the footprint's extent changes by at most
/// R · |turn| · Δu over a parameter interval Δu.
///
/// The root link does not move, so the midpoint's exact margin less that rotation term is the
/// interval's proven margin.
pub(super) fn bounds_turn(
    (at, from, turn): (Point, Real, Real),
    (t, s): (Real, Real),
    world: &World,
    fp: &Footprint,
    config: &CertifyConfig,
) -> BoundsOutcome {
    let radius = fp.circumradius();
    let b = world.bounds();
    let tol = config.bounds_tolerance;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget = SUBDIVISIONS;
    while let Some((ua, ub)) = stack.pop() {
        budget -= 1;
        if budget == 0 {
            return BoundsOutcome::Unproven(Why::SubdivisionBudget { s });
        }
        let m = 0.5 * (ua + ub);
        let aabb = World::footprint_aabb(fp, &Pose::new(at, from + m * turn));
        let exact = b.inner_margin(&aabb);
        if exact.is_nan() {
            return BoundsOutcome::Unproven(Why::NotANumber);
        }
        if exact < -tol {
            return BoundsOutcome::Outside(Violation { s, t, x: at.x, y: at.y, obstacle: None, depth: -exact });
        }
        if exact - radius * turn.abs() * (ub - ua) / 2.0 >= -tol || ub - ua < 1e-10 {
            continue;
        }
        stack.push((m, ub));
        stack.push((ua, m));
    }
    BoundsOutcome::Inside
}

#[cfg(test)]
mod tests {
    use super::super::tests::{rectangle_robot, world};
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    /// A 2 m bar turning in place 0.5 m from the right wall: a small turn from vertical stays
    /// inside, a quarter turn to horizontal sweeps its end 0.5 m through the wall, reported at
    /// the turn's parameter and arc length.
    #[test]
    fn a_turn_in_place_near_a_wall_is_inside_or_outside_as_it_sweeps() {
        let w = world(vec![]);
        let bar = rectangle_robot([0.0, 0.0], [2.0, 0.1]);
        let cfg = CertifyConfig::default();
        let at = Point::new(9.5, 0.0);
        let small = bounds_turn((at, FRAC_PI_2, -0.1), (1.0, 4.0), &w, &bar.footprint, &cfg);
        assert_eq!(small, BoundsOutcome::Inside);
        let quarter = bounds_turn((at, FRAC_PI_2, -FRAC_PI_2), (1.0, 4.0), &w, &bar.footprint, &cfg);
        let BoundsOutcome::Outside(v) = quarter else { panic!("{quarter:?}") };
        assert_eq!((v.t, v.s, v.x, v.y, v.obstacle), (1.0, 4.0, 9.5, 0.0, None));
        assert!(v.depth > 0.0 && v.depth <= 0.5 + 0.05 + 1e-9, "{}", v.depth);
    }
}
