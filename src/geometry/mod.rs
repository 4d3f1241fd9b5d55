//! Geometry: scalar and pose aliases (one place to switch precision) and the path curves.

pub mod body;
pub mod curve;
pub mod poly;
pub mod polygon;

pub use parry2d_f64::math::{Pose, Real, Vector};

/// A 2-D point, m. The same type as parry's vector.
pub type Point = Vector;
