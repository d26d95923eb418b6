"""Hand calculations for the validation loads: the IAP moment model's fit through Meng et al.'s
two points, and a load held in one hand (moments about L5-S1 from a free-body sum).

Independent of the symbolic model: the free-body moments use Pinocchio's numeric kinematics
(body centres of mass and masses from the URDF) and the load's weight times its lever arm."""

import numpy as np
import pinocchio as pin
import pytest

import lumbarfdk
from lumbarfdk.model import iap
from lumbarfdk.model.lumbar_model import GRAVITY
from lumbarfdk.posture import Posture


@pytest.fixture(scope="module")
def model():
    return lumbarfdk.load_model()


def _free_body_l5s1_moment(model, posture):
    """Extension moment (N*m) about the L5-S1 joint centre's z axis needed to hold everything
    above L5-S1 plus hand loads at the shoulders, by a free-body sum over body centres of mass."""
    x = iap.nominal_coordinates(model, posture)
    rad = posture.radians()
    pm = pin.buildModelFromUrdf(str(model.urdf_path))
    pd = pm.createData()
    qf = model.full_configuration(x, rad["t12l1_flexion"], rad["hip_flexion"])
    pin.forwardKinematics(pm, pd, qf)
    j_l5s1 = pm.getJointId("L5-S1_rz")
    centre = pd.oMi[j_l5s1].translation
    above = [j for j in range(1, pm.njoints) if j_l5s1 in pm.supports[j].tolist()]
    moment = 0.0
    for j in above:
        inertia = pm.inertias[j]
        com = pd.oMi[j].act(inertia.lever)
        moment += inertia.mass * GRAVITY * (com[0] - centre[0])  # x anterior: anterior weight needs extension
    if posture.hand_load_kg:
        body = model.body_positions(x, rad["t12l1_flexion"], rad["hip_flexion"])
        for side in ("shoulder_r", "shoulder_l"):
            moment += posture.hand_load_kg * GRAVITY * (body[side][1][0] - centre[0])
    return moment


def test_iap_fit_through_meng_points_by_hand(model):
    """c = sum(M_i p_i) / sum(M_i^2) (least squares through the origin) from free-body moments,
    = 72.9 Pa per N*m; the model then gives 2.63 kPa at 22.36 deg and 6.02 kPa at 45 deg + 3.6 kg."""
    m, p = [], []
    for trunk, hand, kpa in iap.MENG_IAP_POINTS:
        post = Posture().with_values(trunk_flexion_deg=trunk, hand_load_kg=hand)
        M = _free_body_l5s1_moment(model, post)
        assert iap.l5s1_moment_Nm(model, post) == pytest.approx(M, rel=1e-6)
        m.append(M)
        p.append(1e3 * kpa)
    m, p = np.array(m), np.array(p)
    c_hand = float(m @ p / (m @ m))
    assert c_hand == pytest.approx(72.9, abs=0.05)  # Pa per N*m
    assert iap.calibrate(model) == pytest.approx(c_hand, rel=1e-6)
    assert c_hand * m[0] / 1e3 == pytest.approx(2.63, abs=0.01)  # kPa (Meng: 3.6)
    assert c_hand * m[1] / 1e3 == pytest.approx(6.02, abs=0.01)  # kPa (Meng: 5.6)
    # the force on the abdomen: 200 cm^2 x c x M
    post = Posture().with_values(trunk_flexion_deg=45.0, hand_load_kg=3.6, iap_model="moment")
    assert iap.iap_force_N(model, post) == pytest.approx(0.02 * c_hand * m[1], rel=1e-6)
    # no IAP when the trunk needs no extension moment (e.g. 19 deg of extension)
    back = Posture().with_values(lumbar_angle_deg=-19.0, iap_model="moment")
    assert iap.l5s1_moment_Nm(model, back) < 0 and iap.iap_force_N(model, back) == 0.0


def test_one_hand_load_moments_about_l5s1(model):
    """10 kg in the right hand, 0.30 m anterior and 0.30 m superior of the L5-S1 centre, in the
    right shoulder's sagittal plane (z = z_shoulder): the weight -m g y at (x, y, z_s) has the moment
    r x F = (m g z_s, 0, -m g x) about the L5-S1 centre; so lateral bend (rx) m g z_s, twist (ry) 0,
    flexion-extension (rz) -m g x (a flexion moment)."""
    x = np.zeros(model.n_q)
    names = model.coordinate_names
    rx, ry, rz = (names.index(f"L5-S1_{a}") for a in ("rx", "ry", "rz"))
    centre = model.l5s1_centre_world()
    z_s = {s: model.body_positions(x)[f"shoulder_{s}"][1][2] - centre[2] for s in "rl"}
    assert z_s["r"] > 0.1 and z_s["l"] == pytest.approx(-z_s["r"], abs=1e-9)  # right is +z
    m, w = 10.0, 10.0 * GRAVITY
    for side, vec in (("r", [0.30, 0.30, m, 0.0, 0.0, 0.0]), ("l", [0.30, 0.30, 0.0, m, 0.0, 0.0])):
        tau = model.held_load_generalized_force(x, vec)
        assert tau[rz] == pytest.approx(-w * 0.30, rel=1e-9)
        assert tau[rx] == pytest.approx(w * z_s[side], rel=1e-9)
        assert tau[ry] == pytest.approx(0.0, abs=1e-9)
    # the posture field: one_hand right gives the same vector (arm reaching on that side only)
    post = Posture(load_kg=m, load_x_m=0.30, load_y_m=0.30, load_hands="right")
    assert post.held_load_vector() == [0.30, 0.30, m, 0.0, 1.0, 0.0]
    # the reaching arm moves its weight from the shoulder to 48.2 % of the shoulder -> grip line, in
    # the same sagittal plane: the lateral moment does not change, the flexion moment grows by
    # m_arm g f (x - x_shoulder)
    from lumbarfdk.model.arms import arm_com_fraction

    x_s = model.body_positions(x)["shoulder_r"][1][0] - centre[0]
    arm = model.subject.segment_mass("arm")
    tau_reach = model.held_load_generalized_force(x, post.held_load_vector())
    assert tau_reach[rx] == pytest.approx(w * z_s["r"], rel=1e-9)
    assert tau_reach[rz] == pytest.approx(-w * 0.30 - arm * GRAVITY * arm_com_fraction() * (0.30 - x_s), rel=1e-9)
