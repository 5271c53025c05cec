"""The settings groups every MPC shares: ``solver`` (:class:`SolverSettings`, the OSQP
options under the same names in every controller) and ``envelope``
(:class:`EnvelopeSettings`, :mod:`koopsumo.control.envelope`); the base of the MPCs'
settings (:class:`MpcSettings`) and the two leading-cruise-control MPCs' keys
(:class:`LccSettings`). Each default is written here once; a controller whose solver
defaults differ declares them in a subclass of :class:`SolverSettings` (the field types
carry the constraints, so a subclass changes defaults only).
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import Field

from koopsumo.control.envelope import SpacingPolicy
from koopsumo.control.settings import ControllerSettings, PresetSettings

__all__ = [
    "EnvelopeSettings",
    "LccBounds",
    "LccSettings",
    "LccWeights",
    "MpcSettings",
    "SolverSettings",
]

Tolerance = Annotated[float, Field(ge=0, description="OSQP tolerance")]
Positive = Annotated[float, Field(gt=0)]
Iterations = Annotated[int, Field(ge=1, description="OSQP iterations per solve")]
Scaling = Annotated[int, Field(ge=0, description="OSQP Ruiz scaling iterations (10: OSQP's default; 0: off)")]
Every = Annotated[int, Field(ge=1, description="OSQP checks convergence every k iterations")]
Seconds = Annotated[float, Field(ge=0, description="OSQP wall-clock limit per solve [s]; 0: none")]


class SolverSettings(ControllerSettings):
    """``solver``: the QP backend and its options, the same keys in every MPC. The
    defaults are koopsumo's OSQP defaults (:data:`koopsumo.predictor.qp.backends.OSQP_DEFAULTS`
    and OSQP's own); a controller may declare other defaults in a subclass."""

    backend: Literal["osqp", "daqp"] = Field("osqp", description="osqp (sparse) or daqp (dense, optional)")
    eps_abs: Annotated[float, Field(gt=0, description="OSQP absolute tolerance")] = 1e-5
    eps_rel: Tolerance = 1e-5
    max_iter: Iterations = 4000
    scaling: Scaling = 10
    check_termination: Every = 25
    warm_start: bool = Field(True, description="warm-start each solve from the previous solution")
    polishing: bool = Field(False, description="OSQP solution polishing")
    time_limit: Seconds = 0.0

    def osqp_options(self) -> dict[str, Any]:
        """The backend's options under OSQP's names ({} for a backend other than OSQP)."""
        if self.backend != "osqp":
            return {}
        out: dict[str, Any] = {
            "eps_abs": self.eps_abs,
            "eps_rel": self.eps_rel,
            "max_iter": self.max_iter,
            "scaling": self.scaling,
            "check_termination": self.check_termination,
            "warm_starting": self.warm_start,
            "polishing": self.polishing,
        }
        if self.time_limit > 0:
            out["time_limit"] = self.time_limit
        return out


class EnvelopeSettings(ControllerSettings):
    """``envelope``: the operating envelope every MPC shares (:mod:`koopsumo.control.envelope`)."""

    gap_bounds: Literal["speed", "paper"] = Field("speed", description="speed: s0/T lines per type; paper: fixed")
    gap_lo_s0: float = Field(0.5, ge=0, description="lower bound: this x the type's IDM s0 [-]")
    gap_lo_T: float = Field(0.5, ge=0, description="lower bound: this x the type's IDM T [-]")
    gap_hi_s0: float = Field(4.0, gt=0, description="upper bound: this x s0 [-]")
    gap_hi_T: float = Field(4.0, ge=0, description="upper bound: this x T [-]")
    gap_floor: float = Field(2.5, ge=0, description="lowest standstill gap [m]")
    leader: Literal["hold", "decay"] = Field("decay", description="leader prediction over the horizon")
    leader_tau: float = Field(2.0, gt=0, description="decay time of the leader's acceleration [s]")
    safety_row: bool = Field(True, description="the safety filter's gap condition in the QP")
    stall_s: float = Field(3.0, gt=0, description="stopped this long behind a moving leader: a stall [s]")

    def spacing_policy(self, h_min: float, h_max: float) -> SpacingPolicy:
        """The spacing policy of these settings; ``h_min``, ``h_max``: the fixed bounds of
        ``gap_bounds: paper`` [m] (the controller's ``bounds``)."""
        return SpacingPolicy(
            preset=self.gap_bounds,
            lo_s0=self.gap_lo_s0,
            lo_T=self.gap_lo_T,
            hi_s0=self.gap_hi_s0,
            hi_T=self.gap_hi_T,
            floor=self.gap_floor,
            h_min=h_min,
            h_max=h_max,
        )


#: the envelope keys of 0.5, flat -> envelope.<key>
ENVELOPE_LEGACY = {k: f"envelope.{k}" for k in EnvelopeSettings.model_fields}

#: the paper's envelope: fixed 20-150 m bounds, leader held, no safety row
PAPER_ENVELOPE = {"gap_bounds": "paper", "leader": "hold", "safety_row": False}


class MpcSettings(PresetSettings):
    """Base of the MPCs' settings: ``preset``, ``envelope`` and ``solver``."""

    preset: Literal["default", "paper"] = "default"
    envelope: EnvelopeSettings = EnvelopeSettings()
    solver: SolverSettings = SolverSettings()


class LccWeights(ControllerSettings):
    """``weights`` of the leading-cruise-control MPCs (the reference implementation's)."""

    v: Positive = Field(1.0, description="speed error of every follower")
    s: float = Field(0.5, ge=0, description="spacing error of every CAV")
    u: Positive = Field(0.1, description="CAV acceleration")
    slack: Positive = Field(1e4, description="quadratic penalty per slack")


class LccBounds(ControllerSettings):
    """``bounds`` of the leading-cruise-control MPCs."""

    u_min: float = Field(-5.0, description="acceleration bounds [m/s^2]")
    u_max: float = 2.0
    s_min: float = Field(20.0, description="CAV gap bounds with gap_bounds: paper [m]")
    s_max: float = 150.0
    soft: bool = Field(True, description="spacing bounds with slack (never infeasible)")


#: the LCC keys of 0.5, flat -> nested
LCC_LEGACY = {
    **ENVELOPE_LEGACY,
    "weight_v": "weights.v",
    "weight_s": "weights.s",
    "weight_u": "weights.u",
    "slack_weight": "weights.slack",
    **{k: f"bounds.{k}" for k in LccBounds.model_fields},
    "qp_backend": "solver.backend",
    "osqp_scaling": "solver.scaling",
    **{k: f"solver.{k}" for k in ("eps_abs", "eps_rel", "max_iter", "check_termination")},
}


class LccSettings(MpcSettings):
    """Keys shared by the two leading-cruise-control MPCs (``lti_mpc``, ``deep_lcc``):
    the reference implementation's weights and bounds (docs/DESIGN.md §8), horizons kept
    in seconds at dt = 0.12 s."""

    LEGACY: ClassVar[dict[str, str]] = LCC_LEGACY
    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {
        "default": {},
        "paper": {"envelope": PAPER_ENVELOPE, "bounds": {"soft": False}},
    }

    t_ini: int = Field(8, gt=0, description="past samples [steps]")
    horizon: int = Field(21, gt=0, description="N [steps]")
    weights: LccWeights = LccWeights()
    bounds: LccBounds = LccBounds()
