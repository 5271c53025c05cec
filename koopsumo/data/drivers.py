"""Driver populations and head profiles for the SUMO data generator.

A driver is one SUMO car-following model with its own parameters:

- the IDM parameters ``a, b, s0, T, v0`` (accel, decel, minGap, tau, maxSpeed), drawn
  log-uniformly from wide ranges (or as docs/DESIGN.md value x exp(N(0, spread))). Every
  model reads accel, decel, minGap, tau and maxSpeed; the koopsumo scenario uses the
  IDM values for the equilibrium insertion only;
- a car-following model from ``cf_mix`` with its model-specific SUMO vType attributes
  (SUMO 1.28 names; each checked to change the simulated following, see the tests):

  ``IDM``     delta (4);
  ``EIDM``    treaction (reaction time), jerkmax, sigmaleader / sigmagap / sigmaerror
              (estimation errors; EIDM's own noise), the rest SUMO's defaults;
  ``Krauss``  sigma (driver imperfection, random dawdling, seeded by the scenario);
  ``W99``     cc1 (headway time = T), cc2 (following variation), cc3 (entering the
              following state), cc4 / cc5 (speed oscillation thresholds), cc6, cc7
              (oscillation acceleration), cc8 (standstill acceleration), cc9
              (acceleration at 80 km/h);
  ``ACC``     gapClosingControlGainSpeed, gapClosingControlGainSpace,
              collisionAvoidanceGainSpeed, collisionAvoidanceGainSpace (Milanes and
              Shladover's ACC as SUMO implements it; its gap-control and speed-control
              gains act only within 0.2 m / 0.1 m/s of the set gap or beyond 120 m,
              SUMO's ACC page, so they are left at SUMO's defaults).

The stop-and-go head (:func:`stopgo_trace`) cruises, brakes to a FULL STOP, stands, and
restarts, several times, at speeds up to the configured maximum.
"""

from __future__ import annotations

import re

import numpy as np

CF_MODELS: tuple[str, ...] = ("IDM", "EIDM", "Krauss", "W99", "ACC")

#: log-uniform ranges of the IDM-type parameters per vehicle class [SI]
WIDE_RANGES: dict[str, dict[str, tuple[float, float]]] = {
    "car": {"a": (0.6, 2.8), "b": (1.5, 4.5), "s0": (1.5, 9.0), "T": (0.6, 2.2), "v0": (25.0, 42.0)},
    "truck": {"a": (0.4, 1.5), "b": (1.5, 4.0), "s0": (2.5, 10.0), "T": (1.0, 2.6), "v0": (24.0, 36.0)},
}


def _loguniform(rng: np.random.Generator, lo: float, hi: float) -> float:
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def sample_idm(
    rng: np.random.Generator, base: dict[str, float], typ: str, spread: float, wide: bool, v_init: float
) -> dict[str, float]:
    """IDM-type parameters a, b, s0, T, v0 of one driver (v0 >= v_init + 3 m/s)."""
    if wide:
        p = {k: _loguniform(rng, *WIDE_RANGES[typ][k]) for k in ("a", "b", "s0", "T", "v0")}
    else:
        p = {k: float(base[k] * np.exp(rng.normal(0.0, spread))) for k in ("a", "b", "s0", "T", "v0")}
    p["v0"] = max(p["v0"], v_init + 3.0)
    return p


def model_attributes(rng: np.random.Generator, model: str, idm: dict[str, float]) -> dict[str, float]:
    """Model-specific SUMO vType attributes of one driver (see module docstring)."""
    u = rng.uniform
    if model == "IDM":
        return {}
    if model == "EIDM":
        return {
            "treaction": u(0.2, 1.0),
            "jerkmax": u(2.0, 5.0),
            "sigmaleader": u(0.0, 0.03),
            "sigmagap": u(0.0, 0.1),
            "sigmaerror": u(0.0, 0.05),
        }
    if model == "Krauss":
        return {"sigma": u(0.0, 0.5)}
    if model == "W99":
        cc4 = u(0.1, 0.5)
        return {
            "cc1": idm["T"],
            "cc2": u(2.0, 8.0),
            "cc3": u(-15.0, -6.0),
            "cc4": -cc4,
            "cc5": cc4,
            "cc6": u(4.0, 11.0),
            "cc7": u(0.1, 0.4),
            "cc8": u(1.5, 3.5),
            "cc9": u(1.0, 2.0),
        }
    if model == "ACC":
        return {
            "gapClosingControlGainSpeed": u(0.5, 1.0),
            "gapClosingControlGainSpace": u(0.02, 0.1),
            "collisionAvoidanceGainSpeed": u(0.5, 1.2),
            "collisionAvoidanceGainSpace": u(0.1, 0.4),
        }
    raise ValueError(f"car-following model {model!r}; allowed: {', '.join(CF_MODELS)}")


def _replace_value(line: str, pat: re.Pattern[str], text: str) -> str:
    """``line`` with the first match of ``pat`` replaced by its group 1 and ``text``."""
    return pat.sub(lambda m: m.group(1) + text, line, count=1)


def vtype_line(line: str, model: str, attrs: dict[str, float]) -> str:
    """A routes-file ``<vType .. carFollowModel="IDM" ..>`` line switched to ``model``."""
    extra = ""
    for k, v in attrs.items():
        pat = re.compile(rf'(\s){re.escape(k)}="[^"]*"')
        if pat.search(line):  # already there (e.g. sigma="0"): replace the value
            line = _replace_value(line, pat, f'{k}="{v:.6g}"')
        else:
            extra += f' {k}="{v:.6g}"'
    return line.replace('carFollowModel="IDM"', f'carFollowModel="{model}"{extra}', 1)


def stopgo_trace(
    rng: np.random.Generator, duration: float, vmax: float, dt: float = 0.1
) -> tuple[np.ndarray, np.ndarray]:
    """Stop-and-go head speeds: cruise, then a full stop (or a new speed), stand, restart.

    Returns (t [s], v [m/s]) on a ``dt`` grid over ``duration + 10`` s.
    """
    n = int((duration + 10.0) / dt) + 1
    v = np.empty(n)
    cur = float(rng.uniform(0.0, vmax))
    k = 0
    while k < n:
        hold = int(rng.uniform(3.0, 15.0) / dt)
        v[k : k + hold] = cur
        k += hold
        stop = rng.random() < 0.6
        target = 0.0 if stop else float(rng.uniform(2.0, vmax))
        rate = rng.uniform(1.0, 3.5) if target < cur else rng.uniform(0.6, 2.5)
        steps = max(1, int(abs(target - cur) / rate / dt))
        v[k : k + steps] = np.linspace(cur, target, steps + 1)[1:][: max(0, n - k)]
        k += steps
        cur = target
        if stop:
            stand = int(rng.uniform(0.5, 12.0) / dt)
            v[k : k + stand] = 0.0
            k += stand
            cur = float(rng.uniform(3.0, vmax))
            steps = max(1, int(cur / rng.uniform(0.6, 2.5) / dt))
            v[k : k + steps] = np.linspace(0.0, cur, steps + 1)[1:][: max(0, n - k)]
            k += steps
    return np.arange(n) * dt, np.clip(v, 0.0, vmax)
