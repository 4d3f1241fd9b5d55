//! Outputs are replaced whole: whoever reads an output file while slimepath writes it, and
//! whenever slimepath is killed, finds either the complete old content or the complete new
//! content, never a prefix of it (README, "Outputs are written atomically").
//!
//! - `output::write_atomic` directly: a reader thread reads the file in a loop while a writer
//!   thread replaces it, and every read must be byte for byte one of the two documents. The same
//!   harness with `std::fs::write` in its place must catch a partial read, so the check is known
//!   to be able to fail.
//! - `slimepath plan` rewriting its 8 MB CSV output while a reader thread reads it.
//! - `slimepath generate` and `slimepath plan` killed with SIGKILL at random moments of their
//!   write phase, which starts when the temporary file beside the output appears: while that
//!   file is still there after the kill, the output must be the old content; once it is gone
//!   (renamed over the output), the new content. A writer that wrote the output in place, with
//!   no temporary file, fails these too: no kill would land in its write phase.
//!
//! Outputs are large (a 2 MB generated map, an 8 MB path of 80,000 samples), so writing them
//! takes milliseconds and a non-atomic writer would be caught in the act.

mod common;

use common::{bin, robot_path, s, tmpdir};
use slimepath::output::write_atomic;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A JSON document of about `n` × 11 bytes, different for each `tag`.
fn document(tag: u64, n: usize) -> Vec<u8> {
    let values: Vec<String> = (0..n).map(|i| format!("{:.6}", (i as f64 * 0.37 + tag as f64).sin())).collect();
    format!("{{\"tag\": {tag}, \"samples\": [{}]}}\n", values.join(", ")).into_bytes()
}

/// What a reader saw while a writer replaced a file many times.
#[derive(Debug, Default)]
struct Reads {
    /// Reads that were byte for byte one of the expected contents.
    complete: usize,
    /// Lengths of the reads that were not.
    partial: Vec<usize>,
}

/// Sets its flag when dropped, unwinding included.
struct StopOnDrop<'a>(&'a AtomicBool);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Release);
    }
}

/// Reads `path` in a loop, on another thread, for as long as `write` runs; every read is
/// compared with `expected`.
fn read_while(path: &Path, expected: &[&[u8]], write: impl FnOnce()) -> Reads {
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        let reader = scope.spawn(|| {
            let mut reads = Reads::default();
            while !done.load(Ordering::Acquire) {
                // A missing file counts as partial too: the output existed throughout.
                let bytes = std::fs::read(path).unwrap_or_default();
                if expected.contains(&bytes.as_slice()) {
                    reads.complete += 1;
                } else {
                    reads.partial.push(bytes.len());
                }
            }
            reads
        });
        {
            // Stops the reader also when `write` panics; the scope would wait for it forever.
            let _stop = StopOnDrop(&done);
            write();
        }
        reader.join().expect("the reader does not panic")
    })
}

#[test]
fn a_reader_never_sees_a_partial_file_from_write_atomic() {
    let d = tmpdir("library");
    let path = d.join("out.json");
    let (a, b) = (document(1, 80_000), document(2, 90_000));
    write_atomic(&path, &a).unwrap();
    let reads = read_while(&path, &[&a, &b], || {
        for i in 0..60 {
            write_atomic(&path, if i % 2 == 0 { &b } else { &a }).unwrap();
        }
    });
    assert!(reads.partial.is_empty(), "partial reads of {:?} bytes ({} complete)", reads.partial, reads.complete);
    assert!(reads.complete > 0);
    // Only the output is left: the temporary files were renamed over it.
    let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(names, ["out.json"]);
}

/// The control: the same reader catches `std::fs::write`, which truncates the file and then
/// writes it, in the act. The file is incomplete for almost the whole of each plain write, so a
/// reader running beside a hundred of them sees it so, on a loaded machine too.
#[test]
fn the_same_reader_catches_a_plain_write_in_the_act() {
    let d = tmpdir("control");
    let path = d.join("out.json");
    let (a, b) = (document(1, 80_000), document(2, 90_000));
    std::fs::write(&path, &a).unwrap();
    let writes = 100;
    let reads = read_while(&path, &[&a, &b], || {
        for i in 0..writes {
            std::fs::write(&path, if i % 2 == 0 { &b } else { &a }).unwrap();
        }
    });
    assert!(!reads.partial.is_empty(), "{writes} plain writes and no partial read: the check could not fail");
    eprintln!("plain writes: {} partial reads, {} complete", reads.partial.len(), reads.complete);
}

// ---------------------------------------------------------------------------------------------
// The binary.

/// A 4 km corridor with one circle off the straight line: the paper's method with one iteration
/// plans it in milliseconds and its CSV has 80,000 samples (8 MB); the seed changes the path.
fn long_map(d: &common::TempDir) -> PathBuf {
    d.write(
        "long.ron",
        "(name: \"long\", bounds: (min: (-2100.0, -100.0), max: (2100.0, 100.0)), start: (-2000.0, 0.0), \
         goal: (2000.0, 0.0), obstacles: [Circle(center: (0.0, 30.0), radius: 10.0)])",
    )
}

/// `slimepath plan` of [`long_map`] with `seed`, writing its samples to `out` (CSV: no timings
/// in it, so the same seed gives the same bytes).
fn plan_long(map: &Path, seed: u64, out: &Path) -> Command {
    let mut cmd = bin();
    cmd.arg("plan").arg("--map").arg(map).arg("--robot").arg(robot_path("point.urdf"));
    cmd.args(["--method", "paper", "--iterations", "1", "--seed", &seed.to_string(), "-q", "--out", s(out)]);
    cmd
}

/// `slimepath generate` of 20,000 polygons (a 2 MB map) with `seed`.
fn generate(seed: u64, out: &Path) -> Command {
    let mut cmd = bin();
    cmd.args(["generate", "--obstacles", "20000", "--seed", &seed.to_string(), "--out", s(out)]);
    cmd
}

/// Runs `cmd` to completion (it must succeed) and returns what it wrote to `out`.
fn output_of(mut cmd: Command, out: &Path) -> Vec<u8> {
    let o = cmd.output().expect("the binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read(out).unwrap()
}

#[test]
fn a_reader_never_sees_a_partial_plan_output() {
    let d = tmpdir("plan-read");
    let map = long_map(&d);
    let (one, two) = (d.join("one.csv"), d.join("two.csv"));
    let (a, b) = (output_of(plan_long(&map, 1, &one), &one), output_of(plan_long(&map, 2, &two), &two));
    assert_ne!(a, b, "the two seeds give different paths");
    assert!(a.len() > 5_000_000, "{} bytes", a.len());
    let out = d.join("plan.csv");
    std::fs::write(&out, &a).unwrap();
    let reads = read_while(&out, &[&a, &b], || {
        for seed in [2, 1, 2, 1] {
            let o = plan_long(&map, seed, &out).output().expect("the binary runs");
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        }
    });
    assert!(reads.partial.is_empty(), "partial reads of {:?} bytes ({} complete)", reads.partial, reads.complete);
    assert!(reads.complete >= 4, "{reads:?}");
}

/// What killing a writer at random moments of its write phase left behind.
#[derive(Debug, Default)]
struct Kills {
    /// Killed while its temporary file was still there: the output must be the old content.
    mid_write: usize,
    /// Of those, how many left the temporary file shorter than the new content (killed before
    /// the data was all written, rather than during the flush).
    short_temporary: usize,
    /// Killed after the rename (the temporary file gone): the output must be the new content.
    after_rename: usize,
    /// Finished before the temporary file was seen (the write phase was missed).
    missed: usize,
}

/// The temporary files beside `target`: `write_atomic` names them `.NAME.<pid>.tmp`.
fn temporaries(target: &Path) -> Vec<PathBuf> {
    let prefix = format!(".{}.", target.file_name().unwrap().to_string_lossy());
    std::fs::read_dir(target.parent().unwrap())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().starts_with(&prefix))
        .map(|e| e.path())
        .collect()
}

/// Polls until a temporary file beside `target` appears (true) or `child` exits (false).
fn wait_for_write_phase(child: &mut std::process::Child, target: &Path) -> bool {
    loop {
        if !temporaries(target).is_empty() {
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        // The write phase lasts milliseconds (the flush to disk most of it); polling every
        // 0.1 ms sees it without taking a core from the child.
        std::thread::sleep(Duration::from_micros(100));
    }
}

/// How long the write phase of `cmd()` lasts: from its temporary file's appearance to its
/// rename. (A loaded machine may oversleep a whole write phase between two polls, so up to five
/// runs are tried.)
fn write_phase(cmd: &impl Fn() -> Command, target: &Path) -> Duration {
    for _ in 0..5 {
        let mut child = cmd().stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        let seen = wait_for_write_phase(&mut child, target).then(Instant::now);
        while !temporaries(target).is_empty() {
            std::thread::sleep(Duration::from_micros(100));
        }
        let phase = seen.map(|t| t.elapsed());
        assert!(child.wait().unwrap().success());
        if let Some(phase) = phase {
            return phase;
        }
    }
    panic!("no temporary file beside {} was seen in five runs", target.display());
}

/// Kills `cmd` (which writes `new` over `target`) with SIGKILL at random moments of its write
/// phase, `old` being in `target` before each run, until at least six kills landed while the
/// temporary file was there (at most 60 runs), and checks the output after each.
fn kill_during_writes(cmd: impl Fn() -> Command, target: &Path, old: &[u8], new: &[u8]) -> Kills {
    let phase = write_phase(&cmd, target);
    // Kill moments spread uniformly over the write phase measured now, from when the temporary
    // file is seen: most land in the write (and its fsync); as the phase varies from run to run,
    // some land after the rename.
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut kills = Kills::default();
    for _ in 0..60 {
        if kills.mid_write >= 6 && kills.mid_write + kills.after_rename >= 10 {
            break;
        }
        std::fs::write(target, old).unwrap();
        let mut child = cmd().stdout(Stdio::null()).stderr(Stdio::null()).spawn().unwrap();
        if !wait_for_write_phase(&mut child, target) {
            let status: ExitStatus = child.wait().unwrap();
            assert!(status.success(), "{status}");
            assert!(std::fs::read(target).unwrap() == new, "finished, but the output is not the new content");
            kills.missed += 1;
            continue;
        }
        std::thread::sleep(phase.mul_f64(uniform()));
        child.kill().unwrap();
        let status = child.wait().unwrap();
        let left = temporaries(target);
        let got = std::fs::read(target).unwrap();
        if left.is_empty() {
            // Renamed over the output before the kill (or finished: the kill came too late).
            assert!(got == new, "after the rename the output is not the new content ({} bytes, {status})", got.len());
            kills.after_rename += 1;
        } else {
            let partial = std::fs::metadata(&left[0]).unwrap().len();
            assert!(
                got == old,
                "killed mid-write ({partial} of {} bytes in the temporary file) and the output is not the old \
                 content ({} bytes)",
                new.len(),
                got.len()
            );
            kills.mid_write += 1;
            kills.short_temporary += usize::from(partial < new.len() as u64);
            for f in left {
                std::fs::remove_file(f).unwrap();
            }
        }
    }
    assert!(kills.mid_write >= 6, "too few kills landed in the write phase ({phase:?} long): {kills:?}");
    kills
}

#[test]
fn generate_killed_during_its_write_leaves_the_old_map_or_the_new_one() {
    let d = tmpdir("generate-kill");
    let (old_ref, new_ref) = (d.join("old.ron"), d.join("new.ron"));
    let old = output_of(generate(3, &old_ref), &old_ref);
    let new = output_of(generate(2, &new_ref), &new_ref);
    assert!(new.len() > 2_000_000 && old != new);
    let target = d.join("map.ron");
    let kills = kill_during_writes(|| generate(2, &target), &target, &old, &new);
    eprintln!("generate: {kills:?}");
}

#[test]
fn plan_killed_during_its_write_leaves_the_old_output_or_the_new_one() {
    let d = tmpdir("plan-kill");
    let map = long_map(&d);
    let (old_ref, new_ref) = (d.join("old.csv"), d.join("new.csv"));
    let old = output_of(plan_long(&map, 2, &old_ref), &old_ref);
    let new = output_of(plan_long(&map, 1, &new_ref), &new_ref);
    let target = d.join("plan.csv");
    let kills = kill_during_writes(|| plan_long(&map, 1, &target), &target, &old, &new);
    eprintln!("plan: {kills:?}");
}
