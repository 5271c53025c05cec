from __future__ import annotations

import os

# as the CLIs do: one BLAS/OpenMP thread per process (small per-step problems)
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "sumo_scenarios"


@pytest.fixture
def small_yaml() -> Path:
    return SCENARIOS / "small.yaml"


@pytest.fixture
def large_yaml() -> Path:
    return SCENARIOS / "large.yaml"
