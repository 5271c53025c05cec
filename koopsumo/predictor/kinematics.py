"""CAV kinematics shared by the Koopman predictor and the other MPCs (paper Eq. 22).

A CAV's MPC state is ``x = [h, v, a]`` (gap to its leader [m], speed [m/s],
acceleration [m/s^2]) with the jerk ``u`` [m/s^3] as input and the leader's speed
``v_l`` [m/s] as an exogenous input:

    h(t+1) = h(t) + dt (v_l(t) - v(t))
    v(t+1) = v(t) + dt a(t)
    a(t+1) = a(t) + dt u(t)

The paper's Eq. 22 writes the first row with the position p; the gap form is the same
chain written relative to the leader, which is what the constraints (h_min <= h) need.
"""

from __future__ import annotations

import numpy as np

#: rows of a CAV's explicit state
CAV_STATE = ("h", "v", "a")
#: rows of an HDV's explicit state es = C s
HDV_STATE = ("h", "v", "dv")


def cav_matrices(dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Matrices of one CAV: ``x(t+1) = A x + B u + E v_l``.

    Args:
        dt: step [s].
    Returns:
        A (3, 3), B (3, 1) jerk input, E (3, 1) leader-speed input; float64.
    """
    A = np.array([[1.0, -dt, 0.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([[0.0], [0.0], [dt]])
    E = np.array([[dt], [0.0], [0.0]])
    return A, B, E


def next_acceleration(a: float, u0: float, dt: float) -> float:
    """``a(t+1) = a + dt u0`` [m/s^2] from the current acceleration and the first jerk."""
    return float(a + dt * u0)


def command_speed(v: float, a: float, u0: float, dt: float) -> float:
    """Speed to command for the coming step from the first planned jerk [m/s].

    ``a_next = a + dt u0`` and ``v_next = v + dt a_next``. SUMO realises a commanded
    speed (speed mode 0) as the acceleration ``(v_next - v) / dt`` over the step, so
    this makes the acceleration observed at t+1 equal the model's ``a(t+1)``. The
    alternative ``v + dt a`` (the model's own ``v(t+1)``) would make the realised
    acceleration equal the current one again, so the planned jerk would never act.
    The price is a speed one step "early" by ``dt^2 u0`` (<= 0.09 m/s at |u| <= 6).
    """
    return float(v + dt * next_acceleration(a, u0, dt))


def cav_rollout(x0: np.ndarray, u: np.ndarray, v_leader: np.ndarray, dt: float) -> np.ndarray:
    """Step-by-step rollout of one CAV (reference implementation for tests).

    Args:
        x0: (3,) initial [h, v, a].
        u: (N,) jerks [m/s^3]. v_leader: (N,) leader speeds [m/s] at steps 0..N-1.
    Returns:
        (N, 3) states at steps 1..N.
    """
    A, B, E = cav_matrices(dt)
    x = np.asarray(x0, float).copy()
    out = np.empty((len(u), 3))
    for k in range(len(u)):
        x = A @ x + B[:, 0] * u[k] + E[:, 0] * v_leader[k]
        out[k] = x
    return out
