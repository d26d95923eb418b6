"""The coupled FDK NLP on the structured muscle terms (the fast path), with its exact
constraint Jacobian and Lagrangian Hessian assembled from the kernels' own derivatives.

Exactly the NLP of :class:`lumbarfdk.fdk.problem.FDKProblem` (same decision vector, parameters,
bounds, constraint rows and order): its rule, sum, preload and non-muscle equilibrium terms are
the same SX expressions (:func:`lumbarfdk.fdk.problem.fdk_equations` with the muscle term as a
symbol ``M``), and ``M`` is the muscles' generalized force of
:class:`lumbarfdk.fdk.structured.StructuredMuscles` (path kernels mapped over the segments).

Derivatives by the chain rule, written out once here (the muscle terms are where the work is):
with ``z = Z x`` (the 30 coordinates, the T12-L1 virtual displacement at zero, the Abdomen
angle by its coupling), the lengths ``l = L(z)``, ``J = dL/dz`` (210 x 37), its first 36
columns ``Jq`` (the moment arms, negated), the tension ``F = a phi(l) + pi(l)``,

* ``M = -Jq^T F``;
* ``dM/dx = -(H_F[:36] + Jq^T diag(F') J) Z`` with ``H_F = d2(F . L)/dz2`` (F held);
  ``dM/da = -Jq^T diag(phi)``;
* for the Lagrangian term ``mu . M`` (``mu`` = the multipliers of the equilibrium rows times
  their scale; ``u = [mu; 0]``, ``D = J u``, ``G = dD/dz``)::

      d2/dx2 = -Z^T [d2(F . D + (F' D) . L)/dz2 + G^T F' J + J^T F' G + J^T (F'' D) J] Z
      d2/dxda = -Z^T [G^T diag(phi) + J^T diag(phi' D)]        d2/da2 = 0

The derivatives of L (``J``, ``H_F``, ``G`` and the Hessian above) come from
:class:`lumbarfdk.fdk.lifted.LiftedLengths` (the segments' own coordinates), evaluated by
CasADi's virtual machine or as its compiled C.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from lumbarfdk.fdk.problem import IPOPT_OPTIONS, fdk_equations

# The reference's settings, with the exact Hessian of the Lagrangian instead of L-BFGS. The bound
# multipliers are IPOPT's own and those of the parameters are not computed (the compiled
# functions have no derivatives of their own; the sensitivities use the reference problem).
FAST_IPOPT_OPTIONS = {**IPOPT_OPTIONS, "ipopt.hessian_approximation": "exact", "calc_lam_p": False, "calc_lam_x": False,
                      "no_nlp_grad": True}


def tension_derivatives(structured) -> ca.Function:
    """``l -> (phi, pi, phi', pi', phi'', pi'')``: the tension per unit activation, the passive
    tension and their first and second derivatives in the length (elementwise)."""
    nm = structured.model.n_muscles
    ls = ca.SX.sym("l", nm)
    ones = ca.DM.ones(nm)
    phi, pi = structured.tension(ls)
    dphi, dpi = ca.jtimes(phi, ls, ones), ca.jtimes(pi, ls, ones)  # elementwise: the diagonal
    return ca.Function("tension_derivatives", [ls], [phi, pi, dphi, dpi, ca.jtimes(dphi, ls, ones), ca.jtimes(dpi, ls, ones)],
                       ["l"], ["phi", "pi", "dphi", "dpi", "d2phi", "d2pi"])


def coupling_matrix(model) -> np.ndarray:
    """``Z`` (37 x 30): ``z = Z x``, the T12-L1 virtual displacement at zero and the Abdomen
    angle by its (linear) coupling."""
    nq = model.n_q
    xs = ca.SX.sym("x", nq)
    gain = np.asarray(ca.evalf(ca.jacobian(model.abdomen_angle(xs), xs))).ravel()
    return np.vstack([np.eye(nq), np.zeros((6, nq)), gain[None, :]])


class FastNLP:
    """One formulation's NLP on the structured muscle terms, with ``g``, ``jac_g`` and
    ``hess_lag`` as MX functions (the signatures IPOPT's ``nlpsol`` options take);
    ``reference``: the :class:`FDKProblem` whose layouts (bounds, names, ``split``) it shares."""

    def __init__(self, reference, structured, derivatives):
        self.reference = ref = reference
        eq = ref.equilibrium
        nq, nm, nf = eq.model.n_q, ref.n_muscles, ref.n_free
        d = derivatives  # first, segments, weighted, lagrangian: lumbarfdk.fdk.lifted.LiftedLengths or its compiled C
        muscle = ca.SX.sym("tau_muscle", nq + 6)
        e = fdk_equations(eq, ref.key, ref.preload_blocks, muscle=muscle, muscle_rows=structured.acting_rows())
        if e["rows"] != ref.rows:
            raise RuntimeError(f"fast path: equilibrium rows {e['rows']} differ from the reference's {ref.rows}")
        w = ca.vertcat(e["x_free"], e["a"], e["ratio"], e["compression_kN"])
        p = ca.vertcat(eq.k, eq.p, e["theta"])
        g = ca.vertcat(e["g_equilibrium"], e["g_rule"], e["g_sum"], e["g_preload"])
        ng, nw = g.numel(), w.numel()
        dg_dm = ca.jacobian(g, muscle)
        if ca.depends_on(dg_dm, ca.vertcat(w, p, muscle)):
            raise RuntimeError("fast path: the constraints must be affine in the muscle term")
        dg_dm = ca.DM(ca.evalf(dg_dm))
        lam = ca.SX.sym("lam_g", ng)
        # No common-subexpression elimination here: it costs ~1.1 s per formulation and gains nothing
        # measurable per call (the Lagrangian Hessian: 10.4 ms with it, 10.6 ms without).
        rest = ca.Function("fdk_rest", [w, p, muscle], [g, ca.jacobian(g, w)])
        rest_hess = ca.Function("fdk_rest_hessian", [w, p, lam],
                                [ca.hessian(ca.dot(lam, ca.substitute(g, muscle, ca.DM.zeros(nq + 6))), w)[0]])
        Tx = ca.DM(ref.T)  # x = Tx w
        Ea = ca.DM(ca.sparsify(ca.DM(np.eye(nw)[nf: nf + nm, :])))  # a = Ea w
        Z = ca.DM(coupling_matrix(eq.model))

        W, P = ca.MX.sym("x", nw), ca.MX.sym("p", p.numel())
        lam_f, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", ng)
        x, a = ca.mtimes(Tx, W), W[nf: nf + nm]
        posture = P[eq.k.numel(): eq.k.numel() + eq.p.numel()]
        t12l1, hip = posture[0], posture[1]
        z = ca.mtimes(Z, x)
        tension = tension_derivatives(structured)

        def muscle_terms(l, J):
            phi, pi, dphi, dpi, d2phi, d2pi = tension(l)
            F, dF, d2F = a * phi + pi, a * dphi + dpi, a * d2phi + d2pi
            Jq = J[:, : nq + 6]
            g_val, j_rest = rest(W, P, -ca.mtimes(Jq.T, F))
            return g_val, j_rest, phi, dphi, F, dF, d2F, Jq

        g_val = muscle_terms(*d.first(z, t12l1, hip))[0]  # g needs the lengths and moment arms alone
        self.g = ca.Function("fdk_fast_g", [W, P], [g_val], ["x", "p"], ["g"])

        # jac_g and hess_lag: the segment kernels once per call, their values passed on
        l, J, *kernels = d.segments(z, t12l1, hip)
        g_val, j_rest, phi, dphi, F, dF, d2F, Jq = muscle_terms(l, J)
        H_F = d.weighted(z, t12l1, hip, *kernels, F)
        dtau_dx = -ca.mtimes(H_F[: nq + 6, :] + ca.mtimes(Jq.T, dF * J), Z)
        dtau_da = -Jq.T * ca.repmat(phi.T, nq + 6, 1)
        dtau_dw = ca.mtimes(dtau_dx, Tx) + ca.mtimes(dtau_da, Ea)
        jac = ca.project(j_rest + ca.mtimes(dg_dm, dtau_dw), ca.jacobian_sparsity(ref.constraints, ref.w))
        self.jac_g = ca.Function("fdk_fast_jac_g", [W, P], [g_val, jac], ["x", "p"], ["g", "jac_g_x"])

        mu = ca.mtimes(dg_dm.T, lam_g)
        u = ca.vertcat(mu, 0)
        D = ca.mtimes(J, u)
        G, H = d.lagrangian(z, t12l1, hip, *kernels, u, F, dF * D)
        inner = H + ca.mtimes(G.T, dF * J) + ca.mtimes(J.T, dF * G) + ca.mtimes(J.T, (d2F * D) * J)
        h_xx = -ca.mtimes([Z.T, inner, Z])
        h_xa = -ca.mtimes(Z.T, G.T * ca.repmat(phi.T, G.shape[1], 1) + J.T * ca.repmat((dphi * D).T, J.shape[1], 1))
        cross = ca.mtimes([Tx.T, h_xa, Ea])
        hess = (ca.mtimes([Tx.T, h_xx, Tx]) + cross + cross.T + rest_hess(W, P, lam_g)
                + 2 * lam_f * ca.mtimes(Ea.T, Ea))
        hess = ca.triu(hess)
        self.hess_lag = ca.Function("fdk_fast_hess_lag", [W, P, lam_f, lam_g], [hess],
                                    ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])
        self.n_w, self.n_p, self.n_g = nw, p.numel(), ng
        self.Ea = Ea

    def functions(self) -> list[ca.Function]:
        return [self.g, self.jac_g, self.hess_lag]

    @staticmethod
    def ipopt(name, g, jac_g, hess_lag, n_free, n_muscles, options: dict | None = None) -> ca.Function:
        """IPOPT on ``(g, jac_g, hess_lag)`` (MX functions or compiled ``casadi.external``)."""
        W, P = ca.MX.sym("x", g.size1_in(0)), ca.MX.sym("p", g.size1_in(1))
        a = W[n_free: n_free + n_muscles]
        nlp = {"x": W, "p": P, "f": ca.sumsqr(a), "g": g(W, P)}
        opts = {**FAST_IPOPT_OPTIONS, "jac_g": jac_g, "hess_lag": hess_lag, **(options or {})}
        return ca.nlpsol(name, "ipopt", nlp, opts)
