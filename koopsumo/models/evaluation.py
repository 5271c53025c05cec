"""Prediction evaluation in the layout of paper Table 2, on one common set of windows.

Every model is evaluated on the SAME windows (P = 31, F = 15, extended to the longest
horizon asked for, :func:`koopsumo.data.windows.extend_future`): the test split of a
data source (by group, :mod:`koopsumo.data.groups`: a pair's pieces and pairs that
share a vehicle stay in one split; same seed and path as training), or all windows.
Reference rows need no network: constant speed, an IDM calibrated by least squares on
the 15-step rollout of the TRAINING split of the same source, and optionally an IDM
calibrated on another data set's training split (the transfer row, ``calibrate_on``).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo import DT
from koopsumo.data.sources import load_events
from koopsumo.data.splits import windows_by_split
from koopsumo.data.windows import Normalizer, Windows, cap_windows, extend_future
from koopsumo.errors import DataError
from koopsumo.models.export import load_torch_model, portable_paths, project_root
from koopsumo.models.horizon import DEFAULT_HORIZONS, check_reach, eval_horizon, horizon_steps
from koopsumo.models.metrics import horizon_label, predict_physical, rmse_per_step, table_row, true_future
from koopsumo.models.reference import calibrate_idm_cached, constant_speed, idm_rollout

#: what the avg columns are (printed under the table and stored in eval.json)
AVG_NOTE = (
    "avg = RMSE pooled over all 15 prediction steps (0.12 ... 1.8 s): sqrt of the mean over "
    "steps and windows of the squared error"
)
REACH_NOTE = "a column past 1.8 s counts the windows whose piece is measured that far ahead (eval.json: horizons)"
IN_SAMPLE_NOTE = (
    "split=all: the models' and the IDM's training split are part of the evaluated windows "
    "(in-sample advantage for any model trained or calibrated on these data)"
)

#: row order of paper Table 2
PAPER_ORDER = ("MLP", "LSTM", "Koopnet", "N-AdapKoopnet", "N-Koopnet", "S-AdapKoopnet", "AdapKoopnet")


def find_models(models_dir: str | Path) -> list[Path]:
    """Model folders (with card.json) under ``models_dir``; names starting with '_' skipped."""
    d = Path(models_dir)
    if not d.is_dir():
        raise DataError(f"models folder {d} not found")
    found = [p for p in sorted(d.iterdir()) if (p / "card.json").is_file() and not p.name.startswith("_")]
    order = {n: i for i, n in enumerate(PAPER_ORDER)}
    return sorted(found, key=lambda p: (order.get(p.name, len(order)), p.name))


def check_eval_args(
    split: str, split_seed: int, stride: int, max_windows: int | None, calib_windows: int, max_events: int | None = None
) -> None:
    """Reject impossible settings with one line naming the value and what is allowed."""
    if max_events is not None and (not isinstance(max_events, (int, np.integer)) or max_events < 1):
        raise DataError(f"--max-events {max_events}; allowed: an integer >= 1 (leave it out for all pieces)")
    if split not in ("test", "val", "all"):
        raise DataError(f"split {split!r}; allowed: test, val, all")
    for name, val, lo in (("stride", stride, 1), ("calib-windows", calib_windows, 1), ("split-seed", split_seed, 0)):
        if not isinstance(val, (int, np.integer)) or val < lo:
            raise DataError(f"--{name} {val}; allowed: an integer >= {lo}")
    if max_windows is not None and (not isinstance(max_windows, (int, np.integer)) or max_windows < 1):
        raise DataError(f"--max-windows {max_windows}; allowed: an integer >= 1 (leave it out for all windows)")


def eval_windows(
    data_type: str,
    path: str | list[str],
    split: str,
    split_seed: int,
    stride: int,
    max_windows: int | None,
    seed: int = 0,
    max_events: int | None = None,
) -> tuple[Windows, Windows, dict, pd.DataFrame]:
    """(evaluation windows, training-split windows for IDM calibration, report, events)."""
    events = load_events(data_type, path)
    w, parts, report = windows_by_split(events, split_seed, stride)
    if len(w) == 0:
        raise DataError(f"data {path}: no piece long enough for a window of {report['min_steps']} steps")
    ev = w if split == "all" else parts[split]
    if len(ev) == 0:
        raise DataError(
            f"data {path}: the {split} split has no windows ({report['split'][split]['groups']} "
            f"groups); use --split all or more data"
        )
    n_pieces = len(np.unique(ev.event))
    if max_events is not None and n_pieces > max_events:  # a seeded subset of whole pieces
        keep = np.random.default_rng(seed).choice(np.unique(ev.event), size=max_events, replace=False)
        ev = ev.subset(np.flatnonzero(np.isin(ev.event, keep)))
    out = cap_windows(ev, max_windows, seed)
    report["evaluated"] = {
        "split": split,
        "available": len(ev),
        "windows": len(out),
        "max_windows": max_windows,
        "pieces": len(np.unique(ev.event)),
        "pieces_in_split": n_pieces,
        "max_events": max_events,
    }
    return out, parts["train"], report, events


def _model_predictions(
    model_dirs: list[Path], w: Windows, bar: Any
) -> tuple[dict[str, np.ndarray], dict[str, tuple[Any, Normalizer, dict]]]:
    """Each model's physical predictions on ``w``, one batched call per model."""
    preds: dict[str, np.ndarray] = {}
    loaded: dict[str, tuple[Any, Normalizer, dict]] = {}
    for md in model_dirs:
        model, card = load_torch_model(md)
        norm = Normalizer.from_dict(card["normalization"])
        name = str(card.get("name", md.name))
        bar.set_postfix_str(name)
        preds[name] = predict_physical(model, norm, w)
        loaded[name] = (model, norm, card)
        bar.update()
    return preds, loaded


def _reference_rows(
    w: Windows, train: Windows, transfer: tuple[str, Windows] | None, calib_windows: int, seed: int, bar: Any
) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
    """Constant speed, the IDM calibrated on the training split (and the transfer IDM)."""
    preds = {"Constant speed": constant_speed(w)}
    bar.set_postfix_str("IDM calibration")
    idm_params, idm_report = calibrate_idm_cached(train, max_windows=calib_windows, seed=seed)
    preds["IDM (calibrated)"] = idm_rollout(idm_params, w)
    reports = {"IDM (calibrated)": idm_report}
    bar.update()
    if transfer is not None:
        label, t_windows = transfer
        t_params, reports[label] = calibrate_idm_cached(t_windows, max_windows=calib_windows, seed=seed)
        preds[label] = idm_rollout(t_params, w)
        bar.update()
    return preds, reports


def evaluate(
    model_dirs: list[Path],
    data_type: str,
    path: str | list[str],
    out_dir: str | Path,
    split: str = "test",
    split_seed: int = 0,
    stride: int = 2,
    max_windows: int | None = None,
    calib_windows: int = 4000,
    plots: bool = True,
    seed: int = 0,
    calibrate_on: tuple[str, str | list[str]] | None = None,
    echo: Any = None,
    max_events: int | None = None,
    horizons: tuple[float, ...] | list[float] = DEFAULT_HORIZONS,
    controller_horizon: float | None = None,
    progress: bool = False,
) -> pd.DataFrame:
    """Table 2 for all models + references at each of ``horizons`` [s]; writes table2.csv,
    per_step.csv, eval.json, plots.

    ``calibrate_on`` = (type, path): an extra IDM row calibrated on that data set's
    training split (transfer). ``echo``: called with each report line (e.g. print).
    ``controller_horizon`` [s]: marked in the figures and eval.json (the CLI adds it to
    ``horizons``). ``progress``: a progress bar on stderr.
    """
    from tqdm import tqdm

    check_eval_args(split, split_seed, stride, max_windows, calib_windows, max_events)
    steps = horizon_steps(horizons)
    base, train, report, events = eval_windows(
        data_type, path, split, split_seed, stride, max_windows, seed, max_events
    )
    F = eval_horizon(steps)
    w = base if F == base.F else extend_future(base, events, F)
    reach = check_reach(w, steps)
    transfer = _transfer(calibrate_on, split_seed, stride, seed, report)
    report["horizons"] = {
        horizon_label(k): {"steps": k, "seconds": round(k * DT, 6), "windows": n} for k, n in reach.items()
    }
    _echo_report(report, split, echo)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    true = true_future(w)
    total = len(model_dirs) + 1 + (transfer is not None)
    with tqdm(total=total, desc="evaluate", unit="row", disable=not progress, leave=False) as bar:
        preds, loaded = _model_predictions(model_dirs, w, bar)
        refs, reports = _reference_rows(w, train, transfer, calib_windows, seed, bar)
    preds.update(refs)
    table, per_step = _write_tables(preds, true, steps, out)
    data = {"type": data_type, "path": path, "split": split, "split_seed": split_seed, "stride": stride}
    _write_meta(out, data, w, train, report, controller_horizon, reports, loaded, table)
    if plots:
        _plots(preds, true, per_step, loaded, w, out, data_type, steps, controller_horizon)
    return table


def _transfer(
    calibrate_on: tuple[str, str | list[str]] | None, split_seed: int, stride: int, seed: int, report: dict
) -> tuple[str, Windows] | None:
    """The transfer row's label and windows (all of the other data set's training split), noted in ``report``."""
    if calibrate_on is None:
        return None
    _, t_windows, t_report, _ = eval_windows(calibrate_on[0], calibrate_on[1], "all", split_seed, stride, None, seed)
    report["calibrate_on"] = {
        "type": calibrate_on[0],
        "path": calibrate_on[1],
        "train_windows": len(t_windows),
        "split": t_report["split"],
    }
    return (f"IDM (calibrated on {_label(calibrate_on[1])})", t_windows)


def _write_meta(
    out: Path,
    data: dict[str, Any],
    w: Windows,
    train: Windows,
    report: dict,
    controller_horizon: float | None,
    reports: dict[str, dict],
    loaded: dict[str, tuple[Any, Normalizer, dict]],
    table: pd.DataFrame,
) -> None:
    """eval.json: the data (``data`` plus window counts), report, IDM fits, models and table."""
    meta = {
        "data": {
            **data,
            "windows": len(w),
            "events": len(np.unique(w.event)),
            "train_windows_for_idm": len(train),
        },
        "report": report,
        "columns": {"avg": AVG_NOTE, "horizons": REACH_NOTE},
        "controller_horizon_s": controller_horizon,
        "idm": reports,
        "models": {k: {"variant": v[2].get("variant"), "training_data": _data_path(v[2])} for k, v in loaded.items()},
        "table": table.reset_index().to_dict(orient="records"),
    }
    if data["split"] == "all":
        meta["note"] = IN_SAMPLE_NOTE
    meta = portable_paths(meta, project_root(out))  # no machine path in a file that may be shipped
    (out / "eval.json").write_text(json.dumps(meta, indent=2, default=str))


def _write_tables(
    preds: dict[str, np.ndarray], true: np.ndarray, steps: tuple[int, ...], out: Path
) -> tuple[pd.DataFrame, pd.DataFrame]:
    rows = [{"model": k, **table_row(p, true, steps)} for k, p in preds.items()]
    table = pd.DataFrame(rows).set_index("model")
    per_step = pd.DataFrame({f"{k}:{q}": r for k, p in preds.items() for q, r in rmse_per_step(p, true).items()})
    per_step.index = pd.Index(np.arange(1, true.shape[1] + 1), name="step")
    table.to_csv(out / "table2.csv", float_format="%.4f")
    per_step.to_csv(out / "per_step.csv", float_format="%.5f")
    return table, per_step


def _echo_report(report: dict, split: str, echo: Any) -> None:
    from koopsumo.data.splits import report_lines

    if echo is None:
        return
    for line in report_lines(report):
        echo(line)
    if "calibrate_on" in report:
        c = report["calibrate_on"]
        echo(f"transfer IDM: calibrated on all {c['train_windows']} training-split windows of {c['path']}")
    if "horizons" in report:
        echo("horizons: " + ", ".join(f"{k} ({v['windows']} windows)" for k, v in report["horizons"].items()))
    if split == "all":
        echo("warning: " + IN_SAMPLE_NOTE)


def _label(path: str | list[str]) -> str:
    first = path[0] if isinstance(path, list) else str(path).split(",")[0]
    return Path(first).stem or str(first)


def _plots(
    preds: dict,
    true: np.ndarray,
    per_step: pd.DataFrame,
    loaded: dict,
    w: Windows,
    out: Path,
    data_type: str,
    steps: tuple[int, ...] = (),
    controller_horizon: float | None = None,
) -> None:
    from koopsumo.models import plots as P

    P.plot_rmse_per_step(
        per_step, out / "fig5a_rmse_per_step.png", marks=[k * DT for k in steps], controller_horizon=controller_horizon
    )
    main = _main_model(loaded, data_type)
    if main is not None:
        P.plot_pred_vs_true(preds[main], true, out / f"fig5b_pred_vs_true_{main}.png", main, step=15)
        if steps and max(steps) > 15:
            P.plot_pred_vs_true(
                preds[main],
                true,
                out / f"fig5b_pred_vs_true_{main}_{horizon_label(max(steps))}.png",
                main,
                step=max(steps),
            )
        model, norm, card = loaded[main]
        if card["spec"].get("adaptive") and card["spec"].get("kind") == "koopman":
            probs = P.scenario_probs(model, norm, w)  # once for both figures
            P.plot_scenarios(model, norm, w, out / f"fig6_scenarios_{main}.png", main, probs)
            P.plot_override(model, norm, w, out / f"fig8_override_{main}.png", main, probs)


def _data_path(card: dict) -> Any:
    td = card.get("training_data")
    return td.get("path") if isinstance(td, dict) else td


def _main_model(loaded: dict, data_type: str) -> str | None:
    """The model the figures show: the field-tuned AdapKoopnet on field data, else AdapKoopnet."""
    prefer = ("AdapKoopnet-OpenACC", "AdapKoopnet") if data_type == "field" else ("AdapKoopnet", "AdapKoopnet-OpenACC")
    for name in prefer:
        if name in loaded:
            return name
    return next(iter(loaded), None)


def format_table(table: pd.DataFrame) -> str:
    """Plain-text Table 2 (velocity RMSE m/s | gap RMSE m), a column per horizon."""
    cols = [c for q in ("v", "h") for c in table.columns if c.startswith(f"{q}_")]
    wid = max([22] + [len(str(n)) + 1 for n in table.index])
    head = f"{'model':<{wid}}" + "".join(f"{c:>9}" for c in cols)
    lines = [head, "-" * len(head)]
    for name, r in table.iterrows():
        lines.append(f"{name:<{wid}}" + "".join(f"{r[c]:9.3f}" for c in cols))
    lines.append(AVG_NOTE)
    if any(c.endswith("s") and c[2:-1].replace(".", "").isdigit() and float(c[2:-1]) > 1.8 for c in cols):
        lines.append(REACH_NOTE)
    return "\n".join(lines)
