"""A randomly initialised AdapKoopnet export for interface integration only.

``python -m koopsumo.models.devmodel [out_dir]`` writes ``trained_models/_dev_random``:
the exact export format and dims of a trained AdapKoopnet (d = 128, P = 31), with
plausible normalisation constants but untrained weights, so predictions mean nothing.
"""

from __future__ import annotations

import sys

import numpy as np
import torch

from koopsumo.data.windows import Normalizer
from koopsumo.models.export import save_model
from koopsumo.models.koopnet import build_model
from koopsumo.models.spec import VARIANTS


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    out = args[0] if args else "trained_models/_dev_random"
    torch.manual_seed(0)
    norm = Normalizer(
        np.array([20.0, 30.0, 0.0, 0.0, 4.6]), np.array([8.0, 15.0, 1.0, 0.5, 1.0]), np.array([15.0, 8.0, 1.0]), 8.0
    )
    model = build_model(VARIANTS["AdapKoopnet"]).eval()
    card = {
        "variant": "AdapKoopnet",
        "normalization": norm.to_dict(),
        "training_data": "NONE: randomly initialised weights, for interface integration only",
        "test_metrics": {},
        "command": "python -m koopsumo.models.devmodel " + out,
    }
    save_model(model, out, card)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
