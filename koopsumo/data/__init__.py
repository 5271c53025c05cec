"""Trajectory data: readers (HighD, field CSV), car-following events, windows."""

from __future__ import annotations
