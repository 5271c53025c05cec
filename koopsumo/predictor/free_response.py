"""The free response ``Phi S(t) + psi v_0`` from the block structure, in two products.

Every vehicle of a chain influences the vehicles behind it only through its own speed,
and the leader speed enters each vehicle linearly. Write vehicle i's output over the
horizon as its *own* response (zero leader input) plus the convolution of its leader's
speed sequence with its impulse response:

    e_i(k) = o_i(k) + sum_{j<k} H_i(k-1-j) v_{i-1}(j),      k = 1..N
    o_i(k) = C A^k s_i  (HDV),   Acav^k x_i  (CAV),         k = 0..N
    H_i(m) = C A^m B    (HDV),   Acav^m E    (CAV)

(v_{i-1} is the held speed v_0 at every step for a held position). So, per step:

1. ``Y = S_hdv O_hdv'`` and ``X_cav O_cav'``: all vehicles' own responses in two
   GEMMs, O stacking C A^k (k = 0..N) - (nh, d) x (d, 3(N+1)) instead of N products
   with the (d, d) matrix A over the chain;
2. ``ES = M [Y; v_0]`` with M a sparse matrix fixed per composition (the leader
   couplings). The speed-to-speed map of one vehicle is strictly lower triangular in
   time, so a product of N+1 of them vanishes: vehicle i depends on at most the N+1
   vehicles ahead of it and M is block banded (nnz grows linearly with the chain).

Exact in exact arithmetic; against the step-by-step rollout
(:meth:`CondensedPredictor.free_response_rollout`) the difference is float rounding
(``tests/test_performance_equivalence.py``, rtol 1e-9).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.kinematics import cav_matrices


def _powers(A: np.ndarray, left: np.ndarray, n: int) -> np.ndarray:
    """[left A^k for k = 0..n-1] stacked, shape (n, *left.shape[:-1], A.shape[1])."""
    out = np.empty((n,) + left.shape)
    cur = left.copy()
    for k in range(n):
        out[k] = cur
        cur = cur @ A
    return out


def _toeplitz(h: np.ndarray, N: int) -> np.ndarray:
    """T[k, j] = h[k-1-j] for j < k; rows k = 0..N, columns j = 0..N."""
    T = np.zeros((N + 1, N + 1))
    for k in range(1, N + 1):
        T[k, :k] = h[k - 1 :: -1][:k]
    return T


def _selector(i: int, c: int, ks: np.ndarray, N: int, nz: int) -> sp.csr_matrix:
    """Rows picking channel ``c`` of vehicle ``i`` at steps ``ks`` from the flat (vehicle, k, channel) vector."""
    cols = (i * (N + 1) + ks) * 3 + c
    return sp.csr_matrix((np.ones(len(ks)), (np.arange(len(ks)), cols)), shape=(len(ks), nz))


class FreeResponseMap:
    """Per-composition map of :meth:`CondensedPredictor.free_response` (see module doc).

    Args:
        pred: the predictor whose composition, blocks, horizon and held cuts it uses.
    """

    def __init__(self, pred: Any) -> None:
        N, n, d = pred.N, pred.n, pred.d
        self.N, self.n, self.nh, self.G = N, n, pred.nh, pred.G
        Acav, _, Ecav = cav_matrices(pred.dt)
        # own responses: O (N+1, 3, .) and impulse responses H (N, 3); per HDV when the
        # predictor has per-vehicle blocks (online adaptation), else one for all
        blocks_of = [pred.hdv_blocks(j) for j in range(pred.nh if pred.per_vehicle else 1)]
        O_hdv = [_powers(A, pred.C, N + 1).reshape(3 * (N + 1), d) for A, _ in blocks_of]  # rows (k, channel)
        self.O_hdv = np.stack(O_hdv) if pred.per_vehicle else O_hdv[0]
        self.O_cav = _powers(Acav, np.eye(3), N + 1).reshape(3 * (N + 1), 3)
        H_hdv = [(_powers(A, pred.C, N) @ B)[:, :, 0] for A, B in blocks_of]  # (N, 3) each
        H_cav = (_powers(Acav, np.eye(3), N) @ Ecav)[:, :, 0]
        nY = n * (N + 1) * 3
        n_held = len(pred.held)
        nz = nY + n_held
        held = {int(h): j for j, h in enumerate(pred.held)}
        T_hdv = [[_toeplitz(H[:, c], N) for c in range(3)] for H in H_hdv]
        T_cav = [_toeplitz(H_cav[:, c], N) for c in range(3)]

        def sel(i: int, c: int, ks: np.ndarray) -> sp.csr_matrix:
            return _selector(i, c, ks, N, nz)

        ks_all, ks_out = np.arange(N + 1), np.arange(1, N + 1)
        blocks: list[sp.csr_matrix] = []  # per vehicle: (N, 3) outputs as 3 channel maps
        v_prev: sp.csr_matrix | None = None  # speed sequence map of vehicle i-1 (N+1, nz)
        for i in range(n):
            T = T_cav if pred.is_cav[i] else T_hdv[pred._slot[i] if pred.per_vehicle else 0]
            if i in held:
                vl = sp.csr_matrix(
                    (np.ones(N + 1), (np.arange(N + 1), np.full(N + 1, nY + held[i]))), shape=(N + 1, nz)
                )
            else:
                vl = v_prev
            chans = []
            for c in range(3):
                m = sel(i, c, ks_out) + sp.csr_matrix(T[c][1:]) @ vl
                chans.append(m)
            v_prev = (sel(i, 1, ks_all) + sp.csr_matrix(T[1]) @ vl).tocsr()
            v_prev.eliminate_zeros()
            # rows of vehicle i: (k, channel) -> interleave channels
            blk = sp.vstack(chans, format="csr")  # rows c*N + (k-1)
            order = (np.arange(N)[:, None] + N * np.arange(3)[None, :]).reshape(-1)
            blocks.append(blk[order])
        # ES flat order is (k, vehicle, channel): gather per-vehicle blocks accordingly
        stacked = sp.vstack(blocks, format="csr")  # rows (vehicle, k, channel)
        perm = (
            np.arange(n)[None, :, None] * (3 * N) + np.arange(N)[:, None, None] * 3 + np.arange(3)[None, None, :]
        ).reshape(-1)
        M = stacked[perm].tocsr()
        M.eliminate_zeros()
        self.M = M
        self._is_cav = pred.is_cav
        self._Y = np.zeros((n, N + 1, 3))
        self._z = np.zeros(nz)
        self._nY = nY

    @property
    def nnz(self) -> int:
        return int(self.M.nnz)

    def __call__(self, cav_x: np.ndarray, hdv_s: np.ndarray, v0: np.ndarray) -> np.ndarray:
        """Free response (N ny,) from cav_x (G, 3), hdv_s (nh, d), v0 (n_held,)."""
        N = self.N
        Y = self._Y
        if self.nh and self.O_hdv.ndim == 3:
            Y[~self._is_cav] = np.einsum("jd,jkd->jk", hdv_s, self.O_hdv).reshape(self.nh, N + 1, 3)
        elif self.nh:
            Y[~self._is_cav] = (hdv_s @ self.O_hdv.T).reshape(self.nh, N + 1, 3)
        if self.G:
            Y[self._is_cav] = (cav_x @ self.O_cav.T).reshape(self.G, N + 1, 3)
        z = self._z
        z[: self._nY] = Y.reshape(-1)
        z[self._nY :] = v0
        es: np.ndarray = self.M @ z
        return es
