//! Input file formats: RON maps, ROS map_server maps (YAML + PGM/PNG, import), URDF robots
//! (with their meshes), path files for `check`. It parses into [`crate::task`] and the other
//! domain types and sits below them and the planners: nothing here imports a planner, a
//! certifier or a writer. Output (the JSON report, the other path formats, SVG) is
//! [`crate::output`], a layer above the planners.
//!
//! | module | reads or writes |
//! |---|---|
//! | [`map`] | RON maps → [`crate::task::Map`], and back |
//! | [`ros_map`] | map_server YAML + PGM/PNG → obstacles (`slimepath import-ros`) |
//! | [`urdf`] | URDF (+ meshes) → [`crate::robot::Robot`] |
//! | [`path_input`] | a path file (a JSON report, CSV, `nav_msgs/Path` YAML, GeoJSON, or another planner's) → points for `check` |
//!
//! Every reader refuses bad input with an [`Error`] that names the file, the line and column
//! where it can, and the item; none panics. Every file is read with a size cap, so a wrong
//! path (a disk image, `/dev/zero`) costs at most the cap in memory.

pub mod map;
pub mod path_input;
pub mod ros_map;
pub mod urdf;

use crate::{Error, Result};
use std::io::Read as _;
use std::path::Path;

/// Reads at most `cap` bytes of `path`, refusing a larger file before reading it (by its
/// metadata) and while reading it (a FIFO, `/dev/zero` or a growing file understates its size),
/// so a refusal costs at most `cap` bytes of memory. `what` names the kind of file in the
/// message, e.g. "path file". For binary files (images, meshes); text goes through
/// [`read_capped_text`].
///
/// # Errors
/// [`Error::Read`] when it cannot be opened or read, [`Error::Invalid`] (item `file`) when it is
/// larger than `cap` or a directory.
pub fn read_capped(path: &Path, cap: u64, what: &str) -> Result<Vec<u8>> {
    match read_file(path, cap, what, false)? {
        Capped::Whole(bytes) => Ok(bytes),
        // Not asked to stop at a NUL, so it never does.
        Capped::Nul { bytes, .. } => Ok(bytes),
    }
}

/// [`read_capped`] as UTF-8 text. Reading stops at the first NUL byte, which no text format
/// read here (RON, YAML, XML, CSV, JSON) may contain: binary input such as `/dev/zero`, an image
/// or an executable is refused after its first 64 KiB chunk instead of after `cap` bytes.
///
/// ```
/// use slimepath::io::read_capped_text;
/// use std::path::Path;
///
/// let err = read_capped_text(Path::new("/dev/zero"), 16 << 20, "map").unwrap_err();
/// assert_eq!(err.to_string(), "/dev/zero:1:1: not text: a NUL byte at byte 0; a map must be UTF-8 text");
/// ```
///
/// # Errors
/// As [`read_capped`], and [`Error::Syntax`] at the first NUL byte or the first byte that is
/// not UTF-8 (whichever comes first), with its line and column.
pub fn read_capped_text(path: &Path, cap: u64, what: &str) -> Result<String> {
    let not_text = |prefix: &str, message: String| Error::Syntax {
        path: path.to_path_buf(),
        location: Some(location_at_end(prefix)),
        message: format!("{message}; a {what} must be UTF-8 text"),
    };
    let bytes = match read_file(path, cap, what, true)? {
        Capped::Whole(bytes) => bytes,
        Capped::Nul { bytes, at } => match std::str::from_utf8(&bytes) {
            Ok(prefix) => return Err(not_text(prefix, format!("not text: a NUL byte at byte {at}"))),
            // Invalid UTF-8 before the NUL is the first problem; it is reported below.
            Err(_) => bytes,
        },
    };
    String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        // The prefix is valid UTF-8 by definition; the fallback only avoids an unwrap.
        let prefix = std::str::from_utf8(&e.as_bytes()[..good]).unwrap_or_default();
        not_text(prefix, format!("not UTF-8: byte 0x{:02x} at offset {good}", e.as_bytes()[good]))
    })
}

/// What [`read_file`] read: the whole file, or (when asked to stop at one) the bytes before the
/// first NUL, which is at byte offset `at`.
enum Capped {
    Whole(Vec<u8>),
    Nul { bytes: Vec<u8>, at: usize },
}

/// The one capped read behind [`read_capped`] and [`read_capped_text`]: the metadata check,
/// then [`read_limited`] on the open file.
fn read_file(path: &Path, cap: u64, what: &str, stop_at_nul: bool) -> Result<Capped> {
    let read_err = |source| Error::Read { path: path.to_path_buf(), source };
    let too_large = |bytes: String| {
        Error::invalid(
            path,
            "file",
            format!("file too large: {bytes} bytes, more than the {} a {what} may have", mib(cap)),
        )
    };
    let meta = std::fs::metadata(path).map_err(read_err)?;
    if meta.is_dir() {
        return Err(Error::invalid(path, "file", format!("is a directory, not a {what}")));
    }
    if meta.len() > cap {
        return Err(too_large(meta.len().to_string()));
    }
    let file = std::fs::File::open(path).map_err(read_err)?;
    match read_limited(file, cap, stop_at_nul, meta.len() as usize).map_err(read_err)? {
        Some(read) => Ok(read),
        None => Err(too_large(format!("more than {cap}"))),
    }
}

/// Reads `reader` in 64 KiB chunks up to `cap` bytes; `None` when there are more. With
/// `stop_at_nul` it stops at the first NUL byte. `expected` is the size to reserve (the file's
/// metadata; a hint only).
fn read_limited(
    reader: impl std::io::Read,
    cap: u64,
    stop_at_nul: bool,
    expected: usize,
) -> std::io::Result<Option<Capped>> {
    let mut bytes = Vec::with_capacity(expected.min(cap as usize));
    let mut reader = reader.take(cap + 1);
    let mut chunk = vec![0u8; 64 << 10];
    loop {
        let n = match reader.read(&mut chunk) {
            Ok(0) => return Ok(Some(Capped::Whole(bytes))),
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if let Some(i) = chunk[..n].iter().position(|&b| stop_at_nul && b == 0) {
            let at = bytes.len() + i;
            bytes.extend_from_slice(&chunk[..i]);
            return Ok(Some(Capped::Nul { bytes, at }));
        }
        bytes.extend_from_slice(&chunk[..n]);
        if bytes.len() as u64 > cap {
            return Ok(None);
        }
    }
}

/// 1-based line and column just after `prefix` (where the bad byte that ends it is).
fn location_at_end(prefix: &str) -> crate::error::Location {
    let line = prefix.matches('\n').count() + 1;
    let column = prefix.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    crate::error::Location { line, column }
}

/// `bytes` as "N MiB" (or KiB below a MiB).
fn mib(bytes: u64) -> String {
    if bytes >= 1 << 20 {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{} KiB", bytes >> 10)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An endless stream is cut at the cap (one chunk past it at most), also when its metadata
    /// said nothing; a NUL is found in any chunk, at its offset in the stream.
    #[test]
    fn the_read_is_capped_and_stops_at_the_first_nul() {
        let endless = std::io::repeat(b'a');
        assert!(matches!(read_limited(endless, 100_000, true, 0), Ok(None)));
        let text = [vec![b'a'; 70_000], vec![0], vec![b'b'; 10]].concat();
        match read_limited(&text[..], 1 << 20, true, 0) {
            Ok(Some(Capped::Nul { bytes, at })) => assert_eq!((bytes.len(), at), (70_000, 70_000)),
            _ => panic!("the NUL in the second chunk was not found"),
        }
        // Binary reads keep every byte, NULs included.
        match read_limited(&text[..], 1 << 20, false, 0) {
            Ok(Some(Capped::Whole(bytes))) => assert_eq!(bytes, text),
            _ => panic!("a binary read stopped early"),
        }
        // Exactly at the cap is accepted; one byte more is not.
        assert!(matches!(read_limited(&text[..70_000], 70_000, true, 0), Ok(Some(Capped::Whole(_)))));
        assert!(matches!(read_limited(&text[..70_000], 69_999, true, 0), Ok(None)));
    }

    /// Invalid UTF-8 is located at its line and column; it is reported before a later NUL.
    #[test]
    fn text_that_is_not_utf8_is_located() {
        let file = std::env::temp_dir().join(format!("slimepath-capped-{}.txt", std::process::id()));
        std::fs::write(&file, b"ok\nab\xffc\x00").unwrap();
        let err = read_capped_text(&file, 1 << 10, "map").unwrap_err();
        std::fs::remove_file(&file).unwrap();
        match err {
            Error::Syntax { location: Some(l), message, .. } => {
                assert_eq!((l.line, l.column), (2, 3));
                assert_eq!(message, "not UTF-8: byte 0xff at offset 5; a map must be UTF-8 text");
            }
            other => panic!("{other:?}"),
        }
    }
}
