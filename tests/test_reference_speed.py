"""adapkooppc's reference speed (koopsumo/control/adapkooppc/reference.py): the paper's
window mean, the equilibrium estimate from the vehicles ahead, the gap anchor and the
closing cap (the one braking law). Observations are ones a run could produce: every
vehicle's current speed is the newest sample of its history."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from koopsumo.config import CAR
from koopsumo.control.adapkooppc.reference import ReferenceSpeed, ahead_mean_speed
from koopsumo.control.adapkooppc.settings import parse_params
from koopsumo.control.envelope import SpacingPolicy, braking_speed, safe_gap
from koopsumo.errors import ConfigError
from koopsumo.idm import as_idm, equilibrium_gap
from koopsumo.observation import Observation

DT = 0.12
P_CAR = as_idm(CAR)


def _obs(speeds: list[float], gaps: list[float], hist: np.ndarray | None = None) -> Observation:
    """A chain head first, the last vehicle a CAV; gaps of vehicles 1.. (the head's nan);
    the head's speed history ``hist`` (its newest sample = its current speed)."""
    n, H = len(speeds), 31
    sh = np.repeat(np.asarray(speeds, float)[:, None], H, axis=1)
    if hist is not None:
        sh[0] = hist
        speeds = [float(hist[-1])] + list(speeds[1:])
    pos = [0.0]
    for g in gaps:
        pos.append(pos[-1] - g - 4.24)
    return Observation(
        t=10.0,
        dt=DT,
        ids=[f"v{i}" for i in range(n)],
        is_cav=np.array([False] * (n - 1) + [True]),
        vtype=["car"] * n,
        length=np.full(n, 4.24),
        pos=np.array(pos),
        speed=np.array(speeds, float),
        accel=np.zeros(n),
        gap=np.array([np.nan] + list(gaps), float),
        dv=np.zeros(n),
        history=np.zeros((n, H, 5)),
        speed_history=sh,
    )


def _ref(preset: str = "default", **reference: float) -> ReferenceSpeed:
    cfg = parse_params({"preset": preset, "reference": reference})
    pol = SpacingPolicy()
    return ReferenceSpeed(cfg.reference, DT, cfg.horizon, lambda p: pol.lines([p])[0])


def _call(ref: ReferenceSpeed, obs: Observation) -> float:
    c = np.array([len(obs.ids) - 1])
    return float(ref(obs, c, [P_CAR])[0])


def test_paper_preset_is_the_leaders_mean_speed_over_the_horizon() -> None:
    hist = np.linspace(10.0, 20.0, 31)
    assert _call(_ref(preset="paper"), _obs([20.0, 20.0], [40.0], hist)) == pytest.approx(hist[-10:].mean())


def test_equilibrium_estimate_is_a_slow_mean_of_the_vehicles_ahead() -> None:
    """No anchor, no cap: the first call starts the estimate at the mean of the vehicles
    ahead (leader 20, the one before it 24 within reach: 22); then a leader jump to 26
    moves it by dt / tau of the new mean's change per step."""
    ref = _ref(tau=30.0, gap_gain=0.0, brake_share=0.0)
    obs = _obs([24.0, 20.0, 20.0], [30.0, 30.0])
    assert _call(ref, obs) == pytest.approx(22.0)
    obs2 = _obs([24.0, 26.0, 20.0], [30.0, 30.0])
    assert _call(ref, obs2) == pytest.approx(22.0 + DT / 30.0 * (25.0 - 22.0))
    leader_only = _ref(tau=30.0, gap_gain=0.0, brake_share=0.0, ahead=0.0)
    assert _call(leader_only, obs) == pytest.approx(20.0)


def test_vehicles_ahead_are_counted_within_reach_of_the_front_bumper() -> None:
    """Front bumpers: 0, -34.24, -68.48 (gaps 30 m, length 4.24): the head is 68.48 m
    ahead of the CAV: inside a reach of 68.5, outside one of 68.4."""
    obs = _obs([30.0, 20.0, 10.0], [30.0, 30.0])
    assert ahead_mean_speed(obs, 2, 68.5) == pytest.approx(25.0)
    assert ahead_mean_speed(obs, 2, 68.4) == pytest.approx(20.0)
    assert ahead_mean_speed(obs, 2, 0.0) == pytest.approx(20.0)  # at least the leader
    assert ahead_mean_speed(obs, 1, 1e9) == pytest.approx(30.0)  # not the vehicles behind


def test_gap_anchor_raises_the_reference_with_the_gap_and_is_clipped() -> None:
    h_eq = equilibrium_gap(CAR, 20.0)
    out = []
    for dh in (0.0, 10.0, 200.0):
        ref = _ref(tau=30.0, gap_gain=0.05, gap_clip=2.0, brake_share=0.0, ahead=0.0)
        out.append(_call(ref, _obs([20.0, 20.0], [h_eq + dh])))
    assert out == pytest.approx([20.0, 20.5, 22.0], abs=1e-9)


def test_closing_cap_is_the_braking_law_at_half_the_drivers_comfortable_deceleration() -> None:
    """Behind a leader at 5 m/s, 25 m ahead: the reference is the highest v from which
    braking at 0.5 b = 2 m/s^2 keeps the gap above the floor half way from the lower
    spacing bound to s0 + T v."""
    ref = _ref(tau=30.0, gap_gain=0.0, ahead=0.0)
    ref._ema["v1"] = 20.0  # the estimate from before the leader slowed
    v = _call(ref, _obs([5.0, 20.0], [25.0]))
    lo0, lo_t = SpacingPolicy().lines([CAR])[0][:2]
    f0, f_t = lo0 + 0.5 * (CAR.s0 - lo0), lo_t + 0.5 * (CAR.T - lo_t)
    assert 5.0 < v < 20.0
    assert safe_gap(np.array([v]), np.array([5.0]), 2.0, f_t, f0)[0] == pytest.approx(25.0, abs=1e-9)
    shared = _ref(tau=30.0, gap_gain=0.0, ahead=0.0, brake_share=1.0)
    shared._ema["v1"] = 20.0
    assert _call(shared, _obs([5.0, 20.0], [25.0])) > v  # braking harder allows more speed


def test_braking_speed_inverts_the_safe_gap_and_floors_at_zero() -> None:
    for gap, vl in ((30.0, 10.0), (12.0, 0.0), (80.0, 25.0)):
        v = braking_speed(gap, vl, 3.0, 0.5, 2.0)
        assert safe_gap(np.array([v]), np.array([vl]), 3.0, 0.5, 2.0)[0] == pytest.approx(gap)
    assert braking_speed(1.0, 0.0, 3.0, 0.5, 2.0) == 0.0  # inside the margin: stand still
    assert braking_speed(2.0, 0.0, 3.0, 0.5, 2.0) == 0.0  # at the margin
    assert braking_speed(2.0 + 1e-6, 0.0, 3.0, 0.5, 2.0) > 0.0
    assert not math.isnan(braking_speed(-50.0, 0.0, 3.0, 0.5, 2.0))


def test_paper_preset_keeps_table_3_weights_and_the_window_reference() -> None:
    p, d = parse_params({"preset": "paper"}), parse_params({})
    pw, dw = p.weights, d.weights
    assert (pw.q_cav_v, pw.q_hdv_dv, pw.r_u, p.horizon, p.reference.tau, p.solver.max_iter) == (
        10.0,
        20.0,
        2.0,
        10,
        0.0,
        4000,
    )
    assert (dw.q_hdv_dv, dw.r_u, d.reference.tau) != (pw.q_hdv_dv, pw.r_u, p.reference.tau)
    assert np.all(_ref(preset="paper").horizon(np.array([16.0])) == 16.0)


@pytest.mark.parametrize("key", ["v_ref_follow", "v_ref_brake", "v_ref_windup_tau", "v_ref_ramp_decel"])
def test_removed_settings_are_refused_with_the_reason(key: str) -> None:
    with pytest.raises(ConfigError, match=f"controller.params.{key}: removed in 0.6"):
        parse_params({key: 0.5})


def test_v2v_vehicles_beyond_the_head_count_within_reach() -> None:
    """On a network the chain starts at the CAV's leader; the vehicles ahead of it come
    as ``ahead_speed`` / ``ahead_dist`` (front bumpers ahead of the head's)."""
    obs = _obs([10.0, 12.0], [20.0])  # CAV front bumper 24.24 m behind the head's
    obs.ahead_speed, obs.ahead_dist = np.array([6.0, 2.0]), np.array([30.0, 100.0])
    assert ahead_mean_speed(obs, 1, 54.2) == pytest.approx(10.0)  # 24.24 + 30 = 54.24 m: out
    assert ahead_mean_speed(obs, 1, 54.3) == pytest.approx(8.0)  # the head and the 6 m/s one
    assert ahead_mean_speed(obs, 1, 124.2) == pytest.approx(8.0)  # 124.24 m: out
    assert ahead_mean_speed(obs, 1, 200.0) == pytest.approx(6.0)  # all three


def test_ahead_of_walks_the_leader_chain_and_stops_on_a_ring() -> None:
    """Vehicles 0 <- 1 <- 2 <- 3 <- 0 on a ring (each one's leader the previous index,
    0's leader 3); the system is [1, 2] (head 1): ahead of 1 are 0 (gap 10 + length 5)
    and 3 (+ gap 10 + 5), then the walk reaches 2, a member, and stops."""
    from koopsumo.sim.systems import TrafficState
    from koopsumo.sim.v2v import ahead_of

    st = TrafficState(
        t=0.0,
        ids=["a", "b", "c", "d"],
        speed=np.array([1.0, 2.0, 3.0, 4.0]),
        accel=np.zeros(4),
        lane=["l"] * 4,
        lane_pos=np.zeros(4),
        leader=np.array([3, 0, 1, 2]),
        gap=np.full(4, 10.0),
        length=np.full(4, 5.0),
        is_cav=np.zeros(4, bool),
        eligible=np.zeros(4, bool),
    )
    sp, d, ln = ahead_of(st, [1, 2], 1000.0)
    assert list(sp) == [1.0, 4.0] and list(d) == [15.0, 30.0] and list(ln) == [5.0, 5.0]
    sp, d, _ = ahead_of(st, [1, 2], 29.0)
    assert list(sp) == [1.0]
    st.leader[0] = -1  # the chain ends
    assert list(ahead_of(st, [1, 2], 1000.0)[0]) == [1.0]


def test_cap_ahead_holds_against_every_vehicle_it_sees_within_reach() -> None:
    """Hand numbers. Lines lo0 1, loT 0.5; driver s0 3, T 1.5; kappa 0.5 -> floor f0 = 1 +
    0.5 (3 - 1) = 2, fT = 0.5 + 0.5 (1.5 - 0.5) = 1; braking b = 1. Chain head (10 m/s),
    vehicle 1 (20 m/s, gap 30), CAV 2 (20 m/s, gap 30); car length 4.24, so the head's
    front is 68.48 m ahead of the CAV's. The cap is the highest v with
    F - f0 >= fT v + (v^2 - v_j^2) / (2 b):
    - leader, F = 30: v^2 + 2 v - 456 = 0 -> v = -1 + sqrt(457) = 20.378;
    - head, F = 30 + 30 - f0 (vehicle 1 closed up) = 58: v^2 + 2 v - 212 = 0 -> 13.595;
    - V2V vehicle at rest, front 20 m ahead of the head's, length 5: gap 15 behind it,
      F = 58 + 15 - f0 (the head closed up) = 71: v^2 + 2 v - 138 = 0 -> 10.790."""
    from types import SimpleNamespace

    ref = ReferenceSpeed(parse_params({}).reference, DT, 10, lambda p: np.array([1.0, 0.5, 10.0, 3.0]))
    drv = SimpleNamespace(s0=3.0, T=1.5, b=2.0)
    obs = _obs([10.0, 20.0, 20.0], [30.0, 30.0])
    obs.ahead_speed, obs.ahead_dist, obs.ahead_length = np.array([0.0]), np.array([20.0]), np.array([5.0])
    cap = lambda reach: ref.cap_ahead(obs, 2, 1.0, drv, 0.5, reach)  # noqa: E731
    assert cap(60.0) == pytest.approx(-1 + math.sqrt(457))  # the head is 68.48 m ahead: out
    assert cap(60.0) == pytest.approx(ref.closing_cap(30.0, 20.0, 1.0, drv, 0.5))
    assert cap(80.0) == pytest.approx(-1 + math.sqrt(213))  # the V2V one is 88.48 m ahead
    assert cap(100.0) == pytest.approx(-1 + math.sqrt(139))
    # the vehicles between close up to their own floors: vehicle 1 a driver with s0 5
    # (floor 1 + 0.5 (5 - 1) = 3): F to the head = 57 -> v^2 + 2 v - 210 = 0
    other = SimpleNamespace(s0=5.0, T=1.5, b=2.0)
    got = ref.cap_ahead(obs, 2, 1.0, drv, 0.5, 80.0, lambda k: other if k == 1 else drv)
    assert got == pytest.approx(-1 + math.sqrt(211))


def test_traffic_gap_is_the_mean_gap_of_the_others_it_observes() -> None:
    """Chain head, 1 (gap 30), CAV 2 (gap 20), 3 (gap 40); length 4.24, so 1's front is
    24.24 m and the head's 58.48 m ahead of the CAV's. The CAV's own gap never counts."""
    from koopsumo.control.adapkooppc.reference import traffic_gap

    obs = _obs([20.0, 20.0, 20.0, 20.0], [30.0, 20.0, 40.0])
    assert traffic_gap(obs, 2, 150.0) == pytest.approx(35.0)  # (30 + 40) / 2
    assert traffic_gap(obs, 2, 20.0) == pytest.approx(40.0)  # 1 is 24.24 m ahead: out
    # V2V beyond the head: front 20 m ahead of the head's, length 5 -> its gap 15, 78.48 m
    # ahead of the CAV's front
    obs.ahead_speed, obs.ahead_dist, obs.ahead_length = np.array([20.0]), np.array([20.0]), np.array([5.0])
    assert traffic_gap(obs, 2, 70.0) == pytest.approx(35.0)
    assert traffic_gap(obs, 2, 80.0) == pytest.approx((30.0 + 40.0 + 15.0) / 3)
    # nothing but the CAV's own gap: nan (the anchor falls back to its driver's IDM gap)
    assert math.isnan(traffic_gap(_obs([20.0, 20.0], [25.0]), 1, 150.0))


def test_gap_anchor_pulls_to_the_traffics_own_gap_where_the_cav_sees_one() -> None:
    """Chain head, CAV 1 (gap 30), follower 2 (gap 50), all at 20 m/s; gain 0.05: the
    anchor's target is the follower's gap (the only other one), not the CAV driver's IDM
    gap (about 34.5 m at 20 m/s): 20 + 0.05 (30 - 50) = 19. The target is a slow mean:
    the follower's gap jumping to 70 moves it by dt / tau of the jump."""
    ref = _ref(tau=30.0, gap_gain=0.05, gap_clip=2.0, brake_share=0.0, ahead=0.0)
    obs = _obs([20.0, 20.0, 20.0], [30.0, 50.0])
    assert float(ref(obs, np.array([1]), [P_CAR])[0]) == pytest.approx(19.0)
    obs2 = _obs([20.0, 20.0, 20.0], [30.0, 70.0])
    h = 50.0 + DT / 30.0 * 20.0
    assert float(ref(obs2, np.array([1]), [P_CAR])[0]) == pytest.approx(20.0 + 0.05 * (30.0 - h))


def test_cap_ahead_over_two_v2v_vehicles_with_their_floors_and_exact_reach() -> None:
    """As above (floor f0 2, fT 1, b 1; head 10 m/s, vehicle 1 20 m/s gap 30, CAV 2 gap
    30) with two V2V vehicles beyond the head: fronts 20 and 45 m ahead of the head's,
    length 5, at 20 and 0 m/s: gaps 20 - 5 = 15 and 45 - 5 - 20 = 20. The head's driver
    has s0 5 (floor 1 + 0.5 (5 - 1) = 3); the V2V ones get the CAV's own floor 2:
    - head: F = 30 + 30 - 2 = 58 -> v^2 + 2 v - 212 = 0 -> -1 + sqrt(213) = 13.595;
    - V2V 1: F = 58 + 15 - 3 = 70, at 20 m/s: v^2 + 2 v - 536 = 0 -> 22.17;
    - V2V 2: F = 70 + 20 - 2 = 88, at rest: v^2 + 2 v - 172 = 0 -> -1 + sqrt(173) = 12.153.
    A reach exactly at a vehicle's front bumper includes it."""
    from types import SimpleNamespace

    ref = ReferenceSpeed(parse_params({}).reference, DT, 10, lambda p: np.array([1.0, 0.5, 10.0, 3.0]))
    drv, head = SimpleNamespace(s0=3.0, T=1.5, b=2.0), SimpleNamespace(s0=5.0, T=1.5, b=2.0)
    obs = _obs([10.0, 20.0, 20.0], [30.0, 30.0])
    obs.ahead_speed, obs.ahead_dist, obs.ahead_length = (
        np.array([20.0, 0.0]),
        np.array([20.0, 45.0]),
        np.array([5.0, 5.0]),
    )
    of = lambda k: head if k == 0 else drv  # noqa: E731
    to_far2 = float(obs.pos[0]) + 45.0 - float(obs.pos[2])
    assert ref.cap_ahead(obs, 2, 1.0, drv, 0.5, to_far2, of) == pytest.approx(-1 + math.sqrt(173))
    assert ref.cap_ahead(obs, 2, 1.0, drv, 0.5, to_far2 - 1e-6, of) == pytest.approx(-1 + math.sqrt(213))
    to_head = float(obs.pos[0] - obs.pos[2])
    assert ref.cap_ahead(obs, 2, 1.0, drv, 0.5, to_head, of) == pytest.approx(-1 + math.sqrt(213))
    assert ref.cap_ahead(obs, 2, 1.0, drv, 0.5, to_head - 1e-6, of) == pytest.approx(-1 + math.sqrt(457))


def test_traffic_gap_over_two_v2v_vehicles_and_exact_reach() -> None:
    """Chain head, 1 (gap 30), CAV 2 (gap 20), 3 (gap 40); V2V fronts 20 and 45 m ahead of
    the head's, length 5: their gaps 15 and 20. A reach exactly at a front bumper counts."""
    from koopsumo.control.adapkooppc.reference import traffic_gap

    obs = _obs([20.0, 20.0, 20.0, 20.0], [30.0, 20.0, 40.0])
    obs.ahead_speed, obs.ahead_dist, obs.ahead_length = (
        np.array([20.0, 20.0]),
        np.array([20.0, 45.0]),
        np.array([5.0, 5.0]),
    )
    to_far2 = float(obs.pos[0]) + 45.0 - float(obs.pos[2])
    assert traffic_gap(obs, 2, to_far2) == pytest.approx((30.0 + 40.0 + 15.0 + 20.0) / 4)
    assert traffic_gap(obs, 2, to_far2 - 1e-6) == pytest.approx((30.0 + 40.0 + 15.0) / 3)
    to_1 = float(obs.pos[1] - obs.pos[2])
    assert traffic_gap(obs, 2, to_1) == pytest.approx(35.0)  # 1 and 3; no V2V one
    assert traffic_gap(obs, 2, to_1 - 1e-6) == pytest.approx(40.0)
    assert traffic_gap(obs, 3, 1000.0) == pytest.approx((30.0 + 20.0 + 15.0 + 20.0) / 4)  # the last one's view


def test_the_reference_passes_each_vehicles_driver_to_the_cap() -> None:
    """No anchor: the reference is min(v_eq, cap); v_eq starts at the mean speed ahead,
    (2 + 20) / 2 = 11, above the cap against the head at 2 m/s. Vehicle 1's driver keeps
    a larger standstill gap (s0 12 m), so it closes up less and the cap is lower than with
    the CAV's own driver in its place: the reference must use vehicle 1's."""
    ref = _ref(tau=30.0, gap_gain=0.0, ahead=150.0)
    obs = _obs([2.0, 20.0, 20.0], [20.0, 20.0])
    big = dataclasses.replace(P_CAR, s0=12.0)
    of = lambda k: big if k == 1 else P_CAR  # noqa: E731
    b = ref.cfg.brake_share * float(P_CAR.b)
    got = float(ref(obs, np.array([2]), [P_CAR], of)[0])
    own = ref.cap_ahead(obs, 2, b, P_CAR, ref.cfg.cap_frac, 150.0)
    assert got == pytest.approx(ref.cap_ahead(obs, 2, b, P_CAR, ref.cfg.cap_frac, 150.0, of)) and got < 11.0
    assert got < own - 0.3  # 8.62 against 9.16 m/s
