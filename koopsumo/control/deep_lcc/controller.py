"""Controller ``deep_lcc``: DeeP-LCC (Wang et al., IEEE TCST 2023), data from SUMO.

Model-free: it never reads ``Observation.idm``. Pieces:

* offline data (:mod:`koopsumo.control.deep_lcc.data`): the scenario's platoon driven
  in SUMO near ``v*`` (default: the scenario's initial speed) with persistently
  exciting CAV accelerations and head speeds, seeded, cached on disk;
* Hankel matrices and the regularised QP in g (:mod:`koopsumo.control.deep_lcc.core`),
  set up once per run (only q, l, u change), solved exactly in its dual;
* each step: ``v*`` = mean head speed over the last Tini samples, the CAV's desired
  spacing ``s*(v*)`` from its spacing policy, past samples k-Tini..k-1 re-expressed
  around the current (v*, s*), spacing bounds re-expressed around the current s*
  (the reference computes them once), apply the first input as the speed command
  ``v + dt u``. A failed solve reuses the previous plan shifted (counted).

Spacing policy: the reference updates s* with a nominal OVM spacing policy (a model of
what the CAV wants, not of the HDVs). Here the CAV's policy is the IDM equilibrium gap
of the scenario's vType for the CAV's own type (car), bumper to bumper: at 25 m/s 41.6 m.

Operating envelope (:mod:`koopsumo.control.envelope`): soft spacing bounds by speed
(``s - T_lo v >= s0_lo``, ``s - T_hi v <= s0_hi`` from the CAV type's IDM, one slack per
row), the future head error ``Ef g`` from the head's decaying-acceleration prediction
(the reference: 0), the safety filter's gap condition at the speeds of the previous
prediction, stalls counted. ``preset: paper`` restores the reference's hard [20, 150] m
rows and ``Ef g = 0`` exactly.

Defaults: reference weights (1, 0.5, 0.1), lambda_g = 100, lambda_y = 1e4, u in [-5, 2];
horizons kept in seconds at dt = 0.12 s: Tini = 8 (0.96 s), N = 21 (2.52 s); T = 1200
samples (144 s, Distributed-DeeP-LCC's T): g has T - L + 1 = 1172 entries against
(m + 1 + p) L = 435 Hankel rows in the small scenario. Spacing bounds of the paper preset: the
paper's CAV gap bounds [20, 150] m (the reference's [5, 40] m belong to its OVM at 15 m/s).
Measured on the small scenario (seed 7): the input Hankel ``[U; E]`` has full row rank
87/87 (persistently exciting); the full ``[U; E; Y]`` has numerical rank 324/435 (an
LTI platoon of order 20 would give 87 + 20 = 107; IDM's nonlinearity adds the rest).
The QP in g is solved exactly in its dual (``qp_form: dual``, the default,
:mod:`koopsumo.control.deep_lcc.dual`): P and the rows are constant, so the dual Hessian
(rows x rows) is computed once and each step is a dual active-set solve warm-started from
the previous working set (~3 ms CPU near equilibrium at 50 vehicles against ~165 ms for
OSQP on the QP in g; where nearly every planned input is at a bound the working set moves
by ~100 rows per step and a step costs 100-200 ms; the commands agree with OSQP's to its
tolerance, docs/PERFORMANCE.md). ``qp_form: g`` is
OSQP on the QP in g: eps 1e-4, polishing off (docs/DESIGN.md §8), ``check_termination`` 5
(see :data:`~koopsumo.control.deep_lcc.core.DEEP_LCC_OSQP`); it is also used where the
dual is not positive definite (hard spacing rows, ``preset: paper``, on dependent data).
``qp_form: reduced`` solves the same QP in the values of its constraint rows
(:mod:`koopsumo.control.deep_lcc.reduced`), but its rank truncation changes the closed
loop measurably (docs/PERFORMANCE.md), so it is opt-in.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from koopsumo.control.base import Observation
from koopsumo.control.common import past_window, shifted, timings
from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings
from koopsumo.control.deep_lcc.data import data_spec, load_or_collect
from koopsumo.control.deep_lcc.settings import DeepLccParams
from koopsumo.control.envelope import StallMonitor, filter_params, predict_leader, safe_gap
from koopsumo.control.settings import check_order, parse_settings
from koopsumo.errors import ConfigError
from koopsumo.idm import equilibrium_gap, equilibrium_speed_cap


class DeepLcc:
    name = "deep_lcc"
    drives_cavs = True
    Settings: ClassVar[type[DeepLccParams]] = DeepLccParams

    def __init__(self, params: dict[str, Any] | None, scenario: Any) -> None:
        cfg = parse_settings(self.Settings, self.name, params)
        check_order(self.name, cfg, ("bounds.u_min", "bounds.u_max"), ("bounds.s_min", "bounds.s_max"))
        _check_scenario(cfg, scenario)
        self.cfg: DeepLccParams = cfg
        self.dt = float(scenario.dt)
        self.vtypes = scenario.vtypes
        d = cfg.data
        v_data = d.v_star if d.v_star >= 0 else float(scenario.initial_speed)
        seed = d.seed if d.seed >= 0 else int(scenario.seed)
        t0 = time.perf_counter()
        spec = data_spec(scenario, d.T, v_data, seed, d.k_s, d.k_v)
        raw, self.data_path, self.data_cached = load_or_collect(
            spec, Path(d.cache_dir).expanduser() if d.cache_dir else None
        )
        self.data_s = time.perf_counter() - t0
        self.is_cav = raw["is_cav"].astype(bool)
        cav = np.flatnonzero(self.is_cav)
        self.cav = cav
        self.composition = tuple(
            ("cav" if c else f"hdv:{rv.type}") for c, rv in zip(self.is_cav[1:], scenario.platoon(), strict=False)
        )
        s_data = np.array([self._s_star(scenario.platoon()[i - 1].type, v_data) for i in cav])
        yd = np.hstack([raw["v"][:, 1:] - v_data, raw["h"][:, cav] - s_data])
        self.policy = cfg.envelope.spacing_policy(cfg.bounds.s_min, cfg.bounds.s_max)
        self.filter = filter_params(scenario)
        self.lines = self.policy.lines([getattr(self.vtypes, scenario.platoon()[i - 1].type) for i in cav])
        t1 = time.perf_counter()
        self.core = DeepLccCore(
            raw["u"],
            raw["eps"],
            yd,
            core_settings(cfg),
            backend=cfg.solver.backend,
            spacing=None if self.policy.fixed else self.lines[:, [1, 3]],
            v_index=cav - 1,
            soft=cfg.bounds.soft,
            slack_weight=cfg.weights.slack,
            form=cfg.qp_form,
        )
        self.setup_s = time.perf_counter() - t1
        self.rank = self.core.rank
        self._plan: np.ndarray | None = None
        self._y_prev: np.ndarray | None = None
        self._last: dict[str, Any] = timings(0.0, 0.0, 0.0, 0.0)
        self.stall = StallMonitor(self.dt, cfg.envelope.stall_s)
        self.failures = self.steps = self.mismatch = self.slack_steps = 0

    def _s_star(self, vtype: str, v: float) -> float:
        vt = getattr(self.vtypes, vtype)
        return equilibrium_gap(vt, equilibrium_speed_cap(v, vt.v0))

    def reset(self, obs: Observation) -> None:
        self._plan = self._y_prev = None
        self.stall.reset()
        self.failures = self.steps = self.mismatch = self.slack_steps = 0

    def _bounds(self, v_star: float, s_star: np.ndarray, e_f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of the core's spacing rows [m] (in s~ - T v~ units) for this step."""
        c, b = self.core, self.cfg.bounds
        j = c.row_cav
        if self.policy.fixed:
            return b.s_min - s_star[j], b.s_max - s_star[j]
        coef = np.where(c.row_kind == "lo", self.lines[j, 1], self.lines[j, 3])
        lo = np.where(c.row_kind == "lo", self.lines[j, 0] + coef * v_star - s_star[j], -np.inf)
        hi = np.where(c.row_kind == "hi", self.lines[j, 2] + coef * v_star - s_star[j], np.inf)
        if self.cfg.envelope.safety_row and self._y_prev is not None:
            y_bar = np.vstack([self._y_prev[1:], self._y_prev[-1:]])  # the previous prediction, shifted
            k, vi = c.row_step, self.cav[j] - 1
            v_bar = y_bar[k, vi] + v_star
            v_l = np.where(vi == 0, e_f[k], y_bar[k, np.maximum(vi - 1, 0)]) + v_star
            need = safe_gap(v_bar, v_l, *self.filter) - s_star[j] - coef * (v_bar - v_star)
            lo = np.where(c.row_kind == "lo", np.maximum(lo, need), lo)
        return lo, hi

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        b, env, Tini, dt = self.cfg.bounds, self.cfg.envelope, self.cfg.t_ini, self.dt
        if obs.composition() != self.composition:
            self.mismatch += 1  # the data describe another platoon: leave the CAVs to SUMO
            return {}
        cav = self.cav
        v_star = float(np.mean(obs.speed_history[0, -Tini:]))
        s_star = np.array([self._s_star(obs.vtype[i], v_star) for i in cav])
        v, h, a_next, v_next = past_window(obs, Tini)
        u_ini = a_next[cav].T  # (Tini, m)
        e_ini = v_next[0] - v_star  # eps(j) = v_0(j+1) - v*
        y_ini = np.hstack([v[1:].T - v_star, h[cav].T - s_star])
        t1 = time.perf_counter()
        m, N = len(cav), self.cfg.horizon
        a0 = obs.accel[:1] if env.leader == "decay" else np.zeros(1)
        e_f = predict_leader(obs.speed[:1], a0, N + 1, dt, env.leader_tau)[0, 1:] - v_star  # v_0(k+1..)
        s_lo, s_hi = self._bounds(v_star, s_star, e_f)
        u_plan, y_plan, res = self.core.solve(u_ini, e_ini, y_ini, s_lo, s_hi, e_f if env.leader == "decay" else None)
        self.steps += 1
        if res.ok:
            plan, self._y_prev = u_plan, y_plan
            self.slack_steps += int(self.core.slack_max > 1e-2)
        else:
            self.failures += 1
            plan = shifted(self._plan, N, m)
        plan = np.clip(plan, b.u_min, b.u_max)
        self._plan = plan
        v_cmd = obs.speed[cav] + dt * plan[0]
        self.stall.update([obs.ids[i] for i in cav], obs.speed[cav], obs.speed[cav - 1], obs.gap[cav], self.lines[:, 0])
        out = {obs.ids[i]: float(max(0.0, v_cmd[j])) for j, i in enumerate(cav)}
        t2 = time.perf_counter()
        self._last = {
            **timings((t1 - t0) * 1e3, 0.0, res.solve_ms, (t2 - t0) * 1e3),
            "solver_status": res.status,
            "iterations": res.iterations,
            "solver_failed": int(not res.ok),
            "v_star": v_star,
        }
        return out

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        return {
            "solver_failures": self.failures,
            "solves": self.steps,  # one QP per step
            "controller_steps": self.steps,
            "composition_mismatch_steps": self.mismatch,
            "slack_steps": self.slack_steps,
            "deep_lcc_preset": self.cfg.preset,
            **self.stall.summary(),
            "hankel_rank": self.rank,
            "data_file": str(self.data_path),
            "data_from_cache": self.data_cached,
            "data_s": round(self.data_s, 3),
            "qp_setup_s": round(self.setup_s, 3),
            "qp_variables": self.core.ng,
        }


def _check_scenario(cfg: DeepLccParams, scenario: Any) -> None:
    """ConfigError unless ``scenario`` is a fixed platoon with room for the data's Hankel depth."""
    if scenario is None:
        raise ConfigError("controller 'deep_lcc': needs the scenario to collect its data; allowed: a Scenario")
    if getattr(scenario, "sumo", None) is not None:
        raise ConfigError(
            "controller.type: 'deep_lcc' collects its data on the generated road and "
            "needs a fixed platoon; allowed: a scenario with 'vehicles' (no 'sumo')"
        )
    L = cfg.t_ini + cfg.horizon
    if cfg.data.T < 2 * L:
        raise ConfigError(
            f"controller.params.data.T: {cfg.data.T} is not allowed for 'deep_lcc'; "
            f"allowed: >= {2 * L} (2 (t_ini + horizon))"
        )


def core_settings(cfg: DeepLccParams) -> DeepLccSettings:
    """The Hankel QP's settings (:class:`~.core.DeepLccSettings`) from the controller's."""
    w, b = cfg.weights, cfg.bounds
    return DeepLccSettings(
        t_ini=cfg.t_ini,
        horizon=cfg.horizon,
        weight_v=w.v,
        weight_s=w.s,
        weight_u=w.u,
        lambda_g=w.lambda_g,
        lambda_y=w.lambda_y,
        u_min=b.u_min,
        u_max=b.u_max,
        osqp=cfg.solver.osqp_options(),
    )
