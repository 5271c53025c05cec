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


def upper_cost_matrix(Puu: np.ndarray, slack_diag: float, ns: int) -> sp.csc_matrix:
    """P = [[triu(Puu), 0], [0, slack_diag I_ns]] as canonical CSC (the nonzeros only,
    rows sorted in each column), built directly: the same arrays as
    ``sp.triu(sp.block_diag([csc(triu(Puu)), slack_diag I]))`` at a fraction of the cost."""
    nu = Puu.shape[0]
    T = np.triu(Puu)
    j, i = np.nonzero(T.T)  # column-major: column j, its rows i ascending
    data = np.concatenate([T[i, j], np.full(ns, float(slack_diag))])
    indices = np.concatenate([i, nu + np.arange(ns)])
    counts = np.concatenate([np.bincount(j, minlength=nu), np.ones(ns, dtype=int)])
    indptr = np.concatenate([[0], np.cumsum(counts)])
    return sp.csc_matrix((data, indices, indptr), shape=(nu + ns, nu + ns))


def constraint_matrix(Gc: np.ndarray) -> sp.csc_matrix:
    """A = [[Gc, I_ns], [I_nu, 0]] as canonical CSC (Gc's nonzeros only), built directly:
    the same arrays as ``sp.vstack([sp.hstack([csc(Gc), I]), sp.hstack([I, 0])])``."""
    ns, nu = Gc.shape
    j, i = np.nonzero(Gc.T)  # column-major
    nnz_g = len(i)
    data = np.ones(nnz_g + nu + ns)
    indices = np.empty(nnz_g + nu + ns, dtype=int)
    per_col = np.bincount(j, minlength=nu) + 1  # Gc's rows, then the jerk row ns + j
    indptr = (
        np.concatenate([[0], np.cumsum(per_col), np.cumsum(per_col)[-1:] + np.arange(1, ns + 1)])
        if nu
        else (np.arange(ns + 1))
    )
    pos = np.arange(nnz_g) + j  # each earlier column holds one identity entry more
    data[pos], indices[pos] = Gc[i, j], i
    ends = indptr[1 : nu + 1] - 1
    indices[ends] = ns + np.arange(nu)
    indices[indptr[nu] :] = np.arange(ns)  # slack columns: their own state row
    return sp.csc_matrix((data, indices, indptr), shape=(ns + nu, nu + ns))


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


def relax_upper(u_s: np.ndarray, rows: np.ndarray, first: np.ndarray) -> np.ndarray:
    """Upper bounds ``u_s`` of the soft state rows (bound minus free response), with the
    upper gap rows ``rows`` of a vehicle that is already behind its upper spacing bound
    at step 1 (``u_s[first] < 0``: the step-1 gap does not depend on this step's jerk)
    relaxed to its free response (``max(u_s, 0)``). Such a vehicle cannot be back inside
    within the horizon; holding the bound would cost a large quadratic slack that says
    nothing about what to do (the speed tracking already pulls it up) and leaves OSQP a
    badly scaled problem. Inside the bound nothing changes."""
    if not len(rows):
        return u_s
    behind = u_s[first] < 0.0
    if behind.any():
        u_s = u_s.copy()
        r = rows[behind]
        u_s[r] = np.maximum(u_s[r], 0.0)
    return u_s


class MpcProblem:
    """QP matrices of one composition and the per-step vectors.

    Args:
        pred: the condensed predictor of the composition.
        weights, bounds: see :class:`MpcWeights`, :class:`MpcBounds`.
        gap_lines: (n, 4) per vehicle ``[lo0, loT, hi0, hiT]``: soft gap bounds
            ``lo0 <= h - loT v`` and ``h - hiT v <= hi0`` (speed-dependent spacing,
            :class:`koopsumo.control.envelope.SpacingPolicy`); None: the paper's one
            row ``h_min <= h <= h_max`` per vehicle and step.
    Attributes:
        P: (nx, nx) sparse upper-triangular. A: (m, nx) sparse. nu = N G, ns slacks.
        con_rows: flat ES rows of the soft state constraints (one slack each).
        cav_gap_rows: (N, G) constraint rows of the CAVs' lower gap bound per step.
    """

    def __init__(
        self,
        pred: CondensedPredictor,
        weights: MpcWeights,
        bounds: MpcBounds,
        gap_lines: np.ndarray | None = None,
    ) -> None:
        self.pred, self.w, self.b = pred, weights, bounds
        N, n, G = pred.N, pred.n, pred.G
        self.nu = N * G
        self.gap_lines = None if gap_lines is None else np.asarray(gap_lines, float).reshape(n, 4)
        self._cost_rows()
        # constraint groups (vehicle, quantity, v coefficient, kind): h (or h_lo, h_hi), v, a
        if self.gap_lines is None:
            groups = [(i, 0, 0.0, "h") for i in range(n)]
        else:
            groups = [(i, 0, self.gap_lines[i, 1], "lo") for i in range(n)] + [
                (i, 0, self.gap_lines[i, 3], "hi") for i in range(n)
            ]
        groups += [(i, 1, 0.0, "v") for i in range(n)] + [(int(i), 2, 0.0, "a") for i in pred.cav_idx]
        self.groups = groups
        self.n_groups = len(groups)  # constraint rows per step
        con_rows = [pred.row(k, i, q) for k in range(1, N + 1) for (i, q, _, _) in groups]
        self.con_rows = np.array(con_rows, dtype=int)
        self._con_vrows = np.array([pred.row(k, i, 1) for k in range(1, N + 1) for (i, _, _, _) in groups], dtype=int)
        self._con_coef = np.tile([c for (_, _, c, _) in groups], N)
        self._has_coef = bool(np.any(self._con_coef != 0))
        self.ns = len(self.con_rows)
        self._con_kind = np.tile([g[3] for g in groups], N)
        self._con_veh = np.tile([g[0] for g in groups], N)
        hi_j = np.array([j for j, g in enumerate(groups) if g[3] == "hi"], dtype=int)
        #: upper gap rows (every step) and the step-1 row of the same vehicle (:func:`relax_upper`)
        self.hi_rows = (np.arange(N)[:, None] * self.n_groups + hi_j[None, :]).reshape(-1)
        self.hi_first = np.tile(hi_j, N)
        lo_grp = {g[0]: j for j, g in enumerate(groups) if g[3] in ("h", "lo")}
        self.cav_gap_rows = np.array(
            [[k * self.n_groups + lo_grp[int(i)] for i in pred.cav_idx] for k in range(N)], dtype=int
        ).reshape(N, G)
        self._build_matrices()

    def _cost_rows(self) -> None:
        """Cost rows: v of CAVs, dv of HDVs (quantity 1 resp. 2) every step."""
        pred, w = self.pred, self.w
        N, n = pred.N, pred.n
        cost_rows, cost_w = [], []
        for k in range(1, N + 1):
            for i in range(n):
                if pred.is_cav[i]:
                    cost_rows.append(pred.row(k, i, 1))
                    cost_w.append(w.q_cav_v)
                else:
                    cost_rows.append(pred.row(k, i, 2))
                    cost_w.append(w.q_hdv_dv)
        self.cost_rows = np.array(cost_rows, dtype=int)
        cav_of = np.full(n, -1)
        cav_of[pred.cav_idx] = np.arange(pred.G)
        cost_cav = np.tile(pred.is_cav, N)  # which cost rows track a reference
        self._ref_rows = np.flatnonzero(cost_cav)
        self._ref_cav = np.tile(cav_of, N)[self._ref_rows]
        self._ref_k = np.repeat(np.arange(N), n)[self._ref_rows]
        self.cost_w = np.array(cost_w)

    def _build_matrices(self) -> None:
        nu, ns = self.nu, self.ns
        Gq = self.pred.gamma[self.cost_rows]
        WG = self.cost_w[:, None] * Gq
        Puu = 2.0 * (Gq.T @ WG) + 2.0 * self.w.r_u * np.eye(nu)
        #: q_U = M (f_cost - ref_cost)
        self._M = 2.0 * WG.T
        self.P = upper_cost_matrix(Puu, 2.0 * self.w.slack, ns)
        Gc = self.pred.gamma[self.con_rows]
        if self._has_coef:
            Gc = Gc - self._con_coef[:, None] * self.pred.gamma[self._con_vrows]
        Gc[np.abs(Gc) < 1e-12] = 0.0  # exact zeros of the block structure stay structural
        self.A = constraint_matrix(Gc)
        self.nx = nu + ns
        self.m = self.A.shape[0]
        self._u_lo = np.full(nu, self.b.u_min)
        self._u_hi = np.full(nu, self.b.u_max)
        self._zeros_s = np.zeros(ns)
        self._shift_cache: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def state_bounds(self, v_max: np.ndarray, a_max: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Bounds (lo, hi) of the soft state rows, given the speed limit per vehicle (n,)
        [m/s] and, where given, the largest acceleration per vehicle (n,) [m/s^2] (else
        ``bounds.a_max``; only the CAVs' entries are read)."""
        b, kind, veh = self.b, self._con_kind, self._con_veh
        lo, hi = np.empty(self.ns), np.empty(self.ns)
        for k, (l_, h_) in {"h": (b.h_min, b.h_max), "v": (b.v_min, 0.0), "a": (b.a_min, b.a_max)}.items():
            lo[kind == k], hi[kind == k] = l_, h_
        if self.gap_lines is not None:
            m = kind == "lo"
            lo[m], hi[m] = self.gap_lines[veh[m], 0], np.inf
            m = kind == "hi"
            lo[m], hi[m] = -np.inf, self.gap_lines[veh[m], 2]
        is_v = kind == "v"
        hi[is_v] = np.asarray(v_max, float)[veh[is_v]]
        if a_max is not None:
            is_a = kind == "a"
            hi[is_a] = np.asarray(a_max, float)[veh[is_a]]
        return lo, hi

    def planned_speeds(self, free: np.ndarray, U: np.ndarray, v_held: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Speeds of each CAV and of its leader (N, G) over steps 1..N for the jerks U
        (N G,); ``v_held`` (N,) the system's held leader at those steps [m/s]."""
        pred = self.pred
        es = (free + pred.gamma @ U).reshape(pred.N, pred.n, 3)
        v_cav = es[:, pred.cav_idx, 1]
        v_lead = es[:, np.maximum(pred.cav_idx - 1, 0), 1]
        v_lead[:, pred.cav_idx == 0] = np.asarray(v_held, float).reshape(-1, 1)
        return v_cav, v_lead

    def raise_gap_rows(self, lo: np.ndarray, need: np.ndarray, v_cav: np.ndarray) -> np.ndarray:
        """``lo`` with each CAV's lower gap row raised to the gap ``need`` (N, G) [m]
        at the planned speeds ``v_cav`` (the row is ``h - coef v``)."""
        rows = self.cav_gap_rows
        out = lo.copy()
        out[rows] = np.maximum(lo[rows], need - self._con_coef[rows] * v_cav)
        return out

    def coef_of(self, rows: np.ndarray) -> np.ndarray:
        """The speed coefficient of constraint rows (``h - coef v``; 0 for other rows)."""
        coef: np.ndarray = self._con_coef[rows]
        return coef

    def constrained(self, free: np.ndarray) -> np.ndarray:
        """The free response of the constraint rows (ns,) (``h - coef v`` for gap rows)."""
        f: np.ndarray = free[self.con_rows]
        if self._has_coef:
            f = f - self._con_coef * free[self._con_vrows]
        return f

    def vectors(
        self, free: np.ndarray, v_ref: np.ndarray, lo: np.ndarray, hi: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, l, u for this step (:class:`koopsumo.predictor.mpc_batch.MpcBatch` computes the
        same for many systems at once: change both together; tests/test_mpc_batch.py
        compares them).

        Args:
            free: (N ny,) free response ``Phi S(t) + psi v_0``.
            v_ref: (G,) reference speed per CAV held over the horizon, or (N, G) one
                per step [m/s].
            lo, hi: from :meth:`state_bounds` (possibly tightened per step).
        """
        err = free[self.cost_rows]
        ref = np.asarray(v_ref, float)
        err[self._ref_rows] -= ref[self._ref_cav] if ref.ndim == 1 else ref[self._ref_k, self._ref_cav]
        f_con = self.constrained(free)
        return (
            np.concatenate([self._M @ err, self._zeros_s]),
            np.concatenate([lo - f_con, self._u_lo]),
            np.concatenate([relax_upper(hi - f_con, self.hi_rows, self.hi_first), self._u_hi]),
        )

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
        return x[self.nu :]

    def jerks(self, x: np.ndarray) -> np.ndarray:
        """U reshaped (N, G) [m/s^3]."""
        return x[: self.nu].reshape(self.pred.N, self.pred.G)

    def cost(self, x: np.ndarray, free: np.ndarray, v_ref: np.ndarray) -> float:
        """Full cost of Eq. 29 incl. the constant, for tests and diagnostics."""
        es = free + self.pred.gamma @ x[: self.nu]
        err = es[self.cost_rows]
        ref = np.asarray(v_ref, float)
        err[self._ref_rows] -= ref[self._ref_cav] if ref.ndim == 1 else ref[self._ref_k, self._ref_cav]
        s = self.slacks(x)
        return float(
            np.sum(self.cost_w * err**2) + self.w.r_u * np.sum(x[: self.nu] ** 2) + self.w.slack * np.sum(s**2)
        )
