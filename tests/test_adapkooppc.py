"""Controller ``adapkooppc`` on hand-made observations (no SUMO, no trained model)."""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.config import CAR
from koopsumo.control.adapkooppc import AdapKoopPC, parse_params
from koopsumo.control.base import Observation, make_controller
from koopsumo.errors import ConfigError, DataError
from koopsumo.predictor import command_speed
from koopsumo.predictor.linear_idm import LinearIdmKoopman
from koopsumo.predictor.qp import QPResult

DT = 0.12
H_EQ = 41.58  # car IDM equilibrium gap at 25 m/s [m]


class SpyModel(LinearIdmKoopman):
    """Linearised-IDM model that records its encode calls."""

    def __init__(self) -> None:
        super().__init__(CAR.model_dump(), v_eq=25.0, dt=DT)
        self.calls: list[int] = []

    def encode(self, x):
        self.calls.append(len(x))
        return super().encode(x)


def make_obs(
    roles: str, speed: float = 25.0, gap: float = H_EQ, H: int = 31, lead_hist: np.ndarray | None = None
) -> Observation:
    """roles: one letter per vehicle behind the head, c = CAV, h = car HDV, t = truck HDV.

    ``lead_hist``: the head's speed history (oldest first); the observation stays one a
    run could produce: the head's current speed is its newest sample, its acceleration
    the history's last difference, and the first follower's dv and gap histories follow
    from it (gap(k+1) = gap(k) + dt dv(k), ending at ``gap``)."""
    n = len(roles)
    is_cav = np.array([False] + [r == "c" for r in roles])
    vtype = ["car"] + ["truck" if r == "t" else "car" for r in roles]
    length = np.array([4.24 if t == "car" else 11.82 for t in vtype])
    sp = np.full(n + 1, speed)
    gp = np.full(n + 1, gap)
    gp[0] = np.nan
    pos = np.zeros(n + 1)
    for i in range(1, n + 1):
        pos[i] = pos[i - 1] - length[i - 1] - gp[i]
    feat = np.stack([sp, np.nan_to_num(gp), np.zeros(n + 1), np.zeros(n + 1), length], axis=1)
    hist = np.repeat(feat[:, None, :], H, axis=1)
    acc, dv = np.zeros(n + 1), np.zeros(n + 1)
    if lead_hist is not None:
        lead = np.asarray(lead_hist, float)
        hist[0, :, 0] = lead
        hist[0, 1:, 3] = np.diff(lead) / DT
        sp[0], acc[0] = lead[-1], hist[0, -1, 3]
        if n:
            hist[1, :, 2] = lead - hist[1, :, 0]
            for k in range(H - 2, -1, -1):
                hist[1, k, 1] = hist[1, k + 1, 1] - DT * hist[1, k, 2]
            dv[1] = sp[0] - sp[1]
    return Observation(
        t=10.0,
        dt=DT,
        ids=["head"] + [f"{r}{i}" for i, r in enumerate(roles, 1)],
        is_cav=is_cav,
        vtype=vtype,
        length=length,
        pos=pos,
        speed=sp.copy(),
        accel=acc,
        gap=gp,
        dv=dv,
        history=hist,
        speed_history=hist[:, :, 0].copy(),
    )


def ctrl(params=None, model=None) -> AdapKoopPC:
    c = AdapKoopPC(params or {}, None, model=model or SpyModel())
    return c


@pytest.mark.parametrize(
    "params, match",
    [
        ({"bogus": 1}, "unknown key"),
        ({"systems": {"communication": "radio"}}, "allowed: full, follower_only"),
        ({"systems": {"partition": "all"}}, "allowed: none, per_cav"),
        ({"horizon": 0}, ">= 1"),
        ({"weights": {"r_u": 0}}, "> 0"),
        ({"bounds": {"h_min": 200}}, "h_min < h_max"),
        ({"solver": {"warm_start": "yes"}}, "true, false"),
        ({"bounds": {"v_max": "fast"}}, "finite number"),
    ],
)
def test_bad_params_raise_config_error(params, match):
    with pytest.raises(ConfigError, match=match):
        parse_params(params)


def test_bad_model_path_is_a_config_error():
    with pytest.raises(ConfigError, match=r"controller\.params\.model: 'no/such/model' not found"):
        make_controller("adapkooppc", {"model": "no/such/model"}, None)


def test_mismatched_model_dimensions_are_a_data_error():
    m = SpyModel()
    m.C = m.C[:, :3]
    with pytest.raises(DataError, match=r"C \(3, 3\)"):
        ctrl(model=m)


def test_model_dt_must_match_scenario():
    class Sc:
        dt = 0.2

    with pytest.raises(ConfigError, match="dt"):
        AdapKoopPC({}, Sc(), model=SpyModel())


def test_model_history_longer_than_session_is_rejected():
    c = ctrl()
    with pytest.raises(ConfigError, match="P = 31"):
        c.reset(make_obs("chh", H=20))


def test_encode_shape_is_checked():
    m = SpyModel()
    m.encode = lambda x: np.zeros((len(x), 3))
    c = ctrl(model=m)
    obs = make_obs("chh")
    c.reset(obs)
    with pytest.raises(DataError, match="encode"):
        c.act(obs)


def test_equilibrium_commands_hold_speed_and_stats():
    c = ctrl()
    obs = make_obs("chhhhchtht")
    c.reset(obs)
    cmd = c.act(obs)
    assert set(cmd) == {"c1", "c6"}
    for v in cmd.values():
        assert v == pytest.approx(25.0, abs=0.02)
    st = c.stats()
    for key in (
        "encode_ms",
        "assemble_ms",
        "solve_ms",
        "total_ms",
        "solver_status",
        "iterations",
        "slack_active",
        "solver_failed",
    ):
        assert key in st
    assert st["solver_status"] == "solved" and st["solver_failed"] == 0 and st["n_systems"] == 1
    assert c.summary()["solver_failures"] == 0


def test_one_batched_encode_and_uncontrollable_front_hdvs_left_out():
    m = SpyModel()
    c = ctrl(model=m)
    obs = make_obs("hhchhcth")  # two HDVs ahead of the first CAV
    c.reset(obs)
    c.act(obs)
    c.act(obs)
    assert m.calls == [4, 4]  # one call per step, only the 4 HDVs behind the first CAV
    assert c.summary()["rebuilds"] == 1 and c.summary()["qp_setups"] == 1


@pytest.mark.parametrize(
    "params, n_sys, n_hdv",
    [
        ({}, 1, 4),
        ({"partition": "per_cav"}, 3, 4),
        ({"communication": "follower_only"}, 3, 2),  # c1 -> h2, c4 -> c5 (a CAV: alone), c5 -> h6
    ],
)
def test_communication_and_partition_modes(params, n_sys, n_hdv):
    m = SpyModel()
    c = ctrl(params, model=m)
    obs = make_obs("chhccht")
    c.reset(obs)
    cmd = c.act(obs)
    assert set(cmd) == {"c1", "c4", "c5"}
    assert c.stats()["n_systems"] == n_sys
    assert m.calls == [n_hdv]


def test_composition_change_rebuilds_and_reuses_cached_predictors():
    c = ctrl({"partition": "per_cav"})
    obs = make_obs("chhchh")
    c.reset(obs)
    c.act(obs)
    assert len(c._predictors) == 1  # both subsystems are (cav, hdv, hdv): one predictor
    obs2 = make_obs("chhch")  # the last vehicle left the chain
    c.act(obs2)
    s = c.summary()
    assert s["rebuilds"] == 2 and len(c._predictors) == 2


def test_fixture_observations_are_ones_a_run_could_produce():
    lead = np.full(31, 25.0)
    lead[-10:] = 27.0
    for obs in (make_obs("chh"), make_obs("ch", lead_hist=lead)):
        assert np.array_equal(obs.speed, obs.history[:, -1, 0])  # current speed = newest sample
        assert np.allclose(obs.gap[1:], obs.history[1:, -1, 1])
        assert np.allclose(obs.dv[1:], obs.speed[:-1] - obs.speed[1:])
        h = obs.history[1]
        assert np.allclose(np.diff(h[:, 1]), DT * h[:-1, 2])  # the gap follows the speed difference


def test_reference_is_the_leaders_mean_speed():
    """The paper's reference (v_ref_tau 0): the leader averaged 27 m/s over the last N_P
    steps and drives 27 now: the CAV at 25 speeds up."""
    lead = np.full(31, 25.0)
    lead[-10:] = 27.0
    c = ctrl({"q_hdv_dv": 0.0, "v_ref_tau": 0.0})
    obs = make_obs("ch", lead_hist=lead)
    c.reset(obs)
    cmd = c.act(obs)
    assert cmd["c1"] > 25.0


def test_solver_failure_falls_back_and_is_counted():
    c = ctrl()
    obs = make_obs("chhch")
    c.reset(obs)
    c.act(obs)
    plan = {vid: c._plans[vid][0].copy() for vid in ("c1", "c4")}
    for grp in c._groups:
        grp.qp.solve = lambda: QPResult(x=None, ok=False, status="forced failure", iterations=0, solve_ms=0.0)
    cmd = c.act(obs)
    s, st = c.summary(), c.stats()
    assert s["solver_failures"] == 1 and s["fallback_shifted_plan"] == 2
    assert st["solver_failed"] == 1 and st["solver_status"] == "forced failure"
    assert cmd["c1"] == pytest.approx(command_speed(25.0, 0.0, plan["c1"][1], DT))
    for _ in range(12):  # the plan runs out: the tracking fallback takes over
        cmd = c.act(obs)
    assert c.summary()["fallback_track"] > 0
    assert all(np.isfinite(v) for v in cmd.values())


def test_no_cav_gives_no_command():
    c = ctrl()
    obs = make_obs("hhh")
    c.reset(obs)
    assert c.act(obs) == {}
    assert c.stats()["solver_status"] == "no_cav"


def test_daqp_backend_gives_the_same_command():
    pytest.importorskip("daqp")
    lead = np.linspace(24.0, 26.0, 31)
    obs = make_obs("chhch", lead_hist=lead)
    out = []
    for solver in ("osqp", "daqp"):
        c = ctrl({"solver": solver, "eps_abs": 1e-7, "eps_rel": 1e-7})
        c.reset(obs)
        out.append(c.act(obs))
    for vid in out[0]:
        assert out[0][vid] == pytest.approx(out[1][vid], abs=1e-4)


def test_staggered_reencoding_encodes_a_share_per_step():
    m = SpyModel()
    c = ctrl({"reencode_every": 3}, model=m)
    obs = make_obs("chhhhhh")
    c.reset(obs)
    cmds = [c.act(obs) for _ in range(4)]
    assert m.calls[0] == 6 and m.calls[1:] == [2, 2, 2]  # full first, then a third each step
    # at equilibrium the propagated states stay on the encoded ones: same command
    assert cmds[-1]["c1"] == pytest.approx(cmds[0]["c1"], abs=1e-6)


def test_batched_and_separate_subsystem_solves_agree():
    lead = np.linspace(23.0, 26.0, 31)
    obs = make_obs("chhchtch", lead_hist=lead)
    out, setups = [], []
    for batch in (True, False):
        c = ctrl({"partition": "per_cav", "batch_systems": batch, "eps_abs": 1e-7, "eps_rel": 1e-7})
        c.reset(obs)
        out.append(c.act(obs))
        setups.append(c.summary()["qp_setups"])
    assert setups == [1, 3]
    for vid in out[0]:
        assert out[0][vid] == pytest.approx(out[1][vid], abs=1e-5)


def test_linear_idm_model_by_name():
    c = make_controller("adapkooppc", {"model": "linear_idm"}, None)
    assert c.model.name == "linear_idm" and c.model.d == 4
