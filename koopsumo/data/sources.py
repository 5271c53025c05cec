"""Load events from a configured source (registry, not an if/elif chain)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pandas as pd

from koopsumo.data.events import read_events
from koopsumo.errors import ConfigError


def _field(path: str | list[str]) -> pd.DataFrame:
    from koopsumo.data.field import read_field_csv

    return read_field_csv(path)


def _highd(path: str | list[str]) -> pd.DataFrame:
    from koopsumo.data.highd import read_highd

    if isinstance(path, list):
        return pd.concat([read_highd(p) for p in path], ignore_index=True)
    return read_highd(path)


def _events(path: str | list[str]) -> pd.DataFrame:
    if isinstance(path, list):
        return pd.concat([read_events(p) for p in path], ignore_index=True)
    return read_events(path)


def _mix(path: str | list[str]) -> pd.DataFrame:
    """Several sources in one table: each item ``TYPE:PATH`` (PATH as for that TYPE, a
    field list separated by commas). Readers' reports and groups are kept per item."""
    items = path if isinstance(path, list) else [path]
    frames: list[pd.DataFrame] = []
    groups: dict[str, Any] = {}
    reports: dict[str, Any] = {}
    for item in items:
        kind, sep, raw = str(item).partition(":")
        if not sep or kind == "mix" or kind not in SOURCES:
            raise ConfigError(
                f"data.path item {item!r}: expected TYPE:PATH with TYPE one of "
                f"{', '.join(k for k in SOURCES if k != 'mix')}"
            )
        parts = raw.split(",")
        ev = SOURCES[kind](parts[0] if len(parts) == 1 else parts)
        groups.update(ev.attrs.get("groups") or {})
        reports[str(item)] = ev.attrs.get("report")
        frames.append(ev)
    out = pd.concat(frames, ignore_index=True)
    if out["event_id"].nunique() != sum(f["event_id"].nunique() for f in frames):
        raise ConfigError("data.path: two items give events with the same event_id; give each data set once")
    out.attrs = {"groups": groups, "report": reports}
    return out


SOURCES: dict[str, Callable[[str | list[str]], pd.DataFrame]] = {
    "sumo": _events,
    "events": _events,
    "highd": _highd,
    "field": _field,
    "mix": _mix,
}


def load_events(kind: str, path: str | list[str]) -> pd.DataFrame:
    """Events of a data source ``kind`` (sumo, events, highd, field, mix) at ``path``."""
    if kind not in SOURCES:
        raise ConfigError(f"data.type {kind!r} unknown; allowed: {', '.join(SOURCES)}")
    return SOURCES[kind](path)
