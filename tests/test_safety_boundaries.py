"""The safety filter's branch boundaries, each from both sides, from hand derivations.

Filter parameters: b_safe 4, min_gap 2, reaction 0.12, a_max 6, a_min -8; dt 0.1 s.
Safe speed (module doc): v_safe = -b tau + sqrt(b^2 tau^2 + v_l^2 + 2 b (h' - min_gap)),
h' = h + dt (v_l - v); here b tau = 0.48, b^2 tau^2 = 0.2304.
"""

from __future__ import annotations

import math

import pytest

from koopsumo.control.safety import SafetyFilter

DT, E = 0.1, 1e-3
FREE = math.inf  # no leader


def f() -> SafetyFilter:
    return SafetyFilter(b_safe=4.0, min_gap=2.0, reaction=0.12, a_max=6.0, a_min=-8.0)


def kind(v_cmd, v=20.0, gap=FREE, v_l=20.0, v_top=math.inf):
    return f().filter_kind(v_cmd, v, gap, v_l, DT, v_top)


def test_acceleration_bound_both_sides():  # v + a_max dt = 20.6
    assert kind(20.6 - E) == (pytest.approx(20.6 - E), None)
    assert kind(20.6 + E) == (pytest.approx(20.6), "accel_cap")


def test_braking_bound_both_sides():  # v + a_min dt = 19.2
    assert kind(19.2 + E) == (pytest.approx(19.2 + E), None)
    assert kind(19.2 - E) == (pytest.approx(19.2), "braking_cap")


def test_speed_cap_both_sides():
    assert kind(20.3 - E, v_top=20.3) == (pytest.approx(20.3 - E), None)
    assert kind(20.3 + E, v_top=20.3) == (pytest.approx(20.3), "speed_cap")


def test_the_change_threshold_both_sides():  # a change <= 1e-6 m/s is no intervention
    assert kind(20.6 + 5e-7) == (pytest.approx(20.6), None)
    assert kind(20.6 + 2e-6) == (pytest.approx(20.6), "accel_cap")


# h = 2 + ((20.2 + 0.48)^2 - 0.2304 - 20^2) / 8 = 2 + 27.432 / 8 = 5.429 gives v_safe = 20.2
H_20_2 = 5.429


def test_safe_speed_by_hand():
    assert f().safe_speed(H_20_2, 20.0, 20.0, DT) == pytest.approx(20.2, abs=1e-9)
    assert f().safe_speed(FREE, 20.0, 20.0, DT) == math.inf
    # h' - min_gap so negative that the root's argument is <= 0: standstill
    assert f().safe_speed(0.0, 0.0, 20.0, DT) == 0.0


def test_gap_cap_both_sides():
    assert kind(20.2 - E, gap=H_20_2) == (pytest.approx(20.2 - E), None)
    assert kind(20.2 + E, gap=H_20_2) == (pytest.approx(20.2), "gap_cap")


# v_safe = v_brake = 19.2: h = 2 + (19.68^2 - 400.2304) / 8 = 2 - 1.616 = 0.384
def test_gap_cap_against_braking_cap_both_sides():
    out, k = kind(20.0, gap=0.384 + 0.01)  # v_safe just above 19.2: reachable, the gap cap
    assert k == "gap_cap" and 19.2 < out < 19.25
    # just below: braking at a_min is enough (h' 0.414 + leader's stop 50 - own stop 25.344 > 0.5)
    assert kind(20.0, gap=0.384 - 0.01) == (pytest.approx(19.2), "braking_cap")


# stopped leader, v 20, v_next = v_brake 19.2: h' = h - 1.96, own stop 19.2*0.12 + 19.2^2/16 = 25.344;
# unavoidable when h - 1.96 - 25.344 < 0.5, i.e. h < 27.804
def test_emergency_against_braking_cap_both_sides():
    assert kind(20.0, gap=27.804 + 0.01, v_l=0.0) == (pytest.approx(19.2), "braking_cap")
    out, k = kind(20.0, gap=27.804 - 0.01, v_l=0.0)
    v_safe = -0.48 + math.sqrt(0.2304 + 8.0 * (27.794 - 2.0 - 2.0))  # h' = 27.794 - 2
    assert k == "emergency" and out == pytest.approx(v_safe)


def test_standstill_clip_both_sides():  # v 0.5: braking bound -0.3
    assert kind(0.0, v=0.5) == (0.0, None)
    assert kind(-0.1, v=0.5) == (0.0, "standstill_clip")


def test_nonfinite_falls_back_to_min_of_speed_and_safe_speed_within_the_braking_bound():
    assert kind(math.nan) == (20.0, "nonfinite")  # no leader: hold
    # h = min_gap: v_safe = -0.48 + sqrt(0.2304 + 400) = 19.5257, above the braking bound 19.2
    assert kind(math.nan, gap=2.0) == (pytest.approx(-0.48 + math.sqrt(400.2304)), "nonfinite")
    assert kind(math.nan, gap=0.384 - 0.01) == (pytest.approx(19.2), "nonfinite")  # not below a_min
