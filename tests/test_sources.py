"""Traffic sources only observe, apply and step (issue 26, item 3): the rows, metrics,
summaries and tables of a run are its recorder's (koopsumo.runtime.records), which
reads the source."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

from koopsumo.config import load_scenario
from koopsumo.runtime import records, sources
from koopsumo.runtime.collect import SessionSource

#: the step loop's interface of a source (koopsumo.runtime.loop._steps), plus what a
#: recorder reads (``state``: a network's traffic state)
STEP_METHODS = {"prepare", "started", "observe", "apply", "extras", "step", "finished"}


def _methods(cls: type) -> set[str]:
    """The methods a class adds to ``object`` (inherited ones included), dunders apart."""
    return {n for n, v in inspect.getmembers(cls, inspect.isfunction) if not n.startswith("__")}


def test_a_traffic_source_has_only_the_step_methods() -> None:
    assert _methods(sources.PlatoonSource) == STEP_METHODS
    assert _methods(sources.NetworkSource) == STEP_METHODS | {"state"}
    assert _methods(SessionSource) <= STEP_METHODS
    # the run's side has what the sources no longer have
    for rec in (records.PlatoonRecorder, records.NetworkRecorder):
        wanted = {"record", "metrics", "fuel_rows", "summary", "write_tables", "resolved_duration"}
        assert wanted <= _methods(rec), rec


def test_the_sources_module_builds_no_table() -> None:
    """No import of what builds rows, tables or metrics (pandas, the metrics, the outputs,
    the recorders) in koopsumo/runtime/sources.py."""
    tree = ast.parse(Path(sources.__file__).read_text())
    imported = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imported |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            imported.add(node.module)
    assert "koopsumo.runtime.network" in imported  # the check reads the real imports
    banned = {"pandas", "koopsumo.metrics", "koopsumo.runtime.outputs", "koopsumo.runtime.recorder"}
    banned |= {"koopsumo.runtime.records", "koopsumo.runtime.summary"}
    assert not imported & banned, imported & banned


def test_the_run_recorder_reads_the_platoon_source(small_yaml: Path) -> None:
    from koopsumo.runtime import simulate

    sc = load_scenario(small_yaml, ["duration=1.2"])
    res = simulate(sc)
    assert isinstance(records.recorder_for(res.source), records.PlatoonRecorder)
    traj = res.trajectories
    assert list(traj.columns) == records.PLATOON_COLUMNS
    n_veh = len(res.source.sim.all_ids)
    assert len(traj) == n_veh * len(res.timings) and len(res.timings) == round(1.2 / sc.dt)
    first = traj[traj["t"] == traj["t"].min()]
    assert first["role"].iloc[0] == "head" and list(first["leader"].iloc[1:]) == list(first["id"].iloc[:-1])
