"""observe → act → apply on a user's SUMO network (any ``traci`` or ``libsumo`` module).

:class:`NetworkControl` is the user's-network half of the step loop: the
:class:`~koopsumo.sim.systems.TrafficReader` finds the local systems, the
:class:`~koopsumo.runtime.pool.ControllerPool` runs the guarded controllers and the
safety filter, and :meth:`NetworkControl.apply` commands / releases the CAVs. The run
loop (:mod:`koopsumo.runtime.loop`) and :class:`koopsumo.api.KoopsumoController`
(your own loop) both use it.

What ``apply`` does with CAVs: a CAV with a command is put in speed mode 0 (SUMO obeys
the command exactly; the safety filter in ``act`` keeps it safe) and gets
``vehicle.setSpeed``; a CAV that was controlled and has no command this step (it left
its system: lane change, no leader, lane end, junction ahead, end of route) is released
with ``setSpeed(-1)`` and its previous speed mode, i.e. SUMO drives it again.
"""

from __future__ import annotations

from typing import Any

from koopsumo.errors import SimulationError
from koopsumo.runtime.pool import ControllerPool
from koopsumo.sim.systems import LocalSystem, TrafficReader, TrafficState

#: SUMO's default speed mode (all checks on), restored when a CAV is released
DEFAULT_SPEED_MODE = 31


class NetworkControl:
    """Local systems, their controllers and the CAV hand-over on a user's network.

    Args:
        sc: a validated scenario with a ``sumo`` section.
        params: controller parameters (default: the scenario's).
        controller: a controller object for the first system (default: built here);
            further systems get new instances sharing its loaded model.
    """

    def __init__(self, sc: Any, params: dict[str, Any] | None = None, controller: Any = None) -> None:
        self.sc, self.dt = sc, float(sc.dt)
        self.reader = TrafficReader(sc.sumo, sc.seed, {"car": sc.vtypes.car.length, "truck": sc.vtypes.truck.length})
        self.pool = ControllerPool(sc, params, controller)  # ConfigError now, before anything runs
        self.params = self.pool.params
        self.drives = self.pool.drives
        self.safety = self.pool.safety
        self.guard = self.pool.guard
        self._controlled: dict[str, int] = {}  # CAV id -> speed mode to restore
        self._t: float | None = None
        self._systems: list[LocalSystem] = []
        self._prev: dict[str, tuple[str, ...]] = {}
        self.state: TrafficState | None = None
        self.counts = {
            "systems_formed": 0,
            "systems_dissolved": 0,
            "system_membership_changes": 0,
            "cav_takeovers": 0,
            "cav_releases": 0,
        }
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
                raise SimulationError(
                    f"SUMO runs step-length {step} s but the scenario's dt is {self.dt} s; "
                    f"allowed: start SUMO with --step-length {self.dt}"
                )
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
            1 for k, ids in now.items() if k in self._prev and self._prev[k] != ids
        )
        self.pool.retire(gone)
        self._prev = now

    # ---- act -------------------------------------------------------------------------
    def act(self, systems: list[LocalSystem]) -> dict[str, float]:
        """Speed commands for the coming step [m/s], per CAV id, after the safety filter
        (see :meth:`koopsumo.runtime.pool.ControllerPool.act`)."""
        return self.pool.act(systems)

    @property
    def last_raw(self) -> dict[str, float]:
        return self.pool.last_raw

    @property
    def last_stats(self) -> dict[str, Any]:
        return self.pool.last_stats

    def stats(self) -> dict[str, Any]:
        """Diagnostics of the last ``act``: timings [ms] summed over systems, counts."""
        return dict(self.pool.last_stats)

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
        ctrl = self.pool.controller_summary()
        r = self.reader
        return {
            **self.counts,
            "controllers_created": self.pool.controllers_created,
            **self.guard.summary(),
            "cav_releases_by_reason": dict(self.releases_by_reason),
            "lane_changes": r.lane_changes,
            "lane_changes_cav": r.lane_changes_cav,
            "vehicles_seen": r.n_seen,
            "cavs_seen": r.n_cav,
            "class_fallbacks": {k: dict(v) for k, v in r.fallbacks.items()},
            "solver_failures": int(ctrl.pop("solver_failures", 0)),
            "solves": int(ctrl.pop("solves", 0)),
            "controller_summary": ctrl,
        }

    def warnings(self) -> list[str]:
        """Human-readable warnings (no vehicle or no CAV in the whole run, vehicles
        without a trained model class, a ``vtypes`` block that disagrees with the
        network's vTypes, ...). No CAV is no warning where ``sumo.cav.share`` is 0 (asked for)."""
        out = vtype_disagreements(self.sc, self.reader.info)
        if self.reader.n_seen == 0:
            out.append("no vehicle was in the network during the run: every metric is empty; check the routes")
        elif self.reader.n_cav == 0 and self.sc.sumo.cav.share != 0:
            out.append(
                f"none of the {self.reader.n_seen} vehicles was a CAV (sumo.cav matched none of them): "
                "the controller never acted; check sumo.cav against the routes' vTypes"
            )
        for key, v in self.reader.fallbacks.items():
            vclass, vtype = key.split("/", 1)
            out.append(
                f"vClass {vclass!r} (vType {vtype!r}, length {v['length']:.2f} m) has no trained "
                f"model class: {v['n']} vehicle(s) treated as the nearest type by length, "
                f"{v['as']!r}; set sumo.class_map to choose"
            )
        return out


#: IDM keys compared between a scenario's ``vtypes`` and the network's vTypes
_IDM_KEYS = ("a", "b", "s0", "T", "v0")


def vtype_disagreements(sc: Any, info: dict[str, Any]) -> list[str]:
    """Warnings where the scenario sets ``vtypes`` and a vType the network simulates for
    that model class has other IDM parameters: every controller reads the network's own
    (``obs.idm``), so the block changes nothing there but is almost surely a mistake."""
    if "vtypes" not in getattr(sc, "model_fields_set", set()):
        return []
    seen: dict[tuple[str, str], dict[str, float]] = {}
    for v in info.values():
        seen.setdefault((v.model_class, v.sumo_type), v.idm)
    out = []
    for (cls, typ), idm in sorted(seen.items()):
        mine = getattr(sc.vtypes, cls, None)
        if mine is None:
            continue
        diff = [
            f"{k} {getattr(mine, k):g} vs {idm[k]:g}" for k in _IDM_KEYS if abs(float(getattr(mine, k)) - idm[k]) > 1e-6
        ]
        if diff:
            out.append(
                f"vtypes.{cls} disagrees with the network's vType {typ!r} ({', '.join(diff)}); controllers use "
                "the network's vTypes, so remove the vtypes block or make it agree"
            )
    return out
