"""Run every paper experiment, in order, each as its own process (one command per result).

    python experiments/run_all.py [--quick] [--only table4_timing fig11_penetration ...] [-- extra options]

Extra options after ``--`` go to every experiment (e.g. ``-- --model trained_models/adapkoopnet
--workers 2``). Results: ``results/experiments/<name>/``; runs are cached in
``results/experiments/runs/``, so a second call only redraws (and finishes what a killed
call left). The list, with the paper result each one reproduces:

- ``table4_timing``      Table 4, controller time per step (small system)
- ``fig09_10_small``     Figs. 9-10, speed / gap / acceleration per controller (small system)
- ``fig11_penetration``  Fig. 11, penetration 0/10/20/30 % (50 vehicles)
- ``fig12_communication`` Fig. 12, follower-only communication at 10/20/30 %
- ``fig13_placement``    Fig. 13, placement front/middle/rear/uniform at 10 %
- ``table5_deployment``  Table 5, 0..20 controllers deployed among 20 CAVs
- ``ext_unstable_band``  beyond the paper: penetration sweep, head omega = 0.1 rad/s
- ``ext_real_leader``    beyond the paper: penetration sweep behind the OpenACC leader trace
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
EXPERIMENTS = [
    "table4_timing",
    "fig09_10_small",
    "fig11_penetration",
    "fig12_communication",
    "fig13_placement",
    "table5_deployment",
    "ext_unstable_band",
    "ext_real_leader",
]


def main() -> int:
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1 :] if "--" in argv else []
    argv = argv[: argv.index("--")] if "--" in argv else argv
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="pass --quick to every experiment")
    ap.add_argument("--only", nargs="+", choices=EXPERIMENTS, help="run only these")
    args = ap.parse_args(argv)
    failed = []
    for name in args.only or EXPERIMENTS:
        cmd = [sys.executable, str(HERE / f"{name}.py"), *(["--quick"] if args.quick else []), *extra]
        t0 = time.perf_counter()
        rc = subprocess.run(cmd).returncode
        print(f"== {name}: exit {rc} in {time.perf_counter() - t0:.0f} s", flush=True)
        if rc:
            failed.append(name)
    if failed:
        print(f"failed: {', '.join(failed)}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
