//! Determinism, bit for bit: a few fixed problems are planned on a 1-thread and on a 2-thread
//! rayon pool, and a digest of everything the plan reports — the nodes, every output sample
//! (`s`, `x`, `y`, `theta`, `kappa`, as written by `plan --out`), the certified length,
//! curvature and clearance, the iteration and evaluation counts — must be the same on both, and
//! the same as the digest committed in `tests/data/determinism.digests`. So a refactor that
//! changes any result, by one bit in one sample, fails here loudly, and the figures in `docs/`
//! (which were made with these seeds) stay reproducible.
//!
//! The problems: the point robot on paper scenario 1 with the default method and on paper
//! scenario 2 with the paper's method (population evaluation on the pool), the Ackermann car in
//! the warehouse with both end headings fixed (the Hybrid-A* route search on its own thread),
//! and the 0.6 × 0.4 m rectangle in the warehouse.
//!
//! **When a change of results is intended**, rewrite the committed digests and commit them with
//! the change, saying in the message what changed and why (the file also records each plan's
//! length and evaluation count, so its diff shows what moved):
//!
//! ```sh
//! SLIMEPATH_BLESS_DIGESTS=1 cargo test --release --test determinism
//! ```
//!
//! The 1-versus-2-thread comparison always runs. The committed digests are for x86_64 Linux:
//! `sin`, `cos` and `atan2` come from the platform's maths library, whose last bits may differ
//! elsewhere, so on other platforms the stored digests are not compared.

mod common;

use slimepath::cost::Endpoints;
use slimepath::geometry::curve::EndHeadings;
use slimepath::geometry::Point;
use slimepath::output::PlanReport;
use slimepath::planner::{plan_in, Method, Plan, PlannerConfig};
use std::path::Path;

/// The committed digests, one line per problem.
const DIGESTS: &str = "tests/data/determinism.digests";

/// One fixed problem.
struct Problem {
    name: &'static str,
    map: &'static str,
    robot: &'static str,
    method: Method,
    seed: u64,
    /// Start and goal poses (x, y, heading in rad) replacing the map's, as `--start`/`--goal`.
    poses: Option<([f64; 3], [f64; 3])>,
}

const PROBLEMS: &[Problem] = &[
    Problem {
        name: "point/paper-scenario-1/slimepath/seed-1",
        map: "paper-scenario-1.ron",
        robot: "point.urdf",
        method: Method::Slimepath,
        seed: 1,
        poses: None,
    },
    Problem {
        name: "point/paper-scenario-2/paper/seed-1",
        map: "paper-scenario-2.ron",
        robot: "point.urdf",
        method: Method::Paper,
        seed: 1,
        poses: None,
    },
    Problem {
        name: "ackermann-car/warehouse-headings-fixed/slimepath/seed-4",
        map: "warehouse.ron",
        robot: "ackermann-car.urdf",
        method: Method::Slimepath,
        seed: 4,
        poses: Some(([2.0, 1.0, 0.0], [20.0, 13.8, 0.0])),
    },
    Problem {
        name: "rect-diffdrive/warehouse/slimepath/seed-4",
        map: "warehouse.ron",
        robot: "rect-diffdrive.urdf",
        method: Method::Slimepath,
        seed: 4,
        poses: None,
    },
];

/// 64-bit FNV-1a: a digest whose value is fixed by its definition (std's hashers may change
/// between Rust releases), over the bit patterns of the numbers.
struct Digest(u64);

impl Digest {
    fn new() -> Self {
        Digest(0xcbf2_9ce4_8422_2325)
    }

    fn u64(&mut self, x: u64) {
        for b in x.to_le_bytes() {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
}

/// Plans `p` on a rayon pool of `threads` threads (population evaluation on it when there are
/// two or more, as `plan --threads N` does).
fn plan_on(p: &Problem, threads: usize) -> Plan {
    let (map, robot) = common::load(p.map, p.robot);
    let endpoints = match p.poses {
        None => map.endpoints(),
        Some((s, g)) => Endpoints {
            start: Point::new(s[0], s[1]),
            goal: Point::new(g[0], g[1]),
            headings: EndHeadings { start: Some(s[2]), goal: Some(g[2]) },
        },
    };
    let config = PlannerConfig::default().with_method(p.method).with_seed(p.seed).with_parallel(threads > 1);
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a thread pool");
    pool.install(|| plan_in(&map.world, &robot, endpoints, &config)).unwrap_or_else(|e| panic!("{}: {e}", p.name))
}

/// The line `tests/data/determinism.digests` holds for a plan: its name, the digest, and, to
/// make a change readable in the file's diff, its length, evaluations and sample count.
fn line(name: &str, plan: &Plan) -> String {
    let samples = PlanReport::new(plan, Path::new(""), Path::new("")).samples;
    let mut d = Digest::new();
    d.u64(plan.nodes.len() as u64);
    for n in &plan.nodes {
        d.f64(n.x);
        d.f64(n.y);
    }
    d.u64(samples.len() as u64);
    for s in &samples {
        for x in [s.s, s.x, s.y, s.theta, s.kappa] {
            d.f64(x);
        }
    }
    let c = &plan.certificate;
    d.u64(u64::from(plan.feasible()));
    for x in [c.length, c.max_curvature, c.min_clearance, c.min_clearance_sampled] {
        d.f64(x);
    }
    d.u64(plan.iterations as u64);
    d.u64(plan.evaluations as u64);
    format!(
        "{name} {:016x} length={:.6} evaluations={} samples={} feasible={}",
        d.0,
        c.length,
        plan.evaluations,
        samples.len(),
        plan.feasible()
    )
}

#[test]
fn fixed_problems_give_the_same_bits_on_1_and_2_threads_and_match_the_committed_digests() {
    let mut lines = Vec::new();
    for p in PROBLEMS {
        let one = line(p.name, &plan_on(p, 1));
        let two = line(p.name, &plan_on(p, 2));
        assert_eq!(one, two, "{}: 1 thread and 2 threads differ", p.name);
        lines.push(one);
    }
    let path = common::root(DIGESTS);
    let text = lines.join("\n") + "\n";
    if std::env::var_os("SLIMEPATH_BLESS_DIGESTS").is_some() {
        std::fs::write(&path, &text).unwrap();
        eprintln!("wrote {}:\n{text}", path.display());
        return;
    }
    if !cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        eprintln!("not x86_64 Linux: the committed digests are not compared; these are this platform's:\n{text}");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut changed = Vec::new();
    for now in &lines {
        let name = now.split(' ').next().unwrap();
        match committed.lines().find(|l| l.split(' ').next() == Some(name)) {
            Some(was) if was == now => {}
            Some(was) => changed.push(format!("  committed: {was}\n  now:       {now}")),
            None => changed.push(format!("  not committed: {now}")),
        }
    }
    assert!(
        changed.is_empty(),
        "results changed:\n{}\nIf the change is intended: SLIMEPATH_BLESS_DIGESTS=1 cargo test --release --test \
         determinism, and commit {DIGESTS} saying why",
        changed.join("\n")
    );
    assert_eq!(committed.lines().count(), lines.len(), "{DIGESTS} lists problems this test no longer plans");
}
