"""Sweep YAML schema (strict) and its expansion into one :class:`RunTask` per run.

A sweep YAML::

    name: penetration               # default: the file's stem
    base: ../large.yaml             # scenario path (relative to this file) or an inline mapping
    set:                            # dotted scenario keys fixed for every run
      duration: 120
      outputs.fcd: false
    grid:                           # cartesian product over dotted scenario keys
      vehicles.penetration: [0.1, 0.2, 0.3]
      seed: [1, 2, 3]
    cases:                          # optional explicit combinations, crossed with the grid
      - {label: uncontrolled, controller.type: none, vehicles.penetration: 0.0}
      - {label: full, controller.type: adapkooppc}
    out: results/sweeps/penetration # default results/sweeps/<name> (relative to the cwd)
    runs_dir: ...                   # default <out>/runs; sweeps may share one run cache
    workers: 2                      # default: the number of CPU cores
    engine: local                   # local | dask
    scheduler: null                 # dask scheduler address (default: a LocalCluster)

Runs are ``cases x grid`` (a missing part counts as one empty point), each point laid
over ``set`` laid over the base scenario. A value may be a whole mapping (``head:
{type: trace, file: ...}``). ``label`` inside a case is only a readable name. Relative
paths inside the scenario resolve against the base scenario file's folder (inline base:
the sweep file's folder).

Each run's folder is ``<readable parts>-<hash>``: the hash (12 hex digits of SHA-1)
covers the whole validated scenario of that run (defaults filled in) except ``name``
and ``outputs``, and the contents of the files it names (trace, model folder), so the
same scenario always has the same hash, whichever sweep asks for it; a sweep reuses a
finished run of another sweep in the same ``runs_dir``. Not covered: the code. A
change of the schema's defaults changes every hash (runs are redone); a change of a
controller's code does not (use ``--rerun``).
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from koopsumo.config import read_yaml, scenario_from_dict
from koopsumo.config.dotted import apply_mapping, parse_key
from koopsumo.config.loading import scenario_defaults
from koopsumo.config.messages import validation_message
from koopsumo.config.shipped import resolve_scenario
from koopsumo.errors import ConfigError

#: scenario keys that say nothing about the simulated system (left out of the run hash)
_UNHASHED = ("name", "outputs")


class SweepSpec(BaseModel):
    """The sweep YAML, validated (unknown keys are errors)."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True)

    name: str | None = Field(None, description="sweep name (default: the YAML file's stem)")
    base: str | dict[str, Any] = Field(description="base scenario: a YAML path or an inline mapping")
    fixed: dict[str, Any] = Field(
        default_factory=dict, alias="set", description="dotted scenario keys applied to every run"
    )
    grid: dict[str, list[Any]] = Field(default_factory=dict, description="dotted key -> values (cartesian)")
    cases: list[dict[str, Any]] = Field(default_factory=list, description="explicit override mappings")
    out: str | None = Field(None, description="results folder (default results/sweeps/<name>)")
    runs_dir: str | None = Field(None, description="run folders (default <out>/runs)")
    workers: int | None = Field(None, ge=1, le=4096, description="parallel runs (default: CPU cores)")
    engine: Literal["local", "dask"] = "local"
    scheduler: str | None = Field(None, description="dask scheduler address, e.g. tcp://host:8786")


@dataclass
class RunTask:
    """One run of a sweep: everything a worker process needs (plain, picklable data)."""

    index: int
    run_id: str
    run_hash: str
    params: dict[str, Any]
    data: dict[str, Any]
    base_dir: str
    out_dir: str


@dataclass
class Sweep:
    """A validated, expanded sweep."""

    name: str
    out: Path
    runs_dir: Path
    workers: int
    engine: str
    scheduler: str | None
    param_keys: list[str]
    tasks: list[RunTask] = field(default_factory=list)
    spec: dict[str, Any] = field(default_factory=dict)


def _format(exc: ValidationError) -> str:
    return validation_message(exc, SweepSpec, prefix="sweep")


def _check_keys(where: str, mapping: dict[str, Any]) -> None:
    for k in mapping:
        parse_key(k, f"sweep.{where}: key")


def run_hash(data: dict[str, Any], files: dict[str, str] | None = None) -> str:
    """12 hex digits identifying the simulated system of a validated scenario mapping
    (every default filled in, so spelling a default out does not change the hash) and
    the contents of the files it names (``files``: value -> fingerprint)."""
    content: Any = {k: v for k, v in data.items() if k not in _UNHASHED}
    if files:
        content = {"scenario": content, "files": files}
    text = json.dumps(content, sort_keys=True, default=str, separators=(",", ":"))
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def _fingerprint(path: Path) -> str:
    """SHA-1 (16 hex digits) of a file's bytes, or of every file in a folder (names included)."""
    h = hashlib.sha1()
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    for f in files:
        if path.is_dir():
            h.update(f.relative_to(path).as_posix().encode())
        with open(f, "rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 20), b""):
                h.update(chunk)
    return h.hexdigest()[:16]


def referenced_files(data: Any, roots: list[Path]) -> dict[str, str]:
    """Fingerprints of the files and folders a scenario names (a head trace, a
    controller's model folder, ...): every string value with a '/' or '.' that exists
    under one of ``roots``. A retrained model or an edited trace changes the run hash,
    so a finished run made with the old file is not taken for a run with the new one."""
    found: dict[str, str] = {}

    def walk(obj: Any) -> None:
        if isinstance(obj, dict):
            for v in obj.values():
                walk(v)
        elif isinstance(obj, list):
            for v in obj:
                walk(v)
        elif isinstance(obj, str) and ("/" in obj or "." in obj) and len(obj) < 1000 and obj not in found:
            cand = Path(obj).expanduser()
            for root in [Path("/")] if cand.is_absolute() else roots:
                p = cand if cand.is_absolute() else root / cand
                if p.exists():
                    found[obj] = _fingerprint(p)
                    break

    walk(data)
    return found


def _short(value: Any) -> str:
    if isinstance(value, dict):
        tag = value.get("type")
        return (
            str(tag)
            if tag is not None
            else hashlib.sha1(json.dumps(value, sort_keys=True, default=str).encode()).hexdigest()[:6]
        )
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, (list, tuple)):
        return "+".join(_short(v) for v in value)
    return str(value)


def readable_name(params: dict[str, Any]) -> str:
    """``label_key=value_...`` from a run's varied parameters (file-name safe, <= 80 chars);
    a value equal to the label is left out, a path shows only its last part."""
    label = _short(params["label"]) if "label" in params else None
    parts = [label] if label else []
    for key, value in params.items():
        text = _short(value)
        if key == "label" or text == label:
            continue
        if isinstance(value, str) and "/" in value:
            text = Path(value).name
        segs = key.split(".")
        short = segs[-2] if segs[-1] == "type" and len(segs) > 1 else segs[-1]
        parts.append(f"{short}={text[:24]}")
    text = re.sub(r"[^A-Za-z0-9._=+-]+", "-", "_".join(parts)).strip("-_") or "run"
    return text[:80]


def load_sweep_file(path: str | Path) -> tuple[dict[str, Any], Path]:
    """Read a sweep YAML into a mapping; return it with the folder it lives in."""
    p = Path(path)
    data = read_yaml(p, "sweep file")
    if not isinstance(data, dict):
        raise ConfigError(f"sweep file: {str(p)!r}: top level must be a mapping of keys")
    data.setdefault("name", p.stem)
    return data, p.resolve().parent


def _base_mapping(spec: SweepSpec, sweep_dir: Path) -> tuple[dict[str, Any], Path]:
    if isinstance(spec.base, dict):
        return copy.deepcopy(spec.base), sweep_dir
    path = Path(spec.base).expanduser()
    path = path if path.is_absolute() else sweep_dir / path
    if not path.is_file():
        path = resolve_scenario(spec.base)  # a shipped example scenario by name ('small', ...)
    if not path.is_file():
        raise ConfigError(
            f"sweep.base: {spec.base!r} does not exist (looked at {str(sweep_dir / spec.base)!r}); "
            "allowed: a scenario YAML path relative to the sweep file, a shipped scenario name "
            "(small, large, ...), or a mapping"
        )
    data = read_yaml(path, f"sweep.base {spec.base!r}")  # ConfigError: not YAML, a key twice
    if not isinstance(data, dict):
        raise ConfigError(f"sweep.base: {spec.base!r}: top level must be a mapping of keys")
    return data, path.resolve().parent


def _check_spec(spec: SweepSpec, name: str) -> None:
    if not re.fullmatch(r"[A-Za-z0-9._-]+", name):
        raise ConfigError(f"sweep.name: {name!r} is not allowed; allowed: letters, digits, '.', '_', '-'")
    _check_keys("set", spec.fixed)
    _check_keys("grid", spec.grid)
    for key, values in spec.grid.items():
        if not values:
            raise ConfigError(f"sweep.grid.{key}: empty list; allowed: at least one value")
    for i, case in enumerate(spec.cases):
        if not isinstance(case, dict) or not case:
            raise ConfigError(f"sweep.cases.{i}: must be a non-empty mapping of dotted keys")
        _check_keys(f"cases.{i}", {k: v for k, v in case.items() if k != "label"})
        both = sorted(set(case) & set(spec.grid))
        if both:
            raise ConfigError(f"sweep.cases.{i}: key {both[0]!r} is also in grid; allowed: each key in one of them")


def scenario_hash(sc: Any, base_dir: str | Path) -> str:
    """The run hash of a validated scenario (:func:`run_hash` over its dump and the
    files it names, looked up under its base folder, the working folder and the
    repository); a sweep worker recomputes it to notice files changed mid-sweep."""
    dump = sc.model_dump(mode="json")
    roots = list(dict.fromkeys([Path(base_dir), Path.cwd(), Path(__file__).resolve().parents[2]]))
    return run_hash(dump, referenced_files(dump, roots))


def expand_sweep(
    raw: dict[str, Any],
    sweep_dir: str | Path = ".",
    *,
    out: str | None = None,
    runs_dir: str | None = None,
    workers: int | None = None,
    engine: str | None = None,
    scheduler: str | None = None,
    check_controllers: bool = True,
) -> Sweep:
    """Validate a sweep mapping and every run's scenario; return the expanded :class:`Sweep`.

    Raises ConfigError (one line) before anything runs or is written.
    """
    try:
        spec = SweepSpec.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(_format(exc)) from None
    sweep_dir = Path(sweep_dir)
    name = spec.name or "sweep"
    _check_spec(spec, name)
    base, base_dir = _base_mapping(spec, sweep_dir)
    case_keys = list(dict.fromkeys(k for c in spec.cases for k in c))
    param_keys = case_keys + list(spec.grid)
    out_dir = Path(out or spec.out or Path("results") / "sweeps" / name).expanduser().resolve()
    runs_dir_p = Path(runs_dir or spec.runs_dir or out_dir / "runs").expanduser().resolve()
    tasks = _tasks(spec, base, base_dir, runs_dir_p)
    if check_controllers:
        check_controller_specs(tasks)
    return Sweep(
        name=name,
        out=out_dir,
        runs_dir=runs_dir_p,
        workers=int(workers or spec.workers or os.cpu_count() or 1),
        engine=engine or spec.engine,
        scheduler=scheduler if scheduler is not None else spec.scheduler,
        param_keys=param_keys,
        tasks=tasks,
        spec=spec.model_dump(mode="json", by_alias=True),
    )


def _tasks(spec: SweepSpec, base: dict[str, Any], base_dir: Path, runs_dir_p: Path) -> list[RunTask]:
    """One validated task per case x grid point; ConfigError (one line) for a bad run or
    two runs of one scenario."""
    grid_points = [dict(zip(spec.grid, combo, strict=False)) for combo in itertools.product(*spec.grid.values())]
    tasks: list[RunTask] = []
    seen: dict[str, int] = {}
    for case, point in itertools.product(spec.cases or [{}], grid_points):
        params = {**case, **point}
        data = copy.deepcopy(base)  # set, case and grid point: one batch (type keys first)
        apply_mapping(
            data, {**spec.fixed, **{k: v for k, v in params.items() if k != "label"}}, "sweep key", scenario_defaults()
        )
        shown = ", ".join(f"{k}={_short(v)}" for k, v in params.items()) or "base"
        idx = len(tasks)
        try:
            sc = scenario_from_dict(copy.deepcopy(data), base_dir=base_dir)
        except ConfigError as exc:
            raise ConfigError(f"sweep run {idx} ({shown}): {exc}") from None
        h = scenario_hash(sc, base_dir)
        if h in seen:
            raise ConfigError(
                f"sweep run {idx} ({shown}): same scenario as run {seen[h]}; allowed: every run different"
            )
        seen[h] = idx
        run_id = f"{readable_name(params)}-{h}"
        tasks.append(
            RunTask(
                index=idx,
                run_id=run_id,
                run_hash=h,
                params=params,
                data=data,
                base_dir=str(base_dir),
                out_dir=str(runs_dir_p / run_id),
            )
        )
    return tasks


def check_controller_specs(tasks: list[RunTask]) -> None:
    """Build each distinct (controller type, params) once, on its first run's scenario,
    so that a bad controller parameter fails the sweep before any run starts."""
    from koopsumo.control.base import make_controller
    from koopsumo.errors import KoopsumoError

    done: set[str] = set()
    for task in tasks:
        ctrl = task.data.get("controller") or {}
        key = json.dumps(ctrl, sort_keys=True, default=str)
        if key in done:
            continue
        done.add(key)
        sc = scenario_from_dict(copy.deepcopy(task.data), base_dir=task.base_dir)
        try:
            make_controller(sc.controller.type, dict(sc.controller.params), sc)
        except KoopsumoError as exc:
            shown = ", ".join(f"{k}={_short(v)}" for k, v in task.params.items()) or "base"
            raise ConfigError(f"sweep run {task.index} ({shown}): {exc}") from None


def load_sweep(path: str | Path, **kwargs: Any) -> Sweep:
    """Read and expand a sweep YAML (see :func:`expand_sweep` for the keyword arguments)."""
    raw, folder = load_sweep_file(path)
    return expand_sweep(raw, folder, **kwargs)
