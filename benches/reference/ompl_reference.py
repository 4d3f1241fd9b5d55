#!/usr/bin/env python3
"""Reference planner: OMPL's BIT* (or RRT*) on a slimepath RON map, for comparison with slimepath.

Not part of the Rust build or tests. Needs `pip install ompl shapely` (see README.md here).

    python3 benches/reference/ompl_reference.py maps/warehouse.ron \
        --footprint rect:1.2,0.6,0.45 --turning-radius 1.647 --space dubins \
        --planner bitstar --time 10 --runs 5 --seed 1 --start 2,1,0 --goal 20,13.8,0

Model
  * State space: OMPL's Dubins (forward only) or Reeds-Shepp SE(2) space with the given minimum
    turning radius, x/y bounded by the map bounds. The pose is base_link; heading = yaw.
  * Footprint: `rect:L,W,XOFF` (an L x W rectangle whose centre is XOFF m ahead of base_link),
    `disc:R` (centred on base_link) or `point`.
  * State validity (exact geometry, shapely/GEOS): the footprint lies inside the bounds and does
    not intersect (touching counts) the union of the obstacles. Rectangles and polygons are exact;
    Circle obstacles become 256-gons *circumscribing* the circle (conservative by at most
    r * 7.5e-5). A disc footprint uses the exact distance to the obstacles (> R).
  * Motion validity: states are checked every `--resolution` m (default 0.01) of base_link arc
    length along the Dubins/Reeds-Shepp curve (a footprint corner at distance c from base_link
    moves at most (1 + c / R_min) times as far). This is sampled, not certified like slimepath:
    run `slimepath check` on the --csv output for that.
  * Start heading: --start yaw, else the map's start_heading, else the start->goal chord
    (OMPL's Dubins/Reeds-Shepp spaces need a start heading).
  * Goal: exact pose if a goal heading is known (--goal yaw or the map's goal_heading).
    Otherwise a goal region on position only: satisfied within --goal-tolerance (0.01 m) of the
    goal position, any heading; BIT* connects to the goal vertices it samples from the region,
    which are the exact goal position with --goal-headings (36) evenly spaced headings, so a free
    goal heading is resolved to 10 degrees.
  * Each run is a fresh child process seeded with --seed + run index (OMPL's seed can be set once
    per process), so any run repeats alone with `--runs 1 --seed S+i`. Timings are wall clock;
    the validity checks are Python callbacks, so absolute times are far slower than OMPL in C++.

Output: one JSON line per run (solved, exact, length_m, time_first_s, time_final_s, ...), then a
summary JSON line with the quartiles over solved runs. `--csv PATH` writes the shortest exact
path as `x,y,theta` every 5 cm (theta in rad).

Suite mode: `--suite maps/suite/suite.ron` runs every problem of a slimepath suite manifest
(`--runs` runs each, default 3, of `--time` s), taking each robot's footprint (its convex
outline, `footprint:`) and turning radius (`minimum_turning_radius:`) from
`slimepath export-nav2 --robot URDF` (`--slimepath BIN`, default target/release/slimepath),
and writes `--out-csv` (default benches/reference/suite.csv: solved x/N and the median length
per problem, the table `slimepath batch --suite` compares against), `--out-md` (the same as
markdown) and `--out-runs` (every run's JSON line). Runs are sequential, one process at a time,
each single-threaded: the whole suite uses one core.
"""
import argparse
import json
import math
import os
import re
import resource
import statistics
import subprocess
import sys
import time


# ---------------------------------------------------------------- RON map (slimepath's schema)
_TOKEN = re.compile(r'\s+|//[^\n]*|"(?:[^"\\]|\\.)*"|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?'
                    r'|[A-Za-z_][A-Za-z_0-9]*|[()\[\]:,]')


def _tokens(text):
    pos, out = 0, []
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise ValueError(f"RON: unexpected character {text[pos]!r} at offset {pos}")
        tok, pos = m.group(0), m.end()
        if not tok.isspace() and not tok.startswith("//"):
            out.append(tok)
    return out


def parse_ron(text):
    """Parses the subset of RON the maps use: (struct), Name(struct), [list], tuples, numbers,
    strings, None / Some(x). Structs become dicts ('_type' holds a name), tuples lists."""
    toks, i = _tokens(text), 0

    def value():
        nonlocal i
        t = toks[i]
        i += 1
        if t.startswith('"'):
            return json.loads(t)
        if t[0].isdigit() or t[0] in "-+.":
            return float(t)
        if t == "[":
            return seq("]")
        if t == "(":
            return group(None)
        if t == "None":
            return None
        if toks[i:i + 1] == ["("]:  # Some(x), Circle(...), ...
            i += 1
            v = group(t)
            return v[0] if t == "Some" else v
        return {"true": True, "false": False}.get(t, t)

    def seq(close):
        nonlocal i
        items = []
        while toks[i] != close:
            items.append(value())
            if toks[i] == ",":
                i += 1
        i += 1
        return items

    def group(name):  # struct "(a: x, ...)" or tuple "(x, y)"
        nonlocal i
        if toks[i + 1:i + 2] == [":"]:
            d = {"_type": name}
            while toks[i] != ")":
                key = toks[i]
                i += 2
                d[key] = value()
                if toks[i] == ",":
                    i += 1
            i += 1
            return d
        return seq(")")

    return value()


def load_map(path):
    m = parse_ron(open(path, encoding="utf-8").read())
    for k in ("bounds", "start", "goal", "obstacles"):
        if k not in m:
            raise ValueError(f"{path}: missing field {k}")
    return m


# ---------------------------------------------------------------- geometry
def obstacle_union(m):
    import shapely
    from shapely.geometry import Point, Polygon
    from shapely.ops import unary_union
    shapes = []
    for ob in m["obstacles"]:
        kind = ob["_type"]
        if kind == "Circle":
            n = 256  # circumscribed n-gon: vertices at r / cos(pi/n)
            shapes.append(Point(*ob["center"]).buffer(ob["radius"] / math.cos(math.pi / n), quad_segs=n // 4))
        elif kind == "Rectangle":
            (cx, cy), (w, h), a = ob["center"], ob["size"], ob["angle"]
            c, s = math.cos(a), math.sin(a)
            pts = [(cx + c * u - s * v, cy + s * u + c * v)
                   for u, v in ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]
            shapes.append(Polygon(pts))
        elif kind == "Polygon":
            p = Polygon(ob["vertices"])
            if not p.is_valid:
                raise ValueError(f"obstacle polygon is not simple: {ob['vertices'][:3]}...")
            shapes.append(p)
        else:
            raise ValueError(f"unknown obstacle type {kind}")
    u = unary_union(shapes)
    shapely.prepare(u)
    return u


class Footprint:
    """`rect:L,W,XOFF`, `disc:R` or `point`; validity of a pose or of many poses at once."""

    def __init__(self, spec, union, bounds):
        import numpy as np
        self.np, self.union = np, union
        (self.x0, self.y0), (self.x1, self.y1) = bounds["min"], bounds["max"]
        kind, _, args = spec.partition(":")
        vals = [float(v) for v in args.split(",")] if args and kind != "poly" else []
        self.kind = kind
        if kind == "rect" and len(vals) == 3:
            L, W, off = vals
            self.body = np.array([(off - L / 2, -W / 2), (off + L / 2, -W / 2),
                                  (off + L / 2, W / 2), (off - L / 2, W / 2)])
            self.r = max(math.hypot(*c) for c in self.body)
        elif kind == "disc" and len(vals) == 1:
            self.r = vals[0]
        elif kind == "poly" and args:
            # `poly:x1,y1;x2,y2;...` in base_link: a convex or simple polygon (e.g. Nav2's footprint).
            pts = [tuple(float(v) for v in p.split(",")) for p in args.split(";")]
            if len(pts) < 3 or any(len(p) != 2 for p in pts):
                raise ValueError(f"bad --footprint {spec!r}: poly needs at least three x,y points")
            self.kind = "rect"  # validity is the same code: a polygon moved to each pose
            self.body = np.array(pts)
            self.r = max(math.hypot(*c) for c in self.body)
        elif kind == "point" and not vals:
            self.r = 0.0
        else:
            raise ValueError(f"bad --footprint {spec!r}")

    def valid(self, x, y, th):
        """Boolean array: the footprint at each pose (arrays x, y, th) is free and in bounds."""
        import shapely
        np = self.np
        x, y, th = np.atleast_1d(x), np.atleast_1d(y), np.atleast_1d(th)
        if self.kind == "rect":
            c, s = np.cos(th)[:, None], np.sin(th)[:, None]
            bx, by = self.body[:, 0][None, :], self.body[:, 1][None, :]
            px, py = x[:, None] + c * bx - s * by, y[:, None] + s * bx + c * by
            ok = ((px >= self.x0) & (px <= self.x1) & (py >= self.y0) & (py <= self.y1)).all(axis=1)
            if ok.any():
                polys = shapely.polygons(np.stack([px[ok], py[ok]], axis=-1))
                ok[ok] = ~shapely.intersects(self.union, polys)
            return ok
        r = self.r
        ok = (x - r >= self.x0) & (x + r <= self.x1) & (y - r >= self.y0) & (y + r <= self.y1)
        if ok.any():
            pts = shapely.points(x[ok], y[ok])
            ok[ok] = shapely.distance(self.union, pts) > r if r > 0 else ~shapely.intersects(self.union, pts)
        return ok


# ---------------------------------------------------------------- one planning run
def plan_once(a):
    from ompl import base as ob, geometric as og, util as ou
    ou.setLogLevel(ou.LOG_ERROR)
    ou.RNG.setSeed(a.seed)
    m = load_map(a.map)
    fp = Footprint(a.footprint, obstacle_union(m), m["bounds"])

    def pose(override, xy, heading):
        if override:
            v = [float(t) for t in override.split(",")]
            return v[0], v[1], (v[2] if len(v) > 2 else heading)
        return xy[0], xy[1], heading

    sx, sy, syaw = pose(a.start, m["start"], m.get("start_heading"))
    gx, gy, gyaw = pose(a.goal, m["goal"], m.get("goal_heading"))
    start_note = "given"
    if syaw is None:
        syaw, start_note = math.atan2(gy - sy, gx - sx), "chord"
    # OMPL's SO(2) is [-pi, pi): a goal outside it (e.g. 3.1416) is silently never reached.
    wrap = lambda t: (t + math.pi) % (2 * math.pi) - math.pi
    syaw, gyaw = wrap(syaw), (None if gyaw is None else wrap(gyaw))

    space = (ob.DubinsStateSpace if a.space == "dubins" else ob.ReedsSheppStateSpace)(a.turning_radius)
    b = ob.RealVectorBounds(2)
    b.setLow(0, m["bounds"]["min"][0]); b.setLow(1, m["bounds"]["min"][1])
    b.setHigh(0, m["bounds"]["max"][0]); b.setHigh(1, m["bounds"]["max"][1])
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    si = ss.getSpaceInformation()
    counts = {"states": 0, "motions": 0}

    def state_valid(s):
        counts["states"] += 1
        return bool(fp.valid(s.getX(), s.getY(), s.getYaw())[0])

    ss.setStateValidityChecker(state_valid)
    space.setLongestValidSegmentFraction(a.resolution / space.getMaximumExtent())

    class MotionValidator(ob.MotionValidator):
        """Checks the poses every `resolution` m along the curve, 64 at a time (vectorized)."""

        def __init__(self, si):
            super().__init__(si)
            self.tmp = space.allocState()

        def checkMotion(self, s1, s2, *rest):
            counts["motions"] += 1
            n = max(1, math.ceil(space.distance(s1, s2) / a.resolution))
            for lo in range(1, n + 1, 64):
                xs, ys, ts = [], [], []
                for k in range(lo, min(n, lo + 63) + 1):
                    space.interpolate(s1, s2, k / n, self.tmp)
                    xs.append(self.tmp.getX()); ys.append(self.tmp.getY()); ts.append(self.tmp.getYaw())
                if not fp.valid(fp.np.array(xs), fp.np.array(ys), fp.np.array(ts)).all():
                    return False
            return True

    mv = MotionValidator(si)
    si.setMotionValidator(mv)

    start = space.allocState()
    start.setX(sx); start.setY(sy); start.setYaw(syaw)
    ss.setStartState(start)

    class FreeHeadingGoal(ob.GoalSampleableRegion):
        """Position within `tol` of (gx, gy), any heading; samples K headings at the exact position."""

        def __init__(self, si, k, tol):
            super().__init__(si)
            self.k, self.i = k, 0
            self.setThreshold(tol)

        def distanceGoal(self, s):
            return math.hypot(s.getX() - gx, s.getY() - gy)

        def sampleGoal(self, s):
            s.setX(gx); s.setY(gy); s.setYaw(-math.pi + 2 * math.pi * (self.i % self.k) / self.k)
            self.i += 1

        def maxSampleCount(self):
            return self.k  # BIT* adds every goal sample up front: this must be finite.

    if gyaw is None:
        goal = FreeHeadingGoal(si, a.goal_headings, a.goal_tolerance)
        ss.setGoal(goal)
    else:
        g = space.allocState()
        g.setX(gx); g.setY(gy); g.setYaw(gyaw)
        ss.setGoalState(g)
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = og.BITstar(si) if a.planner == "bitstar" else og.RRTstar(si)
    ss.setPlanner(planner)
    ss.setup()

    t_first = [None]
    t0 = time.perf_counter()

    def stop():
        t = time.perf_counter() - t0
        if t_first[0] is None and math.isfinite(planner.bestCost().value()):
            t_first[0] = t
        return t >= a.time

    status = ss.solve(ob.PlannerTerminationCondition(stop))
    t_final = time.perf_counter() - t0
    exact = bool(ss.haveExactSolutionPath())
    res = {"map": a.map, "planner": a.planner, "space": a.space, "seed": a.seed,
           "footprint": a.footprint, "turning_radius": a.turning_radius,
           "start": [sx, sy, syaw], "start_heading": start_note,
           "goal": [gx, gy, gyaw], "solved": bool(ss.haveSolutionPath()), "exact": exact,
           "status": status.asString(), "length_m": None, "time_first_s": t_first[0],
           "time_final_s": t_final, "state_checks": counts["states"], "motion_checks": counts["motions"]}
    if exact:
        path = ss.getSolutionPath()
        res["length_m"] = path.length()  # sum of Dubins / Reeds-Shepp segment lengths
        # Dense re-check and output: every resolution m for the check, every 5 cm for the CSV.
        sts = [path.getState(i) for i in range(path.getStateCount())]
        dense, tmp = [], space.allocState()
        for s1, s2 in zip(sts, sts[1:]):
            n = max(1, math.ceil(space.distance(s1, s2) / a.resolution))
            for k in range(n):
                space.interpolate(s1, s2, k / n, tmp)
                dense.append((tmp.getX(), tmp.getY(), tmp.getYaw()))
        last = sts[-1]
        dense.append((last.getX(), last.getY(), last.getYaw()))
        arr = fp.np.array(dense)
        res["recheck_valid"] = bool(fp.valid(arr[:, 0], arr[:, 1], arr[:, 2]).all())
        res["end_pose"] = [last.getX(), last.getY(), last.getYaw()]
        if a.csv:
            step = max(1, round(0.05 / a.resolution))
            keep = list(range(0, len(dense) - 1, step)) + [len(dense) - 1]
            with open(a.csv, "w") as f:
                f.write("x,y,theta\n")
                for i in keep:
                    f.write("%.6f,%.6f,%.6f\n" % dense[i])
    return res


# ---------------------------------------------------------------- driver
# ---------------------------------------------------------------- suite mode
def robot_model(slimepath, urdf):
    """(footprint spec, turning radius) of a URDF, from `slimepath export-nav2`."""
    out = subprocess.run([slimepath, "export-nav2", "--robot", urdf], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{slimepath} export-nav2 --robot {urdf}: {out.stderr.strip()}")
    fields = {}
    for line in out.stdout.splitlines():
        key, sep, value = line.partition(":")
        if sep and not line.startswith("#"):
            fields[key.strip()] = value.strip()
    radius = float(fields["minimum_turning_radius"])
    if "footprint" in fields:
        pts = json.loads(json.loads(fields["footprint"]))  # a quoted string holding [[x, y], ...]
        return "poly:" + ";".join(f"{x},{y}" for x, y in pts), radius
    return f"disc:{float(fields['robot_radius'])}", radius


def run_suite(a):
    manifest = parse_ron(open(a.suite, encoding="utf-8").read())
    base = os.path.dirname(os.path.abspath(a.suite))
    done = {}
    if a.resume and os.path.exists(a.out_csv):
        with open(a.out_csv, encoding="utf-8") as f:
            rows = [line.rstrip("\n").split(",") for line in f][1:]
        done = {r[0]: r for r in rows if r and r[0]}
    models = {}
    header = "problem,robot,footprint,turning_radius_m,runs,solved,median_length_m,best_length_m,median_time_first_s,recheck_valid\n"
    if not done:
        open(a.out_csv, "w", encoding="utf-8").write(header)
        open(a.out_runs, "w", encoding="utf-8").close()
    for prob in manifest["problems"]:
        name = prob["name"]
        if a.only and name not in a.only.split(","):
            continue
        if name in done:
            print(f"{name}: already in {a.out_csv}", flush=True)
            continue
        urdf = os.path.relpath(os.path.join(base, prob["robot"]))
        if urdf not in models:
            models[urdf] = robot_model(a.slimepath, urdf)
        footprint, radius = models[urdf]
        map_path = os.path.relpath(os.path.join(base, prob["map"]))
        runs = []
        for i in range(a.runs):
            argv = [sys.executable, os.path.abspath(__file__), "--child", map_path, "--footprint", footprint,
                    "--turning-radius", repr(radius), "--space", "dubins", "--planner", a.planner,
                    "--time", repr(a.time), "--seed", str(a.seed + i), "--runs", "1",
                    "--resolution", repr(a.resolution), "--mem-gb", repr(a.mem_gb)]
            out = subprocess.run(argv, capture_output=True, text=True, env=dict(os.environ, **ONE_THREAD))
            line = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else ""
            try:
                r = json.loads(line)
            except ValueError:
                r = {"seed": a.seed + i, "solved": False, "exact": False,
                     "error": (out.stderr.strip().splitlines() or ["no output"])[-1]}
            r.update(problem=name, run=i)
            runs.append(r)
            with open(a.out_runs, "a", encoding="utf-8") as f:
                f.write(json.dumps(r) + "\n")
        ok = [r for r in runs if r.get("exact")]
        lengths = sorted(r["length_m"] for r in ok)
        firsts = sorted(r["time_first_s"] for r in ok if r.get("time_first_s") is not None)
        med = lambda v: "%.4f" % statistics.median(v) if v else ""
        row = [name, os.path.basename(urdf), footprint.replace(",", " "), "%.4f" % radius, str(a.runs), str(len(ok)),
               med(lengths), "%.4f" % lengths[0] if lengths else "", med(firsts),
               str(sum(1 for r in ok if r.get("recheck_valid")))]
        with open(a.out_csv, "a", encoding="utf-8") as f:
            f.write(",".join(row) + "\n")
        print(f"{name}: {len(ok)}/{a.runs} solved, median {row[6] or '-'} m", flush=True)
    write_markdown(a.out_csv, a.out_md, a)


def write_markdown(csv_path, md_path, a):
    with open(csv_path, encoding="utf-8") as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    head, rows = rows[0], [r for r in rows[1:] if r and r[0]]
    c = {h: i for i, h in enumerate(head)}
    out = [f"OMPL {a.planner} on Dubins curves, {a.time:g} s per run, {a.runs} runs (seeds {a.seed}..{a.seed + a.runs - 1}), "
           f"motions checked every {a.resolution} m; written by `ompl_reference.py --suite`.", "",
           "| problem | robot | R_min (m) | solved | median length (m) | best (m) | median time to first (s) | pass the 0.01 m re-check |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r[c['problem']]} | {r[c['robot']]} | {float(r[c['turning_radius_m']]):.3f} | "
                   f"{r[c['solved']]}/{r[c['runs']]} | {r[c['median_length_m']] or '–'} | {r[c['best_length_m']] or '–'} | "
                   f"{r[c['median_time_first_s']] or '–'} | {r[c['recheck_valid']]}/{r[c['solved']]} |")
    solved = sum(1 for r in rows if int(r[c["solved"]]) > 0)
    out += ["", f"{solved} of {len(rows)} problems solved in at least one run."]
    open(md_path, "w", encoding="utf-8").write("\n".join(out) + "\n")


# Keeps numpy / GEOS / OMPL to one thread each.
ONE_THREAD = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("map", nargs="?", help="map file (RON); not with --suite")
    p.add_argument("--suite", help="a slimepath suite manifest: run every problem (see the docstring)")
    p.add_argument("--slimepath", default="target/release/slimepath", help="slimepath binary (suite mode)")
    p.add_argument("--out-csv", default="benches/reference/suite.csv", help="suite mode: per-problem CSV")
    p.add_argument("--out-md", default="benches/reference/suite.md", help="suite mode: per-problem markdown")
    p.add_argument("--out-runs", default="benches/reference/suite-runs.jsonl", help="suite mode: every run, JSON lines")
    p.add_argument("--only", help="suite mode: comma-separated problem names")
    p.add_argument("--resume", action="store_true", help="suite mode: skip problems already in --out-csv")
    p.add_argument("--start", help="x,y[,yaw] (replaces the map's start)")
    p.add_argument("--goal", help="x,y[,yaw] (replaces the map's goal)")
    p.add_argument("--footprint", default="point", help="rect:LENGTH,WIDTH,XOFFSET | disc:R | point")
    p.add_argument("--turning-radius", type=float, help="minimum turning radius, m (not with --suite)")
    p.add_argument("--space", choices=["dubins", "reeds-shepp"], default="dubins")
    p.add_argument("--planner", choices=["bitstar", "rrtstar"], default="bitstar")
    p.add_argument("--time", type=float, default=10.0, help="planning time per run, s")
    p.add_argument("--runs", type=int, help="runs (default 1; 3 with --suite)")
    p.add_argument("--seed", type=int, default=1, help="run i uses seed + i")
    p.add_argument("--resolution", type=float, default=0.01, help="motion check step, m")
    p.add_argument("--goal-tolerance", type=float, default=0.01, help="free-heading goal region radius, m")
    p.add_argument("--goal-headings", type=int, default=36, help="goal headings sampled if the heading is free")
    p.add_argument("--csv", help="write the shortest exact path as x,y,theta every 5 cm")
    p.add_argument("--mem-gb", type=float, default=4.0, help="address-space limit per run, GB")
    p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.runs is None:
        a.runs = 3 if a.suite else 1
    if a.suite:
        if a.map or a.turning_radius is not None:
            p.error("--suite takes the maps and robots from the manifest: give no MAP or --turning-radius")
        run_suite(a)
        return
    if not a.map or a.turning_radius is None:
        p.error("give MAP and --turning-radius (or --suite)")

    if a.child:  # one run, in this process
        resource.setrlimit(resource.RLIMIT_AS, (int(a.mem_gb * 2**30),) * 2)
        print(json.dumps(plan_once(a)), flush=True)
        os._exit(0)  # skips nanobind's leak report at interpreter exit

    results = []
    for i in range(a.runs):
        argv = [sys.executable, os.path.abspath(__file__), "--child"] + [x for x in sys.argv[1:]]
        argv += ["--seed", str(a.seed + i), "--runs", "1"]
        if a.csv:
            argv += ["--csv", f"{a.csv}.run{i}"]
        out = subprocess.run(argv, capture_output=True, text=True)
        line = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else ""
        try:
            r = json.loads(line)
        except ValueError:
            r = {"seed": a.seed + i, "solved": False, "exact": False,
                 "error": (out.stderr.strip().splitlines() or ["no output"])[-1]}
        r["run"] = i
        results.append(r)
        print(json.dumps(r), flush=True)

    ok = [r for r in results if r.get("exact")]

    def quart(v):
        if not v:
            return None
        q = statistics.quantiles(v, n=4, method="inclusive") if len(v) > 1 else [v[0]] * 3
        return {"min": min(v), "q1": q[0], "median": q[1], "q3": q[2], "max": max(v)}

    summary = {"summary": True, "map": a.map, "planner": a.planner, "space": a.space,
               "runs": a.runs, "exact": len(ok),
               "length_m": quart([r["length_m"] for r in ok]),
               "time_first_s": quart([r["time_first_s"] for r in ok if r["time_first_s"] is not None])}
    if a.csv:
        if ok:
            best = min(ok, key=lambda r: r["length_m"])
            os.replace(f"{a.csv}.run{best['run']}", a.csv)
            summary["csv"] = {"path": a.csv, "run": best["run"], "length_m": best["length_m"]}
        for i in range(a.runs):
            if os.path.exists(f"{a.csv}.run{i}"):
                os.remove(f"{a.csv}.run{i}")
    print(json.dumps(summary), flush=True)


if __name__ == "__main__":
    main()
