"""Fused torch inference path of the Koopman encoder (backend ``"fast"``; needs torch).

Same function as :meth:`koopsumo.models.koopnet.KoopmanNet.encode` in eval mode and as
:class:`koopsumo.models.numpy_encoder.NumpyEncoder`, taking its tensors through the
same :class:`~koopsumo.models.layout.EncoderLayout`, rewritten for per-step latency:

- torch eager kernels under ``inference_mode`` (no autograd, no TorchScript, so a new
  batch size costs nothing, unlike the frozen trace of backend ``"jit"``);
- every Dense is one ``addmm`` on a 2-D view, weights pre-transposed once at load;
  attention is torch's fused ``scaled_dot_product_attention``; LayerNorm fused;
- the input normalisation ``(x - mean) / std`` is folded into the first layers
  (ITE, explicit-state encoder, window MLP), so raw physical histories go in;
- the special token of the scenario-recognition layer is a constant: its Q, K, V
  rows are computed once at load.

Float32 throughout. Results equal the other backends to float tolerance
(``tests/test_performance_equivalence.py``). Thread count: never changed here; on a
shared machine pin one thread (two OpenMP threads on an oversubscribed CPU spin-wait).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from koopsumo.errors import DataError
from koopsumo.models.layout import Attention, Dense, encoder_layout
from koopsumo.models.spec import ES_INDEX, sinusoidal_encoding


class FastEncoder:
    """``FastEncoder(weights, spec, x_mean, x_std)``; ``encode(x raw (n, P, 5)) -> s (n, d)``."""

    def __init__(self, weights: dict[str, np.ndarray], spec: dict, x_mean: np.ndarray, x_std: np.ndarray) -> None:
        import torch

        self._torch = torch
        lay = self.layout = encoder_layout(spec)
        lay.check(weights, "fast encoder")
        self.used: set[str] = set()
        self._src, self.P, self.D = weights, lay.P, lay.d_model
        mean = np.asarray(x_mean, np.float64)
        std = np.asarray(x_std, np.float64)
        w: dict[str, Any] = {}
        if lay.encoder == "window_mlp":  # the flattened window: feature f of step t at t * 5 + f
            m, sd = np.tile(mean, lay.P), np.tile(std, lay.P)
            for i, blk in enumerate(lay.wmlp):
                w[blk.name] = self._dense(blk, (m, sd) if i == 0 else None)
        else:
            for i, blk in enumerate(lay.ese):
                w[blk.name] = self._dense(blk, (mean[list(ES_INDEX)], std[list(ES_INDEX)]) if i == 0 else None)
        w[lay.fuse.name] = self._dense(lay.fuse)
        if lay.adaptive:
            ite, dsr_se, dsr_head, dcse_wfc = lay.adaptive_blocks()
            w[ite.name] = self._dense(ite, (mean, std))
            for att in lay.attention:
                for part in att.parts():
                    w[part.name] = (
                        self._dense(part) if isinstance(part, Dense) else tuple(self._t(a) for a in self._read(part))
                    )
            te = sinusoidal_encoding(lay.P + 1, lay.d_model)
            w["te"] = self._t(te[: lay.P])
            se = te[lay.P] + self._read(dsr_se)[0]  # special token (D,)
            qkv_w, qkv_b = (np.asarray(a, np.float32) for a in self._read(lay.attention[1].qkv))
            w["se"], w["se.qkv"] = self._t(se), self._t(se @ qkv_w.T + qkv_b)
            w[dsr_head.name] = self._dense(dsr_head)
            w[dcse_wfc.name] = self._t(self._read(dcse_wfc)[0])
        if lay.es_in:
            # s[:k] = ((x - mean) / std)[idx] * es_in_w + es_in_b = x[idx] * ws + bs (raw input)
            ew, eb = (np.asarray(self._read(t)[0], np.float64) for t in lay.es_in)
            idx = list(lay.state_idx)
            w["es.w"], w["es.b"] = self._t(ew / std[idx]), self._t(eb - ew * mean[idx] / std[idx])
        self.w = w
        self.d = lay.d_koop
        del self._src

    def _read(self, part: Any) -> list[np.ndarray]:
        names = list(part.tensors())
        self.used.update(names)
        return [np.asarray(self._src[n]) for n in names]

    def _t(self, a: np.ndarray) -> Any:
        return self._torch.from_numpy(np.ascontiguousarray(np.asarray(a, np.float32)))

    def _dense(self, blk: Dense, fold: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[Any, Any]:
        """(W^T, b) of a Dense; ``fold`` = (mean, std) of its input folds the normalisation in."""
        W, b = (np.asarray(a, np.float64) for a in self._read(blk))
        if fold is not None:
            W = W / fold[1][None, :]
            b = b - W @ fold[0]
        return self._t(W.T), self._t(b)

    def _lin(self, x: Any, blk: Dense) -> Any:
        W, b = self.w[blk.name]
        y = self._torch.addmm(b, x, W)
        return y.relu_() if blk.act == "relu" else y.tanh_() if blk.act == "tanh" else y

    def _attention(self, x: Any, qkv: Any, blk: Attention) -> Any:
        """One attention layer (Eq. 10-11) from x (n, L, D) and its projections qkv."""
        torch, w = self._torch, self.w
        F = torch.nn.functional
        n, L, D = x.shape
        q, k, v = qkv.view(n, L, 3, blk.n_heads, blk.d_att).permute(2, 0, 3, 1, 4).unbind(0)
        y = F.scaled_dot_product_attention(q, k, v).transpose(1, 2).reshape(n * L, -1)
        h = F.layer_norm(self._lin(y, blk.out).add_(x.reshape(n * L, D)), (D,), *w[blk.ln1.name])
        out = F.layer_norm(self._lin(self._lin(h, blk.ffn1), blk.ffn2).add_(h), (D,), *w[blk.ln2.name])
        return out.view(n, L, D)

    def _characteristics(self, x: Any) -> tuple[Any, Any]:
        torch, w, lay = self._torch, self.w, self.layout
        ite, _, dsr_head, dcse_wfc = lay.adaptive_blocks()
        n, L, _ = x.shape
        D = self.D
        dti, dsr = lay.attention
        h = self._lin(x.reshape(n * L, 5), ite).view(n, L, D).add_(w["te"][:L])
        h = self._attention(h, self._lin(h.view(n * L, D), dti.qkv).view(n, L, -1), dti)
        # DSR: the constant special token first; its Q, K, V rows were computed at load
        qkv = torch.cat([w["se.qkv"].expand(n, 1, -1), self._lin(h.reshape(n * L, D), dsr.qkv).view(n, L, -1)], dim=1)
        zz = self._attention(torch.cat([w["se"].expand(n, 1, D), h], dim=1), qkv, dsr)
        probs = torch.softmax(self._lin(zz[:, 0], dsr_head), dim=-1)
        h_tc = zz[:, 1:]
        score = torch.bmm(h_tc, (w[dcse_wfc.name] @ probs.T).T.unsqueeze(-1)).squeeze(-1)  # (n, L)
        dc = torch.bmm(torch.softmax(score, dim=-1).unsqueeze(1), h_tc).squeeze(1)
        return dc, probs

    def _forward(self, x: Any) -> tuple[Any, Any]:
        torch, lay = self._torch, self.layout
        probs = None
        if lay.encoder == "window_mlp":
            z = x.reshape(len(x), -1)
            for blk in lay.wmlp:
                z = self._lin(z, blk)
        else:
            z = x[:, -1, list(ES_INDEX)]
            for blk in lay.ese:
                z = self._lin(z, blk)
            if lay.adaptive:
                dc, probs = self._characteristics(x)
                z = torch.cat([dc, z], dim=-1)
        a, b = self._lin(z, lay.fuse).chunk(2, dim=-1)
        g = a * torch.sigmoid(b)
        if lay.es_in:
            g = torch.cat([x[:, -1, list(lay.state_idx)] * self.w["es.w"] + self.w["es.b"], g], dim=-1)
        return g, probs

    def encode_with_probs(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Koopman states (n, d) float64 and scenario probabilities (n, K) (None without
        DSR) from RAW histories x (n, P, 5) [v m/s, h m, dv m/s, a m/s^2, l m], oldest first."""
        x = np.asarray(x)
        if x.ndim != 3 or x.shape[1] != self.P or x.shape[2] != 5:
            raise DataError(f"encode: x has shape {x.shape}; expected (n, {self.P}, 5) = [v, h, dv, a, l]")
        if x.shape[0] == 0:
            return np.zeros((0, self.d)), None
        with self._torch.inference_mode():
            s, p = self._forward(self._torch.from_numpy(np.ascontiguousarray(x, np.float32)))
            return s.numpy().astype(np.float64), None if p is None else p.numpy()

    def encode(self, x: np.ndarray) -> np.ndarray:
        """Koopman states (n, d) float64 from raw histories (n, P, 5)."""
        return self.encode_with_probs(x)[0]
