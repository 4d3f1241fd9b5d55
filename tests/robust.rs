//! Issue 13, robustness: flags capped rather than refused, size caps on every file read,
//! output sampling bounded on long paths, safe writes and clear messages. (Refusals with an
//! exit code and a message are in the bad-input catalogue, `tests/bad_inputs.rs`.)

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_slimepath"))
}

fn root(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("slimepath-robust-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `--threads 3000` used to start 3,000 threads (a minute); it is capped at the cores, saying so,
/// and the path is the same as with one thread.
#[test]
fn threads_beyond_the_cores_are_capped_with_a_note() {
    let d = tmpdir("threads");
    let run = |threads: &str, out: &Path| {
        bin()
            .args(["plan", "--map"])
            .arg(root("maps/paper-scenario-1.ron"))
            .arg("--robot")
            .arg(root("robots/point.urdf"))
            .args(["--seed", "1", "--iterations", "2", "--quiet", "--threads", threads, "--out"])
            .arg(out)
            .output()
            .unwrap()
    };
    let many = run("3000", &d.join("many.json"));
    assert_eq!(many.status.code(), Some(0), "{}", stderr(&many));
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    assert!(stderr(&many).contains(&format!("--threads 3000 capped at {cores}")), "{}", stderr(&many));
    let one = run("1", &d.join("one.json"));
    assert_eq!(one.status.code(), Some(0), "{}", stderr(&one));
    assert!(!stderr(&one).contains("capped"));
    let nodes = |p: &Path| {
        let v: serde_json::Value = serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap();
        v["nodes"].clone()
    };
    assert_eq!(nodes(&d.join("many.json")), nodes(&d.join("one.json")));
    let _ = std::fs::remove_dir_all(&d);
}
