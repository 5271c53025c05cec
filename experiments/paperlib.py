"""Shared pieces of the paper-experiment scripts (``experiments/*.py``).

Every experiment runs one sweep of ``sumo_scenarios/sweeps/<name>.yaml`` through
:func:`koopsumo.sweep.run_sweep`, with all run folders in one shared cache
(``<root>/runs``, default ``results/experiments/runs``: a scenario that two
experiments need runs once), then writes its figure(s), ``table.csv`` and ``table.md``
under ``<root>/<experiment>/``. Tables show the spread over seeds (mean, std, min,
max, n), never the mean alone. Figures and tables are computed from the runs' files;
no number is written by hand.

Common options: ``--quick`` (30 s simulated, seed 1 only: a smoke test),
``--seeds``, ``--duration``, ``--workers``, ``--engine``/``--scheduler``, ``--model``
(AdapKoopPC's trained model folder), ``--root``, ``--plot-only`` (redraw from the
existing sweep table).
"""

from __future__ import annotations

import argparse
import copy
import shlex
import sys
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import LineCollection

from koopsumo.metric_registry import keys
from koopsumo.sweep import run_sweep
from koopsumo.sweeps.spec import expand_sweep, load_sweep_file

ROOT = Path(__file__).resolve().parents[1]
SWEEPS = ROOT / "sumo_scenarios" / "sweeps"
QUICK_DURATION = 30.0
#: metrics summarised with their spread over seeds
MAIN_METRICS = keys(
    "v_std",
    "h_std",
    "max_abs_accel",
    "min_gap",
    "collisions",
    "safety_interventions",
    "solver_failures",
    "ctrl_total_mean_ms",
    "ctrl_total_median_ms",
    "ctrl_total_p99_ms",
    "wall_s",
)


def parser(doc: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        description=doc.splitlines()[0], epilog=doc, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--quick", action="store_true", help=f"smoke test: {QUICK_DURATION:g} s simulated, seed 1 only")
    p.add_argument("--seeds", type=int, nargs="+", help="seeds (default: the sweep YAML's; --quick: 1)")
    p.add_argument("--duration", type=float, help="simulated time per run [s] (default 180; --quick 30)")
    p.add_argument("--workers", type=int, help="parallel runs (default: CPU cores)")
    p.add_argument("--engine", choices=["local", "dask"], default="local")
    p.add_argument("--scheduler", help="Dask scheduler address (with --engine dask)")
    p.add_argument("--model", help="AdapKoopPC model folder (default: the controller's, trained_models/adapkoopnet)")
    p.add_argument(
        "--controller",
        default="adapkooppc",
        help="controller to run where the paper runs AdapKoopPC (e.g. lti_mpc for a baseline at scale)",
    )
    p.add_argument(
        "--controllers", nargs="+", help="keep only the cases of these controllers (default: all registered)"
    )
    p.add_argument(
        "--root",
        type=Path,
        default=ROOT / "results" / "experiments",
        help="results root: <root>/<experiment>/ and the shared run cache <root>/runs",
    )
    p.add_argument("--plot-only", action="store_true", help="only redraw figures/tables from the sweep table")
    p.add_argument(
        "--rerun",
        action="store_true",
        help="run every point again, even if cached (e.g. to time all controllers under one load)",
    )
    return p


def available_controllers() -> set[str]:
    from koopsumo.control.base import available

    return set(available())


def prepare(
    name: str,
    args: argparse.Namespace,
    extra_set: dict[str, Any] | None = None,
    grid: dict[str, list[Any]] | None = None,
) -> tuple[dict[str, Any], Path, list[str]]:
    """The sweep mapping of ``sumo_scenarios/sweeps/<name>.yaml`` adjusted by the options.

    Cases whose controller is not registered are dropped (named in the returned notes).
    """
    raw, folder = load_sweep_file(SWEEPS / f"{name}.yaml")
    notes: list[str] = []
    fixed = dict(raw.get("set") or {})
    fixed.update(extra_set or {})
    duration = args.duration or (QUICK_DURATION if args.quick else None)
    if duration:
        fixed["duration"] = duration
    raw["set"] = fixed
    raw["grid"] = dict(raw.get("grid") or {})
    raw["grid"].update(grid or {})
    if args.seeds or args.quick:
        raw["grid"]["seed"] = list(args.seeds or [1])
    if args.controller != "adapkooppc":
        _swap_controller(fixed, raw.get("cases") or [], args.controller, notes)
    have = available_controllers()
    cases = []
    for case in raw.get("cases") or []:
        ctype = case.get("controller.type", fixed.get("controller.type", "none"))
        if ctype not in have:
            notes.append(
                f"controller {ctype!r} is not available in this checkout (registered: "
                f"{', '.join(sorted(have))}); its runs were skipped"
            )
            continue
        if args.controllers and ctype not in args.controllers:
            notes.append(f"controller {ctype!r} left out (--controllers {' '.join(args.controllers)})")
            continue
        cases.append(case)
    if raw.get("cases"):
        raw["cases"] = cases
    if args.model:
        if fixed.get("controller.type") == "adapkooppc":
            fixed["controller.params.model"] = args.model
        for case in raw.get("cases") or []:
            if case.get("controller.type") == "adapkooppc":
                case["controller.params.model"] = args.model
    return raw, folder, notes


def _swap_controller(fixed: dict[str, Any], cases: list[dict[str, Any]], name: str, notes: list[str]) -> None:
    """Replace controller type adapkooppc by ``name`` in the fixed keys and every case."""
    for mapping in [fixed, *cases]:
        if mapping.get("controller.type") == "adapkooppc":
            mapping["controller.type"] = name
    notes.append(f"controller: {name} where the paper runs AdapKoopPC (--controller {name})")


def run(exp: str, raw: dict[str, Any], folder: Path, args: argparse.Namespace) -> pd.DataFrame:
    """Run (or, with --plot-only, read) the sweep of experiment ``exp``; its table."""
    out = Path(args.root) / exp / "sweep"
    if args.plot_only:
        return pd.read_csv(out / "results.csv")
    sweep = expand_sweep(
        copy.deepcopy(raw),
        folder,
        out=str(out),
        runs_dir=str(Path(args.root) / "runs"),
        workers=args.workers,
        engine=args.engine,
        scheduler=args.scheduler,
    )
    t0 = time.perf_counter()
    df = run_sweep(sweep, rerun=args.rerun)
    print(
        f"{exp}: {len(df)} runs in {time.perf_counter() - t0:.0f} s "
        f"({(df['status'] == 'failed').sum()} failed, {(df['status'] == 'cached').sum()} cached)"
    )
    return df


def exp_dir(exp: str, args: argparse.Namespace) -> Path:
    d = Path(args.root) / exp
    d.mkdir(parents=True, exist_ok=True)
    return d


def spread(df: pd.DataFrame, by: list[str], metrics: Iterable[str] = MAIN_METRICS) -> pd.DataFrame:
    """Mean, std, min, max and n over the finished runs of each group (one row per group)."""
    ok = df[df["status"].isin(["ok", "cached"])]
    cols = [m for m in metrics if m in ok.columns]
    agg = ok.groupby(by, sort=False)[cols].agg(["mean", "std", "min", "max"])
    agg.columns = [f"{m}_{s}" for m, s in agg.columns]
    agg["n_runs"] = ok.groupby(by, sort=False).size()
    agg["n_failed"] = (
        df[df["status"] == "failed"].groupby(by, sort=False).size().reindex(agg.index).fillna(0).astype(int)
    )
    return agg.reset_index()


def fmt(mean: float, lo: float, hi: float, digits: int = 2) -> str:
    """``mean [min, max]`` (or only the mean when there is one run)."""
    if pd.isna(mean):
        return "n/a"
    if pd.isna(lo) or pd.isna(hi) or abs(hi - lo) < 10 ** -(digits + 1):
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def write_tables(
    d: Path, table: pd.DataFrame, md_rows: list[dict[str, Any]], title: str, notes: list[str], df: pd.DataFrame
) -> None:
    """``table.csv`` (full spread columns) and ``table.md`` (readable, with the command)."""
    table.to_csv(d / "table.csv", index=False)
    lines = [f"# {title}", "", f"Command: `{command_line()}`", ""]
    if md_rows:
        keys = list(md_rows[0])
        lines += ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
        lines += ["| " + " | ".join(str(r[k]) for k in keys) + " |" for r in md_rows]
    lines += ["", "Values: mean over seeds [min, max]; n = finished runs per row."]
    failed = df[df["status"] == "failed"]
    for _, r in failed.iterrows():
        notes = notes + [f"run {r['run_id']} failed: {r['error']}"]
    if notes:
        lines += ["", "Notes:"] + [f"- {n}" for n in notes]
    (d / "table.md").write_text("\n".join(lines) + "\n")
    print((d / "table.md").read_text())


def command_line() -> str:
    return " ".join(shlex.quote(a) for a in [Path(sys.executable).name, *sys.argv])


def trajectories(run_dir: str | Path) -> pd.DataFrame:
    p = Path(run_dir)
    return (
        pd.read_parquet(p / "trajectories.parquet")
        if (p / "trajectories.parquet").is_file()
        else pd.read_csv(p / "trajectories.csv")
    )


def time_space(ax: plt.Axes, traj: pd.DataFrame, vmin: float, vmax: float, title: str) -> LineCollection:
    """Time-space diagram coloured by speed on ``ax`` (CAVs drawn black, thin)."""
    segs, cols = [], []
    for _, g in traj.groupby("id", sort=False):
        pts = np.stack([g["t"].to_numpy(), g["pos"].to_numpy()], axis=1)
        segs.append(np.stack([pts[:-1], pts[1:]], axis=1))
        cols.append(g["speed"].to_numpy()[:-1])
    lc = LineCollection(np.concatenate(segs), cmap="jet_r", linewidths=0.8)
    lc.set_array(np.concatenate(cols))
    lc.set_clim(vmin, vmax)
    ax.add_collection(lc)
    for _, g in traj[traj["role"] == "cav"].groupby("id", sort=False):
        ax.plot(g["t"], g["pos"], color="k", lw=0.4, alpha=0.6)
    ax.autoscale()
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("time [s]")
    return lc


def time_space_panels(runs: list[tuple[str, str]], path: Path, suptitle: str, ncols: int | None = None) -> None:
    """One time-space panel per (title, run folder), a shared speed colour scale."""
    trajs = [(t, trajectories(r)) for t, r in runs]
    if not trajs:
        return
    vmin = min(float(tr["speed"].min()) for _, tr in trajs)
    vmax = max(float(tr["speed"].max()) for _, tr in trajs)
    ncols = ncols or len(trajs)
    nrows = int(np.ceil(len(trajs) / ncols))
    fig, axes = plt.subplots(
        nrows, ncols, figsize=(4.2 * ncols, 3.6 * nrows), squeeze=False, sharey=True, layout="constrained"
    )
    lc = None
    for ax, (title, tr) in zip(axes.flat, trajs, strict=False):
        lc = time_space(ax, tr, vmin, vmax, title)
    for ax in list(axes.flat)[len(trajs) :]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("position [m]")
    fig.colorbar(lc, ax=axes, label="speed [m/s]", shrink=0.9)
    fig.suptitle(suptitle, fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def errorbar_plot(ax: plt.Axes, x: np.ndarray, agg: pd.DataFrame, metric: str, label: str, **kw: Any) -> None:
    """Mean with min-max error bars of ``metric`` from a :func:`spread` table."""
    m, lo, hi = (
        agg[f"{metric}_mean"].to_numpy(float),
        agg[f"{metric}_min"].to_numpy(float),
        agg[f"{metric}_max"].to_numpy(float),
    )
    ax.errorbar(x, m, yerr=[m - lo, hi - m], capsize=3, marker="o", label=label, **kw)


def per_vehicle_std(df: pd.DataFrame) -> dict[str, list[np.ndarray]]:
    """Per-vehicle speed std along the platoon (head first) of each finished run, by run_id."""
    import json

    out: dict[str, list[np.ndarray]] = {}
    for _, r in df[df["status"].isin(["ok", "cached"])].iterrows():
        m = json.loads((Path(r["out_dir"]) / "metrics.json").read_text())
        out[r["run_id"]] = np.asarray(m["v_std_per_vehicle"], float)
    return out


def with_per_vehicle_std(df: pd.DataFrame, t_from: float) -> pd.DataFrame:
    """Add ``v_std_veh`` and ``h_std_veh``: the mean over followers of each vehicle's own
    speed / gap std after ``t_from`` [s]. Unlike the pooled v_std / h_std, these do not
    count the fixed difference between car and truck equilibrium gaps as oscillation."""
    out = df.copy()
    for col in ("v_std_veh", "h_std_veh"):
        out[col] = np.nan
    for i, r in out[out["status"].isin(["ok", "cached"])].iterrows():
        tr = trajectories(r["out_dir"])
        fol = tr[(tr["role"] != "head") & (tr["t"] >= t_from - 1e-9)]
        per = fol.groupby("id")[["speed", "gap"]].std(ddof=0)
        out.loc[i, "v_std_veh"] = float(per["speed"].mean())
        out.loc[i, "h_std_veh"] = float(per["gap"].mean())
    return out


def first_seed_run(df: pd.DataFrame, **match: Any) -> str | None:
    """Run folder of the lowest-seed finished run matching ``column=value`` pairs."""
    ok = df[df["status"].isin(["ok", "cached"])]
    for k, v in match.items():
        ok = ok[ok[k] == v]
    if ok.empty:
        return None
    return str(ok.sort_values("seed")["out_dir"].iloc[0])
