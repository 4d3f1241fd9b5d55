//! # slimepath
//!
//! Smooth, collision-free, curvature-limited paths for mobile robots with real footprints,
//! planned with the adaptive Lévy-flight/rotation slime-mould algorithm (LRSMA) over cubic
//! Hermite curves (Chen et al., *World Electr. Veh. J.* 2024, 15(7), 296), and certified on the
//! continuous curve.
#![warn(missing_docs)]

pub mod bound;
pub mod certify;
pub mod cost;
pub mod error;
pub mod geometry;
pub mod io;
pub mod optimizer;
pub mod planner;
pub mod reproduce;
pub mod robot;
pub mod world;

pub use error::{Error, Result};
