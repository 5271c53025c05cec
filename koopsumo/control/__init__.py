"""Controllers: the protocol, the registry, the QP wrapper and the safety filter."""
from __future__ import annotations

from koopsumo.control.base import Controller, Observation, available, make_controller, register

__all__ = ["Controller", "Observation", "available", "make_controller", "register"]
