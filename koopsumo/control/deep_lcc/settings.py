"""Parameters of controller ``deep_lcc`` (``controller.params``), in groups: ``weights``
(the reference's weights and the regularisation lambda_g, lambda_y), ``bounds``, ``data``
(the offline data set), ``envelope``, ``solver`` (DeeP-LCC's OSQP settings of
docs/DESIGN.md §8) and ``t_ini``, ``horizon``, ``qp_form``, ``preset`` at the top. Each
default is written here once (:mod:`.core`'s reference defaults read them)."""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal

from pydantic import Field

from koopsumo.control.setting_groups import (
    LCC_LEGACY,
    Every,
    Iterations,
    LccSettings,
    LccWeights,
    Positive,
    SolverSettings,
    Tolerance,
)
from koopsumo.control.settings import ControllerSettings

__all__ = ["DeepLccData", "DeepLccParams", "DeepLccSolver", "DeepLccWeights"]


class DeepLccWeights(LccWeights):
    """``weights`` of ``deep_lcc``: the LCC weights and the Hankel regularisation."""

    lambda_g: Positive = Field(100.0, description="penalty on ||g||^2")
    lambda_y: Positive = Field(1e4, description="penalty on the past-output mismatch")


class DeepLccData(ControllerSettings):
    """``data``: the offline data set (:mod:`.data`, collected in SUMO, cached)."""

    T: int = Field(1200, gt=0, description="offline samples")
    v_star: float = Field(-1.0, description="< 0: the scenario's initial speed [m/s]")
    seed: int = Field(-1, description="< 0: the scenario's seed")
    k_s: float = 0.03
    k_v: float = 0.3
    cache_dir: str = Field("", description="'': $KOOPSUMO_CACHE/deep_lcc or ~/.cache/koopsumo/deep_lcc")


class DeepLccSolver(SolverSettings):
    """``solver`` of ``deep_lcc`` (docs/DESIGN.md §8): eps 1e-4, polishing off, and
    ``check_termination`` 5 instead of OSQP's 25: warm-started steps converge in 5-15
    iterations, and each KKT solve costs ~1 M flops, so checking every 25 wasted half of
    the time; the solutions agree to the tolerance."""

    eps_abs: Annotated[float, Field(gt=0, description="OSQP absolute tolerance")] = 1e-4
    eps_rel: Tolerance = 1e-4
    max_iter: Iterations = 10000
    check_termination: Every = 5


class DeepLccParams(LccSettings):
    """Parameters of ``deep_lcc`` (reference weights; horizons kept in seconds)."""

    LEGACY: ClassVar[dict[str, str]] = {
        **LCC_LEGACY,
        "lambda_g": "weights.lambda_g",
        "lambda_y": "weights.lambda_y",
        "T": "data.T",
        "data_v_star": "data.v_star",
        "data_seed": "data.seed",
        "data_k_s": "data.k_s",
        "data_k_v": "data.k_v",
        "cache_dir": "data.cache_dir",
    }

    weights: DeepLccWeights = DeepLccWeights()
    data: DeepLccData = DeepLccData()
    solver: DeepLccSolver = DeepLccSolver()
    qp_form: Literal["g", "reduced", "dual"] = Field(
        "dual",
        description="dual: the QP in g solved exactly in its dual (the default); g: the same QP on OSQP "
        "(the reference's form, eps 1e-4); reduced: in its rows' values (rank-truncated, opt-in)",
    )
