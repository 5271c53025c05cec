"""What each adapkooppc setting does: one setting changed at a time from the defaults,
on four cases (docs/SETTINGS.md; issue #25: every setting that remains is documented
with its measured effect).

Cases: ``small`` (the paper's 10-vehicle system behind its sinusoidal head),
``brake`` (the same platoon behind a hard brake 25 -> 5 m/s), ``ring1`` (the 260 m ring,
22 vehicles, one CAV) and ``ring4`` (the same ring with four CAVs: on a closed road the
room a CAV holds is taken from the others). Each run is ``python -m koopsumo.run`` in its
own process, cached in ``<root>/runs/<case>__<variant>/`` (a finished run is not
repeated). The table (``<root>/table.csv``, ``table.md``): per case and variant the
pooled speed std over every vehicle after the warm-up, its change against the defaults'
run [points of the change against ``none``] where a ``none`` run exists, mean speed and
fuel per vehicle-km against the defaults [%], the hardest CAV deceleration [m/s^2].

    python experiments/settings_effect.py --root results/settings      # ~40 min on one core
    python experiments/settings_effect.py --root R --cases small ring1 --variants default tau_10
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd
from tqdm import tqdm

from koopsumo.errors import ConfigError
from koopsumo.writes import check_file, check_folder, record

ROOT = Path(__file__).resolve().parents[1]
RING = ROOT / "sumo_scenarios" / "ring" / "ring.yaml"
SMALL = ROOT / "sumo_scenarios" / "small.yaml"
BRAKE = "head={type: brake, v0: 25, depth: 20, t_start: 10, decel: 5, duration: 4, accel: 1}"
#: case -> (scenario, --set overrides)
CASES: dict[str, tuple[Path, list[str]]] = {
    "small": (SMALL, []),
    "brake": (SMALL, [BRAKE]),
    "ring1": (RING, []),
    "ring4": (RING, ["sumo.routes=ring_cav4.rou.xml"]),
}
P = "controller.params."
#: variant -> overrides of controller.params (one setting at a time)
VARIANTS: dict[str, list[str]] = {
    "default": [],
    "horizon_20": [P + "horizon=20"],
    "tau_10": [P + "reference.tau=10"],
    "ahead_0": [P + "reference.ahead=0"],
    "gap_gain_0": [P + "reference.gap_gain=0"],
    "gap_clip_1": [P + "reference.gap_clip=1"],
    "brake_share_1": [P + "reference.brake_share=1"],
    "cap_frac_1": [P + "reference.cap_frac=1"],
    "leader_hold": [P + "envelope.leader=hold"],
    "no_safety_row": [P + "envelope.safety_row=false"],
    "gap_lo_T_1": [P + "envelope.gap_lo_T=1"],
    "gap_hi_T_2": [P + "envelope.gap_hi_T=2"],
    "q_hdv_dv_20": [P + "weights.q_hdv_dv=20"],
    "r_u_2": [P + "weights.r_u=2"],
}


def run_one(root: Path, case: str, variant: str, timeout: float) -> str:
    """One run (cached); returns its folder name."""
    scenario, sets = CASES[case]
    name = f"{case}__{variant}"
    out = root / "runs" / name
    if (out / "metrics.json").is_file():
        return name
    # none: the CAVs drive as the drivers of their vType (the ring's CAVs are IDM drivers)
    ctl = ["controller.type=none"] if variant == "none" else ["controller.type=adapkooppc", *VARIANTS[variant]]
    args = [sys.executable, "-m", "koopsumo.run", str(scenario), "--out", str(out), "--overwrite", "--quiet"]
    for s in sets + ctl:
        args += ["--set", s]
    log = root / "logs" / f"{name}.log"  # in the folder main checked; recorded there when done
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("w") as fh:
        try:
            subprocess.run(args, stdout=fh, stderr=subprocess.STDOUT, timeout=timeout, check=False, cwd=ROOT)
        except subprocess.TimeoutExpired:
            print(f"timed out after {timeout:.0f} s", file=fh)  # no metrics.json: left out of the table
    return name


def cav_min_accel(out: Path, warmup: float) -> float:
    t = pd.read_parquet(out / "trajectories.parquet", columns=["t", "role", "accel"])
    c = t[(t.role == "cav") & (t.t >= warmup)]
    return float(c.accel.min()) if len(c) else float("nan")


def collect(root: Path) -> pd.DataFrame:
    rows = []
    for d in sorted((root / "runs").glob("*__*")):
        if not (d / "metrics.json").is_file():
            continue
        m = json.loads((d / "metrics.json").read_text())
        case, variant = d.name.split("__", 1)
        warm = float(m.get("metrics_from_s", 0.0))
        rows.append(
            {
                "case": case,
                "variant": variant,
                "v_std": m.get("flow_v_std", m["v_std"]),
                "mean_speed": m.get("flow_mean_speed", m.get("mean_speed")),
                "fuel": m.get("flow_fuel_g_per_vkm"),
                "cav_min_accel": cav_min_accel(d, warm) if variant != "none" else float("nan"),
                "collisions": m["collisions"],
                "solver_failures": m.get("solver_failures", 0),
            }
        )
    return pd.DataFrame(rows)


def table(df: pd.DataFrame) -> pd.DataFrame:
    out = []
    for case, g in df.groupby("case", sort=False):
        g = g.set_index("variant")
        if "default" not in g.index:
            continue
        base = g.loc["default"]
        none = g.loc["none"] if "none" in g.index else None
        for variant, r in g.iterrows():
            if variant == "none":
                continue
            row = {"case": case, "variant": variant, "v_std": r.v_std}
            if none is not None:
                row["dv_std_pts"] = 100 * (r.v_std - base.v_std) / none.v_std
            row["mean_speed_pct"] = 100 * (r.mean_speed / base.mean_speed - 1)
            row["fuel_pct"] = 100 * (r.fuel / base.fuel - 1) if r.fuel and base.fuel else float("nan")
            row["cav_min_accel"] = r.cav_min_accel
            row["collisions"], row["solver_failures"] = r.collisions, r.solver_failures
            out.append(row)
    return pd.DataFrame(out)


def markdown(t: pd.DataFrame) -> str:
    lines = [
        "| case | variant | speed std [m/s] | change vs default [points of none] | mean speed | fuel / vkm"
        " | hardest CAV decel | collisions / unsolved |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in t.iterrows():
        pts = r.get("dv_std_pts", float("nan"))
        lines.append(
            f"| {r.case} | {r.variant} | {r.v_std:.3f} | {pts:+.1f} | {r.mean_speed_pct:+.1f} % "
            f"| {r.fuel_pct:+.1f} % | {r.cav_min_accel:.2f} | {int(r.collisions)} / {int(r.solver_failures)} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=ROOT / "results" / "settings_effect")
    ap.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES))
    ap.add_argument("--variants", nargs="+", choices=list(VARIANTS), default=list(VARIANTS))
    ap.add_argument("--jobs", type=int, default=1, help="runs at once")
    ap.add_argument("--timeout", type=float, default=1800.0, help="per run [s]")
    ap.add_argument("--table-only", action="store_true")
    a = ap.parse_args(argv)
    jobs = [] if a.table_only else [(c, "none") for c in a.cases] + [(c, v) for c in a.cases for v in a.variants]
    try:  # the project's write rule: only a new folder, or one this script wrote before
        check_folder(a.root, overwrite=False, what="--root", resume=True)
        a.root.mkdir(parents=True, exist_ok=True)
        record(a.root, [])
        for name in ("table.csv", "table.md"):
            check_file(a.root / name, overwrite=True, what="--root file")
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if jobs:
        with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
            futs = [pool.submit(run_one, a.root, c, v, a.timeout) for c, v in jobs]
            for f in tqdm(futs, desc="runs", unit="run"):
                record(a.root, [Path("logs") / f"{f.result()}.log"])
    t = table(collect(a.root))
    t.to_csv(a.root / "table.csv", index=False)
    (a.root / "table.md").write_text(markdown(t))
    record(a.root, ["table.csv", "table.md"])
    print(markdown(t))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
