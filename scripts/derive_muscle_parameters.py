"""Derive the corrected force-length parameters of MyoTorso's 16 degenerate muscles (issue 9).

Writes ``lumbarfdk/data/muscle_parameters.yaml``. Run from the repository root:

    .venv/bin/python scripts/derive_muscle_parameters.py

What it does (all lengths in metres, at the source size, i.e. ``load_model(scaled=False)``):

1. From the packaged MuJoCo parameters it computes, for every muscle, MuJoCo's optimal fibre
   length ``L0 = (lengthrange[1] - lengthrange[0]) / (range[1] - range[0])`` and tendon slack
   length ``LT = lengthrange[0] - range[0] * L0`` (normalised length ``L = (l - LT) / L0``).
2. It sweeps the model's range of motion, one axis at a time: every level at the same fraction
   of its URDF limit in flexion-extension (rz), then lateral bend (rx), then axial twist (ry),
   41 fractions from -1 to 1 each, translations 0; and records each muscle-tendon length's
   minimum, maximum and neutral (all coordinates 0) value.
3. For the 16 muscles per side that the issue and the upstream maintainers (MyoHub/myo_sim,
   torso README changelog of 2026-08-02: "severely-inflated muscles (L0 5-30x anatomical)") list
   as degenerate, it replaces L0 and LT by a documented rule (the published per-muscle values of
   Christophy et al. 2012's Lumbar_C_238.osim were not available to us in numbers):

       L0 = l_max - l_min,        LT = (l_max + l_min) / 2 - L0

   i.e. the muscle's whole excursion over the model's range of motion maps onto normalised
   fibre lengths 0.5 ... 1.5 (where MuJoCo's active force-length curve is at or above half of its
   peak) and the middle of the excursion onto the optimum 1.0. The rule uses only the model's own
   geometry, no validation number.

The right and left muscles get the same values (the model mirrors left onto right).
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path

import numpy as np
import yaml

import lumbarfdk

OUT = Path(__file__).resolve().parents[1] / "lumbarfdk" / "data" / "muscle_parameters.yaml"

DEGENERATE = ("Ps_L1_VB", "Ps_L1_L2_IVD", "IL_R5", "LTpT_T5", "LTpL_L4", "QL_post_I.3-L3",
              "QL_mid_L3-12.2", "QL_ant_I.2-T12", "MF_m2t.1", "MF_m3t.1", "MF_m3t.2", "MF_m3t.3",
              "MF_m4s", "MF_m5s", "MF_m4.laminar", "EO4")

N_FRACTIONS = 41


def range_of_motion_lengths(model):
    """(neutral, minimum, maximum) muscle-tendon lengths (210,) over the one-axis RoM sweeps."""
    lo, hi = model.coordinate_limits()
    names = model.coordinate_names
    rows = []
    for axis in ("rz", "rx", "ry"):
        idx = [i for i, n in enumerate(names) if n.endswith("_" + axis)]
        for f in np.linspace(-1.0, 1.0, N_FRACTIONS):
            q = np.zeros(model.n_q)
            for i in idx:
                q[i] = f * hi[i] if f > 0 else -f * lo[i]
            rows.append(model.muscle_lengths(q))
    L = np.array(rows)
    return model.muscle_lengths(np.zeros(model.n_q)), L.min(axis=0), L.max(axis=0)


def derive():
    model = lumbarfdk.load_model(scaled=False, muscle_parameters="source")
    ms = model.muscles
    L0 = ms.optimal_length
    LT = ms.lengthrange[:, 0] - ms.range[:, 0] * L0
    l_n, l_min, l_max = range_of_motion_lengths(model)
    entries = {}
    for base in DEGENERATE:
        i = ms.index(base + "_r")
        new_L0 = float(l_max[i] - l_min[i])
        new_LT = float(0.5 * (l_max[i] + l_min[i]) - new_L0)
        entries[base] = {
            "source_optimal_fibre_length_m": round(float(L0[i]), 6),
            "source_tendon_slack_length_m": round(float(LT[i]), 6),
            "mt_length_neutral_m": round(float(l_n[i]), 6),
            "mt_length_min_m": round(float(l_min[i]), 6),
            "mt_length_max_m": round(float(l_max[i]), 6),
            "optimal_fibre_length_m": round(new_L0, 6),
            "tendon_slack_length_m": round(new_LT, 6),
            "normalised_length_neutral": round(float((l_n[i] - new_LT) / new_L0), 4),
        }
    return {
        "format": "lumbarfdk.muscle_parameters/1",
        "generated_by": "scripts/derive_muscle_parameters.py",
        "generated_on": _dt.date.today().isoformat(),
        "frame_and_units": "lengths in m at the source size (MyoTorso, load_model(scaled=False)); "
                           "scaled with the subject's length scale like every muscle length",
        "rule": "L0 = l_max - l_min; LT = (l_max + l_min)/2 - L0 (one-axis sweeps of the URDF range of "
                "motion: flexion-extension, lateral bend, axial twist, every level at the same fraction "
                "of its limit); the excursion maps onto normalised length 0.5..1.5, its middle onto 1.0",
        "why": "In the packaged myo-sim 0.2.4 release each muscle's whole excursion is normalised onto "
               "its MuJoCo 'range'; for these muscles the range spans 0.02-0.32 of normalised length, "
               "which gives optimal fibre lengths (0.26-1.85 m) longer than the whole muscle-tendon "
               "unit (2-36 cm) and negative tendon slack lengths, i.e. a flat force-length curve. "
               "Published per-muscle values (Christophy et al. 2012, Lumbar_C_238.osim) were not "
               "available to us in numbers; the rule uses only the model's own geometry.",
        "sources": [
            "Christophy M, Faruk Senan NA, Lotz JC, O'Reilly OM (2012) A musculoskeletal model for the "
            "lumbar spine. Biomech Model Mechanobiol 11:19-34 (the model MyoTorso derives from)",
            "MyoHub/myo_sim, models/torso/README.md, changelog 2026-08-02 (the list of 16 severely "
            "inflated muscles; upstream restored them from Lumbar_C_238.osim after release 0.2.4)",
            "Ward SR, Kim CW, Eng CM, et al. (2009) Architectural analysis and intraoperative "
            "measurements demonstrate the unique design of the multifidus muscle for lumbar spine "
            "stability. J Bone Joint Surg Am 91:176-185 (multifidus normalised fibre length "
            "5.66 +- 0.65 cm, mean +- SE; plausibility check only)",
            "Bogduk N, Pearcy M, Hadfield G (1992) Anatomy and biomechanics of psoas major. Clin "
            "Biomech 7:109-119 (psoas fibre length 3-8 cm in the anterior fascicles, 3-5 cm in the "
            "posterior ones; plausibility check only)",
        ],
        "muscles": entries,
    }


def main():
    data = derive()
    OUT.write_text(yaml.safe_dump(data, sort_keys=False, width=100), encoding="utf-8")
    print(f"wrote {OUT}")
    for k, v in data["muscles"].items():
        print(f"{k:16s} L0 {v['source_optimal_fibre_length_m']:6.3f} -> {v['optimal_fibre_length_m']:6.3f} m   "
              f"LT {v['source_tendon_slack_length_m']:7.3f} -> {v['tendon_slack_length_m']:6.3f} m   "
              f"L(neutral) {v['normalised_length_neutral']:.2f}")


if __name__ == "__main__":
    main()
