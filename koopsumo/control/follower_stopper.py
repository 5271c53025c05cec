"""Controller ``follower_stopper``: the FollowerStopper of Stern et al. (2018), Section 4.1.

With ``dv = v_lead - v`` and ``dv_minus = min(dv, 0)`` (closing speed), three gap
thresholds grow with the square of the closing speed::

    dx_k = dx0_k + dv_minus^2 / (2 d_k),   k = 1, 2, 3
    dx0 = (4.5, 5.25, 6.0) m,  d = (1.5, 1.0, 0.5) m/s^2         (the paper's values)

and with ``v = min(max(v_lead, 0), U)`` the command is::

    0                                          gap <= dx_1
    v (gap - dx_1) / (dx_2 - dx_1)             dx_1 < gap <= dx_2
    v + (U - v) (gap - dx_2) / (dx_3 - dx_2)   dx_2 < gap <= dx_3
    U                                          gap > dx_3

``U``, the desired speed, is the one value the paper sets per experiment; here
``u_mode: leader_mean`` (default) sets it each step to the mean speed of the CAV's
leader over the last ``u_window`` s (an estimate of the traffic's equilibrium speed,
no per-scenario value needed), ``u_mode: fixed`` to ``u`` [m/s]. The paper's
thresholds were chosen for speeds of about 5 m/s (its ring); they are kept as published.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field

from koopsumo.control.base import Observation
from koopsumo.control.settings import ControllerSettings, parse_settings
from koopsumo.control.wave_dampers import RunningMean, WaveDamper, leader_gap_speed, window_steps

__all__ = ["FollowerStopper", "follower_stopper_command"]


class FollowerStopperSettings(ControllerSettings):
    """Parameters of ``follower_stopper`` (``controller.params``); defaults: the paper's."""

    preset: Literal["default", "paper"] = "default"
    dx0: tuple[float, float, float] = Field((4.5, 5.25, 6.0), description="gap thresholds at dv = 0 [m]")
    d: tuple[float, float, float] = Field((1.5, 1.0, 0.5), description="decelerations of the thresholds [m/s^2]")
    u_mode: Literal["leader_mean", "fixed"] = Field("leader_mean", description="how the desired speed U is set")
    u: float = Field(7.0, gt=0, description="u_mode fixed: the desired speed U [m/s]")
    u_window: float = Field(38.0, gt=0, description="u_mode leader_mean: window of the leader's mean speed [s]")


def follower_stopper_command(
    gap: float, v_lead: float, v: float, u: float, dx0: tuple[float, ...], d: tuple[float, ...]
) -> float:
    """The FollowerStopper's speed command [m/s] (module docstring)."""
    dvm = min(v_lead - v, 0.0)
    dx1, dx2, dx3 = (x0 + dvm * dvm / (2.0 * dk) for x0, dk in zip(dx0, d, strict=True))
    vv = min(max(v_lead, 0.0), u)
    if gap <= dx1:
        return 0.0
    if gap <= dx2:
        return vv * (gap - dx1) / (dx2 - dx1)
    if gap <= dx3:
        return vv + (u - vv) * (gap - dx2) / (dx3 - dx2)
    return u


class FollowerStopper(WaveDamper):
    name = "follower_stopper"
    drives_cavs = True
    Settings: ClassVar[type[ControllerSettings]] = FollowerStopperSettings

    def __init__(self, params: dict[str, Any] | None = None, scenario: Any = None) -> None:
        self.cfg: FollowerStopperSettings = parse_settings(FollowerStopperSettings, self.name, params)
        self._start(float(getattr(scenario, "dt", 0.1)))
        self.h_stop = self.cfg.dx0[0]
        self._mean = RunningMean(window_steps(self.cfg.u_window, self.dt))

    def reset(self, obs: Observation) -> None:
        self._mean.reset()
        self.stall.reset()

    def act(self, obs: Observation) -> dict[str, float]:
        c = self.cfg
        out: dict[str, float] = {}
        for i in obs.cav_indices:
            vid = obs.ids[i]
            gap, v, vl = leader_gap_speed(obs, int(i))
            u = c.u if c.u_mode == "fixed" else max(self._mean.push(vid, vl), 0.0)
            out[vid] = follower_stopper_command(gap, vl, v, u, c.dx0, c.d)
        self._count(obs)
        return out


#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "FollowerStopper"
