"""No machine path in a shipped file (issue 26 item 5): every tracked text file under
trained_models/, sumo_scenarios/ and docs/ is free of absolute paths of one machine
(/work/..., /tmp/..., /home/..., /root/..., /Users/..., C:\\...), and the evaluator, which
writes trained_models/eval/*/eval.json, writes paths relative to the project."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from eval_fixture import write_field_csv

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ("trained_models", "sumo_scenarios", "docs")
#: an absolute path of one machine: a Unix home, scratch or work folder, or a Windows drive
MACHINE_PATH = re.compile(r"(?<![\w.~-])(/(work|tmp|home|root|Users|mnt|scratch)/|/var/folders/|\b[A-Za-z]:\\\\?\w)")
#: a line may show such a path as an example only when it says so on the same line
EXAMPLE_MARK = "machine-path-example"


def machine_paths(text: str) -> list[str]:
    """The lines of ``text`` with a machine path that is not marked as an example."""
    return [ln.strip() for ln in text.splitlines() if MACHINE_PATH.search(ln) and EXAMPLE_MARK not in ln]


def _tracked_text_files() -> list[Path]:
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z", *SHIPPED], cwd=ROOT, capture_output=True, check=True, text=True
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    files = []
    for name in filter(None, out.split("\0")):
        p = ROOT / name
        if not p.is_file():
            continue
        data = p.read_bytes()
        if b"\0" in data[:8192]:  # binary (weights, images)
            continue
        files.append(p)
    return files


def test_pattern_finds_machine_paths_and_spares_portable_ones() -> None:
    for bad in (
        '"/work/main/cache/x.parquet"',
        "-C /tmp/perf_base",
        "/home/me/data.csv",
        "'/root/x'",
        "/Users/me/x",
        r"C:\Users\me\x.csv",
        r'"C:\\data\\x.csv"',
    ):
        assert machine_paths(bad), bad
    for good in (
        "cache/sumo_events.parquet",
        "../shared/realdata/openacc",
        "trained_models/eval/tmp/x",
        "see koopsumo/work/notes",
        "http://example.org/home/x",
        "a ratio 3:1, time 12:30",
        f"/tmp/x  # {EXAMPLE_MARK}",
    ):
        assert not machine_paths(good), good


def test_no_machine_path_in_shipped_files() -> None:
    files = _tracked_text_files()
    assert any(p.name == "eval.json" for p in files)  # the scan sees the evaluation files
    hits = {str(p.relative_to(ROOT)): machine_paths(p.read_text(errors="replace")) for p in files}
    found = {name: lines[:3] for name, lines in hits.items() if lines}
    assert not found, f"absolute machine paths (write them relative to the repository root): {found}"


def test_evaluator_writes_paths_relative_to_the_project(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from koopsumo.evaluate import main as evaluate_main

    src = ROOT / "trained_models" / "Koopnet"
    if not (src / "card.json").is_file():
        pytest.skip("shipped models missing")
    project = tmp_path / "proj"
    for d in (project / "models", project / "data", tmp_path / "shared"):
        d.mkdir(parents=True)
    (project / "pyproject.toml").write_text("")
    data = write_field_csv(project / "data" / "pairs.csv")
    beside = write_field_csv(tmp_path / "shared" / "other.csv")  # a data folder beside the project
    model = project / "models" / "Koopnet"
    shutil.copytree(src, model)
    card = json.loads((model / "card.json").read_text())
    card["training_data"] = {"path": str(project / "cache" / "events.parquet")}
    (model / "card.json").write_text(json.dumps(card))
    out = project / "trained_models" / "eval" / "o"
    args = ["--data", f"field:{data}", "--calibrate-on", f"field:{beside}"]
    rc = evaluate_main([*args, "--models", str(model), "--out", str(out), "--no-plots", "--max-windows", "50"])
    assert rc == 0, capsys.readouterr().err
    text = (out / "eval.json").read_text()
    meta = json.loads(text)
    assert meta["data"]["path"] == "data/pairs.csv"
    assert meta["report"]["calibrate_on"]["path"] == "../shared/other.csv"
    assert meta["models"]["Koopnet"]["training_data"] == "cache/events.parquet"
    assert str(tmp_path) not in text
