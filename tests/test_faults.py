"""Fault-injection matrix over the CLI run and sweep paths, all in subprocesses with the
real simulator: SIGTERM / SIGINT at a chosen step, kill -9 of the sweep process and of
a worker, an unwritable output folder, a corrupt sweep cache entry, a model folder
swapped during a sweep.

Faults are injected by the test controller ``_fault`` (tests/faults/sitecustomize.py)
at a fixed step, so each case is deterministic (no sleeps). Each case asserts the exit
status, the ``partial`` flag, that no finished result is lost, that nothing is
half-written, and that no process is left behind (every process the case starts
carries a tag in its environment; /proc is searched for it).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import pandas as pd
import pytest
import yaml

from koopsumo.writes import MANIFEST

ROOT = Path(__file__).resolve().parents[1]
FAULTS = ROOT / "tests" / "faults"
LARGE = ROOT / "sumo_scenarios" / "large.yaml"
#: 8 vehicles, 2 CAVs, 4 s (33 steps), nothing but metrics and tables written
TINY = {
    "duration": 4,
    "vehicles.count": 8,
    "vehicles.penetration": 0.25,
    "outputs.fcd": False,
    "outputs.plots": False,
    "outputs.parquet": False,
    "controller.type": "_fault",
}
SEEDS = [1, 2, 3, 4]
COMPARED = ["v_std", "h_std", "min_gap", "mean_speed", "collisions", "safety_interventions", "fuel_l"]


# ---- harness -----------------------------------------------------------------------
def _env(tag: str, fault: str | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "KOOPSUMO_TEST_FAULT"}
    env["PYTHONPATH"] = os.pathsep.join([str(FAULTS), env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env["KOOPSUMO_TEST_TAG"] = tag
    if fault:
        env["KOOPSUMO_TEST_FAULT"] = fault
    return env


def tagged(tag: str) -> list[int]:
    """Live (not zombie) processes whose environment carries ``tag``."""
    needle = f"KOOPSUMO_TEST_TAG={tag}".encode()
    pids = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            if needle not in (d / "environ").read_bytes():
                continue
            state = (d / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state not in ("Z", "X"):
            pids.append(int(d.name))
    return pids


def none_left(tag: str, timeout: float = 10.0) -> list[int]:
    """Poll until no tagged process is alive; the ones still alive after ``timeout``."""
    deadline = time.monotonic() + timeout
    left = tagged(tag)
    while left and time.monotonic() < deadline:
        time.sleep(0.05)
        left = tagged(tag)
    return left


def cli(module: str, args: list[str], fault: str | None = None, timeout: float = 180) -> tuple[int, str, str]:
    """Run ``python -m <module> args``; return (exit status, stderr, tag) as soon as the
    process itself has ended (its output goes to files: a pipe would also wait for any
    process left behind that holds it)."""
    tag = uuid.uuid4().hex
    with tempfile.TemporaryFile("w+") as err, tempfile.TemporaryFile("w+") as out:
        proc = subprocess.Popen(
            [sys.executable, "-m", module, *args], cwd=ROOT, env=_env(tag, fault), stdout=out, stderr=err, text=True
        )
        rc = proc.wait(timeout=timeout)
        err.seek(0)
        return rc, err.read(), tag


def sweep_file(d: Path, **extra) -> Path:
    spec = {"name": "faults", "base": str(LARGE), "set": dict(TINY), "grid": {"seed": SEEDS}, "workers": 2}
    spec["set"].update(extra)
    (d / "sweep.yaml").write_text(yaml.safe_dump(spec))
    return d / "sweep.yaml"


def sweep(yml: Path, out: Path, fault: str | None = None) -> tuple[int, str, str]:
    return cli("koopsumo.sweep", [str(yml), "--out", str(out), "--quiet"], fault)


def run_folders(out: Path) -> dict[str, dict]:
    """Every visible run folder's metrics.json; fails when one is half-written."""
    found = {}
    for d in sorted((out / "runs").iterdir()):
        if d.name.startswith("."):
            continue  # a staging folder (a run killed before it finished), never taken as a run
        m = json.loads((d / "metrics.json").read_text())  # raises when missing or truncated
        assert isinstance(m.get("partial"), bool), d
        found[d.name] = m
    return found


def complete(out: Path) -> dict[str, tuple[int, dict]]:
    """run id -> (metrics.json mtime, metrics) of the complete runs."""
    return {
        r: ((out / "runs" / r / "metrics.json").stat().st_mtime_ns, m)
        for r, m in run_folders(out).items()
        if m["partial"] is False
    }


def table(out: Path) -> pd.DataFrame:
    return pd.read_csv(out / "results.csv").set_index("run_id")


def same_results(df: pd.DataFrame, ref: pd.DataFrame) -> None:
    assert sorted(df.index) == sorted(ref.index)
    pd.testing.assert_frame_equal(df.loc[ref.index, COMPARED], ref[COMPARED], check_exact=True)


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> pd.DataFrame:
    """The sweep run once, undisturbed: what every resumed sweep must reproduce."""
    d = tmp_path_factory.mktemp("reference")
    rc, err, tag = sweep(sweep_file(d), d / "out")
    assert rc == 0, err
    df = table(d / "out")
    assert (df["status"] == "ok").all() and len(df) == len(SEEDS)
    assert none_left(tag) == []
    return df


def resume_and_check(yml: Path, out: Path, before: dict[str, tuple[int, dict]], ref: pd.DataFrame) -> None:
    """Resume: exit 0, finished runs kept byte for byte (cached), the rest redone, every
    result equal to the undisturbed sweep's, nothing left staged, no process left."""
    rc, err, tag = sweep(yml, out)
    assert rc == 0, err
    df = table(out)
    assert set(df["status"]) <= {"ok", "cached"}
    assert sorted(df.index[df["status"] == "cached"]) == sorted(before)
    for r, (mtime, _m) in before.items():
        assert (out / "runs" / r / "metrics.json").stat().st_mtime_ns == mtime
    same_results(df, ref)
    assert not [p for p in (out / "runs").iterdir() if p.name.startswith(".") and p.name != MANIFEST]
    assert none_left(tag) == []


# ---- the CLI run -------------------------------------------------------------------
RUN_ARGS = [str(LARGE), "--quiet"] + [a for k, v in TINY.items() for a in ("--set", f"{k}={v}")]


@pytest.mark.parametrize("sig,step", [("SIGTERM", 15), ("SIGINT", 1), ("SIGINT", 15), ("SIGINT", 33)])
def test_run_signal_at_a_step_ends_partial(tmp_path, sig, step):  # the first, a middle and the last of 33 steps
    out = tmp_path / "run"
    rc, err, tag = cli("koopsumo.run", RUN_ARGS + ["--out", str(out)], f"step={step},signal={sig},target=self")
    assert none_left(tag) == []
    assert rc != 0, err
    m = json.loads((out / "metrics.json").read_text())
    assert m["partial"] is True, m.get("error")
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no staging left


def test_run_into_an_unwritable_folder_is_a_clean_error(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder\n")
    rc, err, tag = cli("koopsumo.run", RUN_ARGS + ["--out", str(blocker / "run")])
    assert none_left(tag) == []
    assert rc == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert blocker.read_text() == "not a folder\n" and sorted(tmp_path.iterdir()) == [blocker]


# ---- the sweep ---------------------------------------------------------------------
@pytest.mark.parametrize("sig,extra", [("SIGINT", ""), ("SIGTERM", ",ignore=SIGTERM")], ids=["SIGINT", "SIGTERM"])
def test_sweep_signal_at_a_step_keeps_finished_runs(tmp_path, reference, sig, extra):
    """The sweep process gets the signal at step 15 of the seed-3 run (sent from its
    worker; with SIGTERM that run then ignores the SIGTERM the sweep passes on, as a run
    whose controller swallowed it): exit 128 + the signal (130, 143), runs in progress end partial, whatever
    they made of the signal, and are redone on resume."""
    yml, out = sweep_file(tmp_path), tmp_path / "out"
    rc, err, tag = sweep(yml, out, f"step=15,signal={sig},target=parent,seed=3{extra}")
    assert none_left(tag) == []
    assert rc == (130 if sig == "SIGINT" else 143), err
    folders, before = run_folders(out), complete(out)
    # the run in progress is not complete: partial, or only its staging folder is left
    assert not any(r.startswith("seed=3-") and not m["partial"] for r, m in folders.items())
    status = table(out)["status"]
    assert set(status[status == "ok"].index) == set(before)  # every complete run is in the table
    assert len(before) < len(SEEDS)
    resume_and_check(yml, out, before, reference)


def test_sweep_parent_killed_leaves_no_worker(tmp_path):
    """kill -9 of the sweep process at step 15 of the seed-3 run, while the seed-4 run
    is past its step 5 in the other worker: both workers die at once (none keeps
    writing, none blocks on a pipe); a resume completes, keeping the finished runs.
    (30 s runs: with shorter ones the worker left behind before the fix did not show.)"""
    yml, out = sweep_file(tmp_path, duration=30), tmp_path / "out"
    flag = tmp_path / "seed4_running"
    rc, err, tag = sweep(
        yml, out, f"seed=4,step=5,touch={flag};seed=3,step=15,wait={flag},signal=SIGKILL,target=parent"
    )
    assert rc == -9, err
    assert none_left(tag) == []
    before = complete(out)
    assert sorted(r.split("-")[0] for r in before) == ["seed=1", "seed=2"]
    assert not any(m["partial"] is False for r, m in run_folders(out).items() if r not in before)
    rc, err, tag = sweep(yml, out)
    assert rc == 0, err
    df = table(out)
    assert sorted(df.index[df["status"] == "cached"]) == sorted(before)
    assert (df.loc[[r for r in df.index if r not in before], "status"] == "ok").all()
    for r, (mtime, _m) in before.items():
        assert (out / "runs" / r / "metrics.json").stat().st_mtime_ns == mtime
    assert not [p for p in (out / "runs").iterdir() if p.name.startswith(".") and p.name != MANIFEST]
    assert none_left(tag) == []


def test_sweep_worker_killed_is_run_again(tmp_path, reference):
    """kill -9 of the worker running the seed-3 run: that run (and any beside it) runs
    again in a fresh pool; the sweep completes with the undisturbed results."""
    yml, out = sweep_file(tmp_path), tmp_path / "out"
    rc, err, tag = sweep(yml, out, f"step=15,signal=SIGKILL,target=self,seed=3,once={tmp_path / 'hit'}")
    assert none_left(tag) == []
    assert rc == 0, err
    df = table(out)
    assert (df["status"] == "ok").all(), df["error"].tolist()
    same_results(df, reference)
    assert (tmp_path / "hit").exists()  # the worker was killed
    assert all(m["partial"] is False for m in run_folders(out).values())


def test_sweep_into_an_unwritable_folder_is_a_clean_error(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    rc, err, tag = sweep(sweep_file(tmp_path), blocker / "out")
    assert none_left(tag) == []
    assert rc == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert blocker.read_text() == "x"


@pytest.fixture
def small_disk(tmp_path) -> Path:
    """A 160 KB tmpfs: room for the sweep's files and about one run (needs mount rights)."""
    d = tmp_path / "disk"
    d.mkdir()
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=160k", "tmpfs", str(d)], capture_output=True)
    if res.returncode != 0:
        pytest.skip("cannot mount a small tmpfs here (needs root)")
    yield d
    subprocess.run(["umount", "-l", str(d)], capture_output=True)


def test_sweep_on_a_full_disk_stops_cleanly(tmp_path, small_disk):
    """The disk fills up during the sweep: one line, exit 1, the workers stopped, the run
    that finished is intact, nothing half-written is visible, no temporary file left."""
    yml = sweep_file(tmp_path)
    spec = yaml.safe_load(yml.read_text())
    spec["workers"] = 1
    yml.write_text(yaml.safe_dump(spec))
    out = small_disk / "out"
    rc, err, tag = sweep(yml, out)
    assert none_left(tag) == []
    lines = [ln for ln in err.splitlines() if ln.strip() and "resource_tracker" not in ln and "warnings.warn" not in ln]
    assert rc == 1 and "Traceback" not in err and len(lines) == 1 and "No space left" in lines[0], err
    finished = complete(out)  # every visible run folder is readable (run_folders asserts it)
    for r in finished:
        assert (out / "runs" / r / "trajectories.csv").stat().st_size > 0
    assert not [p for p in out.rglob("*.tmp")]


def test_corrupt_cache_entries_are_redone(tmp_path, reference):
    """Finished run folders whose metrics.json was damaged afterwards (truncated, not a
    mapping, binary) are not taken as complete: the resume redoes exactly those."""
    yml, out = sweep_file(tmp_path), tmp_path / "out"
    ref_out = Path(reference["out_dir"].iloc[0]).parents[1]
    shutil.copytree(ref_out, out)  # the finished sweep's folder, as it was left
    folders = sorted(p for p in (out / "runs").iterdir() if not p.name.startswith("."))
    text = (folders[0] / "metrics.json").read_text()
    for folder, bad in zip(
        folders, [text[: len(text) // 2].encode(), b"[1, 2]", b"\x00\xff\xfe garbage"], strict=False
    ):
        (folder / "metrics.json").write_bytes(bad)
    rc, err, tag = sweep(yml, out)
    assert rc == 0, err
    df = table(out)
    assert df["status"].tolist() == ["ok", "ok", "ok", "cached"]  # the three damaged ones redone
    same_results(df, reference)
    assert none_left(tag) == []


def test_model_folder_swapped_during_a_sweep(tmp_path):
    """The folder a run names (its model) is replaced at step 15 of the seed-2 run: no
    result is stored under the old folder's hash that the new folder made; the finished
    runs stay; a resume runs everything with the new folder."""
    model = tmp_path / "model"
    model.mkdir()
    (model / "gain.txt").write_text("0.5")
    (tmp_path / "model.new").mkdir()
    (tmp_path / "model.new" / "gain.txt").write_text("0.9")
    yml, out = sweep_file(tmp_path, **{"controller.params": {"model": str(model)}}), tmp_path / "out"
    spec = yaml.safe_load(yml.read_text())
    spec["workers"] = 1  # runs in order: seed 1 done, seed 2 in progress, seeds 3, 4 after the swap
    yml.write_text(yaml.safe_dump(spec))
    rc, err, tag = sweep(yml, out, f"step=15,swap={model},seed=2")
    assert none_left(tag) == []
    assert rc == 1, err
    df = table(out)
    assert df["status"].tolist() == ["ok", "failed", "failed", "failed"], df["error"].tolist()
    assert all("changed after the sweep started" in e for e in df["error"].iloc[1:])
    finished = complete(out)
    assert list(finished) == [df.index[0]]
    rc, err, tag = sweep(yml, out)  # new folder -> new hashes: every run redone with it
    assert rc == 0, err
    again = table(out)
    assert (again["status"] == "ok").all() and not set(again.index) & set(df.index)
    assert (out / "runs" / df.index[0] / "metrics.json").is_file()  # the old finished run is kept
