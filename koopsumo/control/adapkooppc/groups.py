"""adapkooppc's controlled systems and the QP calls that solve them.

A *system* is one part of the chain with its own predictor and QP rows; a *group* is
the set of systems solved in one QP call: one system, or (``batch_systems``) all of
them as one block-diagonal QP. The systems share no variable and no constraint, so
the optimum is each system's own; one call saves the per-call overhead.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.control.envelope import predict_leader, safe_gap
from koopsumo.control.setting_groups import EnvelopeSettings, SolverSettings
from koopsumo.observation import Observation
from koopsumo.predictor.mpc_batch import MpcBatch
from koopsumo.predictor.mpc_problem import MpcProblem
from koopsumo.predictor.qp import make_qp
from koopsumo.predictor.qp.blocks import BlockQP


@dataclass
class System:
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

    def planned_jerks(self) -> np.ndarray:
        """The previous plan shifted to now (N G,) [m/s^3]; zeros without a plan."""
        if self.prev_x is None:
            return np.zeros(self.problem.nu)
        ix, _ = self.problem.shift_index(self.age)
        jerks: np.ndarray = self.prev_x[ix[: self.problem.nu]]
        return jerks


@dataclass
class Group:
    """Systems solved in one QP call."""

    systems: list[System]
    qp: Any
    q: np.ndarray
    l: np.ndarray
    u: np.ndarray
    batch: MpcBatch  #: the systems' QPs in one block-diagonal layout (vectors without a loop)
    lo: np.ndarray  #: the systems' soft state bounds, concatenated
    hi: np.ndarray
    plan_idx: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), int))  #: (CAVs, N): x of each CAV's jerks
    slack_idx: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  #: x of the slacks, systems in order
    slack_starts: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  #: each system's first in slack_idx
    cav_pos: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  #: the systems' CAVs (observation)


def empty_stats() -> dict[str, Any]:
    """Per-step stats before anything was solved (the Controller protocol's keys)."""
    return {
        "encode_ms": 0.0,
        "assemble_ms": 0.0,
        "solve_ms": 0.0,
        "total_ms": 0.0,
        "solver_status": "none",
        "iterations": 0,
        "slack_active": 0,
        "slack_max": 0.0,
        "solver_failed": 0,
        "n_systems": 0,
    }


def make_group(systems: list[System], solver: SolverSettings) -> Group:
    """One QP (set up once per composition) over ``systems``."""
    batch = MpcBatch([s.problem for s in systems], [s.rows for s in systems], [s.cav_sel for s in systems])
    for sysm, xs, ys in zip(systems, batch.xs, batch.ys, strict=True):
        sysm.xs, sysm.ys = xs, ys
    x0, y0 = batch.nx, batch.m
    if len(systems) == 1:
        P, A = systems[0].problem.P, systems[0].problem.A
    else:
        P, A = batch.P, batch.A
    qp = _make_qp(systems, batch, solver)
    qp.setup(P, np.zeros(x0), A, np.full(y0, -np.inf), np.full(y0, np.inf))
    lo, hi = batch.concat([s.lo for s in systems]), batch.concat([s.hi for s in systems])
    plans, slacks = [], []
    for sysm, xs in zip(systems, batch.xs, strict=True):
        G, nu = sysm.problem.pred.G, sysm.problem.nu
        plans.append(xs.start + np.arange(nu).reshape(-1, G).T if G else np.zeros((0, batch.N), int))
        slacks.append(np.arange(xs.start + nu, xs.stop))
    return Group(
        systems=systems,
        qp=qp,
        q=np.zeros(x0),
        l=np.zeros(y0),
        u=np.zeros(y0),
        batch=batch,
        lo=lo,
        hi=hi,
        plan_idx=np.concatenate(plans).astype(int) if plans else np.zeros((0, batch.N), int),
        slack_idx=np.concatenate(slacks).astype(int) if slacks else np.zeros(0, int),
        slack_starts=np.cumsum([0] + [len(v) for v in slacks[:-1]]).astype(int),
        cav_pos=np.concatenate([s.cav_pos for s in systems]).astype(int) if systems else np.zeros(0, int),
    )


def _make_qp(systems: list[System], batch: MpcBatch, solver: SolverSettings) -> Any:
    """The group's QP backend: ``blocks`` (:class:`~koopsumo.predictor.qp.blocks.BlockQP`)
    where asked for, or with ``auto`` for a group of several systems; else the named one."""
    name = solver.backend
    blocks = [
        (s.problem.nu, xs, ys, s.problem.P, s.problem.A) for s, xs, ys in zip(systems, batch.xs, batch.ys, strict=True)
    ]
    if name == "blocks" or (name == "auto" and len(systems) > 1):
        if BlockQP.supports(blocks):
            return BlockQP(blocks, fallback=solver.model_copy(update={"backend": "osqp"}).osqp_options())
    if name in ("auto", "blocks"):
        name = "osqp"
    return make_qp(name, **solver.model_copy(update={"backend": name}).osqp_options())


def shifted_plan(grp: Group) -> tuple[np.ndarray, np.ndarray] | None:
    """The group's previous solution (x, y) shifted to now, or None unless every system
    has one (one gather when all share an age and a dual, as systems solved together do)."""
    systems = grp.systems
    if not systems or any(s.prev_x is None for s in systems):
        return None
    ages = {s.age for s in systems}
    if len(ages) == 1 and all(s.prev_y is not None for s in systems):
        ix, iy = grp.batch.shift_index(ages.pop())
        x = np.concatenate([s.prev_x for s in systems])[ix]
        return x, np.concatenate([s.prev_y for s in systems])[iy]
    x, y = np.empty(grp.batch.nx), np.zeros(grp.batch.m)
    for sysm in systems:
        jx, jy = sysm.problem.shift_index(sysm.age)
        x[sysm.xs] = sysm.prev_x[jx]  # type: ignore[index]
        if sysm.prev_y is not None:
            y[sysm.ys] = sysm.prev_y[jy]
    return x, y


def planned_jerks(grp: Group) -> np.ndarray:
    """The group's previous plans shifted to now (nu,) [m/s^3]; zeros for a system without one."""
    plan = shifted_plan(grp)
    if plan is not None:
        jerks: np.ndarray = plan[0][grp.batch.jerk_index()]
        return jerks
    return np.concatenate([s.planned_jerks() for s in grp.systems]) if grp.systems else np.zeros(0)


def safety_bounds(
    groups: list[Group],
    obs: Observation,
    free: np.ndarray,
    env: EnvelopeSettings,
    dt: float,
    filt: tuple[float, float, float],
) -> dict[int, np.ndarray]:
    """Per group (id), its lower bounds with each CAV's gap row raised to the safety
    filter's condition (``filt`` = braking bound, reaction time, margin) at the speeds
    the shifted previous plan predicts; each system's leader predicted over N+1 steps."""
    out: dict[int, np.ndarray] = {}
    for grp in groups:
        lead = np.array([s.members[0] - 1 for s in grp.systems], dtype=int)
        a0 = obs.accel[lead] if env.leader == "decay" else np.zeros(len(lead))
        v_held = predict_leader(obs.speed[lead], a0, grp.batch.N + 1, dt, env.leader_tau)[:, 1:]
        v_cav, v_lead = grp.batch.planned_speeds(free, planned_jerks(grp), v_held)
        need = safe_gap(v_cav, v_lead, *filt)
        out[id(grp)] = grp.batch.raise_gap_rows(grp.lo, need, v_cav)
    return out


def load_group(
    grp: Group,
    free: np.ndarray,
    v_ref_all: np.ndarray,
    warm_start: bool,
    lo_of: dict[int, np.ndarray] | None = None,
) -> None:
    """q, l, u of a group's systems from the chain's free response; warm start.

    Args:
        free: the chain's free response. v_ref_all: (G_chain,) or (N, G_chain) CAV
            references [m/s]. lo_of: per group (id) a tightened lower bound vector of
            the group's state rows.
    """
    lo = grp.lo if lo_of is None else lo_of.get(id(grp), grp.lo)
    grp.q, grp.l, grp.u = grp.batch.vectors(free, v_ref_all, lo, grp.hi)
    grp.qp.update(q=grp.q, l=grp.l, u=grp.u)
    plan = shifted_plan(grp) if warm_start else None
    if plan is not None:
        x_ws, y_ws = plan
        grp.qp.warm_start(x=x_ws, y=y_ws if getattr(grp.qp, "last_y", None) is not None else None)
