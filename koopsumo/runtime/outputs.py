"""The run folder: checked before the run, staged during it, swapped in at its end.

Rules for the output folder (``--out`` / ``outputs.dir``), checked by
:func:`check_out_dir` before anything is written:

- a new folder (its parents are created), or an existing empty one: used;
- an earlier koopsumo run folder (its ``metrics.json``, which every run writes, a
  partial one too, is a JSON object with koopsumo's ``partial`` key): replaced as a
  whole only with ``overwrite`` (CLI ``--overwrite``), else refused;
- anything else is refused with a one-line :class:`~koopsumo.errors.ConfigError` and
  left untouched: a non-empty folder that is not a run folder (e.g. a home folder), a
  file, a path under a file, the current folder or one that contains it, a symbolic
  link, a place where the folder cannot be created.

The run writes into a staging folder ``.<name>.partial`` beside the output folder;
each file in it is written under a temporary name and renamed (:func:`atomic_write_text`,
:func:`write_table`). At the end :func:`move_into_place` puts the staging folder in
place with one rename; an earlier run folder is exchanged with it atomically
(``renameat2(RENAME_EXCHANGE)`` on Linux; elsewhere two renames) and then deleted.
A killed run therefore never leaves a folder that looks complete.
"""

from __future__ import annotations

import ctypes
import json
import os
import shutil
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.errors import ConfigError

#: gasoline density used to turn SUMO's fuel mass [mg] into litres [g/l]
FUEL_DENSITY_G_PER_L = 745.0

#: further per-run summaries: ``writer(stage, sc, sim) -> dict | None`` is called once
#: after SUMO has closed (its output files are complete), before metrics.json is
#: written; it may write files into ``stage`` and returns keys added to metrics.json
EXTRA_WRITERS: list[Callable[[Path, Any, Any], dict[str, Any] | None]] = []


def default_out_dir(sc: Any) -> Path:
    return Path(sc.outputs.dir) if sc.outputs.dir else Path("results") / sc.name


def json_default(o: Any) -> Any:
    """JSON encoder for numpy scalars and arrays (anything else: its str)."""
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


def atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def write_json(path: Path, doc: Any) -> None:
    atomic_write_text(path, json.dumps(doc, indent=2, default=json_default))


def write_table(df: pd.DataFrame, path: Path) -> None:
    """CSV (``%.6g``) or Parquet by suffix, under a temporary name, then renamed."""
    tmp = path.with_name(f".{path.name}.tmp")
    if path.suffix == ".parquet":
        df.to_parquet(tmp, index=False)
    else:
        df.to_csv(tmp, index=False, float_format="%.6g")
    os.replace(tmp, path)


def write_extras(stage: Path, sc: Any, sim: Any) -> dict[str, Any]:
    """Run every :data:`EXTRA_WRITERS` entry; their keys for metrics.json."""
    out: dict[str, Any] = {}
    for writer in EXTRA_WRITERS:
        out.update(writer(stage, sc, sim) or {})
    return out


# ---- the output folder ----------------------------------------------------------------
def is_run_folder(folder: Path) -> bool:
    """Does ``folder`` hold an earlier koopsumo run (see the module doc)?"""
    try:
        doc = json.loads((folder / "metrics.json").read_text())
    except (OSError, ValueError):
        return False
    return isinstance(doc, dict) and "partial" in doc


def check_out_dir(out_dir: Path, overwrite: bool) -> None:
    """Refuse an output folder that the run may not use (see the module doc)."""
    out = Path(os.path.abspath(Path(out_dir).expanduser()))
    shown = str(out_dir)
    cwd = Path(os.getcwd())
    if out == out.parent or out == cwd or out in cwd.parents:
        raise ConfigError(
            f"output folder {shown!r} is the current folder or contains it; allowed: a new folder, e.g. results/<name>"
        )
    if out.is_symlink():
        raise ConfigError(f"output folder {shown!r} is a symbolic link; allowed: a real folder")
    if out.exists():
        if not out.is_dir():
            raise ConfigError(
                f"output folder {shown!r} is an existing file; allowed: a new folder, "
                "or an earlier koopsumo run folder with --overwrite"
            )
        if is_run_folder(out):
            if not overwrite:
                raise ConfigError(
                    f"output folder {shown!r} holds an earlier koopsumo run; allowed: "
                    "--overwrite to replace it, or another output folder"
                )
        elif any(out.iterdir()):
            raise ConfigError(
                f"output folder {shown!r} is not empty and is not a koopsumo run folder; "
                "nothing was changed; allowed: a new or empty folder"
            )
        return
    for up in out.parents:
        if up.exists():
            if not up.is_dir():
                raise ConfigError(
                    f"output folder {shown!r} is under {str(up)!r}, which is a file; allowed: a folder in a folder"
                )
            break


def stage_path(out_dir: Path) -> Path:
    out = Path(os.path.abspath(out_dir))
    return out.parent / f".{out.name}.partial"


def create_stage(out_dir: Path) -> Path:
    """Make the staging folder (and the output folder's missing parents).

    Raises ConfigError, with nothing left behind, where that is not possible."""
    stage = stage_path(out_dir)
    made = [p for p in stage.parents if not p.exists()][::-1]
    try:
        for p in made:
            p.mkdir()
        if stage.exists():  # left by a run that was killed
            shutil.rmtree(stage)
        stage.mkdir()
    except OSError as exc:
        for p in reversed(made):
            try:
                p.rmdir()
            except OSError:
                pass
        raise ConfigError(
            f"output folder {str(out_dir)!r} cannot be created: {exc.strerror or exc}; allowed: a writable place"
        ) from None
    return stage


def discard_stage(stage: Path) -> None:
    shutil.rmtree(stage, ignore_errors=True)


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux ``renameat2(RENAME_EXCHANGE)``); False if unsupported."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    at_fdcwd, rename_exchange = -100, 2
    return fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


def move_into_place(stage: Path, out_dir: Path) -> None:
    """Put the finished staging folder at ``out_dir``; an earlier run there is swapped
    out in one step and deleted."""
    out = Path(os.path.abspath(out_dir))
    if out.is_dir() and any(out.iterdir()):
        if _exchange(stage, out):
            shutil.rmtree(stage, ignore_errors=True)  # now the earlier run
            return
        trash = out.parent / f".{out.name}.old-{os.getpid()}"
        os.replace(out, trash)
        os.replace(stage, out)
        shutil.rmtree(trash, ignore_errors=True)
        return
    os.replace(stage, out)  # a new folder, or onto an empty one
