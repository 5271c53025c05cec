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
    Y = np.vstack([yd[i:i + ng].T for i in range(L)])  # rows (step, output)
    np.testing.assert_array_equal(c.Yp, Y[:4])
    np.testing.assert_array_equal(c.Yf, Y[4:])
    q = np.tile([1.5, 0.25], 3)
    P = c.Yf.T @ np.diag(q) @ c.Yf + 0.3 * c.Uf.T @ c.Uf + 7.0 * np.eye(ng) + 11.0 * c.Yp.T @ c.Yp
    np.testing.assert_allclose(c.P, P, rtol=1e-12)
    # constraint rows: Up (2), Ep (2), Ef (3), Uf (3), the spacing rows of Yf (3: output 1 of each step)
    np.testing.assert_array_equal(c.A, np.vstack([c.Up, c.Ep, c.Ef, c.Uf, c.Yf[[1, 3, 5]]]))
    assert c.n_eq == 2 + 2 + 3
    assert c.rank["inputs_rows"] == 2 * L and c.rank["full_rows"] == 4 * L and c.rank["columns"] == ng
