"""DeeP-LCC's QP in g solved exactly in its dual, with factors computed once (same problem).

The QP of :mod:`koopsumo.control.deep_lcc.core`, variables ``x = (g, slack)``::

    min 0.5 g'Pg + q'g + 0.5 rho ||slack||^2
    s.t. l <= Mc g + E slack <= u     (equality rows first: l = u there)

has P constant and positive definite (lambda_g I), Mc constant, and only ``q = -lambda_y
Yp' y_ini``, l and u change from step to step. With the Lagrange multipliers lambda of
the rows (``H x + q + M'lambda = 0``, H = blkdiag(P, rho I), M = [Mc E])::

    x = x_unc - H^-1 M' lambda,   row values  z = c - D lambda,
    c = M x_unc = K y_ini,        D = M H^-1 M' = Mc P^-1 Mc' + E E' / rho

D (rows x rows, 739 x 739 at 50 vehicles, 20 % CAVs, against 1172 + 420 variables),
K and ``H^-1 M'`` are computed once. D is positive definite when the equality and input
rows ``[Up; Ep; Ef; Uf]`` are independent (persistently exciting data: the fundamental
lemma's condition) and every spacing row has a slack; the dual is then strictly convex
and the dual active-set method below (Goldfarb-Idnani's steps, as DAQP takes them)
finds its exact minimiser in finitely many steps, each a Cholesky solve with the
working set's block of D. No rank decision is taken: the problem is the QP in g itself,
solved to rounding error instead of OSQP's 1e-4 (the test compares the two). The
working set of the previous step, shifted by one step of the horizon (``blocks``), starts
the next one.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import scipy.linalg as sl

from koopsumo.predictor.qp import QPResult

#: a row counts as violated when it leaves its bounds by more than this [row units]
FEAS_TOL = 1e-9
#: working-set changes per solve before giving up (status "max_iter", not ok)
MAX_CHANGES = 2000


class DualQP:
    """The dual of one data set's QP in g.

    Args:
        P: (ng, ng) the Hessian in g (positive definite). Mc: (r, ng) the rows,
            equality rows first (``n_eq``), the last ``ns`` with one slack each
            (penalty ``0.5 slack_weight s^2``). Yp: (Ti p, ng); q = -lambda_y Yp' y_ini.
    Raises ValueError when D is not positive definite (dependent rows without slacks:
    the caller then solves in g with OSQP).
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
        blocks: tuple[tuple[int, int, int], ...] = (),
    ) -> None:
        r, ng = Mc.shape
        cP = sl.cho_factor(P)
        self.X = sl.cho_solve(cP, Mc.T)  # (ng, r) = P^-1 Mc'
        self.Gy = lambda_y * sl.cho_solve(cP, Yp.T)  # (ng, Ti p): the unconstrained g = Gy y_ini
        D = Mc @ self.X
        D = 0.5 * (D + D.T)
        D[np.arange(r - ns, r), np.arange(r - ns, r)] += 1.0 / slack_weight
        try:
            c = np.linalg.cholesky(D)
        except np.linalg.LinAlgError as exc:
            raise ValueError("the dual Hessian is not positive definite (dependent rows without slack)") from exc
        d = np.diag(c)
        if d.min() < 1e-7 * d.max():
            ratio = d.min() / d.max()
            raise ValueError(f"the dual Hessian is too badly conditioned (Cholesky diagonal ratio {ratio:.1e})")
        self.D = D
        self._L_eq = np.linalg.cholesky(D[:n_eq, :n_eq])
        self._L: np.ndarray = self._L_eq
        self._fkey: list[int] = []
        self.K = Mc @ self.Gy  # (r, Ti p): c = K y_ini
        self.r, self.ng, self.n_eq, self.ns = r, ng, n_eq, ns
        self.rho = slack_weight
        self._active: dict[int, int] = {}  # inequality row -> +1 (at its upper bound) or -1 (lower)
        # the receding horizon: row i of the last step is row shift[i] of this one (-1: none)
        self._shift = np.arange(r)
        for start, length, per in blocks:  # time-major blocks of rows, ``per`` rows per step
            i = np.arange(start, start + length)
            self._shift[i] = np.where(i - start >= per, i - per, -1)

    def solve(self, eq: np.ndarray, y_ini: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[QPResult, Any]:
        """One step; arguments as :meth:`ReducedQP.solve`. Returns the result (x = [g, slack])
        and g."""
        t0 = time.perf_counter()
        c = self.K @ y_ini
        l_all = np.concatenate([eq, lo])
        u_all = np.concatenate([eq, hi])
        lam, changes, ok = self._active_set(c, l_all, u_all)
        g = self.Gy @ y_ini - self.X @ lam
        slack = -lam[self.r - self.ns :] / self.rho
        x = np.concatenate([g, slack])
        res = QPResult(x, ok, "solved" if ok else "max_iter", changes, (time.perf_counter() - t0) * 1e3)
        return res, g

    def _factor(self, rows: list[int]) -> np.ndarray:
        """Lower Cholesky factor of D on the working set ``eq + rows``, from the previous
        one: reused for the same rows, extended by one row for an appended row (O(|W|^2)),
        its trailing block updated for one removed row, else recomputed after the longest
        common prefix (the equality block's factor is constant, computed once)."""
        key, L, ne = self._fkey, self._L, self.n_eq
        if rows == key:
            return L
        q = 0
        while q < min(len(rows), len(key)) and rows[q] == key[q]:
            q += 1
        if len(rows) == len(key) - 1 and rows[q:] == key[q + 1 :]:  # row q removed
            p = ne + q
            tail = L[p + 1 :, p + 1 :]
            col = L[p + 1 :, p]
            L2 = np.delete(np.delete(L, p, axis=0), p, axis=1)
            if len(col):
                L2[p:, p:] = np.linalg.cholesky(tail @ tail.T + np.outer(col, col))
            self._L, self._fkey = L2, list(rows)
            return L2
        A = np.concatenate([np.arange(ne), np.array(rows[:q], dtype=int)])
        B = np.array(rows[q:], dtype=int)
        LA = L[: ne + q, : ne + q]
        LBA = sl.solve_triangular(LA, self.D[np.ix_(A, B)], lower=True, check_finite=False).T
        n = ne + len(rows)
        L2 = np.zeros((n, n))
        L2[: ne + q, : ne + q] = LA
        L2[ne + q :, : ne + q] = LBA
        L2[ne + q :, ne + q :] = np.linalg.cholesky(self.D[np.ix_(B, B)] - LBA @ LBA.T)
        self._L, self._fkey = L2, list(rows)
        return L2

    def _solve_w(self, rows: list[int], rhs: np.ndarray) -> np.ndarray:
        sol: np.ndarray = sl.cho_solve((self._factor(rows), True), rhs, check_finite=False)
        return sol

    def _active_set(self, c: np.ndarray, l: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, int, bool]:
        """The dual minimiser lambda (r,), the working-set changes, and whether it converged."""
        eq = np.arange(self.n_eq)
        sign = {int(self._shift[i]): s for i, s in self._active.items() if self._shift[i] >= 0}

        def bound(rows: list[int]) -> np.ndarray:
            return np.array([u[i] if sign[i] > 0 else l[i] for i in rows])

        def multipliers(rows: list[int]) -> np.ndarray:
            W = np.concatenate([eq, np.array(rows, dtype=int)])
            return self._solve_w(rows, c[W] - np.concatenate([l[eq], bound(rows)]))

        # a dual-feasible start: the previous working set less the rows of wrong sign
        rows = list(sign)  # insertion order: the order of the cached factor
        changes = 0
        while True:
            lam_w = multipliers(rows)
            s = np.array([sign[i] for i in rows]) * lam_w[self.n_eq :] if rows else np.zeros(0)
            if not len(s) or s.min() >= 0:
                break
            drop = rows[int(np.argmin(s))]
            rows.remove(drop)
            del sign[drop]
            changes += 1
        lam = np.zeros(self.r)
        ok = False
        while changes < MAX_CHANGES:
            W = np.concatenate([eq, np.array(rows, dtype=int)])
            lam[:] = 0.0
            lam[W] = lam_w
            z = c - self.D @ lam  # D symmetric: no copy of its working-set columns
            viol = np.maximum(z - u, l - z)
            viol[W] = -np.inf
            k = int(np.argmax(viol))
            if viol[k] <= FEAS_TOL * (1.0 + abs(z[k])):
                ok = True
                break
            sign[k] = 1 if z[k] > u[k] else -1
            rows.append(k)
            changes += 1
            cur = np.concatenate([lam_w, [0.0]])  # the multipliers before the step (lambda_k = 0)
            while True:  # step towards the minimiser on the working set; drop what blocks it
                new = multipliers(rows)
                sg = np.array([sign[i] for i in rows], dtype=float)
                a, b = sg * cur[self.n_eq :], sg * new[self.n_eq :]
                block = np.flatnonzero(b < 0)
                if not len(block):
                    lam_w = new
                    break
                t_all = a[block] / (a[block] - b[block])
                j = int(np.argmin(t_all))
                t = float(np.clip(t_all[j], 0.0, 1.0))
                cur = cur + t * (new - cur)
                out = int(block[j])
                drop = rows.pop(out)
                del sign[drop]
                cur = np.delete(cur, self.n_eq + out)
                changes += 1
        self._active = sign if ok else {}
        return lam, changes, ok
