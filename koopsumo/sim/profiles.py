"""Head-vehicle speed profiles v0(t) [m/s] of a scenario.

The profiles live beside their schema in :mod:`koopsumo.config.heads` (one registry of
head types); this module builds the one a scenario names.
"""

from __future__ import annotations

from koopsumo.config import Scenario
from koopsumo.config.heads import Brake, Constant, Profile, RandomAccel, Sinusoid, Trace, load_trace  # noqa: F401


def make_profile(sc: Scenario) -> Profile:
    """Build the head profile of a validated :class:`koopsumo.config.Scenario`."""
    return sc.head.profile(sc)
