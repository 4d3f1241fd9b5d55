#!/usr/bin/env python3
"""Time to a certified path against OMPL's time to *any* path, problem by problem, in one run.

For every problem of a slimepath suite manifest this runs, on the same machine and one after
the other:

* `slimepath plan` with its defaults (`--seed 1..R`), its time being the report's
  `planning_time_s` (planning and certification, as BIT*'s is its `solve` after `setup`; the
  whole command's wall time, with start-up, loading and writing, is printed beside it), and
* OMPL's BIT* through `ompl_reference.py --first`: the same footprint (from `slimepath
  export-nav2`), turning radius and state space, stopped at its first exact solution
  (`setStopOnSolnImprovement(True)`), `--runs R` seeds.

It prints a markdown table (problem, slimepath median time and length, BIT* median time to a
first solution and its length, the time ratio) and the median and largest ratio over the problems
both solve. Issue 22's targets: median ratio <= 0.2 and <= 1 on every problem.

    cargo build --release
    pip install ompl==2.0.1 shapely==2.2.0
    python3 benches/reference/first_solution.py maps/suite/suite.ron --runs 3 > first.md
    python3 benches/reference/first_solution.py maps/reverse/suite.ron --runs 3

Outside the Rust build and tests, like ompl_reference.py (see README.md here).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import ompl_reference as ref  # noqa: E402  (the map parser, footprints and spaces)


def slimepath_runs(binary, map_path, robot, flags, runs):
    """(planning seconds, wall seconds, length or None) of `slimepath plan` for seeds 1..runs."""
    out = []
    with tempfile.TemporaryDirectory() as d:
        for seed in range(1, runs + 1):
            report = os.path.join(d, "plan.json")
            argv = [binary, "plan", "--map", map_path, "--robot", robot, "--seed", str(seed), "--out", report, "-q"]
            t0 = time.perf_counter()
            proc = subprocess.run(argv + flags, capture_output=True, text=True)
            wall = time.perf_counter() - t0
            length, planning = None, wall
            if os.path.exists(report):
                with open(report, encoding="utf-8") as f:
                    r = json.load(f)
                planning = r["planning_time_s"]
                length = r["length"] if proc.returncode == 0 else None
                os.remove(report)
            out.append((planning, wall, length))
    return out


def median(xs):
    return statistics.median(xs) if xs else None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("suite", help="a slimepath suite manifest (maps/suite/suite.ron, maps/reverse/suite.ron)")
    p.add_argument("--runs", type=int, default=3, help="seeds per planner and problem")
    p.add_argument("--time", type=float, default=10.0, help="BIT*'s cap per run, s")
    p.add_argument("--slimepath", default="target/release/slimepath")
    p.add_argument("--only", help="comma-separated problem names")
    p.add_argument("--out-runs", help="every BIT* run as JSON lines (default: a temporary file)")
    a = p.parse_args()
    manifest = ref.parse_ron(open(a.suite, encoding="utf-8").read())
    base = os.path.dirname(os.path.abspath(a.suite))
    only = set(a.only.split(",")) if a.only else None
    # What ompl_reference.run_problem reads off its arguments.
    ref_args = argparse.Namespace(runs=a.runs, seed=1, planner="bitstar", time=a.time, resolution=0.01,
                                  mem_gb=4.0, spin_cost=0.0, space="auto", first=True, certify=None,
                                  certify_robot=None)
    out_runs = a.out_runs or tempfile.mktemp(suffix="-first.jsonl")
    rows, ratios = [], []
    print("| problem | slimepath median planning time (s) | wall time (s) | length (m) | BIT* median time to a first solution (s) | length (m) | time ratio |")
    print("|---|---|---|---|---|---|---|")
    for prob in manifest["problems"]:
        name = prob["name"]
        if only and name not in only:
            continue
        map_path = os.path.relpath(os.path.join(base, prob["map"]))
        robot = os.path.relpath(os.path.join(base, prob["robot"]))
        flags = (["--reverse"] if prob.get("reverse") else []) + (["--rotate-in-place"] if prob.get("rotate_in_place") else [])
        ours = slimepath_runs(a.slimepath, map_path, robot, flags, a.runs)
        footprint, radius = ref.robot_model(a.slimepath, robot)
        space = ref.problem_space(prob, ref_args)
        theirs = ref.run_problem(ref_args, name, map_path, footprint, radius, space, out_runs)
        ok = [r for r in theirs if r.get("exact") and r.get("time_first_s") is not None]
        t_ours = median([t for t, _, _ in ours])
        w_ours = median([w for _, w, _ in ours])
        l_ours = median([l for _, _, l in ours if l is not None])
        t_ref = median([r["time_first_s"] for r in ok])
        l_ref = median([r["length_m"] for r in ok if r.get("length_m") is not None])
        ratio = t_ours / t_ref if (t_ref and l_ours is not None) else None
        if ratio is not None:
            ratios.append((ratio, name))
        fmt = lambda v, d=3: "–" if v is None else f"{v:.{d}f}"
        print(f"| {name} | {fmt(t_ours)} | {fmt(w_ours)} | {fmt(l_ours, 2)} | {fmt(t_ref)} | {fmt(l_ref, 2)} | {fmt(ratio, 2)} |", flush=True)
    if ratios:
        worst = max(ratios)
        print(f"\n{len(ratios)} problems both solve: median time ratio {statistics.median(r for r, _ in ratios):.3f}, "
              f"largest {worst[0]:.2f} ({worst[1]}); BIT* runs in {out_runs}")


if __name__ == "__main__":
    main()
