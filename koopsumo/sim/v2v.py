"""What a system's CAVs see beyond its head by V2V on your own network.

The local system of :mod:`koopsumo.sim.systems` starts at the first CAV's leader; the
vehicles further ahead along the leader chain, within ``sumo.communication_range`` of
the head's front bumper, are what adapkooppc's equilibrium estimate averages besides the
leader (:func:`koopsumo.control.adapkooppc.reference.ahead_mean_speed`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["ahead_of"]


def ahead_of(st: Any, members: list[int], reach: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Speeds [m/s], front-bumper distances ahead of the system's head (members[0]) [m]
    and lengths [m] of the vehicles along its leader chain within ``reach`` [m], nearest
    first; the walk stops at a system member (a ring closes on itself) or where the chain
    ends."""
    own = set(members)
    speeds, dists, lengths = [], [], []
    j, d = members[0], 0.0
    while True:
        k = int(st.leader[j])
        if k < 0 or k in own or not math.isfinite(float(st.gap[j])):
            break
        d += float(st.gap[j]) + float(st.length[k])
        if d > reach:
            break
        speeds.append(float(st.speed[k]))
        dists.append(d)
        lengths.append(float(st.length[k]))
        own.add(k)
        j = k
    return np.array(speeds), np.array(dists), np.array(lengths)
