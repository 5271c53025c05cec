"""DeeP-LCC's data-driven predictive control, plant-independent (numpy + OSQP).

Wang, Zheng, Li, Xu, "DeeP-LCC: Data-EnablEd Predictive Leading Cruise Control in
Mixed Traffic Flow", IEEE TCST 2023; reference code soc-ucsd/DeeP-LCC
(``qp_DeeP_LCC``). See docs/DESIGN.md §8.

Offline: samples ``(u(j), eps(j), y(j))``, j = 0..T-1, with u (m,) CAV accelerations
[m/s^2], eps the head's speed error [m/s] and y (p,) = ``[v~_1..v~_n, s~ of CAVs]``
[m/s, m]. Block Hankel matrices of depth ``L = Tini + N`` (column j stacks samples
j..j+L-1, time-major) split into past (first Tini block rows: Up, Ep, Yp) and future
(last N: Uf, Ef, Yf).

Online QP in ``g`` (T-L+1,), OSQP form ``0.5 g'Pg + q'g``::

    min  ||Yf g||^2_Qbar + ||Uf g||^2_Rbar + lambda_g ||g||^2 + lambda_y ||Yp g - y_ini||^2
    s.t. Up g = u_ini,  Ep g = eps_ini,  Ef g = 0,
         u_min <= Uf g <= u_max,  s_lo <= (Yf g)_s <= s_hi

``Qbar = I_N kron diag(weight_v I_n, weight_s I_m)``, ``Rbar = I_N kron weight_u I_m``.
P and the constraint matrix are constant: OSQP is set up once, each step updates q, l,
u (warm-started from the previous solution). ``form="dual"`` solves the same QP exactly in
its dual with factors computed once (:mod:`.dual`; the controller's default), ``"reduced"``
(OSQP only) in the values of its constraint rows (:mod:`.reduced`: opt-in, as its rank
truncation changes the closed loop measurably); ``"g"`` (the default here) is OSQP on g.
Scale as the reference's ``quadprog`` call: P = H, q = -lambda_y Yp' y_ini (the objective
above halved). The Hessian is badly conditioned
(lambda_y Yp'Yp next to lambda_g I); docs/DESIGN.md §8: eps_abs = eps_rel = 1e-4 with
polishing off solves every step; tighter tolerances were much slower.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.control.deep_lcc.dual import DualQP
from koopsumo.control.deep_lcc.reduced import ReducedQP
from koopsumo.control.deep_lcc.settings import DeepLccSolver, DeepLccWeights
from koopsumo.control.setting_groups import LccBounds
from koopsumo.predictor.qp import DenseQP, QPResult

#: OSQP settings of docs/DESIGN.md §8 for DeeP-LCC (the ``solver`` defaults of
#: :class:`~koopsumo.control.deep_lcc.settings.DeepLccSolver`, which says why)
DEEP_LCC_OSQP: dict[str, Any] = DeepLccSolver().osqp_options()
_W, _B = DeepLccWeights(), LccBounds()


def hankel(w: np.ndarray, depth: int) -> np.ndarray:
    """Block Hankel matrix of a signal.

    Args:
        w: (T, d) samples, time first. depth: L block rows.
    Returns:
        (L d, T - L + 1); column j is ``[w(j); w(j+1); ...; w(j+L-1)]``.
    """
    w = np.asarray(w, float)
    if w.ndim == 1:
        w = w[:, None]
    T, d = w.shape
    cols = T - depth + 1
    if cols < 1:
        raise ValueError(f"hankel: {T} samples are fewer than the depth {depth}")
    idx = np.arange(depth)[:, None] + np.arange(cols)[None, :]
    return w[idx].transpose(0, 2, 1).reshape(depth * d, cols)


@dataclass
class DeepLccSettings:
    """Horizons [steps], weights, regularisation and bounds (reference defaults at
    Ts = 0.05 s: Tini 20, N 50; koopsumo's controller rescales them to dt; the other
    defaults are the controller's settings', :mod:`koopsumo.control.deep_lcc.settings`)."""

    t_ini: int = 20
    horizon: int = 50
    weight_v: float = _W.v
    weight_s: float = _W.s
    weight_u: float = _W.u
    lambda_g: float = _W.lambda_g
    lambda_y: float = _W.lambda_y
    u_min: float = _B.u_min
    u_max: float = _B.u_max
    osqp: dict[str, Any] = field(default_factory=lambda: dict(DEEP_LCC_OSQP))


class DeepLccCore:
    """Hankel matrices and the set-up QP of one data set.

    Args:
        ud: (T, m) inputs. ed: (T,) head errors. yd: (T, p) outputs, p = n + m, the
            last m the CAV spacing errors.
        settings: :class:`DeepLccSettings`. backend: QP backend name.
        spacing: None (the reference's rows on s~ of each CAV) or (m, 2) time gaps
            ``[T_lo, T_hi]`` per CAV: rows ``s~ - T v~`` (speed-dependent bounds);
            v_index (m,) the CAVs' v~ positions in y.
        soft: one slack per spacing row (quadratic penalty ``slack_weight``), so the
            QP is feasible whatever the bounds.
    Attributes:
        rank: dict with the ranks and row counts of the input Hankel ``[Up;Ep;Uf;Ef]``
            and of the full ``[U;E;Y]`` (the fundamental lemma needs the first to have
            full row rank).
    """

    def __init__(
        self,
        ud: np.ndarray,
        ed: np.ndarray,
        yd: np.ndarray,
        settings: DeepLccSettings | None = None,
        backend: str = "osqp",
        spacing: np.ndarray | None = None,
        v_index: np.ndarray | None = None,
        soft: bool = False,
        slack_weight: float = 1e4,
        form: str = "g",
    ) -> None:
        s = settings or DeepLccSettings()
        self.s = s
        ud = np.asarray(ud, float).reshape(len(ud), -1)
        ed = np.asarray(ed, float).reshape(-1, 1)
        yd = np.asarray(yd, float).reshape(len(yd), -1)
        self.m, self.p = ud.shape[1], yd.shape[1]
        self.n = self.p - self.m
        Ti, N = s.t_ini, s.horizon
        L = Ti + N
        U, E, Y = hankel(ud, L), hankel(ed, L), hankel(yd, L)
        m, p = self.m, self.p
        self.Up, self.Uf = U[: Ti * m], U[Ti * m :]
        self.Ep, self.Ef = E[:Ti], E[Ti:]
        self.Yp, self.Yf = Y[: Ti * p], Y[Ti * p :]
        self.ng = U.shape[1]
        inputs = np.vstack([U, E])
        full = np.vstack([U, E, Y])
        self.rank = {
            "inputs": int(np.linalg.matrix_rank(inputs)),
            "inputs_rows": inputs.shape[0],
            "full": int(np.linalg.matrix_rank(full)),
            "full_rows": full.shape[0],
            "columns": self.ng,
        }
        qy = np.tile(np.concatenate([np.full(self.n, s.weight_v), np.full(m, s.weight_s)]), N)
        P = (
            self.Yf.T @ (qy[:, None] * self.Yf)
            + s.weight_u * (self.Uf.T @ self.Uf)
            + s.lambda_g * np.eye(self.ng)
            + s.lambda_y * (self.Yp.T @ self.Yp)
        )
        self.P = P  # the reference's quadprog scale (0.5 g'Pg): same minimiser, same tolerances
        S, self.row_step, self.row_cav, self.row_kind = self._spacing_rows(spacing, v_index)
        self.n_rows = S.shape[0]
        self.ns = self.n_rows if soft else 0
        self.A = np.vstack([self.Up, self.Ep, self.Ef, self.Uf, S])
        self.n_eq = Ti * m + Ti + N
        if self.ns:  # one slack per spacing row, penalised like the cost (0.5 rho s^2)
            ng = self.ng
            self.A = np.hstack([self.A, np.vstack([np.zeros((self.A.shape[0] - self.ns, self.ns)), np.eye(self.ns)])])
            self.P = np.block([[P, np.zeros((ng, self.ns))], [np.zeros((self.ns, ng)), slack_weight * np.eye(self.ns)]])
        self._setup_qp(P, S, backend, form, slack_weight)
        self._u_lo = np.full(N * m, s.u_min)
        self._u_hi = np.full(N * m, s.u_max)
        self.g: np.ndarray | None = None
        self.slack_max = 0.0

    def _setup_qp(self, P: np.ndarray, S: np.ndarray, backend: str, form: str, slack_weight: float) -> None:
        """The QP in g on OSQP (or the dense backend) (``form`` g), solved exactly in its
        dual (``dual``, :mod:`.dual`), or the reduced QP (``reduced``, OSQP only)."""
        s = self.s
        self.reduced: ReducedQP | DualQP | None = None  #: the QP solved over its rows (reduced or dual)
        Mc = np.vstack([self.Up, self.Ep, self.Ef, self.Uf, S])
        if backend == "osqp" and form == "reduced":
            try:  # the same QP in the values of its rows (:mod:`.reduced`)
                self.reduced = ReducedQP(P, Mc, self.n_eq, self.ns, slack_weight, self.Yp, s.lambda_y, s.osqp)
            except (ValueError, np.linalg.LinAlgError):
                self.reduced = None  # no null space left (rank >= len(g)): solve in g
        elif form == "dual" and backend == "osqp":
            try:  # the same QP, exactly, in its multipliers (:mod:`.dual`)
                N, uf0 = s.horizon, self.n_eq
                blocks = ((uf0, N * self.m, self.m), (uf0 + N * self.m, len(S), len(S) // N))  # Uf, spacing rows
                self.reduced = DualQP(P, Mc, self.n_eq, self.ns, slack_weight, self.Yp, s.lambda_y, blocks)
            except (ValueError, np.linalg.LinAlgError):
                self.reduced = None  # dependent rows without slacks: solve in g
        self.form = "g" if self.reduced is None else form
        if self.reduced is None:
            self.qp = DenseQP(backend, **(s.osqp if backend == "osqp" else {}))
            rows = self.A.shape[0]
            self.qp.setup(self.P, np.zeros(self.ng + self.ns), self.A, np.full(rows, -np.inf), np.full(rows, np.inf))

    def _spacing_rows(
        self, spacing: np.ndarray | None, v_index: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Rows of the spacing constraints on g: per step k and CAV j, ``s~_j`` (paper) or
        ``s~_j - T_lo v~_j`` (kind lo) and ``s~_j - T_hi v~_j`` (kind hi)."""
        N, m, p, n = self.s.horizon, self.m, self.p, self.n
        if spacing is None:
            spec = [(k, j, 0.0, "h") for k in range(N) for j in range(m)]
        else:
            sp_ = np.asarray(spacing, float).reshape(m, 2)
            spec = [(k, j, sp_[j, c], kd) for k in range(N) for c, kd in ((0, "lo"), (1, "hi")) for j in range(m)]
        s_rows = np.array([k * p + n + j for k, j, _, _ in spec], dtype=int)
        S = self.Yf[s_rows]
        if spacing is not None:
            vi = np.asarray(v_index, int)
            v_rows = np.array([k * p + vi[j] for k, j, _, _ in spec], dtype=int)
            S = S - np.array([c for _, _, c, _ in spec])[:, None] * self.Yf[v_rows]
        return (S, np.array([x[0] for x in spec]), np.array([x[1] for x in spec]), np.array([x[3] for x in spec]))

    def solve(
        self,
        u_ini: np.ndarray,
        e_ini: np.ndarray,
        y_ini: np.ndarray,
        s_lo: np.ndarray,
        s_hi: np.ndarray,
        e_future: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray, QPResult]:
        """One DeeP-LCC step.

        Args:
            u_ini: (Tini, m). e_ini: (Tini,). y_ini: (Tini, p) past samples.
            s_lo, s_hi: bounds of the spacing rows [m]: (m,) per CAV for every step,
                or (n_rows,) one per row (``row_step``, ``row_cav``, ``row_kind``).
            e_future: (N,) the future head error ``Ef g`` (default 0, the reference).
        Returns:
            u (N, m) planned inputs ``Uf g``, y (N, p) predicted outputs ``Yf g``, and
            the solver result (u, y are None-free only when ``res.x`` exists).
        """
        N, m = self.s.horizon, self.m
        y_col = np.asarray(y_ini, float).reshape(-1)
        ef = np.zeros(N) if e_future is None else np.asarray(e_future, float).reshape(N)
        eq = np.concatenate([np.asarray(u_ini, float).reshape(-1), np.asarray(e_ini, float).reshape(-1), ef])
        s_lo, s_hi = (np.asarray(b, float).reshape(-1) for b in (s_lo, s_hi))
        if len(s_lo) != self.n_rows:
            s_lo, s_hi = np.tile(s_lo, N), np.tile(s_hi, N)
        if self.reduced is not None:
            lo, hi = np.concatenate([self._u_lo, s_lo]), np.concatenate([self._u_hi, s_hi])
            res, g = self.reduced.solve(eq, y_col, lo, hi)
        else:
            lo = np.concatenate([eq, self._u_lo, s_lo])
            hi = np.concatenate([eq, self._u_hi, s_hi])
            q = np.concatenate([-self.s.lambda_y * (self.Yp.T @ y_col), np.zeros(self.ns)])
            self.qp.update(q=q, l=lo, u=hi)
            res = self.qp.solve()
            g = None if res.x is None else res.x[: self.ng]
        if res.x is None or g is None:
            return np.full((N, m), np.nan), np.full((N, self.p), np.nan), res
        self.g = g
        slack = res.x[len(res.x) - self.ns :] if self.ns else np.zeros(0)
        self.slack_max = float(np.max(np.abs(slack))) if self.ns else 0.0
        return (self.Uf @ self.g).reshape(N, m), (self.Yf @ self.g).reshape(N, self.p), res

    def predict(
        self, u_ini: np.ndarray, e_ini: np.ndarray, y_ini: np.ndarray, u_f: np.ndarray, e_f: np.ndarray
    ) -> np.ndarray:
        """Fundamental-lemma prediction (no regularisation): the least-norm g with
        ``[Up;Ep;Yp;Uf;Ef] g = [u_ini;e_ini;y_ini;u_f;e_f]``; returns ``Yf g`` (N, p)."""
        M = np.vstack([self.Up, self.Ep, self.Yp, self.Uf, self.Ef])
        b = np.concatenate([np.ravel(u_ini), np.ravel(e_ini), np.ravel(y_ini), np.ravel(u_f), np.ravel(e_f)])
        g = np.linalg.lstsq(M, b, rcond=None)[0]
        yf: np.ndarray = (self.Yf @ g).reshape(self.s.horizon, self.p)
        return yf
