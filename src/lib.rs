//! # slimepath
//!
//! Smooth, collision-free, curvature-limited paths for mobile robots with real footprints,
//! planned with the adaptive Lévy-flight/rotation slime-mould algorithm (LRSMA) over cubic
//! Hermite curves (Chen et al., *World Electr. Veh. J.* 2024, 15(7), 296), and certified on the
//! continuous curve.
//!
//! ```
//! use slimepath::io::{map::load_map, urdf::load_robot};
//! use slimepath::planner::{plan, PlannerConfig};
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let map = load_map(&root.join("maps/paper-scenario-2.ron"))?;
//! let robot = load_robot(&root.join("robots/point.urdf"))?; // a point, κ ≤ 1 /m
//! let plan = plan(&map, &robot, &PlannerConfig { seed: 1, ..Default::default() })?;
//! assert!(plan.feasible()); // certified on the continuous curve
//! // The exact shortest collision-free path is 29.70 m; the curvature limit costs a little.
//! assert!(plan.certificate.length > 29.69 && plan.certificate.length < 30.2);
//! assert!(plan.certificate.max_curvature <= 1.0);
//! # Ok::<(), slimepath::Error>(())
//! ```
//!
//! Modules: [`geometry`] (curves, polynomial bounds), [`world`] (parry2d obstacles and BVH),
//! [`robot`] (footprints), [`io`] (maps, URDF, output), [`cost`] (the objective), [`certify`]
//! (continuous certification), [`optimizer`] (SMA, LRSMA, adaptive LRSMA; path-agnostic),
//! [`planner`] (the procedures and [`planner::Plan`]), [`bound`] (exact lower bounds),
//! [`reproduce`] (the paper's tables), [`search`] (Hybrid-A* over position and heading).
#![warn(missing_docs)]

pub mod batch;
pub mod bound;
pub mod certify;
pub mod cost;
pub mod error;
pub mod geometry;
pub mod io;
pub mod maneuver;
pub mod optimizer;
pub mod planner;
pub mod reproduce;
pub mod robot;
pub mod search;
pub mod suite;
pub mod task;
pub mod world;

pub use error::{Error, Result};
