"""A small, deterministic field-data fixture for the evaluator's equality test.

``write_field_csv(path)`` writes 8 recordings (a platoon chain v1-v2, v2-v3 each) at
10 Hz in the realdata layout; the follower obeys a linear law with a driver-specific
gain. ``tests/data/eval_reference/`` holds the evaluator's tables on this fixture as
version 0.5.0 wrote them (``python tests/eval_fixture.py OUT`` with that version).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

#: the models the reference tables were made with (every kind of predictor the evaluator serves)
MODELS = ("AdapKoopnet-K3", "MLP-wide", "LSTM-wide", "AdapKoopnet", "N-AdapKoopnet")


def _pair(pid: str, seconds: float, seed: int) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    n = int(seconds * 10)
    t = np.arange(n) * 0.1
    vl = 12 + 3 * np.sin(2 * np.pi * t / rng.uniform(12, 30)) + 1.5 * np.sin(2 * np.pi * t / rng.uniform(4, 8))
    k_v, k_h, gap0 = rng.uniform(0.4, 0.8), rng.uniform(0.04, 0.1), rng.uniform(12, 25)
    v, h = np.empty(n), np.empty(n)
    v[0], h[0] = vl[0], gap0
    for k in range(1, n):
        a = k_v * (vl[k - 1] - v[k - 1]) + k_h * (h[k - 1] - gap0)
        v[k] = v[k - 1] + 0.1 * a
        h[k] = h[k - 1] + 0.1 * (vl[k - 1] - v[k - 1])
    return pd.DataFrame(
        {
            "pair_id": pid,
            "t": t,
            "follower_speed": v,
            "follower_accel": np.gradient(v, 0.1),
            "gap": h,
            "leader_speed": vl,
            "follower_length": "",
            "leader_length": "",
        }
    )


def write_field_csv(path: Path) -> Path:
    parts = [_pair(f"rec{r}_v{a}-v{a + 1}_s0", 50.0 + 10 * a, 10 * r + a) for r in range(8) for a in (1, 2)]
    pd.concat(parts).to_csv(path, index=False)
    return path


if __name__ == "__main__":  # the reference tables: run with the version to compare against
    from koopsumo.evaluate import main

    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    csv = write_field_csv(out / "fixture.csv")
    root = Path(__file__).resolve().parents[1]
    sys.exit(
        main(
            [
                "--data",
                f"field:{csv}",
                "--models",
                *[str(root / "trained_models" / m) for m in MODELS],
                "--no-plots",
                "--out",
                str(out / "eval"),
            ]
        )
    )
