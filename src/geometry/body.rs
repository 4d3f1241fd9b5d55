//! Rigid bodies as the world's queries see them: convex parry shapes at poses in the body's own
//! frame.
//!
//! The world answers "how far is this body from the nearest obstacle at this pose?" without
//! knowing what the body is: a robot's footprint, a disc the lower bounds use, a probe in a
//! test. [`Body`] is that contract. A body with no parts is a *point*, which the world answers
//! with exact point queries (faster, and exact where GJK is not).
//!
//! ```
//! use parry2d_f64::shape::{Cuboid, SharedShape};
//! use slimepath::geometry::body::Body;
//! use slimepath::geometry::{Pose, Vector};
//!
//! // A 1 m x 0.5 m box centred 0.2 m ahead of the body's origin.
//! let boxed = [(Pose::new(Vector::new(0.2, 0.0), 0.0), SharedShape::new(Cuboid::new(Vector::new(0.5, 0.25))))];
//! assert!(!boxed[..].is_point());
//! let point: &[(Pose, SharedShape)] = &[];
//! assert!(point.is_point());
//! ```

use super::Pose;
use parry2d_f64::shape::SharedShape;

/// A rigid body made of convex parts, each a parry shape at its pose in the body frame.
///
/// Implemented for slices of parts and for [`crate::robot::Footprint`]; the world's queries
/// take any `&impl Body`.
pub trait Body {
    /// The convex parts, each with its pose in the body frame. Empty for a point.
    fn parts(&self) -> &[(Pose, SharedShape)];

    /// True for a point body (no parts).
    fn is_point(&self) -> bool {
        self.parts().is_empty()
    }
}

impl Body for [(Pose, SharedShape)] {
    fn parts(&self) -> &[(Pose, SharedShape)] {
        self
    }
}

/// A reference to a body is the body, so `&parts` and `&&parts` both query.
impl<T: Body + ?Sized> Body for &T {
    fn parts(&self) -> &[(Pose, SharedShape)] {
        T::parts(self)
    }

    fn is_point(&self) -> bool {
        T::is_point(self)
    }
}
