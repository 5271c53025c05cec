"""Dense QPs on the sparse backends of :mod:`koopsumo.predictor.qp.backends` with a fixed pattern.

The baselines' condensed QPs (``lti_mpc``, ``deep_lcc``) have dense blocks whose values
change from step to step but whose sparsity pattern does not. OSQP's ``update(Px=,
Ax=)`` needs the values in the CSC order of the matrices given at ``setup``, including
entries that happen to be 0 at setup time. :class:`DenseQP` fixes the pattern once (a
boolean mask, default: every entry; P upper triangle) and maps dense matrices to it.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.qp.backends import QPResult, make_qp


class _Pattern:
    """CSC pattern of a boolean mask and the dense-to-values gather."""

    def __init__(self, mask: np.ndarray) -> None:
        m = sp.csc_matrix(np.asarray(mask, bool).astype(float))
        m.sort_indices()
        self.shape = m.shape
        self.indices, self.indptr = m.indices.copy(), m.indptr.copy()
        self.rows = m.indices
        self.cols = np.repeat(np.arange(m.shape[1]), np.diff(m.indptr))

    def values(self, M: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(np.asarray(M, float)[self.rows, self.cols])

    def csc(self, M: np.ndarray) -> sp.csc_matrix:
        """CSC with the full pattern; explicit zeros are kept."""
        return sp.csc_matrix((self.values(M), self.indices, self.indptr), shape=self.shape)


class DenseQP:
    """``min 0.5 x'Px + q'x  s.t.  l <= A x <= u`` with dense P, A on a fixed pattern.

    Args:
        backend: ``osqp`` or ``daqp``. settings: backend settings (OSQP names).
    """

    def __init__(self, backend: str = "osqp", **settings: Any) -> None:
        self.qp = make_qp(backend, **settings)
        self._pp: _Pattern | None = None
        self._pa: _Pattern | None = None

    def setup(
        self,
        P: np.ndarray,
        q: np.ndarray,
        A: np.ndarray,
        l: np.ndarray,
        u: np.ndarray,
        A_mask: np.ndarray | None = None,
    ) -> None:
        """P (n, n) symmetric dense, A (m, n) dense; ``A_mask`` (m, n) bool fixes the
        entries of A that may ever be nonzero (default: all)."""
        n = P.shape[0]
        self._pp = _Pattern(np.triu(np.ones((n, n), bool)))
        self._pa = _Pattern(np.ones(A.shape, bool) if A_mask is None else A_mask)
        self._vec = [np.asarray(v, float) for v in (q, l, u)]
        self._P_last, self._A_last = self._pp.csc(P), self._pa.csc(A)
        self.qp.setup(self._P_last, q, self._A_last, l, u)

    def update(
        self,
        q: np.ndarray | None = None,
        l: np.ndarray | None = None,
        u: np.ndarray | None = None,
        P: np.ndarray | None = None,
        A: np.ndarray | None = None,
    ) -> None:
        """New vectors and/or new values of P, A (same pattern)."""
        for i, v in enumerate((q, l, u)):
            if v is not None:
                self._vec[i] = np.asarray(v, float)
        assert self._pp is not None and self._pa is not None, "DenseQP.update before setup"
        if (P is not None or A is not None) and self.qp.name != "osqp":
            # dense backends take matrices only at setup
            if P is not None:
                self._P_last = self._pp.csc(P)
            if A is not None:
                self._A_last = self._pa.csc(A)
            self.qp.setup(self._P_last, self._vec[0], self._A_last, *self._vec[1:])
            return
        self.qp.update(
            q=q, l=l, u=u, Px=None if P is None else self._pp.values(P), Ax=None if A is None else self._pa.values(A)
        )

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        self.qp.warm_start(x=x, y=y)

    def solve(self) -> QPResult:
        return self.qp.solve()
