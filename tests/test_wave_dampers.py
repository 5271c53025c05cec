"""FollowerStopper and PI with saturation (Stern et al. 2018): their equations against
values derived by hand, their state (windows, filters), and both on the shipped ring
road in SUMO against no control."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from koopsumo.control.follower_stopper import FollowerStopper, follower_stopper_command
from koopsumo.control.pi_saturation import PISaturation, PISaturationSettings, pi_saturation_step
from koopsumo.control.wave_dampers import RunningMean
from koopsumo.errors import ConfigError
from koopsumo.observation import Observation

DX0, D = (4.5, 5.25, 6.0), (1.5, 1.0, 0.5)
RING = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "ring" / "ring.yaml"


@pytest.mark.parametrize(
    "gap, v_lead, v, u, expected",
    [
        # dv = 0: thresholds 4.5 / 5.25 / 6.0; v = min(v_lead, U) = 5
        (4.0, 5.0, 5.0, 6.0, 0.0),
        (4.5, 5.0, 5.0, 6.0, 0.0),  # at dx1: still the stop region
        (4.875, 5.0, 5.0, 6.0, 2.5),  # half way dx1 -> dx2: half of v
        (5.25, 5.0, 5.0, 6.0, 5.0),  # at dx2: v
        (5.625, 5.0, 5.0, 6.0, 5.5),  # half way dx2 -> dx3: half way v -> U
        (6.0, 5.0, 5.0, 6.0, 6.0),
        (7.0, 5.0, 5.0, 6.0, 6.0),
        # closing at 2 m/s: dx1 = 4.5 + 4/3, dx2 = 5.25 + 2, dx3 = 6 + 4; v = 4
        (4.5 + 4.0 / 3.0 + 0.5 * (7.25 - 4.5 - 4.0 / 3.0), 4.0, 6.0, 7.0, 2.0),
        (8.625, 4.0, 6.0, 7.0, 5.5),
        (10.0 + 1e-9, 4.0, 6.0, 7.0, 7.0),
        # a leader faster than U: v = U, the command is U beyond dx2
        (5.5, 9.0, 5.0, 6.0, 6.0),
        # opening (leader faster): the thresholds do not grow
        (4.875, 7.0, 5.0, 8.0, 3.5),
    ],
)
def test_follower_stopper_regions(gap, v_lead, v, u, expected) -> None:
    assert follower_stopper_command(gap, v_lead, v, u, DX0, D) == pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize(
    "gap, v_lead, v, u, v_cmd, expected",
    [
        (18.5, 5.0, 5.0, 5.0, 5.0, 5.25),  # catch-up half (0.5 m/s), alpha 1, beta 1/2
        (40.0, 5.0, 5.0, 5.0, 5.0, 5.5),  # full catch-up: target 6
        (5.0, 4.0, 6.0, 6.0, 6.0, 5.25),  # closing: dx_s 4, alpha 1/2, beta 3/4
        (6.0, 8.0, 5.0, 5.0, 5.0, 8.0),  # opening fast: dx_s = 2 dv = 6, alpha 0: the leader's speed
        (4.0, 4.0, 4.0, 9.0, 1.0, 4.0),  # at dx_s: the leader's speed, no memory
    ],
)
def test_pi_with_saturation_step(gap, v_lead, v, u, v_cmd, expected) -> None:
    assert pi_saturation_step(gap, v_lead, v, u, v_cmd, PISaturationSettings()) == pytest.approx(expected)


def test_running_mean_window() -> None:
    m = RunningMean(3)
    assert [m.push("a", x) for x in (3.0, 6.0, 9.0, 12.0)] == pytest.approx([3.0, 4.5, 6.0, 9.0])
    assert m.push("b", 1.0) == 1.0  # per vehicle


def _obs(v_lead: float, v: float, gap: float) -> Observation:
    return Observation(
        t=0.0,
        dt=0.1,
        ids=["l", "c"],
        is_cav=np.array([False, True]),
        vtype=["car", "car"],
        length=np.full(2, 5.0),
        pos=np.array([0.0, -gap - 5.0]),
        speed=np.array([v_lead, v]),
        accel=np.zeros(2),
        gap=np.array([np.nan, gap]),
        dv=np.array([0.0, v_lead - v]),
        history=np.zeros((2, 3, 5)),
        speed_history=np.array([[v_lead] * 3, [v] * 3]),
    )


def test_follower_stopper_desired_speed_is_the_leaders_window_mean() -> None:
    """u_window 0.3 s at dt 0.1: U is the mean of the last three leader speeds."""
    fs = FollowerStopper({"u_window": 0.3}, type("S", (), {"dt": 0.1})())
    fs.reset(_obs(4.0, 5.0, 50.0))
    cmds = [fs.act(_obs(vl, 5.0, 50.0))["c"] for vl in (4.0, 6.0, 8.0, 10.0)]
    assert cmds == pytest.approx([4.0, 5.0, 6.0, 8.0])  # gap 50 m > dx3: U
    fixed = FollowerStopper({"u_mode": "fixed", "u": 7.0}, None)
    fixed.reset(_obs(4.0, 5.0, 50.0))
    assert fixed.act(_obs(4.0, 5.0, 50.0))["c"] == 7.0


def test_pi_with_saturation_filters_its_own_command_and_refuses_bad_gaps() -> None:
    pi = PISaturation({}, type("S", (), {"dt": 0.1})())
    pi.reset(_obs(5.0, 5.0, 40.0))
    c1 = pi.act(_obs(5.0, 5.0, 40.0))["c"]  # U 5, target 6: half way from the CAV's 5
    c2 = pi.act(_obs(5.0, 5.0, 40.0))["c"]  # U still 5 (own speed), from c1
    assert (c1, c2) == pytest.approx((5.5, 5.75))
    with pytest.raises(ConfigError, match="g_l"):
        PISaturation({"g_l": 30.0, "g_u": 20.0}, None)


def _ring_run(tmp: Path, controller: str, *extra: str) -> dict:
    d = tmp / "_".join((controller, *extra)).replace("=", "-").replace(".", "-")
    cmd = [
        sys.executable,
        "-m",
        "koopsumo.run",
        str(RING),
        "--out",
        str(d),
        "--set",
        f"controller.type={controller}",
        "--set",
        "duration=300",
        "--set",
        "sumo.warmup=150",
        "--set",
        "outputs.plots=false",
    ]
    for e in extra:
        cmd += ["--set", e]
    subprocess.run(cmd, check=True, capture_output=True, timeout=600)
    return json.loads((d / "metrics.json").read_text())


@pytest.fixture(scope="module")
def ring_none(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return _ring_run(tmp_path_factory.mktemp("ring"), "none")


@pytest.mark.parametrize(
    "controller, extra",
    [
        ("follower_stopper", ()),
        ("pi_saturation", ()),
        # a plausible wrong model: the paper's car (s0 8.16 m, T 1.13 s, linearised at
        # 25 m/s) for drivers with s0 2 m, T 1 s at 3-5 m/s: never worse than no control
        ("adapkooppc", ("controller.params.model=linear_idm_vtypes",)),
    ],
)
def test_ring_wave_is_dissolved_in_sumo(controller: str, extra: tuple, ring_none: dict, tmp_path: Path) -> None:
    """The shipped 260 m ring, 300 s, metrics from 150 s: the wave that forms by itself
    under no control is damped by the one CAV (the published result, -55..-81 %)."""
    m = _ring_run(tmp_path, controller, *extra)
    assert ring_none["flow_v_std"] > 1.5  # a wave formed
    assert m["flow_v_std"] < 0.5 * ring_none["flow_v_std"]
    assert m["flow_mean_speed"] >= ring_none["flow_mean_speed"]
    assert m["collisions"] == 0 and m["controller_summary"]["stalls"] == 0
