"""``Plan.plot``: the map, the path with its footprint, and κ(s), with matplotlib.

Kept apart from ``__init__`` so that ``import slimepath`` never imports matplotlib (the
``plot`` extra): only a call to ``Plan.plot`` does.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Tuple


def _obstacle_patch(o: tuple, **style: Any) -> Any:
    from matplotlib.patches import Circle, Polygon

    kind = o[0]
    if kind == "circle":
        return Circle(o[1], o[2], **style)
    if kind == "rectangle":
        (cx, cy), (w, h), a = o[1], o[2], o[3]
        c, s = math.cos(a), math.sin(a)
        corners = [(cx + c * x - s * y, cy + s * x + c * y) for x, y in ((-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2))]
        return Polygon(corners, closed=True, **style)
    return Polygon(o[1], closed=True, **style)


def plot_plan(plan: Any, ax: Any, kappa_ax: Any, footprint_every: float) -> Tuple[Any, Any]:
    """See ``Plan.plot``."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, (ax, kappa_ax) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [1.3, 1]})
    smp = plan.samples
    m = plan.map
    if m is not None:
        (x0, y0), (x1, y1) = m.bounds
        ax.add_patch(_obstacle_patch(("rectangle", ((x0 + x1) / 2, (y0 + y1) / 2), (x1 - x0, y1 - y0), 0.0), fill=False, edgecolor="black", linewidth=1.0))
        for o in m.obstacles:
            ax.add_patch(_obstacle_patch(o, facecolor="0.55", edgecolor="0.3", linewidth=0.5))
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    robot = plan.robot
    outlines = robot.footprint if robot is not None else []
    if outlines and footprint_every > 0:
        from matplotlib.patches import Polygon

        next_s = 0.0
        for i in range(len(smp.s)):
            if smp.s[i] + 1e-9 < next_s and i != len(smp.s) - 1:
                continue
            next_s = smp.s[i] + footprint_every
            x, y, t = smp.x[i], smp.y[i], smp.theta[i]
            c, s = math.cos(t), math.sin(t)
            for piece in outlines:
                pts = [(x + c * px - s * py, y + s * px + c * py) for px, py in piece]
                ax.add_patch(Polygon(pts, closed=True, fill=False, edgecolor="tab:blue", alpha=0.35, linewidth=0.6))
    rev = smp.direction < 0
    ax.plot(smp.x, smp.y, color="tab:red", linewidth=1.6, label="forward")
    if rev.any():
        import numpy as np

        ax.plot(np.where(rev, smp.x, np.nan), np.where(rev, smp.y, np.nan), color="tab:purple", linewidth=2.2, label="reverse")
        ax.legend(loc="best", fontsize="small")
    ax.set_aspect("equal")
    verdict = "feasible" if plan.feasible else "NOT feasible"
    ax.set_title(f"{m.name if m is not None else 'plan'}: {verdict}, {plan.length:.2f} m")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if kappa_ax is not None:
        kappa_ax.plot(smp.s, smp.kappa, color="tab:red", linewidth=1.2, label="κ(s)")
        limit = plan.curvature_limit
        if limit is not None:
            for sign in (1, -1):
                kappa_ax.axhline(sign * limit, color="black", linestyle="--", linewidth=0.8)
        kappa_ax.set_xlabel("s (m)")
        kappa_ax.set_ylabel("κ (1/m)")
        kappa_ax.set_title("curvature along the path (±κ_max dashed)")
    return ax, kappa_ax
