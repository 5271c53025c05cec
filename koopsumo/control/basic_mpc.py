"""Controller ``basic_mpc``: each CAV tracks its own leader's speed (paper 6.2, "no control").

The paper's Basic-MPC (Figs. 9a-10a): the CAV MPC of AdapKoopPC with only its own
speed tracking and no HDV terms. Each CAV is its own one-vehicle system from
:mod:`koopsumo.predictor` (the jerk-input kinematics ``[h, v, a]`` of Eq. 22) with the
same cost, horizon, soft state constraints and OSQP settings as adapkooppc
(:class:`~koopsumo.predictor.mpc_problem.MpcProblem`, paper Table 3):

    min  sum_k q_v (v(k) - v_ref)^2 + r_u u(k-1)^2 + slack penalty
    s.t. h_lo(v) <= h <= h_hi(v), 0 <= v <= v_max, a_min <= a <= a_max (soft),
         u_min <= u <= u_max (hard)

with ``v_ref`` = mean speed of the CAV's leader over the last N_P steps, q_v = 10,
r_u = 2, N_P = 10, v_max = 150, -6 <= a <= 6, -6 <= u <= 6. Operating envelope
(:mod:`koopsumo.control.envelope`): gap bounds by speed from the CAV type's IDM s0 and
T, the leader predicted with a decaying acceleration, the safety filter's gap
condition as a soft row, no negative commands, stalls counted. ``preset: paper``: the
paper's fixed 20 <= h <= 150 m, the leader held at its current speed, no safety row.
The first jerk gives the speed command (``kinematics.command_speed``). One QP per CAV,
set up once per run; each step updates q, l, u.
"""

from __future__ import annotations

import time
from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import Field

from koopsumo.config import CAR
from koopsumo.control.base import Observation
from koopsumo.control.common import shifted, timings
from koopsumo.control.envelope import StallMonitor, filter_params, predict_leader, safe_gap
from koopsumo.control.setting_groups import ENVELOPE_LEGACY, PAPER_ENVELOPE, MpcSettings
from koopsumo.control.settings import ControllerSettings, check_order, parse_settings
from koopsumo.idm import as_idm
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.kinematics import command_speed
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.qp import make_qp


class BasicMpcWeights(ControllerSettings):
    """``weights`` of ``basic_mpc`` (paper Table 3)."""

    q_cav_v: float = Field(10.0, gt=0, description="speed tracking weight")
    r_u: float = Field(2.0, gt=0, description="jerk weight")
    slack: float = Field(1e4, gt=0, description="quadratic slack penalty")


class BasicMpcBounds(ControllerSettings):
    """``bounds`` of ``basic_mpc`` (paper Table 3)."""

    h_min: float = Field(20.0, description="gap bounds with gap_bounds: paper [m]")
    h_max: float = 150.0
    v_max: float = Field(150.0, description="speed bound [m/s]")
    a_min: float = Field(-6.0, description="acceleration bounds [m/s^2]")
    a_max: float | Literal["auto"] = Field(
        "auto", description="auto: the CAV's own largest acceleration, its vType's accel (the paper: 6)"
    )
    u_min: float = Field(-6.0, description="jerk bounds [m/s^3]")
    u_max: float = 6.0


class BasicMpcSettings(MpcSettings):
    """Parameters of ``basic_mpc`` (paper Table 3 values)."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {
        "default": {},
        "paper": {"envelope": PAPER_ENVELOPE, "bounds": {"a_max": 6.0}},
    }
    LEGACY: ClassVar[dict[str, str]] = {
        **ENVELOPE_LEGACY,
        **{k: f"weights.{k}" for k in BasicMpcWeights.model_fields},
        **{k: f"bounds.{k}" for k in BasicMpcBounds.model_fields},
        "qp_backend": "solver.backend",
    }

    horizon: int = Field(10, gt=0, description="N_P [steps]")
    weights: BasicMpcWeights = BasicMpcWeights()
    bounds: BasicMpcBounds = BasicMpcBounds()


class BasicMpc:
    name = "basic_mpc"
    drives_cavs = True
    Settings: ClassVar[type[BasicMpcSettings]] = BasicMpcSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        cfg = parse_settings(self.Settings, self.name, params)
        pairs = [(f"bounds.{x}_min", f"bounds.{x}_max") for x in ("h", "a", "u")]
        check_order(self.name, cfg, *pairs)
        self.cfg: BasicMpcSettings = cfg
        self.dt = float(getattr(scenario, "dt", 0.12))
        self.policy = cfg.envelope.spacing_policy(cfg.bounds.h_min, cfg.bounds.h_max)
        self.filter = filter_params(scenario)
        vt = getattr(scenario, "vtypes", None)
        self._type_idm = {"car": getattr(vt, "car", CAR)}
        if vt is not None:
            self._type_idm["truck"] = vt.truck
        # a one-CAV "composition" behind its leader; the Koopman blocks are unused
        z = np.zeros((1, 1))
        self.pred = CondensedPredictor(("cav",), z, z, np.zeros((3, 1)), self.dt, cfg.horizon)
        self._probs: dict[Any, tuple[MpcProblem, np.ndarray, np.ndarray]] = {}
        self._qps: dict[str, Any] = {}
        self._plans: dict[str, np.ndarray] = {}
        self._last: dict[str, Any] = timings(0.0, 0.0, 0.0, 0.0)
        self.stall = StallMonitor(self.dt, cfg.envelope.stall_s)
        self.failures = self.slack_steps = self.steps = self.clipped = self.solves = 0

    def _problem(self, obs: Observation, i: int) -> tuple[MpcProblem, np.ndarray, np.ndarray]:
        """The CAV's problem; its spacing bounds from its own IDM as SUMO simulates it
        (``obs.idm``), else its model class's from the scenario's ``vtypes``."""
        vtype = obs.vtype[i]
        idm = (
            as_idm(obs.idm[i])
            if i < len(obs.idm) and obs.idm[i]
            else as_idm(self._type_idm.get(vtype, self._type_idm["car"]))
        )
        if idm not in self._probs:
            w, b = self.cfg.weights, self.cfg.bounds
            lines = None if self.policy.fixed else self.policy.lines([idm])
            prob = MpcProblem(
                self.pred,
                MpcWeights(q_cav_v=w.q_cav_v, r_u=w.r_u, slack=w.slack),
                MpcBounds(
                    h_min=b.h_min,
                    h_max=b.h_max,
                    a_min=b.a_min,
                    a_max=float(idm.a) if b.a_max == "auto" else float(b.a_max),
                    u_min=b.u_min,
                    u_max=b.u_max,
                ),
                lines,
            )
            lo, hi = prob.state_bounds(np.array([b.v_max]))
            self._probs[idm] = (prob, lo, hi)
        return self._probs[idm]

    def _qp(self, vid: str, prob: MpcProblem) -> Any:
        if vid not in self._qps:
            qp = make_qp(self.cfg.solver.backend, **self.cfg.solver.osqp_options())
            qp.setup(prob.P, np.zeros(prob.nx), prob.A, np.full(prob.m, -np.inf), np.full(prob.m, np.inf))
            self._qps[vid] = qp
        return self._qps[vid]

    def reset(self, obs: Observation) -> None:
        self._plans.clear()
        self.stall.reset()
        self.failures = self.slack_steps = self.steps = self.clipped = self.solves = 0
        for i in obs.cav_indices:
            self._qp(obs.ids[i], self._problem(obs, int(i))[0])

    def _vectors(
        self, obs: Observation, i: int, prob: MpcProblem, lo: np.ndarray, hi: np.ndarray, guess: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """q, l, u of CAV ``i``: free response behind its (predicted) leader."""
        c, N, dt = self.cfg.envelope, self.cfg.horizon, self.dt
        v_l = float(obs.speed[i - 1])
        a_l = float(obs.accel[i - 1]) if c.leader == "decay" else 0.0
        x0 = np.array([[obs.gap[i], obs.speed[i], obs.accel[i]]])
        free = self.pred.free_response(x0, np.zeros((0, 1)), v_l)
        vl_seq = predict_leader(np.array([v_l]), np.array([a_l]), N + 1, dt, c.leader_tau)[0]
        if c.leader == "decay":
            free = free + self.pred.leader_correction(vl_seq[None, :N] - v_l)
        v_ref = float(np.mean(obs.speed_history[i - 1, -N:]))
        if c.safety_row:
            v_cav, v_lead = prob.planned_speeds(free, guess, vl_seq[1:])
            lo = prob.raise_gap_rows(lo, safe_gap(v_cav, v_lead, *self.filter), v_cav)
        return prob.vectors(free, np.array([v_ref]), lo, hi)

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        N, dt = self.cfg.horizon, self.dt
        out: dict[str, float] = {}
        solve_ms, status, iters, failed, slack, assemble = 0.0, "solved", 0, 0, 0, 0.0
        for i in obs.cav_indices:
            vid = obs.ids[i]
            ta = time.perf_counter()
            pr, lo, hi = self._problem(obs, int(i))
            guess = shifted(self._plans.get(vid), N, 1).reshape(-1)
            q, l, u = self._vectors(obs, int(i), pr, lo, hi, guess)
            qp = self._qp(vid, pr)
            qp.update(q=q, l=l, u=u)
            qp.warm_start(x=np.concatenate([guess, np.zeros(pr.ns)]))
            assemble += (time.perf_counter() - ta) * 1e3
            res = qp.solve()
            self.solves += 1
            solve_ms += res.solve_ms
            iters += res.iterations
            if res.ok:
                jerks = pr.jerks(res.x)
                slack = max(slack, int(np.any(np.abs(pr.slacks(res.x)) > 1e-3)))
            else:
                failed, status = 1, res.status
                self.failures += 1
                jerks = guess.reshape(N, 1)
            jerks = np.clip(jerks, self.cfg.bounds.u_min, self.cfg.bounds.u_max)
            self._plans[vid] = jerks
            v_cmd = command_speed(float(obs.speed[i]), float(obs.accel[i]), float(jerks[0, 0]), dt)
            self.clipped += int(v_cmd < 0)
            out[vid] = max(0.0, v_cmd)
        c = obs.cav_indices
        self.stall.update(
            [obs.ids[i] for i in c],
            obs.speed[c],
            obs.speed[c - 1],
            obs.gap[c],
            np.array([self._problem(obs, int(i))[1][0] for i in c]),
        )
        self.steps += 1
        self.slack_steps += slack
        total = (time.perf_counter() - t0) * 1e3
        self._last = {
            **timings(0.0, assemble, solve_ms, total),
            "solver_status": status,
            "iterations": iters,
            "solver_failed": failed,
            "slack_active": slack,
        }
        return out

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        return {
            "solver_failures": self.failures,
            "solves": self.solves,
            "slack_steps": self.slack_steps,
            "controller_steps": self.steps,
            "negative_commands_clipped": self.clipped,
            "basic_mpc_preset": self.cfg.preset,
            **self.stall.summary(),
        }


#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "BasicMpc"
