//! The kinematic tree at zero joint positions: which link hangs below which joint, and where
//! every link and joint frame is in the root link's frame.
//!
//! A URDF robot is a tree of links joined by joints. Its **root** is the one link that is no
//! joint's child (`base_link` by convention, or `base_footprint`); the footprint and every axis
//! are expressed in the root's frame. [`Tree::new`] checks that the links really form such a
//! tree and composes the joint origins from the root down:
//!
//! ```text
//! link_frame[root]  = identity
//! joint_frame[j]    = link_frame[parent(j)] · origin(j)
//! link_frame[child] = joint_frame[j]            (the joint at position 0)
//! ```
//!
//! Refused, each with the node to blame: duplicate link or joint names, a joint end naming no
//! link, a link with two parent joints, no root (every link is a child: a cycle) or several
//! roots, links not connected to the root, and any frame placed more than [`MAX_ROBOT_EXTENT`]
//! from the root (an offset of `1e308` would overflow every later computation).

use super::model::{JointM, Model};
use super::xml::Ctx;
use crate::error::Result;
use crate::geometry::Real;
use nalgebra::Isometry3;
use std::collections::HashMap;

/// No link may be placed further than this from the root, m (a 1e308 offset overflows).
pub(super) const MAX_ROBOT_EXTENT: Real = 1e6;

/// The links and joints of a [`Model`] as a tree rooted at its root link, with every frame at
/// zero joint positions. Links and joints are named by their index in the model.
pub(super) struct Tree<'a> {
    /// Link index by name.
    pub(super) index: HashMap<&'a str, usize>,
    /// Index of the root link.
    pub(super) root: usize,
    /// Each link's frame in the root frame.
    pub(super) link_frame: Vec<Isometry3<Real>>,
    /// Each joint's frame (its origin composed from the root) in the root frame.
    pub(super) joint_frame: Vec<Isometry3<Real>>,
    /// Each link's parent joint.
    pub(super) parent_joint: Vec<Option<usize>>,
    /// Each link's child joints.
    pub(super) child_joints: Vec<Vec<usize>>,
    /// Each joint's parent link.
    pub(super) joint_parent: Vec<usize>,
    /// Each joint's child link.
    pub(super) joint_child: Vec<usize>,
}

/// One pose per link (or per joint) in the root frame.
type Frames = Vec<Isometry3<Real>>;

/// Who is connected to whom, before the frames are placed.
struct Links<'a> {
    index: HashMap<&'a str, usize>,
    parent_joint: Vec<Option<usize>>,
    child_joints: Vec<Vec<usize>>,
    joint_parent: Vec<usize>,
    joint_child: Vec<usize>,
}

impl<'a> Tree<'a> {
    /// The tree of `model`, checked (see the module docs).
    ///
    /// # Errors
    /// [`crate::Error::Invalid`] at the link or joint that breaks the tree.
    pub(super) fn new(ctx: &Ctx, model: &Model<'a, '_>) -> Result<Tree<'a>> {
        let links = connect(ctx, model)?;
        let root = root_of(ctx, model, &links.parent_joint)?;
        let (link_frame, joint_frame) = place(ctx, model, &links, root)?;
        let Links { index, parent_joint, child_joints, joint_parent, joint_child } = links;
        Ok(Tree { index, root, link_frame, joint_frame, parent_joint, child_joints, joint_parent, joint_child })
    }

    /// The joints above joint `j`, nearest first.
    pub(super) fn ancestors(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(self.parent_joint[self.joint_parent[j]], |&a| self.parent_joint[self.joint_parent[a]])
    }

    /// Links in the subtree of `link`, itself included, breadth first.
    pub(super) fn subtree(&self, link: usize) -> Vec<usize> {
        let mut out = vec![link];
        let mut i = 0;
        while i < out.len() {
            out.extend(self.child_joints[out[i]].iter().map(|&j| self.joint_child[j]));
            i += 1;
        }
        out
    }
}

/// Indexes the links by name and joins them through the joints, refusing duplicate names,
/// unknown link names and a second parent.
fn connect<'a>(ctx: &Ctx, model: &Model<'a, '_>) -> Result<Links<'a>> {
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
            index
                .get(name)
                .copied()
                .ok_or_else(|| ctx.invalid(joint.node, format!("{item} <{end}>"), format!("no link named '{name}'")))
        };
        let parent = lookup("parent", joint.parent)?;
        let child = lookup("child", joint.child)?;
        if let Some(other) = parent_joint[child] {
            let other: &JointM = &model.joints[other];
            return Err(ctx.invalid(
                joint.node,
                item,
                format!("link '{}' is already the child of joint '{}'; a link has one parent", joint.child, other.name),
            ));
        }
        parent_joint[child] = Some(j);
        child_joints[parent].push(j);
        joint_parent.push(parent);
        joint_child.push(child);
    }
    Ok(Links { index, parent_joint, child_joints, joint_parent, joint_child })
}

/// The one link without a parent joint.
fn root_of(ctx: &Ctx, model: &Model, parent_joint: &[Option<usize>]) -> Result<usize> {
    let roots: Vec<usize> = (0..parent_joint.len()).filter(|&i| parent_joint[i].is_none()).collect();
    match roots[..] {
        [root] => Ok(root),
        [] => Err(ctx.invalid(
            ctx.doc.root_element(),
            "robot",
            "no root link: every link is a joint's child, so the joints form a cycle",
        )),
        _ => {
            let names: Vec<String> = roots.iter().map(|&i| format!("'{}'", model.links[i].name)).collect();
            Err(ctx.invalid(
                model.links[roots[1]].node,
                "robot",
                format!("several root links ({}): every link but one must be a joint's child", names.join(", ")),
            ))
        }
    }
}

/// Every link and joint frame in the root frame, composed from the root down; refuses frames
/// beyond [`MAX_ROBOT_EXTENT`] and links the walk from the root does not reach (a cycle apart
/// from the root's tree).
fn place(ctx: &Ctx, model: &Model, links: &Links, root: usize) -> Result<(Frames, Frames)> {
    let n = model.links.len();
    let mut link_frame = vec![Isometry3::identity(); n];
    let mut joint_frame = vec![Isometry3::identity(); model.joints.len()];
    let mut reached = vec![false; n];
    reached[root] = true;
    let mut stack = vec![root];
    while let Some(link) = stack.pop() {
        for &j in &links.child_joints[link] {
            let child = links.joint_child[j];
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
    Ok((link_frame, joint_frame))
}

#[cfg(test)]
mod tests {
    use super::super::test_support::*;

    /// A robot must be one tree of uniquely named links under one root: each way of breaking
    /// that is an `Invalid` error at the node to blame.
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
}
