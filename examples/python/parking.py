#!/usr/bin/env python3
"""A parking manoeuvre and a batch of 100 seeds with concurrent.futures, plotted to a PNG.

    pip install ".[plot]"                        # from the repository root
    python examples/python/parking.py            # writes parking.png

1. Backs a car (robots/ackermann-car.urdf, 1.2 × 0.66 m, R_min 1.65 m) into a perpendicular
   stall (maps/reverse/perpendicular-parking-1-car.ron): a plan with a cusp, certified segment
   by segment, then re-checked with ``slimepath.check``.
2. Plans the same car into the parking map of the suite (maps/suite/parking-1-car.ron) with
   100 seeds on a thread pool: ``plan`` releases the GIL, so the threads plan in parallel (a
   route-first plan, as this one, is the same for every seed: the batch shows it).
3. Draws the manoeuvre (footprint every metre, κ(s) against ±κ_max) and the 100 paths.
"""

import argparse
import concurrent.futures as cf
import os
import statistics
import time
from pathlib import Path

import slimepath as sp

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="parking.png", help="the PNG to write (default parking.png)")
    ap.add_argument("--seeds", type=int, default=100, help="plans in the batch (default 100)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 2, help="threads (default: the cores)")
    args = ap.parse_args()

    car = sp.Robot.from_urdf(ROOT / "robots/ackermann-car.urdf")
    print(car.describe())

    # 1. Back into the stall: the car may reverse for this plan.
    stall = sp.Map.load(ROOT / "maps/reverse/perpendicular-parking-1-car.ron")
    park = sp.plan(stall, car, seed=1, reverse=True)
    print(park, f"{park.reverse_length:.2f} m reversing, {park.cusps} cusp(s), stage {park.stage}")
    cert = sp.check(stall, car.replace(reverse=True), park)
    print("re-checked:", cert, [(g["direction"], round(g["length"], 2)) for g in cert.segments])

    # 2. 100 seeds on a thread pool (same inputs and seed -> the same path, whatever the thread).
    lot = sp.Map.load(ROOT / "maps/suite/parking-1-car.ron")
    started = time.perf_counter()
    with cf.ThreadPoolExecutor(max_workers=args.workers) as pool:
        plans = list(pool.map(lambda seed: sp.plan(lot, car, seed=seed), range(args.seeds)))
    wall = time.perf_counter() - started
    lengths = [p.length for p in plans if p.feasible]
    print(f"{len(lengths)}/{len(plans)} certified on {args.workers} thread(s) in {wall:.2f} s; "
          f"length median {statistics.median(lengths):.3f} m, best {min(lengths):.3f} m, worst {max(lengths):.3f} m")

    # 3. The picture (matplotlib: the `plot` extra).
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print('matplotlib is not installed: pip install "slimepath[plot]" to draw the figure')
        return
    fig, (ax_map, ax_kappa, ax_batch) = plt.subplots(1, 3, figsize=(16, 5), gridspec_kw={"width_ratios": [1.2, 1, 1.2]})
    park.plot(ax_map, kappa_ax=ax_kappa, footprint_every=0.5)
    best = min((p for p in plans if p.feasible), key=lambda p: p.length)
    best.plot(ax_batch, footprint_every=2.0)
    for p in plans:
        ax_batch.plot(p.samples.x, p.samples.y, color="tab:orange", alpha=0.15, linewidth=0.8)
    ax_batch.set_title(f"{lot.name}: {len(plans)} seeds, median {statistics.median(lengths):.2f} m")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
