"""Controller ``lti_mpc``: MPC on the linearised LCC model with the true HDV model.

The baseline "LTI-MPC" of the paper (Section 6.2) as Wang et al.'s reference defines
it (soc-ucsd/DeeP-LCC ``qp_MPC``; ``baselines.md``). It is granted the true model: it
reads ``Observation.idm``, the IDM parameters SUMO simulates, per vehicle.

Each step k:

1. Equilibrium: ``v*`` = mean head speed over the last Tini samples; ``s*_i`` = the
   IDM equilibrium gap of vehicle i's own parameters at v* (cars and trucks differ;
   a CAV's desired spacing is its own vType's equilibrium gap). Bumper-to-bumper gaps.
2. Model: IDM linearised per vehicle at (s*_i, 0, v*) (:mod:`koopsumo.predictor.lcc`),
   CAV block for CAVs (vehicle 1 included), head error ``eps = v_0 - v*`` entering
   vehicle 1, forward Euler at dt.
3. State estimate: least squares on the observability matrix from the last Tini outputs
   ``y = [v~_1..v~_n, s~ of CAVs]`` and inputs ``(u, eps)`` (samples k-Tini..k-1, see
   :mod:`koopsumo.control.common`), propagated to x(k).
4. QP over N steps: ``min sum ||y||_Q^2 + ||u||_R^2``, Q = diag(weight_v per v~,
   weight_s per CAV s~), R = weight_u I, future head error 0, ``u_min <= u <= u_max``
   and ``s_min - s* <= s~_CAV <= s_max - s*`` (hard, as in the reference). Rows whose
   spacing does not depend on U (the first two steps under Euler) are left out: they
   carry no decision and would make the QP infeasible whenever the current gap is
   outside the bounds.
5. Apply u(k): speed command ``v + dt u`` for the coming step. A failed solve reuses the
   previous plan shifted by one step (counted in ``solver_failures``).

Defaults: the reference's weights and acceleration bounds, horizons kept in seconds
(Tini 20 x 0.05 s -> 8 x 0.12 s, N 50 x 0.05 s -> 21 x 0.12 s). The reference's
spacing bounds [5, 40] m belong to its OVM at 15 m/s; with the paper's IDMs the
equilibrium gap at 25 m/s is 41.6 m (car), so koopsumo uses the paper's CAV gap bounds
(Table 3: 20 <= h <= 150 m), shared with adapkooppc.
"""
from __future__ import annotations

import time
from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import Field

from koopsumo.control.base import Observation
from koopsumo.control.common import past_window, shifted, timings
from koopsumo.control.settings import ControllerSettings, check_order, parse_settings
from koopsumo.idm import linearization
from koopsumo.predictor.lcc import euler, lcc_continuous, lifted, output_matrix
from koopsumo.predictor.qp import DenseQP


class LtiMpcSettings(ControllerSettings):
    """Parameters of ``lti_mpc`` (reference weights, horizons kept in seconds)."""

    t_ini: int = Field(8, gt=0, description="past samples for the state estimate [steps]")
    horizon: int = Field(21, gt=0, description="N [steps]")
    weight_v: float = Field(1.0, gt=0)
    weight_s: float = Field(0.5, ge=0)
    weight_u: float = Field(0.1, gt=0)
    u_min: float = Field(-5.0, description="acceleration bounds [m/s^2]")
    u_max: float = 2.0
    s_min: float = Field(20.0, description="CAV gap bounds [m]")
    s_max: float = 150.0
    qp_backend: Literal["osqp", "daqp"] = "osqp"
    eps_abs: float = Field(1e-5, gt=0)
    eps_rel: float = Field(1e-5, ge=0)
    max_iter: int = Field(4000, gt=0)


class LtiMpc:
    name = "lti_mpc"
    drives_cavs = True
    Settings: ClassVar[type[ControllerSettings]] = LtiMpcSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        cfg = parse_settings(self.Settings, self.name, params)
        check_order(self.name, cfg, ("u_min", "u_max"), ("s_min", "s_max"))
        self.cfg = cfg
        p = self.p = cfg.model_dump()
        self.dt = float(getattr(scenario, "dt", 0.12))
        self._key: tuple | None = None
        self._plan: np.ndarray | None = None
        self._last = timings(0.0, 0.0, 0.0, 0.0)
        self.failures = 0
        self.steps = 0
        self.last_prediction: np.ndarray | None = None
        self.last_state: np.ndarray | None = None

    # ---- composition-dependent structure -------------------------------------------
    def _build(self, is_cav: np.ndarray) -> None:
        p, N = self.p, self.p["horizon"]
        n, m = len(is_cav), int(is_cav.sum())
        self.n, self.m = n, m
        self.cav = np.flatnonzero(is_cav)  # positions 0..n-1 among the followers
        self.C = output_matrix(is_cav)
        self.q_out = np.concatenate([np.full(n, p["weight_v"]), np.full(m, p["weight_s"])])
        # spacing rows of the predicted outputs that U can move (Euler: from step 2 on)
        A, B, H = lcc_continuous(is_cav, np.full((n, 3), 0.5))
        Ad, Bd, _ = euler(A, B, H, self.dt)
        _, T = lifted(Ad, Bd, self.C, N)
        rows = np.array([k * (n + m) + n + c for k in range(N) for c in range(m)], dtype=int)
        keep = np.abs(T[rows]).max(axis=1) > 0
        self.s_rows = rows[keep]
        self.s_cav = np.tile(np.arange(m), N)[keep]  # which CAV each kept row belongs to
        mask_s = np.abs(T[self.s_rows]) > 0
        A_mask = np.vstack([np.eye(N * m, dtype=bool), mask_s])
        self.qp = DenseQP(p["qp_backend"], **({"eps_abs": p["eps_abs"], "eps_rel": p["eps_rel"],
                                                "max_iter": p["max_iter"]}
                                               if p["qp_backend"] == "osqp" else {}))
        P, A_qp = self._matrices(T)
        nv = N * m
        self.qp.setup(P, np.zeros(nv), A_qp, np.full(A_qp.shape[0], -np.inf),
                      np.full(A_qp.shape[0], np.inf), A_mask=A_mask)
        self._plan = None

    def _matrices(self, T: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        N, m = self.p["horizon"], self.m
        Qd = np.tile(self.q_out, N)
        P = 2.0 * (T.T @ (Qd[:, None] * T)) + 2.0 * self.p["weight_u"] * np.eye(N * m)
        A_qp = np.vstack([np.eye(N * m), T[self.s_rows]])
        return P, A_qp

    # ---- protocol ------------------------------------------------------------------
    def reset(self, obs: Observation) -> None:
        self._key = None
        self._plan = None
        self.failures = 0
        self.steps = 0

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        p, N, Tini, dt = self.p, self.p["horizon"], self.p["t_ini"], self.dt
        is_cav = np.asarray(obs.is_cav[1:], bool)
        key = obs.composition()
        if not is_cav.any():
            return {}
        if key != self._key:
            self._build(is_cav)
            self._key = key
        n, m, cav = self.n, self.m, self.cav
        # 1. equilibrium
        v_star = float(np.mean(obs.speed_history[0, -Tini:]))
        lin = []
        for i in range(1, n + 1):
            prm = obs.idm[i]
            lin.append(linearization(prm, min(v_star, 0.999 * prm["v0"])))
        lin_a = np.array(lin)  # (n, 4): s*, alpha1..3
        s_star = lin_a[:, 0]
        # 2. model
        A, B, H = lcc_continuous(is_cav, lin_a[:, 1:])
        Ad, Bd, Hd = euler(A, B, H, dt)
        t1 = time.perf_counter()
        # 3. estimate x(k) from samples k-Tini..k-1
        v, h, a_next, _ = past_window(obs, Tini)
        y = np.vstack([v[1:] - v_star, h[1 + cav] - s_star[cav][:, None]])  # (p, Tini)
        w = np.vstack([a_next[1 + cav], v[:1] - v_star])  # (m+1, Tini): u(j), eps(j)
        W = np.hstack([Bd, Hd])
        O, Tw = lifted(Ad, W, self.C, Tini)
        rhs = y.T.reshape(-1) - Tw @ w.T.reshape(-1)
        x = np.linalg.lstsq(O, rhs, rcond=None)[0]
        for j in range(Tini):
            x = Ad @ x + W @ w[:, j]
        self.last_state = x  # estimate of x(k) = [s~_1, v~_1, ...] [m, m/s]
        t2 = time.perf_counter()
        # 4. condensed QP (future eps = 0)
        O_N, T_N = lifted(Ad, Bd, self.C, N)
        free = O_N @ x
        P, A_qp = self._matrices(T_N)
        Qd = np.tile(self.q_out, N)
        q = 2.0 * T_N.T @ (Qd * free)
        s_lo = p["s_min"] - s_star[cav][self.s_cav]
        s_hi = p["s_max"] - s_star[cav][self.s_cav]
        f_s = free[self.s_rows]
        lo = np.concatenate([np.full(N * m, p["u_min"]), s_lo - f_s])
        hi = np.concatenate([np.full(N * m, p["u_max"]), s_hi - f_s])
        self.qp.update(q=q, l=lo, u=hi, P=P, A=A_qp)
        guess = shifted(self._plan, N, m)
        self.qp.warm_start(x=guess.reshape(-1))
        t3 = time.perf_counter()
        res = self.qp.solve()
        self.steps += 1
        if res.ok:
            plan = res.x.reshape(N, m)
        else:
            self.failures += 1
            plan = guess
        plan = np.clip(plan, p["u_min"], p["u_max"])
        self._plan = plan
        self.last_prediction = (free + T_N @ plan.reshape(-1)).reshape(N, n + m)
        u0 = plan[0]
        out = {obs.ids[1 + c]: float(max(0.0, obs.speed[1 + c] + dt * u0[j])) for j, c in enumerate(cav)}
        t4 = time.perf_counter()
        self._last = {**timings((t2 - t1) * 1e3, (t1 - t0 + t3 - t2) * 1e3, res.solve_ms,
                                (t4 - t0) * 1e3),
                      "solver_status": res.status, "iterations": res.iterations,
                      "solver_failed": int(not res.ok), "v_star": v_star}
        return out

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        return {"solver_failures": self.failures, "controller_steps": self.steps}
