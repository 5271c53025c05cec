"""Child processes that end with their parent.

A sweep's worker processes must not outlive the sweep process, even when it is killed
with SIGKILL (no handler runs then): each worker asks the kernel to kill it when its
parent dies (Linux ``PR_SET_PDEATHSIG``) and, on every platform, watches its parent's
pid from a daemon thread, so that a worker whose parent is gone exits within
:data:`POLL_S` seconds instead of writing run folders or blocking on a pipe.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading

#: how often a watching child checks that its parent is alive [s]
POLL_S = 0.2
_PR_SET_PDEATHSIG = 1


def die_with_parent(sig: int = signal.SIGKILL) -> bool:
    """Ask the kernel to send ``sig`` to this process when its parent thread exits
    (Linux only; True when set)."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_PDEATHSIG, int(sig), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def watch_parent(parent_pid: int, poll_s: float = POLL_S) -> threading.Thread:
    """Exit this process (status 1, no cleanup) as soon as ``parent_pid`` is no longer
    its parent; also when that has already happened (the parent died before we looked)."""

    def _watch() -> None:
        stop = threading.Event()
        while os.getppid() == parent_pid:
            stop.wait(poll_s)
        os._exit(1)

    t = threading.Thread(target=_watch, name="koopsumo-parent-watch", daemon=True)
    t.start()
    return t
