#!/usr/bin/env python3
"""Timing targets of the Python package (issue 24), measured, not asserted in tests.

    python benches/python/bench_binding.py            # all three
    python benches/python/bench_binding.py --quick    # fewer repetitions

1. Binding overhead: ``slimepath.plan`` on paper scenario 1 (point robot, κ ≤ 1/m) against the
   same plans in Rust, ``slimepath batch --per-seed`` (one process planning the seeds with
   ``plan_pipeline``, as the package does): the wall time of each Python call over the core's
   own time for that seed, best of the rounds. Target: at most 5 % more.
2. Scaling: 100 plans (parking-1-car with ackermann-car, seeds 0..99) on 2 threads with
   ``concurrent.futures.ThreadPoolExecutor`` against 1 thread. Target: at most 0.6 × the time.
   (A 2-core machine shared with other work shows less than the cores allow.)
3. Import time of ``import slimepath`` in a fresh interpreter, best of 7. Target: under 100 ms.

Run from the repository root with the package installed (``pip install .``) and the CLI built
(``cargo build --release``). Prints one line per target with the figure and PASS or MISS.
"""

import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("SLIMEPATH_CLI", ROOT / "target" / "release" / "slimepath"))


def overhead(seeds, rounds):
    import slimepath as sp

    m_file, r_file = "maps/paper-scenario-1.ron", "robots/point.urdf"
    m, r = sp.Map.load(m_file), sp.Robot.from_urdf(r_file)
    rust = {s: float("inf") for s in seeds}
    py = {s: float("inf") for s in seeds}
    lengths = {}
    for _ in range(rounds):
        out = subprocess.run(
            [str(CLI), "batch", "--map", m_file, "--robot", r_file, "--seeds", str(max(seeds) + 1), "--per-seed"],
            capture_output=True, text=True, check=True, cwd=ROOT,
        ).stdout
        for run in json.loads(out)["runs"]:
            if run["seed"] in rust:
                rust[run["seed"]] = min(rust[run["seed"]], run["time_s"])
                lengths[run["seed"]] = run["length"]
        for s in seeds:
            t = time.perf_counter()
            p = sp.plan(m, r, seed=s)
            py[s] = min(py[s], time.perf_counter() - t)
            assert p.length == lengths[s], (s, p.length, lengths[s])  # the same plan, bit for bit
    total_rust, total_py = sum(rust.values()), sum(py.values())
    ratio = total_py / total_rust - 1
    print(f"binding overhead, paper scenario 1, {len(seeds)} seeds, best of {rounds}: Python {total_py:.3f} s, "
          f"Rust {total_rust:.3f} s: {100 * ratio:+.2f} % (target <= 5 %) {'PASS' if ratio <= 0.05 else 'MISS'}")
    return ratio


def scaling(n, rounds):
    import slimepath as sp

    m, r = sp.Map.load("maps/suite/parking-1-car.ron"), sp.Robot.from_urdf("robots/ackermann-car.urdf")

    def batch(workers):
        t, cpu = time.perf_counter(), time.process_time()
        with cf.ThreadPoolExecutor(max_workers=workers) as ex:
            lengths = list(ex.map(lambda s: sp.plan(m, r, seed=s).length, range(n)))
        wall = time.perf_counter() - t
        return wall, (time.process_time() - cpu) / wall, lengths

    one = two = float("inf")
    busy = 0.0
    for _ in range(rounds):
        t1, _, l1 = batch(1)
        t2, b2, l2 = batch(2)
        assert l1 == l2  # threads change nothing
        if t2 < two:
            busy = b2
        one, two = min(one, t1), min(two, t2)
    ratio = two / one
    # The CPU this process got per second of wall time while 2 threads planned: 2.0 when both
    # cores were its own; less when other work on the machine took them.
    print(f"scaling, {n} plans (parking-1-car), best of {rounds}: 1 thread {one:.2f} s, 2 threads {two:.2f} s: "
          f"{ratio:.2f} x (target <= 0.6 x; {busy:.2f} cores busy with 2 threads, load average "
          f"{os.getloadavg()[0]:.1f}) {'PASS' if ratio <= 0.6 else 'MISS'}")
    return ratio


def import_time(rounds):
    code = "import time; t = time.perf_counter(); import slimepath; print(time.perf_counter() - t)"
    best = min(
        float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
        for _ in range(rounds)
    )
    print(f"import time, best of {rounds}: {1e3 * best:.1f} ms (target < 100 ms) {'PASS' if best < 0.1 else 'MISS'}")
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer seeds and rounds")
    a = ap.parse_args()
    os.chdir(ROOT)
    import_time(3 if a.quick else 7)
    overhead(list(range(3 if a.quick else 10)), 2 if a.quick else 3)
    scaling(100, 1 if a.quick else 3)


if __name__ == "__main__":
    main()
