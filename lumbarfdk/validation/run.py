"""`lumbarfdk validate`: solve every catalogue task, convert L4-L5 force to pressure, report.

Outputs (written to a temporary directory, then renamed: nothing partial): ``report.md``,
``predicted_vs_measured.png``, ``tasks.csv``, ``validation.json``."""

from __future__ import annotations

import csv
import json
import math
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from lumbarfdk.validation.catalogue import CATALOGUE, load_catalogue
from lumbarfdk.validation.conversions import ghezelbash_idp_MPa, nachemson_idp_MPa

LEVELS = ("L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1")
CONVERSIONS = ("ghezelbash", "nachemson")

# Fail fast: every converging catalogue task converges in 17-55 IPOPT iterations with the linear
# presets (measured, coupled method, both rules; 55 = min-effort extension, the others <= 39); the
# solver's default limit (500) let a task the rule cannot satisfy run for half a minute (the twists;
# docs/validation.md section 6). Under the load-driven rule (--mechanics validated) the converging
# tasks take 21-39 except hold_19.8kg_close, which needs 396 (minimum effort about flexion, L4-L5
# at its extension limit), so that rule gets 400.
FAIL_FAST_IPOPT = {"ipopt.max_iter": 100}
FAIL_FAST_BY_RULE = {"load-driven": {"ipopt.max_iter": 400}}


_TASK_SOLVERS: dict = {}


def task_solver(model, method: str, ipopt_options: dict | None = FAIL_FAST_IPOPT, compiled: bool = False,
                reference: bool = False):
    """A solve function ``f(posture, stiffness, rule) -> Solution`` for the validation tasks.

    ``coupled``: its own solver with ``ipopt_options`` and ``compiled`` (the public constructor
    options; the shared solver of ``lumbarfdk.fdk.solve`` is untouched): the fast path's
    :class:`~lumbarfdk.fdk.fast_solver.StructuredSolver`, or with ``reference=True`` the
    reference :class:`~lumbarfdk.fdk.coupled.CoupledSolver`; other methods:
    ``lumbarfdk.fdk.solve`` as it is."""
    from lumbarfdk.fdk import coupled_solver as new_coupled_solver
    from lumbarfdk.fdk import get_equilibrium, solve
    from lumbarfdk.model.iap import resolve

    if method != "coupled" or not ipopt_options:
        return lambda posture, stiffness, rule: solve(model, posture, stiffness, method=method, rule=rule,
                                                      compiled=compiled, reference=reference)
    from lumbarfdk.fdk.formulation import Formulation

    def coupled_solver(joints):  # one per joint model (linear bushings, or a set of nonlinear joints)
        key = (id(model), tuple(sorted(ipopt_options.items())), bool(compiled), bool(reference),
               None if joints is None else joints.fingerprint)
        if key not in _TASK_SOLVERS:  # built NLPs are reused by later validations in this process
            _TASK_SOLVERS[key] = (model, new_coupled_solver(get_equilibrium(model, joints), compiled, reference,
                                                            dict(ipopt_options)))
        return _TASK_SOLVERS[key][1]

    coupled_solver(None)  # the linear bushings' solver now; one per nonlinear joint model on first use
    return lambda posture, stiffness, rule: coupled_solver(getattr(stiffness, "joints", None)).solve(
        resolve(model, posture), stiffness, formulation=Formulation(rule=rule))


def statistics(measured, predicted) -> dict:
    """Pooled R^2 (of the identity: 1 - SS_res/SS_tot), Pearson r, RMSE, OLS slope and
    intercept of predicted on measured with 95 % confidence intervals (t distribution)."""
    from scipy import stats

    x, y = np.asarray(measured, float), np.asarray(predicted, float)
    n = x.size
    out = {"n": int(n), "rmse_MPa": float(np.sqrt(np.mean((y - x) ** 2))) if n else None}
    if n < 3:
        return out
    ss_tot = float(np.sum((x - x.mean()) ** 2))
    out["r2_identity"] = 1.0 - float(np.sum((y - x) ** 2)) / ss_tot
    fit = stats.linregress(x, y)
    t = stats.t.ppf(0.975, n - 2)
    out.update(r=float(fit.rvalue), r2_fit=float(fit.rvalue ** 2), slope=float(fit.slope), intercept_MPa=float(fit.intercept),
               slope_ci95=[float(fit.slope - t * fit.stderr), float(fit.slope + t * fit.stderr)],
               intercept_ci95_MPa=[float(fit.intercept - t * fit.intercept_stderr),
                                   float(fit.intercept + t * fit.intercept_stderr)])
    return out


def run_validation(stiffness_name="coupled", method="coupled", rule="ratio-t", tasks=None, catalogue=CATALOGUE,
                   iap_model="moment", passive="none", kinematics_check=True, model=None,
                   ipopt_options: dict | None = FAIL_FAST_IPOPT, compiled: bool = False,
                   muscle_strength: str = "source", reference: bool = False) -> dict:
    """Solve the catalogue's tasks (all, or the names in ``tasks``) and the kinematics posture
    (unless ``kinematics_check=False``). ``model``: a ready model of the catalogue's subject
    (default: loaded here, with ``muscle_strength``, :mod:`lumbarfdk.model.muscle_strength`).
    ``ipopt_options``: passed to the coupled solver (fail fast);
    ``compiled``: what the coupled path evaluates as compiled C; ``reference``: the reference
    path instead of the fast one (:func:`lumbarfdk.fdk.solver`)."""
    import lumbarfdk
    from lumbarfdk.joints import Stiffness
    from lumbarfdk.model.anthropometry import Subject
    from lumbarfdk.model.iap import resolve

    cat = load_catalogue(catalogue)
    all_tasks = cat["tasks"]
    if tasks:
        known = {t.name for t in all_tasks}
        bad = [n for n in tasks if n not in known]
        if bad:
            raise ValueError(f"--tasks: unknown task(s) {bad}; allowed: {sorted(known)}")
        all_tasks = [t for t in all_tasks if t.name in tasks]
    sub = cat["subject"]
    t_start = time.perf_counter()
    if model is None:
        model = lumbarfdk.load_model(subject=Subject(float(sub["mass_kg"]), float(sub["height_m"]), sub["sex"]),
                                     passive=passive, muscle_strength=muscle_strength)
    if ipopt_options is FAIL_FAST_IPOPT:  # the default: the rule's own fail-fast limit
        ipopt_options = FAIL_FAST_BY_RULE.get(rule, FAIL_FAST_IPOPT)
    solve_task = task_solver(model, method, ipopt_options, compiled, reference)
    stiffness = Stiffness.preset(stiffness_name)
    area, rel = float(sub["disc_area_mm2"]), float(cat["relative_tolerance"])
    rows = []
    for task in all_tasks:
        row = {"task": task.name, "source": cat["sources"][task.source], "description": task.description,
               "measured_MPa": task.measured_MPa, "tolerance_MPa": task.tolerance_MPa(rel), "modelled": task.modelled,
               "choices": task.choices, "reason": task.reason}
        if not task.modelled:
            rows.append(row)
            continue
        posture = resolve(model, task.build_posture(iap_model))
        t0 = time.perf_counter()
        try:
            sol = solve_task(posture, stiffness, rule)
        except ValueError as exc:  # outside the model's range of motion
            row.update(modelled=False, reason=f"cannot be solved: {exc}")
            rows.append(row)
            continue
        F, th = sol.compression_N["L4-L5"], sol.flexion_deg["L4-L5"]
        g, n = ghezelbash_idp_MPa(F, th, area), nachemson_idp_MPa(F, area)
        row.update(posture=posture.to_dict(), converged=bool(sol.converged), message=sol.message[:300],
                   compression_L4L5_N=F, flexion_L4L5_deg=th, iap_N=posture.iap_N,
                   flexion_deg=sol.flexion_deg, solve_time_s=time.perf_counter() - t0,
                   ipopt_status=sol.message.split(";")[0], iterations=int(sol.iterations),
                   saturated=[n for n, a in zip(sol.muscle_names, sol.activations) if a > 0.999],
                   shortfall_Nm=dict(sol.shortfall or {}), ratio_t=dict(sol.ratio_t))
        for name, value in (("ghezelbash", g), ("nachemson", n)):
            row[f"{name}_MPa"] = value
            row[f"{name}_difference_MPa"] = value - task.measured_MPa
            row[f"{name}_within"] = bool(abs(value - task.measured_MPa) <= row["tolerance_MPa"])
        rows.append(row)
    solved = [r for r in rows if r.get("converged")]
    stats_ = {c: statistics([r["measured_MPa"] for r in solved], [r[f"{c}_MPa"] for r in solved]) for c in CONVERSIONS}
    kin = kinematics(model, stiffness, method, rule, cat.get("kinematics"), solve_task) if kinematics_check else None
    return {"catalogue": str(Path(catalogue).name), "subject": sub, "stiffness": stiffness_name, "method": method,
            "rule": rule, "iap_model": iap_model, "passive": passive,
            "muscle_parameters": getattr(model, "muscle_parameters", "source"),
            "muscle_strength": getattr(model, "muscle_strength", "source"), "ipopt_options": dict(ipopt_options or {}),
            "relative_tolerance": rel, "tasks": rows, "statistics": stats_, "kinematics": kin,
            "elapsed_s": time.perf_counter() - t_start}


def kinematics(model, stiffness, method, rule, spec, solve_task=None) -> dict | None:
    """Per-level flexion of the catalogue's kinematics posture against the in vivo shares."""
    if not spec:
        return None
    from lumbarfdk.posture import Posture

    solve_task = solve_task or task_solver(model, method)
    post = Posture.preset(spec["posture"]["preset"]) if "preset" in spec["posture"] else Posture().with_values(**spec["posture"])
    sol = solve_task(post, stiffness, rule)
    flex = sol.flexion_deg
    l2s1 = sum(flex[lv] for lv in LEVELS[1:])
    shares = spec["aiyangar_2015_share_of_L2S1"]
    levels = []
    for lv in LEVELS[1:]:
        mean, sd = shares[lv]
        model_share = 100.0 * flex[lv] / l2s1 if l2s1 else float("nan")
        levels.append({"level": lv, "model_flexion_deg": flex[lv], "model_share_pct": model_share,
                       "invivo_share_pct": mean, "invivo_sd_pct": sd, "within_sd": bool(abs(model_share - mean) <= sd)})
    wu_flex = spec.get("wu_2014_flexion_deg") or {}
    per_level = [{"level": lv, "model_flexion_deg": flex[lv], "invivo_mean_deg": wu_flex[lv][0],
                  "invivo_sd_deg": wu_flex[lv][1], "within_sd": bool(abs(flex[lv] - wu_flex[lv][0]) <= wu_flex[lv][1])}
                 for lv in LEVELS if lv in wu_flex]
    caudal = max(flex, key=flex.get) in ("L4-L5", "L5-S1")
    wu = spec["wu_2014_translations"]
    tr = sol.translation_mm
    return {"posture": post.to_dict(), "posture_note": spec.get("posture_note", ""), "converged": bool(sol.converged),
            "share_source": shares["source"], "levels": levels, "L1-L2_flexion_deg": flex["L1-L2"],
            "flexion_source": wu_flex.get("source", ""), "flexion_levels": per_level, "flexion_deg": dict(flex),
            "largest_flexion_caudal": caudal, "s_shaped": bool(min(flex.values()) < 0),
            "facet_force_N": sol.facet_force_N,
            "translations": {"source": wu["source"],
                             "L4-L5_AP_mm": {"model": abs(tr["L4-L5"]["AP"]), "invivo": wu["L4-L5_AP_mm"]},
                             "L5-S1_SI_mm": {"model": abs(tr["L5-S1"]["SI"]), "invivo": wu["L5-S1_SI_mm"]}}}


# ------------------------------------------------------------------------------ outputs
def _f(v, fmt="{:.3f}"):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v)


def markdown(res: dict) -> str:
    s = res["subject"]
    out = [f"# In vivo validation: L4-L5 intradiscal pressure (Wilke et al. 1999, 2001)\n",
           f"Subject: {s['sex']}, {s['age_y']} y, {s['height_m']} m, {s['mass_kg']} kg, L4-L5 disc area "
           f"{s['disc_area_mm2']} mm^2 (the model is scaled to this subject). Stiffness `{res['stiffness']}`, method "
           f"`{res['method']}`, rule `{res['rule']}`, IAP `{res['iap_model']}`, passive muscle force `{res['passive']}`.\n",
           "Pressure from the disc-frame L4-L5 compression F (N, + compressive) and L4-L5 flexion th (deg, + flexion): "
           "Ghezelbash et al. 2016 Eq. 6 (default) and Nachemson F / (0.66 A). Within tolerance: "
           f"|model - measured| <= max(SD or half-range, {res['relative_tolerance']} x measured).\n",
           "| task | measured (MPa) | tolerance (MPa) | F L4-L5 (N) | th L4-L5 (deg) | IAP (N) | Ghezelbash (MPa) | "
           "difference (MPa) | within | Nachemson (MPa) | difference (MPa) | within | converged |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in res["tasks"]:
        if not r["modelled"]:
            continue
        yes = lambda b: "yes" if b else "**no**"  # noqa: E731
        out.append(f"| {r['task']} | {r['measured_MPa']:.2f} | {r['tolerance_MPa']:.3f} | {r['compression_L4L5_N']:.0f} | "
                   f"{r['flexion_L4L5_deg']:.2f} | {r['iap_N']:.0f} | {r['ghezelbash_MPa']:.3f} | {r['ghezelbash_difference_MPa']:+.3f} | "
                   f"{yes(r['ghezelbash_within'])} | {r['nachemson_MPa']:.3f} | {r['nachemson_difference_MPa']:+.3f} | "
                   f"{yes(r['nachemson_within'])} | {'yes' if r['converged'] else '**no** (not in the statistics)'} |")
    out.append("\nPooled over the converged tasks (R^2 of the identity line = 1 - SS_res / SS_tot; slope and intercept of "
               "the least-squares line of predicted on measured, 95 % confidence intervals):\n")
    out.append("| conversion | n | R^2 (identity) | r | RMSE (MPa) | slope [95 % CI] | intercept (MPa) [95 % CI] |")
    out.append("|---|---|---|---|---|---|---|")
    for c, st in res["statistics"].items():
        if "slope" not in st:
            out.append(f"| {c} | {st['n']} | - | - | {_f(st.get('rmse_MPa'))} | - | - |")
            continue
        out.append(f"| {c} | {st['n']} | {st['r2_identity']:.3f} | {st['r']:.3f} | {st['rmse_MPa']:.3f} | "
                   f"{st['slope']:.3f} [{st['slope_ci95'][0]:.3f}, {st['slope_ci95'][1]:.3f}] | {st['intercept_MPa']:.3f} "
                   f"[{st['intercept_ci95_MPa'][0]:.3f}, {st['intercept_ci95_MPa'][1]:.3f}] |")
    out.append("\nOthers on these tasks (not targets): Ghezelbash et al. 2016 r = 0.984, RMSE 0.14 MPa; Bruno et al. 2015 r = 0.91.\n")
    out.append("![predicted versus measured](predicted_vs_measured.png)\n")
    out.append("## Not modelled\n")
    nm = [r for r in res["tasks"] if not r["modelled"]]
    out += [f"- **{r['task']}** ({r['measured_MPa']:.2f} MPa, {r['description']}): {r['reason']}" for r in nm] or ["- none"]
    out.append("\n## How each task is posed\n")
    out += [f"- **{r['task']}**: {r['description']}. {r['choices']}" for r in res["tasks"] if r["modelled"]]
    k = res.get("kinematics")
    if k:
        out.append(f"\n## Per-level flexion against in vivo values\n\nPosture: {k['posture_note']} "
                   f"(converged: {'yes' if k['converged'] else 'no'}). Share of the L2-S1 flexion per level (%, flexion +); "
                   f"in vivo: {k['share_source']}.\n")
        out.append("| level | model flexion (deg) | model share (%) | in vivo share (%, mean +- SD) | within 1 SD |")
        out.append("|---|---|---|---|---|")
        for lv in k["levels"]:
            out.append(f"| {lv['level']} | {lv['model_flexion_deg']:.2f} | {lv['model_share_pct']:.1f} | "
                       f"{lv['invivo_share_pct']:.1f} +- {lv['invivo_sd_pct']:.1f} | {'yes' if lv['within_sd'] else '**no**'} |")
        if k.get("flexion_levels"):
            out.append(f"\nPer-level flexion at that posture against {k['flexion_source']}: model (deg, flexion +) "
                       + ", ".join(f"{lv} {v:.2f}" for lv, v in k["flexion_deg"].items())
                       + f"; largest flexion caudally (L4-L5 or L5-S1): {'yes' if k['largest_flexion_caudal'] else '**no**'}; "
                       f"any level extended (S shape): {'**yes**' if k['s_shaped'] else 'no'}.\n")
            out.append("| level | model flexion (deg) | in vivo (deg, mean +- SD) | within 1 SD |")
            out.append("|---|---|---|---|")
            for lv in k["flexion_levels"]:
                out.append(f"| {lv['level']} | {lv['model_flexion_deg']:.2f} | {lv['invivo_mean_deg']:.1f} +- "
                           f"{lv['invivo_sd_deg']:.1f} | {'yes' if lv['within_sd'] else '**no**'} |")
            ff = k.get("facet_force_N") or {}
            out.append("\nFacet forces at that posture (N, compressive, left / right): "
                       + ", ".join(f"{lv} {f['left']:.1f} / {f['right']:.1f}" for lv, f in ff.items())
                       + ". No in vivo facet force is measured; the in vitro ones (lumbarfdk/data/invitro/facet_forces.yaml, "
                       "pure moments on cadaver spines) are compared by `lumbarfdk invitro --compare`.\n")
        t = k["translations"]
        out.append(f"\nTranslations ({t['source']}): model |A-P| at L4-L5 {t['L4-L5_AP_mm']['model']:.2f} mm vs "
                   f"{t['L4-L5_AP_mm']['invivo'][0]} +- {t['L4-L5_AP_mm']['invivo'][1]} mm; model |S-I| at L5-S1 "
                   f"{t['L5-S1_SI_mm']['model']:.2f} mm vs {t['L5-S1_SI_mm']['invivo'][0]} +- {t['L5-S1_SI_mm']['invivo'][1]} mm.\n")
    return "\n".join(out) + "\n"


def figure(res: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [r for r in res["tasks"] if r.get("converged")]
    fig, ax = plt.subplots(figsize=(7, 6.5))
    top = max([2.5] + [r["measured_MPa"] for r in rows] + [r["ghezelbash_MPa"] for r in rows] + [r["nachemson_MPa"] for r in rows]) * 1.08
    m = np.linspace(0, top, 50)
    ax.plot(m, m, "k-", lw=1, label="identity")
    ax.fill_between(m, m * (1 - res["relative_tolerance"]), m * (1 + res["relative_tolerance"]), color="0.85",
                    label=f"tolerance (+-{res['relative_tolerance']:.0%} of measured)")
    for conv, marker in (("ghezelbash", "o"), ("nachemson", "s")):
        ax.scatter([r["measured_MPa"] for r in rows], [r[f"{conv}_MPa"] for r in rows], marker=marker,
                   label={"ghezelbash": "Ghezelbash 2016 Eq. 6", "nachemson": "Nachemson F/(0.66 A)"}[conv])
    for r in rows:
        ax.annotate(r["task"], (r["measured_MPa"], r["ghezelbash_MPa"]), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xlim(0, top), ax.set_ylim(0, top)
    ax.set_xlabel("measured L4-L5 intradiscal pressure (MPa), Wilke et al. 1999/2001")
    ax.set_ylabel("predicted L4-L5 intradiscal pressure (MPa)")
    st = res["statistics"]["ghezelbash"]
    ax.set_title(f"{res['stiffness']} stiffness, rule {res['rule']}: Ghezelbash R^2 {_f(st.get('r2_identity'))}, "
                 f"RMSE {_f(st.get('rmse_MPa'))} MPa", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


CSV_FIELDS = ("task", "modelled", "converged", "measured_MPa", "tolerance_MPa", "compression_L4L5_N", "flexion_L4L5_deg",
              "iap_N", "ghezelbash_MPa", "ghezelbash_difference_MPa", "ghezelbash_within", "nachemson_MPa",
              "nachemson_difference_MPa", "nachemson_within", "reason")


def write_outputs(res: dict, out: Path) -> Path:
    out = Path(out)
    if out.exists() and any(out.iterdir()):
        raise ValueError(f"--out {out}: exists and is not empty (choose a new directory)")
    tmp = Path(tempfile.mkdtemp(prefix=".validate-", dir=out.parent if out.parent.exists() else None))
    try:
        (tmp / "report.md").write_text(markdown(res))
        figure(res, tmp / "predicted_vs_measured.png")
        with open(tmp / "tasks.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=CSV_FIELDS, extrasaction="ignore")
            w.writeheader()
            for r in res["tasks"]:
                w.writerow(r)
        (tmp / "validation.json").write_text(json.dumps(res, indent=1, default=float))
        if out.exists():
            out.rmdir()
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
