"""The compiled equilibrium Jacobian (``compiled=True``, ``lumbarfdk solve --compiled``).

One compile per module, at ``-O0`` (about 25 s on two cores; the product default -O1 takes
longer) into a temporary cache directory; every value is checked against the virtual
machine's Jacobian (``Equilibrium.jacobian``) or the known solution.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json

import casadi as ca
import numpy as np
import pytest

from lumbarfdk.fdk import compiled, formulation as fm

L4L5_FLEXION_22_COUPLED_N = 916.158207  # VM coupled solve, flexion_22, coupled stiffness (tests/test_fdk.py)
GENERATED = compiled._generated  # the module's own, restored between cases
SAGITTAL_HELD = tuple(int(i) for i in np.flatnonzero(~fm.free_mask(("rz",))))  # bend and twist


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """A private cache directory at -O0 for the whole module, and the first compile's stderr."""
    folder = tmp_path_factory.mktemp("lumbarfdk-cache")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("LUMBARFDK_CACHE_DIR", str(folder))
        mp.setenv("LUMBARFDK_CFLAGS", "-O0")
        mp.delenv("CC", raising=False)
        yield folder


@pytest.fixture(scope="module")
def first_build(model, cache):
    """The sagittal locked variant (the default coupled problem's), compiled cold."""
    from lumbarfdk.fdk import get_equilibrium

    eq = get_equilibrium(model)
    compiled._LOADED.clear()
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        f = compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    return eq, f, err.getvalue()


def test_first_build_compiles_into_the_cache_dir_and_says_so(first_build, cache):
    _, _, message = first_build
    libs = list(cache.glob("*.so"))
    assert len(libs) == 1 and len(libs[0].stem) == 64  # named by a sha256
    assert "compiling the equilibrium Jacobian of 20 free coordinates (one time, gcc -O0" in message
    assert str(libs[0]) in message
    assert "done in" in message
    recipes = list(cache.glob("*.recipe"))  # the recipe of the C names its library
    assert len(recipes) == 1 and recipes[0].read_text() == libs[0].name
    assert sorted(cache.iterdir()) == sorted(libs + recipes)  # no temporary files left


def test_compiled_jacobian_equals_the_virtual_machine(first_build):
    eq, f, _ = first_build
    vm = eq.jacobian(SAGITTAL_HELD, False)[0]
    assert f.sparsity_out(0) == vm.sparsity_out(0)
    assert [f.size_in(i) for i in range(4)] == [vm.size_in(i) for i in range(4)] == [(30, 1), (210, 1), (180, 1), (10, 1)]
    for args in compiled.random_points(eq.model, 3, seed=99):  # other points than the build's own check
        j_c, j_vm = (np.asarray(ca.DM(fn(*args)).nonzeros()) for fn in (f, vm))
        scale = np.max(np.abs(j_vm))
        assert np.max(np.abs(j_c - j_vm)) <= 1e-12 * scale
        # held coordinates (bend, twist) have zero columns: their entries are not read
        x = args[0].copy()
        x[list(SAGITTAL_HELD)] = 0.3
        assert np.array_equal(np.asarray(ca.DM(f(x, *args[1:])).nonzeros()), j_c)


def test_the_load_time_check_fails_loudly_on_a_wrong_library(first_build):
    eq, f, _ = first_build
    vm = eq.jacobian(SAGITTAL_HELD, False)[0]
    args = [ca.MX.sym(vm.name_in(i), vm.sparsity_in(i)) for i in range(4)]
    off = ca.Function("off", args, [f(*args) * (1 + 1e-7)])  # a wrong entry far above rounding
    assert compiled.check(f, vm, eq.model) < 1e-14
    with pytest.raises(RuntimeError, match="differs from the virtual machine's"):
        compiled.check(off, vm, eq.model)


def test_coupled_solve_with_compiled_jacobian_is_the_vm_solution(model, first_build, solutions):
    from lumbarfdk.bushing import Stiffness
    from lumbarfdk.fdk import solve, solver
    from lumbarfdk.posture import Posture

    vm = solutions["flexion_22", "coupled", "coupled"]
    sol = solve(model, Posture.preset("flexion_22"), Stiffness.preset("coupled"), method="coupled", compiled=True,
                reference=True)
    assert sol.converged and vm.converged
    assert sol.compression_N["L4-L5"] == pytest.approx(L4L5_FLEXION_22_COUPLED_N, rel=1e-6)
    assert sol.compression_N["L4-L5"] == pytest.approx(vm.compression_N["L4-L5"], rel=1e-6)
    np.testing.assert_allclose(sol.x, vm.x, atol=1e-8)
    # the solve did go through the compiled library: IPOPT's dg/dw calls it
    prob = solver(model, "coupled", compiled=True, reference=True).problem(("rz",))
    jw = prob._jac_g_w
    called = {jw.instruction_MX(i).which_function().name() for i in range(jw.n_instructions())
              if jw.instruction_id(i) == ca.OP_CALL}
    assert first_build[1].name() in called


def test_second_build_hits_the_cache(first_build, cache, monkeypatch):
    """A fresh process (nothing generated or loaded yet) finds the library by its recipe without
    generating the C; without the recipe file, by the fingerprint of the regenerated C. Neither
    compiles or prints anything."""
    eq, f, _ = first_build
    lib, index = next(cache.glob("*.so")), next(cache.glob("*.recipe"))
    stamp = lib.stat().st_mtime_ns
    monkeypatch.setattr(compiled, "compile_library", lambda *a, **k: pytest.fail("compiled again"))
    args = compiled.random_points(eq.model, 1, seed=5)[0]
    expected = np.asarray(ca.DM(f(*args)).nonzeros())
    for recorded in (True, False):
        monkeypatch.setattr(compiled, "_LOADED", {})
        monkeypatch.setattr(compiled, "_SOURCES", {})
        if recorded:
            monkeypatch.setattr(compiled, "_generated", lambda *a: pytest.fail("generated the C again"))
        else:
            monkeypatch.setattr(compiled, "_generated", GENERATED)
            index.unlink()
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            again = compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
        assert err.getvalue() == ""
        assert np.array_equal(np.asarray(ca.DM(again(*args)).nonzeros()), expected)
    assert lib.stat().st_mtime_ns == stamp and index.read_text() == lib.name and len(list(cache.iterdir())) == 2


@pytest.mark.parametrize("cc,expected", [("/nonexistent/bin/gcc", "needs a C compiler"),
                                         ("false", "compiling the equilibrium Jacobian failed")])
def test_missing_or_broken_compiler_is_a_clear_error(first_build, cache, monkeypatch, cc, expected):
    eq = first_build[0]
    monkeypatch.setattr(compiled, "_LOADED", {})
    monkeypatch.setenv("CC", cc)  # another compiler: another fingerprint, so a compile is needed
    before = sorted(p.name for p in cache.iterdir())
    with pytest.raises(compiled.CompileError, match=expected) as info:
        with contextlib.redirect_stderr(io.StringIO()):
            compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    assert "--compiled" in str(info.value) and "compiled=True" in str(info.value)
    assert sorted(p.name for p in cache.iterdir()) == before  # nothing half-written


def test_cli_and_validation_plumbing(model, capsys, tmp_path):
    from lumbarfdk.cli import build_parser, main
    from lumbarfdk.validation import run

    for command in ("solve", "validate"):
        assert build_parser().parse_args([command, "--compiled"]).compiled is True
        assert build_parser().parse_args([command]).compiled is False
    assert main(["solve", "--compiled", "--method", "paper"]) == 2
    assert "--compiled: only --method coupled" in capsys.readouterr().err
    assert main(["validate", "--compiled", "--method", "paper", "--out", str(tmp_path / "v")]) == 2
    assert "--compiled: only --method coupled" in capsys.readouterr().err
    run.task_solver(model, "coupled", compiled=True, reference=True)
    solvers = [s for key, (_, s) in run._TASK_SOLVERS.items() if key[2] and key[3]]  # (model, options, compiled, reference, joints)
    assert solvers and all(s.compiled for s in solvers)


def test_experiment_runner_solves_coupled_points_compiled(first_build, tmp_path):
    """``lumbarfdk run/reproduce --compiled``: the coupled points carry ``compiled`` in their
    spec (so in their id), are solved through the compiled library, and give the virtual
    machine's table."""
    from lumbarfdk.experiments import cli, runner

    for command in ("run", "reproduce"):
        parser = argparse.ArgumentParser()
        cli.add_commands(parser.add_subparsers())
        args = [command, "--out", "o", "--compiled"] + (["x.yaml"] if command == "run" else [])
        assert parser.parse_args(args).compiled is True
    config = {"name": "c", "method": "coupled", "posture": "flexion_22", "stiffness": "coupled",
              "sweeps": [{"label": "k33", "parameters": {"stiffness.L4-L5.k33": [500.0]}}]}
    tables = {}
    for flag in (False, True):
        res = runner.run(config, tmp_path / str(flag), executor="serial", progress=False, figure=False, compiled=flag,
                         reference=True)  # the reference path's compiled Jacobian (the fast path's: test_fast_path)
        rows = runner.read_csv(res.csv)
        assert [r["status"] for r in rows] == ["ok", "ok"]
        specs = [json.loads((res.out / "points" / f"{r['point_id']}.json").read_text())["spec"] for r in rows]
        assert all(s.get("compiled", False) is flag for s in specs)
        tables[flag] = rows
    for vm, c in zip(tables[False], tables[True]):
        assert vm["point_id"] != c["point_id"]
        assert float(c["L4-L5_compression_N"]) == pytest.approx(float(vm["L4-L5_compression_N"]), rel=1e-9)
