"""Every config path that merges values is validated again, and every place that picks
"the head" or "the leader" picks it by role or chain position, not by an accident of order."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from pydantic import ValidationError

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.control.safety import SafetyFilter
from koopsumo.errors import ConfigError
from koopsumo.metrics import trajectory_metrics

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "sumo_scenarios" / "small.yaml"


# ---- merges ---------------------------------------------------------------------------
def test_assignment_after_loading_is_validated():
    sc = load_scenario(SMALL)
    for key, bad in (("duration", -1.0), ("seed", "x"), ("dt", math.nan)):
        with pytest.raises(ValidationError):
            setattr(sc, key, bad)
    with pytest.raises(ValidationError):
        sc.vtypes.car.T = 0.0


def test_per_vehicle_override_is_merged_and_validated():
    base = yaml.safe_load(SMALL.read_text())
    order = [{"type": "car", "role": "hdv", "idm": {"T": 2.0}}, {"type": "car", "role": "cav"}]
    sc = scenario_from_dict({**base, "vehicles": {"order": order}}, base_dir=SMALL.parent)
    first, second = sc.platoon()
    assert first.idm.T == 2.0 and first.idm.a == sc.vtypes.car.a and first.custom
    assert second.idm == sc.vtypes.car and not second.custom
    with pytest.raises(ConfigError, match=r"vehicles.order.0.idm.T: 0 is not allowed; allowed: > 0"):
        scenario_from_dict({**base, "vehicles": {"order": [{"idm": {"T": 0}}]}}, base_dir=SMALL.parent)


def test_initial_speed_auto_is_a_valid_speed(tmp_path):
    (tmp_path / "tr.csv").write_text("t,speed\n0,12.5\n10,13\n")
    base = yaml.safe_load(SMALL.read_text())
    sc = scenario_from_dict(
        {**base, "initial_speed": "auto", "head": {"type": "trace", "file": "tr.csv"}}, base_dir=tmp_path
    )
    assert sc.initial_speed == 12.5


def test_sweep_set_and_cases_are_validated_per_run(tmp_path):
    from koopsumo.sweeps.spec import expand_sweep

    raw = {"name": "m", "base": str(SMALL), "set": {"duration": 30}, "cases": [{"duration": -3}]}
    with pytest.raises(ConfigError, match=r"sweep run 0 \(duration=-3\): duration: -3 is not allowed"):
        expand_sweep(raw, tmp_path, check_controllers=False)


def test_training_and_generator_overrides_are_validated(tmp_path, capsys):
    from koopsumo.models.config import load_run_config
    from koopsumo.sim.generator import main as gen

    cfg = {
        "name": "t",
        "variant": "AdapKoopnet",
        "data": {"type": "events", "path": "e.parquet"},
        "training": {"epochs": 1},
    }
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match=r"training.epochs: 0 is not allowed"):
        load_run_config(tmp_path / "t.yaml", {"training.epochs": 0})
    with pytest.raises(ConfigError, match=r"training.nonsense: unknown key"):
        load_run_config(tmp_path / "t.yaml", {"training.nonsense": 1})
    (tmp_path / "g.yaml").write_text("n_scenarios: 1\n")
    assert gen([str(tmp_path / "g.yaml"), "--set", "truck_share=2"]) == 2
    assert "truck_share: 2 is not allowed; allowed: <= 1" in capsys.readouterr().err


# ---- the head and the leader ------------------------------------------------------------
def test_safety_leader_is_the_one_before_in_the_chain_whatever_the_command_order():
    speed = np.array([10.0, 20.0, 30.0, 15.0])
    gap = np.array([math.inf, 6.0, 9.0, 12.0])
    idx = {"h": 0, "a": 1, "b": 2, "c": 3}
    cmds = {"c": 16.0, "a": 21.0, "b": 31.0}
    one = {
        vid: SafetyFilter().filter_kind(v, speed[idx[vid]], gap[idx[vid]], speed[idx[vid] - 1], 0.1)[0]
        for vid, v in cmds.items()
    }
    for order in (["a", "b", "c"], ["c", "b", "a"], ["b", "c", "a"]):
        out = SafetyFilter().filter_many({k: cmds[k] for k in order}, idx, speed, gap, 0.1)
        assert out == pytest.approx(one)


def test_the_chains_first_vehicle_never_takes_the_last_as_its_leader():
    speed = np.array([20.0, 20.0, 0.0])  # the last vehicle stands
    gap = np.array([8.0, 30.0, 5.0])  # the first one has a leader 8 m ahead, outside the chain
    out = SafetyFilter().filter_many({"x": 20.0}, {"x": 0}, speed, gap, 0.1)
    # against a leader at its own speed (20 m/s, h' = 8): no cap is needed
    v_safe = -0.48 + math.sqrt(0.48**2 + 20.0**2 + 2 * 4.0 * (8.0 - 2.0))
    assert v_safe > 20.0 and out["x"] == 20.0  # a standing leader (speed[-1]) would have braked it


def test_metrics_leave_out_the_head_by_role_not_by_row_order():
    rows = []
    for t in np.arange(0, 10, 0.5):  # the head (first in each step's rows only by chance) swings by 5 m/s
        rows += [
            (t, "f1", "hdv", 20 + np.sin(t), 10.0, 25.0),
            (t, "head", "head", 25 + 5 * np.sin(t), np.nan, np.nan),
            (t, "f2", "cav", 20.0, 12.0, 20.0),
        ]
    traj = pd.DataFrame(rows, columns=["t", "id", "role", "speed", "gap", "leader_speed"])
    traj["accel"] = 0.0
    shuffled = traj.sample(frac=1.0, random_state=0).reset_index(drop=True)
    a, b = trajectory_metrics(traj, 0.0), trajectory_metrics(shuffled, 0.0)
    followers = traj[traj["role"] != "head"]["speed"].to_numpy()
    assert a["v_std"] == pytest.approx(float(np.std(followers))) == b["v_std"]  # pooled, ddof 0
    assert a["h_std"] == pytest.approx(1.0)  # gaps 10 and 12, half each: std 1
