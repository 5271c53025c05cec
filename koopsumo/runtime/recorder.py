"""The run's tables: rows per step for the vehicles present, one timing row per step.

:class:`Recorder` stores them; what a run records of each kind of traffic source (the
columns, the rows read from the source each step) is its subclass's, in
:mod:`koopsumo.runtime.records`. The number of rows per step may change (vehicles come and go on a user's
network, or leave the generated road). A step is appended whole: :meth:`Recorder.add`
checks every column before it stores any, so the tables never disagree on the number
of steps (``steps`` in metrics.json is the number of rows of timings.csv).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

#: controller phases [ms], zero where a controller has none
TIMING_KEYS = ("encode_ms", "assemble_ms", "solve_ms", "total_ms")


class Recorder:
    """Per-step vehicle rows, timing rows and (optionally) other per-step rows; a
    subclass's ``record(source, systems, applied, extras, act_ms, sumo_ms)`` (called
    by the loop, :func:`koopsumo.runtime.loop.run_loop`) builds them and calls :meth:`add`.

    Args:
        empty_columns: the trajectory columns of a run that recorded no vehicle row.
    """

    def __init__(self, empty_columns: list[str]) -> None:
        self.empty_columns = list(empty_columns)
        self.cols: dict[str, list[np.ndarray]] = {}
        self.rows: dict[str, list[dict[str, Any]]] = {"timings": []}
        self.k = 0

    def add(self, vehicles: dict[str, Any], timing: dict[str, Any], **other: dict[str, Any]) -> None:
        """Append one step: ``vehicles`` (column -> one value per vehicle present), its
        timing row and any further named rows (e.g. ``systems=``)."""
        arrays = {key: np.asarray(val) for key, val in vehicles.items()}
        n = {len(a) for a in arrays.values()}
        if len(n) > 1:
            raise ValueError(f"recorder: columns of different lengths {sorted(n)}")
        if self.cols and set(arrays) != set(self.cols):
            raise ValueError("recorder: the columns changed between steps")
        for key, a in arrays.items():
            self.cols.setdefault(key, []).append(a)
        self.rows["timings"].append(dict(timing))
        for name, row in other.items():
            self.rows.setdefault(name, []).append(dict(row))
        self.k += 1

    def trajectories(self) -> pd.DataFrame:
        if not self.cols:
            return pd.DataFrame(columns=self.empty_columns)
        return pd.DataFrame({k: np.concatenate(v) for k, v in self.cols.items()})

    def timings(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows["timings"])

    def table(self, name: str) -> pd.DataFrame:
        """Another per-step table (e.g. ``systems``), empty if none was recorded."""
        return pd.DataFrame(self.rows.get(name, []))
