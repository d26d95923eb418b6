"""The structured fast path (issue 19): path kernels mapped over the segments, the NLP on them
with its chain-rule Jacobian and Lagrangian Hessian, and its IPOPT solver with the exact Hessian.

Independent checks: the SX reference model (the expanded path expressions and their SX
Jacobians, :class:`lumbarfdk.model.lumbar_model.LumbarModel`, :class:`FDKProblem`), central
finite differences of the kernels and of the new Jacobian, and the reference solver's solutions.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

import lumbarfdk
from lumbarfdk.fdk import solve, solver
from lumbarfdk.fdk.formulation import Formulation
from lumbarfdk.fdk.kernels import straight_kernel, wrap_kernel
from lumbarfdk.joints import Stiffness
from lumbarfdk.posture import Posture


@pytest.fixture(scope="module")
def model():
    return lumbarfdk.load_model()


@pytest.fixture(scope="module")
def terms(model):
    from lumbarfdk.fdk.fast_solver import structured_terms

    return structured_terms(model)


def random_pose(model, rng):
    lo, hi = model.coordinate_limits()
    return 0.5 * rng.uniform(lo, hi), rng.uniform(-0.1, 0.2), rng.uniform(-0.1, 0.3)


def test_the_segments_are_the_model_paths(terms):
    sm, _ = terms
    n = sm.paths.n_segments
    assert sum(n.values()) == 308 and n["straight"] == 276  # same-body segments are constants
    assert set(sm.paths.bodies) == {"torso", "sacrum", "lumbar1", "lumbar2", "lumbar3", "lumbar4", "lumbar5", "Abdomen"}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_lengths_and_muscle_forces_equal_the_reference(model, terms, seed):
    sm, _ = terms
    rng = np.random.default_rng(seed)
    x, t12l1, hip = random_pose(model, rng)
    a = rng.uniform(0.0, 1.0, model.n_muscles)
    l_ref = model.muscle_lengths(x, t12l1, hip)
    tau, force, l = (np.asarray(v).ravel() for v in sm.terms(x, a, t12l1, hip))
    assert np.max(np.abs(l - l_ref)) < 1e-12
    f_ref = a * np.asarray(model.muscles.active_force(l_ref)).ravel() + np.asarray(model.passive_tension(l_ref)).ravel()
    assert np.max(np.abs(force - f_ref)) < 1e-9
    arms = model.moment_arms(x, t12l1, hip)
    _, arms12, _, _ = model.f_t12l1_terms(x, t12l1, hip)
    scale = np.max(np.abs(arms.T @ f_ref))
    assert np.max(np.abs(tau[:30] - arms.T @ f_ref)) < 1e-10 * scale
    assert np.max(np.abs(tau[30:] - np.asarray(arms12).T @ f_ref)) < 1e-10 * scale


@pytest.mark.parametrize("kernel", [straight_kernel(), wrap_kernel("cylinder", "outside"), wrap_kernel("sphere", "outside")],
                         ids=lambda k: k.name())
def test_kernel_gradient_matches_finite_differences(kernel):
    """The kernels' AD gradient in the pose inputs against central differences at a wrapping
    configuration (a point on each side of a unit-radius geom at the origin)."""
    rng = np.random.default_rng(3)
    eye = np.eye(3).ravel(order="F")
    args = {n: np.zeros(kernel.size1_in(i)) for i, n in enumerate(kernel.name_in())}
    for n in args:
        if n.startswith("pose"):
            args[n] = np.r_[eye, 0.01 * rng.normal(size=3)]
    args["site_a"], args["site_b"] = np.array([2.0, 0.3, 0.1]), np.array([-2.0, 0.2, -0.1])
    if "radius" in args:
        args.update(radius=np.array([1.0]), geom_mat=np.eye(3).ravel(), site_side=np.array([0.0, 3.0, 0.0]))
    vals = [args[n] for n in kernel.name_in()]
    sym = [ca.SX.sym(n, v.size) for n, v in zip(kernel.name_in(), vals)]
    pose = ca.vertcat(*[s for s, n in zip(sym, kernel.name_in()) if n.startswith("pose")])
    grad = ca.Function("g", sym, [ca.gradient(kernel(*sym), pose)])
    g = np.asarray(grad(*vals)).ravel()
    assert np.linalg.norm(g) > 0.1
    f0 = np.concatenate([v for v, n in zip(vals, kernel.name_in()) if n.startswith("pose")])
    npose = f0.size

    def length(pv):
        out, i = [], 0
        for v, n in zip(vals, kernel.name_in()):
            if n.startswith("pose"):
                out.append(pv[i: i + v.size])
                i += v.size
            else:
                out.append(v)
        return float(kernel(*out))

    h = 1e-6
    fd = np.array([(length(f0 + h * e) - length(f0 - h * e)) / (2 * h) for e in np.eye(npose)])
    assert np.max(np.abs(fd - g)) < 1e-7


@pytest.fixture(scope="module")
def sagittal(model):
    from lumbarfdk.fdk.fast_solver import StructuredSolver

    s = solver(model, "coupled", structured=True)
    assert isinstance(s, StructuredSolver)
    posture, stiffness = Posture.preset("flexion_22"), Stiffness.preset("coupled")
    prob = s.problem(*Formulation().key(posture)[:3], stiffness=stiffness)
    return s, prob, s.fast_nlp(prob), prob.parameter_vector(stiffness, posture), prob.initial_guess(posture)


def test_constraints_and_jacobian_equal_the_reference(sagittal):
    _, prob, nlp, p, w0 = sagittal
    rng = np.random.default_rng(4)
    w = w0 + 0.01 * rng.normal(size=w0.size)
    g_ref = np.asarray(prob.g_function(w, p)).ravel()
    g, jac = nlp.jac_g(w, p)
    assert np.max(np.abs(np.asarray(g).ravel() - g_ref)) < 1e-10 * max(1.0, np.max(np.abs(g_ref)))
    j_ref = np.asarray(ca.DM(prob.jac_g_function(w, p)[1]).full())
    j = np.asarray(ca.DM(jac).full())
    assert np.max(np.abs(j - j_ref)) < 1e-10 * np.max(np.abs(j_ref))


def test_lagrangian_hessian_matches_differences_of_the_gradient(sagittal):
    """d/dw of grad_w(f + lam . g) by central differences of the (reference-checked) Jacobian."""
    _, prob, nlp, p, w0 = sagittal
    rng = np.random.default_rng(5)
    w = w0 + 0.01 * rng.normal(size=w0.size)
    lam = rng.normal(size=nlp.n_g)
    H = np.asarray(ca.DM(nlp.hess_lag(w, p, 1.0, lam)).full())
    H = H + np.triu(H, 1).T
    nf, nm = prob.n_free, prob.n_muscles

    def grad(v):
        df = np.zeros_like(v)
        df[nf: nf + nm] = 2 * v[nf: nf + nm]
        return df + np.asarray(ca.DM(nlp.jac_g(v, p)[1]).full()).T @ lam

    cols = list(range(nf)) + [nf + 5, nf + 150]
    h = 1e-6
    fd = np.column_stack([(grad(w + h * np.eye(w.size)[i]) - grad(w - h * np.eye(w.size)[i])) / (2 * h) for i in cols])
    assert np.max(np.abs(fd - H[:, cols])) < 1e-6 * np.max(np.abs(fd))
    assert np.allclose(np.diag(H)[nf: nf + nm], 2.0)  # the objective's; no a-a term in the constraints


@pytest.mark.parametrize("preset", ["coupled", "nonlinear"])
def test_solutions_equal_the_reference(model, preset):
    posture, stiffness = Posture.preset("flexion_22"), Stiffness.preset(preset)
    ref = solve(model, posture, stiffness, reference=True)
    fast = solve(model, posture, stiffness)  # the default path
    assert "structured" in fast.formulation and "structured" not in ref.formulation
    assert ref.converged and fast.converged, fast.message
    assert np.max(np.abs(fast.x - ref.x)) < 1e-6  # rad / m: IPOPT's tolerance on the scaled problem
    assert np.max(np.abs(fast.activations - ref.activations)) < 1e-4
    assert abs(fast.ratio_t["rz"] - ref.ratio_t["rz"]) < 1e-5


def test_validated_bend_and_a_fusion_equal_the_reference(model):
    """The 3-D formulation (a lateral bend under `--mechanics validated`: nonlinear-uncoupled
    joints with facets, the load-driven rule) and a fused level are on the fast path too."""
    bend = Posture.preset("upright").with_values(lateral_bend_deg=10.0)
    cases = [(bend, Stiffness.preset("nonlinear-uncoupled"), dict(rule="load-driven")),
             (Posture.preset("flexion_22"), Stiffness.preset("coupled"), dict(fuse=("L4-L5",)))]
    for posture, stiffness, kw in cases:
        ref = solve(model, posture, stiffness, reference=True, **kw)
        fast = solve(model, posture, stiffness, **kw)
        assert ref.converged and fast.converged, (kw, fast.message)
        assert np.max(np.abs(fast.x - ref.x)) < 1e-6, kw
        for level in ref.compression_N:
            assert fast.compression_N[level] == pytest.approx(ref.compression_N[level], rel=1e-5, abs=1e-3), (kw, level)


def test_the_fast_path_is_the_default_and_the_reference_one_flag_away(model):
    from lumbarfdk.fdk.coupled import CoupledSolver
    from lumbarfdk.fdk.fast_solver import StructuredSolver

    assert isinstance(solver(model, "coupled"), StructuredSolver)
    assert type(solver(model, "coupled", reference=True)) is CoupledSolver
    assert type(solver(model, "coupled", structured=False)) is CoupledSolver
    with pytest.raises(ValueError, match="choose one path"):
        solver(model, "coupled", structured=True, reference=True)
    assert type(solver(model, "paper")).__name__ == "PaperSolver"  # other methods have one path


def test_run_and_validate_solve_on_the_fast_path_unless_reference(model, tmp_path):
    """`run`/`reproduce` points and `validate`'s tasks take the default path; `--reference`
    puts `reference` in a point's spec (another id) and solves it on the reference path, with the
    same L4-L5 compression within the solver's tolerance."""
    import json

    from lumbarfdk.experiments import runner
    from lumbarfdk.fdk.coupled import CoupledSolver
    from lumbarfdk.fdk.fast_solver import StructuredSolver
    from lumbarfdk.validation import run

    config = {"name": "p", "method": "coupled", "posture": "flexion_22", "stiffness": "coupled"}
    points = {}
    for reference in (False, True):
        res = runner.run(config, tmp_path / str(reference), executor="serial", progress=False, figure=False,
                         reference=reference)
        (row,) = runner.read_csv(res.csv)
        points[reference] = json.loads((res.out / "points" / f"{row['point_id']}.json").read_text())
    fast, ref = points[False], points[True]
    assert "reference" not in fast["spec"] and ref["spec"]["reference"] is True
    assert "structured" in fast["solution"]["formulation"] and "structured" not in ref["solution"]["formulation"]
    assert fast["solution"]["compression_N"]["L4-L5"] == pytest.approx(ref["solution"]["compression_N"]["L4-L5"], rel=1e-6)
    run.task_solver(model, "coupled")
    run.task_solver(model, "coupled", reference=True)
    kinds = {key[3]: type(s) for key, (m, s) in run._TASK_SOLVERS.items() if m is model and not key[2]}
    assert kinds[False] is StructuredSolver and kinds[True] is CoupledSolver


def test_cli_reference_flag(capsys):
    from lumbarfdk.cli import build_parser, main

    for command in ("solve", "validate"):
        assert build_parser().parse_args([command, "--reference"]).reference is True
        assert build_parser().parse_args([command]).reference is False
    for command in ("run", "reproduce"):
        args = [command, "--out", "o", "--reference"] + (["x.yaml"] if command == "run" else [])
        assert build_parser().parse_args(args).reference is True
    assert main(["solve", "--reference", "--method", "paper"]) == 2
    assert "--reference: only --method coupled" in capsys.readouterr().err


def test_structured_needs_the_coupled_method(model):
    with pytest.raises(ValueError, match="structured=True"):
        solver(model, "paper", structured=True)


# ----------------------------------------------------------------------------- the compiled cache
def _small_functions():
    x = ca.SX.sym("x", 3)
    return [ca.Function("fast_cache_probe", [x], [ca.sin(x) * ca.sumsqr(x)])]


def _probe(directory, recipe="r" * 64):
    from lumbarfdk.fdk.fast_cache import cached_library

    f = cached_library(recipe, _small_functions, ["fast_cache_probe"], directory=directory, what="a test function")
    out = np.asarray(f["fast_cache_probe"]([0.1, 0.2, 0.3])).ravel()
    return out


EXPECTED = np.sin([0.1, 0.2, 0.3]) * 0.14


def test_cache_compiles_once_and_loads(tmp_path, capsys):
    assert np.allclose(_probe(tmp_path), EXPECTED, rtol=1e-14)
    assert "compiling" in capsys.readouterr().err
    assert np.allclose(_probe(tmp_path), EXPECTED, rtol=1e-14)
    assert "compiling" not in capsys.readouterr().err  # the second use loads it
    assert len(list(tmp_path.glob("*.so"))) == 1


def test_corrupt_or_stale_library_is_rebuilt_not_used(tmp_path, capsys):
    _probe(tmp_path)
    (lib,) = tmp_path.glob("*.so")
    lib.write_bytes(lib.read_bytes()[:1000])  # truncated: its bytes no longer match the record
    assert np.allclose(_probe(tmp_path), EXPECTED, rtol=1e-14)
    assert "compiling" in capsys.readouterr().err
    (record,) = tmp_path.glob("*.json")
    record.unlink()  # no record: not trusted, rebuilt
    assert np.allclose(_probe(tmp_path), EXPECTED, rtol=1e-14)
    assert "compiling" in capsys.readouterr().err
    _probe(tmp_path, recipe="s" * 64)  # another recipe (code, model or compiler): its own library
    assert len(list(tmp_path.glob("*.so"))) == 2


def _vm_probe(directory, recipe="v" * 64, built=None):
    from lumbarfdk.fdk.fast_cache import cached_functions

    def build():
        if built is not None:
            built.append(1)
        return _small_functions()

    f = cached_functions(recipe, build, ["fast_cache_probe"], directory=directory)
    return np.asarray(f["fast_cache_probe"]([0.1, 0.2, 0.3])).ravel()


def test_serialized_functions_are_built_once_and_a_corrupt_copy_is_rebuilt(tmp_path):
    """The virtual machine's copy of the fast path's functions (``cached_functions``): built on
    first use, loaded afterwards; a damaged file or a missing record is rebuilt, never loaded."""
    built = []
    assert np.allclose(_vm_probe(tmp_path, built=built), EXPECTED, rtol=1e-14) and built == [1]
    assert np.allclose(_vm_probe(tmp_path, built=built), EXPECTED, rtol=1e-14) and built == [1]  # loaded
    (path,) = tmp_path.glob("*.casadi")
    path.write_bytes(path.read_bytes()[:100])  # truncated: would crash or fail the deserializer
    assert np.allclose(_vm_probe(tmp_path, built=built), EXPECTED, rtol=1e-14) and built == [1, 1]
    (record,) = tmp_path.glob("*.json")
    record.unlink()
    assert np.allclose(_vm_probe(tmp_path, built=built), EXPECTED, rtol=1e-14) and built == [1, 1, 1]
    _vm_probe(tmp_path, recipe="w" * 64, built=built)  # another recipe: its own file
    assert len(list(tmp_path.glob("*.casadi"))) == 2 and not list(tmp_path.glob("*.tmp"))


def test_two_processes_serializing_at_once_share_one_file(tmp_path):
    import subprocess
    import sys

    root = str(__import__("pathlib").Path(__file__).parents[1])
    code = ("import sys; sys.path.insert(0, %r); import numpy as np; from tests.test_fast_path import _vm_probe, EXPECTED; "
            "b = []; assert np.allclose(_vm_probe(%r, built=b), EXPECTED, rtol=1e-14); print(len(b))") % (root, str(tmp_path))
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate() for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert sorted(o[0].strip() for o in outs) == ["0", "1"]  # the lock: one builds, the other waits and loads
    assert len(list(tmp_path.glob("*.casadi"))) == 1 and not list(tmp_path.glob("*.tmp"))


def test_two_processes_compiling_at_once_share_one_library(tmp_path):
    import subprocess
    import sys

    code = ("import sys; sys.path.insert(0, %r); import numpy as np; from tests.test_fast_path import _probe, EXPECTED; "
            "assert np.allclose(_probe(%r), EXPECTED, rtol=1e-14)") % (str(__import__("pathlib").Path(__file__).parents[1]),
                                                                      str(tmp_path))
    procs = [subprocess.Popen([sys.executable, "-c", code], stderr=subprocess.PIPE, text=True) for _ in range(2)]
    errs = [p.communicate()[1] for p in procs]
    assert all(p.returncode == 0 for p in procs), errs
    assert sum("compiling" in e for e in errs) == 1  # the lock: one compiles, the other waits and loads
    assert len(list(tmp_path.glob("*.so"))) == 1 and not list(tmp_path.glob("*.tmp"))
