//! Collision meshes: finding the file of a `<mesh filename>`, reading its vertices, and the caps
//! that keep a hostile or huge file from costing more than a robot outline is worth.
//!
//! A mesh stands in the footprint for the convex hull of its vertices (a [`Shape::Hull`]),
//! scaled by the element's `scale` and projected like any shape. That is exact for the planar
//! outline: the hull of the projected vertices is the projection of the mesh's hull.
//!
//! The file is looked for, in order (see [`mesh_candidates`]):
//!
//! ```text
//! package://NAME/rest   DIR/rest              for each --package-path NAME=DIR
//!                       F/NAME/rest           for each folder F of ROS_PACKAGE_PATH
//!                       P/share/NAME/rest     for each prefix P of AMENT_PREFIX_PATH
//! file:///abs/path      /abs/path
//! meshes/body.stl       next to the URDF:     <urdf folder>/meshes/body.stl
//! ```
//!
//! The environment variables are read only through [`UrdfOptions::with_ros_environment`]; a
//! library caller passes the folders it wants. Files are read with `mesh-loader` (binary and
//! ASCII STL, OBJ, COLLADA; OBJ material libraries are not read, since colour does not matter).
//! A mesh over [`MAX_MESH_BYTES`] or [`MAX_MESH_VERTICES`], without vertices, or with a
//! non-finite vertex is an error naming the link and the file; so is one that is not found,
//! with every place tried and how to fix it.

use super::footprint::Builder;
use super::model::Shape;
use super::{UrdfOptions, MAX_MESH_BYTES, MAX_MESH_VERTICES};
use crate::error::{Error, Location, Result};
use crate::geometry::Real;
use nalgebra::Point3;
use std::path::{Path, PathBuf};

impl Builder<'_, '_, '_, '_, '_> {
    /// Reads the mesh `filename` of link `l` (see [`mesh_candidates`]) as its vertices times
    /// `scale`. `at` is the byte offset of the `<mesh>` element, for the error location.
    pub(super) fn read_mesh(&self, l: usize, filename: &str, scale: [Real; 3], at: usize) -> Result<Shape> {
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

    /// The vertices of mesh `file`, checked against the caps; `error` makes the message (it
    /// knows the link and the `<mesh>` element). The size cap is checked before reading and
    /// again after, since a FIFO or a growing file understates its size.
    fn read_vertices(&self, file: &Path, error: &dyn Fn(String) -> Error) -> Result<Vec<Point3<Real>>> {
        let shown = file.display();
        // The capped read's own errors name the file, but a mesh error also names the link and
        // the <mesh> element, so only their reason is kept.
        let bytes = crate::io::read_capped(file, MAX_MESH_BYTES, "mesh").map_err(|e| match e {
            Error::Read { source, .. } => error(format!("cannot read {shown}: {source}")),
            Error::Invalid { message, .. } => error(format!("{shown}: {message}")),
            other => other,
        })?;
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

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::super::{parse_robot, UrdfOptions};
    use crate::error::Error;
    use std::path::{Path, PathBuf};

    /// A mesh that is not found is an error at its `<mesh>` element naming the link, the file,
    /// every place tried in order, and the options that would find it (or leave it out).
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
}
