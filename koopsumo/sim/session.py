"""The libsumo session: start SUMO, read one observation per step, apply commands.

    with SumoSession(scenario, folder) as sim:
        controller.reset(sim.observe())
        for k in range(sim.n_steps):
            obs = sim.observe()
            sim.apply(controller.act(obs))
            sim.step()

libsumo runs one simulation per process (docs/DESIGN.md); parallel runs use processes.
"""

from __future__ import annotations

import itertools
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

from koopsumo import P_HISTORY, netmetrics
from koopsumo.config import Scenario
from koopsumo.errors import SimulationError
from koopsumo.observation import Observation
from koopsumo.sim.history import HistoryBank
from koopsumo.sim.network import HEAD_ID, LANE_ID, SumoFiles, build_scenario_files, sumo_options
from koopsumo.sim.profiles import make_profile

#: speed mode for commanded vehicles: all SUMO checks off, the command is obeyed exactly
SPEED_MODE_EXACT = 0


def sumo_error(stderr: str, stdout: str = "", returncode: int | None = None) -> str:
    """SUMO's own reason for failing, on one line: its first ``Error:`` message joined
    with the indented lines that continue it (``Error: On processing option '--x':`` is
    followed by `` No option with the name 'x' exists.``), never ``Quitting (on error).``"""
    lines = [ln.rstrip() for ln in f"{stderr or ''}\n{stdout or ''}".splitlines() if ln.strip()]
    for i, ln in enumerate(lines):
        if ln.startswith("Error:"):
            parts = [ln[len("Error:") :].strip()]
            for nxt in lines[i + 1 :]:
                if not nxt.startswith((" ", "\t")):
                    break
                parts.append(nxt.strip())
            return " ".join(p for p in parts if p)
    rest = [ln.strip() for ln in lines if not ln.startswith(("Warning:", "Quitting"))]
    return rest[-1] if rest else f"exit status {returncode}"


def _config_begin(sumocfg: Path, options: list[str]) -> str:
    """The begin time SUMO will use, as written (seconds or h:m:s): the last ``--begin`` /
    ``-b`` in ``options``, else the config's ``<begin value=...>``, else ``"0"``."""
    begin = None
    for flag, value in itertools.pairwise(options):
        if flag in ("--begin", "-b"):
            begin = value
    if begin is not None:
        return begin
    try:
        for el in ET.parse(sumocfg).getroot().iter("begin"):
            if el.attrib.get("value", "").strip():
                return el.attrib["value"].strip()
    except (ET.ParseError, OSError):
        pass  # SUMO itself reports an unreadable config below
    return "0"


#: SUMO options for quiet logs, used by the preflight and the libsumo start
QUIET_OPTIONS = ("--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", "true")


def preflight(sumocfg: Path, options: list[str]) -> None:
    """Load the configuration once with the ``sumo`` binary in a subprocess, ending at
    its own begin time (so only the first time step runs, whatever ``begin`` is).

    libsumo crashes the whole process (segmentation fault) on some broken inputs, such
    as a truncated network file; a separate process turns that into a clear error, with
    SUMO's own reason (:func:`sumo_error`).
    """
    cmd = [
        sumolib.checkBinary("sumo"),
        "-c",
        str(sumocfg),
        *options,
        "--end",
        _config_begin(sumocfg, options),
        *QUIET_OPTIONS,
    ]
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise SimulationError(f"SUMO failed to start: {type(exc).__name__}: {exc}") from None
    if res.returncode != 0:
        raise SimulationError(f"SUMO failed to start: {sumo_error(res.stderr, res.stdout, res.returncode)}")


def sumo_command(sumocfg: Path, gui: bool, fcd_path: Path | None, extra: list[str]) -> list[str]:
    """The libsumo start command of both sessions: the config, quiet logs, ``extra``
    options, SUMO's FCD output (with acceleration) when asked for, sumo-gui's auto start."""
    cmd = [
        sumolib.checkBinary("sumo-gui" if gui else "sumo"),
        "-c",
        str(sumocfg),
        *QUIET_OPTIONS,
        *extra,
    ]
    if fcd_path is not None:
        cmd += ["--fcd-output", str(fcd_path), "--fcd-output.acceleration", "true", "--precision", "6"]
    if gui:
        cmd += ["--start", "true", "--quit-on-end", "true"]
    return cmd


def start_libsumo(cmd: list[str], sumocfg: Path, options: list[str]) -> None:
    """Preflight the configuration, then ``libsumo.start(cmd)``; SimulationError on failure."""
    import libsumo

    preflight(sumocfg, options)
    try:
        libsumo.start(cmd)
    except Exception as exc:  # libsumo raises its own TraCIException / FatalTraCIError
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise SimulationError(f"SUMO failed to start: {msg}") from None


class LibsumoLifecycle:
    """Context-manager end of a libsumo session (``traci`` is the libsumo module and
    ``_running`` is set by ``__enter__``) and the simulation clock."""

    traci: Any
    _running: bool
    # the step-event counters of the session class (see _count_step_events)
    collisions: int
    collided_ids: set[str]
    teleports: int
    events: list[dict[str, Any]]

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        if self._running:
            try:
                self.traci.close()
            finally:
                self._running = False

    @property
    def time(self) -> float:
        """Time of the current state [s]."""
        return float(self.traci.simulation.getTime())

    def _count_step_events(self) -> None:
        """After a step: count SUMO's collisions and teleports, record them as events
        (needs ``collisions``, ``collided_ids``, ``teleports``, ``events``)."""
        sim = self.traci.simulation
        if sim.getCollidingVehiclesNumber():
            for c in sim.getCollisions():
                self.collisions += 1
                self.collided_ids.update([c.collider, c.victim])
                self.events.append(
                    {"t": self.time, "event": "collision", "id": c.collider, "victim": c.victim, "type": c.type}
                )
        tp = sim.getStartingTeleportNumber()
        if tp:
            self.teleports += tp
            for vid in sim.getStartingTeleportIDList():
                self.events.append({"t": self.time, "event": "teleport", "id": vid})


class SumoSession(LibsumoLifecycle):
    """One SUMO simulation of a scenario on the generated single-lane road.

    Args:
        sc: the validated scenario.
        folder: where the network, routes and .sumocfg are written.
        fcd_path: SUMO FCD output file (``.xml``) or None.
        history: steps of ``[v, h, dv, a, l]`` kept per vehicle (>= P = 31).
        gui: run sumo-gui instead of sumo (needs a display).
    """

    def __init__(
        self, sc: Scenario, folder: Path, fcd_path: Path | None = None, history: int = P_HISTORY, gui: bool = False
    ) -> None:
        self.sc = sc
        self.folder = Path(folder)
        self.fcd_path = fcd_path
        self.H = max(int(history), 2)
        self.gui = gui
        self.dt = sc.dt
        self.n_steps = int(round(sc.duration / sc.dt))
        self.profile = make_profile(sc)
        self.platoon = sc.platoon()
        self.all_ids = [HEAD_ID] + [rv.vid for rv in self.platoon]
        self.slot = {vid: i for i, vid in enumerate(self.all_ids)}
        self.is_cav_all = np.array([False] + [rv.role == "cav" for rv in self.platoon])
        self.vtype_all = ["car"] + [rv.type for rv in self.platoon]
        self.length_all = np.array([sc.vtypes.car.length] + [rv.idm.length for rv in self.platoon])
        self.idm_all = [sc.vtypes.car.model_dump()] + [rv.idm.model_dump() for rv in self.platoon]
        self.bank = HistoryBank(self.H, capacity=len(self.all_ids))
        self._controlled: set[str] = set()
        self.events: list[dict[str, Any]] = []
        self.collisions = 0
        self.collided_ids: set[str] = set()
        self.teleports = 0
        self.files: SumoFiles | None = None
        self._running = False
        self._missing_reported: set[str] = set()

    # ---- lifecycle -------------------------------------------------------------------
    def __enter__(self) -> SumoSession:
        import libsumo

        self.traci = libsumo
        self.files = self.build_files()
        cmd = sumo_command(self.files.sumocfg, self.gui, self.fcd_path, sumo_options(self.sc))
        cmd += netmetrics.sumo_output_options(self.folder, 0.0, self.sc.duration + self.dt)
        start_libsumo(cmd, self.files.sumocfg, sumo_options(self.sc))
        self._running = True
        # insert the platoon (depart = 0) and check that every vehicle departed
        self._set_head_speed(self.profile.speed(0.0))
        libsumo.simulationStep()
        present = set(libsumo.vehicle.getIDList())
        missing = [v for v in self.all_ids if v not in present]
        if missing:
            raise SimulationError(
                f"{len(missing)} vehicle(s) did not depart (first: {missing[0]}); "
                "check the road length and insertion positions"
            )
        libsumo.vehicle.setSpeedMode(HEAD_ID, SPEED_MODE_EXACT)
        self._set_head_speed(self.profile.speed(self.time))
        return self

    def build_files(self) -> SumoFiles:
        """Write the network, routes and .sumocfg (a subclass may edit them before the start)."""
        return build_scenario_files(self.sc, self.folder)

    # ---- per step --------------------------------------------------------------------
    def _set_head_speed(self, v: float) -> None:
        self.traci.vehicle.setSpeed(HEAD_ID, float(v))

    def take_control(self, vids: list[str] | None = None) -> None:
        """Put CAVs (default: all) in the exact speed mode; commands are then obeyed."""
        for vid in vids if vids is not None else [v for v, c in zip(self.all_ids, self.is_cav_all, strict=False) if c]:
            self.traci.vehicle.setSpeedMode(vid, SPEED_MODE_EXACT)
            self._controlled.add(vid)

    def observe(self) -> Observation:
        """Read the chain (one getter pass), update histories, return the observation."""
        v = self.traci.vehicle
        present = v.getIDList()
        known = [vid for vid in present if vid in self.slot]
        if len(known) < len(self.all_ids):  # someone is gone (a set: O(n), not O(n^2))
            here = set(present)
            for vid in self.all_ids:
                if vid not in here and vid not in self._missing_reported:
                    self._missing_reported.add(vid)
                    self.events.append({"t": self.time, "event": "vehicle_lost", "id": vid})
        pos = np.array([v.getLanePosition(vid) for vid in known])
        order = np.argsort(-pos, kind="stable")
        ids = [known[i] for i in order]
        pos = pos[order]
        speed = np.array([v.getSpeed(vid) for vid in ids])
        accel = np.array([v.getAcceleration(vid) for vid in ids])
        slots = np.array([self.slot[vid] for vid in ids])
        length = self.length_all[slots]
        gap = np.full(len(ids), np.nan)
        gap[1:] = pos[:-1] - length[:-1] - pos[1:]
        dv = np.zeros(len(ids))
        dv[1:] = speed[:-1] - speed[1:]
        feat = np.stack([speed, gap, dv, accel, length], axis=1)
        h = self.bank.get(self.bank.update(ids, feat))  # first sight fills the buffer
        return Observation(
            t=self.time,
            dt=self.dt,
            ids=ids,
            is_cav=self.is_cav_all[slots].copy(),
            vtype=[self.vtype_all[s] for s in slots],
            length=length,
            pos=pos,
            speed=speed,
            accel=accel,
            gap=gap,
            dv=dv,
            history=h,
            speed_history=h[:, :, 0],
            idm=[self.idm_all[s] for s in slots],
            lane_id=LANE_ID,
        )

    def apply(self, speeds: dict[str, float]) -> None:
        """Command next-step speeds [m/s] (only vehicles under control)."""
        for vid, sp in speeds.items():
            if vid not in self._controlled:
                self.take_control([vid])
            self.traci.vehicle.setSpeed(vid, float(sp))

    def release(self, vid: str) -> None:
        """Hand a CAV back to SUMO's car-following model for the coming step."""
        if vid in self._controlled:
            self.traci.vehicle.setSpeed(vid, -1.0)

    def step(self) -> None:
        """Set the head speed for the coming step, advance SUMO by dt, count collisions."""
        t_next = self.time + self.dt
        if HEAD_ID in self.traci.vehicle.getIDList():
            self._set_head_speed(self.profile.speed(t_next))
        self.traci.simulationStep()
        self._count_step_events()

    def vehicles_left(self) -> int:
        """Vehicles still running or waiting to depart."""
        return int(self.traci.simulation.getMinExpectedNumber())

    def fuel_co2(self, ids: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """Per-vehicle fuel [mg/s] and CO2 [mg/s] at the current step (SUMO's model)."""
        v = self.traci.vehicle
        return (np.array([v.getFuelConsumption(i) for i in ids]), np.array([v.getCO2Emission(i) for i in ids]))
