"""SIGTERM / SIGINT end a run as partial, wherever in the step they arrive.

The signal is sent by the process to itself at a chosen simulation time (from the
controller's ``act``, from SUMO's step), so each case is deterministic. Each test
fails when the guard catches the signal as a controller error, or when the loop lets
a swallowed signal pass.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import netconvert

from koopsumo.config import scenario_from_dict
from koopsumo.control.base import ZeroTimingMixin, register
from koopsumo.run import main
from koopsumo.runtime import run_scenario
from koopsumo.sim import external, session

QUIET = {"plots": False, "fcd": False, "parquet": False}
T_SIGNAL = 2.4  #: simulation time [s] at which the signal is sent (step 20)


@register("_test_signal_self")
class SignalSelf(ZeroTimingMixin):
    """Holds speed; at t >= T_SIGNAL sends ``params['sig']`` to its own process (once per
    run), optionally swallowing what the handler raises (``params['swallow']``)."""

    name = "_test_signal_self"

    def __init__(self, params, scenario=None):
        self.sig = getattr(signal, params.get("sig", "SIGTERM"))
        self.swallow = bool(params.get("swallow", False))
        self.at = float(params.get("at", T_SIGNAL))

    def reset(self, obs):
        pass

    def act(self, obs):
        if obs.t >= self.at - 1e-9 and not getattr(SignalSelf, "sent", False):
            SignalSelf.sent = True
            if self.swallow:
                try:
                    os.kill(os.getpid(), self.sig)
                except BaseException:  # a controller that swallows everything
                    pass
            else:
                os.kill(os.getpid(), self.sig)
        return {v: float(obs.speed[i]) for i, v in enumerate(obs.ids) if obs.is_cav[i]}


@pytest.fixture(autouse=True)
def _reset_sent():
    SignalSelf.sent = False
    yield
    SignalSelf.sent = False


def platoon(tmp_path: Path, **over):
    data = {
        "name": "sig",
        "duration": 6,
        "vehicles": {"order": [{"role": "cav"}, {"role": "hdv"}]},
        "outputs": QUIET,
        **over,
    }
    return scenario_from_dict(data, tmp_path)


@pytest.fixture(scope="module")
def own_net(tmp_path_factory) -> Path:
    """A 1.5 km single-lane road with cars and CAVs (vType 'cav')."""
    d = tmp_path_factory.mktemp("road")
    netconvert(
        d,
        "road.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="1500" y="0"/></nodes>',
        '<edges><edge id="ab" from="A" to="B" numLanes="1" speed="30"/></edges>',
    )
    (d / "road.rou.xml").write_text(
        '<routes><vType id="car" carFollowModel="IDM" length="4.24" minGap="8.16" tau="1.13"/>'
        '<vType id="cav" carFollowModel="IDM" length="4.24" minGap="8.16" tau="1.13"/>'
        '<vTypeDistribution id="mix" vTypes="car cav" probabilities="0.6 0.4"/>'
        '<flow id="f" type="mix" begin="0" end="20" vehsPerHour="1800" from="ab" to="ab" departSpeed="max"/>'
        "</routes>"
    )
    return d


def network(own_net: Path, **over):
    data = {
        "name": "sig-net",
        "duration": 12,
        "outputs": QUIET,
        "sumo": {"net": "road.net.xml", "routes": ["road.rou.xml"], "cav": {"vtype": "cav"}},
        **over,
    }
    return scenario_from_dict(data, own_net)


def check_partial(out: Path, m: dict, sig: str, duration: float = 6.0) -> None:
    assert m["partial"] is True and m["interrupted_by"] == sig and sig in m["error"]
    assert m["controller_errors"] == 0  # the signal is no controller error
    saved = json.loads((out / "metrics.json").read_text())
    timings = pd.read_csv(out / "timings.csv")
    traj = pd.read_csv(out / "trajectories.csv")
    assert saved["partial"] is True and saved["steps"] == len(timings)
    assert set(traj["t"]) <= set(timings["t"])  # a step's rows went in whole, with its timing row
    assert 0 < saved["steps"] < round(duration / 0.12)
    assert not any(p.name.endswith(".tmp") for p in out.rglob("*"))
    assert not any(p.name.endswith(".partial") for p in out.parent.iterdir())


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGINT"])
def test_signal_inside_the_controller_ends_the_run_as_partial(tmp_path, sig):
    sc = platoon(tmp_path, controller={"type": "_test_signal_self", "params": {"sig": sig}})
    m = run_scenario(sc, tmp_path / "o", progress=False)
    check_partial(tmp_path / "o", m, sig)
    assert m["steps"] == round(T_SIGNAL / 0.12) - 1  # the interrupted step is not recorded


def test_swallowed_signal_still_ends_the_run(tmp_path):
    sc = platoon(tmp_path, controller={"type": "_test_signal_self", "params": {"swallow": True}})
    m = run_scenario(sc, tmp_path / "o", progress=False)
    check_partial(tmp_path / "o", m, "SIGTERM")


def test_signal_in_the_sumo_step_ends_the_run_as_partial(tmp_path, monkeypatch):
    orig = session.SumoSession.step

    def step(self):
        if abs(self.time - T_SIGNAL) < 1e-6:
            os.kill(os.getpid(), signal.SIGTERM)
        orig(self)

    monkeypatch.setattr(session.SumoSession, "step", step)
    m = run_scenario(platoon(tmp_path, controller={"type": "none"}), tmp_path / "o", progress=False)
    check_partial(tmp_path / "o", m, "SIGTERM")


def test_signal_on_own_network_in_controller_and_in_step(own_net, tmp_path, monkeypatch):
    sc = network(own_net, controller={"type": "_test_signal_self", "params": {"at": 6.0}})
    m = run_scenario(sc, tmp_path / "a", progress=False)
    assert m["systems_formed"] > 0  # the controller really ran on local systems
    check_partial(tmp_path / "a", m, "SIGTERM", 12.0)
    orig = external.ExternalSession.step

    def step(self):
        if abs(self.time - 3.0) < 1e-6:
            os.kill(os.getpid(), signal.SIGINT)
        orig(self)

    monkeypatch.setattr(external.ExternalSession, "step", step)
    m = run_scenario(network(own_net), tmp_path / "b", progress=False)
    check_partial(tmp_path / "b", m, "SIGINT", 12.0)
    assert m["steps"] == round(3.0 / 0.12)


def test_cli_exit_status_of_an_interrupted_run(tmp_path, capsys):
    path = tmp_path / "s.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "name": "sig",
                "duration": 6,
                "outputs": QUIET,
                "vehicles": {"order": [{"role": "cav"}, {"role": "hdv"}]},
                "controller": {"type": "_test_signal_self"},
            }
        )
    )
    assert main([str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 143
    assert "partial" in capsys.readouterr().err
    assert json.loads((tmp_path / "o" / "metrics.json").read_text())["partial"] is True


def test_own_network_warmup_not_shorter_than_duration_is_refused(own_net, tmp_path, capsys):
    for dur, warm in ((10, 10), (5, 20)):
        path = tmp_path / f"w{dur}.yaml"
        path.write_text(
            yaml.safe_dump(
                {
                    "name": "w",
                    "duration": dur,
                    "outputs": QUIET,
                    "sumo": {
                        "net": str(own_net / "road.net.xml"),
                        "routes": [str(own_net / "road.rou.xml")],
                        "cav": {"vtype": "cav"},
                        "warmup": warm,
                    },
                }
            )
        )
        assert main([str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2
        err = capsys.readouterr().err.strip()
        assert err.startswith("error: sumo.warmup") and "\n" not in err
        assert sorted(p.name for p in tmp_path.iterdir() if not p.name.endswith(".yaml")) == []


def test_run_shorter_than_the_disturbance_start_writes_a_valid_run(tmp_path, capsys):
    out = tmp_path / "o"
    code = main(
        [
            str(Path(__file__).resolve().parents[1] / "sumo_scenarios" / "small.yaml"),
            "--out",
            str(out),
            "--set",
            "duration=3",
            "--set",
            "controller.type=none",
            "--set",
            "outputs.plots=false",
        ]
    )
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert "v_std n/a" in captured.out and "Traceback" not in captured.err
    m = json.loads((out / "metrics.json").read_text())
    assert m["v_std"] is None and m["steps"] == len(pd.read_csv(out / "timings.csv")) == 25


# ---- the real CLI in a subprocess, signalled at a chosen step ---------------------------
#: loaded at interpreter start (``sitecustomize`` on PYTHONPATH) by the CLI process under
#: test: sends the signal named by KOOPSUMO_TEST_SIGNAL to the process itself when the
#: simulation reaches KOOPSUMO_TEST_SIGNAL_AT [s], from inside SUMO's step or the
#: controller (KOOPSUMO_TEST_SIGNAL_IN = step / act)
HOOK = """
import os, signal
from koopsumo.runtime import pool
from koopsumo.sim import session

_SIG = getattr(signal, os.environ["KOOPSUMO_TEST_SIGNAL"])
_AT = float(os.environ["KOOPSUMO_TEST_SIGNAL_AT"])
_sent = []


def _maybe(t):
    if not _sent and t >= _AT - 1e-9:
        _sent.append(t)
        os.kill(os.getpid(), _SIG)


if os.environ["KOOPSUMO_TEST_SIGNAL_IN"] == "step":
    _step = session.SumoSession.step
    def step(self):
        _maybe(self.time)
        _step(self)
    session.SumoSession.step = step
else:
    _act = pool.ControllerGuard.act
    def act(self, obs):
        _maybe(obs.t)
        return _act(self, obs)
    pool.ControllerGuard.act = act
"""


@pytest.mark.parametrize(
    "sig,where,controller",
    [("SIGTERM", "act", "basic_mpc"), ("SIGTERM", "step", "none"), ("SIGINT", "step", "basic_mpc")],
)
def test_cli_signalled_at_a_chosen_step(tmp_path, sig, where, controller):
    import sys

    (tmp_path / "hook").mkdir()
    (tmp_path / "hook" / "sitecustomize.py").write_text(HOOK)
    out = tmp_path / "run"
    env = {
        **os.environ,
        "PYTHONPATH": str(tmp_path / "hook"),
        "KOOPSUMO_TEST_SIGNAL": sig,
        "KOOPSUMO_TEST_SIGNAL_AT": "2.4",
        "KOOPSUMO_TEST_SIGNAL_IN": where,
    }
    root = Path(__file__).resolve().parents[1]
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "koopsumo.run",
            "sumo_scenarios/small.yaml",
            "--out",
            str(out),
            "--quiet",
            "--set",
            f"controller.type={controller}",
            "--set",
            "duration=20",
        ],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 128 + getattr(signal, sig), res.stderr[-2000:]
    assert "Traceback" not in res.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["partial"] is True and m["interrupted_by"] == sig and m["controller_errors"] == 0
    timings = pd.read_csv(out / "timings.csv")
    traj = pd.read_csv(out / "trajectories.csv")
    assert m["steps"] == len(timings) == traj["t"].nunique() == round(2.4 / 0.12) - 1
    for f in ("trajectories.parquet", "fcd.xml", "scenario.resolved.yaml", "time_space.png", "evolution.png"):
        assert (out / f).is_file() and (out / f).stat().st_size > 0, f
    import xml.etree.ElementTree as ET

    steps = {float(ts.get("time")) for ts in ET.parse(out / "fcd.xml").getroot().iter("timestep")}
    assert steps and max(steps) < 2.4  # SUMO closed its FCD output properly: a complete XML file
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hook", "run"]  # no staging folder left


def test_signal_before_the_run_starts_writes_nothing(tmp_path, capsys, monkeypatch):
    from koopsumo.runtime import sources

    def prepare(self, *a, **k):
        os.kill(os.getpid(), signal.SIGTERM)

    monkeypatch.setattr(sources.PlatoonSource, "prepare", prepare)
    path = tmp_path / "s.yaml"
    path.write_text(
        yaml.safe_dump(
            {
                "name": "early",
                "duration": 6,
                "outputs": QUIET,
                "vehicles": {"order": [{"role": "cav"}, {"role": "hdv"}]},
            }
        )
    )
    assert main([str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 143
    err = capsys.readouterr().err.strip()
    assert "SIGTERM" in err and "nothing written" in err and "\n" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]
