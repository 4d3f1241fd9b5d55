//! File formats: RON maps, ROS map_server maps (YAML + PGM/PNG, import), URDF robots (with
//! their meshes), path output. The only module that knows about serde schemas and file syntax;
//! it parses into [`crate::task`] and the other domain types.
//!
//! | module | reads or writes |
//! |---|---|
//! | [`map`] | RON maps → [`crate::task::Map`], and back |
//! | [`ros_map`] | map_server YAML + PGM/PNG → obstacles (`slimepath import-ros`) |
//! | [`urdf`] | URDF (+ meshes) → [`crate::robot::Robot`] |
//! | [`output`] | a plan → JSON, CSV, nav_msgs/Path YAML, GeoJSON, SVG |
//! | [`maneuver_out`] | a plan that reverses or turns on the spot → the same formats, with directions and segments |
//! | [`path_input`] | a path file (any of those formats, or another planner's) → points for `check` |
//!
//! Every reader refuses bad input with an [`Error`] that names the file, the line and column
//! where it can, and the item; none panics. Every file is read with a size cap, so a wrong
//! path (a disk image, `/dev/zero`) costs at most the cap in memory.

pub mod maneuver_out;
pub mod map;
pub mod output;
pub mod path_input;
pub mod ros_map;
pub mod urdf;

use crate::{Error, Result};
use std::io::Read as _;
use std::path::Path;

/// Reads at most `cap` bytes of `path`, refusing a larger file before reading it (by its
/// metadata) and while reading it (a FIFO, `/dev/zero` or a growing file understates its size),
/// so a refusal costs at most `cap` bytes of memory. `what` names the kind of file in the
/// message, e.g. "path file".
///
/// # Errors
/// [`Error::Read`] when it cannot be opened or read, [`Error::Invalid`] (item `file`) when it is
/// larger than `cap`.
pub fn read_capped(path: &Path, cap: u64, what: &str) -> Result<Vec<u8>> {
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
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path).map_err(read_err)?.take(cap + 1).read_to_end(&mut bytes).map_err(read_err)?;
    if bytes.len() as u64 > cap {
        return Err(too_large(format!("more than {cap}")));
    }
    Ok(bytes)
}

/// [`read_capped`] as UTF-8 text; a file that is not is an [`Error::Syntax`] at the first bad
/// byte's line and column.
///
/// # Errors
/// As [`read_capped`], and [`Error::Syntax`] for bytes that are not UTF-8.
pub fn read_capped_text(path: &Path, cap: u64, what: &str) -> Result<String> {
    String::from_utf8(read_capped(path, cap, what)?).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let prefix = std::str::from_utf8(&bytes[..good]).unwrap_or_default();
        let line = prefix.matches('\n').count() + 1;
        let column = prefix.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        Error::Syntax {
            path: path.to_path_buf(),
            location: Some(crate::error::Location { line, column }),
            message: format!(
                "not UTF-8 text (byte 0x{:02x} at offset {good}); a {what} must be a text file",
                bytes[good]
            ),
        }
    })
}

/// `bytes` as "N MiB" (or KiB below a MiB).
fn mib(bytes: u64) -> String {
    if bytes >= 1 << 20 {
        format!("{} MiB", bytes >> 20)
    } else {
        format!("{} KiB", bytes >> 10)
    }
}
