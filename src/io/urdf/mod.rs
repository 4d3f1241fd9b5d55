//! URDF robots: a footprint from collision geometry, a curvature limit and a sharpness limit.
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
//! # Sharpness limit
//!
//! σ_max, 1/m²: the most the curvature may change per metre driven, |dκ/ds| ≤ σ_max (a
//! car cannot turn its wheels at once). In this order ([`crate::robot::SharpnessSource`]):
//!
//! 1. **Explicit**:
//!    ```xml
//!    <planner><max_sharpness value="0.6"/></planner>   <!-- 1/m², within [1e-9, 1e9] -->
//!    ```
//! 2. **Steering rate**: when κ_max comes from Ackermann steering and the file declares the
//!    fastest the robot drives,
//!    ```xml
//!    <planner><speed value="1.5"/></planner>           <!-- m/s -->
//!    ```
//!    σ_max = δ̇_max / (L · v), with δ̇_max the smallest `<limit velocity>` (rad/s) of the
//!    steering joints and L the wheelbase of κ_max. Since dδ/dt = L cos²δ · dκ/ds · v, a path
//!    within σ_max needs no faster steering than δ̇_max at any speed up to v. A steering joint
//!    without a velocity limit does not count; zero or negative is an error.
//! 3. Otherwise **unconstrained**; a `<speed>` that derives nothing is reported in
//!    [`RobotReport::warnings`].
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
//!
//! # How the loader is organised
//!
//! [`load_robot_report`] reads the file and [`parse_robot_report`] runs the stages, each in its
//! own module, in this order:
//!
//! 1. `xml`: bytes → UTF-8 text → XML tree, refusing binary input, syntax errors and xacro;
//! 2. `validate`: every number, name and required element the later stages use;
//! 3. `curvature` (its `<planner>` half): the explicit limit, ignored links, `<point/>`;
//! 4. `model` and `tree`: links, joints, geometry, and every frame at zero joint positions;
//! 5. `curvature` (its Ackermann half): the limit from the steering geometry, then `sharpness`:
//!    the sharpness limit, explicit or from the steering joints' rate limits;
//! 6. `footprint`, with `mesh`, `motion` and `project`: the footprint, link by link;
//! 7. `summary`: the text [`describe`], [`describe_report`] and [`nav2_parameters`] print.
//!
//! # Example
//!
//! ```
//! use slimepath::io::urdf::{parse_robot, UrdfOptions};
//! use slimepath::robot::{CurvatureSource, FootprintShape};
//! use std::path::Path;
//!
//! // A 0.6 × 0.4 m box on base_link, 0.1 m ahead of it, and a 1 m turning radius.
//! let urdf = r#"<robot name="cart">
//!   <link name="base_link">
//!     <collision><origin xyz="0.1 0 0.2"/><geometry><box size="0.6 0.4 0.3"/></geometry></collision>
//!   </link>
//!   <planner><min_turning_radius value="1.0"/></planner>
//! </robot>"#;
//! let robot = parse_robot(urdf, Path::new("cart.urdf"), &UrdfOptions::default())?;
//! assert_eq!(robot.name, "cart");
//! // The box seen from above: a rectangle, in base_link (m, rad), up to rounding.
//! let [FootprintShape::Rectangle { center, size, yaw }] = robot.footprint.pieces() else { panic!() };
//! assert!((center[0] - 0.1).abs() < 1e-12 && center[1].abs() < 1e-12);
//! assert!((size[0] - 0.6).abs() < 1e-12 && (size[1] - 0.4).abs() < 1e-12 && *yaw == 0.0);
//! assert_eq!(robot.max_curvature, Some(1.0)); // κ = 1/R, 1/m
//! assert_eq!(robot.curvature_source, CurvatureSource::Explicit);
//!
//! // Errors say where and what: a zero-length box is refused at its line and column.
//! let bad = urdf.replace("0.6 0.4 0.3", "0 0.4 0.3");
//! let err = parse_robot(&bad, Path::new("cart.urdf"), &UrdfOptions::default()).unwrap_err();
//! assert!(err.to_string().starts_with("cart.urdf:3:"), "{err}");
//! assert!(err.to_string().contains("link 'base_link' <box> size"), "{err}");
//! # Ok::<(), slimepath::Error>(())
//! ```

mod curvature;
mod footprint;
mod mesh;
mod model;
mod motion;
mod project;
mod sharpness;
mod summary;
#[cfg(test)]
mod test_support;
mod tree;
mod validate;
mod xml;

pub use summary::{convex_outline, describe, describe_report, describe_sharpness, extents, nav2_parameters};

use crate::error::{Error, Result};
use crate::geometry::Real;
use crate::robot::Robot;
use std::path::{Path, PathBuf};

/// How much, in m, the cylinder that contains a spinning link at every angle may exceed the
/// link's own round shape: wheels written with `rpy="1.5708 0 0"` or an axle offset by
/// rounding pass; a box, or a wheel visibly off its axle, does not.
pub const SPIN_TOLERANCE: Real = 1e-3;

/// Smallest accepted curvature limit, 1/m (a turning radius of 1,000 km).
pub const MIN_CURVATURE: Real = 1e-6;

/// Largest accepted curvature limit, 1/m (a turning radius of 1 µm).
pub const MAX_CURVATURE: Real = 1e6;

/// Smallest accepted sharpness limit, 1/m² (curvature changes by 1 /m over 1e9 m: no limit in
/// practice, so leave it out).
pub const MIN_SHARPNESS: Real = 1e-9;

/// Largest accepted sharpness limit, 1/m² (1 /m of curvature in a nanometre: a jump).
pub const MAX_SHARPNESS: Real = 1e9;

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
    /// Things the user should know (visual geometry used, steering-like joints ignored, a
    /// `<planner><speed>` that derives no sharpness limit).
    pub warnings: Vec<String>,
}

/// Loads a robot from a URDF file with default options: its footprint and curvature limit (see
/// the module docs for how each is made).
///
/// ```
/// use slimepath::io::urdf::load_robot;
/// use std::path::Path;
///
/// let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("robots/ackermann-car.urdf");
/// let car = load_robot(&file)?;
/// assert_eq!(car.name, "ackermann_car");
/// // κ_max = tan(δ_max) / L = tan(0.5 rad) / 0.9 m, from the steering joints.
/// let r_min = car.min_turning_radius().unwrap();
/// assert!((r_min - 0.9 / 0.5f64.tan()).abs() < 1e-12);
/// assert_eq!(car.footprint.pieces().len(), 6);
/// # Ok::<(), slimepath::Error>(())
/// ```
///
/// # Errors
/// [`Error::Read`] when the file cannot be read; [`Error::Syntax`] for text that is not XML (or
/// not text); [`Error::Invalid`], with the item and its location, for content that is not a
/// robot the planner can use; [`Error::InvalidConfig`] for an option naming no link.
pub fn load_robot(path: &Path) -> Result<Robot> {
    load_robot_with(path, &UrdfOptions::default())
}

/// Loads a robot from a URDF file with `options` (mesh search paths, links to leave out).
///
/// A file that is not UTF-8 (e.g. binary garbage) is a syntax error at the first bad byte.
///
/// # Errors
/// As [`load_robot`].
pub fn load_robot_with(path: &Path, options: &UrdfOptions) -> Result<Robot> {
    load_robot_report(path, options).map(|r| r.robot)
}

/// Loads a robot from a URDF file, with what its footprint was made from and any warnings.
///
/// # Errors
/// As [`load_robot`].
pub fn load_robot_report(path: &Path, options: &UrdfOptions) -> Result<RobotReport> {
    parse_robot_report(&xml::read_text(path)?, path, options)
}

/// Parses a robot from URDF text; `path` is used only in messages (and for `.xacro` and
/// relative mesh paths).
///
/// # Errors
/// As [`load_robot`], but never [`Error::Read`] for the URDF itself.
pub fn parse_robot(text: &str, path: &Path, options: &UrdfOptions) -> Result<Robot> {
    parse_robot_report(text, path, options).map(|r| r.robot)
}

/// [`parse_robot`] with the report: the stages of the module docs, in order.
///
/// # Errors
/// As [`parse_robot`].
pub fn parse_robot_report(text: &str, path: &Path, options: &UrdfOptions) -> Result<RobotReport> {
    let text = xml::prepare(text, path)?;
    let doc = xml::parse_document(&text, path)?;
    let ctx = xml::Ctx { path, doc: &doc };
    let root = xml::robot_root(&ctx, &doc)?;
    validate::validate(&ctx, root)?;
    let planner = curvature::planner_element(&ctx, root)?;
    let model = model::Model::new(root)?;
    let tree = tree::Tree::new(&ctx, &model)?;
    let ignore = ignored_links(&ctx, &tree, &planner, options)?;
    // The curvature limit first: its errors are about the joints, whatever the geometry.
    let mut warnings = Vec::new();
    let curvature = curvature::curvature_limit(&ctx, &planner, &model, &tree, &mut warnings)?;
    let (max_sharpness, sharpness_source) =
        sharpness::sharpness_limit(&ctx, &planner, &model, &curvature, &mut warnings)?;
    let mut report = footprint::footprint(&ctx, &model, &tree, &ignore, options, planner.point)?;
    report.warnings.extend(warnings);
    report.robot.max_curvature = curvature.max_curvature;
    report.robot.curvature_source = curvature.source;
    report.robot.max_sharpness = max_sharpness;
    report.robot.sharpness_source = sharpness_source;
    report.robot.capabilities = planner.capabilities;
    report.robot.name = match root.attribute("name") {
        Some(n) if !n.trim().is_empty() => n.to_string(),
        _ => path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default(),
    };
    Ok(report)
}

/// The links to leave out of the footprint, by index, each with where that was asked:
/// `--ignore-link` ([`UrdfOptions::ignore_links`]) first, then `<planner><ignore_link>`.
///
/// # Errors
/// [`Error::InvalidConfig`] for an option, [`Error::Invalid`] for an element, naming no link.
fn ignored_links(
    ctx: &xml::Ctx,
    tree: &tree::Tree,
    planner: &curvature::Planner,
    options: &UrdfOptions,
) -> Result<Vec<(usize, String)>> {
    let mut ignore: Vec<(usize, String)> = Vec::new();
    for name in &options.ignore_links {
        let Some(&l) = tree.index.get(name.as_str()) else {
            return Err(Error::config(
                "--ignore-link",
                format!("{}: the robot has no link named '{name}'", ctx.path.display()),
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
    Ok(ignore)
}
