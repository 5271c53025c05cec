"""Split a chain into controlled systems (paper Section 4.1 and 6.3.2).

A chain is head (index 0) + vehicles 1..n behind it. HDVs ahead of the first CAV are
not controllable and belong to no system: they reach the first system only through
its leader's (held) speed.
"""

from __future__ import annotations

import numpy as np

COMMUNICATION = ("full", "follower_only")
PARTITION = ("none", "per_cav")


def split_systems(
    is_cav: np.ndarray, communication: str = "full", partition: str = "none"
) -> list[tuple[np.ndarray, int]]:
    """Controlled systems of a chain as (member positions, leader position).

    Args:
        is_cav: (n + 1,) bool, head first (the head is never a CAV).
        communication: ``full`` (every vehicle behind a CAV is seen) or
            ``follower_only`` (each CAV sees only the vehicle directly behind it).
        partition: ``none`` (one system from the first CAV to the tail) or ``per_cav``
            (each CAV and the HDVs up to the next CAV). Implied by follower_only.
    Returns:
        systems in driving order; members ascending, the leader = members[0] - 1.
    """
    is_cav = np.asarray(is_cav, bool)
    n = len(is_cav) - 1
    cavs = [int(i) for i in np.flatnonzero(is_cav) if i >= 1]
    if not cavs:
        return []
    if communication == "follower_only":
        return [(np.array([c] + ([c + 1] if c + 1 <= n and not is_cav[c + 1] else [])), c - 1) for c in cavs]
    if partition == "per_cav":
        ends = cavs[1:] + [n + 1]
        return [(np.arange(c, e), c - 1) for c, e in zip(cavs, ends, strict=False)]
    return [(np.arange(cavs[0], n + 1), cavs[0] - 1)]
