"""A vehicle already behind its upper spacing bound: the plan does not pay for a gap it
cannot close (``koopsumo.predictor.mpc_problem.relax_upper``).

On the city grid a CAV taken over after a junction is often 40-60 m behind the upper
bound of the speed-aware spacing (far behind a leader that drives away). Held as it
was, the upper row cost a quadratic slack of order 1e8 and OSQP stopped at its
iteration limit (87 of 6,764 solves on seed 1, about 100 ms each). Relaxed to the free
response while the vehicle is outside, the QP is solved and the CAV still speeds up
(the speed tracking pulls it); inside the bound nothing changes.
"""

from __future__ import annotations

import numpy as np

from koopsumo.predictor import CondensedPredictor
from koopsumo.predictor.mpc_problem import MpcBounds, MpcProblem, MpcWeights, relax_upper
from koopsumo.predictor.qp import make_qp

DT, N = 0.12, 10
LINES = np.array([[4.0, 0.5, 32.0, 4.5]])  # lo0, loT, hi0, hiT: at 10 m/s the gap may be 9..77 m


def _problem() -> tuple[CondensedPredictor, MpcProblem]:
    z = np.zeros((1, 1))
    pred = CondensedPredictor(("cav",), z, z, np.zeros((3, 1)), DT, N)
    return pred, MpcProblem(pred, MpcWeights(), MpcBounds(), LINES)


def _solve(gap: float, v: float, v_leader: float, v_ref: float) -> tuple[np.ndarray, np.ndarray, str, float]:
    """(upper row bounds, slacks, OSQP status, first jerk) of one CAV at ``gap``, ``v``."""
    pred, prob = _problem()
    free = pred.free_response(np.array([[gap, v, 0.0]]), np.zeros((0, 1)), v_leader)
    q, l, u = prob.vectors(free, np.array([v_ref]), *prob.state_bounds(np.array([40.0])))
    qp = make_qp("osqp", max_iter=4000)
    qp.setup(prob.P, q, prob.A, l, u)
    res = qp.solve()
    x = res.x if res.x is not None else np.zeros(prob.nx)
    return u[prob.hi_rows], prob.slacks(x), res.status, float(prob.jerks(x)[0, 0])


def test_relax_upper_only_touches_the_rows_of_a_vehicle_behind_at_step_one() -> None:
    rows = np.array([1, 3, 5, 7])  # upper rows of vehicle A (1, 5) and B (3, 7) at steps 1, 2
    first = np.array([1, 3, 1, 3])  # the step-1 row of each
    u_s = np.array([9.0, -5.0, 9.0, 2.0, 9.0, -8.0, 9.0, -1.0])
    out = relax_upper(u_s, rows, first)
    # A is behind at step 1 (-5 < 0): both its rows relaxed; B is inside (2): its -1 stays
    np.testing.assert_array_equal(out, [9.0, 0.0, 9.0, 2.0, 9.0, 0.0, 9.0, -1.0])
    assert u_s[1] == -5.0  # the input is not changed in place
    inside = np.array([9.0, 1.0, 9.0, 2.0, 9.0, 0.5, 9.0, 3.0])
    assert relax_upper(inside, rows, first) is inside  # nothing to relax: the same vector


def test_a_cav_far_behind_its_upper_bound_gets_a_solved_plan_that_speeds_up() -> None:
    # 10 m/s with a leader at 14 m/s, 120 m behind: upper bound 77 m, 43 m outside
    hi, slacks, status, jerk = _solve(gap=120.0, v=10.0, v_leader=14.0, v_ref=14.0)
    assert status == "solved", status
    assert np.abs(slacks).max() < 1e-3  # no slack for a gap it cannot close
    assert jerk > 0.0  # the tracking still pulls it towards its reference
    assert np.all(hi >= -1e-9)  # every upper row is at least its free response


def test_inside_the_upper_bound_the_rows_are_the_bound() -> None:
    pred, prob = _problem()
    free = pred.free_response(np.array([[40.0, 10.0, 0.0]]), np.zeros((0, 1)), 10.0)
    lo, hi = prob.state_bounds(np.array([40.0]))
    _, _, u = prob.vectors(free, np.array([10.0]), lo, hi)
    np.testing.assert_allclose(u[prob.hi_rows], (hi - prob.constrained(free))[prob.hi_rows])


def test_the_paper_bounds_have_no_upper_rows_to_relax() -> None:
    z = np.zeros((1, 1))
    pred = CondensedPredictor(("cav",), z, z, np.zeros((3, 1)), DT, N)
    prob = MpcProblem(pred, MpcWeights(), MpcBounds())  # preset paper: one row 20 <= h <= 150
    assert len(prob.hi_rows) == 0 and len(prob.hi_first) == 0
