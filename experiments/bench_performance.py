"""Performance of ``adapkooppc``, measured side by side (issues 9, 17). Not a timed test.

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
PHASES = ("encode_ms", "assemble_ms", "solve_ms", "total_ms", "loop_ms")


def _pin_threads() -> None:
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = "1"


class _RecordingQP:
    """Delegates to a QP backend; keeps copies of (P, A, q, l, u, warm start, result)
    of the solves whose step index is in ``want``."""

    def __init__(self, inner, log: list, want: set, clock: list) -> None:
        self.inner, self.log, self.want, self.clock = inner, log, want, clock
        self.name = inner.name
        self._cur: dict = {}

    def __getattr__(self, k):
        return getattr(self.inner, k)

    def setup(self, P, q, A, l, u) -> None:
        self.P, self.A = P, A
        self.inner.setup(P, q, A, l, u)

    def update(self, q=None, l=None, u=None, **kw) -> None:
        self._cur = {"q": q.copy(), "l": l.copy(), "u": u.copy()}
        self.inner.update(q=q, l=l, u=u, **kw)

    def warm_start(self, x=None, y=None) -> None:
        self._cur["x0"] = None if x is None else x.copy()
        self.inner.warm_start(x=x, y=y)

    def solve(self):
        res = self.inner.solve()
        if self.clock[0] in self.want and res.x is not None:
            self.log.append({**self._cur, "P": self.P, "A": self.A, "x": res.x.copy(), "ms": res.solve_ms})
        return res


def slsqp_solve(P, q, A, l, u, x0):
    """The paper's way: SciPy SLSQP on min 0.5 x'Px + q'x s.t. l <= Ax <= u."""
    import numpy as np
    from scipy.optimize import minimize

    Pd = P.toarray() if hasattr(P, "toarray") else np.asarray(P)
    Pd = np.triu(Pd) + np.triu(Pd, 1).T
    Ad = A.toarray() if hasattr(A, "toarray") else np.asarray(A)
    lo, hi = np.isfinite(l), np.isfinite(u)
    cons = [
        {"type": "ineq", "fun": lambda x: Ad[lo] @ x - l[lo], "jac": lambda x: Ad[lo]},
        {"type": "ineq", "fun": lambda x: u[hi] - Ad[hi] @ x, "jac": lambda x: -Ad[hi]},
    ]
    t = time.perf_counter()
    r = minimize(
        lambda x: 0.5 * x @ Pd @ x + q @ x,
        x0,
        jac=lambda x: Pd @ x + q,
        method="SLSQP",
        constraints=cons,
        options={"maxiter": 500, "ftol": 1e-9},
    )
    return r.x, (time.perf_counter() - t) * 1e3, bool(r.success)


def _split_blocks(rec: dict, systems: list) -> list[dict]:
    """The per-system QPs of a batched block-diagonal QP (slices xs, ys)."""
    out = []
    for s in systems:
        out.append(
            {
                "P": rec["P"][s.xs][:, s.xs],
                "A": rec["A"][s.ys][:, s.xs],
                "q": rec["q"][s.xs],
                "l": rec["l"][s.ys],
                "u": rec["u"][s.ys],
                "x": rec["x"][s.xs],
                "x0": None if rec.get("x0") is None else rec["x0"][s.xs],
                "nu": s.problem.nu,
            }
        )
    return out


def compare_qps(recs: list[dict], ctrl, max_slsqp_vars: int) -> dict:
    import numpy as np

    from koopsumo.predictor.qp import make_qp

    osqp_ms, daqp_ms, sl_ms, du_daqp, du_sl, sl_fail = [], [], [], [], [], 0
    systems = ctrl._groups[0].systems if ctrl._groups else []
    for rec in recs:
        osqp_ms.append(rec["ms"])
        nu = sum(s.problem.nu for s in systems)
        parts = _split_blocks(rec, systems) if len(systems) > 1 else [{**rec, "nu": nu}]
        # dense DAQP on each system's QP (a dense 4000-variable block-diagonal QP would
        # be a straw man); its time includes the per-call setup it needs
        t_d, err_d = 0.0, 0.0
        for p in parts:
            d = make_qp("daqp")
            d.setup(p["P"], p["q"], p["A"], p["l"], p["u"])
            r = d.solve()
            t_d += r.solve_ms
            if r.x is not None:
                err_d = max(err_d, float(np.abs(r.x[: p["nu"]] - p["x"][: p["nu"]]).max()))
        daqp_ms.append(t_d)
        du_daqp.append(err_d)
        if max(len(p["q"]) for p in parts) > max_slsqp_vars:
            continue
        tot, err = 0.0, 0.0
        for p in parts:
            x0 = p["x0"] if p["x0"] is not None else np.zeros(len(p["q"]))
            x, ms, ok = slsqp_solve(p["P"], p["q"], p["A"], p["l"], p["u"], x0)
            tot += ms
            sl_fail += int(not ok)
            err = max(err, float(np.abs(x[: p["nu"]] - p["x"][: p["nu"]]).max()))
        sl_ms.append(tot)
        du_sl.append(err)
    med = lambda a: float(np.median(a)) if a else float("nan")  # noqa: E731
    return {
        "qp_n": len(recs),
        "osqp_ms": med(osqp_ms),
        "daqp_ms": med(daqp_ms),
        "slsqp_ms": med(sl_ms),
        "slsqp_n": len(sl_ms),
        "slsqp_failed": sl_fail,
        "slsqp_over_osqp": med(sl_ms) / med(osqp_ms[: len(sl_ms)]),
        "daqp_over_osqp": med(daqp_ms) / med(osqp_ms),
        "max_dU_daqp": max(du_daqp, default=float("nan")),
        "max_dU_slsqp": max(du_sl, default=float("nan")),
    }


def _interleaved(fns: dict, x, repeats: int) -> dict:
    """Median wall ms per function, calls interleaved so that load hits all alike."""
    import numpy as np

    for f in fns.values():
        f(x)
    ts: dict = {k: [] for k in fns}
    for _ in range(repeats):
        for k, f in fns.items():
            t = time.perf_counter()
            f(x)
            ts[k].append((time.perf_counter() - t) * 1e3)
    return {k: float(np.median(v)) for k, v in ts.items()}


def compare_encoders(encoders: list[str], x, repeats: int) -> dict:
    """Every ``model:backend``'s model with several backends on the same (n, P, 5)
    histories: median ms, deviation from that model's eager torch, first-call cost."""
    import numpy as np

    from koopsumo.models.loader import load_model
    from koopsumo.models.lookup import resolve_model

    fns, _refs, dev, first = {}, {}, {}, {}
    for model in dict.fromkeys(e.split(":")[0] for e in encoders):
        path = resolve_model(model)
        ref = load_model(path, backend="torch").encode(x)
        for b in ("numpy", "fast", "jit"):
            fns[f"{path.name}/{b}"] = load_model(path, backend=b).encode
        try:  # optional: pip install onnxruntime onnx (extra koopsumo[bench])
            fns[f"{path.name}/onnxruntime"] = _ort_encoder(path)
        except ImportError:
            pass
        for k in [k for k in fns if k.startswith(path.name + "/")]:
            dev[k] = float(np.abs(fns[k](x) - ref).max() / np.abs(ref).max())
    for k, f in fns.items():  # a batch size never seen before, then the same again
        x2 = np.concatenate([x, x[:3]])
        t = time.perf_counter()
        f(x2)
        t1 = time.perf_counter()
        f(x2)
        t2 = time.perf_counter()
        first[k] = {"first_ms": (t1 - t) * 1e3, "second_ms": (t2 - t1) * 1e3}
    return {"n_hdv": len(x), "ms": _interleaved(fns, x, repeats), "rel_dev": dev, "new_batch_size": first}


def _ort_encoder(path: Path):
    import tempfile
    import warnings

    import onnxruntime as ort
    import torch

    from koopsumo.models.loader import load_model, read_weights
    from koopsumo.models.torch_backends import torch_module

    em = load_model(path, backend="numpy")
    module = torch_module(em.card, read_weights(path))

    class Enc(torch.nn.Module):
        def __init__(self, m) -> None:
            super().__init__()
            self.m = m

        def forward(self, x):
            return self.m.encode(x)[0]

    onnx_path = Path(tempfile.mkdtemp()) / "enc.onnx"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(
            Enc(module).eval(),
            (torch.zeros(3, em.P, 5),),
            str(onnx_path),
            input_names=["x"],
            output_names=["s"],
            dynamic_axes={"x": {0: "n"}, "s": {0: "n"}},
            dynamo=False,
        )
    so = ort.SessionOptions()
    so.intra_op_num_threads = so.inter_op_num_threads = 1
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    sess = ort.InferenceSession(str(onnx_path), so, providers=["CPUExecutionProvider"])
    return lambda x: sess.run(None, {"x": em._check(x)})[0].astype("float64")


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


def _compare_free(ctrl, obs, repeats: int) -> dict:
    import numpy as np

    ch = ctrl._chain
    c = ctrl._cav_pos
    cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
    s = ctrl._encode(obs)
    v0 = obs.speed[ctrl._leaders]
    fns = {
        "sparse_map": lambda _: ch.free_response(cav_x, s, v0),
        "rollout": lambda _: ch.free_response_rollout(cav_x, s, v0),
    }
    a, b = fns["sparse_map"](0), fns["rollout"](0)
    return {
        "ms": _interleaved(fns, 0, repeats),
        "rel_dev": float(np.abs(a - b).max() / np.abs(b).max()),
        "map_nnz": int(ch._free_map.nnz),
    }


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
                params = {"encoder_backend": backend}
                if n >= 100:
                    params["partition"] = "per_cav"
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
                "params": {"encoder_backend": backend, "partition": "per_cav"},
            },
            {
                **big,
                "label": f"50 veh 20% reencode_every=4 (not the paper) [{Path(m0).name}]",
                "model": m0,
                "params": {"encoder_backend": b0, "reencode_every": 4},
            },
        ]
    return out


def startup(encoders: list[str], repeats: int) -> list[dict]:
    """Wall seconds from spawning ``python -m koopsumo.run`` to its first simulation step."""
    import tempfile

    hook = (
        "import os, sys, time, runpy, libsumo\n"
        "def first(*a, **k):\n"
        "    print(f'FIRST_STEP {time.time():.6f} {\"torch\" in sys.modules}', flush=True)\n"
        "    os._exit(0)\n"
        "libsumo.simulationStep = first\n"
        "sys.argv = ['koopsumo.run'] + sys.argv[1:]\n"
        "runpy.run_module('koopsumo.run', run_name='__main__')\n"
    )
    variants = [("small.yaml, controller none", [])]
    for enc in encoders:
        model, backend = enc.split(":")
        variants.append(
            (
                f"small.yaml, adapkooppc {Path(model).name} ({backend})",
                [
                    "--set",
                    "controller.type=adapkooppc",
                    "--set",
                    f"controller.params.model={model}",
                    "--set",
                    f"controller.params.encoder_backend={backend}",
                ],
            )
        )
    model0 = encoders[0].split(":")[0]
    variants.append(
        (
            f"small.yaml, adapkooppc {Path(model0).name} (jit: torch, the former default)",
            [
                "--set",
                "controller.type=adapkooppc",
                "--set",
                f"controller.params.model={model0}",
                "--set",
                "controller.params.encoder_backend=jit",
            ],
        )
    )
    out = []
    for label, extra in variants:
        ts, torch_seen = [], None
        for _ in range(repeats):
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.time()
                proc = subprocess.run(
                    [
                        sys.executable,
                        "-c",
                        hook,
                        str(ROOT / "sumo_scenarios" / "small.yaml"),
                        "--out",
                        str(Path(tmp) / "run"),
                        "--quiet",
                        *extra,
                    ],
                    capture_output=True,
                    text=True,
                    cwd=tmp,
                )
                line = [ln for ln in proc.stdout.splitlines() if ln.startswith("FIRST_STEP ")]
                if not line:
                    print(f"startup {label}: FAILED rc {proc.returncode}\n{proc.stderr[-1500:]}", flush=True)
                    break
                _, t1, torch_seen = line[0].split()
                ts.append(float(t1) - t0)
        if ts:
            out.append(
                {
                    "label": label,
                    "seconds": sorted(ts),
                    "median_s": sorted(ts)[len(ts) // 2],
                    "torch_imported": torch_seen == "True",
                    "load": os.getloadavg()[0],
                }
            )
            print(f"  startup {label}: {out[-1]['median_s']:.2f} s median of {len(ts)}, torch {torch_seen}", flush=True)
    return out


def _fmt(r: dict, ph: str) -> str:
    return f"{r[ph]['median']:7.2f} /{r[ph]['p99']:7.2f}"


def _md(header: list[str], rows: list[list[str]]) -> None:
    print("| " + " | ".join(header) + " |\n|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")


def side_by_side(results: list[dict]) -> None:
    """Current code against new code, case by case (runs of ``--baseline-src``)."""
    pairs: dict = {}
    for r in results:
        if r.get("code") in ("current", "new"):
            pairs.setdefault(r["label"].rsplit(" (", 1)[0], {})[r["code"]] = r
    rows = []
    for label, pr in pairs.items():
        if len(pr) < 2:
            continue
        c, n = pr["current"], pr["new"]
        ratio = lambda a, b: a / b if b else float("nan")  # noqa: E731
        rows.append(
            [
                label,
                f"{c['assemble_ms']['median']:.2f} / {n['assemble_ms']['median']:.2f}",
                f"{c['total_ms']['median']:.2f} / {n['total_ms']['median']:.2f}",
                f"{c['loop_ms']['median']:.2f} / {n['loop_ms']['median']:.2f}",
                f"{ratio(c['loop_ms']['median'], n['loop_ms']['median']):.2f}",
                f"{c['first_total_ms']:.0f} / {n['first_total_ms']:.0f}",
                f"{c['rtf']:.2f} / {n['rtf']:.2f}",
                f"{c.get('rtf_steps', float('nan')):.2f} / {n.get('rtf_steps', float('nan')):.2f}",
                f"{c['cpu_s']:.1f} / {n['cpu_s']:.1f}",
                f"{c['maxrss_mb']:.0f} / {n['maxrss_mb']:.0f}",
            ]
        )
    if rows:
        print("\nCurrent / new code (same case, run back to back), medians in ms\n")
        _md(
            [
                "case",
                "assemble",
                "controller",
                "loop step",
                "loop ratio",
                "first step",
                "RTF",
                "RTF steps",
                "CPU s",
                "peak MiB",
            ],
            rows,
        )


def report(results: list[dict], starts: list[dict]) -> None:
    """Markdown tables: closed loop, stage shares, QP, encoders, start-up."""
    print("\nClosed loop, ms per step, median / p99 (loop = observe + act + filter + apply + SUMO step)\n")
    _md(
        ["case", "sys", "HDVs", *[p[:-3] for p in PHASES], "first step", "RTF", "RTF steps", "start s", "MiB", "load"],
        [
            [
                r["label"],
                str(r["n_systems"]),
                str(r["n_hdv_encoded"]),
                *[_fmt(r, p) for p in PHASES],
                f"{r['first_total_ms']:.0f}",
                f"{r['rtf']:.2f}",
                f"{r.get('rtf_steps', float('nan')):.2f}",
                f"{r.get('start_s', float('nan')):.2f}",
                f"{r['maxrss_mb']:.0f}",
                f"{r['load'][0]:.1f}-{r['load'][1]:.1f}",
            ]
            for r in results
        ],
    )
    side_by_side(results)
    print("\nShare of the loop's wall time\n")
    keys = ("encode", "assemble", "solve", "controller_other", "sim_and_rest")
    _md(["case", *keys], [[r["label"], *[f"{100 * r['share'][k]:.0f} %" for k in keys]] for r in results])
    qs = [r for r in results if r.get("qp")]
    if qs:
        print("\nQP on the same recorded QPs, median ms; dU = max |U - U_osqp| [m/s^3]\n")
        _md(
            ["case", "OSQP", "DAQP", "SLSQP", "SLSQP/OSQP", "|dU| SLSQP", "|dU| DAQP", "n"],
            [
                [
                    r["label"],
                    f"{r['qp']['osqp_ms']:.3f}",
                    f"{r['qp']['daqp_ms']:.3f}",
                    f"{r['qp']['slsqp_ms']:.2f}",
                    f"{r['qp']['slsqp_over_osqp']:.1f}",
                    f"{r['qp']['max_dU_slsqp']:.1e}",
                    f"{r['qp']['max_dU_daqp']:.1e}",
                    str(r["qp"]["slsqp_n"]),
                ]
                for r in qs
            ],
        )
    es = [r for r in results if r.get("encoders")]
    if es:
        names = list(dict.fromkeys(k for r in es for k in r["encoders"]["ms"]))
        print(
            "\nEncoders on the run's own HDV histories, median ms per call (max rel. deviation from "
            "the model's eager torch in the last row block); free response map / rollout ms\n"
        )
        _md(
            ["case", "HDVs", *names, "free map/rollout"],
            [
                [
                    r["label"],
                    str(r["encoders"]["n_hdv"]),
                    *[f"{r['encoders']['ms'].get(k, float('nan')):.3f}" for k in names],
                    f"{r['free_response']['ms']['sparse_map']:.3f}/{r['free_response']['ms']['rollout']:.3f}",
                ]
                for r in es
            ],
        )
        _md(
            ["case (max rel. dev)", *names],
            [[r["label"], *[f"{r['encoders']['rel_dev'].get(k, float('nan')):.1e}" for k in names]] for r in es],
        )
    if starts:
        print("\nStart-up: spawn of python -m koopsumo.run to the first simulation step\n")
        _md(
            ["run", "median s", "all s", "torch imported", "load"],
            [
                [
                    s["label"],
                    f"{s['median_s']:.2f}",
                    " ".join(f"{t:.2f}" for t in s["seconds"]),
                    str(s["torch_imported"]),
                    f"{s['load']:.1f}",
                ]
                for s in starts
            ],
        )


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
    p.add_argument("--child", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child:
        print("RESULT " + json.dumps(run_case(json.loads(args.child))), flush=True)
        return 0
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
