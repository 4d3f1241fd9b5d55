//! Continuous certification of a path: the robot's footprint swept along the *continuous*
//! curve stays clear of every obstacle and inside the map bounds, and the curvature limit holds
//! everywhere. Nothing here looks only at samples.
//!
//! - **Curvature**: on every segment, |κ(u)| = |x'y'' − y'x''| / (x'² + y'²)^{3/2} is bounded by
//!   branch and bound with Bernstein range bounds of the numerator (degree 2) and the squared
//!   speed (degree 4). The result is the largest value attained (to 1e-6 relative) and a proven
//!   upper bound; the path is compliant only when the *upper bound* is within the limit.
//! - **Collision and bounds**: conservative advancement. At parameter u the footprint has
//!   clearance c (parry distance query, BVH broad phase). No footprint point moves faster than
//!   |p'(u)| (1 + R |κ(u)|) per unit u, where R is the footprint's circumradius about
//!   `base_link` (translation plus rotation with the heading). Both factors are bounded on small
//!   sub-intervals with Bernstein bounds, so advancing by c / bound can never skip a contact.
//!   Clearance 0 means contact: the path is not collision-free.

use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
use crate::geometry::curve::{PathCurve, Segment};
use crate::geometry::poly::{self, Poly4};
use crate::geometry::{Point, Pose, Real};
use crate::robot::{Footprint, Robot};
use crate::world::{Clearance, World};
use serde::Serialize;

/// Settings of [`certify`].
#[derive(Debug, Clone, Copy)]
pub struct CertifyConfig {
    /// Clearance at or below this (m) counts as contact.
    pub contact_tolerance: Real,
    /// Slack on the map bounds, m: a point robot may start exactly on the boundary.
    pub bounds_tolerance: Real,
    /// Radius of the nearest-obstacle search, m; larger steps need a larger radius.
    pub search_radius: Real,
    /// Budget of clearance queries; past it the result is inconclusive (never "clear").
    pub max_steps: usize,
    /// Relative tolerance of the curvature maximum.
    pub curvature_rel_tol: Real,
    /// Relative tolerance of the proven clearance bound: steps near the smallest clearance are
    /// refined until the bound is within this fraction of the smallest clearance seen (or the
    /// refinement budget runs out: the bound is then looser, never wrong).
    pub clearance_rel_tol: Real,
    /// Budget of that refinement, in clearance queries per query of the advancement (at least
    /// 250 of them in all when not 0); 0 (the default) skips it. See [`CertifyConfig::reporting`].
    pub clearance_refine_factor: usize,
}

impl Default for CertifyConfig {
    fn default() -> Self {
        CertifyConfig {
            contact_tolerance: 1e-9,
            bounds_tolerance: 1e-9,
            search_radius: 2.0,
            max_steps: 2_000_000,
            curvature_rel_tol: 1e-6,
            clearance_rel_tol: 1e-2,
            clearance_refine_factor: 0,
        }
    }
}

impl CertifyConfig {
    /// These settings with the clearance bound refined to `clearance_rel_tol` (a budget of four
    /// queries per advancement query): for the certificate a plan or `check` reports. The
    /// planner's many intermediate certifications skip the refinement (their bound is proven but
    /// may be half the true minimum), which would otherwise double to triple planning time.
    pub fn reporting(self) -> Self {
        CertifyConfig { clearance_refine_factor: 4, ..self }
    }
}

/// Where the first contact or bounds violation was found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Violation {
    /// Curve parameter.
    pub t: Real,
    /// Root-link position, m.
    pub x: Real,
    /// Root-link position, m.
    pub y: Real,
    /// Index of the obstacle hit (`None` for a bounds violation).
    pub obstacle: Option<usize>,
    /// Penetration depth (obstacle) or overshoot (bounds), m.
    pub depth: Real,
}

/// The outcome of [`certify`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Certificate {
    /// The swept footprint never touches an obstacle (proven, not sampled).
    pub collision_free: bool,
    /// The swept footprint stays inside the map bounds.
    pub in_bounds: bool,
    /// The curvature's proven upper bound is within the robot's limit (true when unconstrained).
    pub curvature_ok: bool,
    /// The step budget ran out: neither clear nor in collision was proven.
    pub inconclusive: bool,
    /// Largest |κ| attained, 1/m.
    pub max_curvature: Real,
    /// Proven upper bound on |κ|, 1/m.
    pub max_curvature_bound: Real,
    /// Proven lower bound on the footprint-to-obstacle distance over the whole continuous path,
    /// m (capped at the search radius; 0 when a contact was found or nothing was proven). With
    /// [`CertifyConfig::reporting`] it is within 1 % of the true minimum unless the refinement
    /// budget ran out (`min_clearance_sampled` shows how close); without, it may be as low as
    /// half of it.
    pub min_clearance: Real,
    /// Smallest footprint-to-obstacle distance at the certifier's clearance queries, m: an upper
    /// bound on the true minimum (`min_clearance <= true minimum <= min_clearance_sampled`).
    pub min_clearance_sampled: Real,
    /// The obstacle at the smallest clearance.
    pub min_clearance_obstacle: Option<usize>,
    /// First contact, if any.
    pub first_collision: Option<Violation>,
    /// First bounds violation, if any.
    pub first_out_of_bounds: Option<Violation>,
    /// Arc length, m.
    pub length: Real,
    /// Clearance queries made.
    pub steps: usize,
}

impl Certificate {
    /// Collision-free, inside the bounds and within the curvature limit.
    pub fn feasible(&self) -> bool {
        self.collision_free && self.in_bounds && self.curvature_ok
    }
}

/// Derivative polynomials of one segment, in its local parameter u.
struct SegmentPolys {
    /// x'y'' − y'x'' (degree ≤ 2).
    cross: Poly4,
    /// x'² + y'² (degree ≤ 4).
    speed2: Poly4,
}

impl SegmentPolys {
    fn new(s: &Segment) -> Self {
        let d = |c: &[Real; 4]| -> Poly4 { [c[1], 2.0 * c[2], 3.0 * c[3], 0.0, 0.0] };
        let dd = |c: &[Real; 4]| -> Poly4 { [2.0 * c[2], 6.0 * c[3], 0.0, 0.0, 0.0] };
        let (xd, yd, xdd, ydd) = (d(&s.cx), d(&s.cy), dd(&s.cx), dd(&s.cy));
        let a = poly::mul(&xd, &ydd);
        let b = poly::mul(&yd, &xdd);
        let cross = std::array::from_fn(|i| a[i] - b[i]);
        let sx = poly::mul(&xd, &xd);
        let sy = poly::mul(&yd, &yd);
        let speed2 = std::array::from_fn(|i| sx[i] + sy[i]);
        SegmentPolys { cross, speed2 }
    }

    /// Proven upper bound of |κ| on [a, b] (infinite when the speed may vanish).
    fn curvature_bound(&self, a: Real, b: Real) -> Real {
        let (clo, chi) = poly::range_bounds(&self.cross, a, b);
        let (slo, _) = poly::range_bounds(&self.speed2, a, b);
        if slo <= 0.0 {
            return Real::INFINITY;
        }
        clo.abs().max(chi.abs()) / (slo * slo.sqrt())
    }

    /// Proven upper bound of |p'(u)| on [a, b].
    fn speed_bound(&self, a: Real, b: Real) -> Real {
        poly::range_bounds(&self.speed2, a, b).1.max(0.0).sqrt()
    }

    fn curvature(&self, u: Real) -> Real {
        let s2 = poly::eval(&self.speed2, u);
        // Zero speed: a cusp or a corner, where curvature is undefined; rightly infeasible.
        if s2 <= 1e-24 {
            return Real::INFINITY;
        }
        poly::eval(&self.cross, u).abs() / (s2 * s2.sqrt())
    }
}

/// Largest |κ| on a segment: (attained, proven upper bound).
fn segment_max_curvature(p: &SegmentPolys, rel_tol: Real) -> (Real, Real) {
    let mut best = p.curvature(0.0).max(p.curvature(1.0)).max(p.curvature(0.5));
    let mut upper: Real = 0.0;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget: u32 = 20_000;
    while let Some((a, b)) = stack.pop() {
        let ub = p.curvature_bound(a, b);
        budget = budget.saturating_sub(1);
        if ub <= best * (1.0 + rel_tol) + 1e-12 || b - a < 1e-9 || budget == 0 {
            upper = upper.max(ub);
            continue;
        }
        let m = 0.5 * (a + b);
        best = best.max(p.curvature(m));
        stack.push((a, m));
        stack.push((m, b));
    }
    (best, upper.max(best))
}

/// Certifies `curve` for `robot` in `world`. See the module docs for the method.
pub fn certify(curve: &PathCurve, world: &World, robot: &Robot, config: &CertifyConfig) -> Certificate {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let mut cert = Certificate {
        collision_free: true,
        in_bounds: true,
        curvature_ok: true,
        inconclusive: false,
        max_curvature: 0.0,
        max_curvature_bound: 0.0,
        min_clearance: config.search_radius,
        min_clearance_sampled: config.search_radius,
        min_clearance_obstacle: None,
        first_collision: None,
        first_out_of_bounds: None,
        length: curve.length(),
        steps: 0,
    };
    let polys: Vec<SegmentPolys> = curve.segments().iter().map(SegmentPolys::new).collect();
    for p in &polys {
        let (best, upper) = segment_max_curvature(p, config.curvature_rel_tol);
        cert.max_curvature = cert.max_curvature.max(best);
        cert.max_curvature_bound = cert.max_curvature_bound.max(upper);
    }
    if let Some(limit) = robot.max_curvature {
        cert.curvature_ok = cert.max_curvature_bound <= limit * (1.0 + 1e-9);
    }

    for (seg, p) in curve.segments().iter().zip(&polys) {
        if cert.record_bounds(bounds_check(seg, p, world, robot, config)) {
            break;
        }
    }

    let pieces: Vec<Piece<'_>> = curve.segments().iter().zip(&polys).map(|(s, p)| Piece::Curve(s, p)).collect();
    advance(&pieces, world, fp, radius, config, &mut cert);
    cert
}

/// What the footprint follows: a cubic segment with the heading along its tangent, or a turn in
/// place at a polyline vertex (heading `from` + u · `turn`, u in [0, 1]).
enum Piece<'a> {
    Curve(&'a Segment, &'a SegmentPolys),
    Turn { at: Point, from: Real, turn: Real, t: Real },
}

impl Piece<'_> {
    fn pose(&self, u: Real) -> Pose {
        match self {
            Piece::Curve(seg, _) => {
                let d = seg.du(u);
                Pose::new(seg.position(u), d.y.atan2(d.x))
            }
            Piece::Turn { at, from, turn, .. } => Pose::new(*at, from + u * turn),
        }
    }
    fn t(&self, u: Real) -> Real {
        match self {
            Piece::Curve(seg, _) => seg.t0 + u * seg.h,
            Piece::Turn { t, .. } => *t,
        }
    }
}

/// Two consecutive clearance queries of conservative advancement on one segment, at local
/// parameters u0 < u1, with the speed bound `rate` (m per unit u) that holds between them.
#[derive(Debug, Clone, Copy)]
struct Pair {
    seg: usize,
    u0: Real,
    c0: Real,
    u1: Real,
    c1: Real,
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

/// A [`Pair`] ordered so that a max-heap pops the lowest bound first.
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
            .then(other.0.seg.cmp(&self.0.seg))
            .then(other.0.u0.total_cmp(&self.0.u0))
    }
}

/// The clearance at local `u` of `piece`.
fn clearance_at(
    piece: &Piece<'_>,
    u: Real,
    world: &World,
    fp: &Footprint,
    config: &CertifyConfig,
) -> (Pose, Clearance) {
    let pose = piece.pose(u);
    let c = world.clearance(fp, &pose, config.search_radius);
    (pose, c)
}

/// Conservative advancement over `pieces`, one by one, over sub-intervals small enough for tight
/// bounds (on a curve a footprint point's speed per unit u is at most v (1 + R κ); in a turn in
/// place it is R |turn|); then the proven clearance bound is tightened near its minimum. Updates
/// the collision fields of `cert`.
fn advance(
    pieces: &[Piece<'_>],
    world: &World,
    fp: &Footprint,
    radius: Real,
    config: &CertifyConfig,
    cert: &mut Certificate,
) {
    // Pairs whose bound may end up near the minimum are kept for refinement; the others only
    // contribute their bound. The kept set is those below (1 − tol) × the smallest clearance seen
    // so far, which only shrinks, so no pair that is needed is dropped.
    let keep = |sampled: Real| sampled * (1.0 - config.clearance_rel_tol);
    let mut pairs: Vec<Pair> = Vec::new();
    let mut dropped_min = config.search_radius;
    let note = |cert: &mut Certificate, c: &Clearance| {
        if c.distance < cert.min_clearance_sampled {
            cert.min_clearance_sampled = c.distance;
            cert.min_clearance_obstacle = c.obstacle;
        }
    };
    'segments: for (si, piece) in pieces.iter().enumerate() {
        let (mut intervals, p): (Vec<(Real, Real)>, _) = match piece {
            Piece::Curve(_, p) => ((0..8).rev().map(|i| (i as Real / 8.0, (i + 1) as Real / 8.0)).collect(), Some(p)),
            Piece::Turn { .. } => (vec![(0.0, 1.0)], None),
        };
        while let Some((a, b)) = intervals.pop() {
            let (v, k) = match (piece, p) {
                (Piece::Curve(..), Some(p)) => {
                    (p.speed_bound(a, b), if radius > 0.0 { p.curvature_bound(a, b) } else { 0.0 })
                }
                // A turn in place: every footprint point moves at most R |turn| per unit u.
                (Piece::Turn { turn, .. }, _) => (0.0, turn.abs()),
                _ => unreachable!("a curve piece always has its polynomials"),
            };
            let rate_of = |v: Real, k: Real| match piece {
                Piece::Curve(..) => v * (1.0 + radius * k),
                Piece::Turn { .. } => radius * k,
            };
            if !k.is_finite() && b - a < 1e-9 {
                // A cusp (zero speed): the heading, and so the footprint, jumps. It cannot be
                // certified, which is the honest answer for a robot that would have to spin.
                cert.inconclusive = true;
                cert.collision_free = false;
                break 'segments;
            }
            if matches!(piece, Piece::Curve(..)) && (!k.is_finite() || (radius * k > 50.0 && b - a > 1e-6)) {
                // Tighten the bound near sharp turns before stepping.
                let m = 0.5 * (a + b);
                intervals.push((m, b));
                intervals.push((a, m));
                continue;
            }
            let rate = rate_of(v, k).max(1e-12);
            let mut u = a;
            let mut prev: Option<(Real, Real)> = None;
            loop {
                cert.steps += 1;
                if cert.steps > config.max_steps {
                    cert.inconclusive = true;
                    cert.collision_free = false;
                    break 'segments;
                }
                let (pose, c) = clearance_at(piece, u, world, fp, config);
                note(cert, &c);
                if c.distance <= config.contact_tolerance {
                    let (depth, obstacle) = world.penetration(fp, &pose);
                    cert.collision_free = false;
                    let pos = pose.translation;
                    cert.first_collision =
                        Some(Violation { t: piece.t(u), x: pos.x, y: pos.y, obstacle: obstacle.or(c.obstacle), depth });
                    break 'segments;
                }
                if let Some((u0, c0)) = prev {
                    let pair = Pair { seg: si, u0, c0, u1: u, c1: c.distance, rate };
                    let lb = pair.lower();
                    if lb < keep(cert.min_clearance_sampled) {
                        pairs.push(pair);
                    } else {
                        dropped_min = dropped_min.min(lb);
                    }
                }
                prev = Some((u, c.distance));
                let du = c.distance / rate;
                if u >= b {
                    break;
                }
                u = (u + du).min(b);
            }
        }
    }
    if !cert.collision_free {
        cert.min_clearance = 0.0;
        return;
    }
    // Refine the pairs whose bound is below the target by bisection, lowest bound first (the
    // reported bound is the lowest, so that is where a query helps): each new query splits a
    // pair in two, and a half of length Δ has a bound of about c − rate Δ / 4.
    let mut budget = config.clearance_refine_factor * cert.steps.max(250);
    if budget == 0 {
        cert.min_clearance = pairs.iter().map(Pair::lower).fold(dropped_min, Real::min).min(cert.min_clearance_sampled);
        return;
    }
    let mut heap: std::collections::BinaryHeap<ByLower> = pairs.into_iter().map(ByLower).collect();
    let mut bound = dropped_min;
    while let Some(ByLower(pair)) = heap.pop() {
        let lb = pair.lower();
        if lb >= keep(cert.min_clearance_sampled) || budget == 0 {
            // Every pair left has a bound at least this one's.
            bound = bound.min(lb);
            break;
        }
        if pair.u1 - pair.u0 < 1e-12 {
            bound = bound.min(lb);
            continue;
        }
        budget -= 1;
        let um = 0.5 * (pair.u0 + pair.u1);
        let (_, c) = clearance_at(&pieces[pair.seg], um, world, fp, config);
        note(cert, &c);
        if c.distance <= config.contact_tolerance {
            // Cannot happen when the advancement was sound; never claim a clearance then.
            bound = 0.0;
            break;
        }
        // On a half the speed bound of its own sub-interval holds, often much tighter than the
        // one the advancement used over a whole eighth of the segment.
        let local = |a: Real, b: Real| match &pieces[pair.seg] {
            Piece::Curve(_, p) => {
                let k = if radius > 0.0 { p.curvature_bound(a, b) } else { 0.0 };
                let r = p.speed_bound(a, b) * (1.0 + radius * k);
                if r.is_finite() {
                    r.max(1e-12).min(pair.rate)
                } else {
                    pair.rate
                }
            }
            Piece::Turn { .. } => pair.rate,
        };
        heap.push(ByLower(Pair { u1: um, c1: c.distance, rate: local(pair.u0, um), ..pair }));
        heap.push(ByLower(Pair { u0: um, c0: c.distance, rate: local(um, pair.u1), ..pair }));
    }
    cert.min_clearance = bound.min(cert.min_clearance_sampled);
}

/// The outcome of [`certify_polyline`]: the [`Certificate`] of the polyline, plus its corners.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PolylineCertificate {
    /// Collision, bounds and curvature verdicts. `max_curvature` and `max_curvature_bound` are 0
    /// for a straight line and infinite when there is a corner (a turn in place).
    pub certificate: Certificate,
    /// Vertices (and ends, against a fixed end heading) where the heading jumps.
    pub corners: usize,
    /// The largest heading jump, rad.
    pub max_turn: Real,
}

/// Certifies the polyline through `points` (consecutive points distinct) for `robot`: the
/// root link moves along each straight piece with the heading along it and turns in place at
/// every vertex, the shorter way round (and at the ends, from or to a fixed end heading). This
/// is the path a list of waypoints describes, certified exactly: conservative advancement along
/// the pieces and through the turns (a footprint point moves at most R per radian of turn),
/// branch and bound against the map bounds.
///
/// A corner has infinite curvature, so with a curvature limit a polyline with corners is never
/// curvature-compliant (`curvature_ok` is false); an unconstrained robot may turn in place.
pub fn certify_polyline(
    points: &[Point],
    headings: EndHeadings,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> PolylineCertificate {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let segments: Vec<Segment> = points
        .windows(2)
        .enumerate()
        .map(|(i, w)| Segment {
            cx: [w[0].x, w[1].x - w[0].x, 0.0, 0.0],
            cy: [w[0].y, w[1].y - w[0].y, 0.0, 0.0],
            t0: i as Real,
            h: 1.0,
        })
        .collect();
    let length = segments.iter().map(|s| s.cx[1].hypot(s.cy[1])).sum();
    let polys: Vec<SegmentPolys> = segments.iter().map(SegmentPolys::new).collect();
    let heading = |s: &Segment| s.cy[1].atan2(s.cx[1]);
    let wrap = |a: Real| {
        let w = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        if w == -std::f64::consts::PI {
            std::f64::consts::PI
        } else {
            w
        }
    };
    let mut pieces: Vec<Piece<'_>> = Vec::with_capacity(2 * segments.len() + 1);
    let mut turns = Vec::new();
    if let (Some(h), Some(first)) = (headings.start, segments.first()) {
        let turn = wrap(heading(first) - h);
        turns.push(turn);
        pieces.push(Piece::Turn { at: points[0], from: h, turn, t: 0.0 });
    }
    for (i, (seg, p)) in segments.iter().zip(&polys).enumerate() {
        if i > 0 {
            let from = heading(&segments[i - 1]);
            let turn = wrap(heading(seg) - from);
            turns.push(turn);
            pieces.push(Piece::Turn { at: points[i], from, turn, t: i as Real });
        }
        pieces.push(Piece::Curve(seg, p));
    }
    if let (Some(h), Some(last)) = (headings.goal, segments.last()) {
        let from = heading(last);
        let turn = wrap(h - from);
        turns.push(turn);
        pieces.push(Piece::Turn { at: points[points.len() - 1], from, turn, t: segments.len() as Real });
    }
    let corners = turns.iter().filter(|t| **t != 0.0).count();
    let max_turn = turns.iter().fold(0.0, |m: Real, t| m.max(t.abs()));
    let kappa = if corners > 0 { Real::INFINITY } else { 0.0 };
    let mut cert = Certificate {
        collision_free: true,
        in_bounds: true,
        curvature_ok: corners == 0 || robot.max_curvature.is_none(),
        inconclusive: false,
        max_curvature: kappa,
        max_curvature_bound: kappa,
        min_clearance: config.search_radius,
        min_clearance_sampled: config.search_radius,
        min_clearance_obstacle: None,
        first_collision: None,
        first_out_of_bounds: None,
        length,
        steps: 0,
    };
    for piece in &pieces {
        let outcome = match piece {
            Piece::Curve(seg, p) => bounds_check(seg, p, world, robot, config),
            Piece::Turn { at, from, turn, t } => bounds_turn(*at, *from, *turn, *t, world, robot, config),
        };
        if cert.record_bounds(outcome) {
            break;
        }
    }
    advance(&pieces, world, fp, radius, config, &mut cert);
    PolylineCertificate { certificate: cert, corners, max_turn }
}

/// What [`certify_samples`] certified.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SamplesCertificate {
    /// `"polyline"`: the polyline through the samples itself (it has no corners, or the robot
    /// may turn in place); `"c2-spline-through-samples"`: the chord-length C2 cubic spline
    /// through them, within `deviation_bound` of the polyline, certified together with it.
    pub certified: &'static str,
    /// The verdict on the certified object. For the spline, collision-freedom and the bounds
    /// are proven for both the spline and the polyline, the curvature for the spline.
    pub certificate: Certificate,
    /// The verdict on the polyline itself.
    pub polyline: PolylineCertificate,
    /// For the spline: proven bound on the distance between any footprint point on the spline
    /// and the same point on the polyline at the same parameter, m (position deviation plus R
    /// times the heading deviation; R = 0 for a disc about `base_link`, which turning does not
    /// move). `None` when the polyline was certified, or no finite bound exists.
    pub deviation_bound: Option<Real>,
}

/// Certifies a list of waypoints as the polyline they describe ([`certify_polyline`]). When the
/// polyline has corners and the robot a curvature limit, the polyline cannot comply; then the
/// chord-length C2 cubic spline through the waypoints is certified as well, and reported with a
/// proven bound on its distance to the polyline ([`chord_deviation`]). The result is feasible
/// only when *both* the polyline and the spline are collision-free and inside the bounds and the
/// spline is within the curvature limit: the path the samples describe is clear, and so is a
/// drivable curve at most `deviation_bound` from it. Sparse waypoints whose chord crosses an
/// obstacle are therefore never called clear, however well the spline avoids it.
///
/// `points` must have consecutive points distinct.
pub fn certify_samples(
    points: &[Point],
    headings: EndHeadings,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> SamplesCertificate {
    let polyline = certify_polyline(points, headings, world, robot, config);
    let fallback = |polyline: PolylineCertificate| SamplesCertificate {
        certified: "polyline",
        certificate: polyline.certificate.clone(),
        polyline,
        deviation_bound: None,
    };
    if polyline.certificate.curvature_ok {
        return fallback(polyline);
    }
    let Ok(curve) = PathCurve::new(points, Knots::ChordLength, Interpolation::CubicSpline, headings) else {
        return fallback(polyline);
    };
    let radius = if robot.footprint.centered_disc_radius().is_some() { 0.0 } else { robot.footprint.circumradius() };
    let d = curve.segments().iter().map(chord_deviation).map(|(d, a)| d + radius * a).fold(0.0, Real::max);
    let mut cert = certify(&curve, world, robot, config);
    let p = &polyline.certificate;
    cert.collision_free &= p.collision_free;
    cert.in_bounds &= p.in_bounds;
    cert.inconclusive |= p.inconclusive;
    cert.first_collision = p.first_collision.or(cert.first_collision);
    cert.first_out_of_bounds = p.first_out_of_bounds.or(cert.first_out_of_bounds);
    SamplesCertificate {
        certified: "c2-spline-through-samples",
        certificate: cert,
        polyline,
        deviation_bound: d.is_finite().then_some(d),
    }
}

/// [`bounds_check`] for a turn in place at `at`: the footprint's extent changes by at most
/// R · |turn| · Δu over a parameter interval Δu.
fn bounds_turn(
    at: Point,
    from: Real,
    turn: Real,
    t: Real,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> BoundsOutcome {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let b = world.bounds();
    let tol = config.bounds_tolerance;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget = 200_000;
    while let Some((ua, ub)) = stack.pop() {
        budget -= 1;
        if budget == 0 {
            return BoundsOutcome::Inconclusive;
        }
        let m = 0.5 * (ua + ub);
        let aabb = World::footprint_aabb(fp, &Pose::new(at, from + m * turn));
        let exact = b.inner_margin(&aabb);
        if exact < -tol {
            return BoundsOutcome::Outside(Violation { t, x: at.x, y: at.y, obstacle: None, depth: -exact });
        }
        if exact - radius * turn.abs() * (ub - ua) / 2.0 >= -tol || ub - ua < 1e-10 {
            continue;
        }
        stack.push((m, ub));
        stack.push((ua, m));
    }
    BoundsOutcome::Inside
}

/// A proven bound on how far the cubic `seg` strays from the chord between its end points, and
/// on the angle between its tangent and the chord, over u in [0, 1] (the chord point taken at
/// the same u): `(distance m, angle rad)`. Infinite when the tangent may turn 90° or more from
/// the chord. A footprint at the chord's pose then lies inside the footprint at the curve's
/// pose grown by `distance + R · angle`.
pub fn chord_deviation(seg: &Segment) -> (Real, Real) {
    let (ex, ey) = (seg.cx[1] + seg.cx[2] + seg.cx[3], seg.cy[1] + seg.cy[2] + seg.cy[3]);
    let len = ex.hypot(ey);
    if !(len > 0.0) {
        return (Real::INFINITY, Real::INFINITY);
    }
    let (ux, uy) = (ex / len, ey / len);
    // p(u) − chord(u): the linear terms cancel the chord's.
    let dx: Poly4 = [0.0, seg.cx[1] - ex, seg.cx[2], seg.cx[3], 0.0];
    let dy: Poly4 = [0.0, seg.cy[1] - ey, seg.cy[2], seg.cy[3], 0.0];
    // p'(u) along and across the chord.
    let xd: Poly4 = [seg.cx[1], 2.0 * seg.cx[2], 3.0 * seg.cx[3], 0.0, 0.0];
    let yd: Poly4 = [seg.cy[1], 2.0 * seg.cy[2], 3.0 * seg.cy[3], 0.0, 0.0];
    let along: Poly4 = std::array::from_fn(|i| xd[i] * ux + yd[i] * uy);
    let across: Poly4 = std::array::from_fn(|i| yd[i] * ux - xd[i] * uy);
    let (mut dist, mut angle): (Real, Real) = (0.0, 0.0);
    // Bernstein bounds on eight sub-intervals are tight to a few per cent.
    for k in 0..8 {
        let (a, b) = (k as Real / 8.0, (k + 1) as Real / 8.0);
        let (xlo, xhi) = poly::range_bounds(&dx, a, b);
        let (ylo, yhi) = poly::range_bounds(&dy, a, b);
        let mx = xlo.abs().max(xhi.abs());
        let my = ylo.abs().max(yhi.abs());
        dist = dist.max(mx.hypot(my));
        let (alo, _) = poly::range_bounds(&along, a, b);
        let (clo, chi) = poly::range_bounds(&across, a, b);
        if !(alo > 0.0) {
            return (dist.max(mx.hypot(my)), Real::INFINITY);
        }
        angle = angle.max(clo.abs().max(chi.abs()).atan2(alo));
    }
    // Round-off in the coefficients: a relative 1e-12 of the segment's extent.
    let slack = 1e-12 * (seg.cx.iter().chain(&seg.cy).fold(0.0, |m: Real, c| m.max(c.abs())) + len);
    (dist + slack, angle + 1e-12)
}

impl Certificate {
    /// Records one piece's bounds verdict; true when it ends the bounds check (outside, or
    /// not provable).
    fn record_bounds(&mut self, outcome: BoundsOutcome) -> bool {
        match outcome {
            BoundsOutcome::Inside => false,
            BoundsOutcome::Outside(v) => {
                self.in_bounds = false;
                self.first_out_of_bounds = Some(v);
                true
            }
            BoundsOutcome::Inconclusive => {
                self.in_bounds = false;
                self.inconclusive = true;
                true
            }
        }
    }
}

enum BoundsOutcome {
    Inside,
    Outside(Violation),
    Inconclusive,
}

/// Proves the swept footprint stays inside the map bounds on one segment, by branch and bound.
///
/// On [a, b] the footprint's extent towards a wall is at least the Bernstein bound of the
/// root-link coordinate plus the footprint's extent at the mid heading, minus R·Δθ for the
/// rotation (|Δθ| ≤ κ·speed·(b − a)/2 from the mid point). Conservative advancement cannot be
/// used here: a point robot starts and ends exactly on the boundary, where the margin is 0.
fn bounds_check(
    seg: &Segment,
    p: &SegmentPolys,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> BoundsOutcome {
    let fp = &robot.footprint;
    let radius = fp.circumradius();
    let b = world.bounds();
    let x: Poly4 = [seg.cx[0], seg.cx[1], seg.cx[2], seg.cx[3], 0.0];
    let y: Poly4 = [seg.cy[0], seg.cy[1], seg.cy[2], seg.cy[3], 0.0];
    let tol = config.bounds_tolerance;
    let mut stack = vec![(0.0, 1.0)];
    let mut budget = 200_000;
    while let Some((ua, ub)) = stack.pop() {
        budget -= 1;
        if budget == 0 {
            return BoundsOutcome::Inconclusive;
        }
        let m = 0.5 * (ua + ub);
        let pos = seg.position(m);
        let d = seg.du(m);
        let pose = Pose::new(pos, d.y.atan2(d.x));
        let aabb = World::footprint_aabb(fp, &pose);
        let exact = b.inner_margin(&aabb);
        if exact < -tol {
            let t = seg.t0 + m * seg.h;
            return BoundsOutcome::Outside(Violation { t, x: pos.x, y: pos.y, obstacle: None, depth: -exact });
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
        if lower >= -tol || ub - ua < 1e-10 {
            continue;
        }
        stack.push((m, ub));
        stack.push((ua, m));
    }
    BoundsOutcome::Inside
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
    use crate::geometry::{Point, Vector};
    use crate::world::{Bounds, ObstacleShape};

    fn world(obstacles: Vec<ObstacleShape>) -> World {
        World::new(Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) }, obstacles).unwrap()
    }

    fn curve(p: &[(Real, Real)]) -> PathCurve {
        let pts: Vec<Point> = p.iter().map(|&(x, y)| Point::new(x, y)).collect();
        PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap()
    }

    #[test]
    fn a_straight_line_past_a_circle_is_clear_with_the_exact_clearance() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default().reporting());
        assert!(cert.feasible(), "{cert:?}");
        // A proven lower bound, within 1 % of the true 0.5 m.
        assert!(cert.min_clearance <= 0.5 && cert.min_clearance > 0.495, "{}", cert.min_clearance);
        assert!(cert.max_curvature_bound < 1e-9);
    }

    #[test]
    fn min_clearance_is_a_proven_lower_bound_tight_to_a_percent() {
        // A wavy path past a circle and a rotated box, for the 0.6 x 0.4 m rectangle: a dense
        // oracle (1e5 poses) can only find clearances at or above the bound, and the bound is
        // within 1 % of what it finds.
        let w = world(vec![
            ObstacleShape::Circle { center: [0.3, 1.1], radius: 0.7 },
            ObstacleShape::Rectangle { center: [3.0, -1.0], size: [1.0, 0.6], angle: 0.4 },
        ]);
        let mut robot = Robot::paper_point();
        robot.footprint = crate::robot::Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.1, 0.0],
            size: [0.6, 0.4],
            yaw: 0.0,
        }])
        .unwrap();
        robot.max_curvature = None;
        let c = curve(&[(-5.0, 0.0), (-1.0, -0.3), (1.5, 0.2), (5.0, 0.0)]);
        let cert = certify(&c, &w, &robot, &CertifyConfig::default().reporting());
        assert!(cert.collision_free, "{cert:?}");
        let loose = certify(&c, &w, &robot, &CertifyConfig::default());
        assert!(loose.min_clearance <= cert.min_clearance && loose.min_clearance > 0.0);
        let n = 100_000;
        let oracle = (0..=n)
            .map(|i| {
                let s = c.sample(i as Real / n as Real);
                w.clearance(&robot.footprint, &Pose::new(s.position, s.heading), 2.0).distance
            })
            .fold(Real::INFINITY, Real::min);
        assert!(cert.min_clearance <= oracle, "bound {} above the dense minimum {oracle}", cert.min_clearance);
        assert!(cert.min_clearance >= oracle * (1.0 - 1e-2), "bound {} vs {oracle}", cert.min_clearance);
        assert!(cert.min_clearance <= cert.min_clearance_sampled);
        // On the straight line past the circle the true minimum is 0.5 exactly.
        let line = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let w = world(vec![ObstacleShape::Circle { center: [0.01234, 1.5], radius: 1.0 }]);
        let cert = certify(&line, &w, &Robot::paper_point(), &CertifyConfig::default().reporting());
        assert!(cert.min_clearance <= 0.5 && cert.min_clearance >= 0.5 * (1.0 - 1e-2), "{}", cert.min_clearance);
    }

    #[test]
    fn a_polyline_is_certified_as_straight_pieces_and_turns_in_place() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        // Around the circle by two corners: clear for a point, and its corners have infinite
        // curvature, so it is compliant only for an unconstrained robot.
        let pts = [(-5.0, 0.0), (-1.0, 2.0), (1.0, 2.0), (5.0, 0.0)].map(|(x, y)| Point::new(x, y));
        let mut point = Robot::paper_point();
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &point, &CertifyConfig::default());
        assert!(p.certificate.collision_free && p.certificate.in_bounds, "{p:?}");
        assert!(!p.certificate.curvature_ok);
        assert_eq!(p.corners, 2);
        assert!((p.max_turn - 0.5_f64.atan()).abs() < 1e-12);
        assert!((p.certificate.length - 2.0 * 20.0_f64.sqrt() - 2.0).abs() < 1e-12);
        point.max_curvature = None;
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &point, &CertifyConfig::default().reporting());
        assert!(p.certificate.feasible());
        // Proven clearance: the middle piece runs along y = 2, 1 m from the circle.
        assert!(p.certificate.min_clearance <= 1.0);
        assert!(p.certificate.min_clearance >= 1.0 - 1e-2, "{}", p.certificate.min_clearance);
        // Straight through the circle: the chord hits it.
        let through = [Point::new(-5.0, 0.0), Point::new(5.0, 0.0)];
        let p = certify_polyline(&through, EndHeadings::default(), &w, &point, &CertifyConfig::default());
        assert!(!p.certificate.collision_free);
        assert_eq!(p.certificate.first_collision.unwrap().obstacle, Some(0));
        // A 2 m bar along x, then down −y, turning clockwise in place at (0, 1.7): the circle
        // above-right of the corner is clear of the pieces and of that turn.
        let w = world(vec![ObstacleShape::Circle { center: [0.9, 2.6], radius: 0.3 }]);
        let mut bar = Robot::paper_point();
        bar.max_curvature = None;
        bar.footprint = crate::robot::Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [2.0, 0.1],
            yaw: 0.0,
        }])
        .unwrap();
        let corner = [Point::new(-6.0, 1.7), Point::new(0.0, 1.7), Point::new(0.0, -6.0)];
        let turn_hits = (0..=10_000).any(|i| {
            let a = -std::f64::consts::FRAC_PI_2 * i as Real / 10_000.0;
            w.intersects(&bar.footprint, &Pose::new(corner[1], a))
        });
        assert!(!turn_hits, "test geometry: the clockwise turn misses the circle");
        let p = certify_polyline(&corner, EndHeadings::default(), &w, &bar, &CertifyConfig::default());
        assert!(p.certificate.collision_free, "{p:?}");
        // A goal heading of +π/2 adds a half turn in place at the end (the verdict must match a
        // dense check of that turn).
        let h = EndHeadings { start: None, goal: Some(std::f64::consts::FRAC_PI_2) };
        let p = certify_polyline(&corner, h, &w, &bar, &CertifyConfig::default());
        let end = Point::new(0.0, -6.0);
        let end_hits = (0..=10_000).any(|i| {
            let a = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * i as Real / 10_000.0;
            w.intersects(&bar.footprint, &Pose::new(end, a))
        });
        assert_eq!(p.certificate.collision_free, !end_hits);
        assert_eq!(p.corners, 2);
        assert!((p.max_turn - std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn a_polyline_corner_turn_that_sweeps_into_an_obstacle_is_caught() {
        // A 2 m bar at (0, 0) turning from +x to +y sweeps the quadrant; a small circle at 45°
        // inside it is missed by both straight pieces.
        let w = world(vec![ObstacleShape::Circle { center: [0.6, 0.6], radius: 0.1 }]);
        let mut bar = Robot::paper_point();
        bar.max_curvature = None;
        bar.footprint = crate::robot::Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [2.0, 0.1],
            yaw: 0.0,
        }])
        .unwrap();
        let pts = [Point::new(-5.0, 0.0), Point::new(0.0, 0.0), Point::new(0.0, 5.0)];
        let p = certify_polyline(&pts, EndHeadings::default(), &w, &bar, &CertifyConfig::default());
        assert!(!p.certificate.collision_free, "{p:?}");
        assert_eq!(p.certificate.first_collision.unwrap().t, 1.0);
    }

    #[test]
    fn chord_deviation_bounds_the_distance_and_angle_to_the_chord() {
        let c = curve(&[(-5.0, 0.0), (-1.0, 2.0), (1.0, 2.5), (5.0, 0.0)]);
        for seg in c.segments() {
            let (d, a) = chord_deviation(seg);
            let (p0, p1) = (seg.position(0.0), seg.position(1.0));
            let e = p1 - p0;
            let (mut dmax, mut amax): (Real, Real) = (0.0, 0.0);
            for i in 0..=10_000 {
                let u = i as Real / 10_000.0;
                dmax = dmax.max((seg.position(u) - (p0 + e * u)).length());
                let t = seg.du(u);
                amax = amax.max((e.perp_dot(t)).atan2(e.dot(t)).abs());
            }
            assert!(dmax <= d && d <= dmax * 1.2 + 1e-9, "{dmax} {d}");
            assert!(amax <= a && a <= amax * 1.2 + 1e-9, "{amax} {a}");
        }
    }

    #[test]
    fn a_line_through_a_thin_gap_between_samples_is_caught() {
        // A tiny circle on the segment: any sampling coarser than 2 cm would miss it.
        let w = world(vec![ObstacleShape::Circle { center: [0.123, 0.0], radius: 0.01 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(!cert.collision_free);
        let v = cert.first_collision.unwrap();
        assert_eq!(v.obstacle, Some(0));
        assert!((v.x - 0.113).abs() < 1e-6, "{v:?}");
    }

    #[test]
    fn the_rotating_footprint_is_certified_not_just_its_centre() {
        // The centre line passes 0.2 m below a wall, but a 2 m-long rectangle tilting with the
        // heading sweeps its front corner into it.
        let w = world(vec![ObstacleShape::Rectangle { center: [0.0, 0.45], size: [2.0, 0.4], angle: 0.0 }]);
        let point = Robot::paper_point();
        let mut car = Robot::paper_point();
        car.footprint = crate::robot::Footprint::from_pieces(vec![crate::robot::FootprintShape::Rectangle {
            center: [0.0, 0.0],
            size: [2.0, 0.2],
            yaw: 0.0,
        }])
        .unwrap();
        car.max_curvature = None;
        let c = curve(&[(-3.0, -1.5), (0.0, 0.05), (3.0, -1.5)]);
        let dense_hit = (0..=20_000).any(|i| {
            let s = c.sample(i as Real / 20_000.0);
            w.intersects(&car.footprint, &Pose::new(s.position, s.heading))
        });
        assert!(dense_hit, "test geometry: the car must really hit the wall");
        assert!(certify(&c, &w, &point, &CertifyConfig::default()).collision_free);
        let cert = certify(&c, &w, &car, &CertifyConfig::default());
        assert!(!cert.collision_free);
        assert_eq!(cert.first_collision.unwrap().obstacle, Some(0));
    }

    #[test]
    fn curvature_bound_is_proven_and_tight() {
        // A curve with a known sharp bend: attained and bound agree to the tolerance, and
        // dense sampling never exceeds the bound.
        let c = curve(&[(-2.0, 8.0), (2.0, -8.0), (6.0, 6.0), (10.0, -10.0)]);
        let w = world(vec![]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        let dense = (0..=200_000).map(|i| c.curvature(i as Real / 200_000.0).abs()).fold(0.0, Real::max);
        assert!(dense <= cert.max_curvature_bound * (1.0 + 1e-12));
        assert!(cert.max_curvature >= dense * (1.0 - 1e-6));
        assert!(cert.max_curvature_bound <= cert.max_curvature * (1.0 + 2e-6));
        assert!(!cert.curvature_ok);
    }

    #[test]
    fn overshooting_the_bounds_is_reported() {
        let w = world(vec![]);
        let c = curve(&[(-10.0, 10.0), (-6.0, 9.5), (9.0, -9.5), (10.0, -10.0)]);
        // Not-a-knot splines overshoot; PCHIP would not.
        let pts = [(-10.0, 10.0), (-6.0, 9.5), (9.0, -9.5), (10.0, -10.0)].map(|(x, y)| Point::new(x, y));
        let c2 = PathCurve::new(&pts, Knots::Uniform, Interpolation::CubicSpline, EndHeadings::default()).unwrap();
        assert!(certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default()).in_bounds);
        let c = c2;
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(!cert.in_bounds, "{cert:?}");
        assert!(cert.collision_free);
    }
}
