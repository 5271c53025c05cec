"""DeeP-LCC core: Hankel layout, the fundamental lemma on a known linear platoon, the
QP, and the reference's own OVM brake scenario (known answer: ~25 % fuel saved)."""

from __future__ import annotations

import os

import numpy as np
import pytest

from koopsumo.config import CAR, TRUCK
from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings, hankel
from koopsumo.idm import linearization as idm_linearization
from koopsumo.predictor.lcc import euler, lcc_continuous, output_matrix

IS_CAV = [True, False, False, True, False]


def test_hankel_is_time_major() -> None:
    w = np.arange(10.0).reshape(5, 2)  # w(j) = [2j, 2j+1]
    H = hankel(w, 3)
    assert H.shape == (6, 3)
    assert H[:, 0].tolist() == [0, 1, 2, 3, 4, 5]
    assert H[:, 2].tolist() == [4, 5, 6, 7, 8, 9]


def _linear_platoon(dt: float = 0.12):
    al = []
    for _c, p in zip(IS_CAV, [CAR, CAR, TRUCK, CAR, CAR], strict=False):
        al.append(idm_linearization(p.model_dump(), 25.0)[1:])
    Ad, Bd, Hd = euler(*lcc_continuous(IS_CAV, np.array(al)), dt)
    return Ad, Bd, Hd, output_matrix(IS_CAV)


def _simulate(Ad, Bd, Hd, C, x0, u, e):
    x, ys = x0.copy(), []
    for k in range(len(u)):
        ys.append(C @ x)
        x = Ad @ x + Bd @ u[k] + Hd[:, 0] * e[k]
    return np.array(ys)


def test_fundamental_lemma_predicts_a_known_linear_platoon() -> None:
    rng = np.random.default_rng(3)
    Ad, Bd, Hd, C = _linear_platoon()
    T = 400
    ud, ed = rng.uniform(-1, 1, (T, 2)), rng.uniform(-1, 1, T)
    yd = _simulate(Ad, Bd, Hd, C, rng.normal(size=Ad.shape[0]), ud, ed)
    s = DeepLccSettings(t_ini=8, horizon=15)
    core = DeepLccCore(ud, ed, yd, s)
    assert core.rank["inputs"] == core.rank["inputs_rows"]  # persistently exciting
    # a linear system of order 10: rank = inputs rows + state dimension
    assert core.rank["full"] == core.rank["inputs_rows"] + Ad.shape[0]
    L = s.t_ini + s.horizon
    u, e = rng.uniform(-1, 1, (L, 2)), rng.uniform(-1, 1, L)
    y = _simulate(Ad, Bd, Hd, C, rng.normal(size=Ad.shape[0]) * 3, u, e)
    Ti = s.t_ini
    pred = core.predict(u[:Ti], e[:Ti], y[:Ti], u[Ti:], e[Ti:])
    assert np.allclose(pred, y[Ti:], atol=1e-7 * max(1.0, np.abs(y).max()))


def test_qp_plan_is_a_trajectory_of_the_platoon_and_respects_bounds() -> None:
    rng = np.random.default_rng(4)
    Ad, Bd, Hd, C = _linear_platoon()
    T = 400
    ud, ed = rng.uniform(-1, 1, (T, 2)), rng.uniform(-1, 1, T)
    yd = _simulate(Ad, Bd, Hd, C, np.zeros(Ad.shape[0]), ud, ed)
    s = DeepLccSettings(t_ini=8, horizon=15)  # reference weights, lambdas, OSQP settings
    core = DeepLccCore(ud, ed, yd, s)
    Ti, _N = s.t_ini, s.horizon
    x0 = np.zeros(Ad.shape[0])
    x0[0] = -8.0  # CAV 1 is 8 m closer than s*: it has to drop back
    u_past, e_past = rng.uniform(-0.3, 0.3, (Ti, 2)), np.zeros(Ti)
    y_past = _simulate(Ad, Bd, Hd, C, x0, u_past, e_past)
    u_plan, y_plan, res = core.solve(u_past, e_past, y_past, np.full(2, -6.0), np.full(2, 20.0))
    assert res.ok, res.status
    g = core.g
    assert np.allclose(core.Up @ g, u_past.reshape(-1), atol=1e-3)  # hard equalities
    assert np.allclose(core.Ef @ g, 0, atol=1e-3)
    # any g combines Hankel columns into an exact trajectory of the linear platoon:
    # re-simulate from the state its past implies and compare with the prediction
    from koopsumo.predictor.lcc import lifted

    W = np.hstack([Bd, Hd])
    w_past = np.hstack([(core.Up @ g).reshape(Ti, 2), (core.Ep @ g)[:, None]])
    O, Tw = lifted(Ad, W, C, Ti)
    x = np.linalg.lstsq(O, core.Yp @ g - Tw @ w_past.reshape(-1), rcond=None)[0]
    for k in range(Ti):
        x = Ad @ x + W @ w_past[k]
    y_sim = _simulate(Ad, Bd, Hd, C, x, u_plan, core.Ef @ g)
    assert np.allclose(y_plan, y_sim, atol=1e-6 * max(1.0, np.abs(y_sim).max()))
    assert u_plan.min() >= -5 - 1e-3 and u_plan.max() <= 2 + 1e-3
    assert y_plan[:, -2].min() >= -6 - 1e-2  # the spacing bound of CAV 1 holds
    assert u_plan[0, 0] < 0  # and it brakes first


@pytest.mark.slow
@pytest.mark.skipif(
    os.environ.get("KOOPSUMO_SLOW_TESTS") != "1", reason="7-8 min on 2 cores; run with KOOPSUMO_SLOW_TESTS=1"
)
def test_reference_ovm_brake_scenario_saves_about_25_percent_fuel() -> None:
    """The reference's own scenario and defaults (Ts 0.05, Tini 20, N 50, T 2000,
    lambda_g 100, lambda_y 1e4). Published: ~25 % less fuel than all-HDV traffic.
    Measured here: 24.7 % (seeded). Tolerance: 20..30 %. About 4-8 min on 2 busy cores
    (780 QPs in 1931 variables), hence slow and opt-in (KOOPSUMO_SLOW_TESTS=1)."""
    from ovm_reference import brake_simulation, collect_data, fuel_consumption

    ud, ed, yd = collect_data(2000, np.random.default_rng(1))
    core = DeepLccCore(ud, ed, yd, DeepLccSettings())
    assert core.rank["inputs"] == core.rank["inputs_rows"]
    fails = []

    def ctrl(u_ini, e_ini, y_ini, v_star, s_star):
        u, _, res = core.solve(u_ini, e_ini, y_ini, np.full(2, 5 - s_star), np.full(2, 40 - s_star))
        fails.append(not res.ok)
        return None if res.x is None else u[0]

    hdv = brake_simulation(None, np.random.default_rng(2))
    lcc = brake_simulation(ctrl, np.random.default_rng(2))
    saving = 1 - fuel_consumption(lcc.S) / fuel_consumption(hdv.S)
    assert 0.20 <= saving <= 0.30, saving
    assert sum(fails) == 0
    sp = lcc.S[:, :-1, 0] - lcc.S[:, 1:, 0]
    assert sp[:, [2, 5]].min() >= 5 - 0.5  # CAV spacing bound s_min = 5 m (soft by the model error)
