"""Sweeps: grid expansion, validation, parallel runs, the table, resume, failures, Dask."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from koopsumo.errors import ConfigError
from koopsumo.runtime.outputs import STAGE_MARK
from koopsumo.sweep import main, run_sweep
from koopsumo.sweeps.spec import expand_sweep
from koopsumo.writes import MANIFEST, record

ROOT = Path(__file__).resolve().parents[1]
#: 8 vehicles, no FCD, no plots: a run takes well under a second of wall time
TINY = {"duration": 10, "vehicles.count": 8, "vehicles.truck_share": 0.25, "outputs.fcd": False, "outputs.plots": False}


def _spec(**kw) -> dict:
    spec = {
        "name": "t",
        "base": str(ROOT / "sumo_scenarios" / "large.yaml"),
        "set": dict(TINY),
        "grid": {"vehicles.penetration": [0.0, 0.25], "seed": [1, 2]},
    }
    spec.update(kw)
    return spec


def _write(tmp_path: Path, spec: dict) -> Path:
    p = tmp_path / "sweep.yaml"
    p.write_text(yaml.safe_dump(spec))
    return p


def test_grid_and_cases_expand_and_names_are_stable(tmp_path):
    spec = _spec(cases=[{"label": "a", "vehicles.placement": "front"}, {"label": "b", "vehicles.placement": "rear"}])
    sw = expand_sweep(spec, out=str(tmp_path), check_controllers=False)
    assert len(sw.tasks) == 8
    assert sw.param_keys == ["label", "vehicles.placement", "vehicles.penetration", "seed"]
    t = sw.tasks[1]
    assert t.params == {"label": "a", "vehicles.placement": "front", "vehicles.penetration": 0.0, "seed": 2}
    assert t.run_id.startswith("a_placement=front_penetration=0_seed=2-")
    assert t.data["vehicles"]["placement"] == "front" and t.data["duration"] == 10
    again = expand_sweep(spec, out=str(tmp_path / "elsewhere"), check_controllers=False)
    assert [x.run_id for x in again.tasks] == [x.run_id for x in sw.tasks]  # deterministic


def test_sweep_runs_and_writes_one_table(tmp_path):
    sw = expand_sweep(_spec(), out=str(tmp_path / "out"), workers=2)
    df = run_sweep(sw, progress=False)
    assert list(df["status"]) == ["ok"] * 4
    for col in [
        "run_id",
        "vehicles.penetration",
        "seed",
        "v_std",
        "h_std",
        "max_abs_accel",
        "min_gap",
        "collisions",
        "safety_interventions",
        "solver_failures",
        "ctrl_total_median_ms",
        "ctrl_total_p99_ms",
        "ctrl_total_mean_ms",
        "wall_s",
        "error",
        "out_dir",
    ]:
        assert col in df.columns, col
    assert df["v_std"].notna().all() and (df["collisions"] == 0).all()
    assert list(df["n_cav"]) == [0, 0, 2, 2]
    table = pd.read_parquet(tmp_path / "out" / "results.parquet")
    assert table["run_id"].tolist() == df["run_id"].tolist()
    assert pd.read_csv(tmp_path / "out" / "results.csv").shape[0] == 4
    assert not [p for p in (tmp_path / "out").rglob(".*") if p.name != MANIFEST]  # no temp or staging left
    m = json.loads((Path(df["out_dir"][0]) / "metrics.json").read_text())
    assert m["partial"] is False and m["v_std"] == pytest.approx(df["v_std"][0])


def test_resume_skips_finished_and_redoes_partial(tmp_path):
    runs = tmp_path / "runs"
    # a first sweep over part of the grid: its runs land in the folders the full sweep uses
    first = expand_sweep(
        _spec(grid={"vehicles.penetration": [0.0], "seed": [1, 2]}),
        out=str(tmp_path / "a"),
        runs_dir=str(runs),
        workers=2,
    )
    run_sweep(first, progress=False)
    done = {t.run_id: (runs / t.run_id / "metrics.json").stat().st_mtime_ns for t in first.tasks}
    full = expand_sweep(_spec(), out=str(tmp_path / "b"), runs_dir=str(runs), workers=2)
    # what a killed sweep leaves: a staging folder, and a run that ended early
    killed, partial = [t for t in full.tasks if t.run_id not in done]
    (runs / f".{killed.run_id}.partial").mkdir()
    (runs / f".{killed.run_id}.partial" / STAGE_MARK).write_text("")
    (runs / f".{killed.run_id}.partial" / "trajectories.csv").write_text("t,id\n0,x\n")
    (runs / partial.run_id).mkdir()
    (runs / partial.run_id / "metrics.json").write_text(json.dumps({"partial": True, "error": "interrupted"}))
    record(runs / partial.run_id, ["metrics.json"])
    df = run_sweep(full, progress=False).set_index("run_id")
    assert all(df.loc[r, "status"] == "cached" for r in done)
    assert df.loc[killed.run_id, "status"] == "ok" and df.loc[partial.run_id, "status"] == "ok"
    for r, mtime in done.items():
        assert (runs / r / "metrics.json").stat().st_mtime_ns == mtime  # not redone
    assert json.loads((runs / partial.run_id / "metrics.json").read_text())["partial"] is False
    assert [p.name for p in runs.glob(".*")] == [MANIFEST]


def test_killed_sweep_resumes_where_it_stopped(tmp_path):
    spec = _spec(set={**TINY, "duration": 60}, grid={"seed": [1, 2, 3, 4]}, workers=1)
    path = _write(tmp_path, spec)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "koopsumo.sweep", str(path), "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list((out / "runs").glob("[!.]*/metrics.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err  # 128 + SIGTERM's number, as the shell reports a kill
    finished = {
        p.parent.name: p.stat().st_mtime_ns
        for p in (out / "runs").glob("*/metrics.json")
        if json.loads(p.read_text())["partial"] is False
    }
    assert 1 <= len(finished) < 4
    status = pd.read_csv(out / "results.csv").set_index("run_id")["status"]
    assert set(status[status != "not_run"].index) >= set(finished)
    assert subprocess.run(cmd, cwd=ROOT, capture_output=True).returncode == 0
    df = pd.read_csv(out / "results.csv").set_index("run_id")
    assert len(df) == 4 and (df["status"] != "failed").all()
    assert sorted(df.index[df["status"] == "cached"]) == sorted(finished)
    for r, mtime in finished.items():
        assert (out / "runs" / r / "metrics.json").stat().st_mtime_ns == mtime


def test_failed_run_is_recorded_and_others_go_on(tmp_path):
    spec = _spec(grid={"seed": [1]}, cases=[{"label": "good"}, {"label": "bad", "controller.params": {"bogus": 1}}])
    sw = expand_sweep(spec, out=str(tmp_path), workers=2, check_controllers=False)
    df = run_sweep(sw, progress=False).set_index("label")
    assert df.loc["good", "status"] == "ok" and df.loc["good", "v_std"] > 0
    assert df.loc["bad", "status"] == "failed"
    assert "ConfigError" in df.loc["bad", "error"] and "\n" not in df.loc["bad", "error"]
    assert pd.isna(df.loc["bad", "v_std"])


@pytest.mark.parametrize(
    "patch,needle",
    [
        ({"gird": {}}, "sweep.gird: unknown key; allowed:"),
        ({"grid": {"vehicles.penetraton": [0.1]}}, "vehicles.penetraton: unknown key"),
        (
            {"grid": {"vehicles.penetration": [0.1, 1.5]}},
            "sweep run 1 (vehicles.penetration=1.5): vehicles.penetration: 1.5",
        ),
        ({"grid": {"seed": []}}, "sweep.grid.seed: empty list"),
        ({"grid": {"seed": 3}}, "sweep.grid.seed"),
        ({"grid": {"bad key": [1]}}, "is not a key"),
        ({"base": "nope.yaml"}, "sweep.base: 'nope.yaml' does not exist"),
        ({"grid": {"seed": [1]}, "cases": [{"controller.type": "warp_drive"}]}, "unknown controller 'warp_drive'"),
        (
            {"grid": {"seed": [1]}, "cases": [{"controller.params": {"x": 1}}]},
            "unknown key for 'none'; allowed: preset",
        ),
        ({"grid": {"seed": [1, 1]}}, "same scenario as run 0"),
        ({"workers": 0}, "sweep.workers: 0"),
    ],
)
def test_bad_sweep_yaml_is_one_line_exit_2(tmp_path, capsys, patch, needle):
    path = _write(tmp_path, _spec(**patch))
    out = tmp_path / "out"
    assert main([str(path), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and "\n" not in err and needle in err, err
    assert not out.exists()


def test_cli_bad_file_and_dry_run(tmp_path, capsys):
    assert main([str(tmp_path / "missing.yaml")]) == 2
    (tmp_path / "broken.yaml").write_text("grid: [unclosed\n")
    assert main([str(tmp_path / "broken.yaml")]) == 2
    path = _write(tmp_path, _spec())
    assert main([str(path), "--out", str(tmp_path / "o"), "--dry-run", "--set", "duration=5"]) == 0
    assert "4 runs valid" in capsys.readouterr().out
    with pytest.raises(ConfigError):
        expand_sweep({"base": {"vehicles": {"count": 3}}, "grid": {"head.omega": [-1]}})


def test_dask_local_cluster_runs_a_small_sweep(tmp_path):
    pytest.importorskip("dask.distributed")
    sw = expand_sweep(_spec(grid={"seed": [1, 2, 3]}), out=str(tmp_path), workers=2, engine="dask")
    df = run_sweep(sw, progress=False)
    assert list(df["status"]) == ["ok"] * 3 and df["v_std"].notna().all()
    assert (tmp_path / "results.parquet").is_file()
    again = run_sweep(sw, progress=False)  # resumable on this engine too
    assert list(again["status"]) == ["cached"] * 3


def test_local_workers_run_single_threaded(monkeypatch):
    from koopsumo.sweeps import worker

    for var in worker.THREAD_VARS:
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("MKL_NUM_THREADS", "3")  # a user's own setting is kept
    monkeypatch.setattr(worker.signal, "signal", lambda *a: None)
    monkeypatch.setattr(worker, "_STOP", None)
    monkeypatch.setattr(worker, "_STARTED", None)
    # keep PR_SET_PDEATHSIG off the pytest process
    monkeypatch.setattr(worker, "die_with_parent", lambda *a: False)
    worker.init_local_worker(None)
    assert os.environ["OMP_NUM_THREADS"] == "1" and os.environ["MKL_NUM_THREADS"] == "3"


def test_run_hash_follows_the_files_a_scenario_names(tmp_path):
    trace = tmp_path / "lead.csv"
    trace.write_text("t,speed\n0,25\n100,25\n")
    spec = {
        "base": {"vehicles": {"count": 3}, "duration": 10, "head": {"type": "trace", "file": "lead.csv"}},
        "grid": {"seed": [1]},
    }
    first = expand_sweep(spec, tmp_path, out=str(tmp_path / "o"), check_controllers=False).tasks[0]
    trace.write_text("t,speed\n0,25\n100,20\n")  # the same name, other data
    second = expand_sweep(spec, tmp_path, out=str(tmp_path / "o"), check_controllers=False).tasks[0]
    assert first.run_hash != second.run_hash


def test_parquet_engine_is_loaded_before_a_stop_signal_can_land_in_its_import():
    """A SIGTERM inside pandas' first import of the pyarrow engine (the sweep turns it into
    an exception) left its types half registered, and the table written on the way out
    failed with a traceback (exit 1, not 143); run_sweep loads the engine first."""
    code = (
        "import sys; from koopsumo.sweeps.results import load_parquet_engine; "
        "m = 'pandas.core.arrays.arrow.extension_types'; a = m in sys.modules; "
        "load_parquet_engine(); print(a, m in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "True"]
