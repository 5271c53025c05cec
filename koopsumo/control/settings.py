"""One settings mechanism for every controller: a pydantic model declared on the
controller class (``Settings: ClassVar[type[ControllerSettings]]``), validated where the
controller is made (:func:`parse_settings`, called by the controllers' constructors).

Errors are one line (:class:`~koopsumo.errors.ConfigError`) naming the key, the value
and what is allowed; an unknown key names every allowed key.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, ClassVar, Literal, TypeVar

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from koopsumo.config.messages import allowed_words
from koopsumo.errors import ConfigError

__all__ = ["ControllerSettings", "EnvelopeSettings", "PresetSettings", "check_order", "parse_settings"]


class ControllerSettings(BaseModel):
    """Base of every controller's settings: strict types, unknown keys refused."""

    model_config = ConfigDict(extra="forbid", strict=True, validate_default=True, frozen=True, allow_inf_nan=False)


S = TypeVar("S", bound=BaseModel)


def _allowed(errors: Sequence[Mapping[str, Any]]) -> str:
    """'allowed: ...' text from the pydantic errors of one field (the one translator's words)."""
    return allowed_words(errors)


def parse_settings(model: type[S], name: str, params: Mapping[str, Any] | BaseModel | None) -> S:
    """Validate ``params`` against ``model`` (the controller ``name``'s settings).

    Accepts an instance of ``model`` as is. Ints are accepted where floats are
    expected (YAML writes ``10`` for ``10.0``); bools are never numbers.
    """
    if isinstance(params, model):
        return params
    data = dict(params or {})
    unknown = sorted(set(data) - set(model.model_fields))
    if unknown and not model.model_fields:
        raise ConfigError(f"controller.params.{unknown[0]}: unknown key; {name!r} takes no parameters; allowed: {{}}")
    if unknown:
        raise ConfigError(
            f"controller.params.{unknown[0]}: unknown key for {name!r}; "
            f"allowed: {', '.join(sorted(model.model_fields)) or '(none)'}"
        )
    for key, val in data.items():  # strict mode refuses int for float: allow it, not bool
        ann = model.model_fields[key].annotation
        if isinstance(val, int) and not isinstance(val, bool) and _wants_float(ann):
            data[key] = float(val)
    try:
        return model(**data)
    except ValidationError as exc:
        errs = exc.errors()
        key = str(errs[0]["loc"][0]) if errs[0].get("loc") else ""
        if not key:  # a model-level check (e.g. one bound against another)
            raise ConfigError(f"controller.params: {_allowed(errs[:1])} (controller {name!r})") from None
        same = [e for e in errs if e.get("loc") and str(e["loc"][0]) == key]
        raise ConfigError(
            f"controller.params.{key}: {data.get(key)!r} is not allowed for {name!r}; allowed: {_allowed(same)}"
        ) from None


def _wants_float(ann: Any) -> bool:
    if ann is float:
        return True
    args = getattr(ann, "__args__", ())
    return float in args and int not in args


def check_order(name: str, s: BaseModel, *pairs: tuple[str, str]) -> None:
    """ConfigError unless ``s.lo < s.hi`` for every (lo, hi) pair of field names."""
    for lo, hi in pairs:
        a, b = getattr(s, lo), getattr(s, hi)
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not a < b:
            raise ConfigError(f"controller.params.{lo}: {a!r} is not allowed for {name!r}; allowed: < {hi} ({b!r})")


class PresetSettings(ControllerSettings):
    """Settings with named presets: ``preset: <name>`` fills every key the user did not
    give from ``PRESETS[name]`` (``default`` when absent)."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {"default": {}}

    @model_validator(mode="before")
    @classmethod
    def _fill_preset(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            return data
        name = data.get("preset", "default")
        if name not in cls.PRESETS:
            raise ValueError(f"preset {name!r}: allowed: {', '.join(cls.PRESETS)}")
        return {**cls.PRESETS[name], **data}


class EnvelopeSettings(PresetSettings):
    """The operating-envelope keys every MPC shares (:mod:`koopsumo.control.envelope`)."""

    preset: Literal["default", "paper"] = "default"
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


class LccSettings(EnvelopeSettings):
    """Keys shared by the two leading-cruise-control MPCs (``lti_mpc``, ``deep_lcc``):
    the reference implementation's weights and bounds (docs/DESIGN.md §8), horizons kept
    in seconds at dt = 0.12 s."""

    PRESETS: ClassVar[dict[str, dict[str, Any]]] = {
        "default": {},
        "paper": {"gap_bounds": "paper", "leader": "hold", "safety_row": False, "soft": False},
    }

    t_ini: int = Field(8, gt=0, description="past samples [steps]")
    horizon: int = Field(21, gt=0, description="N [steps]")
    weight_v: float = Field(1.0, gt=0)
    weight_s: float = Field(0.5, ge=0)
    weight_u: float = Field(0.1, gt=0)
    u_min: float = Field(-5.0, description="acceleration bounds [m/s^2]")
    u_max: float = 2.0
    s_min: float = Field(20.0, description="CAV gap bounds with gap_bounds: paper [m]")
    s_max: float = 150.0
    soft: bool = Field(True, description="spacing bounds with slack (never infeasible)")
    slack_weight: float = Field(1e4, gt=0, description="quadratic penalty per slack")
