"""Per-step timings of ``adapkooppc`` in the real SUMO loop: encode / assemble / solve /
total, median and 99th percentile, for the small (10 vehicles) and the large
(50 vehicles, 20 % CAVs) scenario, full system and per-CAV partition.

    python experiments/bench_controller.py [--model trained_models/adapkoopnet]
        [--duration 30] [--threads 1] [--linear-idm]

The first step (composition setup: predictors, Gamma, KKT factorisation) is reported
separately; the statistics are over the remaining steps. ``--threads`` pins BLAS
threads before numpy loads (1 on a shared 2-core machine: multithreaded BLAS on the
encoder's small matmuls was 4x slower there).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

CASES = [
    ("small (10 veh)", "small.yaml", []),
    ("large (50 veh, 20 % CAV)", "large.yaml", ["vehicles.penetration=0.2"]),
]
MODES = [("full", {}), ("per_cav", {"systems": {"partition": "per_cav"}})]
PHASES = ("encode_ms", "assemble_ms", "solve_ms", "total_ms")


def run_case(yaml_name: str, overrides: list[str], params: dict, args: argparse.Namespace) -> dict:
    import numpy as np

    from koopsumo.config import CAR, load_scenario
    from koopsumo.control.adapkooppc import AdapKoopPC
    from koopsumo.predictor.linear_idm import LinearIdmKoopman
    from koopsumo.runtime import simulate

    sc = load_scenario(ROOT / "sumo_scenarios" / yaml_name, overrides + [f"duration={args.duration}"])
    model = LinearIdmKoopman(CAR.model_dump(), dt=sc.dt) if args.linear_idm else None
    if model is None:
        params = {**params, "model": str(Path(args.model).resolve())}
    ctrl = AdapKoopPC(params, sc, model=model)
    res = simulate(sc, controller=ctrl)  # the runtime's step loop: guard, safety filter, SUMO
    rows = res.timings  # one row per step: the controller's stats
    out = {
        "first_total_ms": float(rows["total_ms"].iloc[0]),
        "collisions": res.collisions,
        "steps": len(rows),
        "iterations_median": float(np.median(rows["iterations"].iloc[1:])),
        "n_systems": int(rows["n_systems"].iloc[-1]),
        "failures": ctrl.summary()["solver_failures"],
    }
    for ph in PHASES:
        a = rows[ph].to_numpy(float)[1:]
        out[ph] = (float(np.median(a)), float(np.percentile(a, 99)))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default=str(ROOT / "trained_models" / "AdapKoopnet"))
    p.add_argument("--duration", type=float, default=30.0, help="simulated seconds per case")
    p.add_argument("--threads", type=int, default=1, help="BLAS threads (0: leave as is)")
    p.add_argument("--linear-idm", action="store_true", help="linearised-IDM model instead of a trained one")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="extra controller params, e.g. --set encoder.reencode_every=4 --set encoder.backend=numpy",
    )
    p.add_argument("--cases", default="small,large", help="comma list of: small, large")
    args = p.parse_args(argv)
    if args.threads > 0:
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ[var] = str(args.threads)
    if not args.linear_idm and not (Path(args.model) / "card.json").is_file():
        print(f"error: no model at {args.model}; pass --model DIR or --linear-idm", file=sys.stderr)
        return 2
    label = "linearised IDM (d=4)" if args.linear_idm else Path(args.model).name
    if args.overrides:
        label += " [" + ", ".join(args.overrides) + "]"
    print(
        f"adapkooppc timings [ms], model {label}, {args.duration:g} s per case, "
        f"BLAS threads {args.threads or 'default'}"
    )
    print(
        f"{'case':28s} {'mode':8s} {'sys':>3s} "
        + " ".join(f"{ph[:-3]:>15s}" for ph in PHASES)
        + f" {'iters':>5s} {'setup':>7s} {'fail':>4s} {'coll':>4s}"
    )
    from koopsumo.config.dotted import apply_all, parse_assignment
    from koopsumo.control.settings import deep_merge

    extra = apply_all({}, [parse_assignment(o) for o in args.overrides])
    wanted = args.cases.split(",")
    for name, yaml_name, ov in CASES:
        if name.split()[0] not in wanted:
            continue
        for mode, params in MODES:
            r = run_case(yaml_name, ov, deep_merge(params, extra), args)
            cells = " ".join(f"{r[ph][0]:6.2f} / {r[ph][1]:6.2f}" for ph in PHASES)
            print(
                f"{name:28s} {mode:8s} {r['n_systems']:3d} {cells} {r['iterations_median']:5.0f} "
                f"{r['first_total_ms']:7.1f} {r['failures']:4d} {r['collisions']:4d}",
                flush=True,
            )
    print("cells: median / p99 over the steps after the first; setup: the first step's total")
    return 0


if __name__ == "__main__":
    sys.exit(main())
