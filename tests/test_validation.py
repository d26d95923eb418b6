"""In vivo validation: conversions by hand, catalogue schema errors, postures, held loads,
and `lumbarfdk validate` on two tasks."""

import json
import math

import numpy as np
import pytest

from lumbarfdk.posture import Posture, PostureError, resolve_sagittal, rhythm
from lumbarfdk.validation.catalogue import CatalogueError, load_catalogue
from lumbarfdk.validation.conversions import ghezelbash_idp_MPa, nachemson_idp_MPa


def test_conversions_equal_hand_computed_values():
    # F = 1000 N, th = 5 deg, A = 1800 mm^2: P = 0.555556 N/mm^2;
    # -0.01556 + 0.697222 + 0.06215 + 0.012309 - 0.033667 + 0.041725 = 0.764179 MPa (by hand)
    assert ghezelbash_idp_MPa(1000.0, 5.0, 1800.0) == pytest.approx(0.764179, abs=2e-6)
    assert ghezelbash_idp_MPa(0.0, 0.0, 1800.0) == pytest.approx(-0.01556)
    assert nachemson_idp_MPa(1000.0, 1800.0) == pytest.approx(1000.0 / 1188.0)  # 0.841751 MPa


def test_rhythm_reproduces_meng_table_1_and_resolves_wilke_angles():
    assert rhythm(22.36) == pytest.approx({"hip_flexion_deg": 5.95, "l1s1_flexion_deg": 15.11, "t12l1_flexion_deg": 1.30})
    assert rhythm(45.0) == pytest.approx({"hip_flexion_deg": 13.89, "l1s1_flexion_deg": 25.07, "t12l1_flexion_deg": 6.04})
    r = resolve_sagittal(None, 16.41)  # the lumbar angle of the 22.36-deg point
    assert r["hip_flexion_deg"] == pytest.approx(5.95, abs=1e-6)
    both = resolve_sagittal(107.0, 36.0)
    assert both["hip_flexion_deg"] == pytest.approx(71.0)
    assert both["l1s1_flexion_deg"] + both["t12l1_flexion_deg"] == pytest.approx(36.0)


def test_posture_errors_name_the_field():
    with pytest.raises(PostureError, match="trunk_flexion_deg"):
        Posture().with_values(trunk_flexion_deg=20.0, l1s1_flexion_deg=10.0)
    with pytest.raises(PostureError, match="load_hands"):
        Posture(load_hands="both_feet")
    with pytest.raises(PostureError, match="load_kg"):
        Posture(load_kg=-1.0)
    with pytest.raises(PostureError, match="unknown posture field"):
        Posture().with_values(trunk_angle=3.0)
    assert not Posture(load_kg=5.0, load_hands="left").symmetric


def test_arm_centre_of_mass_fraction_by_hand():
    from lumbarfdk.model.arms import straight_arm

    # de Leva 1996 male: (2.71*0.5772*0.2817 + 1.62*(0.2817+0.4574*0.2689) + 0.61*0.618698) / 4.94
    a = straight_arm("male")
    assert a["grip_m"] == pytest.approx(0.2817 + 0.2689 + 0.79 * 0.0862)
    assert a["com_m"] == pytest.approx((0.440646 + 0.655606 + 0.377406) / 4.94, abs=2e-6)


def test_held_load_moment_about_l5s1_equals_weight_times_lever():
    import lumbarfdk
    from lumbarfdk.model.lumbar_model import GRAVITY

    model = lumbarfdk.load_model()
    j = model.coordinate_names.index("L5-S1_rz")
    x = np.zeros(model.n_q)
    # 5 kg in each hand 0.40 m anterior of the L5-S1 centre, arms not reaching: a flexion
    # (-rz) moment of 10 kg * g * 0.40 m about the L5-S1 joint centre.
    tau = model.held_load_generalized_force(x, [0.40, 0.30, 5.0, 5.0, 0.0, 0.0])
    assert tau[j] == pytest.approx(-10.0 * GRAVITY * 0.40, rel=1e-9)
    # the arms reaching add their weight at 48.2 % of the shoulder -> hand line, minus at the shoulder
    from lumbarfdk.model.arms import arm_com_fraction

    shoulder_x = model.body_positions(x)["shoulder_r"][1][0] - model.l5s1_centre_world()[0]
    arm = model.subject.segment_mass("arm")
    tau2 = model.held_load_generalized_force(x, [0.40, 0.30, 0.0, 0.0, 1.0, 1.0])
    assert tau2[j] == pytest.approx(-2 * arm * GRAVITY * arm_com_fraction() * (0.40 - shoulder_x), rel=1e-9)


def _write(tmp_path, text):
    p = tmp_path / "cat.yaml"
    p.write_text(text)
    return p


BASE = """subject: {sex: male, age_y: 45, height_m: 1.74, mass_kg: 70.0, disc_area_mm2: 1800.0}
sources: {w: "Wilke 1999"}
relative_tolerance: 0.26
tasks:
"""


@pytest.mark.parametrize("task, field", [
    ("  - {name: a, source: w, description: d}", "tasks[0].measured_MPa"),
    ("  - {name: a, source: x, measured_MPa: 0.5, description: d}", "tasks[0].source"),
    ("  - {name: a, source: w, measured_MPa: 0.5, description: d, posture: {bend: 3}}", "tasks[0].posture"),
    ("  - {name: a, source: w, measured_MPa: 0.5, description: d, posture: {load_kg: 99}}", "tasks[0].posture.load_kg"),
    ("  - {name: a, source: w, measured_MPa: 0.5, description: d, modelled: false}", "tasks[0].reason"),
    ("  - {name: a, source: w, measured_MPa: -1, description: d}", "tasks[0].measured_MPa"),
])
def test_catalogue_errors_name_the_field(tmp_path, task, field):
    with pytest.raises(CatalogueError) as exc:
        load_catalogue(_write(tmp_path, BASE + task + "\n"))
    assert str(exc.value).startswith(field), str(exc.value)


def test_packaged_catalogue_has_every_wilke_task():
    cat = load_catalogue()
    names = [t.name for t in cat["tasks"]]
    assert len(names) == 15 and "lift_19.8kg_squat" in names
    assert all(t.modelled or t.reason for t in cat["tasks"])


def test_validate_command_on_two_tasks(tmp_path):
    from lumbarfdk.cli import main

    out = tmp_path / "val"
    code = main(["validate", "--out", str(out), "--tasks", "standing_relaxed,lumbar_flexion_20"])
    assert code == 0
    assert {p.name for p in out.iterdir()} == {"report.md", "predicted_vs_measured.png", "tasks.csv", "validation.json"}
    res = json.loads((out / "validation.json").read_text())
    for r in res["tasks"]:
        assert r["converged"]
        assert r["ghezelbash_MPa"] == pytest.approx(ghezelbash_idp_MPa(r["compression_L4L5_N"], r["flexion_L4L5_deg"], 1800.0))
        assert r["nachemson_MPa"] == pytest.approx(r["compression_L4L5_N"] / 1188.0)
        assert r["ghezelbash_within"] == (abs(r["ghezelbash_MPa"] - r["measured_MPa"]) <= r["tolerance_MPa"])
    assert "standing_relaxed" in (out / "report.md").read_text()
    # a second run into the same (now non-empty) directory is refused, nothing written
    assert main(["validate", "--out", str(out), "--tasks", "standing_relaxed"]) == 2
    assert main(["validate", "--out", str(tmp_path / "v2"), "--tasks", "no_such_task"]) == 2
    assert not (tmp_path / "v2").exists()


def test_reproduce_report_has_a_validation_section(tmp_path):
    from lumbarfdk.experiments.report import validation_section

    lines = validation_section(tmp_path, tasks=("lumbar_flexion_20",))
    text = "\n".join(lines)
    assert lines[0] == "## In vivo validation (subset)"
    assert "| lumbar_flexion_20 | 0.79 |" in text and "whole catalogue" in text
    assert (tmp_path / "validation" / "report.md").is_file()
    res = json.loads((tmp_path / "validation" / "validation.json").read_text())
    assert res["muscle_parameters"] == "corrected" and res["ipopt_options"] == {"ipopt.max_iter": 100}
