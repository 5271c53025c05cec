"""The Intelligent Driver Model, once: parameters, acceleration, equilibrium gap and
its linearisation. Every other module (scenario schema, predictors, controllers,
network builder) uses these functions.

Convention (docs/DESIGN.md): the gap ``s`` is bumper to bumper, which is the ``s`` of
the IDM formula SUMO simulates (SUMO's ``getLeader`` gap + minGap). Units SI.

SUMO 1.28's IDM (``MSCFModel_IDM``)::

    s_d = s0 + max(0, v T + v (v - v_l) / (2 sqrt(a b)))
    a_idm = a (1 - (v / v0)^delta - (s_d / s)^2)

Linearised at the equilibrium ``(s*, sdot = 0, v*)`` with ``sdot = v_l - v``
(the leading-cruise-control notation of Wang et al.)::

    alpha1 = dF/ds,   alpha2 = dF/dsdot - dF/dv,   alpha3 = dF/dsdot
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np

__all__ = [
    "EQ_SPEED_SHARE",
    "IdmParams",
    "accel",
    "as_idm",
    "equilibrium_gap",
    "equilibrium_speed_cap",
    "linearization",
]

#: the one clamp of every equilibrium taken at a given speed (gap targets, linearisation
#: points): at most this share of the driver's desired speed v0, where the equilibrium
#: gap is still finite (it grows without bound as v -> v0)
EQ_SPEED_SHARE = 0.999


@dataclass(frozen=True)
class IdmParams:
    """IDM parameters as SUMO simulates them.

    a: max acceleration [m/s^2]; b: comfortable deceleration [m/s^2]; s0: jam
    distance (SUMO minGap) [m]; T: time headway (SUMO tau) [s]; v0: desired speed
    (SUMO maxSpeed) [m/s]; delta: acceleration exponent [-]; length [m].
    """

    a: float
    b: float
    s0: float
    T: float
    v0: float
    delta: float = 4.0
    length: float = 5.0


_NAMES = tuple(f.name for f in fields(IdmParams))


def as_idm(p: Any) -> IdmParams:
    """IdmParams from an IdmParams, a mapping (``Observation.idm`` entries) or any
    object with the attributes a, b, s0, T, v0 (the scenario schema's vTypes)."""
    if isinstance(p, IdmParams):
        return p
    get = p.get if isinstance(p, Mapping) else (lambda k, d=None: getattr(p, k, d))
    vals = {k: get(k) for k in _NAMES}
    return IdmParams(**{k: float(v) for k, v in vals.items() if v is not None})


def accel(s: float, v: float, v_leader: float, p: Any) -> float:
    """IDM acceleration [m/s^2] at gap ``s`` [m], speed ``v`` and leader speed
    ``v_leader`` [m/s], as SUMO computes it (the max(0, .) on the dynamic term)."""
    q = as_idm(p)
    s_d = q.s0 + max(0.0, v * q.T + v * (v - v_leader) / (2.0 * math.sqrt(q.a * q.b)))
    return q.a * (1.0 - (v / q.v0) ** q.delta - (s_d / s) ** 2)


def equilibrium_gap(p: Any, v: float) -> float:
    """``s*(v) = (s0 + T v) / sqrt(1 - (v / v0)^delta)`` [m]; inf at v >= v0."""
    q = as_idm(p)
    r = 1.0 - (max(float(v), 0.0) / q.v0) ** q.delta
    return (q.s0 + q.T * max(float(v), 0.0)) / math.sqrt(r) if r > 0 else math.inf


def equilibrium_speed_cap(v: Any, v0: Any) -> Any:
    """``min(v, EQ_SPEED_SHARE v0)`` (scalars or numpy arrays): the speed an equilibrium
    (gap target, linearisation point) is taken at."""
    out = np.minimum(v, EQ_SPEED_SHARE * np.asarray(v0, float))
    return float(out) if np.ndim(out) == 0 else out


def linearization(p: Any, v_star: float) -> tuple[float, float, float, float]:
    """``(s*, alpha1, alpha2, alpha3)`` of IDM at speed ``v_star`` [m/s], any delta.

    Units: s* [m], alpha1 [1/s^2], alpha2 and alpha3 [1/s]. Raises ValueError when
    ``v_star >= v0`` (no equilibrium).
    """
    q = as_idm(p)
    v = max(float(v_star), 0.0)
    s = equilibrium_gap(q, v)
    if not math.isfinite(s):
        raise ValueError(f"v_star {v_star} has no IDM equilibrium (v0 = {q.v0})")
    sd = q.s0 + q.T * v
    alpha1 = 2.0 * q.a * sd**2 / s**3
    alpha3 = math.sqrt(q.a / q.b) * v * sd / s**2
    free = q.a * q.delta * v ** (q.delta - 1.0) / q.v0**q.delta if v > 0 else 0.0
    alpha2 = alpha3 + free + 2.0 * q.a * q.T * sd / s**2
    return s, alpha1, alpha2, alpha3
