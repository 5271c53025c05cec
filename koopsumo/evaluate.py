"""``python -m koopsumo.evaluate --data TYPE:PATH [--models DIR ...] [--split test] --out DIR``.

Paper Table 2 (velocity and gap RMSE at 0.6 / 1.2 / 1.8 s and the 15-step average)
for every model on the same windows, plus constant-speed and calibrated-IDM rows.
TYPE is sumo / events (events parquet), highd (folder) or field (CSV, folder; several
paths separated by commas). Errors: one line, exit status 2.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from koopsumo.errors import KoopsumoError


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.evaluate", description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="TYPE:PATH, e.g. sumo:cache/sumo_events.parquet")
    ap.add_argument("--models", nargs="*", help="model folders (default: all in --models-dir)")
    ap.add_argument("--models-dir", default="trained_models")
    ap.add_argument("--split", default="test", choices=["test", "val", "all"])
    ap.add_argument("--split-seed", type=int, default=0)
    ap.add_argument("--stride", type=int, default=6, help="steps between window starts")
    ap.add_argument("--max-windows", type=int, default=8000)
    ap.add_argument("--calib-windows", type=int, default=4000, help="training windows for the IDM fit")
    ap.add_argument("--out", required=True, help="output folder (table2.csv, per_step.csv, plots)")
    ap.add_argument("--no-plots", action="store_true")
    args = ap.parse_args(argv)
    try:
        import torch

        from koopsumo.models.evaluation import evaluate, find_models, format_table

        torch.set_num_threads(1)  # see TrainConfig.threads
        if ":" not in args.data:
            raise KoopsumoError(f"--data {args.data!r}: expected TYPE:PATH with TYPE sumo, events, highd or field")
        kind, raw = args.data.split(":", 1)
        paths = raw.split(",")
        path = paths[0] if len(paths) == 1 else paths
        models = [Path(m) for m in args.models] if args.models else find_models(args.models_dir)
        table = evaluate(models, kind, path, args.out, split=args.split, split_seed=args.split_seed,
                         stride=args.stride, max_windows=args.max_windows,
                         calib_windows=args.calib_windows, plots=not args.no_plots)
        print(format_table(table))
        print(f"wrote {args.out}/table2.csv")
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
