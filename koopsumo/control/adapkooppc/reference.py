"""Reference speed of each adapkooppc CAV (its cost tracks it over the horizon).

With ``reference.tau: 0`` (the paper, ``preset: paper``) the reference is the mean speed of
the CAV's own leader over the last ``reference.window`` steps (N_P when 0).

With ``reference.tau > 0`` (the default) the CAV aims at the traffic's own equilibrium
rather than at its leader's last seconds, and its gap is the buffer that absorbs the
difference. Three terms, each argued from the dynamics::

    v_eq  = EMA over reference.tau of the mean speed of the vehicles ahead   (equilibrium)
    h_eq  = EMA over reference.tau of the mean gap of the others it observes   (traffic's gap)
    v_ref = v_eq + clip(gap_gain (h - h_eq), +- gap_clip)    (anchor)
    v_ref = min over the vehicles j ahead of braking_speed(F_j, v_j; b_cap, floor line)

- **Equilibrium estimate** ``v_eq``: a wave passes every vehicle; its mean over a time
  longer than a wave period (``reference.tau`` 30 s; a ring's wave comes round every 20-40 s)
  is the speed the traffic would have without it. The vehicles ahead that the CAV
  observes (V2V, within ``reference.ahead`` m of its front bumper; at least its leader) are
  averaged in space first, which removes part of the wave before the time average.
  A CAV that drives ``v_eq`` passes none of the wave on: the followers see a steady
  leader (the wave-absorbing strategy of Stern et al. 2018 and of FollowerStopper).
- **Gap anchor**: the CAV's gap drifts with any error of ``v_eq``; a weak pull
  (``reference.gap_gain`` 0.02 1/s, a 50 s time constant, slower than a wave) towards the
  traffic's own gap ``h_eq``: the same time average over ``reference.tau`` of the mean gap
  of the other vehicles the CAV observes (its system's members and, by V2V, the vehicles
  within ``reference.ahead`` ahead; :func:`traffic_gap`), or, where it sees no other gap, the
  IDM equilibrium gap of its own driver type at ``v_eq``. On a ring the two agree (the
  space the CAV hoards is taken from the others: no anchor, and the wave goes but the
  mean speed is 12 % lower, docs/RESULTS.md "Ring road"); on an open road the drivers
  keep more than their IDM equilibrium gap, and a CAV anchored to that would close up
  tighter than the traffic around it (the bottleneck: throughput +14 % with it, +32 %
  with the traffic's gap, seed 1).
- **Closing cap** (the one braking law, :func:`koopsumo.control.envelope.braking_speed`):
  the reference never exceeds the speed from which braking at ``reference.brake_share`` of
  the CAV's driver's comfortable deceleration ``b`` (0.5: the CAV plans with half of what
  its drivers find comfortable, so its followers never need more) keeps the gap above a
  floor line ``reference.cap_frac`` of the way from the lower spacing bound (0) to the
  drivers' desired gap ``s0 + T v`` (1); default 0.5. It holds against every vehicle the
  CAV observes within ``reference.ahead`` (the chain ahead of it and, by V2V, beyond the
  head), as if the vehicles between closed up to their floors (:meth:`ReferenceSpeed.cap_ahead`):
  a queue ahead lowers the reference before the leader brakes. The buffer is the room
  between that floor and the upper spacing bound.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from koopsumo.control.adapkooppc.settings import ReferenceSettings
from koopsumo.control.envelope import braking_speed
from koopsumo.idm import equilibrium_gap, equilibrium_speed_cap
from koopsumo.observation import Observation

__all__ = ["ReferenceSpeed", "ahead_mean_speed", "traffic_gap"]


def ahead_mean_speed(obs: Observation, i: int, reach: float) -> float:
    """Mean speed [m/s] of the vehicles ahead of chain position ``i`` whose front bumper
    is at most ``reach`` [m] ahead of its own; at least its leader (``i - 1``); beyond the
    chain's head, the vehicles its CAVs observe by V2V (``obs.ahead_speed``)."""
    lo = i - 1
    while lo > 0 and obs.pos[lo - 1] - obs.pos[i] <= reach:
        lo -= 1
    speeds = obs.speed[lo:i]
    if lo == 0 and len(obs.ahead_speed):
        far = obs.ahead_speed[obs.pos[0] + obs.ahead_dist - obs.pos[i] <= reach]
        speeds = np.concatenate([far, speeds])
    return float(np.mean(speeds))


def traffic_gap(obs: Observation, i: int, reach: float) -> float:
    """Mean gap [m] of the vehicles that chain position ``i`` observes, itself excepted:
    the chain's members (behind it: within communication range, by construction; ahead:
    front bumper at most ``reach`` [m] ahead of its own) and, beyond the head, the
    vehicles seen by V2V within ``reach``; nan when none has a gap."""
    x_i = float(obs.pos[i])
    k = np.arange(1, len(obs.ids))
    keep = (k != i) & (obs.pos[k] - x_i <= reach) & np.isfinite(obs.gap[k])
    gaps = obs.gap[k[keep]]
    if len(obs.ahead_speed):
        d = np.asarray(obs.ahead_dist, float)
        far = d - np.asarray(obs.ahead_length, float) - np.concatenate([[0.0], d[:-1]])
        gaps = np.concatenate([gaps, far[float(obs.pos[0]) + d - x_i <= reach]])
    return float(np.mean(gaps)) if len(gaps) else math.nan


class ReferenceSpeed:
    """Per-CAV reference speeds [m/s]; keeps each CAV's equilibrium estimate between steps."""

    def __init__(self, cfg: ReferenceSettings, dt: float, horizon: int, lines_of: Callable[[Any], np.ndarray]) -> None:
        self.cfg, self.dt, self.N = cfg, dt, horizon
        self.lines_of = lines_of  #: driver -> (4,) spacing lines [lo0, loT, hi0, hiT]
        self._ema: dict[str, float] = {}  #: per CAV: its equilibrium estimate v_eq
        self._gap_ema: dict[str, float] = {}  #: per CAV: the traffic's own gap h_eq

    def reset(self) -> None:
        self._ema.clear()
        self._gap_ema.clear()

    def __call__(
        self,
        obs: Observation,
        cav_pos: np.ndarray,
        drivers: list[Any],
        driver_of: Callable[[int], Any] | None = None,
    ) -> np.ndarray:
        """The reference (G,) of the CAVs at ``cav_pos`` (positions in ``obs``), each CAV's
        driver parameters (IDM, the vType SUMO simulates) in ``drivers``; ``driver_of(k)``:
        those of chain vehicle ``k`` (the CAV's own where not given)."""
        c = cav_pos
        tau = self.cfg.tau
        if tau <= 0:
            win = self.cfg.window or self.N
            v_win: np.ndarray = obs.speed_history[c - 1, -win:].mean(axis=1)
            return v_win
        g = min(1.0, self.dt / tau)
        k, clip, reach = self.cfg.gap_gain, self.cfg.gap_clip, self.cfg.ahead
        share, kappa = self.cfg.brake_share, self.cfg.cap_frac
        out = np.empty(len(c))
        for j, i in enumerate(c):
            vid, gap, p = obs.ids[i], float(obs.gap[i]), drivers[j]
            v_ahead = ahead_mean_speed(obs, int(i), reach)
            prev = self._ema.get(vid, v_ahead)
            ref = self._ema[vid] = prev + g * (v_ahead - prev)
            if k > 0 and math.isfinite(gap):
                h_seen = traffic_gap(obs, int(i), reach)
                if math.isfinite(h_seen):
                    h_prev = self._gap_ema.get(vid, h_seen)
                    h_eq = self._gap_ema[vid] = h_prev + g * (h_seen - h_prev)
                else:
                    h_eq = equilibrium_gap(p, equilibrium_speed_cap(ref, p.v0))
                ref += float(np.clip(k * (gap - h_eq), -clip, clip))
            if share > 0 and math.isfinite(gap):
                ref = min(ref, self.cap_ahead(obs, int(i), share * float(p.b), p, kappa, reach, driver_of))
            out[j] = max(ref, 0.0)
        return out

    def horizon(self, v_ref: np.ndarray) -> np.ndarray:
        """The reference over the horizon (N, G): held."""
        return np.broadcast_to(np.asarray(v_ref, float), (self.N, len(v_ref))).copy()

    def floor(self, p: Any, kappa: float) -> tuple[float, float]:
        """The floor line ``(f0, fT)`` of a driver: a share ``kappa`` of the way from its
        lower spacing bound ``lo0 + loT v`` (0) to its IDM desired gap ``s0 + T v`` (1)."""
        lo0, lo_t = (float(x) for x in self.lines_of(p)[:2])
        return lo0 + kappa * (float(p.s0) - lo0), lo_t + kappa * (float(p.T) - lo_t)

    def closing_cap(self, gap: float, v_leader: float, b: float, p: Any, kappa: float) -> float:
        """Highest v with ``gap - f0 >= fT v + (v^2 - v_l^2) / (2 b)`` [m/s] (the floor line
        ``f0 + fT v`` of :meth:`floor`)."""
        f0, f_t = self.floor(p, kappa)
        return braking_speed(gap, max(v_leader, 0.0), b, f_t, f0)

    def cap_ahead(
        self,
        obs: Observation,
        i: int,
        b: float,
        p: Any,
        kappa: float,
        reach: float,
        driver_of: Callable[[int], Any] | None = None,
    ) -> float:
        """The closing cap of chain position ``i`` against every vehicle ahead whose front
        bumper is within ``reach`` [m] (at least its leader; beyond the head, V2V), as if the
        vehicles between closed up to their floors at standstill: vehicle ``j`` at free
        space ``F_j`` = the gaps from ``j`` back to the CAV less those floors ``f0_k``
        (the CAV's own for V2V vehicles, whose drivers it does not know) gives
        :meth:`closing_cap` ``(F_j, v_j)``; the lowest of them [m/s]. With the leader alone
        this is :meth:`closing_cap` of the CAV's gap."""
        f0_own = self.floor(p, kappa)[0]
        free, cap, x_i = float(obs.gap[i]), math.inf, float(obs.pos[i])
        j = i - 1
        while True:
            cap = min(cap, self.closing_cap(free, float(obs.speed[j]), b, p, kappa))
            if j == 0 or obs.pos[j - 1] - x_i > reach or not math.isfinite(float(obs.gap[j])):
                break
            f0_j = self.floor(driver_of(j), kappa)[0] if driver_of is not None else f0_own
            free += float(obs.gap[j]) - f0_j
            j -= 1
        if j > 0 or not len(obs.ahead_speed):
            return cap
        prev_d, prev_f0 = 0.0, self.floor(driver_of(0), kappa)[0] if driver_of is not None else f0_own
        for v_m, d_m, len_m in zip(obs.ahead_speed, obs.ahead_dist, obs.ahead_length, strict=True):
            if float(obs.pos[0]) + float(d_m) - x_i > reach:
                break
            free += float(d_m) - float(len_m) - prev_d - prev_f0
            cap = min(cap, self.closing_cap(free, float(v_m), b, p, kappa))
            prev_d, prev_f0 = float(d_m), f0_own
        return cap
