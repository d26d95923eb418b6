"""The OpenSim side of the export: runs in its own process (imports ``opensim``, never CasADi).

::

    python -m lumbarfdk.opensim_io.osim_build build JOB.json OUTDIR
        JOB = {"model": spec (lumbarfdk.opensim_io.spec.model_spec), "model_file": "lumbarfdk.osim",
               "tables": {file name: {"labels": [...], "times": [...], "rows": [[...]], "metadata": {...}}}}
        writes OUTDIR/<model_file> (opensim.Model.printToXML) and every table with
        opensim.STOFileAdapter.
    python -m lumbarfdk.opensim_io.osim_build evaluate MODEL.osim REQUEST.json OUT.json
        OpenSim's own numbers at given poses, for the tests (see :func:`evaluate`).
    python -m lumbarfdk.opensim_io.osim_build read MODEL.osim OUT.json
        The model as plain data, for the import (see :func:`read`).
    python -m lumbarfdk.opensim_io.osim_build serve MODEL.osim SETUP.json FD
        OpenSim's StaticOptimization, one pose per request line on stdin, answers on file
        descriptor FD (see :class:`StaticOptimizationServer`, used by
        :mod:`lumbarfdk.opensim_io.oracle`).

The ``opensim`` wheel bundles ``libcasadi.so.3.7`` of another CasADi version than ours; two
libraries of one soname cannot live in one process, hence the separate process.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np


def _osim():
    import opensim

    return opensim


def _vec3(v):
    osim = _osim()
    return osim.Vec3(float(v[0]), float(v[1]), float(v[2]))


def build(spec: dict):
    """``opensim.Model`` from a :func:`lumbarfdk.opensim_io.spec.model_spec` description."""
    osim = _osim()
    m = osim.Model()
    m.setName(spec["name"])
    m.setGravity(_vec3(spec["gravity"]))
    bodies = {"ground": m.getGround()}
    for b in spec["bodies"]:
        I = b["inertia"]
        body = osim.Body(b["name"], b["mass"], _vec3(b["com"]), osim.Inertia(*[float(x) for x in I]))
        m.addBody(body)
        bodies[b["name"]] = body
    for j in spec["joints"]:
        args = (j["name"], bodies[j["parent"]], _vec3(j["loc_parent"]), _vec3(j["ori_parent"]),
                bodies[j["child"]], _vec3(j["loc_child"]), _vec3(j["ori_child"]))
        if j["type"] == "custom":
            st = osim.SpatialTransform()
            n_rot = sum(1 for a in j["axes"] if a["coordinate"].split("_")[-1].startswith("r")
                        or a["coordinate"] == "Abs_r3")
            for k, a in enumerate(j["axes"]):
                # transform axes 0-2 are the rotations (in order), 3-5 the translations
                idx = k if k < n_rot else 3 + (k - n_rot)
                ta = st.updTransformAxis(idx)
                ta.setCoordinateNames(osim.ArrayStr(a["coordinate"], 1))
                ta.setAxis(_vec3(a["axis"]))
                ta.set_function(osim.LinearFunction(1.0, 0.0))
            # unused rotation axes (the Abdomen's single one): complete an orthonormal set
            used = [np.asarray(a["axis"], float) for k, a in enumerate(j["axes"]) if k < n_rot]
            spare = [e for e in np.eye(3) if all(abs(float(e @ u)) < 0.5 for u in used)]
            for idx in range(n_rot, 3):
                st.updTransformAxis(idx).setAxis(_vec3(spare[idx - n_rot]))
            joint = osim.CustomJoint(*args, st)
        elif j["type"] == "pin":
            joint = osim.PinJoint(*args)
        elif j["type"] == "weld":
            joint = osim.WeldJoint(*args)
        else:
            raise ValueError(f"joint {j['name']}: unknown type {j['type']!r}")
        m.addJoint(joint)
        coords = {c["name"]: c for c in j["coordinates"]}
        for k in range(joint.numCoordinates()):
            c = joint.upd_coordinates(k)
            if j["type"] == "pin":
                c.setName(j["coordinates"][0]["name"])
            d = coords[c.getName()]
            c.setDefaultValue(d["default"])
            c.setRangeMin(d["range"][0])
            c.setRangeMax(d["range"][1])
            c.setDefaultClamped(False)
            c.setDefaultLocked(bool(d["locked"]))
    cp = spec["coupler"]
    cc = osim.CoordinateCouplerConstraint()
    cc.setName(cp["name"])
    names = osim.ArrayStr()
    for n in cp["independent"]:
        names.append(n)
    cc.setIndependentCoordinateNames(names)
    cc.setDependentCoordinateName(cp["dependent"])
    coefs = osim.Vector(len(cp["coefficients"]), 0.0)
    for k, v in enumerate(cp["coefficients"]):
        coefs.set(k, float(v))
    cc.setFunction(osim.MultivariatePolynomialFunction(coefs, len(cp["independent"]), cp["order"]))
    m.addConstraint(cc)
    for b in spec["bushings"]:
        f = osim.ExpressionBasedBushingForce(b["name"], bodies[b["body1"]], _vec3(b["loc1"]), osim.Vec3(0),
                                             bodies[b["body2"]], _vec3(b["loc2"]), osim.Vec3(0))
        ex = b["expressions"]
        f.setMxExpression(ex["Mx"])
        f.setMyExpression(ex["My"])
        f.setMzExpression(ex["Mz"])
        f.setFxExpression(ex["Fx"])
        f.setFyExpression(ex["Fy"])
        f.setFzExpression(ex["Fz"])
        f.set_rotational_damping(osim.Vec3(0))
        f.set_translational_damping(osim.Vec3(0))
        m.addForce(f)
    wraps = {}
    for w in spec["wrap_objects"]:
        obj = osim.WrapSphere() if w["type"] == "sphere" else osim.WrapCylinder()
        if w["type"] == "cylinder":
            obj.set_length(w["length"])
        obj.setName(w["name"])
        obj.set_radius(w["radius"])
        obj.set_translation(_vec3(w["translation"]))
        obj.set_xyz_body_rotation(_vec3(w["xyz_body_rotation"]))
        obj.set_quadrant(w["quadrant"])
        bodies[w["body"]].addWrapObject(obj)
        wraps[w["name"]] = obj
    for mu in spec["muscles"]:
        mus = osim.Millard2012EquilibriumMuscle(mu["name"], mu["max_isometric_force"], mu["optimal_fiber_length"],
                                                mu["tendon_slack_length"], 0.0)
        mus.set_ignore_tendon_compliance(True)
        mus.set_ignore_activation_dynamics(True)
        mus.set_fiber_damping(0.0)
        for p in mu["points"]:
            mus.addNewPathPoint(p["name"], bodies[p["body"]], _vec3(p["pos"]))
        path = mus.updGeometryPath()
        for w in mu["wraps"]:
            path.addPathWrap(wraps[w["object"]])
            pw = path.updWrapSet().get(path.getWrapSet().getSize() - 1)
            pw.set_range(0, int(w["range"][0]))
            pw.set_range(1, int(w["range"][1]))
        m.addForce(mus)
    # muscle groups (ours: group, subgroup, side) as ForceSet object groups, read back by the import
    fs = m.updForceSet()
    made = set()
    for mu in spec["muscles"]:
        for g in mu.get("groups", []):
            if g not in made:
                fs.addGroup(g)
                made.add(g)
            fs.addObjectToGroup(g, mu["name"])
    for a in spec["actuators"]:
        act = osim.CoordinateActuator(a["coordinate"])
        act.setName(a["name"])
        act.setOptimalForce(a["optimal_force"])
        m.addForce(act)
    m.finalizeConnections()
    return m


def write_table(path: str, table: dict):
    """A .mot/.sto file through OpenSim's own writer (TimeSeriesTable + STOFileAdapter)."""
    osim = _osim()
    t = osim.TimeSeriesTable()
    labels = osim.StdVectorString()
    for lab in table["labels"]:
        labels.append(lab)
    t.setColumnLabels(labels)
    for time, row in zip(table["times"], table["rows"]):
        r = osim.RowVector(len(row), 0.0)
        for k, v in enumerate(row):
            r[k] = float(v)
        t.appendRow(float(time), r)
    for key, value in table.get("metadata", {}).items():
        t.addTableMetaDataString(key, str(value))
    osim.STOFileAdapter.write(t, path)


def run_build(job_path: str, outdir: str):
    import os

    with open(job_path) as fh:
        job = json.load(fh)
    model = build(job["model"])
    model.printToXML(os.path.join(outdir, job["model_file"]))
    for name, table in job.get("tables", {}).items():
        write_table(os.path.join(outdir, name), table)


# --------------------------------------------------------------------------- evaluation (tests)
def evaluate(model_path: str, request: dict) -> dict:
    """OpenSim's numbers at the poses ``request["poses"]`` (dicts coordinate -> value, SI).

    Per pose: ``gravity`` (inverse dynamics with gravity only, zero speeds and
    accelerations, per coordinate), ``bushing`` (generalized forces of the bushings alone:
    minus their inverse dynamics with gravity off), ``lengths`` and ``moment_arms`` (per
    muscle; moment arms by ``Muscle.computeMomentArm`` about ``request["moment_arm_coordinates"]``;
    with ``request["disable_coupler"]`` the Abdomen coupler is not enforced, so that each is
    the partial derivative, see docs/opensim.md), ``transforms`` (ground
    pose of each body: rotation row-major, position), plus the model's masses and centres of
    mass and the OpenSim log lines of loading and initialising the model.
    """
    osim = _osim()
    import tempfile, os

    log = tempfile.NamedTemporaryFile(suffix=".log", delete=False)
    log.close()
    osim.Logger.addFileSink(log.name)
    model = osim.Model(model_path)
    log_model = osim.Model(model_path)
    log_model.initSystem()  # the log of the model as saved, before any change below
    if request.get("disable_coupler"):
        for i in range(model.getConstraintSet().getSize()):
            model.getConstraintSet().get(i).set_isEnforced(False)
    state = model.initSystem()
    osim.Logger.removeFileSink()
    with open(log.name) as fh:
        log_lines = fh.read().splitlines()
    os.unlink(log.name)
    coords = model.getCoordinateSet()
    cnames = [coords.get(i).getName() for i in range(coords.getSize())]
    forces = model.getForceSet()
    muscles = model.getMuscles()
    mnames = [muscles.get(i).getName() for i in range(muscles.getSize())]
    bodies = model.getBodySet()
    out = {"coordinates": cnames, "muscles": mnames, "log": log_lines, "poses": [],
           "bodies": {bodies.get(i).getName(): {"mass": bodies.get(i).getMass(),
                                                "com": list(bodies.get(i).getMassCenter().to_numpy())}
                      for i in range(bodies.getSize())}}
    out["mass_total"] = model.getTotalMass(state)
    ma_coords = request.get("moment_arm_coordinates", [])
    ids = osim.InverseDynamicsSolver(model)

    def set_pose(pose):
        for name, value in pose.items():
            c = coords.get(name)
            locked = c.getLocked(state)
            if locked:
                c.setLocked(state, False)
            c.setValue(state, float(value), False)
            if locked:
                c.setLocked(state, True)
        model.realizePosition(state)

    def enable(which):
        for i in range(forces.getSize()):
            f = forces.get(i)
            f.setAppliesForce(state, which(f))

    for pose in request["poses"]:
        set_pose(pose)
        rec = {}
        # gravity only (the generalized force needed to hold the pose)
        enable(lambda f: False)
        grav = _id(model, ids, state, cnames)
        rec["gravity"] = grav
        # gravity and bushings: inverse dynamics is linear in the applied forces
        enable(lambda f: f.getConcreteClassName() == "ExpressionBasedBushingForce")
        both = _id(model, ids, state, cnames)
        rec["bushing"] = {k: -(both[k] - grav[k]) for k in cnames}
        enable(lambda f: True)
        model.realizePosition(state)
        rec["lengths"] = [muscles.get(i).getLength(state) for i in range(len(mnames))]
        rec["moment_arms"] = {}
        for cn in ma_coords:
            rec["moment_arms"][cn] = [muscles.get(i).computeMomentArm(state, coords.get(cn)) for i in range(len(mnames))]
        model.realizePosition(state)
        tr = {}
        for i in range(bodies.getSize()):
            b = bodies.get(i)
            X = b.getTransformInGround(state)
            R = X.R()
            tr[b.getName()] = {"R": [R.get(r, c) for r in range(3) for c in range(3)],
                               "p": list(X.p().to_numpy())}
        rec["transforms"] = tr
        rec["coordinate_values"] = {n: coords.get(n).getValue(state) for n in cnames}
        out["poses"].append(rec)
    return out


def _u_indices(model, state, cnames) -> dict:
    """Index of each coordinate's generalized speed in the state's U."""
    osim = _osim()
    coords = model.getCoordinateSet()
    out = {}
    for name in cnames:
        state.setU(osim.Vector(state.getNU(), 0.0))
        coords.get(name).setSpeedValue(state, 1.0)
        u = state.getU().to_numpy()
        (idx,) = np.flatnonzero(u == 1.0)
        out[name] = int(idx)
    state.setU(osim.Vector(state.getNU(), 0.0))
    return out


def _id(model, ids, state, cnames):
    """Inverse dynamics (zero speeds and accelerations) per coordinate name."""
    osim = _osim()
    nu = state.getNU()
    if not hasattr(model, "_u_index"):
        model._u_index = _u_indices(model, state, cnames)
    state.setU(osim.Vector(nu, 0.0))
    tau = ids.solve(state, osim.Vector(nu, 0.0)).to_numpy()
    return {name: float(tau[model._u_index[name]]) for name in cnames}


# --------------------------------------------------------------------------- reading (import)
def _frame(frame) -> dict:
    """A joint's parent or child frame: the body it is fixed to and its offset (R row-major, p)."""
    osim = _osim()
    pof = osim.PhysicalOffsetFrame.safeDownCast(frame)
    if pof is None:
        return {"body": frame.getName(), "R": list(np.eye(3).ravel()), "p": [0.0, 0.0, 0.0]}
    base = pof.getParentFrame()
    if osim.PhysicalOffsetFrame.safeDownCast(base) is not None:
        raise ValueError(f"frame {pof.getName()}: offset frames of offset frames are not supported")
    X = pof.findTransformInBaseFrame()
    R = X.R()
    return {"body": base.getName(), "R": [R.get(r, c) for r in range(3) for c in range(3)],
            "p": list(X.p().to_numpy())}


def _function(f) -> dict:
    osim = _osim()
    name = f.getConcreteClassName()
    if name == "LinearFunction":
        lf = osim.LinearFunction.safeDownCast(f)
        return {"type": name, "slope": lf.getSlope(), "intercept": lf.getIntercept()}
    if name == "Constant":
        return {"type": name, "value": osim.Constant.safeDownCast(f).getValue()}
    return {"type": name}


def read(model_path: str) -> dict:
    """The parts of an OpenSim model that :mod:`lumbarfdk.opensim_io.importer` converts, as
    plain data; every element of another kind is listed under ``other`` (by class and name)
    for the importer to refuse."""
    osim = _osim()
    m = osim.Model(model_path)
    m.initSystem()
    out = {"name": m.getName(), "gravity": list(m.getGravity().to_numpy()), "bodies": [], "joints": [],
           "constraints": [], "muscles": [], "wrap_objects": [], "bushings": [], "actuators": [], "other": []}
    bodies = m.getBodySet()
    for i in range(bodies.getSize()):
        b = bodies.get(i)
        I = b.getInertia()
        mo, pr = I.getMoments().to_numpy(), I.getProducts().to_numpy()
        out["bodies"].append({"name": b.getName(), "mass": b.getMass(), "com": list(b.getMassCenter().to_numpy()),
                              "inertia": [mo[0], mo[1], mo[2], pr[0], pr[1], pr[2]]})
        ws = b.getWrapObjectSet()
        for k in range(ws.getSize()):
            w = ws.get(k)
            rec = {"name": w.getName(), "type": w.getConcreteClassName(), "body": b.getName(),
                   "translation": list(w.get_translation().to_numpy()),
                   "xyz_body_rotation": list(w.get_xyz_body_rotation().to_numpy()), "quadrant": w.get_quadrant()}
            if rec["type"] == "WrapSphere":
                rec["radius"] = osim.WrapSphere.safeDownCast(w).get_radius()
            elif rec["type"] == "WrapCylinder":
                c = osim.WrapCylinder.safeDownCast(w)
                rec["radius"], rec["length"] = c.get_radius(), c.get_length()
            out["wrap_objects"].append(rec)
    joints = m.getJointSet()
    for i in range(joints.getSize()):
        j = joints.get(i)
        rec = {"name": j.getName(), "type": j.getConcreteClassName(), "parent": _frame(j.getParentFrame()),
               "child": _frame(j.getChildFrame()), "coordinates": [], "axes": []}
        for k in range(j.numCoordinates()):
            c = j.get_coordinates(k)
            rec["coordinates"].append({"name": c.getName(), "default": c.getDefaultValue(),
                                       "range": [c.getRangeMin(), c.getRangeMax()], "locked": c.getDefaultLocked(),
                                       "motion_type": c.getMotionType()})
        cj = osim.CustomJoint.safeDownCast(j)
        if cj is not None:
            st = cj.getSpatialTransform()
            for k in range(6):
                ta = st.getTransformAxis(k)
                names = ta.getCoordinateNamesInArray()
                rec["axes"].append({"index": k, "coordinates": [names.get(n) for n in range(names.getSize())],
                                    "axis": list(ta.getAxis().to_numpy()), "function": _function(ta.get_function())})
        out["joints"].append(rec)
    cs = m.getConstraintSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        rec = {"name": c.getName(), "type": c.getConcreteClassName(), "enforced": c.get_isEnforced()}
        cc = osim.CoordinateCouplerConstraint.safeDownCast(c)
        if cc is not None:
            ind = cc.getIndependentCoordinateNames()
            rec.update(dependent=cc.getDependentCoordinateName(), independent=[ind.get(k) for k in range(ind.getSize())],
                       function=_function(cc.getFunction()))
            mp = osim.MultivariatePolynomialFunction.safeDownCast(cc.getFunction())
            if mp is not None:
                rec["function"].update(coefficients=list(mp.getCoefficients().to_numpy()), order=mp.getOrder(),
                                       dimension=mp.getDimension())
        out["constraints"].append(rec)
    fs = m.getForceSet()
    for i in range(fs.getSize()):
        f = fs.get(i)
        kind = f.getConcreteClassName()
        groups = osim.ArrayStr()
        fs.getGroupNamesContaining(f.getName(), groups)
        groups = [groups.get(k) for k in range(groups.getSize())]
        mus = osim.Muscle.safeDownCast(f)
        if mus is not None:
            rec = {"name": f.getName(), "type": kind, "groups": groups, "max_isometric_force": mus.getMaxIsometricForce(),
                   "optimal_fiber_length": mus.getOptimalFiberLength(), "tendon_slack_length": mus.getTendonSlackLength(),
                   "pennation": mus.getPennationAngleAtOptimalFiberLength(), "points": [], "wraps": [], "other_points": []}
            rec["rigid_tendon"] = bool(mus.get_ignore_tendon_compliance())
            path = mus.getGeometryPath()
            pps = path.getPathPointSet()
            for k in range(pps.getSize()):
                pp = pps.get(k)
                if pp.getConcreteClassName() != "PathPoint":
                    rec["other_points"].append(f"{pp.getConcreteClassName()} {pp.getName()}")
                    continue
                rec["points"].append({"name": pp.getName(), "body": pp.getParentFrame().getName(),
                                      "pos": list(osim.PathPoint.safeDownCast(pp).get_location().to_numpy())})
            ws = path.getWrapSet()
            for k in range(ws.getSize()):
                w = ws.get(k)
                rec["wraps"].append({"object": w.getWrapObjectName(), "range": [w.get_range(0), w.get_range(1)],
                                     "method": w.getMethodName()})
            out["muscles"].append(rec)
        elif kind == "ExpressionBasedBushingForce":
            out["bushings"].append({"name": f.getName()})
        elif kind == "CoordinateActuator":
            out["actuators"].append({"name": f.getName(), "coordinate": osim.CoordinateActuator.safeDownCast(f).get_coordinate()})
        else:
            out["other"].append(f"{kind} {f.getName()}")
    for label, cset in (("controller", m.getControllerSet()), ("contact geometry", m.getContactGeometrySet()),
                        ("marker", m.getMarkerSet()), ("probe", m.getProbeSet())):
        for i in range(cset.getSize()):
            out["other"].append(f"{label} {cset.get(i).getName()}")
    return out


# --------------------------------------------------------------------------- static optimization
SO_ACTUATOR_PREFIX = "so_reserve_"


class StaticOptimizationServer:
    """OpenSim's ``StaticOptimization`` (through ``AnalyzeTool``) on an exported model, one pose
    per request; the model is loaded once.

    ``setup`` (JSON): ``translation_actuator_force`` (optimal force of the exported
    translational CoordinateActuators), ``reserve_force`` (optimal force of a reserve
    CoordinateActuator added on every rotation in ``reserve_coordinates``), ``iap`` (body1,
    point1, body2, point2: a constant push between the two points, IAP), ``hands`` (body names
    each pushed down with the hand load), ``lock`` (coordinates to lock besides those locked in
    the file), ``convergence`` (the analysis' optimizer_convergence_criterion, or a list tried in order
    until OpenSim reports success), ``max_iterations`` (optimizer_max_iterations),
    ``control_scale`` (sigma, default 1: the problem in controls sigma times ours, see below).

    The model is adapted so that OpenSim solves exactly our problem: the coordinate couplers
    are not enforced and ``lock`` is locked (the Abdomen held on L5, as our moment arms);
    muscles are ideal force generators (``use_muscle_physiology = false``: force =
    activation * max_isometric_force, set per request to our Fmax*FL(l) at the pose, controls
    0..1); every other force (bushings, gravity, IAP, hand loads) is applied as the model
    computes it (``use_model_force_set = true``); the objective is the sum of squared controls
    (activation exponent 2) over muscles and coordinate actuators.

    ``control_scale`` sigma writes the same problem in controls sigma times larger: muscle
    controls in [0, sigma] with max_isometric_force / sigma, optimal forces of the actuators
    and reserves / sigma. Forces, minimizer and constraints are unchanged and the objective
    is sigma^2 times ours; the controls are divided by sigma before they are returned. It
    exists because OpenSim's IPOPT tolerances (the convergence criterion, absolute, in
    control units; StaticOptimization exposes no other setting) then bound a sigma times
    smaller activation error, where a tighter criterion makes OpenSim fail (see
    lumbarfdk.opensim_io.oracle).
    """

    POSE_TIME = 0.02  # the analysed row of the motion (six identical rows 0.01 s apart)

    def __init__(self, model_path: str, setup: dict, workdir: str):
        osim = _osim()
        self.workdir = workdir
        self.setup = setup
        m = osim.Model(model_path)
        self.scale = sigma = float(setup.get("control_scale", 1.0))
        for i in range(m.getConstraintSet().getSize()):
            m.getConstraintSet().get(i).set_isEnforced(False)
        coords = m.getCoordinateSet()
        for name in setup.get("lock", []):
            coords.get(name).setDefaultLocked(True)
        forces = m.getForceSet()
        self.muscles = [m.getMuscles().get(i).getName() for i in range(m.getMuscles().getSize())]
        for name in self.muscles:
            mus = m.getMuscles().get(name)
            millard = osim.Millard2012EquilibriumMuscle.safeDownCast(mus)
            if millard is not None:
                millard.set_minimum_activation(0.0)  # its default 0.01 would bound the controls
            mus.setMinControl(0.0)
            mus.setMaxControl(sigma)
        self.translation_actuators = []
        for i in range(forces.getSize()):
            act = osim.CoordinateActuator.safeDownCast(forces.get(i))
            if act is not None:
                act.setOptimalForce(float(setup["translation_actuator_force"]) / sigma)
                act.setMinControl(-math.inf)
                act.setMaxControl(math.inf)
                self.translation_actuators.append(act.getName())
        self.reserves = []
        for cname in setup.get("reserve_coordinates", []):
            act = osim.CoordinateActuator(cname)
            act.setName(SO_ACTUATOR_PREFIX + cname)
            act.setOptimalForce(float(setup["reserve_force"]) / sigma)
            act.setMinControl(-math.inf)
            act.setMaxControl(math.inf)
            m.addForce(act)
            self.reserves.append(act.getName())
        iap = setup.get("iap")
        if iap:
            self.iap = osim.ExpressionBasedPointToPointForce(iap["body1"], _vec3(iap["point1"]), iap["body2"],
                                                             _vec3(iap["point2"]), "0")
            self.iap.setName("intra_abdominal_pressure")
            m.addForce(self.iap)
        self.hands = []
        for body in setup.get("hands", []):
            f = osim.PrescribedForce(f"hand_load_{body}", m.getBodySet().get(body))
            f.setPointIsInGlobalFrame(False)
            f.setForceIsInGlobalFrame(True)
            f.setPointFunctions(osim.Constant(0.0), osim.Constant(0.0), osim.Constant(0.0))
            f.setForceFunctions(osim.Constant(0.0), osim.Constant(0.0), osim.Constant(0.0))
            m.addForce(f)
            self.hands.append(f)
        m.finalizeConnections()
        self.model = m
        self._keep = []  # every request's model copy, tool and motion stay alive (see solve)

    def solve(self, request: dict) -> dict:
        """``request``: ``coordinates`` (name -> value, SI: rad and m, every coordinate),
        ``max_isometric_force`` (one per muscle, in model order), ``iap_N``, ``hand_N`` (per
        hand, downward). Returns controls of muscles, translation actuators and reserves,
        OpenSim's actuator forces (its ForceReporter), the constraint violation and the time."""
        import os
        import time

        osim = _osim()
        t0 = time.perf_counter()
        m = self.model
        coords = m.getCoordinateSet()
        names = [coords.get(i).getName() for i in range(coords.getSize())]
        values = request["coordinates"]
        missing = [n for n in names if n not in values]
        if missing:
            raise ValueError(f"coordinates: missing {missing}")
        for n in names:
            coords.get(n).setDefaultValue(float(values[n]))
        fmax = request["max_isometric_force"]
        if len(fmax) != len(self.muscles):
            raise ValueError(f"max_isometric_force: {len(fmax)} values for {len(self.muscles)} muscles")
        for name, f in zip(self.muscles, fmax):
            m.getMuscles().get(name).setMaxIsometricForce(float(f) / self.scale)
        if self.setup.get("iap"):
            self.iap.setExpression(repr(-float(request.get("iap_N", 0.0))))  # negative: pushes apart
        for f in self.hands:
            f.setForceFunctions(osim.Constant(0.0), osim.Constant(-float(request.get("hand_N", 0.0))),
                                osim.Constant(0.0))
        m.finalizeFromProperties()
        # the pose as a motion: six identical rows (the quintic GCV splines of the analysis need
        # six points), so the target speeds and accelerations are zero
        mot = os.path.join(self.workdir, "pose.mot")
        rows = 6
        table = {"labels": names, "times": [0.01 * k for k in range(rows)],
                 "rows": [[float(values[n]) for n in names]] * rows, "metadata": {"inDegrees": "no"}}
        write_table(mot, table)
        ladder = self.setup.get("convergence", [1e-4])
        ladder = ladder if isinstance(ladder, list) else [ladder]
        tried = []
        for convergence in ladder:
            answer = self._run(mot, names, convergence)
            tried.append({"convergence": convergence, "failed": answer["failed"]})
            if not answer["failed"]:
                break
        answer["tried"] = tried
        answer["time_s"] = time.perf_counter() - t0
        return answer

    def _run(self, mot: str, names, convergence: float) -> dict:
        """One StaticOptimization of the motion ``mot`` at OpenSim convergence criterion
        ``convergence``."""
        import os

        osim = _osim()
        # A fresh copy of the adapted model, analysis and tool per request, all kept alive: reusing
        # one model and tool for a third run, or deleting a used tool, crashes OpenSim 4.6.
        m = self.model.clone()
        so = osim.StaticOptimization()
        so.setName("static_optimization")
        so.setUseModelForceSet(True)
        so.setActivationExponent(2.0)
        so.setUseMusclePhysiology(False)
        so.setConvergenceCriterion(float(convergence))
        so.setMaxIterations(int(self.setup.get("max_iterations", 100)))
        m.addAnalysis(so)  # AnalyzeTool runs the model's analyses
        state = m.initSystem()
        motion = osim.Storage(mot)
        tool = osim.AnalyzeTool()
        tool.setName("oracle")
        tool.setToolOwnsModel(False)
        tool.setModel(m)
        tool.setLowpassCutoffFrequency(-1.0)
        tool.setInitialTime(self.POSE_TIME)
        tool.setFinalTime(self.POSE_TIME)
        tool.setSolveForEquilibrium(False)
        tool.setResultsDir(self.workdir)
        tool.setPrintResultFiles(False)
        tool.setStatesFromMotion(state, motion, False)  # speeds: spline derivatives (0)
        self._keep.append((m, tool, motion))
        log = os.path.join(self.workdir, "so.log")
        osim.Logger.addFileSink(log)
        try:
            tool.run()
        finally:
            osim.Logger.removeFileSink()
        log_lines = []
        if os.path.exists(log):
            with open(log) as fh:
                log_lines = fh.read().splitlines()
            os.unlink(log)
        res = osim.StaticOptimization.safeDownCast(m.getAnalysisSet().get("static_optimization"))
        act = res.getActivationStorage()
        labels = list(act.getColumnLabels().get(i) for i in range(act.getColumnLabels().getSize()))
        if act.getSize() != 1:
            raise RuntimeError(f"static optimization recorded {act.getSize()} frames, expected 1")
        controls = dict(zip(labels[1:], list(act.getStateVector(0).getData().getAsVector().to_numpy())))
        fst = res.getForceStorage()
        flabels = list(fst.getColumnLabels().get(i) for i in range(fst.getColumnLabels().getSize()))
        forces = dict(zip(flabels[1:], list(fst.getStateVector(0).getData().getAsVector().to_numpy())))
        violation = [ln for ln in log_lines if "Constraint violation" in ln]
        failed = [ln for ln in log_lines if "OPTIMIZATION FAILED" in ln or "could not find" in ln]
        controls = {n: v / self.scale for n, v in controls.items()}
        return {"muscles": [controls[n] for n in self.muscles],
                "translation_actuators": {n: controls[n] for n in self.translation_actuators},
                "reserves": {n[len(SO_ACTUATOR_PREFIX):]: controls[n] for n in self.reserves},
                "muscle_forces": [forces.get(n, float("nan")) for n in self.muscles],
                "performance_line": violation[-1] if violation else "", "failed": failed,
                "convergence": float(convergence)}


def serve(model_path: str, setup_path: str, out_fd: int):
    """Requests (one JSON object a line) on stdin; one JSON answer a line on ``out_fd``
    (stdout is left to OpenSim's and IPOPT's own printing)."""
    import os
    import tempfile
    import traceback

    with open(setup_path) as fh:
        setup = json.load(fh)
    out = os.fdopen(out_fd, "w", buffering=1)
    with tempfile.TemporaryDirectory(prefix="lumbarfdk-so-") as work:
        try:
            server = StaticOptimizationServer(model_path, setup, work)
            out.write(json.dumps({"ready": True, "muscles": server.muscles}) + "\n")
        except Exception as exc:  # noqa: BLE001 - reported to the parent, which raises
            out.write(json.dumps({"error": f"{type(exc).__name__}: {exc}", "trace": traceback.format_exc()}) + "\n")
            return 1
        for line in sys.stdin:
            if not line.strip():
                continue
            try:
                answer = server.solve(json.loads(line))
            except Exception as exc:  # noqa: BLE001
                answer = {"error": f"{type(exc).__name__}: {exc}", "trace": traceback.format_exc()}
            out.write(json.dumps(answer) + "\n")
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] in (["build"], ["evaluate"], ["serve"], ["read"]):
        _osim().Logger.removeFileSink()  # no opensim.log left in the caller's working folder
    if argv[:1] == ["build"] and len(argv) == 3:
        run_build(argv[1], argv[2])
        return 0
    if argv[:1] == ["evaluate"] and len(argv) == 4:
        with open(argv[2]) as fh:
            request = json.load(fh)
        res = evaluate(argv[1], request)
        with open(argv[3], "w") as fh:
            json.dump(res, fh)
        return 0
    if argv[:1] == ["read"] and len(argv) == 3:
        with open(argv[2], "w") as fh:
            json.dump(read(argv[1]), fh)
        return 0
    if argv[:1] == ["serve"] and len(argv) == 4:
        return serve(argv[1], argv[2], int(argv[3]))
    print("usage: python -m lumbarfdk.opensim_io.osim_build build JOB.json OUTDIR | "
          "evaluate MODEL.osim REQUEST.json OUT.json | serve MODEL.osim SETUP.json FD | read MODEL.osim OUT.json", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
