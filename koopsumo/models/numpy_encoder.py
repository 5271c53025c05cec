"""Pure-numpy forward pass of the Koopman encoder (inference only, no torch).

Mirrors :meth:`koopsumo.models.koopnet.KoopmanNet.encode` in eval mode (dropout off)
block by block, walking the :class:`~koopsumo.models.layout.EncoderLayout` of the
card's spec (the same declaration the torch module is built from), in float32. This
is the runtime's default backend: loading a model and running the controller import
no torch. Tests check that it gives the torch module's s to float tolerance.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from koopsumo.models.layout import Attention, Dense, EncoderLayout, Norm, encoder_layout
from koopsumo.models.spec import ES_INDEX, sinusoidal_encoding

_ACT = {"none": lambda z: z, "relu": lambda z: np.maximum(z, 0.0, out=z), "tanh": lambda z: np.tanh(z, out=z)}


def _softmax(z: np.ndarray, axis: int) -> np.ndarray:
    z = z - z.max(axis=axis, keepdims=True)
    e = np.exp(z)
    return e / e.sum(axis=axis, keepdims=True)


def _layernorm(x: np.ndarray, w: np.ndarray, b: np.ndarray, eps: float = 1e-5) -> np.ndarray:
    mu = x.mean(axis=-1, keepdims=True)
    var = ((x - mu) ** 2).mean(axis=-1, keepdims=True)
    return (x - mu) / np.sqrt(var + eps) * w + b


class NumpyEncoder:
    """``NumpyEncoder(weights, spec)``; ``__call__(xn (n, P, 5)) -> (s (n, d), probs)``.

    Every tensor is taken through the layout: Dense weights pre-transposed once, so the
    hot path is ``x @ W + b`` on 2-D views (BLAS directly)."""

    def __init__(self, weights: dict[str, np.ndarray], spec: dict) -> None:
        lay = encoder_layout(spec)
        lay.check(weights)
        self.layout: EncoderLayout = lay
        self.used: set[str] = set()  #: tensor names read (tests compare with the layout)
        self._w = {k: v for k, v in weights.items()}
        self._p: dict[str, Any] = {}
        for block in lay.blocks():
            for part in block.parts() if isinstance(block, Attention) else (block,):
                self._p[part.name] = self._take(part)
        if lay.adaptive:
            _, dsr_se, _, _ = lay.adaptive_blocks()
            te = sinusoidal_encoding(lay.P + 1, lay.d_model)
            self.te = te[: lay.P]
            self.se = (te[lay.P] + self._p[dsr_se.name])[None, None, :]
        del self._w

    def _take(self, part: Any) -> Any:
        names = list(part.tensors())
        self.used.update(names)
        arrs = [np.asarray(self._w[n], np.float32) for n in names]
        if isinstance(part, Dense):
            return np.ascontiguousarray(arrs[0].T), arrs[1]
        return tuple(arrs) if isinstance(part, Norm) else arrs[0]

    def _dense(self, x: np.ndarray, block: Dense) -> np.ndarray:
        W, b = self._p[block.name]
        return _ACT.get(block.act, _ACT["none"])(x @ W + b)

    def _norm(self, x: np.ndarray, block: Norm) -> np.ndarray:
        return _layernorm(x, *self._p[block.name])

    def _attn(self, x: np.ndarray, blk: Attention) -> np.ndarray:
        H, da = blk.n_heads, blk.d_att
        n, L, D = x.shape
        x = x.reshape(n * L, D)  # 2-D matmuls hit BLAS directly (3-D @ 2-D loops per slice)
        qkv = self._dense(x, blk.qkv).reshape(n, L, 3, H, da)
        q = qkv[:, :, 0].transpose(0, 2, 1, 3)
        k = qkv[:, :, 1].transpose(0, 2, 3, 1)
        v = qkv[:, :, 2].transpose(0, 2, 1, 3)
        att = _softmax((q @ k) * np.float32(1.0 / math.sqrt(da)), axis=-1)
        y = (att @ v).transpose(0, 2, 1, 3).reshape(n * L, H * da)
        x = self._norm(self._dense(y, blk.out) + x, blk.ln1)
        x = self._norm(self._dense(self._dense(x, blk.ffn1), blk.ffn2) + x, blk.ln2)
        return x.reshape(n, L, D)

    def _characteristics(self, xn: np.ndarray, scenario_probs: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
        """ITE -> DTI -> DSR -> DCSE (Eq. 9-14): (dc (n, D), probs (n, K))."""
        lay = self.layout
        ite, _, dsr_head, dcse_wfc = lay.adaptive_blocks()
        n, L, _ = xn.shape
        h = self._dense(xn.reshape(n * L, 5), ite).reshape(n, L, -1) + self.te[:L]
        h = self._attn(h, lay.attention[0])
        tok = np.broadcast_to(self.se, (n, 1, h.shape[2]))
        zz = self._attn(np.concatenate([tok, h], axis=1), lay.attention[1])
        W, b = self._p[dsr_head.name]
        probs = _softmax(zz[:, 0] @ W + b, axis=-1)
        if scenario_probs is not None:
            probs = np.broadcast_to(np.asarray(scenario_probs, np.float32), probs.shape)
        h_tc = zz[:, 1:]
        wfc = self._p[dcse_wfc.name]
        score = ((h_tc.reshape(n * L, -1) @ wfc).reshape(n, L, -1) @ probs[:, :, None])[..., 0]
        a = _softmax(score, axis=-1)
        return (a[:, None, :] @ h_tc)[:, 0], probs

    def __call__(
        self, xn: np.ndarray, scenario_probs: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """s (n, d) float32 and scenario probabilities (n, K) (None without DSR)."""
        lay = self.layout
        xn = np.asarray(xn, np.float32)
        probs = None
        if lay.encoder == "window_mlp":
            z = xn.reshape(len(xn), -1)
            for blk in lay.wmlp:
                z = self._dense(z, blk)
        else:
            z = xn[:, -1, list(ES_INDEX)]
            for blk in lay.ese:
                z = self._dense(z, blk)
            if lay.adaptive:
                dc, probs = self._characteristics(xn, scenario_probs)
                z = np.concatenate([dc, z], axis=-1)
        a_, b_ = np.split(self._dense(z, lay.fuse), 2, axis=-1)
        s = a_ / (1.0 + np.exp(-b_))
        if lay.es_in:  # state-inclusive: s = [es / es_scale, g]; kinematic: s = [h, v, dv, a (raw), g]
            w_, b0 = (self._p[t.name] for t in lay.es_in)
            s = np.concatenate([xn[:, -1, list(lay.state_idx)] * w_ + b0, s], axis=-1)
        return s, probs
