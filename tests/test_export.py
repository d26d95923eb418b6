"""Export: serialized CasADi functions round-trip exactly; generated C compiles with the
system compiler, loads with casadi.external (and from a C program through its header) and
matches in-process evaluation; manifest and README; bad input leaves nothing behind.

The C of every exported function is compiled once (module fixture) with
``LUMBARFDK_TEST_CFLAGS`` (default ``-O0``: about 50 s for all of them on two cores;
``-O1`` takes about 170 s, see ``benchmarks/bench_export.py`` for per-function times).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from lumbarfdk import export as ex
from lumbarfdk.fdk import get_equilibrium

CFLAGS = os.environ.get("LUMBARFDK_TEST_CFLAGS", "-O0").split()
HAVE_CC = shutil.which("gcc") is not None


@pytest.fixture(scope="module")
def built(model):
    funcs, extra = ex.build_functions(model, ex.WHAT)
    return {f.name: f for f in funcs}, extra


@pytest.fixture(scope="module")
def exported(model, tmp_path_factory):
    out = tmp_path_factory.mktemp("export") / "all"
    result = ex.export(model, out, what=ex.WHAT, formats=["casadi", "c"])
    return result


@pytest.fixture(scope="module")
def compiled(exported):
    if not HAVE_CC:
        pytest.skip("no gcc on PATH")
    times = ex.compile_c(exported.path, cflags=CFLAGS)
    return times


def _points(fn: ex.ExportedFunction, model, n=3, seed=0):
    """Random inputs of the right shapes and plausible magnitudes."""
    rng = np.random.default_rng(seed)
    lo, hi = model.coordinate_limits()
    pts = []
    for _ in range(n):
        x, a, k, p = ex._random_point(rng, lo, hi, model.n_muscles)
        args = []
        for port in fn.inputs:
            if port.name == "x_coordinates_SI":
                args.append(x)
            elif port.name == "a_activation":
                args.append(a)
            elif port.name == "k_stiffness_SI":
                args.append(k)
            elif port.name == "p_posture":
                args.append(p)
            elif port.name == "w_decision":
                prob = ex._nlp_problem(model, ("rz",))
                args.append(ex._interior_point(prob.lower, prob.upper, rng))
            elif port.name == "p_nlp_parameters":
                args.append(ex._nlp_test_parameters(rng, 1))
            else:  # pragma: no cover
                raise AssertionError(port.name)
        pts.append(args)
    return pts


def _dense(v):
    return np.asarray(ca.DM(v).full())


def _close(a, b, rtol=1e-12):
    """|a - b| <= rtol * max(1, max|b|) elementwise (relative to the output's scale)."""
    a, b = _dense(a), _dense(b)
    assert a.shape == b.shape
    scale = max(1.0, float(np.max(np.abs(b))) if b.size else 1.0)
    err = float(np.max(np.abs(a - b))) if b.size else 0.0
    assert err <= rtol * scale, f"max abs difference {err:.3g} > {rtol:g} * {scale:.3g}"


# --------------------------------------------------------------------------- manifest / files
def test_manifest_and_readme(exported, model):
    root = exported.path
    manifest = json.loads((root / "manifest.json").read_text())
    names = [f["name"] for f in manifest["functions"]]
    assert names == list(ex.FUNCTION_NAMES)
    layouts = manifest["layouts"]
    for f in manifest["functions"]:
        assert (root / f["files"]["casadi"]).exists()
        assert (root / f["files"]["c"]["source"]).exists() and (root / f["files"]["c"]["header"]).exists()
        for port in f["inputs"] + f["outputs"]:
            assert port["unit"] and port["description"]
            if "layout" in port:
                assert len(layouts[port["layout"]]) == port["shape"][0], port["name"]
                assert all(e["unit"] for e in layouts[port["layout"]])
            if "rows" in port:
                assert len(layouts[port["rows"]]) == port["shape"][0]
                assert len(layouts[port["columns"]]) == port["shape"][1]
    res = next(f for f in manifest["functions"] if f["name"] == "equilibrium_residual")
    assert [p["name"] for p in res["inputs"]] == ["x_coordinates_SI", "a_activation", "k_stiffness_SI", "p_posture"]
    assert layouts["x_coordinates_SI"][2] == {"name": "L1-L2_rz", "unit": "rad"}
    assert layouts["x_coordinates_SI"][3] == {"name": "L1-L2_tx", "unit": "m"}
    assert layouts["k_stiffness_SI"][36 * 3 + 6 * 3 + 3]["name"] == "L4-L5_k44"
    assert layouts["k_stiffness_SI"][36 * 3 + 6 * 3 + 3]["unit"] == "N/m"
    w = layouts["w_decision"]
    assert len(w) == ex._nlp_problem(model, ("rz",)).lower.size
    assert {e["unit"] for e in w} >= {"rad", "mm", "1 (0..1)"}
    assert any(s["name"] == "fdk_nlp_hess_lag" for s in manifest["skipped"])
    readme = (root / "README.md").read_text()
    for needle in ("casadi.Function.load", "casadi.external", "_work(", "_checkout()", "MATLAB",
                   "Function.load('casadi/", "x_coordinates_SI", "k_stiffness_SI", "p_posture", "N*m/rad"):
        assert needle in readme, needle
    # No temporary folder left next to the export.
    assert [p.name for p in root.parent.iterdir()] == [root.name]


def test_function_names_and_io(exported):
    for name in ex.FUNCTION_NAMES:
        f = ex.load_exported(exported.path, name, "casadi")
        assert f.name() == name
    f = ex.load_exported(exported.path, "disc_loads", "casadi")
    assert f.name_in() == ["x_coordinates_SI", "k_stiffness_SI"]
    assert f.name_out() == ["bushing_force_SI", "compression_N", "shear_ap_N", "shear_lateral_N",
                            "compression_inferior_axis_N", "shear_AP_N", "shear_ML_N"]


def test_disc_loads_match_the_solution(exported, solutions):
    """The exported disc loads give the solver's reported disc-frame loads at a solved pose."""
    from lumbarfdk.bushing import Stiffness

    st = Stiffness.preset("coupled")
    sol = solutions["flexion_45", "coupled", "coupled"]  # solve(model, flexion_45, coupled), cold
    f = ex.load_exported(exported.path, "disc_loads", "casadi")
    out = [np.asarray(v).ravel() for v in f(sol.x, st.parameter_vector())]
    for arr, key in zip(out[1:5], ("compression_N", "shear_ap_N", "shear_lateral_N", "compression_inferior_axis_N")):
        np.testing.assert_allclose(arr, list(getattr(sol, key).values()), rtol=0, atol=1e-9)


# --------------------------------------------------------------------------- numerics
def test_casadi_roundtrip_exact(exported, built, model):
    funcs, _ = built
    for name, fn in funcs.items():
        loaded = ex.load_exported(exported.path, name, "casadi")
        for args in _points(fn, model, n=2):
            for a, b in zip(loaded.call(args), fn.casadi_function.call(args)):
                assert np.array_equal(_dense(a), _dense(b)), name


def test_implementations_agree(built, model):
    """The C graph of each function gives the .casadi graph's numbers (to 1e-12)."""
    funcs, _ = built
    for name, fn in funcs.items():
        if fn.c_function is fn.casadi_function:
            continue
        for args in _points(fn, model, n=2, seed=1):
            for a, b in zip(fn.c_function.call(args), fn.casadi_function.call(args)):
                _close(a, b)


def test_expanded_casadi_graphs_agree(model):
    """expand_casadi: the expanded SX x-Jacobians equal the MX loops the C uses."""
    funcs, _ = ex.build_functions(model, ["equilibrium_residual_jac_x", "fdk_nlp_jac_g"], expand_casadi=True)
    for fn in funcs:
        assert fn.casadi_function.class_name() == "SXFunction" and fn.c_function.class_name() == "MXFunction"
        assert fn.casadi_function.sparsity_out(0) == fn.c_function.sparsity_out(0)
        for args in _points(fn, model, n=2, seed=6):
            _close(fn.c_function.call(args)[0], fn.casadi_function.call(args)[0])


def test_against_package_functions(built, model):
    """Exported functions equal the package's own in-process graphs."""
    funcs, extra = built
    eq = get_equilibrium(model)
    rng = np.random.default_rng(5)
    lo, hi = model.coordinate_limits()
    for _ in range(3):
        x, a, k, p = ex._random_point(rng, lo, hi, model.n_muscles)
        pe = np.concatenate([p, np.zeros(ex.N_HELD)])  # the solver's posture vector: nothing held at a position
        _close(funcs["equilibrium_residual"].casadi_function(x, a, k, p), eq.residual(x, a, k, pe))
        _close(funcs["muscle_lengths"].casadi_function(x, p), model.f_lengths(x, p[0], p[1]))
        _close(funcs["muscle_moment_arms"].c_function(x, p), model.f_moment_arms(x, p[0], p[1]))
        # Jacobians against CasADi's own differentiation of the package residual.
        xs, as_, ks, ps = eq.x, eq.a, eq.k, eq.p
        r = eq.expressions["residual"]
        jac_k = ca.Function("jk", [xs, as_, ks, ps], [ca.jacobian(r, ks)])
        _close(funcs["equilibrium_residual_jac_k"].casadi_function(x, a, k, p), jac_k(x, a, k, pe))
        # x-Jacobian: central differences of the package residual (a loose, independent check).
        J = _dense(funcs["equilibrium_residual_jac_x"].casadi_function(x, a, k, p))
        h = 1e-6
        for j in (2, 3, 16, 22):
            e = np.zeros(30)
            e[j] = h
            fd = (_dense(eq.residual(x + e, a, k, pe)) - _dense(eq.residual(x - e, a, k, pe))).ravel() / (2 * h)
            assert np.allclose(J[:, j], fd, rtol=1e-5, atol=1e-4 * np.abs(J).max())
        # disc loads: -K x and its components.
        tau_b, _, _, _, comp, shear, shear_ml = funcs["disc_loads"].casadi_function(x, k)
        K = k.reshape(5, 6, 6)
        ref = -np.einsum("lij,lj->li", K, x.reshape(5, 6))
        assert np.allclose(_dense(tau_b).reshape(5, 6), ref, rtol=1e-14, atol=1e-9)
        assert np.allclose(_dense(comp).ravel(), ref[:, 4]) and np.allclose(_dense(shear).ravel(), ref[:, 3])
        assert np.allclose(_dense(shear_ml).ravel(), ref[:, 5])
    # The NLP functions against the solver's own problem (its f, g and CasADi's Jacobian of g,
    # which IPOPT calls; the export builds its jac g separately on the compact residual).
    prob = ex._nlp_problem(model, ("rz",))
    jac_g = prob.ipopt().get_function("nlp_jac_g")
    for args in _points(funcs["fdk_nlp_g"], model, n=2, seed=3):
        f_ref, g_ref = prob.nlp_function(*args)
        _close(funcs["fdk_nlp_f"].c_function(*args), f_ref)
        _close(funcs["fdk_nlp_g"].c_function(*args), g_ref)
        _close(funcs["fdk_nlp_jac_g"].c_function(*args), jac_g(*args)[1])
        assert funcs["fdk_nlp_jac_g"].c_function.sparsity_out(0) == jac_g.sparsity_out(1)


@pytest.mark.skipif(not HAVE_CC, reason="no gcc on PATH")
def test_c_compiles_loads_and_matches(exported, compiled, built, model):
    funcs, _ = built
    assert set(compiled) == set(ex.FUNCTION_NAMES)
    for name, fn in funcs.items():
        ext = ex.load_exported(exported.path, name, "c")
        assert ext.name_in() == fn.c_function.name_in() and ext.name_out() == fn.c_function.name_out()
        for args in _points(fn, model, n=3, seed=2):
            for a, b in zip(ext.call(args), fn.c_function.call(args)):
                _close(a, b)  # relative to the output's scale (absolute below 1)


@pytest.mark.skipif(not HAVE_CC, reason="no gcc on PATH")
def test_c_program_through_header(exported, compiled, built, model, tmp_path):
    """A C program calls equilibrium_residual through its header and the casadi C API."""
    fn = built[0]["equilibrium_residual"]
    x, a, k, p = _points(fn, model, n=1, seed=4)[0]
    (tmp_path / "in.txt").write_text(" ".join(repr(float(v)) for v in np.concatenate([x, a, k, p])))
    src = tmp_path / "main.c"
    src.write_text(r"""
#include <stdio.h>
#include <stdlib.h>
#include "equilibrium_residual.h"
int main(void) {
  casadi_int n_arg, n_res, n_iw, n_w;
  if (equilibrium_residual_work(&n_arg, &n_res, &n_iw, &n_w)) return 1;
  const casadi_real **arg = malloc(n_arg * sizeof *arg);
  casadi_real **res = malloc(n_res * sizeof *res);
  casadi_int *iw = malloc((n_iw + 1) * sizeof *iw);
  casadi_real *w = malloc((n_w + 1) * sizeof *w);
  static casadi_real in[30 + 210 + 180 + 4], out[30];
  FILE *f = fopen("in.txt", "r");
  for (int i = 0; i < 424; i++) if (fscanf(f, "%lf", &in[i]) != 1) return 2;
  fclose(f);
  arg[0] = in; arg[1] = in + 30; arg[2] = in + 240; arg[3] = in + 420;
  res[0] = out;
  int mem = equilibrium_residual_checkout();
  int flag = equilibrium_residual(arg, res, iw, w, mem);
  equilibrium_residual_release(mem);
  for (int i = 0; i < 30; i++) printf("%.17g\n", out[i]);
  return flag;
}
""")
    cdir = exported.path / "c"
    exe = tmp_path / "main"
    subprocess.run(["gcc", "-O1", str(src), f"-I{cdir}", str(cdir / "equilibrium_residual.so"),
                    f"-Wl,-rpath,{cdir}", "-lm", "-o", str(exe)], check=True)
    proc = subprocess.run([str(exe)], cwd=tmp_path, capture_output=True, text=True, check=True)
    got = np.array([float(v) for v in proc.stdout.split()])
    _close(got.reshape(-1, 1), fn.c_function(x, a, k, p))


def test_nlpsol_export_roundtrip(model, tmp_path):
    """The serialized nlpsol loads and solves the paper case like the package does."""
    from lumbarfdk.bushing import Stiffness
    from lumbarfdk.fdk import formulation as fm
    from lumbarfdk.fdk.equilibrium import Equilibrium
    from lumbarfdk.posture import Posture

    out = tmp_path / "nlp"
    res = ex.export(model, out, what=["fdk_nlp_f"], formats=["casadi"], include_nlpsol=True)
    assert ex.NLPSOL_NAME in res.functions
    S = ca.Function.load(str(out / "casadi" / f"{ex.NLPSOL_NAME}.casadi"))
    manifest = json.loads((out / "manifest.json").read_text())
    lay = manifest["layouts"]["w_decision"]
    lbx = np.array([-np.inf if e["lower"] is None else e["lower"] for e in lay])
    ubx = np.array([np.inf if e["upper"] is None else e["upper"] for e in lay])
    prob = ex._nlp_problem(model, ("rz",))
    assert np.array_equal(lbx, prob.lower) and np.array_equal(ubx, prob.upper)
    post, st = Posture.preset("flexion_22"), Stiffness.preset("uncoupled")
    p = np.concatenate([st.parameter_vector(), Equilibrium.posture_vector(post), fm.targets(post, ("rz",))])
    free, scale = prob.free, prob.scale
    w0 = np.concatenate([fm.initial_coordinates(post, ("rz",))[free] / scale, 0.05 * np.ones(model.n_muscles), [0.1]])
    a = S(x0=w0, p=p, lbx=lbx, ubx=ubx, lbg=0, ubg=0)
    b = prob.ipopt()(x0=w0, p=p, lbx=lbx, ubx=ubx, lbg=0, ubg=0)
    assert S.stats()["success"]
    assert np.allclose(_dense(a["x"]), _dense(b["x"]), rtol=1e-8, atol=1e-8)


# --------------------------------------------------------------------------- bad input
def test_bad_input_clear_errors(model, tmp_path):
    with pytest.raises(ValueError, match=r"what = 'bogus'.*allowed groups.*residual.*functions"):
        ex.export(model, tmp_path / "a", what=["residual", "bogus"])
    with pytest.raises(ValueError, match=r"format = 'fortran'.*allowed values.*casadi.*c"):
        ex.export(model, tmp_path / "a", what="residual", formats=["fortran"])
    with pytest.raises(ValueError, match="compile: needs format 'c'"):
        ex.export(model, tmp_path / "a", what="residual", formats="casadi", compile=True)
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    with pytest.raises(ValueError, match="out = .*exists and is not a folder"):
        ex.export(model, a_file, what="disc_loads")
    with pytest.raises(ValueError, match="out = .*cannot write"):
        ex.export(model, a_file / "sub" / "dir", what="disc_loads")
    busy = tmp_path / "busy"
    busy.mkdir()
    (busy / "keep.txt").write_text("keep")
    with pytest.raises(ValueError, match="not empty"):
        ex.export(model, busy, what="disc_loads")
    assert (busy / "keep.txt").read_text() == "keep"
    with pytest.raises(ValueError, match="nlp_axes"):
        ex.export(model, tmp_path / "b", what="fdk_nlp", nlp_axes=("rx",))
    # Nothing written by any of the failures.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["busy", "file.txt"]


def test_failure_leaves_nothing(model, tmp_path, monkeypatch):
    def boom(*args, **kwargs):
        raise OSError("disk full (simulated)")

    monkeypatch.setattr(ex, "_readme", boom)
    with pytest.raises(OSError, match="simulated"):
        ex.export(model, tmp_path / "deep" / "out", what="disc_loads", formats=["casadi", "c"])
    assert list(tmp_path.iterdir()) == []  # neither the export, nor its temp folder, nor the created parents


def test_overwrite_replaces(model, tmp_path):
    out = tmp_path / "o"
    ex.export(model, out, what="disc_loads")
    (out / "stale.txt").write_text("old")
    ex.export(model, out, what="muscle_lengths", formats="c", overwrite=True)
    assert not (out / "stale.txt").exists() and (out / "c" / "muscle_lengths.c").exists()
    assert not (out / "casadi").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o"]


@pytest.mark.skipif(not HAVE_CC, reason="no gcc on PATH")
def test_cli_export(tmp_path, capsys):
    from lumbarfdk.cli import main

    out = tmp_path / "cli"
    assert main(["export", "--out", str(out), "--what", "disc_loads", "equilibrium_residual_jac_k",
                 "--format", "casadi", "c", "--compile"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert [f["name"] for f in manifest["functions"]] == ["equilibrium_residual_jac_k", "disc_loads"]
    f = ca.external("disc_loads", str(out / "c" / "disc_loads.so"))
    x, k = np.linspace(-0.01, 0.01, 30), np.arange(180.0)
    g = ca.Function.load(str(out / "casadi" / "disc_loads.casadi"))
    for u, v in zip(f(x, k), g(x, k)):
        _close(u, v)
    assert manifest["functions"][1]["c_compile"]["seconds"] >= 0
    capsys.readouterr()
    assert main(["export", "--out", str(tmp_path / "x"), "--what", "nope"]) == 2
    err = capsys.readouterr().err
    assert "--what" in err and "'nope'" in err and "allowed groups" in err
    assert main(["export", "--out", str(tmp_path / "x"), "--format", "pdf"]) == 2
    assert "allowed values" in capsys.readouterr().err
    assert main(["export", "--out", str(out), "--what", "disc_loads"]) == 2  # not empty
    assert "not empty" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
