"""Scenario schema (validated, strict) and ``load_scenario(path, overrides)``.

A scenario YAML has these top-level keys (all but ``vehicles`` optional)::

    name: small                 # used for the default output folder
    seed: 7                     # SUMO --seed and every random draw
    dt: 0.12                    # step [s]
    duration: 180               # simulated time [s]
    initial_speed: 25           # platoon starts in IDM equilibrium at this speed [m/s]
    road: {length: auto, speed_limit: 60}
    vtypes: {car: {...IDM...}, truck: {...}}   # defaults: the paper's calibrated IDMs
    vehicles: {order: [...]}  or  {count, truck_share, penetration, placement, ...}
    head: {type: sinusoid | constant | brake | trace, ...}
    controller: {type: none, params: {}}
    safety: {...}               # the explicit safety filter after the controller
    outputs: {dir: ..., fcd: true, parquet: true, plots: true}

Paths (a trace file, a model) resolve against the YAML file's folder. Every error is a
:class:`koopsumo.errors.ConfigError` whose one-line message names the key, the value
and what is allowed.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any, Literal, Union

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from koopsumo.errors import ConfigError
from koopsumo.idm import equilibrium_gap  # noqa: F401  (the one IDM; re-exported for the schema's users)


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", validate_default=True)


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


class VehicleSpec(Strict):
    """One vehicle behind the head, in driving order."""

    type: Literal["car", "truck"] = "car"
    role: Literal["cav", "hdv"] = "hdv"
    idm: IDMOverride | None = None


Placement = Literal["random", "front", "middle", "rear", "uniform"]


class Vehicles(Strict):
    """Either an explicit ``order`` or a generated platoon (``count`` + shares)."""

    order: list[VehicleSpec] | None = None
    count: int | None = Field(None, ge=1, le=5000)
    truck_share: float = Field(0.0, ge=0, le=1)
    penetration: float = Field(0.0, ge=0, le=1)
    placement: Placement = "random"
    first_cav: bool = Field(True, description="random placement: the first vehicle behind the head is a CAV")
    seed: int | None = Field(None, description="arrangement seed (default: the scenario seed)")
    deployed: int | None = Field(None, ge=0, description="run the controller on only this many CAVs, drawn at random; the others drive as car HDVs")

    @model_validator(mode="after")
    def _one_form(self) -> "Vehicles":
        if (self.order is None) == (self.count is None):
            raise ValueError("give exactly one of 'order' (explicit list) or 'count' (generated)")
        if self.order is not None and len(self.order) == 0:
            raise ValueError("'order' must list at least one vehicle")
        return self


class SinusoidHead(Strict):
    """The paper's disturbance: v0 for t < t_start, then v0 - amplitude sin(omega (t - t_start))."""

    type: Literal["sinusoid"] = "sinusoid"
    v0: float = Field(25.0, ge=0)
    amplitude: float = Field(5.0, ge=0)
    omega: float = Field(0.1667, gt=0, description="[rad/s]")
    t_start: float = Field(4.8, ge=0)


class ConstantHead(Strict):
    type: Literal["constant"]
    v0: float = Field(25.0, ge=0)


class BrakeHead(Strict):
    """Brake from v0 by ``depth`` m/s at ``decel``, hold ``duration`` s, recover at ``accel``."""

    type: Literal["brake"]
    v0: float = Field(25.0, ge=0)
    depth: float = Field(20.0, gt=0, description="speed drop [m/s]")
    t_start: float = Field(10.0, ge=0)
    decel: float = Field(3.0, gt=0, description="[m/s^2]")
    duration: float = Field(5.0, ge=0, description="hold at the low speed [s]")
    accel: float = Field(1.0, gt=0, description="[m/s^2]")

    @model_validator(mode="after")
    def _depth(self) -> "BrakeHead":
        if self.depth > self.v0:
            raise ValueError(f"depth {self.depth} exceeds v0 {self.v0}; allowed: depth <= v0")
        return self


class TraceHead(Strict):
    """Measured speed trace: CSV with columns ``t`` [s] and ``speed`` [m/s], linearly
    interpolated; held at the last value after its end."""

    type: Literal["trace"]
    file: str
    time_offset: float = Field(0.0, description="trace time that maps to t = 0 [s]")


class RandomHead(Strict):
    """Random accelerations: piecewise-constant accel drawn every ``hold`` s from
    U[-amax, amax], speed kept within [vmin, vmax]."""

    type: Literal["random"]
    v0: float = Field(25.0, ge=0)
    amax: float = Field(1.0, gt=0)
    hold: float = Field(3.0, gt=0)
    vmin: float = Field(5.0, ge=0)
    vmax: float = Field(33.0, gt=0)
    seed: int | None = None


HeadProfile = Annotated[
    Union[SinusoidHead, ConstantHead, BrakeHead, TraceHead, RandomHead], Field(discriminator="type")
]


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

    _lists = field_validator("vtype", "of_vtype", mode="before")(_as_list)

    @model_validator(mode="after")
    def _one_rule(self) -> "CavRule":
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
        default_factory=dict, description="vType id or vClass -> model class, on top of the defaults")
    rejoin_hold: float = Field(1.0, ge=0, description="a CAV that changed lanes is left to SUMO this long [s]")
    warmup: float = Field(0.0, ge=0, description="metrics use t >= begin + warmup [s]")
    copy_inputs: bool = Field(True, description="copy net/routes/additionals into the output folder")
    options: list[str] = Field(default_factory=list, description="extra SUMO options, one token each")

    _lists = field_validator("routes", "additional", "lanes", mode="before")(_as_list)


#: scenario keys of the generated road that a ``sumo`` scenario must not set
GENERATED_ONLY = ("vehicles", "road", "head", "initial_speed")


class Scenario(Strict):
    name: str = "scenario"
    seed: int = 42
    dt: float = Field(0.12, gt=0, le=1.0)
    duration: float = Field(180.0, gt=0, le=86400)
    initial_speed: float = Field(25.0, ge=0)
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

    # ---- derived, after validation ----------------------------------------------
    def resolve_path(self, p: str) -> Path:
        path = Path(p).expanduser()
        return path if path.is_absolute() else (Path(self.base_dir) / path)

    def platoon(self) -> list["ResolvedVehicle"]:
        """The vehicles behind the head, resolved (role, type, full IDM)."""
        if self.vehicles is None:
            raise ConfigError("vehicles: a scenario with a 'sumo' section has no generated platoon")
        return resolve_platoon(self)

    def road_length(self) -> float:
        if self.road.length != "auto":
            return float(self.road.length)
        from koopsumo.sim.profiles import make_profile

        vmax = make_profile(self).max_speed(self.duration)
        return platoon_length(self) + vmax * (self.duration + 5.0) * 1.05 + 200.0


class ResolvedVehicle(BaseModel):
    index: int  # 1..n behind the head
    vid: str
    role: Literal["cav", "hdv"]
    type: Literal["car", "truck"]
    idm: IDMParams
    custom: bool = False  # per-vehicle IDM override -> own SUMO vType


def _arrangement(v: Vehicles, seed: int) -> tuple[list[str], list[str]]:
    n = int(v.count)
    rng = np.random.default_rng(seed if v.seed is None else v.seed)
    m = int(round(v.penetration * n))
    roles = ["hdv"] * n
    if m > 0:
        if v.placement == "front":
            idx = list(range(m))
        elif v.placement == "rear":
            idx = list(range(n - m, n))
        elif v.placement == "middle":
            start = (n - m) // 2
            idx = list(range(start, start + m))
        elif v.placement == "uniform":
            idx = [int(math.floor(i * n / m)) for i in range(m)]
        else:  # random
            if v.first_cav:
                idx = [0] + sorted(rng.choice(np.arange(1, n), size=m - 1, replace=False).tolist())
            else:
                idx = sorted(rng.choice(n, size=m, replace=False).tolist())
        for i in idx:
            roles[i] = "cav"
    hdv_slots = [i for i in range(n) if roles[i] == "hdv"]
    n_truck = min(int(round(v.truck_share * n)), len(hdv_slots))
    types = ["car"] * n
    for i in rng.choice(hdv_slots, size=n_truck, replace=False) if n_truck else []:
        types[int(i)] = "truck"
    return roles, types


def resolve_platoon(sc: Scenario) -> list[ResolvedVehicle]:
    v = sc.vehicles
    if v.order is not None:
        specs = [(s.role, s.type, s.idm) for s in v.order]
    else:
        roles, types = _arrangement(v, sc.seed)
        specs = [(r, t, None) for r, t in zip(roles, types)]
    if v.deployed is not None:
        cav_idx = [i for i, s in enumerate(specs) if s[0] == "cav"]
        rng = np.random.default_rng((sc.seed if v.seed is None else v.seed) + 1)
        keep = set(rng.choice(cav_idx, size=min(v.deployed, len(cav_idx)), replace=False).tolist()) if cav_idx else set()
        specs = [("hdv", t, o) if (r == "cav" and i not in keep) else (r, t, o)
                 for i, (r, t, o) in enumerate(specs)]
    out = []
    for i, (role, typ, ov) in enumerate(specs, start=1):
        base = getattr(sc.vtypes, typ)
        custom = ov is not None and any(x is not None for x in ov.model_dump().values())
        idm = base.model_copy(update={k: x for k, x in (ov.model_dump() if ov else {}).items() if x is not None})
        out.append(ResolvedVehicle(index=i, vid=f"{'cav' if role == 'cav' else typ}_{i}", role=role,
                                   type=typ, idm=idm, custom=custom))
    return out


def platoon_length(sc: Scenario) -> float:
    """Length the platoon occupies at the start, head included [m]."""
    total = sc.vtypes.car.length
    for rv in sc.platoon():
        g = equilibrium_gap(rv.idm, sc.initial_speed)
        if not math.isfinite(g):
            raise ConfigError(
                f"initial_speed: {sc.initial_speed} has no IDM equilibrium for vehicle {rv.index} "
                f"({rv.type}, v0={rv.idm.v0}); allowed: initial_speed < v0 of every vehicle")
        total += g + rv.idm.length
    return total


# ---- loading -----------------------------------------------------------------------
def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """Field names of the sub-model at ``loc`` (for 'unknown key' messages)."""
    cur: Any = model
    for part in loc[:-1]:
        if isinstance(part, int) or cur is None:
            continue
        fields = getattr(cur, "model_fields", {})
        if part not in fields:
            # a discriminated-union tag (e.g. 'brake') or unknown part
            cur = {"sinusoid": SinusoidHead, "constant": ConstantHead, "brake": BrakeHead,
                   "trace": TraceHead, "random": RandomHead}.get(part)
            continue
        ann = fields[part].annotation
        cur = _first_model(ann)
    return sorted(k for k in getattr(cur, "model_fields", {}) if k != "base_dir")


def _first_model(ann: Any) -> Any:
    import typing

    if isinstance(ann, type) and issubclass(ann, BaseModel):
        return ann
    for arg in typing.get_args(ann):
        m = _first_model(arg)
        if m is not None:
            return m
    return None


def _format_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = tuple(str(p) if not isinstance(p, int) else p for p in err["loc"])
    key = ".".join(str(p) for p in loc) or "scenario"
    val = err.get("input")
    shown = repr(val) if not isinstance(val, dict) or len(repr(val)) < 80 else "{...}"
    if err["type"] == "extra_forbidden":
        allowed = _allowed_keys(Scenario, loc)
        return f"{key}: unknown key; allowed: {', '.join(allowed)}"
    if err["type"] == "missing":
        return f"{key}: required key is missing"
    msg = err["msg"].replace("Value error, ", "")
    if err["type"] == "union_tag_invalid":
        return f"{key}: unknown type {val.get('type')!r}; allowed: sinusoid, constant, brake, trace, random"
    return f"{key}: {shown} is not allowed ({msg})"


def parse_override(item: str) -> tuple[list[str], Any]:
    """``a.b.c=value`` -> (['a','b','c'], yaml-parsed value)."""
    if "=" not in item:
        raise ConfigError(f"--set {item!r}: expected key=value, e.g. --set duration=60")
    key, raw = item.split("=", 1)
    parts = [p for p in key.strip().split(".") if p]
    if not parts:
        raise ConfigError(f"--set {item!r}: empty key; expected key=value")
    try:
        value = yaml.safe_load(raw) if raw.strip() else ""
    except yaml.YAMLError:
        value = raw
    return parts, value


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """Apply ``key=value`` overrides in order. Setting ``X.type`` to a new value resets
    block X to ``{type: value}`` first (its old keys belonged to the old type), so
    ``--set head.type=brake --set head.depth=20`` works on a sinusoid scenario."""
    for item in overrides:
        parts, value = parse_override(item)
        cur = data
        for p in parts[:-1]:
            nxt = cur.get(p)
            if not isinstance(nxt, dict):
                nxt = {}
                cur[p] = nxt
            cur = nxt
        if parts[-1] == "type" and isinstance(cur.get("type"), str) and cur["type"] != value:
            # switching a polymorphic block ({type: ...}) drops the old type's keys
            cur.clear()
        cur[parts[-1]] = value
    return data


def scenario_from_dict(data: Any, base_dir: str | Path = ".") -> Scenario:
    if not isinstance(data, dict):
        raise ConfigError(f"scenario: top level must be a mapping of keys, got {type(data).__name__}")
    try:
        sc = Scenario.model_validate({**data, "base_dir": str(base_dir)})
    except ValidationError as exc:
        raise ConfigError(_format_error(exc)) from None
    check_scenario(sc)
    return sc


def read_yaml(p: Path, what: str) -> Any:
    """Parse a YAML file; ConfigError ``<what>: ...`` when missing or not valid YAML."""
    if not p.is_file():
        raise ConfigError(f"{what}: {str(p)!r} does not exist; allowed: a path to a .yaml file")
    try:
        return yaml.safe_load(p.read_text())
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ConfigError(f"{what}: {str(p)!r} is not valid YAML ({first})") from None


def load_scenario(path: str | Path, overrides: list[str] | None = None) -> Scenario:
    """Read, override and validate a scenario YAML. Raises ConfigError (one line)."""
    p = Path(path)
    data = read_yaml(p, "scenario file")
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"scenario: top level must be a mapping of keys, got {type(data).__name__}")
    data = apply_overrides(data, list(overrides or []))
    return scenario_from_dict(data, base_dir=p.resolve().parent)


def check_scenario(sc: Scenario) -> None:
    """Cross-field checks that the schema alone cannot express."""
    if sc.sumo is not None:
        _check_sumo(sc)
        return
    if sc.vehicles is None:
        raise ConfigError("vehicles: required key is missing; allowed: a vehicles section, or a sumo section "
                          "for your own SUMO network")
    v = sc.vehicles
    if v.count is not None and v.deployed is not None:
        m = int(round(v.penetration * v.count))
        if v.deployed > m:
            raise ConfigError(f"vehicles.deployed: {v.deployed} exceeds the {m} CAVs; allowed: 0..{m}")
    if sc.head.type == "trace":
        from koopsumo.sim.profiles import load_trace

        load_trace(sc.resolve_path(sc.head.file))  # raises ConfigError when malformed
    need = platoon_length(sc)
    if sc.road.length != "auto" and need + 50.0 > float(sc.road.length):
        raise ConfigError(
            f"road.length: {sc.road.length} is shorter than the platoon ({need:.0f} m + 50 m margin); "
            f"allowed: > {need + 50:.0f} or 'auto'")
    if sc.dt > sc.duration:
        raise ConfigError(f"dt: {sc.dt} is longer than duration {sc.duration}; allowed: dt < duration")


def _check_sumo(sc: Scenario) -> None:
    """A ``sumo`` scenario: no generated-road keys, input files exist."""
    clash = [k for k in GENERATED_ONLY if k in sc.model_fields_set]
    if clash:
        raise ConfigError(f"{clash[0]}: not allowed together with 'sumo' (your own network); "
                          f"allowed: remove {clash[0]!r} or the sumo section")
    s = sc.sumo
    if s.config is not None and s.net is not None:
        raise ConfigError("sumo.net: not allowed together with sumo.config; allowed: config, or net + routes")
    for key, paths in (("config", [s.config] if s.config else []), ("net", [s.net] if s.net else []),
                       ("routes", s.routes), ("additional", s.additional)):
        for p in paths:
            if not sc.resolve_path(p).is_file():
                raise ConfigError(f"sumo.{key}: {p!r} does not exist (resolved against {sc.base_dir}); "
                                  "allowed: a path to an existing file")
    if sc.dt > sc.duration:
        raise ConfigError(f"dt: {sc.dt} is longer than duration {sc.duration}; allowed: dt < duration")


def resolved_dict(sc: Scenario) -> dict:
    """The scenario with every default filled in (for scenario.resolved.yaml)."""
    d = sc.model_dump(mode="json")
    if sc.sumo is not None:  # own network: absolute input paths, no generated-road keys
        for k in GENERATED_ONLY:
            d.pop(k, None)
        for key in ("config", "net"):
            if d["sumo"][key]:
                d["sumo"][key] = str(sc.resolve_path(d["sumo"][key]).resolve())
        for key in ("routes", "additional"):
            d["sumo"][key] = [str(sc.resolve_path(p).resolve()) for p in d["sumo"][key]]
        return d
    d.pop("sumo", None)
    # the arrangement written out explicitly, so the file re-runs the same platoon
    order = []
    for r in sc.platoon():
        item: dict[str, Any] = {"type": r.type, "role": r.role}
        if r.custom:
            item["idm"] = r.idm.model_dump()
        order.append(item)
    d["vehicles"] = {"order": order}
    d["road"]["length"] = round(sc.road_length(), 1)
    return d
