"""The MPC problem's layout and bookkeeping, derived from its documented definition
(docs/MUTATION.md lists the mutants these kill): the OSQP objective 0.5 x'Px + q'x is
the full cost of Eq. 29 up to a constant, slacks included; the soft rows are h and v of
every vehicle and a of every CAV at every step, bounded as documented; the matrices are
CSC (what OSQP keeps the pattern of); the warm-start shift moves each time-major block
by k steps; the jerks come out time-major.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from test_predictor import DT, N, random_blocks

from koopsumo.predictor import CondensedPredictor
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights

KINDS = ("cav", "hdv", "cav", "hdv")
W = MpcWeights(q_cav_v=10.0, q_hdv_dv=20.0, r_u=2.0, slack=1e4)
BOUNDS = MpcBounds(h_min=5.0, h_max=150.0, v_min=0.0, a_min=-3.0, a_max=2.0, u_min=-4.0, u_max=3.0)


def problem(seed: int = 0) -> MpcProblem:
    A, B, C = random_blocks(4, seed)
    return MpcProblem(CondensedPredictor(KINDS, A, B, C, DT, N), W, BOUNDS)


def test_qp_objective_is_the_cost_with_slacks() -> None:
    prob = problem()
    rng = np.random.default_rng(1)
    free = rng.normal(20.0, 5.0, N * prob.pred.ny)
    v_ref = np.array([24.0, 22.5])
    lo, hi = prob.state_bounds(np.full(prob.pred.n, 40.0))
    q, _, _ = prob.vectors(free.copy(), v_ref, lo, hi)
    P = prob.P.toarray()
    P = P + np.triu(P, 1).T  # OSQP takes the upper triangle
    c0 = prob.cost(np.zeros(prob.nx), free, v_ref)
    for _ in range(3):
        x = rng.normal(0.0, 1.0, prob.nx)
        assert np.isclose(0.5 * x @ P @ x + q @ x + c0, prob.cost(x, free, v_ref), rtol=1e-9)
    # the slack penalty by hand: rho * |s|^2, independent of U
    x = np.zeros(prob.nx)
    x[prob.nu :] = 0.5
    assert np.isclose(prob.cost(x, free, v_ref) - c0, W.slack * 0.25 * prob.ns, rtol=1e-12)


def test_soft_rows_and_their_bounds() -> None:
    prob = problem()
    pred = prob.pred
    v_max = np.array([30.0, 31.0, 32.0, 33.0])  # one per vehicle: which row gets which
    lo, hi = prob.state_bounds(v_max)
    want = {}
    for k in range(1, N + 1):
        for i in range(pred.n):
            want[pred.row(k, i, 0)] = (BOUNDS.h_min, BOUNDS.h_max)
            want[pred.row(k, i, 1)] = (BOUNDS.v_min, v_max[i])
            if KINDS[i] == "cav":
                want[pred.row(k, i, 2)] = (BOUNDS.a_min, BOUNDS.a_max)
    got = {int(r): (a, b) for r, a, b in zip(prob.con_rows, lo, hi, strict=False)}
    assert got == want
    assert prob.ns == N * (2 * pred.n + pred.G) and prob.n_groups == 2 * pred.n + pred.G


def test_matrices_are_csc_with_one_row_per_constraint() -> None:
    prob = problem()
    assert prob.P.format == "csc" and prob.A.format == "csc"
    assert prob.P.shape == (prob.nx, prob.nx) and prob.nx == prob.nu + prob.ns
    _, l, u = prob.vectors(np.zeros(N * prob.pred.ny), np.zeros(2), *prob.state_bounds(np.full(4, 40.0)))
    assert prob.m == prob.A.shape[0] == len(l) == len(u) == prob.ns + prob.nu
    assert np.all(u[prob.ns :] == BOUNDS.u_max) and np.all(l[prob.ns :] == BOUNDS.u_min)
    # soft rows: Gamma_c U + I s; jerk rows: I U
    A = prob.A.toarray()
    np.testing.assert_array_equal(A[: prob.ns, prob.nu :], np.eye(prob.ns))
    np.testing.assert_array_equal(A[prob.ns :, : prob.nu], np.eye(prob.nu))
    assert sp.issparse(prob.P) and np.all(sp.tril(prob.P, -1).toarray() == 0)


def test_warm_start_shift_moves_each_block_by_k_steps() -> None:
    prob = problem()
    G, ng, nu, ns = prob.pred.G, prob.n_groups, prob.nu, prob.ns
    ix0, iy0 = prob.shift_index(0)
    np.testing.assert_array_equal(ix0, np.arange(nu + ns))
    np.testing.assert_array_equal(iy0, np.arange(ns + nu))
    ix, iy = prob.shift_index(1)
    # x = [U (N, G); s (N, ng)], y = [state rows (N, ng); jerk rows (N, G)], time-major
    U = np.arange(nu).reshape(N, G)
    S = nu + np.arange(ns).reshape(N, ng)
    want_x = np.concatenate([np.vstack([U[1:], U[-1:]]).ravel(), np.vstack([S[1:], S[-1:]]).ravel()])
    Y = np.arange(ns).reshape(N, ng)
    J = ns + np.arange(nu).reshape(N, G)
    want_y = np.concatenate([np.vstack([Y[1:], Y[-1:]]).ravel(), np.vstack([J[1:], J[-1:]]).ravel()])
    np.testing.assert_array_equal(ix, want_x)
    np.testing.assert_array_equal(iy, want_y)
    assert np.array_equal(prob.shift_index(N + 5)[0], prob.shift_index(N)[0])
    assert np.array_equal(prob.shift_index(-3)[0], ix0)


def test_jerks_are_time_major() -> None:
    prob = problem()
    x = np.arange(prob.nx, dtype=float)
    U = prob.jerks(x)
    assert U.shape == (N, prob.pred.G)
    assert U[2, 1] == 2 * prob.pred.G + 1 and U[0, 0] == 0
    np.testing.assert_array_equal(prob.slacks(x), x[prob.nu :])


def _first_jerk(weights: MpcWeights) -> tuple[float, float]:
    """One CAV 21 m behind a leader at 20 m/s, itself at 25 m/s, reference 26 m/s:
    tracking asks to speed up, the gap bound (20 m, reached after 2 steps if nothing is
    done: 21 - 2 x 0.12 x 5 = 19.8 m) asks to brake. Returns (first jerk, largest slack)."""
    from koopsumo.predictor.qp import make_qp

    z = np.zeros((1, 1))
    pred = CondensedPredictor(("cav",), z, z, np.zeros((3, 1)), DT, N)
    prob = MpcProblem(pred, weights, MpcBounds(h_min=20.0, h_max=150.0, a_min=-6.0, a_max=6.0, u_min=-6.0, u_max=6.0))
    free = pred.free_response(np.array([[21.0, 25.0, 0.0]]), np.zeros((0, 1)), 20.0)
    q, l, u = prob.vectors(free, np.array([26.0]), *prob.state_bounds(np.array([150.0])))
    qp = make_qp("osqp")
    qp.setup(prob.P, q, prob.A, l, u)
    res = qp.solve()
    assert res.ok, res.status
    return float(prob.jerks(res.x)[0, 0]), float(np.abs(prob.slacks(res.x)).max())


def test_default_slack_penalty_makes_the_gap_bound_win_over_tracking() -> None:
    """Issue #19: the slack weight times 1e-8 (soft constraints effectively off) went
    unnoticed. With the default penalty the CAV brakes at once (jerk at its bound);
    with a negligible one it follows the reference and speeds up into the gap."""
    from koopsumo.control.adapkooppc.settings import AdapKoopPCSettings
    from koopsumo.control.basic_mpc import BasicMpcSettings

    jerk, slack = _first_jerk(MpcWeights())
    assert jerk < -5.0, jerk
    for default in (BasicMpcSettings().weights.slack, AdapKoopPCSettings().weights.slack):  # the controllers' defaults
        assert _first_jerk(MpcWeights(slack=default))[0] < -5.0, default
    off_jerk, off_slack = _first_jerk(MpcWeights(slack=MpcWeights().slack * 1e-8))
    assert off_jerk > 0.0 and off_slack > slack, (off_jerk, off_slack, slack)
