"""The one parser of dotted overrides (``--set head.type=brake``, a sweep's ``set``,
``grid`` and ``cases``, training and generator ``--set``).

Rules, the same everywhere:

- a key is segments joined by single dots; each segment a name (letters, digits, ``_``,
  not starting with a digit) or a list index (digits); an empty segment (``head..v0``),
  a leading or trailing dot, spaces: refused;
- a value is YAML (``--set head={type: brake, depth: 20}``); an empty value is ``""``;
- a missing mapping on the way is taken from the schema's defaults where there is one
  (``vtypes.car.T=1.5`` changes only T of the default car), else created empty;
- all ``...type`` keys of one batch are applied first, in their order, then the others
  in theirs: setting ``X.type`` to another type resets block X to ``{type: ...}`` (the
  old keys belonged to the old type), and the other keys of the same batch are laid on
  the new block (``--set head.depth=7 --set head.type=brake`` keeps depth 7).
"""

from __future__ import annotations

import copy
import re
from collections.abc import Iterable, Mapping
from typing import Any

import yaml

from koopsumo.errors import ConfigError

_SEGMENT = re.compile(r"^(?:[A-Za-z_][A-Za-z0-9_-]*|[0-9]+)$")


def parse_key(key: object, where: str = "--set") -> list[str]:
    """``a.b.0.c`` -> ['a', 'b', '0', 'c'], or ConfigError naming the fault."""
    if not isinstance(key, str) or not key:
        raise ConfigError(f"{where} {key!r}: empty key; allowed: a dotted key, e.g. head.type")
    parts = key.strip().split(".")
    bad = next((p for p in parts if not _SEGMENT.match(p)), None)
    if bad is not None:
        what = "an empty part" if bad == "" else f"the part {bad!r}"
        raise ConfigError(
            f"{where} {key!r}: {what} is not a key; allowed: names (letters, digits, '_') joined by "
            "single dots, e.g. head.type or vehicles.order.0.role"
        )
    return parts


def parse_assignment(item: str, where: str = "--set") -> tuple[list[str], Any]:
    """``a.b.c=value`` -> (['a','b','c'], YAML-parsed value)."""
    if "=" not in item:
        raise ConfigError(f"{where} {item!r}: expected key=value, e.g. {where} duration=60")
    key, raw = item.split("=", 1)
    parts = parse_key(key, where)
    try:
        value = yaml.safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError:
        value = raw
    return parts, value


def _default(defaults: Any, path: list[str]) -> Any:
    cur = defaults
    for p in path:
        if isinstance(cur, dict) and p in cur:
            cur = cur[p]
        elif isinstance(cur, list) and p.isdigit() and int(p) < len(cur):
            cur = cur[int(p)]
        else:
            return None
    return copy.deepcopy(cur)


def _child(cur: Any, p: str, path: list[str], defaults: Any, where: str, key: str) -> Any:
    if isinstance(cur, list):
        if not p.isdigit() or int(p) >= len(cur):
            raise ConfigError(
                f"{where} {key!r}: {'.'.join(path)} has {len(cur)} items; allowed: an index 0..{len(cur) - 1}"
            )
        i = int(p)
        if not isinstance(cur[i], (dict, list)):
            cur[i] = {}
        return cur[i]
    nxt = cur.get(p)
    if nxt is None:
        nxt = _default(defaults, path + [p])
        nxt = nxt if isinstance(nxt, (dict, list)) else {}
        cur[p] = nxt
    if not isinstance(nxt, (dict, list)):
        raise ConfigError(
            f"{where} {key!r}: {'.'.join(path + [p])} is {nxt!r}, not a mapping; "
            "allowed: keys that lead through mappings"
        )
    return nxt


def set_path(data: dict, parts: list[str], value: Any, where: str = "--set", defaults: Any = None) -> None:
    """Set ``parts`` in the nested mapping ``data`` to a deep copy of ``value`` (see the
    module doc for missing mappings and ``type`` switches)."""
    key = ".".join(parts)
    cur: Any = data
    for i, p in enumerate(parts[:-1]):
        cur = _child(cur, p, parts[:i], defaults, where, key)
    last = parts[-1]
    if isinstance(cur, list):
        if not last.isdigit() or int(last) >= len(cur):
            raise ConfigError(f"{where} {key!r}: index out of range; allowed: 0..{len(cur) - 1}")
        cur[int(last)] = copy.deepcopy(value)
        return
    if last == "type":
        old = cur.get("type", (_default(defaults, parts[:-1]) or {}).get("type") if parts[:-1] else None)
        if old != value:
            cur.clear()  # switching a polymorphic block ({type: ...}) drops the old type's keys
    cur[last] = copy.deepcopy(value)


def apply_all(data: dict, items: Iterable[tuple[list[str], Any]], where: str = "--set", defaults: Any = None) -> dict:
    """Apply (parts, value) pairs to ``data``: every ``type`` key first, then the rest."""
    items = list(items)
    for parts, value in [it for it in items if it[0][-1] == "type"] + [it for it in items if it[0][-1] != "type"]:
        set_path(data, parts, value, where, defaults)
    return data


def apply_mapping(data: dict, mapping: Mapping[str, Any], where: str, defaults: Any = None) -> dict:
    """Apply a mapping of dotted keys (a sweep's ``set`` or case) to ``data``."""
    return apply_all(data, [(parse_key(k, where), v) for k, v in mapping.items()], where, defaults)
