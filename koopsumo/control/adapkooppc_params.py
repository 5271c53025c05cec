"""Parameters, model lookup and model checks of controller ``adapkooppc``.

Every parameter (``controller.params``) with its default; all are validated with one
-line :class:`~koopsumo.errors.ConfigError` messages naming key, value and allowed.
Defaults are the paper's (Table 3), except ``v_max: auto`` (see
:mod:`koopsumo.control.adapkooppc`) and the solver settings.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from koopsumo.errors import ConfigError, DataError
from koopsumo.predictor.systems import COMMUNICATION, PARTITION

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_MODEL = "trained_models/AdapKoopnet-K"
#: ``model: linear_idm``: the car IDM linearised at the initial speed, no training
#: (:class:`koopsumo.predictor.linear_idm.LinearIdmKoopman`), a sanity reference
LINEAR_IDM = "linear_idm"

#: parameter -> (default, kind); kinds: "pos" > 0, "nonneg" >= 0, "real", "int" >= 1,
#: "bool", "path", "auto_pos" ('auto' or > 0), or a tuple of allowed strings
PARAMS: dict[str, tuple[Any, Any]] = {
    "model": (DEFAULT_MODEL, "path"),  # trained_models/<name> (YAML folder, cwd, repo; any case) or linear_idm
    "encoder_backend": ("auto", ("auto", "numpy", "jit", "torch", "fast")),  # load_model(backend=); jit, fast, onnxruntime measured alike (docs/PERFORMANCE.md)
    "horizon": (10, "int"),  # N_P [steps]
    "q_cav_v": (10.0, "nonneg"),  # CAV speed tracking weight
    "q_hdv_dv": (20.0, "nonneg"),  # HDV speed-difference weight
    "r_u": (2.0, "pos"),  # jerk weight
    "slack_weight": (1e4, "pos"),  # quadratic penalty per soft-constraint slack
    "h_min": (20.0, "real"),  # gap bounds [m]
    "h_max": (150.0, "real"),
    "v_min": (0.0, "real"),  # speed bounds [m/s]; auto: min(road limit, vType maxSpeed)
    "v_max": ("auto", "auto_pos"),
    "a_min": (-6.0, "real"),  # CAV acceleration bounds [m/s^2]
    "a_max": (6.0, "real"),
    "u_min": (-6.0, "real"),  # CAV jerk bounds [m/s^3] (hard)
    "u_max": (6.0, "real"),
    "communication": ("full", COMMUNICATION),
    "partition": ("none", PARTITION),
    "solver": ("osqp", ("osqp", "daqp")),
    "batch_systems": (True, "bool"),  # partitioned systems: one block-diagonal QP call
    "eps_abs": (1e-4, "pos"),  # OSQP tolerances
    "eps_rel": (1e-4, "pos"),
    "max_iter": (4000, "int"),
    "time_limit": (0.0, "nonneg"),  # OSQP wall-clock limit per solve [s]; 0: none
    "check_termination": (5, "int"),  # OSQP checks convergence every k iterations
    "warm_start": (True, "bool"),  # shifted previous primal and dual solution
    "slack_tol": (1e-2, "pos"),  # a slack above this counts as active [m, m/s, m/s^2]
    "reencode_every": (1, "int"),  # 1: encode every HDV every step (paper); k: round robin
    "adapt": (False, "bool"),  # online RLS of each HDV's acceleration row (koopsumo.predictor.adaptation)
    "adapt_every": (25, "int"),  # adapt: the predictors take the adapted rows every k steps
}
#: gain of the tracking fallback [1/s]
FALLBACK_GAIN = 0.5


def parse_params(params: dict[str, Any]) -> dict[str, Any]:
    """Fill defaults and validate; ConfigError names key, value and what is allowed."""
    unknown = sorted(set(params) - set(PARAMS))
    if unknown:
        raise ConfigError(f"controller.params.{unknown[0]}: unknown key for adapkooppc; "
                          f"allowed: {', '.join(sorted(PARAMS))}")
    out: dict[str, Any] = {}
    for key, (default, kind) in PARAMS.items():
        val = params.get(key, default)
        where = f"controller.params.{key}: {val!r}"
        if isinstance(kind, tuple):
            if val not in kind:
                raise ConfigError(f"{where} is not allowed; allowed: {', '.join(kind)}")
        elif kind == "path":
            if not isinstance(val, str) or not val:
                raise ConfigError(f"{where} is not allowed; allowed: a path to a trained_models/<name> folder")
        elif kind == "int":
            if isinstance(val, bool) or not isinstance(val, int) or val < 1:
                raise ConfigError(f"{where} is not allowed; allowed: an integer >= 1")
        elif kind == "auto_pos" and val == "auto":
            pass
        elif kind == "bool":
            if not isinstance(val, bool):
                raise ConfigError(f"{where} is not allowed; allowed: true, false")
        else:
            if isinstance(val, bool) or not isinstance(val, (int, float)) or not np.isfinite(val):
                raise ConfigError(f"{where} is not allowed; allowed: a finite number")
            if kind in ("pos", "auto_pos") and val <= 0:
                raise ConfigError(f"{where} is not allowed; allowed: > 0" + (" or 'auto'" if kind == "auto_pos" else ""))
            if kind == "nonneg" and val < 0:
                raise ConfigError(f"{where} is not allowed; allowed: >= 0")
            val = float(val)
        out[key] = val
    for lo, hi in (("h_min", "h_max"), ("v_min", "v_max"), ("a_min", "a_max"), ("u_min", "u_max")):
        if out[hi] != "auto" and not out[lo] < out[hi]:
            raise ConfigError(f"controller.params.{lo}: {out[lo]} >= {hi} {out[hi]}; allowed: {lo} < {hi}")
    if not (out["a_min"] <= 0 <= out["a_max"] and out["u_min"] <= 0 <= out["u_max"]):
        raise ConfigError("controller.params.a_min/a_max/u_min/u_max: the range must contain 0; "
                          f"got a [{out['a_min']}, {out['a_max']}], u [{out['u_min']}, {out['u_max']}]")
    return out


def resolve_model_path(p: str, scenario: Any) -> Path:
    """The model folder: against the YAML's folder, then the working dir, then the repo."""
    cands = []
    if scenario is not None and hasattr(scenario, "resolve_path"):
        cands.append(Path(scenario.resolve_path(p)))
    cands += [Path(p).expanduser(), REPO_ROOT / p]
    for c in cands:
        if c.is_dir():
            return c
    for c in cands:  # model folders are named AdapKoopnet, S-AdapKoopnet, ...: ignore case
        if c.parent.is_dir():
            hit = [x for x in c.parent.iterdir() if x.is_dir() and x.name.lower() == c.name.lower()]
            if hit:
                return hit[0]
    raise ConfigError(f"controller.params.model: {p!r} not found (tried {', '.join(str(c) for c in dict.fromkeys(cands))}); "
                      "allowed: a trained_models/<name> folder holding card.json and model.safetensors")


def check_model(model: Any) -> None:
    """DataError unless ``model`` has A (d,d), B (d,1), C (3,d), P and encode."""
    for attr in ("A", "B", "C", "P", "encode"):
        if not hasattr(model, attr):
            raise DataError(f"model: lacks {attr!r}; a Koopman model needs A, B, C, P, dt and encode()")
    A, B, C = (np.asarray(getattr(model, k)) for k in ("A", "B", "C"))
    d = A.shape[0] if A.ndim == 2 else -1
    if A.shape != (d, d) or B.shape != (d, 1) or C.shape != (3, d):
        raise DataError(f"model {getattr(model, 'name', '?')}: A {A.shape}, B {B.shape}, C {C.shape}; "
                        "expected (d, d), (d, 1), (3, d)")
    if not all(np.all(np.isfinite(m)) for m in (A, B, C)):
        raise DataError(f"model {getattr(model, 'name', '?')}: A, B or C has non-finite entries")


def linear_idm_model(scenario: Any) -> Any:
    """The linearised car IDM of the scenario (or the paper's car at 25 m/s) as a model."""
    from koopsumo.config import CAR
    from koopsumo.predictor.linear_idm import LinearIdmKoopman

    car = scenario.vtypes.car if scenario is not None and hasattr(scenario, "vtypes") else CAR
    v_eq = float(getattr(scenario, "initial_speed", 25.0)) if scenario is not None else 25.0
    dt = float(getattr(scenario, "dt", 0.12)) if scenario is not None else 0.12
    return LinearIdmKoopman(car.model_dump(), v_eq=v_eq, dt=dt)
