"""The run layer: the one step loop, its recorder, its outputs (docs/DESIGN.md).

``run_scenario`` runs a scenario with outputs; ``simulate`` runs the same loop and
returns the tables in memory.
"""

from koopsumo.runtime.loop import SimResult, run_loop, run_scenario, simulate

__all__ = ["SimResult", "run_loop", "run_scenario", "simulate"]
