"""Solver ``coupled``: FDK as one nonlinear program, solved by IPOPT.

The problem as it reads on paper, for a posture with rule axes ``A`` (``rz``, and ``rx``/``ry``
for bend/twist postures)::

    minimize    sum_j a_j^2
    over        x_free (free coordinates), a in [0, 1]^210, RatioT_A
    subject to  tau_m(x, a) + tau_b(x; K) + tau_e(x) - g(x) = 0      on every coordinate
                tau_b,i = RatioT_A * M_T,i                           every level i, rotation axis A
                sum_i x_i,A = Theta_A                                every rotation axis A

With ``rule = "min-effort"`` the rule rows and RatioT are dropped and all three rotations of
every level are free (each axis' angles still sum to its total). With ``t12l1 = "balanced"``
the three rotational equations of the locked T12-L1 are added (muscles + T12-L1 bushing +
loads - gravity = 0). See :class:`lumbarfdk.fdk.formulation.Formulation`.

The problem itself (variables, parameters, layouts, f, g and the one Jacobian of g) is
:class:`lumbarfdk.fdk.problem.FDKProblem`, which the sensitivities and the export consume too.
The stiffness matrices and the posture are NLP *parameters*: a sweep changes them and
re-solves from the previous solution (warm start) without rebuilding the graph.

Difference from the paper's nested loop (:mod:`lumbarfdk.fdk.paper`): here the muscles are
recruited knowing that the translational equations must hold too, so the optimizer may use the
muscles' effect on translations (and, through coupling terms and moment arms, on rotations) to
lower the effort. The nested fixed point recruits the muscles for the rotational equations only
(the translation actuators carry the translational error, then the translations move until
the actuators vanish). The two optima coincide when translations do not feed back into the
rotational balance; differences are reported by ``lumbarfdk compare``.
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from lumbarfdk.fdk import formulation as fm
from lumbarfdk.fdk.angle_loop import angle_loop
from lumbarfdk.fdk.equilibrium import Equilibrium
from lumbarfdk.fdk.finish import ANGLE_SUM_TOL, EQUILIBRIUM_TOL, RULE_TOL, finish_solution  # noqa: F401 (importable from here too)
from lumbarfdk.fdk.predictor import secant_start
from lumbarfdk.fdk.problem import FDKProblem
from lumbarfdk.fdk.solution import Solution
from lumbarfdk.fdk.static_optimization import TOLERANCE_N, StaticOptimization

_PROBLEMS: dict = {}  # id(equilibrium) -> (equilibrium, {formulation key: FDKProblem})


class CoupledSolver:
    """Solves many postures and stiffnesses on one :class:`FDKProblem` per formulation key
    (rule axes, rule, T12-L1 mode, preload blocks). Warm starts are explicit:
    ``warm_start=True`` starts from the last converged solution of the same formulation, or,
    when the last two warm-chained solutions and this point lie on one line in parameter space
    (a sweep), from the secant step through them (:mod:`lumbarfdk.fdk.predictor`). A cold solve
    starts that chain afresh; a failed solve never seeds the next one. ``last_start`` says which
    start the last solve used (``cold``, ``previous solution``, ``secant step``)."""

    method = "coupled"
    last_start = "cold"

    def __init__(self, equilibrium: Equilibrium, ipopt_options: dict | None = None, compiled: bool = False):
        self.eq = equilibrium
        self.model = equilibrium.model
        self._warm: dict = {}
        self.ipopt_options = ipopt_options or {}
        self.compiled = bool(compiled)  # IPOPT's Jacobian through compiled C (lumbarfdk.fdk.compiled)

    def problem(self, axes=("rz",), rule="ratio-t", t12l1="locked", stiffness=None, fused=()) -> FDKProblem:
        """The problem of a formulation (built on first use; a preload-dependent stiffness adds
        its blocks as constants; ``fused``: levels held by a fusion, :class:`Formulation`).
        Problems hold no solve state, so every solver of the same
        equilibrium shares them (a fresh solver, or the fixed-point solver's start, builds
        nothing again). A compiled solver's problems are its own (``compiled`` is in the key)."""
        fused = (tuple(fused),) if fused else ()
        key = (tuple(axes), rule, t12l1, preload_key(stiffness), self.compiled) + fused
        entry = _PROBLEMS.get(id(self.eq))
        if entry is None or entry[0] is not self.eq:  # first use, or a new equilibrium at a recycled id
            entry = _PROBLEMS[id(self.eq)] = (self.eq, {})
        problems = entry[1]
        if key not in problems:
            problems[key] = FDKProblem(self.eq, key[:3] + fused, stiffness.preload_blocks if key[3] else None,
                                       compiled=self.compiled)
        return problems[key]

    # ---------------------------------------------------------------- warm starts (public)
    def get_warm_state(self, posture, formulation: fm.Formulation = fm.Formulation(), stiffness=None) -> dict | None:
        """The last converged primal/dual solution of this posture's problem and its parameter
        vector (lists ``x``, ``lam_g``, ``lam_x``, ``p``), with the one converged before it in the
        same warm chain under ``previous`` (for the secant predictor), or None."""
        formulation = formulation.resolved(self.eq, posture, stiffness)
        chain = self._warm.get(formulation.key(posture) + (preload_key(stiffness),))
        if not chain:
            return None
        state = _as_lists(chain[-1])
        if len(chain) == 2:
            state["previous"] = _as_lists(chain[0])
        return state

    def set_warm_state(self, posture, state: dict | None, formulation: fm.Formulation = fm.Formulation(),
                       stiffness=None) -> None:
        """Make ``state`` (from :meth:`get_warm_state`) the start of the next warm solve."""
        formulation = formulation.resolved(self.eq, posture, stiffness)
        key = formulation.key(posture) + (preload_key(stiffness),)
        if state is None:
            self._warm.pop(key, None)
            return
        last = {k: np.asarray(v, dtype=float).ravel() for k, v in state.items() if k != "previous"}
        previous = state.get("previous")
        chain = [{k: np.asarray(v, dtype=float).ravel() for k, v in previous.items()}] if previous else []
        self._warm[key] = chain + [last]

    # ---------------------------------------------------------------- solving
    def solve(self, posture, stiffness, warm_start=False, x0=None, formulation: fm.Formulation | None = None) -> Solution:
        formulation = formulation or fm.Formulation()
        joints, eq_joints = getattr(stiffness, "joints", None), self.eq.joints
        if (joints is None) != (eq_joints is None) or (joints is not None and joints.fingerprint != eq_joints.fingerprint):
            raise ValueError(f"stiffness {stiffness.name!r}: its joints ({joints!r}) are not this solver's ({eq_joints!r}); "
                             f"use lumbarfdk.fdk.solve(...) or a solver of get_equilibrium(model, stiffness.joints)")
        formulation = formulation.resolved(self.eq, posture, stiffness)  # load-driven: its RatioT axes
        key = formulation.key(posture) + (preload_key(stiffness),)
        axes = key[0]
        prob = self.problem(*key[:3], stiffness=stiffness, fused=formulation.fuse)
        self._check_targets(fm.targets(posture, axes), axes, formulation.fuse)
        params = prob.parameter_vector(stiffness, posture)
        chain = self._warm.get(key, []) if warm_start else []
        start = secant_start(*chain, params, prob.lower, prob.upper) if len(chain) == 2 else None
        self.last_start = "secant step" if start is not None else "previous solution" if chain else "cold"
        start = start if start is not None else (chain[-1] if chain else None)
        if start is not None:
            args = dict(x0=start["x"], lam_g0=start["lam_g"], lam_x0=start["lam_x"])
        else:
            args = dict(x0=prob.initial_guess(posture, x0))
        solver = self._nlpsol(prob, warm_start=start is not None)
        t0 = time.perf_counter()
        sol = solver(p=params, lbx=prob.lower, ubx=prob.upper, lbg=0.0, ubg=0.0, **args)
        elapsed = time.perf_counter() - t0
        stats = solver.stats()
        parts = prob.split(sol["x"])
        x, a, ratios = parts["x"], np.clip(parts["a"], 0.0, 1.0), parts["ratio_t"]  # bounds are not relaxed: a no-op
        if prob.n_compression:  # the matrices at the solution's own compressions, for every reported load
            stiffness = stiffness.at_compression(parts["compression_N"])
        shortfall = None
        if not stats["success"] and formulation.rule == "ratio-t" and formulation.t12l1 == "locked" \
                and getattr(stiffness, "joints", None) is None and not formulation.fuse:  # the angle loop: -K x, no fusion
            try:  # the report of a failed solve; a failed point can be far off (NaN angles in the loop)
                shortfall = self.shortfall(posture, stiffness, x, axes) if np.all(np.isfinite(x)) else None
            except RuntimeError:  # the reserve QP refused the point (non-finite bounds): no shortfall to report
                shortfall = None
        result = finish_solution(
            self.eq, "coupled", self.formulation_text, posture, stiffness, x, a, ratios, prob.free,
            bool(stats["success"]), stats["return_status"], int(stats["iter_count"]), elapsed, shortfall=shortfall,
            formulation=formulation, axes=axes,
        )
        if result.converged:  # a failed solve never seeds the next one; a cold one starts a new chain
            new = {k: np.asarray(sol[k], dtype=float).ravel() for k in ("x", "lam_g", "lam_x")}
            self._warm[key] = chain[-1:] + [dict(new, p=np.asarray(params, dtype=float))]
        return result

    formulation_text = "monolithic NLP (IPOPT)"

    def prepare(self, prob: FDKProblem | None = None) -> None:
        """Build the IPOPT instances of a formulation now (default: the sagittal one), as a
        solve would on first use: a process pool calls it on every worker before the points."""
        prob = prob if prob is not None else self.problem()
        for warm in (False, True):
            self._nlpsol(prob, warm_start=warm)

    def _nlpsol(self, prob: FDKProblem, warm_start: bool) -> ca.Function:
        """The IPOPT instance that solves ``prob`` (the structured solver of
        :mod:`lumbarfdk.fdk.fast_solver` gives its own)."""
        return prob.ipopt(warm_start=warm_start, options=self.ipopt_options)

    def shortfall(self, posture, stiffness, x, axes) -> dict:
        """Where the muscles fall short, when the NLP has no feasible point: at the rule's angles
        (for the last translations), static optimization with prohibitively expensive reserve
        actuators on the rotations; the reserves left are the missing torques (N*m)."""
        k, p = stiffness.parameter_vector(), Equilibrium.posture_vector(posture)
        x_rule, _, _ = angle_loop(self.eq, x, p, axes, fm.targets(posture, axes), stiffness.matrices)
        # A fresh QP (no working set left by an earlier one): the report does not depend on history.
        _, _, reserve, _ = StaticOptimization(self.eq)(x_rule, k, p, fm.balanced_mask())
        names = self.model.coordinate_names
        return {names[i]: float(reserve[i]) for i in np.flatnonzero(np.abs(reserve) > TOLERANCE_N)}

    def _check_targets(self, theta, axes, fused=()):
        lo, hi = self.model.coordinate_limits()
        for ax, t in zip(axes, theta):
            idx = [fm.coordinate_index(lv, ax) for lv in fm.LEVELS if lv not in fused]  # fused levels do not move
            if not lo[idx].sum() <= t <= hi[idx].sum():
                raise ValueError(
                    f"posture total {ax} = {np.degrees(t):.2f} deg is outside the model's range of motion "
                    f"[{np.degrees(lo[idx].sum()):.1f}, {np.degrees(hi[idx].sum()):.1f}] deg (sum of the limits of the "
                    f"levels that move)"
                )


def _as_lists(state: dict) -> dict:
    return {k: np.asarray(v, dtype=float).ravel().tolist() for k, v in state.items()}


def preload_key(stiffness) -> str | None:
    """None for a fixed stiffness; for a preload-dependent one, a fingerprint of its blocks (the
    blocks are constants of its NLP)."""
    if stiffness is None or not getattr(stiffness, "preload_dependent", False):
        return None
    import hashlib

    return hashlib.sha1(np.ascontiguousarray(stiffness.preload_blocks).tobytes()).hexdigest()[:16]
