"""Execution engines: local worker processes, or a Dask distributed cluster.

Both call :func:`koopsumo.sweeps.worker.execute_task` once per run and hand each row
to ``on_row`` in the calling process as soon as it arrives (completion order).

Why Dask for clusters: it is pure Python and pip-installable (``koopsumo[cluster]``),
runs plain functions on worker processes with no actor model or object store to set
up, connects to an existing scheduler (``dask scheduler`` + ``dask worker`` on SSH
hosts, Slurm/PBS via dask-jobqueue, Kubernetes) by address, and gives a
``LocalCluster`` that CI can start on one machine. Ray would do the job too but is a
much heavier dependency (its own runtime, object store, dashboard processes) for what
is an embarrassingly parallel map. Nothing here re-implements distribution.

Threads: local workers set ``OMP_NUM_THREADS`` (and MKL/OpenBLAS) to 1 unless set
(:func:`koopsumo.sweeps.worker.init_local_worker`); Dask's nanny does the same for its
workers by default (``distributed.nanny.pre-spawn-environ``).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import threading
import time
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from multiprocessing.connection import wait as wait_sentinels
from pathlib import Path
from typing import Any

from koopsumo.errors import KoopsumoError
from koopsumo.sweeps.results import make_row, mark_partial, one_line
from koopsumo.sweeps.spec import RunTask
from koopsumo.sweeps.worker import execute_task, init_local_worker

RowCallback = Callable[[dict[str, Any]], None]


#: a task whose worker process died this many times (killed, crashed) is a failed run
MAX_WORKER_DEATHS = 2
#: seconds a worker has to end after SIGTERM before it gets SIGKILL
TERM_GRACE_S = 10.0


def run_local(tasks: list[RunTask], workers: int, on_row: RowCallback) -> None:
    """Run tasks in ``workers`` spawned processes (one simulation per process at a time).

    A worker process that dies (killed, crashed) breaks the pool: its task and the
    tasks that were running beside it are marked not complete on disk and run again
    in a fresh pool, a task at most :data:`MAX_WORKER_DEATHS` times, then it is a
    ``failed`` row; tasks that had not started are simply run again.

    On KeyboardInterrupt (or SIGTERM turned into one by the caller) pending runs are
    cancelled and running workers get SIGTERM (SIGKILL after :data:`TERM_GRACE_S`);
    their runs are written as partial; the exception then propagates.
    """
    if not tasks:
        return
    ctx = mp.get_context("spawn")  # fork after importing libsumo/torch is unsafe
    stop = ctx.Event()
    started = ctx.Array("b", max(t.index for t in tasks) + 1, lock=False)
    deaths: dict[int, int] = {}
    todo, stalls = list(tasks), 0
    while todo:
        left = _pool_round(ctx, stop, started, todo, workers, on_row, deaths)
        stalls = stalls + 1 if len(left) == len(todo) and not any(started[t.index] for t in left) else 0
        if stalls >= MAX_WORKER_DEATHS:  # workers die before they start anything
            for t in left:
                on_row(make_row(t, "failed", error="worker process died before starting the run"))
            return
        for t in left:
            started[t.index] = 0
        todo = left


def _pool_round(
    ctx: Any, stop: Any, started: Any, todo: list[RunTask], workers: int, on_row: RowCallback, deaths: dict[int, int]
) -> list[RunTask]:
    """One process pool over ``todo``; returns the tasks to run again (a worker died)."""
    pool = ProcessPoolExecutor(
        max_workers=max(1, min(workers, len(todo))),
        mp_context=ctx,
        initializer=init_local_worker,
        initargs=(stop, started, os.getpid()),
    )
    retry: list[RunTask] = []
    try:
        futures = {pool.submit(execute_task, t): t for t in todo}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                task = futures[fut]
                row = _row_of(fut, task, started, deaths)
                if row is None:
                    retry.append(task)
                else:
                    on_row(row)
    except BaseException:
        _ignore_signals()
        stop.set()
        procs = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        _terminate(procs)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    return sorted(retry, key=lambda t: t.index)


def _row_of(fut: Future, task: RunTask, started: Any, deaths: dict[int, int]) -> dict[str, Any] | None:
    """The task's row, or None when its worker died and it is to run again."""
    try:
        return fut.result()
    except BrokenProcessPool as exc:
        if not started[task.index]:
            return None  # never started: run it in the next pool
        # it ran when a worker died: whatever its folder holds is not a complete run
        mark_partial(Path(task.out_dir), "interrupted: a worker process of the sweep died during this run")
        deaths[task.index] = deaths.get(task.index, 0) + 1
        if deaths[task.index] >= MAX_WORKER_DEATHS:
            return make_row(task, "failed", error=f"worker process died {deaths[task.index]} times ({one_line(exc)})")
        return None
    except Exception as exc:  # e.g. a result that failed to unpickle
        return make_row(task, "failed", error=one_line(exc))


def _ignore_signals() -> None:
    """While the sweep cleans up after an interrupt, a second Ctrl-C or SIGTERM must
    not cut the cleanup short (the caller restores its handlers)."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)


def _terminate(procs: list[Any], grace_s: float = TERM_GRACE_S) -> None:
    """SIGTERM the worker processes (taken from the pool's private ``_processes``, stable
    since Python 3.8; without it the workers still die with the parent), then SIGKILL
    those still alive after ``grace_s``. Waits on the process sentinels only (the pool's
    own thread reaps the processes)."""
    live: dict[Any, Any] = {}
    for proc in procs:
        try:
            live[proc.sentinel] = proc
        except ValueError:  # already closed
            pass
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for proc in live.values():
            try:
                os.kill(proc.pid, sig)
            except (ProcessLookupError, TypeError):
                pass
        deadline = time.monotonic() + grace_s
        while live and time.monotonic() < deadline:
            for sentinel in wait_sentinels(list(live), timeout=deadline - time.monotonic()):
                live.pop(sentinel, None)
        if not live:
            return


def run_dask(tasks: list[RunTask], workers: int, on_row: RowCallback, scheduler: str | None = None) -> None:
    """Run tasks on a Dask cluster: ``scheduler`` address, or a LocalCluster of
    ``workers`` processes with one thread each. With a remote scheduler every worker must
    see the run folders at the same absolute path (a shared file system)."""
    if not tasks:
        return
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise KoopsumoError(
            "--engine dask: dask.distributed is not installed; "
            "allowed: pip install 'koopsumo[cluster]', or --engine local"
        ) from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise KoopsumoError(
                f"--scheduler: cannot connect to {scheduler!r} ({one_line(exc)}); "
                "allowed: the address a running dask scheduler prints"
            ) from None
    else:
        cluster = LocalCluster(
            n_workers=max(1, min(workers, len(tasks))),
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=40,
        )
        client = Client(cluster)
    futures = []
    try:
        futures = [client.submit(execute_task, t, key=f"koopsumo-{t.run_hash}-{t.index}", pure=False) for t in tasks]
        by_key = {f.key: t for f, t in zip(futures, tasks, strict=False)}
        for fut in as_completed(futures):
            task = by_key[fut.key]
            try:
                row = fut.result()
            except Exception as exc:  # KilledWorker, lost connection, unpickling
                row = make_row(task, "failed", error=one_line(exc))
            on_row(row)
    except BaseException:
        client.cancel(futures, force=True)
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
