"""Faults of controllers, observations, SUMO and input never crash a run or lose safety.

Each test fails when its protection (the controller guard, the safety filter, the
early-end handling, the atomic outputs) is removed.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.control.base import ZeroTimingMixin, register
from koopsumo.control.safety import SafetyFilter
from koopsumo.errors import ConfigError, KoopsumoError, SimulationError
from koopsumo.runtime import run_scenario
from koopsumo.sim import session as session_mod

QUIET = {"plots": False, "fcd": False, "parquet": False}


@register("_test_faulty")
class Faulty(ZeroTimingMixin):
    """Raises, returns NaN and absurd speeds in turn."""

    name = "_test_faulty"

    def __init__(self, params, scenario=None):
        self.k = 0

    def reset(self, obs):
        pass

    def act(self, obs):
        self.k += 1
        cavs = [v for v, c in zip(obs.ids, obs.is_cav, strict=False) if c]
        if self.k % 7 == 0:
            raise RuntimeError("solver exploded")
        if self.k % 5 == 0:
            return {v: float("nan") for v in cavs}
        if self.k % 3 == 0:
            return {v: 80.0 for v in cavs}
        return {v: float(obs.speed[list(obs.ids).index(v)]) for v in cavs}


@register("_test_rammer")
class Rammer(ZeroTimingMixin):
    """Accelerates at 6 m/s^2 into its leader, every step."""

    name = "_test_rammer"

    def __init__(self, params, scenario=None):
        pass

    def reset(self, obs):
        pass

    def act(self, obs):
        return {v: float(obs.speed[i] + 6.0 * obs.dt) for i, v in enumerate(obs.ids) if obs.is_cav[i]}


def _small(tmp_path, **over):
    data = {
        "name": "rel",
        "duration": 30,
        "vehicles": {
            "order": [
                {"role": "cav"},
                {"role": "hdv"},
                {"role": "hdv", "type": "truck"},
                {"role": "cav"},
                {"role": "hdv"},
            ]
        },
        "outputs": QUIET,
    }
    data.update(over)
    return scenario_from_dict(data, tmp_path)


def test_controller_faults_fall_back_safely(tmp_path):
    m = run_scenario(_small(tmp_path, controller={"type": "_test_faulty"}), tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0
    assert m["controller_errors"] > 0 and m["nonfinite_commands"] > 0
    assert m["controller_first_error"]
    assert m["safety_interventions"] > 0 and m["safety_nonfinite_commands"] > 0


def test_safety_filter_prevents_collision_and_removing_it_does_not(tmp_path):
    m = run_scenario(_small(tmp_path, controller={"type": "_test_rammer"}), tmp_path / "a", progress=False)
    assert m["collisions"] == 0 and m["safety_interventions"] > 0
    assert m["min_gap"] > 0
    unsafe = _small(tmp_path, controller={"type": "_test_rammer"}, safety={"enabled": False})
    m2 = run_scenario(unsafe, tmp_path / "b", progress=False)
    assert m2["collisions"] > 0  # the protection is what kept the first run safe


def test_safe_speed_formula():
    f = SafetyFilter(b_safe=4.0, min_gap=2.0, reaction=0.0)
    # leader stopped 20 m ahead: v_safe^2 = 2 b (h - margin)
    assert f.safe_speed(20.0, 0.0, 0.0, 0.0) == pytest.approx(math.sqrt(2 * 4 * 18))
    v, changed = f.filter(float("inf"), 10.0, 50.0, 10.0, 0.12)
    assert changed and v <= 10.0


def test_nonfinite_observation_is_caught(tmp_path, monkeypatch):
    orig = session_mod.SumoSession.observe

    def observe(self):
        obs = orig(self)
        if 10.0 < obs.t < 11.0:
            obs.gap[2] = np.nan
        return obs

    monkeypatch.setattr(session_mod.SumoSession, "observe", observe)
    m = run_scenario(_small(tmp_path, controller={"type": "_test_rammer"}), tmp_path / "o", progress=False)
    assert m["nonfinite_observations"] > 0 and m["collisions"] == 0 and m["partial"] is False


def test_vehicle_removed_mid_run_is_an_event(tmp_path, monkeypatch):
    orig = session_mod.SumoSession.step

    def step(self):
        orig(self)
        if abs(self.time - 12.0) < 1e-6:
            self.traci.vehicle.remove("hdv_2" if "hdv_2" in self.all_ids else "car_2")

    monkeypatch.setattr(session_mod.SumoSession, "step", step)
    m = run_scenario(_small(tmp_path, controller={"type": "_test_rammer"}), tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0
    assert any(e["event"] == "vehicle_lost" and e["id"] == "car_2" for e in m["events"])


def test_sumo_failing_to_start_is_a_clear_error(tmp_path, monkeypatch):
    from koopsumo.sim import network

    def broken(folder, length_m, speed_limit):
        p = Path(folder) / "net.net.xml"
        p.write_text("<net><edge id='x'")  # truncated
        return p

    monkeypatch.setattr(network, "write_network", broken)
    with pytest.raises(SimulationError) as ei:
        run_scenario(_small(tmp_path), tmp_path / "o", progress=False)
    assert "\n" not in str(ei.value) and "SUMO failed to start" in str(ei.value)
    assert not (tmp_path / "o").exists() and not (tmp_path / ".o.partial").exists()


def test_simulation_ending_early_is_marked_partial(tmp_path):
    sc = _small(tmp_path, road={"length": 400}, duration=60)
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["partial"] is True and "ended early" in m["error"]
    saved = json.loads((tmp_path / "o" / "metrics.json").read_text())
    assert saved["partial"] is True


# ---- input faults: random scenario documents never end in a traceback ------------------
KEYS = [
    "name",
    "seed",
    "dt",
    "duration",
    "initial_speed",
    "road",
    "vtypes",
    "vehicles",
    "head",
    "controller",
    "safety",
    "outputs",
    "bogus",
]
scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-1000, 100000), st.floats(allow_nan=True), st.text(max_size=8)
)
values = st.recursive(
    scalars,
    lambda c: st.one_of(
        st.lists(c, max_size=3),
        st.dictionaries(
            st.sampled_from(KEYS + ["type", "count", "order", "penetration", "placement", "length", "a", "file"]),
            c,
            max_size=4,
        ),
    ),
    max_leaves=8,
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(st.sampled_from(KEYS), values, max_size=6))
def test_random_scenarios_never_traceback(tmp_path_factory, doc):
    try:
        scenario_from_dict(doc, tmp_path_factory.getbasetemp())
    except ConfigError as exc:
        assert "\n" not in str(exc) and str(exc)


@settings(max_examples=60, deadline=None)
@given(
    st.dictionaries(
        st.sampled_from(["count", "penetration", "truck_share", "placement", "deployed", "seed"]),
        st.one_of(st.integers(-5, 60), st.floats(-1, 2, allow_nan=False), st.sampled_from(["front", "rear", "x"])),
        min_size=1,
    )
)
def test_random_vehicle_blocks(tmp_path_factory, vehicles):
    try:
        sc = scenario_from_dict({"vehicles": vehicles, "duration": 10})
        sc.platoon()
    except ConfigError as exc:
        assert "\n" not in str(exc)


def test_truncated_and_binary_scenario_files(tmp_path):
    (tmp_path / "bin.yaml").write_bytes(b"\x00\xff\xfe garbage \x00")
    (tmp_path / "trunc.yaml").write_text("vehicles:\n  count: 10\n  order: [")
    (tmp_path / "list.yaml").write_text("- 1\n- 2\n")
    for f in ["bin.yaml", "trunc.yaml", "list.yaml"]:
        with pytest.raises(ConfigError) as ei:
            load_scenario(tmp_path / f)
        assert "\n" not in str(ei.value)


class _Payload:
    """Unpickling this creates a marker file: proof that code ran."""

    def __init__(self, marker: str) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (Path(self.marker),))


def test_loading_a_model_executes_no_code(tmp_path):
    import pickle
    import shutil

    from koopsumo.errors import DataError
    from koopsumo.models.export import load_model

    root = Path(__file__).resolve().parents[1] / "trained_models" / "_dev_random"
    bad = tmp_path / "evil"
    shutil.copytree(root, bad)
    marker = tmp_path / "code_ran"
    (bad / "model.safetensors").write_bytes(pickle.dumps(_Payload(str(marker))))
    with pytest.raises(DataError) as ei:
        load_model(bad)
    assert "\n" not in str(ei.value)
    assert not marker.exists()
    # a pickle beside valid weights is never opened either
    shutil.rmtree(bad)
    shutil.copytree(root, bad)
    (bad / "model.pt").write_bytes(pickle.dumps(_Payload(str(marker))))
    (bad / "extra.pkl").write_bytes(pickle.dumps(_Payload(str(marker))))
    load_model(bad, backend="numpy")
    assert not marker.exists()


def test_own_network_broken_file_is_a_clear_error(tmp_path):
    """A user's truncated network: one-line error, not a crash of the process."""
    (tmp_path / "my.net.xml").write_text("<net version='1.20'><edge id='a'")
    (tmp_path / "my.rou.xml").write_text("<routes></routes>")
    sc = scenario_from_dict(
        {
            "name": "own",
            "duration": 10,
            "sumo": {"net": "my.net.xml", "routes": ["my.rou.xml"], "cav": {"vtype": "cav"}},
        },
        tmp_path,
    )
    with pytest.raises(KoopsumoError) as ei:
        run_scenario(sc, tmp_path / "out", progress=False)
    assert "\n" not in str(ei.value)
    assert not (tmp_path / "out" / "metrics.json").exists()


# ---- model and solver faults in the closed loop (issue 7.2, 7.3) ------------------------
class _Perturbed:
    """A loaded model with perturbed A, B or C (badly wrong predictions)."""

    def __init__(self, base, which: str) -> None:
        self._base = base
        self.P, self.dt, self.d, self.name = base.P, base.dt, base.d, f"{base.name}-{which}"
        self.card = base.card
        rng = np.random.default_rng(0)
        self.A, self.B, self.C = base.A.copy(), base.B.copy(), base.C.copy()
        if which == "A":
            self.A = self.A * 1.05 + 0.01 * rng.standard_normal(self.A.shape)  # unstable
        elif which == "B":
            self.B = -10.0 * self.B
        else:
            self.C = self.C[[1, 0, 2]] * 3.0

    def encode(self, x):
        return self._base.encode(x)


@pytest.mark.parametrize("which", ["A", "B", "C"])
def test_badly_wrong_model_never_unsafe(tmp_path, which):
    from koopsumo.control import adapkooppc as ak
    from koopsumo.models.export import load_model

    base = load_model(Path(__file__).resolve().parents[1] / "trained_models" / "AdapKoopnet")
    name = f"_test_perturbed_{which}"
    register(name)(lambda params, scenario: ak.AdapKoopPC({}, scenario, model=_Perturbed(base, which)))
    sc = _small(tmp_path, controller={"type": name}, duration=40)
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0 and m["min_gap"] > 2.0
    assert m["emergency_brakes_cav"] == 0


def test_out_of_distribution_drivers_stay_safe(tmp_path):
    """Trucks and a very different driver behind CAVs (the model saw IDM cars/trucks
    around the paper's values): may control worse, never unsafe."""
    order = [
        {"role": "cav"},
        {"role": "hdv", "type": "truck", "idm": {"T": 2.6, "a": 0.5, "s0": 4.0}},
        {"role": "hdv", "idm": {"T": 0.6, "a": 2.5, "b": 1.5}},
        {"role": "cav"},
        {"role": "hdv", "type": "truck"},
        {"role": "hdv", "type": "truck"},
    ]
    sc = _small(tmp_path, controller={"type": "adapkooppc"}, duration=40, vehicles={"order": order})
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0 and m["emergency_brakes_cav"] == 0


@pytest.mark.parametrize("params", [{"max_iter": 1}, {"time_limit": 1e-7}])
def test_unsolved_qp_falls_back_and_is_counted(tmp_path, params):
    sc = _small(tmp_path, controller={"type": "adapkooppc", "params": params}, duration=30)
    m = run_scenario(sc, tmp_path / "o", progress=False)
    assert m["partial"] is False and m["collisions"] == 0
    assert m["solver_failures"] > 0
