"""Reference speed of each adapkooppc CAV (its cost tracks it over the horizon).

With ``v_ref_tau: 0`` (the paper, ``preset: paper``) the reference is the mean speed of
the CAV's own leader over the last ``v_ref_window`` steps (N_P when 0).

With ``v_ref_tau > 0`` (the default) the CAV aims at the traffic's own equilibrium
rather than at its leader's last seconds, and its gap is the buffer that absorbs the
difference. Three terms, each argued from the dynamics::

    v_eq  = EMA over v_ref_tau of the mean speed of the vehicles ahead   (equilibrium)
    v_ref = v_eq + clip(v_ref_gap_gain (h - h_eq(v_eq)), +- v_ref_gap_clip)  (anchor)
    v_ref = min(v_ref, braking_speed(h, v_l; b_cap, floor line))          (closing cap)

- **Equilibrium estimate** ``v_eq``: a wave passes every vehicle; its mean over a time
  longer than a wave period (``v_ref_tau`` 30 s; a ring's wave comes round every 20-40 s)
  is the speed the traffic would have without it. The vehicles ahead that the CAV
  observes (V2V, within ``v_ref_ahead`` m of its front bumper; at least its leader) are
  averaged in space first, which removes part of the wave before the time average.
  A CAV that drives ``v_eq`` passes none of the wave on: the followers see a steady
  leader (the wave-absorbing strategy of Stern et al. 2018 and of FollowerStopper).
- **Gap anchor**: the CAV's gap drifts with any error of ``v_eq``; a weak pull
  (``v_ref_gap_gain`` 0.02 1/s, a 50 s time constant, slower than a wave) towards the
  gap its own driver type keeps at ``v_eq`` (the IDM equilibrium gap ``h_eq``, from the
  vType SUMO simulates) keeps its mean gap at the drivers': on a ring the space the CAV
  hoards is taken from the others (no anchor: the wave goes but the mean speed is 12 %
  lower, docs/RESULTS.md "Ring road").
- **Closing cap** (the one braking law, :func:`koopsumo.control.envelope.braking_speed`):
  the reference never exceeds the speed from which braking at ``v_ref_brake_share`` of
  the CAV's driver's comfortable deceleration ``b`` (0.5: the CAV plans with half of what
  its drivers find comfortable, so its followers never need more) keeps the gap above a
  floor line ``v_ref_cap_frac`` of the way from the lower spacing bound (0) to the
  drivers' desired gap ``s0 + T v`` (1); default 0.5. The buffer is the room between
  that floor and the upper spacing bound.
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

__all__ = ["ReferenceSpeed", "ahead_mean_speed"]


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


class ReferenceSpeed:
    """Per-CAV reference speeds [m/s]; keeps each CAV's equilibrium estimate between steps."""

    def __init__(self, cfg: ReferenceSettings, dt: float, horizon: int, lines_of: Callable[[Any], np.ndarray]) -> None:
        self.cfg, self.dt, self.N = cfg, dt, horizon
        self.lines_of = lines_of  #: driver -> (4,) spacing lines [lo0, loT, hi0, hiT]
        self._ema: dict[str, float] = {}  #: per CAV: its equilibrium estimate v_eq

    def reset(self) -> None:
        self._ema.clear()

    def __call__(self, obs: Observation, cav_pos: np.ndarray, drivers: list[Any]) -> np.ndarray:
        """The reference (G,) of the CAVs at ``cav_pos`` (positions in ``obs``), each CAV's
        driver parameters (IDM, the vType SUMO simulates) in ``drivers``."""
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
            vid, vl, gap, p = obs.ids[i], float(obs.speed[i - 1]), float(obs.gap[i]), drivers[j]
            v_ahead = ahead_mean_speed(obs, int(i), reach)
            prev = self._ema.get(vid, v_ahead)
            ref = self._ema[vid] = prev + g * (v_ahead - prev)
            if k > 0 and math.isfinite(gap):
                h_eq = equilibrium_gap(p, equilibrium_speed_cap(ref, p.v0))
                ref += float(np.clip(k * (gap - h_eq), -clip, clip))
            if share > 0 and math.isfinite(gap):
                ref = min(ref, self.closing_cap(gap, vl, share * float(p.b), p, kappa))
            out[j] = max(ref, 0.0)
        return out

    def horizon(self, v_ref: np.ndarray) -> np.ndarray:
        """The reference over the horizon (N, G): held."""
        return np.broadcast_to(np.asarray(v_ref, float), (self.N, len(v_ref))).copy()

    def closing_cap(self, gap: float, v_leader: float, b: float, p: Any, kappa: float) -> float:
        """Highest v with ``gap - f0 >= fT v + (v^2 - v_l^2) / (2 b)`` [m/s], the floor line
        ``f0 + fT v`` a share ``kappa`` of the way from the lower spacing bound
        ``lo0 + loT v`` (0) to the driver's IDM desired gap ``s0 + T v`` (1)."""
        lo0, lo_t = (float(x) for x in self.lines_of(p)[:2])
        f0 = lo0 + kappa * (float(p.s0) - lo0)
        f_t = lo_t + kappa * (float(p.T) - lo_t)
        return braking_speed(gap, max(v_leader, 0.0), b, f_t, f0)
