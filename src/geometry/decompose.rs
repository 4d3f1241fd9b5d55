//! Exact convex decomposition of a simple polygon in O(n log n), and its certificate.
//!
//! A concave obstacle becomes convex pieces because parry's exact queries need convex shapes.
//! The pieces must be exactly the polygon: a piece that loses a vertex leaves a sliver of wall
//! uncovered, and a certified path could cross it. Three steps, each on the input vertices
//! only (no point is added or moved):
//!
//! 1. [`triangulate`]: a constrained Delaunay triangulation of the ring (spade's bulk loader,
//!    O(n log n), with exact predicates), keeping the triangles inside the ring. Delaunay
//!    triangles are as fat as the ring allows, so step 2 finds few, fat pieces.
//! 2. [`merge_convex`]: Hertel–Mehlhorn. A diagonal is removed when both of its ends stay
//!    convex without it, decided by exact orientation ([`robust::orient2d`]). The diagonals
//!    around each vertex sit in an angular list with O(1) unlinking, and an edge → triangle map
//!    finds neighbours in O(1), so the merge is linear (parry's `hertel_mehlhorn` searches
//!    every later polygon for each edge, quadratic or worse, and its ear clipping is cubic).
//! 3. [`certify_cover`]: an exact check that the pieces tile the ring, independent of how they
//!    were made (see its docs). [`convex_pieces`] runs all three and refuses pieces that fail.
//!
//! ```
//! use slimepath::geometry::decompose::{certify_cover, convex_pieces};
//! use slimepath::geometry::Vector;
//!
//! // An L: convex pieces (two or three, as the diagonals fall) whose edges cover the ring once
//! // and cancel along the cuts.
//! let l: Vec<Vector> = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]
//!     .iter()
//!     .map(|p| Vector::new(p[0], p[1]))
//!     .collect();
//! let pieces = convex_pieces(&l).unwrap();
//! assert!((2..=3).contains(&pieces.len()));
//! assert_eq!(certify_cover(&l, &pieces), Ok(()));
//! // Dropping a piece breaks the cover.
//! assert!(certify_cover(&l, &pieces[..1]).is_err());
//! ```

use super::{Real, Vector};
use robust::{orient2d, Coord};
use spade::{ConstrainedDelaunayTriangulation, HasPosition, Point2, Triangulation};
use std::collections::{HashMap, HashSet};

/// Exact orientation of `a, b, c`: positive for a left (counter-clockwise) turn, zero only when
/// the three points are exactly collinear (Shewchuk's adaptive predicate).
#[inline]
fn orient(a: Vector, b: Vector, c: Vector) -> Real {
    let k = |p: Vector| Coord { x: p.x, y: p.y };
    orient2d(k(a), k(b), k(c))
}

/// The key of the directed edge `a → b` in the edge maps.
#[inline]
fn key(a: u32, b: u32) -> u64 {
    (u64::from(a) << 32) | u64::from(b)
}

/// The hasher of the edge maps: a multiply-xorshift of the 64-bit edge key. Keys are pairs of
/// vertex indices, not attacker-chosen in a way that matters here (a map is refused long before
/// collisions could cost what the file already did), and SipHash was a third of the merge.
#[derive(Clone, Copy, Default)]
struct EdgeHash;

impl std::hash::BuildHasher for EdgeHash {
    type Hasher = EdgeHasher;
    fn build_hasher(&self) -> EdgeHasher {
        EdgeHasher(0)
    }
}

/// See [`EdgeHash`].
struct EdgeHasher(u64);

impl std::hash::Hasher for EdgeHasher {
    fn finish(&self) -> u64 {
        let h = self.0.wrapping_mul(0x9E37_79B9_7F4A_7C15);
        h ^ (h >> 29)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8 | u64::from(b)).rotate_left(5);
        }
    }
    fn write_u64(&mut self, k: u64) {
        self.0 = k;
    }
}

/// A ring vertex as spade stores it: its position and its index in the ring.
struct Vertex {
    at: Point2<Real>,
    index: u32,
}

impl HasPosition for Vertex {
    type Scalar = Real;
    fn position(&self) -> Point2<Real> {
        self.at
    }
}

/// The triangles of a simple counter-clockwise ring, as counter-clockwise index triples into
/// it: `n − 2` of them, on the ring's vertices only.
///
/// The constrained Delaunay triangulation of the ring's vertices, with its edges as
/// constraints, covers their convex hull; the triangles inside are those reachable from a ring
/// edge's left side without crossing the ring.
///
/// # Errors
/// A ring that is not simple (edges that cross, or a repeated point), fewer than 3 points, more
/// than `u32::MAX`, or a coordinate spade cannot take (non-zero and below about 1e-43 in
/// magnitude, or above about 1e60).
pub fn triangulate(ring: &[Vector]) -> Result<Vec<[u32; 3]>, String> {
    let n = ring.len();
    if n < 3 || u32::try_from(n).is_err() {
        return Err(format!("a polygon needs between 3 and {} vertices to triangulate, this one has {n}", u32::MAX));
    }
    let vertices: Vec<Vertex> =
        ring.iter().enumerate().map(|(i, p)| Vertex { at: Point2::new(p.x, p.y), index: i as u32 }).collect();
    let edges: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let mut conflicts = 0usize;
    let cdt = ConstrainedDelaunayTriangulation::<Vertex>::try_bulk_load_cdt(vertices, edges, |_| conflicts += 1)
        .map_err(|e| format!("the polygon could not be triangulated ({e:?})"))?;
    if conflicts > 0 || cdt.num_vertices() != n {
        return Err("the polygon could not be triangulated: it is not simple (edges cross or a point repeats)".into());
    }
    let mut handle = vec![None; n];
    for v in cdt.vertices() {
        handle[v.data().index as usize] = Some(v.fix());
    }
    let not_simple = || "the polygon could not be triangulated: it is not simple (its edges meet)".to_string();
    // Seeds: the face left of each ring edge, which is inside for a counter-clockwise ring.
    let mut inside = vec![false; cdt.num_all_faces()];
    let mut stack = Vec::new();
    for i in 0..n {
        let (a, b) = (handle[i].ok_or_else(not_simple)?, handle[(i + 1) % n].ok_or_else(not_simple)?);
        let edge = cdt.get_edge_from_neighbors(a, b).ok_or_else(not_simple)?;
        if !edge.is_constraint_edge() {
            return Err(not_simple());
        }
        let face = edge.face().as_inner().ok_or_else(not_simple)?;
        if !std::mem::replace(&mut inside[face.fix().index()], true) {
            stack.push(face.fix());
        }
    }
    // Flood fill across unconstrained edges; reaching the outer face means the ring leaks.
    while let Some(f) = stack.pop() {
        for e in cdt.face(f).adjacent_edges() {
            if e.is_constraint_edge() {
                continue;
            }
            let g = e.rev().face().as_inner().ok_or_else(not_simple)?.fix();
            if !std::mem::replace(&mut inside[g.index()], true) {
                stack.push(g);
            }
        }
    }
    let triangles: Vec<[u32; 3]> =
        cdt.inner_faces().filter(|f| inside[f.fix().index()]).map(|f| f.vertices().map(|v| v.data().index)).collect();
    if triangles.len() != n - 2 {
        return Err(not_simple());
    }
    Ok(triangles)
}

/// Most vertices a merged piece may have. parry answers GJK's support queries on a convex
/// polygon by scanning its vertices, so one piece of 50,000 (a digitised round pillar with a
/// notch merges into two such) would make every query near it that slow; past this count a
/// diagonal stays, at the price of a few more pieces.
pub const MAX_PIECE_VERTICES: usize = 64;

/// Merges the triangles of a counter-clockwise ring into convex pieces (Hertel–Mehlhorn),
/// each a counter-clockwise list of ring indices, of at most [`MAX_PIECE_VERTICES`] vertices.
///
/// Around each vertex `u`, its neighbours in the triangulation are listed counter-clockwise
/// from `u`'s successor to its predecessor (the interior wedge). A diagonal `u`–`x` is removed
/// when, at both ends, the two edges still beside it span at most 180° (exact orientation), so
/// both pieces it joins merge into a convex one, and the merged piece is not too large (a
/// union-find over the triangles counts each piece's vertices). Each diagonal is decided once,
/// in ring order.
///
/// # Errors
/// Triangles that are not a triangulation of the ring (an edge used twice the same way, a ring
/// edge missing, a wedge that does not close).
pub fn merge_convex(ring: &[Vector], triangles: &[[u32; 3]]) -> Result<Vec<Vec<u32>>, String> {
    let n = ring.len();
    let bad = |what: &str| format!("the polygon's triangulation is inconsistent ({what})");
    if n < 3 || triangles.len() != n - 2 {
        return Err(bad("wrong triangle count"));
    }
    let (next, prev) = (|u: usize| (u + 1) % n, |u: usize| (u + n - 1) % n);
    const NONE: u32 = u32::MAX;
    // Half-edge 3t + k runs from corner k to corner k + 1 of triangle t; its twin runs back
    // (NONE on the ring, whose other side is outside). The one hash map of the merge.
    let mut half: HashMap<u64, u32, EdgeHash> = HashMap::with_capacity_and_hasher(3 * triangles.len(), EdgeHash);
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            if tri[k] as usize >= n || half.insert(key(tri[k], tri[(k + 1) % 3]), (3 * t + k) as u32).is_some() {
                return Err(bad("an edge used twice"));
            }
        }
    }
    let from = |h: usize| triangles[h / 3][h % 3];
    let to = |h: usize| triangles[h / 3][(h + 1) % 3];
    let twin_half: Vec<u32> =
        (0..3 * triangles.len()).map(|h| *half.get(&key(to(h), from(h))).unwrap_or(&NONE)).collect();
    // The angular lists, flattened: neighbours of u are nbr[start[u]..start[u + 1]]; every
    // entry but the last (u → prev(u), whose left is outside) has its half-edge.
    let mut start = Vec::with_capacity(n + 1);
    let mut nbr: Vec<u32> = Vec::with_capacity(2 * n + 2 * triangles.len());
    let mut entry_of_half = vec![NONE; 3 * triangles.len()];
    for u in 0..n {
        start.push(nbr.len());
        let mut h = *half.get(&key(u as u32, next(u) as u32)).ok_or_else(|| bad("a ring edge missing"))? as usize;
        for _ in 0..=triangles.len() {
            entry_of_half[h] = nbr.len() as u32;
            nbr.push(to(h));
            // The edge into u in h's triangle; its twin is u's next edge counter-clockwise.
            let into = 3 * (h / 3) + (h + 2) % 3;
            if from(into) as usize == prev(u) {
                nbr.push(prev(u) as u32);
                break;
            }
            h = twin_half[into] as usize;
            if h == NONE as usize {
                return Err(bad("a wedge that does not close"));
            }
        }
        if *nbr.last().unwrap() as usize != prev(u) {
            return Err(bad("a wedge that does not close"));
        }
    }
    start.push(nbr.len());
    let owner: Vec<u32> = (0..n).flat_map(|u| std::iter::repeat_n(u as u32, start[u + 1] - start[u])).collect();
    let mut half_of_entry = vec![NONE; nbr.len()];
    for (h, &j) in entry_of_half.iter().enumerate() {
        if j != NONE {
            half_of_entry[j as usize] = h as u32;
        }
    }
    // x → u's entry for a diagonal entry u → x.
    let twin = |j: usize| -> Result<usize, String> {
        let h = half_of_entry[j];
        let back = if h == NONE { NONE } else { twin_half[h as usize] };
        match if back == NONE { NONE } else { entry_of_half[back as usize] } {
            NONE => Err(bad("a diagonal seen from one side")),
            i => Ok(i as usize),
        }
    };
    // Live neighbours: the first and last entry of each list are ring edges, never removed.
    let mut left: Vec<usize> = (0..nbr.len()).map(|j| j.wrapping_sub(1)).collect();
    let mut right: Vec<usize> = (0..nbr.len()).map(|j| j + 1).collect();
    let at = |i: u32| ring[i as usize];
    // The pieces so far, as a union-find over triangles with each root's vertex count.
    let mut parent: Vec<u32> = (0..triangles.len() as u32).collect();
    let mut size = vec![3usize; triangles.len()];
    fn root(parent: &mut [u32], mut t: usize) -> usize {
        while parent[t] as usize != t {
            parent[t] = parent[parent[t] as usize];
            t = parent[t] as usize;
        }
        t
    }
    for u in 0..n {
        for j in start[u] + 1..start[u + 1] - 1 {
            let x = nbr[j] as usize;
            if x < u {
                continue; // decided from x's side
            }
            let i = twin(j)?;
            // Without the diagonal, the wedge at each end runs from its live left to its live
            // right neighbour: convex when that turn is counter-clockwise or straight.
            let keeps_convex = |j: usize| orient(at(owner[j]), at(nbr[left[j]]), at(nbr[right[j]])) >= 0.0;
            // The triangles on either side: left of u → x and left of x → u.
            let (s, t) = (half_of_entry[j] as usize / 3, half_of_entry[i] as usize / 3);
            let (s, t) = (root(&mut parent, s), root(&mut parent, t));
            if s == t {
                return Err(bad("a diagonal inside one piece"));
            }
            if size[s] + size[t] - 2 <= MAX_PIECE_VERTICES && keeps_convex(j) && keeps_convex(i) {
                for k in [j, i] {
                    right[left[k]] = right[k];
                    left[right[k]] = left[k];
                }
                parent[t] = s as u32;
                size[s] += size[t] - 2;
            }
        }
    }
    // The pieces: faces of the remaining edges. From u → x, the face on the left continues at x
    // with the live neighbour clockwise of x → u.
    let alive = |j: usize| {
        let u = owner[j] as usize;
        j == start[u] || (j + 1 < start[u + 1] && right[left[j]] == j)
    };
    let mut seen = vec![false; nbr.len()];
    let mut pieces = Vec::new();
    for j0 in 0..nbr.len() {
        if seen[j0] || !alive(j0) {
            continue;
        }
        let mut piece = Vec::new();
        let mut j = j0;
        loop {
            seen[j] = true;
            piece.push(owner[j]);
            let x = nbr[j] as usize;
            // x → u: the last entry of x's list for a ring edge u → x = next(u).
            let back = if j == start[owner[j] as usize] { start[x + 1] - 1 } else { twin(j)? };
            j = left[back];
            if j == j0 {
                break;
            }
            if seen[j] || piece.len() > n {
                return Err(bad("a piece that does not close"));
            }
        }
        pieces.push(piece);
    }
    Ok(pieces)
}

/// Checks exactly that convex `pieces` (counter-clockwise lists of indices into `ring`) tile
/// the counter-clockwise `ring`: their union is the polygon and no two overlap.
///
/// The proof is by winding numbers. Each piece is checked to be a convex counter-clockwise ring
/// that winds once (every turn left or straight by exact orientation, no reversal, and its edge
/// direction passes "east" exactly once), so its winding number is 1 inside it and 0 outside.
/// Then the pieces' edges are checked to add up to the ring as chains: every ring edge is an
/// edge of exactly one piece, in the ring's direction, and every other piece edge `a → b` is
/// matched by exactly one `b → a` of another piece, so they cancel. Winding numbers add over
/// chains, so the pieces' indicators add up to the ring's winding number everywhere off the
/// edges: 1 inside the simple ring, 0 outside. Hence no gap and no overlap, with no tolerance:
/// the pieces use the ring's own points, and every test is exact.
///
/// # Errors
/// The first piece or edge that breaks the cover.
pub fn certify_cover(ring: &[Vector], pieces: &[Vec<u32>]) -> Result<(), String> {
    let n = ring.len();
    let edge_count: usize = pieces.iter().map(Vec::len).sum();
    let mut ring_edge_used = vec![false; n];
    let mut inner: HashSet<u64, EdgeHash> = HashSet::with_capacity_and_hasher(edge_count, EdgeHash);
    for (p, piece) in pieces.iter().enumerate() {
        let m = piece.len();
        if m < 3 || piece.iter().any(|&i| i as usize >= n) {
            return Err(format!("piece {p} has {m} vertices or an index outside the ring"));
        }
        let at = |k: usize| ring[piece[k % m] as usize];
        // Whether a direction points into the lower half-plane [180°, 360°): a ring that only
        // turns left goes from "down" to "up" once per turn around.
        let down = |d: Vector| d.y < 0.0 || (d.y == 0.0 && d.x < 0.0);
        let mut easts = 0;
        for k in 0..m {
            let (a, b, c) = (at(k), at(k + 1), at(k + 2));
            let o = orient(a, b, c);
            if o < 0.0 || (o == 0.0 && (b - a).dot(c - b) <= 0.0) || a == b {
                return Err(format!("piece {p} is not convex and counter-clockwise at ({}, {})", b.x, b.y));
            }
            if down(b - a) && !down(c - b) {
                easts += 1;
            }
        }
        if easts != 1 {
            return Err(format!("piece {p} winds {easts} times around, not once"));
        }
        for k in 0..m {
            let (a, b) = (piece[k], piece[(k + 1) % m]);
            if b as usize == (a as usize + 1) % n {
                if std::mem::replace(&mut ring_edge_used[a as usize], true) {
                    return Err(format!("ring edge {a} is covered twice"));
                }
            } else if !inner.insert(key(a, b)) {
                return Err(format!("edge {a} → {b} is in two pieces the same way"));
            }
        }
    }
    if let Some(a) = ring_edge_used.iter().position(|u| !u) {
        return Err(format!("ring edge {a} ({:?} to {:?}) is on no piece", ring[a], ring[(a + 1) % n]));
    }
    // In piece order, so the message names the same edge every run.
    for piece in pieces {
        for k in 0..piece.len() {
            let (a, b) = (piece[k], piece[(k + 1) % piece.len()]);
            if b as usize != (a as usize + 1) % n && !inner.contains(&key(b, a)) {
                return Err(format!("edge {a} → {b} of a piece has no opposite edge: the pieces leave a gap"));
            }
        }
    }
    Ok(())
}

/// Convex pieces of a simple counter-clockwise ring, as index lists into it: [`triangulate`],
/// [`merge_convex`], then [`certify_cover`], in O(n log n).
///
/// # Errors
/// A ring that is not simple, or (a bug) pieces that fail the certificate.
pub fn convex_pieces(ring: &[Vector]) -> Result<Vec<Vec<u32>>, String> {
    let triangles = triangulate(ring)?;
    let pieces = merge_convex(ring, &triangles)?;
    certify_cover(ring, &pieces).map_err(|e| format!("the convex decomposition failed its exact check: {e}"))?;
    Ok(pieces)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(points: &[[Real; 2]]) -> Vec<Vector> {
        points.iter().map(|p| Vector::new(p[0], p[1])).collect()
    }

    /// Even-odd ray casting, independent of everything above.
    fn even_odd(r: &[Vector], p: Vector) -> bool {
        let mut inside = false;
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
                inside = !inside;
            }
        }
        inside
    }

    /// Every piece is convex, every ring vertex is used, and the U's notch is in no piece.
    #[test]
    fn a_u_becomes_convex_pieces_that_cover_it() {
        let u = ring(&[
            [-6.0, -6.0],
            [6.0, -6.0],
            [6.0, 6.0],
            [4.0, 6.0],
            [4.0, -4.0],
            [-4.0, -4.0],
            [-4.0, 6.0],
            [-6.0, 6.0],
        ]);
        let t = triangulate(&u).unwrap();
        assert_eq!(t.len(), 6);
        let pieces = merge_convex(&u, &t).unwrap();
        assert_eq!(certify_cover(&u, &pieces), Ok(()));
        // Two reflex vertices: Hertel–Mehlhorn needs at least 3 pieces and at most 4 × 2 + 1.
        assert!((3..=9).contains(&pieces.len()), "{pieces:?}");
        let mut used: Vec<u32> = pieces.iter().flatten().copied().collect();
        used.sort();
        used.dedup();
        assert_eq!(used, (0..8).collect::<Vec<u32>>());
    }

    /// The certificate refuses a missing piece, a duplicated one, a reversed one, a piece that
    /// overlaps another, and a non-convex piece; it accepts the plain triangulation.
    #[test]
    fn the_certificate_refuses_every_broken_cover() {
        let sq = ring(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 1.0], [0.0, 2.0]]);
        let tri = triangulate(&sq).unwrap();
        let as_pieces: Vec<Vec<u32>> = tri.iter().map(|t| t.to_vec()).collect();
        assert_eq!(certify_cover(&sq, &as_pieces), Ok(()));
        let pieces = merge_convex(&sq, &tri).unwrap();
        assert_eq!(certify_cover(&sq, &pieces), Ok(()));
        assert!(certify_cover(&sq, &pieces[1..]).unwrap_err().contains("on no piece"));
        let mut twice = pieces.clone();
        twice.push(pieces[0].clone());
        assert!(certify_cover(&sq, &twice).unwrap_err().contains("twice"));
        let mut reversed = pieces.clone();
        reversed[0].reverse();
        assert!(certify_cover(&sq, &reversed).is_err());
        // The dent's convex hull as one piece: not convex at (1, 1).
        let hull = vec![vec![0, 1, 2, 3, 4, 5]];
        assert!(certify_cover(&sq, &hull).unwrap_err().contains("not convex"));
        // A pentagram's vertex order turns left everywhere but winds twice.
        let star: Vec<Vector> = (0..5).map(|k| Vector::from_angle(k as Real * std::f64::consts::TAU / 5.0)).collect();
        let twice_around = vec![vec![0, 2, 4, 1, 3]];
        assert!(certify_cover(&star, &twice_around).unwrap_err().contains("winds 2 times"));
    }

    /// Crossing edges and a repeated point are refused, not triangulated.
    #[test]
    fn non_simple_rings_are_refused() {
        let bowtie = ring(&[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]);
        assert!(triangulate(&bowtie).unwrap_err().contains("not simple"));
        let pinched = ring(&[[0.0, 0.0], [2.0, 0.0], [1.0, 1.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0]]);
        assert!(triangulate(&pinched).unwrap_err().contains("not simple"));
    }

    /// Random star polygons of 5 to 300 vertices: the pieces pass the certificate and agree
    /// with even-odd ray casting on random points.
    #[test]
    fn random_stars_decompose_exactly() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        for case in 0..200 {
            let n = 5 + case % 296;
            let r: Vec<Vector> = (0..n)
                .map(|k| Vector::from_angle(k as Real * std::f64::consts::TAU / n as Real) * rng.random_range(0.2..1.0))
                .collect();
            let pieces = convex_pieces(&r).unwrap();
            for _ in 0..200 {
                let p = Vector::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                let in_pieces = pieces.iter().any(|piece| {
                    (0..piece.len()).all(|k| {
                        let (a, b) = (r[piece[k] as usize], r[piece[(k + 1) % piece.len()] as usize]);
                        (b - a).perp_dot(p - a) >= 0.0
                    })
                });
                assert_eq!(in_pieces, even_odd(&r, p), "case {case} at {p:?}");
            }
        }
    }
}
