"""The one write rule, command by command, each run for real: a file or folder that
koopsumo did not write is never deleted or overwritten; what koopsumo wrote is replaced
only with ``--overwrite``, and then only koopsumo's files (a user's added files stay);
``name`` is a name, not a path."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from koopsumo.data.events import write_events
from koopsumo.data.synthetic import synthetic_events
from koopsumo.writes import MANIFEST, check_name, record

ROOT = Path(__file__).resolve().parents[1]
SMALL = str(ROOT / "sumo_scenarios" / "small.yaml")
QUICK = ["--quiet"] + [
    x
    for kv in (
        "controller.type=none",
        "duration=2",
        "outputs.plots=false",
        "outputs.fcd=false",
        "outputs.parquet=false",
    )
    for x in ("--set", kv)
]


def snapshot(folder: Path) -> dict[str, bytes | None]:
    return {str(p.relative_to(folder)): (p.read_bytes() if p.is_file() else None) for p in sorted(folder.rglob("*"))}


def one_line_2(capsys, code: int, *needles: str) -> str:
    full = capsys.readouterr().err
    err = full.replace("\r", "\n").strip().splitlines()[-1] if full.strip() else ""
    assert code == 2, full
    assert err.startswith("error: ") and "Traceback" not in full and full.count("error: ") == 1, full
    for n in needles:
        assert n in err, err
    return err


@pytest.mark.parametrize("name", ["", " ", ".", "..", "../../x", "a/b", "/tmp/abs", "a\\b", ".hidden"])
def test_name_is_a_name_not_a_path(name, tmp_path, capsys, monkeypatch):
    from koopsumo.run import main

    monkeypatch.chdir(tmp_path)
    code = main([SMALL, *QUICK, "--set", f"name={name!s}" if name.strip() else f"name='{name}'"])
    one_line_2(capsys, code, "name: ")
    assert list(tmp_path.iterdir()) == []  # in particular no results/ left empty
    with pytest.raises(Exception, match="not allowed"):
        check_name(name)
    assert check_name("run_1.a-b") == "run_1.a-b"


def test_sweep_out_never_takes_a_users_folder_or_file(tmp_path, capsys, monkeypatch):
    from koopsumo.sweep import main

    spec = {
        "name": "w",
        "base": SMALL,
        "set": {
            "duration": 2,
            "controller.type": "none",
            "outputs.fcd": False,
            "outputs.plots": False,
            "outputs.parquet": False,
        },
        "grid": {"seed": [1]},
    }
    sw = tmp_path / "sw.yaml"
    sw.write_text(yaml.safe_dump(spec))
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "results.csv").write_text("my,table\n")
    before = snapshot(tmp_path)
    one_line_2(capsys, main([str(sw), "--out", str(mine), "--quiet"]), "holds no koopsumo output")
    one_line_2(capsys, main([str(sw), "--out", str(mine), "--quiet", "--overwrite"]), "holds no koopsumo output")
    monkeypatch.chdir(mine)
    one_line_2(capsys, main([str(sw), "--out", ".", "--quiet"]), "current folder")
    assert snapshot(tmp_path) == before
    out = tmp_path / "out"
    assert main([str(sw), "--out", str(out), "--quiet"]) == 0
    (out / "notes.txt").write_text("mine")
    assert main([str(sw), "--out", str(out), "--quiet"]) == 0  # the same sweep resumes (cached)
    other = sw.with_name("other.yaml")
    other.write_text(yaml.safe_dump({**spec, "name": "other"}))
    one_line_2(capsys, main([str(other), "--out", str(out), "--quiet"]), "--overwrite")
    assert main([str(other), "--out", str(out), "--quiet", "--overwrite"]) == 0
    assert (out / "notes.txt").read_text() == "mine"
    assert json.loads((out / "sweep.json").read_text())["name"] == "other"


def test_sweep_cache_does_not_trust_a_hand_made_run_folder(tmp_path, capsys):
    from koopsumo.sweep import run_sweep
    from koopsumo.sweeps.spec import expand_sweep

    spec = {
        "name": "c",
        "base": SMALL,
        "set": {"duration": 2, "outputs.fcd": False, "outputs.plots": False, "outputs.parquet": False},
        "grid": {"controller.type": ["none"]},
    }
    sweep = expand_sweep(spec, out=str(tmp_path / "o"))
    sweep.runs_dir.mkdir(parents=True)
    for d in (sweep.out, sweep.runs_dir):
        record(d, [])  # the sweep's own folders, as a first sweep leaves them
    fake = Path(sweep.tasks[0].out_dir)
    fake.mkdir(parents=True)
    (fake / "metrics.json").write_text(json.dumps({"partial": False, "controller": "none", "v_std": 0.0}))
    df = run_sweep(sweep, progress=False)
    assert df["status"].tolist() == ["failed"]  # not 'cached'; the run refuses the folder
    assert "holds no koopsumo output" in df["error"].iloc[0]
    assert json.loads((fake / "metrics.json").read_text())["v_std"] == 0.0  # untouched


def test_report_out_rule(tmp_path, capsys):
    from koopsumo.report.cli import main as report
    from koopsumo.run import main as run

    runs = tmp_path / "r"
    assert run([SMALL, "--out", str(runs), *QUICK]) == 0
    html = tmp_path / "rep.html"
    html.write_text("<p>my page</p>")
    one_line_2(capsys, report([str(runs), "--out", str(html)]), "not written by koopsumo")
    one_line_2(capsys, report([str(runs), "--out", str(html), "--overwrite"]), "not written by koopsumo")
    assert html.read_text() == "<p>my page</p>"
    one_line_2(capsys, report([str(runs), "--out", str(tmp_path)]), "is a folder")
    (tmp_path / "new_headline.csv").write_text("mine")  # the page's table name is taken
    one_line_2(capsys, report([str(runs), "--out", str(tmp_path / "new.html")]), "new_headline.csv")
    assert not (tmp_path / "new.html").exists()
    ok = tmp_path / "ok.html"
    assert report([str(runs), "--out", str(ok)]) == 0
    one_line_2(capsys, report([str(runs), "--out", str(ok)]), "--overwrite")
    assert report([str(runs), "--out", str(ok), "--overwrite"]) == 0
    assert (tmp_path / "new_headline.csv").read_text() == "mine"


def test_evaluate_out_rule(tmp_path, capsys):
    from koopsumo.evaluate import main

    write_events(synthetic_events(6, 120), tmp_path / "ev.parquet")
    (tmp_path / "m").mkdir()
    args = [
        "--data",
        f"events:{tmp_path / 'ev.parquet'}",
        "--models-dir",
        str(tmp_path / "m"),
        "--no-plots",
        "--calib-windows",
        "50",
        "--max-windows",
        "50",
    ]
    f = tmp_path / "file.txt"
    f.write_text("x")
    one_line_2(capsys, main([*args, "--out", str(f)]), "existing file")
    assert f.read_text() == "x"
    out = tmp_path / "o"
    assert main([*args, "--out", str(out)]) == 0
    capsys.readouterr()
    (out / "mine.txt").write_text("mine")
    one_line_2(capsys, main([*args, "--out", str(out)]), "--overwrite")
    assert main([*args, "--out", str(out), "--overwrite"]) == 0
    assert (out / "mine.txt").read_text() == "mine" and (out / "table2.csv").is_file()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_train_rule(tmp_path, capsys):
    from koopsumo.train import main

    write_events(synthetic_events(12, 70), tmp_path / "events.parquet")
    cfg = {
        "name": "tiny",
        "variant": "AdapKoopnet",
        "model": {"d_model": 16, "d_att": 4, "n_heads": 2},
        "data": {
            "type": "events",
            "path": "events.parquet",
            "stride": 2,
            "max_train_windows": 32,
            "max_eval_windows": 32,
        },
        "training": {"epochs": 1, "lr": 1e-3, "batch_size": 32, "seed": 0},
        "out_dir": "models",
        "work_dir": "work",
    }
    p = tmp_path / "train.yaml"
    p.write_text(yaml.safe_dump(cfg))
    mine = tmp_path / "models" / "tiny"
    mine.mkdir(parents=True)
    (mine / "paper.tex").write_text("mine")
    one_line_2(capsys, main([str(p)]), "holds no koopsumo output")
    (mine / "paper.tex").unlink()
    assert main([str(p)]) == 0
    (mine / "notes.txt").write_text("mine")
    one_line_2(capsys, main([str(p)]), "--overwrite")
    assert main([str(p), "--overwrite"]) == 0
    assert (mine / "notes.txt").read_text() == "mine" and (mine / MANIFEST).is_file()
    one_line_2(capsys, main([str(p), "--set", "name=../x"]), "name")
    one_line_2(capsys, main([str(p), "--set", "training..epochs=2"]), "empty part")


def test_generate_rule(tmp_path, capsys):
    pytest.importorskip("libsumo")
    from koopsumo.sim.generator import main

    cfg = {"n_scenarios": 1, "duration": 12, "vehicles_per_scenario": 2, "out": "ev.parquet"}
    p = tmp_path / "gen.yaml"
    p.write_text(yaml.safe_dump(cfg))
    (tmp_path / "ev.json").write_text("my notes")
    one_line_2(capsys, main([str(p)]), "not written by koopsumo")
    assert (tmp_path / "ev.json").read_text() == "my notes" and not (tmp_path / "ev.parquet").exists()
    (tmp_path / "ev.json").unlink()
    assert main([str(p)]) == 0
    one_line_2(capsys, main([str(p)]), "--overwrite")
    assert main([str(p), "--overwrite", "--set", "seed=1"]) == 0
    one_line_2(capsys, main([str(p), "--set", "name=../x"]), "name")
