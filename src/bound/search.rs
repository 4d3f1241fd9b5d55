//! One search round over the tangent visibility graph of a [`Scene`].
//!
//! A round takes a [`Region`]: which circles, and which pairs of circles, may carry the path.
//! It then builds the graph the [module docs](super) describe and runs Dijkstra on it:
//!
//! 1. **Nodes and straight edges**: for every selected pair of circles, each common tangent that
//!    fits both ends ([`Scene::tangent_fits`]) and is collision-free becomes an edge between
//!    two nodes, one on each circle (the start and goal, of radius 0, have one node each).
//! 2. **Arcs**: on each circle, the nodes sorted by angle are joined to their neighbours by the
//!    arc between them, counter-clockwise, when the arc is clear ([`Scene::arc_free`]).
//! 3. **Dijkstra** from the start node to the goal node ([`super::graph::Graph::dijkstra`]).
//!
//! The regions trade exactness for work. `All` and `Ellipse(L)` are exact for paths up to `L`
//! long: a circle further than `L` in total from start and goal cannot be on such a path, and
//! neither can a pair whose shortest start → pair → goal detour exceeds `L`. `Corridor` keeps
//! circles near the start–goal segment and pairs at most `max_edge` apart, which makes the work
//! linear in the circle count but the result only a feasible path, not a bound.

use super::geom::{point_segment_distance, tangents, wrap_positive, MIN_SEGMENT, TOL};
use super::graph::Graph;
use super::scene::Scene;
use super::{PathPiece, MAX_CORRIDOR_PAIRS};
use crate::geometry::{Point, Real};

/// The search would need more circles than its cap ([`super::MAX_CIRCLES`], or
/// [`super::MAX_CORRIDOR_CIRCLES`] for a corridor).
pub(super) struct TooLarge;

/// Which circles and circle pairs one search round takes.
#[derive(Clone, Copy)]
pub(super) enum Region {
    /// All of them.
    All,
    /// Those a path of at most this length (m) could visit.
    Ellipse(Real),
    /// Circles within `half_width` (m) of the start–goal segment, and pairs at most `max_edge`
    /// (m) apart.
    Corridor {
        /// Largest distance of a circle from the start–goal segment, m.
        half_width: Real,
        /// Largest gap between the two circles of a tangent edge, m.
        max_edge: Real,
    },
}

/// A found path: its length (m) and its pieces from start to goal (zero-length pieces are
/// dropped later, by the caller).
pub(super) type Found = (Real, Vec<PathPiece>);

/// The circles one round takes, and what its pair filter needs.
struct Round {
    /// Each circle's distance from the start (0 when it contains it), m: a path through the
    /// circle is at least `to_start + to_goal` long.
    to_start: Vec<Real>,
    /// Each circle's distance from the goal, m.
    to_goal: Vec<Real>,
    /// The length limit of an [`Region::Ellipse`].
    limit: Option<Real>,
    /// The selected circles: start and goal first, then (for a corridor) sorted by x.
    selected: Vec<usize>,
    /// The pair reach of a [`Region::Corridor`].
    max_edge: Option<Real>,
    /// The largest selected radius, m (for the sorted sweep's early stop).
    rho_max: Real,
}

/// What to do with a pair of circles, decided before any of its tangents is built.
/// Deciding per pair, cheaply, is what keeps a round's work near the pairs that matter.
enum Pair {
    /// Build its tangents.
    Take,
    /// Leave it out.
    Skip,
    /// Leave it and every later partner out (sorted by x, they are all too far).
    Stop,
}

/// The graph under construction, with each circle's nodes.
struct Tangents {
    /// The graph so far.
    graph: Graph,
    /// The one node of each radius-0 circle, once made.
    point_node: Vec<Option<usize>>,
    /// The nodes on each proper circle, for its arcs.
    on_circle: Vec<Vec<usize>>,
    /// The start's node.
    source: usize,
    /// The goal's node.
    target: usize,
}

impl Scene {
    /// One search round. With `limit`, only circles and circle pairs that a path of that length
    /// could visit; without, all. Returns the length and pieces of the shortest path in the
    /// graph, if the goal is reachable; [`TooLarge`] when more than `cap` circles qualify.
    pub(super) fn solve(&self, limit: Option<Real>, cap: usize) -> Result<Option<Found>, TooLarge> {
        let region = match limit {
            Some(l) => Region::Ellipse(l),
            None => Region::All,
        };
        self.solve_in(region, cap)
    }

    /// One search round over the circles and circle pairs of `region`, at most `cap` of them
    /// besides the start and goal.
    pub(super) fn solve_in(&self, region: Region, cap: usize) -> Result<Option<Found>, TooLarge> {
        let round = self.round(region, cap)?;
        let mut t = Tangents::new(self, &round);
        self.add_tangents(&round, &mut t);
        self.add_arcs(&mut t);
        Ok(self.route(&t))
    }

    /// Selects the circles of `region`, refusing more than `cap`.
    ///
    /// An ellipse keeps a circle when some path of the limit's length could touch it (its
    /// distance from the start plus its distance from the goal is within the limit); a corridor
    /// keeps the circles near the start–goal segment. The start and goal are always kept.
    fn round(&self, region: Region, cap: usize) -> Result<Round, TooLarge> {
        let (s, g) = (self.circles[0].c, self.circles[1].c);
        let n = self.circles.len();
        let to_start: Vec<Real> = self.circles.iter().map(|c| ((c.c - s).length() - c.rho).max(0.0)).collect();
        let to_goal: Vec<Real> = self.circles.iter().map(|c| ((c.c - g).length() - c.rho).max(0.0)).collect();
        let (limit, max_edge) = match region {
            Region::Ellipse(l) => (Some(l), None),
            Region::All => (None, None),
            Region::Corridor { max_edge, .. } => (None, Some(max_edge)),
        };
        let within = |l: Real| l <= limit.unwrap_or(Real::INFINITY) + TOL;
        let mut selected: Vec<usize> = match region {
            Region::Corridor { half_width, .. } => (0..n)
                .filter(|&i| {
                    let c = &self.circles[i];
                    i < 2 || point_segment_distance(c.c, s, g) - c.rho <= half_width
                })
                .collect(),
            _ => (0..n).filter(|&i| i < 2 || within(to_start[i] + to_goal[i])).collect(),
        };
        if selected.len() - 2 > cap {
            return Err(TooLarge);
        }
        // In a corridor, pairs further apart than `max_edge` get no tangents: sorted by x, each
        // circle only meets the circles within that reach, so the work is linear in the
        // circle count rather than quadratic.
        if max_edge.is_some() {
            selected[2..].sort_by(|&a, &b| self.circles[a].c.x.total_cmp(&self.circles[b].c.x));
        }
        let rho_max = selected.iter().map(|&i| self.circles[i].rho).fold(0.0, Real::max);
        let round = Round { to_start, to_goal, limit, selected, max_edge, rho_max };
        if max_edge.is_some() && self.corridor_pairs_exceed(&round, MAX_CORRIDOR_PAIRS) {
            return Err(TooLarge);
        }
        Ok(round)
    }

    /// Whether a corridor round would test more than `cap` pairs for tangents. Counting costs
    /// a distance per pair in reach; testing one costs a collision sweep. The reach bounds the
    /// pairs per circle only while circles are sparse: along a 100,000-vertex comb with
    /// 3 mm teeth, 7,800 corners in a corridor had 6,000 neighbours each, and the tangent graph
    /// ran for more than 15 minutes.
    fn corridor_pairs_exceed(&self, round: &Round, cap: usize) -> bool {
        let mut pairs = 0usize;
        for (k, &i) in round.selected.iter().enumerate() {
            for &j in &round.selected[k + 1..] {
                match self.pair(round, k, i, j) {
                    Pair::Take => pairs += 1,
                    Pair::Skip => continue,
                    Pair::Stop => break,
                }
                if pairs > cap {
                    return true;
                }
            }
        }
        false
    }

    /// Whether the pair (`i` at position `k` of the selection, `j` after it) can carry a path
    /// of the round: within a corridor's reach, and, in an ellipse, on some start → i → j →
    /// goal (or j before i) route no longer than the limit, the gap between the circles counted
    /// at its shortest.
    fn pair(&self, round: &Round, k: usize, i: usize, j: usize) -> Pair {
        if i == 0 && j == 1 {
            return Pair::Skip; // the caller tested the straight line
        }
        let (ci, cj) = (&self.circles[i], &self.circles[j]);
        if let Some(reach) = round.max_edge {
            // Start and goal (the first two) meet every circle; the rest are sorted by x.
            if k >= 2 && cj.c.x - ci.c.x > reach + 2.0 * round.rho_max {
                return Pair::Stop;
            }
            if (cj.c - ci.c).length() - ci.rho - cj.rho > reach {
                return Pair::Skip;
            }
        }
        if let Some(limit) = round.limit {
            let gap = ((cj.c - ci.c).length() - ci.rho - cj.rho).max(0.0);
            let (s, g) = (&round.to_start, &round.to_goal);
            if !((s[i] + gap + g[j]).min(s[j] + gap + g[i]) <= limit + TOL) {
                return Pair::Skip;
            }
        }
        Pair::Take
    }

    /// Step 1: a straight edge for every fitting, collision-free tangent of every pair taken.
    fn add_tangents(&self, round: &Round, t: &mut Tangents) {
        let selected = &round.selected;
        for (k, &i) in selected.iter().enumerate() {
            for &j in &selected[k + 1..] {
                match self.pair(round, k, i, j) {
                    Pair::Take => {}
                    Pair::Skip => continue,
                    Pair::Stop => break,
                }
                let (ci, cj) = (&self.circles[i], &self.circles[j]);
                for (p1, n1, p2, n2) in tangents(ci.c, ci.rho, cj.c, cj.rho) {
                    let d = p2 - p1;
                    let len = d.length();
                    if len < MIN_SEGMENT {
                        continue;
                    }
                    let dir = d / len;
                    if !self.tangent_fits(i, n1, dir) || !self.tangent_fits(j, n2, -dir) || !self.segment_free(p1, p2) {
                        continue;
                    }
                    let a = t.node(self, i, p1, n1);
                    let b = t.node(self, j, p2, n2);
                    t.graph.add_edge(a, b, len, None);
                }
            }
        }
    }

    /// Step 2: on each circle, an arc edge between angularly consecutive nodes, where clear.
    /// Only consecutive pairs are joined (counter-clockwise, and the last back to the first):
    /// a longer arc passes a node and is the sum of shorter ones, so nothing is lost.
    fn add_arcs(&self, t: &mut Tangents) {
        for (ci, ids) in t.on_circle.iter_mut().enumerate() {
            if ids.len() < 2 {
                continue;
            }
            ids.sort_by(|&a, &b| t.graph.angle[a].total_cmp(&t.graph.angle[b]));
            let candidates = self.arc_candidates(ci);
            let rho = self.circles[ci].rho;
            for k in 0..ids.len() {
                let (a, b) = (ids[k], ids[(k + 1) % ids.len()]);
                let sweep = wrap_positive(t.graph.angle[b] - t.graph.angle[a]);
                if self.arc_free(ci, &candidates, t.graph.angle[a], sweep) {
                    t.graph.add_edge(a, b, rho * sweep, Some(sweep));
                }
            }
        }
    }

    /// Step 3: the shortest route from start to goal, as path pieces: a straight edge becomes a
    /// [`PathPiece::Line`], an arc edge a [`PathPiece::Arc`] on its circle with the sweep the
    /// edge was stored with (negated when walked backwards).
    fn route(&self, t: &Tangents) -> Option<Found> {
        let graph = &t.graph;
        graph.dijkstra(t.source, t.target).map(|(length, route)| {
            let pieces = route
                .into_iter()
                .map(|(from, to, sweep)| match sweep {
                    None => PathPiece::Line { from: graph.point[from], to: graph.point[to] },
                    Some(sweep) => {
                        let c = &self.circles[graph.circle[from]];
                        PathPiece::Arc { center: c.c, radius: c.rho, from_angle: graph.angle[from], sweep }
                    }
                })
                .collect();
            (length, pieces)
        })
    }
}

impl Tangents {
    /// The graph with its start and goal nodes; a start or goal that lies on a selected circle
    /// also gets a node on that circle (joined to it at no cost), since no tangent reaches it.
    fn new(scene: &Scene, round: &Round) -> Self {
        let n = scene.circles.len();
        let (s, g) = (scene.circles[0].c, scene.circles[1].c);
        let mut graph = Graph::default();
        let mut point_node: Vec<Option<usize>> = vec![None; n];
        let mut on_circle: Vec<Vec<usize>> = vec![Vec::new(); n];
        let (source, target) = (graph.add_node(0, s, 0.0), graph.add_node(1, g, 0.0));
        (point_node[0], point_node[1]) = (Some(source), Some(target));
        for &i in &round.selected[2..] {
            let c = &scene.circles[i];
            for (p, id) in [(s, source), (g, target)] {
                if c.rho > 0.0 && ((p - c.c).length() - c.rho).abs() <= TOL {
                    let on = graph.add_node(i, p, (p.y - c.c.y).atan2(p.x - c.c.x));
                    on_circle[i].push(on);
                    graph.add_edge(id, on, 0.0, None);
                }
            }
        }
        Tangents { graph, point_node, on_circle, source, target }
    }

    /// The node for tangent point `p` (outward normal `normal`) on circle `ci`: a new one on a
    /// proper circle, the circle's only node on a point.
    fn node(&mut self, scene: &Scene, ci: usize, p: Point, normal: Point) -> usize {
        if scene.circles[ci].rho == 0.0 {
            *self.point_node[ci].get_or_insert_with(|| self.graph.add_node(ci, p, 0.0))
        } else {
            let id = self.graph.add_node(ci, p, normal.y.atan2(normal.x));
            self.on_circle[ci].push(id);
            id
        }
    }
}
