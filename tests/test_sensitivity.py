"""Sensitivities of coupled FDK solutions (implicit function theorem on the KKT system)
against central finite differences of re-solves.

The finite differences use a separate coupled solver with a tight tolerance (IPOPT tol 1e-12),
warm started from the previous solve, and a relative step of 1e-3 (stiffness terms) or a small
absolute step (posture inputs); central differences, or a one-sided second-order formula at the
edge of an input's allowed range (no hand load at flexion_22). Agreement: |analytic - FD| <= 1 % of |FD| + a floor, the
floor being the change of the output over the FD step that the solves cannot resolve:
1e-6 N (compression), 1e-9 m (translations), 1e-8 rad (angles), divided by the step.

Default: per paper case (flexion_22 / flexion_45 x coupled / uncoupled) the representative
parameters L4-L5 k33, k44, k55, L2-L3 k33, L4-L5 k34 (a coupling term) and IAP, every output.
``LUMBARFDK_SLOW_TESTS=1``: every parameter of every case.
"""

from __future__ import annotations

import csv
import math
import os

import numpy as np
import pytest

from lumbarfdk.bushing import Stiffness
from lumbarfdk.fdk import get_equilibrium
from lumbarfdk.fdk.coupled import CoupledSolver
from lumbarfdk.posture import Posture
from lumbarfdk.sensitivity import OUTPUT_NAMES, ROW_FIELDS, SensitivityTable, stiffness_sensitivity

SLOW = os.environ.get("LUMBARFDK_SLOW_TESTS", "") not in ("", "0")
CASES = [(p, s) for p in ("flexion_22", "flexion_45") for s in ("coupled", "uncoupled")]
SUBSET = [("k33", "L4-L5"), ("k44", "L4-L5"), ("k55", "L4-L5"), ("k33", "L2-L3"), ("k34", "L4-L5"), ("iap", "")]
FLOOR_SI = {"N": 1e-6, "m": 1e-9, "rad": 1e-8}
POSTURE_FIELDS = {"l1s1_flexion": "l1s1_flexion_deg", "t12l1_flexion": "t12l1_flexion_deg",
                  "hip_flexion": "hip_flexion_deg", "iap": "iap_N", "hand_load": "hand_load_kg"}


@pytest.fixture(scope="module")
def tight(model):
    return CoupledSolver(get_equilibrium(model), ipopt_options={
        "ipopt.tol": 1e-12, "ipopt.constr_viol_tol": 1e-11, "ipopt.max_iter": 3000})


@pytest.fixture(scope="module")
def tables(model):
    return {case: stiffness_sensitivity(model, Posture.preset(case[0]), Stiffness.preset(case[1])) for case in CASES}


def _outputs_si(sol):
    x = sol.x
    i45 = 6 * 3
    return np.array([sol.compression_N["L4-L5"], x[i45 + 3], x[i45 + 4]] + [-x[6 * i + 2] for i in range(5)])


def _perturbed(posture, stiffness, name, level, delta_si):
    if level:
        value = stiffness.term(level, name)  # SI
        return posture, stiffness.with_terms({level: {name: value + delta_si}})
    field = POSTURE_FIELDS[name]
    scale = math.degrees(1.0) if field.endswith("_deg") else 1.0  # rad -> deg
    return posture.with_values(**{field: getattr(posture, field) + delta_si * scale}), stiffness


def _step_si(posture, stiffness, name, level):
    if level:
        v = stiffness.term(level, name)
        ref = v if v != 0 else Stiffness.preset("coupled").term(level, name)
        return 1e-3 * abs(ref)
    return {"l1s1_flexion": math.radians(0.01), "t12l1_flexion": math.radians(0.01), "hip_flexion": math.radians(0.01),
            "iap": 0.05, "hand_load": 0.005}[name]


def _check(table, tight, posture, stiffness, params):
    worst = []
    for name, level in params:
        h = _step_si(posture, stiffness, name, level)
        yp = _outputs_si(tight.solve(*_perturbed(posture, stiffness, name, level, +h)))
        try:
            minus = _perturbed(posture, stiffness, name, level, -h)
        except ValueError:  # at the edge of the allowed range (no hand load): one-sided, second order
            y2 = _outputs_si(tight.solve(*_perturbed(posture, stiffness, name, level, +2 * h)))
            y0 = _outputs_si(tight.solve(posture, stiffness))
            fd = (-3 * y0 + 4 * yp - y2) / (2 * h)
        else:
            fd = (yp - _outputs_si(tight.solve(*minus))) / (2 * h)
        for io, out in enumerate(OUTPUT_NAMES):
            row = next(r for r in table.rows if r["output"] == out and r["parameter"] == name and r["level"] == level)
            an = row["d_output_d_parameter_SI"]
            floor = FLOOR_SI[row["output_unit_SI"]] / h
            assert abs(an - fd[io]) <= 0.01 * abs(fd[io]) + floor, (
                f"{out} w.r.t. {level} {name}: analytic {an:.6g}, finite difference {fd[io]:.6g} ({row['unit']})")
            if abs(fd[io]) > 100 * floor:
                worst.append(abs(an - fd[io]) / abs(fd[io]))
    return max(worst) if worst else 0.0


@pytest.mark.parametrize("posture,stiffness", CASES)
def test_sensitivity_matches_finite_differences(tables, tight, posture, stiffness):
    table = tables[posture, stiffness]
    assert table.converged and table.kkt_residual < 1e-6
    assert table.n_active_bounds > 0  # activations at zero: the active set matters
    post, st = Posture.preset(posture), Stiffness.preset(stiffness)
    tight.solve(post, st)  # warm start at the nominal point
    if SLOW:
        params = list(dict.fromkeys((r["parameter"], r["level"]) for r in table.rows))
    else:
        params = SUBSET
    worst = _check(table, tight, post, st, params)
    assert worst < 1e-3  # in practice about 1e-6


def test_table_contents(tables):
    table = tables["flexion_22", "uncoupled"]
    params = list(dict.fromkeys((r["parameter"], r["level"]) for r in table.rows))
    # 6 diagonal + 5 coupling terms per level, 5 posture inputs.
    assert len(params) == 5 * 11 + 5
    assert len(table) == len(params) * len(OUTPUT_NAMES)
    assert set(table.rows[0]) == set(ROW_FIELDS)
    coupled = tables["flexion_22", "coupled"]
    keys = [(r["output"], r["parameter"], r["level"]) for r in coupled.rows]
    assert len(keys) == len(set(keys)) == len(table)  # the same 60 parameters, each once
    r = next(r for r in table.rows if r["output"] == "L4-L5 compression" and r["parameter"] == "k44" and r["level"] == "L4-L5")
    assert r["unit"] == "N per N/m" and r["published_unit"] == "N per kN/m"
    assert r["per_published_unit"] == pytest.approx(1e3 * r["d_output_d_parameter_SI"], rel=1e-15)
    r = next(r for r in table.rows if r["output"] == "L4-L5 flexion" and r["parameter"] == "k33" and r["level"] == "L4-L5")
    assert r["unit"] == "rad per N*m/rad" and r["published_unit"] == "deg per N*m/rad"
    assert r["per_published_unit"] == pytest.approx(math.degrees(r["d_output_d_parameter_SI"]), rel=1e-15)
    assert r["d_output_d_parameter_SI"] < 0  # a stiffer L4-L5 in flexion flexes less
    r = next(r for r in table.rows if r["output"] == "L4-L5 A-P translation" and r["parameter"] == "l1s1_flexion")
    assert r["published_unit"] == "mm per deg"
    assert r["per_published_unit"] == pytest.approx(1e3 * r["d_output_d_parameter_SI"] * math.pi / 180, rel=1e-15)
    # The flexion angles always add up to the overall flexion: their derivatives sum to zero
    # for stiffness terms and to one for the overall flexion.
    for name, level in params:
        s = sum(table.get(f"{lv} flexion", name, level) for lv in ("L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"))
        assert s == pytest.approx(1.0 if name == "l1s1_flexion" else 0.0, abs=1e-9)
    # Symmetric posture: sagittal outputs do not depend on the out-of-plane terms.
    assert abs(table.get("L4-L5 compression", "k11", "L4-L5")) < 1e-12
    assert abs(table.get("L4-L5 compression", "k66", "L4-L5", units="published")) < 1e-12
    with pytest.raises(ValueError, match="no row for output"):
        table.get("L4-L5 compression", "k77", "L4-L5")
    with pytest.raises(ValueError, match="units"):
        table.get("L4-L5 compression", "k33", "L4-L5", units="imperial")


def test_csv_and_markdown(tables, tmp_path):
    table = tables["flexion_45", "coupled"]
    path = table.to_csv(tmp_path / "s.csv")
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == len(table) and list(rows[0]) == list(ROW_FIELDS)
    assert float(rows[0]["d_output_d_parameter_SI"]) == table.rows[0]["d_output_d_parameter_SI"]
    assert [p.name for p in tmp_path.iterdir()] == ["s.csv"]
    md = table.to_markdown()
    assert "| parameter | level | per |" in md and "L4-L5 compression (N)" in md and "estimated coupling" not in md
    assert md.count("\n| k33 |") == 5
    long = table.to_markdown(layout="long", units="SI")
    assert long.count("\n| L4-L5 compression |") == len(table) // len(OUTPUT_NAMES)
    with pytest.raises(ValueError, match="layout"):
        table.to_markdown(layout="tall")
    with pytest.raises(ValueError, match="out = .*cannot write"):
        table.to_csv(tmp_path / "missing" / "s.csv")
    with pytest.raises(ValueError, match="is a folder"):
        table.to_csv(tmp_path)


def test_bad_input(model):
    with pytest.raises(ValueError, match="unknown posture"):
        stiffness_sensitivity(model, "bent", "coupled")
    with pytest.raises(ValueError, match="allowed values are a preset name"):
        stiffness_sensitivity(model, "flexion_22", "stiff")


def test_cli_sensitivity(tmp_path, capsys):
    from lumbarfdk.cli import main

    out = tmp_path / "sens.csv"
    assert main(["sensitivity", "--posture", "flexion_22", "--stiffness", "uncoupled", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "L4-L5 compression (N)" in printed and f"wrote {out}" in printed
    assert len(list(csv.DictReader(out.open()))) == 60 * 8
    assert main(["sensitivity", "--posture", "flexion_22", "--out", str(tmp_path / "no" / "s.csv")]) == 2
    assert "cannot write" in capsys.readouterr().err
    assert main(["sensitivity", "--posture", "squat"]) == 2
    assert "unknown posture" in capsys.readouterr().err
    assert main(["sensitivity", "--layout", "tall"]) == 2
    assert "--layout" in capsys.readouterr().err
