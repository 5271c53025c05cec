"""Export and load trained models: safetensors weights + JSON card, no pickle.

Layout of ``trained_models/<name>/``:

- ``model.safetensors``: every torch parameter (float32, names of the torch module),
  plus for linear-decoder Koopman models ``A`` (d, d), ``B`` (d, 1), ``C`` (3, d) in
  float64 and PHYSICAL units: ``s(t+1) = A s(t) + B v_leader(t)`` with v_leader in
  m/s, and ``C s = [h m, v m/s, dv m/s]``. The network works on scaled quantities
  (v_leader / vl_scale, es / es_scale, no offsets), so ``B = B_n / vl_scale`` and
  ``C = diag(es_scale) C_n`` exactly; ``A`` is unchanged. For the state-inclusive
  variant (``spec.state_in_koopman``, ``AdapKoopnet-S``) ``C_n = [I_3, 0]`` is fixed,
  so ``C = [diag(es_scale), 0]``: s[:3] holds [h, v, dv] / es_scale. For the
  physics-structured variant (``spec.kinematic_rows``, ``AdapKoopnet-K``) s[:4] holds the
  physical [h, v, dv, a]; A and B are stored as fixed rows (``A.fixed``, ``B.fixed``)
  plus learned rows (``A.free``, ``B.free``), and the export writes the fixed h, v, dv
  rows of A, B and C = [I_3, 0] EXACTLY (float64 kinematics with the card's dt).
- ``card.json``: name, variant, resolved spec, dims, dt, P, F, normalisation,
  training data, test metrics, the command that made it.

Loading (:func:`load_model`) needs no training code and no autograd. Encoder
backends (same outputs to float tolerance, checked by tests):

- ``"numpy"``: pure numpy (:mod:`koopsumo.models.numpy_encoder`), no torch at all.
- ``"torch"``: the torch module, eager, under ``inference_mode``.
- ``"jit"``: the torch module traced and frozen at load time (``torch.jit.freeze`` +
  ``optimize_for_inference``); fastest measured on this machine (see
  ``experiments/bench_models.py``). Nothing is unpickled: the trace is built here
  from the package's own module code and the safetensors weights.
- ``"fast"``: :class:`koopsumo.models.fast_encoder.FastEncoder` (torch kernels, no
  TorchScript, normalisation folded into the first layers; no per-batch-size warm-up).
- ``"auto"`` (default): ``"jit"`` when torch imports, else ``"numpy"``.
"""
from __future__ import annotations

import json
import os
import shutil
import warnings
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from safetensors import SafetensorError
from safetensors.numpy import load_file, save_file

from koopsumo.errors import DataError

WEIGHTS_FILE = "model.safetensors"
CARD_FILE = "card.json"
FORMAT_VERSION = 1


def kinematic_rows(d: int, dt: float = 0.12) -> tuple[np.ndarray, np.ndarray]:
    """The fixed h, v, dv rows of the kinematic variant in PHYSICAL units: A (3, d),
    B (3, 1) float64 (state [h, v, dv, a, g...], input v_leader m/s, leader speed held)."""
    A = np.zeros((3, d))
    A[0, 0], A[0, 1] = 1.0, -dt          # h'  = h - dt v + dt v_l
    A[1, 1], A[1, 3] = 1.0, dt           # v'  = v + dt a
    A[2, 1], A[2, 3] = -1.0, -dt         # dv' = -v - dt a + v_l
    B = np.array([[dt], [0.0], [1.0]])
    return A, B


def _weight(state: dict[str, np.ndarray], name: str) -> np.ndarray:
    if f"{name}.weight" in state:
        return np.asarray(state[f"{name}.weight"], np.float64)
    return np.concatenate([np.asarray(state[f"{name}.fixed"], np.float64),
                           np.asarray(state[f"{name}.free"], np.float64)], axis=0)


def physical_abc(state: dict[str, np.ndarray], norm: dict, spec: dict | None = None,
                 dt: float = 0.12) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fold the scales into B and C: returns A (d,d), B (d,1), C (3,d) float64, physical units.

    With ``spec["kinematic_rows"]`` the fixed h, v, dv rows of A, B and C = [I_3, 0] are
    written exactly (float64, step ``dt``) instead of folding their float32 copies."""
    A = _weight(state, "A")
    B = _weight(state, "B") / float(norm["vl_scale"])
    C = np.asarray(norm["es_scale"], np.float64)[:, None] * np.asarray(state["C.weight"], np.float64)
    if spec is not None and spec.get("kinematic_rows", False):
        A[:3], B[:3] = kinematic_rows(A.shape[0], dt)
        C = np.eye(3, A.shape[0])
    return A, B, C


def save_model(model: Any, out_dir: str | Path, card: dict[str, Any]) -> Path:
    """Write ``out_dir`` (e.g. ``trained_models/AdapKoopnet``) atomically.

    Args:
        model: a torch module from :func:`koopsumo.models.koopnet.build_model` with a
            ``spec`` attribute.
        out_dir: the model's own directory; its name is the model name unless
            ``card["name"]`` says otherwise.
        card: must hold ``normalization`` (``Normalizer.to_dict()``); anything else
            (variant, training_data, test_metrics, command, ...) is copied into card.json.
    Returns:
        the directory written.
    """
    out = Path(out_dir)
    if "normalization" not in card:
        raise DataError("save_model: card needs a 'normalization' entry (Normalizer.to_dict())")
    spec = asdict(model.spec)
    state = {k: v.detach().cpu().float().contiguous().numpy() for k, v in model.state_dict().items()}
    linear = spec["kind"] == "koopman" and spec["linear_decoder"]
    tensors = dict(state)
    if linear:
        A, B, C = physical_abc(state, card["normalization"], spec, float(card.get("dt", 0.12)))
        tensors.update({"A": A, "B": B, "C": C})
    full = dict(card)
    full.update({
        "format_version": FORMAT_VERSION, "name": card.get("name", out.name), "spec": spec,
        "linear_koopman": linear, "d": spec["d_koop"], "P": spec["P"], "F": spec["F"],
        "dt": float(card.get("dt", 0.12)), "features": ["v", "h", "dv", "a", "l"],
        "es_rows": ["h", "v", "dv"],
    })
    tmp = out.with_name(out.name + ".tmp")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    save_file(tensors, str(tmp / WEIGHTS_FILE))
    (tmp / CARD_FILE).write_text(json.dumps(full, indent=2, default=float))
    for f in (tmp / WEIGHTS_FILE, tmp / CARD_FILE):
        os.chmod(f, 0o644)  # safetensors writes 0600; other tools/users read these
    # swap in so that a reader never sees a half-written folder: on Linux one atomic
    # renameat2(RENAME_EXCHANGE) of tmp and out (no moment without a model at all);
    # elsewhere the old folder is renamed aside, the new one renamed in (a window of two
    # rename syscalls without ``out``), then the old one deleted. A reader that already
    # opened files of the old folder keeps reading them until it closes them.
    if out.exists() and _exchange(tmp, out):
        shutil.rmtree(tmp)  # now holds the previous model
        return out
    old = out.with_name(out.name + ".old")
    if old.exists():
        shutil.rmtree(old)
    if out.exists():
        out.replace(old)
    try:
        tmp.replace(out)
    except OSError:
        if old.exists() and not out.exists():
            old.replace(out)  # put the previous model back
        raise
    if old.exists():
        shutil.rmtree(old)
    return out


def _exchange(a: Path, b: Path) -> bool:
    """Atomically swap two paths (Linux renameat2 RENAME_EXCHANGE); False if unsupported."""
    import ctypes
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    AT_FDCWD, RENAME_EXCHANGE = -100, 2
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    return fn(AT_FDCWD, os.fsencode(a), AT_FDCWD, os.fsencode(b), RENAME_EXCHANGE) == 0


def read_card(path: str | Path) -> dict[str, Any]:
    """The card.json of a model directory; DataError when missing or malformed."""
    p = Path(path) / CARD_FILE
    if not p.is_file():
        raise DataError(f"model {Path(path)}: {CARD_FILE} not found (is this a trained_models/<name> folder?)")
    try:
        card = json.loads(p.read_text())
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
            raise DataError(f"model {Path(path)}: {CARD_FILE} normalization.{key} = {val} is not allowed; "
                            "allowed: finite numbers (std and scale > 0)")
    return card


def read_weights(path: str | Path) -> dict[str, np.ndarray]:
    """All tensors of model.safetensors; DataError when missing, truncated or corrupt."""
    p = Path(path) / WEIGHTS_FILE
    if not p.is_file():
        raise DataError(f"model {Path(path)}: {WEIGHTS_FILE} not found")
    try:
        return load_file(str(p))
    except (SafetensorError, OSError, ValueError) as exc:
        raise DataError(f"model {Path(path)}: {WEIGHTS_FILE} is corrupt or truncated ({exc})") from exc


class ExportedModel:
    """A loaded linear-decoder Koopman model for the controller (numpy only).

    Attributes:
        A: (d, d) float64. B: (d, 1) float64, input v_leader [m/s].
        C: (3, d) float64, rows h [m], v [m/s], dv [m/s].
        d, P, F: Koopman dimension, history and horizon [steps]. dt: step [s].
        card: the card dict. name: model name. backend: "numpy", "torch" or "jit".
    """

    def __init__(self, path: str | Path, backend: str = "auto") -> None:
        path = Path(path)
        card = read_card(path)
        if not card.get("linear_koopman", False):
            raise DataError(f"model {path}: {card.get('variant', '?')} has no linear decoder; "
                            "only AdapKoopnet, S-AdapKoopnet, Koopnet, AdapKoopnet-S and AdapKoopnet-K export A, B, C")
        if backend == "auto":
            backend = "jit" if _torch_available() else "numpy"
        if backend not in ("numpy", "torch", "jit", "fast"):
            raise DataError(f"load_model: backend {backend!r}; allowed: auto, numpy, torch, jit, fast")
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
        from koopsumo.models.numpy_encoder import NumpyEncoder

        self._np_enc = NumpyEncoder(w, card["spec"])
        from koopsumo.models.numpy_encoder import state_index

        n_g = self.d - len(state_index(card["spec"]))
        if tuple(w["fuse.lin.weight"].shape)[0] != 2 * n_g:
            raise DataError(f"model {path}: encoder output width does not match d={self.d}")
        self._torch = None
        self._jit = None
        if backend in ("torch", "jit"):
            self._torch = _torch_module(card, w)
        if backend == "jit":
            self._jit = _jit_encoder(self._torch, self.P)
        self._fast = None
        if backend == "fast":
            from koopsumo.models.fast_encoder import FastEncoder

            self._fast = FastEncoder(w, card["spec"], self.x_mean, self.x_std)

    def _check(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x)
        if x.ndim != 3 or x.shape[1] != self.P or x.shape[2] != 5:
            raise DataError(f"encode: x has shape {x.shape}; expected (n, {self.P}, 5) = [v, h, dv, a, l]")
        return ((x - self.x_mean) / self.x_std).astype(np.float32)

    def encode(self, x: np.ndarray, scenario_probs: np.ndarray | None = None) -> np.ndarray:
        """Koopman states for a batch of histories.

        Args:
            x: (n, P, 5) raw physical [v m/s, h m, dv m/s, a m/s^2, l m], oldest first.
            scenario_probs: optional (K,) or (n, K) forced scenario mix (Fig. 8).
        Returns:
            s: (n, d) float64.
        """
        return self.encode_with_probs(x, scenario_probs)[0]

    def encode_with_probs(self, x: np.ndarray, scenario_probs: np.ndarray | None = None
                          ) -> tuple[np.ndarray, np.ndarray | None]:
        """As :meth:`encode`, also returning scenario probabilities (n, K) (None for Koopnet)."""
        if self._fast is not None and scenario_probs is None:
            return self._fast.encode_with_probs(x)
        xn = self._check(x)
        if self._fast is not None:  # forced scenario mix (diagnostics): the numpy path
            s, p = self._np_enc(xn, scenario_probs)
            return s.astype(np.float64), p
        if self._torch is not None:
            import torch

            with torch.inference_mode():
                if self._jit is not None and scenario_probs is None:
                    s, p = self._jit(torch.from_numpy(xn))
                else:
                    sp = None if scenario_probs is None else torch.as_tensor(scenario_probs, dtype=torch.float32)
                    s, p = self._torch.encode(torch.from_numpy(xn), sp)
            return s.numpy().astype(np.float64), None if p is None else p.numpy()
        s, p = self._np_enc(xn, scenario_probs)
        return s.astype(np.float64), p

    def predict(self, x: np.ndarray, v_leader: np.ndarray) -> np.ndarray:
        """es = [h, v, dv] at T+1..T+F' from histories (n, P, 5) and leader speeds (n, F') [m/s].

        Returns (n, F', 3) float64 (the linear rollout with the physical A, B, C).
        """
        s = self.encode(x)
        vl = np.asarray(v_leader, np.float64)
        out = np.empty((s.shape[0], vl.shape[1], 3))
        for f in range(vl.shape[1]):
            s = s @ self.A.T + vl[:, f:f + 1] @ self.B.T
            out[:, f] = s @ self.C.T
        return out


def _torch_module(card: dict, w: dict[str, np.ndarray]) -> Any:
    """Rebuild the torch module from card + weights (eval mode)."""
    import torch

    from koopsumo.models.koopnet import ModelSpec, build_model

    try:
        spec = ModelSpec(**card["spec"])
    except TypeError as exc:
        raise DataError(f"model card spec is malformed ({exc})") from exc
    m = build_model(spec)
    try:
        state = {k: torch.from_numpy(np.asarray(w[k], np.float32)) for k in m.state_dict()}
        m.load_state_dict(state)
    except (RuntimeError, KeyError) as exc:
        raise DataError(f"model weights do not fit the card's dims ({str(exc).splitlines()[0]})") from exc
    return m.eval()


def _torch_available() -> bool:
    try:
        import torch  # noqa: F401
    except ImportError:
        return False
    return True


def _jit_encoder(module: Any, P: int) -> Any:
    """A frozen TorchScript trace of ``module.encode`` (no override), returning (s, probs)."""
    import torch

    class _Enc(torch.nn.Module):
        def __init__(self, m: Any) -> None:
            super().__init__()
            self.m = m

        def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
            s, p = self.m.encode(x)
            return s, (p if p is not None else s[:, :0])

    with torch.inference_mode(False), torch.no_grad(), warnings.catch_warnings():
        # torch 2.13 marks jit as deprecated; it still traces and runs, and measured fastest
        warnings.simplefilter("ignore", DeprecationWarning)
        ex = torch.zeros(3, P, 5)
        traced = torch.jit.trace(_Enc(module).eval(), ex, check_trace=False)
        frozen = torch.jit.optimize_for_inference(torch.jit.freeze(traced))
        for n in (1, 8):  # let the profiling executor specialise before the first real call
            frozen(torch.zeros(n, P, 5))
    adaptive = bool(module.spec.adaptive)

    def run(x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor | None]:
        s, p = frozen(x)
        return s, (p if adaptive else None)

    return run


def load_model(path: str | Path, backend: str = "auto") -> ExportedModel:
    """Load ``trained_models/<name>`` for the controller; see :class:`ExportedModel`."""
    return ExportedModel(path, backend)


def load_torch_model(path: str | Path) -> tuple[Any, dict[str, Any]]:
    """Any exported model (baselines and N- variants too) as (torch module in eval mode, card)."""
    card = read_card(path)
    w = read_weights(path)
    missing = [k for k in w if k in ("A", "B", "C")]
    return _torch_module(card, {k: v for k, v in w.items() if k not in missing}), card
