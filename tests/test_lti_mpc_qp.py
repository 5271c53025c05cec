"""lti_mpc's QP at 50 vehicles in a hard-braking state (no SUMO): CAVs closer than their
safety gap behind braking leaders, so many soft spacing rows are active with large
slacks. OSQP's Ruiz scaling made such QPs stall at max_iter (the regime suite's
50-vehicle brake case: 23 % of steps failed); lti_mpc runs OSQP unscaled."""

from __future__ import annotations

import numpy as np
from conftest import SCENARIOS, platoon_observation

from koopsumo.config import load_scenario
from koopsumo.control.lti_mpc import LtiMpc
from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation


def _braking_observation(H: int = 40) -> tuple[object, Observation]:
    """The large scenario's platoon at 25 m/s (head included), each CAV 4 m behind a
    leader braking at 8 m/s (a wave inside the platoon)."""
    sc = load_scenario(SCENARIOS / "large.yaml")
    plat = sc.platoon()
    n1 = len(plat) + 1
    is_cav = np.array([False] + [rv.role == "cav" for rv in plat])
    speed = np.full(n1, 25.0)
    gap = np.array([np.nan] + [equilibrium_gap(rv.idm, 25.0) for rv in plat])
    for i in np.flatnonzero(is_cav):
        speed[i - 1], gap[i] = 8.0, 4.0
    speed[0] = 25.0  # the head is back at speed; vehicle 1 (a CAV) is merely close
    accel = np.where(speed < 25.0, -5.0, 0.0)
    obs = platoon_observation(sc, speed, gap, accel, t=20.0, H=H)
    return sc, obs


def test_braking_qp_at_50_vehicles_converges() -> None:
    """Unscaled: ~350 OSQP iterations here; with Ruiz scaling (solver.scaling: 10) ~3750."""
    sc, obs = _braking_observation()
    ctl = LtiMpc({"solver": {"max_iter": 1500}}, sc)
    cmd = ctl.act(obs)
    st = ctl.stats()
    assert st["solver_failed"] == 0, (st["solver_status"], st["iterations"])
    cav = np.flatnonzero(obs.is_cav)
    assert all(cmd[obs.ids[i]] < obs.speed[i] for i in cav)  # every CAV brakes


def test_paper_preset_keeps_osqp_scaling() -> None:
    paper, default = LtiMpc({"preset": "paper"}).cfg, LtiMpc().cfg
    assert (paper.solver.scaling, paper.solver.max_iter) == (10, 4000)
    assert (default.solver.scaling, default.solver.max_iter) == (0, 10000)
