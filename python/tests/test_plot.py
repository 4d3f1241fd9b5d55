"""`Plan.plot` (the `plot` extra): the map, the footprint along the path, and κ(s)."""

import pytest

import slimepath as sp

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")


def test_plot_draws_map_path_footprints_and_curvature(tmp_path):
    m, r = sp.Map.load("maps/reverse/dead-end-1-car.ron"), sp.Robot.from_urdf("robots/ackermann-car.urdf")
    p = sp.plan(m, r, seed=1, reverse=True)
    ax, kappa_ax = p.plot(footprint_every=1.0)
    xs = ax.lines[0].get_xdata()
    assert list(xs) == list(p.samples.x)
    # One outline per piece per metre (and the last pose), besides the bounds and the obstacles.
    pieces = len(r.footprint)
    expected = pieces * (int(p.length // 1.0) + 2)
    assert abs((len(ax.patches) - 1 - len(m.obstacles)) - expected) <= pieces
    assert any(l.get_label() == "reverse" for l in ax.lines)
    assert list(kappa_ax.lines[0].get_ydata()) == list(p.samples.kappa)
    assert [l.get_ydata()[0] for l in kappa_ax.lines[1:]] == [r.max_curvature, -r.max_curvature]
    ax.figure.savefig(tmp_path / "plan.png", dpi=60)
    assert (tmp_path / "plan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_import_does_not_import_matplotlib():
    import subprocess
    import sys

    code = "import sys, slimepath; print('matplotlib' in sys.modules, 'numpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]
