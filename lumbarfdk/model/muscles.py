"""The MyoTorso muscle set: extraction from the compiled MuJoCo model, and its symbolic use.

The 210 muscles of MyoTorso (``myo_sim.load_model('myotorso')``) are MuJoCo ``general``
actuators with muscle gain/bias on spatial tendons. :func:`extract_muscle_set` reads, from the
*compiled* ``MjModel`` (so every number is the one MuJoCo uses), for each actuator in order:

* the tendon path: sites (body name, position in the body frame), wrap geoms (body name, type
  ``sphere``/``cylinder``, position and orientation in the body frame, radius, optional side
  site) and pulleys (divisor);
* the muscle parameters: ``fmax`` (``gainprm[2]``, or ``scale/acc0`` if negative), ``range``
  (``gainprm[0:2]``), ``lengthrange``, ``scale``, ``lmin``, ``lmax``, ``vmax``, ``fpmax``,
  ``fvmax`` (``gainprm[3:9]``), activation time constants (``dynprm[0:3]``), ``acc0``;
* side (``r``/``l``, from the name suffix), group and subgroup (from the name prefix).

The result is stored in ``lumbarfdk/data/myotorso_muscles.json`` (see :func:`write_muscle_set`)
and loaded by :class:`MuscleSet`, which builds the CasADi tendon lengths (via
:mod:`lumbarfdk.model.muscle_paths`) and muscle tensions (via
:mod:`lumbarfdk.model.muscle_curves`).
"""

from __future__ import annotations

import copy
import hashlib
import json
import re
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from lumbarfdk.model import muscle_curves as _curves
from lumbarfdk.model import muscle_paths as _paths

FORMAT = "lumbarfdk.muscle_set/1"
MODEL_NAME = "myotorso"
DATA_PATH = Path(__file__).resolve().parent.parent / "data" / "myotorso_muscles.json"
# corrected optimal fibre / tendon slack lengths of the degenerate muscles (issue 9), derived by
# scripts/derive_muscle_parameters.py; see the file's "rule", "why" and "sources"
PARAMETERS_PATH = Path(__file__).resolve().parent.parent / "data" / "muscle_parameters.yaml"
MUSCLE_PARAMETER_SETS = ("corrected", "source")

# files of the myo-sim package from which myo_sim.build.compose builds 'myotorso' (the muscle
# related ones first); paths relative to myo_sim.MODELS_DIR
SOURCE_FILES = (
    "torso/assets/myotorso_tendon.xml",
    "torso/assets/myotorso_muscle.xml",
    "torso/assets/myotorso_chain.xml",
    "torso/assets/myotorso_assets.xml",
)

# group key -> human-readable name
GROUP_NAMES = {
    "psoas": "Psoas major",
    "rectus_abdominis": "Rectus abdominis",
    "iliocostalis": "Iliocostalis lumborum",
    "longissimus": "Longissimus thoracis",
    "quadratus_lumborum": "Quadratus lumborum",
    "multifidus": "Multifidus",
    "external_oblique": "External oblique",
    "internal_oblique": "Internal oblique",
}

SUBGROUP_NAMES = {
    "psoas": "Psoas major",
    "rectus_abdominis": "Rectus abdominis",
    "iliocostalis_pars_lumborum": "Iliocostalis lumborum pars lumborum (IL_L*)",
    "iliocostalis_pars_thoracis": "Iliocostalis lumborum pars thoracis (IL_R*)",
    "longissimus_pars_lumborum": "Longissimus thoracis pars lumborum (LTpL_*)",
    "longissimus_pars_thoracis": "Longissimus thoracis pars thoracis (LTpT_*)",
    "quadratus_lumborum_posterior": "Quadratus lumborum, posterior fascicles (QL_post_*)",
    "quadratus_lumborum_middle": "Quadratus lumborum, middle fascicles (QL_mid_*)",
    "quadratus_lumborum_anterior": "Quadratus lumborum, anterior fascicles (QL_ant_*)",
    "multifidus_m1": "Multifidus, fascicles MF_m1*",
    "multifidus_m2": "Multifidus, fascicles MF_m2*",
    "multifidus_m3": "Multifidus, fascicles MF_m3*",
    "multifidus_m4": "Multifidus, fascicles MF_m4*",
    "multifidus_m5": "Multifidus, fascicles MF_m5*",
    "external_oblique": "External oblique",
    "internal_oblique": "Internal oblique",
}

# (regex on the name without side suffix, group, subgroup); first match wins
_GROUP_RULES = (
    (r"^Ps_", "psoas", "psoas"),
    (r"^rect_abd$", "rectus_abdominis", "rectus_abdominis"),
    (r"^IL_L\d", "iliocostalis", "iliocostalis_pars_lumborum"),
    (r"^IL_R\d", "iliocostalis", "iliocostalis_pars_thoracis"),
    (r"^LTpL_", "longissimus", "longissimus_pars_lumborum"),
    (r"^LTpT_", "longissimus", "longissimus_pars_thoracis"),
    (r"^QL_post_", "quadratus_lumborum", "quadratus_lumborum_posterior"),
    (r"^QL_mid_", "quadratus_lumborum", "quadratus_lumborum_middle"),
    (r"^QL_ant_", "quadratus_lumborum", "quadratus_lumborum_anterior"),
    (r"^MF_m1", "multifidus", "multifidus_m1"),
    (r"^MF_m2", "multifidus", "multifidus_m2"),
    (r"^MF_m3", "multifidus", "multifidus_m3"),
    (r"^MF_m4", "multifidus", "multifidus_m4"),
    (r"^MF_m5", "multifidus", "multifidus_m5"),
    (r"^EO\d", "external_oblique", "external_oblique"),
    (r"^IO\d", "internal_oblique", "internal_oblique"),
)

MJMINVAL = 1e-15


def classify(name: str) -> tuple[str, str, str]:
    """(side, group, subgroup) of a MyoTorso muscle name; raises if it is not recognised."""
    m = re.fullmatch(r"(.+)_([rl])", name)
    if not m:
        raise ValueError(f"muscle name without _r/_l side suffix: {name!r}")
    base, side = m.group(1), m.group(2)
    for pattern, group, sub in _GROUP_RULES:
        if re.search(pattern, base):
            return side, group, sub
    raise ValueError(f"muscle {name!r} matches no group rule")


# ----------------------------------------------------------------------------------------------
# extraction


def _f(x) -> float:
    return float(x)


def _fl(xs) -> list:
    return [float(v) for v in np.asarray(xs).ravel()]


def _load_mujoco_model():
    import myo_sim

    return myo_sim.load_model(MODEL_NAME)


def _provenance() -> dict:
    import mujoco
    import myo_sim

    models_dir = Path(myo_sim.MODELS_DIR)
    sha = {}
    for rel in SOURCE_FILES:
        p = models_dir / rel
        sha[rel] = hashlib.sha256(p.read_bytes()).hexdigest() if p.exists() else None
    return {
        "myo_sim_version": str(myo_sim.__version__),
        "mujoco_version": str(mujoco.__version__),
        "model": MODEL_NAME,
        "loader": f"myo_sim.load_model({MODEL_NAME!r})",
        "source_files": list(SOURCE_FILES),
        "source_sha256": sha,
        "generator": "lumbarfdk.model.muscles.extract_muscle_set",
    }


def tendon_path(m, tendon_id: int) -> list:
    """Path elements of a spatial tendon of a compiled ``MjModel`` (site/geom/pulley dicts)."""
    import mujoco

    O = mujoco.mjtObj

    def name(obj, i):
        return mujoco.mj_id2name(m, obj, int(i))

    def site_el(sid):
        return {
            "type": "site",
            "name": name(O.mjOBJ_SITE, sid),
            "body": name(O.mjOBJ_BODY, m.site_bodyid[sid]),
            "pos": _fl(m.site_pos[sid]),
        }

    tid = int(tendon_id)
    tname = name(O.mjOBJ_TENDON, tid)
    adr, num = int(m.tendon_adr[tid]), int(m.tendon_num[tid])
    path = []
    for j in range(adr, adr + num):
        wt = int(m.wrap_type[j])
        oid = int(m.wrap_objid[j])
        if wt == mujoco.mjtWrap.mjWRAP_SITE:
            path.append(site_el(oid))
        elif wt in (mujoco.mjtWrap.mjWRAP_SPHERE, mujoco.mjtWrap.mjWRAP_CYLINDER):
            gt = int(m.geom_type[oid])
            if gt == mujoco.mjtGeom.mjGEOM_SPHERE:
                gtype = "sphere"
            elif gt == mujoco.mjtGeom.mjGEOM_CYLINDER:
                gtype = "cylinder"
            else:
                raise ValueError(f"wrap geom of unsupported type {gt} in {tname}")
            mat = np.zeros(9)
            mujoco.mju_quat2Mat(mat, np.asarray(m.geom_quat[oid], float))
            sid = int(round(float(m.wrap_prm[j])))
            path.append({
                "type": "geom",
                "name": name(O.mjOBJ_GEOM, oid),
                "body": name(O.mjOBJ_BODY, m.geom_bodyid[oid]),
                "geom_type": gtype,
                "pos": _fl(m.geom_pos[oid]),
                "quat": _fl(m.geom_quat[oid]),
                "mat": _fl(mat),
                "radius": _f(m.geom_size[oid, 0]),
                "sidesite": None if sid < 0 else {
                    k: v for k, v in site_el(sid).items() if k != "type"},
            })
        elif wt == mujoco.mjtWrap.mjWRAP_PULLEY:
            path.append({"type": "pulley", "divisor": _f(m.wrap_prm[j])})
        else:
            raise ValueError(f"tendon {tname}: wrap type {wt} not supported (fixed tendon?)")
    return path


def extract_muscle_set(model=None) -> dict:
    """Extract the muscle set from the compiled MuJoCo model (default: MyoTorso from myo-sim).

    Returns a JSON-serialisable dict (see the module docstring for the fields).
    """
    import mujoco

    m = _load_mujoco_model() if model is None else model
    O = mujoco.mjtObj

    def name(obj, i):
        return mujoco.mj_id2name(m, obj, int(i))

    muscles = []
    for i in range(m.nu):
        aname = name(O.mjOBJ_ACTUATOR, i)
        if m.actuator_trntype[i] != mujoco.mjtTrn.mjTRN_TENDON:
            raise ValueError(f"actuator {aname} does not act on a tendon")
        if m.actuator_gaintype[i] != mujoco.mjtGain.mjGAIN_MUSCLE or \
                m.actuator_biastype[i] != mujoco.mjtBias.mjBIAS_MUSCLE:
            raise ValueError(f"actuator {aname} is not a MuJoCo muscle")
        gain = np.asarray(m.actuator_gainprm[i], float)
        bias = np.asarray(m.actuator_biasprm[i], float)
        if not np.array_equal(gain[:9], bias[:9]):
            raise ValueError(f"actuator {aname}: gainprm and biasprm differ (not supported)")
        gear = np.asarray(m.actuator_gear[i], float)
        if gear[0] != 1.0 or np.any(gear[1:] != 0):
            raise ValueError(f"actuator {aname}: gear {gear} (only gear 1 supported)")
        if m.actuator_forcelimited[i]:
            raise ValueError(f"actuator {aname}: force limits not supported")

        tid = int(m.actuator_trnid[i, 0])
        tname = name(O.mjOBJ_TENDON, tid)
        if m.tendon_stiffness[tid] != 0 or m.tendon_damping[tid] != 0:
            raise ValueError(f"tendon {tname} has stiffness/damping (not supported)")
        path = tendon_path(m, tid)

        force, scale = gain[2], gain[3]
        acc0 = _f(m.actuator_acc0[i])
        fmax = force if force >= 0 else scale / max(MJMINVAL, acc0)
        side, group, sub = classify(aname)
        muscles.append({
            "name": aname,
            "tendon": tname,
            "side": side,
            "group": group,
            "subgroup": sub,
            "fmax": _f(fmax),
            "range": _fl(gain[0:2]),
            "lengthrange": _fl(m.actuator_lengthrange[i]),
            "scale": _f(gain[3]),
            "lmin": _f(gain[4]),
            "lmax": _f(gain[5]),
            "vmax": _f(gain[6]),
            "fpmax": _f(gain[7]),
            "fvmax": _f(gain[8]),
            "acc0": acc0,
            "dynprm": _fl(m.actuator_dynprm[i, 0:3]),
            "ctrlrange": _fl(m.actuator_ctrlrange[i]),
            "gainprm": _fl(gain[0:9]),
            "path": path,
        })

    return {
        "format": FORMAT,
        "description": (
            "MyoTorso muscle set extracted from the compiled MuJoCo model. Lengths in m, forces "
            "in N; positions/orientations in the frame of the named body (MuJoCo body frame); "
            "quat is (w, x, y, z) and mat the row-major rotation matrix of the geom in its "
            "body. fmax = gainprm[2]; range, scale, lmin, lmax, vmax, fpmax, fvmax = gainprm[0:2], "
            "gainprm[3:9]; dynprm = (tau_act, tau_deact, tausmooth)."),
        "provenance": _provenance(),
        "group_names": dict(GROUP_NAMES),
        "subgroup_names": dict(SUBGROUP_NAMES),
        "muscles": muscles,
    }


def dumps_muscle_set(data: Mapping) -> str:
    """Deterministic JSON text (floats in shortest round-trip form, numeric lists on one line)."""
    text = json.dumps(data, indent=1, ensure_ascii=False, allow_nan=False)
    num = r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?"
    pattern = re.compile(r"\[\s*(" + num + r"(?:,\s*" + num + r")*)\s*\]")
    text = pattern.sub(lambda mm: "[" + ", ".join(s.strip() for s in mm.group(1).split(",")) + "]",
                       text)
    return text + "\n"


def write_muscle_set(path: str | Path | None = None, model=None) -> Path:
    """Extract the muscle set and write it as JSON (default: the packaged data file)."""
    path = DATA_PATH if path is None else Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(dumps_muscle_set(extract_muscle_set(model)), encoding="utf-8")
    return path


# ----------------------------------------------------------------------------------------------
# the muscle set


_PASSIVE_MODELS = {True: "source", False: "none", None: "none", "source": "source", "none": "none"}


def _passive_model(passive) -> str:
    try:
        return _PASSIVE_MODELS[passive]
    except (KeyError, TypeError):
        raise ValueError(f"passive must be 'source' or 'none' (or a bool), got {passive!r}")


class MuscleSet:
    """The muscle set: names, groups, parameters, symbolic lengths and static tensions.

    Attributes:
        names: muscle names (actuator order).
        groups, subgroups, sides: dicts name -> group key / subgroup key / ``'r'`` or ``'l'``.
        group_names: group key -> human-readable name.
        fmax, lmin, lmax, vmax, fpmax, fvmax, scale: numpy arrays (n,).
        range, lengthrange: numpy arrays (n, 2).
        optimal_length: ``L0`` per muscle (tendon length per unit normalised length).
    """

    def __init__(self, data: Mapping):
        if data.get("format") != FORMAT:
            raise ValueError(f"not a {FORMAT} muscle set")
        self.data = data
        self.muscles = list(data["muscles"])
        self.provenance = dict(data.get("provenance", {}))
        self.names = [mu["name"] for mu in self.muscles]
        self._index = {n: i for i, n in enumerate(self.names)}
        self.groups = {mu["name"]: mu["group"] for mu in self.muscles}
        self.subgroups = {mu["name"]: mu["subgroup"] for mu in self.muscles}
        self.sides = {mu["name"]: mu["side"] for mu in self.muscles}
        self.group_names = dict(data.get("group_names", GROUP_NAMES))
        self.subgroup_names = dict(data.get("subgroup_names", SUBGROUP_NAMES))

        def arr(key):
            return np.array([mu[key] for mu in self.muscles], dtype=float)

        self.fmax = arr("fmax")
        self.range = arr("range").reshape(-1, 2)
        self.lengthrange = arr("lengthrange").reshape(-1, 2)
        self.scale = arr("scale")
        self.lmin = arr("lmin")
        self.lmax = arr("lmax")
        self.vmax = arr("vmax")
        self.fpmax = arr("fpmax")
        self.fvmax = arr("fvmax")
        self.optimal_length = _curves.optimal_length(self.lengthrange, self.range)

    # -- construction ---------------------------------------------------------------------------

    @classmethod
    def load(cls, path: str | Path | None = None) -> "MuscleSet":
        """Load from JSON (default: the packaged ``lumbarfdk/data/myotorso_muscles.json``)."""
        path = DATA_PATH if path is None else Path(path)
        return cls(json.loads(Path(path).read_text(encoding="utf-8")))

    @classmethod
    def from_mujoco(cls, model=None) -> "MuscleSet":
        """Extract directly from a compiled MuJoCo model (default: MyoTorso)."""
        return cls(extract_muscle_set(model))

    def scaled(self, factor: float) -> "MuscleSet":
        """Copy with all lengths scaled by ``factor``: site/geom positions, radii, lengthrange.

        Normalised lengths (hence FL/FP at corresponding poses) are unchanged; forces are not
        scaled (scale ``fmax`` separately if wanted).
        """
        s = float(factor)
        data = copy.deepcopy(self.data)
        for mu in data["muscles"]:
            mu["lengthrange"] = [s * v for v in mu["lengthrange"]]
            for el in mu["path"]:
                if el["type"] == "site":
                    el["pos"] = [s * v for v in el["pos"]]
                elif el["type"] == "geom":
                    el["pos"] = [s * v for v in el["pos"]]
                    el["radius"] = s * el["radius"]
                    if el["sidesite"] is not None:
                        el["sidesite"]["pos"] = [s * v for v in el["sidesite"]["pos"]]
        data.setdefault("provenance", {})["scaled_by"] = s * self.provenance.get("scaled_by", 1.0)
        return MuscleSet(data)

    def with_fibre_parameters(self, table: Mapping[str, Mapping]) -> "MuscleSet":
        """Copy with new optimal fibre length ``L0`` and tendon slack length ``LT`` (m).

        ``table`` maps a muscle name without side suffix (both sides get the values) or with it
        to ``{"optimal_fibre_length_m": L0, "tendon_slack_length_m": LT}``. MuJoCo's muscle
        model has no separate L0/LT: they are expressed through ``range`` (normalised length at
        the ends of ``lengthrange``), ``range[k] = (lengthrange[k] - LT) / L0``, so
        ``normalized_length(l) = (l - LT) / L0`` exactly; ``lengthrange`` stays.
        """
        data = copy.deepcopy(self.data)
        done = set()
        for mu in data["muscles"]:
            key = mu["name"] if mu["name"] in table else mu["name"][:-2]
            if key not in table:
                continue
            L0 = float(table[key]["optimal_fibre_length_m"])
            LT = float(table[key]["tendon_slack_length_m"])
            if not (np.isfinite(L0) and np.isfinite(LT) and L0 > 0 and LT >= 0):
                raise ValueError(f"{key}: optimal_fibre_length_m must be > 0 and tendon_slack_length_m "
                                 f">= 0 (m), got {L0!r}, {LT!r}")
            lr0, lr1 = mu["lengthrange"]
            mu["range"] = [(lr0 - LT) / L0, (lr1 - LT) / L0]
            mu["gainprm"] = list(mu["range"]) + list(mu["gainprm"][2:])
            done.add(key)
        missing = sorted(set(table) - done)
        if missing:
            raise ValueError(f"muscle parameter table names unknown muscles: {missing}")
        data.setdefault("provenance", {})["fibre_parameters"] = sorted(done)
        return MuscleSet(data)

    def strength_scaled(self, factor: float) -> "MuscleSet":
        """Copy with every maximal isometric force ``fmax`` multiplied by ``factor``."""
        data = copy.deepcopy(self.data)
        for mu in data["muscles"]:
            mu["fmax"] = float(factor) * mu["fmax"]
        data.setdefault("provenance", {})["strength_scaled_by"] = float(factor) * self.provenance.get("strength_scaled_by", 1.0)
        return MuscleSet(data)

    # -- bookkeeping ----------------------------------------------------------------------------

    def __len__(self) -> int:
        return len(self.names)

    @property
    def n(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        return self._index[name]

    def indices(self, group: str | None = None, side: str | None = None,
                subgroup: str | None = None) -> list[int]:
        """Indices of the muscles matching all given filters."""
        out = []
        for i, mu in enumerate(self.muscles):
            if group is not None and mu["group"] != group:
                continue
            if subgroup is not None and mu["subgroup"] != subgroup:
                continue
            if side is not None and mu["side"] != side:
                continue
            out.append(i)
        return out

    @property
    def bodies(self) -> list[str]:
        """Names of all bodies carrying sites or wrap geoms of the muscle paths."""
        seen = []
        for mu in self.muscles:
            for el in mu["path"]:
                for b in (el.get("body"), (el.get("sidesite") or {}).get("body")):
                    if b is not None and b not in seen:
                        seen.append(b)
        return seen

    # -- symbolic -------------------------------------------------------------------------------

    def lengths(self, body_pose: Callable[[str], tuple], return_wraps: bool = False):
        """Column (n x 1) of tendon lengths; ``body_pose(name) -> (R, p)`` world pose of a body.

        With ``return_wraps`` also the column of wrap conditions (one per geom element).
        """
        return _paths.path_lengths(self.muscles, body_pose, return_wraps=return_wraps)

    def normalized_length(self, length):
        """MuJoCo's normalised muscle length for a column of tendon lengths."""
        return _curves.normalized_length(length, self.lengthrange, self.range)

    def active_force(self, length):
        """Maximal active tension ``fmax * FL`` [N] per muscle (= -mju_muscleGain at vel 0)."""
        return _curves.active_force_length(length, self.fmax, self.lengthrange, self.range,
                                           self.lmin, self.lmax)

    active_force_length = active_force

    def passive_force(self, length, model="source"):
        """Passive tension [N] per muscle: ``'source'`` (= -mju_muscleBias) or ``'none'`` (0)."""
        model = _passive_model(model)
        if model == "none":
            return 0 * _curves._cas(length)
        return _curves.passive_force(length, self.fmax, self.lengthrange, self.range,
                                     self.lmax, self.fpmax)

    def force(self, length, activation, passive="source"):
        """Static tension ``a * fmax * FL(l) + FP(l)`` [N] (positive pulling).

        ``passive``: ``'source'``/``True`` (MuJoCo curve) or ``'none'``/``False``.
        """
        act = _curves._cas(activation) * self.active_force(length)
        if _passive_model(passive) == "none":
            return act
        return act + self.passive_force(length, "source")


def load_fibre_parameters(path: str | Path | None = None) -> dict:
    """The corrected-parameter table (``lumbarfdk/data/muscle_parameters.yaml``): name -> entry."""
    import yaml

    path = PARAMETERS_PATH if path is None else Path(path)
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, dict) or data.get("format") != "lumbarfdk.muscle_parameters/1":
        raise ValueError(f"{path}: not a lumbarfdk.muscle_parameters/1 file")
    return dict(data["muscles"])


def load_muscle_set(path: str | Path | None = None) -> MuscleSet:
    """Shortcut for :meth:`MuscleSet.load`."""
    return MuscleSet.load(path)


def path_lengths(muscle_set, body_pose, return_wraps=False):
    """Tendon lengths of a muscle set (dict, :class:`MuscleSet` or list of muscles)."""
    return _paths.path_lengths(muscle_set, body_pose, return_wraps=return_wraps)


__all__ = [
    "GROUP_NAMES", "MUSCLE_PARAMETER_SETS", "SUBGROUP_NAMES", "MuscleSet", "classify", "dumps_muscle_set",
    "load_fibre_parameters",
    "extract_muscle_set", "load_muscle_set", "path_lengths", "write_muscle_set",
]
