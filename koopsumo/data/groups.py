"""Which events belong together, and train/val/test splits that keep them together.

Events that share a driver or a stretch of road must not land in two splits, or the
test score is partly in-sample. A *group* is a set of events that stay in one split:

- field data (``field:<pair>:<k>``): every piece ``k`` of one pair, the segments
  ``<pair>_s<j>`` of one pair, and pairs that share a vehicle (vehicle i+1 follows i
  and is the leader of i+2). Vehicles come from ``pairs_index.csv`` beside the CSV
  (``source_file`` + ``leader`` / ``follower`` labels) where it exists, else from a
  pair id of the form ``<recording>_v<i>-v<j>[_s<k>]``, else each pair is its own
  vehicle pair. A vehicle is only the same vehicle inside one recording;
- generated SUMO data (``sumo:<scenario>:<f>-<l>``): one scenario (one head profile,
  followers that are each other's leaders);
- anything else: the event itself.

:func:`split_groups` assigns whole groups, separately per source (the text before the
first ':' of the group), so that a data set split alone and the same data set inside
a mix get the same split.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

from koopsumo.errors import DataError

SPLITS: tuple[str, ...] = ("train", "val", "test")
_PAIR_RE = re.compile(r"^(?P<rec>.+?)_v(?P<a>\d+)-v(?P<b>\d+)(?:_s\d+)?$")
_SEGMENT_RE = re.compile(r"_s\d+$")


def _index_vehicles(index_files: list[Path]) -> dict[str, tuple[str, str]]:
    """pair_id -> (leader vehicle, follower vehicle) from pairs_index.csv files."""
    out: dict[str, tuple[str, str]] = {}
    for f in index_files:
        try:
            idx = pd.read_csv(f, dtype=str)
        except (OSError, ValueError):
            continue
        if not {"pair_id", "leader", "follower"} <= set(idx.columns):
            continue
        rec = idx["source_file"] if "source_file" in idx.columns else pd.Series([str(f)] * len(idx))
        for pid, src, lead, fol in zip(idx["pair_id"], rec, idx["leader"], idx["follower"], strict=False):
            if isinstance(lead, str) and isinstance(fol, str):
                out[str(pid)] = (f"{src}|{lead}", f"{src}|{fol}")
    return out


def _vehicles(pid: str, index: dict[str, tuple[str, str]]) -> tuple[str, str]:
    if pid in index:
        return index[pid]
    m = _PAIR_RE.match(pid)
    if m:
        return f"{m['rec']}|v{m['a']}", f"{m['rec']}|v{m['b']}"
    base = _SEGMENT_RE.sub("", pid)
    return f"{base}|leader", f"{base}|follower"


def field_groups(event_ids: list[str], index_files: list[Path] | None = None) -> dict[str, str]:
    """event_id -> group for field events ``field:<pair>:<k>`` (union over shared vehicles)."""
    index = _index_vehicles(list(index_files or []))
    parent: dict[str, str] = {}

    def find(x: str) -> str:
        while parent.setdefault(x, x) != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    pair_of = {e: e.split(":", 1)[1].rsplit(":", 1)[0] for e in event_ids}
    for pid in set(pair_of.values()):
        a, b = _vehicles(pid, index)
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    roots: dict[str, list[str]] = {}
    for pid in set(pair_of.values()):
        roots.setdefault(find(_vehicles(pid, index)[0]), []).append(pid)
    name = {pid: "field:" + min(pids) for pids in roots.values() for pid in pids}
    return {e: name[p] for e, p in pair_of.items()}


def event_groups(events: pd.DataFrame) -> dict[str, str]:
    """event_id -> group for any events table (``attrs['groups']`` of a reader first)."""
    known = dict(events.attrs.get("groups") or {})
    out = {}
    for e in pd.unique(events["event_id"]):
        e = str(e)
        if e in known:
            out[e] = known[e]
        elif e.startswith("sumo:") and e.count(":") >= 2:
            out[e] = e.rsplit(":", 1)[0]
        else:
            out[e] = e
    return out


def _assign(names: list[str], w: np.ndarray, seed: int, fractions: tuple[float, float, float]) -> list[int]:
    """Split index (0/1/2) per group: seeded order, each group by the midpoint of its
    share of the cumulative weight; every split gets a group when there are >= 3."""
    order = np.random.default_rng(seed).permutation(len(names))
    mid = (np.cumsum(w[order]) - w[order] / 2) / w.sum()
    cuts = np.cumsum(fractions)[:2]
    lab = np.searchsorted(cuts, mid, side="right").tolist()
    if len(names) >= 3:
        for k in (1, 2, 0):  # an empty split takes a group from the largest one
            if k not in lab:
                big = max(range(3), key=lab.count)
                pos = [i for i, x in enumerate(lab) if x == big]
                lab[pos[-1] if k > big else pos[0]] = k
    out = [0] * len(names)
    for i, o in enumerate(order):
        out[o] = lab[i]
    return out


def split_groups(
    groups: dict[str, str],
    seed: int,
    weights: dict[str, float] | None = None,
    fractions: tuple[float, float, float] = (0.7, 0.1, 0.2),
) -> dict[str, set[str]]:
    """Whole groups to train/val/test (7:1:2 of the weight, default: steps per event).

    Args:
        groups: event_id -> group. seed: permutation seed.
        weights: event_id -> weight (e.g. steps); 1 per event when None.
    Returns:
        split name -> set of event ids. Depends only on the sorted groups, weights, seed.
    """
    if abs(sum(fractions) - 1.0) > 1e-9 or min(fractions) < 0:
        raise DataError(f"split fractions {fractions} must be >= 0 and sum to 1")
    gw: dict[str, float] = {}
    for e, g in groups.items():
        gw[g] = gw.get(g, 0.0) + float(1.0 if weights is None else weights.get(e, 1.0))
    label: dict[str, int] = {}
    for src in sorted({g.split(":", 1)[0] for g in gw}):
        names = sorted(g for g in gw if g.split(":", 1)[0] == src)
        w = np.array([max(gw[g], 1e-9) for g in names])
        label.update(zip(names, _assign(names, w, seed, fractions), strict=False))
    out: dict[str, set[str]] = {s: set() for s in SPLITS}
    for e, g in groups.items():
        out[SPLITS[label[g]]].add(e)
    return out


def split_report(split: dict[str, set[str]], groups: dict[str, str]) -> dict[str, dict[str, int]]:
    """Groups and events per split (for printing and the card)."""
    return {s: {"groups": len({groups[e] for e in ids}), "events": len(ids)} for s, ids in split.items()}
