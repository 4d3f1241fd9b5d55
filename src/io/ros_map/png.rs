//! PNG images, read with the `png` crate: every colour type and bit depth map_server takes.
//!
//! Grey, grey + alpha, RGB, RGBA, and palette images with or without transparency, at 1 to 16
//! bits. Palette and transparency chunks are expanded and low-bit grey widened to 8 bits, as
//! GraphicsMagick presents them to map_io.cpp; 16-bit samples are kept. The size comes from
//! the IHDR chunk ([`png_size`]) and is checked against [`super::MAX_PIXELS`] before any pixel is
//! decoded; rows are classified as they are decoded, except for interlaced images, whose
//! passes must be decoded whole first. The png crate does the decoding; this module only asks
//! it for rows and classifies them.

use super::classify::classify_shade;
use super::{check_pixel_count, Cell, RosMapMeta};
use crate::error::{Error, Result};
use crate::geometry::Real;
use std::path::Path;

/// The eight bytes every PNG file starts with: how an image is told to be PNG (the file's name
/// is not trusted; map_server's GraphicsMagick does the same).
pub(super) const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

/// Width and height from a PNG's IHDR chunk (the first chunk, bytes 16 to 24), before the
/// image is read: the signature (8 bytes), the chunk length (4) and type `IHDR` (4), then the
/// width and height as big-endian 32-bit numbers. A forged header that claims a huge image is
/// refused here, from its first 24 bytes.
pub(super) fn png_size(head: &[u8], path: &Path) -> Result<(usize, usize)> {
    if head.len() < 24 || &head[12..16] != b"IHDR" {
        return Err(Error::invalid(path, "PNG image", "no IHDR header chunk after the signature"));
    }
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize;
    Ok((be(&head[16..20]), be(&head[20..24])))
}

/// A PNG image's classified cells, row 0 at the bottom. Palette images are expanded to RGB(A),
/// transparency chunks to an alpha channel and 1, 2 and 4-bit grey to 8 bits (as GraphicsMagick
/// presents them to map_io.cpp); 16-bit samples are kept.
///
/// A pixel's colour mean is the sum of its colour channels over their count (1 for grey, 3 for
/// RGB), and its alpha, when the image has one, goes to [`classify_shade`] separately. The
/// decoder's own memory is capped at 256 MiB; the pixel cap bounds the grid.
///
/// # Errors
/// [`crate::Error::Invalid`] (item `PNG image`) for a malformed or truncated file.
pub(super) fn png_cells(bytes: &[u8], meta: &RosMapMeta) -> Result<(usize, usize, Vec<Cell>)> {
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
