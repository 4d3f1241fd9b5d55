"""slimepath: certified, curvature-limited paths for robots with real footprints.

A Python layer over the Rust core (the ``slimepath._slimepath`` extension). Every plan goes
through the same pipeline as ``slimepath plan`` (route first for robots that reverse or turn
on the spot, the forward planner, the route fallback), so the same inputs and seed give the
same path, bit for bit, as the command line.

>>> import slimepath
>>> m = slimepath.Map.load("maps/paper-scenario-1.ron")
>>> robot = slimepath.Robot.point(max_curvature=1.0)
>>> p = slimepath.plan(m, robot, seed=1)
>>> p.feasible, round(p.length, 1)          # doctest: +SKIP
(True, 29.1)
>>> p.samples.x.shape == p.samples.kappa.shape
True

Units are SI throughout: m, rad, 1/m (curvature), 1/m² (sharpness, dκ/ds).

Errors are exceptions with the CLI's message, one class per exit code: ``InvalidConfig`` (2,
a value out of range), ``InvalidInput`` (3, a bad map, robot or path file), ``StartInCollision``
(4, the start or goal in collision or outside the bounds) and ``OutputError`` (1), all
``SlimepathError``. "No feasible path" is a result (``plan.feasible`` is False), not an
exception, as in the CLI; only a task refused before planning, its start and goal too far apart
to certify any path within the budget, raises ``OverBudget`` (5).

``plan`` and ``check`` release the GIL while the core works: threads plan in parallel.

NumPy is imported only when arrays are made, and matplotlib only by ``Plan.plot``, so
``import slimepath`` stays fast.
"""

from __future__ import annotations

import json
import os
import warnings
from typing import TYPE_CHECKING, Any, Iterable, NamedTuple, Optional, Sequence, Tuple, Union

from . import _slimepath as _ext
from ._slimepath import (
    CORE_VERSION,
    METHODS,
    InvalidConfig,
    InvalidInput,
    OutputError,
    OverBudget,
    SlimepathError,
    StartInCollision,
)

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np

__all__ = [
    "Map",
    "Robot",
    "Plan",
    "Samples",
    "Certificate",
    "plan",
    "check",
    "METHODS",
    "CORE_VERSION",
    "SlimepathError",
    "OutputError",
    "InvalidConfig",
    "InvalidInput",
    "StartInCollision",
    "OverBudget",
]
__version__ = CORE_VERSION

PathLike = Union[str, "os.PathLike[str]"]
Pose = Union[Tuple[float, float], Tuple[float, float, float], Sequence[float]]


def _fspath(path: PathLike) -> str:
    return os.fspath(path)


def _pose(p: Optional[Pose], what: str) -> Optional[list]:
    """A pose as the list of 2 or 3 floats the extension takes (it checks the values)."""
    if p is None:
        return None
    if len(p) == 3 and p[2] is None:  # (x, y, None), as Map.start gives it: heading free
        p = (p[0], p[1])
    try:
        values = [float(v) for v in p]
    except (TypeError, ValueError) as e:
        raise InvalidConfig(f"invalid configuration: {what}: expected (x, y) or (x, y, yaw) (m, m, rad), got {p!r}") from e
    return values


def _end(p: Pose, what: str) -> tuple:
    values = _pose(p, what)
    assert values is not None
    if len(values) not in (2, 3):
        raise InvalidConfig(f"invalid configuration: {what}: expected (x, y) or (x, y, yaw) (m, m, rad), got {p!r}")
    return (values[0], values[1], values[2] if len(values) == 3 else None)


def _vertices(coords: Iterable, where: str) -> list:
    try:
        vs = [(float(c[0]), float(c[1])) for c in coords]
    except (TypeError, ValueError, IndexError) as e:
        raise InvalidConfig(f"invalid configuration: {where}: vertices must be (x, y) pairs of numbers") from e
    # A closed ring (shapely, GeoJSON) repeats its first vertex; the map schema does not.
    if len(vs) > 1 and vs[0] == vs[-1]:
        vs.pop()
    return vs


def _obstacles(obstacles: Iterable[Any]) -> list:
    """Obstacles as the extension's tuples (see ``Map``)."""
    out: list = []
    for i, o in enumerate(obstacles):
        where = f"obstacles[{i}]"
        if hasattr(o, "geoms"):  # a shapely MultiPolygon / GeometryCollection
            out.extend(_obstacles(o.geoms))
            continue
        if hasattr(o, "exterior"):
            if len(getattr(o, "interiors", ())) > 0:
                raise InvalidConfig(
                    f"invalid configuration: {where}: a polygon with holes is not supported; give the holes' "
                    "complement as separate polygons"
                )
            out.append(("polygon", _vertices(o.exterior.coords, where)))
        elif isinstance(o, dict):
            if "radius" in o:
                cx, cy = o["center"]
                out.append(("circle", (float(cx), float(cy)), float(o["radius"])))
            elif "size" in o:
                cx, cy = o["center"]
                w, h = o["size"]
                out.append(("rectangle", (float(cx), float(cy)), (float(w), float(h)), float(o.get("angle", 0.0))))
            elif "vertices" in o:
                out.append(("polygon", _vertices(o["vertices"], where)))
            else:
                raise InvalidConfig(
                    f"invalid configuration: {where}: a dict obstacle needs center and radius (a circle), center and "
                    "size (a rectangle) or vertices (a polygon)"
                )
        elif isinstance(o, tuple) and o and o[0] in ("circle", "rectangle", "polygon"):
            out.append(o)
        else:
            out.append(("polygon", _vertices(o, where)))
    return out


class Map:
    """A map: bounds, obstacles, a start and a goal with optional fixed headings (m, rad).

    ``Map(bounds, obstacles, start, goal)`` builds one from plain Python: ``bounds`` is
    ``((xmin, ymin), (xmax, ymax))``; ``start`` and ``goal`` are ``(x, y)`` (heading free) or
    ``(x, y, heading)``; each obstacle is any object with ``exterior.coords`` (a shapely
    Polygon; a MultiPolygon adds each part), a list of ``(x, y)`` vertices (a simple polygon,
    convex or concave, either winding), or a dict ``{"center": (x, y), "radius": r}`` (a
    circle) / ``{"center": (x, y), "size": (w, h), "angle": a}`` (a rectangle). It is
    validated exactly as a map file is (an ``InvalidInput`` names the obstacle).
    """

    __slots__ = ("_m",)

    def __init__(
        self,
        bounds: Tuple[Tuple[float, float], Tuple[float, float]],
        obstacles: Iterable[Any],
        start: Pose,
        goal: Pose,
        *,
        name: str = "python map",
    ) -> None:
        (x0, y0), (x1, y1) = bounds
        b = ((float(x0), float(y0)), (float(x1), float(y1)))
        self._m = _ext.map_from_shapes(name, b, _obstacles(obstacles), _end(start, "start"), _end(goal, "goal"))

    @classmethod
    def _wrap(cls, inner: Any) -> "Map":
        m = cls.__new__(cls)
        m._m = inner
        return m

    @classmethod
    def load(cls, path: PathLike) -> "Map":
        """Reads and validates a RON map file (``maps/*.ron``)."""
        return cls._wrap(_ext.load_map(_fspath(path)))

    @classmethod
    def from_ros(
        cls,
        yaml_path: PathLike,
        start: Optional[Pose] = None,
        goal: Optional[Pose] = None,
        *,
        unknown_free: bool = False,
    ) -> "Map":
        """A ROS map_server map (YAML + PGM/PNG), as ``slimepath import-ros`` converts it.

        Occupied cells (and unknown ones unless ``unknown_free``) become exact rectangles.
        Without ``start``/``goal`` the map has none: give them to ``plan``. The loader's
        warnings are issued as Python warnings.
        """
        s = _end(start, "start") if start is not None else None
        g = _end(goal, "goal") if goal is not None else None
        inner, notes = _ext.map_from_ros(_fspath(yaml_path), s, g, unknown_free)
        for n in notes:
            warnings.warn(n, stacklevel=2)
        return cls._wrap(inner)

    @property
    def name(self) -> str:
        """Display name."""
        return self._m.name

    @property
    def path(self) -> str:
        """The file it came from (``Map(...)`` for one built in Python)."""
        return self._m.path

    @property
    def bounds(self) -> Tuple[Tuple[float, float], Tuple[float, float]]:
        """``((xmin, ymin), (xmax, ymax))``, m."""
        return self._m.bounds

    @property
    def start(self) -> Optional[Tuple[float, float, Optional[float]]]:
        """``(x, y, heading or None)``; None for a ROS map loaded without one."""
        return self._m.start

    @property
    def goal(self) -> Optional[Tuple[float, float, Optional[float]]]:
        """``(x, y, heading or None)``; None for a ROS map loaded without one."""
        return self._m.goal

    @property
    def obstacles(self) -> list:
        """The obstacles as tuples: ``("circle", (cx, cy), r)``, ``("rectangle", (cx, cy), (w, h),
        angle)`` or ``("polygon", [(x, y), ...])``; each is accepted back by ``Map``."""
        return self._m._obstacles()

    def to_ron(self) -> str:
        """The map as RON text (``Map.load`` reads it back bit for bit)."""
        return self._m.to_ron()

    def save(self, path: PathLike) -> None:
        """Writes the map as a RON file, atomically."""
        self._m.save(_fspath(path))

    def __repr__(self) -> str:
        return f"Map({self.name!r}, {len(self.obstacles)} obstacles)"


class Robot:
    """A robot: a footprint in ``base_link`` (m), a curvature limit κ_max (1/m), a sharpness limit
    σ_max = max |dκ/ds| (1/m²), and whether it may reverse or turn on the spot.

    Made by ``Robot.from_urdf`` or ``Robot.rectangle`` / ``Robot.disc`` / ``Robot.point``;
    immutable (``replace`` returns a changed copy), and safe to share between threads.
    """

    __slots__ = ("_r",)

    def __init__(self) -> None:
        raise TypeError("use Robot.from_urdf, Robot.rectangle, Robot.disc or Robot.point")

    @classmethod
    def _wrap(cls, inner: Any) -> "Robot":
        r = object.__new__(cls)
        r._r = inner
        return r

    @classmethod
    def from_urdf(
        cls,
        path: PathLike,
        package_paths: Optional[dict] = None,
        ignore_links: Optional[Sequence[str]] = None,
    ) -> "Robot":
        """Loads a URDF robot: its footprint, κ_max (``<planner><max_curvature>`` or Ackermann
        steering), σ_max and capabilities, as the CLI does.

        ``package_paths`` maps ``package://NAME/`` to a directory (tried before
        ROS_PACKAGE_PATH and AMENT_PREFIX_PATH); ``ignore_links`` leaves links (and what hangs
        below them) out of the footprint. The loader's warnings are issued as Python warnings.
        """
        pp = [(str(k), _fspath(v)) for k, v in (package_paths or {}).items()]
        inner, notes = _ext.load_robot(_fspath(path), pp, list(ignore_links or []))
        for n in notes:
            warnings.warn(n, stacklevel=2)
        return cls._wrap(inner)

    @classmethod
    def _pieces(
        cls,
        name: str,
        label: str,
        pieces: list,
        max_curvature: Optional[float],
        max_sharpness: Optional[float],
        reverse: bool,
        rotate_in_place: bool,
    ) -> "Robot":
        return cls._wrap(
            _ext.robot_from_pieces(name, label, pieces, max_curvature, max_sharpness, reverse, rotate_in_place)
        )

    @classmethod
    def rectangle(
        cls,
        length: float,
        width: float,
        *,
        center: Tuple[float, float] = (0.0, 0.0),
        yaw: float = 0.0,
        max_curvature: Optional[float] = None,
        max_sharpness: Optional[float] = None,
        reverse: bool = False,
        rotate_in_place: bool = False,
        name: str = "rectangle",
    ) -> "Robot":
        """A rectangular footprint ``length`` × ``width`` (m) centred at ``center`` in ``base_link``
        (for a car, base_link is the rear axle: ``center=(wheelbase / 2, 0)`` or so)."""
        piece = ("rectangle", (float(center[0]), float(center[1])), (float(length), float(width)), float(yaw))
        label = f"Robot.rectangle({length}, {width})"
        return cls._pieces(name, label, [piece], max_curvature, max_sharpness, reverse, rotate_in_place)

    @classmethod
    def disc(
        cls,
        radius: float,
        *,
        center: Tuple[float, float] = (0.0, 0.0),
        max_curvature: Optional[float] = None,
        max_sharpness: Optional[float] = None,
        reverse: bool = False,
        rotate_in_place: bool = False,
        name: str = "disc",
    ) -> "Robot":
        """A round footprint of ``radius`` (m) centred at ``center`` in ``base_link``."""
        piece = ("disc", (float(center[0]), float(center[1])), float(radius))
        return cls._pieces(name, f"Robot.disc({radius})", [piece], max_curvature, max_sharpness, reverse, rotate_in_place)

    @classmethod
    def point(
        cls,
        *,
        max_curvature: Optional[float] = None,
        max_sharpness: Optional[float] = None,
        reverse: bool = False,
        rotate_in_place: bool = False,
        name: str = "point",
    ) -> "Robot":
        """A point robot (the paper's model uses ``max_curvature=1.0``)."""
        return cls._pieces(name, "Robot.point()", [], max_curvature, max_sharpness, reverse, rotate_in_place)

    def replace(
        self,
        *,
        max_curvature: Optional[float] = None,
        max_sharpness: Optional[float] = None,
        reverse: Optional[bool] = None,
        rotate_in_place: Optional[bool] = None,
        padding: Optional[float] = None,
    ) -> "Robot":
        """A copy with other limits (``float('inf')`` removes one), capabilities, or the footprint
        grown by ``padding`` m. None keeps the current value."""
        return Robot._wrap(
            self._r._replace(
                max_curvature=max_curvature,
                max_sharpness=max_sharpness,
                reverse=reverse,
                rotate_in_place=rotate_in_place,
                padding=padding,
            )
        )

    @property
    def name(self) -> str:
        """The robot's name."""
        return self._r.name

    @property
    def max_curvature(self) -> Optional[float]:
        """κ_max, 1/m (None: unconstrained)."""
        return self._r.max_curvature

    @property
    def max_sharpness(self) -> Optional[float]:
        """σ_max, the most |dκ/ds| may be, 1/m² (None: unconstrained)."""
        return self._r.max_sharpness

    @property
    def reverse(self) -> bool:
        """May drive backwards."""
        return self._r.reverse

    @property
    def rotate_in_place(self) -> bool:
        """May turn on the spot."""
        return self._r.rotate_in_place

    @property
    def source(self) -> str:
        """The URDF path, or how the robot was built (the plan report's ``robot`` field)."""
        return self._r.source

    @property
    def footprint(self) -> list:
        """The footprint's pieces as outlines in ``base_link``, each a list of ``(x, y)`` (m; discs
        as 32-gons). Empty for a point robot."""
        return self._r._outlines()

    def describe(self) -> str:
        """One line, as ``slimepath info`` prints it."""
        return self._r.describe()

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, max_curvature={self.max_curvature}, reverse={self.reverse})"


class Samples(NamedTuple):
    """A plan's samples every 5 cm along the path, as NumPy arrays of equal length N."""

    s: "np.ndarray"
    """Distance driven from the start, m (float64)."""
    x: "np.ndarray"
    """Position, m (float64)."""
    y: "np.ndarray"
    """Position, m (float64)."""
    theta: "np.ndarray"
    """Body heading, rad (float64; opposite the travel direction when reversing)."""
    kappa: "np.ndarray"
    """Signed curvature in the direction of travel, 1/m (float64)."""
    direction: "np.ndarray"
    """+1 forward, −1 reverse, 0 turning on the spot (int8)."""
    segment: "np.ndarray"
    """Index of the segment, from 0 (int64)."""
    dkappa: "np.ndarray"
    """dκ/ds, 1/m² (float64)."""

    def as_array(self) -> "np.ndarray":
        """``N × 5`` float64: ``s, x, y, theta, kappa``."""
        import numpy as np

        return np.column_stack([self.s, self.x, self.y, self.theta, self.kappa])


_FORMATS = {".json": "json", ".csv": "csv", ".yaml": "nav-path", ".yml": "nav-path", ".geojson": "geojson", ".svg": "svg"}


class Plan:
    """A plan: made by ``plan`` or read back by ``Plan.load``.

    ``feasible`` is the certificate's verdict (collision-free on the continuous swept
    footprint, inside the bounds, within κ_max and σ_max); the best attempt is returned even
    when it is not feasible, with ``failure`` saying why. The certificate's fields are
    attributes (``collision_free``, ``min_clearance``, ...) and all of the JSON report is in
    ``to_dict()``.
    """

    __slots__ = ("_p", "_summary", "map", "robot")

    def __init__(self, inner: Any, map: Optional[Map] = None, robot: Optional[Robot] = None) -> None:
        self._p = inner
        self._summary: Optional[dict] = None
        #: The map it was planned on (None for a plan read from a file).
        self.map = map
        #: The robot it was planned for, before ``padding`` (None for a plan read from a file).
        self.robot = robot

    @classmethod
    def load(cls, path: PathLike) -> "Plan":
        """Reads a plan report (``plan --out FILE.json`` or ``Plan.save``)."""
        return cls(_ext.load_plan(_fspath(path)))

    def _s(self) -> dict:
        if self._summary is None:
            self._summary = json.loads(self._p.to_json(False, False))
        return self._summary

    @property
    def feasible(self) -> bool:
        """Certified feasible."""
        return self._p.feasible

    @property
    def length(self) -> float:
        """Length driven (forward and reverse), m."""
        return self._p.length

    @property
    def kind(self) -> str:
        """``forward`` (one curve) or ``maneuvers`` (segments with cusps or turns on the spot)."""
        return self._p.kind

    @property
    def seed(self) -> int:
        """The seed (the one picked when none was given)."""
        return self._p.seed

    @property
    def stage(self) -> Optional[str]:
        """The pipeline stage that made it: ``route-first``, ``forward-planner`` or
        ``route-fallback`` (None when read from a file)."""
        return self._p.stage

    @property
    def failure(self) -> Optional[str]:
        """One word for why it is not feasible (``collision``, ``bounds``, ``curvature``, ...);
        None when feasible."""
        return self._s().get("failure")

    @property
    def failure_message(self) -> Optional[str]:
        """Why it is not feasible, as the CLI says it (None when feasible, or read from a file)."""
        return self._p.failure_message

    @property
    def certificate(self) -> dict:
        """The certificate's fields: the report without its samples, segments, runs and metrics."""
        drop = {"samples", "segments", "runs", "metrics", "nodes", "route_search", "stops", "history"}
        return {k: v for k, v in self._s().items() if k not in drop}

    def __getattr__(self, name: str) -> Any:
        # Any other field of the report (collision_free, min_clearance, max_curvature,
        # curvature_limit, max_sharpness, sharpness_proof, padding, reverse_length, cusps, ...).
        if name.startswith("_"):
            raise AttributeError(name)
        s = self._s()
        if name in s:
            return s[name]
        raise AttributeError(f"{type(self).__name__!r} has no attribute {name!r}")

    @property
    def segments(self) -> list:
        """The segments: for a plan with cusps or turns each ``{"kind": "curve" | "arcs" | "turn",
        "direction": ±1, "length": ..., ...}`` as the report records it; a forward plan is one
        ``curve`` segment with its nodes."""
        s = self._s()
        if "segments" in s:
            return s["segments"]
        return [
            {
                "kind": "curve",
                "direction": 1,
                "feasible": s["feasible"],
                "length": s["length"],
                "max_curvature": s["max_curvature"],
                "start": s.get("start"),
                "goal": s.get("goal"),
                "start_heading": s.get("start_heading"),
                "goal_heading": s.get("goal_heading"),
                "nodes": s["nodes"],
                "knots": s["knots"],
                "interpolation": s["interpolation"],
            }
        ]

    @property
    def samples(self) -> Samples:
        """The samples every 5 cm as NumPy arrays (see ``Samples``)."""
        d = self._p._samples()
        return Samples(**d)

    def to_json(self, *, pretty: bool = True) -> str:
        """The JSON report, exactly as ``slimepath plan --out FILE.json`` writes it."""
        return self._p.to_json(pretty, True)

    def to_dict(self) -> dict:
        """The JSON report as a dict (samples included)."""
        return json.loads(self._p.to_json(False, True))

    def save(self, path: PathLike, format: Optional[str] = None, *, frame_id: str = "map") -> None:
        """Writes the plan as ``plan --out`` does: ``json`` (the report, which ``check`` and
        ``Plan.load`` read back bit for bit), ``csv`` (the samples), ``nav-path`` (a
        nav_msgs/Path YAML in ``frame_id``) or ``geojson``; or a picture: ``svg`` (map, path and
        footprint) or ``profile`` (κ, dκ/ds and clearance along the path), for a plan made in
        this process. The format follows the extension unless given. Written atomically."""
        p = _fspath(path)
        if format is None:
            format = _FORMATS.get(os.path.splitext(p)[1].lower())
            if format is None:
                raise InvalidConfig(
                    f"invalid configuration: path: cannot tell the format from {p}: end it in .json, .csv, .yaml, "
                    ".geojson or .svg, or give format"
                )
        self._p._save(p, format, frame_id)

    def plot(self, ax: Any = None, *, kappa_ax: Any = None, footprint_every: float = 1.0) -> Tuple[Any, Any]:
        """Draws the map, the path with the footprint every ``footprint_every`` m, and κ(s)
        against ±κ_max, with matplotlib (``pip install slimepath[plot]``).

        With no ``ax`` a new figure with two axes is made; with ``ax`` only, the map goes there
        and κ(s) is drawn only when ``kappa_ax`` is given too. Returns ``(ax, kappa_ax)``.
        """
        from ._plot import plot_plan

        return plot_plan(self, ax, kappa_ax, footprint_every)

    def __repr__(self) -> str:
        verdict = "feasible" if self.feasible else "NOT feasible"
        return f"Plan({verdict}, length={self.length:.3f} m, kind={self.kind!r}, seed={self.seed})"


def plan(
    map: Map,
    robot: Robot,
    start: Optional[Pose] = None,
    goal: Optional[Pose] = None,
    *,
    method: str = "slimepath",
    seed: Optional[int] = None,
    time_limit: Optional[float] = None,
    reverse: Optional[bool] = None,
    rotate_in_place: Optional[bool] = None,
    iterations: Optional[int] = None,
    population: int = 20,
    samples: int = 100,
    max_nodes: int = 4,
    max_curvature: Optional[float] = None,
    max_sharpness: Optional[float] = None,
    padding: Optional[float] = None,
    smooth_route: bool = False,
    knots: str = "uniform",
    collision: str = "swept",
    reverse_penalty: Optional[float] = None,
    cusp_penalty: Optional[float] = None,
    spin_penalty: Optional[float] = None,
    parallel: bool = False,
) -> Plan:
    """Plans a certified path on ``map`` for ``robot``, as ``slimepath plan`` does.

    ``start``/``goal`` replace the map's (``(x, y)``: heading free; ``(x, y, yaw)``: fixed);
    ``seed`` makes the run repeatable (without one a seed is picked and recorded in
    ``Plan.seed``); ``time_limit`` (s) returns the best result so far when it runs out;
    ``reverse``/``rotate_in_place``, ``max_curvature`` (1/m), ``max_sharpness`` (1/m²) and
    ``padding`` (m, grows the footprint, Nav2's footprint_padding) override the robot's.
    The other keywords are ``plan``'s flags of the same names (``method`` is one of
    ``METHODS``). Ranges are the CLI's: a value outside raises ``InvalidConfig``.

    The GIL is released while planning. Raises ``StartInCollision`` when the start or goal is
    in collision or out of bounds; a plan that is not feasible is returned, not raised.
    """
    p = _ext.plan(
        map._m,
        robot._r,
        _pose(start, "start"),
        _pose(goal, "goal"),
        method=method,
        seed=seed,
        time_limit=time_limit,
        reverse=reverse,
        rotate_in_place=rotate_in_place,
        iterations=iterations,
        population=population,
        samples=samples,
        max_nodes=max_nodes,
        max_curvature=max_curvature,
        max_sharpness=max_sharpness,
        padding=padding,
        smooth_route=smooth_route,
        knots=knots,
        collision=collision,
        reverse_penalty=reverse_penalty,
        cusp_penalty=cusp_penalty,
        spin_penalty=spin_penalty,
        parallel=parallel,
    )
    return Plan(p, map, robot)


class Certificate:
    """What ``check`` proved: the JSON object ``slimepath check`` prints, as attributes.

    ``feasible``, ``certified`` (``hermite-nodes``, ``polyline``, ``c2-spline-through-samples``,
    ``segments`` or ``directed-poses``), and for a forward path ``collision_free``,
    ``in_bounds``, ``length`` (m), ``min_clearance`` (a proven lower bound, m),
    ``max_curvature`` (1/m), ``verdicts``, ``failure``; for a path with cusps ``segments``, one
    verdict per segment. ``failure_message`` says why it is not feasible as the CLI does.
    """

    __slots__ = ("_d", "failure_message")

    def __init__(self, doc: dict, failure_message: Optional[str] = None) -> None:
        self._d = doc
        #: Why it is not feasible, in the CLI's words (None when feasible).
        self.failure_message = failure_message

    @property
    def feasible(self) -> bool:
        """Certified feasible."""
        return bool(self._d["feasible"])

    @property
    def certified(self) -> str:
        """What was certified."""
        return self._d["certified"]

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._d[name]
        except KeyError:
            raise AttributeError(f"'Certificate' has no attribute {name!r}") from None

    def __getitem__(self, key: str) -> Any:
        return self._d[key]

    def to_dict(self) -> dict:
        """The JSON object as a dict."""
        return dict(self._d)

    def to_json(self) -> str:
        """The JSON object as ``slimepath check`` prints it (one line, keys sorted)."""
        return json.dumps(self._d, separators=(",", ":"), sort_keys=True)

    def __repr__(self) -> str:
        return f"Certificate(feasible={self.feasible}, certified={self.certified!r})"


def check(
    map: Map,
    robot: Robot,
    path: Union[Plan, PathLike, "np.ndarray", Sequence[Sequence[float]]],
    *,
    start: Optional[Pose] = None,
    goal: Optional[Pose] = None,
    padding: Optional[float] = None,
    knots: Optional[str] = None,
) -> Certificate:
    """Certifies a path from any planner on ``map`` for ``robot``, as ``slimepath check`` does.

    ``path`` is a ``Plan`` (its exact curve, or its segments), a file (plan JSON, CSV with x,y
    columns, nav_msgs/Path YAML, GeoJSON LineString), or an array of waypoints: N × 2
    ``(x, y)``, or N × 3 ``(x, y, theta)`` whose headings show where it reverses or turns on the
    spot. ``start``/``goal`` name the endpoints it was planned for when not the map's;
    ``padding`` (m) defaults to what the plan records. The GIL is released while certifying.
    """
    if isinstance(path, Plan):
        src: Any = path._p
    elif isinstance(path, (str, os.PathLike)):
        src = _fspath(path)
    else:
        import numpy as np

        src = np.ascontiguousarray(path, dtype=np.float64)
        if src.ndim != 2:
            raise InvalidConfig(
                f"invalid configuration: path: expected an N × 2 or N × 3 array, got {src.ndim} dimension(s)"
            )
    doc, why = _ext.check(
        map._m, robot._r, src, start=_pose(start, "start"), goal=_pose(goal, "goal"), padding=padding, knots=knots
    )
    return Certificate(json.loads(doc), why)
