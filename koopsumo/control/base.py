"""Controller protocol, the per-step observation and the controller registry.

Every controller (``none``, ``basic_mpc``, ``lti_mpc``, ``deep_lcc``, ``adapkooppc``)
sees the same :class:`Observation` and returns speed commands for the CAVs, which the
session passes through the safety filter and applies with ``vehicle.setSpeed``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, runtime_checkable

import numpy as np

#: feature order of one history step, network input (paper Eq. 2)
HISTORY_FEATURES = ("v", "h", "dv", "a", "l")


@dataclass
class Observation:
    """State of one single-lane chain of vehicles at time ``t``, head first.

    Index 0 is the head vehicle (disturbance source); 1..n are the vehicles behind it,
    in driving order. All arrays have length n + 1 (``history`` has shape
    (n + 1, H, 5)). Units: m, m/s, m/s^2, s.

    Attributes:
        t: simulation time this state belongs to [s].
        dt: step length [s].
        ids: SUMO vehicle ids.
        is_cav: True for a CAV that the controller may command (head is never a CAV).
        vtype: "car" / "truck" (model class of the vehicle).
        length: vehicle length [m].
        pos: front-bumper position along the road [m].
        speed: [m/s]. accel: [m/s^2].
        gap: bumper-to-bumper gap to the leader [m]; ``nan`` for the head.
        dv: leader speed minus own speed [m/s]; 0 for the head.
        history: last H steps of ``[v, h, dv, a, l]`` per vehicle, oldest first,
            newest (= current state) last. Before H steps have passed, the first
            recorded state is repeated (the platoon starts in equilibrium).
        speed_history: (n + 1, H) speeds, same order as ``history`` [m/s].
        idm: per-vehicle IDM parameters as SUMO simulates them
            (dict with a, b, s0, T, v0, delta, length), for controllers that are granted
            the true model (lti_mpc). Others must not read it.
        lane_id: lane of this chain (informative).
    """

    t: float
    dt: float
    ids: list[str]
    is_cav: np.ndarray
    vtype: list[str]
    length: np.ndarray
    pos: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    gap: np.ndarray
    dv: np.ndarray
    history: np.ndarray
    speed_history: np.ndarray
    idm: list[dict[str, float]] = field(default_factory=list)
    lane_id: str = ""

    @property
    def n(self) -> int:
        """Number of vehicles behind the head."""
        return len(self.ids) - 1

    @property
    def cav_indices(self) -> np.ndarray:
        return np.flatnonzero(self.is_cav)

    def composition(self) -> tuple[str, ...]:
        """Hashable composition key, head excluded: 'cav' or 'hdv:<type>' per vehicle."""
        return tuple(
            "cav" if c else f"hdv:{t}" for c, t in zip(self.is_cav[1:], self.vtype[1:])
        )


@runtime_checkable
class Controller(Protocol):
    """One verb per phase: ``reset`` once, ``act`` each step, ``stats`` after ``act``."""

    name: str

    def reset(self, obs: Observation) -> None:
        """Prepare for a run starting at ``obs`` (build caches, offline data)."""

    def act(self, obs: Observation) -> dict[str, float]:
        """Speed command for the coming step for each CAV id [m/s].

        A CAV missing from the dict is left to SUMO's car-following model.
        """

    def stats(self) -> dict[str, float]:
        """Per-step diagnostics of the last ``act``: at least ``encode_ms``,
        ``assemble_ms``, ``solve_ms``, ``total_ms`` (0 where a phase does not exist),
        and optionally ``solver_status`` (str), ``iterations``, ``slack_active``,
        ``solver_failed`` (0/1)."""

    def summary(self) -> dict[str, Any]:
        """Run-level counters merged into metrics.json (e.g. ``solver_failures``)."""


ControllerFactory = Callable[..., Controller]
_REGISTRY: dict[str, ControllerFactory] = {}


def register(name: str) -> Callable[[ControllerFactory], ControllerFactory]:
    """Class decorator: make a controller available as ``controller.type: name``."""

    def deco(factory: ControllerFactory) -> ControllerFactory:
        _REGISTRY[name] = factory
        return factory

    return deco


def available() -> list[str]:
    _load_builtin()
    return sorted(_REGISTRY)


def make_controller(name: str, params: dict[str, Any], scenario: Any) -> Controller:
    """Build the controller ``name`` with its ``params`` for a resolved scenario.

    Factories have the signature ``factory(params: dict, scenario) -> Controller``
    and raise :class:`koopsumo.errors.ConfigError` for a bad parameter.
    """
    from koopsumo.errors import ConfigError

    _load_builtin()
    if name not in _REGISTRY:
        raise ConfigError(
            f"controller.type: unknown controller {name!r}; allowed: {', '.join(sorted(_REGISTRY))}"
        )
    return _REGISTRY[name](params, scenario)


def _load_builtin() -> None:
    """Import the built-in controller modules so they register themselves."""
    import importlib

    for mod in ("none", "basic_mpc", "lti_mpc", "deep_lcc", "adapkooppc"):
        try:
            importlib.import_module(f"koopsumo.control.{mod}")
        except ModuleNotFoundError as exc:  # a controller not written yet
            if exc.name != f"koopsumo.control.{mod}":
                raise


class ZeroTimingMixin:
    """Controllers without phases report zeros in the same units as the others."""

    _last: dict[str, float]

    def stats(self) -> dict[str, float]:
        return dict(getattr(self, "_last", {"encode_ms": 0.0, "assemble_ms": 0.0,
                                            "solve_ms": 0.0, "total_ms": 0.0}))

    def summary(self) -> dict[str, Any]:
        return {}
