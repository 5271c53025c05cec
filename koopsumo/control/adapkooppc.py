"""Controller ``adapkooppc``: the composition-adaptive deep Koopman MPC (paper Section 4).

Each step:

1. split the chain into controlled systems (``communication`` / ``partition`` below);
   HDVs ahead of the first CAV are not controllable and are left out (their effect
   reaches the system only through the first CAV's leader speed);
2. encode the last P history steps ``[v, h, dv, a, l]`` of every HDV in all systems
   in ONE batched encoder call (numpy, no autograd) -> Koopman states s;
3. per system, the condensed predictor of its composition (cached per composition;
   :mod:`koopsumo.predictor`) gives the free response; the QP (Eq. 29-33,
   :mod:`koopsumo.predictor.mpc_problem`) gets new q, l, u and is solved warm-started
   from the shifted previous solution (OSQP set up once per composition);
4. command ``v_next = v + dt (a + dt u0)`` from the first jerk u0
   (:func:`koopsumo.predictor.kinematics.command_speed` says why).

Assumptions stated: the leader of each system (the head, or in a partition the vehicle
ahead of the system's CAV) keeps its current speed over the horizon; each CAV's
reference speed is the mean speed of its own leader over the last N_P steps; the
speed bound ``v_max: auto`` is min(road speed limit, the vehicle type's maxSpeed = IDM
v0) per vehicle, not Table 3's 150 m/s (a placeholder no vehicle can reach).

Modes: ``communication: full`` with ``partition: none`` solves one system over every
vehicle from the first CAV to the tail; ``partition: per_cav`` splits it into one
system per CAV (the CAV and the HDVs up to the next CAV), each with its own predictor
and QP, the leader of each held at its current speed. ``communication: follower_only``
(paper 6.3.2): each CAV sees only the vehicle directly behind it, so every CAV forms
its own system with that follower (if it is an HDV); the partition setting is then
implied. Separate systems share no variable and no constraint; with
``batch_systems: true`` (default) they go to OSQP as one block-diagonal QP per step
(the same optimum, one call's overhead instead of one per CAV), else one QP each.
The systems' free responses come from one pass over the cut chain.

A failed solve (any OSQP status but solved) falls back to the previous plan shifted by
the steps since it was made (while it lasts, N_P - 1 steps), else to a jerk-limited
move toward ``a = 0.5 (v_leader - v)``; each failed system counts in
``summary()['solver_failures']`` (a failed batched call counts all its systems). The
safety filter runs after this controller.

Timings in ``stats()``: ``encode_ms`` (the batched encoder call), ``assemble_ms``
(composition check / rebuild, free response, q/l/u, warm start), ``solve_ms`` (OSQP's
own solve time, summed over calls), ``total_ms`` (all of ``act``). A rebuild (first step,
a changed composition) lands in ``assemble_ms`` of its step.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.control.adapkooppc_params import (FALLBACK_GAIN, LINEAR_IDM, PARAMS, REPO_ROOT, check_model,
                                                linear_idm_model, parse_params, resolve_model_path)
from koopsumo.control.base import Observation, register
from koopsumo.control.qp import make_qp
from koopsumo.errors import ConfigError, DataError
from koopsumo.predictor.adaptation import DriverAdapter
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.kinematics import command_speed
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.systems import split_systems

__all__ = ["AdapKoopPC", "PARAMS", "REPO_ROOT", "check_model", "parse_params", "resolve_model_path"]

@dataclass
class _System:
    """One controlled system of the current chain."""

    members: np.ndarray  #: positions in the observation, leader first
    cav_pos: np.ndarray  #: positions of its CAVs in the observation
    cav_sel: np.ndarray  #: its CAVs' indices among the chain's CAVs
    rows: np.ndarray  #: its rows in the chain's flat free response
    problem: MpcProblem
    lo: np.ndarray  #: soft state bounds (fixed per composition)
    hi: np.ndarray
    xs: slice = field(default_factory=lambda: slice(0))  #: its variables in its group's QP
    ys: slice = field(default_factory=lambda: slice(0))  #: its constraint rows in its group's QP
    prev_x: np.ndarray | None = None
    prev_y: np.ndarray | None = None
    age: int = 0  #: steps since prev_x was solved


@dataclass
class _Group:
    """Systems solved in one QP call: one system, or (``batch_systems``) all of them as
    one block-diagonal QP. The systems share no variable and no constraint, so the
    optimum is each system's own; one call saves the per-call overhead."""

    systems: list[_System]
    qp: Any
    q: np.ndarray
    l: np.ndarray
    u: np.ndarray


@register("adapkooppc")
class AdapKoopPC:
    """Composition-adaptive Koopman MPC. ``AdapKoopPC(params, scenario, model=None)``;
    ``model`` (an object with A, B, C, P, dt, encode) overrides ``params.model``."""

    name = "adapkooppc"
    drives_cavs = True

    def __init__(self, params: dict[str, Any] | None, scenario: Any = None, model: Any = None) -> None:
        self.cfg = parse_params(dict(params or {}))
        if model is None and self.cfg["model"] == LINEAR_IDM:
            model = linear_idm_model(scenario)
        if model is None:
            from koopsumo.models.export import load_model

            model = load_model(resolve_model_path(self.cfg["model"], scenario), backend=self.cfg["encoder_backend"])
        check_model(model)
        self.model = model
        self.A, self.B, self.C = (np.asarray(getattr(model, k), np.float64) for k in ("A", "B", "C"))
        self.P = int(model.P)
        self.dt = float(getattr(scenario, "dt", getattr(model, "dt", 0.12)))
        mdt = getattr(model, "dt", None)
        if mdt is not None and abs(float(mdt) - self.dt) > 1e-9:
            raise ConfigError(f"controller.params.model: {getattr(model, 'name', '?')} has dt {mdt} s but the "
                              f"scenario runs dt {self.dt} s; allowed: a model trained at the scenario's dt")
        self.N = int(self.cfg["horizon"])
        self.weights = MpcWeights(self.cfg["q_cav_v"], self.cfg["q_hdv_dv"], self.cfg["r_u"], self.cfg["slack_weight"])
        c = self.cfg
        self.bounds = MpcBounds(c["h_min"], c["h_max"], c["v_min"], c["a_min"], c["a_max"], c["u_min"], c["u_max"])
        self._vmax_type = self._speed_limits(scenario)
        self._adapter = DriverAdapter.for_controller(self.A, self.B, self.dt, self.cfg)
        self._predictors: dict[tuple[str, ...], tuple[CondensedPredictor, MpcProblem]] = {}
        self._chains: dict[tuple, CondensedPredictor] = {}
        self._key: tuple | None = None
        self._systems: list[_System] = []
        self._groups: list[_Group] = []
        self._chain: CondensedPredictor | None = None
        self._hdv_pos = np.zeros(0, dtype=int)  #: chain HDVs (encoding order)
        self._cav_pos = np.zeros(0, dtype=int)  #: chain CAVs
        self._leaders = np.zeros(0, dtype=int)  #: held leader of each system
        self._s_prev: np.ndarray | None = None  #: states of the last step (reencode_every > 1)
        self._last_free: np.ndarray | None = None  #: chain free response of the last step
        self._last_ids: list[str] = []
        self._vl_prev = np.zeros(0)
        self._plans: dict[str, tuple[np.ndarray, int]] = {}
        self._last: dict[str, Any] = self._empty_stats()
        self._counts = {"steps": 0, "solver_failures": 0, "solver_failed_steps": 0, "slack_active_steps": 0,
                        "fallback_shifted_plan": 0, "fallback_track": 0, "rebuilds": 0, "qp_setups": 0,
                        "iterations_total": 0}

    # ---- configuration helpers -----------------------------------------------------
    def _speed_limits(self, scenario: Any) -> dict[str, float]:
        if self.cfg["v_max"] != "auto":
            return {"car": self.cfg["v_max"], "truck": self.cfg["v_max"]}
        if scenario is None:
            return {"car": 150.0, "truck": 150.0}  # Table 3's value when nothing else is known
        limit = float(scenario.road.speed_limit)
        return {t: min(limit, float(getattr(scenario.vtypes, t).v0)) for t in ("car", "truck")}

    @staticmethod
    def _empty_stats() -> dict[str, Any]:
        return {"encode_ms": 0.0, "assemble_ms": 0.0, "solve_ms": 0.0, "total_ms": 0.0,
                "solver_status": "none", "iterations": 0, "slack_active": 0, "slack_max": 0.0,
                "solver_failed": 0, "n_systems": 0}

    def _blocks(self, hdv_ids: list[str]) -> tuple[np.ndarray, np.ndarray]:
        return (self.A, self.B) if self._adapter is None else self._adapter.blocks(hdv_ids)

    def _problem(self, kinds: tuple[str, ...], hdv_ids: list[str]) -> tuple[CondensedPredictor, MpcProblem]:
        if kinds not in self._predictors or self._adapter is not None:  # adapted: per driver, not cached
            pred = CondensedPredictor(kinds, *self._blocks(hdv_ids), self.C, self.dt, self.N)
            self._predictors[kinds] = (pred, MpcProblem(pred, self.weights, self.bounds))
        return self._predictors[kinds]

    def _rebuild(self, obs: Observation) -> None:
        """New composition: systems, predictors (cached per kinds), one QP setup each.

        The systems' free responses come from one chain predictor: the systems' members
        in order, cut (leader speed held) at each system's first vehicle, so one
        batched pass serves every system; each system's own predictor (cached per
        kinds) gives its Gamma and QP matrices.
        """
        self._counts["rebuilds"] += 1
        if self._adapter is not None:
            self._adapter.forget(obs.ids)
        split = split_systems(obs.is_cav, self.cfg["communication"], self.cfg["partition"])
        systems: list[_System] = []
        chain = np.concatenate([m for m, _ in split]) if split else np.zeros(0, dtype=int)
        starts = np.cumsum([0] + [len(m) for m, _ in split])[:-1]
        kinds = tuple("cav" if obs.is_cav[i] else "hdv" for i in chain)
        ny = 3 * len(chain)
        hdv_of = lambda ms: [obs.ids[i] for i in ms if not obs.is_cav[i]]  # noqa: E731
        for (members, _), start in zip(split, starts):
            _, prob = self._problem(kinds[start:start + len(members)], hdv_of(members))
            vmax = np.array([self._vmax_type.get(obs.vtype[i], 150.0) for i in members])
            local = (3 * start + np.arange(3 * len(members)))[None, :] + ny * np.arange(self.N)[:, None]
            lo, hi = prob.state_bounds(vmax)
            cav_here = members[obs.is_cav[members]]
            n_before = sum(len(x.cav_pos) for x in systems)
            systems.append(_System(members=members, cav_pos=cav_here,
                                   cav_sel=np.arange(n_before, n_before + len(cav_here)),
                                   rows=local.reshape(-1), problem=prob, lo=lo, hi=hi))
        self._systems = systems
        batches = [systems] if (self.cfg["batch_systems"] and systems) else [[s] for s in systems]
        self._groups = [self._make_group(b) for b in batches]
        self._chain = None
        if split:
            ckey = (kinds, tuple(starts.tolist()))
            if ckey not in self._chains or self._adapter is not None:
                self._chains[ckey] = CondensedPredictor(kinds, *self._blocks(hdv_of(chain)), self.C, self.dt,
                                                        self.N, held=starts.tolist())
            self._chain = self._chains[ckey]
        self._hdv_pos = chain[~obs.is_cav[chain]] if split else np.zeros(0, dtype=int)
        self._cav_pos = chain[obs.is_cav[chain]] if split else np.zeros(0, dtype=int)
        self._leaders = np.array([m[0] - 1 for m, _ in split], dtype=int)
        self._s_prev = None  # staggered re-encoding restarts from a full encoding

    def _make_group(self, systems: list[_System]) -> _Group:
        import scipy.sparse as sp

        x0 = y0 = 0
        for sysm in systems:
            sysm.xs = slice(x0, x0 + sysm.problem.nx)
            sysm.ys = slice(y0, y0 + sysm.problem.m)
            x0, y0 = sysm.xs.stop, sysm.ys.stop
        if len(systems) == 1:
            P, A = systems[0].problem.P, systems[0].problem.A
        else:
            P = sp.block_diag([s.problem.P for s in systems], format="csc")
            A = sp.block_diag([s.problem.A for s in systems], format="csc")
        qp = make_qp(self.cfg["solver"], **self._solver_settings())
        qp.setup(P, np.zeros(x0), A, np.full(y0, -np.inf), np.full(y0, np.inf))
        self._counts["qp_setups"] += 1
        return _Group(systems=systems, qp=qp, q=np.zeros(x0), l=np.zeros(y0), u=np.zeros(y0))

    def _solver_settings(self) -> dict[str, Any]:
        if self.cfg["solver"] != "osqp":
            return {}
        out = {"eps_abs": self.cfg["eps_abs"], "eps_rel": self.cfg["eps_rel"], "max_iter": self.cfg["max_iter"],
               "warm_starting": self.cfg["warm_start"], "check_termination": self.cfg["check_termination"]}
        if self.cfg["time_limit"] > 0:
            out["time_limit"] = self.cfg["time_limit"]
        return out

    # ---- protocol --------------------------------------------------------------------
    def reset(self, obs: Observation) -> None:
        H = obs.history.shape[1]
        if H < self.P:
            raise ConfigError(f"controller.params.model: needs P = {self.P} history steps, the session keeps "
                              f"{H}; allowed: a model with P <= {H}")
        if obs.speed_history.shape[1] < self.N:
            raise ConfigError(f"controller.params.horizon: {self.N} exceeds the speed history "
                              f"({obs.speed_history.shape[1]} steps); allowed: <= {obs.speed_history.shape[1]}")
        self._key = None
        self._plans = {}
        self._counts.update({k: 0 for k in self._counts})
        if self._adapter is not None:
            self._adapter.forget([])

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        key = (tuple(obs.ids), obs.is_cav.tobytes())
        refresh = self._adapter is not None and self._counts["steps"] % self.cfg["adapt_every"] == 0
        if key != self._key or refresh:
            self._rebuild(obs)
            self._key = key
        t1 = time.perf_counter()
        s_all = self._encode(obs)
        if self._adapter is not None:  # each HDV's measured transition refits its acceleration row
            self._adapter.observe_many([obs.ids[i] for i in self._hdv_pos], s_all, self._counts["steps"])
        t2 = time.perf_counter()
        if self._chain is not None:
            c = self._cav_pos
            cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
            free = self._chain.free_response(cav_x, s_all, obs.speed[self._leaders])
            self._last_free, self._last_ids = free, obs.ids
            v_ref = obs.speed_history[c - 1, -self.N:].mean(axis=1)
            for grp in self._groups:
                self._load_step(grp, free, v_ref)
        t3 = time.perf_counter()
        commands, st = self._solve_all(obs)
        self._counts["steps"] += 1
        self._counts["iterations_total"] += int(st["iterations"])
        if st["solver_failed"]:
            self._counts["solver_failed_steps"] += 1
        if st["slack_active"]:
            self._counts["slack_active_steps"] += 1
        st.update({"encode_ms": (t2 - t1) * 1e3, "assemble_ms": ((t1 - t0) + (t3 - t2)) * 1e3,
                   "total_ms": (time.perf_counter() - t0) * 1e3, "n_systems": len(self._systems)})
        self._last = st
        return commands

    def _encode(self, obs: Observation) -> np.ndarray:
        """Koopman states (nh, d) of the chain's HDVs, one batched encoder call.

        With ``reencode_every = k > 1`` only every k-th HDV (round robin) is encoded
        from its history; the others advance their previous state with the model's own
        linear evolution ``s <- A s + B v_l`` driven by the leader speed measured at the
        previous step (an approximation the paper does not make; default k = 1).
        """
        n_h, d = len(self._hdv_pos), self.A.shape[0]
        if n_h == 0:
            return np.zeros((0, d))
        k = self.cfg["reencode_every"]
        if k == 1 or self._s_prev is None:
            fresh = np.arange(n_h)
        else:
            fresh = np.flatnonzero((np.arange(n_h) + self._counts["steps"]) % k == 0)
        if k > 1 and self._s_prev is not None:
            s = self._s_prev @ self.A.T + np.outer(self._vl_prev, self.B[:, 0])
        else:
            s = np.empty((n_h, d))
        if len(fresh):
            pos = self._hdv_pos[fresh]
            enc = np.asarray(self.model.encode(obs.history[pos, -self.P:, :]), np.float64)
            if enc.shape != (len(fresh), d):
                raise DataError(f"model encode: returned shape {enc.shape}; expected ({len(fresh)}, {d})")
            s[fresh] = enc
        if k > 1:
            self._s_prev, self._vl_prev = s, obs.speed[self._hdv_pos - 1].copy()
        return s

    def _load_step(self, grp: _Group, free: np.ndarray, v_ref_all: np.ndarray) -> None:
        """q, l, u of a group's systems from the chain's free response; warm start."""
        warm = self.cfg["warm_start"] and all(s.prev_x is not None for s in grp.systems)
        x_ws = np.empty(len(grp.q)) if warm else None
        y_ws = np.empty(len(grp.l)) if warm else None
        for sysm in grp.systems:
            q, l, u = sysm.problem.vectors(free[sysm.rows], v_ref_all[sysm.cav_sel], sysm.lo, sysm.hi)
            grp.q[sysm.xs], grp.l[sysm.ys], grp.u[sysm.ys] = q, l, u
            if warm:
                ix, iy = sysm.problem.shift_index(sysm.age)
                x_ws[sysm.xs] = sysm.prev_x[ix]
                y_ws[sysm.ys] = 0.0 if sysm.prev_y is None else sysm.prev_y[iy]
        grp.qp.update(q=grp.q, l=grp.l, u=grp.u)
        if warm:
            grp.qp.warm_start(x=x_ws, y=y_ws if getattr(grp.qp, "last_y", None) is not None else None)

    def _solve_all(self, obs: Observation) -> tuple[dict[str, float], dict[str, Any]]:
        commands: dict[str, float] = {}
        st = self._empty_stats()
        status, solve_ms, iters, failed, slack_n, slack_max = "solved", 0.0, 0, 0, 0, 0.0
        for grp in self._groups:
            res = grp.qp.solve()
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
                    slack_n += int(smax > self.cfg["slack_tol"])
                else:
                    sysm.age += 1
                for g, i in enumerate(sysm.cav_pos):
                    vid = obs.ids[i]
                    if U is not None:
                        self._plans[vid] = (U[:, g].copy(), 0)
                        u0 = float(U[0, g])
                    else:
                        u0 = self._fallback_jerk(vid, obs, int(i))
                    commands[vid] = command_speed(float(obs.speed[i]), float(obs.accel[i]), u0, self.dt)
        if not self._systems:
            status = "no_cav"
        st.update({"solver_status": status, "solve_ms": solve_ms, "iterations": iters,
                   "solver_failed": failed, "slack_active": slack_n, "slack_max": slack_max})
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

    def predicted_states(self) -> dict[str, np.ndarray]:
        """Diagnostics, off the hot path: the last step's planned prediction per vehicle id,
        (N, 3) rows [h, v, a] (CAV) or [h, v, dv] (HDV) at t+1..t+N, for systems whose
        last solve succeeded."""
        out: dict[str, np.ndarray] = {}
        if self._last_free is None:
            return out
        for sysm in self._systems:
            if sysm.prev_x is None or sysm.age != 1:
                continue
            pred = sysm.problem.pred
            es = (self._last_free[sysm.rows] + pred.gamma @ sysm.prev_x[: sysm.problem.nu]).reshape(self.N, pred.n, 3)
            for j, i in enumerate(sysm.members):
                out[self._last_ids[i]] = es[:, j]
        return out

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = dict(self._counts)
        out.update({"adapkooppc_model": str(getattr(self.model, "name", "?")),
                    "adapkooppc_communication": self.cfg["communication"],
                    "adapkooppc_partition": self.cfg["partition"], "adapkooppc_horizon": self.N,
                    "adapkooppc_solver": self.cfg["solver"]})
        if self._adapter is not None:
            out.update({f"adapt_{k}": v for k, v in self._adapter.stats().items()})
        return out
