//! The collision proof: conservative advancement of the footprint along the path.
//!
//! At parameter u the footprint has clearance c(u) to the nearest obstacle (a parry distance
//! query through the world's BVH). No footprint point moves faster than
//!
//! ```text
//! rate = |p'(u)| · (1 + R |κ(u)|)      per unit u, on a curve piece
//! rate = R · |turn|                    per unit u, in a turn in place
//! ```
//!
//! where R is the footprint's circumradius about `base_link`: the root link translates at
//! |p'|, and the heading turns at |p'| κ, moving a point at distance ≤ R by at most R times
//! that. Both factors are bounded on small sub-intervals with Bernstein bounds, so stepping by
//! c / rate can never skip a contact: between two queries the clearance stays above
//! `c0 − rate (u − u0)` and above `c1 − rate (u1 − u)`. A query at or below the contact
//! tolerance is a contact, and the path is *violated* there.
//!
//! The same pairs of queries give a proven lower bound on the clearance over the whole path
//! ([`Pair::lower`]). With [`super::CertifyConfig::reporting`] the pairs near the minimum are
//! then bisected, lowest bound first, until the bound is within
//! [`super::CertifyConfig::clearance_rel_tol`] of the smallest clearance seen.
//!
//! # Why the steps stay large
//!
//! A step is `c / rate`, so it is long where the path is far from everything and short only
//! near obstacles; a path with 0.5 m of clearance on a 20 m map needs a few hundred queries.
//! Two things would make `rate` loose and the steps tiny, and both are handled:
//!
//! - the bounds are taken over eighths of a segment, not the whole, and halved again where
//!   `R κ` exceeds 50 (a sharp turn of a long footprint), so a local peak of curvature does not
//!   slow the whole segment;
//! - the speed is bounded from the squared speed's Bernstein hull, which is tight on short
//!   intervals.
//!
//! # When the proof stops
//!
//! The sweep stops at the first contact ([`super::Verdict::Violated`], with the penetration
//! depth and the obstacle), or unproven: when the step budget runs out, at a cusp (zero speed,
//! where the heading jumps), or on NaN. It never skips ahead: every stop is reported, and the
//! clearance bound is then 0.

use super::curvature::SegmentPolys;
use super::verdict::{At, Verdict, Why};
use super::{Certificate, CertifyConfig, Violation};
use crate::geometry::curve::{segment_arc_length, Segment};
use crate::geometry::{Point, Pose, Real};
use crate::robot::Footprint;
use crate::world::{Clearance, World};

/// What the footprint follows: a cubic segment with the heading along its tangent, or a turn in
/// place at a polyline vertex (heading `from` + u · `turn`, u ∈ [0, 1]).
pub(super) enum Piece<'a> {
    /// A cubic segment, the root link following it with the heading along its tangent.
    Curve {
        /// The segment, u ∈ [0, 1].
        seg: &'a Segment,
        /// Its derivative polynomials, for the speed and curvature bounds.
        polys: &'a SegmentPolys,
        /// Arc length of the path at the segment's start, m.
        s0: Real,
    },
    /// A turn in place: the root link stays at `at` while the heading goes from `from` to
    /// `from + turn` (rad) as u goes from 0 to 1.
    Turn {
        /// Where, m.
        at: Point,
        /// Heading at u = 0, rad.
        from: Real,
        /// Signed turn, rad (|turn| ≤ π: the shorter way round).
        turn: Real,
        /// The path's curve parameter there.
        t: Real,
        /// The path's arc length there, m.
        s: Real,
    },
}

impl Piece<'_> {
    /// The root link's pose at local `u`.
    pub(super) fn pose(&self, u: Real) -> Pose {
        match self {
            Piece::Curve { seg, .. } => {
                let d = seg.du(u);
                Pose::new(seg.position(u), d.y.atan2(d.x))
            }
            Piece::Turn { at, from, turn, .. } => Pose::new(*at, from + u * turn),
        }
    }

    /// The path's curve parameter at local `u`.
    pub(super) fn t(&self, u: Real) -> Real {
        match self {
            Piece::Curve { seg, .. } => seg.t0 + u * seg.h,
            Piece::Turn { t, .. } => *t,
        }
    }

    /// The arc length at local `u`, m (Gauss–Legendre, as [`crate::geometry::curve::PathCurve::length`]).
    pub(super) fn s(&self, u: Real) -> Real {
        match self {
            Piece::Curve { seg, s0, .. } => s0 + segment_arc_length(seg, 0.0, u, 8),
            Piece::Turn { s, .. } => *s,
        }
    }

    /// Bounds on the sub-interval [a, b]: `(speed m per unit u, curvature 1/m)` for a curve, `(0,
    /// |turn|)` for a turn in place (so that [`Piece::rate`] covers both).
    fn motion_bounds(&self, a: Real, b: Real, radius: Real) -> (Real, Real) {
        match self {
            Piece::Curve { polys, .. } => {
                (polys.speed_bound(a, b), if radius > 0.0 { polys.curvature_bound(a, b) } else { 0.0 })
            }
            Piece::Turn { turn, .. } => (0.0, turn.abs()),
        }
    }

    /// Largest speed of any footprint point, m per unit u, from [`Piece::motion_bounds`].
    fn rate(&self, (v, k): (Real, Real), radius: Real) -> Real {
        match self {
            Piece::Curve { .. } => v * (1.0 + radius * k),
            Piece::Turn { .. } => radius * k,
        }
    }
}

/// Two consecutive clearance queries of conservative advancement on one piece, at local
/// parameters u0 < u1, with the speed bound `rate` (m per unit u) that holds between them.
#[derive(Debug, Clone, Copy)]
struct Pair {
    /// Index of the piece.
    piece: usize,
    /// Local parameter of the first query.
    u0: Real,
    /// Clearance there, m.
    c0: Real,
    /// Local parameter of the second query.
    u1: Real,
    /// Clearance there, m.
    c1: Real,
    /// Proven bound on any footprint point's speed between them, m per unit u.
    rate: Real,
}

impl Pair {
    /// Proven lower bound of the clearance on [u0, u1]: it is at least c0 − rate (u − u0) and at
    /// least c1 − rate (u1 − u), so at least the smaller end value or the crossing of the two.
    fn lower(&self) -> Real {
        let cross = 0.5 * (self.c0 + self.c1 - self.rate * (self.u1 - self.u0));
        self.c0.min(self.c1).min(cross).max(0.0)
    }
}

/// A [`Pair`] ordered so that a max-heap pops the lowest bound first: refinement spends its
/// queries where the reported bound is decided.
struct ByLower(Pair);

impl PartialEq for ByLower {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == std::cmp::Ordering::Equal
    }
}
impl Eq for ByLower {}
impl PartialOrd for ByLower {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for ByLower {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        // Ties broken by position, so the order (and so the result) is deterministic.
        other
            .0
            .lower()
            .total_cmp(&self.0.lower())
            .then(other.0.piece.cmp(&self.0.piece))
            .then(other.0.u0.total_cmp(&self.0.u0))
    }
}

/// The sweep's state: the world and footprint it queries, and what it has learnt so far.
struct Sweep<'a> {
    /// The obstacles.
    world: &'a World,
    /// The footprint swept.
    fp: &'a Footprint,
    /// Its circumradius about `base_link`, m: how far rotation can move a footprint point per
    /// radian.
    radius: Real,
    /// Tolerances and budgets.
    config: &'a CertifyConfig,
    /// Pairs whose bound may end up near the minimum, kept for refinement.
    pairs: Vec<Pair>,
    /// The lowest bound of the pairs not kept, m.
    dropped_min: Real,
}

impl Sweep<'_> {
    /// The clearance at local `u` of `piece`, noted in `cert` when it is the smallest so far.
    fn query(&self, piece: &Piece<'_>, u: Real, cert: &mut Certificate) -> (Pose, Clearance) {
        let pose = piece.pose(u);
        let c = self.world.clearance(self.fp, &pose, self.config.search_radius);
        if c.distance < cert.min_clearance_sampled {
            cert.min_clearance_sampled = c.distance;
            cert.min_clearance_obstacle = c.obstacle;
        }
        (pose, c)
    }

    /// The pairs kept for refinement are those below (1 − tol) × the smallest clearance seen so
    /// far. That threshold only shrinks, so no pair that refinement needs is dropped.
    fn keep_below(&self, cert: &Certificate) -> Real {
        cert.min_clearance_sampled * (1.0 - self.config.clearance_rel_tol)
    }

    /// Records a contact at local `u` of `piece` (clearance `c` at `pose`) as the collision
    /// verdict, with the penetration depth and the obstacle.
    fn contact(&self, piece: &Piece<'_>, u: Real, pose: &Pose, c: &Clearance, cert: &mut Certificate) {
        let (depth, obstacle) = self.world.penetration(self.fp, pose);
        let pos = pose.translation;
        let s = piece.s(u);
        let v = Violation { s, t: piece.t(u), x: pos.x, y: pos.y, obstacle: obstacle.or(c.obstacle), depth };
        cert.collision = Verdict::Violated { at: At::Arc { s }, by: depth };
        cert.first_collision = Some(v);
    }

    /// Advances over the sub-interval [a, b] of piece `index` with the point speed `rate`: a
    /// query, a step of clearance / rate, and so on until `b` (which is always queried, so the
    /// next interval starts from a known clearance). Returns false when the sweep must stop:
    /// a contact, a NaN, or the step budget.
    fn advance_interval(
        &mut self,
        index: usize,
        piece: &Piece<'_>,
        (a, b): (Real, Real),
        rate: Real,
        cert: &mut Certificate,
    ) -> bool {
        let mut u = a;
        let mut prev: Option<(Real, Real)> = None;
        loop {
            cert.steps += 1;
            if cert.steps > self.config.max_steps {
                cert.collision = Verdict::Unproven { why: Why::StepBudget { s: piece.s(u) } };
                return false;
            }
            let (pose, c) = self.query(piece, u, cert);
            if c.distance.is_nan() {
                cert.collision = Verdict::Unproven { why: Why::NotANumber };
                return false;
            }
            if c.distance <= self.config.contact_tolerance {
                self.contact(piece, u, &pose, &c, cert);
                return false;
            }
            if let Some((u0, c0)) = prev {
                let pair = Pair { piece: index, u0, c0, u1: u, c1: c.distance, rate };
                let lb = pair.lower();
                if lb < self.keep_below(cert) {
                    self.pairs.push(pair);
                } else {
                    self.dropped_min = self.dropped_min.min(lb);
                }
            }
            prev = Some((u, c.distance));
            if u >= b {
                return true;
            }
            u = (u + c.distance / rate).min(b);
        }
    }

    /// Advances over one piece, over sub-intervals small enough for tight bounds (eighths of
    /// a curve, halved again near sharp turns; a turn in place in one go). Returns false when
    /// the sweep must stop.
    fn advance_piece(&mut self, index: usize, piece: &Piece<'_>, cert: &mut Certificate) -> bool {
        let is_curve = matches!(piece, Piece::Curve { .. });
        let mut intervals: Vec<(Real, Real)> = if is_curve {
            (0..8).rev().map(|i| (i as Real / 8.0, (i + 1) as Real / 8.0)).collect()
        } else {
            vec![(0.0, 1.0)]
        };
        while let Some((a, b)) = intervals.pop() {
            let (v, k) = piece.motion_bounds(a, b, self.radius);
            if v.is_nan() || k.is_nan() || v.is_infinite() {
                // An infinite speed bound could never advance; NaN would step anywhere.
                cert.collision = Verdict::Unproven { why: Why::NotANumber };
                return false;
            }
            if !k.is_finite() && b - a < 1e-9 {
                // Zero speed: the heading, and so the footprint, jumps. It cannot be certified,
                // which is the honest answer for a robot that would have to spin.
                cert.collision = Verdict::Unproven { why: Why::Cusp { s: piece.s(a) } };
                return false;
            }
            if is_curve && (!k.is_finite() || (self.radius * k > 50.0 && b - a > 1e-6)) {
                // Tighten the bound near sharp turns before stepping.
                let m = 0.5 * (a + b);
                intervals.push((m, b));
                intervals.push((a, m));
                continue;
            }
            let rate = piece.rate((v, k), self.radius).max(1e-12);
            if !self.advance_interval(index, piece, (a, b), rate, cert) {
                return false;
            }
        }
        true
    }

    /// Tightens the proven clearance bound by bisecting the kept pairs, lowest bound first
    /// (the reported bound is the lowest, so that is where a query helps): each new query
    /// splits a pair in two, and a half of length Δ has a bound of about c − rate Δ / 4.
    /// Returns the bound over all pairs, m.
    fn refine(&mut self, pieces: &[Piece<'_>], cert: &mut Certificate) -> Real {
        let mut budget = self.config.clearance_refine_factor * cert.steps.max(250);
        if budget == 0 {
            return self.pairs.iter().map(Pair::lower).fold(self.dropped_min, Real::min);
        }
        // Taken, not drained: the newtype map then collects in place, and the pairs (48 B a step,
        // up to 2 million steps) are not held twice.
        let mut heap: std::collections::BinaryHeap<ByLower> =
            std::mem::take(&mut self.pairs).into_iter().map(ByLower).collect();
        let mut bound = self.dropped_min;
        while let Some(ByLower(pair)) = heap.pop() {
            let lb = pair.lower();
            if lb >= self.keep_below(cert) || budget == 0 {
                // Every pair left has a bound at least this one's.
                return bound.min(lb);
            }
            if pair.u1 - pair.u0 < 1e-12 {
                bound = bound.min(lb);
                continue;
            }
            budget -= 1;
            let piece = &pieces[pair.piece];
            let um = 0.5 * (pair.u0 + pair.u1);
            let (pose, c) = self.query(piece, um, cert);
            if !(c.distance > self.config.contact_tolerance) {
                // Clearance at or below the contact tolerance is a contact by definition, even
                // where the advancement only proved the footprint does not overlap; NaN is
                // nothing proven.
                if c.distance.is_nan() {
                    cert.collision = Verdict::Unproven { why: Why::NotANumber };
                } else {
                    self.contact(piece, um, &pose, &c, cert);
                }
                return 0.0;
            }
            let halves = [(pair.u0, um), (um, pair.u1)].map(|(a, b)| self.local_rate(piece, a, b, pair.rate));
            heap.push(ByLower(Pair { u1: um, c1: c.distance, rate: halves[0], ..pair }));
            heap.push(ByLower(Pair { u0: um, c0: c.distance, rate: halves[1], ..pair }));
        }
        bound
    }

    /// On a half of a pair, the speed bound of its own sub-interval holds, often much tighter
    /// than the one the advancement used over a whole eighth of the segment (never looser:
    /// capped at the pair's own `rate`).
    fn local_rate(&self, piece: &Piece<'_>, a: Real, b: Real, rate: Real) -> Real {
        match piece {
            Piece::Curve { polys, .. } => {
                let k = if self.radius > 0.0 { polys.curvature_bound(a, b) } else { 0.0 };
                let r = polys.speed_bound(a, b) * (1.0 + self.radius * k);
                if r.is_finite() {
                    r.max(1e-12).min(rate)
                } else {
                    rate
                }
            }
            Piece::Turn { .. } => rate,
        }
    }
}

/// Conservative advancement over `pieces`, one by one (see the module docs); then the proven
/// clearance bound is tightened near its minimum. Sets the collision verdict of `cert`, and its
/// clearance fields.
pub(super) fn advance(
    pieces: &[Piece<'_>],
    world: &World,
    fp: &Footprint,
    config: &CertifyConfig,
    cert: &mut Certificate,
) {
    let mut sweep =
        Sweep { world, fp, radius: fp.circumradius(), config, pairs: Vec::new(), dropped_min: config.search_radius };
    for (index, piece) in pieces.iter().enumerate() {
        if !sweep.advance_piece(index, piece, cert) {
            break;
        }
    }
    if !cert.collision.is_proven() {
        // A contact, or nothing proven: no clearance is claimed.
        cert.min_clearance = 0.0;
        return;
    }
    let bound = sweep.refine(pieces, cert);
    cert.min_clearance = if cert.collision.is_proven() { bound.min(cert.min_clearance_sampled) } else { 0.0 };
}
