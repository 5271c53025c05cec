"""Load an exported model for the controller: numpy and safetensors only, no torch.

Layout of ``trained_models/<name>/`` (written by :func:`koopsumo.models.export.save_model`):

- ``model.safetensors``: every torch parameter (float32, names of the torch module,
  declared in :mod:`koopsumo.models.layout`), plus for linear-decoder Koopman models
  ``A`` (d, d), ``B`` (d, 1), ``C`` (3, d) in float64 and PHYSICAL units:
  ``s(t+1) = A s(t) + B v_leader(t)`` with v_leader in m/s, ``C s = [h m, v m/s, dv m/s]``.
- ``card.json``: name, variant, resolved spec, dims, dt, P, F, normalisation, training
  data (paths relative to the project), test metrics, the command that made it.

Encoder backends (same outputs to float tolerance, checked by tests):

- ``"numpy"`` (``"auto"``, the default): :mod:`koopsumo.models.numpy_encoder`, no torch.
- ``"torch"``: the torch module, eager, under ``inference_mode``.
- ``"jit"``: the torch module traced and frozen at load time.
- ``"fast"``: :class:`koopsumo.models.fast_encoder.FastEncoder` (fused torch kernels).

The torch backends are imported only when asked for (:mod:`koopsumo.models.torch_backends`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
from safetensors import SafetensorError
from safetensors.numpy import load_file

from koopsumo.errors import DataError
from koopsumo.models.layout import encoder_layout
from koopsumo.models.numpy_encoder import NumpyEncoder

WEIGHTS_FILE = "model.safetensors"
CARD_FILE = "card.json"
FORMAT_VERSION = 1
BACKENDS = ("auto", "numpy", "torch", "jit", "fast")


def read_card(path: str | Path) -> dict[str, Any]:
    """The card.json of a model directory; DataError when missing or malformed."""
    p = Path(path) / CARD_FILE
    if not p.is_file():
        raise DataError(f"model {Path(path)}: {CARD_FILE} not found (is this a trained_models/<name> folder?)")
    try:
        card: dict[str, Any] = json.loads(p.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(f"model {Path(path)}: {CARD_FILE} is not valid JSON ({exc})") from exc
    for key in ("spec", "normalization", "d", "P", "F", "dt"):
        if key not in card:
            raise DataError(f"model {Path(path)}: {CARD_FILE} lacks {key!r}")
    for key, val in (card["normalization"] or {}).items():  # a NaN here makes every prediction NaN
        try:
            arr = np.asarray(val, dtype=float)
        except (TypeError, ValueError):
            arr = np.array([np.nan])
        if not np.all(np.isfinite(arr)) or (key.endswith(("std", "scale")) and np.any(arr <= 0)):
            raise DataError(
                f"model {Path(path)}: {CARD_FILE} normalization.{key} = {val} is not allowed; "
                "allowed: finite numbers (std and scale > 0)"
            )
    return card


def read_weights(path: str | Path) -> dict[str, np.ndarray]:
    """All tensors of model.safetensors; DataError when missing, truncated or corrupt."""
    p = Path(path) / WEIGHTS_FILE
    if not p.is_file():
        raise DataError(f"model {Path(path)}: {WEIGHTS_FILE} not found")
    try:
        w = load_file(str(p))
    except (SafetensorError, OSError, ValueError) as exc:
        raise DataError(f"model {Path(path)}: {WEIGHTS_FILE} is corrupt or truncated ({exc})") from exc
    for key, arr in w.items():  # a NaN weight makes every prediction, and so every QP, fail
        if np.issubdtype(arr.dtype, np.floating) and not np.all(np.isfinite(arr)):
            n = int(np.sum(~np.isfinite(arr)))
            raise DataError(
                f"model {Path(path)}: tensor {key!r} has {n} non-finite value(s) of {arr.size} in {WEIGHTS_FILE}; "
                "allowed: finite weights (retrain or re-export the model)"
            )
    return w


class ExportedModel:
    """A loaded linear-decoder Koopman model for the controller.

    Attributes:
        A: (d, d) float64. B: (d, 1) float64, input v_leader [m/s].
        C: (3, d) float64, rows h [m], v [m/s], dv [m/s].
        d, P, F: Koopman dimension, history and horizon [steps]. dt: step [s].
        card: the card dict. name: model name. backend: numpy, torch, jit or fast.
    """

    def __init__(self, path: str | Path, backend: str = "auto") -> None:
        path = Path(path)
        card = read_card(path)
        if not card.get("linear_koopman", False):
            raise DataError(
                f"model {path}: {card.get('variant', '?')} has no linear decoder; only the "
                "linear-decoder Koopman variants (e.g. AdapKoopnet, AdapKoopnet-K) export A, B, C"
            )
        if backend not in BACKENDS:
            raise DataError(f"load_model: backend {backend!r}; allowed: {', '.join(BACKENDS)}")
        backend = "numpy" if backend == "auto" else backend
        w = read_weights(path)
        self.card, self.name, self.backend = card, str(card.get("name", path.name)), backend
        self.d, self.P, self.F, self.dt = int(card["d"]), int(card["P"]), int(card["F"]), float(card["dt"])
        for key, shape in (("A", (self.d, self.d)), ("B", (self.d, 1)), ("C", (3, self.d))):
            if key not in w:
                raise DataError(f"model {path}: matrix {key} missing from {WEIGHTS_FILE}")
            if tuple(w[key].shape) != shape:
                raise DataError(f"model {path}: {key} has shape {tuple(w[key].shape)}, card d={self.d} needs {shape}")
        self.A, self.B, self.C = (np.asarray(w[k], np.float64) for k in ("A", "B", "C"))
        norm = card["normalization"]
        self.x_mean = np.asarray(norm["x_mean"], np.float32)
        self.x_std = np.asarray(norm["x_std"], np.float32)
        if self.x_mean.shape != (5,) or self.x_std.shape != (5,):
            raise DataError(f"model {path}: normalisation x_mean/x_std must have 5 entries")
        try:
            lay = encoder_layout(card["spec"])
        except (KeyError, TypeError, ValueError) as exc:
            raise DataError(f"model {path}: card spec is malformed ({exc})") from exc
        if lay.d_koop != self.d:
            raise DataError(f"model {path}: encoder output width {lay.d_koop} does not match d={self.d}")
        self._np_enc = NumpyEncoder(w, card["spec"])
        self._torch_enc = None
        if backend != "numpy":
            from koopsumo.models.torch_backends import make_encoder

            self._torch_enc = make_encoder(backend, card, w)

    def _check(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x)
        if x.ndim != 3 or x.shape[1] != self.P or x.shape[2] != 5:
            raise DataError(f"encode: x has shape {x.shape}; expected (n, {self.P}, 5) = [v, h, dv, a, l]")
        return ((x - self.x_mean) / self.x_std).astype(np.float32)

    def encode(self, x: np.ndarray, scenario_probs: np.ndarray | None = None) -> np.ndarray:
        """Koopman states s (n, d) float64 for raw histories x (n, P, 5)
        [v m/s, h m, dv m/s, a m/s^2, l m], oldest first; ``scenario_probs`` (K,) or
        (n, K) forces the scenario mix (Fig. 8)."""
        return self.encode_with_probs(x, scenario_probs)[0]

    def encode_with_probs(
        self, x: np.ndarray, scenario_probs: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """As :meth:`encode`, also returning scenario probabilities (n, K) (None without DSR)."""
        if self._torch_enc is not None and (scenario_probs is None or self.backend == "torch"):
            return self._torch_enc(x, self._check(x), scenario_probs)
        s, p = self._np_enc(self._check(x), scenario_probs)  # forced mix with jit/fast: the numpy path
        return s.astype(np.float64), p

    def predict(self, x: np.ndarray, v_leader: np.ndarray) -> np.ndarray:
        """es = [h, v, dv] at T+1..T+F' from histories (n, P, 5) and leader speeds (n, F') [m/s].

        Returns (n, F', 3) float64 (the linear rollout with the physical A, B, C).
        """
        s = self.encode(x)
        vl = np.asarray(v_leader, np.float64)
        out = np.empty((s.shape[0], vl.shape[1], 3))
        for f in range(vl.shape[1]):
            s = s @ self.A.T + vl[:, f : f + 1] @ self.B.T
            out[:, f] = s @ self.C.T
        return out


def load_model(path: str | Path, backend: str = "auto") -> ExportedModel:
    """Load ``trained_models/<name>`` for the controller; see :class:`ExportedModel`."""
    return ExportedModel(path, backend)
