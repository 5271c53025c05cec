"""The batched (block-diagonal) QP assembly equals the per-system one on random systems.

:class:`koopsumo.predictor.mpc_batch.MpcBatch` replaces a Python loop over systems by
fixed gathers and block-diagonal products; every vector it gives must be the
per-system :class:`MpcProblem`'s (float rounding of the products only), for any
horizon, weights (gap term on or off), speed-dependent or paper gap bounds, and
mixes of compositions including CAV-only and one-vehicle systems.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.mpc_batch import MpcBatch
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights

COMPOSITIONS = ["chh", "c", "chhhhhh", "cc", "chch", "ch", "chh"]


def _blocks(d: int, seed: int):
    rng = np.random.default_rng(seed)
    A = 0.9 * np.eye(d) + 0.05 * rng.standard_normal((d, d))
    return A, 0.1 * rng.standard_normal((d, 1)), rng.standard_normal((3, d))


def _systems(N: int, weights: MpcWeights, lines: bool, seed: int):
    """Random systems laid out like adapkooppc's chain: rows into a flat free response
    of all systems (time-major per vehicle), CAV indices into one reference vector."""
    rng = np.random.default_rng(seed)
    A, B, C = _blocks(5, seed)
    comps = [[("cav" if k == "c" else "hdv") for k in c] for c in COMPOSITIONS]
    n_all = sum(len(c) for c in comps)
    ny = 3 * n_all
    probs, rows, sel = [], [], []
    start = g0 = 0
    for kinds in comps:
        pred = CondensedPredictor(kinds, A, B, C, 0.12, N)
        n = len(kinds)
        gl = None
        if lines:
            gl = np.column_stack(
                [rng.uniform(2, 8, n), rng.uniform(0.5, 1.5, n), rng.uniform(60, 90, n), rng.uniform(2, 3, n)]
            )
        probs.append(MpcProblem(pred, weights, MpcBounds(), gl))
        local = (3 * start + np.arange(3 * n))[None, :] + ny * np.arange(N)[:, None]
        rows.append(local.reshape(-1))
        sel.append(np.arange(g0, g0 + pred.G))
        start += n
        g0 += pred.G
    return probs, rows, sel, N * ny, g0


def _per_system(probs, rows, sel, free, ref, los, his):
    q, l_, u_ = [], [], []
    for p, r, s, lo, hi in zip(probs, rows, sel, los, his, strict=True):
        qs, ls, us = p.vectors(free[r], ref[..., s], lo, hi)
        q.append(qs)
        l_.append(ls)
        u_.append(us)
    return np.concatenate(q), np.concatenate(l_), np.concatenate(u_)


def _close(a, b):
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b[np.isfinite(b)]).max()))


@pytest.mark.parametrize(
    "N, weights, lines, ref2d",
    [
        (10, MpcWeights(), False, False),  # the paper
        (10, MpcWeights(q_hdv_dv=0.5, r_u=0.5), True, False),  # speed-dependent bounds
        (10, MpcWeights(q_hdv_dv=0.5, r_u=0.5), True, True),  # per-step references
        (25, MpcWeights(q_cav_v=3.0, q_hdv_dv=7.0, r_u=0.5, slack=1e3), True, True),
        (3, MpcWeights(), True, False),
    ],
)
def test_batch_equals_per_system(N, weights, lines, ref2d):
    probs, rows, sel, n_free, G = _systems(N, weights, lines, seed=N + int(lines))
    rng = np.random.default_rng(7)
    free = rng.normal(20.0, 5.0, n_free)
    ref = rng.normal(25.0, 1.0, (N, G) if ref2d else G)
    vmax = 35.0
    los, his = zip(*[p.state_bounds(np.full(p.pred.n, vmax)) for p in probs], strict=True)
    batch = MpcBatch(probs, rows, sel)
    lo, hi = batch.concat(los), batch.concat(his)
    q, l_, u_ = batch.vectors(free, ref, lo, hi)
    q0, l0, u0 = _per_system(probs, rows, sel, free, ref, los, his)
    _close(q, q0)
    np.testing.assert_array_equal(np.isinf(l_), np.isinf(l0))
    _close(np.nan_to_num(l_, posinf=0, neginf=0), np.nan_to_num(l0, posinf=0, neginf=0))
    _close(np.nan_to_num(u_, posinf=0, neginf=0), np.nan_to_num(u0, posinf=0, neginf=0))
    # the QP matrices are the systems' own, on the diagonal
    assert (batch.P != sp.block_diag([p.P for p in probs])).nnz == 0
    assert (batch.A != sp.block_diag([p.A for p in probs])).nnz == 0
    assert [s.stop - s.start for s in batch.xs] == [p.nx for p in probs]


@pytest.mark.parametrize("N", [10, 17])
def test_batch_plans_and_safety_rows_equal_per_system(N):
    probs, rows, sel, n_free, G = _systems(N, MpcWeights(), True, seed=3)
    rng = np.random.default_rng(11)
    free = rng.normal(20.0, 5.0, n_free)
    U = [rng.normal(0.0, 1.0, p.nu) for p in probs]
    v_held = rng.normal(24.0, 1.0, (len(probs), N))
    batch = MpcBatch(probs, rows, sel)
    v_cav, v_lead = batch.planned_speeds(free, np.concatenate(U), v_held)
    ref = [p.planned_speeds(free[r], u, vh) for p, r, u, vh in zip(probs, rows, U, v_held, strict=True)]
    _close(v_cav, np.hstack([a for a, _ in ref]))
    _close(v_lead, np.hstack([b for _, b in ref]))
    need = rng.uniform(10.0, 60.0, (N, G))
    los = [p.state_bounds(np.full(p.pred.n, 35.0))[0] for p in probs]
    raised = batch.raise_gap_rows(batch.concat(los), need, v_cav)
    per = [p.raise_gap_rows(lo, need[:, s], v_cav[:, s]) for p, lo, s in zip(probs, los, sel, strict=True)]
    _close(np.nan_to_num(raised, neginf=0), np.nan_to_num(np.concatenate(per), neginf=0))
    # warm-start shifts: each system's own, at its offsets
    x = rng.normal(size=batch.nx)
    y = rng.normal(size=batch.m)
    for age in (1, 3, N + 4):
        ix, iy = batch.shift_index(age)
        for p, xs, ys in zip(probs, batch.xs, batch.ys, strict=True):
            jx, jy = p.shift_index(age)
            np.testing.assert_array_equal(x[ix][xs], x[xs][jx])
            np.testing.assert_array_equal(y[iy][ys], y[ys][jy])
    np.testing.assert_array_equal(
        x[batch.jerk_index()], np.concatenate([x[xs][: p.nu] for p, xs in zip(probs, batch.xs, strict=True)])
    )


def test_batch_rejects_mixed_horizons():
    A, B, C = _blocks(4, 0)
    probs = [MpcProblem(CondensedPredictor(["cav"], A, B, C, 0.12, N), MpcWeights(), MpcBounds()) for N in (5, 6)]
    with pytest.raises(ValueError, match="horizons"):
        MpcBatch(probs, [np.arange(15), np.arange(18)], [np.array([0]), np.array([1])])


@pytest.mark.parametrize("N, lines, seed", [(10, False, 0), (10, True, 1), (4, True, 2), (25, False, 3)])
def test_direct_csc_matrices_equal_the_scipy_construction(N, lines, seed):
    """P and A (built without scipy's block functions) are array for array the matrices
    the scipy construction gives: OSQP sees the very same data, so the same iterates."""
    probs, _, _, _, _ = _systems(N, MpcWeights(q_hdv_dv=0.3 * seed + 0.1), lines, seed)
    for p in probs:
        Gq = p.pred.gamma[p.cost_rows]
        Puu = 2.0 * (Gq.T @ (p.cost_w[:, None] * Gq)) + 2.0 * p.w.r_u * np.eye(p.nu)
        Pss = sp.identity(p.ns, format="csc") * (2.0 * p.w.slack)
        P_ref = sp.triu(sp.block_diag([sp.csc_matrix(np.triu(Puu)), Pss], format="csc"), format="csc")
        Gc = p.pred.gamma[p.con_rows]
        if p._has_coef:
            Gc = Gc - p._con_coef[:, None] * p.pred.gamma[p._con_vrows]
        Gc[np.abs(Gc) < 1e-12] = 0.0
        top = sp.hstack([sp.csc_matrix(Gc), sp.identity(p.ns, format="csc")])
        bot = sp.hstack([sp.identity(p.nu, format="csc"), sp.csc_matrix((p.nu, p.ns))])
        A_ref = sp.vstack([top, bot], format="csc")
        for new, ref in ((p.P, P_ref), (p.A, A_ref)):
            assert new.shape == ref.shape
            np.testing.assert_array_equal(new.indptr, ref.indptr)
            np.testing.assert_array_equal(new.indices, ref.indices)
            np.testing.assert_array_equal(new.data, ref.data)
    batch = MpcBatch(probs, [np.arange(3 * N * p.pred.n) for p in probs], [np.arange(p.pred.G) for p in probs])
    for new, ref in (
        (batch.P, sp.block_diag([p.P for p in probs], format="csc")),
        (batch.A, sp.block_diag([p.A for p in probs], format="csc")),
    ):
        np.testing.assert_array_equal(new.indptr, ref.indptr)
        np.testing.assert_array_equal(new.indices, ref.indices)
        np.testing.assert_array_equal(new.data, ref.data)


def test_partitioned_controller_keeps_no_dense_chain_matrices():
    """per_cav over a long chain: the chain predictor (free responses only) never builds
    its dense Gamma (N ny x N G) nor a dense leader response; what it keeps grows
    linearly with the chain (the peak memory of 1000 vehicles was 5.9 GiB from these)."""
    from test_adapkooppc import ctrl, make_obs

    sizes = {}
    for reps in (6, 12):
        obs = make_obs("chhhh" * reps, lead_hist=np.linspace(23.0, 26.0, 31))
        c = ctrl({"partition": "per_cav"})
        c.reset(obs)
        for _ in range(2):
            cmds = c.act(obs)
        assert len(cmds) == reps and c.summary()["solver_failures"] == 0
        chain = c._chain
        assert chain._gamma is None and chain._psi_unit is None
        fm = chain.free_map()
        sizes[reps] = fm.M.nnz + fm.L.nnz
        assert fm.L.shape == (chain.N * chain.ny, len(chain.held) * chain.N)
    assert sizes[12] < 2.2 * sizes[6]  # linear in the chain, not quadratic
