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
from koopsumo.control.envelope import braking_speed, braking_speeds
from koopsumo.idm import equilibrium_gap, equilibrium_speed_cap
from koopsumo.observation import Observation

#: CAVs of a chain from which :meth:`ReferenceSpeed.__call__` takes them all at once: its numpy
#: form costs about 0.4 ms a step, one CAV at a time about 0.09 ms per CAV (this 2-core box, loaded)
VECTOR_FROM = 5

__all__ = [
    "VECTOR_FROM",
    "ReferenceSpeed",
    "ahead_mean_speed",
    "ahead_mean_speeds",
    "first_within",
    "traffic_gap",
    "traffic_gaps",
]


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


def first_within(pos: np.ndarray, c: np.ndarray, reach: float) -> np.ndarray:
    """Per chain position in ``c``: the first vehicle ``k`` (head first) with
    ``pos[k] - pos[c] <= reach``, the very comparison of :func:`ahead_mean_speed` (positions
    finite and non-increasing: it holds from ``k`` on)."""
    x, lo, hi = pos[c], np.zeros(len(c), int), np.array(c)  # bisection; it holds at c (reach >= 0)
    while (lo < hi).any():
        mid = (lo + hi) // 2
        ok = pos[mid] - x <= reach
        lo, hi = np.where(ok, lo, mid + 1), np.where(ok, mid, hi)
    return lo


def ahead_mean_speeds(obs: Observation, c: np.ndarray, t: np.ndarray, reach: float) -> np.ndarray:
    """:func:`ahead_mean_speed` of every chain position in ``c`` (``t``: :func:`first_within`)."""
    lo = np.minimum(t, c - 1)
    total = np.add.reduceat(obs.speed, np.stack([lo, c], axis=1).ravel())[::2]
    count = c - lo
    at_head = lo == 0  # and the V2V vehicles within reach
    seen = float(obs.pos[0]) + obs.ahead_dist[None, :] - obs.pos[c[at_head], None] <= reach
    total[at_head] += np.where(seen, obs.ahead_speed[None, :], 0.0).sum(axis=1)
    count[at_head] += seen.sum(axis=1)
    mean: np.ndarray = total / count
    return mean


def traffic_gaps(obs: Observation, c: np.ndarray, t: np.ndarray, reach: float) -> np.ndarray:
    """:func:`traffic_gap` of every chain position in ``c`` (``t``: :func:`first_within`,
    ``reach >= 0``): the finite gaps from ``max(t, 1)`` to the tail but its own, and the V2V
    vehicles within ``reach``."""
    ok = np.isfinite(obs.gap)  # the head's (index 0) is in no window
    n = len(ok)
    a = np.maximum(t, 1)
    padded = np.append(np.where(ok, obs.gap, 0.0), 0.0)
    sums = np.add.reduceat(padded, np.stack([a, c, c + 1, np.full_like(c, n)], axis=1).ravel())
    total = np.where(a < c, sums[0::4], 0.0) + sums[2::4]
    up_to = np.cumsum(ok)  # finite gaps in 0..k
    count = up_to[c - 1] - up_to[a - 1] + up_to[n - 1] - up_to[c]
    d = obs.ahead_dist
    far = d - obs.ahead_length - np.concatenate([[0.0], d])[:-1]
    seen = float(obs.pos[0]) + d[None, :] - obs.pos[c, None] <= reach
    total += np.where(seen, far[None, :], 0.0).sum(axis=1)
    count += seen.sum(axis=1)
    mean: np.ndarray = np.full(len(c), math.nan)
    np.divide(total, count, out=mean, where=count > 0)
    return mean


class ReferenceSpeed:
    """Per-CAV reference speeds [m/s]; keeps each CAV's equilibrium estimate between steps."""

    def __init__(self, cfg: ReferenceSettings, dt: float, horizon: int, lines_of: Callable[[Any], np.ndarray]) -> None:
        self.cfg, self.dt, self.N = cfg, dt, horizon
        self.lines_of = lines_of  #: driver -> (4,) spacing lines [lo0, loT, hi0, hiT]
        self._ema: dict[str, float] = {}  #: per CAV: its equilibrium estimate v_eq
        self._gap_ema: dict[str, float] = {}  #: per CAV: the traffic's own gap h_eq
        self._floors: dict[int, tuple[Any, float, float]] = {}  #: id(driver) -> (driver, floor line at cap_frac)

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
        those of chain vehicle ``k`` (the CAV's own where not given).

        From :data:`VECTOR_FROM` CAVs on, all at once (:meth:`vector_call`, equal to
        :meth:`scalar_call` up to float rounding); fewer CAVs, or a chain whose positions are
        not finite and non-increasing (head first), one at a time (:meth:`scalar_call`)."""
        c = np.asarray(cav_pos)
        if self.cfg.tau <= 0:
            win = self.cfg.window or self.N
            v_win: np.ndarray = obs.speed_history[c - 1, -win:].mean(axis=1)
            return v_win
        pos = obs.pos
        if len(c) < VECTOR_FROM or not np.isfinite(pos).all() or np.any(pos[1:] > pos[:-1]):
            return self.scalar_call(obs, c, drivers, driver_of)
        return self.vector_call(obs, c, drivers, driver_of)

    def vector_call(
        self,
        obs: Observation,
        c: np.ndarray,
        drivers: list[Any],
        driver_of: Callable[[int], Any] | None = None,
    ) -> np.ndarray:
        """:meth:`__call__` for all CAVs at ``c`` (one or more) at once, numpy over the chain
        (``cfg.tau > 0``; positions finite and non-increasing)."""
        pos = obs.pos
        g = min(1.0, self.dt / self.cfg.tau)
        k, clip, reach = self.cfg.gap_gain, self.cfg.gap_clip, self.cfg.ahead
        t = first_within(pos, c, reach)
        vids = [obs.ids[i] for i in c.tolist()]
        v_ahead = ahead_mean_speeds(obs, c, t, reach)
        prev = np.array(list(map(self._ema.get, vids, v_ahead.tolist())))
        ref = prev + g * (v_ahead - prev)
        self._ema.update(zip(vids, ref.tolist(), strict=True))
        gap = obs.gap[c]
        fin = np.flatnonzero(np.isfinite(gap))
        if k > 0 and len(fin):
            h_eq = self._anchor_gaps(obs, c[fin], t[fin], [vids[j] for j in fin], g)
            for n in np.flatnonzero(np.isnan(h_eq)).tolist():  # no other gap seen: the driver's IDM gap
                p = drivers[int(fin[n])]
                h_eq[n] = equilibrium_gap(p, equilibrium_speed_cap(float(ref[fin[n]]), p.v0))
            ref[fin] += np.clip(k * (gap[fin] - h_eq), -clip, clip)
        if self.cfg.brake_share > 0 and len(fin):
            cap = self.caps_ahead(obs, c[fin], t[fin], [drivers[j] for j in fin], driver_of)
            ref[fin] = np.minimum(ref[fin], cap)  # the cap is never nan
        out: np.ndarray = np.maximum(ref, 0.0)
        return out

    def _anchor_gaps(self, obs: Observation, c: np.ndarray, t: np.ndarray, vids: list[str], g: float) -> np.ndarray:
        """The traffic's own gap ``h_eq`` of the CAVs at ``c`` (their EMAs moved on); nan where
        a CAV sees no other gap (its EMA left as it was)."""
        h_seen = traffic_gaps(obs, c, t, self.cfg.ahead)
        seen = np.flatnonzero(np.isfinite(h_seen))
        ids, h = [vids[j] for j in seen], h_seen[seen]
        h_prev = np.array(list(map(self._gap_ema.get, ids, h.tolist())))
        h_eq = np.full(len(c), math.nan)
        h_eq[seen] = h_prev + g * (h - h_prev)
        self._gap_ema.update(zip(ids, h_eq[seen].tolist(), strict=True))
        return h_eq

    def caps_ahead(
        self,
        obs: Observation,
        c: np.ndarray,
        t: np.ndarray,
        drivers: list[Any],
        driver_of: Callable[[int], Any] | None = None,
    ) -> np.ndarray:
        """:meth:`cap_ahead` of every CAV at ``c`` (one or more; gaps finite, positions finite and
        non-increasing; ``t``: :func:`first_within`) at once: the free spaces ``F_j`` as
        running sums along each CAV's window, one row per CAV, the V2V vehicles beyond the
        head after them [m/s]."""
        kappa, reach = self.cfg.cap_frac, self.cfg.ahead
        floors = self._floors

        def floor_of(p: Any) -> tuple[float, float]:
            hit = floors.get(id(p))
            if hit is None or hit[0] is not p:
                if len(floors) > 4096:
                    floors.clear()
                hit = floors[id(p)] = (p, *self.floor(p, kappa))
            return hit[1:]

        own = np.array([floor_of(p) for p in drivers])
        f0, f_t = own[:, :1], own[:, 1:]
        b = self.cfg.brake_share * np.array([float(p.b) for p in drivers])[:, None]
        gaps = obs.gap
        bad = np.where(np.isfinite(gaps), 0, np.arange(len(gaps)))
        bad[0] = 0
        last_bad = np.maximum.accumulate(bad)  # the last vehicle up to k with no finite gap
        length = c - np.maximum(np.minimum(t, c - 1), last_bad[c - 1])  # j from c - 1 down
        r = np.arange(int(length.max()))[None, :]
        inside = r < length[:, None]
        k = c[:, None] - r  # the increment at r: vehicle c - r's gap less its floor (outside: any index)
        if driver_of is None:
            f0_k = np.broadcast_to(f0, k.shape)
        else:
            f0_v = np.zeros(len(gaps))
            for q in np.unique(k[:, 1:][inside[:, 1:]]).tolist():
                f0_v[q] = floor_of(driver_of(q))[0]
            f0_k = f0_v[k]
        inc = gaps[k] - f0_k
        inc[:, 0] = gaps[c]
        free = np.cumsum(inc, axis=1)
        v_l = np.maximum(obs.speed[k - 1], 0.0)
        cap: np.ndarray = np.where(inside, braking_speeds(free, v_l, b, f_t, f0), np.inf).min(axis=1)
        head = np.flatnonzero(length == c)  # at the head: on to the V2V vehicles
        d = obs.ahead_dist
        if len(head) and len(d):
            x = obs.pos[c[head], None]
            seen = np.logical_and.accumulate(~(float(obs.pos[0]) + d[None, :] - x > reach), axis=1)
            prev_f0 = np.repeat(f0[head], len(d), axis=1)
            if driver_of is not None:
                prev_f0[:, 0] = floor_of(driver_of(0))[0]
            step = d - obs.ahead_length - np.concatenate([[0.0], d[:-1]])
            free_v = np.cumsum(np.concatenate([free[head, c[head] - 1, None], step[None, :] - prev_f0], axis=1), axis=1)
            v_m = np.maximum(obs.ahead_speed, 0.0)[None, :]
            far = braking_speeds(free_v[:, 1:], v_m, b[head], f_t[head], f0[head])
            cap[head] = np.minimum(cap[head], np.where(seen, far, np.inf).min(axis=1))
        return cap

    def scalar_call(
        self,
        obs: Observation,
        c: np.ndarray,
        drivers: list[Any],
        driver_of: Callable[[int], Any] | None = None,
    ) -> np.ndarray:
        """:meth:`__call__` one CAV at a time through :func:`ahead_mean_speed`,
        :func:`traffic_gap` and :meth:`cap_ahead` (``cfg.tau > 0``)."""
        tau = self.cfg.tau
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
