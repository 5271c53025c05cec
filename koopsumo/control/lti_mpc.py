"""Controller ``lti_mpc``: MPC on the linearised LCC model with the true HDV model.

The baseline "LTI-MPC" of the paper (Section 6.2) as Wang et al.'s reference defines
it (soc-ucsd/DeeP-LCC ``qp_MPC``; docs/DESIGN.md §8). It is granted the true model: it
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
4. QP over N steps: ``min sum ||y||_Q^2 + ||u||_R^2 + rho ||slack||^2``, Q =
   diag(weights.v per v~, weights.s per CAV s~), R = weights.u I, ``u_min <= u <= u_max``
   (hard) and the CAV spacing bounds, soft: ``h_lo(v) <= s <= h_hi(v)`` by speed from
   the CAV type's IDM s0 and T, plus the safety filter's gap condition at the speeds
   the shifted previous plan predicts (:mod:`koopsumo.control.envelope`); the future
   head error from the head's decaying-acceleration prediction. Rows that do not
   depend on U are left out (they carry no decision).
5. Apply u(k): speed command ``max(0, v + dt u)`` for the coming step. A failed solve
   reuses the previous plan shifted by one step (counted in ``solver_failures``).
   Stalls are counted.

OSQP runs without its Ruiz equilibration (``solver.scaling: 0``): when a CAV is closer
than its safety gap (a hard brake passing through a long platoon) many soft spacing
rows are active with slacks of metres at weight 1e4 against jerk weights of order 1;
scaled, ADMM then stalls at max_iter (23 % of the steps of a 50-vehicle brake case),
unscaled it converges in a few hundred iterations on the same QPs.
max_iter is 10000 (the hardest of those QPs took 7325 iterations unscaled). The
``paper`` preset keeps OSQP's default scaling (10) and max_iter 4000, so its results
are unchanged.

``preset: paper`` is the reference's formulation exactly as before: hard
``s_min - s* <= s~_CAV <= s_max - s*`` (20-150 m), future head error 0, no safety
row, no slack; it is primal infeasible whenever the bounds cannot hold (urban speeds).

Defaults: the reference's weights and acceleration bounds, horizons kept in seconds
(Tini 20 x 0.05 s -> 8 x 0.12 s, N 50 x 0.05 s -> 21 x 0.12 s). The reference's
spacing bounds [5, 40] m belong to its OVM at 15 m/s; with the paper's IDMs the
equilibrium gap at 25 m/s is 41.6 m (car), so the ``paper`` preset uses the paper's
CAV gap bounds (Table 3: 20 <= h <= 150 m), shared with adapkooppc.
"""

from __future__ import annotations

import operator
import time
from typing import Annotated, Any, ClassVar

import numpy as np
import scipy.linalg as sl
from pydantic import Field

from koopsumo.control.base import Observation
from koopsumo.control.common import past_window, shifted, timings
from koopsumo.control.envelope import StallMonitor, filter_params, predict_leader, safe_gap
from koopsumo.control.setting_groups import Every, Iterations, LccSettings, Scaling, SolverSettings, Tolerance
from koopsumo.control.settings import check_order, deep_merge, parse_settings
from koopsumo.idm import equilibrium_speed_cap
from koopsumo.predictor.lcc import IDM_KEYS, euler, lcc_continuous, lifted, linearize, output_matrix
from koopsumo.predictor.lcc_qp import CondensedLccQP, SpacingRows, SparseLccQP, rollout


def _least_squares(O: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """argmin ||O x - rhs||: normal equations (O has full column rank and cond(O) ~ 20 at
    50 vehicles: ~0.4 ms against lstsq's SVD, ~7 ms); lstsq when O'O is near singular."""
    G = O.T @ O
    try:
        c = sl.cho_factor(G)
        d = np.abs(np.diag(c[0]))
        if d.min() > 1e-6 * d.max():
            x: np.ndarray = sl.cho_solve(c, O.T @ rhs)
            return x
    except np.linalg.LinAlgError:
        pass
    x = np.linalg.lstsq(O, rhs, rcond=None)[0]
    return x


_IDM_ITEMS = operator.itemgetter(*IDM_KEYS)


class LtiMpcSolver(SolverSettings):
    """``solver`` of ``lti_mpc``: tighter tolerances, no Ruiz scaling (see the module docstring),
    and ``check_termination`` 5 instead of OSQP's 25: warm-started from the shifted plan the
    solves converge within 5 iterations at 50 vehicles, so checking every 25 spent 20 more
    (commands within 2e-6 m/s of the old setting's, docs/PERFORMANCE.md)."""

    eps_abs: Annotated[float, Field(gt=0, description="OSQP absolute tolerance")] = 1e-5
    eps_rel: Tolerance = 1e-5
    max_iter: Iterations = 10000
    scaling: Scaling = 0
    check_termination: Every = 5


class LtiMpcSettings(LccSettings):
    """Parameters of ``lti_mpc`` (reference weights, horizons kept in seconds)."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {
        **LccSettings.PRESETS,
        "paper": deep_merge(LccSettings.PRESETS["paper"], {"solver": {"scaling": 10, "max_iter": 4000}}),
    }

    solver: LtiMpcSolver = LtiMpcSolver()


class LtiMpc:
    name = "lti_mpc"
    drives_cavs = True
    Settings: ClassVar[type[LtiMpcSettings]] = LtiMpcSettings
    #: the QP's form: None = sparse on OSQP, condensed on a dense backend; "condensed" forces it
    formulation: ClassVar[str | None] = None

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        cfg = parse_settings(self.Settings, self.name, params)
        check_order(self.name, cfg, ("bounds.u_min", "bounds.u_max"), ("bounds.s_min", "bounds.s_max"))
        self.cfg: LtiMpcSettings = cfg
        self.dt = float(getattr(scenario, "dt", 0.12))
        self.policy = cfg.envelope.spacing_policy(cfg.bounds.s_min, cfg.bounds.s_max)
        self.filter = filter_params(scenario)
        self.stall = StallMonitor(self.dt, cfg.envelope.stall_s)
        self._key: tuple | None = None
        self._plan: np.ndarray | None = None
        self._last: dict[str, Any] = timings(0.0, 0.0, 0.0, 0.0)
        self.failures = self.steps = self.clipped = self.slack_steps = 0
        self.last_state: np.ndarray | None = None
        self._soft = cfg.bounds.soft

    # ---- composition-dependent structure -------------------------------------------
    def _build(self, is_cav: np.ndarray, cav_idm: list[dict[str, float]]) -> None:
        w, solver, N = self.cfg.weights, self.cfg.solver, self.cfg.horizon
        n, m = len(is_cav), int(is_cav.sum())
        self.n, self.m = n, m
        self.cav = np.flatnonzero(is_cav)  # positions 0..n-1 among the followers
        self.C = output_matrix(is_cav)
        self.out_idx = np.argmax(self.C, axis=1)  # y = x[out_idx]: C selects states
        self.q_out = np.concatenate([np.full(n, w.v), np.full(m, w.s)])
        self.lines = self.policy.lines(cav_idm)  # (m, 4) per CAV
        # spacing rows (step k, CAV j, speed coefficient, kind) that U can move
        A, B, H = lcc_continuous(is_cav, np.full((n, 3), 0.5))
        Ad, Bd, _ = euler(A, B, H, self.dt)
        _, T = lifted(Ad, Bd, self.C, N)
        kinds = [("h", 0.0)] if self.policy.fixed else [("lo", 1), ("hi", 3)]
        spec = [
            (k, j, (0.0 if c == 0.0 else self.lines[j, int(c)]), kd)
            for k in range(N)
            for kd, c in kinds
            for j in range(m)
        ]
        s_rows = np.array([k * (n + m) + n + j for k, j, _, _ in spec], dtype=int)
        v_rows = np.array([k * (n + m) + self.cav[j] for k, j, _, _ in spec], dtype=int)
        coef = np.array([c for _, _, c, _ in spec])
        keep = np.abs(T[s_rows] - coef[:, None] * T[v_rows]).max(axis=1) > 0
        self.s_rows, self.v_rows, self.coef = s_rows[keep], v_rows[keep], coef[keep]
        self.s_cav = np.array([x[1] for x in spec], dtype=int)[keep]
        self.s_step = np.array([x[0] for x in spec])[keep]
        self.s_kind = np.array([x[3] for x in spec])[keep]
        self.ns = int(keep.sum()) if self._soft else 0
        settings = solver.osqp_options()
        if solver.backend == "osqp" and self.formulation != "condensed":
            rows = SpacingRows(self.s_step, 2 * self.cav[self.s_cav], 2 * self.cav[self.s_cav] + 1, self.coef)
            state_w = np.diag(self.C.T @ (self.q_out[:, None] * self.C)).copy()
            self.form: SparseLccQP | CondensedLccQP = SparseLccQP(
                np.abs(Ad) > 0, Bd, state_w, rows, N, w.u, w.slack, self._soft, settings
            )
        else:  # a dense backend: the condensed form (few variables)
            sel = (self.s_rows, self.v_rows, self.coef)
            weights = (w.u, w.slack)
            self.form = CondensedLccQP(self.C, self.q_out, sel, T, N, m, weights, self._soft, solver.backend, settings)
        self._plan = None

    # ---- protocol ------------------------------------------------------------------
    def reset(self, obs: Observation) -> None:
        self._key = None
        self._plan = None
        self.stall.reset()
        self.failures = self.steps = self.clipped = self.slack_steps = 0

    def _model(
        self, obs: Observation, is_cav: np.ndarray, v_star: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """s* (n,) and the Euler matrices Ad, Bd, Hd of the platoon linearised at v*."""
        try:
            prm = np.array([_IDM_ITEMS(obs.idm[i]) for i in range(1, self.n + 1)])
        except KeyError:  # an entry without delta: IDM's 4
            prm = np.array([[obs.idm[i].get(k, 4.0) for k in IDM_KEYS] for i in range(1, self.n + 1)])
        lin_a = linearize(prm, equilibrium_speed_cap(v_star, prm[:, 4]))  # (n, 4): s*, alpha1..3
        A, B, H = lcc_continuous(is_cav, lin_a[:, 1:])
        Ad, Bd, Hd = euler(A, B, H, self.dt)
        return lin_a[:, 0], Ad, Bd, Hd

    def _estimate(
        self, obs: Observation, v_star: float, s_star: np.ndarray, Ad: np.ndarray, W: np.ndarray
    ) -> np.ndarray:
        """x(k) by least squares on the observability matrix from samples k-Tini..k-1.

        ``y = O x(k-Tini) + y_w`` with ``y_w`` the response to the inputs from rest: one
        pass of the model gives y_w and its final state x_w, and ``x(k) = Ad^Tini
        x(k-Tini) + x_w`` (the same estimate as stacking the Toeplitz matrix of the inputs,
        without building it)."""
        Tini, cav, out = self.cfg.t_ini, self.cav, self.out_idx
        v, h, a_next, _ = past_window(obs, Tini)
        y = np.vstack([v[1:] - v_star, h[1 + cav] - s_star[cav][:, None]])  # (p, Tini)
        w = np.vstack([a_next[1 + cav], v[:1] - v_star])  # (m+1, Tini): u(j), eps(j)
        drive = (W @ w).T  # (Tini, nx)
        O = np.empty((Tini, len(out), Ad.shape[0]))
        O[0] = self.C
        x_w = np.zeros(Ad.shape[0])
        y_w = np.empty((Tini, len(out)))
        for j in range(Tini):
            if j:
                O[j] = O[j - 1] @ Ad
            y_w[j] = x_w[out]
            x_w = Ad @ x_w + drive[j]
        x = _least_squares(O.reshape(Tini * len(out), -1), (y.T - y_w).reshape(-1))
        for _ in range(Tini):
            x = Ad @ x
        state: np.ndarray = x + x_w
        return state

    def _bounds(
        self, y_bar: np.ndarray, eps: np.ndarray, v_star: float, s_star_cav: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of the spacing rows ``s~ - c v~`` (in the row's error units) for this step."""
        b, j = self.cfg.bounds, self.s_cav
        if self.policy.fixed:
            return b.s_min - s_star_cav[j], b.s_max - s_star_cav[j]
        lo = np.full(len(j), -np.inf)
        hi = np.full(len(j), np.inf)
        is_lo = self.s_kind == "lo"
        lo[is_lo] = self.lines[j[is_lo], 0] + self.coef[is_lo] * v_star - s_star_cav[j[is_lo]]
        hi[~is_lo] = self.lines[j[~is_lo], 2] + self.coef[~is_lo] * v_star - s_star_cav[j[~is_lo]]
        if self.cfg.envelope.safety_row:
            v_bar = y_bar[self.v_rows[is_lo]] + v_star
            lead = self.cav[j[is_lo]] - 1
            rows_l = self.s_step[is_lo] * (self.n + self.m) + np.maximum(lead, 0)
            v_l = np.where(lead < 0, eps[self.s_step[is_lo]], y_bar[rows_l]) + v_star
            need = safe_gap(v_bar, v_l, *self.filter)
            lo[is_lo] = np.maximum(lo[is_lo], need - s_star_cav[j[is_lo]] - self.coef[is_lo] * (v_bar - v_star))
        return lo, hi

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        b, env, N, Tini, dt = self.cfg.bounds, self.cfg.envelope, self.cfg.horizon, self.cfg.t_ini, self.dt
        is_cav = np.asarray(obs.is_cav[1:], bool)
        key = obs.composition()
        if not is_cav.any():
            return {}
        if key != self._key:
            self._build(is_cav, [obs.idm[1 + c] for c in np.flatnonzero(is_cav)])
            self._key = key
        m, cav = self.m, self.cav
        v_star = float(np.mean(obs.speed_history[0, -Tini:]))
        s_star, Ad, Bd, Hd = self._model(obs, is_cav, v_star)
        t1 = time.perf_counter()
        x = self.last_state = self._estimate(obs, v_star, s_star, Ad, np.hstack([Bd, Hd]))
        t2 = time.perf_counter()
        a0 = obs.accel[:1] if env.leader == "decay" else np.zeros(1)
        eps = predict_leader(obs.speed[:1], a0, N, dt, env.leader_tau)[0] - v_star  # head, steps k..
        # the head's predicted speed error enters the prediction only with leader: decay
        eps_model = eps if env.leader == "decay" else np.zeros(N)
        self._rollout = lambda U: rollout(Ad, Bd, Hd, x, U, eps_model)
        guess = shifted(self._plan, N, m)
        X_guess = self._rollout(guess)
        y_bar = (X_guess @ self.C.T).reshape(-1)
        bounds = (*self._bounds(y_bar, eps, v_star, s_star[cav]), b.u_min, b.u_max)
        t3 = time.perf_counter()
        if isinstance(self.form, SparseLccQP):
            res = self.form.solve(Ad, Hd, x, eps_model, X_guess, guess, bounds)
        else:
            res = self.form.solve(Ad, Bd, Hd, x, eps_model, guess, bounds)
        t4 = time.perf_counter()
        out = self._apply(obs, res, guess)
        t5 = time.perf_counter()
        self._last = {
            **timings((t2 - t1) * 1e3, (t1 - t0 + t3 - t2 + t5 - t4) * 1e3, (t4 - t3) * 1e3, (t5 - t0) * 1e3),
            "solver_status": res.status,
            "iterations": res.iterations,
            "solver_failed": int(not res.ok),
            "v_star": v_star,
        }
        return out

    def _apply(self, obs: Observation, res: Any, guess: np.ndarray) -> dict[str, float]:
        """Commands from the solution (or the shifted plan); counters; stalls."""
        b, N, m, dt, cav = self.cfg.bounds, self.cfg.horizon, self.m, self.dt, self.cav
        self.steps += 1
        if res.ok:
            plan = res.x[: N * m].reshape(N, m)
            slack = self.form.slack(res.x)
            self.slack_steps += int(len(slack) > 0 and np.max(np.abs(slack)) > 1e-2)
        else:
            self.failures += 1
            plan = guess
        plan = np.clip(plan, b.u_min, b.u_max)
        self._plan = plan
        v_cmd = obs.speed[1 + cav] + dt * plan[0]
        self.clipped += int(np.sum(v_cmd < 0))
        ids = [obs.ids[1 + c] for c in cav]
        self.stall.update(ids, obs.speed[1 + cav], obs.speed[cav], obs.gap[1 + cav], self.lines[:, 0])
        return {vid: float(max(0.0, v)) for vid, v in zip(ids, v_cmd, strict=False)}

    @property
    def last_prediction(self) -> np.ndarray | None:
        """The outputs (N, p) the model predicts under the applied plan (computed when read)."""
        if self._plan is None or not hasattr(self, "_rollout"):
            return None
        pred: np.ndarray = self._rollout(self._plan) @ self.C.T
        return pred

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        return {
            "solver_failures": self.failures,
            "solves": self.steps,  # one QP per step
            "controller_steps": self.steps,
            "slack_steps": self.slack_steps,
            "negative_commands_clipped": self.clipped,
            "lti_mpc_preset": self.cfg.preset,
            **self.stall.summary(),
        }


#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "LtiMpc"
