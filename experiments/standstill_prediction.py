"""What models predict for one driver's window of a run (issue #28, the city check).

    python experiments/standstill_prediction.py --run DIR --id VEH --t T --vl 12 --models M [M ...]

DIR: a ``koopsumo run`` output folder (trajectories.parquet). The window is the driver's
last 31 rows up to time T ([v, h, dv, a] from the trajectories, own length l = 5 m, a
SUMO passenger car); the leader's speed is held at ``--vl`` over the horizon, and each
model's exported A, B, C (as the MPC uses them) roll it 10 steps. Prints the predicted
speed at 0.6 and 1.2 s and the gap at 1.2 s. A driver with too few rows up to T is
refused in one line (exit 2).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import pandas as pd

from koopsumo.models.loader import load_model
from koopsumo.models.lookup import resolve_model


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", required=True)
    ap.add_argument("--id", required=True)
    ap.add_argument("--t", type=float, required=True)
    ap.add_argument("--vl", type=float, required=True, help="leader speed over the horizon [m/s]")
    ap.add_argument("--models", nargs="+", required=True)
    args = ap.parse_args(argv)
    traj = pd.read_parquet(f"{args.run}/trajectories.parquet")
    rows = traj[(traj["id"] == args.id) & (traj["t"] <= args.t + 1e-6)].sort_values("t").tail(31)
    if len(rows) < 31 or rows["gap"].isna().any():
        print(f"error: {args.id} has fewer than 31 rows with a leader up to t = {args.t}", file=sys.stderr)
        return 2
    dv = rows["leader_speed"] - rows["speed"]
    x = np.stack([rows["speed"], rows["gap"], dv, rows["accel"], np.full(31, 5.0)], axis=1)[None]
    print(f"{args.id} at t = {args.t}: v {rows['speed'].iloc[-1]:.3f} m/s, gap {rows['gap'].iloc[-1]:.2f} m")
    for name in args.models:
        m = load_model(resolve_model(name))
        s, out = m.encode(x)[0], []
        for _ in range(10):
            s = m.A @ s + m.B[:, 0] * args.vl
            out.append(m.C @ s)
        es = np.array(out)  # [h, v, dv] per step
        print(f"{name:<28} v 0.6 s {es[4, 1]:6.2f}  v 1.2 s {es[9, 1]:6.2f}  gap 1.2 s {es[9, 0]:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
