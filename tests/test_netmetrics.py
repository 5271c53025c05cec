"""Network metrics from SUMO's own outputs (tripinfo + emissions device, edgeData), real
libsumo runs: the generated road and an own network (a merge built here with netconvert)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from conftest import netconvert

from koopsumo.config import load_scenario
from koopsumo.netmetrics import read_tripinfo, write_network_metrics
from koopsumo.runtime import run_scenario

SMALL = {
    "name": "nm_small",
    "seed": 7,
    "duration": 30,
    "vehicles": {
        "order": [
            {"role": "cav", "type": "car"},
            {"role": "hdv", "type": "car"},
            {"role": "hdv", "type": "truck"},
            {"role": "hdv", "type": "car"},
        ]
    },
    "head": {"type": "sinusoid", "v0": 25, "amplitude": 5, "omega": 0.1667, "t_start": 4.8},
    "outputs": {"plots": False},
}


def _run_small(tmp_path: Path, controller: str) -> tuple[Path, dict]:
    (tmp_path / "s.yaml").write_text(yaml.safe_dump({**SMALL, "controller": {"type": controller}}))
    out = tmp_path / controller
    return out, run_scenario(load_scenario(tmp_path / "s.yaml"), out, progress=False)


@pytest.mark.parametrize("controller", ["none", "lti_mpc"])
def test_generated_road_has_network_metrics(tmp_path, controller):
    out, m = _run_small(tmp_path, controller)
    for f in (
        "tripinfo.xml",
        "edgedata.xml",
        "network_metrics.json",
        "network_vehicles.csv",
        "network_edges.csv",
        "network_edges_t.csv",
    ):
        assert (out / f).is_file(), f
    nm = json.loads((out / "network_metrics.json").read_text())
    veh = pd.read_csv(out / "network_vehicles.csv")
    # every vehicle is in tripinfo although none arrived (write-unfinished), the head too
    assert set(veh["id"]) == set(m["vehicle_order"]) and veh["finished"].sum() == 0
    assert nm["totals"]["vehicles"] == 4 == m["net_vehicles"]  # head excluded from the totals
    assert set(nm["by_role"]) == {"cav", "hdv"} and set(nm["by_class"]) == {"car", "truck"}
    # SUMO's emissions device agrees with the per-step fuel of the trajectories (same model)
    fuel_g = veh.loc[veh["role"] != "head", "fuel_mg"].sum() / 1e3
    assert fuel_g == pytest.approx(m["fuel_l"] * 745.0, rel=0.02)
    assert m["net_fuel_g_per_vkm"] == pytest.approx(fuel_g / nm["totals"]["vkt_km"], rel=1e-5)
    # distance: tripinfo routeLength against the trajectories' positions
    t = pd.read_csv(out / "trajectories.csv")
    moved = t.groupby("id")["pos"].agg(lambda p: p.iloc[-1] - p.iloc[0])
    dist = veh.set_index("id")["route_length_m"]
    assert np.all(np.abs(dist[moved.index] - moved) < 40.0)  # one step's travel at most, plus departure
    edges = pd.read_csv(out / "network_edges.csv")
    assert list(edges["edge"]) == ["road"] and 15 < edges["speed_m_s"].iloc[0] < 30
    share = m["net_cav_control_share"]
    assert share == (0.0 if controller == "none" else 1.0)
    assert veh.loc[veh["role"] == "cav", "control_share"].iloc[0] == share


MERGE_ROUTES = """<routes>
  <vType id="car" vClass="passenger" carFollowModel="IDM" accel="1.13" decel="4" minGap="8.16" tau="1.13"
         maxSpeed="35.96" length="4.24" speedDev="0.05"/>
  <vType id="truck" vClass="truck" carFollowModel="IDM" accel="1.5" decel="4" minGap="9.66" tau="1.72"
         maxSpeed="25" length="11.82"/>
  <vType id="cav" vClass="passenger" carFollowModel="IDM" accel="1.13" decel="4" minGap="8.16" tau="1.13"
         maxSpeed="35.96" length="4.24"/>
  <vTypeDistribution id="mix" vTypes="car truck cav" probabilities="0.6 0.15 0.25"/>
  <route id="r_main" edges="up merge down"/>
  <route id="r_ramp" edges="ramp merge down"/>
  <flow id="m" type="mix" route="r_main" begin="0" end="60" vehsPerHour="2400" departLane="best" departSpeed="desired"/>
  <flow id="r" type="mix" route="r_ramp" begin="0" end="60" vehsPerHour="500" departLane="best" departSpeed="desired"/>
</routes>
"""


@pytest.fixture(scope="module")
def merge_dir(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("nm_merge")
    netconvert(
        d,
        "m.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="R" x="150" y="-50"/>'
        '<node id="M" x="350" y="0"/><node id="E" x="800" y="0"/>'
        '<node id="F" x="1000" y="0"/></nodes>',
        '<edges><edge id="up" from="A" to="M" numLanes="2" speed="30"/>'
        '<edge id="ramp" from="R" to="M" numLanes="1" speed="25"/>'
        '<edge id="merge" from="M" to="E" numLanes="2" speed="30"/>'
        '<edge id="down" from="E" to="F" numLanes="2" speed="30"/></edges>',
        no_turnarounds=True,
    )
    (d / "t.rou.xml").write_text(MERGE_ROUTES)
    # a user additional (an induction loop) that must keep working beside the metrics' own
    (d / "det.add.xml").write_text(
        '<additional><inductionLoop id="d0" lane="down_0" pos="50" period="30" file="loops.xml"/></additional>'
    )
    (d / "user.sumocfg").write_text(
        '<configuration><input><net-file value="m.net.xml"/><route-files value="t.rou.xml"/>'
        '<additional-files value="det.add.xml"/></input><time><begin value="0"/><end value="70"/></time>'
        '<output><tripinfo-output value="trips.xml"/></output></configuration>'
    )
    (d / "run.yaml").write_text(
        yaml.safe_dump(
            {
                "name": "nm_merge",
                "seed": 3,
                "outputs": {"plots": False, "fcd": False},
                "sumo": {"config": "user.sumocfg", "cav": {"vtype": "cav"}, "warmup": 10},
            }
        )
    )
    return d


@pytest.mark.parametrize("controller", ["none", "lti_mpc"])
def test_own_network_metrics_by_role_and_edge(merge_dir, tmp_path, controller):
    sc = load_scenario(merge_dir / "run.yaml", [f"controller.type={controller}"])
    out = tmp_path / "o"
    m = run_scenario(sc, out, progress=False)
    assert m["partial"] is False
    assert (out / "trips.xml").is_file() and not (out / "tripinfo.xml").exists()  # the user's name kept
    assert (out / "inputs" / "loops.xml").is_file()  # the user's additional file is still loaded
    nm = json.loads((out / "network_metrics.json").read_text())
    assert nm["tripinfo"] == "trips.xml" and nm["since_s"] == pytest.approx(10.0)
    veh = pd.read_csv(out / "network_vehicles.csv")
    trip, complete = read_tripinfo(out / "trips.xml")
    assert complete and len(veh) == len(trip) == m["departed"]  # unfinished ones included
    assert veh["finished"].sum() == m["arrived"] > 0
    assert {"cav", "hdv"} <= set(nm["by_role"]) and {"car", "truck"} <= set(nm["by_class"])
    # the groups cover the same vehicles as the totals: those departed in the window
    for by in ("by_role", "by_class", "by_vtype"):
        assert sum(g["vehicles"] for g in nm[by].values()) == nm["totals"]["vehicles"]
        assert sum(g["vkt_km"] for g in nm[by].values()) == pytest.approx(nm["totals"]["vkt_km"])
    assert nm["totals"]["vehicles"] == (veh["depart"] >= 10.0).sum() < len(veh)
    fin = veh[(veh["finished"] == 1) & (veh["depart"] >= 10.0)]
    assert m["net_travel_time_mean_s"] == pytest.approx(fin["travel_time_s"].mean())
    assert m["net_delay_mean_s"] == pytest.approx(fin["time_loss_s"].mean())
    assert m["net_throughput_veh_h"] == pytest.approx(
        ((veh["arrival"] >= 10.0).sum()) / (m["duration_s"] - 10.0) * 3600, rel=0.01
    )
    edges = pd.read_csv(out / "network_edges.csv")
    assert {"up", "ramp", "merge", "down"} <= set(edges["edge"])
    assert (edges["flow_veh_h"] > 0).all() and (edges["density_veh_km"] > 0).all()
    series = pd.read_csv(out / "network_edges_t.csv")
    assert series["begin"].nunique() >= 5
    # the window's values aggregate SUMO's intervals consistently: flow = density x speed
    np.testing.assert_allclose(edges["flow_veh_h"], edges["density_veh_km"] * edges["speed_m_s"] * 3.6, rtol=5e-3)
    win = series[series["begin"] >= 10.0 - 1e-6]
    assert edges.set_index("edge")["sampled_s"].to_dict() == pytest.approx(
        win.groupby("edge")["sampled_s"].sum().to_dict()
    )
    assert edges["begin"].min() >= 10.0 - 1e-6
    t = pd.read_csv(out / "trajectories.csv")
    cav = t[(t["role"] == "cav") & (t["t"] >= 10.0 - 1e-9)]
    assert m["net_cav_control_share"] == pytest.approx(cav["controlled"].mean())
    if controller == "none":
        assert m["net_cav_control_share"] == 0.0
    else:
        assert 0.0 < m["net_cav_control_share"] < 1.0


def test_broken_outputs_give_notes_not_errors(tmp_path):
    (tmp_path / "tripinfo.xml").write_text(
        '<tripinfos><tripinfo id="a" depart="0" arrival="5" duration="5" '
        'routeLength="100" timeLoss="1" waitingCount="0"/><tripinfo id="b" dep'
    )
    traj = pd.DataFrame({"t": [0.0, 0.12], "id": ["a", "a"], "role": ["hdv", "hdv"], "type": ["car", "car"]})
    head = write_network_metrics(tmp_path, traj, 0.0, 10.0)
    nm = json.loads((tmp_path / "network_metrics.json").read_text())
    assert any("truncated" in n for n in nm["notes"])
    assert head["net_vehicles"] == 1 and head["net_travel_time_mean_s"] == 5.0
    assert head["net_edge_speed_mean_m_s"] is None and head["net_cav_control_share"] is None
