"""DeeP-LCC's QP in g solved in its dual (koopsumo/control/deep_lcc/dual.py, ``qp_form:
dual``) is the QP in g solved exactly: a known linear platoon's data with a little
measurement noise (a fuzzy rank, as SUMO's data have), soft speed-dependent spacing rows,
past windows in which CAV 1 starts too close (active spacing rows). Checked against the
optimality conditions themselves and against OSQP on the QP in g at a tight tolerance (1e-8)."""

from __future__ import annotations

import numpy as np
from test_deep_lcc_reduced import SPACING_KW, objective, platoon_data, windows

from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings


def _cores() -> tuple[DeepLccCore, DeepLccCore]:
    ud, ed, yd = platoon_data()
    tight = {"verbose": False, "eps_abs": 1e-8, "eps_rel": 1e-8, "max_iter": 200000}
    dual = DeepLccCore(ud, ed, yd, DeepLccSettings(t_ini=8, horizon=15), form="dual", **SPACING_KW)
    ref = DeepLccCore(ud, ed, yd, DeepLccSettings(t_ini=8, horizon=15, osqp=tight), **SPACING_KW)
    return dual, ref


def test_dual_form_solves_the_qp_in_g_exactly() -> None:
    dual, ref = _cores()
    assert dual.form == "dual" and ref.form == "g"
    active = changes = 0
    for k, u_past, e_past, y_past, lo, hi, e_f, is_lo in windows(dual, 8):
        u1, _, r1 = dual.solve(u_past, e_past, y_past, lo, hi, e_f)
        assert r1.ok, r1.status
        changes += r1.iterations
        # optimality of the dual's answer: rows within bounds, multipliers of the right sign
        eq = np.concatenate([u_past.reshape(-1), e_past, e_f])
        l_all = np.concatenate([eq, np.full(len(dual.Uf), -5.0), lo])
        u_all = np.concatenate([eq, np.full(len(dual.Uf), 2.0), hi])
        z = dual.A @ r1.x
        assert np.all(z >= l_all - 1e-7) and np.all(z <= u_all + 1e-7)
        lam = -(dual.P @ r1.x + np.concatenate([-dual.s.lambda_y * dual.Yp.T @ y_past.reshape(-1), np.zeros(dual.ns)]))
        mult = np.linalg.lstsq(dual.A.T, lam, rcond=None)[0]  # H x + q + A' mult = 0
        assert np.allclose(dual.A.T @ mult, lam, atol=1e-6 * max(1.0, np.abs(lam).max()))
        ineq = np.arange(dual.n_eq, len(z))
        inside = (z[ineq] > l_all[ineq] + 1e-6) & (z[ineq] < u_all[ineq] - 1e-6)
        scale = 1e-6 * max(1.0, np.abs(mult).max())
        assert np.abs(mult[ineq][inside]).max(initial=0.0) < scale
        assert mult[ineq][z[ineq] >= u_all[ineq] - 1e-6].min(initial=0.0) > -scale  # at an upper bound: >= 0
        assert mult[ineq][z[ineq] <= l_all[ineq] + 1e-6].max(initial=0.0) < scale  # at a lower bound: <= 0
        active += int(np.any(z[-dual.n_rows :][is_lo] < -4.0 + 1e-6))
        if k % 3:
            continue
        # the same minimiser as OSQP's at 1e-8 (on every third window: OSQP is slow here)
        u2, _, r2 = ref.solve(u_past, e_past, y_past, lo, hi, e_f)
        assert r2.ok, r2.status
        f1 = objective(dual, dual.g, y_past, lo, hi)
        f2 = objective(ref, ref.g, y_past, lo, hi)
        assert f1 <= f2 + 1e-7 * abs(f2), (f1, f2)
        assert np.abs(u1 - u2).max() < 1e-3 * max(1.0, np.abs(u2).max()), np.abs(u1 - u2).max()
    assert active >= 3  # the comparison covered binding spacing rows
    assert changes > 0  # the working set did change


def test_dual_form_falls_back_to_g_without_slacks() -> None:
    ud, ed, yd = platoon_data(noise=0.0)  # exactly dependent rows, no noise
    core = DeepLccCore(ud, ed, yd, DeepLccSettings(t_ini=8, horizon=15), form="dual", **{**SPACING_KW, "soft": False})
    assert core.form == "g"  # hard, dependent spacing rows: D singular, OSQP on the QP in g
