"""Fast inference path of the Koopman encoder for the online controller.

Same function as :meth:`koopsumo.models.koopnet.KoopmanNet.encode` in eval mode and as
:class:`koopsumo.models.numpy_encoder.NumpyEncoder`, rewritten for per-step latency at
platoon batch sizes (1-200 HDV histories of P = 31 steps):

- torch eager kernels under ``inference_mode`` (no autograd, no graph, no TorchScript):
  a new batch size costs nothing, whereas the frozen TorchScript trace of backend
  ``"jit"`` re-profiles and re-optimises for every new batch size (0.4-0.6 s each
  measured), which hits every step where the platoon's HDV count changes;
- every Linear is one ``addmm`` on a 2-D view (n L rows), weights pre-transposed and
  contiguous once at load; Q, K, V come from one fused GEMM; attention is torch's
  fused ``scaled_dot_product_attention`` kernel; LayerNorm is the fused kernel;
- the input normalisation ``(x - mean) / std`` is folded into the first layers' weights
  (ITE and the explicit-state encoder), so raw physical histories go in directly;
- the special token of the scenario-recognition layer is a constant: its Q, K, V
  rows are computed once at load, and the fused QKV GEMM runs on the L history tokens.

Float32 throughout, like the trained model. Results equal the other backends to float
tolerance (``tests/test_performance_equivalence.py``: max |delta s| <= 1e-4 relative to
max |s|). Thread count: this module never changes it; on a shared machine pin one
thread (``torch.set_num_threads(1)``; ``koopsumo.run`` sets ``OMP_NUM_THREADS=1``) -
two threads on this 2-core box under load were 10-100x slower (spin-waiting OpenMP).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from koopsumo.errors import DataError
from koopsumo.models.numpy_encoder import ES_INDEX, expected_shapes, sinusoidal_encoding, state_index


class FastEncoder:
    """``FastEncoder(weights, spec, x_mean, x_std)``; ``encode(x raw (n, P, 5)) -> s (n, d)``.

    Args:
        weights: safetensors tensors of the model (numpy, torch names).
        spec: the resolved model spec (card ``spec``).
        x_mean, x_std: (5,) input normalisation [v, h, dv, a, l].
    """

    def __init__(self, weights: dict[str, np.ndarray], spec: dict, x_mean: np.ndarray, x_std: np.ndarray) -> None:
        import torch

        self._torch = torch
        need = expected_shapes(spec)
        for name, shape in need.items():
            if name not in weights or tuple(np.shape(weights[name])) != shape:
                raise DataError(f"fast encoder: tensor {name!r} missing or not {shape}")
        self.spec = spec
        self.adaptive = bool(spec["adaptive"])
        self.H, self.da, self.D, self.P = spec["n_heads"], spec["d_att"], spec["d_model"], spec["P"]
        mean = np.asarray(x_mean, np.float64)
        std = np.asarray(x_std, np.float64)

        def t(a: np.ndarray) -> Any:
            return torch.from_numpy(np.ascontiguousarray(np.asarray(a, np.float32)))

        def fold(W: np.ndarray, b: np.ndarray, idx: list[int]) -> tuple[Any, Any]:
            # W (out, in) acts on (x[idx] - mean[idx]) / std[idx]: fold the affine map in
            W = np.asarray(W, np.float64)
            Wf = W / std[idx][None, :]
            bf = np.asarray(b, np.float64) - Wf @ mean[idx]
            return t(Wf.T), t(bf)

        w: dict[str, Any] = {}
        w["ese0.w"], w["ese0.b"] = fold(weights["ese.net.0.weight"], weights["ese.net.0.bias"], list(ES_INDEX))
        self.n_ese = int(spec["ese_layers"])
        for i in range(self.n_ese):
            w[f"ese{i + 1}.w"] = t(np.asarray(weights[f"ese.net.{2 + 3 * i}.weight"]).T)
            w[f"ese{i + 1}.b"] = t(weights[f"ese.net.{2 + 3 * i}.bias"])
        w["fuse.w"] = t(np.asarray(weights["fuse.lin.weight"]).T)
        w["fuse.b"] = t(weights["fuse.lin.bias"])
        if self.adaptive:
            w["ite.w"], w["ite.b"] = fold(weights["ite.lin.weight"], weights["ite.lin.bias"], [0, 1, 2, 3, 4])
            for p, q in (("dti", "dti"), ("dsr", "dsr.layer")):
                for part in ("qkv", "out", "ffn1", "ffn2"):
                    w[f"{p}.{part}.w"] = t(np.asarray(weights[f"{q}.{part}.weight"]).T)
                    w[f"{p}.{part}.b"] = t(weights[f"{q}.{part}.bias"])
                for part in ("ln1", "ln2"):
                    w[f"{p}.{part}.w"] = t(weights[f"{q}.{part}.weight"])
                    w[f"{p}.{part}.b"] = t(weights[f"{q}.{part}.bias"])
            te = sinusoidal_encoding(self.P + 1, self.D)
            w["te"] = t(te[: self.P])
            se = te[self.P] + np.asarray(weights["dsr.se"], np.float32)  # special token (D,)
            w["se"] = t(se)
            w["se.qkv"] = t(se @ np.asarray(weights["dsr.layer.qkv.weight"], np.float32).T
                            + np.asarray(weights["dsr.layer.qkv.bias"], np.float32))
            w["head.w"] = t(np.asarray(weights["dsr.head.weight"]).T)
            w["head.b"] = t(weights["dsr.head.bias"])
            w["wfc"] = t(weights["dcse.w_fc"])
        self.state_idx = state_index(spec)  # [] / [h, v, dv] / kinematic [h, v, dv, a]
        self.state_in = bool(self.state_idx)
        if self.state_in:
            # s[:k] = ((x - mean) / std)[idx] * es_in_w + es_in_b = x[idx] * ws + bs (raw input)
            ew = np.asarray(weights["es_in_w"], np.float64)
            eb = np.asarray(weights["es_in_b"], np.float64)
            idx = self.state_idx
            w["es.w"] = t(ew / std[idx])
            w["es.b"] = t(eb - ew * mean[idx] / std[idx])
        self.w = w
        self.d = int(np.shape(weights["fuse.lin.weight"])[0]) // 2 + len(self.state_idx)

    # ---- blocks -------------------------------------------------------------------
    def _attention(self, x: Any, qkv: Any, p: str) -> Any:
        """One attention layer (Eq. 10-11) from its input x (n, L, D) and the fused
        projections qkv (n, L, 3 H da). Returns (n, L, D)."""
        torch, w = self._torch, self.w
        F = torch.nn.functional
        n, L, D = x.shape
        H, da = self.H, self.da
        q, k, v = qkv.view(n, L, 3, H, da).permute(2, 0, 3, 1, 4).unbind(0)
        y = F.scaled_dot_product_attention(q, k, v)  # (n, H, L, da), scale 1/sqrt(da)
        y = y.transpose(1, 2).reshape(n * L, H * da)
        x2 = x.reshape(n * L, D)
        h = F.layer_norm(torch.addmm(w[f"{p}.out.b"], y, w[f"{p}.out.w"]).add_(x2), (D,),
                         w[f"{p}.ln1.w"], w[f"{p}.ln1.b"])
        f = torch.addmm(w[f"{p}.ffn1.b"], h, w[f"{p}.ffn1.w"]).relu_()
        out = F.layer_norm(torch.addmm(w[f"{p}.ffn2.b"], f, w[f"{p}.ffn2.w"]).add_(h), (D,),
                           w[f"{p}.ln2.w"], w[f"{p}.ln2.b"])
        return out.view(n, L, D)

    def _forward(self, x: Any) -> tuple[Any, Any]:
        torch, w = self._torch, self.w
        n, L, _ = x.shape
        D = self.D
        z = torch.addmm(w["ese0.b"], x[:, -1, list(ES_INDEX)], w["ese0.w"]).relu_()
        for i in range(1, self.n_ese + 1):
            z = torch.addmm(w[f"ese{i}.b"], z, w[f"ese{i}.w"]).tanh_()
        if not self.adaptive:
            g = torch.addmm(w["fuse.b"], z, w["fuse.w"])
            a, b = g.chunk(2, dim=-1)
            return self._with_state(x, a * torch.sigmoid(b)), None
        h = torch.addmm(w["ite.b"], x.reshape(n * L, 5), w["ite.w"]).relu_().view(n, L, D).add_(w["te"][:L])
        qkv = torch.addmm(w["dti.qkv.b"], h.view(n * L, D), w["dti.qkv.w"]).view(n, L, -1)
        h = self._attention(h, qkv, "dti")
        # DSR: the constant special token first; its Q, K, V rows were computed at load
        tok = w["se"].expand(n, 1, D)
        qkv_h = torch.addmm(w["dsr.qkv.b"], h.reshape(n * L, D), w["dsr.qkv.w"]).view(n, L, -1)
        qkv = torch.cat([w["se.qkv"].expand(n, 1, -1), qkv_h], dim=1)
        zz = self._attention(torch.cat([tok, h], dim=1), qkv, "dsr")
        probs = torch.softmax(torch.addmm(w["head.b"], zz[:, 0], w["head.w"]), dim=-1)
        h_tc = zz[:, 1:]
        score = torch.bmm(h_tc, (w["wfc"] @ probs.T).T.unsqueeze(-1)).squeeze(-1)  # (n, L)
        att = torch.softmax(score, dim=-1)
        dc = torch.bmm(att.unsqueeze(1), h_tc).squeeze(1)
        g = torch.addmm(w["fuse.b"], torch.cat([dc, z], dim=-1), w["fuse.w"])
        a, b = g.chunk(2, dim=-1)
        return self._with_state(x, a * torch.sigmoid(b)), probs

    def _with_state(self, x: Any, g: Any) -> Any:
        """State-inclusive variant: s = [es / es_scale (from the raw last step), g]."""
        if not self.state_in:
            return g
        es = x[:, -1, self.state_idx] * self.w["es.w"] + self.w["es.b"]
        return self._torch.cat([es, g], dim=-1)

    def encode_with_probs(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Koopman states (n, d) float64 and scenario probabilities (n, K) (None: Koopnet)
        from RAW histories x (n, P, 5) [v m/s, h m, dv m/s, a m/s^2, l m], oldest first."""
        torch = self._torch
        x = np.asarray(x)
        if x.ndim != 3 or x.shape[1] != self.P or x.shape[2] != 5:
            raise DataError(f"encode: x has shape {x.shape}; expected (n, {self.P}, 5) = [v, h, dv, a, l]")
        if x.shape[0] == 0:
            return np.zeros((0, self.d)), None
        with torch.inference_mode():
            s, p = self._forward(torch.from_numpy(np.ascontiguousarray(x, np.float32)))
            return s.numpy().astype(np.float64), None if p is None else p.numpy()

    def encode(self, x: np.ndarray) -> np.ndarray:
        """Koopman states (n, d) float64 from raw histories (n, P, 5)."""
        return self.encode_with_probs(x)[0]


def flops_per_history(spec: dict) -> float:
    """Multiply-adds x 2 of one encoder call per history (for GFLOP/s in the benchmark)."""
    D, H, da, Fh, P = spec["d_model"], spec["n_heads"], spec["d_att"], spec["d_ffn"], spec["P"]
    dense = 3 * D + spec["ese_layers"] * D * D + (2 * D if spec["adaptive"] else D) * 2 * spec["d_koop"]
    if not spec["adaptive"]:
        return 2.0 * dense
    per_layer = lambda L: L * (D * 3 * H * da + H * da * D + 2 * D * Fh) + 2 * H * L * L * da  # noqa: E731
    return 2.0 * (dense + P * 5 * D + per_layer(P) + per_layer(P + 1) + math.prod((P, D)))
