"""``lti_mpc``'s QP in two equivalent forms (same minimiser; docs/PERFORMANCE.md).

The platoon model ``x(k+1) = Ad x(k) + Bd u(k) + Hd eps(k)``, ``y(k) = C x(k)`` is
re-linearised every step (v* moves), so its matrices change every step while their
sparsity pattern does not. The QP over N steps, outputs y(0)..y(N-1), inputs
u(0)..u(N-1)::

    min  sum_k ||y(k)||^2_Q + weight_u ||u||^2 + slack_weight ||slack||^2
    s.t. u_min <= u <= u_max,   lo <= s~_j(k) - c v~_j(k) (+ slack) <= hi   (kept rows)

:class:`SparseLccQP` (OSQP, the default) keeps the states x(1)..x(N-1) as variables
with the dynamics as equality rows: P is diagonal, A has a few entries per row, and
each step only the values of Ad's entries (``update(Ax=)``) and l, u change. OSQP's
refactorisation and iterations then cost a few hundred microseconds at 50 vehicles,
where the condensed form (dense 210 x 210 P, dense spacing rows) cost ~40 ms of
refactorisation per step.

:class:`CondensedLccQP` is the condensed form (``y = O x0 + T u``), kept for the dense
backend ``daqp`` (which wants few variables) and as the reference the tests compare with.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.lcc import lifted
from koopsumo.predictor.qp import DenseQP, QPResult, make_qp


def rollout(
    Ad: np.ndarray, Bd: np.ndarray, Hd: np.ndarray, x0: np.ndarray, U: np.ndarray, eps: np.ndarray
) -> np.ndarray:
    """States x(0)..x(N-1) (N, nx) of the model under inputs U (N, m) and head errors eps (N,)."""
    N = U.shape[0]
    X = np.empty((N, len(x0)))
    X[0] = x0
    drive = U @ Bd.T + np.outer(eps, Hd[:, 0])
    for k in range(N - 1):
        X[k + 1] = Ad @ X[k] + drive[k]
    return X


class SpacingRows:
    """The kept spacing rows: step k >= 1, state index of the CAV's s~ and v~, coefficient c."""

    def __init__(self, step: np.ndarray, s_state: np.ndarray, v_state: np.ndarray, coef: np.ndarray) -> None:
        self.step, self.s_state, self.v_state, self.coef = step, s_state, v_state, coef

    def __len__(self) -> int:
        return len(self.step)


class SparseLccQP:
    """State-space form on OSQP: variables ``[u(0..N-1), x(1..N-1), slack]``.

    Args:
        pattern: (nx, nx) bool, the entries of Ad that may be nonzero.
        Bd: (nx, m) constant input matrix. state_w: (nx,) weight of each state (C'QC diagonal).
        rows: the spacing rows. soft: one slack per spacing row.
    """

    def __init__(
        self,
        pattern: np.ndarray,
        Bd: np.ndarray,
        state_w: np.ndarray,
        rows: SpacingRows,
        N: int,
        weight_u: float,
        slack_weight: float,
        soft: bool,
        settings: dict[str, Any],
    ) -> None:
        nx, m = Bd.shape
        self.N, self.m, self.nx = N, m, nx
        self.nu, self.ns = N * m, (len(rows) if soft else 0)
        nz = self.nu + (N - 1) * nx + self.ns
        self.ad_r, self.ad_c = np.nonzero(pattern)
        P = sp.diags(
            np.concatenate(
                [np.full(self.nu, 2.0 * weight_u), np.tile(2.0 * state_w, N - 1), np.full(self.ns, 2.0 * slack_weight)]
            )
        ).tocsc()
        r, c, v, src = self._entries(Bd, rows)
        ids = sp.csc_matrix((np.arange(1, len(r) + 1, dtype=float), (r, c)), shape=(self.n_rows, nz))
        ids.sort_indices()
        order = ids.data.astype(int) - 1  # CSC position -> entry
        self._vals, self._src, self._order = v, src, order
        self._shape = (self.n_rows, nz)
        A = sp.csc_matrix((v[order], ids.indices, ids.indptr), shape=self._shape)
        self.qp = make_qp("osqp", **settings)
        inf = np.full(self.n_rows, np.inf)
        self.qp.setup(P, np.zeros(nz), A, -inf, inf)
        self.rows = rows

    def _entries(self, Bd: np.ndarray, rows: SpacingRows) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """COO entries of A; ``src`` is the index into Ad's pattern entries (-1: constant)."""
        N, m, nx, nu = self.N, self.m, self.nx, self.nu
        ne = (N - 1) * nx  # dynamics rows first: x(k+1) - Ad x(k) - Bd u(k) = Hd eps(k) (+ Ad x0)
        R, Cc, V, S = [], [], [], []
        xcol = lambda k: nu + (k - 1) * nx  # noqa: E731  column of x(k), k >= 1
        br, bc = np.nonzero(Bd)
        na = len(self.ad_r)
        for k in range(N - 1):
            base = k * nx
            R += [base + np.arange(nx), base + br]
            Cc += [xcol(k + 1) + np.arange(nx), k * m + bc]
            V += [np.ones(nx), -Bd[br, bc]]
            S += [np.full(nx, -1), np.full(len(br), -1)]
            if k >= 1:
                R.append(base + self.ad_r)
                Cc.append(xcol(k) + self.ad_c)
                V.append(np.zeros(na))
                S.append(np.arange(na))
        # box rows on u
        R.append(ne + np.arange(nu))
        Cc.append(np.arange(nu))
        V.append(np.ones(nu))
        S.append(np.full(nu, -1))
        # spacing rows: s~ - c v~ of x(k) (+ slack)
        r0, nr = ne + nu, len(rows)
        ri = r0 + np.arange(nr)
        R += [ri, ri[rows.coef != 0]]
        Cc += [xcol(rows.step) + rows.s_state, (xcol(rows.step) + rows.v_state)[rows.coef != 0]]
        V += [np.ones(nr), -rows.coef[rows.coef != 0]]
        S += [np.full(nr, -1), np.full(int(np.sum(rows.coef != 0)), -1)]
        if self.ns:
            R.append(ri)
            Cc.append(nu + (N - 1) * nx + np.arange(nr))
            V.append(np.ones(nr))
            S.append(np.full(nr, -1))
        self.n_eq, self.n_rows = ne, r0 + nr
        return (np.concatenate(R), np.concatenate(Cc), np.concatenate(V), np.concatenate(S))

    def solve(
        self,
        Ad: np.ndarray,
        Hd: np.ndarray,
        x0: np.ndarray,
        eps: np.ndarray,
        X_guess: np.ndarray,
        guess: np.ndarray,
        bounds: tuple[np.ndarray, np.ndarray, float, float],
    ) -> QPResult:
        """One solve; ``bounds`` = (lo, hi) of the spacing rows [their units], u_min, u_max."""
        N = self.N
        vals = self._vals.copy()
        moved = self._src >= 0
        vals[moved] = -Ad[self.ad_r, self.ad_c][self._src[moved]]
        rhs = np.outer(eps[: N - 1], Hd[:, 0])
        rhs[0] += Ad @ x0
        lo, hi, u_min, u_max = bounds
        eq = rhs.reshape(-1)
        l = np.concatenate([eq, np.full(self.nu, u_min), lo])
        u = np.concatenate([eq, np.full(self.nu, u_max), hi])
        self.qp.update(l=l, u=u, Ax=vals[self._order])
        self.qp.warm_start(x=np.concatenate([guess.reshape(-1), X_guess[1:N].reshape(-1), np.zeros(self.ns)]))
        return self.qp.solve()

    def slack(self, x: np.ndarray) -> np.ndarray:
        return x[len(x) - self.ns :] if self.ns else np.zeros(0)


class CondensedLccQP:
    """The condensed form ``y = O x0 + T u (+ T_eps eps)``: variables ``[u, slack]``.

    Args:
        C: (p, nx) outputs. q_out: (p,) output weights. s_rows, v_rows: output rows
        of the kept spacing rows (time-major, p per step); coef: their coefficients;
        A_mask: the fixed pattern of the constraint matrix.
    """

    def __init__(
        self,
        C: np.ndarray,
        q_out: np.ndarray,
        sel: tuple[np.ndarray, np.ndarray, np.ndarray],
        T0: np.ndarray,
        N: int,
        m: int,
        weights: tuple[float, float],
        soft: bool,
        backend: str,
        settings: dict[str, Any],
    ) -> None:
        self.C, self.N, self.m = C, N, m
        self.s_rows, self.v_rows, self.coef = sel
        self.ns = len(self.coef) if soft else 0
        self.weight_u, self.slack_weight = weights
        self.Qd = np.tile(q_out, N)
        nv = N * m
        S0 = T0[self.s_rows] - self.coef[:, None] * T0[self.v_rows]
        mask_s = np.abs(S0) > 0
        A_mask = np.vstack(
            [
                np.hstack([np.eye(nv, dtype=bool), np.zeros((nv, self.ns), bool)]),
                np.hstack([mask_s, np.eye(len(mask_s), self.ns, dtype=bool)]),
            ]
        )
        self.qp = DenseQP(backend, **settings)
        P, A_qp = self._matrices(T0)
        inf = np.full(A_qp.shape[0], np.inf)
        self.qp.setup(P, np.zeros(nv + self.ns), A_qp, -inf, inf, A_mask=A_mask)

    def _matrices(self, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        nv, ns = self.N * self.m, self.ns
        P = 2.0 * (T.T @ (self.Qd[:, None] * T)) + 2.0 * self.weight_u * np.eye(nv)
        S = T[self.s_rows] - self.coef[:, None] * T[self.v_rows]
        if ns:
            P = np.block([[P, np.zeros((nv, ns))], [np.zeros((ns, nv)), 2.0 * self.slack_weight * np.eye(ns)]])
            S = np.hstack([S, np.eye(len(S), ns)])
            return P, np.vstack([np.hstack([np.eye(nv), np.zeros((nv, ns))]), S])
        return P, np.vstack([np.eye(nv), S])

    def solve(
        self,
        Ad: np.ndarray,
        Bd: np.ndarray,
        Hd: np.ndarray,
        x0: np.ndarray,
        eps: np.ndarray,
        guess: np.ndarray,
        bounds: tuple[np.ndarray, np.ndarray, float, float],
    ) -> QPResult:
        N, nv = self.N, self.N * self.m
        O_N, T_N = lifted(Ad, Bd, self.C, N)
        free = O_N @ x0
        if np.any(eps):
            free = free + lifted(Ad, Hd, self.C, N)[1] @ eps
        P, A_qp = self._matrices(T_N)
        lo, hi, u_min, u_max = bounds
        f_s = free[self.s_rows] - self.coef * free[self.v_rows]
        q = np.concatenate([2.0 * T_N.T @ (self.Qd * free), np.zeros(self.ns)])
        self.qp.update(
            q=q,
            l=np.concatenate([np.full(nv, u_min), lo - f_s]),
            u=np.concatenate([np.full(nv, u_max), hi - f_s]),
            P=P,
            A=A_qp,
        )
        self.qp.warm_start(x=np.concatenate([guess.reshape(-1), np.zeros(self.ns)]))
        return self.qp.solve()

    def slack(self, x: np.ndarray) -> np.ndarray:
        return x[len(x) - self.ns :] if self.ns else np.zeros(0)
