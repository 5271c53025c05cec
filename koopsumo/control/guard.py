"""The controller guard: no fault of a controller stops a run, and nothing else is caught.

:class:`ControllerGuard` wraps ``controller.act``. It catches the controller's own
exceptions (``Exception`` and its subclasses) and nothing more: ``KeyboardInterrupt``
and the run's signal exception (:class:`koopsumo.runtime.signals.RunInterrupted`)
derive from ``BaseException`` and pass through, so a SIGTERM or Ctrl-C that arrives
while the controller computes ends the run (marked partial) instead of becoming a
"controller error" that the fallback papers over.
"""

from __future__ import annotations

from typing import Any

import numpy as np


class ControllerGuard:
    """Runs ``controller.act`` so that no fault of the controller stops the run.

    A non-finite observation (speed, gap or history of any vehicle), an exception in
    the controller, or a non-finite command makes every CAV's command ``nan`` for this
    step; the safety filter then applies its fallback (hold the current speed, capped by
    the safe speed). Each case is counted; the first message is kept for metrics.json.
    """

    def __init__(self, controller: Any) -> None:
        self.controller = controller
        self.counts = {
            "controller_errors": 0,
            "nonfinite_observations": 0,
            "nonfinite_commands": 0,
            "unknown_command_ids": 0,
        }
        self.first_error: str | None = None

    def act(self, obs: Any) -> tuple[dict[str, float], dict[str, Any]]:
        """(commands per CAV id [m/s], the controller's stats) for one observation."""
        cavs = [vid for vid, c in zip(obs.ids, obs.is_cav, strict=False) if c]
        fallback = {vid: float("nan") for vid in cavs}
        finite = (
            np.all(np.isfinite(obs.speed))
            and np.all(np.isfinite(obs.gap[1:]))
            and np.all(np.isfinite(obs.accel))
            and np.all(np.isfinite(obs.history[1:]))
        )
        if not finite:
            self.counts["nonfinite_observations"] += 1
            self._note(f"non-finite observation at t={obs.t:.2f} s")
            return fallback, {"fallback": 1}
        try:
            commands = dict(self.controller.act(obs))
            stats = dict(self.controller.stats())
            commands = {vid: _number(v) for vid, v in commands.items()}
        except (Exception, SystemExit) as exc:  # the controller's own fault only (SystemExit too): fall back
            self.counts["controller_errors"] += 1
            text = str(exc).splitlines()[0] if str(exc) else ""
            self._note(f"t={obs.t:.2f} s: {type(exc).__name__}: {text}")
            return fallback, {"fallback": 1}
        known = set(obs.ids)
        unknown = [vid for vid in commands if vid not in known]
        if unknown:  # a command for a vehicle that is not there: ignored, counted
            self.counts["unknown_command_ids"] += len(unknown)
            self._note(f"t={obs.t:.2f} s: command for {unknown[0]!r}, which is not a vehicle of this system")
        cav_set = set(cavs)
        commands = {vid: v for vid, v in commands.items() if vid in cav_set}
        bad = [vid for vid, v in commands.items() if not np.isfinite(v)]
        if bad:
            self.counts["nonfinite_commands"] += 1
            self._note(f"non-finite command for {bad[0]} at t={obs.t:.2f} s")
            stats["fallback"] = 1
        return commands, stats

    def _note(self, msg: str) -> None:
        """Keep the first message."""
        if self.first_error is None:
            self.first_error = msg

    def summary(self) -> dict[str, Any]:
        return {**self.counts, "controller_first_error": self.first_error}


def _number(v: Any) -> float:
    """A command as a float; TypeError for anything that is not a real number (a string,
    None, a bool), which the guard counts as the controller's error."""
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
        raise TypeError(f"act() returned {v!r} ({type(v).__name__}) as a speed; allowed: a number in m/s")
    return float(v)
