"""Metric functions against trajectories whose answers are worked out by hand.

Each expected value below is derived in the comment next to it, not measured from the
code under test, and each case is built so that a plausible wrong formula (max for min,
a median for a max, a sample std for the population std, the head included or not, a
wrong time cut, counting braking steps instead of onsets) gives a different number.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from koopsumo.metrics import EMERGENCY_DECEL, HARD_DECEL, timing_summary, trajectory_metrics


def table(rows: list[tuple]) -> pd.DataFrame:
    cols = ["t", "id", "role", "speed", "accel", "gap", "leader_speed"]
    return pd.DataFrame(rows, columns=cols)


def two_followers() -> pd.DataFrame:
    """Head 'h' at 30 m/s; follower 'a' (cav) at 10, follower 'b' (hdv) at 20, t = 0, 1, 2."""
    rows = []
    for t in (0.0, 1.0, 2.0):
        rows.append((t, "h", "head", 30.0, 0.0, math.nan, math.nan))
        rows.append((t, "a", "cav", 10.0, 1.0, 40.0, 30.0))
        rows.append((t, "b", "hdv", 20.0, -2.0, 20.0, 10.0))
    return table(rows)


def test_pooled_speed_and_gap_std_exclude_the_head() -> None:
    m = trajectory_metrics(two_followers())
    # pooled over followers: three 10s and three 20s -> mean 15, population std 5
    assert m["v_std"] == pytest.approx(5.0, abs=1e-12)
    # gaps: three 40s and three 20s -> std 10 (the head's NaN gap is not part of it)
    assert m["h_std"] == pytest.approx(10.0, abs=1e-12)
    # mean speed of the followers only: 15 (with the head it would be 20)
    assert m["mean_speed"] == pytest.approx(15.0, abs=1e-12)


def test_per_vehicle_std_is_head_first_and_population_std() -> None:
    rows = []
    for t, vh, va in ((0.0, 20.0, 10.0), (1.0, 22.0, 14.0), (2.0, 24.0, 12.0), (3.0, 26.0, 16.0)):
        rows.append((t, "h", "head", vh, 0.0, math.nan, math.nan))
        rows.append((t, "a", "hdv", va, 0.0, 30.0, vh))
    m = trajectory_metrics(table(rows))
    # head 20, 22, 24, 26: mean 23, deviations ±1, ±3 -> var (1+9+1+9)/4 = 5
    # follower 10, 14, 12, 16: mean 13, deviations -3, 1, -1, 3 -> var 5 as well
    assert m["vehicle_order"] == ["h", "a"]
    assert m["v_std_per_vehicle"] == pytest.approx([math.sqrt(5.0), math.sqrt(5.0)], abs=1e-12)
    # the sample std (ddof 1) would be sqrt(20/3) = 2.582: must not be that
    assert m["v_std"] == pytest.approx(math.sqrt(5.0), abs=1e-12)


def test_disturbance_start_cuts_the_std_but_not_the_safety_extremes() -> None:
    rows = []
    for t, v, a, gap in ((0.0, 5.0, -8.0, 2.0), (1.0, 10.0, 0.0, 30.0), (2.0, 14.0, 0.0, 30.0)):
        rows.append((t, "h", "head", 20.0, 0.0, math.nan, math.nan))
        rows.append((t, "a", "hdv", v, a, gap, 20.0))
    m = trajectory_metrics(table(rows), t_disturbance=1.0)
    # from t = 1: speeds 10 and 14 -> std 2 (with t = 0 included it would be 3.68)
    assert m["v_std"] == pytest.approx(2.0, abs=1e-12)
    assert m["h_std"] == pytest.approx(0.0, abs=1e-12)
    # the whole run counts for min gap and max |a| (the 2 m and -8 m/s^2 at t = 0)
    assert m["min_gap"] == pytest.approx(2.0)
    assert m["max_abs_accel"] == pytest.approx(8.0)


def test_extremes_are_extremes() -> None:
    rows = []
    for t, a, gap in ((0.0, -3.0, 10.0), (1.0, 2.0, 3.0), (2.0, 5.0, 7.0), (3.0, 1.0, 9.0)):
        rows.append((t, "h", "head", 20.0, -9.9, math.nan, math.nan))  # the head's accel is ignored
        rows.append((t, "a", "hdv", 20.0, a, gap, 20.0))
    m = trajectory_metrics(table(rows))
    assert m["max_abs_accel"] == pytest.approx(5.0)  # median of |a| would be 2.5
    assert m["min_gap"] == pytest.approx(3.0)  # max would be 10, median 8


def test_min_ttc_only_where_closing_in() -> None:
    rows = [
        (0.0, "h", "head", 20.0, 0.0, math.nan, math.nan),
        (0.0, "a", "hdv", 22.0, 0.0, 10.0, 20.0),  # closing at 2 m/s, gap 10 -> TTC 5 s
        (0.0, "b", "hdv", 23.0, 0.0, 3.0, 22.0),  # closing at 1 m/s, gap 3 -> TTC 3 s
        (0.0, "c", "hdv", 10.0, 0.0, 1.0, 23.0),  # opening: no TTC (gap/closing would be < 0)
    ]
    m = trajectory_metrics(table(rows))
    assert m["min_ttc"] == pytest.approx(3.0)


def test_min_ttc_is_none_when_nobody_closes_in() -> None:
    m = trajectory_metrics(two_followers())  # a: 10 behind 30, b: 20 behind 10 -> b closes!
    # b closes at 10 m/s with a gap of 20 m -> 2 s
    assert m["min_ttc"] == pytest.approx(2.0)
    rows = [(0.0, "h", "head", 20.0, 0.0, math.nan, math.nan), (0.0, "a", "hdv", 15.0, 0.0, 10.0, 20.0)]
    assert trajectory_metrics(table(rows))["min_ttc"] is None
    # closing in, but no gap known (no leader in range): no TTC, and no NaN in metrics.json
    rows = [(0.0, "h", "head", 20.0, 0.0, math.nan, math.nan), (0.0, "a", "hdv", 25.0, 0.0, math.nan, 20.0)]
    assert trajectory_metrics(table(rows))["min_ttc"] is None


def test_braking_counts_onsets_per_vehicle_and_cav() -> None:
    e, h = EMERGENCY_DECEL, HARD_DECEL
    assert (e, h) == (9.0, 6.0)
    seq_a = [-10.0, -10.0, 0.0, -9.0, -7.0, -8.5]  # cav: emergency (<= -9) onsets at steps 0
    #   and 3 -> 2 (-9.0 exactly is SUMO's emergencyDecel: it counts; -8.5 does not);
    #   hard (<= -6): steps 0-1 one run, 3-5 one run -> 2
    seq_b = [-6.5, 0.0, -6.0, -6.0, 0.0, -5.5]  # hdv: no emergency; hard onsets at 0 and 2
    #   -> 2 (-5.5 is not hard)
    rows = []
    for k in range(6):
        rows.append((float(k), "h", "head", 20.0, -12.0, math.nan, math.nan))  # head never counts
        rows.append((float(k), "a", "cav", 20.0, seq_a[k], 30.0, 20.0))
        rows.append((float(k), "b", "hdv", 20.0, seq_b[k], 30.0, 20.0))
    m = trajectory_metrics(table(rows))
    assert m["emergency_brakes"] == 2 and m["emergency_brakes_cav"] == 2
    assert m["hard_brakes"] == 4 and m["hard_brakes_cav"] == 2


def test_onsets_do_not_run_across_vehicles() -> None:
    # 'a' brakes hard in its last step and 'b' in its first: two onsets, not one run
    rows = [(0.0, "h", "head", 20.0, 0.0, math.nan, math.nan), (1.0, "h", "head", 20.0, 0.0, math.nan, math.nan)]
    rows += [(0.0, "a", "hdv", 20.0, 0.0, 30.0, 20.0), (1.0, "a", "hdv", 20.0, -7.0, 30.0, 20.0)]
    rows += [(0.0, "b", "hdv", 20.0, -7.0, 30.0, 20.0), (1.0, "b", "hdv", 20.0, 0.0, 30.0, 20.0)]
    assert trajectory_metrics(table(rows))["hard_brakes"] == 2


def test_timing_summary_median_and_p99() -> None:
    vals = np.arange(1.0, 101.0)  # 1..100
    df = pd.DataFrame({"encode_ms": vals, "assemble_ms": vals * 2, "solve_ms": vals, "total_ms": vals})
    s = timing_summary(df)
    # median of 1..100 = 50.5; numpy's linear 99th percentile = 1 + 0.99 * 99 = 99.01
    assert s["encode"] == {"median": pytest.approx(50.5), "p99": pytest.approx(99.01)}
    assert s["assemble"]["median"] == pytest.approx(101.0)


def test_timing_summary_ignores_nonfinite_and_missing_columns() -> None:
    df = pd.DataFrame({"total_ms": [1.0, np.nan, 3.0, np.inf, 5.0]})
    s = timing_summary(df)
    assert s["total"]["median"] == pytest.approx(3.0)  # of 1, 3, 5
    assert s["encode"] == {"median": 0.0, "p99": 0.0}


def test_samples_at_the_disturbance_start_count_and_earlier_ones_do_not() -> None:
    rows = []
    for t, v in ((0.5, 100.0), (1.0, 10.0), (2.0, 14.0)):
        rows.append((t, "h", "head", 20.0, 0.0, math.nan, math.nan))
        rows.append((t, "a", "hdv", v, 0.0, 30.0, 20.0))
    m = trajectory_metrics(table(rows), t_disturbance=1.0)
    # t = 1.0 counts (10, 14 -> std 2); t = 0.5 does not (else std 41.5)
    assert m["v_std"] == pytest.approx(2.0, abs=1e-12)
    assert m["v_std_per_vehicle"][1] == pytest.approx(2.0, abs=1e-12)


def test_vehicle_gone_before_the_disturbance_has_nan_std() -> None:
    rows = [(0.0, "h", "head", 20.0, 0.0, math.nan, math.nan), (0.0, "x", "hdv", 20.0, 0.0, 30.0, 20.0)]
    for t in (1.0, 2.0):
        rows.append((t, "h", "head", 20.0 + t, 0.0, math.nan, math.nan))
    m = trajectory_metrics(table(rows), t_disturbance=1.0)
    assert m["vehicle_order"] == ["h", "x"]
    assert m["v_std_per_vehicle"][0] == pytest.approx(0.5)  # 21, 22
    assert math.isnan(m["v_std_per_vehicle"][1])


def test_empty_table_gives_none_not_nan() -> None:
    m = trajectory_metrics(table([]))
    for key in ("v_std", "h_std", "max_abs_accel", "min_gap", "min_ttc", "mean_speed"):
        assert m[key] is None, key
    assert m["v_std_per_vehicle"] == [] and m["emergency_brakes"] == 0 and m["hard_brakes"] == 0


def test_timing_summary_has_the_four_phases() -> None:
    s = timing_summary(pd.DataFrame({"solve_ms": [2.0, 4.0]}))
    assert set(s) == {"encode", "assemble", "solve", "total"}
    assert s["solve"]["median"] == pytest.approx(3.0)
    assert s["total"] == {"median": 0.0, "p99": 0.0}
