"""Reading run and sweep folders for the comparison report.

A run folder is what ``python -m koopsumo.run`` writes (docs/OUTPUTS.md): metrics.json,
trajectories.csv, and the network metrics' files. A sweep folder has results.csv
(koopsumo/sweeps/results.py). Own-network runs get a *corridor* for their time-space
diagram: the edge sequence of the vehicle that drove the longest way through the
network, with positions measured along it from the net's edge lengths.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import sumolib

from koopsumo.errors import DataError

#: trajectory columns the report reads (others are left on disk)
TRAJ_COLS = ("t", "id", "role", "type", "pos", "speed", "gap", "lane", "controlled", "applied")
#: time-space diagrams and evolution plots sample trajectories every this many seconds
SAMPLE_S = 0.48


@dataclass
class Run:
    """One run folder, read."""

    path: Path
    name: str
    metrics: dict[str, Any]
    traj: pd.DataFrame
    network: dict[str, Any] = field(default_factory=dict)
    edges_t: pd.DataFrame = field(default_factory=pd.DataFrame)
    corridor: list[tuple[str, float]] = field(default_factory=list)  # (edge, offset [m])

    @property
    def own_network(self) -> bool:
        return self.metrics.get("source") == "sumo"

    @property
    def label(self) -> str:
        return f"{self.name} ({self.metrics.get('controller', '?')})"


def is_sweep(path: Path) -> bool:
    return (Path(path) / "results.csv").is_file()


def read_json(path: Path) -> dict[str, Any]:
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as exc:
        raise DataError(f"{path}: not a readable JSON file ({type(exc).__name__})") from None


def read_trajectories(path: Path) -> pd.DataFrame:
    """trajectories.csv, only the report's columns, sampled every :data:`SAMPLE_S` s."""
    f = Path(path) / "trajectories.csv"
    if not f.is_file():
        raise DataError(f"{path}: no trajectories.csv; allowed: a run folder as koopsumo writes it (docs/OUTPUTS.md)")
    df = _read_csv(f, list(TRAJ_COLS))
    missing = [c for c in ("t", "id", "pos", "speed") if c not in df]
    if missing:
        raise DataError(f"{f}: no column {missing[0]!r}; allowed: trajectories.csv as koopsumo writes it")
    if len(df):
        steps = np.sort(df["t"].unique())
        dt = float(np.median(np.diff(steps))) if len(steps) > 1 else 1.0
        every = max(1, int(round(SAMPLE_S / dt)))
        keep = set(steps[::every])
        df = df[df["t"].isin(keep)].reset_index(drop=True)
    return df


def _read_csv(f: Path, cols: list[str] | None = None) -> pd.DataFrame:
    """A CSV file; DataError (one line) when it is empty, binary or not a table."""
    try:
        head = pd.read_csv(f, nrows=0).columns
        use = [c for c in cols if c in head] if cols is not None else None
        return pd.read_csv(f, usecols=use, low_memory=False)
    except (pd.errors.EmptyDataError, pd.errors.ParserError, UnicodeDecodeError, ValueError, OSError) as exc:
        first = str(exc).strip().splitlines()[0][:120] if str(exc).strip() else type(exc).__name__
        raise DataError(f"{f}: not a readable CSV table ({first}); allowed: the file as koopsumo writes it") from None


def read_run(path: Path) -> Run:
    """A run folder; DataError when it has no metrics.json."""
    path = Path(path)
    if not (path / "metrics.json").is_file():
        raise DataError(
            f"{path}: not a run folder (no metrics.json); allowed: a folder written by "
            "'python -m koopsumo.run' or a sweep folder with results.csv"
        )
    metrics = read_json(path / "metrics.json")
    run = Run(path=path, name=path.name, metrics=metrics, traj=read_trajectories(path))
    if (path / "network_metrics.json").is_file():
        run.network = read_json(path / "network_metrics.json")
    if (path / "network_edges_t.csv").is_file():
        run.edges_t = _read_csv(path / "network_edges_t.csv")
    if run.own_network and len(run.traj) and "lane" in run.traj:
        run.corridor = corridor(run)
        run.traj = along_corridor(run.traj, run.corridor)
    return run


def _net_file(path: Path) -> Path | None:
    nets = sorted((path / "inputs").glob("*.net.xml")) + sorted(path.glob("*.net.xml"))
    return nets[0] if nets else None


def edge_lengths(path: Path, traj: pd.DataFrame) -> dict[str, float]:
    """Edge id -> length [m]: from the net file copied into the run folder, else the
    largest lane position seen on the edge."""
    net = _net_file(path)
    if net is not None:
        try:
            return {e.getID(): float(e.getLength()) for e in sumolib.net.readNet(str(net)).getEdges()}
        except Exception:  # an unreadable net: fall back to the trajectories
            pass
    edge = traj["lane"].astype(str).str.rsplit("_", n=1).str[0]
    return traj.groupby(edge)["pos"].max().to_dict()


def corridor(run: Run) -> list[tuple[str, float]]:
    """(edge, offset [m]) along the route of the vehicle that drove the longest way."""
    tr = run.traj
    lane = tr["lane"].astype(str)
    ok = ~lane.str.startswith(":") & (lane != "nan")
    edges = lane[ok].str.rsplit("_", n=1).str[0]
    seqs = pd.DataFrame({"id": tr.loc[ok, "id"], "edge": edges}).drop_duplicates()
    lengths = edge_lengths(run.path, tr)
    best: list[str] = []
    best_len = -1.0
    for _, g in seqs.groupby("id", sort=False):
        seq = list(dict.fromkeys(g["edge"]))
        total = sum(lengths.get(e, 0.0) for e in seq)
        if total > best_len:
            best, best_len = seq, total
    out, off = [], 0.0
    for e in best:
        out.append((e, off))
        off += lengths.get(e, 0.0)
    return out


def along_corridor(traj: pd.DataFrame, corr: list[tuple[str, float]]) -> pd.DataFrame:
    """Adds ``x_corridor`` [m]: offset of the vehicle's edge + its lane position; NaN off
    the corridor (other edges, junction-internal lanes)."""
    off = dict(corr)
    edge = traj["lane"].astype(str).str.rsplit("_", n=1).str[0]
    traj = traj.copy()
    traj["x_corridor"] = edge.map(off) + traj["pos"]
    return traj


def read_sweep(path: Path) -> pd.DataFrame:
    """results.csv of a sweep folder (only runs with status ok / cached); DataError for
    an empty, binary or damaged file."""
    df = _read_csv(Path(path) / "results.csv")
    if "status" in df:
        df = df[df["status"].isin(["ok", "cached"])]
    return df.reset_index(drop=True)


#: parameter columns that give the CAV share of a run, first found wins
SHARE_COLUMNS = ("vehicles.penetration", "sumo.cav.share")


def sweep_axes(df: pd.DataFrame) -> tuple[str | None, str]:
    """(CAV-share column or None, grouping column: the case label, else the controller)."""
    share = next((c for c in SHARE_COLUMNS if c in df), None)
    if share is None:
        share = next((c for c in df.columns if "penetration" in c or c.endswith(".share")), None)
    group = "label" if "label" in df else ("controller.type" if "controller.type" in df else "controller")
    return share, group
