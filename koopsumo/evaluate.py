"""``python -m koopsumo.evaluate --data TYPE:PATH [--models DIR ...] [--horizons S ...] --out DIR``.

Paper Table 2 (velocity and gap RMSE at each horizon, default 0.6 / 1.2 / 1.8 / 3.6 / 6.0 s
plus the horizon of adapkooppc's default settings, and the 15-step average) for every
model on the same windows, plus constant-speed and calibrated-IDM rows. Past the
networks' 15 steps (1.8 s) each model rolls on (:mod:`koopsumo.models.horizon`) and a
column counts the windows whose piece is measured that far ahead.
TYPE is sumo / events (events parquet), highd (folder) or field (CSV, folder; several
paths separated by commas). Prints how many rows, pieces and windows were kept and
dropped and why. The output folder follows koopsumo's write rule (:mod:`koopsumo.writes`:
new, empty, or an earlier evaluation with ``--overwrite``; written whole at the end).
Defaults: stride 2 (as the project's field evaluation), every window
of the split (``--max-windows N`` takes a seeded random subset and says so). Errors:
one line, exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from koopsumo.errors import KoopsumoError, exit_on_bad_input

#: options of the online protocol, removed with the online adaptation (refused with a line that says so)
REMOVED_FLAGS = ("--online", "--online-persistence")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.evaluate", description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True, help="TYPE:PATH, e.g. sumo:cache/sumo_events.parquet")
    ap.add_argument("--models", nargs="*", help="model folders (default: all in --models-dir)")
    ap.add_argument("--models-dir", default="trained_models")
    ap.add_argument("--split", default="test", choices=["test", "val", "all"])
    ap.add_argument("--split-seed", type=int, default=0)
    ap.add_argument("--stride", type=int, default=2, help="steps between window starts (default 2)")
    ap.add_argument(
        "--max-windows",
        type=int,
        default=None,
        help="evaluate a seeded random subset of at most this many windows (default: all)",
    )
    ap.add_argument(
        "--max-events",
        type=int,
        default=None,
        help="evaluate only a seeded random subset of this many pieces of the split (default: all)",
    )
    ap.add_argument("--calib-windows", type=int, default=4000, help="training windows for the IDM fit")
    ap.add_argument(
        "--calibrate-on",
        default=None,
        metavar="TYPE:PATH",
        help="also an IDM calibrated on this other data set's training split (transfer row)",
    )
    ap.add_argument(
        "--horizons",
        nargs="+",
        type=float,
        default=None,
        metavar="S",
        help="prediction horizons [s], whole steps of 0.12 s (default 0.6 1.2 1.8 3.6 6.0); "
        "the horizon of adapkooppc's default settings is always added",
    )
    ap.add_argument("--out", required=True, help="output folder (table2.csv, per_step.csv, plots)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument(
        "--overwrite",
        action="store_true",
        help="replace koopsumo's earlier evaluation in --out (only its files; yours are kept)",
    )
    return ap


@exit_on_bad_input
def main(argv: list[str] | None = None) -> int:
    ap = _parser()
    _refuse_removed(sys.argv[1:] if argv is None else argv)
    args = ap.parse_args(argv)
    import torch

    from koopsumo.models.evaluation import check_eval_args, evaluate, find_models, format_table
    from koopsumo.runtime.outputs import check_out_dir, create_stage, discard_stage, move_into_place

    check_eval_args(args.split, args.split_seed, args.stride, args.max_windows, args.calib_windows, args.max_events)
    torch.set_num_threads(1)  # see TrainConfig.threads
    kind, path = _data_arg("--data", args.data)
    calib = _data_arg("--calibrate-on", args.calibrate_on) if args.calibrate_on else None
    ctrl = controller_horizon()
    horizons = _horizons(args.horizons, ctrl)
    models = [Path(m) for m in args.models] if args.models else find_models(args.models_dir)
    check_out_dir(Path(args.out), args.overwrite)  # the write rule, koopsumo.writes
    stage = create_stage(Path(args.out))
    try:
        table = evaluate(
            models,
            kind,
            path,
            stage,
            split=args.split,
            split_seed=args.split_seed,
            stride=args.stride,
            max_windows=args.max_windows,
            calib_windows=args.calib_windows,
            plots=not args.no_plots,
            calibrate_on=calib,
            echo=print,
            max_events=args.max_events,
            horizons=horizons,
            controller_horizon=ctrl,
            progress=sys.stderr.isatty(),
        )
        move_into_place(stage, Path(args.out))
    except BaseException:
        discard_stage(stage)
        raise
    print(format_table(table))
    print(f"wrote {args.out}/table2.csv")
    return 0


def controller_horizon() -> float:
    """The prediction horizon of adapkooppc's default settings [s]: N_P steps x dt, read now
    (never a copy), so the evaluator follows the controller when its default changes."""
    from koopsumo import DT
    from koopsumo.control.adapkooppc.settings import AdapKoopPCSettings

    return AdapKoopPCSettings().horizon * DT


def _horizons(given: list[float] | None, ctrl: float) -> list[float]:
    """The horizons asked for (or the defaults), with the controller's added if missing."""
    from koopsumo import DT
    from koopsumo.models.horizon import DEFAULT_HORIZONS, horizon_steps

    out = list(DEFAULT_HORIZONS if given is None else given)
    steps = horizon_steps(out)  # one-line error for a bad value before anything runs
    if round(ctrl / DT) not in steps:
        out.append(ctrl)
    return out


def _refuse_removed(argv: list[str]) -> None:
    for flag in REMOVED_FLAGS:
        if any(a == flag or a.startswith(flag + "=") for a in argv):
            raise KoopsumoError(
                f"{flag}: removed (online adaptation made every model's predictions worse in every "
                "setting measured; CHANGELOG, docs/RESULTS.md); allowed: leave it out"
            )


def _data_arg(flag: str, value: str) -> tuple[str, str | list[str]]:
    from koopsumo.data.sources import SOURCES

    kind, sep, raw = value.partition(":")
    if not sep or kind not in SOURCES or not raw:
        raise KoopsumoError(f"{flag} {value!r}: expected TYPE:PATH with TYPE one of {', '.join(SOURCES)}")
    paths = raw.split(",")
    return kind, paths[0] if len(paths) == 1 else paths


if __name__ == "__main__":
    sys.exit(main())
