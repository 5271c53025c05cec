"""Export trained models: safetensors weights + JSON card, no pickle (training side).

Writes the folder layout that :mod:`koopsumo.models.loader` reads (see there). For
linear-decoder Koopman models the network works on scaled quantities (v_leader /
vl_scale, es / es_scale, no offsets), so the physical ``B = B_n / vl_scale`` and
``C = diag(es_scale) C_n`` exactly; ``A`` is unchanged. For the state-inclusive variant
(``spec.state_in_koopman``, ``AdapKoopnet-SI``) ``C_n = [I_3, 0]`` is fixed, so
``C = [diag(es_scale), 0]``. For the physics-structured variant (``spec.kinematic_rows``,
``AdapKoopnet-K``) s[:4] holds the physical [h, v, dv, a]; A and B are stored as fixed
rows (``A.fixed``, ``B.fixed``) plus learned rows (``A.free``, ``B.free``), and the
export writes the fixed h, v, dv rows of A, B and C = [I_3, 0] EXACTLY (float64
kinematics with the card's dt).

Card paths: absolute paths in the card (training data, ``init_from``) are written
relative to the project folder (the parent of the models folder), or as the bare
file name when outside it, so that no card carries a machine's paths.
"""

from __future__ import annotations

import json
import os
import shutil
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from safetensors.numpy import save_file

from koopsumo.errors import DataError
from koopsumo.models.loader import (  # noqa: F401
    CARD_FILE,
    FORMAT_VERSION,
    WEIGHTS_FILE,
    ExportedModel,
    load_model,
    read_card,
    read_weights,
)
from koopsumo.models.spec import kinematic_rows
from koopsumo.writes import MANIFEST, read_manifest, record


def _weight(state: dict[str, np.ndarray], name: str) -> np.ndarray:
    if f"{name}.weight" in state:
        return np.asarray(state[f"{name}.weight"], np.float64)
    return np.concatenate(
        [np.asarray(state[f"{name}.fixed"], np.float64), np.asarray(state[f"{name}.free"], np.float64)], axis=0
    )


def physical_abc(
    state: dict[str, np.ndarray], norm: dict, spec: dict | None = None, dt: float = 0.12
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
    full = portable_paths(dict(card), out.resolve().parent.parent)
    full.update(
        {
            "format_version": FORMAT_VERSION,
            "name": card.get("name", out.name),
            "spec": spec,
            "linear_koopman": linear,
            "d": spec["d_koop"],
            "P": spec["P"],
            "F": spec["F"],
            "dt": float(card.get("dt", 0.12)),
            "features": ["v", "h", "dv", "a", "l"],
            "es_rows": ["h", "v", "dv"],
        }
    )
    tmp = out.with_name(out.name + ".tmp")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    save_file(tensors, str(tmp / WEIGHTS_FILE))
    (tmp / CARD_FILE).write_text(json.dumps(full, indent=2, default=float))
    _finish_tmp(tmp, out)
    return _swap_in(tmp, out)


def _swap_in(tmp: Path, out: Path) -> Path:
    """Put the finished folder ``tmp`` in the place of ``out``; returns ``out``."""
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


def _finish_tmp(tmp: Path, out: Path) -> None:
    for f in (tmp / WEIGHTS_FILE, tmp / CARD_FILE):
        os.chmod(f, 0o644)  # safetensors writes 0600; other tools/users read these
    record(tmp, [WEIGHTS_FILE, CARD_FILE], replace=True)  # koopsumo's files (koopsumo.writes)
    if out.is_dir():
        _carry_users_files(out, tmp)


def _carry_users_files(old: Path, new: Path) -> None:
    """Move what the user added to an earlier model folder (not in its manifest) into the
    new one, so that replacing the model never deletes the user's files."""
    files = read_manifest(old) or {}
    for entry in old.iterdir():
        if entry.name not in files and entry.name != MANIFEST and not (new / entry.name).exists():
            os.replace(entry, new / entry.name)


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
    return bool(fn(AT_FDCWD, os.fsencode(a), AT_FDCWD, os.fsencode(b), RENAME_EXCHANGE) == 0)


def portable_paths(obj: Any, root: Path) -> Any:
    """``obj`` with every absolute path string made relative to ``root`` (or its name).

    Also data-source items ``TYPE:PATH[,PATH...]`` (a mix) and dict keys. A path beside
    the project (under the parent of ``root``, as ``../shared/realdata``) stays relative."""
    if isinstance(obj, dict):
        return {portable_paths(k, root): portable_paths(v, root) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [portable_paths(v, root) for v in obj]
    if not isinstance(obj, str) or "\n" in obj or " " in obj:
        return obj
    kind, sep, rest = obj.partition(":")
    if sep and kind.isalpha() and len(kind) > 1 and os.path.isabs(rest.split(",")[0]):
        return f"{kind}:" + ",".join(_portable_path(p, root) for p in rest.split(","))
    return _portable_path(obj, root) if os.path.isabs(obj) else obj


def project_root(start: str | Path) -> Path:
    """The project that ``start`` lies in: its nearest folder (itself included) holding a
    pyproject.toml or .git; the working directory when there is none (a scratch folder)."""
    p = Path(start).resolve()
    for d in (p, *p.parents):
        if (d / "pyproject.toml").is_file() or (d / ".git").exists():
            return d
    return Path.cwd().resolve()


def _portable_path(path: str, root: Path) -> str:
    if not os.path.isabs(path):
        return path
    p = Path(path)
    for a, b in ((p.resolve(), root.resolve()), (Path(os.path.normpath(p)), Path(os.path.normpath(root)))):
        try:
            return a.relative_to(b).as_posix()
        except ValueError:
            pass
        try:
            return "../" + a.relative_to(b.parent).as_posix()
        except ValueError:
            pass
    return p.name


def load_torch_model(path: str | Path) -> tuple[Any, dict[str, Any]]:
    """Any exported model (baselines and N- variants too) as (torch module in eval mode, card)."""
    from koopsumo.models.torch_backends import torch_module

    card = read_card(path)
    w = read_weights(path)
    return torch_module(card, {k: v for k, v in w.items() if k not in ("A", "B", "C")}), card
