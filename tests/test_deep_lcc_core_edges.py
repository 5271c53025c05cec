"""DeeP-LCC core: Hankel edge cases and the QP's data-independent parts, by hand
(kills mutants of koopsumo/control/deep_lcc/core.py listed in docs/MUTATION.md)."""

from __future__ import annotations

import numpy as np
import pytest

from koopsumo.control.deep_lcc.core import DeepLccCore, DeepLccSettings, hankel


def test_hankel_of_a_scalar_signal_and_its_smallest_size() -> None:
    H = hankel([1, 2, 3, 4], 2)  # a list of ints, one channel
    assert H.dtype == float and H.tolist() == [[1, 2, 3], [2, 3, 4]]
    one = hankel(np.arange(3.0), 3)  # T == depth: exactly one column
    assert one.shape == (3, 1) and one[:, 0].tolist() == [0, 1, 2]
    with pytest.raises(ValueError, match="hankel: 2 samples are fewer than the depth 3"):
        hankel(np.arange(2.0), 3)


def test_core_matrices_by_hand() -> None:
    """Tini 2, N 3, one CAV (m 1), one HDV (n 1): p = 2 outputs [v~, s~]."""
    rng = np.random.default_rng(0)
    T = 40
    ud, ed, yd = rng.uniform(-1, 1, T).tolist(), rng.uniform(-1, 1, T), rng.normal(size=(T, 2))
    s = DeepLccSettings(t_ini=2, horizon=3, weight_v=1.5, weight_s=0.25, weight_u=0.3, lambda_g=7.0, lambda_y=11.0)
    c = DeepLccCore(ud, ed, yd, s)
    L, ng = 5, T - 5 + 1
    assert (c.m, c.p, c.n, c.ng) == (1, 2, 1, ng)
    U = np.array([[ud[j + i] for j in range(ng)] for i in range(L)])
    np.testing.assert_array_equal(c.Up, U[:2])
    np.testing.assert_array_equal(c.Uf, U[2:])
    Y = np.vstack([yd[i : i + ng].T for i in range(L)])  # rows (step, output)
    np.testing.assert_array_equal(c.Yp, Y[:4])
    np.testing.assert_array_equal(c.Yf, Y[4:])
    q = np.tile([1.5, 0.25], 3)
    P = c.Yf.T @ np.diag(q) @ c.Yf + 0.3 * c.Uf.T @ c.Uf + 7.0 * np.eye(ng) + 11.0 * c.Yp.T @ c.Yp
    np.testing.assert_allclose(c.P, P, rtol=1e-12)
    # constraint rows: Up (2), Ep (2), Ef (3), Uf (3), the spacing rows of Yf (3: output 1 of each step)
    np.testing.assert_array_equal(c.A, np.vstack([c.Up, c.Ep, c.Ef, c.Uf, c.Yf[[1, 3, 5]]]))
    assert c.n_eq == 2 + 2 + 3
    assert c.rank["inputs_rows"] == 2 * L and c.rank["full_rows"] == 4 * L and c.rank["columns"] == ng


def test_lcc_matrices_by_hand() -> None:
    """[CAV, HDV, CAV, CAV]: the docstring's equations written out; the CAVs' alphas
    (given here) must be ignored."""
    from koopsumo.predictor.lcc import lcc_continuous, output_matrix

    al = np.array([[9.0, 9.0, 9.0], [0.04, 0.37, 0.28], [8.0, 8.0, 8.0], [7.0, 7.0, 7.0]])
    A, B, H = lcc_continuous([True, False, True, True], al)
    want = np.zeros((8, 8))
    for i in range(4):
        want[2 * i, 2 * i + 1] = -1.0
        if i:
            want[2 * i, 2 * i - 1] = 1.0
    want[3, 2], want[3, 3], want[3, 1] = 0.04, -0.37, 0.28  # the HDV's row
    np.testing.assert_array_equal(A, want)
    Bw = np.zeros((8, 3))
    Bw[1, 0] = Bw[5, 1] = Bw[7, 2] = 1.0
    np.testing.assert_array_equal(B, Bw)
    np.testing.assert_array_equal(H[:, 0], [1, 0, 0, 0, 0, 0, 0, 0])  # CAV first: no alpha3 term
    _, _, H2 = lcc_continuous([False, True], al[1:3])
    np.testing.assert_array_equal(H2[:, 0], [1, 0.28, 0, 0])
    C = output_matrix([True, False, True, True])
    Cw = np.zeros((7, 8))
    for i in range(4):
        Cw[i, 2 * i + 1] = 1.0
    Cw[4, 0] = Cw[5, 4] = Cw[6, 6] = 1.0
    np.testing.assert_array_equal(C, Cw)


def test_solution_matches_the_past_outputs() -> None:
    """lambda_y ||Yp g - y_ini||^2 with lambda_y = 1e4 ties the plan to the measured
    past: the residual is a small fraction of y_ini (a dropped linear term is not)."""
    from test_baselines_deep_lcc import _linear_platoon, _simulate

    rng = np.random.default_rng(5)
    Ad, Bd, Hd, C = _linear_platoon()
    T = 400
    ud, ed = rng.uniform(-1, 1, (T, 2)), rng.uniform(-1, 1, T)
    yd = _simulate(Ad, Bd, Hd, C, np.zeros(Ad.shape[0]), ud, ed)
    core = DeepLccCore(ud, ed, yd, DeepLccSettings(t_ini=8, horizon=15))
    x0 = rng.normal(0, 2, Ad.shape[0])
    u_past, e_past = rng.uniform(-0.3, 0.3, (8, 2)), np.zeros(8)
    y_past = _simulate(Ad, Bd, Hd, C, x0, u_past, e_past)
    _, _, res = core.solve(u_past, e_past, y_past, np.full(2, -30.0), np.full(2, 30.0))
    assert res.ok
    r = np.linalg.norm(core.Yp @ core.g - y_past.reshape(-1))
    assert r < 0.05 * np.linalg.norm(y_past), (r, np.linalg.norm(y_past))
