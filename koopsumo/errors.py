"""User-facing errors: one line, exit status 2, nothing written."""

from __future__ import annotations


class KoopsumoError(Exception):
    """An error caused by the user's input (scenario, data, model file).

    The CLI prints ``error: <message>`` on one line and exits with status 2.
    """


class ConfigError(KoopsumoError):
    """A scenario or configuration value is wrong. Message names key, value, allowed."""


class DataError(KoopsumoError):
    """A data, trace or model file is missing, truncated or malformed."""


class SimulationError(KoopsumoError):
    """SUMO failed to start or ended in a way the run cannot continue from."""
