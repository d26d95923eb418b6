"""Issue 19's table: the fast path (the default) side by side with the reference path.

Prints, measured in this run on this machine, one row per aim of the issue, each as
reference / fast and their ratio (the two are run alternately, in the same conditions):

* ``lumbarfdk solve --json`` in a new process, the cache warm (median of ``--repeats``);
* the one-time build of the fast path's cached functions (a new process, an empty cache
  directory); with ``--compile`` also the one-time compile of its C library (minutes);
* ``lumbarfdk reproduce --executor serial`` (``--skip-reproduce`` leaves it out: 1-2 min each);
* ``lumbarfdk validate`` over the whole catalogue, ``--mechanics paper`` and ``validated``;
* ``lumbarfdk solve --batch`` of 100 postures (25 flexions 2-50 deg x 4 hand loads 0-10 kg
  per hand) in one process;
* warm ``coupled`` solve over an 8-point flexion sweep (L1-S1 flexion 14 -> 16 deg in 0.25 deg
  steps, each point warm-started from the previous one): median / max of the whole ``solve``
  call, and IPOPT's iterations per point (in this process, after the new-process rows);
* the test suite is not timed here (``./test.sh`` prints its own time; the README gives the
  fresh-clone figure of ``.ci/run``).

    python benchmarks/bench_speed.py [--repeats 3] [--skip-reproduce] [--compile]

The reference path is ``--reference`` on the command line and ``reference=True`` in Python.
Where the time of a fast solve goes (kernels, linear algebra, the rest):
``benchmarks/bench_fast_path.py``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

AIMS = {"warm": "<= 20 / <= 50 ms", "process": "<= 1.5 s", "build": "<= 2 min, cached", "reproduce": "<= 15 s",
        "validate": "<= 20 s", "batch": "<= 10 s"}
FLEXIONS = [2.0 * i for i in range(1, 26)]  # deg
HAND_LOADS = [0.0, 2.5, 5.0, 10.0]  # kg per hand
BUILD = """
import time
import lumbarfdk
from lumbarfdk.fdk.fast_solver import compiled_lengths, serialized_lengths
model = lumbarfdk.load_model()
t0 = time.perf_counter()
{call}(model)
print(f"{{time.perf_counter() - t0:.3f}}")
"""


def lumbarfdk_cli(*args, env=None) -> float:
    """Wall seconds of one ``lumbarfdk`` command in a new process."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "lumbarfdk.cli", *args], capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    if proc.returncode not in (0, 3):  # 3: some solve did not converge (reported, not an error)
        raise RuntimeError(f"lumbarfdk {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr[-2000:]}")
    return wall


def paired(run, repeats: int) -> tuple[list, list]:
    """``run(reference: bool) -> seconds``, alternated: reference, fast, reference, fast, ..."""
    ref, fast = [], []
    for _ in range(repeats):
        ref.append(run(True))
        fast.append(run(False))
    return ref, fast


def row(name: str, ref: float, fast: float, aim: str, unit: str = "s", extra: str = "") -> None:
    scale, fmt = (1e3, "{:9.0f} ms") if unit == "ms" else (1.0, "{:9.2f} s ")
    print(f"{name:<44s} {fmt.format(ref * scale)} {fmt.format(fast * scale)} {ref / fast:7.2f}x   {aim:<18s} {extra}")


def warm_sweep(reference: bool):
    import lumbarfdk
    from lumbarfdk.fdk import solver
    from lumbarfdk.joints import Stiffness
    from lumbarfdk.posture import Posture

    model = lumbarfdk.load_model()
    s, stiff, start = solver(model, "coupled", reference=reference), Stiffness.preset("coupled"), Posture.preset("flexion_22")
    s.solve(start.with_values(l1s1_flexion_deg=14.0), stiff)
    times, its, compressions = [], [], []
    for deg in np.arange(14.25, 16.0001, 0.25):
        t0 = time.perf_counter()
        sol = s.solve(start.with_values(l1s1_flexion_deg=float(deg)), stiff, warm_start=True)
        times.append(time.perf_counter() - t0)
        assert sol.converged, sol.message
        its.append(sol.iterations)
        compressions.append(sol.compression_N["L4-L5"])
    return times, its, np.array(compressions)


def batch_file(directory: Path) -> Path:
    path = directory / "postures.csv"
    lines = ["name,l1s1_flexion,hand_load"] + [f"f{f:g}_h{h:g},{f},{h}" for h in HAND_LOADS for f in FLEXIONS]
    path.write_text("\n".join(lines) + "\n")
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3, help="new-process solves per path (median)")
    ap.add_argument("--skip-reproduce", action="store_true", help="leave out the serial reproduce (1-2 min per path)")
    ap.add_argument("--compile", action="store_true", help="also time the one-time compile of the fast path's C "
                                                            "library (minutes, into a temporary cache)")
    args = ap.parse_args()
    print(f"{'':<44s} {'reference':>12s} {'fast':>12s} {'ref/fast':>8s}   {'aim':<18s}")
    # Every new-process row runs before this process solves anything: a process that has solved
    # keeps BLAS threads spinning for a while, which slowed the children 1.5-2x when it ran first.

    # 1. a new process, cache warm (a first run of each fills the cache)
    with tempfile.TemporaryDirectory() as tmp:
        def solve_process(reference):
            return lumbarfdk_cli("solve", "--json", *(["--reference"] if reference else []))
        solve_process(False)
        ref, fast = paired(solve_process, args.repeats)
        row("`lumbarfdk solve` in a new process, cache warm", statistics.median(ref), statistics.median(fast),
            AIMS["process"], extra=f"median of {args.repeats}")

        # 2. one-time builds into an empty cache
        env = {**os.environ, "LUMBARFDK_CACHE_DIR": str(Path(tmp) / "cache")}
        out = subprocess.run([sys.executable, "-c", BUILD.format(call="serialized_lengths")], capture_output=True,
                             text=True, env=env, check=True).stdout
        print(f"{'one-time build of the cached fast-path functions':<44s} {'-':>12s} {float(out.split()[-1]):10.2f} s "
              f"{'':8s}   {AIMS['build']:<18s} (the VM's; nothing is compiled by default)")
        if args.compile:
            out = subprocess.run([sys.executable, "-c", BUILD.format(call="compiled_lengths")], capture_output=True,
                                 text=True, env=env, check=True).stdout
            print(f"{'one-time compile of the fast-path C library':<44s} {'-':>12s} {float(out.split()[-1]):10.1f} s "
                  f"{'':8s}   {AIMS['build']:<18s} (--compiled only)")

        # 3. reproduce, serial
        if not args.skip_reproduce:
            def reproduce(reference):
                out_dir = tempfile.mkdtemp(dir=tmp)
                return lumbarfdk_cli("reproduce", "--executor", "serial", "--quiet", "--out", out_dir,
                                     *(["--reference"] if reference else []))
            ref, fast = paired(reproduce, 1)
            row("`lumbarfdk reproduce`, serial", ref[0], fast[0], AIMS["reproduce"])

        # 4. validate, whole catalogue
        for mechanics in ("paper", "validated"):
            def validate(reference):
                out_dir = Path(tempfile.mkdtemp(dir=tmp)) / "v"
                return lumbarfdk_cli("validate", "--mechanics", mechanics, "--out", str(out_dir),
                                     *(["--reference"] if reference else []))
            ref, fast = paired(validate, 1)
            row(f"`lumbarfdk validate --mechanics {mechanics}`", ref[0], fast[0], AIMS["validate"])

        # 5. solve --batch of 100 postures
        csv = batch_file(Path(tmp))

        def batch(reference):
            return lumbarfdk_cli("solve", "--batch", str(csv), "--json", *(["--reference"] if reference else []))
        ref, fast = paired(batch, 1)
        row("`lumbarfdk solve --batch` of 100 postures", ref[0], fast[0], AIMS["batch"], extra="one process each")

    # 6. warm solves (this process; the reference's sweep first, then the fast path's)
    (rt, rit, rc), (ft, fit, fc) = warm_sweep(True), warm_sweep(False)
    row("warm coupled solve, 8-point sweep, median", statistics.median(rt), statistics.median(ft), AIMS["warm"], "ms",
        f"IPOPT iterations per point {int(np.median(rit))} / {int(np.median(fit))}")
    row("warm coupled solve, 8-point sweep, max", max(rt), max(ft), "", "ms",
        f"L4-L5 compression, largest difference {np.max(np.abs(rc - fc)):.1e} N")
    print("test suite: not timed here (./test.sh prints its time; README: the fresh-clone figure of .ci/run)")


if __name__ == "__main__":
    main()
