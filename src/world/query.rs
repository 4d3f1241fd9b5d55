//! The world's queries: how far a body is from the obstacles, whether and how deep it overlaps.
//!
//! Every query has the same two phases:
//!
//! - **Broad phase** ([`World::for_each_candidate`]): the BVH yields the parts whose boxes meet
//!   the body's box (grown by the search radius or the margin). Only those are looked at.
//! - **Narrow phase**: an exact parry query against each candidate. A point body uses point
//!   queries (a ball's distance in closed form, `distance_to_point`, `project_point`); other
//!   bodies use `query::distance`, `query::contact` and `query::intersection_test` per part.
//!
//! Distances are unsigned and capped: [`World::clearance`] reports at most its search radius
//! (meaning "at least that far") and 0 for touching or overlapping; [`World::penetration`]
//! reports how deep an overlap goes. The continuous certification needs the first, the
//! objective's collision term the second.
//!
//! # Which query for which question
//!
//! | question | query | asked by |
//! |----------|-------|----------|
//! | how far is the nearest obstacle, at least? | [`World::clearance`] | the certifier's sweep, the route search's distance field |
//! | does the body overlap anything? | [`World::intersects`] | start and goal checks |
//! | how deep is the worst overlap, and into what? | [`World::penetration`] | violation reports |
//! | which parts are within a margin, how deep? | [`World::for_each_penetration`] | the objective's collision term |
//! | which parts does a chord come near? | [`World::for_each_segment_penetration`] | the point robot's swept term |
//! | where could the body reach a wall? | [`World::footprint_aabb`] | the bounds proofs |
//!
//! # Frames and units
//!
//! A body's parts are given in its own frame (a robot's `base_link`); at `pose` a part at
//! `local` sits at `pose * local` in the world. Every distance and depth is in metres. A point
//! body skips the composition: its distance to a ball is |p − c| − r in closed form, to other
//! parts parry's `distance_to_point` with a solid shape (0 inside), and the sign of a
//! penetration comes from `project_point`, which says whether the point is inside.

use super::{Clearance, Part, World};
use crate::geometry::body::Body;
use crate::geometry::{Point, Pose, Real};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{BvhNode, TraversalAction};
use parry2d_f64::query;
use parry2d_f64::shape::Segment;

impl World {
    /// Calls `f` with every part whose AABB meets `aabb`: the broad phase of every query.
    ///
    /// The parts come in BVH order, which is fixed by the map, so anything folded over them is
    /// deterministic. A part may be reported although the shapes themselves are apart: the
    /// narrow phase decides.
    #[inline]
    pub fn for_each_candidate(&self, aabb: &Aabb, mut f: impl FnMut(&Part)) {
        // A closure traversal rather than `intersect_aabb`: its iterator carries a 32-entry
        // stack that is copied on every query, which showed up in profiles of the hot loop.
        let query = BvhNode::leaf(*aabb, 0);
        self.bvh.traverse(|node| {
            if !node.intersects(&query) {
                return TraversalAction::Prune;
            }
            if let Some(leaf) = node.leaf_data() {
                f(&self.parts[leaf as usize]);
            }
            TraversalAction::Continue
        });
    }

    /// Whether `body` at `pose` overlaps any obstacle (touching counts).
    ///
    /// A query parry cannot answer (a degenerate pair) counts as an overlap, and so does a pose
    /// that is not finite: a yes/no answer must never say "clear" without having looked.
    pub fn intersects(&self, body: &(impl Body + ?Sized), pose: &Pose) -> bool {
        if !pose.is_finite() {
            return true;
        }
        if body.is_point() {
            let p = pose.translation;
            let mut hit = false;
            self.for_each_candidate(&Aabb::new(p, p), |part| {
                hit |= part.shape.contains_point(&part.pose, p);
            });
            return hit;
        }
        body.parts().iter().any(|(local, shape)| {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose);
            let mut hit = false;
            self.for_each_candidate(&aabb, |part| {
                if !hit {
                    hit = query::intersection_test(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref())
                        .map(|r| r.intersecting)
                        .unwrap_or(true);
                }
            });
            hit
        })
    }

    /// Separation between `body` at `pose` and the nearest obstacle, m, and which obstacle.
    ///
    /// Only obstacles within `search_radius` m are looked at, so a result equal to
    /// `search_radius` means "at least that far" (and names no obstacle). A larger radius costs
    /// more candidates per query; the certifier's default of 2 m is plenty for its steps.
    ///
    /// - 0 means touching or overlapping (use [`World::penetration`] for how deep);
    /// - a query parry cannot answer counts as 0, the conservative answer;
    /// - a pose that is not finite gives NaN, because no distance is known: an AABB with NaN
    ///   corners meets no part, and "at least `search_radius`" would be a claim never checked.
    pub fn clearance(&self, body: &(impl Body + ?Sized), pose: &Pose, search_radius: Real) -> Clearance {
        if !pose.is_finite() {
            return Clearance { distance: Real::NAN, obstacle: None };
        }
        let mut best = Clearance { distance: search_radius, obstacle: None };
        if body.is_point() {
            let p = pose.translation;
            let aabb = Aabb::new(p, p).loosened(search_radius);
            self.for_each_candidate(&aabb, |part| {
                let d = match part.ball_radius {
                    Some(r) => ((p - part.pose.translation).length() - r).max(0.0),
                    None => part.shape.distance_to_point(&part.pose, p, true),
                };
                if d < best.distance {
                    best = Clearance { distance: d, obstacle: Some(part.obstacle) };
                }
            });
            return best;
        }
        for (local, shape) in body.parts() {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose).loosened(search_radius);
            self.for_each_candidate(&aabb, |part| {
                let d = query::distance(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref())
                    .map(|r| r.distance)
                    .unwrap_or(0.0);
                if d < best.distance {
                    best = Clearance { distance: d, obstacle: Some(part.obstacle) };
                }
            });
        }
        best
    }

    /// The deepest penetration of `body` at `pose` into any obstacle, m (0 when clear), and
    /// that obstacle: how far the body would have to move to get out of the worst part.
    pub fn penetration(&self, body: &(impl Body + ?Sized), pose: &Pose) -> (Real, Option<usize>) {
        let mut best = (0.0, None);
        self.for_each_penetration(body, pose, 0.0, |part, depth| {
            if depth > best.0 {
                best = (depth, Some(part.obstacle));
            }
        });
        best
    }

    /// Calls `f(part, depth)` for every part that `body` at `pose`, inflated by `margin` m,
    /// overlaps: `depth` is how far (m) the inflated body reaches into the part, i.e.
    /// `margin - signed_distance`. With `margin = 0` this is the penetration depth.
    ///
    /// The objective's collision term sums a penalty over these callbacks, and a positive
    /// margin makes it push the path away before it touches (the planner raises the margin
    /// when a certified path still hits). Parts beyond the margin cost nothing.
    #[inline]
    pub fn for_each_penetration(
        &self,
        body: &(impl Body + ?Sized),
        pose: &Pose,
        margin: Real,
        mut f: impl FnMut(&Part, Real),
    ) {
        if body.is_point() {
            let p = pose.translation;
            let aabb = Aabb::new(p, p).loosened(margin);
            self.for_each_candidate(&aabb, |part| {
                let signed = match part.ball_radius {
                    Some(r) => (p - part.pose.translation).length() - r,
                    None => {
                        let proj = part.shape.project_point(&part.pose, p, false);
                        let d = (proj.point - p).length();
                        if proj.is_inside {
                            -d
                        } else {
                            d
                        }
                    }
                };
                if signed < margin {
                    f(part, margin - signed);
                }
            });
            return;
        }
        for (local, shape) in body.parts() {
            let world_pose = *pose * *local;
            let aabb = shape.compute_aabb(&world_pose).loosened(margin);
            self.for_each_candidate(&aabb, |part| {
                if let Ok(Some(c)) =
                    query::contact(&world_pose, shape.as_ref(), &part.pose, part.shape.as_ref(), margin)
                {
                    if c.dist < margin {
                        f(part, margin - c.dist);
                    }
                }
            });
        }
    }

    /// Calls `f(part, depth)` for every part that the segment `a`–`b`, inflated by `margin` m,
    /// overlaps: `depth = margin − signed distance`.
    ///
    /// This is a point robot's swept collision term: the chord between two samples, inflated
    /// by its sagitta, covers the curve between them, so a thin obstacle between samples is
    /// still penalised.
    #[inline]
    pub fn for_each_segment_penetration(&self, a: Point, b: Point, margin: Real, mut f: impl FnMut(&Part, Real)) {
        let aabb = Aabb::new(a.min(b), a.max(b)).loosened(margin);
        let segment = Segment::new(a, b);
        self.for_each_candidate(&aabb, |part| {
            let signed = match part.ball_radius {
                Some(r) => {
                    let c = part.pose.translation;
                    let ab = b - a;
                    let len2 = ab.length_squared();
                    let t = if len2 > 0.0 { ((c - a).dot(ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
                    (a + ab * t - c).length() - r
                }
                None => match query::contact(&Pose::IDENTITY, &segment, &part.pose, part.shape.as_ref(), margin) {
                    Ok(Some(c)) => c.dist,
                    _ => return,
                },
            };
            if signed < margin {
                f(part, margin - signed);
            }
        });
    }

    /// World AABB of `body` (a robot's footprint) at `pose`: a degenerate box at the pose for
    /// a point. The bounds proofs compare it with the map bounds.
    pub fn footprint_aabb(body: &(impl Body + ?Sized), pose: &Pose) -> Aabb {
        body.parts()
            .iter()
            .map(|(local, shape)| shape.compute_aabb(&(*pose * *local)))
            .reduce(|a, b| a.merged(&b))
            .unwrap_or_else(|| Aabb::new(pose.translation, pose.translation))
    }
}

#[cfg(test)]
mod tests {
    //! The queries against known geometry: exact distances and depths of a rectangle body.

    use super::super::tests::world;
    use super::super::ObstacleShape;
    use crate::geometry::{Pose, Vector};
    use parry2d_f64::shape::{Cuboid, SharedShape};

    /// A 1 m x 0.5 m rectangle body next to a unit circle: its clearance follows its edge as it
    /// turns, and the penetration depth is the overlap along x.
    #[test]
    fn clearance_and_penetration_of_a_rectangle_footprint() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        let rectangle = [(Pose::IDENTITY, SharedShape::new(Cuboid::new(Vector::new(0.5, 0.25))))];
        let fp = &rectangle[..];
        // Rectangle centred at x = 2: its near edge is at 1.5, 0.5 m from the circle.
        let c = w.clearance(&fp, &Pose::new(Vector::new(2.0, 0.0), 0.0), 5.0);
        assert!((c.distance - 0.5).abs() < 1e-9, "{c:?}");
        assert_eq!(c.obstacle, Some(0));
        // Turned by 90°, the near edge is at 2 - 0.25 = 1.75.
        let c = w.clearance(&fp, &Pose::new(Vector::new(2.0, 0.0), std::f64::consts::FRAC_PI_2), 5.0);
        assert!((c.distance - 0.75).abs() < 1e-9, "{c:?}");
        // Centred at x = 1.2: the edge at 0.7 is 0.3 deep.
        let (depth, which) = w.penetration(&fp, &Pose::new(Vector::new(1.2, 0.0), 0.0));
        assert!((depth - 0.3).abs() < 1e-9, "{depth}");
        assert_eq!(which, Some(0));
    }

    /// A pose that is not finite is no answer: the clearance is NaN (not the search radius, as
    /// an empty broad phase would say), and the overlap test says "overlaps".
    #[test]
    fn a_pose_that_is_not_finite_is_never_called_clear() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        let point: &[(Pose, SharedShape)] = &[];
        for pose in [Pose::new(Vector::new(f64::NAN, 3.0), 0.0), Pose::new(Vector::new(3.0, 3.0), f64::NAN)] {
            let c = w.clearance(point, &pose, 2.0);
            assert!(c.distance.is_nan() && c.obstacle.is_none(), "{c:?}");
            assert!(w.intersects(point, &pose));
        }
        assert_eq!(w.clearance(point, &Pose::new(Vector::new(3.0, 0.0), 0.0), 2.0).distance, 2.0);
    }
}
