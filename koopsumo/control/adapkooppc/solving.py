"""adapkooppc's solve step: every group's QP, the commands from the first jerks, and the
fallback when a solve fails (the previous plan shifted, else a jerk-limited move toward
``a = FALLBACK_GAIN (v_leader - v)``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from koopsumo.control.adapkooppc.groups import Group, System, empty_stats
from koopsumo.control.adapkooppc.settings import FALLBACK_GAIN, AdapKoopPCSettings
from koopsumo.observation import Observation
from koopsumo.predictor.kinematics import command_speed
from koopsumo.predictor.mpc_problem import MpcBounds


class SolveMixin:
    """The solve step of :class:`~koopsumo.control.adapkooppc.controller.AdapKoopPC`."""

    cfg: AdapKoopPCSettings
    dt: float
    bounds: MpcBounds
    _groups: list[Group]
    _systems: list[System]
    _counts: dict[str, int]
    _plans: dict[str, tuple[np.ndarray, int]]
    _vmax_of: dict[str, float]

    def _solve_all(self, obs: Observation) -> tuple[dict[str, float], dict[str, Any]]:
        commands: dict[str, float] = {}
        st = empty_stats()
        status, solve_ms, iters, failed, slack_n, slack_max = "solved", 0.0, 0, 0, 0, 0.0
        for grp in self._groups:
            res = grp.qp.solve()
            self._counts["solves"] += len(grp.systems)
            solve_ms += res.solve_ms
            iters += res.iterations
            ok = res.ok and res.x is not None
            y = getattr(grp.qp, "last_y", None)
            if not ok:
                failed = 1
                status = res.status if status == "solved" else status
                self._counts["solver_failures"] += len(grp.systems)
            for sysm in grp.systems:
                U = None
                if ok:
                    sysm.prev_x, sysm.age = res.x[sysm.xs], 1
                    sysm.prev_y = None if y is None else y[sysm.ys]
                    U = sysm.problem.jerks(sysm.prev_x)
                    sl = np.abs(sysm.problem.slacks(sysm.prev_x))
                    smax = float(sl.max()) if sl.size else 0.0
                    slack_max = max(slack_max, smax)
                    slack_n += int(smax > self.cfg.slack_tol)
                else:
                    sysm.age += 1
                for g, i in enumerate(sysm.cav_pos):
                    vid = obs.ids[i]
                    if U is not None:
                        self._plans[vid] = (U[:, g].copy(), 0)
                        u0 = float(U[0, g])
                    else:
                        u0 = self._fallback_jerk(vid, obs, int(i))
                    v_cmd = command_speed(float(obs.speed[i]), float(obs.accel[i]), u0, self.dt)
                    if v_cmd < 0.0:  # never command a negative speed (standstill)
                        v_cmd = 0.0
                        self._counts["negative_commands_clipped"] += 1
                    # the QP's speed bound holds to the solver's tolerance: hold it exactly
                    commands[vid] = min(v_cmd, max(self._vmax_of[vid], float(obs.speed[i])))
        if not self._systems:
            status = "no_cav"
        st.update(
            {
                "solver_status": status,
                "solve_ms": solve_ms,
                "iterations": iters,
                "solver_failed": failed,
                "slack_active": slack_n,
                "slack_max": slack_max,
            }
        )
        return commands, st

    def _fallback_jerk(self, vid: str, obs: Observation, i: int) -> float:
        plan = self._plans.get(vid)
        if plan is not None and plan[1] + 1 < len(plan[0]):
            u, age = plan[0], plan[1] + 1
            self._plans[vid] = (u, age)
            self._counts["fallback_shifted_plan"] += 1
            return float(u[age])
        self._plans.pop(vid, None)
        self._counts["fallback_track"] += 1
        b = self.bounds
        a_des = float(np.clip(FALLBACK_GAIN * (obs.speed[i - 1] - obs.speed[i]), b.a_min, b.a_max))
        return float(np.clip((a_des - obs.accel[i]) / self.dt, b.u_min, b.u_max))
