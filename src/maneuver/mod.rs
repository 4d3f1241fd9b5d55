//! Route-first plans: paths made of segments, for robots that reverse or turn on the spot and
//! for curvature-limited robots with a fixed end heading ([`plans_route_first`]).
//!
//! A car with a fixed start and goal pose needs the turns at its own κ_max to park or to enter
//! an aisle; a search over position and heading finds them, and its arcs are a certified answer
//! by themselves. For such a robot that only drives forward, [`plan_maneuvers`] runs the search
//! forward only and returns its shortened route as one forward run of arcs and lines (smoothed
//! only with [`PlannerConfig::smooth_forward_routes`]). For a robot with a sharpness limit the
//! route's turns are clothoid ramps and arcs (continuous curvature), and with that flag each
//! run is refined on a small budget into a C2 spline clamped to its end poses, kept where it
//! certifies κ_max, σ_max and collision-freedom and is shorter.
//!
//! A car that starts facing a wall, or a forklift backing out of a dead-end aisle, has no
//! forward path. For a robot that may reverse ([`Capabilities::reverse`]) or turn on the spot
//! ([`Capabilities::rotate_in_place`]), [`plan_maneuvers`] first runs the Hybrid-A* search
//! ([`crate::search`]) with reverse primitives, Reeds–Shepp expansions and rotations, whose
//! penalties (Smac's `reverse_penalty`, a cusp penalty, a cost per radian turned) make it
//! reverse only when that pays. A route that never reverses or turns in place is one forward
//! run when an end heading is fixed, and is left to the forward planner
//! ([`Maneuvers::Forward`]) when both are free, so such robots plan as before there.
//!
//! Otherwise the route is cut at its cusps and turns ([`crate::search::Route::segments`]).
//! Each run in one gear is planned and certified by the forward planner on its own, with both
//! end poses fixed:
//!
//! - a **forward** run as it is;
//! - a **reverse** run in its *travel frame*: the poses face the way the robot moves, so the
//!   body heading is the path heading + π and the footprint is turned half round
//!   ([`turned_half`]). Certifying the turned footprint along the travel-frame curve proves
//!   exactly the body's swept area;
//! - when the smooth curve does not certify, the search's own arcs and lines, proven clear by
//!   [`crate::search::prove_motion_clear`] (their curvature is at most κ_max by construction).
//!
//! A turn on the spot is proven by the footprint swept through the whole angle. Cusp poses are
//! the end poses of the runs either side, which their certificates cover.
//!
//! ```
//! use slimepath::maneuver::{plan_maneuvers, Capabilities, Maneuvers};
//! use slimepath::planner::PlannerConfig;
//! use slimepath::robot::{Footprint, FootprintShape, Robot};
//! use slimepath::task::Endpoints;
//! use slimepath::geometry::{curve::EndHeadings, Point, Vector};
//! use slimepath::world::{Bounds, ObstacleShape, World};
//!
//! // A 3 m wide dead end, closed at x = 20; the car faces its end.
//! let bounds = Bounds { min: Vector::new(0.0, 0.0), max: Vector::new(30.0, 12.0) };
//! let walls = vec![
//!     ObstacleShape::Rectangle { center: [15.5, 3.0], size: [11.0, 1.0], angle: 0.0 },
//!     ObstacleShape::Rectangle { center: [15.5, 7.0], size: [11.0, 1.0], angle: 0.0 },
//!     ObstacleShape::Rectangle { center: [20.5, 5.0], size: [1.0, 5.0], angle: 0.0 },
//! ];
//! let world = World::new(bounds, walls).unwrap();
//! let body = FootprintShape::Rectangle { center: [0.5, 0.0], size: [1.6, 0.8], yaw: 0.0 };
//! let car = Robot::new("car", Footprint::from_pieces(vec![body]).unwrap())
//!     .with_max_curvature(1.0 / 1.5)
//!     .with_capabilities(Capabilities { reverse: true, rotate_in_place: false });
//! let endpoints = Endpoints {
//!     start: Point::new(17.0, 5.0),
//!     goal: Point::new(4.0, 5.0),
//!     headings: EndHeadings { start: Some(0.0), goal: Some(std::f64::consts::PI) },
//! };
//! let config = PlannerConfig::default().with_seed(1);
//! let Maneuvers::Planned(plan) = plan_maneuvers(&world, &car, endpoints, &config)? else {
//!     panic!("the car has to back out")
//! };
//! assert!(plan.feasible());
//! assert!(plan.cusps() >= 1 && plan.reverse_length() > 3.0);
//! # Ok::<(), slimepath::Error>(())
//! ```

use crate::geometry::curve::EndHeadings;
use crate::geometry::{Point, Real};
use crate::planner::{plan_along, Method, Plan, PlannerConfig};
use crate::robot::{Footprint, FootprintShape, Robot};
use crate::search::{
    hybrid_astar, prove_motion_clear, ArcPath, Gear, Motion, Pose2, Route, RouteSegment, SearchConfig, SearchStop,
    SearchSummary,
};
use crate::task::Endpoints;
use crate::world::World;
use crate::Result;
use serde::Serialize;
use std::time::{Duration, Instant};

pub use crate::robot::Capabilities;
pub use check::{check_segments, SegmentReport, SegmentVerdict};
pub use directed::{certify_directed, DirectedPose, DirectedSegmentCheck};
pub use pipeline::{
    plan_for, plan_pipeline, AnyPlan, Attempt, PipelineEvent, PipelineObserver, PlanOutcome, Provenance, Stage,
    StageResult,
};
pub use sharpness::{
    arc_run_sharpness, curvature_rates, first_sharpness_violation, jump_tolerance, segment_curvature_rate,
    smooth_run_sharpness, CurvatureJump, RunSharpness, SharpnessProof, SharpnessViolation, SHARPNESS_SLACK,
};

mod check;
mod directed;
mod pipeline;
mod sharpness;

/// The same footprint turned half round about `base_link`: a point `b` goes to `−b`. Driving
/// it forward along a curve sweeps what the real footprint sweeps reversing along that curve.
pub fn turned_half(footprint: &Footprint) -> Footprint {
    if footprint.is_point() {
        return footprint.clone();
    }
    let neg = |p: &[Real; 2]| [-p[0], -p[1]];
    let pieces = footprint
        .pieces()
        .iter()
        .map(|piece| match piece {
            FootprintShape::Disc { center, radius } => FootprintShape::Disc { center: neg(center), radius: *radius },
            // A rectangle is symmetric under a half turn about its own centre.
            FootprintShape::Rectangle { center, size, yaw } => {
                FootprintShape::Rectangle { center: neg(center), size: *size, yaw: *yaw }
            }
            // A half turn keeps the winding counter-clockwise.
            FootprintShape::ConvexPolygon { vertices } => {
                FootprintShape::ConvexPolygon { vertices: vertices.iter().map(neg).collect() }
            }
        })
        .collect();
    Footprint::from_pieces(pieces).unwrap_or_else(|| footprint.clone())
}

/// How one run in a single gear is driven.
#[derive(Debug, Clone)]
pub enum SegmentCurve {
    /// The forward planner's smooth curve, in the run's travel frame, with its certificate.
    Smooth(Box<Plan>),
    /// The search's own arcs and lines (travel frame), when no smooth curve certified; `clear`
    /// when [`prove_motion_clear`] proved every piece.
    Arcs {
        /// The pieces, travel frame.
        path: ArcPath,
        /// Proven clear and inside the map.
        clear: bool,
    },
}

/// One planned segment of a [`ManeuverPlan`].
#[derive(Debug, Clone)]
pub enum PlannedSegment {
    /// A run in one gear.
    Drive {
        /// Forward or reverse.
        gear: Gear,
        /// The curve driven.
        curve: SegmentCurve,
    },
    /// A turn on the spot at `at` (body pose before it) by `angle` rad.
    Spin {
        /// Body pose before the turn.
        at: Pose2,
        /// Signed angle, rad (positive counter-clockwise).
        angle: Real,
        /// The footprint swept through the whole angle is proven clear and inside the map.
        clear: bool,
    },
}

impl PlannedSegment {
    /// Certified: the curve (or the turn) is proven clear and, for curves, within κ_max.
    pub fn feasible(&self) -> bool {
        match self {
            PlannedSegment::Drive { curve: SegmentCurve::Smooth(plan), .. } => plan.feasible(),
            PlannedSegment::Drive { curve: SegmentCurve::Arcs { clear, .. }, .. } => *clear,
            PlannedSegment::Spin { clear, .. } => *clear,
        }
    }

    /// Length driven, m (0 for a turn on the spot).
    pub fn length(&self) -> Real {
        match self {
            PlannedSegment::Drive { curve: SegmentCurve::Smooth(plan), .. } => plan.certificate.length,
            PlannedSegment::Drive { curve: SegmentCurve::Arcs { path, .. }, .. } => path.length(),
            PlannedSegment::Spin { .. } => 0.0,
        }
    }

    /// +1 forward, −1 reverse, 0 for a turn on the spot (the `direction` of the samples).
    pub fn direction(&self) -> i8 {
        match self {
            PlannedSegment::Drive { gear: Gear::Forward, .. } => 1,
            PlannedSegment::Drive { gear: Gear::Reverse, .. } => -1,
            PlannedSegment::Spin { .. } => 0,
        }
    }
}

/// A pose of a [`ManeuverPlan`], for outputs: body heading, steering curvature, direction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct ManeuverSample {
    /// Distance driven from the start, m (turns on the spot add nothing).
    pub s: Real,
    /// Position, m.
    pub x: Real,
    /// Position, m.
    pub y: Real,
    /// Body heading, rad (opposite the direction of travel when reversing).
    pub theta: Real,
    /// Signed curvature of the path traced, 1/m, in the direction of travel.
    pub kappa: Real,
    /// +1 forward, −1 reverse, 0 turning on the spot.
    pub direction: i8,
    /// Index of the segment, from 0.
    pub segment: usize,
    /// dκ/ds, 1/m², along the direction of travel: on arcs, lines and clothoid pieces the
    /// piece's `sharpness` (at a boundary between pieces, the piece that ends there, as for
    /// `kappa`); on a smooth curve its analytic value ([`curvature_rates`]); 0 turning on the
    /// spot. Absent in reports written before it existed, and read as 0.
    #[serde(default)]
    pub dkappa: Real,
}

/// A plan that may reverse and turn on the spot.
#[derive(Debug, Clone)]
pub struct ManeuverPlan {
    /// The segments, in driving order.
    pub segments: Vec<PlannedSegment>,
    /// The search's route the segments refine.
    pub route: Route,
    /// What the search did.
    pub route_search: SearchSummary,
    /// Wall time of the whole plan.
    pub planning_time: Duration,
}

impl ManeuverPlan {
    /// Every segment certified.
    pub fn feasible(&self) -> bool {
        self.segments.iter().all(PlannedSegment::feasible)
    }

    /// Length driven, m.
    pub fn length(&self) -> Real {
        self.segments.iter().map(PlannedSegment::length).sum()
    }

    /// Length driven in reverse, m.
    pub fn reverse_length(&self) -> Real {
        // + 0.0: an empty float sum is −0.0, which the reports would print as "-0.000".
        self.segments.iter().filter(|s| s.direction() < 0).map(PlannedSegment::length).sum::<Real>() + 0.0
    }

    /// Changes of gear (Bench-MR's `cusps`).
    pub fn cusps(&self) -> usize {
        let dirs: Vec<i8> = self.segments.iter().map(PlannedSegment::direction).filter(|&d| d != 0).collect();
        dirs.windows(2).filter(|w| w[0] != w[1]).count()
    }

    /// Total angle turned on the spot, rad.
    pub fn spin_angle(&self) -> Real {
        self.segments
            .iter()
            .map(|s| match s {
                PlannedSegment::Spin { angle, .. } => angle.abs(),
                _ => 0.0,
            })
            .sum()
    }

    /// Poses at most `spacing` m apart along each run and 0.05 rad apart through each turn,
    /// both ends of every segment included (so a cusp appears once per segment).
    pub fn samples(&self, spacing: Real) -> Vec<ManeuverSample> {
        let mut out = Vec::new();
        let mut s0 = 0.0;
        for (segment, seg) in self.segments.iter().enumerate() {
            match seg {
                PlannedSegment::Drive { gear, curve } => {
                    let travel: Vec<ArcPoint> = match curve {
                        SegmentCurve::Smooth(plan) => {
                            let samples = plan.curve.sample_by_arc_length(spacing);
                            let rates = curvature_rates(&plan.curve, &samples);
                            samples
                                .iter()
                                .zip(rates)
                                .map(|(a, dkappa)| ArcPoint {
                                    s: a.s,
                                    x: a.x,
                                    y: a.y,
                                    theta: a.theta,
                                    kappa: a.kappa,
                                    dkappa,
                                })
                                .collect()
                        }
                        SegmentCurve::Arcs { path, .. } => arc_samples(path, spacing),
                    };
                    let (turn, direction) = match gear {
                        Gear::Forward => (0.0, 1),
                        Gear::Reverse => (std::f64::consts::PI, -1),
                    };
                    out.extend(travel.iter().map(|p| ManeuverSample {
                        s: s0 + p.s,
                        x: p.x,
                        y: p.y,
                        theta: wrap_pi(p.theta + turn),
                        kappa: p.kappa,
                        direction,
                        segment,
                        dkappa: p.dkappa,
                    }));
                    s0 += seg.length();
                }
                PlannedSegment::Spin { at, angle, .. } => {
                    let n = (angle.abs() / 0.05).ceil().max(1.0) as usize;
                    out.extend((0..=n).map(|i| ManeuverSample {
                        s: s0,
                        x: at.x,
                        y: at.y,
                        theta: wrap_pi(at.theta + angle * i as Real / n as Real),
                        kappa: 0.0,
                        direction: 0,
                        segment,
                        dkappa: 0.0,
                    }));
                }
            }
        }
        out
    }
}

fn wrap_pi(theta: Real) -> Real {
    let t = (theta + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
    if t <= -std::f64::consts::PI {
        t + std::f64::consts::TAU
    } else {
        t
    }
}

/// A pose along a run in its travel frame: arc length s (m), position (m), heading θ (rad),
/// curvature κ (1/m) and its rate dκ/ds (1/m²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ArcPoint {
    pub s: Real,
    pub x: Real,
    pub y: Real,
    pub theta: Real,
    pub kappa: Real,
    pub dkappa: Real,
}

/// Poses along an arc path, at most `spacing` m apart, both ends of every piece included; κ and
/// dκ/ds at a piece's end are that piece's (the first sample takes the first piece's).
pub(crate) fn arc_samples(path: &ArcPath, spacing: Real) -> Vec<ArcPoint> {
    let first = path.pieces.first();
    let mut out = vec![ArcPoint {
        s: 0.0,
        x: path.start.x,
        y: path.start.y,
        theta: path.start.theta,
        kappa: first.map_or(0.0, |a| a.kappa),
        dkappa: first.map_or(0.0, |a| a.sharpness),
    }];
    let (mut at, mut s) = (path.start, 0.0);
    for arc in &path.pieces {
        let n = (arc.length / spacing).ceil().max(1.0) as usize;
        for i in 1..=n {
            let d = arc.length * i as Real / n as Real;
            let p = arc.advance(at, d);
            out.push(ArcPoint {
                s: s + d,
                x: p.x,
                y: p.y,
                theta: p.theta,
                kappa: arc.kappa_at(d),
                dkappa: arc.sharpness,
            });
        }
        at = arc.advance(at, arc.length);
        s += arc.length;
    }
    out
}

/// What [`plan_maneuvers`] decided.
#[derive(Debug, Clone)]
pub enum Maneuvers {
    /// The robot does not plan route first ([`plans_route_first`]), or it may reverse but its
    /// ends are free and the search's best route drives forward only: plan it with the forward
    /// planner, as for any robot.
    Forward,
    /// The search found no route at all, for the reason its summary gives.
    NoRoute(SearchSummary),
    /// A plan with cusps or turns on the spot.
    Planned(ManeuverPlan),
}

use crate::decisions::SMOOTHING_GAIN;

use crate::decisions::ROUTE_FIRST_EXPANSIONS;

use crate::decisions::RELAXED_CURVATURE;

/// Whether [`plan_maneuvers`] plans for `robot` from a Hybrid-A* route first, rather than
/// leaving it to the forward planner: a robot that may reverse or turn on the spot, and, for
/// the default method ([`Method::Slimepath`]; the paper's procedures stay as the paper has
/// them), a curvature-limited robot with a fixed start or goal heading.
///
/// With a fixed heading and a turning radius, the route (how wide to swing out, which way to
/// enter an aisle) is decided by the turns at the robot's own κ_max, which a search over
/// position and heading finds, and the search's arcs are a certified answer by themselves.
/// Measured on the heading-constrained suite (`maps/suite`), that route was at or below OMPL's
/// BIT* on Dubins curves on all 32 problems, where the smooth curves, which cannot turn at
/// exactly κ_max, came out up to 170 % longer in parking lots and rack aisles
/// (`docs/quality.md`). Free headings (and robots without a limit) keep the forward planner:
/// its exact disc seeds already find the route there.
pub fn plans_route_first(robot: &Robot, endpoints: &Endpoints, method: &Method) -> bool {
    robot.capabilities.any() || forward_route_first(robot, endpoints, method)
}

/// For the default method, a curvature-limited robot with a fixed start or goal heading: its
/// forward route is the answer (one run), not left to the forward planner.
fn forward_route_first(robot: &Robot, endpoints: &Endpoints, method: &Method) -> bool {
    let headings = endpoints.headings;
    *method == Method::Slimepath
        && robot.max_curvature.is_some()
        && (headings.start.is_some() || headings.goal.is_some())
}

/// Plans from a Hybrid-A* route for a robot that may reverse or turn on the spot
/// ([`Robot::capabilities`]), or that has a curvature limit and a fixed end heading
/// ([`plans_route_first`]); see the module docs.
///
/// Deterministic for a given seed unless a time limit stops a search.
pub fn plan_maneuvers(world: &World, robot: &Robot, endpoints: Endpoints, config: &PlannerConfig) -> Result<Maneuvers> {
    plan_route(world, robot, endpoints, config, forward_route_first(robot, &endpoints, &config.method))
}

use crate::decisions::RESCUE_START_TURNS;

/// The route search's arcs for a curvature-limited robot with free headings whose forward plan
/// did not certify (for the default method): the shortest certified route-first plan over a few
/// start headings ([`RESCUE_START_TURNS`] off the chord, since the search starts from one
/// pose), or `None`. Whenever the search finds a route, `plan` then returns a certified path.
///
/// The forward planner's disc seeds ignore the turning radius; where they squeeze between
/// obstacles with turns tighter than it (a 0.6 × 0.4 m diff-drive with R_min 1 m between the
/// pillars of Nav2's turtlebot3 world), nothing certifies, while a route searched over position
/// and heading does.
///
/// # Errors
/// As [`plan_maneuvers`].
pub fn rescue_with_route(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
) -> Result<Option<ManeuverPlan>> {
    if !route_fallback_applies(robot, &endpoints, &config.method) {
        return Ok(None);
    }
    let started = Instant::now();
    let (start, goal) = (endpoints.start, endpoints.goal);
    let chord = (goal.y - start.y).atan2(goal.x - start.x);
    let mut best: Option<ManeuverPlan> = None;
    for turn in RESCUE_START_TURNS {
        let config = config.with_time_spent(started.elapsed());
        if config.time_limit.is_some_and(|t| t.is_zero()) {
            break;
        }
        let fixed = Endpoints { headings: EndHeadings { start: Some(chord + turn), goal: None }, ..endpoints };
        if let Maneuvers::Planned(plan) = plan_route(world, robot, fixed, &config, true)? {
            if plan.feasible() && best.as_ref().is_none_or(|b| plan.length() < b.length()) {
                best = Some(plan);
            }
        }
    }
    Ok(best.map(|plan| ManeuverPlan { planning_time: started.elapsed(), ..plan }))
}

/// Whether [`rescue_with_route`] can plan for `robot` at all: the default method, a curvature
/// limit and both end headings free (with a fixed heading the route-first plan already ran).
pub(crate) fn route_fallback_applies(robot: &Robot, endpoints: &Endpoints, method: &Method) -> bool {
    let headings = endpoints.headings;
    let free = headings.start.is_none() && headings.goal.is_none();
    robot.max_curvature.is_some() && *method == Method::Slimepath && free
}

/// [`plan_maneuvers`], with `route_first` saying whether a route that drives forward only is
/// the answer (one run) rather than left to the forward planner.
fn plan_route(
    world: &World,
    robot: &Robot,
    endpoints: Endpoints,
    config: &PlannerConfig,
    route_first: bool,
) -> Result<Maneuvers> {
    let capabilities = robot.capabilities;
    let started = Instant::now();
    let Some(kappa) = robot.max_curvature else { return Ok(Maneuvers::Forward) };
    if !capabilities.any() && !route_first {
        return Ok(Maneuvers::Forward);
    }
    crate::planner::check_endpoints(world, robot, &endpoints)?;
    crate::planner::check_budget(&endpoints, &config.certify)?;
    let deadline = config.time_limit.map(|t| started + t);
    let remaining = || deadline.map(|d| d.saturating_duration_since(Instant::now()));
    let (start, goal) = (endpoints.start, endpoints.goal);
    let chord = (goal.y - start.y).atan2(goal.x - start.x);
    config.maneuver_penalties.validate()?;
    let penalties = config.maneuver_penalties;
    let search = SearchConfig {
        reverse: capabilities.reverse,
        rotate_in_place: capabilities.rotate_in_place,
        time_limit: remaining(),
        reverse_penalty: penalties.reverse,
        cusp_penalty: penalties.cusp,
        spin_penalty: penalties.spin,
        shortcut: true,
        // A robot with a sharpness limit gets a continuous-curvature route (clothoid turns):
        // its runs are the answer as they are, with no curvature jump to smooth away.
        max_sharpness: robot.max_sharpness,
        // A forward-only robot still has the forward planner (its own searches, the disc
        // seeds) when this search gives up, so a hopeless search should cost it seconds, not
        // the full budget; a robot that may reverse has no other way out.
        max_expansions: if capabilities.any() {
            SearchConfig::default().max_expansions
        } else {
            ROUTE_FIRST_EXPANSIONS
        },
        ..SearchConfig::default()
    };
    let start_pose = Pose2::new(start.x, start.y, endpoints.headings.start.unwrap_or(chord));
    let goal_pose = Pose2::new(goal.x, goal.y, endpoints.headings.goal.unwrap_or(0.0));
    // At the robot's own κ_max: the route's arcs are a certified answer by themselves
    // (curvature ≤ κ_max by construction, proven clear below), so the search needs no slack
    // for a smoothing step; at 0.85 κ_max (the forward planner's choice) the suite's U-turns
    // and parking manoeuvres came out 10-20 % longer.
    let began = Instant::now();
    let mut out = hybrid_astar(world, &robot.footprint, kappa, start_pose, endpoints.headings.goal, goal_pose, &search);
    let mut summary = out.summary(began.elapsed().as_secs_f64());
    if out.route.is_none() && out.stop == SearchStop::ExpansionLimit && !capabilities.any() {
        // The lattice at κ_max is the finest (its cells and primitives scale with the turning
        // radius), so on a large map it can run out of expansions where a slightly wider
        // turning radius finds the route at once (`blocks-2-rect`: none in 120,000 expansions
        // at κ_max, a 42.14 m route in 28,396 at 0.85 κ_max). Its arcs are as certified.
        let again = Instant::now();
        let search = SearchConfig { time_limit: remaining(), ..search };
        let relaxed = kappa * RELAXED_CURVATURE;
        out = hybrid_astar(world, &robot.footprint, relaxed, start_pose, endpoints.headings.goal, goal_pose, &search);
        let second = out.summary(again.elapsed().as_secs_f64());
        summary = SearchSummary {
            expansions: summary.expansions + second.expansions,
            time_s: summary.time_s + second.time_s,
            ..second
        };
    }
    let Some(route) = out.route else { return Ok(Maneuvers::NoRoute(summary)) };
    if route.as_forward().is_some() && !route_first {
        return Ok(Maneuvers::Forward);
    }
    // A route that drives forward only is one run; its smoothing is opt-in (see
    // `PlannerConfig::smooth_forward_routes` for the measurements behind that). So is every
    // run's of a continuous-curvature route (a robot with a sharpness limit): such a route
    // needs no smoothing to be drivable, and its refinement, on a small budget, shortened 5 of
    // the suite's 24 by 0.2-1.8 % at +0.12 s on the median plan.
    let smooth = (route.as_forward().is_none() && robot.max_sharpness.is_none()) || config.smooth_forward_routes;
    let mut segments = Vec::new();
    for seg in route.segments() {
        segments.push(plan_segment(world, robot, &seg, config, remaining(), smooth)?);
    }
    let plan = ManeuverPlan { segments, route, route_search: summary, planning_time: started.elapsed() };
    Ok(Maneuvers::Planned(plan))
}

/// Plans and certifies one segment of the route (see the module docs).
fn plan_segment(
    world: &World,
    robot: &Robot,
    seg: &RouteSegment,
    config: &PlannerConfig,
    time_limit: Option<Duration>,
    smooth: bool,
) -> Result<PlannedSegment> {
    let tolerance = (config.certify.contact_tolerance, config.certify.bounds_tolerance);
    match seg {
        RouteSegment::Spin { at, angle } => {
            let clear = prove_motion_clear(
                world,
                &robot.footprint,
                *at,
                &Motion::Spin { angle: *angle },
                tolerance.0,
                tolerance.1,
            )
            .is_some();
            Ok(PlannedSegment::Spin { at: *at, angle: *angle, clear })
        }
        RouteSegment::Drive { gear, path } => {
            let travel_robot = match gear {
                Gear::Forward => robot.clone(),
                Gear::Reverse => Robot { footprint: turned_half(&robot.footprint), ..robot.clone() },
            };
            let clear = arcs_clear(world, &travel_robot.footprint, path, tolerance.0, tolerance.1)
                && arcs_within_limits(path, robot.max_curvature, robot.max_sharpness);
            let arcs = PlannedSegment::Drive { gear: *gear, curve: SegmentCurve::Arcs { path: path.clone(), clear } };
            let end = path.end();
            // A run already within SMOOTHING_GAIN of the Dubins distance between its end poses
            // (typically one arc of a Reeds–Shepp word, or a short turn at the limit) has
            // nothing for smoothing to gain, and its fixed end poses leave the smooth curve no
            // slack: on the suite's U-turns such runs took seconds each to fail.
            let kappa = robot.max_curvature.unwrap_or(Real::INFINITY);
            let shortest = crate::search::dubins_length(path.start, end, kappa).unwrap_or(0.0);
            if clear && (!smooth || path.length() <= shortest * (1.0 + SMOOTHING_GAIN)) {
                return Ok(arcs);
            }
            let endpoints = Endpoints {
                start: Point::new(path.start.x, path.start.y),
                goal: Point::new(end.x, end.y),
                headings: crate::geometry::curve::EndHeadings { start: Some(path.start.theta), goal: Some(end.theta) },
            };
            let segment_config = PlannerConfig { time_limit, ..config.clone() };
            let smooth = plan_along(world, &travel_robot, endpoints, &segment_config, path)?;
            // The smooth curve replaces the arcs only when it certifies and is shorter: with
            // both ends fixed the forward planner may find a different, longer way round (on a
            // car facing a wall, a 15.8 m loop for a 0.8 m reversing turn).
            let smooth_is_better = smooth.feasible() && (!clear || smooth.certificate.length < path.length());
            Ok(if smooth_is_better {
                PlannedSegment::Drive { gear: *gear, curve: SegmentCurve::Smooth(Box::new(smooth)) }
            } else {
                arcs
            })
        }
    }
}

/// Whether every piece of `path`, driven forward in its frame, is proven clear and inside the
/// map by [`prove_motion_clear`] (contact and bounds tolerances in m).
pub(crate) fn arcs_clear(world: &World, footprint: &Footprint, path: &ArcPath, contact: Real, bounds: Real) -> bool {
    let mut at = path.start;
    path.pieces.iter().all(|arc| {
        let motion = Motion::Drive { arc: *arc, gear: Gear::Forward };
        let ok = prove_motion_clear(world, footprint, at, &motion, contact, bounds).is_some();
        at = motion.end(at);
        ok
    })
}

/// Relative slack on the proven curvature and sharpness bounds: rounding in κ = κ₀ + σ·s.
const LIMIT_SLACK: Real = 1e-9;

/// Whether `path` (one run in one gear) keeps within the robot's limits everywhere on the
/// continuous curve: |κ| ≤ `kappa_max` (1/m) on every piece (exact: κ is linear along each), and,
/// with a sharpness limit `sharpness` (1/m²), |dκ/ds| ≤ σ on every piece and no curvature jump
/// between consecutive pieces (a jump is an infinite dκ/ds).
pub(crate) fn arcs_within_limits(path: &ArcPath, kappa_max: Option<Real>, sharpness: Option<Real>) -> bool {
    let kappa_ok = kappa_max.is_none_or(|k| path.max_curvature() <= k * (1.0 + LIMIT_SLACK));
    let sharpness_ok = sharpness.is_none_or(|sigma| {
        let scale = kappa_max.unwrap_or(1.0);
        path.max_sharpness() <= sigma * (1.0 + LIMIT_SLACK) && path.curvature_continuous(scale * LIMIT_SLACK)
    });
    kappa_ok && sharpness_ok
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_half_turned_footprint_puts_every_point_opposite() {
        let fp = Footprint::from_pieces(vec![
            FootprintShape::Rectangle { center: [0.5, 0.1], size: [1.6, 0.8], yaw: 0.2 },
            FootprintShape::Disc { center: [1.2, 0.0], radius: 0.1 },
        ])
        .unwrap();
        let turned = turned_half(&fp);
        let probe = |f: &Footprint, x: Real, y: Real| {
            f.parts().iter().any(|(pose, shape)| shape.contains_point(pose, Point::new(x, y)))
        };
        for i in 0..40 {
            for j in 0..20 {
                let (x, y) = (-1.0 + 0.07 * i as Real, -0.7 + 0.07 * j as Real);
                assert_eq!(probe(&fp, x, y), probe(&turned, -x, -y), "({x}, {y})");
            }
        }
    }
}
