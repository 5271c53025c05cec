"""The MPCs' operating envelope (issue #13): spacing bounds by speed, leader prediction,
stall counting, the safety filter's braking bound and intervention kinds, and full
stops with restarts in SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from koopsumo.config import CAR, TRUCK, scenario_from_dict
from koopsumo.control.envelope import SpacingPolicy, StallMonitor, predict_leader, safe_gap
from koopsumo.control.safety import SafetyFilter
from koopsumo.errors import ConfigError
from koopsumo.idm import equilibrium_gap
from koopsumo.runtime import run_scenario


@pytest.mark.parametrize("idm", [CAR, TRUCK])
def test_speed_bounds_contain_the_idm_equilibrium_at_every_speed(idm) -> None:
    pol = SpacingPolicy()
    lines = pol.lines([idm])
    for v in np.linspace(0.0, 0.95 * idm.v0, 40):
        lo, hi = pol.bounds_at(lines, np.array([v]))
        assert lo[0] < equilibrium_gap(idm, v) < hi[0], v
    assert pol.bounds_at(lines, np.array([0.0]))[0][0] >= pol.floor


def test_paper_preset_is_the_fixed_20_150() -> None:
    pol = SpacingPolicy(preset="paper")
    lo, hi = pol.bounds_at(pol.lines([CAR, TRUCK]), np.array([0.0, 30.0]))
    assert lo.tolist() == [20.0, 20.0] and hi.tolist() == [150.0, 150.0]


def test_leader_prediction() -> None:
    held = predict_leader(np.array([10.0]), np.array([-3.0]), 5, 0.12, 0.0)
    assert np.all(held == 10.0)
    p = predict_leader(np.array([10.0, 1.0]), np.array([-3.0, -3.0]), 200, 0.12, 2.0)
    assert p[0, 0] == 10.0 and np.all(np.diff(p[0]) < 0)
    assert p[0, -1] == pytest.approx(10.0 - 3.0 * 2.0, abs=0.01)  # -> v + a tau
    assert p.min() == 0.0  # never below standstill


def test_safe_gap_is_the_filters_condition() -> None:
    f = SafetyFilter(b_safe=4.0, min_gap=2.0, reaction=0.12)
    v, vl = 20.0, 12.0
    h = float(safe_gap(np.array([v]), np.array([vl]), 4.0, 0.12, 2.0)[0])
    # at that gap (predicted one step ahead) the filter's safe speed is exactly v
    assert f.safe_speed(h - 0.12 * (vl - v), vl, v, 0.12) == pytest.approx(v, rel=1e-9)


def test_stall_counting() -> None:
    m = StallMonitor(0.12, stall_s=3.0)
    for _ in range(40):  # 4.8 s stopped while the leader drives away
        m.update(["c"], np.array([0.0]), np.array([5.0]), np.array([20.0]), np.array([4.0]))
    assert m.summary()["stalls"] == 1 and m.summary()["stall_time_s"] > 1.0
    q = StallMonitor(0.12)
    for _ in range(100):  # queued behind a stopped leader: not a stall
        q.update(["c"], np.array([0.0]), np.array([0.0]), np.array([5.0]), np.array([4.0]))
    assert q.summary()["stalls"] == 0


def test_filter_respects_its_braking_bound_unless_a_collision_is_unavoidable() -> None:
    f = SafetyFilter(b_safe=4.0, min_gap=2.0, reaction=0.12, a_min=-8.0)
    # leader 60 m ahead braked to 5 m/s while we do 25: the safe speed is below one
    # step at -8, but braking at -8 avoids the collision: cap at the bound
    v_out, kind = f.filter_kind(25.0, 25.0, 60.0, 5.0, 0.12)
    assert kind == "braking_cap" and v_out == pytest.approx(25.0 - 8.0 * 0.12)
    # 3 m behind a stopped leader at 20 m/s: unavoidable, the filter brakes harder
    v_out, kind = f.filter_kind(20.0, 20.0, 3.0, 0.0, 0.12)
    assert kind == "emergency" and v_out < 20.0 - 8.0 * 0.12
    # a harmless negative command at standstill
    v_out, kind = f.filter_kind(-0.01, 0.0, 10.0, 0.0, 0.12)
    assert kind == "standstill_clip" and v_out == 0.0
    # closing slowly: a plain gap cap within the bound
    v_out, kind = f.filter_kind(15.5, 15.0, 10.0, 13.0, 0.12)
    assert kind == "gap_cap" and 15.0 - 0.96 <= v_out < 15.5
    s = f.summary()
    assert s["safety_interventions"] == 4
    assert (s["safety_braking_cap"], s["safety_emergency"], s["safety_standstill_clip"], s["safety_gap_cap"]) == (
        1,
        1,
        1,
        1,
    )


def _stop_and_go(ctl: str, preset: str, tmp_path) -> dict:
    sc = scenario_from_dict(
        {
            "name": f"stop_{ctl}_{preset}",
            "seed": 3,
            "duration": 70,
            "initial_speed": 12,
            "vehicles": {
                "order": [{"role": "cav"}, {"role": "hdv"}, {"role": "hdv"}, {"role": "cav"}, {"role": "hdv"}]
            },
            "head": {"type": "brake", "v0": 12, "depth": 12, "t_start": 5, "decel": 2.5, "duration": 12, "accel": 1.0},
            "controller": {"type": ctl, "params": {"preset": preset}},
            "outputs": {"plots": False, "fcd": False, "parquet": False},
        }
    )
    return run_scenario(sc, tmp_path / f"{ctl}_{preset}", progress=False)


@pytest.mark.parametrize("ctl", ["basic_mpc", "lti_mpc", "adapkooppc"])
def test_mpcs_stop_behind_a_stopped_leader_and_restart(ctl, tmp_path) -> None:
    """Full stop for 12 s, then the head drives away: no stall, no collision, no QP
    failure, the CAVs end up moving again and braking stays within the filter's bound."""
    m = _stop_and_go(ctl, "default", tmp_path)
    assert m["collisions"] == 0 and not m["partial"]
    assert m["stalls"] == 0
    assert m["solver_failures"] <= 0.01 * m["steps"]
    assert m["safety_emergency"] == 0
    assert m["min_gap"] > 2.0
    assert m["mean_speed"] > 4.0  # the platoon did not stay parked


def test_lti_mpc_paper_preset_is_infeasible_at_standstill(tmp_path) -> None:
    """The paper's hard 20-150 m bounds cannot hold behind a stopped leader: what the
    default (soft, speed-aware) bounds fix."""
    m = _stop_and_go("lti_mpc", "paper", tmp_path)
    assert m["solver_failures"] > 0.05 * m["steps"]
    assert math.isfinite(m["v_std"])


def test_adapkooppc_removed_gap_term_is_refused_by_name() -> None:
    """weights.q_cav_h and reference.gap (no preset used them) are refused, nested or flat."""
    from koopsumo.control.adapkooppc.settings import parse_params

    for params, key in (
        ({"weights": {"q_cav_h": 2.0}}, "weights.q_cav_h"),
        ({"q_cav_h": 2.0}, "q_cav_h"),
        ({"reference": {"gap": "speed"}}, "reference.gap"),
        ({"gap_ref": "speed"}, "gap_ref"),
    ):
        with pytest.raises(ConfigError, match=rf"^controller\.params\.{key}: removed in 0\.6: .*; remove the key$"):
            parse_params(params)


@pytest.mark.parametrize("name", ["adapkooppc", "basic_mpc"])
def test_cav_acceleration_bound_is_its_own_accel(small_yaml, name) -> None:
    """bounds.a_max auto (default): a CAV far behind a fast leader plans no more than its
    own vType's accel (small.yaml's car: 1.13 m/s^2), where the paper's 6 m/s^2 plans more."""
    from test_controller_contract import equilibrium_observation

    from koopsumo.config import load_scenario
    from koopsumo.control.registry import make_controller

    sc = load_scenario(small_yaml)
    accel = {}
    for label, params in (("auto", {}), ("paper6", {"bounds": {"a_max": 6.0}})):
        obs = equilibrium_observation(sc, v=15.0)
        obs.speed[0] = 25.0  # the head drives away (its last seconds too: basic_mpc's reference)
        obs.history[0, :, 0] = 25.0
        obs.speed_history[0, :] = 25.0
        obs.gap[1] += 60.0
        obs.history[1, :, 1] += 60.0
        ctl = make_controller(name, params, sc)
        ctl.reset(obs)
        accel[label] = (ctl.act(obs)["cav_1"] - obs.speed[1]) / obs.dt
        for _ in range(8):  # a few steps on, so the jerk bound is no longer what limits
            obs.accel[1] = accel[label]
            obs.speed[1] += obs.dt * accel[label]
            accel[label] = (ctl.act(obs)["cav_1"] - obs.speed[1]) / obs.dt
    a_car = float(sc.vtypes.car.a)
    assert accel["auto"] <= a_car + 0.05, accel
    assert accel["paper6"] > a_car + 0.3, accel
