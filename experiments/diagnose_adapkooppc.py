"""How well does the MPC's prediction match what SUMO then does? (closed loop)

Runs ``adapkooppc`` on a scenario and, at every step, compares the planned prediction
(free response + Gamma U*, :meth:`AdapKoopPC.predicted_states`) with the states SUMO
reaches k = 1..N_P steps later: RMSE of gap, speed and dv (HDVs) or acceleration
(CAVs) per horizon step, CAVs and HDVs apart. A model whose HDV rows are far off makes
the dv term of the cost steer by a wrong picture; that shows here first.

It also prints the model's response to a +1 m/s step of the leader speed (from s = 0:
``s <- A s + B``, decoded by C) beside the linearised car IDM's. An HDV model whose own
speed jumps with the leader's (and whose dv stays near 0) tells the MPC that the CAV
cannot change its follower's dv, so the dv term does nothing and the CAV just follows
its reference.

    python experiments/diagnose_adapkooppc.py [--model DIR | --linear-idm]
        [--scenario sumo_scenarios/small.yaml] [--duration 60] [--set key=value ...]
        [--drivers experiments/data/sumo_generator_wide.yaml] [--step-only]

``--drivers`` adds the reference the model is judged against (issue 14): the 10-step
response of the linearised IDM of every IDM driver of that generator config (its own
a, b, s0, T, v0; the first 100 scenarios), each linearised at equilibrium at speeds
5, 10, ..., 30 m/s (below its v0 - 3 m/s); median and quartiles, and the model's
response as a ratio of the median. ``--step-only`` skips the closed-loop run.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default=str(ROOT / "trained_models" / "AdapKoopnet"))
    p.add_argument("--linear-idm", action="store_true")
    p.add_argument("--scenario", default=str(ROOT / "sumo_scenarios" / "small.yaml"))
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        help="controller params as key=value (e.g. --set systems.partition=per_cav)",
    )
    p.add_argument("--drivers", default=None, metavar="GENERATOR_YAML")
    p.add_argument("--step-only", action="store_true")
    args = p.parse_args(argv)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import numpy as np

    from koopsumo.config import CAR, load_scenario
    from koopsumo.config.dotted import apply_all, parse_assignment
    from koopsumo.control.adapkooppc import AdapKoopPC, resolve_model_path
    from koopsumo.predictor.linear_idm import LinearIdmKoopman
    from koopsumo.runtime import simulate

    sc = load_scenario(args.scenario, [f"duration={args.duration}"])
    ref_model = LinearIdmKoopman(CAR.model_dump(), dt=sc.dt)
    params = apply_all({}, [parse_assignment(o) for o in args.overrides])
    model = LinearIdmKoopman(CAR.model_dump(), dt=sc.dt) if args.linear_idm else None
    if model is None:
        params["model"] = str(resolve_model_path(args.model, None))
    label = "linearised IDM" if args.linear_idm else Path(params["model"]).name
    if args.step_only:
        from koopsumo.models.loader import load_model

        step_model = model if model is not None else load_model(params["model"])
        print_step(label, step_model, ref_model, args.drivers, sc.dt)
        return 0
    ctrl = AdapKoopPC(params, sc, model=model)
    N = ctrl.N
    preds: list[dict[str, np.ndarray]] = []
    truth: list[dict[str, np.ndarray]] = []
    last: list = []

    def on_step(k: int, systems: list) -> None:  # after the controller acted on this state
        obs = systems[0].obs
        third = np.where(obs.is_cav, obs.accel, obs.dv)
        truth.append({vid: np.array([obs.gap[i], obs.speed[i], third[i]]) for i, vid in enumerate(obs.ids)})
        preds.append(ctrl.predicted_states())
        last[:] = [obs]

    simulate(sc, controller=ctrl, on_step=on_step)  # the runtime's step loop
    obs = last[0]
    cav_ids = {v for v, c in zip(obs.ids, obs.is_cav, strict=False) if c}
    err = {"cav": [[] for _ in range(N)], "hdv": [[] for _ in range(N)]}
    for t, pr in enumerate(preds):
        for vid, es in pr.items():
            for k in range(1, N + 1):
                if t + k < len(truth) and vid in truth[t + k]:
                    err["cav" if vid in cav_ids else "hdv"][k - 1].append(es[k - 1] - truth[t + k][vid])
    print_step(label, ctrl.model, ref_model, args.drivers, sc.dt)
    print(f"prediction RMSE in closed loop, model {label}, {Path(args.scenario).name}, {args.duration:g} s")
    for role, cols in (("cav", "h [m]  v [m/s]  a [m/s2]"), ("hdv", "h [m]  v [m/s]  dv [m/s]")):
        print(f"{role.upper()}: step  {cols}")
        for k in (1, 5, 10):
            if k <= N and err[role][k - 1]:
                e = np.array(err[role][k - 1])
                r = np.sqrt(np.nanmean(e**2, axis=0))
                print(f"      {k:4d}  {r[0]:6.3f} {r[1]:7.3f} {r[2]:8.3f}")
    print(ctrl.summary())
    return 0


def step_response(m, n: int = 10):
    """(n, 3) decoded [h, v, dv] after 1..n steps of a +1 m/s leader step from s = 0."""
    import numpy as np

    s, rows = np.zeros(m.A.shape[0]), []
    for _ in range(n):
        s = m.A @ s + m.B[:, 0]
        rows.append(m.C @ s)
    return np.array(rows)


def driver_responses(gen_yaml: str, dt: float, n_scenarios: int = 100):
    """10-step speed responses of the linearised IDM of each IDM driver of a generator
    config (its own parameters), at equilibrium at 5, 10, ..., 30 m/s below v0 - 3."""
    import numpy as np
    import yaml

    from koopsumo.predictor.linear_idm import LinearIdmKoopman
    from koopsumo.sim.generator import GeneratorConfig, scenario_parts

    raw = yaml.safe_load(Path(gen_yaml).read_text())
    cfg = GeneratorConfig(**{**raw, "n_scenarios": min(n_scenarios, int(raw.get("n_scenarios", 80)))})
    out = []
    for k in range(cfg.n_scenarios):
        data, extras = scenario_parts(cfg, k)
        for i, veh in enumerate(data["vehicles"]["order"]):
            if extras["cf"][f"{veh['type']}_{i + 1}"][0] != "IDM":
                continue
            for v_eq in (5.0, 10.0, 15.0, 20.0, 25.0, 30.0):
                if v_eq <= veh["idm"]["v0"] - 3.0:
                    out.append(step_response(LinearIdmKoopman(veh["idm"], v_eq=v_eq, dt=dt))[-1, 1])
    return np.array(out)


def print_step(label: str, model, ref_model, drivers: str | None, dt: float) -> None:
    """The step responses of the model and the references (see the module docstring)."""
    import numpy as np

    print("response to a +1 m/s leader-speed step (h [m], v [m/s], dv [m/s]) at steps 1, 5, 10:")
    for name, m in ((label, model), ("linearised car IDM", ref_model)):
        r = step_response(m)[[0, 4, 9]]
        print(f"  {name:20s} " + "  ".join(f"({a:.3f}, {b:.3f}, {c:.3f})" for a, b, c in r))
    if drivers:
        ref = driver_responses(drivers, dt)
        q1, med, q3 = np.percentile(ref, [25, 50, 75])
        v10 = step_response(model)[-1, 1]
        print(
            f"  linearised IDM of the {len(ref)} (driver, speed) pairs of {Path(drivers).name}: v after 10 steps "
            f"median {med:.3f} (quartiles {q1:.3f}-{q3:.3f}); {label} {v10:.3f} = {v10 / med:.2f} x median"
        )


if __name__ == "__main__":
    sys.exit(main())
