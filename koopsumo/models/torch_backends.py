"""Torch encoder backends of a loaded model (``torch``, ``jit``, ``fast``) and the torch
module rebuilt from card + weights. Imported only when one of them is asked for."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import torch

from koopsumo.errors import DataError
from koopsumo.models.fast_encoder import FastEncoder
from koopsumo.models.koopnet import build_model
from koopsumo.models.spec import ModelSpec

#: (raw x, normalised xn, forced scenario probs or None) -> (s float64, probs or None)
EncodeFn = Callable[[np.ndarray, np.ndarray, Any], tuple[np.ndarray, Any]]


def torch_module(card: dict, w: dict[str, np.ndarray]) -> Any:
    """Rebuild the torch module from card + weights (eval mode)."""
    try:
        spec = ModelSpec.from_card(card["spec"])
    except (TypeError, ValueError) as exc:
        raise DataError(f"model card spec is malformed ({exc})") from exc
    m = build_model(spec)
    try:
        state = {k: torch.from_numpy(np.asarray(w[k], np.float32)) for k in m.state_dict()}
        m.load_state_dict(state)
    except (RuntimeError, KeyError) as exc:
        raise DataError(f"model weights do not fit the card's dims ({str(exc).splitlines()[0]})") from exc
    return m.eval()


def jit_encoder(module: Any, P: int) -> Any:
    """A frozen TorchScript trace of ``module.encode`` (no override), returning (s, probs)."""

    class _Enc(torch.nn.Module):
        def __init__(self, m: Any) -> None:
            super().__init__()
            self.m = m

        def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
            s, p = self.m.encode(x)
            return s, (p if p is not None else s[:, :0])

    with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # torch marks jit deprecated; it still runs
        traced = torch.jit.trace(_Enc(module).eval(), torch.zeros(3, P, 5), check_trace=False)
        frozen = torch.jit.optimize_for_inference(torch.jit.freeze(traced))
        for n in (1, 8):  # let the profiling executor specialise before the first real call
            frozen(torch.zeros(n, P, 5))
    adaptive = bool(module.spec.adaptive) and module.spec.encoder == "attention"

    def run(x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        s, p = frozen(x)
        return s, (p if adaptive else None)

    return run


def make_encoder(backend: str, card: dict, w: dict[str, np.ndarray]) -> EncodeFn:
    """The encode function of backend ``torch``, ``jit`` or ``fast``."""
    if backend == "fast":
        norm = card["normalization"]
        fast = FastEncoder(w, card["spec"], np.asarray(norm["x_mean"]), np.asarray(norm["x_std"]))
        return lambda x, xn, sp: fast.encode_with_probs(x)
    module = torch_module(card, w)
    jit = jit_encoder(module, int(card["P"])) if backend == "jit" else None

    def run(x: np.ndarray, xn: np.ndarray, sp: Any) -> tuple[np.ndarray, Any]:
        with torch.inference_mode():
            if jit is not None:
                s, p = jit(torch.from_numpy(xn))
            else:
                forced = None if sp is None else torch.as_tensor(sp, dtype=torch.float32)
                s, p = module.encode(torch.from_numpy(xn), forced)
        return s.numpy().astype(np.float64), None if p is None else p.numpy()

    return run
