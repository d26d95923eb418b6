"""The reported loads against free-body calculations written separately from the solver.

A solved pose is cut at a level; the free body above it must be in equilibrium under the
weights of its segments (numeric Pinocchio inertias and placements), the hand loads, the
intra-abdominal pressure and every muscle's tension along the piece of its path that crosses
the cut (from its sites and wrap tangent points), plus the load across the cut: the bushing
at L4-L5, the lock at T12-L1. No moment arm, Jacobian or generalized force is used here.
"""

import math

import numpy as np
import pinocchio as pin
import pytest

from lumbarfdk.bushing import Stiffness, StiffnessAsymmetryWarning
from lumbarfdk.fdk import solve
from lumbarfdk.model.lumbar_model import GRAVITY
from lumbarfdk.model.muscle_paths import path_points
from lumbarfdk.posture import Posture


@pytest.fixture(scope="module")
def flexed(model):
    # 45 deg flexion with 3.6 kg per hand and IAP, published coupled matrices, plus bend and twist
    # so that every force component is exercised.
    posture = Posture.preset("flexion_45").with_values(lateral_bend_deg=4.0, axial_twist_deg=3.0)
    sol = solve(model, posture, Stiffness.preset("coupled"))
    assert sol.converged, sol.message
    return posture, sol


def _upper_bodies(model, first_joint):
    """Names of the URDF links above (and including the child of) a joint, and the Pinocchio
    joints of that subtree."""
    nm = model.dynamics.numeric_model()
    jid = nm.getJointId(first_joint)
    joints = list(nm.subtrees[jid])
    links = {f.name for f in nm.frames if f.type == pin.FrameType.BODY and f.parentJoint in joints}
    return nm, joints, links


def free_body(model, posture, sol, first_joint, point):
    """Sum of the forces, and of their moments about ``point``, on everything above the joint
    ``first_joint`` except the load across it."""
    rad = posture.radians()
    t12, hip = rad["t12l1_flexion"], rad["hip_flexion"]
    nm, joints, upper = _upper_bodies(model, first_joint)
    data = nm.createData()
    pin.forwardKinematics(nm, data, model.full_configuration(sol.x, t12, hip))
    force, moment = np.zeros(3), np.zeros(3)

    def add(f, at):
        nonlocal force, moment
        force = force + f
        moment = moment + np.cross(at - point, f)

    for j in joints:  # weights
        inertia = nm.inertias[j]
        if inertia.mass > 0:
            add(inertia.mass * GRAVITY * np.array([0.0, -1.0, 0.0]), data.oMi[j].act(inertia.lever))
    bodies = model.body_positions(sol.x, t12, hip)
    for side in "rl":  # hand loads at the shoulders (arms hanging)
        add(posture.hand_load_kg * GRAVITY * np.array([0.0, -1.0, 0.0]), bodies[f"shoulder_{side}"][1])
    if "T12-L1_link" in upper and posture.iap_N:  # IAP pushes the thorax away from the pelvis
        p_pelvis, p_thorax = (np.asarray(v).ravel() for v in model._iap_points(sol.x, t12, hip))
        u = (p_thorax - p_pelvis) / np.linalg.norm(p_thorax - p_pelvis)
        add(posture.iap_N * u, p_thorax)
    crossings = 0
    for mu, tension in zip(model.muscles.muscles, sol.forces_N):
        pts = path_points(mu["path"], model.body_pose_numeric(sol.x, t12, hip))
        for (pa, ba), (pb, bb) in zip(pts[:-1], pts[1:]):
            if (ba in upper) != (bb in upper):  # this piece crosses the cut
                p_up, p_low = (pa, pb) if ba in upper else (pb, pa)
                add(tension * (p_low - p_up) / np.linalg.norm(p_low - p_up), p_up)
                crossings += 1
    assert crossings > 50
    return force, moment


def test_free_body_at_L4L5_equals_the_bushing_load(model, flexed):
    posture, sol = flexed
    rad = posture.radians()
    bodies = model.body_positions(sol.x, rad["t12l1_flexion"], rad["hip_flexion"])
    R5 = bodies["lumbar5"][0]
    centre = bodies["lumbar4"][1]  # the L4-L5 rotation centre (joint centre + translation)
    force, moment = free_body(model, posture, sol, "L4-L5_tx", centre)
    i = 3  # L4-L5
    F_bushing = np.array([sol.force_global_N["L4-L5"][k] for k in "xyz"])
    np.testing.assert_allclose(F_bushing, -force, rtol=0, atol=1e-6)  # N
    D = sol.loads["frame"][i]  # disc frame in L5's axes
    M_bushing = R5 @ D @ sol.loads["moment_disc"][i]
    np.testing.assert_allclose(M_bushing, -moment, rtol=0, atol=1e-6)  # N*m
    # The disc normal by hand: the bisector of L5's and L4's body axes (joint centre to joint
    # centre) in the solved pose.
    neutral = model.body_positions(np.zeros(30))
    a5 = neutral["lumbar4"][1] - neutral["lumbar5"][1]
    a4 = neutral["lumbar3"][1] - neutral["lumbar4"][1]
    n = R5 @ (a5 / np.linalg.norm(a5)) + bodies["lumbar4"][0] @ (a4 / np.linalg.norm(a4))
    n /= np.linalg.norm(n)
    assert sol.compression_N["L4-L5"] == pytest.approx(-force @ n, abs=1e-6)
    assert sol.compression_N["L4-L5"] > 1000.0  # 45 deg flexion with hand loads
    # The six-component load is the negative of the bushing's: its compression and shears
    # add up to the free body's force.
    L = sol.intervertebral_load["L4-L5"]
    ex, ez = R5 @ D[:, 0], R5 @ D[:, 2]
    np.testing.assert_allclose([L["shear_ap_N"], L["shear_lateral_N"]], [force @ ex, force @ ez], atol=1e-6)
    assert L["compression_N"] == pytest.approx(sol.compression_N["L4-L5"], abs=1e-9)


def test_free_body_at_T12L1_equals_the_reported_reaction(model, flexed):
    posture, sol = flexed
    rad = posture.radians()
    bodies = model.body_positions(sol.x, rad["t12l1_flexion"], rad["hip_flexion"])
    R1 = bodies["lumbar1"][0]
    centre = bodies["T12-L1_link"][1]
    force, moment = free_body(model, posture, sol, "T12-L1_tx", centre)
    r = sol.t12l1_reaction
    np.testing.assert_allclose(R1 @ [r["force_N"][k] for k in ("AP", "SI", "ML")], -force, rtol=0, atol=1e-6)
    np.testing.assert_allclose(R1 @ [r["moment_Nm"][k] for k in ("rx", "ry", "rz")], -moment, rtol=0, atol=1e-6)
    assert r["moment_Nm"]["rz"] > 5.0  # the lock carries an extension moment in flexion


def test_compression_by_source_adds_up(flexed):
    _, sol = flexed
    for lv, parts in sol.compression_by_source_N.items():
        total = parts["gravity"] + parts["external_loads"] + sum(parts["muscles"].values()) - parts["equilibrium_residual"]
        assert total == pytest.approx(sol.compression_N[lv], abs=1e-6), lv
    assert sol.compression_by_source_N["L4-L5"]["muscles"]["iliocostalis"] > 0  # extensors compress


def test_disc_frame_inclination_from_the_geometry(model):
    """At neutral the L5-S1 disc normal bisects the S1 endplate normal (sacral slope 39.5 deg,
    Mac-Thiong et al. 2011) and L5's body axis; L1-L2 tilts posteriorly with the lordosis."""
    from lumbarfdk.model.disc_frame import neutral_inclination_deg

    incl = neutral_inclination_deg(model.dynamics.numeric_model())
    neutral = model.body_positions(np.zeros(30))
    a5 = neutral["lumbar4"][1] - neutral["lumbar5"][1]
    l5 = math.degrees(math.atan2(a5[0], a5[1]))
    assert incl["L5-S1"] == pytest.approx(0.5 * (39.5 + l5), abs=1e-9)
    assert 20.0 < incl["L5-S1"] < 35.0
    assert incl["L1-L2"] < -10.0 < 0.0 < incl["L4-L5"]


def test_upright_compression_is_not_the_vertical_force(model):
    """At L5-S1 the disc is inclined: its compression is smaller than the bushing's vertical
    force and the anterior shear is large (the upper body slides down the sacral slope)."""
    sol = solve(model, Posture.preset("upright"), Stiffness.preset("coupled"))
    assert sol.converged
    vertical = sol.force_global_N["L5-S1"]["y"]
    assert sol.compression_N["L5-S1"] < vertical
    assert sol.shear_ap_N["L5-S1"] > 100.0


def test_asymmetric_user_matrix_through_every_solver(model):
    """A non-symmetric matrix is used as given: -K x with K, not K^T or its symmetric part."""
    K = Stiffness.preset("uncoupled").matrices.copy()
    K[3, 3, 2] += 4000.0  # k(tx, rz) at L4-L5 only, not k(rz, tx)
    with pytest.warns(StiffnessAsymmetryWarning):
        asym = Stiffness(K, name="asym")
        transposed = Stiffness(np.transpose(K, (0, 2, 1)), name="asym-T")
    posture = Posture.preset("flexion_22")
    for method in ("coupled", "paper", "fixed-point"):
        a = solve(model, posture, asym, method=method)
        b = solve(model, posture, transposed, method=method)
        assert a.converged and b.converged, method
        x4 = a.x[18:24]
        np.testing.assert_allclose(a.bushing[18:24], -K[3] @ x4, atol=1e-9)  # numpy, the matrix as given
        assert a.max_residual < 1e-2
        assert abs(a.translation_mm["L4-L5"]["AP"] - b.translation_mm["L4-L5"]["AP"]) > 0.05, method


@pytest.mark.parametrize("reference", [False, True])
def test_result_does_not_depend_on_earlier_solves(model, reference):
    from lumbarfdk.fdk.coupled import CoupledSolver
    from lumbarfdk.fdk.equilibrium import Equilibrium
    from lumbarfdk.fdk.fast_solver import StructuredSolver

    s22 = Posture.preset("flexion_22")
    solve(model, Posture.preset("flexion_45"), Stiffness.preset("coupled"), reference=reference)  # something else first
    after = solve(model, s22, Stiffness.preset("coupled"), reference=reference)
    fresh = (CoupledSolver if reference else StructuredSolver)(Equilibrium(model)).solve(s22, Stiffness.preset("coupled"))
    np.testing.assert_array_equal(after.x, fresh.x)
    np.testing.assert_array_equal(after.activations, fresh.activations)


def test_failed_solve_never_seeds_the_next(model):
    from lumbarfdk.fdk import solver
    from lumbarfdk.fdk.formulation import Formulation

    s = solver(model, "coupled")
    upright = Posture.preset("upright")
    good = solve(model, upright, Stiffness.preset("coupled"))
    assert good.converged
    state = s.get_warm_state(upright, Formulation())
    bad = solve(model, upright.with_values(hand_load_kg=30.0), Stiffness.preset("coupled"), warm_start=True)
    assert not bad.converged
    assert s.get_warm_state(upright, Formulation()) == state  # still the converged one


def test_sweep_step_starts_from_the_secant_and_reaches_the_cold_solution(model):
    """Warm-chained flexion steps 15, 15.5, 16 deg: the third starts from the secant step through
    the two before it (lumbarfdk.fdk.predictor), takes fewer IPOPT iterations than from the last
    solution alone (8 -> 5 here), and reaches the solution of a cold solve."""
    from lumbarfdk.fdk import get_equilibrium
    from lumbarfdk.fdk.coupled import CoupledSolver

    s, stiffness = CoupledSolver(get_equilibrium(model)), Stiffness.preset("coupled")
    steps = [Posture.preset("flexion_22").with_values(l1s1_flexion_deg=d) for d in (15.0, 15.5, 16.0)]
    assert s.solve(steps[0], stiffness).converged and s.solve(steps[1], stiffness, warm_start=True).converged
    state = s.get_warm_state(steps[1])
    assert "previous" in state and s.last_start == "previous solution"
    secant = s.solve(steps[2], stiffness, warm_start=True)
    assert s.last_start == "secant step"
    state.pop("previous")
    s.set_warm_state(steps[2], state)
    previous = s.solve(steps[2], stiffness, warm_start=True)
    assert s.last_start == "previous solution"
    cold = CoupledSolver(get_equilibrium(model)).solve(steps[2], stiffness)
    assert secant.converged and previous.converged and cold.converged
    assert secant.iterations < previous.iterations
    np.testing.assert_allclose(secant.x, cold.x, rtol=0, atol=1e-7)
    for level in ("L1-L2", "L4-L5", "L5-S1"):
        assert secant.compression_N[level] == pytest.approx(cold.compression_N[level], rel=1e-6)
    # Two muscles here are on the verge of their zero bound (activation and multiplier both
    # ~1e-5): an interior point resolves such a pair only to ~sqrt(mu) ~ 1e-5, whatever the start.
    np.testing.assert_allclose(secant.activations, cold.activations, rtol=0, atol=2e-5)


def test_cli_solve_exit_status_when_not_converged():
    from lumbarfdk.cli import NOT_CONVERGED_EXIT, main

    assert main(["solve", "--posture", "upright", "--hand-load", "30", "--json"]) == NOT_CONVERGED_EXIT == 3


def test_zero_bend_keeps_the_sweep_formulation(model, solutions):
    """A lateral-bend sweep through exactly 0 keeps rx as a rule axis at 0 (zero angles, RatioT
    undetermined) and the results are continuous with the held-axis answer."""
    from lumbarfdk.experiments.runner import plan
    from lumbarfdk.experiments.schema import validate_experiment

    exp = validate_experiment({"name": "bend", "posture": "flexion_22", "stiffness": "coupled",
                               "sweeps": [{"label": "bend", "parameters": {"posture.lateral_bend_deg": [-4, 0, 4]}}]})
    pl = plan(exp)
    assert {tuple(n.spec["formulation"]["axes"]) for n in pl.nodes.values()} == {("rz", "rx")}
    zero = solve(model, Posture.preset("flexion_22"), Stiffness.preset("coupled"), axes=("rz", "rx"))
    held = solutions["flexion_22", "coupled", "coupled"]  # solve(model, flexion_22, coupled), cold
    assert zero.converged and zero.ratio_t["rx"] is None
    assert max(abs(v) for v in zero.lateral_bend_deg.values()) < 1e-9
    assert zero.compression_N["L4-L5"] == pytest.approx(held.compression_N["L4-L5"], abs=1e-3)


def test_min_effort_lets_people_stand_holding_5kg(model):
    """Upright with 5 kg per hand: the RatioT rule holds every level at neutral and the muscles
    cannot balance the alternating gravity torques; with minimum effort the levels find a pose
    (the angles still sum to zero) and the muscles work little."""
    posture = Posture.preset("upright").with_values(hand_load_kg=5.0)
    ratio = solve(model, posture, Stiffness.preset("coupled"))
    free = solve(model, posture, Stiffness.preset("coupled"), rule="min-effort")
    assert free.converged and free.rule == "min-effort"
    assert abs(sum(free.flexion_deg.values())) < 1e-9
    assert max(abs(v) for v in free.flexion_deg.values()) > 0.05
    assert float(np.sum(free.activations ** 2)) < float(np.sum(ratio.activations ** 2))


def test_balanced_t12l1_carries_no_moment(model, solutions):
    sol = solve(model, Posture.preset("flexion_22"), Stiffness.preset("coupled"), t12l1="balanced")
    locked = solutions["flexion_22", "coupled", "coupled"]  # solve(model, flexion_22, coupled), cold
    assert sol.converged
    r = sol.t12l1_reaction
    assert max(abs(v) for v in r["moment_Nm"].values()) < 1e-2
    # the T12-L1 bushing is the L1-L2 matrix at the posture's T12-L1 angle
    K = Stiffness.preset("coupled").matrix("L1-L2")
    np.testing.assert_allclose(list(r["bushing_generalized"].values()), -K @ [0, 0, -math.radians(1.30), 0, 0, 0], atol=1e-9)
    # the muscles now also balance the moment the lock used to carry: more compression
    assert locked.t12l1_reaction["moment_Nm"]["rz"] > 5.0
    assert sol.compression_N["L4-L5"] > locked.compression_N["L4-L5"]


def test_preload_stiffness_follows_each_level_compression(model):
    """coupled-preload: the matrices at the solution are those of each level's own compression."""
    from lumbarfdk.bushing import preload_matrices

    pre = Stiffness.preset("coupled-preload")
    sol = solve(model, Posture.preset("upright"), pre)
    assert sol.converged
    comp = np.array([sol.compression_N[lv] for lv in sol.compression_N])
    K = preload_matrices(pre, comp)
    for i in range(5):
        np.testing.assert_allclose(sol.bushing[6 * i : 6 * i + 6], -K[i] @ sol.x[6 * i : 6 * i + 6], atol=1e-6)
    assert comp.min() < 500.0  # upright: some levels below the 500 N block
    np.testing.assert_allclose(sol.to_dict()["stiffness_SI"]["L1-L2"], K[0], rtol=0, atol=1e-9)  # what the run used
    with pytest.raises(ValueError, match="only method 'coupled'"):
        solve(model, Posture.preset("upright"), pre, method="paper")
