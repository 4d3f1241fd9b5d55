//! Does the robot fit where it starts and ends? Checked before any optimizer runs, because no
//! path can be feasible otherwise, and the user should hear which end is wrong, by how much
//! and against what, rather than get an infeasible plan to puzzle over.

use crate::certify::CertifyConfig;
use crate::cost::Endpoints;
use crate::error::Endpoint;
use crate::geometry::{Point, Pose, Real};
use crate::robot::Robot;
use crate::world::World;
use crate::{Error, Result};

/// Headings tried at an end whose heading is free: every 5°.
const FREE_HEADINGS: usize = 72;

/// How far outside the bounds (m) still counts as inside: rounding, not a real overhang.
const BOUNDS_TOLERANCE: Real = 1e-9;

/// Checks that the robot fits at the start and goal (exit code 4 in the CLI).
///
/// With a free heading, any heading that fits will do (72 are tried); a fixed heading is used as
/// given.
///
/// ```
/// use slimepath::error::Endpoint;
/// use slimepath::io::{map::load_map, urdf::load_robot};
/// use slimepath::planner::{check_endpoints, endpoints_of};
/// use slimepath::Error;
/// use std::path::Path;
///
/// let root = Path::new(env!("CARGO_MANIFEST_DIR"));
/// let map = load_map(&root.join("maps/paper-scenario-1.ron"))?;
/// let robot = load_robot(&root.join("robots/point.urdf"))?;
/// let mut endpoints = endpoints_of(&map);
/// check_endpoints(&map.world, &robot, &endpoints)?;
/// // Move the goal into the unit circle at (7.7, -2.1).
/// endpoints.goal = slimepath::geometry::Point::new(7.7, -2.0);
/// let err = check_endpoints(&map.world, &robot, &endpoints).unwrap_err();
/// assert!(matches!(err, Error::Endpoint { which: Endpoint::Goal, .. }), "{err}");
/// # Ok::<(), slimepath::Error>(())
/// ```
///
/// # Errors
/// [`Error::Endpoint`] saying which end, by how much, and against which obstacle.
pub fn check_endpoints(world: &World, robot: &Robot, endpoints: &Endpoints) -> Result<()> {
    let gap = (endpoints.goal - endpoints.start).length();
    if gap < 1e-6 {
        // A curve from a point to itself is a loop or a cusp, not a plan.
        return Err(Error::Endpoint {
            which: Endpoint::Goal,
            x: endpoints.goal.x,
            y: endpoints.goal.y,
            message: format!("the goal coincides with the start ({gap:.1e} m apart): nothing to plan"),
        });
    }
    let ends = [
        (Endpoint::Start, endpoints.start, endpoints.headings.start),
        (Endpoint::Goal, endpoints.goal, endpoints.headings.goal),
    ];
    for (which, p, fixed) in ends {
        if let Some(message) = misfit(world, robot, p, fixed) {
            return Err(Error::Endpoint { which, x: p.x, y: p.y, message });
        }
    }
    Ok(())
}

/// Why the robot does not fit at `p` with the heading `fixed` (or at any of the free
/// headings), described at the heading where it comes closest; `None` when it fits.
fn misfit(world: &World, robot: &Robot, p: Point, fixed: Option<Real>) -> Option<String> {
    let headings: Vec<Real> = match fixed {
        Some(h) => vec![h],
        None => (0..FREE_HEADINGS).map(|i| i as Real * std::f64::consts::TAU / FREE_HEADINGS as Real).collect(),
    };
    // The least bad heading: its overhang or penetration (m) and the sentence saying so.
    let mut closest: Option<(Real, String)> = None;
    for h in headings {
        let (badness, why) = overlap_at(world, robot, &Pose::new(p, h))?;
        if closest.as_ref().is_none_or(|b| badness < b.0) {
            closest = Some((badness, why));
        }
    }
    let (_, message) = closest?;
    // A point looks the same at every heading, so "the best of 72" would say nothing.
    if fixed.is_none() && !robot.footprint.is_point() {
        Some(format!("{message} (at the best of {FREE_HEADINGS} headings)"))
    } else {
        Some(message)
    }
}

/// How badly the robot at `pose` overlaps the outside of the bounds or an obstacle (m) and
/// the sentence saying so; `None` (the `?` in [`misfit`] then stops the search) when it fits.
fn overlap_at(world: &World, robot: &Robot, pose: &Pose) -> Option<(Real, String)> {
    let margin = world.bounds().inner_margin(&World::footprint_aabb(&robot.footprint, pose));
    let (depth, obstacle) = world.penetration(&robot.footprint, pose);
    let overlaps = world.intersects(&robot.footprint, pose);
    if margin >= -BOUNDS_TOLERANCE && !overlaps {
        return None;
    }
    Some(if margin < -BOUNDS_TOLERANCE {
        (-margin, format!("the footprint is outside the map bounds by {:.3} m", -margin))
    } else {
        let o = obstacle.unwrap_or(0);
        let kind = world.obstacles().get(o).map(|x| x.shape.kind()).unwrap_or("?");
        (depth, format!("in collision with obstacle {o} ({kind}): penetration {depth:.3} m"))
    })
}

/// Refuses, before any planning work, a task whose every path would exhaust the certifier's
/// step budget ([`CertifyConfig::max_steps`]), so that it ends in bounded time with a reason
/// instead of minutes of searches and optimizer runs whose every candidate stops unproven.
///
/// Why this bound is sound: a sweep step advances the footprint by at most its clearance,
/// which a query reports up to [`CertifyConfig::search_radius`] (m), so certifying a path of
/// length L takes at least L / `search_radius` queries, and every path is at least as long
/// as the straight line from start to goal. The certifier's memory is linear in its steps
/// (one 48-byte pair per step), so the same cap bounds memory too.
///
/// # Errors
/// [`Error::OverBudget`] naming the distance, the steps it needs at least and the cap.
pub fn check_budget(endpoints: &Endpoints, certify: &CertifyConfig) -> Result<()> {
    let gap = (endpoints.goal - endpoints.start).length();
    let radius = certify.search_radius;
    let needed = gap / radius;
    if needed > certify.max_steps as Real {
        return Err(Error::OverBudget {
            reason: format!(
                "start and goal are {gap:.0} m apart, so certifying any path between them takes at least \
                 {needed:.0} clearance queries (one per {radius} m at most), over the certifier's budget \
                 of {} (at most {:.0} m between start and goal)",
                certify.max_steps,
                certify.max_steps as Real * radius
            ),
        });
    }
    Ok(())
}
