//! The plan report: the JSON contract of `plan --out FILE.json`, its benchmark metrics, and
//! the words and sentences that say why a path is not feasible.
//!
//! [`PlanReport`] is what every other format is written from ([`super::formats`]) and what
//! `check` reads back ([`crate::io::path_input`]). Its fields are the contract: renaming one
//! breaks users' scripts, so new fields get `#[serde(default)]` and old files keep loading.
//!
//! ```
//! use slimepath::io::{map::load_map, urdf::load_robot};
//! use slimepath::output::PlanReport;
//! use slimepath::planner::{plan, PlannerConfig};
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let (map_file, robot_file) = (root.join("maps/paper-scenario-2.ron"), root.join("robots/point.urdf"));
//! let p = plan(&load_map(&map_file)?, &load_robot(&robot_file)?, &PlannerConfig::default().with_seed(1))?;
//! let report = PlanReport::new(&p, &map_file, &robot_file);
//! assert!(report.feasible && report.failure.is_none());
//! // Samples at most 5 cm apart in arc length, from the start to the goal.
//! assert!(report.samples.windows(2).all(|w| w[1].s - w[0].s <= 0.05));
//! assert_eq!(report.metrics.path_length, report.length);
//! let json = serde_json::to_string(&report).unwrap();
//! assert!(json.contains("\"feasible\":true"));
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::{MAX_SAMPLES, SAMPLE_SPACING};
use crate::certify::{failure_kind, Certificate};
use crate::geometry::curve::{ArcSample, Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::maneuver::{curvature_rates, jump_tolerance, smooth_run_sharpness, CurvatureJump, SharpnessProof};
use crate::planner::{Plan, RunSummary};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The `--out FILE.json` document.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PlanReport {
    /// Certified collision-free AND inside the bounds AND max_curvature ≤ curvature_limit.
    pub feasible: bool,
    /// Certified on the continuous swept footprint.
    pub collision_free: bool,
    /// The swept footprint stays inside the map bounds.
    pub in_bounds: bool,
    /// Arc length, m.
    pub length: Real,
    /// Largest |κ| on the continuous curve, 1/m.
    pub max_curvature: Real,
    /// 1/m; null when unconstrained.
    pub curvature_limit: Option<Real>,
    /// Proven upper bound on |dκ/ds| over the whole curve, 1/m²; null when none is proven (see
    /// `sharpness_proof`): the certifier bounds it only for a robot with a sharpness limit.
    #[serde(default)]
    pub max_sharpness: Option<Real>,
    /// How `max_sharpness` is known: `bound` (the certifier's Bernstein bound), `curvature-jump`
    /// (κ jumps at a knot, listed in `curvature_jumps`: dκ/ds is infinite there) or `unproven`
    /// (a robot without a sharpness limit).
    #[serde(default)]
    pub sharpness_proof: SharpnessProof,
    /// The largest |dκ/ds| at the samples, 1/m²: not a bound (between samples it may be more),
    /// and blind to the jumps.
    #[serde(default)]
    pub max_sharpness_sampled: Real,
    /// The robot's sharpness limit σ_max, 1/m²; null when it has none.
    #[serde(default)]
    pub sharpness_limit: Option<Real>,
    /// κ is continuous along the whole curve: no jump at a knot (a C2 spline's never jumps; a
    /// PCHIP curve, only C1, generally jumps at every inner node).
    #[serde(default)]
    pub curvature_continuous: bool,
    /// Where κ jumps (arc length `s`, m) and by how much (`jump`, 1/m), in order.
    #[serde(default)]
    pub curvature_jumps: Vec<CurvatureJump>,
    /// Proven lower bound on the footprint-to-obstacle distance over the whole continuous path,
    /// m (capped at 2 m; within about 1 % of the true minimum).
    pub min_clearance: Real,
    /// Smallest footprint-to-obstacle distance at the certifier's queries, m: an upper bound on
    /// the true minimum.
    #[serde(default)]
    pub min_clearance_sampled: Real,
    /// Why it is not feasible (`collision`, `curvature`, `collision_and_curvature`,
    /// `out_of_bounds`, `inconclusive`), null when feasible.
    pub failure: Option<String>,
    /// Method name.
    pub method: String,
    /// Seed.
    pub seed: u64,
    /// Iterations over all runs.
    pub iterations: usize,
    /// Objective evaluations over all runs.
    pub evaluations: usize,
    /// Wall time, s.
    pub planning_time_s: Real,
    /// The map file.
    pub map: String,
    /// The robot file.
    pub robot: String,
    /// slimepath version.
    pub version: String,
    /// Padding added around the footprint before planning and certification, m (`--padding`):
    /// `collision_free` and `min_clearance` are for the padded footprint, so the real one
    /// clears every obstacle by at least `min_clearance + padding`.
    #[serde(default)]
    pub padding: Real,
    /// Start position the curve was built from (the map's, or `plan --start`), m. `check` rebuilds
    /// the curve from it and refuses a file that disagrees with the map.
    #[serde(default)]
    pub start: Option<[Real; 2]>,
    /// Goal position the curve was built from, m.
    #[serde(default)]
    pub goal: Option<[Real; 2]>,
    /// Fixed start heading of the curve, rad (null: free).
    #[serde(default)]
    pub start_heading: Option<Real>,
    /// Fixed goal heading of the curve, rad (null: free).
    #[serde(default)]
    pub goal_heading: Option<Real>,
    /// Planner-benchmark metrics under their Bench-MR names.
    pub metrics: Metrics,
    /// The runs behind the plan.
    #[serde(default)]
    pub runs: Vec<RunSummary>,
    /// What the Hybrid-A* route search did, when the default method ran it: `stop` (`found`,
    /// `exhausted`, `expansion-limit`, `time-limit`, `start-blocked`, `goal-unreachable`),
    /// `expansions`, the route's `length` (m) and `time_s`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub route_search: Option<crate::search::SearchSummary>,
    /// The optimised Hermite nodes (start and goal excluded), m.
    pub nodes: Vec<[Real; 2]>,
    /// Knot spacing of the curve through start, nodes and goal (`uniform` or `chord_length`).
    pub knots: Knots,
    /// Slope rule of the curve (`pchip` or `cubic_spline`).
    pub interpolation: Interpolation,
    /// Poses from start to goal, at most 0.05 m apart in arc length, with κ and dκ/ds.
    pub samples: Vec<PlanSample>,
}

/// A pose of a plan's output, sampled by arc length: what the JSON report, the CSV and the
/// other formats write, one per at most 5 cm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlanSample {
    /// Arc length from the start, m.
    pub s: Real,
    /// Position, m.
    pub x: Real,
    /// Position, m.
    pub y: Real,
    /// Heading, rad.
    pub theta: Real,
    /// Signed curvature, 1/m.
    pub kappa: Real,
    /// dκ/ds, 1/m²: analytic, from the cubic segment's first three derivatives
    /// ([`crate::maneuver::segment_curvature_rate`]), not a difference of samples. Where κ
    /// jumps (at a knot of a C1 curve) it is the one-sided value of the segment the sample is
    /// on; the jump itself is listed in the report's `curvature_jumps`. Absent in reports
    /// written before it existed, and read as 0.
    #[serde(default)]
    pub dkappa: Real,
}

impl PlanSample {
    /// The sample of `a` with the curvature rate `dkappa` (1/m²).
    pub fn new(a: &ArcSample, dkappa: Real) -> Self {
        PlanSample { s: a.s, x: a.x, y: a.y, theta: a.theta, kappa: a.kappa, dkappa }
    }
}

/// Bench-MR / OMPL metric names (see `docs/ecosystem.md` §4.2).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Metrics {
    /// A path was returned (always true: the best attempt is returned when none is feasible).
    pub path_found: bool,
    /// The certified path collides.
    pub path_collides: bool,
    /// Wall time, s.
    pub planning_time: Real,
    /// Arc length, m.
    pub path_length: Real,
    /// Analytic maximum curvature, 1/m.
    pub max_curvature: Real,
    /// Σ |κ| Δs over the samples.
    pub normalized_curvature: Real,
    /// Σ |Δθ| / length, rad/m.
    pub aol: Real,
    /// OMPL smoothness Σ (2 (π − angle)/(a + b))² over consecutive sample segments.
    pub smoothness: Real,
    /// Smallest footprint clearance, m.
    pub min_clearing_distance: Real,
    /// Cusps (always 0: paths are forward-only curves).
    pub cusps: usize,
    /// Largest |dκ/ds|, 1/m²: the proven bound when there is one (exact on arcs and clothoid
    /// pieces), infinite (`null`) when κ jumps, else the largest at the samples. Not a
    /// Bench-MR statistic; named after the curvature ones.
    #[serde(default)]
    pub max_curvature_rate: Option<Real>,
    /// Σ |Δκ| over consecutive samples (the total steering travel, 1/m, jumps counted by their
    /// size) divided by the length, 1/m²: the mean |dκ/ds| along the path.
    #[serde(default)]
    pub mean_curvature_rate: Real,
}

/// The curvature-rate metrics of a path: the maximum from its sharpness proof (`proven`, the
/// bound when there is one; `jumps`, whether κ jumps; `sampled`, the largest |dκ/ds| at the
/// samples), and the mean |dκ/ds|: the total variation of the samples' κ within each run (`(κ,
/// run)` in order; a change of run, at a cusp or a turn on the spot, is not driven and not
/// counted) over the length driven (m).
pub(crate) fn curvature_rate_metrics(
    proven: Option<Real>,
    jumps: bool,
    sampled: Real,
    samples: impl Iterator<Item = (Real, usize)>,
    length: Real,
) -> (Option<Real>, Real) {
    let mut variation = 0.0;
    let mut last: Option<(Real, usize)> = None;
    for (kappa, run) in samples {
        if let Some((k, r)) = last {
            if r == run {
                variation += (kappa - k).abs();
            }
        }
        last = Some((kappa, run));
    }
    let max = match (proven, jumps) {
        (Some(bound), _) => Some(bound),
        (None, true) => None,
        (None, false) => Some(sampled),
    };
    (max, if length > 0.0 { variation / length } else { 0.0 })
}

/// The metrics of a path from its output samples and certificate; `time` is the planning time,
/// s. Curvature-based metrics use the samples' analytic κ, turning metrics their headings.
fn metrics(samples: &[PlanSample], cert: &Certificate, time: Real, rate: (Option<Real>, Real)) -> Metrics {
    let mut nc = 0.0;
    let mut turn = 0.0;
    let mut smooth = 0.0;
    for w in samples.windows(2) {
        nc += w[0].kappa.abs() * (w[1].s - w[0].s);
        let mut d = w[1].theta - w[0].theta;
        d = (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        turn += d.abs();
    }
    for w in samples.windows(3) {
        let a = Point::new(w[1].x - w[0].x, w[1].y - w[0].y);
        let b = Point::new(w[2].x - w[1].x, w[2].y - w[1].y);
        let (la, lb) = (a.length(), b.length());
        if la > 0.0 && lb > 0.0 {
            let angle = std::f64::consts::PI - (a.dot(b) / (la * lb)).clamp(-1.0, 1.0).acos();
            let k = 2.0 * (std::f64::consts::PI - angle) / (la + lb);
            smooth += k * k;
        }
    }
    Metrics {
        path_found: true,
        path_collides: !cert.collision_free(),
        planning_time: time,
        path_length: cert.length,
        max_curvature: cert.max_curvature,
        normalized_curvature: nc,
        aol: if cert.length > 0.0 { turn / cert.length } else { 0.0 },
        smoothness: smooth,
        min_clearing_distance: cert.min_clearance,
        cusps: 0,
        max_curvature_rate: rate.0,
        mean_curvature_rate: rate.1,
    }
}

impl PlanReport {
    /// The report of a plan. `map` and `robot` are the files it was planned on, recorded as
    /// given so that the report says where it came from; the samples are taken 0.1 % closer
    /// than [`SAMPLE_SPACING`] so rounding never puts two of them more than 5 cm apart.
    pub fn new(plan: &Plan, map: &Path, robot: &Path) -> Self {
        let arc_samples = output_samples(&plan.curve, SAMPLE_SPACING * 0.999);
        let rates = curvature_rates(&plan.curve, &arc_samples);
        let samples: Vec<PlanSample> = arc_samples.iter().zip(&rates).map(|(a, r)| PlanSample::new(a, *r)).collect();
        let sharpness = smooth_run_sharpness(
            &plan.curve,
            &rates,
            jump_tolerance(plan.curvature_limit),
            plan.certificate.max_sharpness_bound,
        );
        let c = &plan.certificate;
        let time = plan.planning_time.as_secs_f64();
        let rate = curvature_rate_metrics(
            sharpness.max_sharpness,
            !sharpness.jumps.is_empty(),
            sharpness.largest_found,
            samples.iter().map(|s| (s.kappa, 0)),
            c.length,
        );
        PlanReport {
            feasible: c.feasible(),
            collision_free: c.collision_free(),
            in_bounds: c.in_bounds(),
            length: c.length,
            max_curvature: c.max_curvature,
            curvature_limit: plan.curvature_limit,
            max_sharpness: sharpness.max_sharpness,
            sharpness_proof: sharpness.proof,
            max_sharpness_sampled: sharpness.largest_found,
            sharpness_limit: None,
            curvature_continuous: sharpness.jumps.is_empty(),
            curvature_jumps: sharpness.jumps,
            min_clearance: c.min_clearance,
            min_clearance_sampled: c.min_clearance_sampled,
            failure: failure_kind(c).map(str::to_string),
            method: plan.method.clone(),
            seed: plan.seed,
            iterations: plan.iterations,
            evaluations: plan.evaluations,
            planning_time_s: time,
            map: map.display().to_string(),
            robot: robot.display().to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            padding: 0.0,
            start: Some([plan.endpoints.start.x, plan.endpoints.start.y]),
            goal: Some([plan.endpoints.goal.x, plan.endpoints.goal.y]),
            start_heading: plan.endpoints.headings.start,
            goal_heading: plan.endpoints.headings.goal,
            metrics: metrics(&samples, c, time, rate),
            runs: plan.runs.clone(),
            route_search: plan.route_search.clone(),
            nodes: plan.nodes.iter().map(|p| [p.x, p.y]).collect(),
            knots: plan.knots,
            interpolation: plan.interpolation,
            samples,
        }
    }

    /// The report with the robot's sharpness limit σ_max (1/m²) recorded: the plan itself does
    /// not carry the robot's limit, only what its certificate proved.
    pub fn with_sharpness_limit(self, limit: Option<Real>) -> Self {
        PlanReport { sharpness_limit: limit, ..self }
    }
}

/// Samples of `curve` at most `spacing` m apart, or, on a path longer than `spacing` ×
/// [`MAX_SAMPLES`], exactly [`MAX_SAMPLES`] or fewer equally spaced ones: output stays bounded
/// whatever the length, and paths up to 10 km keep the 5 cm contract.
pub fn output_samples(curve: &PathCurve, spacing: Real) -> Vec<ArcSample> {
    // n intervals of length / n give n + 1 samples; ceil() may add one interval for round-off.
    let capped = curve.length() / (MAX_SAMPLES - 2) as Real;
    curve.sample_by_arc_length(if capped.is_finite() { spacing.max(capped) } else { spacing })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::failure_message;
    use crate::geometry::curve::PathCurve;
    use crate::robot::Robot;
    use crate::world::{Bounds, World};

    fn straight() -> (World, Robot, Certificate) {
        let bounds = Bounds { min: Point::new(-10.0, -10.0), max: Point::new(10.0, 10.0) };
        let world = World::new(bounds, vec![]).unwrap();
        let robot = Robot::paper_point();
        let curve = PathCurve::new(
            &[Point::new(-5.0, 0.0), Point::new(5.0, 0.0)],
            Knots::Uniform,
            Interpolation::Pchip,
            Default::default(),
        )
        .unwrap();
        let cert = crate::certify::certify(&curve, &world, &robot, &Default::default());
        assert!(cert.feasible());
        (world, robot, cert)
    }

    /// "not feasible: " used to be printed with nothing after it when the bounds check was
    /// inconclusive (in_bounds false, no violation).
    #[test]
    fn every_infeasible_certificate_has_a_reason() {
        let (world, robot, cert) = straight();
        let limit = robot.max_curvature;
        assert_eq!(failure_message(&cert, limit, &world), "");
        use crate::certify::{Verdict, Why};
        let bounds =
            Certificate { bounds: Verdict::Unproven { why: Why::SubdivisionBudget { s: 0.0 } }, ..cert.clone() };
        assert!(failure_message(&bounds, limit, &world).contains("map bounds could not be proven"));
        let collision =
            Certificate { collision: Verdict::Unproven { why: Why::StepBudget { s: 0.0 } }, ..cert.clone() };
        assert!(failure_message(&collision, limit, &world).contains("collision-freedom could not be proven"));
        let curvature = Verdict::Unproven { why: Why::LooseBound { bound: 1.2 } };
        let bound_only = Certificate { curvature, max_curvature: 0.5, max_curvature_bound: 1.2, ..cert.clone() };
        let m = failure_message(&bound_only, Some(1.0), &world);
        assert!(m.contains("proven upper bound 1.2000 1/m is above the limit 1.0000"), "{m}");
        // A sharpness failure alone: a curvature failure by kind, with its own sentence.
        let at = crate::certify::At::Arc { s: 2.5 };
        let jump = Certificate { sharpness: Verdict::Violated { at, by: Real::INFINITY }, ..cert.clone() };
        assert_eq!(failure_kind(&jump), Some("curvature"));
        assert!(failure_message(&jump, limit, &world).contains("curvature jumps 2.500 m from the start"));
        let fast = Certificate {
            sharpness: Verdict::Violated { at, by: 0.25 },
            max_sharpness: Some(0.75),
            max_sharpness_bound: Some(0.75),
            ..cert.clone()
        };
        let m = failure_message(&fast, limit, &world);
        assert!(m.contains("reaches 0.7500 1/m² 2.500 m from the start") && m.contains("0.2500 1/m² above"), "{m}");
    }

    /// Output samples keep the 5 cm spacing on short paths and are capped on long ones.
    #[test]
    fn output_samples_are_capped_on_long_paths() {
        let line = |l: Real| {
            PathCurve::new(
                &[Point::new(0.0, 0.0), Point::new(l, 0.0)],
                Knots::Uniform,
                Interpolation::Pchip,
                Default::default(),
            )
            .unwrap()
        };
        let short = output_samples(&line(30.0), SAMPLE_SPACING * 0.999);
        assert_eq!(short.len(), 602);
        assert!(short.windows(2).all(|w| w[1].s - w[0].s <= SAMPLE_SPACING));
        for l in [10_000.0, 2e6, 2e7] {
            let long = output_samples(&line(l), SAMPLE_SPACING * 0.999);
            assert!(long.len() <= MAX_SAMPLES && long.len() >= MAX_SAMPLES - 2, "{l}: {}", long.len());
            assert!((long.last().unwrap().s - l).abs() < 1e-6 * l);
        }
    }
}
