"""Condensed predictor (paper Eq. 25-31) against step-by-step rollouts."""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.errors import DataError
from koopsumo.predictor import CondensedPredictor, cav_matrices, cav_rollout, command_speed

DT = 0.12
N = 10


def random_blocks(d: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    A = 0.9 * np.eye(d) + 0.05 * rng.standard_normal((d, d))
    return A, 0.1 * rng.standard_normal((d, 1)), rng.standard_normal((3, d))


def reference_rollout(kinds, A, B, C, cav_x, hdv_s, v0, U):
    """Vehicle by vehicle, step by step, with plain loops (independent of the predictor)."""
    G = sum(k == "cav" for k in kinds)
    Ac, Bc, Ec = cav_matrices(DT)
    states = []
    ci = hi = 0
    for k in kinds:
        if k == "cav":
            states.append(np.array(cav_x[ci], float))
            ci += 1
        else:
            states.append(np.array(hdv_s[hi], float))
            hi += 1
    out = np.zeros((N, len(kinds), 3))
    Uk = np.asarray(U).reshape(N, G)
    for t in range(N):
        speeds = [s[1] if k == "cav" else float(C[1] @ s) for k, s in zip(kinds, states, strict=False)]
        new, g = [], 0
        for i, (k, s) in enumerate(zip(kinds, states, strict=False)):
            vl = v0 if i == 0 else speeds[i - 1]
            if k == "cav":
                new.append(Ac @ s + Bc[:, 0] * Uk[t, g] + Ec[:, 0] * vl)
                g += 1
            else:
                new.append(A @ s + B[:, 0] * vl)
        states = new
        for i, (k, s) in enumerate(zip(kinds, states, strict=False)):
            out[t, i] = s if k == "cav" else C @ s
    return out


COMPOSITIONS = [
    ("cav",),
    ("cav", "hdv", "hdv", "hdv"),  # HDV behind CAV, HDV behind HDV
    ("cav", "cav", "hdv"),  # CAV behind CAV
    ("cav", "hdv", "cav", "hdv", "hdv"),  # CAV behind HDV
    ("hdv", "cav", "hdv"),  # HDV first (behind the held leader)
    ("hdv", "hdv"),  # no input at all
]


@pytest.mark.parametrize("kinds", COMPOSITIONS)
def test_condensed_equals_rollouts(kinds):
    d = 5
    A, B, C = random_blocks(d, seed=len(kinds))
    rng = np.random.default_rng(1)
    pred = CondensedPredictor(kinds, A, B, C, DT, N)
    cav_x = rng.normal([40, 25, 0], [5, 2, 0.5], size=(pred.G, 3))
    hdv_s = rng.standard_normal((pred.nh, d))
    v0 = 23.5
    U = rng.standard_normal(N * pred.G)
    es = pred.predict(cav_x, hdv_s, v0, U)
    ref = reference_rollout(kinds, A, B, C, cav_x, hdv_s, v0, U)
    np.testing.assert_allclose(es, ref, rtol=1e-10, atol=1e-9)
    # the same through the explicit stacked matrices S(t+1) = A_S S + B_S U + w v0, ES = C_S S
    A_S, B_S, C_S, w = pred.stacked()
    S = pred.pack_state(cav_x, hdv_s)
    for k in range(N):
        S = A_S @ S + B_S @ U[k * pred.G : (k + 1) * pred.G] + w[:, 0] * v0
        np.testing.assert_allclose(C_S @ S, es[k].reshape(-1), rtol=1e-10, atol=1e-9)
    # and through Phi S + Gamma U + psi v0 (Eq. 31)
    full = pred.phi() @ pred.pack_state(cav_x, hdv_s) + pred.gamma @ U + pred.psi_unit[:, 0] * v0
    np.testing.assert_allclose(full, es.reshape(-1), rtol=1e-10, atol=1e-9)


def test_psi_is_the_held_leader_response():
    """With zero state and input, only the held leader speed drives the chain."""
    A, B, C = random_blocks(4, seed=3)
    pred = CondensedPredictor(("cav", "hdv"), A, B, C, DT, N)
    es = pred.predict(np.zeros((1, 3)), np.zeros((1, 4)), 20.0, np.zeros(N))
    # the CAV gap opens by dt * 20 per step; its speed stays 0
    np.testing.assert_allclose(es[:, 0, 0], DT * 20.0 * np.arange(1, N + 1))
    np.testing.assert_allclose(es[:, 0, 1], 0.0)
    np.testing.assert_allclose(es.reshape(-1), 20.0 * pred.psi_unit[:, 0])


def test_gamma_is_causal_and_block_toeplitz():
    A, B, C = random_blocks(4, seed=4)
    pred = CondensedPredictor(("cav", "hdv", "cav", "hdv"), A, B, C, DT, N)
    G, ny = pred.G, pred.ny
    for k in range(N):  # output step k+1 does not depend on inputs at steps > k
        assert np.all(pred.gamma[k * ny : (k + 1) * ny, (k + 1) * G :] == 0.0)
    np.testing.assert_allclose(pred.gamma[ny : 2 * ny, G : 2 * G], pred.gamma[:ny, :G])
    # the first HDV (behind CAV 0) does not respond to CAV 1's input (causality along the chain)
    assert np.all(pred.gamma[:, 1::G].reshape(N, pred.n, 3, N)[:, 1] == 0.0)


def test_cav_kinematics_and_command():
    x = cav_rollout(np.array([40.0, 25.0, 0.5]), np.array([1.0, -2.0]), np.array([24.0, 24.0]), DT)
    np.testing.assert_allclose(x[0], [40 + DT * (24 - 25), 25 + DT * 0.5, 0.5 + DT * 1.0])
    assert command_speed(25.0, 0.5, 1.0, DT) == pytest.approx(25.0 + DT * (0.5 + DT * 1.0))


def test_large_composition_builds_from_blocks_quickly():
    """50 vehicles at d = 64: built from the blocks, no dense powers of A_S (n_S = 2590)."""
    A, B, C = random_blocks(64, seed=5)
    kinds = ["cav" if i % 5 == 0 else "hdv" for i in range(50)]
    pred = CondensedPredictor(kinds, A, B, C, DT, N)
    pred.free_response(np.zeros((pred.G, 3)), np.zeros((pred.nh, 64)), 25.0)
    assert pred.gamma.shape == (N * 150, N * 10)
    # no dense stacked matrix (n_S x n_S, n_S = 10 * 3 + 40 * 64 = 2590) is kept anywhere:
    # structure, not a wall-clock threshold on a shared machine
    n_s = 10 * 3 + 40 * 64
    for name, val in vars(pred).items():
        shape = getattr(val, "shape", ())
        assert not (len(shape) == 2 and min(shape) >= n_s), (name, shape)


def test_bad_blocks_raise_data_error():
    A, B, C = random_blocks(4, seed=6)
    with pytest.raises(DataError, match="expected"):
        CondensedPredictor(("cav", "hdv"), A, B, C[:, :3], DT, N)
    with pytest.raises(DataError, match="kinds"):
        CondensedPredictor(("cav", "bus"), A, B, C, DT, N)


def test_cut_chain_is_the_union_of_its_subsystems():
    """Holding the leader speed at each subsystem start decouples the chain exactly."""
    A, B, C = random_blocks(4, seed=7)
    parts = [("cav", "hdv", "hdv"), ("cav", "hdv"), ("cav",)]
    kinds = sum(parts, ())
    held = [0, 3, 5]
    whole = CondensedPredictor(kinds, A, B, C, DT, N, held=held)
    rng = np.random.default_rng(2)
    cav_x = rng.standard_normal((3, 3))
    hdv_s = rng.standard_normal((3, 4))
    v0 = np.array([25.0, 22.0, 21.0])
    U = rng.standard_normal(N * 3)
    es = whole.predict(cav_x, hdv_s, v0, U).reshape(N, -1, 3)
    hi = 0
    for g, (part, start) in enumerate(zip(parts, held, strict=False)):
        sub = CondensedPredictor(part, A, B, C, DT, N)
        nh = sub.nh
        e = sub.predict(cav_x[g : g + 1], hdv_s[hi : hi + nh], v0[g], U.reshape(N, 3)[:, g])
        np.testing.assert_allclose(es[:, start : start + len(part)], e, atol=1e-10)
        hi += nh
    A_S, B_S, C_S, w = whole.stacked()
    S = whole.pack_state(cav_x, hdv_s)
    for k in range(N):
        S = A_S @ S + B_S @ U[k * 3 : (k + 1) * 3] + w @ v0
    np.testing.assert_allclose(C_S @ S, es[-1].reshape(-1), atol=1e-9)


@pytest.mark.parametrize(
    "comm, part, expect",
    [
        ("full", "none", [([3, 4, 5, 6, 7], 2)]),
        ("full", "per_cav", [([3, 4], 2), ([5, 6, 7], 4)]),
        ("follower_only", "none", [([3, 4], 2), ([5, 6], 4)]),
    ],
)
def test_split_systems_leaves_out_front_hdvs(comm, part, expect):
    from koopsumo.predictor.systems import split_systems

    is_cav = np.array([False, False, False, True, False, True, False, False])  # head h h c h c h h
    got = split_systems(is_cav, comm, part)
    assert [(m.tolist(), ld) for m, ld in got] == expect
    assert split_systems(np.zeros(4, bool)) == []
