//! Typed verdicts: what the certifier could show about one property of a path.
//!
//! A proof can end three ways, and they must not be confused:
//!
//! - **Proven**: the property holds everywhere on the continuous path.
//! - **Violated**: a point on the path where it fails was found, with *where* and *by how much*.
//! - **Unproven**: neither; the certifier ran out of budget, met a cusp, or its arithmetic gave
//!   NaN. The path may be fine, but nothing was shown.
//!
//! Feasibility needs *Proven* for every property; *Violated* and *Unproven* both make a path
//! infeasible, but they call for different remedies (move the path away from the obstacle, or
//! raise a budget), which is why a boolean is not enough. This follows parry's
//! `ShapeCastStatus`, which tells "converged" from "out of iterations" from "failed".
//!
//! NaN is always *Unproven*: every comparison with NaN is false, so code that asks "is the
//! bound above the limit?" would otherwise read NaN as "no, so it is within", and `f64::max`
//! silently drops a NaN operand. The helpers here make that mapping once.
//!
//! ```
//! use slimepath::certify::{At, Verdict, Why};
//!
//! let hit = Verdict::Violated { at: At::Arc { s: 3.5 }, by: 0.02 };
//! let budget = Verdict::Unproven { why: Why::StepBudget { s: 7.0 } };
//! // A conjunction is violated as soon as one part is, whatever the other says.
//! assert_eq!(budget.and(hit), hit);
//! assert_eq!(Verdict::Proven.and(budget), budget);
//! assert!(Verdict::Proven.and(Verdict::Proven).is_proven());
//! // A NaN margin proves nothing.
//! assert_eq!(Verdict::from_margin(f64::NAN, At::Arc { s: 0.0 }), Verdict::Unproven { why: Why::NotANumber });
//! ```

use crate::geometry::Real;
use serde::Serialize;

/// Where along the path a [`Verdict::Violated`] points.
///
/// Serialised without a tag, as `{"s": 3.5}` or `{"index": 4}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum At {
    /// At arc length `s` from the start of the path, m (along the root link's trace; a turn in
    /// place has no length, so it sits at the arc length of its vertex).
    Arc {
        /// Arc length from the start, m.
        s: Real,
    },
    /// At a sample (waypoint) of the path, by its index from 0 at the start.
    Sample {
        /// Index into the waypoints.
        index: usize,
    },
}

/// Why a property was neither proven nor violated.
///
/// Serialised as an object with a `reason` tag, e.g. `{"reason": "step_budget", "s": 12.5}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
#[non_exhaustive]
pub enum Why {
    /// The budget of clearance queries ([`super::CertifyConfig::max_steps`]) ran out; the sweep
    /// had reached arc length `s`, m.
    StepBudget {
        /// How far the sweep got, m.
        s: Real,
    },
    /// The curve's speed vanishes at arc length `s` (a cusp): the heading, and with it the
    /// footprint, jumps there, which no sweep can bound. A robot would have to spin in place.
    Cusp {
        /// Where, m.
        s: Real,
    },
    /// The bounds check's branch and bound ran out of subdivisions near arc length `s`: the
    /// footprint grazes a wall too closely to separate inside from outside.
    SubdivisionBudget {
        /// Where, m.
        s: Real,
    },
    /// A quantity the proof needs came out NaN, or infinite where it must be finite (a curve
    /// whose coordinates overflow when squared): the arithmetic shows nothing either way.
    NotANumber,
    /// The curvature's proven upper bound `bound` (1/m) is above the limit, but no value found
    /// on the curve is: the branch and bound could not close the gap within its budget.
    LooseBound {
        /// The proven upper bound, 1/m.
        bound: Real,
    },
}

/// The certifier's answer about one property (collision, bounds, curvature) of a path.
///
/// Serialised with a `verdict` tag: `{"verdict": "proven"}`,
/// `{"verdict": "violated", "at": {"s": 3.5}, "by": 0.02}` or
/// `{"verdict": "unproven", "why": {"reason": "step_budget", "s": 7.0}}`. An infinite `by` (a
/// corner's curvature) is written as `null`, as JSON has no infinity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// The property holds on the whole continuous path.
    Proven,
    /// The property fails at `at`, by `by`: a penetration depth or a bounds overshoot in m, or
    /// a curvature excess over the limit in 1/m.
    Violated {
        /// Where the failure was found (the first one along the path for collision and bounds).
        at: At,
        /// By how much: m for collision and bounds, 1/m for curvature.
        by: Real,
    },
    /// Neither shown: see [`Why`].
    Unproven {
        /// What stopped the proof.
        why: Why,
    },
}

impl Verdict {
    /// True when the property was proven.
    pub fn is_proven(&self) -> bool {
        matches!(self, Verdict::Proven)
    }

    /// True when a violation was found.
    pub fn is_violated(&self) -> bool {
        matches!(self, Verdict::Violated { .. })
    }

    /// True when nothing could be shown.
    pub fn is_unproven(&self) -> bool {
        matches!(self, Verdict::Unproven { .. })
    }

    /// The verdict on "both properties hold": violated as soon as either is (this one's
    /// violation first), else unproven as soon as either is, else proven.
    ///
    /// A violation wins over an unproven part because one counterexample settles a
    /// conjunction, whatever the other part would have shown.
    pub fn and(self, other: Verdict) -> Verdict {
        match (self, other) {
            (v @ Verdict::Violated { .. }, _) | (_, v @ Verdict::Violated { .. }) => v,
            (u @ Verdict::Unproven { .. }, _) | (_, u @ Verdict::Unproven { .. }) => u,
            _ => Verdict::Proven,
        }
    }

    /// The verdict on "`margin` ≥ 0", where a negative margin is a violation by `-margin` at
    /// `at`, and NaN is [`Why::NotANumber`].
    pub fn from_margin(margin: Real, at: At) -> Verdict {
        if margin.is_nan() {
            Verdict::Unproven { why: Why::NotANumber }
        } else if margin < 0.0 {
            Verdict::Violated { at, by: -margin }
        } else {
            Verdict::Proven
        }
    }
}

/// `a.max(b)`, except that NaN in either is NaN: a bound accumulated with `f64::max` would drop
/// a NaN operand and so claim more than was shown.
pub(crate) fn max_or_nan(a: Real, b: Real) -> Real {
    if a.is_nan() || b.is_nan() {
        Real::NAN
    } else {
        a.max(b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_conjunction_is_violated_by_either_part_and_unproven_only_without_a_violation() {
        let hit = |s| Verdict::Violated { at: At::Arc { s }, by: 0.1 };
        let budget = Verdict::Unproven { why: Why::StepBudget { s: 1.0 } };
        assert_eq!(hit(1.0).and(hit(2.0)), hit(1.0), "the first violation is kept");
        assert_eq!(budget.and(hit(2.0)), hit(2.0));
        assert_eq!(hit(2.0).and(budget), hit(2.0));
        assert_eq!(Verdict::Proven.and(budget), budget);
        assert_eq!(budget.and(Verdict::Proven), budget);
        assert_eq!(Verdict::Proven.and(Verdict::Proven), Verdict::Proven);
    }

    #[test]
    fn nan_never_counts_as_within_a_bound() {
        let at = At::Sample { index: 3 };
        assert_eq!(Verdict::from_margin(Real::NAN, at), Verdict::Unproven { why: Why::NotANumber });
        assert_eq!(Verdict::from_margin(-0.25, at), Verdict::Violated { at, by: 0.25 });
        assert_eq!(Verdict::from_margin(0.0, at), Verdict::Proven);
        assert!(max_or_nan(1.0, Real::NAN).is_nan() && max_or_nan(Real::NAN, 1.0).is_nan());
        assert_eq!(max_or_nan(1.0, 2.0), 2.0);
        // What the helper exists for: f64::max forgets the NaN.
        assert_eq!(1.0_f64.max(Real::NAN), 1.0);
    }

    #[test]
    fn verdicts_serialise_with_a_tag_and_their_place() {
        let j = |v: &Verdict| serde_json::to_string(v).unwrap();
        assert_eq!(j(&Verdict::Proven), r#"{"verdict":"proven"}"#);
        assert_eq!(
            j(&Verdict::Violated { at: At::Arc { s: 3.5 }, by: 0.02 }),
            r#"{"verdict":"violated","at":{"s":3.5},"by":0.02}"#
        );
        assert_eq!(
            j(&Verdict::Unproven { why: Why::StepBudget { s: 7.0 } }),
            r#"{"verdict":"unproven","why":{"reason":"step_budget","s":7.0}}"#
        );
        assert_eq!(
            j(&Verdict::Violated { at: At::Sample { index: 2 }, by: Real::INFINITY }),
            r#"{"verdict":"violated","at":{"index":2},"by":null}"#
        );
    }
}
