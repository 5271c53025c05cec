"""Rebuild the ring-road files (needs the venv: netconvert from eclipse-sumo).

    python sumo_scenarios/ring/build.py

Writes, next to this script:

- ``ring.nod.xml`` / ``ring.edg.xml`` (plain XML) and ``ring_<L>.net.xml`` for every ring
  length L in LENGTHS [m], built by netconvert: two nodes, two half-circle single-lane
  edges ``top`` and ``bottom`` of L/2 each (speed limit 30 m/s), no internal junction
  lanes, so the lane length driven is exactly L;
- ``ring_cav<K>.rou.xml`` for K in 0..4 CAVs among 22 vehicles (IDM drivers of Stern et
  al.'s ring as the issue gives them: a = 1, b = 1.5 m/s^2, T = 1 s, s0 = 2 m, v0 = 30 m/s,
  delta = 4, length 5 m), CAVs spread evenly by index; ``ring_noisy_cav1.rou.xml``: the
  same with SUMO's EIDM drivers (estimation errors, reaction time 0.5 s);
  ``ring_trucks_cav2.rou.xml``: 18 cars, 3 trucks, 2 CAVs (a mixed ring).

Every vehicle departs at t = 0 at rest at a free random position on its first edge
(``departPos="random_free"``, drawn by SUMO from the run's seed), so each seed starts
from its own uneven spacing and the ring's stop-and-go wave forms by itself. Routes
repeat the loop (``repeat``), so the vehicles circle until the end of the run.
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import sumolib

HERE = Path(__file__).resolve().parent
LENGTHS = (220, 230, 240, 250, 260, 270, 280, 290, 300)
N_VEH = 22
HUMAN = 'accel="1" decel="1.5" emergencyDecel="9" minGap="2" tau="1" maxSpeed="30" delta="4" length="5"'
TRUCK = 'accel="0.8" decel="1.5" emergencyDecel="9" minGap="3" tau="1.5" maxSpeed="25" delta="4" length="12"'
EIDM = 'treaction="0.5" sigmaerror="0.1" sigmagap="0.1" sigmaleader="0.02" tpersestimate="10" tPersDrive="3"'


def write_net(length: float) -> Path:
    r = length / (2.0 * math.pi)

    def arc(a0: float, a1: float, k: int = 16) -> str:
        return " ".join(
            f"{r * math.cos(a0 + (a1 - a0) * i / k):.3f},{r * math.sin(a0 + (a1 - a0) * i / k):.3f}"
            for i in range(k + 1)
        )

    (HERE / "ring.nod.xml").write_text(
        f'<nodes>\n    <node id="n0" x="{r:.3f}" y="0"/>\n    <node id="n1" x="{-r:.3f}" y="0"/>\n</nodes>\n'
    )
    (HERE / "ring.edg.xml").write_text(
        "<edges>\n"
        f'    <edge id="top" from="n0" to="n1" numLanes="1" speed="30" length="{length / 2}" '
        f'shape="{arc(0.0, math.pi)}"/>\n'
        f'    <edge id="bottom" from="n1" to="n0" numLanes="1" speed="30" length="{length / 2}" '
        f'shape="{arc(math.pi, 2.0 * math.pi)}"/>\n'
        "</edges>\n"
    )
    net = HERE / f"ring_{int(length)}.net.xml"
    cmd = [
        sumolib.checkBinary("netconvert"),
        "-n",
        "ring.nod.xml",
        "-e",
        "ring.edg.xml",
        "-o",
        net.name,
        "--no-internal-links",
        "true",
        "--no-turnarounds",
        "true",
        "--no-warnings",
        "true",
    ]
    subprocess.run(cmd, check=True, cwd=HERE, capture_output=True)
    return net


def write_routes(name: str, n_cav: int, model: str = "IDM", extra: str = "", trucks: tuple[int, ...] = ()) -> Path:
    cav_idx = {round(i * N_VEH / n_cav) for i in range(n_cav)} if n_cav else set()
    lines = [
        "<routes>",
        f'    <vType id="human" carFollowModel="{model}" {HUMAN} {extra} speedDev="0" sigma="0"/>',
        f'    <vType id="truck" vClass="truck" carFollowModel="{model}" {TRUCK} {extra} speedDev="0" sigma="0"/>',
        f'    <vType id="cav" carFollowModel="{model}" {HUMAN} {extra} speedDev="0" sigma="0" color="0,120,255"/>',
        '    <route id="from_top" edges="top bottom" repeat="1000"/>',
        '    <route id="from_bottom" edges="bottom top" repeat="1000"/>',
    ]
    for k in range(N_VEH):
        typ = "cav" if k in cav_idx else ("truck" if k in trucks else "human")
        route = "from_top" if k < N_VEH // 2 else "from_bottom"
        lines.append(
            f'    <vehicle id="v{k:02d}" type="{typ}" route="{route}" depart="0" departPos="random_free" '
            'departSpeed="0"/>'
        )
    lines.append("</routes>")
    path = HERE / name
    path.write_text("\n".join(lines) + "\n")
    return path


def main() -> None:
    for length in LENGTHS:
        write_net(float(length))
    write_net(260.0)  # the plain XML files left behind describe the shipped 260 m ring
    for k in range(5):
        write_routes(f"ring_cav{k}.rou.xml", k)
    write_routes("ring_noisy_cav1.rou.xml", 1, model="EIDM", extra=EIDM)
    write_routes("ring_trucks_cav2.rou.xml", 2, trucks=(4, 12, 18))


if __name__ == "__main__":
    main()
