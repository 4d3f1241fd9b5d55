//! Observers of a run: every hook defaults to a no-op, and `on_iter` may stop the run.
//!
//! Observers sit outside both the solver and the driver's rules: they see the [`State`] after
//! initialisation, after each finished iteration and at the end, and cannot change it. They
//! are how a run is recorded ([`ConvergenceHistory`], for figures and tests), shown (a
//! progress bar through [`OnIter`]) or cut short by an outside rule (return `Break`).
//!
//! ```
//! use slimepath::optimizer::observer::Observer;
//! use slimepath::optimizer::{rng_from_seed, Driver, Eval, Problem, Sma, SmaConfig, State, Termination};
//! use std::ops::ControlFlow;
//! # struct Sphere;
//! # impl Problem for Sphere {
//! #     fn initial_dim(&self) -> usize { 2 }
//! #     fn bounds(&self, _i: usize) -> (f64, f64) { (-5.0, 5.0) }
//! #     fn evaluate(&self, x: &[f64]) -> Eval {
//! #         Eval { cost: x.iter().map(|v| v * v).sum(), feasible: true, wants_growth: false }
//! #     }
//! # }
//!
//! /// Stops a run once the leader is within `tolerance` of 0.
//! struct GoodEnough {
//!     tolerance: f64,
//! }
//! impl Observer for GoodEnough {
//!     fn on_iter(&mut self, state: &State) -> ControlFlow<()> {
//!         if state.leader.eval.cost < self.tolerance { ControlFlow::Break(()) } else { ControlFlow::Continue(()) }
//!     }
//! }
//!
//! let mut rng = rng_from_seed(1);
//! let mut stop = GoodEnough { tolerance: 1e-3 };
//! let out = Driver::new(1_000).run(&mut Sma::new(SmaConfig::original()), &Sphere, 10, &mut rng, &mut [&mut stop])?;
//! assert_eq!(out.termination, Termination::Observer);
//! assert!(out.state.iteration < 1_000 && out.state.leader.eval.cost < 1e-3);
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::{Event, State, Termination};
use crate::geometry::Real;
use serde::Serialize;
use std::ops::ControlFlow;

/// Receives the state at the start, after each iteration, and at the end of a run. The driver
/// calls every observer in turn, in the order given; if any says `Break`, the run stops after
/// all of them have seen the iteration.
pub trait Observer {
    /// After initialisation.
    fn on_init(&mut self, _state: &State) {}
    /// After each iteration; `Break` stops the run.
    fn on_iter(&mut self, _state: &State) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    /// At the end.
    fn on_finish(&mut self, _state: &State, _termination: Termination) {}
}

/// One row of a [`ConvergenceHistory`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IterRecord {
    /// Iteration (0 = initial population).
    pub iteration: usize,
    /// Best fitness ever (the archive).
    pub best: Real,
    /// Leader fitness DF.
    pub leader: Real,
    /// Mean population fitness.
    pub mean: Real,
    /// Dimension (2 × nodes for paths).
    pub dim: usize,
    /// Evaluations so far.
    pub evaluations: usize,
    /// Events of the iteration.
    pub events: Vec<Event>,
}

/// Per-iteration best and mean fitness, dimension and events: feeds figures and progress.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ConvergenceHistory {
    /// The rows, in order.
    pub records: Vec<IterRecord>,
}

impl ConvergenceHistory {
    /// Appends the row of `s`.
    fn push(&mut self, s: &State) {
        self.records.push(IterRecord {
            iteration: s.iteration,
            best: s.best.eval.cost,
            leader: s.leader.eval.cost,
            mean: s.mean_fitness(),
            dim: s.dim(),
            evaluations: s.evaluations,
            events: s.events.clone(),
        });
    }
}

impl Observer for ConvergenceHistory {
    fn on_init(&mut self, state: &State) {
        self.push(state);
    }
    fn on_iter(&mut self, state: &State) -> ControlFlow<()> {
        self.push(state);
        ControlFlow::Continue(())
    }
}

/// Calls a closure after every iteration (progress bars, logging); it never stops the run.
pub struct OnIter<F: FnMut(&State)>(pub F);

impl<F: FnMut(&State)> Observer for OnIter<F> {
    fn on_iter(&mut self, state: &State) -> ControlFlow<()> {
        (self.0)(state);
        ControlFlow::Continue(())
    }
}
