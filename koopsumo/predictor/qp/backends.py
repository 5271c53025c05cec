"""QP backends with one cycle: ``setup`` once per sparsity pattern, then ``update``
the vectors and ``solve`` each step (osqp-python's own cycle).

Problem form (OSQP's):  minimise ``0.5 x' P x + q' x``  subject to ``l <= A x <= u``.

Backends:
    ``osqp`` (default): sparse ADMM, warm-started from the shifted previous solution.
    ``daqp``: dense dual active-set solver (optional extra ``koopsumo[qp]``), for
        side-by-side comparison on the same problems.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp

from koopsumo.errors import ConfigError


@dataclass
class QPResult:
    """Outcome of one solve. ``ok`` is False for anything but a solved problem
    (``x`` is then the best iterate or ``None``)."""

    x: np.ndarray | None
    ok: bool
    status: str
    iterations: int
    solve_ms: float


#: OSQP defaults used by koopsumo's MPCs (documented in the README)
OSQP_DEFAULTS: dict[str, Any] = {
    "verbose": False,
    "eps_abs": 1e-5,
    "eps_rel": 1e-5,
    "polishing": False,
    "warm_starting": True,
    "max_iter": 4000,
    "adaptive_rho": True,
}


class OsqpQP:
    """OSQP 1.x wrapper. ``P`` is given in full or upper triangle; only its upper
    triangle is passed on."""

    name = "osqp"

    def __init__(self, **settings: Any) -> None:
        import osqp

        self._osqp = osqp
        self.settings = {**OSQP_DEFAULTS, **settings}
        self._solver: Any = None  # an osqp.OSQP once set up (osqp ships no type hints)
        self.n = 0
        self.m = 0

    def setup(self, P: Any, q: np.ndarray, A: Any, l: np.ndarray, u: np.ndarray) -> None:
        P = sp.triu(sp.csc_matrix(P), format="csc")
        A = sp.csc_matrix(A)
        self.n, self.m = P.shape[0], A.shape[0]
        self._solver = self._osqp.OSQP()
        try:
            self._solver.setup(P, np.asarray(q, float), A, np.asarray(l, float), np.asarray(u, float), **self.settings)
        except ValueError as exc:
            raise ConfigError(f"solver settings: OSQP rejected them ({exc})") from exc

    def update(
        self,
        q: np.ndarray | None = None,
        l: np.ndarray | None = None,
        u: np.ndarray | None = None,
        Px: np.ndarray | None = None,
        Ax: np.ndarray | None = None,
    ) -> None:
        kw: dict[str, Any] = {}
        if q is not None:
            kw["q"] = np.asarray(q, float)
        if l is not None:
            kw["l"] = np.asarray(l, float)
        if u is not None:
            kw["u"] = np.asarray(u, float)
        if Px is not None:
            kw["Px"] = np.asarray(Px, float)
        if Ax is not None:
            kw["Ax"] = np.asarray(Ax, float)
        self._solver.update(**kw)

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        kw = {}
        if x is not None:
            kw["x"] = np.asarray(x, float)
        if y is not None:
            kw["y"] = np.asarray(y, float)
        if kw:
            self._solver.warm_start(**kw)

    def solve(self) -> QPResult:
        t0 = time.perf_counter()
        res = self._solver.solve(raise_error=False)
        ms = (time.perf_counter() - t0) * 1e3
        status = str(res.info.status)
        ok = res.info.status_val == 1  # OSQP_SOLVED
        x = None if res.x is None else np.array(res.x, dtype=float)
        if x is not None and not np.all(np.isfinite(x)):
            ok, x = False, None
        self.last_y = None if res.y is None else np.array(res.y, dtype=float)
        return QPResult(x=x, ok=ok, status=status, iterations=int(res.info.iter), solve_ms=ms)


class DaqpQP:
    """Dense DAQP backend on the same (P, q, A, l, u) form."""

    name = "daqp"

    def __init__(self, **settings: Any) -> None:
        try:
            import daqp  # noqa: F401
        except ImportError as exc:  # pragma: no cover - depends on the extra
            raise ConfigError("qp backend 'daqp': not installed; allowed: osqp, or pip install daqp") from exc
        self.settings = settings
        self._P: np.ndarray | None = None
        self._A: np.ndarray | None = None

    def setup(self, P: Any, q: np.ndarray, A: Any, l: np.ndarray, u: np.ndarray) -> None:
        P = P.toarray() if sp.issparse(P) else np.asarray(P, float)
        # symmetric full matrix from an upper triangle or a full one
        self._P = P_full = np.triu(P) + np.triu(P, 1).T
        self._A = A_dense = A.toarray() if sp.issparse(A) else np.asarray(A, float)
        self._q, self._l, self._u = (np.asarray(v, float).copy() for v in (q, l, u))
        self.n, self.m = P_full.shape[0], A_dense.shape[0]

    def update(
        self,
        q: np.ndarray | None = None,
        l: np.ndarray | None = None,
        u: np.ndarray | None = None,
        Px: np.ndarray | None = None,
        Ax: np.ndarray | None = None,
    ) -> None:
        if q is not None:
            self._q = np.asarray(q, float).copy()
        if l is not None:
            self._l = np.asarray(l, float).copy()
        if u is not None:
            self._u = np.asarray(u, float).copy()
        if Px is not None or Ax is not None:
            raise NotImplementedError("daqp backend: matrix updates need a new setup()")

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        pass  # DAQP starts from its own active set

    def solve(self) -> QPResult:
        from ctypes import c_int

        import daqp

        t0 = time.perf_counter()
        bl = np.clip(self._l, -1e30, 1e30)
        bu = np.clip(self._u, -1e30, 1e30)
        sense = np.zeros(self.m, dtype=c_int)
        eq = np.abs(bu - bl) < 1e-12
        sense[eq] = 5  # daqp: equality constraint
        x, _fval, exitflag, info = daqp.solve(self._P, self._q, self._A, bu, bl, sense)
        ms = (time.perf_counter() - t0) * 1e3
        ok = exitflag >= 1 and np.all(np.isfinite(x))
        return QPResult(
            x=np.asarray(x, float) if ok else None,
            ok=bool(ok),
            status=f"daqp exitflag {exitflag}",
            iterations=int(info.get("iterations", 0)),
            solve_ms=ms,
        )


BACKENDS: dict[str, type[OsqpQP] | type[DaqpQP]] = {"osqp": OsqpQP, "daqp": DaqpQP}


def make_qp(backend: str = "osqp", **settings: Any) -> OsqpQP | DaqpQP:
    """Return a QP backend by name (``osqp`` or ``daqp``)."""
    if backend not in BACKENDS:
        raise ConfigError(f"qp backend: unknown {backend!r}; allowed: {', '.join(BACKENDS)}")
    return BACKENDS[backend](**settings)
