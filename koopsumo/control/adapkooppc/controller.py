"""Controller ``adapkooppc``: the composition-adaptive deep Koopman MPC (paper Section 4).

Each step:

1. split the chain into controlled systems (``systems.communication`` / ``systems.partition`` below);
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

Operating envelope (:mod:`koopsumo.control.envelope`; ``preset: paper`` turns each
back to the paper): gap bounds by speed per vehicle type (paper: 20-150 m); the leader
of each system (the head, or in a partition the vehicle ahead of the system's CAV)
predicted with a decaying acceleration (paper: its current speed held); the safety
filter's gap condition as a soft row on each CAV's gap (paper: none); each CAV's
reference speed the traffic's equilibrium estimate with a weak gap anchor and a closing
cap (:mod:`koopsumo.control.adapkooppc.reference`; paper: the leader's mean speed over
N_P). Every
driver-dependent quantity (spacing bounds, anchor, cap, stall bound) comes from each
vehicle's own IDM as SUMO simulates it (``obs.idm``), not from the scenario's ``vtypes``.
Commands are never negative; stalls are counted. ``bounds.v_max: auto``: min(road speed limit,
the vehicle's maxSpeed), not Table 3's 150 m/s (a placeholder no vehicle can reach).

Adaptation hook: :meth:`AdapKoopPC.set_hdv_blocks` replaces the HDV model's A, B (C
stays) between steps, e.g. from an online estimate; the composition's predictors and
QPs are rebuilt on the next step.

Modes (``systems``): ``communication: full`` with ``partition: none`` solves one system over every
vehicle from the first CAV to the tail; ``partition: per_cav`` splits it into one
system per CAV (the CAV and the HDVs up to the next CAV), each with its own predictor
and QP, the leader of each held at its current speed. ``communication: follower_only``
(paper 6.3.2): each CAV sees only the vehicle directly behind it, so every CAV forms
its own system with that follower (if it is an HDV); the partition setting is then
implied. Separate systems share no variable and no constraint; with
``systems.batch: true`` (default) they go to OSQP as one block-diagonal QP per step
(the same optimum, one call's overhead instead of one per CAV), else one QP each.
The systems' free responses come from one pass over the cut chain.

A failed solve (any OSQP status but solved) falls back to the previous plan shifted by
the steps since it was made (while it lasts, N_P - 1 steps), else to a jerk-limited
move toward ``a = 0.5 (v_leader - v)``; each failed system counts in
``summary()['solver_failures']`` (a failed batched call counts all its systems). The
safety filter runs after this controller.

Timings (``stats()``): ``encode_ms``, ``assemble_ms`` (rebuilds included), ``solve_ms``
(OSQP's own, summed), ``total_ms`` (all of ``act``).
"""

from __future__ import annotations

import time
from typing import Any, ClassVar

import numpy as np

from koopsumo.control.adapkooppc.drivers import Drivers
from koopsumo.control.adapkooppc.encoding import encode_chain, planned_states
from koopsumo.control.adapkooppc.groups import (
    Group,
    System,
    empty_stats,
    load_group,
    make_group,
    safety_bounds,
)
from koopsumo.control.adapkooppc.reference import ReferenceSpeed
from koopsumo.control.adapkooppc.settings import (
    BUILTIN_MODELS,
    CONSTANT_SPEED,
    LINEAR_IDM,
    AdapKoopPCSettings,
    check_model,
    linear_idm_model,
    oracle_model,
    parse_params,
    resolve_model_path,
    speed_limits,
    type_idm,
)
from koopsumo.control.adapkooppc.solving import SolveMixin
from koopsumo.control.base import Observation
from koopsumo.control.envelope import StallMonitor, filter_params, predict_leader
from koopsumo.errors import ConfigError, DataError
from koopsumo.idm import IdmParams
from koopsumo.models.loader import load_model
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.systems import split_systems

__all__ = ["AdapKoopPC"]


class AdapKoopPC(SolveMixin):
    """Composition-adaptive Koopman MPC. ``AdapKoopPC(params, scenario, model=None)``;
    ``model`` (an object with A, B, C, P, dt, encode) overrides ``params.model``."""

    name = "adapkooppc"
    drives_cavs = True
    Settings: ClassVar[type[AdapKoopPCSettings]] = AdapKoopPCSettings

    def __init__(
        self, params: dict[str, Any] | AdapKoopPCSettings | None = None, scenario: Any = None, model: Any = None
    ) -> None:
        self.settings = self.cfg = c = parse_params(params)
        if model is None and c.model in BUILTIN_MODELS:
            model = linear_idm_model(scenario, react=c.model != CONSTANT_SPEED)
        if model is None:
            model = load_model(resolve_model_path(c.model, scenario), backend=c.encoder.backend)
        check_model(model)
        self.model = model
        self.A, self.B, self.C = (np.asarray(getattr(model, k), np.float64) for k in ("A", "B", "C"))
        self.P = int(model.P)
        self.dt = float(getattr(scenario, "dt", getattr(model, "dt", 0.12)))
        mdt = getattr(model, "dt", None)
        if mdt is not None and abs(float(mdt) - self.dt) > 1e-9:
            raise ConfigError(
                f"controller.params.model: {getattr(model, 'name', '?')} has dt {mdt} s but the "
                f"scenario runs dt {self.dt} s; allowed: a model trained at the scenario's dt"
            )
        self.N = c.horizon
        w, b = c.weights, c.bounds
        self.weights = MpcWeights(w.q_cav_v, w.q_hdv_dv, w.r_u, w.slack)
        a_max = 6.0 if b.a_max == "auto" else float(b.a_max)  # auto: per CAV at run time (_amax)
        self.bounds = MpcBounds(b.h_min, b.h_max, b.v_min, b.a_min, a_max, b.u_min, b.u_max)
        self.policy = c.envelope.spacing_policy(b.h_min, b.h_max)
        self._drivers = Drivers(type_idm(scenario), self.policy)
        self._b_safe, self._tau, self._margin = filter_params(scenario)
        self._ref = ReferenceSpeed(c.reference, self.dt, self.N, self._lines_of)
        self._vmax_type = speed_limits(b.v_max, scenario)
        self._vmax_of: dict[str, float] = {}  #: per vehicle of the systems: its speed bound [m/s]
        self._predictors: dict[tuple, tuple[CondensedPredictor, MpcProblem]] = {}
        self._chains: dict[tuple, CondensedPredictor] = {}
        self._key: tuple | None = None
        self._systems: list[System] = []
        self._groups: list[Group] = []
        self._chain: CondensedPredictor | None = None
        self._hdv_pos = np.zeros(0, dtype=int)  #: chain HDVs (encoding order)
        self._cav_pos = np.zeros(0, dtype=int)  #: chain CAVs
        self._leaders = np.zeros(0, dtype=int)  #: held leader of each system
        self._s_prev: np.ndarray | None = None  #: states of the last step (reencode_every > 1)
        self._last_free: np.ndarray | None = None  #: chain free response of the last step
        self._last_ids: list[str] = []
        self._vl_prev = np.zeros(0)
        self._plans: dict[str, tuple[np.ndarray, int]] = {}
        self._last: dict[str, Any] = empty_stats()
        self.stall = StallMonitor(self.dt, c.envelope.stall_s)
        self._counts = {
            "steps": 0,
            "solves": 0,
            "solver_failures": 0,
            "solver_failed_steps": 0,
            "slack_active_steps": 0,
            "fallback_shifted_plan": 0,
            "fallback_track": 0,
            "rebuilds": 0,
            "qp_setups": 0,
            "iterations_total": 0,
            "negative_commands_clipped": 0,
        }

    def set_hdv_blocks(self, A: np.ndarray, B: np.ndarray) -> None:
        """Adaptation hook: new HDV Koopman blocks A (d, d), B (d, 1) for the coming
        steps (C and the encoder stay); caches are dropped and rebuilt on next act."""
        A, B = np.asarray(A, np.float64), np.asarray(B, np.float64)
        if A.shape != self.A.shape or B.shape != self.B.shape or not (np.isfinite(A).all() and np.isfinite(B).all()):
            raise DataError(
                f"set_hdv_blocks: A {A.shape}, B {B.shape}; expected {self.A.shape}, {self.B.shape}, finite"
            )
        self.A, self.B = A, B
        self._predictors.clear()
        self._chains.clear()
        self._key = None

    def _blocks(self, hdv_ids: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """HDV Koopman blocks: the model's (one for every driver; set_hdv_blocks replaces them)."""
        return self.A, self.B

    def _driver(self, obs: Observation, i: int) -> IdmParams:
        """IDM of vehicle ``i`` as SUMO simulates it (``obs.idm``: the network's own vType),
        else its model class's from the scenario's ``vtypes`` (cached: :class:`Drivers`)."""
        return self._drivers.driver(obs, i)

    def _lines_of(self, p: IdmParams) -> np.ndarray:
        """(4,) spacing lines [lo0, loT, hi0, hiT] of a driver (cached)."""
        return self._drivers.lines(p)

    def _problem(
        self, kinds: tuple[str, ...], drivers: tuple[IdmParams, ...], hdv_ids: list[str]
    ) -> tuple[CondensedPredictor, MpcProblem]:
        key = (kinds, drivers if not self.policy.fixed else ())
        if key not in self._predictors:
            pred = CondensedPredictor(kinds, *self._blocks(hdv_ids), self.C, self.dt, self.N)
            idm = list(drivers)
            lines = None if self.policy.fixed else self.policy.lines(idm)
            self._predictors[key] = (pred, MpcProblem(pred, self.weights, self.bounds, lines))
        return self._predictors[key]

    def _rebuild(self, obs: Observation) -> None:
        """New composition: systems, predictors (cached per kinds), one QP setup each.

        The systems' free responses come from one chain predictor: the systems' members
        in order, cut (leader speed held) at each system's first vehicle, so one
        batched pass serves every system; each system's own predictor (cached per
        kinds) gives its Gamma and QP matrices.
        """
        self._counts["rebuilds"] += 1
        split = split_systems(obs.is_cav, self.cfg.systems.communication, self.cfg.systems.partition)
        systems: list[System] = []
        self._vmax_of = {}
        chain = np.concatenate([m for m, _ in split]) if split else np.zeros(0, dtype=int)
        starts = np.cumsum([0] + [len(m) for m, _ in split])[:-1]
        kinds = tuple("cav" if obs.is_cav[i] else "hdv" for i in chain)
        ny = 3 * len(chain)
        hdv_of = lambda ms: [obs.ids[i] for i in ms if not obs.is_cav[i]]  # noqa: E731
        n_cav = 0  # CAVs of the systems so far
        for (members, _), start in zip(split, starts, strict=False):
            _, prob = self._problem(
                kinds[start : start + len(members)], tuple(self._driver(obs, int(i)) for i in members), hdv_of(members)
            )
            vmax = np.array([self._vmax(obs, i) for i in members])
            self._vmax_of.update(zip([obs.ids[i] for i in members], vmax.tolist(), strict=True))
            local = (3 * start + np.arange(3 * len(members)))[None, :] + ny * np.arange(self.N)[:, None]
            amax = np.array([self._amax(obs, int(i)) for i in members])
            lo, hi = prob.state_bounds(vmax, amax)
            cav_here = members[obs.is_cav[members]]
            n_before = n_cav
            n_cav += len(cav_here)
            systems.append(
                System(
                    members=members,
                    cav_pos=cav_here,
                    cav_sel=np.arange(n_before, n_before + len(cav_here)),
                    rows=local.reshape(-1),
                    problem=prob,
                    lo=lo,
                    hi=hi,
                )
            )
        self._systems = systems
        batches = [systems] if (self.cfg.systems.batch and systems) else [[s] for s in systems]
        self._groups = [make_group(b, self.cfg.solver) for b in batches]
        self._counts["qp_setups"] += len(self._groups)
        self._chain = None
        if split:
            ckey = (kinds, tuple(starts.tolist()))
            if ckey not in self._chains:
                self._chains[ckey] = CondensedPredictor(
                    kinds, *self._blocks(hdv_of(chain)), self.C, self.dt, self.N, held=starts.tolist()
                )
            self._chain = self._chains[ckey]
        self._hdv_pos = chain[~obs.is_cav[chain]] if split else np.zeros(0, dtype=int)
        self._cav_pos = chain[obs.is_cav[chain]] if split else np.zeros(0, dtype=int)
        self._leaders = np.array([m[0] - 1 for m, _ in split], dtype=int)
        self._s_prev = None  # staggered re-encoding restarts from a full encoding

    def _vmax(self, obs: Observation, i: int) -> float:
        """Speed bound of vehicle ``i`` [m/s]: its type's; with ``bounds.v_max: auto`` also no
        more than the vehicle's own maxSpeed as SUMO simulates it (``obs.idm`` v0: on a
        network a truck type may be slower than the scenario's truck, and SUMO brakes a
        released vehicle above its maxSpeed at its emergency deceleration)."""
        v = self._vmax_type.get(obs.vtype[i], 150.0)
        if self.cfg.bounds.v_max == "auto" and i < len(obs.idm) and "v0" in obs.idm[i]:
            v = min(v, float(obs.idm[i]["v0"]))
        return v

    def _amax(self, obs: Observation, i: int) -> float:
        """Largest planned acceleration of vehicle ``i`` [m/s^2]: ``bounds.a_max``, or with
        ``auto`` its own vType's accel as SUMO simulates it (the IDM's a: the most its
        driver ever accelerates; under speed mode 0 SUMO would let a CAV exceed it)."""
        if self.cfg.bounds.a_max != "auto":
            return float(self.cfg.bounds.a_max)
        return float(self._driver(obs, i).a)

    # ---- protocol --------------------------------------------------------------------
    def reset(self, obs: Observation) -> None:
        H = obs.history.shape[1]
        if H < self.P:
            raise ConfigError(
                f"controller.params.model: needs P = {self.P} history steps, the session keeps "
                f"{H}; allowed: a model with P <= {H}"
            )
        win = max(self.N, self.cfg.reference.window)
        if obs.speed_history.shape[1] < win:
            raise ConfigError(
                f"controller.params.horizon/reference.window: {win} exceeds the speed history "
                f"({obs.speed_history.shape[1]} steps); allowed: <= {obs.speed_history.shape[1]}"
            )
        if self.cfg.model == LINEAR_IDM:  # the oracle: the drivers SUMO simulates
            self.model = oracle_model(obs, self.dt, self.model)
            self.set_hdv_blocks(np.asarray(self.model.A, float), np.asarray(self.model.B, float))
        self._key = None
        self._plans = {}
        self._ref.reset()
        self.stall.reset()
        self._counts.update({k: 0 for k in self._counts})

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        key = (tuple(obs.ids), obs.is_cav.tobytes())
        if key != self._key:
            self._rebuild(obs)
            self._key = key
        t1 = time.perf_counter()
        s_all = self._encode(obs)
        t2 = time.perf_counter()
        cav_drivers: list[IdmParams] | None = None
        if self._chain is not None:
            c = self._cav_pos
            cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
            free = self._chain.free_response(cav_x, s_all, obs.speed[self._leaders])
            env = self.cfg.envelope
            if env.leader == "decay":
                vl = predict_leader(obs.speed[self._leaders], obs.accel[self._leaders], self.N, self.dt, env.leader_tau)
                free = free + self._chain.leader_correction(vl - obs.speed[self._leaders][:, None])
            self._last_free, self._last_ids = free, obs.ids
            cav_drivers = [self._driver(obs, int(i)) for i in self._cav_pos]
            v_ref = self._ref(obs, self._cav_pos, cav_drivers, lambda k: self._driver(obs, k))
            filt = (self._b_safe, self._tau, self._margin)
            lo_of = safety_bounds(self._groups, obs, free, env, self.dt, filt) if env.safety_row else None
            v_path = self._ref.horizon(v_ref)
            for grp in self._groups:
                load_group(grp, free, v_path, self.cfg.solver.warm_start, lo_of)
        t3 = time.perf_counter()
        commands, st = self._solve_all(obs)
        self._count_step(obs, st, cav_drivers)
        st.update(
            {
                "encode_ms": (t2 - t1) * 1e3,
                "assemble_ms": ((t1 - t0) + (t3 - t2)) * 1e3,
                "total_ms": (time.perf_counter() - t0) * 1e3,
                "n_systems": len(self._systems),
            }
        )
        self._last = st
        return commands

    def _count_step(self, obs: Observation, st: dict[str, Any], cav_drivers: list[IdmParams] | None = None) -> None:
        self._counts["steps"] += 1
        self._counts["iterations_total"] += int(st["iterations"])
        self._counts["solver_failed_steps"] += int(bool(st["solver_failed"]))
        self._counts["slack_active_steps"] += int(bool(st["slack_active"]))
        c = self._cav_pos
        if len(c):
            if cav_drivers is None:
                cav_drivers = [self._driver(obs, int(i)) for i in c]
            h_stop = np.array([self._lines_of(p)[0] for p in cav_drivers])
            self.stall.update([obs.ids[i] for i in c], obs.speed[c], obs.speed[c - 1], obs.gap[c], h_stop)

    def _encode(self, obs: Observation) -> np.ndarray:
        """Koopman states (nh, d) of the chain's HDVs (:func:`encode_chain`)."""
        s, self._s_prev, self._vl_prev = encode_chain(
            self.model,
            obs,
            self._hdv_pos,
            self.A,
            self.B,
            self.P,
            self.cfg.encoder.reencode_every,
            self._counts["steps"],
            self._s_prev,
            self._vl_prev,
        )
        return s

    def predicted_states(self) -> dict[str, np.ndarray]:
        """Diagnostics, off the hot path: the last step's planned prediction per vehicle id,
        (N, 3) rows [h, v, a] (CAV) or [h, v, dv] (HDV) at t+1..t+N, for systems whose
        last solve succeeded."""
        return planned_states(self._systems, self._last_free, self._last_ids, self.N)

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = dict(self._counts)
        out.update(
            {
                "adapkooppc_model": str(getattr(self.model, "name", "?")),
                "adapkooppc_communication": self.cfg.systems.communication,
                "adapkooppc_partition": self.cfg.systems.partition,
                "adapkooppc_horizon": self.N,
                "adapkooppc_solver": self.cfg.solver.backend,
                "adapkooppc_preset": self.cfg.preset,
            }
        )
        out.update(self.stall.summary())
        return out
