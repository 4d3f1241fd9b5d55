//! LRSMA: SMA with the Lévy-flight and rotation operators of Chen et al. 2024 (§2; paper-spec
//! §6, `docs/paper-spec.md`).
//!
//! SMA alone converges on the leader and then idles there: once the population has contracted,
//! nothing moves it out of a local minimum. LRSMA adds two remedies. A *Lévy flight* (steps
//! drawn from a heavy-tailed distribution: mostly small, occasionally very large) probes around
//! the leader every iteration, and when the leader has stopped improving, a *rotation* shakes
//! the best half of the population, with a *Metropolis* rule that may even accept a worse
//! leader to leave the basin. The archive keeps the best ever, so nothing found is lost.
//!
//! Per iteration, after the SMA move:
//! 1. **Elite variable-neighbourhood Lévy step** on the leader: up to three candidates
//!    `clamp(α (X_b + step · Lévy(β)))`, α = 1 + index · U(0, 0.5); the first improvement wins.
//! 2. **Tolerance-based stagnation**: three consecutive iterations whose leader fitness moved by
//!    less than F_min fire a stagnation.
//! 3. **Rotation perturbation** (on stagnation): the best N·pr individuals each try
//!    `X + ω (R ⊙ X)/‖X‖`, greedily.
//! 4. **Metropolis acceptance** of the rotated population's best as leader, even if worse, with
//!    probability exp(−Δ/λ). The elitist archive keeps the best ever, so the answer never gets
//!    worse.
//!
//! An iteration costs N evaluations (the SMA move) plus 1 to 3 (the Lévy step) plus N·pr when
//! stagnation fires (the rotation).
//!
//! ```
//! use slimepath::optimizer::{rng_from_seed, ConvergenceHistory, Driver, Eval, Event, Lrsma, LrsmaConfig, Problem};
//!
//! /// The sphere Σ (x_i − 2)² in 4-D.
//! struct Sphere;
//! impl Problem for Sphere {
//!     fn initial_dim(&self) -> usize {
//!         4
//!     }
//!     fn bounds(&self, _i: usize) -> (f64, f64) {
//!         (-5.0, 5.0)
//!     }
//!     fn evaluate(&self, x: &[f64]) -> Eval {
//!         Eval { cost: x.iter().map(|v| (v - 2.0).powi(2)).sum(), feasible: true, wants_growth: false }
//!     }
//! }
//!
//! let mut lrsma = Lrsma::new(LrsmaConfig { z: 0.03, ..LrsmaConfig::default() })?;
//! let mut history = ConvergenceHistory::default();
//! let mut rng = rng_from_seed(1);
//! let out = Driver::new(200).run(&mut lrsma, &Sphere, 20, &mut rng, &mut [&mut history])?;
//! assert!(out.state.best.eval.cost < 1e-3, "{}", out.state.best.eval.cost);
//! // The history shows the operators at work: the Lévy step improved the leader, and the
//! // flat stretches near the end fired stagnation and rotations.
//! let events: Vec<Event> = history.records.iter().flat_map(|r| r.events.clone()).collect();
//! assert!(events.iter().any(|e| matches!(e, Event::LevyImproved { .. })));
//! assert!(events.iter().any(|e| matches!(e, Event::Stagnation)));
//! # Ok::<(), slimepath::Error>(())
//! ```

use super::sma::sma_move;
use super::{best_of, CountingProblem, Event, Individual, Optimizer, Rng, State};
use crate::geometry::Real;
use crate::Result;
use rand::RngExt;
use rand_distr::{Distribution, Normal, StandardNormal};
use serde::{Deserialize, Serialize};

/// LRSMA settings (defaults: paper-spec §10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LrsmaConfig {
    /// SMA restart probability z (see [`SmaConfig`](super::SmaConfig)).
    pub z: Real,
    /// Lévy exponent β in (0, 2]: 1.5 (paper-spec A15; the paper's table prints 0.15, which
    /// would make almost every step either tiny or enormous). Smaller β, heavier tails.
    pub beta: Real,
    /// Lévy step as a fraction of each component's range: 0.01 (0.2 on [-10, 10], A16).
    pub step_fraction: Real,
    /// Stagnation counter limit τ_max: stagnation fires on the (τ_max + 1)-th flat iteration
    /// in a row.
    pub tau_max: u32,
    /// Stagnation threshold F_min, fitness units: a leader that moved by less is "flat". For
    /// paths (fitness ≈ length in m plus 1000 × penalties) 1 means "less than a metre".
    pub f_min: Real,
    /// Fraction of the population rotated, pr (the best N·pr individuals).
    pub rotation_fraction: Real,
    /// Range of the rotation magnitude ω, relative: a rotated X moves by up to ω ‖X‖ in norm.
    pub omega: (Real, Real),
    /// Metropolis temperature λ, fitness units: a worse leader by Δ is accepted with
    /// probability exp(−Δ/λ), so λ = 1000 accepts most losses of a few metres.
    pub lambda: Real,
}

impl Default for LrsmaConfig {
    fn default() -> Self {
        LrsmaConfig {
            z: 0.3,
            beta: 1.5,
            step_fraction: 0.01,
            tau_max: 2,
            f_min: 1.0,
            rotation_fraction: 0.5,
            omega: (0.1, 1.0),
            lambda: 1000.0,
        }
    }
}

impl LrsmaConfig {
    /// Checks ranges.
    ///
    /// # Errors
    /// [`crate::Error::InvalidConfig`] naming the field.
    pub fn validate(&self) -> crate::Result<()> {
        let bad = |f: &str, why: &str| Err(crate::Error::config(f, why));
        if !(0.0..=1.0).contains(&self.z) {
            return bad("z", "must lie in [0, 1]");
        }
        if !(self.beta > 0.0 && self.beta <= 2.0) {
            return bad("beta", "must lie in (0, 2]");
        }
        if !(self.step_fraction > 0.0 && self.step_fraction.is_finite()) {
            return bad("step_fraction", "must be positive");
        }
        if !(0.0..=1.0).contains(&self.rotation_fraction) {
            return bad("rotation_fraction", "must lie in [0, 1]");
        }
        if !(self.omega.0 <= self.omega.1 && self.omega.0 >= 0.0) {
            return bad("omega", "must be an increasing, non-negative range");
        }
        if !(self.lambda > 0.0) {
            return bad("lambda", "must be positive");
        }
        Ok(())
    }
}

/// Mantegna's σ_u for a Lévy exponent β (σ_v = 1):
/// `σ_u = (Γ(1 + β) sin(πβ/2) / (Γ((1 + β)/2) β 2^((β−1)/2)))^(1/β)`.
///
/// Mantegna's method draws a Lévy-stable step as `u / |v|^(1/β)` with `u ~ N(0, σ_u²)` and
/// `v ~ N(0, 1)`; this σ_u makes the step's scale match the stable law's.
///
/// ```
/// use slimepath::optimizer::lrsma::mantegna_sigma;
/// // β = 1.5, the default: σ_u ≈ 0.6966 (paper-spec §6.1).
/// assert!((mantegna_sigma(1.5) - 0.696575).abs() < 1e-6);
/// ```
pub fn mantegna_sigma(beta: Real) -> Real {
    let num = gamma(1.0 + beta) * (std::f64::consts::PI * beta / 2.0).sin();
    let den = gamma((1.0 + beta) / 2.0) * beta * 2f64.powf((beta - 1.0) / 2.0);
    (num / den).powf(1.0 / beta)
}

/// Γ(x) for x > 0 (Lanczos, g = 7, 9 terms; ~1e-15 relative). Below ½ it uses the
/// reflection formula Γ(x) Γ(1 − x) = π / sin(πx), where the series is less accurate.
pub fn gamma(x: Real) -> Real {
    const G: Real = 7.0;
    const C: [Real; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as Real);
    }
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

/// Draws Lévy(β) steps with Mantegna's method (see [`mantegna_sigma`]).
#[derive(Debug, Clone, Copy)]
pub struct Levy {
    u: Normal<Real>,
}

impl Levy {
    /// A generator for exponent β.
    pub fn new(beta: Real) -> Self {
        Levy { u: Normal::new(0.0, mantegna_sigma(beta)).expect("σ_u is finite and positive for β in (0, 2]") }
    }

    /// One step u/|v|^{1/β}; `beta` must be the one given to [`Levy::new`]. Draws u, then v,
    /// from `rng`.
    pub fn sample(&self, beta: Real, rng: &mut Rng) -> Real {
        let u = self.u.sample(rng);
        let v: Real = StandardNormal.sample(rng);
        u / v.abs().powf(1.0 / beta)
    }
}

/// Tolerance-based stagnation detection (paper-spec §6.2).
///
/// It compares the leader's fitness at the end of each iteration with the previous one; τ
/// counts the flat iterations in a row (change below F_min), and the detector fires when τ
/// would exceed τ_max, then starts counting again.
///
/// ```
/// use slimepath::optimizer::lrsma::StagnationDetector;
///
/// let mut s = StagnationDetector::default();
/// let (tau_max, f_min) = (2, 1.0);
/// let mut fired = Vec::new();
/// for fitness in [10.0, 9.6, 9.3, 9.1, 5.0, 4.9] {
///     fired.push(s.update(fitness, tau_max, f_min));
///     s.record(fitness);
/// }
/// // No reference at first; then three flat steps fire; a big drop resets τ.
/// assert_eq!(fired, [false, false, false, true, false, false]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StagnationDetector {
    tau: u32,
    previous: Option<Real>,
}

impl StagnationDetector {
    /// Feeds the leader fitness at the end of an iteration; true when stagnation fires.
    pub fn update(&mut self, fitness: Real, tau_max: u32, f_min: Real) -> bool {
        let Some(prev) = self.previous else {
            self.previous = Some(fitness);
            return false;
        };
        let changed = (fitness - prev).abs() >= f_min;
        if changed {
            self.tau = 0;
            false
        } else if self.tau < tau_max {
            self.tau += 1;
            false
        } else {
            self.tau = 0;
            true
        }
    }

    /// Records the fitness that ends the iteration (after rotation and Metropolis).
    pub fn record(&mut self, fitness: Real) {
        self.previous = Some(fitness);
    }

    /// Resets τ and the reference fitness (after a node insertion).
    pub fn reset(&mut self, fitness: Real) {
        self.tau = 0;
        self.previous = Some(fitness);
    }
}

/// The LRSMA operators with their state, shared by [`Lrsma`] and adaptive LRSMA.
#[derive(Debug, Clone)]
pub(crate) struct Operators {
    /// The settings (validated by whoever built this).
    pub config: LrsmaConfig,
    /// The Lévy step generator for `config.beta`.
    levy: Levy,
    /// The stagnation detector; the only memory an LRSMA solver keeps between iterations.
    pub stagnation: StagnationDetector,
}

impl Operators {
    /// The operators for `config`, with a fresh stagnation detector.
    pub fn new(config: LrsmaConfig) -> Self {
        Operators { levy: Levy::new(config.beta), config, stagnation: StagnationDetector::default() }
    }

    /// The elite variable-neighbourhood Lévy step (paper-spec §6.1). Returns the index that
    /// improved, if any. The leader never gets worse here.
    ///
    /// Three neighbourhoods are tried in turn, each scaled by α = 1 + index · U(0, 0.5): the
    /// first is a plain Lévy step around the leader, the later ones also stretch the leader's
    /// position away from the origin, reaching further out. Each candidate is archived, and the
    /// first that beats the leader replaces it (so 1 to 3 evaluations).
    pub fn levy_step(&self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> Option<usize> {
        let dim = state.dim();
        for index in 0..3 {
            let r_l = rng.random_range(0.0..0.5);
            let alpha = 1.0 + index as Real * r_l;
            let mut y: Vec<Real> = (0..dim)
                .map(|j| {
                    let (lo, hi) = problem.bounds(j);
                    let l = self.levy.sample(self.config.beta, rng);
                    alpha * (state.leader.x[j] + self.config.step_fraction * (hi - lo) * l)
                })
                .collect();
            problem.clamp(&mut y);
            let eval = problem.evaluate(&y);
            let cand = Individual { x: y, eval };
            state.archive(&cand);
            if eval.cost < state.leader.eval.cost {
                state.leader = cand;
                return Some(index);
            }
        }
        None
    }

    /// Rotation of the best N·pr individuals, greedy (paper-spec §6.3); returns how many improved.
    ///
    /// Each chosen X becomes `X + ω (R ⊙ X)/‖X‖` with R uniform in [−1, 1] per component and ω
    /// uniform in the configured range: a perturbation proportional to X itself, so it
    /// reshapes the individual rather than translating it. A rotated individual replaces the
    /// original only if it is better; every candidate is archived. An individual at the origin
    /// has no direction to rotate and is skipped (after its ω was drawn, keeping the draws in
    /// step).
    pub fn rotate(&self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> usize {
        let n = state.population.len();
        let k = ((n as Real * self.config.rotation_fraction).round() as usize).min(n);
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| state.population[a].eval.cost.total_cmp(&state.population[b].eval.cost));
        let chosen = &order[..k];
        let mut candidates = Vec::with_capacity(k);
        let mut slots = Vec::with_capacity(k);
        for &i in chosen {
            let x = &state.population[i].x;
            let norm = x.iter().map(|v| v * v).sum::<Real>().sqrt();
            let omega = rng.random_range(self.config.omega.0..=self.config.omega.1);
            if norm == 0.0 {
                continue;
            }
            let mut y: Vec<Real> = x.iter().map(|&v| v + omega * rng.random_range(-1.0..=1.0) * v / norm).collect();
            problem.clamp(&mut y);
            candidates.push(y);
            slots.push(i);
        }
        let evals = problem.evaluate_all(&candidates);
        let mut improved = 0;
        for ((x, eval), i) in candidates.into_iter().zip(evals).zip(slots) {
            let cand = Individual { x, eval };
            state.archive(&cand);
            if eval.cost < state.population[i].eval.cost {
                improved += 1;
                if eval.cost < state.personal_best[i].eval.cost {
                    state.personal_best[i] = cand.clone();
                }
                state.population[i] = cand;
            }
        }
        improved
    }

    /// Metropolis acceptance of the population's best as leader (paper-spec §6.4); true when a
    /// worse leader was accepted.
    ///
    /// A better population best always becomes the leader. A worse one by Δ does with
    /// probability exp(−Δ/λ): the leader may get worse so the next SMA moves are drawn towards
    /// a different basin. A tie always passes (p = 1): the leader becomes the population's best
    /// of equal fitness, which is not reported as worse.
    pub fn metropolis(&self, state: &mut State, rng: &mut Rng) -> bool {
        let best = best_of(&state.population).clone();
        let df = state.leader.eval.cost;
        if best.eval.cost < df {
            state.leader = best;
            return false;
        }
        let p = (-(best.eval.cost - df) / self.config.lambda).exp();
        if rng.random::<Real>() < p {
            let worse = best.eval.cost > df;
            state.leader = best;
            return worse;
        }
        false
    }

    /// Lévy step, stagnation test, rotation and Metropolis: everything LRSMA adds after the SMA
    /// move (paper-spec §8).
    pub fn after_move(&mut self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) {
        if let Some(index) = self.levy_step(problem, state, rng) {
            state.events.push(Event::LevyImproved { index });
        }
        let (tau_max, f_min) = (self.config.tau_max, self.config.f_min);
        if self.stagnation.update(state.leader.eval.cost, tau_max, f_min) {
            state.events.push(Event::Stagnation);
            let improved = self.rotate(problem, state, rng);
            state.events.push(Event::Rotation { improved });
            if self.metropolis(state, rng) {
                state.events.push(Event::MetropolisWorse);
            }
        }
        self.stagnation.record(state.leader.eval.cost);
    }
}

/// LRSMA (fixed dimension), as a solver for the [`Driver`](super::Driver); the module docs
/// show it at work.
#[derive(Debug, Clone)]
pub struct Lrsma {
    ops: Operators,
}

impl Lrsma {
    /// LRSMA with the given settings.
    ///
    /// # Errors
    /// [`crate::Error::InvalidConfig`] for an out-of-range setting.
    pub fn new(config: LrsmaConfig) -> crate::Result<Self> {
        config.validate()?;
        Ok(Lrsma { ops: Operators::new(config) })
    }
}

impl Optimizer for Lrsma {
    fn name(&self) -> &'static str {
        "lrsma"
    }

    fn init(&mut self, problem: &CountingProblem<'_>, initial: Vec<Vec<Real>>) -> Result<State> {
        self.ops.stagnation = StagnationDetector::default();
        State::new(problem, initial)
    }

    fn next_iter(&mut self, problem: &CountingProblem<'_>, state: &mut State, rng: &mut Rng) -> Result<()> {
        sma_move(problem, state, self.ops.config.z, rng)?;
        self.ops.after_move(problem, state, rng);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::testfns::TestFn;
    use super::super::{rng_from_seed, Driver, Problem};
    use super::*;

    #[test]
    fn mantegna_sigma_matches_paper_spec() {
        assert!((mantegna_sigma(1.5) - 0.696575).abs() < 5e-7, "{}", mantegna_sigma(1.5));
        assert!((mantegna_sigma(0.15) - 4.623775).abs() < 5e-6, "{}", mantegna_sigma(0.15));
        assert!((gamma(5.0) - 24.0).abs() < 1e-12);
        assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn stagnation_fires_after_three_flat_iterations_and_not_before() {
        let mut s = StagnationDetector::default();
        assert!(!s.update(10.0, 2, 1.0)); // first iteration: no reference yet
        s.record(10.0);
        assert!(!s.update(9.5, 2, 1.0)); // τ = 1
        s.record(9.5);
        assert!(!s.update(9.2, 2, 1.0)); // τ = 2
        s.record(9.2);
        assert!(s.update(9.0, 2, 1.0)); // fires, τ back to 0
        s.record(9.0);
        assert!(!s.update(8.9, 2, 1.0));
        s.record(8.9);
        assert!(!s.update(7.0, 2, 1.0)); // a change of 1.9 resets τ
        s.record(7.0);
        assert!(!s.update(7.0, 2, 1.0));
        s.record(7.0);
        assert!(!s.update(7.0, 2, 1.0));
        s.record(7.0);
        assert!(s.update(7.0, 2, 1.0));
    }

    #[test]
    fn levy_step_never_worsens_the_leader_and_keeps_the_better_candidate() {
        let f = TestFn { dim: 4, rastrigin: false, shift: 1.0 };
        let mut rng = rng_from_seed(3);
        let ops = Operators::new(LrsmaConfig::default());
        let problem = CountingProblem::new(&f, false);
        let init = super::super::uniform_population(&f, 4, 10, &mut rng);
        let mut state = State::new(&problem, init).unwrap();
        let mut improved_once = false;
        for _ in 0..200 {
            let before = state.leader.eval.cost;
            let out = ops.levy_step(&problem, &mut state, &mut rng);
            assert!(state.leader.eval.cost <= before);
            assert_eq!(out.is_some(), state.leader.eval.cost < before);
            assert_eq!(f.evaluate(&state.leader.x).cost, state.leader.eval.cost);
            improved_once |= out.is_some();
        }
        assert!(improved_once);
    }

    #[test]
    fn rotation_is_greedy() {
        let f = TestFn { dim: 4, rastrigin: true, shift: 0.3 };
        let mut rng = rng_from_seed(5);
        let ops = Operators::new(LrsmaConfig::default());
        let problem = CountingProblem::new(&f, false);
        let init = super::super::uniform_population(&f, 4, 20, &mut rng);
        let mut state = State::new(&problem, init).unwrap();
        let before: Vec<Real> = state.population.iter().map(|i| i.eval.cost).collect();
        let evals = problem.evaluations();
        ops.rotate(&problem, &mut state, &mut rng);
        assert_eq!(problem.evaluations(), evals + 10);
        for (i, ind) in state.population.iter().enumerate() {
            assert!(ind.eval.cost <= before[i]);
        }
    }

    #[test]
    fn lrsma_converges_on_sphere_and_rastrigin() {
        let sphere = TestFn { dim: 6, rastrigin: false, shift: 1.3 };
        let rastrigin = TestFn { dim: 4, rastrigin: true, shift: 0.5 };
        for seed in 0..5 {
            let mut rng = rng_from_seed(seed);
            let cfg = LrsmaConfig { z: 0.03, ..Default::default() };
            let out = Driver::new(300).run(&mut Lrsma::new(cfg).unwrap(), &sphere, 30, &mut rng, &mut []).unwrap();
            assert!(out.state.best.eval.cost < 1e-3, "sphere seed {seed}: {}", out.state.best.eval.cost);
            let out = Driver::new(500).run(&mut Lrsma::new(cfg).unwrap(), &rastrigin, 40, &mut rng, &mut []).unwrap();
            assert!(out.state.best.eval.cost < 1e-3, "rastrigin seed {seed}: {}", out.state.best.eval.cost);
        }
    }

    #[test]
    fn invalid_settings_are_rejected() {
        assert!(Lrsma::new(LrsmaConfig { beta: 0.0, ..Default::default() }).is_err());
        assert!(Lrsma::new(LrsmaConfig { lambda: -1.0, ..Default::default() }).is_err());
    }
}
