"""koopsumo inside your own TraCI / libsumo loop: observe -> act -> apply.

    import libsumo as traci                      # or: import traci
    from koopsumo.api import KoopsumoController

    traci.start(["sumo", "-c", "my.sumocfg", "--step-length", "0.12"])
    kc = KoopsumoController({"controller": {"type": "adapkooppc"},
                             "sumo": {"cav": {"vtype": "cav"}, "communication_range": 150}},
                            model="trained_models/AdapKoopnet")
    while traci.simulation.getMinExpectedNumber() > 0:
        systems = kc.observe(traci)              # local systems, one Observation each
        commands = kc.act(systems)               # {cav_id: speed [m/s]}, safety-filtered
        kc.apply(traci, commands)                # setSpeed; take / release control
        traci.simulationStep()
    kc.release_all(traci)
    print(kc.summary())

Call ``observe`` once per simulation step (it advances the per-vehicle histories; a
second call at the same time returns the same systems). SUMO must run at the
scenario's ``dt`` (0.12 s, the model's step): ``observe`` raises otherwise.

What ``apply`` does with CAVs: a CAV with a command is put in speed mode 0 (SUMO obeys
the command exactly; koopsumo's safety filter in ``act`` keeps it safe) and gets
``vehicle.setSpeed``; a CAV that was controlled and has no command this step (it left
its system: lane change, no leader, lane end, junction ahead, end of route) is released
with ``setSpeed(-1)`` and its previous speed mode, i.e. SUMO drives it again.

Controllers are stateful per composition (AdapKoopPC caches its predictor and QP,
warm starts from its last plan): each live system gets its own controller instance,
keyed by the system's first CAV, sharing one loaded model; an instance is dropped
when its system dissolves, and its counters go into :meth:`summary`.
"""
from __future__ import annotations

import inspect
import time
from pathlib import Path
from typing import Any

from koopsumo.config import Scenario, load_scenario, scenario_from_dict
from koopsumo.control.base import Controller, make_controller
from koopsumo.control.safety import SafetyFilter
from koopsumo.errors import ConfigError, SimulationError
from koopsumo.runner import ControllerGuard
from koopsumo.sim.systems import LocalSystem, TrafficReader, TrafficState

TIMING_KEYS = ("encode_ms", "assemble_ms", "solve_ms", "total_ms")
#: SUMO's default speed mode (all checks on), restored when a CAV is released
DEFAULT_SPEED_MODE = 31


def _scenario(obj: Scenario | str | Path | dict | None) -> Scenario:
    if isinstance(obj, Scenario):
        return obj
    if isinstance(obj, (str, Path)):
        return load_scenario(obj)
    data = dict(obj or {})
    data.setdefault("sumo", {"cav": {"vtype": "cav"}})
    return scenario_from_dict(data)


class KoopsumoController:
    """koopsumo's controllers for a SUMO simulation that you run yourself.

    Args:
        scenario_or_params: a :class:`~koopsumo.config.Scenario`, a scenario YAML path,
            or a dict with the scenario keys used here: ``controller``
            (``{type, params}``), ``sumo`` (``cav`` rule, ``communication_range`` [m],
            ``lookahead`` [m], ``lanes``, ``class_map``, ``rejoin_hold`` [s]),
            ``safety``, ``dt`` [s], ``seed``. Default: controller ``none``, CAVs = the
            vehicles of vType ``cav``.
        model: a ``trained_models/<name>`` folder; sets ``controller.params.model``.
    """

    def __init__(self, scenario_or_params: Scenario | str | Path | dict | None = None,
                 model: str | Path | None = None) -> None:
        sc = _scenario(scenario_or_params)
        if sc.sumo is None:
            raise ConfigError("sumo: required for KoopsumoController; allowed: a sumo section with a cav rule")
        params = dict(sc.controller.params)
        if model is not None:
            params["model"] = str(model)
        self.sc, self.params, self.dt = sc, params, float(sc.dt)
        self.reader = TrafficReader(sc.sumo, sc.seed, {"car": sc.vtypes.car.length,
                                                       "truck": sc.vtypes.truck.length})
        self.safety = SafetyFilter(**sc.safety.model_dump())
        self._probe: Controller | None = make_controller(sc.controller.type, params, sc)  # ConfigError now
        self.drives = bool(getattr(self._probe, "drives_cavs", True))
        self._cls = type(self._probe)
        self._model = getattr(self._probe, "model", None)  # loaded once, shared by all instances
        self._pool: dict[str, Controller] = {}
        self.guard = ControllerGuard(self._probe)
        self._controlled: dict[str, int] = {}  # CAV id -> speed mode to restore
        self._t: float | None = None
        self._systems: list[LocalSystem] = []
        self.state: TrafficState | None = None
        self.last_raw: dict[str, float] = {}  #: controller commands before the safety filter
        self.last_stats: dict[str, Any] = {}
        self._done: dict[str, float] = {}
        self._prev: dict[str, tuple[str, ...]] = {}
        self.counts = {"systems_formed": 0, "systems_dissolved": 0, "system_membership_changes": 0,
                       "cav_takeovers": 0, "cav_releases": 0, "controllers_created": 0}
        self.releases_by_reason: dict[str, int] = {}
        self.formed_now = self.dissolved_now = 0

    # ---- observe ---------------------------------------------------------------------
    def observe(self, traci: Any) -> list[LocalSystem]:
        """Read every vehicle (one getter pass), return this step's local systems."""
        t = float(traci.simulation.getTime())
        if self._t is not None and abs(t - self._t) < 1e-9:
            return self._systems
        if self._t is None:
            step = float(traci.simulation.getDeltaT())
            if abs(step - self.dt) > 1e-9:
                raise SimulationError(f"SUMO runs step-length {step} s but the scenario's dt is {self.dt} s; "
                                      f"allowed: start SUMO with --step-length {self.dt}")
        self._t = t
        self.state = self.reader.read(traci)
        self._systems = self.reader.systems(self.state, self.dt)
        self._track(self._systems)
        return self._systems

    def _track(self, systems: list[LocalSystem]) -> None:
        """Count systems formed / dissolved / changed; drop controllers of dissolved ones."""
        now = {s.key: tuple(s.obs.ids) for s in systems}
        self.formed_now = sum(1 for k in now if k not in self._prev)
        gone = [k for k in self._prev if k not in now]
        self.dissolved_now = len(gone)
        self.counts["systems_formed"] += self.formed_now
        self.counts["systems_dissolved"] += self.dissolved_now
        self.counts["system_membership_changes"] += sum(
            1 for k, ids in now.items() if k in self._prev and self._prev[k] != ids)
        for k in gone:
            ctrl = self._pool.pop(k, None)
            if ctrl is not None:
                self._absorb(ctrl.summary())
        self._prev = now

    def _absorb(self, summ: dict[str, Any], into: dict[str, Any] | None = None) -> None:
        """Merge one controller's summary: numbers are summed (counters), except the
        ``<controller name>_*`` keys (settings by convention) and non-numbers, kept."""
        into = self._done if into is None else into
        prefix = f"{self.sc.controller.type}_"
        for k, v in summ.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool) and not k.startswith(prefix):
                into[k] = into.get(k, 0) + v
            else:
                into.setdefault(k, v)

    # ---- act -------------------------------------------------------------------------
    def _controller(self, system: LocalSystem) -> Controller:
        ctrl = self._pool.get(system.key)
        if ctrl is None:
            if self._probe is not None:
                ctrl, self._probe = self._probe, None
            else:
                ctrl = self._new_controller()
            ctrl.reset(system.obs)
            self._pool[system.key] = ctrl
            self.counts["controllers_created"] += 1
        return ctrl

    def _new_controller(self) -> Controller:
        """Another instance of the controller, sharing an already loaded model."""
        if self._model is not None and "model" in inspect.signature(self._cls).parameters:
            return self._cls(self.params, self.sc, model=self._model)
        return make_controller(self.sc.controller.type, self.params, self.sc)

    def act(self, systems: list[LocalSystem]) -> dict[str, float]:
        """Speed commands for the coming step [m/s], per CAV id, after the safety filter.

        Calls ``controller.act(obs)`` once per system through the runner's
        :class:`~koopsumo.runner.ControllerGuard` (a controller exception or a
        non-finite command gives the safety filter's fallback, counted in
        :meth:`summary`); a command for a vehicle that is not a CAV of that system is
        dropped. Controller ``none`` returns ``{}``.
        """
        stats: dict[str, Any] = {k: 0.0 for k in TIMING_KEYS}
        stats.update({"solver_failed": 0, "slack_active": 0, "fallback": 0, "safety_interventions": 0})
        raw: dict[str, float] = {}
        out: dict[str, float] = {}
        if self.drives:
            for s in systems:
                self.guard.controller = self._controller(s)
                t0 = time.perf_counter()
                cmd, st = self.guard.act(s.obs)  # a controller fault -> safety fallback, counted
                st.setdefault("total_ms", (time.perf_counter() - t0) * 1e3)
                for k in TIMING_KEYS:
                    stats[k] += float(st.get(k, 0.0))
                stats["solver_failed"] += int(st.get("solver_failed", 0) or 0)
                stats["slack_active"] += int(bool(st.get("slack_active", 0)))
                stats["fallback"] += int(st.get("fallback", 0))
                idx = {vid: i for i, vid in enumerate(s.obs.ids)}
                raw.update(cmd)
                before = self.safety.interventions
                out.update(self.safety.filter_many(cmd, idx, s.obs.speed, s.obs.gap, self.dt))
                stats["safety_interventions"] += self.safety.interventions - before
        stats["n_systems"] = len(systems)
        self.last_raw, self.last_stats = raw, stats
        return out

    def stats(self) -> dict[str, Any]:
        """Diagnostics of the last ``act``: timings [ms] summed over systems, counts."""
        return dict(self.last_stats)

    # ---- apply -----------------------------------------------------------------------
    def apply(self, traci: Any, commands: dict[str, float], reason: str | None = None) -> None:
        """``setSpeed`` for each command; release controlled CAVs without one (counted
        by ``reason``, default: why the CAV is no longer in a system)."""
        tv = traci.vehicle
        present = set(self.state.ids) if self.state is not None else set(tv.getIDList())
        for vid in [v for v in self._controlled if v not in commands]:
            mode = self._controlled.pop(vid)
            if vid in present:
                why = reason or (self.state.status.get(vid, "no_command") if self.state is not None else "no_command")
                why = "no_command" if why == "eligible" else why
                tv.setSpeed(vid, -1.0)
                tv.setSpeedMode(vid, mode)
            else:
                why = "left_network"
            self.counts["cav_releases"] += 1
            self.releases_by_reason[why] = self.releases_by_reason.get(why, 0) + 1
        for vid, v in commands.items():
            if vid not in self._controlled:
                self._controlled[vid] = int(tv.getSpeedMode(vid))
                tv.setSpeedMode(vid, 0)
                self.counts["cav_takeovers"] += 1
            tv.setSpeed(vid, float(v))

    def release_all(self, traci: Any) -> None:
        """Hand every controlled CAV back to SUMO (call before closing, if SUMO goes on)."""
        self.apply(traci, {}, reason="release_all")

    @property
    def controlled(self) -> list[str]:
        """CAV ids under koopsumo's control (speed mode 0) right now."""
        return list(self._controlled)

    # ---- run-level -------------------------------------------------------------------
    def summary(self) -> dict[str, Any]:
        """Counters of the whole run: systems, takeovers/releases, controller summaries
        (counters summed over all controller instances), class fallbacks."""
        ctrl = dict(self._done)
        for c in self._pool.values():
            self._absorb(c.summary(), ctrl)
        r = self.reader
        return {**self.counts, **self.guard.summary(), "cav_releases_by_reason": dict(self.releases_by_reason),
                "lane_changes": r.lane_changes, "lane_changes_cav": r.lane_changes_cav, "vehicles_seen": r.n_seen, "cavs_seen": r.n_cav,
                "class_fallbacks": {k: dict(v) for k, v in r.fallbacks.items()},
                "solver_failures": int(ctrl.pop("solver_failures", 0)), "controller_summary": ctrl}

    def warnings(self) -> list[str]:
        """Human-readable warnings (vehicles without a trained model class, ...)."""
        out = []
        for key, v in self.reader.fallbacks.items():
            vclass, vtype = key.split("/", 1)
            out.append(f"vClass {vclass!r} (vType {vtype!r}, length {v['length']:.2f} m) has no trained "
                       f"model class: {v['n']} vehicle(s) treated as the nearest type by length, "
                       f"{v['as']!r}; set sumo.class_map to choose")
        return out
