"""Every speed-up of issue 9 gives the same answer as the path it replaces (fast, seeded).

Tolerances: encoder states within 1e-4 of max |s| (float32 kernels in another order);
free response within 1e-9 relative (float64, other summation order); QP backends
within 2e-3 m/s^3 on the jerks (OSQP stops at eps 1e-4, not at the exact optimum).
"""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.control.adapkooppc import AdapKoopPC
from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights
from koopsumo.predictor.qp import make_qp

torch = pytest.importorskip("torch")
torch.set_num_threads(1)


def _histories(n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal([20.0, 35.0, 0.0, 0.0, 5.0], [4.0, 8.0, 1.0, 0.4, 2.5], size=(n, 31, 5))


@pytest.fixture(
    scope="module",
    params=["AdapKoopnet", "S-AdapKoopnet", "Koopnet", "AdapKoopnet-SI", "AdapKoopnet-K", "AdapKoopnet-KD"],
)
def export_dir(request, tmp_path_factory):
    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import save_model
    from koopsumo.models.koopnet import build_model
    from koopsumo.models.spec import VARIANTS

    torch.manual_seed(1)
    norm = Normalizer(
        np.array([20.0, 30.0, 0.1, 0.0, 4.6]), np.array([8.0, 15.0, 1.0, 0.5, 1.0]), np.array([15.0, 8.0, 1.0]), 8.0
    )
    out = tmp_path_factory.mktemp("m") / request.param
    m = build_model(VARIANTS[request.param]).eval()
    m.set_normalization(norm.x_mean, norm.x_std, norm.es_scale)  # no-op except state-inclusive
    return save_model(m, out, {"normalization": norm.to_dict()})


@pytest.mark.parametrize("n", [1, 8, 41])
def test_fast_encoder_equals_torch(export_dir, n):
    from koopsumo.models.export import load_model

    x = _histories(n, seed=n)
    ref, p_ref = load_model(export_dir, backend="torch").encode_with_probs(x)
    fast = load_model(export_dir, backend="fast")
    s, p = fast.encode_with_probs(x)
    assert s.shape == ref.shape and s.dtype == np.float64
    assert np.abs(s - ref).max() <= 1e-4 * np.abs(ref).max()
    if p_ref is None:
        assert p is None
    else:
        np.testing.assert_allclose(p, p_ref, atol=1e-5)
    # a forced scenario mix (diagnostics) still works through the fast backend
    if p_ref is not None:
        forced = fast.encode_with_probs(x, np.array([1.0, 0.0, 0.0]))[0]
        ref_forced = load_model(export_dir, backend="numpy").encode_with_probs(x, np.array([1.0, 0.0, 0.0]))[0]
        np.testing.assert_allclose(forced, ref_forced, rtol=0, atol=1e-6)


def test_fast_encoder_empty_batch(export_dir):
    from koopsumo.models.export import load_model

    m = load_model(export_dir, backend="fast")
    assert m.encode(np.zeros((0, 31, 5))).shape == (0, m.d)


def _blocks(d: int, seed: int):
    rng = np.random.default_rng(seed)
    A = 0.9 * np.eye(d) + 0.05 * rng.standard_normal((d, d))
    return A, 0.1 * rng.standard_normal((d, 1)), rng.standard_normal((3, d))


@pytest.mark.parametrize(
    "kinds, held",
    [
        ("c", [0]),
        ("h", [0]),
        ("chhhhchtht", [0]),
        ("chhchhhhhhhhhhhhchh", [0, 3, 16]),
        ("cccc", [0, 2]),
        ("c" + "h" * 25, [0]),  # deeper than the horizon: the band cuts off
    ],
)
def test_free_response_map_equals_rollout(kinds, held):
    kinds = ["cav" if k == "c" else "hdv" for k in kinds]
    A, B, C = _blocks(6, seed=len(kinds))
    pred = CondensedPredictor(kinds, A, B, C, 0.12, 10, held=held)
    rng = np.random.default_rng(3)
    cav_x = rng.normal([40.0, 25.0, 0.0], [5.0, 2.0, 0.5], size=(pred.G, 3))
    hdv_s = rng.normal(size=(pred.nh, 6))
    v0 = rng.normal(25.0, 1.0, size=len(held))
    fast = pred.free_response(cav_x, hdv_s, v0)
    ref = pred.free_response_rollout(cav_x, hdv_s, v0)
    np.testing.assert_allclose(fast, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    if len(kinds) > 12:  # block banded: nnz grows with the chain, not with its square
        assert pred._free_map.nnz < 0.5 * pred._free_map.M.shape[0] * pred._free_map.M.shape[1]


@pytest.mark.parametrize(
    "kinds, held",
    [("chhchh", [0]), ("chhchhhhhhhhhhhhchh", [0, 3, 16]), ("chhchhchh", [0, 3, 6]), ("c" + "h" * 14, [0])],
)
def test_sparse_leader_correction_equals_rollout(kinds, held):
    """The sparse leader response (a predicted leader) equals the dense rollout's, per cut."""
    kinds = ["cav" if k == "c" else "hdv" for k in kinds]
    A, B, C = _blocks(6, seed=len(kinds) + 1)
    pred = CondensedPredictor(kinds, A, B, C, 0.12, 10, held=held)
    dv = np.random.default_rng(4).normal(0.0, 1.5, size=(len(held), 10))
    ref = pred.leader_response() @ dv.reshape(-1)
    np.testing.assert_allclose(pred.leader_correction(dv), ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
    # the chain predictor never builds its dense Gamma for free responses
    assert pred._gamma is None


def _mpc_qp():
    """The AdapKoopPC QP of a small perturbed platoon on the linearised car IDM."""
    from test_adapkooppc import make_obs

    from koopsumo.config import CAR
    from koopsumo.predictor.linear_idm import LinearIdmKoopman

    m = LinearIdmKoopman(CAR.model_dump(), v_eq=25.0, dt=0.12)
    obs = make_obs("chhchh", gap=38.0)
    rng = np.random.default_rng(5)
    obs.history[:, :, 0] += rng.normal(0.0, 0.8, size=obs.history.shape[:2])
    kinds = ["cav" if c else "hdv" for c in obs.is_cav[1:]]
    pred = CondensedPredictor(kinds, m.A, m.B, m.C, 0.12, 10)
    prob = MpcProblem(pred, MpcWeights(), MpcBounds())
    hdv = np.flatnonzero(~obs.is_cav[1:]) + 1
    cav = np.flatnonzero(obs.is_cav[1:]) + 1
    cav_x = np.stack([obs.gap[cav], obs.history[cav, -1, 0], np.array([0.3, -0.2])], axis=1)
    free = pred.free_response(cav_x, m.encode(obs.history[hdv]), 24.0)
    lo, hi = prob.state_bounds(np.full(len(kinds), 35.0))
    q, l, u = prob.vectors(free, np.array([24.5, 25.0]), lo, hi)
    return prob, q, l, u


def test_qp_backends_agree():
    prob, q, l, u = _mpc_qp()
    xs = {}
    for name, kw in (("osqp", {"eps_abs": 1e-6, "eps_rel": 1e-6}), ("daqp", {})):
        qp = make_qp(name, **kw)
        qp.setup(prob.P, q, prob.A, l, u)
        res = qp.solve()
        assert res.ok, res.status
        xs[name] = res.x
    np.testing.assert_allclose(xs["osqp"][: prob.nu], xs["daqp"][: prob.nu], atol=2e-3)


def test_slsqp_reference_agrees_with_osqp():
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "bench_performance", Path(__file__).resolve().parents[1] / "experiments" / "bench_performance.py"
    )
    bp = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bp)
    prob, q, l, u = _mpc_qp()
    qp = make_qp("osqp", eps_abs=1e-6, eps_rel=1e-6)
    qp.setup(prob.P, q, prob.A, l, u)
    x_osqp = qp.solve().x
    x, _, ok = bp.slsqp_solve(prob.P, q, prob.A, l, u, np.zeros(len(q)))
    assert ok
    np.testing.assert_allclose(x[: prob.nu], x_osqp[: prob.nu], atol=2e-3)


def test_controller_fast_backend_same_commands(tmp_path):
    """The controller with the fast encoder commands what it commands with the eager
    torch encoder, on a hand-made observation."""
    from test_adapkooppc import make_obs

    from koopsumo.data.windows import Normalizer
    from koopsumo.models.export import load_model, save_model
    from koopsumo.models.koopnet import build_model
    from koopsumo.models.spec import VARIANTS

    torch.manual_seed(2)
    norm = Normalizer(
        np.array([20.0, 30.0, 0.0, 0.0, 4.6]), np.array([8.0, 15.0, 1.0, 0.5, 1.0]), np.array([15.0, 8.0, 1.0]), 8.0
    )
    path = save_model(build_model(VARIANTS["S-AdapKoopnet"]).eval(), tmp_path / "S", {"normalization": norm.to_dict()})
    obs = make_obs("chhhchth")
    cmds = {}
    for backend in ("torch", "fast"):
        c = AdapKoopPC({"weights": {"slack": 1e3}}, None, model=load_model(path, backend=backend))
        c.reset(obs)
        cmds[backend] = c.act(obs)
    assert cmds["torch"].keys() == cmds["fast"].keys()
    for k in cmds["torch"]:
        assert abs(cmds["torch"][k] - cmds["fast"][k]) < 1e-3
    assert AdapKoopPC({"model": str(path), "encoder": {"backend": "fast"}}, None).model.backend == "fast"
