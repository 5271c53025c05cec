"""Loading a scenario: read the YAML, apply ``--set key=value`` overrides, validate,
run the cross-field checks, and write the resolved scenario back out.

Paths (a trace file, a model) resolve against the YAML file's folder. Every error is a
:class:`koopsumo.errors.ConfigError` whose one-line message names the key, the value
and what is allowed.
"""

from __future__ import annotations

import re
import typing
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from koopsumo.config.heads import HEADS
from koopsumo.config.scenario import Scenario, platoon_length
from koopsumo.config.sections import GENERATED_ONLY
from koopsumo.config.shipped import resolve_scenario, shipped_scenarios
from koopsumo.errors import ConfigError


# ---- loading -----------------------------------------------------------------------
def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """Field names of the sub-model at ``loc`` (for 'unknown key' messages)."""
    cur: Any = model
    for part in loc[:-1]:
        if isinstance(part, int) or cur is None:
            continue
        fields = getattr(cur, "model_fields", {})
        if part not in fields:
            # a discriminated-union tag (e.g. 'brake') or unknown part
            cur = HEADS.get(part)
            continue
        ann = fields[part].annotation
        cur = _first_model(ann)
    return sorted(k for k in getattr(cur, "model_fields", {}) if k != "base_dir")


def _first_model(ann: Any) -> Any:
    if isinstance(ann, type) and issubclass(ann, BaseModel):
        return ann
    for arg in typing.get_args(ann):
        m = _first_model(arg)
        if m is not None:
            return m
    return None


#: pydantic's names of union members in an error location (not scenario keys)
_MEMBER_TAG = re.compile(r"^(float|int|str|bool|none|literal\[.*\]|function-.*|constrained-.*)$")


def _format_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = tuple(
        str(p) if not isinstance(p, int) else p
        for p in err["loc"]
        if isinstance(p, int) or not _MEMBER_TAG.match(str(p))
    )
    key = ".".join(str(p) for p in loc) or "scenario"
    val = err.get("input")
    shown = repr(val) if not isinstance(val, dict) or len(repr(val)) < 80 else "{...}"
    if err["type"] == "finite_number":
        return f"{key}: {shown} must be a finite number"
    if err["type"] == "extra_forbidden":
        allowed = _allowed_keys(Scenario, loc)
        return f"{key}: unknown key; allowed: {', '.join(allowed)}"
    if err["type"] == "missing":
        return f"{key}: required key is missing"
    msg = err["msg"].replace("Value error, ", "")
    if err["type"] == "union_tag_invalid":
        return f"{key}: unknown type {val.get('type')!r}; allowed: {', '.join(HEADS)}"
    return f"{key}: {shown} is not allowed ({msg})"


def parse_override(item: str) -> tuple[list[str], Any]:
    """``a.b.c=value`` -> (['a','b','c'], yaml-parsed value)."""
    if "=" not in item:
        raise ConfigError(f"--set {item!r}: expected key=value, e.g. --set duration=60")
    key, raw = item.split("=", 1)
    parts = [p for p in key.strip().split(".") if p]
    if not parts:
        raise ConfigError(f"--set {item!r}: empty key; expected key=value")
    try:
        value = yaml.safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError:
        value = raw
    return parts, value


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """Apply ``key=value`` overrides in order. Setting ``X.type`` to a new value resets
    block X to ``{type: value}`` first (its old keys belonged to the old type), so
    ``--set head.type=brake --set head.depth=20`` works on a sinusoid scenario."""
    for item in overrides:
        parts, value = parse_override(item)
        cur = data
        for p in parts[:-1]:
            nxt = cur.get(p)
            if not isinstance(nxt, dict):
                nxt = {}
                cur[p] = nxt
            cur = nxt
        if parts[-1] == "type" and isinstance(cur.get("type"), str) and cur["type"] != value:
            # switching a polymorphic block ({type: ...}) drops the old type's keys
            cur.clear()
        cur[parts[-1]] = value
    return data


def scenario_from_dict(data: Any, base_dir: str | Path = ".") -> Scenario:
    if not isinstance(data, dict):
        raise ConfigError(f"scenario: top level must be a mapping of keys, got {type(data).__name__}")
    try:
        sc = Scenario.model_validate({**data, "base_dir": str(base_dir)})
    except ValidationError as exc:
        raise ConfigError(_format_error(exc)) from None
    if sc.initial_speed == "auto":  # the head's own speed at t = 0
        sc.initial_speed = round(float(sc.head.profile(sc).speed(0.0)), 6)
    check_scenario(sc)
    return sc


class _DuplicateKey(yaml.YAMLError):
    pass


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice in one mapping (YAML's last-wins
    would silently drop the first value)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if isinstance(key, (str, int, float, bool)) and key in seen:
                raise _DuplicateKey(
                    f"line {line}: duplicate key {key!r} (first at line {seen[key]}); "
                    "allowed: each key once per mapping"
                )
            seen.setdefault(key, line) if isinstance(key, (str, int, float, bool)) else None
        return super().construct_mapping(node, deep=deep)


def yaml_load(text: str) -> Any:
    """``yaml.safe_load`` that refuses duplicate keys (yaml.YAMLError naming key and line)."""
    return yaml.load(text, Loader=_UniqueKeyLoader)


def read_yaml(p: Path, what: str) -> Any:
    """Parse a YAML file; ConfigError ``<what>: ...`` when missing, a folder, not valid
    YAML, or with a key given twice in one mapping."""
    if p.is_dir():
        raise ConfigError(f"{what}: {str(p)!r} is a folder; allowed: a path to a .yaml file")
    if not p.is_file():
        raise ConfigError(f"{what}: {str(p)!r} does not exist; allowed: a path to a .yaml file")
    try:
        return yaml_load(p.read_text())
    except _DuplicateKey as exc:
        raise ConfigError(f"{what}: {str(p)!r} {exc}") from None
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ConfigError(f"{what}: {str(p)!r} is not valid YAML ({first})") from None


def load_scenario(path: str | Path, overrides: list[str] | None = None) -> Scenario:
    """Read, override and validate a scenario YAML. Raises ConfigError (one line).

    ``path`` may also name a shipped example scenario (``small``, ``large``, ...).
    """
    p = resolve_scenario(path)
    if not p.is_file():
        names = ", ".join(n for n in shipped_scenarios() if "/" not in n)
        raise ConfigError(
            f"scenario file: {str(path)!r} does not exist; allowed: a path to a .yaml file "
            f"or a shipped scenario name ({names})"
        )
    data = read_yaml(p, "scenario file")
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"scenario: top level must be a mapping of keys, got {type(data).__name__}")
    data = apply_overrides(data, list(overrides or []))
    return scenario_from_dict(data, base_dir=p.resolve().parent)


def check_scenario(sc: Scenario) -> None:
    """Cross-field checks that the schema alone cannot express."""
    if sc.sumo is not None:
        _check_sumo(sc)
        return
    if sc.vehicles is None:
        raise ConfigError(
            "vehicles: required key is missing; allowed: a vehicles section, or a sumo section "
            "for your own SUMO network"
        )
    v = sc.vehicles
    if v.count is not None and v.deployed is not None:
        m = int(round(v.penetration * v.count))
        if v.deployed > m:
            raise ConfigError(f"vehicles.deployed: {v.deployed} exceeds the {m} CAVs; allowed: 0..{m}")
    sc.head.check(sc)  # e.g. a trace file that is malformed
    need = platoon_length(sc)
    if sc.road.length != "auto" and need + 50.0 > float(sc.road.length):
        raise ConfigError(
            f"road.length: {sc.road.length} is shorter than the platoon ({need:.0f} m + 50 m margin); "
            f"allowed: > {need + 50:.0f} or 'auto'"
        )
    if sc.dt > sc.duration:
        raise ConfigError(f"dt: {sc.dt} is longer than duration {sc.duration}; allowed: dt < duration")


def _check_sumo(sc: Scenario) -> None:
    """A ``sumo`` scenario: no generated-road keys, input files exist."""
    clash = [k for k in GENERATED_ONLY if k in sc.model_fields_set]
    if clash:
        raise ConfigError(
            f"{clash[0]}: not allowed together with 'sumo' (your own network); "
            f"allowed: remove {clash[0]!r} or the sumo section"
        )
    s = sc.sumo
    assert s is not None, "_check_sumo runs for a scenario with a 'sumo' section"
    if s.config is not None and s.net is not None:
        raise ConfigError("sumo.net: not allowed together with sumo.config; allowed: config, or net + routes")
    for key, paths in (
        ("config", [s.config] if s.config else []),
        ("net", [s.net] if s.net else []),
        ("routes", s.routes),
        ("additional", s.additional),
    ):
        for p in paths:
            if not sc.resolve_path(p).is_file():
                raise ConfigError(
                    f"sumo.{key}: {p!r} does not exist (resolved against {sc.base_dir}); "
                    "allowed: a path to an existing file"
                )
    if sc.dt > sc.duration:
        raise ConfigError(f"dt: {sc.dt} is longer than duration {sc.duration}; allowed: dt < duration")


def resolved_dict(sc: Scenario) -> dict:
    """The scenario with every default filled in (for scenario.resolved.yaml)."""
    d = sc.model_dump(mode="json")
    if sc.sumo is not None:  # own network: absolute input paths, no generated-road keys
        for k in GENERATED_ONLY:
            d.pop(k, None)
        for key in ("config", "net"):
            if d["sumo"][key]:
                d["sumo"][key] = str(sc.resolve_path(d["sumo"][key]).resolve())
        for key in ("routes", "additional"):
            d["sumo"][key] = [str(sc.resolve_path(p).resolve()) for p in d["sumo"][key]]
        return d
    d.pop("sumo", None)
    # the arrangement written out explicitly, so the file re-runs the same platoon
    order = []
    for r in sc.platoon():
        item: dict[str, Any] = {"type": r.type, "role": r.role}
        if r.custom:
            item["idm"] = r.idm.model_dump()
        order.append(item)
    d["vehicles"] = {"order": order}
    d["road"]["length"] = round(sc.road_length(), 1)
    return d
