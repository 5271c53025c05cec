"""Controller ``pi_saturation``: PI with saturation of Stern et al. (2018), Section 4.2.

Each step ``j`` the CAV averages its own speed over the last ``m`` = 38 s,
``U = mean(v)``, and with gap ``dx``, ``dv = v_lead - v``::

    v_target = U + v_catch min(max((dx - g_l) / (g_u - g_l), 0), 1)
    dx_s     = max(2 dv, 4)                       [m]
    alpha    = min(max((dx - dx_s) / gamma, 0), 1)
    beta     = 1 - alpha / 2
    v_cmd(j+1) = beta (alpha v_target + (1 - alpha) v_lead) + (1 - beta) v_cmd(j)

with the paper's g_l = 7 m, g_u = 30 m, v_catch = 1 m/s, gamma = 2 m. Far from the
leader the CAV holds its average speed (the integral part, saturated by the window),
a little faster when the gap is large (catch-up); close to the leader it blends over
to the leader's speed. ``v_cmd`` starts at the CAV's speed when it is first seen.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field

from koopsumo.control.base import Observation
from koopsumo.control.settings import ControllerSettings, parse_settings
from koopsumo.control.wave_dampers import RunningMean, WaveDamper, clip01, leader_gap_speed, window_steps
from koopsumo.errors import ConfigError

__all__ = ["PISaturation", "pi_saturation_step"]


class PISaturationSettings(ControllerSettings):
    """Parameters of ``pi_saturation`` (``controller.params``); defaults: the paper's."""

    preset: Literal["default", "paper"] = "default"
    window: float = Field(38.0, gt=0, description="m: window of the CAV's own average speed [s]")
    g_l: float = Field(7.0, ge=0, description="gap where the catch-up speed starts [m]")
    g_u: float = Field(30.0, gt=0, description="gap where the catch-up speed is full [m]")
    v_catch: float = Field(1.0, ge=0, description="catch-up speed [m/s]")
    gamma: float = Field(2.0, gt=0, description="blending distance [m]")
    dx_s_min: float = Field(4.0, ge=0, description="smallest safe distance dx_s [m]")


def pi_saturation_step(gap: float, v_lead: float, v: float, u: float, v_cmd: float, cfg: PISaturationSettings) -> float:
    """One step of PI with saturation: the next speed command [m/s] (module docstring)."""
    v_target = u + cfg.v_catch * clip01((gap - cfg.g_l) / (cfg.g_u - cfg.g_l))
    dx_s = max(2.0 * (v_lead - v), cfg.dx_s_min)
    alpha = clip01((gap - dx_s) / cfg.gamma)
    beta = 1.0 - 0.5 * alpha
    return beta * (alpha * v_target + (1.0 - alpha) * v_lead) + (1.0 - beta) * v_cmd


class PISaturation(WaveDamper):
    name = "pi_saturation"
    drives_cavs = True
    Settings: ClassVar[type[ControllerSettings]] = PISaturationSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        self.cfg: PISaturationSettings = parse_settings(PISaturationSettings, self.name, params)
        if not self.cfg.g_l < self.cfg.g_u:
            raise ConfigError(f"controller.params.g_l: {self.cfg.g_l} >= g_u {self.cfg.g_u}; allowed: g_l < g_u")
        self._start(float(getattr(scenario, "dt", 0.1)))
        self.h_stop = self.cfg.dx_s_min
        self._mean = RunningMean(window_steps(self.cfg.window, self.dt))
        self._cmd: dict[str, float] = {}

    def reset(self, obs: Observation) -> None:
        self._mean.reset()
        self.stall.reset()
        self._cmd.clear()

    def act(self, obs: Observation) -> dict[str, float]:
        out: dict[str, float] = {}
        for i in obs.cav_indices:
            vid = obs.ids[i]
            gap, v, vl = leader_gap_speed(obs, int(i))
            u = self._mean.push(vid, v)
            cmd = pi_saturation_step(gap, vl, v, u, self._cmd.get(vid, v), self.cfg)
            self._cmd[vid] = out[vid] = max(cmd, 0.0)
        self._count(obs)
        return out


#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "PISaturation"
