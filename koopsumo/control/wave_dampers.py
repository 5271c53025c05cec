"""The published single-vehicle wave dampers of Stern et al. (2018), shared parts.

Stern, R. E. et al., *Dissipation of stop-and-go waves via control of autonomous
vehicles: Field experiments*, Transportation Research Part C 89 (2018) 205-221. One
automated vehicle among 21 humans on a 260 m ring removed the ring's stop-and-go wave
with either of two controllers, both written here from the paper's equations with the
paper's constants:

* :mod:`koopsumo.control.follower_stopper` (Section 4.1): a speed command that is the
  desired speed ``U`` far from the leader, the leader's speed at a middle distance and
  zero close to it, with the three distance thresholds growing with the square of the
  closing speed;
* :mod:`koopsumo.control.pi_saturation` (Section 4.2): the vehicle's own average speed
  over the last 38 s plus a little catch-up speed when its gap is large, blended with the
  leader's speed as the gap gets short, through a first-order filter.

Both return a speed command per CAV that the session passes through the safety filter,
like every other controller. ``U`` of the FollowerStopper is the one value the paper
tunes per experiment; here it is an estimate of the traffic's equilibrium speed: the
mean speed of the CAV's leader over the last ``u_window`` seconds (38 s, the window of
PI with saturation), so that no per-scenario setting is needed (documented in
docs/RESULTS.md, "Ring road").
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from koopsumo.control.base import ZeroTimingMixin
from koopsumo.control.envelope import StallMonitor
from koopsumo.observation import Observation

__all__ = ["RunningMean", "WaveDamper", "leader_gap_speed"]


class WaveDamper(ZeroTimingMixin):
    """What both dampers share: stall counting (a CAV standing still behind a leader that
    drives, with room ahead: a failed run, as for every controller) and empty timings."""

    name = "wave_damper"
    drives_cavs = True
    #: gap [m] at or below which the law itself stands still (no stall)
    h_stop = 4.0

    def _start(self, dt: float) -> None:
        self.dt = dt
        self.stall = StallMonitor(dt)

    def _count(self, obs: Observation) -> None:
        c = obs.cav_indices
        if len(c):
            self.stall.update(
                [obs.ids[i] for i in c], obs.speed[c], obs.speed[c - 1], obs.gap[c], np.full(len(c), self.h_stop)
            )

    def summary(self) -> dict[str, int | float]:
        return dict(self.stall.summary())


class RunningMean:
    """Per-vehicle running mean over the last ``n`` samples (the window fills from the
    first sample on, as a vehicle that just started knows only what it has seen)."""

    def __init__(self, n: int) -> None:
        self.n = max(1, int(n))
        self._buf: dict[str, deque[float]] = {}
        self._sum: dict[str, float] = {}

    def reset(self) -> None:
        self._buf.clear()
        self._sum.clear()

    def push(self, vid: str, x: float) -> float:
        """Add sample ``x`` of vehicle ``vid``; return the mean of its window."""
        buf = self._buf.setdefault(vid, deque())
        s = self._sum.get(vid, 0.0) + x
        buf.append(x)
        if len(buf) > self.n:
            s -= buf.popleft()
        self._sum[vid] = s
        return s / len(buf)


def leader_gap_speed(obs: Observation, i: int) -> tuple[float, float, float]:
    """(gap [m], own speed, leader speed [m/s]) of vehicle ``i`` of the chain; a missing
    (non-finite) gap reads as a free road (inf)."""
    gap = float(obs.gap[i])
    return (gap if math.isfinite(gap) else math.inf), float(obs.speed[i]), float(obs.speed[i - 1])


def window_steps(seconds: float, dt: float) -> int:
    """Samples in a window of ``seconds`` at step ``dt`` (at least 1)."""
    return max(1, int(round(seconds / dt)))


def clip01(x: float) -> float:
    return float(np.clip(x, 0.0, 1.0))
