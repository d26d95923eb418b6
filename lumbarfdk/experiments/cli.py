"""``lumbarfdk run``, ``lumbarfdk reproduce`` and ``lumbarfdk paper-table``.

``lumbarfdk/cli.py`` registers them with :func:`add_commands`; ``python -m
lumbarfdk.experiments.cli`` runs them stand-alone. Bad input (config, options) exits with
status 2 and one line ``lumbarfdk: error: ...`` before anything is written; an interrupted
run keeps every finished point and says how to continue (``--resume``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path


def _executor_options(p):
    g = p.add_argument_group("where to solve")
    g.add_argument("--executor", default="process", choices=["process", "serial", "dask"],
                   help="process: local process pool (default); serial: this process; dask: a dask.distributed cluster")
    g.add_argument("--jobs", type=int, default=None,
                   help="local worker processes (default: one per CPU; 1 = solve in this process)")
    g.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="dask scheduler address, e.g. tcp://10.0.0.5:8786 (with --executor dask; "
                        "default: a new LocalCluster of --jobs workers)")
    g.add_argument("--quiet", action="store_true", help="no progress bar")


def _compiled_option(p):
    p.add_argument("--compiled", action="store_true",
                   help="the coupled-method points evaluate their path's derivatives as compiled C (the same "
                        "solutions; see `lumbarfdk solve --help`): compiled once per model into the user's cache "
                        "directory; other methods' points are unchanged")
    p.add_argument("--reference", action="store_true",
                   help="the coupled-method points (and reproduce's validation section) on the reference path: the "
                        "flat SX NLP with L-BFGS instead of the fast path's structured kernels and exact Hessian "
                        "(the same solutions within the solver's tolerance; other point ids)")


def _resume_options(p):
    p.add_argument("--resume", action="store_true",
                   help="continue an interrupted run in --out: finished points are kept, not recomputed")
    p.add_argument("--force", action="store_true", help="discard the points already in --out and start over")


def add_commands(subparsers) -> None:
    """Register ``run``, ``reproduce`` and ``paper-table`` on an argparse sub-parsers object."""
    p = subparsers.add_parser("run", help="run one experiment config: CSV table, JSON record, figure (PNG, PDF)",
                              description="Run one experiment YAML (schema: lumbarfdk/experiments/schema.py). "
                                          "Writes DIR/points/*.json (one per solve, as they finish), DIR/<name>.csv, "
                                          "DIR/<name>.json and DIR/<name>.png/.pdf.")
    p.add_argument("experiment", help="experiment YAML, e.g. experiments/fig4.yaml")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    _resume_options(p)
    p.add_argument("--no-figure", action="store_true", help="do not draw the figure")
    p.add_argument("--dry-run", action="store_true", help="validate and print the plan; solve nothing, write nothing")
    _compiled_option(p)
    _executor_options(p)
    p.set_defaults(func=cmd_run)

    p = subparsers.add_parser("reproduce", help="run every paper experiment (Fig. 3-7) and write a Markdown report",
                              description="Run experiments/fig3..fig7.yaml and paper_table.yaml (shared solves are "
                                          "computed once) and write DIR/report.md, DIR/paper_table.md, one folder "
                                          "per experiment and DIR/points/.")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    _resume_options(p)
    p.add_argument("--experiments", default=None, metavar="DIR", help="folder of the paper's experiment configs "
                                                                       "(default: experiments/ of the source tree)")
    p.add_argument("--only", default=None, metavar="NAMES", help="comma-separated subset, e.g. fig3,fig4")
    _compiled_option(p)
    _executor_options(p)
    p.set_defaults(func=cmd_reproduce)

    p = subparsers.add_parser("paper-table", help="print (or write) the paper-versus-ours table",
                              description="Every number of the paper's Results that the solvers produce, the paper's "
                                          "value, ours from both solvers, the difference and notes. Solves what is "
                                          "needed, reusing the points of --work (e.g. a reproduce --out folder).")
    p.add_argument("--out", default=None, metavar="FILE.md", help="write the table here (default: print it)")
    p.add_argument("--work", default=None, metavar="DIR",
                   help="folder for the solves (reused if it holds points; default: a temporary folder)")
    p.add_argument("--experiments", default=None, metavar="DIR", help="folder of the paper's experiment configs")
    p.add_argument("--table-only", action="store_true", help="just the table, without the heading and notes above it")
    _executor_options(p)
    p.set_defaults(func=cmd_paper_table)


def _check_jobs(args):
    from lumbarfdk.experiments.executors import single_thread_environment

    single_thread_environment()  # one BLAS thread per solve: identical results on every executor
    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f"--jobs {args.jobs}: must be >= 1")
    if args.scheduler and args.executor != "dask":
        raise ValueError("--scheduler needs --executor dask")


def _interrupted(out: Path):
    from lumbarfdk.experiments.runner import POINTS_DIR

    n = len(list((out / POINTS_DIR).glob("*.json"))) if (out / POINTS_DIR).is_dir() else 0
    print(f"lumbarfdk: interrupted; {n} finished point(s) are saved in {out / POINTS_DIR}; "
          f"continue with the same command and --resume", file=sys.stderr)


def cmd_run(args):
    from lumbarfdk.experiments import runner

    _check_jobs(args)
    t0 = time.perf_counter()
    pl = runner.load_plan(args.experiment, compiled=args.compiled, reference=args.reference)  # every error raised here, before anything is written
    if args.dry_run:
        cases = ", ".join(f"{c} ({i['method']}, {i['posture']}, {i['stiffness']})" for c, i in pl.cases.items())
        print(f"{pl.name}: {len(pl.rows)} table rows, {len(pl.nodes)} unique solves; cases: {cases}")
        for (case, sweep), s in pl.sweeps.items():
            n = sum(1 for r in pl.rows if r.case == case and r.sweep == sweep)
            print(f"  {case} / {sweep or 'base'}: {n} points, parameters {s['parameters'] or '-'}")
        return
    out = Path(args.out)
    try:
        res = runner.run(pl, out, executor=args.executor, jobs=args.jobs, scheduler=args.scheduler,
                         resume=args.resume, force=args.force, progress=not args.quiet, figure=not args.no_figure)
    except KeyboardInterrupt:
        _interrupted(out)
        raise
    st = res.stats
    files = ", ".join(str(p) for p in [res.csv, res.record, *res.figures])
    print(f"{pl.name}: {len(res.rows)} rows, {st.total} solves ({st.computed} computed, {st.reused} reused, "
          f"{st.failed} failed) in {time.perf_counter() - t0:.1f} s; wrote {files}")
    failed = {r["point_id"]: r for r in res.rows if r["status"] != "ok"}
    for r in list(failed.values())[:10]:
        print(f"  failed: {r['case']} / {r['sweep'] or 'base'} #{r['index']}: {r.get('reason') or r.get('message')}",
              file=sys.stderr)


def cmd_reproduce(args):
    from lumbarfdk.experiments import runner

    _check_jobs(args)
    only = [s.strip() for s in args.only.split(",") if s.strip()] if args.only else None
    out = Path(args.out)
    try:
        res = runner.reproduce(out, experiments=args.experiments, only=only, executor=args.executor, jobs=args.jobs,
                               scheduler=args.scheduler, resume=args.resume, force=args.force,
                               progress=not args.quiet, compiled=args.compiled, reference=args.reference)
    except KeyboardInterrupt:
        _interrupted(out)
        raise
    st = res["stats"]
    print(f"reproduce: {st['points_total']} solves ({st['points_computed']} computed, {st['points_reused']} reused, "
          f"{st['points_failed']} failed) in {st['total_s']:.1f} s; wrote {res['report']} and {res['paper_table']}")


def cmd_paper_table(args):
    from lumbarfdk.experiments import runner

    _check_jobs(args)
    text = runner.paper_table(args.out, work=args.work, experiments=args.experiments, executor=args.executor,
                              jobs=args.jobs, scheduler=args.scheduler, progress=not args.quiet,
                              title=not args.table_only)
    if args.out:
        print(f"wrote {args.out}")
    else:
        print(text)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="lumbarfdk", description="lumbarfdk experiments")
    add_commands(parser.add_subparsers(dest="command", required=True))
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except (ValueError, FileNotFoundError) as exc:
        print(f"lumbarfdk: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
