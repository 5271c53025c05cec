"""Vehicle types: the IDM parameters SUMO simulates, the paper's calibrated car and
truck, and the IDM equilibrium gap.

Gap ``s`` is bumper to bumper [m]; speeds [m/s]; accelerations [m/s^2].
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

# the one IDM; re-exported (``as``: an explicit re-export) for the schema's users
from koopsumo.idm import equilibrium_gap as equilibrium_gap


class Strict(BaseModel):
    """Base of every scenario section: unknown keys are refused, defaults validated,
    NaN and infinity refused for every number."""

    model_config = ConfigDict(extra="forbid", validate_default=True, allow_inf_nan=False)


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
