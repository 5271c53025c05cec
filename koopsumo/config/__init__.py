"""Scenario configuration: the schema (validated, strict) and ``load_scenario(path,
overrides)``.

- :mod:`koopsumo.config.vtypes` — IDM parameters, the paper's car and truck;
- :mod:`koopsumo.config.heads` — the head types (schema + speed profile), a registry;
- :mod:`koopsumo.config.sections` — vehicles, controller, safety, road, outputs, sumo;
- :mod:`koopsumo.config.scenario` — the :class:`Scenario` and its platoon;
- :mod:`koopsumo.config.loading` — YAML, overrides, cross-field checks, resolved dict.
"""

from koopsumo.config.heads import HEADS, HeadProfile, HeadSpec, Profile
from koopsumo.config.loading import (
    apply_overrides,
    check_scenario,
    load_scenario,
    parse_override,
    read_yaml,
    resolved_dict,
    scenario_from_dict,
    yaml_load,
)
from koopsumo.config.scenario import ResolvedVehicle, Scenario, platoon_length, resolve_platoon
from koopsumo.config.sections import (
    GENERATED_ONLY,
    CavRule,
    ControllerSpec,
    Outputs,
    Road,
    Safety,
    SumoSpec,
    Vehicles,
    VehicleSpec,
)
from koopsumo.config.vtypes import CAR, TRUCK, IDMOverride, IDMParams, Strict, VTypes, equilibrium_gap

__all__ = [
    "CAR",
    "GENERATED_ONLY",
    "HEADS",
    "TRUCK",
    "CavRule",
    "ControllerSpec",
    "HeadProfile",
    "HeadSpec",
    "IDMOverride",
    "IDMParams",
    "Outputs",
    "Profile",
    "ResolvedVehicle",
    "Road",
    "Safety",
    "Scenario",
    "Strict",
    "SumoSpec",
    "VTypes",
    "VehicleSpec",
    "Vehicles",
    "apply_overrides",
    "check_scenario",
    "equilibrium_gap",
    "load_scenario",
    "parse_override",
    "platoon_length",
    "read_yaml",
    "resolve_platoon",
    "resolved_dict",
    "scenario_from_dict",
    "yaml_load",
]
