"""The condensed QP (paper Eq. 29-33) against independent solvers; warm starting."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import lsq_linear
from test_predictor import DT, N, random_blocks, reference_rollout

from koopsumo.config import CAR
from koopsumo.predictor import CondensedPredictor
from koopsumo.predictor.linear_idm import LinearIdmKoopman
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.qp import make_qp

KINDS = ("cav", "hdv", "cav", "hdv")
#: state bounds far away: the random blocks' HDV outputs are not physical gaps/speeds
WIDE = dict(h_min=-1e4, h_max=1e4, v_min=-1e4, a_min=-1e4, a_max=1e4)
TIGHT = {"eps_abs": 1e-9, "eps_rel": 1e-9, "max_iter": 200000, "polishing": True}


def setup_case(seed: int = 0):
    d = 4
    A, B, C = random_blocks(d, seed)
    # keep HDV predictions in the constraint-free region: h ~ 40 m, v ~ 25 m/s
    rng = np.random.default_rng(seed)
    pred = CondensedPredictor(KINDS, A, B, C, DT, N)
    hdv_s = rng.standard_normal((pred.nh, d)) * 0.1
    cav_x = np.array([[40.0, 25.0, 0.2], [45.0, 24.0, -0.1]])
    return A, B, C, pred, cav_x, hdv_s


def affine_map(A, B, C, cav_x, hdv_s, v0, G):
    """ES(U) = f0 + J U from the independent loop rollout (columns by unit inputs)."""
    f0 = reference_rollout(KINDS, A, B, C, cav_x, hdv_s, v0, np.zeros(N * G)).reshape(-1)
    J = np.empty((f0.size, N * G))
    for j in range(N * G):
        e = np.zeros(N * G)
        e[j] = 1.0
        J[:, j] = reference_rollout(KINDS, A, B, C, cav_x, hdv_s, v0, e).reshape(-1) - f0
    return f0, J


def weighted_ls(pred, f0, J, v_ref, w: MpcWeights):
    """Rows sqrt(w) (ES - ref) and sqrt(r_u) U of Eq. 29 as a least-squares system."""
    rows, refs, wts = [], [], []
    for k in range(1, N + 1):
        for i, kind in enumerate(KINDS):
            if kind == "cav":
                rows.append(pred.row(k, i, 1))
                refs.append(v_ref[list(pred.cav_idx).index(i)])
                wts.append(w.q_cav_v)
            else:
                rows.append(pred.row(k, i, 2))
                refs.append(0.0)
                wts.append(w.q_hdv_dv)
    sw = np.sqrt(np.array(wts))[:, None]
    M = np.vstack([sw * J[rows], np.sqrt(w.r_u) * np.eye(J.shape[1])])
    b = np.concatenate([sw[:, 0] * (np.array(refs) - f0[rows]), np.zeros(J.shape[1])])
    return M, b


def solve(prob: MpcProblem, free, v_ref, settings=TIGHT):
    q, l, u = prob.vectors(free, v_ref, *prob.state_bounds(np.full(prob.pred.n, 1e4 if prob.b.h_min < 0 else 40.0)))
    qp = make_qp("osqp", **settings)
    qp.setup(prob.P, q, prob.A, l, u)
    return qp, qp.solve()


def test_unconstrained_optimum_matches_least_squares():
    A, B, C, pred, cav_x, hdv_s = setup_case()
    w = MpcWeights()
    prob = MpcProblem(pred, w, MpcBounds(**WIDE))
    v0, v_ref = 24.0, np.array([24.5, 24.2])
    free = pred.free_response(cav_x, hdv_s, v0)
    _, res = solve(prob, free, v_ref)
    assert res.ok
    f0, J = affine_map(A, B, C, cav_x, hdv_s, v0, pred.G)
    np.testing.assert_allclose(free, f0, atol=1e-9)
    M, b = weighted_ls(pred, f0, J, v_ref, w)
    U_ref = np.linalg.lstsq(M, b, rcond=None)[0]
    np.testing.assert_allclose(res.x[: prob.nu], U_ref, atol=1e-5)
    assert np.abs(prob.slacks(res.x)).max() < 1e-6
    assert prob.cost(res.x, free, v_ref) == pytest.approx(np.sum((M @ U_ref - b) ** 2), rel=1e-6)


def test_active_jerk_bounds_match_bounded_least_squares():
    A, B, C, pred, cav_x, hdv_s = setup_case(seed=1)
    w = MpcWeights()
    bounds = MpcBounds(u_min=-0.3, u_max=0.3, **WIDE)
    prob = MpcProblem(pred, w, bounds)
    v0, v_ref = 24.0, np.array([28.0, 20.0])  # far references: the jerk bounds bind
    free = pred.free_response(cav_x, hdv_s, v0)
    _, res = solve(prob, free, v_ref)
    assert res.ok
    f0, J = affine_map(A, B, C, cav_x, hdv_s, v0, pred.G)
    M, b = weighted_ls(pred, f0, J, v_ref, w)
    ref = lsq_linear(M, b, bounds=(-0.3, 0.3), method="bvls", tol=1e-12)
    U = res.x[: prob.nu]
    assert np.sum(np.isclose(np.abs(ref.x), 0.3)) >= 2  # the case really is constrained
    np.testing.assert_allclose(U, ref.x, atol=1e-5)


def test_equilibrium_with_default_bounds_needs_no_slack():
    m = LinearIdmKoopman(CAR.model_dump(), v_eq=25.0, dt=DT)
    pred = CondensedPredictor(KINDS, m.A, m.B, m.C, DT, N)
    prob = MpcProblem(pred, MpcWeights(), MpcBounds())
    h_eq = 41.58
    free = pred.free_response(np.array([[h_eq, 25.0, 0.0]] * 2), np.array([[h_eq, 25.0, 25.0, 1.0]] * 2), 25.0)
    _, res = solve(prob, free, np.array([25.0, 25.0]), settings={})
    assert res.ok
    assert np.abs(prob.slacks(res.x)).max() < 1e-3
    assert np.abs(res.x[: prob.nu]).max() < 1e-2  # at equilibrium: nothing to do


def test_soft_state_constraint_gives_solution_and_active_slack():
    _, _, _, pred, cav_x, hdv_s = setup_case()
    prob = MpcProblem(pred, MpcWeights(), MpcBounds(h_min=60.0))  # every gap starts below 60 m
    free = pred.free_response(cav_x, hdv_s, 24.0)
    _, res = solve(prob, free, np.array([24.0, 24.0]), settings={})
    assert res.ok
    assert np.abs(prob.slacks(res.x)).max() > 1.0


def _unpack(pred, S):
    cav = np.array([S[o : o + 3] for o, c in zip(pred.offsets, pred.is_cav, strict=False) if c])
    hdv = np.array([S[o : o + pred.d] for o, c in zip(pred.offsets, pred.is_cav, strict=False) if not c])
    return cav, hdv


def test_warm_start_reduces_iterations():
    """A receding-horizon sequence on the stacked system as the plant, warm vs cold
    (linearised-IDM Koopman model, default bounds, the paper's weights)."""
    m = LinearIdmKoopman(CAR.model_dump(), v_eq=25.0, dt=DT)
    pred = CondensedPredictor(KINDS, m.A, m.B, m.C, DT, N)
    h_eq = 41.58
    cav_x = np.array([[h_eq, 25.0, 0.0], [h_eq, 25.0, 0.0]])
    hdv_s = np.array([[h_eq, 25.0, 25.0, 1.0]] * 2)
    prob = MpcProblem(pred, MpcWeights(), MpcBounds())
    A_S, B_S, _, w = pred.stacked()
    iters = {}
    for mode in ("warm", "cold"):
        S = pred.pack_state(cav_x, hdv_s)
        qp = make_qp("osqp", warm_starting=(mode == "warm"))
        qp.setup(prob.P, np.zeros(prob.nx), prob.A, np.full(prob.m, -np.inf), np.full(prob.m, np.inf))
        prev, total = None, 0
        for t in range(40):
            v0 = 24.0 - 3.0 * np.sin(0.5 * t * DT)
            cx, hs = _unpack(pred, S)
            free = pred.free_response(cx, hs, v0)
            q, l, u = prob.vectors(free, np.array([v0, cx[1, 1]]), *prob.state_bounds(np.full(pred.n, 36.0)))
            qp.update(q=q, l=l, u=u)
            if mode == "warm" and prev is not None:
                U = prev[: prob.nu].reshape(N, pred.G)
                qp.warm_start(x=np.concatenate([U[1:], U[-1:]]).reshape(-1).tolist() + list(prev[prob.nu :]))
            res = qp.solve()
            assert res.ok
            total += res.iterations
            prev = res.x
            S = A_S @ S + B_S @ res.x[: pred.G] + w[:, 0] * v0
        iters[mode] = total
    assert iters["warm"] < iters["cold"], iters


def test_shift_index_moves_plans_one_step():
    _, _, _, pred, _, _ = setup_case()
    prob = MpcProblem(pred, MpcWeights(), MpcBounds())
    x = np.arange(prob.nx, dtype=float)
    y = np.arange(prob.m, dtype=float)
    ix, iy = prob.shift_index(1)
    U = x[: prob.nu].reshape(N, pred.G)
    np.testing.assert_array_equal(x[ix][: prob.nu].reshape(N, pred.G), np.vstack([U[1:], U[-1:]]))
    S = x[prob.nu :].reshape(N, prob.n_groups)
    np.testing.assert_array_equal(x[ix][prob.nu :].reshape(N, -1), np.vstack([S[1:], S[-1:]]))
    Yu = y[prob.ns :].reshape(N, pred.G)
    np.testing.assert_array_equal(y[iy][prob.ns :].reshape(N, -1), np.vstack([Yu[1:], Yu[-1:]]))
