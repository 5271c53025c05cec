"""The MPCs' operating envelope, shared by basic_mpc, lti_mpc, deep_lcc and adapkooppc.

* **Spacing bounds by speed** (:class:`SpacingPolicy`): per vehicle type, from the
  type's IDM standstill gap ``s0`` and time gap ``T``::

      h_lo(v) = max(floor, lo_s0 * s0) + lo_T * T * v      (soft, slack reported)
      h_hi(v) = hi_s0 * s0 + hi_T * T * v

  Defaults ``lo = 0.5``, ``hi = 4``, floor 2.5 m: for the paper's car 4.1 + 0.57 v
  (18.2 m at 25 m/s) to 32.6 + 4.5 v (146 m at 25 m/s), truck 4.8 + 0.86 v to
  38.6 + 6.9 v, so the band contains the IDM equilibrium gap at every speed below v0
  and is close to the paper's 20-150 m at its operating point. ``preset: paper`` uses
  the paper's fixed 20-150 m (Table 3) instead, as the paper-reproduction runs do.
* **A safety row consistent with the safety filter** (:func:`safe_gap`): the filter
  (docs/DESIGN.md; :mod:`koopsumo.control.safety`) lets a vehicle keep speed ``v`` only
  if ``h - margin >= tau v + (v^2 - v_l^2) / (2 b)``. The MPCs put this on each CAV's
  predicted gap, with ``v`` the speed the previous plan predicted at that step (the
  constraint stays linear in the decision), as a further lower bound on the gap row.
* **Leader prediction** (:func:`predict_leader`): constant acceleration decaying with
  time constant ``tau_a`` (``v_l(k) = v_l + a_l tau_a (1 - exp(-k dt / tau_a))``,
  never below 0), instead of the paper's constant speed.
* **Stalls** (:class:`StallMonitor`): a CAV stopped (v < 0.1 m/s) for more than
  ``stall_s`` = 3 s while its leader moves (v_l > 1 m/s) and its gap is more than 2 m
  above its standstill bound; counted once per episode and reported as ``stalls`` and
  ``stall_time_s`` in the controller summary (metrics.json). A stall is a failed run.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = [
    "SpacingPolicy",
    "StallMonitor",
    "braking_speed",
    "braking_speeds",
    "filter_params",
    "predict_leader",
    "safe_gap",
]


@dataclass(frozen=True)
class SpacingPolicy:
    """Gap bounds as lines in speed: ``h_lo = lo0 + loT v``, ``h_hi = hi0 + hiT v``."""

    preset: str = "speed"  #: "speed" or "paper"
    lo_s0: float = 0.5
    lo_T: float = 0.5
    hi_s0: float = 4.0
    hi_T: float = 4.0
    floor: float = 2.5
    h_min: float = 20.0  #: the paper's fixed bounds [m] (preset paper)
    h_max: float = 150.0

    @property
    def fixed(self) -> bool:
        """True for the paper's speed-independent bounds."""
        return self.preset == "paper"

    def lines(self, idm: Sequence[Any]) -> np.ndarray:
        """(n, 4) ``[lo0, loT, hi0, hiT]`` per vehicle from its type's IDM (attributes or
        mapping with s0, T) [m, s]."""
        out = np.empty((len(idm), 4))
        for i, p in enumerate(idm):
            s0, T = (float(p["s0"]), float(p["T"])) if isinstance(p, dict) else (float(p.s0), float(p.T))
            if self.fixed:
                out[i] = (self.h_min, 0.0, self.h_max, 0.0)
            else:
                out[i] = (
                    max(self.floor, self.lo_s0 * s0),
                    self.lo_T * T,
                    max(self.floor + 1.0, self.hi_s0 * s0),
                    self.hi_T * T,
                )
        return out

    def bounds_at(self, lines: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(h_lo, h_hi) at speeds v [m/s] for the vehicles of ``lines``."""
        v = np.maximum(np.asarray(v, float), 0.0)
        return lines[:, 0] + lines[:, 1] * v, lines[:, 2] + lines[:, 3] * v


def safe_gap(v: np.ndarray, v_leader: np.ndarray, b: float, tau: float, margin: float) -> np.ndarray:
    """Smallest gap [m] at which the safety filter lets a vehicle keep speed ``v`` behind
    a leader at ``v_leader`` [m/s]: ``margin + tau v + (v^2 - v_l^2) / (2 b)``."""
    v = np.maximum(np.asarray(v, float), 0.0)
    vl = np.maximum(np.asarray(v_leader, float), 0.0)
    gap: np.ndarray = margin + tau * v + (v * v - vl * vl) / (2.0 * b)
    return gap


def _braking_disc(gap: Any, v_leader: Any, b: Any, tau: Any, margin: Any) -> Any:
    """The discriminant of the braking law in v (floats or arrays alike): the one formula
    behind :func:`braking_speed` and :func:`braking_speeds`."""
    return b * b * tau * tau + v_leader * v_leader + 2.0 * b * (gap - margin)


def braking_speed(gap: float, v_leader: float, b: float, tau: float, margin: float) -> float:
    """The braking law, inverted: the highest speed ``v`` [m/s] with
    ``gap - margin >= tau v + (v^2 - v_l^2) / (2 b)`` (:func:`safe_gap` <= gap), i.e. from
    which braking at ``b`` [m/s^2] after a reaction time ``tau`` [s] down to the leader's
    speed keeps ``margin`` [m]; 0 when even standing still does not. Used by the safety
    filter (:mod:`koopsumo.control.safety`) and adapkooppc's closing cap."""
    disc = _braking_disc(gap, v_leader, b, tau, margin)
    return max(0.0, -b * tau + math.sqrt(disc)) if disc > 0 else 0.0


def braking_speeds(
    gap: np.ndarray, v_leader: np.ndarray, b: np.ndarray, tau: np.ndarray, margin: np.ndarray
) -> np.ndarray:
    """:func:`braking_speed` elementwise over float arrays (broadcast together), with the
    same arithmetic in the same order: equal to it value for value."""
    disc = _braking_disc(gap, v_leader, b, tau, margin)
    v = np.maximum(-b * tau + np.sqrt(np.abs(disc)), 0.0)  # |disc|: rows with disc <= 0 are 0 below
    out: np.ndarray = np.where(disc > 0, v, 0.0)
    return out


def predict_leader(v: np.ndarray, a: np.ndarray, steps: int, dt: float, tau_a: float) -> np.ndarray:
    """Leader speeds (len(v), steps) at t, t+dt, ... [m/s]: constant acceleration ``a``
    [m/s^2] decaying with time constant ``tau_a`` [s] (0: hold the speed), floored at 0."""
    v = np.asarray(v, float).reshape(-1, 1)
    a = np.asarray(a, float).reshape(-1, 1)
    if tau_a <= 0:
        return np.repeat(v, steps, axis=1)
    t = dt * np.arange(steps)[None, :]
    speeds: np.ndarray = np.maximum(v + a * tau_a * (1.0 - np.exp(-t / tau_a)), 0.0)
    return speeds


class StallMonitor:
    """Counts stalls: a controlled vehicle at v < ``v_stop`` for more than ``stall_s``
    seconds while its leader drives (v_l > ``v_move``) and the gap is above the
    vehicle's lower spacing bound at standstill plus 2 m (so a CAV queued behind a
    stopped or creeping leader is not a stall)."""

    def __init__(self, dt: float, stall_s: float = 3.0, v_stop: float = 0.1, v_move: float = 1.0) -> None:
        self.dt, self.stall_s, self.v_stop, self.v_move = dt, stall_s, v_stop, v_move
        self._t: dict[str, float] = {}
        self._counted: set[str] = set()
        self.stalls = 0
        self.stall_time = 0.0

    def reset(self) -> None:
        self._t.clear()
        self._counted.clear()
        self.stalls, self.stall_time = 0, 0.0

    def update(
        self, ids: Sequence[str], v: np.ndarray, v_leader: np.ndarray, gap: np.ndarray, h_stop: np.ndarray
    ) -> None:
        """One step for the controlled vehicles ``ids`` (arrays aligned with ids)."""
        for j, vid in enumerate(ids):
            stuck = (
                v[j] < self.v_stop and v_leader[j] > self.v_move and math.isfinite(gap[j]) and gap[j] > h_stop[j] + 2.0
            )
            if not stuck:
                self._t.pop(vid, None)
                self._counted.discard(vid)
                continue
            t = self._t.get(vid, 0.0) + self.dt
            self._t[vid] = t
            if t > self.stall_s:
                self.stall_time += self.dt
                if vid not in self._counted:
                    self._counted.add(vid)
                    self.stalls += 1

    def summary(self) -> dict[str, Any]:
        return {"stalls": int(self.stalls), "stall_time_s": round(float(self.stall_time), 3)}


def filter_params(scenario: Any) -> tuple[float, float, float]:
    """(b_safe, reaction, min_gap) of the scenario's safety filter (its defaults without
    a scenario), so the QP's safety row and the filter agree."""
    sf = getattr(scenario, "safety", None)
    if sf is None:
        return 4.0, 0.12, 2.0
    return float(sf.b_safe), float(sf.reaction), float(sf.min_gap)
