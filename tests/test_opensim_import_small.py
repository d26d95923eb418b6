"""Import of small lumbar models built with the ``opensim`` API (not by our export).

A child process (this file run as a script: OpenSim cannot share a process with our CasADi)
builds the models from scratch with ``opensim``'s Python API, saves them as ``.osim`` and
evaluates them with ``python -m lumbarfdk.opensim_io.osim_build evaluate`` (OpenSim's
``getLength``, ``computeMomentArm``, inverse dynamics, masses). The models are hand-made:
their own masses, inertias (with products), joint frames (rotated and offset parent frames,
offset child frames on some levels, none on others) and a handful of Millard muscles
spanning one to all levels, nothing taken from MyoTorso or our URDF.

* ``fixed.osim``: the skeleton lumbarfdk's model is made of (ground-sacrum ``PinJoint``
  ``pelvis_tilt_rz``; ``CustomJoint`` s ``L5-S1`` ... ``L1-L2`` and ``T12-L1`` with six
  coordinates each, rotations z, x, y then translations x, y, z; torso; shoulders welded to
  it) and five fixed-path muscles. Lengths and moment arms (about all 30 coordinates and the
  six T12-L1 ones) agree with OpenSim to 1e-9 (measured 5e-16 m, 2e-15), gravity generalized
  forces to 1e-9 (measured 5e-13), body frames to 1e-12, masses exactly.
* ``wrap.osim``: the same plus a ``WrapCylinder`` and a ``WrapSphere`` muscle (our import
  turns them into MuJoCo wrap geoms with a side site, whose wrapping rule differs from
  OpenSim's): measured at poses where both wrap, the sphere exactly, the cylinder to 3e-9 m
  in length and 1.4e-4 in moment arm (asserted 1e-7 m, 5e-4).
* variants with what the import does not support, each refused naming the element.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

_probe = subprocess.run([sys.executable, "-c", "import opensim"], capture_output=True, text=True)
pytestmark = pytest.mark.skipif(_probe.returncode != 0,
                                reason="the 'opensim' Python package is not importable in a child process "
                                       "(pip install 'lumbarfdk[opensim]')")

LEVELS = ("L5-S1", "L4-L5", "L3-L4", "L2-L3", "L1-L2")  # from the pelvis up
VERTEBRAE = ("lumbar5", "lumbar4", "lumbar3", "lumbar2", "lumbar1")
ROT, TRA = ("rz", "rx", "ry"), ("tx", "ty", "tz")  # CustomJoint transform axes 0-2, 3-5
T12L1 = tuple(f"T12-L1_{ax}" for ax in ("rx", "ry", "rz", "tx", "ty", "tz"))  # our order
FIXED = ("MF_L5_r", "MF_L4_l", "ES_r", "RA_l", "Ps_L3_r")
WRAPPED = ("ES_cyl_r", "QL_sph_l")
# the unsupported variants: file -> the error naming the element
UNSUPPORTED = {
    "conditional.osim": r"muscle MF_L5_r: unsupported path points \['ConditionalPathPoint MF_L5_r_cond'\]",
    "moving.osim": r"muscle MF_L4_l: unsupported path points \['MovingPathPoint MF_L4_l_moving'\]",
    "ball.osim": r"unsupported joint BallJoint rib_joint \(torso -> rib\)",
    "ellipsoid.osim": r"muscle ES_ell_r: wrap object ell \(WrapEllipsoid\) is not supported",
    "coupled.osim": r"CustomJoint L3-L4: transform axis 3 is not L3-L4_tx along \(1, 0, 0\) with an identity function",
    "coupler.osim": r"CoordinateCouplerConstraint L4_follows_L5: L4-L5_rz coupled to \['L5-S1_rz'\] is not supported",
    "compliant.osim": r"muscle RA_l: a compliant tendon is not supported",
    "rigid_tendon_muscle.osim": r"muscle RT_r: RigidTendonMuscle is not supported \(Millard2012EquilibriumMuscle only\)",
    "thelen.osim": r"muscle TH_r: Thelen2003Muscle is not supported \(Millard2012EquilibriumMuscle only; OpenSim "
                   r"implements no rigid tendon for it\)",
    "two_levels.osim": r"not a complete lumbar model.*missing: joints \['CustomJoint L1-L2', 'CustomJoint L2-L3', "
                       r"'CustomJoint L3-L4', 'CustomJoint T12-L1'\], bodies \['torso', 'shoulder_r', 'shoulder_l'\]",
}


# --------------------------------------------------------------------------- child process (opensim)
def _build(outdir: str):
    """Build and save every model (runs in the child, imports opensim)."""
    import opensim as o

    o.Logger.removeFileSink()  # no opensim.log in the working folder
    V = lambda *v: o.Vec3(*[float(x) for x in v])  # noqa: E731

    def skeleton(name, levels=LEVELS, top=True):
        m = o.Model()
        m.setName(name)
        m.setGravity(V(0, -9.81, 0))
        B = {"ground": m.getGround()}

        def body(bname, mass, com, inertia):
            B[bname] = o.Body(bname, mass, V(*com), o.Inertia(*inertia))
            m.addBody(B[bname])

        body("sacrum", 11.3, (-0.041, -0.062, 0.002), (0.091, 0.072, 0.083, 0.0041, -0.0003, 0.0002))
        pin = o.PinJoint("pelvis_tilt", B["ground"], V(0.01, 0.93, 0), V(0, 0, 0.02), B["sacrum"], V(0, 0, 0),
                         V(0, 0, 0))
        pin.upd_coordinates(0).setName("pelvis_tilt_rz")
        m.addJoint(pin)
        # level -> (location and body-fixed XYZ orientation of the joint frame in the inferior
        # body, the same in the superior body (None: its own frame))
        frames = {"L5-S1": ((-0.034, 0.047, 0.0), (0.0, 0.0, 0.31), None),
                  "L4-L5": ((-0.004, 0.036, 0.001), (0.01, -0.02, 0.12), ((0.002, -0.003, 0.0), (0.0, 0.0, 0.05))),
                  "L3-L4": ((0.001, 0.035, 0.0), (0.0, 0.0, -0.04), None),
                  "L2-L3": ((0.003, 0.034, -0.001), (0.0, 0.01, -0.09), ((-0.001, -0.002, 0.001), (0.02, 0.0, -0.03))),
                  "L1-L2": ((0.002, 0.033, 0.0), (0.0, 0.0, -0.12), None),
                  "T12-L1": ((-0.012, 0.031, 0.0), (0.0, 0.0, -0.15), None)}
        masses = (2.31, 2.12, 1.98, 1.83, 1.71)
        chain = [(VERTEBRAE[k - 1] if k else "sacrum", lv, VERTEBRAE[k], masses[k]) for k, lv in enumerate(levels)]
        if top:
            chain.append(("lumbar1", "T12-L1", "torso", 27.6))
        for inferior, lv, superior, mass in chain:
            if superior == "torso":
                body("torso", mass, (-0.021, 0.221, 0.003), (1.12, 0.41, 0.98, 0.051, 0.004, -0.002))
            else:
                body(superior, mass, (-0.026, 0.013, 0.001), (0.0051, 0.0062, 0.0073, 0.0002, -0.0001, 0.0))
            st = o.SpatialTransform()
            for k, ax in enumerate(ROT + TRA):
                ta = st.updTransformAxis(k)
                ta.setCoordinateNames(o.ArrayStr(f"{lv}_{ax}", 1))
                ta.setAxis(V(*{"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[ax[1]]))
                ta.set_function(o.LinearFunction(1.0, 0.0))
            loc, ori, child = frames[lv]
            cloc, cori = child or ((0, 0, 0), (0, 0, 0))
            j = o.CustomJoint(lv, B[inferior], V(*loc), V(*ori), B[superior], V(*cloc), V(*cori), st)
            m.addJoint(j)
            for k in range(6):
                c = j.upd_coordinates(k)
                c.setRangeMin(-0.6 if c.getName()[-2] == "r" else -0.05)
                c.setRangeMax(0.6 if c.getName()[-2] == "r" else 0.05)
        if top:
            for side, z in (("r", 0.171), ("l", -0.168)):
                body(f"shoulder_{side}", 3.87, (0, 0, 0), (1e-4, 1e-4, 1e-4, 0, 0, 0))
                m.addJoint(o.WeldJoint(f"shoulder_{side}_weld", B["torso"], V(-0.018, 0.352, z), V(0, 0, 0),
                                       B[f"shoulder_{side}"], V(0, 0, 0), V(0, 0, 0)))
        return m, B

    def muscle(m, B, kind, name, fmax, lopt, tsl, points, rigid=True):
        mus = getattr(o, kind)(name, fmax, lopt, tsl, 0.0)
        mus.set_ignore_tendon_compliance(rigid)
        for k, (body, pos) in enumerate(points):
            mus.addNewPathPoint(f"{name}_p{k}", B[body], V(*pos))
        m.addForce(mus)
        return mus

    def fixed_muscles(m, B):
        M = "Millard2012EquilibriumMuscle"
        muscle(m, B, M, "MF_L5_r", 310.0, 0.05, 0.004, [("lumbar5", (-0.061, 0.021, 0.022)),
                                                           ("sacrum", (-0.072, 0.028, 0.031))])
        muscle(m, B, M, "MF_L4_l", 280.0, 0.08, 0.005, [("lumbar4", (-0.058, 0.024, -0.019)),
                                                           ("sacrum", (-0.076, 0.004, -0.033))])
        if "torso" in B:
            muscle(m, B, M, "ES_r", 640.0, 0.2, 0.02, [("torso", (-0.081, 0.102, 0.041)),
                                                         ("lumbar3", (-0.062, 0.012, 0.043)),
                                                         ("sacrum", (-0.083, -0.011, 0.046))])
            muscle(m, B, M, "RA_l", 450.0, 0.3, 0.02, [("torso", (0.102, 0.151, -0.041)),
                                                         ("sacrum", (0.082, -0.083, -0.032))])
            muscle(m, B, M, "Ps_L3_r", 520.0, 0.12, 0.01, [("lumbar3", (0.012, 0.011, 0.031)),
                                                                              ("sacrum", (0.031, -0.052, 0.061))])

    def save(m, fname):
        m.finalizeConnections()
        m.printToXML(str(Path(outdir) / fname))

    m, B = skeleton("fixed")
    fixed_muscles(m, B)
    save(m, "fixed.osim")

    m, B = skeleton("wrap")
    fixed_muscles(m, B)
    cyl = o.WrapCylinder()
    cyl.setName("cyl")
    cyl.set_radius(0.02)
    cyl.set_length(0.3)
    cyl.set_translation(V(-0.097, 0.012, 0.035))  # axis along z (lateral), across the straight path
    cyl.set_quadrant("-x")
    B["sacrum"].addWrapObject(cyl)
    mus = muscle(m, B, "Millard2012EquilibriumMuscle", "ES_cyl_r", 500.0, 0.1, 0.01,
                 [("lumbar4", (-0.071, 0.031, 0.036)), ("sacrum", (-0.07, -0.062, 0.034))])
    mus.updGeometryPath().addPathWrap(cyl)  # default range: the whole (two-point) path
    sph = o.WrapSphere()
    sph.setName("sph")
    sph.set_radius(0.02)
    sph.set_translation(V(-0.065, 0.005, -0.04))
    sph.set_quadrant("-x")
    B["lumbar5"].addWrapObject(sph)
    mus = muscle(m, B, "Millard2012EquilibriumMuscle", "QL_sph_l", 300.0, 0.1, 0.01,
                 [("lumbar3", (-0.066, 0.02, -0.041)), ("sacrum", (-0.068, -0.05, -0.04))])
    path = mus.updGeometryPath()
    path.addPathWrap(sph)
    pw = path.updWrapSet().get(0)
    pw.set_range(0, 1)
    pw.set_range(1, 2)
    save(m, "wrap.osim")

    # unsupported variants
    m, B = skeleton("conditional")
    fixed_muscles(m, B)
    mus = o.Muscle.safeDownCast(m.updForceSet().get("MF_L5_r"))
    cond = o.ConditionalPathPoint()
    cond.setName("MF_L5_r_cond")
    cond.setParentFrame(B["sacrum"])
    cond.set_location(V(-0.07, 0.0, 0.03))
    cond.setCoordinate(m.updCoordinateSet().get("L5-S1_rz"))
    cond.setRangeMin(-0.1)
    cond.setRangeMax(0.1)
    mus.updGeometryPath().updPathPointSet().adoptAndAppend(cond)
    save(m, "conditional.osim")

    m, B = skeleton("moving")
    fixed_muscles(m, B)
    mus = o.Muscle.safeDownCast(m.updForceSet().get("MF_L4_l"))
    mp = o.MovingPathPoint()
    mp.setName("MF_L4_l_moving")
    mp.setParentFrame(B["sacrum"])
    mp.set_x_location(o.LinearFunction(0.01, -0.07))
    mp.set_y_location(o.Constant(0.0))
    mp.set_z_location(o.Constant(-0.03))
    for setter in (mp.setXCoordinate, mp.setYCoordinate, mp.setZCoordinate):
        setter(m.updCoordinateSet().get("L4-L5_rz"))
    mus.updGeometryPath().updPathPointSet().adoptAndAppend(mp)
    save(m, "moving.osim")

    m, B = skeleton("ball")
    fixed_muscles(m, B)
    rib = o.Body("rib", 0.5, V(0, 0, 0), o.Inertia(1e-3, 1e-3, 1e-3))
    m.addBody(rib)
    m.addJoint(o.BallJoint("rib_joint", B["torso"], V(0.05, 0.2, 0.1), V(0, 0, 0), rib, V(0, 0, 0), V(0, 0, 0)))
    save(m, "ball.osim")

    m, B = skeleton("ellipsoid")
    fixed_muscles(m, B)
    ell = o.WrapEllipsoid()
    ell.setName("ell")
    ell.set_dimensions(V(0.03, 0.02, 0.02))
    B["sacrum"].addWrapObject(ell)
    mus = muscle(m, B, "Millard2012EquilibriumMuscle", "ES_ell_r", 500.0, 0.1, 0.01,
                 [("lumbar4", (-0.071, 0.031, 0.036)), ("sacrum", (-0.07, -0.062, 0.034))])
    mus.updGeometryPath().addPathWrap(ell)
    save(m, "ellipsoid.osim")

    m, B = skeleton("coupled")  # L3-L4_tx follows its rotation (a translation coupled to flexion)
    fixed_muscles(m, B)
    st = o.CustomJoint.safeDownCast(m.updJointSet().get("L3-L4")).updSpatialTransform()
    st.updTransformAxis(3).set_function(o.LinearFunction(0.5, 0.0))
    save(m, "coupled.osim")

    m, B = skeleton("coupler")  # one level's flexion following another's
    fixed_muscles(m, B)
    cc = o.CoordinateCouplerConstraint()
    cc.setName("L4_follows_L5")
    cc.setIndependentCoordinateNames(o.ArrayStr("L5-S1_rz", 1))
    cc.setDependentCoordinateName("L4-L5_rz")
    cc.setFunction(o.LinearFunction(0.8, 0.0))
    m.addConstraint(cc)
    save(m, "coupler.osim")

    m, B = skeleton("compliant")
    fixed_muscles(m, B)
    o.Muscle.safeDownCast(m.updForceSet().get("RA_l")).set_ignore_tendon_compliance(False)
    save(m, "compliant.osim")

    m, B = skeleton("rigid_tendon_muscle")
    fixed_muscles(m, B)
    muscle(m, B, "RigidTendonMuscle", "RT_r", 300.0, 0.1, 0.01, [("lumbar4", (-0.06, 0.02, 0.03)),
                                                                       ("sacrum", (-0.07, 0.0, 0.03))])
    save(m, "rigid_tendon_muscle.osim")

    m, B = skeleton("thelen")  # OpenSim does not implement a rigid tendon for it
    fixed_muscles(m, B)
    muscle(m, B, "Thelen2003Muscle", "TH_r", 300.0, 0.1, 0.01, [("lumbar4", (-0.06, 0.02, 0.03)),
                                                               ("sacrum", (-0.07, 0.0, 0.03))], rigid=False)
    save(m, "thelen.osim")

    m, B = skeleton("two_levels", levels=LEVELS[:2], top=False)  # pelvis + two vertebrae
    fixed_muscles(m, B)
    save(m, "two_levels.osim")


if __name__ == "__main__":
    if sys.argv[1:2] == ["build"]:
        _build(sys.argv[2])
        sys.exit(0)
    sys.exit(f"usage: {sys.argv[0]} build OUTDIR")


# --------------------------------------------------------------------------- tests
T12, HIP = 0.083, 0.171


def _poses(n=5, seed=3):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        d = {}
        for lv in LEVELS:
            for ax, h in (("rx", 0.08), ("ry", 0.05), ("rz", 0.1), ("tx", 0.002), ("ty", 0.002), ("tz", 0.002)):
                d[f"{lv}_{ax}"] = float(rng.uniform(-h, h))
        out.append(d)
    return out


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Every model built once, the supported ones evaluated by OpenSim at the poses."""
    import lumbarfdk

    out = tmp_path_factory.mktemp("small_osim")
    r = subprocess.run([sys.executable, __file__, "build", str(out)], capture_output=True, text=True, cwd=out)
    assert r.returncode == 0, r.stderr[-3000:]
    poses = _poses()
    full = []
    for d in poses:
        d = dict(d, pelvis_tilt_rz=-HIP)
        d.update({c: (-T12 if c.endswith("_rz") else 0.0) for c in T12L1})
        full.append(d)
    ma = [f"{lv}_{ax}" for lv in LEVELS for ax in ROT + TRA] + list(T12L1)
    req = out / "request.json"
    req.write_text(json.dumps({"poses": full, "moment_arm_coordinates": ma}))
    res = {}
    models = {}
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CACHE_HOME", str(out / "cache"))
        for name in ("fixed", "wrap"):
            r = subprocess.run([sys.executable, "-m", "lumbarfdk.opensim_io.osim_build", "evaluate",
                                str(out / f"{name}.osim"), str(req), str(out / f"{name}.json")],
                               capture_output=True, text=True, cwd=out)
            assert r.returncode == 0, r.stderr[-3000:]
            res[name] = json.loads((out / f"{name}.json").read_text())
            models[name] = lumbarfdk.load_model(str(out / f"{name}.osim"))
    return out, poses, models, res


def _q(model, pose):
    return np.array([pose[n] for n in model.coordinate_names])


def _pose(model, body, q):
    """World rotation and position of a body frame (``model.body_positions`` needs an Abdomen)."""
    import casadi as ca

    qs, t12, hip = model._sym
    R, p = ca.Function("pose", [qs, t12, hip], list(model.body_pose(body)))(q, T12, HIP)
    return np.asarray(R), np.asarray(p).ravel()


def _compare(model, res, poses, names):
    """Largest |ours - OpenSim's| of lengths (m), moment arms (30 + T12-L1; m about the rotations,
    1 along the translations) over the poses, and the largest moment arm about a rotation (m)."""
    idx = [model.muscle_names.index(n) for n in names]
    jdx = [res["muscles"].index(n) for n in names]
    dl = dr = rmax = 0.0
    for pose, rec in zip(poses, res["poses"]):
        q = _q(model, pose)
        l = model.muscle_lengths(q, T12, HIP)[idx]
        lo = np.asarray(rec["lengths"])[jdx]
        r = model.moment_arms(q, T12, HIP)[idx]
        ro = np.array([rec["moment_arms"][c] for c in model.coordinate_names]).T[jdx]
        r12 = np.asarray(model.f_t12l1_terms(q, T12, HIP)[1])[idx]
        ro12 = np.array([rec["moment_arms"][c] for c in T12L1]).T[jdx]
        dl = max(dl, float(np.abs(l - lo).max()))
        dr = max(dr, float(np.abs(r - ro).max()), float(np.abs(r12 - ro12).max()))
        rot = [k for k, c in enumerate(model.coordinate_names) if c[-2] == "r"]
        rmax = max(rmax, float(np.abs(ro[:, rot]).max()))
    return dl, dr, rmax


def test_fixed_paths_lengths_and_moment_arms_equal_opensim(built):
    out, poses, models, res = built
    model = models["fixed"]
    assert model.muscle_names == list(FIXED)
    assert set(model.muscles.groups.values()) == {"ungrouped"}  # no ForceSet groups in the file
    dl, dr, rmax = _compare(model, res["fixed"], poses, FIXED)
    print(f"fixed paths: max |dl| {dl:.1e} m, max |dr| {dr:.1e} (m or 1), largest moment arm {rmax:.3f} m")
    assert dl < 1e-9 and dr < 1e-9
    assert rmax > 0.03  # real levers
    # the same parameters (force curves are MuJoCo's, see lumbarfdk.opensim_io.importer)
    np.testing.assert_array_equal(model.muscles.fmax, [310.0, 280.0, 640.0, 450.0, 520.0])


def test_gravity_masses_and_centres_of_mass_equal_opensim(built):
    out, poses, models, res = built
    model = models["fixed"]
    rec0 = res["fixed"]
    masses = model.body_masses()
    for name, b in rec0["bodies"].items():
        assert masses[name] == pytest.approx(b["mass"], rel=1e-15), name
    assert sum(masses.values()) == pytest.approx(rec0["mass_total"], rel=1e-12)
    dg = 0.0
    for pose, rec in zip(poses, rec0["poses"]):
        q = _q(model, pose)
        g = model.gravity(q, T12, HIP)
        go = np.array([rec["gravity"][c] for c in model.coordinate_names])
        g12 = np.asarray(model.f_t12l1_terms(q, T12, HIP)[0]).ravel()
        go12 = np.array([rec["gravity"][c] for c in T12L1])
        dg = max(dg, float(np.abs(g - go).max()), float(np.abs(g12 - go12).max()))
        assert np.abs(go).max() > 50.0  # the torso's weight on the lower levels
        # the body frames (so the centres of mass) are where OpenSim has them
        for body, X in rec["transforms"].items():
            R, p = _pose(model, body, q)
            assert np.abs(np.reshape(X["R"], (3, 3)) - R).max() < 1e-12, body
            assert np.abs(np.asarray(X["p"]) - p).max() < 1e-12, body
    print(f"gravity: max |dg| {dg:.1e} N or N*m")
    assert dg < 1e-9


def test_wrapped_muscles_measured(built):
    """The wrap objects become MuJoCo wrap geoms (side site two radii out along the quadrant
    axis), whose rule is MuJoCo's, not OpenSim's; here both wrap, on the same side. Measured
    at these poses: the sphere exactly (lengths 2e-16 m, moment arms 2e-15); the cylinder
    lengths to 3e-9 m, moment arms to 1.4e-4 (along the cylinder's axis, L5-S1_tz and
    L4-L5_tz: OpenSim's cylinder path differs from the exact helix MuJoCo's formula gives).
    The fixed-path muscles of the same model stay exact."""
    out, poses, models, res = built
    model = models["wrap"]
    dl, dr, _ = _compare(model, res["wrap"], poses, FIXED)
    assert dl < 1e-9 and dr < 1e-9
    sl, sr, smax = _compare(model, res["wrap"], poses, ["QL_sph_l"])
    cl, cr, cmax = _compare(model, res["wrap"], poses, ["ES_cyl_r"])
    print(f"WrapSphere: max |dl| {sl:.1e} m, max |dr| {sr:.1e}; WrapCylinder: max |dl| {cl:.1e} m, "
          f"max |dr| {cr:.1e}; largest moment arms {smax:.3f}, {cmax:.3f} m")
    # both wraps are active: the paths are longer than the straight lines through the objects
    idx = [model.muscle_names.index(n) for n in WRAPPED]
    straight = models["fixed"]  # same skeleton, same body frames
    ends = {"ES_cyl_r": (("lumbar4", (-0.071, 0.031, 0.036)), ("sacrum", (-0.07, -0.062, 0.034))),
            "QL_sph_l": (("lumbar3", (-0.066, 0.02, -0.041)), ("sacrum", (-0.068, -0.05, -0.04)))}
    longer = math.inf
    for pose in poses:
        q = _q(model, pose)
        lw = model.muscle_lengths(q, T12, HIP)[idx]
        for k, n in enumerate(WRAPPED):
            a, b = (_pose(straight, body, q)[1] + _pose(straight, body, q)[0] @ np.asarray(p) for body, p in ends[n])
            longer = min(longer, lw[k] - np.linalg.norm(a - b))
    print(f"wrapped paths longer than the straight lines by at least {longer:.1e} m")
    assert longer > 1e-3
    assert sl < 1e-9 and sr < 1e-9
    assert cl < 1e-7 and cr < 5e-4
    assert min(smax, cmax) > 0.01


@pytest.mark.parametrize("fname", sorted(UNSUPPORTED))
def test_unsupported_elements_are_named(built, fname):
    import lumbarfdk

    out = built[0]
    with pytest.raises(ValueError, match=UNSUPPORTED[fname]):
        lumbarfdk.load_model(str(out / fname))
