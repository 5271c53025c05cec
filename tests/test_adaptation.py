"""Online adaptation per driver (issue 14, item 3): the RLS adapter, the predictor with
per-vehicle blocks, and the controller option; convergence checked in real SUMO."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest

from koopsumo.config import CAR, load_scenario, scenario_from_dict
from koopsumo.errors import ConfigError
from koopsumo.predictor.adaptation import AdaptConfig, DriverAdapter
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.linear_idm import LinearIdmKoopman

DT = 0.12
ROOT = Path(__file__).resolve().parents[1]


def toy_model(a_row: tuple[float, ...] = (0.0, 0.0, 0.0, 0.95, 0.0), b_a: float = 0.0, d: int = 5):
    """Physics-structured (A, B) with s = [h, v, dv, a, 1]: fixed kinematic rows, a
    WRONG acceleration row (persistence), g = 1 a constant feature."""
    A = np.zeros((d, d))
    A[0, :2] = (1.0, -DT)
    A[1, 1], A[1, 3] = 1.0, DT
    A[2, 1], A[2, 3] = -1.0, -DT
    A[3, :5] = a_row
    A[4:, 4:] = np.eye(d - 4)
    B = np.zeros((d, 1))
    B[:3, 0] = (DT, 0.0, 1.0)
    B[3, 0] = b_a
    return A, B


def step_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, steps: int = 10) -> np.ndarray:
    """Speed after each step of a +1 m/s leader step from s = 0 (as the diagnosis script)."""
    s, out = np.zeros(A.shape[0]), []
    for _ in range(steps):
        s = A @ s + B[:, 0]
        out.append(C[1] @ s)
    return np.array(out)


# ---- the adapter -------------------------------------------------------------------------
def test_rejects_nan_outliers_and_gaps() -> None:
    A, B = toy_model()
    ad = DriverAdapter(A, B, DT)
    rng = np.random.default_rng(0)
    s = np.array([30.0, 20.0, 0.0, 0.0, 1.0])
    for k in range(60):  # a clean driver: a' = 0.3 dv
        s_new = s.copy()
        s_new[2] = rng.normal(0, 1)
        s_new[3] = 0.3 * s[2]
        assert ad.observe("x", s_new, k) == (k > 0)
        s = s_new
    theta = ad.theta("x")
    nan = s.copy()
    nan[3] = np.nan
    assert not ad.observe("x", nan, 60)  # NaN rejected
    assert not ad.observe("x", s, 61)  # no valid previous sample
    np.testing.assert_array_equal(ad.theta("x"), theta)
    assert ad.observe("x", s, 62)  # a valid transition again
    theta = ad.theta("x")
    bad = s.copy()
    bad[3] = 4.0  # a jump no driver of this kind makes: residual >> running scale
    assert not ad.observe("x", bad, 63)
    assert not ad.observe("x", s, 70)  # a skipped step is not a transition
    np.testing.assert_array_equal(ad.theta("x"), theta)
    assert ad.stats()["rejected"] >= 3


def test_eigenvalues_stay_bounded_on_adversarial_data() -> None:
    A, B = toy_model(a_row=(0.0, 0.0, 0.0, 0.9, 0.0))
    cfg = AdaptConfig(prior_samples=0.01, outlier_sigma=1e9)
    ad = DriverAdapter(A, B, DT, cfg)
    rng = np.random.default_rng(1)
    s = np.array([20.0, 15.0, 0.0, 0.0, 1.0])
    for k in range(400):  # explosive "driver": a' = 1.5 a + 0.5 h, i.e. unstable data
        nxt = s.copy()
        nxt[:3] = s[:3] + rng.normal(0, 0.5, 3)
        nxt[3] = float(np.clip(1.5 * s[3] + 0.05 * s[0] + rng.normal(0, 0.2), -7.9, 7.9))
        nxt[0] = max(nxt[0], 1.0)
        ad.observe("bad", nxt, k)
        s = nxt
    A_ad, _ = ad.matrices("bad")
    assert not np.allclose(A_ad[3], A[3])  # it did adapt
    assert np.max(np.abs(np.linalg.eigvals(A_ad))) <= 1.0 + cfg.rho_margin + 1e-9
    assert np.all(np.abs(ad.theta("bad") - ad.trained) <= np.array(cfg.max_change) + 1e-12)


def test_new_vehicle_starts_from_trained_row_and_forget_resets() -> None:
    A, B = toy_model()
    ad = DriverAdapter(A, B, DT)
    s = np.array([30.0, 20.0, 1.0, 0.0, 1.0])
    for k in range(50):
        s = s.copy()
        s[2] = np.sin(k / 3)
        s[3] = 0.4 * np.sin((k - 1) / 3)
        ad.observe("old", s, k)
    assert not np.allclose(ad.theta("old"), ad.trained)
    np.testing.assert_array_equal(ad.theta("new"), ad.trained)
    A_new, _B_new = ad.matrices("new")
    np.testing.assert_array_equal(A_new, A)
    ad.forget(["new"])
    np.testing.assert_array_equal(ad.theta("old"), ad.trained)  # left and came back: reset


def test_needs_physics_structured_model() -> None:
    m = LinearIdmKoopman(CAR.model_dump())
    with pytest.raises(ConfigError, match="physics-structured"):
        DriverAdapter(m.A, m.B, DT)
    with pytest.raises(ConfigError, match="reencode_every"):
        DriverAdapter.for_controller(*toy_model(), DT, {"adapt": True, "reencode_every": 2})
    assert DriverAdapter.for_controller(*toy_model(), DT, {"adapt": False}) is None


# ---- predictor with per-vehicle blocks --------------------------------------------------------
def test_per_vehicle_predictor_matches_rollout_and_shared() -> None:
    rng = np.random.default_rng(3)
    kinds = ("cav", "hdv", "hdv", "cav", "hdv")
    A0, B0 = toy_model(a_row=(0.02, -0.3, 0.1, 0.5, 0.4), b_a=0.25)
    C = np.eye(3, 5)
    As = np.stack([A0, toy_model(a_row=(0.05, -0.5, 0.0, 0.2, 0.8), b_a=0.45)[0], A0])
    Bs = np.stack([B0, toy_model(b_a=0.45)[1], B0])
    per = CondensedPredictor(kinds, As, Bs, C, DT, horizon=8, held=(0, 3))
    cav = rng.normal(size=(2, 3))
    hdv = rng.normal(size=(3, 5))
    v0 = np.array([20.0, 18.0])
    np.testing.assert_allclose(per.free_response(cav, hdv, v0), per.free_response_rollout(cav, hdv, v0), atol=1e-9)
    A_S, _B_S, C_S, w = per.stacked()
    S = per.pack_state(cav, hdv)
    np.testing.assert_allclose(C_S @ (A_S @ S + w @ v0), per.free_response_rollout(cav, hdv, v0)[:15], atol=1e-9)
    same = CondensedPredictor(kinds, np.stack([A0] * 3), np.stack([B0] * 3), C, DT, horizon=8, held=(0, 3))
    shared = CondensedPredictor(kinds, A0, B0, C, DT, horizon=8, held=(0, 3))
    np.testing.assert_allclose(same.gamma, shared.gamma, atol=1e-12)
    np.testing.assert_allclose(same.free_response(cav, hdv, v0), shared.free_response(cav, hdv, v0), atol=1e-9)
    assert not np.allclose(per.gamma, shared.gamma)


# ---- in SUMO ----------------------------------------------------------------------------------
def _sumo_driver_states(duration: float, idm: dict) -> tuple[list[np.ndarray], float]:
    """States [h, v, dv, a, 1] of one IDM car behind a sinusoidal head, per step, in SUMO."""
    pytest.importorskip("libsumo")
    from koopsumo.sim.session import SumoSession

    data = {
        "name": "adapt",
        "seed": 3,
        "dt": DT,
        "duration": duration,
        "initial_speed": 20.0,
        "vehicles": {"order": [{"type": "car", "role": "hdv", "idm": idm}]},
        "head": {"type": "sinusoid", "v0": 20.0, "amplitude": 3.0, "omega": 0.35, "t_start": 2.0},
        "controller": {"type": "none"},
        "outputs": {"fcd": False, "parquet": False, "plots": False},
    }
    states = []
    with tempfile.TemporaryDirectory() as tmp:
        sc = scenario_from_dict(data, base_dir=Path(tmp))
        with SumoSession(sc, Path(tmp)) as sim:
            for _ in range(sim.n_steps):
                obs = sim.observe()
                states.append(np.array([obs.gap[1], obs.speed[1], obs.dv[1], obs.accel[1], 1.0]))
                sim.step()
    return states, float(np.mean([s[1] for s in states]))


def test_converges_to_linearised_idm_in_sumo() -> None:
    idm = {"a": 1.5, "b": 3.0, "s0": 4.0, "T": 1.3, "v0": 33.0}
    states, v_mean = _sumo_driver_states(60.0, idm)
    A, B = toy_model()  # trained row: pure persistence, no reaction to the leader
    ad = DriverAdapter(A, B, DT, AdaptConfig(persistence=0.0))  # the IDM's structure
    for k, s in enumerate(states):
        ad.observe("car_1", s, k)
    A_ad, B_ad = ad.matrices("car_1")
    C = np.eye(3, 5)
    ref = LinearIdmKoopman({**CAR.model_dump(), **idm}, v_eq=v_mean, dt=DT)
    r_ref = step_response(ref.A, ref.B, ref.C)[-1]
    r_ad = step_response(A_ad, B_ad, C)[-1]
    r_0 = step_response(A, B, C)[-1]
    assert abs(r_0 - r_ref) > 0.5 * abs(r_ref)  # the trained row is far off
    assert abs(r_ad - r_ref) <= 0.3 * abs(r_ref), (r_ad, r_ref)  # within 30 % after 60 s
    # 1.8 s speed prediction with the measured leader speeds (the evaluator's metric)
    S = np.array(states)
    assert horizon_rmse(A_ad, B_ad, S) < 0.5 * horizon_rmse(A, B, S)


def horizon_rmse(A: np.ndarray, B: np.ndarray, S: np.ndarray, F: int = 15) -> float:
    """Speed RMSE F steps ahead over windows of the states S, leader speeds known."""
    err = []
    for k in range(100, len(S) - F - 1, 5):
        s = S[k].copy()
        for f in range(F):
            s = A @ s + B[:, 0] * (S[k + f, 1] + S[k + f, 2])
        err.append(s[1] - S[k + F, 1])
    return float(np.sqrt(np.mean(np.square(err))))


def test_adapkooppc_adapt_option_in_sumo(tmp_path: Path) -> None:
    pytest.importorskip("libsumo")
    model = ROOT / "trained_models" / "AdapKoopnet-K"
    if not (model / "card.json").is_file():
        pytest.skip("AdapKoopnet-K not shipped")
    from koopsumo.runtime import run_scenario

    sc = load_scenario(
        ROOT / "sumo_scenarios" / "small.yaml",
        [
            "duration=12",
            "outputs.plots=false",
            "outputs.fcd=false",
            "outputs.parquet=false",
            "controller.type=adapkooppc",
            f"controller.params.model={model}",
            "controller.params.adapt=true",
            "controller.params.adapt_every=10",
        ],
    )
    m = run_scenario(sc, tmp_path / "run", progress=False)
    assert not m["partial"], m.get("error")
    assert m["collisions"] == 0 and m["solver_failures"] == 0
    assert m["adapt_drivers"] == 8 and m["adapt_samples"] > 8 * 50
    assert m["rebuilds"] >= 9  # the predictors took the adapted rows every 10 steps


# ---- the evaluator's online protocol ------------------------------------------------------------
class ToyExported:
    """A physics-structured model with the exported interface (s = [h, v, dv, a, 1])."""

    def __init__(self) -> None:
        self.A, self.B = toy_model()
        self.C = np.eye(3, 5)
        self.P, self.F, self.dt = 31, 15, DT

    def encode(self, x: np.ndarray) -> np.ndarray:
        last = np.asarray(x, np.float64)[:, -1]
        return np.stack([last[:, 1], last[:, 0], last[:, 2], last[:, 3], np.ones(len(x))], axis=1)


def _linear_driver_events(n: int = 400) -> object:
    from koopsumo.data.synthetic import synthetic_events

    return synthetic_events(n_events=2, n_steps=n, seed=4)


def test_online_protocol_uses_only_data_before_each_window() -> None:
    from koopsumo.data.windows import build_windows
    from koopsumo.predictor.adaptation import online_predictions

    ev = _linear_driver_events()
    w = build_windows(ev, stride=20)
    steps = build_windows(ev, stride=1)
    model = ToyExported()
    cfg = AdaptConfig(persistence=0.0)
    full, rep = online_predictions(model, w, steps, cfg)
    assert rep["windows_adapted"] > 0 and rep["samples"] > 300
    cut = 200  # drop every step after window start 200: earlier windows must not change
    early = np.flatnonzero(w.start <= cut)
    later_steps = steps.subset(np.flatnonzero(steps.start <= cut))
    part, _ = online_predictions(model, w.subset(early), later_steps, cfg)
    np.testing.assert_allclose(part, full[early], atol=1e-12)
    true = w.seq[:, w.P :][:, :, [1, 0, 2]].astype(np.float64)
    late = np.flatnonzero(w.start > 100)
    vl = w.v_leader().astype(np.float64)
    s = model.encode(w.history()[late])
    for f in range(w.F):  # the trained (persistence) row, no adaptation
        s = s @ model.A.T + np.outer(vl[late, f], model.B[:, 0])
    err_trained = np.sqrt(np.mean((s[:, 1] - true[late, -1, 1]) ** 2))
    err_online = np.sqrt(np.mean((full[late, -1, 1] - true[late, -1, 1]) ** 2))
    assert err_online < 0.5 * err_trained, (err_online, err_trained)
