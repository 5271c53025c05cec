"""Online adaptation per driver of the physics-structured Koopman model (paper Section 7).

In the physics-structured model (``kinematic_rows``, AdapKoopnet-K) the Koopman state
is ``s = [h, v, dv, a, g]`` with h, v, dv, a the RAW physical values and the rows of
h, v, dv fixed kinematics. The acceleration row is learned and linear::

    a(t+1) = A[3] s(t) + B[3] v_l(t),        v_l(t) = v(t) + dv(t)

so fitting it to one driver is a linear regression on what the controller sees anyway.
Per vehicle id, :class:`DriverAdapter` refits five coefficients of that row,

    theta = [A[3,0] (h), A[3,1] (v), B[3] (v_l), k_g, c],
    a(t+1) = theta_h h + theta_v v + A[3,2] dv + p a + theta_l v_l
             + k_g (A[3,4:] g) + c (u . g)

``k_g`` scales the learned feature part; ``u . g`` with ``u = g0 / |g0|^2`` (g0: the
driver's first features) is ~1 along a run because the learned features have a large,
nearly constant mean (AdapKoopnet-K: std of u . g about 4 % of its mean), so ``c`` is
the driver's intercept (his operating point) while the row stays linear and bias-free
in s: A[3,4:] = k_g A[3,4:] + c u. The dv coefficient stays the trained one because
dv = v_l - v makes it collinear with theta_v and theta_l. The fit is exponentially
weighted least squares in information form, regularised towards a prior ``theta0`` =
the trained coefficients (k_g = 1, c = 0)::

    theta = argmin sum_k lambda^(t-k) (y_k - phi_k theta)^2 + (theta - theta0)' L0 (theta - theta0)

The persistence ``p = A[3,3]`` is NOT fitted: it is the trained value (``persistence:
None``, default) or a given one (``persistence: 0`` is the IDM's structure). Along
car-following data the acceleration is (nearly) a function of the situation,
a(t) ~ f(h, v, v_l), so a(t) is collinear with the other regressors: "keep the last
acceleration" (p ~ 1, weak gains) fits one step ahead best on smooth data (measured in
SUMO with p fitted: p = 0.87 and gains of the wrong sign), while "react to the
situation" (p = 0) is how an IDM driver reacts to a leader change (the tests: the
10-step leader-step response of a SUMO IDM driver within 30 % after 60 s). On the
evaluator's online protocol neither mode improved the open-loop prediction (v RMSE at
1.8 s, AdapKoopnet-K on the OpenACC test split: trained row 0.30, adapted 0.37 with the
trained p, 1.63 with p = 0; see trained_models/eval/issue14), so the controller keeps
``adapt: false`` by default.
Until ``warmup`` samples are in, the trained row is used unchanged.

``R = sum lambda^(t-k) phi phi'`` and ``r = sum lambda^(t-k) phi y`` are updated each
step (5 x 5, the regressors of ``theta``); the prior ``L0`` does not decay, so the estimate never winds up and falls
back to the trained row where the data carry no information. Bounds:

- a sample is rejected if anything is non-finite, if |a| exceeds ``a_limit``, if the
  previous sample is not from the previous step, or (after ``warmup`` samples) if its
  residual exceeds ``outlier_sigma`` times the running residual scale;
- theta stays inside a box around the trained row (``max_change``) and the adapted A
  keeps every eigenvalue at |lambda| <= max(rho(A), 1) + ``rho_margin``: otherwise the
  change is shrunk towards the trained row (bisection);
- a new vehicle id starts from the trained row; :meth:`DriverAdapter.forget` drops ids
  no longer seen.

Units SI; states as the exported model's (physical ``s``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.errors import ConfigError

#: indices of theta's regressors inside s (h, v, a) and what they are
THETA_NAMES: tuple[str, ...] = ("A_h", "A_v", "B_vl", "k_g", "c")
N_THETA = len(THETA_NAMES)
ROW = 3  # the acceleration row of s = [h, v, dv, a, g]


@dataclass
class AdaptConfig:
    """Settings of the online adaptation (units SI, per step dt).

    Attributes:
        forgetting: lambda of the exponential weighting (0.995: memory ~200 steps = 24 s).
        persistence: A[3,3] of an adapted row (see the module docstring); None keeps
            the trained value.
        prior_samples: strength of the pull towards the trained row, in samples of
            typical size (``scales``).
        scales: typical sizes of the regressors [h m, v m/s, v_l m/s, g-part m/s^2, u.g -].
        max_change: box half-widths of theta - trained per coefficient (A_h [1/s^2],
            A_v, B_vl [1/s], k_g [-], c [m/s^2]).
        rho_margin: eigenvalue bound |lambda| <= max(rho(A), 1) + rho_margin.
        a_limit: |a| above this [m/s^2] is not car following (rejected).
        outlier_sigma, warmup: residual gate (in running residual scales) after warmup samples.
        min_sigma: floor of the residual scale [m/s^2].
    """

    forgetting: float = 0.995
    persistence: float | None = None
    prior_samples: float = 1.0
    scales: tuple[float, ...] = (0.1, 0.3, 0.3, 0.2, 0.05)
    max_change: tuple[float, ...] = (0.3, 1.0, 1.0, 2.0, 3.0)
    rho_margin: float = 1e-3
    a_limit: float = 8.0
    outlier_sigma: float = 5.0
    warmup: int = 20
    min_sigma: float = 0.05

    def __post_init__(self) -> None:
        if not 0.5 < self.forgetting <= 1.0:
            raise ConfigError(f"adapt.forgetting: {self.forgetting}; allowed: 0.5 < value <= 1")
        if self.prior_samples <= 0 or self.rho_margin < 0:
            raise ConfigError("adapt: prior_samples must be > 0 and rho_margin >= 0")
        for name in ("scales", "max_change"):
            val = getattr(self, name)
            if len(val) != N_THETA or min(val) <= 0:
                raise ConfigError(f"adapt.{name}: {val}; allowed: {N_THETA} values > 0")


@dataclass
class _Driver:
    R: np.ndarray
    r: np.ndarray
    theta: np.ndarray
    u: np.ndarray | None = None  #: intercept direction g0 / |g0|^2
    prev: np.ndarray | None = None  #: s of the last accepted step
    prev_step: int = -10
    n: int = 0
    rejected: int = 0
    sigma2: float = 0.0
    matrices: tuple[np.ndarray, np.ndarray] | None = field(default=None, repr=False)


def is_physics_structured(A: np.ndarray, B: np.ndarray, dt: float) -> bool:
    """True when A, B have the fixed kinematic rows of s = [h, v, dv, a, g] (step dt)."""
    d = A.shape[0]
    if d < 5:
        return False
    ref_a = np.zeros((3, d))
    ref_a[0, :2] = (1.0, -dt)
    ref_a[1, 1], ref_a[1, 3] = 1.0, dt
    ref_a[2, 1], ref_a[2, 3] = -1.0, -dt
    return bool(np.allclose(A[:3], ref_a, atol=1e-9) and np.allclose(B[:3, 0], [dt, 0.0, 1.0], atol=1e-9))


class DriverAdapter:
    """Per-vehicle recursive least squares on the acceleration row (see module doc).

    Args:
        A: (d, d), B: (d, 1) the trained physical Koopman blocks (physics-structured).
        dt: step [s]. cfg: :class:`AdaptConfig`.
    """

    def __init__(self, A: np.ndarray, B: np.ndarray, dt: float, cfg: AdaptConfig | None = None) -> None:
        self.A, self.B = np.asarray(A, np.float64), np.asarray(B, np.float64)
        self.dt, self.cfg = float(dt), cfg or AdaptConfig()
        if not is_physics_structured(self.A, self.B, self.dt):
            raise ConfigError(
                "adapt: needs a physics-structured model (s = [h, v, dv, a, g], fixed kinematic "
                "rows, e.g. AdapKoopnet-K); allowed: adapt: false for other models"
            )
        self.g_row = self.A[ROW, 4:].copy()
        self.trained = np.array([self.A[ROW, 0], self.A[ROW, 1], self.B[ROW, 0], 1.0, 0.0])
        self.theta0 = self.trained.copy()
        self.p = float(self.A[ROW, 3] if self.cfg.persistence is None else self.cfg.persistence)
        sc = np.asarray(self.cfg.scales, np.float64)
        self.L0 = self.cfg.prior_samples * np.diag(sc**2)
        self.half_width = np.asarray(self.cfg.max_change, np.float64)
        self.rho_bound = max(float(np.max(np.abs(np.linalg.eigvals(self.A)))), 1.0) + self.cfg.rho_margin
        self.drivers: dict[str, _Driver] = {}

    @classmethod
    def for_controller(cls, A: np.ndarray, B: np.ndarray, dt: float, params: dict) -> DriverAdapter | None:
        """The adapter of controller params (``adapt``, ``reencode_every``), or None when off."""
        if not params.get("adapt", False):
            return None
        if params.get("reencode_every", 1) != 1:
            raise ConfigError(
                "controller.params.adapt: needs reencode_every: 1 (every state measured); "
                "allowed: adapt: false or reencode_every: 1"
            )
        return cls(A, B, dt)

    # ---- regression ------------------------------------------------------------------
    def _phi(self, s: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Regressors [h, v, v_l, A[3,4:] g, u . g] of a physical state s."""
        return np.array([s[0], s[1], s[1] + s[2], self.g_row @ s[4:], u @ s[4:]])

    def _new(self) -> _Driver:
        return _Driver(R=np.zeros((N_THETA, N_THETA)), r=np.zeros(N_THETA), theta=self.trained.copy())

    def observe(self, vid: str, s: np.ndarray, step: int) -> bool:
        """Feed the state of vehicle ``vid`` at integer step ``step``; fits the transition
        from its previous state. Returns True when a sample was accepted."""
        drv = self.drivers.get(vid)
        if drv is None:
            drv = self.drivers[vid] = self._new()
        s = np.asarray(s, np.float64)
        ok_state = bool(np.all(np.isfinite(s[:4])) and abs(s[3]) <= self.cfg.a_limit and s[0] > 0)
        accepted = False
        if ok_state and drv.prev is not None and step == drv.prev_step + 1:
            accepted = self._update(drv, drv.prev, float(s[3]))
        elif drv.prev is not None:
            drv.rejected += 1
        drv.prev, drv.prev_step = (s.copy(), step) if ok_state and np.all(np.isfinite(s)) else (None, step)
        return accepted

    def observe_many(self, vids: list[str], states: np.ndarray, step: int) -> int:
        """:meth:`observe` for several vehicles (states (n, d)); returns the accepted count."""
        return sum(self.observe(v, states[j], step) for j, v in enumerate(vids))

    def _update(self, drv: _Driver, s_prev: np.ndarray, a_next: float) -> bool:
        if drv.u is None:
            g = s_prev[4:]
            drv.u = g / max(float(g @ g), 1e-12)
        phi = self._phi(s_prev, drv.u)
        y = a_next - self.A[ROW, 2] * s_prev[2] - self.p * s_prev[3]
        if not np.all(np.isfinite(phi)):
            drv.rejected += 1
            return False
        res = y - phi @ drv.theta
        cfg = self.cfg
        sigma = max(np.sqrt(drv.sigma2), cfg.min_sigma)
        w = 1.0 / (drv.n + 1) if drv.n < cfg.warmup else 1.0 - cfg.forgetting
        # winsorised running scale: every sample moves it, none by more than the gate
        drv.sigma2 = (1 - w) * drv.sigma2 + w * min(res**2, (cfg.outlier_sigma * sigma) ** 2)
        if drv.n >= cfg.warmup and abs(res) > cfg.outlier_sigma * sigma:
            drv.rejected += 1
            return False
        lam = cfg.forgetting
        drv.R = lam * drv.R + np.outer(phi, phi)
        drv.r = lam * drv.r + phi * y
        drv.n += 1
        if drv.n >= cfg.warmup:
            theta = np.linalg.solve(drv.R + self.L0, drv.r + self.L0 @ self.theta0)
            drv.theta = self.trained + np.clip(theta - self.trained, -self.half_width, self.half_width)
            drv.matrices = None
        return True

    # ---- matrices -----------------------------------------------------------------------
    def _with(self, theta: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        A, B = self.A.copy(), self.B.copy()
        A[ROW, 0], A[ROW, 1], B[ROW, 0] = theta[:3]
        A[ROW, 3] = self.p
        A[ROW, 4:] = theta[3] * self.g_row + theta[4] * u
        return A, B

    def _stable(self, A: np.ndarray) -> bool:
        return bool(np.max(np.abs(np.linalg.eigvals(A))) <= self.rho_bound + 1e-12)

    def matrices(self, vid: str) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) adapted to vehicle ``vid`` (the trained ones for an unknown id or before
        ``warmup`` samples), with every eigenvalue of A inside the bound (the change is
        shrunk towards the trained row if needed)."""
        drv = self.drivers.get(vid)
        if drv is None or drv.n < self.cfg.warmup:
            return self.A, self.B
        if drv.matrices is None:
            assert drv.u is not None, "u is set with a driver's first accepted sample"
            drv.theta, A, B = self.bounded(drv.theta, drv.u)
            drv.matrices = (A, B)
        return drv.matrices

    def bounded(self, theta: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(theta, A, B) with theta shrunk towards the trained row (bisection) until every
        eigenvalue of A is inside the bound."""
        A, B = self._with(theta, u)
        if self._stable(A):
            return theta, A, B
        delta = theta - self.trained
        lo, hi = 0.0, 1.0
        for _ in range(20):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if self._stable(self._with(self.trained + mid * delta, u)[0]) else (lo, mid)
        theta = self.trained + lo * delta
        return (theta, *self._with(theta, u))

    def snapshot(self, vid: str) -> tuple[np.ndarray, np.ndarray | None, bool]:
        """(theta, u, in use) of ``vid``: what :meth:`matrices` would build (evaluation)."""
        drv = self.drivers.get(vid)
        if drv is None:
            return self.trained.copy(), None, False
        return drv.theta.copy(), None if drv.u is None else drv.u.copy(), drv.n >= self.cfg.warmup

    def blocks(self, vids: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """Per-vehicle A (n, d, d) and B (n, d, 1) of ``vids`` (for the condensed predictor)."""
        d = self.A.shape[0]
        mats = [self.matrices(v) for v in vids]
        if not mats:
            return np.zeros((0, d, d)), np.zeros((0, d, 1))
        return np.stack([m[0] for m in mats]), np.stack([m[1] for m in mats])

    def theta(self, vid: str) -> np.ndarray:
        """Current coefficients of ``vid`` (the trained ones for an unknown id)."""
        drv = self.drivers.get(vid)
        return self.trained.copy() if drv is None else drv.theta.copy()

    def forget(self, keep: set[str] | list[str]) -> None:
        """Drop the state of every id not in ``keep`` (a vehicle that left resets)."""
        keep = set(keep)
        for vid in [v for v in self.drivers if v not in keep]:
            del self.drivers[vid]

    def stats(self) -> dict[str, int]:
        return {
            "drivers": len(self.drivers),
            "samples": sum(d.n for d in self.drivers.values()),
            "rejected": sum(d.rejected for d in self.drivers.values()),
        }


# ---- the evaluator's online protocol ----------------------------------------------------------
def driver_key(event_id: str) -> str:
    """Which driver an event belongs to: for field data the pair without its piece and
    segment suffixes (``field:<pair>[_s<j>]:<k>``), else the event itself."""
    if event_id.startswith("field:") and event_id.count(":") >= 2:
        pid = event_id.split(":", 1)[1].rsplit(":", 1)[0]
        return "field:" + re.sub(r"_s\d+$", "", pid)
    return event_id


def online_predictions(
    model: Any,
    w: Any,
    steps: Any,
    cfg: AdaptConfig | None = None,
    batch: int = 2048,
    states: np.ndarray | None = None,
    every: int = 25,
) -> tuple[np.ndarray, dict[str, Any]]:
    """Predictions (n, F, 3) [h, v, dv] of windows ``w``, each by the model adapted only on
    its driver's data before the window (online protocol).

    As in the controller (``adapt_every``), the adapted row is taken every ``every``
    steps of a driver's data: a window ending at T uses the row fitted on the data up
    to the last such refresh at or before T.

    Args:
        model: an exported physics-structured model (A, B, C, P, dt, encode).
        w: the evaluation windows. steps: stride-1 windows of the same events (every
            step a driver's adapter sees), same P and F. states: their encoded states
            (n_steps, d), when already computed.
    Returns:
        predictions and a report (drivers, samples, rejected, windows using an adapted row).
    """
    ad = DriverAdapter(model.A, model.B, model.dt, cfg)
    at: dict[tuple[str, int], tuple[int, np.ndarray]] = {}  # window key -> (refresh id, s(T))
    need = {(w.event_ids[e], int(st)) for e, st in zip(w.event, w.start, strict=False)}
    order = sorted(range(len(steps.event_ids)), key=lambda k: (driver_key(steps.event_ids[k]), steps.event_ids[k]))
    refreshes: list[tuple[np.ndarray, np.ndarray] | None] = [None]
    clock, seen = 0, 0
    prev: int | None = None  # the piece before k in ``order``
    for k in order:
        idx = np.flatnonzero(steps.event == k)
        idx = idx[np.argsort(steps.start[idx])]
        if states is not None:
            s_all = states[idx]
        else:
            s_all = (
                np.concatenate([model.encode(steps.history()[idx[i : i + batch]]) for i in range(0, len(idx), batch)])
                if len(idx)
                else np.zeros((0, model.A.shape[0]))
            )
        drv = driver_key(steps.event_ids[k])
        if prev is None or drv != driver_key(steps.event_ids[prev]):
            refreshes.append(None)  # a new driver: the trained row until his first refresh
            seen = 0
        prev = k
        clock += 2  # a new piece is not one step after the last one
        for j, i in enumerate(idx):
            ad.observe(drv, s_all[j], clock + int(steps.start[i]))
            seen += 1
            if seen % every == 0:
                theta, u, in_use = ad.snapshot(drv)
                refreshes.append(ad.bounded(theta, u)[1:] if in_use and u is not None else None)
            key = (steps.event_ids[k], int(steps.start[i]))
            if key in need:
                at[key] = (len(refreshes) - 1, s_all[j])
        clock += int(steps.start[idx[-1]]) if len(idx) else 0
    pred, used = _rollout_adapted(ad, w, at, refreshes, model.C)
    return pred, {**ad.stats(), "windows": len(w), "windows_adapted": used, "refresh_every": every}


def _rollout_adapted(ad: DriverAdapter, w: Any, at: dict, refreshes: list, C: np.ndarray) -> tuple[np.ndarray, int]:
    vl = w.v_leader().astype(np.float64)
    out = np.empty((len(w), w.F, 3))
    used = 0
    for n, (e, st) in enumerate(zip(w.event, w.start, strict=False)):
        ref, s = at[(w.event_ids[e], int(st))]
        A, B = refreshes[ref] if refreshes[ref] is not None else (ad.A, ad.B)
        used += refreshes[ref] is not None
        for f in range(w.F):
            s = A @ s + B[:, 0] * vl[n, f]
            out[n, f] = C @ s
    return out, used
