"""A scenario ``vtypes`` block that disagrees with the vTypes your network simulates is a
warning (every controller reads the network's own, ``obs.idm``); none without the block."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

RING = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "ring" / "ring.yaml"


def _warnings(tmp: Path, *sets: str) -> list[str]:
    cmd = [
        sys.executable,
        "-m",
        "koopsumo.run",
        str(RING),
        "--out",
        str(tmp / "run"),
        "--set",
        "duration=10",
        "--set",
        "sumo.warmup=0",
        "--set",
        "outputs.plots=false",
    ]
    for s in sets:
        cmd += ["--set", s]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-500:]
    return list(json.loads((tmp / "run" / "metrics.json").read_text()).get("warnings", []))


def test_disagreeing_vtypes_block_is_a_warning(tmp_path: Path) -> None:
    warn = [w for w in _warnings(tmp_path, "vtypes.car.T=1.5") if w.startswith("vtypes.car disagrees")]
    # the block is the paper's car with T 1.5: every key differs from the ring's drivers
    assert any("'human'" in w and "T 1.5 vs 1," in w and "s0 8.16 vs 2" in w for w in warn), warn


def test_no_vtypes_block_no_warning(tmp_path: Path) -> None:
    assert not [w for w in _warnings(tmp_path) if "disagrees" in w]
