//! Robots: a footprint in the `base_link` frame, a curvature limit and a sharpness limit.
//!
//! The pose that follows a path is the robot's root-link origin with its x axis along the path
//! tangent (Nav2's convention: the footprint is given in `base_link`, which for a car-like robot
//! is the centre of the rear axle). A robot is normally loaded from URDF with
//! [`crate::io::urdf::load_robot`].
//!
//! A [`Footprint`] is a *union* of convex pieces ([`FootprintShape`]: discs, rectangles,
//! convex polygons), kept twice: as written, for drawing and export, and as parry shapes for
//! collision queries, where a piece that lies inside another is dropped (it changes nothing in
//! the union but would cost a query per sample). No pieces is a point robot, the paper's model.
//!
//! Two numbers summarise a footprint for the rest of the crate: its circumradius (how far a
//! footprint point moves per radian of heading change, which the certifier's step bound uses)
//! and its half-width (the radius of a disc that passes wherever the footprint can, which the
//! lower bounds and the search use).
//!
//! ```
//! use slimepath::robot::{Capabilities, CurvatureSource, Footprint, FootprintShape, Robot};
//!
//! // A 1.2 × 0.6 m chassis whose base_link is 0.3 m behind its centre, plus a round bumper.
//! let footprint = Footprint::from_pieces(vec![
//!     FootprintShape::Rectangle { center: [0.3, 0.0], size: [1.2, 0.6], yaw: 0.0 },
//!     FootprintShape::Disc { center: [0.9, 0.0], radius: 0.3 },
//! ])
//! .expect("valid pieces");
//! assert!((footprint.circumradius() - 1.2).abs() < 1e-12); // the bumper's tip, 0.9 + 0.3 m
//! assert!((footprint.half_width() - 0.3).abs() < 1e-12);
//! // No sharpness limit: curvature may jump (as on an arc-and-line route); forward only.
//! let robot = Robot::new("cart", footprint).with_curvature(Some(0.5), CurvatureSource::Override);
//! assert_eq!((robot.max_sharpness, robot.capabilities), (None, Capabilities::default()));
//! assert_eq!(robot.min_turning_radius(), Some(2.0)); // m
//! // Padding grows every piece: Nav2's footprint_padding.
//! let padded = robot.footprint.padded(0.05).unwrap();
//! assert!((padded.circumradius() - 1.25).abs() < 1e-12);
//! ```

use crate::geometry::polygon::{
    circumscribed_polygon, convex_hull, convex_hull_xy, exact_convex_polygon, rectangle_corners, regular_polygon,
    signed_area,
};
use crate::geometry::{Pose, Real, Vector};
use parry2d_f64::shape::{Ball, Cuboid, SharedShape};

/// One convex piece of a footprint, in the `base_link` frame (m, rad).
#[derive(Debug, Clone, PartialEq)]
pub enum FootprintShape {
    /// A disc of the given radius (m) centred at `center`.
    Disc {
        /// Centre in `base_link`, m.
        center: [Real; 2],
        /// Radius, m.
        radius: Real,
    },
    /// A rectangle: centre, full size (length along x, width along y) and yaw.
    Rectangle {
        /// Centre in `base_link`, m.
        center: [Real; 2],
        /// Full length and width, m.
        size: [Real; 2],
        /// Yaw in `base_link`, rad.
        yaw: Real,
    },
    /// A convex polygon, counter-clockwise, in `base_link`, m.
    ConvexPolygon {
        /// Vertices, m.
        vertices: Vec<[Real; 2]>,
    },
}

impl FootprintShape {
    /// The piece's outline as a closed polygon in `base_link` (discs as 32-gons), for drawing.
    pub fn outline(&self) -> Vec<[Real; 2]> {
        match self {
            FootprintShape::Disc { center, radius } => regular_polygon(*center, *radius, 32).collect(),
            FootprintShape::Rectangle { center, size, yaw } => {
                rectangle_corners(*center, *size, *yaw).iter().map(|v| [v.x, v.y]).collect()
            }
            FootprintShape::ConvexPolygon { vertices } => vertices.clone(),
        }
    }

    /// The parry shape and its pose in `base_link`.
    pub fn to_parry(&self) -> Option<(Pose, SharedShape)> {
        match self {
            FootprintShape::Disc { center, radius } => {
                Some((Pose::new(Vector::new(center[0], center[1]), 0.0), SharedShape::new(Ball::new(*radius))))
            }
            FootprintShape::Rectangle { center, size, yaw } => Some((
                Pose::new(Vector::new(center[0], center[1]), *yaw),
                SharedShape::new(Cuboid::new(Vector::new(size[0] / 2.0, size[1] / 2.0))),
            )),
            FootprintShape::ConvexPolygon { vertices } => {
                // The exact hull, built unmodified: parry's `from_convex_hull` drops vertices that
                // turn by less than about 1.7e-4 rad, which shrinks the footprint (unsafe).
                let pts: Vec<Vector> = vertices.iter().map(|v| Vector::new(v[0], v[1])).collect();
                exact_convex_polygon(convex_hull(&pts)).map(|p| (Pose::IDENTITY, SharedShape::new(p)))
            }
        }
    }

    /// Largest distance from the `base_link` origin to any point of the piece, m.
    pub fn circumradius(&self) -> Real {
        match self {
            FootprintShape::Disc { center, radius } => center[0].hypot(center[1]) + radius,
            _ => self.outline().iter().map(|v| v[0].hypot(v[1])).fold(0.0, Real::max),
        }
    }
}

/// Whether the convex `outer` part contains the whole `inner` piece: a disc when its centre is
/// inside and at least its radius from the boundary, any other piece when all its vertices
/// are inside (enough for convex pieces).
fn contains(outer: &(Pose, SharedShape), inner: &FootprintShape) -> bool {
    let (pose, shape) = outer;
    match inner {
        FootprintShape::Disc { center, radius } => {
            let c = Vector::new(center[0], center[1]);
            let proj = shape.project_point(pose, c, false);
            proj.is_inside && (proj.point - c).length() >= *radius
        }
        // A convex piece lies inside a convex part when all its vertices do.
        other => other.outline().iter().all(|v| shape.contains_point(pose, Vector::new(v[0], v[1]))),
    }
}

/// A robot's footprint: a union of convex pieces in `base_link`. No pieces means a point robot.
///
/// A union (rather than the convex hull) keeps concave footprints concave, e.g. a tractor with a
/// narrower trailer hitch, at the price of one narrow-phase query per piece.
#[derive(Debug, Clone)]
pub struct Footprint {
    pieces: Vec<FootprintShape>,
    parts: Vec<(Pose, SharedShape)>,
    circumradius: Real,
}

impl Footprint {
    /// The footprint of a point robot (the paper's model).
    pub fn point() -> Self {
        Footprint { pieces: Vec::new(), parts: Vec::new(), circumradius: 0.0 }
    }

    /// A footprint from convex pieces in `base_link`.
    ///
    /// Returns `None` when a piece is degenerate (zero size, non-finite, fewer than three
    /// non-collinear polygon vertices).
    pub fn from_pieces(pieces: Vec<FootprintShape>) -> Option<Self> {
        let mut parts = Vec::with_capacity(pieces.len());
        for p in &pieces {
            let ok = match p {
                FootprintShape::Disc { center, radius } => {
                    radius.is_finite() && *radius > 0.0 && center.iter().all(|c| c.is_finite())
                }
                FootprintShape::Rectangle { center, size, yaw } => {
                    size.iter().all(|s| s.is_finite() && *s > 0.0)
                        && center.iter().all(|c| c.is_finite())
                        && yaw.is_finite()
                }
                FootprintShape::ConvexPolygon { vertices } => {
                    vertices.len() >= 3 && vertices.iter().flatten().all(|c| c.is_finite())
                }
            };
            if !ok {
                return None;
            }
            parts.push(p.to_parry()?);
        }
        let circumradius = pieces.iter().map(FootprintShape::circumradius).fold(0.0, Real::max);
        // A piece inside another (a caster inside the chassis box) adds nothing to the union
        // but a narrow-phase query per sample; keep it for drawing, drop it from the parts.
        let contained: Vec<bool> = (0..pieces.len())
            .map(|i| {
                (0..pieces.len())
                    .any(|j| j != i && contains(&parts[j], &pieces[i]) && (i > j || !contains(&parts[i], &pieces[j])))
            })
            .collect();
        let parts = parts.into_iter().zip(contained).filter(|(_, c)| !c).map(|(p, _)| p).collect();
        Some(Footprint { pieces, parts, circumradius })
    }

    /// The footprint grown by `padding` m on every side (Nav2's `footprint_padding`): a point
    /// becomes a disc, a disc grows its radius, a rectangle its size by twice the padding, and
    /// a convex polygon moves every edge out by the padding (vertices at the mitred corners).
    /// Each grown piece contains the piece's Minkowski sum with a disc of that radius, so a path
    /// certified for the padded footprint keeps the real one at least `padding` from every
    /// obstacle. `None` when the padding is negative or not finite.
    pub fn padded(&self, padding: Real) -> Option<Footprint> {
        if !(padding.is_finite() && padding >= 0.0) {
            return None;
        }
        if padding == 0.0 {
            return Some(self.clone());
        }
        if self.is_point() {
            return Footprint::disc(padding);
        }
        let pieces = self
            .pieces
            .iter()
            .map(|p| match p {
                FootprintShape::Disc { center, radius } => {
                    FootprintShape::Disc { center: *center, radius: radius + padding }
                }
                FootprintShape::Rectangle { center, size, yaw } => FootprintShape::Rectangle {
                    center: *center,
                    size: [size[0] + 2.0 * padding, size[1] + 2.0 * padding],
                    yaw: *yaw,
                },
                FootprintShape::ConvexPolygon { vertices } => {
                    // The mitre assumes a convex counter-clockwise ring: offset the exact hull.
                    FootprintShape::ConvexPolygon { vertices: mitred_offset(&convex_hull_xy(vertices), padding) }
                }
            })
            .collect();
        Footprint::from_pieces(pieces)
    }

    /// A disc footprint of `radius` m centred on `base_link`.
    pub fn disc(radius: Real) -> Option<Self> {
        Self::from_pieces(vec![FootprintShape::Disc { center: [0.0, 0.0], radius }])
    }

    /// The radius when the collision footprint is one disc centred on `base_link` (its sweep
    /// then does not depend on the heading).
    pub fn centered_disc_radius(&self) -> Option<Real> {
        match self.parts.as_slice() {
            [(pose, shape)] if pose.translation.length() == 0.0 => shape.as_ball().map(|b| b.radius),
            _ => None,
        }
    }

    /// One convex polygon containing the whole footprint: the convex hull of its pieces, each
    /// disc replaced by the regular 16-gon around it. Planning against it is conservative
    /// (clear for the hull means clear for the footprint) and cheaper for footprints of many
    /// pieces; `None` for a point or a centred disc, which need no hull.
    pub fn convex_cover(&self) -> Option<Footprint> {
        if self.is_point() || self.centered_disc_radius().is_some() {
            return None;
        }
        Footprint::from_pieces(vec![FootprintShape::ConvexPolygon { vertices: self.convex_outline() }])
    }

    /// The footprint's convex outline, counter-clockwise in `base_link` (m): the hull of every
    /// piece, discs as the 16-gons circumscribing them, so it contains the footprint. This is
    /// the polygon of [`Footprint::convex_cover`] and of Nav2's one-polygon `footprint`
    /// parameter. Empty for a point.
    ///
    /// ```
    /// use slimepath::robot::{Footprint, FootprintShape};
    ///
    /// // A 1 × 0.5 m body with a disc of radius 0.25 m on its front edge: a hull of 4 + 16 points.
    /// let f = Footprint::from_pieces(vec![
    ///     FootprintShape::Rectangle { center: [0.0, 0.0], size: [1.0, 0.5], yaw: 0.0 },
    ///     FootprintShape::Disc { center: [0.5, 0.0], radius: 0.25 },
    /// ])
    /// .unwrap();
    /// let outline = f.convex_outline();
    /// let max_x = outline.iter().map(|v| v[0]).fold(f64::MIN, f64::max);
    /// assert!(max_x >= 0.75); // the 16-gon reaches past the disc
    /// assert!(Footprint::point().convex_outline().is_empty());
    /// ```
    pub fn convex_outline(&self) -> Vec<[Real; 2]> {
        let mut points = Vec::new();
        for piece in &self.pieces {
            match piece {
                FootprintShape::Disc { center, radius } => points.extend(circumscribed_polygon(*center, *radius, 16)),
                other => points.extend(other.outline()),
            }
        }
        convex_hull_xy(&points)
    }

    /// True for the point robot.
    pub fn is_point(&self) -> bool {
        self.pieces.is_empty()
    }

    /// The convex pieces.
    pub fn pieces(&self) -> &[FootprintShape] {
        &self.pieces
    }

    /// The pieces as parry shapes, each with its pose in `base_link`.
    pub fn parts(&self) -> &[(Pose, SharedShape)] {
        &self.parts
    }

    /// Half the shorter side of the footprint's bounding box in `base_link`, m (0 for a point):
    /// the radius of a disc that passes wherever the footprint can, heading along the gap.
    /// The lower bounds and the planner's seeds use a disc of this radius.
    pub fn half_width(&self) -> Real {
        use parry2d_f64::bounding_volume::BoundingVolume;
        self.parts
            .iter()
            .map(|(pose, shape)| shape.compute_aabb(pose))
            .reduce(|a, b| a.merged(&b))
            .map_or(0.0, |aabb| (aabb.maxs - aabb.mins).min_element() / 2.0)
    }

    /// Largest distance from `base_link` to any footprint point, m. It bounds how far a footprint
    /// point moves per radian of heading change, which the continuous certification relies on.
    pub fn circumradius(&self) -> Real {
        self.circumradius
    }
}

/// The world queries a footprint as the rigid body of its parts.
impl crate::geometry::body::Body for Footprint {
    fn parts(&self) -> &[(Pose, SharedShape)] {
        Footprint::parts(self)
    }

    fn is_point(&self) -> bool {
        Footprint::is_point(self)
    }
}

/// Where a robot's curvature limit came from.
#[derive(Debug, Clone, PartialEq)]
pub enum CurvatureSource {
    /// `<planner><max_curvature value=".."/></planner>` in the URDF.
    Explicit,
    /// Derived from Ackermann steering geometry: κ_max = tan(δ_max) / L.
    Ackermann {
        /// Wheelbase L, m.
        wheelbase: Real,
        /// Steering limit δ_max, rad.
        max_steering_angle: Real,
    },
    /// Set by the caller (e.g. a command-line override).
    Override,
    /// No limit: neither an explicit value nor steering joints were found.
    Unconstrained,
}

/// Where a robot's sharpness limit σ_max (1/m², the most |dκ/ds| may be) came from.
#[derive(Debug, Clone, PartialEq)]
pub enum SharpnessSource {
    /// `<planner><max_sharpness value=".."/></planner>` in the URDF.
    Explicit,
    /// Derived from the steering joints' rate limit and a declared driving speed:
    /// σ_max = δ̇_max / (L · v). With κ = tan(δ) / L, dδ/dt = L cos²δ · dκ/ds · v ≤ L · σ_max · v
    /// = δ̇_max, so a path within σ_max needs no faster steering than the joints allow at any
    /// speed up to v.
    SteeringRate {
        /// The steering joints' `<limit velocity>`, the smallest of them, rad/s.
        max_steering_rate: Real,
        /// Wheelbase L, the one κ_max was derived with, m.
        wheelbase: Real,
        /// `<planner><speed value=".."/></planner>`, the fastest the robot drives, m/s.
        speed: Real,
    },
    /// Set by the caller (e.g. a command-line override).
    Override,
    /// No limit: curvature may change abruptly (at a standstill, or by a controller's choice).
    Unconstrained,
}

/// What a robot may do besides driving forward along a curvature-limited curve. Both default
/// to false: such a robot plans exactly as a forward-only one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Capabilities {
    /// It may drive backwards (URDF `<planner><reverse value="true"/>`, or `--reverse`).
    pub reverse: bool,
    /// It may turn on the spot (URDF `<planner><rotate_in_place value="true"/>`, or
    /// `--rotate-in-place`): a differential drive.
    pub rotate_in_place: bool,
}

impl Capabilities {
    /// Whether the robot can do anything but drive forward.
    pub fn any(&self) -> bool {
        self.reverse || self.rotate_in_place
    }
}

/// A robot: a footprint, a curvature limit, a sharpness limit and what else it may do.
///
/// `#[non_exhaustive]`: other crates build one with [`Robot::new`] and the `with_*` methods
/// (or load it, [`crate::io::urdf::load_robot`]), so a new property does not break them.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Robot {
    /// The URDF robot name.
    pub name: String,
    /// Footprint in `base_link`.
    pub footprint: Footprint,
    /// Curvature limit, 1/m; `None` when unconstrained.
    pub max_curvature: Option<Real>,
    /// Where `max_curvature` came from.
    pub curvature_source: CurvatureSource,
    /// Sharpness limit σ_max, 1/m²: the most the curvature may change per metre driven,
    /// |dκ/ds| ≤ σ_max. `None` when unconstrained; a robot without one plans as if curvature
    /// could jump (arcs joined to lines).
    pub max_sharpness: Option<Real>,
    /// Where `max_sharpness` came from.
    pub sharpness_source: SharpnessSource,
    /// Reversing and turning on the spot.
    pub capabilities: Capabilities,
}

impl Robot {
    /// A robot with `footprint` and nothing else: no curvature or sharpness limit, forward
    /// only. Add limits with [`Robot::with_max_curvature`], [`Robot::with_max_sharpness`] (or
    /// [`Robot::with_curvature`] and [`Robot::with_sharpness`] to name their source) and
    /// capabilities with [`Robot::with_capabilities`].
    pub fn new(name: impl Into<String>, footprint: Footprint) -> Self {
        Robot {
            name: name.into(),
            footprint,
            max_curvature: None,
            curvature_source: CurvatureSource::Unconstrained,
            max_sharpness: None,
            sharpness_source: SharpnessSource::Unconstrained,
            capabilities: Capabilities::default(),
        }
    }

    /// `self` with the curvature limit `kappa` (1/m), given explicitly.
    #[must_use]
    pub fn with_max_curvature(self, kappa: Real) -> Self {
        self.with_curvature(Some(kappa), CurvatureSource::Explicit)
    }

    /// `self` with the curvature limit `max` (1/m, `None` for none) and where it came from.
    #[must_use]
    pub fn with_curvature(mut self, max: Option<Real>, source: CurvatureSource) -> Self {
        self.max_curvature = max;
        self.curvature_source = source;
        self
    }

    /// `self` with the sharpness limit `sigma` (|dκ/ds| ≤ σ, 1/m²), given explicitly.
    #[must_use]
    pub fn with_max_sharpness(self, sigma: Real) -> Self {
        self.with_sharpness(Some(sigma), SharpnessSource::Explicit)
    }

    /// `self` with the sharpness limit `max` (1/m², `None` for none) and where it came from.
    #[must_use]
    pub fn with_sharpness(mut self, max: Option<Real>, source: SharpnessSource) -> Self {
        self.max_sharpness = max;
        self.sharpness_source = source;
        self
    }

    with_setters! {
        with_name => name: String,
        with_footprint => footprint: Footprint,
        with_capabilities => capabilities: Capabilities,
    }

    /// The paper's robot: a point with κ ≤ 1 /m and no sharpness limit.
    pub fn paper_point() -> Self {
        Robot {
            name: "point".into(),
            footprint: Footprint::point(),
            max_curvature: Some(1.0),
            curvature_source: CurvatureSource::Explicit,
            max_sharpness: None,
            sharpness_source: SharpnessSource::Unconstrained,
            capabilities: Capabilities::default(),
        }
    }

    /// Minimum turning radius, m (`None` when unconstrained).
    pub fn min_turning_radius(&self) -> Option<Real> {
        self.max_curvature.map(|k| 1.0 / k)
    }
}

/// A convex polygon's edges moved out by `d` (m): each vertex goes along the bisector of its two
/// outward edge normals to where both offset edges meet. The result contains the polygon's
/// Minkowski sum with a disc of radius `d` (the mitred corners stick out further than the
/// rounded ones of the exact sum), so padding is never too thin. Either winding works: the
/// normals' side follows the sign of the area.
fn mitred_offset(vertices: &[[Real; 2]], d: Real) -> Vec<[Real; 2]> {
    let n = vertices.len();
    // Outward normal of the edge a → b: to the right for counter-clockwise order.
    let sign = if signed_area(vertices) >= 0.0 { 1.0 } else { -1.0 };
    let normal = |a: [Real; 2], b: [Real; 2]| {
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let l = ex.hypot(ey).max(Real::MIN_POSITIVE);
        [sign * ey / l, -sign * ex / l]
    };
    (0..n)
        .map(|i| {
            let (prev, v, next) = (vertices[(i + n - 1) % n], vertices[i], vertices[(i + 1) % n]);
            let (n1, n2) = (normal(prev, v), normal(v, next));
            let dot = n1[0] * n2[0] + n1[1] * n2[1];
            // v + d (n1 + n2) / (1 + n1·n2) lies at distance d from both edge lines; a duplicate
            // or collinear vertex (n1 = n2) just moves by d.
            let k = d / (1.0 + dot).max(1e-9);
            [v[0] + k * (n1[0] + n2[0]), v[1] + k * (n1[1] + n2[1])]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry2d_f64::shape::ConvexPolygon;

    /// A caster disc inside the chassis box stays a piece (for drawing) but is no collision part.
    #[test]
    fn a_caster_inside_the_chassis_is_dropped_from_the_collision_parts_only() {
        let chassis = FootprintShape::Rectangle { center: [0.0, 0.0], size: [0.6, 0.4], yaw: 0.0 };
        let inside = FootprintShape::Disc { center: [0.2, 0.0], radius: 0.05 };
        let poking_out = FootprintShape::Disc { center: [0.28, 0.0], radius: 0.05 };
        let f = Footprint::from_pieces(vec![chassis.clone(), inside]).unwrap();
        assert_eq!((f.pieces().len(), f.parts().len()), (2, 1));
        let f = Footprint::from_pieces(vec![chassis.clone(), poking_out]).unwrap();
        assert_eq!(f.parts().len(), 2);
        // Two identical pieces keep exactly one.
        let f = Footprint::from_pieces(vec![chassis.clone(), chassis]).unwrap();
        assert_eq!(f.parts().len(), 1);
    }

    /// A polygon footprint keeps a vertex that parry's own hull would drop as nearly straight.
    #[test]
    fn a_polygon_footprint_keeps_its_nearly_straight_vertices() {
        // The front edge bulges 15 µm at its middle (a turn of 1.2e-4 rad): parry's hull dropped
        // the tip, so points inside the real footprint were outside its collision part.
        let vertices = vec![[-0.3, -0.25], [0.3, -0.25], [0.3 + 1.5e-5, 0.0], [0.3, 0.25], [-0.3, 0.25]];
        let parry_hull =
            ConvexPolygon::from_convex_hull(&vertices.iter().map(|v| Vector::new(v[0], v[1])).collect::<Vec<_>>())
                .unwrap();
        assert!(parry_hull.points().len() < 5, "parry now keeps the bulge: {:?}", parry_hull.points());
        let f = Footprint::from_pieces(vec![FootprintShape::ConvexPolygon { vertices }]).unwrap();
        let (pose, shape) = &f.parts()[0];
        assert_eq!(shape.as_convex_polygon().unwrap().points().len(), 5);
        assert!(shape.contains_point(pose, Vector::new(0.3 + 1e-5, 0.0)), "a point inside the bulge is outside");
        assert!(!shape.contains_point(pose, Vector::new(0.3 + 2e-5, 0.0)), "the part reaches beyond the bulge");
        // Padding offsets the exact hull too: the padded part reaches 1 cm beyond the bulge.
        let g = f.padded(0.01).unwrap();
        let (gp, gs) = &g.parts()[0];
        assert!(gs.contains_point(gp, Vector::new(0.3 + 1.5e-5 + 0.01 - 1e-6, 0.0)));
    }

    /// A point within the padding of any piece's boundary lies inside the padded footprint,
    /// for discs, rectangles and polygons of either winding.
    #[test]
    fn padding_keeps_every_point_within_the_padding_inside() {
        // Points at distance < d from the original footprint must lie in the padded one, and
        // the padded one must not reach further than the mitre allows.
        let triangle = FootprintShape::ConvexPolygon { vertices: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]] };
        let clockwise = FootprintShape::ConvexPolygon { vertices: vec![[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]] };
        let rect = FootprintShape::Rectangle { center: [0.3, 0.0], size: [0.6, 0.4], yaw: 0.4 };
        let disc = FootprintShape::Disc { center: [0.1, 0.2], radius: 0.3 };
        let d = 0.1;
        for piece in [triangle, clockwise, rect, disc] {
            let f = Footprint::from_pieces(vec![piece.clone()]).unwrap();
            let g = f.padded(d).unwrap();
            let (op, os) = &f.parts()[0];
            let (gp, gs) = &g.parts()[0];
            for i in 0..60 {
                for j in 0..60 {
                    let p = Vector::new(-0.6 + i as Real * 0.04, -0.6 + j as Real * 0.04);
                    let dist = os.distance_to_point(op, p, true);
                    if dist < d - 1e-9 {
                        assert!(gs.contains_point(gp, p), "{piece:?}: {p:?} at {dist} not in the padded piece");
                    }
                    if gs.contains_point(gp, p) {
                        // A mitred corner of a 45° vertex reaches d / sin(22.5°) ≈ 2.61 d.
                        assert!(dist <= 2.62 * d, "{piece:?}: {p:?} at {dist} is inside the padded piece");
                    }
                }
            }
        }
        assert_eq!(Footprint::point().padded(0.2).unwrap().centered_disc_radius(), Some(0.2));
        assert!(Footprint::point().padded(-0.1).is_none() && Footprint::point().padded(Real::NAN).is_none());
    }

    /// The convex cover contains every piece of a concave footprint, discs included.
    #[test]
    fn the_convex_cover_contains_every_piece() {
        // A chassis, a disc sticking out at the back and a wheel sticking out at the side.
        let fp = Footprint::from_pieces(vec![
            FootprintShape::Rectangle { center: [0.5, 0.0], size: [1.2, 0.6], yaw: 0.0 },
            FootprintShape::Disc { center: [-0.1, 0.0], radius: 0.2 },
            FootprintShape::Rectangle { center: [0.9, 0.3], size: [0.3, 0.1], yaw: 0.3 },
        ])
        .unwrap();
        let cover = fp.convex_cover().unwrap();
        assert_eq!(cover.parts().len(), 1);
        let (pose, shape) = &cover.parts()[0];
        // Points on every piece's boundary (the disc's densely) lie in the cover.
        let mut points: Vec<Vector> = Vec::new();
        for piece in fp.pieces() {
            match piece {
                FootprintShape::Disc { center, radius } => points.extend((0..720).map(|i| {
                    let a = i as Real * std::f64::consts::TAU / 720.0;
                    Vector::new(center[0] + radius * a.cos(), center[1] + radius * a.sin())
                })),
                other => points.extend(other.outline().iter().map(|v| Vector::new(v[0], v[1]))),
            }
        }
        for p in points {
            assert!(shape.distance_to_point(pose, p, true) <= 1e-12, "{p:?} outside the cover");
        }
        assert!(Footprint::point().convex_cover().is_none());
        assert!(Footprint::disc(0.3).unwrap().convex_cover().is_none());
    }
}
