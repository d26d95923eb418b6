"""Muscle-length derivatives in the segments' own coordinates (the compact form of the fast path).

CasADi's AD of the mapped pose kernels of :class:`lumbarfdk.fdk.structured.StructuredMuscles`
pushes 37 directions through every kernel and through the whole kinematic chain: correct, but
its generated C was 24 MB for the second derivatives and 74 MB with the third (it did not
compile in reasonable time). Here the chain rule is taken at two levels:

* the *frames*: every body's world pose, and for each wrap geom the pose of the bodies its two
  sites are on relative to the geom's body, ``Q(z)`` (12 numbers each; a small SX function with
  its Jacobian ``J_Q`` and the weighted Hessians ``d2(Omega . Q)/dz2``, ``d(J_Q u)/dz``);
* the *segments*: every segment's two end points ``y_s`` (6 numbers: world points of a straight
  segment, the points in the geom frame of a wrap) are affine in ``Q``: ``y = A vec(Q) + b``;
  the segment length is a kernel of ``y_s`` alone, with its 6-gradient and 6x6 Hessian.

Then ``l = S k(y)``, ``J = S Gk A J_Q`` and the weighted second derivatives are sums of 6x6
blocks and of the frames' weighted Hessians. The interface is the one
:class:`~lumbarfdk.fdk.fast_problem.FastNLP` consumes (``first``; ``segments``, whose kernel
values ``weighted`` and ``lagrangian`` take as inputs). The third-order term of ``lagrangian`` (the curvature of the moment arms
weighted by the multipliers) is taken the same way: the kernels' third derivative along the
segment's velocity, and the frames' third derivative along ``u`` (``frames_third``).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from lumbarfdk.model import muscle_paths as mp



def _point_kernel(kind: str, third: bool = False) -> ca.Function:
    """``(y (6), radius, side (3)) -> (length, gradient (6), Hessian (6x6))`` of one segment from
    its two end points: straight (world points), or a wrap in the geom frame (MuJoCo's wrap of
    the reference; the straight length where it does not wrap is ``|p1 - p0|``, the same as the
    world distance). ``third``: the function ``(y, radius, side, v) -> d(Hessian v)/dy``."""
    y, radius, side = ca.SX.sym("y", 6), ca.SX.sym("radius"), ca.SX.sym("side", 3)
    p0, p1 = y[0:3], y[3:6]
    straight = ca.norm_2(p1 - p0)
    if kind == "straight":
        length = straight
    else:
        _, geom_type, side_kind = kind.split("/")
        sp = None if side_kind == "none" else side
        inside = {"none": None, "inside": True, "outside": False}[side_kind]
        ok, wrapped, _, _ = mp.wrap_local_points(p0, p1, geom_type, radius, sp, inside)
        length = mp._ife(ok, wrapped, straight)
    grad = ca.gradient(length, y)
    hess = ca.jacobian(grad, y)
    name = "point_" + kind.replace("/", "_")
    if third:  # d(hess @ v)/dy: the third derivative along v, as the Hessian of the directional
        # derivative (the same symmetric matrix; 3.4x fewer instructions for a sphere wrap than
        # the Jacobian of hess @ v, which differentiates all 36 entries of the Hessian)
        v = ca.SX.sym("v", 6)
        return ca.Function(name + "_third", [y, radius, side, v], [ca.hessian(ca.jtimes(length, y, v), y)[0]],
                           ["y", "radius", "side", "v"], ["third"], {"cse": True})
    return ca.Function(name, [y, radius, side], [length, grad, hess], ["y", "radius", "side"],
                       ["length", "gradient", "hessian"], {"cse": True})


class LiftedLengths:
    """The muscle lengths of a :class:`StructuredMuscles` and their derivatives in ``z``
    (37: the 30 coordinates, the T12-L1 virtual displacement, the Abdomen angle), as MX
    functions (``first``, ``weighted``, ``lagrangian``) that :class:`~lumbarfdk.fdk.fast_problem.FastNLP` consumes."""

    def __init__(self, structured):
        model, paths = structured.model, structured.paths
        nq = model.n_q
        nz = nq + 7
        zs, ts, hs = ca.SX.sym("z", nz), ca.SX.sym("t12l1"), ca.SX.sym("hip")
        poses = structured.body_poses(zs[:nq], ts, hs, zs[nq: nq + 6], zs[nq + 6])  # 12 x n_bodies (SX)
        frames = [poses[:, i] for i in range(len(paths.bodies))]
        frame_of: dict = {("world", b): i for i, b in enumerate(paths.bodies)}

        def relative(body, geom_body):  # the pose of `body` in the frame of `geom_body`
            key = (body, geom_body)
            if key not in frame_of:
                Pa, Pg = frames[paths.bodies.index(body)], frames[paths.bodies.index(geom_body)]
                Ra, ta, Rg, tg = ca.reshape(Pa[0:9], 3, 3), Pa[9:12], ca.reshape(Pg[0:9], 3, 3), Pg[9:12]
                frames.append(ca.vertcat(ca.reshape(Rg.T @ Ra, 9, 1), Rg.T @ (ta - tg)))
                frame_of[key] = len(frames) - 1
            return frame_of[key]

        # Segments in one global order (kernel kinds in turn); rows of A and b: 6 per segment.
        kinds, rows, a_blocks, b_rows, radius, side, weights = [], [], [], [], [], [], []
        for name, g in paths.groups.items():
            if name.endswith("/moving"):
                raise NotImplementedError("lifted lengths: a side site on another body than its geom's")
            n = len(g["rows"])
            inp = g["inputs"]
            for i in range(n):
                kinds.append(name)
                if name == "straight":
                    cols = [frame_of[("world", paths.bodies[inp["pose_a"][i]])], frame_of[("world", paths.bodies[inp["pose_b"][i]])]]
                    mats = [np.eye(3), np.eye(3)]
                    offs = [np.zeros(3), np.zeros(3)]
                    sites = [inp["site_a"][i], inp["site_b"][i]]
                    radius.append(0.0)
                    side.append(np.zeros(3))
                else:
                    gb = paths.bodies[inp["pose_geom"][i]]
                    cols = [relative(paths.bodies[inp["pose_a"][i]], gb), relative(paths.bodies[inp["pose_b"][i]], gb)]
                    gmat = np.asarray(inp["geom_mat"][i], float).reshape(3, 3)
                    gpos = np.asarray(inp["geom_pos"][i], float)
                    mats, offs = [gmat.T, gmat.T], [-gmat.T @ gpos, -gmat.T @ gpos]
                    sites = [inp["site_a"][i], inp["site_b"][i]]
                    radius.append(float(inp["radius"][i][0]))
                    side.append(gmat.T @ (np.asarray(inp["site_side"][i], float) - gpos))
                a_blocks.append([(c, m @ np.hstack([s[0] * np.eye(3), s[1] * np.eye(3), s[2] * np.eye(3), np.eye(3)]))
                                 for c, m, s in zip(cols, mats, sites)])
                b_rows.append(np.concatenate(offs))
                rows.append(g["rows"][i])
        nseg, ncol = len(kinds), len(frames)
        A = np.zeros((6 * nseg, 12 * ncol))
        for s, blocks in enumerate(a_blocks):
            for j, (c, block) in enumerate(blocks):
                A[6 * s + 3 * j: 6 * s + 3 * j + 3, 12 * c: 12 * c + 12] += block
        S = np.zeros((model.n_muscles, nseg))
        for s, per in enumerate(rows):
            m, w = per
            S[m, s] += w
        self.n_segments, self.n_frames = nseg, ncol
        Qv = ca.vertcat(*frames)
        Om, us = ca.SX.sym("omega", 12 * ncol), ca.SX.sym("u", nz)
        JQ = ca.jacobian(Qv, zs)
        self.frames = ca.Function("frames", [zs, ts, hs], [Qv, JQ], ["z", "t12l1", "hip"], ["Q", "J_Q"], {"cse": True})
        self.frames_hessian = ca.Function("frames_weighted_hessian", [zs, ts, hs, Om], [ca.hessian(ca.dot(Om, Qv), zs)[0]],
                                          ["z", "t12l1", "hip", "omega"], ["H"], {"cse": True})
        self.frames_third = ca.Function("frames_third", [zs, ts, hs, us, Om], [ca.hessian(ca.dot(Om, ca.jtimes(Qv, zs, us)), zs)[0]],
                                        ["z", "t12l1", "hip", "u", "omega"], ["H"], {"cse": True})
        self.frames_direction = ca.Function("frames_direction_jacobian", [zs, ts, hs, us], [ca.jacobian(ca.jtimes(Qv, zs, us), zs)],
                                            ["z", "t12l1", "hip", "u"], ["dJQu"], {"cse": True})

        # MX: kernels mapped per kind over the segments, in the global order.
        A_dm, b_dm = ca.DM(ca.sparsify(ca.DM(A))), ca.DM(np.concatenate(b_rows))
        S_dm = ca.DM(ca.sparsify(ca.DM(S)))
        const = ca.DM(paths.constant)
        rep36 = ca.DM(ca.sparsify(ca.DM(np.kron(np.eye(nseg), np.ones((36, 1))))))
        sp_grad = ca.Sparsity(nseg, 6 * nseg, list(range(0, 6 * nseg + 1)), [s for s in range(nseg) for _ in range(6)])
        sp_block = ca.DM(ca.sparsify(ca.DM(np.kron(np.eye(nseg), np.ones((6, 6)))))).sparsity()  # 6x6 blocks
        order = []  # (kind, first, count)
        for k in kinds:
            if not order or order[-1][0] != k:
                order.append([k, len([1 for o in order for _ in range(o[2])]), 0])
            order[-1][2] += 1
        radius_dm, side_dm = np.array(radius), np.array(side).T

        z, t, h = ca.MX.sym("z", nz), ca.MX.sym("t12l1"), ca.MX.sym("hip")
        Q, J_Q = self.frames(z, t, h)
        y = ca.mtimes(A_dm, Q) + b_dm
        k_parts, g_parts, h_parts = [], [], []
        for kind, first, count in order:
            f = _point_kernel(kind).map(count, "serial")
            Y = ca.reshape(y[6 * first: 6 * (first + count)], 6, count)
            kv, gv, hv = f(Y, ca.DM(radius_dm[first: first + count]).T, ca.DM(side_dm[:, first: first + count]))
            k_parts.append(kv)
            g_parts.append(ca.vec(gv))
            h_parts.append(ca.vec(hv))
        kseg = ca.horzcat(*k_parts).T
        grad = ca.vertcat(*g_parts)  # 6 per segment
        hess = ca.vertcat(*h_parts)  # 36 per segment, column-major blocks
        Gk = ca.sparsity_cast(grad, sp_grad)  # nseg x 6 nseg, row s = the gradient of segment s
        l = ca.mtimes(S_dm, kseg) + const
        Yp = ca.mtimes(A_dm, J_Q)  # dy/dz (6 nseg x 37)
        J = ca.mtimes(S_dm, ca.mtimes(Gk, Yp))
        self.first = ca.Function("lengths_first", [z, t, h], [l, J], ["z", "t12l1", "hip"], ["l", "J"])
        # The kernels' values once per iterate: the Jacobian and the Hessian of an iterate take
        # them as inputs instead of evaluating the segments again (1.1 ms each).
        self.segments = ca.Function("lengths_segments", [z, t, h], [l, J, y, grad, hess, Yp],
                                    ["z", "t12l1", "hip"], ["l", "J", "y", "grad", "hess", "Yp"])
        y_, grad_, hess_ = ca.MX.sym("y", y.sparsity()), ca.MX.sym("grad", grad.sparsity()), ca.MX.sym("hess", hess.sparsity())
        Yp_ = ca.MX.sym("Yp", Yp.sparsity())
        kernels = [y_, grad_, hess_, Yp_]
        kernel_names = ["y", "grad", "hess", "Yp"]

        def weighted_hessian(weight, grad, hess, Yp):
            """d2(weight . L)/dz2 for muscle weights (210)."""
            c = ca.mtimes(S_dm.T, weight)  # per segment
            K = ca.sparsity_cast(hess * ca.mtimes(rep36, c), sp_block)
            omega = ca.mtimes(A_dm.T, ca.mtimes(ca.sparsity_cast(grad, sp_grad).T, c))
            return ca.mtimes(Yp.T, ca.mtimes(K, Yp)) + self.frames_hessian(z, t, h, omega)

        f = ca.MX.sym("force", model.n_muscles)
        self.weighted = ca.Function("lengths_weighted_hessian", [z, t, h, *kernels, f],
                                    [weighted_hessian(f, grad_, hess_, Yp_)],
                                    ["z", "t12l1", "hip", *kernel_names, "force"], ["H_F"])
        u, w1, w2 = ca.MX.sym("u", nz), ca.MX.sym("w1", model.n_muscles), ca.MX.sym("w2", model.n_muscles)
        # G = dD/dz, D = J u = S Gk (A J_Q u): the Hessians of the kernels along ydot, and the
        # derivative of ydot = A J_Q u.
        ydot = ca.mtimes(Yp_, u)
        Kd = ca.sparsity_cast(hess_, sp_block)
        r = ca.mtimes(Kd, ydot)  # the kernels' Hessians times ydot, 6 per segment
        R = ca.sparsity_cast(r, sp_grad)
        # d2(w1 . D)/dz2 (module docstring of lumbarfdk.fdk.fast_problem), with c = S^T w1 per
        # segment: Yp^T K3 Yp + Yp^T Kc Ydot + Ydot^T Kc Yp + d2(omega1 . Q) + d2(omega2 . J_Q u),
        # K3 = blocks c_s d(hess_s ydot_s)/dy, Kc = blocks c_s hess_s, Ydot = A d(J_Q u)/dz,
        # omega1 = A^T (Kc ydot), omega2 = A^T Gk^T c.
        c = ca.mtimes(S_dm.T, w1)
        crep = ca.mtimes(rep36, c)
        third = []
        for kind, first, count in order:
            f = _point_kernel(kind, third=True).map(count, "serial")
            Y = ca.reshape(y_[6 * first: 6 * (first + count)], 6, count)
            V = ca.reshape(ydot[6 * first: 6 * (first + count)], 6, count)
            third.append(ca.vec(f(Y, ca.DM(radius_dm[first: first + count]).T, ca.DM(side_dm[:, first: first + count]), V)))
        # The w2 term, d2(w2 . L)/dz2 = Yp^T K2 Yp + d2(omega3 . Q), shares the products: one
        # sandwich of K3 + K2 (same 6x6 blocks) and one call of the frames' weighted Hessian
        # (linear in its weights) for omega1 + omega3.
        c2 = ca.mtimes(S_dm.T, w2)
        blocks = ca.sparsity_cast(ca.vertcat(*third) * crep + hess_ * ca.mtimes(rep36, c2), sp_block)
        Kc = ca.sparsity_cast(hess_ * crep, sp_block)
        dJQu = self.frames_direction(z, t, h, u)
        Ydot = ca.mtimes(A_dm, dJQu)
        cross = ca.mtimes(Yp_.T, ca.mtimes(Kc, Ydot))
        Gk_ = ca.sparsity_cast(grad_, sp_grad)
        omega13 = ca.mtimes(A_dm.T, ca.mtimes(Kc, ydot) + ca.mtimes(Gk_.T, c2))
        omega2 = ca.mtimes(A_dm.T, ca.mtimes(Gk_.T, c))
        hessian = (ca.mtimes(Yp_.T, ca.mtimes(blocks, Yp_)) + cross + cross.T + self.frames_hessian(z, t, h, omega13)
                   + self.frames_third(z, t, h, u, omega2))
        G = ca.mtimes(S_dm, ca.mtimes(R, Yp_) + ca.mtimes(Gk_, Ydot))
        self.lagrangian = ca.Function("lengths_lagrangian", [z, t, h, *kernels, u, w1, w2], [G, hessian],
                                      ["z", "t12l1", "hip", *kernel_names, "u", "w1", "w2"], ["G", "H"])
