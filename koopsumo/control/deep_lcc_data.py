"""DeeP-LCC's offline data, collected in SUMO and cached on disk.

The platoon of the scenario (same order, roles, vTypes, per-vehicle overrides) drives
near equilibrium at ``v*`` on its own single-lane road. Every step k (dt, T steps):

* each CAV gets an i.i.d. acceleration ``w ~ U[-1, 1]`` m/s^2 (persistently exciting)
  plus a weak spacing guard ``k_s (h - s*) + k_v (v_l - v)`` (default k_s = 0.03 1/s^2,
  k_v = 0.3 1/s): open-loop random accelerations make the CAV's spacing a double random
  walk (std of order 100 m over 1200 steps at dt = 0.12 s), which in SUMO ends in a
  collision or an empty road. The reference's OVM had no collisions to fear. Set both
  gains to 0 for the reference's open-loop data. The recorded input is the realised
  acceleration, so the data stay an input/output trajectory of the platoon.
* the head drives at ``v_0(k+1) = v* + eps(k)``, ``eps ~ U[-1, 1]`` m/s.

Sample j pairs ``u(j)`` (CAV accelerations over (j, j+1] [m/s^2]), ``eps(j) = v_0(j+1)
- v*`` [m/s] and the raw state at j (speeds, gaps); the controller turns the raw state
into errors with its spacing policy. As in the reference, the head speed of step j+1
belongs to sample j.

libsumo runs one simulation per process, so the collection runs in a child process
(``python -m koopsumo.control.deep_lcc_data SPEC.json OUT.npz``) and never touches a
simulation the caller may have running. The result is cached under
``<cache_dir>/<sha256 of the spec>.npz`` (default ``$KOOPSUMO_CACHE/deep_lcc`` or
``~/.cache/koopsumo/deep_lcc``).
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.errors import SimulationError

#: bump when the collection procedure changes, so old caches are not reused
DATA_VERSION = 1


def default_cache_dir() -> Path:
    root = os.environ.get("KOOPSUMO_CACHE")
    return (Path(root) if root else Path.home() / ".cache" / "koopsumo") / "deep_lcc"


def data_spec(scenario: Any, T: int, v_star: float, seed: int, k_s: float, k_v: float) -> dict[str, Any]:
    """JSON-able description of a data set (the cache key)."""
    order = []
    for rv in scenario.platoon():
        order.append({"role": rv.role, "type": rv.type,
                      **({"idm": rv.idm.model_dump()} if rv.custom else {})})
    return {"version": DATA_VERSION, "dt": float(scenario.dt), "T": int(T), "v_star": float(v_star),
            "seed": int(seed), "k_s": float(k_s), "k_v": float(k_v), "order": order,
            "vtypes": scenario.vtypes.model_dump()}


def spec_key(spec: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:20]


def load_or_collect(spec: dict[str, Any], cache_dir: Path | None = None) -> tuple[dict[str, np.ndarray], Path, bool]:
    """The data set of ``spec``: from the cache, or collected in a child process.

    Returns:
        (arrays, path, from_cache). arrays: ``u`` (T, m), ``eps`` (T,), ``v`` (T, n+1),
        ``h`` (T, n+1) (head first; gap of the head is nan), ``is_cav`` (n+1,).
    """
    folder = Path(cache_dir) if cache_dir else default_cache_dir()
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{spec_key(spec)}.npz"
    if path.is_file():
        with np.load(path) as z:
            return {k: z[k] for k in z.files}, path, True
    with tempfile.TemporaryDirectory(prefix="deep_lcc_", dir=folder) as tmp:
        spec_path = Path(tmp) / "spec.json"
        spec_path.write_text(json.dumps(spec))
        out = Path(tmp) / "data.npz"
        res = subprocess.run([sys.executable, "-m", "koopsumo.control.deep_lcc_data", str(spec_path), str(out)],
                             capture_output=True, text=True, timeout=1800)
        if res.returncode != 0 or not out.is_file():
            last = (res.stderr.strip().splitlines() or [f"exit status {res.returncode}"])[-1]
            raise SimulationError(f"deep_lcc data collection failed: {last}")
        os.replace(out, path)  # atomic: a killed collection leaves no half file
    print(f"deep_lcc: offline data cached in {path} (folder: controller.params.cache_dir, "
          "or $KOOPSUMO_CACHE/deep_lcc)", file=sys.stderr)
    with np.load(path) as z:
        return {k: z[k] for k in z.files}, path, False


class _Sequence:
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


def collect(spec: dict[str, Any], folder: Path) -> dict[str, np.ndarray]:
    """Run the collection in this process (it starts its own libsumo simulation)."""
    from koopsumo.config import equilibrium_gap, scenario_from_dict
    from koopsumo.sim.session import SumoSession

    T, dt, v_star = spec["T"], spec["dt"], spec["v_star"]
    sc = scenario_from_dict({
        "name": "deep_lcc_data", "seed": spec["seed"], "dt": dt, "duration": (T + 2) * dt,
        "initial_speed": v_star, "vtypes": spec["vtypes"], "vehicles": {"order": spec["order"]},
        "head": {"type": "constant", "v0": v_star},
        "outputs": {"fcd": False, "parquet": False, "plots": False}})
    rng = np.random.default_rng(spec["seed"])
    platoon = sc.platoon()
    is_cav = np.array([False] + [rv.role == "cav" for rv in platoon])
    cav = np.flatnonzero(is_cav)
    s_ref = np.array([equilibrium_gap(platoon[i - 1].idm, v_star) for i in cav])
    w = rng.uniform(-1.0, 1.0, (T, len(cav)))
    eps = rng.uniform(-1.0, 1.0, T)
    n1 = len(is_cav)
    v = np.zeros((T + 1, n1))
    h = np.zeros((T + 1, n1))
    a_real = np.zeros((T + 1, n1))
    sim = SumoSession(sc, folder, fcd_path=None, history=2)
    sim.profile = _Sequence(v_star, eps, dt)
    with sim:
        sim.profile.t0 = sim.time
        sim.take_control([sim.all_ids[i] for i in cav])
        for k in range(T + 1):
            obs = sim.observe()
            if obs.ids != sim.all_ids:
                raise SimulationError(f"platoon changed during data collection at t={obs.t:.2f} s")
            v[k], h[k], a_real[k] = obs.speed, obs.gap, obs.accel
            if k == T:
                break
            fb = spec["k_s"] * (obs.gap[cav] - s_ref) + spec["k_v"] * (obs.speed[cav - 1] - obs.speed[cav])
            acc = w[k] + fb
            sim.apply({obs.ids[i]: max(0.0, float(obs.speed[i] + dt * acc[j])) for j, i in enumerate(cav)})
            sim.step()
        if sim.collisions:
            raise SimulationError(f"{sim.collisions} collision(s) during data collection")
    lag = float(np.max(np.abs(v[1:, 0] - v_star - eps)))
    if lag > 1e-6:  # the pairing of eps(j) with the head speed at j+1 is what the controller assumes
        raise SimulationError(f"data collection: head speed does not follow eps (max error {lag:.3g} m/s)")
    gap_min = float(np.nanmin(h[:, 1:]))
    if not math.isfinite(gap_min) or gap_min < 2.0:
        raise SimulationError(f"data collection drove a gap down to {gap_min:.2f} m")
    return {"u": a_real[1:, cav], "eps": eps, "v": v[:T], "h": h[:T], "is_cav": is_cav}


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    spec = json.loads(Path(args[0]).read_text())
    out = Path(args[1])
    with tempfile.TemporaryDirectory(prefix="sumo_", dir=out.parent) as tmp:
        arrays = collect(spec, Path(tmp))
    np.savez(out, **arrays)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
