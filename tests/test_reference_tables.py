"""The committed reference tables (experiments/reference/figN.csv) hold the numbers that
`lumbarfdk reproduce` draws in Fig. 3-7.

These tables are a regression guard -- golden files produced by this same code with
scripts/update_reference_tables.py -- not evidence that the numbers are right (the paper
comparison is in report.md / paper_table.md). When the mechanics change on purpose,
regenerate them (`lumbarfdk reproduce --out DIR; python scripts/update_reference_tables.py DIR`)
and review the diff.

Tolerance: every number must agree within 1e-6 relative plus 1e-6 absolute in the column's
unit (deg, mm, N, N*m/rad, kN/m). The solver stops at IPOPT tol 1e-9 (constraint violation
1e-8) on scaled equations, so a re-run that differs only in floating-point order or BLAS
threads moves results by orders of magnitude less than that, while any real change of the
model or solver moves the plotted values by far more (the smallest plotted effects are
~1e-3 mm). Identifying columns (case, sweep, index, swept, base point, status, converged,
cycle) must be equal.

The reproduction runs ONCE for the module (a few minutes). On a pytest-xdist worker it runs
with ``--jobs 1`` (serial, in the one child process): the other worker has the other core, and a
pool of two would build the model and every NLP twice. The tables are bit-identical either way
(the executors give identical results point for point; tests/test_experiments.py checks it).
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from lumbarfdk.experiments.reference_tables import FIGURES, compare_tables, read_table, reference_table

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "experiments" / "reference"
REL, ABS = 1e-6, 1e-6


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    jobs = ["--jobs", "1"] if os.environ.get("PYTEST_XDIST_WORKER") else []  # see the module docstring
    run = subprocess.run([sys.executable, "-m", "lumbarfdk.cli", "reproduce", "--out", str(out), "--quiet", *jobs],
                         capture_output=True, text=True, cwd=ROOT, timeout=1800)
    assert run.returncode == 0, run.stderr[-2000:]
    return out


@pytest.mark.parametrize("fig", FIGURES)
def test_reference_table_matches_reproduce(reproduced, fig):
    ours = reference_table(reproduced, fig, ROOT / "experiments" / f"{fig}.yaml")
    ref = read_table(REFERENCE / f"{fig}.csv")
    assert ref[1], f"{fig}: experiments/reference/{fig}.csv has no rows"
    errors = compare_tables(fig, ref, ours, REL, ABS)
    assert not errors, f"{len(errors)} difference(s):\n" + "\n".join(errors[:40])


@pytest.mark.parametrize("fig", FIGURES)
def test_reproduce_draws_every_figure(reproduced, fig):
    for ext in ("png", "pdf"):
        f = reproduced / fig / f"{fig}.{ext}"
        assert f.is_file() and f.stat().st_size > 0, f"{f} missing or empty"
    report = (reproduced / "report.md").read_text()
    assert f"{fig}/{fig}.png" in report, f"report.md does not embed {fig}/{fig}.png"


def test_compare_tables_names_figure_row_and_column():
    cols = ["case", "sweep", "index", "L4-L5_flexion_deg"]
    ref = (cols, [{"case": "coupled", "sweep": "k33", "index": "0", "L4-L5_flexion_deg": "1.0"}])
    same = (cols, [{"case": "coupled", "sweep": "k33", "index": "0", "L4-L5_flexion_deg": "1.0000005"}])
    off = (cols, [{"case": "coupled", "sweep": "k33", "index": "0", "L4-L5_flexion_deg": "1.00001"}])
    renamed = (cols, [{"case": "uncoupled", "sweep": "k33", "index": "0", "L4-L5_flexion_deg": "1.0"}])
    assert compare_tables("fig6", ref, same, REL, ABS) == []
    (msg,) = compare_tables("fig6", ref, off, REL, ABS)
    assert msg.startswith("fig6 row 2 (case=coupled, sweep=k33, index=0), column L4-L5_flexion_deg")
    (msg,) = compare_tables("fig6", ref, renamed, REL, ABS)
    assert "column case: ours 'uncoupled', reference 'coupled'" in msg
    assert compare_tables("fig6", ref, (cols, []), REL, ABS) == ["fig6: 1 reference rows, 0 ours"]
