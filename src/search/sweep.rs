//! The swept footprint of an arc, checked conservatively against the parry world.
//!
//! Driving `ds` m along an arc of curvature κ moves every footprint point by at most
//! `(1 + R |κ|) ds`, where R is the footprint's circumradius about `base_link` (translation plus
//! rotation). So if the footprint has clearance `c` at arc length `s`, nothing can touch before
//! `s + c / (1 + R|κ|)`: conservative advancement never skips a contact, however thin the
//! obstacle. The same bound holds for the distance to the map's edge, which lets a point robot
//! start exactly on the boundary (the steps then grow geometrically away from it).

use super::arc::{Arc, Gear, Motion, Pose2};
use super::grid::LazyClearanceField;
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
    cover: Option<&'a CoverTree>,
    field: Option<&'a LazyClearanceField<'a>>,
    /// Whether an exact parry query decides where the field's bound cannot (else such a pose
    /// counts as blocked).
    pub exact: std::cell::Cell<bool>,
}

/// How much slack a disc of the cover may leave before it is split: a disc whose bound is at
/// least `COVER_SPLIT` times its radius is kept whole. Refining it could raise the bound by at
/// most about its radius, so the advancement's steps stay within `1 + 1/COVER_SPLIT` of the
/// finest cover's while most poses cost a few lookups instead of one per leaf.
const COVER_SPLIT: Real = 2.0;

/// One disc of a [`CoverTree`]: centre in `base_link` (m), radius (m), and the index just past
/// its subtree (its next sibling), so the tree is walked as a flat array without a stack.
#[derive(Debug, Clone, Copy)]
struct CoverNode {
    centre: [Real; 2],
    radius: Real,
    end: u32,
}

/// Discs covering the footprint, coarse to fine: a k-d tree over its bounding box in
/// `base_link`, each rectangle halved along its longer side down to leaves of side at most
/// `side` m, each node the disc through its rectangle's corners, kept where that disc meets the
/// footprint. Every footprint point lies in a kept leaf, and in each kept ancestor of it.
///
/// Why a tree: the flat cover of leaves (60 discs for the forklift) cost one field lookup per
/// disc for every pose the sweeps visit, two thirds of the search's time. A lower bound on the
/// clearance needs only *some* covering set of discs, so the walk stops at the coarsest disc
/// whose bound answers the caller, and splits only the discs near obstacles.
#[derive(Debug, Clone)]
pub(crate) struct CoverTree {
    nodes: Vec<CoverNode>,
}

impl CoverTree {
    /// The tree for `footprint` with leaves of side at most `side` m (a centred disc is its
    /// own one-node cover; at most 64 leaves along a side, a bound on the lookups per pose).
    pub fn new(footprint: &Footprint, side: Real) -> CoverTree {
        use parry2d_f64::bounding_volume::BoundingVolume;
        if let Some(r) = footprint.centered_disc_radius() {
            return CoverTree { nodes: vec![CoverNode { centre: [0.0, 0.0], radius: r, end: 1 }] };
        }
        let Some(aabb) =
            footprint.parts().iter().map(|(pose, shape)| shape.compute_aabb(pose)).reduce(|a, b| a.merged(&b))
        else {
            return CoverTree { nodes: vec![CoverNode { centre: [0.0, 0.0], radius: 0.0, end: 1 }] };
        };
        let (w, h) = (aabb.maxs.x - aabb.mins.x, aabb.maxs.y - aabb.mins.y);
        let side = side.max(w / 64.0).max(h / 64.0).max(1e-6);
        let mut tree = CoverTree { nodes: Vec::new() };
        // The depth is at most about 2·log2(64): bounded, whatever the footprint.
        tree.push(footprint, [aabb.mins.x, aabb.mins.y], [aabb.maxs.x, aabb.maxs.y], side);
        if tree.nodes.is_empty() {
            tree.nodes.push(CoverNode { centre: [0.0, 0.0], radius: 0.0, end: 1 });
        }
        tree
    }

    /// Adds the subtree of the rectangle `lo`–`hi` (pre-order), unless its disc misses the
    /// footprint.
    fn push(&mut self, footprint: &Footprint, lo: [Real; 2], hi: [Real; 2], side: Real) {
        let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
        let c = Vector::new(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]));
        let radius = 0.5 * w.hypot(h);
        if !footprint.parts().iter().any(|(pose, shape)| shape.distance_to_point(pose, c, true) <= radius) {
            return;
        }
        let at = self.nodes.len();
        self.nodes.push(CoverNode { centre: [c.x, c.y], radius, end: 0 });
        if w.max(h) > side {
            if w >= h {
                self.push(footprint, lo, [c.x, hi[1]], side);
                self.push(footprint, [c.x, lo[1]], hi, side);
            } else {
                self.push(footprint, lo, [hi[0], c.y], side);
                self.push(footprint, [lo[0], c.y], hi, side);
            }
        }
        self.nodes[at].end = self.nodes.len() as u32;
    }

    /// The root disc's radius, m: the most any pose's bound falls below the field's values.
    pub fn root_radius(&self) -> Real {
        self.nodes[0].radius
    }

    #[cfg(test)]
    fn leaves(&self) -> impl Iterator<Item = &CoverNode> + '_ {
        self.nodes.iter().enumerate().filter(|(i, n)| n.end as usize == i + 1).map(|(_, n)| n)
    }

    /// The leaves as (centre, radius) discs: the finest cover.
    #[cfg(test)]
    fn leaf_discs(&self) -> Vec<([Real; 2], Real)> {
        self.leaves().map(|n| (n.centre, n.radius)).collect()
    }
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
            cover: None,
            field: None,
            exact: std::cell::Cell::new(true),
        }
    }

    /// Uses `field` and the discs of `cover` for cheap lower bounds before any exact query.
    pub fn with_field(mut self, field: &'a LazyClearanceField<'a>, cover: &'a CoverTree) -> Self {
        self.field = Some(field);
        self.cover = Some(cover);
        self
    }

    /// A lower bound on the obstacle clearance at `pose` from the field and the cover's discs
    /// (−∞ without a field).
    ///
    /// Walks the cover coarse to fine and keeps a disc whole when its bound is above `floor`
    /// and either reaches `enough` (the caller needs no more) or is at least [`COVER_SPLIT`]
    /// times its radius; otherwise it looks at the disc's children. Stops at the first leaf
    /// whose bound is at most `floor` m and returns that bound: the callers only compare the
    /// result with `floor`, so below it any such value answers as the minimum would.
    fn field_bound(&self, pose: Pose2, floor: Real, enough: Real) -> Real {
        let (Some(field), Some(cover)) = (self.field, self.cover) else { return Real::NEG_INFINITY };
        let (s, c) = pose.theta.sin_cos();
        let nodes = &cover.nodes;
        let mut least = Real::INFINITY;
        let mut i = 0;
        while i < nodes.len() {
            let CoverNode { centre: [x, y], radius, end } = nodes[i];
            let b = field.lower_bound(Vector::new(pose.x + c * x - s * y, pose.y + s * x + c * y)) - radius;
            let leaf = end as usize == i + 1;
            if leaf || (b > floor && (b >= enough || b >= COVER_SPLIT * radius)) {
                if b <= floor {
                    return b;
                }
                least = least.min(b);
                i = end as usize;
            } else {
                i += 1;
            }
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
            // A bound that covers the rest of the arc ends it in one step.
            let enough = (arc.length - s) * rate + self.margin + FIELD_SLACK;
            let quick = self.field_bound(pose, self.margin + FIELD_SLACK, enough);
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
            let enough = (total - phi) * rate + self.margin + FIELD_SLACK;
            let quick = self.field_bound(pose, self.margin + FIELD_SLACK, enough);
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

    /// Whether the footprint where `motion` from `from` ends surely overlaps an obstacle or
    /// leaves the map (see [`Sweeper::surely_blocked`]: `false` says nothing).
    pub fn end_surely_blocked(&self, from: Pose2, motion: &Motion) -> bool {
        self.pose_surely_blocked(motion.end(from))
    }

    /// Whether the footprint at `pose` surely overlaps an obstacle or leaves the map (exact
    /// tests, skipped where the clearance field already proves the pose clear).
    fn pose_surely_blocked(&self, pose: Pose2) -> bool {
        if self.bounds_margin(pose) < -self.bounds_tolerance {
            return true;
        }
        if self.field_bound(pose, 0.0, 0.0) > 0.0 {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::FootprintShape;
    use crate::world::{Bounds, ObstacleShape};
    use rand::{RngExt, SeedableRng};

    fn forklift() -> Footprint {
        Footprint::from_pieces(vec![FootprintShape::Rectangle { center: [0.4, 0.0], size: [1.4, 0.8], yaw: 0.0 }])
            .unwrap()
    }

    /// Every footprint point lies in some leaf disc, and each node's disc contains the
    /// rectangle it stands for (so every ancestor of a leaf covers its points too).
    #[test]
    fn the_cover_trees_leaves_cover_the_footprint() {
        let fp = forklift();
        let tree = CoverTree::new(&fp, 0.15);
        let leaves = tree.leaf_discs();
        assert!(tree.nodes.len() > leaves.len(), "a tree, not a flat list");
        assert!(leaves.iter().all(|&(_, r)| r <= 0.15 / std::f64::consts::SQRT_2 + 1e-12));
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        for _ in 0..20_000 {
            let p = [rng.random_range(-0.3..1.1), rng.random_range(-0.4..0.4)];
            let inside = leaves.iter().any(|&(c, r)| (p[0] - c[0]).hypot(p[1] - c[1]) <= r + 1e-12);
            assert!(inside, "{p:?} is in no leaf");
        }
        // Pre-order: each subtree ends within its parent's.
        for (i, n) in tree.nodes.iter().enumerate() {
            assert!(n.end as usize > i && n.end as usize <= tree.nodes.len());
        }
    }

    /// Where the walk's bound clears the floor, it is below the exact clearance, whatever
    /// `enough` stops it at (at or below the floor it only says "not proven", its contract).
    #[test]
    fn the_field_bound_is_below_the_exact_clearance() {
        let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(12.0, 8.0) };
        let obstacles = vec![
            ObstacleShape::Rectangle { center: [6.0, 4.0], size: [2.0, 1.0], angle: 0.4 },
            ObstacleShape::Circle { center: [3.0, 6.0], radius: 0.7 },
        ];
        let world = World::new(bounds, obstacles).unwrap();
        let fp = forklift();
        let tree = CoverTree::new(&fp, 0.15);
        let field = LazyClearanceField::new(&world, 0.075, tree.root_radius() + 2.0);
        let sweeper = Sweeper::new(&world, &fp, 1e-6, 3.0).with_field(&field, &tree);
        let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
        let mut decided = 0;
        for _ in 0..3_000 {
            let pose = Pose2::new(rng.random_range(1.5..10.5), rng.random_range(1.5..6.5), rng.random_range(-3.2..3.2));
            let exact = sweeper.clearance(pose).0;
            for enough in [0.0, 0.3, 10.0] {
                let bound = sweeper.field_bound(pose, 0.005, enough);
                assert!(bound <= 0.005 || bound <= exact + 1e-12, "bound {bound} above clearance {exact} at {pose:?}");
                decided += usize::from(bound > 0.005);
            }
        }
        assert!(decided > 3_000, "the field decides most poses: {decided}");
    }
}
