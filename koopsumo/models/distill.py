"""Distil a trained physics-structured model into a cheaper encoder (issue 17).

``python -m koopsumo.models.distill --teacher trained_models/AdapKoopnet-K
--config experiments/train_configs/AdapKoopnet-K.yaml --out trained_models/AdapKoopnet-KD``

The student (variant ``AdapKoopnet-KD``: a ReLU MLP on the flattened, normalised
31-step window, then the GLU fusion) keeps the teacher's Koopman state layout
``s = [h, v, dv, a, g]`` and its A, B, C exactly (copied, frozen): only the encoder
changes, so the MPC's predictor is the teacher's. With A, B frozen the F-step
prediction is linear in (s, v_leader): ``es(T+f) = Phi_f s + Gamma_f vl`` with
``Phi_f = C A^f`` and ``Gamma_f = sum_j C A^(f-1-j) B``, precomputed once. Loss per
window (scaled units, as in training):

- L_D: mean_f |Phi_f (s_student - s_teacher)|^2_W, the teacher's predictions reproduced
  (the only directions of g that matter to the MPC over the horizon);
- L_P: mean_f |Phi_f s_student + Gamma_f vl - es_true(T+f)|^2_W, the data itself;

with W (per step and output) = 1 / the teacher's mean squared error there, mean 1
(:func:`horizon_weights`; ``--uniform`` for W = 1); loss ``ld_weight L_D + L_P``.
``--noise`` adds a copy of every training window with white noise on its history
(targets clean; teacher labels on the noisy history), for robustness to measured data.

Same data, normalisation and 7:1:2 split (seed) as the teacher's training config, so
the test windows are the teacher's; training windows may be more (the teacher labels
them for free). Adam, exponential learning-rate decay, best epoch on validation kept.
"""

from __future__ import annotations

import argparse
import json
import shlex
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

from koopsumo.data.windows import Normalizer
from koopsumo.errors import KoopsumoError, exit_on_bad_input
from koopsumo.models.config import load_run_config
from koopsumo.models.export import load_torch_model, save_model
from koopsumo.models.koopnet import KoopmanNet, build_model
from koopsumo.models.metrics import predict_physical, table_row, to_tensors, true_future
from koopsumo.models.spec import KINEMATIC_NOTE, VARIANTS
from koopsumo.models.training import prepare_data

#: teacher tensors the student takes over unchanged (the Koopman part and the state copy)
SHARED = ("A.fixed", "A.free", "B.fixed", "B.free", "C.weight", "es_in_w", "es_in_b", "le_w")


def response_maps(model: KoopmanNet, F: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Phi (F, 3, d) and Gamma (F, 3, F) of the frozen (normalised) A, B, C."""
    A = model.A.weight.detach().double()
    B = model.B.weight.detach().double()
    C = model.C.weight.detach().double()
    d = A.shape[0]
    phi, gam = torch.zeros(F, 3, d, dtype=torch.float64), torch.zeros(F, 3, F, dtype=torch.float64)
    Ak = torch.eye(d, dtype=torch.float64)
    for f in range(F):
        Ak = A @ Ak  # A^(f+1)
        phi[f] = C @ Ak
    for f in range(F):  # es(T+f+1) gets C A^(f-j) B vl_j, j = 0..f
        Aj = torch.eye(d, dtype=torch.float64)
        for j in range(f, -1, -1):
            gam[f, :, j] = (C @ Aj @ B)[:, 0]
            Aj = A @ Aj
    return phi.float(), gam.float()


def make_student(teacher: KoopmanNet, overrides: dict[str, Any]) -> KoopmanNet:
    """A KD student with the teacher's Koopman tensors copied and frozen."""
    spec = replace(
        VARIANTS["AdapKoopnet-KD"], d_koop=teacher.spec.d_koop, P=teacher.spec.P, F=teacher.spec.F, **overrides
    )
    student = build_model(spec)
    assert isinstance(student, KoopmanNet)  # a KD spec builds a Koopman net
    t_state = teacher.state_dict()
    s_state = student.state_dict()
    for k in SHARED:
        s_state[k] = t_state[k].clone()
    student.load_state_dict(s_state)
    for mod in (student.A, student.B):
        for p in mod.parameters():
            p.requires_grad_(False)
    return student


@torch.inference_mode()
def teacher_states(teacher: KoopmanNet, xh: torch.Tensor, batch: int = 512) -> torch.Tensor:
    return torch.cat([teacher.encode(xh[i : i + batch])[0] for i in range(0, len(xh), batch)])


def horizon_weights(s_t, es_t, vl, phi, gam) -> torch.Tensor:
    """(F, 3) weights 1 / (the teacher's mean squared error per step and output), mean 1:
    every step of the horizon counts by its error relative to the teacher's, so that the
    short horizon (small errors) is not traded for the long one (large errors)."""
    pred = torch.einsum("fkd,nd->nfk", phi, s_t) + torch.einsum("fkj,nj->nfk", gam, vl)
    w = 1.0 / ((pred - es_t[:, 1:]) ** 2).mean(0).clamp_min(1e-12)
    return w / w.mean()


def _losses(student, xh, s_t, es_t, vl, phi, gam, w) -> tuple[torch.Tensor, torch.Tensor]:
    s, _ = student.encode(xh)
    e_d = torch.einsum("fkd,nd->nfk", phi, s - s_t)
    pred = torch.einsum("fkd,nd->nfk", phi, s) + torch.einsum("fkj,nj->nfk", gam, vl)
    return (w * e_d**2).mean(), (w * (pred - es_t[:, 1:]) ** 2).mean()


def _val(student, w, norm) -> float:
    pred = predict_physical(student, norm, w) / norm.es_scale
    true = true_future(w) / norm.es_scale
    return float(np.mean((pred[:, :, :2] - true[:, :, :2]) ** 2))


def fit(
    student,
    teacher,
    parts,
    norm,
    epochs: int,
    lr: float,
    decay: float,
    batch: int,
    seed: int,
    log: list,
    relative: bool = True,
    ld_weight: float = 1.0,
    noise: np.ndarray | None = None,
) -> None:
    """Train the student's encoder; keeps the best validation epoch's weights."""
    torch.manual_seed(seed)
    xw, es_t, vl = to_tensors(parts["train"], norm)
    P, F = student.spec.P, student.spec.F
    xh = xw[:, :P].contiguous()
    if noise is not None:  # a noisy copy of every window (input only; targets stay clean)
        sd = torch.as_tensor(noise / norm.x_std, dtype=torch.float32)
        xh = torch.cat([xh, xh + torch.randn_like(xh) * sd])
        es_t, vl = torch.cat([es_t, es_t]), torch.cat([vl, vl])
    t0 = time.perf_counter()
    s_t = teacher_states(teacher, xh)
    log.append({"teacher_label_seconds": time.perf_counter() - t0, "windows": len(xh)})
    phi, gam = response_maps(student, F)
    w = horizon_weights(s_t, es_t, vl, phi, gam) if relative else torch.ones(F, 3)
    params = [p for p in student.parameters() if p.requires_grad]
    opt = torch.optim.Adam(params, lr=lr)
    sched = torch.optim.lr_scheduler.ExponentialLR(opt, gamma=decay)
    best, best_state = float("inf"), None
    for ep in range(epochs):
        student.train()
        perm = torch.randperm(len(xh))
        t0, sums = time.perf_counter(), [0.0, 0.0]
        for i in range(0, len(xh), batch):
            idx = perm[i : i + batch]
            l_d, l_p = _losses(student, xh[idx], s_t[idx], es_t[idx], vl[idx], phi, gam, w)
            opt.zero_grad(set_to_none=True)
            (ld_weight * l_d + l_p).backward()
            opt.step()
            sums[0] += float(l_d.detach()) * len(idx)
            sums[1] += float(l_p.detach()) * len(idx)
        sched.step()
        val = _val(student, parts["val"], norm)
        entry = {
            "epoch": ep + 1,
            "L_D": sums[0] / len(xh),
            "L_P": sums[1] / len(xh),
            "val_mse": val,
            "seconds": time.perf_counter() - t0,
        }
        log.append(entry)
        print(json.dumps(entry), flush=True)
        if val < best:
            best, best_state = val, {k: v.clone() for k, v in student.state_dict().items()}
    student.load_state_dict(best_state)


def distill(
    teacher_dir: str,
    config: str,
    out: str,
    train_windows: int,
    epochs: int,
    lr: float = 2e-3,
    decay: float = 0.9,
    batch: int = 256,
    seed: int = 0,
    width: int = 128,
    layers: int = 2,
    relative: bool = True,
    ld_weight: float = 1.0,
    noise: np.ndarray | None = None,
) -> Path:
    """Distil ``teacher_dir`` on the data of its training ``config``; export to ``out``."""
    teacher, tcard = load_torch_model(teacher_dir)
    if not teacher.spec.kinematic_rows:
        raise KoopsumoError(f"--teacher {teacher_dir}: distillation needs a physics-structured (kinematic) model")
    norm = Normalizer.from_dict(tcard["normalization"])
    cfg = load_run_config(config, {"data.max_train_windows": train_windows})
    parts, norm, desc = prepare_data(cfg, norm)
    student = make_student(teacher, {"d_model": width, "mlp_layers": layers})
    log: list = []
    t0 = time.perf_counter()
    fit(student, teacher, parts, norm, epochs, lr, decay, batch, seed, log, relative, ld_weight, noise)
    student = student.eval()
    test = parts["test"]
    truth = true_future(test)
    metrics = table_row(predict_physical(student, norm, test), truth)
    teacher_metrics = table_row(predict_physical(teacher, norm, test), truth)
    card = {
        "variant": "AdapKoopnet-KD",
        "normalization": norm.to_dict(),
        "dt": float(tcard["dt"]),
        "description": _description(layers, width, teacher.spec.P, tcard.get("name", "teacher")),
        "distilled_from": {"name": tcard.get("name"), "test_metrics_same_windows": teacher_metrics},
        "training_data": desc,
        "training": {
            **_method(relative, ld_weight, noise),
            "train_windows": len(parts["train"]),
            "epochs": epochs,
            "lr": lr,
            "lr_decay": decay,
            "batch_size": batch,
            "seed": seed,
            "threads": torch.get_num_threads(),
            "seconds": time.perf_counter() - t0,
            "log": log,
        },
        "test_metrics": {"split": "test", "windows": len(test), **metrics},
        "departure_from_paper": KINEMATIC_NOTE + " Encoder: a window MLP distilled from the attention encoder.",
        "command": "python -m koopsumo.models.distill " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
    }
    path = save_model(student, out, card)
    print(f"saved {path}\n  student: {metrics}\n  teacher: {teacher_metrics}")
    return path


def _description(layers: int, width: int, P: int, teacher: str) -> str:
    return (
        f"AdapKoopnet-K distilled into a window-MLP encoder ({layers} x {width} ReLU on the "
        f"flattened {P}-step window, then the GLU fusion); A, B, C and the state "
        f"layout are the teacher's ({teacher}), copied and frozen"
    )


def _method(relative: bool, ld_weight: float, noise: np.ndarray | None) -> dict[str, Any]:
    """The card's description of the distillation loss (first entries of ``training``)."""
    return {
        "method": "distillation: L_D (teacher's F-step predictions) + L_P (true F-step es), A, B, C frozen",
        "horizon_weights": "relative" if relative else "uniform",
        "loss": f"{ld_weight:g} L_D + L_P",
        "input_noise_std": None if noise is None else dict(zip("v h dv a l".split(), map(float, noise), strict=False)),
    }


@exit_on_bad_input
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m koopsumo.models.distill", description=__doc__.splitlines()[0])
    ap.add_argument("--teacher", required=True, help="a kinematic model folder, e.g. trained_models/AdapKoopnet-K")
    ap.add_argument("--config", required=True, help="the teacher's training YAML (data, split)")
    ap.add_argument("--out", required=True, help="output model folder")
    ap.add_argument("--train-windows", type=int, default=40000)
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--width", type=int, default=128)
    ap.add_argument("--layers", type=int, default=2)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--uniform", action="store_true", help="uniform horizon weights (default: relative)")
    ap.add_argument("--ld-weight", type=float, default=1.0, help="weight of L_D (teacher) against L_P (data)")
    ap.add_argument(
        "--noise",
        help="v,h,dv,a,l: std of white noise on a noisy copy of each training "
        "window's history (physical units), e.g. 0.005,0.01,0.005,0.03,0",
    )
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    noise = None
    if args.noise:
        noise = np.array([float(v) for v in args.noise.split(",")])
        if noise.shape != (5,) or (noise < 0).any():
            raise KoopsumoError(f"--noise {args.noise!r}: expected five stds >= 0 (v, h, dv, a, l)")
    distill(
        args.teacher,
        args.config,
        args.out,
        args.train_windows,
        args.epochs,
        args.lr,
        width=args.width,
        layers=args.layers,
        relative=not args.uniform,
        ld_weight=args.ld_weight,
        noise=noise,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
