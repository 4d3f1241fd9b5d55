//! The objective of paper-spec §4 (`docs/paper-spec.md`), generalised to footprints: what the
//! optimizers minimise, for the free nodes of a path between a fixed start and goal.
//!
//! An evaluation builds the curve through start, nodes and goal ([`Objective::curve`]),
//! samples it at n_s points (position, unit tangent, signed curvature), and scores the samples
//! term by term, one function each:
//!
//! - **f1**: length of the sampled polyline, m.
//! - **f2**: the collision term. The footprint is posed at each sample, heading along the
//!   tangent, and parry measures how deep it reaches into each obstacle part. Depth is
//!   normalised by the obstacle's [`scale`](crate::world::Obstacle::scale) (the radius for a
//!   circle) and summed over parts and samples (the paper's term averages over samples). For a
//!   point robot among circles the paper's term is exactly its
//!   `Σ_k (1/n) Σ_j max(0, 1 − |q_j − c_k|/r_k)`.
//! - **f3**: the curvature excess `max(0, κ_max − κ_limit)`, 1/m, with κ_max over the samples
//!   (and both sides of every knot, where PCHIP's curvature jumps). For a robot with a
//!   sharpness limit σ_max, plus the excess of the sampled |dκ/ds| over σ_max, times the ramp
//!   length κ_max / σ_max (so in 1/m too); robots without one score exactly as before.
//! - Form 1 = η1 f1 + η2 f2; form 2 = form 1 + η3 f3. The weights η2 = η3 = 1000 make a
//!   centimetre of penetration cost about as much as ten metres of length: the penalties act
//!   as near-hard constraints.
//!
//! Three collision terms are available ([`CollisionTerm`]):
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
//! - [`CollisionTerm::Chord`]: for a point or a centred disc, the chords between samples
//!   inflated by their sagitta; much tighter, still tunnel-proof with dense samples.
//!
//! The objective only ever sees samples; whether a path is feasible is decided on the
//! continuous curve by [`crate::certify`], never here.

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

/// Form 1 (no curvature term) or form 2 (curvature constrained). Both are always computed;
/// the form only says which one is the optimizer's fitness.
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
    /// Number of samples n_s (endpoints included), default 100 as in the paper. More samples
    /// cost proportionally more per evaluation and shrink the swept term's margin.
    pub samples: usize,
    /// Knot spacing: uniform (the paper's) or by chord length (keeps nodes evenly spread).
    pub knots: Knots,
    /// Slope rule: PCHIP (the paper's Hermite curve, C1) or the C2 cubic spline.
    pub interpolation: Interpolation,
    /// Collision term.
    pub collision: CollisionTerm,
    /// Objective form used as the optimizer's fitness.
    pub form: Form,
    /// Weights η1 (per m), η2 and η3 (per unit of penalty).
    pub weights: [Real; 3],
    /// Also test curvature on both sides of every knot, where PCHIP's curvature jumps
    /// (off for the paper's literal objective, which looks only at samples).
    pub curvature_at_knots: bool,
    /// Extra clearance, m, demanded by the swept and chord terms (a safety margin; the
    /// default method's repair raises it where the certificate found a contact).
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
    /// The paper's literal objective (paper-spec §4): 100 samples, sample-only f2, curvature at
    /// the samples only and measured against the limit itself. For reproducing the paper; its
    /// optima tunnel between samples.
    pub fn paper() -> Self {
        ObjectiveConfig {
            collision: CollisionTerm::PaperSamples,
            curvature_at_knots: false,
            curvature_safety: 1.0,
            ..Self::default()
        }
    }
}

/// The terms of one evaluation, and both forms (whichever is the fitness).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Breakdown {
    /// Sampled length, m: the polyline through the samples, slightly shorter than the curve.
    pub f1: Real,
    /// Collision term: normalised penetration, 0 when the (inflated) samples are clear.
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
    /// Every term infinite: the verdict on nodes that make no curve (non-finite, or
    /// coincident where the curve needs distinct points).
    fn unusable() -> Self {
        let inf = Real::INFINITY;
        Breakdown { f1: inf, f2: inf, f3: inf, max_curvature: inf, form1: inf, form2: inf }
    }

    /// The value of the configured form.
    pub fn fitness(&self, form: Form) -> Real {
        match form {
            Form::One => self.form1,
            Form::Two => self.form2,
        }
    }
}

/// Reusable buffers for one evaluation (one per thread): an evaluation is called tens of
/// thousands of times per plan, and reusing these keeps it free of allocations.
#[derive(Debug, Default, Clone)]
pub struct Scratch {
    /// Start, nodes and goal.
    points: Vec<Point>,
    /// The curve through them.
    curve: PathCurve,
    /// Its samples.
    samples: Vec<Sample>,
}

/// The pose at `p` heading along the unit `tangent`, without trigonometry (the tangent already
/// is the rotation's cosine and sine).
#[inline]
fn frame(p: Point, tangent: Point) -> Pose {
    Pose::from_parts(p, Rot2::from_cos_sin_unchecked(tangent.x, tangent.y))
}

/// The endpoints the objective keeps fixed (defined in [`crate::task`]).
pub use crate::task::Endpoints;

/// Evaluates decision vectors (interleaved node coordinates) against a world and robot.
///
/// ```
/// use slimepath::cost::{CollisionTerm, Objective, ObjectiveConfig, Scratch};
/// use slimepath::geometry::{Point, Vector};
/// use slimepath::robot::Robot;
/// use slimepath::task::Endpoints;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// // A 0.05 m post on the straight line from (-9.9, 0) to (9.9, 0).
/// let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
/// let world = World::new(bounds, vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 0.05 }]).unwrap();
/// let robot = Robot::paper_point();
/// let endpoints = Endpoints { start: Point::new(-9.9, 0.0), goal: Point::new(9.9, 0.0), headings: Default::default() };
/// let mut objective = Objective { world: &world, robot: &robot, endpoints, config: ObjectiveConfig::paper() };
/// let straight = [-3.3, 0.0, 3.3, 0.0]; // two free nodes on the line
/// let mut scratch = Scratch::default();
///
/// // The paper's term: 100 samples, 0.2 m apart; the nearest lie at x = ±0.1, outside the post.
/// let paper = objective.evaluate(&straight, &mut scratch);
/// assert!((paper.f1 - 19.8).abs() < 1e-9); // the straight line's length
/// assert_eq!(paper.f2, 0.0); // "collision-free": the samples straddle the post
/// assert_eq!(paper.form1, paper.f1);
///
/// // The swept term inflates each sample by half the motion to its neighbours: it sees it.
/// objective.config.collision = CollisionTerm::Swept;
/// let swept = objective.evaluate(&straight, &mut scratch);
/// assert!(swept.f2 > 0.0 && swept.form1 > swept.f1 + 1.0);
/// ```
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
    /// Builds the curve for `nodes` (interleaved x1, y1, …) into `scratch`, returning it; the
    /// curve runs from the start through the nodes to the goal, with the configured knots,
    /// slopes and fixed headings.
    ///
    /// `None` for non-finite nodes, which make no curve; callers clamp nodes to the bounds first.
    pub fn curve<'s>(&self, nodes: &[Real], scratch: &'s mut Scratch) -> Option<&'s PathCurve> {
        scratch.points.clear();
        scratch.points.push(self.endpoints.start);
        scratch.points.extend(nodes.chunks_exact(2).map(|c| Point::new(c[0], c[1])));
        scratch.points.push(self.endpoints.goal);
        let cfg = &self.config;
        scratch.curve.rebuild(&scratch.points, cfg.knots, cfg.interpolation, self.endpoints.headings).ok()?;
        Some(&scratch.curve)
    }

    /// Evaluates `nodes`: every term and both forms. Allocation-free once `scratch` has grown to
    /// size. Nodes that make no curve get every term infinite.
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

    /// The whole evaluation, term by term: build the curve, sample it (all of it, or the
    /// `window`'s segments), then f1, κ_max, f2, f3 and the forms, in that order.
    fn evaluate_impl(
        &self,
        nodes: &[Real],
        scratch: &mut Scratch,
        window: Option<(std::ops::Range<usize>, usize)>,
    ) -> Breakdown {
        if self.curve(nodes, scratch).is_none() {
            return Breakdown::unusable();
        }
        let Scratch { curve, samples, .. } = scratch;
        let nseg = curve.segments().len();
        let (range, n) = match window {
            Some((r, n)) => (r.start.min(nseg)..r.end.min(nseg), n.max(2)),
            None => (0..nseg, self.config.samples.max(2)),
        };
        samples.clear();
        curve.for_each_frame_in(range.clone(), n, |p, tangent, kappa| samples.push((p, tangent, kappa)));
        let f1 = f1_length(samples);
        let kmax = self.max_curvature(curve, range, samples);
        let f2 = self.f2(samples, n);
        let f3 = self.f3(samples, kmax);
        let [e1, e2, e3] = self.config.weights;
        let form1 = e1 * f1 + e2 * f2;
        Breakdown { f1, f2, f3, max_curvature: kmax, form1, form2: form1 + e3 * f3 }
    }

    /// The largest |κ| at the samples and, with [`ObjectiveConfig::curvature_at_knots`], on
    /// both sides of every knot of the segments `range`, 1/m.
    fn max_curvature(&self, curve: &PathCurve, range: std::ops::Range<usize>, samples: &[Sample]) -> Real {
        let mut kmax: Real = 0.0;
        for s in samples {
            kmax = kmax.max(s.2.abs());
        }
        if self.config.curvature_at_knots {
            // PCHIP's curvature jumps at knots, and a knot where both slopes vanish is a corner
            // (zero speed, undefined curvature) that the paper's formula reads as κ = 0; it
            // counts as 10⁶ 1/m, which no limit allows.
            for s in &curve.segments()[range] {
                for u in [0.0, 1.0] {
                    let k = if s.du(u).length_squared() <= 1e-18 { CORNER_CURVATURE } else { s.curvature(u).abs() };
                    kmax = kmax.max(k);
                }
            }
        }
        kmax
    }

    /// f2 with the configured [`CollisionTerm`]: each obstacle part's penetration depth over
    /// the obstacle's scale, summed (and for the paper's term averaged over the `n` samples
    /// asked for).
    fn f2(&self, samples: &[Sample], n: usize) -> Real {
        let fp = &self.robot.footprint;
        match self.config.collision {
            CollisionTerm::PaperSamples => self.f2_paper_samples(samples, n),
            CollisionTerm::Chord if fp.is_point() || fp.centered_disc_radius().is_some() => self.f2_chord(samples),
            // The chord term needs a round robot; any other footprint falls back on the swept
            // term (see `CollisionTerm::Chord`).
            CollisionTerm::Swept | CollisionTerm::Chord => self.f2_swept(samples),
        }
    }

    /// The paper's f2: the footprint at each sample, with no margin, averaged over samples.
    ///
    /// The average is the paper's; the other terms sum. An average makes each sample's
    /// penalty shrink as samples are added, so a path grazing through the zero-width gap
    /// between touching circles costs almost nothing, and optimizers take it.
    fn f2_paper_samples(&self, samples: &[Sample], n: usize) -> Real {
        let obstacles = self.world.obstacles();
        let mut f2 = 0.0;
        for &(p, tangent, _) in samples {
            self.world.for_each_penetration(&self.robot.footprint, &frame(p, tangent), 0.0, |part, depth| {
                f2 += depth / obstacles[part.obstacle].scale;
            });
        }
        // `n`, not `samples.len()`: an empty window has no samples, and 0/n is 0.
        f2 / n as Real
    }

    /// The chord f2 of a point or a centred disc: every chord between consecutive samples,
    /// inflated by the disc's radius and the chord's sagitta, must be clear.
    ///
    /// A disc centred on `base_link` sweeps like a point inflated by its radius: its heading
    /// does not matter, so no rotation margin is needed. A point sweeps the curve itself, and
    /// between two samples the curve stays within the sagitta ℓ²κ/8 of their chord. κ is the
    /// larger of the end values and the robot's limit (which a feasible path never exceeds
    /// between samples either), with 50 % slack and 1 mm more. That is far tighter than half
    /// the sample spacing, which a footprint needs for its rotation.
    fn f2_chord(&self, samples: &[Sample]) -> Real {
        let obstacles = self.world.obstacles();
        let radius = self.robot.footprint.centered_disc_radius().unwrap_or(0.0);
        let k_floor = self.robot.max_curvature.unwrap_or(0.0);
        let mut f2 = 0.0;
        for w in samples.windows(2) {
            let ((a, _, ka), (b, _, kb)) = (w[0], w[1]);
            let l = (b - a).length();
            let k = ka.abs().max(kb.abs()).max(k_floor);
            let margin = radius + 1.5 * l * l * k / 8.0 + 1e-3 + self.config.clearance_margin;
            self.world.for_each_segment_penetration(a, b, margin, |part, depth| {
                f2 += depth / obstacles[part.obstacle].scale;
            });
        }
        f2
    }

    /// The swept f2: the footprint at each sample inflated by half the motion to its farther
    /// neighbour, `μ_j = ½ ℓ_j (1 + R|κ_j|) + ℓ_j² |κ_j| / 8` (see the module docs), summed.
    fn f2_swept(&self, samples: &[Sample]) -> Real {
        let fp = &self.robot.footprint;
        let obstacles = self.world.obstacles();
        let r = fp.circumradius();
        let mut f2 = 0.0;
        for j in 0..samples.len() {
            let (p, tangent, kappa) = samples[j];
            let (prev, next) = neighbour_gaps(samples, j);
            let l = prev.max(next);
            let k = kappa.abs();
            let margin = 0.5 * l * (1.0 + r * k) + l * l * k / 8.0 + self.config.clearance_margin;
            self.world.for_each_penetration(fp, &frame(p, tangent), margin, |part, depth| {
                f2 += depth / obstacles[part.obstacle].scale;
            });
        }
        f2
    }

    /// f3, 1/m: the excess of `kmax` over `curvature_safety × limit`, plus, with
    /// [`CurvaturePenalty::Integral`], the excess integrated over the samples' arc length.
    /// Zero for a robot without a limit. For a robot with a sharpness limit, its excess
    /// ([`Objective::sharpness_excess`]) is added.
    fn f3(&self, samples: &[Sample], kmax: Real) -> Real {
        let f3 = self.curvature_excess(samples, kmax);
        match self.robot.max_sharpness {
            // Only robots with a sharpness limit: every other objective stays bit for bit.
            Some(sigma) => f3 + self.sharpness_excess(samples, sigma),
            None => f3,
        }
    }

    /// The curvature part of f3 (all of it for a robot without a sharpness limit), 1/m.
    fn curvature_excess(&self, samples: &[Sample], kmax: Real) -> Real {
        let Some(limit) = self.robot.max_curvature else { return 0.0 };
        let limit = limit * self.config.curvature_safety;
        let f3 = (kmax - limit).max(0.0);
        if self.config.curvature_penalty == CurvaturePenalty::Integral && f3 > 0.0 {
            add_excess_integral(f3, samples, limit)
        } else {
            f3
        }
    }

    /// The sharpness part of f3, 1/m: the excess of the largest sampled |dκ/ds| over
    /// `curvature_safety × sigma` (σ_max in 1/m²), plus with [`CurvaturePenalty::Integral`] the
    /// excess integrated over arc length, converted to 1/m by the length of a full-lock ramp
    /// κ_max / σ_max (1 m without a curvature limit), so a sharpness excess weighs what the
    /// curvature excess it causes over that ramp would.
    ///
    /// |dκ/ds| between two samples is the finite difference |κ_{j+1} − κ_j| / ℓ_j over their
    /// chord ℓ_j. Across a knot where the curvature jumps (PCHIP's) that is the jump over the
    /// sample spacing: large, and smaller for a smaller jump, so the optimizer sees a slope
    /// towards continuity. The certificate proves the real bound ([`crate::certify`]).
    fn sharpness_excess(&self, samples: &[Sample], sigma: Real) -> Real {
        let limit = sigma * self.config.curvature_safety;
        let ramp = self.robot.max_curvature.map_or(1.0, |k| k / sigma);
        let integral = self.config.curvature_penalty == CurvaturePenalty::Integral;
        let (mut worst, mut area): (Real, Real) = (0.0, 0.0);
        for w in samples.windows(2) {
            let l = (w[1].0 - w[0].0).length();
            if l <= 0.0 {
                continue;
            }
            let excess = (w[1].2 - w[0].2).abs() / l - limit;
            if excess > 0.0 {
                worst = worst.max(excess);
                if integral {
                    area += excess * l;
                }
            }
        }
        ramp * (worst + area)
    }
}

/// One sample of the curve: position, unit tangent and signed curvature (1/m).
type Sample = (Point, Point, Real);

/// The curvature a corner (a knot where both slopes vanish) counts as, 1/m.
const CORNER_CURVATURE: Real = 1e6;

/// f1, m: the length of the polyline through the samples.
fn f1_length(samples: &[Sample]) -> Real {
    let mut f1 = 0.0;
    for w in samples.windows(2) {
        f1 += (w[1].0 - w[0].0).length();
    }
    f1
}

/// The distances from sample `j` to the previous and the next sample (0 at either end), m.
fn neighbour_gaps(samples: &[Sample], j: usize) -> (Real, Real) {
    let p = samples[j].0;
    let prev = if j > 0 { (p - samples[j - 1].0).length() } else { 0.0 };
    let next = if j + 1 < samples.len() { (samples[j + 1].0 - p).length() } else { 0.0 };
    (prev, next)
}

/// `total` plus the curvature excess over `limit` integrated over arc length: each violating
/// sample's excess times half its two gaps (the trapezoid rule's weight). Added to `total`
/// one sample at a time, so the sum rounds exactly as it always has.
fn add_excess_integral(mut total: Real, samples: &[Sample], limit: Real) -> Real {
    for j in 0..samples.len() {
        let excess = samples[j].2.abs() - limit;
        if excess > 0.0 {
            let (prev, next) = neighbour_gaps(samples, j);
            total += excess * 0.5 * (prev + next);
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::curve::EndHeadings;
    use crate::geometry::Vector;
    use crate::world::{Bounds, ObstacleShape};

    /// The paper's scenario 1 (25 unit circles in five columns) or 2 (nine circles of radius
    /// 2 and 3), on [−10, 10]², as `maps/paper-scenario-{1,2}.ron` hold them.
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

    /// paper-spec §4 test vectors, to 6 decimals: f1, f2, κ_max and both forms of the paper's
    /// literal objective for given nodes, as the spec's reference computation gives them.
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

    /// The reason the swept term exists: a post between two samples is invisible to the
    /// paper's term and not to the swept one.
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

    /// The windowed refinement's contract: the segment evaluation over all segments is the
    /// whole evaluation bit for bit, and over a part it measures only that part.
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

    /// The bits of f1, f2, f3, κ_max, form 1 and form 2 for each case of
    /// [`every_term_is_pinned_bit_for_bit`].
    const PINNED: [[u64; 6]; 7] = [
        [
            0x403cdaecb5a4785b,
            0x3fb32a5836b533af,
            0x0000000000000000,
            0x3fb6365b4af1878e,
            0x4059ee1552d61290,
            0x4059ee1552d61290,
        ],
        [
            0x403cdaecb5a4785b,
            0x4025a6d050164b56,
            0x0000000000000000,
            0x3fb6c7f15a0d8361,
            0x40c53354e49097ce,
            0x40c53354e49097ce,
        ],
        [
            0x404c509035669d4d,
            0x403bac4a7cf5cc70,
            0x40123e02468acf13,
            0x401638e38e38e38e,
            0x40db14690622bcf4,
            0x40df888c945ba082,
        ],
        [
            0x404c5d2f69a71b6e,
            0x404cfbf1ce54a178,
            0x401bdb8822cec744,
            0x4017d1514ca69f7d,
            0x40ec55216f590f76,
            0x40efbbadcd98cd49,
        ],
        [
            0x403cdce5670f932b,
            0x4048d3ffc9d35675,
            0x0000000000000000,
            0x3fbab5a77ea27cb9,
            0x40e842a367c54460,
            0x40e842a367c54460,
        ],
        [
            0x404c5d2f69a71b6e,
            0x4053bea82c36f433,
            0x401bdb8822cec744,
            0x4017d1514ca69f7d,
            0x40f34bbbe11adf5d,
            0x40f4ff02103abe46,
        ],
        [
            0x404c5d2f69a71b6e,
            0x404cfbf1ce54a178,
            0x4013d67004f88b02,
            0x4017d1514ca69f7d,
            0x40ec55216f590f76,
            0x40eec10e9bf4666e,
        ],
    ];

    /// Every term of the objective, bit for bit, for each collision term and curvature
    /// penalty, on the paper's scenarios, a disc and a rectangle. The values are those of the
    /// objective before it was split into one function per term (commit 6e43288): a
    /// refactor that reorders a sum shows up here before it shifts any plan.
    #[test]
    fn every_term_is_pinned_bit_for_bit() {
        use crate::robot::{Footprint, FootprintShape};
        let point = Robot::paper_point();
        let disc = Robot { footprint: Footprint::disc(0.3).unwrap(), ..Robot::paper_point() };
        let rect = FootprintShape::Rectangle { center: [0.1, 0.0], size: [0.6, 0.4], yaw: 0.0 };
        let rect = Robot { footprint: Footprint::from_pieces(vec![rect]).unwrap(), ..Robot::paper_point() };
        let integral = ObjectiveConfig {
            knots: Knots::ChordLength,
            collision: CollisionTerm::Chord,
            curvature_penalty: CurvaturePenalty::Integral,
            clearance_margin: 0.02,
            samples: 300,
            ..Default::default()
        };
        let cases: [(&str, u8, &Robot, ObjectiveConfig, [Real; 6]); 7] = [
            ("paper", 1, &point, ObjectiveConfig::paper(), [-6., 3., 0., -2., 5., -5.]),
            ("swept", 1, &point, ObjectiveConfig::default(), [-6., 3., 0., -2., 5., -5.]),
            ("swept", 2, &rect, ObjectiveConfig::default(), [-2., 8., 2., -8., 6., 6.]),
            ("chord", 2, &point, integral, [-2., 8., 2., -8., 6., 6.]),
            ("chord", 1, &disc, integral, [-6., 3., 0., -2., 5., -5.]),
            ("chord-rect", 2, &rect, integral, [-2., 8., 2., -8., 6., 6.]),
            (
                "max",
                2,
                &point,
                ObjectiveConfig { curvature_penalty: CurvaturePenalty::Max, ..integral },
                [-2., 8., 2., -8., 6., 6.],
            ),
        ];
        for (i, (name, s, robot, config, nodes)) in cases.into_iter().enumerate() {
            let world = scenario(s);
            let endpoints = Endpoints {
                start: Point::new(-10.0, 10.0),
                goal: Point::new(10.0, -10.0),
                headings: Default::default(),
            };
            let objective = Objective { world: &world, robot, endpoints, config };
            let b = objective.evaluate(&nodes, &mut Scratch::default());
            let got = [b.f1, b.f2, b.f3, b.max_curvature, b.form1, b.form2].map(Real::to_bits);
            assert_eq!(got, PINNED[i], "{name} on S{s}: {b:?}");
        }
    }

    /// The sharpness term: only a robot with a sharpness limit pays it. On a PCHIP curve,
    /// whose curvature jumps at its knots, it adds the sampled |dκ/ds| excess times the ramp
    /// length κ_max / σ_max; on the C2 spline through the same nodes it adds less (no jumps),
    /// and nothing under a limit above its sampled sharpness.
    #[test]
    fn the_sharpness_term_penalises_curvature_jumps_only_for_robots_with_a_limit() {
        let world =
            World::new(Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) }, vec![]).unwrap();
        let endpoints =
            Endpoints { start: Point::new(-8.0, 0.0), goal: Point::new(8.0, 0.0), headings: EndHeadings::default() };
        let nodes = [-4.0, 1.5, 0.0, -1.5, 4.0, 1.5];
        let plain = Robot { max_curvature: Some(2.0), ..Robot::paper_point() };
        let sharp = Robot { max_sharpness: Some(0.05), ..plain.clone() };
        let config = ObjectiveConfig { samples: 400, knots: Knots::ChordLength, ..Default::default() };
        let eval = |robot: &Robot, interpolation| {
            let config = ObjectiveConfig { interpolation, ..config };
            Objective { world: &world, robot, endpoints, config }.evaluate(&nodes, &mut Scratch::default())
        };
        let (pchip, spline) = (eval(&plain, Interpolation::Pchip), eval(&plain, Interpolation::CubicSpline));
        assert_eq!((pchip.f3, spline.f3), (0.0, 0.0), "within κ_max: no curvature excess");
        let (pchip_s, spline_s) = (eval(&sharp, Interpolation::Pchip), eval(&sharp, Interpolation::CubicSpline));
        assert!(pchip_s.f3 > spline_s.f3 && spline_s.f3 > 0.0, "{} vs {}", pchip_s.f3, spline_s.f3);
        // The rest of the evaluation is untouched.
        assert_eq!((pchip_s.f1, pchip_s.f2, pchip_s.max_curvature), (pchip.f1, pchip.f2, pchip.max_curvature));
        assert_eq!(pchip_s.form2, pchip.form2 + 1000.0 * pchip_s.f3);
        // The term is the largest sampled excess, converted by the ramp κ_max / σ_max = 40 m.
        let mut scratch = Scratch::default();
        let objective = Objective { world: &world, robot: &sharp, endpoints, config };
        objective.evaluate(&nodes, &mut scratch);
        let worst = scratch
            .samples
            .windows(2)
            .map(|w| (w[1].2 - w[0].2).abs() / (w[1].0 - w[0].0).length())
            .fold(0.0, Real::max);
        assert!((pchip_s.f3 - 40.0 * (worst - 0.05 * 0.995)).abs() < 1e-9 * pchip_s.f3, "{} vs {worst}", pchip_s.f3);
        let relaxed = Robot { max_sharpness: Some(10.0 * worst), ..plain.clone() };
        assert_eq!(eval(&relaxed, Interpolation::Pchip).f3, 0.0);
    }
}
