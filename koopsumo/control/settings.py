"""One settings mechanism for every controller: a pydantic model declared on the
controller class (``Settings: ClassVar[type[ControllerSettings]]``), validated where the
controller is made (:func:`parse_settings`, called by the controllers' constructors).

Settings are nested: a controller's keys come in groups (``weights``, ``bounds``,
``envelope``, ``reference``, ``solver``, ...; :mod:`koopsumo.control.setting_groups`), each
a typed model that is passed as it is to the code that uses it. Errors are one line
(:class:`~koopsumo.errors.ConfigError`) naming the dotted key (``controller.params.
weights.r_u``), the value and what is allowed; an unknown key names every allowed key of
its group. A flat key of 0.5 (``q_cav_v``, ``slack_weight``, ...) still works: it is moved
to its new place (``LEGACY``) with a one-line deprecation warning naming the new key.
"""

from __future__ import annotations

import copy
import logging
from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError, model_validator

from koopsumo.config.messages import allowed_words
from koopsumo.errors import ConfigError

__all__ = ["ControllerSettings", "PresetSettings", "check_order", "deep_merge", "parse_settings"]

log = logging.getLogger("koopsumo")


class ControllerSettings(BaseModel):
    """Base of every controller's settings and of their groups: strict types, unknown
    keys refused, frozen."""

    model_config = ConfigDict(extra="forbid", strict=True, validate_default=True, frozen=True, allow_inf_nan=False)

    #: flat keys of 0.5 -> their dotted place now (moved with a deprecation warning)
    LEGACY: ClassVar[dict[str, str]] = {}


S = TypeVar("S", bound=BaseModel)

#: deprecation lines already written in this process (one per controller and key)
_WARNED: set[tuple[str, str]] = set()


def _allowed(errors: Sequence[Mapping[str, Any]]) -> str:
    """'allowed: ...' text from the pydantic errors of one field (the one translator's words)."""
    return allowed_words(errors)


def deep_merge(base: Mapping[str, Any], top: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` with ``top`` laid over it, mappings merged key by key (copies)."""
    out = copy.deepcopy(dict(base))
    for key, val in top.items():
        if isinstance(val, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = deep_merge(out[key], val)
        else:
            out[key] = copy.deepcopy(val)
    return out


def _group(model: type[BaseModel], key: str) -> type[BaseModel] | None:
    """The settings model of field ``key`` of ``model`` when it is a group, else None."""
    field = model.model_fields.get(key)
    ann = field.annotation if field is not None else None
    return ann if isinstance(ann, type) and issubclass(ann, BaseModel) else None


def _translate_legacy(model: type[BaseModel], name: str, data: dict[str, Any]) -> dict[str, Any]:
    """Move the flat keys of 0.5 (``model.LEGACY``) to their groups; one warning each."""
    legacy: Mapping[str, str] = getattr(model, "LEGACY", {})
    for old in [k for k in data if k in legacy]:
        if _group(model, old) is not None and isinstance(data[old], Mapping):
            continue  # the group of the same name (``solver: {...}``), not the old key
        new, value = legacy[old], data.pop(old)
        parts = new.split(".")
        cur = data
        for p in parts[:-1]:
            nxt = cur.setdefault(p, {})
            if not isinstance(nxt, dict):
                raise ConfigError(f"controller.params.{p}: {nxt!r} is not allowed for {name!r}; allowed: a mapping")
            cur = nxt
        if parts[-1] in cur:
            raise ConfigError(
                f"controller.params.{old}: given twice (also as {new}); allowed: controller.params.{new} only"
            )
        cur[parts[-1]] = value
        if (name, old) not in _WARNED:
            _WARNED.add((name, old))
            log.warning(
                "warning: controller.params.%s is deprecated (0.6); use controller.params.%s (CHANGELOG)", old, new
            )
    return data


def _check_keys(model: type[BaseModel], name: str, data: Mapping[str, Any], where: str) -> None:
    """ConfigError for the first unknown key (or a group that is no mapping), nested."""
    unknown = sorted(set(data) - set(model.model_fields))
    if unknown and not model.model_fields:
        raise ConfigError(f"{where}{unknown[0]}: unknown key; {name!r} takes no parameters; allowed: {{}}")
    if unknown:
        raise ConfigError(
            f"{where}{unknown[0]}: unknown key for {name!r}; "
            f"allowed: {', '.join(sorted(model.model_fields)) or '(none)'}"
        )
    for key, val in data.items():
        sub = _group(model, key)
        if sub is None:
            continue
        if not isinstance(val, Mapping):
            raise ConfigError(
                f"{where}{key}: {val!r} is not allowed for {name!r}; "
                f"allowed: a mapping of {', '.join(sorted(sub.model_fields))}"
            )
        _check_keys(sub, name, val, f"{where}{key}.")


def _floats(model: type[BaseModel], data: dict[str, Any]) -> None:
    """Strict mode refuses an int for a float: allow it (YAML writes 10 for 10.0), never a bool."""
    for key, val in data.items():
        sub = _group(model, key)
        if sub is not None and isinstance(val, dict):
            _floats(sub, val)
            continue
        ann = model.model_fields[key].annotation
        if isinstance(val, int) and not isinstance(val, bool) and _wants_float(ann):
            data[key] = float(val)


def _value_at(data: Mapping[str, Any], path: Sequence[str]) -> Any:
    cur: Any = data
    for p in path:
        cur = cur.get(p) if isinstance(cur, Mapping) else None
    return cur


def _field_path(model: type[BaseModel], loc: Sequence[Any]) -> list[str]:
    """The keys of an error location (pydantic's union-member tags dropped)."""
    out: list[str] = []
    cur: type[BaseModel] | None = model
    for part in loc:
        if cur is None or str(part) not in cur.model_fields:
            break
        out.append(str(part))
        cur = _group(cur, str(part))
    return out


def parse_settings(model: type[S], name: str, params: Mapping[str, Any] | BaseModel | None) -> S:
    """Validate ``params`` against ``model`` (the controller ``name``'s settings).

    Accepts an instance of ``model`` as is. Ints are accepted where floats are
    expected (YAML writes ``10`` for ``10.0``); bools are never numbers. Flat keys of
    0.5 are moved to their groups with a deprecation warning (``model.LEGACY``).
    """
    if isinstance(params, model):
        return params
    data = _translate_legacy(model, name, copy.deepcopy(dict(params or {})))
    _check_keys(model, name, data, "controller.params.")
    _floats(model, data)
    try:
        return model(**data)
    except ValidationError as exc:
        errs = exc.errors()
        path = _field_path(model, errs[0].get("loc") or ())
        if not path or (_group(model, path[-1]) is not None and len(path) == 1):
            where = f"controller.params{'.' + path[0] if path else ''}"
            raise ConfigError(f"{where}: {_allowed(errs[:1])} (controller {name!r})") from None
        same = [e for e in errs if _field_path(model, e.get("loc") or ()) == path]
        raise ConfigError(
            f"controller.params.{'.'.join(path)}: {_value_at(data, path)!r} is not allowed for {name!r}; "
            f"allowed: {_allowed(same)}"
        ) from None


def _wants_float(ann: Any) -> bool:
    if ann is float:
        return True
    args = getattr(ann, "__args__", ())
    return float in args and int not in args


def check_order(name: str, s: BaseModel, *pairs: tuple[str, str]) -> None:
    """ConfigError unless ``s.lo < s.hi`` for every (lo, hi) pair of (dotted) field names."""
    for lo, hi in pairs:
        a, b = _attr(s, lo), _attr(s, hi)
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not a < b:
            raise ConfigError(f"controller.params.{lo}: {a!r} is not allowed for {name!r}; allowed: < {hi} ({b!r})")


def _attr(s: Any, dotted: str) -> Any:
    for part in dotted.split("."):
        s = getattr(s, part)
    return s


class PresetSettings(ControllerSettings):
    """Settings with named presets: ``preset: <name>`` fills every key the user did not
    give from ``PRESETS[name]`` (``default`` when absent), group by group."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {"default": {}}

    @model_validator(mode="before")
    @classmethod
    def _fill_preset(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        name = data.get("preset", "default")
        if name not in cls.PRESETS:
            raise ValueError(f"preset {name!r}: allowed: {', '.join(cls.PRESETS)}")
        return deep_merge(cls.PRESETS[name], data)
