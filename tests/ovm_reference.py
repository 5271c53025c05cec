"""The DeeP-LCC reference's own brake scenario in plain numpy (a known answer).

Rebuilds soc-ucsd/DeeP-LCC's ``main_brake_simulation`` and its data collection
(docs/DESIGN.md §8): 8 point vehicles behind the head, CAVs at positions 3 and 6, HDVs
on the optimal velocity model (OVM) with per-vehicle (alpha, beta, s_go), saturation
[-5, 2] m/s^2, the reference's AEB rule and uniform acceleration noise U[-0.1, 0.1];
Ts = 0.05 s, 40 s; positions advance with the old speed (the reference's Euler order).
The head at 15 m/s brakes at -5 m/s^2 for 2 s, holds 5 s, accelerates at +2 m/s^2 for
5 s, then cruises. Fuel model and the measured vehicles (3..8) as the reference's
``Figure_BrakePerturbation_Trajectory``.

The controller sees only ``(u_ini, e_ini, y_ini, v*, s*)`` like the reference. Two
defaults differ from the reference and are switchable:

* ``fix_eps_shift``: the data pair u(k) and y(k) with eps(k) = v_0(k+1) - v*; the
  reference's online e_ini uses v_0(k) instead (one step stale). Fixed by default.
* ``update_bounds``: the spacing bounds [5, 40] m are re-expressed around the current
  s* each step; the reference keeps them around the initial s* = 20 m.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

ALPHA = np.array([0.45, 0.75, 0.60, 0.70, 0.50, 0.60, 0.40, 0.80])
BETA = np.array([0.60, 0.95, 0.90, 0.95, 0.75, 0.90, 0.80, 1.00])
S_GO = np.array([38.0, 31.0, 35.0, 33.0, 37.0, 35.0, 39.0, 34.0])
S_ST, V_MAX, A_MAX, A_MIN = 5.0, 30.0, 2.0, -5.0
CAV_POS = np.array([2, 5])  #: 0-based positions behind the head (vehicles 3 and 6)
TS = 0.05


def ovm_spacing(v: np.ndarray | float, s_go: np.ndarray | float = 35.0) -> np.ndarray | float:
    """OVM equilibrium spacing at speed v [m]."""
    return np.arccos(1.0 - 2.0 * np.asarray(v) / V_MAX) / np.pi * (s_go - S_ST) + S_ST


def ovm_accel(pos: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """OVM accelerations (8,) of vehicles 1..8 from positions/speeds (9,) head first,
    saturated to [-5, 2], with the reference's AEB (brake at -5 when the kinematic
    deceleration needed exceeds 5)."""
    v_diff = vel[:-1] - vel[1:]
    d = pos[:-1] - pos[1:]
    s = np.clip(d, S_ST, S_GO)
    vd = V_MAX / 2.0 * (1.0 - np.cos(np.pi * (s - S_ST) / (S_GO - S_ST)))
    a = ALPHA * (vd - vel[1:]) + BETA * v_diff
    a = np.clip(a, A_MIN, A_MAX)
    a_sd = (vel[1:] ** 2 - vel[:-1] ** 2) / 2.0 / d
    a[a_sd > abs(A_MIN)] = A_MIN
    return a


def measure(vel: np.ndarray, pos: np.ndarray, v_star: float, s_star: float) -> np.ndarray:
    """y = [v_i - v* (8), spacing - s* of the CAVs (2)]."""
    sp = pos[:-1] - pos[1:]
    return np.concatenate([vel[1:] - v_star, sp[CAV_POS] - s_star])


def _initial_state(n_steps: int, v_star: float) -> np.ndarray:
    S = np.zeros((n_steps, 9, 3))  # [position, speed, acceleration]
    s0 = ovm_spacing(v_star, S_GO)
    S[0, 1:, 0] = -np.cumsum(s0)
    S[0, :, 1] = v_star
    return S


def collect_data(
    T: int = 2000, rng: np.random.Generator | None = None, v_star: float = 15.0, noise: float = 0.1
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Reference data collection: ud (T, 2) ~ U[-1, 1], ed (T,) ~ U[-1, 1] (the head's
    speed at k+1 is v* + ed(k)), yd (T, 10) with s* = 20 m fixed."""
    rng = rng or np.random.default_rng(0)
    s_star = 20.0
    ud = rng.uniform(-1, 1, (T, 2))
    ed = rng.uniform(-1, 1, T)
    yd = np.zeros((T, 10))
    S = _initial_state(T, v_star)
    for k in range(T - 1):
        a = ovm_accel(S[k, :, 0], S[k, :, 1]) + rng.uniform(-noise, noise, 8)
        S[k, 0, 2] = 0.0
        S[k, 1:, 2] = a
        S[k, CAV_POS + 1, 2] = ud[k]
        S[k + 1, :, 1] = S[k, :, 1] + TS * S[k, :, 2]
        S[k + 1, 0, 1] = ed[k] + v_star
        S[k + 1, :, 0] = S[k, :, 0] + TS * S[k, :, 1]
        yd[k] = measure(S[k, :, 1], S[k, :, 0], v_star, s_star)
    yd[T - 1] = measure(S[T - 1, :, 1], S[T - 1, :, 0], v_star, s_star)
    return ud, ed, yd


Controller = Callable[[np.ndarray, np.ndarray, np.ndarray, float, float], np.ndarray]


@dataclass
class BrakeResult:
    S: np.ndarray  #: (800, 9, 3) position, speed, acceleration per step and vehicle
    solve_ok: np.ndarray  #: (800,) 1 where the controller reported success
    step_ms: np.ndarray  #: controller time per step [ms]


def brake_simulation(
    controller: Controller | None,
    rng: np.random.Generator | None = None,
    t_ini: int = 20,
    total_time: float = 40.0,
    noise: float = 0.1,
    fix_eps_shift: bool = True,
) -> BrakeResult:
    """The reference's brake scenario; ``controller=None`` is all-HDV traffic.

    ``controller(u_ini (Tini, 2), e_ini (Tini,), y_ini (Tini, 10), v*, s*)`` returns
    the CAV accelerations (2,) [m/s^2] for this step, or ``None`` when it failed (the
    reference then applies whatever its solver returned; here 0).
    """
    import time

    rng = rng or np.random.default_rng(0)
    n_steps = int(round(total_time / TS))
    v_star, s_star = 15.0, 20.0
    S = _initial_state(n_steps, v_star)
    u = np.zeros((n_steps, 2))
    y = np.zeros((n_steps, 10))
    ok = np.ones(n_steps)
    ms = np.zeros(n_steps)
    for k in range(t_ini - 1):  # warm-up: CAVs and head at zero acceleration
        a = ovm_accel(S[k, :, 0], S[k, :, 1]) + rng.uniform(-noise, noise, 8)
        S[k, 0, 2] = 0.0
        S[k, 1:, 2] = a
        S[k, CAV_POS + 1, 2] = 0.0  # as the reference, also in the all-HDV run
        S[k + 1, :, 1] = S[k, :, 1] + TS * S[k, :, 2]
        S[k + 1, 0, 1] = v_star
        S[k + 1, :, 0] = S[k, :, 0] + TS * S[k, :, 1]
    for j in range(t_ini):
        y[j] = measure(S[j, :, 1], S[j, :, 0], v_star, s_star)
    e_ini = np.zeros(t_ini)
    for k in range(t_ini - 1, n_steps - 1):
        a = ovm_accel(S[k, :, 0], S[k, :, 1]) + rng.uniform(-noise, noise, 8)
        S[k, 1:, 2] = a
        if controller is not None:
            t0 = time.perf_counter()
            u_opt = controller(
                u[k - t_ini : k] if k >= t_ini else np.vstack([np.zeros((t_ini - k, 2)), u[:k]]),
                e_ini,
                y[k - t_ini : k] if k >= t_ini else y[:t_ini],
                v_star,
                s_star,
            )
            ms[k] = (time.perf_counter() - t0) * 1e3
            if u_opt is None:
                ok[k], u_opt = 0.0, np.zeros(2)
            u[k] = u_opt
            S[k, CAV_POS + 1, 2] = u[k]
            brake = np.flatnonzero(a[CAV_POS] == A_MIN)
            S[k, CAV_POS[brake] + 1, 2] = A_MIN
        S[k + 1, :, 1] = S[k, :, 1] + TS * S[k, :, 2]
        tb = (k + 1 - t_ini) * TS  # the reference's (k - Tini) Tstep, 1-based k
        S[k + 1, 0, 2] = -5.0 if tb < 2.0 else 0.0 if tb < 7.0 else 2.0 if tb < 12.0 else 0.0
        S[k + 1, :, 0] = S[k, :, 0] + TS * S[k, :, 1]
        v_star = float(np.mean(S[k - t_ini + 1 : k + 1, 0, 1]))
        s_star = float(ovm_spacing(v_star))
        for j in range(k - t_ini + 1, k + 1):
            y[j] = measure(S[j, :, 1], S[j, :, 0], v_star, s_star)
        lag = 1 if fix_eps_shift else 0
        e_ini = S[k - t_ini + 1 + lag : k + 1 + lag, 0, 1] - v_star
    return BrakeResult(S=S, solve_ok=ok, step_ms=ms)


def _matlab_smooth(x: np.ndarray, span: int = 10) -> np.ndarray:
    """MATLAB ``smooth(x, span)`` (moving average; an even span drops by one; the ends
    use the largest symmetric window that fits)."""
    if span % 2 == 0:
        span -= 1
    h = span // 2
    n = len(x)
    out = np.empty(n)
    c = np.concatenate([[0.0], np.cumsum(x)])
    for i in range(n):
        r = min(h, i, n - 1 - i)
        out[i] = (c[i + r + 1] - c[i - r]) / (2 * r + 1)
    return out


def fuel_consumption(S: np.ndarray) -> float:
    """The reference's fuel index over vehicles 3..8 and the whole run [mL]."""
    acc = np.stack([_matlab_smooth(S[:, i, 2]) for i in range(S.shape[1])], axis=1)
    v = S[:, 3:, 1]
    a = acc[:, 3:]
    R = 0.333 + 0.00108 * v**2 + 1.2 * a
    f = 0.444 + 0.09 * R * v + 0.054 * np.maximum(0.0, a) ** 2 * v
    f[R <= 0] = 0.444
    return float(f.sum() * TS)
