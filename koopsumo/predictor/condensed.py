"""Composition -> block-lower-triangular stacked system -> condensed prediction.

For an ordered system of vehicles behind a leader whose speed is held constant (the
head vehicle, or in a partitioned platoon the vehicle ahead of the subsystem's CAV),
each vehicle is a CAV (state ``[h, v, a]``, :mod:`koopsumo.predictor.kinematics`) or an
HDV (Koopman state ``s`` of dimension d, ``s(t+1) = A s + B v_l``, ``es = C s``, paper
Eq. 23-24). The leader speed ``v_l`` of vehicle i is the predicted speed of vehicle
i-1 (``C_v s`` for an HDV, the ``v`` entry for a CAV) and, for vehicle 0, the held
leader speed ``v_0``. Stacked (paper Eq. 25-26)::

    S(t+1) = A_S S(t) + B_S U(t) + w v_0,     ES(t) = C_S S(t)

and condensed over N_P steps (Eq. 31)::

    ES = Phi S(t) + Gamma U + psi v_0,    ES = [ES(1|t); ...; ES(N_P|t)]

with U = [U(0|t); ...; U(N_P-1|t)] (time-major, G jerks per step [m/s^3]).

Nothing here forms powers of A_S. Every product with A_S is one batched step of the
chain (``A @ [s_1 ... s_nh]`` as a single matmul plus the leader couplings), so
Gamma (N_P Markov blocks of G impulse responses) costs O(N_P n d^2 G) once per
composition, and the free response ``Phi S(t) + psi v_0`` costs O(N_P n d^2) per
step without ever storing Phi (about 1500 x 5000 at 50 vehicles). Per step the free
response goes through :class:`koopsumo.predictor.free_response.FreeResponseMap`
(own responses of all vehicles in one GEMM, leader couplings as one sparse banded
product); the rollout stays as the reference (``free_response_rollout``). ``phi()`` and
``stacked()`` build the explicit matrices for tests and small systems.

Cut chains: ``held`` lists the vehicles whose leader speed is held (default: vehicle 0
only). A chain cut at every subsystem's first vehicle is the block-diagonal union of
the subsystems (Gamma is block diagonal), so one pass gives every subsystem's free
response at once; ``v_0`` is then one held speed per cut.

Output layout: ES is (N_P, n, 3) per step and vehicle, rows ``[h, v, a]`` for a CAV
and ``[h, v, dv]`` for an HDV (units m, m/s, m/s^2 or m/s); flattened row
``k * 3n + 3 i + r`` for step k+1.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp

from koopsumo.errors import DataError
from koopsumo.predictor.free_response import FreeResponseMap
from koopsumo.predictor.kinematics import cav_matrices

KINDS = ("cav", "hdv")


class CondensedPredictor:
    """Condensed N_P-step predictor of one ordered composition (cache it per kinds).

    Args:
        kinds: per vehicle, leader first: "cav" or "hdv". Vehicle 0 follows the held
            leader.
        A: (d, d), B: (d, 1), C: (3, d) Koopman blocks in physical units (C rows h, v, dv);
            or per HDV (in composition order) A (nh, d, d), B (nh, d, 1) with C shared
            (a model per driver).
        dt: step [s]. horizon: N_P [steps].
        held: positions whose leader speed is held (an external input); must include 0.
    Attributes:
        n, G, d, N: vehicles, CAVs, Koopman dim, horizon. ny = 3 n outputs per step.
        gamma: (N ny, N G) input response. psi_unit: (N ny, n_held) response to each
            held speed at 1 m/s.
        cav_idx, hdv_idx: positions of CAVs / HDVs in ``kinds``.
    """

    def __init__(
        self,
        kinds: Sequence[str],
        A: np.ndarray,
        B: np.ndarray,
        C: np.ndarray,
        dt: float,
        horizon: int = 10,
        held: Sequence[int] = (0,),
    ) -> None:
        self.kinds = tuple(kinds)
        bad = [k for k in self.kinds if k not in KINDS]
        if bad or not self.kinds:
            raise DataError(f"composition {self.kinds!r}: kinds must be a non-empty sequence of 'cav'/'hdv'")
        A, B, C = (np.asarray(m, np.float64) for m in (A, B, C))
        d = A.shape[-1]
        nh = sum(k == "hdv" for k in self.kinds)
        self.per_vehicle = A.ndim == 3
        lead = (nh,) if self.per_vehicle else ()
        if A.shape != lead + (d, d) or B.shape != lead + (d, 1) or C.shape != (3, d):
            raise DataError(
                f"Koopman blocks: A {A.shape}, B {B.shape}, C {C.shape}; "
                f"expected (d, d), (d, 1), (3, d), or per HDV ({nh}, d, d), ({nh}, d, 1), (3, d)"
            )
        if horizon < 1:
            raise DataError(f"horizon: {horizon}; allowed: >= 1")
        self.A, self.B, self.C, self.d = A, B, C, d
        self._Bv = B[..., 0]
        self._Cv = C[1]
        self.dt, self.N = float(dt), int(horizon)
        self.n = len(self.kinds)
        self.ny = 3 * self.n
        self.held = np.array(sorted(set(int(i) for i in held)), dtype=int)
        if len(self.held) == 0 or self.held[0] != 0 or self.held[-1] >= self.n:
            raise DataError(f"held: {list(self.held)}; allowed: positions in 0..{self.n - 1} including 0")
        self.is_cav = np.array([k == "cav" for k in self.kinds])
        self.cav_idx = np.flatnonzero(self.is_cav)
        self.hdv_idx = np.flatnonzero(~self.is_cav)
        self.G, self.nh = len(self.cav_idx), len(self.hdv_idx)
        # position of each vehicle inside its kind's array
        self._slot = np.empty(self.n, dtype=int)
        self._slot[self.cav_idx] = np.arange(self.G)
        self._slot[self.hdv_idx] = np.arange(self.nh)
        # explicit state layout S: per vehicle 3 (CAV) or d (HDV) entries, in order
        sizes = np.where(self.is_cav, 3, d)
        self.offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int)
        self.nS = int(sizes.sum())
        # built on first use: a chain predictor that only gives free responses (a
        # partitioned platoon's cut chain) never needs its (N ny, N G) Gamma
        self._gamma: np.ndarray | None = None
        self._psi_unit: np.ndarray | None = None
        self._free_map: FreeResponseMap | None = None

    @property
    def gamma(self) -> np.ndarray:
        """(N ny, N G) input response (built on first use, then kept)."""
        if self._gamma is None:
            self._gamma = self._build_gamma()
        return self._gamma

    @property
    def psi_unit(self) -> np.ndarray:
        """(N ny, n_held) response to each held speed at 1 m/s (built on first use)."""
        if self._psi_unit is None:
            self._psi_unit = self._build_psi()
        return self._psi_unit

    def free_map(self) -> FreeResponseMap:
        """The sparse free-response map of this composition (built on first use)."""
        if self._free_map is None:
            self._free_map = FreeResponseMap(self)
        return self._free_map

    # ---- one batched step of the chain ---------------------------------------------
    def _speeds(self, cav: np.ndarray, hdv: np.ndarray) -> np.ndarray:
        """Speeds (n, m) of every vehicle from cav (3, G, m) and hdv (d, nh, m)."""
        m = cav.shape[2] if self.G else hdv.shape[2]
        v = np.empty((self.n, m))
        if self.G:
            v[self.cav_idx] = cav[1]
        if self.nh:
            v[self.hdv_idx] = (self._Cv @ hdv.reshape(self.d, -1)).reshape(self.nh, m)
        return v

    def _step(self, cav: np.ndarray, hdv: np.ndarray, v0: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(S, v0) -> A_S S + w v0 without input; v0 (n_held, m) held leader speeds."""
        v = self._speeds(cav, hdv)
        vl = np.empty_like(v)
        vl[1:] = v[:-1]
        vl[self.held] = v0
        dt = self.dt
        cav_n = np.empty_like(cav)
        if self.G:
            cav_n[0] = cav[0] + dt * (vl[self.cav_idx] - cav[1])
            cav_n[1] = cav[1] + dt * cav[2]
            cav_n[2] = cav[2]
        hdv_n = hdv
        if self.nh and self.per_vehicle:
            hdv_n = np.einsum("jab,bjm->ajm", self.A, hdv) + self._Bv.T[:, :, None] * vl[self.hdv_idx][None]
        elif self.nh:
            m = hdv.shape[2]
            hdv_n = (self.A @ hdv.reshape(self.d, -1)).reshape(self.d, self.nh, m)
            hdv_n += self._Bv[:, None, None] * vl[self.hdv_idx][None]
        return cav_n, hdv_n

    def _output(self, cav: np.ndarray, hdv: np.ndarray) -> np.ndarray:
        """ES (n, 3, m) = C_S S."""
        m = cav.shape[2] if self.G else hdv.shape[2]
        es = np.empty((self.n, 3, m))
        if self.G:
            es[self.cav_idx] = cav.transpose(1, 0, 2)
        if self.nh:
            es[self.hdv_idx] = (self.C @ hdv.reshape(self.d, -1)).reshape(3, self.nh, m).transpose(1, 0, 2)
        return es

    def _rollout(self, cav: np.ndarray, hdv: np.ndarray, v0: np.ndarray) -> np.ndarray:
        """ES over the horizon (N, n, 3, m) from batched states, zero input."""
        out = np.empty((self.N, self.n, 3, cav.shape[2] if self.G else hdv.shape[2]))
        for k in range(self.N):
            cav, hdv = self._step(cav, hdv, v0)
            out[k] = self._output(cav, hdv)
        return out

    def _zeros(self, m: int) -> tuple[np.ndarray, np.ndarray]:
        return np.zeros((3, self.G, m)), np.zeros((self.d, self.nh, m))

    # ---- condensed blocks (once per composition) -----------------------------------
    def _build_gamma(self) -> np.ndarray:
        """Markov blocks Y_m = C_S A_S^(m-1) B_S by propagating the G impulse responses."""
        N, G, ny = self.N, self.G, self.ny
        gamma = np.zeros((N * ny, N * G))
        if G == 0:
            return gamma
        cav, hdv = self._zeros(G)
        cav[2, np.arange(G), np.arange(G)] = self.dt  # B_S: jerk enters a with dt
        marks = [self._output(cav, hdv).reshape(ny, G)]
        zero = np.zeros((len(self.held), G))
        for _ in range(N - 1):
            cav, hdv = self._step(cav, hdv, zero)
            marks.append(self._output(cav, hdv).reshape(ny, G))
        for k in range(N):  # output step k+1
            for j in range(k + 1):  # input step j
                gamma[k * ny : (k + 1) * ny, j * G : (j + 1) * G] = marks[k - j]
        return gamma

    def _build_psi(self) -> np.ndarray:
        m = len(self.held)
        cav, hdv = self._zeros(m)
        return self._rollout(cav, hdv, np.eye(m)).reshape(-1, m)

    # ---- per step ------------------------------------------------------------------
    def free_response(self, cav_x: np.ndarray, hdv_s: np.ndarray, v0: float | np.ndarray) -> np.ndarray:
        """``Phi S(t) + psi v_0`` (the prediction for U = 0), flattened (N ny,).

        Args:
            cav_x: (G, 3) CAV states [h m, v m/s, a m/s^2] in composition order.
            hdv_s: (nh, d) Koopman states of the HDVs in composition order.
            v0: held leader speed [m/s], one per ``held`` position (a scalar for one).
        """
        return self.free_map()(
            np.asarray(cav_x, float).reshape(self.G, 3),
            np.asarray(hdv_s, float).reshape(self.nh, self.d),
            np.asarray(v0, float).reshape(len(self.held)),
        )

    def leader_response(self) -> np.ndarray:
        """(N ny, n_held N) response of ES to a 1 m/s change of each held leader's speed at
        each step j = 0..N-1 alone (columns held-major), dense, by the step-by-step
        rollout (the reference for :meth:`leader_correction`; tests, small systems)."""
        nh_, N = len(self.held), self.N
        m = nh_ * N
        cav, hdv = self._zeros(m)
        out = np.empty((N, self.n, 3, m))
        for k in range(N):
            v0 = np.zeros((nh_, m))
            v0[np.arange(nh_), np.arange(nh_) * N + k] = 1.0
            cav, hdv = self._step(cav, hdv, v0)
            out[k] = self._output(cav, hdv)
        return out.reshape(-1, m)

    def leader_correction(self, dv: np.ndarray) -> np.ndarray:
        """ES change (N ny,) when the held leaders' speeds over the horizon differ from
        the held values by ``dv`` (n_held, N) [m/s] (a predicted leader, not a held one);
        one sparse product (:class:`~koopsumo.predictor.free_response.FreeResponseMap`)."""
        return self.free_map().leader(dv)

    def free_response_rollout(self, cav_x: np.ndarray, hdv_s: np.ndarray, v0: float | np.ndarray) -> np.ndarray:
        """:meth:`free_response` by the step-by-step batched rollout of the chain (the
        reference the fast map is tested against)."""
        cav = np.asarray(cav_x, float).reshape(self.G, 3).T[:, :, None].copy()
        hdv = np.asarray(hdv_s, float).reshape(self.nh, self.d).T[:, :, None].copy()
        v0 = np.asarray(v0, float).reshape(len(self.held), 1)
        return self._rollout(cav, hdv, v0).reshape(-1)

    def predict(self, cav_x: np.ndarray, hdv_s: np.ndarray, v0: float | np.ndarray, U: np.ndarray) -> np.ndarray:
        """Condensed prediction ES (N, n, 3) for the input sequence U (N G,) [m/s^3]."""
        es: np.ndarray = self.free_response(cav_x, hdv_s, v0) + self.gamma @ np.asarray(U, float)
        return es.reshape(self.N, self.n, 3)

    def hdv_blocks(self, slot: int) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) of the HDV with index ``slot`` among the HDVs (shared or its own)."""
        return (self.A[slot], self.B[slot]) if self.per_vehicle else (self.A, self.B)

    def row(self, step: int, vehicle: int, quantity: int) -> int:
        """Flat ES row for step ``step`` in 1..N, vehicle position, quantity 0/1/2."""
        return (step - 1) * self.ny + 3 * vehicle + quantity

    # ---- explicit matrices (tests, documentation, small systems) -------------------
    def pack_state(self, cav_x: np.ndarray, hdv_s: np.ndarray) -> np.ndarray:
        """Stacked state vector S (nS,) in vehicle order."""
        S = np.empty(self.nS)
        for i in range(self.n):
            o, j = self.offsets[i], self._slot[i]
            if self.is_cav[i]:
                S[o : o + 3] = cav_x[j]
            else:
                S[o : o + self.d] = hdv_s[j]
        return S

    def phi(self) -> np.ndarray:
        """Explicit Phi (N ny, nS) by propagating the unit states (small systems only)."""
        eye = np.eye(self.nS)
        cav = np.empty((3, self.G, self.nS))
        hdv = np.empty((self.d, self.nh, self.nS))
        for i in range(self.n):
            o, j = self.offsets[i], self._slot[i]
            if self.is_cav[i]:
                cav[:, j] = eye[o : o + 3]
            else:
                hdv[:, j] = eye[o : o + self.d]
        return self._rollout(cav, hdv, np.zeros((len(self.held), self.nS))).reshape(self.N * self.ny, self.nS)

    def stacked(self) -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix, np.ndarray]:
        """Sparse A_S (nS, nS), B_S (nS, G), C_S (ny, nS) and w (nS, n_held) of Eq. 25-26."""
        Acav, Bcav, Ecav = cav_matrices(self.dt)
        rows: list[list] = [[None] * self.n for _ in range(self.n)]
        cblk: list[list] = [[None] * self.n for _ in range(self.n)]
        bcol: list[list] = [[None] * max(self.G, 1) for _ in range(self.n)]
        w = np.zeros((self.nS, len(self.held)))
        held = {int(h): j for j, h in enumerate(self.held)}
        for i in range(self.n):
            cav = self.is_cav[i]
            A_i, B_i = (Acav, Ecav) if cav else self.hdv_blocks(int(self._slot[i]))
            rows[i][i] = A_i
            cblk[i][i] = np.eye(3) if cav else self.C
            into = B_i  # how the leader speed enters vehicle i
            if i in held:
                o = self.offsets[i]
                w[o : o + into.shape[0], held[i]] = into[:, 0]
            else:
                out_v = np.array([[0.0, 1.0, 0.0]]) if self.is_cav[i - 1] else self._Cv[None, :]
                rows[i][i - 1] = into @ out_v
            if cav:
                bcol[i][self._slot[i]] = Bcav
        size = [3 if c else self.d for c in self.is_cav]
        for i in range(self.n):  # give empty blocks their shape for sp.bmat
            if bcol[i][0] is None and self.G:
                bcol[i][0] = sp.csr_matrix((size[i], 1))

        def sparse(blocks: list[list]) -> sp.csr_matrix:
            # sparse blocks: sp.bmat would read a 1x1 grid of ndarrays as a 4-D array
            return sp.bmat([[None if b is None else sp.csr_matrix(b) for b in r] for r in blocks], format="csr")

        A_S, C_S = sparse(rows), sparse(cblk)
        B_S = sparse(bcol) if self.G else sp.csr_matrix((self.nS, 0))
        return A_S, B_S, C_S, w
