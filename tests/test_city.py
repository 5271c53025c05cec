"""The signalised city grid (sumo_scenarios/city): SUMO's traffic lights stop the traffic,
and koopsumo never drives a CAV near a light, nor one whose leader is near a light."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import sumolib

from koopsumo.config import load_scenario
from koopsumo.runtime import run_scenario
from koopsumo.sim.systems import GUARD_MIN_M, GUARD_S

ROOT = Path(__file__).resolve().parents[1]
CITY = ROOT / "sumo_scenarios" / "city"


def _to_signal(traj: pd.DataFrame, net: sumolib.net.Net) -> pd.Series:
    """Distance [m] from each row's front bumper to the stop line of a traffic light at
    the end of its lane (inf where the lane ends elsewhere or is junction-internal)."""
    end = {}
    for e in net.getEdges():
        signal = e.getToNode().getType() == "traffic_light"
        for ln in e.getLanes():
            end[ln.getID()] = ln.getLength() if signal else np.inf
    return traj["lane"].map(end).fillna(np.inf) - traj["pos"]


def test_city_grid_signals_stop_traffic_and_control_keeps_off_them(tmp_path):
    sc = load_scenario(
        CITY / "city.yaml",
        [
            "controller.type=adapkooppc",
            "duration=180",
            "sumo.warmup=60",
            "outputs.parquet=false",
            "outputs.plots=false",
        ],
    )
    out = tmp_path / "o"
    m = run_scenario(sc, out, progress=False)
    assert m["partial"] is False and m["collisions"] == 0 and m["teleports"] == 0
    nm = json.loads((out / "network_metrics.json").read_text())
    assert nm["totals"]["stops_mean"] > 1.0  # red lights stop the traffic
    assert {"cav", "hdv"} <= set(nm["by_role"])
    assert 0.0 < m["net_cav_control_share"] < 0.5  # control only between the signals
    assert m["cav_releases_by_reason"].get("leader_at_signal", 0) > 0
    t = pd.read_csv(out / "trajectories.csv", usecols=["t", "id", "lane", "pos", "speed", "leader", "controlled"])
    t["to_signal"] = _to_signal(t, sumolib.net.readNet(str(CITY / "grid.net.xml")))
    ctrl = t[t["controlled"] == 1]
    assert len(ctrl) > 200
    guard = np.maximum(GUARD_MIN_M, GUARD_S * ctrl["speed"])
    assert (ctrl["to_signal"] >= guard - 1.0).all()  # the CAV itself: never near a light
    lead = ctrl.merge(
        t[["t", "id", "speed", "to_signal"]], left_on=["t", "leader"], right_on=["t", "id"], suffixes=("", "_leader")
    )
    assert len(lead) == len(ctrl)
    assert (lead["to_signal_leader"] >= np.maximum(GUARD_MIN_M, GUARD_S * lead["speed_leader"]) - 1.0).all()
