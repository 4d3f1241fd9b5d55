//! The final selection: which of a plan's candidates becomes the [`Plan`].
//!
//! Every run of a procedure hands in one or more candidates; each is certified on the
//! continuous curve with the real footprint, and the rule of [`select`] picks one. The rule is
//! the paper's (paper-spec §9.4: among the feasible results keep the shorter), extended to the
//! case it leaves open, a plan with no feasible candidate, so that the returned attempt is the
//! one closest to usable. The reproduction (`slimepath reproduce`) composes the paper's Table 5 with the same
//! function, so the reproduction and the `paper` / `paper-baseline` methods cannot drift apart.

use super::runs::{Context, RunResult};
use super::Plan;
use crate::certify::{certify, Certificate};
use crate::cost::{Objective, ObjectiveConfig, Scratch};
use crate::geometry::curve::PathCurve;
use crate::geometry::{Point, Real};
use crate::optimizer::Individual;
use crate::robot::Robot;
use std::time::Instant;

/// How a candidate stands in the final selection: what its certificate proved, and its length.
///
/// ```
/// use slimepath::planner::{select, Standing};
///
/// let colliding = Standing::new(false, true, true, 30.0); // short, but through an obstacle
/// let too_sharp = Standing::new(true, true, false, 33.0); // clear, but breaks κ_max
/// let feasible = Standing::new(true, true, true, 34.0);
/// assert_eq!(select([colliding, too_sharp, feasible]), Some(2)); // feasible first
/// let both_bad = Standing::new(false, true, false, 29.0);
/// assert_eq!(select([both_bad, too_sharp, colliding]), Some(2)); // then fewest violations, then shortest
/// assert_eq!(select([feasible, feasible]), Some(0)); // the earlier of equals
/// assert_eq!(select([]), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Standing {
    /// How many of the three certified properties (collision-free, inside the bounds, within
    /// the curvature limit) it fails: 0 for a feasible candidate.
    pub violations: usize,
    /// Certified arc length, m.
    pub length: Real,
}

impl Standing {
    /// The standing of a candidate with these certified properties and length (m).
    pub fn new(collision_free: bool, in_bounds: bool, curvature_ok: bool, length: Real) -> Self {
        let violations = [collision_free, in_bounds, curvature_ok].iter().filter(|ok| !**ok).count();
        Standing { violations, length }
    }

    /// The standing a certificate gives. The curvature property holds when both the curvature
    /// and (for a robot with one) the sharpness limit are proven: one count, as both are limits
    /// of the steering.
    pub fn of(certificate: &Certificate) -> Self {
        Standing::new(
            certificate.collision_free(),
            certificate.in_bounds(),
            certificate.curvature_ok() && certificate.sharpness_ok(),
            certificate.length,
        )
    }

    /// Certified feasible: no property fails.
    pub fn feasible(&self) -> bool {
        self.violations == 0
    }

    /// Whether `self` is strictly preferred to `other`: fewer violations (so a feasible
    /// candidate beats every infeasible one), then a shorter length. A NaN length is neither
    /// shorter nor longer than any other, so between equals in violations the earlier stays.
    pub fn beats(&self, other: &Standing) -> bool {
        self.violations < other.violations || (self.violations == other.violations && self.length < other.length)
    }
}

/// The final selection rule: the index of the candidate that beats every other, the earliest
/// of equals; `None` without candidates.
///
/// Certified-feasible first, then the fewest violated properties, then the shortest. Among
/// feasible candidates this is the paper's rule (paper-spec §9.4). With none feasible the
/// paper says nothing; "fewest violations, then shortest" returns the best *attempt*: a path
/// that only breaks the curvature limit a little is more use than a shorter one that cuts
/// through an obstacle, and the shortest candidate is typically the one that cuts corners.
pub fn select(standings: impl IntoIterator<Item = Standing>) -> Option<usize> {
    let mut best: Option<(usize, Standing)> = None;
    for (i, s) in standings.into_iter().enumerate() {
        if best.as_ref().is_none_or(|(_, b)| s.beats(b)) {
            best = Some((i, s));
        }
    }
    best.map(|(i, _)| i)
}

/// A certified candidate: the individual, the settings that rebuild its curve, the curve and
/// its certificate.
struct Certified {
    /// The candidate's nodes and fitness.
    individual: Individual,
    /// The objective settings it was optimised under (knots and slopes rebuild its curve).
    config: ObjectiveConfig,
    /// Its curve.
    curve: PathCurve,
    /// The curve's certificate, with the real robot.
    certificate: Certificate,
}

/// Every candidate of every run, in run order, certified with the real `robot` (the runs may
/// have planned with its convex cover). Candidates whose nodes make no curve are left out.
fn certified_candidates(ctx: &Context<'_, '_>, robot: &Robot, runs: &[RunResult]) -> Vec<Certified> {
    let mut out = Vec::new();
    for (individual, config) in runs.iter().flat_map(|r| &r.candidates) {
        let objective = Objective { config: *config, ..ctx.objective(config.interpolation) };
        let Some(curve) = objective.curve(&individual.x, &mut Scratch::default()).cloned() else { continue };
        let certificate = certify(&curve, ctx.world, robot, &ctx.config.certify);
        out.push(Certified { individual: individual.clone(), config: *config, curve, certificate });
    }
    out
}

/// Final selection ([`select`]) among the runs' candidates, and the [`Plan`] of the chosen one.
pub(super) fn finish(
    ctx: &Context<'_, '_>,
    robot: &Robot,
    method: String,
    runs: Vec<RunResult>,
    started: Instant,
) -> Plan {
    let mut candidates = certified_candidates(ctx, robot, &runs);
    let i = select(candidates.iter().map(|c| Standing::of(&c.certificate))).expect("every run yields a candidate");
    let Certified { individual: chosen, config, curve, .. } = candidates.swap_remove(i);
    // Once more with the clearance bound refined, for the report (the verdict is the same: the
    // refinement only adds clearance queries between proven-clear steps).
    let certificate = certify(&curve, ctx.world, robot, &ctx.config.certify.reporting());
    let objective = Objective { config, ..ctx.objective(config.interpolation) };
    let breakdown = objective.evaluate(&chosen.x, &mut Scratch::default());
    Plan {
        method,
        seed: ctx.config.seed,
        nodes: chosen.x.chunks_exact(2).map(|c| Point::new(c[0], c[1])).collect(),
        endpoints: ctx.endpoints,
        curve,
        certificate,
        breakdown,
        iterations: runs.iter().map(|r| r.summary.iterations).sum(),
        evaluations: runs.iter().map(|r| r.summary.evaluations).sum(),
        history: runs.iter().map(|r| (r.summary.name.clone(), r.history.clone())).collect(),
        runs: runs.into_iter().map(|r| r.summary).collect(),
        planning_time: started.elapsed(),
        curvature_limit: ctx.robot.max_curvature,
        knots: config.knots,
        interpolation: config.interpolation,
        route_search: ctx.route_search.clone(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_is_feasible_then_fewest_violations_then_shortest_then_earliest() {
        let s = Standing::new;
        // Each violated property counts once, whichever it is.
        assert_eq!(s(false, false, false, 1.0).violations, 3);
        assert_eq!(s(true, false, true, 1.0).violations, 1);
        assert!(s(true, true, true, 40.0).feasible() && !s(true, true, false, 20.0).feasible());
        // A feasible candidate beats any infeasible one, however short.
        assert_eq!(select([s(false, true, true, 10.0), s(true, true, true, 40.0)]), Some(1));
        // Among infeasible ones, fewer violations first: clear but too sharp beats short but colliding
        // and sharp.
        assert_eq!(select([s(false, true, false, 10.0), s(true, true, false, 40.0)]), Some(1));
        // Same violations: the shorter; equal: the earlier.
        assert_eq!(select([s(true, false, true, 12.0), s(false, true, true, 11.0)]), Some(1));
        assert_eq!(select([s(true, true, true, 12.0), s(true, true, true, 12.0)]), Some(0));
        // A NaN length compares false both ways: among equals in violations, whichever came
        // first stays; violations still decide.
        assert_eq!(select([s(true, true, true, 12.0), s(true, true, true, Real::NAN)]), Some(0));
        assert_eq!(select([s(true, true, true, Real::NAN), s(true, true, true, 1.0)]), Some(0));
        assert_eq!(select([s(true, true, false, Real::NAN), s(true, true, true, 1.0)]), Some(1));
        assert_eq!(select(std::iter::empty()), None);
    }
}
