"""Scenario sections other than the head and the vehicle types: the platoon
(``vehicles``), ``controller``, ``safety``, ``road``, ``outputs`` and ``sumo`` (your own
SUMO network)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, field_validator, model_validator

from koopsumo.config.vtypes import IDMOverride, Strict


class VehicleSpec(Strict):
    """One vehicle behind the head, in driving order."""

    type: Literal["car", "truck"] = "car"
    role: Literal["cav", "hdv"] = "hdv"
    idm: IDMOverride | None = None


Placement = Literal["random", "front", "middle", "rear", "uniform"]


class Vehicles(Strict):
    """Either an explicit ``order`` or a generated platoon (``count`` + shares)."""

    order: list[VehicleSpec] | None = None
    # 5000: issue 27 measured over 150 s of wall time for 5 s simulated with adapkooppc at
    # this count; the limit is left to the performance work (it decides what ratio holds)
    count: int | None = Field(None, ge=1, le=5000)
    truck_share: float = Field(0.0, ge=0, le=1)
    penetration: float = Field(0.0, ge=0, le=1)
    placement: Placement = "random"
    first_cav: bool = Field(True, description="random placement: the first vehicle behind the head is a CAV")
    seed: int | None = Field(None, description="arrangement seed (default: the scenario seed)")
    deployed: int | None = Field(
        None,
        ge=0,
        description="run the controller on only this many CAVs, drawn at random; the others drive as car HDVs",
    )

    @model_validator(mode="after")
    def _one_form(self) -> Vehicles:
        if (self.order is None) == (self.count is None):
            raise ValueError("give exactly one of 'order' (explicit list) or 'count' (generated)")
        if self.order is not None and len(self.order) == 0:
            raise ValueError("'order' must list at least one vehicle")
        return self


class ControllerSpec(Strict):
    type: str = "none"
    params: dict[str, Any] = Field(default_factory=dict)


class Safety(Strict):
    """Explicit safety filter applied after the controller (counts interventions)."""

    enabled: bool = True
    b_safe: float = Field(4.0, gt=0, description="braking bound assumed for self and leader [m/s^2]")
    min_gap: float = Field(2.0, ge=0, description="standstill margin [m]")
    reaction: float = Field(0.12, ge=0, description="reaction time in the safe-speed formula [s]")
    a_max: float = Field(6.0, gt=0, description="command may change speed by at most a_max*dt per step [m/s^2]")
    a_min: float = Field(-8.0, lt=0, description="most negative acceleration a command may ask [m/s^2]")


class Road(Strict):
    length: float | Literal["auto"] = Field("auto", description="[m]; auto: platoon + head travel + margin")
    speed_limit: float = Field(60.0, gt=0, description="lane speed [m/s]; above every v0 so IDM's v0 governs")


class Outputs(Strict):
    dir: str | None = Field(None, description="output folder (default results/<name>)")
    fcd: bool = True
    parquet: bool = True
    plots: bool = True
    collision_action: Literal["warn", "remove", "teleport", "none"] = "warn"
    decel_threshold: float = Field(
        3.0, gt=0, description="a CAV deceleration of at least this counts in cav_decel_onsets [m/s^2]"
    )


def _as_list(v: Any) -> Any:
    return [v] if isinstance(v, str) else v


class CavRule(Strict):
    """Which vehicles of your own SUMO scenario are CAVs, decided once per vehicle when
    it departs: every vehicle of the vType ids ``vtype``, or a seeded ``share`` of the
    vehicles of ``of_vtype`` (all vehicles when unset; the draw depends only on
    (seed, vehicle id), not on the order of departure)."""

    vtype: list[str] | None = Field(None, description="SUMO vType id(s) whose vehicles are CAVs")
    share: float | None = Field(None, ge=0, le=1, description="share of the vehicles of of_vtype that are CAVs [-]")
    of_vtype: list[str] | None = Field(None, description="vType id(s) the share is drawn from (default: all)")
    seed: int | None = Field(None, description="seed of the share draw (default: the scenario seed)")
    allow_none: bool = Field(
        False, description="allow vtype / of_vtype ids that no vType of the network has (the run may then have no CAV)"
    )

    _lists = field_validator("vtype", "of_vtype", mode="before")(_as_list)

    @model_validator(mode="after")
    def _one_rule(self) -> CavRule:
        if (self.vtype is None) == (self.share is None):
            raise ValueError("give exactly one of 'vtype' (vType ids) or 'share' (with optional of_vtype, seed)")
        if self.vtype is not None and (self.of_vtype is not None or self.seed is not None):
            raise ValueError("'of_vtype' and 'seed' go with 'share', not with 'vtype'")
        return self


class SumoSpec(Strict):
    """Your own SUMO scenario instead of the generated road (see koopsumo/sim/external.py).

    Give ``config`` (a .sumocfg) or ``net`` + ``routes``; with ``config``, ``routes``
    and ``additional`` replace the config's files when given. SUMO runs at the
    scenario's ``dt`` (the model's step) whatever step-length the config names.
    """

    config: str | None = Field(None, description="a .sumocfg file")
    net: str | None = Field(None, description="a .net.xml file (instead of config)")
    routes: list[str] = Field(default_factory=list, description="route files (.rou.xml)")
    additional: list[str] = Field(default_factory=list, description="additional files")
    cav: CavRule
    communication_range: float = Field(150.0, gt=0, description="how far a CAV sees behind its rear bumper [m]")
    lookahead: float = Field(150.0, gt=0, description="largest gap to a CAV's leader (the system's head) [m]")
    lanes: list[str] | None = Field(None, description="lane or edge ids where CAVs are controlled (default: all)")
    class_map: dict[str, Literal["car", "truck"]] = Field(
        default_factory=dict, description="vType id or vClass -> model class, on top of the defaults"
    )
    rejoin_hold: float = Field(1.0, ge=0, description="a CAV that changed lanes is left to SUMO this long [s]")
    warmup: float = Field(0.0, ge=0, description="metrics use t >= begin + warmup [s]")
    copy_inputs: bool = Field(True, description="copy net/routes/additionals into the output folder")
    options: list[str] = Field(default_factory=list, description="extra SUMO options, one token each")

    _lists = field_validator("routes", "additional", "lanes", mode="before")(_as_list)


#: scenario keys of the generated road that a ``sumo`` scenario must not set
GENERATED_ONLY = ("vehicles", "road", "head", "initial_speed")
