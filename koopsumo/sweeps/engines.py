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
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Callable

from koopsumo.errors import KoopsumoError
from koopsumo.sweeps.results import make_row, one_line
from koopsumo.sweeps.spec import RunTask
from koopsumo.sweeps.worker import execute_task, init_local_worker

RowCallback = Callable[[dict[str, Any]], None]


def run_local(tasks: list[RunTask], workers: int, on_row: RowCallback) -> None:
    """Run tasks in ``workers`` spawned processes (one simulation per process at a time).

    On KeyboardInterrupt (or SIGTERM turned into one by the caller) pending runs are
    cancelled and running workers get SIGTERM, which the runner turns into a run
    marked partial; the exception then propagates.
    """
    if not tasks:
        return
    ctx = mp.get_context("spawn")  # fork after importing libsumo/torch is unsafe
    stop = ctx.Event()
    pool = ProcessPoolExecutor(max_workers=max(1, min(workers, len(tasks))), mp_context=ctx,
                               initializer=init_local_worker, initargs=(stop,))
    futures: dict[Future, RunTask] = {}
    try:
        futures = {pool.submit(execute_task, t): t for t in tasks}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                on_row(_row_of(fut, futures[fut]))
    except BaseException:
        stop.set()
        procs = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        _terminate(procs)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _row_of(fut: Future, task: RunTask) -> dict[str, Any]:
    try:
        return fut.result()
    except BrokenProcessPool as exc:
        return make_row(task, "failed", error=f"worker process died ({one_line(exc)})")
    except Exception as exc:  # e.g. a result that failed to unpickle
        return make_row(task, "failed", error=one_line(exc))


def _terminate(procs: list[Any]) -> None:
    """SIGTERM the worker processes (taken from the pool's private ``_processes``, stable
    since Python 3.8; without it the workers still die with the parent on Linux)."""
    for proc in procs:
        if proc.is_alive() and proc.pid:
            try:
                os.kill(proc.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass


def run_dask(tasks: list[RunTask], workers: int, on_row: RowCallback, scheduler: str | None = None) -> None:
    """Run tasks on a Dask cluster: ``scheduler`` address, or a LocalCluster of
    ``workers`` processes with one thread each. With a remote scheduler every worker must
    see the run folders at the same absolute path (a shared file system)."""
    if not tasks:
        return
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise KoopsumoError("--engine dask: dask.distributed is not installed; "
                            "allowed: pip install 'koopsumo[cluster]', or --engine local") from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise KoopsumoError(f"--scheduler: cannot connect to {scheduler!r} ({one_line(exc)}); "
                                "allowed: the address a running dask scheduler prints") from None
    else:
        cluster = LocalCluster(n_workers=max(1, min(workers, len(tasks))), threads_per_worker=1,
                               processes=True, dashboard_address=None, silence_logs=40)
        client = Client(cluster)
    futures = []
    try:
        futures = [client.submit(execute_task, t, key=f"koopsumo-{t.run_hash}-{t.index}", pure=False)
                   for t in tasks]
        by_key = {f.key: t for f, t in zip(futures, tasks)}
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
