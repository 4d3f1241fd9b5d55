"""`check` in Python prints the same verdicts as `slimepath check`, for every kind of path."""

import json

import numpy as np
import pytest

import slimepath as sp
from conftest import cli, load_json


def cli_check(map_file, robot_file, path, *flags):
    code, out, _ = cli("check", "--map", map_file, "--robot", robot_file, "--path", path, *flags)
    return code, json.loads(out)


def test_a_plan_checks_as_its_json_file(tmp_path):
    m, r = "maps/paper-scenario-1.ron", "robots/point.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=1)
    p.save(tmp_path / "p.json")
    code, ref = cli_check(m, r, tmp_path / "p.json")
    cert = sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), p)
    assert cert.to_dict() == ref
    assert cert.feasible is (code == 0) and cert.certified == "hermite-nodes"
    assert float.hex(cert.length) == float.hex(p.length)
    # The file itself, too.
    assert sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), tmp_path / "p.json").to_dict() == ref


def test_a_maneuver_plan_checks_segment_by_segment(tmp_path):
    m, r = "maps/reverse/dead-end-1-car.ron", "robots/ackermann-car.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=2, reverse=True)
    p.save(tmp_path / "p.json")
    code, ref = cli_check(m, r, tmp_path / "p.json")
    cert = sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), p)
    assert code == 0 and cert.to_dict() == ref
    assert cert.certified == "segments" and len(cert.segments) == len(p.segments) >= 2


def test_waypoints_as_an_n_by_2_array_check_as_the_csv(tmp_path):
    m, r = "maps/paper-scenario-1.ron", "robots/point.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=4)
    xy = np.column_stack([p.samples.x, p.samples.y])[::10]
    xy = np.vstack([xy, [p.samples.x[-1], p.samples.y[-1]]])
    (tmp_path / "w.csv").write_text("x,y\n" + "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in xy))
    _, ref = cli_check(m, r, tmp_path / "w.csv")
    cert = sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), xy)
    assert cert.to_dict() == ref
    assert cert.certified in ("polyline", "c2-spline-through-samples")
    # A list of pairs is an array too.
    assert sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), xy.tolist()).to_dict() == ref


def test_poses_as_an_n_by_3_array_show_where_it_reverses(tmp_path):
    m, r = "maps/reverse/dead-end-1-car.ron", "robots/ackermann-car.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=2, reverse=True)
    p.save(tmp_path / "p.yaml")
    _, ref = cli_check(m, r, tmp_path / "p.yaml")
    s = p.samples
    cert = sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), np.column_stack([s.x, s.y, s.theta]))
    assert cert.certified == ref["certified"] == "directed-poses"
    assert cert.feasible == ref["feasible"]
    assert [g["direction"] for g in cert.segments] == [g["direction"] for g in ref["segments"]]
    assert -1 in [g["direction"] for g in cert.segments]


def test_a_path_through_an_obstacle_is_not_feasible_and_says_where():
    m = sp.Map.load("maps/paper-scenario-1.ron")
    straight = np.array([[-10.0, 10.0], [10.0, -10.0]])  # the diagonal crosses the circles
    cert = sp.check(m, sp.Robot.point(max_curvature=1.0), straight)
    assert not cert.feasible and not cert.collision_free
    assert cert.failure == "collision"
    assert "obstacle" in cert.failure_message


def test_a_path_for_other_endpoints_is_refused_unless_they_are_given(tmp_path):
    m, r = "maps/paper-scenario-2.ron", "robots/point.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), start=(-9, 9), goal=(9, -9), seed=1)
    with pytest.raises(sp.InvalidInput, match="start="):
        sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), p)
    cert = sp.check(sp.Map.load(m), sp.Robot.from_urdf(r), p, start=(-9, 9), goal=(9, -9))
    assert cert.start == [-9.0, 9.0]


@pytest.mark.parametrize("bad", [np.zeros((1, 2)), np.zeros((4, 4)), np.array([[0.0, 0.0], [np.nan, 1.0]])])
def test_a_bad_array_is_an_invalid_config(bad):
    with pytest.raises(sp.InvalidConfig):
        sp.check(sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.point(), bad)
