"""Reference speed of each adapkooppc CAV (its cost tracks it over the horizon).

With ``v_ref_tau: 0`` (the paper, ``preset: paper``) the reference is the mean speed of
the CAV's own leader over the last ``v_ref_window`` steps (N_P when 0). With
``v_ref_tau > 0`` it is built from a slow mean and the leader's recent speed::

    v_bar = leader speed smoothed with time constant v_ref_tau          (EMA)
    v_ref = v_bar + v_ref_follow (v_win - v_bar)                        (attenuation)
            + clip(v_ref_gap_gain (h - h_des(v_bar)), +- v_ref_gap_clip) (gap anchor)
    v_ref = min(v_ref, v_safe(h, v_leader; v_ref_brake))                 (closing cap)

``v_win`` the window mean as above, ``h_des`` the CAV type's IDM equilibrium gap (the gap
the human drivers keep at that speed), ``v_safe`` the highest speed from which braking
at ``v_ref_brake`` [m/s^2] down to the leader's speed keeps the gap above a floor line
``f0 + fT v``: ``v_ref_cap_frac`` of the way from the lower spacing bound
(``h_lo = lo0 + loT v``; docs/DESIGN.md; 0) to the type's IDM desired gap ``s0 + T v``
(1); default 0.5. A higher floor gives up less gap to smooth a lasting drop of the
leader's speed (little to damp there: a step is a change of level), a lower one leaves
an oscillation about the slow mean more room (1 removed the gap excess behind a speed
step but cost a third of the damping of the 50-vehicle wave; docs/RESULTS.md).
``v_ref_windup_tau > 0`` (off by default; 5 s measured) lets the slow mean relax towards
the leader's speed while the cap binds and the leader is slower than
``v_ref_windup_below`` (1 m/s; 0: at any speed): a stopped leader leaves no wave to
absorb, and a CAV that remembered the speed before the stop restarts as if it were to
return. Behind the urban stop-and-go cycle v_std -13 -> -22 % (10 vehicles), but on the
bottleneck its gentler restarts from the queue cost wave damping (docs/RESULTS.md); at
any speed it cost gap after the hard brake and behind the random head.
``v_ref_ramp_decel`` / ``v_ref_ramp_accel`` > 0 (off by default; 4.5 / 1.5 m/s^2
measured) let the reference over the horizon move away from the CAV's speed no faster
than that, or as fast as a leader that brakes harder: a jump of the reference (a new,
slower leader far ahead on a network) no longer asks for braking at the MPC's bound (CAV
hard brakes on the bottleneck a third as many), but over six bottleneck seeds the CAVs
damped the queue's waves less (docs/RESULTS.md, "Fourth round").

The follow factor below 1 passes only part of the leader's oscillation about its slow
mean on, without the phase lag of a pure low pass (which makes the gap swing); the weak
gap anchor keeps the CAV's mean gap at the drivers' (the pooled h_std counts differences
in mean gap as well); the closing cap keeps the smoothed reference from running into a
braking leader.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation

__all__ = ["ReferenceSpeed"]


class ReferenceSpeed:
    """Per-CAV reference speeds [m/s]; keeps each CAV's slow mean between steps."""

    def __init__(
        self, cfg: dict[str, Any], dt: float, horizon: int, type_idm: dict[str, Any], lines: dict[str, np.ndarray]
    ) -> None:
        self.cfg, self.dt, self.N = cfg, dt, horizon
        self.type_idm = type_idm
        self.lines = lines  #: per type (4,) spacing lines [lo0, loT, hi0, hiT]
        self._ema: dict[str, float] = {}  #: per CAV: the leader's smoothed speed

    def reset(self) -> None:
        self._ema.clear()

    def __call__(self, obs: Observation, cav_pos: np.ndarray) -> np.ndarray:
        """The reference (G,) of the CAVs at ``cav_pos`` (positions in ``obs``)."""
        c = cav_pos
        win = self.cfg["v_ref_window"] or self.N
        v_win: np.ndarray = obs.speed_history[c - 1, -win:].mean(axis=1)
        tau = self.cfg["v_ref_tau"]
        if tau <= 0:
            return v_win
        g = min(1.0, self.dt / tau)
        beta, k, clip = self.cfg["v_ref_follow"], self.cfg["v_ref_gap_gain"], self.cfg["v_ref_gap_clip"]
        b, kappa, tw = self.cfg["v_ref_brake"], self.cfg["v_ref_cap_frac"], self.cfg["v_ref_windup_tau"]
        v_wb = self.cfg["v_ref_windup_below"] or math.inf
        out = np.empty(len(c))
        for j, i in enumerate(c):
            vid, vl, gap = obs.ids[i], float(obs.speed[i - 1]), float(obs.gap[i])
            prev = self._ema.get(vid, vl)
            v_bar = self._ema[vid] = prev + g * (vl - prev)
            ref = v_bar + beta * (float(v_win[j]) - v_bar)
            if k > 0 and math.isfinite(gap):
                p = self.type_idm.get(obs.vtype[i], self.type_idm["car"])
                h_des = equilibrium_gap(p, min(v_bar, 0.95 * float(p.v0)))
                ref += float(np.clip(k * (gap - h_des), -clip, clip))
            if b > 0 and math.isfinite(gap):
                cap = self._closing_cap(gap, vl, b, obs.vtype[i], kappa)
                if ref > cap:
                    ref = cap
                    if tw > 0 and v_bar > vl and vl < v_wb:  # anti-windup: the slow mean gives up its lead
                        self._ema[vid] = v_bar + min(1.0, self.dt / tw) * (vl - v_bar)
            out[j] = max(ref, 0.0)
        return out

    def horizon(self, v_ref: np.ndarray, v_now: np.ndarray, a_leader: np.ndarray | None = None) -> np.ndarray:
        """The reference over the horizon (N, G): ``v_ref`` reached from the CAV's speed
        ``v_now`` no faster than ``v_ref_ramp_decel`` / ``v_ref_ramp_accel`` [m/s^2] (0: a
        step, the paper), so a jump of the reference (the closing cap, a new leader far
        ahead) asks for comfortable braking. Behind a leader that brakes harder than the
        ramp (``a_leader``, its acceleration [m/s^2]), the reference may fall as fast as
        the leader does: the CAV starts braking with it instead of late and harder."""
        b, a = self.cfg["v_ref_ramp_decel"], self.cfg["v_ref_ramp_accel"]
        ref = np.broadcast_to(np.asarray(v_ref, float), (self.N, len(v_ref))).copy()
        if b <= 0 and a <= 0:
            return ref
        t = self.dt * np.arange(1, self.N + 1)[:, None]
        v0 = np.asarray(v_now, float)[None, :]
        if b > 0:
            bb = np.full(v0.shape, b) if a_leader is None else np.maximum(b, -np.asarray(a_leader, float))[None, :]
            ref = np.maximum(ref, np.minimum(v0 - bb * t, v0))
        if a > 0:
            ref = np.minimum(ref, np.maximum(v0 + a * t, v0))
        out: np.ndarray = np.maximum(ref, 0.0)
        return out

    def _closing_cap(self, gap: float, v_leader: float, b: float, vtype: str, kappa: float = 0.0) -> float:
        """Highest v with ``gap - f0 >= fT v + (v^2 - v_l^2) / (2 b)`` [m/s], the floor line
        ``f0 + fT v`` a share ``kappa`` of the way from the lower spacing bound
        ``lo0 + loT v`` (0) to the type's IDM desired gap ``s0 + T v`` (1)."""
        lo0, lo_t = (float(x) for x in self.lines.get(vtype, self.lines["car"])[:2])
        if kappa > 0:
            p = self.type_idm.get(vtype, self.type_idm["car"])
            lo0 += kappa * (float(p.s0) - lo0)
            lo_t += kappa * (float(p.T) - lo_t)
        room = 2.0 * b * (gap - lo0) + max(v_leader, 0.0) ** 2
        if room <= 0:
            return 0.0
        return -b * lo_t + math.sqrt((b * lo_t) ** 2 + room)
