"""koopsumo in your own libsumo loop, without koopsumo's runner.

    python experiments/own_loop_example.py [--controller basic_mpc] [--duration 60]
                                           [--model trained_models/adapkoopnet] [--out DIR]

Builds a small network itself (2-lane motorway, 1-lane on-ramp merging through a 250 m
acceleration lane, cars, trucks and CAVs of vType ``cav``), starts plain ``libsumo``
(``import traci`` works the same, only slower), and each step calls

    systems = kc.observe(traci)      # local systems, one koopsumo Observation each
    commands = kc.act(systems)       # {cav_id: speed [m/s]} after the safety filter
    kc.apply(traci, commands)        # setSpeed / speed mode 0; releases CAVs that left
    traci.simulationStep()

Prints the number of local systems over time and the run summary; exits 1 on a
collision or a controller error (the safety filter's fallback then drove the CAV).
``--controller adapkooppc`` needs ``--model`` (a trained_models/<name>
folder; trained_models/_dev_random is an untrained development model).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import sumolib

NODES = """<nodes>
  <node id="A" x="0" y="0"/> <node id="R" x="150" y="-60"/> <node id="M" x="400" y="0"/>
  <node id="E" x="650" y="0"/> <node id="F" x="1100" y="0"/>
</nodes>
"""
EDGES = """<edges>
  <edge id="main_in" from="A" to="M" numLanes="2" speed="30"/>
  <edge id="ramp" from="R" to="M" numLanes="1" speed="25"/>
  <edge id="merge" from="M" to="E" numLanes="3" speed="30"/>
  <edge id="main_out" from="E" to="F" numLanes="2" speed="30"/>
</edges>
"""
#: the ramp feeds lane 0 of 'merge', which ends at E: ramp vehicles must change lanes
CONNECTIONS = """<connections>
  <connection from="main_in" to="merge" fromLane="0" toLane="1"/>
  <connection from="main_in" to="merge" fromLane="1" toLane="2"/>
  <connection from="ramp" to="merge" fromLane="0" toLane="0"/>
  <connection from="merge" to="main_out" fromLane="1" toLane="0"/>
  <connection from="merge" to="main_out" fromLane="2" toLane="1"/>
</connections>
"""
IDM_CAR = (
    'carFollowModel="IDM" accel="1.13" decel="4" minGap="8.16" tau="1.13" maxSpeed="35.96" delta="4" length="4.24"'
)
IDM_TRUCK = 'carFollowModel="IDM" accel="1.5" decel="4" minGap="9.66" tau="1.72" maxSpeed="25" delta="4" length="11.82"'
ROUTES = f"""<routes>
  <vType id="car" vClass="passenger" {IDM_CAR} speedDev="0.05"/>
  <vType id="truck" vClass="truck" {IDM_TRUCK}/>
  <vType id="cav" vClass="passenger" {IDM_CAR} color="0,120,255"/>
  <vTypeDistribution id="mix" vTypes="car truck cav" probabilities="0.6 0.15 0.25"/>
  <route id="r_main" edges="main_in merge main_out"/>
  <route id="r_ramp" edges="ramp merge main_out"/>
  <flow id="m" type="mix" route="r_main" begin="0" end="3600" vehsPerHour="2600"
        departLane="best" departSpeed="desired"/>
  <flow id="r" type="mix" route="r_ramp" begin="0" end="3600" vehsPerHour="700"
        departLane="best" departSpeed="desired"/>
</routes>
"""


def build_network(folder: Path) -> Path:
    """Write the merge network and routes into ``folder``; return the .sumocfg path."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in (("m.nod.xml", NODES), ("m.edg.xml", EDGES), ("m.con.xml", CONNECTIONS), ("m.rou.xml", ROUTES)):
        (folder / name).write_text(text)
    res = subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "--node-files",
            str(folder / "m.nod.xml"),
            "--edge-files",
            str(folder / "m.edg.xml"),
            "--connection-files",
            str(folder / "m.con.xml"),
            "--output-file",
            str(folder / "m.net.xml"),
            "--no-turnarounds",
            "true",
            "--no-warnings",
            "true",
        ],
        capture_output=True,
        text=True,
    )
    if res.returncode != 0:
        raise SystemExit(f"netconvert failed: {res.stderr.strip()}")
    cfg = folder / "m.sumocfg"
    cfg.write_text(
        '<configuration>\n  <input>\n    <net-file value="m.net.xml"/>\n'
        '    <route-files value="m.rou.xml"/>\n  </input>\n</configuration>\n'
    )
    return cfg


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="basic_mpc", help="none, basic_mpc, adapkooppc, ...")
    ap.add_argument("--model", help="trained_models/<name> folder (adapkooppc)")
    ap.add_argument("--duration", type=float, default=60.0, help="simulated time [s]")
    ap.add_argument("--range", type=float, default=150.0, help="communication range behind a CAV [m]")
    ap.add_argument("--out", help="folder for the network and summary.json (default: a temp folder)")
    args = ap.parse_args(argv)

    import libsumo as traci  # one simulation per process

    from koopsumo.api import KoopsumoController

    folder = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="own_loop_"))
    cfg = build_network(folder)
    dt = 0.12  # the model's step: SUMO must run at it
    traci.start(
        [
            sumolib.checkBinary("sumo"),
            "-c",
            str(cfg),
            "--step-length",
            str(dt),
            "--seed",
            "1",
            "--no-step-log",
            "true",
            "--no-warnings",
            "true",
            "--collision.mingap-factor",
            "0",
            "--default.action-step-length",
            str(dt),
        ]
    )
    kc = KoopsumoController(
        {
            "dt": dt,
            "controller": {"type": args.controller},
            "sumo": {"cav": {"vtype": "cav"}, "communication_range": args.range},
        },
        model=args.model,
    )
    n_systems, collisions = [], 0
    try:
        for k in range(int(args.duration / dt)):
            systems = kc.observe(traci)
            commands = kc.act(systems)
            kc.apply(traci, commands)
            traci.simulationStep()
            collisions += traci.simulation.getCollidingVehiclesNumber()
            n_systems.append(len(systems))
            if k % int(10 / dt) == 0:
                sizes = [len(s.obs.ids) for s in systems]
                print(
                    f"t = {traci.simulation.getTime():6.1f} s: {len(systems)} local systems "
                    f"(vehicles incl. head: {sizes}), {len(kc.controlled)} CAVs controlled"
                )
        kc.release_all(traci)
        modes = {traci.vehicle.getSpeedMode(v) for v in traci.vehicle.getIDList()}
    finally:
        traci.close()
    summary = {
        **kc.summary(),
        "collisions": collisions,
        "n_systems_max": max(n_systems),
        "speed_modes_after_release": sorted(modes),
        "warnings": kc.warnings(),
    }
    (folder / "summary.json").write_text(json.dumps(summary, indent=2))
    print(
        json.dumps(
            {
                k: summary[k]
                for k in (
                    "systems_formed",
                    "systems_dissolved",
                    "cav_takeovers",
                    "cav_releases",
                    "collisions",
                    "n_systems_max",
                )
            }
        )
    )
    print(f"summary: {folder / 'summary.json'}")
    if summary["controller_errors"]:
        print(
            f"controller errors: {summary['controller_errors']} (first: {summary['controller_first_error']})",
            file=sys.stderr,
        )
    return 1 if collisions or summary["controller_errors"] else 0


if __name__ == "__main__":
    sys.exit(main())
