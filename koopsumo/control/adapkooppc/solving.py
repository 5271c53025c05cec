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
            if ok:
                n_sl, s_max = self._take_solution(grp, res.x, y, obs, commands)
                slack_n, slack_max = slack_n + n_sl, max(slack_max, s_max)
                continue
            failed = 1
            status = res.status if status == "solved" else status
            self._counts["solver_failures"] += len(grp.systems)
            for sysm in grp.systems:
                sysm.age += 1
                for i in sysm.cav_pos:
                    vid = obs.ids[i]
                    u0 = self._fallback_jerk(vid, obs, int(i))
                    v_cmd = command_speed(float(obs.speed[i]), float(obs.accel[i]), u0, self.dt)
                    if v_cmd < 0.0:  # never command a negative speed (standstill)
                        v_cmd = 0.0
                        self._counts["negative_commands_clipped"] += 1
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

    def _take_solution(
        self, grp: Group, x: np.ndarray, y: np.ndarray | None, obs: Observation, commands: dict[str, float]
    ) -> tuple[int, float]:
        """A solved group: each system's plan, each CAV's command (``v + dt (a + dt u0)``,
        never negative, at most its speed bound), in one pass over the group's arrays
        (the per-system loop's numbers, bit for bit); (systems with an active slack, largest slack)."""
        for sysm in grp.systems:
            sysm.prev_x, sysm.age = x[sysm.xs], 1
            sysm.prev_y = None if y is None else y[sysm.ys]
        smax = np.maximum.reduceat(np.abs(x[grp.slack_idx]), grp.slack_starts) if len(grp.slack_idx) else np.zeros(0)
        c = grp.cav_pos
        if len(c):
            plans = x[grp.plan_idx]  # (CAVs, N)
            vids = [obs.ids[i] for i in c]
            self._plans.update(zip(vids, ((row, 0) for row in plans), strict=True))
            v = obs.speed[c]
            v_cmd = v + self.dt * (obs.accel[c] + self.dt * plans[:, 0])
            neg = v_cmd < 0.0  # never command a negative speed (standstill)
            self._counts["negative_commands_clipped"] += int(neg.sum())
            v_cmd[neg] = 0.0
            # the QP's speed bound holds to the solver's tolerance: hold it exactly
            vmax = np.array([self._vmax_of[vid] for vid in vids])
            commands.update(zip(vids, np.minimum(v_cmd, np.maximum(vmax, v)).tolist(), strict=True))
        return int((smax > self.cfg.slack_tol).sum()), float(smax.max()) if len(smax) else 0.0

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
