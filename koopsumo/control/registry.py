"""Controller registry: names -> ``"module:Class"`` strings, imported when first made.

``controller.type`` in a scenario is a built-in name (:data:`BUILTIN`), a name
registered at run time with :func:`register`, or ``package.module:ClassName`` of your
own class (importable from the run's Python path). A controller class takes
``(params, scenario)``; a class that declares ``Settings`` (a
:class:`~koopsumo.control.settings.ControllerSettings` subclass) gets its params
validated against it, unknown keys refused. Adding a built-in controller: its module
plus one line here; the contract test (tests/test_controller_contract.py) runs over
every name in :func:`available`.
"""
from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from koopsumo.errors import ConfigError

__all__ = ["BUILTIN", "available", "make_controller", "register", "resolve"]

#: built-in controllers, imported lazily
BUILTIN: dict[str, str] = {
    "none": "koopsumo.control.none:NoControl",
    "basic_mpc": "koopsumo.control.basic_mpc:BasicMpc",
    "lti_mpc": "koopsumo.control.lti_mpc:LtiMpc",
    "deep_lcc": "koopsumo.control.deep_lcc.controller:DeepLcc",
    "adapkooppc": "koopsumo.control.adapkooppc.controller:AdapKoopPC",
}
_RUNTIME: dict[str, Callable[..., Any]] = {}


def register(name: str) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorator: make a class (or factory ``(params, scenario) -> controller``)
    available as ``controller.type: name`` in this process."""

    def deco(factory: Callable[..., Any]) -> Callable[..., Any]:
        _RUNTIME[name] = factory
        return factory

    return deco


def available() -> list[str]:
    """Names a scenario may use (besides ``module:Class``)."""
    return sorted(set(BUILTIN) | set(_RUNTIME))


def resolve(name: str) -> Callable[..., Any]:
    """The class or factory behind ``name`` (built-in, registered or ``module:Class``)."""
    if name in _RUNTIME:
        return _RUNTIME[name]
    target = BUILTIN.get(name, name)
    if ":" not in target:
        raise ConfigError(f"controller.type: unknown controller {name!r}; allowed: "
                          f"{', '.join(available())} or package.module:ClassName")
    mod_name, _, attr = target.partition(":")
    try:
        mod = importlib.import_module(mod_name)
    except ImportError as exc:
        raise ConfigError(f"controller.type: {name!r}: cannot import {mod_name!r} ({exc}); "
                          "allowed: an importable package.module:ClassName") from None
    obj: object = getattr(mod, attr, None)
    if obj is None or not callable(obj):
        raise ConfigError(f"controller.type: {name!r}: {mod_name!r} has no class {attr!r}; "
                          "allowed: an importable package.module:ClassName")
    return obj


def make_controller(name: str, params: dict[str, Any] | None, scenario: Any) -> Any:
    """Build controller ``name`` for a resolved scenario; ConfigError for a bad name or
    parameter (the controller validates its own ``Settings``)."""
    return resolve(name)(dict(params or {}), scenario)
