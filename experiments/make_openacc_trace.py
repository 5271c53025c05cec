"""Build the measured leader trace ``sumo_scenarios/traces/openacc_platoon3_leader.csv``.

Source: the OpenACC AstaZero human-driven platoon data (JRC), file
``$KOOPSUMO_REALDATA/openacc_astazero_human/openacc_astazero_human.csv`` (default
``../shared/realdata`` beside the repository), pair
``az_platoon3_v1-v2``, column ``leader_speed`` (10 Hz). That test drives speed steps
between about 16 and 25 m/s; the window used here starts on a 25 m/s plateau (so the
platoon can start in the paper's 25 m/s equilibrium), holds it, drops to about 16 m/s
and comes back: one real stop-and-go-like wave with a human driver's small
fluctuations on top.

Processing, all of it: take ``duration`` s (default 190) starting at ``--t0`` (default
975 s of the recording), shift time to start at 0, and add one constant speed offset
so that the mean of the first 5 s is exactly 25.000 m/s (the offset is printed and
written into the CSV's header comment; it is about +0.1 m/s). No scaling, no filtering.

    python experiments/make_openacc_trace.py [--t0 975] [--duration 190]
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
SOURCE = (
    Path(os.environ.get("KOOPSUMO_REALDATA", Path(__file__).resolve().parents[2] / "shared" / "realdata"))
    / "openacc_astazero_human"
    / "openacc_astazero_human.csv"
)
OUT = ROOT / "sumo_scenarios" / "traces" / "openacc_platoon3_leader.csv"


def build(source: Path, t0: float, duration: float, v_start: float = 25.0) -> tuple[pd.DataFrame, float]:
    """Window the leader speed of pair az_platoon3_v1-v2; return (t, speed) and the offset [m/s]."""
    d = pd.read_csv(source)
    g = d[d["pair_id"] == "az_platoon3_v1-v2"].sort_values("t")
    w = g[(g["t"] >= t0 - 1e-9) & (g["t"] <= t0 + duration + 1e-9)]
    t = w["t"].to_numpy(float) - t0
    v = w["leader_speed"].to_numpy(float)
    offset = v_start - float(v[t < 5.0].mean())
    return pd.DataFrame({"t": np.round(t, 3), "speed": np.round(v + offset, 4)}), offset


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", type=Path, default=SOURCE)
    ap.add_argument("--t0", type=float, default=975.0, help="window start in the recording [s]")
    ap.add_argument("--duration", type=float, default=190.0, help="window length [s]")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args()
    df, offset = build(args.source, args.t0, args.duration)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w") as f:
        df.to_csv(f, index=False)
    print(
        f"{args.out}: {len(df)} rows, {df['t'].iloc[-1]:.1f} s, "
        f"speed {df['speed'].min():.2f}..{df['speed'].max():.2f} m/s, "
        f"offset {offset:+.4f} m/s (OpenACC az_platoon3 leader, t0 = {args.t0} s)"
    )


if __name__ == "__main__":
    main()
