//! Plan output: the JSON report, the other path formats, SVG pictures, and safe file writing.
//!
//! The layer above the planners: it reads a [`crate::planner::Plan`] or a
//! [`crate::maneuver::ManeuverPlan`] and their certificates and writes them; nothing below it
//! imports it. The inputs are [`crate::io`], below the task.
//!
//! | module | what it writes |
//! |---|---|
//! | `report` | [`PlanReport`], the `plan --out FILE.json` contract, with its [`Metrics`], and the words ([`failure_kind`]) and sentences ([`failure_message`]) that say why a path is not feasible |
//! | `formats` | [`samples_csv`], [`nav_path_yaml`] (ROS `nav_msgs/Path`), [`geojson`] |
//! | `svg` | [`plan_svg`], [`paths_svg`] (several paths on one map), [`history_svg`] |
//! | `profile` | [`profile_svg`]: κ, dκ/ds and clearance along the path (for every kind of plan) |
//! | `files` | [`write_atomic`], and the checks made before planning: [`check_writable`], [`check_distinct`] |
//! | [`maneuver`] | a plan that reverses or turns on the spot → the same formats, with directions and segments, and reading such a file back for `check` |
//!
//! Everything is written atomically ([`write_atomic`]): to a temporary file in the target's
//! directory, then renamed over it, so a failed or interrupted run never leaves a half-written
//! file.
//!
//! Reading a path back for `check` is input, not output: it lives in [`crate::io::path_input`]
//! and is re-exported here under its old names.
//!
//! ```
//! use slimepath::io::{map::load_map, urdf::load_robot};
//! use slimepath::output::{nav_path_yaml, samples_csv, PlanReport};
//! use slimepath::planner::{plan, PlannerConfig};
//! use std::path::Path;
//!
//! let root = Path::new(env!("CARGO_MANIFEST_DIR"));
//! let (map_file, robot_file) = (root.join("maps/paper-scenario-1.ron"), root.join("robots/point.urdf"));
//! let p = plan(&load_map(&map_file)?, &load_robot(&robot_file)?, &PlannerConfig::default().with_seed(3))?;
//! let report = PlanReport::new(&p, &map_file, &robot_file);
//! let csv = samples_csv(&report.samples);
//! assert!(csv.starts_with("s,x,y,theta,kappa,dkappa\n0,-10,10,"));
//! assert_eq!(csv.lines().count(), report.samples.len() + 1);
//! let yaml = nav_path_yaml(&report, "map");
//! assert!(yaml.contains("header:\n  frame_id: map\nposes:\n"));
//! # Ok::<(), slimepath::Error>(())
//! ```

mod files;
pub(crate) mod formats;
pub mod maneuver;
pub(super) mod profile;
pub(crate) mod report;
pub(super) mod svg;

pub use crate::io::path_input::{agree, read_path, waypoints, PathFile, PathInput, StoredEndpoints, MAX_PATH_BYTES};
pub use files::{check_distinct, check_writable, same_file, write_atomic};
pub use formats::{geojson, nav_path_yaml, samples_csv};
pub use profile::profile_svg;
// The words and sentences on a certificate are the certifier's; re-exported for the writers' callers.
pub use crate::certify::{failure_kind, failure_message};
pub use report::{output_samples, Metrics, PlanReport, PlanSample};
pub use svg::{history_svg, paths_svg, plan_svg, sample_clearances, LabelledPath, FONT_FAMILY};

use crate::geometry::Real;

/// Largest spacing of output samples, m (the output contract), on paths up to
/// [`MAX_SAMPLES`] × 5 cm = 10 km long.
pub const SAMPLE_SPACING: Real = 0.05;

/// Most output samples of one path: longer paths are sampled every length / `MAX_SAMPLES`
/// instead of every 5 cm, so a 2,000 km path still writes a JSON of about 30 MB, not 8 GB.
pub const MAX_SAMPLES: usize = 200_000;
