"""Training loop: seeded, resumable, validation each epoch, best checkpoint kept.

Loss (Eq. 21): L = w_C L_C + w_P L_P + w_E L_E with Dynamic Weight Averaging (Liu et
al. 2019): w_k(e) = K exp(r_k / T) / sum_j exp(r_j / T), r_k = L_k(e-1) / L_k(e-2),
weights 1 for the first two epochs. Baselines have L_P only.

Checkpoints (``work_dir/last.pt``, ``best.pt``) are torch files used only to resume
this training; the exported model (``out_dir/<name>``) is safetensors + card.json.
"""

from __future__ import annotations

import json
import math
import shlex
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from koopsumo import DT
from koopsumo.data.events import summarize_events
from koopsumo.data.sources import load_events
from koopsumo.data.splits import windows_by_split
from koopsumo.data.windows import Normalizer, Windows, cap_windows
from koopsumo.errors import ConfigError, DataError
from koopsumo.models.config import RunConfig
from koopsumo.models.export import load_torch_model, save_model
from koopsumo.models.koopnet import KoopmanNet, TorchPredictor, build_model
from koopsumo.models.metrics import TABLE_STEPS, predict_physical, table_row, to_tensors, true_future
from koopsumo.models.spec import KINEMATIC_NOTE, STATE_INCLUSIVE_NOTE, VARIANTS
from koopsumo.writes import read_manifest, record


def prepare_data(cfg: RunConfig, norm: Normalizer | None = None) -> tuple[dict[str, Windows], Normalizer, dict]:
    """Events -> windows -> 7:1:2 split by group (koopsumo.data.groups: a pair's pieces
    and pairs sharing a vehicle stay together; each source of a mix split on its own,
    as in evaluation) -> caps -> normaliser (train only)."""
    ev = load_events(cfg.data.type, cfg.data.path)
    spec = _spec(cfg)  # the windows are P + F steps of the trained spec (model: {F: ...} included)
    _, parts, report = windows_by_split(ev, cfg.data.split_seed, cfg.data.stride, spec.P, spec.F)
    seed = cfg.training.seed
    cap = _cap_per_source if cfg.data.type == "mix" else cap_windows
    parts["train"] = cap(parts["train"], cfg.data.max_train_windows, seed)
    parts["val"] = cap(parts["val"], cfg.data.max_eval_windows, seed + 1)
    parts["test"] = cap(parts["test"], cfg.data.max_eval_windows, seed + 2)
    if len(parts["train"]) == 0 or len(parts["val"]) == 0:
        raise DataError(f"data {cfg.data.path}: too few events of >= {spec.P + spec.F} steps for a 7:1:2 split")
    norm = norm or Normalizer.fit(parts["train"])
    desc = {
        "type": cfg.data.type,
        "path": cfg.data.path,
        "split_seed": cfg.data.split_seed,
        "stride": cfg.data.stride,
        "events": summarize_events(ev),
        "windows": {k: len(v) for k, v in parts.items()},
        "events_per_split": {k: v["events"] for k, v in report["split"].items()},
        "groups_per_split": {k: v["groups"] for k, v in report["split"].items()},
        "split_by": "group (koopsumo.data.groups), 7:1:2 of the steps per source",
        "sources": _per_source(parts),
        "reader": report["reader"],
        "generators": _generators(cfg.data),
    }
    return parts, norm, desc


def _generators(data: Any) -> dict[str, Any]:
    """The generator config beside each generated events file (``<file>.json``), if any."""
    items = data.path if isinstance(data.path, list) else [data.path]
    out = {}
    for item in items:
        kind, _, raw = str(item).partition(":") if data.type == "mix" else (data.type, "", str(item))
        meta = Path(raw).with_suffix(".json") if kind in ("sumo", "events") else None
        if meta is not None and meta.is_file():
            try:
                out[raw] = json.loads(meta.read_text()).get("config")
            except (OSError, ValueError):
                continue
    return out


def _source_name(event_id: str) -> str:
    """``sumo`` / ``field`` / ...: the text before the first ':'; generated data sets with
    another scenario prefix than ``gen`` (GeneratorConfig.name) are sources of their own."""
    kind, _, rest = event_id.partition(":")
    prefix = rest.split(":", 1)[0].rstrip("0123456789") if kind == "sumo" else "gen"
    return kind if prefix == "gen" else f"{kind}-{prefix}"


def _source_of(w: Windows) -> np.ndarray:
    if not len(w):
        return np.zeros(0, str)
    names = [_source_name(e) for e in w.event_ids]
    return np.array([names[e] for e in w.event])


def _cap_per_source(w: Windows, max_n: int | None, seed: int) -> Windows:
    """A mix: each source (sumo, field, ...) capped at ``max_n`` on its own, so that a
    small real data set is not drowned by a large generated one."""
    if max_n is None or len(w) == 0:
        return w
    src = _source_of(w)
    keep = []
    for k, name in enumerate(sorted(set(src))):
        idx = np.flatnonzero(src == name)
        if len(idx) > max_n:
            idx = np.sort(np.random.default_rng([seed, k]).choice(idx, size=max_n, replace=False))
        keep.append(idx)
    return w.subset(np.sort(np.concatenate(keep)))


def _per_source(parts: dict[str, Windows]) -> dict[str, dict[str, int]]:
    """Windows per split and source (the text before the first ':' of the event id)."""
    out: dict[str, dict[str, int]] = {}
    for name, w in parts.items():
        src = _source_of(w)
        for s_, n in zip(*np.unique(src, return_counts=True), strict=False):
            out.setdefault(str(s_), {})[name] = int(n)
    return out


def _device(name: str) -> str:
    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and not torch.cuda.is_available():
        raise ConfigError("training.device: cuda requested but no CUDA device; allowed: auto, cpu")
    return name


def dwa_weights(history: list[dict[str, float]], names: list[str], temperature: float) -> dict[str, float]:
    """DWA loss weights from the mean losses of past epochs (sum of weights = K)."""
    if len(history) < 2:
        return {k: 1.0 for k in names}
    r = np.array([history[-1][k] / max(history[-2][k], 1e-12) for k in names])
    e = np.exp(r / temperature)
    return {k: float(len(names) * v / e.sum()) for k, v in zip(names, e, strict=False)}


def _val_mse(model: TorchPredictor, norm: Normalizer, w: Windows, device: str) -> float:
    """Validation criterion: mean squared prediction error of scaled v and h over the horizon."""
    pred = predict_physical(model, norm, w, device=device) / norm.es_scale
    true = true_future(w) / norm.es_scale
    return float(np.mean((pred[:, :, :2] - true[:, :, :2]) ** 2))


def _spec(cfg: RunConfig) -> Any:
    """The variant's spec with the config's ``model`` overrides."""
    return replace(VARIANTS[cfg.variant], **cfg.model) if cfg.model else VARIANTS[cfg.variant]


def _make_model(cfg: RunConfig, norm: Normalizer, init_model: Any, device: Any) -> Any:
    model = build_model(_spec(cfg))
    if isinstance(model, KoopmanNet):  # the Koopman family (state-inclusive: es -> es / es_scale)
        model.set_normalization(norm.x_mean, norm.x_std, norm.es_scale, norm.vl_scale)
    model = model.to(device)
    if init_model is not None:
        try:
            model.load_state_dict(init_model.state_dict())
        except RuntimeError as exc:
            raise ConfigError(
                f"training.init_from {cfg.training.init_from}: weights do not fit variant {cfg.variant}"
            ) from exc
    return model


def _resume(work: Path, model: Any, opt: Any, sched: Any, device: Any, name: str) -> dict[str, Any] | None:
    """The training state of ``work/last.pt`` loaded into model, optimiser, scheduler."""
    if not (work / "last.pt").is_file():
        return None
    ck = torch.load(work / "last.pt", map_location=device, weights_only=False)
    model.load_state_dict(ck["model"])
    opt.load_state_dict(ck["opt"])
    sched.load_state_dict(ck["sched"])
    torch.set_rng_state(ck["rng"])
    print(f"resumed {name} after epoch {ck['state']['epoch']}")
    return dict(ck["state"])


def _epoch(
    model: Any,
    opt: Any,
    tensors: tuple[Any, Any, Any],
    names: list[str],
    weights: dict[str, float],
    tc: Any,
    epoch: int,
    label: str,
    device: Any,
) -> dict[str, float]:
    """One pass over the training windows; mean of each loss term (and ``rho_A``, A's largest
    eigenvalue magnitude after the pass, for a Koopman model)."""
    xw, es_t, vl = tensors
    n = xw.shape[0]
    model.train()
    perm = torch.randperm(n, generator=torch.Generator().manual_seed(tc.seed * 1000 + epoch))
    sums = {k: 0.0 for k in names}
    bar = tqdm(
        range(0, n, tc.batch_size),
        desc=f"{label} epoch {epoch + 1}/{tc.epochs}",
        unit="batch",
        leave=False,
        mininterval=2.0,
    )
    es_w = _es_weights(tc)
    for i in bar:
        idx = perm[i : i + tc.batch_size]
        terms = model.loss_terms(xw[idx].to(device), es_t[idx].to(device), vl[idx].to(device), tc.lc_windows, es_w)
        terms = {k: v for k, v in terms.items() if k in names}
        loss = sum(weights[k] * v for k, v in terms.items())
        if tc.spectral_penalty:  # a KoopmanNet (checked in train)
            loss = loss + tc.spectral_penalty * model.spectral_excess(tc.spectral_max)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        if tc.grad_clip:
            torch.nn.utils.clip_grad_norm_(model.parameters(), tc.grad_clip)
        opt.step()
        for k, v in terms.items():
            sums[k] += float(v.detach()) * len(idx)
        bar.set_postfix({k: f"{v.item():.4f}" for k, v in terms.items()})
    return {k: v / n for k, v in sums.items()} | _rho_a(model)


def _loss_names(model: Any, tensors: tuple[Any, Any, Any], tc: Any, device: Any) -> list[str]:
    """The model's loss terms less ``drop_losses``."""
    terms = model.loss_terms(*(x[:2].to(device) for x in tensors), tc.lc_windows)
    return [k for k in terms if k not in tc.drop_losses]


def _rho_a(model: Any) -> dict[str, float]:
    """The largest eigenvalue magnitude of a Koopman model's A (the epoch log's ``rho_A``)."""
    if not isinstance(model, KoopmanNet):
        return {}
    return {"rho_A": float(torch.linalg.eigvals(model.A.weight.detach().double()).abs().max())}


def _es_weights(tc: Any) -> torch.Tensor | None:
    return None if tc.loss_es_weights is None else torch.tensor(tc.loss_es_weights, dtype=torch.float32)


def horizon_entry(F: int, loss_es_weights: Any) -> dict[str, Any]:
    """The card's ``horizon``: what the loss covered (F steps x dt) and where the card's
    test metrics checked it (the controller's horizon is 1.2 s = N_P 10 x 0.12 s)."""
    return {
        "trained_for": {
            "steps": F,
            "dt": DT,
            "seconds": round(F * DT, 6),
            "loss": "mean over steps 1..F, equal weight per step",
            "es_weights_h_v_dv": list(loss_es_weights) if loss_es_weights is not None else [1.0, 1.0, 1.0],
        },
        "checked_for": {"split": "test", "seconds": [round(k * DT, 6) for k in TABLE_STEPS]},
    }


def _card(
    cfg: RunConfig,
    norm: Normalizer,
    data_desc: dict[str, Any],
    state: dict[str, Any],
    seconds: float,
    n_train: int,
    test_windows: int,
    metrics: dict[str, float],
    command: str | None,
    model: Any,
) -> dict:
    tc = cfg.training
    card = {
        "name": cfg.name,
        "variant": cfg.variant,
        "description": cfg.description,
        "normalization": norm.to_dict(),
        "dt": 0.12,
        "training_data": data_desc,
        "training": {
            **tc.model_dump(),
            "epochs_done": state["epoch"],
            "best_val_mse": state["best"],
            "train_seconds_this_session": seconds,
            "log": state["log"],
            "note": (
                f"budget training on a shared 2-core CPU: {n_train} windows x "
                f"{state['epoch']} epochs, batch {tc.batch_size}, lr {tc.lr:g} decayed "
                f"x{tc.lr_decay:g} per epoch, "
                f"L_C on {tc.lc_windows if tc.lc_windows is not None else 'all'}"
                " random + the two end windows; the paper's lr 1e-5 over 25 epochs "
                "(batch 256) was not affordable here"
            ),
        },
        "test_metrics": {"split": "test", "windows": test_windows, **metrics},
        "horizon": horizon_entry(int(model.spec.F), tc.loss_es_weights),
        "command": command or "python -m koopsumo.train " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
    }
    if getattr(model.spec, "kinematic_rows", False):
        card["departure_from_paper"] = KINEMATIC_NOTE
    elif getattr(model.spec, "state_in_koopman", False):
        card["departure_from_paper"] = STATE_INCLUSIVE_NOTE
    return card


def _work_dir(cfg: RunConfig) -> Path:
    """The checkpoint folder (``work_dir``, default ``runs/train``), created and marked koopsumo's."""
    work = Path(cfg.work_dir or "runs/train")
    work.mkdir(parents=True, exist_ok=True)
    if read_manifest(work) is None:
        record(work, [])  # koopsumo's folder (koopsumo.writes)
    return work


def _checkpoint(work: Path, model: Any, opt: Any, sched: Any, state: dict[str, Any], val: float) -> None:
    """After an epoch: ``best.pt`` when ``val`` is the best validation MSE so far, always
    ``last.pt`` (model, optimiser, schedule, state, RNG: what ``--resume`` reads)."""
    if val < state["best"]:
        state["best"] = val
        torch.save(model.state_dict(), work / "best.pt")
    torch.save(
        {
            "model": model.state_dict(),
            "opt": opt.state_dict(),
            "sched": sched.state_dict(),
            "state": state,
            "rng": torch.get_rng_state(),
        },
        work / "last.pt",
    )
    record(work, [p for p in (work / "best.pt", work / "last.pt") if p.is_file()])


def train(cfg: RunConfig, resume: bool = False, command: str | None = None) -> Path:
    """Run one training; returns the exported model folder."""
    tc = cfg.training
    torch.set_num_threads(tc.threads)
    torch.manual_seed(tc.seed)
    np.random.seed(tc.seed)
    device = _device(tc.device)
    init_model, init_card = load_torch_model(tc.init_from) if tc.init_from else (None, None)
    init_norm = Normalizer.from_dict(init_card["normalization"]) if init_card else None
    parts, norm, data_desc = prepare_data(cfg, init_norm)
    model = _make_model(cfg, norm, init_model, device)
    opt = torch.optim.Adam(model.parameters(), lr=tc.lr)
    sched = torch.optim.lr_scheduler.ExponentialLR(opt, gamma=tc.lr_decay)
    work = _work_dir(cfg)
    state: dict[str, Any] = {"epoch": 0, "history": [], "best": math.inf, "log": []}
    if resume:
        state = _resume(work, model, opt, sched, device, cfg.name) or state
    tensors = to_tensors(parts["train"], norm)
    n = tensors[0].shape[0]
    names = _loss_names(model, tensors, tc, device)
    t_start = time.perf_counter()
    for epoch in range(state["epoch"], tc.epochs):
        weights = dwa_weights(state["history"], names, tc.dwa_temperature)
        t0 = time.perf_counter()
        means = _epoch(model, opt, tensors, names, weights, tc, epoch, cfg.name, device)
        sched.step()
        val = _val_mse(model, norm, parts["val"], device)
        dt_ep = time.perf_counter() - t0
        state["history"].append(means)
        state["epoch"] = epoch + 1
        entry = {
            "epoch": epoch + 1,
            **means,
            "val_mse": val,
            "weights": weights,
            "seconds": dt_ep,
            "windows_per_s": n / dt_ep,
        }
        state["log"].append(entry)
        print(json.dumps(entry), flush=True)
        _checkpoint(work, model, opt, sched, state, val)
    model.load_state_dict(torch.load(work / "best.pt", map_location=device, weights_only=True))
    model = model.cpu().eval()
    test = parts["test"]
    metrics = table_row(predict_physical(model, norm, test), true_future(test)) if len(test) else {}
    card = _card(
        cfg,
        norm,
        data_desc,
        state,
        time.perf_counter() - t_start,
        len(parts["train"]),
        len(test),
        metrics,
        command,
        model,
    )
    out = save_model(model, Path(cfg.out_dir) / cfg.name, card)
    print(f"saved {out}  test: " + ", ".join(f"{k}={v:.3f}" for k, v in metrics.items()))
    return out
