"""Leader-step response of a physics-structured model, trained and adapted online, against
the linearised IDM of the driver it was adapted to (issue 14).

Runs SUMO (controller none) with IDM drivers behind a sinusoidal head, feeds every HDV's
encoded states to :class:`koopsumo.predictor.adaptation.DriverAdapter` as the controller
would, and prints the speed response to a +1 m/s leader step (from s = 0: s <- A s + B,
as ``experiments/diagnose_adapkooppc.py``) at steps 1, 5, 10 for the trained row, the
adapted row (persistence trained / 0) and the driver's linearised IDM at his mean speed.

    python experiments/adapt_step_response.py --model trained_models/AdapKoopnet-K2 [--duration 60]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def response(A: np.ndarray, B: np.ndarray, C: np.ndarray, steps: int = 10) -> np.ndarray:
    s, out = np.zeros(A.shape[0]), []
    for _ in range(steps):
        s = A @ s + B[:, 0]
        out.append(C[1] @ s)
    return np.array(out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=str(ROOT / "trained_models" / "AdapKoopnet-K"))
    ap.add_argument("--duration", type=float, default=60.0)
    args = ap.parse_args(argv)
    from koopsumo.config import CAR, scenario_from_dict
    from koopsumo.models.export import load_model
    from koopsumo.predictor.adaptation import AdaptConfig, DriverAdapter
    from koopsumo.predictor.linear_idm import LinearIdmKoopman
    from koopsumo.sim.session import SumoSession

    m = load_model(args.model, backend="torch")
    drivers = [
        {"a": 1.13, "b": 4.0, "s0": 8.16, "T": 1.13, "v0": 35.96},  # docs/DESIGN.md car
        {"a": 1.5, "b": 3.0, "s0": 4.0, "T": 1.3, "v0": 33.0},
        {"a": 0.8, "b": 2.0, "s0": 2.0, "T": 1.0, "v0": 30.0},
    ]
    data = {
        "name": "step",
        "seed": 1,
        "dt": m.dt,
        "duration": args.duration,
        "initial_speed": 20.0,
        "vehicles": {"order": [{"type": "car", "role": "hdv", "idm": d} for d in drivers]},
        "head": {"type": "sinusoid", "v0": 20.0, "amplitude": 3.0, "omega": 0.35, "t_start": 2.0},
        "controller": {"type": "none"},
        "outputs": {"fcd": False, "parquet": False, "plots": False},
    }
    adapters = {
        "trained p": DriverAdapter(m.A, m.B, m.dt),
        "p = 0": DriverAdapter(m.A, m.B, m.dt, AdaptConfig(persistence=0.0)),
    }
    speeds: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        sc = scenario_from_dict(data, base_dir=Path(tmp))
        with SumoSession(sc, Path(tmp), history=m.P) as sim:
            for k in range(sim.n_steps):
                obs = sim.observe()
                s = m.encode(obs.history[1:, -m.P :, :])
                for j, vid in enumerate(obs.ids[1:]):
                    speeds.setdefault(vid, []).append(float(obs.speed[j + 1]))
                    for ad in adapters.values():
                        ad.observe(vid, s[j], k)
                sim.step()
    print(f"model {Path(args.model).name}, {args.duration:g} s of SUMO; v after a +1 m/s leader step at steps 1, 5, 10")
    print(f"  {'trained row':28s}", np.round(response(m.A, m.B, m.C)[[0, 4, 9]], 3))
    for (vid, v), d in zip(speeds.items(), drivers, strict=False):
        ref = LinearIdmKoopman({**CAR.model_dump(), **d}, v_eq=float(np.mean(v)), dt=m.dt)
        print(f"  {vid}: linearised IDM at {np.mean(v):.1f} m/s", np.round(response(ref.A, ref.B, ref.C)[[0, 4, 9]], 3))
        for name, ad in adapters.items():
            A, B = ad.matrices(vid)
            print(f"  {vid}: adapted ({name})".ljust(30), np.round(response(A, B, m.C)[[0, 4, 9]], 3), ad.stats())
    return 0


if __name__ == "__main__":
    sys.exit(main())
