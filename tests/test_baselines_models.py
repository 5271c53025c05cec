"""lti_mpc's linearised LCC model: IDM linearisation, platoon matrices, lifted matrices."""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.config import CAR, TRUCK, equilibrium_gap
from koopsumo.idm import accel as idm_accel
from koopsumo.idm import equilibrium_gap as idm_equilibrium_gap
from koopsumo.idm import linearization as idm_linearization
from koopsumo.predictor.lcc import euler, lcc_continuous, lifted, output_matrix

PARAMS = {"car": CAR.model_dump(), "truck": TRUCK.model_dump()}


@pytest.mark.parametrize("vtype", ["car", "truck"])
@pytest.mark.parametrize("v_star", [5.0, 15.0, 25.0, 30.0])
def test_alphas_match_finite_differences_of_sumo_idm(vtype: str, v_star: float) -> None:
    p = PARAMS[vtype]
    s, a1, a2, a3 = idm_linearization(p, v_star)
    assert s == pytest.approx(equilibrium_gap(CAR if vtype == "car" else TRUCK, v_star), rel=1e-12)
    assert idm_accel(s, v_star, v_star, p) == pytest.approx(0.0, abs=1e-12)  # it is an equilibrium

    def F(s_: float, sdot: float, v: float) -> float:  # a = F(s, sdot, v), sdot = v_l - v
        return idm_accel(s_, v, v + sdot, p)

    h = 1e-5
    dFds = (F(s + h, 0, v_star) - F(s - h, 0, v_star)) / (2 * h)
    dFdsdot = (F(s, h, v_star) - F(s, -h, v_star)) / (2 * h)
    dFdv = (F(s, 0, v_star + h) - F(s, 0, v_star - h)) / (2 * h)
    assert a1 == pytest.approx(dFds, rel=1e-7)
    assert a2 == pytest.approx(dFdsdot - dFdv, rel=1e-7)
    assert a3 == pytest.approx(dFdsdot, rel=1e-7)


def test_alphas_match_design_numbers_for_cars_at_25() -> None:
    s, a1, a2, a3 = idm_linearization(PARAMS["car"], 25.0)
    assert (round(a1, 4), round(a2, 4), round(a3, 4)) == (0.0416, 0.3757, 0.2797)
    _, t1, t2, t3 = idm_linearization(PARAMS["truck"], 25.0)
    assert (round(t1, 3), round(t2, 3), round(t3, 3)) == (0.053, 0.382, 0.278)
    assert s == pytest.approx(41.59, abs=0.01)


def test_general_delta_matches_finite_differences() -> None:
    p = {**PARAMS["car"], "delta": 2.5}
    s, _a1, a2, a3 = idm_linearization(p, 20.0)
    h = 1e-5
    dFdv = (idm_accel(s, 20 + h, 20 + h, p) - idm_accel(s, 20 - h, 20 - h, p)) / (2 * h)
    # dv of both speeds together is dF/dv with sdot held at 0: -alpha2 + alpha3
    assert -a2 + a3 == pytest.approx(dFdv, rel=1e-7)
    assert idm_equilibrium_gap(p, 20.0) == pytest.approx(s)


def test_platoon_matrices_cav_first_and_head_disturbance() -> None:
    is_cav = [True, False, True, False]
    al = np.array([[0, 0, 0], [0.04, 0.37, 0.28], [0, 0, 0], [0.05, 0.38, 0.27]])
    A, B, H = lcc_continuous(is_cav, al)
    # vehicle 1 is a CAV: its block is [[0, -1], [0, 0]], not the HDV block
    assert np.array_equal(A[:2, :2], [[0, -1], [0, 0]])
    # head error: 1 in s~_1, and (CAV) 0 in v~_1
    assert H[:, 0].tolist() == [1, 0, 0, 0, 0, 0, 0, 0]
    # HDV 2: diagonal [[0, -1], [a1, -a2]], sub-diagonal [[0, 1], [0, a3]]
    assert np.allclose(A[2:4, 2:4], [[0, -1], [0.04, -0.37]])
    assert np.allclose(A[2:4, 0:2], [[0, 1], [0, 0.28]])
    # CAV 3 follows an HDV: sub-diagonal [[0, 1], [0, 0]]
    assert np.allclose(A[4:6, 2:4], [[0, 1], [0, 0]])
    assert B.shape == (8, 2) and B[1, 0] == 1 and B[5, 1] == 1 and B.sum() == 2
    # an HDV first gets alpha3 in v~_1
    _, _, H2 = lcc_continuous([False, True], np.array([[0.04, 0.37, 0.28], [0, 0, 0]]))
    assert H2[:, 0].tolist() == [1, 0.28, 0, 0]
    C = output_matrix(is_cav)
    assert C.shape == (6, 8)
    assert C[4, 0] == 1 and C[5, 4] == 1  # the CAVs' spacing errors


def test_lifted_matrices_and_least_squares_state_estimate() -> None:
    rng = np.random.default_rng(0)
    is_cav = [True, False, False, True, False]
    al = np.array([idm_linearization(PARAMS["car"], 22.0)[1:]] * 5)
    Ad, Bd, Hd = euler(*lcc_continuous(is_cav, al), 0.12)
    C = output_matrix(is_cav)
    W = np.hstack([Bd, Hd])
    steps = 8
    x0 = rng.normal(size=Ad.shape[0])
    w = rng.normal(size=(steps, W.shape[1]))
    x, ys = x0.copy(), []
    for k in range(steps):
        ys.append(C @ x)
        x = Ad @ x + W @ w[k]
    O, T = lifted(Ad, W, C, steps)
    Y = np.concatenate(ys)
    assert np.allclose(O @ x0 + T @ w.reshape(-1), Y)
    est = np.linalg.lstsq(O, Y - T @ w.reshape(-1), rcond=None)[0]
    assert np.allclose(est, x0, atol=1e-6)  # observable from [v~ all, s~ CAVs]
