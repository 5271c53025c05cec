"""``python -m koopsumo.report RUN_OR_SWEEP... [--baseline RUN] [--out report.html]``

Writes one self-contained HTML page and its tables as CSV beside it
(``<stem>_headline.csv`` for the runs, ``<stem>_sweep_<name>.csv`` per sweep folder):

- runs: headline table against the baseline run (default: the first), speed-coloured
  time-space diagrams side by side, per-vehicle speed std (along the platoon on the
  generated road), speed and gap over time, edge speed heat maps (own networks);
- sweep folders (with results.csv): mean ± std over seeds per case and CAV share
  against the baseline case (``none``), metric-versus-CAV-share curves with min-max
  bands, and time-space diagrams of one run per case at the largest share.

Each file is new, or replaced with ``--overwrite`` when koopsumo wrote it (its folder's
manifest, :mod:`koopsumo.writes`); a file of the user's of that name is never replaced.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import pandas as pd

from koopsumo.errors import KoopsumoError, exit_on_bad_input
from koopsumo.report.figures import edge_heatmap, evolution, speed_std_along, sweep_curves, time_space
from koopsumo.report.html import esc, headline_html, img, page, sweep_html
from koopsumo.report.load import Run, is_sweep, read_run, read_sweep, sweep_axes
from koopsumo.report.tables import SWEEP_METRICS, headline_table, sweep_table
from koopsumo.writes import check_file, record

#: at most this many runs per figure
MAX_RUNS_PER_FIGURE = 6


def _write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def runs_section(runs: list[Run], baseline: Run, csv_path: Path) -> str:
    tab = headline_table(runs, baseline)
    _write(csv_path, tab.to_csv(index=False, float_format="%.6g"))
    shown = runs[:MAX_RUNS_PER_FIGURE]
    parts = [
        f'<h2>Runs</h2><p class="note">Baseline: <b>{esc(baseline.name)}</b>. Changes in % of the '
        f"baseline (green: better, red: worse); controller time as a difference in ms. Throughput n/a: no "
        f"vehicle left the network. A run marked partial ended early: its numbers cover only the part it "
        f"ran. Table as CSV: {esc(csv_path.name)}. Metric definitions: docs/OUTPUTS.md.</p>",
        headline_html(tab, baseline.name),
        "<h3>Time-space diagrams (colour = speed)</h3>",
        img(time_space(shown), "time-space diagrams"),
    ]
    parts += ["<h3>Speed std per vehicle</h3>", img(speed_std_along(shown), "per-vehicle speed std")]
    parts += ["<h3>Speed and gap over time</h3>", img(evolution(shown[:4]), "speed and gap evolution")]
    heat = [(r, edge_heatmap(r)) for r in shown if r.own_network]
    if any(h is not None for _, h in heat):
        parts.append("<h3>Edge speed heat maps</h3>")
        parts += [img(h, f"edge speeds {r.name}") for r, h in heat if h is not None]
    return "\n".join(parts)


def _resolve_run_dir(sweep_dir: Path, out_dir: str) -> Path | None:
    p = Path(out_dir)
    for cand in (p, sweep_dir / "runs" / p.name, sweep_dir.parent / p):
        if (cand / "metrics.json").is_file():
            return cand
    return None


def _example_runs(sweep_dir: Path, df: pd.DataFrame, share: str | None, group: str) -> list[Run]:
    """One run per group at its largest share (lowest seed)."""
    runs = []
    for _, g in df.groupby(group, sort=False):
        if share is not None:
            g = g[pd.to_numeric(g[share], errors="coerce") == pd.to_numeric(g[share], errors="coerce").max()]
        g = g.sort_values("seed") if "seed" in g else g
        if "out_dir" in g and len(g):
            d = _resolve_run_dir(sweep_dir, str(g["out_dir"].iloc[0]))
            if d is not None:
                runs.append(read_run(d))
    return runs[:MAX_RUNS_PER_FIGURE]


def sweep_section(sweep_dir: Path, csv_path: Path) -> str:
    df = read_sweep(sweep_dir)
    name = sweep_dir.name
    if not len(df):
        return f'<h2>Sweep {esc(name)}</h2><p class="note">No finished runs in results.csv.</p>'
    share, group = sweep_axes(df)
    tab = sweep_table(df, share, group)
    _write(csv_path, tab.to_csv(index=False, float_format="%.6g"))
    keys = [group] + ([share] if share else [])
    parts = [
        f'<h2>Sweep {esc(name)}</h2><p class="note">{len(df)} finished runs; mean ± std over the runs '
        f"of each {esc(group)}{' and ' + esc(share) if share else ''} (seeds); below it, the change against "
        f"the baseline case <b>none</b> where present (paired: each run against the baseline run of its own "
        f"seed; mean ± std over the seeds). Table as CSV: {esc(csv_path.name)}.</p>",
        sweep_html(tab, keys, list(SWEEP_METRICS)),
    ]
    if share is not None:
        parts += [
            "<h3>Metrics against CAV share (mean, band: min-max over seeds)</h3>",
            img(sweep_curves(df, share, group, list(SWEEP_METRICS)), f"sweep {name} curves"),
        ]
    else:
        parts.append('<p class="note">No CAV-share column (vehicles.penetration, sumo.cav.share): no curves.</p>')
    ex = _example_runs(sweep_dir, df, share, group)
    if ex:
        parts += [
            "<h3>Time-space diagrams, one run per case at its largest CAV share</h3>",
            img(time_space(ex), f"sweep {name} time-space"),
        ]
        heat = [(r, edge_heatmap(r)) for r in ex if r.own_network]
        parts += [img(h, f"edge speeds {r.name}") for r, h in heat if h is not None]
    return "\n".join(parts)


def output_files(inputs: list[Path], out: Path) -> list[Path]:
    """The files a report writes: the page and its CSV tables beside it."""
    sweeps = [p for p in inputs if is_sweep(p)]
    files = [out]
    if len(sweeps) < len(inputs):
        files.append(out.with_name(f"{out.stem}_headline.csv"))
    files += [out.with_name(f"{out.stem}_sweep_{Path(s).name}.csv") for s in sweeps]
    return files


def build(inputs: list[Path], out: Path, baseline: Path | None = None, overwrite: bool = False) -> Path:
    """Write the report for ``inputs`` (run and/or sweep folders) to ``out``; each file
    new, or koopsumo's with ``overwrite`` (:mod:`koopsumo.writes`)."""
    for p in inputs + ([baseline] if baseline else []):
        if not Path(p).is_dir():
            raise KoopsumoError(f"{p}: no such folder; allowed: run folders or sweep folders (with results.csv)")
    for f in output_files(inputs, out):
        check_file(f, overwrite, "report --out" if f == out else "report table")
    if out.suffix.lower() not in (".html", ".htm"):
        raise KoopsumoError(f"--out {str(out)!r}: allowed: an .html file name, e.g. report.html")
    sweeps = [p for p in inputs if is_sweep(p)]
    run_dirs = [p for p in inputs if not is_sweep(p)]
    runs = [read_run(p) for p in run_dirs]
    _unique_names(runs)
    base = None
    if baseline is not None:
        base = next((r for r in runs if r.path.resolve() == Path(baseline).resolve()), None) or read_run(baseline)
        if base not in runs:
            runs.insert(0, base)
            _unique_names(runs)
    elif runs:
        base = runs[0]
    out.parent.mkdir(parents=True, exist_ok=True)
    sections = []
    if runs:
        assert base is not None  # set above whenever there are runs
        sections.append(runs_section(runs, base, out.with_name(f"{out.stem}_headline.csv")))
    for s in sweeps:
        sections.append(sweep_section(Path(s), out.with_name(f"{out.stem}_sweep_{Path(s).name}.csv")))
    names = ", ".join(Path(p).name for p in inputs)
    _write(out, page(f"koopsumo report: {names}", sections))
    record(out.parent, [f for f in output_files(inputs, out) if f.is_file()])
    return out


def _unique_names(runs: list[Run]) -> None:
    """Two run folders of one name (a/run, b/run) get their parent in front, so the
    table's columns, and its baseline column, stay apart."""
    names = [r.name for r in runs]
    for r in runs:
        if names.count(r.name) > 1:
            r.name = f"{r.path.parent.name}/{r.path.name}"


@exit_on_bad_input
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.report", description=__doc__.split("\n\n")[0])
    ap.add_argument("inputs", nargs="+", type=Path, metavar="RUN", help="run folder(s) and/or sweep folder(s)")
    ap.add_argument("--baseline", type=Path, default=None, help="run folder to compare against (default: the first)")
    ap.add_argument("--out", type=Path, default=Path("report.html"), help="HTML file to write (default report.html)")
    ap.add_argument("--overwrite", action="store_true", help="replace koopsumo's earlier report (never other files)")
    args = ap.parse_args(argv)
    out = build(list(args.inputs), args.out, args.baseline, args.overwrite)
    print(f"report: {out}")
    return 0
