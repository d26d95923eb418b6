"""The lumbar model against independent sources: numeric Pinocchio and MuJoCo (MyoTorso)."""

import numpy as np
import pinocchio as pin
import pytest

import lumbarfdk
from lumbarfdk.model.lumbar_model import ABDOMEN_GAIN, REPO_URDF
from lumbarfdk.model.urdf_builder import LEVELS, MYOTORSO_HINGES, build_urdf, load_source_model

MJ_TO_OURS = MYOTORSO_HINGES  # MuJoCo hinge -> our coordinate


@pytest.fixture(scope="module")
def source_model():
    return lumbarfdk.load_model(scaled=False, symmetric_muscles=False)


@pytest.fixture(scope="module")
def mujoco_model():
    return load_source_model()


def random_configurations(model, n, seed, translations=True, fraction=1.0):
    rng = np.random.default_rng(seed)
    lo, hi = model.coordinate_limits()
    qs = rng.uniform(fraction * lo, fraction * hi, size=(n, model.n_q))
    if not translations:
        qs[:, [i for i, c in enumerate(model.coordinate_names) if "_t" in c]] = 0.0
    return qs


def test_committed_urdf_regenerates_identically():
    assert REPO_URDF.read_text() == build_urdf()


def test_model_api_shapes(model):
    assert len(model.coordinate_names) == 30
    assert model.coordinate_names[:6] == [f"L1-L2_{a}" for a in ("rx", "ry", "rz", "tx", "ty", "tz")]
    assert len(model.muscle_names) == 210
    q = np.zeros(30)
    assert model.gravity(q).shape == (30,)
    assert model.muscle_lengths(q).shape == (210,)
    assert model.moment_arms(q).shape == (210, 30)
    assert model.urdf_path.is_file()


def test_default_subject_masses(model):
    masses = model.body_masses()
    # de Leva (1996) male: trunk 43.46 %, head+neck 6.94 %, each arm 4.94 % of 70 kg.
    trunk = sum(masses[b] for b in ("sacrum", "lumbar5", "Abdomen", "lumbar4", "lumbar3", "lumbar2", "lumbar1", "torso"))
    assert trunk == pytest.approx(0.4346 * 70, rel=1e-9)
    assert masses["neck"] + masses["head"] == pytest.approx(0.0694 * 70, rel=1e-9)
    assert masses["shoulder_r"] == pytest.approx(0.0494 * 70, rel=1e-9)


def test_gravity_and_jacobians_match_numeric_pinocchio(model):
    """g(q) and every frame Jacobian equal numeric Pinocchio on the same URDF (50 poses)."""
    pm = pin.buildModelFromUrdf(str(model.urdf_path))
    pm.gravity.linear = np.array([0.0, -9.81, 0.0])
    pd = pm.createData()
    rng = np.random.default_rng(1)
    dyn = model.dynamics
    for q in random_configurations(model, 50, seed=2):
        t12, hip = rng.uniform(-0.1, 0.2), rng.uniform(-0.2, 0.5)
        qf = model.full_configuration(q, t12, hip)
        g_ref = pin.computeGeneralizedGravity(pm, pd, qf)
        np.testing.assert_allclose(model.gravity(q, t12, hip), g_ref[model._q_index], atol=1e-9, rtol=0)
        pin.computeJointJacobians(pm, pd, qf)
        pin.updateFramePlacements(pm, pd)
        J_all = np.asarray(dyn.frame_jacobians(qf))
        for name in ("lumbar3", "torso", "shoulder_l", "Abdomen"):
            fid = pm.getFrameId(name)
            J_ref = pin.getFrameJacobian(pm, pd, fid, pin.LOCAL_WORLD_ALIGNED)
            i = dyn.frame_index(name)
            np.testing.assert_allclose(J_all[6 * i : 6 * i + 6], J_ref, atol=1e-9, rtol=0)


def _mujoco_pose(mj, q_ours, coordinate_names):
    import mujoco

    d = mujoco.MjData(mj)
    names = [mj.joint(j).name for j in range(mj.njnt)]
    for mj_name, ours in MJ_TO_OURS.items():
        d.qpos[mj.jnt_qposadr[names.index(mj_name)]] = q_ours[coordinate_names.index(ours)]
    rz_total = sum(q_ours[coordinate_names.index(f"{lv}_rz")] for lv in LEVELS)
    d.qpos[mj.jnt_qposadr[names.index("Abs_r3")]] = ABDOMEN_GAIN * rz_total
    mujoco.mj_forward(mj, d)
    return d, names


def test_gravity_matches_mujoco_with_source_masses(source_model, mujoco_model):
    mj = mujoco_model
    for q in random_configurations(source_model, 20, seed=3, translations=False):
        d, names = _mujoco_pose(mj, q, source_model.coordinate_names)
        g = source_model.gravity(q)
        for mj_name, ours in MJ_TO_OURS.items():
            assert g[source_model.coordinate_names.index(ours)] == pytest.approx(
                d.qfrc_bias[mj.jnt_dofadr[names.index(mj_name)]], abs=1e-6
            )


def lumbar_poses(model, n=24, seed=4):
    """Poses spanning the range of motion: flexion up to 45 deg total, with bend and twist."""
    rng = np.random.default_rng(seed)
    lo, hi = model.coordinate_limits()
    poses = []
    for k in range(n):
        q = np.zeros(30)
        total_flexion = np.radians(np.linspace(-15, 45, n)[k])
        for lv in LEVELS:
            i = model.coordinate_names.index
            q[i(f"{lv}_rz")] = -total_flexion / 5 * rng.uniform(0.6, 1.4)
            q[i(f"{lv}_rx")] = rng.uniform(0.8 * lo[i(f"{lv}_rx")], 0.8 * hi[i(f"{lv}_rx")])
            q[i(f"{lv}_ry")] = rng.uniform(0.8 * lo[i(f"{lv}_ry")], 0.8 * hi[i(f"{lv}_ry")])
        poses.append(np.clip(q, lo, hi))
    return poses


def tendon_jacobian(mj, d):
    """MuJoCo's tendon Jacobian as a dense (ntendon x nv) array (stored sparse by MuJoCo 3.x)."""
    J = np.zeros((mj.ntendon, mj.nv))
    for t in range(mj.ntendon):
        adr, nnz = mj.ten_J_rowadr[t], mj.ten_J_rownnz[t]
        J[t, mj.ten_J_colind[adr : adr + nnz]] = d.ten_J[adr : adr + nnz]
    return J


def test_muscle_lengths_and_moment_arms_match_mujoco(source_model, mujoco_model):
    """Every muscle within 0.5 mm of MuJoCo's ten_length; moment arms within 1 mm or 5 %."""
    mj = mujoco_model
    names_ours = source_model.coordinate_names
    max_len_err = 0.0
    for q in lumbar_poses(source_model):
        d, names = _mujoco_pose(mj, q, names_ours)
        lengths = source_model.muscle_lengths(q)
        ten = np.array([d.ten_length[mj.actuator_trnid[i, 0]] for i in range(mj.nu)])
        max_len_err = max(max_len_err, np.max(np.abs(lengths - ten)))
        r = source_model.moment_arms(q)
        ten_J = np.array([tendon_jacobian(mj, d)[mj.actuator_trnid[i, 0]] for i in range(mj.nu)])
        abs_col = ten_J[:, mj.jnt_dofadr[names.index("Abs_r3")]]
        for mj_name, ours in MJ_TO_OURS.items():
            j = names_ours.index(ours)
            # Moment arms act where the sites are: the Abdomen (oblique sites) is held while
            # differentiating, which is MuJoCo's hinge column with Abs_r3 fixed.
            ref = -ten_J[:, mj.jnt_dofadr[names.index(mj_name)]]
            tol = np.maximum(1e-3, 0.05 * np.abs(ref))
            bad = np.abs(r[:, j] - ref) > tol
            assert not bad.any(), f"{ours}: {np.array(source_model.muscle_names)[bad]}"
            if ours.endswith("_rz"):
                # The lengths still follow the coupling: their total derivative includes the
                # Abdomen column (finite differences of our lengths against MuJoCo's ten_J).
                h = 1e-6
                dq = np.zeros(30)
                dq[j] = h
                fd = -(source_model.muscle_lengths(q + dq) - source_model.muscle_lengths(q - dq)) / (2 * h)
                total = ref - ABDOMEN_GAIN * abs_col
                assert np.all(np.abs(fd - total) <= np.maximum(1e-3, 0.05 * np.abs(total))), ours
    assert max_len_err < 5e-4


def test_oblique_forces_enter_the_vertebra_their_sites_hang_on(model):
    """The obliques' Abdomen sites hang on L5: internal obliques (Abdomen -> pelvis) cross only
    L5-S1, external obliques (Abdomen -> thorax) every level above L5 and not L5-S1."""
    q = random_configurations(model, 1, seed=11, fraction=0.3)[0]
    r = model.moment_arms(q, 0.05, 0.1)
    names = model.muscle_names
    on_abdomen = [mu["name"] for mu in model.muscles.muscles if any(el.get("body") == "Abdomen" for el in mu["path"])]
    assert len(on_abdomen) == 14
    for name in on_abdomen:
        i = names.index(name)
        if name.startswith("IO"):
            assert np.all(np.abs(r[i, :24]) < 1e-12) and np.all(np.abs(r[i, 26]) > 1e-3), name
        if name.startswith("EO"):
            assert np.all(np.abs(r[i, 24:]) < 1e-12) and np.all(np.abs(r[i, 2:24:6]) > 1e-3), name


def test_loads_are_jacobian_transposes(model):
    """IAP and hand-load generalized forces equal finite differences of the virtual work."""
    q = random_configurations(model, 1, seed=5, fraction=0.3)[0]
    f_hand = model.hand_load_generalized_force(q, 3.6, 0.1, 0.2)
    # Virtual work of a downward weight at both shoulders: -W * d(height)/dq.
    h = 1e-6
    fd = np.zeros(30)
    for j in range(30):
        dq = np.zeros(30)
        dq[j] = h
        y = [sum(model.body_positions(q + s * dq, 0.1, 0.2)[f"shoulder_{sd}"][1][1] for sd in "rl") for s in (1, -1)]
        fd[j] = -3.6 * 9.81 * (y[0] - y[1]) / (2 * h)
    np.testing.assert_allclose(f_hand, fd, atol=1e-6)


def test_bad_urdf_gives_clear_errors(tmp_path):
    from lumbarfdk.model.lumbar_model import LumbarModel

    with pytest.raises(FileNotFoundError, match="not found"):
        LumbarModel.from_urdf(tmp_path / "missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'>")
    with pytest.raises(ValueError):
        LumbarModel.from_urdf(bad)
    # A valid URDF without the lumbar joints.
    small = tmp_path / "small.urdf"
    small.write_text(
        "<robot name='x'><link name='ground'/><link name='b'/>"
        "<joint name='j' type='revolute'><parent link='ground'/><child link='b'/><axis xyz='0 0 1'/>"
        "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>"
    )
    with pytest.raises(ValueError, match="lacks required joints"):
        LumbarModel.from_urdf(small)


def test_other_subjects_scale_masses_and_geometry(model):
    big = lumbarfdk.load_model(subject={"mass_kg": 85.0, "height_m": 1.87})
    # de Leva fractions of 85 kg (the 1 g chest_r wrap-surface body of the source is not scaled).
    assert sum(big.body_masses().values()) == pytest.approx((0.4346 + 0.0694 + 2 * 0.0494) * 85 + 0.001, rel=1e-6)
    # Every length scales with height: muscle-tendon lengths at the neutral pose by 1.87/1.70.
    np.testing.assert_allclose(big.muscle_lengths(np.zeros(30)), model.muscle_lengths(np.zeros(30)) * 1.1, rtol=1e-9)
    with pytest.raises(ValueError, match="mass_kg"):
        lumbarfdk.load_model(subject={"mass_kg": -5.0})


BODY_ABOVE = {"L1-L2": "lumbar1", "L2-L3": "lumbar2", "L3-L4": "lumbar3", "L4-L5": "lumbar4", "L5-S1": "lumbar5"}


@pytest.mark.parametrize("subject", [None, {"mass_kg": 85.0, "height_m": 1.85}])
def test_iap_moment_arm_matches_hand_geometry(subject):
    """The IAP force acts along the line from 4 cm anterior of the S1 centre (pelvis) to 4 cm
    anterior of the T12-L1 centre (thorax), both offsets scaled with height. Its generalized
    force on each level's flexion coordinate is its moment about that joint's z axis, computed
    here by hand from numeric forward kinematics (no Jacobians)."""
    model = lumbarfdk.load_model(subject=subject)
    s = model.subject.length_scale
    q = np.zeros(30)
    for i, lv in enumerate(LEVELS):
        q[6 * i + 2] = -np.radians(3.0 + i)  # some flexion at every level
    t12, hip = np.radians(4.0), np.radians(10.0)
    neutral = model.body_positions(np.zeros(30))
    c_s1 = neutral["lumbar5"][1] - neutral["sacrum"][1]  # L5-S1 centre in the (upright) sacrum frame
    c_t12 = neutral["T12-L1_link"][1]
    bp = model.body_positions(q, t12, hip)
    Rs, ps = bp["sacrum"]
    Rt, pt = bp["T12-L1_link"]
    p_pelvis = ps + Rs @ (c_s1 + [0.04 * s, 0, 0])
    p_thorax = pt + Rt @ np.array([0.04 * s, 0, 0])
    u = (p_thorax - p_pelvis) / np.linalg.norm(p_thorax - p_pelvis)
    tau = model.iap_generalized_force(q, 1.0, t12, hip)
    assert np.linalg.norm(c_t12 - neutral["lumbar1"][1]) > 0.02  # T12-L1 centre is not L1's origin
    for i, lv in enumerate(LEVELS):
        R, c = bp[BODY_ABOVE[lv]]
        arm = np.cross(p_thorax - c, u) @ R[:, 2]
        assert tau[6 * i + 2] == pytest.approx(arm, abs=1e-12), lv
        assert 0.015 < arm < 0.06, lv  # an extension moment arm of 1.5-6 cm at every level


def test_muscle_strength_scales_with_mass_over_height(model):
    other = lumbarfdk.load_model(subject={"mass_kg": 85.0, "height_m": 1.80})
    np.testing.assert_allclose(other.muscles.fmax, model.muscles.fmax * (85.0 / 70.0) / (1.80 / 1.70), rtol=1e-12)


def test_t12l1_generalized_forces_match_numeric_pinocchio(model):
    """The locked T12-L1 coordinates' gravity equals numeric Pinocchio; their muscle moment arms
    equal finite differences of the muscle lengths in the T12-L1 angle (rz = -t12l1)."""
    from lumbarfdk.model.lumbar_model import T12L1_COORDINATES

    nm = model.dynamics.numeric_model()
    data = nm.createData()
    q = random_configurations(model, 1, seed=3, fraction=0.3)[0]
    t12, hip = 0.08, 0.15
    g12, r12, iap12, hand12 = (np.asarray(v) for v in model.f_t12l1_terms(q, t12, hip))
    g_ref = pin.computeGeneralizedGravity(nm, data, model.full_configuration(q, t12, hip))
    idx = [nm.getJointId(c) for c in T12L1_COORDINATES]
    np.testing.assert_allclose(g12.ravel(), [g_ref[nm.joints[j].idx_v] for j in idx], atol=1e-9)
    h = 1e-6
    fd = (model.muscle_lengths(q, t12 + h, hip) - model.muscle_lengths(q, t12 - h, hip)) / (2 * h)
    np.testing.assert_allclose(r12[:, 2], fd, atol=1e-7)  # -dl/drz = +dl/dt12l1
    # A load at the shoulders: its T12-L1 force components are the weight in L1's axes.
    R_l1 = model.body_positions(q, t12, hip)["lumbar1"][0]
    np.testing.assert_allclose(hand12.ravel()[3:], 2 * R_l1.T @ [0, -1.0, 0], atol=1e-12)
