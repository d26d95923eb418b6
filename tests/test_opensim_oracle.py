"""Our static optimization against OpenSim's own (the independent oracle).

At solved FDK poses, OpenSim's ``StaticOptimization`` (AnalyzeTool, in a child process: the
``opensim`` wheel bundles another libcasadi.so.3.7 than ours) solves the problem of
``PaperSolver.static_optimization`` on the exported model: ideal force generators with
max_isometric_force = our Fmax*FL(l), 1000 N CoordinateActuators on the translations, 1e-3
N*m reserves on the rotations (our reserve weight 1e6), bushings, gravity, IAP and hand loads
as OpenSim computes them (see lumbarfdk/opensim_io/oracle.py and docs/opensim.md).
"""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

_probe = subprocess.run([sys.executable, "-c", "import opensim"], capture_output=True, text=True)
pytestmark = [
    pytest.mark.skipif(_probe.returncode != 0,
                       reason="the 'opensim' Python package is not importable in a child process "
                              "(pip install 'lumbarfdk[opensim]')"),
]
needs_slow = pytest.mark.skipif(os.environ.get("LUMBARFDK_OPENSIM_SLOW") != "1",
                                reason="OpenSim-in-the-loop run (about a minute); set LUMBARFDK_OPENSIM_SLOW=1")

POSTURES = ("upright", "flexion_22", "flexion_45")


@pytest.fixture(scope="module")
def setting():
    import lumbarfdk
    from lumbarfdk.bushing import Stiffness
    from lumbarfdk.fdk import get_equilibrium
    from lumbarfdk.fdk.paper import PaperSolver
    from lumbarfdk.opensim_io.oracle import OpenSimStaticOptimization

    model = lumbarfdk.load_model()
    K = Stiffness.preset("coupled")
    eq = get_equilibrium(model)
    with OpenSimStaticOptimization(model, K) as oracle:  # control scale 20; convergence 1e-6, else 1e-5, 1e-4
        yield model, K, eq, PaperSolver(eq), oracle


def _objective(a, f_act, reserve):
    from lumbarfdk.fdk.paper import ACTUATOR_OPTIMAL_FORCE_N, RESERVE_WEIGHT

    return float(a @ a + np.sum((f_act / ACTUATOR_OPTIMAL_FORCE_N) ** 2) + RESERVE_WEIGHT * reserve @ reserve)


@pytest.mark.parametrize("name", POSTURES)
def test_static_optimization_equals_opensim(setting, name):
    from lumbarfdk.fdk import formulation as fm
    from lumbarfdk.fdk import solve
    from lumbarfdk.fdk.equilibrium import Equilibrium
    from lumbarfdk.posture import Posture

    """Activations within 1e-4 of ours. OpenSim's StaticOptimization stops where its IPOPT
    tolerances (the convergence criterion, absolute in control units; no other setting is
    exposed) let it: with our controls (activations) it lands 1.9e-4, 1.5e-4, 6.7e-5 away at
    criterion 1e-7 and fails below. The oracle therefore hands it the same problem in controls
    20 times ours (``control_scale`` = 20: forces and minimizer unchanged): measured,
    activations 2.5e-5 (upright), 1.1e-5 (22 deg), 3.5e-5 (45 deg, OpenSim succeeding at
    criterion 1e-5) from ours."""
    model, K, eq, paper, oracle = setting
    posture = Posture.preset(name)
    sol = solve(model, posture, K)
    assert sol.converged
    k, p, free = K.parameter_vector(), Equilibrium.posture_vector(posture), fm.balanced_mask()
    a, f_act, reserve, ok = paper.static_optimization(sol.x, k, p, free)
    ao, f_act_o, reserve_o, ok_o = oracle(sol.x, k, p, free)
    assert ok and ok_o, oracle.last["failed"]
    assert oracle.last["convergence"] <= 1e-5  # OpenSim succeeds at one of the ladder's two tightest settings

    # activations: measured max difference 2.5e-5 (upright), 1.1e-5 (22 deg), 3.5e-5 (45 deg)
    assert np.abs(a - ao).max() < 1e-4
    assert a.max() > 0.05  # a real load
    # total muscle force: ours a*Fmax*FL(l); OpenSim's own actuator forces (its ForceReporter)
    F = a * np.asarray(model.muscles.active_force(model.muscle_lengths(sol.x, p[0], p[1]))).ravel()
    Fo = np.asarray(oracle.last["muscle_forces"])
    assert abs(Fo.sum() - F.sum()) / F.sum() < 1e-4  # measured 9e-6, 2e-6, 1e-7
    # translation actuators (up to 72 N upright) and reserves agree too
    assert np.abs(f_act - f_act_o).max() < 1e-3  # measured 1.3e-4 N
    assert np.abs(reserve - reserve_o).max() < 1e-8
    # OpenSim's point is feasible in OUR equations (moment arms, bushings, gravity, loads) ...
    B, c = (np.asarray(v) for v in eq.so_terms(sol.x, k, p))
    resid = B @ ao + f_act_o + reserve_o + c.ravel()
    assert np.abs(resid).max() < 1e-2  # N*m or N, against loads of hundreds
    # ... and the objectives agree (OpenSim's may be lower by what its constraint violation buys)
    J, Jo = _objective(a, f_act, reserve), _objective(ao, f_act_o, reserve_o)
    print(f"{name}: max|da| {np.abs(a - ao).max():.2e}, total force {F.sum():.4f} vs {Fo.sum():.4f} N, "
          f"actuators {np.abs(f_act - f_act_o).max():.2e} N, residual in ours {np.abs(resid).max():.2e}, "
          f"objective {J:.9f} vs {Jo:.9f}")
    assert abs(Jo - J) < 1e-5 * J


def test_oracle_refuses_what_it_cannot_represent(setting):
    from lumbarfdk.bushing import Stiffness
    from lumbarfdk.fdk.equilibrium import Equilibrium
    from lumbarfdk.posture import Posture

    model, K, eq, paper, oracle = setting
    x = np.zeros(model.n_q)
    p = Equilibrium.posture_vector(Posture.preset("upright"))
    free = np.ones(model.n_q, dtype=bool)
    free[0] = False
    with pytest.raises(ValueError, match="free"):
        oracle(x, K.parameter_vector(), p, free)
    other = Stiffness.preset("uncoupled").parameter_vector()
    with pytest.raises(ValueError, match="k: not the stiffness"):
        oracle(x, other, p, np.ones(model.n_q, dtype=bool))


def _loop(setting):
    from lumbarfdk.fdk import solve
    from lumbarfdk.fdk.paper import PaperSolver
    from lumbarfdk.posture import Posture

    model, K, eq, paper, oracle = setting
    posture = Posture.preset("flexion_22")
    ours = solve(model, posture, K, method="paper")
    calls = oracle.calls
    theirs = PaperSolver(eq, static_optimization=oracle).solve(posture, K)
    return model, ours, theirs, oracle.history[calls:]


@pytest.mark.opensim_slow
@needs_slow
def test_paper_loop_with_opensim_static_optimization(setting):
    """The paper's nested loop (22 deg, coupled) with OpenSim's StaticOptimization in each
    cycle, as the paper's MATLAB did, against ours. Measured (control scale 10, before the
    muscle-parameter correction; not re-run at today's default 20): 27 cycles
    both; coordinates 4e-10 (m or rad) apart; per-cycle largest actuator force within 2.8e-5 N
    (median 3.6e-6 N); OpenSim succeeded at convergence 1e-6 in 20 of the 27 cycles and
    needed 1e-5 in the other 7, where activations are up to 1.7e-4 from ours (1.4e-4 at the
    last cycle; 2.1e-5 at 1e-6). About 160-215 s (1e-7 at control scale 1: about a minute,
    activations up to 1.9e-4 apart)."""
    model, ours, theirs, used = _loop(setting)
    assert ours.converged and theirs.converged, theirs.message
    assert len(theirs.cycles) == len(ours.cycles) == 27
    assert all(c is not None for c in used)
    t = [i for i, n in enumerate(model.coordinate_names) if n.split("_")[-1].startswith("t")]
    r = [i for i in range(model.n_q) if i not in t]
    assert np.abs(ours.x[t] - theirs.x[t]).max() < 1e-8
    assert np.abs(ours.x[r] - theirs.x[r]).max() < 1e-8
    assert np.abs(ours.x[t]).max() > 1e-3  # translations of millimetres
    per_cycle = [abs(a["max_actuator_N"] - b["max_actuator_N"]) for a, b in zip(ours.cycles, theirs.cycles)]
    assert max(per_cycle) < 1e-3
    assert theirs.cycles[-1]["max_actuator_N"] < 0.01 <= theirs.cycles[-2]["max_actuator_N"]
    assert np.abs(ours.activations - theirs.activations).max() < 5e-4
