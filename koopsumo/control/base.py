"""Controller protocol (the registry is :mod:`koopsumo.control.registry`, re-exported).

Every controller (``none``, ``basic_mpc``, ``lti_mpc``, ``deep_lcc``, ``adapkooppc``)
sees the same :class:`Observation` and returns speed commands for the CAVs, which the
session passes through the safety filter and applies with ``vehicle.setSpeed``.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from koopsumo.control.registry import available, make_controller, register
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


class ZeroTimingMixin:
    """Controllers without phases report zeros in the same units as the others."""

    _last: dict[str, float]

    def stats(self) -> dict[str, float]:
        return dict(getattr(self, "_last", {"encode_ms": 0.0, "assemble_ms": 0.0, "solve_ms": 0.0, "total_ms": 0.0}))

    def summary(self) -> dict[str, Any]:
        return {}
