"""Traffic sources of the step loop: the generated platoon, or the user's network.

A source owns the SUMO session and the :class:`~koopsumo.runtime.pool.ControllerPool`
and gives the loop (:func:`koopsumo.runtime.loop.run_loop`) the same few steps:

    source.prepare(folder, fcd_path, gui)     # files SUMO needs (no SUMO yet)
    with source:                               # SUMO running
        systems = source.observe()             # one Observation per system
        applied = source.pool.act(systems)     # guard -> controller -> safety filter
        source.apply(applied); source.step()
        rec.record(source, ...)                # the run's recorder reads the source
        if source.finished(): break

A source only observes, applies and steps; what a run records of it, its metrics and
its tables are the output side's (:mod:`koopsumo.runtime.records`), which reads what a
source exposes: ``sc``, ``sim`` (the session: vehicles, counters, events), ``pool``
and, on a network, ``control``, ``state()``, ``begin`` and ``files``.

- :class:`PlatoonSource`: the generated single-lane road, one system (the head and the
  platoon behind it).
- :class:`NetworkSource`: your own SUMO scenario (``sumo:`` section): local systems per
  lane (:mod:`koopsumo.sim.systems`), found anew every step.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.runtime.network import NetworkControl
from koopsumo.runtime.pool import ControllerPool, System
from koopsumo.sim.external import ExternalSession, prepare_run_files, run_window
from koopsumo.sim.network import HEAD_ID
from koopsumo.sim.session import SumoSession
from koopsumo.sim.systems import TrafficState

log = logging.getLogger("koopsumo")


class EndedEarly(Exception):
    """The simulation cannot go on (the head left, no vehicle is left)."""


def make_source(sc: Any, controller: Any = None) -> PlatoonSource | NetworkSource:
    """The scenario's traffic source; its controller is built now (ConfigError early)."""
    return NetworkSource(sc, controller) if sc.sumo is not None else PlatoonSource(sc, controller)


class _Source:
    sim: Any
    pool: ControllerPool
    n_steps: int

    def __enter__(self) -> Any:
        try:
            self.sim.__enter__()
            self.started()
        except BaseException:  # e.g. a vehicle that did not depart: SUMO is closed again
            self.sim.close()
            raise
        return self

    def __exit__(self, *exc: Any) -> None:
        self.sim.__exit__(*exc)

    def started(self) -> None:
        pass


class PlatoonSource(_Source):
    """The generated road: head + platoon, one system keyed ``platoon``."""

    kind = "platoon"

    def __init__(self, sc: Any, controller: Any = None) -> None:
        self.sc = sc
        self.pool = ControllerPool(sc, controller=controller)

    def prepare(self, folder: Path, fcd_path: Path | None = None, gui: bool = False) -> None:
        self.sim = SumoSession(self.sc, folder, fcd_path=fcd_path, gui=gui)
        self.n_steps = self.sim.n_steps

    def started(self) -> None:
        if self.pool.drives:
            self.sim.take_control()

    def observe(self) -> list[System]:
        obs = self.sim.observe()
        if not obs.ids or obs.ids[0] != HEAD_ID:
            raise EndedEarly(f"head vehicle left the simulation at t={obs.t:.2f} s")
        return [System("platoon", obs, list(range(len(obs.ids))))]

    def apply(self, applied: dict[str, float]) -> None:
        self.sim.apply(applied)

    def step(self) -> None:
        self.sim.step()

    def finished(self) -> bool:
        if self.sim.vehicles_left() == 0:
            raise EndedEarly(f"no vehicle left in the simulation at t={self.sim.time:.2f} s")
        return False

    def extras(self, systems: list[System]) -> tuple[np.ndarray, np.ndarray]:
        """Fuel [mg/s] and CO2 [mg/s] per vehicle of the observation, read after apply."""
        return self.sim.fuel_co2(systems[0].obs.ids)


class NetworkSource(_Source):
    """Your own SUMO scenario: local systems per lane, via :class:`NetworkControl`."""

    kind = "network"

    def __init__(self, sc: Any, controller: Any = None) -> None:
        self.sc = sc
        self.control = NetworkControl(sc, controller=controller)  # ConfigError (params, model) now
        self.pool = self.control.pool
        self.begin, self.duration = run_window(sc)  # ConfigError (inputs, warmup) now

    def prepare(self, folder: Path, fcd_path: Path | None = None, gui: bool = False) -> None:
        self.files = prepare_run_files(self.sc, folder)
        for w in self.files.warnings:
            log.warning("warning: %s", w)
        self.sim = ExternalSession(self.sc, self.files, fcd_path=fcd_path, gui=gui)
        self.n_steps = self.sim.n_steps

    def observe(self) -> list[Any]:
        return self.control.observe(self.sim.traci)

    def apply(self, applied: dict[str, float]) -> None:
        self.control.apply(self.sim.traci, applied)

    def extras(self, systems: list[Any]) -> dict[str, np.ndarray]:
        """x, y [m], fuel [mg/s], CO2 [mg/s] per vehicle present, read after apply."""
        return self.sim.extras(self.state().ids)

    def state(self) -> TrafficState:
        """The network control's traffic state (set by its first ``observe``)."""
        st = self.control.state
        assert st is not None, "the traffic state is read after the first observe()"
        return st

    def step(self) -> None:
        self.sim.step()

    def finished(self) -> bool:
        return self.sim.finished()
