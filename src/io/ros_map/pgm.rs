//! PGM images, read by hand: P2 (ASCII) and P5 (binary), 8 or 16 bits per pixel.
//!
//! ```text
//! P5            magic: P2 ASCII, P5 binary
//! # comment     comments and whitespace anywhere in the header
//! 200 140       width height
//! 255           maxval (above 255: two bytes per pixel, big-endian)
//! <pixels>      one whitespace byte, then width × height values, row 0 at the top
//! ```
//!
//! The header is parsed and the pixel count checked against [`super::MAX_PIXELS`] before
//! anything is allocated, and the pixels are passed one by one to a closure that classifies
//! them ([`pgm_pixels`]), so an image is never held as numbers. Truncated data, values above
//! maxval and non-numbers are errors naming the image.

use super::check_pixel_count;
use crate::error::{Error, Result};
use std::path::Path;

/// A PGM header: the image's size, maxval, kind and where its pixels start. Read once from the
/// first bytes (to refuse a huge image unread) and again from the whole file.
pub(super) struct PgmHeader {
    /// Pixels per row.
    pub(super) width: usize,
    /// Rows.
    pub(super) height: usize,
    /// The largest pixel value.
    pub(super) maxval: u32,
    /// P2 (ASCII) rather than P5.
    ascii: bool,
    /// Offset of the byte after the maxval field: P5 pixels start one byte later, P2 pixels
    /// after any whitespace.
    pos: usize,
}

/// Parses the header and checks the pixel count against [`MAX_PIXELS`], before anything is
/// allocated: the grid is sized from the header, so a forged width × height must be refused
/// before it becomes an allocation.
pub(super) fn pgm_header(bytes: &[u8], path: &Path) -> Result<PgmHeader> {
    let h = pgm_fields(bytes, path)?;
    check_pixel_count(h.width, h.height, path, "PGM image")?;
    Ok(h)
}

/// The header's fields (magic, width, height, maxval), unchecked against [`MAX_PIXELS`].
/// Each field may be preceded by whitespace and `#` comments running to the end of the line;
/// a zero or missing field, or a maxval above 65535, is an error naming the field.
pub(super) fn pgm_fields(bytes: &[u8], path: &Path) -> Result<PgmHeader> {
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
///
/// P2 pixels are whitespace-separated decimal numbers; P5 pixels start after exactly one
/// whitespace byte following maxval, one byte each (maxval ≤ 255) or two, big-endian. Only
/// width × height values are read: data after them is ignored (in a P2 file it must still be
/// ASCII).
pub(super) fn pgm_pixels(bytes: &[u8], h: &PgmHeader, path: &Path, mut f: impl FnMut(u32)) -> Result<()> {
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

/// A PGM image: width, height, maxval and the pixels, row 0 at the top (for tests: the loader
/// itself never keeps the pixels).
#[cfg(test)]
fn parse_pgm(bytes: &[u8], path: &Path) -> Result<(usize, usize, u32, Vec<u32>)> {
    let h = pgm_header(bytes, path)?;
    let mut pixels = Vec::new();
    pgm_pixels(bytes, &h, path, |v| pixels.push(v))?;
    Ok((h.width, h.height, h.maxval, pixels))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A P2 image with a comment reads row by row from the top; each header or pixel defect is
    /// its own message.
    #[test]
    fn headers_pixels_and_their_errors() {
        let (w, h, max, px) = parse_pgm(b"P2\n# c\n2 2\n255\n0 0\n255 255\n", Path::new("t.pgm")).unwrap();
        assert_eq!((w, h, max, px), (2, 2, 255, vec![0, 0, 255, 255]));
        let img = |b: &[u8]| parse_pgm(b, Path::new("m.pgm")).unwrap_err().to_string();
        assert!(img(b"P6\n1 1\n255\n\0\0\0").contains("neither a PGM"), "{}", img(b"P6\n1 1\n255\n\0\0\0"));
        assert!(img(b"P5\n4 4\n255\n\0\0").contains("truncated"));
        assert!(img(b"P2\n2 1\n255\n0 300\n").contains("above maxval"));
        assert!(img(b"P5\n100000 100000\n255\n").contains("more than"));
    }
}
