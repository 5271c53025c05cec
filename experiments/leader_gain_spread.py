"""How much a model's response to the leader depends on the window (issue #28 item 2).

    python experiments/leader_gain_spread.py --data sumo:cache/sumo_events_wide.parquet --models DIR [DIR ...]

For each window, the leader's future speeds are raised by 1 m/s from T + 1 on (a step; the
history stays as measured) and the
change of the predicted follower speed at 0.6, 1.2 and 1.8 s is recorded: the model's
leader-step gain in that window. A Koopman model with constant A, B (what the MPC needs)
has one gain for every window by construction (its prediction is linear in the leader's
speeds, with the same coefficients everywhere); a free model (MLP, LSTM) may change it with
the driver and the state. Prints the gains' mean, spread (std) and 10-90 % range over the
windows (a seeded subset of 6000, stride 6, all splits).
"""

from __future__ import annotations

import sys

import numpy as np
from dv_offset import STEPS, sample_windows

from koopsumo.data.windows import Normalizer
from koopsumo.models.export import load_torch_model
from koopsumo.models.metrics import predict_physical


def main(argv: list[str] | None = None) -> int:
    w, models = sample_windows(argv, __doc__, "sumo:cache/sumo_events_wide.parquet")
    P = w.seq.shape[1] - 15
    up = w.subset(np.arange(len(w)))
    up.seq = up.seq.copy()
    up.seq[:, P:, 2] += 1.0  # dv = v_leader - v: the leader's speed 1 m/s higher from T + 1 on
    print(f"{len(w)} windows; gain = change of the predicted speed [m/s] per 1 m/s leader step from T + 1")
    for name in models:
        model, card = load_torch_model(name)
        norm = Normalizer.from_dict(card["normalization"])
        gain = predict_physical(model, norm, up)[:, :, 1] - predict_physical(model, norm, w)[:, :, 1]
        cells = []
        for f in STEPS:
            g = gain[:, f]
            lo, hi = np.percentile(g, [10, 90])
            cells.append(f"{(f + 1) * 0.12:.1f} s: {g.mean():.3f} +- {g.std():.3f} [{lo:.3f}, {hi:.3f}]")
        print(f"{card['name']}: " + "; ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
