"""The envelope (koopsumo/control/envelope.py) against numbers worked out by hand: the
spacing lines and bounds, the safety row, the braking law, the leader prediction, the
stall counter's boundaries, and the settings that build a policy or the filter's
parameters. Every expected value is derived in the comment beside it."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from koopsumo.control.envelope import (
    SpacingPolicy,
    StallMonitor,
    braking_speed,
    braking_speeds,
    filter_params,
    predict_leader,
    safe_gap,
)
from koopsumo.idm import IdmParams


def _idm(s0: float, T: float) -> IdmParams:
    return IdmParams(a=1.0, b=2.0, s0=s0, T=T, v0=30.0)


def test_lines_of_the_default_policy_by_hand() -> None:
    """lo0 = max(2.5, 0.5 s0), loT = 0.5 T, hi0 = max(3.5, 4 s0), hiT = 4 T:
    s0 = 2, T = 1.5: (max(2.5, 1) = 2.5, 0.75, max(3.5, 8) = 8, 6);
    s0 = 10, T = 1: (5, 0.5, 40, 4);
    s0 = 0.5, T = 1: (2.5, 0.5, max(3.5, 2) = 3.5, 4): both floors."""
    lines = SpacingPolicy().lines([_idm(2.0, 1.5), {"s0": 10.0, "T": 1.0}, _idm(0.5, 1.0)])
    assert lines.shape == (3, 4)
    assert lines.tolist() == [[2.5, 0.75, 8.0, 6.0], [5.0, 0.5, 40.0, 4.0], [2.5, 0.5, 3.5, 4.0]]


def test_lines_of_a_policy_with_every_factor_different() -> None:
    """lo_s0 0.3, lo_T 0.7, hi_s0 5, hi_T 3, floor 1; s0 = 10, T = 2:
    lo0 = max(1, 3) = 3, loT = 1.4, hi0 = max(2, 50) = 50, hiT = 6; s0 = 1, T = 2:
    lo0 = max(1, 0.3) = 1, hi0 = max(1 + 1, 5) = 5; s0 = 0.2: hi0 = max(2, 1) = 2."""
    pol = SpacingPolicy(lo_s0=0.3, lo_T=0.7, hi_s0=5.0, hi_T=3.0, floor=1.0)
    lines = pol.lines([{"s0": 10.0, "T": 2.0}, _idm(1.0, 2.0), _idm(0.2, 2.0)])
    assert lines == pytest.approx(np.array([[3.0, 1.4, 50.0, 6.0], [1.0, 1.4, 5.0, 6.0], [1.0, 1.4, 2.0, 6.0]]))
    assert not pol.fixed


def test_paper_preset_lines_are_its_own_fixed_bounds() -> None:
    """preset paper: (h_min, 0, h_max, 0) whatever the driver, here 15 and 90 m."""
    pol = SpacingPolicy(preset="paper", h_min=15.0, h_max=90.0)
    assert pol.fixed and SpacingPolicy(preset="speed").fixed is False
    assert pol.lines([_idm(2.0, 1.5), {"s0": 9.0, "T": 3.0}]).tolist() == [[15.0, 0.0, 90.0, 0.0]] * 2


def test_bounds_at_speeds_by_hand_and_never_below_standstill() -> None:
    """Lines (2.5 + 0.75 v, 8 + 6 v) and (5 + 0.5 v, 40 + 4 v): at 10 and 20 m/s
    (10, 68) and (15, 120); a negative speed counts as 0: (2.5, 8), (5, 40)."""
    pol = SpacingPolicy()
    lines = np.array([[2.5, 0.75, 8.0, 6.0], [5.0, 0.5, 40.0, 4.0]])
    lo, hi = pol.bounds_at(lines, np.array([10.0, 20.0]))
    assert lo.tolist() == [10.0, 15.0] and hi.tolist() == [68.0, 120.0]
    lo, hi = pol.bounds_at(lines, [-3.0, -0.5])
    assert lo.tolist() == [2.5, 5.0] and hi.tolist() == [8.0, 40.0]


def test_safe_gap_by_hand() -> None:
    """margin + tau v + (v^2 - v_l^2) / (2 b): v 20, v_l 12, b 4, tau 0.12, margin 2:
    2 + 2.4 + (400 - 144) / 8 = 36.4; v 8, v_l 4, b 2, tau 1: 2 + 8 + 48 / 4 = 22;
    negative speeds count as 0: v -5 -> 2 + 0 - 100 / 8 = -10.5; v_l -4 -> 2 + 10 + 100 / 8 = 24.5."""
    got = safe_gap(np.array([20.0, 8.0]), np.array([12.0, 4.0]), np.array([4.0, 2.0]), np.array([0.12, 1.0]), 2.0)
    assert got == pytest.approx([36.4, 22.0])
    assert safe_gap(np.array([-5.0]), np.array([10.0]), 4.0, 1.0, 2.0)[0] == pytest.approx(-10.5)
    assert safe_gap(np.array([10.0]), np.array([-4.0]), 4.0, 1.0, 2.0)[0] == pytest.approx(24.5)


def test_braking_speed_by_hand() -> None:
    """v = -b tau + sqrt(b^2 tau^2 + v_l^2 + 2 b (gap - margin)), 0 when negative or when
    the root is not real. b 2, tau 1, margin 2, v_l 4, gap 22: sqrt(4 + 16 + 80) = 10,
    v = 8 (the safe gap of v 8 above is 22). v_l 0, gap 14: sqrt(4 + 48) - 2 = 5.2111;
    gap 1.5: sqrt(4 - 2) - 2 < 0 -> 0; gap 0: 4 - 8 < 0 -> 0; b 3, tau 0.5, margin 1,
    v_l 6, gap 7: sqrt(2.25 + 36 + 36) - 1.5 = 8.6168."""
    assert braking_speed(22.0, 4.0, 2.0, 1.0, 2.0) == pytest.approx(8.0)
    assert braking_speed(14.0, 0.0, 2.0, 1.0, 2.0) == pytest.approx(math.sqrt(52.0) - 2.0)
    assert braking_speed(1.5, 0.0, 2.0, 1.0, 2.0) == 0.0
    assert braking_speed(0.0, 0.0, 2.0, 1.0, 2.0) == 0.0
    assert braking_speed(7.0, 6.0, 3.0, 0.5, 1.0) == pytest.approx(math.sqrt(74.25) - 1.5)
    # no reaction time: v = sqrt(v_l^2 + 2 b (gap - margin)) = sqrt(9 + 16) = 5; 0.1 m beyond
    # the margin behind a stopped leader: sqrt(2 x 2 x 0.1) = sqrt(0.4) = 0.63246 (a root below 1)
    assert braking_speed(6.0, 3.0, 2.0, 0.0, 2.0) == pytest.approx(5.0)
    assert braking_speed(2.1, 0.0, 2.0, 0.0, 2.0) == pytest.approx(0.6324555)


def test_leader_prediction_by_hand() -> None:
    """v + a tau_a (1 - exp(-t / tau_a)), t = k dt: v 10, a -2, tau_a 2, dt 1:
    10, 10 - 4 (1 - e^-0.5) = 8.42612, 10 - 4 (1 - e^-1) = 7.47152; v 1: 1, then
    1 - 1.57388 < 0 -> 0, 0; v 5, a +1: 5, 5 + 2 (1 - e^-0.5) = 5.78694, 6.26424."""
    p = predict_leader(np.array([10.0, 1.0, 5.0]), np.array([-2.0, -2.0, 1.0]), 3, 1.0, 2.0)
    assert p.shape == (3, 3)
    assert p[0] == pytest.approx([10.0, 8.4261226, 7.4715178])
    assert p[1].tolist() == [1.0, 0.0, 0.0]
    assert p[2] == pytest.approx([5.0, 5.7869387, 6.2642411])
    # dt 0.5, tau_a 1: t = 0.5 -> 10 - 2 (1 - e^-0.5) = 9.21306
    assert predict_leader([10.0], [-2.0], 2, 0.5, 1.0)[0] == pytest.approx([10.0, 9.2130613])


def test_leader_prediction_without_time_constant_holds_the_speed() -> None:
    """tau_a 0 (and below): the speed held for every step, one row per leader."""
    for tau_a in (0.0, -1.0):
        p = predict_leader(np.array([10.0, 3.0]), np.array([-2.0, 5.0]), 4, 0.12, tau_a)
        assert p.shape == (2, 4) and p.tolist() == [[10.0] * 4, [3.0] * 4]
    # speeds given as integers (a hand-made test input) still come back as float speeds
    assert predict_leader(np.array([10, 3]), np.array([0, 0]), 2, 0.12, 0.0).dtype == np.float64


def _stuck(m: StallMonitor, steps: int, v: float = 0.0, vl: float = 5.0, gap: float = 20.0, h: float = 4.0) -> None:
    for _ in range(steps):
        m.update(["c"], np.array([v]), np.array([vl]), np.array([gap]), np.array([h]))


def test_stall_starts_after_stall_s_and_counts_its_time() -> None:
    """dt 0.5, stall_s 1: stopped 0.5, 1.0 s (not yet: more than 1 s), 1.5 s -> one stall,
    0.5 s of stall time; 2.0 s -> still one stall, 1.0 s."""
    m = StallMonitor(0.5, stall_s=1.0)
    _stuck(m, 2)
    assert m.summary() == {"stalls": 0, "stall_time_s": 0.0}
    _stuck(m, 1)
    assert m.summary() == {"stalls": 1, "stall_time_s": 0.5}
    _stuck(m, 1)
    assert m.summary() == {"stalls": 1, "stall_time_s": 1.0}
    assert isinstance(m.summary()["stalls"], int)


def test_default_stall_time_is_three_seconds() -> None:
    """dt 0.5: 6 steps = 3.0 s is not more than 3 s; the 7th (3.5 s) is a stall."""
    m = StallMonitor(0.5)
    _stuck(m, 6)
    assert m.stalls == 0
    _stuck(m, 1)
    assert m.stalls == 1 and m.stall_time == 0.5


@pytest.mark.parametrize(
    "case",
    [
        {"v": 0.1},  # not below v_stop 0.1
        {"vl": 1.0},  # the leader not above v_move 1.0
        {"gap": 6.0},  # not above h_stop 4 + 2 m
        {"gap": math.inf},  # no leader in sight
        {"gap": math.nan},
    ],
)
def test_stall_boundaries_are_not_stalls(case: dict) -> None:
    m = StallMonitor(0.5, stall_s=1.0)
    _stuck(m, 10, **case)
    assert m.summary() == {"stalls": 0, "stall_time_s": 0.0}


def test_just_inside_every_boundary_is_a_stall() -> None:
    """v 0.099 < 0.1, v_l 1.001 > 1, gap 6.001 > 4 + 2: 3 steps of 0.5 s -> one stall."""
    m = StallMonitor(0.5, stall_s=1.0)
    _stuck(m, 3, v=0.099, vl=1.001, gap=6.001)
    assert m.stalls == 1


def test_own_stop_and_move_speeds() -> None:
    """v_stop 0.5, v_move 2: v 0.4 behind a leader at 2.5 stalls, v_l 1.5 does not, v 0.6 does not."""
    m = StallMonitor(0.5, stall_s=1.0, v_stop=0.5, v_move=2.0)
    _stuck(m, 3, v=0.4, vl=2.5)
    assert m.stalls == 1
    for v, vl in ((0.4, 1.5), (0.6, 2.5)):
        q = StallMonitor(0.5, stall_s=1.0, v_stop=0.5, v_move=2.0)
        _stuck(q, 5, v=v, vl=vl)
        assert q.stalls == 0


def test_a_stall_ends_when_the_vehicle_moves_and_a_new_one_counts_again() -> None:
    """3 steps stuck (a stall, 0.5 s), 1 step moving, 3 steps stuck (the clock restarts
    at 0: a second stall after 1.5 s, another 0.5 s): 2 stalls, 1.0 s."""
    m = StallMonitor(0.5, stall_s=1.0)
    _stuck(m, 3)
    _stuck(m, 1, v=5.0)
    _stuck(m, 2)
    assert m.stalls == 1 and m.stall_time == 0.5  # 1.0 s since the restart: not yet
    _stuck(m, 1)
    assert m.summary() == {"stalls": 2, "stall_time_s": 1.0}


def test_vehicles_are_counted_apart() -> None:
    """c stuck 3 steps, d stuck from the 2nd step only (2 steps = 1.0 s): one stall (c)."""
    m = StallMonitor(0.5, stall_s=1.0)
    for k in range(3):
        v_d = 5.0 if k == 0 else 0.0
        m.update(["c", "d"], np.array([0.0, v_d]), np.array([5.0, 5.0]), np.array([20.0, 20.0]), np.array([4.0, 4.0]))
    assert m.stalls == 1 and m.stall_time == 0.5
    # the moving vehicle listed first does not end the step for the ones after it
    q = StallMonitor(0.5, stall_s=1.0)
    for _ in range(3):
        q.update(["d", "c"], np.array([5.0, 0.0]), np.array([5.0, 5.0]), np.array([20.0, 20.0]), np.array([4.0, 4.0]))
    assert q.stalls == 1


def test_reset_forgets_the_clocks_and_the_counted() -> None:
    """After a stall and a reset: 2 steps (1.0 s) are no stall, the 3rd is a new one."""
    m = StallMonitor(0.5, stall_s=1.0)
    _stuck(m, 4)
    m.reset()
    assert m.summary() == {"stalls": 0, "stall_time_s": 0.0}
    _stuck(m, 2)
    assert m.stalls == 0
    _stuck(m, 1)
    assert m.summary() == {"stalls": 1, "stall_time_s": 0.5}


def test_stall_time_is_rounded_to_milliseconds() -> None:
    """dt 0.1, stall_s 0.25: stalled from the 3rd step (0.3 s); 3 stall steps sum to
    0.30000000000000004 in floats, written as 0.3; dt 0.1234, stall_s 0.1: 2 stall steps,
    0.2468 s, written as 0.247."""
    m = StallMonitor(0.1, stall_s=0.25)
    _stuck(m, 5)
    assert m.stall_time != 0.3 and m.summary() == {"stalls": 1, "stall_time_s": 0.3}
    q = StallMonitor(0.1234, stall_s=0.1)
    _stuck(q, 2)
    assert q.summary() == {"stalls": 1, "stall_time_s": 0.247}


def test_envelope_settings_map_every_key_to_the_spacing_policy() -> None:
    from koopsumo.control.setting_groups import EnvelopeSettings

    env = EnvelopeSettings.model_validate(
        dict(gap_bounds="speed", gap_lo_s0=0.1, gap_lo_T=0.2, gap_hi_s0=3.0, gap_hi_T=5.0, gap_floor=1.5)
    )
    assert env.spacing_policy(12.0, 99.0) == SpacingPolicy(
        preset="speed", lo_s0=0.1, lo_T=0.2, hi_s0=3.0, hi_T=5.0, floor=1.5, h_min=12.0, h_max=99.0
    )
    paper = EnvelopeSettings.model_validate({"gap_bounds": "paper"}).spacing_policy(7.0, 70.0)
    assert paper.fixed and (paper.h_min, paper.h_max) == (7.0, 70.0)


def test_filter_params_of_a_scenario_or_the_defaults() -> None:
    sc = SimpleNamespace(safety=SimpleNamespace(b_safe=5, reaction=0.3, min_gap=1))
    got = filter_params(sc)
    assert got == (5.0, 0.3, 1.0) and all(type(x) is float for x in got)
    assert filter_params(None) == (4.0, 0.12, 2.0)
    assert filter_params(SimpleNamespace(safety=None)) == (4.0, 0.12, 2.0)


def test_braking_speeds_equal_the_braking_law_value_for_value() -> None:
    rng = np.random.default_rng(11)
    gap = rng.uniform(-20.0, 80.0, size=400)
    v_l = rng.uniform(0.0, 30.0, size=400) * (rng.random(400) > 0.2)
    b, tau, margin = rng.uniform(0.5, 3.0, 400), rng.choice([0.0, 0.6, 1.5], 400), rng.uniform(0.0, 5.0, 400)
    gap[:4], v_l[:4], tau[:4], margin[:4] = [2.0, 1.0, math.nan, -3.0], 0.0, 0.0, 2.0  # at, inside the margin
    gap[4], v_l[4], b[4], tau[4], margin[4] = 2.1, 0.0, 1.0, 0.0, 2.0  # disc = 0.2: v = sqrt(0.2)
    got = braking_speeds(gap, v_l, b, tau, margin)
    want = [braking_speed(*args) for args in zip(gap, v_l, b, tau, margin, strict=True)]
    assert np.array_equal(got, want)
    assert got[:4].tolist() == [0.0, 0.0, 0.0, 0.0] and (got >= 0).all() and (got > 0).any()
    assert got[4] == pytest.approx(math.sqrt(0.2))
