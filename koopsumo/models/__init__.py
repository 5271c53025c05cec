"""AdapKoopnet, its variants and baselines (torch), training, evaluation, export.

Torch stays inside this package; :func:`koopsumo.models.export.load_model` gives the
controller plain numpy A, B, C and a fast encoder.
"""
from __future__ import annotations
