"""The real SUMO: IDM physics, string stability, determinism, output consistency."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.runtime import run_scenario


def idm_accel(p, v, s, dv):
    s_star = p.s0 + np.maximum(0.0, v * p.T - v * dv / (2 * np.sqrt(p.a * p.b)))
    return p.a * (1 - (v / p.v0) ** p.delta - (s_star / s) ** 2)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("small") / "run"
    sc = load_scenario("sumo_scenarios/small.yaml", ["duration=40"])
    m = run_scenario(sc, out, progress=False)
    return sc, out, m


def test_outputs_complete(small_run):
    _, out, m = small_run
    for f in [
        "trajectories.csv",
        "trajectories.parquet",
        "fcd.xml",
        "metrics.json",
        "timings.csv",
        "scenario.resolved.yaml",
        "time_space.png",
        "evolution.png",
        "run.sumocfg",
        "net.net.xml",
        "routes.rou.xml",
    ]:
        assert (out / f).is_file(), f
    assert not any(p.name.startswith(".") for p in out.parent.iterdir())
    assert m["partial"] is False and m["collisions"] == 0
    # the resolved scenario re-runs the same platoon
    sc2 = load_scenario(out / "scenario.resolved.yaml")
    assert [v.vid for v in sc2.platoon()] == [v.vid for v in small_run[0].platoon()]


def test_hdvs_follow_the_idm_formula(small_run):
    sc, out, _ = small_run
    t = pd.read_parquet(out / "trajectories.parquet")
    checked = 0
    for _vid, g in t[t["role"] == "hdv"].groupby("id"):
        g = g.sort_values("t")
        p = sc.vtypes.car if g["type"].iloc[0] == "car" else sc.vtypes.truck
        v, s = g["speed"].to_numpy(), g["gap"].to_numpy()
        dv = g["leader_speed"].to_numpy() - v
        realised = np.diff(v) / sc.dt
        np.testing.assert_allclose(realised, idm_accel(p, v, s, dv)[:-1], atol=1e-9)
        checked += 1
    assert checked == 8


def test_csv_fcd_metrics_agree(small_run):
    sc, out, m = small_run
    csv = pd.read_csv(out / "trajectories.csv")
    ids = set(csv["id"])
    assert len(ids) == 11 == m["n_vehicles"] + 1
    root = ET.parse(out / "fcd.xml").getroot()
    steps = root.findall("timestep")
    fcd_ids = {v.get("id") for s in steps for v in s.findall("vehicle")}
    assert fcd_ids == ids
    assert abs(float(steps[-1].get("time")) - csv["t"].max()) <= sc.dt + 1e-9
    assert abs(m["duration_s"] - csv["t"].max()) < 1e-6
    after = csv[(csv["role"] != "head") & (csv["t"] >= 4.8)]
    assert m["v_std"] == pytest.approx(after["speed"].std(ddof=0), rel=1e-4)
    assert m["h_std"] == pytest.approx(after["gap"].std(ddof=0), rel=1e-4)
    # FCD speed of one vehicle equals the CSV at the same state (FCD labels it one step earlier)
    f = {
        float(s.get("time")): float(v.get("speed"))
        for s in steps
        for v in s.findall("vehicle")
        if v.get("id") == "car_3"
    }
    c = csv[csv["id"] == "car_3"].set_index("t")["speed"]
    matched = [abs(f[round(tt - sc.dt, 2)] - c[tt]) for tt in c.index[5:50] if round(tt - sc.dt, 2) in f]
    assert matched and max(matched) < 1e-4


def test_same_seed_identical(tmp_path):
    data = {
        "name": "det",
        "seed": 3,
        "duration": 15,
        "vehicles": {"count": 12, "penetration": 0.25, "truck_share": 0.3, "placement": "random"},
        "outputs": {"plots": False, "fcd": False, "parquet": False},
    }
    a = run_scenario(scenario_from_dict(data), tmp_path / "a", progress=False)
    b = run_scenario(scenario_from_dict(data), tmp_path / "b", progress=False)
    ta = pd.read_csv(tmp_path / "a" / "trajectories.csv")
    tb = pd.read_csv(tmp_path / "b" / "trajectories.csv")
    pd.testing.assert_frame_equal(ta, tb)
    assert a["v_std"] == b["v_std"]


def _amplitude(t, v, omega):
    X = np.stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)], axis=1)
    c, *_ = np.linalg.lstsq(X, v, rcond=None)
    return float(np.hypot(c[0], c[1]))


def _discrete_idm_gain(omega: float, dt: float = 0.12, v: float = 25.0) -> float:
    """|G(e^{j omega dt})| of one HDV behind a leader, IDM linearised at v (docs/DESIGN.md).

    Derived here, independently of koopsumo's code, from the paper's car parameters and
    SUMO's Euler update: a_k = a1 s_k - a2 v_k + a3 vl_k, v_{k+1} = v_k + dt a_k,
    s_{k+1} = s_k + dt (vl_{k+1} - v_{k+1}) (positions advance with the new speed). In
    the z domain: G(z) = (dt^2 a1 z + dt a3 (z - 1)) / ((z - 1)(z - 1 + dt a2) + dt^2 a1 z).
    """
    a, b, s0, T, v0, delta = 1.13, 4.0, 8.16, 1.13, 35.96, 4
    s_eq = (s0 + T * v) / np.sqrt(1 - (v / v0) ** delta)
    a1 = 2 * a * (s0 + T * v) ** 2 / s_eq**3
    a3 = np.sqrt(a / b) * v * (s0 + T * v) / s_eq**2
    a2 = a3 + a * delta * v ** (delta - 1) / v0**delta + 2 * a * T * (s0 + T * v) / s_eq**2
    z = np.exp(1j * omega * dt)
    return float(abs((dt**2 * a1 * z + dt * a3 * (z - 1)) / ((z - 1) * (z - 1 + dt * a2) + dt**2 * a1 * z)))


@pytest.mark.parametrize("omega", [0.1667, 0.1])
def test_string_stability_matches_linear_theory(tmp_path, omega):
    """Homogeneous cars, 0.3 m/s sinusoid: each follower's amplitude ratio = |G|.

    The expectation is the discrete-time linear theory above (0.9774 at 0.1667 rad/s,
    1.0211 at 0.1 rad/s; the continuous-time values are 0.9747 / 1.0213). SUMO 1.28
    measures 0.9786 / 1.0222: 0.0011-0.0012 above the theory at both frequencies (a small
    offset of SUMO's update that this derivation does not model). Tolerance 0.0015: a 5 %
    change of the cars' time headway T moves the gain by 0.007 at 0.1667 rad/s, so a
    wrong vType, step or parameter mapping fails here; at 0.1 rad/s the test checks that
    the band is string-unstable (gain > 1) with the theory's size.
    """
    period = 2 * np.pi / omega
    n = 6
    sc = scenario_from_dict(
        {
            "name": "ss",
            "duration": 12 * period,
            "vehicles": {"count": n},
            "head": {"type": "sinusoid", "v0": 25, "amplitude": 0.3, "omega": omega, "t_start": 0},
            "outputs": {"plots": False, "fcd": False, "parquet": True},
        }
    )
    run_scenario(sc, tmp_path / "ss", progress=False)
    t = pd.read_parquet(tmp_path / "ss" / "trajectories.parquet")
    t0 = 7 * period  # transient gone
    amps = []
    for vid in ["head"] + [f"car_{i}" for i in range(1, n + 1)]:
        g = t[(t["id"] == vid) & (t["t"] >= t0)]
        amps.append(_amplitude(g["t"].to_numpy(), g["speed"].to_numpy(), omega))
    ratios = np.array(amps[1:]) / np.array(amps[:-1])
    np.testing.assert_allclose(ratios, _discrete_idm_gain(omega), atol=0.0015)
    if omega < 0.142:  # inside the cars' unstable band: every follower amplifies
        assert np.all(ratios > 1.0)


def test_large_platoon_uncontrolled(tmp_path, large_yaml):
    """50 vehicles, paper sinusoid, 180 s: per-vehicle speed std head to tail (README)."""
    sc = load_scenario(large_yaml, ["outputs.plots=false", "outputs.fcd=false"])
    m = run_scenario(sc, tmp_path / "large", progress=False)
    per = m["v_std_per_vehicle"]
    assert len(per) == 51
    # head: 5 sin(w t) over 175 s has std ~ 5/sqrt(2)
    assert per[0] == pytest.approx(5 / np.sqrt(2), abs=0.1)
    assert m["collisions"] == 0 and m["partial"] is False
    assert 1.0 < m["v_std"] < 5.0
    (tmp_path / "per_vehicle.json").write_text(json.dumps(per))
