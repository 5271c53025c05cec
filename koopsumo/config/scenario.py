"""The :class:`Scenario` (the whole YAML, validated) and the platoon it describes.

A scenario YAML has these top-level keys (all but ``vehicles`` optional)::

    name: small                 # used for the default output folder
    seed: 7                     # SUMO --seed and every random draw
    dt: 0.12                    # step [s]
    duration: 180               # simulated time [s]
    initial_speed: 25           # platoon starts in IDM equilibrium at this speed [m/s] (or auto)
    road: {length: auto, speed_limit: 60}
    vtypes: {car: {...IDM...}, truck: {...}}   # defaults: the paper's calibrated IDMs
    vehicles: {order: [...]}  or  {count, truck_share, penetration, placement, ...}
    head: {type: sinusoid | constant | brake | trace | random, ...}
    controller: {type: none, params: {}}
    safety: {...}               # the explicit safety filter after the controller
    outputs: {dir: ..., fcd: true, parquet: true, plots: true}
    sumo: {...}                 # your own SUMO network instead of the generated road
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, Field, field_validator

from koopsumo.config.heads import HeadProfile, SinusoidHead
from koopsumo.config.sections import ControllerSpec, Outputs, Road, Safety, SumoSpec, Vehicles
from koopsumo.config.vtypes import IDMOverride, IDMParams, Strict, VTypes, equilibrium_gap
from koopsumo.errors import ConfigError
from koopsumo.writes import check_name


class Scenario(Strict):
    name: str = "scenario"
    seed: int = 42
    dt: float = Field(0.12, gt=0, le=1.0)
    duration: float = Field(180.0, gt=0, le=86400)
    initial_speed: Annotated[float, Field(ge=0)] | Literal["auto"] = Field(
        25.0, description="[m/s]; auto: the head's speed at t = 0 (e.g. a trace's first speed)"
    )
    road: Road = Field(default_factory=Road)
    vtypes: VTypes = Field(default_factory=VTypes)
    vehicles: Vehicles | None = None  # required unless 'sumo' is given
    head: HeadProfile = Field(default_factory=SinusoidHead)
    controller: ControllerSpec = Field(default_factory=ControllerSpec)
    safety: Safety = Field(default_factory=Safety)
    outputs: Outputs = Field(default_factory=Outputs)
    sumo: SumoSpec | None = Field(None, description="your own SUMO network instead of the generated road")
    #: folder paths resolve against (the YAML's folder); not a YAML key
    base_dir: str = Field(".", exclude=True)

    @field_validator("name")
    @classmethod
    def _plain_name(cls, v: str) -> str:
        try:
            return check_name(v)
        except ConfigError as exc:  # the same words, at the key
            raise ValueError(str(exc).split("allowed: ", 1)[-1]) from None

    # ---- derived, after validation ----------------------------------------------
    def resolve_path(self, p: str) -> Path:
        path = Path(p).expanduser()
        return path if path.is_absolute() else (Path(self.base_dir) / path)

    def platoon(self) -> list[ResolvedVehicle]:
        """The vehicles behind the head, resolved (role, type, full IDM)."""
        if self.vehicles is None:
            raise ConfigError("vehicles: a scenario with a 'sumo' section has no generated platoon")
        return resolve_platoon(self)

    def road_length(self) -> float:
        if self.road.length != "auto":
            return float(self.road.length)
        vmax = self.head.profile(self).max_speed(self.duration)
        return platoon_length(self) + vmax * (self.duration + 5.0) * 1.05 + 200.0


class ResolvedVehicle(BaseModel):
    index: int  # 1..n behind the head
    vid: str
    role: Literal["cav", "hdv"]
    type: Literal["car", "truck"]
    idm: IDMParams
    custom: bool = False  # per-vehicle IDM override -> own SUMO vType


def _cav_slots(v: Vehicles, n: int, m: int, rng: np.random.Generator) -> list[int]:
    """Indices (0-based) of the m CAVs among n vehicles under ``v.placement``."""
    if v.placement == "front":
        return list(range(m))
    if v.placement == "rear":
        return list(range(n - m, n))
    if v.placement == "middle":
        start = (n - m) // 2
        return list(range(start, start + m))
    if v.placement == "uniform":
        return [int(math.floor(i * n / m)) for i in range(m)]
    if v.first_cav:  # random
        return [0] + sorted(rng.choice(np.arange(1, n), size=m - 1, replace=False).tolist())
    return sorted(rng.choice(n, size=m, replace=False).tolist())


def _arrangement(v: Vehicles, seed: int) -> tuple[list[str], list[str]]:
    assert v.count is not None, "a generated platoon has a count (Vehicles' own check)"
    n = int(v.count)
    rng = np.random.default_rng(seed if v.seed is None else v.seed)
    m = int(round(v.penetration * n))
    roles = ["hdv"] * n
    if m > 0:
        for i in _cav_slots(v, n, m, rng):
            roles[i] = "cav"
    hdv_slots = [i for i in range(n) if roles[i] == "hdv"]
    n_truck = min(int(round(v.truck_share * n)), len(hdv_slots))
    types = ["car"] * n
    for i in rng.choice(hdv_slots, size=n_truck, replace=False) if n_truck else []:
        types[int(i)] = "truck"
    return roles, types


def resolve_platoon(sc: Scenario) -> list[ResolvedVehicle]:
    v = sc.vehicles
    assert v is not None, "platoon() refuses a scenario without vehicles"
    specs: list[tuple[str, str, IDMOverride | None]]
    if v.order is not None:
        specs = [(s.role, s.type, s.idm) for s in v.order]
    else:
        roles, types = _arrangement(v, sc.seed)
        specs = [(r, t, None) for r, t in zip(roles, types, strict=False)]
    if v.deployed is not None:
        cav_idx = [i for i, s in enumerate(specs) if s[0] == "cav"]
        rng = np.random.default_rng((sc.seed if v.seed is None else v.seed) + 1)
        keep = (
            set(rng.choice(cav_idx, size=min(v.deployed, len(cav_idx)), replace=False).tolist()) if cav_idx else set()
        )
        specs = [("hdv", t, o) if (r == "cav" and i not in keep) else (r, t, o) for i, (r, t, o) in enumerate(specs)]
    out = []
    for i, (role, typ, ov) in enumerate(specs, start=1):
        base = getattr(sc.vtypes, typ)
        custom = ov is not None and any(x is not None for x in ov.model_dump().values())
        upd = {k: x for k, x in (ov.model_dump() if ov else {}).items() if x is not None}
        idm = IDMParams.model_validate({**base.model_dump(), **upd}) if upd else base  # merged, validated again
        out.append(
            ResolvedVehicle(
                index=i, vid=f"{'cav' if role == 'cav' else typ}_{i}", role=role, type=typ, idm=idm, custom=custom
            )
        )
    return out


def platoon_length(sc: Scenario) -> float:
    """Length the platoon occupies at the start, head included [m]."""
    total = sc.vtypes.car.length
    for rv in sc.platoon():
        g = equilibrium_gap(rv.idm, float(sc.initial_speed))  # 'auto' is resolved at load
        if not math.isfinite(g):
            raise ConfigError(
                f"initial_speed: {sc.initial_speed} has no IDM equilibrium for vehicle {rv.index} "
                f"({rv.type}, v0={rv.idm.v0}); allowed: initial_speed < v0 of every vehicle"
            )
        total += g + rv.idm.length
    return total
