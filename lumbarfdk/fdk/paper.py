"""Solver ``paper``: the nested algorithm of Meng et al. (Fig. 2), cycle by cycle.

One cycle:

1. **Angles (Eq. 3).** At the current pose, the total torque needed to balance the model at
   each level, ``M_T = g - tau_e``, is shared so that the bushing carries the same fraction
   ``RatioT`` at every level: ``tau_b,i = RatioT * M_T,i``. With linear bushings this gives
   each level's angle in closed form for a trial RatioT, and RatioT follows from the angles
   adding up to the overall flexion. Because ``M_T`` depends on the pose, this is repeated
   until the angles stop changing (the paper's angle loop).
2. **Static optimization.** At that pose, minimize the sum of squared activations of the
   muscles and of coordinate actuators placed on every translational coordinate, in parallel
   with the bushings, subject to equilibrium of every coordinate (a QP: forces are linear
   in the activations at a fixed pose).
3. **Translations.** The actuator forces are the bushing-force errors: move the translations
   so that the bushings take them over, ``K_tt * dδ = -F_actuator``, and start the next
   cycle from zero translation error... until every actuator force is below 0.01 N.

Initial angles: the overall flexion shared equally between the levels; initial translations
zero (paper 2.4). Every cycle's actuator and bushing forces are recorded (paper Fig. 3).

Muscles that cannot balance the rotations are detected by rotational reserve actuators with a
prohibitive cost: a reserve above 0.01 N*m in the final cycle is reported as a shortfall,
never hidden (intermediate cycles, far from the fixed point, may need them).
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from lumbarfdk.fdk import formulation as fm
from lumbarfdk.fdk.coupled import finish_solution
from lumbarfdk.fdk.equilibrium import Equilibrium

ACTUATOR_OPTIMAL_FORCE_N = 1000.0  # translation coordinate actuators: F = 1000 N * activation
RESERVE_WEIGHT = 1e6  # cost per (N*m)^2 of a rotational reserve: only used if muscles fail
TOLERANCE_N = 0.01  # paper: actuator forces below 0.01 N
ANGLE_TOLERANCE = 1e-12  # rad, angle loop


class PaperSolver:
    method = "paper"

    def __init__(self, equilibrium: Equilibrium, max_cycles: int = 100, static_optimization=None):
        """``static_optimization``: the loop's static optimization, a callable with the signature
        and return values of :meth:`static_optimization` (default: that method, our QP), e.g.
        :class:`lumbarfdk.opensim_io.oracle.OpenSimStaticOptimization` (OpenSim's, as the
        paper's MATLAB loop used)."""
        self.eq = equilibrium
        self.model = equilibrium.model
        self.max_cycles = max_cycles
        self._qp = {}
        self._static_optimization = static_optimization if static_optimization is not None else self.static_optimization

    # ---------------------------------------------------------------- static optimization QP
    def _qp_solver(self, free):
        key = tuple(free)
        if key in self._qp:
            return self._qp[key]
        nm = self.model.n_muscles
        n_free = int(free.sum())
        is_t = fm.free_mask(())[free]  # free translations
        n_t, n_r = int(is_t.sum()), int((~is_t).sum())
        n = nm + n_t + n_r
        H = ca.DM(np.diag(np.concatenate([2 * np.ones(nm + n_t), 2 * RESERVE_WEIGHT * np.ones(n_r)])))
        A_sp = ca.Sparsity.dense(n_free, n)
        # DAQP, a dual active-set method for dense QPs: the exact solution, like the qpOASES used
        # before (activations within 2e-13, actuator forces within 5e-11 N at flexion_45), in
        # a third of the time (3.4 against 12.5 ms per QP), and without a licence banner.
        solver = ca.conic("static_optimization", "daqp", {"h": H.sparsity(), "a": A_sp}, {"error_on_fail": False})
        self._qp[key] = (solver, H, is_t, n_t, n_r)
        return self._qp[key]

    def static_optimization(self, x, k, p, free):
        """Muscle activations, translation actuator forces and rotational reserves at pose x.

        ``free`` marks the coordinates whose equilibrium is imposed (all of them in FDK)."""
        solver, H, is_t, n_t, n_r = self._qp_solver(free)
        nm = self.model.n_muscles
        B, c = (np.asarray(v) for v in self.eq.so_terms(x, k, p))
        B, c = B[free], c.ravel()[free]
        act = np.zeros((free.sum(), n_t))
        act[np.flatnonzero(is_t), np.arange(n_t)] = ACTUATOR_OPTIMAL_FORCE_N
        res = np.zeros((free.sum(), n_r))
        res[np.flatnonzero(~is_t), np.arange(n_r)] = 1.0
        A = np.hstack([B, act, res])
        lbx = np.concatenate([np.zeros(nm), -np.inf * np.ones(n_t + n_r)])
        ubx = np.concatenate([np.ones(nm), np.inf * np.ones(n_t + n_r)])
        sol = solver(h=H, g=np.zeros(A.shape[1]), a=A, lba=-c, uba=-c, lbx=lbx, ubx=ubx)
        z = np.asarray(sol["x"]).ravel()
        a = np.clip(z[:nm], 0.0, 1.0)  # a QP solver can return -1e-46 for a bound
        f_act = np.zeros(free.size)
        f_act[np.flatnonzero(free)[is_t]] = ACTUATOR_OPTIMAL_FORCE_N * z[nm : nm + n_t]
        reserve = np.zeros(free.size)
        reserve[np.flatnonzero(free)[~is_t]] = z[nm + n_t :]
        return a, f_act, reserve, bool(solver.stats()["success"])

    # ---------------------------------------------------------------- angle loop (Eq. 3)
    def angle_loop(self, x, k, p, axes, theta, K):
        """Angles and RatioT per axis at fixed translations; returns (x, ratios, sweeps)."""
        x = x.copy()
        ratios = {}
        for sweep in range(1, 200):
            m_total = np.asarray(self.eq.total_torque(x, p)).ravel()
            x_old = x.copy()
            for ax, total in zip(axes, theta):
                j = fm.AXES.index(ax)
                idx = [fm.coordinate_index(lv, ax) for lv in fm.LEVELS]
                kaa = np.array([K[i][j, j] for i in range(5)])
                # Coupling torque from the level's other coordinates: sum_{m != j} K[j, m] x_m.
                cpl = np.array([K[i][j] @ x[6 * i : 6 * i + 6] - K[i][j, j] * x[idx[i]] for i in range(5)])
                M = m_total[idx]
                ratio = -(total + np.sum(cpl / kaa)) / np.sum(M / kaa)
                x[idx] = (-ratio * M - cpl) / kaa
                ratios[ax] = float(ratio)
            if np.max(np.abs(x - x_old)) < ANGLE_TOLERANCE:
                break
        return x, ratios, sweep

    # ---------------------------------------------------------------- the nested loop
    def solve(self, posture, stiffness, formulation: fm.Formulation | None = None, **_) -> "Solution":  # noqa: F821
        from lumbarfdk.fdk.fixed_point import check_paper_formulation

        formulation = formulation or fm.Formulation()
        check_paper_formulation(formulation, self.method, stiffness)
        axes = formulation.rotation_axes(posture)
        free = fm.free_mask(axes)
        theta = fm.targets(posture, axes)
        k = stiffness.parameter_vector()
        p = Equilibrium.posture_vector(posture)
        K = stiffness.matrices
        x = fm.initial_coordinates(posture, axes)
        t_idx = {lv: [fm.coordinate_index(lv, ax) for ax in ("tx", "ty", "tz")] for lv in fm.LEVELS}
        cycles = []
        t0 = time.perf_counter()
        success = False
        for cycle in range(1, self.max_cycles + 1):
            x, ratios, sweeps = self.angle_loop(x, k, p, axes, theta, K)
            a, f_act, reserve, qp_ok = self._static_optimization(x, k, p, fm.balanced_mask())
            tau_b = -np.concatenate([K[i] @ x[6 * i : 6 * i + 6] for i in range(5)])  # bushings, -K x per level
            cycles.append(
                {
                    "cycle": cycle,
                    "ratio_t": dict(ratios),
                    "angle_sweeps": sweeps,
                    "actuator_N": {lv: {ax: float(f_act[i]) for ax, i in zip(("AP", "SI", "ML"), t_idx[lv])} for lv in fm.LEVELS},
                    "bushing_N": {lv: {ax: float(tau_b[i]) for ax, i in zip(("AP", "SI", "ML"), t_idx[lv])} for lv in fm.LEVELS},
                    "max_actuator_N": float(np.max(np.abs(f_act))),
                    "max_reserve_Nm": float(np.max(np.abs(reserve))),
                }
            )
            if not qp_ok:
                break
            if np.max(np.abs(f_act)) < TOLERANCE_N:
                # Converged translations; the answer stands only if no reserve was needed
                # (intermediate cycles may need reserves, as OpenSim's would).
                success = np.max(np.abs(reserve)) < TOLERANCE_N
                break
            # The bushings take over the actuator forces: -K_tt d = F_act, level by level.
            for i, lv in enumerate(fm.LEVELS):
                Ktt = K[i][3:, 3:]
                x[t_idx[lv]] += np.linalg.solve(Ktt, -f_act[t_idx[lv]])
        elapsed = time.perf_counter() - t0
        status = "converged: actuator forces < 0.01 N" if success else (
            "stopped: muscles cannot balance the rotations" if cycles and cycles[-1]["max_reserve_Nm"] > TOLERANCE_N
            else f"not converged after {len(cycles)} cycles"
        )
        return finish_solution(
            self.eq, "paper", "nested fixed point (paper Fig. 2)", posture, stiffness, x, a, ratios, free,
            success, status, len(cycles), elapsed, cycles=cycles, formulation=formulation, axes=axes,
        )
