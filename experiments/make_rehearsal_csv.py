"""A rehearsal "data set the project has never seen", in the realdata CSV layout.

Issue 14 checks the default model on real data it has never seen against an IDM
calibrated on that data set's own training split. This script writes a stand-in with
the same shape as the set described there (urban stop-and-go, 9 leader-follower pairs
from 3 experiments, 0-19 m/s, 10 Hz), so that the whole path can be rehearsed from the
CLI on a file no model was trained on:

- SUMO, 3 runs ("experiments") of a stop-and-go head and 3 followers each, EIDM and
  Krauss drivers with their own noise (drivers drawn log-uniformly over wide ranges; a
  seed and a scenario prefix no training set uses);
- resampled to 10 Hz, Gaussian measurement noise (0.05 m/s on speeds, 0.1 m on gaps),
  ``follower_accel`` by central differences, pair ids ``urb<k>_v<i>-v<j>`` so that
  pairs sharing a vehicle stay in one split.

    python experiments/make_rehearsal_csv.py OUT.csv
    python -m koopsumo.evaluate --data field:OUT.csv --models trained_models/AdapKoopnet-K3 --out DIR

It is SUMO, not human driving: a rehearsal of the procedure, not a substitute for the real check.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from koopsumo.sim.generator import GeneratorConfig, run_scenario, scenario_parts


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python experiments/make_rehearsal_csv.py OUT.csv", file=sys.stderr)
        return 2
    cfg = GeneratorConfig(
        seed=99,
        n_scenarios=3,
        duration=400,
        vehicles_per_scenario=3,
        wide_drivers=True,
        cf_mix={"EIDM": 0.5, "Krauss": 0.5},
        head_mix={"stopgo": 1.0},
        speed_range=(0.0, 19.0),
        name="urb",
    )
    rng = np.random.default_rng(5)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(cfg.n_scenarios):
            data, extras = scenario_parts(cfg, k)
            folder = Path(tmp) / str(k)
            folder.mkdir()
            for eid, g in run_scenario(data, folder, extras).groupby("event_id"):
                f, lead = eid.rsplit(":", 1)[1].split("-")
                t = np.arange(0.0, g.t.max(), 0.1)
                vf = np.interp(t, g.t, g.v) + rng.normal(0, 0.05, len(t))
                vl = np.interp(t, g.t, g.v_leader) + rng.normal(0, 0.05, len(t))
                gap = np.interp(t, g.t, g.h) + rng.normal(0, 0.1, len(t))
                rows.append(
                    pd.DataFrame(
                        {
                            "pair_id": f"urb{k}_v{lead}-v{f}",
                            "t": np.round(t, 1),
                            "follower_speed": vf,
                            "follower_accel": np.gradient(vf, 0.1),
                            "gap": gap,
                            "leader_speed": vl,
                            "follower_length": "",
                            "leader_length": "",
                        }
                    )
                )
    out = pd.concat(rows, ignore_index=True)
    Path(argv[0]).parent.mkdir(parents=True, exist_ok=True)
    out.to_csv(argv[0], index=False, float_format="%.4f")
    print(f"wrote {argv[0]}: {out.pair_id.nunique()} pairs, {len(out)} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
