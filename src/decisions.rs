//! The planner's decision constants in one place: what the default method decides with, and
//! the measurement that set each value (issue 23, item 5).
//!
//! A newcomer who wants to know why `plan` chose one stage over another, or which budget
//! stopped a search, reads this table; each constant's own documentation below says what it
//! decides and how it was measured, and the modules that use it import it from here.
//!
//! | area | constant | value |
//! |---|---|---|
//! | The forward planner's seed searches | [`SEARCH_SEED_EXPANSIONS`] | `150_000` |
//! | The forward planner's seed searches | [`SEARCH_SEED_CURVATURE`] | `0.85` |
//! | The forward planner's seed searches | [`FULL_CURVATURE_RATIO`] | `1.15` |
//! | The forward planner's seed searches | [`FULL_CURVATURE_EXPANSIONS`] | `0.25` |
//! | The forward planner's seed searches | [`MIN_FULL_CURVATURE_EXPANSIONS`] | `2_000` |
//! | The forward planner's seed searches | [`FULL_CURVATURE_SHORTER`] | `0.99` |
//! | The forward planner's seed searches | [`SWEEPING_FOOTPRINT`] | `0.5` |
//! | The forward planner's seed searches | [`VAST_MAP_AREA`] | `1e4` |
//! | The forward planner's refinement | [`LONG_PATH_NODES`] | `40` |
//! | Route-first planning | [`SMOOTHING_GAIN`] | `0.01` |
//! | Route-first planning | [`ROUTE_FIRST_EXPANSIONS`] | `60_000` |
//! | Route-first planning | [`RELAXED_CURVATURE`] | `0.85` |
//! | Route-first planning | [`RESCUE_START_TURNS`] | `[0.0, 0.25, -0.25, 0.5, -0.5, 1.0, -1.0]` |
//! | The Hybrid-A* search | [`CC_SHORTCUT_SOLVES`] | `2_000` |
//! | The Hybrid-A* search | [`EXACT_PROBE_EXPANSIONS`] | `5_000` |
//! | The Hybrid-A* search | [`FIELD_PASS_EXPANSIONS`] | `60_000` |
//! | Continuous-curvature routes | [`CC_DETOUR`] | `0.05` |
//! | Certification | [`INFEASIBLE_CURVE_STEPS`] | `50_000` |
//!
//! Tolerances that only absorb rounding (1e-9 slacks) stay beside the code they protect.

use crate::geometry::Real;

// The forward planner's seed searches (`planner::seeds`).

/// Most expansions of the seed search: enough for the warehouse's 40 m detour around the row
/// ends (about 47,000), bounded so a hopeless problem costs at most a few seconds.
pub const SEARCH_SEED_EXPANSIONS: usize = 150_000;

/// The seed search turns at most this fraction of κ_max: a smooth curve through points of an
/// arc at exactly κ_max overshoots it between the points, and the refinement needs the slack.
pub const SEARCH_SEED_CURVATURE: Real = 0.85;

/// The second route search, at the robot's own κ_max, runs when the first route is longer than
/// this many times its lower bound (`planner::seeds::route_lower_bound`). Turns that fit only at the robot's
/// own radius (a stall entry, a cross aisle) make the 0.85 κ_max route a detour of 1.2–2.7
/// times the bound on the suite's parking and rack maps; where the route is within 15 % of the
/// bound (clutter, corridors), the full-curvature route was at most 2 % shorter.
pub const FULL_CURVATURE_RATIO: Real = 1.15;

/// Expansions of the full-curvature search per pass (the search makes two, the second with exact
/// queries), as a fraction of what the first search spent (at least
/// [`MIN_FULL_CURVATURE_EXPANSIONS`]). A route that only fits at κ_max is found quickly there:
/// 1–1,800 expansions on the suite's parking and rack maps, or under 800 in the exact pass
/// (`racks-1-car`, `racks-1-large-car`, after a first pass that found nothing in 44,000). A
/// search that needs more is retracing the first route at about its length (blocks, tracks),
/// so it is cut short: at most half the first search's expansions are added.
pub const FULL_CURVATURE_EXPANSIONS: Real = 0.25;

/// Least expansion budget of the full-curvature search.
pub const MIN_FULL_CURVATURE_EXPANSIONS: usize = 2_000;

/// A full-curvature route is a refinement start only when it is shorter than this fraction of
/// the first route: otherwise it is the same way round and would only double the refinement.
pub const FULL_CURVATURE_SHORTER: Real = 0.99;

/// Circumradius × κ_max from which a footprint counts as swinging out in turns, so that it gets
/// a search seed even with free headings.
pub const SWEEPING_FOOTPRINT: Real = 0.5;

/// Map area (m²) above which long disc seeds are left to the windowed refinement rather than
/// given a route seed: 100 m × 100 m.
pub const VAST_MAP_AREA: Real = 1e4;

// The forward planner's refinement (`planner::refine`).

/// Above this many free nodes, refinement goes window by window (`planner::window`).
pub const LONG_PATH_NODES: usize = 40;

// Route-first planning (`maneuver`).

/// Relative length a run must be able to lose to the smooth refinement (against the Dubins
/// distance between its end poses) before the refinement is tried.
pub const SMOOTHING_GAIN: Real = 0.01;

/// Most expansions of each pass of the route-first search for a robot that only drives
/// forward. Every route of the heading-constrained suite found at κ_max took at most 60,415
/// (`racks-1-car`); a search that needs more is better retried on the coarser lattice of
/// [`RELAXED_CURVATURE`], and then left to the forward planner.
pub const ROUTE_FIRST_EXPANSIONS: usize = 60_000;

/// The fraction of κ_max of the retry after a forward route-first search ran out of expansions
/// (the forward planner's own seed search turns at the same fraction).
pub const RELAXED_CURVATURE: Real = 0.85;

/// Start headings `maneuver::rescue_with_route` tries when the start heading is free: turns off the
/// start–goal chord, rad, in order (a tie in length keeps the earlier one).
pub const RESCUE_START_TURNS: [Real; 7] = [0.0, 0.25, -0.25, 0.5, -0.5, 1.0, -1.0];

// The Hybrid-A* search (`search`).

/// Most CC word solves of the shortcut after `search::shortcut::to_continuous_curvature`, a budget
/// of work (so deterministic) rather than time. That route is already the farthest-reaching CC
/// words along the arcs route, and its shortcut tries every pair of its κ = 0 poses: unbounded,
/// it was 70 % of the plan on `blocks-3-car-free` (0.8 s against 0.2 s). Measured on the suite
/// (`batch --suite`, against the CC lattice's routes): with no shortcut the routes were up to
/// 2.0 % longer (`blocks-1-forklift`); with 2,000 solves up to 1.8 % at +0.05-0.3 s; with 8,000
/// none longer, at +0.3-0.6 s.
pub const CC_SHORTCUT_SOLVES: usize = 2_000;

/// Most expansions of the first, exact pass: a short probe with exact parry queries wherever
/// the field cannot decide. Where the route must pass within the field's slack of a wall (the
/// rack aisles), the field-only pass after it is blind to that route and spends its whole
/// share; the probe finds it first (`racks-1-large-car`: 566 expansions, 0.07 s, where the
/// field-only pass first spent 60,000 and 0.37 s). Where the field-only pass is the faster
/// (the race tracks, close to walls all the way: 1.3-1.5 s exact, 0.3-0.5 s field-only), the
/// probe costs at most this many exact expansions. Measured on the suite (`batch --suite
/// maps/suite/suite.ron --seeds 1`): the rack aisles 0.37-0.39 s -> 0.06-0.07 s, the rest
/// +0.00-0.04 s, lengths equal or up to 1.5 % shorter (at most +0.1 %); on the reversing suite
/// the parallel parking problems 1.35-4.45 s -> 0.27-2.57 s.
pub const EXACT_PROBE_EXPANSIONS: usize = 5_000;

/// Most expansions of the first, field-only pass before the exact pass takes over. Every
/// problem of the heading-constrained suite that the field-only pass solves at all, it solves
/// within 53,000 expansions; the ones it cannot solve cost it the whole cap.
pub const FIELD_PASS_EXPANSIONS: usize = 60_000;

// Continuous-curvature routes (`search::shortcut`).

/// How much costlier than the stretch of arcs it replaces a CC word may be, as a fraction of
/// the stretch's cost, on top of two full ramps (κ_max/σ_max each): a CC turn is longer than
/// its arc turn by less than one ramp, so this admits every word that follows the route and
/// refuses detours (a loop around a wall the arcs pass by).
pub const CC_DETOUR: Real = 0.05;

// Certification (`certify`).

/// Most sweep steps of the collision proof of a curve whose curvature or sharpness is already
/// violated (see [`crate::certify::certify`]); a feasible one keeps [`crate::certify::CertifyConfig::max_steps`].
pub const INFEASIBLE_CURVE_STEPS: usize = 50_000;
