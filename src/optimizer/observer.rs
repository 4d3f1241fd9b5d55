//! Observers of a run: every hook defaults to a no-op, and `on_iter` may stop the run.

use super::{Event, State, Termination};
use crate::geometry::Real;
use serde::Serialize;
use std::ops::ControlFlow;

/// Receives the state at the start, after each iteration, and at the end of a run.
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

/// Calls a closure after every iteration (progress bars, logging).
pub struct OnIter<F: FnMut(&State)>(pub F);

impl<F: FnMut(&State)> Observer for OnIter<F> {
    fn on_iter(&mut self, state: &State) -> ControlFlow<()> {
        (self.0)(state);
        ControlFlow::Continue(())
    }
}
