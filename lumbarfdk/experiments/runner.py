"""Plan, run and assemble experiments.

Data flow::

    config (schema.Experiment) --plan()--> Plan: rows (one per sweep point) + nodes (one per solve)
    nodes --execute()--> DIR/points/<id>.json, one file per finished solve, written atomically
    rows + point files --assemble()--> DIR/<name>.csv, DIR/<name>.json, DIR/<name>.png/.pdf

**Nodes.** A node is one solve: model options, method, posture, stiffness (SI matrices) and
the node it is warm-started from (``pred``). Its id is a hash of all of that and of the
solver code (:func:`code_fingerprint`), so identical solves share one point file: the base (mean-stiffness) point
of every sweep of a case is solved once, and experiments that repeat a sweep (Fig. 5, 6, 7)
reuse each other's points when run together (``lumbarfdk reproduce``).

**Warm starts.** Along a sweep line the values are sorted and each solve starts from its
neighbour's solution: a single-parameter sweep starts cold at the base value and walks up
and down from it; a grid walks each line of its last parameter, each line's first point
starting from the previous line's first point. The warm-start state (primal and dual
solution of the coupled NLP, with the state its own solve started from) is stored in the
predecessor's point file and handed to the worker with the task, so a point gives
bit-identical results whichever process or machine solves it, and after a ``--resume``. From
the second step along a line on, the solver starts from the secant step through the last two
solutions (:mod:`lumbarfdk.fdk.predictor`; the record's ``start`` says which start was used).
A point whose predecessor failed starts cold.

Modules, one job each (every name stays importable from this module):
:mod:`~lumbarfdk.experiments.resolve` (a case's model, posture and stiffness from the config),
:mod:`~lumbarfdk.experiments.planning` (rows, nodes and their ids),
:mod:`~lumbarfdk.experiments.store` (the point files),
:mod:`~lumbarfdk.experiments.execution` (solving the nodes through an executor),
:mod:`~lumbarfdk.experiments.tables` (the CSV tables); here: running one experiment
(:func:`run`), several with shared points (:func:`run_many`), and the paper's
(:func:`reproduce`, :func:`paper_table`).
"""

from __future__ import annotations

import importlib.metadata as md
import json
import os
import platform
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import lumbarfdk
from lumbarfdk.experiments import report

# Every name of the former single module stays importable from here.
from lumbarfdk.experiments.execution import (CRASH_ENV, ExecutionStats, Progress, _failed_record,  # noqa: F401
                                             _thread_policy, execute, make_executor)
from lumbarfdk.experiments.planning import (_DIAG, _NOT_SOLVER, Node, Plan, Row, _add_node, _CaseBase,  # noqa: F401
                                            _fmt_value, _input_columns, _plan_sweep, _snap, _topological, _version,
                                            code_fingerprint, load_plan, node_id, plan)
from lumbarfdk.experiments.resolve import (_expand_all, _find_file, _validate, default_passive,  # noqa: F401
                                           resolve_model, resolve_posture, resolve_stiffness, resolve_subject)
from lumbarfdk.experiments.schema import WARM_START_METHODS, ConfigError, Experiment, validate_experiment
from lumbarfdk.experiments.store import POINTS_DIR, PointStore
from lumbarfdk.experiments.tables import (IDENTITY_COLUMNS, _cell, _cycles_csv, _output_columns,  # noqa: F401
                                          read_csv, table_rows, write_csv)
from lumbarfdk.io_utils import atomic_write

AXIS_NAMES = ("rx", "ry", "rz", "tx", "ty", "tz")


class RunError(RuntimeError):
    """A run that could not finish (finished points are kept; continue with --resume)."""


# =========================================================================== metadata
def environment() -> dict:
    out = {"python": sys.version.split()[0], "platform": platform.platform(), "machine": platform.machine(),
           "cpu_count": os.cpu_count(), "lumbarfdk": _version()}
    for dist in ("casadi", "pin", "numpy", "scipy", "pydantic", "PyYAML", "matplotlib", "mujoco", "dask",
                 "distributed", "tqdm"):
        try:
            out[dist] = md.version(dist)
        except md.PackageNotFoundError:
            out[dist] = None
    return out



def solver_info(pl: Plan, store: PointStore) -> dict:
    info: dict = {}
    for r in pl.rows:
        if store.has(r.point_id):
            sol = store.get(r.point_id).get("solution") or {}
            m = sol.get("method")
            if m and m not in info:
                info[m] = {"formulation": sol.get("formulation"), "passive_muscle_force": sol.get("passive_muscle_force")}
    for m in {c["method"] for c in pl.cases.values()}:
        info.setdefault(m, {})
        info[m]["warm_start"] = pl.experiment.warm_start and m in WARM_START_METHODS
    return info


# =========================================================================== run
@dataclass
class RunResult:
    plan: Plan
    out: Path
    csv: Path
    record: Path
    figures: list[Path]
    stats: ExecutionStats
    rows: list[dict]



def prepare_out(out: Path, resume: bool, force: bool, names: Iterable[str]):
    """Refuse to mix with earlier results unless --resume (continue) or --force (start over)."""
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {str(out)!r} is a file; give a folder")
    points = out / POINTS_DIR
    has_points = points.is_dir() and any(points.glob("*.json"))
    if has_points and not (resume or force):
        raise ConfigError(f"--out {str(out)!r} already holds results ({POINTS_DIR}/); pass --resume to continue "
                          f"that run without recomputing finished points, or --force to start over")
    if force and points.is_dir():
        for p in points.glob("*.json"):
            p.unlink()
    out.mkdir(parents=True, exist_ok=True)



def finish(pl: Plan, out: Path, store: PointStore, stats: ExecutionStats, executor_info: dict,
           figure: bool = True, timings_extra: dict | None = None) -> RunResult:
    """Assemble the CSV, the JSON record and the figure of one experiment."""
    out.mkdir(parents=True, exist_ok=True)
    rows = table_rows(pl, store)
    csv_path = write_csv(rows, out / f"{pl.name}.csv")
    figures: list[Path] = []
    fig_error = None
    t_fig = time.perf_counter()
    if figure and pl.experiment.figure.kind != "none":
        try:
            # Deferred: matplotlib (the figures) loads only when a figure is drawn.
            from lumbarfdk.figures.paper_figures import make_figure

            figures = make_figure(pl, rows, store, out)
        except Exception as exc:  # a figure problem must not lose the table
            fig_error = f"{type(exc).__name__}: {exc}"
            print(f"lumbarfdk: warning: figure of {pl.name} not drawn: {fig_error}", file=sys.stderr)
    t_fig = time.perf_counter() - t_fig
    cycles = _cycles_csv(pl, rows, store, out)
    config = pl.experiment.model_dump(mode="json", exclude_defaults=False)
    record = {
        "experiment": pl.name,
        "title": pl.experiment.title,
        "config": config,
        "config_hash": pl.experiment.config_hash(),
        "plan_hash": pl.plan_hash(),
        "code_fingerprint": code_fingerprint(),
        "cases": pl.cases,
        "outputs": {"csv": csv_path.name, "figures": [p.name for p in figures],
                    **({"cycles_csv": cycles.name} if cycles else {})},
        "figure_error": fig_error,
        "environment": environment(),
        "solver": solver_info(pl, store),
        "executor": executor_info,
        "timings": {**stats.to_dict(), "figure_s": t_fig, **(timings_extra or {})},
        "points": {"rows": len(pl.rows), "unique_solves": len(pl.nodes),
                   "failed": sorted({r["point_id"] for r in rows if r["status"] != "ok"})},
        "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    rec_path = atomic_write(out / f"{pl.name}.json", json.dumps(record, indent=1))
    return RunResult(pl, out, csv_path, rec_path, figures, stats, rows)



def run(config, out, *, executor: str = "process", jobs: int | None = None, scheduler: str | None = None,
        client=None, resume: bool = False, force: bool = False, progress: bool = True,
        figure: bool = True, store_dir: str | Path | None = None, compiled: bool = False,
        reference: bool = False) -> RunResult:
    """Run one experiment (a path, a dict, an :class:`Experiment` or a :class:`Plan`) into
    ``out``; ``compiled``, ``reference``: see :func:`plan` (a given Plan keeps its own)."""
    t0 = time.perf_counter()
    _thread_policy()
    pl = _as_plan(config, compiled, reference)
    out = Path(out)
    prepare_out(out, resume, force, [pl.name])
    store = PointStore(store_dir or out / POINTS_DIR)
    ex = make_executor(executor, jobs, scheduler, client)
    ex.limit(len(pl.nodes))
    stats = execute(pl.nodes, store, ex, progress=progress, desc=pl.name)
    return finish(pl, out, store, stats, ex.info(), figure=figure, timings_extra={"total_s": time.perf_counter() - t0})



def _as_plan(config, compiled: bool = False, reference: bool = False) -> Plan:
    if isinstance(config, Plan):
        return config
    if isinstance(config, Experiment):
        return plan(config, None, compiled, reference)
    if isinstance(config, dict):
        return plan(validate_experiment(config), None, compiled, reference)
    return load_plan(config, compiled, reference)


# =========================================================================== reproduce
PAPER_EXPERIMENTS = ("fig3", "fig4", "fig5", "fig6", "fig7", "paper_table")



def experiments_dir(path: str | Path | None = None) -> Path:
    """The folder of the paper's experiment configs (default: ``experiments/`` of the checkout)."""
    if path is not None:
        p = Path(path)
        if not p.is_dir():
            raise ConfigError(f"--experiments {str(p)!r}: not a folder")
        return p
    p = Path(lumbarfdk.__file__).resolve().parents[1] / "experiments"
    if not p.is_dir():
        raise ConfigError(f"the paper's experiment configs were not found at {p}; pass --experiments DIR "
                          f"(the experiments/ folder of the lumbarfdk source)")
    return p



def paper_plans(experiments: str | Path | None = None, only: Iterable[str] | None = None,
                compiled: bool = False, reference: bool = False) -> list[Plan]:
    d = experiments_dir(experiments)
    names = list(only) if only else list(PAPER_EXPERIMENTS)
    unknown = [n for n in names if n not in PAPER_EXPERIMENTS]
    if unknown:
        raise ConfigError(f"--only {unknown}: allowed values are {list(PAPER_EXPERIMENTS)}")
    plans = []
    for n in names:
        p = d / f"{n}.yaml"
        if not p.is_file():
            raise ConfigError(f"experiment config {str(p)!r} is missing")
        plans.append(load_plan(p, compiled, reference))
    return plans



def run_many(plans: list[Plan], out: Path, *, executor="process", jobs=None, scheduler=None, client=None,
             resume=False, force=False, progress=True, figures=True, desc="reproduce", check_out=True,
             assemble=True):
    """Solve the union of the plans' nodes once (shared ``out/points``), then assemble each
    experiment into ``out/<name>/`` (``assemble=False``: write nothing but the points; the
    results are returned as ``(plan, rows)`` pairs). Returns ``(finished, stats, info, store)``."""
    t0 = time.perf_counter()
    _thread_policy()
    out = Path(out)
    if check_out:
        prepare_out(out, resume, force, [p.name for p in plans])
    else:
        out.mkdir(parents=True, exist_ok=True)
    store = PointStore(out / POINTS_DIR)
    nodes: dict[str, Node] = {}
    for pl in plans:
        nodes.update(pl.nodes)
    ex = make_executor(executor, jobs, scheduler, client)
    ex.limit(len([n for n in nodes if not store.has(n)]) or 1)
    stats = execute(nodes, store, ex, progress=progress, desc=desc)
    info = ex.info()
    if not assemble:
        return [(pl, table_rows(pl, store)) for pl in plans], stats, info, store
    finished = [finish(pl, out / pl.name, store, stats, info, figure=figures,
                       timings_extra={"total_s": time.perf_counter() - t0}) for pl in plans]
    return finished, stats, info, store



def reproduce(out, *, experiments=None, only=None, executor="process", jobs=None, scheduler=None, client=None,
              resume=False, force=False, progress=True, compiled=False, reference=False) -> dict:
    """Run every paper experiment into ``out``: figures, tables, ``paper_table.md``, ``report.md``.
    ``compiled``, ``reference``: see :func:`plan` (the validation section follows ``reference``)."""
    t0 = time.perf_counter()
    plans = paper_plans(experiments, only, compiled, reference)  # every config validated before anything is written
    out = Path(out)
    finished, stats, info, store = run_many(plans, out, executor=executor, jobs=jobs, scheduler=scheduler,
                                            client=client, resume=resume, force=force, progress=progress)
    results = report.Results([(r.plan, r.rows, store) for r in finished])
    table = atomic_write(out / "paper_table.md", report.paper_table_markdown(results))
    env = environment()
    st = {**stats.to_dict(), "total_s": time.perf_counter() - t0}
    rep = report.write_report(out, finished, results, st, env, info, reference=reference)
    record = {"experiments": [r.plan.name for r in finished], "timings": st, "executor": info, "environment": env,
              "outputs": {"report": rep.name, "paper_table": table.name,
                          "figures": [str(f.relative_to(out)) for r in finished for f in r.figures]}}
    atomic_write(out / "reproduce.json", json.dumps(record, indent=1))
    return {"report": rep, "paper_table": table, "finished": finished, "stats": st, "executor": info}



def paper_table(out_file=None, *, work=None, experiments=None, executor="process", jobs=None, scheduler=None,
                client=None, progress=True, title=True) -> str:
    """The paper-versus-ours table (Markdown). Solves what is needed into ``work`` (reusing any
    points already there, e.g. a previous ``reproduce --out work``; default a temporary folder)."""
    plans = paper_plans(experiments)
    tmp = None
    if work is None:
        tmp = tempfile.TemporaryDirectory(prefix="lumbarfdk-paper-table-")
        work = tmp.name
    try:
        pairs, _, _, store = run_many(plans, Path(work), executor=executor, jobs=jobs, scheduler=scheduler,
                                      client=client, progress=progress, figures=False, desc="paper-table",
                                      check_out=False, assemble=False)
        text = report.paper_table_markdown(report.Results([(pl, rows, store) for pl, rows in pairs]), title=title)
    finally:
        if tmp is not None:
            tmp.cleanup()
    if out_file is not None:
        Path(out_file).parent.mkdir(parents=True, exist_ok=True)
        atomic_write(Path(out_file), text)
    return text
