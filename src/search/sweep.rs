//! The swept footprint of an arc, checked conservatively against the parry world.
//!
//! Driving `ds` m along an arc of curvature κ moves every footprint point by at most
//! `(1 + R |κ|) ds`, where R is the footprint's circumradius about `base_link` (translation plus
//! rotation). So if the footprint has clearance `c` at arc length `s`, nothing can touch before
//! `s + c / (1 + R|κ|)`: conservative advancement never skips a contact, however thin the
//! obstacle. The same bound holds for the distance to the map's edge, which lets a point robot
//! start exactly on the boundary (the steps then grow geometrically away from it).

use super::arc::{Arc, Gear, Motion, Pose2};
use super::grid::ClearanceField;
use crate::geometry::{Pose, Real, Vector};
use crate::robot::Footprint;
use crate::world::World;

/// How far above the margin (m) the clearance field's bound must be for a pose to count as
/// clear without an exact query.
const FIELD_SLACK: Real = 0.005;

/// What one swept check needs: the world, the footprint and the tolerances.
pub(crate) struct Sweeper<'a> {
    pub world: &'a World,
    pub footprint: &'a Footprint,
    /// Clearance (m) at or below which the footprint counts as touching an obstacle.
    pub margin: Real,
    /// Slack on the map bounds, m (as the certifier's).
    pub bounds_tolerance: Real,
    /// Most clearance queries one arc may take; past it the arc counts as blocked, which is
    /// the conservative answer for an arc grazing a wall.
    pub max_steps: usize,
    circumradius: Real,
    search_radius: Real,
    /// Discs (centre in `base_link`, radius) whose union covers the footprint, and a clearance
    /// field: together a cheap lower bound on the clearance that spares most parry queries.
    cover: Vec<([Real; 2], Real)>,
    field: Option<&'a ClearanceField>,
    /// Whether an exact parry query decides where the field's bound cannot (else such a pose
    /// counts as blocked).
    pub exact: std::cell::Cell<bool>,
}

/// Discs covering the footprint: its centred disc; or the squares of side `side` m tiling its
/// bounding box in `base_link`, each in the disc through its corners, kept where that disc
/// meets the footprint. Every footprint point lies in some square, whose disc then meets the
/// footprint, so the kept discs cover it; they overshoot its outline by at most `side/√2`.
pub(crate) fn cover_discs(footprint: &Footprint, side: Real) -> Vec<([Real; 2], Real)> {
    use parry2d_f64::bounding_volume::BoundingVolume;
    if let Some(r) = footprint.centered_disc_radius() {
        return vec![([0.0, 0.0], r)];
    }
    let Some(aabb) = footprint.parts().iter().map(|(pose, shape)| shape.compute_aabb(pose)).reduce(|a, b| a.merged(&b))
    else {
        return vec![([0.0, 0.0], 0.0)];
    };
    let (w, h) = (aabb.maxs.x - aabb.mins.x, aabb.maxs.y - aabb.mins.y);
    // At most 64 squares along a side: a bound on the lookups per pose.
    let side = side.max(w / 64.0).max(h / 64.0).max(1e-6);
    let (nx, ny) = ((w / side).ceil().max(1.0) as usize, (h / side).ceil().max(1.0) as usize);
    let (sx, sy) = (w / nx as Real, h / ny as Real);
    let radius = 0.5 * sx.hypot(sy);
    let mut out = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let c = Vector::new(aabb.mins.x + (i as Real + 0.5) * sx, aabb.mins.y + (j as Real + 0.5) * sy);
            let meets = footprint.parts().iter().any(|(pose, shape)| shape.distance_to_point(pose, c, true) <= radius);
            if meets {
                out.push(([c.x, c.y], radius));
            }
        }
    }
    out
}

impl<'a> Sweeper<'a> {
    pub fn new(world: &'a World, footprint: &'a Footprint, margin: Real, search_radius: Real) -> Self {
        Sweeper {
            world,
            footprint,
            margin,
            bounds_tolerance: 1e-9,
            max_steps: 2_000,
            circumradius: footprint.circumradius(),
            search_radius,
            cover: Vec::new(),
            field: None,
            exact: std::cell::Cell::new(true),
        }
    }

    /// Uses `field` and discs covering the footprint (see [`cover_discs`]) for cheap lower
    /// bounds before any exact query.
    pub fn with_field(mut self, field: &'a ClearanceField, cover: Vec<([Real; 2], Real)>) -> Self {
        self.field = Some(field);
        self.cover = cover;
        self
    }

    /// A lower bound on the obstacle clearance at `pose` from the field and the cover discs
    /// (−∞ without a field).
    ///
    /// Stops at the first disc whose bound is at most `floor` m and returns that bound: the
    /// callers only compare the result with `floor`, so below it any such value answers as
    /// the minimum would.
    fn field_bound(&self, pose: Pose2, floor: Real) -> Real {
        let Some(field) = self.field else { return Real::NEG_INFINITY };
        let (s, c) = pose.theta.sin_cos();
        let mut least = Real::INFINITY;
        for &([x, y], r) in &self.cover {
            let b = field.lower_bound(Vector::new(pose.x + c * x - s * y, pose.y + s * x + c * y)) - r;
            if b <= floor {
                return b;
            }
            least = least.min(b);
        }
        least
    }

    /// Clearance of the footprint at `pose` to obstacles (capped at the search radius) and its
    /// signed margin to the map's edge, m.
    pub fn clearance(&self, pose: Pose2) -> (Real, Real) {
        let p = Pose::new(Vector::new(pose.x, pose.y), pose.theta);
        let c = self.world.clearance(self.footprint, &p, self.search_radius).distance;
        let aabb = World::footprint_aabb(self.footprint, &p);
        (c, self.world.bounds().inner_margin(&aabb))
    }

    /// The footprint's signed margin to the map's edge, m: from the circumscribed disc when
    /// that is far inside, else from the footprint's bounding box.
    fn bounds_margin(&self, pose: Pose2) -> Real {
        let b = self.world.bounds();
        let disc =
            (pose.x - b.min.x).min(b.max.x - pose.x).min(pose.y - b.min.y).min(b.max.y - pose.y) - self.circumradius;
        if disc > 0.25 {
            return disc;
        }
        let p = Pose::new(Vector::new(pose.x, pose.y), pose.theta);
        b.inner_margin(&World::footprint_aabb(self.footprint, &p))
    }

    /// Whether the footprint at `pose` is clear of obstacles and inside the bounds.
    pub fn pose_is_free(&self, pose: Pose2) -> bool {
        let (c, b) = self.clearance(pose);
        c > self.margin && b >= -self.bounds_tolerance
    }

    /// Whether the footprint swept along `arc` from `from` stays clear and inside the bounds,
    /// with the smallest obstacle clearance seen (m) when it does.
    pub fn arc_is_free(&self, from: Pose2, arc: &Arc) -> Option<Real> {
        let rate = 1.0 + self.circumradius * arc.max_abs_kappa();
        let mut s = 0.0;
        let mut smallest = Real::INFINITY;
        for _ in 0..self.max_steps {
            let pose = arc.advance(from, s);
            // The field's bound is a true lower bound, so advancing by it is as sound as by
            // the exact clearance; the exact query is needed only where the bound is small.
            let quick = self.field_bound(pose, self.margin + FIELD_SLACK);
            let (c, b) = if quick > self.margin + FIELD_SLACK {
                (quick, self.bounds_margin(pose))
            } else if self.exact.get() {
                self.clearance(pose)
            } else {
                return None;
            };
            if c <= self.margin || b < -self.bounds_tolerance {
                return None;
            }
            smallest = smallest.min(c);
            if s >= arc.length {
                return Some(smallest);
            }
            let room = (c - self.margin).min(b + self.bounds_tolerance);
            s = (s + room / rate).min(arc.length);
        }
        None
    }

    /// Whether the footprint turning on the spot at `at` by `angle` rad stays clear and inside
    /// the bounds, with the smallest obstacle clearance seen (m) when it does.
    ///
    /// Turning by dφ moves every footprint point by at most R·dφ (R the circumradius about
    /// `base_link`), so the same conservative advancement as along an arc applies, in angle.
    pub fn spin_is_free(&self, at: Pose2, angle: Real) -> Option<Real> {
        let rate = self.circumradius.max(1e-12);
        let total = angle.abs();
        let mut phi = 0.0;
        let mut smallest = Real::INFINITY;
        for _ in 0..self.max_steps {
            let pose = Pose2 { theta: at.theta + angle.signum() * phi, ..at };
            let quick = self.field_bound(pose, self.margin + FIELD_SLACK);
            let (c, b) = if quick > self.margin + FIELD_SLACK {
                (quick, self.bounds_margin(pose))
            } else if self.exact.get() {
                self.clearance(pose)
            } else {
                return None;
            };
            if c <= self.margin || b < -self.bounds_tolerance {
                return None;
            }
            smallest = smallest.min(c);
            if phi >= total {
                return Some(smallest);
            }
            let room = (c - self.margin).min(b + self.bounds_tolerance);
            phi = (phi + room / rate).min(total);
        }
        None
    }

    /// Whether the footprint driven through `motions` from `from` surely hits an obstacle or
    /// leaves the map: some pose at most `spacing` m apart along the motions (visited coarse to
    /// fine, so a long blocked candidate is usually caught after a few) overlaps an obstacle by
    /// an exact parry test, or sticks out of the bounds. `false` says nothing.
    ///
    /// Why: a candidate that cuts through a wall otherwise costs a whole conservative sweep up
    /// to the contact, hundreds of exact distance queries as the steps shrink near the wall.
    /// Any overlap at a pose of the motion makes [`Sweeper::motions_are_free`] fail too (it
    /// proves every pose clear), so checking this first never changes an answer.
    pub fn surely_blocked(&self, from: Pose2, motions: &[Motion], spacing: Real) -> bool {
        let total: Real = motions.iter().map(|m| m.driven().max(self.circumradius * spin_of(m).abs())).sum();
        let n = ((total / spacing).ceil() as usize).clamp(1, 4096);
        // Poses at the middles of n equal parts, in bisection order: the middle part first,
        // then the middles of each half, and so on.
        let at = |k: usize| -> Pose2 {
            let mut s = (k as Real + 0.5) / n as Real * total;
            let mut pose = from;
            for m in motions {
                let extent = m.driven().max(self.circumradius * spin_of(m).abs());
                if s <= extent && extent > 0.0 {
                    return m.advance(pose, s / extent);
                }
                s -= extent;
                pose = m.end(pose);
            }
            pose
        };
        // Bit-reversed indices over the next power of two visit the parts coarse to fine.
        let bits = n.next_power_of_two().trailing_zeros();
        (0..n.next_power_of_two())
            .map(|k| if bits == 0 { 0 } else { k.reverse_bits() >> (usize::BITS - bits) })
            .filter(|&k| k < n)
            .any(|k| self.pose_surely_blocked(at(k)))
    }

    /// Whether the footprint at `pose` surely overlaps an obstacle or leaves the map (exact
    /// tests, skipped where the clearance field already proves the pose clear).
    fn pose_surely_blocked(&self, pose: Pose2) -> bool {
        if self.bounds_margin(pose) < -self.bounds_tolerance {
            return true;
        }
        if self.field_bound(pose, 0.0) > 0.0 {
            return false;
        }
        let p = Pose::new(Vector::new(pose.x, pose.y), pose.theta);
        self.world.intersects(self.footprint, &p)
    }

    /// Whether every motion of `motions`, driven one after another from `from`, keeps the
    /// footprint clear and inside the bounds.
    pub fn motions_are_free(&self, from: Pose2, motions: &[Motion]) -> bool {
        let mut at = from;
        motions.iter().all(|m| {
            let ok = self.motion_is_free(at, m).is_some();
            at = m.end(at);
            ok
        })
    }

    /// Whether `motion` from `from` keeps the footprint clear and inside the bounds. A reverse
    /// piece sweeps the same poses as the forward piece driven back from its end.
    pub fn motion_is_free(&self, from: Pose2, motion: &Motion) -> Option<Real> {
        match *motion {
            Motion::Drive { arc, gear: Gear::Forward } => self.arc_is_free(from, &arc),
            Motion::Drive { arc, gear: Gear::Reverse } => self.arc_is_free(motion.end(from), &arc),
            Motion::Spin { angle } => self.spin_is_free(from, angle),
        }
    }
}

/// The angle a spin turns, rad (0 for a driven piece).
fn spin_of(m: &Motion) -> Real {
    match m {
        Motion::Spin { angle } => *angle,
        Motion::Drive { .. } => 0.0,
    }
}
