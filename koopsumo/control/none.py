"""Controller ``none``: CAV slots are driven by SUMO's car IDM (0 % control)."""
from __future__ import annotations

from typing import Any

from koopsumo.control.base import Observation, ZeroTimingMixin, register
from koopsumo.errors import ConfigError


@register("none")
class NoControl(ZeroTimingMixin):
    name = "none"
    #: the session leaves CAVs in SUMO's default speed mode with the car IDM
    drives_cavs = False

    def __init__(self, params: dict[str, Any], scenario: Any = None) -> None:
        if params:
            raise ConfigError(
                f"controller.params: 'none' takes no parameters, got {sorted(params)}; allowed: (none)"
            )

    def reset(self, obs: Observation) -> None:
        pass

    def act(self, obs: Observation) -> dict[str, float]:
        return {}
