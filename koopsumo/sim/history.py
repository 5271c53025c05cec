"""The one history buffer: the last H steps of ``[v, h, dv, a, l]`` per vehicle id.

Both SUMO sessions (the generated road, :mod:`koopsumo.sim.session`, and the user's
network, :mod:`koopsumo.sim.systems`) keep their per-vehicle histories here; what they
put in a row (e.g. the gap of a vehicle without a leader) is theirs to decide.
"""

from __future__ import annotations

import numpy as np

from koopsumo import P_HISTORY


class HistoryBank:
    """Last ``H`` steps of ``[v, h, dv, a, l]`` per vehicle id, oldest first.

    One preallocated (capacity, H, 5) array; a vehicle keeps its slot while it is in
    the network (lane changes included) and frees it when it leaves. On first sight
    the buffer is filled with the first state (no past is invented beyond that).
    """

    def __init__(self, H: int = P_HISTORY, capacity: int = 256) -> None:
        self.H = H
        self.buf = np.zeros((capacity, H, 5))
        self.slot: dict[str, int] = {}
        self._free = list(range(capacity - 1, -1, -1))

    def update(self, ids: list[str], feat: np.ndarray) -> np.ndarray:
        """Append ``feat`` (n, 5) for ``ids``; drop ids not given; return their slots."""
        present = set(ids)
        for vid in [v for v in self.slot if v not in present]:
            self._free.append(self.slot.pop(vid))
        new = [i for i, v in enumerate(ids) if v not in self.slot]
        if len(new) > len(self._free):
            old = self.buf.shape[0]
            grow = max(old, len(new))
            self.buf = np.concatenate([self.buf, np.zeros((grow, self.H, 5))])
            self._free.extend(range(old + grow - 1, old - 1, -1))
        for i in new:
            self.slot[ids[i]] = self._free.pop()
        slots = np.array([self.slot[v] for v in ids], dtype=int)
        if len(slots):
            b = self.buf
            b[slots, :-1] = b[slots, 1:]
            b[slots, -1] = feat
            if new:
                b[slots[new]] = feat[new][:, None, :]
        return slots

    def get(self, slots: np.ndarray) -> np.ndarray:
        """The histories (n, H, 5) of ``slots``, a new array (integer indexing copies)."""
        return self.buf[np.asarray(slots, dtype=int)]
