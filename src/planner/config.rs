//! What a plan is asked to do: the procedure ([`Method`]) and its settings
//! ([`PlannerConfig`]).
//!
//! The methods and what sets them apart are tabled on [`Method`].

use crate::certify::CertifyConfig;
use crate::cost::ObjectiveConfig;
use crate::geometry::Real;
use crate::optimizer::LrsmaConfig;
use crate::{Error, Result};
use serde::Serialize;
use std::time::Duration;

/// The planning procedures, selectable by name.
///
/// The methods are the paper's procedures (paper-spec §9, `docs/paper-spec.md`), kept so that
/// its tables can be reproduced, plus slimepath's own default. They differ in which optimizer
/// runs, on how many free nodes, with which curve and fitness, and for how many iterations:
///
/// | method | runs | m | curve | fitness | T |
/// | --- | --- | --- | --- | --- | --- |
/// | `lrsma-mM`, `sma-mM` | one | M | PCHIP | form 1 | 30 |
/// | `lrsma-spline-mM`, `sma-spline-mM` | one | M | C2 cubic spline | form 1 | 30 |
/// | `adaptive` | adaptive LRSMA | 3 → `max_nodes` | PCHIP | form 1 | 40 |
/// | `form2` | LRSMA | 3 | PCHIP | form 2 | `form2_iterations` |
/// | `paper` | `adaptive` + `form2` | | | | |
/// | `paper-baseline` | `lrsma-m3` + `lrsma-m4` + `form2` | | | | |
/// | `slimepath` | seeds, adaptive LRSMA, refinement | from the seeds | both | form 2 | 60 |
///
/// ```
/// use slimepath::planner::Method;
///
/// let m = Method::from_name("lrsma-spline-m4")?;
/// assert_eq!(m, Method::LrsmaSpline { m: 4 });
/// assert_eq!(m.name(), "lrsma-spline-m4"); // names round-trip
/// assert!(Method::from_name("lrsma-m0").is_err()); // m runs from 1 to 32
/// # Ok::<(), slimepath::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// LRSMA, Hermite curve, fixed m, form 1, T = 30 (paper Tables 2–3).
    LrsmaHermite {
        /// Free nodes.
        m: usize,
    },
    /// SMA, Hermite curve, fixed m, form 1, T = 30.
    SmaHermite {
        /// Free nodes.
        m: usize,
    },
    /// LRSMA, cubic spline ("B-spline"), fixed m, T = 30 (paper §4.2).
    LrsmaSpline {
        /// Free nodes.
        m: usize,
    },
    /// SMA, cubic spline ("B-spline"), fixed m, T = 30 (paper §4.1).
    SmaSpline {
        /// Free nodes.
        m: usize,
    },
    /// Adaptive LRSMA, Hermite, m from 3, T = 40 (paper Tables 2–3).
    Adaptive,
    /// Curvature-constrained LRSMA: form 2, m = 3, T = 100 (paper Table 4).
    Form2,
    /// The paper's full method: adaptive run and form-2 run, the shorter feasible wins (Table 5).
    Paper,
    /// The paper's baseline final selection: LRSMA m = 3 and m = 4 runs plus the form-2 run,
    /// selecting between the m = 4 and the form-2 answers (paper-spec §9.4; the m = 3 run is
    /// run, and its time counted, as the paper's total includes it, but it is not a candidate).
    PaperBaseline,
    /// slimepath's default: adaptive LRSMA seeded from a geometric shortest path, chord-length
    /// knots, curvature-constrained fitness, then pattern-search refinement and certification
    /// with repair (see the [`crate::planner`] docs).
    Slimepath,
}

impl Method {
    /// Every method name `from_name` accepts.
    pub const NAMES: &'static [&'static str] = &[
        "slimepath",
        "paper",
        "paper-baseline",
        "adaptive",
        "form2",
        "lrsma-m3",
        "lrsma-m4",
        "sma-m3",
        "sma-m4",
        "lrsma-spline-m3",
        "lrsma-spline-m4",
        "sma-spline-m3",
        "sma-spline-m4",
    ];

    /// Parses a method name (`lrsma-m3`, `sma-spline-m4`, `adaptive`, `form2`, `paper`, …).
    /// The fixed-m methods take any m from 1 to 32, not only the listed 3 and 4.
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Method> {
        let fixed = |prefix: &str| -> Option<usize> {
            let m: usize = name.strip_prefix(prefix)?.parse().ok()?;
            (1..=32).contains(&m).then_some(m)
        };
        Ok(match name {
            "slimepath" => Method::Slimepath,
            "paper" => Method::Paper,
            "paper-baseline" => Method::PaperBaseline,
            "adaptive" => Method::Adaptive,
            "form2" => Method::Form2,
            // The longer prefixes first: "lrsma-spline-m4" also starts with "lrsma-".
            _ => {
                if let Some(m) = fixed("lrsma-spline-m") {
                    Method::LrsmaSpline { m }
                } else if let Some(m) = fixed("sma-spline-m") {
                    Method::SmaSpline { m }
                } else if let Some(m) = fixed("lrsma-m") {
                    Method::LrsmaHermite { m }
                } else if let Some(m) = fixed("sma-m") {
                    Method::SmaHermite { m }
                } else {
                    return Err(Error::config(
                        "method",
                        format!("unknown method '{name}'; expected one of: {}", Method::NAMES.join(", ")),
                    ));
                }
            }
        })
    }

    /// The canonical name.
    pub fn name(&self) -> String {
        match self {
            Method::LrsmaHermite { m } => format!("lrsma-m{m}"),
            Method::SmaHermite { m } => format!("sma-m{m}"),
            Method::LrsmaSpline { m } => format!("lrsma-spline-m{m}"),
            Method::SmaSpline { m } => format!("sma-spline-m{m}"),
            Method::Adaptive => "adaptive".into(),
            Method::Form2 => "form2".into(),
            Method::Paper => "paper".into(),
            Method::Slimepath => "slimepath".into(),
            Method::PaperBaseline => "paper-baseline".into(),
        }
    }
}

/// Planner settings. Defaults are the paper's (paper-spec §10) except the collision term, which
/// is [`CollisionTerm::Swept`](crate::cost::CollisionTerm::Swept): the paper's sample-only term
/// lets optimizers tunnel between samples, so its "best" paths are rarely collision-free on the
/// continuous curve.
///
/// `#[non_exhaustive]`: other crates start from [`PlannerConfig::default`] and set fields with
/// the `with_*` methods (or by assignment), so a new setting does not break them.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct PlannerConfig {
    /// The procedure.
    pub method: Method,
    /// Seed of the one generator behind every draw.
    pub seed: u64,
    /// Population size N.
    pub population: usize,
    /// Overrides every sub-run's iteration count T.
    pub iterations: Option<usize>,
    /// Iterations of the form-2 run when not overridden (the paper does not state it; A25).
    pub form2_iterations: usize,
    /// Largest node count for adaptive insertion.
    pub max_nodes: usize,
    /// Objective settings (samples, knots, collision term, weights).
    pub objective: ObjectiveConfig,
    /// LRSMA operator settings.
    pub lrsma: LrsmaConfig,
    /// Maturity threshold ρ.
    pub rho: Real,
    /// Wall-clock budget for the whole plan.
    pub time_limit: Option<Duration>,
    /// Evaluate populations with rayon (bit-identical results).
    pub parallel: bool,
    /// Certification settings.
    pub certify: CertifyConfig,
    /// What reversing and turning on the spot cost the route search (robots with
    /// [`crate::robot::Capabilities`] only).
    pub maneuver_penalties: crate::search::ManeuverPenalties,
    /// For a route-first plan that drives forward only ([`crate::maneuver::plans_route_first`]),
    /// also refine the route into a smooth curve and keep it when it certifies shorter than the
    /// route's arcs. Off by default: on the heading-constrained suite the smooth curve was
    /// shorter on 3 of 32 problems, by at most 0.7 %, and cost 1–8 s per plan, because a curve
    /// with continuous curvature cannot turn at exactly κ_max where the arcs do. Turn it on for
    /// a controller that needs continuous curvature where it certifies. The runs of a plan with
    /// cusps or turns on the spot are always refined this way.
    ///
    /// A robot with a sharpness limit ([`crate::robot::Robot::max_sharpness`]) gets a
    /// continuous-curvature route (clothoid turns), drivable as it is. With this flag every run
    /// of it, reversing ones included, is refined on a small budget of evaluations into a C2
    /// spline clamped to the run's end poses
    /// ([`crate::geometry::curve::Interpolation::ClampedSpline`]) and kept where it certifies
    /// (collision, κ_max and σ_max) shorter. Off by default: on the suite it shortened 5 of the
    /// 24 such routes, by 0.2–1.8 %, and added 0.05–0.21 s to a plan (the median plan went from
    /// 0.35 s to 0.47 s, above the 0.3 s the suite's time target allows).
    pub smooth_forward_routes: bool,
    /// Whether the default method seeds its refinement from its own Hybrid-A* searches
    /// (on by default). [`crate::maneuver::plan_pipeline`] turns it off for the forward
    /// planner after a route-first search at the robot's own κ_max expanded every pose it could
    /// reach without finding the goal: searching again, on a coarser lattice at 0.85 κ_max, was
    /// most of a "no route" answer's time (`perpendicular-parking-1-car` for a car that may not
    /// reverse: 7.5 of 20 s) and found no route on any problem of `maps/suite` or `maps/reverse`.
    pub search_seeds: bool,
}

impl Default for PlannerConfig {
    fn default() -> Self {
        PlannerConfig {
            method: Method::Slimepath,
            seed: 0,
            population: 20,
            iterations: None,
            form2_iterations: 100,
            max_nodes: 4,
            objective: ObjectiveConfig::default(),
            lrsma: LrsmaConfig::default(),
            rho: 0.9,
            time_limit: None,
            parallel: false,
            certify: CertifyConfig::default(),
            maneuver_penalties: crate::search::ManeuverPenalties::default(),
            smooth_forward_routes: false,
            search_seeds: true,
        }
    }
}

impl PlannerConfig {
    /// These settings with `spent` taken off the time limit (no limit stays none): for a plan
    /// that falls back on another planner within the same budget.
    pub fn with_time_spent(&self, spent: Duration) -> PlannerConfig {
        PlannerConfig { time_limit: self.time_limit.map(|t| t.saturating_sub(spent)), ..self.clone() }
    }

    /// Checks the settings no run can start without.
    ///
    /// # Errors
    /// [`Error::InvalidConfig`] for fewer than 2 individuals or fewer than 2 samples.
    pub(super) fn validate(&self) -> Result<()> {
        if self.population < 2 {
            return Err(Error::config("population", "must be at least 2"));
        }
        if self.objective.samples < 2 {
            return Err(Error::config("samples", "must be at least 2"));
        }
        Ok(())
    }
}

impl PlannerConfig {
    with_setters! {
        with_method => method: Method,
        with_seed => seed: u64,
        with_population => population: usize,
        with_iterations => iterations: Option<usize>,
        with_form2_iterations => form2_iterations: usize,
        with_max_nodes => max_nodes: usize,
        with_objective => objective: ObjectiveConfig,
        with_lrsma => lrsma: LrsmaConfig,
        with_rho => rho: Real,
        with_time_limit => time_limit: Option<Duration>,
        with_parallel => parallel: bool,
        with_certify => certify: CertifyConfig,
        with_maneuver_penalties => maneuver_penalties: crate::search::ManeuverPenalties,
        with_smooth_forward_routes => smooth_forward_routes: bool,
        with_search_seeds => search_seeds: bool,
    }
}
