"""Explicit safety filter between the controller and ``vehicle.setSpeed``.

CAVs run in SUMO speed mode 0 (the command is obeyed exactly), so this filter is what
keeps them safe. For a commanded speed ``v_cmd`` of a vehicle at speed ``v`` with
bumper-to-bumper gap ``h`` [m] to a leader at speed ``v_l`` [m/s] it applies, in order:

1. acceleration bounds: ``v + a_min dt <= v_cmd <= v + a_max dt`` (kinds
   ``braking_cap`` / ``accel_cap``), then the vehicle's own maxSpeed where the caller
   gives it (kind ``speed_cap``: SUMO obeys ``setSpeed`` above a vType's maxSpeed, and
   brakes a released vehicle back under it at its emergency deceleration);
2. the safe speed: the largest speed from which, after a reaction time ``tau``, the
   vehicle can stop behind its leader when both brake at ``b_safe``:
   ``v_safe = -b tau + sqrt(b^2 tau^2 + v_l^2 + 2 b (h' - min_gap))``, with the gap
   ``h'`` predicted one step ahead (kind ``gap_cap``). When reaching ``v_safe`` in one
   step needs harder braking than ``a_min``, the filter brakes at ``a_min`` (kind
   ``braking_cap``), unless braking at ``a_min`` cannot avoid a collision even with a
   leader that brakes at ``b_safe``; only then it applies ``v_safe`` (kind ``emergency``);
3. non-negativity (kind ``standstill_clip`` when clipping a negative command is the only
   change), and a non-finite command is replaced by the safe fallback
   ``min(v, v_safe)`` within the braking bound (kind ``nonfinite``).

Every command changed by more than 1e-6 m/s counts as one intervention, of exactly one
kind (the strongest: nonfinite, emergency, gap_cap, braking_cap, speed_cap, accel_cap,
standstill_clip). ``summary()`` gives the totals by kind for metrics.json, and
``last_kinds`` the kind per vehicle of the last ``filter_many`` call.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from koopsumo.control.envelope import braking_speed

KINDS = ("standstill_clip", "accel_cap", "speed_cap", "braking_cap", "gap_cap", "emergency", "nonfinite")
#: the smallest gap [m] that still counts as "no collision" in the emergency test
EMERGENCY_MARGIN = 0.5


class SafetyFilter:
    def __init__(
        self,
        b_safe: float = 4.0,
        min_gap: float = 2.0,
        reaction: float = 0.12,
        a_max: float = 6.0,
        a_min: float = -8.0,
        enabled: bool = True,
    ) -> None:
        self.b, self.margin, self.tau = b_safe, min_gap, reaction
        self.a_max, self.a_min, self.enabled = a_max, a_min, enabled
        self.counts = {k: 0 for k in KINDS}
        self.last_kinds: dict[str, str] = {}

    @property
    def interventions(self) -> int:
        """All interventions, every kind."""
        return int(sum(self.counts.values()))

    @property
    def nonfinite(self) -> int:
        return int(self.counts["nonfinite"])

    def safe_speed(self, gap: float, v_leader: float, v: float, dt: float) -> float:
        """Largest safe speed for the coming step [m/s] (inf without a leader)."""
        if not math.isfinite(gap):
            return math.inf
        return braking_speed(gap + dt * (v_leader - v), v_leader, self.b, self.tau, self.margin)

    def unavoidable(self, v_next: float, v: float, gap: float, v_leader: float, dt: float) -> bool:
        """True when commanding ``v_next`` and then braking at ``a_min`` ends closer than
        EMERGENCY_MARGIN to a leader that brakes at ``b_safe``."""
        if not math.isfinite(gap):
            return False
        h_next = gap + dt * (v_leader - 0.5 * (v + v_next))
        stop_self = v_next * self.tau + v_next * v_next / (2.0 * abs(self.a_min))
        stop_lead = v_leader * v_leader / (2.0 * self.b)
        return h_next + stop_lead - stop_self < EMERGENCY_MARGIN

    def filter(
        self, v_cmd: float, v: float, gap: float, v_leader: float, dt: float, v_top: float = math.inf
    ) -> tuple[float, bool]:
        """Return (applied speed, intervened?)."""
        out, kind = self.filter_kind(v_cmd, v, gap, v_leader, dt, v_top)
        return out, kind is not None

    def filter_kind(
        self, v_cmd: float, v: float, gap: float, v_leader: float, dt: float, v_top: float = math.inf
    ) -> tuple[float, str | None]:
        """Return (applied speed, intervention kind or None); ``v_top`` the vehicle's maxSpeed."""
        v_safe = self.safe_speed(gap, v_leader, v, dt)
        v_brake = max(0.0, v + self.a_min * dt)
        if not math.isfinite(v_cmd):
            out = min(v, v_safe)
            if out < v_brake and not self.unavoidable(v_brake, v, gap, v_leader, dt):
                out = v_brake
            self.counts["nonfinite"] += 1
            return out, "nonfinite"
        if not self.enabled:
            return max(0.0, v_cmd), None
        out, kind = v_cmd, None
        if out > v + self.a_max * dt:
            out, kind = v + self.a_max * dt, "accel_cap"
        elif out < v + self.a_min * dt:
            out, kind = v + self.a_min * dt, "braking_cap"
        if out > v_top:
            out, kind = max(v_top, v + self.a_min * dt), "speed_cap"
        if out > v_safe:
            if v_safe >= v_brake - 1e-9:
                out, kind = v_safe, "gap_cap"
            elif self.unavoidable(v_brake, v, gap, v_leader, dt):
                out, kind = v_safe, "emergency"
            else:
                out, kind = v_brake, "braking_cap"
        if out < 0.0:
            out, kind = 0.0, kind or "standstill_clip"
        if kind is None or abs(out - v_cmd) <= 1e-6:  # every change above names its kind
            return out, None
        self.counts[kind] += 1
        return out, kind

    def filter_many(
        self,
        commands: dict[str, float],
        idx: dict[str, int],
        speed: np.ndarray,
        gap: np.ndarray,
        dt: float,
        v_top: np.ndarray | None = None,
    ) -> dict[str, float]:
        """Filter the commands of several vehicles of one chain (head at index 0);
        ``v_top`` the vehicles' maxSpeed [m/s], same order (None: no speed cap).

        Each vehicle's leader is the one before it in the chain (``speed[i - 1]``),
        whatever the order of ``commands``; the chain's first vehicle has no leader in
        it, so its own speed stands for its leader's (never the chain's last vehicle,
        which ``speed[-1]`` would be)."""
        out: dict[str, float] = {}
        self.last_kinds = {}
        for vid, v_cmd in commands.items():
            i = idx[vid]
            top = math.inf if v_top is None else float(v_top[i])
            v_lead = float(speed[i - 1]) if i > 0 else float(speed[i])
            out[vid], kind = self.filter_kind(float(v_cmd), float(speed[i]), float(gap[i]), v_lead, dt, top)
            if kind is not None:
                self.last_kinds[vid] = kind
        return out

    def summary(self) -> dict[str, Any]:
        """Totals for metrics.json: ``safety_interventions`` and one count per kind."""
        out: dict[str, Any] = {"safety_interventions": self.interventions, "safety_nonfinite_commands": self.nonfinite}
        out.update({f"safety_{k}": int(v) for k, v in self.counts.items() if k != "nonfinite"})
        return out
