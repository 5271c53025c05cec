"""Comparison report of runs and sweeps: ``python -m koopsumo.report`` (see :mod:`koopsumo.report.cli`)."""

from koopsumo.report.cli import build, main

__all__ = ["build", "main"]
