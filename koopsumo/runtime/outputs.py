"""The run folder: checked before the run, staged during it, moved in at its end.

Rules for the output folder (``--out`` / ``outputs.dir``) are koopsumo's one write
rule (:mod:`koopsumo.writes`), checked by :func:`check_out_dir` before anything is
written: a new folder, an empty one, or one with koopsumo's manifest (earlier output;
only with ``overwrite``, CLI ``--overwrite``, and then only koopsumo's own files there
are replaced: a user's added files stay). Anything else is refused with a one-line
:class:`~koopsumo.errors.ConfigError` and left untouched.

The run writes into a staging folder ``.<name>.partial`` beside the output folder
(marked as koopsumo's by :data:`STAGE_MARK`); each file in it is written under a
temporary name and renamed (:func:`atomic_write_text`, :func:`write_table`). At the
end :func:`move_into_place` records the manifest and puts the files in place (one
rename for a new folder; file by file, metrics.json last, over earlier output). A
killed run therefore never leaves a folder that looks complete.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.errors import ConfigError
from koopsumo.writes import MANIFEST, check_folder, clashes, read_manifest, record_tree, remove_owned, write_manifest

#: file in a staging folder that says koopsumo made it (so only koopsumo's is ever reused)
STAGE_MARK = ".koopsumo-stage"
#: staging folder -> the parent folders create_stage made for it (removed again on failure)
_MADE: dict[Path, list[Path]] = {}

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
    """Does ``folder`` hold earlier koopsumo output (its manifest, see :mod:`koopsumo.writes`)?"""
    return read_manifest(folder) is not None


def check_out_dir(out_dir: Path, overwrite: bool) -> None:
    """Refuse an output folder that the run may not use (see :mod:`koopsumo.writes`)."""
    check_folder(out_dir, overwrite, "output folder")


def stage_path(out_dir: Path) -> Path:
    out = Path(os.path.abspath(out_dir))
    return out.parent / f".{out.name}.partial"


def create_stage(out_dir: Path) -> Path:
    """Make the staging folder (and the output folder's missing parents).

    Raises ConfigError, with nothing left behind, where that is not possible, or where
    something that koopsumo did not make has the staging folder's name."""
    stage = stage_path(out_dir)
    if stage.exists() and not (stage.is_dir() and (stage / STAGE_MARK).is_file() and not stage.is_symlink()):
        raise ConfigError(
            f"output folder {str(out_dir)!r}: {str(stage)!r} exists and was not made by koopsumo; "
            "nothing was changed; allowed: remove or rename it, or another output folder"
        )
    made = [p for p in stage.parents if not p.exists()][::-1]
    try:
        for p in made:
            p.mkdir()
        if stage.exists():  # left by a run that was killed
            shutil.rmtree(stage)
        stage.mkdir()
        (stage / STAGE_MARK).write_text("koopsumo staging folder\n")
        _MADE[stage] = made
    except OSError as exc:
        shutil.rmtree(stage, ignore_errors=True)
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
    """Remove the staging folder and the (still empty) parents :func:`create_stage` made."""
    shutil.rmtree(stage, ignore_errors=True)
    for p in reversed(_MADE.pop(stage, [])):
        try:
            p.rmdir()
        except OSError:
            break


def move_into_place(stage: Path, out_dir: Path) -> None:
    """Put the finished staging folder's files at ``out_dir``.

    A new or empty ``out_dir``: one rename. A folder with earlier koopsumo output: its
    manifest first lists the old and the new files, koopsumo's old files are deleted
    (the user's stay), the new ones are renamed in (metrics.json last) and the new
    manifest goes last. A user's file where the run would write one is refused
    (ConfigError) before anything is changed."""
    (stage / STAGE_MARK).unlink(missing_ok=True)
    record_tree(stage)
    out = Path(os.path.abspath(out_dir))
    if not out.is_dir() or not any(out.iterdir()):
        os.replace(stage, out)
        _MADE.pop(stage, None)
        return
    new = read_manifest(stage) or {}
    bad = clashes(out, new)
    if bad:
        raise ConfigError(
            f"output folder {str(out_dir)!r} holds {bad[0]!r}, which koopsumo did not write (or which was "
            "changed since); nothing was replaced; allowed: move that file away, or another output folder"
        )
    # old and new listed first: a kill from here on leaves all of them koopsumo's
    write_manifest(out, {**(read_manifest(out) or {}), **new})
    remove_owned(out, keep=())
    order = sorted(new, key=lambda rel: rel == "metrics.json")
    for rel in order:
        (out / rel).parent.mkdir(parents=True, exist_ok=True)
        os.replace(stage / rel, out / rel)
    os.replace(stage / MANIFEST, out / MANIFEST)
    shutil.rmtree(stage, ignore_errors=True)
    _MADE.pop(stage, None)
