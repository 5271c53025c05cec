"""Issue 27's findings, one test each, run for real: every input gets an answer (one
line and exit 2, a warning, or documented behaviour), never a traceback, never silence."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import netconvert

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.errors import ConfigError, DataError
from koopsumo.run import main as run_main

ROOT = Path(__file__).resolve().parents[1]
SMALL = str(ROOT / "sumo_scenarios" / "small.yaml")
SETS = ("duration=2", "outputs.plots=false", "outputs.fcd=false", "outputs.parquet=false")
QUICK = ["--quiet"] + [x for kv in SETS for x in ("--set", kv)]


def err_line(capsys) -> str:
    full = capsys.readouterr().err
    assert "Traceback" not in full, full
    lines = [ln for ln in full.replace("\r", "\n").splitlines() if ln.startswith("error: ")]
    assert len(lines) == 1, full
    return lines[0]


# ---- overrides: one parser -------------------------------------------------------------
def test_override_into_a_default_block_keeps_its_other_keys():
    sc = load_scenario(SMALL, ["vtypes.car.T=1.5"])
    assert sc.vtypes.car.T == 1.5 and sc.vtypes.car.a == 1.13  # the default car, T changed
    sc = load_scenario(SMALL, ["head.depth=7", "head.type=brake"])
    assert sc.head.type == "brake" and sc.head.depth == 7.0


def test_sweep_case_may_switch_the_head_type():
    from koopsumo.sweeps.spec import expand_sweep

    raw = {"name": "h", "base": SMALL, "cases": [{"head.type": "brake"}, {"head.type": "brake", "head.depth": 4}]}
    tasks = expand_sweep(raw, ".", check_controllers=False).tasks
    assert [t.data["head"] for t in tasks] == [{"type": "brake"}, {"type": "brake", "depth": 4}]
    for bad in ("head..depth", "head.depth."):
        with pytest.raises(ConfigError, match="empty part"):
            expand_sweep({**raw, "cases": [{bad: 3}]}, ".", check_controllers=False)


@pytest.mark.parametrize("key", ["seed", "duration", "vehicles.seed"])
def test_a_bool_is_not_a_number(key):
    with pytest.raises(ConfigError, match=rf"{key}: true is not allowed"):
        load_scenario(SMALL, [f"{key}=true"])


def test_scenario_path_that_is_a_folder_or_huge(tmp_path):
    with pytest.raises(ConfigError, match="is a folder"):
        load_scenario(tmp_path)
    big = tmp_path / "big.yaml"
    big.write_text("x:\n" + "  - 1\n" * 600_000)  # 3.6 MB of list items
    t0 = time.perf_counter()
    with pytest.raises(ConfigError, match=r"3\.6 MB; allowed: at most 2 MB"):
        load_scenario(big)
    assert time.perf_counter() - t0 < 5.0  # refused before it is parsed


# ---- user controllers (module:Class) -------------------------------------------------
GOOD = """
from koopsumo.control.base import ZeroTimingMixin
class C(ZeroTimingMixin):
    name = "c"
    def __init__(self, params, scenario):
        pass
    def reset(self, obs):
        pass
    def act(self, obs):
        return {vid: ACT for vid, cav in zip(obs.ids, obs.is_cav) if cav}
"""
BROKEN = {
    "raises_init": ("class C:\n    def __init__(self, p, s):\n        raise RuntimeError('boom')\n", "boom"),
    "syntax": ("class C(:\n    pass\n", "SyntaxError"),
    "raises_import": ("raise ValueError('no config file')\nclass C: pass\n", "no config file"),
    "exits_init": ("class C:\n    def __init__(self, p, s):\n        raise SystemExit(0)\n", "SystemExit"),
    "no_reset": (GOOD.replace("    def reset(self, obs):\n        pass\n", "").replace("ACT", "1.0"), "no reset()"),
}


@pytest.fixture()
def user_modules(tmp_path, monkeypatch):
    for name, (src, _) in BROKEN.items():
        (tmp_path / f"u_{name}.py").write_text(src)
    for name, act in (("text", "'fast'"), ("exits", "__import__('sys').exit(0)"), ("ghost", "obs.speed[1]")):
        src = GOOD.replace("ACT", act)
        if name == "ghost":  # also a command for a vehicle that is not there
            src = src.replace("return {vid:", "return {'no_such_car': 20.0} | {vid:")
        (tmp_path / f"u_{name}.py").write_text(src)
    monkeypatch.syspath_prepend(str(tmp_path))
    return tmp_path


@pytest.mark.parametrize("name", list(BROKEN))
def test_broken_user_controller_is_one_line_nothing_written(name, user_modules, tmp_path, capsys):
    out = tmp_path / "out"
    code = run_main([SMALL, "--out", str(out), *QUICK, "--set", f"controller.type=u_{name}:C"])
    line = err_line(capsys)
    assert code == 2 and BROKEN[name][1] in line
    assert not out.exists()


def test_broken_user_controller_fails_the_sweep_validation(user_modules, tmp_path, capsys):
    from koopsumo.sweep import main

    sw = tmp_path / "sw.yaml"
    sw.write_text(
        yaml.safe_dump({"name": "u", "base": SMALL, "grid": {"controller.type": ["none", "u_raises_import:C"]}})
    )
    assert main([str(sw), "--dry-run", "--out", str(tmp_path / "o")]) == 2
    assert "no config file" in err_line(capsys)


@pytest.mark.parametrize(
    "name,count", [("text", "controller_errors"), ("exits", "controller_errors"), ("ghost", "unknown_command_ids")]
)
def test_misbehaving_act_is_counted_and_warned(name, count, user_modules, tmp_path, capsys):
    out = tmp_path / "out"
    assert run_main([SMALL, "--out", str(out), *QUICK, "--set", f"controller.type=u_{name}:C"]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m[count] > 0 and m["partial"] is False
    assert "warning:" in capsys.readouterr().err


# ---- heads, models, signals, folders -------------------------------------------------
def test_a_trace_no_car_can_drive_is_warned(tmp_path):
    (tmp_path / "tr.csv").write_text("t,speed\n0,25\n5,25\n5.1,0\n20,0\n")
    base = yaml.safe_load(Path(SMALL).read_text())
    sc = scenario_from_dict({**base, "head": {"type": "trace", "file": "tr.csv"}}, base_dir=tmp_path)
    (w,) = sc.head.warnings(sc)
    assert "-25.0 m/s in 0.1 s" in w and "-250 m/s^2" in w
    (tmp_path / "ok.csv").write_text("t,speed\n0,25\n5,25\n10,20\n")  # -1 m/s^2: no warning
    sc = scenario_from_dict({**base, "head": {"type": "trace", "file": "ok.csv"}}, base_dir=tmp_path)
    assert sc.head.warnings(sc) == []


def test_a_model_with_nan_weights_is_refused(tmp_path):
    import shutil

    from safetensors.numpy import load_file, save_file

    from koopsumo.models.export import load_model

    src = ROOT / "trained_models" / "AdapKoopnet"
    shutil.copytree(src, tmp_path / "m")
    w = load_file(str(tmp_path / "m" / "model.safetensors"))
    w["A"] = np.full_like(w["A"], np.nan)
    save_file(w, str(tmp_path / "m" / "model.safetensors"))
    with pytest.raises(DataError, match=r"tensor 'A' has \d+ non-finite value"):
        load_model(tmp_path / "m")


@pytest.mark.parametrize("sig", ["SIGHUP", "SIGQUIT"])
def test_hangup_and_quit_end_the_run_cleanly(sig, tmp_path):
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "koopsumo.run",
        SMALL,
        "--out",
        str(out),
        "--quiet",
        "--set",
        "duration=600",
        "--set",
        "controller.type=none",
        "--set",
        "outputs.plots=false",
    ]
    proc = subprocess.Popen(cmd, cwd=ROOT, stderr=subprocess.PIPE, text=True)
    stage = tmp_path / ".out.partial"
    deadline = time.monotonic() + 60
    while not (stage / "run.sumocfg").exists() and not list(stage.glob("*.xml")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    proc.send_signal(getattr(signal, sig))
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + getattr(signal, sig), err
    m = json.loads((out / "metrics.json").read_text())
    assert m["partial"] is True and m["interrupted_by"] == sig
    assert not stage.exists()


def test_a_failed_start_leaves_no_empty_folders(tmp_path):
    from koopsumo.runtime.outputs import create_stage, discard_stage

    stage = create_stage(tmp_path / "results" / "deep" / "run")
    assert stage.is_dir()
    discard_stage(stage)
    assert list(tmp_path.iterdir()) == []


# ---- own networks ---------------------------------------------------------------------
@pytest.fixture(scope="module")
def line_net(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("line")
    netconvert(
        d,
        "l.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="800" y="0"/></nodes>',
        '<edges><edge id="e" from="A" to="B" numLanes="1" speed="30"/></edges>',
    )
    routes = (
        '<routes><vType id="car" carFollowModel="IDM"/><vType id="cav" carFollowModel="IDM"/>'
        '<route id="r" edges="e"/>{flow}</routes>'
    )
    (d / "cars.rou.xml").write_text(
        routes.format(flow='<flow id="f" type="car" route="r" begin="0" end="20" vehsPerHour="1800"/>')
    )
    (d / "none.rou.xml").write_text(routes.format(flow=""))
    return d


def _net_scenario(d: Path, routes: str, tmp: Path, **extra) -> Path:
    cfg = {
        "name": "n",
        "duration": 20,
        "controller": {"type": "none"},
        "outputs": {"plots": False, "fcd": False},
        "sumo": {"net": str(d / "l.net.xml"), "routes": [str(d / routes)], "cav": {"vtype": "cav"}},
        **extra,
    }
    p = tmp / f"{routes}.yaml"
    p.write_text(yaml.safe_dump(cfg))
    return p


@pytest.mark.parametrize("routes,needle", [("cars.rou.xml", "none of the"), ("none.rou.xml", "no vehicle was")])
def test_network_without_cavs_or_vehicles_is_warned(line_net, tmp_path, capsys, routes, needle):
    p = _net_scenario(line_net, routes, tmp_path)
    assert run_main([str(p), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    err = capsys.readouterr().err
    assert f"warning: {needle}" in err, err


def test_sumocfg_whose_end_is_before_its_begin_is_refused(line_net, tmp_path, capsys):
    (tmp_path / "c.sumocfg").write_text(
        f'<configuration><input><net-file value="{line_net / "l.net.xml"}"/>'
        f'<route-files value="{line_net / "cars.rou.xml"}"/></input>'
        '<time><begin value="100"/><end value="50"/></time></configuration>'
    )
    cfg = {"name": "c", "controller": {"type": "none"}, "sumo": {"config": "c.sumocfg", "cav": {"vtype": "cav"}}}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    assert run_main([str(tmp_path / "c.yaml"), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert "end 50 s is not after its begin 100 s" in err_line(capsys)
    assert not (tmp_path / "o").exists()


def test_no_cav_with_share_zero_is_no_warning(line_net, tmp_path, capsys):
    # `sumo.cav.share: 0` asks for no CAV (the bottleneck sweep's 0 % case): nothing to warn
    p = _net_scenario(line_net, "cars.rou.xml", tmp_path)
    cfg = yaml.safe_load(p.read_text())
    cfg["sumo"] = {
        "net": str(line_net / "l.net.xml"),
        "routes": [str(line_net / "cars.rou.xml")],
        "cav": {"share": 0.0},
    }
    p.write_text(yaml.safe_dump(cfg))
    assert run_main([str(p), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    assert "none of the" not in capsys.readouterr().err
