//! An obstacle-aware 2-D distance: Dijkstra on an 8-connected grid from the goal.
//!
//! A cell is open when the disc of radius `r` (the largest disc about `base_link` inside the
//! footprint) fits at its centre, and two neighbouring cells are joined when that disc can
//! slide along the segment between their centres. Every route that exists at grid resolution
//! is found: any corridor wider than `2r` plus a cell diagonal has a chain of joined centres.
//! Far from obstacles (centre clearance of at least `r` plus a cell diagonal) the edges are
//! clear by the Lipschitz bound without a query, so only cells near walls cost segment tests.
//! As a distance it is a heuristic (the 8-connected metric overstates Euclidean distance by up
//! to 8 %), as in Nav2's Smac planner; an unreached cell means "no route at this resolution",
//! not a proof that none exists.

use crate::geometry::{Point, Pose, Real, Vector};
use crate::robot::Footprint;
use crate::world::World;
use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::time::Instant;

/// Square cells over the map's bounds, numbered row by row from the lower-left corner.
#[derive(Debug, Clone, Copy)]
struct Lattice {
    origin: Point,
    cell: Real,
    nx: usize,
    ny: usize,
}

impl Lattice {
    /// Cells of `cell` m covering the world's bounds.
    fn over(world: &World, cell: Real) -> Lattice {
        let b = world.bounds();
        let nx = (((b.max.x - b.min.x) / cell).ceil() as usize).max(1);
        let ny = (((b.max.y - b.min.y) / cell).ceil() as usize).max(1);
        Lattice { origin: b.min, cell, nx, ny }
    }

    fn len(&self) -> usize {
        self.nx * self.ny
    }

    fn centre(&self, i: usize) -> Point {
        Vector::new(
            self.origin.x + (i % self.nx) as Real * self.cell + 0.5 * self.cell,
            self.origin.y + (i / self.nx) as Real * self.cell + 0.5 * self.cell,
        )
    }

    /// The cell containing `p`, `None` off the grid.
    ///
    /// Truncation, not `floor`: `floor` is a libm call on targets without SSE4.1 and was a
    /// tenth of the search's time, and for the non-negative coordinates truncated here the two
    /// agree.
    #[inline]
    fn index_inside(&self, p: Point) -> Option<usize> {
        let fx = (p.x - self.origin.x) / self.cell;
        let fy = (p.y - self.origin.y) / self.cell;
        (fx >= 0.0 && fy >= 0.0 && fx < self.nx as Real && fy < self.ny as Real)
            .then(|| fy as usize * self.nx + fx as usize)
    }

    /// The cell containing `p`, where the closed upper bound belongs to the last cell.
    ///
    /// Without `floor` (see [`Lattice::index_inside`]): `floor(f) > −1` is `f ≥ 0`, `floor(f) ≤ n`
    /// is `f < n + 1`, and a cast truncates (and saturates negatives at 0) as `floor` would here.
    #[inline]
    fn index_clamped(&self, p: Point) -> Option<usize> {
        let fx = (p.x - self.origin.x) / self.cell;
        let fy = (p.y - self.origin.y) / self.cell;
        let x = (fx.max(0.0) as usize).min(self.nx - 1);
        let y = (fy.max(0.0) as usize).min(self.ny - 1);
        (fx >= 0.0 && fy >= 0.0 && fx < (self.nx + 1) as Real && fy < (self.ny + 1) as Real).then_some(y * self.nx + x)
    }

    /// Cell `i` and its up to eight neighbours, row by row from the lower left.
    fn block(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let (cx, cy) = ((i % self.nx) as isize, (i / self.nx) as isize);
        (-1..=1)
            .flat_map(move |dy| (-1..=1).map(move |dx| (cx + dx, cy + dy)))
            .filter(move |&(x, y)| x >= 0 && y >= 0 && x < self.nx as isize && y < self.ny as isize)
            .map(move |(x, y)| y as usize * self.nx + x as usize)
    }
}

/// Whether a disc of radius `r` m slides along the segment `a`–`b` without overlapping any
/// obstacle.
fn disc_slides(world: &World, a: Point, b: Point, r: Real) -> bool {
    let mut hit = false;
    world.for_each_segment_penetration(a, b, r, |_, depth| hit |= depth > 0.0);
    !hit
}

/// Point clearance (m) at every cell centre of a grid over the map, capped at `cap`: a cheap,
/// conservative lower bound on the clearance anywhere (`field(centre) − half diagonal`, since
/// clearance is 1-Lipschitz), computed once with parry.
#[derive(Debug, Clone)]
pub struct ClearanceField {
    lattice: Lattice,
    cap: Real,
    /// Negative inside an obstacle.
    values: Vec<Real>,
}

impl ClearanceField {
    /// Samples the world's point clearance at cell centres, capped at `cap` m; `None` when
    /// `deadline` passes first (checked once per row of cells).
    pub fn new(world: &World, cell: Real, cap: Real, deadline: Option<Instant>) -> Option<ClearanceField> {
        let lattice = Lattice::over(world, cell);
        let mut f = ClearanceField { lattice, cap, values: Vec::with_capacity(lattice.len()) };
        for i in 0..lattice.len() {
            if i % lattice.nx == 0 && deadline.is_some_and(|d| Instant::now() >= d) {
                return None;
            }
            f.values.push(cell_value(world, lattice.centre(i), cap));
        }
        Some(f)
    }

    /// A lower bound on the point clearance at `p`, m (−∞ off the grid or inside an obstacle).
    #[inline]
    pub fn lower_bound(&self, p: Point) -> Real {
        match self.lattice.index_inside(p) {
            Some(i) if self.values[i] >= 0.0 => self.values[i] - self.lattice.cell * std::f64::consts::FRAC_1_SQRT_2,
            _ => Real::NEG_INFINITY,
        }
    }

    /// The cap the values were computed with, m.
    pub fn cap(&self) -> Real {
        self.cap
    }
}

/// A clearance field's value at a cell centre: the point clearance, capped at `cap` m, or −1
/// inside an obstacle. Both fields compute it here, so the lazy one holds the eager one's bits.
fn cell_value(world: &World, centre: Point, cap: Real) -> Real {
    let (point, pose) = (Footprint::point(), Pose::new(centre, 0.0));
    if world.intersects(&point, &pose) {
        -1.0
    } else {
        world.clearance(&point, &pose, cap).distance
    }
}

/// [`ClearanceField`]'s values computed where they are first asked for, and kept.
///
/// Why: the sweeps' field is fine (7.5 cm cells), and building it eagerly was 80 % of a plan
/// whose search ends at its first analytic expansion (`parking-1-large-car`: 0.09 of 0.11 s),
/// while a search looks at the cells along its primitives only. Each value is the same pure
/// function of its cell as the eager field's, so the order of the queries cannot change one.
#[derive(Debug)]
pub(crate) struct LazyClearanceField<'a> {
    world: &'a World,
    lattice: Lattice,
    cap: Real,
    /// NaN where not yet computed; negative inside an obstacle.
    values: Vec<std::cell::Cell<Real>>,
}

impl<'a> LazyClearanceField<'a> {
    /// The field over `world` with cells of `cell` m, capped at `cap` m; nothing is computed yet.
    pub fn new(world: &'a World, cell: Real, cap: Real) -> LazyClearanceField<'a> {
        let lattice = Lattice::over(world, cell);
        let values = std::iter::repeat_with(|| std::cell::Cell::new(Real::NAN)).take(lattice.len()).collect();
        LazyClearanceField { world, lattice, cap, values }
    }

    /// As [`ClearanceField::lower_bound`].
    #[inline]
    pub fn lower_bound(&self, p: Point) -> Real {
        let Some(i) = self.lattice.index_inside(p) else { return Real::NEG_INFINITY };
        let mut v = self.values[i].get();
        if v.is_nan() {
            v = cell_value(self.world, self.lattice.centre(i), self.cap);
            self.values[i].set(v);
        }
        if v >= 0.0 {
            v - self.lattice.cell * std::f64::consts::FRAC_1_SQRT_2
        } else {
            Real::NEG_INFINITY
        }
    }
}

/// Grid distances to the goal, m (`INFINITY` where the goal cannot be reached).
#[derive(Debug, Clone)]
pub struct DistanceGrid {
    lattice: Lattice,
    distance: Vec<Real>,
    /// The next cell on the way to the goal (`u32::MAX`: straight to the goal point).
    toward: Vec<u32>,
    disc_radius: Real,
    goal: Point,
}

/// `f64` with a total order, for the priority queue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Ordered(pub Real);

impl Eq for Ordered {}
impl PartialOrd for Ordered {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Ordered {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

impl DistanceGrid {
    /// Builds the grid over the world's bounds on `field`'s cells, for a disc of radius
    /// `disc_radius` m, with distances to `goal`.
    ///
    /// `field`'s cap must be at least `disc_radius` plus a cell diagonal, so that "far from
    /// obstacles" can be read off it; a smaller cap is raised to the field's own (a grid that
    /// tests more edges exactly, never a wrong one).
    pub fn new(world: &World, field: &ClearanceField, disc_radius: Real, goal: Point) -> DistanceGrid {
        let lattice = field.lattice;
        let diag = lattice.cell * std::f64::consts::SQRT_2;
        // Values are exact below the field's cap, so "at least r + diagonal" can be read off
        // only when the cap reaches that far.
        let cap = if field.cap >= disc_radius + diag { disc_radius + diag } else { Real::INFINITY };
        let clearance = &field.values;
        let joined = |i: usize, j: usize| -> bool {
            if clearance[i] < disc_radius || clearance[j] < disc_radius {
                return false;
            }
            if clearance[i] >= cap || clearance[j] >= cap {
                return true;
            }
            disc_slides(world, lattice.centre(i), lattice.centre(j), disc_radius)
        };
        let mut grid = DistanceGrid {
            lattice,
            distance: vec![Real::INFINITY; lattice.len()],
            toward: vec![u32::MAX; lattice.len()],
            disc_radius,
            goal,
        };
        let Some(start) = lattice.index_clamped(goal) else { return grid };
        // Seeds: the goal's cell, and the centres around it that the disc reaches straight
        // from the goal (the goal may sit closer to a wall than its cell's centre can).
        let mut heap = BinaryHeap::new();
        for j in lattice.block(start) {
            let c = lattice.centre(j);
            if clearance[j] >= disc_radius && disc_slides(world, goal, c, disc_radius) {
                let d = (c - goal).length();
                grid.distance[j] = d;
                heap.push(Reverse((Ordered(d), j)));
            }
        }
        grid.distance[start] = 0.0;
        while let Some(Reverse((Ordered(d), i))) = heap.pop() {
            if d > grid.distance[i] {
                continue;
            }
            for j in lattice.block(i).filter(|&j| j != i) {
                // Diagonal neighbours differ in both row and column.
                let diagonal = j % lattice.nx != i % lattice.nx && j / lattice.nx != i / lattice.nx;
                let nd = d + if diagonal { diag } else { lattice.cell };
                if nd < grid.distance[j] && joined(i, j) {
                    grid.distance[j] = nd;
                    grid.toward[j] = i as u32;
                    heap.push(Reverse((Ordered(nd), j)));
                }
            }
        }
        grid
    }

    /// Grid distance from `p`'s cell to the goal, m (`INFINITY`: unreachable, or off the grid).
    /// A cell whose centre is too close to a wall takes its best neighbour's distance plus a
    /// diagonal, so a robot squeezing past a wall is not cut off by the grid's resolution.
    pub fn distance(&self, p: Point) -> Real {
        let Some(i) = self.lattice.index_clamped(p) else { return Real::INFINITY };
        let d = self.distance[i];
        if d.is_finite() {
            return d;
        }
        let best = self.lattice.block(i).map(|j| self.distance[j]).fold(Real::INFINITY, Real::min);
        best + self.lattice.cell * std::f64::consts::SQRT_2
    }

    /// A collision-free polyline for the disc from `start` to the goal, following the grid's
    /// descent and then shortened where straight segments are clear, or `None` when the grid
    /// does not reach `start`. Every segment is checked exactly against the world.
    pub fn route(&self, world: &World, start: Point) -> Option<Vec<Point>> {
        let clear = |a: Point, b: Point| disc_slides(world, a, b, self.disc_radius);
        let centre = |i: usize| self.lattice.centre(i);
        if clear(start, self.goal) {
            return Some(vec![start, self.goal]);
        }
        // Enter the grid at the reachable centre around the start that is nearest the goal.
        let s = self.lattice.index_clamped(start)?;
        let mut entry: Option<(Real, usize)> = None;
        for j in self.lattice.block(s) {
            let total = (centre(j) - start).length() + self.distance[j];
            if total.is_finite() && entry.is_none_or(|(t, _)| total < t) && clear(start, centre(j)) {
                entry = Some((total, j));
            }
        }
        let (_, mut at) = entry?;
        let mut raw = vec![start];
        let mut guard = self.lattice.len();
        loop {
            raw.push(centre(at));
            let next = self.toward[at];
            guard -= 1;
            if next == u32::MAX || guard == 0 {
                break;
            }
            at = next as usize;
        }
        raw.push(self.goal);
        // The grid's edges were tested centre to centre; test every link once more so the
        // route is clear whatever the grid's corner cases (the goal's own cell).
        if !raw.windows(2).all(|w| clear(w[0], w[1])) {
            return None;
        }
        // Shortcuts: from each kept point, the farthest later point in a straight clear line,
        // found by doubling then bisection (O(n log n) segment tests).
        let mut out = vec![raw[0]];
        let mut i = 0;
        while i + 1 < raw.len() {
            let mut good = i + 1;
            let mut step = 1;
            while good + step < raw.len() && clear(raw[i], raw[good + step]) {
                good += step;
                step *= 2;
            }
            let mut hi = (good + step).min(raw.len());
            while hi - good > 1 {
                let mid = (good + hi) / 2;
                if clear(raw[i], raw[mid]) {
                    good = mid;
                } else {
                    hi = mid;
                }
            }
            out.push(raw[good]);
            i = good;
        }
        Some(out)
    }

    /// Cell size, m.
    pub fn cell(&self) -> Real {
        self.lattice.cell
    }

    /// Cells along x and y.
    pub fn dims(&self) -> (usize, usize) {
        (self.lattice.nx, self.lattice.ny)
    }
}
