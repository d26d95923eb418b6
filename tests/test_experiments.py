"""Experiments: config schema, plans, executors (serial, process pool, dask), resume, CLI errors.

Kept light for a 2-core CI machine: one 4-point sweep (coupled method) is solved in this
process (the model and the NLP are built once per process), once on a 2-process pool, once
on an in-process dask LocalCluster, and once in a subprocess that crashes after its first
point and is then resumed.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from lumbarfdk.experiments import runner
from lumbarfdk.experiments.schema import ConfigError, load_experiment, validate_experiment

REPO = Path(__file__).resolve().parents[1]
SMALL = {
    "name": "small",
    "title": "4-point test sweep",
    "method": "coupled",
    "posture": "flexion_22",
    "stiffness": "coupled",
    "sweeps": [{"label": "k33", "parameters": {"stiffness.L4-L5.k33": [301.0, 849.0, 1123.0]}}],  # + the base, 575
    "figure": {"kind": "sweep", "outputs": ["L4-L5_compression_N", "L4-L5_flexion_deg"]},
}


def _write(path: Path, data) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False) if not isinstance(data, str) else data)
    return path


def _error(data) -> str:
    with pytest.raises(ConfigError) as info:
        validate_experiment(data, "exp.yaml")
    return str(info.value)


# =========================================================================== schema
def test_unknown_key_names_field_and_allowed_keys():
    msg = _error({"name": "x", "metod": "paper"})
    assert "metod" in msg and "allowed keys" in msg and "'method'" in msg
    msg = _error({"name": "x", "sweeps": [{"parameters": {"stiffness.L4-L5.k33": {"start": 1, "stop": 2, "num": 3,
                                                                                   "nmu": 4}}}]})
    assert "sweeps[0].parameters.stiffness.L4-L5.k33" in msg and "nmu" in msg and "'num'" in msg


def test_bad_values_name_field_and_allowed_values():
    msg = _error({"name": "x", "method": "nested"})
    assert msg.startswith("exp.yaml: method:") and "'coupled'" in msg and "'paper'" in msg
    msg = _error({"name": "x", "model": {"passive": "hill"}})
    assert "model.passive" in msg and "'source'" in msg and "'thelen'" in msg and "'none'" in msg
    msg = _error({"name": "x", "posture": "stoop"})
    assert "posture" in msg and "flexion_22" in msg
    msg = _error({"name": "x", "cases": [{"label": "a", "stiffness": {"preset": "stiff"}}]})
    assert "cases[0].stiffness.preset" in msg and "'coupled'" in msg and "'uncoupled'" in msg
    msg = _error({"name": "x", "figure": {"kind": "sweep", "outputs": ["L4L5_compression_N"]}})
    assert "figure" in msg and "L4L5_compression_N" in msg and "compression_N" in msg and "L4-L5" in msg


@pytest.mark.parametrize("param, expect", [
    ("stiffness.L4L5.k33", "L4-L5"),
    ("stiffness.L4-L5.k77", "i, j in 1..6"),
    ("posture.hand_load", "hand_load_kg"),
    ("k33", "stiffness.<level>.k<i><j>"),
])
def test_unknown_parameter_lists_what_is_allowed(param, expect):
    msg = _error({"name": "x", "sweeps": [{"parameters": {param: [1.0, 2.0]}}]})
    assert "sweeps[0].parameters" in msg and param in msg and expect in msg


def test_bad_numbers_and_shapes():
    assert "finite" in _error({"name": "x", "sweeps": [{"parameters": {"stiffness.L4-L5.k33": [1.0, float("nan")]}}]})
    assert "num" in _error({"name": "x", "sweeps": [{"parameters": {"stiffness.L4-L5.k33": {"start": 1, "stop": 2}}}]})
    msg = _error({"name": "x", "sweeps": [{"combine": "zip", "parameters": {
        "stiffness.L4-L5.k33": [1.0, 2.0], "posture.hand_load_kg": [1.0]}}]})
    assert "zip" in msg and "equal length" in msg
    assert "duplicate case label" in _error({"name": "x", "cases": [{"label": "a"}, {"label": "a"}]})
    assert "convergence" in _error({"name": "x", "method": "coupled", "figure": {"kind": "convergence"}})


def test_yaml_syntax_error_names_the_line(tmp_path):
    p = _write(tmp_path / "bad.yaml", "name: x\nsweeps: [\n")
    with pytest.raises(ConfigError, match=r"bad.yaml: not valid YAML \(line"):
        load_experiment(p)


def test_every_paper_config_validates_and_plans():
    plans = runner.paper_plans(REPO / "experiments")
    assert [p.name for p in plans] == list(runner.PAPER_EXPERIMENTS)
    by = {p.name: p for p in plans}
    # Fig. 5, 6, 7 are the same sweeps: identical solves, shared when run together.
    assert set(by["fig5"].nodes) == set(by["fig6"].nodes) == set(by["fig7"].nodes)
    assert by["fig3"].cases["base"]["method"] == "paper"
    # Fig. 4: each sweep of a case starts at the mean stiffness (one shared solve) and walks out.
    rows = [r for r in by["fig4"].rows if r.case == "uncoupled" and r.sweep == "k33"]
    values = [r.parameters["stiffness.L4-L5.k33"] for r in rows]
    assert values == sorted(values) and 92.0 in values and values[0] == 40.0 and values[-1] == 287.0
    base = {r.point_id for r in by["fig4"].rows if r.case == "uncoupled" and r.base}
    assert len(base) == 1 and by["fig4"].nodes[base.pop()].pred is None
    ids = [r.point_id for r in rows]
    k = values.index(92.0)
    assert all(by["fig4"].nodes[ids[i]].pred == ids[i + 1] for i in range(k))
    assert all(by["fig4"].nodes[ids[i]].pred == ids[i - 1] for i in range(k + 1, len(ids)))


def test_user_config_grid_zip_posture_and_files(tmp_path):
    _write(tmp_path / "lift.yaml", {"preset": "flexion_45", "hand_load_kg": 5.0})
    _write(tmp_path / "model.yaml", {"passive": "thelen", "subject": {"mass_kg": 80, "height_m": 1.8}})
    cfg = {
        "name": "user", "method": "coupled", "model": "model.yaml", "posture": "lift.yaml",
        "cases": [{"label": "file", "stiffness": str(REPO / "configs/stiffness/example_user.yaml")},
                  {"label": "uncoupled", "stiffness": {"preset": "uncoupled", "terms": {"all": {"k44": 400}}}}],
        "sweeps": [
            {"label": "grid", "parameters": {"stiffness.L3-L4.k34": [0.0, 100.0],
                                             "posture.hand_load_kg": {"start": 0, "stop": 4, "step": 2}}},
            {"label": "zip", "combine": "zip", "parameters": {"stiffness.L4-L5.k33": [400.0, 600.0],
                                                             "posture.iap_N": [50.0, 60.0]}},
        ],
    }
    pl = runner.plan(validate_experiment(cfg), tmp_path)
    assert pl.cases["file"]["model"]["passive"] == "thelen"
    assert pl.cases["file"]["model"]["subject"]["mass_kg"] == 80
    grid = [r for r in pl.rows if r.case == "uncoupled" and r.sweep == "grid"]
    assert len(grid) == 2 * 3  # cartesian, no base for several parameters
    zipped = [r for r in pl.rows if r.case == "uncoupled" and r.sweep == "zip"]
    assert [r.parameters for r in zipped] == [{"stiffness.L4-L5.k33": 400.0, "posture.iap_N": 50.0},
                                             {"stiffness.L4-L5.k33": 600.0, "posture.iap_N": 60.0}]
    r = grid[-1]
    assert r.inputs["hand_load_kg"] == 4.0 and r.inputs["L3-L4_k34_N"] == 100.0
    assert r.inputs["L1-L2_k44_kN_per_m"] == pytest.approx(400.0)


def test_bad_config_cli_one_error_nothing_written(tmp_path, capsys):
    from lumbarfdk.experiments import cli

    cases = {
        "schema": {"name": "x", "method": "coupled", "sweeps": [{"parameters": {"stiffness.L4-L5.k3": [1.0]}}]},
        # passes the schema, fails when the point is built: a stiffness that is not positive definite
        "stiffness": {"name": "x", "sweeps": [{"parameters": {"stiffness.L4-L5.k33": [-50.0]}}]},
        # a posture value outside the allowed range
        "posture": {"name": "x", "sweeps": [{"parameters": {"posture.hand_load_kg": [1.0, 99.0]}}]},
        "file": {"name": "x", "posture": "missing_posture.yaml"},
    }
    for what, cfg in cases.items():
        out = tmp_path / f"out_{what}"
        code = cli.main(["run", str(_write(tmp_path / f"{what}.yaml", cfg)), "--out", str(out), "--jobs", "1"])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2, what
        assert len(err) == 1 and err[0].startswith("lumbarfdk: error: "), (what, err)
        assert not out.exists(), what
    assert "k33" in _last_error(tmp_path, cases["stiffness"], capsys)


def _last_error(tmp_path, cfg, capsys):
    from lumbarfdk.experiments import cli

    cli.main(["run", str(_write(tmp_path / "again.yaml", cfg)), "--out", str(tmp_path / "again"), "--jobs", "1"])
    return capsys.readouterr().err


# =========================================================================== solving
@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """The 4-point sweep solved serially in this process: (config path, result, CSV text)."""
    d = tmp_path_factory.mktemp("small")
    cfg = _write(d / "small.yaml", SMALL)
    res = runner.run(cfg, d / "serial", executor="serial", progress=False)
    return cfg, res, res.csv.read_text()


def test_serial_sweep_table(small):
    cfg, res, text = small
    assert res.stats.computed == 4 and res.stats.failed == 0
    rows = runner.read_csv(res.csv)
    assert [float(r["L4-L5_k33_Nm_per_rad"]) for r in rows] == [301.0, 575.0, 849.0, 1123.0]
    assert [r["base_point"] for r in rows] == ["false", "true", "false", "false"]
    for col in ("L4-L5_compression_N", "L4-L5_flexion_deg", "L4-L5_AP_mm", "L4-L5_SI_mm", "ratio_t_rz",
                "l1s1_flexion_deg", "L4-L5_k44_kN_per_m", "passive_muscle_force", "status"):
        assert col in rows[0], col
    # warm starts: the base point cold, its neighbours from it, the next one up from the secant
    # step through the two before it (lumbarfdk.fdk.predictor)
    recs = {r["point_id"]: json.loads((res.out / "points" / f"{r['point_id']}.json").read_text()) for r in rows}
    assert [recs[r["point_id"]]["warm_started"] for r in rows] == [True, False, True, True]
    assert [recs[r["point_id"]]["start"] for r in rows] == ["previous solution", "cold", "previous solution",
                                                              "secant step"]
    record = json.loads(res.record.read_text())
    assert record["config_hash"] and record["environment"]["casadi"] and record["timings"]["points_computed"] == 4
    assert {p.suffix for p in res.figures} == {".png", ".pdf"} and all(p.stat().st_size > 0 for p in res.figures)


def test_process_pool_gives_the_same_table(small, tmp_path):
    cfg, _, text = small
    res = runner.run(cfg, tmp_path / "pool", executor="process", jobs=2, progress=False, figure=False)
    assert res.stats.computed == 4
    assert res.csv.read_text() == text


def test_dask_gives_the_same_table(small, tmp_path):
    distributed = pytest.importorskip("distributed")
    from lumbarfdk.experiments import cli

    cfg, _, text = small
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        code = cli.main(["run", str(cfg), "--out", str(tmp_path / "dask"), "--executor", "dask",
                         "--scheduler", cluster.scheduler_address, "--no-figure", "--quiet"])
    assert code == 0
    assert (tmp_path / "dask" / "small.csv").read_text() == text
    record = json.loads((tmp_path / "dask" / "small.json").read_text())
    assert record["executor"]["kind"] == "dask" and record["timings"]["points_computed"] == 4


def test_point_result_does_not_depend_on_solve_history(small):
    """A point gives the same record whatever its process solved before (paper method too)."""
    from lumbarfdk.experiments.executors import run_point

    pl = runner.plan(validate_experiment({"name": "h", "method": "paper", "posture": "flexion_22",
                                          "cases": [{"label": "c", "stiffness": "coupled"},
                                                    {"label": "u", "stiffness": "uncoupled"}]}))
    a, b = (next(n for n in pl.nodes.values() if n.spec["stiffness"]["name"] == k) for k in ("coupled", "uncoupled"))
    first = run_point((a.id, a.spec, None))["solution"]
    run_point((b.id, b.spec, None))
    again = run_point((a.id, a.spec, None))["solution"]
    first.pop("solve_time_s"), again.pop("solve_time_s")
    assert first == again


def test_crash_then_resume_recomputes_nothing_finished(small, tmp_path):
    cfg, _, text = small
    out = tmp_path / "crash"
    from lumbarfdk.experiments.executors import worker_environment

    # the subprocess's solver BLAS threads = this process's, so that its points are bit-identical
    env = {**os.environ, **worker_environment(), runner.CRASH_ENV: "1",
           "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    proc = subprocess.run([sys.executable, "-m", "lumbarfdk.experiments.cli", "run", str(cfg), "--out", str(out),
                           "--jobs", "1", "--quiet"], env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 86, proc.stderr[-2000:]
    points = sorted((out / "points").glob("*.json"))
    assert len(points) == 1 and not (out / "small.csv").exists()
    assert not list((out / "points").glob(".*.tmp"))
    before = {p.name: p.stat().st_mtime_ns for p in points}
    with pytest.raises(ConfigError, match="--resume"):  # no silent mixing with the earlier run
        runner.run(cfg, out, executor="serial", progress=False)
    res = runner.run(cfg, out, executor="serial", resume=True, progress=False, figure=False)
    assert (res.stats.reused, res.stats.computed) == (1, 3)
    assert {p.name: p.stat().st_mtime_ns for p in points} == before
    assert res.csv.read_text() == text


def test_failed_point_is_recorded_and_the_sweep_goes_on(small, tmp_path, monkeypatch):
    import lumbarfdk.fdk as fdk

    cfg, _, _ = small
    real = fdk.solve

    def flaky(model, posture, stiffness, **kw):
        if stiffness.term("L4-L5", "k33") == 849.0:
            raise RuntimeError("simulated solver crash")
        return real(model, posture, stiffness, **kw)

    monkeypatch.setattr(fdk, "solve", flaky)
    res = runner.run(cfg, tmp_path / "flaky", executor="serial", progress=False)
    rows = runner.read_csv(res.csv)
    assert [r["status"] for r in rows] == ["ok", "ok", "failed", "ok"]
    after = json.loads((res.out / "points" / f"{rows[3]['point_id']}.json").read_text())
    assert after["start"] == "cold"  # its predecessor failed
    assert "simulated solver crash" in rows[2]["reason"] and rows[2]["L4-L5_compression_N"] == ""
    assert res.stats.failed == 1 and res.figures  # the figure is drawn without the failed point
