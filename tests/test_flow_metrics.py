"""Flow metrics (koopsumo/flow_metrics.py) against a table built by hand."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from koopsumo.flow_metrics import flow_metrics


def _table() -> pd.DataFrame:
    rows = []
    # t, id, role, speed, accel, gap, fuel_mg_s
    for t, spd in ((0.0, (9.0, 1.0, 1.0, 1.0)), (1.0, (9.0, 2.0, 4.0, 3.0)), (2.0, (9.0, 4.0, 2.0, 5.0))):
        for vid, role, v in zip(("h", "a", "b", "c"), ("head", "hdv", "cav", "hdv"), spd, strict=True):
            acc = {"b": {0.0: 0.0, 1.0: -3.5, 2.0: -4.0}[t]}.get(vid, 0.0)
            gap = {"h": math.nan, "a": 10.0 + t, "b": 50.0 * t, "c": 20.0 - t}[vid]
            rows.append((t, vid, role, v, acc, gap, 100.0 * v))
    return pd.DataFrame(rows, columns=["t", "id", "role", "speed", "accel", "gap", "fuel_mg_s"])


def test_flow_metrics_by_hand() -> None:
    """From t = 1: speeds a 2, 4; b 4, 2; c 3, 5 (head out): pooled mean 10/3, pooled
    std sqrt(((2-10/3)^2 + ... ) / 6); per-vehicle stds 1, 1, 1; fuel = 100 x speed so
    100 g/km; HDV gaps 11, 12, 19, 18 (the CAV's 50, 100 left out): std sqrt(12.5)."""
    m = flow_metrics(_table(), since=1.0, decel_threshold=3.0)
    sp = [2.0, 4.0, 4.0, 2.0, 3.0, 5.0]
    mean = sum(sp) / 6
    assert m["flow_mean_speed"] == pytest.approx(mean)
    assert m["flow_v_std"] == pytest.approx(math.sqrt(sum((x - mean) ** 2 for x in sp) / 6))
    assert m["flow_v_std_vehicle"] == pytest.approx(1.0)
    assert m["flow_fuel_g_per_vkm"] == pytest.approx(100.0)
    assert m["flow_h_std_hdv"] == pytest.approx(math.sqrt(12.5))
    assert m["cav_min_accel"] == -4.0
    assert m["cav_decel_onsets"] == 1  # -3.5 then -4.0: one onset
    assert flow_metrics(_table(), since=1.0, decel_threshold=3.75)["cav_decel_onsets"] == 1
    assert flow_metrics(_table(), since=1.0, decel_threshold=4.5)["cav_decel_onsets"] == 0
    assert flow_metrics(_table(), since=2.0, decel_threshold=3.0)["cav_decel_onsets"] == 1


def test_flow_metrics_empty() -> None:
    m = flow_metrics(_table().iloc[:0], since=0.0)
    assert m["flow_v_std"] is None and m["cav_decel_onsets"] == 0
    assert flow_metrics(_table(), since=99.0)["flow_mean_speed"] is None
