"""The per-step observation of one single-lane chain of vehicles, head first.

It is the contract between the simulation layer (which fills it) and the controllers
(which read it); it lives below both so that neither imports the other.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Observation:
    """State of one single-lane chain of vehicles at time ``t``, head first.

    Index 0 is the head vehicle (disturbance source); 1..n are the vehicles behind it,
    in driving order. All arrays have length n + 1 (``history`` has shape
    (n + 1, H, 5)). Units: m, m/s, m/s^2, s.

    Attributes:
        t: simulation time this state belongs to [s].
        dt: step length [s].
        ids: SUMO vehicle ids.
        is_cav: True for a CAV that the controller may command (head is never a CAV).
        vtype: "car" / "truck" (model class of the vehicle).
        length: vehicle length [m].
        pos: front-bumper position along the road [m].
        speed: [m/s]. accel: [m/s^2].
        gap: bumper-to-bumper gap to the leader [m]; ``nan`` for the head.
        dv: leader speed minus own speed [m/s]; 0 for the head.
        history: last H steps of ``[v, h, dv, a, l]`` per vehicle, oldest first,
            newest (= current state) last. Before H steps have passed, the first
            recorded state is repeated (the platoon starts in equilibrium).
        speed_history: (n + 1, H) speeds, same order as ``history`` [m/s].
        idm: per-vehicle IDM parameters as SUMO simulates them
            (dict with a, b, s0, T, v0, delta, length), for controllers that are granted
            the true model (lti_mpc). Others must not read it.
        lane_id: lane of this chain (informative).
        ahead_speed, ahead_dist, ahead_length: the vehicles ahead of the head that its
            CAVs observe by V2V (own network: within ``communication_range`` of the head's
            front bumper along the leader chain), nearest first: speed [m/s], how far their
            front bumper is ahead of the head's [m] and their length [m]. Empty on the
            generated road, whose chain starts at the disturbance.
    """

    t: float
    dt: float
    ids: list[str]
    is_cav: np.ndarray
    vtype: list[str]
    length: np.ndarray
    pos: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    gap: np.ndarray
    dv: np.ndarray
    history: np.ndarray
    speed_history: np.ndarray
    idm: list[dict[str, float]] = field(default_factory=list)
    lane_id: str = ""
    ahead_speed: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ahead_dist: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ahead_length: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def n(self) -> int:
        """Number of vehicles behind the head."""
        return len(self.ids) - 1

    @property
    def cav_indices(self) -> np.ndarray:
        return np.flatnonzero(self.is_cav)

    def composition(self) -> tuple[str, ...]:
        """Hashable composition key, head excluded: 'cav' or 'hdv:<type>' per vehicle."""
        return tuple("cav" if c else f"hdv:{t}" for c, t in zip(self.is_cav[1:], self.vtype[1:], strict=False))
