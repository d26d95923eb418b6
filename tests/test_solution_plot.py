"""Pictures of the solution: the drawn geometry is the solved pose, the arrows carry the
solution's disc-frame loads, `solve --out` writes both files atomically, plot-model says which pose."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

PNG = b"\x89PNG\r\n\x1a\n"


def run(*args):
    return subprocess.run([sys.executable, "-m", "lumbarfdk.cli", *args], capture_output=True, text=True, timeout=600)


@pytest.fixture(scope="module")
def solved(model, solutions):
    from lumbarfdk.posture import Posture

    posture = Posture.preset("flexion_22")
    sol = solutions["flexion_22", "coupled", "coupled"]  # the cold coupled solve (tests/conftest.py)
    assert sol.converged
    return model, posture, sol


def _rad(posture):
    return math.radians(posture.t12l1_flexion_deg), math.radians(posture.hip_flexion_deg)


def test_figure_draws_the_solved_pose_not_the_prescribed_one(solved, tmp_path):
    from lumbarfdk.figures.model_plot import prescribed_coordinates
    from lumbarfdk.figures.solution_plot import CENTRE_BODY, CENTRES, plot_solution

    model, posture, sol = solved
    drawn = plot_solution(model, sol, tmp_path / "s.png")
    data = (tmp_path / "s.png").read_bytes()
    assert data[:8] == PNG and len(data) > 50_000
    assert not list(tmp_path.glob("*.tmp*"))
    solved_poses = model.body_positions(sol.x, *_rad(posture))
    prescribed = model.body_positions(prescribed_coordinates(posture), *_rad(posture))
    expected = np.array([solved_poses[CENTRE_BODY[lv]][1] for lv in CENTRES]) * 1e3  # mm
    for view, h in (("sagittal", 0), ("frontal", 2)):
        xs, ys = drawn["plotted_centres_mm"][view]  # read back from the plotted line
        np.testing.assert_allclose(xs, expected[:, h], atol=1e-9)
        np.testing.assert_allclose(ys, expected[:, 1], atol=1e-9)
    # The solved pose differs from the equal-share prescribed one by more than 0.1 mm somewhere.
    moved = max(np.linalg.norm(solved_poses[CENTRE_BODY[lv]][1] - prescribed[CENTRE_BODY[lv]][1]) for lv in CENTRES)
    assert moved > 1e-4
    # Muscle lines go through the sites and wrap tangent points of the solved pose.
    from lumbarfdk.model.muscle_paths import path_points

    pose = model.body_pose_numeric(sol.x, *_rad(posture))
    for k in (0, 57, 209):
        pts = np.array([p for p, _ in path_points(model.muscles.muscles[k]["path"], pose)])
        np.testing.assert_allclose(drawn["muscle_points"][k], pts, atol=1e-12)
    assert "coupled method" in drawn["title"] and "flexion_22" in drawn["title"]


def test_arrows_carry_the_disc_frame_loads(solved, tmp_path):
    from lumbarfdk.figures.solution_plot import INFERIOR_BODY, _f, plot_solution
    from lumbarfdk.model.urdf_builder import LEVELS

    model, posture, sol = solved
    drawn = plot_solution(model, sol, tmp_path / "s.png")
    poses = model.body_positions(sol.x, *_rad(posture))
    for i, lv in enumerate(LEVELS):
        a = drawn["arrows"][lv]
        assert a["compression_N"] == sol.compression_N[lv]
        assert a["shear_ap_N"] == sol.shear_ap_N[lv]
        assert a["shear_lateral_N"] == sol.shear_lateral_N[lv]
        n = np.array(sol.disc_frame[lv]["normal_global"])
        anterior = poses[INFERIOR_BODY[lv]][0] @ sol.loads["frame"][i][:, 0]
        np.testing.assert_allclose(a["compression_vector_N"], -sol.compression_N[lv] * n, atol=1e-9)
        np.testing.assert_allclose(a["shear_ap_vector_N"], sol.shear_ap_N[lv] * anterior, atol=1e-9)
        # The printed labels carry the same values (signed, "-0" printed as "+0").
        sag, front = drawn["labels"]["sagittal"][lv], drawn["labels"]["frontal"][lv]
        assert f"compression {sol.compression_N[lv]:.0f} N, A-P shear {_f(sol.shear_ap_N[lv], 0)} N" in sag
        assert f"lateral shear {_f(sol.shear_lateral_N[lv], 0)} N" in front
        t = sol.translation_mm[lv]
        assert f"flexion {_f(sol.flexion_deg[lv], 2)} deg\nA-P {_f(t['AP'], 2)} mm, S-I {_f(t['SI'], 2)} mm" in sag
        assert _f(sol.shear_ap_N[lv], 0) == f"{sol.shear_ap_N[lv]:+.0f}" or abs(sol.shear_ap_N[lv]) < 0.5


def test_json_gives_back_the_same_pose_and_loads(solved, tmp_path):
    from lumbarfdk.figures.solution_plot import overlay_from_solution, pose_from_json

    model, posture, sol = solved
    data = json.loads(json.dumps(sol.to_dict()))
    x, t12, hip, p2, overlay = pose_from_json(model, data)
    np.testing.assert_allclose(x, sol.x, atol=1e-12)
    assert (t12, hip) == _rad(posture) and p2 == posture
    ref = overlay_from_solution(model, sol)
    np.testing.assert_allclose(overlay.forces_N, ref.forces_N, atol=0)
    for lv, L in ref.levels.items():
        np.testing.assert_allclose(overlay.levels[lv]["anterior_global"], L["anterior_global"], atol=1e-9)
        assert overlay.levels[lv]["compression_N"] == L["compression_N"]
    data["translation_mm"]["L4-L5"].pop("SI")
    with pytest.raises(ValueError, match="translation_mm.L4-L5.SI"):
        pose_from_json(model, data)


def test_plot_model_title_says_solved_or_prescribed(solved, tmp_path):
    from lumbarfdk.figures.model_plot import plot_model

    model, posture, sol = solved
    assert "SOLVED pose" in plot_model(model, posture, tmp_path / "a.png", solution=sol)["title"]
    t = plot_model(model, posture, tmp_path / "b.png")["title"]
    assert "PRESCRIBED pose" in t and "shared equally" in t
    out = run("plot-model", "--posture", "upright", "--prescribed", "--out", str(tmp_path / "m.png"))
    assert out.returncode == 0, out.stderr
    assert "prescribed pose" in out.stdout and (tmp_path / "m.png").read_bytes()[:8] == PNG


def test_solve_out_writes_json_and_figure_and_nothing_on_bad_input(tmp_path):
    d = tmp_path / "run"
    out = run("solve", "--posture", "flexion_22", "--out", str(d))
    assert out.returncode == 0, out.stderr
    assert sorted(p.name for p in d.iterdir()) == ["solution.json", "solution.png"]
    sol = json.loads((d / "solution.json").read_text())
    assert sol["converged"] and sol["posture"]["name"] == "flexion_22"
    assert (d / "solution.png").read_bytes()[:8] == PNG
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no temporary folder left
    # plot-solution redraws the saved solution without solving.
    out = run("plot-solution", "--from-json", str(d / "solution.json"), "--out", str(tmp_path / "again.png"))
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "again.png").read_bytes()[:8] == PNG
    out = run("plot-solution", "--from-json", str(d / "solution.json"), "--posture", "upright", "--out", str(tmp_path / "x.png"))
    assert out.returncode == 2 and "--posture" in out.stderr and "Traceback" not in out.stderr
    # Bad input: one clear error naming the field, exit 2, no DIR.
    for bad, field in ((("--posture", "nope"), "posture"), (("--l1s1-flexion", "400"), "l1s1_flexion_deg"),
                       (("--method", "magic"), "--method")):
        bad_dir = tmp_path / "bad"
        out = run("solve", *bad, "--out", str(bad_dir))
        assert out.returncode == 2, out.stderr
        assert field in out.stderr and "Traceback" not in out.stderr and len(out.stderr.strip().splitlines()) == 1
        assert not bad_dir.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["again.png", "run"]


def test_solve_dir_is_replaced_whole_or_left_alone(solved, tmp_path, monkeypatch):
    import lumbarfdk.figures.solution_plot as sp
    from lumbarfdk.cli import write_solution_dir

    model, _, sol = solved
    d = tmp_path / "run"
    d.mkdir()
    (d / "notes.txt").write_text("mine")
    (d / "solution.json").write_text("old")
    write_solution_dir(model, sol, d)  # an existing folder: the two files replaced, others kept
    assert sorted(p.name for p in d.iterdir()) == ["notes.txt", "solution.json", "solution.png"]
    assert json.loads((d / "solution.json").read_text())["compression_N"] == sol.compression_N

    def broken(*args, **kwargs):
        raise RuntimeError("drawing failed")

    monkeypatch.setattr(sp, "plot_solution", broken)
    with pytest.raises(RuntimeError):
        write_solution_dir(model, sol, tmp_path / "new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no DIR, no temporary folder
