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
    """The paper's values as defaults (docs/DESIGN.md, Table 3) and a safety filter that brakes."""
    sc = scenario_from_dict(BASE)
    assert sc.dt == 0.12 and sc.safety.b_safe > 0 and sc.safety.a_min < 0 < sc.safety.a_max
    assert (sc.vtypes.car.T, sc.vtypes.truck.T) == (1.13, 1.72)
    assert (sc.vtypes.car.s0, sc.vtypes.truck.s0) == (8.16, 9.66)


@pytest.mark.parametrize(
    "kw",
    [
        {"communication_range": 0},
        {"lookahead": 0},
        {"rejoin_hold": -0.1},
        {"warmup": -0.1},
    ],
)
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
    for kw in (
        {},
        {"vtype": "a", "share": 0.5},
        {"vtype": "a", "seed": 3},
        {"vtype": "a", "of_vtype": "b"},
        {"share": 1.01},
        {"share": -0.01},
    ):
        with pytest.raises(ValueError):
            CavRule(**kw)
    r = CavRule(share=0.3, of_vtype="car", seed=4)
    assert r.of_vtype == ["car"] and r.seed == 4


# ---- loading: overrides, files, messages, sumo checks, resolved scenario ----------------
from koopsumo.config import load_scenario  # noqa: E402
from koopsumo.config.loading import apply_overrides, parse_override, resolved_dict  # noqa: E402


def test_overrides_parse_and_reset_a_polymorphic_block() -> None:
    assert parse_override("a.b.c=3") == (["a", "b", "c"], 3)
    assert parse_override(" duration = 60") == (["duration"], 60)
    assert parse_override("name=") == (["name"], "")
    assert parse_override("name=[unclosed") == (["name"], "[unclosed")  # not YAML: the raw text
    for bad, match in (
        ("duration", "expected key=value"),
        ("=3", "empty key"),
        ("..=3", "empty part"),
        ("head..v0=3", "empty part"),
    ):
        with pytest.raises(ConfigError, match=match):
            parse_override(bad)
    d = apply_overrides({"head": {"type": "sinusoid", "omega": 0.2}}, ["head.type=brake", "head.depth=20", "a.b=2"])
    assert d == {"head": {"type": "brake", "depth": 20}, "a": {"b": 2}}
    # the order of one batch does not matter: type first, then the keys laid on the new block
    d = apply_overrides({"head": {"type": "sinusoid", "omega": 0.2}}, ["head.depth=7", "head.type=brake"])
    assert d == {"head": {"type": "brake", "depth": 7}}
    with pytest.raises(ConfigError, match=r"x is 1, not a mapping"):  # never silently replaced
        apply_overrides({"x": 1}, ["x.y=3"])
    assert apply_overrides({"head": {"type": "brake", "depth": 3}}, ["head.type=brake"]) == {
        "head": {"type": "brake", "depth": 3}
    }  # same type: keys kept


def test_scenario_files(tmp_path) -> None:
    with pytest.raises(ConfigError, match=r"does not exist; allowed: a path to a \.yaml file or a shipped"):
        load_scenario(tmp_path / "missing.yaml")
    (tmp_path / "bad.yaml").write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match=r"scenario file: .*bad.yaml' is not valid YAML \("):
        load_scenario(tmp_path / "bad.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="top level must be a mapping of keys, got list"):
        load_scenario(tmp_path / "list.yaml")
    (tmp_path / "empty.yaml").write_text("")
    with pytest.raises(ConfigError, match="vehicles: required key is missing"):
        load_scenario(tmp_path / "empty.yaml")
    (tmp_path / "ok.yaml").write_text("duration: 30\nvehicles: {count: 3}\n")
    sc = load_scenario(tmp_path / "ok.yaml", ["duration=40"])
    assert sc.duration == 40 and sc.base_dir == str(tmp_path.resolve())
    with pytest.raises(ConfigError, match="top level must be a mapping of keys, got str"):
        scenario_from_dict("duration: 3")


@pytest.mark.parametrize(
    "loc,allowed",
    [
        ({"safety": {"bogus": 1}}, "a_max, a_min, b_safe, enabled, min_gap, reaction"),
        ({"head": {"type": "brake", "bogus": 1}}, "accel, decel, depth, duration, t_start, type, v0"),
        ({"vehicles": {"order": [{"role": "cav", "bogus": 1}]}}, "idm, role, type"),
        (
            {"bogus": 1},
            "controller, dt, duration, head, initial_speed, name, outputs, road, safety, seed, sumo, vehicles, vtypes",
        ),
    ],
)
def test_unknown_key_names_the_allowed_keys(loc, allowed) -> None:
    d = {**BASE, **loc}
    if "vehicles" in loc:
        d["vehicles"] = loc["vehicles"]
    with pytest.raises(ConfigError) as exc:
        scenario_from_dict(d)
    assert str(exc.value).endswith(f"unknown key; allowed: {allowed}"), str(exc.value)


def test_cross_field_checks() -> None:
    assert scenario_from_dict({**BASE, "dt": 0.5, "duration": 0.5}).dt == 0.5  # dt == duration: one step
    with pytest.raises(ConfigError, match=r"dt: 0.5 is longer than duration 0.4"):
        scenario_from_dict({**BASE, "dt": 0.5, "duration": 0.4})
    with pytest.raises(ConfigError, match=r"road.length: 100.0 is shorter than the platoon"):
        scenario_from_dict({**BASE, "road": {"length": 100}})
    with pytest.raises(ConfigError, match=r"initial_speed: 40\.0 has no IDM equilibrium"):
        scenario_from_dict({**BASE, "initial_speed": 40})
    with pytest.raises(ConfigError, match="unknown type 'zigzag'; allowed: "):
        scenario_from_dict({**BASE, "head": {"type": "zigzag"}})
    with pytest.raises(ConfigError, match=r"vehicles\.count: required key is missing|vehicles"):
        scenario_from_dict({"vehicles": {"count": None}})


def _sumo_files(d):
    for name in ("a.sumocfg", "n.net.xml", "r.rou.xml", "x.add.xml"):
        (d / name).write_text("<x/>")


def test_sumo_section_checks(tmp_path) -> None:
    _sumo_files(tmp_path)
    ok = {
        "duration": 10,
        "sumo": {"config": "a.sumocfg", "routes": "r.rou.xml", "additional": ["x.add.xml"], "cav": {"share": 0.2}},
    }
    sc = scenario_from_dict(ok, base_dir=tmp_path)
    assert sc.sumo.routes == ["r.rou.xml"]
    cases = [
        ({"vehicles": {"count": 3}}, "vehicles: not allowed together with 'sumo'"),
        ({"initial_speed": 20}, "initial_speed: not allowed together with 'sumo'"),
        ({"sumo": {**ok["sumo"], "net": "n.net.xml"}}, "sumo.net: not allowed together with sumo.config"),
        ({"sumo": {**ok["sumo"], "config": "gone.sumocfg"}}, "sumo.config: 'gone.sumocfg' does not exist"),
        (
            {"sumo": {"net": "n.net.xml", "routes": ["r.rou.xml", "no.rou.xml"], "cav": {"share": 0.2}}},
            "sumo.routes: 'no.rou.xml' does not exist",
        ),
        ({"sumo": {**ok["sumo"], "additional": "no.add.xml"}}, "sumo.additional: 'no.add.xml' does not exist"),
        ({"dt": 0.5, "duration": 0.4}, "dt: 0.5 is longer than duration 0.4"),
    ]
    for extra, match in cases:
        with pytest.raises(ConfigError, match=match):
            scenario_from_dict({**ok, **extra}, base_dir=tmp_path)
    assert scenario_from_dict({**ok, "dt": 0.5, "duration": 0.5}, base_dir=tmp_path).duration == 0.5
    d = resolved_dict(sc)
    assert not set(d) & {"vehicles", "road", "head", "initial_speed"}
    assert d["sumo"]["config"] == str((tmp_path / "a.sumocfg").resolve()) and d["sumo"]["net"] is None
    assert d["sumo"]["routes"] == [str((tmp_path / "r.rou.xml").resolve())]
    assert d["sumo"]["additional"] == [str((tmp_path / "x.add.xml").resolve())]
    net = scenario_from_dict(
        {"duration": 10, "sumo": {"net": "n.net.xml", "routes": "r.rou.xml", "cav": {"vtype": "cav"}}},
        base_dir=tmp_path,
    )
    assert resolved_dict(net)["sumo"]["net"] == str((tmp_path / "n.net.xml").resolve())


def test_resolved_scenario_reruns_the_same_platoon() -> None:
    sc = scenario_from_dict(
        {**BASE, "vehicles": {"count": 6, "penetration": 0.34, "truck_share": 0.34, "placement": "random"}, "seed": 3}
    )
    d = resolved_dict(sc)
    assert "sumo" not in d and set(d["vehicles"]) == {"order"}
    assert d["road"]["length"] == round(sc.road_length(), 1) and isinstance(d["road"]["length"], float)
    again = scenario_from_dict(d)
    assert [(r.role, r.type) for r in again.platoon()] == [(r.role, r.type) for r in sc.platoon()]
    custom = scenario_from_dict({**BASE, "vehicles": {"order": [{"role": "hdv", "idm": {"T": 2.0}}, {"role": "cav"}]}})
    order = resolved_dict(custom)["vehicles"]["order"]
    assert order[0]["idm"]["T"] == 2.0 and order[0]["idm"]["a"] == CAR.a and "idm" not in order[1]
    assert order[1] == {"type": "car", "role": "cav"}
