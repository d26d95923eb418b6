"""The corrected fibre parameters of MyoTorso's 16 degenerate muscles (issue 9), on their own merits.

Checks: the source parameters really are degenerate (optimal fibre length longer than the whole
muscle-tendon unit, negative tendon slack length); the corrected ones are physical (0 < L0 < the
unit's length, LT >= 0), the model's range of motion maps onto normalised lengths 0.5 ... 1.5 as
the documented rule says (recomputed here from the model's own lengths, not from the data file),
the active force-length factor at the neutral pose equals the hand-computed MuJoCo curve and lies
on the plateau side (>= 0.85), psoas fibre lengths lie in Bogduk et al. 1992's 3-8 cm, and the
``source`` option leaves every parameter as packaged.
"""

import numpy as np
import pytest

import lumbarfdk
from lumbarfdk.model.muscles import MuscleSet, load_fibre_parameters

FLAGGED = ("Ps_L1_VB", "Ps_L1_L2_IVD", "IL_R5", "LTpT_T5", "LTpL_L4", "QL_post_I.3-L3", "QL_mid_L3-12.2",
           "QL_ant_I.2-T12", "MF_m2t.1", "MF_m3t.1", "MF_m3t.2", "MF_m3t.3", "MF_m4s", "MF_m5s", "MF_m4.laminar", "EO4")


@pytest.fixture(scope="module")
def models():
    src = lumbarfdk.load_model(scaled=False, muscle_parameters="source")
    cor = lumbarfdk.load_model(scaled=False, muscle_parameters="corrected")
    return src, cor


def _l0_lt(ms, name):
    i = ms.index(name)
    L0 = (ms.lengthrange[i, 1] - ms.lengthrange[i, 0]) / (ms.range[i, 1] - ms.range[i, 0])
    return L0, ms.lengthrange[i, 0] - ms.range[i, 0] * L0


def _rom_lengths(model):
    lo, hi = model.coordinate_limits()
    rows = []
    for axis in ("rz", "rx", "ry"):
        idx = [i for i, n in enumerate(model.coordinate_names) if n.endswith("_" + axis)]
        for f in np.linspace(-1, 1, 21):
            q = np.zeros(30)
            q[idx] = np.where(f > 0, f * hi[idx], -f * lo[idx])
            rows.append(model.muscle_lengths(q))
    return np.array(rows)


def test_table_lists_the_issue_muscles():
    assert sorted(load_fibre_parameters()) == sorted(FLAGGED)


def test_source_parameters_are_degenerate(models):
    src, _ = models
    l_neutral = src.muscle_lengths(np.zeros(30))
    for base in FLAGGED:
        for side in "rl":
            name = f"{base}_{side}"
            L0, LT = _l0_lt(src.muscles, name)
            assert L0 > l_neutral[src.muscles.index(name)], name  # fibre longer than the whole unit
            assert LT < 0, name


def test_corrected_parameters_are_physical_and_follow_the_rule(models):
    _, cor = models
    L = _rom_lengths(cor)  # recomputed here: 21 fractions per axis (the script uses 41)
    l_neutral = cor.muscle_lengths(np.zeros(30))
    Lnorm = np.hstack([np.asarray(cor.muscles.normalized_length(row.reshape(-1, 1))) for row in L])  # 210 x samples
    for base in FLAGGED:
        for side in "rl":
            i = cor.muscles.index(f"{base}_{side}")
            L0, LT = _l0_lt(cor.muscles, f"{base}_{side}")
            assert 0 < L0 < l_neutral[i] and LT >= 0, base
            assert L0 == pytest.approx(L[:, i].max() - L[:, i].min(), abs=1e-3), base
            assert Lnorm[i].min() == pytest.approx(0.5, abs=0.02), base
            assert Lnorm[i].max() == pytest.approx(1.5, abs=0.02), base


def test_neutral_force_length_factor_by_hand(models):
    """FL at neutral of every corrected muscle = MuJoCo's curve evaluated by hand (lmin 0, lmax 2):
    FL = 1 - 0.5 ((1 - L) / 0.5)^2 for 0.5 <= L <= 1, 1 - 0.5 ((L - 1) / 0.5)^2 for 1 <= L <= 1.5."""
    _, cor = models
    ms = cor.muscles
    l_neutral = cor.muscle_lengths(np.zeros(30))
    fl = np.asarray(ms.active_force(l_neutral.reshape(-1, 1))).ravel() / ms.fmax
    table = load_fibre_parameters()
    for base in FLAGGED:
        e = table[base]
        i = ms.index(base + "_r")
        L = (l_neutral[i] - e["tendon_slack_length_m"]) / e["optimal_fibre_length_m"]
        assert ms.lmin[i] == 0 and ms.lmax[i] == 2
        hand = 1 - 0.5 * ((1 - L) / 0.5) ** 2 if L <= 1 else 1 - 0.5 * ((L - 1) / 0.5) ** 2
        assert fl[i] == pytest.approx(hand, rel=1e-4), base
        assert fl[i] >= 0.85, base


def test_psoas_fibre_lengths_in_bogduk_range(models):
    _, cor = models
    for base in ("Ps_L1_VB", "Ps_L1_L2_IVD"):
        L0, _ = _l0_lt(cor.muscles, base + "_r")
        assert 0.03 <= L0 <= 0.08  # Bogduk et al. 1992: 3-8 cm (anterior fascicles)


def test_source_option_is_the_packaged_set(models):
    src, cor = models
    packaged = MuscleSet.load()
    flagged_idx = [packaged.index(f"{b}_{s}") for b in FLAGGED for s in "rl"]
    other = [i for i in range(packaged.n) if i not in flagged_idx and not packaged.names[i].startswith("LTpT_T12_l")]
    np.testing.assert_array_equal(src.muscles.range[other], packaged.range[other])
    np.testing.assert_array_equal(cor.muscles.range[other], packaged.range[other])
    np.testing.assert_array_equal(cor.muscles.lengthrange, src.muscles.lengthrange)
    assert cor.summary()["muscle_parameters"] == "corrected"
    with pytest.raises(ValueError, match="muscle_parameters"):
        lumbarfdk.load_model(muscle_parameters="anatomical")


def test_table_rejects_nonphysical_values():
    ms = MuscleSet.load()
    with pytest.raises(ValueError, match="tendon_slack_length_m"):
        ms.with_fibre_parameters({"EO4": {"optimal_fibre_length_m": 0.05, "tendon_slack_length_m": -0.1}})
    with pytest.raises(ValueError, match="unknown muscles"):
        ms.with_fibre_parameters({"XX": {"optimal_fibre_length_m": 0.05, "tendon_slack_length_m": 0.1}})
