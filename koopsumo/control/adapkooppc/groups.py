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
import scipy.sparse as sp

from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation
from koopsumo.predictor.mpc_problem import MpcProblem
from koopsumo.predictor.qp import make_qp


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


def solver_settings(cfg: dict[str, Any]) -> dict[str, Any]:
    """Backend settings from the controller's settings (OSQP names)."""
    if cfg["solver"] != "osqp":
        return {}
    out = {
        "eps_abs": cfg["eps_abs"],
        "eps_rel": cfg["eps_rel"],
        "max_iter": cfg["max_iter"],
        "warm_starting": cfg["warm_start"],
        "check_termination": cfg["check_termination"],
    }
    if cfg["time_limit"] > 0:
        out["time_limit"] = cfg["time_limit"]
    return out


def make_group(systems: list[System], cfg: dict[str, Any]) -> Group:
    """One QP (set up once per composition) over ``systems``."""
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
    qp = make_qp(cfg["solver"], **solver_settings(cfg))
    qp.setup(P, np.zeros(x0), A, np.full(y0, -np.inf), np.full(y0, np.inf))
    return Group(systems=systems, qp=qp, q=np.zeros(x0), l=np.zeros(y0), u=np.zeros(y0))


def load_group(
    grp: Group,
    free: np.ndarray,
    v_ref_all: np.ndarray,
    warm_start: bool,
    lo_of: dict[int, np.ndarray] | None = None,
    gap_all: np.ndarray | None = None,
) -> None:
    """q, l, u of a group's systems from the chain's free response; warm start.

    Args:
        free: the chain's free response. v_ref_all: (G_chain,) or (N, G_chain) CAV
            references [m/s]. lo_of: per system (id) a tightened lower bound vector.
            gap_all: (G_chain,) desired CAV gaps [m] (the gap term), or None.
    """
    warm = warm_start and all(s.prev_x is not None for s in grp.systems)
    x_ws = np.empty(len(grp.q)) if warm else None
    y_ws = np.empty(len(grp.l)) if warm else None
    for sysm in grp.systems:
        ref = v_ref_all[..., sysm.cav_sel]
        lo = sysm.lo if lo_of is None else lo_of.get(id(sysm), sysm.lo)
        gap = None if gap_all is None else gap_all[sysm.cav_sel]
        q, l, u = sysm.problem.vectors(free[sysm.rows], ref, lo, sysm.hi, gap)
        grp.q[sysm.xs], grp.l[sysm.ys], grp.u[sysm.ys] = q, l, u
        if x_ws is not None and y_ws is not None and sysm.prev_x is not None:  # warm: every system has a plan
            ix, iy = sysm.problem.shift_index(sysm.age)
            x_ws[sysm.xs] = sysm.prev_x[ix]
            y_ws[sysm.ys] = 0.0 if sysm.prev_y is None else sysm.prev_y[iy]
    grp.qp.update(q=grp.q, l=grp.l, u=grp.u)
    if warm:
        grp.qp.warm_start(x=x_ws, y=y_ws if getattr(grp.qp, "last_y", None) is not None else None)


def gap_targets(obs: Observation, cav_pos: np.ndarray, v_ref: np.ndarray, type_idm: dict[str, Any]) -> np.ndarray:
    """Desired gap of each chain CAV [m]: its type's IDM equilibrium gap at its
    reference speed (what lti_mpc and deep_lcc steer the spacing error to)."""
    out = np.empty(len(cav_pos))
    for j, i in enumerate(cav_pos):
        p = type_idm.get(obs.vtype[i], type_idm["car"])
        out[j] = equilibrium_gap(p, min(float(v_ref[j]), 0.999 * float(p.v0)))
    return out
