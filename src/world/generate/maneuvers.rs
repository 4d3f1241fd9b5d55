//! The kinds that need reversing or turning on the spot (issue 12): a dead end, parallel and
//! perpendicular parking, a U-turn in a closed corridor and a start facing a wall
//! ([`super::MapKind`] describes each layout).
//!
//! In lanes of their suite maps (`maps/reverse/`: 3 m for ackermann-car, scaled by 1.55, 1.25
//! and 0.65 for large-car, forklift and rect-diffdrive), the suite's robots reach at most
//! 0.37 l ahead of `base_link`, 0.27 l behind it (the forklift's counterweight) and 0.112 l to
//! either side, and their turning radii are 0.51–0.55 l: the goal poses below leave room for
//! all four, and every corridor, street and aisle (l wide) is narrower than twice their turning
//! radius, so none of them can turn round in one without reversing or turning on the spot.

use super::{lanes, mm, rect, Layout};
use crate::geometry::{Point, Real};
use crate::world::ObstacleShape;
use rand::RngExt;
use rand_pcg::Pcg64;
use std::f64::consts::{FRAC_PI_2, PI};

/// Wall thickness of the maneuver kinds, lanes.
const WALL: Real = 0.15;

/// One of the four axis headings, rad.
fn axis_heading(rng: &mut Pcg64) -> Real {
    [0.0, FRAC_PI_2, PI, -FRAC_PI_2][rng.random_range(0..4usize)]
}

/// Up to `n` parked boxes (0.45 × 0.25 l, long side along x or y) with their centres in the
/// area `(x0, y0, x1, y1)`, each centre at least `r` from the point of each `(p, r)` in `keep`
/// and a lane from the other boxes' centres: at most 200 draws, so a crowded area gets fewer.
fn parked_boxes(
    rng: &mut Pcg64,
    l: Real,
    n: usize,
    area: (Real, Real, Real, Real),
    keep: &[(Point, Real)],
) -> Vec<ObstacleShape> {
    let (x0, y0, x1, y1) = area;
    let mut centres: Vec<Point> = Vec::new();
    let mut out = Vec::new();
    for _ in 0..200 {
        if out.len() == n {
            break;
        }
        let c = Point::new(mm(rng.random_range(x0..x1)), mm(rng.random_range(y0..y1)));
        let along_x = rng.random_bool(0.5);
        if keep.iter().any(|&(p, r)| (c - p).length() < r) || centres.iter().any(|&q| (c - q).length() < l) {
            continue;
        }
        let (a, b) = if along_x { (0.225 * l, 0.125 * l) } else { (0.125 * l, 0.225 * l) };
        centres.push(c);
        out.push(rect(c.x - a, c.y - b, c.x + a, c.y + b));
    }
    out
}

/// [`MapKind::DeadEnd`](super::MapKind::DeadEnd): see its docs for the layout.
pub(super) fn dead_end(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (yard_w, yard_h) = (lanes(rng, l, 4.0, 5.0), lanes(rng, l, 4.0, 5.0));
    let len = lanes(rng, l, 3.0, 5.0);
    // The corridor's centre line, at least a lane from the yard's top and bottom.
    let yc = mm(rng.random_range(l..yard_h - l));
    let (w, h) = (mm(yard_w + len + t), yard_h);
    let (lo, hi) = (yc - l / 2.0, yc + l / 2.0);
    let mut obstacles = vec![rect(yard_w, 0.0, w, lo), rect(yard_w, hi, w, h), rect(yard_w + len, lo, w, hi)];
    let start = (mm(yard_w + len - 0.55 * l), yc, 0.0);
    let goal = Point::new(mm(rng.random_range(0.8 * l..yard_w - 1.5 * l)), mm(rng.random_range(0.8 * l..h - 0.8 * l)));
    let heading = axis_heading(rng);
    let count = rng.random_range(0..=2usize);
    let keep = [(goal, 1.2 * l), (Point::new(yard_w, yc), 1.8 * l)];
    obstacles.extend(parked_boxes(rng, l, count, (0.5 * l, 0.5 * l, yard_w - 0.5 * l, h - 0.5 * l), &keep));
    Layout { size: (w, h), start, goal: (goal.x, goal.y, Some(heading)), obstacles }
}

/// [`MapKind::ParallelParking`](super::MapKind::ParallelParking): see its docs for the layout.
pub(super) fn parallel_parking(rng: &mut Pcg64, l: Real) -> Layout {
    // Curb and sidewalk walls, the parking lane against the curb, the driving lane above it.
    let (c, p) = (mm(WALL * l), mm(0.3 * l));
    let n = rng.random_range(5..=7usize);
    // The slot is the gap before box `k`: at least two boxes before it and one after.
    let k = rng.random_range(2..n);
    let mut x = mm(1.5 * l);
    let mut obstacles = Vec::new();
    let mut goal_x = 0.0;
    for i in 0..n {
        if i == k {
            let slot = lanes(rng, l, 0.72, 0.82);
            // The same margin, (slot − 0.62 l) / 2, behind the forklift's counterweight
            // (0.27 l behind base_link) and ahead of the large car's bumper (0.37 l ahead).
            goal_x = mm(x + 0.3 * l + (slot - 0.7 * l) / 2.0);
            x = mm(x + slot);
        } else if i > 0 {
            x = mm(x + lanes(rng, l, 0.08, 0.2));
        }
        let (len, depth) = (lanes(rng, l, 0.4, 0.48), lanes(rng, l, 0.22, 0.26));
        obstacles.push(rect(x, c + (p - depth) / 2.0, x + len, c + (p + depth) / 2.0));
        x = mm(x + len);
    }
    let (w, h) = (mm(x + 1.5 * l), mm(2.0 * c + p + l));
    obstacles.push(rect(0.0, 0.0, w, c));
    obstacles.push(rect(0.0, h - c, w, h));
    Layout {
        size: (w, h),
        start: (mm(0.6 * l), mm(c + p + 0.5 * l), 0.0),
        goal: (goal_x, mm(c + p / 2.0), Some(0.0)),
        obstacles,
    }
}

/// [`MapKind::PerpendicularParking`](super::MapKind::PerpendicularParking): see its docs for the layout.
pub(super) fn perpendicular_parking(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (sw, sd) = (mm(0.42 * l), mm(0.65 * l));
    let n = rng.random_range(6..=9usize);
    let goal_stall = rng.random_range(1..n - 1);
    let x0 = mm(1.5 * l);
    let (w, h) = (mm(2.0 * x0 + n as Real * sw), mm(2.0 * t + sd + l));
    let mut obstacles = vec![rect(0.0, 0.0, w, t), rect(0.0, h - t, w, h)];
    let mut goal = (0.0, 0.0, None);
    for j in 0..n {
        let cx = x0 + (j as Real + 0.5) * sw;
        // Every stall draws the same numbers, so the goal stall does not shift the others.
        let occupied = rng.random_bool(0.7);
        let dx = rng.random_range(-0.03..0.03) * sw;
        if j == goal_stall {
            // base_link 0.31 l from the back wall, facing the aisle: 0.04 l to spare behind the
            // forklift; the cars' bumpers reach at most 0.03 l past the stall's mouth.
            goal = (mm(cx), mm(t + 0.31 * l), Some(FRAC_PI_2));
        } else if occupied || j.abs_diff(goal_stall) == 1 {
            // The goal's neighbours are always taken: a tight stall.
            obstacles.push(rect(cx + dx - 0.36 * sw, t + 0.05 * sd, cx + dx + 0.36 * sw, t + 0.85 * sd));
        }
    }
    Layout { size: (w, h), start: (mm(0.6 * l), mm(t + sd + 0.5 * l), 0.0), goal, obstacles }
}

/// [`MapKind::UTurn`](super::MapKind::UTurn): see its docs for the layout.
pub(super) fn u_turn(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let len = lanes(rng, l, 6.0, 9.0);
    let (w, h) = (mm(len + 2.0 * t), mm(l + 2.0 * t));
    let mut obstacles =
        vec![rect(0.0, 0.0, w, t), rect(0.0, h - t, w, h), rect(0.0, t, t, h - t), rect(w - t, t, w, h - t)];
    let y = mm(t + 0.5 * l);
    let sx = mm(rng.random_range(t + 2.5 * l..t + len - 3.0 * l));
    let gx = mm(sx - lanes(rng, l, 1.2, 2.0));
    // A box against one wall or the other, 0.6 × 0.25 l, beyond the turn on either side.
    let mut side_box = |rng: &mut Pcg64, lo: Real, hi: Real| {
        let present = rng.random_bool(0.5) && lo < hi;
        let x = if lo < hi { rng.random_range(lo..hi) } else { lo };
        let top = rng.random_bool(0.5);
        if present {
            let (ya, yb) = if top { (h - t - 0.25 * l, h - t) } else { (t, t + 0.25 * l) };
            obstacles.push(rect(x - 0.3 * l, ya, x + 0.3 * l, yb));
        }
    };
    side_box(rng, sx + 2.0 * l, w - t - 0.6 * l);
    side_box(rng, t + 0.6 * l, gx - 1.5 * l);
    Layout { size: (w, h), start: (sx, y, 0.0), goal: (gx, y, Some(PI)), obstacles }
}

/// [`MapKind::FacingWall`](super::MapKind::FacingWall): see its docs for the layout.
pub(super) fn facing_wall(rng: &mut Pcg64, l: Real) -> Layout {
    let t = mm(WALL * l);
    let (w, h) = (lanes(rng, l, 5.0, 7.0), lanes(rng, l, 3.5, 4.5));
    let mut obstacles = vec![rect(0.0, h - t, w, h)];
    let start = Point::new(mm(rng.random_range(1.5 * l..w - 1.5 * l)), mm(h - t - 0.45 * l));
    // The goal at least 1.5 l to the side of the start: the first such draw of 100, else the
    // farthest.
    let mut goal = Point::new(0.0, 0.0);
    let mut best = -1.0;
    for _ in 0..100 {
        let g = Point::new(mm(rng.random_range(0.8 * l..w - 0.8 * l)), mm(rng.random_range(0.8 * l..h - t - 1.5 * l)));
        let d = (g.x - start.x).abs();
        if d > best {
            (goal, best) = (g, d);
        }
        if d >= 1.5 * l {
            break;
        }
    }
    let heading = axis_heading(rng);
    let count = rng.random_range(2..=4usize);
    let keep = [(start, 1.3 * l), (goal, 1.2 * l)];
    obstacles.extend(parked_boxes(rng, l, count, (0.5 * l, 0.5 * l, w - 0.5 * l, h - t - 0.8 * l), &keep));
    Layout { size: (w, h), start: (start.x, start.y, FRAC_PI_2), goal: (goal.x, goal.y, Some(heading)), obstacles }
}
