"""Start-up: wall seconds from spawning ``python -m koopsumo.run`` to its first step."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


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
                    f"controller.params.encoder.backend={backend}",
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
                "controller.params.encoder.backend=jit",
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
