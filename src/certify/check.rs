//! Checking a path from elsewhere: which curve to certify, between which endpoints.
//!
//! A path handed over by a file or another planner is not yet a curve. [`check_path`] decides
//! what it means, then certifies that:
//!
//! 1. **Endpoints.** A plan file may record the start, goal and headings its curve was built
//!    from. They must agree with the task's to [`CertifyConfig::recorded_end_tolerance`]
//!    (a file planned for other endpoints is refused, not certified as something else); the
//!    recorded ones are then used, so the curve is rebuilt bit for bit.
//! 2. **Hermite nodes** are rebuilt into the curve through start, nodes and goal, with the
//!    file's knot spacing and slope rule, and certified with [`certify`].
//! 3. **Samples** (waypoints) must start and end within [`CertifyConfig::sample_end_tolerance`]
//!    of the start and goal; their ends are moved onto them and exact repeats dropped. They are
//!    then certified with [`certify_samples`]: the polyline, and for a curvature-limited robot
//!    with corners, the C2 spline through the waypoints as well.
//!
//! Inputs that are not a path for this task are errors ([`Error::Invalid`], naming the file and
//! the field); everything else is a [`Certificate`] with its verdicts.

use super::polyline::{certify_samples, Certified, PolylineCertificate};
use super::{certify, Certificate, CertifyConfig};
use crate::geometry::curve::{Interpolation, Knots, PathCurve};
use crate::geometry::{Point, Real};
use crate::robot::Robot;
use crate::task::Endpoints;
use crate::world::World;
use crate::{Error, Result};
use std::f64::consts::{PI, TAU};
use std::path::PathBuf;

/// The geometry of a path to check.
#[derive(Debug, Clone, PartialEq)]
pub enum PathShape {
    /// Hermite nodes between start and goal (both excluded), as slimepath's plan JSON stores
    /// them, with the curve's knot spacing and slope rule when known (else uniform knots and
    /// PCHIP, the planner's defaults).
    Nodes {
        /// The nodes, m.
        nodes: Vec<Point>,
        /// Knot spacing of the curve.
        knots: Option<Knots>,
        /// Slope rule of the curve.
        interpolation: Option<Interpolation>,
    },
    /// Waypoints from start to goal (a CSV, a nav_msgs/Path, a GeoJSON LineString, the
    /// `samples` of a plan JSON): the polyline through them.
    Samples(Vec<Point>),
}

/// A path to check: its geometry, where it came from, and the endpoints it says it connects.
#[derive(Debug, Clone, PartialEq)]
pub struct PathToCheck {
    /// Where the path came from (a file name), for error messages.
    pub source: PathBuf,
    /// The path.
    pub shape: PathShape,
    /// The endpoints the path says it was built for (a plan file records them), if it says.
    pub recorded: Option<Endpoints>,
}

/// The endpoints a path is checked against, and how messages name them.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskEnds {
    /// Start, goal and fixed headings the path must connect.
    pub endpoints: Endpoints,
    /// Where the start came from, for messages: `the map's start`, `--start`.
    pub start_from: String,
    /// Where the goal came from, for messages.
    pub goal_from: String,
    /// The advice that ends a message about recorded endpoints that disagree.
    pub hint: String,
}

impl TaskEnds {
    /// `endpoints`, named "the task's start" and "the task's goal" in messages.
    pub fn new(endpoints: Endpoints) -> Self {
        TaskEnds {
            endpoints,
            start_from: "the task's start".into(),
            goal_from: "the task's goal".into(),
            hint: "check the path against the endpoints it was planned for".into(),
        }
    }
}

/// What [`check_path`] certified, and the verdicts.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckedPath {
    /// What was certified: the Hermite curve, the polyline, or the spline through samples.
    pub certified: Certified,
    /// The verdicts on it (for the spline, collision and bounds hold for the polyline too).
    pub certificate: Certificate,
    /// The endpoints the path was certified between: the recorded ones when the path has
    /// them (they agree with the task's), else the task's.
    pub endpoints: Endpoints,
    /// For samples: the verdict on the polyline through them.
    pub polyline: Option<PolylineCertificate>,
    /// For the spline through samples: the proven bound on its distance from the polyline, m.
    pub deviation_bound: Option<Real>,
}

/// Certifies a path from a file or another planner against `task`, as the module docs
/// describe: the endpoints are reconciled, then the Hermite curve or the waypoints are
/// certified with `config` (usually [`CertifyConfig::reporting`]).
///
/// # Errors
/// [`Error::Invalid`] naming `path.source` and the field: recorded endpoints that disagree with
/// the task's, waypoints that do not start and end at the task's endpoints, fewer than two
/// distinct waypoints, non-finite coordinates.
///
/// ```
/// use slimepath::certify::{check_path, Certified, CertifyConfig, PathShape, PathToCheck, TaskEnds};
/// use slimepath::geometry::{Point, Vector};
/// use slimepath::robot::Robot;
/// use slimepath::task::Endpoints;
/// use slimepath::world::{Bounds, ObstacleShape, World};
///
/// let bounds = Bounds { min: Vector::new(-10.0, -10.0), max: Vector::new(10.0, 10.0) };
/// let world = World::new(bounds, vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]).unwrap();
/// let ends = Endpoints { start: Point::new(-8.0, 0.0), goal: Point::new(8.0, 0.0), headings: Default::default() };
/// let robot = Robot::paper_point(); // |κ| ≤ 1 /m
/// let config = CertifyConfig::default().reporting();
/// // Waypoints from another planner, rounded to the millimetre, around the circle.
/// let waypoints = [(-8.0004, 0.0), (-4.0, -1.5), (0.0, -2.0), (4.0, -1.5), (8.0, 0.0003)];
/// let path = PathToCheck {
///     source: "waypoints.csv".into(),
///     shape: PathShape::Samples(waypoints.iter().map(|&(x, y)| Point::new(x, y)).collect()),
///     recorded: None,
/// };
/// let checked = check_path(&path, &TaskEnds::new(ends), &world, &robot, &config)?;
/// // The polyline has corners, which a car cannot drive: the spline through it is certified.
/// assert_eq!(checked.certified, Certified::SplineThroughSamples);
/// assert!(checked.certificate.feasible());
/// assert!(checked.polyline.unwrap().certificate.collision_free());
///
/// // Waypoints that end a metre short of the goal are not a path for this task.
/// let short = PathToCheck { shape: PathShape::Samples(vec![ends.start, Point::new(7.0, 0.0)]), ..path };
/// let e = check_path(&short, &TaskEnds::new(ends), &world, &robot, &config).unwrap_err();
/// assert!(e.to_string().contains("1.000 m from the task's goal"), "{e}");
/// # Ok::<(), slimepath::Error>(())
/// ```
pub fn check_path(
    path: &PathToCheck,
    task: &TaskEnds,
    world: &World,
    robot: &Robot,
    config: &CertifyConfig,
) -> Result<CheckedPath> {
    let endpoints = match &path.recorded {
        Some(recorded) => agree(path, recorded, task, config.recorded_end_tolerance)?,
        None => task.endpoints,
    };
    match &path.shape {
        PathShape::Nodes { nodes, knots, interpolation } => {
            finite(path, nodes)?;
            let mut pts = Vec::with_capacity(nodes.len() + 2);
            pts.push(endpoints.start);
            pts.extend(nodes.iter().copied());
            pts.push(endpoints.goal);
            let (knots, interpolation) = (knots.unwrap_or_default(), interpolation.unwrap_or_default());
            let curve = PathCurve::new(&pts, knots, interpolation, endpoints.headings)
                .map_err(|e| Error::invalid(&path.source, "nodes", e.to_string()))?;
            let certificate = certify(&curve, world, robot, config);
            Ok(CheckedPath {
                certified: Certified::HermiteNodes,
                certificate,
                endpoints,
                polyline: None,
                deviation_bound: None,
            })
        }
        PathShape::Samples(samples) => {
            let pts = waypoints(path, samples, &endpoints, task, config.sample_end_tolerance)?;
            let s = certify_samples(&pts, endpoints.headings, world, robot, config);
            Ok(CheckedPath {
                certified: s.certified,
                certificate: s.certificate,
                endpoints,
                polyline: Some(s.polyline),
                deviation_bound: s.deviation_bound,
            })
        }
    }
}

/// An error unless every point is finite.
fn finite(path: &PathToCheck, points: &[Point]) -> Result<()> {
    match points.iter().position(|p| !(p.x.is_finite() && p.y.is_finite())) {
        Some(i) => Err(Error::invalid(&path.source, format!("point {i}"), "coordinate is NaN or infinite")),
        None => Ok(()),
    }
}

/// The endpoints to rebuild a path from: the `recorded` ones, after checking that they agree
/// with the task's to `tol` (m for positions, rad for fixed headings). A heading the path fixes
/// where the task leaves it free is kept: it is still a path between the endpoints.
fn agree(path: &PathToCheck, recorded: &Endpoints, task: &TaskEnds, tol: Real) -> Result<Endpoints> {
    let (want, hint) = (&task.endpoints, &task.hint);
    let invalid = |what: &str, message: String| Error::invalid(&path.source, what, message);
    let ends =
        [("start", &task.start_from, recorded.start, want.start), ("goal", &task.goal_from, recorded.goal, want.goal)];
    for (what, source, p, want) in ends {
        let d = (p - want).length();
        if !(d <= tol) {
            let message = format!(
                "the file's {what} ({}, {}) is {d:.6} m from {source} ({}, {}); {hint}",
                p.x, p.y, want.x, want.y
            );
            return Err(invalid(what, message));
        }
    }
    let headings = [
        ("start_heading", &task.start_from, recorded.headings.start, want.headings.start),
        ("goal_heading", &task.goal_from, recorded.headings.goal, want.headings.goal),
    ];
    for (what, source, h, want) in headings {
        match (h, want) {
            (None, Some(w)) => {
                let message = format!("the file's path has a free heading there, {source} fixes it at {w} rad; {hint}");
                return Err(invalid(what, message));
            }
            (Some(h), Some(w)) => {
                let d = (h - w + PI).rem_euclid(TAU) - PI;
                if !(d.abs() <= tol) {
                    let message =
                        format!("the file's {h} rad differs from {source}'s {w} rad by {:.6} rad; {hint}", d.abs());
                    return Err(invalid(what, message));
                }
            }
            _ => {}
        }
    }
    Ok(*recorded)
}

/// The polyline a list of samples describes, from exactly `endpoints.start` to exactly
/// `endpoints.goal`: its first and last samples must be within `tol` m of them (a path written
/// with rounded coordinates), and are replaced by them; exactly repeated points are dropped.
fn waypoints(
    path: &PathToCheck,
    samples: &[Point],
    endpoints: &Endpoints,
    task: &TaskEnds,
    tol: Real,
) -> Result<Vec<Point>> {
    if samples.len() < 2 {
        let message = format!("a path needs at least 2 points, got {}", samples.len());
        return Err(Error::invalid(&path.source, "path", message));
    }
    finite(path, samples)?;
    let (first, last) = (samples[0], samples[samples.len() - 1]);
    let ends = [("start", &task.start_from, first, endpoints.start), ("goal", &task.goal_from, last, endpoints.goal)];
    for (what, from, p, want) in ends {
        let d = (p - want).length();
        if !(d <= tol) {
            let message = format!(
                "the path's {what} ({:.3}, {:.3}) is {d:.3} m from {from} ({:.3}, {:.3})",
                p.x, p.y, want.x, want.y
            );
            return Err(Error::invalid(&path.source, what, message));
        }
    }
    let mut pts = samples.to_vec();
    let n = pts.len();
    (pts[0], pts[n - 1]) = (endpoints.start, endpoints.goal);
    pts.dedup();
    if pts.len() < 2 {
        return Err(Error::invalid(&path.source, "path", "all points coincide"));
    }
    Ok(pts)
}

#[cfg(test)]
mod tests {
    use super::super::tests::world;
    use super::*;
    use crate::geometry::curve::EndHeadings;
    use crate::world::ObstacleShape;

    fn headings(start: Option<Real>, goal: Option<Real>) -> EndHeadings {
        EndHeadings { start, goal }
    }

    fn ends() -> Endpoints {
        Endpoints { start: Point::new(-8.0, 0.0), goal: Point::new(8.0, 0.0), headings: EndHeadings::default() }
    }

    fn samples(p: &[(Real, Real)]) -> PathToCheck {
        PathToCheck {
            source: "p.csv".into(),
            shape: PathShape::Samples(p.iter().map(|&(x, y)| Point::new(x, y)).collect()),
            recorded: None,
        }
    }

    /// Nodes are rebuilt between the task's endpoints into exactly the curve `certify` sees.
    #[test]
    fn nodes_are_rebuilt_into_the_curve_between_the_endpoints() {
        let w = world(vec![ObstacleShape::Circle { center: [0.0, 0.0], radius: 1.0 }]);
        let nodes = vec![Point::new(-3.0, -2.0), Point::new(3.0, -2.0)];
        let path = PathToCheck {
            source: "plan.json".into(),
            shape: PathShape::Nodes { nodes: nodes.clone(), knots: None, interpolation: None },
            recorded: None,
        };
        let robot = Robot::paper_point();
        let checked = check_path(&path, &TaskEnds::new(ends()), &w, &robot, &CertifyConfig::default()).unwrap();
        let pts = [vec![ends().start], nodes, vec![ends().goal]].concat();
        let curve = PathCurve::new(&pts, Knots::Uniform, Interpolation::Pchip, EndHeadings::default()).unwrap();
        assert_eq!(checked.certified, Certified::HermiteNodes);
        assert_eq!(checked.certificate, certify(&curve, &w, &robot, &CertifyConfig::default()));
        assert!(checked.polyline.is_none() && checked.deviation_bound.is_none());
    }

    /// Recorded endpoints must agree with the task's, and are used when they do (with a heading
    /// the task leaves free); the messages say which field, by how much, against what.
    #[test]
    fn recorded_endpoints_must_agree_with_the_task() {
        let w = world(vec![]);
        let robot = Robot::paper_point();
        let cfg = CertifyConfig::default();
        let mut path = samples(&[(-8.0, 0.0), (8.0, 0.0)]);
        let mut task = TaskEnds::new(ends());
        task.start_from = "--start".into();
        path.recorded = Some(Endpoints { start: Point::new(-8.0, 1.0), ..ends() });
        let e = check_path(&path, &task, &w, &robot, &cfg).unwrap_err().to_string();
        assert!(e.starts_with("p.csv: start: the file's start (-8, 1) is 1.000000 m from --start (-8, 0)"), "{e}");
        path.recorded = Some(Endpoints { headings: headings(Some(0.25), None), ..ends() });
        let checked = check_path(&path, &task, &w, &robot, &cfg).unwrap();
        assert_eq!(checked.endpoints.headings.start, Some(0.25));
        task.endpoints.headings.start = Some(-0.25);
        let e = check_path(&path, &task, &w, &robot, &cfg).unwrap_err().to_string();
        assert!(e.contains("start_heading") && e.contains("by 0.500000 rad"), "{e}");
        task.endpoints.headings.goal = Some(0.0);
        path.recorded = Some(Endpoints { headings: headings(Some(-0.25), None), ..ends() });
        let e = check_path(&path, &task, &w, &robot, &cfg).unwrap_err().to_string();
        assert!(e.contains("goal_heading: the file's path has a free heading there, the task's goal fixes it"), "{e}");
    }

    /// Samples within the tolerance of the endpoints are moved onto them and repeats dropped;
    /// farther ends, too few points and NaN are input errors.
    #[test]
    fn sample_ends_are_snapped_within_the_tolerance_and_refused_beyond() {
        let w = world(vec![]);
        let (robot, cfg) = (Robot::paper_point(), CertifyConfig::default());
        let task = TaskEnds::new(ends());
        let check = |p: &PathToCheck| check_path(p, &task, &w, &robot, &cfg);
        let snapped = check(&samples(&[(-8.0009, 0.0), (0.0, 0.0), (0.0, 0.0), (8.0, 0.0009)])).unwrap();
        // Straight from exactly the start to exactly the goal: no corner, 16 m.
        assert_eq!(snapped.certified, Certified::Polyline);
        assert_eq!(snapped.polyline.as_ref().unwrap().corners, 0);
        assert!((snapped.certificate.length - 16.0).abs() < 1e-12, "{}", snapped.certificate.length);
        let far = check(&samples(&[(-8.0, 0.0), (8.0, 0.002)])).unwrap_err().to_string();
        assert!(far.contains("goal: the path's goal (8.000, 0.002) is 0.002 m from the task's goal"), "{far}");
        let one = check(&samples(&[(-8.0, 0.0)])).unwrap_err().to_string();
        assert!(one.contains("at least 2 points, got 1"), "{one}");
        let nan = check(&samples(&[(-8.0, 0.0), (Real::NAN, 1.0), (8.0, 0.0)])).unwrap_err().to_string();
        assert!(nan.contains("point 1: coordinate is NaN or infinite"), "{nan}");
        let task = TaskEnds::new(Endpoints { goal: Point::new(-8.0, 0.0), ..ends() });
        let same = check_path(&samples(&[(-8.0, 0.0), (-8.0, 0.0)]), &task, &w, &robot, &cfg).unwrap_err();
        assert!(same.to_string().contains("all points coincide"), "{same}");
    }
}
