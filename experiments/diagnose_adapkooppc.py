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
        help="controller params as key=value (e.g. --set partition=per_cav)",
    )
    args = p.parse_args(argv)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    import numpy as np
    import yaml

    from koopsumo.config import CAR, load_scenario
    from koopsumo.control.adapkooppc import AdapKoopPC, resolve_model_path
    from koopsumo.predictor.linear_idm import LinearIdmKoopman
    from koopsumo.runtime import simulate

    sc = load_scenario(args.scenario, [f"duration={args.duration}"])
    ref_model = LinearIdmKoopman(CAR.model_dump(), dt=sc.dt)
    params = {k: yaml.safe_load(v) for k, v in (o.split("=", 1) for o in args.overrides)}
    model = LinearIdmKoopman(CAR.model_dump(), dt=sc.dt) if args.linear_idm else None
    if model is None:
        params["model"] = str(resolve_model_path(args.model, None))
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
    label = "linearised IDM" if args.linear_idm else Path(params["model"]).name
    print("response to a +1 m/s leader-speed step (h [m], v [m/s], dv [m/s]) at steps 1, 5, 10:")
    for name, m in ((label, ctrl.model), ("linearised car IDM", ref_model)):
        s, rows = np.zeros(m.A.shape[0]), []
        for _ in range(10):
            s = m.A @ s + m.B[:, 0]
            rows.append(m.C @ s)
        r = np.array(rows)[[0, 4, 9]]
        print(f"  {name:20s} " + "  ".join(f"({a:.3f}, {b:.3f}, {c:.3f})" for a, b, c in r))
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


if __name__ == "__main__":
    sys.exit(main())
