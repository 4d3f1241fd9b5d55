#!/usr/bin/env python3
"""Reference planner: OMPL's BIT* (or RRT*) on a slimepath RON map, for comparison with slimepath.

Not part of the Rust build or tests. Needs `pip install ompl shapely` (see README.md here).

    python3 benches/reference/ompl_reference.py maps/warehouse.ron \
        --footprint rect:1.2,0.6,0.45 --turning-radius 1.647 --space dubins \
        --planner bitstar --time 10 --runs 5 --seed 1 --start 2,1,0 --goal 20,13.8,0

Model
  * State space: OMPL's Dubins (forward only) or Reeds-Shepp (reversing) SE(2) space with the
    given minimum turning radius, x/y bounded by the map bounds. The pose is base_link; heading =
    yaw (the body's, also when reversing). `--space spin` is for a robot that turns on the spot
    and does not reverse: OMPL's plain SE(2) space, each motion between two states being a turn
    on the spot to face the second position, a straight line to it and a turn to its heading
    (each turn the shorter way round); its cost is the straight length plus --spin-cost m per
    rad turned (default 0: length only), its `length_m` the length driven. It has no curvature
    limit: slimepath's rotate-in-place robots also drive arcs, but straights and turns on the
    spot can follow an arc that has clearance to spare as closely as they like without being
    longer, so this reference is a length to beat from below, not the same motions.
  * Footprint: `rect:L,W,XOFF` (an L x W rectangle whose centre is XOFF m ahead of base_link),
    `disc:R` (centred on base_link) or `point`.
  * State validity (exact geometry, shapely/GEOS): the footprint lies inside the bounds and does
    not intersect (touching counts) any obstacle (an STR-tree query). Rectangles and polygons are exact;
    Circle obstacles become 256-gons *circumscribing* the circle (conservative by at most
    r * 7.5e-5). A disc footprint uses the exact distance to the obstacles (> R).
  * Motion validity: states are checked every `--resolution` m (default 0.01) of base_link arc
    length along the Dubins/Reeds-Shepp curve (a footprint corner at distance c from base_link
    moves at most (1 + c / R_min) times as far); with `--space spin`, every `--resolution` m
    along each straight and in steps that move the farthest footprint corner `--resolution` m
    through each turn. This is sampled, not certified like slimepath: `--certify URDF` certifies
    each run's dense path in this process with the slimepath Python package (`pip install .` at
    the repository root): `slimepath.check` on the poses (x, y, theta), which reads the reversing
    and turning on the spot from the headings, as `slimepath check` reads a nav_msgs/Path. Each
    run's JSON line then gains `slimepath_certified` (the verdict), `slimepath_certified_as`
    and, for a forward path, `slimepath_min_clearance` (m); in suite mode `--certify` takes each
    problem's robot (with the manifest's reverse / rotate_in_place).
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

Output: one JSON line per run (solved, exact, length_m, time_first_s, time_final_s, cusps (changes
of direction along the dense path), spins and spin_rad with --space spin, ...), then a summary
JSON line with the quartiles over solved runs. `--csv PATH` writes the shortest exact path as
`x,y,theta,direction` every 5 cm (theta the body heading in rad; direction +1 forward, -1
reverse, 0 turning on the spot), with every pose where the direction changes written once for
each direction, as slimepath writes a cusp.

Suite mode: `--suite maps/suite/suite.ron` runs every problem of a slimepath suite manifest
(`--runs` runs each, default 3, of `--time` s), taking each robot's footprint (its convex
outline, `footprint:`) and turning radius (`minimum_turning_radius:`) from
`slimepath export-nav2 --robot URDF` (`--slimepath BIN`, default target/release/slimepath),
and writes `--out-csv` (default benches/reference/suite.csv: solved x/N and the median length
per problem, the table `slimepath batch --suite` compares against), `--out-md` (the same as
markdown) and `--out-runs` (every run's JSON line). Runs are sequential, one process at a time,
each single-threaded: the whole suite uses one core. Without --out-csv the outputs are the
manifest's `reference` CSV and, beside it, the same name with .md and -runs.jsonl. `--space auto`
(the default in suite mode) takes each problem's space from its manifest entry: reeds-shepp with
`reverse: true`, spin with `rotate_in_place: true` alone, dubins otherwise; with a space other
than dubins the CSV gains `space`, `median_cusps` and `median_spins`, and `--forward-only` also
runs each problem on Dubins curves (`dubins_runs`, `dubins_solved`, `dubins_median_length_m`):
`--suite maps/reverse/suite.ron --forward-only` writes benches/reference/reverse.csv.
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
class Obstacles:
    """The obstacles in an STR-tree (GEOS), queried in batches: a geometry hits the obstacles'
    union exactly when it hits one of them, and is farther than r from the union exactly when it
    is farther than r from each. Same answers as one prepared union, but the union of 10,000
    polygons takes seconds to build and each query against it scans every part (0.6 ms per pose
    on the 10,000-polygon map), where the tree takes microseconds."""

    def __init__(self, shapes):
        import shapely
        self.tree = shapely.STRtree(shapes)

    def intersecting(self, geoms):
        """Boolean array: geoms[i] intersects (touching counts) some obstacle."""
        import numpy as np
        hit = np.zeros(len(geoms), dtype=bool)
        pairs = self.tree.query(geoms, predicate="intersects")
        hit[pairs[0]] = True
        return hit

    def within(self, points, r):
        """Boolean array: points[i] is at most r from some obstacle."""
        import numpy as np
        hit = np.zeros(len(points), dtype=bool)
        pairs = self.tree.query(points, predicate="dwithin", distance=r)
        hit[pairs[0]] = True
        return hit


def obstacle_union(m):
    """The map's obstacles as shapely geometry, in an [`Obstacles`] index."""
    from shapely.geometry import Point, Polygon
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
    return Obstacles(shapes)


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
                ok[ok] = ~self.union.intersecting(polys)
            return ok
        r = self.r
        ok = (x - r >= self.x0) & (x + r <= self.x1) & (y - r >= self.y0) & (y + r <= self.y1)
        if ok.any():
            pts = shapely.points(x[ok], y[ok])
            ok[ok] = ~self.union.within(pts, r) if r > 0 else ~self.union.intersecting(pts)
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

    spin = a.space == "spin"
    if spin:
        space = ob.SE2StateSpace()
    else:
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
    tmp_state = space.allocState()

    def poses(s1, s2):
        """The poses after s1 up to s2 along the motion from s1 to s2, at most `resolution` m
        apart for every footprint point: along the Dubins / Reeds-Shepp curve, or spin, straight,
        spin (a spin in steps that move the farthest footprint corner `resolution` m)."""
        if not spin:
            n = max(1, math.ceil(space.distance(s1, s2) / a.resolution))
            out = []
            for k in range(1, n + 1):
                space.interpolate(s1, s2, k / n, tmp_state)
                out.append((tmp_state.getX(), tmp_state.getY(), tmp_state.getYaw()))
            return out
        out = []
        x, y, t = s1.getX(), s1.getY(), s1.getYaw()
        for kind, value in spin_pieces(x, y, t, s2.getX(), s2.getY(), s2.getYaw()):
            if kind == "spin":
                n = max(1, math.ceil(abs(value) * max(fp.r, 1e-9) / a.resolution))
                out += [(x, y, t + value * k / n) for k in range(1, n + 1)]
                t += value
            else:
                n = max(1, math.ceil(value / a.resolution))
                c, sn = math.cos(t), math.sin(t)
                out += [(x + c * value * k / n, y + sn * value * k / n, t) for k in range(1, n + 1)]
                x, y = x + c * value, y + sn * value
        return out

    class MotionValidator(ob.MotionValidator):
        """Checks the poses of `poses`, 64 at a time (vectorized)."""

        def __init__(self, si):
            super().__init__(si)

        def checkMotion(self, s1, s2, *rest):
            counts["motions"] += 1
            ps = poses(s1, s2)
            for lo in range(0, len(ps), 64):
                xs, ys, ts = zip(*ps[lo:lo + 64])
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
    if spin:
        class SpinObjective(ob.OptimizationObjective):
            """Length driven (the straight piece) plus --spin-cost m per rad turned on the spot."""

            def __init__(self, si):
                super().__init__(si)

            def stateCost(self, st):
                return ob.Cost(0.0)

            def motionCost(self, s1, s2):
                ps = spin_pieces(s1.getX(), s1.getY(), s1.getYaw(), s2.getX(), s2.getY(), s2.getYaw())
                return ob.Cost(sum(v if k == "straight" else a.spin_cost * abs(v) for k, v in ps))

            def motionCostHeuristic(self, s1, s2):
                return ob.Cost(math.hypot(s2.getX() - s1.getX(), s2.getY() - s1.getY()))

        ss.setOptimizationObjective(SpinObjective(si))
    else:
        ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = og.BITstar(si) if a.planner == "bitstar" else og.RRTstar(si)
    if a.first and a.planner == "bitstar":
        # BIT*'s own switch: stop at its first exact solution (the time a user waits for a path).
        planner.setStopOnSolnImprovement(True)
    ss.setPlanner(planner)
    ss.setup()

    t_first = [None]
    t0 = time.perf_counter()

    def stop():
        t = time.perf_counter() - t0
        if t_first[0] is None and math.isfinite(planner.bestCost().value()):
            t_first[0] = t
        return t >= a.time or (a.first and t_first[0] is not None)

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
        sts = [path.getState(i) for i in range(path.getStateCount())]
        if spin:
            pieces = [p for s1, s2 in zip(sts, sts[1:])
                      for p in spin_pieces(s1.getX(), s1.getY(), s1.getYaw(), s2.getX(), s2.getY(), s2.getYaw())]
            res["length_m"] = sum(v for k, v in pieces if k == "straight")  # length driven
            res["spin_rad"] = sum(abs(v) for k, v in pieces if k == "spin")
            res["spins"] = sum(1 for k, v in pieces if k == "spin" and abs(v) > 1e-6)
        else:
            res["length_m"] = path.length()  # sum of Dubins / Reeds-Shepp segment lengths
        # Dense re-check and output: every resolution m for the check, every 5 cm for the CSV.
        first = sts[0]
        dense = [(first.getX(), first.getY(), first.getYaw())]
        for s1, s2 in zip(sts, sts[1:]):
            dense += poses(s1, s2)
        last = sts[-1]
        arr = fp.np.array(dense)
        res["recheck_valid"] = bool(fp.valid(arr[:, 0], arr[:, 1], arr[:, 2]).all())
        res["end_pose"] = [last.getX(), last.getY(), last.getYaw()]
        # Direction of each step: +1 forward, -1 reverse (against the heading), 0 on the spot.
        steps = []
        for (x1, y1, t1), (x2, y2, _) in zip(dense, dense[1:]):
            along = (x2 - x1) * math.cos(t1) + (y2 - y1) * math.sin(t1)
            steps.append(0 if math.hypot(x2 - x1, y2 - y1) < 1e-9 else (1 if along > 0 else -1))
        moving = [d for d in steps if d != 0]
        res["cusps"] = sum(1 for u, v in zip(moving, moving[1:]) if u != v)
        if a.certify:
            res.update(certify_with_slimepath(a, dense))
        if a.csv:
            # Every 5 cm, and every pose where the direction changes written once for each
            # direction (as `slimepath plan` writes a cusp: the last pose of one segment and the
            # first of the next).
            step = max(1, round(0.05 / a.resolution))
            with open(a.csv, "w") as f:
                f.write("x,y,theta,direction\n")
                for i, pose in enumerate(dense):
                    before = steps[i - 1] if i > 0 else steps[0] if steps else 1
                    after = steps[i] if i < len(steps) else before
                    if before != after:
                        f.write("%.6f,%.6f,%.6f,%d\n" % (*pose, before))
                        f.write("%.6f,%.6f,%.6f,%d\n" % (*pose, after))
                    elif i % step == 0 or i == len(dense) - 1:
                        f.write("%.6f,%.6f,%.6f,%d\n" % (*pose, after))
    return res


def certify_with_slimepath(a, dense):
    """slimepath's verdict on OMPL's dense path (see the docstring's --certify), in process."""
    try:
        import numpy as np
        import slimepath as sp
    except ImportError as e:
        return {"slimepath_certified": None, "slimepath_error": f"the slimepath package is not installed ({e})"}
    xy = lambda t: [float(v) for v in t.split(",")] if t else None
    try:
        robot = sp.Robot.from_urdf(a.certify).replace(
            reverse=True if a.space == "reeds-shepp" else None, rotate_in_place=True if a.space == "spin" else None)
        cert = sp.check(sp.Map.load(a.map), robot, np.array(dense), start=xy(a.start), goal=xy(a.goal))
    except sp.SlimepathError as e:
        return {"slimepath_certified": False, "slimepath_error": str(e)}
    out = {"slimepath_certified": cert.feasible, "slimepath_certified_as": cert.certified}
    if not cert.feasible:
        out["slimepath_failure"] = cert.failure_message
    if cert.certified not in ("segments", "directed-poses"):
        out["slimepath_min_clearance"] = cert.min_clearance
    return out


def spin_pieces(x1, y1, t1, x2, y2, t2):
    """The motion of a robot that turns on the spot from (x1, y1, t1) to (x2, y2, t2): turn to
    face (x2, y2), drive straight to it, turn to t2 (each turn the shorter way round), as
    [("spin", rad), ("straight", m), ("spin", rad)]; a single spin when the positions agree."""
    wrap = lambda t: (t + math.pi) % (2 * math.pi) - math.pi
    d = math.hypot(x2 - x1, y2 - y1)
    if d < 1e-9:
        return [("spin", wrap(t2 - t1))]
    h = math.atan2(y2 - y1, x2 - x1)
    return [("spin", wrap(h - t1)), ("straight", d), ("spin", wrap(t2 - h))]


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


def problem_space(prob, a):
    """The reference's space for a manifest problem: --space, or with --space auto the one its
    capabilities call for: reeds-shepp when it may reverse, spin when it may only turn on the
    spot, dubins otherwise."""
    if a.space != "auto":
        return a.space
    if prob.get("reverse"):
        return "reeds-shepp"
    return "spin" if prob.get("rotate_in_place") else "dubins"


def run_problem(a, name, map_path, footprint, radius, space, out_runs):
    """--runs single-threaded child runs of one problem in `space`; each run's JSON line is
    appended to `out_runs`. Returns the runs."""
    runs = []
    for i in range(a.runs):
        argv = [sys.executable, os.path.abspath(__file__), "--child", map_path, "--footprint", footprint,
                "--turning-radius", repr(radius), "--space", space, "--planner", a.planner,
                "--time", repr(a.time), "--seed", str(a.seed + i), "--runs", "1",
                "--resolution", repr(a.resolution), "--mem-gb", repr(a.mem_gb), "--spin-cost", repr(a.spin_cost)]
        if a.first:
            argv.append("--first")
        if a.certify:
            argv += ["--certify", a.certify_robot]
        out = subprocess.run(argv, capture_output=True, text=True, env=dict(os.environ, **ONE_THREAD))
        line = out.stdout.strip().splitlines()[-1] if out.stdout.strip() else ""
        try:
            r = json.loads(line)
        except ValueError:
            r = {"seed": a.seed + i, "solved": False, "exact": False, "space": space,
                 "error": (out.stderr.strip().splitlines() or ["no output"])[-1]}
        r.update(problem=name, run=i)
        runs.append(r)
        with open(out_runs, "a", encoding="utf-8") as f:
            f.write(json.dumps(r) + "\n")
    return runs


def run_suite(a):
    manifest = parse_ron(open(a.suite, encoding="utf-8").read())
    base = os.path.dirname(os.path.abspath(a.suite))
    # Default outputs: the manifest's `reference` CSV, with .md and -runs.jsonl beside it.
    ref = manifest.get("reference")
    if a.out_csv:
        stem = os.path.splitext(a.out_csv)[0]
    else:
        stem = os.path.splitext(os.path.relpath(os.path.join(base, ref)))[0] if ref else "benches/reference/suite"
    a.out_csv = a.out_csv or stem + ".csv"
    a.out_md = a.out_md or stem + ".md"
    a.out_runs = a.out_runs or stem + "-runs.jsonl"
    spaces = {p["name"]: problem_space(p, a) for p in manifest["problems"]}
    # The forward suite's CSV keeps its columns; a suite planned in other spaces, or with the
    # forward-only pass, says which space and how often forward-only (Dubins) curves solve it.
    extended = a.forward_only or any(sp != "dubins" for sp in spaces.values())
    done = {}
    if a.resume and os.path.exists(a.out_csv):
        with open(a.out_csv, encoding="utf-8") as f:
            rows = [line.rstrip("\n").split(",") for line in f][1:]
        done = {r[0]: r for r in rows if r and r[0]}
    models = {}
    header = "problem,robot,footprint,turning_radius_m,runs,solved,median_length_m,best_length_m,median_time_first_s,recheck_valid"
    if extended:
        header += ",space,median_cusps,median_spins,dubins_runs,dubins_solved,dubins_median_length_m"
    if not done:
        open(a.out_csv, "w", encoding="utf-8").write(header + "\n")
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
        space = spaces[name]
        a.certify_robot = urdf
        runs = run_problem(a, name, map_path, footprint, radius, space, a.out_runs)
        ok = [r for r in runs if r.get("exact")]
        lengths = sorted(r["length_m"] for r in ok)
        firsts = sorted(r["time_first_s"] for r in ok if r.get("time_first_s") is not None)
        med = lambda v: "%.4f" % statistics.median(v) if v else ""
        row = [name, os.path.basename(urdf), footprint.replace(",", " "), "%.4f" % radius, str(a.runs), str(len(ok)),
               med(lengths), "%.4f" % lengths[0] if lengths else "", med(firsts),
               str(sum(1 for r in ok if r.get("recheck_valid")))]
        note = ""
        if extended:
            # Medians of counts: the lower middle value, as statistics.median_low.
            mlow = lambda v: str(statistics.median_low(v)) if v else ""
            row += [space, mlow([r.get("cusps", 0) for r in ok]), mlow([r.get("spins", 0) for r in ok])]
            if space == "dubins":
                fwd = runs
            elif a.forward_only:
                fwd = run_problem(a, name, map_path, footprint, radius, "dubins", a.out_runs)
            else:
                fwd = None
            if fwd is None:
                row += ["", "", ""]
            else:
                fok = sorted(r["length_m"] for r in fwd if r.get("exact"))
                row += [str(len(fwd)), str(len(fok)), med(fok)]
                note = f"; dubins {len(fok)}/{len(fwd)}"
        with open(a.out_csv, "a", encoding="utf-8") as f:
            f.write(",".join(row) + "\n")
        print(f"{name}: {space} {len(ok)}/{a.runs} solved, median {row[6] or '-'} m{note}", flush=True)
    write_markdown(a.out_csv, a.out_md, a)


def write_markdown(csv_path, md_path, a):
    with open(csv_path, encoding="utf-8") as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    head, rows = rows[0], [r for r in rows[1:] if r and r[0]]
    c = {h: i for i, h in enumerate(head)}
    extended = "space" in c
    spaces = sorted({r[c["space"]] for r in rows}) if extended else ["dubins"]
    names = {"dubins": "Dubins curves", "reeds-shepp": "Reeds-Shepp curves",
             "spin": f"spin-straight-spin motions (SE(2), cost: length + {a.spin_cost:g} m/rad turned)"}
    out = [f"OMPL {a.planner} on {', '.join(names.get(s, s) for s in spaces)}, {a.time:g} s per run, {a.runs} runs "
           f"(seeds {a.seed}..{a.seed + a.runs - 1}), motions checked every {a.resolution} m; written by "
           "`ompl_reference.py --suite`.", ""]
    if extended:
        out += ["| problem | robot | R_min (m) | space | solved | median length (m) | best (m) | median time to first (s) "
                "| pass the 0.01 m re-check | median cusps, spins | Dubins (forward only) solved, median (m) |",
                "|---|---|---|---|---|---|---|---|---|---|---|"]
    else:
        out += ["| problem | robot | R_min (m) | solved | median length (m) | best (m) | median time to first (s) "
                "| pass the 0.01 m re-check |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        cells = [r[c["problem"]], r[c["robot"]], "%.3f" % float(r[c["turning_radius_m"]])]
        if extended:
            cells.append(r[c["space"]])
        cells += [f"{r[c['solved']]}/{r[c['runs']]}", r[c["median_length_m"]] or "–", r[c["best_length_m"]] or "–",
                  r[c["median_time_first_s"]] or "–", f"{r[c['recheck_valid']]}/{r[c['solved']]}"]
        if extended:
            cells.append(f"{r[c['median_cusps']] or '–'}, {r[c['median_spins']] or '–'}")
            dub = "–" if not r[c["dubins_runs"]] else \
                f"{r[c['dubins_solved']]}/{r[c['dubins_runs']]}, {r[c['dubins_median_length_m']] or '–'}"
            cells.append(dub)
        out.append("| " + " | ".join(cells) + " |")
    solved = sum(1 for r in rows if int(r[c["solved"]]) > 0)
    out += ["", f"{solved} of {len(rows)} problems solved in at least one run."]
    if extended and any(r[c["dubins_runs"]] for r in rows):
        fwd = [r for r in rows if r[c["dubins_runs"]]]
        unsolved = sum(1 for r in fwd if int(r[c["dubins_solved"]]) == 0)
        out[-1] += f" Forward-only Dubins curves solve none of the runs of {unsolved} of {len(fwd)}."
    open(md_path, "w", encoding="utf-8").write("\n".join(out) + "\n")


# Keeps numpy / GEOS / OMPL to one thread each.
ONE_THREAD = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("map", nargs="?", help="map file (RON); not with --suite")
    p.add_argument("--suite", help="a slimepath suite manifest: run every problem (see the docstring)")
    p.add_argument("--slimepath", default="target/release/slimepath", help="slimepath binary (suite mode)")
    p.add_argument("--out-csv", help="suite mode: per-problem CSV (default: the manifest's reference, "
                   "else benches/reference/suite.csv)")
    p.add_argument("--out-md", help="suite mode: per-problem markdown (default: the CSV's name, .md)")
    p.add_argument("--out-runs", help="suite mode: every run, JSON lines (default: the CSV's name, -runs.jsonl)")
    p.add_argument("--forward-only", action="store_true",
                   help="suite mode: also run every problem on Dubins curves (dubins_* columns)")
    p.add_argument("--spin-cost", type=float, default=0.0,
                   help="--space spin: cost of turning on the spot, m per rad (default 0: length only)")
    p.add_argument("--only", help="suite mode: comma-separated problem names")
    p.add_argument("--resume", action="store_true", help="suite mode: skip problems already in --out-csv")
    p.add_argument("--start", help="x,y[,yaw] (replaces the map's start)")
    p.add_argument("--goal", help="x,y[,yaw] (replaces the map's goal)")
    p.add_argument("--footprint", default="point", help="rect:LENGTH,WIDTH,XOFFSET | disc:R | point")
    p.add_argument("--turning-radius", type=float, help="minimum turning radius, m (not with --suite or --space spin)")
    p.add_argument("--space", choices=["dubins", "reeds-shepp", "spin", "auto"],
                   help="dubins (forward), reeds-shepp (reversing), spin (turning on the spot: spin, straight, "
                        "spin; no curvature limit); auto (--suite only, the default there): from each problem's "
                        "reverse / rotate_in_place; default dubins without --suite")
    p.add_argument("--planner", choices=["bitstar", "rrtstar"], default="bitstar")
    p.add_argument("--first", action="store_true",
                   help="stop at the first exact solution (BIT*: setStopOnSolnImprovement(True)); "
                        "time_first_s is then the time to any path, as first_solution.py compares")
    p.add_argument("--time", type=float, default=10.0, help="planning time per run, s")
    p.add_argument("--runs", type=int, help="runs (default 1; 3 with --suite)")
    p.add_argument("--seed", type=int, default=1, help="run i uses seed + i")
    p.add_argument("--resolution", type=float, default=0.01, help="motion check step, m")
    p.add_argument("--goal-tolerance", type=float, default=0.01, help="free-heading goal region radius, m")
    p.add_argument("--goal-headings", type=int, default=36, help="goal headings sampled if the heading is free")
    p.add_argument("--csv", help="write the shortest exact path as x,y,theta every 5 cm")
    p.add_argument("--certify", nargs="?", const="suite", metavar="URDF",
                   help="certify each run's path with the slimepath Python package for this robot "
                        "(suite mode: no value, each problem's robot)")
    p.add_argument("--mem-gb", type=float, default=4.0, help="address-space limit per run, GB")
    p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.runs is None:
        a.runs = 3 if a.suite else 1
    if a.space is None:
        a.space = "auto" if a.suite else "dubins"
    if a.suite:
        if a.map or a.turning_radius is not None:
            p.error("--suite takes the maps and robots from the manifest: give no MAP or --turning-radius")
        run_suite(a)
        return
    if a.space == "auto":
        p.error("--space auto is for --suite")
    if not a.map or (a.turning_radius is None and a.space != "spin"):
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
