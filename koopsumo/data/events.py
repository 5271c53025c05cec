"""One car-following event format shared by every data source.

An *event* is one contiguous stretch in which one follower drives behind the same
leader in the same lane, sampled on a uniform grid of ``dt`` (0.12 s by default).
Events are held in one long pandas DataFrame, one row per step:

==============  =======  ===========================================================
column          unit     meaning
==============  =======  ===========================================================
event_id        -        string, unique per event (source prefix + ids)
t               s        time since the start of the event, k * dt
v               m/s      follower speed
a               m/s^2    follower acceleration
h               m        bumper-to-bumper gap to the leader
v_leader        m/s      leader speed
length          m        follower length
leader_length   m        leader length
vtype           -        follower class, "car" or "truck"
leader_vtype    -        leader class, "car" or "truck"
==============  =======  ===========================================================

Rows of one event are consecutive and sorted by ``t``. Helpers here validate the
format, resample irregular or faster series onto the ``dt`` grid, and split events
at invalid samples.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from koopsumo import DT
from koopsumo.errors import DataError

EVENT_COLUMNS: tuple[str, ...] = (
    "event_id",
    "t",
    "v",
    "a",
    "h",
    "v_leader",
    "length",
    "leader_length",
    "vtype",
    "leader_vtype",
)
NUMERIC_COLUMNS: tuple[str, ...] = ("t", "v", "a", "h", "v_leader", "length", "leader_length")
#: default length of a car when a source gives none [m] (a typical mid-size car)
DEFAULT_CAR_LENGTH_M = 4.6
#: default length of a truck when a source gives none [m]
DEFAULT_TRUCK_LENGTH_M = 12.0


def validate_events(df: pd.DataFrame, where: str = "events") -> pd.DataFrame:
    """Check the event format; return ``df`` with columns in canonical order.

    Raises:
        DataError: a column is missing, a numeric column holds NaN/inf, or ``t`` is
            not increasing inside an event.
    """
    missing = [c for c in EVENT_COLUMNS if c not in df.columns]
    if missing:
        raise DataError(f"{where}: missing columns {missing}; required: {list(EVENT_COLUMNS)}")
    out = df.loc[:, list(EVENT_COLUMNS)].copy()
    out["event_id"] = out["event_id"].astype(str)
    for c in NUMERIC_COLUMNS:
        vals = pd.to_numeric(out[c], errors="coerce").to_numpy(dtype=np.float64)
        if not np.all(np.isfinite(vals)):
            raise DataError(f"{where}: column {c!r} has NaN or non-numeric values; all must be finite")
        out[c] = vals
    if len(out):
        same = out["event_id"].to_numpy()[1:] == out["event_id"].to_numpy()[:-1]
        dt_ok = np.diff(out["t"].to_numpy()) > 0
        if np.any(same & ~dt_ok):
            raise DataError(f"{where}: t must increase strictly inside each event")
    return out.reset_index(drop=True)


def event_lengths(df: pd.DataFrame) -> pd.Series:
    """Number of steps per event, indexed by event_id (order of first appearance)."""
    return df.groupby("event_id", sort=False).size()


def resample_series(
    t: np.ndarray, values: dict[str, np.ndarray], dt: float = DT
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Linearly interpolate series onto ``t0 + k * dt`` inside ``[t[0], t[-1]]``.

    Args:
        t: shape (n,), increasing sample times [s].
        values: name -> shape (n,) series.
        dt: target step [s].
    Returns:
        (t_new shifted to start at 0, shape (m,), dict of shape (m,) series).
    """
    n = int(np.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    grid = t[0] + dt * np.arange(n)
    return grid - t[0], {k: np.interp(grid, t, v) for k, v in values.items()}


def contiguous_runs(mask: np.ndarray, min_len: int) -> list[tuple[int, int]]:
    """Half-open index ranges [i, j) where ``mask`` is True for >= ``min_len`` samples."""
    runs: list[tuple[int, int]] = []
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    edges = np.flatnonzero(np.diff(m.astype(np.int8)))
    for i, j in zip(edges[::2], edges[1::2], strict=False):
        if j - i >= min_len:
            runs.append((int(i), int(j)))
    return runs


def acceleration_from_speed(v: np.ndarray, dt: float) -> np.ndarray:
    """Central finite differences of speed [m/s^2], one-sided at the ends."""
    if len(v) < 2:
        return np.zeros_like(v)
    return np.gradient(v, dt)


def read_events(path: str | Path) -> pd.DataFrame:
    """Read an events table from ``.parquet`` or ``.csv`` and validate it."""
    p = Path(path)
    if not p.is_file():
        raise DataError(f"events file {p} not found")
    try:
        df = pd.read_parquet(p) if p.suffix == ".parquet" else pd.read_csv(p)
    except (OSError, ValueError) as exc:
        raise DataError(f"events file {p} cannot be read: {exc}") from exc
    return validate_events(df, where=str(p))


def write_events(df: pd.DataFrame, path: str | Path) -> None:
    """Write validated events to parquet (or csv by suffix), via a temporary name."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(p.name + ".tmp")
    out = validate_events(df)
    if p.suffix == ".parquet":
        out.to_parquet(tmp, index=False)
    else:
        out.to_csv(tmp, index=False)
    tmp.replace(p)


def summarize_events(df: pd.DataFrame, dt: float = DT) -> dict[str, float]:
    """Counts and ranges for a data card: events, steps, hours, speed and gap ranges."""
    n_ev = int(df["event_id"].nunique())
    return {
        "events": n_ev,
        "steps": len(df),
        "hours": float(len(df) * dt / 3600.0),
        "v_mean": float(df["v"].mean()) if len(df) else float("nan"),
        "h_mean": float(df["h"].mean()) if len(df) else float("nan"),
        "truck_share": float((df["vtype"] == "truck").mean()) if len(df) else 0.0,
    }
