"""Pieces shared by the MPC controllers (``basic_mpc``, ``lti_mpc``, ``deep_lcc``).

Past-window convention (soc-ucsd/DeeP-LCC, docs/DESIGN.md §8): at control step k the
controller has the samples j = k-Tini .. k-1 and plans u(k) .. u(k+N-1); the outputs
it weights are y(k) .. y(k+N-1). ``u(j)`` is the CAV acceleration realised over
(j, j+1] [m/s^2], which SUMO reports at j+1 (``Observation.history[..., 3]``); it is the
commanded one unless the safety filter changed it.
"""

from __future__ import annotations

import numpy as np

from koopsumo.errors import ConfigError
from koopsumo.observation import Observation


def past_window(obs: Observation, t_ini: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Samples j = k-Tini .. k-1 from the observation's history.

    Returns:
        v (n+1, Tini) speeds at j [m/s] (head first), h (n+1, Tini) gaps at j [m],
        a_next (n+1, Tini) accelerations realised over (j, j+1] [m/s^2],
        v_next (n+1, Tini) speeds at j+1 [m/s].
    """
    H = obs.history
    if H.shape[1] < t_ini + 1:
        raise ConfigError(
            f"controller.params.t_ini: {t_ini} needs {t_ini + 1} history steps, "
            f"the observation keeps {H.shape[1]}; allowed: <= {H.shape[1] - 1}"
        )
    past = H[:, -t_ini - 1 : -1]
    nxt = H[:, -t_ini:]
    return past[:, :, 0], past[:, :, 1], nxt[:, :, 3], nxt[:, :, 0]


def shifted(plan: np.ndarray | None, steps: int, width: int) -> np.ndarray:
    """Previous plan (steps, width) shifted one step, last row repeated (zeros if none)."""
    if plan is None:
        return np.zeros((steps, width))
    return np.vstack([plan[1:], plan[-1:]])


def timings(encode: float, assemble: float, solve: float, total: float) -> dict[str, float]:
    """Per-step timing dict [ms] in the Controller protocol's names."""
    return {"encode_ms": encode, "assemble_ms": assemble, "solve_ms": solve, "total_ms": total}
