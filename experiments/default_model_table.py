"""Markdown table of the closed-loop default-model check (experiments/default_model_check.sh).

``python experiments/default_model_table.py [DIR]`` reads DIR/<scenario>_<model>/metrics.json
(default: trained_models/eval/default_model) and prints one row per run.
"""

import json
import sys
from pathlib import Path

SCENARIOS = ("small", "large20", "realleader20")
MODELS = ("none", "AdapKoopnet-K", "AdapKoopnet-K2", "AdapKoopnet-KD", "AdapKoopnet-K2D")
KINDS = ("standstill_clip", "accel_cap", "braking_cap", "gap_cap", "emergency", "nonfinite_commands")


def row(sc: str, m: str, d: dict) -> str:
    ms = d.get("controller_ms") or {}
    kinds = ", ".join(f"{k} {d[f'safety_{k}']}" for k in KINDS if d.get(f"safety_{k}")) or "-"
    tot, enc = ms.get("total", {}).get("median", 0.0), ms.get("encode", {}).get("median", 0.0)
    return (
        f"| {sc} | {m} | {d['v_std']:.3f} | {d['h_std']:.3f} | {d.get('safety_interventions', 0)} | {kinds} | "
        f"{d.get('solver_failures', 0)} / {d.get('solver_failed_steps', 0)} | {d.get('stalls', 0)} | "
        f"{tot:.2f} | {enc:.2f} | {d['min_gap']:.1f} | {d['mean_speed']:.2f} | {d.get('collisions', 0)} | "
        f"{d.get('wall_s', 0):.0f} |"
    )


def main() -> None:
    root = Path(sys.argv[1] if len(sys.argv) > 1 else "trained_models/eval/default_model")
    print(
        "| scenario | model | v_std (m/s) | h_std (m) | safety interventions | by kind | solver failures / "
        "failed steps | stalls | controller ms median (total) | encode ms median | min gap (m) | "
        "mean speed (m/s) | collisions | wall s |"
    )
    print("|" + "---|" * 14)
    for sc in SCENARIOS:
        for m in MODELS:
            p = root / f"{sc}_{m}" / "metrics.json"
            if p.exists():
                print(row(sc, m, json.loads(p.read_text())))


if __name__ == "__main__":
    main()
