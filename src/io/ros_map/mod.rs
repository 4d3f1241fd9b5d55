//! ROS `map_server` maps (a YAML file naming a PGM or PNG image) as slimepath obstacles.
//!
//! The YAML is read with serde-saphyr into [`RosMapMeta`], as Nav2's `loadMapYaml`
//! (`nav2_map_server/src/map_io.cpp`) reads it: `image`, `resolution`, `origin` (3 numbers),
//! `free_thresh`, `occupied_thresh` and `negate` (an integer or a boolean) are required, `mode`
//! defaults to `trinary`, and other keys are ignored (map_io.cpp only looks up the keys it
//! knows; slimepath ignores them too, with a warning, since a misspelt key would otherwise go
//! unnoticed). A key given twice is refused: yaml-cpp would silently keep one of them.
//!
//! The cells are classified as Nav2's `loadMapFromFile` does (`../shared/docs/ecosystem.md`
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

use crate::error::{Error, Location, Result};
use crate::geometry::{Point, Real};
use crate::world::{Bounds, ObstacleShape};
use serde::Deserialize;
use std::path::{Path, PathBuf};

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

/// A pixel's cell, from the mean of its colour channels `mean` (0 to `maxval`) and its alpha
/// (`None` without an alpha channel), as Nav2's `loadMapFromFile` computes it (module docs).
fn classify(mean: u32, alpha: Option<u32>, maxval: u32, meta: &RosMapMeta) -> Cell {
    classify_shade(mean as Real, alpha, maxval, meta)
}

fn classify_shade(mean: Real, alpha: Option<u32>, maxval: u32, meta: &RosMapMeta) -> Cell {
    let max = maxval as Real;
    let occ = match meta.mode.as_str() {
        "raw" => {
            // map_io.cpp: occ_percent = round(shade * 255), alpha ignored.
            let percent = (mean / max * 255.0).round();
            if percent > 100.0 {
                return Cell::Unknown;
            }
            percent / 100.0
        }
        mode => {
            let shade = match alpha {
                // map_io.cpp, trinary: alpha is a fourth channel in the mean.
                Some(a) if mode == "trinary" => (3.0 * mean + a as Real) / (4.0 * max),
                // map_io.cpp, scale: a pixel that is not opaque is unknown.
                Some(a) if a != maxval => return Cell::Unknown,
                _ => mean / max,
            };
            if meta.negate {
                shade
            } else {
                1.0 - shade
            }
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

/// The map_server YAML as written: every field with where it is, for the messages.
#[derive(Deserialize)]
struct MetaFile {
    image: serde_saphyr::Spanned<String>,
    resolution: serde_saphyr::Spanned<Real>,
    origin: serde_saphyr::Spanned<Vec<Real>>,
    negate: serde_saphyr::Spanned<Negate>,
    occupied_thresh: serde_saphyr::Spanned<Real>,
    free_thresh: serde_saphyr::Spanned<Real>,
    mode: Option<serde_saphyr::Spanned<String>>,
}

/// `negate`: map_io.cpp reads it as an integer, else as a boolean.
struct Negate(Option<bool>, String);

impl<'de> Deserialize<'de> for Negate {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Negate;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("0, 1, true or false")
            }
            fn visit_bool<E>(self, v: bool) -> std::result::Result<Negate, E> {
                Ok(Negate(Some(v), v.to_string()))
            }
            fn visit_i64<E>(self, v: i64) -> std::result::Result<Negate, E> {
                Ok(Negate(
                    match v {
                        0 => Some(false),
                        1 => Some(true),
                        _ => None,
                    },
                    v.to_string(),
                ))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> std::result::Result<Negate, E> {
                match i64::try_from(v) {
                    Ok(i) => self.visit_i64(i),
                    Err(_) => Ok(Negate(None, v.to_string())),
                }
            }
            fn visit_f64<E>(self, v: f64) -> std::result::Result<Negate, E> {
                Ok(Negate(None, v.to_string()))
            }
            fn visit_str<E>(self, v: &str) -> std::result::Result<Negate, E> {
                Ok(Negate(
                    match v.to_ascii_lowercase().as_str() {
                        "0" | "false" => Some(false),
                        "1" | "true" => Some(true),
                        _ => None,
                    },
                    v.to_string(),
                ))
            }
        }
        d.deserialize_any(V)
    }
}

/// The fields of the map_server YAML, with the `image` field's place (for a message about the
/// image file) and warnings about ignored keys.
fn parse_meta(text: &str, path: &Path) -> Result<(RosMapMeta, Option<Location>, Vec<String>)> {
    const KNOWN: [&str; 7] = ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"];
    // A repeated key is an error (yaml-cpp keeps one silently), and no snippet of the source
    // in the message: it names the line and column.
    let mut options = serde_saphyr::options::Options::default();
    options.duplicate_keys = serde_saphyr::options::DuplicateKeyPolicy::Error;
    options.with_snippet = false;
    let loc = |l: &serde_saphyr::Location| {
        (l.line() > 0).then(|| Location { line: l.line() as usize, column: l.column().max(1) as usize })
    };
    // serde-saphyr skips a leading BOM itself; the text is an empty document when blank.
    let file: MetaFile = serde_saphyr::from_str_with_options(text, options).map_err(|e| {
        let location = e.location().as_ref().and_then(loc);
        let message = strip_location(&e.without_snippet().to_string());
        let message = if let Some(key) = message.strip_prefix("duplicate mapping key: ") {
            // serde-saphyr's hint about its options means nothing to the map's author.
            let key = key.split(", set DuplicateKeyPolicy").next().unwrap_or(key);
            format!("key `{key}` is given twice (map_server would keep one of them silently)")
        } else if message.starts_with("missing field") {
            format!("{message} (map_server requires it)")
        } else if text.trim_start_matches('\u{feff}').trim().is_empty() {
            "the file is empty; expected map_server's fields (image, resolution, origin, negate, occupied_thresh, \
             free_thresh)"
                .into()
        } else {
            // serde-saphyr does not say which field a bad value is for; its line does.
            let key = location
                .and_then(|l| text.lines().nth(l.line - 1))
                .and_then(|line| line.split_once(':'))
                .map(|(k, _)| k.trim().trim_start_matches('\u{feff}').trim_matches(|c| c == '"' || c == '\''))
                .filter(|k| !k.is_empty() && !k.contains(['{', '[', ',']));
            match key {
                Some(k) => format!("field `{k}`: {message}"),
                None => message,
            }
        };
        Error::Syntax { path: path.to_path_buf(), location, message }
    })?;
    let mut warnings = Vec::new();
    if let Ok(map) = serde_saphyr::from_str::<std::collections::BTreeMap<String, serde::de::IgnoredAny>>(text) {
        let unknown: Vec<&str> = map.keys().map(String::as_str).filter(|k| !KNOWN.contains(k)).collect();
        if !unknown.is_empty() {
            warnings.push(format!(
                "{}: ignored key{} {} (map_server reads only {})",
                path.display(),
                if unknown.len() > 1 { "s" } else { "" },
                unknown.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", "),
                KNOWN.join(", ")
            ));
        }
    }
    let invalid = |key: &str, at: &serde_saphyr::Location, message: String| Error::Invalid {
        path: path.to_path_buf(),
        location: loc(at),
        item: format!("field `{key}`"),
        message,
    };
    let finite = |key: &str, v: &serde_saphyr::Spanned<Real>| {
        if v.value.is_finite() {
            Ok(v.value)
        } else {
            Err(invalid(key, &v.referenced, format!("`{}` is not a finite number", v.value)))
        }
    };
    let image = &file.image.value;
    if image.trim().is_empty() {
        return Err(invalid("image", &file.image.referenced, "is empty (map_server requires an image file)".into()));
    }
    let image_path = {
        let p = PathBuf::from(image);
        if p.is_absolute() {
            p
        } else {
            path.parent().unwrap_or(Path::new(".")).join(p)
        }
    };
    let resolution = finite("resolution", &file.resolution)?;
    if resolution <= 0.0 {
        return Err(invalid("resolution", &file.resolution.referenced, format!("must be positive, got {resolution}")));
    }
    let o = &file.origin.value;
    if o.len() != 3 || o.iter().any(|x| !x.is_finite()) {
        return Err(invalid(
            "origin",
            &file.origin.referenced,
            format!("expected [x, y, yaw], 3 finite numbers, got {o:?}"),
        ));
    }
    // Beyond ±1e7 m the map could not be planned on (`--start` and `--goal` stop there), and
    // beyond a few turns the yaw is certainly a mistake (and loses precision in sin, cos).
    if o[0].abs() > 1e7 || o[1].abs() > 1e7 || o[2].abs() > 4.0 * std::f64::consts::PI {
        return Err(invalid(
            "origin",
            &file.origin.referenced,
            format!("x and y must be within ±1e7 m and yaw within ±4π rad, got {o:?}"),
        ));
    }
    let negate = file.negate.value.0.ok_or_else(|| {
        invalid(
            "negate",
            &file.negate.referenced,
            format!("expected 0, 1, true or false, got `{}`", file.negate.value.1),
        )
    })?;
    let occupied_thresh = finite("occupied_thresh", &file.occupied_thresh)?;
    let free_thresh = finite("free_thresh", &file.free_thresh)?;
    if !(0.0..=1.0).contains(&free_thresh) || !(0.0..=1.0).contains(&occupied_thresh) || free_thresh > occupied_thresh {
        return Err(invalid(
            "free_thresh",
            &file.free_thresh.referenced,
            format!("need 0 ≤ free_thresh ≤ occupied_thresh ≤ 1, got {free_thresh} and {occupied_thresh}"),
        ));
    }
    let mode = match &file.mode {
        None => "trinary".to_string(),
        Some(m) => match m.value.as_str() {
            "trinary" | "scale" | "raw" => m.value.clone(),
            other => {
                return Err(invalid("mode", &m.referenced, format!("expected trinary, scale or raw, got `{other}`")))
            }
        },
    };
    let meta = RosMapMeta {
        image: image_path,
        resolution,
        origin: [o[0], o[1], o[2]],
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    };
    Ok((meta, loc(&file.image.referenced), warnings))
}

/// serde-saphyr's message without its own " at line L, column C" (the error names the place).
fn strip_location(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

/// The eight bytes every PNG file starts with.
const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

/// Width and height from a PNG's IHDR chunk (the first chunk, bytes 16 to 24), before the
/// image is read.
fn png_size(head: &[u8], path: &Path) -> Result<(usize, usize)> {
    if head.len() < 24 || &head[12..16] != b"IHDR" {
        return Err(Error::invalid(path, "PNG image", "no IHDR header chunk after the signature"));
    }
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize;
    Ok((be(&head[16..20]), be(&head[20..24])))
}

/// A PNG image's classified cells, row 0 at the bottom. Palette images are expanded to RGB(A),
/// transparency chunks to an alpha channel and 1, 2 and 4-bit grey to 8 bits (as GraphicsMagick
/// presents them to map_io.cpp); 16-bit samples are kept.
fn png_cells(bytes: &[u8], meta: &RosMapMeta) -> Result<(usize, usize, Vec<Cell>)> {
    let path = &meta.image;
    let bad = |e: png::DecodingError| Error::invalid(path, "PNG image", e.to_string());
    let (w, h) = png_size(bytes, path)?;
    check_pixel_count(w, h, path, "PNG image")?;
    let mut decoder = png::Decoder::new_with_limits(
        std::io::Cursor::new(bytes),
        // The decoder's own buffers (a row or two, the text chunks); the pixel cap above bounds
        // the image itself.
        png::Limits { bytes: 256 << 20 },
    );
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().map_err(bad)?;
    let (width, height) = (reader.info().width as usize, reader.info().height as usize);
    let (color, depth) = reader.output_color_type();
    let channels = color.samples();
    let sixteen = depth == png::BitDepth::Sixteen;
    let maxval = if sixteen { 65535 } else { 255 };
    let has_alpha = matches!(color, png::ColorType::GrayscaleAlpha | png::ColorType::Rgba);
    let colour = if has_alpha { channels - 1 } else { channels };
    let mut cells = vec![Cell::Free; width * height];
    let mut classify_row = |row: usize, data: &[u8]| {
        let sample = |i: usize| -> u32 {
            if sixteen {
                u16::from_be_bytes([data[2 * i], data[2 * i + 1]]) as u32
            } else {
                data[i] as u32
            }
        };
        let out = &mut cells[(height - 1 - row) * width..(height - row) * width];
        for (col, cell) in out.iter_mut().enumerate() {
            let base = col * channels;
            let sum: u32 = (0..colour).map(|c| sample(base + c)).sum();
            let alpha = has_alpha.then(|| sample(base + colour));
            *cell = classify_shade(sum as Real / colour as Real, alpha, maxval, meta);
        }
    };
    if reader.info().interlaced {
        // Adam7 rows come pass by pass: decode the whole image, then classify it.
        let size = reader.output_buffer_size().ok_or_else(|| Error::invalid(path, "PNG image", "too large"))?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf).map_err(bad)?;
        for (row, data) in buf.chunks_exact(info.line_size).take(height).enumerate() {
            classify_row(row, data);
        }
    } else {
        let mut row = 0;
        while let Some(r) = reader.next_row().map_err(bad)? {
            classify_row(row, r.data());
            row += 1;
        }
        if row < height {
            return Err(Error::invalid(path, "PNG image", format!("truncated: {row} of {height} rows")));
        }
    }
    Ok((width, height, cells))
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
    check_pixel_count(h.width, h.height, path, "PGM image")?;
    Ok(h)
}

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

/// The header's fields (magic, width, height, maxval), unchecked against [`MAX_PIXELS`].
fn pgm_fields(bytes: &[u8], path: &Path) -> Result<PgmHeader> {
    let bad = |message: String| Error::invalid(path, "PGM image", message);
    if bytes.len() < 2 || bytes[0] != b'P' || !(bytes[1] == b'2' || bytes[1] == b'5') {
        return Err(bad("neither a PGM (magic number P2 or P5) nor a PNG image".into()));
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
    /// The map's bounds, m: the image's extent in the map frame, or with a turned origin the
    /// axis-aligned box around the turned image (see [`Grid::outside_walls`]).
    pub fn bounds(&self) -> Bounds {
        let [x, y, yaw] = self.meta.origin;
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        if yaw == 0.0 {
            return Bounds { min: Point::new(x, y), max: Point::new(x + w, y + h) };
        }
        let corners = self.corners();
        let (mut min, mut max) = (corners[0], corners[0]);
        for c in &corners[1..] {
            min = Point::new(min.x.min(c.x), min.y.min(c.y));
            max = Point::new(max.x.max(c.x), max.y.max(c.y));
        }
        Bounds { min, max }
    }

    /// The image's corners in the map frame, counter-clockwise from the origin, m.
    fn corners(&self) -> [Point; 4] {
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)].map(|(u, v)| self.to_map(u, v))
    }

    /// A point of the image's own frame (m from the lower-left corner, along its rows and
    /// columns) in the map frame: turned by the origin's yaw, then moved to the origin.
    fn to_map(&self, u: Real, v: Real) -> Point {
        let [x, y, yaw] = self.meta.origin;
        if yaw == 0.0 {
            return Point::new(x + u, y + v);
        }
        let (s, c) = yaw.sin_cos();
        Point::new(x + c * u - s * v, y + s * u + c * v)
    }

    /// With a turned origin, what lies inside [`Grid::bounds`] but outside the image is not
    /// known, and no map_server planner may go there (the costmap is the image), so it blocks
    /// whatever `--unknown-free` says: four rectangles along the image's sides, each as long as
    /// its side plus twice the bounds' diagonal and as thick as that diagonal, turned with the
    /// image. They cover the whole outside within the bounds at every yaw, with no sliver left
    /// where a corner triangle would be thin. Empty without a turn.
    pub fn outside_walls(&self) -> Vec<ObstacleShape> {
        let yaw = self.meta.origin[2];
        if yaw == 0.0 {
            return Vec::new();
        }
        let r = self.meta.resolution;
        let (w, h) = (self.width as Real * r, self.height as Real * r);
        let d = (w * w + h * h).sqrt();
        // Centre (image frame) and size (along the image's x and y) of each wall.
        let walls = [
            ((w / 2.0, -d / 2.0), (w + 2.0 * d, d)),
            ((w / 2.0, h + d / 2.0), (w + 2.0 * d, d)),
            ((-d / 2.0, h / 2.0), (d, h + 2.0 * d)),
            ((w + d / 2.0, h / 2.0), (d, h + 2.0 * d)),
        ];
        walls
            .iter()
            .map(|&((u, v), (sw, sh))| {
                let c = self.to_map(u, v);
                ObstacleShape::Rectangle {
                    center: [c.x, c.y],
                    size: [sw + 2.0 * TURN_MARGIN, sh + 2.0 * TURN_MARGIN],
                    angle: yaw,
                }
            })
            .collect()
    }

    /// The cells that block (occupied, and unknown unless `unknown_is_free`) as rectangles whose
    /// union is exactly those cells: runs along each row, merged downwards with identical runs in
    /// the next rows. With a turned origin they turn with the image (each grown by
    /// [`TURN_MARGIN`]) and come after the [`Grid::outside_walls`]; unturned they are
    /// axis-aligned and there are no walls.
    pub fn obstacles(&self, unknown_is_free: bool) -> Vec<ObstacleShape> {
        self.obstacles_at_most(unknown_is_free, usize::MAX).unwrap_or_default()
    }

    /// [`Grid::obstacles`], or `None` as soon as there are more than `max` rectangles (so a noisy
    /// image is refused at bounded cost; see [`MAX_RECTANGLES`]).
    pub fn obstacles_at_most(&self, unknown_is_free: bool, max: usize) -> Option<Vec<ObstacleShape>> {
        let blocks = |c: Cell| c == Cell::Occupied || (c == Cell::Unknown && !unknown_is_free);
        let r = self.meta.resolution;
        let yaw = self.meta.origin[2];
        let mut out = self.outside_walls();
        // Open rectangles: (first column, end column, first row).
        let mut open: Vec<(usize, usize, usize)> = Vec::new();
        let emit = |(c0, c1, r0): (usize, usize, usize), r1: usize, out: &mut Vec<ObstacleShape>| {
            let (w, h) = ((c1 - c0) as Real * r, (r1 - r0) as Real * r);
            // Unturned, the centre is summed as it always was, so the maps stay bit for bit.
            let center = if yaw == 0.0 {
                let [ox, oy, _] = self.meta.origin;
                [ox + c0 as Real * r + w / 2.0, oy + r0 as Real * r + h / 2.0]
            } else {
                let c = self.to_map(c0 as Real * r + w / 2.0, r0 as Real * r + h / 2.0);
                [c.x, c.y]
            };
            let grow = if yaw == 0.0 { 0.0 } else { 2.0 * TURN_MARGIN };
            out.push(ObstacleShape::Rectangle { center, size: [w + grow, h + grow], angle: yaw });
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
        let grid = Grid { width: 5, height: 4, cells: cells.clone(), meta: meta(), warnings: Vec::new() };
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
        assert_eq!(classify(0, None, 255, &m), Cell::Occupied); // black
        assert_eq!(classify(254, None, 255, &m), Cell::Free); // white
        assert_eq!(classify(205, None, 255, &m), Cell::Unknown); // map_saver's grey
        let negated = RosMapMeta { negate: true, ..meta() };
        assert_eq!(classify(0, None, 255, &negated), Cell::Free);
        let raw = RosMapMeta { mode: "raw".into(), ..meta() };
        assert_eq!(classify(100, None, 255, &raw), Cell::Occupied);
        assert_eq!(classify(0, None, 255, &raw), Cell::Free);
        assert_eq!(classify(101, None, 255, &raw), Cell::Unknown);
        // 16-bit raw: the percent is round(shade · 255), as map_io.cpp computes it.
        assert_eq!(classify(25700, None, 65535, &raw), Cell::Occupied); // 100 %
        assert_eq!(classify(25957, None, 65535, &raw), Cell::Unknown); // 101 %
                                                                       // Alpha: trinary averages it in (white, transparent: shade 3/4, occ 0.25, unknown at
                                                                       // free_thresh 0.196); scale makes a pixel that is not opaque unknown; raw ignores it.
        assert_eq!(classify(255, Some(0), 255, &m), Cell::Unknown);
        assert_eq!(classify(255, Some(255), 255, &m), Cell::Free);
        assert_eq!(classify(0, Some(0), 255, &m), Cell::Occupied);
        let scale = RosMapMeta { mode: "scale".into(), ..meta() };
        assert_eq!(classify(255, Some(254), 255, &scale), Cell::Unknown);
        assert_eq!(classify(255, Some(255), 255, &scale), Cell::Free);
        assert_eq!(classify(0, Some(0), 255, &raw), Cell::Free);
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
        assert!(
            msg(&ok.replace("resolution: 0.05\n", "")).contains("missing field `resolution` (map_server requires it)")
        );
        let m = msg(&ok.replace("0.05", "-1"));
        assert!(m.contains("map.yaml:2:13") && m.contains("must be positive"), "{m}");
        assert_eq!(parse_meta(&ok.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.5]"), p).unwrap().0.origin, [0.0, 0.0, 0.5]);
        assert!(msg(&ok.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0]")).contains("expected [x, y, yaw]"));
        assert!(msg(&ok.replace("negate: 0", "negate: maybe")).contains("field `negate`"));
        assert_eq!(parse_meta(&ok.replace("m.pgm", "m.png"), p).unwrap().0.image, Path::new("m.png"));
        let m = msg(&format!("{ok}garbage line\n"));
        assert!(m.starts_with("map.yaml:7:"), "{m}");
        assert!(msg(&ok.replace("0.25", "0.9")).contains("free_thresh"));
        let img = |b: &[u8]| parse_pgm(b, Path::new("m.pgm")).unwrap_err().to_string();
        assert!(img(b"P6\n1 1\n255\n\0\0\0").contains("neither a PGM"), "{}", img(b"P6\n1 1\n255\n\0\0\0"));
        assert!(img(b"P5\n4 4\n255\n\0\0").contains("truncated"));
        assert!(img(b"P2\n2 1\n255\n0 300\n").contains("above maxval"));
        assert!(img(b"P5\n100000 100000\n255\n").contains("more than"));
    }
}
