"""Benchmark: training throughput (windows/s) and encoder latency (median, ms).

    python experiments/bench_models.py [--variants AdapKoopnet S-AdapKoopnet ...]
        [--batches 3] [--repeats 50] [--out results/bench_models.json]

Training: forward + backward + Adam step of ``loss_terms`` on random tensors shaped
like real batches (P = 31, F = 15), ``lc_windows`` as in the shipped configs.
Encoder: ``load_model(...).encode`` on batches of 8 and 40 HDV histories for each
backend (numpy, torch eager under inference_mode, jit = frozen TorchScript trace);
trained models from trained_models/ when present, else a random export of the same
dims. The machine's load average is recorded: on a shared machine numbers vary.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from koopsumo.data.windows import Normalizer
from koopsumo.models.export import load_model, save_model
from koopsumo.models.koopnet import build_model
from koopsumo.models.spec import VARIANTS

ROOT = Path(__file__).resolve().parents[1]


def train_throughput(name: str, batch: int, n_batches: int, lc_windows: int | None) -> float:
    torch.manual_seed(0)
    m = build_model(VARIANTS[name]).train()
    opt = torch.optim.Adam(m.parameters(), 1e-3)
    xw, es, vl = torch.randn(batch, 46, 5), torch.randn(batch, 16, 3), torch.randn(batch, 15)
    times = []
    for k in range(n_batches + 1):
        t = time.perf_counter()
        loss = sum(m.loss_terms(xw, es, vl, lc_windows).values())
        opt.zero_grad()
        loss.backward()
        opt.step()
        if k:  # the first batch warms up allocators
            times.append(time.perf_counter() - t)
    return batch / float(np.median(times))


def model_dir(name: str, tmp: Path) -> Path:
    d = ROOT / "trained_models" / name
    if (d / "card.json").is_file():
        return d
    torch.manual_seed(0)
    norm = Normalizer(np.array([20, 30, 0, 0, 4.6]), np.array([8, 15, 1, 0.5, 1.0]), np.array([15, 8, 1.0]), 8.0)
    return save_model(build_model(VARIANTS[name]).eval(), tmp / name, {"normalization": norm.to_dict()})


def encoder_latency(path: Path, backend: str, n: int, repeats: int) -> float:
    em = load_model(path, backend=backend)
    rng = np.random.default_rng(0)
    x = np.stack(
        [
            20 + rng.normal(0, 1, (n, 31)),
            30 + rng.normal(0, 2, (n, 31)),
            rng.normal(0, 0.5, (n, 31)),
            rng.normal(0, 0.3, (n, 31)),
            np.full((n, 31), 4.6),
        ],
        axis=-1,
    )
    for _ in range(3):
        em.encode(x)
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        em.encode(x)
        ts.append(time.perf_counter() - t)
    return 1e3 * float(np.median(ts))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS))
    ap.add_argument("--batches", type=int, default=3)
    ap.add_argument("--batch-size", type=int, default=128)
    ap.add_argument("--repeats", type=int, default=50)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "results" / "bench_models.json"))
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    res: dict = {
        "threads": args.threads,
        "load_avg_before": os.getloadavg(),
        "train_windows_per_s": {},
        "encoder_ms_median": {},
    }
    for name in args.variants:
        lcw = 1 if VARIANTS[name].kind == "koopman" else None
        res["train_windows_per_s"][name] = round(train_throughput(name, args.batch_size, args.batches, lcw), 1)
        print(f"train {name:<15} {res['train_windows_per_s'][name]:>9.1f} windows/s", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("AdapKoopnet", "S-AdapKoopnet"):
            path = model_dir(name, Path(tmp))
            for backend in ("numpy", "torch", "jit"):
                for n in (8, 40):
                    ms = encoder_latency(path, backend, n, args.repeats)
                    res["encoder_ms_median"][f"{name}/{backend}/{n}"] = round(ms, 3)
                    print(f"encode {name:<14} {backend:<6} n={n:<3} {ms:8.3f} ms", flush=True)
    res["load_avg_after"] = os.getloadavg()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=2))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
