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
//! let plan = plan(&map, &robot, &PlannerConfig::default().with_seed(1))?;
//! assert!(plan.feasible()); // certified on the continuous curve
//! // The exact shortest collision-free path is 29.70 m; the curvature limit costs a little.
//! assert!(plan.certificate.length > 29.69 && plan.certificate.length < 30.2);
//! assert!(plan.certificate.max_curvature <= 1.0);
//! # Ok::<(), slimepath::Error>(())
//! ```
//!
//! # Where to start: the data flow
//!
//! A plan is made in one direction, from files to a certified curve; each arrow is a function
//! you can call on its own.
//!
//! ```text
//!  map file (RON, or ROS via import-ros)          robot file (URDF)
//!        │ io::map::load_map                            │ io::urdf::load_robot
//!        ▼                                              ▼
//!  task::Map ── world::World ─────────────┐      robot::Robot
//!  (start, goal,  (obstacles as convex     │      (footprint, κ limit)
//!   headings)      parry parts, BVH)       │            │
//!        │                                 ▼            ▼
//!        │           search::hybrid_astar / bound::seed_path ──▶ seed route
//!        ▼                                              │
//!  cost::Objective: f1 length + f2 collision + f3 curvature of Hermite nodes
//!        │ (an optimizer::Problem)                      │ seeds the population
//!        ▼                                              ▼
//!  optimizer::Driver runs SMA / LRSMA / adaptive LRSMA for T iterations
//!        │
//!        ▼
//!  candidates: each run's best nodes ──▶ certify::certify (continuous verdicts)
//!        │
//!        ▼
//!  planner::Plan: the curve, its Certificate, the runs, the convergence history
//!        │ output
//!        ▼
//!  JSON report, CSV, nav_msgs/Path, GeoJSON, SVG
//! ```
//!
//! - **Input**: [`io::map::load_map`] and [`io::urdf::load_robot`] read and validate files into
//!   a [`task::Map`] (a [`world::World`] plus the task on it) and a [`robot::Robot`]. Every
//!   problem with a file is an [`Error`] naming the file, the line and the field.
//! - **Objective**: [`cost::Objective`] scores a vector of Hermite nodes between start and goal
//!   the way the paper does (length, collision penalty, curvature penalty); the optimizers see
//!   it only as an [`optimizer::Problem`].
//! - **Search**: the optimizers start from a population seeded along a route: the Hybrid-A*
//!   search over position and heading ([`search`]) for car-like robots, the exact shortest
//!   path around discs ([`bound`]) otherwise.
//! - **Optimisation**: [`optimizer::Driver`] owns the iteration count and the budget and runs
//!   one of the slime-mould algorithms ([`optimizer`]), which know nothing about paths.
//! - **Certification**: every candidate curve is certified on the continuous curve
//!   ([`certify::certify`]): a typed [`certify::Verdict`] for collision, bounds and curvature.
//!   Only a curve with three proofs is feasible.
//! - **Result**: [`planner::plan`] returns a [`planner::Plan`]; [`output`] writes it.
//! - **Reversing and turning on the spot**: for a robot whose [`robot::Capabilities`] allow
//!   them, [`maneuver::plan_for`] searches with reverse and rotation primitives, cuts the route
//!   at its cusps and plans and certifies each run with the planner above (a reverse run in its
//!   travel frame); [`output::maneuver`] writes the segments and `check` reads them back.
//!
//! Paths from elsewhere enter at certification: [`certify::check_path`] certifies a node list
//! or a list of waypoints against a task (what `slimepath check` runs). Many seeds at once:
//! [`batch::plan_seeds`] and its [`batch::BatchStats`]. The paper's experiments:
//! [`reproduce`]. The method itself is described in `docs/paper-spec.md`.
//!
//! # Modules
//!
//! In layers, each importing only from the ones above it in this list (the whole map, with
//! where each kind of change goes, is `docs/architecture.md`):
//!
//! - the model: [`geometry`] (curves, polynomial bounds, rigid bodies), [`world`] (parry2d
//!   obstacles and BVH), [`robot`] (footprints), [`task`] (the validated map and endpoints,
//!   and the map checks every format runs), [`error`] (the one error type);
//! - input: [`io`] (maps, URDF, ROS maps, path files; readers only);
//! - planning: [`cost`] (the objective), [`certify`] (continuous certification and typed
//!   verdicts), [`optimizer`] (SMA, LRSMA, adaptive LRSMA; path-agnostic), [`search`]
//!   (Hybrid-A* over position and heading), [`bound`] (exact lower bounds), [`planner`] (the
//!   procedures and [`planner::Plan`]), [`maneuver`] (plans with cusps and turns on the spot,
//!   and the re-certification of their reports), [`batch`] (statistics over seeds);
//! - output: [`output`] (JSON, CSV, `nav_msgs/Path`, GeoJSON, SVG; atomic writes);
//! - experiments: [`suite`] (benchmark manifests), [`reproduce`] (the paper's tables).
#![warn(missing_docs)]

/// `with_FIELD(value)` methods that return `self` with one field set: the builder of the public
/// `#[non_exhaustive]` settings structs, which other crates cannot write as struct literals
/// (so that a new field is not a breaking change). Use as
/// `PlannerConfig::default().with_seed(1).with_parallel(true)`.
macro_rules! with_setters {
    ($($setter:ident => $field:ident: $ty:ty),* $(,)?) => {
        $(
            #[doc = concat!("`self` with [`", stringify!($field), "`](Self::", stringify!($field), ") set to `value`.")]
            #[must_use]
            pub fn $setter(mut self, value: $ty) -> Self {
                self.$field = value;
                self
            }
        )*
    };
}

pub mod batch;
pub mod bound;
pub mod certify;
pub mod cost;
pub mod decisions;
pub mod error;
pub mod geometry;
pub mod io;
pub mod maneuver;
pub mod optimizer;
pub mod output;
pub mod planner;
pub mod reproduce;
pub mod robot;
pub mod search;
pub mod suite;
pub mod task;
pub mod world;

pub use error::{Error, Result};
