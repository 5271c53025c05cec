"""Benchmark: wall time of ``koopsumo evaluate`` over every shipped model (issue 29 item 3).

    python experiments/bench_evaluate.py [--repeats 3] [--src DIR] [--timeout 1800]
        [--out results/bench_evaluate.json] [-- EXTRA EVALUATE ARGS]

Runs ``python -m koopsumo.evaluate --data field:<OpenACC ZalaZONE,AstaZero> --split test
--models-dir trained_models --out <tmp>`` (plus the extra arguments, e.g. ``--online`` on a
version that still has it, or ``--no-plots``) as a fresh process ``--repeats`` times and
reports the median wall time and CPU time (user + system of the process), with the
machine's load average before each run (on a shared machine the wall time varies with
the load; the CPU time much less). ``--src`` is the source tree to import koopsumo from (default: this
checkout), so that an older checkout can be measured with the same script.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REALDATA = ROOT.parent / "shared" / "realdata"


def _data_arg() -> str:
    for base in (REALDATA, ROOT.parents[1] / "shared" / "realdata", Path("/work/shared/realdata")):
        if (base / "openacc_zalazone_human").is_dir():
            return f"field:{base / 'openacc_zalazone_human'},{base / 'openacc_astazero_human'}"
    raise SystemExit("OpenACC data not found (expected ../shared/realdata beside the checkout)")


def run_once(src: Path, extra: list[str], timeout: float) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [
            sys.executable,
            "-m",
            "koopsumo.evaluate",
            "--data",
            _data_arg(),
            "--split",
            "test",
            "--models-dir",
            str(src / "trained_models"),
            "--out",
            str(Path(tmp) / "out"),
            *extra,
        ]
        env = {**os.environ, "PYTHONPATH": str(src)}
        load = os.getloadavg()[0]
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(cmd, env=env, cwd=src, capture_output=True, text=True, timeout=timeout)
            rc, tail = proc.returncode, (proc.stdout + proc.stderr)[-2000:]
        except subprocess.TimeoutExpired:
            rc, tail = None, f"timed out after {timeout:.0f} s"
        wall = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return {"wall_s": round(wall, 2), "cpu_s": round(cpu, 2), "rc": rc, "load_before": round(load, 2), "tail": tail}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    extra: list[str] = []
    if "--" in argv:
        k = argv.index("--")
        argv, extra = argv[:k], argv[k + 1 :]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--src", default=str(ROOT), help="source checkout to measure (default: this one)")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per run before it counts as not finished")
    ap.add_argument("--out", default="results/bench_evaluate.json")
    args = ap.parse_args(argv)
    src = Path(args.src).resolve()
    runs = []
    for i in range(args.repeats):
        r = run_once(src, extra, args.timeout)
        runs.append(r)
        print(
            f"run {i + 1}: {r['wall_s']} s wall, {r['cpu_s']} s CPU (rc {r['rc']}, load {r['load_before']})", flush=True
        )
        if r["rc"] != 0:
            print(r["tail"])
    ok = [r["wall_s"] for r in runs if r["rc"] == 0]
    result = {
        "machine": f"{platform.node()} {platform.processor() or platform.machine()}, {os.cpu_count()} cores",
        "command": f"python -m koopsumo.evaluate --data field:<ZalaZONE>,<AstaZero> --split test "
        f"--models-dir trained_models {' '.join(extra)}",
        "src": str(src),
        "models": sorted(
            p.name
            for p in (src / "trained_models").iterdir()
            if (p / "card.json").is_file() and not p.name.startswith("_")
        ),
        "runs": runs,
        "median_s": statistics.median(ok) if ok else None,
        "median_cpu_s": statistics.median([r["cpu_s"] for r in runs if r["rc"] == 0]) if ok else None,
    }
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))
    print(f"median {result['median_s']} s over {len(ok)} finished runs of {len(runs)}; wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
