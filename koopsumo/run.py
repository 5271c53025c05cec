"""``python -m koopsumo.run scenario.yaml [--out DIR] [--set key=value ...] [--gui]``

Runs one SUMO co-simulation and writes trajectories (CSV, Parquet), SUMO's FCD XML,
metrics.json, timings.csv, scenario.resolved.yaml, a .sumocfg and plots into one folder.

Exit status: 0 complete; 1 ended early (outputs marked ``partial``); 2 bad input (one
line on stderr, nothing written; this includes an output folder that may not be used:
not empty and not an earlier run, a file, an earlier run without ``--overwrite``);
128 + the signal's number when a signal ended the run (130 SIGINT, 143 SIGTERM;
outputs marked ``partial``, or nothing written when it came before the first step).
"""

from __future__ import annotations

import os

# One BLAS / OpenMP thread per process, unless the user chose otherwise: the per-step
# encoder and QP are small, extra threads only contend (measured: 8 ms vs 594 ms encode
# under load), and sweeps run one process per core. Set before numpy / torch import.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import signal
import sys
from pathlib import Path

from koopsumo.errors import KoopsumoError


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m koopsumo.run", description=__doc__.splitlines()[0])
    p.add_argument("scenario", help="scenario YAML file")
    p.add_argument("--out", help="output folder (default: outputs.dir or results/<name>)")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario key, e.g. --set controller.type=none --set duration=60",
    )
    p.add_argument(
        "--overwrite",
        action="store_true",
        help="replace an earlier koopsumo run in the output folder (never any other folder)",
    )
    p.add_argument("--gui", action="store_true", help="run live in sumo-gui (needs a display)")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no summary")
    return p


def _num(x: object, fmt: str) -> str:
    return format(x, fmt) if isinstance(x, (int, float)) else "n/a"


def summary_line(m: dict) -> str:
    ctrl = m.get("controller_ms", {}).get("total", {})
    kinds = ", ".join(
        f"{k} {m[f'safety_{k}']}"
        for k in ("gap_cap", "braking_cap", "speed_cap", "emergency", "standstill_clip")
        if m.get(f"safety_{k}")
    )
    return (
        f"v_std {_num(m.get('v_std'), '.3f')} m/s | h_std {_num(m.get('h_std'), '.3f')} m | "
        f"collisions {m['collisions']} | "
        f"safety interventions {m['safety_interventions']}{f' ({kinds})' if kinds else ''} | "
        f"{'STALLS ' + str(m['stalls']) + ' | ' if m.get('stalls') else ''}"
        f"solver failures {m.get('solver_failures', 0)} | "
        f"controller {ctrl.get('median', 0):.2f} ms median, {ctrl.get('p99', 0):.2f} ms p99 | "
        f"wall {m['wall_s']:.1f} s | real-time factor {_num(m.get('real_time_factor'), '.0f')}x"
    )


def _warn(m: dict) -> None:
    for w in m.get("warnings") or []:
        print(f"warning: {w}", file=sys.stderr)
    if m.get("controller_errors") or m.get("nonfinite_observations") or m.get("nonfinite_commands"):
        print(
            f"warning: controller faults handled by the fallback: {m.get('controller_errors', 0)} errors, "
            f"{m.get('nonfinite_observations', 0)} non-finite observations, "
            f"{m.get('nonfinite_commands', 0)} non-finite commands (first: {m.get('controller_first_error')})",
            file=sys.stderr,
        )
    if m.get("unknown_command_ids"):
        print(
            f"warning: the controller sent {m['unknown_command_ids']} command(s) for vehicles that are not there; "
            "they were ignored",
            file=sys.stderr,
        )
    if m.get("stalls"):
        print(
            f"warning: {m['stalls']} stall(s): a controlled vehicle stood still for {m.get('stall_time_s', 0):.1f} s "
            "in all while its leader drove away; the controller failed this run",
            file=sys.stderr,
        )


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    from koopsumo.config import load_scenario
    from koopsumo.runtime import run_scenario
    from koopsumo.runtime.signals import RunInterrupted, exit_status

    try:
        sc = load_scenario(args.scenario, args.overrides)
        if args.gui and not os.environ.get("DISPLAY"):
            raise KoopsumoError(
                "--gui: no display (DISPLAY is unset); allowed: run without --gui, "
                "then open the run's run.sumocfg in sumo-gui"
            )
        m = run_scenario(
            sc,
            Path(args.out) if args.out else None,
            progress=None if not args.quiet else False,
            gui=args.gui,
            overwrite=args.overwrite,
        )
    except KoopsumoError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except RunInterrupted as exc:
        print(f"error: {exc} before the first step; nothing written", file=sys.stderr)
        return exit_status(exc.signum)
    if not args.quiet:
        print(f"{sc.name}: {summary_line(m)}")
        print(f"outputs: {m['out_dir']}")
    _warn(m)
    if m.get("partial"):
        print(f"warning: run ended early ({m.get('error')}); outputs are marked partial", file=sys.stderr)
    if m.get("interrupted_by"):
        return exit_status(signal.Signals[m["interrupted_by"]])
    return 1 if m.get("partial") else 0


if __name__ == "__main__":
    sys.exit(main())
