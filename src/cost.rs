//! The objective of paper-spec §4, generalised to footprints.
//!
//! - **f1**: length of the sampled polyline, m.
//! - **f2**: the collision term. The footprint is posed at each sample, heading along the
//!   tangent, and parry measures how deep it reaches into each obstacle part. Depth is
//!   normalised by the obstacle's [`scale`](crate::world::Obstacle::scale) (the radius for a
//!   circle), averaged over samples and summed over parts. For a point robot among circles this
//!   is exactly the paper's `Σ_k (1/n) Σ_j max(0, 1 − |q_j − c_k|/r_k)`.
//! - **f3**: the curvature excess `max(0, κ_max − κ_limit)`, 1/m.
//! - Form 1 = η1 f1 + η2 f2; form 2 = form 1 + η3 f3.
//!
//! Two collision terms are available ([`CollisionTerm`]):
//! - [`CollisionTerm::PaperSamples`]: the paper's, literal. It looks only at the samples, and
//!   optimizers exploit that: their best paths slip between samples through obstacles.
//! - [`CollisionTerm::Swept`] (the default for planning): each sample's footprint is inflated by
//!   half the motion to its neighbours, `μ_j = ½ ℓ_j (1 + R|κ_j|) + ℓ_j² |κ_j| / 8` (ℓ_j: the
//!   longer adjacent chord, R: footprint circumradius, the last term the chord's sagitta). If
//!   every inflated sample is clear, the motion between samples is clear too (each point of it
//!   is within half the motion of one end), so optimizing this term cannot tunnel. A sparse span
//!   is penalised for its sparseness, which also pushes samples to spread evenly. The continuous
//!   certificate ([`crate::certify`]) remains the judge. The swept term is summed over samples,
//!   not averaged, so that it acts as a near-hard constraint.

use crate::geometry::curve::{Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Pose, Real};
use crate::robot::Robot;
use crate::world::World;
use parry2d_f64::math::Rot2;
use serde::{Deserialize, Serialize};

/// Which collision term f2 uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CollisionTerm {
    /// The paper's per-sample violation (can be tunnelled; for reproduction).
    PaperSamples,
    /// Samples inflated by half the motion to their neighbours (cannot be tunnelled).
    #[default]
    Swept,
    /// For a point robot (or a disc centred on `base_link`, as a point inflated by its radius),
    /// the chords between samples inflated by their sagitta: much tighter than
    /// [`CollisionTerm::Swept`] and still tunnel-proof, but it relies on dense samples
    /// (slimepath's refinement uses it). Other footprints fall back to [`CollisionTerm::Swept`].
    Chord,
}

/// Form 1 (no curvature term) or form 2 (curvature constrained).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Form {
    /// η1 f1 + η2 f2.
    #[default]
    One,
    /// η1 f1 + η2 f2 + η3 f3.
    Two,
}

/// How f3 measures a curvature-limit violation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurvaturePenalty {
    /// The paper's `max(0, κ_max − κ_limit)`.
    #[default]
    Max,
    /// The maximum excess plus the excess integrated over arc length. The paper's max-only term
    /// is flat in every direction but the one that lowers the single worst sample, which stalls
    /// local search; the integral gives every violating stretch a slope.
    Integral,
}

/// Objective settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObjectiveConfig {
    /// Number of samples n_s (endpoints included), default 100 as in the paper.
    pub samples: usize,
    /// Knot spacing.
    pub knots: Knots,
    /// Slope rule.
    pub interpolation: Interpolation,
    /// Collision term.
    pub collision: CollisionTerm,
    /// Objective form used as the optimizer's fitness.
    pub form: Form,
    /// Weights η1, η2, η3.
    pub weights: [Real; 3],
    /// Also test curvature on both sides of every knot, where PCHIP's curvature jumps
    /// (off for the paper's literal objective, which looks only at samples).
    pub curvature_at_knots: bool,
    /// Extra clearance, m, demanded by the swept term (a safety margin).
    pub clearance_margin: Real,
    /// f3 measures the excess over `curvature_safety × limit` (1 = the limit itself; slightly
    /// below 1 leaves room for what the samples do not see).
    pub curvature_safety: Real,
    /// How the curvature excess is measured.
    pub curvature_penalty: CurvaturePenalty,
}

impl Default for ObjectiveConfig {
    fn default() -> Self {
        ObjectiveConfig {
            samples: 100,
            knots: Knots::Uniform,
            interpolation: Interpolation::Pchip,
            collision: CollisionTerm::Swept,
            form: Form::One,
            weights: [1.0, 1000.0, 1000.0],
            curvature_at_knots: true,
            clearance_margin: 0.0,
            // The limit holds everywhere only if the samples keep a little below it.
            curvature_safety: 0.995,
            curvature_penalty: CurvaturePenalty::Max,
        }
    }
}

impl ObjectiveConfig {
    /// The paper's literal objective (paper-spec §4): 100 samples, sample-only f2.
    pub fn paper() -> Self {
        ObjectiveConfig {
            collision: CollisionTerm::PaperSamples,
            curvature_at_knots: false,
            curvature_safety: 1.0,
            ..Self::default()
        }
    }
}

/// The terms of one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Breakdown {
    /// Sampled length, m.
    pub f1: Real,
    /// Collision term.
    pub f2: Real,
    /// Curvature excess, 1/m.
    pub f3: Real,
    /// Largest |κ| at the samples (and knots, when enabled), 1/m.
    pub max_curvature: Real,
    /// η1 f1 + η2 f2.
    pub form1: Real,
    /// η1 f1 + η2 f2 + η3 f3.
    pub form2: Real,
}

impl Breakdown {
    /// The value of the configured form.
    pub fn fitness(&self, form: Form) -> Real {
        match form {
            Form::One => self.form1,
            Form::Two => self.form2,
        }
    }
}

/// Reusable buffers for one evaluation (one per thread).
#[derive(Debug, Default, Clone)]
pub struct Scratch {
    points: Vec<Point>,
    curve: PathCurve,
    samples: Vec<(Point, Point, Real)>,
}

/// The pose at `p` heading along the unit `tangent`, without trigonometry.
#[inline]
fn frame(p: Point, tangent: Point) -> Pose {
    Pose::from_parts(p, Rot2::from_cos_sin_unchecked(tangent.x, tangent.y))
}

/// The endpoints the objective keeps fixed (defined in [`crate::task`]).
pub use crate::task::Endpoints;

/// Evaluates decision vectors (interleaved node coordinates) against a world and robot.
#[derive(Debug, Clone, Copy)]
pub struct Objective<'a> {
    /// The world.
    pub world: &'a World,
    /// The robot.
    pub robot: &'a Robot,
    /// Start, goal, headings.
    pub endpoints: Endpoints,
    /// Settings.
    pub config: ObjectiveConfig,
}

impl<'a> Objective<'a> {
    /// Builds the curve for `nodes` (interleaved x1, y1, …) into `scratch`, returning it.
    ///
    /// Non-finite nodes give a curve error; callers clamp nodes to the bounds first.
    pub fn curve<'s>(&self, nodes: &[Real], scratch: &'s mut Scratch) -> Option<&'s PathCurve> {
        scratch.points.clear();
        scratch.points.push(self.endpoints.start);
        scratch.points.extend(nodes.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
        scratch.points.push(self.endpoints.goal);
        let cfg = &self.config;
        scratch.curve.rebuild(&scratch.points, cfg.knots, cfg.interpolation, self.endpoints.headings).ok()?;
        Some(&scratch.curve)
    }

    /// Evaluates `nodes`. Allocation-free once `scratch` has grown to size.
    pub fn evaluate(&self, nodes: &[Real], scratch: &mut Scratch) -> Breakdown {
        self.evaluate_impl(nodes, scratch, None)
    }

    /// Evaluates only the part of the curve of `nodes` made of the segments `segments`, with
    /// `samples` samples on it (instead of [`ObjectiveConfig::samples`] on the whole curve):
    /// f1 is that part's length and f2 and f3 count only its samples (and its knots).
    ///
    /// A refinement that moves only a few nodes of a long path compares candidates on the
    /// segments they change: with PCHIP, moving node i changes only the four segments around
    /// it, so this is exact there and costs a fraction of a whole evaluation. Over all
    /// segments with `samples` = `config.samples` it equals [`evaluate`](Self::evaluate).
    pub fn evaluate_segments(
        &self,
        nodes: &[Real],
        scratch: &mut Scratch,
        segments: std::ops::Range<usize>,
        samples: usize,
    ) -> Breakdown {
        self.evaluate_impl(nodes, scratch, Some((segments, samples)))
    }

    fn evaluate_impl(
        &self,
        nodes: &[Real],
        scratch: &mut Scratch,
        window: Option<(std::ops::Range<usize>, usize)>,
    ) -> Breakdown {
        let bad = Breakdown {
            f1: Real::INFINITY,
            f2: Real::INFINITY,
            f3: Real::INFINITY,
            max_curvature: Real::INFINITY,
            form1: Real::INFINITY,
            form2: Real::INFINITY,
        };
        if self.curve(nodes, scratch).is_none() {
            return bad;
        }
        let cfg = &self.config;
        let Scratch { curve, samples, .. } = scratch;
        let nseg = curve.segments().len();
        let (range, n) = match window {
            Some((r, n)) => (r.start.min(nseg)..r.end.min(nseg), n.max(2)),
            None => (0..nseg, cfg.samples.max(2)),
        };
        samples.clear();
        curve.for_each_frame_in(range.clone(), n, |p, tangent, kappa| samples.push((p, tangent, kappa)));

        let mut f1 = 0.0;
        let mut kmax: Real = 0.0;
        for w in samples.windows(2) {
            f1 += (w[1].0 - w[0].0).length();
        }
        for s in samples.iter() {
            kmax = kmax.max(s.2.abs());
        }
        if cfg.curvature_at_knots {
            // PCHIP's curvature jumps at knots, and a knot where both slopes vanish is a corner
            // (zero speed, undefined curvature) that the paper's formula reads as κ = 0.
            for s in &curve.segments()[range] {
                for u in [0.0, 1.0] {
                    let k = if s.du(u).length_squared() <= 1e-18 { 1e6 } else { s.curvature(u).abs() };
                    kmax = kmax.max(k);
                }
            }
        }
        let fp = &self.robot.footprint;
        let obstacles = self.world.obstacles();
        let mut f2 = 0.0;
        match cfg.collision {
            CollisionTerm::PaperSamples => {
                for &(p, tangent, _) in samples.iter() {
                    self.world.for_each_penetration(fp, &frame(p, tangent), 0.0, |part, depth| {
                        f2 += depth / obstacles[part.obstacle].scale;
                    });
                }
            }
            CollisionTerm::Chord if fp.is_point() || fp.centered_disc_radius().is_some() => {
                // A disc centred on base_link sweeps like a point inflated by its radius: its
                // heading does not matter, so no rotation margin is needed.
                let radius = fp.centered_disc_radius().unwrap_or(0.0);
                // A point robot sweeps the curve itself: between two samples it stays within
                // the chord's sagitta ℓ²κ/8 of the chord, so the chord inflated by that much
                // must be clear. κ is the larger of the end values and the robot's limit (which
                // a feasible path never exceeds between samples either), with 50 % slack and
                // 1 mm more. Far tighter than half the sample spacing, which a footprint needs
                // for its rotation.
                let k_floor = self.robot.max_curvature.unwrap_or(0.0);
                for w in samples.windows(2) {
                    let ((a, _, ka), (b, _, kb)) = (w[0], w[1]);
                    let l = (b - a).length();
                    let k = ka.abs().max(kb.abs()).max(k_floor);
                    let margin = radius + 1.5 * l * l * k / 8.0 + 1e-3 + cfg.clearance_margin;
                    self.world.for_each_segment_penetration(a, b, margin, |part, depth| {
                        f2 += depth / obstacles[part.obstacle].scale;
                    });
                }
            }
            CollisionTerm::Swept | CollisionTerm::Chord => {
                let r = fp.circumradius();
                for j in 0..samples.len() {
                    let (p, tangent, kappa) = samples[j];
                    let prev = if j > 0 { (p - samples[j - 1].0).length() } else { 0.0 };
                    let next = if j + 1 < samples.len() { (samples[j + 1].0 - p).length() } else { 0.0 };
                    let l = prev.max(next);
                    let k = kappa.abs();
                    let margin = 0.5 * l * (1.0 + r * k) + l * l * k / 8.0 + cfg.clearance_margin;
                    self.world.for_each_penetration(fp, &frame(p, tangent), margin, |part, depth| {
                        f2 += depth / obstacles[part.obstacle].scale;
                    });
                }
            }
        }
        // The paper averages over samples; the swept term sums. An average makes each sample's
        // penalty shrink as samples are added, so a path grazing through the zero-width gap
        // between touching circles costs almost nothing and optimizers take it.
        if cfg.collision == CollisionTerm::PaperSamples {
            f2 /= n as Real;
        }
        let f3 = match self.robot.max_curvature {
            Some(limit) => {
                let limit = limit * cfg.curvature_safety;
                let mut f3 = (kmax - limit).max(0.0);
                if cfg.curvature_penalty == CurvaturePenalty::Integral && f3 > 0.0 {
                    for j in 0..samples.len() {
                        let excess = samples[j].2.abs() - limit;
                        if excess > 0.0 {
                            let prev = if j > 0 { (samples[j].0 - samples[j - 1].0).length() } else { 0.0 };
                            let next =
                                if j + 1 < samples.len() { (samples[j + 1].0 - samples[j].0).length() } else { 0.0 };
                            f3 += excess * 0.5 * (prev + next);
                        }
                    }
                }
                f3
            }
            None => 0.0,
        };
        let [e1, e2, e3] = cfg.weights;
        let form1 = e1 * f1 + e2 * f2;
        Breakdown { f1, f2, f3, max_curvature: kmax, form1, form2: form1 + e3 * f3 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::EndHeadings;
    use crate::geometry::Vector;
    use crate::world::{Bounds, ObstacleShape};

    fn scenario(which: u8) -> World {
        let mut circles = Vec::new();
        if which == 1 {
            let cols: [(Real, [Real; 5]); 5] = [
                (-5.9, [-2.4, -0.4, -6.3, -4.3, -8.3]),
                (-2.7, [6.6, 8.6, 2.6, 4.6, 0.7]),
                (0.7, [-2.4, -0.4, -4.3, -6.3, -8.3]),
                (4.5, [6.2, 8.2, 2.3, 4.3, 0.3]),
                (7.7, [-2.1, -0.1, -6.0, -4.0, -8.0]),
            ];
            for (x, ys) in cols {
                for y in ys {
                    circles.push(ObstacleShape::Circle { center: [x, y], radius: 1.0 });
                }
            }
        } else {
            for (x, y, r) in [
                (-5.8, 5.6, 3.0),
                (5.9, -6.4, 3.0),
                (0.1, -0.5, 3.0),
                (-5.8, -6.2, 3.0),
                (6.2, 6.4, 3.0),
                (6.8, -0.3, 2.0),
                (-5.7, -0.1, 2.0),
                (0.4, 5.7, 2.0),
                (0.4, -6.6, 2.0),
            ] {
                circles.push(ObstacleShape::Circle { center: [x, y], radius: r });
            }
        }
        World::new(Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) }, circles).unwrap()
    }

    /// paper-spec §4 test vectors, to 6 decimals.
    #[test]
    fn paper_test_vectors() {
        let robot = Robot::paper_point();
        let rows: [([Real; 6], u8, Knots, [Real; 6]); 5] = [
            (
                [-6., 3., 0., -2., 5., -5.],
                1,
                Knots::Uniform,
                [28.855174, 0.074865, 0.086767, 103.720051, 103.720051, 0.0],
            ),
            (
                [-6., 3., 0., -2., 5., -5.],
                1,
                Knots::ChordLength,
                [28.862707, 0.068978, 0.097085, 97.840216, 97.840216, 0.0],
            ),
            (
                [-6., 3., 0., -2., 5., -5.],
                2,
                Knots::Uniform,
                [28.855174, 0.213946, 0.086767, 242.801566, 242.801566, 0.0],
            ),
            (
                [-2., 8., 2., -8., 6., 6.],
                1,
                Knots::Uniform,
                [56.629401, 0.098804, 4.821568, 155.433203, 3977.001401, 0.0],
            ),
            (
                [-2., 8., 2., -8., 6., 6.],
                2,
                Knots::ChordLength,
                [56.713027, 0.176915, 5.812927, 233.628118, 5046.554823, 0.0],
            ),
        ];
        for (x, s, knots, e) in rows {
            let world = scenario(s);
            let obj = Objective {
                world: &world,
                robot: &robot,
                endpoints: Endpoints {
                    start: Point::new(-10.0, 10.0),
                    goal: Point::new(10.0, -10.0),
                    headings: EndHeadings::default(),
                },
                config: ObjectiveConfig { knots, ..ObjectiveConfig::paper() },
            };
            let b = obj.evaluate(&x, &mut Scratch::default());
            let got = [b.f1, b.f2, b.max_curvature, b.form1, b.form2];
            for i in 0..5 {
                assert!((got[i] - e[i]).abs() < 5e-7, "S{s} {knots:?} term {i}: {} vs {}", got[i], e[i]);
            }
        }
    }

    #[test]
    fn the_swept_term_sees_what_the_samples_miss() {
        // A straight path whose samples straddle a small circle: the paper term is 0.
        let world = World::new(
            Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) },
            vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 0.05 }],
        )
        .unwrap();
        let robot = Robot::paper_point();
        let mut obj = Objective {
            world: &world,
            robot: &robot,
            endpoints: Endpoints {
                start: Point::new(-9.9, 0.0),
                goal: Point::new(9.9, 0.0),
                headings: EndHeadings::default(),
            },
            config: ObjectiveConfig::paper(),
        };
        let nodes = [-3.3, 0.0, 3.3, 0.0];
        let paper = obj.evaluate(&nodes, &mut Scratch::default());
        assert_eq!(paper.f2, 0.0, "samples at x = -0.1 and 0.1 straddle the circle");
        obj.config.collision = CollisionTerm::Swept;
        let swept = obj.evaluate(&nodes, &mut Scratch::default());
        assert!(swept.f2 > 0.0);
    }

    #[test]
    fn evaluate_segments_over_everything_is_evaluate_and_a_part_scores_only_its_part() {
        let world = scenario(1);
        let robot = Robot::paper_point();
        let endpoints =
            Endpoints { start: Vector::new(-10.0, 10.0), goal: Vector::new(10.0, -10.0), headings: Default::default() };
        let config =
            ObjectiveConfig { knots: Knots::ChordLength, collision: CollisionTerm::Chord, ..Default::default() };
        let objective = Objective { world: &world, robot: &robot, endpoints, config };
        let nodes = [-6.0, 3.0, -2.0, 1.0, 0.0, -2.0, 5.0, -5.0];
        let mut scratch = Scratch::default();
        let whole = objective.evaluate(&nodes, &mut scratch);
        let all = objective.evaluate_segments(&nodes, &mut scratch, 0..5, config.samples);
        assert_eq!(whole, all, "bit for bit");
        // The first two segments' length is the polyline of their own samples: less than the
        // whole, and within 1 mm of the exact arc length of those segments.
        let part = objective.evaluate_segments(&nodes, &mut scratch, 0..2, 2000);
        let curve = objective.curve(&nodes, &mut scratch).unwrap();
        let exact: Real =
            curve.segments()[..2].iter().map(|s| crate::geometry::curve::segment_arc_length(s, 0.0, 1.0, 8)).sum();
        assert!(part.f1 < whole.f1 && (part.f1 - exact).abs() < 1e-3, "{} vs {exact}", part.f1);
    }
}
