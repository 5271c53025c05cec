"""adapkooppc's reference speed (koopsumo/control/adapkooppc/reference.py) against numbers
worked out by hand: the window mean of each CAV's own leader, the equilibrium estimate's
gain and memory, the gap anchor at a known IDM equilibrium gap, the closing cap's floor
line and braking share, and the floor at standstill. Observations are ones a run could
produce: every vehicle's current speed is the newest sample of its speed history, and
positions follow from the gaps and lengths."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from koopsumo.control.adapkooppc.reference import ReferenceSpeed, ahead_mean_speed
from koopsumo.control.adapkooppc.settings import parse_params
from koopsumo.idm import IdmParams
from koopsumo.observation import Observation

DT = 0.12
LENGTH = 5.0
#: a driver whose equilibrium gap is easy by hand (delta 2): at 15 m/s (2 + 15) / sqrt(1 - 0.6^2) = 21.25 m
P = IdmParams(a=1.0, b=4.0, s0=2.0, T=1.0, v0=25.0, delta=2.0)
#: lower spacing line 3 + 0.5 v for every driver (the closing cap's floor starts there)
LINES = np.array([3.0, 0.5, 40.0, 4.0])


def _reference(**params: Any) -> ReferenceSpeed:
    """The reference with these controller settings (the one place they are built here)."""
    cfg = parse_params(params)
    return ReferenceSpeed(cfg.reference, DT, cfg.horizon, lambda p: LINES)


def _chain(speeds: list[float], gaps: list[float], cavs: list[int], hist: dict[int, np.ndarray] | None = None):
    """Head first; ``gaps`` of vehicles 1..; CAVs at ``cavs``; ``hist``: speed histories of
    some vehicles (their current speed is the newest sample), the others held."""
    n, H = len(speeds), 31
    sh = np.repeat(np.asarray(speeds, float)[:, None], H, axis=1)
    for i, h in (hist or {}).items():
        sh[i] = h
    speed = sh[:, -1].copy()
    pos = [0.0]
    for g in gaps:
        pos.append(pos[-1] - LENGTH - g)
    return Observation(
        t=20.0,
        dt=DT,
        ids=[f"v{i}" for i in range(n)],
        is_cav=np.array([i in cavs for i in range(n)]),
        vtype=["car"] * n,
        length=np.full(n, LENGTH),
        pos=np.array(pos),
        speed=speed,
        accel=np.zeros(n),
        gap=np.array([np.nan, *gaps], float),
        dv=np.concatenate([[0.0], speed[:-1] - speed[1:]]),
        history=np.zeros((n, H, 5)),
        speed_history=sh,
    )


def test_window_mean_of_each_cavs_own_leader() -> None:
    """CAVs at 2 and 4 behind leaders 1 and 3; leader 1 drove 10 + 0.1 k (k = 0..30: now
    13), leader 3 20 - 0.2 k (now 14). Window 4: (12.7 + 12.8 + 12.9 + 13.0) / 4 = 12.85 and
    (14.6 + 14.4 + 14.2 + 14.0) / 4 = 14.3; window 0 = the horizon, 6 steps: 12.75, 14.5."""
    k = np.arange(31)
    obs = _chain([15.0, 0.0, 13.0, 0.0, 14.0], [30.0] * 4, [2, 4], {1: 10 + 0.1 * k, 3: 20 - 0.2 * k})
    c = np.array([2, 4])
    got = _reference(preset="paper", v_ref_window=4)(obs, c, [P, P])
    assert got == pytest.approx([12.85, 14.3])
    got = _reference(preset="paper", horizon=6)(obs, c, [P, P])
    assert got == pytest.approx([12.75, 14.5])


def _plain(**kw: Any) -> ReferenceSpeed:
    """Only the equilibrium estimate of the leader: no anchor, no cap, no vehicles beyond."""
    return _reference(**{"v_ref_gap_gain": 0.0, "v_ref_brake_share": 0.0, "v_ref_ahead": 0.0, **kw})


def test_estimate_gain_is_dt_over_tau_and_at_most_one() -> None:
    """tau 0.24: gain 0.12 / 0.24 = 0.5: 20, then a leader at 26: 20 + 0.5 (26 - 20) = 23,
    then 23 + 0.5 (26 - 23) = 24.5. tau 0.06 < dt: gain min(1, 2) = 1: 26 at once."""
    half = _plain(v_ref_tau=0.24)
    c, obs20, obs26 = np.array([1]), _chain([20.0, 20.0], [30.0], [1]), _chain([26.0, 20.0], [30.0], [1])
    assert [float(half(o, c, [P])[0]) for o in (obs20, obs26, obs26)] == pytest.approx([20.0, 23.0, 24.5])
    full = _plain(v_ref_tau=0.06)
    assert [float(full(o, c, [P])[0]) for o in (obs20, obs26)] == pytest.approx([20.0, 26.0])


def test_each_cav_keeps_its_own_estimate_and_reset_forgets_them() -> None:
    """Gain 0.5; CAVs 2 and 4 behind leaders at 20 and 10, then 26 and 16: 23 and 13.
    After reset the first call starts again at the leaders' speeds (26, 16)."""
    ref = _plain(v_ref_tau=0.24)
    c = np.array([2, 4])
    before = _chain([20.0, 20.0, 19.0, 10.0, 10.0], [30.0] * 4, [2, 4])
    after = _chain([20.0, 26.0, 19.0, 16.0, 10.0], [30.0] * 4, [2, 4])
    assert ref(before, c, [P, P]) == pytest.approx([20.0, 10.0])
    assert ref(after, c, [P, P]) == pytest.approx([23.0, 13.0])
    ref.reset()
    assert ref(after, c, [P, P]) == pytest.approx([26.0, 16.0])


@pytest.mark.parametrize(
    ("gap", "clip", "expected"),
    [
        (31.25, 2.0, 15.5),  # 0.05 (31.25 - 21.25) = +0.5
        (11.25, 2.0, 14.5),  # -0.5
        (101.25, 2.0, 17.0),  # +4, clipped to +2
        (11.25, 0.3, 14.7),  # -0.5, clipped to -0.3
    ],
)
def test_gap_anchor_by_hand(gap: float, clip: float, expected: float) -> None:
    """Leader at 15 m/s: v_eq 15, h_eq = (2 + 1 x 15) / sqrt(1 - (15 / 25)^2) = 17 / 0.8 = 21.25 m;
    the reference is v_eq + clip(0.05 (gap - h_eq), +- clip)."""
    ref = _plain(v_ref_tau=30.0, v_ref_gap_gain=0.05, v_ref_gap_clip=clip)
    assert float(ref(_chain([15.0, 15.0], [gap], [1]), np.array([1]), [P])[0]) == pytest.approx(expected)


def test_gap_anchor_above_the_desired_speed_takes_the_gap_at_0999_v0() -> None:
    """Leader at 30 > v0 25: h_eq is taken at 0.999 x 25 = 24.975 m/s:
    (2 + 24.975) / sqrt(1 - 0.999^2) = 603.33 m; a gap of 600 m: 30 + 0.05 (600 - 603.33)."""
    h_eq = (2.0 + 24.975) / math.sqrt(1.0 - 0.999**2)
    assert h_eq == pytest.approx(603.33, abs=0.01)
    ref = _plain(v_ref_tau=30.0, v_ref_gap_gain=0.05, v_ref_gap_clip=2.0)
    got = float(ref(_chain([30.0, 30.0], [600.0], [1]), np.array([1]), [P])[0])
    assert got == pytest.approx(30.0 + 0.05 * (600.0 - h_eq)) and got > 28.0


def test_reference_is_never_negative() -> None:
    """Creeping at 0.2 m/s behind a leader at 0.2, gap 2 m = s0: h_eq = 2.2 / sqrt(1 - (0.2/25)^2)
    = 2.20007 m; gain 2: 0.2 + 2 (2 - 2.20007) = -0.2001 -> 0."""
    ref = _plain(v_ref_tau=30.0, v_ref_gap_gain=2.0, v_ref_gap_clip=2.0)
    assert float(ref(_chain([0.2, 0.2], [2.0], [1]), np.array([1]), [P])[0]) == 0.0


def _capped(**kw: Any) -> ReferenceSpeed:
    """Anchor off, the estimate from the head and the leader (reach 1 km)."""
    return _reference(**{"v_ref_tau": 30.0, "v_ref_gap_gain": 0.0, "v_ref_ahead": 1000.0, **kw})


@pytest.mark.parametrize(
    ("kappa", "share", "gap", "expected"),
    [
        # floor f0 + fT v = (3 + 0.5 v) + kappa ((2 + 1 v) - (3 + 0.5 v)), braking at b = share x 4;
        # v = -b fT + sqrt((b fT)^2 + 4^2 + 2 b (gap - f0))
        (0.0, 0.5, 19.0, 8.0),  # f = 3 + 0.5 v, b 2: sqrt(1 + 16 + 64) - 1 = 9 - 1
        (0.5, 0.5, 14.0, 6.5156),  # f = 2.5 + 0.75 v: sqrt(2.25 + 16 + 46) - 1.5 = 8.0156 - 1.5
        (1.0, 0.5, 18.0, 7.1652),  # f = 2 + 1 v: sqrt(4 + 16 + 64) - 2 = 9.1652 - 2
        (0.5, 1.0, 14.0, 7.8167),  # b 4: sqrt(9 + 16 + 92) - 3 = 10.8167 - 3
    ],
)
def test_closing_cap_by_hand(kappa: float, share: float, gap: float, expected: float) -> None:
    """Head at 30, leader braked to 4 m/s: the estimate starts at (30 + 4) / 2 = 17, above
    the cap: the reference is the cap, the root of gap - f0 = fT v + (v^2 - 16) / (2 b)."""
    ref = _capped(v_ref_cap_frac=kappa, v_ref_brake_share=share)
    got = float(ref(_chain([30.0, 4.0, 10.0], [40.0, gap], [2]), np.array([2]), [P])[0])
    assert got == pytest.approx(expected, abs=1e-4)


def test_closing_cap_only_lowers_the_reference_and_is_off_at_share_zero() -> None:
    """The same cap (8 m/s: kappa 0, share 0.5, gap 19) behind a slow head: head 4, leader 4
    -> estimate 4 < 8: the reference stays 4; share 0: no cap, the estimate 17."""
    c = np.array([2])
    slow = _chain([4.0, 4.0, 10.0], [40.0, 19.0], [2])
    assert float(_capped(v_ref_cap_frac=0.0)(slow, c, [P])[0]) == pytest.approx(4.0)
    fast = _chain([30.0, 4.0, 10.0], [40.0, 19.0], [2])
    assert float(_capped(v_ref_cap_frac=0.0, v_ref_brake_share=0.0)(fast, c, [P])[0]) == pytest.approx(17.0)


def test_closing_cap_uses_each_cavs_own_driver() -> None:
    """Two CAVs, same leader speed 4 and gap 19, kappa 0, share 0.5: the first driver
    brakes at 0.5 x 4 = 2 (cap 8), the second at 0.5 x 2 = 1: sqrt(0.25 + 16 + 2 x 16) - 0.5
    = sqrt(48.25) - 0.5 = 6.4462."""
    soft = IdmParams(a=1.0, b=2.0, s0=2.0, T=1.0, v0=25.0, delta=2.0)
    obs = _chain([30.0, 4.0, 10.0, 4.0, 10.0], [40.0, 19.0, 40.0, 19.0], [2, 4])
    # front bumpers 0, -45, -69, -114, -138: within 70 m the first CAV sees the head and its
    # leader (estimate (30 + 4) / 2 = 17), the second vehicles 2 and 3 ((10 + 4) / 2 = 7)
    got = _capped(v_ref_cap_frac=0.0, v_ref_ahead=70.0)(obs, np.array([2, 4]), [P, soft])
    assert got == pytest.approx([8.0, 6.4462], abs=1e-4)


def test_closing_cap_function_floors_the_leader_speed() -> None:
    """closing_cap(gap 19, v_l 0, b 2, kappa 0.5): f = 2.5 + 0.75 v, sqrt(4 x 0.5625 + 0 +
    4 (19 - 2.5)) - 1.5 = sqrt(68.25) - 1.5 = 6.7614; a negative leader speed counts as 0."""
    ref = _capped()
    assert ref.closing_cap(19.0, 0.0, 2.0, P, 0.5) == pytest.approx(6.7614, abs=1e-4)
    assert ref.closing_cap(19.0, -3.0, 2.0, P, 0.5) == pytest.approx(6.7614, abs=1e-4)


def test_horizon_holds_the_reference_in_a_writable_copy() -> None:
    ref = _reference(horizon=3)
    out = ref.horizon(np.array([16.0, 12.0]))
    assert out.shape == (3, 2) and out.tolist() == [[16.0, 12.0]] * 3
    out[0, 0] = 1.0  # a plan may shape it further
    assert out[1, 0] == 16.0


def test_a_vehicle_exactly_at_the_reach_counts() -> None:
    """Gaps 30 m, lengths 5 m: front bumpers 0, -35, -70; the head is exactly 70 m ahead
    of the CAV at 2: a reach of 70 takes it ((30 + 20) / 2 = 25), one of 69.9 does not (20).
    A V2V vehicle 30 m ahead of the head is exactly 65 m ahead of the CAV at 1."""
    obs = _chain([30.0, 20.0, 10.0], [30.0, 30.0], [2])
    assert ahead_mean_speed(obs, 2, 70.0) == pytest.approx(25.0)
    assert ahead_mean_speed(obs, 2, 69.9) == pytest.approx(20.0)
    near = _chain([30.0, 20.0], [30.0], [1])
    near.ahead_speed, near.ahead_dist = np.array([12.0]), np.array([30.0])
    assert ahead_mean_speed(near, 1, 65.0) == pytest.approx((12.0 + 30.0) / 2)
    assert ahead_mean_speed(near, 1, 64.9) == pytest.approx(30.0)
