"""The function every sweep worker runs: one scenario, one process at a time.

libsumo holds one simulation per process (a second ``start`` silently replaces the
first), so a module-level lock makes sure that even a worker with several threads (a
Dask worker started with ``--nthreads 4``) runs its sweep tasks one after another.
"""
from __future__ import annotations

import copy
import ctypes
import os
import signal
import sys
import threading
from pathlib import Path
from typing import Any

from koopsumo.sweeps.results import make_row, one_line
from koopsumo.sweeps.spec import RunTask

_SUMO_LOCK = threading.Lock()
#: set by the sweep process when interrupted: queued tasks then return at once
_STOP: Any = None


def execute_task(task: RunTask) -> dict[str, Any]:
    """Run one task and return its table row; every failure becomes a ``failed`` row."""
    from koopsumo.config import scenario_from_dict
    from koopsumo.runtime import run_scenario

    with _SUMO_LOCK:
        if _STOP is not None and _STOP.is_set():
            return make_row(task, "not_run", error="sweep interrupted before this run")
        try:
            sc = scenario_from_dict(copy.deepcopy(task.data), base_dir=task.base_dir)
            metrics = run_scenario(sc, Path(task.out_dir), progress=False)
        except Exception as exc:  # any failure of one run is recorded, the sweep goes on
            return make_row(task, "failed", error=one_line(exc))
    return make_row(task, "ok", metrics, Path(task.out_dir))


#: thread-pool variables set to 1 in each worker unless already set: one run per core,
#: and torch's or BLAS's own threads on top oversubscribe the cores (measured: AdapKoopPC
#: encoding at 50 vehicles, 2 busy cores, 1055 ms per step with torch's default threads
#: against 118 ms with one thread)
THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")


def init_local_worker(stop: Any = None) -> None:
    """ProcessPoolExecutor initializer: one thread per run, die with the parent (Linux),
    leave Ctrl-C to it.

    The thread variables (:data:`THREAD_VARS`) are set before the run imports torch;
    numpy is already loaded, so its BLAS pool keeps its size (the runs barely use BLAS).

    ``stop`` is a multiprocessing Event the sweep process sets when interrupted, so that
    runs already queued to this worker are not started.

    With ``PR_SET_PDEATHSIG`` the kernel sends SIGTERM to the worker when the sweep
    process dies, even by SIGKILL; the runner turns SIGTERM into a run marked partial,
    so no orphan keeps writing into a run folder that a resumed sweep wants to redo.
    SIGINT is ignored because the parent decides what an interrupt means (it terminates
    the workers itself).
    """
    global _STOP
    _STOP = stop
    for var in THREAD_VARS:
        os.environ.setdefault(var, "1")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGTERM), 0, 0, 0)  # PR_SET_PDEATHSIG = 1
        except (OSError, AttributeError):
            pass  # no prctl: workers finish their current run after the parent dies
