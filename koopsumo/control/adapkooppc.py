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
system per CAV (the CAV and the HDVs up to the next CAV), solved independently.
``communication: follower_only`` (paper 6.3.2): each CAV sees only the vehicle directly
behind it, so every CAV forms its own system with that follower (if it is an HDV); the
partition setting is then implied.

A failed solve (any OSQP status but solved) falls back to the previous plan shifted by
the steps since it was made (while it lasts, N_P - 1 steps), else to a jerk-limited
move toward ``a = 0.5 (v_leader - v)``; each failure counts in
``summary()['solver_failures']``. The safety filter runs after this controller.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.control.base import Observation, register
from koopsumo.control.qp import make_qp
from koopsumo.errors import ConfigError, DataError
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.kinematics import command_speed
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MODEL = "trained_models/adapkoopnet"

#: parameter -> (default, kind); kinds: "pos" > 0, "nonneg" >= 0, "real", "int", choices tuple
PARAMS: dict[str, tuple[Any, Any]] = {
    "model": (DEFAULT_MODEL, "path"),
    "horizon": (10, "int"),
    "q_cav_v": (10.0, "nonneg"),
    "q_hdv_dv": (20.0, "nonneg"),
    "r_u": (2.0, "pos"),
    "slack_weight": (1e4, "pos"),
    "h_min": (20.0, "real"),
    "h_max": (150.0, "real"),
    "v_min": (0.0, "real"),
    "v_max": ("auto", "auto_pos"),
    "a_min": (-6.0, "real"),
    "a_max": (6.0, "real"),
    "u_min": (-6.0, "real"),
    "u_max": (6.0, "real"),
    "communication": ("full", ("full", "follower_only")),
    "partition": ("none", ("none", "per_cav")),
    "solver": ("osqp", ("osqp", "daqp")),
    "eps_abs": (1e-4, "pos"),
    "eps_rel": (1e-4, "pos"),
    "max_iter": (4000, "int"),
    "slack_tol": (1e-2, "pos"),
}
#: gain of the tracking fallback [1/s]
FALLBACK_GAIN = 0.5


def parse_params(params: dict[str, Any]) -> dict[str, Any]:
    """Fill defaults and validate; ConfigError names key, value and what is allowed."""
    unknown = sorted(set(params) - set(PARAMS))
    if unknown:
        raise ConfigError(f"controller.params.{unknown[0]}: unknown key for adapkooppc; "
                          f"allowed: {', '.join(sorted(PARAMS))}")
    out: dict[str, Any] = {}
    for key, (default, kind) in PARAMS.items():
        val = params.get(key, default)
        where = f"controller.params.{key}: {val!r}"
        if isinstance(kind, tuple):
            if val not in kind:
                raise ConfigError(f"{where} is not allowed; allowed: {', '.join(kind)}")
        elif kind == "path":
            if not isinstance(val, str) or not val:
                raise ConfigError(f"{where} is not allowed; allowed: a path to a trained_models/<name> folder")
        elif kind == "int":
            if isinstance(val, bool) or not isinstance(val, int) or val < 1:
                raise ConfigError(f"{where} is not allowed; allowed: an integer >= 1")
        elif kind == "auto_pos" and val == "auto":
            pass
        else:
            if isinstance(val, bool) or not isinstance(val, (int, float)) or not np.isfinite(val):
                raise ConfigError(f"{where} is not allowed; allowed: a finite number")
            if kind in ("pos", "auto_pos") and val <= 0:
                raise ConfigError(f"{where} is not allowed; allowed: > 0" + (" or 'auto'" if kind == "auto_pos" else ""))
            if kind == "nonneg" and val < 0:
                raise ConfigError(f"{where} is not allowed; allowed: >= 0")
            val = float(val)
        out[key] = val
    for lo, hi in (("h_min", "h_max"), ("v_min", "v_max"), ("a_min", "a_max"), ("u_min", "u_max")):
        if out[hi] != "auto" and not out[lo] < out[hi]:
            raise ConfigError(f"controller.params.{lo}: {out[lo]} >= {hi} {out[hi]}; allowed: {lo} < {hi}")
    if not (out["a_min"] <= 0 <= out["a_max"] and out["u_min"] <= 0 <= out["u_max"]):
        raise ConfigError("controller.params.a_min/a_max/u_min/u_max: the range must contain 0; "
                          f"got a [{out['a_min']}, {out['a_max']}], u [{out['u_min']}, {out['u_max']}]")
    return out


def resolve_model_path(p: str, scenario: Any) -> Path:
    """The model folder: against the YAML's folder, then the working dir, then the repo."""
    cands = []
    if scenario is not None and hasattr(scenario, "resolve_path"):
        cands.append(Path(scenario.resolve_path(p)))
    cands += [Path(p).expanduser(), REPO_ROOT / p]
    for c in cands:
        if c.is_dir():
            return c
    raise ConfigError(f"controller.params.model: {p!r} not found (tried {', '.join(str(c) for c in dict.fromkeys(cands))}); "
                      "allowed: a trained_models/<name> folder holding card.json and model.safetensors")


def check_model(model: Any) -> None:
    """DataError unless ``model`` has A (d,d), B (d,1), C (3,d), P and encode."""
    for attr in ("A", "B", "C", "P", "encode"):
        if not hasattr(model, attr):
            raise DataError(f"model: lacks {attr!r}; a Koopman model needs A, B, C, P, dt and encode()")
    A, B, C = (np.asarray(getattr(model, k)) for k in ("A", "B", "C"))
    d = A.shape[0] if A.ndim == 2 else -1
    if A.shape != (d, d) or B.shape != (d, 1) or C.shape != (3, d):
        raise DataError(f"model {getattr(model, 'name', '?')}: A {A.shape}, B {B.shape}, C {C.shape}; "
                        "expected (d, d), (d, 1), (3, d)")
    if not all(np.all(np.isfinite(m)) for m in (A, B, C)):
        raise DataError(f"model {getattr(model, 'name', '?')}: A, B or C has non-finite entries")


@dataclass
class _System:
    """One controlled system of the current chain."""

    members: np.ndarray  #: positions in the observation, leader first
    leader: int  #: position of the vehicle ahead (speed held over the horizon)
    cav_pos: np.ndarray
    hdv_rows: np.ndarray  #: rows of this system's HDVs in the batched encoding
    cav_ids: list[str]
    problem: MpcProblem
    qp: Any
    prev_x: np.ndarray | None = None
    prev_y: np.ndarray | None = None
    age: int = 0  #: steps since prev_x was solved
    v_max: np.ndarray = field(default_factory=lambda: np.zeros(0))


@register("adapkooppc")
class AdapKoopPC:
    """Composition-adaptive Koopman MPC. ``AdapKoopPC(params, scenario, model=None)``;
    ``model`` (an object with A, B, C, P, dt, encode) overrides ``params.model``."""

    name = "adapkooppc"
    drives_cavs = True

    def __init__(self, params: dict[str, Any] | None, scenario: Any = None, model: Any = None) -> None:
        self.cfg = parse_params(dict(params or {}))
        if model is None:
            from koopsumo.models.export import load_model

            model = load_model(resolve_model_path(self.cfg["model"], scenario))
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
        self._predictors: dict[tuple[str, ...], tuple[CondensedPredictor, MpcProblem]] = {}
        self._key: tuple | None = None
        self._systems: list[_System] = []
        self._hdv_pos = np.zeros(0, dtype=int)
        self._plans: dict[str, tuple[np.ndarray, int]] = {}
        self._last: dict[str, Any] = self._empty_stats()
        self._counts = {"steps": 0, "solver_failures": 0, "solver_failed_steps": 0, "slack_active_steps": 0,
                        "fallback_shifted_plan": 0, "fallback_track": 0, "rebuilds": 0, "qp_setups": 0}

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

    def _split(self, obs: Observation) -> list[tuple[np.ndarray, int]]:
        """(member positions, leader position) per system, per the communication mode."""
        n = obs.n
        cavs = [int(i) for i in obs.cav_indices if i >= 1]
        if not cavs:
            return []
        if self.cfg["communication"] == "follower_only":
            out = []
            for c in cavs:
                mem = [c] + ([c + 1] if c + 1 <= n and not obs.is_cav[c + 1] else [])
                out.append((np.array(mem), c - 1))
            return out
        if self.cfg["partition"] == "per_cav":
            ends = cavs[1:] + [n + 1]
            return [(np.arange(c, e), c - 1) for c, e in zip(cavs, ends)]
        return [(np.arange(cavs[0], n + 1), cavs[0] - 1)]

    def _problem(self, kinds: tuple[str, ...]) -> tuple[CondensedPredictor, MpcProblem]:
        if kinds not in self._predictors:
            pred = CondensedPredictor(kinds, self.A, self.B, self.C, self.dt, self.N)
            self._predictors[kinds] = (pred, MpcProblem(pred, self.weights, self.bounds))
        return self._predictors[kinds]

    def _rebuild(self, obs: Observation) -> None:
        """New composition: systems, predictors (cached per kinds), one QP setup each."""
        self._counts["rebuilds"] += 1
        systems, hdv_pos = [], []
        for members, leader in self._split(obs):
            kinds = tuple("cav" if obs.is_cav[i] else "hdv" for i in members)
            pred, prob = self._problem(kinds)
            hdv = members[~obs.is_cav[members]]
            rows = np.arange(len(hdv_pos), len(hdv_pos) + len(hdv))
            hdv_pos.extend(hdv.tolist())
            qp = make_qp(self.cfg["solver"], **self._solver_settings())
            qp.setup(prob.P, np.zeros(prob.nx), prob.A, np.full(prob.m, -np.inf), np.full(prob.m, np.inf))
            self._counts["qp_setups"] += 1
            cav_pos = members[obs.is_cav[members]]
            vmax = np.array([self._vmax_type.get(obs.vtype[i], 150.0) for i in members])
            sysm = _System(members=members, leader=int(leader), cav_pos=cav_pos, hdv_rows=rows,
                           cav_ids=[obs.ids[i] for i in cav_pos], problem=prob, qp=qp, v_max=vmax)
            systems.append(sysm)
        self._systems = systems
        self._hdv_pos = np.array(hdv_pos, dtype=int)

    def _solver_settings(self) -> dict[str, Any]:
        if self.cfg["solver"] != "osqp":
            return {}
        return {"eps_abs": self.cfg["eps_abs"], "eps_rel": self.cfg["eps_rel"], "max_iter": self.cfg["max_iter"]}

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

    def act(self, obs: Observation) -> dict[str, float]:
        t0 = time.perf_counter()
        key = (tuple(obs.ids), obs.is_cav.tobytes())
        if key != self._key:
            self._rebuild(obs)
            self._key = key
        t1 = time.perf_counter()
        s_all = self._encode(obs)
        t2 = time.perf_counter()
        for sysm in self._systems:
            self._load_step(sysm, obs, s_all)
        t3 = time.perf_counter()
        commands, st = self._solve_all(obs)
        self._counts["steps"] += 1
        if st["solver_failed"]:
            self._counts["solver_failed_steps"] += 1
        if st["slack_active"]:
            self._counts["slack_active_steps"] += 1
        st.update({"encode_ms": (t2 - t1) * 1e3, "assemble_ms": ((t1 - t0) + (t3 - t2)) * 1e3,
                   "total_ms": (time.perf_counter() - t0) * 1e3, "n_systems": len(self._systems)})
        self._last = st
        return commands

    def _encode(self, obs: Observation) -> np.ndarray:
        if len(self._hdv_pos) == 0:
            return np.zeros((0, self.A.shape[0]))
        x = obs.history[self._hdv_pos, -self.P:, :]
        s = np.asarray(self.model.encode(x), np.float64)
        if s.shape != (len(self._hdv_pos), self.A.shape[0]):
            raise DataError(f"model encode: returned shape {s.shape}; expected ({len(self._hdv_pos)}, {self.A.shape[0]})")
        return s

    def _load_step(self, sysm: _System, obs: Observation, s_all: np.ndarray) -> None:
        prob = sysm.problem
        c = sysm.cav_pos
        cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
        free = prob.pred.free_response(cav_x, s_all[sysm.hdv_rows], float(obs.speed[sysm.leader]))
        v_ref = obs.speed_history[c - 1, -self.N:].mean(axis=1)
        q, l, u = prob.vectors(free, v_ref, sysm.v_max)
        sysm.qp.update(q=q, l=l, u=u)
        if sysm.prev_x is not None:
            x, y = self._shifted(sysm)
            sysm.qp.warm_start(x=x, y=y)

    def _shifted(self, sysm: _System) -> tuple[np.ndarray, np.ndarray | None]:
        """Previous (x, y) moved ``age`` steps ahead in time, the last step repeated."""
        prob, k = sysm.problem, min(sysm.age, self.N)
        N = self.N

        def shift(v: np.ndarray, width: int) -> np.ndarray:
            blk = v.reshape(N, width)
            return np.concatenate([blk[k:], np.repeat(blk[-1:], k, axis=0)]).reshape(-1)

        x = np.concatenate([shift(sysm.prev_x[: prob.nu], prob.pred.G),
                            shift(sysm.prev_x[prob.nu:], prob.n_groups)])
        y = None
        if sysm.prev_y is not None:
            nc = len(prob.con_rows)
            y = np.concatenate([shift(sysm.prev_y[:nc], prob.n_groups), shift(sysm.prev_y[nc:], prob.pred.G)])
        return x, y

    def _solve_all(self, obs: Observation) -> tuple[dict[str, float], dict[str, Any]]:
        commands: dict[str, float] = {}
        st = self._empty_stats()
        status, solve_ms, iters, failed, slack_n, slack_max = "solved", 0.0, 0, 0, 0, 0.0
        for sysm in self._systems:
            res = sysm.qp.solve()
            solve_ms += res.solve_ms
            iters += res.iterations
            U = None
            if res.ok and res.x is not None:
                sysm.prev_x, sysm.age = res.x, 1
                sysm.prev_y = getattr(sysm.qp, "last_y", None)
                U = sysm.problem.jerks(res.x)
                s = np.abs(sysm.problem.slacks(res.x))
                smax = float(s.max()) if s.size else 0.0
                slack_max = max(slack_max, smax)
                slack_n += int(smax > self.cfg["slack_tol"])
            else:
                failed = 1
                status = res.status if status == "solved" else status
                self._counts["solver_failures"] += 1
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

    def stats(self) -> dict[str, Any]:
        return dict(self._last)

    def summary(self) -> dict[str, Any]:
        out: dict[str, Any] = dict(self._counts)
        out.update({"adapkooppc_model": str(getattr(self.model, "name", "?")),
                    "adapkooppc_communication": self.cfg["communication"],
                    "adapkooppc_partition": self.cfg["partition"], "adapkooppc_horizon": self.N,
                    "adapkooppc_solver": self.cfg["solver"]})
        return out
