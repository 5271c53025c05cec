"""Loading a scenario: read the YAML, apply ``--set key=value`` overrides, validate,
run the cross-field checks, and write the resolved scenario back out.

Paths (a trace file, a model) resolve against the YAML file's folder. Every error is a
:class:`koopsumo.errors.ConfigError` whose one-line message names the key, the value
and what is allowed.
"""

from __future__ import annotations

import copy
import functools
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from koopsumo.config.dotted import apply_all, parse_assignment
from koopsumo.config.heads import HEADS
from koopsumo.config.messages import validation_message
from koopsumo.config.scenario import Scenario, platoon_length
from koopsumo.config.sections import GENERATED_ONLY
from koopsumo.config.shipped import resolve_scenario, shipped_scenarios
from koopsumo.errors import ConfigError


# ---- loading -----------------------------------------------------------------------
def parse_override(item: str) -> tuple[list[str], Any]:
    """``a.b.c=value`` -> (['a','b','c'], yaml-parsed value); see :mod:`koopsumo.config.dotted`."""
    return parse_assignment(item, "--set")


@functools.cache
def _defaults() -> dict[str, Any]:
    return Scenario().model_dump(mode="json")


def scenario_defaults() -> dict[str, Any]:
    """The default scenario as a mapping (where a dotted override finds a missing block)."""
    return copy.deepcopy(_defaults())


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """Apply ``key=value`` overrides (the rules of :mod:`koopsumo.config.dotted`)."""
    return apply_all(data, [parse_override(item) for item in overrides], "--set", _defaults())


def format_error(exc: ValidationError) -> str:
    return validation_message(exc, Scenario, tags=HEADS)


def scenario_from_dict(data: Any, base_dir: str | Path = ".") -> Scenario:
    if not isinstance(data, dict):
        raise ConfigError(f"scenario: top level must be a mapping of keys, got {type(data).__name__}")
    try:
        sc = Scenario.model_validate({**data, "base_dir": str(base_dir)})
    except ValidationError as exc:
        raise ConfigError(format_error(exc)) from None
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


#: the largest YAML file read [bytes]: a scenario, sweep or training file is a few kB;
#: parsing tens of MB (e.g. a data table pasted as a list) would take minutes
MAX_YAML_BYTES = 2_000_000


def read_yaml(p: Path, what: str) -> Any:
    """Parse a YAML file; ConfigError ``<what>: ...`` when missing, a folder, larger than
    :data:`MAX_YAML_BYTES`, not valid YAML, or with a key given twice in one mapping."""
    p = Path(p)
    if p.is_dir():
        raise ConfigError(f"{what}: {str(p)!r} is a folder; allowed: a path to a .yaml file")
    if not p.is_file():
        raise ConfigError(f"{what}: {str(p)!r} does not exist; allowed: a path to a .yaml file")
    size = p.stat().st_size
    if size > MAX_YAML_BYTES:
        raise ConfigError(
            f"{what}: {str(p)!r} is {size / 1e6:.1f} MB; allowed: at most {MAX_YAML_BYTES / 1e6:g} MB "
            "(data belongs in a CSV or Parquet file that the YAML names)"
        )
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
    if p.is_dir():
        raise ConfigError(f"scenario file: {str(path)!r} is a folder; allowed: a path to a .yaml file")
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
                what = "is a folder" if sc.resolve_path(p).is_dir() else "does not exist"
                raise ConfigError(
                    f"sumo.{key}: {p!r} {what} (resolved against {sc.base_dir}); allowed: a path to an existing file"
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
