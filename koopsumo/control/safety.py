"""Explicit safety filter between the controller and ``vehicle.setSpeed``.

CAVs run in SUMO speed mode 0 (the command is obeyed exactly), so this filter is what
keeps them safe. For a commanded speed ``v_cmd`` of a vehicle with bumper-to-bumper gap
``h`` [m] to a leader at speed ``v_l`` [m/s] it applies, in order:

1. acceleration bounds: ``v + a_min dt <= v_cmd <= v + a_max dt``;
2. the safe speed: the largest speed from which, after a reaction time ``tau``, the
   vehicle can stop behind its leader when both brake at ``b_safe``:
   ``v_safe = -b tau + sqrt(b^2 tau^2 + v_l^2 + 2 b (h' - min_gap))``, with the gap
   ``h'`` predicted one step ahead; this cap wins over the acceleration bound;
3. non-negativity, and a non-finite command is replaced by the safe fallback
   ``min(v, v_safe)`` (hold speed, or brake if holding is unsafe).

Every command the filter changes by more than 1e-6 m/s counts as an intervention.
"""
from __future__ import annotations

import math

import numpy as np


class SafetyFilter:
    def __init__(self, b_safe: float = 4.0, min_gap: float = 2.0, reaction: float = 0.12,
                 a_max: float = 6.0, a_min: float = -8.0, enabled: bool = True) -> None:
        self.b, self.margin, self.tau = b_safe, min_gap, reaction
        self.a_max, self.a_min, self.enabled = a_max, a_min, enabled
        self.interventions = 0
        self.nonfinite = 0

    def safe_speed(self, gap: float, v_leader: float, v: float, dt: float) -> float:
        """Largest safe speed for the coming step [m/s] (inf without a leader)."""
        if not math.isfinite(gap):
            return math.inf
        h_next = gap + dt * (v_leader - v)
        b, tau = self.b, self.tau
        disc = b * b * tau * tau + v_leader * v_leader + 2.0 * b * (h_next - self.margin)
        return max(0.0, -b * tau + math.sqrt(disc)) if disc > 0 else 0.0

    def filter(self, v_cmd: float, v: float, gap: float, v_leader: float, dt: float) -> tuple[float, bool]:
        """Return (applied speed, intervened?)."""
        v_safe = self.safe_speed(gap, v_leader, v, dt)
        if not math.isfinite(v_cmd):
            self.nonfinite += 1
            self.interventions += 1
            return min(v, v_safe), True
        if not self.enabled:
            return max(0.0, v_cmd), False
        out = min(max(v_cmd, v + self.a_min * dt), v + self.a_max * dt)
        out = max(0.0, min(out, v_safe))
        changed = abs(out - v_cmd) > 1e-6
        if changed:
            self.interventions += 1
        return out, changed

    def filter_many(self, commands: dict[str, float], idx: dict[str, int], speed: np.ndarray,
                    gap: np.ndarray, dt: float) -> dict[str, float]:
        """Filter the commands of several vehicles of one chain (head at index 0)."""
        out = {}
        for vid, v_cmd in commands.items():
            i = idx[vid]
            out[vid], _ = self.filter(float(v_cmd), float(speed[i]), float(gap[i]), float(speed[i - 1]), dt)
        return out
