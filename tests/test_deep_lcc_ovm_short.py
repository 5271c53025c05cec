"""DeeP-LCC's known answer in CI: the reference's OVM brake scenario, shortened (the
full 7-8 min version is opt-in: tests/test_baselines_deep_lcc.py, KOOPSUMO_SLOW_TESTS=1)."""

from __future__ import annotations

import numpy as np

from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings


def test_reference_ovm_brake_scenario_short_run_known_answer() -> None:
    """The reference scenario in a CI-sized version: 800 data samples instead of 2000
    (the Hankel matrix still has more columns than rows of its past/input part: the
    rank check below) and 25 s instead of 40 s, the reference's Tini 20, N 50, weights
    and bounds unchanged.

    Expected saving, argued without running DeeP-LCC: the published ~25 % over 40 s,
    with the head's brake-and-recover over 13 s after the start, so that the fuel saved
    lies in the first 25 s; cutting the run there removes cruise in which both runs burn
    the same, so the ratio grows by F_hdv(40 s) / F_hdv(25 s), both from the all-HDV OVM
    runs of tests/ovm_reference.py (about 1.35): about 34 %. Tolerance +-7 points
    (the published figure is "about 25 %"; the full run measures 24.7 % here); no
    control gives 0 %, a controller that transmits the brake gives less."""
    from ovm_reference import brake_simulation, collect_data, fuel_consumption

    hdv_full = brake_simulation(None, np.random.default_rng(2))
    hdv = brake_simulation(None, np.random.default_rng(2), total_time=25.0)
    expected = 0.25 * fuel_consumption(hdv_full.S) / fuel_consumption(hdv.S)
    assert 0.30 < expected < 0.38, expected  # the hand argument's input, sanity only
    ud, ed, yd = collect_data(800, np.random.default_rng(1))
    core = DeepLccCore(ud, ed, yd, DeepLccSettings())
    assert core.rank["inputs"] == core.rank["inputs_rows"] <= core.rank["columns"]
    fails = []

    def ctrl(u_ini, e_ini, y_ini, v_star, s_star):
        u, _, res = core.solve(u_ini, e_ini, y_ini, np.full(2, 5 - s_star), np.full(2, 40 - s_star))
        fails.append(not res.ok)
        return None if res.x is None else u[0]

    lcc = brake_simulation(ctrl, np.random.default_rng(2), total_time=25.0)
    saving = 1 - fuel_consumption(lcc.S) / fuel_consumption(hdv.S)
    assert abs(saving - expected) < 0.07, (saving, expected)
    assert sum(fails) == 0
    sp = lcc.S[:, :-1, 0] - lcc.S[:, 1:, 0]
    assert sp[:, [2, 5]].min() >= 5 - 0.5
