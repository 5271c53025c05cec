"""Persistently exciting runs of a platoon in SUMO: DeeP-LCC's offline data.

The collection procedure of :mod:`koopsumo.control.deep_lcc.data` (what is recorded,
the excitation, the spacing guard) runs here, on the runtime's step loop, because it
needs a SUMO session; the controller launches it in a child process with
``python -m koopsumo.sim.excitation SPEC.json OUT.npz`` (:func:`main`) and caches
the result.
"""

from __future__ import annotations

import json
import math
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.config import Profile, scenario_from_dict
from koopsumo.errors import SimulationError
from koopsumo.idm import equilibrium_gap
from koopsumo.sim.session import SumoSession


class _Sequence(Profile):
    """Head profile ``v_0(t0 + k dt) = v* + eps(k-1)``; ``v*`` up to ``t0`` (the first
    sample's time, set once the session has started)."""

    def __init__(self, v_star: float, eps: np.ndarray, dt: float) -> None:
        self.v, self.eps, self.dt = v_star, eps, dt
        self.t0 = math.inf

    def speed(self, t: float) -> float:
        k = int(round((t - self.t0) / self.dt)) if math.isfinite(self.t0) else 0
        return self.v if k <= 0 else self.v + float(self.eps[min(k - 1, len(self.eps) - 1)])

    def max_speed(self, duration: float) -> float:
        return self.v + 1.0


class _ExcitationLaw:
    """The collection's controller: at sample k < T each CAV's next speed from
    ``w(k)`` plus the spacing guard; nothing at the final sample. The platoon must stay
    whole (a SimulationError, not a sample, otherwise)."""

    def __init__(self, spec: dict[str, Any], ids: list[str], cav: np.ndarray, s_ref: np.ndarray, w: np.ndarray) -> None:
        self.k_s, self.k_v, self.dt = spec["k_s"], spec["k_v"], spec["dt"]
        self.ids, self.cav, self.s_ref, self.w = ids, cav, s_ref, w
        self.k = 0

    def act(self, systems: list[Any]) -> dict[str, float]:
        obs, cav = systems[0].obs, self.cav
        if obs.ids != self.ids:
            raise SimulationError(f"platoon changed during data collection at t={obs.t:.2f} s")
        k, self.k = self.k, self.k + 1
        if k >= len(self.w):
            return {}
        fb = self.k_s * (obs.gap[cav] - self.s_ref) + self.k_v * (obs.speed[cav - 1] - obs.speed[cav])
        acc = self.w[k] + fb
        return {obs.ids[i]: max(0.0, float(obs.speed[i] + self.dt * acc[j])) for j, i in enumerate(cav)}


def collect(spec: dict[str, Any], folder: Path) -> dict[str, np.ndarray]:
    """Run the collection in this process (it starts its own libsumo simulation), on the
    one step loop: the excitation law and the sample recorder (:mod:`koopsumo.runtime.collect`)."""
    from koopsumo.runtime.collect import SampleRecorder, SessionSource, run_pair

    T, dt, v_star = spec["T"], spec["dt"], spec["v_star"]
    sc = scenario_from_dict(
        {
            "name": "deep_lcc_data",
            "seed": spec["seed"],
            "dt": dt,
            "duration": (T + 2) * dt,
            "initial_speed": v_star,
            "vtypes": spec["vtypes"],
            "vehicles": {"order": spec["order"]},
            "head": {"type": "constant", "v0": v_star},
            "outputs": {"fcd": False, "parquet": False, "plots": False},
        }
    )
    rng = np.random.default_rng(spec["seed"])
    platoon = sc.platoon()
    is_cav = np.array([False] + [rv.role == "cav" for rv in platoon])
    cav = np.flatnonzero(is_cav)
    s_ref = np.array([equilibrium_gap(platoon[i - 1].idm, v_star) for i in cav])
    w = rng.uniform(-1.0, 1.0, (T, len(cav)))
    eps = rng.uniform(-1.0, 1.0, T)
    sim = SumoSession(sc, folder, fcd_path=None, history=2)
    sim.profile = seq = _Sequence(v_star, eps, dt)

    def started() -> None:
        seq.t0 = sim.time
        sim.take_control([sim.all_ids[i] for i in cav])

    rec = SampleRecorder(T + 1, len(is_cav))  # T + 1 samples, T steps: the last only observed
    run_pair(SessionSource(sim, T + 1, started, step_last=False), _ExcitationLaw(spec, sim.all_ids, cav, s_ref, w), rec)
    if sim.collisions:
        raise SimulationError(f"{sim.collisions} collision(s) during data collection")
    v, h = rec.v, rec.h
    lag = float(np.max(np.abs(v[1:, 0] - v_star - eps)))
    if lag > 1e-6:  # the pairing of eps(j) with the head speed at j+1 is what the controller assumes
        raise SimulationError(f"data collection: head speed does not follow eps (max error {lag:.3g} m/s)")
    gap_min = float(np.nanmin(h[:, 1:]))
    if not math.isfinite(gap_min) or gap_min < 2.0:
        raise SimulationError(f"data collection drove a gap down to {gap_min:.2f} m")
    return {"u": rec.accel[1:, cav], "eps": eps, "v": v[:T], "h": h[:T], "is_cav": is_cav}


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    spec = json.loads(Path(args[0]).read_text())
    out = Path(args[1])
    with tempfile.TemporaryDirectory(prefix="sumo_", dir=out.parent) as tmp:
        arrays: dict[str, Any] = collect(spec, Path(tmp))  # Any: savez's stub types ** as its own bool flag
    np.savez(out, **arrays)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
