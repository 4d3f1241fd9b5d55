//! Windowed refinement for long paths.
//!
//! Pattern search on a whole path costs one whole-curve evaluation per probe, and a path of a
//! few hundred metres needs a hundred nodes or more, so the search would spend seconds on
//! probes that each move one node. A Hermite curve is local: with PCHIP slopes, moving node i
//! changes only the four segments around it. [`refine_windows`] therefore refines a few nodes
//! at a time (a *window*), scoring each probe on the segments that window can change
//! ([`Objective::evaluate_segments`]), and slides the window along the path with overlap.
//!
//! With PCHIP the window's score differs from the whole path's score only by the parts the
//! window cannot change, so each window step never worsens the whole path. The C2 spline is
//! global, but a node's influence decays by a factor of about 0.27 per node, so the window is
//! scored over three more segments on each side; whatever the approximation misses, the
//! continuous certification of the whole curve that follows still catches.
//!
//! A pass (a *sweep*) slides the windows from start to goal. Windows far enough apart share no
//! node, so they are optimised in parallel, in four interleaved phases (see
//! [`refine_windows`]); the result is the same on any number of threads.
//!
//! ```text
//! nodes:    1  2  3  4  5  6  7  8  9 10 11 12 13 14 15 16
//! phase 0: [1  2  3  4  5  6]                   [13 ...
//! phase 1:          [4  5  6  7  8  9]
//! phase 2:                   [7  8  9 10 11 12]
//! phase 3:                            [10 11 12 13 14 15]
//! ```

use crate::cost::{Objective, Scratch};
use crate::geometry::curve::Interpolation;
use crate::geometry::{Point, Real};
use crate::optimizer::local::{pattern_search, PatternSearchConfig};
use crate::optimizer::{Eval, Individual, Problem};
use rayon::prelude::*;
use std::cell::RefCell;
use std::ops::Range;
use std::time::Instant;

/// How far (m) a window's nodes may move from where the window found them: the box that the
/// pattern search's relative steps are taken in.
const WINDOW_REACH: Real = 2.0;

thread_local! {
    // The scratch and the full node vector of a window evaluation, one per thread, so probes
    // allocate nothing.
    static WINDOW_SCRATCH: RefCell<(Scratch, Vec<Real>)> = RefCell::new((Scratch::default(), Vec::new()));
}

/// The nodes `first .. first + len` of a path as a problem of their own; the other nodes stay
/// where `full` has them.
struct WindowProblem<'a, 'b> {
    /// The whole path's objective.
    objective: Objective<'a>,
    /// All free nodes, as the window found them.
    full: &'b [Real],
    /// Index of the window's first free node.
    first: usize,
    /// Segments the window's nodes can change (segment k joins points k and k + 1, point 0
    /// being the start).
    segments: Range<usize>,
    /// Samples over those segments.
    samples: usize,
    /// The box around the window's starting position, per coordinate: lower bounds.
    lower: Vec<Real>,
    /// Upper bounds.
    upper: Vec<Real>,
}

impl Problem for WindowProblem<'_, '_> {
    fn initial_dim(&self) -> usize {
        self.lower.len()
    }

    fn bounds(&self, i: usize) -> (Real, Real) {
        (self.lower[i], self.upper[i])
    }

    /// Form 2 of the window's segments with the window's nodes replaced by `x`.
    fn evaluate(&self, x: &[Real]) -> Eval {
        WINDOW_SCRATCH.with(|cell| {
            let (scratch, nodes) = &mut *cell.borrow_mut();
            nodes.clear();
            nodes.extend_from_slice(self.full);
            nodes[2 * self.first..2 * self.first + x.len()].copy_from_slice(x);
            let b = self.objective.evaluate_segments(nodes, scratch, self.segments.clone(), self.samples);
            Eval { cost: b.form2, feasible: b.f2 == 0.0 && b.f3 == 0.0, wants_growth: false }
        })
    }
}

/// What one [`refine_windows`] call did.
pub(super) struct WindowOutcome {
    /// The refined nodes (interleaved x, y), as many as given.
    pub x: Vec<Real>,
    /// Objective evaluations spent (window evaluations, each a fraction of a whole one).
    pub evaluations: usize,
}

/// Refines the free nodes `x` of a long path window by window: `sweeps` passes from start to
/// goal, each window a pattern search of at most `max_evaluations` probes scored on the
/// segments it can change with one sample per `spacing` m. With `only_infeasible`, windows
/// whose segments are already free of penalties are left alone (repair, not shortening).
/// Stops after a pass that improves nothing, and at `deadline`.
///
/// The settings, in the order given:
///
/// - `spacing`, m: sample spacing over a window's segments (at least 8 samples each);
/// - `window_nodes`: free nodes per window (a path with fewer is returned as it is);
/// - `sweeps`: most passes;
/// - `max_evaluations`: probes per window;
/// - `only_infeasible`: repair mode;
/// - `deadline`: checked before each window and after each phase.
///
/// Windows four apart share no nodes (they are at least 3 × stride ≥ the window width apart),
/// so each sweep runs in four phases whose windows are optimised in parallel, all from the same
/// nodes, and then written back in order: the result does not depend on the thread count.
pub(super) fn refine_windows(
    objective: Objective<'_>,
    mut x: Vec<Real>,
    spacing: Real,
    window_nodes: usize,
    sweeps: usize,
    max_evaluations: usize,
    only_infeasible: bool,
    deadline: Option<Instant>,
) -> WindowOutcome {
    let m = x.len() / 2;
    let mut evaluations = 0;
    if m < window_nodes {
        return WindowOutcome { x, evaluations };
    }
    let windows = Windows { objective, spacing, window_nodes, max_evaluations, only_infeasible, deadline };
    let starts = window_starts(m, window_nodes);
    for _ in 0..sweeps {
        let mut improved = false;
        for phase in 0..4 {
            let batch: Vec<usize> =
                starts.iter().enumerate().filter(|(i, _)| i % 4 == phase).map(|(_, &f)| f).collect();
            let results: Vec<(usize, Option<Vec<Real>>)> =
                batch.par_iter().map(|&first| windows.optimize(first, &x)).collect();
            for (&first, (used, best)) in batch.iter().zip(results) {
                evaluations += used;
                if let Some(b) = best {
                    improved = true;
                    x[2 * first..2 * (first + window_nodes)].copy_from_slice(&b);
                }
            }
            if windows.out_of_time() {
                return WindowOutcome { x, evaluations };
            }
        }
        if !improved {
            break;
        }
    }
    WindowOutcome { x, evaluations }
}

/// The first node of every window of `window_nodes` among `m` free nodes: every half window
/// (consecutive windows overlap by half, so no node sits on a window border in every pass),
/// and a last one flush with the goal end, so every node belongs to some window.
fn window_starts(m: usize, window_nodes: usize) -> Vec<usize> {
    let stride = (window_nodes / 2).max(1);
    (0..=m - window_nodes)
        .step_by(stride)
        .chain(std::iter::once(m - window_nodes))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect()
}

/// The settings of one [`refine_windows`] call, shared by its windows.
struct Windows<'a> {
    /// The whole path's objective.
    objective: Objective<'a>,
    /// Sample spacing over a window's segments, m.
    spacing: Real,
    /// Free nodes per window.
    window_nodes: usize,
    /// Pattern-search probes per window.
    max_evaluations: usize,
    /// Leave windows alone whose segments are already free of penalties.
    only_infeasible: bool,
    /// When to stop.
    deadline: Option<Instant>,
}

impl Windows<'_> {
    /// Whether the deadline has passed.
    fn out_of_time(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// The segments the window starting at free node `first` can change, among those of `m`
    /// free nodes. Point i (1-based among the free nodes) moves the PCHIP slopes at i − 1, i
    /// and i + 1, so the segments i − 2 ..= i + 1; the spline reaches three segments further
    /// (see the module docs).
    fn segments(&self, first: usize, m: usize) -> Range<usize> {
        let reach = match self.objective.config.interpolation {
            Interpolation::Pchip => 0,
            Interpolation::CubicSpline | Interpolation::ClampedSpline => 3,
        };
        let (p_lo, p_hi) = (first + 1, first + self.window_nodes);
        p_lo.saturating_sub(2 + reach)..(p_hi + 2 + reach).min(m + 1)
    }

    /// One window's pattern search from the current nodes `x`: the evaluations it spent, and
    /// its nodes when they improved on the window's score.
    fn optimize(&self, first: usize, x: &[Real]) -> (usize, Option<Vec<Real>>) {
        if self.out_of_time() {
            return (0, None);
        }
        let m = x.len() / 2;
        let segments = self.segments(first, m);
        // Samples in proportion to the chord length of those segments.
        let ends = self.objective.endpoints;
        let point = |k: usize| -> Point {
            if k == 0 {
                ends.start
            } else if k == m + 1 {
                ends.goal
            } else {
                Point::new(x[2 * (k - 1)], x[2 * (k - 1) + 1])
            }
        };
        let chord: Real = segments.clone().map(|k| (point(k + 1) - point(k)).length()).sum();
        let samples = ((chord / self.spacing).ceil() as usize).max(8);
        let window = &x[2 * first..2 * (first + self.window_nodes)];
        let (lower, upper) = self.reach_box(window);
        let problem = WindowProblem { objective: self.objective, full: x, first, segments, samples, lower, upper };
        let start = Individual { eval: problem.evaluate(window), x: window.to_vec() };
        if self.only_infeasible && start.eval.feasible {
            return (1, None);
        }
        // Steps are fractions of the 4 m box: 20 cm down to 1 mm.
        let ps = PatternSearchConfig { initial_step: 0.05, min_step: 2.5e-4, max_evaluations: self.max_evaluations };
        let (best, used) = pattern_search(&problem, &start, &ps, self.deadline);
        (used + 1, (best.eval.cost < start.eval.cost).then_some(best.x))
    }

    /// The box the window's coordinates may move in: [`WINDOW_REACH`] around where they are,
    /// within the map.
    fn reach_box(&self, window: &[Real]) -> (Vec<Real>, Vec<Real>) {
        let bounds = self.objective.world.bounds();
        window
            .iter()
            .enumerate()
            .map(|(i, &v)| {
                let (lo, hi) = if i % 2 == 0 { (bounds.min.x, bounds.max.x) } else { (bounds.min.y, bounds.max.y) };
                ((v - WINDOW_REACH).max(lo), (v + WINDOW_REACH).min(hi))
            })
            .unzip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::{CollisionTerm, Endpoints, ObjectiveConfig};
    use crate::geometry::curve::Knots;
    use crate::robot::Robot;
    use crate::world::generate::generate_polygon_map;
    use crate::world::World;

    /// The two promises of the module docs for PCHIP: a pass never worsens the whole path
    /// (the window's score differs from the whole score only by what the window cannot
    /// change), and the same input gives the same output.
    #[test]
    fn pchip_windows_never_worsen_the_whole_path_and_are_deterministic() {
        // 60 nodes on the diagonal of a 100-polygon map: the straight line runs through
        // obstacles, so the windows have work to do.
        let (bounds, start, goal, shapes) = generate_polygon_map(100, 1);
        let world = World::new(bounds, shapes).unwrap();
        let robot = Robot::paper_point();
        let m = 60;
        let x: Vec<Real> = (1..=m)
            .flat_map(|k| {
                let p = start + (goal - start) * (k as Real / (m + 1) as Real);
                [p.x, p.y]
            })
            .collect();
        let config = ObjectiveConfig {
            knots: Knots::ChordLength,
            interpolation: Interpolation::Pchip,
            collision: CollisionTerm::Chord,
            samples: 2000,
            ..Default::default()
        };
        let endpoints = Endpoints { start, goal, headings: Default::default() };
        let objective = Objective { world: &world, robot: &robot, endpoints, config };
        let whole = |x: &[Real]| objective.evaluate(x, &mut Scratch::default()).form2;
        let out = refine_windows(objective, x.clone(), 0.05, 6, 1, 200, false, None);
        assert_eq!(out.x.len(), x.len());
        assert!(whole(&out.x) < whole(&x), "{} !< {}", whole(&out.x), whole(&x));
        let again = refine_windows(objective, x.clone(), 0.05, 6, 1, 200, false, None);
        assert_eq!(out.x, again.x);
        // Moving a window's nodes changes only the segments it is scored on: the rest of the
        // path scores the same, up to rounding (chord-length knots rescale the parameter).
        let first = 20;
        let nodes = 6;
        let segments = (first + 1 - 2)..(first + nodes + 2);
        let before = objective.evaluate_segments(&x, &mut Scratch::default(), segments.clone(), 400).form2;
        let mut moved = x.clone();
        for v in &mut moved[2 * first..2 * (first + nodes)] {
            *v += 0.3;
        }
        let after = objective.evaluate_segments(&moved, &mut Scratch::default(), segments, 400).form2;
        let outside = |x: &[Real]| {
            let mut s = Scratch::default();
            let n = objective.curve(x, &mut s).unwrap().segments().len();
            (
                objective.evaluate_segments(x, &mut s, 0..(first - 1), 400).form2,
                objective.evaluate_segments(x, &mut s, (first + nodes + 2)..n, 400).form2,
            )
        };
        let ((a0, a1), (b0, b1)) = (outside(&x), outside(&moved));
        assert!((a0 - b0).abs() <= 1e-9 * a0 && (a1 - b1).abs() <= 1e-9 * a1, "{a0} {b0} {a1} {b1}");
        assert_ne!(before, after);
    }
}
