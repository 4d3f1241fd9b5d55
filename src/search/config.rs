//! The search's settings: [`SearchConfig`] and the weights of reversing and turning on the spot
//! ([`ManeuverPenalties`]).

use crate::geometry::Real;
use std::time::Duration;

/// Settings of [`super::hybrid_astar`]. The defaults follow Nav2's Smac Hybrid-A* where they apply.
///
/// `#[non_exhaustive]`: other crates start from [`SearchConfig::default`] and set fields with
/// the `with_*` methods (or by assignment), so a new setting does not break them.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct SearchConfig {
    /// Heading bins over 2π (Smac: 72, i.e. 5°).
    pub heading_bins: usize,
    /// Cell size, m; `None` picks one from the turning radius, the footprint and the map size.
    pub cell_size: Option<Real>,
    /// Multiplier on the length of turning primitives (Smac's `non_straight_penalty`), ≥ 1.
    pub non_straight_penalty: Real,
    /// Added per change of turning direction, times the primitive length (Smac's
    /// `change_penalty`).
    pub change_penalty: Real,
    /// Analytic expansions are tried every `max(1, h / (ratio · primitive length))`
    /// expansions, where h is the node's heuristic (Smac's `analytic_expansion_ratio`).
    pub analytic_expansion_ratio: Real,
    /// Stop after this many expansions.
    pub max_expansions: usize,
    /// Stop after this much wall-clock time (checked every 256 expansions; the result is then
    /// still deterministic only when the expansion cap is reached first).
    pub time_limit: Option<Duration>,
    /// Clearance (m) a primitive must keep from every obstacle.
    pub margin: Real,
    /// Whether the robot may drive backwards: reverse primitives and Reeds–Shepp analytic
    /// expansions (Smac's `REEDS_SHEPP` motion model).
    pub reverse: bool,
    /// Whether the robot may turn on the spot: rotation primitives of one heading bin and
    /// spin–straight–spin analytic expansions.
    pub rotate_in_place: bool,
    /// Multiplier on the length of reverse primitives (Smac's `reverse_penalty`), ≥ 1.
    pub reverse_penalty: Real,
    /// Added per change of gear (a cusp: stopping and driving the other way), m.
    pub cusp_penalty: Real,
    /// Cost of turning on the spot, m per rad.
    pub spin_penalty: Real,
    /// Shorten the found route by replacing stretches of it with analytic paths whose sweep
    /// is clear and whose cost is lower (see `shortcut.rs`), as sampling planners' path
    /// simplifiers do. Off by default: the forward planner refines the route itself.
    pub shortcut: bool,
    /// The sharpness limit σ_max (|dκ/ds|, 1/m²) for continuous-curvature routes; `None` (the
    /// default) searches with arcs and lines, whose curvature jumps where they meet.
    ///
    /// With a limit, the route of arcs and lines is found first and re-driven by CC words
    /// between its poses; where that fails, the lattice's states carry a curvature level as
    /// well as a pose, and its primitives hold the curvature or ramp it by one level along a
    /// clothoid (|dκ/ds| ≤ σ_max); the analytic expansions and the shortcut drive CC turns
    /// ([`cc`]). Every route then
    /// starts and ends at κ = 0 and is curvature-continuous within each run of one gear; at a
    /// cusp or a turn on the spot the robot stands, and its curvature is 0 there too.
    pub max_sharpness: Option<Real>,
    /// Most expansions of a first, short pass with exact queries wherever the clearance field
    /// cannot decide, before the field-only pass (0: none). It finds the routes that pass
    /// within the field's slack of a wall (the rack aisles) before the blind field-only pass
    /// spends its share on them; see `EXACT_PROBE_EXPANSIONS` in the search for the figures.
    /// The forward planner's own seed searches turn it off: their routes are starts for a
    /// smooth refinement, which needs the room the field-only pass keeps from walls (with the
    /// probe, the car's refined curve into `maps/warehouse.ron`'s aisle broke κ_max).
    pub exact_probe_expansions: usize,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            heading_bins: 72,
            cell_size: None,
            non_straight_penalty: 1.05,
            change_penalty: 0.0,
            analytic_expansion_ratio: 3.5,
            max_expansions: 500_000,
            time_limit: None,
            margin: 1e-6,
            reverse: false,
            rotate_in_place: false,
            reverse_penalty: ManeuverPenalties::default().reverse,
            cusp_penalty: ManeuverPenalties::default().cusp,
            spin_penalty: ManeuverPenalties::default().spin,
            shortcut: false,
            max_sharpness: None,
            exact_probe_expansions: super::EXACT_PROBE_EXPANSIONS,
        }
    }
}

/// What reversing and turning on the spot cost the search beyond their length: the weights a
/// Nav2 user sets on Smac's Reeds–Shepp model (`reverse_penalty`, and a penalty per change of
/// direction) plus a cost per radian turned on the spot.
///
/// The defaults keep the search after the *shortest* route while still making every cusp and
/// every turn on the spot pay: a cusp costs as much as driving 0.5 m, a half turn on the spot
/// as much as 0.31 m. Reverse length costs the same as forward length (multiplier 1.0): on the
/// reversing suite (`maps/reverse/`) Smac's multiplier of 2 made routes up to 21 % longer than
/// OMPL's Reeds–Shepp BIT* by avoiding reversing that would have shortened them. A robot that
/// should avoid reversing (a tricycle AGV with one rear sensor, say) raises `reverse`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManeuverPenalties {
    /// Multiplier on reverse length, ≥ 1.
    pub reverse: Real,
    /// Cost of each change of gear (cusp), m ≥ 0.
    pub cusp: Real,
    /// Cost per radian turned on the spot, m/rad ≥ 0.
    pub spin: Real,
}

impl Default for ManeuverPenalties {
    fn default() -> Self {
        ManeuverPenalties { reverse: 1.0, cusp: 0.5, spin: 0.1 }
    }
}

impl ManeuverPenalties {
    /// Checks the ranges: `reverse` at least 1 (below 1 reversing would be cheaper than driving
    /// forward, and the Reeds–Shepp heuristic would overestimate), the others finite and ≥ 0.
    ///
    /// # Errors
    /// [`crate::Error::InvalidConfig`] naming the weight (`reverse_penalty`, `cusp_penalty`,
    /// `spin_penalty`).
    pub fn validate(&self) -> crate::Result<()> {
        let bad = |field: &str, v: Real, lo: Real| {
            crate::Error::config(field, format!("{v} is out of range: allowed a finite number of at least {lo}"))
        };
        if !(self.reverse.is_finite() && self.reverse >= 1.0) {
            return Err(bad("reverse_penalty", self.reverse, 1.0));
        }
        if !(self.cusp.is_finite() && self.cusp >= 0.0) {
            return Err(bad("cusp_penalty", self.cusp, 0.0));
        }
        if !(self.spin.is_finite() && self.spin >= 0.0) {
            return Err(bad("spin_penalty", self.spin, 0.0));
        }
        Ok(())
    }
}

impl SearchConfig {
    with_setters! {
        with_heading_bins => heading_bins: usize,
        with_cell_size => cell_size: Option<Real>,
        with_non_straight_penalty => non_straight_penalty: Real,
        with_change_penalty => change_penalty: Real,
        with_analytic_expansion_ratio => analytic_expansion_ratio: Real,
        with_max_expansions => max_expansions: usize,
        with_time_limit => time_limit: Option<Duration>,
        with_margin => margin: Real,
        with_reverse => reverse: bool,
        with_rotate_in_place => rotate_in_place: bool,
        with_reverse_penalty => reverse_penalty: Real,
        with_cusp_penalty => cusp_penalty: Real,
        with_spin_penalty => spin_penalty: Real,
        with_shortcut => shortcut: bool,
        with_max_sharpness => max_sharpness: Option<Real>,
        with_exact_probe_expansions => exact_probe_expansions: usize,
    }
}
