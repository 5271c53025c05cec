"""Controller ``none``: CAV slots are driven by SUMO's car IDM (0 % control)."""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from koopsumo.control.base import Observation, ZeroTimingMixin
from koopsumo.control.settings import ControllerSettings, parse_settings


class NoSettings(ControllerSettings):
    """``none`` takes no parameters but the shared ``preset`` (so one sweep can set
    ``controller.params.preset`` for every controller); it changes nothing here."""

    preset: Literal["default", "paper"] = "default"


class NoControl(ZeroTimingMixin):
    name = "none"
    #: the session leaves CAVs in SUMO's default speed mode with the car IDM
    drives_cavs = False
    Settings: ClassVar[type[ControllerSettings]] = NoSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        self.cfg = parse_settings(self.Settings, self.name, params)

    def reset(self, obs: Observation) -> None:
        pass

    def act(self, obs: Observation) -> dict[str, float]:
        return {}


#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "NoControl"
