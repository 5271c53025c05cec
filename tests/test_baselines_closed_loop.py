"""Closed-loop properties that tell each controller apart from ``none`` and from two
trivial policies (issue #19), on short real SUMO runs of a 5-vehicle platoon
(head, one CAV, four car HDVs, 25 m/s equilibrium).

Trivial policies (tests/trivial_controllers.py, named ``module:Class`` in the
scenario): ``LeaderSpeed`` copies the leader's speed, ``HoldSpeed`` keeps its own.

Properties (thresholds are properties, not golden numbers; each is argued below):

* speed tracking with bounded jerk (basic_mpc): the CAV follows its reference (the
  mean of its leader's last N_P speeds) clearly closer than a human driver does
  (IDM lags its leader by seconds: linear theory gives a time constant of about
  1/alpha2 = 2.7 s at 25 m/s), and its jerk stays within the MPC's own hard bound.
  ``LeaderSpeed`` tracks but jumps (a 3 m/s^2 brake onset in one 0.12 s step is a
  jerk of 25 m/s^3); ``HoldSpeed`` does not track; ``none`` is the IDM baseline.
* damping (lti_mpc, adapkooppc, deep_lcc): the HDVs
  behind the CAV move less than behind an
  IDM car, without any safety-filter intervention. A CAV that copies its leader passes
  the head's disturbance on unchanged (no better than IDM, which attenuates slightly);
  one that holds its speed "damps" only by letting the safety filter brake it.
"""

from __future__ import annotations

import tempfile
from functools import cache
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from koopsumo.config import scenario_from_dict
from koopsumo.control.base import make_controller
from koopsumo.runtime import run_scenario

LEADER, HOLD = "trivial_controllers:LeaderSpeed", "trivial_controllers:HoldSpeed"
TRIVIAL = ("none", LEADER, HOLD)
HEADS = {
    # moderate brake 25 -> 15 m/s at 3 m/s^2, 4 s low, back at 1 m/s^2 (within the car's
    # accel of 1.13 m/s^2, the bound of a CAV with bounds.a_max: auto)
    "brake": ({"type": "brake", "v0": 25, "depth": 10, "t_start": 3, "decel": 3, "duration": 4, "accel": 1.0}, 30),
    # inside the unstable band of the car IDM (omega < 0.142 rad/s, docs/DESIGN.md); one full
    # period (62.8 s) and the start: over less than a period, "damps" compares transients
    "sinusoid": ({"type": "sinusoid", "v0": 25, "amplitude": 3, "omega": 0.1, "t_start": 2}, 65),
}
DT = 0.12


def _scenario(head: str, controller: str):
    profile, duration = HEADS[head]
    return scenario_from_dict(
        {
            "name": f"cl_{head}",
            "seed": 1,
            "duration": duration,
            "initial_speed": 25,
            "vehicles": {"order": [{"role": "cav", "type": "car"}] + [{"role": "hdv", "type": "car"}] * 4},
            "head": profile,
            "controller": {"type": controller},
            "outputs": {"plots": False, "fcd": False, "parquet": False},
        }
    )


@cache
def run(head: str, controller: str) -> tuple[dict, dict[str, np.ndarray]]:
    """metrics.json and (steps, vehicles) arrays head first: speed, accel, filtered."""
    with tempfile.TemporaryDirectory(prefix="koopsumo_cl_") as tmp:  # removed after reading
        out = Path(tmp) / "run"
        m = run_scenario(_scenario(head, controller), out, progress=False)
        assert not m["partial"] and m["collisions"] == 0, (controller, m.get("error"))
        tr = pd.read_csv(out / "trajectories.csv")
    order = tr[tr.t == tr.t.min()].sort_values("pos", ascending=False)["id"].tolist()
    arr = {k: tr.pivot(index="t", columns="id", values=k)[order].to_numpy() for k in ("speed", "accel")}
    cav = tr[tr.role == "cav"].set_index("t")
    # a step where the safety filter changed the controller's command
    arr["filtered"] = (~np.isclose(cav.command, cav.applied) & cav.command.notna()).to_numpy()
    return m, arr


def tracking_error(arr: dict[str, np.ndarray], n_p: int) -> float:
    """RMS of the CAV's speed minus the mean of its leader's last n_p speeds [m/s]."""
    v = arr["speed"]
    ref = pd.Series(v[:, 0]).rolling(n_p, min_periods=1).mean().to_numpy()
    return float(np.sqrt(np.mean((v[:, 1] - ref) ** 2)))


def max_jerk(arr: dict[str, np.ndarray]) -> float:
    """Largest |da/dt| of the CAV between two steps the safety filter left alone [m/s^3]."""
    a = arr["accel"][:, 1]
    ok = ~arr["filtered"]
    j = np.abs(np.diff(a)) / DT
    return float(j[ok[1:] & ok[:-1]].max())


def follower_v_std(arr: dict[str, np.ndarray]) -> float:
    """Pooled speed std of the HDVs behind the CAV [m/s]."""
    return float(arr["speed"][:, 2:].std())


def follower_dv_rms(arr: dict[str, np.ndarray]) -> float:
    """RMS relative speed of the HDV directly behind the CAV [m/s]."""
    v = arr["speed"]
    return float(np.sqrt(np.mean((v[:, 1] - v[:, 2]) ** 2)))


def _bounds(name: str) -> tuple[int, float]:
    cfg = make_controller(name, {}, _scenario("brake", name)).cfg
    return int(cfg.horizon), max(abs(cfg.bounds.u_min), abs(cfg.bounds.u_max))


def tracks_with_bounded_jerk(head: str, controller: str, n_p: int, u_bound: float) -> bool:
    m, arr = run(head, controller)
    _, idm = run(head, "none")
    return (
        tracking_error(arr, n_p) < 0.6 * tracking_error(idm, n_p)
        and max_jerk(arr) <= 1.05 * u_bound
        and m["safety_interventions"] == 0
    )


def damps(head: str, controller: str, measure) -> bool:
    m, arr = run(head, controller)
    _, idm = run(head, "none")
    return measure(arr) < 0.95 * measure(idm) and m["safety_interventions"] == 0


def test_basic_mpc_tracks_its_reference_within_its_jerk_bound() -> None:
    n_p, u_bound = _bounds("basic_mpc")
    assert tracks_with_bounded_jerk("brake", "basic_mpc", n_p, u_bound)
    for trivial in TRIVIAL:
        assert not tracks_with_bounded_jerk("brake", trivial, n_p, u_bound), trivial
    # why each trivial policy fails (so that the property is not failing by accident)
    assert max_jerk(run("brake", LEADER)[1]) > 2 * u_bound
    assert tracking_error(run("brake", HOLD)[1], n_p) > 2 * tracking_error(run("brake", "none")[1], n_p)


def test_lti_mpc_damps_the_brake_wave_for_the_hdvs_behind() -> None:
    assert damps("brake", "lti_mpc", follower_v_std)
    for trivial in TRIVIAL:
        assert not damps("brake", trivial, follower_v_std), trivial
    assert run("brake", HOLD)[0]["safety_interventions"] > 0  # it "damps" by being braked


def test_adapkooppc_damps_an_unstable_band_wave_behind_it() -> None:
    for measure in (follower_dv_rms, follower_v_std):
        assert damps("sinusoid", "adapkooppc", measure), measure.__name__
        for trivial in TRIVIAL:
            assert not damps("sinusoid", trivial, measure), (trivial, measure.__name__)


@pytest.mark.slow  # about 4 s since DeeP-LCC solves its QP in the dual (was 3 min, opt-in)
def test_deep_lcc_damps_the_brake_wave_for_the_hdvs_behind() -> None:
    """As lti_mpc, from data instead of the model (measured: 0.92 of none's follower
    speed std, no intervention)."""
    assert damps("brake", "deep_lcc", follower_v_std)
    for trivial in TRIVIAL:
        assert not damps("brake", trivial, follower_v_std), trivial
