"""Block-diagonal soft-constrained QPs solved block by block, all blocks at once.

The QP of a partitioned adapkooppc step is block diagonal: one block per system, each
of the condensed form of :class:`~koopsumo.predictor.mpc_problem.MpcProblem`::

    x_j = [U_j; s_j],  P_j = [[Puu_j, 0], [0, diag(p_j)]],  A_j = [[Gc_j, I], [I, 0]]
    minimise 0.5 x'Px + q'x  subject to  l <= A x <= u

Each slack appears in its own state row only, so its optimum is explicit: the part of
``Gc_j U_j`` outside ``[l, u]``. What is left of each block is a problem in its jerks alone
(``nu_j`` = N G_j, 10 per CAV at the default horizon), strongly convex, piecewise
quadratic and once differentiable, over the box ``u_min <= U_j <= u_max``::

    F_j(U) = 0.5 U'Puu U + q_U'U + 0.5 sum_i p_i dist(Gc_i U, [l_i, u_i])^2

:class:`BlockQP` minimises every ``F_j`` by projected Newton steps (Bertsekas 1982: the
variables at, or within the current error of, a bound their gradient pushes against
take a diagonally scaled gradient step, the others a Newton step with the Hessian of
the rows outside their bounds; an Armijo search along the projection arc), vectorised
over the blocks: blocks of equal size are stacked and every iteration is a handful of
numpy calls whatever their number, so the cost grows with the hardest block's
iterations, not with OSQP's iterations times the sum of all blocks. Blocks of equal
composition share their matrices (one copy, gathered). The stopping test is the
projected gradient at ``tol`` (1e-9 relative): the exact optimum,
where OSQP stops at its ``eps`` (adapkooppc: 1e-4). Blocks start from the warm start
(the shifted previous plan). Should any block not converge in ``max_iter`` Newton
iterations, the whole QP goes to OSQP with the given settings, warm-started
(``fallbacks`` counts them). ``last_y`` holds OSQP's dual layout (``P x + q + A'y = 0``).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
import scipy.sparse as sp

from koopsumo.predictor.qp.backends import OsqpQP, QPResult

__all__ = ["NU_MAX", "BlockQP", "block_structure"]

#: blocks with more jerks than this are not eliminated (dense Newton on nu^2 entries)
NU_MAX = 64
_ARMIJO = 1e-4


def block_structure(P: sp.spmatrix, A: sp.spmatrix, nu: int) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(Puu full (nu, nu), Gc (ns, nu), slack weights p (ns,)) of one block, or None when
    ``P``, ``A`` are not of the form above (then the block cannot be eliminated)."""
    Pd, Ad = P.toarray(), A.toarray()  # one block: a few hundred rows (dense checks are fastest)
    n = Pd.shape[0]
    ns = n - nu
    if ns < 0 or Ad.shape != (ns + nu, n) or Pd.shape != (n, n):
        return None
    Puu = np.triu(Pd[:nu, :nu]) + np.triu(Pd[:nu, :nu], 1).T
    p = np.diag(Pd)[nu:].copy()
    Pss = Pd[nu:, nu:]
    if np.any(Pd[:nu, nu:]) or np.any(Pd[nu:, :nu]) or np.any(Pss[~np.eye(ns, dtype=bool)]) or np.any(p <= 0):
        return None
    if np.any(Ad[:ns, nu:] != np.eye(ns)) or np.any(Ad[ns:, :nu] != np.eye(nu)) or np.any(Ad[ns:, nu:]):
        return None
    if np.linalg.eigvalsh(Puu).min() <= 0:
        return None
    return Puu, Ad[:ns, :nu].copy(), p


#: a stack's fixed cost per Newton iteration (numpy calls) in padded rows of work
_STACK_ROWS = 4000


def _stacking(by_size: dict[tuple[int, int], list[int]]) -> list[list[int]]:
    """Blocks (by (nu, ns)) into stacks of one nu: contiguous ranges of ns, chosen to
    minimise the padded rows (blocks x largest ns) plus :data:`_STACK_ROWS` per stack."""
    out: list[list[int]] = []
    for nu in sorted({k[0] for k in by_size}):
        sizes = sorted(ns for (n_u, ns) in by_size if n_u == nu)
        counts = np.cumsum([0] + [len(by_size[(nu, ns)]) for ns in sizes])
        best, cut = [0.0] + [np.inf] * len(sizes), [0] * (len(sizes) + 1)
        for b in range(1, len(sizes) + 1):  # best[b]: sizes[:b] stacked; the last stack sizes[a:b]
            for a in range(b):
                c = best[a] + _STACK_ROWS + (counts[b] - counts[a]) * sizes[b - 1]
                if c < best[b]:
                    best[b], cut[b] = c, a
        b = len(sizes)
        while b:
            a = cut[b]
            out.append([j for ns in sizes[a:b] for j in by_size[(nu, ns)]])
            b = a
    return out


class _Stack:
    """Blocks of one size (nu, padded ns), stacked: matrices and the index maps into x, y."""

    def __init__(self, mats: list[tuple[np.ndarray, np.ndarray, np.ndarray]], xs: list[slice], ys: list[slice]):
        S, nu = len(mats), mats[0][0].shape[0]
        ns = max(g.shape[0] for _, g, _ in mats)
        uniq: dict[int, int] = {}
        for mat in mats:
            uniq.setdefault(id(mat[0]), len(uniq))
        first = {id(m[0]): m for m in reversed(mats)}
        H = np.empty((len(uniq), nu, nu))
        G = np.zeros((len(uniq), ns, nu))
        W = np.zeros((len(uniq), ns))
        for key, j in uniq.items():
            Puu, Gc, p = first[key]
            H[j], G[j, : Gc.shape[0]], W[j, : len(p)] = Puu, Gc, p
        which = np.array([uniq[id(m[0])] for m in mats])
        self.H, self.G, self.W = H[which], G[which], W[which]  # (S, nu, nu), (S, ns, nu), (S, ns)
        self.Gt = np.ascontiguousarray(self.G.transpose(0, 2, 1))
        self.S, self.nu, self.ns = S, nu, ns
        # gathers from the extended vectors (padded rows -> the two sentinel entries)
        self.ix_u = np.array([np.arange(x.start, x.start + nu) for x in xs], int)
        self.iy_u = np.array([np.arange(y.start + (y.stop - y.start - nu), y.stop) for y in ys], int)
        self.iy_s = np.empty((S, ns), int)
        self.ix_s = np.empty((S, ns), int)
        self.real = np.zeros((S, ns), bool)
        for j, (x, y, mat) in enumerate(zip(xs, ys, mats, strict=True)):
            k = mat[1].shape[0]
            self.iy_s[j, :k], self.ix_s[j, :k], self.real[j, :k] = (
                y.start + np.arange(k),
                x.start + nu + np.arange(k),
                True,
            )
        self.iy_s[~self.real] = -2  # -> (-inf, inf): a row no U violates
        self.ix_s[~self.real] = -1  # -> scratch entry of x


class BlockQP:
    """QP backend for block-diagonal soft-constrained QPs (module docstring).

    Args:
        blocks: per block ``(nu_j, xs_j, ys_j, P_j, A_j)``: its jerks, its slices of x and
            of the constraint rows, its own P and A (blocks with the same P object share
            their matrices). fallback: OSQP settings for the fallback solve.
        tol: stopping tolerance on the projected gradient, relative to 1 + max |q_U|.
        max_iter: Newton iterations before the fallback.
    The usual cycle: :meth:`setup` (the whole P, A: for the fallback), :meth:`update`,
    :meth:`warm_start`, :meth:`solve`.
    """

    name = "blocks"

    def __init__(
        self,
        blocks: list[tuple[int, slice, slice, Any, Any]],
        fallback: dict[str, Any] | None = None,
        tol: float = 1e-9,
        max_iter: int = 50,
    ) -> None:
        self.tol, self.max_iter = float(tol), int(max_iter)
        self._fallback_settings = dict(fallback or {})
        self._osqp: OsqpQP | None = None
        self.fallbacks = 0
        self.last_y: np.ndarray | None = None
        self._q: np.ndarray | None = None
        self._l: np.ndarray | None = None
        self._u: np.ndarray | None = None
        self._x0: np.ndarray | None = None
        self._y0: np.ndarray | None = None
        self._P: Any = None
        self._A: Any = None
        self._mats: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        by_size: dict[tuple[int, int], list[int]] = {}
        mats: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        for j, (nu, _, _, P, A) in enumerate(blocks):
            if id(P) not in self._mats:
                st = block_structure(P, A, nu) if nu <= NU_MAX else None
                if st is None:
                    raise ValueError(f"BlockQP: block {j} is not a soft-constrained block with nu <= {NU_MAX}")
                self._mats[id(P)] = st
            mats.append(self._mats[id(P)])
            by_size.setdefault((nu, mats[-1][1].shape[0]), []).append(j)
        self._stacks = [
            _Stack([mats[j] for j in js], [blocks[j][1] for j in js], [blocks[j][2] for j in js])
            for js in _stacking(by_size)
        ]
        self.n = sum(nu + m[1].shape[0] for (nu, *_), m in zip(blocks, mats, strict=True))
        self.m = self.n

    @staticmethod
    def supports(blocks: list[tuple[int, slice, slice, Any, Any]]) -> bool:
        """Whether every block has at most :data:`NU_MAX` jerks (the structure is checked at set-up)."""
        return bool(blocks) and all(b[0] <= NU_MAX for b in blocks)

    # ---- the QP cycle ------------------------------------------------------------------
    def setup(self, P: Any, q: np.ndarray, A: Any, l: np.ndarray, u: np.ndarray) -> None:
        self._P, self._A = P, A
        self._osqp = None
        self.update(q=q, l=l, u=u)

    def update(self, q: np.ndarray | None = None, l: np.ndarray | None = None, u: np.ndarray | None = None) -> None:
        if q is not None:
            self._q = np.asarray(q, float)
        if l is not None:
            self._l = np.asarray(l, float)
        if u is not None:
            self._u = np.asarray(u, float)

    def warm_start(self, x: np.ndarray | None = None, y: np.ndarray | None = None) -> None:
        self._x0 = None if x is None else np.asarray(x, float)
        self._y0 = None if y is None else np.asarray(y, float)

    def solve(self) -> QPResult:
        t0 = time.perf_counter()
        q, l, u = self._q, self._l, self._u
        assert q is not None and l is not None and u is not None, "BlockQP: update() before solve()"
        x = np.zeros(len(q) + 1)
        y = np.zeros(len(l))
        le, ue = np.concatenate([l, [-np.inf, 0.0]]), np.concatenate([u, [np.inf, 0.0]])
        iters, ok = 0, True
        for st in self._stacks:
            U0 = self._x0[st.ix_u] if self._x0 is not None else np.zeros((st.S, st.nu))
            U, r, grad, k, conv = _newton(st, q[st.ix_u], le[st.iy_s], ue[st.iy_s], l[st.iy_u], u[st.iy_u], U0, self)
            iters, ok = max(iters, k), ok and conv
            x[st.ix_u] = U
            x[st.ix_s] = -r  # the slack: minus the part outside the bounds
            y[st.iy_s[st.real]] = (st.W * r)[st.real]
            y[st.iy_u] = -grad
        x = x[:-1]
        ms = (time.perf_counter() - t0) * 1e3
        if not ok:
            return self._fallback(ms, iters)
        self.last_y = y
        self._x0 = None
        return QPResult(x=x, ok=True, status="solved", iterations=iters, solve_ms=ms)

    def _fallback(self, ms: float, iters: int) -> QPResult:
        """OSQP on the whole QP (set up on first use), warm-started as this solve was."""
        self.fallbacks += 1
        if self._osqp is None:
            self._osqp = OsqpQP(**self._fallback_settings)
            self._osqp.setup(self._P, self._q, self._A, self._l, self._u)  # type: ignore[arg-type]
        self._osqp.update(q=self._q, l=self._l, u=self._u)
        self._osqp.warm_start(x=self._x0, y=self._y0)
        res = self._osqp.solve()
        self.last_y = self._osqp.last_y
        self._x0 = None
        return QPResult(
            x=res.x, ok=res.ok, status=res.status, iterations=iters + res.iterations, solve_ms=ms + res.solve_ms
        )


def _objective(st: _Stack, U: np.ndarray, c: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple:
    """F (S,), the rows' parts outside their bounds r (S, ns) and the active rows."""
    g = (st.G @ U[:, :, None])[:, :, 0]
    r = np.maximum(g - hi, 0.0) - np.maximum(lo - g, 0.0)
    HU = (st.H @ U[:, :, None])[:, :, 0]
    F = np.einsum("sn,sn->s", 0.5 * HU + c, U) + 0.5 * np.einsum("sm,sm->s", st.W * r, r)
    return F, r, HU


def _hessian(st: _Stack, act: np.ndarray) -> np.ndarray:
    """``H + G' diag(W act) G`` per block, from the active rows alone (few, mostly)."""
    k = act.sum(axis=1)
    kmax = int(k.max()) if len(k) else 0
    H: np.ndarray = st.H
    if kmax == 0:
        return H
    s_idx, rows = np.nonzero(act)
    pos = np.cumsum(act, axis=1)[s_idx, rows] - 1
    Ga = np.zeros((st.S, kmax, st.nu))
    Ga[s_idx, pos] = st.G[s_idx, rows] * np.sqrt(st.W[s_idx, rows])[:, None]
    return H + Ga.transpose(0, 2, 1) @ Ga


def _newton(
    st: _Stack,
    c: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    u_lo: np.ndarray,
    u_hi: np.ndarray,
    U0: np.ndarray,
    opts: BlockQP,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, bool]:
    """Projected Newton on every block of a stack; (U, r, gradient, iterations, converged)."""
    U = np.clip(U0, u_lo, u_hi)
    tol = opts.tol * (1.0 + np.abs(c).max(axis=1))
    F, r, HU = _objective(st, U, c, lo, hi)
    eye = np.eye(st.nu, dtype=bool)
    for k in range(opts.max_iter + 1):
        grad = HU + c + (st.Gt @ (st.W * r)[:, :, None])[:, :, 0]
        pg = U - np.clip(U - grad, u_lo, u_hi)
        err = np.abs(pg).max(axis=1)
        todo = err > tol
        if not todo.any():
            return U, r, grad, k, True
        if k == opts.max_iter:
            break
        eps = np.minimum(1e-3, err)[:, None]
        fixed = ((U <= u_lo + eps) & (grad > 0)) | ((U >= u_hi - eps) & (grad < 0))
        Hk = _hessian(st, r != 0.0)
        free = ~fixed
        Hr = np.where(free[:, :, None] & free[:, None, :], Hk, 0.0) + (fixed[:, :, None] & eye)
        d = np.linalg.solve(Hr, np.where(free, -grad, 0.0)[:, :, None])[:, :, 0]
        # the held variables: a diagonal Newton step towards their bound (the projection stops it there)
        d = np.where(fixed, -grad / np.diagonal(Hk, axis1=1, axis2=2), d)
        d[~todo] = 0.0
        alpha = np.ones(st.S)
        for _ in range(40):  # Armijo along the projection arc, each block its own step
            Ut = np.clip(U + alpha[:, None] * d, u_lo, u_hi)
            Ft, rt, HUt = _objective(st, Ut, c, lo, hi)
            good = Ft <= F + _ARMIJO * np.einsum("sn,sn->s", grad, Ut - U) + 1e-12 * np.abs(F)
            if good.all():
                break
            alpha = np.where(good, alpha, 0.5 * alpha)
        keep = good[:, None]
        U, HU = np.where(keep, Ut, U), np.where(keep, HUt, HU)
        r, F = np.where(keep, rt, r), np.where(good, Ft, F)
    return U, r, grad, opts.max_iter, False
