"""The condensed AdapKoopPC quadratic program of one subsystem (paper Eq. 29-33).

Decision vector ``x = [U; s]``: U (N G,) jerks [m/s^3], time-major as in
:class:`~koopsumo.predictor.condensed.CondensedPredictor`, and s (n_s,) free slacks,
one per soft state row (``h`` and ``v`` of every vehicle, ``a`` of every CAV, at every
step). One slack per row (not one per vehicle shared over the horizon) keeps every
problem feasible whatever the prediction: a shared slack cannot cover a predicted
range wider than ``hi - lo``, which a poor model produces.

Cost (Eq. 29-30, the constant dropped, OSQP form 0.5 x'Px + q'x)::

    sum_k  q_cav_v (v_cav(k) - v_ref)^2 + q_hdv_dv dv_hdv(k)^2 + r_u |U(k-1)|^2 + rho |s|^2

with ES = f + Gamma U (f the free response). Constraints (Eq. 31-32)::

    lo - f_c <= Gamma_c U + E s <= hi - f_c      (state rows, soft through s)
    u_min    <=    U              <= u_max       (hard)

P and the constraint matrix depend only on the composition (setup once); each step
changes q, l, u only. ``rho`` is quadratic on a free slack, so a violation costs
``rho s^2`` per row and step: with rho = 1e4 against weights of order 10, 1 m or 1 m/s of
violation at one step costs as much as ~10 m/s of speed error held over the horizon.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.condensed import CondensedPredictor


@dataclass(frozen=True)
class MpcWeights:
    """Weights of Eq. 30 (paper Table 3) and the slack penalty."""

    q_cav_v: float = 10.0  #: CAV speed tracking [1/(m/s)^2]
    q_hdv_dv: float = 20.0  #: HDV speed difference [1/(m/s)^2]
    r_u: float = 2.0  #: jerk [1/(m/s^3)^2]
    slack: float = 1e4  #: quadratic penalty on each slack


@dataclass(frozen=True)
class MpcBounds:
    """Bounds of Eq. 32 (paper Table 3). ``v_max`` per vehicle is passed at run time."""

    h_min: float = 20.0  #: [m]
    h_max: float = 150.0  #: [m]
    v_min: float = 0.0  #: [m/s]
    a_min: float = -6.0  #: CAV acceleration [m/s^2]
    a_max: float = 6.0
    u_min: float = -6.0  #: CAV jerk [m/s^3]
    u_max: float = 6.0


class MpcProblem:
    """QP matrices of one composition and the per-step vectors.

    Args:
        pred: the condensed predictor of the composition.
        weights, bounds: see :class:`MpcWeights`, :class:`MpcBounds`.
    Attributes:
        P: (nx, nx) sparse upper-triangular. A: (m, nx) sparse. nu = N G, ns slacks.
        con_rows: flat ES rows of the soft state constraints (one slack each).
    """

    def __init__(self, pred: CondensedPredictor, weights: MpcWeights, bounds: MpcBounds) -> None:
        self.pred, self.w, self.b = pred, weights, bounds
        N, n, G = pred.N, pred.n, pred.G
        self.nu = N * G
        # cost rows: v of CAVs, dv of HDVs (quantity 1 resp. 2), every step
        cost_rows, cost_w = [], []
        for k in range(1, N + 1):
            for i in range(n):
                if pred.is_cav[i]:
                    cost_rows.append(pred.row(k, i, 1)); cost_w.append(weights.q_cav_v)
                else:
                    cost_rows.append(pred.row(k, i, 2)); cost_w.append(weights.q_hdv_dv)
        self.cost_rows = np.array(cost_rows, dtype=int)
        self.cost_w = np.array(cost_w)
        cost_cav = np.tile(pred.is_cav, N)  # which cost rows track a reference
        cav_of = np.full(n, -1)
        cav_of[pred.cav_idx] = np.arange(G)
        self._ref_rows = np.flatnonzero(cost_cav)
        self._ref_cav = np.tile(cav_of, N)[self._ref_rows]
        # constraint rows and their slack groups: h, v of all vehicles, a of CAVs
        groups: list[tuple[int, int]] = [(i, 0) for i in range(n)] + [(i, 1) for i in range(n)]
        groups += [(int(i), 2) for i in pred.cav_idx]
        self.n_groups = len(groups)  # constraint rows per step
        con_rows, con_grp = [], []
        for k in range(1, N + 1):
            for g, (i, q) in enumerate(groups):
                con_rows.append(pred.row(k, i, q)); con_grp.append(g)
        self.con_rows = np.array(con_rows, dtype=int)
        self.ns = len(self.con_rows)
        self._con_qty = np.array([groups[g][1] for g in con_grp], dtype=int)
        self._con_veh = np.array([groups[g][0] for g in con_grp], dtype=int)
        self._build_matrices()

    def _build_matrices(self) -> None:
        nu, ns = self.nu, self.ns
        Gq = self.pred.gamma[self.cost_rows]
        WG = self.cost_w[:, None] * Gq
        Puu = 2.0 * (Gq.T @ WG) + 2.0 * self.w.r_u * np.eye(nu)
        #: q_U = M (f_cost - ref_cost)
        self._M = 2.0 * WG.T
        Pss = sp.identity(ns, format="csc") * (2.0 * self.w.slack)
        self.P = sp.triu(sp.block_diag([sp.csc_matrix(np.triu(Puu)), Pss], format="csc"), format="csc")
        Gc = self.pred.gamma[self.con_rows]
        Gc[np.abs(Gc) < 1e-12] = 0.0  # exact zeros of the block structure stay structural
        top = sp.hstack([sp.csc_matrix(Gc), sp.identity(ns, format="csc")])
        bot = sp.hstack([sp.identity(nu, format="csc"), sp.csc_matrix((nu, ns))])
        self.A = sp.vstack([top, bot], format="csc")
        self.nx = nu + ns
        self.m = self.A.shape[0]
        self._u_lo = np.full(nu, self.b.u_min)
        self._u_hi = np.full(nu, self.b.u_max)
        self._zeros_s = np.zeros(ns)
        self._shift_cache: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def state_bounds(self, v_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds (lo, hi) of the soft state rows, given the speed limit per vehicle (n,) [m/s]."""
        b = self.b
        lo = np.array([b.h_min, b.v_min, b.a_min])[self._con_qty]
        hi = np.array([b.h_max, 0.0, b.a_max])[self._con_qty]
        is_v = self._con_qty == 1
        hi[is_v] = np.asarray(v_max, float)[self._con_veh[is_v]]
        return lo, hi

    def vectors(self, free: np.ndarray, v_ref: np.ndarray, lo: np.ndarray, hi: np.ndarray
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, l, u for this step.

        Args:
            free: (N ny,) free response ``Phi S(t) + psi v_0``.
            v_ref: (G,) reference speed per CAV [m/s] (held over the horizon).
            lo, hi: from :meth:`state_bounds` (fixed per composition).
        """
        err = free[self.cost_rows]
        err[self._ref_rows] -= np.asarray(v_ref, float)[self._ref_cav]
        f_con = free[self.con_rows]
        return (np.concatenate([self._M @ err, self._zeros_s]),
                np.concatenate([lo - f_con, self._u_lo]), np.concatenate([hi - f_con, self._u_hi]))

    def shift_index(self, k: int) -> tuple[np.ndarray, np.ndarray]:
        """Gather indices that move x and y ``k`` steps ahead in time (last step repeated).

        x = [U (N, G); s (N, groups)] and y = [state rows (N, groups); jerk rows (N, G)],
        each block time-major. Cached per k.
        """
        k = int(min(max(k, 0), self.pred.N))
        if k not in self._shift_cache:
            N = self.pred.N
            t = np.minimum(np.arange(N) + k, N - 1)

            def blk(width: int, base: int) -> np.ndarray:
                return (base + t[:, None] * width + np.arange(width)[None, :]).reshape(-1)

            G, ng = self.pred.G, self.n_groups
            ix = np.concatenate([blk(G, 0), blk(ng, self.nu)])
            iy = np.concatenate([blk(ng, 0), blk(G, self.ns)])
            self._shift_cache[k] = (ix, iy)
        return self._shift_cache[k]

    def slacks(self, x: np.ndarray) -> np.ndarray:
        """The slack part of a solution (ns,) [m, m/s, m/s^2 by group]."""
        return x[self.nu:]

    def jerks(self, x: np.ndarray) -> np.ndarray:
        """U reshaped (N, G) [m/s^3]."""
        return x[: self.nu].reshape(self.pred.N, self.pred.G)

    def cost(self, x: np.ndarray, free: np.ndarray, v_ref: np.ndarray) -> float:
        """Full cost of Eq. 29 incl. the constant, for tests and diagnostics."""
        err = (free + self.pred.gamma @ x[: self.nu])[self.cost_rows]
        err[self._ref_rows] -= np.asarray(v_ref, float)[self._ref_cav]
        s = self.slacks(x)
        return float(np.sum(self.cost_w * err ** 2) + self.w.r_u * np.sum(x[: self.nu] ** 2)
                     + self.w.slack * np.sum(s ** 2))
