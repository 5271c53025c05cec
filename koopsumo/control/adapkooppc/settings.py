"""Parameters, model lookup and model checks of controller ``adapkooppc``.

Every parameter (``controller.params``) with its default, in groups: ``weights``,
``bounds``, ``envelope``, ``reference``, ``solver``, ``encoder``, ``systems`` (and
``model``, ``horizon``, ``slack_tol``, ``preset`` at the top); all are validated with
one-line :class:`~koopsumo.errors.ConfigError` messages naming key, value and allowed.
Defaults are the paper's (Table 3), except ``bounds.v_max: auto`` and ``bounds.a_max:
auto`` (each CAV's own speed limit and accel; see
:mod:`koopsumo.control.adapkooppc.controller`), the solver settings and the operating
envelope (issue #13): speed-aware soft gap bounds, decaying leader prediction, the
safety row, the reference speed of :mod:`koopsumo.control.adapkooppc.reference`
(``reference.tau`` 30 s, ``reference.gap_gain`` 0.02 1/s, ``reference.brake_share`` 0.5
of the driver's b, ``reference.cap_frac`` 0.5) and lighter weights ``weights.q_hdv_dv``
0.5 (paper 20), ``weights.r_u`` 0.5 (paper 2), chosen on a tuning set of the regime
suite and checked on held-out cases (docs/RESULTS.md, "Operating envelope"); OSQP gets
``solver.max_iter`` 10000 (4000 left 1-6 % of the bottleneck's QPs unsolved).
``preset: paper`` restores Table 3 exactly. The flat keys of 0.5 (``q_cav_v``,
``v_ref_tau``, ...) still work with a deprecation warning (:data:`LEGACY`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, ClassVar, Literal

import numpy as np
from pydantic import Field, field_validator

from koopsumo.config import CAR, TRUCK
from koopsumo.control.setting_groups import (
    ENVELOPE_LEGACY,
    PAPER_ENVELOPE,
    Every,
    Iterations,
    MpcSettings,
    SolverSettings,
    Tolerance,
)
from koopsumo.control.settings import ControllerSettings, parse_settings
from koopsumo.errors import ConfigError, DataError
from koopsumo.idm import as_idm, equilibrium_gap, equilibrium_speed_cap
from koopsumo.models.lookup import resolve_model
from koopsumo.predictor.linear_idm import LinearIdmKoopman
from koopsumo.predictor.systems import COMMUNICATION, PARTITION

#: the default model: AdapKoopnet-K3 (physics-structured state and rows, the fast window-MLP
#: encoder; trained on wide + excitation SUMO data and the OpenACC training split): the only
#: shipped model whose leader-step response matches IDM drivers; closed loop equal to or
#: better than AdapKoopnet-KD in every regime measured (README "Models", docs/RESULTS.md)
DEFAULT_MODEL = "AdapKoopnet-K3"
#: ``model: linear_idm``: the oracle, no training: the IDM of the drivers SUMO simulates
#: (the median of the system's HDVs' parameters, ``obs.idm``) linearised at their
#: equilibrium speed at the observed mean gap (:class:`koopsumo.predictor.linear_idm.LinearIdmKoopman`)
LINEAR_IDM = "linear_idm"
#: ``model: linear_idm_vtypes``: the scenario's ``vtypes`` car linearised at
#: ``initial_speed`` (0.5's ``linear_idm``; on a user's network a wrong model)
LINEAR_IDM_VTYPES = "linear_idm_vtypes"
#: ``model: constant_speed``: the predictor in which HDVs react to nothing (ablation)
CONSTANT_SPEED = "constant_speed"
BUILTIN_MODELS = (LINEAR_IDM, LINEAR_IDM_VTYPES, CONSTANT_SPEED)


#: ``preset: paper``: the paper's setup exactly (Table 3 bounds and weights, leader held
#: at its current speed, reference = mean leader speed over N_P, no gap term, no safety row)
PAPER: dict[str, Any] = {
    "envelope": PAPER_ENVELOPE,
    "reference": {"window": 0, "tau": 0.0, "gap_gain": 0.0, "brake_share": 0.0},
    "solver": {"max_iter": 4000},
    "weights": {"q_hdv_dv": 20.0, "r_u": 2.0},
    "bounds": {"a_max": 6.0},
}


class AdapKoopPCWeights(ControllerSettings):
    """``weights`` of the cost (paper Eq. 30; :class:`~koopsumo.predictor.mpc_problem.MpcWeights`)."""

    q_cav_v: float = Field(10.0, ge=0, description="CAV speed tracking weight")
    q_hdv_dv: float = Field(0.5, ge=0, description="HDV speed-difference weight (paper: 20)")
    r_u: float = Field(0.5, gt=0, description="jerk weight (paper: 2)")
    slack: float = Field(1e4, gt=0, description="quadratic penalty per soft-constraint slack")


class AdapKoopPCBounds(ControllerSettings):
    """``bounds`` (paper Eq. 31-32; :class:`~koopsumo.predictor.mpc_problem.MpcBounds`)."""

    h_min: float = Field(20.0, description="gap bounds with gap_bounds: paper [m]")
    h_max: float = 150.0
    v_min: float = Field(0.0, description="speed bounds [m/s]; auto: min(road limit, vType maxSpeed)")
    v_max: float | Literal["auto"] = "auto"
    a_min: float = Field(-6.0, description="CAV acceleration bounds [m/s^2]")
    a_max: float | Literal["auto"] = Field(
        "auto", description="auto: each CAV's own largest acceleration, its vType's accel (the paper: 6)"
    )
    u_min: float = Field(-6.0, description="CAV jerk bounds [m/s^3] (hard)")
    u_max: float = 6.0

    @field_validator("v_max", "a_max")
    @classmethod
    def _positive(cls, v: Any) -> Any:
        if v != "auto" and v <= 0:
            raise ValueError("> 0 or auto")
        return v


class ReferenceSettings(ControllerSettings):
    """``reference``: each CAV's reference speed (:mod:`koopsumo.control.adapkooppc.reference`)."""

    window: int = Field(0, ge=0, description="CAV reference: mean leader speed over this many steps; 0: N_P")
    tau: float = Field(30.0, ge=0, description="> 0: reference from the leader speed smoothed over this [s]")
    ahead: float = Field(
        150.0, ge=0, description="tau > 0: vehicles ahead within this [m] are averaged (V2V); 0: the leader"
    )
    gap_gain: float = Field(0.02, ge=0, description="tau > 0: reference + this x (gap - the traffic's own gap) [1/s]")
    gap_clip: float = Field(2.0, ge=0, description="largest gap correction of the reference [m/s]")
    brake_share: float = Field(
        0.5, ge=0, le=1, description="> 0: closing cap, braking at this share of the CAV driver's comfortable decel b"
    )
    cap_frac: float = Field(
        0.5,
        ge=0,
        le=1,
        description="closing cap floor: share of the way from the lower spacing bound (0) to the IDM gap s0 + T v (1)",
    )


class EncoderSettings(ControllerSettings):
    """``encoder``: how the model's encoder runs."""

    backend: Literal["auto", "numpy", "jit", "torch", "fast"] = "auto"
    reencode_every: int = Field(1, ge=1, description="1: encode every HDV every step (paper); k: round robin")


class SystemsSettings(ControllerSettings):
    """``systems``: how the chain is split into controlled systems (paper 6.3.2)."""

    communication: Literal[COMMUNICATION] = "full"  # type: ignore[valid-type]
    partition: Literal[PARTITION] = "none"  # type: ignore[valid-type]
    batch: bool = Field(True, description="partitioned systems: one block-diagonal QP call")


class AdapKoopPCSolver(SolverSettings):
    """``solver`` of ``adapkooppc``: OSQP at 1e-4, 10000 iterations (4000 left 1-6 % of
    the bottleneck's QPs unsolved; paper preset: 4000), convergence checked every 5.
    ``backend: auto`` (default): a QP of several systems (``systems.batch``) block by
    block, all blocks vectorised (``blocks``, :mod:`koopsumo.predictor.qp.blocks`: the
    exact optimum; OSQP where it does not converge), one system OSQP."""

    backend: Literal["auto", "osqp", "blocks", "daqp"] = Field(  # type: ignore[assignment]
        "auto", description="auto: blocks for several systems, else osqp; osqp; blocks; daqp (dense, optional)"
    )
    eps_abs: Annotated[float, Field(gt=0, description="OSQP absolute tolerance")] = 1e-4
    eps_rel: Tolerance = 1e-4
    max_iter: Iterations = 10000
    check_termination: Every = 5


#: flat keys of 0.5 -> their place now
LEGACY: dict[str, str] = {
    **ENVELOPE_LEGACY,
    **{k: f"weights.{k}" for k in ("q_cav_v", "q_hdv_dv", "r_u")},
    "slack_weight": "weights.slack",
    **{k: f"bounds.{k}" for k in AdapKoopPCBounds.model_fields},
    **{f"v_ref_{k}": f"reference.{k}" for k in ReferenceSettings.model_fields},
    "encoder_backend": "encoder.backend",
    "reencode_every": "encoder.reencode_every",
    "communication": "systems.communication",
    "partition": "systems.partition",
    "batch_systems": "systems.batch",
    "solver": "solver.backend",
    "osqp_scaling": "solver.scaling",
    **{k: f"solver.{k}" for k in ("eps_abs", "eps_rel", "max_iter", "time_limit", "check_termination", "warm_start")},
}


class AdapKoopPCSettings(MpcSettings):
    """Parameters of ``adapkooppc`` (``controller.params``)."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {"default": {}, "paper": PAPER}
    LEGACY: ClassVar[dict[str, str]] = LEGACY

    model: str = Field(
        DEFAULT_MODEL,
        min_length=1,
        description="trained_models/<name> (YAML folder, cwd, repo; any case) or linear_idm",
    )
    horizon: int = Field(10, ge=1, description="N_P [steps]")
    slack_tol: float = Field(1e-2, gt=0, description="a slack above this counts as active")
    weights: AdapKoopPCWeights = AdapKoopPCWeights()
    bounds: AdapKoopPCBounds = AdapKoopPCBounds()
    reference: ReferenceSettings = ReferenceSettings()
    encoder: EncoderSettings = EncoderSettings()
    systems: SystemsSettings = SystemsSettings()
    solver: AdapKoopPCSolver = AdapKoopPCSolver()


#: keys of removed options (refused with a line that says so)
REMOVED_KEYS = ("adapt", "adapt_every")

#: gain of the tracking fallback [1/s]
FALLBACK_GAIN = 0.5


#: settings removed in 0.6 with the equilibrium reference (issue #25), and why
REMOVED = {
    "v_ref_follow": "the reference no longer passes on a share of the leader's oscillation: it aims at the "
    "traffic's equilibrium speed (follow 0 dissolved the ring's wave; docs/RESULTS.md, 'Ring road')",
    "v_ref_brake": "the closing cap brakes at v_ref_brake_share of the CAV driver's comfortable deceleration "
    "(0.5 x the paper car's 4 = the old 2 m/s^2)",
    "v_ref_windup_tau": "the equilibrium estimate is not held back behind a stopped leader (no default used it)",
    "v_ref_windup_below": "the equilibrium estimate is not held back behind a stopped leader (no default used it)",
    "v_ref_ramp_decel": "the reference is held over the horizon (no default used the ramp)",
    "v_ref_ramp_accel": "the reference is held over the horizon (no default used the ramp)",
    "weights.q_cav_h": "no preset used the CAV gap term: it pulls the gap to a fixed target where the gap is the "
    "buffer that absorbs the wave (q_cav_h 0.5: small.yaml v_std +18.7 %; the 260 m ring 0.03 -> 0.008 m/s, both "
    "99 % below no control; docs/SETTINGS.md)",
    "reference.gap": "it chose the target of the removed weights.q_cav_h",
}
REMOVED["q_cav_h"] = REMOVED["weights.q_cav_h"]
REMOVED["gap_ref"] = REMOVED["reference.gap"]


def _given(params: Any, dotted: str) -> bool:
    """Whether a ``params`` mapping sets the dotted key (``weights.q_cav_h``)."""
    node = params
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
    return True


def parse_params(params: dict[str, Any] | AdapKoopPCSettings | None) -> AdapKoopPCSettings:
    """Validated settings; ConfigError names key, value and what is allowed."""
    for key in REMOVED:
        if _given(params, key):
            raise ConfigError(f"controller.params.{key}: removed in 0.6: {REMOVED[key]}; remove the key")
    for old in REMOVED_KEYS:
        if isinstance(params, dict) and old in params:
            raise ConfigError(
                f"controller.params.{old}: removed (online adaptation made the predictions worse "
                "in every setting measured; CHANGELOG, docs/RESULTS.md); allowed: leave it out"
            )
    cfg = parse_settings(AdapKoopPCSettings, "adapkooppc", params)
    _check_bounds(cfg.bounds)
    return cfg


def _check_bounds(b: AdapKoopPCBounds) -> None:
    """ConfigError unless every lower bound is below its upper one and a, u ranges contain 0."""
    pairs = (("h", b.h_min, b.h_max), ("v", b.v_min, b.v_max), ("a", b.a_min, b.a_max), ("u", b.u_min, b.u_max))
    for x, lo, hi in pairs:
        if hi != "auto" and not lo < hi:
            raise ConfigError(f"controller.params.bounds.{x}_min: {lo} >= {x}_max {hi}; allowed: {x}_min < {x}_max")
    a_max = 1.0 if b.a_max == "auto" else b.a_max
    if not (b.a_min <= 0 <= a_max and b.u_min <= 0 <= b.u_max):
        raise ConfigError(
            "controller.params.bounds.a_min/a_max/u_min/u_max: the range must contain 0; "
            f"got a [{b.a_min}, {b.a_max}], u [{b.u_min}, {b.u_max}]"
        )


def resolve_model_path(p: str, scenario: Any) -> Path:
    """The model folder: user paths (the YAML's folder, the working dir) win, then the
    shipped models by name (:func:`koopsumo.models.lookup.resolve_model`)."""
    bases = [scenario.base_dir] if getattr(scenario, "base_dir", None) else []
    return resolve_model(p, bases, what="controller.params.model")


def check_model(model: Any) -> None:
    """DataError unless ``model`` has A (d,d), B (d,1), C (3,d), P and encode."""
    for attr in ("A", "B", "C", "P", "encode"):
        if not hasattr(model, attr):
            raise DataError(f"model: lacks {attr!r}; a Koopman model needs A, B, C, P, dt and encode()")
    A, B, C = (np.asarray(getattr(model, k)) for k in ("A", "B", "C"))
    d = A.shape[0] if A.ndim == 2 else -1
    if A.shape != (d, d) or B.shape != (d, 1) or C.shape != (3, d):
        raise DataError(
            f"model {getattr(model, 'name', '?')}: A {A.shape}, B {B.shape}, C {C.shape}; "
            "expected (d, d), (d, 1), (3, d)"
        )
    if not all(np.all(np.isfinite(m)) for m in (A, B, C)):
        raise DataError(f"model {getattr(model, 'name', '?')}: A, B or C has non-finite entries")


def linear_idm_model(scenario: Any, react: bool = True) -> Any:
    """The linearised car IDM of the scenario (or the paper's car at 25 m/s) as a model."""
    car = scenario.vtypes.car if scenario is not None and hasattr(scenario, "vtypes") else CAR
    v_eq = getattr(scenario, "initial_speed", 25.0) if scenario is not None else 25.0
    v_eq = float(v_eq) if isinstance(v_eq, (int, float)) else 25.0
    dt = float(getattr(scenario, "dt", 0.12)) if scenario is not None else 0.12
    return LinearIdmKoopman(car.model_dump(), v_eq=equilibrium_speed_cap(v_eq, car.v0), dt=dt, react=react)


def equilibrium_speed(p: Any, gap: float) -> float:
    """The speed [m/s] at which driver ``p`` is in IDM equilibrium at ``gap`` [m]
    (0 at or below s0; bisection on the monotone equilibrium gap)."""
    if gap <= float(p.s0):
        return 0.0
    lo, hi = 0.0, float(p.v0)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if equilibrium_gap(p, mid) < gap else (lo, mid)
    return 0.5 * (lo + hi)


def oracle_model(obs: Any, dt: float, fallback: Any) -> Any:
    """``model: linear_idm`` for the drivers of ``obs``: the median of the HDVs' IDM
    parameters (``obs.idm``) linearised at their equilibrium speed at the HDVs' mean gap."""
    hdv = [i for i in range(1, len(obs.ids)) if not obs.is_cav[i] and i < len(obs.idm) and obs.idm[i]]
    if not hdv:
        return fallback
    keys = ("a", "b", "s0", "T", "v0", "delta", "length")
    med = {k: float(np.median([float(obs.idm[i].get(k, 4.0 if k == "delta" else 5.0)) for i in hdv])) for k in keys}
    gaps = np.asarray(obs.gap, float)[hdv]
    gaps = gaps[np.isfinite(gaps)]
    p = as_idm(med)
    v_eq = equilibrium_speed(p, float(np.mean(gaps))) if len(gaps) else 0.5 * p.v0
    return LinearIdmKoopman(med, v_eq=equilibrium_speed_cap(v_eq, p.v0), dt=dt, P=int(fallback.P))


def speed_limits(v_max: Any, scenario: Any) -> dict[str, float]:
    """Speed bound per vehicle type [m/s]: ``v_max``, or with ``auto`` min(road speed
    limit, the type's IDM v0) (Table 3's 150 m/s when nothing is known)."""
    if v_max != "auto":
        return {"car": float(v_max), "truck": float(v_max)}
    if scenario is None:
        return {"car": 150.0, "truck": 150.0}
    limit = float(scenario.road.speed_limit)
    return {t: min(limit, float(getattr(scenario.vtypes, t).v0)) for t in ("car", "truck")}


def type_idm(scenario: Any) -> dict[str, Any]:
    """IDM of each vehicle type (the spacing policy's s0, T): the scenario's vTypes."""
    vt = getattr(scenario, "vtypes", None)
    return {"car": getattr(vt, "car", CAR), "truck": getattr(vt, "truck", TRUCK)}
