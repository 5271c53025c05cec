"""The function every sweep worker runs: one scenario, one process at a time.

libsumo holds one simulation per process (a second ``start`` silently replaces the
first), so a module-level lock makes sure that even a worker with several threads (a
Dask worker started with ``--nthreads 4``) runs its sweep tasks one after another.

A run that is in progress when the sweep is stopped (SIGTERM, Ctrl-C) is written as
partial, whatever the run itself made of the signal (:func:`execute_task`), so a
resumed sweep redoes it instead of caching it.
"""

from __future__ import annotations

import copy
import os
import signal
import threading
from pathlib import Path
from typing import Any

from koopsumo.procs import die_with_parent, watch_parent
from koopsumo.sweeps.results import make_row, mark_partial, one_line, read_metrics
from koopsumo.sweeps.spec import RunTask, scenario_hash
from koopsumo.writes import MANIFEST, read_manifest, record, remove_owned

_SUMO_LOCK = threading.Lock()
#: set by the sweep process when interrupted: queued tasks then return at once
_STOP: Any = None
#: shared byte array: the worker sets ``[task.index] = 1`` when it starts a task
_STARTED: Any = None
INTERRUPTED = "interrupted: the sweep was stopped during this run"
FILES_CHANGED = (
    "a file or folder this run names (model, trace) changed after the sweep started; "
    "run the sweep again to use the new contents"
)


def _stopped() -> bool:
    return _STOP is not None and _STOP.is_set()


def execute_task(task: RunTask) -> dict[str, Any]:
    """Run one task and return its table row; every failure becomes a ``failed`` row."""
    from koopsumo.config import scenario_from_dict
    from koopsumo.runtime import run_scenario

    with _SUMO_LOCK:
        if _stopped():
            return make_row(task, "not_run", error="sweep interrupted before this run")
        if _STARTED is not None:
            _STARTED[task.index] = 1
        try:
            sc = scenario_from_dict(copy.deepcopy(task.data), base_dir=task.base_dir)
            if scenario_hash(sc, task.base_dir) != task.run_hash:
                return make_row(task, "failed", error=FILES_CHANGED)
            clear_incomplete(Path(task.out_dir))
            metrics = run_scenario(sc, Path(task.out_dir), progress=False)
            changed = scenario_hash(sc, task.base_dir) != task.run_hash
        except Exception as exc:  # any failure of one run is recorded, the sweep goes on
            return make_row(task, "failed", error=one_line(exc))
        if changed:  # a file it names (a model) changed while it ran: not this run's result
            mark_partial(Path(task.out_dir), FILES_CHANGED)
            return make_row(task, "failed", error=FILES_CHANGED, run_dir=Path(task.out_dir))
        if _stopped():  # the sweep was stopped while this ran: never a complete run
            metrics = mark_partial(Path(task.out_dir), INTERRUPTED) or metrics
    return make_row(task, "ok", metrics, Path(task.out_dir))


def clear_incomplete(run_dir: Path) -> None:
    """Remove koopsumo's files from this task's own run folder when it holds no complete
    run (partial, or a metrics.json that is missing or damaged), so the run can write
    there again; a complete run is left for the run to replace (``--rerun``). A folder
    without koopsumo's manifest is never touched (the run then refuses it, one line)."""
    if not run_dir.is_dir() or read_manifest(run_dir) is None:
        return
    m = read_metrics(run_dir)
    if m is not None and m.get("partial") is False:
        return
    if m is None and "metrics.json" in (read_manifest(run_dir) or {}):
        (run_dir / "metrics.json").unlink(missing_ok=True)  # koopsumo's, damaged (truncated, not JSON)
    remove_owned(run_dir)
    (run_dir / MANIFEST).unlink(missing_ok=True)
    try:
        run_dir.rmdir()
    except OSError:  # the user's own files are in it: the run writes beside them
        record(run_dir, [])


#: thread-pool variables set to 1 in each worker unless already set: one run per core,
#: and torch's or BLAS's own threads on top oversubscribe the cores (measured: AdapKoopPC
#: encoding at 50 vehicles, 2 busy cores, 1055 ms per step with torch's default threads
#: against 118 ms with one thread)
THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")


def init_local_worker(stop: Any = None, started: Any = None, parent_pid: int | None = None) -> None:
    """ProcessPoolExecutor initializer: one thread per run, die with the parent, leave
    Ctrl-C to it.

    The thread variables (:data:`THREAD_VARS`) are set before the run imports torch;
    numpy is already loaded, so its BLAS pool keeps its size (the runs barely use BLAS).

    ``stop`` is a multiprocessing Event the sweep process sets when interrupted, so that
    runs already queued to this worker are not started, and a run in progress is
    written as partial. ``started`` is the shared array of started tasks
    (:data:`_STARTED`).

    The worker dies with the sweep process, even when that is killed by SIGKILL:
    SIGKILL from the kernel (``PR_SET_PDEATHSIG``, Linux) and a thread that watches
    ``parent_pid`` (:mod:`koopsumo.procs`). Its run in progress then leaves only its
    staging folder, never a run folder that looks complete. SIGINT is ignored because
    the parent decides what an interrupt means (it terminates the workers itself).
    """
    global _STOP, _STARTED
    _STOP, _STARTED = stop, started
    for var in THREAD_VARS:
        os.environ.setdefault(var, "1")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(signal.SIGKILL)
    if parent_pid is not None:
        watch_parent(parent_pid)
