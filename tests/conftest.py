from __future__ import annotations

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
