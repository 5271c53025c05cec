"""The block-by-block QP solver (koopsumo.predictor.qp.blocks) gives OSQP's optimum.

On block-diagonal QPs of real adapkooppc compositions (condensed predictors, mixed
sizes, shared compositions, padding) with many state rows outside their bounds and
jerks at their bounds, the jerks equal a tightly solved OSQP's to 1e-6 and the cost is
no higher; a block it cannot take is refused; a solve it cannot finish goes to OSQP.
In the real libsumo loop, the default (``solver.backend: auto``, blocks for a
partitioned step) commands what OSQP commands, to OSQP's tolerance.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.mpc_batch import MpcBatch
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.qp import make_qp
from koopsumo.predictor.qp.blocks import NU_MAX, BlockQP, block_structure

REPO_ROOT = Path(__file__).resolve().parents[1]
COMPOSITIONS = ["chhh", "ch", "chhh", "chhhhhhhh", "c", "cchh", "chh", "chhh"]


def _batch(seed: int = 0) -> tuple[MpcBatch, list]:
    rng = np.random.default_rng(seed)
    d = 4
    A = 0.9 * np.eye(d) + 0.05 * rng.standard_normal((d, d))
    B, C = 0.1 * rng.standard_normal((d, 1)), rng.standard_normal((3, d))
    lines = None
    cache: dict[str, MpcProblem] = {}  # equal compositions share one problem, as adapkooppc's cache does
    probs = []
    for comp in COMPOSITIONS:
        if comp not in cache:
            kinds = tuple("cav" if k == "c" else "hdv" for k in comp)
            pred = CondensedPredictor(kinds, A, B, C, 0.12, 10)
            lines = np.tile([2.0, 0.6, 8.0, 3.0], (len(comp), 1))
            cache[comp] = MpcProblem(pred, MpcWeights(), MpcBounds(), lines)
        probs.append(cache[comp])
    rows = [np.arange(p.pred.N * p.pred.ny) for p in probs]  # rows and CAVs are not used here
    return MpcBatch(probs, rows, [np.zeros(p.pred.G, int) for p in probs]), probs


def _vectors(batch: MpcBatch, probs: list, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    """q, l, u with state rows both inside and outside reach and jerk bounds that bind."""
    q = np.zeros(batch.nx)
    l, u = np.empty(batch.m), np.empty(batch.m)
    for p, xs, ys in zip(probs, batch.xs, batch.ys, strict=True):
        q[xs.start : xs.start + p.nu] = 400.0 * rng.standard_normal(p.nu)
        mid, half = 3.0 * rng.standard_normal(p.ns), np.abs(rng.standard_normal(p.ns))
        lo, hi = mid - half, mid + half
        lo[rng.random(p.ns) < 0.2], hi[rng.random(p.ns) < 0.2] = -np.inf, np.inf
        l[ys.start : ys.start + p.ns], u[ys.start : ys.start + p.ns] = lo, hi
        l[ys.start + p.ns : ys.stop], u[ys.start + p.ns : ys.stop] = -6.0, 6.0
    return q, l, u


def _blocks_of(batch: MpcBatch, probs: list) -> list:
    return [(p.nu, xs, ys, p.P, p.A) for p, xs, ys in zip(probs, batch.xs, batch.ys, strict=True)]


def _cost(batch: MpcBatch, q: np.ndarray, x: np.ndarray) -> float:
    P = batch.P + sp.triu(batch.P, 1).T
    return float(0.5 * x @ (P @ x) + q @ x)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_blocks_equal_tight_osqp(seed):
    batch, probs = _batch(seed)
    rng = np.random.default_rng(100 + seed)
    bq = BlockQP(_blocks_of(batch, probs))
    assert len(bq._stacks) >= 2  # several sizes, each stack padded
    ref = make_qp("osqp", eps_abs=1e-11, eps_rel=1e-11, max_iter=400000, polishing=True, scaling=10)
    ju = batch.jerk_index()
    prev = None
    for _ in range(4):
        q, l, u = _vectors(batch, probs, rng)
        ref.setup(batch.P, q, batch.A, l, u)
        r_ref = ref.solve()
        bq.update(q=q, l=l, u=u)
        if prev is not None:
            bq.warm_start(x=prev)
        res = bq.solve()
        prev = res.x
        assert res.ok and r_ref.ok and res.status == "solved"
        Ax = batch.A @ res.x
        at_bound = np.abs(np.abs(res.x[ju]) - 6.0) < 1e-9
        outside = (Ax < l - 1e-6) | (Ax > u + 1e-6)
        assert at_bound.sum() >= 5 and (np.abs(res.x) > 1e-3).sum() > len(ju)  # the test binds both
        assert not outside.any()  # slacks close every state row
        np.testing.assert_allclose(res.x[ju], r_ref.x[ju], atol=1e-6 * max(1.0, np.abs(r_ref.x[ju]).max()))
        np.testing.assert_allclose(res.x, r_ref.x, atol=1e-5 * max(1.0, np.abs(r_ref.x).max()))
        assert _cost(batch, q, res.x) <= _cost(batch, q, r_ref.x) + 1e-9 * abs(_cost(batch, q, r_ref.x))
        # OSQP's dual layout: P x + q + A'y = 0
        P = batch.P + sp.triu(batch.P, 1).T
        kkt = P @ res.x + q + batch.A.T @ bq.last_y
        assert np.abs(kkt).max() <= 1e-6 * max(1.0, np.abs(q).max())
    assert bq.fallbacks == 0


def test_warm_start_just_inside_a_binding_bound():
    """A jerk warm-started a hair inside the bound it ends at (as a shifted plan often is)
    must still reach it: held variables step towards their bound (no fallback)."""
    batch, probs = _batch(4)
    q, l, u = _vectors(batch, probs, np.random.default_rng(11))
    bq = BlockQP(_blocks_of(batch, probs))
    bq.update(q=q, l=l, u=u)
    best = bq.solve().x
    ju = batch.jerk_index()
    at = np.abs(np.abs(best[ju]) - 6.0) < 1e-12
    assert at.sum() >= 3
    start = best.copy()
    start[ju[at]] -= np.sign(best[ju[at]]) * 7e-4  # inside, by less than the stopping error
    bq.warm_start(x=start)
    res = bq.solve()
    assert bq.fallbacks == 0 and res.ok
    np.testing.assert_allclose(res.x[ju], best[ju], atol=1e-9)


def test_unfinished_solve_goes_to_osqp():
    batch, probs = _batch(3)
    q, l, u = _vectors(batch, probs, np.random.default_rng(7))
    bq = BlockQP(_blocks_of(batch, probs), fallback={"eps_abs": 1e-9, "eps_rel": 1e-9, "max_iter": 100000}, max_iter=0)
    bq.setup(batch.P, q, batch.A, l, u)
    res = bq.solve()
    assert bq.fallbacks == 1 and res.ok
    good = BlockQP(_blocks_of(batch, probs))
    good.update(q=q, l=l, u=u)
    ju = batch.jerk_index()
    np.testing.assert_allclose(res.x[ju], good.solve().x[ju], atol=1e-4)


def test_blocks_it_cannot_take():
    _, probs = _batch(0)
    p = probs[0]
    assert block_structure(p.P, p.A, p.nu) is not None
    # a slack coupled into the cost, a constraint row without its slack: not this form
    P2 = p.P.tolil()
    P2[0, p.nu] = 1.0
    assert block_structure(P2.tocsc(), p.A, p.nu) is None
    A2 = p.A.tolil()
    A2[0, p.nu] = 0.0
    assert block_structure(p.P, A2.tocsc(), p.nu) is None
    big = (NU_MAX + 10, slice(0, 1), slice(0, 1), p.P, p.A)
    assert not BlockQP.supports([big])
    with pytest.raises(ValueError, match="nu <="):
        BlockQP([big])


def _recorded(n: int, duration: float) -> tuple:
    """The observations adapkooppc (partition per_cav, OSQP) saw in a real libsumo loop."""
    from koopsumo.config import load_scenario
    from koopsumo.control.registry import make_controller
    from koopsumo.runtime import simulate

    ov = [
        f"duration={duration}",
        f"vehicles.count={n}",
        "vehicles.penetration=0.2",
        "controller.type=adapkooppc",
        "controller.params.systems.partition=per_cav",
        "controller.params.solver.backend=osqp",
        "controller.params.model=linear_idm",
    ]
    sc = load_scenario(REPO_ROOT / "sumo_scenarios" / "large.yaml", ov)
    ctrl = make_controller("adapkooppc", sc.controller.params, sc)
    seen: list = []
    act = ctrl.act

    def logged(obs):
        seen.append(copy.deepcopy(obs))
        return act(obs)

    ctrl.act = logged
    simulate(sc, controller=ctrl)
    return sc, seen


@pytest.mark.slow
def test_default_commands_equal_osqp_on_recorded_sumo_steps():
    from koopsumo.control.registry import make_controller

    sc, seen = _recorded(60, 9.0)
    out = {}
    for backend in ("osqp", "auto"):
        params = {**sc.controller.params, "solver": {"backend": backend}}
        c = make_controller("adapkooppc", params, sc)
        c.reset(seen[0])
        out[backend] = [c.act(obs) for obs in seen]
        if backend == "auto":
            assert [type(g.qp).__name__ for g in c._groups] == ["BlockQP"]
            assert c._groups[0].qp.fallbacks == 0 and c.summary()["solver_failures"] == 0
            assert len(c._systems) >= 8
    diffs = [abs(a[v] - b[v]) for a, b in zip(out["osqp"], out["auto"], strict=True) for v in a]
    assert len(diffs) >= 8 * len(seen)
    # OSQP stops at eps 1e-4 (jerks within ~1e-3 m/s^3): dt^2 of that in the command
    assert max(diffs) < 1e-5
