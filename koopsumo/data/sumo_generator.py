"""Naturalistic-like car-following data from SUMO (training data for AdapKoopnet).

``python -m koopsumo.data.sumo_generator generator.yaml [--set key=value]`` builds
``n_scenarios`` single-lane scenarios programmatically and runs each with libsumo
(:class:`koopsumo.sim.session.SumoSession`, controller ``none``):

- an explicit vehicle list of ``vehicles_per_scenario`` HDVs behind the head,
  trucks with probability ``truck_share``;
- heterogeneous drivers: every vehicle gets its own IDM (per-vehicle override), each of
  a, b, s0, T, v0 the DESIGN.md car/truck value times exp(N(0, idm_spread)), v0 kept
  >= initial speed + 3 m/s so that the start equilibrium exists;
- varied head profiles, drawn by ``head_mix``: sinusoids of several periods (12-125 s)
  and amplitudes, brake-and-recover, and random piecewise-constant accelerations
  (the ``random`` head type of koopsumo.sim.profiles).

Every follower of every scenario is one event (same leader, one lane, whole run).
IDM in SUMO is deterministic (``sigma`` has no effect), so variety comes from the
drivers and the head, not from noise. Output: an events parquet
(:mod:`koopsumo.data.events`) plus ``<out>.json`` with the config and a summary.
Seeded: the same YAML gives the same file.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError
from tqdm import tqdm

from koopsumo.errors import ConfigError, KoopsumoError


class GeneratorConfig(BaseModel):
    """Generator settings (YAML, unknown keys are errors). Units: s, m/s, m/s^2."""

    model_config = ConfigDict(extra="forbid")
    seed: int = 0
    n_scenarios: int = Field(80, ge=1)
    duration: float = Field(90.0, gt=10, description="simulated time per scenario [s]")
    vehicles_per_scenario: int = Field(12, ge=1, le=200)
    truck_share: float = Field(0.2, ge=0, le=1)
    idm_spread: float = Field(0.15, ge=0, le=1, description="log-normal std of per-driver IDM factors")
    head_mix: dict[str, float] = Field(default_factory=lambda: {"sinusoid": 0.4, "brake": 0.3, "random": 0.3})
    speed_range: tuple[float, float] = (10.0, 30.0)
    """range of the head's base speed [m/s]."""
    dt: float = 0.12
    out: str = "cache/sumo_events.parquet"
    work_dir: str | None = None
    """where the SUMO network files go (default: a temporary folder)."""


def _head(rng: np.random.Generator, kind: str, cfg: GeneratorConfig, seed: int) -> dict[str, Any]:
    lo, hi = cfg.speed_range
    v0 = float(rng.uniform(lo, hi))
    if kind == "sinusoid":
        period = float(np.exp(rng.uniform(np.log(12.0), np.log(125.0))))
        return {"type": "sinusoid", "v0": v0, "amplitude": float(rng.uniform(0.5, min(6.0, v0 - 3.0))),
                "omega": 2 * math.pi / period, "t_start": float(rng.uniform(2.0, 10.0))}
    if kind == "brake":
        return {"type": "brake", "v0": v0, "depth": float(rng.uniform(3.0, v0 - 1.0)),
                "t_start": float(rng.uniform(5.0, 25.0)), "decel": float(rng.uniform(1.0, 4.0)),
                "duration": float(rng.uniform(0.0, 10.0)), "accel": float(rng.uniform(0.5, 2.0))}
    if kind == "random":
        return {"type": "random", "v0": v0, "amax": float(rng.uniform(0.3, 1.5)),
                "hold": float(rng.uniform(1.0, 6.0)), "vmin": 3.0, "vmax": 33.0, "seed": seed}
    raise ConfigError(f"head_mix: unknown head type {kind!r}; allowed: sinusoid, brake, random")


def scenario_dict(cfg: GeneratorConfig, k: int) -> dict[str, Any]:
    """The k-th scenario as a koopsumo scenario mapping (seeded by cfg.seed and k)."""
    from koopsumo.config import CAR, TRUCK

    rng = np.random.default_rng([cfg.seed, k])
    kinds = sorted(cfg.head_mix)
    p = np.array([cfg.head_mix[x] for x in kinds], float)
    if np.any(p < 0) or p.sum() <= 0:
        raise ConfigError(f"head_mix: weights {cfg.head_mix} must be >= 0 with a positive sum")
    head = _head(rng, kinds[int(rng.choice(len(kinds), p=p / p.sum()))], cfg, seed=int(rng.integers(1 << 30)))
    v_init = head["v0"]
    order = []
    for _ in range(cfg.vehicles_per_scenario):
        typ = "truck" if rng.random() < cfg.truck_share else "car"
        base = (TRUCK if typ == "truck" else CAR).model_dump()
        idm = {key: float(base[key] * np.exp(rng.normal(0.0, cfg.idm_spread))) for key in ("a", "b", "s0", "T", "v0")}
        idm["v0"] = max(idm["v0"], v_init + 3.0)
        order.append({"type": typ, "role": "hdv", "idm": idm})
    return {"name": f"gen{k:04d}", "seed": int(cfg.seed * 100003 + k), "dt": cfg.dt,
            "duration": cfg.duration, "initial_speed": v_init, "vehicles": {"order": order},
            "head": head, "controller": {"type": "none"},
            "outputs": {"fcd": False, "parquet": False, "plots": False}}


def run_scenario(data: dict[str, Any], folder: Path) -> pd.DataFrame:
    """Simulate one scenario; one event per follower (rows of the events format)."""
    from koopsumo.config import scenario_from_dict
    from koopsumo.sim.session import SumoSession

    sc = scenario_from_dict(data, base_dir=folder)
    n_veh = len(sc.platoon()) + 1
    rows: dict[str, list[np.ndarray]] = {k: [] for k in ("t", "v", "a", "h", "vl", "slot")}
    with SumoSession(sc, folder) as sim:
        slot_len = sim.length_all
        for _ in range(sim.n_steps):
            obs = sim.observe()
            if len(obs.ids) == n_veh:
                slots = np.array([sim.slot[v] for v in obs.ids])
                rows["t"].append(np.full(n_veh - 1, obs.t))
                rows["v"].append(obs.speed[1:])
                rows["a"].append(obs.accel[1:])
                rows["h"].append(obs.gap[1:])
                rows["vl"].append(obs.speed[:-1])
                rows["slot"].append(slots[1:] * 1000 + slots[:-1])
            sim.step()
        vtypes = sim.vtype_all
    cat = {k: np.concatenate(v) for k, v in rows.items()}
    follower, leader = cat["slot"] // 1000, cat["slot"] % 1000
    df = pd.DataFrame({
        "event_id": [f"sumo:{sc.name}:{f}-{l}" for f, l in zip(follower, leader)],
        "t": cat["t"], "v": cat["v"], "a": cat["a"], "h": cat["h"], "v_leader": cat["vl"],
        "length": slot_len[follower], "leader_length": slot_len[leader],
        "vtype": [vtypes[f] for f in follower], "leader_vtype": [vtypes[l] for l in leader]})
    df = df.sort_values(["event_id", "t"], kind="stable")
    df["t"] = df["t"] - df.groupby("event_id")["t"].transform("min")
    return df.reset_index(drop=True)


def generate(cfg: GeneratorConfig, base: Path = Path(".")) -> Path:
    """Run all scenarios and write the events parquet; returns its path."""
    from koopsumo.data.events import summarize_events, write_events

    out = Path(cfg.out) if Path(cfg.out).is_absolute() else base / cfg.out
    frames = []
    with tempfile.TemporaryDirectory(prefix="koopsumo_gen_") as tmp:
        work = Path(cfg.work_dir) if cfg.work_dir else Path(tmp)
        for k in tqdm(range(cfg.n_scenarios), desc="SUMO scenarios", unit="scenario"):
            folder = work / f"gen{k:04d}"
            folder.mkdir(parents=True, exist_ok=True)
            frames.append(run_scenario(scenario_dict(cfg, k), folder))
    ev = pd.concat(frames, ignore_index=True)
    write_events(ev, out)
    meta = {"config": cfg.model_dump(), "summary": summarize_events(ev, cfg.dt),
            "command": "python -m koopsumo.data.sumo_generator " + " ".join(sys.argv[1:])}
    out.with_suffix(".json").write_text(json.dumps(meta, indent=2))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.data.sumo_generator")
    ap.add_argument("config", help="generator YAML")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    try:
        path = Path(args.config)
        if not path.is_file():
            raise ConfigError(f"generator config {path} not found")
        raw = yaml.safe_load(path.read_text()) or {}
        for item in args.set:
            if "=" not in item:
                raise ConfigError(f"--set {item!r}: expected KEY=VALUE")
            k, v = item.split("=", 1)
            raw[k] = yaml.safe_load(v)
        try:
            cfg = GeneratorConfig(**raw)
        except ValidationError as exc:
            err = exc.errors()[0]
            raise ConfigError(f"generator config {path}: {'.'.join(map(str, err['loc']))}: {err['msg']}") from None
        out = generate(cfg, base=path.resolve().parent)
        print(f"wrote {out}")
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
