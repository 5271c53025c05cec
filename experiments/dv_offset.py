"""A model's speed error against the leader's one-step speed change (issue #28 item 2).

    python experiments/dv_offset.py --data sumo:cache/sumo_events_excite.parquet --models DIR [DIR ...]

A kinematic Koopman model's fixed dv row holds the leader speed over a step,
dv(t+1) = v_l(t) - v(t+1), while the data's dv(t+1) = v_l(t+1) - v(t+1): a loss on dv
pulls the predicted speed towards v - (v_l(t+1) - v_l(t)). Prints, at 0.6, 1.2 and 1.8 s,
the speed RMSE and the least-squares slope and correlation of the speed error on the
leader's speed change over the last step (0 for a model without that pull). Windows: a
seeded subset (6000) of every window with stride 6, all splits.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from koopsumo.data.sources import load_events
from koopsumo.data.windows import Normalizer, Windows, build_windows
from koopsumo.models.export import load_torch_model
from koopsumo.models.metrics import predict_physical, true_future

#: the columns printed: steps 5, 10, 15 after T (0.6, 1.2, 1.8 s)
STEPS = (4, 9, 14)


def sample_windows(argv: list[str] | None, doc: str, example: str) -> tuple[Windows, list[str]]:
    """``--data TYPE:PATH --models DIR ...`` parsed; the windows (stride 6) of the data, a
    seeded subset of 6000 of them, and the model names."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--data", required=True, help=f"TYPE:PATH, e.g. {example}")
    ap.add_argument("--models", nargs="+", required=True)
    args = ap.parse_args(argv)
    kind, _, path = args.data.partition(":")
    w = build_windows(load_events(kind, path), stride=6)
    w = w.subset(np.sort(np.random.default_rng(0).choice(len(w), size=min(6000, len(w)), replace=False)))
    return w, list(args.models)


def main(argv: list[str] | None = None) -> int:
    w, models = sample_windows(argv, __doc__, "sumo:cache/sumo_events_excite.parquet")
    true = true_future(w)  # (n, F, 3): h, v, dv at T + 1 .. T + F
    vl = w.v_leader()  # (n, F): v_l at T .. T + F - 1
    dvl = true[:, :, 1] + true[:, :, 2] - vl  # v_l(T + f) - v_l(T + f - 1)
    print(f"{len(w)} windows; RMS leader speed change per step {np.sqrt(np.mean(dvl**2)):.3f} m/s")
    for name in models:
        model, card = load_torch_model(name)
        r = predict_physical(model, Normalizer.from_dict(card["normalization"]), w)[:, :, 1] - true[:, :, 1]
        cells = []
        for f in STEPS:
            slope = np.polyfit(dvl[:, f], r[:, f], 1)[0]
            corr = np.corrcoef(dvl[:, f], r[:, f])[0, 1]
            cells.append(
                f"{(f + 1) * 0.12:.1f} s: RMSE {np.sqrt(np.mean(r[:, f] ** 2)):.3f} slope {slope:+.2f} corr {corr:+.2f}"
            )
        print(f"{card['name']}: " + "; ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
