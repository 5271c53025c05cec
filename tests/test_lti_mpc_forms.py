"""lti_mpc's sparse state-space QP (the default on OSQP) gives the commands of the
condensed QP it replaced (kept for dense backends) within solver tolerance, at 50
vehicles, 20 % CAVs, on a fixed sequence of constructed states (no SUMO): near
equilibrium with seeded speed and gap errors, and a hard brake inside the platoon where
many soft spacing rows are active. Per preset (default, paper) and leader prediction."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import SCENARIOS, platoon_observation

from koopsumo.config import load_scenario
from koopsumo.control.lti_mpc import LtiMpc
from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation
from koopsumo.predictor.lcc_qp import CondensedLccQP, SparseLccQP

#: commands [m/s] of the first two CAVs (ids sorted) for the sequence below, recorded
#: with the code before the sparse form (git 05a6205, ``LtiMpc({})``, same sequence)
RECORDED = {0: (24.217734, 24.601037), 3: (25.402472, 25.561663), 5: (23.679657, 25.199608)}


def _sequence(n_obs: int = 6) -> tuple[object, list[Observation]]:
    sc = load_scenario(SCENARIOS / "large.yaml", ["vehicles.penetration=0.2"])
    plat = sc.platoon()
    gap0 = np.array([np.nan] + [equilibrium_gap(rv.idm, 25.0) for rv in plat])
    rng = np.random.default_rng(3)
    out = []
    for k in range(n_obs):
        speed = 25.0 + rng.normal(0.0, 0.4, len(plat) + 1)
        gap = gap0 + np.concatenate([[np.nan], rng.normal(0.0, 1.0, len(plat))])
        accel = rng.normal(0.0, 0.3, len(plat) + 1)
        if k == n_obs - 1:  # a hard brake: each CAV 4 m behind a leader at 8 m/s
            cav = np.flatnonzero([False] + [rv.role == "cav" for rv in plat])
            speed[cav - 1], gap[cav] = 8.0, 4.0
            speed[0], accel = 25.0, np.where(speed < 20.0, -5.0, 0.0)
        out.append(platoon_observation(sc, speed, gap, accel, t=20.0 + k * sc.dt))
    return sc, out


class _Condensed(LtiMpc):
    formulation = "condensed"


def _commands(cls: type[LtiMpc], params: dict, sc: object, seq: list[Observation]) -> np.ndarray:
    ctl = cls(params, sc)
    rows = []
    for obs in seq:
        cmd = ctl.act(obs)
        assert ctl.stats()["solver_failed"] == 0, ctl.stats()
        rows.append([cmd[k] for k in sorted(cmd)])
    kind = CondensedLccQP if cls is _Condensed else SparseLccQP
    assert isinstance(ctl.form, kind)
    return np.array(rows)


@pytest.mark.parametrize(
    "params", [{}, {"preset": "paper", "max_iter": 20000}, {"leader": "hold"}, {"safety_row": False}]
)
def test_sparse_form_gives_the_condensed_commands(params: dict) -> None:
    sc, seq = _sequence()
    if params.get("preset") == "paper":
        seq = seq[:-1]  # the paper's hard 20 m rows are infeasible in the brake
    sparse = _commands(LtiMpc, params, sc, seq)
    dense = _commands(_Condensed, params, sc, seq)
    assert sparse.shape == dense.shape and sparse.shape[1] == 10
    np.testing.assert_allclose(sparse, dense, rtol=0, atol=2e-4)  # m/s; |du| <= 2e-3 m/s^2


def test_commands_match_the_recorded_old_code() -> None:
    sc, seq = _sequence()
    cmds = _commands(LtiMpc, {}, sc, seq)
    for k, (first, second) in RECORDED.items():
        np.testing.assert_allclose(cmds[k, :2], [first, second], rtol=0, atol=2e-4)


def _toeplitz_estimate(ctl: LtiMpc, obs: Observation) -> np.ndarray:
    """The estimate as it was computed before (observability and Toeplitz matrices)."""
    from koopsumo.control.common import past_window
    from koopsumo.predictor.lcc import lifted

    Tini, cav = ctl.cfg.t_ini, ctl.cav
    v_star = float(np.mean(obs.speed_history[0, -Tini:]))
    s_star, Ad, Bd, Hd = ctl._model(obs, np.asarray(obs.is_cav[1:], bool), v_star)
    W = np.hstack([Bd, Hd])
    v, h, a_next, _ = past_window(obs, Tini)
    y = np.vstack([v[1:] - v_star, h[1 + cav] - s_star[cav][:, None]])
    w = np.vstack([a_next[1 + cav], v[:1] - v_star])
    O, Tw = lifted(Ad, W, ctl.C, Tini)
    x = np.linalg.lstsq(O, y.T.reshape(-1) - Tw @ w.T.reshape(-1), rcond=None)[0]
    for j in range(Tini):
        x = Ad @ x + W @ w[:, j]
    return x


def test_state_estimate_equals_the_toeplitz_form() -> None:
    sc, seq = _sequence()
    ctl = LtiMpc({}, sc)
    for obs in seq:
        ctl.act(obs)
        ref = _toeplitz_estimate(ctl, obs)
        assert ctl.last_state is not None
        assert np.abs(ctl.last_state - ref).max() <= 1e-9 * max(1.0, np.abs(ref).max())


def test_last_prediction_starts_at_the_estimate() -> None:
    sc, seq = _sequence(2)
    ctl = LtiMpc({}, sc)
    ctl.act(seq[0])
    pred = ctl.last_prediction
    assert pred is not None and ctl.last_state is not None
    assert pred.shape == (ctl.cfg.horizon, ctl.C.shape[0])
    np.testing.assert_allclose(pred[0], ctl.C @ ctl.last_state, rtol=0, atol=1e-12)
