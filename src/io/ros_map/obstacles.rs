//! From cells to obstacles: the blocking cells as rectangles whose union is exactly those cells.
//!
//! Runs of blocking cells along each row are merged with identical runs in the rows that follow
//! (upwards in the map), so a solid block of N × M cells is one rectangle, not N · M:
//!
//! ```text
//! row 3   # # # . #    → columns 0–2 of row 3; column 4 of rows 2–3
//! row 2   # . . . #    → column 0 of row 2
//! row 1   # # . ? .    → columns 0–1 of rows 0–1 (one rectangle for the 2 × 2 block);
//! row 0   # # . . .      column 3 of row 1 when unknown cells (?) block
//! ```
//!
//! With a turned origin every rectangle turns with the image (growing by
//! [`super::TURN_MARGIN`], so rounding leaves no gap), and four walls close off what lies
//! inside the map's axis-aligned bounds but outside the turned image.

use super::{Cell, Grid, TURN_MARGIN};
use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape};

impl Grid {
    /// The map's bounds, m: the image's extent in the map frame, or with a turned origin the
    /// axis-aligned box around the turned image (see [`Grid::outside_walls`]).
    pub fn bounds(&self) -> Bounds {
        let [x, y, yaw] = self.meta.origin;
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        if yaw == 0.0 {
            return Bounds { min: Point::new(x, y), max: Point::new(x + w, y + h) };
        }
        let corners = self.corners();
        let (mut min, mut max) = (corners[0], corners[0]);
        for c in &corners[1..] {
            min = Point::new(min.x.min(c.x), min.y.min(c.y));
            max = Point::new(max.x.max(c.x), max.y.max(c.y));
        }
        Bounds { min, max }
    }

    /// The image's corners in the map frame, counter-clockwise from the origin, m.
    fn corners(&self) -> [Point; 4] {
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)].map(|(u, v)| self.to_map(u, v))
    }

    /// A point of the image's own frame (m from the lower-left corner, along its rows and
    /// columns) in the map frame: turned by the origin's yaw, then moved to the origin.
    fn to_map(&self, u: Real, v: Real) -> Point {
        let [x, y, yaw] = self.meta.origin;
        if yaw == 0.0 {
            return Point::new(x + u, y + v);
        }
        let (s, c) = yaw.sin_cos();
        Point::new(x + c * u - s * v, y + s * u + c * v)
    }

    /// With a turned origin, what lies inside [`Grid::bounds`] but outside the image is not
    /// known, and no map_server planner may go there (the costmap is the image), so it blocks
    /// whatever `--unknown-free` says: four rectangles along the image's sides, each as long as
    /// its side plus twice the bounds' diagonal and as thick as that diagonal, turned with the
    /// image. They cover the whole outside within the bounds at every yaw, with no sliver left
    /// where a corner triangle would be thin. Empty without a turn.
    pub fn outside_walls(&self) -> Vec<ObstacleShape> {
        let yaw = self.meta.origin[2];
        if yaw == 0.0 {
            return Vec::new();
        }
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        let d = (w * w + h * h).sqrt();
        // Centre (image frame) and size (along the image's x and y) of each wall.
        let walls = [
            ((w / 2.0, -d / 2.0), (w + 2.0 * d, d)),
            ((w / 2.0, h + d / 2.0), (w + 2.0 * d, d)),
            ((-d / 2.0, h / 2.0), (d, h + 2.0 * d)),
            ((w + d / 2.0, h / 2.0), (d, h + 2.0 * d)),
        ];
        walls
            .iter()
            .map(|&((u, v), (sw, sh))| {
                let c = self.to_map(u, v);
                ObstacleShape::Rectangle {
                    center: [c.x, c.y],
                    size: [sw + 2.0 * TURN_MARGIN, sh + 2.0 * TURN_MARGIN],
                    angle: yaw,
                }
            })
            .collect()
    }

    /// The cells that block (occupied, and unknown unless `unknown_is_free`) as rectangles whose
    /// union is exactly those cells: runs along each row, merged downwards with identical runs in
    /// the next rows. With a turned origin they turn with the image (each grown by
    /// [`TURN_MARGIN`]) and come after the [`Grid::outside_walls`]; unturned they are
    /// axis-aligned and there are no walls.
    pub fn obstacles(&self, unknown_is_free: bool) -> Vec<ObstacleShape> {
        self.obstacles_at_most(unknown_is_free, usize::MAX).unwrap_or_default()
    }

    /// [`Grid::obstacles`], or `None` as soon as there are more than `max` rectangles (so a noisy
    /// image is refused at bounded cost; see [`MAX_RECTANGLES`]).
    pub fn obstacles_at_most(&self, unknown_is_free: bool, max: usize) -> Option<Vec<ObstacleShape>> {
        let blocks = |c: Cell| c == Cell::Occupied || (c == Cell::Unknown && !unknown_is_free);
        let r = self.meta.resolution;
        let yaw = self.meta.origin[2];
        let mut out = self.outside_walls();
        // Open rectangles: (first column, end column, first row).
        let mut open: Vec<(usize, usize, usize)> = Vec::new();
        let emit = |(c0, c1, r0): (usize, usize, usize), r1: usize, out: &mut Vec<ObstacleShape>| {
            let (w, h) = ((c1 - c0) as Real * r, (r1 - r0) as Real * r);
            // Unturned, the centre is summed as it always was, so the maps stay bit for bit.
            let center = if yaw == 0.0 {
                let [ox, oy, _] = self.meta.origin;
                [ox + c0 as Real * r + w / 2.0, oy + r0 as Real * r + h / 2.0]
            } else {
                let c = self.to_map(c0 as Real * r + w / 2.0, r0 as Real * r + h / 2.0);
                [c.x, c.y]
            };
            let grow = if yaw == 0.0 { 0.0 } else { 2.0 * TURN_MARGIN };
            out.push(ObstacleShape::Rectangle { center, size: [w + grow, h + grow], angle: yaw });
        };
        for row in 0..=self.height {
            let runs = if row < self.height { self.runs(row, blocks) } else { Vec::new() };
            // Both lists are sorted by column; a run continues an open rectangle with the same
            // columns, the rest close or open.
            let mut next_open = Vec::with_capacity(runs.len());
            let mut k = 0;
            for &(c0, c1) in &runs {
                while k < open.len() && (open[k].0, open[k].1) < (c0, c1) {
                    emit(open[k], row, &mut out);
                    k += 1;
                }
                if k < open.len() && (open[k].0, open[k].1) == (c0, c1) {
                    next_open.push(open[k]);
                    k += 1;
                } else {
                    next_open.push((c0, c1, row));
                }
            }
            for &o in &open[k..] {
                emit(o, row, &mut out);
            }
            open = next_open;
            if out.len() + open.len() > max {
                return None;
            }
        }
        Some(out)
    }

    /// The runs of blocking cells of `row`, as (first column, end column), left to right.
    fn runs(&self, row: usize, blocks: impl Fn(Cell) -> bool) -> Vec<(usize, usize)> {
        let mut runs = Vec::new();
        let cells = &self.cells[row * self.width..(row + 1) * self.width];
        let mut c = 0;
        while c < self.width {
            if blocks(cells[c]) {
                let c0 = c;
                while c < self.width && blocks(cells[c]) {
                    c += 1;
                }
                runs.push((c0, c));
            } else {
                c += 1;
            }
        }
        runs
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::meta;
    use super::*;

    /// Every cell centre of an L-shaped test grid is inside exactly one rectangle when it
    /// blocks and inside none when it does not, with unknown cells blocking or not.
    #[test]
    fn rectangles_cover_exactly_the_blocking_cells() {
        // 5 × 4, bottom row first: an L of occupied cells, one unknown cell.
        use Cell::{Free as F, Occupied as O, Unknown as U};
        #[rustfmt::skip]
        let cells = vec![
            O, O, F, F, F,
            O, O, F, U, F,
            O, F, F, F, O,
            O, O, O, F, O,
        ];
        let grid = Grid { width: 5, height: 4, cells: cells.clone(), meta: meta(), warnings: Vec::new() };
        for unknown_is_free in [false, true] {
            let rects = grid.obstacles(unknown_is_free);
            // Every cell centre is inside exactly one rectangle if it blocks, else in none.
            for row in 0..4 {
                for col in 0..5 {
                    let (x, y) = (-1.0 + (col as Real + 0.5) * 0.5, 2.0 + (row as Real + 0.5) * 0.5);
                    let inside = rects
                        .iter()
                        .filter(|o| match o {
                            ObstacleShape::Rectangle { center, size, .. } => {
                                (x - center[0]).abs() < size[0] / 2.0 && (y - center[1]).abs() < size[1] / 2.0
                            }
                            _ => false,
                        })
                        .count();
                    let c = cells[row * 5 + col];
                    let blocks = c == O || (c == U && !unknown_is_free);
                    assert_eq!(inside, blocks as usize, "cell ({col}, {row}), unknown free {unknown_is_free}");
                }
            }
        }
        // The 2 × 2 block at the bottom left merges into one rectangle.
        assert!(grid.obstacles(true).contains(&ObstacleShape::Rectangle {
            center: [-0.5, 2.5],
            size: [1.0, 1.0],
            angle: 0.0
        }));
    }
}
