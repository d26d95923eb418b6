"""Wall time of ``lumbarfdk reproduce`` serial and in parallel, and time per point.

    python benchmarks/bench_reproduce.py                 # serial (--jobs 1) and parallel (--jobs N = CPUs)
    python benchmarks/bench_reproduce.py --only fig4     # a subset (comma-separated)
    python benchmarks/bench_reproduce.py --jobs 4 --dask # also a dask LocalCluster of 4 workers

Each run is a fresh ``reproduce`` (``python -m lumbarfdk.experiments.cli``, the same code as
``lumbarfdk reproduce``) into a temporary folder, so the model load and the solver build of
every worker process are included. The tables of all runs are compared point for point.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def run(label: str, out: Path, extra: list[str], only: str | None) -> dict:
    cmd = [sys.executable, "-m", "lumbarfdk.experiments.cli", "reproduce", "--out", str(out), "--quiet", *extra]
    if only:
        cmd += ["--only", only]
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"{label} failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    rec = json.loads((out / "reproduce.json").read_text())
    t = rec["timings"]
    solve = t["per_point_solve_s"]
    return {"label": label, "wall_s": wall, "points": t["points_computed"], "failed": t["points_failed"],
            "solve_mean_s": solve.get("mean", float("nan")), "solve_sum_s": solve.get("sum", float("nan")),
            "workers": rec["executor"].get("workers"), "tables": _tables(out), **_iterations(out)}


def _iterations(out: Path) -> dict:
    """IPOPT iterations of the points solved by an NLP method (machine-independent, unlike
    times), grouped by how each began (``start`` of the point records: cold, previous
    solution, secant step; the ``paper`` loop's points have none and are left out)."""
    by_start: dict = {}
    for p in (out / "points").glob("*.json"):
        point = json.loads(p.read_text())
        start = point.get("start", "previous solution" if point.get("warm_started") else "cold")
        if point.get("solution") and start is not None and point["spec"]["method"] != "paper":
            by_start.setdefault(str(start), []).append(int(point["solution"]["iterations"]))
    return {"iterations": by_start}


def _tables(out: Path) -> dict:
    return {p.relative_to(out).as_posix(): p.read_text() for p in sorted(out.glob("*/*.csv"))}


def _max_diff(a: dict, b: dict) -> float:
    """Largest absolute difference between numeric cells of two sets of tables (inf if the
    tables do not line up)."""
    import csv
    import io

    if a.keys() != b.keys():
        return float("inf")
    worst = 0.0
    for name in a:
        ra, rb = list(csv.reader(io.StringIO(a[name]))), list(csv.reader(io.StringIO(b[name])))
        if len(ra) != len(rb) or ra[0] != rb[0]:
            return float("inf")
        for x, y in zip(ra[1:], rb[1:]):
            for u, v in zip(x, y):
                if u == v:
                    continue
                try:
                    worst = max(worst, abs(float(u) - float(v)))
                except ValueError:
                    return float("inf")
    return worst


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="parallel worker processes")
    ap.add_argument("--only", default=None, help="comma-separated subset of fig3,fig4,fig5,fig6,fig7,paper_table")
    ap.add_argument("--dask", action="store_true", help="also run on a dask LocalCluster of --jobs workers")
    ap.add_argument("--keep", default=None, metavar="DIR", help="keep the reproduce outputs in DIR/run0, DIR/run1, ...")
    args = ap.parse_args(argv)
    print(f"lumbarfdk reproduce benchmark on {os.cpu_count()} CPUs"
          + (f" (only {args.only})" if args.only else " (all paper experiments)"), flush=True)
    results = []
    with tempfile.TemporaryDirectory(prefix="lumbarfdk-bench-") as tmp:
        if args.keep:
            tmp = args.keep
            Path(tmp).mkdir(parents=True, exist_ok=True)
            for old in Path(tmp).glob("run*"):
                if (old / "points").is_dir():
                    import shutil

                    shutil.rmtree(old)
        runs = [("serial (--jobs 1)", ["--jobs", "1"]),
                (f"process pool (--jobs {args.jobs})", ["--jobs", str(args.jobs)])]
        if args.dask:
            runs.append((f"dask LocalCluster ({args.jobs} workers)", ["--executor", "dask", "--jobs", str(args.jobs)]))
        for k, (label, extra) in enumerate(runs):
            print(f"  running {label} ...", flush=True)
            results.append(run(label, Path(tmp) / f"run{k}", extra, args.only))
    base = results[0]
    print()
    print(f"{'executor':<34s} {'workers':>7s} {'points':>7s} {'wall (s)':>9s} {'wall/point (s)':>15s} "
          f"{'solve/point (s)':>16s} {'speed-up':>9s}")
    for r in results:
        print(f"{r['label']:<34s} {r['workers'] or '-':>7} {r['points']:>7d} {r['wall_s']:9.1f} "
              f"{r['wall_s'] / max(r['points'], 1):15.3f} {r['solve_mean_s']:16.3f} {base['wall_s'] / r['wall_s']:8.2f}x")
    print("\nIPOPT iterations of the NLP-method points (serial run), by start:")
    for start, its in sorted(base["iterations"].items()):
        print(f"  {start:<18s} {len(its):4d} points, {sum(its):5d} iterations, median {sorted(its)[len(its) // 2]}")
    same = all(r["tables"] == base["tables"] for r in results[1:])
    worst = max((_max_diff(base["tables"], r["tables"]) for r in results[1:]), default=0.0)
    print(f"\ntables identical point for point across executors: "
          f"{'yes (byte for byte)' if same else f'largest difference {worst:.3g}'}")
    same = same or worst <= 1e-9
    if any(r["failed"] for r in results):
        print(f"failed points: {[r['failed'] for r in results]}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
