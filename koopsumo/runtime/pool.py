"""Controller → guard → safety filter, for the systems of one step.

:class:`ControllerPool` is the control part of the step loop, the same for the
generated platoon (one system) and a user's network (one system per CAV group):

- one controller instance per live system, keyed by the system's key (controllers are
  stateful per composition: AdapKoopPC caches its predictor and QP and warm starts from
  its last plan); new instances share the first one's loaded model; an instance is
  dropped when its system dissolves and its counters go into :meth:`summary`;
- every ``act`` goes through the :class:`~koopsumo.control.guard.ControllerGuard`
  (a controller fault gives the safety filter's fallback, counted);
- the :class:`~koopsumo.control.safety.SafetyFilter` turns commands into applied speeds.
"""

from __future__ import annotations

import inspect
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.control.base import Controller, make_controller
from koopsumo.control.guard import ControllerGuard
from koopsumo.control.safety import SafetyFilter
from koopsumo.runtime.recorder import TIMING_KEYS


@dataclass
class System:
    """What the pool needs of a system: a stable ``key`` and its Observation."""

    key: str
    obs: Any
    members: list[int] = field(default_factory=list)


class ControllerPool:
    """Controllers per system, behind one guard and one safety filter.

    Args:
        sc: the validated scenario (controller type, params, safety, dt).
        params: controller parameters (default: ``sc.controller.params``).
        controller: an already built controller to use for the first system (e.g. one
            with a model object instead of a model folder); default: built here, so a
            wrong parameter raises ConfigError before anything runs.
    """

    def __init__(self, sc: Any, params: dict[str, Any] | None = None, controller: Controller | None = None) -> None:
        self.sc, self.dt = sc, float(sc.dt)
        self.params = dict(sc.controller.params if params is None else params)
        self._probe: Controller | None = controller or make_controller(sc.controller.type, self.params, sc)
        self.drives = bool(getattr(self._probe, "drives_cavs", True))
        self._cls = type(self._probe)
        self._model = getattr(self._probe, "model", None)  # loaded once, shared by all instances
        self.pool: dict[str, Controller] = {}
        self.guard = ControllerGuard(self._probe)
        self.safety = SafetyFilter(**sc.safety.model_dump())
        self.controllers_created = 0
        self._done: dict[str, Any] = {}
        self.last_raw: dict[str, float] = {}  #: controller commands before the safety filter
        self.last_stats: dict[str, Any] = {}  #: summed over systems (see :meth:`act`)
        self.last_system_stats: list[dict[str, Any]] = []  #: one dict per system, as returned

    @property
    def first(self) -> Controller:
        """The first controller (the only one of a single-system run)."""
        return self._probe if self._probe is not None else next(iter(self.pool.values()))

    def controller(self, system: System) -> Controller:
        """The system's controller; a new one is reset with the system's observation."""
        ctrl = self.pool.get(system.key)
        if ctrl is None:
            if self._probe is not None:
                ctrl, self._probe = self._probe, None
            else:
                ctrl = self._new_controller()
            try:
                ctrl.reset(system.obs)
            except SystemExit as exc:  # the controller's, not the program's: the run ends early, written
                raise RuntimeError(f"the controller's reset() raised SystemExit({exc.code!r})") from None
            self.pool[system.key] = ctrl
            self.controllers_created += 1
        return ctrl

    def _new_controller(self) -> Controller:
        """Another instance of the controller, sharing an already loaded model."""
        if self._model is not None and "model" in inspect.signature(self._cls).parameters:
            ctor: Callable[..., Controller] = self._cls  # its signature takes ``model`` (checked above)
            return ctor(self.params, self.sc, model=self._model)
        return make_controller(self.sc.controller.type, self.params, self.sc)

    def retire(self, keys: list[str]) -> None:
        """Drop the controllers of dissolved systems; keep their counters."""
        for k in keys:
            ctrl = self.pool.pop(k, None)
            if ctrl is not None:
                self._absorb(ctrl.summary(), self._done)

    def act(self, systems: list[Any]) -> dict[str, float]:
        """Applied speeds for the coming step [m/s] per CAV id (after the safety filter).

        ``last_raw`` keeps the controllers' commands, ``last_system_stats`` each
        system's stats (the controller's own keys, ``total_ms`` defaulting to the
        guarded call's time, ``safety_interventions``), ``last_stats`` the sums over
        systems of the timing keys and counters. A controller that does not drive
        CAVs (``none``) is not called: ``{}``.
        """
        total: dict[str, Any] = {k: 0.0 for k in TIMING_KEYS}
        total.update({"solver_failed": 0, "slack_active": 0, "fallback": 0, "safety_interventions": 0})
        raw: dict[str, float] = {}
        out: dict[str, float] = {}
        per: list[dict[str, Any]] = []
        for s in systems if self.drives else []:
            self.guard.controller = self.controller(s)
            t0 = time.perf_counter()
            cmd, st = self.guard.act(s.obs)  # a controller fault -> safety fallback, counted
            st.setdefault("total_ms", (time.perf_counter() - t0) * 1e3)
            idx = {vid: i for i, vid in enumerate(s.obs.ids)}
            raw.update(cmd)
            before = self.safety.interventions
            out.update(self.safety.filter_many(cmd, idx, s.obs.speed, s.obs.gap, self.dt, max_speeds(s.obs)))
            st["safety_interventions"] = self.safety.interventions - before
            per.append(st)
            for k in TIMING_KEYS:
                total[k] += float(st.get(k, 0.0))
            total["solver_failed"] += int(st.get("solver_failed", 0) or 0)
            total["slack_active"] += int(bool(st.get("slack_active", 0)))
            total["fallback"] += int(st.get("fallback", 0))
            total["safety_interventions"] += st["safety_interventions"]
        total["n_systems"] = len(systems)
        self.last_raw, self.last_stats, self.last_system_stats = raw, total, per
        return out

    def _absorb(self, summ: dict[str, Any], into: dict[str, Any]) -> None:
        """Merge one controller's summary: numbers are summed (counters), except the
        ``<controller name>_*`` keys (settings by convention) and non-numbers, kept."""
        prefix = f"{self.sc.controller.type}_"
        for k, v in summ.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool) and not k.startswith(prefix):
                into[k] = into.get(k, 0) + v
            else:
                into.setdefault(k, v)

    def controller_summary(self) -> dict[str, Any]:
        """The controllers' summaries merged (counters summed over all instances)."""
        ctrl = dict(self._done)
        for c in self.pool.values():
            self._absorb(c.summary(), ctrl)
        if not self.pool and self._probe is not None:  # never acted (controller none)
            self._absorb(self._probe.summary(), ctrl)
        return ctrl


def max_speeds(obs: Any) -> np.ndarray | None:
    """Each vehicle's maxSpeed as SUMO simulates it (``obs.idm`` v0) [m/s], or None."""
    idm = getattr(obs, "idm", None)
    if not idm or len(idm) != len(obs.ids):
        return None
    return np.array([float(p.get("v0", math.inf)) for p in idm])
