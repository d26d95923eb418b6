"""Sweep predictor: start a warm solve from the secant step of the last two solutions.

Along a sweep line (an angle, a load, a stiffness scale) the NLP's parameter vector ``p`` moves
on a straight line, and the solution (primal ``x`` and the multipliers ``lam_g``, ``lam_x``) is a
smooth curve of ``p`` wherever the set of muscles at a bound does not change. The secant through
the last two solutions ``z0 = z(p0)``, ``z1 = z(p1)`` predicts the next one to first order::

    z(p2) ~ z1 + s (z1 - z0),   s = (p2 - p1) . (p1 - p0) / |p1 - p0|^2

and IPOPT corrects it. On the 8-point flexion sweep of ``benchmarks/bench_alternatives.py`` this
cuts IPOPT's iterations from a median of 8 to 5 per point. It is used only when ``p2`` lies on
the line through ``p0`` and ``p1`` (within ``LINE_TOLERANCE``) and not further than
``MAX_STEP_RATIO`` steps along it; otherwise the solver starts from the last solution as before.

The implicit-function-theorem predictor (:mod:`lumbarfdk.sensitivity`) is first order too, and
needs an exact-Hessian KKT solve per point (~120 ms on this model, more than the iterations it
would save); the secant costs nothing.
"""

from __future__ import annotations

import numpy as np

LINE_TOLERANCE = 1e-2  # |component of p2 - p1 off the line| / |p2 - p1|
MAX_STEP_RATIO = 2.0  # extrapolate at most two previous steps ahead


def step_ratio(p0, p1, p2) -> float | None:
    """``s`` with ``p2 - p1 = s (p1 - p0)``, or None when ``p2`` is not ahead on that line."""
    d_old, d_new = np.asarray(p1, float) - np.asarray(p0, float), np.asarray(p2, float) - np.asarray(p1, float)
    norm_old, norm_new = float(d_old @ d_old), float(np.linalg.norm(d_new))
    if norm_old == 0.0 or norm_new == 0.0:
        return None
    s = float(d_new @ d_old) / norm_old
    if not 0.0 < s <= MAX_STEP_RATIO or np.linalg.norm(d_new - s * d_old) > LINE_TOLERANCE * norm_new:
        return None
    return s


def secant_start(previous: dict, last: dict, p, lower, upper) -> dict | None:
    """The predicted start ``{x, lam_g, lam_x}`` at parameters ``p`` from two converged states
    ``{x, lam_g, lam_x, p}`` (``previous`` solved before ``last``), or None when the secant does
    not apply.

    A variable at a bound in the last solution stays where it was and only its multiplier is
    extrapolated. "At a bound" is the usual active-set estimate: its bound multiplier is larger
    than its distance to the bound (a muscle at zero activation sits ~1e-9 from it, with a
    multiplier of ~1e-2; a muscle just entering, 1.3e-5 from it with a multiplier of 2.6e-5).
    Extrapolating those near-zero values made IPOPT take 9 iterations instead of 5 on every
    other point of a sweep. The other variables are kept within the bounds; a bound multiplier
    that would change sign (a muscle leaving its bound) starts at zero."""
    if "p" not in previous or "p" not in last:
        return None
    s = step_ratio(previous["p"], last["p"], p)
    if s is None:
        return None
    z0 = {k: np.asarray(previous[k], float).ravel() for k in ("x", "lam_g", "lam_x")}
    z1 = {k: np.asarray(last[k], float).ravel() for k in ("x", "lam_g", "lam_x")}
    pred = {k: z1[k] + s * (z1[k] - z0[k]) for k in z1}
    at_bound = np.abs(z1["lam_x"]) > np.minimum(z1["x"] - lower, upper - z1["x"])
    pred["x"] = np.where(at_bound, z1["x"], np.clip(pred["x"], lower, upper))
    pred["lam_x"] = np.where(np.sign(pred["lam_x"]) == np.sign(z1["lam_x"]), pred["lam_x"], 0.0)
    return pred
