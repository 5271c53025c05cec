"""Single-lane straight road, vTypes and the platoon's routes, written as SUMO files;
and, for your own network, the check that the vType, lane and edge ids a scenario
names exist (:func:`check_network_names`).

The network is built with netconvert (resolved through ``sumolib.checkBinary``, no
SUMO_HOME needed). vTypes use SUMO's IDM with the scenario's parameters:
``accel=a, decel=b, minGap=s0, tau=T, maxSpeed=v0, delta, length``, ``speedFactor=1``
and no speed deviation, so that SUMO's IDM is the textbook IDM with s = the
bumper-to-bumper gap. The platoon is inserted at the IDM equilibrium gap for the
initial speed, head first, with ``insertionChecks="none"``.
"""

from __future__ import annotations

import gzip
import subprocess
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

import sumolib

from koopsumo.config import IDMParams, Scenario, equilibrium_gap, platoon_length
from koopsumo.errors import ConfigError, SimulationError

EDGE_ID = "road"
LANE_ID = "road_0"
HEAD_ID = "head"


@dataclass
class SumoFiles:
    net: Path
    routes: Path
    sumocfg: Path


def _vtype_xml(tid: str, p: IDMParams, color: str) -> str:
    return (
        f'    <vType id={quoteattr(tid)} carFollowModel="IDM" accel="{p.a}" decel="{p.b}" '
        f'emergencyDecel="9" minGap="{p.s0}" tau="{p.T}" maxSpeed="{p.v0}" delta="{p.delta}" '
        f'length="{p.length}" speedFactor="1" speedDev="0" sigma="0" color="{color}"/>\n'
    )


def write_network(folder: Path, length_m: float, speed_limit: float) -> Path:
    """Two nodes, one single-lane edge of ``length_m`` [m] at ``speed_limit`` [m/s]."""
    folder.mkdir(parents=True, exist_ok=True)
    nod = folder / "road.nod.xml"
    edg = folder / "road.edg.xml"
    net = folder / "net.net.xml"
    nod.write_text(f'<nodes>\n  <node id="A" x="0" y="0"/>\n  <node id="B" x="{length_m:.2f}" y="0"/>\n</nodes>\n')
    edg.write_text(f'<edges>\n  <edge id="{EDGE_ID}" from="A" to="B" numLanes="1" speed="{speed_limit}"/>\n</edges>\n')
    cmd = [
        sumolib.checkBinary("netconvert"),
        "--node-files",
        str(nod),
        "--edge-files",
        str(edg),
        "--output-file",
        str(net),
        "--no-turnarounds",
        "true",
        "--no-warnings",
        "true",
    ]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0 or not net.is_file():
        raise SimulationError(
            f"netconvert failed: {res.stderr.strip().splitlines()[-1] if res.stderr else res.returncode}"
        )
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
        p = lead_pos - lead_len - equilibrium_gap(rv.idm, float(sc.initial_speed))
        pos.append(p)
        lead_pos, lead_len = p, rv.idm.length
    return head_pos, pos


def write_routes(sc: Scenario, folder: Path) -> Path:
    platoon = sc.platoon()
    head_pos, pos = initial_positions(sc)
    colors = {"cav": "0,120,255", "car": "200,200,200", "truck": "255,150,0", "head": "255,255,0"}
    lines = [
        "<routes>\n",
        _vtype_xml("head", sc.vtypes.car.model_copy(update={"v0": max(sc.vtypes.car.v0, 80.0)}), colors["head"]),
        _vtype_xml("car", sc.vtypes.car, colors["car"]),
        _vtype_xml("truck", sc.vtypes.truck, colors["truck"]),
        _vtype_xml("cav", sc.vtypes.car, colors["cav"]),
        _vtype_xml("cav_truck", sc.vtypes.truck, colors["cav"]),
    ]
    for rv in platoon:
        if rv.custom:
            lines.append(_vtype_xml(f"vt_{rv.vid}", rv.idm, colors["cav" if rv.role == "cav" else rv.type]))
    lines.append(f'    <route id="r0" edges="{EDGE_ID}"/>\n')
    v0 = sc.initial_speed
    lines.append(
        f'    <vehicle id="{HEAD_ID}" type="head" route="r0" depart="0" departLane="0" '
        f'departPos="{head_pos:.4f}" departSpeed="{v0}" insertionChecks="none"/>\n'
    )
    for rv, p in zip(platoon, pos, strict=False):
        if rv.custom:
            tid = f"vt_{rv.vid}"
        elif rv.role == "cav":
            tid = "cav" if rv.type == "car" else "cav_truck"
        else:
            tid = rv.type
        lines.append(
            f'    <vehicle id="{rv.vid}" type="{tid}" route="r0" depart="0" departLane="0" '
            f'departPos="{p:.4f}" departSpeed="{v0}" insertionChecks="none"/>\n'
        )
    lines.append("</routes>\n")
    path = folder / "routes.rou.xml"
    path.write_text("".join(lines))
    return path


def sumo_options(sc: Scenario) -> list[str]:
    """Options shared by the run and the written .sumocfg (each value its own token)."""
    return [
        "--step-length",
        f"{sc.dt}",
        "--seed",
        str(sc.seed),
        "--collision.action",
        sc.outputs.collision_action,
        "--collision.mingap-factor",
        "0",
        "--collision.check-junctions",
        "true",
        "--time-to-teleport",
        "-1",
        "--default.action-step-length",
        f"{sc.dt}",
    ]


def write_sumocfg(folder: Path, net: Path, routes: Path, sc: Scenario) -> Path:
    """A .sumocfg that opens in sumo-gui unchanged (paths relative to the folder)."""
    opts = sumo_options(sc)
    pairs = dict(zip(opts[0::2], opts[1::2], strict=False))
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


# ---- names in your own network --------------------------------------------------------
#: vType ids SUMO defines itself (a vehicle given no type is a DEFAULT_VEHTYPE)
SUMO_DEFAULT_VTYPES = (
    "DEFAULT_VEHTYPE",
    "DEFAULT_PEDTYPE",
    "DEFAULT_BIKETYPE",
    "DEFAULT_CONTAINERTYPE",
    "DEFAULT_TAXITYPE",
    "DEFAULT_RAILTYPE",
)


def _elements(paths: list[Path], tags: tuple[str, ...]) -> list[tuple[str, dict[str, str]]] | None:
    """(tag, attributes) of every element named in ``tags`` in the XML files (``.gz``
    too), streamed; None when a file cannot be parsed (SUMO then reports it itself)."""
    found = []
    try:
        for path in paths:
            opener = gzip.open if str(path).endswith(".gz") else open
            with opener(path, "rb") as fh:
                for _, el in ET.iterparse(fh, events=("end",)):
                    if el.tag in tags:
                        found.append((el.tag, dict(el.attrib)))
                    if el.tag not in ("lane",):
                        el.clear()
    except (ET.ParseError, OSError, EOFError):
        return None
    return found


def _check_vtypes(rule: Any, files: dict[str, list[Path]]) -> None:
    named = [("vtype", n) for n in rule.vtype or []] + [("of_vtype", n) for n in rule.of_vtype or []]
    if not named or rule.allow_none:
        return
    els = _elements(files.get("routes", []) + files.get("additional", []), ("vType", "vTypeDistribution"))
    if els is None:
        return
    types = sorted({a["id"] for t, a in els if t == "vType" and "id" in a})
    dists = {a["id"] for t, a in els if t == "vTypeDistribution" and "id" in a}
    for key, name in named:
        if name in types or name in SUMO_DEFAULT_VTYPES:
            continue
        what = (
            f"{name!r} is a vTypeDistribution (its vehicles carry its members' vType ids)"
            if name in dists
            else f"no vType {name!r} in the route or additional files"
        )
        raise ConfigError(
            f"sumo.cav.{key}: {what}; allowed: {', '.join(types[:12]) or '(none defined)'}"
            f"{' ...' if len(types) > 12 else ''}, or sumo.cav.allow_none: true"
        )


def _check_lanes(lanes: list[str], net: list[Path]) -> None:
    els = _elements(net, ("edge", "lane"))
    if els is None:
        return
    edges = [a["id"] for t, a in els if t == "edge" and a.get("function", "normal") == "normal" and "id" in a]
    known = {a["id"] for _, a in els if "id" in a}
    for name in lanes:
        if name not in known:
            raise ConfigError(
                f"sumo.lanes: {name!r} is no lane or edge of the network; allowed: lane or edge ids, "
                f"e.g. {', '.join(edges[:3] + [f'{e}_0' for e in edges[:2]])}"
            )


def check_network_names(spec: Any, files: dict[str, list[Path]]) -> None:
    """ConfigError when the ``sumo`` section names a vType (``cav.vtype``,
    ``cav.of_vtype``) that no route or additional file defines (unless
    ``cav.allow_none``), or a lane or edge (``lanes``) the network lacks: either would
    leave the run without CAVs or without control, silently.

    Args:
        spec: the scenario's :class:`koopsumo.config.SumoSpec`.
        files: ``{"net": [...], "routes": [...], "additional": [...]}`` resolved paths.
    """
    _check_vtypes(spec.cav, files)
    if spec.lanes:
        _check_lanes(list(spec.lanes), files.get("net", []))
