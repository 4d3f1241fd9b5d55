//! What the paper reports: the tables a reproduced row belongs to, and the paper's own numbers
//! for it (paper-spec §10b), printed beside the measured ones.
//!
//! The values are transcribed from Chen et al. 2024, Tables 2–5, including their oddities: the
//! paper's average time for scenario 1's `lrsma-m3` (3.75 s) is below its own minimum
//! (3.76 s), which the report marks with †, and Table 5's totals are the sums of the
//! sub-methods' *minimum* times (3.76 + 4.17 + 9.98 = 17.91 s for scenario 1's LRSMA).
//!
//! ```
//! use slimepath::reproduce::{paper_row, TableId};
//!
//! let row = paper_row(TableId::T2, 1, "adaptive").unwrap();
//! assert_eq!((row.m, row.min_length, row.max_curvature), ("[3,4]", 31.72, 0.85));
//! assert!(row.meets); // the paper says its best path meets κ ≤ 1
//! assert!(paper_row(TableId::T2, 2, "adaptive").is_none()); // Table 2 is scenario 1 only
//! ```

use crate::geometry::Real;

/// The table a row belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableId {
    /// Table 2: scenario 1, fixed-m LRSMA and adaptive LRSMA.
    T2,
    /// Table 3: scenario 2, the same methods.
    T3,
    /// Table 4: curvature-constrained LRSMA (form 2).
    T4,
    /// Table 5: the final selection.
    T5,
    /// The cubic-spline ("B-spline") baseline of §4.2 (no table in the paper).
    Spline,
}

/// What the paper reports for a row (paper-spec §10b); times in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperRow {
    /// The paper's m column.
    pub m: &'static str,
    /// Minimum length, m.
    pub min_length: Real,
    /// Average length, m.
    pub avg_length: Option<Real>,
    /// κ_max of the best path, 1/m.
    pub max_curvature: Real,
    /// Whether the paper says the best path meets κ ≤ 1.
    pub meets: bool,
    /// Minimum time, s.
    pub min_time_s: Option<Real>,
    /// Average time, s.
    pub avg_time_s: Option<Real>,
    /// Table 5's total planning time, s.
    pub total_time_s: Option<Real>,
}

/// The paper's reported values for `label` on `scenario` in `table`, if it reports any.
pub fn paper_row(table: TableId, scenario: u8, label: &str) -> Option<PaperRow> {
    let row = |m, min_length, avg_length, max_curvature, meets, min_t, avg_t, total| PaperRow {
        m,
        min_length,
        avg_length,
        max_curvature,
        meets,
        min_time_s: min_t,
        avg_time_s: avg_t,
        total_time_s: total,
    };
    Some(match (table, scenario, label) {
        (TableId::T2, 1, "lrsma-m3") => row("3", 31.56, Some(32.96), 1.12, false, Some(3.76), Some(3.75), None),
        (TableId::T2, 1, "lrsma-m4") => row("4", 31.73, Some(33.96), 0.96, true, Some(4.17), Some(4.00), None),
        (TableId::T2, 1, "adaptive") => row("[3,4]", 31.72, Some(35.96), 0.85, true, Some(5.44), Some(5.58), None),
        (TableId::T3, 2, "lrsma-m3") => row("3", 31.89, Some(34.70), 1.31, false, Some(2.48), Some(2.33), None),
        (TableId::T3, 2, "lrsma-m4") => row("4", 32.05, Some(35.00), 0.97, true, Some(2.54), Some(2.53), None),
        (TableId::T3, 2, "adaptive") => row("[3,4]", 32.08, Some(35.00), 0.78, true, Some(3.09), Some(3.68), None),
        (TableId::T4, 1, "form2") => row("3", 32.52, None, 0.95, true, Some(9.98), None, None),
        (TableId::T4, 2, "form2") => row("3", 33.22, None, 0.91, true, Some(8.56), None, None),
        (TableId::T5, 1, FINAL_BASELINE) => row("4", 31.73, None, 0.84, true, None, None, Some(17.91)),
        (TableId::T5, 1, FINAL_ADAPTIVE) => row("4", 31.72, None, 0.85, true, None, None, Some(15.42)),
        (TableId::T5, 2, FINAL_BASELINE) => row("4", 32.05, None, 0.97, true, None, None, Some(13.58)),
        (TableId::T5, 2, FINAL_ADAPTIVE) => row("4", 32.08, None, 0.78, true, None, None, Some(11.65)),
        _ => return None,
    })
}

/// Table 5's label of the baseline's final selection (`paper-baseline`).
pub const FINAL_BASELINE: &str = "LRSMA (final)";
/// Table 5's label of the adaptive method's final selection (`paper`).
pub const FINAL_ADAPTIVE: &str = "adaptive (final)";

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row the paper has is transcribed, and Table 5's total is the sum of minimum times.
    #[test]
    fn the_paper_rows_are_all_there() {
        for (t, s) in [(TableId::T2, 1), (TableId::T3, 2)] {
            for m in ["lrsma-m3", "lrsma-m4", "adaptive"] {
                assert!(paper_row(t, s, m).is_some());
            }
        }
        for s in 1..=2 {
            assert!(paper_row(TableId::T4, s, "form2").is_some());
            assert!(paper_row(TableId::T5, s, FINAL_BASELINE).is_some());
            assert!(paper_row(TableId::T5, s, FINAL_ADAPTIVE).is_some());
        }
        // Table 5's totals are the sums of the minimum times (paper-spec §9.4).
        let t = |tab, s, m| paper_row(tab, s, m).unwrap().min_time_s.unwrap();
        let total = paper_row(TableId::T5, 1, FINAL_BASELINE).unwrap().total_time_s.unwrap();
        let sum = t(TableId::T2, 1, "lrsma-m3") + t(TableId::T2, 1, "lrsma-m4") + t(TableId::T4, 1, "form2");
        assert!((total - sum).abs() < 1e-9);
    }
}
