"""adapkooppc's per-vehicle driver parameters and spacing lines, looked up without
rebuilding them: the reference speed asks for the driver of every vehicle ahead of
every CAV each step (at 1000 vehicles, some 700 look-ups per step)."""

from __future__ import annotations

from typing import Any

import numpy as np

from koopsumo.idm import IdmParams, as_idm
from koopsumo.observation import Observation


class Drivers:
    """``driver(obs, i)``: IdmParams of vehicle ``i`` as SUMO simulates it (``obs.idm``),
    else its model class's (``vtype_idm``). ``lines(p)``: the (4,) spacing lines
    ``[lo0, loT, hi0, hiT]`` of driver ``p`` under ``policy``.

    Both are cached: a vehicle's IdmParams while its ``obs.idm`` entry is the same (the
    same object, as a SUMO session passes, or an equal mapping, as a network's source
    rebuilds), a driver's lines per value, and by identity for the same IdmParams object
    (no hash of its fields per call)."""

    def __init__(self, vtype_idm: dict[str, Any], policy: Any) -> None:
        self.vtype_idm, self.policy = vtype_idm, policy
        self._by_value: dict[IdmParams, np.ndarray] = {}
        self._by_id: dict[int, tuple[IdmParams, np.ndarray]] = {}  #: id(driver) -> (driver, lines)
        self._seen: dict[str, tuple[Any, IdmParams]] = {}  #: vehicle id -> (its obs.idm entry, IdmParams)

    def driver(self, obs: Observation, i: int) -> IdmParams:
        if i < len(obs.idm) and obs.idm[i]:
            d, vid = obs.idm[i], obs.ids[i]
            hit = self._seen.get(vid)
            if hit is not None and (hit[0] is d or hit[0] == d):
                return hit[1]
            if len(self._seen) > 4 * len(obs.ids) + 64:  # vehicles that left
                self._seen.clear()
            p = as_idm(d)
            self._seen[vid] = (d, p)
            return p
        return as_idm(self.vtype_idm.get(obs.vtype[i], self.vtype_idm["car"]))

    def lines(self, p: IdmParams) -> np.ndarray:
        hit = self._by_id.get(id(p))
        if hit is not None and hit[0] is p:
            return hit[1]
        lines = self._by_value.get(p)
        if lines is None:  # not setdefault: its argument would be computed on every call
            lines = self._by_value[p] = self.policy.lines([p])[0]
        if len(self._by_id) > 4096:
            self._by_id.clear()
        self._by_id[id(p)] = (p, lines)
        return lines
