"""Scenario validation at each documented bound (issue #19): the value just outside is
refused with a one-line message naming the key, the bound itself (or a value just
inside) is accepted. The table is written from what each quantity means (a time
headway must be positive, a share lies in [0, 1], ...), not read from the schema, so
a dropped or shifted bound fails here (issue #19: ``vtypes.T > 0`` and
``safety.b_safe > 0`` had been droppable without a failing test).
"""
from __future__ import annotations

import copy

import pytest

from koopsumo.config import CAR, scenario_from_dict
from koopsumo.config.sections import CavRule, SumoSpec
from koopsumo.errors import ConfigError

BASE = {"name": "b", "duration": 10, "vehicles": {"count": 4}}
VT = {"vtypes": {"car": CAR.model_dump()}}
SIN = {"head": {"type": "sinusoid"}}
BRAKE = {"head": {"type": "brake", "v0": 25, "depth": 10}}
RANDOM = {"head": {"type": "random"}}

# (dotted key, extra sections, values refused, values accepted)
CASES = [
    ("dt", {}, [0, -0.1, 1.01], [0.05, 1.0]),
    ("duration", {}, [0, -5, 86401], [0.5, 86400]),
    ("initial_speed", {}, [-0.1], [0.0, 10.0]),
    ("vtypes.car.a", VT, [0, -1], [0.5]),
    ("vtypes.car.b", VT, [0, -4], [0.5]),
    ("vtypes.car.s0", VT, [-0.1], [0.0, 0.5]),
    ("vtypes.car.T", VT, [0, -1], [0.5]),
    ("vtypes.car.v0", VT, [0, -1], [30.0]),
    ("vtypes.car.delta", VT, [0, -4], [0.5]),
    ("vtypes.car.length", VT, [0, -1], [0.5]),
    ("vehicles.count", {}, [0, -1, 5001], [1, 5000]),
    ("vehicles.truck_share", {}, [-0.01, 1.01], [0.0, 1.0]),
    ("vehicles.penetration", {}, [-0.01, 1.01], [0.0, 1.0]),
    ("vehicles.deployed", {"vehicles": {"count": 4, "penetration": 0.5}}, [-1, 3], [0, 2]),
    ("safety.b_safe", {}, [0, -4], [0.5]),
    ("safety.min_gap", {}, [-0.1], [0.0]),
    ("safety.reaction", {}, [-0.1], [0.0]),
    ("safety.a_max", {}, [0, -1], [0.5]),
    ("safety.a_min", {}, [0, 1], [-0.5]),
    ("road.speed_limit", {}, [0, -1], [0.5]),
    ("head.v0", SIN, [-0.1], [0.0]),
    ("head.amplitude", SIN, [-0.1], [0.0]),
    ("head.omega", SIN, [0, -0.1], [0.5]),
    ("head.t_start", SIN, [-0.1], [0.0]),
    ("head.depth", BRAKE, [0, -1, 25.5], [0.5, 25.0]),
    ("head.decel", BRAKE, [0, -1], [0.5]),
    ("head.duration", BRAKE, [-0.1], [0.0]),
    ("head.accel", BRAKE, [0, -1], [0.5]),
    ("head.amax", RANDOM, [0, -1], [0.5]),
    ("head.hold", RANDOM, [0, -1], [0.5]),
    ("head.vmin", RANDOM, [-0.1], [0.0]),
    ("head.vmax", RANDOM, [0, -1], [33.0]),
]


def _with(key: str, extra: dict, value) -> dict:
    d = copy.deepcopy({**BASE, **extra})
    parts = key.split(".")
    cur = d
    for p in parts[:-1]:
        cur = cur.setdefault(p, {})
    cur[parts[-1]] = value
    return d


@pytest.mark.parametrize("key,extra,bad,good", CASES, ids=[c[0] for c in CASES])
def test_bounds(key, extra, bad, good) -> None:
    for v in good:
        sc = scenario_from_dict(_with(key, extra, v))
        obj = sc
        for p in key.split("."):
            obj = getattr(obj, p)
        assert obj == pytest.approx(v), (key, v)
    leaf = key.split(".")[-1]
    for v in bad:
        with pytest.raises(ConfigError) as exc:
            scenario_from_dict(_with(key, extra, v))
        msg = str(exc.value)
        assert "\n" not in msg and leaf in msg, (key, v, msg)


def test_vehicles_take_exactly_one_form() -> None:
    for veh in ({}, {"count": 3, "order": [{"role": "cav"}]}, {"order": []}):
        with pytest.raises(ConfigError, match="vehicles"):
            scenario_from_dict({**BASE, "vehicles": veh})
    assert len(scenario_from_dict({**BASE, "vehicles": {"order": [{"role": "cav"}]}}).platoon()) == 1
    with pytest.raises(ConfigError, match=r"unknown key; allowed: .*b_safe"):
        scenario_from_dict({**BASE, "safety": {"bsafe": 4}})


def test_defaults_are_inside_their_bounds() -> None:
    """The paper's values as defaults (DESIGN.md, Table 3) and a safety filter that brakes."""
    sc = scenario_from_dict(BASE)
    assert sc.dt == 0.12 and sc.safety.b_safe > 0 and sc.safety.a_min < 0 < sc.safety.a_max
    assert (sc.vtypes.car.T, sc.vtypes.truck.T) == (1.13, 1.72)
    assert (sc.vtypes.car.s0, sc.vtypes.truck.s0) == (8.16, 9.66)


@pytest.mark.parametrize("kw", [
    {"communication_range": 0}, {"lookahead": 0}, {"rejoin_hold": -0.1}, {"warmup": -0.1},
])
def test_sumo_section_bounds(kw) -> None:
    ok = SumoSpec(config="a.sumocfg", cav={"share": 0.2})
    assert ok.communication_range > 0 and ok.lookahead > 0 and ok.rejoin_hold >= 0 and ok.warmup == 0
    with pytest.raises(ValueError):
        SumoSpec(config="a.sumocfg", cav={"share": 0.2}, **kw)
    inside = {k: (0.5 if v == 0 else 0.0) for k, v in kw.items()}
    SumoSpec(config="a.sumocfg", cav={"share": 0.2}, **inside)


def test_cav_rule_forms() -> None:
    assert CavRule(vtype="cav").vtype == ["cav"]
    assert CavRule(share=0.0).share == 0.0 and CavRule(share=1.0).share == 1.0
    for kw in ({}, {"vtype": "a", "share": 0.5}, {"vtype": "a", "seed": 3}, {"vtype": "a", "of_vtype": "b"},
               {"share": 1.01}, {"share": -0.01}):
        with pytest.raises(ValueError):
            CavRule(**kw)
    r = CavRule(share=0.3, of_vtype="car", seed=4)
    assert r.of_vtype == ["car"] and r.seed == 4
