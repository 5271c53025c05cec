"""AdapKoopnet family: shapes, causality, variants, export/loader equivalence, errors."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from koopsumo.data.synthetic import synthetic_events
from koopsumo.data.windows import Normalizer, build_windows
from koopsumo.errors import DataError
from koopsumo.models.export import load_model, load_torch_model, save_model
from koopsumo.models.koopnet import KoopmanNet, build_model
from koopsumo.models.metrics import predict_physical, table_row, true_future
from koopsumo.models.spec import VARIANTS
from koopsumo.models.training import dwa_weights

torch.set_num_threads(1)  # robust on a shared, oversubscribed CPU
SMALL = dict(d_model=32, d_att=8, n_heads=4)


def small(name: str) -> torch.nn.Module:
    torch.manual_seed(0)
    spec = VARIANTS[name]
    return build_model(replace(spec, **SMALL) if spec.kind == "koopman" else replace(spec, d_model=32)).eval()


def batch(n: int = 4, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    return torch.randn(n, 46, 5, generator=g), torch.randn(n, 16, 3, generator=g), torch.randn(n, 15, generator=g)


@pytest.mark.parametrize("name", list(VARIANTS))
def test_every_variant_builds_and_trains_one_step(name: str) -> None:
    m = small(name).train()
    xw, es, vl = batch()
    terms = m.loss_terms(xw, es, vl, lc_windows=2)
    if VARIANTS[name].state_in_koopman:
        expected = {"L_P", "L_E"}  # C = [I, 0] fixed: L_C is identically 0
    else:
        expected = {"L_C", "L_P", "L_E"} if VARIANTS[name].kind == "koopman" else {"L_P"}
    assert set(terms) == expected
    loss = sum(terms.values())
    loss.backward()
    assert torch.isfinite(loss)
    assert m.predict(xw[:, :31], es[:, 0], vl).shape == (4, 15, 3)


def test_koopman_shapes_probs_and_bias_free_blocks() -> None:
    m = small("AdapKoopnet")
    s, p = m.encode(torch.randn(5, 31, 5))
    assert s.shape == (5, 32) and p.shape == (5, 3)
    torch.testing.assert_close(p.sum(-1), torch.ones(5))
    assert m.A.bias is None and m.B.bias is None and m.C.bias is None
    s2, p2 = small("Koopnet").encode(torch.randn(5, 31, 5))
    assert p2 is None and s2.shape == (5, 32)
    assert not hasattr(small("N-AdapKoopnet"), "C")
    assert VARIANTS["S-AdapKoopnet"].d_model == VARIANTS["AdapKoopnet"].d_model // 2


def test_sliding_windows_are_causal() -> None:
    """s(T+f) depends only on steps up to T+f: changing a later step leaves it unchanged."""
    m = small("AdapKoopnet")
    xw, _, _ = batch(2)
    wins = xw.unfold(1, 31, 1).permute(0, 1, 3, 2)
    assert wins.shape == (2, 16, 31, 5)
    torch.testing.assert_close(wins[:, 7], xw[:, 7:38])
    x2 = xw.clone()
    x2[:, 31 + 7] += 5.0  # step T + 8
    w2 = x2.unfold(1, 31, 1).permute(0, 1, 3, 2)
    s_a, _ = m.encode(wins[:, 7])
    s_b, _ = m.encode(w2[:, 7])
    torch.testing.assert_close(s_a, s_b)
    assert not torch.allclose(m.encode(wins[:, 8])[0], m.encode(w2[:, 8])[0])


def test_scenario_override() -> None:
    m = small("AdapKoopnet")
    x = torch.randn(3, 31, 5)
    s, p = m.encode(x)
    s_same, _ = m.encode(x, p)
    torch.testing.assert_close(s, s_same)
    s1, p1 = m.encode(x, torch.tensor([1.0, 0.0, 0.0]))
    torch.testing.assert_close(p1, torch.tensor([[1.0, 0.0, 0.0]] * 3))
    assert not torch.allclose(s, s1)


def test_dwa_weights() -> None:
    names = ["L_C", "L_P", "L_E"]
    assert dwa_weights([], names, 2.0) == {k: 1.0 for k in names}
    w = dwa_weights([{"L_C": 1, "L_P": 1, "L_E": 1}, {"L_C": 0.5, "L_P": 1, "L_E": 1}], names, 2.0)
    assert abs(sum(w.values()) - 3) < 1e-9 and w["L_C"] < w["L_P"]


# ---- export / loader -----------------------------------------------------------------
@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> tuple[KoopmanNet, Normalizer, Path, object]:
    ev = synthetic_events(4, 60)
    w = build_windows(ev, stride=3)
    norm = Normalizer.fit(w)
    m = small("AdapKoopnet")
    with torch.no_grad():  # make B and the non-unit scales matter
        m.B.weight.mul_(10)
    out = save_model(
        m, tmp_path_factory.mktemp("models") / "tiny", {"variant": "AdapKoopnet", "normalization": norm.to_dict()}
    )
    return m, norm, out, w


@pytest.mark.parametrize("backend", ["numpy", "torch", "jit"])
def test_export_reproduces_torch_prediction(exported: tuple, backend: str) -> None:
    m, norm, out, w = exported
    em = load_model(out, backend=backend)
    assert em.A.shape == (32, 32) and em.B.shape == (32, 1) and em.C.shape == (3, 32)
    assert em.A.dtype == np.float64 and em.d == 32 and em.P == 31 and em.dt == 0.12
    assert em.name == "tiny" and em.card["variant"] == "AdapKoopnet"
    ref = predict_physical(m, norm, w)  # torch model, scaled units -> physical
    got = em.predict(w.history(), w.v_leader())  # exported encoder + numpy A, B, C
    np.testing.assert_allclose(got, ref, rtol=1e-4, atol=1e-3 * np.abs(ref).max())
    # physical linearity: s(t+1) = A s + B v_leader [m/s], es = C s
    s = em.encode(w.history()[:5])
    vl = w.v_leader()[:5, 0:1]
    np.testing.assert_allclose((s @ em.A.T + vl @ em.B.T) @ em.C.T, got[:5, 0], rtol=1e-9, atol=1e-9)
    for n in (1, 8, 40):  # batched, including sizes the jit trace never saw
        x = np.repeat(w.history()[:1], n, axis=0)
        assert em.encode(x).shape == (n, 32)


def test_numpy_encoder_matches_torch_encoder(exported: tuple) -> None:
    _, _, out, w = exported
    a = load_model(out, backend="numpy").encode_with_probs(w.history()[:40])
    b = load_model(out, backend="torch").encode_with_probs(w.history()[:40])
    np.testing.assert_allclose(a[0], b[0], atol=1e-5)
    np.testing.assert_allclose(a[1], b[1], atol=1e-6)
    forced = load_model(out, backend="numpy").encode(w.history()[:4], np.array([0, 1.0, 0]))
    forced_t = load_model(out, backend="torch").encode(w.history()[:4], np.array([0, 1.0, 0]))
    np.testing.assert_allclose(forced, forced_t, atol=1e-5)


def test_loader_errors(exported: tuple, tmp_path: Path) -> None:
    _, _, out, _ = exported
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(out, bad)
    data = (bad / "model.safetensors").read_bytes()
    (bad / "model.safetensors").write_bytes(data[: len(data) // 2])
    with pytest.raises(DataError, match="corrupt or truncated"):
        load_model(bad)
    shutil.rmtree(bad)
    shutil.copytree(out, bad)
    card = json.loads((bad / "card.json").read_text())
    card["d"] = 64
    (bad / "card.json").write_text(json.dumps(card))
    with pytest.raises(DataError, match="shape"):
        load_model(bad)
    (bad / "card.json").write_text("{not json")
    with pytest.raises(DataError, match="JSON"):
        load_model(bad)
    with pytest.raises(DataError, match="not found"):
        load_model(tmp_path / "nothing")
    with pytest.raises(DataError, match="expected"):
        load_model(out, backend="numpy").encode(np.zeros((2, 30, 5)))


def test_nonlinear_variant_not_loadable_for_controller(tmp_path: Path) -> None:
    norm = Normalizer(np.zeros(5), np.ones(5), np.ones(3), 1.0)
    out = save_model(small("N-AdapKoopnet"), tmp_path / "n", {"normalization": norm.to_dict()})
    with pytest.raises(DataError, match="no linear decoder"):
        load_model(out)
    m, card = load_torch_model(out)  # evaluation can still use it
    assert card["linear_koopman"] is False and not hasattr(m, "C")


def test_table_row_layout() -> None:
    w = build_windows(synthetic_events(2, 50))
    t = true_future(w)
    row = table_row(t + 0.1, t)
    assert list(row) == ["v_0.6s", "v_1.2s", "v_1.8s", "v_avg", "h_0.6s", "h_1.2s", "h_1.8s", "h_avg"]
    assert all(abs(v - 0.1) < 1e-9 for v in row.values())


@pytest.mark.parametrize("name", ["Koopnet", "S-AdapKoopnet"])
def test_other_linear_variants_export(tmp_path: Path, name: str) -> None:
    w = build_windows(synthetic_events(2, 50), stride=4)
    norm = Normalizer.fit(w)
    m = small(name)
    out = save_model(m, tmp_path / name, {"normalization": norm.to_dict()})
    for backend in ("numpy", "jit"):
        em = load_model(out, backend=backend)
        np.testing.assert_allclose(
            em.predict(w.history(), w.v_leader()), predict_physical(m, norm, w), rtol=1e-4, atol=1e-3
        )


def test_state_inclusive_variant_export(tmp_path: Path) -> None:
    """AdapKoopnet-SI: s = [es / es_scale, g], C = [I, 0] fixed (physical: [diag(es_scale), 0]);
    every backend's encoder + exported A, B, C reproduce the torch multi-step prediction."""
    w = build_windows(synthetic_events(3, 60), stride=3)
    norm = Normalizer.fit(w)
    m = small("AdapKoopnet-SI")
    m.set_normalization(norm.x_mean, norm.x_std, norm.es_scale)
    assert not any(n.startswith("C.") for n, _ in m.named_parameters())  # C not trained
    with torch.no_grad():
        m.B.weight.mul_(10)
    out = save_model(m, tmp_path / "aks", {"variant": "AdapKoopnet-SI", "normalization": norm.to_dict()})
    ref = predict_physical(m, norm, w)
    for backend in ("numpy", "torch", "jit", "fast"):
        em = load_model(out, backend=backend)
        assert em.A.shape == (32, 32) and em.B.shape == (32, 1) and em.C.shape == (3, 32)
        np.testing.assert_allclose(em.C[:, :3], np.diag(norm.es_scale), rtol=1e-12)
        assert np.all(em.C[:, 3:] == 0)
        s = em.encode(w.history())
        es_T = w.es()[:, 0]  # exact, linear reconstruction of [h, v, dv] at T
        np.testing.assert_allclose(s @ em.C.T, es_T, rtol=1e-5, atol=1e-4)
        got = em.predict(w.history(), w.v_leader())
        np.testing.assert_allclose(got, ref, rtol=1e-4, atol=1e-3 * np.abs(ref).max())


def test_kinematic_variant_export(tmp_path: Path) -> None:
    """AdapKoopnet-K: s = [h, v, dv, a (physical), g]; the h, v, dv rows of A, B are fixed
    (not trained) to the exact one-step kinematics, C = [I_3, 0]; every backend's encoder
    + exported A, B, C reproduce the torch multi-step prediction."""
    w = build_windows(synthetic_events(3, 60), stride=3)
    norm = Normalizer.fit(w)
    m = small("AdapKoopnet-K")
    m.set_normalization(norm.x_mean, norm.x_std, norm.es_scale, norm.vl_scale)
    trained = {n for n, _ in m.named_parameters()}
    assert "A.free" in trained and "B.free" in trained
    assert not any(n in trained for n in ("A.fixed", "B.fixed", "C.weight"))  # fixed rows, C
    assert tuple(m.A.free.shape) == (29, 32) and tuple(m.B.free.shape) == (29, 1)
    with torch.no_grad():
        m.B.free.mul_(10)
    out = save_model(m, tmp_path / "akk", {"variant": "AdapKoopnet-K", "normalization": norm.to_dict(), "dt": 0.12})
    ref = predict_physical(m, norm, w)
    dt = 0.12
    A_kin = np.zeros((3, 32))
    A_kin[0, :2] = [1.0, -dt]
    A_kin[1, [1, 3]] = [1.0, dt]
    A_kin[2, [1, 3]] = [-1.0, -dt]
    for backend in ("numpy", "torch", "jit", "fast"):
        em = load_model(out, backend=backend)
        assert em.A.shape == (32, 32) and em.B.shape == (32, 1) and em.C.shape == (3, 32)
        assert np.array_equal(em.A[:3], A_kin)  # exact kinematics, not float32 copies
        assert np.array_equal(em.B[:3, 0], [dt, 0.0, 1.0])
        assert np.array_equal(em.C, np.eye(3, 32))
        s = em.encode(w.history())
        raw = w.history()[:, -1]  # [v, h, dv, a, l]
        np.testing.assert_allclose(s[:, :4], raw[:, [1, 0, 2, 3]], rtol=1e-5, atol=1e-4)
        got = em.predict(w.history(), w.v_leader())
        np.testing.assert_allclose(got, ref, rtol=1e-4, atol=1e-3 * np.abs(ref).max())
    # a +1 m/s leader step from the same state: the one-step response is the kinematics
    em = load_model(out, backend="numpy")
    s = em.encode(w.history()[:1])
    d1 = (em.A @ s[0] + em.B[:, 0] * 1.0) - (em.A @ s[0])
    np.testing.assert_allclose(em.C @ d1, [dt, 0.0, 1.0], atol=1e-12)


def test_save_model_replaces_folder_atomically(tmp_path: Path) -> None:
    norm = Normalizer(np.zeros(5), np.ones(5), np.ones(3), 1.0)
    out = save_model(small("Koopnet"), tmp_path / "k", {"normalization": norm.to_dict(), "description": "one"})
    out = save_model(small("Koopnet"), tmp_path / "k", {"normalization": norm.to_dict(), "description": "two"})
    assert json.loads((out / "card.json").read_text())["description"] == "two"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["k"]  # no .tmp / .old left behind
    load_model(out, backend="numpy")


@pytest.mark.parametrize("name", ["AdapKoopnet-K", "AdapKoopnet", "MLP"])
def test_loss_es_weights_drop_the_dv_target_and_default_to_the_paper_loss(name: str) -> None:
    m = small(name).train()
    xw, es, vl = batch()
    torch.manual_seed(1)
    plain = m.loss_terms(xw, es, vl, lc_windows=None)
    torch.manual_seed(1)
    ones = m.loss_terms(xw, es, vl, lc_windows=None, es_w=torch.ones(3))
    for k in plain:
        torch.testing.assert_close(plain[k], ones[k])
    w = torch.tensor([1.0, 1.0, 0.0])
    es2 = es.clone()
    es2[:, 1:, 2] += 5.0  # other future dv targets: no effect on L_P, L_C with weight 0 on dv
    torch.manual_seed(1)
    a = m.loss_terms(xw, es, vl, lc_windows=None, es_w=w)
    torch.manual_seed(1)
    b = m.loss_terms(xw, es2, vl, lc_windows=None, es_w=w)
    torch.testing.assert_close(a["L_P"], b["L_P"])
    torch.manual_seed(1)
    assert not torch.allclose(m.loss_terms(xw, es2, vl, lc_windows=None)["L_P"], plain["L_P"])
