//! Writing output files safely: atomically, only over regular files, and never over an input.
//!
//! A planner run can take seconds and writes up to five files (`--out`, `--svg`, `--profile`,
//! `--history`, and `reproduce`'s report). These functions make the failure modes boring:
//!
//! - [`check_writable`] and [`check_distinct`] run *before* any planning, so a typo in a
//!   directory name or `--out map.ron` fails in milliseconds, not after the plan;
//! - [`write_atomic`] writes a temporary file beside the target, syncs it and renames it over
//!   the target, so an interrupted or failed run never leaves a half-written file, and readers
//!   see either the old file or the new one;
//! - a device, FIFO, socket or directory at the target is refused, not replaced (`--out
//!   /dev/null` used to replace the device node).
//!
//! ```
//! use slimepath::output::{check_distinct, write_atomic};
//!
//! let dir = std::env::temp_dir().join(format!("slimepath-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let out = dir.join("plan.csv");
//! write_atomic(&out, b"s,x,y,theta,kappa\n")?;
//! assert_eq!(std::fs::read(&out).unwrap(), b"s,x,y,theta,kappa\n");
//! // The same file as input and output is refused before any work.
//! assert!(check_distinct(&[("--map", &out)], &[("--out", &out)]).is_err());
//! std::fs::remove_dir_all(&dir).unwrap();
//! # Ok::<(), slimepath::Error>(())
//! ```

use crate::{Error, Result};
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Writes `contents` to `path` atomically: a temporary file beside it, flushed, then renamed.
///
/// # Errors
/// [`Error::Write`] naming the file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    let err = |message: String| Error::Write { path: path.to_path_buf(), message };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| err("not a file name".into()))?;
    refuse_special(path)?;
    let tmp = dir.join(format!(".{}.{}.tmp", name.to_string_lossy(), std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(e.to_string()));
    }
    Ok(())
}

/// Checks, before any planning work, that `path` can be written: its directory exists and is
/// writable, and the file itself is not read-only.
///
/// # Errors
/// [`Error::Write`] saying what is wrong.
pub fn check_writable(path: &Path) -> Result<()> {
    let err = |message: String| Error::Write { path: path.to_path_buf(), message };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !dir.is_dir() {
        return Err(err(format!("the directory {} does not exist", dir.display())));
    }
    refuse_special(path)?;
    // Probe by creating (and removing) a temporary file, the same operation the real write does.
    let probe = dir.join(format!(".slimepath-probe.{}.tmp", std::process::id()));
    std::fs::File::create(&probe).map_err(|e| err(format!("the directory is not writable: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.permissions().readonly() {
            return Err(err("the file is read-only".into()));
        }
    }
    Ok(())
}

/// Refuses to replace anything but a regular file: the rename of [`write_atomic`] would put a
/// file in place of a device, FIFO, socket or directory (`--out /dev/null` used to replace the
/// device node). A symbolic link is judged by what it points to.
///
/// # Errors
/// [`Error::Write`] saying what is there.
fn refuse_special(path: &Path) -> Result<()> {
    let Ok(meta) = std::fs::metadata(path) else { return Ok(()) };
    let what = if meta.is_file() {
        return Ok(());
    } else if meta.is_dir() {
        "a directory"
    } else {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt as _;
            let t = meta.file_type();
            if t.is_char_device() || t.is_block_device() {
                "a device"
            } else if t.is_fifo() {
                "a FIFO"
            } else if t.is_socket() {
                "a socket"
            } else {
                "not a regular file"
            }
        }
        #[cfg(not(unix))]
        {
            "not a regular file"
        }
    };
    Err(Error::Write { path: path.to_path_buf(), message: format!("is {what}; slimepath only replaces regular files") })
}

/// What `path` names, for comparing paths: the canonical path when it exists (symbolic links
/// and `..` resolved), else its canonical directory joined with its name.
fn identity(path: &Path) -> PathBuf {
    if let Ok(c) = path.canonicalize() {
        return c;
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    match (dir.canonicalize(), path.file_name()) {
        (Ok(d), Some(name)) => d.join(name),
        _ => path.to_path_buf(),
    }
}

/// Whether `a` and `b` are the same file: the same canonical path, or (both existing) the same
/// device and inode, which catches hard links.
pub fn same_file(a: &Path, b: &Path) -> bool {
    if identity(a) == identity(b) {
        return true;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt as _;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    false
}

/// Refuses an output that is also an input, or two outputs that are the same file (flag names
/// with their paths, e.g. `("--out", out)`), before any work: the second write would silently
/// replace the first, or the input.
///
/// # Errors
/// [`Error::InvalidConfig`] naming both flags and the file.
pub fn check_distinct(inputs: &[(&str, &Path)], outputs: &[(&str, &Path)]) -> Result<()> {
    for (i, (flag, out)) in outputs.iter().enumerate() {
        for (other, p) in inputs.iter().chain(&outputs[..i]) {
            if same_file(out, p) {
                let why = if inputs.iter().any(|(f, _)| f == other) {
                    "an input would be overwritten"
                } else {
                    "two outputs cannot share a file"
                };
                return Err(Error::config(
                    *flag,
                    format!("{} is also {other}: {why}; give a different file", out.display()),
                ));
            }
        }
    }
    Ok(())
}
