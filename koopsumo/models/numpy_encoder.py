"""Pure-numpy forward pass of the Koopman encoder (inference only, no torch).

Mirrors :meth:`koopsumo.models.koopnet.KoopmanNet.encode` in eval mode (dropout off)
operation by operation (state-inclusive variant included), in float32, for the online controller: at batch sizes of a
platoon (8-50 vehicles) the per-op overhead of eager torch dominates, and numpy with
BLAS matmuls is faster (measured in ``experiments/bench_models.py``). A test checks
that both give the same s to float tolerance.
"""
from __future__ import annotations

import math

import numpy as np

from koopsumo.errors import DataError

ES_INDEX = [1, 0, 2]
#: kinematic variant (``kinematic_rows``): s[:4] = raw [h, v, dv, a] of the last step
KIN_INDEX = [1, 0, 2, 3]


def state_index(spec: dict) -> list[int]:
    """Input features copied into s ahead of the GLU features g: [] (paper variants),
    [h, v, dv] (``state_in_koopman``) or [h, v, dv, a] (``kinematic_rows``)."""
    if not spec.get("state_in_koopman", False):
        return []
    return list(KIN_INDEX) if spec.get("kinematic_rows", False) else list(ES_INDEX)


def sinusoidal_encoding(n_pos: int, dim: int) -> np.ndarray:
    """Same table as the torch model (Eq. 8); shape (n_pos, dim) float32."""
    pos = np.arange(n_pos, dtype=np.float32)[:, None]
    i2 = np.arange(0, dim, 2, dtype=np.float32)[None, :]
    ang = pos / np.power(np.float32(10000.0), i2 / np.float32(dim))
    te = np.zeros((n_pos, dim), np.float32)
    te[:, 0::2] = np.sin(ang)
    te[:, 1::2] = np.cos(ang[:, : dim // 2])
    return te


def expected_shapes(spec: dict) -> dict[str, tuple[int, ...]]:
    """Parameter name -> shape that the encoder needs, from a resolved spec dict."""
    D, d, H, da, Fh, K = (spec["d_model"], spec["d_koop"], spec["n_heads"], spec["d_att"],
                          spec["d_ffn"], spec["n_scenarios"])
    shp: dict[str, tuple[int, ...]] = {"ese.net.0.weight": (D, 3), "ese.net.0.bias": (D,)}
    for i in range(spec["ese_layers"]):
        shp[f"ese.net.{2 + 3 * i}.weight"] = (D, D)
        shp[f"ese.net.{2 + 3 * i}.bias"] = (D,)
    k = len(state_index(spec))
    g = d - k  # GLU feature width
    shp["fuse.lin.weight"] = (2 * g, 2 * D if spec["adaptive"] else D)
    shp["fuse.lin.bias"] = (2 * g,)
    if k:  # s = [es / es_scale (kinematic: raw [h, v, dv, a]), g]: es = xn[idx] * w + b
        shp["es_in_w"] = (k,)
        shp["es_in_b"] = (k,)
    if spec["adaptive"]:
        shp.update({"ite.lin.weight": (D, 5), "ite.lin.bias": (D,), "dsr.se": (D,),
                    "dsr.head.weight": (K, D), "dsr.head.bias": (K,), "dcse.w_fc": (D, K)})
        for p in ("dti", "dsr.layer"):
            shp.update({f"{p}.qkv.weight": (3 * H * da, D), f"{p}.qkv.bias": (3 * H * da,),
                        f"{p}.out.weight": (D, H * da), f"{p}.out.bias": (D,),
                        f"{p}.ln1.weight": (D,), f"{p}.ln1.bias": (D,),
                        f"{p}.ffn1.weight": (Fh, D), f"{p}.ffn1.bias": (Fh,),
                        f"{p}.ffn2.weight": (D, Fh), f"{p}.ffn2.bias": (D,),
                        f"{p}.ln2.weight": (D,), f"{p}.ln2.bias": (D,)})
    return shp


def _softmax(z: np.ndarray, axis: int) -> np.ndarray:
    z = z - z.max(axis=axis, keepdims=True)
    e = np.exp(z)
    return e / e.sum(axis=axis, keepdims=True)


def _layernorm(x: np.ndarray, w: np.ndarray, b: np.ndarray, eps: float = 1e-5) -> np.ndarray:
    mu = x.mean(axis=-1, keepdims=True)
    var = ((x - mu) ** 2).mean(axis=-1, keepdims=True)
    return (x - mu) / np.sqrt(var + eps) * w + b


class NumpyEncoder:
    """Encoder weights as float32 arrays; ``__call__(xn (n, P, 5)) -> s (n, d)``."""

    def __init__(self, weights: dict[str, np.ndarray], spec: dict) -> None:
        need = expected_shapes(spec)
        w: dict[str, np.ndarray] = {}
        for name, shape in need.items():
            if name not in weights:
                raise DataError(f"model weights: tensor {name!r} missing for spec {spec.get('d_model')}/{spec.get('d_koop')}")
            arr = np.asarray(weights[name], dtype=np.float32)
            if tuple(arr.shape) != shape:
                raise DataError(f"model weights: {name!r} has shape {tuple(arr.shape)}, card dims need {shape}")
            # pre-transpose Linear weights once so that the hot path is x @ W
            w[name] = np.ascontiguousarray(arr.T) if name.endswith("weight") and arr.ndim == 2 else arr
        self.w, self.spec = w, spec
        if spec["adaptive"]:
            D, P = spec["d_model"], spec["P"]
            te = sinusoidal_encoding(P + 1, D)
            self.te = te[:P]
            self.se = (te[P] + w["dsr.se"])[None, None, :]

    def _attn(self, x: np.ndarray, p: str) -> np.ndarray:
        w, H, da = self.w, self.spec["n_heads"], self.spec["d_att"]
        n, L, D = x.shape
        x = x.reshape(n * L, D)  # 2-D matmuls hit BLAS directly (3-D @ 2-D loops per slice)
        qkv = (x @ w[f"{p}.qkv.weight"] + w[f"{p}.qkv.bias"]).reshape(n, L, 3, H, da)
        q = qkv[:, :, 0].transpose(0, 2, 1, 3)
        k = qkv[:, :, 1].transpose(0, 2, 3, 1)
        v = qkv[:, :, 2].transpose(0, 2, 1, 3)
        att = _softmax((q @ k) * np.float32(1.0 / math.sqrt(da)), axis=-1)
        y = (att @ v).transpose(0, 2, 1, 3).reshape(n * L, H * da)
        x = _layernorm(y @ w[f"{p}.out.weight"] + w[f"{p}.out.bias"] + x, w[f"{p}.ln1.weight"], w[f"{p}.ln1.bias"])
        f = np.maximum(x @ w[f"{p}.ffn1.weight"] + w[f"{p}.ffn1.bias"], 0.0)
        x = _layernorm(f @ w[f"{p}.ffn2.weight"] + w[f"{p}.ffn2.bias"] + x, w[f"{p}.ln2.weight"], w[f"{p}.ln2.bias"])
        return x.reshape(n, L, D)

    def __call__(self, xn: np.ndarray, scenario_probs: np.ndarray | None = None
                 ) -> tuple[np.ndarray, np.ndarray | None]:
        """s (n, d) float32 and scenario probabilities (n, K) (None for Koopnet)."""
        w, spec = self.w, self.spec
        xn = np.asarray(xn, np.float32)
        z = np.maximum(xn[:, -1, ES_INDEX] @ w["ese.net.0.weight"] + w["ese.net.0.bias"], 0.0)
        for i in range(spec["ese_layers"]):
            z = np.tanh(z @ w[f"ese.net.{2 + 3 * i}.weight"] + w[f"ese.net.{2 + 3 * i}.bias"])
        probs = None
        if spec["adaptive"]:
            n, L, _ = xn.shape
            h = np.maximum(xn.reshape(n * L, 5) @ w["ite.lin.weight"] + w["ite.lin.bias"], 0.0)
            h = h.reshape(n, L, -1) + self.te[:L]
            h = self._attn(h, "dti")
            tok = np.broadcast_to(self.se, (h.shape[0], 1, h.shape[2]))
            zz = self._attn(np.concatenate([tok, h], axis=1), "dsr.layer")
            probs = _softmax(zz[:, 0] @ w["dsr.head.weight"] + w["dsr.head.bias"], axis=-1)
            if scenario_probs is not None:
                probs = np.broadcast_to(np.asarray(scenario_probs, np.float32), probs.shape)
            h_tc = zz[:, 1:]
            score = ((h_tc.reshape(n * L, -1) @ w["dcse.w_fc"]).reshape(n, L, -1) @ probs[:, :, None])[..., 0]
            a = _softmax(score, axis=-1)
            dc = (a[:, None, :] @ h_tc)[:, 0]
            z = np.concatenate([dc, z], axis=-1)
        g = z @ w["fuse.lin.weight"] + w["fuse.lin.bias"]
        a_, b_ = np.split(g, 2, axis=-1)
        s = a_ / (1.0 + np.exp(-b_))
        idx = state_index(spec)
        if idx:  # state-inclusive: s = [es / es_scale, g]; kinematic: s = [h, v, dv, a (raw), g]
            s = np.concatenate([xn[:, -1, idx] * w["es_in_w"] + w["es_in_b"], s], axis=-1)
        return s, probs
