"""Training configuration (YAML, strict: unknown keys are errors).

Example::

    name: AdapKoopnet               # model folder name under out_dir
    variant: AdapKoopnet            # a name of koopsumo.models.spec.VARIANTS
    data: {type: sumo, path: ../data/sumo_events.parquet, max_train_windows: 40000}
    training: {epochs: 5, lr: 1.0e-3, lr_decay: 0.6, batch_size: 256, seed: 0}
    out_dir: ../trained_models

Relative paths resolve against the YAML file's folder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from koopsumo.config import read_yaml
from koopsumo.config.dotted import apply_mapping
from koopsumo.config.messages import validation_message
from koopsumo.errors import ConfigError
from koopsumo.models.spec import ALIASES, VARIANTS
from koopsumo.writes import check_name


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class DataConfig(_Strict):
    """Where the events come from and how they are windowed."""

    type: Literal["sumo", "events", "highd", "field", "mix"]
    """sumo/events: an events parquet/csv (koopsumo.data.events); highd: a HighD data
    folder; field: a realdata-format CSV, a folder of them, or a list; mix: a list of
    ``TYPE:PATH`` items (koopsumo.data.sources), each data set split on its own."""
    path: str | list[str]
    stride: int = Field(1, ge=1)
    """step between window starts inside an event [steps]."""
    max_train_windows: int | None = Field(None, ge=1)
    """seeded random cap on training windows (compute budget); None: all."""
    max_eval_windows: int | None = Field(None, ge=1)
    """cap on validation and test windows each."""
    split_seed: int = 0
    """seed of the 7:1:2 split by event."""


class TrainConfig(_Strict):
    """Optimisation settings."""

    epochs: int = Field(..., ge=1)
    lr: float = Field(1e-3, gt=0)
    """initial learning rate (Adam)."""
    lr_decay: float = Field(0.6, gt=0, le=1)
    """exponential decay of the learning rate per epoch (Table 1)."""
    batch_size: int = Field(256, ge=1)
    seed: int = 0
    lc_windows: int | None = Field(2, ge=0)
    """besides f = 0 and F, encode this many random sliding windows per batch for L_C
    (unbiased estimate, ~4x cheaper than all F + 1); None: all windows."""
    dwa_temperature: float = Field(2.0, gt=0)
    """Dynamic Weight Averaging temperature (Liu et al. 2019)."""
    grad_clip: float | None = Field(1.0, gt=0)
    threads: int = Field(1, ge=1)
    """torch CPU threads. 1 by default: on a shared, oversubscribed CPU two OpenMP threads
    spin-wait for each other at every op (measured: Koopnet 0.44 vs 33 batches/s)."""
    device: Literal["auto", "cpu", "cuda"] = "auto"
    init_from: str | None = None
    """a trained_models/<name> folder to start from (fine-tuning); its normalisation is kept."""
    loss_es_weights: tuple[float, float, float] | None = None
    """weights of the scaled [h, v, dv] errors in L_P (and L_C, and the h, v, dv entries of a
    state-inclusive model's L_E); None: all 1 (the paper's loss). E.g. [1, 1, 0]: no dv
    term (a kinematic model's dv row holds the leader speed over a step, so its dv target
    is off by the leader's one-step speed change; docs/RESULTS.md, issue #28)."""
    drop_losses: list[Literal["L_C", "L_E"]] = Field(default_factory=list)
    """loss terms left out (L_P always stays); e.g. [L_E]: prediction loss only, as the
    baselines."""
    spectral_penalty: float | None = Field(None, gt=0)
    """Koopman models only: add ``w * sum(relu(|eig(A)| - spectral_max)^2)`` to every batch's
    loss (w this value), so that A has no eigenvalue beyond ``spectral_max`` and rollouts past
    F stay bounded without L_E (issue #28); None: no such term."""
    spectral_max: float = Field(1.0, gt=0)
    """the eigenvalue magnitude above which ``spectral_penalty`` acts."""

    @field_validator("loss_es_weights")
    @classmethod
    def _nonneg_weights(cls, v: tuple[float, float, float] | None) -> tuple[float, float, float] | None:
        if v is not None and (min(v) < 0 or max(v) <= 0):
            raise ValueError("weights must be >= 0 and not all 0")
        return v


class RunConfig(_Strict):
    """One training run."""

    name: str
    variant: str
    model: dict[str, Any] = Field(default_factory=dict)
    """overrides of ModelSpec fields (e.g. d_model)."""
    data: DataConfig
    training: TrainConfig
    out_dir: str = "trained_models"
    work_dir: str | None = None
    """checkpoints and logs; default runs/train/<name>."""
    description: str = ""
    """free text copied into the model card."""

    @field_validator("name")
    @classmethod
    def _plain_name(cls, v: str) -> str:
        try:
            return check_name(v)
        except ConfigError as exc:
            raise ValueError(str(exc).split("allowed: ", 1)[-1]) from None

    @field_validator("variant")
    @classmethod
    def _known_variant(cls, v: str) -> str:
        v = ALIASES.get(v, v)
        if v not in VARIANTS:
            raise ValueError(f"unknown variant {v!r}; allowed: {', '.join(VARIANTS)}")
        return v


def _resolve(base: Path, p: str) -> str:
    q = Path(p).expanduser()
    return str(q if q.is_absolute() else (base / q).resolve())


def _resolve_item(base: Path, item: str) -> str:
    """A mix item ``TYPE:PATH[,PATH...]``: resolve each path, keep the type."""
    kind, sep, raw = item.partition(":")
    return f"{kind}:" + ",".join(_resolve(base, p) for p in raw.split(",")) if sep else item


def load_run_config(path: str | Path, overrides: dict[str, Any] | None = None) -> RunConfig:
    """Read and validate a training YAML; resolve paths against its folder."""
    path = Path(path)
    raw = read_yaml(path, "training config") or {}
    if not isinstance(raw, dict):
        raise ConfigError(f"training config {path}: top level must be a mapping")
    apply_mapping(raw, dict(overrides or {}), "--set")
    try:
        cfg = RunConfig(**raw)
    except ValidationError as exc:
        raise ConfigError(f"training config {path}: {validation_message(exc, RunConfig)}") from None
    if cfg.training.spectral_penalty and VARIANTS[cfg.variant].kind != "koopman":
        raise ConfigError(
            f"training config {path}: training.spectral_penalty is only for Koopman models (a linear A), "
            f"not {cfg.variant}"
        )
    base = path.parent.resolve()
    d = cfg.data
    res = _resolve_item if d.type == "mix" else _resolve
    d.path = [res(base, p) for p in d.path] if isinstance(d.path, list) else res(base, d.path)
    cfg.out_dir = _resolve(base, cfg.out_dir)
    cfg.work_dir = (
        _resolve(base, cfg.work_dir) if cfg.work_dir else str(Path(cfg.out_dir).parent / "runs" / "train" / cfg.name)
    )
    if cfg.training.init_from:
        cfg.training.init_from = _resolve(base, cfg.training.init_from)
    return cfg
