//! [`MapKind::Blocks`](super::MapKind::Blocks): city blocks on a street grid, the start and
//! goal on streets far apart, and up to three streets barred without cutting the grid in two.
//!
//! The grid has `nx` × `ny` blocks, so `nx + 1` streets run north–south and `ny + 1` east–west,
//! each a lane `l` wide; blocks are 1.5 to 3 lanes across. A *segment* is a street between two
//! neighbouring intersections: the start, the goal and the barriers are placed on segments,
//! headed along them.

use super::{lanes, mm, rect, Layout};
use crate::geometry::Real;
use crate::world::ObstacleShape;
use rand::RngExt;
use rand_pcg::Pcg64;
use std::f64::consts::{FRAC_PI_2, PI};

/// An intersection: column `i` (0 to `nx`), row `j` (0 to `ny`).
type Node = (usize, usize);

/// The street grid of one map, lane `l` (m).
struct StreetGrid {
    /// Blocks along x and y.
    nx: usize,
    ny: usize,
    /// Street `i` along x runs over `[xs[i], xs[i] + l]`; block column `i` spans
    /// `[xs[i] + l, xs[i + 1]]` (m). Likewise `ys` along y.
    xs: Vec<Real>,
    ys: Vec<Real>,
    /// The lane, m.
    l: Real,
}

impl StreetGrid {
    /// Draws the block counts (3–5 along x, 3–4 along y), then every block's width and height.
    fn draw(rng: &mut Pcg64, l: Real) -> Self {
        let (nx, ny) = (rng.random_range(3..=5usize), rng.random_range(3..=4usize));
        let mut edges = |n: usize| {
            let mut v = vec![0.0];
            for _ in 0..n {
                let last = *v.last().expect("starts non-empty");
                v.push(mm(last + l + lanes(rng, l, 1.5, 3.0)));
            }
            v
        };
        let (xs, ys) = (edges(nx), edges(ny));
        StreetGrid { nx, ny, xs, ys, l }
    }

    /// The map's width and height, m: the last block and the street beyond it.
    fn size(&self) -> (Real, Real) {
        (mm(self.xs[self.nx] + self.l), mm(self.ys[self.ny] + self.l))
    }

    /// One rectangle per block, column by column.
    fn blocks(&self) -> Vec<ObstacleShape> {
        let (xs, ys, l) = (&self.xs, &self.ys, self.l);
        let mut out = Vec::with_capacity(self.nx * self.ny);
        for i in 0..self.nx {
            for j in 0..self.ny {
                out.push(rect(xs[i] + l, ys[j] + l, xs[i + 1], ys[j + 1]));
            }
        }
        out
    }

    /// The number of horizontal segments; the vertical ones are numbered after them.
    fn horizontal(&self) -> usize {
        self.nx * (self.ny + 1)
    }

    /// The number of segments.
    fn segments(&self) -> usize {
        self.horizontal() + (self.nx + 1) * self.ny
    }

    /// The intersections segment `s` joins: horizontal segments (i, j)–(i + 1, j) first, then
    /// vertical ones (i, j)–(i, j + 1).
    fn ends(&self, s: usize) -> (Node, Node) {
        let (nx, horizontal) = (self.nx, self.horizontal());
        if s < horizontal {
            let (i, j) = (s % nx, s / nx);
            ((i, j), (i + 1, j))
        } else {
            let (i, j) = ((s - horizontal) % (nx + 1), (s - horizontal) / (nx + 1));
            ((i, j), (i, j + 1))
        }
    }

    /// The middle of segment `s` on its centre line (m), and its direction (0 along x, π/2
    /// along y).
    fn middle(&self, s: usize) -> (Real, Real, Real) {
        let (xs, ys, l) = (&self.xs, &self.ys, self.l);
        let ((i, j), (i2, j2)) = self.ends(s);
        if j == j2 {
            (mm((xs[i] + l + xs[i2]) / 2.0), mm(ys[j] + l / 2.0), 0.0)
        } else {
            (mm(xs[i] + l / 2.0), mm((ys[j] + l + ys[j2]) / 2.0), FRAC_PI_2)
        }
    }

    /// A barrier across segment `b`: 0.3 lanes thick, wall to wall, at the segment's middle.
    fn barrier(&self, b: usize) -> ObstacleShape {
        let (xs, ys, l) = (&self.xs, &self.ys, self.l);
        let ((i, j), (_, j2)) = self.ends(b);
        let (mx, my, _) = self.middle(b);
        if j == j2 {
            rect(mx - 0.15 * l, ys[j], mx + 0.15 * l, ys[j] + l)
        } else {
            rect(xs[i], my - 0.15 * l, xs[i] + l, my + 0.15 * l)
        }
    }
}

/// The blocks map: see the module docs. The draws, in order: the grid, the start segment, up
/// to 100 goal segments, the two headings, then the barriers.
pub(super) fn blocks(rng: &mut Pcg64, l: Real) -> Layout {
    let grid = StreetGrid::draw(rng, l);
    let (w, h) = grid.size();
    let mut obstacles = grid.blocks();
    let start = rng.random_range(0..grid.segments());
    let goal = goal_segment(rng, &grid, start, 0.5 * w.min(h));
    let along = |rng: &mut Pcg64, t: Real| if rng.random_bool(0.5) { t } else { t + PI };
    let s = grid.middle(start);
    let start_heading = along(rng, s.2);
    let g = grid.middle(goal);
    let goal_heading = along(rng, g.2);
    obstacles.extend(barriers(rng, &grid, [start, goal]));
    Layout { size: (w, h), start: (s.0, s.1, start_heading), goal: (g.0, g.1, Some(goal_heading)), obstacles }
}

/// The goal segment: the first of up to 100 draws whose middle is at least `far` (m) from the
/// start segment's, else the farthest of them.
fn goal_segment(rng: &mut Pcg64, grid: &StreetGrid, start: usize, far: Real) -> usize {
    let s = grid.middle(start);
    let mut goal = start;
    let mut best = -1.0;
    for _ in 0..100 {
        let g = rng.random_range(0..grid.segments());
        let m = grid.middle(g);
        let d = (m.0 - s.0).hypot(m.1 - s.1);
        if d > best {
            (goal, best) = (g, d);
        }
        if d >= far {
            break;
        }
    }
    goal
}

/// Up to three barriers (1 to 3 draws), each on a segment that is neither of `keep` (the
/// start's and the goal's), not barred already, and not needed to keep every intersection
/// reachable.
fn barriers(rng: &mut Pcg64, grid: &StreetGrid, keep: [usize; 2]) -> Vec<ObstacleShape> {
    let segments = grid.segments();
    let mut barred = vec![false; segments];
    let mut out = Vec::new();
    for _ in 0..rng.random_range(1..=3usize) {
        let b = rng.random_range(0..segments);
        if keep.contains(&b) || barred[b] {
            continue;
        }
        barred[b] = true;
        if !streets_connected(grid.nx, grid.ny, segments, &|s| grid.ends(s), &barred) {
            barred[b] = false;
            continue;
        }
        out.push(grid.barrier(b));
    }
    out
}

/// Whether every intersection of an (nx + 1) × (ny + 1) street grid is reachable from every
/// other along the segments not `barred` (a depth-first search from intersection (0, 0)).
fn streets_connected(
    nx: usize,
    ny: usize,
    segments: usize,
    ends: &dyn Fn(usize) -> (Node, Node),
    barred: &[bool],
) -> bool {
    let id = |(i, j): Node| j * (nx + 1) + i;
    let nodes = (nx + 1) * (ny + 1);
    let mut adjacent = vec![Vec::new(); nodes];
    for s in (0..segments).filter(|&s| !barred[s]) {
        let (a, b) = ends(s);
        adjacent[id(a)].push(id(b));
        adjacent[id(b)].push(id(a));
    }
    let mut seen = vec![false; nodes];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(v) = stack.pop() {
        for &u in &adjacent[v] {
            if !seen[u] {
                seen[u] = true;
                stack.push(u);
            }
        }
    }
    seen.iter().all(|&s| s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocked_streets_never_disconnect_the_grid() {
        // A 1 × 1 block: four segments round it; barring one leaves a path, barring two
        // opposite ones splits the corners.
        let (nx, ny) = (1, 1);
        let ends =
            |s: usize| -> (Node, Node) { [((0, 0), (1, 0)), ((0, 1), (1, 1)), ((0, 0), (0, 1)), ((1, 0), (1, 1))][s] };
        assert!(streets_connected(nx, ny, 4, &ends, &[false; 4]));
        assert!(streets_connected(nx, ny, 4, &ends, &[true, false, false, false]));
        assert!(!streets_connected(nx, ny, 4, &ends, &[true, true, false, false]));
    }

    #[test]
    fn segments_are_numbered_horizontal_first() {
        // The grid's own numbering agrees with the test above for one block, and the middles
        // of a 1 × 1 grid with 2 m blocks on 1 m streets are where they should be.
        let grid = StreetGrid { nx: 1, ny: 1, xs: vec![0.0, 3.0], ys: vec![0.0, 3.0], l: 1.0 };
        assert_eq!(grid.segments(), 4);
        let ends: Vec<(Node, Node)> = (0..4).map(|s| grid.ends(s)).collect();
        assert_eq!(ends, [((0, 0), (1, 0)), ((0, 1), (1, 1)), ((0, 0), (0, 1)), ((1, 0), (1, 1))]);
        assert_eq!(grid.middle(0), (2.0, 0.5, 0.0));
        assert_eq!(grid.middle(3), (3.5, 2.0, FRAC_PI_2));
        assert_eq!(grid.size(), (4.0, 4.0));
    }
}
