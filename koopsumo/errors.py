"""User-facing errors: one line, exit status 2, nothing written."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import TypeVar, cast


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


MainT = TypeVar("MainT", bound=Callable[..., int])


def exit_on_bad_input(main: MainT) -> MainT:
    """Wrap a command's ``main(argv) -> int``: a :class:`KoopsumoError` becomes one line
    ``error: <message>`` on stderr and exit status 2 (the CLI's contract)."""

    @functools.wraps(main)
    def wrapped(argv: list[str] | None = None) -> int:
        try:
            return main(argv)
        except KoopsumoError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2

    return cast(MainT, wrapped)
