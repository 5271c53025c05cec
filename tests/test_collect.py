"""Data-set runs on the one step loop (koopsumo.runtime.collect, issue 26): a source that
only observes, applies and steps a real SUMO session, a controller and a recorder."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from koopsumo.config import scenario_from_dict
from koopsumo.runtime.collect import NoControl, SampleRecorder, SessionSource, run_pair
from koopsumo.runtime.loop import run_loop
from koopsumo.runtime.signals import SignalState
from koopsumo.sim.session import SumoSession

pytest.importorskip("libsumo")


def _session(folder: Path, duration: float = 3.0) -> SumoSession:
    folder.mkdir(parents=True, exist_ok=True)
    sc = scenario_from_dict(
        {"duration": duration, "vehicles": {"order": [{"role": "hdv"}, {"role": "hdv"}]}, "outputs": {"fcd": False}}
    )
    return SumoSession(sc, folder)


def test_the_last_sample_is_observed_not_stepped_past(tmp_path: Path) -> None:
    sim = _session(tmp_path)
    times: list[float] = []
    step = sim.step

    def counted() -> None:  # the real step, its time noted
        step()
        times.append(sim.time)

    sim.step = counted  # type: ignore[method-assign]
    src = SessionSource(sim, 6, started=lambda: times.append(sim.time), step_last=False)
    rec = SampleRecorder(6, len(sim.all_ids))
    run_pair(src, NoControl(), rec)
    assert rec.k == 6 and np.all(rec.v[:, 0] > 0)  # six samples of the whole chain
    assert np.diff(times) == pytest.approx([sim.dt] * 5)  # five SUMO steps after the start, not six


class _FailsAtStep3:
    def __init__(self) -> None:
        self.k = 0

    def act(self, systems: list) -> dict[str, float]:
        self.k += 1
        if self.k == 3:
            raise ValueError("controller broke at step 3")
        return {}


def test_a_data_set_run_raises_what_a_controller_run_keeps_as_partial(tmp_path: Path) -> None:
    rec = SampleRecorder(25, 3)
    with pytest.raises(ValueError, match="step 3"):
        run_pair(SessionSource(_session(tmp_path / "a")), _FailsAtStep3(), rec)
    assert rec.k == 2
    # the same failure in a run's loop (partial=True) ends it early, with what it has
    rec = SampleRecorder(25, 3)
    err = run_loop(SessionSource(_session(tmp_path / "b")), rec, SignalState(), False, controller=_FailsAtStep3())
    assert err == "ValueError: controller broke at step 3" and rec.k == 2
