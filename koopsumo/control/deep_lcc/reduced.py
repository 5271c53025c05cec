"""DeeP-LCC's QP in g, reduced to the values of its constraint rows (same minimiser).

The QP of :mod:`koopsumo.control.deep_lcc.core` is ``min 0.5 g'Pg + q'g`` over g
(T - L + 1 = 1172 entries at 50 vehicles) with P constant and dense, the equality rows
``[Up; Ep; Ef] g = b`` and the inequality rows ``l <= [Uf; S] g (+ slack) <= u``. On
OSQP the dense KKT factor of that problem (~2.6 M entries) made every ADMM iteration cost
tens of milliseconds. The rows ``Mc = [Up; Ep; Ef; Uf; S]`` are far fewer than the
columns, and dependent (the CAVs' kinematics hold exactly in the data: at 50 vehicles,
20 % CAVs, rank 463 of 739 rows). With B an independent subset of the rows (pivoted QR),
``w = Mc_B g`` their values, Z an orthonormal basis of the null space of Mc::

    g = F w + d,   F = (I - Z K Z'P) G,   d = -Z K Z' q,   K = (Z'PZ)^-1,   Mc_B G = I

is the minimiser over the directions no constraint sees, the other rows are
``Mc_D g = C w`` with ``C = Mc_D G``, and the objective is ``0.5 w'Hw + w'F'q`` with
``H = F'PF`` (F'P d = 0). The equality rows in B are then fixed values, the inequality
rows in B plain bounds, the rows in D general rows in w: a QP in the free values of w
(354 at 50 vehicles, 20 % CAVs) whose matrices are constant, so OSQP is set up once and
each step updates q, l, u. The same minimiser; OSQP's tolerances apply in the new
variables (the test compares the commands).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.linalg as sl
import scipy.sparse as sp

from koopsumo.predictor.qp import QPResult, make_qp

#: |R_ii| below this fraction of the largest: Mc is treated as rank deficient (no reduction)
RANK_TOL = 1e-4


class ReducedQP:
    """The reduced problem of one data set.

    Args:
        P: (ng, ng) the Hessian in g. Mc: (r, ng) the constraint rows, equality rows first
            (``n_eq`` of them), then the inequality rows. ns: slacks on the last ``ns``
            rows (penalty ``0.5 slack_weight s^2``). Yp: (Ti p, ng); lambda_y: q =
            -lambda_y Yp' y_ini.
    Raises ValueError when Mc's rank leaves no null space (the caller then solves in g).
    """

    def __init__(
        self,
        P: np.ndarray,
        Mc: np.ndarray,
        n_eq: int,
        ns: int,
        slack_weight: float,
        Yp: np.ndarray,
        lambda_y: float,
        settings: dict[str, Any],
    ) -> None:
        r, ng = Mc.shape
        Q, R, piv = sl.qr(Mc.T, pivoting=True)
        d = np.abs(np.diag(R))
        rank = int(np.sum(d > RANK_TOL * d[0]))
        if rank >= ng:
            raise ValueError(f"{r} constraint rows of rank {rank} for {ng} columns")
        B, D = piv[:rank], piv[rank:]
        R11 = R[:rank, :rank]
        Z = Q[:, rank:]
        G = sl.solve_triangular(R11, Q[:, :rank].T).T  # Mc_B G = I
        C = sl.solve_triangular(R11, R[:rank, rank:]).T  # Mc_D = C Mc_B
        PG = P @ G
        ZPG = Z.T @ PG
        cK = sl.cho_factor(Z.T @ P @ Z)
        KZPG = sl.cho_solve(cK, ZPG)
        F = G - Z @ KZPG  # (ng, rank)
        H = G.T @ PG - ZPG.T @ KZPG
        self.D = lambda_y * (Z @ sl.cho_solve(cK, Z.T @ Yp.T))  # d = D y_ini
        self._layout(B, D, n_eq, r, ns)
        fe, ff = self.fixed, self.free
        self.F = F
        self.H_fe = H[np.ix_(ff, fe)]
        self.L_y = -lambda_y * (Yp @ F[:, ff]).T  # F_free' q = L_y y_ini
        self.C_e, C_f = C[:, fe], C[:, ff]
        nf, nd = len(ff), len(D)
        Hff = H[np.ix_(ff, ff)]
        P_red = sp.block_diag([sp.csc_matrix(np.triu(0.5 * (Hff + Hff.T))), slack_weight * sp.eye(ns)], format="csc")
        # rows: the free values (identity), then the dependent rows C_f w_free; slack where a spacing row
        A_w = sp.vstack([sp.eye(nf), sp.csc_matrix(C_f)])
        S = sp.csc_matrix((np.ones(len(self.slack_of)), (self.slack_row, self.slack_of)), shape=(nf + nd, ns))
        A_red = sp.hstack([A_w, S], format="csc") if ns else A_w.tocsc()
        self.n_free = nf
        self.qp = make_qp("osqp", **settings)
        inf = np.full(nf + nd, np.inf)
        self.qp.setup(P_red, np.zeros(nf + ns), A_red, -inf, inf)

    def _layout(self, B: np.ndarray, D: np.ndarray, n_eq: int, r: int, ns: int) -> None:
        """Which values of w are fixed (equality rows in B), which free; the original
        row of each QP row; the slack of each spacing row."""
        self.B, self.Drows, self.n_eq = B, D, n_eq
        self.fixed = np.flatnonzero(B < n_eq)
        self.free = np.flatnonzero(B >= n_eq)
        self.row_of = np.concatenate([B[self.free], D])  # original row of each QP row
        first_slack = r - ns
        has = self.row_of >= first_slack
        self.slack_row = np.flatnonzero(has)
        self.slack_of = self.row_of[has] - first_slack
        self.ns = ns

    def solve(self, eq: np.ndarray, y_ini: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[QPResult, Any]:
        """One step: equality values ``eq`` (n_eq,), past outputs ``y_ini`` (flat), bounds
        ``lo``, ``hi`` of the inequality rows (in Mc's order after the equality rows).
        Returns the result and g (None without a solution)."""
        lo_all = np.concatenate([eq, lo])
        hi_all = np.concatenate([eq, hi])
        w_e = eq[self.B[self.fixed]]
        shift = np.concatenate([np.zeros(self.n_free), self.C_e @ w_e])
        q = np.concatenate([self.H_fe @ w_e + self.L_y @ y_ini, np.zeros(self.ns)])
        self.qp.update(q=q, l=lo_all[self.row_of] - shift, u=hi_all[self.row_of] - shift)
        res = self.qp.solve()
        if res.x is None:
            return res, None
        w = np.empty(len(self.B))
        w[self.fixed], w[self.free] = w_e, res.x[: self.n_free]
        return res, self.F @ w + self.D @ y_ini
