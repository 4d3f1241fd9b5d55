//! The tangent graph and Dijkstra's algorithm on it.
//!
//! Nodes are tangent points on circles; edges are straight tangent segments (weight: length)
//! or arcs along a circle (weight: radius × |sweep|). Every edge is stored in both directions,
//! an arc with its sweep negated on the way back, so a route can be turned into path pieces
//! without looking anything up.
//!
//! Dijkstra breaks ties between equal distances by node index, so the route found is the same
//! on every run and every machine: the bound is deterministic like the rest of the crate.

use crate::geometry::{Point, Real};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// One step of a route: (from node, to node, arc sweep from `from`'s angle, rad, or `None` for a
/// straight edge).
pub(super) type Step = (usize, usize, Option<Real>);

/// An undirected weighted graph of tangent points.
///
/// Nodes are never merged: two tangents that touch a circle at the same point give two nodes,
/// joined by a zero-length arc, which keeps the construction simple and costs nothing in
/// Dijkstra.
#[derive(Default)]
pub(super) struct Graph {
    /// Each node's position, m.
    pub(super) point: Vec<Point>,
    /// Each node's circle (an index into the scene's circles).
    pub(super) circle: Vec<usize>,
    /// Each node's angle about its circle's centre, rad (0 for the start and goal).
    pub(super) angle: Vec<Real>,
    /// (to, weight, sweep from this node's angle for an arc).
    adj: Vec<Vec<(usize, Real, Option<Real>)>>,
}

impl Graph {
    /// Adds a node at `p` (m), on `circle` at `angle` (rad); returns its index.
    pub(super) fn add_node(&mut self, circle: usize, p: Point, angle: Real) -> usize {
        self.point.push(p);
        self.circle.push(circle);
        self.angle.push(angle);
        self.adj.push(Vec::new());
        self.point.len() - 1
    }

    /// An undirected edge of weight `w` (m); an arc's `sweep` is counter-clockwise from `a` to `b`.
    pub(super) fn add_edge(&mut self, a: usize, b: usize, w: Real, sweep: Option<Real>) {
        self.adj[a].push((b, w, sweep));
        self.adj[b].push((a, w, sweep.map(|s| -s)));
    }

    /// The shortest route from `source` to `target`: its length (m) and its steps in order;
    /// `None` when the target is unreachable.
    pub(super) fn dijkstra(&self, source: usize, target: usize) -> Option<(Real, Vec<Step>)> {
        /// A heap entry: distance and node, ordered so the heap pops the nearest (then the
        /// lowest index) first.
        #[derive(PartialEq)]
        struct State(Real, usize);
        impl Eq for State {}
        impl Ord for State {
            fn cmp(&self, other: &Self) -> Ordering {
                other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
            }
        }
        impl PartialOrd for State {
            fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
                Some(self.cmp(other))
            }
        }
        let n = self.point.len();
        let mut dist = vec![Real::INFINITY; n];
        let mut prev: Vec<Option<(usize, Option<Real>)>> = vec![None; n];
        let mut heap = BinaryHeap::new();
        dist[source] = 0.0;
        heap.push(State(0.0, source));
        while let Some(State(d, u)) = heap.pop() {
            if d > dist[u] {
                continue;
            }
            if u == target {
                break;
            }
            for &(v, w, sweep) in &self.adj[u] {
                let nd = d + w;
                if nd < dist[v] {
                    dist[v] = nd;
                    prev[v] = Some((u, sweep));
                    heap.push(State(nd, v));
                }
            }
        }
        if !dist[target].is_finite() {
            return None;
        }
        let mut route = Vec::new();
        let mut at = target;
        while let Some((from, sweep)) = prev[at] {
            route.push((from, at, sweep));
            at = from;
        }
        route.reverse();
        Some((dist[target], route))
    }
}
