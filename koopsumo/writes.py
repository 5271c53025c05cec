"""The one write rule of every command that writes (run, sweep, evaluate, report, train,
generate): nothing that koopsumo did not write is ever deleted or overwritten.

- Every folder koopsumo writes into holds a manifest, :data:`MANIFEST`
  (``.koopsumo-manifest.json``): the files koopsumo wrote there (relative paths) with
  their size and modification time when written. A file is *koopsumo's* only while it
  is listed there and still has that size and time: a file the user edited or added
  is the user's.
- An output folder may be a new folder (its parents are created), an existing empty
  folder, or a folder with a manifest. Replacing what koopsumo wrote there needs
  ``overwrite`` (every command's ``--overwrite``); it replaces only koopsumo's files,
  so a user's added files survive. Anything else is refused with a one-line
  :class:`~koopsumo.errors.ConfigError`, untouched: a non-empty folder without a
  manifest, a file, a path under a file, the current folder or one above it, a
  symbolic link.
- A single output file (a report's HTML, generated events) may be new, or koopsumo's
  (listed in its folder's manifest) with ``overwrite``; an existing file that is not
  koopsumo's, or a folder in its place, is refused.
- A ``name`` (scenario, sweep, training run, generator) names a folder or file inside
  the results folder: :func:`check_name` refuses an empty name, ``.``/``..``, path
  separators and absolute paths.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

from koopsumo.errors import ConfigError

MANIFEST = ".koopsumo-manifest.json"
_NAME_BAD = ("/", "\\", "\0")


def check_name(name: object, key: str = "name") -> str:
    """``name`` as a plain file name, or ConfigError (one line)."""
    text = name if isinstance(name, str) else None
    if text is None or not text.strip() or text in (".", "..") or any(c in text for c in _NAME_BAD):
        raise ConfigError(
            f"{key}: {name!r} is not allowed; allowed: a plain name, not empty, without '/' or '\\', not '.' or '..'"
        )
    if text.startswith(".") or text != text.strip():
        raise ConfigError(f"{key}: {name!r} is not allowed; allowed: a name that starts with a letter, digit or '_'")
    return text


def _stamp(p: Path) -> list[int]:
    st = p.stat()
    return [st.st_size, st.st_mtime_ns]


def read_manifest(folder: Path) -> dict[str, list[int]] | None:
    """The manifest of ``folder`` ({relative path: [size, mtime_ns]}), or None when absent
    or unreadable."""
    try:
        doc = json.loads((Path(folder) / MANIFEST).read_text())
    except (OSError, ValueError):
        return None
    files = doc.get("files") if isinstance(doc, dict) else None
    if not isinstance(files, dict):
        return None
    return {str(k): v for k, v in files.items() if isinstance(v, list) and len(v) == 2}


def owned(folder: Path, rel: str, manifest: dict[str, list[int]] | None = None) -> bool:
    """Is ``folder/rel`` a regular file that koopsumo wrote and nobody changed since?"""
    files = read_manifest(folder) if manifest is None else manifest
    p = Path(folder) / rel
    if not files or rel not in files or p.is_symlink() or not p.is_file():
        return False
    return _stamp(p) == list(files[rel])


def record(folder: Path, paths: Iterable[str | Path], replace: bool = False) -> None:
    """Add ``paths`` (relative to ``folder``, or absolute under it) to its manifest (with
    ``replace``: the manifest lists only them)."""
    folder = Path(folder)
    files = {} if replace else dict(read_manifest(folder) or {})
    for p in paths:
        rel = Path(p).relative_to(folder).as_posix() if Path(p).is_absolute() else Path(p).as_posix()
        if (folder / rel).is_file():
            files[rel] = _stamp(folder / rel)
    write_manifest(folder, files)


def write_manifest(folder: Path, files: dict[str, list[int]]) -> None:
    """Replace ``folder``'s manifest atomically; on a full disk no temporary file is left
    and the old manifest stays."""
    tmp = Path(folder) / f".{MANIFEST}.tmp"
    try:
        tmp.write_text(json.dumps({"written_by": "koopsumo", "files": files}, indent=1, sort_keys=True))
        os.replace(tmp, Path(folder) / MANIFEST)
    except OSError:
        tmp.unlink(missing_ok=True)
        raise


def record_tree(folder: Path) -> None:
    """Manifest of every file under ``folder`` (a staging folder that koopsumo filled)."""
    folder = Path(folder)
    record(folder, [p for p in folder.rglob("*") if p.is_file() and p.name != MANIFEST], replace=True)


def _where(path: Path) -> tuple[Path, str]:
    out = Path(os.path.abspath(Path(path).expanduser()))
    return out, str(path)


def check_folder(path: Path, overwrite: bool, what: str = "output folder", resume: bool = False) -> None:
    """Refuse an output folder the command may not use (see the module doc). With
    ``resume`` a folder with a manifest is used without ``overwrite`` (a sweep going on)."""
    out, shown = _where(path)
    cwd = Path(os.getcwd())
    if out == out.parent or out == cwd or out in cwd.parents:
        raise ConfigError(f"{what} {shown!r} is the current folder or contains it; allowed: a new folder")
    if out.is_symlink():
        raise ConfigError(f"{what} {shown!r} is a symbolic link; allowed: a real folder")
    if out.exists():
        if not out.is_dir():
            raise ConfigError(
                f"{what} {shown!r} is an existing file, not koopsumo's to replace; nothing was changed; "
                "allowed: a new folder"
            )
        if read_manifest(out) is not None:
            if not overwrite and not resume:
                raise ConfigError(
                    f"{what} {shown!r} holds earlier koopsumo output; allowed: --overwrite to replace "
                    "koopsumo's files there (your own files are kept), or another folder"
                )
        elif any(out.iterdir()):
            raise ConfigError(
                f"{what} {shown!r} is not empty and holds no koopsumo output ({MANIFEST}); "
                "nothing was changed; allowed: a new or empty folder"
            )
        return
    _check_parents(out, shown, what)


def _check_parents(out: Path, shown: str, what: str) -> None:
    for up in out.parents:
        if up.exists():
            if not up.is_dir():
                raise ConfigError(f"{what} {shown!r} is under {str(up)!r}, which is a file; allowed: a folder")
            return


def check_file(path: Path, overwrite: bool, what: str = "output file") -> None:
    """Refuse an output file the command may not write (see the module doc)."""
    out, shown = _where(path)
    if out.is_symlink():
        raise ConfigError(f"{what} {shown!r} is a symbolic link; allowed: a new file")
    if out.is_dir():
        raise ConfigError(f"{what} {shown!r} is a folder; allowed: a file path, e.g. report.html")
    if out.exists():
        if not owned(out.parent, out.name):
            raise ConfigError(
                f"{what} {shown!r} exists and was not written by koopsumo (or was changed since); "
                "nothing was changed; allowed: a new file name"
            )
        if not overwrite:
            raise ConfigError(f"{what} {shown!r} was written earlier by koopsumo; allowed: --overwrite, or a new name")
        return
    _check_parents(out, shown, what)


def clashes(folder: Path, names: Iterable[str]) -> list[str]:
    """Those of ``names`` (relative paths) that exist in ``folder`` and are not koopsumo's."""
    files = read_manifest(folder) or {}
    return [n for n in names if (Path(folder) / n).exists() and not owned(folder, n, files)]


def remove_owned(folder: Path, keep: Iterable[str] = ()) -> None:
    """Delete koopsumo's files in ``folder`` (unchanged ones only) except ``keep``, then
    folders they leave empty; a user's files are never touched."""
    folder = Path(folder)
    files = read_manifest(folder) or {}
    keep = set(keep)
    for rel in sorted(files):
        if rel not in keep and owned(folder, rel, files):
            (folder / rel).unlink()
            for up in (folder / rel).parents:
                if up == folder or not up.is_relative_to(folder):
                    break
                try:
                    up.rmdir()
                except OSError:
                    break


def adopt_legacy(folder: Path, names: Iterable[str], json_file: str | None = None) -> None:
    """Write the manifest of a folder that koopsumo wrote before manifests existed: one
    that holds only files among ``names`` (and, with ``json_file``, that one is a JSON
    object with koopsumo's ``format_version``). Any other folder is left as it is."""
    folder = Path(folder)
    if not folder.is_dir() or folder.is_symlink() or read_manifest(folder) is not None:
        return
    entries = list(folder.iterdir())
    if not entries or any(e.name not in set(names) or not e.is_file() or e.is_symlink() for e in entries):
        return
    if json_file is not None:
        try:
            doc = json.loads((folder / json_file).read_text())
        except (OSError, ValueError):
            return
        if not isinstance(doc, dict) or "format_version" not in doc:
            return
    record(folder, [e.name for e in entries], replace=True)
