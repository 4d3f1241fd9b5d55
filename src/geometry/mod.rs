//! Geometry: scalar and pose aliases (one place to switch precision) and the path curves.
//!
//! | module | what |
//! |---|---|
//! | [`curve`] | [`curve::PathCurve`]: the piecewise cubic a plan is, its sampling by t and by arc length |
//! | [`decompose`] | a simple polygon's exact convex pieces in O(n log n), and their exact certificate |
//! | [`poly`] | polynomial range bounds (Bernstein), which make certification a proof |
//! | [`polygon`] | exact polygon helpers: hulls, areas, rectangle corners, regular polygons |
//!
//! Everything is in the map frame, in metres and radians, with headings counter-clockwise from
//! the x axis. The vector type is parry's (glam's `DVec2` in parry 0.31), so shapes and curves
//! share one point type without conversions.

pub mod body;
pub mod curve;
pub mod decompose;
pub mod poly;
pub mod polygon;

pub use parry2d_f64::math::{Pose, Real, Vector};

/// A 2-D point, m. The same type as parry's vector.
pub type Point = Vector;
