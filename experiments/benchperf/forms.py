"""The baselines' QP forms side by side on the same observations (issue 29, item 2).

    python experiments/bench_performance.py --forms [--duration 6] [--forms-n 50]

Records the observations ``lti_mpc`` and ``deep_lcc`` see in a short closed loop of
large.yaml (``--forms-n`` vehicles, 20 % CAVs), then runs each controller over that
sequence twice per form, in the same process, alternating the order: ``lti_mpc`` with
its sparse state-space QP (the default) and with the condensed QP it replaced;
``deep_lcc`` with the QP in g solved exactly in its dual (``qp_form: dual``, the default
since 0.6.0) and with OSQP on the QP in g (``qp_form: g``, the default before); deep_lcc's
"iters" of the dual form are working-set changes, not ADMM iterations.
Per form: CPU and wall milliseconds per step (median, p99), OSQP iterations, the largest
difference of the speed commands from the old form [m/s]. CPU time is what one unshared
core needs; on a shared machine compare the forms' ratio.
"""

from __future__ import annotations

import copy
import time
from typing import Any

from benchperf.case import ROOT, _pin_threads
from benchperf.tables import _md


def record(controller: str, n: int, duration: float) -> tuple[Any, list]:
    """The scenario and the observations its controller saw in a closed loop."""
    from koopsumo.config import load_scenario
    from koopsumo.control.registry import make_controller
    from koopsumo.runtime import simulate

    ov = [f"duration={duration}", f"vehicles.count={n}", "vehicles.penetration=0.2", f"controller.type={controller}"]
    sc = load_scenario(ROOT / "sumo_scenarios" / "large.yaml", ov)
    ctrl = make_controller(controller, sc.controller.params, sc)
    seen: list = []
    act = ctrl.act

    def logged(obs: Any) -> dict:
        seen.append(copy.deepcopy(obs))
        return act(obs)

    ctrl.act = logged
    simulate(sc, controller=ctrl)
    return sc, seen


def _make(controller: str, form: str, sc: Any) -> Any:
    if controller == "lti_mpc":
        from koopsumo.control.lti_mpc import LtiMpc

        cls = type("CondensedLtiMpc", (LtiMpc,), {"formulation": "condensed"}) if form == "old" else LtiMpc
        return cls(sc.controller.params, sc)
    from koopsumo.control.deep_lcc.controller import DeepLcc

    return DeepLcc({**sc.controller.params, "qp_form": "g" if form == "old" else "dual"}, sc)


def _run(ctrl: Any, seq: list) -> dict:
    import numpy as np

    cpu, wall, its, cmds = [], [], [], []
    for obs in seq:
        c0, w0 = time.process_time(), time.perf_counter()
        out = ctrl.act(obs)
        cpu.append((time.process_time() - c0) * 1e3)
        wall.append((time.perf_counter() - w0) * 1e3)
        its.append(ctrl.stats().get("iterations", 0))
        cmds.append([out[k] for k in sorted(out)])
    return {"cpu": cpu[1:], "wall": wall[1:], "its": its[1:], "cmds": np.array(cmds), "fail": ctrl.failures}


def compare_forms(duration: float, n: int) -> list[dict]:
    _pin_threads()  # before numpy is imported: one BLAS thread
    import numpy as np

    rows = []
    for controller in ("lti_mpc", "deep_lcc"):
        sc, seq = record(controller, n, duration)
        runs: dict = {"new": [], "old": []}
        for order in (("new", "old"), ("old", "new")):
            for form in order:
                runs[form].append(_run(_make(controller, form, sc), seq))
        for form in ("new", "old"):
            cpu = np.concatenate([r["cpu"] for r in runs[form]])
            wall = np.concatenate([r["wall"] for r in runs[form]])
            dcmd = float(np.abs(runs[form][0]["cmds"] - runs["old"][0]["cmds"]).max())
            rows.append(
                {
                    "controller": controller,
                    "form": form,
                    "steps": len(seq),
                    "cpu_ms": [float(np.median(cpu)), float(np.percentile(cpu, 99))],
                    "wall_ms": [float(np.median(wall)), float(np.percentile(wall, 99))],
                    "iterations": float(np.median(np.concatenate([r["its"] for r in runs[form]]))),
                    "failures": int(sum(r["fail"] for r in runs[form])),
                    "max_dcmd": dcmd,
                }
            )
            print(f"  {controller} {form}: CPU {rows[-1]['cpu_ms'][0]:.2f} ms median", flush=True)
    return rows


def forms_report(rows: list[dict], n: int) -> None:
    old = {r["controller"]: r for r in rows if r["form"] == "old"}
    print(f"\nQP forms on the same observations ({n} vehicles, 20 % CAVs), ms per step\n")
    _md(
        [
            "controller",
            "form",
            "steps",
            "CPU med / p99",
            "wall med / p99",
            "CPU old / this",
            "iters",
            "fails",
            "max |dcmd| m/s",
        ],
        [
            [
                r["controller"],
                r["form"],
                str(r["steps"]),
                f"{r['cpu_ms'][0]:.2f} / {r['cpu_ms'][1]:.2f}",
                f"{r['wall_ms'][0]:.2f} / {r['wall_ms'][1]:.2f}",
                f"{old[r['controller']]['cpu_ms'][0] / r['cpu_ms'][0]:.1f}",
                f"{r['iterations']:.0f}",
                str(r["failures"]),
                f"{r['max_dcmd']:.1e}",
            ]
            for r in rows
        ],
    )
