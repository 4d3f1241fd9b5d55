//! The crate's one error type.
//!
//! Every variant carries enough context to act on without a debugger: the file, the line and
//! column where the parser gives them, and the field, obstacle, link or joint that is wrong.
//! "The optimizer found no feasible path" is *not* an error: it is a [`crate::planner::Plan`] whose
//! `feasible` flag is false.

use std::path::PathBuf;

/// Which end of the path an [`Error::Endpoint`] is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    /// The start pose.
    Start,
    /// The goal pose.
    Goal,
}

impl std::fmt::Display for Endpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::Goal => "goal",
        })
    }
}

/// A line and column (both 1-based) in an input file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Location {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

fn at(location: &Option<Location>) -> String {
    location.map(|l| format!(":{l}")).unwrap_or_default()
}

/// Everything that can go wrong in slimepath.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// An input file is not well-formed (RON, XML, CSV or JSON syntax).
    #[error("{}{}: {message}", path.display(), at(location))]
    Syntax {
        /// The file.
        path: PathBuf,
        /// Where the parser stopped, when it says.
        location: Option<Location>,
        /// What the parser said.
        message: String,
    },
    /// An input file parses but its content is invalid (a bad number, a degenerate polygon, …).
    #[error("{}{}: {item}: {message}", path.display(), at(location))]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Where, when known.
        location: Option<Location>,
        /// The field, obstacle, link or joint concerned, e.g. `obstacle 3 (Polygon)`.
        item: String,
        /// What is wrong.
        message: String,
    },
    /// URDF geometry that slimepath cannot turn into a footprint.
    #[error("{}: link '{link}': unsupported geometry: {kind}", path.display())]
    UnsupportedGeometry {
        /// The URDF file.
        path: PathBuf,
        /// The link that has it.
        link: String,
        /// What it is and why it is unsupported.
        kind: String,
    },
    /// The start or goal pose is in collision or outside the map's bounds.
    #[error("{which} pose ({x:.3}, {y:.3}): {message}")]
    Endpoint {
        /// Start or goal.
        which: Endpoint,
        /// Position, m.
        x: f64,
        /// Position, m.
        y: f64,
        /// What is wrong, by how much and against which obstacle.
        message: String,
    },
    /// A configuration value is out of its range.
    #[error("invalid configuration: {field}: {reason}")]
    InvalidConfig {
        /// The field or flag.
        field: String,
        /// Why.
        reason: String,
    },
    /// An optimizer was asked to run an iteration past its budget. Its schedules (SMA's
    /// `atanh(1 − t/T)`) are defined only for t ≤ T, so this is refused rather than guessed at;
    /// [`crate::optimizer::Driver`] never asks.
    #[error("optimizer iteration {iteration} is past the budget of {max_iterations} iterations")]
    PastBudget {
        /// The 1-based iteration that was asked for.
        iteration: usize,
        /// The budget T.
        max_iterations: usize,
    },
    /// The task is refused before planning: no path could be certified within a work budget
    /// (the CLI's exit 5, "no feasible path within the budget"). `reason` says which budget,
    /// what the task needs of it, and what to change.
    #[error("no feasible path within the budget: {reason}")]
    OverBudget {
        /// Which budget, the work the task needs at least, and the cap.
        reason: String,
    },
    /// An output file could not be written.
    #[error("{}: cannot write: {message}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}

/// `Result` with [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// Shorthand for [`Error::Invalid`] without a location.
    pub fn invalid(path: impl Into<PathBuf>, item: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Invalid { path: path.into(), location: None, item: item.into(), message: message.into() }
    }

    /// Shorthand for [`Error::InvalidConfig`].
    pub fn config(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidConfig { field: field.into(), reason: reason.into() }
    }
}
