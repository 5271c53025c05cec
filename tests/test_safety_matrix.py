"""Issue 7.1: zero collisions and no emergency braking by controlled vehicles across
controllers, penetrations, placements and seeds, under a hard brake to 5 m/s and back.

Short runs (45 s simulated) on a 15-vehicle mixed platoon; the brake starts at 5 s.
"""

from __future__ import annotations

import pytest

from koopsumo.config import scenario_from_dict
from koopsumo.runtime import run_scenario

BRAKE = {"type": "brake", "v0": 25, "depth": 20, "t_start": 5, "decel": 5, "duration": 5, "accel": 2}
CASES = [
    # (controller, penetration, placement, seed)
    ("none", 0.2, "random", 1),
    ("basic_mpc", 0.2, "random", 1),
    ("basic_mpc", 0.3, "uniform", 2),
    ("lti_mpc", 0.2, "random", 1),
    ("lti_mpc", 0.2, "front", 3),
    ("adapkooppc", 0.2, "random", 1),
    ("adapkooppc", 0.3, "uniform", 2),
    ("adapkooppc", 0.2, "rear", 3),
    ("deep_lcc", 0.2, "random", 1),
]


@pytest.mark.parametrize("controller,pen,placement,seed", CASES)
def test_no_collision_under_hard_brake(tmp_path, controller, pen, placement, seed):
    sc = scenario_from_dict(
        {
            "name": f"brake_{controller}",
            "seed": seed,
            "duration": 45 if controller != "deep_lcc" else 30,
            "vehicles": {"count": 15, "truck_share": 0.2, "penetration": pen, "placement": placement},
            "head": BRAKE,
            "controller": {"type": controller},
            "outputs": {"plots": False, "fcd": False, "parquet": False},
        }
    )
    m = run_scenario(sc, tmp_path / "run", progress=False)
    assert m["partial"] is False
    assert m["collisions"] == 0
    assert m["emergency_brakes_cav"] == 0  # SUMO's notion: deceleration at emergencyDecel (9 m/s^2)
    assert m["max_abs_accel"] < 9.0
    assert m["min_gap"] > 0
    # interventions and hard braking (>= 6 m/s^2) are counted and reported, not asserted:
    # the jerk-limited MPCs that hold the leader speed constant brake late and hard here
    assert isinstance(m["safety_interventions"], int) and isinstance(m["hard_brakes_cav"], int)
