"""The paper-versus-ours table and the Markdown report of ``lumbarfdk reproduce``.

Every row of ``comparisons`` in ``lumbarfdk/data/paper_results.yaml`` says what the paper
states and how to compute ours from the experiments' results: which posture and base
stiffness (and swept parameter), which results-table column, and which statistic (``base``:
the value at the mean stiffness; ``range``: values at the low and high ends of the sweep;
``change``: high minus low; ``spread``: max minus min; ``pattern``: where flexion by level
is largest and smallest; ``cycles`` / ``first_cycle_actuator``: the paper loop's
convergence). The rows are looked up by content in whatever experiments were run, once per
solver (``coupled``: one NLP; ``paper``: the nested loop of the paper's Fig. 2).
"""

from __future__ import annotations

import math
import shutil
import time
from pathlib import Path

from lumbarfdk.experiments.paper_results import load_paper_results
from lumbarfdk.experiments.schema import LEVELS, parameter_column
from lumbarfdk.io_utils import atomic_write

# Table columns: (method, title). A solver added here needs its cases in experiments/paper_table.yaml.
SOLVERS = (("coupled", "ours: one NLP (`coupled` solver)"), ("paper", "ours: nested loop (`paper` solver)"))


def _num(v):
    if isinstance(v, bool):
        return math.nan
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def _is_true(v) -> bool:
    return v is True or v == "true" or v == "True"


# =========================================================================== lookup
class Results:
    """The solved experiments: ``[(plan, rows, store), ...]``."""

    def __init__(self, items):
        self.items = list(items)

    def select(self, method: str, posture: str, stiffness: str, sweep: str | None):
        """``(rows, plan, store)`` of the first case matching, or ``(None, None, None)``."""
        for pl, rows, store in self.items:
            for case, info in pl.cases.items():
                if info["method"] != method or info["posture"] != posture or info["stiffness"] != stiffness:
                    continue
                sel = [r for r in rows if r["case"] == case]
                if sweep is None:
                    base = [r for r in sel if _is_true(r.get("base_point"))]
                    if base:
                        return base[:1], pl, store
                else:
                    sw = [r for r in sel if r.get("swept") == sweep]
                    if sw:
                        key = (case, sw[0]["sweep"])
                        xcol = parameter_column(sweep, pl.sweeps[key]["units"])
                        return sorted(sw, key=lambda r: _num(r.get(xcol))), pl, store
        return None, None, None


def _ours(comp: dict, results: Results, method: str):
    """``(value, failed_reason)``; value is a float, a [low, high] list, a string or None."""
    sel = comp["select"]
    rows, pl, store = results.select(method, sel["posture"], sel["stiffness"], sel.get("sweep"))
    if not rows:
        return None, None
    bad = [r for r in rows if r.get("status") != "ok"]
    stat, col = comp["stat"], comp["column"]
    if bad and stat in ("base", "pattern", "cycles", "first_cycle_actuator"):
        reason = str(bad[0].get("reason") or bad[0].get("message"))
        reason = reason.split(";")[0]  # the first clause; the full reason is in the CSV and report
        return None, f"point failed ({reason})"
    ok = [r for r in rows if r.get("status") == "ok"]
    if not ok:
        return None, "all points failed"
    note = f"{len(bad)} of {len(rows)} sweep points failed" if bad else None
    if stat == "base":
        return _num(ok[0].get(col)), note
    if stat == "cycles":
        v = _num(ok[0].get(col))
        if not math.isfinite(v):
            rec = store.get(ok[0]["point_id"])
            v = float(len((rec.get("solution") or {}).get("cycles", [])))
        return v, note
    if stat == "first_cycle_actuator":
        level, axis = col.rsplit("_", 1)
        cycles = (store.get(ok[0]["point_id"]).get("solution") or {}).get("cycles", [])
        return (float(cycles[0]["actuator_N"][level][axis]) if cycles else None), note
    if stat == "pattern":
        r = ok[0]
        vals = {lv: _num(r.get(f"{lv}_{col}")) for lv in LEVELS}
        hi = max(vals, key=vals.get)
        lo = min(vals, key=vals.get)
        return f"largest at {hi}, smallest at {lo}", note
    vals = [_num(r.get(col)) for r in ok]
    if stat == "range":
        return [vals[0], vals[-1]], note
    if stat == "change":
        return vals[-1] - vals[0], note
    if stat == "spread":
        return max(vals) - min(vals), note
    raise ValueError(f"paper_results.yaml: unknown stat {stat!r}")


# =========================================================================== formatting
def _decimals(x) -> int:
    s = repr(float(x))
    if "e" in s:
        return 3
    return max(0, len(s.split(".")[1].rstrip("0"))) if "." in s else 0


def _fmt(v, d: int) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "n/a"
    if isinstance(v, str):
        return v
    if isinstance(v, list):
        return " to ".join(_fmt(x, d) for x in v)
    return f"{v:.{d}f}"


def _diff(paper, ours, comp, d: int) -> str:
    if ours is None:
        return ""
    if isinstance(paper, str) or isinstance(ours, str):
        return "same" if str(paper).strip() == str(ours).strip() else "differs"
    if comp.get("bound") == "upper":
        return f"{'within' if abs(ours) < paper else 'exceeds'} < {paper:g}"
    if isinstance(paper, list):
        return ", ".join(f"{o - p:+.{d}f}" for p, o in zip(paper, ours))
    if not (isinstance(ours, float) and math.isfinite(ours)):
        return ""
    rel = f" ({100 * (ours - paper) / abs(paper):+.0f}%)" if paper else ""
    return f"{ours - paper:+.{d}f}{rel}"


def comparison_rows(results: Results) -> list[dict]:
    """One dict per comparison: ``quantity``, ``paper``, and per solver ``ours_<method>``,
    ``diff_<method>`` (formatted), ``value_<method>`` (raw), plus ``notes``."""
    data = load_paper_results()
    out = []
    for comp in data["comparisons"]:
        paper = comp["paper"]
        nums = [x for x in (paper if isinstance(paper, list) else [paper]) if not isinstance(x, str)]
        pd = max((_decimals(x) for x in nums), default=0)  # the paper's decimals
        d = 0 if comp["stat"] == "cycles" else pd + 1  # ours: one more
        row = {"id": comp["id"], "quantity": comp["quantity"], "section": comp.get("section", ""),
               "paper": comp.get("paper_text") or _fmt(paper, pd), "paper_value": paper,
               "notes": comp.get("notes", "") or ""}
        auto = []
        for method, _ in SOLVERS:
            if method not in comp.get("methods", [m for m, _ in SOLVERS]):
                row[f"ours_{method}"], row[f"diff_{method}"], row[f"value_{method}"] = "--", "", None
                continue
            ours, note = _ours(comp, results, method)
            row[f"value_{method}"] = ours
            row[f"ours_{method}"] = _fmt(ours, d) if ours is not None else ("failed" if note else "not run")
            row[f"diff_{method}"] = _diff(paper, ours, comp, d)
            if note:
                auto.append(f"{method} solver: {note}")
        if auto:
            row["notes"] = "; ".join(([row["notes"]] if row["notes"] else []) + auto)
        out.append(row)
    return out


def _md_escape(s) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def markdown_table(rows: list[dict]) -> str:
    head = ["quantity [paper section]", "paper"]
    for _, title in SOLVERS:
        head += [title, "difference"]
    head.append("notes")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        q = f"{r['quantity']} [{r['section']}]" if r["section"] else r["quantity"]
        cells = [q, r["paper"]]
        for method, _ in SOLVERS:
            cells += [r[f"ours_{method}"], r[f"diff_{method}"]]
        cells.append(r["notes"])
        lines.append("| " + " | ".join(_md_escape(c) for c in cells) + " |")
    return "\n".join(lines)


def paper_table_markdown(results: Results, title: bool = True) -> str:
    """The paper-versus-ours table as Markdown (with a short header when ``title``)."""
    parts = []
    if title:
        data = load_paper_results()
        parts.append("## Paper versus ours\n")
        parts.append(f"Paper: {data['citation']}\n")
        parts.append(_context(results))
    parts.append(markdown_table(comparison_rows(results)))
    return "\n".join(parts) + "\n"


def _context(results: Results) -> str:
    passive, methods = set(), set()
    for pl, rows, _ in results.items:
        for c in pl.cases.values():
            passive.add(c["model"]["passive"])
            methods.add(c["method"])
    lines = [f"Model: passive muscle force `{', '.join(sorted(passive))}`; values at the mean stiffness unless a "
             f"range is stated; ranges run from the low to the high end of the swept L4-L5 parameter (paper Table 3). "
             f"Difference = ours - paper."]
    return "\n\n".join(lines) + "\n"


# =========================================================================== report
def _mean(st) -> str:
    if not st or not st.get("n"):
        return "n/a"
    return f"{st['mean']:.2f} s mean ({st['min']:.2f}-{st['max']:.2f} s, {st['n']} points)"


# The validation tasks `reproduce` runs: the catalogue's standing tasks that share one NLP (the
# flexion formulation of the paper's rule) plus standing upright, to keep reproduce fast (one
# model of Wilke's subject and two NLP builds). `lumbarfdk validate` runs the whole catalogue.
REPRODUCE_VALIDATION_TASKS = ("standing_relaxed", "lumbar_flexion_10", "lumbar_flexion_20", "lumbar_flexion_30",
                              "lumbar_flexion_36", "standing_bent_forward", "full_flexion")


def validation_section(out: Path, tasks=REPRODUCE_VALIDATION_TASKS, reference: bool = False) -> list[str]:
    """Run the in vivo validation on ``tasks`` (rule ratio-t, coupled stiffness and method, IAP
    moment model), write it to ``out/validation/`` and return the report section's lines."""
    # Deferred: the validation loads a model and its solvers (casadi, pinocchio); a report
    # without this section (paper_table, the tests of the tables) never needs them.
    from lumbarfdk.validation.run import run_validation, write_outputs

    vdir = Path(out) / "validation"
    lines = ["## In vivo validation (subset)", ""]
    try:
        res = run_validation(tasks=list(tasks), reference=reference)
        if vdir.exists():
            shutil.rmtree(vdir)
        write_outputs(res, vdir)
    except Exception as exc:  # the paper's figures stay valid; say what failed
        return lines + [f"**Validation not run**: {type(exc).__name__}: {_md_escape(exc)}", ""]
    lines += [f"L4-L5 intradiscal pressure of {len(tasks)} of the catalogue's tasks (Wilke et al. 1999, 2001), "
              f"rule `{res['rule']}`, stiffness `{res['stiffness']}`, IAP `{res['iap_model']}`, muscle parameters "
              f"`{res['muscle_parameters']}`; {res['elapsed_s']:.1f} s. Only these tasks are run here, for speed; "
              "`lumbarfdk validate --out DIR` runs the whole catalogue (docs/validation.md has its table): with this rule "
              "the loaded upright tasks, the extension, the lateral bend and the twists do not converge (the rule, "
              "not a solver limit: docs/validation.md says why per task), so these pooled figures are not a "
              "whole-catalogue result. "
              f"Full report: [validation/report.md](validation/report.md).", "",
              "| task | measured (MPa) | Ghezelbash Eq. 6 (MPa) | Nachemson (MPa) | within tolerance (G) | converged |",
              "|---|---|---|---|---|---|"]
    for r in res["tasks"]:
        if not r.get("modelled") or "ghezelbash_MPa" not in r:
            continue
        lines.append(f"| {r['task']} | {r['measured_MPa']:.2f} | {r['ghezelbash_MPa']:.3f} | {r['nachemson_MPa']:.3f} | "
                     f"{'yes' if r['ghezelbash_within'] else '**no**'} | {'yes' if r['converged'] else '**no**'} |")
    st = res["statistics"]["ghezelbash"]
    if "slope" in st:
        lines += ["", f"Pooled (Ghezelbash, n {st['n']}, these tasks only): R^2 (identity) {st['r2_identity']:.3f}, "
                      f"r {st['r']:.3f}, RMSE {st['rmse_MPa']:.3f} MPa, slope {st['slope']:.3f} "
                      f"[{st['slope_ci95'][0]:.3f}, {st['slope_ci95'][1]:.3f}], intercept {st['intercept_MPa']:.3f} MPa "
                      f"[{st['intercept_ci95_MPa'][0]:.3f}, {st['intercept_ci95_MPa'][1]:.3f}]. Ghezelbash et al. 2016 "
                      "report r 0.984, RMSE 0.14 MPa, Bruno et al. 2015 r 0.91, over more tasks."]
    lines += ["", "![predicted versus measured](validation/predicted_vs_measured.png)", ""]
    return lines


def write_report(out: Path, finished: list, results: Results, stats: dict, env: dict, executor: dict,
                 reference: bool = False) -> Path:
    """``out/report.md``: every figure, its data files, the paper-versus-ours table, the run."""
    data = load_paper_results()
    lines = ["# lumbarfdk: reproduction of Meng et al. (2015)", "",
             f"Paper: {data['citation']}", "",
             f"Generated by lumbarfdk {env.get('lumbarfdk')} on {time.strftime('%Y-%m-%d %H:%M')} "
             f"(Python {env.get('python')}, casadi {env.get('casadi')}, pin {env.get('pin')}; "
             f"{env.get('cpu_count')} CPUs; executor `{executor.get('kind')}` with {executor.get('workers')} worker(s)). "
             f"{stats['points_total']} unique solves ({stats['points_computed']} computed, "
             f"{stats['points_reused']} reused from earlier runs, {stats['points_failed']} failed) "
             f"in {stats.get('total_s', stats['wall_s']):.1f} s; solve time per point "
             f"{_mean(stats.get('per_point_solve_s_all_points'))}.", "",
             _context(results)]
    for res in finished:
        pl = res.plan
        exp = pl.experiment
        rel = res.out.relative_to(out) if res.out != out else Path(".")
        lines += [f"## {exp.title or pl.name}", ""]
        if exp.description:
            lines += [" ".join(exp.description.split()), ""]
        for fig in res.figures:
            if fig.suffix == ".png":
                lines += [f"![{pl.name}]({(rel / fig.name).as_posix()})", ""]
        files = [f"[{res.csv.name}]({(rel / res.csv.name).as_posix()})",
                 f"[{res.record.name}]({(rel / res.record.name).as_posix()})"]
        files += [f"[{f.name}]({(rel / f.name).as_posix()})" for f in res.figures if f.suffix == ".pdf"]
        cyc = res.out / f"{pl.name}_cycles.csv"
        if cyc.is_file():
            files.append(f"[{cyc.name}]({(rel / cyc.name).as_posix()})")
        n_rows = len(res.rows)
        failed = [r for r in res.rows if r["status"] != "ok"]
        lines += [f"Data: {', '.join(files)}. {n_rows} table rows, {len(pl.nodes)} unique solves"
                  + (f"; **{len({r['point_id'] for r in failed})} failed**:" if failed else "."), ""]
        seen = set()
        for r in failed:
            if r["point_id"] in seen:
                continue
            seen.add(r["point_id"])
            lines.append(f"- {r['case']} / {r['sweep'] or 'base'} #{r['index']} ({r['stiffness']}): "
                         f"{_md_escape(r.get('reason') or r.get('message'))}")
        if failed:
            lines.append("")
    lines += [paper_table_markdown(results, title=True), ""]
    lines += validation_section(out, reference=reference)
    lines += ["## Run", "", "| item | value |", "|---|---|"]
    for k, v in stats.items():
        if isinstance(v, dict):
            v = ", ".join(f"{a} {b:.3g}" if isinstance(b, float) else f"{a} {b}" for a, b in v.items())
        elif isinstance(v, float):
            v = f"{v:.2f}"
        lines.append(f"| {k} | {v} |")
    for k, v in env.items():
        lines.append(f"| {k} | {v} |")
    return atomic_write(out / "report.md", "\n".join(lines) + "\n")
