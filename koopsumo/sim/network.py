"""Single-lane straight road, vTypes and the platoon's routes, written as SUMO files.

The network is built with netconvert (resolved through ``sumolib.checkBinary``, no
SUMO_HOME needed). vTypes use SUMO's IDM with the scenario's parameters:
``accel=a, decel=b, minGap=s0, tau=T, maxSpeed=v0, delta, length``, ``speedFactor=1``
and no speed deviation, so that SUMO's IDM is the textbook IDM with s = the
bumper-to-bumper gap. The platoon is inserted at the IDM equilibrium gap for the
initial speed, head first, with ``insertionChecks="none"``.
"""
from __future__ import annotations

import subprocess
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import sumolib

from koopsumo.config import IDMParams, Scenario, equilibrium_gap, platoon_length
from koopsumo.errors import SimulationError

EDGE_ID = "road"
LANE_ID = "road_0"
HEAD_ID = "head"


@dataclass
class SumoFiles:
    net: Path
    routes: Path
    sumocfg: Path


def _vtype_xml(tid: str, p: IDMParams, color: str) -> str:
    return (f'    <vType id={quoteattr(tid)} carFollowModel="IDM" accel="{p.a}" decel="{p.b}" '
            f'emergencyDecel="9" minGap="{p.s0}" tau="{p.T}" maxSpeed="{p.v0}" delta="{p.delta}" '
            f'length="{p.length}" speedFactor="1" speedDev="0" sigma="0" color="{color}"/>\n')


def write_network(folder: Path, length_m: float, speed_limit: float) -> Path:
    """Two nodes, one single-lane edge of ``length_m`` [m] at ``speed_limit`` [m/s]."""
    folder.mkdir(parents=True, exist_ok=True)
    nod = folder / "road.nod.xml"
    edg = folder / "road.edg.xml"
    net = folder / "net.net.xml"
    nod.write_text('<nodes>\n  <node id="A" x="0" y="0"/>\n'
                   f'  <node id="B" x="{length_m:.2f}" y="0"/>\n</nodes>\n')
    edg.write_text(f'<edges>\n  <edge id="{EDGE_ID}" from="A" to="B" numLanes="1" '
                   f'speed="{speed_limit}"/>\n</edges>\n')
    cmd = [sumolib.checkBinary("netconvert"), "--node-files", str(nod), "--edge-files", str(edg),
           "--output-file", str(net), "--no-turnarounds", "true", "--no-warnings", "true"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0 or not net.is_file():
        raise SimulationError(f"netconvert failed: {res.stderr.strip().splitlines()[-1] if res.stderr else res.returncode}")
    nod.unlink()
    edg.unlink()
    return net


def initial_positions(sc: Scenario) -> tuple[float, list[float]]:
    """Front-bumper positions [m] of the head and of vehicles 1..n at equilibrium."""
    platoon = sc.platoon()
    head_pos = platoon_length(sc) + 20.0
    pos = []
    lead_pos, lead_len = head_pos, sc.vtypes.car.length
    for rv in platoon:
        p = lead_pos - lead_len - equilibrium_gap(rv.idm, sc.initial_speed)
        pos.append(p)
        lead_pos, lead_len = p, rv.idm.length
    return head_pos, pos


def write_routes(sc: Scenario, folder: Path) -> Path:
    platoon = sc.platoon()
    head_pos, pos = initial_positions(sc)
    colors = {"cav": "0,120,255", "car": "200,200,200", "truck": "255,150,0", "head": "255,255,0"}
    lines = ["<routes>\n",
             _vtype_xml("head", sc.vtypes.car.model_copy(update={"v0": max(sc.vtypes.car.v0, 80.0)}), colors["head"]),
             _vtype_xml("car", sc.vtypes.car, colors["car"]),
             _vtype_xml("truck", sc.vtypes.truck, colors["truck"]),
             _vtype_xml("cav", sc.vtypes.car, colors["cav"]),
             _vtype_xml("cav_truck", sc.vtypes.truck, colors["cav"])]
    for rv in platoon:
        if rv.custom:
            lines.append(_vtype_xml(f"vt_{rv.vid}", rv.idm, colors["cav" if rv.role == "cav" else rv.type]))
    lines.append(f'    <route id="r0" edges="{EDGE_ID}"/>\n')
    v0 = sc.initial_speed
    lines.append(f'    <vehicle id="{HEAD_ID}" type="head" route="r0" depart="0" departLane="0" '
                 f'departPos="{head_pos:.4f}" departSpeed="{v0}" insertionChecks="none"/>\n')
    for rv, p in zip(platoon, pos):
        if rv.custom:
            tid = f"vt_{rv.vid}"
        elif rv.role == "cav":
            tid = "cav" if rv.type == "car" else "cav_truck"
        else:
            tid = rv.type
        lines.append(f'    <vehicle id="{rv.vid}" type="{tid}" route="r0" depart="0" departLane="0" '
                     f'departPos="{p:.4f}" departSpeed="{v0}" insertionChecks="none"/>\n')
    lines.append("</routes>\n")
    path = folder / "routes.rou.xml"
    path.write_text("".join(lines))
    return path


def sumo_options(sc: Scenario) -> list[str]:
    """Options shared by the run and the written .sumocfg (each value its own token)."""
    return ["--step-length", f"{sc.dt}", "--seed", str(sc.seed),
            "--collision.action", sc.outputs.collision_action,
            "--collision.mingap-factor", "0", "--collision.check-junctions", "true",
            "--time-to-teleport", "-1", "--default.action-step-length", f"{sc.dt}"]


def write_sumocfg(folder: Path, net: Path, routes: Path, sc: Scenario) -> Path:
    """A .sumocfg that opens in sumo-gui unchanged (paths relative to the folder)."""
    opts = sumo_options(sc)
    pairs = dict(zip(opts[0::2], opts[1::2]))
    end = sc.duration + sc.dt
    body = [
        "<configuration>\n  <input>\n",
        f'    <net-file value="{net.name}"/>\n    <route-files value="{routes.name}"/>\n  </input>\n',
        f'  <time>\n    <begin value="0"/>\n    <end value="{end:.3f}"/>\n'
        f'    <step-length value="{pairs["--step-length"]}"/>\n  </time>\n',
        f'  <random_number>\n    <seed value="{pairs["--seed"]}"/>\n  </random_number>\n',
        "  <processing>\n"
        f'    <collision.action value="{pairs["--collision.action"]}"/>\n'
        '    <collision.mingap-factor value="0"/>\n'
        '    <time-to-teleport value="-1"/>\n'
        f'    <default.action-step-length value="{sc.dt}"/>\n'
        "  </processing>\n</configuration>\n",
    ]
    path = folder / "run.sumocfg"
    path.write_text("".join(body))
    return path


def build_scenario_files(sc: Scenario, folder: Path) -> SumoFiles:
    net = write_network(folder, sc.road_length(), sc.road.speed_limit)
    routes = write_routes(sc, folder)
    cfg = write_sumocfg(folder, net, routes, sc)
    return SumoFiles(net=net, routes=routes, sumocfg=cfg)
