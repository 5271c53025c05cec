"""adapkooppc's reference speed (koopsumo/control/adapkooppc/reference.py): the paper's
window mean, the attenuated follow about a slow mean, the gap anchor and the closing cap."""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.config import CAR, TRUCK
from koopsumo.control.adapkooppc.reference import ReferenceSpeed
from koopsumo.control.adapkooppc.settings import parse_params
from koopsumo.control.envelope import SpacingPolicy
from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation

DT = 0.12


def _obs(v_leader: float, gap: float, hist: np.ndarray | None = None) -> Observation:
    """A leader and one CAV at 20 m/s; the leader's last speeds ``hist``."""
    H = 31
    sh = np.full((2, H), 20.0)
    sh[0] = v_leader if hist is None else hist
    return Observation(
        t=10.0,
        dt=DT,
        ids=["head", "cav_1"],
        is_cav=np.array([False, True]),
        vtype=["car", "car"],
        length=np.array([4.24, 4.24]),
        pos=np.array([0.0, -gap - 4.24]),
        speed=np.array([v_leader, 20.0]),
        accel=np.zeros(2),
        gap=np.array([np.nan, gap]),
        dv=np.zeros(2),
        history=np.zeros((2, H, 5)),
        speed_history=sh,
    )


def _ref(**params: float) -> ReferenceSpeed:
    cfg = parse_params(params).model_dump()
    pol = SpacingPolicy()
    lines = {t: pol.lines([p])[0] for t, p in (("car", CAR), ("truck", TRUCK))}
    return ReferenceSpeed(cfg, DT, int(cfg["horizon"]), {"car": CAR, "truck": TRUCK}, lines)


def test_paper_preset_is_the_leaders_mean_speed_over_the_horizon() -> None:
    hist = np.linspace(10.0, 20.0, 31)
    ref = _ref(preset="paper")
    assert ref(_obs(20.0, 40.0, hist), np.array([1]))[0] == pytest.approx(hist[-10:].mean())


def test_follow_factor_passes_on_only_part_of_a_deviation_from_the_slow_mean() -> None:
    """After a long steady 20 m/s, a leader at 26 m/s: the reference moves by about
    v_ref_follow x 6 m/s (the slow mean has hardly moved)."""
    gap = equilibrium_gap(CAR, 20.0)
    for beta in (1.0, 0.5, 0.0):
        ref = _ref(v_ref_tau=30.0, v_ref_follow=beta, v_ref_gap_gain=0.0, v_ref_brake=0.0)
        for _ in range(200):
            ref(_obs(20.0, gap), np.array([1]))
        r = ref(_obs(26.0, gap, np.full(31, 26.0)), np.array([1]))[0]
        assert r == pytest.approx(20.0 + beta * 6.0, abs=0.05)


def test_gap_anchor_raises_the_reference_with_the_gap_and_is_clipped() -> None:
    eq = equilibrium_gap(CAR, 20.0)
    out = []
    for gap in (eq, eq + 10.0, eq + 500.0):
        ref = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_gap_gain=0.05, v_ref_gap_clip=2.0)
        out.append(ref(_obs(20.0, gap), np.array([1]))[0])
    assert out[0] == pytest.approx(20.0, abs=0.05)
    assert out[1] == pytest.approx(20.5, abs=0.05)
    assert out[2] == pytest.approx(22.0, abs=1e-9)


def test_closing_cap_brings_the_reference_down_behind_a_slow_leader() -> None:
    """Smoothed reference near 20 m/s, leader at 5 m/s, 25 m ahead: capped to the speed
    from which braking at v_ref_brake keeps the lower spacing bound."""
    free = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_brake=0.0)
    capped = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_brake=2.0, v_ref_cap_frac=0.0)
    for ref in (free, capped):
        for _ in range(100):
            ref(_obs(20.0, 40.0), np.array([1]))
    o = _obs(5.0, 25.0, np.full(31, 5.0))
    r_free, r_cap = free(o, np.array([1]))[0], capped(o, np.array([1]))[0]
    lo0, lo_t = SpacingPolicy().lines([CAR])[0, :2]
    v = r_cap
    assert r_free > 12.0
    assert v < r_free
    assert 25.0 - lo0 == pytest.approx(lo_t * v + (v * v - 25.0) / (2 * 2.0), abs=1e-6)


def test_paper_preset_keeps_table_3_weights_and_the_window_reference() -> None:
    """The new defaults are not the paper's; ``preset: paper`` restores Table 3."""
    d, p = parse_params({}), parse_params({"preset": "paper"})
    assert (p.q_cav_v, p.q_hdv_dv, p.r_u, p.horizon, p.v_ref_tau) == (10.0, 20.0, 2.0, 10, 0.0)
    assert (d.q_hdv_dv, d.r_u, d.v_ref_tau) != (p.q_hdv_dv, p.r_u, p.v_ref_tau)
    # the paper holds its reference over the horizon and gives OSQP 4000 iterations
    assert (p.v_ref_ramp_decel, p.v_ref_ramp_accel, p.max_iter) == (0.0, 0.0, 4000)
    ref = _ref(preset="paper")
    assert np.all(ref.horizon(np.array([16.0]), np.array([20.0]), np.array([-1.0])) == 16.0)


def test_cap_fraction_moves_the_closing_floor_to_the_idm_desired_gap() -> None:
    """v_ref_cap_frac 1: the cap keeps the gap above s0 + T v (not the lower spacing
    bound); 0.5 lies in between, so the reference behind a slow leader drops in that order."""
    o = _obs(5.0, 25.0, np.full(31, 5.0))
    caps = []
    for kappa in (0.0, 0.5, 1.0):
        ref = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_brake=2.0, v_ref_cap_frac=kappa)
        for _ in range(100):
            ref(_obs(20.0, 40.0), np.array([1]))
        caps.append(ref(o, np.array([1]))[0])
    assert caps[0] > caps[1] > caps[2] > 0.0
    v = caps[2]
    assert 25.0 - CAR.s0 == pytest.approx(CAR.T * v + (v * v - 25.0) / (2 * 2.0), abs=1e-6)


def test_windup_relaxes_the_slow_mean_only_while_the_cap_binds() -> None:
    """Behind a leader that dropped from 20 to 5 m/s, 25 m ahead, the cap binds: with
    v_ref_windup_tau the slow mean falls towards 5 m/s until the reference is under the
    cap, without it it keeps most of its lead; far behind (no cap) both keep it."""
    ema = {}
    for tw, gap in ((0.0, 25.0), (3.0, 25.0), (3.0, 400.0)):
        ref = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_brake=2.0, v_ref_windup_tau=tw, v_ref_windup_below=0.0)
        for _ in range(100):
            ref(_obs(20.0, 40.0), np.array([1]))
        for _ in range(50):  # 6 s
            ref(_obs(5.0, gap, np.full(31, 5.0)), np.array([1]))
        ema[tw, gap] = ref._ema["cav_1"]
    assert ema[0.0, 25.0] > 15.0
    assert ema[3.0, 400.0] == pytest.approx(ema[0.0, 25.0])
    assert ema[3.0, 25.0] < ema[0.0, 25.0] - 4.0


def test_ramp_limits_how_fast_the_reference_leaves_the_cavs_speed() -> None:
    """Off (0): the reference is held over the horizon. With a ramp, a reference
    4 m/s under the CAV's speed is reached at no more than v_ref_ramp_decel, one above
    it at no more than v_ref_ramp_accel; a reference within reach is unchanged."""
    N = 10
    flat = _ref(v_ref_ramp_decel=0.0, v_ref_ramp_accel=0.0).horizon(np.array([16.0, 24.0]), np.array([20.0, 20.0]))
    assert flat.shape == (N, 2) and np.all(flat[:, 0] == 16.0) and np.all(flat[:, 1] == 24.0)
    ramp = _ref(v_ref_ramp_decel=2.0, v_ref_ramp_accel=1.0).horizon(np.array([16.0, 24.0]), np.array([20.0, 20.0]))
    t = DT * np.arange(1, N + 1)
    assert ramp[:, 0] == pytest.approx(np.maximum(16.0, 20.0 - 2.0 * t))
    assert ramp[:, 1] == pytest.approx(np.minimum(24.0, 20.0 + 1.0 * t))
    near = _ref(v_ref_ramp_decel=2.0, v_ref_ramp_accel=1.0).horizon(np.array([19.9]), np.array([20.0]))
    assert near[:, 0] == pytest.approx(np.maximum(19.9, 20.0 - 2.0 * t))
    assert near[-1, 0] == pytest.approx(19.9)


def test_ramp_lets_the_reference_fall_as_fast_as_a_harder_braking_leader() -> None:
    """Behind a leader braking at 5 m/s^2 the ramp of 2 m/s^2 would make the CAV brake
    late; the reference then falls at the leader's 5. A leader braking more gently, or
    accelerating, leaves the ramp's 2 m/s^2."""
    N, ref = 10, _ref(v_ref_ramp_decel=2.0, v_ref_ramp_accel=1.0)
    t = DT * np.arange(1, N + 1)
    out = ref.horizon(np.array([10.0, 10.0, 10.0]), np.array([20.0, 20.0, 20.0]), np.array([-5.0, -1.0, 0.5]))
    assert out[:, 0] == pytest.approx(np.maximum(10.0, 20.0 - 5.0 * t))
    assert out[:, 1] == pytest.approx(np.maximum(10.0, 20.0 - 2.0 * t))
    assert out[:, 2] == pytest.approx(out[:, 1])


def test_windup_below_relaxes_the_slow_mean_only_behind_a_stopped_leader() -> None:
    """With v_ref_windup_below 1 m/s the slow mean keeps its lead behind a leader that
    slowed to 5 m/s (a wave's trough may follow), and gives it up behind one that stopped
    (nothing left to absorb), both with the cap binding 8 m behind it."""
    ema = {}
    for v_l in (5.0, 0.0):
        ref = _ref(v_ref_tau=30.0, v_ref_follow=0.5, v_ref_brake=2.0, v_ref_windup_tau=3.0, v_ref_windup_below=1.0)
        for _ in range(100):
            ref(_obs(20.0, 40.0), np.array([1]))
        for _ in range(50):  # 6 s
            ref(_obs(v_l, 8.0, np.full(31, v_l)), np.array([1]))
        ema[v_l] = ref._ema["cav_1"]
    assert ema[5.0] > 15.0
    assert ema[0.0] < 6.0
