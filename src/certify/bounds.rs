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

use super::curvature::SegmentPolys;
use super::verdict::Why;
use super::{CertifyConfig, Violation};
use crate::geometry::curve::{segment_arc_length, Segment};
use crate::geometry::poly::{self, Poly4};
use crate::geometry::{Point, Pose, Real};
use crate::robot::Footprint;
use crate::world::World;

/// Intervals the branch and bound may split per piece before it gives up as unproven.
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
