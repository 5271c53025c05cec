"""Controllers: the protocol, the registry, settings, the safety filter and one module
or subpackage per controller (``none``, ``basic_mpc``, ``lti_mpc``, ``deep_lcc/``,
``adapkooppc/``)."""

from __future__ import annotations

from koopsumo.control.base import Controller, Observation
from koopsumo.control.registry import available, make_controller, register

__all__ = ["Controller", "Observation", "available", "make_controller", "register"]
