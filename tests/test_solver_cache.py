"""The cold path derives nothing the cache holds: a process that finds the compiled equilibrium
Jacobian in the cache (``compiled=True``, ``lumbarfdk solve --compiled``) loads it, checks it
against differences of the residual, and derives no Jacobian of the muscle paths; a damaged
library is detected, rebuilt and never used; another model or version does not find it.

One compile at ``-O0`` into a private cache directory. The references are independent of the
cache: the virtual machine's Jacobian (``Equilibrium.jacobian``), central differences of the
residual, and the known VM solution of flexion_22 (tests/test_fdk.py).
"""

from __future__ import annotations

import contextlib
import io

import casadi as ca
import numpy as np
import pytest

from lumbarfdk.fdk import compiled, formulation as fm

L4L5_FLEXION_22_COUPLED_N = 916.158207  # VM coupled solve, flexion_22, coupled stiffness (tests/test_fdk.py)
SAGITTAL_HELD = tuple(int(i) for i in np.flatnonzero(~fm.free_mask(("rz",))))  # bend and twist


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    folder = tmp_path_factory.mktemp("lumbarfdk-cache")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("LUMBARFDK_CACHE_DIR", str(folder))
        mp.setenv("LUMBARFDK_CFLAGS", "-O0")
        mp.delenv("CC", raising=False)
        mp.delenv(compiled.CHECK_ENV, raising=False)
        yield folder


@pytest.fixture(scope="module")
def built(model, cache):
    """The sagittal locked library, compiled cold (and checked against the VM, as every new build)."""
    from lumbarfdk.fdk import get_equilibrium

    eq = get_equilibrium(model)
    compiled._LOADED.clear()
    with contextlib.redirect_stderr(io.StringIO()):
        f = compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    return eq, f


@pytest.fixture
def fresh_process(monkeypatch):
    """As a new process: nothing loaded or generated; deriving the VM's Jacobian fails the test."""
    from lumbarfdk.fdk import coupled
    from lumbarfdk.fdk.equilibrium import Equilibrium

    monkeypatch.setattr(compiled, "_LOADED", {})
    monkeypatch.setattr(compiled, "_SOURCES", {})
    monkeypatch.setattr(coupled, "_PROBLEMS", {})
    monkeypatch.setattr(Equilibrium, "jacobian", lambda *a, **k: pytest.fail("derived the VM's Jacobian"))


def values(f, args):
    return np.asarray(ca.DM(f(*args)).full())


def test_cached_library_is_checked_without_deriving_and_equals_the_vm(built, fresh_process):
    eq, f = built
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        again = compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    assert err.getvalue() == ""  # neither compiled nor reported damaged
    for args in compiled.random_points(eq.model, 2, seed=7):
        assert np.array_equal(values(again, args), values(f, args))


def test_the_cached_library_equals_the_vm_jacobian(built):
    eq, f = built
    vm = eq.jacobian(SAGITTAL_HELD, False)[0]
    for args in compiled.random_points(eq.model, 2, seed=11):
        j_c, j_vm = values(f, args), values(vm, args)
        assert np.max(np.abs(j_c - j_vm)) <= 1e-12 * np.max(np.abs(j_vm))


def test_differences_check_passes_the_library_and_fails_a_wrong_one(built):
    eq, f = built
    assert compiled.check_by_differences(f, eq, SAGITTAL_HELD, False) < 1e-8
    args = [ca.MX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(4)]
    for wrong in (f(*args) * (1 + 1e-5), f(*args) + ca.DM(ca.sparsify(ca.DM.ones(f.sparsity_out(0))))):
        with pytest.raises(RuntimeError, match="differs from differences of the residual"):
            compiled.check_by_differences(ca.Function("wrong", args, [wrong]), eq, SAGITTAL_HELD, False)


@pytest.fixture
def vm_solution(solutions):
    """The virtual machine's cold solve of flexion_22 (solved before fresh_process patches the VM away)."""
    return solutions["flexion_22", "coupled", "coupled"]


def test_a_cached_solve_equals_an_uncached_one(model, built, vm_solution, fresh_process):
    """The compiled solve in a 'new process' (its problem built afresh, the VM Jacobian not
    derivable) equals the VM solve and the known L4-L5 compression."""
    from lumbarfdk.joints import Stiffness
    from lumbarfdk.fdk.coupled import CoupledSolver
    from lumbarfdk.posture import Posture

    eq, _ = built
    sol = CoupledSolver(eq, compiled=True).solve(Posture.preset("flexion_22"), Stiffness.preset("coupled"))
    vm = vm_solution
    assert sol.converged and vm.converged
    assert sol.compression_N["L4-L5"] == pytest.approx(L4L5_FLEXION_22_COUPLED_N, rel=1e-6)
    np.testing.assert_allclose(sol.x, vm.x, atol=1e-8)


def test_a_damaged_library_is_detected_rebuilt_and_never_used(built, cache, tmp_path, monkeypatch):
    """A truncated library in a cache (a copy of the module's, at a path no library of this
    process was loaded from: the dynamic loader reuses a loaded path) is reported, deleted and
    rebuilt (the compile stubbed by the real compile's bytes), then checked and used."""
    eq, f = built
    copy = tmp_path / "cache"
    copy.mkdir()
    for entry in cache.iterdir():
        (copy / entry.name).write_bytes(entry.read_bytes())
    lib = next(copy.glob("*.so"))
    good = lib.read_bytes()
    lib.write_bytes(good[: len(good) // 3])
    rebuilt = []

    def compile_again(source, name, target, cc, flags, what=""):  # the real compile's result, without gcc
        rebuilt.append(target)
        target.write_bytes(good)
        return 0.0

    monkeypatch.setenv("LUMBARFDK_CACHE_DIR", str(copy))
    monkeypatch.setattr(compiled, "_LOADED", {})
    monkeypatch.setattr(compiled, "compile_library", compile_again)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        again = compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    assert "cannot be used" in err.getvalue() and str(lib) in err.getvalue()
    assert rebuilt == [lib] and lib.read_bytes() == good
    args = compiled.random_points(eq.model, 1, seed=3)[0]
    assert np.array_equal(values(again, args), values(f, args))
    # nothing else of the reference's library left (the fast path's own files start with fast-)
    assert sorted(p.suffix for p in copy.iterdir() if not p.name.startswith("fast-")) == [".recipe", ".so"]


def test_another_version_or_model_does_not_find_the_recipe(built, model, monkeypatch):
    from lumbarfdk.fdk import get_equilibrium
    from lumbarfdk.joints import Stiffness

    eq, _ = built
    cc, flags = compiled.compiler(), compiled.cflags()
    key = compiled.recipe(eq, SAGITTAL_HELD, False, cc, flags)
    nonlinear = get_equilibrium(model, Stiffness.preset("nonlinear").joints)  # another residual
    assert compiled.recipe(nonlinear, SAGITTAL_HELD, False, cc, flags) != key
    monkeypatch.setattr(compiled, "package_version", lambda: "0.0.0-another")
    assert compiled.recipe(eq, SAGITTAL_HELD, False, cc, flags) != key
    # ... so a process of that version regenerates the C (its fingerprint decides, not the recipe)
    generated, original = [], compiled._generated
    monkeypatch.setattr(compiled, "_LOADED", {})
    monkeypatch.setattr(compiled, "_generated", lambda *a: generated.append(a) or original(*a))
    with contextlib.redirect_stderr(io.StringIO()):
        compiled.equilibrium_jacobian(eq, SAGITTAL_HELD, False)
    assert len(generated) == 1
