"""Own-scenario parts without SUMO: system finder, histories, CAV rule, classes, schema."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from koopsumo.config import SumoSpec, resolved_dict, scenario_from_dict
from koopsumo.errors import ConfigError
from koopsumo.sim.systems import HistoryBank, TrafficReader, find_systems


def lane_chain(gaps: list[float], cav: list[int], length: float = 5.0):
    """One lane, index 0 in front; gaps[i] is vehicle i's gap to i - 1 (gaps[0] unused)."""
    n = len(gaps)
    leader = np.array([-1] + list(range(n - 1)))
    gap = np.array([np.nan] + gaps[1:], dtype=float)
    elig = np.zeros(n, dtype=bool)
    elig[cav] = True
    return leader, gap, np.full(n, length), ["L_0"] * n, elig


def test_one_system_with_two_cavs_within_range():
    # 0 head, 1 CAV, 2, 3 HDVs, 4 CAV exactly 100 m behind CAV 1's rear, 5 in, 6 out of range
    leader, gap, length, lane, elig = lane_chain([0, 30, 30, 30, 30, 40, 80], cav=[1, 4])
    assert find_systems(leader, gap, length, lane, elig, 100.0) == [[0, 1, 2, 3, 4, 5]]


def test_range_splits_systems_and_head_may_be_shared():
    leader, gap, length, lane, elig = lane_chain([0, 30, 30, 30, 30, 40, 80], cav=[1, 4])
    # range 60: CAV 1 sees 2 only (3 is 65 m back); CAV 4 heads its own system behind 3
    assert find_systems(leader, gap, length, lane, elig, 60.0) == [[0, 1, 2], [3, 4, 5]]


def test_cav_without_leader_forms_no_system_and_does_not_orphan_the_next():
    leader, gap, length, lane, elig = lane_chain([0, 30, 30], cav=[0, 1])
    # 0 has no leader: it cannot head anything as a CAV, so CAV 1 leads with 0 as head
    assert find_systems(leader, gap, length, lane, elig, 100.0) == [[0, 1, 2]]


def test_two_lanes_joining_prefers_the_follower_on_the_leaders_lane():
    # 0 head, 1 CAV on lane A; 2 (lane B, 10 m) and 3 (lane A, 20 m) both follow CAV 1
    leader = np.array([-1, 0, 1, 1])
    gap = np.array([np.nan, 30.0, 10.0, 20.0])
    elig = np.array([False, True, False, False])
    out = find_systems(leader, gap, np.full(4, 5.0), ["A", "A", "B", "A"], elig, 100.0)
    assert out == [[0, 1, 3]]


def test_ring_of_leaders_terminates():
    leader = np.array([3, 0, 1, 2])  # everyone follows someone
    gap = np.full(4, 20.0)
    elig = np.array([False, True, False, False])
    out = find_systems(leader, gap, np.full(4, 5.0), ["L"] * 4, elig, 1000.0)
    assert out == [[0, 1, 2, 3]]


def test_history_bank_keeps_each_id_and_fills_on_first_sight():
    bank = HistoryBank(H=4, capacity=1)
    f = lambda v: np.full((1, 5), float(v))  # noqa: E731
    s = bank.update(["a", "b"], np.vstack([f(1), f(2)]))  # grows past capacity
    assert bank.get(s)[:, :, 0].tolist() == [[1] * 4, [2] * 4]
    s = bank.update(["c", "b"], np.vstack([f(3), f(5)]))  # a leaves, c arrives, b moves
    h = bank.get(s)[:, :, 0]
    assert h[0].tolist() == [3] * 4 and h[1].tolist() == [2, 2, 2, 5]
    assert "a" not in bank.slot


def spec(**kw) -> SumoSpec:
    return SumoSpec.model_validate({"cav": {"vtype": "cav"}, **kw})


def test_cav_share_is_seeded_per_vehicle_and_order_independent():
    s = spec(cav={"share": 0.3, "of_vtype": "car", "seed": 5})
    r1, r2 = (TrafficReader(s, 0, {"car": 4.24, "truck": 11.82}) for _ in range(2))
    ids = [f"f.{i}" for i in range(2000)]
    a = [r1.is_cav(v, "car") for v in ids]
    b = [r2.is_cav(v, "car") for v in reversed(ids)][::-1]
    assert a == b and abs(np.mean(a) - 0.3) < 0.04
    assert not any(r1.is_cav(v, "truck") for v in ids[:200])
    assert TrafficReader(spec(), 0, {"car": 4.24, "truck": 11.82}).is_cav("x", "cav")


def test_vehicle_classes_map_and_fall_back_by_length():
    r = TrafficReader(spec(class_map={"van": "truck"}), 0, {"car": 4.24, "truck": 11.82})
    assert r.model_class("x", "passenger", 4.5) == ("car", True)
    assert r.model_class("x", "bus", 12.0) == ("truck", True)
    assert r.model_class("van", "passenger", 5.0) == ("truck", True)  # a vType id wins
    assert r.model_class("moto", "motorcycle", 2.2) == ("car", False)
    assert r.model_class("big", "custom1", 10.0) == ("truck", False)
    assert r.fallbacks["motorcycle/moto"] == {"n": 1, "as": "car", "length": 2.2}


def test_schema_sumo_section(tmp_path):
    cfg = tmp_path / "a.sumocfg"
    cfg.write_text("<configuration/>")
    sc = scenario_from_dict({"sumo": {"config": "a.sumocfg", "cav": {"share": 0.2}}}, base_dir=tmp_path)
    assert sc.vehicles is None and sc.sumo.communication_range == 150.0
    d = resolved_dict(sc)
    assert "vehicles" not in d and "road" not in d and d["sumo"]["config"] == str(cfg.resolve())
    again = scenario_from_dict(yaml.safe_load(yaml.safe_dump(d)), base_dir="/")
    assert again.sumo.cav.share == 0.2


@pytest.mark.parametrize(
    "data, message",
    [
        ({"sumo": {"cav": {"vtype": "c"}}, "vehicles": {"count": 3}}, "vehicles: not allowed together with 'sumo'"),
        ({"sumo": {"cav": {"vtype": "c"}}, "head": {"type": "constant"}}, "head: not allowed together"),
        ({"duration": 10}, "vehicles: required key is missing"),
        ({"sumo": {"cav": {"vtype": "c", "share": 0.1}}}, "sumo.cav:"),
        ({"sumo": {"cav": {}}}, "give exactly one of 'vtype'"),
        ({"sumo": {"cav": {"vtype": "c"}, "range": 3}}, "sumo.range: unknown key; allowed: additional, cav,"),
        ({"sumo": {"cav": {"vtype": "c"}, "config": "nope.sumocfg"}}, "sumo.config: 'nope.sumocfg' does not exist"),
        ({"sumo": {"cav": {"vtype": "c"}, "class_map": {"bus": "lorry"}}}, "sumo.class_map.bus"),
        ({"sumo": {"cav": {"vtype": "c"}, "communication_range": -1}}, "sumo.communication_range: -1"),
    ],
)
def test_schema_errors_are_one_line(data, message, tmp_path):
    with pytest.raises(ConfigError) as exc:
        scenario_from_dict(data, base_dir=tmp_path)
    assert message in str(exc.value) and "\n" not in str(exc.value)


def test_ring_where_each_cav_is_in_range_of_the_other_still_controls_both():
    # 8 vehicles on a ring (0 follows 7), 20 m gaps, 5 m long: CAVs 0 and 4 are 100 m
    # apart both ways, so with range 150 each is "behind a CAV in range": neither may be
    # dropped. The first CAV in index order heads the one system and the other joins it.
    leader = np.array([7, 0, 1, 2, 3, 4, 5, 6])
    elig = np.zeros(8, dtype=bool)
    elig[[0, 4]] = True
    out = find_systems(leader, np.full(8, 20.0), np.full(8, 5.0), ["L"] * 8, elig, 150.0)
    assert out == [[7, 0, 1, 2, 3, 4, 5, 6]]
    # range 60: 4 is 75 m behind 0's rear and out of range: two systems
    out = find_systems(leader, np.full(8, 20.0), np.full(8, 5.0), ["L"] * 8, elig, 60.0)
    assert out == [[7, 0, 1, 2], [3, 4, 5, 6]]
