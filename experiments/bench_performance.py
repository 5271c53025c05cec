"""Performance of ``adapkooppc``, measured side by side (issue 9). Not a timed test.

    python experiments/bench_performance.py [--duration 30] [--sizes 10,50,100,200]
        [--pens 0.1,0.2] [--qp-samples 12] [--extra] [--out results/bench_performance.json]

Per case (platoon size x CAV share; each in its own subprocess, so that ``ru_maxrss``
is that case's peak memory and libsumo runs one simulation per process): the real
SUMO closed loop with the safety filter, per-step median and p99 of encode, assemble
(predictor + QP vectors), QP solve and the controller total, of the whole loop step
(observe + act + filter + apply + SUMO step) and the real-time factor (simulated /
wall seconds). 10 vehicles at 20 % is the paper's small system (small.yaml); the
others are large.yaml with ``vehicles.count``. Model: AdapKoopnet (d=128) up to 10
vehicles, S-AdapKoopnet (d=64, the paper's choice for the large system) from 50;
partition ``per_cav`` from 100 vehicles.

Side by side, in the same process on the same inputs (interleaved repeats, medians):

- encoder backends (jit, fast, numpy, onnxruntime when installed) on the run's own
  HDV histories, with the relative deviation from ``torch`` eager and the cost of the
  first call at a new batch size;
- free response: the sparse block map against the step-by-step rollout;
- QP backends on QPs recorded in the loop: OSQP (the loop's own warm-started solve),
  DAQP (dense, from the PyPI package) and the paper's SciPy SLSQP on the identical
  condensed problem (same P, q, A, l, u, same warm start x0); for a batched
  block-diagonal QP (per_cav) DAQP and SLSQP solve each system's QP on its own (cheaper
  for them), the times summed. Ratios
  come from the same run, with the max |U| difference against OSQP.

The machine is shared: every case records the load average before and after.
``--extra`` adds: 50 vehicles with AdapKoopnet (d=128), 50 with per_cav, and
``reencode_every=4`` (a departure from the paper, reported apart).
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
    cons = [{"type": "ineq", "fun": lambda x: Ad[lo] @ x - l[lo], "jac": lambda x: Ad[lo]},
            {"type": "ineq", "fun": lambda x: u[hi] - Ad[hi] @ x, "jac": lambda x: -Ad[hi]}]
    t = time.perf_counter()
    r = minimize(lambda x: 0.5 * x @ Pd @ x + q @ x, x0, jac=lambda x: Pd @ x + q, method="SLSQP",
                 constraints=cons, options={"maxiter": 500, "ftol": 1e-9})
    return r.x, (time.perf_counter() - t) * 1e3, bool(r.success)


def _split_blocks(rec: dict, systems: list) -> list[dict]:
    """The per-system QPs of a batched block-diagonal QP (slices xs, ys)."""
    out = []
    for s in systems:
        out.append({"P": rec["P"][s.xs][:, s.xs], "A": rec["A"][s.ys][:, s.xs], "q": rec["q"][s.xs],
                    "l": rec["l"][s.ys], "u": rec["u"][s.ys], "x": rec["x"][s.xs],
                    "x0": None if rec.get("x0") is None else rec["x0"][s.xs], "nu": s.problem.nu})
    return out


def compare_qps(recs: list[dict], ctrl, max_slsqp_vars: int) -> dict:
    import numpy as np

    from koopsumo.control.qp import make_qp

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
    return {"qp_n": len(recs), "osqp_ms": med(osqp_ms), "daqp_ms": med(daqp_ms), "slsqp_ms": med(sl_ms),
            "slsqp_n": len(sl_ms), "slsqp_failed": sl_fail, "slsqp_over_osqp": med(sl_ms) / med(osqp_ms[: len(sl_ms)]),
            "daqp_over_osqp": med(daqp_ms) / med(osqp_ms), "max_dU_daqp": max(du_daqp, default=float("nan")),
            "max_dU_slsqp": max(du_sl, default=float("nan"))}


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


def compare_encoders(model_path: Path, x, repeats: int) -> dict:
    """Backends on the same (n, P, 5) histories: median ms, deviation, first-call cost."""
    import numpy as np

    from koopsumo.models.export import load_model

    ms = {b: load_model(model_path, backend=b) for b in ("torch", "jit", "fast", "numpy")}
    fns = {b: m.encode for b, m in ms.items()}
    try:  # optional: pip install onnxruntime onnx (extra koopsumo[bench])
        fns["onnxruntime"] = _ort_encoder(ms["torch"])
    except ImportError:
        pass
    ref = ms["torch"].encode(x)
    out = {"n_hdv": int(len(x)), "ms": _interleaved(fns, x, repeats),
           "rel_dev": {k: float(np.abs(f(x) - ref).max() / np.abs(ref).max()) for k, f in fns.items()}}
    first = {}
    for b in ("jit", "fast"):  # a batch size never seen before, then the same again
        x2 = np.concatenate([x, x[:3]])
        t = time.perf_counter(); fns[b](x2); t1 = time.perf_counter(); fns[b](x2); t2 = time.perf_counter()
        first[b] = {"first_ms": (t1 - t) * 1e3, "second_ms": (t2 - t1) * 1e3}
    out["new_batch_size"] = first
    return out


def _ort_encoder(em):
    import tempfile
    import warnings

    import onnxruntime as ort
    import torch

    class Enc(torch.nn.Module):
        def __init__(self, m) -> None:
            super().__init__()
            self.m = m

        def forward(self, x):
            return self.m.encode(x)[0]

    path = Path(tempfile.mkdtemp()) / "enc.onnx"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(Enc(em._torch).eval(), (torch.zeros(3, em.P, 5),), str(path), input_names=["x"],
                          output_names=["s"], dynamic_axes={"x": {0: "n"}, "s": {0: "n"}}, dynamo=False)
    so = ort.SessionOptions()
    so.intra_op_num_threads = so.inter_op_num_threads = 1
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    sess = ort.InferenceSession(str(path), so, providers=["CPUExecutionProvider"])
    return lambda x: sess.run(None, {"x": em._check(x)})[0].astype("float64")


def run_case(spec: dict) -> dict:
    """One closed-loop case (runs in its own subprocess)."""
    _pin_threads()
    import resource

    import numpy as np
    import torch

    torch.set_num_threads(1)
    import koopsumo.control.adapkooppc as akp
    from koopsumo.config import load_scenario
    from koopsumo.runtime import simulate

    load0 = os.getloadavg()[0]
    qlog: list = []
    clock = [0]
    want = set(np.linspace(5, max(6, int(spec["duration"] / 0.12) - 2), spec["qp_samples"]).astype(int).tolist())
    real_make = akp.make_qp
    akp.make_qp = lambda *a, **k: _RecordingQP(real_make(*a, **k), qlog, want, clock)
    ov = [f"duration={spec['duration']}"]
    if spec["yaml"] == "large.yaml":
        ov += [f"vehicles.count={spec['n']}", f"vehicles.penetration={spec['pen']}"]
    sc = load_scenario(ROOT / "sumo_scenarios" / spec["yaml"], ov)
    params = {"model": str(ROOT / spec["model"]), **spec["params"]}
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
            seen["hist"] = seen["obs"].history[ctrl._hdv_pos, -ctrl.P:, :].copy()

    res = simulate(sc, controller=ctrl, on_step=on_step)  # the runtime's step loop
    t = res.timings
    rows = t.to_dict("records")
    wall, cpu, collisions = res.wall_s, res.cpu_s, res.collisions  # CPU: what an unshared core would need
    obs, hist = seen["obs"], seen.get("hist")
    out = {**{k: spec[k] for k in ("label", "n", "pen", "model")}, "params": spec["params"],
           "steps": len(rows), "wall_s": wall, "cpu_s": cpu, "rtf": len(rows) * sc.dt / wall, "collisions": collisions,
           "first_total_ms": rows[0]["total_ms"], "n_systems": rows[-1]["n_systems"],
           "n_cav": int(sum(obs.is_cav)), "n_hdv_encoded": int(len(ctrl._hdv_pos)),
           "solver_failures": ctrl.summary()["solver_failures"],
           "iterations_median": float(np.median([r["iterations"] for r in rows[1:]]))}
    for ph in PHASES:
        a = np.array(loop[1:]) if ph == "loop_ms" else np.array([r[ph] for r in rows[1:]])
        out[ph] = {"median": float(np.median(a)), "p99": float(np.percentile(a, 99))}
    if spec["side_by_side"] and hist is not None and len(hist):
        out["encoders"] = compare_encoders(ROOT / spec["model"], hist, spec["repeats"])
        out["free_response"] = _compare_free(ctrl, obs, spec["repeats"])
        out["qp"] = compare_qps(qlog, ctrl, spec["max_slsqp_vars"])
    out["maxrss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    out["load"] = [load0, os.getloadavg()[0]]
    return out


def _compare_free(ctrl, obs, repeats: int) -> dict:
    import numpy as np

    ch = ctrl._chain
    c = ctrl._cav_pos
    cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
    s = ctrl._encode(obs)
    v0 = obs.speed[ctrl._leaders]
    fns = {"sparse_map": lambda _: ch.free_response(cav_x, s, v0), "rollout": lambda _: ch.free_response_rollout(cav_x, s, v0)}
    a, b = fns["sparse_map"](0), fns["rollout"](0)
    return {"ms": _interleaved(fns, 0, repeats), "rel_dev": float(np.abs(a - b).max() / np.abs(b).max()),
            "map_nnz": int(ch._free_map.nnz)}


def cases(args: argparse.Namespace) -> list[dict]:
    base = {"duration": args.duration, "qp_samples": args.qp_samples, "repeats": args.repeats,
            "max_slsqp_vars": args.max_slsqp_vars, "side_by_side": True}
    out = []
    for n in [int(v) for v in args.sizes.split(",")]:
        for pen in [float(v) for v in args.pens.split(",")]:
            small = n == 10 and abs(pen - 0.2) < 1e-9
            model = args.model_small if n <= 10 else args.model_large
            params = {"encoder_backend": args.backend} if n <= 50 else {"encoder_backend": args.backend, "partition": "per_cav"}
            out.append({**base, "label": f"{n} veh {pen:.0%} CAV" + (" (small.yaml)" if small else ""), "n": n, "pen": pen,
                        "yaml": "small.yaml" if small else "large.yaml", "model": model, "params": params})
    if args.extra:
        big = {**base, "n": 50, "pen": 0.2, "yaml": "large.yaml"}
        out += [{**big, "label": "50 veh 20% AdapKoopnet d=128", "model": args.model_small,
                 "params": {"encoder_backend": args.backend}},
                {**big, "label": "50 veh 20% per_cav", "model": args.model_large,
                 "params": {"encoder_backend": args.backend, "partition": "per_cav"}},
                {**big, "label": "50 veh 20% reencode_every=4 (not the paper)", "model": args.model_large,
                 "params": {"encoder_backend": args.backend, "reencode_every": 4}, "side_by_side": False},
                {**base, "n": 10, "pen": 0.2, "yaml": "small.yaml", "label": "small, backend jit (old default)",
                 "model": args.model_small, "params": {"encoder_backend": "jit"}, "side_by_side": False}]
    return out


def _fmt(r: dict, ph: str) -> str:
    return f"{r[ph]['median']:7.2f} /{r[ph]['p99']:7.2f}"


def report(results: list[dict]) -> None:
    print(f"\n{'case':44s} {'sys':>3s} {'hdv':>4s} " + " ".join(f"{p[:-3]:>16s}" for p in PHASES)
          + f" {'RTF':>6s} {'MiB':>6s} {'load':>9s}")
    for r in results:
        print(f"{r['label']:44s} {r['n_systems']:3d} {r['n_hdv_encoded']:4d} " + " ".join(_fmt(r, p) for p in PHASES)
              + f" {r['rtf']:6.1f} {r['maxrss_mb']:6.0f} {r['load'][0]:4.1f}-{r['load'][1]:<4.1f}")
    print("cells: median / p99 [ms] over the steps after the first; loop = observe + act + filter + apply + SUMO step")
    print(f"\n{'case':44s} {'OSQP':>7s} {'DAQP':>8s} {'SLSQP':>9s} {'SLSQP/OSQP':>10s} {'DAQP/OSQP':>9s} "
          f"{'|dU| SLSQP':>10s} {'|dU| DAQP':>9s} {'n':>3s}")
    for r in results:
        q = r.get("qp")
        if q:
            print(f"{r['label']:44s} {q['osqp_ms']:7.3f} {q['daqp_ms']:8.3f} {q['slsqp_ms']:9.2f} {q['slsqp_over_osqp']:10.1f} "
                  f"{q['daqp_over_osqp']:9.2f} {q['max_dU_slsqp']:10.2e} {q['max_dU_daqp']:9.2e} {q['slsqp_n']:3d}")
    print("QP: median ms per step on the same recorded QPs; dU: max |U - U_osqp| [m/s^3]")
    print(f"\n{'case':44s} {'hdv':>4s} " + " ".join(f"{b:>11s}" for b in ("torch", "jit", "fast", "numpy", "onnxruntime"))
          + f" {'max dev':>8s} {'jit new-n':>10s} {'fast new-n':>10s} {'free map/rollout':>17s}")
    for r in results:
        e, f = r.get("encoders"), r.get("free_response")
        if e:
            cells = " ".join(f"{e['ms'].get(b, float('nan')):11.2f}" for b in ("torch", "jit", "fast", "numpy", "onnxruntime"))
            nb = e["new_batch_size"]
            print(f"{r['label']:44s} {e['n_hdv']:4d} {cells} {max(e['rel_dev'].values()):8.1e} "
                  f"{nb['jit']['first_ms']:10.1f} {nb['fast']['first_ms']:10.1f} "
                  f"{f['ms']['sparse_map']:7.3f}/{f['ms']['rollout']:7.3f}")
    print("encoders: median ms per call on the run's own HDV histories; dev: max |s - s_torch| / max |s_torch|; "
          "new-n: first call at an unseen batch size")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=30.0, help="simulated seconds per case")
    p.add_argument("--sizes", default="10,50,100,200")
    p.add_argument("--pens", default="0.1,0.2")
    p.add_argument("--model-small", default="trained_models/AdapKoopnet")
    p.add_argument("--model-large", default="trained_models/S-AdapKoopnet")
    p.add_argument("--backend", default="auto", help="encoder backend of the controller (auto: jit)")
    p.add_argument("--qp-samples", type=int, default=12, help="recorded QPs per case for the QP comparison")
    p.add_argument("--max-slsqp-vars", type=int, default=400, help="skip SLSQP on QPs with more variables")
    p.add_argument("--repeats", type=int, default=15)
    p.add_argument("--extra", action="store_true")
    p.add_argument("--out", default=str(ROOT / "results" / "bench_performance.json"))
    p.add_argument("--child", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child:
        print("RESULT " + json.dumps(run_case(json.loads(args.child))), flush=True)
        return 0
    print(f"bench_performance: uptime {os.popen('uptime').read().strip()}; cpus {os.cpu_count()}; "
          f"{args.duration:g} s per case; 1 BLAS/torch thread", flush=True)
    results = []
    for spec in cases(args):
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, __file__, "--child", json.dumps(spec)], capture_output=True, text=True)
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
        if proc.returncode or not line:
            print(f"{spec['label']}: FAILED rc {proc.returncode}\n{proc.stderr[-2000:]}", flush=True)
            continue
        r = json.loads(line[0][7:])
        results.append(r)
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps({"partial": True, "results": results}, indent=1))
        print(f"  {r['label']}: total {r['total_ms']['median']:.2f} ms median, RTF {r['rtf']:.1f}, "
              f"loop wall {r['wall_s']:.1f} s / CPU {r['cpu_s']:.1f} s, "
              f"{time.perf_counter() - t:.0f} s, load {r['load'][0]:.1f}", flush=True)
    report(results)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps({"uptime_end": os.popen("uptime").read().strip(), "results": results}, indent=1))
    print(f"\nwritten {args.out}; uptime {os.popen('uptime').read().strip()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
