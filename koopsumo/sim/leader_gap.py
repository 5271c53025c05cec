"""The gap to a leader waiting on a junction-internal lane, where SUMO's getLeader says 0.

``vehicle.getLeader`` returns the gap minus the follower's minGap; on one lane it is
negative when the gap is below the minGap, but for a leader on the junction-internal
lane after the follower's lane it is clipped to exactly 0, so the gap reads as the
minGap however close the follower gets. Measured on the highway bottleneck
(sumo_scenarios/bottleneck): a controlled CAV truck drove at 3 m/s for 3 s into a car
waiting inside the merge junction, its gap read as 9.66 m (its minGap) all the time.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def correct_clipped_gaps(
    traci: Any,
    lanes: list[str],
    pos: np.ndarray,
    length: np.ndarray,
    leader: np.ndarray,
    gap: np.ndarray,
    clipped: np.ndarray,
    lane_len: dict[str, float],
) -> np.ndarray:
    """Recompute the gaps [m] where getLeader gave 0 and the leader is on a junction-internal
    lane (the follower on a normal lane): rest of the follower's lane + the leader's
    position on its lane - its length. Where more internal lanes lie between them the
    true gap is larger: the value is a lower bound (safe side). Never raises a gap.

    Args:
        lanes, pos, length: per vehicle: lane id, front-bumper lane position [m], length [m].
        leader: index of each vehicle's leader (-1: none); gap: bumper-to-bumper gaps [m].
        clipped: vehicles whose getLeader distance was exactly 0.
        lane_len: cache lane id -> length [m], filled here.
    """
    out = gap.copy()
    for i in np.flatnonzero(clipped):
        j = int(leader[i])
        if j < 0 or not lanes[j].startswith(":") or lanes[i].startswith(":"):
            continue
        if lanes[i] not in lane_len:
            lane_len[lanes[i]] = float(traci.lane.getLength(lanes[i]))
        out[i] = min(out[i], lane_len[lanes[i]] - pos[i] + pos[j] - length[j])
    return out
