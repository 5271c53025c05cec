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
2. ``ES = M [Y; v_0; dv]`` with M a sparse matrix fixed per composition (the leader
   couplings). The speed-to-speed map of one vehicle is strictly lower triangular in
   time, so a product of N+1 of them vanishes: vehicle i depends on at most the N+1
   vehicles ahead of it and M is block banded (nnz grows linearly with the chain).
   ``dv`` (n_held, N) is an optional deviation of each held leader's speed from its
   held value at steps 0..N-1 (a predicted leader); its columns of M are the sparse
   leader response (:meth:`CondensedPredictor.leader_correction`).

M is built in one pass over the chain with small dense blocks (each vehicle's leader
map over the at most N+1 vehicles ahead plus its held leader's columns), so building
it costs O(n N^3) flops and O(n) numpy calls, whatever the number of cuts.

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


def _selectors(N: int) -> list[np.ndarray]:
    """Per channel c, the (N+1, 3 (N+1)) rows picking channel c at steps 0..N of one
    vehicle's own response (its (k, channel) block of Y)."""
    out = []
    for c in range(3):
        E = np.zeros((N + 1, 3 * (N + 1)))
        E[np.arange(N + 1), 3 * np.arange(N + 1) + c] = 1.0
        out.append(E)
    return out


def _chain_entries(
    toeplitz: list[list[np.ndarray]], held: dict[int, int], N: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """COO entries (rows, cols, values) of ``[M | L]`` for a chain, vehicle by vehicle.

    ``V`` is the map from the inputs to the current vehicle's leader speed sequence
    (N+1 steps), kept dense over a window: the own-response blocks of the at most N+1
    vehicles ahead (a product of N+1 strictly lower triangular Toeplitz matrices is
    exactly zero, so older blocks vanish) and the held leader's columns [v_0, dv].
    Columns: Y (vehicle, k, channel), then v_0 per held position, then dv held-major.
    """
    n = len(toeplitz)
    wY = 3 * (N + 1)
    nY, n_held = n * wY, len(held)
    E = _selectors(N)
    rows, cols, vals = [], [], []
    V = np.zeros((N + 1, 0))
    src: list[int] = []  # vehicles whose Y blocks are V's first columns, nearest first
    hcols = np.zeros(0, dtype=int)
    for i, T in enumerate(toeplitz):
        if i in held:  # its leader speed is held: v_0 + dv(k), dv only for k < N
            j = held[i]
            V = np.zeros((N + 1, 1 + N))
            V[:, 0] = 1.0
            V[np.arange(N), 1 + np.arange(N)] = 1.0
            src, hcols = [], np.concatenate([[nY + j], nY + n_held + j * N + np.arange(N)])
        ycols = (np.array(src, dtype=int)[:, None] * wY + np.arange(wY)[None, :]).reshape(-1)
        cols_i = np.concatenate([i * wY + np.arange(wY), ycols, hcols])
        # outputs at k = 1..N per channel: own selector + leader convolution
        dense = np.stack([np.hstack([E[c][1:], T[c][1:] @ V]) for c in range(3)], axis=1)  # (N, 3, ncols)
        k, c, col = np.nonzero(dense)
        rows.append(k * 3 * n + 3 * i + c)
        cols.append(cols_i[col])
        vals.append(dense[k, c, col])
        V = np.hstack([E[1], T[1] @ V])  # the next vehicle's leader speed: this one's
        src = [i] + src
        if len(src) > N + 1:  # the oldest block is exactly zero from here on
            V = np.hstack([V[:, : (N + 1) * wY], V[:, (N + 2) * wY :]])
            src = src[: N + 1]
    return np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)


class FreeResponseMap:
    """Per-composition map of :meth:`CondensedPredictor.free_response` (see module doc).

    Args:
        pred: the predictor whose composition, blocks, horizon and held cuts it uses.
    Attributes:
        M: (N ny, nY + n_held) sparse, the free response from [Y; v_0].
        L: (N ny, n_held N) sparse, the response to held-leader deviations dv
            (columns held-major: ``j N + k``).
    """

    def __init__(self, pred: Any) -> None:
        N, n, d = pred.N, pred.n, pred.d
        self.N, self.n, self.nh, self.G = N, n, pred.nh, pred.G
        Acav, _, Ecav = cav_matrices(pred.dt)
        # own responses: O (N+1, 3, .) and impulse responses H (N, 3); per HDV when the
        # predictor has per-vehicle blocks (a model per driver), else one for all
        blocks_of = [pred.hdv_blocks(j) for j in range(pred.nh if pred.per_vehicle else 1)]
        O_hdv = [_powers(A, pred.C, N + 1).reshape(3 * (N + 1), d) for A, _ in blocks_of]  # rows (k, channel)
        self.O_hdv = np.stack(O_hdv) if pred.per_vehicle else O_hdv[0]
        self.O_cav = _powers(Acav, np.eye(3), N + 1).reshape(3 * (N + 1), 3)
        H_hdv = [(_powers(A, pred.C, N) @ B)[:, :, 0] for A, B in blocks_of]  # (N, 3) each
        H_cav = (_powers(Acav, np.eye(3), N) @ Ecav)[:, :, 0]
        T_hdv = [[_toeplitz(H[:, c], N) for c in range(3)] for H in H_hdv]
        T_cav = [_toeplitz(H_cav[:, c], N) for c in range(3)]
        toeplitz = [T_cav if pred.is_cav[i] else T_hdv[pred._slot[i] if pred.per_vehicle else 0] for i in range(n)]
        self.M, self.L = self._assemble(pred, toeplitz)
        self._is_cav = pred.is_cav
        self._Y = np.zeros((n, N + 1, 3))
        self._nY = n * (N + 1) * 3
        self._z = np.zeros(self._nY + len(pred.held))

    def _assemble(self, pred: Any, toeplitz: list[list[np.ndarray]]) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """M and L from the chain's entries (:func:`_chain_entries`)."""
        N, n = self.N, self.n
        nY, n_held = n * (N + 1) * 3, len(pred.held)
        held = {int(h): j for j, h in enumerate(pred.held)}
        r, c, v = _chain_entries(toeplitz, held, N)
        full = sp.csr_matrix((v, (r, c)), shape=(N * 3 * n, nY + n_held + n_held * N))
        full.sort_indices()
        return full[:, : nY + n_held].tocsr(), full[:, nY + n_held :].tocsr()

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

    def leader(self, dv: np.ndarray) -> np.ndarray:
        """ES change (N ny,) for held-leader deviations ``dv`` (n_held, N) [m/s]."""
        es: np.ndarray = self.L @ np.asarray(dv, float).reshape(-1)
        return es
