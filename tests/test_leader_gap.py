"""The gap to a leader waiting inside a junction: SUMO's getLeader clips it to the
follower's minGap there; the traffic reader recomputes it (koopsumo/sim/leader_gap.py)."""

from __future__ import annotations

import numpy as np
import pytest
import sumolib
from conftest import netconvert

from koopsumo.config.sections import SumoSpec
from koopsumo.sim.leader_gap import correct_clipped_gaps
from koopsumo.sim.systems import TrafficReader

MIN_GAP = 9.66


def test_only_clipped_gaps_behind_a_junction_leader_change():
    lanes = ["a_0", ":J_0_0", "a_0", "b_0"]
    pos = np.array([95.0, 2.0, 50.0, 10.0])
    length = np.array([11.82, 4.24, 4.24, 4.24])
    leader = np.array([1, -1, 0, -1])
    gap = np.array([MIN_GAP, np.nan, 20.0, np.nan])
    clipped = np.array([True, False, True, False])
    out = correct_clipped_gaps(None, lanes, pos, length, leader, gap, clipped, {"a_0": 100.0})
    assert out[0] == pytest.approx(100.0 - 95.0 + 2.0 - 4.24)  # rest of the lane + into the junction
    assert out[2] == 20.0  # the leader on a normal lane: getLeader's value stands
    assert np.isnan(out[1]) and np.isnan(out[3]) and gap[0] == MIN_GAP  # input untouched


@pytest.fixture(scope="module")
def bend(tmp_path_factory):
    """A single-lane road with a 90-degree bend: a junction with an internal lane of a few m."""
    d = tmp_path_factory.mktemp("bend")
    netconvert(
        d,
        "bend.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="J" x="300" y="0" radius="15"/>'
        '<node id="C" x="300" y="300"/></nodes>',
        '<edges><edge id="a" from="A" to="J" numLanes="1" speed="15"/>'
        '<edge id="b" from="J" to="C" numLanes="1" speed="15"/></edges>',
    )
    (d / "r.rou.xml").write_text(
        f'<routes><vType id="car" length="4.24" minGap="8.16"/><vType id="cav" length="11.82" minGap="{MIN_GAP}"/>'
        '<route id="r" edges="a b"/>'
        '<vehicle id="L" type="car" route="r" depart="0" departPos="200" departSpeed="8"/>'
        '<vehicle id="F" type="cav" route="r" depart="0" departPos="150" departSpeed="3"/></routes>'
    )
    return d


def test_reader_sees_the_real_gap_to_a_leader_stopped_in_a_junction(bend):
    import libsumo

    libsumo.start(
        [sumolib.checkBinary("sumo"), "-n", str(bend / "bend.net.xml"), "-r", str(bend / "r.rou.xml"),
         "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true",
         "--collision.action", "none"]
    )  # fmt: skip
    reader = TrafficReader(SumoSpec.model_validate({"config": "x", "cav": {"vtype": ["cav"]}}), 1, {"car": 4.24})
    seen = []
    try:
        libsumo.simulationStep()
        libsumo.vehicle.setSpeedMode("F", 0)
        for _ in range(600):
            if libsumo.vehicle.getLaneID("L").startswith(":"):
                libsumo.vehicle.setSpeedMode("L", 0)
                libsumo.vehicle.setSpeed("L", 0.0)  # waits inside the junction
            libsumo.vehicle.setSpeed("F", 3.0)  # a controlled CAV creeping on (speed mode 0)
            st = reader.read(libsumo)
            f, lead = st.ids.index("F"), st.ids.index("L")
            if st.lane[lead].startswith(":") and not st.lane[f].startswith(":") and st.speed[lead] == 0.0:
                rest = libsumo.lane.getLength(st.lane[f]) - st.lane_pos[f]
                true_gap = rest + st.lane_pos[lead] - 4.24
                seen.append((libsumo.vehicle.getLeader("F", 150.0)[1], true_gap, st.gap[f]))
            if true_gap_reached(seen):
                break
            libsumo.simulationStep()
    finally:
        libsumo.close()
    close = [s for s in seen if s[1] < MIN_GAP - 1.0]
    assert close, "the follower never came within its minGap of the waiting leader"
    assert all(raw == 0.0 for raw, _, _ in close)  # SUMO clips (if this fails, SUMO changed)
    for _, true_gap, read in close:
        assert read == pytest.approx(true_gap, abs=1e-6)  # not the minGap SUMO's number implies


def true_gap_reached(seen: list[tuple[float, float, float]]) -> bool:
    return len(seen) > 0 and seen[-1][1] < 2.0
