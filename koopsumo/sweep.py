"""``python -m koopsumo.sweep sweep.yaml [--workers N] [--engine local|dask] [--scheduler ADDR] [--out DIR]``

A sweep is a base scenario and a grid (and/or explicit cases) over any scenario keys,
given as dotted paths (``vehicles.penetration``, ``controller.params.communication``,
``head.omega``, ``seed`` ...); the YAML format is in :mod:`koopsumo.sweeps.spec`.

- Every run's scenario is validated before the first run starts; a bad sweep prints
  one line and exits with status 2, nothing written.
- Runs go in parallel, one simulation per worker process (libsumo holds one simulation
  per process): local ``spawn`` processes by default, or a Dask cluster
  (``--engine dask``; a LocalCluster unless ``--scheduler`` names one; extra
  ``koopsumo[cluster]``). Dask because it is pure Python and pip-installable, runs
  plain functions on worker processes, connects to existing clusters (SSH, Slurm via
  dask-jobqueue, Kubernetes) and gives a LocalCluster for CI; Ray would do it with a
  much heavier runtime. Details in :mod:`koopsumo.sweeps.engines`.
- Resumable: each run has a folder named from its parameters plus a hash of its
  scenario; a run whose metrics.json says ``partial: false`` is not run again, so a
  killed sweep started again continues where it stopped.
- One table, ``<out>/results.csv`` and ``results.parquet`` (written atomically after
  every finished run), with every run's parameters and metrics; a failed run is a row
  with its one-line error, and the other runs go on.

Exit status: 0 all runs ok, 1 some failed (or the table could not be written: disk full),
2 bad input, 128 + the signal's number when stopped (130 Ctrl-C, 143 SIGTERM, 129 SIGHUP).
"""

from __future__ import annotations

import os

# One BLAS / OpenMP thread per process, unless the user chose otherwise: the per-step
# encoder and QP are small, extra threads only contend (measured: 8 ms vs 594 ms encode
# under load), and sweeps run one process per core. Set before numpy / torch import.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import json
import signal
import sys
import time
from pathlib import Path
from typing import Any

import pandas as pd
from tqdm import tqdm

from koopsumo.errors import ConfigError, KoopsumoError
from koopsumo.sweeps.results import (
    TableWriteError,
    find_complete,
    load_parquet_engine,
    make_row,
    read_metrics,
    results_frame,
    write_table,
)
from koopsumo.sweeps.spec import RunTask, Sweep, expand_sweep, load_sweep, load_sweep_file
from koopsumo.writes import check_folder, clashes, owned, read_manifest, record

__all__ = ["expand_sweep", "load_sweep", "main", "run_sweep"]


class SweepInterrupted(KeyboardInterrupt):
    """Raised (from SIGTERM, SIGHUP or Ctrl-C) after the table of finished runs is
    written; ``signum`` is the signal (SIGINT for Ctrl-C)."""

    def __init__(self, msg: str = "interrupted", signum: int = signal.SIGINT) -> None:
        super().__init__(msg)
        self.signum = int(signum)


#: the signal that stopped the sweep (the exit status is 128 + its number)
_STOPPED_BY: list[int] = []


def _raise_interrupt(signum: int, frame: Any) -> None:
    _STOPPED_BY.append(signum)
    raise SweepInterrupted(f"signal {signum}", signum)


def _cached_rows(sweep: Sweep, rerun: bool) -> tuple[dict[int, dict[str, Any]], list[RunTask]]:
    """The rows of the tasks found complete on disk (none with ``rerun``), and the tasks to run."""
    rows: dict[int, dict[str, Any]] = {}
    todo = []
    for task in sweep.tasks:
        found = None if rerun else find_complete(sweep.runs_dir, task)
        if found is None:
            todo.append(task)
        else:
            rows[task.index] = make_row(task, "cached", read_metrics(found), found)
    return rows, todo


def _rows_left(sweep: Sweep, rows: dict[int, dict[str, Any]]) -> None:
    """After an interrupt: a row for every task without one (``ok`` when its run finished
    after its row was last seen, else ``not_run``)."""
    for task in sweep.tasks:
        if task.index not in rows:
            found = find_complete(sweep.runs_dir, task)
            rows[task.index] = (
                make_row(task, "ok", read_metrics(found), found)
                if found
                else make_row(task, "not_run", error="sweep interrupted before this run")
            )


def run_sweep(sweep: Sweep, progress: bool | None = None, rerun: bool = False, overwrite: bool = False) -> pd.DataFrame:
    """Run every task of ``sweep`` not already complete on disk; return the results table.

    The table (rows in grid order) is rewritten atomically after each finished run, and
    once more, with ``not_run`` rows, when the sweep is interrupted.
    """
    from koopsumo.sweeps.engines import run_dask, run_local

    _make_folders(sweep, overwrite)
    rows, todo = _cached_rows(sweep, rerun)
    bar = tqdm(
        total=len(sweep.tasks),
        initial=len(rows),
        desc=f"sweep {sweep.name}",
        unit="run",
        disable=(not progress) if progress is not None else None,
    )
    n_failed = 0

    def on_row(row: dict[str, Any]) -> None:
        nonlocal n_failed
        idx = next(t.index for t in sweep.tasks if t.run_id == row["run_id"])
        rows[idx] = row
        n_failed += row["status"] == "failed"
        bar.update(1)
        bar.set_postfix(failed=n_failed)
        write_table(_table(sweep, rows), sweep.out)

    load_parquet_engine()  # not imported for the first time inside a stop signal
    _STOPPED_BY.clear()
    old = signal.signal(signal.SIGTERM, _raise_interrupt) if _main_thread() else None
    old_hup = signal.signal(signal.SIGHUP, _raise_interrupt) if _main_thread() else None
    old_int = signal.getsignal(signal.SIGINT)
    t0 = time.perf_counter()
    try:
        if sweep.engine == "dask":
            run_dask(todo, sweep.workers, on_row, sweep.scheduler)
        else:
            run_local(todo, sweep.workers, on_row)
    except KeyboardInterrupt:
        _rows_left(sweep, rows)
        write_table(_table(sweep, rows), sweep.out)
        raise SweepInterrupted("interrupted", _STOPPED_BY[0] if _STOPPED_BY else signal.SIGINT) from None
    finally:
        bar.close()
        if old is not None:  # the engines ignore both signals while they clean up
            signal.signal(signal.SIGTERM, old)
            signal.signal(signal.SIGHUP, old_hup)
            signal.signal(signal.SIGINT, old_int)
    df = _table(sweep, rows)
    write_table(df, sweep.out)
    df.attrs["wall_s"] = time.perf_counter() - t0
    return df


#: the files a sweep writes into its results folder
SWEEP_FILES = ("results.csv", "results.parquet", "sweep.json")


def check_sweep_folders(sweep: Sweep, overwrite: bool = False) -> None:
    """The write rule (:mod:`koopsumo.writes`) for the results folder and the runs folder:
    each new, empty or koopsumo's. The same sweep's folder is resumed; another sweep's
    table is replaced only with ``overwrite``. ConfigError, nothing written, else."""
    same = _sweep_name(sweep.out) in (None, sweep.name)
    check_folder(sweep.out, overwrite, "sweep out", resume=same)
    bad = clashes(sweep.out, SWEEP_FILES) if sweep.out.is_dir() else []
    if bad:
        raise ConfigError(
            f"sweep out: {str(sweep.out / bad[0])!r} was not written by koopsumo; nothing was "
            "changed; allowed: move it away, or another out"
        )
    check_folder(sweep.runs_dir, True, "sweep runs_dir", resume=True)


def _sweep_name(out: Path) -> str | None:
    try:
        return str(json.loads((out / "sweep.json").read_text())["name"]) if owned(out, "sweep.json") else None
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _make_folders(sweep: Sweep, overwrite: bool = False) -> None:
    """Check (:func:`check_sweep_folders`) and create the results and run folders and
    write sweep.json; ConfigError (nothing else written) when a folder cannot be made
    there (under a file, read-only, full)."""
    check_sweep_folders(sweep, overwrite)
    for key, folder in (("out", sweep.out), ("runs_dir", sweep.runs_dir)):
        try:
            folder.mkdir(parents=True, exist_ok=True)
            if read_manifest(folder) is None:
                record(folder, [])
        except OSError as exc:
            raise ConfigError(
                f"sweep {key}: cannot create {str(folder)!r} ({exc.strerror or exc}); allowed: a folder you can write"
            ) from None
    try:
        _write_spec(sweep)
    except OSError as exc:
        raise ConfigError(
            f"sweep out: cannot write into {str(sweep.out)!r} ({exc.strerror or exc}); allowed: a folder you can write"
        ) from None


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _table(sweep: Sweep, rows: dict[int, dict[str, Any]]) -> pd.DataFrame:
    return results_frame([rows[i] for i in sorted(rows)])


def _write_spec(sweep: Sweep) -> None:
    """``sweep.json``: the spec and every run's id and parameters (for reproduction)."""
    from koopsumo.runtime.outputs import atomic_write_text

    doc = {
        "name": sweep.name,
        "spec": sweep.spec,
        "runs_dir": str(sweep.runs_dir),
        "runs": [{"index": t.index, "run_id": t.run_id, "params": t.params} for t in sweep.tasks],
    }
    atomic_write_text(sweep.out / "sweep.json", json.dumps(doc, indent=1, default=str))
    record(sweep.out, ["sweep.json"])


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m koopsumo.sweep", description=__doc__.splitlines()[0])
    p.add_argument("sweep", help="sweep YAML file")
    p.add_argument("--workers", type=int, help="parallel runs (default: the YAML's workers, else CPU cores)")
    p.add_argument("--engine", choices=["local", "dask"], help="local processes (default) or a Dask cluster")
    p.add_argument("--scheduler", help="Dask scheduler address (default with --engine dask: a LocalCluster)")
    p.add_argument("--out", help="results folder (default: the YAML's out, else results/sweeps/<name>)")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="extra fixed scenario key for every run, e.g. --set duration=30",
    )
    p.add_argument("--rerun", action="store_true", help="run every point again, even if complete on disk")
    p.add_argument(
        "--overwrite",
        action="store_true",
        help="replace another sweep's table in --out (only koopsumo's files; the same sweep resumes)",
    )
    p.add_argument("--dry-run", action="store_true", help="validate and list the runs, run nothing")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from koopsumo.config import parse_override

    try:
        if args.workers is not None and args.workers < 1:
            raise KoopsumoError(f"--workers: {args.workers} is not allowed; allowed: 1 or more")
        raw, folder = load_sweep_file(args.sweep)
        if args.overrides:
            given = raw.get("set")
            fixed: dict[str, Any] = given if isinstance(given, dict) else {}
            for item in args.overrides:
                parts, value = parse_override(item)
                fixed[".".join(parts)] = value
            raw["set"] = fixed
        sweep = expand_sweep(
            raw, folder, out=args.out, workers=args.workers, engine=args.engine, scheduler=args.scheduler
        )
        check_sweep_folders(sweep, args.overwrite)
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if args.dry_run:
        for t in sweep.tasks:
            print(f"{t.index:4d}  {t.run_id}")
        print(f"{len(sweep.tasks)} runs valid; runs in {sweep.runs_dir}")
        return 0
    try:
        df = run_sweep(sweep, progress=False if args.quiet else None, rerun=args.rerun, overwrite=args.overwrite)
    except SweepInterrupted as exc:
        print(f"interrupted; finished runs kept, table in {sweep.out}; run the same command to resume", file=sys.stderr)
        return 128 + exc.signum
    except TableWriteError as exc:  # disk full mid-sweep: the workers were stopped
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    counts = df["status"].value_counts().to_dict()
    if not args.quiet:
        print(
            f"sweep {sweep.name}: {len(df)} runs ({', '.join(f'{v} {k}' for k, v in counts.items())}); "
            f"table {sweep.out / 'results.csv'}"
        )
        for _, r in df[df["status"] == "failed"].iterrows():
            print(f"  failed {r['run_id']}: {r['error']}", file=sys.stderr)
    return 1 if counts.get("failed") else 0


if __name__ == "__main__":
    sys.exit(main())
