"""The ``coupled`` solver on the structured muscle terms, with IPOPT's exact Hessian: the fast
path, the default of ``solver(model, "coupled")`` and ``solve(...)`` (``reference=True`` gives
:class:`~lumbarfdk.fdk.coupled.CoupledSolver`, the reference path).

The same NLP, bounds, starts, warm starts and reported loads as
:class:`lumbarfdk.fdk.coupled.CoupledSolver` (it is one, with another IPOPT instance): the
constraint function, its Jacobian and the Lagrangian Hessian come from
:class:`lumbarfdk.fdk.fast_problem.FastNLP` (path kernels mapped over the segments), so IPOPT
takes Newton steps instead of L-BFGS ones.

Measured side by side (``benchmarks/bench_speed.py``, docs/performance.md): the same solutions
as the reference (``tests/test_fast_path.py``) in 2 instead of 5 IPOPT iterations per warm
point; a warm sweep's median 43 ms against 94 ms, a new ``solve`` process 3.1 s against 7.1 s.
The length functions are built once per model and installed version and loaded from the cache
(:func:`serialized_lengths`), or compiled with ``compiled=True`` (:func:`compiled_lengths`).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from lumbarfdk.fdk.coupled import CoupledSolver
from lumbarfdk.fdk.fast_cache import recipe_of
from lumbarfdk.fdk.fast_problem import FAST_IPOPT_OPTIONS, FastNLP
from lumbarfdk.fdk.lifted import LiftedLengths
from lumbarfdk.fdk.structured import StructuredMuscles

_STRUCTURED: dict = {}  # id(model) -> (model, StructuredMuscles, LiftedLengths)


def structured_terms(model, compiled: bool = False) -> tuple:
    """``(StructuredMuscles, derivatives)`` of a model, built once per process: the
    derivatives are :class:`LiftedLengths` (CasADi's virtual machine), or with ``compiled`` its
    three functions as compiled C from the cache (:func:`compiled_lengths`)."""
    key = (id(model), bool(compiled))
    entry = _STRUCTURED.get(key)
    if entry is None or entry[0] is not model:
        sm = StructuredMuscles(model)
        d = compiled_lengths(model, sm) if compiled else serialized_lengths(model, sm)
        entry = _STRUCTURED[key] = (model, sm, d)
    return entry[1], entry[2]


LIBRARY_FUNCTIONS = ("lengths_first", "lengths_segments", "lengths_weighted_hessian", "lengths_lagrangian")
# The code the library is generated from: any change makes a new recipe (a new library).
SOURCES = ("fdk/kernels.py", "fdk/structured.py", "fdk/lifted.py", "model/muscle_paths.py", "model/muscle_curves.py",
           "model/muscles.py", "model/lumbar_model.py", "symbolic_dynamics.py")


def library_recipe(model) -> str:
    """The recipe of a model's compiled lengths: its URDF, muscle set and passive option, the
    sources above, Pinocchio's version (compiler, flags and CasADi: :func:`recipe_of`)."""
    import json
    from pathlib import Path

    import pinocchio

    root = Path(__file__).resolve().parents[1]
    return recipe_of(model.dynamics.numeric_model().saveToString(), json.dumps(model.muscles.data, sort_keys=True),
                     model.passive, pinocchio.__version__, *[(root / s).read_bytes() for s in SOURCES])


def _build_lengths(model, sm=None) -> list:
    d = LiftedLengths(sm or StructuredMuscles(model))
    return [d.first, d.segments, d.weighted, d.lagrangian]


def _check_lengths(model, what: str):
    """A check of loaded length functions against the SX reference's lengths and moment arms at
    a random pose (milliseconds)."""
    def check(f):
        rng = np.random.default_rng(7)
        lo, hi = model.coordinate_limits()
        x, t12l1, hip = 0.5 * rng.uniform(lo, hi), 0.1, 0.2
        z = np.concatenate([x, np.zeros(6), [float(model.abdomen_angle(x))]])
        l, J = (np.asarray(v) for v in f["lengths_first"](z, t12l1, hip))
        _, arms12, _, _ = model.f_t12l1_terms(x, t12l1, hip)
        arms = np.hstack([model.moment_arms(x, t12l1, hip), np.asarray(arms12)])
        if not (np.max(np.abs(l.ravel() - model.muscle_lengths(x, t12l1, hip))) < 1e-10
                and np.max(np.abs(-J[:, :36] - arms)) < 1e-9):
            raise RuntimeError(f"{what} differs from the SX reference; delete the cache "
                               "directory (lumbarfdk.fdk.compiled.cache_dir())")
    return check


def _as_lengths(f: dict):
    from types import SimpleNamespace

    return SimpleNamespace(first=f["lengths_first"], segments=f["lengths_segments"],
                           weighted=f["lengths_weighted_hessian"], lagrangian=f["lengths_lagrangian"])


def compiled_lengths(model, sm=None):
    """The functions of :class:`LiftedLengths` as compiled C (compiled on first use per
    model and installed version, then loaded from the cache), checked against the SX
    reference's lengths and moment arms at a random pose when loaded."""
    from lumbarfdk.fdk.fast_cache import cached_library

    f = cached_library(library_recipe(model), lambda: _build_lengths(model, sm), list(LIBRARY_FUNCTIONS),
                       _check_lengths(model, "the compiled fast-path library"),
                       what="the fast path's path kernels and chain rule")
    return _as_lengths(f)


def serialized_lengths(model, sm=None):
    """The functions of :class:`LiftedLengths` for CasADi's virtual machine, built once per
    model and installed version and then loaded from the cache (0.3 s against 1.9 s to build
    them), checked against the SX reference like the compiled library."""
    from lumbarfdk.fdk.fast_cache import cached_functions

    f = cached_functions(library_recipe(model), lambda: _build_lengths(model, sm), list(LIBRARY_FUNCTIONS),
                         _check_lengths(model, "the cached fast-path functions"))
    return _as_lengths(f)


class StructuredSolver(CoupledSolver):
    """:class:`CoupledSolver` whose IPOPT evaluates the structured NLP with its exact Hessian."""

    formulation_text = "monolithic NLP (IPOPT, structured path kernels, exact Hessian)"

    def __init__(self, equilibrium, ipopt_options: dict | None = None, compiled_kernels: bool = False):
        super().__init__(equilibrium, ipopt_options)
        self.compiled_kernels = bool(compiled_kernels)  # the length derivatives as compiled C (fast_cache)
        self._fast: dict = {}

    def fast_nlp(self, prob) -> FastNLP:
        """The structured NLP of a reference problem (built on first use)."""
        key = id(prob)
        entry = self._fast.get(key)
        if entry is None or entry[0] is not prob:
            sm, d = structured_terms(self.model, self.compiled_kernels)
            entry = self._fast[key] = (prob, FastNLP(prob, sm, d), {})
        return entry[1]

    def _nlpsol(self, prob, warm_start: bool) -> ca.Function:
        nlp = self.fast_nlp(prob)
        cache = self._fast[id(prob)][2]
        opts = {**FAST_IPOPT_OPTIONS, **self.ipopt_options}
        if warm_start:
            opts["ipopt.warm_start_init_point"] = "yes"
        key = repr(sorted(opts.items()))
        if key not in cache:
            cache[key] = FastNLP.ipopt("fdk_structured_warm" if warm_start else "fdk_structured", nlp.g, nlp.jac_g,
                                       nlp.hess_lag, prob.n_free, prob.n_muscles, opts)
        return cache[key]
