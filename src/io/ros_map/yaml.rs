//! The map_server YAML: read with serde-saphyr as Nav2's `loadMapYaml` reads it, then checked.
//!
//! ```yaml
//! image: office.pgm           # resolved against the YAML file's folder
//! resolution: 0.05            # m per pixel, > 0
//! origin: [-10.0, -7.0, 0.0]  # x, y (m) of the lower-left pixel's corner, yaw (rad)
//! negate: 0                   # 0, 1, true or false: whether white is occupied
//! occupied_thresh: 0.65       # occupancy above this is occupied
//! free_thresh: 0.196          # below this is free; 0 ≤ free ≤ occupied ≤ 1
//! mode: trinary               # optional: trinary (default), scale or raw
//! ```
//!
//! The six fields without a default are required; other keys are ignored with a warning (a
//! misspelt `free_tresh` would otherwise go unnoticed), and a key given twice is refused, since
//! yaml-cpp would silently keep one. Errors carry the line and column serde-saphyr reports, and
//! name the field even where serde-saphyr does not (from the key on the reported line).

use super::RosMapMeta;
use crate::error::{Error, Location, Result};
use crate::geometry::Real;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The keys map_server reads.
const KNOWN: [&str; 7] = ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"];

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

/// A serde-saphyr position as ours (`None` for an unknown position, line 0).
fn loc(l: &serde_saphyr::Location) -> Option<Location> {
    (l.line() > 0).then(|| Location { line: l.line() as usize, column: l.column().max(1) as usize })
}

/// The fields of the map_server YAML, with the `image` field's place (for a message about the
/// image file) and warnings about ignored keys.
///
/// # Errors
/// [`Error::Syntax`] for text that is not YAML, a missing field or a key given twice;
/// [`Error::Invalid`] naming the field for a value out of range.
pub(super) fn parse_meta(text: &str, path: &Path) -> Result<(RosMapMeta, Option<Location>, Vec<String>)> {
    let file = deserialize(text, path)?;
    let warnings = ignored_keys(text, path).into_iter().collect();
    let meta = check(&file, path)?;
    Ok((meta, loc(&file.image.referenced), warnings))
}

/// The file as [`MetaFile`], with serde-saphyr's errors turned into messages for a map's author.
fn deserialize(text: &str, path: &Path) -> Result<MetaFile> {
    // A repeated key is an error (yaml-cpp keeps one silently), and no snippet of the source
    // in the message: it names the line and column.
    let mut options = serde_saphyr::options::Options::default();
    options.duplicate_keys = serde_saphyr::options::DuplicateKeyPolicy::Error;
    options.with_snippet = false;
    // serde-saphyr skips a leading BOM itself; the text is an empty document when blank.
    serde_saphyr::from_str_with_options(text, options).map_err(|e| {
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
    })
}

/// The warning about keys map_server does not read, if there are any.
fn ignored_keys(text: &str, path: &Path) -> Option<String> {
    let map = serde_saphyr::from_str::<std::collections::BTreeMap<String, serde::de::IgnoredAny>>(text).ok()?;
    let unknown: Vec<&str> = map.keys().map(String::as_str).filter(|k| !KNOWN.contains(k)).collect();
    (!unknown.is_empty()).then(|| {
        format!(
            "{}: ignored key{} {} (map_server reads only {})",
            path.display(),
            if unknown.len() > 1 { "s" } else { "" },
            unknown.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", "),
            KNOWN.join(", ")
        )
    })
}

/// An [`Error::Invalid`] about field `key` at `at`.
fn invalid(path: &Path, key: &str, at: &serde_saphyr::Location, message: String) -> Error {
    Error::Invalid { path: path.to_path_buf(), location: loc(at), item: format!("field `{key}`"), message }
}

/// A number field that must be finite.
fn finite(path: &Path, key: &str, v: &serde_saphyr::Spanned<Real>) -> Result<Real> {
    if v.value.is_finite() {
        Ok(v.value)
    } else {
        Err(invalid(path, key, &v.referenced, format!("`{}` is not a finite number", v.value)))
    }
}

/// The checked fields, in file order: image, resolution, origin, negate, thresholds, mode.
fn check(file: &MetaFile, path: &Path) -> Result<RosMapMeta> {
    let image = &file.image.value;
    if image.trim().is_empty() {
        return Err(invalid(
            path,
            "image",
            &file.image.referenced,
            "is empty (map_server requires an image file)".into(),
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
    let resolution = finite(path, "resolution", &file.resolution)?;
    if resolution <= 0.0 {
        return Err(invalid(
            path,
            "resolution",
            &file.resolution.referenced,
            format!("must be positive, got {resolution}"),
        ));
    }
    let origin = check_origin(file, path)?;
    let negate = file.negate.value.0.ok_or_else(|| {
        invalid(
            path,
            "negate",
            &file.negate.referenced,
            format!("expected 0, 1, true or false, got `{}`", file.negate.value.1),
        )
    })?;
    let occupied_thresh = finite(path, "occupied_thresh", &file.occupied_thresh)?;
    let free_thresh = finite(path, "free_thresh", &file.free_thresh)?;
    if !(0.0..=1.0).contains(&free_thresh) || !(0.0..=1.0).contains(&occupied_thresh) || free_thresh > occupied_thresh {
        return Err(invalid(
            path,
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
                return Err(invalid(
                    path,
                    "mode",
                    &m.referenced,
                    format!("expected trinary, scale or raw, got `{other}`"),
                ))
            }
        },
    };
    Ok(RosMapMeta { image: image_path, resolution, origin, negate, occupied_thresh, free_thresh, mode })
}

/// `origin`: three finite numbers, x and y within ±1e7 m and the yaw within ±4π rad.
fn check_origin(file: &MetaFile, path: &Path) -> Result<[Real; 3]> {
    let o = &file.origin.value;
    if o.len() != 3 || o.iter().any(|x| !x.is_finite()) {
        return Err(invalid(
            path,
            "origin",
            &file.origin.referenced,
            format!("expected [x, y, yaw], 3 finite numbers, got {o:?}"),
        ));
    }
    // Beyond ±1e7 m the map could not be planned on (`--start` and `--goal` stop there), and
    // beyond a few turns the yaw is certainly a mistake (and loses precision in sin, cos).
    if o[0].abs() > 1e7 || o[1].abs() > 1e7 || o[2].abs() > 4.0 * std::f64::consts::PI {
        return Err(invalid(
            path,
            "origin",
            &file.origin.referenced,
            format!("x and y must be within ±1e7 m and yaw within ±4π rad, got {o:?}"),
        ));
    }
    Ok([o[0], o[1], o[2]])
}

/// serde-saphyr's message without its own " at line L, column C" (the error names the place).
fn strip_location(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Missing, out-of-range and malformed fields each have a message naming the field, at
    /// its line and column.
    #[test]
    fn bad_yaml_names_the_field_and_place() {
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
    }
}
