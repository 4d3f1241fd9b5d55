//! ROS `map_server` maps (a YAML file naming a PGM image) as slimepath obstacles.
//!
//! The cells are classified as Nav2's `map_io.cpp` does (`../shared/docs/ecosystem.md` §2.1):
//! shade = pixel / max value, occ = `negate` ? shade : 1 − shade, then occupied above
//! `occupied_thresh`, free below `free_thresh`, unknown in between (`trinary` and `scale`
//! classify alike here); in `raw` mode the pixel value is the occupancy in percent. Image row 0
//! is the map's top edge; `origin` is the pose of the lower-left pixel's corner.
//!
//! Occupied cells (and unknown ones, unless asked otherwise: a planner should not drive into
//! space nobody has seen, as Nav2's Smac planner defaults to) become axis-aligned rectangles:
//! runs of cells along each row, merged with identical runs in the rows below. The union of the
//! rectangles is exactly the occupied cells, with no simplification, and the world's BVH keeps
//! many rectangles cheap.
//!
//! Only PGM images (P2 ASCII and P5 binary, 8 or 16 bit) are read, by hand: an image decoder
//! would cost the build over a minute. A PNG map converts losslessly with
//! `convert map.png map.pgm` (ImageMagick) or `gm convert`.

use crate::error::{Error, Location, Result};
use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape};
use std::path::{Path, PathBuf};

/// Largest image accepted, pixels (5,000 × 5,000: at 5 cm, 250 m square). The grid costs one
/// byte a pixel; the pixels themselves are classified as they are read, never stored.
pub const MAX_PIXELS: usize = 25_000_000;

/// Largest map_server YAML file, bytes (a handful of `key: value` lines).
pub const MAX_YAML_BYTES: u64 = 1 << 20;

/// Largest PGM file, bytes: a 16-bit binary image of [`MAX_PIXELS`] plus room for comments.
/// (An ASCII P2 image of that many pixels can be larger: convert it to binary P5.)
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
    /// Pose of the lower-left pixel: x, y (m), yaw (rad).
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
}

/// Reads a map_server YAML file and its PGM image.
///
/// # Errors
/// [`Error::Read`] for missing files, [`Error::Syntax`] with line and column for a YAML line
/// that is not `key: value`, [`Error::Invalid`] naming the field (a missing or bad value, a
/// non-zero origin yaw, a PNG image) or the image (a bad header, truncated pixels).
pub fn load_ros_map(yaml: &Path) -> Result<Grid> {
    let text = crate::io::read_capped_text(yaml, MAX_YAML_BYTES, "map_server YAML file")?;
    let meta = parse_meta(&text, yaml)?;
    // The header comes first: an image too large for the pixel cap is refused from its first
    // bytes, before the file is read (a forged 36 MB header used to cost gigabytes).
    {
        use std::io::Read as _;
        let read_err = |source| Error::Read { path: meta.image.clone(), source };
        let mut head = Vec::new();
        std::fs::File::open(&meta.image).map_err(read_err)?.take(64 << 10).read_to_end(&mut head).map_err(read_err)?;
        match pgm_fields(&head, &meta.image) {
            Ok(h) => check_pixel_count(&h, &meta.image)?,
            Err(e) if head.len() < 64 << 10 => return Err(e),
            // A header cut off by the 64 KiB window (long comments): judged on the whole file.
            Err(_) => {}
        }
    }
    let bytes = crate::io::read_capped(&meta.image, MAX_PGM_BYTES, "PGM image")?;
    grid(meta, &bytes)
}

/// [`load_ros_map`] on text and bytes already read: `yaml_text` read from `yaml_path` (which
/// names the file in errors and resolves the image path), `image` the PGM file's bytes.
///
/// # Errors
/// As [`load_ros_map`], except [`Error::Read`].
pub fn parse_ros_map(yaml_text: &str, yaml_path: &Path, image: &[u8]) -> Result<Grid> {
    grid(parse_meta(yaml_text, yaml_path)?, image)
}

fn grid(meta: RosMapMeta, bytes: &[u8]) -> Result<Grid> {
    let header = pgm_header(bytes, &meta.image)?;
    let (width, height) = (header.width, header.height);
    let mut cells = vec![Cell::Free; width * height];
    // Image row 0 is the top edge: image row `row` is the grid's row height - 1 - row.
    let mut k = 0;
    pgm_pixels(bytes, &header, &meta.image, |v| {
        let (row, col) = (k / width, k % width);
        cells[(height - 1 - row) * width + col] = classify(v, header.maxval, &meta);
        k += 1;
    })?;
    Ok(Grid { width, height, cells, meta })
}

fn classify(value: u32, maxval: u32, meta: &RosMapMeta) -> Cell {
    let occ = if meta.mode == "raw" {
        if value > 100 {
            return Cell::Unknown;
        }
        value as Real / 100.0
    } else {
        let shade = value as Real / maxval as Real;
        if meta.negate {
            shade
        } else {
            1.0 - shade
        }
    };
    if occ > meta.occupied_thresh {
        Cell::Occupied
    } else if occ < meta.free_thresh {
        Cell::Free
    } else {
        Cell::Unknown
    }
}

/// The flat `key: value` YAML of map_server (comments, quotes and `[a, b, c]` lists).
fn parse_meta(text: &str, path: &Path) -> Result<RosMapMeta> {
    let mut fields: Vec<(String, String, Location)> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("");
        if line.trim().is_empty() {
            continue;
        }
        let Some(colon) = line.find(':') else {
            let column = line.len() - line.trim_start().len() + 1;
            return Err(Error::Syntax {
                path: path.to_path_buf(),
                location: Some(Location { line: i + 1, column }),
                message: format!("expected `key: value`, found `{}`", line.trim()),
            });
        };
        let key = line[..colon].trim().to_string();
        let value = line[colon + 1..].trim().trim_matches(|c| c == '"' || c == '\'').to_string();
        fields.push((key, value, Location { line: i + 1, column: colon + 2 }));
    }
    let get = |key: &str| fields.iter().find(|(k, _, _)| k == key);
    let invalid = |key: &str, loc: Option<Location>, message: String| Error::Invalid {
        path: path.to_path_buf(),
        location: loc,
        item: format!("field `{key}`"),
        message,
    };
    let required = |key: &str| get(key).ok_or_else(|| invalid(key, None, "missing (map_server requires it)".into()));
    let number = |key: &str| -> Result<Real> {
        let (_, v, loc) = required(key)?;
        v.parse::<Real>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| invalid(key, Some(*loc), format!("`{v}` is not a finite number")))
    };
    let (_, image, _) = required("image")?;
    if image.to_ascii_lowercase().ends_with(".png") {
        return Err(invalid(
            "image",
            get("image").map(|f| f.2),
            format!("`{image}` is a PNG; slimepath reads PGM only (convert it losslessly: `convert {image} map.pgm`)"),
        ));
    }
    let image_path = {
        let p = PathBuf::from(image);
        if p.is_absolute() {
            p
        } else {
            path.parent().unwrap_or(Path::new(".")).join(p)
        }
    };
    let resolution = number("resolution")?;
    if resolution <= 0.0 {
        return Err(invalid(
            "resolution",
            get("resolution").map(|f| f.2),
            format!("must be positive, got {resolution}"),
        ));
    }
    let (_, origin_text, origin_loc) = required("origin")?;
    let parts: Vec<&str> =
        origin_text.trim_start_matches('[').trim_end_matches(']').split(',').map(str::trim).collect();
    let origin: Vec<Real> = parts.iter().filter_map(|p| p.parse::<Real>().ok()).filter(|x| x.is_finite()).collect();
    if origin.len() != 3 || parts.len() != 3 {
        return Err(invalid("origin", Some(*origin_loc), format!("expected [x, y, yaw], got `{origin_text}`")));
    }
    if origin[2].abs() > 1e-9 {
        return Err(invalid(
            "origin",
            Some(*origin_loc),
            format!("a rotated map (yaw {} rad) is not supported; re-save it with yaw 0", origin[2]),
        ));
    }
    let (_, negate_text, negate_loc) = required("negate")?;
    let negate = match negate_text.to_ascii_lowercase().as_str() {
        "0" | "false" => false,
        "1" | "true" => true,
        other => {
            return Err(invalid("negate", Some(*negate_loc), format!("expected 0, 1, true or false, got `{other}`")))
        }
    };
    let occupied_thresh = number("occupied_thresh")?;
    let free_thresh = number("free_thresh")?;
    if !(0.0..=1.0).contains(&free_thresh) || !(0.0..=1.0).contains(&occupied_thresh) || free_thresh > occupied_thresh {
        return Err(invalid(
            "free_thresh",
            get("free_thresh").map(|f| f.2),
            format!("need 0 ≤ free_thresh ≤ occupied_thresh ≤ 1, got {free_thresh} and {occupied_thresh}"),
        ));
    }
    let mode = match get("mode") {
        None => "trinary".to_string(),
        Some((_, m, loc)) => match m.as_str() {
            "trinary" | "scale" | "raw" => m.clone(),
            other => return Err(invalid("mode", Some(*loc), format!("expected trinary, scale or raw, got `{other}`"))),
        },
    };
    Ok(RosMapMeta {
        image: image_path,
        resolution,
        origin: [origin[0], origin[1], origin[2]],
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// A PGM header: the image's size, maxval, kind and where its pixels start.
struct PgmHeader {
    width: usize,
    height: usize,
    maxval: u32,
    ascii: bool,
    /// Offset of the byte after the maxval field.
    pos: usize,
}

/// Parses the header and checks the pixel count against [`MAX_PIXELS`], before anything is
/// allocated.
fn pgm_header(bytes: &[u8], path: &Path) -> Result<PgmHeader> {
    let h = pgm_fields(bytes, path)?;
    check_pixel_count(&h, path)?;
    Ok(h)
}

fn check_pixel_count(h: &PgmHeader, path: &Path) -> Result<()> {
    let (width, height) = (h.width, h.height);
    width.checked_mul(height).filter(|&n| n <= MAX_PIXELS).map(|_| ()).ok_or_else(|| {
        Error::invalid(
            path,
            "PGM image",
            format!("{width} × {height} pixels is more than the {MAX_PIXELS} slimepath accepts (5,000 × 5,000)"),
        )
    })
}

/// The header's fields (magic, width, height, maxval), unchecked against [`MAX_PIXELS`].
fn pgm_fields(bytes: &[u8], path: &Path) -> Result<PgmHeader> {
    let bad = |message: String| Error::invalid(path, "PGM image", message);
    if bytes.len() < 2 || bytes[0] != b'P' || !(bytes[1] == b'2' || bytes[1] == b'5') {
        return Err(bad("not a PGM file (expected the magic number P2 or P5)".into()));
    }
    let ascii = bytes[1] == b'2';
    // Header: magic, width, height, maxval, separated by whitespace and # comments.
    let mut pos = 2;
    let mut header = [0usize; 3];
    for (k, field) in ["width", "height", "maxval"].iter().enumerate() {
        loop {
            while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            if pos < bytes.len() && bytes[pos] == b'#' {
                while pos < bytes.len() && bytes[pos] != b'\n' {
                    pos += 1;
                }
            } else {
                break;
            }
        }
        let start = pos;
        while pos < bytes.len() && bytes[pos].is_ascii_digit() {
            pos += 1;
        }
        header[k] = std::str::from_utf8(&bytes[start..pos])
            .ok()
            .and_then(|s| s.parse().ok())
            .filter(|&v| v > 0)
            .ok_or_else(|| bad(format!("bad or missing {field} in the header")))?;
    }
    let [width, height, maxval] = header;
    if maxval > 65535 {
        return Err(bad(format!("maxval {maxval} is above 65535")));
    }
    Ok(PgmHeader { width, height, maxval: maxval as u32, ascii, pos })
}

/// Calls `f` with every pixel value in file order (row 0 at the top).
fn pgm_pixels(bytes: &[u8], h: &PgmHeader, path: &Path, mut f: impl FnMut(u32)) -> Result<()> {
    let bad = |message: String| Error::invalid(path, "PGM image", message);
    let (width, height, n) = (h.width, h.height, h.width * h.height);
    let bytes_per = if h.maxval > 255 { 2 } else { 1 };
    if h.ascii {
        let text = std::str::from_utf8(&bytes[h.pos..]).map_err(|_| bad("non-ASCII data in a P2 image".into()))?;
        let mut count = 0;
        for token in text.split_ascii_whitespace().take(n) {
            let v: u32 = token.parse().map_err(|_| bad(format!("pixel `{token}` is not a number")))?;
            if v > h.maxval {
                return Err(bad(format!("pixel {v} is above maxval {}", h.maxval)));
            }
            f(v);
            count += 1;
        }
        if count < n {
            return Err(bad(format!("truncated: {count} of {n} pixels")));
        }
    } else {
        // Exactly one whitespace byte separates the header from the pixels.
        let data = bytes.get(h.pos + 1..).unwrap_or(&[]);
        if data.len() < n * bytes_per {
            return Err(bad(format!("truncated: {} pixel bytes for {width} × {height}", data.len())));
        }
        if bytes_per == 1 {
            data[..n].iter().for_each(|&b| f(b as u32));
        } else {
            data[..2 * n].chunks_exact(2).for_each(|c| f(u16::from_be_bytes([c[0], c[1]]) as u32));
        }
    }
    Ok(())
}

/// A PGM image: width, height, maxval and the pixels, row 0 at the top.
#[cfg(test)]
fn parse_pgm(bytes: &[u8], path: &Path) -> Result<(usize, usize, u32, Vec<u32>)> {
    let h = pgm_header(bytes, path)?;
    let mut pixels = Vec::new();
    pgm_pixels(bytes, &h, path, |v| pixels.push(v))?;
    Ok((h.width, h.height, h.maxval, pixels))
}

impl Grid {
    /// The map's bounds: the image's extent in the map frame, m.
    pub fn bounds(&self) -> Bounds {
        let [x, y, _] = self.meta.origin;
        let r = self.meta.resolution;
        Bounds { min: Point::new(x, y), max: Point::new(x + self.width as Real * r, y + self.height as Real * r) }
    }

    /// The cells that block (occupied, and unknown unless `unknown_is_free`) as axis-aligned
    /// rectangles whose union is exactly those cells: runs along each row, merged downwards
    /// with identical runs in the next rows.
    pub fn obstacles(&self, unknown_is_free: bool) -> Vec<ObstacleShape> {
        self.obstacles_at_most(unknown_is_free, usize::MAX).unwrap_or_default()
    }

    /// [`Grid::obstacles`], or `None` as soon as there are more than `max` rectangles (so a noisy
    /// image is refused at bounded cost; see [`MAX_RECTANGLES`]).
    pub fn obstacles_at_most(&self, unknown_is_free: bool, max: usize) -> Option<Vec<ObstacleShape>> {
        let blocks = |c: Cell| c == Cell::Occupied || (c == Cell::Unknown && !unknown_is_free);
        let r = self.meta.resolution;
        let [ox, oy, _] = self.meta.origin;
        let mut out = Vec::new();
        // Open rectangles: (first column, end column, first row).
        let mut open: Vec<(usize, usize, usize)> = Vec::new();
        let emit = |(c0, c1, r0): (usize, usize, usize), r1: usize, out: &mut Vec<ObstacleShape>| {
            let (w, h) = ((c1 - c0) as Real * r, (r1 - r0) as Real * r);
            out.push(ObstacleShape::Rectangle {
                center: [ox + c0 as Real * r + w / 2.0, oy + r0 as Real * r + h / 2.0],
                size: [w, h],
                angle: 0.0,
            });
        };
        for row in 0..=self.height {
            let mut runs = Vec::new();
            if row < self.height {
                let cells = &self.cells[row * self.width..(row + 1) * self.width];
                let mut c = 0;
                while c < self.width {
                    if blocks(cells[c]) {
                        let c0 = c;
                        while c < self.width && blocks(cells[c]) {
                            c += 1;
                        }
                        runs.push((c0, c));
                    } else {
                        c += 1;
                    }
                }
            }
            // Both lists are sorted by column; a run continues an open rectangle with the same
            // columns, the rest close or open.
            let mut next_open = Vec::with_capacity(runs.len());
            let mut k = 0;
            for &(c0, c1) in &runs {
                while k < open.len() && (open[k].0, open[k].1) < (c0, c1) {
                    emit(open[k], row, &mut out);
                    k += 1;
                }
                if k < open.len() && (open[k].0, open[k].1) == (c0, c1) {
                    next_open.push(open[k]);
                    k += 1;
                } else {
                    next_open.push((c0, c1, row));
                }
            }
            for &o in &open[k..] {
                emit(o, row, &mut out);
            }
            open = next_open;
            if out.len() + open.len() > max {
                return None;
            }
        }
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meta() -> RosMapMeta {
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

    #[test]
    fn rectangles_cover_exactly_the_blocking_cells() {
        // 5 × 4, bottom row first: an L of occupied cells, one unknown cell.
        use Cell::{Free as F, Occupied as O, Unknown as U};
        #[rustfmt::skip]
        let cells = vec![
            O, O, F, F, F,
            O, O, F, U, F,
            O, F, F, F, O,
            O, O, O, F, O,
        ];
        let grid = Grid { width: 5, height: 4, cells: cells.clone(), meta: meta() };
        for unknown_is_free in [false, true] {
            let rects = grid.obstacles(unknown_is_free);
            // Every cell centre is inside exactly one rectangle if it blocks, else in none.
            for row in 0..4 {
                for col in 0..5 {
                    let (x, y) = (-1.0 + (col as Real + 0.5) * 0.5, 2.0 + (row as Real + 0.5) * 0.5);
                    let inside = rects
                        .iter()
                        .filter(|o| match o {
                            ObstacleShape::Rectangle { center, size, .. } => {
                                (x - center[0]).abs() < size[0] / 2.0 && (y - center[1]).abs() < size[1] / 2.0
                            }
                            _ => false,
                        })
                        .count();
                    let c = cells[row * 5 + col];
                    let blocks = c == O || (c == U && !unknown_is_free);
                    assert_eq!(inside, blocks as usize, "cell ({col}, {row}), unknown free {unknown_is_free}");
                }
            }
        }
        // The 2 × 2 block at the bottom left merges into one rectangle.
        assert!(grid.obstacles(true).contains(&ObstacleShape::Rectangle {
            center: [-0.5, 2.5],
            size: [1.0, 1.0],
            angle: 0.0
        }));
    }

    #[test]
    fn nav2_classification_and_the_row_flip() {
        let m = meta();
        assert_eq!(classify(0, 255, &m), Cell::Occupied); // black
        assert_eq!(classify(254, 255, &m), Cell::Free); // white
        assert_eq!(classify(205, 255, &m), Cell::Unknown); // map_saver's grey
        let negated = RosMapMeta { negate: true, ..meta() };
        assert_eq!(classify(0, 255, &negated), Cell::Free);
        let raw = RosMapMeta { mode: "raw".into(), ..meta() };
        assert_eq!(classify(100, 255, &raw), Cell::Occupied);
        assert_eq!(classify(0, 255, &raw), Cell::Free);
        assert_eq!(classify(101, 255, &raw), Cell::Unknown);
        // A 2 × 2 P2 image whose top row is black: the grid's top row (row 1) is occupied.
        let (w, h, max, px) = parse_pgm(b"P2\n# c\n2 2\n255\n0 0\n255 255\n", Path::new("t.pgm")).unwrap();
        assert_eq!((w, h, max, px), (2, 2, 255, vec![0, 0, 255, 255]));
    }

    #[test]
    fn bad_yaml_and_images_name_the_field_and_place() {
        let p = Path::new("map.yaml");
        let msg = |t: &str| parse_meta(t, p).unwrap_err().to_string();
        let ok = "image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
        assert!(parse_meta(ok, p).is_ok());
        assert!(msg(&ok.replace("resolution: 0.05\n", "")).contains("field `resolution`: missing"));
        let m = msg(&ok.replace("0.05", "-1"));
        assert!(m.contains("map.yaml:2:12") && m.contains("must be positive"), "{m}");
        assert!(msg(&ok.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.5]")).contains("rotated map"));
        assert!(msg(&ok.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0]")).contains("expected [x, y, yaw]"));
        assert!(msg(&ok.replace("negate: 0", "negate: maybe")).contains("field `negate`"));
        assert!(msg(&ok.replace("m.pgm", "m.png")).contains("PGM only"));
        assert!(msg(&format!("{ok}garbage line\n")).contains("map.yaml:7:1"));
        assert!(msg(&ok.replace("0.25", "0.9")).contains("free_thresh"));
        let img = |b: &[u8]| parse_pgm(b, Path::new("m.pgm")).unwrap_err().to_string();
        assert!(img(b"P6\n1 1\n255\n\0\0\0").contains("not a PGM"));
        assert!(img(b"P5\n4 4\n255\n\0\0").contains("truncated"));
        assert!(img(b"P2\n2 1\n255\n0 300\n").contains("above maxval"));
        assert!(img(b"P5\n100000 100000\n255\n").contains("more than"));
    }
}
