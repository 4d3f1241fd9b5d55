"""Samples as NumPy arrays: shapes, dtypes and the invariants of the path they sample."""

import numpy as np

import slimepath as sp


def test_forward_samples_are_float64_with_one_segment():
    p = sp.plan(sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.point(max_curvature=1.0), seed=1)
    s = p.samples
    n = len(s.s)
    for name in ("s", "x", "y", "theta", "kappa", "dkappa"):
        a = getattr(s, name)
        assert a.dtype == np.float64 and a.shape == (n,), name
    assert s.direction.dtype == np.int8 and s.segment.dtype == np.int64
    assert (s.direction == 1).all() and (s.segment == 0).all()
    assert s.as_array().shape == (n, 5) and s.as_array().dtype == np.float64
    # Every 5 cm at most, from 0 to the length, from the start to the goal.
    assert s.s[0] == 0.0 and abs(s.s[-1] - p.length) < 1e-9
    assert np.diff(s.s).max() <= 0.05 + 1e-12 and (np.diff(s.s) > 0).all()
    assert (s.x[0], s.y[0]) == (-10.0, 10.0) and abs(s.x[-1] - 10.0) < 1e-9 and abs(s.y[-1] + 10.0) < 1e-9
    assert np.abs(s.kappa).max() <= p.curvature_limit
    # The samples are the report's, value for value.
    ref = p.to_dict()["samples"]
    assert len(ref) == n and all(float.hex(r["x"]) == float.hex(x) for r, x in zip(ref, s.x))


def test_maneuver_samples_carry_direction_and_segment():
    p = sp.plan(sp.Map.load("maps/reverse/dead-end-1-car.ron"), sp.Robot.from_urdf("robots/ackermann-car.urdf"),
                seed=1, reverse=True)
    s = p.samples
    assert set(np.unique(s.direction)) <= {-1, 0, 1} and (s.direction == -1).any()
    assert s.segment[0] == 0 and s.segment[-1] == len(p.segments) - 1
    assert (np.diff(s.segment) >= 0).all()
    # The distance driven while reversing is the report's reverse length.
    ds = np.diff(s.s)
    assert abs(ds[s.direction[1:] == -1].sum() - p.reverse_length) < 0.06
