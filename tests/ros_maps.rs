//! ROS map_server maps (issue 14, item 5): Nav2's own map files import unchanged (PGM and PNG,
//! a rotated origin), the YAML is read as YAML, PNG images of every colour type and bit depth
//! classify as map_server does, and the failures name what is wrong once.

use slimepath::io::ros_map::{self, Cell, Grid};
use slimepath::world::ObstacleShape;
mod common;

use common::{bin, robot_path, root, tmpdir};
use std::path::{Path, PathBuf};

/// `tests/data/ros/NAME`.
fn data(name: &str) -> PathBuf {
    root("tests/data/ros").join(name)
}

fn counts(g: &Grid) -> (usize, usize, usize) {
    let n = |c: Cell| g.cells.iter().filter(|&&x| x == c).count();
    (n(Cell::Occupied), n(Cell::Free), n(Cell::Unknown))
}

/// Whether `p` is strictly inside the rectangle (centre, full size, rotation).
fn in_rect(p: [f64; 2], o: &ObstacleShape) -> bool {
    match o {
        ObstacleShape::Rectangle { center, size, angle } => {
            let (s, c) = angle.sin_cos();
            let (dx, dy) = (p[0] - center[0], p[1] - center[1]);
            let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
            u.abs() < size[0] / 2.0 - 1e-9 && v.abs() < size[1] / 2.0 - 1e-9
        }
        _ => false,
    }
}

#[test]
fn nav2_pgm_maps_import_with_their_cells_and_extents() {
    // (file, width, height, occupied, free, unknown, bounds): the counts were computed
    // independently (a Python reading of the PGM with map_io.cpp's trinary rule).
    type Case = (&'static str, usize, usize, usize, usize, usize, [f64; 4]);
    let cases: [Case; 3] = [
        ("nav2_turtlebot3_world.yaml", 384, 384, 870, 7903, 138683, [-10.0, -10.0, -10.0 + 384.0 * 0.05, 9.2]),
        ("nav2_depot.yaml", 604, 307, 5947, 179481, 0, [0.0, 0.0, 604.0 * 0.05, 307.0 * 0.05]),
        (
            "nav2_warehouse.yaml",
            1006,
            1674,
            30951,
            1422292,
            230801,
            [-15.1, -25.0, -15.1 + 1006.0 * 0.03, -25.0 + 1674.0 * 0.03],
        ),
    ];
    for (file, w, h, occ, free, unk, b) in cases {
        let g = ros_map::load_ros_map(&data(file)).unwrap();
        assert_eq!((g.width, g.height), (w, h), "{file}");
        assert_eq!(counts(&g), (occ, free, unk), "{file}");
        assert!(g.warnings.is_empty(), "{file}: {:?}", g.warnings);
        let bounds = g.bounds();
        let got = [bounds.min.x, bounds.min.y, bounds.max.x, bounds.max.y];
        for k in 0..4 {
            assert!((got[k] - b[k]).abs() < 1e-9, "{file}: bounds {got:?}, expected {b:?}");
        }
        // The rectangles are disjoint and cover exactly the blocking cells: their areas in
        // cells add up to the count, with and without --unknown-free.
        let r = g.meta.resolution;
        for (unknown_free, blocking) in [(false, occ + unk), (true, occ)] {
            let cells: f64 = g
                .obstacles(unknown_free)
                .iter()
                .map(|o| match o {
                    ObstacleShape::Rectangle { size, angle, .. } => {
                        assert_eq!(*angle, 0.0);
                        (size[0] / r).round() * (size[1] / r).round()
                    }
                    other => panic!("{file}: {other:?}"),
                })
                .sum();
            assert_eq!(cells as usize, blocking, "{file}, unknown free {unknown_free}");
        }
    }
}

/// Nav2's map_server test map, bottom row first (1 = occupied, 0 = free), as Nav2's
/// `test_constants.cpp` lists what `loadMapFromFile` must give for `testmap.png`.
const TESTMAP: [&str; 10] = [
    "0000000000",
    "1111001110",
    "1111001110",
    "1000000000",
    "1000000000",
    "1000001100",
    "1000001100",
    "1000001100",
    "1000001100",
    "1000000000",
];

#[test]
fn nav2_testmap_png_with_a_rotated_origin_imports() {
    // Refused before: a PNG image, and origin yaw 1.0.
    let g = ros_map::load_ros_map(&data("nav2_testmap.yaml")).unwrap();
    assert_eq!((g.width, g.height, g.meta.origin), (10, 10, [2.0, 3.0, 1.0]));
    for (row, want) in TESTMAP.iter().enumerate() {
        for (col, ch) in want.chars().enumerate() {
            let expect = if ch == '1' { Cell::Occupied } else { Cell::Free };
            assert_eq!(g.cells[row * 10 + col], expect, "cell ({col}, {row})");
        }
    }
    // The bounds are the box around the turned 1 m square.
    let (s, c) = 1.0f64.sin_cos();
    let b = g.bounds();
    let want = [2.0 - s, 3.0, 2.0 + c, 3.0 + s + c];
    let got = [b.min.x, b.min.y, b.max.x, b.max.y];
    for k in 0..4 {
        assert!((got[k] - want[k]).abs() < 1e-12, "bounds {got:?}, expected {want:?}");
    }
    let obstacles = g.obstacles(false);
    let walls = g.outside_walls();
    assert_eq!(walls.len(), 4);
    assert_eq!(&obstacles[..4], &walls[..]);
    let cells = &obstacles[4..];
    assert!(cells.iter().all(|o| matches!(o, ObstacleShape::Rectangle { angle, .. } if *angle == 1.0)));
    // Turned, each rectangle is grown by 1 µm a side: sizes are whole cells plus 2 µm, and
    // together the cell rectangles cover the occupied cells (29 of the 100).
    let mut area = 0.0;
    for o in cells {
        let ObstacleShape::Rectangle { size, .. } = o else { unreachable!() };
        for s in size {
            let k = ((s - 2e-6) / 0.1).round();
            assert!((s - 2e-6 - k * 0.1).abs() < 1e-12, "{size:?}");
        }
        area += ((size[0] - 2e-6) / 0.1).round() * ((size[1] - 2e-6) / 0.1).round();
    }
    assert_eq!(area as usize, g.cells.iter().filter(|&&c| c == Cell::Occupied).count());
    assert_eq!(area as usize, TESTMAP.iter().map(|r| r.matches('1').count()).sum::<usize>());
    let to_map = |u: f64, v: f64| [2.0 + c * u - s * v, 3.0 + s * u + c * v];
    // Every cell centre is in a cell rectangle exactly when it is occupied, and in no wall.
    for row in 0..10 {
        for col in 0..10 {
            let p = to_map((col as f64 + 0.5) * 0.1, (row as f64 + 0.5) * 0.1);
            let inside = cells.iter().filter(|o| in_rect(p, o)).count();
            assert_eq!(inside, (g.cells[row * 10 + col] == Cell::Occupied) as usize, "cell ({col}, {row})");
            assert!(!walls.iter().any(|w| in_rect(p, w)), "cell ({col}, {row}) in a wall");
        }
    }
    // Everything in the bounds outside the image is in a wall.
    for i in 0..=50 {
        for j in 0..=50 {
            let p = [want[0] + (want[2] - want[0]) * i as f64 / 50.0, want[1] + (want[3] - want[1]) * j as f64 / 50.0];
            let (dx, dy) = (p[0] - 2.0, p[1] - 3.0);
            let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
            if !(-1e-6..=1.0 + 1e-6).contains(&u) || !(-1e-6..=1.0 + 1e-6).contains(&v) {
                assert!(walls.iter().any(|w| in_rect(p, w)), "{p:?} outside the image is not blocked");
            }
        }
    }
    // The command line imports it, and the map loads.
    let d = tmpdir("testmap");
    let out = d.join("testmap.ron");
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(data("nav2_testmap.yaml"))
        // Free cells (col 2, row 5) and (col 4, row 3) in the map frame.
        .args(["--start", &pose(to_map(0.25, 0.55)), "--goal", &pose(to_map(0.45, 0.35)), "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let map = slimepath::io::map::load_map(&out).unwrap();
    let mb = map.world.bounds();
    assert_eq!([mb.min.x, mb.min.y, mb.max.x, mb.max.y], got);
}

fn pose(p: [f64; 2]) -> String {
    format!("{},{}", p[0], p[1])
}

const DEPOT: &str = "image: nav2_depot.pgm\nmode: trinary\nresolution: 0.05\norigin: [0.0, 0.0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";

#[test]
fn valid_yaml_the_hand_parser_refused_reads_as_the_same_map() {
    let yaml = data("nav2_depot.yaml");
    let image = std::fs::read(data("nav2_depot.pgm")).unwrap();
    assert_eq!(std::fs::read_to_string(&yaml).unwrap(), DEPOT);
    let reference = ros_map::parse_ros_map(DEPOT, &yaml, &image).unwrap();
    let variants = [
        ("a block list for origin", DEPOT.replace("origin: [0.0, 0.0, 0]", "origin:\n  - 0.0\n  - 0.0\n  - 0")),
        (
            "one flow mapping",
            "{image: nav2_depot.pgm, mode: trinary, resolution: 0.05, origin: [0.0, 0.0, 0], negate: 0, \
             occupied_thresh: 0.65, free_thresh: 0.25}\n"
                .to_string(),
        ),
        ("a UTF-8 BOM", format!("\u{feff}{DEPOT}")),
        ("a %YAML 1.2 / --- header", format!("%YAML 1.2\n---\n{DEPOT}")),
        ("comments and a document end", format!("# saved by map_saver\n{DEPOT}... # end\n")),
        (
            "negate as a boolean, quoted strings",
            DEPOT.replace("negate: 0", "negate: false").replace("trinary", "'trinary'"),
        ),
    ];
    for (what, text) in &variants {
        let g = ros_map::parse_ros_map(text, &yaml, &image).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(g.meta, reference.meta, "{what}");
        assert_eq!(g.cells, reference.cells, "{what}");
    }
    // A quoted image name containing `#` is the whole name (the hand parser cut it at the `#`).
    let hash = DEPOT.replace("image: nav2_depot.pgm", "image: \"depot #2.pgm\"  # the second floor");
    let g = ros_map::parse_ros_map(&hash, &yaml, &image).unwrap();
    assert_eq!(g.meta.image, data("depot #2.pgm"));
    assert_eq!(g.cells, reference.cells);
}

#[test]
fn a_key_given_twice_is_refused_where_it_repeats() {
    let text = format!("{DEPOT}resolution: 0.1\n");
    let e = ros_map::parse_ros_map(&text, Path::new("m.yaml"), b"").unwrap_err().to_string();
    assert!(e.starts_with("m.yaml:8:1: key `resolution` is given twice"), "{e}");
}

#[test]
fn unknown_keys_are_ignored_as_map_server_does_with_a_warning() {
    let image = std::fs::read(data("nav2_depot.pgm")).unwrap();
    let text = format!("{DEPOT}free_tresh: 0.3\nsaved_by: map_saver\n");
    let g = ros_map::parse_ros_map(&text, Path::new("m.yaml"), &image).unwrap();
    assert_eq!(g.meta.free_thresh, 0.25);
    assert_eq!(g.warnings.len(), 1);
    assert!(g.warnings[0].contains("ignored keys `free_tresh`, `saved_by`"), "{:?}", g.warnings);
}

#[test]
fn yaml_errors_name_the_line_column_and_field() {
    let p = Path::new("m.yaml");
    let err = |t: String| ros_map::parse_ros_map(&t, p, b"").unwrap_err().to_string();
    let cases = [
        (DEPOT.replace("resolution: 0.05\n", ""), "missing field `resolution` (map_server requires it)"),
        (DEPOT.replace("0.05", "fine"), "m.yaml:3:13: "),
        (DEPOT.replace("[0.0, 0.0, 0]", "[0.0, 0.0]"), "m.yaml:4:9: field `origin`: expected [x, y, yaw]"),
        (DEPOT.replace("[0.0, 0.0, 0]", "[0.0, 0.0, 100]"), "m.yaml:4:9: field `origin`: x and y must be within"),
        (DEPOT.replace("negate: 0", "negate: 2"), "m.yaml:5:9: field `negate`: expected 0, 1, true or false, got `2`"),
        (DEPOT.replace("mode: trinary", "mode: binary"), "m.yaml:2:7: field `mode`: expected trinary, scale or raw"),
        (DEPOT.replace("nav2_depot.pgm", "''"), "m.yaml:1:8: field `image`: is empty"),
        (String::new(), "m.yaml:1:1: the file is empty"),
    ];
    for (text, want) in cases {
        let e = err(text);
        assert!(e.contains(want), "`{e}` lacks `{want}`");
    }
}

/// A PNG of `width` × `height` pixels in the given colour type and depth.
fn png_bytes(
    (width, height): (u32, u32),
    color: png::ColorType,
    depth: png::BitDepth,
    data: &[u8],
    palette: Option<(&[u8], Option<&[u8]>)>,
) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut e = png::Encoder::new(&mut out, width, height);
        e.set_color(color);
        e.set_depth(depth);
        if let Some((p, trns)) = palette {
            e.set_palette(p.to_vec());
            if let Some(t) = trns {
                e.set_trns(t.to_vec());
            }
        }
        let mut w = e.write_header().unwrap();
        w.write_image_data(data).unwrap();
    }
    out
}

#[test]
fn png_colour_types_and_bit_depths_classify_as_map_server_does() {
    use png::{BitDepth as D, ColorType as C};
    // 2 × 2, top row black and white, bottom row map_saver's grey 205 and white: the grid, bottom
    // row first, is unknown, free, occupied, free.
    let want = vec![Cell::Unknown, Cell::Free, Cell::Occupied, Cell::Free];
    let yaml = "image: m.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let grey = [0u8, 255, 205, 255];
    let wide = |v: &[u8]| v.iter().flat_map(|&x| [x, x]).collect::<Vec<u8>>(); // 16-bit: x · 257
    let rgb =
        |v: &[u8], alpha: Option<u8>| v.iter().flat_map(|&x| [x, x, x].into_iter().chain(alpha)).collect::<Vec<u8>>();
    let palette = [0u8, 0, 0, 255, 255, 255, 205, 205, 205];
    let images = [
        ("grey 8", png_bytes((2, 2), C::Grayscale, D::Eight, &grey, None)),
        ("grey 16", png_bytes((2, 2), C::Grayscale, D::Sixteen, &wide(&grey), None)),
        (
            "grey + alpha 8",
            png_bytes((2, 2), C::GrayscaleAlpha, D::Eight, &[0, 255, 255, 255, 205, 255, 255, 255], None),
        ),
        (
            "grey + alpha 16",
            png_bytes((2, 2), C::GrayscaleAlpha, D::Sixteen, &wide(&[0, 255, 255, 255, 205, 255, 255, 255]), None),
        ),
        ("RGB 8", png_bytes((2, 2), C::Rgb, D::Eight, &rgb(&grey, None), None)),
        ("RGB 16", png_bytes((2, 2), C::Rgb, D::Sixteen, &wide(&rgb(&grey, None)), None)),
        ("RGBA 8", png_bytes((2, 2), C::Rgba, D::Eight, &rgb(&grey, Some(255)), None)),
        ("RGBA 16", png_bytes((2, 2), C::Rgba, D::Sixteen, &wide(&rgb(&grey, Some(255))), None)),
        ("palette 8", png_bytes((2, 2), C::Indexed, D::Eight, &[0, 1, 2, 1], Some((&palette, None)))),
        // 2-bit palette indices, a row padded to a byte: 0 1 | 2 1.
        ("palette 2", png_bytes((2, 2), C::Indexed, D::Two, &[0b0001_0000, 0b1001_0000], Some((&palette, None)))),
        (
            "palette + opaque tRNS",
            png_bytes((2, 2), C::Indexed, D::Eight, &[0, 1, 2, 1], Some((&palette, Some(&[255, 255, 255])))),
        ),
    ];
    // With an alpha channel (opaque here), trinary mode averages it in as a fourth channel, as
    // map_io.cpp does: the grey 205 becomes shade (3 · 205 + 255) / 4 / 255, occ 0.147: free.
    let want_alpha = vec![Cell::Free, Cell::Free, Cell::Occupied, Cell::Free];
    for (what, bytes) in &images {
        let g = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!((g.width, g.height), (2, 2), "{what}");
        let alpha = what.contains("alpha") || what.contains("RGBA") || what.contains("tRNS");
        assert_eq!(g.cells, if alpha { want_alpha.clone() } else { want.clone() }, "{what}");
        // Scale mode ignores an opaque alpha.
        let scale = yaml.replace("negate: 0", "negate: 0\nmode: scale");
        assert_eq!(ros_map::parse_ros_map(&scale, Path::new("m.yaml"), bytes).unwrap().cells, want, "{what}, scale");
    }
    // 1-bit grey expands to 0 and 255: top row black, white; bottom row white, black.
    let one = png_bytes((2, 2), C::Grayscale, D::One, &[0b0100_0000, 0b1000_0000], None);
    let g = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &one).unwrap();
    assert_eq!(g.cells, vec![Cell::Free, Cell::Occupied, Cell::Occupied, Cell::Free]);
    // RGB is averaged: pure red has shade 1/3, occ 2/3 > 0.65: occupied; yellow, occ 1/3: unknown.
    let colours = png_bytes((2, 1), C::Rgb, D::Eight, &[255, 0, 0, 255, 255, 0], None);
    let g = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &colours).unwrap();
    assert_eq!(g.cells, vec![Cell::Occupied, Cell::Unknown]);
    // Alpha, as map_io.cpp: trinary averages it in (white, transparent: occ 1/4, unknown; white,
    // alpha 230: occ 0.025, free); scale makes any pixel that is not opaque unknown.
    let alpha = png_bytes((2, 1), C::Rgba, D::Eight, &[255, 255, 255, 0, 255, 255, 255, 230], None);
    let g = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &alpha).unwrap();
    assert_eq!(g.cells, vec![Cell::Unknown, Cell::Free]);
    let scale = yaml.replace("negate: 0", "negate: 0\nmode: scale");
    let g = ros_map::parse_ros_map(&scale, Path::new("m.yaml"), &alpha).unwrap();
    assert_eq!(g.cells, vec![Cell::Unknown, Cell::Unknown]);
    // A palette entry made transparent by tRNS is alpha 0 too.
    let trns = png_bytes((2, 1), C::Indexed, D::Eight, &[1, 1], Some((&palette, Some(&[255, 0]))));
    let g = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &trns).unwrap();
    assert_eq!(g.cells, vec![Cell::Unknown, Cell::Unknown]);
}

#[test]
fn bad_png_images_are_refused_with_what_is_wrong() {
    let yaml = "image: m.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let good = png_bytes((4, 4), png::ColorType::Grayscale, png::BitDepth::Eight, &[255; 16], None);
    let err = |b: &[u8]| ros_map::parse_ros_map(yaml, Path::new("m.yaml"), b).unwrap_err().to_string();
    assert!(err(&good[..good.len() - 20]).starts_with("m.png: PNG image: "), "{}", err(&good[..good.len() - 20]));
    // A header claiming 100,000 × 100,000 pixels is refused from the header alone.
    let mut huge = good.clone();
    huge[16..20].copy_from_slice(&100_000u32.to_be_bytes());
    huge[20..24].copy_from_slice(&100_000u32.to_be_bytes());
    assert!(err(&huge).contains("100000 × 100000 pixels is more than"), "{}", err(&huge));
    assert!(err(&good[..20]).contains("no IHDR"), "{}", err(&good[..20]));
}

#[test]
fn a_missing_image_is_one_message_naming_the_resolved_path() {
    let d = tmpdir("missing");
    let yaml = d.join("map.yaml");
    std::fs::write(&yaml, DEPOT.replace("nav2_depot.pgm", "maps/nowhere.png")).unwrap();
    let out = d.join("out.ron");
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(&yaml)
        .args(["--start", "1,1", "--goal", "2,2", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(3), "{err}");
    let resolved = d.join("maps/nowhere.png");
    assert!(
        err.contains(&format!("map.yaml:1:8: field `image`: cannot read the image {}", resolved.display())),
        "{err}"
    );
    assert_eq!(err.matches("No such file").count(), 1, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!out.exists());
}

/// CRC-32 (ISO-HDLC) for PNG chunks, bit by bit.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}

/// An Adam7-interlaced 8-bit grey PNG of 2 × 2 pixels (the encoder writes no interlaced images):
/// pass 1 holds pixel (0, 0), pass 6 pixel (1, 0), pass 7 the bottom row; each pass line starts
/// with filter byte 0, in one stored (uncompressed) deflate block.
fn interlaced_png(px: [u8; 4]) -> Vec<u8> {
    let raw = [0, px[0], 0, px[1], 0, px[2], px[3]];
    let mut z = vec![0x78, 0x01, 0x01, raw.len() as u8, 0, !(raw.len() as u8), 0xff];
    z.extend_from_slice(&raw);
    let (mut a, mut b) = (1u32, 0u32);
    for &x in &raw {
        a = (a + x as u32) % 65521;
        b = (b + a) % 65521;
    }
    z.extend_from_slice(&((b << 16) | a).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut chunk = |kind: &[u8], data: &[u8]| {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    };
    chunk(b"IHDR", &[0, 0, 0, 2, 0, 0, 0, 2, 8, 0, 0, 0, 1]);
    chunk(b"IDAT", &z);
    chunk(b"IEND", &[]);
    out
}

#[test]
fn an_interlaced_png_reads_like_the_plain_one() {
    let yaml = "image: m.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let px = [0, 255, 205, 255];
    let plain = png_bytes((2, 2), png::ColorType::Grayscale, png::BitDepth::Eight, &px, None);
    let a = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &plain).unwrap();
    let b = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &interlaced_png(px)).unwrap();
    assert_eq!(b.cells, vec![Cell::Unknown, Cell::Free, Cell::Occupied, Cell::Free]);
    assert_eq!(a.cells, b.cells);
}

#[test]
fn cut_or_corrupted_pngs_are_refused_without_a_panic() {
    let yaml = std::fs::read_to_string(data("nav2_testmap.yaml")).unwrap();
    let png = std::fs::read(data("testmap.png")).unwrap();
    let parse = |b: &[u8]| ros_map::parse_ros_map(&yaml, &data("nav2_testmap.yaml"), b);
    assert!(parse(&png).is_ok());
    // Every prefix short of the IEND chunk is refused (the last 12 bytes are IEND).
    for n in 0..png.len() - 12 {
        assert!(parse(&png[..n]).is_err(), "{n} bytes");
    }
    // Every byte changed, with the chunk checksums left as they are: refused or read, never a panic.
    for i in 0..png.len() {
        for x in [0x01u8, 0x80, 0xff] {
            let mut b = png.clone();
            b[i] ^= x;
            if let Ok(g) = parse(&b) {
                assert_eq!(g.cells.len(), g.width * g.height);
            }
        }
    }
}

#[test]
fn the_command_line_prints_the_warning_about_ignored_keys() {
    let d = tmpdir("warn");
    std::fs::copy(data("nav2_depot.pgm"), d.join("nav2_depot.pgm")).unwrap();
    let yaml = d.join("depot.yaml");
    std::fs::write(&yaml, format!("{DEPOT}occupied_threshold: 0.7\n")).unwrap();
    let out = d.join("depot.ron");
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(&yaml)
        .args(["--start", "5,5", "--goal", "6,6", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("warning: ") && err.contains("ignored key `occupied_threshold`"), "{err}");
    assert!(out.exists());
}

#[test]
fn a_turned_origin_turns_every_rectangle_and_the_map_still_plans() {
    // TurtleBot3's world with origin yaw 0.5 instead of 0: the same rectangles, turned about
    // the origin (-10, -10) and grown by 1 µm a side, after the four outside walls.
    let text = std::fs::read_to_string(data("nav2_turtlebot3_world.yaml")).unwrap();
    let image = std::fs::read(data("nav2_turtlebot3_world.pgm")).unwrap();
    let turned = text.replace("0.000000]", "0.5]");
    assert_ne!(turned, text);
    let yaml = data("nav2_turtlebot3_world.yaml");
    let flat = ros_map::parse_ros_map(&text, &yaml, &image).unwrap().obstacles(false);
    let grid = ros_map::parse_ros_map(&turned, &yaml, &image).unwrap();
    let rotated = grid.obstacles(false);
    assert_eq!(rotated.len(), flat.len() + 4);
    let (s, c) = 0.5f64.sin_cos();
    for (a, b) in flat.iter().zip(&rotated[4..]) {
        let (
            ObstacleShape::Rectangle { center: ca, size: sa, .. },
            ObstacleShape::Rectangle { center: cb, size: sb, angle },
        ) = (a, b)
        else {
            panic!("{a:?} {b:?}")
        };
        let (dx, dy) = (ca[0] + 10.0, ca[1] + 10.0);
        let want = [-10.0 + c * dx - s * dy, -10.0 + s * dx + c * dy];
        assert!((cb[0] - want[0]).abs() < 1e-9 && (cb[1] - want[1]).abs() < 1e-9, "{cb:?} vs {want:?}");
        assert!((sb[0] - sa[0] - 2e-6).abs() < 1e-12 && (sb[1] - sa[1] - 2e-6).abs() < 1e-12);
        assert_eq!(*angle, 0.5);
    }
    // Imported and planned: the point robot's certified path between two free points of the
    // turned world (image points (8.2, 9.5) and (11.8, 10.5) m from the origin).
    let d = tmpdir("turned");
    std::fs::copy(data("nav2_turtlebot3_world.pgm"), d.join("nav2_turtlebot3_world.pgm")).unwrap();
    std::fs::write(d.join("turned.yaml"), &turned).unwrap();
    let to_map = |u: f64, v: f64| [-10.0 + c * u - s * v, -10.0 + s * u + c * v];
    let (ron, plan) = (d.join("turned.ron"), d.join("plan.json"));
    let o = bin()
        .args(["import-ros", "--yaml"])
        .arg(d.join("turned.yaml"))
        .args([&format!("--start={}", pose(to_map(8.2, 9.5))), &format!("--goal={}", pose(to_map(11.8, 10.5)))])
        .arg("--out")
        .arg(&ron)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let robot = robot_path("point.urdf");
    let o = bin()
        .args(["plan", "--seed", "1", "--map"])
        .arg(&ron)
        .arg("--robot")
        .arg(&robot)
        .arg("--out")
        .arg(&plan)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report: serde_json::Value = serde_json::from_slice(&std::fs::read(&plan).unwrap()).unwrap();
    assert_eq!(report["feasible"], true);
}
