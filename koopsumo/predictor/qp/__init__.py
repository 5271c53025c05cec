"""QP backends for the condensed MPC problems (OSQP's cycle: setup once, update, solve).

:mod:`.backends`: the sparse OSQP and dense DAQP wrappers; :mod:`.dense`: dense
matrices on a fixed sparsity pattern (``lti_mpc``, ``deep_lcc``).
"""

from __future__ import annotations

from koopsumo.predictor.qp.backends import BACKENDS, OSQP_DEFAULTS, QPResult, make_qp
from koopsumo.predictor.qp.dense import DenseQP

__all__ = ["BACKENDS", "OSQP_DEFAULTS", "DenseQP", "QPResult", "make_qp"]
