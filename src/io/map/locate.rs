//! Locating values in the text: where each field and obstacle of a RON map starts.
//!
//! ron 0.12 reports positions only for errors it raises itself, not for values that
//! deserialise fine but are semantically wrong (a negative radius). For those, a bracket scan
//! of the text, which has already parsed, finds where each field and obstacle starts: the
//! [`Skeleton`] of the text, followed along a path of [`Step`]s.
//!
//! ```text
//! (                                     Skeleton { fields: [bounds, start, goal, obstacles] }
//!     obstacles: [                      F("obstacles")
//!         Circle(center: (0.0, 0.0),    I(0)
//!                radius: -1.0),         I(0), F("radius")   -> line 3, column 16
//!     ],
//! )
//! ```
//!
//! The scan knows nothing of types. It only needs to be right on text ron has accepted, and
//! gives up (`None`) on anything it does not understand rather than guess; the error is then
//! reported without a location. Comments (nested), strings (escaped, raw, byte) and
//! `#![enable(...)]` attributes are skipped, and nesting deeper than [`MAX_DEPTH`] stops it
//! rather than overflow the stack on hostile input.

use crate::error::Location;
use crate::task::Step;

/// 1-based line and column (in characters, as ron counts them) of a byte offset.
pub(super) fn location_at(text: &str, offset: usize) -> Location {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line_start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    let column = 1 + String::from_utf8_lossy(&before[line_start..]).chars().count();
    Location { line, column }
}

/// Byte offset of a 1-based line and column (in characters); the end of the text when past it.
pub(super) fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    text[start..].char_indices().nth(column.saturating_sub(1)).map_or(text.len(), |(i, _)| start + i)
}

/// The bracket structure of RON text: where each value, field and list element starts. It
/// knows nothing of types; it only needs to be right on text ron has accepted, and gives up
/// (`None`) on anything it does not understand rather than guess.
#[derive(Debug, Default)]
pub(super) struct Skeleton {
    /// Byte range of the value.
    start: usize,
    end: usize,
    /// The identifier before a parenthesis (`Circle`, `Some`), if any.
    name: Option<String>,
    /// `name: value` entries: the field name, its byte offset, and the value.
    fields: Vec<(String, usize, Skeleton)>,
    /// Unnamed entries of a list or tuple.
    items: Vec<Skeleton>,
}

/// A token of the bracket scan.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Tok {
    Open,
    Close,
    Comma,
    Colon,
    Atom,
}

/// A token and its byte range in the text.
type Token = (Tok, usize, usize);

/// Deeper nesting than a map ever has; past it the scan gives up instead of recursing on.
const MAX_DEPTH: usize = 64;

impl Skeleton {
    /// The top-level value of `text` (the last one, after any `#![enable(...)]` attributes).
    pub(super) fn parse(text: &str) -> Option<Skeleton> {
        let toks = tokens(text)?;
        let mut k = 0;
        let mut last = None;
        while k < toks.len() {
            last = Some(Self::value(text, &toks, &mut k, 0)?);
        }
        last
    }

    /// The value starting at token `k` (an atom, optionally named group, or group), advancing
    /// `k` past it; `None` beyond [`MAX_DEPTH`] or on an unexpected token.
    fn value(text: &str, toks: &[Token], k: &mut usize, depth: usize) -> Option<Skeleton> {
        if depth > MAX_DEPTH {
            return None;
        }
        let &(tok, start, end) = toks.get(*k)?;
        let mut node = Skeleton { start, end, ..Default::default() };
        match tok {
            Tok::Atom => {
                *k += 1;
                if toks.get(*k).map(|t| t.0) == Some(Tok::Open) {
                    node.name = Some(text[start..end].to_string());
                    Self::group(text, toks, k, &mut node, depth)?;
                }
            }
            Tok::Open => Self::group(text, toks, k, &mut node, depth)?,
            _ => return None,
        }
        Some(node)
    }

    /// The entries of the group whose opening bracket is token `k`, into `node`: `name: value`
    /// fields and plain items, comma-separated, up to the closing bracket.
    fn group(text: &str, toks: &[Token], k: &mut usize, node: &mut Skeleton, depth: usize) -> Option<()> {
        *k += 1; // the opening bracket
        loop {
            let &(tok, start, end) = toks.get(*k)?;
            if tok == Tok::Close {
                *k += 1;
                node.end = end;
                return Some(());
            }
            if tok == Tok::Atom && toks.get(*k + 1).map(|t| t.0) == Some(Tok::Colon) {
                *k += 2;
                let value = Self::value(text, toks, k, depth + 1)?;
                node.fields.push((text[start..end].to_string(), start, value));
            } else {
                node.items.push(Self::value(text, toks, k, depth + 1)?);
            }
            match toks.get(*k)?.0 {
                Tok::Comma => *k += 1,
                Tok::Close => {}
                _ => return None,
            }
        }
    }

    /// Byte offset of what a path leads to: a field's name for a final field step, an element's
    /// start for a final index step. When the path cannot be followed to the end (a defaulted
    /// field), the deepest point reached.
    pub(super) fn find(&self, path: &[Step]) -> Option<usize> {
        let mut node = self;
        let mut at = None;
        for step in path {
            match *step {
                Step::F(name) => {
                    let Some((_, offset, value)) = node.fields.iter().find(|f| f.0 == name) else { break };
                    at = Some(*offset);
                    node = value;
                }
                Step::I(i) => {
                    let Some(item) = node.items.get(i) else { break };
                    at = Some(item.start);
                    node = item;
                }
            }
        }
        at
    }

    /// `obstacle 3 (Polygon)`, `bounds`, … for the top-level entry whose value contains a byte
    /// offset (`None` on a field's name itself: an unknown field belongs to the map, not to
    /// itself).
    pub(super) fn item_at(&self, offset: usize) -> Option<String> {
        let (name, _, value) = self.fields.iter().find(|(_, _, v)| offset >= v.start && offset <= v.end)?;
        if name == "obstacles" {
            if let Some((i, o)) = value.items.iter().enumerate().find(|(_, o)| offset >= o.start && offset <= o.end) {
                return Some(format!("obstacle {i} ({})", o.name.as_deref().unwrap_or("?")));
            }
        }
        Some(name.clone())
    }
}

/// Splits RON text into brackets, commas, colons and atoms (identifiers, numbers, strings,
/// chars), skipping whitespace and (nested) comments. Returns `(token, start, end)` byte
/// ranges, or `None` on an unterminated string or comment.
fn tokens(text: &str) -> Option<Vec<Token>> {
    let s = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let c = s[i];
        match c {
            b' ' | b'\t' | b'\n' | b'\r' => i += 1,
            b'/' if s.get(i + 1) == Some(&b'/') => {
                i = s[i..].iter().position(|&b| b == b'\n').map_or(s.len(), |p| i + p);
            }
            b'/' if s.get(i + 1) == Some(&b'*') => {
                let mut depth = 0;
                loop {
                    if s.get(i..i + 2)? == b"/*" {
                        depth += 1;
                        i += 2;
                    } else if s.get(i..i + 2)? == b"*/" {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            b'(' | b'[' | b'{' => {
                out.push((Tok::Open, i, i + 1));
                i += 1;
            }
            b')' | b']' | b'}' => {
                out.push((Tok::Close, i, i + 1));
                i += 1;
            }
            b',' => {
                out.push((Tok::Comma, i, i + 1));
                i += 1;
            }
            b':' => {
                out.push((Tok::Colon, i, i + 1));
                i += 1;
            }
            _ => {
                let start = i;
                i = skip_atom(s, i)?;
                out.push((Tok::Atom, start, i));
            }
        }
    }
    Some(out)
}

/// End of the atom starting at `i`: a (byte or raw) string, a char literal, or a run of
/// anything up to the next delimiter.
fn skip_atom(s: &[u8], mut i: usize) -> Option<usize> {
    // Raw strings: r"..", r#".."#, br#".."#.
    let mut j = i + usize::from(s[i] == b'b');
    if s.get(j) == Some(&b'r') {
        let hashes = s[j + 1..].iter().take_while(|&&b| b == b'#').count();
        if s.get(j + 1 + hashes) == Some(&b'"') {
            let close: Vec<u8> = std::iter::once(b'"').chain(std::iter::repeat_n(b'#', hashes)).collect();
            j += 2 + hashes;
            let p = s[j..].windows(close.len()).position(|w| w == close.as_slice())?;
            return Some(j + p + close.len());
        }
    }
    if s[i] == b'b' && s.get(i + 1) == Some(&b'"') {
        i += 1;
    }
    if s[i] == b'"' || s[i] == b'\'' {
        let quote = s[i];
        i += 1;
        while *s.get(i)? != quote {
            i += if s[i] == b'\\' { 2 } else { 1 };
        }
        return Some(i + 1);
    }
    while i < s.len() {
        match s[i] {
            b' ' | b'\t' | b'\n' | b'\r' | b'(' | b')' | b'[' | b']' | b'{' | b'}' | b',' | b':' | b'"' => break,
            b'/' if matches!(s.get(i + 1), Some(b'/') | Some(b'*')) => break,
            _ => i += 1,
        }
    }
    Some(i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{F, I};

    /// The scan finds fields past comments and tricky strings, lands on the obstacle itself
    /// for a defaulted field, and names the obstacle an offset falls in.
    #[test]
    fn the_locator_finds_fields_past_comments_and_strings() {
        let text = "#![enable(implicit_some)]\n(\n    name: \"a ( [ // \\\" tricky\", /* ( */\n    // obstacles: [ nope\n    obstacles: [\n        Circle(center: (0.0, 0.0), radius: 1.0), /* nested /* ) */ ] */\n        Rectangle(\n            center: (1.0, 2.0),\n            size: (1.0, 2.0),\n        ),\n    ],\n)";
        let s = Skeleton::parse(text).unwrap();
        let line = |path: &[Step]| s.find(path).map(|o| location_at(text, o).line);
        assert_eq!(line(&[F("obstacles")]), Some(5));
        assert_eq!(line(&[F("obstacles"), I(0), F("radius")]), Some(6));
        assert_eq!(line(&[F("obstacles"), I(1)]), Some(7));
        assert_eq!(line(&[F("obstacles"), I(1), F("size"), I(1)]), Some(9));
        // A defaulted field: the obstacle itself.
        assert_eq!(line(&[F("obstacles"), I(1), F("angle")]), Some(7));
        assert_eq!(s.item_at(text.find("2.0),").unwrap()).as_deref(), Some("obstacle 1 (Rectangle)"));
    }
}
