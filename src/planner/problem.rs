//! The bridge between paths and the path-agnostic optimizers: [`PathProblem`] turns a
//! decision vector into a curve and the curve into a fitness.
//!
//! A decision vector holds the interleaved coordinates `x1, y1, x2, y2, …` of the m free nodes
//! between start and goal (which are fixed and not part of it). Component `2k` is bounded by
//! the map's x range and `2k + 1` by its y range, so every node the optimizers propose lies on
//! the map. The optimizers clamp every vector into these bounds before evaluating it, and a
//! component that is not finite goes to the middle of its range ([`crate::optimizer`]'s
//! clamping rule): a stray NaN from an operator becomes a node on the map's centre line rather
//! than an error. Evaluated directly, a non-finite node makes no curve, and every term of its
//! breakdown is infinite.

use crate::cost::{Breakdown, Form, Objective, Scratch};
use crate::geometry::curve::{Knots, PathCurve};
use crate::geometry::Real;
use crate::optimizer::{Eval, Problem};
use std::cell::RefCell;

thread_local! {
    // One scratch per thread keeps evaluation allocation-free under rayon as well.
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A path-planning problem as the optimizers see it.
///
/// ```
/// use slimepath::cost::{Form, Objective, ObjectiveConfig};
/// use slimepath::io::{map::load_map, urdf::load_robot};
/// use slimepath::optimizer::Problem;
/// use slimepath::planner::{endpoints_of, PathProblem};
/// use std::path::Path;
///
/// let root = Path::new(env!("CARGO_MANIFEST_DIR"));
/// let map = load_map(&root.join("maps/paper-scenario-1.ron"))?;
/// let robot = load_robot(&root.join("robots/point.urdf"))?;
/// let objective =
///     Objective { world: &map.world, robot: &robot, endpoints: endpoints_of(&map), config: ObjectiveConfig::paper() };
/// let problem = PathProblem { objective, initial_nodes: 3, form: Form::One };
/// assert_eq!(problem.initial_dim(), 6);
/// assert_eq!(problem.bounds(0), (-10.0, 10.0)); // x of node 1: the map's x range
/// // The paper-spec §4 test vector: 28.855 m long, colliding a little, κ within the limit.
/// let eval = problem.evaluate(&[-6.0, 3.0, 0.0, -2.0, 5.0, -5.0]);
/// assert!((eval.cost - 103.720051).abs() < 1e-6);
/// assert!(!eval.feasible && !eval.wants_growth);
/// # Ok::<(), slimepath::Error>(())
/// ```
pub struct PathProblem<'a> {
    /// The objective.
    pub objective: Objective<'a>,
    /// Initial number of free nodes m0.
    pub initial_nodes: usize,
    /// Form used as fitness.
    pub form: Form,
}

impl PathProblem<'_> {
    /// Full breakdown of `x` (on this thread's scratch).
    pub fn breakdown(&self, x: &[Real]) -> Breakdown {
        SCRATCH.with(|s| self.objective.evaluate(x, &mut s.borrow_mut()))
    }

    /// The curve of `x`; `None` when the nodes make no curve.
    pub fn curve(&self, x: &[Real]) -> Option<PathCurve> {
        let mut s = Scratch::default();
        self.objective.curve(x, &mut s).cloned()
    }
}

impl Problem for PathProblem<'_> {
    fn initial_dim(&self) -> usize {
        2 * self.initial_nodes
    }

    fn bounds(&self, i: usize) -> (Real, Real) {
        let b = self.objective.world.bounds();
        if i.is_multiple_of(2) {
            (b.min.x, b.max.x)
        } else {
            (b.min.y, b.max.y)
        }
    }

    /// The configured form as fitness; feasible when the samples see neither a collision nor
    /// a curvature excess; growth wanted when the curvature limit breaks (one more node gives
    /// the curve room to turn more gently, paper-spec §7.2).
    fn evaluate(&self, x: &[Real]) -> Eval {
        let b = self.breakdown(x);
        Eval {
            cost: b.fitness(self.form),
            feasible: b.f2 == 0.0 && b.f3 == 0.0,
            wants_growth: self.objective.robot.max_curvature.is_some_and(|k| b.max_curvature > k),
        }
    }

    /// Resamples the current curve at one more node (paper-spec §7.2): uniform parameters
    /// `k/(m+1)` for uniform knots, equal arc-length fractions for chord-length knots. The
    /// shape is kept (up to the resampling), so growth loses none of the search's progress.
    fn grow(&self, x: &[Real]) -> Option<Vec<Real>> {
        let curve = self.curve(x)?;
        let m = x.len() / 2 + 1;
        let mut out = Vec::with_capacity(2 * m);
        match self.objective.config.knots {
            Knots::Uniform => {
                for k in 1..=m {
                    let p = curve.position(k as Real / (m + 1) as Real);
                    out.extend([p.x, p.y]);
                }
            }
            Knots::ChordLength => {
                // Arc-length samples 20 per new segment: fine enough that the nearest sample
                // is within a twentieth of a segment of the exact fraction.
                let samples = curve.sample_by_arc_length(curve.length() / (20 * (m + 1)) as Real);
                let total = samples.last()?.s;
                for k in 1..=m {
                    let s = total * k as Real / (m + 1) as Real;
                    let i = samples.partition_point(|a| a.s < s).min(samples.len() - 1);
                    out.extend([samples[i].x, samples[i].y]);
                }
            }
        }
        for (i, v) in out.iter_mut().enumerate() {
            let (lo, hi) = self.bounds(i);
            *v = v.clamp(lo, hi);
        }
        Some(out)
    }
}
