from __future__ import annotations

import os
import signal
import subprocess

# as the CLIs do: one BLAS/OpenMP thread per process (small per-step problems)
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

# A shell that starts pytest in the background without job control (`cmd &` in a script)
# ignores SIGINT and SIGQUIT in it and in every child, `nohup` ignores SIGHUP, and a
# koopsumo run keeps an ignored signal ignored (koopsumo/runtime/signals.py). The tests
# that send these signals to a run must not depend on how pytest was started: give this
# process their default actions (Python's own handler for SIGINT), which its children
# inherit.
for _sig, _action in (("SIGINT", signal.default_int_handler), ("SIGQUIT", signal.SIG_DFL), ("SIGHUP", signal.SIG_DFL)):
    if hasattr(signal, _sig) and signal.getsignal(getattr(signal, _sig)) is signal.SIG_IGN:
        signal.signal(getattr(signal, _sig), _action)

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sumolib

from koopsumo.observation import Observation

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "sumo_scenarios"


@pytest.fixture
def small_yaml() -> Path:
    return SCENARIOS / "small.yaml"


@pytest.fixture
def large_yaml() -> Path:
    return SCENARIOS / "large.yaml"


def platoon_observation(
    sc: Any, speed: np.ndarray, gap: np.ndarray, accel: np.ndarray | None = None, t: float = 10.0, H: int = 40
) -> Observation:
    """The scenario's platoon (head first) with the given speeds, gaps (nan for the head)
    and accelerations, bumper to bumper from the head at 0, and H steps of the same state
    as history: a constructed observation for controllers without SUMO."""
    plat = sc.platoon()
    idm = [sc.vtypes.car.model_dump()] + [rv.idm.model_dump() for rv in plat]
    length = np.array([p["length"] for p in idm])
    accel = np.zeros(len(speed)) if accel is None else accel
    pos = -np.cumsum(np.concatenate([[0.0], length[:-1] + gap[1:]]))
    dv = np.concatenate([[0.0], speed[:-1] - speed[1:]])
    hist = np.stack([speed, np.nan_to_num(gap, nan=0.0), dv, accel, length], axis=1)
    return Observation(
        t=t,
        dt=sc.dt,
        ids=["head"] + [rv.vid for rv in plat],
        is_cav=np.array([False] + [rv.role == "cav" for rv in plat]),
        vtype=["car"] + [rv.type for rv in plat],
        length=length,
        pos=pos,
        speed=speed,
        accel=accel,
        gap=gap,
        dv=dv,
        history=np.repeat(hist[:, None, :], H, axis=1),
        speed_history=np.repeat(speed[:, None], H, axis=1),
        idm=idm,
    )


def netconvert(
    d: Path, name: str, nodes: str, edges: str, connections: str | None = None, no_turnarounds: bool = False
) -> Path:
    """Write plain-XML nodes, edges (and connections) into ``d`` as n.nod.xml, n.edg.xml,
    n.con.xml and build ``d / name`` from them with SUMO's netconvert; fails the test
    with netconvert's stderr when it does not succeed."""
    (d / "n.nod.xml").write_text(nodes)
    (d / "n.edg.xml").write_text(edges)
    cmd = [
        sumolib.checkBinary("netconvert"),
        "--node-files",
        str(d / "n.nod.xml"),
        "--edge-files",
        str(d / "n.edg.xml"),
    ]
    if connections is not None:
        (d / "n.con.xml").write_text(connections)
        cmd += ["--connection-files", str(d / "n.con.xml")]
    cmd += ["-o", str(d / name), "--no-warnings", "true"]
    if no_turnarounds:
        cmd += ["--no-turnarounds", "true"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    return d / name
