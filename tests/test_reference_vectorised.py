"""adapkooppc's reference speed over all CAVs at once (ReferenceSpeed.vector_call, numpy over
the chain, which __call__ takes from VECTOR_FROM CAVs on) against the one-CAV-at-a-time
reference implementation (ReferenceSpeed.scalar_call: ahead_mean_speed, traffic_gap,
cap_ahead), on many random chains: V2V vehicles beyond the head (not always nearest
first), gaps without a value, reaches exactly at a vehicle, a driver per vehicle, repeated
positions; and which path __call__ takes (few CAVs, or positions not head first in order:
the scalar one)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from koopsumo.config import CAR, TRUCK
from koopsumo.control.adapkooppc.reference import (
    VECTOR_FROM,
    ReferenceSpeed,
    ahead_mean_speed,
    ahead_mean_speeds,
    first_within,
    traffic_gap,
    traffic_gaps,
)
from koopsumo.control.adapkooppc.settings import parse_params
from koopsumo.control.envelope import SpacingPolicy
from koopsumo.idm import IdmParams, as_idm
from koopsumo.observation import Observation

DT = 0.12
KINDS = [as_idm(CAR), as_idm(TRUCK), IdmParams(a=1.2, b=2.5, s0=1.5, T=0.9, v0=30.0)]
TOL = {"rel": 1e-11, "abs": 1e-9}


def _chain(rng: np.random.Generator) -> Observation:
    """A random chain, head first: spacings (some zero: equal positions), gaps with some
    nan (the head's at times not: it is never read), speeds from 0, up to five V2V vehicles
    ahead of the head."""
    n = int(rng.integers(2, 30))
    spacing = rng.choice([0.0, 3.0, 8.0, 25.0, 60.0], size=n - 1) * rng.uniform(0.5, 1.5, size=n - 1)
    pos = 500.0 - np.concatenate([[0.0], np.cumsum(spacing)])
    gap = np.concatenate([[np.nan if rng.random() < 0.7 else 20.0], rng.uniform(-1.0, 70.0, size=n - 1)])
    gap[1:][rng.random(n - 1) < 0.1] = np.nan
    speed = rng.uniform(0.0, 30.0, size=n) * (rng.random(n) > 0.1)
    m = int(rng.integers(0, 6))
    dist = np.cumsum(rng.uniform(5.0, 60.0, size=m))
    if rng.random() < 0.2:  # not nearest first: the cap's walk still stops at the first beyond reach
        dist = rng.permutation(dist)
    return Observation(
        t=1.0,
        dt=DT,
        ids=[f"v{k}" for k in range(n)],
        is_cav=np.zeros(n, bool),
        vtype=["car"] * n,
        length=np.full(n, 4.5),
        pos=pos,
        speed=speed,
        accel=np.zeros(n),
        gap=gap,
        dv=np.zeros(n),
        history=np.zeros((n, 2, 5)),
        speed_history=np.repeat(speed[:, None], 2, axis=1),
        ahead_speed=rng.uniform(0.0, 30.0, size=m),
        ahead_dist=dist,
        ahead_length=rng.choice([4.5, 12.0], size=m),
    )


def _reach(rng: np.random.Generator, obs: Observation) -> float:
    """0, a random reach, or exactly the distance to a vehicle of the chain or beyond the head."""
    i, k = sorted(rng.choice(len(obs.ids), size=2, replace=len(obs.ids) < 2))
    exact = [float(obs.pos[i] - obs.pos[k])]
    if len(obs.ahead_dist):
        exact.append(float(obs.pos[0]) + float(rng.choice(obs.ahead_dist)) - float(obs.pos[k]))
    return abs(float(rng.choice([0.0, rng.uniform(0.0, 400.0), *exact, *exact])))


def _pair(rng: np.random.Generator, reach: float) -> tuple[ReferenceSpeed, ReferenceSpeed]:
    reference = {
        "tau": float(rng.choice([0.05, 30.0])),
        "ahead": reach,
        "gap_gain": float(rng.choice([0.0, 0.02, 0.5])),
        "gap_clip": float(rng.choice([0.5, 2.0])),
        "brake_share": float(rng.choice([0.0, 0.5, 1.0])),
        "cap_frac": float(rng.choice([0.0, 0.5, 1.0])),
    }
    cfg = parse_params({"reference": reference})
    pol = SpacingPolicy()
    return tuple(ReferenceSpeed(cfg.reference, DT, cfg.horizon, lambda p: pol.lines([p])[0]) for _ in range(2))  # type: ignore[return-value]


def _cavs(rng: np.random.Generator, obs: Observation) -> tuple[np.ndarray, list[Any], Any]:
    n = len(obs.ids)
    c = np.sort(rng.choice(np.arange(1, n), size=int(rng.integers(1, n)), replace=False))
    per_vehicle = [KINDS[int(q)] for q in rng.integers(0, len(KINDS), size=n)]
    driver_of = None if rng.random() < 0.3 else per_vehicle.__getitem__
    return c, [per_vehicle[int(i)] for i in c], driver_of


@pytest.mark.parametrize("seed", range(12))
def test_all_cavs_at_once_equal_one_at_a_time(seed: int) -> None:
    """Three steps of the same chains (the estimates carried between them), vectorised and
    scalar side by side; the same estimates kept."""
    rng = np.random.default_rng(seed)
    for _ in range(25):
        obs = _chain(rng)
        vec, sca = _pair(rng, _reach(rng, obs))
        c, drivers, driver_of = _cavs(rng, obs)
        for _step in range(3):
            got = vec.vector_call(obs, c, drivers, driver_of)
            want = sca.scalar_call(obs, c, drivers, driver_of)
            assert got == pytest.approx(want, **TOL)
            obs.speed = obs.speed + rng.uniform(-1.0, 1.0, size=len(obs.speed))
            obs.gap = obs.gap + rng.uniform(-2.0, 2.0, size=len(obs.gap))
        assert vec._ema == pytest.approx(sca._ema, **TOL)
        assert vec._gap_ema.keys() == sca._gap_ema.keys()
        assert vec._gap_ema == pytest.approx(sca._gap_ema, **TOL)


@pytest.mark.parametrize("seed", range(6))
def test_each_vectorised_term_equals_its_scalar_function(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    for _ in range(40):
        obs = _chain(rng)
        reach = _reach(rng, obs)
        vec, _ = _pair(rng, reach)
        c, drivers, driver_of = _cavs(rng, obs)
        t = first_within(obs.pos, c, reach)
        for i, ti in zip(c.tolist(), t.tolist(), strict=True):
            assert ti == min(k for k in range(len(obs.ids)) if obs.pos[k] - obs.pos[i] <= reach)
        assert ahead_mean_speeds(obs, c, t, reach) == pytest.approx([ahead_mean_speed(obs, i, reach) for i in c], **TOL)
        h = traffic_gaps(obs, c, t, reach)
        h_ref = np.array([traffic_gap(obs, i, reach) for i in c])
        assert np.array_equal(np.isnan(h), np.isnan(h_ref))
        assert h[~np.isnan(h)] == pytest.approx(h_ref[~np.isnan(h_ref)], **TOL)
        fin = np.isfinite(obs.gap[c])
        if not fin.any():
            continue
        cfg = vec.cfg
        got = vec.caps_ahead(obs, c[fin], t[fin], [d for d, f in zip(drivers, fin, strict=True) if f], driver_of)
        want = [
            vec.cap_ahead(obs, int(i), cfg.brake_share * p.b, p, cfg.cap_frac, reach, driver_of)
            for i, p, f in zip(c, drivers, fin, strict=True)
            if f
        ]
        assert got == pytest.approx(want, **TOL)


def _long_chain(rng: np.random.Generator, n: int = VECTOR_FROM + 3) -> Observation:
    obs = _chain(rng)
    while len(obs.ids) < n:
        obs = _chain(rng)
    return obs


def _fail(*args: Any, **kwargs: Any) -> None:
    pytest.fail("the other path was taken")


def test_unordered_or_unknown_positions_take_the_scalar_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """Positions not head first in order (vehicle 2 ahead of vehicle 1, all behind the head)
    or unknown are not searched by bisection: one CAV at a time."""
    rng = np.random.default_rng(7)
    obs = _long_chain(rng)
    obs.pos[:4] = [300.0, 100.0, 200.0, 0.0]
    c = np.arange(3, 3 + VECTOR_FROM)
    vec, sca = _pair(rng, 120.0)
    want = sca.scalar_call(obs, c, [KINDS[0]] * len(c))
    monkeypatch.setattr(ReferenceSpeed, "vector_call", _fail)
    assert vec(obs, c, [KINDS[0]] * len(c)) == pytest.approx(want, **TOL)
    obs.pos[:4] = [300.0, 200.0, math.nan, 0.0]
    vec(obs, c, [KINDS[0]] * len(c))


def test_ordered_chains_from_vector_from_cavs_on_take_the_vectorised_path(monkeypatch: pytest.MonkeyPatch) -> None:
    """Equal positions and gaps without a value included: from VECTOR_FROM CAVs on not one
    CAV at a time, below it one at a time."""
    rng = np.random.default_rng(5)
    for _ in range(10):
        obs = _long_chain(rng)
        obs.pos[1:3] = obs.pos[0]
        vec, _ = _pair(rng, _reach(rng, obs))
        drivers = [KINDS[1]] * VECTOR_FROM
        with monkeypatch.context() as m:
            m.setattr(ReferenceSpeed, "scalar_call", _fail)
            assert vec(obs, np.arange(1, 1 + VECTOR_FROM), drivers).shape == (VECTOR_FROM,)
        with monkeypatch.context() as m:
            m.setattr(ReferenceSpeed, "vector_call", _fail)
            assert vec(obs, np.arange(2, 1 + VECTOR_FROM), drivers[1:]).shape == (VECTOR_FROM - 1,)


def test_each_drivers_floor_is_computed_once_across_steps() -> None:
    """The floor lines are kept per driver object: one spacing-lines look-up each, however
    many CAVs and steps; a new object (even an equal one) is looked up again."""
    rng = np.random.default_rng(9)
    obs = _long_chain(rng)
    obs.gap[1:] = 30.0
    pol, seen = SpacingPolicy(), []
    cfg = parse_params({}).reference
    ref = ReferenceSpeed(cfg, DT, 10, lambda p: seen.append(p) or pol.lines([p])[0])
    c = np.arange(1, len(obs.ids))
    for _ in range(3):
        ref(obs, c, [KINDS[0]] * len(c), lambda k: KINDS[k % 2])
    assert len(seen) == 2 and seen[0] is not seen[1]
    ref(obs, c, [IdmParams(**vars(KINDS[0]))] * len(c), lambda k: KINDS[k % 2])
    assert len(seen) == 3


def test_no_cav_gives_an_empty_reference() -> None:
    obs = _chain(np.random.default_rng(3))
    vec, _ = _pair(np.random.default_rng(3), 150.0)
    assert vec(obs, np.zeros(0, int), []).shape == (0,)
