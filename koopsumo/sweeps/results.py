"""One row per run (its parameters and metrics), completed-run lookup, the results table.

Row columns, in order: ``run_id``, ``status`` (``ok`` ran now, ``cached`` found complete
on disk, ``failed``, ``not_run`` when the sweep was interrupted first), ``error`` (one
line), the sweep's varied parameters under their dotted keys, then the metric columns of
:data:`koopsumo.metric_registry.RESULT_COLUMNS` (``v_std`` ... ``partial``: the run's
metrics.json entries, its controller's time per step from ``controller_ms`` as
``ctrl_<phase>_median_ms`` / ``_p99_ms``, and from timings.csv ``ctrl_total_mean_ms``,
``act_mean_ms``, ``act_p99_ms``; units and meanings in the registry and in
docs/OUTPUTS.md), further scalar entries of metrics.json (controller summaries), and
``out_dir`` last.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.errors import KoopsumoError
from koopsumo.metric_registry import RESULT_COLUMNS
from koopsumo.sweeps.spec import RunTask
from koopsumo.writes import owned, read_manifest, record

#: the metric columns, in order (koopsumo.metric_registry.RESULT_COLUMNS)
METRIC_COLUMNS = RESULT_COLUMNS
#: metrics.json entries that are not one number per run
_SKIP = {"controller_ms", "events", "v_std_per_vehicle", "vehicle_order", "out_dir", "error"}


def one_line(exc: BaseException) -> str:
    """``Type: first line of the message`` (at most 300 characters)."""
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"[:300]


def read_metrics(run_dir: Path) -> dict[str, Any] | None:
    """metrics.json of a run folder, or None when absent, unreadable or not a mapping."""
    try:
        m = json.loads((run_dir / "metrics.json").read_text())
    except (OSError, ValueError):  # missing, truncated, not text
        return None
    return m if isinstance(m, dict) else None


def mark_partial(run_dir: Path, reason: str) -> dict[str, Any] | None:
    """Rewrite a run folder's metrics.json (atomically) as ``partial: true`` with
    ``reason`` as its error, so that no sweep takes it as complete; its metrics, or None
    when the folder has no readable metrics.json."""
    m = read_metrics(run_dir)
    if m is None:
        return None
    if m.get("partial") is not True:
        m["partial"] = True
        m["error"] = m.get("error") or reason
        tmp = run_dir / ".metrics.json.tmp"
        try:
            tmp.write_text(json.dumps(m, indent=1))
            os.replace(tmp, run_dir / "metrics.json")
            if read_manifest(run_dir) is not None:
                record(run_dir, ["metrics.json"])  # still koopsumo's file
        except OSError:  # e.g. disk full: without metrics.json the folder is not complete either
            tmp.unlink(missing_ok=True)
            (run_dir / "metrics.json").unlink(missing_ok=True)
    return m


def find_complete(runs_dir: Path, task: RunTask) -> Path | None:
    """The folder holding a finished (``partial: false``) run of this task's scenario:
    its own folder, or any ``*-<hash>`` folder another sweep left in ``runs_dir``.

    A folder's name is not trusted: its metrics.json must be koopsumo's (listed,
    unchanged, in the folder's manifest) and name the task's controller type."""
    own = Path(task.out_dir)
    candidates = [own] + sorted(p for p in runs_dir.glob(f"*-{task.run_hash}") if p != own)
    want = str((task.data.get("controller") or {}).get("type", "none"))
    for path in candidates:
        if path.name.startswith(".") or not owned(path, "metrics.json"):
            continue
        m = read_metrics(path)
        if m is not None and m.get("partial") is False and str(m.get("controller", want)) == want:
            return path
    return None


def _timing_stats(run_dir: Path) -> dict[str, float | None]:
    try:
        t = pd.read_csv(run_dir / "timings.csv")
    except (OSError, ValueError):
        return {}
    out: dict[str, float | None] = {}
    if "total_ms" in t and len(t):
        out["ctrl_total_mean_ms"] = float(np.nanmean(t["total_ms"].to_numpy(float)))
    if "act_ms" in t and len(t):
        act = t["act_ms"].to_numpy(float)
        out["act_mean_ms"] = float(np.nanmean(act))
        out["act_p99_ms"] = float(np.nanpercentile(act, 99))
    return out


def _scalar(v: Any) -> bool:
    return v is None or isinstance(v, (bool, int, float, str))


def make_row(
    task: RunTask,
    status: str,
    metrics: dict[str, Any] | None = None,
    run_dir: Path | None = None,
    error: str | None = None,
) -> dict[str, Any]:
    """The table row of one run."""
    row: dict[str, Any] = {"run_id": task.run_id, "status": status, "error": error}
    for k, v in task.params.items():
        row[k] = v if _scalar(v) else json.dumps(v, sort_keys=True)
    m = metrics or {}
    if m.get("partial") and status != "failed":
        status = row["status"] = "failed"
    if m.get("error") and not row["error"]:
        row["error"] = str(m["error"]).splitlines()[0][:300]
    metric_part: dict[str, Any] = {c: None for c in METRIC_COLUMNS}
    for phase, stats in (m.get("controller_ms") or {}).items():
        for stat in ("median", "p99"):
            metric_part[f"ctrl_{phase}_{stat}_ms"] = (stats or {}).get(stat)
    if run_dir is not None and metrics is not None:
        metric_part.update(_timing_stats(run_dir))
    for k, v in m.items():
        if k not in _SKIP and _scalar(v) and not k.startswith("ctrl_"):
            metric_part[k] = v
    for k, v in metric_part.items():
        row[f"m_{k}" if k in row else k] = v
    row["out_dir"] = str(run_dir) if run_dir is not None else task.out_dir
    return row


def results_frame(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """Rows -> table; a column that mixes numbers and text is stored as text."""
    df = pd.DataFrame(rows)
    for col in df.columns:
        s = df[col]
        if s.dtype != object:
            continue
        kinds = {type(v) for v in s if v is not None and not (isinstance(v, float) and np.isnan(v))}
        if not kinds:
            continue  # all empty (e.g. no run failed): left as nulls
        if kinds <= {bool}:
            df[col] = s.astype("boolean")
        elif kinds <= {int, float, bool}:
            df[col] = pd.to_numeric(s)
        elif kinds - {str}:
            df[col] = s.map(lambda v: None if v is None else str(v))
    return df


class TableWriteError(KoopsumoError):
    """The results table could not be written (disk full, folder gone or read-only)."""


def load_parquet_engine() -> None:
    """Import pandas' parquet engine (pyarrow) now, if it is installed.

    The first ``to_parquet`` imports it; a stop signal raised inside that import (a sweep
    turns SIGTERM into an exception) leaves pyarrow's pandas types half registered, and
    the table written on the way out then fails with a traceback instead of the
    interrupted sweep's own message. Called before the signal handlers go in."""
    try:
        from pandas.io.parquet import get_engine

        get_engine("auto")
    except ImportError:
        pass  # no pyarrow: CSV only


def write_table(df: pd.DataFrame, out: Path, stem: str = "results") -> list[Path]:
    """Write ``<out>/<stem>.csv`` and ``.parquet`` atomically (temp name, then rename),
    and list them in the folder's manifest (:mod:`koopsumo.writes`).

    Raises TableWriteError (one line) when the disk refuses; the previous table and no
    temporary file are left then."""
    written: list[Path] = []
    tmp = out / f".{stem}.tmp"
    try:
        out.mkdir(parents=True, exist_ok=True)
        df.to_csv(tmp, index=False)
        os.replace(tmp, out / f"{stem}.csv")
        written.append(out / f"{stem}.csv")
        try:
            df.to_parquet(tmp, index=False)
            os.replace(tmp, out / f"{stem}.parquet")
            written.append(out / f"{stem}.parquet")
        except ImportError:
            pass  # no pyarrow: CSV only
        record(out, written)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise TableWriteError(
            f"cannot write the results table in {str(out)!r} ({exc.strerror or exc}); "
            "finished runs are kept in their folders: free space and run the same "
            "command to resume"
        ) from None
    return written
