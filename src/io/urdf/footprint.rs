//! The footprint: the whole robot at rest, projected onto the root link's x-y plane.
//!
//! [`footprint`] walks the [`Tree`] from the root. Each link contributes its `<collision>`
//! shapes (or, in a robot with no collision geometry at all, its `<visual>` ones, with a
//! warning), placed in the root frame. What happens at a joint depends on how it moves the links
//! below it ([`Builder::collect`]):
//!
//! | joint | what the subtree below contributes |
//! |---|---|
//! | `fixed` | its shapes as they are |
//! | `revolute`/`continuous`, axis not vertical (a wheel) | for each shape, the cylinder coaxial with the joint containing it at every angle; the shape must be round about the axle within [`SPIN_TOLERANCE`] ([`Builder::spin`]) |
//! | `revolute`, axis vertical within [`VERTICAL_SWEEP_TILT`] (steering, a pan joint) | its projected outline swept through `<limit lower upper>` as a covering convex polygon ([`super::motion::sweep`]) |
//! | `continuous`, or a full turn, vertical (a caster) | the disc about the joint that the outline sweeps |
//! | anything else | an error: the outline would move (leave the link out with `--ignore-link`) |
//!
//! Shapes still in 3-D are projected last ([`super::project`]); the footprint is the *union* of
//! the projected pieces, not their hull, so a concave robot stays concave.
//!
//! Every piece is *covering*: it contains the true projection of what it stands for, so a path
//! certified for the footprint is clear for the robot. Where an exact piece would be expensive
//! (a tilted cylinder, a swept outline) the cover is a polygon circumscribing it.

use super::model::{Geom, JointKind, Model, Shape};
use super::motion::{bounding_radius, hull_inradius, spin_envelope, sweep};
use super::project::project_shape;
use super::tree::{Tree, MAX_ROBOT_EXTENT};
use super::validate::validate_geometry;
use super::xml::{element_children, Ctx};
use super::{RobotReport, UrdfOptions, SPIN_TOLERANCE};
use crate::error::{Error, Result};
use crate::geometry::Real;
use crate::robot::{CurvatureSource, Footprint, FootprintShape, Robot, SharpnessSource};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};
use std::path::PathBuf;

/// A joint axis whose horizontal component is at most this is swept as a rotation in the plane
/// (the tilt is covered by growing the swept outline); above it and not spinning-symmetric, the
/// link's outline would move.
pub(super) const VERTICAL_SWEEP_TILT: Real = 1e-3;

/// A shape placed in the root frame at rest, with the link it came from.
#[derive(Clone)]
pub(super) struct Solid {
    /// Pose of the shape's frame in the root frame.
    pub(super) frame: Isometry3<Real>,
    /// The shape, meshes already read ([`Shape::Hull`]).
    pub(super) shape: Shape,
    /// Index of the link it belongs to, for messages and the report.
    pub(super) link: usize,
}

/// What a subtree contributes: shapes still in 3D, and outlines already swept in the plane.
#[derive(Default)]
pub(super) struct Collected {
    /// Shapes not yet projected (fixed or spinning links).
    pub(super) solids: Vec<Solid>,
    /// Pieces already in the plane (swept by a vertical joint), each with its link.
    pub(super) flat: Vec<(FootprintShape, usize)>,
}

/// The state of one footprint walk: the inputs, the mesh cache and what the report will say.
pub(super) struct Builder<'m, 'a, 'i, 'c, 'p> {
    /// The file, for errors.
    pub(super) ctx: &'c Ctx<'p, 'i>,
    /// The robot's links and joints.
    pub(super) model: &'m Model<'a, 'i>,
    /// Its tree and frames.
    pub(super) tree: &'m Tree<'a>,
    /// Links left out with everything below them, each with why.
    pub(super) ignore: &'m [(usize, String)],
    /// Mesh search paths.
    pub(super) options: &'m UrdfOptions,
    /// Meshes read so far, by file, unscaled: a wheel mesh used four times is read once.
    pub(super) meshes: std::cell::RefCell<HashMap<PathBuf, std::sync::Arc<Vec<Point3<Real>>>>>,
    /// Whether `<visual>` geometry stands in for the missing collision geometry.
    pub(super) visual: bool,
    /// How each link with geometry counts, by link index.
    pub(super) how: Vec<Option<String>>,
    /// Links left out, with why, in the order met.
    pub(super) excluded: Vec<(String, String)>,
}

/// A joint's axis in the root frame, and how it turns.
struct Axis {
    /// The unit axis.
    a: Vector3<Real>,
    /// A point on it: the joint origin.
    o: Vector3<Real>,
    /// Its horizontal component, |(a.x, a.y)|.
    tilt: Real,
    /// Whether the joint can make a full turn (`continuous`, or a range of at least 2π).
    full_turn: bool,
}

impl Builder<'_, '_, '_, '_, '_> {
    /// The geometry of link `l` that the footprint is made of: collision, or visual in a robot
    /// without collision geometry.
    fn geoms(&self, l: usize) -> &[Geom] {
        let link = &self.model.links[l];
        if self.visual {
            &link.visuals
        } else {
            &link.collisions
        }
    }

    /// What link `root` and everything below it contribute (see the module docs).
    ///
    /// Depth first, in the order of the URDF's joints, with the pending links on a
    /// heap-allocated stack: a chain of 100,000 links is as deep as a tree gets, and the
    /// recursive walk this replaces overflowed the thread's stack at about 45,000. Every link's
    /// pieces go onto one list in that order (what the recursion's concatenations gave), and a
    /// subtree that hangs from a vertical joint is the list's tail when its walk ends, so it is
    /// swept there in place: a chain of fixed joints costs linear time, not the quadratic
    /// copying of each subtree into its parent.
    pub(super) fn collect(&mut self, root: usize) -> Result<Collected> {
        let mut all = self.collect_own(root)?;
        // (link, how many of its child joints are started, where its subtree begins in `all`).
        let mut stack: Vec<(usize, usize, (usize, usize))> = vec![(root, 0, (0, 0))];
        while let Some(&(link, started, _)) = stack.last() {
            if let Some(&j) = self.tree.child_joints[link].get(started) {
                stack.last_mut().expect("non-empty").1 += 1;
                let c = self.tree.joint_child[j];
                if let Some((_, why)) = self.ignore.iter().find(|(i, _)| *i == c) {
                    self.excluded.push((self.model.links[c].name.to_string(), why.clone()));
                    continue;
                }
                let begins = (all.solids.len(), all.flat.len());
                let own = self.collect_own(c)?;
                all.solids.extend(own.solids);
                all.flat.extend(own.flat);
                stack.push((c, 0, begins));
                continue;
            }
            let (_, _, (solids, flat)) = stack.pop().expect("non-empty");
            let Some(&(parent, parent_started, _)) = stack.last() else { break };
            // The subtree hangs from the parent's joint started last.
            let j = self.tree.child_joints[parent][parent_started - 1];
            if all.solids.len() == solids && all.flat.len() == flat {
                continue;
            }
            match self.model.joints[j].kind {
                JointKind::Fixed => {}
                JointKind::Revolute | JointKind::Continuous => {
                    let sub = Collected { solids: all.solids.split_off(solids), flat: all.flat.split_off(flat) };
                    let swept = self.rotate(j, sub)?;
                    all.solids.extend(swept.solids);
                    all.flat.extend(swept.flat);
                }
                other => return Err(self.moves(j, &format!("{other:?}").to_lowercase(), "")),
            }
        }
        Ok(all)
    }

    /// What link `l` itself contributes: its own geometry, placed in the root frame.
    fn collect_own(&mut self, l: usize) -> Result<Collected> {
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
        Ok(out)
    }

    /// The error for a link whose outline would move with joint `j`: `kind` names the motion,
    /// `why` adds detail after the link's name.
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

    /// What the subtree below revolute or continuous joint `j` covers as the joint turns: swept
    /// in the plane about a (nearly) vertical axis, spun about any other.
    fn rotate(&mut self, j: usize, sub: Collected) -> Result<Collected> {
        let joint = &self.model.joints[j];
        let norm = joint.axis.norm();
        if !(norm > 1e-12) {
            return Err(self.ctx.invalid(joint.node, format!("joint '{}' <axis>", joint.name), "zero axis"));
        }
        let frame = self.tree.joint_frame[j];
        let a = frame.rotation * (joint.axis / norm);
        let full_turn = joint.kind == JointKind::Continuous
            || matches!((joint.lower, joint.upper), (Some(lo), Some(hi)) if hi - lo >= TAU);
        let axis = Axis { a, o: frame.translation.vector, tilt: a.x.hypot(a.y), full_turn };
        let mut links: Vec<usize> = sub.solids.iter().map(|s| s.link).chain(sub.flat.iter().map(|f| f.1)).collect();
        links.sort_unstable();
        links.dedup();
        if axis.tilt <= VERTICAL_SWEEP_TILT {
            self.turn_in_plane(j, sub, &axis, &links)
        } else {
            self.spin(j, sub, &axis, &links)
        }
    }

    /// A turn about a (nearly) vertical axis: the outline rotates in the plane about the joint,
    /// through the joint's range (a polygon) or a full turn (a disc).
    ///
    /// An axis tilted by α = asin(tilt) from the vertical turns each point p at most
    /// 2·sin(α/2)·2·|p − o| ≤ 2α·|p − o| away from where the vertical turn puts it, so every
    /// swept piece grows by that much for the farthest point.
    fn turn_in_plane(&mut self, j: usize, sub: Collected, axis: &Axis, links: &[usize]) -> Result<Collected> {
        if axis.tilt > 0.0 && !sub.flat.is_empty() {
            // Outlines swept already carry no height, so only an exact axis can turn them.
            return Err(self.moves(j, "tilted", " together with outlines swept by joints below it"));
        }
        let mut grow: Real = 0.0;
        let mut pieces: Vec<(FootprintShape, usize)> = sub.flat;
        for s in &sub.solids {
            let reach = (s.frame.translation.vector - axis.o).norm() + bounding_radius(&s.shape);
            // asin(t) ≤ 1.0001·t for t ≤ 1e-3.
            grow = grow.max(2.0 * reach * 1.0001 * axis.tilt);
            let mut projected = Vec::new();
            project_shape(self.ctx.path, self.model.links[s.link].name, &s.frame, &s.shape, &mut projected)?;
            pieces.extend(projected.into_iter().map(|p| (p, s.link)));
        }
        let how = self.sweep_label(j, axis.full_turn)?;
        let joint = &self.model.joints[j];
        let pivot = [axis.o.x, axis.o.y];
        let out = pieces
            .into_iter()
            .map(|(p, l)| {
                let swept = match (axis.full_turn, joint.lower, joint.upper) {
                    // A turn by θ about a downward axis is a turn by −θ in the plane.
                    (false, Some(lo), Some(hi)) if axis.a.z < 0.0 => sweep(&p, pivot, -hi, -lo, grow),
                    (false, Some(lo), Some(hi)) => sweep(&p, pivot, lo, hi, grow),
                    _ => FootprintShape::Disc { center: pivot, radius: reach_from(&p, pivot) + grow },
                };
                (swept, l)
            })
            .collect();
        for &l in links {
            self.how[l] = Some(how.clone());
        }
        Ok(Collected { solids: Vec::new(), flat: out })
    }

    /// How the links swept by joint `j` count, for the report; refuses a partial turn without a
    /// usable `<limit>`, since the range is what is swept.
    fn sweep_label(&self, j: usize, full_turn: bool) -> Result<String> {
        let joint = &self.model.joints[j];
        if full_turn {
            return Ok(format!("swept through a full turn of joint '{}'", joint.name));
        }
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
        Ok(format!("swept through joint '{}' [{lo}, {hi}] rad", joint.name))
    }

    /// A turn about any other axis (a wheel on its axle): each shape becomes the cylinder about
    /// the axis that contains it at every angle, which is only right when the shape is round
    /// about the axis to within [`SPIN_TOLERANCE`]; anything else would change its outline as it
    /// turns and is refused.
    fn spin(&mut self, j: usize, sub: Collected, axis: &Axis, links: &[usize]) -> Result<Collected> {
        let joint = &self.model.joints[j];
        if let Some((_, l)) = sub.flat.first() {
            return Err(self.moves(
                j,
                "revolute",
                &format!(" (and link '{}', swept by a joint below it, would tilt)", self.model.links[*l].name),
            ));
        }
        let (o, a) = (axis.o, axis.a);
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
        for &l in links {
            if self.how[l].as_deref().is_none_or(|h| h == "fixed") {
                self.how[l] = Some(format!("spins on joint '{}' (same outline at every angle)", joint.name));
            }
        }
        Ok(Collected { solids, flat: Vec::new() })
    }
}

/// The largest distance from `pivot` to a point of the piece, m: the radius of the disc it
/// sweeps in a full turn.
fn reach_from(piece: &FootprintShape, pivot: [Real; 2]) -> Real {
    match piece {
        FootprintShape::Disc { center, radius } => (center[0] - pivot[0]).hypot(center[1] - pivot[1]) + radius,
        other => other.outline().iter().map(|v| (v[0] - pivot[0]).hypot(v[1] - pivot[1])).fold(0.0, Real::max),
    }
}

/// A report with this footprint and nothing else: no name, no curvature or sharpness limit, no
/// links.
fn bare_report(footprint: Footprint) -> RobotReport {
    RobotReport {
        robot: Robot {
            name: String::new(),
            footprint,
            max_curvature: None,
            curvature_source: CurvatureSource::Unconstrained,
            max_sharpness: None,
            sharpness_source: SharpnessSource::Unconstrained,
            capabilities: crate::robot::Capabilities::default(),
        },
        links: Vec::new(),
        excluded: Vec::new(),
        from_visual: false,
        warnings: Vec::new(),
    }
}

/// The footprint of the whole robot at rest (see the module docs), as a report without the
/// curvature limit and name. `ignore` lists the links left out (with why); `point` is
/// `<planner><point/>`, which makes a point robot whatever the geometry.
///
/// # Errors
/// [`Error::Invalid`] when there is no geometry (and no `<point/>`), when the root link is
/// ignored or everything is, when a joint moves an outline, when a mesh cannot be read, or when
/// a projected piece is degenerate.
pub(super) fn footprint(
    ctx: &Ctx,
    model: &Model,
    tree: &Tree,
    ignore: &[(usize, String)],
    options: &UrdfOptions,
    point: bool,
) -> Result<RobotReport> {
    let any_collision = model.links.iter().any(|l| !l.collisions.is_empty());
    let any_visual = model.links.iter().any(|l| l.node.children().any(|c| c.has_tag_name("visual")));
    let visual = !any_collision && any_visual && !point;
    let mut warnings = Vec::new();
    if visual {
        warnings.push(use_visuals(ctx, model)?);
    }
    if point || (!any_collision && !any_visual) {
        return point_robot(ctx, point, any_collision || any_visual);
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
    let footprint = assemble(ctx, model, tree, collected)?;
    let mut report = bare_report(footprint);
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

/// Validates every `<visual>` (they are about to be used) and returns the warning that says so.
fn use_visuals(ctx: &Ctx, model: &Model) -> Result<String> {
    for link in &model.links {
        let owner = format!("link '{}'", link.name);
        for part in element_children(link.node).filter(|c| c.has_tag_name("visual")) {
            validate_geometry(ctx, part, &owner)?;
        }
    }
    Ok(format!(
        "{}: no link has <collision> geometry, so the footprint is made from the <visual> geometry",
        ctx.path.display()
    ))
}

/// The report of a point robot (`point`), or the error for a robot without any geometry that
/// does not say it is a point. `has_geometry` adds the warning that the geometry is not used.
fn point_robot(ctx: &Ctx, point: bool, has_geometry: bool) -> Result<RobotReport> {
    if !point {
        return Err(ctx.invalid(
            ctx.doc.root_element(),
            "robot",
            "no <collision> or <visual> geometry in any link, so the footprint is unknown; \
             add collision geometry, or declare a point robot with <planner><point/></planner>",
        ));
    }
    let mut report = bare_report(Footprint::point());
    if has_geometry {
        report.warnings.push(format!(
            "{}: <planner><point/> makes this a point robot; its link geometry is not used",
            ctx.path.display()
        ));
    }
    Ok(report)
}

/// Projects what is still 3-D, and makes the footprint of all pieces; a piece parry cannot use
/// is an error naming its link (and the joint above it).
fn assemble(ctx: &Ctx, model: &Model, tree: &Tree, collected: Collected) -> Result<Footprint> {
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
    let shapes: Vec<FootprintShape> = pieces.into_iter().map(|(p, _)| p).collect();
    Footprint::from_pieces(shapes).ok_or_else(|| {
        ctx.invalid(ctx.doc.root_element(), "robot footprint", "the projected collision geometry is degenerate")
    })
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::super::{parse_robot_report, UrdfOptions};
    use crate::geometry::polygon::signed_area;
    use crate::geometry::Real;
    use crate::robot::{CurvatureSource, FootprintShape};
    use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
    use std::f64::consts::TAU;
    use std::path::Path;

    /// Without collision geometry the visuals are used (validated, with a warning); without any
    /// geometry the robot must declare itself a point.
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
    /// A wheel whose cylinder is not round about its joint axis is refused with the fix; left out
    /// with `--ignore-link`, the rest of the robot loads and the report says so.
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
    /// A wheel written with `rpy="1.57 0 0"` and a 0.4 mm offset is accepted, and its rectangle
    /// contains the real cylinder at 180 angles of the spin; 2 mm off centre is refused.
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
        let ccw = if signed_area(&outline) < 0.0 { outline.iter().rev().copied().collect() } else { outline };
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

    /// A caster (continuous, vertical) is the disc it sweeps about the swivel; a revolute joint
    /// about −z sweeps its range mirrored.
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
}
