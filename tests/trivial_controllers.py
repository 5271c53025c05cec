"""Test-only trivial policies, named in a scenario as ``trivial_controllers:LeaderSpeed``
(the registry's ``module:Class`` form; tests/ is on pytest's import path).

They are what a broken controller degenerates to: copying the leader's speed (the
mutation of issue #19 that no basic_mpc test caught) and holding the current speed.
The baseline tests show that a closed-loop property of each real controller fails
for them.
"""

from __future__ import annotations

from typing import Any

from koopsumo.control.base import Observation, ZeroTimingMixin


class LeaderSpeed(ZeroTimingMixin):
    """Command = the leader's current speed, every CAV, every step."""

    name = "leader_speed"
    drives_cavs = True

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        self.params = dict(params or {})

    def reset(self, obs: Observation) -> None:
        pass

    def act(self, obs: Observation) -> dict[str, float]:
        return {obs.ids[i]: float(obs.speed[i - 1]) for i in obs.cav_indices}


class HoldSpeed(LeaderSpeed):
    """Command = the CAV's own current speed (it never reacts to its leader)."""

    name = "hold_speed"

    def act(self, obs: Observation) -> dict[str, float]:
        return {obs.ids[i]: float(obs.speed[i]) for i in obs.cav_indices}
