"""Sweeps: a grid of scenario runs, resumable, on local processes or a Dask cluster.

:mod:`~koopsumo.sweeps.spec` (YAML schema, expansion, run names), :mod:`~koopsumo.sweeps.worker`
(one run per task), :mod:`~koopsumo.sweeps.engines` (local processes, Dask),
:mod:`~koopsumo.sweeps.results` (rows, table). The CLI is :mod:`koopsumo.sweep`.
"""

from __future__ import annotations
