"""One adapkooppc closed-loop case in its own subprocess (peak memory = that case's)."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from benchperf.encoders import _compare_free, compare_encoders
from benchperf.qps import _RecordingQP, compare_qps

ROOT = Path(__file__).resolve().parents[2]
PHASES = ("encode_ms", "assemble_ms", "solve_ms", "total_ms", "loop_ms")


def _pin_threads() -> None:
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = "1"


def run_case(spec: dict) -> dict:
    """One closed-loop case (runs in its own subprocess)."""
    _pin_threads()
    import resource

    import numpy as np

    import koopsumo.control.adapkooppc.controller as akp
    import koopsumo.control.adapkooppc.groups as akg  # where AdapKoopPC makes its QPs
    from koopsumo.config import load_scenario
    from koopsumo.runtime import simulate

    load0 = os.getloadavg()[0]
    start_s = _time_session_start()
    qlog: list = []
    clock = [0]
    want = set(np.linspace(5, max(6, int(spec["duration"] / 0.12) - 2), spec["qp_samples"]).astype(int).tolist())
    real_make = akg.make_qp
    akg.make_qp = lambda *a, **k: _RecordingQP(real_make(*a, **k), qlog, want, clock)
    ov = [f"duration={spec['duration']}"]
    if spec["yaml"] == "large.yaml":
        ov += [f"vehicles.count={spec['n']}", f"vehicles.penetration={spec['pen']}"]
    sc = load_scenario(ROOT / "sumo_scenarios" / spec["yaml"], ov)
    params = {"model": spec["model"], **spec["params"]}  # a shipped name or a path
    ctrl = akp.AdapKoopPC(params, sc)
    n_steps = int(round(sc.duration / sc.dt))
    seen: dict = {}
    loop: list[float] = []  # whole step [ms]: observe, act, filter, apply, SUMO step, record
    tick = [time.perf_counter()]

    def on_step(k: int, systems: list) -> None:  # after the controller acted on step k
        now = time.perf_counter()
        loop.append((now - tick[0]) * 1e3)
        tick[0] = now
        clock[0] = k + 1  # the QPs of step k + 1 are recorded under k + 1
        seen["obs"] = systems[0].obs
        if k == n_steps // 2:
            seen["hist"] = seen["obs"].history[ctrl._hdv_pos, -ctrl.P :, :].copy()

    res = simulate(sc, controller=ctrl, on_step=on_step)  # the runtime's step loop
    t = res.timings
    rows = t.to_dict("records")
    wall, cpu, collisions = res.wall_s, res.cpu_s, res.collisions  # CPU: what an unshared core would need
    obs, hist = seen["obs"], seen.get("hist")
    out = {
        **{k: spec[k] for k in ("label", "n", "pen", "model")},
        "params": spec["params"],
        "steps": len(rows),
        "wall_s": wall,
        "cpu_s": cpu,
        "rtf": len(rows) * sc.dt / wall,
        "start_s": start_s[0],
        "rtf_steps": len(rows) * sc.dt / max(wall - start_s[0], 1e-9),
        "code": spec.get("code", "new"),
        "koopsumo_src": str(Path(akp.__file__).resolve().parents[3]),
        "collisions": collisions,
        "first_total_ms": rows[0]["total_ms"],
        "n_systems": rows[-1]["n_systems"],
        "n_cav": int(sum(obs.is_cav)),
        "n_hdv_encoded": len(ctrl._hdv_pos),
        "solver_failures": ctrl.summary()["solver_failures"],
        "iterations_median": float(np.median([r["iterations"] for r in rows[1:]])),
    }
    for ph in PHASES:
        a = np.array(loop[1:]) if ph == "loop_ms" else np.array([r[ph] for r in rows[1:]])
        out[ph] = {"median": float(np.median(a)), "p99": float(np.percentile(a, 99))}
    out["share"] = stage_shares(rows[1:], loop[1:])
    out["maxrss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # the loop's peak
    out["torch_in_loop"] = "torch" in sys.modules
    if spec["side_by_side"] and hist is not None and len(hist):
        out["encoders"] = compare_encoders(spec["encoders"], hist, spec["repeats"])
        out["free_response"] = _compare_free(ctrl, obs, spec["repeats"])
        out["qp"] = compare_qps(qlog, ctrl, spec["max_slsqp_vars"])
    out["load"] = [load0, os.getloadavg()[0]]
    return out


def _time_session_start() -> list[float]:
    """Seconds spent entering the traffic source (SUMO's start), filled during the run."""
    from koopsumo.runtime import sources

    spent = [0.0]
    real = sources._Source.__enter__

    def timed(self):  # the loop's ``with source:``
        t = time.perf_counter()
        out = real(self)
        spent[0] += time.perf_counter() - t
        return out

    sources._Source.__enter__ = timed
    return spent


def stage_shares(rows: list[dict], loop: list[float]) -> dict:
    """Each stage's share of the loop's summed wall time: encode, assemble, QP solve,
    the rest of the controller, and SUMO + observe + safety filter + apply."""
    tot = {k: sum(r[k] for r in rows) for k in ("encode_ms", "assemble_ms", "solve_ms", "total_ms")}
    wall = max(sum(loop), 1e-9)
    return {
        "encode": tot["encode_ms"] / wall,
        "assemble": tot["assemble_ms"] / wall,
        "solve": tot["solve_ms"] / wall,
        "controller_other": (tot["total_ms"] - tot["encode_ms"] - tot["assemble_ms"] - tot["solve_ms"]) / wall,
        "sim_and_rest": (wall - tot["total_ms"]) / wall,
    }
