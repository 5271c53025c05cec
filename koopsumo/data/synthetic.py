"""Known-answer synthetic car-following events (tests, smoke runs).

A leader with a sinusoidal speed and a follower obeying a linear law
a = 0.5 (v_leader - v) + 0.05 (h - 30), integrated at dt = 0.12 s (explicit Euler).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from koopsumo.data.events import validate_events


def synthetic_events(n_events: int = 12, n_steps: int = 80, seed: int = 0) -> pd.DataFrame:
    """Simple leader/follower events at dt = 0.12 s with a linear follower law."""
    rng = np.random.default_rng(seed)
    frames = []
    for e in range(n_events):
        t = np.arange(n_steps) * 0.12
        vl = 20 + 3 * np.sin(2 * np.pi * t / rng.uniform(8, 30)) + e * 0.5
        v = np.empty(n_steps)
        h = np.empty(n_steps)
        v[0], h[0] = vl[0], 30.0
        for k in range(1, n_steps):
            a = 0.5 * (vl[k - 1] - v[k - 1]) + 0.05 * (h[k - 1] - 30)
            v[k] = v[k - 1] + 0.12 * a
            h[k] = h[k - 1] + 0.12 * (vl[k - 1] - v[k - 1])
        frames.append(
            pd.DataFrame(
                {
                    "event_id": f"syn:{e}",
                    "t": t,
                    "v": v,
                    "a": np.gradient(v, 0.12),
                    "h": h,
                    "v_leader": vl,
                    "length": 4.5,
                    "leader_length": 4.5,
                    "vtype": "car",
                    "leader_vtype": "car",
                }
            )
        )
    return validate_events(pd.concat(frames, ignore_index=True))
