"""Predictor: composition -> stacked block-lower-triangular system -> condensed
(Phi, Gamma, psi) over the MPC horizon (paper Eq. 22-31). numpy/scipy only.

The CAV kinematics helpers (:mod:`koopsumo.predictor.kinematics`) are shared with the
other MPCs (basic_mpc, lti_mpc).
"""

from __future__ import annotations

from koopsumo.predictor.condensed import CondensedPredictor
from koopsumo.predictor.kinematics import (
    CAV_STATE,
    HDV_STATE,
    cav_matrices,
    cav_rollout,
    command_speed,
    next_acceleration,
)

__all__ = [
    "CAV_STATE",
    "HDV_STATE",
    "CondensedPredictor",
    "cav_matrices",
    "cav_rollout",
    "command_speed",
    "next_acceleration",
]
