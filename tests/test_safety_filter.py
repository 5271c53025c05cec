"""Every branch of the safety filter, with expected values worked out by hand.

Filter defaults: b_safe = 4 m/s^2, min_gap = 2 m, reaction tau = 0.12 s, a_max = 6,
a_min = -8 m/s^2, dt = 0.12 s. So one step may change the speed by +0.72 / -0.96 m/s.

The safe speed is checked through what it means, not through its formula: from v_safe,
driving tau seconds and then braking at b must stop within the predicted gap minus the
margin plus the leader's own braking distance at b:
    v_safe * tau + v_safe^2 / (2 b) = (h' - min_gap) + v_l^2 / (2 b),  h' = h + dt (v_l - v).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from koopsumo.control.safety import SafetyFilter

DT = 0.12
B, TAU, MARGIN = 4.0, 0.12, 2.0


def stop_balance(v_safe: float, h: float, v: float, v_l: float) -> float:
    """Left minus right side of the stopping identity above (0 for the right v_safe)."""
    h_next = h + DT * (v_l - v)
    return v_safe * TAU + v_safe**2 / (2 * B) - ((h_next - MARGIN) + v_l**2 / (2 * B))


def test_free_road_acceleration_is_capped_at_a_max() -> None:
    f = SafetyFilter()
    out, kind = f.filter_kind(30.0, 20.0, math.inf, math.nan, DT)
    assert out == pytest.approx(20.72) and kind == "accel_cap"  # 20 + 6 * 0.12


def test_free_road_braking_is_capped_at_a_min() -> None:
    f = SafetyFilter()
    out, kind = f.filter_kind(10.0, 20.0, math.inf, math.nan, DT)
    assert out == pytest.approx(19.04) and kind == "braking_cap"  # 20 - 8 * 0.12


def test_a_command_within_every_bound_is_untouched_and_not_counted() -> None:
    f = SafetyFilter()
    out, kind = f.filter_kind(20.3, 20.0, 60.0, 20.0, DT)
    assert out == 20.3 and kind is None and f.interventions == 0


def test_gap_cap_stops_within_the_predicted_gap() -> None:
    # v = 20, leader 19.5, gap 5: h' = 5 - 0.06 = 4.94; v_safe ~ 19.62 lies between the
    # braking bound 19.04 and the command 20.5, so the command is capped at v_safe.
    f = SafetyFilter()
    out, kind = f.filter_kind(20.5, 20.0, 5.0, 19.5, DT)
    assert kind == "gap_cap"
    assert 19.04 < out < 20.5
    assert stop_balance(out, 5.0, 20.0, 19.5) == pytest.approx(0.0, abs=1e-9)
    # the same current gap without the one-step prediction (h' = h) would give a speed
    # 0.012 m/s higher; the identity with h' = h does not hold
    assert abs(stop_balance(out, 5.0 + DT * (20.0 - 19.5), 20.0, 19.5)) > 1e-3


def test_the_reaction_time_lowers_the_safe_speed() -> None:
    with_tau = SafetyFilter().safe_speed(5.0, 19.5, 20.0, DT)
    no_tau = SafetyFilter(reaction=0.0).safe_speed(5.0, 19.5, 20.0, DT)
    # without reaction: v^2 / 2b = 2.94 + 19.5^2 / 8 -> v = sqrt(404.0) = 20.0998...
    assert no_tau == pytest.approx(math.sqrt(8 * 2.94 + 19.5**2), abs=1e-12)
    assert with_tau < no_tau - 0.4  # tau = 0.12 s costs about b tau = 0.48 m/s here


def test_safe_speed_is_zero_when_even_standing_is_too_close() -> None:
    f = SafetyFilter()
    # gap 1 m (below the 2 m margin) behind a stopped leader: nothing is safe but 0
    assert f.safe_speed(1.0, 0.0, 0.0, DT) == 0.0
    out, kind = f.filter_kind(1.0, 0.0, 1.0, 0.0, DT)
    assert out == 0.0 and kind == "gap_cap"


def test_braking_bound_is_kept_when_a_collision_is_avoidable() -> None:
    # v = 20, leader 18, gap 8: v_safe ~ 18.76 is below the braking bound 19.04; braking at
    # a_min still keeps 23 m to spare against a leader braking at b (stopping distances:
    # ours 19.04 * 0.12 + 19.04^2 / 16 = 24.94 m, the leader's 18^2 / 8 = 40.5 m), so
    # the filter brakes at a_min, not harder
    f = SafetyFilter()
    assert f.safe_speed(8.0, 18.0, 20.0, DT) < 19.04
    out, kind = f.filter_kind(20.0, 20.0, 8.0, 18.0, DT)
    assert out == pytest.approx(19.04) and kind == "braking_cap"
    assert (out - 20.0) / DT == pytest.approx(-8.0)


def test_emergency_only_when_the_braking_bound_cannot_avoid_a_collision() -> None:
    # v = 20, leader 10, gap 10: after a step at a_min the gap is 10 + 0.12 (10 - 19.52)
    # = 8.86 m; our stopping distance 24.94 m against the leader's 12.5 m leaves -3.6 m:
    # unavoidable at a_min, so the filter applies v_safe and calls it an emergency
    f = SafetyFilter()
    out, kind = f.filter_kind(20.0, 20.0, 10.0, 10.0, DT)
    assert kind == "emergency"
    assert stop_balance(out, 10.0, 20.0, 10.0) == pytest.approx(0.0, abs=1e-9)
    assert (out - 20.0) / DT < -8.0
    assert f.summary()["safety_emergency"] == 1 and f.summary()["safety_braking_cap"] == 0


def test_negative_command_at_standstill_is_a_standstill_clip() -> None:
    f = SafetyFilter()
    out, kind = f.filter_kind(-0.3, 0.0, math.inf, math.nan, DT)
    assert out == 0.0 and kind == "standstill_clip"
    assert f.summary()["safety_standstill_clip"] == 1 and f.summary()["safety_gap_cap"] == 0


def test_nonfinite_command_holds_the_speed_when_that_is_safe() -> None:
    f = SafetyFilter()
    for bad in (math.nan, math.inf, -math.inf):
        out, kind = f.filter_kind(bad, 20.0, 60.0, 20.0, DT)
        assert out == 20.0 and kind == "nonfinite"
    assert f.nonfinite == 3 and f.interventions == 3


def test_nonfinite_command_brakes_within_the_bound_when_holding_is_unsafe() -> None:
    f = SafetyFilter()
    out, kind = f.filter_kind(math.nan, 20.0, 8.0, 18.0, DT)  # the avoidable case above
    assert out == pytest.approx(19.04) and kind == "nonfinite"


def test_disabled_filter_passes_commands_but_never_a_negative_speed() -> None:
    f = SafetyFilter(enabled=False)
    assert f.filter_kind(30.0, 20.0, 3.0, 0.0, DT) == (30.0, None)
    assert f.filter_kind(-1.0, 0.0, 3.0, 0.0, DT) == (0.0, None)
    assert f.interventions == 0


def test_filter_many_uses_each_vehicles_own_leader_and_reports_kinds() -> None:
    f = SafetyFilter()
    speed = np.array([19.5, 20.0, 20.0, 20.0])  # head, then three followers
    gap = np.array([np.nan, 5.0, 60.0, 60.0])
    idx = {"a": 1, "b": 2, "c": 3}
    out = f.filter_many({"a": 20.5, "b": 30.0, "c": 20.1}, idx, speed, gap, DT)
    assert stop_balance(out["a"], 5.0, 20.0, 19.5) == pytest.approx(0.0, abs=1e-9)  # leader = head
    assert out["b"] == pytest.approx(20.72) and out["c"] == 20.1
    assert f.last_kinds == {"a": "gap_cap", "b": "accel_cap"}
    s = f.summary()
    assert s["safety_interventions"] == 2 and s["safety_gap_cap"] == 1 and s["safety_accel_cap"] == 1


def test_counts_are_one_kind_per_changed_command() -> None:
    f = SafetyFilter()
    f.filter_kind(30.0, 20.0, math.inf, math.nan, DT)  # accel_cap
    f.filter_kind(10.0, 20.0, math.inf, math.nan, DT)  # braking_cap
    f.filter_kind(20.5, 20.0, 5.0, 19.5, DT)  # gap_cap
    f.filter_kind(20.3, 20.0, 60.0, 20.0, DT)  # untouched
    s = f.summary()
    assert s["safety_interventions"] == 3
    assert (s["safety_accel_cap"], s["safety_braking_cap"], s["safety_gap_cap"]) == (1, 1, 1)
    assert s["safety_emergency"] == 0 and s["safety_standstill_clip"] == 0


def test_unavoidable_on_both_sides_of_its_margin() -> None:
    # v = 20 -> 19.04 (a step at a_min), leader at 5 m/s: the gap after the step is
    # h - 0.12 (0.5 (20 + 19.04) - 5) = h - 1.7424; our stopping distance from 19.04 is
    # 19.04 * 0.12 + 19.04^2 / 16 = 24.9424, the leader's 5^2 / 8 = 3.125, so the spare
    # distance is h - 23.5598: below the 0.5 m margin for h = 24.0 (0.44), above for 24.2
    f = SafetyFilter()
    assert f.unavoidable(19.04, 20.0, 24.0, 5.0, DT) is True
    assert f.unavoidable(19.04, 20.0, 24.2, 5.0, DT) is False
    assert f.unavoidable(19.04, 20.0, math.inf, 5.0, DT) is False  # no leader


def test_small_safe_speeds_are_not_rounded() -> None:
    f = SafetyFilter()
    # 2.05 m behind a stopped leader, standing: v_safe from b tau v + v^2/2b = 0.05 -> 0.314
    v = f.safe_speed(2.05, 0.0, 0.0, DT)
    assert 0.3 < v < 0.33 and stop_balance(v, 2.05, 0.0, 0.0) == pytest.approx(0.0, abs=1e-9)
    v = f.safe_speed(2.1, 0.0, 0.0, DT)  # 0.1 m to spare -> 0.535
    assert 0.5 < v < 0.6 and stop_balance(v, 2.1, 0.0, 0.0) == pytest.approx(0.0, abs=1e-9)


def test_small_positive_commands_are_not_clipped() -> None:
    f = SafetyFilter()
    assert f.filter_kind(0.5, 0.3, math.inf, math.nan, DT) == (0.5, None)


def test_a_braking_command_below_zero_stops_at_zero_as_a_braking_cap() -> None:
    # v = 0.5, command -2: the braking bound gives 0.5 - 0.96 = -0.46, then 0; the kind is
    # the braking cap (the first change), not a standstill clip
    f = SafetyFilter()
    out, kind = f.filter_kind(-2.0, 0.5, math.inf, math.nan, DT)
    assert out == 0.0 and kind == "braking_cap"


def test_repeated_interventions_are_all_counted() -> None:
    f = SafetyFilter()
    for _ in range(3):
        f.filter_kind(-0.3, 0.0, math.inf, math.nan, DT)
    assert f.summary()["safety_standstill_clip"] == 3 and f.interventions == 3


def test_summary_names() -> None:
    f = SafetyFilter()
    assert f.last_kinds == {}
    f.filter_kind(math.nan, 20.0, 60.0, 20.0, DT)
    s = f.summary()
    assert set(s) == {
        "safety_interventions",
        "safety_nonfinite_commands",
        "safety_standstill_clip",
        "safety_accel_cap",
        "safety_braking_cap",
        "safety_speed_cap",
        "safety_gap_cap",
        "safety_emergency",
    }
    assert s["safety_nonfinite_commands"] == 1 and s["safety_interventions"] == 1


def test_a_change_below_a_micrometre_per_second_is_no_intervention() -> None:
    f = SafetyFilter()
    v_safe = f.safe_speed(5.0, 19.5, 20.0, DT)
    out, kind = f.filter_kind(v_safe + 1e-7, 20.0, 5.0, 19.5, DT)  # capped by 1e-7 m/s
    assert out == pytest.approx(v_safe) and kind is None and f.interventions == 0


def test_speed_cap_holds_a_command_at_the_vehicles_max_speed() -> None:
    """A command above the vehicle's maxSpeed is cut to it (kind speed_cap), within the
    braking bound; without v_top nothing changes."""
    f = SafetyFilter()
    out, kind = f.filter_kind(25.5, 25.0, 200.0, 25.0, DT, v_top=25.0)
    assert (out, kind) == (25.0, "speed_cap")
    out, kind = f.filter_kind(25.5, 25.0, 200.0, 25.0, DT)
    assert (out, kind) == (25.5, None)
    out, kind = f.filter_kind(30.0, 30.0, 200.0, 30.0, DT, v_top=25.0)  # above it already
    assert out == pytest.approx(30.0 + f.a_min * DT) and kind == "speed_cap"
    assert f.summary()["safety_speed_cap"] == 2


def test_max_speeds_are_the_vehicles_own_from_the_observation() -> None:
    """The pool hands the filter each vehicle's maxSpeed (obs.idm v0); none without idm."""
    from types import SimpleNamespace

    from koopsumo.runtime.pool import max_speeds

    obs = SimpleNamespace(ids=["head", "cav_1"], idm=[{"v0": 35.96}, {"v0": 25.0}])
    assert list(max_speeds(obs)) == [35.96, 25.0]
    assert max_speeds(SimpleNamespace(ids=["head"], idm=[])) is None
    f = SafetyFilter()
    out = f.filter_many(
        {"cav_1": 27.0}, {"head": 0, "cav_1": 1}, np.array([27.0, 26.9]), np.array([np.nan, 80.0]), DT, max_speeds(obs)
    )
    assert out["cav_1"] == pytest.approx(26.9 + f.a_min * DT) and f.last_kinds == {"cav_1": "speed_cap"}


def test_boundaries_of_the_emergency_test_and_the_counting_tolerance() -> None:
    """Exactly EMERGENCY_MARGIN left is not an emergency; a change of exactly 1e-6 m/s
    is not counted."""
    f = SafetyFilter()
    assert not f.unavoidable(0.0, 0.0, 0.5, 0.0, DT)
    assert f.unavoidable(0.0, 0.0, 0.49, 0.0, DT)
    assert f.filter_kind(-1e-6, 0.0, 50.0, 0.0, DT) == (0.0, None)
    assert f.interventions == 0
