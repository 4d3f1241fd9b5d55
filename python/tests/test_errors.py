"""Errors: a class per exit code, with the CLI's message; "no feasible path" is a result."""

import pytest

import slimepath as sp
from conftest import cli, cli_error

POINT = "robots/point.urdf"


def test_classes_carry_the_exit_codes():
    assert (sp.OutputError.exit_code, sp.InvalidConfig.exit_code, sp.InvalidInput.exit_code,
            sp.StartInCollision.exit_code) == (1, 2, 3, 4)
    for c in (sp.OutputError, sp.InvalidConfig, sp.InvalidInput, sp.StartInCollision):
        assert issubclass(c, sp.SlimepathError) and issubclass(c, Exception)


def test_a_map_with_a_syntax_error_says_where_as_the_cli(tmp_path):
    bad = tmp_path / "bad.ron"
    bad.write_text("(\n    bounds: (min: (0.0, 0.0), max: (10.0, 5.0)),\n    start: (1.0, 1.0)\n    goal: (9.0, 4.0),\n)\n")
    code, message = cli_error("plan", "--map", bad, "--robot", POINT)
    assert code == 3
    with pytest.raises(sp.InvalidInput) as e:
        sp.Map.load(bad)
    assert str(e.value) == message and f"{bad}:4:" in message


def test_an_invalid_obstacle_names_it_as_the_cli(tmp_path):
    bad = tmp_path / "neg.ron"
    bad.write_text("(\n    bounds: (min: (0.0, 0.0), max: (10.0, 5.0)),\n    start: (1.0, 1.0),\n    goal: (9.0, 4.0),\n"
                   "    obstacles: [Circle(center: (5.0, 2.5), radius: -1.0)],\n)\n")
    code, message = cli_error("plan", "--map", bad, "--robot", POINT)
    with pytest.raises(sp.InvalidInput) as e:
        sp.Map.load(bad)
    assert code == 3 and str(e.value) == message and "obstacle 0 (Circle)" in message


def test_a_missing_file_and_a_bad_urdf(tmp_path):
    code, message = cli_error("plan", "--map", "maps/paper-scenario-1.ron", "--robot", tmp_path / "none.urdf")
    with pytest.raises(sp.InvalidInput) as e:
        sp.Robot.from_urdf(tmp_path / "none.urdf")
    assert code == 3 and str(e.value) == message
    urdf = tmp_path / "broken.urdf"
    urdf.write_text("<robot name='x'><link name='a'></robot>")
    code, message = cli_error("plan", "--map", "maps/paper-scenario-1.ron", "--robot", urdf)
    with pytest.raises(sp.InvalidInput) as e:
        sp.Robot.from_urdf(urdf)
    assert code == 3 and str(e.value) == message and str(urdf) in message


def test_a_start_in_collision_is_its_own_class_with_the_cli_message(tmp_path):
    m = tmp_path / "blocked.ron"
    m.write_text("(\n    bounds: (min: (0.0, 0.0), max: (10.0, 5.0)),\n    start: (1.0, 1.0),\n    goal: (9.0, 4.0),\n"
                 "    obstacles: [Circle(center: (1.2, 1.0), radius: 0.5)],\n)\n")
    code, message = cli_error("plan", "--map", m, "--robot", POINT, "--seed", 1)
    with pytest.raises(sp.StartInCollision) as e:
        sp.plan(sp.Map.load(m), sp.Robot.from_urdf(POINT), seed=1)
    assert code == 4 and str(e.value) == message
    assert message.startswith(f"{m}: start pose (1.000, 1.000)")
    # A goal moved into the obstacle is named too, with how it was moved.
    with pytest.raises(sp.StartInCollision, match=r"with start/goal: goal pose \(0\.700, -0\.400\)"):
        sp.plan(sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.point(), goal=(0.7, -0.4))


@pytest.mark.parametrize("flag, value, keyword", [
    ("--population", "1", {"population": 1}),
    ("--max-curvature", "0", {"max_curvature": 0.0}),
    ("--time-limit", "-1", {"time_limit": -1.0}),
    ("--padding", "1e300", {"padding": 1e300}),
    ("--method", "nope", {"method": "nope"}),
    ("--samples", "401", {"samples": 401}),
])
def test_values_out_of_range_are_invalid_config_worded_as_the_cli(flag, value, keyword):
    code, message = cli_error("plan", "--map", "maps/paper-scenario-1.ron", "--robot", POINT, flag, value)
    with pytest.raises(sp.InvalidConfig) as e:
        sp.plan(sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.from_urdf(POINT), seed=1, **keyword)
    assert code == 2
    name = next(iter(keyword))
    assert str(e.value) == message.replace(flag, name).replace("with --method", "with method")


def test_robot_and_map_values_are_checked():
    with pytest.raises(sp.InvalidConfig, match="length must be a finite length > 0 m"):
        sp.Robot.rectangle(-1.0, 0.5)
    with pytest.raises(sp.InvalidConfig, match="max_curvature: 0 is out of range"):
        sp.Robot.disc(0.3, max_curvature=0.0)
    with pytest.raises(sp.InvalidInput, match=r"Map\(\.\.\.\): obstacle 1 \(Polygon\)"):
        sp.Map(((0, 0), (10, 10)), [[(1, 1), (2, 1), (2, 2)], [(3, 3), (4, 4), (3, 4), (4, 3)]], (0.5, 0.5), (9, 9))
    with pytest.raises(sp.StartInCollision, match="start pose"):
        sp.Map(((0, 0), (10, 10)), [], (-1, 0.5), (9, 9))
    with pytest.raises(sp.InvalidConfig, match="holes"):
        shapely = pytest.importorskip("shapely.geometry")
        ring = shapely.Polygon([(1, 1), (5, 1), (5, 5), (1, 5)], [[(2, 2), (3, 2), (3, 3)]])
        sp.Map(((0, 0), (10, 10)), [ring], (0.5, 0.5), (9, 9))


def test_no_feasible_path_is_a_result_with_the_cli_reason(tmp_path):
    code, _, err = cli("plan", "--map", "maps/walled-off.ron", "--robot", POINT, "--seed", 1, "-q")
    p = sp.plan(sp.Map.load("maps/walled-off.ron"), sp.Robot.from_urdf(POINT), seed=1)
    assert code == 5 and not p.feasible
    assert p.failure == "collision" and not p.collision_free
    assert f"no feasible path found within the budget: {p.failure_message}." in err
    # The best attempt can still be saved and drawn.
    p.save(tmp_path / "attempt.json")
    assert sp.Plan.load(tmp_path / "attempt.json").feasible is False


def test_an_unwritable_output_is_an_output_error(tmp_path):
    p = sp.plan(sp.Map.load("maps/paper-scenario-1.ron"), sp.Robot.point(max_curvature=1.0), seed=1, iterations=3)
    with pytest.raises(sp.OutputError, match="cannot write"):
        p.save(tmp_path / "no" / "such" / "dir" / "p.json")
    with pytest.raises(sp.InvalidConfig, match="cannot tell the format"):
        p.save(tmp_path / "p.txt")
    with pytest.raises(sp.InvalidConfig, match="frame_id"):
        p.save(tmp_path / "p.yaml", frame_id="9 bad")
