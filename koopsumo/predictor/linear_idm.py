"""A small exact-interface Koopman model from the linearised IDM (tests, sanity runs).

Not a learned model: it implements the same interface as
:class:`koopsumo.models.export.ExportedModel` (``A, B, C, d, P, dt, name, card,
encode``) with a 4-dimensional state ``s = [h, v, v_l_prev, 1]`` so that the MPC can
be exercised, and its closed loop compared, independently of training:

    h(t+1)        = h + dt (v_l - v)
    v(t+1)        = v + dt (a_h (h - h*) + a_v (v - v*) + a_l (v_l - v*))
    v_l_prev(t+1) = v_l
    1             = 1

with the IDM's partial derivatives a_h, a_v, a_l at the equilibrium (h*, v*). The
decoder reads ``[h, v, v_l_prev - v]`` (dv one step late). Units SI.
"""

from __future__ import annotations

import numpy as np

from koopsumo.idm import IdmParams, accel, equilibrium_gap


class LinearIdmKoopman:
    """IDM linearised at speed ``v_eq`` as a 4-state Koopman model.

    Args:
        idm: dict with a, b, s0, T, v0, delta (SUMO's IDM parameters, m and s).
        v_eq: linearisation speed [m/s]. dt: step [s]. P: history length the encoder
            accepts [steps] (only the newest step is used). react: False gives the
            constant-speed predictor (every sensitivity 0: an HDV keeps its speed).
    """

    def __init__(
        self, idm: dict[str, float], v_eq: float = 25.0, dt: float = 0.12, P: int = 31, react: bool = True
    ) -> None:
        p = {k: float(idm[k]) for k in ("a", "b", "s0", "T", "v0")}
        p["delta"] = float(idm.get("delta", 4.0))
        prm = IdmParams(**p)
        h_eq = equilibrium_gap(prm, v_eq)
        eps = 1e-4
        f = lambda h, v, vl: accel(h, v, vl, prm)  # noqa: E731
        a_h = (f(h_eq + eps, v_eq, v_eq) - f(h_eq - eps, v_eq, v_eq)) / (2 * eps)
        a_v = (f(h_eq, v_eq + eps, v_eq) - f(h_eq, v_eq - eps, v_eq)) / (2 * eps)
        a_l = (f(h_eq, v_eq, v_eq + eps) - f(h_eq, v_eq, v_eq - eps)) / (2 * eps)
        if not react:  # the constant-speed predictor: HDVs react to nothing (ablation)
            a_h = a_v = a_l = 0.0
        self.coeffs = (a_h, a_v, a_l)
        self.A = np.array(
            [
                [1.0, -dt, 0.0, 0.0],
                [dt * a_h, 1.0 + dt * a_v, 0.0, -dt * (a_h * h_eq + a_v * v_eq + a_l * v_eq)],
                [0.0, 0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ]
        )
        self.B = np.array([[dt], [dt * a_l], [1.0], [0.0]])
        self.C = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, -1.0, 1.0, 0.0]])
        self.d, self.P, self.F, self.dt = 4, int(P), 15, float(dt)
        self.name = "linear_idm" if react else "constant_speed"
        self.card = {
            "name": self.name,
            "variant": "linearised IDM" if react else "constant speed",
            "v_eq": v_eq,
            "idm": p,
        }

    def encode(self, x: np.ndarray) -> np.ndarray:
        """(n, P, 5) histories [v, h, dv, a, l] -> (n, 4) states from the newest step."""
        x = np.asarray(x, np.float64)
        last = x[:, -1]
        return np.stack([last[:, 1], last[:, 0], last[:, 0] + last[:, 2], np.ones(len(x))], axis=1)
