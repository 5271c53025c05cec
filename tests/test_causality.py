"""Causality through the project's own windowing and training path (issue #19).

A window with first step ``s`` in its event has its last history step at
``T = s + P - 1``. What the model may see (the encoder input and the leader speeds
that drive the rollout) must not change when the follower's own data strictly after
T change; what it is scored on (es at T+1..T+F) must. These tests call
``build_windows``, ``Windows.history/es/v_leader``, ``to_tensors``, ``true_future``,
``predict_physical`` and ``KoopmanNet.loss_terms`` (the training loss) and compare with
rows indexed directly in the events table, so a window shifted by one step in either
direction fails them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
import torch

from koopsumo.data.synthetic import synthetic_events
from koopsumo.data.windows import Normalizer, build_windows
from koopsumo.models.koopnet import build_model
from koopsumo.models.metrics import predict_physical, to_tensors, true_future
from koopsumo.models.spec import VARIANTS

torch.set_num_threads(1)
P, F = 31, 15
START = 7  #: the window under test starts at step 7 of its event
T = START + P - 1  #: its last history step (index in the event)


def _events() -> pd.DataFrame:
    return synthetic_events(3, 70, seed=1)


def _window(w, event: int = 1, start: int = START) -> int:
    hit = np.flatnonzero((w.event == event) & (w.start == start))
    assert len(hit) == 1
    return int(hit[0])


def _perturb_after(ev: pd.DataFrame, event_id: str, after: int, by: float = 3.0) -> pd.DataFrame:
    """The follower's own v, h, a of one event raised by ``by`` at steps > ``after``; the
    leader's speed (an exogenous input, known over the horizon) is left as it is."""
    out = ev.copy()
    rows = np.flatnonzero(out["event_id"].to_numpy() == event_id)[after + 1 :]
    for col in ("v", "h", "a"):
        out.loc[out.index[rows], col] += by
    return out


def test_window_rows_are_the_event_rows() -> None:
    """history = event rows START..T, targets = rows T+1..T+F, leader input = rows T..T+F-1."""
    ev = _events()
    w = build_windows(ev, P, F, stride=1)
    i = _window(w)
    g = ev[ev.event_id == w.event_ids[1]].reset_index(drop=True)
    x = np.stack([g.v, g.h, g.v_leader - g.v, g.a, g.length], axis=1)
    np.testing.assert_allclose(w.history()[i], x[START : T + 1], rtol=1e-6)
    np.testing.assert_allclose(true_future(w)[i], x[T + 1 : T + 1 + F][:, [1, 0, 2]], rtol=1e-6)
    np.testing.assert_allclose(w.es()[i, 0], x[T, [1, 0, 2]], rtol=1e-6)
    np.testing.assert_allclose(w.v_leader()[i], g.v_leader.to_numpy()[T : T + F], rtol=1e-5)


def test_future_data_change_targets_not_inputs() -> None:
    ev = _events()
    eid = "syn:1"
    base = build_windows(ev, P, F, stride=1)
    late = build_windows(_perturb_after(ev, eid, T), P, F, stride=1)
    at_t = build_windows(_perturb_after(ev, eid, T - 1), P, F, stride=1)
    i = _window(base)
    assert _window(late) == i and _window(at_t) == i
    # inputs: bitwise the same when only steps > T changed ...
    np.testing.assert_array_equal(late.history()[i], base.history()[i])
    np.testing.assert_allclose(late.v_leader()[i], base.v_leader()[i], rtol=1e-6)
    np.testing.assert_array_equal(late.es()[i, 0], base.es()[i, 0])
    # ... and different when step T itself changed (so the window is not one step early)
    assert not np.allclose(at_t.history()[i, -1], base.history()[i, -1])
    # targets: every future step changed
    d = np.abs(true_future(late)[i] - true_future(base)[i])
    assert np.all(d[:, :2] > 1.0), d
    # the network's tensors of the training/evaluation path follow the same split
    norm = Normalizer.fit(base)
    xa, ea, va = to_tensors(base, norm)
    xb, eb, vb = to_tensors(late, norm)
    torch.testing.assert_close(xa[i, :P], xb[i, :P], rtol=0, atol=0)
    torch.testing.assert_close(va[i], vb[i], rtol=1e-6, atol=1e-6)
    assert not torch.allclose(xa[i, P:], xb[i, P:])
    assert not torch.allclose(ea[i, 1:], eb[i, 1:])


def _small(name: str) -> torch.nn.Module:
    torch.manual_seed(0)
    return build_model(replace(VARIANTS[name], d_model=32, d_att=8, n_heads=4)).eval()


@pytest.mark.parametrize("name", ["AdapKoopnet", "AdapKoopnet-K"])
def test_predictions_do_not_see_the_future(name: str) -> None:
    ev = _events()
    eid = "syn:1"
    base = build_windows(ev, P, F, stride=1)
    late = build_windows(_perturb_after(ev, eid, T), P, F, stride=1)
    norm = Normalizer.fit(base)
    m = _small(name)
    i = _window(base)
    pa = predict_physical(m, norm, base.subset(np.array([i])))
    pb = predict_physical(m, norm, late.subset(np.array([i])))
    np.testing.assert_allclose(pa, pb, rtol=1e-5, atol=1e-6)
    # a window that ends one step later does see the change
    j = _window(base, start=START + 1)
    assert not np.allclose(
        predict_physical(m, norm, base.subset(np.array([j]))),
        predict_physical(m, norm, late.subset(np.array([j]))),
        atol=1e-4,
    )


@pytest.mark.parametrize("name", ["AdapKoopnet", "AdapKoopnet-K"])
def test_training_prediction_loss_has_no_gradient_from_future_inputs(name: str) -> None:
    """L_P (Eq. 19) scores the rollout from s(T): its gradient with respect to the
    encoder input after T must be exactly zero, at T it must not be."""
    w = build_windows(_events(), P, F, stride=5)
    norm = Normalizer.fit(w)
    xw, es_t, vl = to_tensors(w.subset(np.arange(6)), norm)
    m = _small(name)
    xw = xw.clone().requires_grad_(True)
    terms = m.loss_terms(xw, es_t, vl, lc_windows=None)
    (gx,) = torch.autograd.grad(terms["L_P"], xw)
    assert torch.count_nonzero(gx[:, P:]) == 0
    assert torch.all(gx[:, P - 1].abs().sum(-1) > 0)
    # L_E compares with s(T + F): it does reach the last step
    (ge,) = torch.autograd.grad(m.loss_terms(xw, es_t, vl, lc_windows=None)["L_E"], xw)
    assert torch.all(ge[:, P + F - 1].abs().sum(-1) > 0)
