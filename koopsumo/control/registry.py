"""Controller registry: names -> ``"module:Class"`` strings, imported when first made.

``controller.type`` in a scenario is a built-in name (:data:`BUILTIN`), a name
registered at run time with :func:`register`, or ``package.module:ClassName`` of your
own class (importable from the run's Python path). A controller class takes
``(params, scenario)``; a class that declares ``Settings`` (a
:class:`~koopsumo.control.settings.ControllerSettings` subclass) gets its params
validated against it, unknown keys refused. Adding a built-in controller: one module
(or package) in koopsumo/control with ``CONTROLLER = "ClassName"``, plus its test; the
contract test (tests/test_controller_contract.py) runs over every name in
:func:`available`.
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from koopsumo.errors import ConfigError

__all__ = ["BUILTIN", "available", "make_controller", "register", "resolve"]

#: the marker a built-in controller module (or package ``__init__``) of koopsumo.control
#: carries: ``CONTROLLER = "ClassName"`` (a class of that module) or
#: ``CONTROLLER = "submodule:ClassName"`` (in a package); the module's name is the
#: controller's name. Read from the source text, so listing the names imports nothing.
MARKER = "CONTROLLER"


def _marker(path: Path) -> str | None:
    try:
        tree = ast.parse(path.read_text())
    except (OSError, SyntaxError):
        return None
    for node in tree.body:
        if (
            isinstance(node, ast.Assign)
            and len(node.targets) == 1
            and isinstance(node.targets[0], ast.Name)
            and node.targets[0].id == MARKER
            and isinstance(node.value, ast.Constant)
            and isinstance(node.value.value, str)
        ):
            return node.value.value
    return None


def _discover() -> dict[str, str]:
    """name -> "module:Class" of every koopsumo.control module or package with the marker."""
    root = Path(__file__).resolve().parent
    out: dict[str, str] = {}
    for info in sorted(pkgutil.iter_modules([str(root)]), key=lambda m: m.name):
        path = root / info.name / "__init__.py" if info.ispkg else root / f"{info.name}.py"
        target = _marker(path)
        if target is None:
            continue
        mod = f"{__package__}.{info.name}"
        if ":" in target:
            sub, _, cls = target.partition(":")
            out[info.name] = f"{mod}.{sub}:{cls}"
        else:
            out[info.name] = f"{mod}:{target}"
    return out


#: built-in controllers (discovered by their marker), imported lazily
BUILTIN: dict[str, str] = _discover()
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
        raise ConfigError(
            f"controller.type: unknown controller {name!r}; allowed: "
            f"{', '.join(available())} or package.module:ClassName"
        )
    mod_name, _, attr = target.partition(":")
    try:
        mod = importlib.import_module(mod_name)
    except ImportError as exc:
        raise ConfigError(
            f"controller.type: {name!r}: cannot import {mod_name!r} ({exc}); "
            "allowed: an importable package.module:ClassName"
        ) from None
    except (Exception, SystemExit) as exc:  # a SyntaxError in it, or its own code raising on import
        raise ConfigError(
            f"controller.type: {name!r}: importing {mod_name!r} failed: {_one_line(exc)}; "
            "allowed: a module that imports without error"
        ) from None
    obj: object = getattr(mod, attr, None)
    if obj is None or not callable(obj):
        raise ConfigError(
            f"controller.type: {name!r}: {mod_name!r} has no class {attr!r}; "
            "allowed: an importable package.module:ClassName"
        )
    return obj


#: what the runner calls on every controller (:class:`koopsumo.control.base.Controller`)
REQUIRED = ("reset", "act", "stats", "summary")


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, SyntaxError):
        return f"SyntaxError: {exc.msg} ({exc.filename}, line {exc.lineno})"[:300]
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"[:300]


def make_controller(name: str, params: dict[str, Any] | None, scenario: Any) -> Any:
    """Build controller ``name`` for a resolved scenario; ConfigError for a bad name or
    parameter (the controller validates its own ``Settings``).

    A ``module:Class`` or registered controller that raises while it is made (also
    ``SystemExit``), or that lacks one of :data:`REQUIRED`, is a ConfigError (one line,
    nothing written); a built-in one's own errors pass as they are."""
    factory = resolve(name)
    if name in BUILTIN:
        return factory(dict(params or {}), scenario)
    try:
        ctrl = factory(dict(params or {}), scenario)
    except ConfigError:
        raise
    except (Exception, SystemExit) as exc:
        raise ConfigError(f"controller.type: {name!r}: making the controller failed: {_one_line(exc)}") from None
    missing = [m for m in REQUIRED if not callable(getattr(ctrl, m, None))]
    if missing:
        raise ConfigError(
            f"controller.type: {name!r} has no {missing[0]}(); allowed: a class with "
            f"{', '.join(REQUIRED)} (koopsumo.control.base.ZeroTimingMixin gives stats and summary)"
        )
    return ctrl
