"""The control baselines in real SUMO on the paper's small scenario (shortened), plus
their parameter checks and DeeP-LCC's SUMO data collection."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from koopsumo.config import load_scenario
from koopsumo.control.base import available, make_controller
from koopsumo.errors import ConfigError
from koopsumo.runtime import run_scenario

BASELINES = ["basic_mpc", "lti_mpc", "deep_lcc"]


@pytest.fixture(scope="module")
def cache_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("deep_lcc_cache")


def _params(name: str, cache) -> dict:
    return {"data": {"cache_dir": str(cache)}} if name == "deep_lcc" else {}


def test_baselines_are_registered() -> None:
    assert set(BASELINES) <= set(available())


@pytest.mark.parametrize("name", BASELINES)
def test_baseline_runs_small_scenario_without_collisions(name, small_yaml, tmp_path, cache_dir) -> None:
    # deep_lcc solves a 1172-variable QP per step (~0.1-0.4 s here): a shorter run
    duration = 18 if name == "deep_lcc" else 30
    sc = load_scenario(
        small_yaml,
        [
            f"controller.type={name}",
            f"duration={duration}",
            "outputs.plots=false",
            "outputs.fcd=false",
            "outputs.parquet=false",
        ],
    )
    sc.controller.params.update(_params(name, cache_dir))
    m = run_scenario(sc, tmp_path / name, progress=False)
    assert m["collisions"] == 0
    assert not m.get("partial")
    assert m.get("controller_errors", 0) == 0
    assert m["solver_failures"] == 0
    assert m["min_gap"] > 20.0
    assert m["max_abs_accel"] < 3.0
    assert 0.0 < m["v_std"] < 3.0
    assert m["controller_ms"]["total"]["median"] > 0.0
    # the controller drove the CAVs (``none``, which passes every threshold above, does
    # not): a command on every CAV step, applied as given apart from safety-filter steps.
    # What tells each controller apart from none and from trivial policies in closed
    # loop: tests/test_baselines_closed_loop.py.
    cav = pd.read_csv(tmp_path / name / "trajectories.csv").query("role == 'cav'")
    assert cav.command.notna().all()
    assert np.isclose(cav.command, cav.applied).mean() > 0.95
    if name == "deep_lcc":
        r = m["hankel_rank"]
        assert r["inputs"] == r["inputs_rows"]  # persistently exciting data
        assert r["columns"] >= r["full_rows"]


def test_deep_lcc_data_are_cached_and_keyed(small_yaml, cache_dir) -> None:
    sc = load_scenario(small_yaml)
    a = make_controller("deep_lcc", {"data": {"cache_dir": str(cache_dir), "T": 200}, "t_ini": 8, "horizon": 21}, sc)
    assert not a.data_cached
    b = make_controller("deep_lcc", {"data": {"cache_dir": str(cache_dir), "T": 200}}, sc)
    assert b.data_cached and b.data_path == a.data_path
    c = make_controller("deep_lcc", {"data": {"cache_dir": str(cache_dir), "T": 200, "seed": 99}}, sc)
    assert c.data_path != a.data_path
    # the head speed of step j+1 is v* + eps(j); CAV inputs are persistently exciting
    z = np.load(a.data_path)
    assert z["u"].shape == (200, 2) and np.abs(z["eps"]).max() <= 1.0
    assert 0.4 < z["u"].std() < 0.8


@pytest.mark.parametrize(
    "name,params",
    [
        ("lti_mpc", {"horizon": 0}),
        ("lti_mpc", {"bounds": {"u_min": 3.0}}),
        ("lti_mpc", {"bogus": 1}),
        ("basic_mpc", {"weights": {"r_u": -1.0}}),
        ("basic_mpc", {"horizon": "ten"}),
        ("deep_lcc", {"data": {"T": 20}}),
        ("deep_lcc", {"weights": {"lambda_g": 0.0}}),
    ],
)
def test_bad_parameters_raise_config_error(name, params, small_yaml) -> None:
    sc = load_scenario(small_yaml)
    with pytest.raises(ConfigError) as exc:
        make_controller(name, params, sc)
    msg = str(exc.value)
    assert "\n" not in msg and "controller.params." in msg and "allowed" in msg
