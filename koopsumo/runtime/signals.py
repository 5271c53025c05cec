"""SIGTERM / SIGINT / SIGHUP / SIGQUIT during a run: always honoured, never swallowed.

While a run steps, :func:`catch_signals` replaces the handlers of these signals
(in the main thread; a signal that the process ignores stays ignored, e.g. SIGINT in
a sweep worker, whose parent decides what an interrupt means). The handler

- records the signal (:attr:`SignalState.signum`), and
- raises :class:`RunInterrupted`, a ``BaseException``: the controller guard, which
  catches only ``Exception``, lets it through, so it is never counted as a controller
  error. Where some code swallows it anyway (a bare ``except:``), the loop checks the
  record after every step (:meth:`SignalState.check`) and ends the run all the same.

Inside :meth:`SignalState.deferred` (the recorder's row append, the writing of the
outputs) the handler only records: a row is either appended whole or not at all, and
outputs are finished (with ``partial: true``) rather than cut. The exit status of an
interrupted CLI run is ``128 + signal number`` (130 SIGINT, 143 SIGTERM, 129 SIGHUP, 131 SIGQUIT).
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from typing import Any

#: the signals a run ends on cleanly (outputs marked partial): also SIGHUP (the terminal
#: closed) and SIGQUIT (Ctrl-\\), which by default would kill it with nothing but the
#: hidden staging folder left
SIGNALS = tuple(getattr(signal, n) for n in ("SIGTERM", "SIGINT", "SIGHUP", "SIGQUIT") if hasattr(signal, n))


class RunInterrupted(BaseException):
    """A signal ended the run (``signum`` is the signal number)."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"terminated by {signal.Signals(signum).name}")
        self.signum = signum


def exit_status(signum: int) -> int:
    """The shell's convention for a process ended by a signal: 128 + its number."""
    return 128 + int(signum)


class SignalState:
    """The signal received during a run, if any, and whether raising is deferred."""

    def __init__(self) -> None:
        self.signum: int | None = None
        self._defer = 0

    def handler(self, signum: int, frame: Any) -> None:
        if self.signum is None:
            self.signum = signum
        if not self._defer:
            raise RunInterrupted(signum)

    def check(self) -> None:
        """Raise :class:`RunInterrupted` if a signal arrived (even one swallowed since)."""
        if self.signum is not None and not self._defer:
            raise RunInterrupted(self.signum)

    @contextlib.contextmanager
    def deferred(self) -> Iterator[None]:
        """A block that a signal does not cut: it is recorded and raised by ``check``."""
        self._defer += 1
        try:
            yield
        finally:
            self._defer -= 1

    @property
    def name(self) -> str | None:
        return signal.Signals(self.signum).name if self.signum is not None else None


@contextlib.contextmanager
def catch_signals() -> Iterator[SignalState]:
    """Install the run's SIGTERM / SIGINT handler (main thread only), restore on exit."""
    state = SignalState()
    old: dict[int, Any] = {}
    if threading.current_thread() is threading.main_thread():
        for sig in SIGNALS:
            current = signal.getsignal(sig)
            if current is signal.SIG_IGN:
                continue
            old[sig] = signal.signal(sig, state.handler)
    try:
        yield state
    finally:
        for signum, handler in old.items():
            signal.signal(signum, handler if handler is not None else signal.SIG_DFL)
