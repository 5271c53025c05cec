"""The output folder: nothing of the user's is ever deleted or replaced without asking.

Each refusal is checked through the CLI (exit status 2, one line on stderr) and on
disk (the folder and its neighbours exactly as before, no staging folder left).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from koopsumo.run import main

ROOT = Path(__file__).resolve().parents[1]
SMALL = str(ROOT / "sumo_scenarios" / "small.yaml")
QUICK = [
    "--quiet",
    "--set",
    "controller.type=none",
    "--set",
    "duration=2",
    "--set",
    "outputs.plots=false",
    "--set",
    "outputs.fcd=false",
    "--set",
    "outputs.parquet=false",
]


def snapshot(folder: Path) -> dict[str, bytes | None]:
    """Every path under ``folder`` (itself included) with its bytes (None: a folder)."""
    out: dict[str, bytes | None] = {}
    for p in sorted([folder, *folder.rglob("*")]):
        out[str(p.relative_to(folder.parent))] = p.read_bytes() if p.is_file() else None
    return out


def refused(capsys, out: str, *extra: str) -> str:
    code = main([SMALL, "--out", out, *QUICK, *extra])
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert err.startswith("error: ") and "\n" not in err and "Traceback" not in err
    return err


def user_folder(tmp_path: Path) -> Path:
    d = tmp_path / "mine"
    (d / "sub").mkdir(parents=True)
    (d / "keep.txt").write_text("precious")
    (d / "sub" / "data.csv").write_text("a,b\n1,2\n")
    return d


def test_non_empty_folder_that_is_no_run_is_refused_untouched(tmp_path, capsys):
    d = user_folder(tmp_path)
    before = snapshot(tmp_path)
    for extra in ([], ["--overwrite"]):  # --overwrite never applies to a folder that is not a run
        err = refused(capsys, str(d), *extra)
        assert "holds no koopsumo output" in err
        assert snapshot(tmp_path) == before


def test_home_like_folder_is_refused(tmp_path, capsys, monkeypatch):
    home = user_folder(tmp_path)
    monkeypatch.setenv("HOME", str(home))
    before = snapshot(tmp_path)
    refused(capsys, "~")
    assert snapshot(tmp_path) == before


def test_existing_file_and_path_under_a_file_are_refused(tmp_path, capsys):
    f = tmp_path / "notes.txt"
    f.write_text("mine")
    before = snapshot(tmp_path)
    assert "existing file" in refused(capsys, str(f))
    assert "which is a file" in refused(capsys, str(f / "run"))
    assert snapshot(tmp_path) == before


def test_unwritable_place_is_a_clear_error(tmp_path, capsys):
    assert "cannot be created" in refused(capsys, "/proc/koopsumo-no-such/run")
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):  # root ignores the mode bits
            return
        before = snapshot(tmp_path)
        assert "cannot be created" in refused(capsys, str(ro / "run"))
        assert snapshot(tmp_path) == before
    finally:
        ro.chmod(0o700)


@pytest.mark.parametrize("content", [True, False])
def test_current_folder_is_refused_and_nothing_left(tmp_path, capsys, monkeypatch, content):
    work = tmp_path / "work"
    work.mkdir()
    if content:
        (work / "scenario_notes.txt").write_text("x")
    monkeypatch.chdir(work)
    before = snapshot(tmp_path)
    assert "current folder" in refused(capsys, ".")
    assert "current folder" in refused(capsys, str(tmp_path))  # a folder that contains it
    assert snapshot(tmp_path) == before  # in particular no '..partial' anywhere


def test_earlier_run_is_replaced_only_with_overwrite(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()  # an existing empty folder is used
    assert main([SMALL, "--out", str(out), *QUICK]) == 0
    first = snapshot(out)
    err = refused(capsys, str(out))
    assert "--overwrite" in err
    assert snapshot(out) == first
    assert main([SMALL, "--out", str(out), *QUICK, "--set", "duration=3", "--overwrite"]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["steps"] == 25 and m["partial"] is False
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no staging or old copy left


def test_run_folder_is_recognised_by_its_manifest_not_by_a_metrics_file(tmp_path, capsys):
    """A folder that merely holds a metrics.json (a paper folder with a copied one, or a
    hand-made partial one) is not koopsumo's: refused even with --overwrite, untouched."""
    out = tmp_path / "paper"
    (out / "figs").mkdir(parents=True)
    (out / "thesis.tex").write_text("\\section{x}")
    for doc in ('{"v_std": 1.0}', '{"partial": true, "error": "interrupted"}'):
        (out / "metrics.json").write_text(doc)
        before = snapshot(tmp_path)
        assert "holds no koopsumo output" in refused(capsys, str(out), "--overwrite")
        assert snapshot(tmp_path) == before


def test_overwrite_keeps_the_users_added_files(tmp_path, capsys):
    out = tmp_path / "run"
    assert main([SMALL, "--out", str(out), *QUICK]) == 0
    (out / "notes.txt").write_text("mine")
    (out / "figs").mkdir()
    (out / "figs" / "f.png").write_bytes(b"png")
    assert main([SMALL, "--out", str(out), *QUICK, "--set", "duration=3", "--overwrite"]) == 0
    assert (out / "notes.txt").read_text() == "mine" and (out / "figs" / "f.png").read_bytes() == b"png"
    assert json.loads((out / "metrics.json").read_text())["steps"] == 25
    # a file the user edited is the user's: the next --overwrite refuses to replace it
    (out / "timings.csv").write_text("my own edit")
    assert "which koopsumo did not write" in refused(capsys, str(out), "--overwrite")
    assert (out / "timings.csv").read_text() == "my own edit"


def test_failed_output_writing_leaves_nothing(tmp_path, capsys, monkeypatch):
    """A full disk while the outputs are written: one-line error, no folder, no staging."""
    from koopsumo.runtime import summary

    def full(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(summary, "write_json", full)
    err = refused(capsys, str(tmp_path / "run"))
    assert "No space left on device" in err
    assert list(tmp_path.iterdir()) == []
