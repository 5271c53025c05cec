"""QPs recorded in the closed loop and the side-by-side backends (OSQP, DAQP, SciPy SLSQP)."""

from __future__ import annotations

import time


class _RecordingQP:
    """Delegates to a QP backend; keeps copies of (P, A, q, l, u, warm start, result)
    of the solves whose step index is in ``want``."""

    def __init__(self, inner, log: list, want: set, clock: list) -> None:
        self.inner, self.log, self.want, self.clock = inner, log, want, clock
        self.name = inner.name
        self._cur: dict = {}

    def __getattr__(self, k):
        return getattr(self.inner, k)

    def setup(self, P, q, A, l, u) -> None:
        self.P, self.A = P, A
        self.inner.setup(P, q, A, l, u)

    def update(self, q=None, l=None, u=None, **kw) -> None:
        self._cur = {"q": q.copy(), "l": l.copy(), "u": u.copy()}
        self.inner.update(q=q, l=l, u=u, **kw)

    def warm_start(self, x=None, y=None) -> None:
        self._cur["x0"] = None if x is None else x.copy()
        self.inner.warm_start(x=x, y=y)

    def solve(self):
        res = self.inner.solve()
        if self.clock[0] in self.want and res.x is not None:
            self.log.append({**self._cur, "P": self.P, "A": self.A, "x": res.x.copy(), "ms": res.solve_ms})
        return res


def slsqp_solve(P, q, A, l, u, x0):
    """The paper's way: SciPy SLSQP on min 0.5 x'Px + q'x s.t. l <= Ax <= u."""
    import numpy as np
    from scipy.optimize import minimize

    Pd = P.toarray() if hasattr(P, "toarray") else np.asarray(P)
    Pd = np.triu(Pd) + np.triu(Pd, 1).T
    Ad = A.toarray() if hasattr(A, "toarray") else np.asarray(A)
    lo, hi = np.isfinite(l), np.isfinite(u)
    cons = [
        {"type": "ineq", "fun": lambda x: Ad[lo] @ x - l[lo], "jac": lambda x: Ad[lo]},
        {"type": "ineq", "fun": lambda x: u[hi] - Ad[hi] @ x, "jac": lambda x: -Ad[hi]},
    ]
    t = time.perf_counter()
    r = minimize(
        lambda x: 0.5 * x @ Pd @ x + q @ x,
        x0,
        jac=lambda x: Pd @ x + q,
        method="SLSQP",
        constraints=cons,
        options={"maxiter": 500, "ftol": 1e-9},
    )
    return r.x, (time.perf_counter() - t) * 1e3, bool(r.success)


def _split_blocks(rec: dict, systems: list) -> list[dict]:
    """The per-system QPs of a batched block-diagonal QP (slices xs, ys)."""
    out = []
    for s in systems:
        out.append(
            {
                "P": rec["P"][s.xs][:, s.xs],
                "A": rec["A"][s.ys][:, s.xs],
                "q": rec["q"][s.xs],
                "l": rec["l"][s.ys],
                "u": rec["u"][s.ys],
                "x": rec["x"][s.xs],
                "x0": None if rec.get("x0") is None else rec["x0"][s.xs],
                "nu": s.problem.nu,
            }
        )
    return out


def compare_qps(recs: list[dict], ctrl, max_slsqp_vars: int) -> dict:
    import numpy as np

    from koopsumo.predictor.qp import make_qp

    osqp_ms, daqp_ms, sl_ms, du_daqp, du_sl, sl_fail = [], [], [], [], [], 0
    systems = ctrl._groups[0].systems if ctrl._groups else []
    for rec in recs:
        osqp_ms.append(rec["ms"])
        nu = sum(s.problem.nu for s in systems)
        parts = _split_blocks(rec, systems) if len(systems) > 1 else [{**rec, "nu": nu}]
        # dense DAQP on each system's QP (a dense 4000-variable block-diagonal QP would
        # be a straw man); its time includes the per-call setup it needs
        t_d, err_d = 0.0, 0.0
        for p in parts:
            d = make_qp("daqp")
            d.setup(p["P"], p["q"], p["A"], p["l"], p["u"])
            r = d.solve()
            t_d += r.solve_ms
            if r.x is not None:
                err_d = max(err_d, float(np.abs(r.x[: p["nu"]] - p["x"][: p["nu"]]).max()))
        daqp_ms.append(t_d)
        du_daqp.append(err_d)
        if max(len(p["q"]) for p in parts) > max_slsqp_vars:
            continue
        tot, err = 0.0, 0.0
        for p in parts:
            x0 = p["x0"] if p["x0"] is not None else np.zeros(len(p["q"]))
            x, ms, ok = slsqp_solve(p["P"], p["q"], p["A"], p["l"], p["u"], x0)
            tot += ms
            sl_fail += int(not ok)
            err = max(err, float(np.abs(x[: p["nu"]] - p["x"][: p["nu"]]).max()))
        sl_ms.append(tot)
        du_sl.append(err)
    med = lambda a: float(np.median(a)) if a else float("nan")  # noqa: E731
    return {
        "qp_n": len(recs),
        "osqp_ms": med(osqp_ms),
        "daqp_ms": med(daqp_ms),
        "slsqp_ms": med(sl_ms),
        "slsqp_n": len(sl_ms),
        "slsqp_failed": sl_fail,
        "slsqp_over_osqp": med(sl_ms) / med(osqp_ms[: len(sl_ms)]),
        "daqp_over_osqp": med(daqp_ms) / med(osqp_ms),
        "max_dU_daqp": max(du_daqp, default=float("nan")),
        "max_dU_slsqp": max(du_sl, default=float("nan")),
    }
