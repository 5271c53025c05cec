"""Thread pinning, in one place.

The per-step encoder and QP are small: extra BLAS/OpenMP threads only contend with SUMO
and with the other processes of a sweep (one process per core). Entry points call
:func:`pin_threads` before numpy or torch is imported; a value the user has set wins.
"""

from __future__ import annotations

import os

#: environment variables read by OpenMP, OpenBLAS and MKL when they are first loaded
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def pin_threads(n: int = 1, override: bool = False) -> None:
    """Set every variable of :data:`THREAD_VARS` to ``n`` (only unset ones unless ``override``)."""
    for var in THREAD_VARS:
        if override:
            os.environ[var] = str(n)
        else:
            os.environ.setdefault(var, str(n))
