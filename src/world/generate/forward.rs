//! The forward kinds with fixed headings: parking lots, rack aisles, clutter, a serpentine
//! corridor and a race-track loop ([`super::MapKind`] describes each layout). Every dimension
//! is a multiple of the lane `l` (m), drawn from the map's one random stream in a fixed order,
//! and rounded to the millimetre ([`mm`]) before it is used.

use super::polygons::convex_polygon_of;
use super::{lanes, mm, rect, Layout};
use crate::error::{Error, Result};
use crate::geometry::{Point, Real};
use crate::world::ObstacleShape;
use rand::RngExt;
use rand_pcg::Pcg64;
use std::f64::consts::{FRAC_PI_2, PI};

/// [`MapKind::Parking`](super::MapKind::Parking): see its docs for the layout.
pub(super) fn parking(rng: &mut Pcg64, l: Real) -> Layout {
    let (sw, sd) = (mm(0.55 * l), mm(0.8 * l));
    let n = rng.random_range(6..=9usize);
    let double_rows = rng.random_range(1..=2usize);
    let (w, h) = (mm(2.0 * l + n as Real * sw), mm(l + double_rows as Real * (2.0 * sd + l)));
    let rows = 2 * double_rows;
    let goal_stall = rng.random_range(0..rows * n);
    let mut obstacles = Vec::new();
    let mut goal = (0.0, 0.0, None);
    for row in 0..rows {
        // Row 2k is the lower half of double row k, opening down onto the aisle below it;
        // row 2k + 1 the upper half, opening up.
        let upper = row % 2 == 1;
        let y0 = l + (row / 2) as Real * (2.0 * sd + l) + if upper { sd } else { 0.0 };
        for j in 0..n {
            let (cx, cy) = (l + (j as Real + 0.5) * sw, y0 + sd / 2.0);
            // Every stall draws the same numbers, empty or not, so the goal stall does not
            // shift the other cars.
            let empty = rng.random_bool(0.25);
            let (dx, dy, a) =
                (rng.random_range(-0.03..0.03) * sw, rng.random_range(-0.02..0.02) * sd, rng.random_range(-0.03..0.03));
            if row * n + j == goal_stall {
                goal = (mm(cx), mm(cy), Some(if upper { -FRAC_PI_2 } else { FRAC_PI_2 }));
            } else if !empty {
                obstacles.push(ObstacleShape::Rectangle {
                    center: [mm(cx + dx), mm(cy + dy)],
                    size: [mm(0.7 * sw), mm(0.8 * sd)],
                    angle: mm(a),
                });
            }
        }
    }
    // A curb along the middle of each double row, so an empty pair of stalls is no shortcut.
    for k in 0..double_rows {
        let y = l + k as Real * (2.0 * sd + l) + sd;
        obstacles.push(rect(l, y - 0.05 * l, l + n as Real * sw, y + 0.05 * l));
    }
    Layout { size: (w, h), start: (mm(0.5 * l), mm(0.5 * l), 0.0), goal, obstacles }
}

/// [`MapKind::Racks`](super::MapKind::Racks): see its docs for the layout.
pub(super) fn racks(rng: &mut Pcg64, l: Real) -> Layout {
    let (depth, cross) = (mm(0.5 * l), mm(1.5 * l));
    let rows = rng.random_range(4..=6usize);
    let len = lanes(rng, l, 7.0, 10.0);
    let (w, h) = (mm(2.0 * cross + len), mm((rows + 1) as Real * l + rows as Real * depth));
    // The middle cross aisle, when there is one: its centre, m.
    let middle = rng.random_bool(0.5).then(|| mm(cross + len * rng.random_range(0.35..0.65)));
    let mut obstacles = Vec::new();
    for r in 0..rows {
        let y0 = l + r as Real * (l + depth);
        match middle {
            Some(xm) => {
                obstacles.push(rect(cross, y0, xm - cross / 2.0, y0 + depth));
                obstacles.push(rect(xm + cross / 2.0, y0, cross + len, y0 + depth));
            }
            None => obstacles.push(rect(cross, y0, cross + len, y0 + depth)),
        }
    }
    let aisle = rng.random_range(1..=rows);
    let y = aisle as Real * (l + depth) + l / 2.0;
    // A goal along the racks, at least a lane from their ends and from the middle cross aisle.
    let x = loop {
        let x = mm(rng.random_range(cross + l..cross + len - l));
        if middle.is_none_or(|xm| (x - xm).abs() > cross / 2.0 + l) {
            break x;
        }
    };
    let heading = if rng.random_bool(0.5) { 0.0 } else { PI };
    Layout { size: (w, h), start: (mm(0.5 * cross), mm(0.5 * l), 0.0), goal: (x, mm(y), Some(heading)), obstacles }
}

/// [`MapKind::Clutter`](super::MapKind::Clutter) with `n` obstacles: see its docs for the layout.
///
/// # Errors
/// [`Error::InvalidConfig`](crate::Error::InvalidConfig) when the obstacles cannot be placed (not expected at the density used).
pub(super) fn clutter(rng: &mut Pcg64, l: Real, n: usize) -> Result<Layout> {
    let (r_lo, r_hi, gap, clear) = (0.3 * l, 0.8 * l, l, 1.5 * l);
    // Circumcircles inflated by half the gap cover about 45 % of the square, below the ~55 %
    // at which random sequential placement jams.
    let inflated = (r_lo + r_hi) / 2.0 + gap / 2.0;
    let side = mm((n as Real * PI * inflated * inflated / 0.45).sqrt().max(8.0 * l));
    let (start, goal) = (Point::new(mm(1.5 * l), mm(1.5 * l)), Point::new(mm(side - 1.5 * l), mm(side - 1.5 * l)));
    let heading = |rng: &mut Pcg64| (rng.random_range(0.0..FRAC_PI_2) * 1000.0).round() / 1000.0;
    let (start_heading, goal_heading) = (heading(rng), heading(rng));
    let cell = 2.0 * r_hi + gap;
    let cells = ((side / cell).ceil() as usize).max(1);
    let mut grid: Vec<Vec<(Point, Real)>> = vec![Vec::new(); cells * cells];
    let cell_of = |v: Real| ((v / cell) as usize).min(cells - 1);
    let mut obstacles = Vec::with_capacity(n);
    let budget = 1000 * (n + 1);
    for _ in 0..budget {
        if obstacles.len() == n {
            break;
        }
        let r = rng.random_range(r_lo..r_hi);
        let c = Point::new(rng.random_range(r..side - r), rng.random_range(r..side - r));
        // The slack covers the millimetre rounding.
        if (c - start).length() < clear + r + 0.01 || (c - goal).length() < clear + r + 0.01 {
            continue;
        }
        let (cx, cy) = (cell_of(c.x), cell_of(c.y));
        let crowded = (cx.saturating_sub(1)..=(cx + 1).min(cells - 1)).any(|i| {
            (cy.saturating_sub(1)..=(cy + 1).min(cells - 1))
                .any(|j| grid[j * cells + i].iter().any(|&(q, rq)| (c - q).length() < r + rq + gap + 0.01))
        });
        if crowded {
            continue;
        }
        grid[cy * cells + cx].push((c, r));
        obstacles.push(if rng.random_bool(0.5) {
            // A box inscribed in the circle: half-diagonal r, aspect tan(φ) in [0.36, 1].
            let phi = rng.random_range(0.35..std::f64::consts::FRAC_PI_4);
            ObstacleShape::Rectangle {
                center: [mm(c.x), mm(c.y)],
                size: [mm(2.0 * r * phi.cos()), mm(2.0 * r * phi.sin())],
                angle: mm(rng.random_range(0.0..PI)),
            }
        } else {
            ObstacleShape::Polygon { vertices: convex_polygon_of(rng, c, r, 3) }
        });
    }
    if obstacles.len() < n {
        return Err(Error::config("--obstacles", format!("could not place {n} obstacles at least {l} m apart")));
    }
    Ok(Layout {
        size: (side, side),
        start: (start.x, start.y, start_heading),
        goal: (goal.x, goal.y, Some(goal_heading)),
        obstacles,
    })
}

/// [`MapKind::Corridor`](super::MapKind::Corridor): see its docs for the layout.
pub(super) fn corridor(rng: &mut Pcg64, l: Real) -> Layout {
    let lanes_n = rng.random_range(3..=4usize);
    let (t, g) = (mm(0.2 * l), mm(1.3 * l));
    let len = lanes(rng, l, 5.0, 8.0);
    let (w, h) = (mm(len + g), mm(lanes_n as Real * l + (lanes_n - 1) as Real * t));
    let mut obstacles = Vec::new();
    // Wall k separates lane k from lane k + 1; even walls leave the bend on the right, odd
    // ones on the left, so the lanes are driven east, west, east, ...
    for k in 0..lanes_n - 1 {
        let y0 = k as Real * (l + t) + l;
        obstacles.push(if k % 2 == 0 { rect(0.0, y0, len, y0 + t) } else { rect(g, y0, w, y0 + t) });
    }
    for k in 0..lanes_n {
        if rng.random_bool(0.75) {
            let x = rng.random_range(g + 1.5 * l..len - 1.5 * l);
            let y0 = k as Real * (l + t);
            obstacles.push(if rng.random_bool(0.5) {
                rect(x - 0.3 * l, y0, x + 0.3 * l, y0 + 0.3 * l)
            } else {
                rect(x - 0.3 * l, y0 + 0.7 * l, x + 0.3 * l, y0 + l)
            });
        }
    }
    let last = lanes_n - 1;
    let y = mm(last as Real * (l + t) + l / 2.0);
    let goal = if last % 2 == 0 { (mm(w - 0.8 * l), y, Some(0.0)) } else { (mm(0.8 * l), y, Some(PI)) };
    Layout { size: (w, h), start: (mm(0.6 * l), mm(0.5 * l), 0.0), goal, obstacles }
}

/// [`MapKind::Track`](super::MapKind::Track): see its docs for the layout.
pub(super) fn track(rng: &mut Pcg64, l: Real) -> Layout {
    let (w, h) = (lanes(rng, l, 8.0, 11.0), lanes(rng, l, 4.0, 5.5));
    let c = mm(0.8 * l);
    let (x0, y0, x1, y1) = (l, l, w - l, h - l);
    let mut obstacles = vec![ObstacleShape::Polygon {
        vertices: [
            (x0 + c, y0),
            (x1 - c, y0),
            (x1, y0 + c),
            (x1, y1 - c),
            (x1 - c, y1),
            (x0 + c, y1),
            (x0, y1 - c),
            (x0, y0 + c),
        ]
        .map(|(x, y)| [mm(x), mm(y)])
        .to_vec(),
    }];
    // The outer corners, cut at 45° like the island's, so the track keeps its width round
    // the bends.
    for (cx, cy, sx, sy) in [(0.0, 0.0, 1.0, 1.0), (w, 0.0, -1.0, 1.0), (w, h, -1.0, -1.0), (0.0, h, 1.0, -1.0)] {
        let mut v = [[cx, cy], [mm(cx + sx * c), cy], [cx, mm(cy + sy * c)]];
        if sx * sy < 0.0 {
            v.swap(1, 2); // counter-clockwise
        }
        obstacles.push(ObstacleShape::Polygon { vertices: v.to_vec() });
    }
    let start = (mm(0.5 * w), mm(0.5 * l), 0.0);
    let full_loop = rng.random_bool(0.5);
    let goal =
        if full_loop { (mm(0.5 * w - 1.5 * l), start.1, Some(0.0)) } else { (start.0, mm(h - 0.5 * l), Some(PI)) };
    // A chicane box on the bottom straight ahead of the start, and on the top straight away
    // from the half-loop goal, each against the outer wall or the island.
    let chicane = |rng: &mut Pcg64, x: Real, bottom: bool| {
        let inner = rng.random_bool(0.5);
        let (ya, yb) = match (bottom, inner) {
            (true, false) => (0.0, 0.3 * l),
            (true, true) => (0.7 * l, l),
            (false, false) => (h - 0.3 * l, h),
            (false, true) => (h - l, h - 0.7 * l),
        };
        rect(x - 0.4 * l, ya, x + 0.4 * l, yb)
    };
    if rng.random_bool(0.7) {
        let x = rng.random_range(0.5 * w + 1.5 * l..w - 2.0 * l);
        obstacles.push(chicane(rng, x, true));
    }
    if rng.random_bool(0.7) {
        let x = rng.random_range(2.0 * l..0.5 * w - 1.5 * l);
        obstacles.push(chicane(rng, x, false));
    }
    Layout { size: (w, h), start, goal, obstacles }
}
