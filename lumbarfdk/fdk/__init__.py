"""Force-dependent kinematics: static optimization, the paper's nested loop, one coupled NLP.

``solve(model, posture, stiffness, method)`` is the one entry point; the solvers and the
symbolic equilibrium are built once per model and reused (warm starts only when asked for).
"""

from __future__ import annotations

METHODS = ("paper", "coupled", "fixed-point")
_SOLVERS: dict = {}

# The imports below are deferred into the functions so that importing a light submodule
# (``lumbarfdk.fdk.formulation``, ``compact``, ``loads``) does not load the solvers and the
# model (casadi, pinocchio) through this package's ``__init__``. No cycle depends on it.


def get_equilibrium(model, joints=None):
    """The symbolic statics of a model, one per model and set of nonlinear joints (``joints``:
    a :class:`lumbarfdk.joints.nonlinear.NonlinearJoints`, or None for linear bushings)."""
    from lumbarfdk.fdk.equilibrium import Equilibrium

    key = ("eq", id(model), None if joints is None else joints.fingerprint)
    if key not in _SOLVERS:
        _SOLVERS[key] = (model, Equilibrium(model, joints))
    return _SOLVERS[key][1]


def fast_path(method: str, structured: bool | None = None, reference: bool = False) -> bool:
    """Whether a solve of ``method`` runs on the fast path: ``coupled`` does unless
    ``reference=True`` or ``structured=False``; the other methods have only their own path."""
    if structured and reference:
        raise ValueError("structured=True and reference=True: choose one path")
    if structured and method != "coupled":
        raise ValueError(f"structured=True: only method 'coupled' has it, not {method!r}")
    if structured is None:
        structured = not reference
    return bool(structured) and method == "coupled"


def coupled_solver(equilibrium, compiled: bool = False, reference: bool = False, ipopt_options: dict | None = None):
    """A new ``coupled`` solver of an equilibrium on the chosen path (the one place the path picks
    the class): the fast path's :class:`~lumbarfdk.fdk.fast_solver.StructuredSolver`, or with
    ``reference=True`` the reference :class:`~lumbarfdk.fdk.coupled.CoupledSolver`; ``compiled``:
    the path's derivatives as compiled C."""
    if reference:
        from lumbarfdk.fdk.coupled import CoupledSolver

        return CoupledSolver(equilibrium, ipopt_options, compiled=compiled)
    from lumbarfdk.fdk.fast_solver import StructuredSolver

    return StructuredSolver(equilibrium, ipopt_options, compiled_kernels=compiled)


def solver(model, method: str, compiled: bool = False, joints=None, structured: bool | None = None,
           reference: bool = False):
    """The solver of a method for a model (one per process; ``compiled=True``: the ``coupled``
    solver whose IPOPT Jacobian runs as compiled C, :mod:`lumbarfdk.fdk.compiled`). ``joints``:
    the nonlinear joints of the stiffness it will solve with (None: linear bushings); only the
    ``coupled`` solver handles them (the paper's loop is written for ``-K x``).

    The ``coupled`` method runs on the **fast path** by default: the same NLP on the structured
    muscle terms with IPOPT's exact Hessian (:mod:`lumbarfdk.fdk.fast_solver`); with
    ``compiled=True`` its length derivatives run as compiled C (compiled once per model and
    installed version, then cached). ``reference=True`` (or ``structured=False``) gives the
    reference path instead: the flat SX NLP with L-BFGS (the one export and sensitivities use);
    with ``compiled=True`` its equilibrium Jacobian runs as compiled C."""
    if method not in METHODS:
        raise ValueError(f"method = {method!r}: allowed values are {list(METHODS)}")
    if compiled and method != "coupled":
        raise ValueError(f"compiled=True: only method 'coupled' has a compiled Jacobian, not {method!r}")
    if joints is not None and method != "coupled":
        raise ValueError(f"method = {method!r}: nonlinear joints (stiffness 'nonlinear') are solved by method "
                         f"'coupled' only; the paper's loop assumes linear bushings (-K x)")
    structured = fast_path(method, structured, reference)
    key = (method, id(model)) + (("compiled",) if compiled else ()) + ((joints.fingerprint,) if joints is not None else ()) \
        + (("structured",) if structured else ())
    if key not in _SOLVERS:
        from lumbarfdk.fdk.fixed_point import FixedPointSolver
        from lumbarfdk.fdk.paper import PaperSolver

        eq = get_equilibrium(model, joints)
        _SOLVERS[key] = (model, coupled_solver(eq, compiled, reference=not structured) if method == "coupled"
                         else {"paper": PaperSolver, "fixed-point": FixedPointSolver}[method](eq))
    return _SOLVERS[key][1]


def solve(model, posture, stiffness, method: str = "coupled", warm_start: bool = False, rule: str = "ratio-t",
          t12l1: str = "locked", axes=None, compiled: bool = False, fuse=(), structured: bool | None = None,
          reference: bool = False):
    """Solve one static posture; returns a :class:`lumbarfdk.fdk.solution.Solution`.

    ``rule``: ``ratio-t`` (the paper) or ``min-effort``; ``t12l1``: ``locked`` (the paper) or
    ``balanced``; ``axes``: the rotation axes that follow the rule (default: those with a non-zero
    total), see :class:`lumbarfdk.fdk.formulation.Formulation`. The result does not depend on
    earlier solves unless ``warm_start=True``, which starts from the last converged solution
    of the same formulation (``coupled`` and ``fixed-point``). ``compiled=True`` (``coupled``
    only): the same solve with the equilibrium Jacobian as compiled C (the first use per model
    compiles it, about a minute; then cached on disk, see :mod:`lumbarfdk.fdk.compiled`).
    ``fuse`` (``coupled`` only): levels held by an instrumented fusion, e.g. ``("L4-L5",)``: their
    six coordinates are held at zero (the model's neutral pose), the posture's totals are shared
    among the other levels, and the load through each fused level is ``Solution.fusion_load``.
    ``coupled`` runs on the fast path (the structured NLP with the exact Hessian,
    :mod:`lumbarfdk.fdk.fast_solver`) unless ``reference=True``: the same solution within the
    solver's tolerance (``tests/test_fast_path.py``). ``compiled`` compiles what the path
    evaluates: the fast path's length derivatives, or the reference's equilibrium Jacobian."""
    from lumbarfdk.fdk.formulation import Formulation

    from lumbarfdk.model.iap import resolve

    formulation = Formulation(rule=rule, t12l1=t12l1, axes=axes, fuse=fuse)
    if formulation.fuse and method != "coupled":
        raise ValueError(f"fuse = {list(formulation.fuse)}: a fusion is solved by method 'coupled' only, not {method!r}")
    posture = resolve(model, posture)  # iap_model "moment": the IAP force from the posture and loads
    joints = getattr(stiffness, "joints", None)
    return solver(model, method, compiled, joints, structured, reference).solve(posture, stiffness, warm_start=warm_start, formulation=formulation)
