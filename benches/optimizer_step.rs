//! One optimizer iteration (`Driver::step`, which calls `Optimizer::next_iter`) of SMA, LRSMA
//! and adaptive LRSMA on the paper scenario 1 `PathProblem` (point robot, default objective =
//! swept term, form 1, N = 20, m = 3, serial evaluation).
//!
//! The figures are in `docs/performance.md`. An iteration is dominated by its objective
//! evaluations: N for the SMA move, plus 1 to 3 for
//! LRSMA's Lévy step and N/2 when a rotation fires; so the three differ mostly by how many
//! evaluations they make, and `objective` measures what one costs.
//!
//! The state is prepared once per optimizer: a uniform population (seed 0), `Driver::start`,
//! then `WARM` iterations of `Driver::step` so the step measured is a mid-run one (iteration 11 of T = 30, or of
//! T = 40 for adaptive, as in the planner). Each measured iteration starts from a clone of that
//! state, generator and optimizer (`iter_batched`), so every sample does the same work.
//!
//! `cargo bench --bench optimizer_step -- --warm-up-time 1 --measurement-time 3`

mod common;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use slimepath::cost::{Form, Objective, ObjectiveConfig};
use slimepath::optimizer::{
    rng_from_seed, uniform_population, AdaptiveConfig, AdaptiveLrsma, CountingProblem, Driver, Lrsma, LrsmaConfig,
    Optimizer, Problem, Sma, SmaConfig,
};
use slimepath::planner::{endpoints_of, PathProblem};
use std::time::Duration;

/// Population size N, the planner's default.
const POPULATION: usize = 20;
/// Free nodes m, the paper's starting count.
const NODES: usize = 3;
/// Iterations run before measuring, so the measured step is a mid-run one.
const WARM: usize = 10;

/// Measures one iteration of `opt` on `problem` under an iteration budget of `t`, from the
/// state after [`WARM`] iterations.
fn bench_step<O: Optimizer + Clone>(c: &mut Criterion, id: &str, problem: &PathProblem<'_>, mut opt: O, t: usize) {
    // The driver's own one-iteration step, so the measured work is what `Driver::run` does
    // per iteration (observers aside): the solver's move plus the driver's bookkeeping.
    let driver = Driver::new(t);
    let counted = CountingProblem::new(problem, false);
    let mut rng = rng_from_seed(0);
    let initial = uniform_population(problem, problem.initial_dim(), POPULATION, &mut rng);
    let mut state = driver.start(&mut opt, &counted, initial).expect("a valid population");
    for _ in 0..WARM {
        driver.step(&mut opt, &counted, &mut state, &mut rng).expect("within the budget");
    }
    c.bench_function(id, |b| {
        b.iter_batched(
            || (opt.clone(), state.clone(), rng.clone()),
            |(mut opt, mut state, mut rng)| {
                driver.step(&mut opt, &counted, &mut state, &mut rng).expect("within the budget");
                state
            },
            BatchSize::SmallInput,
        )
    });
}

/// The three optimizers on scenario 1, with the planner's budgets (T = 30; 40 for adaptive).
fn bench_optimizers(c: &mut Criterion) {
    let map = common::map("paper-scenario-1.ron");
    let robot = common::robot("point.urdf");
    let objective = Objective {
        world: &map.world,
        robot: &robot,
        endpoints: endpoints_of(&map),
        config: ObjectiveConfig::default(),
    };
    let problem = PathProblem { objective, initial_nodes: NODES, form: Form::One };
    let lrsma = LrsmaConfig::default();
    bench_step(c, "optimizer_step/sma/s1", &problem, Sma::new(SmaConfig { z: lrsma.z }), 30);
    bench_step(c, "optimizer_step/lrsma/s1", &problem, Lrsma::new(lrsma).expect("valid"), 30);
    let adaptive = AdaptiveConfig { lrsma, rho: 0.9, max_dim: 8 };
    bench_step(c, "optimizer_step/adaptive/s1", &problem, AdaptiveLrsma::new(adaptive).expect("valid"), 40);
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_secs(1)).measurement_time(Duration::from_secs(3));
    targets = bench_optimizers
}
criterion_main!(benches);
