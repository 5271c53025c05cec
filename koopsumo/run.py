"""``python -m koopsumo.run scenario.yaml [--out DIR] [--set key=value ...] [--gui]``

Runs one SUMO co-simulation and writes trajectories (CSV, Parquet), SUMO's FCD XML,
metrics.json, timings.csv, scenario.resolved.yaml, a .sumocfg and plots into one folder.
Bad input: one line on stderr, exit status 2, nothing written.
"""
from __future__ import annotations

import os

# One BLAS / OpenMP thread per process, unless the user chose otherwise: the per-step
# encoder and QP are small, extra threads only contend (measured: 8 ms vs 594 ms encode
# under load), and sweeps run one process per core. Set before numpy / torch import.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import sys
from pathlib import Path

from koopsumo.errors import KoopsumoError


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m koopsumo.run", description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--out", help="output folder (default: outputs.dir or results/<name>)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set controller.type=none --set duration=60")
    p.add_argument("--gui", action="store_true", help="run live in sumo-gui (needs a display)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    return p


def summary_line(m: dict) -> str:
    ctrl = m.get("controller_ms", {}).get("total", {})
    rtf = m.get("real_time_factor")
    kinds = ", ".join(f"{k} {m[f'safety_{k}']}" for k in ("gap_cap", "braking_cap", "emergency", "standstill_clip")
                      if m.get(f"safety_{k}"))
    return (f"v_std {m['v_std']:.3f} m/s | h_std {m['h_std']:.3f} m | collisions {m['collisions']} | "
            f"safety interventions {m['safety_interventions']}{f' ({kinds})' if kinds else ''} | "
            f"{'STALLS ' + str(m['stalls']) + ' | ' if m.get('stalls') else ''}"
            f"solver failures {m.get('solver_failures', 0)} | "
            f"controller {ctrl.get('median', 0):.2f} ms median, {ctrl.get('p99', 0):.2f} ms p99 | "
            f"wall {m['wall_s']:.1f} s | real-time factor {rtf:.0f}x")


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from koopsumo.config import load_scenario
    from koopsumo.runner import run_scenario

    try:
        sc = load_scenario(args.scenario, args.overrides)
        if args.gui:
            import os

            if not os.environ.get("DISPLAY"):
                raise KoopsumoError("--gui: no display (DISPLAY is unset); allowed: run without --gui, "
                                    "then open the run's run.sumocfg in sumo-gui")
        m = run_scenario(sc, Path(args.out) if args.out else None, progress=None if not args.quiet else False,
                         gui=args.gui)
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.quiet:
        print(f"{sc.name}: {summary_line(m)}")
        print(f"outputs: {m['out_dir']}")
    for w in m.get("warnings") or []:
        print(f"warning: {w}", file=sys.stderr)
    if m.get("controller_errors") or m.get("nonfinite_observations") or m.get("nonfinite_commands"):
        print(f"warning: controller faults handled by the fallback: {m.get('controller_errors', 0)} errors, "
              f"{m.get('nonfinite_observations', 0)} non-finite observations, "
              f"{m.get('nonfinite_commands', 0)} non-finite commands (first: {m.get('controller_first_error')})",
              file=sys.stderr)
    if m.get("stalls"):
        print(f"warning: {m['stalls']} stall(s): a controlled vehicle stood still for {m.get('stall_time_s', 0):.1f} s "
              "in all while its leader drove away; the controller failed this run", file=sys.stderr)
    if m.get("partial"):
        print(f"warning: run ended early ({m.get('error')}); outputs are marked partial", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
