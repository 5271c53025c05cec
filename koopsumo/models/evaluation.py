"""Prediction evaluation in the layout of paper Table 2, on one common set of windows.

Every model is evaluated on the SAME windows (P = 31, F = 15): the test split (by
event, same seed as training) of a data source, or all windows of a field CSV. Two
reference rows need no network: constant speed, and an IDM calibrated by least
squares on the 15-step rollout of the TRAINING split of the same source.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.data.sources import load_events
from koopsumo.data.windows import Normalizer, Windows, build_windows, cap_windows, split_event_ids, split_windows
from koopsumo.errors import DataError
from koopsumo.models.export import load_torch_model, read_card
from koopsumo.models.metrics import TABLE_STEPS, predict_physical, rmse_per_step, table_row, true_future
from koopsumo.models.reference import calibrate_idm, constant_speed, idm_rollout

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


def eval_windows(data_type: str, path: str | list[str], split: str, split_seed: int, stride: int,
                 max_windows: int | None, seed: int = 0) -> tuple[Windows, Windows]:
    """(evaluation windows, training-split windows for IDM calibration)."""
    if split not in ("test", "val", "all"):
        raise DataError(f"split {split!r}; allowed: test, val, all")
    w = build_windows(load_events(data_type, path), stride=stride)
    if len(w) == 0:
        raise DataError(f"data {path}: no event long enough for a window of 46 steps")
    parts = split_windows(w, split_event_ids(w.event_ids, split_seed))
    ev = w if split == "all" else parts[split]
    return cap_windows(ev, max_windows, seed), parts["train"]


def evaluate(model_dirs: list[Path], data_type: str, path: str | list[str], out_dir: str | Path,
             split: str = "test", split_seed: int = 0, stride: int = 6, max_windows: int | None = 8000,
             calib_windows: int = 4000, plots: bool = True, seed: int = 0) -> pd.DataFrame:
    """Table 2 for all models + references; writes table2.csv, per_step.csv, eval.json, plots."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    w, train = eval_windows(data_type, path, split, split_seed, stride, max_windows, seed)
    true = true_future(w)
    preds: dict[str, np.ndarray] = {}
    loaded: dict[str, tuple[Any, Normalizer, dict]] = {}
    for md in model_dirs:
        model, card = load_torch_model(md)
        norm = Normalizer.from_dict(card["normalization"])
        name = str(card.get("name", md.name))
        preds[name] = predict_physical(model, norm, w)
        loaded[name] = (model, norm, card)
    preds["Constant speed"] = constant_speed(w)
    idm_params, idm_report = calibrate_idm(train, max_windows=calib_windows, seed=seed)
    preds["IDM (calibrated)"] = idm_rollout(idm_params, w)
    rows = [{"model": k, **table_row(p, true)} for k, p in preds.items()]
    table = pd.DataFrame(rows).set_index("model")
    per_step = pd.DataFrame({f"{k}:{q}": r for k, p in preds.items() for q, r in rmse_per_step(p, true).items()})
    per_step.index = pd.Index(np.arange(1, w.F + 1), name="step")
    table.to_csv(out / "table2.csv", float_format="%.4f")
    per_step.to_csv(out / "per_step.csv", float_format="%.5f")
    meta = {"data": {"type": data_type, "path": path, "split": split, "split_seed": split_seed,
                     "stride": stride, "windows": len(w), "events": int(len(np.unique(w.event))),
                     "train_windows_for_idm": len(train)},
            "idm": idm_report, "models": {k: {"variant": v[2].get("variant"), "training_data": _data_path(v[2])}
                                          for k, v in loaded.items()},
            "table": table.reset_index().to_dict(orient="records")}
    if split == "all":
        meta["note"] = "split=all: the IDM was calibrated on the 70% training split of these same data (in-sample advantage)"
    (out / "eval.json").write_text(json.dumps(meta, indent=2, default=str))
    if plots:
        from koopsumo.models import plots as P

        P.plot_rmse_per_step(per_step, out / "fig5a_rmse_per_step.png")
        main = _main_model(loaded, data_type)
        if main is not None:
            P.plot_pred_vs_true(preds[main], true, out / f"fig5b_pred_vs_true_{main}.png", main, step=w.F)
            model, norm, card = loaded[main]
            if card["spec"].get("adaptive") and card["spec"].get("kind") == "koopman":
                P.plot_scenarios(model, norm, w, out / f"fig6_scenarios_{main}.png", main)
                P.plot_override(model, norm, w, out / f"fig8_override_{main}.png", main)
    return table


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
    """Plain-text Table 2 (velocity RMSE m/s | gap RMSE m)."""
    cols = [c for q in ("v", "h") for c in [f"{q}_{k * 0.12:.1f}s" for k in TABLE_STEPS] + [f"{q}_avg"]]
    head = f"{'model':<22}" + "".join(f"{c:>9}" for c in cols)
    lines = [head, "-" * len(head)]
    for name, r in table.iterrows():
        lines.append(f"{name:<22}" + "".join(f"{r[c]:9.3f}" for c in cols))
    return "\n".join(lines)
