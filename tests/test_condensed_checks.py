"""CondensedPredictor's argument checks at their boundaries (written from the
survivors of `bash scripts/mutation.sh condensed`, docs/MUTATION.md)."""

from __future__ import annotations

import numpy as np
import pytest
from test_predictor import DT, random_blocks

from koopsumo.errors import DataError
from koopsumo.predictor import CondensedPredictor

KINDS = ("cav", "hdv", "hdv")


def test_horizon_and_block_shapes() -> None:
    A, B, C = random_blocks(4, 0)
    assert CondensedPredictor(KINDS, A, B, C, DT, 1).N == 1  # one step is a horizon
    assert CondensedPredictor(KINDS, A, B, C, DT).N == 10  # the paper's N_P
    with pytest.raises(DataError, match=r"horizon: 0; allowed: >= 1"):
        CondensedPredictor(KINDS, A, B, C, DT, 0)
    for bad in ((np.zeros((4, 5)), B, C), (A, np.zeros((4, 2)), C), (A, B, np.zeros((2, 4)))):
        with pytest.raises(DataError, match="expected"):
            CondensedPredictor(KINDS, *bad, DT, 5)


def test_held_positions() -> None:
    A, B, C = random_blocks(4, 1)
    assert CondensedPredictor(KINDS, A, B, C, DT, 3, held=(0, 2)).held.tolist() == [0, 2]
    for held in ((), (1,), (0, 3), (0, 5)):
        with pytest.raises(DataError, match=r"allowed: positions in 0..2 including 0"):
            CondensedPredictor(KINDS, A, B, C, DT, 3, held=held)
