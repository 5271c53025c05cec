"""Issue 29's goal figures, each beside ``none`` on the same case in the same run.

    python experiments/bench_performance.py --goals [--duration 20] [--goal-sizes 200,1000]
        [--goal-controllers adapkooppc,lti_mpc,deep_lcc] [--startup-repeats 3] [--out FILE]

Cases (each controller and ``none`` run back to back, one subprocess each, so that
``ru_maxrss`` is that run's peak memory and both see the same load):

- small.yaml (10 vehicles, 20 % CAVs): adapkooppc and none;
- large.yaml at 50 vehicles, 20 % CAVs: adapkooppc, lti_mpc, deep_lcc and none;
- large.yaml at each ``--goal-sizes`` count, 20 % CAVs: adapkooppc (partition per_cav, as
  the closed-loop cases from 100 vehicles) and none.

Per run: the loop's wall and CPU seconds (``simulate``'s, SUMO's start included) and
their ratio to ``none``'s, the controller's per-step total (median, p99), the whole loop
step (median), each stage's share of the loop's wall time, the peak resident memory
(``ru_maxrss``), the load average. ``--startup-repeats``: the start-up of small.yaml
(spawn to the first simulation step) with none and with adapkooppc. The machine is
shared: compare ratios within one run, not absolute numbers across runs.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from benchperf.case import ROOT, _pin_threads, stage_shares
from benchperf.tables import _md

STAGES = ("encode", "assemble", "solve", "controller_other", "sim_and_rest")


def goal_specs(duration: float, sizes: list[int], controllers: list[str]) -> list[dict]:
    """The goal cases, each controller followed by ``none`` on the same case."""
    specs = []
    plan = [("small.yaml", 10, ["adapkooppc"]), ("large.yaml", 50, ["adapkooppc", "lti_mpc", "deep_lcc"])]
    plan += [("large.yaml", n, ["adapkooppc"]) for n in sizes]
    for yaml, n, ctrls in plan:
        chosen = [c for c in ctrls if c in controllers]
        if not chosen:
            continue
        case = f"{n} veh 20% CAV ({yaml})"
        for ctrl in [*chosen, "none"]:
            params = {"systems.partition": "per_cav"} if ctrl == "adapkooppc" and n >= 100 else {}
            specs.append(
                {"case": case, "yaml": yaml, "n": n, "controller": ctrl, "params": params, "duration": duration}
            )
    return specs


def run_goal(spec: dict) -> dict:
    """One run (in its own subprocess): the loop's figures."""
    _pin_threads()
    import resource

    import numpy as np

    from koopsumo.config import load_scenario
    from koopsumo.runtime import simulate

    load0 = os.getloadavg()[0]
    ov = [f"duration={spec['duration']}", f"controller.type={spec['controller']}"]
    if spec["yaml"] == "large.yaml":
        ov += [f"vehicles.count={spec['n']}", "vehicles.penetration=0.2"]
    ov += [f"controller.params.{k}={v}" for k, v in spec["params"].items()]
    sc = load_scenario(ROOT / "sumo_scenarios" / spec["yaml"], ov)
    loop: list[float] = []
    tick = [time.perf_counter()]

    def on_step(k: int, systems: list) -> None:
        now = time.perf_counter()
        loop.append((now - tick[0]) * 1e3)
        tick[0] = now

    res = simulate(sc, on_step=on_step)
    rows = [
        {k: float(r.get(k, 0.0) or 0.0) for k in ("encode_ms", "assemble_ms", "solve_ms", "total_ms")}
        for r in res.timings.to_dict("records")
    ]
    tot = np.array([r["total_ms"] for r in rows[1:]] or [0.0])
    lp = np.array(loop[1:] or [0.0])
    return {
        **spec,
        "steps": len(loop),
        "wall_s": res.wall_s,
        "cpu_s": res.cpu_s,
        "total_ms": {"median": float(np.median(tot)), "p99": float(np.percentile(tot, 99))},
        "loop_ms": {"median": float(np.median(lp)), "p99": float(np.percentile(lp, 99))},
        "share": stage_shares(rows[1:], loop[1:]),
        "maxrss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "collisions": res.collisions,
        "load": [load0, os.getloadavg()[0]],
    }


def goal_report(results: list[dict], starts: list[dict]) -> None:
    """Markdown: every run beside ``none`` of its case; stage shares; start-up."""
    none = {r["case"]: r for r in results if r["controller"] == "none"}
    rows = []
    for r in results:
        base = none.get(r["case"])
        ratio = r["wall_s"] / base["wall_s"] if base else float("nan")
        cpu_ratio = r["cpu_s"] / base["cpu_s"] if base else float("nan")
        rows.append(
            [
                r["case"],
                r["controller"],
                str(r["steps"]),
                f"{r['wall_s']:.1f}",
                f"{ratio:.2f}",
                f"{cpu_ratio:.2f}",
                f"{r['total_ms']['median']:.2f} / {r['total_ms']['p99']:.2f}",
                f"{r['loop_ms']['median']:.2f}",
                f"{r['maxrss_mb']:.0f}",
                f"{r['load'][0]:.1f}-{r['load'][1]:.1f}",
            ]
        )
    print("\nGoal figures, each beside `none` of the same case (run back to back)\n")
    _md(
        [
            "case",
            "controller",
            "steps",
            "loop wall s",
            "wall / none",
            "CPU / none",
            "controller ms med / p99",
            "loop ms med",
            "peak MiB",
            "load",
        ],
        rows,
    )
    print("\nShare of the loop's wall time\n")
    _md(
        ["case", "controller", *STAGES],
        [[r["case"], r["controller"], *[f"{100 * r['share'][k]:.0f} %" for k in STAGES]] for r in results],
    )
    if starts:
        print("\nStart-up (small.yaml): spawn to the first simulation step, median s\n")
        _md(
            ["run", "median s", "all s"],
            [[s["label"], f"{s['median_s']:.2f}", " ".join(f"{t:.2f}" for t in s["seconds"])] for s in starts],
        )


def goals_main(args: Any, script: str) -> int:
    """Run the goal cases (``--goals``); JSON to ``args.out``, tables to stdout."""
    from benchperf.startup import startup

    _pin_threads()
    sizes = [int(v) for v in args.goal_sizes.split(",") if v]
    specs = goal_specs(args.duration, sizes, args.goal_controllers.split(","))
    print(f"bench goals: uptime {os.popen('uptime').read().strip()}; {args.duration:g} s per run", flush=True)
    starts = startup(args.encoders.split(",")[:1], args.startup_repeats) if args.startup_repeats else []
    results: list[dict] = []
    out = Path(args.out)
    for spec in specs:
        t = time.perf_counter()
        proc = subprocess.run(
            [sys.executable, script, "--goal-child", json.dumps(spec)], capture_output=True, text=True
        )
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
        if proc.returncode or not line:
            print(
                f"{spec['case']} {spec['controller']}: FAILED rc {proc.returncode}\n{proc.stderr[-2000:]}", flush=True
            )
            continue
        results.append(json.loads(line[0][7:]))
        r = results[-1]
        print(
            f"  {r['case']} {r['controller']}: loop wall {r['wall_s']:.1f} s, controller "
            f"{r['total_ms']['median']:.2f} ms median, {r['maxrss_mb']:.0f} MiB, "
            f"{time.perf_counter() - t:.0f} s",
            flush=True,
        )
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps({"partial": True, "startup": starts, "results": results}, indent=1))
    goal_report(results, starts)
    out.write_text(
        json.dumps({"uptime_end": os.popen("uptime").read().strip(), "startup": starts, "results": results}, indent=1)
    )
    print(f"\nwritten {out}; uptime {os.popen('uptime').read().strip()}")
    return 0
