"""Head-vehicle speed profiles v0(t) [m/s]: the schema of each ``head.type`` and the
profile it builds, side by side, in one registry.

To add a head type, write here a :class:`HeadSpec` subclass with a ``type`` literal,
its fields and a ``profile(sc)`` that returns a :class:`Profile`, decorate it with
``@register``, and add a test; the scenario schema, its error messages and the
simulation pick it up from :data:`HEADS`.
"""

from __future__ import annotations

import math
import typing
from pathlib import Path
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import Field, model_validator

from koopsumo.config.vtypes import Strict
from koopsumo.errors import ConfigError


class Profile:
    """A head speed profile: ``speed(t)`` [m/s] for t >= 0 [s]."""

    def speed(self, t: float) -> float:  # pragma: no cover - interface
        raise NotImplementedError

    def max_speed(self, duration: float) -> float:
        ts = np.arange(0.0, duration + 1.0, 0.1)
        return float(max(self.speed(float(t)) for t in ts))


class HeadSpec(Strict):
    """One head type's section of the scenario (``head: {type: ..., ...}``)."""

    type: str

    def profile(self, sc: Any) -> Profile:  # pragma: no cover - interface
        """The speed profile for the validated scenario ``sc`` (seed, duration, paths)."""
        raise NotImplementedError

    def warnings(self, sc: Any) -> list[str]:
        """Legal but almost surely a mistake (e.g. a trace no car can drive)."""
        return []

    def check(self, sc: Any) -> None:
        """Load-time checks that need the whole scenario; ConfigError when wrong."""


#: head type name -> its schema class (which builds the profile)
HEADS: dict[str, type[HeadSpec]] = {}


def register(cls: type[HeadSpec]) -> type[HeadSpec]:
    """Class decorator: add a head type to :data:`HEADS` under its ``type`` literal."""
    (tag,) = typing.get_args(cls.model_fields["type"].annotation)
    HEADS[tag] = cls
    return cls


# ---- sinusoid (the paper's disturbance, the default) -------------------------------
class Sinusoid(Profile):
    def __init__(self, v0: float, amplitude: float, omega: float, t_start: float) -> None:
        self.v0, self.amp, self.omega, self.t0 = v0, amplitude, omega, t_start

    def speed(self, t: float) -> float:
        if t < self.t0:
            return self.v0
        return max(0.0, self.v0 - self.amp * math.sin(self.omega * (t - self.t0)))


@register
class SinusoidHead(HeadSpec):
    """The paper's disturbance: v0 for t < t_start, then v0 - amplitude sin(omega (t - t_start))."""

    type: Literal["sinusoid"] = "sinusoid"
    v0: float = Field(25.0, ge=0)
    amplitude: float = Field(5.0, ge=0)
    omega: float = Field(0.1667, gt=0, description="[rad/s]")
    t_start: float = Field(4.8, ge=0)

    def profile(self, sc: Any) -> Profile:
        return Sinusoid(self.v0, self.amplitude, self.omega, self.t_start)


# ---- constant ----------------------------------------------------------------------
class Constant(Profile):
    def __init__(self, v0: float) -> None:
        self.v0 = v0

    def speed(self, t: float) -> float:
        return self.v0


@register
class ConstantHead(HeadSpec):
    type: Literal["constant"]
    v0: float = Field(25.0, ge=0)

    def profile(self, sc: Any) -> Profile:
        return Constant(self.v0)


# ---- brake -------------------------------------------------------------------------
class Brake(Profile):
    """Brake by ``depth`` at ``decel``, hold ``duration``, recover at ``accel``."""

    def __init__(self, v0: float, depth: float, t_start: float, decel: float, duration: float, accel: float) -> None:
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


@register
class BrakeHead(HeadSpec):
    """Brake from v0 by ``depth`` m/s at ``decel``, hold ``duration`` s, recover at ``accel``."""

    type: Literal["brake"]
    v0: float = Field(25.0, ge=0)
    depth: float = Field(20.0, gt=0, description="speed drop [m/s]")
    t_start: float = Field(10.0, ge=0)
    decel: float = Field(3.0, gt=0, description="[m/s^2]")
    duration: float = Field(5.0, ge=0, description="hold at the low speed [s]")
    accel: float = Field(1.0, gt=0, description="[m/s^2]")

    @model_validator(mode="after")
    def _depth(self) -> BrakeHead:
        if self.depth > self.v0:
            raise ValueError(f"depth {self.depth} exceeds v0 {self.v0}; allowed: depth <= v0")
        return self

    def profile(self, sc: Any) -> Profile:
        return Brake(self.v0, self.depth, self.t_start, self.decel, self.duration, self.accel)


# ---- trace (measured speeds from a CSV) --------------------------------------------
class Trace(Profile):
    """Measured speeds, linearly interpolated, held at the ends."""

    def __init__(self, t: np.ndarray, v: np.ndarray, offset: float = 0.0) -> None:
        self.t, self.v, self.offset = t, v, offset

    def speed(self, t: float) -> float:
        return float(np.interp(t + self.offset, self.t, self.v))


def _trace_error(path: Path, what: str) -> ConfigError:
    return ConfigError(f"head.file: {str(path)!r} {what}")


def _first_nonfinite(df: Any, t: np.ndarray, v: np.ndarray) -> str | None:
    """'row R, column C is <value>' for the first t/speed cell that is not a finite
    number (R counts data rows from 1, as a spreadsheet shows them after the header)."""
    for col, arr in (("t", t), ("speed", v)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if len(bad):
            r = int(bad[0])
            return f"row {r + 1}, column {col} is {str(df[col].iloc[r])!r}"
    return None


def load_trace(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a speed trace CSV with columns ``t`` [s] and ``speed`` [m/s]."""
    import pandas as pd

    path = Path(path)
    if path.is_dir():
        raise _trace_error(path, "is a folder, expected a CSV file with columns t, speed")
    if not path.is_file():
        raise _trace_error(path, "does not exist; allowed: a CSV with columns t, speed")
    try:
        df = pd.read_csv(path)
    except Exception as exc:  # pandas raises many types for a broken CSV
        raise _trace_error(
            path, f"is not a readable CSV ({type(exc).__name__}); allowed: a CSV with columns t, speed"
        ) from None
    missing = {"t", "speed"} - set(df.columns)
    if missing:
        raise _trace_error(
            path,
            f"lacks column(s) {sorted(missing)}; allowed: a CSV with columns t, speed (has {list(df.columns)[:6]})",
        )
    t = pd.to_numeric(df["t"], errors="coerce").to_numpy(float)
    v = pd.to_numeric(df["speed"], errors="coerce").to_numpy(float)
    if len(t) < 2:
        raise _trace_error(path, f"has {len(t)} data row(s); allowed: at least 2 rows")
    bad = _first_nonfinite(df, t, v)
    if bad:
        raise _trace_error(path, f"{bad}; allowed: finite numbers in t and speed")
    if np.any(np.diff(t) <= 0):
        r = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 2
        raise _trace_error(path, f"column t is not strictly increasing (row {r}); allowed: increasing times")
    if np.any(v < 0) or np.any(v > 80):
        raise _trace_error(path, "has speeds outside [0, 80] m/s; allowed: 0 <= speed <= 80")
    return t, v


#: largest difference between a trace's first speed and ``initial_speed`` [m/s]
#: accepted without ``head.allow_jump``
MAX_JUMP = 1.0
#: a trace whose speed changes faster than this [m/s^2] is warned about: beyond about
#: 0.9 g no car brakes or accelerates, so the followers' answer would be meaningless
MAX_TRACE_ACCEL = 9.0


@register
class TraceHead(HeadSpec):
    """Measured speed trace: CSV with columns ``t`` [s] and ``speed`` [m/s], linearly
    interpolated; held at the last value after its end."""

    type: Literal["trace"]
    file: str
    time_offset: float = Field(0.0, description="trace time that maps to t = 0 [s]")
    allow_jump: bool = Field(
        False,
        description="accept a first speed more than 1 m/s from initial_speed (the head then jumps to it in one step)",
    )

    def profile(self, sc: Any) -> Profile:
        t, v = load_trace(sc.resolve_path(self.file))
        return Trace(t, v, self.time_offset)

    def warnings(self, sc: Any) -> list[str]:
        t, v = load_trace(sc.resolve_path(self.file))
        a = np.diff(v) / np.diff(t)
        k = int(np.argmax(np.abs(a)))
        if abs(a[k]) <= MAX_TRACE_ACCEL:
            return []
        return [
            f"head.file: the trace's speed changes by {v[k + 1] - v[k]:+.1f} m/s in {t[k + 1] - t[k]:g} s at "
            f"t = {t[k]:g} s ({a[k]:+.0f} m/s^2, more than any car can, |a| <= {MAX_TRACE_ACCEL:g}): "
            "the followers' answer to it is not realistic; check the trace's units and time column"
        ]

    def check(self, sc: Any) -> None:
        """The file is a valid trace, and its speed at t = 0 is within :data:`MAX_JUMP`
        of ``initial_speed`` (the platoon starts at initial_speed; a larger gap would make
        the head jump) unless ``allow_jump``; ``initial_speed: auto`` takes that speed."""
        v0 = self.profile(sc).speed(0.0)
        if not self.allow_jump and abs(v0 - float(sc.initial_speed)) > MAX_JUMP:
            raise ConfigError(
                f"head.file: the trace starts at {v0:.2f} m/s but initial_speed is {float(sc.initial_speed):g} m/s, "
                f"so the head would jump by {abs(v0 - float(sc.initial_speed)):.1f} m/s in one step; allowed: "
                f"initial_speed within {MAX_JUMP:g} m/s of it, initial_speed: auto, or head.allow_jump: true"
            )


# ---- random accelerations ----------------------------------------------------------
class RandomAccel(Profile):
    """Piecewise-constant random acceleration drawn every ``hold`` s from U[-amax, amax],
    seeded; where the speed would leave [vmin, vmax] the acceleration changes sign."""

    def __init__(
        self,
        v0: float,
        amax: float,
        hold: float,
        vmin: float,
        vmax: float,
        seed: int,
        dt: float = 0.02,
        horizon: float = 4000.0,
    ) -> None:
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


@register
class RandomHead(HeadSpec):
    """Random accelerations: piecewise-constant accel drawn every ``hold`` s from
    U[-amax, amax], speed kept within [vmin, vmax]."""

    type: Literal["random"]
    v0: float = Field(25.0, ge=0)
    amax: float = Field(1.0, gt=0)
    hold: float = Field(3.0, gt=0)
    vmin: float = Field(5.0, ge=0)
    vmax: float = Field(33.0, gt=0)
    seed: int | None = None

    def profile(self, sc: Any) -> Profile:
        return RandomAccel(
            self.v0,
            self.amax,
            self.hold,
            self.vmin,
            self.vmax,
            sc.seed if self.seed is None else self.seed,
            horizon=sc.duration + 10.0,
        )


#: the ``head`` section: one of the registered head types, chosen by ``type``
if typing.TYPE_CHECKING:  # a type checker sees the common base (the union is built at runtime)
    HeadProfile = HeadSpec
else:
    # UP007 is silenced: the members come from the registry at runtime; ``X | Y`` needs them spelled out
    HeadProfile = Annotated[Union[tuple(HEADS.values())], Field(discriminator="type")]  # noqa: UP007
