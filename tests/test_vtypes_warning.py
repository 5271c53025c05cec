"""A scenario ``vtypes`` block that disagrees with the vTypes your network simulates is a
warning (every controller reads the network's own, ``obs.idm``); none without the block."""

from __future__ import annotations

from pathlib import Path

from test_wave_dampers import _ring_run


def _warnings(tmp: Path, *sets: str) -> list[str]:
    m = _ring_run(tmp, "none", "duration=10", "sumo.warmup=0", *sets)
    return list(m.get("warnings", []))


def test_disagreeing_vtypes_block_is_a_warning(tmp_path: Path) -> None:
    warn = [w for w in _warnings(tmp_path, "vtypes.car.T=1.5") if w.startswith("vtypes.car disagrees")]
    # the block is the paper's car with T 1.5: every key differs from the ring's drivers
    assert any("'human'" in w and "T 1.5 vs 1," in w and "s0 8.16 vs 2" in w for w in warn), warn


def test_no_vtypes_block_no_warning(tmp_path: Path) -> None:
    assert not [w for w in _warnings(tmp_path) if "disagrees" in w]
