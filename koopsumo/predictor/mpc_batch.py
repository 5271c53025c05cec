"""Several systems' condensed QPs as one block-diagonal QP, assembled without a loop.

A partitioned platoon has one :class:`~koopsumo.predictor.mpc_problem.MpcProblem` per
system (200 at 1000 vehicles); their per-step vectors q, l, u, the planned speeds of
the safety row and the warm start are the same few gathers and products for every
system. :class:`MpcBatch` fixes, once per composition, the index arrays of all systems
into one layout and the per-system matrices into block-diagonal sparse ones, so each
step costs a handful of numpy calls whatever the number of systems.

Layout (the block-diagonal QP, systems in order): ``x = [U_0; s_0; U_1; s_1; ...]``
and ``y = [state rows_0; jerk rows_0; state rows_1; ...]``, i.e. each system's own
:class:`MpcProblem` layout at offsets ``xs[j]``, ``ys[j]``. CAVs of the batch: the
systems' CAVs in order (``cav_sel`` maps them into the caller's CAV vector).

Every result equals the per-system computation (:meth:`MpcProblem.vectors`,
:meth:`~MpcProblem.planned_speeds`, :meth:`~MpcProblem.raise_gap_rows`,
:meth:`~MpcProblem.shift_index`) up to float rounding of the matrix-vector products
(``tests/test_mpc_batch.py``), for any horizon, weights and mix of compositions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.mpc_problem import MpcProblem, relax_upper


def _cat(parts: list[np.ndarray], dtype: type = float) -> np.ndarray:
    return np.concatenate(parts).astype(dtype, copy=False) if parts else np.zeros(0, dtype)


def _block_diag_rows(blocks: list[np.ndarray], row_index: list[np.ndarray], n_rows: int) -> sp.csr_matrix:
    """Sparse matrix with dense ``blocks[j]`` at rows ``row_index[j]`` and the next
    free columns (a block diagonal with permuted rows); exact zeros dropped."""
    rows, cols, vals = [], [], []
    c0 = 0
    for blk, ri in zip(blocks, row_index, strict=True):
        r, c = np.nonzero(blk)
        rows.append(ri[r])
        cols.append(c0 + c)
        vals.append(blk[r, c])
        c0 += blk.shape[1]
    M = sp.csr_matrix((_cat(vals), (_cat(rows, int), _cat(cols, int))), shape=(n_rows, c0))
    M.sort_indices()
    return M


def _csc_block_diag(blocks: list[sp.csc_matrix]) -> sp.csc_matrix:
    """Block diagonal of canonical CSC matrices by concatenating their arrays (the same
    arrays as ``sp.block_diag(blocks, format="csc")``, without its COO round trip)."""
    if not blocks:
        return sp.csc_matrix((0, 0))
    rows = np.cumsum([0] + [b.shape[0] for b in blocks])
    nnz = np.cumsum([0] + [b.nnz for b in blocks])
    data = np.concatenate([b.data for b in blocks])
    indices = np.concatenate([b.indices + r for b, r in zip(blocks, rows, strict=False)])
    indptr = np.concatenate([b.indptr[:-1] + z for b, z in zip(blocks, nnz, strict=False)] + [nnz[-1:]])
    shape = (int(rows[-1]), sum(b.shape[1] for b in blocks))
    return sp.csc_matrix((data, indices, indptr), shape=shape)


class MpcBatch:
    """Per-step vectors of a list of systems' QPs in one block-diagonal layout.

    Args:
        problems: each system's QP (its predictor's N is shared by all).
        rows: per system, its rows in the caller's flat free response (``N ny_j``).
        cav_sel: per system, its CAVs' indices in the caller's CAV vectors (v_ref).
    Attributes:
        xs, ys: per system, its slices of x and y. nx, m: sizes. P, A: the block-diagonal
        QP matrices (CSC). G: CAVs of the batch. nu: jerks of the batch.
    """

    def __init__(
        self, problems: Sequence[MpcProblem], rows: Sequence[np.ndarray], cav_sel: Sequence[np.ndarray]
    ) -> None:
        self.problems = list(problems)
        Ns = {p.pred.N for p in self.problems}
        if len(Ns) > 1:
            raise ValueError(f"MpcBatch: systems with different horizons {sorted(Ns)}")
        self.N = Ns.pop() if Ns else 1
        self.xs: list[slice] = []
        self.ys: list[slice] = []
        x0 = y0 = 0
        for p in self.problems:
            self.xs.append(slice(x0, x0 + p.nx))
            self.ys.append(slice(y0, y0 + p.m))
            x0, y0 = x0 + p.nx, y0 + p.m
        self.nx, self.m = x0, y0
        self.G = sum(p.pred.G for p in self.problems)
        self.nu = sum(p.nu for p in self.problems)
        rows = [np.asarray(r, int) for r in rows]
        cav_sel = [np.asarray(c, int) for c in cav_sel]
        self._index_vectors(rows, cav_sel)
        self._index_plans(rows)
        self.P = _csc_block_diag([p.P for p in self.problems])
        self.A = _csc_block_diag([p.A for p in self.problems])
        self._shift: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    # ---- fixed index arrays --------------------------------------------------------
    def _index_vectors(self, rows: list[np.ndarray], cav_sel: list[np.ndarray]) -> None:
        """Gathers of :meth:`vectors`: cost errors, references, constraint rows."""
        e1, ref_pos, ref_cav, ref_k = ([] for _ in range(4))
        c1, c2, coef, x_u, y_s, y_u = ([] for _ in range(6))
        blocks, brows = [], []
        e0 = u0 = 0
        for p, r, cs, xs, ys in zip(self.problems, rows, cav_sel, self.xs, self.ys, strict=True):
            e1.append(r[p.cost_rows])
            ref_pos.append(e0 + p._ref_rows)
            ref_cav.append(cs[p._ref_cav])
            ref_k.append(p._ref_k)
            c1.append(r[p.con_rows])
            c2.append(r[p._con_vrows] if p._has_coef else r[p.con_rows])
            coef.append(p._con_coef if p._has_coef else np.zeros(p.ns))
            x_u.append(xs.start + np.arange(p.nu))
            y_s.append(ys.start + np.arange(p.ns))
            y_u.append(ys.start + p.ns + np.arange(p.nu))
            blocks.append(p._M)
            brows.append(u0 + np.arange(p.nu))
            e0 += len(p.cost_rows)
            u0 += p.nu
        self._e1 = _cat(e1, int)
        self._ref_pos, self._ref_cav, self._ref_k = _cat(ref_pos, int), _cat(ref_cav, int), _cat(ref_k, int)
        self._c1, self._c2, self._coef = _cat(c1, int), _cat(c2, int), _cat(coef)
        self._has_coef = bool(np.any(self._coef != 0))
        self._x_u, self._y_s, self._y_u = _cat(x_u, int), _cat(y_s, int), _cat(y_u, int)
        self._M = _block_diag_rows(blocks, brows, u0)
        self._u_lo = _cat([p._u_lo for p in self.problems])
        self._u_hi = _cat([p._u_hi for p in self.problems])

    def _index_plans(self, rows: list[np.ndarray]) -> None:
        """Gathers of :meth:`planned_speeds` and :meth:`raise_gap_rows`, rows (k, CAV)."""
        N, G = self.N, self.G
        vc_free, vl_free, gv, gl, gr, gi, hr, hf = [], [], [], [], [], [], [], []
        first, sys_of_first = [], []
        g0 = s0 = 0
        for j, (p, r) in enumerate(zip(self.problems, rows, strict=True)):
            pred = p.pred
            # flat ES rows of each CAV's speed and of its leader's, (k, CAV) (``pred.row``)
            base = np.arange(N)[:, None] * pred.ny + 1
            rc = base + 3 * pred.cav_idx[None, :]
            rl = base + 3 * np.maximum(pred.cav_idx - 1, 0)[None, :]
            out_rows = (np.arange(N)[:, None] * G + g0 + np.arange(pred.G)[None, :]).reshape(-1)
            vc_free.append((out_rows, r[rc].reshape(-1)))
            vl_free.append((out_rows, r[rl].reshape(-1)))
            gv.append(pred.gamma[rc.reshape(-1)] if pred.G else np.zeros((0, p.nu)))
            gl.append(pred.gamma[rl.reshape(-1)] if pred.G else np.zeros((0, p.nu)))
            gr.append(out_rows)
            gi.append(s0 + p.cav_gap_rows.reshape(-1))
            hr.append(s0 + p.hi_rows)
            hf.append(s0 + p.hi_first)
            first += [g0 + g for g in range(pred.G) if pred.cav_idx[g] == 0]
            sys_of_first += [j for g in range(pred.G) if pred.cav_idx[g] == 0]
            g0 += pred.G
            s0 += p.ns
        order = np.argsort(_cat([o for o, _ in vc_free], int), kind="stable")
        self._vc_rows = _cat([f for _, f in vc_free], int)[order]
        self._vl_rows = _cat([f for _, f in vl_free], int)[order]
        self._Gv = _block_diag_rows(gv, gr, N * G)
        self._Gl = _block_diag_rows(gl, gr, N * G)
        self._gap_rows = _cat(gi, int)[order]  # state row of each CAV's lower gap bound, (k, CAV)
        self._hi_rows, self._hi_first = _cat(hr, int), _cat(hf, int)
        self._first = np.array(first, int)
        self._sys_of_first = np.array(sys_of_first, int)

    # ---- per step ------------------------------------------------------------------
    def concat(self, per_system: Sequence[np.ndarray]) -> np.ndarray:
        """Per-system state-row vectors (e.g. ``lo``, ``hi``) as one vector of the batch."""
        return _cat([np.asarray(v, float) for v in per_system])

    def vectors(
        self,
        free: np.ndarray,
        v_ref: np.ndarray,
        lo: np.ndarray,
        hi: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, l, u of the block-diagonal QP (:meth:`MpcProblem.vectors` of every system).

        Args:
            free: the caller's flat free response. v_ref: (G_all,) or (N, G_all) CAV
                references [m/s] indexed by ``cav_sel``. lo, hi: the batch's state-row
                bounds (:meth:`concat`).
        """
        err = free[self._e1]
        ref = np.asarray(v_ref, float)
        err[self._ref_pos] -= ref[self._ref_cav] if ref.ndim == 1 else ref[self._ref_k, self._ref_cav]
        f_con = free[self._c1]
        if self._has_coef:
            f_con = f_con - self._coef * free[self._c2]
        q = np.zeros(self.nx)
        q[self._x_u] = self._M @ err
        l_ = np.empty(self.m)
        u_ = np.empty(self.m)
        l_[self._y_s], u_[self._y_s] = lo - f_con, relax_upper(hi - f_con, self._hi_rows, self._hi_first)
        l_[self._y_u], u_[self._y_u] = self._u_lo, self._u_hi
        return q, l_, u_

    def planned_speeds(self, free: np.ndarray, U: np.ndarray, v_held: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Speeds of each CAV and of its leader (N, G) over steps 1..N for the jerks U
        (nu,) of the batch (systems in order); ``v_held`` (n_systems, N) each system's
        held leader at those steps [m/s]."""
        N, G = self.N, self.G
        U = np.asarray(U, float)
        v_cav = (free[self._vc_rows] + self._Gv @ U).reshape(N, G)
        v_lead = (free[self._vl_rows] + self._Gl @ U).reshape(N, G)
        if len(self._first):
            v_lead[:, self._first] = np.asarray(v_held, float)[self._sys_of_first].T
        return v_cav, v_lead

    def raise_gap_rows(self, lo: np.ndarray, need: np.ndarray, v_cav: np.ndarray) -> np.ndarray:
        """``lo`` (the batch's state rows) with each CAV's lower gap row raised to the gap
        ``need`` (N, G) [m] at the planned speeds ``v_cav`` (N, G)."""
        rows = self._gap_rows
        out = np.array(lo, float, copy=True)
        need_, v_ = np.asarray(need, float).reshape(-1), np.asarray(v_cav, float).reshape(-1)
        out[rows] = np.maximum(out[rows], need_ - self._coef[rows] * v_)
        return out

    def shift_index(self, age: int) -> tuple[np.ndarray, np.ndarray]:
        """Gathers (ix, iy) that move the batch's x and y ``age`` steps ahead (each
        system's :meth:`MpcProblem.shift_index`, at its offsets); cached per age."""
        k = int(min(max(age, 0), self.N))
        if k not in self._shift:
            ix = [xs.start + p.shift_index(k)[0] for p, xs in zip(self.problems, self.xs, strict=True)]
            iy = [ys.start + p.shift_index(k)[1] for p, ys in zip(self.problems, self.ys, strict=True)]
            self._shift[k] = (_cat(ix, int), _cat(iy, int))
        return self._shift[k]

    def jerk_index(self) -> np.ndarray:
        """x indices of the batch's jerks U (nu,), systems in order."""
        return self._x_u
