"""The compact symbolic form of the muscle terms, for generated C.

The package's own graphs write the muscle generalized force as ``r(x)^T F`` with the expanded
moment-arm matrix and take its Jacobians fully expanded in SX (2-2.8 M instructions: far too
large for a C compiler). The compact form computes the same numbers (to rounding) with far
less code, which is what :mod:`lumbarfdk.export` and :mod:`lumbarfdk.fdk.compiled` generate:

* the muscle force as a reverse-mode product ``-(dl/dq)^T F`` of the path lengths, taken with
  the Abdomen angle held (its sites' forces act on L5, :mod:`lumbarfdk.model.lumbar_model`),
  then the angle set by its coupling;
* derivatives in ``x`` as forward directional derivatives of that product (one direction per
  call; an MX ``map`` loops over the directions);
* the muscles split into ``C_CHUNKS`` chunks, one SX function each, because a C compiler's
  time and memory grow faster than linearly with the size of one function (the residual's
  directional derivative as one function: 262 s and 4.5 GB at -O1; in 13 functions: 45 s and
  0.6 GB).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

C_CHUNKS = 12  # muscle chunks: separate C functions for the muscle terms


def muscle_chunks(n_muscles: int) -> list[list[int]]:
    """The muscle indices of each chunk."""
    return [c.tolist() for c in np.array_split(np.arange(n_muscles), C_CHUNKS)]


class MuscleTerms:
    """The muscle terms of one model on the SX symbols ``x`` (30), ``a`` and the locked posture
    angles ``t12l1``, ``hip``.

    ``t12l1_virtual``: the moment arms are also taken in the six T12-L1 coordinates, so
    :meth:`tau` has 36 rows (the 30 coordinates, then T12-L1 ``[rx, ry, rz, tx, ty, tz]``, as
    :meth:`lumbarfdk.fdk.equilibrium.Equilibrium.jacobian` with ``t12l1_rows``) and the
    directions of :meth:`length_direction` have 36 entries."""

    def __init__(self, model, x, a, t12l1, hip, t12l1_virtual: bool = False):
        self.x = x
        self.lengths = model.f_lengths(x, t12l1, hip)
        self.fmax_fl = model.muscles.active_force(self.lengths)  # Fmax * FL(l), the tension per unit activation
        self.force = a * self.fmax_fl + model.passive_tension(self.lengths)
        abd = self._abd = ca.SX.sym("abdomen_angle")
        self.abdomen_gain = np.asarray(ca.evalf(ca.jacobian(model.abdomen_angle(x), x))).ravel()  # the coupling is linear
        if t12l1_virtual:
            d12 = ca.SX.sym("t12l1_virtual", 6)
            self.lengths_held = model.f_lengths_virtual(x, t12l1, hip, d12, abd)
            self.q = ca.vertcat(x, d12)
            self._held, self._value = ca.vertcat(d12, abd), ca.vertcat(ca.DM.zeros(6), model.abdomen_angle(x))
        else:
            self.lengths_held = model.f_lengths_abdomen_held(x, t12l1, hip, abd)
            self.q = x
            self._held, self._value = abd, model.abdomen_angle(x)

    @property
    def held_symbols(self) -> ca.SX:
        """The symbols held while taking moment arms (the Abdomen angle; the T12-L1 virtual
        displacement first, with ``t12l1_virtual``), which :meth:`tau` sets to their values."""
        return self._held

    def tau(self, idx=slice(None)) -> ca.SX:
        """The generalized force of the muscles ``idx`` (= moment arms[idx]^T @ force[idx]), as a
        reverse-mode product."""
        return ca.substitute(-ca.jtimes(self.lengths_held[idx], self.q, self.force[idx], True), self._held, self._value)

    def abdomen_direction(self, idx=slice(None)) -> ca.SX:
        """``dl[idx]/d(Abdomen angle)``: what separates the derivative of the coupled lengths
        (:attr:`lengths`) from that at a held angle (:meth:`length_direction`)."""
        return ca.substitute(ca.jacobian(self.lengths_held[idx], self._abd), self._held, self._value)

    def length_direction(self, idx, v) -> ca.SX:
        """``dl[idx]/dq @ v`` at a held Abdomen angle (= -moment arms[idx] @ v)."""
        return ca.substitute(ca.jtimes(self.lengths_held[idx], self.q, v), self._held, self._value)


def random_stiffness(rng) -> np.ndarray:
    """Five random symmetric positive definite 6x6 bushing matrices with SI magnitudes and
    couplings (180, row-major per level): test points for checking compact functions against
    the virtual machine's."""
    k = np.zeros((5, 6, 6))
    for i in range(5):
        m = rng.normal(size=(6, 6))
        k[i] = m @ m.T + 6 * np.eye(6)
    k[:, :3, :3] *= 1e2
    k[:, 3:, 3:] *= 1e5
    k[:, :3, 3:] *= 1e3
    k[:, 3:, :3] *= 1e3
    return k.reshape(-1)
