"""Small system (paper 6.2), one fixed seed: every controller side by side.

    python experiments/small_comparison.py [--duration 180] [--out results/small_comparison]

Writes ``table.md`` / ``table.csv`` (v_std, h_std, max |a|, min gap, controller time per
step median / p99) and one evolution plot per controller (the runner's own plots, as
in paper Figs. 9-10). The README's comparison table is this script's ``table.md``.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

from koopsumo.metric_registry import metric

ROOT = Path(__file__).resolve().parents[1]
CASES = [
    ("none", "none", {}),
    ("basic_mpc", "basic_mpc", {}),
    ("lti_mpc", "lti_mpc", {}),
    ("deep_lcc", "deep_lcc", {}),
    ("adapkooppc (AdapKoopnet)", "adapkooppc", {"model": "trained_models/AdapKoopnet"}),
    ("adapkooppc (AdapKoopnet-SI)", "adapkooppc", {"model": "trained_models/AdapKoopnet-SI"}),
    ("adapkooppc (AdapKoopnet-K)", "adapkooppc", {"model": "trained_models/AdapKoopnet-K"}),
    ("adapkooppc (linearised IDM, oracle)", "adapkooppc", {"model": "linear_idm"}),
]
PAPER_MS = {"lti_mpc": "4", "deep_lcc": "326", "adapkooppc": "9"}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=180.0)
    ap.add_argument("--out", default=str(ROOT / "results" / "small_comparison"))
    ap.add_argument("--only", nargs="*", help="labels to (re)run; others are read if present")
    args = ap.parse_args()
    out = Path(args.out)
    rows = []
    for label, ctrl, params in CASES:
        folder = out / label.replace(" ", "_").replace("(", "").replace(")", "").replace(",", "")
        if not (folder / "metrics.json").is_file() or (args.only and label.split(" ")[0] in args.only):
            cmd = [
                sys.executable,
                "-m",
                "koopsumo.run",
                str(ROOT / "sumo_scenarios" / "small.yaml"),
                "--out",
                str(folder),
                "--overwrite",
                "--quiet",
                "--set",
                f"duration={args.duration}",
                "--set",
                f"controller.type={ctrl}",
            ]
            cmd += [a for k, v in params.items() for a in ("--set", f"controller.params.{k}={v}")]
            print(label, flush=True)
            subprocess.run(cmd, cwd=ROOT, check=True)
        m = json.loads((folder / "metrics.json").read_text())
        ms = m["controller_ms"]["total"]
        rows.append(
            {
                "controller": label,
                **{metric(k).axis_label: round(m[k], 3) for k in ("v_std", "h_std", "max_abs_accel", "min_gap")},
                metric("collisions").label: m["collisions"],
                metric("solver_failures").label: m.get("solver_failures", 0),
                "median / p99 ms per step": f"{ms['median']:.2f} / {ms['p99']:.2f}",
                "paper ms (Table 4)": PAPER_MS.get(ctrl, "—"),
            }
        )
    df = pd.DataFrame(rows)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "table.csv", index=False)
    md = df.to_markdown(index=False) if _has_tabulate() else _markdown(df)
    (out / "table.md").write_text(md + "\n")
    print(md)
    return 0


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
    except ImportError:
        return False
    return True


def _markdown(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(str(v) for v in r) + " |" for r in df.itertuples(index=False)]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
