"""Markdown rows of the horizon table (docs/RESULTS.md, "Predictions over the horizon").

    python experiments/horizon_table.py OUT_DIR [OUT_DIR ...] [--models NAME ...]

OUT_DIR: a ``koopsumo evaluate`` output folder (table2.csv, eval.json). Prints, per folder,
the windows that reach each horizon and one row per model: speed RMSE at every horizon,
then gap RMSE at every horizon.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

DEFAULT = ("AdapKoopnet-K3", "MLP-wide", "LSTM-wide", "IDM (calibrated)", "Constant speed")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--models", nargs="+", default=list(DEFAULT))
    args = ap.parse_args(argv)
    for d in map(Path, args.dirs):
        table = pd.read_csv(d / "table2.csv", index_col=0)
        hz = json.loads((d / "eval.json").read_text())["report"]["horizons"]
        labels = list(hz)
        print(f"\n{d}: windows per horizon " + ", ".join(f"{k} {v['windows']}" for k, v in hz.items()))
        print(
            "| model | " + " | ".join(f"v {k}" for k in labels) + " | " + " | ".join(f"gap {k}" for k in labels) + " |"
        )
        print("|---" * (1 + 2 * len(labels)) + "|")
        for m in args.models:
            if m in table.index:
                r = table.loc[m]
                cells = [f"{r[f'v_{k}']:.3f}" for k in labels] + [f"{r[f'h_{k}']:.3f}" for k in labels]
                print(f"| {m} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
