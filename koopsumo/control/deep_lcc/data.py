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
(``python -m koopsumo.sim.excitation SPEC.json OUT.npz``, :mod:`koopsumo.sim.excitation`:
the simulation layer sits above the controllers, so this module only launches it and
never imports it) and never touches a simulation the caller may have running. The result is cached under
``<cache_dir>/<sha256 of the spec>.npz`` (default ``$KOOPSUMO_CACHE/deep_lcc`` or
``~/.cache/koopsumo/deep_lcc``).
"""

from __future__ import annotations

import hashlib
import json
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
#: the module run in the child process (``main(argv)``: SPEC.json OUT.npz)
COLLECTOR = "koopsumo.sim.excitation"


def default_cache_dir() -> Path:
    root = os.environ.get("KOOPSUMO_CACHE")
    return (Path(root) if root else Path.home() / ".cache" / "koopsumo") / "deep_lcc"


def data_spec(scenario: Any, T: int, v_star: float, seed: int, k_s: float, k_v: float) -> dict[str, Any]:
    """JSON-able description of a data set (the cache key)."""
    order = []
    for rv in scenario.platoon():
        order.append({"role": rv.role, "type": rv.type, **({"idm": rv.idm.model_dump()} if rv.custom else {})})
    return {
        "version": DATA_VERSION,
        "dt": float(scenario.dt),
        "T": int(T),
        "v_star": float(v_star),
        "seed": int(seed),
        "k_s": float(k_s),
        "k_v": float(k_v),
        "order": order,
        "vtypes": scenario.vtypes.model_dump(),
    }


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
        res = subprocess.run(
            [sys.executable, "-m", COLLECTOR, str(spec_path), str(out)], capture_output=True, text=True, timeout=1800
        )
        if res.returncode != 0 or not out.is_file():
            last = (res.stderr.strip().splitlines() or [f"exit status {res.returncode}"])[-1]
            raise SimulationError(f"deep_lcc data collection failed: {last}")
        os.replace(out, path)  # atomic: a killed collection leaves no half file
    print(
        f"deep_lcc: offline data cached in {path} (folder: controller.params.cache_dir, or $KOOPSUMO_CACHE/deep_lcc)",
        file=sys.stderr,
    )
    with np.load(path) as z:
        return {k: z[k] for k in z.files}, path, False
