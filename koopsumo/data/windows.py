"""Windowing of car-following events into training samples, splits, normalisation.

A sample covers ``P + F`` consecutive steps of one event. With ``T = P - 1`` the last
history step (index inside the sample), the encoder needs the ``F + 1`` sliding
history windows ending at ``T + f`` (f = 0..F), each ``P`` steps long, so that the
Koopman state s(T + f) exists for the reconstruction and linear-evolution losses.

Per step the stored features are ``x = [v, h, dv, a, l]`` (m/s, m, m/s, m/s^2, m),
with ``dv = v_leader - v``. The explicit state is ``es = [h, v, dv]`` and the Koopman
input is the leader speed ``v_leader = v + dv``.

Splits are made BY EVENT (7:1:2, seeded), so no event contributes windows to two
splits. Normalisation is fitted on the training split only: the encoder input by
mean and std; the explicit state and the leader speed by SCALE ONLY (no offset), so
that the Koopman blocks stay exactly linear in physical units after folding the
scales into B and C (see :mod:`koopsumo.models.export`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from koopsumo import F_HORIZON, P_HISTORY
from koopsumo.errors import DataError

FEATURES: tuple[str, ...] = ("v", "h", "dv", "a", "l")
ES_NAMES: tuple[str, ...] = ("h", "v", "dv")
#: indices of es = [h, v, dv] inside x = [v, h, dv, a, l]
ES_INDEX: tuple[int, int, int] = (1, 0, 2)
SPLITS: tuple[str, ...] = ("train", "val", "test")


@dataclass
class Windows:
    """Samples of P + F steps.

    Attributes:
        seq: shape (n, P + F, 5) float32, x = [v, h, dv, a, l] in physical units.
        event: shape (n,) int, index into ``event_ids`` of the sample's event.
        start: shape (n,) int, step index of the sample's first step in its event.
        event_ids: list of event ids.
        P, F: history length and horizon [steps].
        n_future: shape (n,) int or None: how many of the F future steps are measured
            (:func:`extend_future`; the steps after them repeat the last measured one); None: all F.
    """

    seq: np.ndarray
    event: np.ndarray
    start: np.ndarray
    event_ids: list[str]
    P: int = P_HISTORY
    F: int = F_HORIZON
    n_future: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.seq.shape[0])

    def subset(self, idx: np.ndarray) -> Windows:
        nf = None if self.n_future is None else self.n_future[idx]
        return Windows(self.seq[idx], self.event[idx], self.start[idx], self.event_ids, self.P, self.F, nf)

    def history(self) -> np.ndarray:
        """shape (n, P, 5): the history window ending at T (what the controller encodes)."""
        return self.seq[:, : self.P]

    def es(self) -> np.ndarray:
        """shape (n, F + 1, 3): es(T + f) = [h, v, dv], f = 0..F [m, m/s, m/s]."""
        return self.seq[:, self.P - 1 :][:, :, list(ES_INDEX)]

    def v_leader(self) -> np.ndarray:
        """shape (n, F): leader speed v_leader(T + f), f = 0..F-1 [m/s] (Koopman input)."""
        s = self.seq[:, self.P - 1 : self.P - 1 + self.F]
        return s[:, :, 0] + s[:, :, 2]


def event_arrays(events: pd.DataFrame) -> tuple[list[str], list[np.ndarray]]:
    """Per event, the (n_steps, 5) float32 array x = [v, h, dv, a, l]."""
    ids: list[str] = []
    arrs: list[np.ndarray] = []
    for eid, g in events.groupby("event_id", sort=False):
        x = np.stack(
            [
                g["v"].to_numpy(),
                g["h"].to_numpy(),
                g["v_leader"].to_numpy() - g["v"].to_numpy(),
                g["a"].to_numpy(),
                g["length"].to_numpy(),
            ],
            axis=1,
        )
        ids.append(str(eid))
        arrs.append(x.astype(np.float32))
    return ids, arrs


def build_windows(events: pd.DataFrame, P: int = P_HISTORY, F: int = F_HORIZON, stride: int = 1) -> Windows:
    """Cut every event into samples of P + F steps, one every ``stride`` steps.

    Events shorter than P + F steps give no sample.
    """
    if P < 1 or F < 1 or stride < 1:
        raise DataError(f"windows: P={P}, F={F}, stride={stride}; all must be >= 1")
    ids, arrs = event_arrays(events)
    L = P + F
    seqs, evs, starts = [], [], []
    for k, x in enumerate(arrs):
        if len(x) < L:
            continue
        st = np.arange(0, len(x) - L + 1, stride)
        view = np.lib.stride_tricks.sliding_window_view(x, L, axis=0)  # (m, 5, L)
        seqs.append(np.transpose(view[st], (0, 2, 1)))
        evs.append(np.full(len(st), k))
        starts.append(st)
    if not seqs:
        return Windows(np.zeros((0, L, 5), np.float32), np.zeros(0, int), np.zeros(0, int), ids, P, F)
    return Windows(np.ascontiguousarray(np.concatenate(seqs)), np.concatenate(evs), np.concatenate(starts), ids, P, F)


def extend_future(w: Windows, events: pd.DataFrame, F: int) -> Windows:
    """The same windows (event, start) with ``F`` future steps, for predictions past the horizon.

    Where a window's event ends before ``T + F``, the steps after its last one repeat that
    step (so that every input stays finite) and ``n_future`` says how many future steps
    are measured; metrics count a step only where it is (:func:`future_mask`). Vectorised
    per event: one sliding-window view of the padded event, indexed by the starts.
    """
    if F < w.F:
        raise DataError(f"windows: F={F} is shorter than the windows' {w.F} steps")
    ids, arrs = event_arrays(events)
    index = {e: k for k, e in enumerate(ids)}
    L = w.P + F
    seq = np.empty((len(w), L, 5), np.float32)
    n_future = np.empty(len(w), int)
    for k in np.unique(w.event):
        sel = np.flatnonzero(w.event == k)
        x = arrs[index[w.event_ids[k]]]
        padded = np.concatenate([x, np.repeat(x[-1:], L, axis=0)])
        view = np.lib.stride_tricks.sliding_window_view(padded, L, axis=0)  # (m, 5, L)
        seq[sel] = np.transpose(view[w.start[sel]], (0, 2, 1))
        n_future[sel] = np.minimum(len(x) - w.start[sel] - w.P, F)
    return Windows(seq, w.event.copy(), w.start.copy(), w.event_ids, w.P, F, n_future)


def future_mask(w: Windows) -> np.ndarray:
    """(n, F) bool: future step T + f (f = 1..F) of each window is measured."""
    if w.n_future is None:
        return np.ones((len(w), w.F), bool)
    return np.arange(1, w.F + 1)[None, :] <= w.n_future[:, None]


def split_event_ids(
    event_ids: list[str], seed: int, fractions: tuple[float, float, float] = (0.7, 0.1, 0.2)
) -> dict[str, set[str]]:
    """Assign whole events to train/val/test by a seeded permutation (7:1:2 default).

    The assignment depends only on the sorted set of ids and the seed, so the same
    data and seed give the same test split in training and in evaluation.
    """
    if abs(sum(fractions) - 1.0) > 1e-9 or min(fractions) < 0:
        raise DataError(f"split fractions {fractions} must be >= 0 and sum to 1")
    ids = sorted(set(event_ids))
    perm = np.random.default_rng(seed).permutation(len(ids))
    n = len(ids)
    n_tr = int(round(fractions[0] * n))
    n_va = int(round(fractions[1] * n))
    if n >= 3:
        n_tr = min(max(n_tr, 1), n - 2)
        n_va = min(max(n_va, 1), n - n_tr - 1)
    parts = (perm[:n_tr], perm[n_tr : n_tr + n_va], perm[n_tr + n_va :])
    return {name: {ids[i] for i in p} for name, p in zip(SPLITS, parts, strict=False)}


def split_windows(w: Windows, split: dict[str, set[str]]) -> dict[str, Windows]:
    """Windows of each split (by the event each window belongs to)."""
    ev_names = np.array(w.event_ids, dtype=object)[w.event] if len(w) else np.zeros(0, object)
    out = {}
    for name in SPLITS:
        mask = np.isin(ev_names, list(split[name])) if len(w) else np.zeros(0, bool)
        out[name] = w.subset(np.flatnonzero(mask))
    return out


def cap_windows(w: Windows, max_n: int | None, seed: int) -> Windows:
    """A seeded random subset of at most ``max_n`` windows (all when None)."""
    if max_n is None or len(w) <= max_n:
        return w
    idx = np.sort(np.random.default_rng(seed).choice(len(w), size=max_n, replace=False))
    return w.subset(idx)


@dataclass
class Normalizer:
    """Normalisation statistics, fitted on the training split.

    Attributes:
        x_mean, x_std: shape (5,), encoder input x = [v, h, dv, a, l]: (x - mean) / std.
        es_scale: shape (3,), explicit state [h, v, dv] is divided by it (no offset).
        vl_scale: leader speed is divided by it (no offset) [m/s].
    """

    x_mean: np.ndarray
    x_std: np.ndarray
    es_scale: np.ndarray
    vl_scale: float

    @classmethod
    def fit(cls, w: Windows) -> Normalizer:
        if len(w) == 0:
            raise DataError("normalisation: the training split has no windows; need longer or more events")
        x = w.seq.reshape(-1, 5).astype(np.float64)
        std = x.std(axis=0)
        std = np.where(std < 1e-3, 1.0, std)  # constant features (e.g. all lengths equal)
        es = w.es().reshape(-1, 3).astype(np.float64)
        es_scale = np.maximum(es.std(axis=0), 1e-2)
        vl_scale = float(max(w.v_leader().std(), 1e-2))
        return cls(x.mean(axis=0), std, es_scale, vl_scale)

    def to_dict(self) -> dict[str, list[float] | float]:
        return {
            "x_mean": [float(v) for v in self.x_mean],
            "x_std": [float(v) for v in self.x_std],
            "es_scale": [float(v) for v in self.es_scale],
            "vl_scale": float(self.vl_scale),
        }

    @classmethod
    def from_dict(cls, d: dict) -> Normalizer:
        try:
            n = cls(
                np.asarray(d["x_mean"], np.float64),
                np.asarray(d["x_std"], np.float64),
                np.asarray(d["es_scale"], np.float64),
                float(d["vl_scale"]),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise DataError(f"normalisation block malformed ({exc}); needs x_mean, x_std, es_scale, vl_scale") from exc
        if n.x_mean.shape != (5,) or n.x_std.shape != (5,) or n.es_scale.shape != (3,):
            raise DataError("normalisation: x_mean/x_std must have 5 entries and es_scale 3")
        return n
