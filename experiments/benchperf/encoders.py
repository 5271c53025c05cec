"""Encoder backends and the free response, side by side on the run's own inputs."""

from __future__ import annotations

import time
from pathlib import Path


def _interleaved(fns: dict, x, repeats: int) -> dict:
    """Median wall ms per function, calls interleaved so that load hits all alike."""
    import numpy as np

    for f in fns.values():
        f(x)
    ts: dict = {k: [] for k in fns}
    for _ in range(repeats):
        for k, f in fns.items():
            t = time.perf_counter()
            f(x)
            ts[k].append((time.perf_counter() - t) * 1e3)
    return {k: float(np.median(v)) for k, v in ts.items()}


def compare_encoders(encoders: list[str], x, repeats: int) -> dict:
    """Every ``model:backend``'s model with several backends on the same (n, P, 5)
    histories: median ms, deviation from that model's eager torch, first-call cost."""
    import numpy as np

    from koopsumo.models.loader import load_model
    from koopsumo.models.lookup import resolve_model

    fns, _refs, dev, first = {}, {}, {}, {}
    for model in dict.fromkeys(e.split(":")[0] for e in encoders):
        path = resolve_model(model)
        ref = load_model(path, backend="torch").encode(x)
        for b in ("numpy", "fast", "jit"):
            fns[f"{path.name}/{b}"] = load_model(path, backend=b).encode
        try:  # optional: pip install onnxruntime onnx (extra koopsumo[bench])
            fns[f"{path.name}/onnxruntime"] = _ort_encoder(path)
        except ImportError:
            pass
        for k in [k for k in fns if k.startswith(path.name + "/")]:
            dev[k] = float(np.abs(fns[k](x) - ref).max() / np.abs(ref).max())
    for k, f in fns.items():  # a batch size never seen before, then the same again
        x2 = np.concatenate([x, x[:3]])
        t = time.perf_counter()
        f(x2)
        t1 = time.perf_counter()
        f(x2)
        t2 = time.perf_counter()
        first[k] = {"first_ms": (t1 - t) * 1e3, "second_ms": (t2 - t1) * 1e3}
    return {"n_hdv": len(x), "ms": _interleaved(fns, x, repeats), "rel_dev": dev, "new_batch_size": first}


def _ort_encoder(path: Path):
    import tempfile
    import warnings

    import onnxruntime as ort
    import torch

    from koopsumo.models.loader import load_model, read_weights
    from koopsumo.models.torch_backends import torch_module

    em = load_model(path, backend="numpy")
    module = torch_module(em.card, read_weights(path))

    class Enc(torch.nn.Module):
        def __init__(self, m) -> None:
            super().__init__()
            self.m = m

        def forward(self, x):
            return self.m.encode(x)[0]

    onnx_path = Path(tempfile.mkdtemp()) / "enc.onnx"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(
            Enc(module).eval(),
            (torch.zeros(3, em.P, 5),),
            str(onnx_path),
            input_names=["x"],
            output_names=["s"],
            dynamic_axes={"x": {0: "n"}, "s": {0: "n"}},
            dynamo=False,
        )
    so = ort.SessionOptions()
    so.intra_op_num_threads = so.inter_op_num_threads = 1
    so.add_session_config_entry("session.intra_op.allow_spinning", "0")
    sess = ort.InferenceSession(str(onnx_path), so, providers=["CPUExecutionProvider"])
    return lambda x: sess.run(None, {"x": em._check(x)})[0].astype("float64")


def _compare_free(ctrl, obs, repeats: int) -> dict:
    import numpy as np

    ch = ctrl._chain
    c = ctrl._cav_pos
    cav_x = np.stack([obs.gap[c], obs.speed[c], obs.accel[c]], axis=1)
    s = ctrl._encode(obs)
    v0 = obs.speed[ctrl._leaders]
    fns = {
        "sparse_map": lambda _: ch.free_response(cav_x, s, v0),
        "rollout": lambda _: ch.free_response_rollout(cav_x, s, v0),
    }
    a, b = fns["sparse_map"](0), fns["rollout"](0)
    return {
        "ms": _interleaved(fns, 0, repeats),
        "rel_dev": float(np.abs(a - b).max() / np.abs(b).max()),
        "map_nnz": int(ch._free_map.nnz),
    }
