"""SUMO training-data generator (issue 14, item 1): 0-35 m/s with full stops and restarts,
wide driver populations, several SUMO car-following models (real SUMO runs, short)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from koopsumo.data.drivers import CF_MODELS, stopgo_trace, vtype_line
from koopsumo.sim.generator import GeneratorConfig, run_scenario, scenario_parts


def test_stopgo_trace_stops_and_restarts() -> None:
    _t, v = stopgo_trace(np.random.default_rng(0), 120.0, 35.0)
    assert v.min() == 0.0 and v.max() <= 35.0
    stopped = v == 0.0
    restarts = np.flatnonzero(stopped[:-1] & ~stopped[1:])
    assert len(restarts) >= 2  # several stops, each followed by a restart
    assert np.max(np.abs(np.diff(v))) / 0.1 <= 3.5 + 1e-9  # physical accelerations


def test_vtype_line_switches_model_and_replaces_existing_attributes() -> None:
    line = '<vType id="vt_car_1" carFollowModel="IDM" accel="1" tau="1.2" sigma="0"/>'
    out = vtype_line(line, "Krauss", {"sigma": 0.4})
    assert 'carFollowModel="Krauss"' in out and 'sigma="0.4"' in out and out.count("sigma=") == 1


def _cfg(**kw) -> GeneratorConfig:
    base = dict(
        seed=2,
        n_scenarios=4,
        duration=40.0,
        vehicles_per_scenario=5,
        wide_drivers=True,
        cf_mix={m: 1.0 for m in CF_MODELS},
        head_mix={"stopgo": 1.0},
        full_stop_share=1.0,
        speed_range=(0.0, 35.0),
    )
    return GeneratorConfig(**{**base, **kw})


def test_wide_generator_runs_every_model_and_full_stops(tmp_path: Path) -> None:
    pytest.importorskip("libsumo")
    cfg = _cfg()
    models, speeds = set(), []
    for k in range(2):
        data, extras = scenario_parts(cfg, k)
        assert data == scenario_parts(cfg, k)[0]  # seeded
        models |= {m for m, _ in extras["cf"].values()}
        folder = tmp_path / str(k)
        folder.mkdir()
        ev = run_scenario(data, folder, extras)
        assert ev.event_id.nunique() == 5 and len(ev) == 5 * round(40.0 / 0.12)
        routes = (folder / "routes.rou.xml").read_text()
        for vid, (model, _) in extras["cf"].items():
            assert f'<vType id="vt_{vid}" carFollowModel="{model}"' in routes
        speeds.append(ev.v.to_numpy())
    v = np.concatenate(speeds)
    assert len(models) >= 4
    assert v.min() < 0.1 and v.max() > 15.0  # full stops and restarts to speed
    with pytest.raises(Exception, match="cf_mix"):
        scenario_parts(_cfg(cf_mix={"Wiedemann99": 1.0}), 0)


@pytest.mark.parametrize(
    "model,attr,values",
    [
        ("W99", "cc1", (0.9, 2.0)),
        ("EIDM", "treaction", (0.0, 1.0)),
        ("Krauss", "sigma", (0.0, 0.8)),
        ("ACC", "gapClosingControlGainSpeed", (0.4, 1.2)),
        ("ACC", "collisionAvoidanceGainSpace", (0.1, 0.4)),
    ],
)
def test_model_attributes_are_read_by_sumo(model: str, attr: str, values: tuple, tmp_path: Path) -> None:
    """Changing one model-specific attribute changes the simulated following: the names
    are ones SUMO reads (SUMO ignores unknown vType attributes silently)."""
    pytest.importorskip("libsumo")
    cfg = _cfg(head_mix={"brake": 1.0}, vehicles_per_scenario=1)
    data, extras = scenario_parts(cfg, 0)
    gaps = []
    vid = next(iter(extras["cf"]))
    for j, val in enumerate(values):
        ex = {"trace": None, "cf": {vid: (model, {attr: val})}}
        folder = tmp_path / f"{j}"
        folder.mkdir()
        gaps.append(run_scenario(data, folder, ex).h.to_numpy())
    assert np.max(np.abs(gaps[0] - gaps[1])) > 0.05


def test_excite_head_changes_acceleration_often_and_names_its_events() -> None:
    """``excite`` heads (persistent excitation, the leader-step response of issue 14): a
    random head whose acceleration is redrawn every 0.4-2 s, up to 2.5 m/s^2; ``name``
    gives the scenarios (and so the events) their own prefix, so that two generated sets
    mix without clashing ids and count as two training sources."""
    from koopsumo.models.training import _source_name

    cfg = _cfg(head_mix={"excite": 1.0}, name="exc")
    holds, amax = [], []
    for k in range(6):
        data, _ = scenario_parts(cfg, k)
        assert data["name"] == f"exc{k:04d}" and data["head"]["type"] == "random"
        holds.append(data["head"]["hold"])
        amax.append(data["head"]["amax"])
    assert 0.4 <= min(holds) and max(holds) <= 2.0 and max(amax) <= 2.5 and max(amax) > 1.5
    assert scenario_parts(_cfg(head_mix={"random": 1.0}), 0)[0]["head"]["hold"] >= 1.0
    assert _source_name("sumo:exc0003:2-1") == "sumo-exc"
    assert _source_name("sumo:gen0003:2-1") == "sumo" and _source_name("field:zz_h22:0") == "field"
    with pytest.raises(Exception, match="name"):
        _cfg(name="Exc-1")
