"""The models' response to a leader-speed step against the generator's IDM drivers (issue 14).

``experiments/diagnose_adapkooppc.py --step-only --drivers GENERATOR_YAML`` compares the
model's 10-step speed response to a +1 m/s leader step (from s = 0, decoded by C) with
the linearised IDM of every IDM driver of the generator (its own parameters, at
equilibrium at 5-30 m/s). Goal: within 30 % of the drivers' median. AdapKoopnet-K3 was
trained with excitation data (leaders whose future the history does not foretell) and
meets it; AdapKoopnet-K (trained on smooth leaders only) does not, which shows the check
discriminates.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from koopsumo.models.loader import load_model
from koopsumo.predictor.linear_idm import LinearIdmKoopman

ROOT = Path(__file__).resolve().parents[1]


def _diagnose():
    spec = importlib.util.spec_from_file_location(
        "diagnose_adapkooppc", ROOT / "experiments" / "diagnose_adapkooppc.py"
    )
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def reference() -> float:
    ref = _diagnose().driver_responses(str(ROOT / "experiments" / "data" / "sumo_generator_wide.yaml"), 0.12, 40)
    assert len(ref) > 100 and np.all(ref > 0)
    return float(np.median(ref))


def test_step_response_of_the_linearised_idm() -> None:
    """From s = 0 with the leader at +1 m/s: the gap opens by dt per step at first and the
    follower's speed rises monotonically toward the leader's."""
    r = _diagnose().step_response(LinearIdmKoopman({"a": 1.13, "b": 4.0, "s0": 8.16, "T": 1.13, "v0": 35.96}))
    assert r[0, 0] == pytest.approx(0.12) and np.all(np.diff(r[:, 1]) > 0) and 0.0 < r[-1, 1] < 1.0


def test_k3_meets_the_30_percent_goal_and_k_does_not(reference: float) -> None:
    d = _diagnose()
    k3 = d.step_response(load_model(ROOT / "trained_models" / "AdapKoopnet-K3"))[-1, 1]
    k = d.step_response(load_model(ROOT / "trained_models" / "AdapKoopnet-K"))[-1, 1]
    assert abs(k3 / reference - 1.0) <= 0.30, (k3, reference)
    assert abs(k / reference - 1.0) > 0.30, (k, reference)
