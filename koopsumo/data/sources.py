"""Load events from a configured source (registry, not an if/elif chain)."""
from __future__ import annotations

from typing import Callable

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


SOURCES: dict[str, Callable[[str | list[str]], pd.DataFrame]] = {
    "sumo": _events, "events": _events, "highd": _highd, "field": _field,
}


def load_events(kind: str, path: str | list[str]) -> pd.DataFrame:
    """Events of a data source ``kind`` (sumo, events, highd, field) at ``path``."""
    if kind not in SOURCES:
        raise ConfigError(f"data.type {kind!r} unknown; allowed: {', '.join(SOURCES)}")
    return SOURCES[kind](path)
