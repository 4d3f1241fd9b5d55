//! Reading a URDF file into an XML tree, and the errors that point into it.
//!
//! This is the first stage of [`super::parse_robot_report`]: bytes to checked UTF-8 text, text to
//! a [`roxmltree::Document`], and a [`Ctx`] that every later stage uses to turn "this node is
//! wrong" into an [`Error::Invalid`] with the file, line and column.
//!
//! What is refused here, before any robot is read:
//!
//! - files over [`MAX_URDF_BYTES`] (checked by size and again while reading, since `/dev/zero`
//!   reports size 0), NUL bytes and invalid UTF-8 ([`Error::Syntax`] at the first bad byte);
//! - empty text, XML syntax errors (with roxmltree's line and column, or the end of the text when
//!   the file is truncated), and a root element other than `<robot>`;
//! - unexpanded xacro: a `.xacro` file name, elements in the xacro namespace and `${…}` / `$(…)`
//!   substitutions in attributes, each with the command that expands the file.
//!
//! What is accepted although strict XML would not: a byte-order mark, CRLF line ends, and an XML
//! declaration after a leading comment (editors put licence headers first; ROS parsers accept it).

use super::MAX_URDF_BYTES;
use crate::error::{Error, Location, Result};
use roxmltree::Node;
use std::borrow::Cow;
use std::path::Path;

/// The file being read and its XML tree: what every error needs to say where it is.
///
/// Each stage of the loader takes a `&Ctx` rather than the path and the document separately, so
/// an error about a node is one call: `ctx.invalid(node, "joint 'j' <axis>", "zero axis")`.
pub(super) struct Ctx<'a, 'input> {
    /// The URDF's path, used in messages only.
    pub(super) path: &'a Path,
    /// The parsed document, for node positions.
    pub(super) doc: &'a roxmltree::Document<'input>,
}

impl Ctx<'_, '_> {
    /// 1-based line and column of the start of `node` in the file.
    pub(super) fn location(&self, node: Node) -> Location {
        let pos = self.doc.text_pos_at(node.range().start);
        Location { line: pos.row as usize, column: pos.col as usize }
    }

    /// An [`Error::Invalid`] at `node`: `item` names what is wrong (`"link 'a' <box> size"`),
    /// `message` says why and, where there is one, how to fix it.
    pub(super) fn invalid(&self, node: Node, item: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Invalid {
            path: self.path.to_path_buf(),
            location: Some(self.location(node)),
            item: item.into(),
            message: message.into(),
        }
    }
}

/// Reads a URDF file as UTF-8 text with [`crate::io::read_capped_text`]: refused without reading
/// more than [`MAX_URDF_BYTES`] (+ one chunk) of it, and at its first NUL byte, so binary input
/// such as `/dev/zero` or an ELF file is refused after its first chunk.
///
/// # Errors
/// [`Error::Read`] when the file cannot be opened or read; [`Error::Invalid`] (item `file`) when it
/// is too large; [`Error::Syntax`] at the first NUL byte or invalid UTF-8 sequence.
pub(super) fn read_text(path: &Path) -> Result<String> {
    crate::io::read_capped_text(path, MAX_URDF_BYTES, "URDF")
}

/// The text that roxmltree will parse: without a byte-order mark, and with a late XML
/// declaration blanked out (see [`blank_late_declaration`]). Borrowed unless it had to be edited.
///
/// # Errors
/// [`Error::Invalid`] (item `xacro`) for a `.xacro` file name, [`Error::Syntax`] for empty text.
pub(super) fn prepare<'t>(text: &'t str, path: &Path) -> Result<Cow<'t, str>> {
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
    Ok(blank_late_declaration(text).map_or(Cow::Borrowed(text), Cow::Owned))
}

/// An XML declaration that follows a leading comment, blanked out (same length, so every
/// location stays right): XML allows it only first, but editors and generators put a licence
/// comment before it and ROS parsers accept that. `None` when there is nothing to blank.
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

/// Deepest element nesting accepted. roxmltree parses an element's content recursively, two
/// stack frames per level, and 100,000 nested elements overflow the main thread's 8 MiB stack
/// (issue 23); a URDF is some five levels deep (`robot`, `link`, `collision`, `geometry`,
/// `box`), so 1,000 refuses nothing real and stays far from any thread's stack.
const MAX_XML_DEPTH: usize = 1_000;

/// The byte offset of the first start tag nested deeper than [`MAX_XML_DEPTH`], or `None`. A
/// linear scan of the tags (comments, CDATA, processing instructions and declarations skipped,
/// quoted attribute values honoured): exact on well-formed XML, and on anything else only an
/// estimate, which roxmltree then refuses with its own message.
fn too_deep(text: &str) -> Option<usize> {
    let b = text.as_bytes();
    let skip_to = |from: usize, end: &[u8]| {
        text[from..].find(std::str::from_utf8(end).unwrap_or(">")).map_or(b.len(), |k| from + k + end.len())
    };
    let (mut i, mut depth) = (0, 0usize);
    while let Some(k) = text[i..].find('<') {
        i += k;
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i = skip_to(i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(i + 2, b">");
        } else {
            let start = i;
            let mut quote = None;
            let mut j = i + 1;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, q @ (b'"' | b'\'')) => quote = Some(q),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            if j < b.len() && b[j - 1] != b'/' {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return Some(start);
                }
            }
            i = j + 1;
        }
        if i >= b.len() {
            break;
        }
    }
    None
}

/// Parses prepared text (see [`prepare`]) into an XML tree.
///
/// # Errors
/// [`Error::Syntax`] with roxmltree's location; [`Error::Invalid`] (item `xacro`) for an
/// `xacro:` element whose namespace is not declared, which roxmltree sees as a syntax error but
/// which is really unexpanded xacro.
pub(super) fn parse_document<'t>(text: &'t str, path: &Path) -> Result<roxmltree::Document<'t>> {
    if let Some(at) = too_deep(text) {
        return Err(Error::Syntax {
            path: path.to_path_buf(),
            location: Some(location_at(text, at)),
            message: format!(
                "elements nested more than {MAX_XML_DEPTH} deep (a URDF needs fewer than ten levels): not a robot \
                 description"
            ),
        });
    }
    roxmltree::Document::parse(text).map_err(|e| match e {
        // `<xacro:macro>` without the namespace declaration.
        roxmltree::Error::UnknownNamespace(ref prefix, pos) if prefix == "xacro" => Error::Invalid {
            path: path.to_path_buf(),
            location: Some(Location { line: pos.row as usize, column: pos.col as usize }),
            item: "xacro".into(),
            message: xacro_message(path),
        },
        e => syntax_error(text, path, &e),
    })
}

/// The `<robot>` root element, once the document is known to be a robot without xacro left in it.
///
/// # Errors
/// [`Error::Invalid`] for another root element or any xacro element or substitution.
pub(super) fn robot_root<'a, 'i>(ctx: &Ctx<'_, 'i>, doc: &'a roxmltree::Document<'i>) -> Result<Node<'a, 'i>> {
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ctx.invalid(
            root,
            "<robot>",
            format!("the root element is <{}>, expected <robot>", root.tag_name().name()),
        ));
    }
    reject_xacro(ctx, root)?;
    Ok(root)
}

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

/// The fix for any xacro input: the command that expands `path` into plain URDF.
fn xacro_message(path: &Path) -> String {
    format!("xacro files must be expanded first: run `xacro {} > robot.urdf` and load robot.urdf", path.display())
}

/// The element children of `node`, skipping text, comments and processing instructions (which
/// URDF files put anywhere, and which never matter).
pub(super) fn element_children<'a, 'i>(node: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(Node::is_element)
}

/// 1-based line and column (in characters) of byte offset `at` in `text`.
pub(super) fn location_at(text: &str, at: usize) -> Location {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Location { line, column: before[line_start..].chars().count() + 1 }
}

/// roxmltree's error as an [`Error::Syntax`], located where the parser stopped.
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

#[cfg(test)]
mod tests {
    use super::super::test_support::*;
    use super::super::{load_robot, parse_robot, UrdfOptions};
    use super::{too_deep, MAX_XML_DEPTH};
    use crate::error::{Error, Location};
    use crate::robot::FootprintShape;
    use std::path::Path;

    /// A syntax error names its line (and the file first, as compilers do); a truncated file
    /// is located where it stops rather than at 1:1.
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

    /// Nesting past the limit is refused at the first start tag too deep, before roxmltree's
    /// recursive parser sees it; the limit itself, comments, CDATA and quoted `>` are fine.
    #[test]
    fn deep_nesting_is_refused_before_parsing() {
        let nest = |n: usize, inner: &str| {
            format!("<robot name=\"r\">{}{inner}{}</robot>", "<a>".repeat(n - 1), "</a>".repeat(n - 1))
        };
        assert_eq!(too_deep(&nest(MAX_XML_DEPTH, "")), None);
        let at = too_deep(&nest(MAX_XML_DEPTH + 1, "")).unwrap();
        assert_eq!(at, "<robot name=\"r\">".len() + 3 * (MAX_XML_DEPTH - 1));
        let tricky = "<!-- <a><a> --><![CDATA[<a><a>]]><?pi <a> ?><a b=\"x>y\"/><a/>";
        assert_eq!(too_deep(&nest(MAX_XML_DEPTH, tricky)), None);
        let err = parse(&nest(100_000, "")).unwrap_err();
        assert!(matches!(err, Error::Syntax { location: Some(Location { line: 1, .. }), .. }), "{err:?}");
        assert!(err.to_string().contains("nested more than 1000 deep"), "{err}");
    }

    /// Windows editors' byte-order mark and line ends are not errors.
    #[test]
    fn byte_order_mark_and_crlf_are_accepted() {
        let text = "\u{feff}<?xml version=\"1.0\"?>\r\n<robot name=\"r\">\r\n<link name=\"a\">\
                    <collision><geometry><sphere radius=\"0.5\"/></geometry></collision>\
                    </link>\r\n</robot>\r\n";
        let r = parse(text).unwrap();
        assert_eq!(r.footprint.pieces(), [FootprintShape::Disc { center: [0.0, 0.0], radius: 0.5 }]);
    }

    /// Empty text says "empty"; binary text is a syntax error with a location, not a panic.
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

    /// Invalid UTF-8 is located at the bad byte; a missing file is a read error, not a syntax one.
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

    /// Every form of unexpanded xacro is refused with the command that expands it, while an
    /// expanded file that kept the namespace declaration (or mentions xacro in comments) loads.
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
}
