"""The plan of an experiment: every case and sweep resolved into rows (one per sweep point)
and nodes (one per solve, identified by a hash of its spec, its warm-start predecessor and the
solver code, :func:`code_fingerprint`), with the warm-start order along each sweep line."""

from __future__ import annotations

import functools
import hashlib
import importlib.util
import itertools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import lumbarfdk
from lumbarfdk.experiments.resolve import resolve_model, resolve_posture, resolve_stiffness
from lumbarfdk.experiments.schema import (LEVELS, WARM_START_METHODS, Case, ConfigError, Experiment, Sweep,
                                          load_experiment, parse_parameter, stiffness_column, value_list)

_DIAG = [(i, i) for i in range(6)]


@dataclass
class Node:
    id: str
    spec: dict  # model, method, posture, stiffness (Stiffness.to_dict, SI)
    pred: str | None



@dataclass
class Row:
    experiment: str
    case: str
    sweep: str
    index: int
    point_id: str
    parameters: dict  # swept parameter -> value (the sweep's units)
    inputs: dict  # input columns
    base: bool = False  # every swept value at the case's base value (the mean-stiffness point)



@dataclass
class Plan:
    experiment: Experiment
    base_dir: Path | None
    rows: list[Row] = field(default_factory=list)
    nodes: dict[str, Node] = field(default_factory=dict)
    sweeps: dict = field(default_factory=dict)  # (case, sweep) -> {"parameters": [...], "base": {...}, "units": ...}
    cases: dict = field(default_factory=dict)  # case -> {"method", "stiffness", "posture", "model"}
    compiled: bool = False  # coupled points evaluate what their path evaluates as compiled C
    reference: bool = False  # coupled points on the reference path instead of the fast one (lumbarfdk.fdk.solver)

    @property
    def name(self) -> str:
        return self.experiment.name

    def plan_hash(self) -> str:
        h = hashlib.sha256()
        for r in self.rows:
            h.update(f"{r.case}|{r.sweep}|{r.index}|{r.point_id}\n".encode())
        return h.hexdigest()



def _version() -> str:
    return getattr(lumbarfdk, "__version__", "0")


_NOT_SOLVER = ("experiments/", "figures/", "cli.py", "export", "sensitivity", "passive_effect.py", "io_utils.py",
               "data/paper_results.yaml")



@functools.lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """Hash of everything a solve depends on: lumbarfdk's model and solver sources, its data
    files, the native bridge and the URDF (not the experiment, figure or CLI code). It is part
    of every point id, so a changed solver never reuses points of the old one (``--resume``
    after a code change recomputes)."""
    root = Path(lumbarfdk.__file__).resolve().parent
    files = [p for p in sorted(root.rglob("*")) if p.is_file() and p.suffix in (".py", ".json", ".yaml", ".yml", ".csv", ".urdf")
             and "__pycache__" not in p.parts and not p.relative_to(root).as_posix().startswith(_NOT_SOLVER)]
    files += sorted((root.parent / "urdf").glob("*.urdf")) if (root.parent / "urdf").is_dir() else []
    try:
        spec = importlib.util.find_spec("lumbarfdk._native._bridge")
        if spec is not None and spec.origin and os.path.isfile(spec.origin):
            files.append(Path(spec.origin))
    except (ImportError, ValueError):
        pass
    h = hashlib.sha256(_version().encode())
    for p in files:
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]



def node_id(spec: dict, pred: str | None) -> str:
    blob = json.dumps({"lumbarfdk": _version(), "code": code_fingerprint(), "spec": spec, "pred": pred},
                      sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()[:24]



def _fmt_value(v: float) -> str:
    return f"{v:.6g}"



class _CaseBase:
    """The base of one case and how to apply sweep values to it."""

    def __init__(self, plan: Plan, case: Case, ci: int | None):
        exp, bd = plan.experiment, plan.base_dir
        where = f"cases[{ci}]" if ci is not None else ""
        pre = (where + ".") if where else ""
        self.field = where or "experiment"
        self.label = case.label
        self.method = case.method or exp.method
        self.formulation = {"rule": case.rule or exp.rule, "t12l1": case.t12l1 or exp.t12l1, "axes": None}
        self.model = resolve_model(case.model if case.model is not None else exp.model, bd, pre + "model")
        self.posture = resolve_posture(case.posture if case.posture is not None else exp.posture, bd, pre + "posture")
        self.stiffness = resolve_stiffness(case.stiffness if case.stiffness is not None else exp.stiffness, bd,
                                           pre + "stiffness")
        # Scenarios (lumbarfdk.scenarios): a fusion is part of the formulation, a per-level joint of the stiffness.
        fuse = case.fuse if case.fuse is not None else exp.fuse
        if fuse:
            if self.method != "coupled":
                raise ConfigError(f"{pre}fuse = {list(fuse)}: a fusion is solved by method coupled only, "
                                  f"not {self.method!r}")
            if self.formulation["rule"] == "rhythm":
                raise ConfigError(f"{pre}fuse = {list(fuse)}: rule rhythm prescribes every level's share; use "
                                  f"ratio-t, min-effort or hybrid")
            self.formulation["fuse"] = list(fuse)
        level_stiffness = case.level_stiffness if case.level_stiffness is not None else exp.level_stiffness
        if level_stiffness:
            from lumbarfdk.scenarios.spec import apply_level_stiffness

            try:
                self.stiffness = apply_level_stiffness(self.stiffness, level_stiffness, bd)
            except ValueError as exc:
                raise ConfigError(f"{pre}level_stiffness: {exc}") from None
        self.warm = exp.warm_start and self.method in WARM_START_METHODS
        self.compiled = plan.compiled and self.method == "coupled"
        self.reference = plan.reference and self.method == "coupled"
        self.sweeps = case.sweeps if case.sweeps is not None else exp.sweeps
        self.sweeps_field = (pre + "sweeps") if case.sweeps is not None else (
            f"sweeps (case {case.label!r})" if ci is not None else "sweeps")

    def base_value(self, param: str, units: str):
        p = parse_parameter(param)
        if p[0] == "posture":
            return float(getattr(self.posture, p[1]))
        _, lv, i, j = p
        term = f"k{i + 1}{j + 1}"
        vals = [self.stiffness.term(level, term, units=units) for level in (LEVELS if lv == "all" else (lv,))]
        return vals[0] if all(v == vals[0] for v in vals) else None

    def spec(self, values: dict, units: str, field: str) -> dict:
        """The node spec with ``values`` (parameter -> value) applied; unchanged terms are skipped."""
        posture_changes, terms, label = {}, {}, []
        for param, v in values.items():
            p = parse_parameter(param)
            if p[0] == "posture":
                if v != getattr(self.posture, p[1]):
                    posture_changes[p[1]] = v
                    label.append(f"{p[1]}={_fmt_value(v)}")
                continue
            _, lv, i, j = p
            term = f"k{i + 1}{j + 1}"
            for level in (LEVELS if lv == "all" else (lv,)):
                if v != self.stiffness.term(level, term, units=units):
                    terms.setdefault(level, {})[term] = v
            if lv == "all" or terms.get(lv):
                label.append(f"{lv} {term}={_fmt_value(v)}")
        try:
            posture = self.posture
            if posture_changes:
                posture = posture.with_values(name=f"{posture.name}[{', '.join(label)}]", **posture_changes)
            stiffness = self.stiffness
            if terms:
                stiffness = stiffness.with_terms(terms, units=units, name=f"{stiffness.name}[{', '.join(label)}]")
        except ValueError as exc:
            raise ConfigError(f"{field} = {values}: {exc}") from None
        spec = {
            "model": self.model,
            "method": self.method,
            "formulation": dict(self.formulation),
            "posture": posture.to_dict(),
            "stiffness": stiffness.to_dict(),
        }
        if self.compiled:  # in the spec, so in the point's id
            spec["compiled"] = True
        if self.reference:  # the fast path (the default) keeps the ids points had before it was the default
            spec["reference"] = True
        return spec



def _snap(values: list[float], base: float | None) -> list[float]:
    """Sorted unique values; a value within 1e-9 (relative) of the base becomes the base."""
    out = []
    for v in values:
        if base is not None and abs(v - base) <= 1e-9 * max(abs(base), 1.0):
            v = base
        out.append(float(v))
    return sorted(set(out))



def _input_columns(spec: dict, extra_terms: Iterable[tuple[str, int, int, str]]) -> dict:
    cols = {"method": spec["method"], "stiffness": spec["stiffness"]["name"],
            "passive_muscle_force": spec["model"]["passive"], "scaled": spec["model"]["scaled"],
            "symmetric_muscles": spec["model"]["symmetric_muscles"],
            "subject_mass_kg": spec["model"]["subject"]["mass_kg"],
            "subject_height_m": spec["model"]["subject"]["height_m"],
            "subject_sex": spec["model"]["subject"]["sex"], "posture": spec["posture"]["name"]}
    for k, v in spec["posture"].items():
        if k != "name":
            cols[k] = v
    levels = spec["stiffness"]["levels"]
    terms = [(lv, i, j, "published") for lv in LEVELS for i, j in _DIAG] + list(extra_terms)
    for lv, i, j, units in terms:
        si = levels[lv][i][j]
        factor = 1e3 if (i >= 3 and j >= 3 and units == "published") else 1.0
        cols[stiffness_column(lv, i, j, units)] = si / factor
    return cols



def plan(experiment: Experiment, base_dir: Path | None = None, compiled: bool = False,
         reference: bool = False) -> Plan:
    """Resolve every case and sweep into rows and nodes; every bad input raises ConfigError here,
    before anything is written. ``compiled``: the ``coupled`` points evaluate their path's
    derivatives as compiled C (the fast path's length functions, or with ``reference`` the
    reference's equilibrium Jacobian, :mod:`lumbarfdk.fdk.compiled`; the same solutions, other
    point ids); ``reference``: the ``coupled`` points on the reference path (other point ids)."""
    pl = Plan(experiment, base_dir, compiled=bool(compiled), reference=bool(reference))
    cases = experiment.cases or [Case(label="base")]
    for ci, case in enumerate(cases):
        cb = _CaseBase(pl, case, ci if experiment.cases else None)
        pl.cases[cb.label] = {"method": cb.method, "stiffness": cb.stiffness.name, "posture": cb.posture.name,
                              "model": cb.model}
        if not cb.sweeps:
            spec = cb.spec({}, "published", cb.field)
            nid = _add_node(pl, spec, None)
            pl.rows.append(Row(experiment.name, cb.label, "", 0, nid, {}, _input_columns(spec, []), True))
            pl.sweeps[(cb.label, "")] = {"parameters": [], "base": {}, "units": "published", "combine": "grid"}
            continue
        for si, sweep in enumerate(cb.sweeps):
            field = (f"sweeps[{si}] (case {cb.label!r})" if cb.sweeps_field.startswith("sweeps (")
                     else f"{cb.sweeps_field}[{si}]")
            _plan_sweep(pl, cb, sweep, field)
    return pl



def _add_node(pl: Plan, spec: dict, pred: str | None) -> str:
    nid = node_id(spec, pred)
    if nid not in pl.nodes:
        pl.nodes[nid] = Node(nid, spec, pred)
    return nid



def _plan_sweep(pl: Plan, cb: _CaseBase, sweep: Sweep, field: str):
    params = list(sweep.parameters)
    units = sweep.units
    base = {p: cb.base_value(p, units) for p in params}
    extra = []
    for p in params:
        q = parse_parameter(p)
        if q[0] == "stiffness" and (q[2] != q[3] or units != "published"):
            for lv in (LEVELS if q[1] == "all" else (q[1],)):
                extra.append((lv, q[2], q[3], units))
    pl.sweeps[(cb.label, sweep.name)] = {"parameters": params, "base": base, "units": units,
                                         "combine": sweep.combine}
    combos: list[dict] = []
    preds: list[int | None] = []
    if sweep.combine == "zip":
        lists = [value_list(sweep.parameters[p]) for p in params]
        combos = [dict(zip(params, vals)) for vals in zip(*lists)]
        preds = [None] + list(range(len(combos) - 1))
    elif len(params) == 1:
        p = params[0]
        b = base[p] if sweep.with_base else None
        vals = value_list(sweep.parameters[p]) + ([b] if b is not None else [])
        vals = _snap(vals, base[p])
        combos = [{p: v} for v in vals]
        if b is not None:
            r = vals.index(b)
            preds = [k + 1 if k < r else (k - 1 if k > r else None) for k in range(len(vals))]
        else:
            preds = [None] + list(range(len(vals) - 1))
    else:
        axes = []
        for p in params:
            vals = value_list(sweep.parameters[p])
            if sweep.with_base and base[p] is not None:
                vals = vals + [base[p]]
            axes.append(_snap(vals, base[p]))
        n_inner = len(axes[-1])
        for k, vals in enumerate(itertools.product(*axes)):
            combos.append(dict(zip(params, vals)))
            if k % n_inner == 0:
                preds.append(k - n_inner if k >= n_inner else None)  # line head <- previous line head
            else:
                preds.append(k - 1)
    specs = [cb.spec(values, units, f"{field}.parameters") for values in combos]
    # One formulation for the whole sweep: a point at exactly zero bend or twist keeps the rule
    # axes of its neighbours (otherwise it would switch to holding that axis at neutral).
    swept = {"rz"} | {ax for s in specs for ax, f in (("rx", "lateral_bend_deg"), ("ry", "axial_twist_deg"))
                      if s["posture"][f] != 0.0}
    if swept != {"rz"} and cb.formulation["rule"] == "ratio-t":
        for s in specs:
            s["formulation"]["axes"] = [ax for ax in ("rz", "rx", "ry") if ax in swept]
    ids: list[str | None] = [None] * len(combos)
    for k in _topological(preds):  # predecessors first (the down-branch points to later indices)
        pred = ids[preds[k]] if (cb.warm and preds[k] is not None) else None
        ids[k] = _add_node(pl, specs[k], pred)
    for k, values in enumerate(combos):
        is_base = all(base[p] is not None and values[p] == base[p] for p in params)
        pl.rows.append(Row(pl.name, cb.label, sweep.name, k, ids[k], dict(values), _input_columns(specs[k], extra), is_base))



def _topological(preds: list[int | None]) -> list[int]:
    out, seen = [], set()

    def visit(k):
        if k in seen:
            return
        if preds[k] is not None:
            visit(preds[k])
        seen.add(k)
        out.append(k)

    for k in range(len(preds)):
        visit(k)
    return out



def load_plan(path: str | Path, compiled: bool = False, reference: bool = False) -> Plan:
    exp, base_dir = load_experiment(path)
    return plan(exp, base_dir, compiled, reference)
