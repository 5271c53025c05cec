"""Events -> windows -> train/val/test by group, with an account of what was kept.

One path for training and evaluation, so that both see the same split of the same
data: groups (:mod:`koopsumo.data.groups`) weighted by their steps, 7:1:2, seeded.
"""

from __future__ import annotations

from typing import Any

import pandas as pd

from koopsumo import F_HORIZON, P_HISTORY
from koopsumo.data.events import event_lengths
from koopsumo.data.groups import event_groups, split_groups, split_report
from koopsumo.data.windows import Windows, build_windows, split_windows


def windows_by_split(
    events: pd.DataFrame, seed: int, stride: int = 1, P: int = P_HISTORY, F: int = F_HORIZON
) -> tuple[Windows, dict[str, Windows], dict[str, Any]]:
    """(all windows, windows per split, report of rows/pieces/windows kept and dropped)."""
    lens = event_lengths(events)
    groups = event_groups(events)
    split = split_groups(groups, seed, weights={str(k): float(v) for k, v in lens.items()})
    w = build_windows(events, P, F, stride)
    parts = split_windows(w, split)
    short = lens[lens < P + F]
    per = split_report(split, groups)
    for name, part in parts.items():
        per[name]["windows"] = len(part)
    report = {
        "reader": events.attrs.get("report"),
        "pieces": len(lens),
        "pieces_too_short": len(short),
        "steps_in_too_short": int(short.sum()),
        "min_steps": P + F,
        "stride": stride,
        "windows": len(w),
        "split_seed": seed,
        "split": per,
    }
    return w, parts, report


def report_lines(report: dict[str, Any]) -> list[str]:
    """Human-readable lines of a :func:`windows_by_split` report (plus evaluation keys)."""
    lines = []
    readers = report.get("reader")
    if readers and "rows_read" in readers:
        readers = {"data": readers}
    for name, r in (readers or {}).items():
        if not r:
            continue
        dropped = ", ".join(f"{k} {v}" for k, v in r["rows_dropped"].items() if v) or "none"
        lines.append(
            f"{name}: rows read {r['rows_read']}, kept {r['rows_kept']} in {r['pieces_kept']} pieces "
            f"of {r['pairs_kept']} of {r['pairs_read']} pairs; rows dropped: {dropped}"
        )
    lines.append(
        f"pieces: {report['pieces']}, of which {report['pieces_too_short']} shorter than "
        f"{report['min_steps']} steps (one window) dropped ({report['steps_in_too_short']} steps)"
    )
    sp = report["split"]
    lines.append(
        f"windows (stride {report['stride']}): {report['windows']}; split by group (seed "
        f"{report['split_seed']}): "
        + ", ".join(f"{k} {v['windows']} windows / {v['events']} pieces / {v['groups']} groups" for k, v in sp.items())
    )
    if "evaluated" in report:
        e = report["evaluated"]
        cap = (
            f"; {e['available'] - e['windows']} dropped by --max-windows {e['max_windows']} (seeded random subset)"
            if e["windows"] < e["available"]
            else ""
        )
        sub = (
            f" from a seeded subset of {e['pieces']} of the split's {e['pieces_in_split']} pieces (--max-events)"
            if e.get("max_events") and e["pieces"] < e["pieces_in_split"]
            else ""
        )
        lines.append(f"evaluated: {e['windows']} of {e['available']} {e['split']} windows{cap}{sub}")
    return lines
