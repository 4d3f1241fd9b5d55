"""The package and the CLI: the same inputs and seed give the same plan, bit for bit.

Lengths are compared with float.hex (exact), and the whole JSON report too, less its
wall-clock fields; the other output formats byte for byte.
"""

import re

import pytest

import slimepath as sp
from conftest import cli, load_json, without_times

CASES = [
    # (map, robot, extra CLI flags, plan keywords, kind)
    ("maps/paper-scenario-1.ron", "robots/point.urdf", [], {}, "forward"),
    ("maps/suite/parking-1-car.ron", "robots/ackermann-car.urdf", [], {}, "maneuvers"),
    ("maps/reverse/dead-end-1-car.ron", "robots/ackermann-car.urdf", ["--reverse"], {"reverse": True}, "maneuvers"),
    ("maps/reverse/dead-end-1-rect.ron", "robots/rect-diffdrive.urdf", ["--rotate-in-place"], {"rotate_in_place": True}, "maneuvers"),
]


@pytest.mark.parametrize("map_file, robot_file, flags, kwargs, kind", CASES)
@pytest.mark.parametrize("seed", [1, 7])
def test_same_plan_as_the_cli(tmp_path, map_file, robot_file, flags, kwargs, kind, seed):
    out = tmp_path / "cli.json"
    cli("plan", "--map", map_file, "--robot", robot_file, "--seed", seed, "-q", "--out", out, *flags)
    ref = load_json(out)
    p = sp.plan(sp.Map.load(map_file), sp.Robot.from_urdf(robot_file), seed=seed, **kwargs)
    assert p.kind == kind
    assert p.feasible == ref["feasible"]
    assert float.hex(p.length) == float.hex(ref["length"])
    assert without_times(p.to_dict()) == without_times(ref)


def test_every_output_format_matches_the_cli(tmp_path):
    m, r = "maps/reverse/dead-end-1-car.ron", "robots/ackermann-car.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=3, reverse=True)
    for ext in ("csv", "yaml", "geojson"):
        cli("plan", "--map", m, "--robot", r, "--reverse", "--seed", 3, "-q", "--out", tmp_path / f"cli.{ext}")
        p.save(tmp_path / f"py.{ext}")
        assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes(), ext
    p.save(tmp_path / "frame.yaml", frame_id="odom")
    assert "frame_id: odom" in (tmp_path / "frame.yaml").read_text()


def test_forward_formats_and_pictures(tmp_path):
    m, r = "maps/paper-scenario-1.ron", "robots/point.urdf"
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), seed=2)
    cli("plan", "--map", m, "--robot", r, "--seed", 2, "-q", "--out", tmp_path / "cli.csv", "--svg", tmp_path / "cli.svg")
    p.save(tmp_path / "py.csv")
    p.save(tmp_path / "py.svg")
    p.save(tmp_path / "py-profile.svg", format="profile")
    assert (tmp_path / "py.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # The picture says how long planning took; nothing else may differ.
    ms = re.compile(r"[0-9.]+ ms")
    assert ms.sub("", (tmp_path / "py.svg").read_text()) == ms.sub("", (tmp_path / "cli.svg").read_text())
    assert (tmp_path / "py-profile.svg").read_text().startswith("<svg")


def test_load_reads_back_the_cli_report_exactly(tmp_path):
    out = tmp_path / "cli.json"
    cli("plan", "--map", "maps/reverse/u-turn-1-car.ron", "--robot", "robots/ackermann-car.urdf", "--reverse",
        "--seed", 4, "-q", "--out", out)
    loaded = sp.Plan.load(out)
    assert loaded.kind == "maneuvers" and loaded.stage is None
    assert loaded.to_json() == out.read_text()
    assert float.hex(loaded.length) == float.hex(load_json(out)["length"])
    assert loaded.cusps == load_json(out)["cusps"] >= 1
    loaded.save(tmp_path / "again.json")
    assert (tmp_path / "again.json").read_bytes() == out.read_bytes()


def test_a_python_map_plans_as_its_ron_file(tmp_path):
    m = sp.Map.load("maps/paper-scenario-2.ron")
    again = sp.Map(m.bounds, m.obstacles, m.start, m.goal, name=m.name)
    assert again.to_ron() == m.to_ron()
    robot = sp.Robot.point(max_curvature=1.0)
    a, b = sp.plan(m, robot, seed=5), sp.plan(again, robot, seed=5)
    assert float.hex(a.length) == float.hex(b.length)
    again.save(tmp_path / "copy.ron")
    assert sp.Map.load(tmp_path / "copy.ron").to_ron() == m.to_ron()


def test_start_goal_and_overrides_match_the_cli_flags(tmp_path):
    m, r = "maps/paper-scenario-2.ron", "robots/disc-agv.urdf"
    out = tmp_path / "cli.json"
    cli("plan", "--map", m, "--robot", r, "--seed", 9, "-q", "--out", out, "--start", "-9,9,-0.5", "--goal", "9,-9",
        "--max-curvature", "0.8", "--padding", "0.05", "--population", 12, "--method", "adaptive")
    ref = load_json(out)
    p = sp.plan(sp.Map.load(m), sp.Robot.from_urdf(r), start=(-9, 9, -0.5), goal=(9, -9), seed=9, max_curvature=0.8,
                padding=0.05, population=12, method="adaptive")
    assert float.hex(p.length) == float.hex(ref["length"])
    assert p.padding == 0.05 and p.curvature_limit == 0.8 and p.start_heading == -0.5
    assert without_times(p.to_dict()) == without_times(ref)


def test_a_seed_is_picked_and_recorded_when_none_is_given():
    m, r = sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.point(max_curvature=1.0)
    p = sp.plan(m, r, iterations=5)
    again = sp.plan(m, r, iterations=5, seed=p.seed)
    assert float.hex(again.length) == float.hex(p.length)
