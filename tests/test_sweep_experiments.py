"""The shipped sweep YAMLs validate, and an experiment script runs end to end (--quick)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from koopsumo.sweeps.spec import load_sweep

ROOT = Path(__file__).resolve().parents[1]
SWEEPS = sorted((ROOT / "sumo_scenarios" / "sweeps").glob("*.yaml"))


@pytest.mark.parametrize("path", SWEEPS, ids=[p.stem for p in SWEEPS])
def test_shipped_sweeps_validate(path, tmp_path):
    # controllers are checked when the sweep runs (a trained model may not be present here)
    sw = load_sweep(path, out=str(tmp_path), check_controllers=False)
    assert len(sw.tasks) >= 3 and len({t.run_id for t in sw.tasks}) == len(sw.tasks)
    assert "seed" in sw.param_keys


def test_trace_is_the_documented_openacc_window():
    tr = pd.read_csv(ROOT / "sumo_scenarios" / "traces" / "openacc_platoon3_leader.csv")
    assert tr["t"].iloc[0] == 0 and tr["t"].iloc[-1] >= 180
    assert abs(tr.loc[tr["t"] < 5, "speed"].mean() - 25.0) < 1e-3
    assert 16 < tr["speed"].min() < 17 and tr["speed"].max() < 25.5


@pytest.mark.slow
def test_penetration_experiment_quick(tmp_path):
    cmd = [
        sys.executable,
        str(ROOT / "experiments" / "fig11_penetration.py"),
        "--quick",
        "--duration",
        "6",
        "--controller",
        "none",
        "--workers",
        "2",
        "--root",
        str(tmp_path),
    ]
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert res.returncode == 0, res.stderr[-2000:]
    d = tmp_path / "fig11_penetration"
    for name in ["table.csv", "table.md", "fig11_time_space.png", "fig11_metrics.png", "sweep/results.parquet"]:
        assert (d / name).is_file(), name
    table = pd.read_csv(d / "table.csv")
    assert sorted(table["vehicles.penetration"]) == [0.0, 0.1, 0.2, 0.3]
    assert (table["n_runs"] == 1).all() and "v_std_min" in table and "v_std_max" in table
    assert "Command: `" in (d / "table.md").read_text()
