"""The paper's nested loop against warm `coupled` solves (the four paper cases), and the cold solve.

Prints, measured in this run on this machine:

* a cold solve in a new process (model load + building the problem + the solve), wall time;
* the first solve of a second formulation (flexion with a lateral bend), including its problem;
* warm ``coupled`` solves: median and max over the four paper cases (each re-solved after a
  +1 % change of L4-L5 k33, as a stiffness sweep does) and over a flexion sweep (L1-S1 flexion
  14 -> 16 deg in 0.25 deg steps, each point warm-started from the previous one, from the third
  on from the secant step through the last two, where the solver does that); the time is
  the whole ``solve`` call (IPOPT and the evaluation of every reported load) and IPOPT's share;
* the ``paper`` nested loop on the same functions for the four cases, and the ratio;
* the peak memory of this process.

    python benchmarks/bench_paper_loop.py [--repeats 3] [--skip-cold]

Only the public API is used, so the same script times an older checkout
(``PYTHONPATH=<old tree> python benchmarks/bench_paper_loop.py``) for before/after figures. Until
issue 19's table this script was ``bench_speed.py``; the figures of ``docs/performance.md`` that name
``bench_speed.py`` came from it.
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

CASES = [("flexion_22", "coupled"), ("flexion_22", "uncoupled"), ("flexion_45", "coupled"), ("flexion_45", "uncoupled")]

COLD = """
import time
t0 = time.perf_counter()
import lumbarfdk
from lumbarfdk.joints import Stiffness
from lumbarfdk.fdk import solve
from lumbarfdk.posture import Posture
model = lumbarfdk.load_model()
t1 = time.perf_counter()
sol = solve(model, Posture.preset("flexion_22"), Stiffness.preset("coupled"), "coupled")
t2 = time.perf_counter()
assert sol.converged
print(f"{t1 - t0:.3f} {t2 - t1:.3f}")
"""


def peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def timed(s, posture, stiffness, warm):
    t0 = time.perf_counter()
    sol = s.solve(posture, stiffness, warm_start=warm)
    return time.perf_counter() - t0, sol


def cold_process(repeats: int) -> None:
    walls, parts = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", COLD], capture_output=True, text=True, check=True).stdout
        walls.append(time.perf_counter() - t0)
        parts.append([float(v) for v in out.split()])
    load, solve = np.median(np.array(parts), axis=0)
    print(f"cold solve in a new process (flexion_22 coupled), median of {repeats}: {statistics.median(walls):.2f} s wall "
          f"(import + model load {load:.2f} s, building the problem + solve {solve:.2f} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--skip-cold", action="store_true", help="do not time the cold solve in a new process")
    args = ap.parse_args()
    if not args.skip_cold:
        cold_process(args.repeats)

    import lumbarfdk
    from lumbarfdk.joints import Stiffness
    from lumbarfdk.fdk import solver
    from lumbarfdk.posture import Posture

    model = lumbarfdk.load_model()
    coupled, paper = solver(model, "coupled"), solver(model, "paper")
    t0 = time.perf_counter()
    coupled.solve(Posture.preset("flexion_22"), Stiffness.preset("coupled"))
    print(f"first coupled solve in this process, including building the problem: {time.perf_counter() - t0:.2f} s")
    t0 = time.perf_counter()  # a second formulation (bend among the rule axes): another problem of the same model
    sol = coupled.solve(Posture.preset("flexion_22").with_values(lateral_bend_deg=5.0), Stiffness.preset("coupled"))
    print(f"first solve of a second formulation (flexion + 5 deg bend), including building its problem: "
          f"{time.perf_counter() - t0:.2f} s ({'converged' if sol.converged else 'NOT converged'})")

    warm_case, warm_ipopt, paper_t, rows = [], [], [], []
    for posture_name, stiff_name in CASES:
        posture, base = Posture.preset(posture_name), Stiffness.preset(stiff_name)
        k33 = base.term("L4-L5", "k33", units="published")
        tw, ti, tp, its = [], [], [], []
        for r in range(args.repeats):
            timed(coupled, posture, base, False)  # the converged start of the warm solve
            nxt = base.with_terms({"L4-L5": {"k33": k33 * (1.01 + 0.001 * r)}}, units="published")
            t, sol = timed(coupled, posture, nxt, True)
            assert sol.converged, sol.message
            tw.append(t)
            ti.append(sol.solve_time_s)
            its.append(sol.iterations)
            t, sol = timed(paper, posture, base, False)
            tp.append(t)
        warm_case += tw
        warm_ipopt += ti
        paper_t += tp
        rows.append((f"{posture_name} {stiff_name}", statistics.median(tw), statistics.median(ti), int(np.median(its)),
                     statistics.median(tp)))

    sweep, sweep_ipopt, sweep_its = [], [], []
    stiff = Stiffness.preset("coupled")
    start = Posture.preset("flexion_22")
    coupled.solve(start.with_values(l1s1_flexion_deg=14.0), stiff)
    for deg in np.arange(14.25, 16.0001, 0.25):
        t, sol = timed(coupled, start.with_values(l1s1_flexion_deg=float(deg)), stiff, True)
        assert sol.converged, sol.message
        sweep.append(t)
        sweep_ipopt.append(sol.solve_time_s)
        sweep_its.append(sol.iterations)

    print(f"\n{'case':<22s} {'warm coupled (ms)':>18s} {'of it IPOPT':>12s} {'it':>4s} {'paper loop (ms)':>16s} {'paper/coupled':>14s}")
    for name, w, i, it, p in rows:
        print(f"{name:<22s} {1e3 * w:18.1f} {1e3 * i:12.1f} {it:4d} {1e3 * p:16.1f} {p / w:13.2f}x")
    print(f"{'flexion sweep (8 pts)':<22s} {1e3 * statistics.median(sweep):18.1f} {1e3 * statistics.median(sweep_ipopt):12.1f} "
          f"{int(np.median(sweep_its)):4d}")
    allw = warm_case + sweep
    print(f"\nwarm coupled solve, all {len(allw)}: median {1e3 * statistics.median(allw):.1f} ms, max {1e3 * max(allw):.1f} ms "
          f"(IPOPT alone: median {1e3 * statistics.median(warm_ipopt + sweep_ipopt):.1f} ms)")
    print(f"paper loop, four cases: median {1e3 * statistics.median(paper_t):.1f} ms; "
          f"ratio paper / warm coupled (medians) {statistics.median(paper_t) / statistics.median(warm_case):.2f}x")
    print(f"peak memory (max RSS of this process): {peak_mb():.0f} MB")


if __name__ == "__main__":
    main()
