//! The swept footprint of an arc, checked conservatively against the parry world.
//!
//! Driving `ds` m along an arc of curvature κ moves every footprint point by at most
//! `(1 + R |κ|) ds`, where R is the footprint's circumradius about `base_link` (translation plus
//! rotation). So if the footprint has clearance `c` at arc length `s`, nothing can touch before
//! `s + c / (1 + R|κ|)`: conservative advancement never skips a contact, however thin the
//! obstacle. The same bound holds for the distance to the map's edge, which lets a point robot
//! start exactly on the boundary (the steps then grow geometrically away from it).

use super::arc::{Arc, Pose2};
use crate::geometry::{Pose, Real, Vector};
use crate::robot::Footprint;
use crate::world::World;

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
        }
    }

    /// Clearance of the footprint at `pose` to obstacles (capped at the search radius) and its
    /// signed margin to the map's edge, m.
    pub fn clearance(&self, pose: Pose2) -> (Real, Real) {
        let p = Pose::new(Vector::new(pose.x, pose.y), pose.theta);
        let c = self.world.clearance(self.footprint, &p, self.search_radius).distance;
        let aabb = World::footprint_aabb(self.footprint, &p);
        (c, self.world.bounds().inner_margin(&aabb))
    }

    /// Whether the footprint at `pose` is clear of obstacles and inside the bounds.
    pub fn pose_is_free(&self, pose: Pose2) -> bool {
        let (c, b) = self.clearance(pose);
        c > self.margin && b >= -self.bounds_tolerance
    }

    /// Whether the footprint swept along `arc` from `from` stays clear and inside the bounds,
    /// with the smallest obstacle clearance seen (m) when it does.
    pub fn arc_is_free(&self, from: Pose2, arc: &Arc) -> Option<Real> {
        let rate = 1.0 + self.circumradius * arc.kappa.abs();
        let mut s = 0.0;
        let mut smallest = Real::INFINITY;
        for _ in 0..self.max_steps {
            let (c, b) = self.clearance(arc.advance(from, s));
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
}
