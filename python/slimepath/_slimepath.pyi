"""Type stubs of the extension module (python/src/lib.rs). Use the ``slimepath`` package's
classes; these are its building blocks."""

from typing import Any, Optional, Sequence, Tuple

import numpy as np

METHODS: list[str]
CORE_VERSION: str

class SlimepathError(Exception):
    exit_code: Optional[int]

class OutputError(SlimepathError): ...
class InvalidConfig(SlimepathError): ...
class InvalidInput(SlimepathError): ...
class StartInCollision(SlimepathError): ...
class OverBudget(SlimepathError): ...

_End = Tuple[float, float, Optional[float]]

class _Map:
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def bounds(self) -> Tuple[Tuple[float, float], Tuple[float, float]]: ...
    @property
    def start(self) -> Optional[_End]: ...
    @property
    def goal(self) -> Optional[_End]: ...
    def _obstacles(self) -> list[tuple]: ...
    def to_ron(self) -> str: ...
    def save(self, path: str) -> None: ...

class _Robot:
    @property
    def name(self) -> str: ...
    @property
    def max_curvature(self) -> Optional[float]: ...
    @property
    def max_sharpness(self) -> Optional[float]: ...
    @property
    def reverse(self) -> bool: ...
    @property
    def rotate_in_place(self) -> bool: ...
    @property
    def source(self) -> str: ...
    def _outlines(self) -> list[list[Tuple[float, float]]]: ...
    def describe(self) -> str: ...
    def _replace(
        self,
        *,
        max_curvature: Optional[float] = None,
        max_sharpness: Optional[float] = None,
        reverse: Optional[bool] = None,
        rotate_in_place: Optional[bool] = None,
        padding: Optional[float] = None,
    ) -> _Robot: ...

class _Plan:
    @property
    def feasible(self) -> bool: ...
    @property
    def length(self) -> float: ...
    @property
    def kind(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def stage(self) -> Optional[str]: ...
    @property
    def failure_message(self) -> Optional[str]: ...
    @property
    def _has_context(self) -> bool: ...
    def to_json(self, pretty: bool = True, samples: bool = True) -> str: ...
    def _samples(self) -> dict[str, np.ndarray]: ...
    def _encode(self, format: str, frame_id: str = "map") -> bytes: ...
    def _save(self, path: str, format: str, frame_id: str = "map") -> None: ...

def load_map(path: str) -> _Map: ...
def map_from_shapes(
    name: str, bounds: Tuple[Tuple[float, float], Tuple[float, float]], obstacles: list[tuple], start: _End, goal: _End
) -> _Map: ...
def map_from_ros(
    yaml: str, start: Optional[_End] = None, goal: Optional[_End] = None, unknown_free: bool = False
) -> Tuple[_Map, list[str]]: ...
def load_robot(
    path: str, package_paths: Optional[list[Tuple[str, str]]] = None, ignore_links: Optional[list[str]] = None
) -> Tuple[_Robot, list[str]]: ...
def robot_from_pieces(
    name: str,
    label: str,
    pieces: list[tuple],
    max_curvature: Optional[float] = None,
    max_sharpness: Optional[float] = None,
    reverse: bool = False,
    rotate_in_place: bool = False,
) -> _Robot: ...
def load_plan(path: str) -> _Plan: ...
def plan(
    map: _Map,
    robot: _Robot,
    start: Optional[Sequence[float]] = None,
    goal: Optional[Sequence[float]] = None,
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
) -> _Plan: ...
def check(
    map: _Map,
    robot: _Robot,
    path: Any,
    *,
    start: Optional[Sequence[float]] = None,
    goal: Optional[Sequence[float]] = None,
    padding: Optional[float] = None,
    knots: Optional[str] = None,
) -> Tuple[str, Optional[str]]: ...
