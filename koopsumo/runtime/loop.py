"""THE step loop: traffic source → observation(s) → guarded controller → safety filter
→ apply → SUMO step → recorder. Everything that runs SUMO with a controller uses it.

- :func:`run_scenario`: one run with outputs (the CLI, sweeps, tests);
- :func:`simulate`: the same loop without outputs, for benchmarks and experiments that
  want the tables in memory, a controller object of their own, or a hook per step;
- :func:`run_loop`: the loop itself, over a prepared source, a controller and a
  recorder: the source observes, applies and steps; the controller (by default the
  source's :class:`~koopsumo.runtime.pool.ControllerPool`) decides what to apply; the
  recorder keeps each step (the runs' recorders of :mod:`koopsumo.runtime.records`, or
  the generator's and the DeeP-LCC data collection's of :mod:`koopsumo.runtime.collect`).

A run that ends early keeps what it has and is marked partial (``partial: true`` and
``error`` in metrics.json): SUMO or controller failure mid-run, the head or every
vehicle gone, or a signal (SIGTERM / SIGINT, see :mod:`koopsumo.runtime.signals`; the
signal's name is ``interrupted_by``). A failure before the first recorded step is
raised instead, with nothing written.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
from tqdm import tqdm

from koopsumo.errors import KoopsumoError, SimulationError
from koopsumo.runtime.outputs import check_out_dir, create_stage, default_out_dir, discard_stage, move_into_place
from koopsumo.runtime.records import RunRecorder, recorder_for
from koopsumo.runtime.signals import RunInterrupted, SignalState, catch_signals
from koopsumo.runtime.sources import EndedEarly, make_source
from koopsumo.runtime.summary import run_metrics, write_run

#: ``on_step(k, systems)``: called after each step (the controller has acted on
#: ``systems``, SUMO has stepped)
StepHook = Callable[[int, list], None]


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return f"{type(exc).__name__}: {text.splitlines()[0] if text else ''}"


def _steps(source: Any, ctrl: Any, rec: Any, sig: SignalState, bar: Any, on_step: StepHook | None) -> None:
    for k in range(source.n_steps):
        systems = source.observe()
        t0 = time.perf_counter()
        applied = ctrl.act(systems)
        act_ms = (time.perf_counter() - t0) * 1e3
        source.apply(applied)
        extras = source.extras(systems)
        t1 = time.perf_counter()
        source.step()
        sumo_ms = (time.perf_counter() - t1) * 1e3
        with sig.deferred():  # a step's rows go in whole or not at all
            rec.record(source, systems, applied, extras, act_ms, sumo_ms)
        bar.update(1)
        if on_step is not None:
            on_step(k, systems)
        sig.check()  # a signal swallowed on its way (a bare except) still ends the run
        if source.finished():
            break


def run_loop(
    source: Any,
    rec: Any,
    sig: SignalState,
    progress: bool | None = None,
    on_step: StepHook | None = None,
    controller: Any = None,
    partial: bool = True,
) -> str | None:
    """Run the prepared ``source`` for its steps into ``rec``; the reason the run ended
    early, or None. Raises what went wrong before the first recorded step (except a
    signal, which always gives a partial run); with ``partial=False`` raises whatever
    ends the loop (a data set is whole or not made). ``controller``: what decides the
    commands (``act(systems) -> {id: speed}``), default ``source.pool``."""
    sc = source.sc
    bar = tqdm(
        total=source.n_steps,
        desc=f"{sc.name} [{sc.controller.type}]",
        unit="step",
        disable=(not progress) if progress is not None else None,
        leave=False,
    )
    try:
        with source:
            _steps(source, source.pool if controller is None else controller, rec, sig, bar, on_step)
    except (RunInterrupted, KeyboardInterrupt, Exception) as exc:
        if not partial:
            raise
        return _ended_early(exc, rec)
    finally:
        bar.close()
    return None


def _ended_early(exc: BaseException, rec: Any) -> str:
    """Why a run ended early (or ``exc`` raised again: a failure before the first step)."""
    if isinstance(exc, RunInterrupted):
        return f"interrupted: {exc}"
    if isinstance(exc, KeyboardInterrupt):  # outside the main thread no handler of ours is installed
        return "interrupted: KeyboardInterrupt"
    if isinstance(exc, EndedEarly):
        return f"simulation ended early: {exc}"
    if rec.k == 0:  # a failure before the first recorded step: nothing to keep
        raise exc
    return _one_line(exc)  # SUMO or controller failure mid-run: keep what we have


def run_scenario(
    sc: Any, out_dir: Path | None = None, progress: bool | None = None, gui: bool = False, overwrite: bool = True
) -> dict[str, Any]:
    """Run ``sc``; write its outputs into ``out_dir``; return metrics.json's content
    (plus ``out_dir``).

    Raises ConfigError before anything is written when the controller's parameters or
    files, or the output folder are wrong (see :mod:`koopsumo.runtime.outputs`; an
    earlier run folder is replaced only with ``overwrite``, the CLI's ``--overwrite``).
    A signal before the first step raises :class:`RunInterrupted`, nothing written.
    """
    out_dir = Path(out_dir).expanduser() if out_dir is not None else default_out_dir(sc).expanduser()
    with catch_signals() as sig:
        source = make_source(sc)  # ConfigError (controller, model, inputs) before anything is written
        check_out_dir(out_dir, overwrite)
        stage = create_stage(out_dir)
        wall0 = time.perf_counter()
        rec = recorder_for(source)
        try:
            source.prepare(stage, fcd_path=stage / "fcd.xml" if sc.outputs.fcd else None, gui=gui)
            error = run_loop(source, rec, sig, progress)
        except BaseException:
            discard_stage(stage)
            raise
        with sig.deferred():  # a second signal lets the outputs finish
            m = _finish(sc, source, rec, stage, out_dir, time.perf_counter() - wall0, error, sig.name)
    m["out_dir"] = str(out_dir)
    m["interrupted_by"] = sig.name  # also a signal that came while the outputs were written
    return m


def _finish(
    sc: Any,
    source: Any,
    rec: RunRecorder,
    stage: Path,
    out_dir: Path,
    wall: float,
    error: str | None,
    signal_name: str | None,
) -> dict[str, Any]:
    """metrics, files, and the staging folder moved into place (or discarded)."""
    traj, timings = rec.trajectories(), rec.timings()
    m = run_metrics(sc, source, rec, traj, timings, wall, error, signal_name)
    try:
        write_run(stage, sc, source, rec, traj, timings, m)
        move_into_place(stage, out_dir)
    except OSError as exc:  # a full disk, a folder taken away: no half-written run
        discard_stage(stage)
        raise KoopsumoError(
            f"the outputs could not be written to {str(out_dir)!r}: {exc.strerror or exc}; nothing was written"
        ) from None
    except BaseException:
        discard_stage(stage)
        raise
    return m


@dataclass
class SimResult:
    """What :func:`simulate` returns: the tables in memory and the source."""

    trajectories: pd.DataFrame
    timings: pd.DataFrame
    source: Any
    error: str | None
    wall_s: float  #: the step loop's wall time [s]
    cpu_s: float  #: the step loop's CPU time [s]

    @property
    def controller(self) -> Any:
        return self.source.pool.first

    @property
    def collisions(self) -> int:
        return int(self.source.sim.collisions)


def simulate(sc: Any, controller: Any = None, on_step: StepHook | None = None, folder: Path | None = None) -> SimResult:
    """Run ``sc`` through the step loop without writing outputs.

    Args:
        sc: the scenario.
        controller: a controller object to use (generated road only); default: built
            from ``sc.controller``.
        on_step: called after every step with ``(k, systems)``.
        folder: where SUMO's network files go (default: a temporary folder).

    Raises SimulationError when the run ends early or is interrupted (the tables of a
    benchmark must not silently cover less than asked).
    """
    source = make_source(sc, controller)
    with tempfile.TemporaryDirectory() as tmp, catch_signals() as sig:
        source.prepare(Path(folder) if folder is not None else Path(tmp))
        rec = recorder_for(source)
        t0, c0 = time.perf_counter(), time.process_time()
        error = run_loop(source, rec, sig, progress=False, on_step=on_step)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if error is not None:
        raise SimulationError(f"run ended early: {error}")
    return SimResult(rec.trajectories(), rec.timings(), source, error, wall, cpu)
