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


def test_paired_table_pairs_by_seed_and_labels_parameter_variants(tmp_path):
    sys.path.insert(0, str(ROOT / "experiments"))
    try:
        import paired_table
    finally:
        sys.path.pop(0)
    cols = ["run_id", "status", "error", "seed", "controller.type", "sumo.cav.share", "v_std", "out_dir"]
    rows = [
        ["a", "ok", "", 1, "none", 0.0, 2.0, "x"],
        ["b", "ok", "", 2, "none", 0.0, 4.0, "x"],
        ["c", "ok", "", 1, "adapkooppc", 0.3, 1.0, "x"],
        ["d", "ok", "", 2, "adapkooppc", 0.3, 3.0, "x"],
        ["e", "ok", "", 1, "adapkooppc", 0.3, 1.5, "x"],
        ["f", "failed", "boom", 2, "adapkooppc", 0.3, 9.0, "x"],
    ]
    df = pd.DataFrame(rows, columns=cols)
    df["controller.params.v_ref_ramp_decel"] = [None, None, None, None, 3.0, 3.0]
    p = paired_table.paired(df, ("v_std",))
    assert list(p["params"]) == ["-", "-", "v_ref_ramp_decel=3"]  # the failed run is left out
    assert p["v_std"].tolist() == pytest.approx([-50.0, -25.0, -25.0])  # each against its own seed's none
    md = paired_table.markdown(p, ("v_std",))
    assert "| adapkooppc | - | 0.3 | mean ± std | -37.5 ± 17.7 % |" in md
    assert "| adapkooppc | v_ref_ramp_decel=3 | 0.3 | 1 | -25.0 % |" in md
