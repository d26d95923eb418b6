"""The sweep predictor (lumbarfdk.fdk.predictor) on cases with known answers."""

from __future__ import annotations

import numpy as np

from lumbarfdk.fdk.predictor import secant_start, step_ratio


def test_step_ratio_on_and_off_the_line():
    p0, p1 = np.array([0.0, 1.0, 5.0]), np.array([0.1, 1.0, 5.5])
    assert step_ratio(p0, p1, p1 + (p1 - p0)) == 1.0
    assert abs(step_ratio(p0, p1, p1 + 0.5 * (p1 - p0)) - 0.5) < 1e-15
    assert step_ratio(p0, p1, p1 - (p1 - p0)) is None  # backwards: not ahead on the line
    assert step_ratio(p0, p1, p1 + 3.0 * (p1 - p0)) is None  # more than two steps ahead
    assert step_ratio(p0, p1, p1 + np.array([0.1, 0.1, 0.5])) is None  # off the line
    assert step_ratio(p0, p0, p1) is None and step_ratio(p0, p1, p1) is None  # no step


def test_secant_is_exact_for_a_solution_linear_in_the_parameters():
    rng = np.random.default_rng(0)
    A, b = rng.normal(size=(6, 3)), rng.normal(size=6)

    def state(p):
        z = A @ p + b
        return {"x": z, "lam_g": 2 * z, "lam_x": -np.abs(z) - 1.0, "p": p}

    p0, p1 = np.array([0.0, 1.0, 2.0]), np.array([0.2, 1.1, 2.0])
    p2 = p1 + 1.5 * (p1 - p0)
    pred = secant_start(state(p0), state(p1), p2, -np.inf, np.inf)
    exact = state(p2)
    for k in ("x", "lam_g"):
        np.testing.assert_allclose(pred[k], exact[k], rtol=0, atol=1e-13)


def test_secant_keeps_bounds_and_multiplier_signs():
    # four variables in [0, 1]: interior moving up, interior moving down, at zero (multiplier
    # growing), at zero (multiplier shrinking towards leaving the bound)
    prev = {"x": np.array([0.5, 0.2, 1e-3, 1e-9]), "lam_g": np.zeros(1), "lam_x": np.array([0.0, 0.0, -1e-4, -0.3]),
            "p": np.array([0.0])}
    last = {"x": np.array([0.9, 0.1, 1e-9, 2e-9]), "lam_g": np.zeros(1), "lam_x": np.array([0.0, 0.0, -0.3, -0.1]),
            "p": np.array([1.0])}
    pred = secant_start(prev, last, np.array([2.0]), np.zeros(4), np.ones(4))
    # 1.3 kept within [0, 1]; 0.0 reached; at the bound: stays where it was
    np.testing.assert_allclose(pred["x"], [1.0, 0.0, 1e-9, 2e-9], rtol=0, atol=1e-15)
    # multipliers extrapolated; -0.1 + 0.2 would change sign: the bound is left, start at zero
    np.testing.assert_allclose(pred["lam_x"], [0.0, 0.0, -0.3 - 0.2999, 0.0], rtol=0, atol=1e-15)
    assert secant_start({k: v for k, v in prev.items() if k != "p"}, last, np.array([2.0]), 0, 1) is None
