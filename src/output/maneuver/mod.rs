//! Output of plans that reverse and turn on the spot ([`crate::maneuver::ManeuverPlan`]): the
//! JSON report with its segments, CSV with `direction` and `segment` columns, `nav_msgs/Path`
//! with the body orientation on every pose, and GeoJSON with the direction of every vertex.
//!
//! The JSON report records each segment exactly (a smooth curve's nodes, knots, slope rule and
//! end poses; the search's arcs; a turn's pose and angle), so `check` rebuilds and certifies the
//! very curves that were planned ([`check_report`]). The sample formats are certified as the
//! directed poses they list ([`crate::maneuver::certify_directed`]).

mod read;
mod svg;

// The segment record and its re-certification live beside `certify_directed`, below this layer.
pub use crate::maneuver::{check_segments, SegmentReport, SegmentVerdict};
pub use read::{read_directed, DirectedFile};
pub use svg::{maneuver_profile_svg, maneuver_svg};

use crate::geometry::Real;
use crate::maneuver::{
    arc_run_sharpness, jump_tolerance, smooth_run_sharpness, Capabilities, CurvatureJump, ManeuverPlan, ManeuverSample,
    PlannedSegment, SegmentCurve, SharpnessProof,
};
use crate::search::SearchSummary;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::Path;

/// The `--out FILE.json` document of a plan with cusps or turns on the spot.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ManeuverReport {
    /// Every segment certified.
    pub feasible: bool,
    /// Length driven, m.
    pub length: Real,
    /// Length driven in reverse, m.
    pub reverse_length: Real,
    /// Changes of gear (Bench-MR's `cusps`).
    pub cusps: usize,
    /// Angle turned on the spot, rad.
    pub rotation: Real,
    /// 1/m.
    pub curvature_limit: Option<Real>,
    /// Proven upper bound on |dκ/ds| within the runs, 1/m²: exact on arcs, lines and clothoid
    /// pieces (the largest |sharpness| of a piece), the certifier's bound on a smooth curve of a
    /// robot with a sharpness limit; null when a run's κ jumps (dκ/ds is infinite there: see
    /// `curvature_jumps`) or a smooth curve's rate is not proven (no limit to prove it for). A
    /// change of κ at a stop is not driven and not counted.
    #[serde(default)]
    pub max_sharpness: Option<Real>,
    /// How `max_sharpness` is known: `exact`, `bound`, `curvature-jump` or `unproven`.
    #[serde(default)]
    pub sharpness_proof: SharpnessProof,
    /// The largest |dκ/ds| at the samples, 1/m²: not a bound on a smooth curve, and blind to
    /// jumps.
    #[serde(default)]
    pub max_sharpness_sampled: Real,
    /// The robot's sharpness limit σ_max, 1/m²; null when it has none.
    #[serde(default)]
    pub sharpness_limit: Option<Real>,
    /// κ is continuous within every run (at a stop it may change).
    #[serde(default)]
    pub curvature_continuous: bool,
    /// Where κ jumps within a run: arc length `s` from the start (m), `jump` (1/m) and
    /// `segment`.
    #[serde(default)]
    pub curvature_jumps: Vec<CurvatureJump>,
    /// Where the robot stops, so κ may change without driving: every cusp and turn on the spot,
    /// at the arc length driven before it (m).
    #[serde(default)]
    pub stops: Vec<Stop>,
    /// What the robot was allowed.
    pub capabilities: Capabilities,
    /// Method name.
    pub method: String,
    /// Seed.
    pub seed: u64,
    /// Wall time, s.
    pub planning_time_s: Real,
    /// The map file.
    pub map: String,
    /// The robot file.
    pub robot: String,
    /// slimepath version.
    pub version: String,
    /// Footprint padding, m.
    pub padding: Real,
    /// Start position, m.
    pub start: [Real; 2],
    /// Goal position, m.
    pub goal: [Real; 2],
    /// Fixed start body heading, rad.
    pub start_heading: Option<Real>,
    /// Fixed goal body heading, rad.
    pub goal_heading: Option<Real>,
    /// What the search did.
    pub route_search: SearchSummary,
    /// Planner-benchmark metrics under their Bench-MR names, where they apply.
    #[serde(default)]
    pub metrics: ManeuverMetrics,
    /// The segments, in driving order.
    pub segments: Vec<SegmentReport>,
    /// Body poses, at most 5 cm apart while driving, with `direction` and `segment`.
    pub samples: Vec<ManeuverSample>,
}

/// A place where the robot stops in a [`ManeuverReport`], so its curvature may change standing
/// still.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stop {
    /// Arc length driven before the stop, m.
    pub s: Real,
    /// `cusp` (a change of gear) or `rotation` (a turn on the spot).
    pub kind: StopKind,
    /// The segment that starts at the stop (a rotation's own index).
    pub segment: usize,
}

/// What a [`Stop`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopKind {
    /// The gear changes between two runs.
    Cusp,
    /// A turn on the spot.
    Rotation,
}

/// The Bench-MR metrics of a segmented plan that its report can state (see `docs/ecosystem.md`
/// §4.2): no clearance (the runs' proofs of clearance give no distance) and no OMPL
/// smoothness. Sums run over the driven samples within each run, never across a stop.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ManeuverMetrics {
    /// A path was returned.
    pub path_found: bool,
    /// Wall time, s.
    pub planning_time: Real,
    /// Length driven, m.
    pub path_length: Real,
    /// Largest |κ| on the runs, 1/m (exact on arcs; the certified value on smooth curves).
    pub max_curvature: Real,
    /// Σ |κ| Δs over the samples, 1/m · m.
    pub normalized_curvature: Real,
    /// Σ |Δθ| within runs / length, rad/m.
    pub aol: Real,
    /// Changes of gear.
    pub cusps: usize,
    /// Largest |dκ/ds|, 1/m²: the proven bound when there is one, `null` (infinite) when κ
    /// jumps within a run, else the largest at the samples.
    pub max_curvature_rate: Option<Real>,
    /// Σ |Δκ| within runs (jumps counted by their size) / length, 1/m²: the mean |dκ/ds|.
    pub mean_curvature_rate: Real,
}

/// Output sample spacing, m (as for forward plans).
const SPACING: Real = 0.05 * 0.999;

/// What a plan's runs prove about dκ/ds, its jumps and its stops, for the report.
struct Sharpness {
    max: Option<Real>,
    proof: SharpnessProof,
    jumps: Vec<CurvatureJump>,
    stops: Vec<Stop>,
}

/// Every run's dκ/ds (exact on arcs, the certifier's bound on smooth curves of a robot with a
/// sharpness limit, else unproven; jumps placed by their arc length from the start of the
/// plan), and the stops between runs.
fn sharpness_of(plan: &ManeuverPlan, tolerance: Real) -> Sharpness {
    let mut out = Sharpness { max: Some(0.0), proof: SharpnessProof::Exact, jumps: Vec::new(), stops: Vec::new() };
    let mut s0 = 0.0;
    let mut last_gear: Option<i8> = None;
    for (i, seg) in plan.segments.iter().enumerate() {
        let run = match seg {
            PlannedSegment::Spin { .. } => {
                out.stops.push(Stop { s: s0, kind: StopKind::Rotation, segment: i });
                continue;
            }
            PlannedSegment::Drive { curve: SegmentCurve::Arcs { path, .. }, .. } => arc_run_sharpness(path, tolerance),
            PlannedSegment::Drive { curve: SegmentCurve::Smooth(p), .. } => {
                smooth_run_sharpness(&p.curve, &[], tolerance, p.certificate.max_sharpness_bound)
            }
        };
        // A change of gear right after another run (not after a turn, which is its own stop).
        let after_a_run = i > 0 && matches!(plan.segments[i - 1], PlannedSegment::Drive { .. });
        if after_a_run && last_gear.is_some_and(|g| g != seg.direction()) {
            out.stops.push(Stop { s: s0, kind: StopKind::Cusp, segment: i });
        }
        last_gear = Some(seg.direction());
        out.proof = out.proof.and(run.proof);
        out.max = match (out.max, run.max_sharpness) {
            (Some(a), Some(b)) => Some(a.max(b)),
            _ => None,
        };
        out.jumps.extend(run.jumps.iter().map(|j| CurvatureJump { s: s0 + j.s, segment: Some(i), ..*j }));
        s0 += seg.length();
    }
    out
}

/// The Bench-MR metrics of `plan` from its `samples` and its proven sharpness.
fn maneuver_metrics(plan: &ManeuverPlan, samples: &[ManeuverSample], sharpness: &Sharpness) -> ManeuverMetrics {
    let driven = |w: &&[ManeuverSample]| w[0].segment == w[1].segment && w[0].direction != 0;
    let (mut nc, mut turn) = (0.0, 0.0);
    for w in samples.windows(2).filter(driven) {
        nc += w[0].kappa.abs() * (w[1].s - w[0].s);
        turn += crate::search::angle_between(w[0].theta, w[1].theta).abs();
    }
    let length = plan.length();
    let sampled = samples.iter().map(|s| s.dkappa.abs()).fold(0.0, Real::max);
    let (max_curvature_rate, mean_curvature_rate) = crate::output::report::curvature_rate_metrics(
        sharpness.max,
        !sharpness.jumps.is_empty(),
        sampled,
        samples.iter().filter(|s| s.direction != 0).map(|s| (s.kappa, s.segment)),
        length,
    );
    let max_curvature = plan
        .segments
        .iter()
        .map(|seg| match seg {
            PlannedSegment::Drive { curve: SegmentCurve::Arcs { path, .. }, .. } => path.max_curvature(),
            PlannedSegment::Drive { curve: SegmentCurve::Smooth(p), .. } => p.certificate.max_curvature,
            PlannedSegment::Spin { .. } => 0.0,
        })
        .fold(0.0, Real::max);
    ManeuverMetrics {
        path_found: true,
        planning_time: plan.planning_time.as_secs_f64(),
        path_length: length,
        max_curvature,
        normalized_curvature: nc,
        aol: if length > 0.0 { turn / length } else { 0.0 },
        cusps: plan.cusps(),
        max_curvature_rate,
        mean_curvature_rate,
    }
}

/// `check` of a report: its segments rebuilt exactly and certified for `robot` between the
/// report's own start and goal, with [`check_segments`] (see there).
pub fn check_report(
    report: &ManeuverReport,
    world: &crate::world::World,
    robot: &crate::robot::Robot,
    config: &crate::certify::CertifyConfig,
) -> Vec<SegmentVerdict> {
    let ends = crate::task::Endpoints {
        start: crate::geometry::Point::new(report.start[0], report.start[1]),
        goal: crate::geometry::Point::new(report.goal[0], report.goal[1]),
        headings: crate::geometry::curve::EndHeadings { start: report.start_heading, goal: report.goal_heading },
    };
    check_segments(&report.segments, &ends, world, robot, config)
}

impl ManeuverReport {
    /// The report of `plan`; `start`/`goal` are the task's positions and fixed body headings.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        plan: &ManeuverPlan,
        capabilities: Capabilities,
        curvature_limit: Option<Real>,
        seed: u64,
        map: &Path,
        robot: &Path,
        padding: Real,
        endpoints: &crate::task::Endpoints,
    ) -> Self {
        let samples = plan.samples(SPACING);
        let sharpness = sharpness_of(plan, jump_tolerance(curvature_limit));
        ManeuverReport {
            feasible: plan.feasible(),
            length: plan.length(),
            reverse_length: plan.reverse_length(),
            cusps: plan.cusps(),
            rotation: plan.spin_angle(),
            curvature_limit,
            max_sharpness: sharpness
                .max
                .filter(|_| matches!(sharpness.proof, SharpnessProof::Exact | SharpnessProof::Bound)),
            sharpness_proof: sharpness.proof,
            max_sharpness_sampled: samples.iter().map(|s| s.dkappa.abs()).fold(0.0, Real::max),
            sharpness_limit: None,
            curvature_continuous: sharpness.jumps.is_empty(),
            curvature_jumps: sharpness.jumps.clone(),
            stops: sharpness.stops.clone(),
            metrics: maneuver_metrics(plan, &samples, &sharpness),
            capabilities,
            method: "slimepath-maneuvers".into(),
            seed,
            planning_time_s: plan.planning_time.as_secs_f64(),
            map: map.display().to_string(),
            robot: robot.display().to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            padding,
            start: [endpoints.start.x, endpoints.start.y],
            goal: [endpoints.goal.x, endpoints.goal.y],
            start_heading: endpoints.headings.start,
            goal_heading: endpoints.headings.goal,
            route_search: plan.route_search.clone(),
            segments: plan.segments.iter().map(segment_report).collect(),
            samples,
        }
    }

    /// The report with the robot's sharpness limit σ_max (1/m²) recorded.
    pub fn with_sharpness_limit(self, limit: Option<Real>) -> Self {
        ManeuverReport { sharpness_limit: limit, ..self }
    }
}

fn segment_report(seg: &PlannedSegment) -> SegmentReport {
    let direction = seg.direction();
    match seg {
        PlannedSegment::Drive { curve: SegmentCurve::Smooth(plan), .. } => SegmentReport::Curve {
            direction,
            feasible: plan.feasible(),
            length: plan.certificate.length,
            max_curvature: plan.certificate.max_curvature,
            start: [plan.endpoints.start.x, plan.endpoints.start.y],
            goal: [plan.endpoints.goal.x, plan.endpoints.goal.y],
            start_heading: plan.endpoints.headings.start.unwrap_or(0.0),
            goal_heading: plan.endpoints.headings.goal.unwrap_or(0.0),
            nodes: plan.nodes.iter().map(|p| [p.x, p.y]).collect(),
            knots: plan.knots,
            interpolation: plan.interpolation,
        },
        PlannedSegment::Drive { curve: SegmentCurve::Arcs { path, clear }, .. } => SegmentReport::Arcs {
            direction,
            feasible: *clear,
            length: path.length(),
            start: [path.start.x, path.start.y, path.start.theta],
            pieces: path.pieces.clone(),
        },
        PlannedSegment::Spin { at, angle, clear } => {
            SegmentReport::Rotation { feasible: *clear, at: [at.x, at.y, at.theta], angle: *angle }
        }
    }
}

/// Samples as CSV: `s,x,y,theta,kappa,direction,segment,dkappa` (m, rad, 1/m, 1/m²; `theta`
/// the body heading, `kappa` and `dkappa` along the direction of travel, `direction` +1
/// forward, −1 reverse, 0 turning on the spot). `dkappa` came last, so the columns that were
/// there before it kept their places.
pub fn maneuver_csv(samples: &[ManeuverSample]) -> String {
    let mut out = String::from("s,x,y,theta,kappa,direction,segment,dkappa\n");
    for s in samples {
        let _ =
            writeln!(out, "{},{},{},{},{},{},{},{}", s.s, s.x, s.y, s.theta, s.kappa, s.direction, s.segment, s.dkappa);
    }
    out
}

/// The plan as a `nav_msgs/Path` (see [`crate::output::nav_path_yaml`]), every pose
/// carrying the *body* orientation: reversing poses face against the direction of travel, as
/// Nav2's controllers expect from a Smac plan that reverses.
pub fn maneuver_nav_path_yaml(report: &ManeuverReport, frame_id: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# slimepath {}: feasible {}, length {:.3} m ({:.3} m reversing), {} cusps, {:.3} rad turned on the spot",
        report.version, report.feasible, report.length, report.reverse_length, report.cusps, report.rotation
    );
    crate::output::formats::write_nav_poses(&mut out, frame_id, report.samples.iter().map(|s| (s.x, s.y, s.theta)));
    out
}

/// The plan as a GeoJSON `Feature` (map-frame metres, see [`crate::output::geojson`]) whose
/// properties carry the verdict and, per vertex, the body heading, the direction and the
/// segment.
pub fn maneuver_geojson(report: &ManeuverReport) -> serde_json::Value {
    let coordinates: Vec<[Real; 2]> = report.samples.iter().map(|s| [s.x, s.y]).collect();
    serde_json::json!({
        "type": "Feature",
        "geometry": {"type": "LineString", "coordinates": coordinates},
        "properties": {
            "feasible": report.feasible,
            "length_m": report.length,
            "reverse_length_m": report.reverse_length,
            "cusps": report.cusps,
            "rotation_rad": report.rotation,
            "curvature_limit_per_m": report.curvature_limit,
            "max_sharpness_per_m2": report.max_sharpness,
            "sharpness_proof": report.sharpness_proof,
            "sharpness_limit_per_m2": report.sharpness_limit,
            "curvature_continuous": report.curvature_continuous,
            "padding_m": report.padding,
            "start": report.start,
            "goal": report.goal,
            "start_heading_rad": report.start_heading,
            "goal_heading_rad": report.goal_heading,
            "map": report.map,
            "robot": report.robot,
            "heading_rad": report.samples.iter().map(|s| s.theta).collect::<Vec<_>>(),
            "curvature_per_m": report.samples.iter().map(|s| s.kappa).collect::<Vec<_>>(),
            "direction": report.samples.iter().map(|s| s.direction).collect::<Vec<_>>(),
            "segment": report.samples.iter().map(|s| s.segment).collect::<Vec<_>>(),
            "curvature_rate_per_m2": report.samples.iter().map(|s| s.dkappa).collect::<Vec<_>>(),
        }
    })
}
