"""Controller ``basic_mpc``: each CAV tracks its own leader's speed (paper 6.2, "no control").

The paper's Basic-MPC (Figs. 9a-10a): the CAV MPC of AdapKoopPC with only its own
speed tracking and no HDV terms. Each CAV is its own one-vehicle system from
:mod:`koopsumo.predictor` (the jerk-input kinematics ``[h, v, a]`` of Eq. 22, the
leader's speed held at its current value over the horizon) with the same cost,
horizon, bounds, soft state constraints and OSQP settings as adapkooppc
(:class:`~koopsumo.predictor.mpc_problem.MpcProblem`, paper Table 3):

    min  sum_k q_v (v(k) - v_ref)^2 + r_u u(k-1)^2 + slack penalty
    s.t. h_min <= h <= h_max, 0 <= v <= v_max, a_min <= a <= a_max (soft),
         u_min <= u <= u_max (hard)

with ``v_ref`` = mean speed of the CAV's leader over the last N_P steps, q_v = 10,
r_u = 2, N_P = 10, 20 <= h <= 150 m, v_max = 150, -6 <= a <= 6, -6 <= u <= 6. The first
jerk gives the speed command (``kinematics.command_speed``). One QP per CAV, each set
up once per run (P and A are the same for every CAV); each step updates q, l, u.
"""
from __future__ import annotations

import time
from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import Field

from koopsumo.control.base import Observation
from koopsumo.control.common import shifted, timings
from koopsumo.control.settings import ControllerSettings, check_order, parse_settings
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.kinematics import command_speed
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.qp import make_qp


class BasicMpcSettings(ControllerSettings):
    """Parameters of ``basic_mpc`` (paper Table 3 values)."""

    horizon: int = Field(10, gt=0, description="N_P [steps]")
    q_cav_v: float = Field(10.0, gt=0, description="speed tracking weight")
    r_u: float = Field(2.0, gt=0, description="jerk weight")
    slack: float = Field(1e4, gt=0, description="quadratic slack penalty")
    h_min: float = Field(20.0, description="gap bounds [m]")
    h_max: float = 150.0
    v_max: float = Field(150.0, description="speed bound [m/s]")
    a_min: float = Field(-6.0, description="acceleration bounds [m/s^2]")
    a_max: float = 6.0
    u_min: float = Field(-6.0, description="jerk bounds [m/s^3]")
    u_max: float = 6.0
    qp_backend: Literal["osqp", "daqp"] = "osqp"


class BasicMpc:
    name = "basic_mpc"
    drives_cavs = True
    Settings: ClassVar[type[ControllerSettings]] = BasicMpcSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        cfg = parse_settings(self.Settings, self.name, params)
        check_order(self.name, cfg, ("h_min", "h_max"), ("a_min", "a_max"), ("u_min", "u_max"))
        self.cfg = cfg
        p = self.p = cfg.model_dump()
        self.dt = float(getattr(scenario, "dt", 0.12))
        # a one-CAV "composition" behind a held leader; the Koopman blocks are unused
        z = np.zeros((1, 1))
        self.pred = CondensedPredictor(("cav",), z, z, np.zeros((3, 1)), self.dt, p["horizon"])
        self.prob = MpcProblem(self.pred, MpcWeights(q_cav_v=p["q_cav_v"], r_u=p["r_u"], slack=p["slack"]),
                               MpcBounds(h_min=p["h_min"], h_max=p["h_max"], a_min=p["a_min"],
                                         a_max=p["a_max"], u_min=p["u_min"], u_max=p["u_max"]))
        self._lo, self._hi = self.prob.state_bounds(np.array([p["v_max"]]))
        self._qps: dict[str, Any] = {}
        self._plans: dict[str, np.ndarray] = {}
        self._last = timings(0.0, 0.0, 0.0, 0.0)
        self.failures = 0
        self.slack_steps = 0
        self.steps = 0

    def _qp(self, vid: str) -> Any:
        if vid not in self._qps:
            qp = make_qp(self.p["qp_backend"])
            pr = self.prob
            qp.setup(pr.P, np.zeros(pr.nx), pr.A, np.full(pr.m, -np.inf), np.full(pr.m, np.inf))
            self._qps[vid] = qp
        return self._qps[vid]

    def reset(self, obs: Observation) -> None:
        self._plans.clear()
        self.failures = self.slack_steps = self.steps = 0
        for i in obs.cav_indices:
            self._qp(obs.ids[i])

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        N, dt, pr = self.p["horizon"], self.dt, self.prob
        out: dict[str, float] = {}
        solve_ms, status, iters, failed, slack = 0.0, "solved", 0, 0, 0
        assemble = 0.0
        for i in obs.cav_indices:
            vid = obs.ids[i]
            ta = time.perf_counter()
            v_l = float(obs.speed[i - 1])
            v_ref = float(np.mean(obs.speed_history[i - 1, -N:]))
            x0 = np.array([[obs.gap[i], obs.speed[i], obs.accel[i]]])
            free = self.pred.free_response(x0, np.zeros((0, 1)), v_l)
            q, l, u = pr.vectors(free, np.array([v_ref]), self._lo, self._hi)
            qp = self._qp(vid)
            qp.update(q=q, l=l, u=u)
            prev = self._plans.get(vid)
            guess = shifted(prev, N, 1).reshape(-1)
            qp.warm_start(x=np.concatenate([guess, np.zeros(pr.ns)]))
            assemble += (time.perf_counter() - ta) * 1e3
            res = qp.solve()
            solve_ms += res.solve_ms
            iters += res.iterations
            if res.ok:
                jerks = pr.jerks(res.x)
                if np.any(pr.slacks(res.x) > 1e-3):
                    slack = 1
            else:
                failed, status = 1, res.status
                self.failures += 1
                jerks = guess.reshape(N, 1)
            jerks = np.clip(jerks, self.p["u_min"], self.p["u_max"])
            self._plans[vid] = jerks
            out[vid] = max(0.0, command_speed(float(obs.speed[i]), float(obs.accel[i]), float(jerks[0, 0]), dt))
        self.steps += 1
        self.slack_steps += slack
        total = (time.perf_counter() - t0) * 1e3
        self._last = {**timings(0.0, assemble, solve_ms, total), "solver_status": status,
                      "iterations": iters, "solver_failed": failed, "slack_active": slack}
        return out

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        return {"solver_failures": self.failures, "slack_steps": self.slack_steps,
                "controller_steps": self.steps}
