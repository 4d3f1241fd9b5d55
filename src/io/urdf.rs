//! URDF robots: a footprint from collision geometry and a curvature limit.
//!
//! # Footprint
//!
//! The footprint is the **whole robot at rest**, built from the `<collision>` geometry of every
//! link, composed through the joint origins at zero joint positions and projected along the root
//! link's z axis onto its x-y plane. The root link is the one link that is no joint's child
//! (`base_link` by convention, or `base_footprint`). How a link counts depends on the joints
//! between it and the root:
//!
//! - `fixed`: as it is.
//! - `revolute` / `continuous` about an axis that is not vertical (a wheel on its axle): the
//!   link's shapes are replaced by the cylinder coaxial with the joint that contains them at every
//!   angle. That is exact for a wheel whose cylinder (or sphere) turns about its own axis; a shape
//!   whose outline would change as it turns (a box on an arm joint, a wheel off its axle by more
//!   than [`SPIN_TOLERANCE`]) is an error.
//! - `revolute` about a vertical axis (steering knuckles, a lidar pan): the outline swept through
//!   the joint's `<limit>` range, as a covering convex polygon; `continuous`, or a range of a full
//!   turn (casters): the disc about the joint that the outline sweeps.
//! - `prismatic`, `floating`, `planar`, `spherical`, and tilted axes: an error, because the
//!   outline would move.
//!
//! A link can be left out, with everything below it, by name: `--ignore-link NAME` on the
//! command line ([`UrdfOptions::ignore_links`]) or `<planner><ignore_link name="NAME"/></planner>`
//! in the file. Links without geometry never matter, whatever their joint.
//!
//! Each collision shape is placed by composing the joint origins and the collision `<origin>`
//! (xyz, then rpy as fixed-axis roll about X, pitch about Y, yaw about Z). The footprint is the
//! **union** of the projected pieces (not their convex hull), in the root link's frame:
//!
//! | geometry | projection |
//! |---|---|
//! | box with one axis vertical | `Rectangle` |
//! | tilted box | `ConvexPolygon`: hull of the 8 projected corners (exact) |
//! | sphere | `Disc` (exact) |
//! | vertical cylinder | `Disc` |
//! | horizontal cylinder (a wheel) | `Rectangle`, 2r across the axis × length along it |
//! | tilted cylinder | `ConvexPolygon`: hull of the two end circles, each as a 32-gon *circumscribing* the circle (covering) |
//! | capsule | vertical: `Disc`; otherwise `Rectangle` + two end `Disc`s (an exact stadium) |
//! | mesh (STL, OBJ, COLLADA) | `ConvexPolygon`: hull of the projected vertices, after `scale` (exact for the outline) |
//!
//! "Vertical" and "horizontal" allow an axis tilt of up to 0.01 rad (about 0.57°), because real
//! files write `rpy="1.5708 0 0"` or even `1.57`. Snapped shapes are still *covering*: a snapped
//! rectangle is the exact bounding rectangle of the tilted shape's projection in that frame, and
//! a snapped disc grows by the tilt's horizontal offset. A planner can under-estimate clearance
//! by a hair that way, but never over-estimate it.
//!
//! A robot with no collision geometry at all uses its `<visual>` geometry instead, with a
//! warning. A robot with neither is an error, unless it declares itself a point robot with
//! `<planner><point/></planner>` ([`Footprint::point`]).
//!
//! # Reversing and turning on the spot
//!
//! ```xml
//! <planner><reverse value="true"/></planner>          <!-- may drive backwards -->
//! <planner><rotate_in_place value="true"/></planner>  <!-- may turn on the spot -->
//! ```
//! Both are false when absent ([`crate::robot::Capabilities`]); `plan --reverse` and
//! `--rotate-in-place` set them from the command line.
//!
//! # Curvature limit
//!
//! In this order:
//!
//! 1. **Explicit**: a robot-level extension element, which is read from the XML:
//!    ```xml
//!    <planner><max_curvature value="1.0"/></planner>          <!-- 1/m -->
//!    <planner><min_turning_radius value="1.0"/></planner>     <!-- m, κ = 1/R -->
//!    ```
//!    κ must lie in [[`MIN_CURVATURE`], [`MAX_CURVATURE`]] /m: a turning radius of a thousand
//!    kilometres is "unconstrained" (leave the limit out), and smaller values overflow the
//!    certifier's bounds.
//! 2. **Ackermann**: κ_max = tan(δ_max) / L (bicycle model, reference point on the fixed axle).
//!    - A *wheel joint* is a `continuous` joint whose axis, composed with every origin from the
//!      root at zero joint positions, is horizontal (|z| ≤ 0.1, tolerating camber), or a
//!      `revolute` joint with such an axis and a range of at least a full turn.
//!    - A *steering joint* is a `revolute` joint whose composed axis is vertical (|z| > 0.99)
//!      **and that carries a wheel**: a wheel joint below it, or a link below it (its own child
//!      included) with a horizontal cylinder, collision or visual (the ros2_control car-like
//!      robot steers its wheel links directly). A lidar pan joint or a turret carries no wheel;
//!      when such joints leave a robot without a limit, [`RobotReport::warnings`] says so.
//!    - The *fixed wheels* are the wheel joints with no vertical-axis `revolute` or `continuous`
//!      joint above them, i.e. neither steered wheels nor casters.
//!    - L = |mean x of the steering joint origins − mean x of the fixed wheel joint origins|, in
//!      the root frame: steering may be in front of or behind the fixed axle.
//!    - δ_max = min(|lower|, |upper|) of each steering joint's `<limit>`, then the minimum over the
//!      steering joints. The `<limit>` must be present with both bounds, with lower < 0 < upper,
//!      and δ_max below π/2 − 0.01 rad: the common placeholder `±1.57` would otherwise give
//!      tan δ ≈ 1256, a turning radius of millimetres.
//!
//!    slimepath follows the bicycle model, as Nav2 and ros2_controllers do, which assumes the
//!    root link sits on the fixed axle (Nav2's convention for car-like robots); put it there.
//! 3. Otherwise **unconstrained** (`max_curvature: None`), which [`describe`] says.
//!
//! # Errors
//!
//! Loading never panics. Files over [`MAX_URDF_BYTES`] are refused before they are read. The XML
//! is parsed with roxmltree, so syntax errors carry a line and column; comments and processing
//! instructions are ignored wherever they are, and an XML declaration after a leading comment is
//! accepted. Numbers, names and required elements are checked in that tree, so content errors
//! name the link, joint or attribute and where it is. Nothing in a `<visual>` is checked unless
//! the visual geometry is used. xacro input (a `.xacro` name, `xacro:` elements, `${…}` in
//! attributes) is refused with the command that expands it.
//!
//! # Meshes
//!
//! A `<mesh filename="…" scale="sx sy sz">` is read with `mesh-loader` (binary and ASCII STL,
//! OBJ, COLLADA `.dae`; the format from the extension, else from the first bytes; COLLADA's
//! `<unit>` and node transforms are applied, OBJ material libraries are not read). The piece is the
//! convex hull of its vertices, scaled, placed by the link frame and the `<origin>`, and projected:
//! exact for the planar outline, since the hull of the projected vertices is the projection of the
//! mesh's hull. Vertices are the f32 numbers the formats store (binary STL is f32 by definition),
//! taken exactly. On a spinning joint a mesh must be round about the axle like any shape: the
//! cylinder it sweeps may exceed the largest disc about the axle inside its projection along the
//! axle by at most [`SPIN_TOLERANCE`]; on a steering joint its hull is swept.
//!
//! The file is found from `filename` ([`UrdfOptions`]): `package://NAME/rest` in each
//! `--package-path NAME=DIR`, then `F/NAME/rest` for each folder F of `ROS_PACKAGE_PATH`, then
//! `P/share/NAME/rest` for each prefix P of `AMENT_PREFIX_PATH` (the environment is read only
//! through [`UrdfOptions::with_ros_environment`], as the CLI does); `file:///abs/path`; a plain
//! path relative to the URDF's folder. A mesh that is not found (the message lists every place
//! tried), cannot be read, is larger than [`MAX_MESH_BYTES`], has more than
//! [`MAX_MESH_VERTICES`] vertices or a non-finite one is an error naming the link and the file.

use crate::error::{Error, Location, Result};
use crate::geometry::Real;
use crate::robot::{CurvatureSource, Footprint, FootprintShape, Robot};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use roxmltree::Node;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::io::Read as _;
use std::path::{Path, PathBuf};

/// Largest horizontal (resp. vertical) component of a unit axis that still counts as vertical
/// (resp. horizontal) when projecting collision shapes: about 0.57°. See the module docs.
const SNAP: Real = 0.01;

/// A steering axis is vertical when the z component of its unit axis exceeds this.
const STEERING_AXIS_MIN_Z: Real = 0.99;

/// A wheel axis is horizontal when the z component of its unit axis is at most this (≈ 5.7°).
const WHEEL_AXIS_MAX_Z: Real = 0.1;

/// Steering limits at or above this are rejected (see the module docs).
const MAX_STEERING: Real = FRAC_PI_2 - 0.01;

/// Points per end circle when projecting a tilted cylinder.
const CIRCLE_SAMPLES: usize = 32;

/// A joint axis whose horizontal component is at most this is swept as a rotation in the plane
/// (the tilt is covered by growing the swept outline); above it and not spinning-symmetric, the
/// link's outline would move.
const VERTICAL_SWEEP_TILT: Real = 1e-3;

/// How much, in m, the cylinder that contains a spinning link at every angle may exceed the
/// link's own round shape: wheels written with `rpy="1.5708 0 0"` or an axle offset by
/// rounding pass; a box, or a wheel visibly off its axle, does not.
pub const SPIN_TOLERANCE: Real = 1e-3;

/// No link may be placed further than this from the root, m (a 1e308 offset overflows).
const MAX_ROBOT_EXTENT: Real = 1e6;

/// Smallest accepted curvature limit, 1/m (a turning radius of 1,000 km).
pub const MIN_CURVATURE: Real = 1e-6;

/// Largest accepted curvature limit, 1/m (a turning radius of 1 µm).
pub const MAX_CURVATURE: Real = 1e6;

/// URDF files larger than this are refused before reading, bytes (16 MiB, as maps).
pub const MAX_URDF_BYTES: u64 = 16 << 20;

/// Options for URDF loading.
#[derive(Debug, Clone, Default)]
pub struct UrdfOptions {
    /// `package://NAME/rest` resolution, tried first and in order: (NAME, directory), the file
    /// being `directory/rest` (`--package-path NAME=DIR`).
    pub package_paths: Vec<(String, PathBuf)>,
    /// Folders that each hold package folders, tried next: `package://NAME/rest` is
    /// `folder/NAME/rest` (ROS 1's `ROS_PACKAGE_PATH`). Empty unless set, e.g. by
    /// [`UrdfOptions::with_ros_environment`]: the library never reads the environment itself.
    pub ros_package_path: Vec<PathBuf>,
    /// Install prefixes, tried last: `package://NAME/rest` is `prefix/share/NAME/rest` (ROS 2's
    /// `AMENT_PREFIX_PATH`).
    pub ament_prefix_path: Vec<PathBuf>,
    /// Links left out of the footprint with everything below them (`--ignore-link`). Each must
    /// name a link of the robot.
    pub ignore_links: Vec<String>,
}

impl UrdfOptions {
    /// These options with [`UrdfOptions::ros_package_path`] and
    /// [`UrdfOptions::ament_prefix_path`] read from the `ROS_PACKAGE_PATH` and
    /// `AMENT_PREFIX_PATH` environment variables (colon-separated; empty entries skipped), as the
    /// command line does.
    pub fn with_ros_environment(mut self) -> Self {
        let split = |var: &str| -> Vec<PathBuf> {
            std::env::var_os(var)
                .map(|v| std::env::split_paths(&v).filter(|p| !p.as_os_str().is_empty()).collect())
                .unwrap_or_default()
        };
        self.ros_package_path = split("ROS_PACKAGE_PATH");
        self.ament_prefix_path = split("AMENT_PREFIX_PATH");
        self
    }
}

/// Mesh files larger than this are refused before they are read, bytes (64 MiB: a binary STL of
/// 1.4 million triangles).
pub const MAX_MESH_BYTES: u64 = 64 << 20;

/// Meshes with more vertices than this (as the file lists them, repeats included) are refused:
/// their hull costs memory and time out of proportion to a robot's outline.
pub const MAX_MESH_VERTICES: usize = 2_000_000;

/// A loaded robot and what its footprint was made from.
#[derive(Debug, Clone)]
pub struct RobotReport {
    /// The robot.
    pub robot: Robot,
    /// Links whose geometry makes up the footprint, each with how it counts (`fixed`, `spins on
    /// joint 'j'`, `swept by joint 'j'`), root first.
    pub links: Vec<(String, String)>,
    /// Links left out, each with why (`--ignore-link`, `<planner><ignore_link>`).
    pub excluded: Vec<(String, String)>,
    /// Whether the footprint comes from `<visual>` geometry (the robot has no collision geometry).
    pub from_visual: bool,
    /// Things the user should know (visual geometry used, steering-like joints ignored).
    pub warnings: Vec<String>,
}

/// Loads a robot from a URDF file with default options.
pub fn load_robot(path: &Path) -> Result<Robot> {
    load_robot_with(path, &UrdfOptions::default())
}

/// Loads a robot from a URDF file.
///
/// A file that is not UTF-8 (e.g. binary garbage) is a syntax error at the first bad byte.
pub fn load_robot_with(path: &Path, options: &UrdfOptions) -> Result<Robot> {
    load_robot_report(path, options).map(|r| r.robot)
}

/// Loads a robot from a URDF file, with what its footprint was made from and any warnings.
pub fn load_robot_report(path: &Path, options: &UrdfOptions) -> Result<RobotReport> {
    let read_error = |source| Error::Read { path: path.to_path_buf(), source };
    let too_big = || Error::Invalid {
        path: path.to_path_buf(),
        location: None,
        item: "file".into(),
        message: format!("larger than {} MiB: not a robot description", MAX_URDF_BYTES >> 20),
    };
    let file = std::fs::File::open(path).map_err(read_error)?;
    // Devices such as /dev/zero report size 0, so the read itself is limited too.
    if file.metadata().map_err(read_error)?.len() > MAX_URDF_BYTES {
        return Err(too_big());
    }
    // Read in chunks, stopping at the cap or at a NUL byte (never in XML text): binary input
    // such as /dev/zero is refused after its first chunk.
    let mut bytes = Vec::new();
    let mut reader = file.take(MAX_URDF_BYTES + 1);
    let mut chunk = vec![0u8; 64 << 10];
    loop {
        let n = match reader.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(read_error(e)),
        };
        if let Some(i) = chunk[..n].iter().position(|&b| b == 0) {
            let at = bytes.len() + i;
            bytes.extend_from_slice(&chunk[..i]);
            // Invalid UTF-8 before the NUL is reported as such, below.
            if let Ok(prefix) = std::str::from_utf8(&bytes) {
                return Err(Error::Syntax {
                    path: path.to_path_buf(),
                    location: Some(location_at(prefix, prefix.len())),
                    message: format!("not a text file: a NUL byte at byte {at} (a URDF is UTF-8 XML)"),
                });
            }
            bytes.push(0);
            break;
        }
        bytes.extend_from_slice(&chunk[..n]);
        if bytes.len() as u64 > MAX_URDF_BYTES {
            return Err(too_big());
        }
    }
    let text = match String::from_utf8(bytes) {
        Ok(text) => text,
        Err(e) => {
            let valid = e.utf8_error().valid_up_to();
            // The prefix is valid UTF-8 by definition; the fallback only avoids an unwrap.
            let prefix = std::str::from_utf8(&e.as_bytes()[..valid]).unwrap_or_default();
            return Err(Error::Syntax {
                path: path.to_path_buf(),
                location: Some(location_at(prefix, prefix.len())),
                message: format!("not a text file: invalid UTF-8 at byte {valid} (a URDF is UTF-8 XML)"),
            });
        }
    };
    parse_robot_report(&text, path, options)
}

/// Parses a robot from URDF text; `path` is used only in messages.
pub fn parse_robot(text: &str, path: &Path, options: &UrdfOptions) -> Result<Robot> {
    parse_robot_report(text, path, options).map(|r| r.robot)
}

/// An XML declaration that follows a leading comment, blanked out (same length, so every
/// location stays right): XML allows it only first, but editors and generators put a licence
/// comment before it and ROS parsers accept that.
fn blank_late_declaration(text: &str) -> Option<String> {
    let mut rest = text;
    let mut offset = 0;
    loop {
        let trimmed = rest.trim_start();
        offset += rest.len() - trimmed.len();
        rest = trimmed;
        if let Some(after) = rest.strip_prefix("<!--") {
            let end = after.find("-->")? + 4 + 3;
            offset += end;
            rest = &rest[end..];
        } else if rest.starts_with("<?xml") && offset > 0 {
            let end = rest.find("?>")? + 2;
            let mut out = text.to_string();
            out.replace_range(offset..offset + end, &" ".repeat(end));
            return Some(out);
        } else {
            return None;
        }
    }
}

/// [`parse_robot`] with the report.
pub fn parse_robot_report(text: &str, path: &Path, options: &UrdfOptions) -> Result<RobotReport> {
    // Editors on Windows write a byte-order mark; it is not part of the XML.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("xacro")) {
        return Err(Error::Invalid {
            path: path.to_path_buf(),
            location: None,
            item: "xacro".into(),
            message: xacro_message(path),
        });
    }
    if text.trim().is_empty() {
        return Err(Error::Syntax {
            path: path.to_path_buf(),
            location: Some(Location { line: 1, column: 1 }),
            message: "empty file: expected a URDF <robot> element".into(),
        });
    }
    let blanked = blank_late_declaration(text);
    let text = blanked.as_deref().unwrap_or(text);
    let doc = roxmltree::Document::parse(text).map_err(|e| match e {
        // `<xacro:macro>` without the namespace declaration.
        roxmltree::Error::UnknownNamespace(ref prefix, pos) if prefix == "xacro" => Error::Invalid {
            path: path.to_path_buf(),
            location: Some(Location { line: pos.row as usize, column: pos.col as usize }),
            item: "xacro".into(),
            message: xacro_message(path),
        },
        e => syntax_error(text, path, &e),
    })?;
    let ctx = Ctx { path, doc: &doc };
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ctx.invalid(
            root,
            "<robot>",
            format!("the root element is <{}>, expected <robot>", root.tag_name().name()),
        ));
    }
    reject_xacro(&ctx, root)?;
    validate(&ctx, root)?;
    let planner = planner_element(&ctx, root)?;
    let model = Model::new(root)?;
    let tree = Tree::new(&ctx, &model)?;
    let mut ignore: Vec<(usize, String)> = Vec::new();
    for name in &options.ignore_links {
        let Some(&l) = tree.index.get(name.as_str()) else {
            return Err(Error::config(
                "--ignore-link",
                format!("{}: the robot has no link named '{name}'", path.display()),
            ));
        };
        ignore.push((l, "--ignore-link".into()));
    }
    for (node, name) in &planner.ignore_links {
        let Some(&l) = tree.index.get(name.as_str()) else {
            return Err(ctx.invalid(*node, "planner/ignore_link", format!("the robot has no link named '{name}'")));
        };
        ignore.push((l, "<planner><ignore_link>".into()));
    }
    // The curvature limit first: its errors are about the joints, whatever the geometry.
    let mut warnings = Vec::new();
    let (max_curvature, curvature_source) = match planner.limit {
        Some(k) => (Some(k), CurvatureSource::Explicit),
        None => match ackermann(&ctx, &model, &tree, &mut warnings)? {
            Some((k, wheelbase, max_steering_angle)) => {
                (Some(k), CurvatureSource::Ackermann { wheelbase, max_steering_angle })
            }
            None => (None, CurvatureSource::Unconstrained),
        },
    };
    let mut report = footprint(&ctx, &model, &tree, &ignore, options, planner.point)?;
    report.warnings.extend(warnings);
    report.robot.max_curvature = max_curvature;
    report.robot.curvature_source = curvature_source;
    report.robot.capabilities = planner.capabilities;
    report.robot.name = match root.attribute("name") {
        Some(n) if !n.trim().is_empty() => n.to_string(),
        _ => path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default(),
    };
    Ok(report)
}

/// A one-line human summary of a robot: its footprint and its curvature limit with the source.
///
/// For `robots/ackermann-car.urdf`: `ackermann_car: footprint 6 pieces (3 rectangles, 1 disc,
/// 2 polygons), circumradius 1.092 m; κ_max 0.607 /m (R_min 1.647 m) from Ackermann steering (wheelbase
/// 0.900 m, δ_max 0.500 rad)`. Without a limit the second half reads `curvature unconstrained:
/// no <planner> limit and no steering joints`.
pub fn describe(robot: &Robot) -> String {
    let pieces = robot.footprint.pieces();
    let footprint = if pieces.is_empty() {
        "point footprint".to_string()
    } else {
        let count = |f: fn(&FootprintShape) -> bool| pieces.iter().filter(|p| f(p)).count();
        let kinds: Vec<String> = [
            (count(|p| matches!(p, FootprintShape::Rectangle { .. })), "rectangle"),
            (count(|p| matches!(p, FootprintShape::Disc { .. })), "disc"),
            (count(|p| matches!(p, FootprintShape::ConvexPolygon { .. })), "polygon"),
        ]
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, kind)| format!("{n} {kind}{}", if *n == 1 { "" } else { "s" }))
        .collect();
        format!(
            "footprint {} piece{} ({}), circumradius {:.3} m",
            pieces.len(),
            if pieces.len() == 1 { "" } else { "s" },
            kinds.join(", "),
            robot.footprint.circumradius()
        )
    };
    let curvature = match (robot.max_curvature, &robot.curvature_source) {
        (None, _) => "curvature unconstrained: no <planner> limit and no steering joints".to_string(),
        (Some(k), source) => {
            let from = match source {
                CurvatureSource::Explicit => "from <planner> in the URDF".to_string(),
                CurvatureSource::Ackermann { wheelbase, max_steering_angle } => format!(
                    "from Ackermann steering (wheelbase {wheelbase:.3} m, \
                     δ_max {max_steering_angle:.3} rad)"
                ),
                CurvatureSource::Override => "set by override".to_string(),
                CurvatureSource::Unconstrained => "(source unknown)".to_string(),
            };
            format!("κ_max {k:.3} /m (R_min {:.3} m) {from}", 1.0 / k)
        }
    };
    format!("{}: {footprint}; {curvature}", robot.name)
}

/// The footprint's extents in `base_link`, `[[x_min, x_max], [y_min, y_max]]` in m (exact for
/// discs and rectangles); `None` for a point.
pub fn extents(footprint: &Footprint) -> Option<[[Real; 2]; 2]> {
    let mut e = [[Real::INFINITY, Real::NEG_INFINITY]; 2];
    for piece in footprint.pieces() {
        let points = match piece {
            FootprintShape::Disc { center, radius } => {
                vec![[center[0] - radius, center[1] - radius], [center[0] + radius, center[1] + radius]]
            }
            other => other.outline(),
        };
        for p in points {
            for k in 0..2 {
                e[k][0] = e[k][0].min(p[k]);
                e[k][1] = e[k][1].max(p[k]);
            }
        }
    }
    (!footprint.is_point()).then_some(e)
}

/// The footprint's convex outline, counter-clockwise in `base_link` (m): the hull of every piece,
/// discs as the 16-gons circumscribing them, so it contains the footprint (Nav2's `footprint`
/// parameter is one polygon). Empty for a point.
pub fn convex_outline(footprint: &Footprint) -> Vec<[Real; 2]> {
    let mut points = Vec::new();
    for piece in footprint.pieces() {
        match piece {
            FootprintShape::Disc { center, radius } => {
                let rho = radius / (PI / 16.0).cos();
                points.extend((0..16).map(|i| {
                    let a = i as Real * TAU / 16.0;
                    [center[0] + rho * a.cos(), center[1] + rho * a.sin()]
                }));
            }
            other => points.extend(other.outline()),
        }
    }
    convex_hull(&points)
}

/// Coordinates rounded away from zero to the millimetre, as `[[x, y], ...]` (Nav2's string form).
fn nav2_polygon(footprint: &Footprint) -> String {
    // Away from zero, except for values within rounding noise of a millimetre (so 1e-17 stays 0).
    let outward = |v: Real| {
        let q = v * 1000.0;
        let q = if (q - q.round()).abs() < 1e-6 {
            q.round()
        } else if q > 0.0 {
            q.ceil()
        } else {
            q.floor()
        };
        q / 1000.0 + 0.0
    };
    let rounded: Vec<[Real; 2]> = convex_outline(footprint).iter().map(|p| [outward(p[0]), outward(p[1])]).collect();
    // Rounding can make points coincide or collinear; the hull drops them again.
    let points = convex_hull(&rounded);
    let poly: Vec<String> = points.iter().map(|p| format!("[{}, {}]", p[0], p[1])).collect();
    format!("[{}]", poly.join(", "))
}

/// The Nav2 parameters a user would otherwise type by hand, as YAML: `robot_radius` for a disc
/// centred on `base_link` (or a point), else `footprint` (the convex outline, see
/// [`convex_outline`]); and Smac's `minimum_turning_radius` (m) when the robot has a curvature
/// limit.
pub fn nav2_parameters(report: &RobotReport) -> String {
    let robot = &report.robot;
    let mut out = format!("# Nav2 parameters for robot '{}' (slimepath export-nav2)\n", robot.name);
    out.push_str("# costmaps (local_costmap and global_costmap ros__parameters):\n");
    match (robot.footprint.is_point(), robot.footprint.centered_disc_radius()) {
        (true, _) => out.push_str("robot_radius: 0.0\n"),
        (false, Some(r)) => out.push_str(&format!("robot_radius: {r}\n")),
        (false, None) => out.push_str(&format!("footprint: \"{}\"\n", nav2_polygon(&robot.footprint))),
    }
    out.push_str("# planner_server, Smac Hybrid-A* or State Lattice (m):\n");
    match robot.min_turning_radius() {
        Some(r) => out.push_str(&format!("minimum_turning_radius: {r}\n")),
        None => out.push_str("# minimum_turning_radius: not set, the robot has no curvature limit\n"),
    }
    out
}

/// The `info` text for a robot report: the one-line summary, the extents, the convex outline as
/// a Nav2 `footprint` parameter (rounded outwards to the millimetre), the links that make it up
/// and those excluded.
pub fn describe_report(report: &RobotReport) -> String {
    let robot = &report.robot;
    let mut out = format!("robot {}\n", describe(robot));
    match extents(&robot.footprint) {
        None => out.push_str("  footprint: a point\n"),
        Some([x, y]) => {
            out.push_str(&format!(
                "  extents: x [{:.4}, {:.4}] m, y [{:.4}, {:.4}] m{}\n",
                x[0],
                x[1],
                y[0],
                y[1],
                if report.from_visual { " (from <visual> geometry)" } else { "" }
            ));
            out.push_str(&format!("  nav2 footprint: \"{}\"\n", nav2_polygon(&robot.footprint)));
        }
    }
    for (name, how) in &report.links {
        out.push_str(&format!("  link {name}: {how}\n"));
    }
    for (name, why) in &report.excluded {
        out.push_str(&format!("  excluded {name}: {why}\n"));
    }
    out
}
// ------------------------------------------------------------------------------------------------
// Input checks before any parsing.

/// Refuses unexpanded xacro: elements in the xacro namespace (or with a `xacro:` prefix) and
/// `${…}` substitutions in attributes. Comments and text are not looked at: xacro keeps comments,
/// and expanded files often mention `<xacro:…>` in them, or keep a bare `xmlns:xacro`.
fn reject_xacro(ctx: &Ctx, root: Node) -> Result<()> {
    for node in root.descendants().filter(Node::is_element) {
        let ns = node.tag_name().namespace().unwrap_or_default();
        if ns.contains("ros.org/wiki/xacro") || ns.ends_with("/xacro") {
            let name = node.tag_name().name();
            return Err(ctx.invalid(
                node,
                "xacro",
                format!("<xacro:{name}> is a xacro element; {}", xacro_message(ctx.path)),
            ));
        }
        for attr in node.attributes() {
            if attr.value().contains("${") || attr.value().contains("$(") {
                return Err(ctx.invalid(
                    node,
                    "xacro",
                    format!(
                        "attribute {}=\"{}\" is a xacro substitution; {}",
                        attr.name(),
                        attr.value(),
                        xacro_message(ctx.path)
                    ),
                ));
            }
        }
    }
    Ok(())
}

fn xacro_message(path: &Path) -> String {
    format!("xacro files must be expanded first: run `xacro {} > robot.urdf` and load robot.urdf", path.display())
}

/// 1-based line and column (in characters) of byte offset `at` in `text`.
fn location_at(text: &str, at: usize) -> Location {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Location { line, column: before[line_start..].chars().count() + 1 }
}

fn syntax_error(text: &str, path: &Path, e: &roxmltree::Error) -> Error {
    let pos = e.pos();
    // roxmltree puts a truncated file's error at 1:1; the end of the text is where it stopped.
    let location = match e {
        roxmltree::Error::UnexpectedEndOfStream | roxmltree::Error::UnclosedRootNode => {
            location_at(text, text.trim_end().len())
        }
        _ => Location { line: pos.row as usize, column: pos.col as usize },
    };
    let message = e.to_string();
    // roxmltree appends " at ROW:COL", which the error's location already says.
    let suffix = format!(" at {}:{}", pos.row, pos.col);
    let message = message.strip_suffix(&suffix).map(str::to_string).unwrap_or(message);
    Error::Syntax { path: path.to_path_buf(), location: Some(location), message }
}

/// The file and its XML tree, for errors with locations.
struct Ctx<'a, 'input> {
    path: &'a Path,
    doc: &'a roxmltree::Document<'input>,
}

impl<'a, 'i> Ctx<'a, 'i> {
    fn location(&self, node: Node) -> Location {
        let pos = self.doc.text_pos_at(node.range().start);
        Location { line: pos.row as usize, column: pos.col as usize }
    }

    fn invalid(&self, node: Node, item: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Invalid {
            path: self.path.to_path_buf(),
            location: Some(self.location(node)),
            item: item.into(),
            message: message.into(),
        }
    }
}

// ------------------------------------------------------------------------------------------------
// Validation of the XML tree, so the model below reads only checked numbers and names (a number
// list such as `xyz="1 x 2 3"` is an error here, not 1 2 3).

const JOINT_TYPES: [&str; 7] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "spherical"];

/// How an attribute's numbers are checked.
#[derive(Clone, Copy, PartialEq)]
enum Num {
    /// Any finite number.
    Finite,
    /// A finite number > 0 (collision sizes).
    Positive,
    /// Any number but NaN (joint limits may be `inf`).
    NotNan,
}

fn validate(ctx: &Ctx, root: Node) -> Result<()> {
    // A <planner> anywhere but directly in <robot> would be silently ignored.
    if let Some(p) = root.descendants().filter(|n| n.has_tag_name("planner")).find(|n| n.parent() != Some(root)) {
        let parent = p.parent_element().map(|e| {
            let tag = e.tag_name().name();
            match e.attribute("name") {
                Some(n) => format!("{tag} '{n}'"),
                None => format!("<{tag}>"),
            }
        });
        return Err(ctx.invalid(
            p,
            "planner",
            format!(
                "<planner> must be a child of <robot>, not of {}: it would be ignored there",
                parent.unwrap_or_default()
            ),
        ));
    }
    let version = root
        .attribute("version")
        .and_then(|v| v.trim().split_once('.'))
        .and_then(|(a, b)| Some((a.parse::<u32>().ok()?, b.parse::<u32>().ok()?)))
        .unwrap_or((1, 0));
    let mut has_link = false;
    for child in root.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "link" => {
                has_link = true;
                validate_link(ctx, child)?;
            }
            "joint" => validate_joint(ctx, child, version)?,
            _ => {}
        }
    }
    if !has_link {
        return Err(ctx.invalid(root, "robot", "no <link> elements: a robot needs at least one link"));
    }
    Ok(())
}

fn required_name<'a>(ctx: &Ctx, node: Node<'a, '_>, tag: &str) -> Result<&'a str> {
    match node.attribute("name") {
        Some(name) if !name.trim().is_empty() => Ok(name),
        _ => Err(ctx.invalid(node, format!("<{tag}>"), format!("a <{tag}> needs a name attribute"))),
    }
}

/// Checks that attribute `attr` of `node` holds `count` numbers of kind `kind`; `required` says
/// whether it may be absent.
fn check_numbers(
    ctx: &Ctx,
    node: Node,
    owner: &str,
    attr: &str,
    count: usize,
    kind: Num,
    required: bool,
) -> Result<()> {
    let item = || format!("{owner} <{}> {attr}", node.tag_name().name());
    let Some(value) = node.attribute(attr) else {
        return if required {
            Err(ctx.invalid(node, item(), format!("missing required attribute {attr}")))
        } else {
            Ok(())
        };
    };
    let numbers: Vec<Option<f64>> = value.split_whitespace().map(|t| t.parse::<f64>().ok()).collect();
    let what = if count == 1 { "a number".to_string() } else { format!("{count} numbers") };
    if numbers.len() != count || numbers.iter().any(Option::is_none) {
        return Err(ctx.invalid(node, item(), format!("\"{value}\" is not {what}")));
    }
    let ok = |x: f64| match kind {
        Num::Finite => x.is_finite(),
        Num::Positive => x.is_finite() && x > 0.0,
        Num::NotNan => !x.is_nan(),
    };
    if !numbers.iter().flatten().all(|&x| ok(x)) {
        let must = match kind {
            Num::Finite => "finite",
            Num::Positive => "positive and finite",
            Num::NotNan => "a number, not NaN",
        };
        return Err(ctx.invalid(node, item(), format!("\"{value}\": must be {must}")));
    }
    Ok(())
}

fn check_origin(ctx: &Ctx, node: Node, owner: &str) -> Result<()> {
    check_numbers(ctx, node, owner, "xyz", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "rpy", 3, Num::Finite, false)?;
    check_numbers(ctx, node, owner, "quat_xyzw", 4, Num::Finite, false)
}

fn element_children<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(Node::is_element)
}

fn validate_link(ctx: &Ctx, link: Node) -> Result<()> {
    let owner = format!("link '{}'", required_name(ctx, link, "link")?);
    for part in element_children(link) {
        let tag = part.tag_name().name();
        match tag {
            // Visuals are checked only if they are used (a robot without collision geometry).
            "collision" => validate_geometry(ctx, part, &owner)?,
            "inertial" => {
                let mut found = (false, false);
                for c in element_children(part) {
                    match c.tag_name().name() {
                        "origin" => check_origin(ctx, c, &owner)?,
                        "mass" => {
                            found.0 = true;
                            check_numbers(ctx, c, &owner, "value", 1, Num::Finite, true)?;
                        }
                        "inertia" => {
                            found.1 = true;
                            for a in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"] {
                                check_numbers(ctx, c, &owner, a, 1, Num::Finite, true)?;
                            }
                        }
                        _ => {}
                    }
                }
                if found != (true, true) {
                    return Err(ctx.invalid(
                        part,
                        format!("{owner} <inertial>"),
                        "an <inertial> needs both <mass> and <inertia>",
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

fn validate_joint(ctx: &Ctx, joint: Node, version: (u32, u32)) -> Result<()> {
    let owner = format!("joint '{}'", required_name(ctx, joint, "joint")?);
    match joint.attribute("type") {
        Some(t) if JOINT_TYPES.contains(&t) => {}
        Some(t) => {
            return Err(ctx.invalid(
                joint,
                format!("{owner} type"),
                format!("unknown joint type \"{t}\" (expected one of {})", JOINT_TYPES.join(", ")),
            ))
        }
        None => return Err(ctx.invalid(joint, format!("{owner} type"), "missing required attribute type")),
    }
    for end in ["parent", "child"] {
        let node = element_children(joint).find(|c| c.tag_name().name() == end);
        match node.and_then(|n| n.attribute("link")) {
            Some(l) if !l.trim().is_empty() => {}
            _ => {
                return Err(ctx.invalid(
                    node.unwrap_or(joint),
                    format!("{owner} <{end}>"),
                    format!("missing <{end} link=\"...\"/>"),
                ))
            }
        }
    }
    for c in element_children(joint) {
        match c.tag_name().name() {
            "origin" => check_origin(ctx, c, &owner)?,
            "axis" => check_numbers(ctx, c, &owner, "xyz", 3, Num::Finite, true)?,
            "limit" => {
                for a in ["lower", "upper", "effort", "acceleration", "deceleration", "jerk"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::NotNan, false)?;
                }
                // URDF requires `velocity` before version 1.2 and defaults it to ∞ after.
                check_numbers(ctx, c, &owner, "velocity", 1, Num::NotNan, version < (1, 2))?;
            }
            "dynamics" => {
                for a in ["damping", "friction"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "calibration" => {
                for a in ["rising", "falling"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "mimic" => {
                if c.attribute("joint").is_none() {
                    return Err(ctx.invalid(c, format!("{owner} <mimic> joint"), "missing required attribute joint"));
                }
                for a in ["multiplier", "offset"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::Finite, false)?;
                }
            }
            "safety_controller" => {
                for a in ["soft_lower_limit", "soft_upper_limit", "k_position"] {
                    check_numbers(ctx, c, &owner, a, 1, Num::NotNan, false)?;
                }
                check_numbers(ctx, c, &owner, "k_velocity", 1, Num::NotNan, true)?;
            }
            _ => {}
        }
    }
    Ok(())
}

/// Checks a `<collision>` (or a `<visual>` that will be used): its origin, exactly one shape with
/// positive finite sizes. Other elements (a `<material>` in a visual's `<geometry>`) are ignored.
fn validate_geometry(ctx: &Ctx, part: Node, owner: &str) -> Result<()> {
    let tag = part.tag_name().name();
    let mut geometry = None;
    for c in element_children(part) {
        match c.tag_name().name() {
            "origin" => check_origin(ctx, c, owner)?,
            "geometry" => geometry = Some(c),
            _ => {}
        }
    }
    let Some(geometry) = geometry else {
        return Err(ctx.invalid(part, format!("{owner} <{tag}>"), "missing <geometry>"));
    };
    let known = |n: &Node| matches!(n.tag_name().name(), "box" | "sphere" | "cylinder" | "capsule" | "mesh");
    let shapes: Vec<Node> = element_children(geometry).filter(known).collect();
    if tag == "collision" {
        if let Some(other) = element_children(geometry).find(|n| !known(n)) {
            return Err(ctx.invalid(
                other,
                format!("{owner} <{tag}> <geometry>"),
                format!(
                    "unknown shape <{}> (expected box, cylinder, sphere, capsule or mesh)",
                    other.tag_name().name()
                ),
            ));
        }
    }
    let [shape] = shapes[..] else {
        return Err(ctx.invalid(
            geometry,
            format!("{owner} <{tag}> <geometry>"),
            format!("expected exactly one shape element, found {}", shapes.len()),
        ));
    };
    let kind = Num::Positive;
    match shape.tag_name().name() {
        "box" => check_numbers(ctx, shape, owner, "size", 3, kind, true),
        "sphere" => check_numbers(ctx, shape, owner, "radius", 1, kind, true),
        "cylinder" | "capsule" => {
            check_numbers(ctx, shape, owner, "radius", 1, kind, true)?;
            check_numbers(ctx, shape, owner, "length", 1, kind, true)
        }
        _ => {
            if shape.attribute("filename").is_none() {
                return Err(ctx.invalid(
                    shape,
                    format!("{owner} <mesh> filename"),
                    "missing required attribute filename",
                ));
            }
            check_numbers(ctx, shape, owner, "scale", 3, Num::Finite, false)
        }
    }
}

// ------------------------------------------------------------------------------------------------
// The robot model, read from the validated XML tree.

/// A shape in its own frame (URDF conventions: boxes centred, cylinders and capsules along z).
#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Box([Real; 3]),
    Sphere(Real),
    Cylinder {
        radius: Real,
        length: Real,
    },
    Capsule {
        radius: Real,
        length: Real,
    },
    /// A `<mesh>` as written, not yet read: its `filename`, its `scale`, and the byte offset of
    /// the element in the URDF (for error locations).
    Mesh {
        filename: String,
        scale: [Real; 3],
        at: usize,
    },
    /// A mesh once read: its vertices, scaled, in the geometry's frame. Its convex hull stands for
    /// it, which is exact for the planar outline (the hull of the projected vertices).
    Hull(std::sync::Arc<Vec<Point3<Real>>>),
}

/// One `<collision>` or `<visual>`: its origin in the link frame and its shape.
struct Geom {
    origin: Isometry3<Real>,
    shape: Shape,
}

struct LinkM<'a, 'i> {
    name: &'a str,
    node: Node<'a, 'i>,
    collisions: Vec<Geom>,
    /// Visual geometry that parses (only used, and then validated, without any collision).
    visuals: Vec<Geom>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum JointKind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
    Spherical,
}

struct JointM<'a, 'i> {
    name: &'a str,
    node: Node<'a, 'i>,
    kind: JointKind,
    parent: &'a str,
    child: &'a str,
    origin: Isometry3<Real>,
    /// The axis in the joint frame, not normalised (`1 0 0` when absent, as URDF says).
    axis: Vector3<Real>,
    /// `<limit>` lower and upper as written (URDF reads a missing bound as 0).
    lower: Option<Real>,
    upper: Option<Real>,
}

fn numbers(node: Node, attr: &str) -> Option<Vec<Real>> {
    node.attribute(attr).map(|v| v.split_whitespace().map(|t| t.parse::<Real>().unwrap_or(Real::NAN)).collect())
}

fn vec3(node: Node, attr: &str, default: [Real; 3]) -> [Real; 3] {
    match numbers(node, attr).as_deref() {
        Some(&[a, b, c]) => [a, b, c],
        _ => default,
    }
}

/// An `<origin>` (xyz, then rpy as fixed-axis roll, pitch, yaw; or `quat_xyzw`).
fn origin_of(parent: Node) -> Isometry3<Real> {
    let Some(o) = element_children(parent).find(|c| c.has_tag_name("origin")) else {
        return Isometry3::identity();
    };
    let [x, y, z] = vec3(o, "xyz", [0.0; 3]);
    let rotation = match numbers(o, "quat_xyzw").as_deref() {
        Some(&[qx, qy, qz, qw]) if (qx * qx + qy * qy + qz * qz + qw * qw) > 0.0 => {
            UnitQuaternion::from_quaternion(Quaternion::new(qw, qx, qy, qz))
        }
        _ => {
            let [roll, pitch, yaw] = vec3(o, "rpy", [0.0; 3]);
            // nalgebra applies roll about X, then pitch about Y, then yaw about Z, all about
            // fixed axes: R = Rz(yaw)·Ry(pitch)·Rx(roll), exactly URDF's rpy.
            UnitQuaternion::from_euler_angles(roll, pitch, yaw)
        }
    };
    Isometry3::from_parts(Translation3::new(x, y, z), rotation)
}

/// The shape of a `<collision>` or `<visual>`, if it has exactly one known shape element.
fn geom_of(part: Node) -> Option<Geom> {
    let geometry = element_children(part).find(|c| c.has_tag_name("geometry"))?;
    let shapes: Vec<Node> = element_children(geometry)
        .filter(|n| matches!(n.tag_name().name(), "box" | "sphere" | "cylinder" | "capsule" | "mesh"))
        .collect();
    let [s] = shapes[..] else { return None };
    let one = |attr: &str| numbers(s, attr).and_then(|v| (v.len() == 1).then(|| v[0]));
    let shape = match s.tag_name().name() {
        "box" => Shape::Box(vec3(s, "size", [Real::NAN; 3])),
        "sphere" => Shape::Sphere(one("radius")?),
        "cylinder" => Shape::Cylinder { radius: one("radius")?, length: one("length")? },
        "capsule" => Shape::Capsule { radius: one("radius")?, length: one("length")? },
        _ => Shape::Mesh {
            filename: s.attribute("filename")?.to_string(),
            scale: vec3(s, "scale", [1.0; 3]),
            at: s.range().start,
        },
    };
    Some(Geom { origin: origin_of(part), shape })
}

struct Model<'a, 'i> {
    links: Vec<LinkM<'a, 'i>>,
    joints: Vec<JointM<'a, 'i>>,
}

impl<'a, 'i> Model<'a, 'i> {
    /// Reads links and joints from a tree that [`validate`] accepted.
    fn new(root: Node<'a, 'i>) -> Result<Self> {
        let mut links = Vec::new();
        let mut joints = Vec::new();
        for node in element_children(root) {
            match node.tag_name().name() {
                "link" => {
                    let parts = |tag: &str| {
                        element_children(node).filter(|c| c.has_tag_name(tag)).filter_map(geom_of).collect::<Vec<_>>()
                    };
                    links.push(LinkM {
                        name: node.attribute("name").unwrap_or_default(),
                        node,
                        collisions: parts("collision"),
                        visuals: parts("visual"),
                    });
                }
                "joint" => {
                    let kind = match node.attribute("type").unwrap_or_default() {
                        "revolute" => JointKind::Revolute,
                        "continuous" => JointKind::Continuous,
                        "prismatic" => JointKind::Prismatic,
                        "fixed" => JointKind::Fixed,
                        "floating" => JointKind::Floating,
                        "planar" => JointKind::Planar,
                        _ => JointKind::Spherical,
                    };
                    let end = |tag: &str| {
                        element_children(node)
                            .find(|c| c.has_tag_name(tag))
                            .and_then(|c| c.attribute("link"))
                            .unwrap_or_default()
                    };
                    let axis = element_children(node)
                        .find(|c| c.has_tag_name("axis"))
                        .map_or([1.0, 0.0, 0.0], |a| vec3(a, "xyz", [1.0, 0.0, 0.0]));
                    let limit = element_children(node).find(|c| c.has_tag_name("limit"));
                    let bound = |attr: &str| limit.and_then(|l| numbers(l, attr)).and_then(|v| v.first().copied());
                    joints.push(JointM {
                        name: node.attribute("name").unwrap_or_default(),
                        node,
                        kind,
                        parent: end("parent"),
                        child: end("child"),
                        origin: origin_of(node),
                        axis: Vector3::from(axis),
                        lower: bound("lower"),
                        upper: bound("upper"),
                    });
                }
                _ => {}
            }
        }
        Ok(Model { links, joints })
    }
}

// ------------------------------------------------------------------------------------------------
// The kinematic tree at zero joint positions.

struct Tree<'a> {
    /// Link index by name.
    index: HashMap<&'a str, usize>,
    /// Index of the root link.
    root: usize,
    /// Each link's frame in the root frame.
    link_frame: Vec<Isometry3<Real>>,
    /// Each joint's frame (its origin composed from the root) in the root frame.
    joint_frame: Vec<Isometry3<Real>>,
    /// Each link's parent joint.
    parent_joint: Vec<Option<usize>>,
    /// Each link's child joints.
    child_joints: Vec<Vec<usize>>,
    /// Each joint's parent link.
    joint_parent: Vec<usize>,
    /// Each joint's child link.
    joint_child: Vec<usize>,
}

impl<'a> Tree<'a> {
    fn new(ctx: &Ctx, model: &Model<'a, '_>) -> Result<Tree<'a>> {
        let mut index = HashMap::new();
        for (i, link) in model.links.iter().enumerate() {
            if index.insert(link.name, i).is_some() {
                return Err(ctx.invalid(link.node, format!("link '{}'", link.name), "duplicate link name"));
            }
        }
        let n = model.links.len();
        let mut parent_joint = vec![None; n];
        let mut child_joints = vec![Vec::new(); n];
        let mut joint_parent = Vec::with_capacity(model.joints.len());
        let mut joint_child = Vec::with_capacity(model.joints.len());
        let mut joint_names = HashMap::new();
        for (j, joint) in model.joints.iter().enumerate() {
            let item = format!("joint '{}'", joint.name);
            if joint_names.insert(joint.name, j).is_some() {
                return Err(ctx.invalid(joint.node, item, "duplicate joint name"));
            }
            let lookup = |end: &str, name: &str| {
                index.get(name).copied().ok_or_else(|| {
                    ctx.invalid(joint.node, format!("{item} <{end}>"), format!("no link named '{name}'"))
                })
            };
            let parent = lookup("parent", joint.parent)?;
            let child = lookup("child", joint.child)?;
            if let Some(other) = parent_joint[child] {
                let other: &JointM = &model.joints[other];
                return Err(ctx.invalid(
                    joint.node,
                    item,
                    format!(
                        "link '{}' is already the child of joint '{}'; a link has one parent",
                        joint.child, other.name
                    ),
                ));
            }
            parent_joint[child] = Some(j);
            child_joints[parent].push(j);
            joint_parent.push(parent);
            joint_child.push(child);
        }
        let roots: Vec<usize> = (0..n).filter(|&i| parent_joint[i].is_none()).collect();
        let root = match roots[..] {
            [root] => root,
            [] => {
                return Err(ctx.invalid(
                    ctx.doc.root_element(),
                    "robot",
                    "no root link: every link is a joint's child, so the joints form a cycle",
                ))
            }
            _ => {
                let names: Vec<String> = roots.iter().map(|&i| format!("'{}'", model.links[i].name)).collect();
                return Err(ctx.invalid(
                    model.links[roots[1]].node,
                    "robot",
                    format!("several root links ({}): every link but one must be a joint's child", names.join(", ")),
                ));
            }
        };
        let mut link_frame = vec![Isometry3::identity(); n];
        let mut joint_frame = vec![Isometry3::identity(); model.joints.len()];
        let mut reached = vec![false; n];
        reached[root] = true;
        let mut stack = vec![root];
        while let Some(link) = stack.pop() {
            for &j in &child_joints[link] {
                let child = joint_child[j];
                // A link has at most one parent, so a link is reached at most once.
                joint_frame[j] = link_frame[link] * model.joints[j].origin;
                let far = joint_frame[j].translation.vector.amax();
                if !(far <= MAX_ROBOT_EXTENT) {
                    let joint = &model.joints[j];
                    return Err(ctx.invalid(
                        joint.node,
                        format!("joint '{}' <origin>", joint.name),
                        format!(
                            "places link '{}' {:e} m from the root link: no part of a robot may be more \
                             than {MAX_ROBOT_EXTENT:e} m away",
                            joint.child, far
                        ),
                    ));
                }
                link_frame[child] = joint_frame[j];
                reached[child] = true;
                stack.push(child);
            }
        }
        if let Some(lost) = (0..n).find(|&i| !reached[i]) {
            let link = &model.links[lost];
            return Err(ctx.invalid(
                link.node,
                format!("link '{}'", link.name),
                format!("not connected to the root link '{}': its joints form a cycle", model.links[root].name),
            ));
        }
        Ok(Tree { index, root, link_frame, joint_frame, parent_joint, child_joints, joint_parent, joint_child })
    }

    /// The joints above joint `j`, nearest first.
    fn ancestors(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(self.parent_joint[self.joint_parent[j]], |&a| self.parent_joint[self.joint_parent[a]])
    }

    /// Links in the subtree of `link`, itself included.
    fn subtree(&self, link: usize) -> Vec<usize> {
        let mut out = vec![link];
        let mut i = 0;
        while i < out.len() {
            out.extend(self.child_joints[out[i]].iter().map(|&j| self.joint_child[j]));
            i += 1;
        }
        out
    }
}

// ------------------------------------------------------------------------------------------------
// Footprint.

/// A shape placed in the root frame at rest, with the link it came from.
#[derive(Clone)]
struct Solid {
    frame: Isometry3<Real>,
    shape: Shape,
    link: usize,
}

/// What a subtree contributes: shapes still in 3D, and outlines already swept in the plane.
#[derive(Default)]
struct Collected {
    solids: Vec<Solid>,
    flat: Vec<(FootprintShape, usize)>,
}

struct Builder<'m, 'a, 'i, 'c, 'p> {
    ctx: &'c Ctx<'p, 'i>,
    model: &'m Model<'a, 'i>,
    tree: &'m Tree<'a>,
    ignore: &'m [(usize, String)],
    options: &'m UrdfOptions,
    /// Meshes read so far, by file, unscaled: a wheel mesh used four times is read once.
    meshes: std::cell::RefCell<HashMap<PathBuf, std::sync::Arc<Vec<Point3<Real>>>>>,
    visual: bool,
    /// How each link with geometry counts, by link index.
    how: Vec<Option<String>>,
    excluded: Vec<(String, String)>,
}

impl Builder<'_, '_, '_, '_, '_> {
    fn geoms(&self, l: usize) -> &[Geom] {
        let link = &self.model.links[l];
        if self.visual {
            &link.visuals
        } else {
            &link.collisions
        }
    }

    fn collect(&mut self, l: usize) -> Result<Collected> {
        let mut out = Collected::default();
        for g in self.geoms(l) {
            let shape = match &g.shape {
                Shape::Mesh { filename, scale, at } => self.read_mesh(l, filename, *scale, *at)?,
                other => other.clone(),
            };
            let frame = self.tree.link_frame[l] * g.origin;
            let far = frame.translation.vector.amax();
            if !(far <= MAX_ROBOT_EXTENT) {
                let link = &self.model.links[l];
                return Err(self.ctx.invalid(
                    link.node,
                    format!("link '{}' collision <origin>", link.name),
                    format!(
                        "places geometry {far:e} m from the root link: no part of a robot may be more than \
                         {MAX_ROBOT_EXTENT:e} m away"
                    ),
                ));
            }
            out.solids.push(Solid { frame, shape, link: l });
        }
        if !out.solids.is_empty() && self.how[l].is_none() {
            self.how[l] = Some("fixed".into());
        }
        for &j in &self.tree.child_joints[l].clone() {
            let c = self.tree.joint_child[j];
            if let Some((_, why)) = self.ignore.iter().find(|(i, _)| *i == c) {
                self.excluded.push((self.model.links[c].name.to_string(), why.clone()));
                continue;
            }
            let sub = self.collect(c)?;
            if sub.solids.is_empty() && sub.flat.is_empty() {
                continue;
            }
            let model = self.model;
            let joint = &model.joints[j];
            match joint.kind {
                JointKind::Fixed => {
                    out.solids.extend(sub.solids);
                    out.flat.extend(sub.flat);
                }
                JointKind::Revolute | JointKind::Continuous => {
                    let sub = self.rotate(j, sub)?;
                    out.solids.extend(sub.solids);
                    out.flat.extend(sub.flat);
                }
                other => return Err(self.moves(j, &format!("{other:?}").to_lowercase(), "")),
            }
        }
        Ok(out)
    }

    /// Reads the mesh `filename` of link `l` (see [`mesh_candidates`]) as its vertices times
    /// `scale`. `at` is the byte offset of the `<mesh>` element, for the error location.
    fn read_mesh(&self, l: usize, filename: &str, scale: [Real; 3], at: usize) -> Result<Shape> {
        let link = self.model.links[l].name;
        let what = if self.visual { "visual" } else { "collision" };
        let pos = self.ctx.doc.text_pos_at(at);
        let error = |message: String| Error::Invalid {
            path: self.ctx.path.to_path_buf(),
            location: Some(Location { line: pos.row as usize, column: pos.col as usize }),
            item: format!("link '{link}' {what} mesh '{filename}'"),
            message,
        };
        let hint = |package: Option<&str>| {
            let package = package.map(|p| format!("--package-path {p}=DIR, ")).unwrap_or_default();
            let ignore = if l != self.tree.root {
                format!(", or leave the link out of the footprint with --ignore-link {link}")
            } else {
                String::new()
            };
            format!("point at the file with {package}a path relative to the URDF or file:///absolute/path{ignore}")
        };
        let (package, candidates) = mesh_candidates(filename, self.ctx.path, self.options).map_err(error)?;
        let Some(file) = candidates.iter().find(|c| c.is_file()) else {
            let tried = if candidates.is_empty() {
                format!(
                    "package '{}' is not on --package-path, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH",
                    package.unwrap_or_default()
                )
            } else {
                let list: Vec<String> = candidates.iter().map(|c| c.display().to_string()).collect();
                format!("no such file; tried {}", list.join(", "))
            };
            return Err(error(format!("{tried}; {}", hint(package))));
        };
        let cached = self.meshes.borrow().get(file).cloned();
        let vertices = match cached {
            Some(v) => v,
            None => {
                let v = std::sync::Arc::new(self.read_vertices(file, &error)?);
                self.meshes.borrow_mut().insert(file.clone(), v.clone());
                v
            }
        };
        let points = vertices.iter().map(|v| Point3::new(scale[0] * v.x, scale[1] * v.y, scale[2] * v.z)).collect();
        Ok(Shape::Hull(std::sync::Arc::new(points)))
    }

    /// The vertices of mesh `file`, checked against the caps; `error` makes the message.
    fn read_vertices(&self, file: &Path, error: &dyn Fn(String) -> Error) -> Result<Vec<Point3<Real>>> {
        let shown = file.display();
        let read_error = |e: std::io::Error| error(format!("cannot read {shown}: {e}"));
        let handle = std::fs::File::open(file).map_err(read_error)?;
        let too_big = || error(format!("{shown} is larger than {} MiB: refused", MAX_MESH_BYTES >> 20));
        if handle.metadata().map_err(read_error)?.len() > MAX_MESH_BYTES {
            return Err(too_big());
        }
        let mut bytes = Vec::new();
        handle.take(MAX_MESH_BYTES + 1).read_to_end(&mut bytes).map_err(read_error)?;
        if bytes.len() as u64 > MAX_MESH_BYTES {
            return Err(too_big());
        }
        // An OBJ's material library is not needed for the outline, so nothing but the mesh is read.
        let loader = mesh_loader::Loader::default()
            .custom_reader(|_| Err(std::io::Error::new(std::io::ErrorKind::Unsupported, "materials are not read")));
        let scene = loader.load_from_slice(&bytes, file).map_err(|e| {
            if e.kind() == std::io::ErrorKind::Unsupported {
                // mesh-loader's own message here lacks the file name.
                error(format!("{shown} is not an STL, OBJ or COLLADA file (by its extension or its first bytes)"))
            } else {
                error(format!("{shown} cannot be read as an STL, OBJ or COLLADA mesh: {e}"))
            }
        })?;
        let count: usize = scene.meshes.iter().map(|m| m.vertices.len()).sum();
        if count > MAX_MESH_VERTICES {
            return Err(error(format!(
                "{shown} has {count} vertices, more than the {MAX_MESH_VERTICES} a mesh may have"
            )));
        }
        if count == 0 {
            return Err(error(format!("{shown} has no vertices")));
        }
        let mut points = Vec::with_capacity(count);
        for v in scene.meshes.iter().flat_map(|m| &m.vertices) {
            if !v.iter().all(|c| c.is_finite()) {
                return Err(error(format!("{shown} has a vertex that is not finite: {v:?}")));
            }
            // f32 to f64 is exact: the hull is of the vertices exactly as the file stores them.
            points.push(Point3::new(v[0] as Real, v[1] as Real, v[2] as Real));
        }
        Ok(points)
    }

    /// The error for a link whose outline would move with joint `j`.
    fn moves(&self, j: usize, kind: &str, why: &str) -> Error {
        let joint = &self.model.joints[j];
        let child = joint.child;
        self.ctx.invalid(
            joint.node,
            format!("joint '{}'", joint.name),
            format!(
                "the {kind} joint moves link '{child}'{why}, so the robot's outline is not fixed; \
                 leave the link out of the footprint with --ignore-link {child} \
                 (or <planner><ignore_link name=\"{child}\"/></planner>), or make the joint fixed"
            ),
        )
    }

    /// What the subtree below revolute or continuous joint `j` covers as the joint turns.
    fn rotate(&mut self, j: usize, sub: Collected) -> Result<Collected> {
        let model = self.model;
        let joint = &model.joints[j];
        let norm = joint.axis.norm();
        if !(norm > 1e-12) {
            return Err(self.ctx.invalid(joint.node, format!("joint '{}' <axis>", joint.name), "zero axis"));
        }
        let frame = self.tree.joint_frame[j];
        let a = frame.rotation * (joint.axis / norm);
        let o = frame.translation.vector;
        let full_turn = joint.kind == JointKind::Continuous
            || matches!((joint.lower, joint.upper), (Some(lo), Some(hi)) if hi - lo >= TAU);
        let tilt = a.x.hypot(a.y);
        let mut links: Vec<usize> = sub.solids.iter().map(|s| s.link).chain(sub.flat.iter().map(|f| f.1)).collect();
        links.sort_unstable();
        links.dedup();
        if tilt <= VERTICAL_SWEEP_TILT {
            // A turn about a (nearly) vertical axis: the outline rotates in the plane about the
            // joint. An axis tilted by α = asin(tilt) from the vertical turns each point p at most
            // 2·sin(α/2)·2·|p − o| ≤ 2α·|p − o| away from where the vertical turn puts it.
            if tilt > 0.0 && !sub.flat.is_empty() {
                // Outlines swept already carry no height, so only an exact axis can turn them.
                return Err(self.moves(j, "tilted", " together with outlines swept by joints below it"));
            }
            let mut grow: Real = 0.0;
            let mut pieces: Vec<(FootprintShape, usize)> = sub.flat;
            for s in &sub.solids {
                let reach = (s.frame.translation.vector - o).norm() + bounding_radius(&s.shape);
                // asin(t) ≤ 1.0001·t for t ≤ 1e-3.
                grow = grow.max(2.0 * reach * 1.0001 * tilt);
                let mut projected = Vec::new();
                project_shape(self.ctx.path, self.model.links[s.link].name, &s.frame, &s.shape, &mut projected)?;
                pieces.extend(projected.into_iter().map(|p| (p, s.link)));
            }
            let pivot = [o.x, o.y];
            let how = if full_turn {
                format!("swept through a full turn of joint '{}'", joint.name)
            } else {
                let (Some(lo), Some(hi)) = (joint.lower, joint.upper) else {
                    return Err(self.ctx.invalid(
                        joint.node,
                        format!("joint '{}' <limit>", joint.name),
                        "a revolute joint that turns geometry needs <limit lower=\"..\" upper=\"..\"/>: its \
                         swept outline is part of the footprint",
                    ));
                };
                if !(lo <= hi) {
                    return Err(self.ctx.invalid(
                        joint.node,
                        format!("joint '{}' <limit>", joint.name),
                        format!("lower {lo} is above upper {hi}"),
                    ));
                }
                format!("swept through joint '{}' [{lo}, {hi}] rad", joint.name)
            };
            let out = pieces
                .into_iter()
                .map(|(p, l)| {
                    let swept = match (full_turn, joint.lower, joint.upper) {
                        // A turn by θ about a downward axis is a turn by −θ in the plane.
                        (false, Some(lo), Some(hi)) if a.z < 0.0 => sweep(&p, pivot, -hi, -lo, grow),
                        (false, Some(lo), Some(hi)) => sweep(&p, pivot, lo, hi, grow),
                        _ => {
                            let reach = match &p {
                                FootprintShape::Disc { center, radius } => {
                                    (center[0] - pivot[0]).hypot(center[1] - pivot[1]) + radius
                                }
                                other => other
                                    .outline()
                                    .iter()
                                    .map(|v| (v[0] - pivot[0]).hypot(v[1] - pivot[1]))
                                    .fold(0.0, Real::max),
                            };
                            FootprintShape::Disc { center: pivot, radius: reach + grow }
                        }
                    };
                    (swept, l)
                })
                .collect();
            for l in links {
                self.how[l] = Some(how.clone());
            }
            return Ok(Collected { solids: Vec::new(), flat: out });
        }
        // Any other axis: every shape must be round about it (a wheel on its axle).
        if let Some((_, l)) = sub.flat.first() {
            return Err(self.moves(
                j,
                "revolute",
                &format!(" (and link '{}', swept by a joint below it, would tilt)", self.model.links[*l].name),
            ));
        }
        let mut solids = Vec::new();
        for s in &sub.solids {
            let (radius, lo, hi) = spin_envelope(s, o, a);
            let own = match &s.shape {
                Shape::Sphere(r) | Shape::Cylinder { radius: r, .. } | Shape::Capsule { radius: r, .. } => Some(*r),
                Shape::Hull(points) => Some(hull_inradius(s, points, o, a)),
                _ => None,
            };
            if !own.is_some_and(|r| radius - r <= SPIN_TOLERANCE) {
                let name = self.model.links[s.link].name;
                return Err(self.moves(
                    j,
                    &format!("{:?}", joint.kind).to_lowercase(),
                    &format!(
                        " and the outline of link '{name}' would change as it turns (it is not a cylinder, \
                         sphere or round mesh centred on the joint axis, within {SPIN_TOLERANCE} m)"
                    ),
                ));
            }
            let rotation = UnitQuaternion::rotation_between(&Vector3::z(), &a)
                .unwrap_or_else(|| UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI));
            let center = o + a * ((lo + hi) / 2.0);
            solids.push(Solid {
                frame: Isometry3::from_parts(Translation3::from(center), rotation),
                shape: Shape::Cylinder { radius, length: hi - lo },
                link: s.link,
            });
        }
        for l in links {
            if self.how[l].as_deref().is_none_or(|h| h == "fixed") {
                self.how[l] = Some(format!("spins on joint '{}' (same outline at every angle)", joint.name));
            }
        }
        Ok(Collected { solids, flat: Vec::new() })
    }
}

/// Half the vertical extent of a shape placed at `frame`, m (exact for boxes, cylinders,
/// capsules and spheres).
fn z_half_extent(frame: &Isometry3<Real>, shape: &Shape) -> Real {
    let col = |k: usize| (frame.rotation * Vector3::ith(k, 1.0)).z.abs();
    match *shape {
        Shape::Box(s) => (0..3).map(|k| col(k) * s[k] / 2.0).sum(),
        Shape::Sphere(r) => r,
        Shape::Cylinder { radius, length } => col(2) * length / 2.0 + radius * (1.0 - col(2) * col(2)).max(0.0).sqrt(),
        Shape::Capsule { radius, length } => col(2) * length / 2.0 + radius,
        // Unread meshes are only asked for by the steering search, which looks for cylinders.
        Shape::Mesh { .. } => 0.0,
        Shape::Hull(ref points) => points.iter().map(|p| (frame.rotation * p.coords).z.abs()).fold(0.0, Real::max),
    }
}

/// Radius of a sphere about the shape's origin that contains it, m.
fn bounding_radius(shape: &Shape) -> Real {
    match *shape {
        Shape::Box(s) => (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt() / 2.0,
        Shape::Sphere(r) => r,
        Shape::Cylinder { radius, length } => radius.hypot(length / 2.0),
        Shape::Capsule { radius, length } => radius + length / 2.0,
        Shape::Mesh { .. } => Real::INFINITY,
        Shape::Hull(ref points) => points.iter().map(|p| p.coords.norm()).fold(0.0, Real::max),
    }
}

/// The cylinder coaxial with the line through `o` along unit `a` that contains the solid at every
/// angle about that line: (radius, lowest and highest axial coordinate from `o`). Exact for a box
/// (its corners), and for a cylinder, capsule or sphere centred on the line and aligned with it;
/// a bound by the triangle inequality otherwise.
fn spin_envelope(s: &Solid, o: Vector3<Real>, a: Vector3<Real>) -> (Real, Real, Real) {
    let c = s.frame.translation.vector - o;
    let perp = |v: Vector3<Real>| v - a * v.dot(&a);
    let d = perp(c).norm();
    let t = c.dot(&a);
    let u = s.frame.rotation * Vector3::z();
    let (ua, pu) = (u.dot(&a).abs(), perp(u).norm());
    match s.shape {
        Shape::Box(size) => {
            let (mut r, mut lo, mut hi): (Real, Real, Real) = (0.0, Real::INFINITY, Real::NEG_INFINITY);
            for sx in [-0.5, 0.5] {
                for sy in [-0.5, 0.5] {
                    for sz in [-0.5, 0.5] {
                        let p = s.frame * Point3::new(sx * size[0], sy * size[1], sz * size[2]) - Point3::from(o);
                        r = r.max(perp(p).norm());
                        lo = lo.min(p.dot(&a));
                        hi = hi.max(p.dot(&a));
                    }
                }
            }
            (r, lo, hi)
        }
        Shape::Sphere(r) => (d + r, t - r, t + r),
        Shape::Cylinder { radius, length } => {
            let half = length / 2.0 * ua + radius * pu;
            (d + length / 2.0 * pu + radius, t - half, t + half)
        }
        Shape::Capsule { radius, length } => {
            let half = length / 2.0 * ua + radius;
            (d + length / 2.0 * pu + radius, t - half, t + half)
        }
        Shape::Mesh { .. } => (Real::INFINITY, Real::NEG_INFINITY, Real::INFINITY),
        Shape::Hull(ref points) => {
            let (mut r, mut lo, mut hi): (Real, Real, Real) = (0.0, Real::INFINITY, Real::NEG_INFINITY);
            for p in points.iter() {
                let p = s.frame * p - Point3::from(o);
                r = r.max(perp(p).norm());
                lo = lo.min(p.dot(&a));
                hi = hi.max(p.dot(&a));
            }
            (r, lo, hi)
        }
    }
}

/// How round a mesh is about the line through `o` along unit `a`: the radius of the largest disc
/// about the line inside the hull of the mesh projected along the line, m (0 or negative when the
/// line misses the hull). A wheel mesh is accepted when the spin envelope exceeds this by at most
/// [`SPIN_TOLERANCE`]: a 32-sided wheel of radius 0.1 m passes (0.48 mm), a 16-sided one of
/// radius 0.165 m does not (3.2 mm).
fn hull_inradius(s: &Solid, points: &[Point3<Real>], o: Vector3<Real>, a: Vector3<Real>) -> Real {
    let e1 = a.cross(&if a.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() }).normalize();
    let e2 = a.cross(&e1);
    let q: Vec<[Real; 2]> = points
        .iter()
        .map(|p| {
            let w = s.frame * p - Point3::from(o);
            [w.dot(&e1), w.dot(&e2)]
        })
        .collect();
    let hull = convex_hull(&q);
    if hull.len() < 3 {
        return Real::NEG_INFINITY;
    }
    // The hull is counter-clockwise, so the origin's distance inside edge (u, v) is
    // cross(v − u, −u) / |v − u|.
    (0..hull.len())
        .map(|i| {
            let (u, v) = (hull[i], hull[(i + 1) % hull.len()]);
            let d = [v[0] - u[0], v[1] - u[1]];
            (d[0] * -u[1] - d[1] * -u[0]) / d[0].hypot(d[1])
        })
        .fold(Real::INFINITY, Real::min)
}

/// A convex polygon containing every position of `piece` rotated about `pivot` by angles in
/// [lo, hi] (rad), grown by `grow` m. Each vertex's arc is covered by its end points and the
/// corners of the tangent lines at steps of at most π/16 (at radius ρ / cos(step/2)); discs are
/// first replaced by the 32-gon circumscribing them.
fn sweep(piece: &FootprintShape, pivot: [Real; 2], lo: Real, hi: Real, grow: Real) -> FootprintShape {
    let vertices = match piece {
        FootprintShape::Disc { center, radius } => {
            let rho = radius / (PI / 32.0).cos();
            (0..32)
                .map(|i| {
                    let t = i as Real * TAU / 32.0;
                    [center[0] + rho * t.cos(), center[1] + rho * t.sin()]
                })
                .collect()
        }
        other => other.outline(),
    };
    let steps = ((hi - lo) / (PI / 16.0)).ceil().max(1.0) as usize;
    let h = (hi - lo) / steps as Real;
    let scale = 1.0 / (h / 2.0).cos();
    let rot = |v: [Real; 2], angle: Real, k: Real| {
        let (s, c) = angle.sin_cos();
        let (x, y) = (v[0] - pivot[0], v[1] - pivot[1]);
        [pivot[0] + k * (c * x - s * y), pivot[1] + k * (s * x + c * y)]
    };
    let mut points = Vec::new();
    for &v in &vertices {
        points.push(rot(v, lo, 1.0));
        points.push(rot(v, hi, 1.0));
        for i in 0..steps {
            points.push(rot(v, lo + (i as Real + 0.5) * h, scale));
        }
    }
    if grow > 0.0 {
        // Each point becomes the octagon circumscribing a disc of radius `grow` about it.
        let rho = grow / (PI / 8.0).cos();
        points = points
            .iter()
            .flat_map(|p| {
                (0..8).map(move |i| {
                    let t = i as Real * PI / 4.0;
                    [p[0] + rho * t.cos(), p[1] + rho * t.sin()]
                })
            })
            .collect();
    }
    FootprintShape::ConvexPolygon { vertices: convex_hull(&points) }
}

/// The footprint of the whole robot at rest (see the module docs), as a report without the
/// curvature limit and name.
fn footprint(
    ctx: &Ctx,
    model: &Model,
    tree: &Tree,
    ignore: &[(usize, String)],
    options: &UrdfOptions,
    point: bool,
) -> Result<RobotReport> {
    let any_collision = model.links.iter().any(|l| !l.collisions.is_empty());
    let any_visual = model.links.iter().any(|l| l.node.children().any(|c| c.has_tag_name("visual")));
    let mut warnings = Vec::new();
    let visual = !any_collision && any_visual && !point;
    if visual {
        for link in &model.links {
            let owner = format!("link '{}'", link.name);
            for part in element_children(link.node).filter(|c| c.has_tag_name("visual")) {
                validate_geometry(ctx, part, &owner)?;
            }
        }
        warnings.push(format!(
            "{}: no link has <collision> geometry, so the footprint is made from the <visual> geometry",
            ctx.path.display()
        ));
    }
    let empty = |robot_footprint| RobotReport {
        robot: Robot {
            name: String::new(),
            footprint: robot_footprint,
            max_curvature: None,
            curvature_source: CurvatureSource::Unconstrained,
            capabilities: crate::robot::Capabilities::default(),
        },
        links: Vec::new(),
        excluded: Vec::new(),
        from_visual: false,
        warnings: Vec::new(),
    };
    if point || (!any_collision && !any_visual) {
        if !point {
            return Err(ctx.invalid(
                ctx.doc.root_element(),
                "robot",
                "no <collision> or <visual> geometry in any link, so the footprint is unknown; \
                 add collision geometry, or declare a point robot with <planner><point/></planner>",
            ));
        }
        let mut report = empty(Footprint::point());
        if any_collision || any_visual {
            report.warnings.push(format!(
                "{}: <planner><point/> makes this a point robot; its link geometry is not used",
                ctx.path.display()
            ));
        }
        return Ok(report);
    }
    let mut b = Builder {
        ctx,
        model,
        tree,
        ignore,
        options,
        meshes: Default::default(),
        visual,
        how: vec![None; model.links.len()],
        excluded: Vec::new(),
    };
    if let Some((_, why)) = ignore.iter().find(|(l, _)| *l == tree.root) {
        return Err(ctx.invalid(
            model.links[tree.root].node,
            format!("link '{}'", model.links[tree.root].name),
            format!("the root link cannot be left out ({why}): the footprint is in its frame"),
        ));
    }
    let collected = b.collect(tree.root)?;
    let mut pieces: Vec<(FootprintShape, usize)> = collected.flat;
    for s in &collected.solids {
        let mut projected = Vec::new();
        project_shape(ctx.path, model.links[s.link].name, &s.frame, &s.shape, &mut projected)?;
        pieces.extend(projected.into_iter().map(|p| (p, s.link)));
    }
    if pieces.is_empty() {
        return Err(ctx.invalid(
            ctx.doc.root_element(),
            "robot",
            "every link with geometry is excluded, so nothing is left of the footprint; \
             declare a point robot with <planner><point/></planner> if that is meant",
        ));
    }
    // Name the link (and the joint above it) of a piece parry cannot use.
    for (p, l) in &pieces {
        if Footprint::from_pieces(vec![p.clone()]).is_none() {
            let link = &model.links[*l];
            let above = tree.parent_joint[*l].map(|j| format!(" below joint '{}'", model.joints[j].name));
            return Err(ctx.invalid(
                link.node,
                format!("link '{}'{} footprint", link.name, above.unwrap_or_default()),
                format!("its projected geometry is degenerate: {p:?}"),
            ));
        }
    }
    let shapes: Vec<FootprintShape> = pieces.iter().map(|(p, _)| p.clone()).collect();
    let footprint = Footprint::from_pieces(shapes).ok_or_else(|| {
        ctx.invalid(ctx.doc.root_element(), "robot footprint", "the projected collision geometry is degenerate")
    })?;
    let mut report = empty(footprint);
    report.links = tree
        .subtree(tree.root)
        .into_iter()
        .filter_map(|l| b.how[l].clone().map(|h| (model.links[l].name.to_string(), h)))
        .collect();
    report.excluded = b.excluded;
    report.from_visual = visual;
    report.warnings = warnings;
    Ok(report)
}

/// Where the file of a `<mesh filename>` may be, in the order tried, and the package it names:
///
/// - `package://NAME/rest`: `DIR/rest` for each `--package-path NAME=DIR`
///   ([`UrdfOptions::package_paths`]), then `F/NAME/rest` for each folder F of
///   [`UrdfOptions::ros_package_path`], then `P/share/NAME/rest` for each prefix P of
///   [`UrdfOptions::ament_prefix_path`];
/// - `file:///abs/path`: that path;
/// - anything else without a scheme: the path itself, relative to the URDF's folder.
///
/// Other schemes (`http://`, `model://`) and a `package://` without a name or a path are errors.
fn mesh_candidates<'f>(
    filename: &'f str,
    urdf: &Path,
    options: &UrdfOptions,
) -> std::result::Result<(Option<&'f str>, Vec<PathBuf>), String> {
    if let Some(rest) = filename.strip_prefix("package://") {
        let Some((package, file)) = rest.split_once('/').filter(|(p, f)| !p.is_empty() && !f.is_empty()) else {
            return Err("a package:// filename needs a package name and a path: package://NAME/path".into());
        };
        let mut candidates: Vec<PathBuf> =
            options.package_paths.iter().filter(|(name, _)| name == package).map(|(_, dir)| dir.join(file)).collect();
        candidates.extend(options.ros_package_path.iter().map(|dir| dir.join(package).join(file)));
        candidates.extend(options.ament_prefix_path.iter().map(|p| p.join("share").join(package).join(file)));
        return Ok((Some(package), candidates));
    }
    let relative_to_urdf = |p: &str| urdf.parent().unwrap_or(Path::new("")).join(p);
    if let Some(rest) = filename.strip_prefix("file://") {
        if rest.is_empty() {
            return Err("a file:// filename needs a path: file:///absolute/path".into());
        }
        return Ok((None, vec![relative_to_urdf(rest)]));
    }
    if let Some((scheme, _)) = filename.split_once("://") {
        return Err(format!(
            "the {scheme}:// scheme is not supported (use package://, file:// or a path relative to the URDF)"
        ));
    }
    if filename.is_empty() {
        return Err("the filename is empty".into());
    }
    Ok((None, vec![relative_to_urdf(filename)]))
}

fn xy(p: &Point3<Real>) -> [Real; 2] {
    [p.x, p.y]
}

/// Yaw folded into (-π/2, π/2]: a rectangle is symmetric under a half turn.
fn fold_yaw(yaw: Real) -> Real {
    let mut y = yaw.rem_euclid(PI);
    if y > FRAC_PI_2 {
        y -= PI;
    }
    y
}

/// The exact bounding rectangle of `points`, with its length along the unit direction `u`.
fn bounding_rectangle(points: &[[Real; 2]], u: [Real; 2]) -> FootprintShape {
    let yaw = fold_yaw(u[1].atan2(u[0]));
    let (s, c) = yaw.sin_cos();
    let (mut lo, mut hi) = ([Real::INFINITY; 2], [Real::NEG_INFINITY; 2]);
    for p in points {
        let local = [c * p[0] + s * p[1], -s * p[0] + c * p[1]];
        for k in 0..2 {
            lo[k] = lo[k].min(local[k]);
            hi[k] = hi[k].max(local[k]);
        }
    }
    let (mu, mv) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
    FootprintShape::Rectangle { center: [c * mu - s * mv, s * mu + c * mv], size: [hi[0] - lo[0], hi[1] - lo[1]], yaw }
}

/// Appends the ground projection of one collision shape placed at `frame` (see the module docs).
fn project_shape(
    path: &Path,
    link: &str,
    frame: &Isometry3<Real>,
    geometry: &Shape,
    out: &mut Vec<FootprintShape>,
) -> Result<()> {
    let invalid = |what: &str| {
        Error::invalid(path, format!("link '{link}' collision"), format!("{what}: sizes must be positive and finite"))
    };
    let positive = |v: Real| v.is_finite() && v > 0.0;
    let center = [frame.translation.x, frame.translation.y];
    // The shape's local z axis in the root frame: the axis of cylinders and capsules.
    let axis = frame.rotation * Vector3::z();
    let axis_xy = axis.x.hypot(axis.y);
    match geometry {
        Shape::Box(size) => {
            if !size.iter().all(|&s| positive(s)) {
                return Err(invalid("box"));
            }
            let h = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
            let mut corners = Vec::with_capacity(8);
            for sx in [-1.0, 1.0] {
                for sy in [-1.0, 1.0] {
                    for sz in [-1.0, 1.0] {
                        corners.push(xy(&(frame * Point3::new(sx * h[0], sy * h[1], sz * h[2]))));
                    }
                }
            }
            let axes = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| frame.rotation * a);
            // With one box axis vertical the projection is a rectangle whose sides are the other
            // two axes, taken in cyclic order so an only-yawed box keeps its (x, y) size order.
            match (0..3).find(|&k| axes[k].x.hypot(axes[k].y) <= SNAP) {
                Some(k) => {
                    let side = axes[(k + 1) % 3];
                    let n = side.x.hypot(side.y);
                    out.push(bounding_rectangle(&corners, [side.x / n, side.y / n]));
                }
                None => out.push(FootprintShape::ConvexPolygon { vertices: convex_hull(&corners) }),
            }
        }
        Shape::Sphere(radius) => {
            if !positive(*radius) {
                return Err(invalid("sphere"));
            }
            out.push(FootprintShape::Disc { center, radius: *radius });
        }
        Shape::Cylinder { radius, length } => {
            let (r, len) = (*radius, *length);
            if !positive(r) || !positive(len) {
                return Err(invalid("cylinder"));
            }
            if axis_xy <= SNAP {
                // The end circles' centres project at most len/2·|axis_xy| from the centre.
                out.push(FootprintShape::Disc { center, radius: r + len / 2.0 * axis_xy });
            } else if axis.z.abs() <= SNAP {
                // Exact extents: 2r across the axis; along it the ends' centres span
                // len·|axis_xy| and each end circle projects to an ellipse of semi-axis r·|z|.
                let d = [axis.x / axis_xy, axis.y / axis_xy];
                let across = [-d[1], d[0]];
                let along = len * axis_xy + 2.0 * r * axis.z.abs();
                out.push(FootprintShape::Rectangle {
                    center,
                    size: [2.0 * r, along],
                    yaw: fold_yaw(across[1].atan2(across[0])),
                });
            } else {
                // Covering: each end circle is replaced by the 32-gon circumscribing it, whose
                // projection contains the circle's.
                let rho = r / (PI / CIRCLE_SAMPLES as Real).cos();
                let u = frame.rotation * Vector3::x();
                let v = frame.rotation * Vector3::y();
                let o = frame.translation.vector;
                let mut points = Vec::with_capacity(2 * CIRCLE_SAMPLES);
                for end in [-0.5, 0.5] {
                    for i in 0..CIRCLE_SAMPLES {
                        let a = i as Real * TAU / CIRCLE_SAMPLES as Real;
                        let p = o + axis * (end * len) + (u * a.cos() + v * a.sin()) * rho;
                        points.push([p.x, p.y]);
                    }
                }
                out.push(FootprintShape::ConvexPolygon { vertices: convex_hull(&points) });
            }
        }
        Shape::Capsule { radius, length } => {
            let (r, len) = (*radius, *length);
            if !positive(r) || !positive(len) {
                return Err(invalid("capsule"));
            }
            // The projection of a capsule is the projected axis segment swept by a disc of
            // radius r: a stadium, exactly a rectangle plus two end discs.
            let half = len / 2.0 * axis_xy;
            if axis_xy <= SNAP {
                out.push(FootprintShape::Disc { center, radius: r + half });
            } else {
                let d = [axis.x / axis_xy, axis.y / axis_xy];
                out.push(FootprintShape::Rectangle {
                    center,
                    size: [2.0 * half, 2.0 * r],
                    yaw: fold_yaw(d[1].atan2(d[0])),
                });
                for s in [-1.0, 1.0] {
                    out.push(FootprintShape::Disc {
                        center: [center[0] + s * half * d[0], center[1] + s * half * d[1]],
                        radius: r,
                    });
                }
            }
        }
        Shape::Mesh { filename, .. } => {
            // Meshes are read before they are projected; this is a bug if reached.
            return Err(Error::invalid(path, format!("link '{link}' mesh '{filename}'"), "internal: mesh not read"));
        }
        Shape::Hull(points) => {
            let projected: Vec<[Real; 2]> = points.iter().map(|p| xy(&(frame * p))).collect();
            out.push(FootprintShape::ConvexPolygon { vertices: convex_hull(&projected) });
        }
    }
    Ok(())
}

/// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
fn convex_hull(points: &[[Real; 2]]) -> Vec<[Real; 2]> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross =
        |o: [Real; 2], a: [Real; 2], b: [Real; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut hull: Vec<[Real; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[Real; 2]>> =
            if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
        for &q in iter {
            while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
                hull.pop();
            }
            hull.push(q);
        }
        // The last point of each chain is the first of the next.
        hull.pop();
    }
    hull
}

// ------------------------------------------------------------------------------------------------
// Curvature limit.

/// What the robot-level `<planner>` element says.
#[derive(Default)]
struct Planner<'a, 'i> {
    /// κ, 1/m, from `max_curvature` or `min_turning_radius`.
    limit: Option<Real>,
    /// `<ignore_link name=".."/>` elements.
    ignore_links: Vec<(Node<'a, 'i>, String)>,
    /// `<point/>`: a point robot.
    point: bool,
    /// `<reverse value=".."/>` and `<rotate_in_place value=".."/>`.
    capabilities: crate::robot::Capabilities,
}

/// Reads `<planner>`: `<max_curvature value=".."/>` (1/m) or `<min_turning_radius value=".."/>`
/// (m), `<ignore_link name=".."/>` (repeatable) and `<point/>`.
fn planner_element<'a, 'i>(ctx: &Ctx, root: Node<'a, 'i>) -> Result<Planner<'a, 'i>> {
    let planners: Vec<Node> = element_children(root).filter(|n| n.has_tag_name("planner")).collect();
    let mut out = Planner::default();
    let Some(&planner) = planners.first() else {
        return Ok(out);
    };
    if let Some(&second) = planners.get(1) {
        return Err(ctx.invalid(second, "planner", "more than one <planner> element"));
    }
    let mut found: Option<&str> = None;
    for c in element_children(planner) {
        let name = c.tag_name().name();
        let item = format!("planner/{name}");
        match name {
            "max_curvature" | "min_turning_radius" => {}
            "ignore_link" => {
                match c.attribute("name") {
                    Some(n) if !n.trim().is_empty() => out.ignore_links.push((c, n.to_string())),
                    _ => return Err(ctx.invalid(c, item, "missing name attribute (the link to leave out)")),
                }
                continue;
            }
            "point" => {
                out.point = true;
                continue;
            }
            "reverse" | "rotate_in_place" => {
                let flag = boolean_value(ctx, c, &item)?;
                if name == "reverse" {
                    out.capabilities.reverse = flag;
                } else {
                    out.capabilities.rotate_in_place = flag;
                }
                continue;
            }
            _ => {
                return Err(ctx.invalid(
                    c,
                    "planner",
                    format!(
                        "unknown element <{name}> (expected max_curvature, min_turning_radius, \
                         ignore_link, point, reverse or rotate_in_place)"
                    ),
                ))
            }
        }
        if let Some(first) = found {
            return Err(ctx.invalid(c, item, format!("planner/{first} is already given; give one curvature limit")));
        }
        let Some(text) = c.attribute("value") else {
            return Err(ctx.invalid(c, item, "missing value attribute"));
        };
        let value = text
            .trim()
            .parse::<Real>()
            .map_err(|_| ctx.invalid(c, &item, format!("value \"{text}\" is not a number")))?;
        let unit = if name == "max_curvature" { "1/m" } else { "m" };
        if !(value.is_finite() && value > 0.0) {
            return Err(ctx.invalid(c, item, format!("value {text} must be a positive finite number ({unit})")));
        }
        let kappa = if name == "max_curvature" { value } else { 1.0 / value };
        if !(MIN_CURVATURE..=MAX_CURVATURE).contains(&kappa) {
            let range = if name == "max_curvature" {
                format!("[{MIN_CURVATURE:e}, {MAX_CURVATURE:e}] 1/m")
            } else {
                format!("[{:e}, {:e}] m", 1.0 / MAX_CURVATURE, 1.0 / MIN_CURVATURE)
            };
            return Err(ctx.invalid(
                c,
                item,
                format!(
                    "value {text} is out of the supported range {range}; leave the limit out for a robot \
                     that is not curvature-limited"
                ),
            ));
        }
        found = Some(name);
        out.limit = Some(kappa);
    }
    if element_children(planner).next().is_none() {
        return Err(ctx.invalid(
            planner,
            "planner",
            "<planner> is empty: expected <max_curvature value=\"..\"/>, <min_turning_radius value=\"..\"/>, \
             <ignore_link name=\"..\"/> or <point/>",
        ));
    }
    Ok(out)
}

/// The `value` of a `<planner>` flag: `true` or `false` (as xacro writes them, also `1`/`0`
/// and any letter case).
fn boolean_value(ctx: &Ctx, c: Node, item: &str) -> Result<bool> {
    let Some(text) = c.attribute("value") else {
        return Err(ctx.invalid(c, item, "missing value attribute (true or false)"));
    };
    match text.trim().to_ascii_lowercase().as_str() {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        _ => Err(ctx.invalid(c, item, format!("value \"{text}\" is not true or false"))),
    }
}

/// Ackermann limit (κ, L, δ_max), or `None` without steering joints (see the module docs).
/// Vertical revolute joints that carry no wheel are reported in `warnings` when no limit results.
fn ackermann(ctx: &Ctx, model: &Model, tree: &Tree, warnings: &mut Vec<String>) -> Result<Option<(Real, Real, Real)>> {
    use JointKind::{Continuous, Revolute};
    let joints = &model.joints;
    let mut axes = Vec::with_capacity(joints.len());
    for (j, joint) in joints.iter().enumerate() {
        let a = joint.axis;
        let moving = matches!(joint.kind, Revolute | Continuous);
        let norm = a.norm();
        if moving && (norm.is_nan() || norm <= 1e-12) {
            return Err(ctx.invalid(joint.node, format!("joint '{}' <axis>", joint.name), "zero axis"));
        }
        // The axis is given in the joint frame, which is the child link's frame at zero position.
        axes.push(if moving { tree.joint_frame[j].rotation * (a / norm) } else { Vector3::zeros() });
    }
    let rotates = |j: usize| matches!(joints[j].kind, Revolute | Continuous);
    let vertical = |j: usize| rotates(j) && axes[j].z.abs() > STEERING_AXIS_MIN_Z;
    let full_turn = |j: usize| {
        joints[j].kind == Continuous
            || matches!((joints[j].lower, joints[j].upper), (Some(lo), Some(hi)) if hi - lo >= TAU)
    };
    let wheel = |j: usize| rotates(j) && full_turn(j) && axes[j].z.abs() <= WHEEL_AXIS_MAX_Z;
    // A link with a cylinder lying on its side (collision or visual): a wheel's shape.
    // A link with a cylinder lying on its side that reaches down to the robot's lowest point
    // (collision or visual): a wheel's shape, and not, say, a camera on a pan joint.
    let geoms = |l: usize| model.links[l].collisions.iter().chain(&model.links[l].visuals);
    let bottom = |l: usize, g: &Geom| {
        let frame = tree.link_frame[l] * g.origin;
        frame.translation.z - z_half_extent(&frame, &g.shape)
    };
    let lowest =
        (0..model.links.len()).flat_map(|l| geoms(l).map(move |g| bottom(l, g))).fold(Real::INFINITY, Real::min);
    let wheel_shape = |l: usize| {
        geoms(l).any(|g| {
            let Shape::Cylinder { radius, .. } = g.shape else { return false };
            let axis = (tree.link_frame[l] * g.origin).rotation * Vector3::z();
            axis.z.abs() <= WHEEL_AXIS_MAX_Z && bottom(l, g) <= lowest + 0.1 * radius
        })
    };
    let candidates: Vec<usize> = (0..joints.len()).filter(|&s| joints[s].kind == Revolute && vertical(s)).collect();
    let carries_wheel = |s: usize| {
        (0..joints.len()).any(|w| wheel(w) && tree.ancestors(w).any(|a| a == s))
            || tree.subtree(tree.joint_child[s]).into_iter().any(wheel_shape)
    };
    let steering: Vec<usize> = candidates.iter().copied().filter(|&s| carries_wheel(s)).collect();
    if steering.is_empty() {
        if !candidates.is_empty() {
            let names: Vec<String> = candidates.iter().map(|&s| format!("'{}'", joints[s].name)).collect();
            warnings.push(format!(
                "{}: joint{} {} turn{} about a vertical axis without carrying a wheel, so {} not taken for \
                 steering and the curvature is unconstrained; if the robot steers, give the limit with \
                 <planner><max_curvature value=\"..\"/></planner> (or --max-curvature)",
                ctx.path.display(),
                if names.len() == 1 { "" } else { "s" },
                names.join(", "),
                if names.len() == 1 { "s" } else { "" },
                if names.len() == 1 { "it is" } else { "they are" },
            ));
        }
        return Ok(None);
    }
    let mut delta_max = Real::INFINITY;
    for &s in &steering {
        delta_max = delta_max.min(steering_limit(ctx, joints[s].node, joints[s].name)?);
    }
    let rear: Vec<usize> = (0..joints.len()).filter(|&w| wheel(w) && !tree.ancestors(w).any(vertical)).collect();
    let names: Vec<String> = steering.iter().map(|&s| format!("'{}'", joints[s].name)).collect();
    let item = format!("steering joint{} {}", if names.len() == 1 { "" } else { "s" }, names.join(", "));
    let first = joints[steering[0]].node;
    if rear.is_empty() {
        return Err(ctx.invalid(
            first,
            item,
            "no fixed wheel joints (continuous joints with a horizontal axis that are not below a \
             steering or caster joint), so the wheelbase is unknown; set the limit with \
             <planner><max_curvature value=\"..\"/></planner>",
        ));
    }
    let mean_x = |js: &[usize]| js.iter().map(|&j| tree.joint_frame[j].translation.x).sum::<Real>() / js.len() as Real;
    let wheelbase = (mean_x(&steering) - mean_x(&rear)).abs();
    if wheelbase.is_nan() || wheelbase <= 1e-6 {
        return Err(ctx.invalid(
            first,
            item,
            format!(
                "wheelbase {wheelbase:.6} m: the steering joints must be in front of or behind the fixed \
                 wheels (along x in the root frame); set the limit with <planner><max_curvature value=\"..\"/></planner>"
            ),
        ));
    }
    let kappa = delta_max.tan() / wheelbase;
    if !(MIN_CURVATURE..=MAX_CURVATURE).contains(&kappa) {
        return Err(ctx.invalid(
            first,
            item,
            format!(
                "tan({delta_max}) / {wheelbase} m = {kappa:e} 1/m is out of the supported range \
                 [{MIN_CURVATURE:e}, {MAX_CURVATURE:e}] 1/m"
            ),
        ));
    }
    Ok(Some((kappa, wheelbase, delta_max)))
}

/// δ_max = min(|lower|, |upper|) of a steering joint, read from the XML because URDF parsers cannot
/// tell a missing `<limit>` from `lower="0" upper="0"`.
fn steering_limit(ctx: &Ctx, joint: Node, name: &str) -> Result<Real> {
    let item = format!("joint '{name}'");
    let set_explicitly = "or set the curvature limit with <planner><max_curvature value=\"..\"/></planner>";
    let Some(limit) = element_children(joint).find(|c| c.has_tag_name("limit")) else {
        return Err(ctx.invalid(
            joint,
            item,
            format!(
                "steering joint has no <limit>, so its steering angle is unknown (URDF parsers \
                 read 0/0); add <limit lower=\"..\" upper=\"..\" effort=\"..\" velocity=\"..\"/>, \
                 {set_explicitly}"
            ),
        ));
    };
    let bound = |attr: &str| -> Result<Real> {
        let text = limit.attribute(attr).ok_or_else(|| {
            ctx.invalid(
                limit,
                format!("{item} <limit> {attr}"),
                format!("steering joint limit has no {attr} bound; {set_explicitly}"),
            )
        })?;
        // Validated to be a number already; the fallback is unreachable.
        Ok(text.trim().parse::<Real>().unwrap_or(Real::NAN))
    };
    let (lower, upper) = (bound("lower")?, bound("upper")?);
    if lower == 0.0 || upper == 0.0 {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!(
                "zero steering limit (lower={lower}, upper={upper}): the robot could not turn \
                 both ways; {set_explicitly}"
            ),
        ));
    }
    if !(lower < 0.0 && upper > 0.0) {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!("steering limits must satisfy lower < 0 < upper, got lower={lower}, upper={upper}"),
        ));
    }
    let delta = (-lower).min(upper);
    if delta.is_nan() || delta >= MAX_STEERING {
        return Err(ctx.invalid(
            limit,
            format!("{item} <limit>"),
            format!(
                "steering limit {delta} rad is not below π/2 − 0.01 rad: tan δ → ∞ is not a \
                 physical steering angle (±1.57 is a common placeholder); give the real limit, \
                 {set_explicitly}"
            ),
        ));
    }
    Ok(delta)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "test.urdf";

    fn parse(text: &str) -> Result<Robot> {
        parse_robot(text, Path::new(FILE), &UrdfOptions::default())
    }

    fn robot(body: &str) -> String {
        format!("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n{body}\n</robot>\n")
    }

    /// A root link `base_link` with one collision element.
    fn one_collision(origin: &str, geometry: &str) -> String {
        robot(&format!(
            "<link name=\"base_link\"><collision><origin {origin}/>\
             <geometry>{geometry}</geometry></collision></link>"
        ))
    }

    fn pieces(text: &str) -> Vec<FootprintShape> {
        parse(text).unwrap().footprint.pieces().to_vec()
    }

    fn close(a: Real, b: Real, tol: Real) -> bool {
        (a - b).abs() <= tol
    }

    /// The outline's vertices sorted, to compare rectangles independently of (size, yaw) form.
    fn sorted_outline(shape: &FootprintShape) -> Vec<[Real; 2]> {
        let mut v = shape.outline();
        // Round away -0.0 vs 0.0 and 1e-17 noise before sorting.
        v.sort_by(|a, b| {
            let r = |x: Real| (x * 1e9).round();
            r(a[0]).total_cmp(&r(b[0])).then(r(a[1]).total_cmp(&r(b[1])))
        });
        v
    }

    fn assert_same_points(got: &[[Real; 2]], want: &[[Real; 2]], tol: Real) {
        assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!(close(g[0], w[0], tol) && close(g[1], w[1], tol), "{got:?} vs {want:?}");
        }
    }

    fn polygon_area(v: &[[Real; 2]]) -> Real {
        let n = v.len();
        (0..n).map(|i| v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1]).sum::<Real>() / 2.0
    }

    /// True when `p` is inside (or on) the CCW convex polygon, with slack `tol`.
    fn inside(poly: &[[Real; 2]], p: [Real; 2], tol: Real) -> bool {
        let n = poly.len();
        (0..n).all(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
            cross / ((b[0] - a[0]).hypot(b[1] - a[1])) >= -tol
        })
    }

    fn invalid_item(err: &Error) -> &str {
        match err {
            Error::Invalid { item, .. } => item,
            other => panic!("expected Error::Invalid, got {other:?}"),
        }
    }

    /// Asserts an `Invalid` error with a location whose item contains `item`, and whose message
    /// names the file and the item.
    fn assert_invalid(result: Result<Robot>, item: &str) -> Error {
        let err = result.unwrap_err();
        assert!(invalid_item(&err).contains(item), "{err:?}");
        assert!(matches!(err, Error::Invalid { location: Some(_), .. }), "{err:?}");
        let text = err.to_string();
        assert!(text.contains(FILE) && text.contains(item), "{text}");
        err
    }

    // --- frames --------------------------------------------------------------------------------

    #[test]
    fn rpy_is_fixed_axis_roll_pitch_yaw() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let xml = format!("<joint><origin xyz=\"1 2 3\" rpy=\"{r} {p} {y}\"/></joint>");
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let pose = origin_of(doc.root_element());
        let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), p);
        let rz = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), y);
        let want = rz * ry * rx;
        let got = pose.rotation.to_rotation_matrix();
        assert!((got.matrix() - want.matrix()).abs().max() < 1e-15);
        assert_eq!(pose.translation.vector, Vector3::new(1.0, 2.0, 3.0));
    }

    // --- footprint -------------------------------------------------------------------------------

    #[test]
    fn visual_geometry_is_used_without_collision_geometry_and_a_point_must_say_so() {
        let visual = robot(
            "<link name=\"base_link\"><visual><geometry><box size=\"1 0.5 1\"/>\
             <material name=\"m\"/></geometry></visual></link>",
        );
        let report = parse_robot_report(&visual, Path::new(FILE), &UrdfOptions::default()).unwrap();
        assert_eq!(
            report.robot.footprint.pieces(),
            [FootprintShape::Rectangle { center: [0.0, 0.0], size: [1.0, 0.5], yaw: 0.0 }]
        );
        assert!(report.from_visual);
        assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
        assert!(report.warnings[0].contains("<visual> geometry"), "{:?}", report.warnings);
        // A used visual is validated like a collision.
        let bad = visual.replace("1 0.5 1", "1 0 1");
        assert_invalid(parse(&bad), "link 'base_link' <box> size");
        // Neither collision nor visual geometry: an error unless <planner><point/>.
        let err = assert_invalid(parse(&robot("<link name=\"base_link\"/>")), "robot");
        assert!(err.to_string().contains("<planner><point/></planner>"), "{err}");
        let r = parse(&robot("<link name=\"base_link\"/><planner><point/><max_curvature value=\"1.0\"/></planner>"))
            .unwrap();
        assert!(r.footprint.is_point());
        assert!(r.footprint.pieces().is_empty());
        assert_eq!(r.max_curvature, Some(1.0));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
        assert_eq!(r.name, "r");
    }

    #[test]
    fn yawed_box_is_a_rectangle_at_its_yaw() {
        let p = pieces(&one_collision("xyz=\"0.1 0.2 0.3\" rpy=\"0 0 0.3\"", "<box size=\"0.6 0.4 0.2\"/>"));
        assert_eq!(p.len(), 1);
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.1, 1e-12) && close(center[1], 0.2, 1e-12), "{center:?}");
        assert!(close(size[0], 0.6, 1e-12) && close(size[1], 0.4, 1e-12), "{size:?}");
        assert!(close(yaw, 0.3, 1e-12), "{yaw}");
    }

    #[test]
    fn box_through_fixed_joints_composes_origins() {
        // base_link -> a (fixed, +1 m x, yaw 0.5) -> b (fixed, +0.5 m along a's x, yaw 0.25);
        // the collision origin adds 0.2 m along b's x.
        let p = pieces(&robot(
            "<link name=\"base_link\"/>\
             <link name=\"a\"/>\
             <link name=\"b\"><collision><origin xyz=\"0.2 0 0.1\"/>\
               <geometry><box size=\"0.4 0.2 0.1\"/></geometry></collision></link>\
             <joint name=\"ja\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"a\"/>\
               <origin xyz=\"1 0 0\" rpy=\"0 0 0.5\"/></joint>\
             <joint name=\"jb\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\
               <origin xyz=\"0.5 0 0\" rpy=\"0 0 0.25\"/></joint>",
        ));
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        let cx = 1.0 + 0.5 * 0.5f64.cos() + 0.2 * 0.75f64.cos();
        let cy = 0.5 * 0.5f64.sin() + 0.2 * 0.75f64.sin();
        assert!(close(center[0], cx, 1e-12) && close(center[1], cy, 1e-12), "{center:?}");
        assert!(close(size[0], 0.4, 1e-12) && close(size[1], 0.2, 1e-12), "{size:?}");
        assert!(close(yaw, 0.75, 1e-12), "{yaw}");
    }

    #[test]
    fn box_rolled_a_quarter_turn_is_a_rectangle_with_swapped_sides() {
        // Roll π/2: the box's y axis (2 m) becomes vertical, its z axis (3 m) lies along -y.
        let p = pieces(&one_collision("xyz=\"1 0 0\" rpy=\"1.5707963267948966 0 0\"", "<box size=\"1 2 3\"/>"));
        assert!(matches!(p[0], FootprintShape::Rectangle { .. }), "{p:?}");
        let want = [[0.5, -1.5], [0.5, 1.5], [1.5, -1.5], [1.5, 1.5]];
        assert_same_points(&sorted_outline(&p[0]), &want, 1e-12);
        // And pitched a quarter turn plus yawed: x vertical, y and z in the plane.
        let p = pieces(&one_collision("rpy=\"0 1.5707963267948966 0.4\"", "<box size=\"1 2 3\"/>"));
        let FootprintShape::Rectangle { size, .. } = p[0] else { panic!("{p:?}") };
        let mut s = size;
        s.sort_by(Real::total_cmp);
        assert!(close(s[0], 2.0, 1e-12) && close(s[1], 3.0, 1e-12), "{size:?}");
    }

    #[test]
    fn tilted_box_is_the_exact_hull_of_its_projected_corners() {
        let (sx, sy, sz): (Real, Real, Real) = (0.6, 0.4, 0.2);
        let (roll, pitch, yaw): (Real, Real, Real) = (0.3, 0.2, 0.1);
        let p = pieces(&one_collision(
            &format!("xyz=\"0.5 -0.25 1\" rpy=\"{roll} {pitch} {yaw}\""),
            &format!("<box size=\"{sx} {sy} {sz}\"/>"),
        ));
        let FootprintShape::ConvexPolygon { vertices } = &p[0] else { panic!("{p:?}") };
        // The projected area of a box is Σ |n_k| · (area of the face normal to axis k), with n
        // the ground normal in the box frame: an independent check of the hull.
        let rot = UnitQuaternion::from_euler_angles(roll, pitch, yaw);
        let n = rot.inverse() * Vector3::z();
        let want = n.x.abs() * sy * sz + n.y.abs() * sx * sz + n.z.abs() * sx * sy;
        assert!(close(polygon_area(vertices), want, 1e-12), "{} vs {want}", polygon_area(vertices));
        assert!(polygon_area(vertices) > 0.0, "counter-clockwise");
        let mean_x = vertices.iter().map(|v| v[0]).sum::<Real>() / vertices.len() as Real;
        assert!(close(mean_x, 0.5, 0.3));
    }

    #[test]
    fn vertical_cylinder_and_sphere_are_discs() {
        let p = pieces(&one_collision("xyz=\"0.1 -0.2 0.5\"", "<cylinder radius=\"0.3\" length=\"0.25\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.1, -0.2], radius: 0.3 }]);
        let p = pieces(&one_collision("xyz=\"0 0.4 0.5\" rpy=\"0.3 0.2 0.1\"", "<sphere radius=\"0.2\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.0, 0.4], radius: 0.2 }]);
    }

    #[test]
    fn horizontal_wheel_cylinder_is_a_2r_by_length_rectangle() {
        // A wheel welded to the root, axis along y: 2r along x, length along y.
        let wheel = |rpy: &str| {
            robot(&format!(
                "<link name=\"base_link\"/>\
                 <link name=\"wheel\"><collision><geometry>\
                   <cylinder radius=\"0.1\" length=\"0.05\"/></geometry></collision></link>\
                 <joint name=\"w\" type=\"fixed\"><parent link=\"base_link\"/>\
                   <child link=\"wheel\"/><origin xyz=\"0.3 0.2 0.1\" rpy=\"{rpy}\"/></joint>"
            ))
        };
        let p = pieces(&wheel("1.5707963267948966 0 0"));
        let FootprintShape::Rectangle { center, size, yaw } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.3, 1e-12) && close(center[1], 0.2, 1e-12), "{center:?}");
        assert!(close(size[0], 0.2, 1e-12) && close(size[1], 0.05, 1e-12), "{size:?}");
        assert!(close(yaw, 0.0, 1e-12), "{yaw}");
        // rpy="1.5708 0 0" is not exact: still a rectangle, 2r exactly across and a covering
        // width along the axis, larger by 2r·|cos 1.5708| ≈ 7e-7 m.
        let p = pieces(&wheel("1.5708 0 0"));
        let FootprintShape::Rectangle { size, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(size[0], 0.2, 1e-12), "{size:?}");
        assert!(size[1] >= 0.05 && size[1] < 0.05 + 1e-6, "{size:?}");
        // The same wheel yawed by 0.4: the rectangle turns with it.
        let p = pieces(&wheel("1.5707963267948966 0 0.4"));
        let FootprintShape::Rectangle { yaw, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(yaw, 0.4, 1e-12), "{yaw}");
    }

    #[test]
    fn tilted_cylinder_hull_covers_the_exact_projection() {
        let (r, len, roll): (Real, Real, Real) = (0.2, 0.6, 0.7);
        let p = pieces(&one_collision(
            &format!("xyz=\"1 2 0\" rpy=\"{roll} 0 0\""),
            &format!("<cylinder radius=\"{r}\" length=\"{len}\"/>"),
        ));
        let FootprintShape::ConvexPolygon { vertices } = &p[0] else { panic!("{p:?}") };
        // Axis in the y-z plane: a = (0, -sin roll, cos roll). Sample the true end circles.
        let a = Vector3::new(0.0, -roll.sin(), roll.cos());
        let (u, v) = (Vector3::x(), a.cross(&Vector3::x()));
        let o = Vector3::new(1.0, 2.0, 0.0);
        let mut max_y: Real = 0.0;
        for end in [-0.5, 0.5] {
            for i in 0..1000 {
                let t = i as Real * TAU / 1000.0;
                let q = o + a * (end * len) + (u * t.cos() + v * t.sin()) * r;
                assert!(inside(vertices, [q.x, q.y], 1e-12), "{q:?} not covered");
                max_y = max_y.max(q.y);
            }
        }
        // Not much bigger than needed: the 32-gon circumscribes each circle.
        let top = vertices.iter().map(|p| p[1]).fold(Real::NEG_INFINITY, Real::max);
        let slack = r * (1.0 / (PI / 32.0).cos() - 1.0);
        assert!(top >= max_y && top <= max_y + slack + 1e-12, "{top} vs {max_y}");
    }

    #[test]
    fn capsules_are_discs_or_exact_stadiums() {
        let p = pieces(&one_collision("", "<capsule radius=\"0.2\" length=\"1.0\"/>"));
        assert_eq!(p, vec![FootprintShape::Disc { center: [0.0, 0.0], radius: 0.2 }]);
        // Pitch π/2 lays the capsule's z axis along x.
        let p = pieces(&one_collision(
            "xyz=\"0.5 0 0.2\" rpy=\"0 1.5707963267948966 0\"",
            "<capsule radius=\"0.2\" length=\"1.0\"/>",
        ));
        assert_eq!(p.len(), 3, "{p:?}");
        let FootprintShape::Rectangle { center, size, .. } = p[0] else { panic!("{p:?}") };
        assert!(close(center[0], 0.5, 1e-12) && close(center[1], 0.0, 1e-12));
        assert!(close(size[0], 1.0, 1e-12) && close(size[1], 0.4, 1e-12), "{size:?}");
        let discs: Vec<[Real; 2]> = p[1..]
            .iter()
            .map(|d| match d {
                FootprintShape::Disc { center, radius } => {
                    assert_eq!(*radius, 0.2);
                    *center
                }
                other => panic!("{other:?}"),
            })
            .collect();
        let mut xs: Vec<Real> = discs.iter().map(|c| c[0]).collect();
        xs.sort_by(Real::total_cmp);
        assert!(close(xs[0], 0.0, 1e-12) && close(xs[1], 1.0, 1e-12), "{discs:?}");
    }

    #[test]
    fn a_wheel_off_its_axle_is_refused_unless_ignored() {
        // The cylinder's axis is z, the joint's y: its outline changes as it turns.
        let text = robot(
            "<link name=\"base_link\"><collision><geometry><box size=\"1 0.5 0.2\"/></geometry>\
             </collision><collision><origin xyz=\"0.6 0 0\"/><geometry>\
             <sphere radius=\"0.1\"/></geometry></collision></link>\
             <link name=\"wheel\"><collision><geometry><cylinder radius=\"5\" length=\"1\"/>\
             </geometry></collision></link>\
             <joint name=\"wheel_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"wheel\"/><axis xyz=\"0 1 0\"/></joint>",
        );
        let err = assert_invalid(parse(&text), "joint 'wheel_joint'");
        assert!(err.to_string().contains("--ignore-link wheel"), "{err}");
        let options = UrdfOptions { ignore_links: vec!["wheel".into()], ..Default::default() };
        let report = parse_robot_report(&text, Path::new(FILE), &options).unwrap();
        assert_eq!(report.excluded, [("wheel".to_string(), "--ignore-link".to_string())]);
        let r = report.robot;
        let p = r.footprint.pieces();
        assert_eq!(p.len(), 2, "the ignored wheel is not part of it: {p:?}");
        assert!(matches!(p[0], FootprintShape::Rectangle { .. }));
        assert_eq!(p[1], FootprintShape::Disc { center: [0.6, 0.0], radius: 0.1 });
        assert!(close(r.footprint.circumradius(), 0.7, 1e-12));
        assert_eq!(r.footprint.parts().len(), 2);
        assert_eq!(r.curvature_source, CurvatureSource::Unconstrained);
        assert_eq!(r.max_curvature, None);
    }

    #[test]
    fn swept_outline_covers_every_angle_of_the_range_and_is_tight_at_its_ends() {
        let rect = FootprintShape::Rectangle { center: [0.9, 0.22], size: [0.3, 0.08], yaw: 0.1 };
        let disc = FootprintShape::Disc { center: [0.5, -0.3], radius: 0.07 };
        let tri = FootprintShape::ConvexPolygon { vertices: vec![[0.0, 0.0], [0.2, 0.05], [0.05, 0.3]] };
        for piece in [rect, disc, tri] {
            for (pivot, lo, hi, grow) in
                [([0.9, 0.22], -0.55, 0.5, 0.0), ([0.0, 0.0], -0.1, 1.3, 0.0), ([0.3, -0.1], -2.9, 3.0, 0.01)]
            {
                let FootprintShape::ConvexPolygon { vertices } = sweep(&piece, pivot, lo, hi, grow) else { panic!() };
                // The piece's boundary (discs as 256 points) at 2,001 angles across the range.
                let boundary: Vec<[Real; 2]> = match &piece {
                    FootprintShape::Disc { center, radius } => (0..256)
                        .map(|i| {
                            let t = i as Real * TAU / 256.0;
                            [center[0] + radius * t.cos(), center[1] + radius * t.sin()]
                        })
                        .collect(),
                    other => other.outline(),
                };
                for k in 0..=2000 {
                    let angle = lo + (hi - lo) * k as Real / 2000.0;
                    let (s, c) = angle.sin_cos();
                    for v in &boundary {
                        let (x, y) = (v[0] - pivot[0], v[1] - pivot[1]);
                        let q = [pivot[0] + c * x - s * y, pivot[1] + s * x + c * y];
                        assert!(inside(&vertices, q, 1e-12), "{piece:?} at {angle}: {q:?} not covered");
                        if grow > 0.0 {
                            // Grown: a disc of radius `grow` about every point is covered too.
                            for d in [[grow, 0.0], [0.0, grow], [-grow, 0.0], [0.0, -grow]] {
                                assert!(inside(&vertices, [q[0] + d[0], q[1] + d[1]], 1e-12));
                            }
                        }
                    }
                }
                // Not much more: every hull vertex is within 1 % of the largest reach from the
                // pivot (tangent corners at steps of π/16 overshoot by 1/cos(π/32) - 1 < 0.5 %).
                let reach = boundary.iter().map(|v| (v[0] - pivot[0]).hypot(v[1] - pivot[1])).fold(0.0, Real::max);
                for v in &vertices {
                    assert!((v[0] - pivot[0]).hypot(v[1] - pivot[1]) <= reach * 1.01 + 1.1 * grow + 1e-12);
                }
            }
        }
    }

    #[test]
    fn a_spinning_wheel_written_with_rpy_1_57_is_covered_at_every_angle() {
        // A wheel on a continuous joint about y at (0.3, 0.2, 0.1), its cylinder tilted 0.0008 rad
        // off the axle (rpy="1.57 0 0") and 0.4 mm off centre: within SPIN_TOLERANCE.
        let (r, len, roll): (Real, Real, Real) = (0.1, 0.05, 1.57);
        let off = [0.0004, 0.0, 0.0];
        let text = robot(&format!(
            "<link name=\"base_link\"/><link name=\"wheel\"><collision><origin xyz=\"{} {} {}\" \
             rpy=\"{roll} 0 0\"/><geometry><cylinder radius=\"{r}\" length=\"{len}\"/></geometry></collision>\
             </link><joint name=\"w\" type=\"continuous\"><parent link=\"base_link\"/><child link=\"wheel\"/>\
             <origin xyz=\"0.3 0.2 0.1\"/><axis xyz=\"0 1 0\"/></joint>",
            off[0], off[1], off[2]
        ));
        let p = pieces(&text);
        let [shape] = &p[..] else { panic!("{p:?}") };
        let outline = shape.outline();
        let ccw = if polygon_area(&outline) < 0.0 { outline.iter().rev().copied().collect() } else { outline };
        // Sample the cylinder's surface and turn it about the joint axis.
        let origin = Isometry3::from_parts(
            Translation3::new(off[0], off[1], off[2]),
            UnitQuaternion::from_euler_angles(roll, 0.0, 0.0),
        );
        let pivot = Vector3::new(0.3, 0.2, 0.1);
        for k in 0..180 {
            let spin = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), k as Real * TAU / 180.0);
            for i in 0..64 {
                let t = i as Real * TAU / 64.0;
                for z in [-len / 2.0, 0.0, len / 2.0] {
                    let q = origin * Point3::new(r * t.cos(), r * t.sin(), z);
                    let world = pivot + spin * q.coords;
                    assert!(inside(&ccw, [world.x, world.y], 1e-12), "{world:?} outside {shape:?}");
                }
            }
        }
        // And tight: the rectangle is 2r (+ the offset) by len (+ the tilt) across.
        let FootprintShape::Rectangle { size, .. } = shape else { panic!("{shape:?}") };
        assert!(size[0] <= 2.0 * (r + 0.0004) + 1e-4 && size[1] <= len + 2e-4, "{size:?}");
        // 2 mm off centre is not a wheel on its axle any more.
        let err = assert_invalid(parse(&text.replace("xyz=\"0.0004 0 0\"", "xyz=\"0.002 0 0\"")), "joint 'w'");
        assert!(err.to_string().contains("would change as it turns"), "{err}");
    }

    #[test]
    fn casters_are_discs_about_the_swivel_and_downward_axes_sweep_the_mirrored_range() {
        let caster = |joint: &str| {
            robot(&format!(
                "<link name=\"base_link\"><collision><geometry><box size=\"0.6 0.4 0.2\"/></geometry>\
                 </collision></link><link name=\"fork\"><collision><origin xyz=\"-0.05 0 0\"/><geometry>\
                 <box size=\"0.1 0.02 0.1\"/></geometry></collision></link>{joint}\
                 <planner><max_curvature value=\"1\"/></planner>"
            ))
        };
        let swivel = "<joint name=\"swivel\" type=\"continuous\"><parent link=\"base_link\"/>\
                      <child link=\"fork\"/><origin xyz=\"-0.3 0 -0.1\"/><axis xyz=\"0 0 1\"/></joint>";
        let p = pieces(&caster(swivel));
        // The fork's far corner is 0.1 m behind and 0.01 m beside the swivel.
        // Swept outlines come first, then the rest.
        let FootprintShape::Disc { center, radius } = p[0] else { panic!("{p:?}") };
        assert_eq!(center, [-0.3, 0.0]);
        assert!(close(radius, 0.1f64.hypot(0.01), 1e-15), "{radius}");
        // A revolute joint about -z from 0 to 1 rad turns the fork clockwise: towards -y only.
        let down = "<joint name=\"swivel\" type=\"revolute\"><parent link=\"base_link\"/>\
                    <child link=\"fork\"/><origin xyz=\"-0.3 0 -0.1\"/><axis xyz=\"0 0 -1\"/>\
                    <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
        let p = pieces(&caster(down));
        let FootprintShape::ConvexPolygon { vertices } = &p[0] else { panic!("{p:?}") };
        let max_y = vertices.iter().map(|v| v[1]).fold(Real::NEG_INFINITY, Real::max);
        let min_y = vertices.iter().map(|v| v[1]).fold(Real::INFINITY, Real::min);
        // Turning (x, y) by -θ gives y' = -x sin θ + y cos θ: the far corner (-0.1, 0.01) reaches
        // 0.1 sin 1 + 0.01 cos 1 at θ = 1, and nothing goes below the corner at rest, y = -0.01.
        assert!(close(max_y, 0.1 * 1f64.sin() + 0.01 * 1f64.cos(), 1e-9), "{max_y}");
        assert!(close(min_y, -0.01, 1e-9), "{min_y}");
    }

    #[test]
    fn hull_is_ccw_without_collinear_points() {
        let h = convex_hull(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 1.0], [0.0, 2.0]]);
        assert_eq!(h, vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]);
    }

    // --- curvature -------------------------------------------------------------------------------

    #[test]
    fn explicit_min_turning_radius() {
        let r =
            parse(&robot("<link name=\"base_link\"/><planner><point/><min_turning_radius value=\"2.5\"/></planner>"))
                .unwrap();
        assert_eq!(r.max_curvature, Some(0.4));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    /// The gz_ros2_control Ackermann demo's frames: base_link → chassis (+0.8 m), rear wheels at
    /// chassis −0.8 m, steering joints at chassis +0.9 m with rpy="1.57 0 0" and axis="0 1 0".
    fn gz_demo(limit: &str, planner: &str) -> String {
        let wheel = |name: &str, parent: &str, origin: &str| {
            format!(
                "<link name=\"{name}\"/><joint name=\"{name}_joint\" type=\"continuous\">\
                 <parent link=\"{parent}\"/><child link=\"{name}\"/>{origin}\
                 <axis xyz=\"0 0 1\"/></joint>"
            )
        };
        let steer = |name: &str, y: &str| {
            format!(
                "<link name=\"{name}\"/><joint name=\"{name}_joint\" type=\"revolute\">\
                 <parent link=\"chassis\"/><child link=\"{name}\"/>\
                 <origin xyz=\"0.9 {y} -0.2\" rpy=\"1.57 0 0\"/><axis xyz=\"0 1 0\"/>{limit}\
                 </joint>"
            )
        };
        robot(&format!(
            "<link name=\"base_link\"/><link name=\"chassis\"><collision><geometry>\
             <box size=\"2.5 1 0.5\"/></geometry></collision></link>\
             <joint name=\"chassis_joint\" type=\"fixed\"><parent link=\"base_link\"/>\
             <child link=\"chassis\"/><origin xyz=\"0.8 0 0.5\"/></joint>\
             {}{}{}{}{}{}{planner}",
            wheel("rear_left_wheel", "chassis", "<origin xyz=\"-0.8 0.5 -0.2\" rpy=\"-1.57 0 0\"/>"),
            wheel("rear_right_wheel", "chassis", "<origin xyz=\"-0.8 -0.5 -0.2\" rpy=\"-1.57 0 0\"/>"),
            steer("left_steering", "0.5"),
            steer("right_steering", "-0.5"),
            wheel("front_left_wheel", "left_steering", ""),
            wheel("front_right_wheel", "right_steering", ""),
        ))
    }

    const LIMIT: &str = "<limit lower=\"-0.6\" upper=\"0.6\" effort=\"25\" velocity=\"1\"/>";

    #[test]
    fn ackermann_limit_from_composed_steering_frames() {
        let r = parse(&gz_demo(LIMIT, "")).unwrap();
        let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = r.curvature_source else {
            panic!("{:?}", r.curvature_source)
        };
        assert!(close(wheelbase, 1.7, 1e-12), "{wheelbase}");
        assert_eq!(max_steering_angle, 0.6);
        assert!(close(r.max_curvature.unwrap(), 0.6f64.tan() / 1.7, 1e-12));
        // The chassis box, 0.8 m ahead of base_link.
        let FootprintShape::Rectangle { center, size, .. } = r.footprint.pieces()[0] else { panic!() };
        assert!(close(center[0], 0.8, 1e-12) && close(size[0], 2.5, 1e-12));
    }

    #[test]
    fn ackermann_uses_the_smaller_bound_of_the_tightest_joint() {
        let text = gz_demo(LIMIT, "").replacen(
            LIMIT,
            "<limit lower=\"-0.7\" upper=\"0.45\" effort=\"25\" velocity=\"1\"/>",
            1,
        );
        let r = parse(&text).unwrap();
        let CurvatureSource::Ackermann { max_steering_angle, .. } = r.curvature_source else {
            panic!("{:?}", r.curvature_source)
        };
        assert_eq!(max_steering_angle, 0.45);
        assert!(close(r.max_curvature.unwrap(), 0.45f64.tan() / 1.7, 1e-12));
    }

    #[test]
    fn explicit_planner_limit_wins_over_steering() {
        // Even a steering joint without a limit is fine when the limit is explicit.
        let r = parse(&gz_demo("", "<planner><max_curvature value=\"0.25\"/></planner>")).unwrap();
        assert_eq!(r.max_curvature, Some(0.25));
        assert_eq!(r.curvature_source, CurvatureSource::Explicit);
    }

    #[test]
    fn vertical_joint_without_wheels_is_not_steering() {
        // A diff drive with a lidar pan joint: unconstrained, not a bogus Ackermann limit.
        let report = parse_robot_report(
            &robot(
                "<link name=\"base_link\"/><link name=\"lw\"/><link name=\"rw\"/><link name=\"pan\"/>\
             <joint name=\"lw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"lw\"/><origin xyz=\"0 0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"rw_joint\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"rw\"/><origin xyz=\"0 -0.2 0\"/><axis xyz=\"0 1 0\"/></joint>\
             <joint name=\"pan_joint\" type=\"revolute\"><parent link=\"base_link\"/>\
             <child link=\"pan\"/><origin xyz=\"0.3 0 0.4\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\
             <planner><point/></planner>",
            ),
            Path::new(FILE),
            &UrdfOptions::default(),
        )
        .unwrap();
        let r = &report.robot;
        assert_eq!(r.curvature_source, CurvatureSource::Unconstrained);
        assert_eq!(report.warnings.len(), 1, "{:?}", report.warnings);
        assert!(
            report.warnings[0].contains("joint 'pan_joint' turns about a vertical axis without carrying a wheel"),
            "{:?}",
            report.warnings
        );
        assert_eq!(
            describe(r),
            "r: point footprint; curvature unconstrained: no <planner> limit and no steering joints"
        );
    }

    #[test]
    fn a_horizontal_cylinder_high_on_a_pan_joint_is_not_a_steered_wheel() {
        // A camera barrel (a horizontal cylinder) on a vertical pan joint 0.5 m up: no steering.
        let text = robot(
            "<link name=\"base_link\"><collision><geometry><box size=\"0.6 0.4 0.2\"/></geometry></collision>\
             </link><link name=\"rear\"/><joint name=\"rear_joint\" type=\"continuous\">\
             <parent link=\"base_link\"/><child link=\"rear\"/><axis xyz=\"0 1 0\"/></joint>\
             <link name=\"camera\"><collision><origin rpy=\"0 1.5707963267948966 0\"/><geometry>\
             <cylinder radius=\"0.03\" length=\"0.1\"/></geometry></collision></link>\
             <joint name=\"pan_joint\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"camera\"/>\
             <origin xyz=\"0.2 0 0.5\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>",
        );
        let report = parse_robot_report(&text, Path::new(FILE), &UrdfOptions::default()).unwrap();
        assert_eq!(report.robot.curvature_source, CurvatureSource::Unconstrained);
        assert!(report.warnings.iter().any(|w| w.contains("'pan_joint'")), "{:?}", report.warnings);
        // The same cylinder at wheel height is a steered wheel.
        let low = text.replace("xyz=\"0.2 0 0.5\"", "xyz=\"0.2 0 -0.07\"");
        let r = parse(&low).unwrap();
        let CurvatureSource::Ackermann { wheelbase, max_steering_angle } = r.curvature_source else { panic!() };
        assert!(close(wheelbase, 0.2, 1e-12) && max_steering_angle == 1.0, "{wheelbase}");
    }

    #[test]
    fn steering_joint_limit_errors() {
        // Missing <limit>: urdf-rs would read 0/0.
        let err = assert_invalid(parse(&gz_demo("", "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("no <limit>"), "{err}");
        // Zero limit.
        let zero = "<limit lower=\"0\" upper=\"0\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(zero, "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("zero steering limit"), "{err}");
        // A missing bound.
        let half = "<limit upper=\"0.5\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(half, "")), "<limit> lower");
        assert!(err.to_string().contains("left_steering_joint"), "{err}");
        // A limit at π/2, and the ±1.57 placeholder within 0.01 rad of it.
        for bound in ["1.5707963267948966", "2", "1.57", "inf"] {
            let big = format!("<limit lower=\"-{bound}\" upper=\"{bound}\" effort=\"25\" velocity=\"1\"/>");
            let err = assert_invalid(parse(&gz_demo(&big, "")), "joint 'left_steering_joint'");
            assert!(err.to_string().contains("π/2"), "{err}");
        }
        // Not containing zero.
        let one_sided = "<limit lower=\"0.1\" upper=\"0.5\" effort=\"25\" velocity=\"1\"/>";
        let err = assert_invalid(parse(&gz_demo(one_sided, "")), "joint 'left_steering_joint'");
        assert!(err.to_string().contains("lower < 0 < upper"), "{err}");
    }

    #[test]
    fn steering_without_fixed_wheels_or_beside_them_is_invalid() {
        // Rear wheels removed: only the steered wheels are left.
        let text = gz_demo(LIMIT, "")
            .replace("type=\"continuous\"><parent link=\"chassis\"/>", "type=\"fixed\"><parent link=\"chassis\"/>");
        let err = assert_invalid(parse(&text), "steering joints 'left_steering_joint', 'right_steering_joint'");
        assert!(err.to_string().contains("no fixed wheel joints"), "{err}");
        // Steering behind the fixed wheels: x = 0.8 - 1.9 against 0.8 - 0.8, L = 1.1 m.
        let text = gz_demo(LIMIT, "").replace("xyz=\"0.9 ", "xyz=\"-1.9 ");
        let CurvatureSource::Ackermann { wheelbase, .. } = parse(&text).unwrap().curvature_source else { panic!() };
        assert!(close(wheelbase, 1.1, 1e-12), "{wheelbase}");
        // Steering beside the fixed wheels: no wheelbase.
        let text = gz_demo(LIMIT, "").replace("xyz=\"0.9 ", "xyz=\"-0.8 ");
        let err = assert_invalid(parse(&text), "steering joints");
        assert!(err.to_string().contains("in front of or behind"), "{err}");
    }

    #[test]
    fn planner_value_errors_have_locations() {
        for (value, why) in [
            ("-1", "positive"),
            ("0", "positive"),
            ("NaN", "positive"),
            ("inf", "positive"),
            ("abc", "not a number"),
            ("", "not a number"),
        ] {
            let text = robot(&format!(
                "<link name=\"base_link\"/>\n<planner>\n  <max_curvature value=\"{value}\"/>\n</planner>"
            ));
            let err = assert_invalid(parse(&text), "planner/max_curvature");
            let Error::Invalid { location: Some(l), message, .. } = &err else { panic!() };
            assert_eq!((l.line, l.column), (5, 3), "{err}");
            assert!(message.contains(why), "{value}: {err}");
        }
        let missing = robot("<link name=\"base_link\"/><planner><max_curvature/></planner>");
        assert_invalid(parse(&missing), "planner/max_curvature");
        let both = robot(
            "<link name=\"base_link\"/><planner><max_curvature value=\"1\"/>\
             <min_turning_radius value=\"1\"/></planner>",
        );
        assert_invalid(parse(&both), "planner/min_turning_radius");
        let typo = robot("<link name=\"base_link\"/><planner><max_curvture value=\"1\"/></planner>");
        let err = assert_invalid(parse(&typo), "planner");
        assert!(err.to_string().contains("max_curvture"));
        let empty = robot("<link name=\"base_link\"/><planner/>");
        assert_invalid(parse(&empty), "planner");
    }

    // --- errors ----------------------------------------------------------------------------------

    #[test]
    fn malformed_xml_is_a_syntax_error_with_a_location() {
        let err = parse("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n").unwrap_err();
        let Error::Syntax { location: Some(l), message, .. } = &err else { panic!("{err:?}") };
        assert_eq!(l.line, 3, "{err}");
        assert!(message.contains("link"), "{err}");
        assert!(err.to_string().starts_with("test.urdf:3:"), "{err}");
        // Truncated: located at the end, not at 1:1.
        let err = parse("<robot name=\"r\">\n  <link name=\"a\"/>\n").unwrap_err();
        let Error::Syntax { location: Some(l), .. } = &err else { panic!("{err:?}") };
        assert_eq!(l.line, 2, "{err}");
    }

    #[test]
    fn byte_order_mark_and_crlf_are_accepted() {
        let text = "\u{feff}<?xml version=\"1.0\"?>\r\n<robot name=\"r\">\r\n<link name=\"a\">\
                    <collision><geometry><sphere radius=\"0.5\"/></geometry></collision>\
                    </link>\r\n</robot>\r\n";
        let r = parse(text).unwrap();
        assert_eq!(r.footprint.pieces(), [FootprintShape::Disc { center: [0.0, 0.0], radius: 0.5 }]);
    }

    #[test]
    fn empty_and_binary_input_are_syntax_errors() {
        for text in ["", "  \n\t\n"] {
            let err = parse(text).unwrap_err();
            assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
            assert!(err.to_string().contains("empty"), "{err}");
        }
        let err = parse("\u{7f}ELF\u{2}\u{1}\u{1}\u{0}\u{0}\u{13}7").unwrap_err();
        assert!(matches!(err, Error::Syntax { location: Some(_), .. }), "{err:?}");
    }

    #[test]
    fn non_utf8_file_is_a_syntax_error_and_a_missing_file_a_read_error() {
        let dir = std::env::temp_dir().join(format!("slimepath-urdf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("garbage.urdf");
        std::fs::write(&file, b"<robot>\n\xff\xfe\x00garbage").unwrap();
        let err = load_robot(&file).unwrap_err();
        let Error::Syntax { location: Some(l), ref path, .. } = err else { panic!("{err:?}") };
        assert_eq!((l.line, l.column), (2, 1));
        assert_eq!(path, &file);
        std::fs::remove_dir_all(&dir).unwrap();
        let err = load_robot(&dir.join("nope.urdf")).unwrap_err();
        assert!(matches!(err, Error::Read { .. }), "{err:?}");
    }

    #[test]
    fn no_links_wrong_root_and_broken_trees_are_invalid() {
        assert_invalid(parse("<robot name=\"r\"/>"), "robot");
        assert_invalid(parse(&robot("<planner><max_curvature value=\"1\"/></planner>")), "robot");
        let err = parse("<model name=\"r\"><link name=\"a\"/></model>").unwrap_err();
        assert!(err.to_string().contains("expected <robot>"), "{err}");
        assert_invalid(parse(&robot("<link name=\"a\"/><link name=\"b\"/>")), "robot");
        assert_invalid(parse(&robot("<link name=\"a\"/><link name=\"a\"/>")), "link 'a'");
        assert_invalid(parse(&robot("<link/>")), "<link>");
        let j = |name: &str, p: &str, c: &str| {
            format!("<joint name=\"{name}\" type=\"fixed\"><parent link=\"{p}\"/><child link=\"{c}\"/></joint>")
        };
        let missing = robot(&format!("<link name=\"a\"/>{}", j("j", "a", "ghost")));
        let err = assert_invalid(parse(&missing), "joint 'j' <child>");
        assert!(err.to_string().contains("ghost"));
        let cycle = robot(&format!(
            "<link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}{}",
            j("ab", "a", "b"),
            j("bc", "b", "c"),
            j("cb", "c", "b")
        ));
        assert_invalid(parse(&cycle), "joint 'cb'");
        let bad_type = robot(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"hinge\">\
             <parent link=\"a\"/><child link=\"b\"/></joint>",
        );
        assert_invalid(parse(&bad_type), "joint 'j' type");
    }

    #[test]
    fn bad_numbers_name_the_link_or_joint() {
        let err = assert_invalid(
            parse(&one_collision("xyz=\"0 abc 0\"", "<box size=\"1 1 1\"/>")),
            "link 'base_link' <origin> xyz",
        );
        assert!(err.to_string().contains("abc"), "{err}");
        // urdf-rs alone would silently read "1 x 2 3" as 1 2 3.
        assert_invalid(
            parse(&one_collision("xyz=\"1 x 2 3\"", "<box size=\"1 1 1\"/>")),
            "link 'base_link' <origin> xyz",
        );
        for size in ["0 1 1", "1 -1 1", "1 inf 1", "1 NaN 1", "1 1"] {
            assert_invalid(
                parse(&one_collision("", &format!("<box size=\"{size}\"/>"))),
                "link 'base_link' <box> size",
            );
        }
        assert_invalid(
            parse(&one_collision("", "<cylinder radius=\"0\" length=\"1\"/>")),
            "link 'base_link' <cylinder> radius",
        );
        assert_invalid(parse(&one_collision("", "<sphere radius=\"-0.5\"/>")), "link 'base_link' <sphere> radius");
        assert_invalid(parse(&one_collision("", "<capsule radius=\"0.5\"/>")), "link 'base_link' <capsule> length");
        let joint = robot(
            "<link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\">\
             <parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"-0.5\" upper=\"half\" effort=\"1\" velocity=\"1\"/></joint>",
        );
        assert_invalid(parse(&joint), "joint 'j' <limit> upper");
        let no_velocity = joint.replace("upper=\"half\" effort=\"1\" velocity=\"1\"", "upper=\"0.5\"");
        assert_invalid(parse(&no_velocity), "joint 'j' <limit> velocity");
    }

    #[test]
    fn unresolved_meshes_name_the_link_the_file_every_place_tried_and_the_fix() {
        let text = one_collision("", "<mesh filename=\"package://car/meshes/body.stl\"/>");
        let err = parse(&text).unwrap_err();
        let Error::Invalid { item, message, location: Some(_), .. } = &err else { panic!("{err:?}") };
        assert_eq!(item, "link 'base_link' collision mesh 'package://car/meshes/body.stl'");
        assert!(message.contains("package 'car' is not on --package-path, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH"));
        // The root link cannot be left out, so the hint is only where to find the file.
        assert!(message.contains("--package-path car=DIR") && !message.contains("--ignore-link"), "{message}");
        // Every configured place is listed, in the order tried.
        let options = UrdfOptions {
            package_paths: vec![("car".into(), PathBuf::from("/opt/car")), ("other".into(), PathBuf::from("/x"))],
            ros_package_path: vec![PathBuf::from("/ros/a"), PathBuf::from("/ros/b")],
            ament_prefix_path: vec![PathBuf::from("/ament")],
            ..Default::default()
        };
        let err = parse_robot(&text, Path::new(FILE), &options).unwrap_err();
        assert!(
            err.to_string().contains(
                "no such file; tried /opt/car/meshes/body.stl, /ros/a/car/meshes/body.stl, \
                 /ros/b/car/meshes/body.stl, /ament/share/car/meshes/body.stl"
            ),
            "{err}"
        );
        assert!(err.to_string().contains(FILE), "{err}");
        // A mesh on a wheel's collision must be found too (the hint offers --ignore-link); in a
        // visual beside collision geometry it is not read.
        let wheel = robot(
            "<link name=\"base_link\"><visual><geometry><mesh filename=\"package://car/a.stl\"/>\
             </geometry></visual><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link>\
             <link name=\"w\"><collision><geometry>\
             <mesh filename=\"package://car/w.stl\"/></geometry></collision></link>\
             <joint name=\"wj\" type=\"continuous\"><parent link=\"base_link\"/>\
             <child link=\"w\"/><axis xyz=\"0 1 0\"/></joint>",
        );
        let err = parse(&wheel).unwrap_err();
        assert!(matches!(&err, Error::Invalid { item, .. } if item.starts_with("link 'w' ")), "{err:?}");
        assert!(err.to_string().contains("--ignore-link w"), "{err}");
        let options = UrdfOptions { ignore_links: vec!["w".into()], ..Default::default() };
        let r = parse_robot(&wheel, Path::new(FILE), &options).unwrap();
        assert_eq!(r.footprint.pieces().len(), 1);
        // Schemes other than package:// and file://, and malformed package URLs, are refused.
        for (filename, why) in [
            ("http://example.com/a.stl", "the http:// scheme is not supported"),
            ("package://car", "needs a package name and a path"),
            ("package:///a.stl", "needs a package name and a path"),
            ("file://", "needs a path"),
            ("", "the filename is empty"),
        ] {
            let err = parse(&one_collision("", &format!("<mesh filename=\"{filename}\"/>"))).unwrap_err();
            assert!(err.to_string().contains(why), "{filename}: {err}");
        }
    }

    #[test]
    fn xacro_is_refused_with_the_command_to_expand_it() {
        let text = robot("<link name=\"base_link\"/>");
        let err = parse_robot(&text, Path::new("car.urdf.xacro"), &UrdfOptions::default()).unwrap_err();
        assert_eq!(invalid_item(&err), "xacro");
        assert!(err.to_string().contains("run `xacro car.urdf.xacro > robot.urdf`"), "{err}");
        let with_macro = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n\
                          <xacro:property name=\"l\" value=\"1\"/>\n<link name=\"a\"/></robot>";
        let err = parse(with_macro).unwrap_err();
        assert_eq!(invalid_item(&err), "xacro");
        assert!(matches!(err, Error::Invalid { location: Some(Location { line: 2, column: 1 }), .. }), "{err:?}");
        let substitution = one_collision("", "<box size=\"${l} 1 1\"/>");
        let err = assert_invalid(parse(&substitution), "xacro");
        assert!(err.to_string().contains("xacro files must be expanded first"), "{err}");
        // An expanded file that kept the namespace declaration is fine.
        let expanded = "<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\
                        <!-- <xacro:include filename=\"x\"/> is kept by xacro in comments -->\
                        <link name=\"a\"/><planner><point/></planner></robot>";
        assert!(parse(expanded).unwrap().footprint.is_point());
        // Without the namespace declaration the xacro element is still named as xacro.
        let undeclared = "<robot name=\"r\">\n<xacro:macro name=\"m\"/><link name=\"a\"/></robot>";
        let err = parse(undeclared).unwrap_err();
        assert_eq!(invalid_item(&err), "xacro", "{err:?}");
    }

    #[test]
    fn describe_summarises_footprint_and_limit() {
        let r = parse(&gz_demo(LIMIT, "")).unwrap();
        let d = describe(&r);
        assert!(d.starts_with("r: footprint 1 piece (1 rectangle), circumradius "), "{d}");
        assert!(d.contains("from Ackermann steering (wheelbase 1.700 m, δ_max 0.600 rad)"), "{d}");
        let p = describe(&Robot::paper_point());
        assert_eq!(p, "point: point footprint; κ_max 1.000 /m (R_min 1.000 m) from <planner> in the URDF");
    }
}
