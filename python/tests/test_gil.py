"""`plan` and `check` release the GIL: other Python threads run while the core works.

Proved structurally, never by timing: pure Python code cannot run at all while a thread holds
the GIL inside a native call, so any progress of a Python loop during a plan means the GIL was
released (the 100-plan scaling figure is in benches/python/bench_binding.py).
"""

import threading
import time

import slimepath as sp

MAP = "maps/paper-scenario-1.ron"


def ticks_while(work, n_threads=1):
    """Runs `work` in `n_threads` threads while this thread counts; returns the ticks counted
    while all of them were inside `work`, and the results."""
    inside, results = [], []
    barrier = threading.Barrier(n_threads + 1)

    def run():
        barrier.wait()
        t0 = time.perf_counter()
        r = work()
        inside.append((t0, time.perf_counter()))
        results.append(r)

    threads = [threading.Thread(target=run) for _ in range(n_threads)]
    for t in threads:
        t.start()
    barrier.wait()
    stamps = []
    while any(t.is_alive() for t in threads):
        stamps.append(time.perf_counter())
    for t in threads:
        t.join()
    lo, hi = max(a for a, _ in inside), min(b for _, b in inside)
    return sum(1 for s in stamps if lo < s < hi), results


def test_python_runs_while_a_plan_runs():
    m, r = sp.Map.load(MAP), sp.Robot.point(max_curvature=1.0)
    ticks, (p,) = ticks_while(lambda: sp.plan(m, r, seed=1))
    assert p.feasible
    assert ticks > 1000, ticks


def test_two_plans_and_this_thread_run_at_once():
    m, r = sp.Map.load(MAP), sp.Robot.point(max_curvature=1.0)
    ticks, plans = ticks_while(lambda: sp.plan(m, r, seed=2), n_threads=2)
    # While both plans were in flight, this thread kept counting: neither held the GIL.
    assert ticks > 1000, ticks
    # Sharing one map and robot between threads changes nothing: the same plan twice.
    assert float.hex(plans[0].length) == float.hex(plans[1].length)


def test_python_runs_while_a_check_runs():
    m, r = sp.Map.load(MAP), sp.Robot.point(max_curvature=1.0)
    p = sp.plan(m, r, seed=1)
    ticks, (c,) = ticks_while(lambda: [sp.check(m, r, p) for _ in range(20)][-1])
    assert c.feasible and ticks > 1000, ticks
