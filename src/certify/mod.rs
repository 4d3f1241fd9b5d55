//! Continuous certification: proofs, not samples, that a path is safe for a robot.
//!
//! A path is *feasible* when three properties hold on the whole continuous curve, not only at
//! the points someone looked at:
//!
//! | property  | method | module |
//! |-----------|--------|--------|
//! | **collision**: the swept footprint never touches an obstacle | conservative advancement | `sweep` |
//! | **bounds**: the swept footprint stays inside the map bounds | branch and bound | `bounds` |
//! | **curvature**: \|κ\| stays within the robot's limit | branch and bound | `curvature` |
//! | **sharpness**: \|dκ/ds\| stays within the robot's σ_max, κ never jumps | branch and bound, knots | `curvature` |
//!
//! Each property gets a [`Verdict`]: [`Verdict::Proven`], [`Verdict::Violated`] (where, by how
//! much) or [`Verdict::Unproven`] (why not). Only proofs of all of them make a path feasible
//! ([`Certificate::feasible`]); a violation and an unfinished proof are told apart, so a caller
//! knows whether to move the path or raise a budget. The sharpness is checked only for a robot
//! with a sharpness limit ([`Robot::max_sharpness`]); for the others it is proven by definition
//! and costs nothing, so they certify exactly as before it existed.
//!
//! # How the proofs work
//!
//! - **Curvature.** On every cubic segment, |κ(u)| = |x'y'' − y'x''| / (x'² + y'²)^{3/2}. Its
//!   numerator (degree 2) and squared speed (degree 4) are polynomials, so Bernstein range
//!   bounds bound |κ| on any sub-interval; branch and bound refines them where the bound is
//!   above the best value found. The result is the largest |κ| attained (to 1e-6 relative) and
//!   a proven upper bound; the path complies only when the *bound* is within the limit.
//! - **Sharpness.** dκ/ds = (cross'·speed² − 1.5·cross·(speed²)') / (speed²)³ on every segment:
//!   a degree-5 numerator over a degree-12 denominator, bounded on a sub-interval by the largest
//!   ratio of their Bernstein coefficients, with the same branch and bound. Between segments the
//!   curvature must not jump: a C1 curve (PCHIP) has |dκ/ds| unbounded at its knots, and is
//!   violated at the first one; a C2 spline's curvature is continuous. The path's two ends are
//!   not checked, as the robot stands there and may steer in place.
//! - **Collision.** At parameter u the footprint has clearance c (a parry distance query,
//!   through the world's BVH). No footprint point moves faster than |p'(u)| (1 + R |κ(u)|) per
//!   unit u, where R is the footprint's circumradius about `base_link` (translation plus
//!   rotation with the heading). Both factors are bounded on small sub-intervals, so advancing
//!   by c / bound can never skip a contact. Clearance at or below
//!   [`CertifyConfig::contact_tolerance`] is a contact.
//! - **Bounds.** On a parameter interval, the Bernstein bound of the root link's coordinates,
//!   plus the footprint's extent at the mid heading, minus R times the largest heading change,
//!   bounds the footprint's margin to each wall; intervals are split until the margin is
//!   proven or a midpoint sticks out.
//!
//! Alongside the verdicts a [`Certificate`] carries numbers: the arc length, the curvature
//! found and its bound, and a *proven lower bound* on the footprint-to-obstacle distance over
//! the whole path ([`Certificate::min_clearance`]).
//!
//! # Entry points
//!
//! - [`certify`]: a [`PathCurve`] (what the planner produces).
//! - [`certify_polyline`]: waypoints as the polyline they describe, turning in place at corners.
//! - [`certify_samples`]: waypoints for a car-like robot: the polyline and the C2 spline through it.
//! - [`check_path`]: a path from a file or another planner, checked against a task's endpoints
//!   (what `slimepath check` runs).
//!
//! The planner certifies many intermediate curves with [`CertifyConfig::default`]; the
//! certificate it reports, and `check`, use [`CertifyConfig::reporting`], which also tightens
//! the clearance bound to 1 %.
//!
//! ```
//! use slimepath::certify::{certify, CertifyConfig, Verdict};
//! use slimepath::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve};
//! use slimepath::geometry::{Point, Vector};
//! use slimepath::robot::Robot;
//! use slimepath::world::{Bounds, ObstacleShape, World};
//!
//! let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
//! let circle = ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 };
//! let world = World::new(bounds, vec![circle]).unwrap();
//! let through = |pts: &[(f64, f64)]| {
//!     let pts: Vec<Point> = pts.iter().map(|&(x, y)| Point::new(x, y)).collect();
//!     PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap()
//! };
//! let robot = Robot::paper_point(); // a point, |κ| ≤ 1 /m
//! let config = CertifyConfig::default().reporting();
//!
//! // Straight past the circle, 0.5 m below it.
//! let cert = certify(&through(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]), &world, &robot, &config);
//! assert!(cert.feasible());
//! assert_eq!(cert.collision, Verdict::Proven);
//! assert!(cert.min_clearance <= 0.5 && cert.min_clearance > 0.495); // proven, within 1 %
//! assert!(cert.min_clearance_sampled >= cert.min_clearance);
//! ```

mod bounds;
mod check;
mod curvature;
mod explain;
mod polyline;
mod sweep;
mod verdict;

pub use check::{check_path, CheckedPath, PathShape, PathToCheck, TaskEnds};
pub use explain::{failure_kind, failure_message};
pub use polyline::{
    certify_polyline, certify_samples, chord_deviation, Certified, PolylineCertificate, SamplesCertificate,
};
pub use verdict::{At, Verdict, Why};

use crate::geometry::curve::{segment_arc_length, PathCurve, Segment};
use crate::geometry::Real;
use crate::robot::Robot;
use crate::world::World;
use bounds::{bounds_check, BoundsOutcome};
use curvature::{curvature_verdict, segment_max_curvature, segment_max_sharpness, SegmentPolys, SharpnessPolys};
use serde::Serialize;
use sweep::{advance, Piece};
use verdict::max_or_nan;

/// Settings of [`certify`] and the other entry points: tolerances and budgets.
///
/// Tolerances are what the proofs accept as "on the line" (a contact, a wall, a limit); budgets
/// cap the work, and running out of one gives an *unproven* verdict, never a proven one.
#[derive(Debug, Clone, Copy)]
pub struct CertifyConfig {
    /// Clearance at or below this (m) counts as contact.
    pub contact_tolerance: Real,
    /// Slack on the map bounds, m: a point robot may start exactly on the boundary.
    pub bounds_tolerance: Real,
    /// Relative slack on the curvature limit: a bound up to `limit × (1 + this)` complies, so a
    /// curve the planner built to sit exactly on the limit is not refused for rounding.
    pub curvature_tolerance: Real,
    /// Radius of the nearest-obstacle search, m; larger steps need a larger radius.
    pub search_radius: Real,
    /// Budget of clearance queries; past it the collision verdict is unproven (never "clear").
    pub max_steps: usize,
    /// Relative tolerance of the curvature maximum (and of the sharpness maximum).
    pub curvature_rel_tol: Real,
    /// Largest difference of the curvature across an interior knot, 1/m, that the sharpness
    /// proof reads as rounding rather than a jump. A C2 spline's curvature is continuous in
    /// exact arithmetic and differs across its knots by about 1e-13 1/m in floating point; a
    /// C1 curve's (PCHIP's) jumps by a visible amount, where |dκ/ds| is unbounded. Only robots
    /// with a sharpness limit are checked.
    pub curvature_jump_tolerance: Real,
    /// Relative tolerance of the proven clearance bound: steps near the smallest clearance are
    /// refined until the bound is within this fraction of the smallest clearance seen (or the
    /// refinement budget runs out: the bound is then looser, never wrong).
    pub clearance_rel_tol: Real,
    /// Budget of that refinement, in clearance queries per query of the advancement (at least
    /// 250 of them in all when not 0); 0 (the default) skips it. See [`CertifyConfig::reporting`].
    pub clearance_refine_factor: usize,
    /// [`check_path`]: how far (m) the first and last waypoints of a list of samples may be from
    /// the task's start and goal. They are moved onto them: a path written with rounded
    /// coordinates still runs between exactly those points. Farther is an input error.
    pub sample_end_tolerance: Real,
    /// [`check_path`]: how closely (m, and rad for headings) the endpoints a plan file records
    /// must match the task's. The curve is rebuilt from the recorded ones, so only rounding may
    /// separate them.
    pub recorded_end_tolerance: Real,
}

impl Default for CertifyConfig {
    fn default() -> Self {
        CertifyConfig {
            contact_tolerance: 1e-9,
            bounds_tolerance: 1e-9,
            curvature_tolerance: 1e-9,
            search_radius: 2.0,
            max_steps: 2_000_000,
            curvature_rel_tol: 1e-6,
            curvature_jump_tolerance: 1e-9,
            clearance_rel_tol: 1e-2,
            clearance_refine_factor: 0,
            sample_end_tolerance: 1e-3,
            recorded_end_tolerance: 1e-9,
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

/// Where a contact or a bounds violation was found, and how bad it is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Violation {
    /// Arc length from the start of the path, m.
    pub s: Real,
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

/// The outcome of [`certify`]: a verdict per property, and what the proofs measured.
///
/// `#[non_exhaustive]`: only the certifier makes certificates ([`certify`],
/// [`check_path`]); other crates read them, and a new proof (a new field) does not break them.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Certificate {
    /// Collision: proven clear, violated at the first contact found (by its penetration depth,
    /// m; [`Certificate::first_collision`] has the obstacle), or unproven (step budget, cusp,
    /// NaN).
    pub collision: Verdict,
    /// Bounds: proven inside, violated at the first overshoot found (by how far, m;
    /// [`Certificate::first_out_of_bounds`] has the position), or unproven.
    pub bounds: Verdict,
    /// Curvature: proven within the robot's limit (always, when it has none), violated where
    /// the largest |κ| was found (by its excess, 1/m), or unproven (the bound stayed above the
    /// limit though no value found did, or NaN).
    pub curvature: Verdict,
    /// Largest |κ| attained, 1/m.
    pub max_curvature: Real,
    /// Proven upper bound on |κ|, 1/m (NaN when the arithmetic overflowed).
    pub max_curvature_bound: Real,
    /// Sharpness: for a robot with a sharpness limit σ_max ([`Robot::max_sharpness`]), proven
    /// |dκ/ds| ≤ σ_max on every segment and no curvature jump at an interior knot; violated
    /// where the largest |dκ/ds| was found (by its excess, 1/m²) or at the first knot where the
    /// curvature jumps (by an infinite amount, as the curvature changes over no length); or
    /// unproven. Always proven, and not checked, for a robot without a sharpness limit.
    pub sharpness: Verdict,
    /// Largest |dκ/ds| attained, 1/m² (infinite at a curvature jump); `None` when the robot has
    /// no sharpness limit, so nothing was computed.
    pub max_sharpness: Option<Real>,
    /// Proven upper bound on |dκ/ds| over the whole curve, 1/m² (infinite at a curvature jump,
    /// NaN when the arithmetic overflowed); `None` without a sharpness limit.
    pub max_sharpness_bound: Option<Real>,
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
    /// The contact behind a violated collision verdict: where, which obstacle, how deep.
    pub first_collision: Option<Violation>,
    /// The overshoot behind a violated bounds verdict.
    pub first_out_of_bounds: Option<Violation>,
    /// Arc length, m.
    pub length: Real,
    /// Clearance queries made.
    pub steps: usize,
}

impl Certificate {
    /// Collision-free, inside the bounds and within the curvature limit, and (for a robot with
    /// a sharpness limit) within it: all proven.
    pub fn feasible(&self) -> bool {
        self.collision_free() && self.in_bounds() && self.curvature_ok() && self.sharpness_ok()
    }

    /// The swept footprint is proven never to touch an obstacle.
    pub fn collision_free(&self) -> bool {
        self.collision.is_proven()
    }

    /// The swept footprint is proven to stay inside the map bounds.
    pub fn in_bounds(&self) -> bool {
        self.bounds.is_proven()
    }

    /// The curvature's proven upper bound is within the robot's limit (true when unconstrained).
    pub fn curvature_ok(&self) -> bool {
        self.curvature.is_proven()
    }

    /// The sharpness's proven upper bound is within the robot's limit and the curvature has no
    /// jump (true when the robot has no sharpness limit).
    pub fn sharpness_ok(&self) -> bool {
        self.sharpness.is_proven()
    }

    /// The collision or the bounds proof stopped short (budget, cusp, NaN): neither clear nor
    /// hit, inside nor outside, was shown for it. The report's `failure` is then
    /// `inconclusive`.
    pub fn inconclusive(&self) -> bool {
        self.collision.is_unproven() || self.bounds.is_unproven()
    }

    /// A certificate of a path of `length` m before any proof: everything proven, no curvature,
    /// and the clearances at the search radius, for the proofs to lower.
    fn unchecked(length: Real, config: &CertifyConfig) -> Certificate {
        Certificate {
            collision: Verdict::Proven,
            bounds: Verdict::Proven,
            curvature: Verdict::Proven,
            max_curvature: 0.0,
            max_curvature_bound: 0.0,
            sharpness: Verdict::Proven,
            max_sharpness: None,
            max_sharpness_bound: None,
            min_clearance: config.search_radius,
            min_clearance_sampled: config.search_radius,
            min_clearance_obstacle: None,
            first_collision: None,
            first_out_of_bounds: None,
            length,
            steps: 0,
        }
    }

    /// Records one piece's bounds outcome; true when it ends the bounds proof (outside, or not
    /// provable), since the first violation is the one reported.
    fn record_bounds(&mut self, outcome: BoundsOutcome) -> bool {
        match outcome {
            BoundsOutcome::Inside => false,
            BoundsOutcome::Outside(v) => {
                self.bounds = Verdict::Violated { at: At::Arc { s: v.s }, by: v.depth };
                self.first_out_of_bounds = Some(v);
                true
            }
            BoundsOutcome::Unproven(why) => {
                self.bounds = Verdict::Unproven { why };
                true
            }
        }
    }
}

/// Certifies `curve` for `robot` in `world`: the proofs of the module docs, one after the
/// other, on the continuous curve.
///
/// 1. **Curvature**, segment by segment: the largest |κ| attained and its proven bound, and the
///    verdict against `robot.max_curvature` (with [`CertifyConfig::curvature_tolerance`]); for
///    a robot with a sharpness limit also the sharpness (the knots first, then |dκ/ds| segment by
///    segment), against `robot.max_sharpness`.
/// 2. **Bounds**, segment by segment, stopping at the first violation.
/// 3. **Collision**, by conservative advancement along the whole curve, stopping at the first
///    contact; then, with [`CertifyConfig::reporting`], the clearance bound is tightened.
///
/// The result never claims more than was shown: a budget that runs out or a NaN gives an
/// [`Verdict::Unproven`] verdict, which is not feasible. Deterministic: the same inputs give a
/// bit-identical certificate. The module docs have a path that is proven clear; here, one that
/// is not:
///
/// ```
/// use slimepath::certify::{certify, At, CertifyConfig, Verdict};
/// use slimepath::geometry::curve::{EndHeadings, Interpolation, Knots, PathCurve};
/// use slimepath::geometry::{Point, Vector};
/// use slimepath::robot::Robot;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
/// let world = World::new(bounds, vec![ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 }]).unwrap();
/// let pts = [Point::new(-5.0, 1.5), Point::new(0.0, 1.5), Point::new(5.0, 1.5)];
/// let line = PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap();
/// let cert = certify(&line, &world, &Robot::paper_point(), &CertifyConfig::default());
/// // Straight through the circle: violated where the line enters it, 4 m from the start.
/// let Verdict::Violated { at: At::Arc { s }, by } = cert.collision else { panic!("{:?}", cert.collision) };
/// assert!((s - 4.0).abs() < 1e-6 && by >= 0.0);
/// assert_eq!(cert.first_collision.unwrap().obstacle, Some(0));
/// // The other properties have their own verdicts: inside the bounds, and straight.
/// assert!(cert.in_bounds() && cert.curvature_ok() && !cert.feasible());
/// assert_eq!(cert.min_clearance, 0.0); // no clearance is claimed for a path that hits
/// ```
pub fn certify(curve: &PathCurve, world: &World, robot: &Robot, config: &CertifyConfig) -> Certificate {
    let segments = curve.segments();
    let polys: Vec<SegmentPolys> = segments.iter().map(SegmentPolys::new).collect();
    // Arc length at the start of each segment, m, for the verdicts' places.
    let starts: Vec<Real> = segments
        .iter()
        .scan(0.0, |s, seg| {
            let s0 = *s;
            *s += segment_arc_length(seg, 0.0, 1.0, 8);
            Some(s0)
        })
        .collect();
    let pieces: Vec<Piece<'_>> =
        segments.iter().zip(&polys).zip(&starts).map(|((seg, polys), &s0)| Piece::Curve { seg, polys, s0 }).collect();
    let mut cert = Certificate::unchecked(curve.length(), config);
    certify_curvature(&pieces, robot.max_curvature, config, &mut cert);
    if let Some(limit) = robot.max_sharpness {
        certify_sharpness(&pieces, limit, config, &mut cert);
    }
    for ((seg, p), &s0) in segments.iter().zip(&polys).zip(&starts) {
        if cert.record_bounds(bounds_check((seg, p, s0), world, &robot.footprint, config)) {
            break;
        }
    }
    // A curve that already breaks its curvature (or sharpness) limit cannot be feasible, and at
    // its kinks the sweep's steps shrink as 1/κ: `facing-wall-1-car` for a car that may not
    // reverse spent 10 of its 12 s sweeping forward attempts with κ up to 463 1/m. Such a
    // curve's collision proof gets a smaller budget; past it, collision is unproven, never
    // called clear.
    let limited;
    let config = if cert.curvature.is_violated() || cert.sharpness.is_violated() {
        limited = CertifyConfig { max_steps: config.max_steps.min(INFEASIBLE_CURVE_STEPS), ..*config };
        &limited
    } else {
        config
    };
    advance(&pieces, world, &robot.footprint, config, &mut cert);
    cert
}

use crate::decisions::INFEASIBLE_CURVE_STEPS;

/// The curvature proof over the curve's pieces: sets `max_curvature`, `max_curvature_bound`
/// and the curvature verdict of `cert` against `limit` (1/m).
fn certify_curvature(pieces: &[Piece<'_>], limit: Option<Real>, config: &CertifyConfig, cert: &mut Certificate) {
    let mut at = At::Arc { s: 0.0 };
    for piece in pieces {
        let Piece::Curve { polys, .. } = piece else { continue };
        let m = segment_max_curvature(polys, config.curvature_rel_tol);
        if m.attained > cert.max_curvature {
            at = At::Arc { s: piece.s(m.u) };
        }
        cert.max_curvature = max_or_nan(cert.max_curvature, m.attained);
        cert.max_curvature_bound = max_or_nan(cert.max_curvature_bound, m.bound);
    }
    cert.curvature =
        curvature_verdict(cert.max_curvature, at, cert.max_curvature_bound, limit, config.curvature_tolerance);
}

/// The sharpness proof over the curve's pieces, against `limit` (1/m²): sets `max_sharpness`,
/// `max_sharpness_bound` and the sharpness verdict of `cert`.
///
/// First the interior knots, in order: where the curvature differs across one by more than
/// [`CertifyConfig::curvature_jump_tolerance`], |dκ/ds| is unbounded, and the verdict is
/// violated there (the first such knot along the path). Otherwise each segment's largest
/// |dκ/ds| and its proven bound, by branch and bound ([`segment_max_sharpness`]). The ends of
/// the curve are not knots between segments: the robot stands there, and may steer while it
/// does. Turns in place carry no curvature and are skipped.
fn certify_sharpness(pieces: &[Piece<'_>], limit: Real, config: &CertifyConfig, cert: &mut Certificate) {
    let curves: Vec<(&Segment, &SegmentPolys, Real)> = pieces
        .iter()
        .filter_map(|p| match p {
            Piece::Curve { seg, polys, s0 } => Some((*seg, *polys, *s0)),
            Piece::Turn { .. } => None,
        })
        .collect();
    for w in curves.windows(2) {
        let (before, after) = (w[0].0.curvature(1.0), w[1].0.curvature(0.0));
        let jump = (after - before).abs();
        // NaN is no proof of continuity either.
        if !(jump <= config.curvature_jump_tolerance) {
            cert.max_sharpness = Some(Real::INFINITY);
            cert.max_sharpness_bound = Some(Real::INFINITY);
            cert.sharpness = if jump.is_nan() {
                Verdict::Unproven { why: Why::NotANumber }
            } else {
                Verdict::Violated { at: At::Arc { s: w[1].2 }, by: Real::INFINITY }
            };
            return;
        }
    }
    let (mut attained, mut bound): (Real, Real) = (0.0, 0.0);
    let mut at = At::Arc { s: 0.0 };
    for piece in pieces {
        let Piece::Curve { polys, .. } = piece else { continue };
        let m = segment_max_sharpness(&SharpnessPolys::new(polys), config.curvature_rel_tol);
        if m.attained > attained {
            at = At::Arc { s: piece.s(m.u) };
        }
        attained = max_or_nan(attained, m.attained);
        bound = max_or_nan(bound, m.bound);
    }
    cert.max_sharpness = Some(attained);
    cert.max_sharpness_bound = Some(bound);
    cert.sharpness = curvature_verdict(attained, at, bound, Some(limit), config.curvature_tolerance);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::{EndHeadings, Interpolation, Knots};
    use crate::geometry::{Point, Pose, Vector};
    use crate::robot::{Footprint, FootprintShape};
    use crate::world::{Bounds, ObstacleShape};

    /// A 20 m square world around the origin with these obstacles.
    pub(super) fn world(obstacles: Vec<ObstacleShape>) -> World {
        World::new(Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) }, obstacles).unwrap()
    }

    /// The uniform-knot PCHIP curve through these points.
    pub(super) fn curve(p: &[(Real, Real)]) -> PathCurve {
        let pts: Vec<Point> = p.iter().map(|&(x, y)| Point::new(x, y)).collect();
        PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap()
    }

    /// An unconstrained robot with one rectangular footprint piece.
    pub(super) fn rectangle_robot(center: [Real; 2], size: [Real; 2]) -> Robot {
        let mut robot = Robot::paper_point();
        robot.footprint = Footprint::from_pieces(vec![FootprintShape::Rectangle { center, size, yaw: 0.0 }]).unwrap();
        robot.max_curvature = None;
        robot
    }

    /// The clearance bound of a straight line past a circle is proven and within 1 % of the
    /// exact 0.5 m.
    #[test]
    fn a_straight_line_past_a_circle_is_clear_with_the_exact_clearance() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default().reporting());
        assert!(cert.feasible(), "{cert:?}");
        assert_eq!((cert.collision, cert.bounds, cert.curvature), (Verdict::Proven, Verdict::Proven, Verdict::Proven));
        assert!(cert.min_clearance <= 0.5 && cert.min_clearance > 0.495, "{}", cert.min_clearance);
        assert!(cert.max_curvature_bound < 1e-9);
    }

    /// A wavy path past a circle and a rotated box, for a 0.6 x 0.4 m rectangle: a dense
    /// oracle (1e5 poses) finds clearances only at or above the bound, and the bound is within
    /// 1 % of what it finds.
    #[test]
    fn min_clearance_is_a_proven_lower_bound_tight_to_a_percent() {
        let w = world(vec![
            ObstacleShape::Circle { center: [0.3, 1.1], radius: 0.7 },
            ObstacleShape::Rectangle { center: [3.0, -1.0], size: [1.0, 0.6], angle: 0.4 },
        ]);
        let robot = rectangle_robot([0.1, 0.0], [0.6, 0.4]);
        let c = curve(&[(-5.0, 0.0), (-1.0, -0.3), (1.5, 0.2), (5.0, 0.0)]);
        let cert = certify(&c, &w, &robot, &CertifyConfig::default().reporting());
        assert!(cert.collision_free(), "{cert:?}");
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

    /// A tiny circle on the line, which any sampling coarser than 2 cm would miss, is hit, and
    /// the verdict says where: at x = 0.113, 5.113 m from the start.
    #[test]
    fn a_line_through_a_thin_gap_between_samples_is_caught() {
        let w = world(vec![ObstacleShape::Circle { center: [0.123, 0.0], radius: 0.01 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let cert = certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default());
        assert!(!cert.collision_free() && !cert.inconclusive());
        let v = cert.first_collision.unwrap();
        assert_eq!(v.obstacle, Some(0));
        assert!((v.x - 0.113).abs() < 1e-6, "{v:?}");
        let Verdict::Violated { at: At::Arc { s }, by } = cert.collision else { panic!("{:?}", cert.collision) };
        assert!((s - 5.113).abs() < 1e-6 && s == v.s, "{s}");
        assert_eq!(by, v.depth);
        assert_eq!(cert.min_clearance, 0.0);
    }

    /// The centre line passes 0.2 m below a wall, but a 2 m-long rectangle tilting with the
    /// heading sweeps its front corner into it.
    #[test]
    fn the_rotating_footprint_is_certified_not_just_its_centre() {
        let w = world(vec![ObstacleShape::Rectangle { center: [0.0, 0.45], size: [2.0, 0.4], angle: 0.0 }]);
        let car = rectangle_robot([0.0, 0.0], [2.0, 0.2]);
        let c = curve(&[(-3.0, -1.5), (0.0, 0.05), (3.0, -1.5)]);
        let dense_hit = (0..=20_000).any(|i| {
            let s = c.sample(i as Real / 20_000.0);
            w.intersects(&car.footprint, &Pose::new(s.position, s.heading))
        });
        assert!(dense_hit, "test geometry: the car must really hit the wall");
        assert!(certify(&c, &w, &Robot::paper_point(), &CertifyConfig::default()).collision_free());
        let cert = certify(&c, &w, &car, &CertifyConfig::default());
        assert!(cert.collision.is_violated());
        assert_eq!(cert.first_collision.unwrap().obstacle, Some(0));
    }

    /// A curve with a known sharp bend: attained and bound agree to the tolerance, dense
    /// sampling never exceeds the bound, and the violation is reported where the maximum is.
    #[test]
    fn curvature_bound_is_proven_and_tight() {
        let c = curve(&[(-2.0, 8.0), (2.0, -8.0), (6.0, 6.0), (10.0, -10.0)]);
        let cert = certify(&c, &world(vec![]), &Robot::paper_point(), &CertifyConfig::default());
        let dense = (0..=200_000).map(|i| c.curvature(i as Real / 200_000.0).abs()).fold(0.0, Real::max);
        assert!(dense <= cert.max_curvature_bound * (1.0 + 1e-12));
        assert!(cert.max_curvature >= dense * (1.0 - 1e-6));
        assert!(cert.max_curvature_bound <= cert.max_curvature * (1.0 + 2e-6));
        let Verdict::Violated { at: At::Arc { s }, by } = cert.curvature else { panic!("{:?}", cert.curvature) };
        assert_eq!(by, cert.max_curvature - 1.0);
        // The curvature at the reported place is the maximum: find its parameter densely.
        let samples = c.sample_by_arc_length(1e-3);
        let near = samples.iter().min_by(|a, b| (a.s - s).abs().total_cmp(&(b.s - s).abs())).unwrap();
        assert!(near.kappa.abs() >= cert.max_curvature * 0.99, "κ {} at s = {s}", near.kappa);
    }

    /// Not-a-knot splines overshoot the corner of the map; PCHIP does not.
    #[test]
    fn overshooting_the_bounds_is_reported() {
        let w = world(vec![]);
        let p = [(-10.0, 10.0), (-6.0, 9.5), (9.0, -9.5), (10.0, -10.0)];
        assert!(certify(&curve(&p), &w, &Robot::paper_point(), &CertifyConfig::default()).in_bounds());
        let pts = p.map(|(x, y)| Point::new(x, y));
        let spline = PathCurve::new(&pts, Knots::Uniform, Interpolation::CubicSpline, EndHeadings::default()).unwrap();
        let cert = certify(&spline, &w, &Robot::paper_point(), &CertifyConfig::default());
        let Verdict::Violated { at: At::Arc { s }, by } = cert.bounds else { panic!("{:?}", cert.bounds) };
        let v = cert.first_out_of_bounds.unwrap();
        assert_eq!((s, by), (v.s, v.depth));
        assert!(by > 0.0 && s > 0.0 && s < cert.length);
        assert!(cert.collision_free());
    }

    /// A budget that runs out is unproven, not a collision: nothing was hit, and no clearance
    /// is claimed.
    #[test]
    fn running_out_of_steps_is_unproven_not_a_hit() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 1.5], radius: 1.0 }]);
        let c = curve(&[(-5.0, 0.0), (0.0, 0.0), (5.0, 0.0)]);
        let config = CertifyConfig { max_steps: 3, ..CertifyConfig::default() };
        let cert = certify(&c, &w, &Robot::paper_point(), &config);
        let Verdict::Unproven { why: Why::StepBudget { s } } = cert.collision else { panic!("{:?}", cert.collision) };
        assert!(s > 0.0 && s < 10.0, "{s}");
        assert!(!cert.feasible() && cert.inconclusive() && cert.first_collision.is_none());
        assert_eq!(cert.min_clearance, 0.0);
    }

    /// A curve whose coordinates overflow when squared: every curvature quotient is NaN, which
    /// `f64::max` would drop, making the limit look met: nothing is proven.
    #[test]
    fn nan_curvature_is_unproven_not_compliant() {
        let pts = [Point::new(0.0, 0.0), Point::new(1e160, 1e160), Point::new(2e160, 0.0)];
        let c = PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap();
        let cert = certify(&c, &world(vec![]), &Robot::paper_point(), &CertifyConfig::default());
        assert_eq!(cert.curvature, Verdict::Unproven { why: Why::NotANumber });
        assert!(cert.max_curvature_bound.is_nan());
        // The sweep's speed bound overflows too: nothing is claimed, and no step is wasted.
        assert_eq!(cert.collision, Verdict::Unproven { why: Why::NotANumber });
        assert!(cert.steps == 0 && !cert.feasible());
    }

    /// A point robot with these limits (1/m and 1/m²).
    fn limited_point(kappa: Option<Real>, sigma: Option<Real>) -> Robot {
        Robot { max_curvature: kappa, max_sharpness: sigma, ..Robot::paper_point() }
    }

    /// |dκ/ds| of `c` by central differences of κ over the arc length, at `n` arc-length samples
    /// (the test's oracle, independent of the polynomials the proof uses).
    fn sampled_sharpness(c: &PathCurve, spacing: Real) -> Vec<(Real, Real)> {
        let a = c.sample_by_arc_length(spacing);
        a.windows(2).map(|w| (0.5 * (w[0].s + w[1].s), (w[1].kappa - w[0].kappa).abs() / (w[1].s - w[0].s))).collect()
    }

    /// PCHIP's curvature jumps at its interior knots: for a robot with a sharpness limit the
    /// certificate refuses it at the first knot, 1 segment's arc length from the start, by an
    /// unbounded amount, however high the limit; for the same robot without one it is feasible
    /// and nothing about sharpness is computed.
    #[test]
    fn a_curvature_jump_at_a_pchip_knot_is_refused_for_a_robot_with_a_sharpness_limit() {
        let c = curve(&[(-6.0, 0.0), (-2.0, 1.0), (2.0, -1.0), (6.0, 0.0)]);
        let segs = c.segments();
        let first_jump = (segs[1].curvature(0.0) - segs[0].curvature(1.0)).abs();
        assert!(first_jump > 1e-2, "test geometry: κ must jump at the first knot ({first_jump})");
        let cert = certify(&c, &world(vec![]), &limited_point(Some(10.0), Some(1e6)), &CertifyConfig::default());
        let knot = segment_arc_length(&segs[0], 0.0, 1.0, 8);
        assert_eq!(cert.sharpness, Verdict::Violated { at: At::Arc { s: knot }, by: Real::INFINITY });
        assert_eq!((cert.max_sharpness, cert.max_sharpness_bound), (Some(Real::INFINITY), Some(Real::INFINITY)));
        assert!(cert.curvature_ok() && cert.collision_free() && !cert.sharpness_ok() && !cert.feasible());
        let free = certify(&c, &world(vec![]), &limited_point(Some(10.0), None), &CertifyConfig::default());
        assert!(free.feasible() && free.sharpness_ok());
        assert_eq!((free.max_sharpness, free.max_sharpness_bound), (None, None));
        // Apart from the sharpness, the two certificates are the same.
        let unchecked =
            Certificate { sharpness: Verdict::Proven, max_sharpness: None, max_sharpness_bound: None, ..cert };
        assert_eq!(unchecked, free);
    }

    /// A C2 spline (clamped to fixed headings) whose curvature changes by up to about
    /// 0.8 1/m² per metre: within a limit of 1 1/m² it is proven, with a bound at or above every
    /// sampled |dκ/ds| and within 1e-5 of the largest value found; below its maximum it is
    /// refused where |dκ/ds| is largest, by the excess, and the curvature there really changes
    /// that fast.
    #[test]
    fn a_curve_that_breaks_the_sharpness_limit_is_refused_with_the_place_and_amount() {
        let pts: Vec<Point> = [(-6.0, 0.0), (-3.0, 0.5), (0.0, -0.5), (3.0, 0.8), (6.0, 0.0)]
            .iter()
            .map(|&(x, y)| Point::new(x, y))
            .collect();
        let headings = EndHeadings { start: Some(0.0), goal: Some(0.0) };
        let c = PathCurve::new(&pts, Knots::ChordLength, Interpolation::ClampedSpline, headings).unwrap();
        let sampled = sampled_sharpness(&c, 1e-3);
        let (s_max, dense) = sampled.iter().copied().fold((0.0, 0.0), |m, x| if x.1 > m.1 { x } else { m });
        assert!(dense > 0.3 && dense < 1.0, "test geometry: {dense}");
        let w = world(vec![]);
        let ok = certify(&c, &w, &limited_point(Some(2.0), Some(1.0)), &CertifyConfig::default());
        assert!(ok.feasible(), "{ok:?}");
        let (max, bound) = (ok.max_sharpness.unwrap(), ok.max_sharpness_bound.unwrap());
        assert!(bound >= dense && bound <= max * (1.0 + 1e-5), "bound {bound}, max {max}, sampled {dense}");
        assert!(max >= dense * (1.0 - 1e-3), "{max} vs {dense}");
        let limit = 0.8 * dense;
        let cert = certify(&c, &w, &limited_point(Some(2.0), Some(limit)), &CertifyConfig::default());
        let Verdict::Violated { at: At::Arc { s }, by } = cert.sharpness else { panic!("{:?}", cert.sharpness) };
        assert_eq!(by, cert.max_sharpness.unwrap() - limit);
        assert!((by - 0.2 * dense).abs() <= 1e-3 * dense, "{by}");
        assert!((s - s_max).abs() < 0.05, "at {s}, the largest sampled |dκ/ds| at {s_max}");
        assert!(cert.curvature_ok() && !cert.feasible());
        // The not-a-knot spline with the same headings jumps where they overwrite its end slopes.
        let jumpy = PathCurve::new(&pts, Knots::ChordLength, Interpolation::CubicSpline, headings).unwrap();
        let cert = certify(&jumpy, &w, &limited_point(Some(2.0), Some(1.0)), &CertifyConfig::default());
        assert!(matches!(cert.sharpness, Verdict::Violated { by, .. } if by.is_infinite()), "{:?}", cert.sharpness);
    }
}
