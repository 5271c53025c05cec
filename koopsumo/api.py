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

This class is a thin wrapper: observe / act / apply are those of
:class:`koopsumo.runtime.network.NetworkControl`, the same pieces that
``python -m koopsumo.run`` uses on your network (:mod:`koopsumo.runtime.loop`).
"""

from __future__ import annotations

from pathlib import Path

from koopsumo.config import Scenario, load_scenario, scenario_from_dict
from koopsumo.errors import ConfigError
from koopsumo.runtime.network import DEFAULT_SPEED_MODE, NetworkControl
from koopsumo.runtime.recorder import TIMING_KEYS

__all__ = ["DEFAULT_SPEED_MODE", "TIMING_KEYS", "KoopsumoController"]


def _scenario(obj: Scenario | str | Path | dict | None) -> Scenario:
    if isinstance(obj, Scenario):
        return obj
    if isinstance(obj, (str, Path)):
        return load_scenario(obj)
    data = dict(obj or {})
    data.setdefault("sumo", {"cav": {"vtype": "cav"}})
    return scenario_from_dict(data)


class KoopsumoController(NetworkControl):
    """koopsumo's controllers for a SUMO simulation that you run yourself.

    Args:
        scenario_or_params: a :class:`~koopsumo.config.Scenario`, a scenario YAML path,
            or a dict with the scenario keys used here: ``controller``
            (``{type, params}``), ``sumo`` (``cav`` rule, ``communication_range`` [m],
            ``lookahead`` [m], ``lanes``, ``class_map``, ``rejoin_hold`` [s]),
            ``safety``, ``dt`` [s], ``seed``. Default: controller ``none``, CAVs = the
            vehicles of vType ``cav``.
        model: a ``trained_models/<name>`` folder; sets ``controller.params.model``.

    Methods (from :class:`~koopsumo.runtime.network.NetworkControl`): ``observe(traci)``
    -> local systems, ``act(systems)`` -> ``{cav_id: speed [m/s]}`` after the guard and
    the safety filter, ``apply(traci, commands)``, ``release_all(traci)``, ``stats()``,
    ``summary()``, ``warnings()``; attributes ``state``, ``controlled``, ``last_raw``.
    """

    def __init__(
        self, scenario_or_params: Scenario | str | Path | dict | None = None, model: str | Path | None = None
    ) -> None:
        sc = _scenario(scenario_or_params)
        if sc.sumo is None:
            raise ConfigError("sumo: required for KoopsumoController; allowed: a sumo section with a cav rule")
        params = dict(sc.controller.params)
        if model is not None:
            params["model"] = str(model)
        super().__init__(sc, params)
