"""A map from shapely polygons: accepted as given, planned around, and cleared by the footprint."""

import pytest

import slimepath as sp

shapely = pytest.importorskip("shapely")
from shapely.geometry import MultiPolygon, Point, Polygon  # noqa: E402


def polygons():
    l_shape = Polygon([(3, 2), (7, 2), (7, 3), (4, 3), (4, 8), (3, 8)])  # concave
    pair = MultiPolygon([Polygon([(8, 5), (9, 5), (9, 9), (8, 9)]), Polygon([(1, 9), (2, 9.5), (1, 10)])])
    return l_shape, pair


def test_a_shapely_map_plans_clear_of_every_polygon():
    l_shape, pair = polygons()
    m = sp.Map(((0, 0), (12, 12)), [l_shape, pair, {"center": (6, 6), "radius": 0.8}], (1, 1), (11, 11), name="shapely")
    assert len(m.obstacles) == 4  # the MultiPolygon gives two
    assert m.obstacles[0][0] == "polygon" and m.obstacles[0][1] == list(l_shape.exterior.coords)[:-1]
    radius = 0.3
    p = sp.plan(m, sp.Robot.disc(radius, max_curvature=1.0), seed=1)
    assert p.feasible, p.failure_message
    assert p.kind == "forward"
    blocking = shapely.union_all([l_shape, pair, Point(6, 6).buffer(0.8, 256)])
    s = p.samples
    # The certificate's clearance is a proven lower bound for the disc: its centre stays at
    # least radius + min_clearance from every polygon (the circle's 256-gon lies inside it).
    nearest = min(blocking.distance(Point(x, y)) for x, y in zip(s.x, s.y))
    assert nearest >= radius + p.min_clearance - 1e-9
    assert p.min_clearance > 0


def test_a_path_through_a_shapely_polygon_fails_its_check():
    l_shape, _ = polygons()
    m = sp.Map(((0, 0), (12, 12)), [l_shape], (1, 5), (11, 5))
    cert = sp.check(m, sp.Robot.point(), [(1, 5), (11, 5)])
    assert not cert.feasible and cert.failure == "collision"
