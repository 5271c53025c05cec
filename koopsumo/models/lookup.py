"""Find a model folder by name or path: the user's folders first, then the shipped models.

``resolve_model("AdapKoopnet-K")``, ``resolve_model("trained_models/AdapKoopnet-K")`` and
``resolve_model("/data/my_model")`` all give a folder holding ``card.json`` and
``model.safetensors``. Order (the first hit wins; names match ignoring case):

1. the path as given: absolute, or relative to each base folder (e.g. the scenario
   YAML's folder), then to the working directory;
2. ``trained_models/<name>`` under each base folder and the working directory (the
   user's own models, also when they shadow a shipped name);
3. the shipped models: package data ``koopsumo/trained_models/<name>`` (a wheel install,
   found through :mod:`importlib.resources`), or the ``trained_models/`` folder beside
   the package in a source checkout. A bare name or ``trained_models/<name>`` matches a
   shipped folder of that name (former names: :data:`koopsumo.models.spec.ALIASES`).

Errors are one-line :class:`~koopsumo.errors.ConfigError` messages listing the shipped names.
"""

from __future__ import annotations

from collections.abc import Iterable
from importlib import resources
from pathlib import Path

from koopsumo.errors import ConfigError
from koopsumo.models.spec import ALIASES

MODELS_DIR = "trained_models"
REQUIRED = ("card.json", "model.safetensors")


def is_model_dir(p: Path) -> bool:
    return p.is_dir() and all((p / f).is_file() for f in REQUIRED)


def shipped_roots() -> list[Path]:
    """Folders that hold the shipped models (package data, or the source checkout's)."""
    roots = []
    pkg = resources.files("koopsumo")
    data = pkg.joinpath(MODELS_DIR)
    if data.is_dir():
        roots.append(Path(str(data)))
    if isinstance(pkg, Path) and (pkg.parent / MODELS_DIR).is_dir():
        roots.append(pkg.parent / MODELS_DIR)  # source checkout: the project's own folder
    return roots


def shipped_models() -> dict[str, Path]:
    """Name -> folder of every shipped model (package data first)."""
    out: dict[str, Path] = {}
    for root in shipped_roots():
        for p in sorted(root.iterdir()):
            if not p.name.startswith(("_", ".")) and is_model_dir(p):
                out.setdefault(p.name, p)
    return out


def _match(folder: Path) -> Path | None:
    """``folder`` itself when it exists (the loader then names what it lacks), or a model
    folder of the same name in another case."""
    if folder.is_dir():
        return folder
    if folder.parent.is_dir():
        for x in folder.parent.iterdir():
            if x.name.lower() == folder.name.lower() and is_model_dir(x):
                return x
    return None


def _shipped(name: str) -> Path | None:
    models = shipped_models()
    lower = {k.lower(): v for k, v in models.items()}
    aliases = {k.lower(): v.lower() for k, v in ALIASES.items()}
    key = name.lower()
    return lower.get(key) or lower.get(aliases.get(key, ""))


def resolve_model(name_or_path: str | Path, bases: Iterable[str | Path] = (), what: str = "model") -> Path:
    """The model folder for a name or path (see the module docstring).

    Args:
        name_or_path: ``AdapKoopnet-K``, ``trained_models/AdapKoopnet-K`` or a folder path.
        bases: folders that relative paths resolve against before the working directory.
        what: how errors name the value (e.g. ``controller.params.model``).
    """
    raw = str(name_or_path)
    if not raw.strip():
        raise ConfigError(f"{what}: empty; allowed: {_allowed()}")
    p = Path(raw).expanduser()
    roots = [Path(b) for b in bases] + [Path.cwd()]
    cands = [p] if p.is_absolute() else [r / p for r in roots]
    if not p.is_absolute() and len(p.parts) == 1:
        cands += [r / MODELS_DIR / p for r in roots]
    for c in cands:
        hit = _match(c)
        if hit is not None:
            return hit
    parts = p.parts
    if len(parts) == 1 or (len(parts) == 2 and parts[0] == MODELS_DIR):
        hit = _shipped(parts[-1])
        if hit is not None:
            return hit
    tried = ", ".join(str(c) for c in dict.fromkeys(cands))
    raise ConfigError(f"{what}: {raw!r} not found (tried {tried} and the shipped models); allowed: {_allowed()}")


def _allowed() -> str:
    names = ", ".join(shipped_models()) or "none installed"
    return f"a shipped model ({names}) or a folder holding {' and '.join(REQUIRED)}"
