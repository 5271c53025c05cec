"""Distillation into the window-MLP encoder (AdapKoopnet-KD): the student keeps the
teacher's Koopman part exactly, the closed-form F-step response equals the rollout,
training lowers the distillation loss, and the export loads without torch backends."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

torch = pytest.importorskip("torch")
torch.set_num_threads(1)

from koopsumo.data.windows import Normalizer  # noqa: E402
from koopsumo.models.distill import SHARED, _losses, horizon_weights, make_student, response_maps  # noqa: E402
from koopsumo.models.koopnet import build_model  # noqa: E402
from koopsumo.models.spec import VARIANTS  # noqa: E402

NORM = Normalizer(
    np.array([20.0, 30.0, 0.1, 0.0, 4.6]), np.array([8.0, 15.0, 1.0, 0.5, 1.0]), np.array([15.0, 8.0, 1.0]), 8.0
)


def _teacher():
    torch.manual_seed(0)
    t = build_model(replace(VARIANTS["AdapKoopnet-K"], d_model=32, d_att=8)).eval()
    t.set_normalization(NORM.x_mean, NORM.x_std, NORM.es_scale, NORM.vl_scale)
    return t


def test_student_shares_the_teachers_koopman_part():
    t = _teacher()
    s = make_student(t, {"d_model": 16})
    ts, ss = t.state_dict(), s.state_dict()
    for k in SHARED:
        assert torch.equal(ts[k], ss[k]), k
    assert not any(p.requires_grad for p in s.A.parameters()) and not any(p.requires_grad for p in s.B.parameters())
    x = torch.randn(3, 31, 5)
    with torch.no_grad():  # the copied state entries [h, v, dv, a] agree exactly
        assert torch.allclose(t.encode(x)[0][:, :4], s.encode(x)[0][:, :4])


def test_response_maps_equal_the_rollout():
    s = make_student(_teacher(), {"d_model": 16})
    phi, gam = response_maps(s, 15)
    x, vl = torch.randn(4, 31, 5), torch.randn(4, 15)
    with torch.no_grad():
        ref = s.predict(x, None, vl)
        s0, _ = s.encode(x)
        got = torch.einsum("fkd,nd->nfk", phi, s0) + torch.einsum("fkj,nj->nfk", gam, vl)
    torch.testing.assert_close(got, ref, rtol=1e-4, atol=1e-4 * float(ref.abs().max()))


def test_training_steps_lower_the_distillation_loss():
    t = _teacher()
    s = make_student(t, {"d_model": 16})
    torch.manual_seed(1)
    xh, vl, es_t = torch.randn(64, 31, 5), torch.randn(64, 15), torch.randn(64, 16, 3)
    with torch.no_grad():
        s_t = t.encode(xh)[0]
    phi, gam = response_maps(s, 15)
    w = horizon_weights(s_t, es_t, vl, phi, gam)
    assert w.shape == (15, 3) and torch.isclose(w.mean(), torch.tensor(1.0))
    opt = torch.optim.Adam([p for p in s.parameters() if p.requires_grad], lr=1e-2)
    first = None
    for _ in range(60):
        l_d, _ = _losses(s, xh, s_t, es_t, vl, phi, gam, w)
        first = float(l_d.detach()) if first is None else first
        opt.zero_grad()
        l_d.backward()
        opt.step()
    assert float(l_d.detach()) < 0.5 * first


def test_student_exports_teachers_abc_and_backends_agree(tmp_path):
    from koopsumo.models.export import save_model
    from koopsumo.models.loader import load_model

    t = _teacher()
    s = make_student(t, {"d_model": 16}).eval()
    card = {"normalization": NORM.to_dict()}
    pt, ps = save_model(t, tmp_path / "T", card), save_model(s, tmp_path / "S", card)
    mt, ms = load_model(pt), load_model(ps)
    for k in ("A", "B", "C"):
        np.testing.assert_array_equal(getattr(mt, k), getattr(ms, k))
    x = np.random.default_rng(0).normal([20, 35, 0, 0, 5], [4, 8, 1, 0.4, 2.5], size=(7, 31, 5))
    ref = load_model(ps, backend="torch").encode(x)
    for b in ("numpy", "fast"):
        got = load_model(ps, backend=b).encode(x)
        assert np.abs(got - ref).max() <= 1e-5 * np.abs(ref).max()
