//! ROS `map_server` maps (a YAML file naming a PGM or PNG image) as slimepath obstacles.
//!
//! The YAML is read with serde-saphyr into [`RosMapMeta`], as Nav2's `loadMapYaml`
//! (`nav2_map_server/src/map_io.cpp`) reads it: `image`, `resolution`, `origin` (3 numbers),
//! `free_thresh`, `occupied_thresh` and `negate` (an integer or a boolean) are required, `mode`
//! defaults to `trinary`, and other keys are ignored (map_io.cpp only looks up the keys it
//! knows; slimepath ignores them too, with a warning, since a misspelt key would otherwise go
//! unnoticed). A key given twice is refused: yaml-cpp would silently keep one of them.
//!
//! The cells are classified as Nav2's `loadMapFromFile` does (`docs/ecosystem.md`
//! §2.1): shade = the mean of the pixel's red, green and blue (grey counts as all three) over
//! the largest value, occ = `negate` ? shade : 1 − shade, then occupied above
//! `occupied_thresh`, free below `free_thresh`, unknown in between (`trinary` and `scale`
//! classify alike here, `scale`'s intermediate values being neither free nor occupied). The
//! alpha channel, as map_io.cpp uses it: in `trinary` mode it is averaged in as a fourth
//! channel (opaque = the largest value: "average in alpha with color channels in Trinary
//! mode"); in `scale` mode a pixel that is not fully opaque is unknown; `raw` ignores it. In
//! `raw` mode the occupancy in percent is round(shade · 255), unknown above 100. Image row 0 is
//! the map's top edge; `origin` is the pose of the lower-left pixel's corner, and its yaw turns
//! the whole grid about that corner.
//!
//! Occupied cells (and unknown ones, unless asked otherwise: a planner should not drive into
//! space nobody has seen, as Nav2's Smac planner defaults to) become rectangles: runs of cells
//! along each row, merged with identical runs in the rows below, turned by the origin's yaw.
//! The union of the rectangles is exactly the occupied cells, with no simplification (turned,
//! each grows by [`TURN_MARGIN`] so that rounding in the turn leaves no gap between neighbours),
//! and the world's BVH keeps many rectangles cheap.
//!
//! Images: PGM (P2 ASCII and P5 binary, 8 or 16 bit), read by hand, and PNG (every colour type
//! and bit depth: grey, grey + alpha, RGB, RGBA, palette with or without transparency, 1 to 16
//! bits), read with the `png` crate. The kind is told by the file's first bytes, not its name.
//!
//! The modules follow the pipeline: `yaml` (the fields), `pgm` and `png` (the image),
//! `classify` (a pixel to a [`Cell`]), `obstacles` (cells to rectangles).
//!
//! ```
//! use slimepath::io::ros_map::{parse_ros_map, Cell};
//! use std::path::Path;
//!
//! // A 3 × 2 map at 0.5 m: the top row black (occupied), the bottom row white (free).
//! let yaml = "image: m.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n\
//!             occupied_thresh: 0.65\nfree_thresh: 0.196\n";
//! let pgm = b"P2\n3 2\n255\n0 0 0\n255 255 255\n";
//! let grid = parse_ros_map(yaml, Path::new("m.yaml"), pgm)?;
//! assert_eq!((grid.width, grid.height), (3, 2));
//! assert_eq!(grid.cells[3..], [Cell::Occupied; 3]); // row 1 (the image's top row) is the map's top
//! // One rectangle covers the whole occupied row: 1.5 × 0.5 m, centred at (0.75, 0.75).
//! let rects = grid.obstacles(false);
//! assert_eq!(rects.len(), 1);
//! assert_eq!(grid.bounds().max.y, 1.0);
//! # Ok::<(), slimepath::Error>(())
//! ```

mod classify;
mod obstacles;
mod pgm;
mod png;
mod yaml;

use crate::error::{Error, Result};
use crate::geometry::Real;
use classify::classify;
use pgm::{pgm_fields, pgm_header, pgm_pixels};
use png::{png_cells, png_size, PNG_MAGIC};
use std::path::{Path, PathBuf};
use yaml::parse_meta;

/// Largest image accepted, pixels (5,000 × 5,000: at 5 cm, 250 m square). The grid costs one
/// byte a pixel; the pixels themselves are classified as they are read, never stored (except
/// an interlaced PNG's, decoded whole).
pub const MAX_PIXELS: usize = 25_000_000;

/// How much a turned rectangle grows on every side, m: sin and cos put neighbours' shared edges
/// apart by rounding (about 1e-16 of the coordinates, at most 1e-9 m within ±1e7 m), and a gap,
/// however thin, is not an obstacle. Growing makes the obstacles larger, never smaller.
pub const TURN_MARGIN: Real = 1e-6;

/// Largest map_server YAML file, bytes (a handful of `key: value` lines).
pub const MAX_YAML_BYTES: u64 = 1 << 20;

/// Largest image file (PGM or PNG), bytes: a 16-bit binary PGM of [`MAX_PIXELS`] plus room for
/// comments. (An ASCII P2 image of that many pixels can be larger: convert it to binary P5.)
pub const MAX_PGM_BYTES: u64 = 64 << 20;

/// Largest number of rectangles a converted map may have: a map file holds at most
/// [`crate::io::map::MAX_FILE_BYTES`], and a rectangle takes at least 50 bytes of RON. The
/// conversion stops there, so a noisy image costs bounded memory before it is refused.
pub const MAX_RECTANGLES: usize = (crate::io::map::MAX_FILE_BYTES / 50) as usize;

/// The map_server YAML fields.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMapMeta {
    /// The image file, resolved against the YAML file's directory.
    pub image: PathBuf,
    /// m per pixel.
    pub resolution: Real,
    /// Pose of the lower-left pixel's outer corner: x, y (m), yaw (rad, the grid turns with it).
    pub origin: [Real; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy above this is occupied.
    pub occupied_thresh: Real,
    /// Occupancy below this is free.
    pub free_thresh: Real,
    /// `trinary`, `scale` or `raw`.
    pub mode: String,
}

/// Occupancy of one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cell {
    /// Free.
    Free,
    /// Occupied.
    Occupied,
    /// Neither.
    Unknown,
}

/// A classified grid, row 0 at the *bottom* (the map's y axis).
#[derive(Debug, Clone)]
pub struct Grid {
    /// Cells per row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Row-major from the bottom row.
    pub cells: Vec<Cell>,
    /// The YAML fields.
    pub meta: RosMapMeta,
    /// What was accepted but deserves a note on stderr (keys map_server ignores).
    pub warnings: Vec<String>,
}

/// Reads a map_server YAML file and its PGM or PNG image.
///
/// # Errors
/// [`Error::Read`] for an unreadable YAML file, [`Error::Syntax`] with line and column for
/// text that is not YAML or a key given twice, [`Error::Invalid`] naming the field (a missing or
/// bad value; an image that cannot be read, with its resolved path) or the image (a bad header,
/// truncated pixels, too many pixels).
pub fn load_ros_map(yaml: &Path) -> Result<Grid> {
    let text = crate::io::read_capped_text(yaml, MAX_YAML_BYTES, "map_server YAML file")?;
    let (meta, image_loc, warnings) = parse_meta(&text, yaml)?;
    // One message for an image that cannot be opened, naming the path it resolved to (an
    // `Error::Read` would print the OS error twice: in its text and as its source).
    let unreadable = |e: std::io::Error| Error::Invalid {
        path: yaml.to_path_buf(),
        location: image_loc,
        item: "field `image`".into(),
        message: format!("cannot read the image {}: {e}", meta.image.display()),
    };
    // The header comes first: an image too large for the pixel cap is refused from its first
    // bytes, before the file is read (a forged 36 MB header used to cost gigabytes).
    {
        use std::io::Read as _;
        let mut head = Vec::new();
        std::fs::File::open(&meta.image).and_then(|f| f.take(64 << 10).read_to_end(&mut head)).map_err(unreadable)?;
        if head.starts_with(PNG_MAGIC) {
            let (w, h) = png_size(&head, &meta.image)?;
            check_pixel_count(w, h, &meta.image, "PNG image")?;
        } else {
            match pgm_fields(&head, &meta.image) {
                Ok(h) => check_pixel_count(h.width, h.height, &meta.image, "PGM image")?,
                Err(e) if head.len() < 64 << 10 => return Err(e),
                // A header cut off by the 64 KiB window (long comments): judged on the whole file.
                Err(_) => {}
            }
        }
    }
    if std::fs::metadata(&meta.image).map_err(unreadable)?.is_dir() {
        return Err(unreadable(std::io::Error::other("it is a directory")));
    }
    let bytes = crate::io::read_capped(&meta.image, MAX_PGM_BYTES, "map image")?;
    grid(meta, &bytes, warnings)
}

/// [`load_ros_map`] on text and bytes already read: `yaml_text` read from `yaml_path` (which
/// names the file in errors and resolves the image path), `image` the PGM or PNG file's bytes.
///
/// # Errors
/// As [`load_ros_map`], except those about reading files.
pub fn parse_ros_map(yaml_text: &str, yaml_path: &Path, image: &[u8]) -> Result<Grid> {
    let (meta, _, warnings) = parse_meta(yaml_text, yaml_path)?;
    grid(meta, image, warnings)
}

/// The grid of an image's bytes (PNG or PGM, told by the first bytes), each pixel classified as
/// it is read; row 0 at the bottom.
fn grid(meta: RosMapMeta, bytes: &[u8], warnings: Vec<String>) -> Result<Grid> {
    if bytes.starts_with(PNG_MAGIC) {
        let (width, height, cells) = png_cells(bytes, &meta)?;
        return Ok(Grid { width, height, cells, meta, warnings });
    }
    let header = pgm_header(bytes, &meta.image)?;
    let (width, height) = (header.width, header.height);
    let mut cells = vec![Cell::Free; width * height];
    // Image row 0 is the top edge: image row `row` is the grid's row height - 1 - row.
    let mut k = 0;
    pgm_pixels(bytes, &header, &meta.image, |v| {
        let (row, col) = (k / width, k % width);
        cells[(height - 1 - row) * width + col] = classify(v, None, header.maxval, &meta);
        k += 1;
    })?;
    Ok(Grid { width, height, cells, meta, warnings })
}

/// Refuses an empty image or one of more than [`MAX_PIXELS`] pixels, from its size alone.
fn check_pixel_count(width: usize, height: usize, path: &Path, what: &str) -> Result<()> {
    if width == 0 || height == 0 {
        return Err(Error::invalid(path, what, format!("{width} × {height} pixels: the image is empty")));
    }
    width.checked_mul(height).filter(|&n| n <= MAX_PIXELS).map(|_| ()).ok_or_else(|| {
        Error::invalid(
            path,
            what,
            format!("{width} × {height} pixels is more than the {MAX_PIXELS} slimepath accepts (5,000 × 5,000)"),
        )
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// The metadata of a small test map: 0.5 m cells, origin (−1, 2), Nav2's default thresholds.
    pub(crate) fn meta() -> RosMapMeta {
        RosMapMeta {
            image: PathBuf::from("m.pgm"),
            resolution: 0.5,
            origin: [-1.0, 2.0, 0.0],
            negate: false,
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode: "trinary".into(),
        }
    }
}
