"""Inputs that used to run silently wrong or with a vague message are refused with one
clear line (exit 2, nothing written), unless the user opts in; real SUMO where SUMO is
involved."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from test_sumo_start import cli, make_city, write_run_yaml

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.errors import ConfigError, DataError

ROOT = Path(__file__).resolve().parents[1]
BASE = {"duration": 20, "vehicles": {"count": 3}}


def one_line_exit_2(res: tuple | subprocess.CompletedProcess, *needles: str) -> str:
    rc, err = (res.returncode, res.stderr) if hasattr(res, "returncode") else res[:2]
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2 and len(lines) == 1 and "Traceback" not in err, err
    for n in needles:
        assert n in lines[0], lines[0]
    return lines[0]


def _err(data: dict, base: Path = Path(".")) -> str:
    with pytest.raises(ConfigError) as e:
        scenario_from_dict(data, base)
    assert "\n" not in str(e.value)
    return str(e.value)


# ---- own network: vTypes and lanes -------------------------------------------------
@pytest.mark.parametrize(
    "cav,needles",
    [
        ({"vtype": "autonomous"}, ["sumo.cav.vtype", "'autonomous'", "car, cav", "allow_none"]),
        ({"share": 0.5, "of_vtype": ["car", "lorry"]}, ["sumo.cav.of_vtype", "'lorry'", "car, cav"]),
        ({"vtype": "mix"}, ["sumo.cav.vtype", "vTypeDistribution", "car, cav"]),
    ],
)
def test_cav_rule_naming_no_vtype_is_refused(tmp_path, cav, needles):
    make_city(tmp_path)
    yml = write_run_yaml(tmp_path)
    doc = yaml.safe_load(yml.read_text())
    doc["sumo"]["cav"] = cav
    yml.write_text(yaml.safe_dump(doc))
    one_line_exit_2(cli(str(yml), "--out", str(tmp_path / "out"), "--quiet"), *needles)
    assert not (tmp_path / "out").exists() and not (tmp_path / ".out.partial").exists()


def test_cav_rule_allow_none_runs_without_cavs(tmp_path):
    make_city(tmp_path)
    yml = write_run_yaml(tmp_path)
    doc = yaml.safe_load(yml.read_text())
    doc["sumo"]["cav"] = {"vtype": "autonomous", "allow_none": True}
    doc["duration"] = 10
    yml.write_text(yaml.safe_dump(doc))
    res = cli(str(yml), "--out", str(tmp_path / "out"), "--quiet")
    assert res.returncode == 0, res.stderr
    assert json.loads((tmp_path / "out" / "metrics.json").read_text())["partial"] is False


def test_lanes_naming_no_lane_is_refused(tmp_path):
    make_city(tmp_path)
    yml = write_run_yaml(tmp_path, lanes=["ab_0", "zz_9"])
    line = one_line_exit_2(cli(str(yml), "--out", str(tmp_path / "out"), "--quiet"), "sumo.lanes", "'zz_9'")
    assert "ab" in line and "bc" in line  # a few lanes or edges that exist
    assert not (tmp_path / "out").exists()


# ---- YAML --------------------------------------------------------------------------
def test_duplicate_key_in_a_scenario_is_refused(tmp_path):
    (tmp_path / "s.yaml").write_text("duration: 30\nvehicles:\n  count: 3\n  count: 5\nseed: 1\n")
    with pytest.raises(ConfigError, match=r"line 4: duplicate key 'count' \(first at line 3\)"):
        load_scenario(tmp_path / "s.yaml")
    one_line_exit_2(cli(str(tmp_path / "s.yaml"), "--out", str(tmp_path / "o")), "duplicate key 'count'", "line 4")
    assert not (tmp_path / "o").exists()


def test_duplicate_key_in_a_sweep_is_refused(tmp_path):
    (tmp_path / "base.yaml").write_text("duration: 10\nduration: 20\nvehicles: {count: 3}\n")
    (tmp_path / "sw.yaml").write_text(f"base: {tmp_path / 'sw_base.yaml'}\ngrid:\n  seed: [1]\n  seed: [2]\n")
    (tmp_path / "sw_base.yaml").write_text("vehicles: {count: 3}\n")
    res = subprocess.run(
        [sys.executable, "-m", "koopsumo.sweep", str(tmp_path / "sw.yaml"), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    one_line_exit_2(res, "duplicate key 'seed'", "line 4")
    (tmp_path / "sw.yaml").write_text(f"base: {tmp_path / 'base.yaml'}\ngrid: {{seed: [1]}}\n")
    res = subprocess.run(
        [sys.executable, "-m", "koopsumo.sweep", str(tmp_path / "sw.yaml"), "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
    )
    one_line_exit_2(res, "duplicate key 'duration'", "line 2")
    assert not (tmp_path / "o").exists()


def test_nan_and_infinite_numbers_are_refused():
    assert _err({**BASE, "duration": float("nan")}) == "duration: nan must be a finite number"
    assert "must be a finite number" in _err({**BASE, "head": {"type": "constant", "v0": float("inf")}})
    assert "initial_speed: nan must be a finite number" == _err({**BASE, "initial_speed": float("nan")})


# ---- head traces -------------------------------------------------------------------
def _trace(tmp_path: Path, text: str, **head) -> dict:
    (tmp_path / "lead.csv").write_text(text)
    return {**BASE, "initial_speed": 25, "head": {"type": "trace", "file": "lead.csv", **head}}


def test_trace_that_is_a_folder(tmp_path):
    (tmp_path / "lead.csv").mkdir()
    assert "is a folder, expected a CSV file" in _err({**BASE, "head": {"type": "trace", "file": "lead.csv"}}, tmp_path)


def test_trace_with_nan_names_row_and_column(tmp_path):
    msg = _err(_trace(tmp_path, "t,speed\n0,25\n1,24.5\n2,nan\n3,24\n"), tmp_path)
    assert "row 3, column speed is 'nan'" in msg
    msg = _err(_trace(tmp_path, "t,speed\n0,25\nx,24.5\n"), tmp_path)
    assert "row 2, column t is 'x'" in msg


def test_trace_starting_far_from_initial_speed(tmp_path):
    text = "t,speed\n0,4\n10,6\n30,8\n"
    msg = _err(_trace(tmp_path, text), tmp_path)
    assert "starts at 4.00 m/s but initial_speed is 25" in msg and "allow_jump" in msg and "auto" in msg
    scenario_from_dict(_trace(tmp_path, text, allow_jump=True), tmp_path)  # opted in
    sc = scenario_from_dict({**_trace(tmp_path, text), "initial_speed": "auto"}, tmp_path)
    assert sc.initial_speed == pytest.approx(4.0)
    sc = scenario_from_dict({**_trace(tmp_path, text, time_offset=10), "initial_speed": "auto"}, tmp_path)
    assert sc.initial_speed == pytest.approx(6.0)  # the speed at t = 0 of the run
    scenario_from_dict({**_trace(tmp_path, text), "initial_speed": 4.8}, tmp_path)  # within 1 m/s


# ---- model cards -------------------------------------------------------------------
@pytest.fixture
def nan_model(tmp_path) -> Path:
    d = tmp_path / "NaNKoopnet"
    shutil.copytree(ROOT / "trained_models" / "AdapKoopnet", d)
    card = json.loads((d / "card.json").read_text())
    card["normalization"]["x_std"][2] = float("nan")
    (d / "card.json").write_text(json.dumps(card))
    return d


def test_model_card_with_nan_normalisation_is_refused(nan_model, tmp_path):
    from koopsumo.models.export import load_model

    with pytest.raises(DataError, match=r"normalization.x_std = .*nan.* is not allowed"):
        load_model(nan_model, backend="numpy")
    res = cli(
        "sumo_scenarios/small.yaml",
        "--out",
        str(tmp_path / "o"),
        "--quiet",
        "--set",
        "duration=2",
        "--set",
        "controller.type=adapkooppc",
        "--set",
        f"controller.params.model={nan_model}",
    )
    one_line_exit_2(res, "normalization.x_std")
    assert not (tmp_path / "o").exists()


# ---- deep_lcc data cache -----------------------------------------------------------
def test_deep_lcc_says_where_it_caches(tmp_path, monkeypatch, capfd):
    from koopsumo.control.deep_lcc.data import data_spec, load_or_collect

    monkeypatch.setenv("KOOPSUMO_CACHE", str(tmp_path / "cache"))
    sc = scenario_from_dict({"duration": 10, "vehicles": {"order": [{"role": "cav"}, {"role": "hdv"}]}})
    _arrays, path, cached = load_or_collect(data_spec(sc, T=40, v_star=15.0, seed=1, k_s=0.1, k_v=0.2))
    assert not cached and path.parent == tmp_path / "cache" / "deep_lcc" and path.is_file()
    err = capfd.readouterr().err
    assert f"deep_lcc: offline data cached in {path}" in err and "KOOPSUMO_CACHE" in err


@pytest.mark.parametrize(
    ("module", "args", "needle"),
    [
        ("koopsumo.train", ["missing.yaml"], "missing.yaml"),
        ("koopsumo.generate", ["missing.yaml"], "missing.yaml"),
        ("koopsumo.report", ["missing_run"], "missing_run"),
        ("koopsumo.train", ["missing.yaml", "--set", "no_equals"], "expected key=value"),
        ("koopsumo.models.distill", ["--teacher", "t", "--config", "c", "--out", "o", "--noise", "1,2"], "--noise"),
    ],
)
def test_commands_refuse_bad_input_in_one_line(module, args, needle, tmp_path, capsys):
    import importlib

    main = importlib.import_module(module).main
    rc = main([str(tmp_path / a) if a.startswith("missing") else a for a in args])
    err = capsys.readouterr().err
    one_line_exit_2((rc, err), "error:", needle)
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("extra", [[], ["--set", "seed=3"]])
def test_generator_refuses_a_bad_config_with_and_without_set(extra, tmp_path, capsys):
    from koopsumo.sim.generator import main

    cfg = tmp_path / "gen.yaml"
    cfg.write_text("n_scenarios: 0\n")
    rc = main([str(cfg), *extra])
    one_line_exit_2((rc, capsys.readouterr().err), "n_scenarios", str(cfg))
