"""Compare two run folders: the same behaviour, timings apart.

    python scripts/compare_runs.py BEFORE AFTER

Byte-identical: trajectories.csv and, where either run has it, systems.csv. Equal:
metrics.json and network_metrics.json except the timing keys (:data:`TIMING`), and
timings.csv's columns and its non-timing values. Prints one line per difference and
exits 1 when there is one, 0 (with ``same``) otherwise.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pandas as pd

#: metrics.json keys that are wall-clock measurements (differ from run to run)
TIMING = {"controller_ms", "wall_s", "real_time_factor", "sumo_ms_median", "out_dir"}
BYTES = ("trajectories.csv", "systems.csv")
JSONS = ("metrics.json", "network_metrics.json")


def _json_diffs(name: str, a: dict[str, Any], b: dict[str, Any]) -> list[str]:
    out = []
    for key in sorted(set(a) | set(b)):
        if key in TIMING:
            continue
        if key not in a or key not in b:
            out.append(f"{name}: {key!r} only in {'after' if key in b else 'before'}")
        elif a[key] != b[key]:
            out.append(f"{name}: {key!r} {str(a[key])[:80]} != {str(b[key])[:80]}")
    return out


def compare(before: Path, after: Path) -> list[str]:
    """Every difference between the two run folders, one line each."""
    out = []
    for name in BYTES:
        pa, pb = before / name, after / name
        if pa.exists() or pb.exists():
            if not (pa.exists() and pb.exists()):
                out.append(f"{name}: only in {'after' if pb.exists() else 'before'}")
            elif pa.read_bytes() != pb.read_bytes():
                out.append(f"{name}: the bytes differ")
    for name in JSONS:
        pa, pb = before / name, after / name
        if pa.exists() != pb.exists():
            out.append(f"{name}: only in {'after' if pb.exists() else 'before'}")
        elif pa.exists():
            out += _json_diffs(name, json.loads(pa.read_text()), json.loads(pb.read_text()))
    ta, tb = pd.read_csv(before / "timings.csv"), pd.read_csv(after / "timings.csv")
    if list(ta.columns) != list(tb.columns):
        out.append(f"timings.csv: columns {list(ta.columns)} != {list(tb.columns)}")
    else:
        keep = [c for c in ta.columns if not c.endswith("_ms")]
        if not ta[keep].equals(tb[keep]):
            out.append(f"timings.csv: the non-timing columns differ ({keep})")
    return out


def main(argv: list[str]) -> int:
    if len(argv) != 2 or not all(Path(p, "metrics.json").is_file() for p in argv):
        print("usage: compare_runs.py BEFORE AFTER (two run folders, each with metrics.json)", file=sys.stderr)
        return 2
    diffs = compare(Path(argv[0]), Path(argv[1]))
    for line in diffs:
        print(line)
    print("same" if not diffs else f"{len(diffs)} difference(s)")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
