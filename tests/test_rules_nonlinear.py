"""The ``rhythm`` rule and the nonlinear joints inside the full model (issue 17, sections 1 and 3).

Independent sources: the rhythm weights are checked against the five in vivo numbers they come
from (Ignasiak et al. 2017, the project's copy of the data) and the solution against its own
definition (each level's share of the total); the 45 deg per-level flexion against Wu et al.
2014 (the paper's in vivo values, not used to derive anything); the disc load against a free
body of the joint (disc force = joint force minus the facets' share).
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from lumbarfdk.fdk import solve
from lumbarfdk.fdk.formulation import RULES, rhythm_weights
from lumbarfdk.joints import LEVELS, Stiffness
from lumbarfdk.posture import Posture


def test_rhythm_weights_are_the_in_vivo_shares():
    from importlib import resources

    kin = yaml.safe_load(resources.files("lumbarfdk.data").joinpath("invivo/kinematics.yaml").read_text())
    young = [r for r in kin["rows"] if r.get("study") == "ignasiak2017" and r.get("cohort") == "young"
             and r.get("level") in LEVELS]
    flex = np.array([r["value"] for r in young], float)
    assert flex.tolist() == [8.1, 7.5, 8.4, 9.5, 13.5]
    w = rhythm_weights()
    np.testing.assert_allclose(w["rz"], flex / flex.sum(), atol=1e-6)
    for ax in ("rx", "ry", "rz"):
        assert w[ax].sum() == pytest.approx(1.0, abs=1e-5) and np.all(w[ax] > 0)
    assert "rhythm" in RULES


@pytest.mark.parametrize("preset", ["coupled", "nonlinear-uncoupled"])
def test_rhythm_solution_takes_the_prescribed_shares(model, preset):
    posture = Posture.preset("flexion_22")
    sol = solve(model, posture, Stiffness.preset(preset), rule="rhythm")
    assert sol.converged, sol.message
    flex = np.array([sol.flexion_deg[lv] for lv in LEVELS])
    np.testing.assert_allclose(flex, rhythm_weights()["rz"] * posture.l1s1_flexion_deg, atol=1e-4)
    assert sol.checks["equilibrium_max_N_or_Nm"] < 1e-2


def test_nonlinear_uncoupled_is_the_laws_on_the_translational_diagonal():
    full, unc = Stiffness.preset("nonlinear"), Stiffness.preset("nonlinear-uncoupled")
    assert unc.joints.fingerprint == full.joints.fingerprint
    for lv in LEVELS:
        K = unc.matrix(lv)
        np.testing.assert_array_equal(K, np.diag(np.diag(K)))
        np.testing.assert_array_equal(np.diag(K)[:3], 0.0)
        np.testing.assert_array_equal(np.diag(K)[3:], np.diag(full.matrix(lv))[3:])


WU2014_45 = {"L2-L3": (3.4, 5.0), "L4-L5": (6.2, 4.6), "L5-S1": (6.3, 1.6)}  # paper Fig. 7, deg, mean and SD


def _check_wu2014(flex):
    """L2-L3 and L4-L5 within Wu et al. 2014's SD; L5-S1 within 2 SD (since the laws were fitted to all
    five in vitro studies it is 7.98 deg, 0.08 deg beyond 1 SD: the strict xfail below states it)."""
    for lv in ("L2-L3", "L4-L5"):
        mean, sd = WU2014_45[lv]
        assert abs(flex[lv] - mean) <= sd, (lv, flex[lv])
    mean, sd = WU2014_45["L5-S1"]
    assert abs(flex["L5-S1"] - mean) <= 2 * sd, ("L5-S1", flex["L5-S1"])


@pytest.mark.xfail(strict=True, reason=(
    "not met since the laws were fitted to all five in vitro studies (Yamamoto 1989 included, whose L5-S1 "
    "flexion-extension range is 13.6 deg at 2.5 N*m): L5-S1 flexes 7.98 deg at the paper's 45 deg against "
    "Wu et al. 2014's 6.3 +- 1.6 (7.8 deg with the previous laws); nothing is tuned to the in vivo data"))
def test_nonlinear_45_deg_l5s1_within_wu2014_sd(model):
    sol = solve(model, Posture.preset("flexion_45"), Stiffness.preset("nonlinear-uncoupled"))
    assert sol.converged, sol.message
    mean, sd = WU2014_45["L5-S1"]
    assert abs(sol.flexion_deg["L5-S1"] - mean) <= sd, sol.flexion_deg


def test_nonlinear_ratio_t_flexes_caudally_at_45_deg_as_in_vivo(model):
    """With the laws and no coupling, the paper's own rule gives the largest flexion caudally and
    the levels Wu et al. 2014 measured near it (paper Fig. 7: L2-L3 3.4 +- 5.0, L4-L5 6.2 +- 4.6,
    L5-S1 6.3 +- 1.6 deg; :func:`_check_wu2014`); the linear coupled preset does not (L5-S1 0.5 deg)."""
    sol = solve(model, Posture.preset("flexion_45"), Stiffness.preset("nonlinear-uncoupled"))
    assert sol.converged, sol.message
    flex = sol.flexion_deg
    assert max(flex, key=flex.get) == "L5-S1" and min(flex.values()) > 0  # no S shape
    _check_wu2014(flex)
    linear = solve(model, Posture.preset("flexion_45"), Stiffness.preset("coupled"))
    assert abs(linear.flexion_deg["L5-S1"] - 6.3) > 1.6  # the linear matrices miss it (the starting point)


def test_disc_load_is_the_joint_force_minus_the_facets(model):
    """Free body of one joint: the facet forces recomputed here in numpy from the facet record of
    ``joint_laws.yaml`` and the solved coordinates (contact point ``t + Rz Rx Ry r``, approach along
    the normal, ``k eps ramp``), and the disc compression equal to the joint's minus the facets'
    share along the disc normal (their force ``F n`` acts on the translations)."""
    from importlib import resources

    doc = yaml.safe_load(resources.files("lumbarfdk.data").joinpath("joint_laws.yaml").read_text())
    sol = solve(model, Posture.preset("flexion_45"), Stiffness.preset("nonlinear"))
    assert sol.converged, sol.message

    def rot(axis, a):
        c, s_ = np.cos(a), np.sin(a)
        return {"x": np.array([[1, 0, 0], [0, c, -s_], [0, s_, c]]), "y": np.array([[c, 0, s_], [0, 1, 0], [-s_, 0, c]]),
                "z": np.array([[c, -s_, 0], [s_, c, 0], [0, 0, 1]])}[axis]

    engaged = 0
    for i, lv in enumerate(LEVELS):
        x = sol.x[6 * i : 6 * i + 6]
        R = rot("z", x[2]) @ rot("x", x[0]) @ rot("y", x[1])
        f = doc["facets"][lv]
        k, gap, eps = 1e3 * f["stiffness_N_per_mm"], 1e-3 * f["gap_mm"], 1e-3 * f["smoothing_mm"]
        total = np.zeros(3)
        for side, mirror in (("left", -1.0), ("right", 1.0)):
            r = 1e-3 * np.array(f["position_mm"]) * [1.0, 1.0, mirror]
            n = np.array(f["normal"]) * [1.0, 1.0, mirror]
            n = n / np.linalg.norm(n)
            d = -n @ (x[3:6] + R @ r - r)
            u = min(max((d - gap) / eps, 0.0), 1.0)  # the C2 contact ramp, by hand
            F = k * eps * ((d - gap) / eps - 0.5 if (d - gap) / eps >= 1.0 else u ** 3 - 0.5 * u ** 4)
            assert sol.facet_force_N[lv][side] == pytest.approx(F, rel=1e-9, abs=1e-9), (lv, side)
            total += F * n
            engaged += F > 1.0
        normal = sol.loads["frame"][i][:, 1]
        assert sol.joint_compression_N[lv] - sol.compression_N[lv] == pytest.approx(normal @ total, abs=1e-6), lv
    assert engaged  # L5-S1 extends here (the coupled joint), closing its facets: the check is not of zeros


def test_hybrid_is_ratio_t_where_a_total_is_given_and_min_effort_elsewhere(model):
    """``hybrid``: RatioT about the axes with a non-zero total, the rest free with their sum at zero.
    In a sagittal flexion it equals ``ratio-t`` (bend and twist stay at zero by symmetry); in upright
    stance holding 5 kg per hand, where ``ratio-t`` holds every level at neutral and the muscles
    cannot meet the per-level gravity torques (docs: solvers and rules), it converges."""
    from lumbarfdk.fdk.formulation import Formulation

    flexed = Posture.preset("flexion_22")
    assert Formulation(rule="hybrid").key(flexed) == (("rz", "rx", "ry"), "hybrid:rz", "locked")
    st = Stiffness.preset("nonlinear-uncoupled")
    h = solve(model, flexed, st, rule="hybrid")
    r = solve(model, flexed, st, rule="ratio-t")
    assert h.converged and r.converged
    assert set(h.ratio_t) == {"rz"} and h.ratio_t["rz"] == pytest.approx(r.ratio_t["rz"], rel=1e-4)
    for lv in LEVELS:
        assert h.flexion_deg[lv] == pytest.approx(r.flexion_deg[lv], abs=1e-3)
        assert abs(h.lateral_bend_deg[lv]) < 1e-3 and abs(h.axial_twist_deg[lv]) < 1e-3

    loaded = Posture.preset("upright").with_values(hand_load_kg=5.0)
    assert not solve(model, loaded, st, rule="ratio-t").converged
    s = solve(model, loaded, st, rule="hybrid")
    assert s.converged, s.message
    assert s.ratio_t == {} and abs(sum(s.flexion_deg.values())) < 1e-6


def test_mechanics_resolve_names_each_component_and_overrides():
    from lumbarfdk.mechanics import MECHANICS, resolve

    assert resolve(None) == dict(MECHANICS["paper"], mechanics="paper", overridden=[])
    v = resolve("validated", rule="ratio-t")
    assert v["stiffness"] == "nonlinear-uncoupled" and v["rule"] == "ratio-t" and v["overridden"] == ["rule"]
    assert resolve("paper", stiffness_file="k.yaml")["stiffness"] == "file:k.yaml"
    with pytest.raises(ValueError, match=r"--mechanics 'best': allowed values are paper, validated"):
        resolve("best")


def test_solve_json_records_the_mechanics(capsys):
    import json

    from lumbarfdk.cli import main

    assert main(["solve", "--posture", "flexion_22", "--mechanics", "validated", "--t12l1", "locked", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["mechanics"]["mechanics"] == "validated" and d["mechanics"]["overridden"] == ["t12l1"]
    assert d["stiffness"] == "nonlinear-uncoupled" and d["rule"] == "load-driven"
    assert set(d["facet_force_N"]["L4-L5"]) == {"left", "right"}
    assert main(["solve", "--posture", "flexion_22", "--json"]) == 0  # the default stays the paper's
    d = json.loads(capsys.readouterr().out)
    assert d["mechanics"]["mechanics"] == "paper" and d["stiffness"] == "coupled" and d["rule"] == "ratio-t"


# ---------------------------------------------------------------------------------------------
# the load-driven rule (issue 17 section 3)


def test_load_driven_axes_are_those_the_load_drives(model):
    """RatioT about flexion when gravity flexes the spine and about a bend when gravity bends it;
    minimum effort in upright stance (no total), in axial twist (gravity has no moment about the
    twist axis of an upright spine) and in standing extension (the muscles, not the load, set
    the per-level share)."""
    from lumbarfdk.fdk import get_equilibrium
    from lumbarfdk.fdk.formulation import Formulation, load_driven_axes

    st = Stiffness.preset("nonlinear-uncoupled")
    eq = get_equilibrium(model, st.joints)
    cases = {"flexion_22": ("rz",), "flexion_45": ("rz",), "upright": ()}
    for name, want in cases.items():
        assert load_driven_axes(eq, Posture.preset(name), st) == want, name
    assert load_driven_axes(eq, Posture.preset("upright").with_values(lateral_bend_deg=15.0), st) == ("rx",)
    assert load_driven_axes(eq, Posture.preset("upright").with_values(axial_twist_deg=4.0), st) == ()
    assert load_driven_axes(eq, Posture.preset("upright").with_values(l1s1_flexion_deg=-15.0), st) == ()
    f = Formulation(rule="load-driven")
    with pytest.raises(ValueError, match="resolve them first"):
        f.key(Posture.preset("flexion_22"))
    assert f.resolved(eq, Posture.preset("flexion_22"), st).key(Posture.preset("flexion_22")) == \
        (("rz", "rx", "ry"), "load-driven:rz", "locked")


def test_load_driven_flexes_caudally_at_45_deg_and_solves_extension(model):
    """At the paper's 45 deg the rule is RatioT about flexion (the load drives it): the Wu et al.
    2014 per-level flexion as :func:`_check_wu2014` states it, largest caudally, no level extended. Standing extension
    (17.5 deg of L1-S1 extension, where the paper's rule has no solution) converges, every
    level in extension or neutral, the angles summing to the total."""
    st = Stiffness.preset("nonlinear-uncoupled")
    sol = solve(model, Posture.preset("flexion_45"), st, rule="load-driven")
    assert sol.converged, sol.message
    assert set(sol.ratio_t) == {"rz"} and 0.0 < sol.ratio_t["rz"] < 1.0
    flex = sol.flexion_deg
    assert max(flex, key=flex.get) == "L5-S1" and min(flex.values()) > 0.0
    _check_wu2014(flex)

    ext = Posture.preset("upright").with_values(l1s1_flexion_deg=-17.5)
    sol = solve(model, ext, st, rule="load-driven")
    assert sol.converged, sol.message
    assert sol.ratio_t == {}
    assert sum(sol.flexion_deg.values()) == pytest.approx(-17.5, abs=1e-6)
    assert max(sol.flexion_deg.values()) < 0.5 and sol.checks["equilibrium_max_N_or_Nm"] < 1e-2


def test_validated_converges_on_every_wilke_task():
    """``--mechanics validated`` (nonlinear-uncoupled, load-driven, IAP moment, pcsa-90 strength)
    on Wilke's subject converges on all 14 modelled tasks of the catalogue (issue 17's "every
    Wilke task converged under validated"), among them the loaded upright tasks, extension, the
    bend and both twists, where the paper's rule fails (infeasible or at its iteration limit,
    docs/validation.md section 5); extension is within max(SD, 26 %) of Wilke's 0.60 MPa."""
    from lumbarfdk.mechanics import MECHANICS
    from lumbarfdk.validation.run import load_catalogue, run_validation

    v = MECHANICS["validated"]
    res = run_validation(stiffness_name=v["stiffness"], rule=v["rule"], iap_model=v["iap_model"],
                         muscle_strength=v["muscle_strength"], kinematics_check=False)
    rows = {r["task"]: r for r in res["tasks"] if r["modelled"]}
    modelled = [t.name for t in load_catalogue()["tasks"] if getattr(t, "modelled", True)]
    assert sorted(rows) == sorted(modelled) and len(rows) == 14
    for name, r in rows.items():
        assert r["converged"], (name, r["message"])
    assert rows["lumbar_extension_19"]["ghezelbash_within"], rows["lumbar_extension_19"]["ghezelbash_MPa"]
    assert rows["lumbar_extension_19"]["ratio_t"] == {} and rows["lateral_bend_peak"]["ratio_t"].keys() == {"rx"}
