"""Naturalistic-like car-following data from SUMO (training data for AdapKoopnet).

``python -m koopsumo.sim.generator generator.yaml [--set key=value]`` builds
``n_scenarios`` single-lane scenarios programmatically and runs each with libsumo
(:class:`koopsumo.sim.session.SumoSession`, controller ``none``):

- an explicit vehicle list of ``vehicles_per_scenario`` HDVs behind the head,
  trucks with probability ``truck_share``;
- heterogeneous drivers (:mod:`koopsumo.data.drivers`): every vehicle its own
  parameters, either docs/DESIGN.md value x exp(N(0, idm_spread)) or (``wide_drivers``)
  log-uniform over wide ranges, v0 kept >= initial speed + 3 m/s; and its own SUMO
  car-following model drawn by ``cf_mix`` (IDM, EIDM, Krauss, W99, ACC) with its
  model-specific attributes, so that the data are not IDM only;
- varied head profiles, drawn by ``head_mix``: sinusoids of several periods (12-125 s)
  and amplitudes, brake-and-recover (a full stop with probability ``full_stop_share``),
  random piecewise-constant accelerations (down to ``speed_range[0]``), ``excite``: the
  same with short holds (0.4-2 s) and up to 2.5 m/s^2, a leader whose future the
  follower's history does not foretell (persistent excitation, so that a model's response
  to its leader is identifiable; docs/RESULTS.md, issue 14), and ``stopgo``:
  repeated full stops, standing and restarts (a speed trace);
- base speeds from ``speed_range`` (0-35 m/s covers urban stop-and-go to highway).

Every follower of every scenario is one event (same leader, one lane, whole run).
IDM in SUMO is deterministic (``sigma`` has no effect); Krauss, EIDM add their own
seeded noise. Output: an events parquet
(:mod:`koopsumo.data.events`) plus ``<out>.json`` with the config and a summary.
Seeded: the same YAML gives the same file.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict, Field, ValidationError
from tqdm import tqdm

from koopsumo.config import read_yaml
from koopsumo.config.dotted import apply_all, parse_assignment
from koopsumo.config.messages import validation_message
from koopsumo.errors import ConfigError, exit_on_bad_input
from koopsumo.writes import check_file, check_folder, record, record_tree


class GeneratorConfig(BaseModel):
    """Generator settings (YAML, unknown keys are errors). Units: s, m/s, m/s^2."""

    model_config = ConfigDict(extra="forbid")
    seed: int = 0
    n_scenarios: int = Field(80, ge=1)
    duration: float = Field(90.0, gt=10, description="simulated time per scenario [s]")
    vehicles_per_scenario: int = Field(12, ge=1, le=200)
    truck_share: float = Field(0.2, ge=0, le=1)
    idm_spread: float = Field(0.15, ge=0, le=1, description="log-normal std of per-driver IDM factors")
    wide_drivers: bool = False
    """draw each driver's parameters log-uniformly over koopsumo.data.drivers.WIDE_RANGES."""
    cf_mix: dict[str, float] = Field(default_factory=lambda: {"IDM": 1.0})
    """share of each SUMO car-following model (IDM, EIDM, Krauss, W99, ACC)."""
    head_mix: dict[str, float] = Field(default_factory=lambda: {"sinusoid": 0.4, "brake": 0.3, "random": 0.3})
    full_stop_share: float = Field(0.0, ge=0, le=1, description="brake heads that brake to a standstill")
    speed_range: tuple[float, float] = (10.0, 30.0)
    """range of the head's base speed [m/s]."""
    dt: float = 0.12
    name: str = Field("gen", pattern=r"^[a-z]+$")
    """scenario-name prefix: events are ``sumo:<name><k>:<f>-<l>``, so that two generated
    data sets can be mixed (each is its own source when training, see koopsumo.models.training)."""
    out: str = "cache/sumo_events.parquet"
    work_dir: str | None = None
    """where the SUMO network files go (default: a temporary folder)."""


def _head(rng: np.random.Generator, kind: str, cfg: GeneratorConfig, seed: int) -> dict[str, Any]:
    lo, hi = cfg.speed_range
    v0 = float(rng.uniform(lo, hi))
    if kind == "sinusoid":
        v0 = max(v0, 4.0)
        period = float(np.exp(rng.uniform(np.log(12.0), np.log(125.0))))
        return {
            "type": "sinusoid",
            "v0": v0,
            "amplitude": float(rng.uniform(0.5, max(0.6, min(6.0, v0 - 0.5)))),
            "omega": 2 * math.pi / period,
            "t_start": float(rng.uniform(2.0, 10.0)),
        }
    if kind == "brake":
        v0 = max(v0, 4.0)
        # no draw when no full stops are asked for: older configs keep their random stream
        full = cfg.full_stop_share > 0 and rng.random() < cfg.full_stop_share
        return {
            "type": "brake",
            "v0": v0,
            "depth": v0 if full else float(rng.uniform(3.0, v0 - 1.0)),
            "t_start": float(rng.uniform(5.0, 25.0)),
            "decel": float(rng.uniform(1.0, 4.0)),
            "duration": float(rng.uniform(0.0, 10.0)),
            "accel": float(rng.uniform(0.5, 2.0)),
        }
    if kind in ("random", "excite"):
        # excite: persistent excitation, short, strong, unpredictable acceleration changes
        amax, hold = ((0.3, 1.5), (1.0, 6.0)) if kind == "random" else ((0.5, 2.5), (0.4, 2.0))
        return {
            "type": "random",
            "v0": v0,
            "amax": float(rng.uniform(*amax)),
            "hold": float(rng.uniform(*hold)),
            "vmin": min(3.0, lo),
            "vmax": max(33.0, hi),
            "seed": seed,
        }
    if kind == "stopgo":
        return {"type": "trace", "file": "stopgo_head.csv", "seed": seed}
    raise ConfigError(f"head_mix: unknown head type {kind!r}; allowed: sinusoid, brake, random, excite, stopgo")


def scenario_parts(cfg: GeneratorConfig, k: int) -> tuple[dict[str, Any], dict[str, Any]]:
    """The k-th scenario (seeded by cfg.seed and k) as a koopsumo scenario mapping, and
    what SUMO needs beyond it: the stop-and-go trace and each vehicle's car-following model."""
    from koopsumo.config import CAR, TRUCK
    from koopsumo.data.drivers import CF_MODELS, model_attributes, sample_idm, stopgo_trace

    rng = np.random.default_rng([cfg.seed, k])
    kinds = sorted(cfg.head_mix)
    p = np.array([cfg.head_mix[x] for x in kinds], float)
    if np.any(p < 0) or p.sum() <= 0:
        raise ConfigError(f"head_mix: weights {cfg.head_mix} must be >= 0 with a positive sum")
    models = sorted(cfg.cf_mix)
    q = np.array([cfg.cf_mix[m] for m in models], float)
    if any(m not in CF_MODELS for m in models) or np.any(q < 0) or q.sum() <= 0:
        raise ConfigError(f"cf_mix: {cfg.cf_mix}; allowed: models {', '.join(CF_MODELS)} with weights >= 0")
    head = _head(rng, kinds[int(rng.choice(len(kinds), p=p / p.sum()))], cfg, seed=int(rng.integers(1 << 30)))
    extras: dict[str, Any] = {"trace": None, "cf": {}}
    if head["type"] == "trace":
        t, v = stopgo_trace(np.random.default_rng(head.pop("seed")), cfg.duration, cfg.speed_range[1])
        extras["trace"] = (t, v)
        head["v0"] = float(v[0])
    v_init = head.pop("v0") if head["type"] == "trace" else head["v0"]
    order = []
    for i in range(cfg.vehicles_per_scenario):
        typ = "truck" if rng.random() < cfg.truck_share else "car"
        base = (TRUCK if typ == "truck" else CAR).model_dump()
        idm = sample_idm(rng, base, typ, cfg.idm_spread, cfg.wide_drivers, v_init)
        # one model: no draw, so an IDM-only config gives the data it gave before cf_mix existed
        model = models[0] if len(models) == 1 else models[int(rng.choice(len(models), p=q / q.sum()))]
        extras["cf"][f"{typ}_{i + 1}"] = (model, model_attributes(rng, model, idm))
        order.append({"type": typ, "role": "hdv", "idm": idm})
    data = {
        "name": f"{cfg.name}{k:04d}",
        "seed": int(cfg.seed * 100003 + k),
        "dt": cfg.dt,
        "duration": cfg.duration,
        "initial_speed": v_init,
        "vehicles": {"order": order},
        "head": head,
        "controller": {"type": "none"},
        "outputs": {"fcd": False, "parquet": False, "plots": False},
    }
    return data, extras


def scenario_dict(cfg: GeneratorConfig, k: int) -> dict[str, Any]:
    """The k-th scenario as a koopsumo scenario mapping (seeded by cfg.seed and k)."""
    return scenario_parts(cfg, k)[0]


def _session(sc: Any, folder: Path, cf: dict[str, tuple[str, dict]]) -> Any:
    """A SumoSession whose vehicles drive the car-following models in ``cf``."""
    from koopsumo.data.drivers import vtype_line
    from koopsumo.sim.session import SumoSession

    class _Session(SumoSession):
        def build_files(self) -> Any:
            files = super().build_files()
            lines = files.routes.read_text().splitlines(keepends=True)
            for j, line in enumerate(lines):
                for vid, (model, attrs) in cf.items():
                    if f'<vType id="vt_{vid}"' in line and model != "IDM":
                        lines[j] = vtype_line(line, model, attrs)
            files.routes.write_text("".join(lines))
            return files

    return _Session(sc, folder)


def run_scenario(data: dict[str, Any], folder: Path, extras: dict[str, Any] | None = None) -> pd.DataFrame:
    """Simulate one scenario; one event per follower (rows of the events format).

    Runs on the one step loop: SUMO's own drivers (no control) and the events recorder
    (:mod:`koopsumo.runtime.collect`)."""
    from koopsumo.config import scenario_from_dict
    from koopsumo.runtime.collect import EventRecorder, NoControl, SessionSource, run_pair

    extras = extras or {"trace": None, "cf": {}}
    if extras["trace"] is not None:
        t, v = extras["trace"]
        pd.DataFrame({"t": t, "speed": v}).to_csv(folder / data["head"]["file"], index=False)
    sc = scenario_from_dict(data, base_dir=folder)
    sim = _session(sc, folder, extras["cf"])
    rec = EventRecorder(sim)
    run_pair(SessionSource(sim), NoControl(), rec)
    return rec.events(sc.name)


def out_paths(cfg: GeneratorConfig, base: Path = Path(".")) -> tuple[Path, Path]:
    """The events file and its ``.json`` card."""
    out = Path(cfg.out).expanduser()
    out = out if out.is_absolute() else base / out
    return out, out.with_suffix(".json")


def check_outputs(cfg: GeneratorConfig, base: Path = Path("."), overwrite: bool = False) -> None:
    """The write rule (:mod:`koopsumo.writes`): the events file and its card new, or
    koopsumo's with ``overwrite``; ``work_dir`` new, empty or koopsumo's."""
    for p in out_paths(cfg, base):
        check_file(p, overwrite, "generator out")
    if cfg.work_dir:
        check_folder(Path(cfg.work_dir), True, "generator work_dir", resume=True)


def generate(cfg: GeneratorConfig, base: Path = Path("."), overwrite: bool = False) -> Path:
    """Run all scenarios and write the events parquet; returns its path."""
    from koopsumo.data.events import summarize_events, write_events

    check_outputs(cfg, base, overwrite)
    out, card = out_paths(cfg, base)
    frames = []
    with tempfile.TemporaryDirectory(prefix="koopsumo_gen_") as tmp:
        work = Path(cfg.work_dir) if cfg.work_dir else Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        for k in tqdm(range(cfg.n_scenarios), desc="SUMO scenarios", unit="scenario"):
            folder = work / f"{cfg.name}{k:04d}"
            folder.mkdir(parents=True, exist_ok=True)
            data, extras = scenario_parts(cfg, k)
            frames.append(run_scenario(data, folder, extras))
        if cfg.work_dir:
            record_tree(work)
    ev = pd.concat(frames, ignore_index=True)
    write_events(ev, out)
    meta = {
        "config": cfg.model_dump(),
        "summary": summarize_events(ev, cfg.dt),
        "command": "python -m koopsumo.sim.generator " + " ".join(sys.argv[1:]),
    }
    tmp_card = card.with_name(f".{card.name}.tmp")
    tmp_card.write_text(json.dumps(meta, indent=2))
    os.replace(tmp_card, card)
    record(out.parent, [out, card])
    return out


@exit_on_bad_input
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.sim.generator")
    ap.add_argument("config", help="generator YAML")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--overwrite", action="store_true", help="replace koopsumo's earlier events file (never others)")
    args = ap.parse_args(argv)
    path = Path(args.config)
    raw = read_yaml(path, "generator config") or {}
    if not isinstance(raw, dict):
        raise ConfigError(f"generator config {str(path)!r}: top level must be a mapping of keys")
    apply_all(raw, [parse_assignment(item, "--set") for item in args.set], "--set")
    try:
        cfg = GeneratorConfig(**raw)
    except ValidationError as exc:
        raise ConfigError(f"generator config {str(path)!r}: {validation_message(exc, GeneratorConfig)}") from None
    out = generate(cfg, base=path.resolve().parent, overwrite=args.overwrite)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
