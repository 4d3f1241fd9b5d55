#!/usr/bin/env python3
"""Nav2's maps (issue 11): slimepath's plan, its exact bound and OMPL's BIT* for each row.

For each of the six rows (three maps of ``tests/data/ros/``, the same files as
``/work/shared/real/``, times ``disc-agv`` and ``rect-diffdrive``) this script

1. imports the map with ``slimepath import-ros --yaml Y --start S --goal G --out M.ron``;
2. runs ``slimepath bound --map M.ron --robot R`` (the exact shortest path of the largest disc
   about ``base_link`` in the footprint, ignoring curvature: a lower bound on any path);
3. runs ``slimepath plan --map M.ron --robot R --seed 1`` (certified or not, length, time);
4. runs ``ompl_reference.py`` on M.ron: BIT* on Dubins curves with the footprint
   (``disc:0.3`` and R_min 0.5 m for disc-agv, ``rect:0.6,0.4,0`` and R_min 1 m for
   rect-diffdrive: the URDFs' collision shapes and ``max_curvature``), ``--time`` s per run,
   ``--runs`` runs, the start heading along the start-goal chord (OMPL needs one; slimepath
   leaves it free) and a free goal heading.

It writes one JSON line per row to ``--out-runs`` and a markdown table to ``--out-md``. It is
outside the Rust build and tests; build slimepath first (``cargo build --release``).

    python3 benches/reference/nav2_reference.py                    # about 4 min on 2 cores
    python3 benches/reference/nav2_reference.py --only depot --time 3 --runs 1
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# (short name, YAML under tests/data/ros, start, goal): far-apart free points of each map.
MAPS = [
    ("warehouse", "nav2_warehouse.yaml", "-12.1,23.4", "2.9,-19.8"),
    ("depot", "nav2_depot.yaml", "1.5,1.5", "28,13.5"),
    ("turtlebot3_world", "nav2_turtlebot3_world.yaml", "-1.9,-0.5", "1.9,0.5"),
]

# (robot file, OMPL footprint, turning radius m), from the URDFs.
ROBOTS = [
    ("disc-agv.urdf", "disc:0.3", 0.5),
    ("rect-diffdrive.urdf", "rect:0.6,0.4,0", 1.0),
]


def run(cmd):
    """Runs ``cmd``; returns (exit code, stdout, stderr, wall seconds)."""
    began = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr, time.monotonic() - began


def last_json(text):
    """The last line of ``text`` that parses as JSON, or None."""
    for line in reversed(text.strip().splitlines()):
        try:
            return json.loads(line)
        except ValueError:
            continue
    return None


def row(binary, tmp, m, r, args):
    """One row: bound, plan and OMPL for map ``m`` and robot ``r``."""
    name, yaml, start, goal = m
    urdf, footprint, radius = r
    ron = os.path.join(tmp, name + ".ron")
    if not os.path.exists(ron):
        code, _, err, _ = run([binary, "import-ros", "--yaml", os.path.join(ROOT, "tests/data/ros", yaml),
                               "--start", start, "--goal", goal, "--out", ron])
        if code != 0:
            sys.exit(f"import-ros {yaml}: {err}")
    robot = os.path.join(ROOT, "robots", urdf)
    _, out, _, _ = run([binary, "bound", "--map", ron, "--robot", robot])
    bound = last_json(out) or {}
    report = os.path.join(tmp, f"{name}-{urdf}.json")
    code, _, _, wall = run([binary, "plan", "--map", ron, "--robot", robot, "--seed", "1", "--out", report])
    plan = json.load(open(report)) if os.path.exists(report) else {}
    _, out, err, _ = run([sys.executable, os.path.join(HERE, "ompl_reference.py"), ron, "--footprint", footprint,
                          "--turning-radius", str(radius), "--time", str(args.time), "--runs", str(args.runs),
                          "--seed", "1"])
    ompl = last_json(out) or {}
    lengths = ompl.get("length_m") or {}
    return {
        "map": name, "robot": urdf.replace(".urdf", ""), "start": start, "goal": goal,
        "plan_exit": code, "feasible": plan.get("feasible"), "length_m": plan.get("length"),
        "plan_time_s": plan.get("planning_time_s"), "plan_wall_s": wall,
        "bound_m": bound.get("length"), "bound_exact": bound.get("exact"), "bound_time_s": bound.get("time_s"),
        "ompl_runs": ompl.get("runs"), "ompl_exact": ompl.get("exact"),
        "ompl_median_m": lengths.get("median"), "ompl_min_m": lengths.get("min"),
    }


def fmt(x, digits=2):
    return "—" if x is None else f"{x:.{digits}f}"


def markdown(rows, args):
    lines = [
        f"Nav2 maps: slimepath plan (seed 1) against its exact bound and OMPL BIT* "
        f"(Dubins, {args.time:g} s, {args.runs} runs, chord start heading). "
        "Written by `benches/reference/nav2_reference.py`.",
        "",
        "| map | robot | slimepath | plan time | bound (exact?) | over bound | OMPL median (best), solved |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        got = f"certified {fmt(r['length_m'])} m" if r["feasible"] else f"not certified (exit {r['plan_exit']})"
        b = r["bound_m"]
        over = "—" if not (r["feasible"] and b) else f"{100 * (r['length_m'] / b - 1):+.1f} %"
        kind = "exact" if r["bound_exact"] else "corridor, not a bound"
        bound = "none" if b is None else f"{fmt(b)} m ({kind})"
        ompl = f"{fmt(r['ompl_median_m'])} ({fmt(r['ompl_min_m'])}) m, {r['ompl_exact']}/{r['ompl_runs']}"
        lines.append(f"| {r['map']} {r['start']} → {r['goal']} | {r['robot']} | {got} | "
                     f"{fmt(r['plan_time_s'], 1)} s | {bound} | {over} | {ompl} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--slimepath", default=os.path.join(ROOT, "target/release/slimepath"))
    ap.add_argument("--time", type=float, default=10.0, help="OMPL seconds per run")
    ap.add_argument("--runs", type=int, default=3, help="OMPL runs per row")
    ap.add_argument("--only", help="comma-separated map short names (warehouse, depot, turtlebot3_world)")
    ap.add_argument("--out-runs", default=os.path.join(HERE, "nav2-runs.jsonl"))
    ap.add_argument("--out-md", default=os.path.join(HERE, "nav2.md"))
    args = ap.parse_args()
    only = set(args.only.split(",")) if args.only else None
    rows = []
    with tempfile.TemporaryDirectory() as tmp, open(args.out_runs, "w") as runs:
        for m in MAPS:
            if only and m[0] not in only:
                continue
            for r in ROBOTS:
                result = row(args.slimepath, tmp, m, r, args)
                print(json.dumps(result), flush=True)
                runs.write(json.dumps(result) + "\n")
                rows.append(result)
    with open(args.out_md, "w") as f:
        f.write(markdown(rows, args))


if __name__ == "__main__":
    main()
