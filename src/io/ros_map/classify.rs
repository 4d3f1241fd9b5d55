//! Pixel classification: a pixel's value (and alpha) to free, occupied or unknown, exactly as
//! Nav2's `loadMapFromFile` (`nav2_map_server/src/map_io.cpp`) decides it.
//!
//! With `shade` the mean of the colour channels over the largest value (0 black, 1 white):
//!
//! ```text
//! trinary, scale:  occ = negate ? shade : 1 − shade
//!                  occupied if occ > occupied_thresh, free if occ < free_thresh, else unknown
//! raw:             percent = round(shade · 255); unknown above 100, else occ = percent / 100
//! alpha:           trinary: a fourth channel in the mean; scale: not opaque → unknown;
//!                  raw: ignored
//! ```
//!
//! With the usual thresholds (0.65, 0.196), map_saver's colours come out as they should: black
//! (0) occupied, white (254) free, the grey 205 unknown.

use super::{Cell, RosMapMeta};
use crate::geometry::Real;

/// A pixel's cell, from the mean of its colour channels `mean` (0 to `maxval`) and its alpha
/// (`None` without an alpha channel), as Nav2's `loadMapFromFile` computes it (module docs).
/// For grey images the "mean" is the grey value itself; for RGB images rounding the mean
/// would misclassify pixels at a threshold, so PNG colour images use [`classify_shade`].
pub(super) fn classify(mean: u32, alpha: Option<u32>, maxval: u32, meta: &RosMapMeta) -> Cell {
    classify_shade(mean as Real, alpha, maxval, meta)
}

/// [`classify`] with the channel mean as a real number (an RGB mean need not be whole).
///
/// The comparisons are strict on both sides, as in map_io.cpp: an occupancy exactly at a
/// threshold is unknown. In `raw` mode the thresholds still apply to percent / 100, so a raw
/// map with the usual thresholds has cells of 66 % and more occupied, 19 % and less free.
pub(super) fn classify_shade(mean: Real, alpha: Option<u32>, maxval: u32, meta: &RosMapMeta) -> Cell {
    let max = maxval as Real;
    let occ = match meta.mode.as_str() {
        "raw" => {
            // map_io.cpp: occ_percent = round(shade * 255), alpha ignored.
            let percent = (mean / max * 255.0).round();
            if percent > 100.0 {
                return Cell::Unknown;
            }
            percent / 100.0
        }
        mode => {
            let shade = match alpha {
                // map_io.cpp, trinary: alpha is a fourth channel in the mean.
                Some(a) if mode == "trinary" => (3.0 * mean + a as Real) / (4.0 * max),
                // map_io.cpp, scale: a pixel that is not opaque is unknown.
                Some(a) if a != maxval => return Cell::Unknown,
                _ => mean / max,
            };
            if meta.negate {
                shade
            } else {
                1.0 - shade
            }
        }
    };
    if occ > meta.occupied_thresh {
        Cell::Occupied
    } else if occ < meta.free_thresh {
        Cell::Free
    } else {
        Cell::Unknown
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::meta;
    use super::*;

    /// map_saver's colours, negation, raw percentages (8 and 16 bit) and the three alpha rules.
    #[test]
    fn nav2_classification() {
        let m = meta();
        assert_eq!(classify(0, None, 255, &m), Cell::Occupied); // black
        assert_eq!(classify(254, None, 255, &m), Cell::Free); // white
        assert_eq!(classify(205, None, 255, &m), Cell::Unknown); // map_saver's grey
        let negated = RosMapMeta { negate: true, ..meta() };
        assert_eq!(classify(0, None, 255, &negated), Cell::Free);
        let raw = RosMapMeta { mode: "raw".into(), ..meta() };
        assert_eq!(classify(100, None, 255, &raw), Cell::Occupied);
        assert_eq!(classify(0, None, 255, &raw), Cell::Free);
        assert_eq!(classify(101, None, 255, &raw), Cell::Unknown);
        // 16-bit raw: the percent is round(shade · 255), as map_io.cpp computes it.
        assert_eq!(classify(25700, None, 65535, &raw), Cell::Occupied); // 100 %
        assert_eq!(classify(25957, None, 65535, &raw), Cell::Unknown); // 101 %

        // Alpha: trinary averages it in (white, transparent: shade 3/4, occ 0.25, unknown at
        // free_thresh 0.196); scale makes a pixel that is not opaque unknown; raw ignores it.
        assert_eq!(classify(255, Some(0), 255, &m), Cell::Unknown);
        assert_eq!(classify(255, Some(255), 255, &m), Cell::Free);
        assert_eq!(classify(0, Some(0), 255, &m), Cell::Occupied);
        let scale = RosMapMeta { mode: "scale".into(), ..meta() };
        assert_eq!(classify(255, Some(254), 255, &scale), Cell::Unknown);
        assert_eq!(classify(255, Some(255), 255, &scale), Cell::Free);
        assert_eq!(classify(0, Some(0), 255, &raw), Cell::Free);
    }
}
