"""DeeP-LCC's reduced QP (koopsumo/control/deep_lcc/reduced.py, ``qp_form: reduced``)
solves the QP in g (``form="g"``, the default) to the same tolerance: a known linear
platoon's data (exactly dependent rows) with a little measurement noise (a fuzzy rank, as
SUMO's data have), soft speed-dependent spacing rows, a sequence of past windows in which
CAV 1 starts too close (active spacing rows).

The QP is badly conditioned (lambda_y Yp'Yp next to lambda_g I): at OSQP's eps 1e-4 the
plan u itself is not determined to better than metres per second squared here (the QP in
g at eps 1e-4 and at 1e-9 differ by 2-6 m/s^2 in this case), so the comparison is on
what the tolerance does guarantee: the objective, evaluated in g, and the rows'
feasibility. The commands on SUMO's 50-vehicle data: docs/PERFORMANCE.md."""

from __future__ import annotations

import numpy as np
from test_baselines_deep_lcc import _linear_platoon, _simulate

from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings

#: soft speed-dependent spacing rows for both CAVs (vehicles 0 and 3)
SPACING_KW = {"spacing": np.array([[0.6, 2.5], [0.6, 2.5]]), "v_index": np.array([0, 3]), "soft": True}


def platoon_data(noise: float = 1e-6) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """400 seeded samples (u, e, y) of the known linear platoon, y with measurement noise."""
    rng = np.random.default_rng(11)
    Ad, Bd, Hd, C = _linear_platoon()
    T = 400
    ud, ed = rng.uniform(-1, 1, (T, 2)), rng.uniform(-1, 1, T)
    yd = _simulate(Ad, Bd, Hd, C, np.zeros(Ad.shape[0]), ud, ed)
    return ud, ed, yd + rng.normal(0, noise, (T, C.shape[0])) if noise else yd


def windows(core: DeepLccCore, n: int):
    """``n`` seeded past windows in which CAV 1 starts too close (the lower spacing rows
    bind): (k, u_past, e_past, y_past, lo, hi, e_f, is_lo) with the spacing rows' bounds."""
    rng = np.random.default_rng(2)
    Ad, Bd, Hd, C = _linear_platoon()
    for k in range(n):
        x0 = rng.normal(0, 1.0, Ad.shape[0])
        x0[0] = -9.0 + k
        u_past, e_past = rng.uniform(-0.3, 0.3, (8, 2)), rng.uniform(-0.2, 0.2, 8)
        y_past = _simulate(Ad, Bd, Hd, C, x0, u_past, e_past)
        lo, hi = np.full(core.n_rows, -np.inf), np.full(core.n_rows, np.inf)
        is_lo = core.row_kind == "lo"
        lo[is_lo], hi[~is_lo] = -4.0, 30.0
        e_f = rng.uniform(-0.2, 0.2, 15)
        yield k, u_past, e_past, y_past, lo, hi, e_f, is_lo


def _cores() -> tuple[DeepLccCore, DeepLccCore]:
    ud, ed, yd = platoon_data()
    s = DeepLccSettings(t_ini=8, horizon=15)
    return DeepLccCore(ud, ed, yd, s, form="reduced", **SPACING_KW), DeepLccCore(ud, ed, yd, s, **SPACING_KW)


def objective(core: DeepLccCore, g: np.ndarray, y_past: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> float:
    """The objective in g with the slack each soft row needs."""
    q = -core.s.lambda_y * (core.Yp.T @ y_past.reshape(-1))
    sg = core.A[-core.n_rows :, : core.ng] @ g
    slack = np.maximum(lo - sg, 0) + np.maximum(sg - hi, 0)
    return float(0.5 * g @ core.P[: core.ng, : core.ng] @ g + q @ g + 0.5 * 1e4 * slack @ slack)


def _violation(core: DeepLccCore, g: np.ndarray, eq: np.ndarray) -> float:
    """The largest violation of the equality rows (targets ``eq``) and the input rows
    (-5..2 m/s^2)."""
    box = np.abs(np.clip(core.Uf @ g, -5.0, 2.0) - core.Uf @ g)
    eq_rows = np.abs(core.A[: core.n_eq, : core.ng] @ g - eq)
    return float(max(box.max(), eq_rows.max()))


def test_reduced_qp_gives_the_plans_in_g() -> None:
    fast, full = _cores()
    assert fast.reduced is not None and full.reduced is None
    assert len(fast.reduced.B) < fast.A.shape[0]  # dependent rows were found and kept as rows
    active = 0
    for _, u_past, e_past, y_past, lo, hi, e_f, is_lo in windows(fast, 6):
        _, _, r1 = fast.solve(u_past, e_past, y_past, lo, hi, e_f)
        _, _, r2 = full.solve(u_past, e_past, y_past, lo, hi, e_f)
        assert r1.ok and r2.ok, (r1.status, r2.status)
        eq = np.concatenate([u_past.reshape(-1), e_past, e_f])
        f1, v1 = objective(fast, fast.g, y_past, lo, hi), _violation(fast, fast.g, eq)
        f2, v2 = objective(full, full.g, y_past, lo, hi), _violation(full, full.g, eq)
        assert f1 <= f2 + 1e-4 * abs(f2), (f1, f2)  # measured: |f1 - f2| <= 1e-4 |f2|, mostly f1 < f2
        assert v1 < 1e-2 and v2 < 1e-2, (v1, v2)  # equality and input rows
        row = fast.A[:, : fast.ng] @ fast.g
        active += int(np.any(row[-fast.n_rows :][is_lo] < -4.0 + 1e-2))
    assert active >= 3  # the comparison covered binding spacing rows
