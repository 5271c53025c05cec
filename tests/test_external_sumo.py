"""Own SUMO scenario, real libsumo: a 2-lane motorway with an on-ramp merge, built here
with netconvert; cars, trucks, motorcycles (no model class) and CAVs (vType 'cav')."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import ClassVar

import numpy as np
import pandas as pd
import pytest
import sumolib
import yaml
from conftest import netconvert

from koopsumo.config import load_scenario
from koopsumo.control.base import ZeroTimingMixin, available, register
from koopsumo.runtime import run_scenario

ROOT = Path(__file__).resolve().parents[1]
IDM_CAR = 'carFollowModel="IDM" accel="1.13" decel="4" minGap="8.16" tau="1.13" maxSpeed="35.96" length="4.24"'
ROUTES = f"""<routes>
  <vType id="car" vClass="passenger" {IDM_CAR} speedDev="0.05"/>
  <vType id="truck" vClass="truck" carFollowModel="IDM" accel="1.5" decel="4" minGap="9.66" tau="1.72"
         maxSpeed="25" length="11.82"/>
  <vType id="cav" vClass="passenger" {IDM_CAR} color="0,120,255"/>
  <vType id="moto" vClass="motorcycle" carFollowModel="IDM" accel="2" decel="5" minGap="5" tau="1" length="2.2"/>
  <vTypeDistribution id="mix" vTypes="car truck cav moto" probabilities="0.55 0.15 0.25 0.05"/>
  <route id="r_main" edges="main_in merge main_out"/>
  <route id="r_ramp" edges="ramp merge main_out"/>
  <flow id="m" type="mix" route="r_main" begin="0" end="90" vehsPerHour="2600" departLane="best" departSpeed="desired"/>
  <flow id="r" type="mix" route="r_ramp" begin="0" end="90" vehsPerHour="700" departLane="best" departSpeed="desired"/>
</routes>
"""


@pytest.fixture(scope="module")
def merge_net(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("merge_net")
    # the ramp feeds 'merge' lane 0, which ends: ramp traffic must change lanes
    netconvert(
        d,
        "merge.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="R" x="150" y="-60"/><node id="M" x="400" y="0"/>'
        '<node id="E" x="650" y="0"/><node id="F" x="1100" y="0"/></nodes>',
        '<edges><edge id="main_in" from="A" to="M" numLanes="2" speed="30"/>'
        '<edge id="ramp" from="R" to="M" numLanes="1" speed="25"/>'
        '<edge id="merge" from="M" to="E" numLanes="3" speed="30"/>'
        '<edge id="main_out" from="E" to="F" numLanes="2" speed="30"/></edges>',
        '<connections><connection from="main_in" to="merge" fromLane="0" toLane="1"/>'
        '<connection from="main_in" to="merge" fromLane="1" toLane="2"/>'
        '<connection from="ramp" to="merge" fromLane="0" toLane="0"/>'
        '<connection from="merge" to="main_out" fromLane="1" toLane="0"/>'
        '<connection from="merge" to="main_out" fromLane="2" toLane="1"/></connections>',
        no_turnarounds=True,
    )
    (d / "traffic.rou.xml").write_text(ROUTES)
    (d / "user.sumocfg").write_text(
        '<configuration><input><net-file value="merge.net.xml"/><route-files value="traffic.rou.xml"/></input>'
        '<time><begin value="0"/><end value="75"/><step-length value="1"/></time>'
        '<output><tripinfo-output value="tripinfo.xml"/></output></configuration>'
    )
    (d / "run.yaml").write_text(
        yaml.safe_dump(
            {
                "name": "merge",
                "seed": 3,
                "sumo": {"config": "user.sumocfg", "cav": {"vtype": "cav"}, "communication_range": 150},
            }
        )
    )
    return d


MPC = "basic_mpc" if "basic_mpc" in available() else "none"


@register("_track")
class Track(ZeroTimingMixin):
    """Test controller: every CAV tracks its leader's speed at a 40 m gap (P-control)."""

    name = "_track"
    drives_cavs = True

    def __init__(self, params, scenario=None):
        pass

    def reset(self, obs):
        pass

    def act(self, obs):
        i = obs.cav_indices
        a = np.clip(0.5 * (obs.speed[i - 1] - obs.speed[i]) + 0.1 * (obs.gap[i] - 40.0), -3, 1.5)
        return {obs.ids[k]: float(obs.speed[k] + obs.dt * ak) for k, ak in zip(i, a, strict=False)}


@pytest.fixture(scope="module", params=["none", "_track", MPC])
def run(request, merge_net, tmp_path_factory):
    out = tmp_path_factory.mktemp(f"run_{request.param}") / "out"
    sc = load_scenario(merge_net / "run.yaml", [f"controller.type={request.param}"])
    m = run_scenario(sc, out, progress=False)
    return request.param, out, m


def test_outputs_complete_and_sumocfg_opens_unchanged(run, merge_net):
    _, out, m = run
    for f in [
        "trajectories.csv",
        "trajectories.parquet",
        "fcd.xml",
        "metrics.json",
        "timings.csv",
        "systems.csv",
        "systems.png",
        "scenario.resolved.yaml",
        "run.sumocfg",
        "inputs/merge.net.xml",
        "inputs/traffic.rou.xml",
        "tripinfo.xml",
    ]:
        assert (out / f).is_file(), f
    assert not (merge_net / "tripinfo.xml").exists()  # the user's outputs go to the run folder
    assert not any(p.name.startswith(".") for p in out.parent.iterdir())
    assert m["partial"] is False and m["steps"] == round(75 / 0.12)  # the config's end: 75 s
    # sumo opens the written config as is, from anywhere
    res = subprocess.run(
        [
            sumolib.checkBinary("sumo"),
            "-c",
            str(out / "run.sumocfg"),
            "--end",
            "3",
            "--no-step-log",
            "true",
            "--tripinfo-output",
            "/dev/null",
        ],
        capture_output=True,
        text=True,
        cwd="/",
    )
    assert res.returncode == 0, res.stderr
    again = load_scenario(out / "scenario.resolved.yaml")
    assert again.sumo.config == str((merge_net / "user.sumocfg").resolve())


def test_systems_form_and_dissolve_without_collisions(run):
    _name, out, m = run
    assert m["collisions"] == 0 and m["teleports"] == 0
    assert m["controller_errors"] == 0 and m["nonfinite_commands"] == 0, m["controller_first_error"]
    assert m["systems_formed"] >= 3 and m["systems_dissolved"] >= 1 and m["n_systems_max"] >= 2
    assert m["lane_changes"] > 0 and m["departed"] > 40 and m["arrived"] > 0
    s = pd.read_csv(out / "systems.csv")
    assert s["formed"].sum() == m["systems_formed"] and s["dissolved"].sum() == m["systems_dissolved"]
    assert s["n_systems"].nunique() >= 3  # the count changes as vehicles come, merge and go
    assert (s["n_multi_cav_systems"] > 0).any()  # several CAVs in range -> one system
    t = pd.read_csv(out / "trajectories.csv")
    assert set(t["system_role"].dropna()) <= {"head", "cav", "hdv"}
    in_sys = t[t["system"].notna()]
    assert (in_sys[in_sys["system_role"] == "cav"]["role"] == "cav").all()
    assert m["warnings"] and any("motorcycle" in w and "'car'" in w for w in m["warnings"])
    assert m["class_fallbacks"]["motorcycle/moto"]["as"] == "car"


def test_controlled_cavs_obey_and_are_released(run):
    name, out, m = run
    t = pd.read_csv(out / "trajectories.csv")
    if name == "none":
        assert m["cav_takeovers"] == 0 and t["controlled"].sum() == 0
        return
    assert m["cav_takeovers"] > 0 and m["cav_releases"] > 0
    assert set(m["cav_releases_by_reason"]) <= {
        "lane_change",
        "no_leader",
        "junction_or_lane_end",
        "leader_at_signal",
        "lane_filter",
        "left_network",
        "no_command",
    }
    # speed mode 0: the speed at the next step is the applied command
    t = t.sort_values(["id", "t"])
    nxt = t.groupby("id")["speed"].shift(-1)
    ok = (t["controlled"] == 1) & nxt.notna()
    assert ok.sum() > 100
    np.testing.assert_allclose(nxt[ok], t.loc[ok, "applied"], atol=1e-6)
    assert (t.loc[t["controlled"] == 1, "system_role"] == "cav").all()


def test_net_and_routes_form_with_a_share_rule(merge_net, tmp_path):
    sc = load_scenario(
        merge_net / "run.yaml",
        [
            "sumo.config=null",
            "sumo.net=merge.net.xml",
            "sumo.routes=[traffic.rou.xml]",
            "sumo.cav={share: 0.3, of_vtype: car, seed: 1}",
            "duration=20",
            "outputs.fcd=false",
            "outputs.plots=false",
        ],
    )
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["steps"] == round(20 / 0.12) and m["partial"] is False
    t = pd.read_csv(tmp_path / "o" / "trajectories.csv")
    assert set(t.loc[t["role"] == "cav", "vtype"]) == {"car"}  # drawn from the cars only
    assert (tmp_path / "o" / "run.sumocfg").is_file()


@register("_record_obs")
class RecordObs(ZeroTimingMixin):
    """Test controller: checks every Observation it gets, commands nothing."""

    name = "_record_obs"
    drives_cavs = True
    seen: ClassVar[list] = []  # shared on purpose: the test reads what the instances saw

    def __init__(self, params, scenario=None):
        pass

    def reset(self, obs):
        pass

    def act(self, obs):
        RecordObs.seen.append(obs)
        return {}


def test_api_observations_are_head_first_chains(merge_net):
    import libsumo

    from koopsumo.api import KoopsumoController

    RecordObs.seen = []
    libsumo.start(
        [
            sumolib.checkBinary("sumo"),
            "-c",
            str(merge_net / "user.sumocfg"),
            "--step-length",
            "0.12",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--tripinfo-output",
            "/dev/null",
        ]
    )
    try:
        kc = KoopsumoController({"controller": {"type": "_record_obs"}, "sumo": {"cav": {"vtype": "cav"}}})
        for _ in range(300):
            kc.apply(libsumo, kc.act(kc.observe(libsumo)))
            libsumo.simulationStep()
    finally:
        libsumo.close()
    assert len(RecordObs.seen) > 100
    for o in RecordObs.seen[::7]:
        assert not o.is_cav[0] and o.is_cav[1] and np.isnan(o.gap[0])
        assert np.all(o.gap[1:] > 0) and np.all(np.isfinite(o.gap[1:]))
        assert o.history.shape == (o.n + 1, 31, 5) and np.isfinite(o.history).all()
        cur = np.stack([o.speed, np.minimum(o.gap, 150), o.dv, o.accel, o.length], axis=1)
        np.testing.assert_allclose(o.history[1:, -1], cur[1:], atol=1e-9)
        np.testing.assert_allclose(o.pos[:-1] - o.length[:-1] - o.pos[1:], o.gap[1:], atol=1e-9)
        assert set(o.vtype) <= {"car", "truck"}


def test_own_loop_example_runs(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            str(ROOT / "experiments" / "own_loop_example.py"),
            "--duration",
            "30",
            "--controller",
            MPC,
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["collisions"] == 0 and s["systems_formed"] > 0 and s["speed_modes_after_release"] == [31]
