"""Example scenarios shipped with koopsumo, found by name.

``koopsumo run small`` and ``load_scenario("large")`` work from any folder, also after a
wheel install: a scenario argument that is not an existing file and names a shipped
scenario (``small``, ``large``, ``bottleneck``, ``sweeps/penetration``, with or without
``.yaml``) resolves to it. A file of that name in the working directory wins.

The scenarios live in the project's top-level ``sumo_scenarios/`` folder; the wheel holds
them as package data under ``koopsumo/scenarios/`` (setup.py copies them), found through
:mod:`importlib.resources`.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

SCENARIOS_DIR = "sumo_scenarios"
PACKAGE_DIR = "scenarios"


def shipped_roots() -> list[Path]:
    """Folders holding the shipped scenarios: package data first, then a source checkout's."""
    roots = []
    pkg = resources.files("koopsumo")
    data = pkg.joinpath(PACKAGE_DIR)
    if data.is_dir():
        roots.append(Path(str(data)))
    if isinstance(pkg, Path) and (pkg.parent / SCENARIOS_DIR).is_dir():
        roots.append(pkg.parent / SCENARIOS_DIR)
    return roots


def shipped_scenarios() -> dict[str, Path]:
    """Name (path below the scenarios folder, without .yaml) -> file."""
    out: dict[str, Path] = {}
    for root in shipped_roots():
        for p in sorted(root.rglob("*.yaml")):
            out.setdefault(p.relative_to(root).with_suffix("").as_posix(), p)
    return out


def resolve_scenario(path: str | Path) -> Path:
    """``path`` itself when it exists (or is clearly a path), else the shipped scenario it names."""
    p = Path(path)
    if p.exists():
        return p
    key = p.as_posix()
    for prefix in (f"{SCENARIOS_DIR}/", "./"):
        key = key[len(prefix) :] if key.startswith(prefix) else key
    key = key[:-5] if key.endswith(".yaml") else key
    return shipped_scenarios().get(key, p)
