"""Performance of ``adapkooppc``, measured side by side (issues 9, 17, 29). Not a timed test.

    python experiments/bench_performance.py --goals ...   (issue 29's goal figures beside
        ``none``: experiments/benchperf/goals.py)
    python experiments/bench_performance.py --forms ...   (lti_mpc / deep_lcc QP forms on the
        same observations: experiments/benchperf/forms.py)
    python experiments/bench_performance.py [--duration 20] [--sizes 10,50,200,1000]
        [--pens 0.1,0.2] [--encoders AdapKoopnet-K:numpy,AdapKoopnet-KD:numpy]
        [--current-max-n 200] [--qp-samples 3] [--startup-repeats 3] [--extra]
        [--out results/bench_performance.json]

Per case (platoon size x CAV share x encoder; each in its own subprocess, so that
``ru_maxrss`` is that case's peak memory and libsumo runs one simulation per process):
the real SUMO closed loop with the safety filter, per-step median and p99 of encode,
assemble (predictor + QP vectors), QP solve and the controller total, of the whole loop
step (observe + act + filter + apply + SUMO step), each stage's share of the loop's
wall time, and the real-time factor (simulated / wall seconds). 10 vehicles at 20 % is
the paper's small system (small.yaml); the others are large.yaml with
``vehicles.count`` (1000 vehicles: one long single-lane road, length ``auto``);
partition ``per_cav`` from 100 vehicles. ``--encoders`` lists ``model:backend`` pairs
(the first is "current", the others "new"); the first runs the cases up to
``--current-max-n`` vehicles (above, its encoder alone takes minutes per case), the
others run every case.

Side by side, in the same process on the same inputs (interleaved repeats, medians):

- encoders: every ``--encoders`` model with the backends numpy, fast, jit (and
  onnxruntime when installed), on the run's own HDV histories, with the relative
  deviation from that model's eager torch encoder and the first call at a new batch size;
- free response: the sparse block map against the step-by-step rollout;
- QP backends on QPs recorded in the loop: OSQP (the loop's own warm-started solve),
  DAQP (dense) and the paper's SciPy SLSQP on the identical condensed problem (same
  P, q, A, l, u, same warm start x0); for a batched block-diagonal QP (per_cav) DAQP
  and SLSQP solve each system's QP on its own (cheaper for them), the times summed.

Start-up: wall time from spawning ``python -m koopsumo.run`` to its first simulation
step (libsumo.simulationStep), for small.yaml with the controller off, with adapkooppc
and each encoder, and with the torch ``jit`` backend (the former default); whether
torch was imported by then.

Current code against new code (``--baseline-src DIR``, a source tree of the code to
compare with, e.g. ``git archive <commit> | tar -x -C DIR``): every case runs twice in a
row, once importing koopsumo from DIR ("current") and once from this tree ("new"), so
that both see the same load; a table puts them side by side (ratios current / new).

RTF is simulated seconds over the loop's wall seconds, SUMO's start (network files,
preflight, insertion) included; "RTF steps" leaves that start out (``start s``) and
keeps everything from the first step on, the controller's first-step set-up included.

The pieces live in experiments/benchperf/ (case, qps, encoders, startup, tables, goals).
The machine is shared: every case records the load average before and after.
``--extra`` adds: 50 vehicles with per_cav and ``reencode_every=4`` (a departure from
the paper, reported apart).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))  # the benchperf package beside this file

from benchperf.case import _pin_threads, run_case  # noqa: E402
from benchperf.goals import goals_main, run_goal  # noqa: E402
from benchperf.qps import slsqp_solve  # noqa: E402
from benchperf.startup import startup  # noqa: E402
from benchperf.tables import report  # noqa: E402

__all__ = ["main", "slsqp_solve"]


def cases(args: argparse.Namespace) -> list[dict]:
    encoders = args.encoders.split(",")
    base = {
        "duration": args.duration,
        "qp_samples": args.qp_samples,
        "repeats": args.repeats,
        "max_slsqp_vars": args.max_slsqp_vars,
        "encoders": encoders,
    }
    out = []
    for n in [int(v) for v in args.sizes.split(",")]:
        for pen in [float(v) for v in args.pens.split(",")]:
            small = n == 10 and abs(pen - 0.2) < 1e-9
            for i, enc in enumerate(encoders):
                if i == 0 and n > args.current_max_n:
                    continue
                model, backend = enc.split(":")
                params: dict = {"encoder": {"backend": backend}}
                if n >= 100:
                    params["systems"] = {"partition": "per_cav"}
                label = f"{n} veh {pen:.0%} CAV" + (" (small.yaml)" if small else "") + f" [{Path(model).name}]"
                # the side-by-side encoder table once per case, in the run that reaches it first
                first = i == 0 or (i == 1 and n > args.current_max_n)
                out.append(
                    {
                        **base,
                        "label": label,
                        "n": n,
                        "pen": pen,
                        "yaml": "small.yaml" if small else "large.yaml",
                        "model": model,
                        "params": params,
                        "side_by_side": first,
                    }
                )
    if args.baseline_src:
        out = [dict(spec, code=code, label=f"{spec['label']} ({code})") for spec in out for code in ("current", "new")]
    if args.extra:
        model, backend = encoders[-1].split(":")
        m0, b0 = encoders[0].split(":")
        big = {**base, "n": 50, "pen": 0.2, "yaml": "large.yaml", "model": model, "side_by_side": False}
        out += [
            {
                **big,
                "label": f"50 veh 20% per_cav [{Path(model).name}]",
                "params": {"encoder": {"backend": backend}, "systems": {"partition": "per_cav"}},
            },
            {
                **big,
                "label": f"50 veh 20% reencode_every=4 (not the paper) [{Path(m0).name}]",
                "model": m0,
                "params": {"encoder": {"backend": b0, "reencode_every": 4}},
            },
        ]
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=20.0, help="simulated seconds per case")
    p.add_argument("--sizes", default="10,50,200,1000")
    p.add_argument("--pens", default="0.1,0.2")
    p.add_argument(
        "--encoders",
        default="AdapKoopnet-K:numpy,AdapKoopnet-KD:numpy",
        help="model:backend pairs, the first the current one (models by name or path)",
    )
    p.add_argument("--current-max-n", type=int, default=200, help="largest case for the first encoder")
    p.add_argument("--qp-samples", type=int, default=3, help="recorded QPs per case for the QP comparison")
    p.add_argument("--max-slsqp-vars", type=int, default=400, help="skip SLSQP on QPs with more variables")
    p.add_argument("--repeats", type=int, default=9)
    p.add_argument("--startup-repeats", type=int, default=3, help="0: no start-up measurement")
    p.add_argument("--extra", action="store_true")
    p.add_argument("--baseline-src", help="a source tree of the current code: every case also runs with it")
    p.add_argument("--out", default=str(ROOT / "results" / "bench_performance.json"))
    p.add_argument("--goals", action="store_true", help="issue 29's goal figures beside none (benchperf/goals.py)")
    p.add_argument("--goal-sizes", default="200,1000", help="--goals: vehicle counts of the large cases")
    p.add_argument("--goal-controllers", default="adapkooppc,lti_mpc,deep_lcc", help="--goals: controllers to run")
    p.add_argument("--forms", action="store_true", help="lti_mpc / deep_lcc QP forms side by side (benchperf/forms.py)")
    p.add_argument("--forms-n", type=int, default=50, help="--forms: vehicles")
    p.add_argument("--child", help=argparse.SUPPRESS)
    p.add_argument("--goal-child", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child:
        print("RESULT " + json.dumps(run_case(json.loads(args.child))), flush=True)
        return 0
    if args.goal_child:
        print("RESULT " + json.dumps(run_goal(json.loads(args.goal_child))), flush=True)
        return 0
    if args.forms:
        _pin_threads()
        from benchperf.forms import compare_forms, forms_report

        print(f"bench forms: uptime {os.popen('uptime').read().strip()}; {args.duration:g} s recorded", flush=True)
        rows = compare_forms(args.duration, args.forms_n)
        forms_report(rows, args.forms_n)
        out = Path(args.out if args.out != p.get_default("out") else ROOT / "results" / "bench_forms.json")
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps({"uptime_end": os.popen("uptime").read().strip(), "rows": rows}, indent=1))
        return 0
    if args.goals:
        if args.out == p.get_default("out"):
            args.out = str(ROOT / "results" / "bench_goals.json")
        return goals_main(args, __file__)
    if args.baseline_src and not (Path(args.baseline_src) / "koopsumo" / "__init__.py").is_file():
        print(
            f"--baseline-src: {args.baseline_src!r} holds no koopsumo package; allowed: a source tree", file=sys.stderr
        )
        return 2
    _pin_threads()
    print(
        f"bench_performance: uptime {os.popen('uptime').read().strip()}; cpus {os.cpu_count()}; "
        f"{args.duration:g} s per case; 1 BLAS/torch thread",
        flush=True,
    )
    starts = startup(args.encoders.split(","), args.startup_repeats) if args.startup_repeats else []
    results = []
    for spec in cases(args):
        t = time.perf_counter()
        env = dict(os.environ)
        if spec.get("code") == "current":
            env["PYTHONPATH"] = os.pathsep.join([str(Path(args.baseline_src).resolve()), env.get("PYTHONPATH", "")])
        proc = subprocess.run(
            [sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True, text=True, env=env
        )
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
        if proc.returncode or not line:
            print(f"{spec['label']}: FAILED rc {proc.returncode}\n{proc.stderr[-2000:]}", flush=True)
            continue
        r = json.loads(line[0][7:])
        results.append(r)
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps({"partial": True, "startup": starts, "results": results}, indent=1))
        print(
            f"  {r['label']}: total {r['total_ms']['median']:.2f} ms median, RTF {r['rtf']:.2f}, "
            f"first step {r['first_total_ms']:.0f} ms, {r['maxrss_mb']:.0f} MiB, src {r['koopsumo_src']}, "
            f"loop wall {r['wall_s']:.1f} s / CPU {r['cpu_s']:.1f} s, "
            f"{time.perf_counter() - t:.0f} s, load {r['load'][0]:.1f}",
            flush=True,
        )
    report(results, starts)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(
        json.dumps({"uptime_end": os.popen("uptime").read().strip(), "startup": starts, "results": results}, indent=1)
    )
    print(f"\nwritten {args.out}; uptime {os.popen('uptime').read().strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
