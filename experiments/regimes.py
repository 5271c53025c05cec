"""The controllers' operating envelope: one regime suite, one table (issue #13, item 6).

Platoons {10, 50} x heads {paper sinusoid; omega 0.1 rad/s amplitude 8 m/s; hard brake
25 -> 5 m/s at 5 m/s^2; random head; the measured OpenACC leader; a synthetic urban
stop-and-go cycle with full stops} x drivers {homogeneous paper IDM; heterogeneous
per-driver IDM} x controllers {none, basic_mpc, lti_mpc, deep_lcc (10 vehicles only),
adapkooppc} x seeds. Cases whose result cannot depend on the seed (10 vehicles,
homogeneous drivers, a deterministic head) run once. Every run is
``python -m koopsumo.run <case>.yaml`` in its own process, cached in
``<root>/runs/<case>/`` (a finished run is not repeated).

The table (``<root>/table.csv``, ``table.md``), per regime and controller, over seeds:
dv_std / dh_std [%] against ``none`` with the same seed (mean, min, max),
``dv_copy`` (the dv_std of a platoon whose every follower reproduced the head's speed
exactly: how much of ``none``'s speed spread is the head's own and not amplification), the
largest CAV deceleration and the head's, min TTC, safety interventions by kind,
stalls, solver failures [% of steps], fuel [% vs none], collisions.

    python experiments/regimes.py --quick          # smoke version (< 3 min on 2 free cores)
    python experiments/regimes.py                  # full suite (hours; --sizes/--heads/... to cut)
    python experiments/regimes.py --table-only     # rebuild the table from finished runs
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[1]
OPENACC = ROOT / "sumo_scenarios" / "traces" / "openacc_platoon3_leader.csv"
CONTROLLERS = ("none", "basic_mpc", "lti_mpc", "deep_lcc", "adapkooppc")
HEADS = ("paper", "wave", "brake", "random", "openacc", "urban")
DRIVERS = ("homog", "hetero")
OSCILLATING = ("paper", "wave", "random", "openacc", "urban")
SMALL_ORDER = ["cav", "car", "car", "car", "car", "cav", "car", "truck", "car", "truck"]
#: heterogeneous drivers: each HDV's IDM drawn uniformly from these ranges
HETERO = {"T": (0.8, 2.0), "a": (0.7, 2.0), "b": (1.5, 4.0), "s0": (2.0, 10.0), "v0": (30.0, 42.0)}


def urban_trace(seed: int, duration: float, dt: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """A stop-and-go cycle with full stops: cruise 8-16 m/s for 8-20 s, brake at 1.5-3
    m/s^2 to 0, stand 4-12 s, accelerate at 1-2 m/s^2 to the next cruise speed."""
    rng = np.random.default_rng(1000 + seed)
    v, t, out = 12.0, 0.0, [(0.0, 12.0)]
    while t < duration + 10:
        segs = [(rng.uniform(8, 20), 0.0), (v / rng.uniform(1.5, 3.0), -1), (rng.uniform(4, 12), 0.0)]
        nxt = rng.uniform(8, 16)
        acc = rng.uniform(1.0, 2.0)
        for length, kind in segs + [(nxt / acc, 1)]:
            n = max(1, int(round(length / dt)))
            for k in range(1, n + 1):
                if kind == -1:
                    vk = max(0.0, v - v * k / n)
                elif kind == 1:
                    vk = nxt * k / n
                else:
                    vk = out[-1][1]
                out.append((t + k * dt, vk))
            t += n * dt
            v = out[-1][1]
    arr = np.array(out)
    return arr[:, 0], arr[:, 1]


def head_spec(head: str, seed: int, folder: Path, duration: float) -> tuple[dict[str, Any], float]:
    """(head section, initial speed) of a regime."""
    if head == "paper":
        return {"type": "sinusoid", "v0": 25, "amplitude": 5, "omega": 0.1667, "t_start": 4.8}, 25.0
    if head == "wave":
        return {"type": "sinusoid", "v0": 25, "amplitude": 8, "omega": 0.1, "t_start": 4.8}, 25.0
    if head == "brake":
        return {"type": "brake", "v0": 25, "depth": 20, "t_start": 10, "decel": 5, "duration": 10, "accel": 1.5}, 25.0
    if head == "random":
        return {"type": "random", "v0": 25, "amax": 1.5, "hold": 4, "vmin": 5, "vmax": 33, "seed": seed}, 25.0
    if head == "openacc":
        first = float(pd.read_csv(OPENACC)["speed"].iloc[0])
        return {"type": "trace", "file": str(OPENACC)}, first
    t, v = urban_trace(seed, duration)
    path = folder / "urban_trace.csv"
    pd.DataFrame({"t": t, "speed": v}).to_csv(path, index=False, float_format="%.4f")
    return {"type": "trace", "file": path.name}, float(v[0])


def vehicles_spec(size: int, drivers: str, seed: int) -> dict[str, Any]:
    """Explicit vehicle order (roles, types, per-driver IDM overrides for hetero)."""
    if size == 10:
        roles_types = [("cav" if x == "cav" else "hdv", "car" if x == "cav" else x) for x in SMALL_ORDER]
    else:
        from koopsumo.config import resolve_platoon, scenario_from_dict

        sc = scenario_from_dict(
            {
                "name": "arr",
                "seed": seed,
                "vehicles": {"count": size, "truck_share": 0.2, "penetration": 0.2, "placement": "random"},
            }
        )
        roles_types = [(rv.role, rv.type) for rv in resolve_platoon(sc)]
    rng = np.random.default_rng(5000 + seed)
    order = []
    for role, typ in roles_types:
        item: dict[str, Any] = {"role": role, "type": typ}
        if drivers == "hetero" and role == "hdv":
            draw = {k: round(float(rng.uniform(*r)), 3) for k, r in HETERO.items()}
            if typ == "truck":
                draw["a"] = round(draw["a"] * 0.7, 3)
                draw["s0"] = round(draw["s0"] + 1.5, 3)
            item["idm"] = draw
        order.append(item)
    return {"order": order}


def case_name(size: int, head: str, drivers: str, ctl: str, seed: int) -> str:
    return f"n{size}_{head}_{drivers}_{ctl}_s{seed}"


def seed_matters(size: int, head: str, drivers: str) -> bool:
    return size != 10 or drivers == "hetero" or head in ("random", "urban")


def write_case(
    root: Path, size: int, head: str, drivers: str, ctl: str, seed: int, duration: float, params: dict[str, Any]
) -> Path:
    folder = root / "cases" / case_name(size, head, drivers, ctl, seed)
    folder.mkdir(parents=True, exist_ok=True)
    head_d, v_init = head_spec(head, seed, folder, duration)
    sc = {
        "name": folder.name,
        "seed": seed,
        "dt": 0.12,
        "duration": duration,
        "initial_speed": v_init,
        "vehicles": vehicles_spec(size, drivers, seed),
        "head": head_d,
        "controller": {"type": ctl, "params": dict(params.get(ctl, {}))},
        "outputs": {"fcd": False, "parquet": False, "plots": False},
    }
    path = folder / "scenario.yaml"
    path.write_text(yaml.safe_dump(sc, sort_keys=False))
    return path


def run_case(path: Path, out: Path, timeout: float) -> str:
    if (out / "metrics.json").is_file():
        return "cached"
    t0 = time.time()
    res = subprocess.run(
        [sys.executable, "-m", "koopsumo.run", str(path), "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    tail = (res.stderr.strip().splitlines() or [""])[-1]
    return f"rc {res.returncode} in {time.time() - t0:.0f} s {tail[:160]}"


def cav_extremes(out: Path) -> tuple[float, float]:
    """(most negative CAV acceleration, most negative head acceleration) [m/s^2]."""
    tr = pd.read_csv(out / "trajectories.csv", usecols=["role", "accel"])
    cav = tr.loc[tr["role"] == "cav", "accel"]
    return (float(cav.min()) if len(cav) else math.nan), float(tr.loc[tr["role"] == "head", "accel"].min())


def collect(root: Path) -> pd.DataFrame:
    rows = []
    for mj in sorted((root / "runs").glob("*/metrics.json")):
        m = json.loads(mj.read_text())
        size, head, drivers, ctl_seed = mj.parent.name.split("_", 3)
        ctl, seed = ctl_seed.rsplit("_s", 1)
        dec_cav, dec_head = cav_extremes(mj.parent)
        rows.append(
            {
                "size": int(size[1:]),
                "head": head,
                "drivers": drivers,
                "controller": ctl,
                "seed": int(seed),
                "v_std": m["v_std"],
                "h_std": m["h_std"],
                "head_v_std": (m.get("v_std_per_vehicle") or [math.nan])[0],
                "fuel_l": m.get("fuel_l"),
                "min_ttc": m.get("min_ttc"),
                "collisions": m.get("collisions", 0),
                "cav_decel_min": dec_cav,
                "head_decel_min": dec_head,
                "stalls": m.get("stalls", 0),
                "solver_fail_pct": 100.0 * m.get("solver_failures", 0) / max(m.get("steps", 1), 1),
                **{
                    k: m.get(f"safety_{k}", 0)
                    for k in ("standstill_clip", "gap_cap", "braking_cap", "speed_cap", "emergency", "accel_cap")
                },
                "partial": m.get("partial", False),
            }
        )
    return pd.DataFrame(rows)


def table(df: pd.DataFrame) -> pd.DataFrame:
    key = ["size", "head", "drivers", "seed"]
    base = df[df["controller"] == "none"][key + ["v_std", "h_std", "fuel_l", "head_v_std"]]
    d = df.merge(base, on=key, how="left", suffixes=("", "_none"))
    for q in ("v_std", "h_std", "fuel_l"):
        d[f"d_{q}"] = 100.0 * (d[q] / d[f"{q}_none"] - 1.0)
    # the dv of a platoon that reproduced its head's speed exactly (no amplification at all)
    d["d_copy"] = 100.0 * (d["head_v_std_none"] / d["v_std_none"] - 1.0)
    g = d.groupby(["size", "head", "drivers", "controller"], sort=False)
    out = g.agg(
        n=("seed", "count"),
        dv=("d_v_std", "mean"),
        dv_min=("d_v_std", "min"),
        dv_max=("d_v_std", "max"),
        dv_copy=("d_copy", "mean"),
        dh=("d_h_std", "mean"),
        dh_min=("d_h_std", "min"),
        dh_max=("d_h_std", "max"),
        dfuel=("d_fuel_l", "mean"),
        cav_decel=("cav_decel_min", "min"),
        head_decel=("head_decel_min", "min"),
        min_ttc=("min_ttc", "min"),
        clip=("standstill_clip", "sum"),
        gap_cap=("gap_cap", "sum"),
        brake_cap=("braking_cap", "sum"),
        speed_cap=("speed_cap", "sum"),
        accel_cap=("accel_cap", "sum"),
        emerg=("emergency", "sum"),
        stalls=("stalls", "sum"),
        fail_pct=("solver_fail_pct", "max"),
        coll=("collisions", "sum"),
        partial=("partial", "sum"),
    ).reset_index()
    order = {"head": list(HEADS), "drivers": list(DRIVERS), "controller": list(CONTROLLERS)}
    out = out.sort_values(
        ["size", "head", "drivers", "controller"],
        key=lambda c: c.map({v: i for i, v in enumerate(order[c.name])}) if c.name in order else c,
    )
    return out.reset_index(drop=True)


def markdown(t: pd.DataFrame) -> str:
    cols = [
        "size",
        "head",
        "drivers",
        "controller",
        "n",
        "dv",
        "dv_copy",
        "dh",
        "dfuel",
        "cav_decel",
        "head_decel",
        "min_ttc",
        "clip",
        "gap_cap",
        "brake_cap",
        "accel_cap",
        "emerg",
        "stalls",
        "fail_pct",
        "coll",
    ]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in t.iterrows():
        cells = []
        for c in cols:
            v = r[c]
            if c in ("dv", "dh") and r["n"] > 1:
                cells.append(f"{v:+.1f} [{r[c + '_min']:+.0f}, {r[c + '_max']:+.0f}]")
            elif isinstance(v, float):
                cells.append(
                    "" if math.isnan(v) else (f"{v:+.1f}" if c in ("dv", "dv_copy", "dh", "dfuel") else f"{v:.2f}")
                )
            else:
                cells.append(str(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def cases(a: argparse.Namespace) -> list[tuple[int, str, str, str, int]]:
    out = []
    for seed in a.seeds:  # seed-major: a partial suite covers every regime once first
        for size in a.sizes:
            for drivers in a.drivers:
                for head in a.heads:
                    if seed != a.seeds[0] and not seed_matters(size, head, drivers):
                        continue
                    for ctl in a.controllers:
                        if ctl == "deep_lcc" and (size > 10 or (a.quick and head != "brake")):
                            continue
                        out.append((size, head, drivers, ctl, seed))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__.splitlines()[0], epilog=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument(
        "--quick",
        action="store_true",
        help="10 vehicles, heads paper/brake/urban, homogeneous, seed 1, 40 s; deep_lcc on the brake only",
    )
    p.add_argument("--sizes", type=int, nargs="+", default=[10, 50])
    p.add_argument("--heads", nargs="+", default=list(HEADS), choices=HEADS)
    p.add_argument("--drivers", nargs="+", default=list(DRIVERS), choices=DRIVERS)
    p.add_argument("--controllers", nargs="+", default=list(CONTROLLERS))
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--duration", type=float, default=180.0)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--timeout", type=float, default=3600.0, help="per run [s]")
    p.add_argument("--params", type=json.loads, default={}, help="JSON {controller: {param: value}}")
    p.add_argument("--root", type=Path, default=ROOT / "results" / "regimes")
    p.add_argument("--table-only", action="store_true")
    a = p.parse_args(argv)
    if a.quick:
        a.sizes, a.heads, a.drivers, a.seeds, a.duration = [10], ["paper", "brake", "urban"], ["homog"], [1], 40.0
        a.root = a.root.parent / (a.root.name + "_quick")
    if not a.table_only:
        todo = cases(a)
        print(f"{len(todo)} runs -> {a.root}", flush=True)

        def one(c: tuple[int, str, str, str, int]) -> None:
            path = write_case(a.root, *c, a.duration, a.params)
            msg = run_case(path, a.root / "runs" / path.parent.name, a.timeout)
            print(f"{path.parent.name}: {msg}", flush=True)

        with ThreadPoolExecutor(max_workers=a.workers) as ex:
            list(ex.map(one, todo))
    df = collect(a.root)
    if df.empty:
        print("no finished runs", file=sys.stderr)
        return 1
    t = table(df)
    t.to_csv(a.root / "table.csv", index=False, float_format="%.4g")
    (a.root / "table.md").write_text(markdown(t))
    print(markdown(t))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
