//! A proptest-based fuzzer for the map parser, the URDF loader and the ROS map importer (runs on
//! stable, in CI).
//!
//! Inputs are random byte strings and random mutations (insert, delete, replace, duplicate a
//! span) of every shipped map and robot. The property: parsing returns `Ok` or an `Error`,
//! never panics. Set `FUZZ_CASES` for a longer run, e.g. `FUZZ_CASES=200000 cargo test --release
//! --test fuzz`. Crashing inputs found so far are kept in `tests/fuzz_regressions/` and replayed
//! by `regressions_do_not_panic`.

mod common;

use proptest::prelude::*;
use slimepath::io::{map, ros_map, urdf};
use std::path::Path;

fn cases() -> u32 {
    std::env::var("FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(300)
}

fn corpus(dir: &str, ext: &str) -> Vec<String> {
    let root = common::root(dir);
    let mut v: Vec<_> = std::fs::read_dir(root)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    v.sort();
    v.iter().map(|p| std::fs::read_to_string(p).unwrap()).collect()
}

#[derive(Debug, Clone)]
enum Mutation {
    Insert(usize, String),
    Delete(usize, usize),
    Replace(usize, String),
    Duplicate(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let text = prop_oneof![
        "[-0-9.eE+]{1,8}".prop_map(String::from),
        Just("NaN".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e400".to_string()),
        Just("(".to_string()),
        Just(")".to_string()),
        Just("[".to_string()),
        Just("]".to_string()),
        Just(",".to_string()),
        Just("<".to_string()),
        Just("/>".to_string()),
        Just("\"".to_string()),
        Just("Some(".to_string()),
        Just("Polygon(vertices: [])".to_string()),
        Just("<joint name=\"j\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"x\"/></joint>".to_string()),
        any::<String>(),
    ];
    prop_oneof![
        (any::<usize>(), text.clone()).prop_map(|(i, s)| Mutation::Insert(i, s)),
        (any::<usize>(), 1usize..40).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<usize>(), text).prop_map(|(i, s)| Mutation::Replace(i, s)),
        (any::<usize>(), 1usize..80).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
    ]
}

fn apply(text: &str, muts: &[Mutation]) -> String {
    let mut s: Vec<char> = text.chars().collect();
    for m in muts {
        let len = s.len().max(1);
        match m {
            Mutation::Insert(i, t) => {
                let at = i % (s.len() + 1);
                s.splice(at..at, t.chars());
            }
            Mutation::Delete(i, n) => {
                let at = i % len;
                let end = (at + n).min(s.len());
                if at < end {
                    s.drain(at..end);
                }
            }
            Mutation::Replace(i, t) => {
                let at = i % len;
                let end = (at + t.chars().count()).min(s.len());
                if at <= end && at <= s.len() {
                    s.splice(at..end, t.chars());
                }
            }
            Mutation::Duplicate(i, n) => {
                let at = i % len;
                let end = (at + n).min(s.len());
                if at < end {
                    let piece: Vec<char> = s[at..end].to_vec();
                    s.splice(end..end, piece);
                }
            }
        }
    }
    s.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_maps_never_panic(which in any::<prop::sample::Index>(), muts in prop::collection::vec(mutation(), 1..6)) {
        let maps = corpus("maps", "ron");
        let text = apply(which.get(maps.as_slice()).as_str(), &muts);
        let _ = map::parse_map(&text, Path::new("fuzz.ron"));
    }

    #[test]
    fn mutated_robots_never_panic(which in any::<prop::sample::Index>(), muts in prop::collection::vec(mutation(), 1..6)) {
        let robots = corpus("robots", "urdf");
        let text = apply(which.get(robots.as_slice()).as_str(), &muts);
        let _ = urdf::parse_robot(&text, Path::new("fuzz.urdf"), &urdf::UrdfOptions::default());
    }

    #[test]
    fn mutated_ros_maps_never_panic(yaml_muts in prop::collection::vec(mutation(), 0..4), pgm_muts in prop::collection::vec(mutation(), 0..4)) {
        let root = common::root("maps/ros");
        let yaml = apply(&std::fs::read_to_string(root.join("office.yaml")).unwrap(), &yaml_muts);
        // The PGM is bytes; mutating its Latin-1 reading keeps every byte value reachable.
        let pgm: String = std::fs::read(root.join("office.pgm")).unwrap().iter().map(|&b| b as char).collect();
        let pgm: Vec<u8> = apply(&pgm, &pgm_muts).chars().map(|c| c as u32 as u8).collect();
        if let Ok(grid) = ros_map::parse_ros_map(&yaml, &root.join("office.yaml"), &pgm) {
            let _ = grid.obstacles(false);
        }
    }

    #[test]
    fn random_pgm_headers_never_panic(
        ascii in any::<bool>(),
        w in 0usize..100_000,
        h in 0usize..100_000,
        maxval in 0u32..70_000,
        data in prop::collection::vec(any::<u8>(), 0..200),
    ) {
        let yaml = "image: m.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
        let mut pgm = format!("P{}\n{w} {h}\n{maxval}\n", if ascii { 2 } else { 5 }).into_bytes();
        pgm.extend(data);
        if let Ok(grid) = ros_map::parse_ros_map(yaml, Path::new("m.yaml"), &pgm) {
            prop_assert_eq!(grid.cells.len(), grid.width * grid.height);
            let _ = grid.obstacles(true);
        }
    }

    #[test]
    fn random_text_never_panics(text in any::<String>()) {
        let _ = ros_map::parse_ros_map(&text, Path::new("fuzz.yaml"), text.as_bytes());
        let _ = map::parse_map(&text, Path::new("fuzz.ron"));
        let _ = urdf::parse_robot(&text, Path::new("fuzz.urdf"), &urdf::UrdfOptions::default());
    }
}

#[test]
fn regressions_do_not_panic() {
    let dir = common::root("tests/fuzz_regressions");
    let Ok(entries) = std::fs::read_dir(&dir) else { return };
    for e in entries {
        let p = e.unwrap().path();
        let text = String::from_utf8_lossy(&std::fs::read(&p).unwrap()).into_owned();
        if p.extension().is_some_and(|x| x == "ron") {
            let _ = map::parse_map(&text, &p);
        } else {
            let _ = urdf::parse_robot(&text, &p, &urdf::UrdfOptions::default());
        }
    }
}
