"""Vehicle types: the IDM parameters SUMO simulates, the paper's calibrated car and
truck, and the IDM equilibrium gap.

Gap ``s`` is bumper to bumper [m]; speeds [m/s]; accelerations [m/s^2].
"""

from __future__ import annotations

import typing
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, model_validator

# the one IDM; re-exported (``as``: an explicit re-export) for the schema's users
from koopsumo.idm import equilibrium_gap as equilibrium_gap


def _admits_bool(ann: Any) -> bool:
    if ann is bool or ann is Any or ann is object:
        return True
    if ann is type(None):
        return False
    if typing.get_origin(ann) is typing.Literal:
        return any(isinstance(a, bool) for a in typing.get_args(ann))
    if isinstance(ann, type):
        return not issubclass(ann, (int, float, str))
    args = typing.get_args(ann)
    return any(_admits_bool(a) for a in args) if args else True


class _NotANumber:
    """A YAML true/false where a number or text is wanted (shown as the YAML wrote it)."""

    def __init__(self, value: bool) -> None:
        self.value = value

    def __repr__(self) -> str:
        return "true" if self.value else "false"


class Strict(BaseModel):
    """Base of every scenario section: unknown keys are refused, defaults validated,
    NaN and infinity refused for every number."""

    model_config = ConfigDict(extra="forbid", validate_default=True, allow_inf_nan=False, validate_assignment=True)

    @model_validator(mode="before")
    @classmethod
    def _no_bool_as_number(cls, data: Any) -> Any:
        """``seed: true`` is not the number 1: a bool only where the key takes one."""
        if isinstance(data, dict) and any(isinstance(v, bool) for v in data.values()):
            data = dict(data)
            for key, v in data.items():
                field = cls.model_fields.get(key) if isinstance(v, bool) else None
                if field is not None and not _admits_bool(field.annotation):
                    data[key] = _NotANumber(v)  # fails the field's own check, at its key
        return data


class IDMParams(Strict):
    """IDM parameters as SUMO simulates them (gap s = bumper-to-bumper distance)."""

    a: float = Field(gt=0, description="max acceleration [m/s^2]")
    b: float = Field(gt=0, description="comfortable deceleration [m/s^2]")
    s0: float = Field(ge=0, description="jam distance, SUMO minGap [m]")
    T: float = Field(gt=0, description="time headway, SUMO tau [s]")
    v0: float = Field(gt=0, description="desired speed, SUMO maxSpeed [m/s]")
    delta: float = Field(4.0, gt=0, description="acceleration exponent [-]")
    length: float = Field(gt=0, description="vehicle length [m]")


class IDMOverride(Strict):
    """Per-vehicle override of some IDM parameters (heterogeneous drivers)."""

    a: float | None = Field(None, gt=0)
    b: float | None = Field(None, gt=0)
    s0: float | None = Field(None, ge=0)
    T: float | None = Field(None, gt=0)
    v0: float | None = Field(None, gt=0)
    delta: float | None = Field(None, gt=0)
    length: float | None = Field(None, gt=0)


#: the paper's calibrated IDMs (Table 3)
CAR = IDMParams(a=1.13, b=4.0, s0=8.16, T=1.13, v0=35.96, delta=4.0, length=4.24)
TRUCK = IDMParams(a=1.5, b=4.0, s0=9.66, T=1.72, v0=54.25, delta=4.0, length=11.82)


class VTypes(Strict):
    car: IDMParams = CAR
    truck: IDMParams = TRUCK
