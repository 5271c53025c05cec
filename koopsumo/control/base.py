"""Controller protocol, the per-step observation and the controller registry.

Every controller (``none``, ``basic_mpc``, ``lti_mpc``, ``deep_lcc``, ``adapkooppc``)
sees the same :class:`Observation` and returns speed commands for the CAVs, which the
session passes through the safety filter and applies with ``vehicle.setSpeed``.
"""
from __future__ import annotations

from typing import Any, Callable, Protocol, runtime_checkable

from koopsumo.observation import Observation

__all__ = ["Controller", "Observation", "available", "make_controller", "register"]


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
