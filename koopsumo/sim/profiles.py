"""Head-vehicle speed profiles v0(t) [m/s] (paper Eq. in Section 6.1 and others)."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.errors import ConfigError


class Profile:
    """A head speed profile: ``speed(t)`` [m/s] for t >= 0 [s]."""

    def speed(self, t: float) -> float:  # pragma: no cover - interface
        raise NotImplementedError

    def max_speed(self, duration: float) -> float:
        ts = np.arange(0.0, duration + 1.0, 0.1)
        return float(max(self.speed(float(t)) for t in ts))


class Sinusoid(Profile):
    def __init__(self, v0: float, amplitude: float, omega: float, t_start: float) -> None:
        self.v0, self.amp, self.omega, self.t0 = v0, amplitude, omega, t_start

    def speed(self, t: float) -> float:
        if t < self.t0:
            return self.v0
        return max(0.0, self.v0 - self.amp * math.sin(self.omega * (t - self.t0)))


class Constant(Profile):
    def __init__(self, v0: float) -> None:
        self.v0 = v0

    def speed(self, t: float) -> float:
        return self.v0


class Brake(Profile):
    """Brake by ``depth`` at ``decel``, hold ``duration``, recover at ``accel``."""

    def __init__(self, v0: float, depth: float, t_start: float, decel: float, duration: float,
                 accel: float) -> None:
        self.v0, self.depth, self.t0 = v0, depth, t_start
        self.decel, self.hold, self.accel = decel, duration, accel
        self.t1 = t_start + depth / decel
        self.t2 = self.t1 + duration
        self.t3 = self.t2 + depth / accel

    def speed(self, t: float) -> float:
        if t < self.t0:
            return self.v0
        if t < self.t1:
            return self.v0 - self.decel * (t - self.t0)
        if t < self.t2:
            return self.v0 - self.depth
        if t < self.t3:
            return self.v0 - self.depth + self.accel * (t - self.t2)
        return self.v0


class Trace(Profile):
    """Measured speeds, linearly interpolated, held at the ends."""

    def __init__(self, t: np.ndarray, v: np.ndarray, offset: float = 0.0) -> None:
        self.t, self.v, self.offset = t, v, offset

    def speed(self, t: float) -> float:
        return float(np.interp(t + self.offset, self.t, self.v))


class RandomAccel(Profile):
    """Piecewise-constant random acceleration drawn every ``hold`` s from U[-amax, amax],
    seeded; where the speed would leave [vmin, vmax] the acceleration changes sign."""

    def __init__(self, v0: float, amax: float, hold: float, vmin: float, vmax: float, seed: int,
                 dt: float = 0.02, horizon: float = 4000.0) -> None:
        rng = np.random.default_rng(seed)
        n = int(horizon / dt) + 1
        per_hold = max(1, int(round(hold / dt)))
        draws = rng.uniform(-amax, amax, size=n // per_hold + 2)
        self.dt = dt
        v = np.empty(n)
        v[0] = v0
        for k in range(1, n):
            a = draws[(k - 1) // per_hold]
            nxt = v[k - 1] + a * dt
            if not vmin <= nxt <= vmax:
                draws[(k - 1) // per_hold] = -a
                nxt = min(max(v[k - 1] - a * dt, vmin), vmax)
            v[k] = nxt
        self.v = v

    def speed(self, t: float) -> float:
        k = min(int(t / self.dt), len(self.v) - 1)
        return float(self.v[k])


def load_trace(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a speed trace CSV with columns ``t`` [s] and ``speed`` [m/s]."""
    import pandas as pd

    if not Path(path).is_file():
        raise ConfigError(f"head.file: {str(path)!r} does not exist; allowed: a CSV with columns t, speed")
    try:
        df = pd.read_csv(path)
    except Exception as exc:  # pandas raises many types for a broken CSV
        raise ConfigError(f"head.file: {str(path)!r} is not a readable CSV ({type(exc).__name__}); "
                          "allowed: a CSV with columns t, speed") from None
    missing = {"t", "speed"} - set(df.columns)
    if missing:
        raise ConfigError(f"head.file: {str(path)!r} lacks column(s) {sorted(missing)}; "
                          f"allowed: a CSV with columns t, speed (has {list(df.columns)[:6]})")
    t = pd.to_numeric(df["t"], errors="coerce").to_numpy(float)
    v = pd.to_numeric(df["speed"], errors="coerce").to_numpy(float)
    if len(t) < 2 or not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
        raise ConfigError(f"head.file: {str(path)!r} has fewer than 2 rows or non-numeric t/speed values; "
                          "allowed: at least 2 numeric rows")
    if np.any(np.diff(t) <= 0):
        raise ConfigError(f"head.file: {str(path)!r} column t is not strictly increasing; allowed: increasing times")
    if np.any(v < 0) or np.any(v > 80):
        raise ConfigError(f"head.file: {str(path)!r} has speeds outside [0, 80] m/s; allowed: 0 <= speed <= 80")
    return t, v


def make_profile(sc: Any) -> Profile:
    """Build the head profile of a resolved :class:`koopsumo.config.Scenario`."""
    h = sc.head
    if h.type == "sinusoid":
        return Sinusoid(h.v0, h.amplitude, h.omega, h.t_start)
    if h.type == "constant":
        return Constant(h.v0)
    if h.type == "brake":
        return Brake(h.v0, h.depth, h.t_start, h.decel, h.duration, h.accel)
    if h.type == "trace":
        t, v = load_trace(sc.resolve_path(h.file))
        return Trace(t, v, h.time_offset)
    if h.type == "random":
        return RandomAccel(h.v0, h.amax, h.hold, h.vmin, h.vmax, sc.seed if h.seed is None else h.seed,
                           horizon=sc.duration + 10.0)
    raise ConfigError(f"head.type: {h.type!r} unknown")  # unreachable: schema checks it
