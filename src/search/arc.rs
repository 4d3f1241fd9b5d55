//! Paths of constant-curvature pieces: what the search's motion primitives and Dubins words
//! are made of, and what it returns.

use crate::geometry::Real;
use serde::Serialize;

/// A pose in the plane: position (m) and heading (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose2 {
    /// m.
    pub x: Real,
    /// m.
    pub y: Real,
    /// Heading, rad, counter-clockwise from +x.
    pub theta: Real,
}

impl Pose2 {
    /// A pose from its parts.
    pub fn new(x: Real, y: Real, theta: Real) -> Self {
        Pose2 { x, y, theta }
    }
}

/// A piece of linearly varying curvature driven forward: κ(s) = `kappa` + `sharpness` · s for
/// s ∈ [0, `length`]. With `sharpness` 0 (every piece of a robot without a sharpness limit) it
/// is a straight segment when `kappa` is 0, else a circular arc of radius 1/|kappa| turning
/// left for positive `kappa`; otherwise it is a piece of a clothoid (Euler spiral), the
/// transition a car drives while it turns its steering wheel at a constant rate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct Arc {
    /// Signed curvature at the start, 1/m (positive turns left).
    pub kappa: Real,
    /// Arc length, m (≥ 0).
    pub length: Real,
    /// dκ/ds along the piece, 1/m² (0 for lines and arcs).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub sharpness: Real,
}

fn is_zero(v: &Real) -> bool {
    *v == 0.0
}

/// Gauss–Legendre nodes and weights on [−1, 1], 10 points: exact for polynomials of degree 19,
/// and for cos/sin of a heading that turns by at most 0.5 rad per subinterval (and bends by at
/// most 0.5 rad through its quadratic term) accurate to rounding.
const GAUSS_LEGENDRE_10: [(Real, Real); 5] = [
    (0.148_874_338_981_631_2, 0.295_524_224_714_752_9),
    (0.433_395_394_129_247_2, 0.269_266_719_309_996_4),
    (0.679_409_568_299_024_4, 0.219_086_362_515_982_04),
    (0.865_063_366_688_984_5, 0.149_451_349_150_580_6),
    (0.973_906_528_517_171_7, 0.066_671_344_308_688_14),
];

impl Arc {
    /// A line (`kappa` 0) or a circular arc: constant curvature `kappa` (1/m) for `length` m.
    pub const fn new(kappa: Real, length: Real) -> Arc {
        Arc { kappa, length, sharpness: 0.0 }
    }

    /// A clothoid piece: curvature `kappa` (1/m) at its start, changing by `sharpness` (1/m²)
    /// per metre, for `length` m.
    pub const fn clothoid(kappa: Real, sharpness: Real, length: Real) -> Arc {
        Arc { kappa, length, sharpness }
    }

    /// Curvature `s` m into the piece, 1/m.
    pub fn kappa_at(&self, s: Real) -> Real {
        self.kappa + self.sharpness * s
    }

    /// Curvature at the end of the piece, 1/m.
    pub fn kappa_end(&self) -> Real {
        self.kappa_at(self.length)
    }

    /// Largest |κ| on the piece, 1/m: κ is linear in s, so at one of its ends.
    pub fn max_abs_kappa(&self) -> Real {
        self.kappa.abs().max(self.kappa_end().abs())
    }

    /// The piece cut into `n` equal consecutive pieces (the same curve).
    pub fn split(&self, n: usize) -> impl Iterator<Item = Arc> + '_ {
        let part = self.length / n as Real;
        (0..n).map(move |k| Arc { kappa: self.kappa_at(part * k as Real), length: part, sharpness: self.sharpness })
    }

    /// The pose reached after driving `s` m along this arc from `from`; a negative `s` drives
    /// it backwards (the body turns by −κ per metre reversed, as a car's does).
    ///
    /// Lines and arcs use the chord form (sin(Δθ/2) based), which stays accurate for tiny
    /// curvatures where the textbook (sin(θ+Δθ) − sin θ)/κ loses all its digits. Clothoid
    /// pieces integrate the heading θ(u) = θ₀ + g(κu + σu²/2) by Gauss–Legendre quadrature
    /// (the Fresnel integrals in closed form lose digits for small σ, where this does not).
    pub fn advance(&self, from: Pose2, s: Real) -> Pose2 {
        if self.sharpness != 0.0 {
            return self.advance_clothoid(from, s);
        }
        let dtheta = self.kappa * s;
        // Chord length 2 sin(Δθ/2)/κ, written as s·sinc(Δθ/2) so that κ → 0 is exact.
        let half = 0.5 * dtheta;
        let sinc = if half.abs() < 1e-6 { 1.0 - half * half / 6.0 } else { half.sin() / half };
        let chord = s * sinc;
        let dir = from.theta + half;
        Pose2 { x: from.x + chord * dir.cos(), y: from.y + chord * dir.sin(), theta: from.theta + dtheta }
    }

    /// The clothoid's end in the frame of its start: the displacement (x, y) in metres along
    /// and to the left of the start heading. Cached per thread: CC turns reuse a handful of
    /// ramps (0 to ±κ_max at σ_max, and back) thousands of times while the words are solved
    /// and swept. It is a pure function of its arguments, so a cached value is the value.
    fn clothoid_displacement(k: Real, sigma: Real, s: Real) -> (Real, Real) {
        use std::cell::RefCell;
        use std::collections::HashMap;
        /// (κ₀, σ, s) as bits → the displacement (x, y), m. Hashed with the search's own
        /// multiplicative hasher: SipHash was a fifth of a CC search's time.
        type Displacements = HashMap<(u64, u64, u64), (Real, Real), std::hash::BuildHasherDefault<super::BinHasher>>;
        thread_local! {
            static CACHE: RefCell<Displacements> = RefCell::new(HashMap::default());
        }
        let key = (k.to_bits(), sigma.to_bits(), s.to_bits());
        if let Some(hit) = CACHE.with(|c| c.borrow().get(&key).copied()) {
            return hit;
        }
        let local = Arc::clothoid(k, sigma, s.abs()).integrate_clothoid(s);
        CACHE.with(|c| {
            let mut c = c.borrow_mut();
            // Bounded: partial advances along swept pieces are rarely asked twice.
            if c.len() >= 1 << 14 {
                c.clear();
            }
            c.insert(key, local);
        });
        local
    }

    fn advance_clothoid(&self, from: Pose2, s: Real) -> Pose2 {
        let (g, u) = (s.signum(), s.abs());
        let (k, sigma) = (self.kappa, self.sharpness);
        let (dx, dy) = Arc::clothoid_displacement(k, sigma, s);
        let (sin, cos) = from.theta.sin_cos();
        Pose2 {
            x: from.x + cos * dx - sin * dy,
            y: from.y + sin * dx + cos * dy,
            theta: from.theta + g * (k * u + 0.5 * sigma * u * u),
        }
    }

    /// [`Arc::clothoid_displacement`] by Gauss–Legendre quadrature of the heading, from
    /// heading 0.
    fn integrate_clothoid(&self, s: Real) -> (Real, Real) {
        let (g, u) = (s.signum(), s.abs());
        let (k, sigma) = (self.kappa, self.sharpness);
        let heading = |v: Real| g * (k * v + 0.5 * sigma * v * v);
        // Subintervals short enough that the heading turns by at most 0.5 rad in each, through
        // either its linear or its quadratic part.
        let k_most = k.abs().max((k + sigma * u).abs());
        let parts = ((u * k_most / 0.5).max(u * (sigma.abs() / 1.0).sqrt() / 0.7).ceil() as usize).max(1);
        let h = u / parts as Real;
        let (mut x, mut y) = (0.0, 0.0);
        for p in 0..parts {
            let mid = (p as Real + 0.5) * h;
            let (mut cx, mut cy) = (0.0, 0.0);
            for &(node, weight) in &GAUSS_LEGENDRE_10 {
                for v in [mid - 0.5 * h * node, mid + 0.5 * h * node] {
                    let (sin, cos) = heading(v).sin_cos();
                    cx += weight * cos;
                    cy += weight * sin;
                }
            }
            x += 0.5 * h * cx;
            y += 0.5 * h * cy;
        }
        (g * x, g * y)
    }
}

/// A path: a start pose and the constant-curvature pieces driven from it, in order. Its heading
/// is continuous (G1) and its curvature piecewise constant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ArcPath {
    /// Where the path starts.
    pub start: Pose2,
    /// The pieces, in driving order.
    pub pieces: Vec<Arc>,
}

impl ArcPath {
    /// Total length, m.
    pub fn length(&self) -> Real {
        self.pieces.iter().map(|a| a.length).sum()
    }

    /// The pose at the end of the last piece.
    pub fn end(&self) -> Pose2 {
        self.pieces.iter().fold(self.start, |p, a| a.advance(p, a.length))
    }

    /// Largest |κ| of any piece, 1/m (exact: κ is linear along each piece).
    pub fn max_curvature(&self) -> Real {
        self.pieces.iter().map(Arc::max_abs_kappa).fold(0.0, Real::max)
    }

    /// Largest |dκ/ds| of any piece, 1/m² (exact; 0 for lines and arcs). Curvature jumps
    /// between pieces are not counted here: see [`ArcPath::largest_curvature_jump`].
    pub fn max_sharpness(&self) -> Real {
        self.pieces.iter().filter(|a| a.length > 0.0).map(|a| a.sharpness.abs()).fold(0.0, Real::max)
    }

    /// The largest jump of curvature between consecutive pieces, 1/m, with the arc length (m)
    /// where it happens; `None` for fewer than two pieces. A jump is where a car would have to
    /// turn its wheels at once.
    pub fn largest_curvature_jump(&self) -> Option<(Real, Real)> {
        let mut s = 0.0;
        let mut worst: Option<(Real, Real)> = None;
        for w in self.pieces.windows(2) {
            s += w[0].length;
            let jump = (w[1].kappa - w[0].kappa_end()).abs();
            if worst.is_none_or(|(j, _)| jump > j) {
                worst = Some((jump, s));
            }
        }
        worst
    }

    /// Whether curvature is continuous along the path: no jump between consecutive pieces
    /// above `tolerance` (1/m).
    pub fn curvature_continuous(&self, tolerance: Real) -> bool {
        self.largest_curvature_jump().is_none_or(|(j, _)| j <= tolerance)
    }

    /// Poses at most `step` m apart along the path, both ends included.
    pub fn sample(&self, step: Real) -> Vec<Pose2> {
        let mut out = vec![self.start];
        let mut at = self.start;
        for a in &self.pieces {
            let n = (a.length / step).ceil().max(1.0) as usize;
            for i in 1..=n {
                out.push(a.advance(at, a.length * i as Real / n as Real));
            }
            at = a.advance(at, a.length);
        }
        out
    }
}

/// Which way the robot drives along a piece: the body heading stays along the direction of
/// travel (forward) or opposite it (reverse).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Gear {
    /// Driving forward.
    Forward,
    /// Driving backwards.
    Reverse,
}

impl Gear {
    /// +1 forward, −1 reverse: the sign of the body's signed arc length.
    pub fn sign(self) -> Real {
        match self {
            Gear::Forward => 1.0,
            Gear::Reverse => -1.0,
        }
    }
}

/// One motion of a [`Route`]: a constant-curvature piece driven forward or in reverse, or a turn
/// on the spot.
///
/// A driven piece's `arc.kappa` is the steering curvature: the body heading changes by
/// `kappa · s` over the signed body arc length `s` (`+length` forward, `−length` in reverse),
/// so a car steering left while reversing turns clockwise, as a real one does.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Motion {
    /// Drive `arc.length` m along `arc` in `gear`.
    Drive {
        /// The piece (curvature 1/m, length m ≥ 0).
        arc: Arc,
        /// Forward or reverse.
        gear: Gear,
    },
    /// Turn on the spot by `angle` rad (positive: counter-clockwise) about `base_link`.
    Spin {
        /// Signed turn, rad.
        angle: Real,
    },
}

impl Motion {
    /// The pose after this motion, starting at `from`.
    pub fn end(&self, from: Pose2) -> Pose2 {
        self.advance(from, 1.0)
    }

    /// The pose a fraction `t` ∈ [0, 1] of the way through this motion.
    pub fn advance(&self, from: Pose2, t: Real) -> Pose2 {
        match *self {
            Motion::Drive { arc, gear } => arc.advance(from, gear.sign() * arc.length * t),
            Motion::Spin { angle } => Pose2 { theta: from.theta + angle * t, ..from },
        }
    }

    /// Distance driven, m (0 for a spin).
    pub fn driven(&self) -> Real {
        match self {
            Motion::Drive { arc, .. } => arc.length,
            Motion::Spin { .. } => 0.0,
        }
    }

    /// The gear of a driven piece; `None` for a spin.
    pub fn gear(&self) -> Option<Gear> {
        match self {
            Motion::Drive { gear, .. } => Some(*gear),
            Motion::Spin { .. } => None,
        }
    }
}

/// A route that may reverse and turn on the spot: a start pose and the motions driven from it.
/// Poses are continuous; the direction of travel flips at *cusps* (a change of gear) and the
/// heading jumps at spins.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Route {
    /// Where the route starts (body heading).
    pub start: Pose2,
    /// The motions, in order.
    pub motions: Vec<Motion>,
}

/// A maximal run of a [`Route`] in one gear, or one spin: what the planner refines and the
/// certifier proves piece by piece.
#[derive(Debug, Clone, PartialEq)]
pub enum RouteSegment {
    /// A run in one gear, as a forward path in the *travel frame*: its poses face the direction
    /// of travel. For [`Gear::Forward`] that is the body pose; for [`Gear::Reverse`] the body
    /// faces the other way, so the body heading is the path's heading + π and a footprint
    /// point `b` in `base_link` sits at `−b` in the travel frame (see
    /// [`crate::robot::Footprint::turned_half`]).
    Drive {
        /// Forward or reverse.
        gear: Gear,
        /// The run in the travel frame.
        path: ArcPath,
    },
    /// A turn on the spot at `at` (body pose before the turn) by `angle` rad.
    Spin {
        /// The body pose before the turn.
        at: Pose2,
        /// Signed turn, rad.
        angle: Real,
    },
}

impl RouteSegment {
    /// The body pose where this segment starts.
    pub fn start_body_pose(&self) -> Pose2 {
        match self {
            RouteSegment::Drive { gear: Gear::Forward, path } => path.start,
            RouteSegment::Drive { gear: Gear::Reverse, path } => turned_half(path.start),
            RouteSegment::Spin { at, .. } => *at,
        }
    }

    /// The body pose where this segment ends.
    pub fn end_body_pose(&self) -> Pose2 {
        match self {
            RouteSegment::Drive { gear: Gear::Forward, path } => path.end(),
            RouteSegment::Drive { gear: Gear::Reverse, path } => turned_half(path.end()),
            RouteSegment::Spin { at, angle } => Pose2 { theta: at.theta + angle, ..*at },
        }
    }
}

/// The same position facing the other way.
pub fn turned_half(p: Pose2) -> Pose2 {
    Pose2 { theta: p.theta + std::f64::consts::PI, ..p }
}

impl Route {
    /// Distance driven, m (spins add nothing).
    pub fn length(&self) -> Real {
        self.motions.iter().map(Motion::driven).sum()
    }

    /// Distance driven in reverse, m.
    pub fn reverse_length(&self) -> Real {
        self.motions.iter().filter(|m| m.gear() == Some(Gear::Reverse)).map(Motion::driven).sum()
    }

    /// Total angle turned on the spot, rad.
    pub fn spin_angle(&self) -> Real {
        self.motions
            .iter()
            .map(|m| match m {
                Motion::Spin { angle } => angle.abs(),
                Motion::Drive { .. } => 0.0,
            })
            .sum()
    }

    /// Changes of gear between consecutive driven pieces (spins between them do not count as
    /// driving, so forward–spin–reverse is one cusp): Bench-MR's `cusps`.
    pub fn cusps(&self) -> usize {
        let gears: Vec<Gear> = self.motions.iter().filter_map(Motion::gear).collect();
        gears.windows(2).filter(|w| w[0] != w[1]).count()
    }

    /// The pose at the end.
    pub fn end(&self) -> Pose2 {
        self.motions.iter().fold(self.start, |p, m| m.end(p))
    }

    /// Body poses along the route at most `step` m apart while driving and `step_angle` rad
    /// apart while turning on the spot, both ends included.
    pub fn sample(&self, step: Real, step_angle: Real) -> Vec<Pose2> {
        let mut out = vec![self.start];
        let mut at = self.start;
        for m in &self.motions {
            let extent = match m {
                Motion::Drive { arc, .. } => arc.length / step,
                Motion::Spin { angle } => angle.abs() / step_angle,
            };
            let n = extent.ceil().max(1.0) as usize;
            for i in 1..=n {
                out.push(m.advance(at, i as Real / n as Real));
            }
            at = m.end(at);
        }
        out
    }

    /// The route as a forward path when it neither reverses nor spins.
    pub fn as_forward(&self) -> Option<ArcPath> {
        let pieces = self
            .motions
            .iter()
            .map(|m| match *m {
                Motion::Drive { arc, gear: Gear::Forward } => Some(arc),
                _ => None,
            })
            .collect::<Option<Vec<Arc>>>()?;
        Some(ArcPath { start: self.start, pieces })
    }

    /// The route cut at every cusp and spin: runs in one gear (in their travel frames) and the
    /// spins between them. Consecutive spins are merged, and zero-length pieces dropped.
    pub fn segments(&self) -> Vec<RouteSegment> {
        let mut out: Vec<RouteSegment> = Vec::new();
        let mut at = self.start;
        for m in &self.motions {
            match *m {
                Motion::Spin { angle } => match out.last_mut() {
                    Some(RouteSegment::Spin { angle: a, .. }) => *a += angle,
                    _ => out.push(RouteSegment::Spin { at, angle }),
                },
                Motion::Drive { arc, gear } if arc.length > 0.0 => {
                    // In the travel frame a reverse piece is driven forward with the opposite
                    // curvature: the body turns by κ·(−s) while the travel heading is body + π.
                    let piece = match gear {
                        Gear::Forward => arc,
                        Gear::Reverse => Arc { kappa: -arc.kappa, length: arc.length, sharpness: -arc.sharpness },
                    };
                    match out.last_mut() {
                        Some(RouteSegment::Drive { gear: g, path }) if *g == gear => path.pieces.push(piece),
                        _ => {
                            let start = if gear == Gear::Forward { at } else { turned_half(at) };
                            out.push(RouteSegment::Drive { gear, path: ArcPath { start, pieces: vec![piece] } });
                        }
                    }
                }
                Motion::Drive { .. } => {}
            }
            at = m.end(at);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_half_circle_ends_opposite_at_twice_the_radius() {
        let a = Arc::new(0.5, PI * 2.0);
        let p = a.advance(Pose2::new(1.0, 1.0, 0.0), a.length);
        assert!((p.x - 1.0).abs() < 1e-12 && (p.y - 5.0).abs() < 1e-12, "{p:?}");
        assert!((p.theta - PI).abs() < 1e-12);
    }

    #[test]
    fn a_straight_piece_and_a_nearly_straight_arc_agree() {
        let s = Arc::new(0.0, 3.0).advance(Pose2::new(0.0, 0.0, 0.3), 3.0);
        let k = Arc::new(1e-12, 3.0).advance(Pose2::new(0.0, 0.0, 0.3), 3.0);
        assert!((s.x - k.x).abs() < 1e-11 && (s.y - k.y).abs() < 1e-11);
        assert!((s.x - 3.0 * 0.3f64.cos()).abs() < 1e-15);
    }

    #[test]
    fn a_reverse_piece_in_its_travel_frame_visits_the_same_poses_turned_half() {
        let start = Pose2::new(1.0, 2.0, 0.4);
        let route = Route {
            start,
            motions: vec![
                Motion::Drive { arc: Arc::new(0.5, 2.0), gear: Gear::Forward },
                Motion::Drive { arc: Arc::new(0.5, 1.5), gear: Gear::Reverse },
                Motion::Spin { angle: 0.3 },
                Motion::Spin { angle: -0.1 },
                Motion::Drive { arc: Arc::new(-0.25, 1.0), gear: Gear::Reverse },
            ],
        };
        assert_eq!(route.cusps(), 1);
        assert!((route.length() - 4.5).abs() < 1e-15 && (route.reverse_length() - 2.5).abs() < 1e-15);
        let segs = route.segments();
        assert_eq!(segs.len(), 4, "{segs:?}");
        // Body poses join up, and the reverse run ends where the body ends.
        for w in segs.windows(2) {
            let (a, b) = (w[0].end_body_pose(), w[1].start_body_pose());
            assert!((a.x - b.x).abs() < 1e-12 && (a.y - b.y).abs() < 1e-12);
            let turn = a.theta - b.theta;
            assert!(turn.sin().abs() < 1e-12 && turn.cos() > 0.0, "{a:?} {b:?}");
        }
        let end = segs.last().unwrap().end_body_pose();
        let want = route.end();
        assert!((end.x - want.x).abs() < 1e-12 && (end.y - want.y).abs() < 1e-12);
        // The reverse run's travel-frame pose at 0.75 m is the body pose at 0.75 m, turned half.
        let RouteSegment::Drive { gear: Gear::Reverse, path } = &segs[1] else { panic!("{segs:?}") };
        let body = Motion::Drive { arc: Arc::new(0.5, 1.5), gear: Gear::Reverse }.advance(segs[0].end_body_pose(), 0.5);
        let travel = path.pieces[0].advance(path.start, 0.75);
        assert!((body.x - travel.x).abs() < 1e-12 && (body.y - travel.y).abs() < 1e-12);
        assert!((body.theta + std::f64::consts::PI - travel.theta).abs() < 1e-12);
        assert!(route.as_forward().is_none());
    }
}
