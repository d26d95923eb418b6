"""The ``lumbarfdk`` command.

Every sub-command validates its input first and exits with status 2 and one line
``lumbarfdk: error: ...`` naming the field and what is allowed; no traceback, no partial output.
``lumbarfdk solve`` exits with status 3 when the solution is not converged (its output is still
printed, marked NOT converged).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from lumbarfdk._quiet import c_stdout_to_stderr


class UserError(Exception):
    """A bad input: printed as one line, exit status 2."""


def _load_model(args):
    import lumbarfdk

    path = getattr(args, "model", None)
    mass, height = getattr(args, "mass", None), getattr(args, "height", None)
    if path is not None:
        if getattr(args, "muscle_strength", None) not in (None, "source"):
            raise UserError(f"--muscle-strength {args.muscle_strength!r}: an imported --model keeps its own maximal forces")
        if mass is not None or height is not None:
            raise UserError("--model: an imported OpenSim model has its own subject; --mass and --height do not apply")
        if not str(path).lower().endswith(".osim"):
            raise UserError(f"--model {path!r}: must be an OpenSim model file ending in .osim")
        if not Path(path).is_file():
            raise UserError(f"--model {path!r}: no such file")
        return lumbarfdk.load_model(path, passive=getattr(args, "passive", "none"))
    subject = None
    if mass is not None or height is not None:
        from lumbarfdk.model.anthropometry import DEFAULT_HEIGHT_M, DEFAULT_MASS_KG, Subject

        subject = Subject(mass_kg=DEFAULT_MASS_KG if mass is None else mass,
                          height_m=DEFAULT_HEIGHT_M if height is None else height)
    return lumbarfdk.load_model(subject=subject, passive=getattr(args, "passive", "none"),
                                muscle_strength=_muscle_strength(args))


def _muscle_strength(args) -> str:
    """--muscle-strength, else the one of --mechanics (default paper: source); lumbarfdk.mechanics."""
    given = getattr(args, "muscle_strength", None)
    if given is not None:
        return given
    from lumbarfdk.mechanics import resolve

    return resolve(getattr(args, "mechanics", None))["muscle_strength"]


# ------------------------------------------------------------------------------ info
def cmd_info(args):
    model = _load_model(args)
    s = model.summary()
    print(f"lumbarfdk model  {s['urdf']}")
    sub = s["subject"]
    print(f"subject: {sub['mass_kg']:g} kg, {sub['height_m']:g} m, {sub['sex']}  (scaled={s['scaled']}, passive muscle force: {s['passive']})")
    print("\nbodies (kg):")
    total = 0.0
    for name, mass in s["bodies"].items():
        print(f"  {name:<16s} {mass:8.3f}")
        total += mass
    print(f"  {'total':<16s} {total:8.3f}")
    print("\ncoordinates (rad for r*, m for t*; flexion = -rz):")
    for name, (lo, hi) in s["coordinates"].items():
        print(f"  {name:<10s} [{lo:+.4f}, {hi:+.4f}]")
    print("\nmuscles by group:")
    n = 0
    for group, g in sorted(s["muscle_groups"].items()):
        label = model.muscles.group_names.get(group, group)
        print(f"  {label:<28s} {g['count']:4d} muscles (L+R)  sum Fmax {g['fmax_N']:9.1f} N")
        n += g["count"]
    print(f"  {'total':<28s} {n:4d}")


# ------------------------------------------------------------------------------ plot-model
def cmd_plot_model(args):
    from lumbarfdk.figures.model_plot import plot_model
    from lumbarfdk.posture import Posture

    posture = Posture.preset(args.posture)
    model = _load_model(args)
    out = Path(args.out)
    solution = None
    if not args.prescribed:  # the solved pose: coupled method, default (coupled) stiffness
        from lumbarfdk.joints import Stiffness
        from lumbarfdk.fdk import solve

        with c_stdout_to_stderr():
            solution = solve(model, posture, Stiffness.preset("coupled"), method="coupled")
    plot_model(model, posture, out, solution=solution)
    print(f"wrote {out} ({'prescribed pose' if solution is None else 'solved pose'})")
    if solution is not None and not solution.converged:
        print(f"lumbarfdk: the solution did not converge (exit status {NOT_CONVERGED_EXIT})", file=sys.stderr)
        return NOT_CONVERGED_EXIT
    return 0


# ------------------------------------------------------------------------------ plot-solution
def cmd_plot_solution(args):
    from lumbarfdk.figures.solution_plot import draw_pose, plot_solution, pose_from_json

    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise UserError(f"--out {args.out!r}: must be a .png file")
    if args.from_json is not None:
        given = [f"--{d.replace('_', '-')}" for d in SOLVE_DESTS if getattr(args, d) is not None]
        if given:
            raise UserError(f"--from-json: the pose and loads come from the file; drop {', '.join(given)}")
        path = Path(args.from_json)
        if not path.is_file():
            raise UserError(f"--from-json {args.from_json!r}: no such file")
        try:
            data = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise UserError(f"--from-json {args.from_json!r}: not JSON ({exc})") from None
        model = _load_model(args)
        x, t12, hip, posture, overlay = pose_from_json(model, data)
        draw_pose(model, x, t12, hip, posture, out, overlay)
        print(f"wrote {out}")
        return 0
    model, sol = _solve_from_args(args)  # fills --mechanics, then the defaults
    plot_solution(model, sol, out)
    print(f"wrote {out}")
    if not sol.converged:
        print(f"lumbarfdk: the solution did not converge (exit status {NOT_CONVERGED_EXIT})", file=sys.stderr)
    return 0 if sol.converged else NOT_CONVERGED_EXIT


# ------------------------------------------------------------------------------ solve
from lumbarfdk.posture import POSTURE_FLAGS  # noqa: E402  (flag -> Posture field; public name kept here)


def posture_from_args(args):
    from lumbarfdk.posture import Posture

    posture = Posture.preset(args.posture)
    changes = {field: getattr(args, flag) for flag, field in POSTURE_FLAGS.items() if getattr(args, flag, None) is not None}
    if getattr(args, "load_at", None) is not None:
        try:
            x, y = (float(v) for v in args.load_at.split(","))
        except ValueError:
            raise UserError(f"--load-at {args.load_at!r}: must be X,Y in m (anterior, superior of the L5-S1 joint centre, "
                            "global frame)") from None
        changes.update(load_x_m=x, load_y_m=y)
    if changes.get("load_kg") and getattr(args, "load_at", None) is None:
        raise UserError("--load needs --load-at X,Y (m, global frame from the L5-S1 joint centre)")
    if changes:
        posture = posture.with_values(name=f"{posture.name}+user", **changes)
    return posture


STIFFNESS_REFERENCES = ("joint", "body-centre")


def stiffness_from_args(args, model=None):
    """The stiffness of --stiffness / --stiffness-file; with --stiffness-reference body-centre
    rigidly transferred from the upper vertebral body centres of ``model`` to the joint centres."""
    from lumbarfdk.joints import Stiffness, body_centre_offsets, load_stiffness

    reference = getattr(args, "stiffness_reference", "joint")
    if reference not in STIFFNESS_REFERENCES:
        raise UserError(f"--stiffness-reference {reference!r}: allowed values are {', '.join(STIFFNESS_REFERENCES)}")
    if args.stiffness_file:
        stiffness = load_stiffness(args.stiffness_file)
    else:
        stiffness = Stiffness.preset(args.stiffness or "coupled")
    if reference == "body-centre":
        stiffness = stiffness.transferred_to_joint_centre(body_centre_offsets(model or _load_model(args)))
    return stiffness


NOT_CONVERGED_EXIT = 3  # `lumbarfdk solve`: the solution does not satisfy equilibrium, the rule or the angle sums


def _compiled_flag(args) -> bool:
    """``--compiled``, checked against ``--method`` (only ``coupled`` has a compiled Jacobian)."""
    compiled = bool(getattr(args, "compiled", False))
    if compiled and args.method != "coupled":
        raise UserError(f"--compiled: only --method coupled has a compiled Jacobian (got {args.method!r})")
    return compiled


def _reference_flag(args) -> bool:
    """``--reference``, checked against ``--method`` (only ``coupled`` has two paths)."""
    reference = bool(getattr(args, "reference", False))
    if reference and args.method != "coupled":
        raise UserError(f"--reference: only --method coupled has a fast and a reference path (got {args.method!r})")
    return reference


def _apply_mechanics(args):
    """Fill --stiffness/--rule/--t12l1/--iap-model from --mechanics where not given (one place,
    lumbarfdk.mechanics); record what was resolved on ``args.mechanics_record``."""
    from lumbarfdk.mechanics import resolve

    record = resolve(getattr(args, "mechanics", None), stiffness=args.stiffness, rule=args.rule, t12l1=args.t12l1,
                     iap_model=getattr(args, "iap_model", None), stiffness_file=getattr(args, "stiffness_file", None),
                     muscle_strength=getattr(args, "muscle_strength", None))
    if getattr(args, "model", None) is not None and getattr(args, "muscle_strength", None) is None:
        record["muscle_strength"] = "imported"  # an imported --model keeps its own maximal forces
    elif getattr(args, "muscle_strength", None) is None:
        args.muscle_strength = record["muscle_strength"]
    for comp in ("stiffness", "rule", "t12l1"):
        if getattr(args, comp, None) is None and not (comp == "stiffness" and args.stiffness_file):
            setattr(args, comp, record[comp])
    if getattr(args, "iap_model", None) is None and record["iap_model"] != "constant":  # constant: the posture's own
        args.iap_model = record["iap_model"]
    args.mechanics_record = record
    return record


def _solve_from_args(args, model=None, warm_start=False):
    """Validate the flags of `solve` on ``args`` (one place: a single solve and every row of
    --batch) and solve; ``model``: already loaded (--batch loads it once); ``warm_start``: from
    the last converged solution of the same formulation (--batch)."""
    from lumbarfdk.fdk import METHODS, solve

    _apply_mechanics(args)
    _fill_solve_defaults(args)

    posture = posture_from_args(args)
    if args.method not in METHODS:
        raise UserError(f"--method {args.method!r}: allowed values are {', '.join(METHODS)}")
    compiled, reference = _compiled_flag(args), _reference_flag(args)
    from lumbarfdk.scenarios.cli import solve_extras
    from lumbarfdk.scenarios.spec import apply_level_stiffness

    fuse, level_stiffness = solve_extras(args)  # --fuse, --level-stiffness (lumbarfdk.scenarios)
    model = model if model is not None else _load_model(args)
    stiffness = apply_level_stiffness(stiffness_from_args(args, model), level_stiffness)
    from lumbarfdk.fdk.compiled import CompileError

    try:
        with c_stdout_to_stderr():
            sol = solve(model, posture, stiffness, method=args.method, rule=args.rule, t12l1=args.t12l1,
                        compiled=compiled, reference=reference, fuse=fuse, warm_start=warm_start)
    except CompileError as exc:
        raise UserError(str(exc)) from exc
    return model, sol


SOLUTION_FILES = ("solution.json", "solution.png")


def _check_out_dir(out):
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out {str(out)!r}: exists and is not a directory")
    return out


def write_solution_dir(model, sol, out: Path):
    """DIR/solution.json (the JSON of --json) and DIR/solution.png (plot-solution's figure), written
    in a temporary folder next to DIR and renamed into place; nothing is left on an error."""
    import shutil
    import tempfile

    from lumbarfdk.figures.solution_plot import plot_solution

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        umask = os.umask(0)
        os.umask(umask)
        tmp.chmod(0o777 & ~umask)  # mkdtemp makes it private; DIR gets the usual permissions
        (tmp / "solution.json").write_text(json.dumps(sol.to_dict(), indent=1) + "\n")
        plot_solution(model, sol, tmp / "solution.png")
        if out.is_dir():
            for name in SOLUTION_FILES:
                (tmp / name).replace(out / name)
            tmp.rmdir()
        else:
            tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def _solve_batch(args):
    """--batch FILE: every row through _solve_from_args, one model (lumbarfdk.batch)."""
    from lumbarfdk.batch import run_batch

    model = _load_model(args)  # args.solve_parser: solve's own parser, whose flags type and check each cell
    return run_batch(args, args.solve_parser, lambda row, warm: _solve_from_args(row, model, warm)[1],
                     NOT_CONVERGED_EXIT)


def cmd_solve(args):
    if args.batch is not None:
        return _solve_batch(args)
    out = _check_out_dir(args.out) if args.out else None
    model, sol = _solve_from_args(args)
    posture = posture_from_args(args)
    if out is not None:
        write_solution_dir(model, sol, out)
        print(f"wrote {out / 'solution.json'} and {out / 'solution.png'}", file=sys.stderr)
    if args.json:
        d = sol.to_dict()
        d["mechanics"] = args.mechanics_record  # the named configuration and each component it resolved to
        print(json.dumps(d, indent=1))
        return 0 if sol.converged else NOT_CONVERGED_EXIT
    print(f"{sol.method} solve of {posture.name} with {sol.stiffness} stiffness, rule {sol.rule}, T12-L1 {sol.t12l1_mode}: "
          f"{'converged' if sol.converged else 'NOT converged'} ({sol.message})")
    ratio = ", ".join(f"{k} {v:.4f}" if v is not None else f"{k} undetermined" for k, v in sol.ratio_t.items()) or "-"
    print(f"RatioT: {ratio}   max residual {sol.max_residual:.2e} N or N*m   {sol.iterations} iterations   {sol.solve_time_s:.3f} s")
    print("\nloads on each disc in its disc frame (normal = bisector of the vertebral body axes); "
          "translations of the superior vertebra in the inferior one's axes")
    print(f"{'level':<7s} {'flexion':>9s} {'A-P':>8s} {'S-I':>8s} {'M-L':>8s} {'compression':>12s} {'A-P shear':>10s} {'lat shear':>10s} {'disc tilt':>9s}")
    print(f"{'':<7s} {'(deg)':>9s} {'(mm)':>8s} {'(mm)':>8s} {'(mm)':>8s} {'(N, +comp)':>12s} {'(N, +ant)':>10s} {'(N, +rt)':>10s} {'(deg,+ant)':>9s}")
    for lv in sol.flexion_deg:
        t = sol.translation_mm[lv]
        print(f"{lv:<7s} {sol.flexion_deg[lv]:9.3f} {t['AP']:8.3f} {t['SI']:8.3f} {t['ML']:8.3f} "
              f"{sol.compression_N[lv]:12.1f} {sol.shear_ap_N[lv]:10.1f} {sol.shear_lateral_N[lv]:10.1f} "
              f"{sol.disc_frame[lv]['inclination_deg']:9.1f}")
    for lv, f in sol.fusion_load.items():  # --fuse: the load through the fused segment (lumbarfdk.scenarios)
        print(f"{lv} fused (held at neutral): load through the segment, disc frame: compression {f['compression_N']:.1f} N, "
              f"A-P shear {f['ap_shear_N']:+.1f} N, flexion moment {f['flexion_moment_Nm']:+.2f} N*m (fusion_load)")
    r = sol.t12l1_reaction
    print(f"\nT12-L1 ({r['mode']}) reaction on the thorax, L1 axes: force A-P {r['force_N']['AP']:+.1f} N, "
          f"S-I {r['force_N']['SI']:+.1f} N, M-L {r['force_N']['ML']:+.1f} N; moment about z {r['moment_Nm']['rz']:+.2f} N*m "
          f"(+ = extension), x {r['moment_Nm']['rx']:+.2f}, y {r['moment_Nm']['ry']:+.2f}")
    print("\nmuscle force by group (N):")
    for g, f in sorted(sol.forces_by_group().items(), key=lambda kv: -kv[1]):
        print(f"  {g:<28s} {f:9.1f}")
    if not sol.converged:
        print(f"lumbarfdk: the solution did not converge (exit status {NOT_CONVERGED_EXIT})", file=sys.stderr)
    return 0 if sol.converged else NOT_CONVERGED_EXIT


# ------------------------------------------------------------------------------ validate
def cmd_validate(args):
    from lumbarfdk.joints import Stiffness
    from lumbarfdk.fdk import METHODS
    from lumbarfdk.validation.run import run_validation, write_outputs

    if args.method not in METHODS:
        raise UserError(f"--method {args.method!r}: allowed values are {', '.join(METHODS)}")
    if args.mechanics is None:  # the catalogue's own defaults (as before --mechanics existed)
        args.stiffness = args.stiffness or "coupled"
        args.rule = args.rule or "ratio-t"
        args.iap_model = args.iap_model or "moment"
        args.muscle_strength = args.muscle_strength or "source"
    else:
        from lumbarfdk.mechanics import resolve

        r = resolve(args.mechanics, stiffness=args.stiffness, rule=args.rule, iap_model=args.iap_model,
                    muscle_strength=args.muscle_strength)
        args.stiffness, args.rule, args.iap_model = r["stiffness"], r["rule"], r["iap_model"]
        args.muscle_strength = r["muscle_strength"]
    Stiffness.preset(args.stiffness)  # a bad preset fails here, before any solve
    out = Path(args.out)
    if out.exists() and any(out.iterdir()):
        raise UserError(f"--out {out}: exists and is not empty (choose a new directory)")
    _compiled_flag(args)
    _reference_flag(args)
    tasks = [t.strip() for t in args.tasks.split(",") if t.strip()] if args.tasks else None
    from lumbarfdk.fdk.compiled import CompileError

    try:
        with c_stdout_to_stderr():
            res = run_validation(stiffness_name=args.stiffness, method=args.method, rule=args.rule, tasks=tasks,
                                 iap_model=args.iap_model, compiled=args.compiled, muscle_strength=args.muscle_strength,
                                 reference=args.reference)
    except CompileError as exc:
        raise UserError(str(exc)) from exc
    write_outputs(res, out)
    st = res["statistics"]["ghezelbash"]
    print(f"wrote {out}/report.md (+ figure, CSV, JSON); Ghezelbash: n {st['n']}, RMSE {st.get('rmse_MPa')}, "
          f"R^2 {st.get('r2_identity')}")


# ------------------------------------------------------------------------------ strength
def cmd_strength(args):
    from lumbarfdk.strength_cli import check_arguments, run

    check_arguments(args)  # the strength flags first: a bad one fails before the model is loaded
    _apply_mechanics(args)
    _fill_solve_defaults(args)
    model = _load_model(args)
    return run(args, model, posture_from_args(args), stiffness_from_args(args, model))


# ------------------------------------------------------------------------------ stiffness
STIFFNESS_UNITS = {"rotational": "N*m/rad (rows and columns rx, ry, rz)",
                   "translational": "N/m (rows and columns tx, ty, tz)",
                   "coupling": "N (= N*m/m moment per translation = N/rad force per rotation)"}


def cmd_stiffness(args):
    import math

    import numpy as np

    from lumbarfdk.joints import COORDINATES, LEVELS

    if args.stiffness_file and args.preset:
        raise UserError("give either --preset or --stiffness-file, not both")
    args.stiffness = args.preset
    stiffness = stiffness_from_args(args)
    reference = args.stiffness_reference
    blocks = stiffness.preload_blocks
    name = stiffness.name if args.stiffness_file else (args.preset or "coupled")
    tangent = None
    if args.tangent_at_flexion is not None:  # the whole joint's tangent -d tau/dx at every level flexed by this angle
        x = np.zeros(30)
        x[2::6] = -math.radians(args.tangent_at_flexion)
        jac = stiffness.joints.tangent(x) if stiffness.joints is not None else np.zeros((30, 30))
        tangent = {lv: (stiffness.matrix(lv) + jac[6 * i : 6 * i + 6, 6 * i : 6 * i + 6]).tolist()
                   for i, lv in enumerate(LEVELS)}
    if args.json:
        out = {"preset": name, "source": stiffness.source, "order": list(COORDINATES),
               "levels": {lv: stiffness.matrix(lv).tolist() for lv in LEVELS},
               "units": dict(STIFFNESS_UNITS), "reference": reference, "notes": stiffness.notes,
               "nonlinear": stiffness.joints is not None}
        if stiffness.joints is not None:
            # "levels" is then the linear part of each joint; the laws and facets are added to it.
            out["joints"] = stiffness.joints.to_dict()
            out["joints"]["units"] = {"A_deg": "deg", "B_per_Nm": "1/(N*m)", "position_mm": "mm (inferior vertebra's "
                                      "axes, from the joint centre)", "stiffness_N_per_mm": "N/mm"}
        if tangent is not None:
            out["tangent_at_flexion_deg"] = args.tangent_at_flexion
            out["tangent_SI"] = tangent
        if blocks is not None:
            out["preload_levels_N"] = list(stiffness.preload_levels_N)
            out["levels_by_preload"] = {f"{p:g}": {lv: blocks[k, i].tolist() for i, lv in enumerate(LEVELS)}
                                        for k, p in enumerate(stiffness.preload_levels_N)}
        print(json.dumps(out, indent=1))
        return
    where = {"joint": "applied unchanged at the joint centres (the paper's choice)",
             "body-centre": "rigidly transferred from the upper vertebral body centres to the joint centres"}
    print(f"stiffness {name!r}: {stiffness.source}")
    if stiffness.notes:
        print(f"notes: {stiffness.notes}")
    if stiffness.joints is not None:
        from lumbarfdk.joints.laws import DIRECTIONS

        print("nonlinear joints: per level and direction theta_deg = A ln(1 + B M) (M in N*m); the matrices below "
              "are each joint's linear part (referred to the upper vertebral body centre and transferred to the "
              "joint centre; rotational block K_rt K_tt^-1 K_tr)")
        print("  level  " + "".join(f"{d:>24s}" for d in DIRECTIONS))
        for lv in LEVELS:
            laws = stiffness.joints.laws[lv]
            print(f"  {lv:6s} " + "".join(f"{f'A {laws[d].a_deg:.3g} B {laws[d].b_per_Nm:.3g}':>24s}" for d in DIRECTIONS))
        if stiffness.joints.facets is not None:
            print("  facets (right; left mirrored), inferior axes from the joint centre: "
                  + "; ".join(f"{lv} at [{', '.join(f'{1e3 * v:.1f}' for v in f.position_m)}] mm, "
                              f"{1e-3 * f.stiffness_N_per_m:.0f} N/mm, gap {1e3 * f.gap_m:.1f} mm"
                              for lv, f in stiffness.joints.facets.items()))
    else:
        print(f"reference: {reference}, {where[reference]}")
    print(f"order [{' '.join(COORDINATES)}] (x anterior, y superior, z right; +rz = extension); SI units:")
    for kind, unit in STIFFNESS_UNITS.items():
        print(f"  {kind}: {unit}")
    sets = [("", stiffness.matrices)] if blocks is None else [
        (f" at {p:g} N preload", blocks[k]) for k, p in enumerate(stiffness.preload_levels_N)]
    if blocks is not None:
        print(f"preload-dependent: blocks at {', '.join(f'{p:g}' for p in stiffness.preload_levels_N)} N "
              f"(nominal = {stiffness.preload_levels_N[-1]:g} N; bushing.preload_matrices interpolates)")
    if tangent is not None:
        sets.append((f" tangent of the whole joint at {args.tangent_at_flexion:g} deg flexion",
                     np.array([tangent[lv] for lv in LEVELS])))
    for label, mats in sets:
        for i, lv in enumerate(LEVELS):
            print(f"\n{lv}{label}")
            print("      " + "".join(f"{c:>13s}" for c in COORDINATES))
            for r, row in zip(COORDINATES, mats[i]):
                print(f"  {r:<4s}" + "".join(f"{v:13.6g}" for v in row))


# ------------------------------------------------------------------------------ passive-effect, mechanics-effect
def _print_table(rows_function, markdown, out):
    """Solve the rows of one of the README's option tables, print it as Markdown (and to ``out``)."""
    with c_stdout_to_stderr():
        rows = rows_function()
    text = markdown(rows)
    print(text, end="")
    if out:
        Path(out).write_text(text)


def cmd_passive_effect(args):
    from lumbarfdk.passive_effect import markdown, passive_effect_rows

    _print_table(passive_effect_rows, markdown, args.out)


def cmd_mechanics_effect(args):
    from lumbarfdk.mechanics_effect import markdown, mechanics_effect_rows

    _print_table(mechanics_effect_rows, markdown, args.out)


# ------------------------------------------------------------------------------ uncertainty
def cmd_uncertainty(args):
    from lumbarfdk.uncertainty.cli import run_command

    _apply_mechanics(args)
    _fill_solve_defaults(args)
    return run_command(args, posture_from_args(args), stiffness_from_args(args))


# ------------------------------------------------------------------------------ parser
COMPILED_HELP = ("(--method coupled) evaluate the path's derivatives as compiled C: the same solution; the fast "
                 "path's length kernels (compiled once per model and installed version), or with --reference the "
                 "reference's equilibrium Jacobian (once per formulation family); CC and LUMBARFDK_CFLAGS override "
                 "gcc -O1; cached in $LUMBARFDK_CACHE_DIR, else $XDG_CACHE_HOME/lumbarfdk or ~/.cache/lumbarfdk "
                 "(docs/performance.md gives the compile times)")
REFERENCE_HELP = ("(--method coupled) solve on the reference path: the flat SX NLP with IPOPT's L-BFGS Hessian, "
                  "instead of the default fast path (structured muscle-path kernels, exact Hessian); the same "
                  "solution within the solver's tolerance")
SOLVE_DEFAULTS = {"posture": "flexion_22", "stiffness": "coupled", "stiffness_file": None, "stiffness_reference": "joint",
                  "method": "coupled", "rule": "ratio-t", "t12l1": "locked"}
SOLVE_DESTS = tuple(SOLVE_DEFAULTS) + tuple(POSTURE_FLAGS) + ("load_at", "mass", "height")


def _fill_solve_defaults(args):
    for dest, default in SOLVE_DEFAULTS.items():
        if getattr(args, dest) is None:
            setattr(args, dest, default)


def _muscle_strength_opt(p):
    p.add_argument("--muscle-strength", choices=("source", "pcsa-90"), default=None,
                   help="maximal muscle forces: source (MyoTorso's; --mechanics paper) or pcsa-90 (the same "
                        "cross-sections at 90 N/cm^2, x1.83; --mechanics validated; docs/muscle_capacity.md)")


def solve_opts(p, defaults=True):
    """The posture, stiffness and method flags of `solve` (with defaults=False every default is
    None, filled by _fill_solve_defaults, so that a command can tell which were given)."""
    d = SOLVE_DEFAULTS if defaults else dict.fromkeys(SOLVE_DEFAULTS)
    p.add_argument("--posture", default=d["posture"])
    p.add_argument("--mechanics", default=None, choices=("paper", "validated"),
                   help="a named configuration (default paper: coupled matrices, ratio-t, constant IAP, T12-L1 locked; "
                        "validated: nonlinear-uncoupled joints, load-driven rule, IAP model moment, muscle strength pcsa-90; "
                        "lumbarfdk.mechanics); "
                        "--stiffness, --rule, --t12l1 and --iap-model override one piece")
    p.add_argument("--stiffness", default=d["stiffness"])
    p.add_argument("--stiffness-file", default=None)
    p.add_argument("--stiffness-reference", default=d["stiffness_reference"],
                   help="joint (default: matrices applied at the joint centres, as the paper) or body-centre "
                        "(rigidly transferred from the upper vertebral body centres)")
    p.add_argument("--method", default=d["method"], help="paper (nested loop), coupled (one NLP) or fixed-point")
    p.add_argument("--rule", default=d["rule"], choices=("ratio-t", "min-effort", "rhythm", "hybrid", "load-driven"),
                   help="how the overall angles are shared: ratio-t (the paper's Eq. 3, default), min-effort "
                        "(per-level rotations free, minimum muscle effort) rhythm (fixed per-level shares, "
                        "flexion from in vivo data: lumbarfdk/data/lumbar_rhythm.yaml), hybrid (ratio-t about the axes "
                        "with a non-zero total, min-effort about the others) or load-driven (ratio-t about the axes "
                        "whose motion the load drives, min-effort about the others); all but ratio-t: coupled method")
    p.add_argument("--t12l1", default=d["t12l1"], choices=("locked", "balanced"),
                   help="locked (the paper; its reaction is reported) or balanced (T12-L1 held at its angle, its "
                        "moments balanced by muscles and a T12-L1 bushing; coupled method)")
    p.add_argument("--l1s1-flexion", type=float, help="overall L1-S1 flexion, deg")
    p.add_argument("--t12l1-flexion", type=float, help="T12-L1 flexion, deg (locked)")
    p.add_argument("--hip-flexion", type=float, help="hip flexion = pelvis anterior tilt, deg (locked)")
    p.add_argument("--iap", type=float, help="intra-abdominal pressure force, N")
    p.add_argument("--hand-load", type=float, help="mass held in each hand, kg")
    p.add_argument("--lateral-bend", type=float, help="overall L1-S1 lateral bend, deg (+ toward the right)")
    p.add_argument("--axial-twist", type=float, help="overall L1-S1 axial twist, deg (+ front turning left)")
    p.add_argument("--trunk-flexion", type=float, help="thorax flexion from vertical, deg, shared between hip, L1-S1 "
                   "and T12-L1 by the lumbopelvic rhythm (Meng et al. 2015 Table 1); negative = extension")
    p.add_argument("--lumbar-angle", type=float, help="Wilke's lumbar angle T12-L1 + L1-S1, deg (hip by the rhythm, "
                   "or trunk minus lumbar with --trunk-flexion); negative = extension")
    p.add_argument("--load", type=float, help="mass held in the hands at --load-at, kg (total; the loaded arms reach to it)")
    p.add_argument("--load-at", default=None, help="X,Y of the held load, m, anterior and superior of the L5-S1 joint "
                   "centre in the global frame")
    p.add_argument("--one-hand", choices=("left", "right"), default=None, help="hold --load in one hand")
    p.add_argument("--iap-model", choices=("constant", "moment"), default=None,
                   help="constant (--iap, default) or moment (IAP from the L5-S1 moment, lumbarfdk.model.iap)")
    _muscle_strength_opt(p)
    p.add_argument("--mass", type=float, help="subject body mass, kg (anthropometric scaling)")
    p.add_argument("--height", type=float, help="subject height, m (anthropometric scaling)")


def build_parser():
    parser = argparse.ArgumentParser(prog="lumbarfdk", description="Force-dependent kinematics of the lumbar spine")
    sub = parser.add_subparsers(dest="command", required=True)

    def model_opts(p):
        p.add_argument("--passive", default="none", help="passive muscle force: none (default), source or thelen")
        p.add_argument("--model", default=None, help="a lumbar model in OpenSim's format (.osim; default: the "
                       "embedded MyoTorso-derived model); read with the opensim package")

    p = sub.add_parser("info", help="print the model: bodies, coordinates, muscles")
    model_opts(p)
    p.set_defaults(func=cmd_info)

    p = sub.add_parser("plot-model", help="draw the model at the solved pose of a posture (coupled FDK, coupled "
                       "stiffness) or, with --prescribed, the prescribed one (sagittal and frontal views)")
    p.add_argument("--posture", default="upright")
    p.add_argument("--prescribed", action="store_true",
                   help="draw the prescribed pose (the overall angles shared equally between levels) without solving")
    p.add_argument("--out", default="model.png")
    model_opts(p)
    p.set_defaults(func=cmd_plot_model)

    p = sub.add_parser("solve", help="solve one static posture with FDK (exit status 3 when not converged)")
    solve_opts(p, defaults=False)  # unset flags come from --mechanics (default paper), then SOLVE_DEFAULTS
    from lumbarfdk.scenarios.cli import add_solve_flags

    add_solve_flags(p)  # --fuse, --level-stiffness
    p.add_argument("--compiled", action="store_true", help=COMPILED_HELP)
    p.add_argument("--reference", action="store_true", help=REFERENCE_HELP)
    p.add_argument("--json", action="store_true")
    p.add_argument("--out", default=None, metavar="DIR", help="also write DIR/solution.json (as --json) and DIR/solution.png "
                   "(the plot-solution figure); with --batch a FILE.jsonl (the JSON lines) or FILE.csv (the table)")
    p.add_argument("--batch", default=None, metavar="FILE", help="solve every row of a CSV or YAML file in this process: "
                   "columns are solve flags (l1s1_flexion or l1s1-flexion; name labels a row), a column replaces the "
                   "flag given here; --json: one JSON line per row, streamed; exit 2 if a row had an error (the others "
                   "are solved), else 3 if one did not converge (docs/batch.md)")
    model_opts(p)
    p.set_defaults(func=cmd_solve, solve_parser=p)  # --batch types each cell with this parser's flags

    p = sub.add_parser("validate", help="in vivo validation: L4-L5 disc pressure of the Wilke et al. tasks")
    p.add_argument("--out", default="validation", help="output directory (must be new or empty)")
    p.add_argument("--mechanics", default=None, choices=("paper", "validated"),
                   help="a named configuration (lumbarfdk.mechanics); without it the catalogue's defaults: coupled, "
                        "ratio-t, IAP model moment; --stiffness, --rule and --iap-model override one piece")
    p.add_argument("--stiffness", default=None, help="a stiffness preset (default coupled)")
    p.add_argument("--method", default="coupled")
    p.add_argument("--rule", default=None, choices=("ratio-t", "min-effort", "rhythm", "hybrid", "load-driven"), help="default ratio-t")
    p.add_argument("--iap-model", default=None, choices=("constant", "moment"), help="default moment")
    _muscle_strength_opt(p)
    p.add_argument("--tasks", default=None, help="comma-separated task names (default: the whole catalogue)")
    p.add_argument("--compiled", action="store_true", help=COMPILED_HELP)
    p.add_argument("--reference", action="store_true", help=REFERENCE_HELP)
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("plot-solution", help="draw a solved pose: sagittal and frontal views, muscles coloured by "
                       "force, disc-frame compression and shear arrows (solves, or reads --from-json)")
    solve_opts(p, defaults=False)
    p.add_argument("--from-json", default=None, help="draw the solution in this file (from solve --json or "
                   "solve --out) instead of solving")
    p.add_argument("--out", default="solution.png", help="the figure (.png)")
    model_opts(p)
    p.set_defaults(func=cmd_plot_solution)

    p = sub.add_parser("strength", help="the largest moment the muscles can exert about each level in a direction "
                       "(one NLP at the posture's pose; exit status 3 when not converged)")
    from lumbarfdk.strength_cli import add_arguments as add_strength_arguments

    add_strength_arguments(p)
    solve_opts(p, defaults=False)
    model_opts(p)
    p.set_defaults(func=cmd_strength)

    p = sub.add_parser("stiffness", help="print the bushing stiffness matrices of a preset or file (SI, our axes)")
    p.add_argument("--preset", default=None, help="a stiffness preset (default coupled)")
    p.add_argument("--stiffness-file", default=None, help="a .yaml/.csv user stiffness file instead of a preset")
    p.add_argument("--stiffness-reference", default="joint", help="joint (default) or body-centre")
    p.add_argument("--tangent-at-flexion", type=float, default=None, metavar="DEG",
                   help="also print each joint's tangent stiffness (SI) with every level flexed by DEG (flexion +)")
    p.add_argument("--json", action="store_true")
    model_opts(p)
    p.set_defaults(func=cmd_stiffness)

    p = sub.add_parser("mechanics-effect", help="what each mechanics option (rule, T12-L1, matrix reference, preload) changes")
    p.add_argument("--out", default=None, help="also write the Markdown table to this file")
    p.set_defaults(func=cmd_mechanics_effect)

    p = sub.add_parser("passive-effect", help="L4-L5 compression with each passive muscle force option")
    p.add_argument("--out", default=None, help="also write the Markdown table to this file")
    p.set_defaults(func=cmd_passive_effect)

    p = sub.add_parser("uncertainty", conflict_handler="resolve",  # its --method replaces solve's
                       help="mean, SD and 95 % interval of every load and motion under uncertain stiffness, muscle "
                            "strength, IAP or any input (first order, Monte Carlo, Sobol); tornado and distribution figures")
    solve_opts(p, defaults=False)
    from lumbarfdk.uncertainty.cli import add_arguments as add_uncertainty_arguments

    add_uncertainty_arguments(p)
    p.set_defaults(func=cmd_uncertainty)

    # Experiments (run, reproduce, paper-table) and export (export, sensitivity).
    from lumbarfdk.experiments.cli import add_commands as add_experiment_commands

    add_experiment_commands(sub)
    from lumbarfdk.export_cli import add_commands as add_export_commands

    add_export_commands(sub)
    from lumbarfdk.opensim_io.cli import add_commands as add_opensim_commands

    add_opensim_commands(sub)
    from lumbarfdk.invitro.cli import add_commands as add_invitro_commands

    add_invitro_commands(sub)
    from lumbarfdk.scenarios.cli import add_commands as add_scenario_commands

    add_scenario_commands(sub, solve_opts, _scenario_inputs)

    from lumbarfdk.fit_cli import add_commands as add_fit_commands

    add_fit_commands(sub)
    return parser


def _scenario_inputs(args):
    """``lumbarfdk scenario``: the model, posture, stiffness, rule and T12-L1 mode of the solve flags."""
    _apply_mechanics(args)
    _fill_solve_defaults(args)
    model = _load_model(args)
    return model, posture_from_args(args), stiffness_from_args(args, model), args.rule, args.t12l1


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        status = args.func(args)
    except (UserError, ValueError, FileNotFoundError, KeyError) as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"lumbarfdk: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lumbarfdk: interrupted", file=sys.stderr)
        return 130
    return status if isinstance(status, int) else 0


if __name__ == "__main__":
    sys.exit(main())
