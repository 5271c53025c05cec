"""Reader for field car-following CSVs in the shared ``realdata`` format (OpenACC).

Format (one row per 10 Hz sample): ``pair_id, t, follower_speed, follower_accel, gap,
leader_speed, follower_length, leader_length`` (s, m/s, m/s^2, m, m/s, m, m).

Cleaning, in this order (choices stated so that results can be reproduced):

1. A pair with any negative gap is dropped whole: in OpenACC ZalaZONE these are the
   segments next to GNSS drop-outs (the README lists six), where the gap is broken.
2. Samples are invalid where a value is missing, the gap is <= 0.5 m, or where the
   time step jumps (> 1.5 x the median step: a drop-out); the series is split there.
3. Real following only: gap < ``max_gap_m`` (80 m) and time gap
   ``gap / max(v, 2.5 m/s) < max_time_gap_s`` (4 s). The 2.5 m/s floor keeps
   standstill queues (gap < 10 m) instead of dividing by zero.
4. Contiguous valid runs of at least ``min_duration_s`` (10 s) are resampled from
   10 Hz to ``dt`` = 0.12 s by linear interpolation (speeds, gap, acceleration).
5. Missing lengths are filled with 4.6 m (a car; OpenACC gives none), class "car".

What was kept and dropped (rows per reason, pieces) goes to ``events.attrs["report"]``;
which pieces belong together (one pair, or pairs that share a vehicle) goes to
``events.attrs["groups"]`` (:mod:`koopsumo.data.groups`), so that splits keep them in
one split.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from koopsumo import DT
from koopsumo.data.events import DEFAULT_CAR_LENGTH_M, contiguous_runs, resample_series, validate_events
from koopsumo.data.groups import field_groups
from koopsumo.errors import DataError

FIELD_COLUMNS = (
    "pair_id",
    "t",
    "follower_speed",
    "follower_accel",
    "gap",
    "leader_speed",
    "follower_length",
    "leader_length",
)
#: why a source row is dropped (keys of the report), checked in this order
DROP_REASONS = ("pair_has_negative_gap", "missing_value", "gap_le_0.5m", "not_following", "run_too_short")


def _csv_files(path: Path) -> list[Path]:
    if path.is_dir():
        files = sorted(p for p in path.glob("*.csv") if p.name != "pairs_index.csv")
        if not files:
            raise DataError(f"field data: no data CSV in folder {path}")
        return files
    if not path.is_file():
        raise DataError(f"field data: {path} not found (give a CSV file or a folder of them)")
    return [path]


def read_field_csv(
    path: str | Path | list[str] | list[Path] | list[str | Path],
    dt: float = DT,
    max_gap_m: float = 80.0,
    max_time_gap_s: float = 4.0,
    min_duration_s: float = 10.0,
    default_length_m: float = DEFAULT_CAR_LENGTH_M,
    max_rows: int | None = None,
) -> pd.DataFrame:
    """Read one or more field CSVs (or folders) into the event format.

    Args:
        path: CSV file, folder of CSVs, or a list of them.
        dt: output step [s]. max_gap_m, max_time_gap_s: real-following filter.
        min_duration_s: shortest event kept [s]. default_length_m: fill for lengths [m].
        max_rows: read only the first rows of each file (tests).
    Returns:
        events DataFrame (see :mod:`koopsumo.data.events`), event_id ``field:<pair>:<k>``.
    """
    paths = path if isinstance(path, list) else [path]
    frames, index_files = [], []
    for p in paths:
        files = _csv_files(Path(p))
        index_files += [f.parent / "pairs_index.csv" for f in files if (f.parent / "pairs_index.csv").is_file()]
        for f in files:
            try:
                df = pd.read_csv(f, nrows=max_rows, dtype={"pair_id": str})
            except (OSError, ValueError, pd.errors.ParserError) as exc:
                raise DataError(f"field data: {f} cannot be read as CSV ({exc})") from exc
            missing = [c for c in FIELD_COLUMNS if c not in df.columns]
            if missing:
                raise DataError(f"field data: {f} lacks columns {missing}; required: {list(FIELD_COLUMNS)}")
            frames.append(df)
    raw = pd.concat(frames, ignore_index=True)
    report = {
        "rows_read": len(raw),
        "pairs_read": int(raw["pair_id"].nunique()),
        "rows_dropped": {r: 0 for r in DROP_REASONS},
        "rows_kept": 0,
        "pieces_kept": 0,
    }
    out = []
    for pid, g in raw.groupby("pair_id", sort=False):
        out += _pair_events(str(pid), g, dt, max_gap_m, max_time_gap_s, min_duration_s, default_length_m, report)
    report["pairs_kept"] = len({e["event_id"].iloc[0].rsplit(":", 1)[0] for e in out})
    if not out:
        cols = ["event_id", "t", "v", "a", "h", "v_leader", "length", "leader_length", "vtype", "leader_vtype"]
        ev = pd.DataFrame(
            {c: pd.Series(dtype=object if c in ("event_id", "vtype", "leader_vtype") else float) for c in cols}
        )
    else:
        ev = validate_events(pd.concat(out, ignore_index=True), where="field data")
    ev.attrs["report"] = report
    ev.attrs["groups"] = field_groups(list(pd.unique(ev["event_id"])), index_files)
    return ev


def _pair_events(
    pid: str,
    g: pd.DataFrame,
    dt: float,
    max_gap_m: float,
    max_time_gap_s: float,
    min_duration_s: float,
    default_length_m: float,
    report: dict,
) -> list[pd.DataFrame]:
    g = g.sort_values("t")
    num = {c: pd.to_numeric(g[c], errors="coerce").to_numpy(np.float64) for c in FIELD_COLUMNS if c != "pair_id"}
    drop = report["rows_dropped"]
    t = num["t"]
    if np.any(num["gap"] < 0) or len(t) < 3:
        drop["pair_has_negative_gap" if np.any(num["gap"] < 0) else "run_too_short"] += len(t)
        return []
    step = float(np.nanmedian(np.diff(t)))
    ok = np.all(
        np.isfinite(np.stack([num[c] for c in ("t", "follower_speed", "follower_accel", "gap", "leader_speed")])),
        axis=0,
    )
    drop["missing_value"] += int((~ok).sum())
    v, h = num["follower_speed"], num["gap"]
    with np.errstate(invalid="ignore"):
        close = ok & ~(h > 0.5)
        far = ok & ~close & ~((h < max_gap_m) & (h / np.maximum(v, 2.5) < max_time_gap_s))
    drop["gap_le_0.5m"] += int(close.sum())
    drop["not_following"] += int(far.sum())
    ok &= ~close & ~far
    # a time jump splits the series: mark the sample after the jump as a run start
    jump = np.concatenate([[False], np.diff(t) > 1.5 * step])
    seg_id = np.cumsum(jump)
    events: list[pd.DataFrame] = []
    kept = 0
    for sid in np.unique(seg_id):
        idx = np.flatnonzero(seg_id == sid)
        for i, j in contiguous_runs(ok[idx], max(2, int(np.ceil(min_duration_s / step)))):
            kept += j - i
            events.append(_piece(f"field:{pid}:{len(events)}", num, idx[i:j], dt, default_length_m))
    drop["run_too_short"] += int(ok.sum()) - kept
    report["rows_kept"] += kept
    report["pieces_kept"] += len(events)
    return events


def _piece(
    event_id: str, num: dict[str, np.ndarray], sel: np.ndarray, dt: float, default_length_m: float
) -> pd.DataFrame:
    """One kept run (rows ``sel`` of a pair's columns ``num``) resampled to ``dt`` as an event."""
    tt, vals = resample_series(
        num["t"][sel],
        {
            "v": num["follower_speed"][sel],
            "a": num["follower_accel"][sel],
            "h": num["gap"][sel],
            "v_leader": num["leader_speed"][sel],
        },
        dt,
    )
    n = len(tt)
    return pd.DataFrame(
        {
            "event_id": event_id,
            "t": tt,
            **vals,
            "length": np.full(n, _fill_length(num["follower_length"][sel], default_length_m)),
            "leader_length": np.full(n, _fill_length(num["leader_length"][sel], default_length_m)),
            "vtype": "car",
            "leader_vtype": "car",
        }
    )


def _fill_length(x: np.ndarray, default: float) -> float:
    good = x[np.isfinite(x) & (x > 0)]
    return float(np.median(good)) if len(good) else float(default)
