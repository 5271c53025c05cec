"""The highway bottleneck scenario (sumo_scenarios/bottleneck): without any scripted
vehicle, the on-ramp merge breaks down and stop-and-go waves run upstream."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from koopsumo.config import load_scenario
from koopsumo.runtime import run_scenario

ROOT = Path(__file__).resolve().parents[1]


def test_waves_form_upstream_of_the_merge_by_themselves(tmp_path):
    sc = load_scenario(
        ROOT / "sumo_scenarios" / "bottleneck" / "bottleneck.yaml", ["outputs.parquet=false", "outputs.plots=false"]
    )
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0 and m["teleports"] == 0
    t = pd.read_csv(tmp_path / "o" / "trajectories.csv", usecols=["t", "lane", "pos", "speed"])
    up = t[t["lane"].str.startswith("up_")]  # the mainline upstream of the ramp nose (1500 m)
    assert up.loc[up["t"] < 100, "speed"].min() > 10  # free flow at first: nothing scripted
    first_stop = {
        x: up.loc[up["pos"].between(x - 50, x + 50) & (up["speed"] < 2), "t"].min() for x in (1450, 1100, 800)
    }
    assert first_stop[1450] < first_stop[1100] < first_stop[800] < 420  # the jam travels upstream
    veh = pd.read_csv(tmp_path / "o" / "network_vehicles.csv")
    assert (veh["stops"] >= 3).sum() >= 20  # stop-and-go: SUMO counts three or more halts
    assert m["net_throughput_veh_h"] < 0.9 * (2400 + 550)  # the merge discharges less than the demand
